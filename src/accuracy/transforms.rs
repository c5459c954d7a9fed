//! What precision costs in transformations (notes §3): a matrix applied to many points in `f32`
//! and `f64`, and a rotation accumulated step by step, with and without re-orthonormalization.
//!
//! **Products.** One affine matrix `M = T·R·S` (a translation up to 100, a rotation about a
//! skew axis, a scale of 0.5–2, drawn from the seed) applied to random points in
//! `[−100, 100]³`. The points are `f32` values, so both variants see exactly the same input;
//! the `f32` variant also rounds `M` to `f32`, as a program storing it in `f32` would. The
//! reference is the product formed in double-double arithmetic (each `aᵢ·pᵢ` split exactly with
//! a fused multiply–add, each sum with TwoSum), accurate to about 10⁻³⁰ relative, so even the
//! `f64` product's error is measured, not the reference's. Errors: `max_error` and `rms_error`
//! of the transformed coordinates, in world units. One item is one point.
//!
//! **Drift.** `n` rotations by 1° about the skew [`crate::space::transform::DRIFT_AXIS`],
//! multiplied into an accumulated matrix, in `f32` or `f64`, and optionally re-orthonormalized
//! (Gram–Schmidt, [`crate::space::transform::reorthonormalize`]) every 100 steps. Errors:
//! `orthonormality_error` (`max |MᵀM − I|` after the last step) and `entry_error`, the largest
//! entry of `|M − R(n·1°)|` against the rotation computed directly. Re-orthonormalization bounds
//! the first; it cannot undo the second, because the `f32` step matrix is itself a rotation by a
//! slightly different angle. One item is one step (n = 10,000 quick, else 100,000).

use glam::{DMat3, DMat4, DQuat, DVec3, Mat3, Mat4, Vec3};

use super::{Offer, Variant};
use crate::random::SplitMix64;
use crate::space::transform::{
    DRIFT_AXIS, orthonormality_error, orthonormality_error_f32, reorthonormalize,
    reorthonormalize_f32,
};
use crate::work::once;

/// Steps between re-orthonormalizations in the drift variants that use it.
pub const RENORMALIZE_EVERY: u32 = 100;

/// The step of the drift variants, degrees.
pub const DRIFT_STEP_DEG: f64 = 1.0;

/// `a + b` as an unevaluated sum `(s, e)` with `s = fl(a + b)`, exactly (Knuth's TwoSum).
fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// `a·b` as `(p, e)` with `p = fl(a·b)`, exactly: the fused multiply–add computes the rounding
/// error of the product without rounding.
fn two_product(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

/// The exact-to-about-2⁻¹⁰⁶ value of `m · (p, 1)` as double-doubles `(hi, lo)` per coordinate.
pub fn reference_point(m: &DMat4, p: DVec3) -> [(f64, f64); 3] {
    let row = |i: usize| {
        let r = m.row(i);
        let (mut hi, mut lo) = (r.w, 0.0);
        for (a, b) in [(r.x, p.x), (r.y, p.y), (r.z, p.z)] {
            let (prod, prod_err) = two_product(a, b);
            let (sum, sum_err) = two_sum(hi, prod);
            hi = sum;
            lo += prod_err + sum_err;
        }
        let (hi, err) = two_sum(hi, lo);
        (hi, err)
    };
    [row(0), row(1), row(2)]
}

/// The random affine matrix and points of the product workload.
pub fn product_workload(points: usize, seed: u64) -> (DMat4, Vec<Vec3>) {
    let mut g = SplitMix64::new(seed);
    let mut uniform = |lo: f64, hi: f64| lo + (hi - lo) * g.next_f64();
    let axis = DVec3::new(uniform(-1.0, 1.0), uniform(-1.0, 1.0), uniform(-1.0, 1.0))
        .try_normalize()
        .unwrap_or(DRIFT_AXIS);
    let rotation = DQuat::from_axis_angle(axis, uniform(0.0, std::f64::consts::TAU));
    let scale = DVec3::new(uniform(0.5, 2.0), uniform(0.5, 2.0), uniform(0.5, 2.0));
    let translation = DVec3::new(
        uniform(-100.0, 100.0),
        uniform(-100.0, 100.0),
        uniform(-100.0, 100.0),
    );
    let m = DMat4::from_scale_rotation_translation(scale, rotation, translation);
    let mut point = || {
        let mut c = || uniform(-100.0, 100.0) as f32;
        Vec3::new(c(), c(), c())
    };
    let points = (0..points).map(|_| point()).collect();
    (m, points)
}

/// `(max, rms)` error of `results[i]` against `m · points[i]` computed exactly.
pub fn product_error(m: &DMat4, points: &[Vec3], results: &[DVec3]) -> (f64, f64) {
    let (mut max, mut sum_sq, mut n) = (0.0f64, 0.0f64, 0usize);
    for (p, q) in points.iter().zip(results) {
        let exact = reference_point(m, p.as_dvec3());
        for (value, (hi, lo)) in [q.x, q.y, q.z].into_iter().zip(exact) {
            let e = ((value - hi) - lo).abs();
            max = max.max(e);
            sum_sq += e * e;
            n += 1;
        }
    }
    (max, (sum_sq / n.max(1) as f64).sqrt())
}

/// The errors `(orthonormality, entry)` of the rotation accumulated over `steps` steps.
pub fn drift(steps: u32, f32_arithmetic: bool, renormalize: bool) -> (f64, f64) {
    let step = DMat3::from_axis_angle(DRIFT_AXIS, DRIFT_STEP_DEG.to_radians());
    let (m, orthonormality) = if f32_arithmetic {
        let m = drift_f32(step.as_mat3(), steps, renormalize);
        (m.as_dmat3(), orthonormality_error_f32(&m))
    } else {
        let m = drift_f64(step, steps, renormalize);
        (m, orthonormality_error(&m))
    };
    let angle = (f64::from(steps) * DRIFT_STEP_DEG)
        .rem_euclid(360.0)
        .to_radians();
    let exact = DMat3::from_axis_angle(DRIFT_AXIS, angle);
    let entry = (m - exact)
        .to_cols_array()
        .iter()
        .fold(0.0f64, |worst, e| worst.max(e.abs()));
    (orthonormality, entry)
}

fn drift_f64(step: DMat3, steps: u32, renormalize: bool) -> DMat3 {
    let mut m = DMat3::IDENTITY;
    for i in 1..=steps {
        m *= step;
        if renormalize && i % RENORMALIZE_EVERY == 0 {
            m = reorthonormalize(&m);
        }
    }
    m
}

fn drift_f32(step: Mat3, steps: u32, renormalize: bool) -> Mat3 {
    let mut m = Mat3::IDENTITY;
    for i in 1..=steps {
        m *= step;
        if renormalize && i % RENORMALIZE_EVERY == 0 {
            m = reorthonormalize_f32(&m);
        }
    }
    m
}

/// The drift variants: (name, `f32`, re-orthonormalized).
pub const DRIFT_VARIANTS: [(&str, bool, bool); 4] = [
    ("f32 rotation", true, false),
    ("f64 rotation", false, false),
    ("f32 rotation, Gram–Schmidt every 100", true, true),
    ("f64 rotation, Gram–Schmidt every 100", false, true),
];

pub(super) fn offers(quick: bool) -> Vec<Offer> {
    let (count, steps) = if quick {
        (20_000, 10_000)
    } else {
        (200_000, 100_000)
    };
    let mut offers: Vec<Offer> = [true, false]
        .into_iter()
        .map(|f32_arithmetic| {
            Offer::new(
                product_name(f32_arithmetic),
                once(move || Some(prepare_product(f32_arithmetic, count))),
            )
        })
        .collect();
    offers.extend(DRIFT_VARIANTS.map(|(name, f32_arithmetic, renormalize)| {
        Offer::new(
            name,
            once(move || Some(prepare_drift(name, f32_arithmetic, renormalize, steps))),
        )
    }));
    offers
}

fn product_name(f32_arithmetic: bool) -> &'static str {
    if f32_arithmetic {
        "f32 product"
    } else {
        "f64 product"
    }
}

