//! The perspective-correct barycentrics of eight neighbouring pixels at once, in f32: the
//! fast path's per-pixel front end for Gouraud and Phong shading. `β_j / w` and `1 / w` are
//! affine on the screen, so each is a plane, two multiply-adds a pixel; the weights are
//! `(β_j / w) / (1 / w)`. The f64 path ([`crate::raster::triangle::TriangleSetup::weights`])
//! stays the reference; `tests/core/lanes.rs` holds the two at most one 8-bit level apart.
//!
//! Each plane is taken at the triangle's first pixel, so the offsets multiplied are small
//! whole numbers (exact in f32) and a pixel's weights depend on the pixel alone, not on where
//! a run of pixels started: a re-shade gets the bits of a full render.

use glam::IVec2;

use super::lanes::LANES;
use crate::raster::triangle::TriangleSetup;

type L = [f32; LANES];

/// The largest plane coefficient kept in f32: a step times the widest picture (8192 pixels)
/// stays far from f32's overflow. A sliver steeper than this takes the f64 path.
const LIMIT: f32 = 1e30;

/// The planes of `β_j / w` of a prepared triangle (`j` the mesh triangle's own vertices).
#[derive(Clone, Copy, Debug)]
pub struct Planes {
    /// The pixel the planes are taken at.
    origin: IVec2,
    /// For each vertex `j`: the value at `origin`, the step per pixel in x and in y.
    q: [[f32; 3]; 3],
}

impl Planes {
    /// The planes of a setup whose varyings are the mesh triangle's barycentrics, or `None`
    /// when a coefficient does not fit f32.
    pub fn new(setup: &TriangleSetup<3>) -> Option<Planes> {
        let (origin, planes) = setup.planes();
        let q = planes.map(|p| p.map(|v| v as f32));
        q.iter()
            .flatten()
            .all(|v| v.abs() <= LIMIT)
            .then_some(Planes { origin, q })
    }

    /// The weights `w_j` at pixels `(x + i, y)`, `i < LANES`.
    #[inline]
    pub fn weights(&self, x: i32, y: i32) -> [L; 3] {
        let dy = (y - self.origin.y) as f32;
        let dx = (x - self.origin.x) as f32;
        let mut q = [[0.0; LANES]; 3];
        for (q, &[at, step_x, step_y]) in q.iter_mut().zip(&self.q) {
            // The row's value first: the same for every run that starts on this row.
            let row = at + dy * step_y;
            for (i, q) in q.iter_mut().enumerate() {
                *q = row + (dx + i as f32) * step_x;
            }
        }
        let mut w = [[0.0; LANES]; 3];
        for i in 0..LANES {
            let inv = 1.0 / (q[0][i] + q[1][i] + q[2][i]);
            for j in 0..3 {
                w[j][i] = q[j][i] * inv;
            }
        }
        w
    }
}
