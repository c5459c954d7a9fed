//! The second pass of a band: each covered pixel shaded once, a run at a time, from what the
//! visibility buffer says it shows, then post-processed and encoded. The row loop and the f64
//! paths are here: flat shading's face colours, Gouraud's reference mix of corner colours, and
//! a fragment at a time for Phong's f64 reference and the all-stages plan; the f32 lanes are in
//! [`super::shade_lanes`]. Which one shades a frame's rows is its [`Rows`], chosen once.
//!
//! The f64 path stays the reference: `tests/core/lanes.rs` holds the lanes within one 8-bit
//! level of it on every preset, and the all-stages path equal to it bit for bit.

use glam::{DVec3, IVec2};

use super::counters::Counters;
use super::front::{Geometry, ObjectGeometry, Prepared};
use super::output::Sink;
use super::setup::{Lighting, Rows};
use super::visibility::{Run, covered};
use crate::scene::Shading;
use crate::shade::encode::encoder;
use crate::shade::lanes::Factors;
use crate::shade::lighting::apply_overflow;
use crate::shade::plan::Precision;

/// A band's pixels: its first row, its RGBA bytes and its overflow flags.
pub(super) struct Pixels<'a> {
    pub(super) y0: usize,
    pub(super) rgba: &'a mut [u8],
    pub(super) overflow: &'a mut [bool],
}

/// One row being shaded: its number, its runs, where its pixels go and its overflow flags.
pub(super) struct Row<'a> {
    pub(super) y: usize,
    pub(super) runs: &'a [Run],
    pub(super) out: Sink<'a>,
    pub(super) overflow: &'a mut [bool],
}

