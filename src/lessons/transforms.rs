//! The Transforms lesson's state and what it derives from it, without any GUI (notes, section 3).
//!
//! The state is a stack of steps `S1, S2, …, Sn` whose product `M = S1·S2·…·Sn` is the
//! transformation, plus the inputs of the affine-space demos. Two readings of the product, both
//! from the notes:
//!
//! - **points** ([`Reading::Points`]): `Mp = S1(S2(…(Sn p)))`, so the factors act on the point
//!   from right to left — `TR` rotates and then translates;
//! - **frames** ([`Reading::Frames`]): the coordinate frame is moved by `S1`, then by `S2` in the
//!   new frame, and so on, left to right — `TR` first moves the frame along, then rotates it.
//!
//! Both end at the same picture; [`TransformLesson::animation`] gives the partial products for
//! either. The inverse follows the law `(S1·S2)⁻¹ = S2⁻¹·S1⁻¹` ([`TransformLesson::inverse_report`]).

use glam::{DMat4, DVec3, DVec4};
use serde::{Deserialize, Serialize};

use super::{Preset, Reasoning};
use crate::space::affine::{Point, Vector};
use crate::space::expr::Factor;
use crate::space::transform::{from_rows, notes_rotation_y_deg, notes_scale, rows, try_inverse};

/// One basic transformation, with its parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum StepKind {
    /// Translation by `t`.
    Translate {
        /// The vector added to points.
        t: [f64; 3],
    },
    /// Rotation about the x axis.
    RotateX {
        /// Counterclockwise, in degrees.
        angle_deg: f64,
    },
    /// Rotation about the y axis.
    RotateY {
        /// Counterclockwise (z toward x), in degrees.
        angle_deg: f64,
    },
    /// Rotation about the z axis.
    RotateZ {
        /// Counterclockwise (x toward y), in degrees.
        angle_deg: f64,
    },
    /// Scaling of each axis.
    Scale {
        /// The factors for x, y, z.
        s: [f64; 3],
    },
    /// A free 4×4 matrix.
    Matrix {
        /// Row by row, as the notes write matrices.
        rows: [[f64; 4]; 4],
    },
}

impl StepKind {
    /// The step as a factor of the product notation: its matrix, symbol and label
    /// (`format!("{:.3}", kind.factor())`) are the factor's.
    pub fn factor(&self) -> Factor {
        match self {
            StepKind::Translate { t } => Factor::Translate(DVec3::from_array(*t)),
            StepKind::RotateX { angle_deg } => Factor::RotateX(*angle_deg),
            StepKind::RotateY { angle_deg } => Factor::RotateY(*angle_deg),
            StepKind::RotateZ { angle_deg } => Factor::RotateZ(*angle_deg),
            StepKind::Scale { s } => Factor::Scale(DVec3::from_array(*s)),
            StepKind::Matrix { rows } => Factor::Matrix(from_rows(*rows)),
        }
    }

    /// The step a factor is, or `None` for the one factor that is not a step (`P(d)`, the
    /// Viewing lesson's).
    pub fn from_factor(factor: Factor) -> Option<StepKind> {
        Some(match factor {
            Factor::Translate(t) => StepKind::Translate { t: t.to_array() },
            Factor::Scale(s) => StepKind::Scale { s: s.to_array() },
            Factor::RotateX(angle_deg) => StepKind::RotateX { angle_deg },
            Factor::RotateY(angle_deg) => StepKind::RotateY { angle_deg },
            Factor::RotateZ(angle_deg) => StepKind::RotateZ { angle_deg },
            Factor::Matrix(m) => StepKind::Matrix { rows: rows(&m) },
            Factor::Perspective(_) => return None,
        })
    }

    /// The step's 4×4 matrix (right-handed, counterclockwise).
    pub fn matrix(&self) -> DMat4 {
        self.factor().matrix()
    }

    /// The matrix as Figure 5 prints it, where that differs from [`StepKind::matrix`]: the scale
    /// (0 in the corner) and the Y rotation (the opposite sign). `None` for the other steps.
    pub fn notes_matrix(&self) -> Option<DMat4> {
        match self {
            StepKind::Scale { s } => Some(notes_scale(DVec3::from_array(*s))),
            StepKind::RotateY { angle_deg } => Some(notes_rotation_y_deg(*angle_deg)),
            _ => None,
        }
    }

