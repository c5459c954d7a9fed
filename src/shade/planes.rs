//! Quantities affine on the screen, at eight neighbouring pixels at once in f32: the fast
//! path's per-pixel front end. `β_j / w` and `1 / w` are affine on the screen, so each is a
//! plane, two multiply-adds a pixel, and perspective-correct interpolation divides one by the
//! other: Phong's barycentrics are `(β_j / w) / (1 / w)`, Gouraud's colours `(c / w) / (1 / w)`
//! with `c / w = Σ_j c_j β_j / w` a plane too. The f64 path
//! ([`crate::raster::triangle::TriangleSetup::weights`]) stays the reference;
//! `tests/core/lanes.rs` holds the two at most one 8-bit level apart.
//!
//! Each plane is taken at the triangle's first pixel, so the offsets multiplied are small
//! whole numbers (exact in f32) and a pixel's values depend on the pixel alone, not on where
//! a run of pixels started: a re-shade gets the bits of a full render.

use glam::IVec2;

use super::lanes::LANES;
use crate::raster::triangle::TriangleSetup;

type L = [f32; LANES];

/// The largest plane coefficient kept in f32: a step times the widest picture (8192 pixels)
/// stays far from f32's overflow. A sliver steeper than this takes the f64 path.
const LIMIT: f64 = 1e30;

/// `K` planes over one triangle.
#[derive(Clone, Copy, Debug)]
pub struct Planes<const K: usize> {
    /// The pixel the planes are taken at.
    origin: IVec2,
    /// For each plane: the value at `origin`, the step per pixel in x and in y.
    q: [[f32; 3]; K],
}

/// The planes of `β_j / w` of a prepared triangle whose varyings are the mesh triangle's
/// barycentrics (`j` its own vertices).
pub fn barycentric(setup: &TriangleSetup<3>) -> Option<Planes<3>> {
    let (origin, planes) = setup.planes();
    Planes::new(origin, planes)
}

/// The planes of `c_k / w = Σ_j c_jk · β_j / w` for each of `K` attributes `c` given at the
/// mesh triangle's vertices (an attribute 1 at every vertex gives `1 / w`).
pub fn attributes<const K: usize>(
    setup: &TriangleSetup<3>,
    at_vertices: &[[f64; K]; 3],
) -> Option<Planes<K>> {
    let (origin, q) = setup.planes();
    let planes = std::array::from_fn(|k| {
        let c = |j: usize| at_vertices[j][k];
        [0, 1, 2].map(|i| c(0) * q[0][i] + c(1) * q[1][i] + c(2) * q[2][i])
    });
    Planes::new(origin, planes)
}

impl<const K: usize> Planes<K> {
    /// The planes in f32, or `None` when a coefficient does not fit.
    fn new(origin: IVec2, planes: [[f64; 3]; K]) -> Option<Planes<K>> {
        let fits = planes.iter().flatten().all(|v| v.abs() <= LIMIT);
        fits.then(|| Planes {
            origin,
            q: planes.map(|p| p.map(|v| v as f32)),
        })
    }

    /// The planes' values at pixels `(x + i, y)`, `i < LANES`.
    #[inline]
    fn at(&self, x: i32, y: i32) -> [L; K] {
        let dy = (y - self.origin.y) as f32;
        let dx = (x - self.origin.x) as f32;
        let mut q = [[0.0; LANES]; K];
        for (q, &[at, step_x, step_y]) in q.iter_mut().zip(&self.q) {
            // The row's value first: the same for every run that starts on this row.
            let row = at + dy * step_y;
            for (i, q) in q.iter_mut().enumerate() {
                *q = row + (dx + i as f32) * step_x;
            }
        }
        q
    }

    /// The first `K − 1` planes over the last (`c / w` over `1 / w`) at pixels `(x + i, y)`.
    #[inline]
    pub fn ratios(&self, x: i32, y: i32) -> [L; K] {
        let mut q = self.at(x, y);
        for i in 0..LANES {
            let inv = 1.0 / q[K - 1][i];
            for q in &mut q[..K - 1] {
                q[i] *= inv;
            }
        }
        q
    }
}

impl Planes<3> {
    /// The weights `w_j = (β_j / w) / Σ_j (β_j / w)` at pixels `(x + i, y)`, `i < LANES`.
    #[inline]
    pub fn weights(&self, x: i32, y: i32) -> [L; 3] {
        let q = self.at(x, y);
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
