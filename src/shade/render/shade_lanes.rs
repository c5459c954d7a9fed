//! The f32 rows: eight neighbouring pixels at once, every step a loop over the lanes that
//! compiles to SIMD instructions, and the re-light of a Phong drag's later edits.
//!
//! The front end is [`crate::shade::planes`]: `β_j/w` and `1/w` are affine on the screen, so
//! each is a plane taken at the triangle's first pixel. Phong's weights are `(β_j/w)/(1/w)`,
//! from which its points and normals are mixed; Gouraud's colours are planes themselves
//! (`Σ_j c_j β_j/w`) over `1/w`, one division a pixel, with the plane of the sum's largest
//! component only where a corner's exceeds 1 ([`ColourPlanes`]). A sliver too steep for f32
//! takes the f64 barycentrics. The lighting is [`crate::shade::lanes`]: each object's shader
//! compiled to f32, the overflow rule applied in the lanes too. Phong fills its lanes with
//! neighbouring pixels of one object whichever triangles they show ([`Batch`]), since a
//! triangle's run of a row is often shorter than eight; each lane's arithmetic is its own, so
//! the grouping never changes a pixel.
//!
//! A Phong re-shade keeps each pixel's light factors ([`Factors`]: `max(N·L, 0)`, the
//! specular dot and attenuation × spot of each enabled light), and the next re-shade whose
//! lanes place the same lights the same way re-lights every pixel from them with the very
//! operations of the full lighting, so the same bits: the first edit of a drag re-shades, the
//! next ones re-light.

use glam::DVec3;

use super::counters::Counters;
use super::front::Geometry;
use super::setup::Lighting;
use super::shade::Row;
use super::visibility::Run;
use crate::raster::triangle::TriangleSetup;
use crate::shade::lanes::{self, Factors, LANES, Points};
use crate::shade::lighting::TermCounts;
use crate::shade::planes::{self, Planes};

impl Lighting {
    /// Gouraud shading of a row in f32 lanes: eight neighbouring pixels of a triangle at
    /// once, their colours the triangle's colour planes over `1/w`.
    pub(super) fn gouraud_lanes_row(&self, geometry: &Geometry, row: &mut Row) {
        let Row {
            y,
            runs,
            out,
            overflow,
        } = row;
        let y = *y;
        for (from, to, index) in runs.iter().map(Run::parts) {
            match &self.colour_planes[index] {
                // The row's overflow flags are already false.
                Some(ColourPlanes::Within(planes)) => {
                    for x in (from..to).step_by(LANES) {
                        let [r, g, b, _] = planes.ratios(x as i32, y as i32);
                        out.put_lanes(x, (to - x).min(LANES), &[r, g, b]);
                    }
                    continue;
                }
                Some(ColourPlanes::Over(planes)) => {
                    for x in (from..to).step_by(LANES) {
                        let [r, g, b, max, _] = planes.ratios(x as i32, y as i32);
                        let count = (to - x).min(LANES);
                        out.put_lanes(x, count, &[r, g, b]);
                        for i in 0..count {
                            overflow[x + i] = max[i] > 1.0;
                        }
                    }
                    continue;
                }
                None => {}
            }
            // A sliver, or a sum beyond f32: mix the corners at the barycentrics (a sum's
            // largest component beyond f32 is the largest f32, which still overflows).
            let prep = &geometry.prepared[index];
            let corners = self.corners[index]
                .map(|(c, m)| [c.x as f32, c.y as f32, c.z as f32, (m as f32).min(f32::MAX)]);
            for x in (from..to).step_by(LANES) {
                let w = prep.weights(x, y);
                let mut mix = [[0.0f32; LANES]; 4];
                for (k, m) in mix.iter_mut().enumerate() {
                    for i in 0..LANES {
                        m[i] = w[0][i] * corners[0][k]
                            + w[1][i] * corners[1][k]
                            + w[2][i] * corners[2][k];
                    }
                }
                let count = (to - x).min(LANES);
                out.put_lanes(x, count, &[mix[0], mix[1], mix[2]]);
                for i in 0..count {
                    overflow[x + i] = mix[3][i] > 1.0;
                }
            }
        }
    }