    /// Why this step cannot be inverted, or `None` if it can.
    fn singular_reason(&self) -> Option<String> {
        if let StepKind::Scale { s } = self {
            let zero: Vec<&str> = ["x", "y", "z"]
                .into_iter()
                .zip(s)
                .filter(|&(_, &f)| f == 0.0)
                .map(|(axis, _)| axis)
                .collect();
            if !zero.is_empty() {
                return Some(format!(
                    "{:.3} scales {} by 0: the product is not invertible",
                    self.factor(),
                    zero.join(" and ")
                ));
            }
        }
        try_inverse(&self.matrix()).is_none().then(|| {
            let det = self.matrix().determinant();
            format!(
                "{:.3} is singular or nearly so (determinant {}): the product is not invertible",
                self.factor(),
                if det == 0.0 {
                    "0".to_owned()
                } else {
                    format!("{det:.3e}")
                }
            )
        })
    }
}

/// The steps the "add step" menu offers, with neutral-looking defaults.
pub fn templates() -> Vec<StepKind> {
    vec![
        StepKind::Translate { t: [1.0, 0.0, 0.0] },
        StepKind::RotateX { angle_deg: 30.0 },
        StepKind::RotateY { angle_deg: 30.0 },
        StepKind::RotateZ { angle_deg: 30.0 },
        StepKind::Scale { s: [2.0, 1.0, 1.0] },
        StepKind::Matrix {
            rows: rows(&DMat4::IDENTITY),
        },
    ]
}

/// One entry of the stack.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Step {
    /// What it does.
    pub kind: StepKind,
    /// Whether it takes part in the product.
    pub enabled: bool,
}

impl Step {
    /// An enabled step.
    pub fn new(kind: StepKind) -> Step {
        Step {
            kind,
            enabled: true,
        }
    }
}

/// How the product is read (and animated).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Reading {
    /// The factors act on the point from right to left.
    #[default]
    Points,
    /// The factors move the coordinate frame from left to right.
    Frames,
}

/// The object shown in the preview.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Object {
    /// An asymmetric letter F in the xy plane, so that rotations and mirrorings are visible.
    #[default]
    LetterF,
    /// The unit cube `[0, 1]³` with coloured x, y, z axes, in an orbit view.
    Cube,
}

/// How close to 90° (in radians, about) the angle between `u` and `v` must be to be marked
/// orthogonal.
pub const ORTHOGONAL_TOLERANCE: f64 = 1e-3;

/// The lesson as the student left it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TransformLesson {
    /// `S1, …, Sn`, in written order.
    pub steps: Vec<Step>,
    /// What the preview shows.
    pub object: Object,
    /// A point `p = (x, y, z, 1)` traced through the product.
    pub point: [f64; 3],
    /// A vector `(x, y, z, 0)` with which to compare the point.
    pub vector: [f64; 3],
    /// `P` of the affine combination (2D).
    pub p: [f64; 2],
    /// `Q` of the affine combination (2D).
    pub q: [f64; 2],
    /// α of `P + α(Q − P)`.
    pub alpha: f64,
    /// `u` of the inner-product demo (2D, from the origin).
    pub u: [f64; 2],
    /// `v` of the inner-product demo.
    pub v: [f64; 2],
    /// Show the product in reversed order beside it (TR beside RT).
    pub compare_reversed: bool,
}

impl Default for TransformLesson {
    /// The notes' example: `T`, a translation along x, then `Rz`.
    fn default() -> Self {
        TransformLesson {
            steps: vec![
                Step::new(StepKind::Translate { t: [3.0, 0.0, 0.0] }),
                Step::new(StepKind::RotateZ { angle_deg: 30.0 }),
            ],
            object: Object::LetterF,
            point: [1.0, 1.0, 0.0],
            vector: [1.0, 1.0, 0.0],
            p: [-2.0, -1.0],
            q: [2.0, 1.5],
            alpha: 0.25,
            u: [2.0, 0.5],
            v: [0.5, 2.0],
            compare_reversed: false,
        }
    }
}

/// The inverse of the product, computed twice.
#[derive(Clone, Debug, PartialEq)]
pub struct InverseReport {
    /// `M⁻¹` from the product; `None` if it is not invertible.
    pub product_inverse: Option<DMat4>,
    /// `Sn⁻¹·…·S1⁻¹`; `None` if some step is not invertible.
    pub factor_inverses: Option<DMat4>,
    /// The law for this product, e.g. "(T·Rz)⁻¹ = Rz⁻¹·T⁻¹".
    pub label: String,
    /// The largest entry of the difference of the two inverses, when both exist.
    pub max_difference: Option<f64>,
    /// Why the product is not invertible, naming the step, or `None` when it is.
    pub singular: Option<String>,
}

