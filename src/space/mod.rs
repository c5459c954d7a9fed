//! Space and transformations (notes, sections 3 and 4): a typed affine space of points and
//! vectors, the 4×4 matrices of Figure 5, the notes' perspective matrix with homogenization and
//! near-plane clipping, and a small expression language for products of those matrices.
//!
//! Everything is `f64` unless a name ends in `_f32`. Matrices act on column vectors (`M * p`), as
//! in the notes; glam stores them column-major, so [`transform::from_rows`] and
//! [`transform::rows`] convert from and to the notes' row-major writing.

use std::ops::RangeInclusive;

/// Coordinates a user may type or load (points, vectors, translations, matrix entries, light
/// positions): within ±10⁶, far inside where squares and products of them lose digits, and a
/// million times the unit objects the lessons show.
pub const COORDINATE_RANGE: RangeInclusive<f64> = -1e6..=1e6;

/// Rotation angles a user may type or load, degrees: one turn either way.
pub const ANGLE_RANGE_DEG: RangeInclusive<f64> = -360.0..=360.0;

pub mod affine;
pub mod expr;
pub mod projection;
pub mod transform;
