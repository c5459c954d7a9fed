//! The basic transformations of the notes' Figure 5 as 4×4 matrices, in `f64` and `f32`, their
//! inverses, and the numerical health of rotations (notes §3.2).
//!
//! Convention: right-handed axes, column vectors (`M * p`), and a positive angle turns a point
//! counterclockwise when seen looking down the axis toward the origin: `Rz(90°)` takes x to y,
//! `Rx(90°)` takes y to z and `Ry(90°)` takes z to x. The notes' X and Z rotations are exactly
//! these; their Y rotation has the opposite sign ([`notes_rotation_y_deg`]) and their scale
//! matrix a 0 in the bottom-right corner ([`notes_scale`]): see docs/errata.md, §3.
//!
//! Angles are in degrees. Multiples of 90° give exact 0 and ±1 entries (reduced before the
//! trigonometry), so `Rz(90°)` prints as 0/±1 rather than `6.1e-17`.
//!
//! Rotations are orthonormal (`RᵀR = I`, det 1), but a product of many of them in floating point
//! drifts away; [`rotation_drift`] measures how fast in `f32` and `f64` and what
//! [`reorthonormalize`] (Gram–Schmidt) does about it.

use glam::{DMat3, DMat4, DVec3, DVec4, Mat3, Mat4, Vec3, Vec4};

use crate::work::{Step, Task};

/// The matrix whose rows are `rows`, as the notes write matrices (glam stores columns).
pub fn from_rows(rows: [[f64; 4]; 4]) -> DMat4 {
    DMat4::from_cols_array_2d(&rows).transpose()
}

/// The rows of `m`, as the notes write matrices.
pub fn rows(m: &DMat4) -> [[f64; 4]; 4] {
    m.transpose().to_cols_array_2d()
}

/// `(sin θ, cos θ)` of an angle in degrees, exact at multiples of 90°.
fn sin_cos_deg(angle_deg: f64) -> (f64, f64) {
    let r = angle_deg.rem_euclid(360.0);
    // `rem_euclid` is exact, so an angle that is a multiple of 90° lands exactly on one of these.
    match r {
        0.0 => (0.0, 1.0),
        90.0 => (1.0, 0.0),
        180.0 => (0.0, -1.0),
        270.0 => (-1.0, 0.0),
        _ => r.to_radians().sin_cos(),
    }
}

/// The identity: changes nothing.
pub fn identity() -> DMat4 {
    DMat4::IDENTITY
}

/// Translation by `t`: a point `p` goes to `p + t`; vectors (w = 0) are unchanged.
pub fn translation(t: DVec3) -> DMat4 {
    DMat4::from_cols(DVec4::X, DVec4::Y, DVec4::Z, t.extend(1.0))
}

/// Scaling by `s`: x is multiplied by `s_x`, and so on. The bottom-right entry is 1 (not the
/// notes' 0, [`notes_scale`]).
pub fn scale(s: DVec3) -> DMat4 {
    DMat4::from_diagonal(s.extend(1.0))
}

/// Figure 5's scale matrix as printed, with 0 in the bottom-right corner: it sends every point
/// to `w = 0`, a direction, so it is singular and not a scaling of points at all.
pub fn notes_scale(s: DVec3) -> DMat4 {
    DMat4::from_diagonal(s.extend(0.0))
}