/// The inner-product demo's numbers for `u` and `v`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InnerProduct {
    /// `u·v`.
    pub dot: f64,
    /// `‖u‖`.
    pub length_u: f64,
    /// `‖v‖`.
    pub length_v: f64,
    /// The angle between them in degrees; `None` if either is the zero vector.
    pub angle_deg: Option<f64>,
    /// Whether they are orthogonal within [`ORTHOGONAL_TOLERANCE`] (never for a zero vector).
    pub orthogonal: bool,
}

fn symbols<'a>(steps: impl Iterator<Item = &'a Step>, suffix: &str) -> Vec<String> {
    steps
        .map(|s| format!("{}{suffix}", s.kind.factor().symbol()))
        .collect()
}

fn product_of<'a>(steps: impl Iterator<Item = &'a Step>) -> DMat4 {
    steps.fold(DMat4::IDENTITY, |m, s| m * s.kind.matrix())
}

impl TransformLesson {
    /// The steps in the product, left to right: those not left out.
    pub fn enabled(&self) -> impl DoubleEndedIterator<Item = &Step> + ExactSizeIterator + Clone {
        self.steps
            .iter()
            .filter(|s| s.enabled)
            .collect::<Vec<_>>()
            .into_iter()
    }

    /// `M = S1·S2·…·Sn` over the enabled steps, in written order.
    pub fn product(&self) -> DMat4 {
        product_of(self.enabled())
    }

    /// The product written out with symbols, e.g. "T·Rz"; "I" when no step is enabled.
    pub fn product_label(&self) -> String {
        let names = symbols(self.enabled(), "");
        if names.is_empty() {
            "I".to_owned()
        } else {
            names.join("·")
        }
    }

    /// The steps in reversed order (RT for TR), for the side-by-side comparison.
    pub fn reversed(&self) -> Vec<Step> {
        self.steps.iter().rev().cloned().collect()
    }

    /// The partial product after `k` of the `n` enabled factors in `reading` (the rightmost `k`
    /// for points, the leftmost `k` for frames; `k > n` is `n`) and its label ("I" for none).
    pub fn animation(&self, reading: Reading, k: usize) -> (DMat4, String) {
        let steps: Vec<&Step> = self.enabled().collect();
        let k = k.min(steps.len());
        let part = match reading {
            Reading::Points => &steps[steps.len() - k..],
            Reading::Frames => &steps[..k],
        };
        let names = symbols(part.iter().copied(), "");
        let label = if names.is_empty() {
            "I".to_owned()
        } else {
            names.join("·")
        };
        (product_of(part.iter().copied()), label)
    }

    /// `p`, then `p` after each factor from the right: ("p", p), ("Rz·p", Rz p),
    /// ("T·Rz·p", T Rz p).
    pub fn point_trace(&self) -> Vec<(String, DVec4)> {
        let mut h = Point(DVec3::from_array(self.point)).homogeneous();
        let mut label = "p".to_owned();
        let mut trace = vec![(label.clone(), h)];
        for step in self.enabled().rev() {
            h = step.kind.matrix() * h;
            label = format!("{}·{label}", step.kind.factor().symbol());
            trace.push((label.clone(), h));
        }
        trace
    }

    /// `M·(x, y, z, 1)` and `M·(x, y, z, 0)` for the lesson's point and vector (same xyz): a
    /// translation moves the first and leaves the second alone.
    pub fn apply_to_point_and_vector(&self) -> (DVec4, DVec4) {
        let m = self.product();
        (
            m * Point(DVec3::from_array(self.point)).homogeneous(),
            m * Vector(DVec3::from_array(self.vector)).homogeneous(),
        )
    }

