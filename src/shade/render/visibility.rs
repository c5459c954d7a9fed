//! The visibility buffer: which prepared triangle each pixel shows, as each row's runs of
//! neighbouring pixels that show one triangle, found by the scan with or without a depth test.
//!
//! A row's covered span is solved from the three integer edge functions and stepped from the
//! row above (`EdgeWalk`, the classic DDA), so only the scan's setting up divides. Without a
//! z-buffer (the plan says nothing overlaps) each span is a run at once; under one, the scan
//! writes each pixel's triangle and depth into a per-pixel scratch and the runs are read off it
//! afterwards. Shading then walks the runs: neither a frame nor a re-shade looks at a pixel to
//! learn which triangle it shows, and the background's pixels are not looked at at all.

use glam::IVec2;

use super::counters::Counters;
use super::front::Geometry;

/// What a full render saw at every pixel: the triangle (hence object), as each row's runs of
/// pixels that show one triangle. The barycentrics and depth are not stored:
/// [`TriangleSetup::fragment_at`] gives them back bit for bit from the pixel, so a
/// lighting-only edit re-shades from here with no transform, clip, rasterization or depth
/// test, and gets the pixels a full render would (8 bytes a run).
pub struct Visibility {
    pub(in crate::shade) geometry: Geometry,
    /// Each row's runs: left to right for Phong shading, in the order the scan found them
    /// otherwise.
    pub(super) runs: Vec<Vec<Run>>,
    /// Row-major, the depth-tested scan's (empty without one): 1 + the index of the prepared
    /// triangle seen, 0 where the background shows, and the z-buffer. Kept for the next
    /// frame to fill again.
    pub(super) seen: Vec<u32>,
    pub(super) depth: Vec<f32>,
}

impl std::fmt::Debug for Visibility {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "Visibility({}×{}, {} triangles, {} pixels covered)",
            self.geometry.width,
            self.geometry.height,
            self.geometry.prepared.len(),
            self.covered()
        )
    }
}

impl Visibility {
    /// The picture's size in pixels.
    pub fn size(&self) -> (u32, u32) {
        (self.geometry.width, self.geometry.height)
    }

    /// How many pixels show an object.
    pub fn covered(&self) -> usize {
        let runs = self.runs.iter().flatten();
        runs.map(Run::len).sum()
    }

    /// The prepared triangle seen at `pixel`, `None` for the background or outside.
    pub(in crate::shade) fn shown(&self, pixel: IVec2) -> Option<usize> {
        let (w, h) = self.size();
        if pixel.x < 0 || pixel.y < 0 || pixel.x as u32 >= w || pixel.y as u32 >= h {
            return None;
        }
        shown(&self.runs[pixel.y as usize], pixel.x as usize)
    }

    /// The object and NDC depth seen at `pixel`, `None` for the background or outside.
    pub fn at(&self, pixel: IVec2) -> Option<(usize, f32)> {
        let prep = &self.geometry.prepared[self.shown(pixel)?];
        // The depth the scan had, bit for bit (the buffer holds it only under a z-buffer).
        Some((prep.object, prep.setup.fragment_at(pixel).z as f32))
    }
}

impl Geometry {
    /// The prepared triangle seen at `pixel`, `None` for the background: the scan of the
    /// pixel's row alone.
    pub(in crate::shade) fn shown(&self, pixel: IVec2) -> Option<usize> {
        let w = if self.depth_test {
            self.width as usize
        } else {
            0
        };
        let (mut seen, mut depth) = (vec![0; w], vec![f32::INFINITY; w]);
        let mut runs = [Vec::new()];
        let scratch = (&mut seen[..], &mut depth[..]);
        self.rasterize(
            pixel.y as usize,
            &mut runs,
            scratch,
            &mut Counters::default(),
        );
        shown(&runs[0], pixel.x as usize)
    }