/// Rotation by `angle_deg` about the x axis (y toward z).
pub fn rotation_x_deg(angle_deg: f64) -> DMat4 {
    let (s, c) = sin_cos_deg(angle_deg);
    from_rows([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, c, -s, 0.0],
        [0.0, s, c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// Rotation by `angle_deg` about the y axis (z toward x), counterclockwise as the other two.
pub fn rotation_y_deg(angle_deg: f64) -> DMat4 {
    let (s, c) = sin_cos_deg(angle_deg);
    from_rows([
        [c, 0.0, s, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [-s, 0.0, c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// Figure 5's Y rotation as printed: `−sin θ` top right, which turns x toward z, i.e. a
/// clockwise rotation by θ (equal to [`rotation_y_deg`] of `−θ`).
pub fn notes_rotation_y_deg(angle_deg: f64) -> DMat4 {
    let (s, c) = sin_cos_deg(angle_deg);
    from_rows([
        [c, 0.0, -s, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [s, 0.0, c, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// Rotation by `angle_deg` about the z axis (x toward y).
pub fn rotation_z_deg(angle_deg: f64) -> DMat4 {
    let (s, c) = sin_cos_deg(angle_deg);
    from_rows([
        [c, -s, 0.0, 0.0],
        [s, c, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ])
}

/// [`identity`] in `f32`.
pub fn identity_f32() -> Mat4 {
    Mat4::IDENTITY
}

/// [`translation`] in `f32`.
pub fn translation_f32(t: Vec3) -> Mat4 {
    Mat4::from_cols(Vec4::X, Vec4::Y, Vec4::Z, t.extend(1.0))
}

/// [`scale`] in `f32`.
pub fn scale_f32(s: Vec3) -> Mat4 {
    Mat4::from_diagonal(s.extend(1.0))
}

/// `(sin θ, cos θ)` in `f32`: reduced and evaluated in `f64`, then rounded once, so the `f32`
/// matrices are the `f64` ones correctly rounded.
fn sin_cos_deg_f32(angle_deg: f32) -> (f32, f32) {
    let (s, c) = sin_cos_deg(f64::from(angle_deg));
    (s as f32, c as f32)
}

/// [`rotation_x_deg`] in `f32`.
pub fn rotation_x_deg_f32(angle_deg: f32) -> Mat4 {
    let (s, c) = sin_cos_deg_f32(angle_deg);
    Mat4::from_cols(
        Vec4::X,
        Vec4::new(0.0, c, s, 0.0),
        Vec4::new(0.0, -s, c, 0.0),
        Vec4::W,
    )
}

/// [`rotation_y_deg`] in `f32`.
pub fn rotation_y_deg_f32(angle_deg: f32) -> Mat4 {
    let (s, c) = sin_cos_deg_f32(angle_deg);
    Mat4::from_cols(
        Vec4::new(c, 0.0, -s, 0.0),
        Vec4::Y,
        Vec4::new(s, 0.0, c, 0.0),
        Vec4::W,
    )
}

/// [`rotation_z_deg`] in `f32`.
pub fn rotation_z_deg_f32(angle_deg: f32) -> Mat4 {
    let (s, c) = sin_cos_deg_f32(angle_deg);
    Mat4::from_cols(
        Vec4::new(c, s, 0.0, 0.0),
        Vec4::new(-s, c, 0.0, 0.0),
        Vec4::Z,
        Vec4::W,
    )
}

/// How far `M·M⁻¹` and `M⁻¹·M` may be from `I` (largest entry, the translation column's entries
/// relative to `1 + |t|`) for [`try_inverse`] to accept `M⁻¹`.
pub const INVERSE_TOLERANCE: f64 = 1e-9;

/// The inverse of `m`, or `None` when `m` is singular, too close to singular for the inverse to
/// be trusted, or not finite.
///
/// The criterion is the residual: the inverse is computed (cofactors) and accepted only if it is
/// finite and both `M·M⁻¹` and `M⁻¹·M` are within [`INVERSE_TOLERANCE`] of `I` in every entry,
/// where the top three entries of the last column are first divided by `1 + |t|`, `|t|` being
/// the largest translation component of `M` or of `M⁻¹`. Those entries are lengths: the
/// translation column of `M·M⁻¹` is `A·t' + t`, which rounds by about `ε·|t|` even for an exact
/// rigid motion, so `T(10⁹, 0, 0)·Rz(33°)` would fail an absolute test (its residual there is
/// about 10⁻⁷). The other twelve entries have no units and are tested as they are. That is
/// scale-aware in the way that matters for homogeneous matrices: a far translation (determinant
/// 1, norm 10⁹) is accepted, a scale by 10⁻²⁰ too (its inverse is exact), while a matrix whose
/// inverse rounding has spoiled (condition number of the linear part beyond about 10⁶–10⁷ in
/// general position) is refused, because that spoils the unitless entries. A determinant
/// threshold could not do both: `det` of a homogeneous matrix mixes the units of its linear part
/// and of its translation column.
pub fn try_inverse(m: &DMat4) -> Option<DMat4> {
    if !m.is_finite() {
        return None;
    }
    let det = m.determinant();
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let inverse = m.inverse();
    if !inverse.is_finite() {
        return None;
    }
    let reach = 1.0 + m.w_axis.truncate().abs().max_element();
    let reach = reach.max(1.0 + inverse.w_axis.truncate().abs().max_element());
    let residual = |product: DMat4| {
        let mut error = product - DMat4::IDENTITY;
        error.w_axis = (error.w_axis.truncate() / reach).extend(error.w_axis.w);
        error
            .to_cols_array()
            .iter()
            .fold(0.0_f64, |worst, e| worst.max(e.abs()))
    };
    let worst = residual(*m * inverse).max(residual(inverse * *m));
    (worst <= INVERSE_TOLERANCE).then_some(inverse)
}

/// The largest entry of `|MᵀM − I|`: 0 for an exact rotation or reflection; NaN-free (∞ for a
/// non-finite matrix).
pub fn orthonormality_error(m: &DMat3) -> f64 {
    if !m.is_finite() {
        return f64::INFINITY;
    }
    (m.transpose() * *m - DMat3::IDENTITY)
        .to_cols_array()
        .iter()
        .fold(0.0_f64, |worst, e| worst.max(e.abs()))
}

/// [`orthonormality_error`] of an `f32` matrix, measured in `f64` so that the measurement adds
/// no `f32` rounding of its own.
pub fn orthonormality_error_f32(m: &Mat3) -> f64 {
    orthonormality_error(&m.as_dmat3())
}

/// The rotation nearest in spirit to `m` by Gram–Schmidt on its columns: the first column is
/// normalized, the second made perpendicular to it and normalized, and the third is their cross
/// product, so the result is always a rotation (det +1). A zero, parallel or non-finite column
/// is replaced by a perpendicular axis, so even a degenerate input gives a rotation, never NaN.
pub fn reorthonormalize(m: &DMat3) -> DMat3 {
    let x = m.x_axis.try_normalize().unwrap_or(DVec3::X);
    let y = (m.y_axis - m.y_axis.dot(x) * x)
        .try_normalize()
        .unwrap_or_else(|| x.any_orthonormal_vector());
    DMat3::from_cols(x, y, x.cross(y))
}

/// [`reorthonormalize`] in `f32`.
pub fn reorthonormalize_f32(m: &Mat3) -> Mat3 {
    let x = m.x_axis.try_normalize().unwrap_or(Vec3::X);
    let y = (m.y_axis - m.y_axis.dot(x) * x)
        .try_normalize()
        .unwrap_or_else(|| x.any_orthonormal_vector());
    Mat3::from_cols(x, y, x.cross(y))
}

/// The fixed, skew axis about which [`rotation_drift`] turns: not along any coordinate axis, so
/// every entry of the matrix takes part in the rounding.
pub const DRIFT_AXIS: DVec3 = DVec3::new(
    0.267_261_241_912_424_4,
    0.534_522_483_824_848_8,
    0.801_783_725_737_273_2,
);

/// How far a composed rotation has drifted from orthonormality ([`orthonormality_error`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriftReport {
    /// The error of the `f32` product after the last step.
    pub f32_error: f64,
    /// The error of the `f64` product after the last step.
    pub f64_error: f64,
    /// The largest `f32` error seen after any step.
    pub f32_max_error: f64,
    /// The largest `f64` error seen after any step.
    pub f64_max_error: f64,
}

/// Composes `steps` rotations by `step_deg` about [`DRIFT_AXIS`] in `f32` and in `f64`, one
/// multiplication each (as an animation that accumulates its orientation would), optionally
/// re-orthonormalizing every `renormalize_every` steps (`Some(0)` means never), and reports the
/// orthonormality error. Costs O(`steps`); 10⁶ steps take a few milliseconds.
pub fn rotation_drift(steps: u32, step_deg: f64, renormalize_every: Option<u32>) -> DriftReport {
    let mut drift = Drift::new(steps, step_deg, renormalize_every);
    drift.advance(steps);
    drift.report
}

/// [`rotation_drift`] in progress, resumable: as a [`Task`] it composes
/// [`Drift::ROTATIONS_PER_STEP`] rotations per step.
#[derive(Clone, Debug)]
pub struct Drift {
    step64: DMat3,
    step32: Mat3,
    every: Option<u32>,
    m64: DMat3,
    m32: Mat3,
    done: u32,
    steps: u32,
    report: DriftReport,
}

impl Drift {
    /// About a millisecond of work in a browser.
    pub const ROTATIONS_PER_STEP: u32 = 20_000;

    /// The experiment of [`rotation_drift`], nothing composed yet.
    pub fn new(steps: u32, step_deg: f64, renormalize_every: Option<u32>) -> Drift {
        let step64 = DMat3::from_axis_angle(DRIFT_AXIS, step_deg.to_radians());
        Drift {
            step64,
            step32: step64.as_mat3(),
            every: renormalize_every.filter(|&n| n > 0),
            m64: DMat3::IDENTITY,
            m32: Mat3::IDENTITY,
            done: 0,
            steps,
            report: DriftReport {
                f32_error: 0.0,
                f64_error: 0.0,
                f32_max_error: 0.0,
                f64_max_error: 0.0,
            },
        }
    }

    /// Composes up to `count` more rotations, stopping at the experiment's `steps`.
    pub fn advance(&mut self, count: u32) {
        let end = self.done.saturating_add(count).min(self.steps);
        let report = &mut self.report;
        for i in self.done + 1..=end {
            self.m64 *= self.step64;
            self.m32 *= self.step32;
            if self.every.is_some_and(|n| i % n == 0) {
                self.m64 = reorthonormalize(&self.m64);
                self.m32 = reorthonormalize_f32(&self.m32);
            }
            report.f64_error = orthonormality_error(&self.m64);
            report.f32_error = orthonormality_error_f32(&self.m32);
            report.f64_max_error = report.f64_max_error.max(report.f64_error);
            report.f32_max_error = report.f32_max_error.max(report.f32_error);
        }
        self.done = end;
    }
}

impl Task for Drift {
    type Output = DriftReport;

    fn step(&mut self) -> Step<DriftReport> {
        self.advance(Drift::ROTATIONS_PER_STEP);
        if self.done == self.steps {
            Step::Done(self.report)
        } else {
            Step::Pending(self.done as f32 / self.steps as f32)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn drift_in_batches_is_drift_in_one_go() {
        let whole = rotation_drift(50_000, 1.0, Some(100));
        let mut task = Drift::new(50_000, 1.0, Some(100));
        let mut steps = 0;
        let sliced = crate::work::run(&mut task, |_| {
            steps += 1;
            true
        });
        assert_eq!(sliced, Some(whole));
        assert_eq!(steps, 2, "50,000 rotations in batches of 20,000");
    }

    #[test]
    fn rows_are_the_notes_order() {
        let m = from_rows([
            [1.0, 2.0, 3.0, 4.0],
            [5.0, 6.0, 7.0, 8.0],
            [9.0, 10.0, 11.0, 12.0],
            [13.0, 14.0, 15.0, 16.0],
        ]);
        assert_eq!(m.row(0), DVec4::new(1.0, 2.0, 3.0, 4.0));
        assert_eq!(m.col(0), DVec4::new(1.0, 5.0, 9.0, 13.0));
        assert_eq!(from_rows(rows(&m)), m);
    }

    #[test]
    fn quarter_turns_are_exact_and_counterclockwise() {
        let apply = |m: DMat4, v: DVec3| (m * v.extend(0.0)).truncate();
        assert_eq!(apply(rotation_z_deg(90.0), DVec3::X), DVec3::Y);
        assert_eq!(apply(rotation_x_deg(90.0), DVec3::Y), DVec3::Z);
        assert_eq!(apply(rotation_y_deg(90.0), DVec3::Z), DVec3::X);
        assert_eq!(apply(rotation_y_deg(-270.0), DVec3::Z), DVec3::X);
        assert_eq!(apply(notes_rotation_y_deg(90.0), DVec3::X), DVec3::Z);
        // glam's rotations follow the same convention.
        let glam_y = DMat4::from_rotation_y(37f64.to_radians());
        assert!(rotation_y_deg(37.0).abs_diff_eq(glam_y, 1e-15));
        assert!(notes_rotation_y_deg(37.0).abs_diff_eq(rotation_y_deg(-37.0), 1e-15));
    }

    #[test]
    fn translation_moves_points_not_vectors() {
        let t = translation(DVec3::new(1.0, 2.0, 3.0));
        assert_eq!(
            t * DVec4::new(1.0, 1.0, 1.0, 1.0),
            DVec4::new(2.0, 3.0, 4.0, 1.0)
        );
        assert_eq!(
            t * DVec4::new(1.0, 1.0, 1.0, 0.0),
            DVec4::new(1.0, 1.0, 1.0, 0.0)
        );
        assert_eq!(t.row(0), DVec4::new(1.0, 0.0, 0.0, 1.0));
    }

    #[test]
    fn the_notes_scale_loses_w() {
        let p = DVec4::new(1.0, 1.0, 1.0, 1.0);
        assert_eq!(
            notes_scale(DVec3::splat(2.0)) * p,
            DVec4::new(2.0, 2.0, 2.0, 0.0)
        );
        assert_eq!(scale(DVec3::splat(2.0)) * p, DVec4::new(2.0, 2.0, 2.0, 1.0));
        assert_eq!(try_inverse(&notes_scale(DVec3::splat(2.0))), None);
    }

    #[test]
    fn inverses_are_refused_when_singular_or_not_finite() {
        assert_eq!(try_inverse(&scale(DVec3::new(0.0, 1.0, 1.0))), None);
        assert_eq!(try_inverse(&scale(DVec3::new(f64::NAN, 1.0, 1.0))), None);
        assert_eq!(
            try_inverse(&translation(DVec3::new(f64::INFINITY, 0.0, 0.0))),
            None
        );
        let far = translation(DVec3::new(1e9, -3e9, 7.0));
        assert_eq!(
            try_inverse(&far),
            Some(translation(DVec3::new(-1e9, 3e9, -7.0)))
        );
        assert!(try_inverse(&scale(DVec3::new(1e-20, 1.0, 1.0))).is_some());
        // Rank 3 up to rounding: the rows (1, 2, 3), (4, 5, 6), (7, 8, 9) are dependent.
        let nearly = from_rows([
            [1.0, 2.0, 3.0, 0.0],
            [4.0, 5.0, 6.0, 0.0],
            [7.0, 8.0, 9.0 + 1e-14, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ]);
        assert_eq!(try_inverse(&nearly), None);
    }

    #[test]
    fn a_far_rigid_motion_is_invertible() {
        for distance in [1e9, 1e12, -1e15] {
            let m = translation(DVec3::new(distance, 0.0, 0.0)) * rotation_z_deg(33.0);
            let inverse = try_inverse(&m).expect("an exact rigid motion");
            let back = inverse * DVec4::new(distance, 0.0, 0.0, 1.0);
            assert!(back.truncate().length() <= 1e-15 * distance.abs(), "{back}");
        }
        // Far away does not hide a singular or nearly singular linear part.
        let flat = translation(DVec3::new(1e9, 0.0, 0.0)) * scale(DVec3::new(0.0, 1.0, 1.0));
        assert_eq!(try_inverse(&flat), None);
        let nearly = translation(DVec3::new(1e9, 2.0, 3.0))
            * from_rows([
                [1.0, 2.0, 3.0, 0.0],
                [4.0, 5.0, 6.0, 0.0],
                [7.0, 8.0, 9.0 + 1e-14, 0.0],
                [0.0, 0.0, 0.0, 1.0],
            ]);
        assert_eq!(try_inverse(&nearly), None);
    }

    #[test]
    fn f32_twins_round_the_f64_matrices() {
        for angle in [0.0_f32, 12.5, 90.0, -135.0, 400.0] {
            let a = f64::from(angle);
            assert_eq!(rotation_x_deg_f32(angle), rotation_x_deg(a).as_mat4());
            assert_eq!(rotation_y_deg_f32(angle), rotation_y_deg(a).as_mat4());
            assert_eq!(rotation_z_deg_f32(angle), rotation_z_deg(a).as_mat4());
        }
        let v = Vec3::new(1.5, -2.0, 0.25);
        assert_eq!(translation_f32(v), translation(v.as_dvec3()).as_mat4());
        assert_eq!(scale_f32(v), scale(v.as_dvec3()).as_mat4());
        assert_eq!(identity_f32(), identity().as_mat4());
    }

    #[test]
    fn reorthonormalize_always_gives_a_rotation() {
        for m in [
            DMat3::ZERO,
            DMat3::from_cols(DVec3::X, DVec3::X, DVec3::Z),
            DMat3::from_cols(DVec3::splat(f64::NAN), DVec3::Y, DVec3::Z),
            DMat3::from_cols(
                DVec3::new(2.0, 0.1, 0.0),
                DVec3::new(0.0, 3.0, 0.2),
                DVec3::Z,
            ),
        ] {
            let r = reorthonormalize(&m);
            assert!(orthonormality_error(&r) < 1e-15, "{m:?}");
            assert!((r.determinant() - 1.0).abs() < 1e-15);
            let r32 = reorthonormalize_f32(&m.as_mat3());
            assert!(orthonormality_error_f32(&r32) < 1e-6, "{m:?}");
        }
        assert_eq!(
            orthonormality_error(&DMat3::from_diagonal(DVec3::splat(f64::NAN))),
            f64::INFINITY
        );
    }

    #[test]
    fn the_drift_axis_is_a_unit_vector() {
        assert!((DRIFT_AXIS.length() - 1.0).abs() < 1e-15);
        assert!((DRIFT_AXIS - DVec3::new(1.0, 2.0, 3.0).normalize()).length() < 1e-15);
    }
}