    /// The inverse of the product, directly and as `Sn⁻¹·…·S1⁻¹`, with the law written out and
    /// a message naming the culprit when it does not exist.
    pub fn inverse_report(&self) -> InverseReport {
        let product = self.product();
        let product_inverse = try_inverse(&product);
        let factor_inverses = self.enabled().rev().try_fold(DMat4::IDENTITY, |m, s| {
            try_inverse(&s.kind.matrix()).map(|inverse| m * inverse)
        });
        let names = symbols(self.enabled(), "");
        let label = if names.is_empty() {
            "I⁻¹ = I".to_owned()
        } else if names.len() == 1 {
            format!("{}⁻¹", names[0])
        } else {
            format!(
                "({})⁻¹ = {}",
                names.join("·"),
                symbols(self.enabled().rev(), "⁻¹").join("·")
            )
        };
        let max_difference = match (product_inverse, factor_inverses) {
            (Some(a), Some(b)) => Some(
                (a - b)
                    .to_cols_array()
                    .iter()
                    .fold(0.0_f64, |worst, e| worst.max(e.abs())),
            ),
            _ => None,
        };
        let singular = if product_inverse.is_some() {
            None
        } else {
            Some(
                self.enabled()
                    .find_map(|s| s.kind.singular_reason())
                    .unwrap_or_else(|| {
                        "every step is invertible, but the product is too close to singular \
                         to invert reliably"
                            .to_owned()
                    }),
            )
        };
        InverseReport {
            product_inverse,
            factor_inverses,
            label,
            max_difference,
            singular,
        }
    }

    /// The affine combination `P + α(Q − P)` of the lesson's `P` and `Q` (z = 0).
    pub fn affine_point(&self) -> Point {
        let p = Point::new(self.p[0], self.p[1], 0.0);
        p.affine_combination(Point::new(self.q[0], self.q[1], 0.0), self.alpha)
    }

    /// The inner product, lengths and angle of `u` and `v`.
    pub fn inner_product(&self) -> InnerProduct {
        let u = Vector::new(self.u[0], self.u[1], 0.0);
        let v = Vector::new(self.v[0], self.v[1], 0.0);
        InnerProduct {
            dot: u.dot(v),
            length_u: u.length(),
            length_v: v.length(),
            angle_deg: u.try_angle_rad(v).map(f64::to_degrees),
            orthogonal: u.is_orthogonal(v, ORTHOGONAL_TOLERANCE),
        }
    }

    /// Loads a preset.
    pub fn apply(&mut self, preset: &Preset<TransformLesson>) {
        *self = preset.case.clone();
    }
}

/// Parses a typed matrix cell. NaN, infinities and anything that is not a number are refused
/// with a message for the panel, which keeps the last value.
pub fn validate_cell(text: &str) -> Result<f64, String> {
    let trimmed = text.trim();
    if trimmed.is_empty() {
        return Err("an empty cell is not a number: the last value is kept".to_owned());
    }
    match trimmed.replace('−', "-").parse::<f64>() {
        Ok(x) if x.is_nan() => Err("NaN is not allowed: the last value is kept".to_owned()),
        Ok(x) if x.is_infinite() => Err(format!(
            "'{trimmed}' is infinite or too large: the last value is kept"
        )),
        Ok(x) => Ok(x),
        Err(_) => Err(format!(
            "'{trimmed}' is not a number: the last value is kept"
        )),
    }
}

/// `d` of the notes' TR vs RT preset: the translation along x.
pub const TR_D: f64 = 3.0;
/// θ of the notes' TR vs RT preset, in degrees.
pub const TR_THETA_DEG: f64 = 30.0;

fn with_steps(kinds: Vec<StepKind>) -> TransformLesson {
    TransformLesson {
        steps: kinds.into_iter().map(Step::new).collect(),
        ..TransformLesson::default()
    }
}