/// The product of [`product_workload`]'s matrix with its `count` points, in `f32` or `f64`,
/// with its error against the double-double reference.
fn prepare_product(f32_arithmetic: bool, count: usize) -> Variant {
    let (m, points) = product_workload(count, 0x7_2a45);
    let m32: Mat4 = m.as_mat4();
    let apply = move |points: &[Vec3], out: &mut [DVec3]| {
        for (o, p) in out.iter_mut().zip(points) {
            *o = if f32_arithmetic {
                m32.transform_point3(*p).as_dvec3()
            } else {
                m.transform_point3(p.as_dvec3())
            };
        }
    };
    let mut out = vec![DVec3::ZERO; points.len()];
    apply(&points, &mut out);
    let (max, rms) = product_error(&m, &points, &out);
    let items = points.len() as u64;
    let error = vec![("max_error", max), ("rms_error", rms)];
    Variant::new(product_name(f32_arithmetic), items, error, move || {
        apply(&points, &mut out);
        out[0]
    })
}

/// `steps` rotations by [`DRIFT_STEP_DEG`], with the drift they accumulate.
fn prepare_drift(
    name: &'static str,
    f32_arithmetic: bool,
    renormalize: bool,
    steps: u32,
) -> Variant {
    let (orthonormality, entry) = drift(steps, f32_arithmetic, renormalize);
    let error = vec![
        ("orthonormality_error", orthonormality),
        ("entry_error", entry),
    ];
    let step = DMat3::from_axis_angle(DRIFT_AXIS, DRIFT_STEP_DEG.to_radians());
    let items = u64::from(steps);
    if f32_arithmetic {
        let step = step.as_mat3();
        Variant::new(name, items, error, move || {
            drift_f32(step, steps, renormalize)
        })
    } else {
        Variant::new(name, items, error, move || {
            drift_f64(step, steps, renormalize)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn double_double_recovers_what_f64_rounds_away() {
        // 1 + 2⁻⁶⁰ is not an f64, but hi + lo holds it.
        let m = DMat4::from_translation(DVec3::new(1.0, 0.0, 0.0));
        let tiny = 2f64.powi(-60);
        let [(hi, lo), _, _] = reference_point(&m, DVec3::new(tiny, 0.0, 0.0));
        assert_eq!((hi, lo), (1.0, tiny));
    }
}