    /// Scans the triangles over rows `y0..` (as many as `runs` holds) into each row's runs,
    /// depth-testing when the plan says so in `scratch` (the triangle seen and the depth of
    /// each pixel of the rows).
    pub(super) fn rasterize(
        &self,
        y0: usize,
        runs: &mut [Vec<Run>],
        scratch: (&mut [u32], &mut [f32]),
        c: &mut Counters,
    ) {
        let w = self.width as usize;
        let (r0, r1) = (y0 as i32, (y0 + runs.len()) as i32);
        for row in runs.iter_mut() {
            row.clear();
        }
        let mut fragments = 0u64;
        if self.depth_test {
            let (seen, depth) = scratch;
            seen.fill(0);
            depth.fill(f32::INFINITY);
            for (r0, r1, index) in self.strips.triangles(r0, r1) {
                let id = index as u32 + 1;
                self.prepared[index].setup.scan(r0, r1, |f| {
                    fragments += 1;
                    let i = (f.pixel.y - y0 as i32) as usize * w + f.pixel.x as usize;
                    let z = f.z as f32;
                    if z >= depth[i] {
                        return;
                    }
                    depth[i] = z;
                    seen[i] = id;
                });
            }
            for (row, seen) in runs.iter_mut().zip(seen.chunks(w)) {
                row.extend(runs_of(seen).map(|(from, to, index)| Run::new(from, to, index)));
            }
            c.depth_tests += fragments;
        } else {
            // Nothing overlaps (the plan says so): a triangle's span of a row is a run, and
            // its depth is not needed (`Visibility::at` works it out from the pixel).
            for (r0, r1, index) in self.strips.triangles(r0, r1) {
                self.prepared[index].setup.spans(r0, r1, |y, first, last| {
                    let row = &mut runs[(y - y0 as i32) as usize];
                    row.push(Run::new(first as usize, last as usize + 1, index));
                    fragments += (last - first + 1) as u64;
                });
            }
            // Left to right for Phong shading, as the depth-tested scan finds them, so that
            // neighbouring runs of one object are lit together (flat and Gouraud shading
            // take a run at a time, and the sorting would cost them about 5 % of a frame).
            if self.sort_runs {
                for row in runs.iter_mut() {
                    row.sort_unstable_by_key(|r| r.from);
                }
            }
        }
        c.fragments += fragments;
    }
}

/// The covered pixels of a row's runs: (column, prepared triangle).
pub(super) fn covered(runs: &[Run]) -> impl Iterator<Item = (usize, usize)> + '_ {
    runs.iter().flat_map(|r| {
        let (from, to, index) = r.parts();
        (from..to).map(move |x| (x, index))
    })
}

/// Pixels `from..to` of a row, neighbours that show prepared triangle `index`: what shading
/// walks, found once by the rasterizer and kept in the visibility buffer, so that neither a
/// frame nor a re-shade looks at each pixel to find which triangle it shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) struct Run {
    pub(super) from: u16,
    pub(super) to: u16,
    pub(super) index: u32,
}

impl Run {
    /// The columns fit, a row being at most [`MAX_SIZE`] pixels, and so does the index: a
    /// scene's triangles are far fewer than 2³² (tessellation and OBJ files are bounded).
    pub(super) fn new(from: usize, to: usize, index: usize) -> Run {
        Run {
            from: from as u16,
            to: to as u16,
            index: index as u32,
        }
    }

    /// (first column, column after the last, prepared triangle).
    #[inline]
    pub(super) fn parts(&self) -> (usize, usize, usize) {
        (self.from.into(), self.to.into(), self.index as usize)
    }

    /// How many pixels.
    pub(super) fn len(&self) -> usize {
        usize::from(self.to - self.from)
    }
}

/// The triangle `row`'s runs show at column `x`.
fn shown(row: &[Run], x: usize) -> Option<usize> {
    let mut runs = row.iter().map(Run::parts);
    runs.find(|&(from, to, _)| (from..to).contains(&x))
        .map(|(_, _, index)| index)
}

/// The runs of neighbouring pixels of a row of a depth-tested scan that show one triangle:
/// (first column, column after the last, prepared triangle).
pub(super) fn runs_of(seen: &[u32]) -> impl Iterator<Item = (usize, usize, usize)> + '_ {
    let mut x = 0;
    std::iter::from_fn(move || {
        while x < seen.len() {
            let (from, id) = (x, seen[x]);
            x += seen[x..].iter().take_while(|&&s| s == id).count();
            if let Some(index) = id.checked_sub(1) {
                return Some((from, x, index as usize));
            }
        }
        None
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    proptest::proptest! {
        #[test]
        fn runs_are_the_row_s_groups_of_one_triangle(
            row in proptest::collection::vec((0u32..3, 1usize..20), 0..12),
        ) {
            let seen: Vec<u32> = row.iter().flat_map(|&(id, n)| std::iter::repeat_n(id, n)).collect();
            // One pixel at a time: a run ends where the value changes.
            let mut naive = Vec::new();
            for (x, &id) in seen.iter().enumerate() {
                match naive.last_mut() {
                    Some((_, to, last)) if *last == id && *to == x => *to = x + 1,
                    _ => naive.push((x, x + 1, id)),
                }
            }
            let naive: Vec<_> = naive
                .into_iter()
                .filter(|&(_, _, id)| id > 0)
                .map(|(from, to, id)| (from, to, id as usize - 1))
                .collect();
            proptest::prop_assert_eq!(runs_of(&seen).collect::<Vec<_>>(), naive);
        }
    }
}