/// The lesson's prepared cases.
pub fn presets() -> Vec<Preset<TransformLesson>> {
    let t = |x: f64, y: f64, z: f64| StepKind::Translate { t: [x, y, z] };
    let rz = |angle_deg| StepKind::RotateZ { angle_deg };
    let s = |x: f64, y: f64, z: f64| StepKind::Scale { s: [x, y, z] };
    vec![
        Preset {
            name: "TR vs RT",
            description: "The notes' example: T translates by d along x, R = Rz(θ). TR·p \
                          rotates p and then translates it; RT·p translates and then rotates, \
                          so the translation itself is turned by θ: (d cos θ, d sin θ).",
            case: TransformLesson {
                compare_reversed: true,
                point: [1.0, 0.5, 0.0],
                ..with_steps(vec![t(TR_D, 0.0, 0.0), rz(TR_THETA_DEG)])
            },
        },
        Preset {
            name: "Rotate about a point",
            description: "T·R·T⁻¹ turns about (2, 1) instead of the origin: move that point to \
                          the origin, rotate, move it back (read right to left).",
            case: TransformLesson {
                point: [2.0, 1.0, 0.0],
                ..with_steps(vec![t(2.0, 1.0, 0.0), rz(90.0), t(-2.0, -1.0, 0.0)])
            },
        },
        Preset {
            name: "Mirror",
            description: "S(−1, 1, 1) mirrors in the y axis: the F reads backwards, which no \
                          rotation can do (the determinant is −1).",
            case: with_steps(vec![s(-1.0, 1.0, 1.0)]),
        },
        Preset {
            name: "Shear",
            description: "A free matrix with 0.5 in row 1, column 2: x′ = x + 0.5y. Not in \
                          Figure 5, but still affine (last row 0 0 0 1).",
            case: with_steps(vec![StepKind::Matrix {
                rows: [
                    [1.0, 0.5, 0.0, 0.0],
                    [0.0, 1.0, 0.0, 0.0],
                    [0.0, 0.0, 1.0, 0.0],
                    [0.0, 0.0, 0.0, 1.0],
                ],
            }]),
        },
        Preset {
            name: "Scale, then rotate",
            description: "Rz·S with a non-uniform S: the F is stretched along x first, then \
                          turned. Reversed (S·Rz), the stretch acts along the turned shape and \
                          skews it.",
            case: TransformLesson {
                compare_reversed: true,
                ..with_steps(vec![rz(45.0), s(2.0, 0.5, 1.0)])
            },
        },
        Preset {
            name: "Scale by 0",
            description: "S(0, 1, 1) flattens everything onto the y axis; nothing can undo \
                          that, so the product has no inverse.",
            case: with_steps(vec![rz(30.0), s(0.0, 1.0, 1.0)]),
        },
        Preset {
            name: "Cube: Rx·Ry",
            description: "The unit cube turned about y and then about x (right to left), with \
                          its own axes carried along.",
            case: TransformLesson {
                object: Object::Cube,
                ..with_steps(vec![
                    StepKind::RotateX { angle_deg: 30.0 },
                    StepKind::RotateY { angle_deg: 40.0 },
                ])
            },
        },
        Preset {
            name: "The notes' Y rotation",
            description: "Ry(90°) takes z to x (counterclockwise looking down y). Figure 5 \
                          prints the opposite sign, which takes z to −x.",
            case: TransformLesson {
                object: Object::Cube,
                point: [0.0, 0.0, 1.0],
                ..with_steps(vec![StepKind::RotateY { angle_deg: 90.0 }])
            },
        },
        Preset {
            name: "Points vs vectors",
            description: "T(2, 1, 0) applied to the point (1, 1, 0, 1) and the vector \
                          (1, 1, 0, 0): the point moves, the vector (a direction, w = 0) does not.",
            case: TransformLesson {
                point: [1.0, 1.0, 0.0],
                vector: [1.0, 1.0, 0.0],
                ..with_steps(vec![t(2.0, 1.0, 0.0)])
            },
        },
    ]
}

/// §3's opening examples of a change of frame, and the two readings they mix.
pub const FRAME_CHANGES: Reasoning = Reasoning {
    title: "The notes' opening examples: moving from one frame to another",
    body: "§3 opens with three ways to go from a frame (x, y, z) to a new frame (x′, y′, z′). \
           Move the origin to (a, b, c): x′ = x − a, y′ = y − b, z′ = z − c, the coordinates of \
           a fixed point in the new frame. Rotate the frame about z by θ: x′ = x cos θ − y sin θ, \
           y′ = x sin θ + y cos θ. Scale the axes by r, s, t: x′ = rx, y′ = sy, z′ = tz. Read \
           like the first, as new coordinates of a fixed point, the other two would be \
           x′ = x cos θ + y sin θ, y′ = −x sin θ + y cos θ and x′ = x/r: as printed they move the \
           point instead (turn it counterclockwise, stretch it r times). Both readings are \
           useful and each is consistent alone; the app's matrices move points, and the frames \
           animation shows the other reading.",
};