    /// Phong shading of a row in f32 lanes: eight neighbouring pixels of one object at once,
    /// whichever triangles they show (a triangle's run of a row is often shorter than eight),
    /// their points and normals interpolated from their own triangle and lit together; with
    /// `record`, their light factors kept at their columns.
    pub(super) fn phong_row(
        &self,
        geometry: &Geometry,
        row: &mut Row,
        mut record: Option<&mut [Factors]>,
        c: &mut Counters,
    ) {
        let (y, runs) = (row.y, row.runs);
        let mut batch = Batch::default();
        for (from, to, index) in runs.iter().map(Run::parts) {
            let prep = &geometry.prepared[index];
            if self.lanes[prep.object].is_none() {
                continue;
            }
            let object = &geometry.objects[prep.object];
            let tri = object.mesh.triangles[prep.triangle];
            let corners = |v: &[DVec3]| {
                tri.map(|i| {
                    let p = v[i as usize];
                    [p.x as f32, p.y as f32, p.z as f32]
                })
            };
            let (p, n) = (corners(&object.p_eye), corners(&object.n_eye));
            for x in (from..to).step_by(LANES) {
                let count = (to - x).min(LANES);
                let w = prep.weights(x, y);
                let mut points = Points::default();
                for axis in 0..3 {
                    let lanes = points.p[axis].iter_mut().zip(&mut points.n[axis]);
                    for (i, (pv, nv)) in lanes.enumerate() {
                        *pv = w[0][i] * p[0][axis] + w[1][i] * p[1][axis] + w[2][i] * p[2][axis];
                        *nv = w[0][i] * n[0][axis] + w[1][i] * n[1][axis] + w[2][i] * n[2][axis];
                    }
                }
                // Into the batch, which is lit whenever it is full or the next pixel does not
                // continue it.
                let mut taken = 0;
                while taken < count {
                    if !batch.continues(prep.object, x + taken) {
                        self.light_batch(&mut batch, row, record.as_deref_mut(), &mut c.terms);
                        batch.start(prep.object, x + taken);
                    }
                    taken += batch.take(&points, taken, count);
                    if batch.count == LANES {
                        self.light_batch(&mut batch, row, record.as_deref_mut(), &mut c.terms);
                    }
                }
            }
            let n = (to - from) as u64;
            c.normal_interpolations += n;
            c.pixel_lightings += n;
            c.overflow_rule += n;
        }
        self.light_batch(&mut batch, row, record, &mut c.terms);
    }

    /// Lights the batch's pixels (none when it is empty) and empties it.
    fn light_batch(
        &self,
        batch: &mut Batch,
        row: &mut Row,
        record: Option<&mut [Factors]>,
        counts: &mut TermCounts,
    ) {
        let (x, count) = (batch.x, batch.count);
        if let (Some(lanes), true) = (&self.lanes[batch.object], count > 0) {
            let l = self.factor_count;
            let kept = record.map(|r| &mut r[x * l..(x + count) * l]);
            let sums = lanes.shade(&batch.points, count, counts, kept);
            self.put_sums(&sums, x, count, row);
        }
        batch.count = 0;
    }

    /// Phong shading of one row from the light factors a re-shade kept: only colours or the
    /// shininess changed since.
    pub(super) fn relight_row(&self, geometry: &Geometry, row: &mut Row, factors: &[Factors]) {
        let l = self.factor_count;
        // Eight neighbouring pixels of one object at a time, whichever triangles they show:
        // the neighbouring runs of an object are one stretch of columns.
        let mut stretch: Option<(usize, usize, usize)> = None;
        let relight = |(object, from, to): (usize, usize, usize), row: &mut Row| {
            let Some(lanes) = &self.lanes[object] else {
                return;
            };
            for x in (from..to).step_by(LANES) {
                let count = (to - x).min(LANES);
                let sums = lanes.relight(&factors[x * l..(x + count) * l], count);
                self.put_sums(&sums, x, count, row);
            }
        };
        for (from, to, index) in row.runs.iter().map(Run::parts) {
            let object = geometry.prepared[index].object;
            match &mut stretch {
                Some((o, _, end)) if *o == object && *end == from => *end = to,
                _ => {
                    if let Some(s) = stretch.replace((object, from, to)) {
                        relight(s, row);
                    }
                }
            }
        }
        if let Some(s) = stretch {
            relight(s, row);
        }
    }