/// A band's use of the light factors ([`Factors`], [`Lighting::factor_count`] a pixel) that a
/// Phong re-shade keeps: the borrowed share of [`super::task::Kept`].
pub(super) enum KeptRows<'a> {
    /// None kept: not Phong in lanes, or too large a buffer.
    Unused,
    /// Made by this frame: lit in full, keeping each pixel's factors for the next edit.
    Made(&'a mut [Factors]),
    /// Reused from the last re-shade: only colours or the shininess changed.
    Reused(&'a [Factors]),
}

impl Lighting {
    /// Shades the band's rows (as many as `runs` holds) from what each pixel shows, then
    /// post-processes and encodes them.
    pub(super) fn shade(
        &self,
        geometry: &Geometry,
        pixels: Pixels,
        runs: &[Vec<Run>],
        mut kept: KeptRows,
        c: &mut Counters,
    ) {
        let w = geometry.width as usize;
        // One row of colours at a time (none when they go straight to bytes): a buffer that
        // small is reused by the allocator, where a band's worth would be fresh pages (faults
        // and clearing) every band of every frame.
        let mut colour = if self.encoded {
            Vec::new()
        } else {
            vec![self.background; w]
        };
        let mut shaded = 0u64;
        let rows = runs
            .iter()
            .zip(pixels.overflow.chunks_mut(w))
            .zip(pixels.rgba.chunks_mut(w * 4));
        let per_row = w * self.factor_count;
        for (i, ((runs, overflow), rgba)) in rows.enumerate() {
            let y = pixels.y0 + i;
            let colour = &mut colour[..if self.encoded { 0 } else { w }];
            // The background everywhere first; the row's shading writes its covered pixels.
            let out = if self.encoded {
                for px in rgba.chunks_exact_mut(4) {
                    px.copy_from_slice(&self.background_code);
                }
                c.encoded_pixels += w as u64;
                Sink::Encoded(&mut *rgba, encoder())
            } else {
                colour.fill(self.background);
                Sink::Linear(&mut *colour)
            };
            overflow.fill(false);
            let row = &mut Row {
                y,
                runs,
                out,
                overflow,
            };
            let n = runs.iter().map(Run::len).sum::<usize>() as u64;
            shaded += n;
            let factors = i * per_row..(i + 1) * per_row;
            match self.rows {
                Rows::Phong(Precision::Lanes) => match &mut kept {
                    KeptRows::Reused(f) => {
                        self.relight_row(geometry, row, &f[factors]);
                        c.pixels_relit += n;
                        c.overflow_rule += n;
                    }
                    KeptRows::Made(f) => self.phong_row(geometry, row, Some(&mut f[factors]), c),
                    KeptRows::Unused => self.phong_row(geometry, row, None, c),
                },
                Rows::Gouraud(Precision::Lanes) => {
                    self.gouraud_lanes_row(geometry, row);
                    c.colour_interpolations += n;
                }
                Rows::Gouraud(Precision::Reference) => {
                    self.gouraud_row(geometry, row);
                    c.colour_interpolations += n;
                }
                Rows::Faces => self.faces_row(row),
                Rows::Phong(Precision::Reference) | Rows::AllStages => {
                    self.fragment_row(geometry, row, c);
                }
            }
            if !self.encoded {
                self.post_process(y as i32, w, colour, rgba, c);
            }
        }
        c.pixels_shaded += shaded;
    }

    /// Flat shading's fast path: each run is its face's colour, with no attribute at all.
    fn faces_row(&self, row: &mut Row) {
        for (from, to, index) in row.runs.iter().map(Run::parts) {
            let (colour, over) = self.flat[index];
            row.out.fill(from, to, colour);
            row.overflow[from..to].fill(over);
        }
    }

    /// A row a fragment at a time, each lit where it is: Phong's f64 reference and the
    /// all-stages path.
    fn fragment_row(&self, geometry: &Geometry, row: &mut Row, c: &mut Counters) {
        for (x, index) in covered(row.runs) {
            let prep = &geometry.prepared[index];
            let object = &geometry.objects[prep.object];
            let tri = object.mesh.triangles[prep.triangle];
            let beta = prep.beta(IVec2::new(x as i32, row.y as i32));
            let (colour, over) = self.shade_fragment(object, tri, prep, &beta, c);
            row.out.put(x, colour);
            row.overflow[x] = over;
        }
    }

    /// Gouraud shading of a row in f64, the reference: each pixel mixes its triangle's
    /// corner colours.
    fn gouraud_row(&self, geometry: &Geometry, row: &mut Row) {
        for (x, index) in covered(row.runs) {
            let beta = geometry.prepared[index].beta(IVec2::new(x as i32, row.y as i32));
            let [a, b, d] = &self.corners[index];
            row.out
                .put(x, a.0 * beta[0] + b.0 * beta[1] + d.0 * beta[2]);
            row.overflow[x] = a.1 * beta[0] + b.1 * beta[1] + d.1 * beta[2] > 1.0;
        }
    }

    /// The colour of one visible fragment (after the overflow rule) and whether its sum
    /// overflowed, lit where the fragment is: the all-stages path, and Phong's f64 reference.
    /// (The plan's flat and Gouraud pixels read the colours lit once per face or vertex.)
    #[inline]
    fn shade_fragment(
        &self,
        object: &ObjectGeometry,
        tri: [u32; 3],
        prep: &Prepared,
        beta: &[f64; 3],
        c: &mut Counters,
    ) -> (DVec3, bool) {
        let shader = &self.shaders[prep.object];
        match self.shading {
            Shading::Flat => {
                c.pixel_lightings += 1;
                let (p, n) = object.face(tri);
                let sum = shader.shade(p, n, &mut c.terms);
                c.overflow_rule += 1;
                apply_overflow(sum, self.overflow)
            }
            Shading::Gouraud => {
                c.pixel_lightings += 1;
                let mut vertex = |i| self.vertex_colour(prep.object, object, i, c);
                let v = [vertex(tri[0]), vertex(tri[1]), vertex(tri[2])];
                c.colour_interpolations += 1;
                let colour = v[0].0 * beta[0] + v[1].0 * beta[1] + v[2].0 * beta[2];
                let raw = v[0].1 * beta[0] + v[1].1 * beta[1] + v[2].1 * beta[2];
                (colour, raw > 1.0)
            }
            Shading::Phong => {
                c.normal_interpolations += 1;
                let (p, n) = object.at(tri, beta);
                let n = n.normalize_or_zero();
                c.pixel_lightings += 1;
                let sum = shader.shade(p, n, &mut c.terms);
                c.overflow_rule += 1;
                apply_overflow(sum, self.overflow)
            }
        }
    }
}