/// §3.1: what spanning and dimension mean.
pub const SPAN_AND_DIMENSION: Reasoning = Reasoning {
    title: "Span and dimension",
    body: "Vectors u₁, …, uₙ span a space when every vector in it is some combination \
           α₁u₁ + … + αₙuₙ. The dimension is the size of the smallest spanning set (a basis), and \
           the coefficients on a basis are the vector's coordinates: that is why a vector of a \
           3-dimensional space is a triple (x, y, z). In the plane, u and v span everything \
           unless one is a multiple of the other (u·v = ±‖u‖‖v‖), when they span only a line.",
};

/// §3 and §3.1: why translation needs the fourth coordinate.
pub const NO_TRANSLATION_3X3: Reasoning = Reasoning {
    title: "Why a 3 × 3 matrix cannot translate",
    body: "A 3 × 3 matrix is linear: M·0 = 0 for every M, so whatever it does it leaves the \
           origin where it is, and a translation by t ≠ 0 moves the origin to t. In the 4 × 4 \
           form the translation sits in the last column, which multiplies w: w = 1 for a point, \
           so points move; w = 0 for a vector, so vectors do not. That is right, since a vector \
           is a displacement with no position to move. What the linear part does to vectors is \
           not only scaling and rotation: shears and mirrorings are linear too.",
};

/// §3.1: what affine maps preserve.
pub const AFFINE_RATIOS: Reasoning = Reasoning {
    title: "Affine maps preserve ratios",
    body: "An affine map A (a linear part plus a translation) takes P + α(Q − P) to \
           A(P) + α(A(Q) − A(P)) with the same α, because the translation cancels in A(Q) − A(P) \
           and the linear part commutes with the scalar. So the point a fraction α of the way \
           from P to Q goes to the point a fraction α of the way from A(P) to A(Q): midpoints \
           stay midpoints and ratios along a line are kept, while lengths and angles may \
           change (a scale or shear changes them, a rotation does not).",
};

/// Where the notes' §3 is wrong or misleading; the lesson shows these beside the matrices.
pub const ERRATA: &[&str] = &[
    "Figure 5's scale matrix has 0 in its bottom-right corner. It must be 1: with 0 every point \
     (x, y, z, 1) becomes (s_x x, s_y y, s_z z, 0), a vector, and the matrix is singular. The \
     app uses 1 and shows the notes' version beside it.",
    "Figure 5's rotation about Y has −sin θ in the top row and sin θ in the bottom row, the \
     opposite sign from its X and Z rotations, so the three cannot all turn the same way. Read \
     as moving points (the app's reading): printed Rx and Rz turn points counterclockwise \
     looking down their axis, and printed Ry turns x toward z, clockwise looking down y. Read \
     as a change of coordinates (x′ = Mx, the other reading in the entry on §3.2 below): every turn \
     reverses, so printed Rx and Rz turn the frame clockwise and only printed Ry turns it \
     counterclockwise, as the text says. Either way Ry disagrees with the other two. The \
     counterclockwise matrix of the points reading has sin θ top right and −sin θ bottom left; \
     the app uses it and shows the notes' variant beside it.",
    "§3.1 swaps point and vector: \"The difference between two points P and Q is a point\" and \
     \"The sum of a point P and a vector v is a vector\" should read: the difference of two \
     points is a vector, and the sum of a point and a vector is a point (as the representation \
     (x, y, z, 1) − (x′, y′, z′, 1) = (…, 0) later shows).",
    "§3.1: \"Q − P is an arrow (vector) representing a trip from Q to P\". It is the trip from P \
     to Q: that is why P + (Q − P) arrives at Q.",
    "§3.2 says translation \"moves the origin to [−t_x, −t_y, −t_z, 1]\" and that the rotations \
     \"rotate the frame counterclockwise\" (as does §3's opening example, \"Rotate the frame \
     about the z axis through an angle θ\", with x′ = x cos θ − y sin θ): the two sentences take \
     opposite readings. Read as a \
     change of coordinates (x′ = Mx), T moves the origin to −t but R turns the frame clockwise; \
     read as moving points (or the frame, as in OpenGL), T moves the origin to +t and R turns \
     counterclockwise. The app moves points: T(t) adds t, R turns counterclockwise.",
    "§3's opening scale example mixes the readings the same way: \"Scale the axes by factors r, \
     s, and t\" with x′ = rx. Scaling the axes (the frame) by r gives a fixed point the new \
     coordinate x′ = x/r; x′ = rx scales the point. Only the first example, x′ = x − a, reads \
     as a change of frame.",
    "§3.1: \"The only operations we can perform on vectors are scaling and rotation.\" Every \
     linear map acts on vectors: shears, mirrorings and projections as well as scalings and \
     rotations (try the Shear and Mirror presets). What a vector space lacks is translation.",
    "§3.1 uses α for two things: the scalar of the affine combination P + α(Q − P) and, a page \
     later, the angle between two vectors (cos α = u·v / (‖u‖‖v‖)). On the affine page the \
     scalar is α, as in the notes, and the angle is θ.",
];