    /// The first `count` of the lanes' `sums` after the overflow rule, at pixels `x..`.
    fn put_sums(&self, sums: &[[f32; LANES]; 3], x: usize, count: usize, row: &mut Row) {
        let (colour, over) = lanes::apply_overflow(sums, self.overflow);
        row.overflow[x..x + count].copy_from_slice(&over[..count]);
        row.out.put_lanes(x, count, &colour);
    }
}

/// Up to [`LANES`] neighbouring pixels of one object, from column `x`, waiting to be lit
/// together.
#[derive(Default)]
pub(super) struct Batch {
    pub(super) object: usize,
    pub(super) x: usize,
    pub(super) count: usize,
    pub(super) points: Points,
}

impl Batch {
    /// Whether column `x` of `object` continues the batch: it holds pixels of `object` up to
    /// the one before.
    pub(super) fn continues(&self, object: usize, x: usize) -> bool {
        self.count > 0 && self.object == object && self.x + self.count == x
    }

    /// Empty, to start at column `x` of `object`.
    pub(super) fn start(&mut self, object: usize, x: usize) {
        (self.object, self.x, self.count) = (object, x, 0);
    }

    /// Takes lanes `from..to` of `points`, as many as there is room for; how many it took.
    pub(super) fn take(&mut self, points: &Points, from: usize, to: usize) -> usize {
        let n = (to - from).min(LANES - self.count);
        for axis in 0..3 {
            let at = self.count..self.count + n;
            self.points.p[axis][at.clone()].copy_from_slice(&points.p[axis][from..from + n]);
            self.points.n[axis][at].copy_from_slice(&points.n[axis][from..from + n]);
        }
        self.count += n;
        n
    }
}

/// Gouraud's colour planes of a prepared triangle in f32 lanes: red, green and blue over `w`,
/// and `1/w`; with the plane of the sum's largest component too when a corner's exceeds 1. A
/// pixel's sum is a mix of the corners', so without such a corner none of its pixels
/// overflows and the flags need no plane.
pub(super) enum ColourPlanes {
    Within(Planes<4>),
    Over(Planes<5>),
}

impl ColourPlanes {
    /// `None` where a plane does not fit f32.
    pub(super) fn new(
        setup: &TriangleSetup<3>,
        corners: &[(DVec3, f64); 3],
    ) -> Option<ColourPlanes> {
        if corners.iter().all(|&(_, m)| m <= 1.0) {
            let at = corners.map(|(c, _)| [c.x, c.y, c.z, 1.0]);
            planes::attributes(setup, &at).map(ColourPlanes::Within)
        } else {
            let at = corners.map(|(c, m)| [c.x, c.y, c.z, m, 1.0]);
            planes::attributes(setup, &at).map(ColourPlanes::Over)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_batch_takes_neighbouring_pixels_of_one_object_up_to_its_lanes() {
        let mut points = Points::default();
        for i in 0..LANES {
            points.p[0][i] = i as f32;
            points.n[2][i] = -(i as f32);
        }
        let mut batch = Batch::default();
        assert!(
            !batch.continues(0, 0),
            "an empty batch is started, not continued"
        );
        batch.start(1, 10);
        assert_eq!(batch.take(&points, 2, 5), 3);
        assert!(batch.continues(1, 13));
        assert!(!batch.continues(1, 14) && !batch.continues(0, 13));
        // Only the room left: five more of the eight lanes.
        assert_eq!(batch.take(&points, 0, LANES), LANES - 3);
        assert_eq!(batch.count, LANES);
        assert_eq!(&batch.points.p[0][..4], &[2.0, 3.0, 4.0, 0.0]);
        assert_eq!(batch.points.n[2][LANES - 1], -((LANES - 4) as f32));
    }
}