/// The range of α in the affine combination `P + α(Q − P)`.
pub const ALPHA_RANGE: std::ops::RangeInclusive<f64> = -1.0..=2.0;

/// How the 3D object is looked at.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Camera {
    /// Turn about the world y axis, in degrees.
    pub yaw_deg: f64,
    /// Tilt above the xz plane, in degrees.
    pub pitch_deg: f64,
    /// Magnification, 1 = the default framing.
    pub zoom: f64,
}

impl Default for Camera {
    fn default() -> Camera {
        Camera {
            yaw_deg: 35.0,
            pitch_deg: 25.0,
            // Room for the notes' translation by 3 beside the original.
            zoom: 0.75,
        }
    }
}

impl super::Check for Camera {
    fn check(&self) -> Result<(), String> {
        super::within("the cube view's yaw", self.yaw_deg, -1e6..=1e6)?;
        super::within("the cube view's pitch", self.pitch_deg, -90.0..=90.0)?;
        super::within("the cube view's zoom", self.zoom, 1e-3..=1e3)
    }
}

impl super::Check for TransformLesson {
    fn check(&self) -> Result<(), String> {
        use crate::space::{ANGLE_RANGE_DEG, COORDINATE_RANGE};
        let all = |field: &str, values: &[f64]| {
            values
                .iter()
                .try_for_each(|&v| super::within(field, v, COORDINATE_RANGE))
        };
        let most = crate::budget::MAX_TRANSFORM_STEPS;
        if self.steps.len() > most {
            return Err(format!(
                "the product has {} steps; at most {most} (the work budget, docs/ranges.md)",
                crate::num::count(self.steps.len() as u64)
            ));
        }
        for (i, step) in self.steps.iter().enumerate() {
            let field = format!("step {} {}", i + 1, step.kind.factor().symbol());
            match &step.kind {
                StepKind::Translate { t } => all(&field, t)?,
                StepKind::Scale { s } => all(&field, s)?,
                StepKind::RotateX { angle_deg }
                | StepKind::RotateY { angle_deg }
                | StepKind::RotateZ { angle_deg } => {
                    super::within(&field, *angle_deg, ANGLE_RANGE_DEG)?
                }
                StepKind::Matrix { rows } => all(&field, rows.as_flattened())?,
            }
        }
        all("p", &self.point)?;
        all("v", &self.vector)?;
        all("P", &self.p)?;
        all("Q", &self.q)?;
        all("u", &self.u)?;
        all("v", &self.v)?;
        super::within("α", self.alpha, ALPHA_RANGE)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cells_refuse_what_is_not_a_finite_number() {
        assert_eq!(validate_cell(" −2.5 "), Ok(-2.5));
        assert_eq!(validate_cell("1e3"), Ok(1000.0));
        assert_eq!(
            validate_cell("NaN"),
            Err("NaN is not allowed: the last value is kept".to_owned())
        );
        assert!(
            validate_cell("abc")
                .expect_err("refused")
                .starts_with("'abc' is not a number")
        );
        assert!(validate_cell("inf").is_err());
        assert!(validate_cell("1e999").is_err());
        assert!(validate_cell("").is_err());
    }

    #[test]
    fn every_template_has_a_symbol_and_an_invertible_default() {
        for kind in templates() {
            assert!(try_inverse(&kind.matrix()).is_some(), "{kind:?}");
            assert!(!kind.factor().symbol().is_empty());
        }
    }

    #[test]
    fn disabled_steps_leave_the_product() {
        let mut lesson = TransformLesson::default();
        lesson.steps[1].enabled = false;
        assert_eq!(lesson.product_label(), "T");
        lesson.steps[0].enabled = false;
        assert_eq!(lesson.product_label(), "I");
        assert_eq!(lesson.product(), DMat4::IDENTITY);
        assert_eq!(lesson.inverse_report().label, "I⁻¹ = I");
    }
}
