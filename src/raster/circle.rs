//! The midpoint circle algorithm (notes, section 2): the first octant from `(0, R)` while
//! `y > x`, as in the notes' Figure 3, and the whole circle by 8-way symmetry (Figure 4).
//!
//! With `F(x, y) = x² + y² − R²`, the decision variable at the plotted pixel `(x_p, y_p)` is
//! `d = F(M)` at the midpoint `M = (x_p + 1, y_p − ½)` between the candidates `E = (x_p + 1, y_p)`
//! and `SE = (x_p + 1, y_p − 1)`. `d < 0` puts `M` inside the circle and plots `E`, after which
//! `d' = d + 2x_p + 3`; otherwise the algorithm plots `SE` and `d' = d + 2(x_p − y_p) + 5`. At the
//! start `F(1, R − ½) = 5/4 − R`.
//!
//! **No ties.** `F(M) = (x_p + 1)² + y_p² − y_p + ¼ − R²` is always an integer plus ¼, so it is
//! never 0 and `d ≥ 0` means `M` is strictly outside. The integer form subtracts that ¼:
//! `d = 1 − R`, with the same integer increments, is `F(M) − ¼` at every step, and since `F(M) − ¼`
//! is an integer, `F(M) − ¼ < 0` exactly when `F(M) < 0`. It picks the same pixels.
//!
//! **Invariant.** Every pixel `(x, y)` of the first octant with `x ≤ y` is the pixel nearest the
//! circle in its column: `y − ½ < √(R² − x²) < y + ½`, or in integers
//! `(2y − 1)² < 4(R² − x²) < (2y + 1)²` (the first inequality is vacuous for `y = 0`). The one
//! exception is the last pixel when the final move is `SE` from `(x, x + 1)`: it lands on
//! `(x + 1, x)`, just past the diagonal, and is the mirror image of the pixel before it, so it adds
//! nothing to the circle (the notes' `circlepoints` plots its eight mirrors a second time). This
//! closed form — `y` by an integer square root, `d` reconstructed exactly from `(x_p, y_p)` — lets
//! [`CircleTrace::step`] jump to any step in O(1) for the exact variants.
//!
//! **Ranges.** `0 ≤ R ≤ 2³⁰`; `R²` reaches 2⁶⁰ and `4R²` 2⁶², so squares are formed in `i128`;
//! `d` itself stays within `(−2R, 2R)` and fits easily in `i64`. The centre is any `i32`, but
//! every pixel `centre ± R` must be an `i32` too: [`CircleTrace::new`] refuses a circle that
//! leaves the grid ([`CircleTrace::clamped`] shrinks the radius instead).

use std::fmt;
use std::ops::RangeInclusive;
use std::rc::Rc;
use std::sync::Arc;

use glam::{DVec2, IVec2};
use serde::{Deserialize, Serialize};

use crate::error::Error;

/// The largest radius: `2³⁰`, so that `R²` and every square of the closed form fit easily.
pub const MAX_RADIUS: i64 = 1 << 30;

/// The largest radius the `f32` variant accepts: `2²⁴`, the last integer range in which `R`,
/// `x` and the increments are still exact in single precision.
pub const F32_MAX_RADIUS: i64 = 1 << 24;

/// The first radius at which the `f32` variant lights a different pixel set from the exact
/// integer form (the choice first differs at `x_p = 2,520,299`).
///
/// Why it is this large: the exact value of the notes' `d` is always `n + ¼` (with `n` the
/// integer form's `d`), and it matters only whether it is negative, so an error `e` in the
/// computed value is harmless while `−¼ ≤ e < ¾`. Each update rounds once. While every value
/// stays below 2²² in magnitude it is exact (a multiple of ¼ needs 24 bits); below 2²³ a value
/// can lose its quarter once (`e = ±¼`, then it is a multiple of ½ and stays exact); for
/// `R ≥ 2²² + 2` the very first value `1.25 − R` already rounds to `1 − R` (`e = −¼`), after which
/// every value is an integer and exact below 2²⁴. So nothing can go wrong until some `|d|`
/// reaches 2²⁴, where the unit in the last place becomes 2 and odd values round to even by ±1,
/// giving `e = −1¼` or `¾`. The largest `|d|` comes right after the first `SE` move, at
/// `x_p = ⌊√(R − 1)⌋` on the top row: every later `d ≥ 2x_p − 2R + 5`, and that bound first
/// reaches −2²⁴ at `R = 8,391,507 ≈ 2²³ + √R`. The test `f32_first_divergent_radius` checks the
/// bound for every smaller radius and runs the `f32` algorithm on every radius from there up to
/// this one (five radii, about 3·10⁷ steps).
pub const F32_FIRST_DIVERGENT_RADIUS: i64 = 8_391_511;

/// How the decision variable is computed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum CircleVariant {
    /// The notes' Figure 3: `double d = 1.25 − radius`, the default, so the lesson's listing is
    /// the notes' code and its table the notes' values (`5/4 − R = −8.75` for R = 10). Exact for
    /// every allowed radius, because every value is a multiple of ¼ below 2³⁴, so it always
    /// equals the integer form's `d + ¼`.
    #[default]
    Float,
    /// `d = 1 − R` in integers: the notes' `5/4 − R` shifted by ¼ (see the module docs). Exact.
    Integer,
    /// Second-order differences: the increments `ΔE = 2x_p + 3` and `ΔSE = 2(x_p − y_p) + 5` are
    /// themselves updated by additions (`ΔE += 2`, and `ΔSE += 2` after `E` or `4` after `SE`), so
    /// the loop has no multiplication at all. Same `d` as the integer form.
    SecondOrder,
    /// Figure 3 in single precision (`float d = 1.25f − radius`), only to show where it breaks
    /// (first at [`F32_FIRST_DIVERGENT_RADIUS`]). Its `d` may drift, so its steps come from
    /// running it, not from a closed form.
    F32,
}

impl CircleVariant {
    /// Every variant, in the order a menu lists them.
    pub const ALL: [CircleVariant; 4] = [
        CircleVariant::Float,
        CircleVariant::Integer,
        CircleVariant::SecondOrder,
        CircleVariant::F32,
    ];

    /// The name the CLI takes (`--variant`).
    pub fn cli_name(self) -> &'static str {
        match self {
            CircleVariant::Integer => "integer",
            CircleVariant::Float => "float",
            CircleVariant::SecondOrder => "second-order",
            CircleVariant::F32 => "f32",
        }
    }

    /// Parses a [`CircleVariant::cli_name`].
    pub fn from_cli_name(name: &str) -> Option<CircleVariant> {
        CircleVariant::ALL
            .into_iter()
            .find(|variant| variant.cli_name() == name)
    }

    /// A one-line description for menus and tooltips.
    pub fn describe(self) -> &'static str {
        match self {
            CircleVariant::Integer => "integer: d = 1 − R, exact",
            CircleVariant::Float => "float (the notes): d = 1.25 − R in double precision",
            CircleVariant::SecondOrder => "second order: ΔE and ΔSE updated by additions",
            CircleVariant::F32 => "f32: the notes' code in single precision (breaks for large R)",
        }
    }

    /// Whether every step follows from the closed form (all but [`CircleVariant::F32`]).
    pub fn is_exact(self) -> bool {
        self != CircleVariant::F32
    }
}

/// The value of `d` in the variant's own arithmetic, so the integer forms stay exact.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum DecisionValue {
    /// The integer and second-order forms: `F(M) − ¼`.
    Int(i64),
    /// The notes' double: `F(M)`.
    F64(f64),
    /// Single precision: `F(M)` plus whatever rounding has accumulated.
    F32(f32),
}

impl DecisionValue {
    /// Whether `d < 0`, the test that chooses `E`.
    pub fn is_negative(self) -> bool {
        match self {
            DecisionValue::Int(d) => d < 0,
            DecisionValue::F64(d) => d < 0.0,
            DecisionValue::F32(d) => d < 0.0,
        }
    }

    /// The value as `f64` (exact for every variant: `i64` values here stay below 2³²).
    pub fn as_f64(self) -> f64 {
        match self {
            DecisionValue::Int(d) => d as f64,
            DecisionValue::F64(d) => d,
            DecisionValue::F32(d) => f64::from(d),
        }
    }
}

impl fmt::Display for DecisionValue {
    /// Integers without a point; floats always with one (`-0.75`, `2.0`), valid as JSON numbers.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DecisionValue::Int(d) => write!(f, "{d}"),
            DecisionValue::F64(d) => write!(f, "{d:?}"),
            DecisionValue::F32(d) => write!(f, "{d:?}"),
        }
    }
}

/// The two moves from `(x_p, y_p)` in the first octant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum CircleChoice {
    /// Straight to `(x_p + 1, y_p)`: `M` is inside the circle (`d < 0`).
    E,
    /// Diagonally to `(x_p + 1, y_p − 1)`: `M` is outside (`d ≥ 0`).
    SE,
}

impl CircleChoice {
    /// The compass name, as in the step table.
    pub fn name(self) -> &'static str {
        match self {
            CircleChoice::E => "E",
            CircleChoice::SE => "SE",
        }
    }

    /// The move, in pixels (y up).
    pub fn step(self) -> IVec2 {
        match self {
            CircleChoice::E => IVec2::new(1, 0),
            CircleChoice::SE => IVec2::new(1, -1),
        }
    }
}

/// One decision at `(x_p, y_p)`: the value of `d`, the move and the update.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CircleDecision {
    /// `d` before the decision.
    pub d: DecisionValue,
    /// The move taken.
    pub choice: CircleChoice,
    /// `ΔE = 2x_p + 3`, the increment after `E` (exact; the `f32` variant rounds it first when
    /// it exceeds 2²⁴).
    pub delta_e: i64,
    /// `ΔSE = 2(x_p − y_p) + 5`, the increment after `SE`.
    pub delta_se: i64,
    /// `d` after the update, for the next midpoint.
    pub d_next: DecisionValue,
}

impl CircleDecision {
    /// The increment actually added: `ΔE` or `ΔSE`.
    pub fn increment(&self) -> i64 {
        match self.choice {
            CircleChoice::E => self.delta_e,
            CircleChoice::SE => self.delta_se,
        }
    }
}

/// One step of the first octant: the pixel plotted at `x_p = k` and, unless the loop has ended,
/// the decision made there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CircleStep {
    /// Step index, `0..=decision_count`; equal to `x_p`.
    pub k: u64,
    /// `(x_p, y_p)`, relative to the centre, as in the notes' code.
    pub offset: IVec2,
    /// `None` once `y ≤ x`: the last pixel, after which the notes' loop stops.
    pub decision: Option<CircleDecision>,
}

impl CircleStep {
    /// The two candidates for the next pixel, relative to the centre: `[E, SE]`.
    pub fn candidates(&self) -> [IVec2; 2] {
        let e = self.offset + IVec2::new(1, 0);
        [e, e - IVec2::new(0, 1)]
    }

    /// The midpoint `M = (x_p + 1, y_p − ½)` between the candidates, relative to the centre.
    pub fn midpoint(&self) -> DVec2 {
        self.offset.as_dvec2() + DVec2::new(1.0, -0.5)
    }
}

/// One of the eight octants, numbered clockwise from the top as the circle is walked: octant 0
/// is the notes' first octant, from `(0, R)` to the diagonal.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Octant(u8);

impl Octant {
    /// All eight, in walking order.
    pub const ALL: [Octant; 8] = [
        Octant(0),
        Octant(1),
        Octant(2),
        Octant(3),
        Octant(4),
        Octant(5),
        Octant(6),
        Octant(7),
    ];

    /// The octant with this index, `0..8`.
    pub fn new(index: usize) -> Option<Octant> {
        Octant::ALL.get(index).copied()
    }

    /// The index, `0..8`.
    pub fn index(self) -> usize {
        usize::from(self.0)
    }

    /// The mirror formula that maps a first-octant `(x, y)` into this octant, e.g. `"(y, -x)"`.
    pub fn formula(self) -> &'static str {
        [
            "(x, y)", "(y, x)", "(y, -x)", "(x, -y)", "(-x, -y)", "(-y, -x)", "(-y, x)", "(-x, y)",
        ][self.index()]
    }

    /// Whether the formula swaps x and y, and the signs of its two components.
    fn parts(self) -> (bool, i32, i32) {
        [
            (false, 1, 1),
            (true, 1, 1),
            (true, 1, -1),
            (false, 1, -1),
            (false, -1, -1),
            (true, -1, -1),
            (true, -1, 1),
            (false, -1, 1),
        ][self.index()]
    }

    /// Applies [`Octant::formula`] to a first-octant offset.
    pub fn mirror(self, p: IVec2) -> IVec2 {
        let (swap, sx, sy) = self.parts();
        let (u, v) = if swap { (p.y, p.x) } else { (p.x, p.y) };
        IVec2::new(sx * u, sy * v)
    }

    /// [`Octant::mirror`] for points off the grid, such as samples of the ideal circle.
    pub fn mirror_f64(self, p: DVec2) -> DVec2 {
        let (swap, sx, sy) = self.parts();
        let (u, v) = if swap { (p.y, p.x) } else { (p.x, p.y) };
        DVec2::new(f64::from(sx) * u, f64::from(sy) * v)
    }

    /// The inverse of [`Octant::mirror_f64`]: the first-octant point that maps to `p`.
    pub fn unmirror_f64(self, p: DVec2) -> DVec2 {
        let (swap, sx, sy) = self.parts();
        let (u, v) = (f64::from(sx) * p.x, f64::from(sy) * p.y);
        if swap {
            DVec2::new(v, u)
        } else {
            DVec2::new(u, v)
        }
    }

    /// Whether the walk crosses this octant from the diagonal towards an axis, so the
    /// first-octant indices run backwards.
    pub fn walks_back(self) -> bool {
        self.0 % 2 == 1
    }

    /// The octant that owns an offset on the circle: boundary pixels (on an axis or a diagonal)
    /// belong to exactly one octant, the first that reaches them in walking order.
    pub fn owning(p: IVec2) -> Octant {
        let (a, b) = (i64::from(p.x), i64::from(p.y));
        let index = match (a.signum(), b.signum()) {
            _ if a == 0 && b >= 0 => 0,
            (1, 1) if a <= b => 0,
            (1, _) if b >= 0 => 1,
            (1, _) if a >= -b => 2,
            (_, -1) if a >= 0 => 3,
            (-1, -1) if -a <= -b => 4,
            (-1, _) if b <= 0 => 5,
            (-1, _) if -a >= b => 6,
            _ => 7,
        };
        Octant(index)
    }
}

/// The notes' `circlepoints(x, y)` (Figure 4): the eight mirrors in the notes' order, including
/// repeats when `x = 0` or `x = y`.
pub fn circlepoints(p: IVec2) -> [IVec2; 8] {
    let (x, y) = (p.x, p.y);
    [
        IVec2::new(x, y),
        IVec2::new(-x, y),
        IVec2::new(x, -y),
        IVec2::new(-x, -y),
        IVec2::new(y, x),
        IVec2::new(-y, x),
        IVec2::new(y, -x),
        IVec2::new(-y, -x),
    ]
}

/// The source line of each mirror in [`circlepoints`], e.g. `"pixel(-x, y);"`.
pub const CIRCLEPOINTS_CODE: [&str; 8] = [
    "pixel(x, y);",
    "pixel(-x, y);",
    "pixel(x, -y);",
    "pixel(-x, -y);",
    "pixel(y, x);",
    "pixel(-y, x);",
    "pixel(y, -x);",
    "pixel(-y, -x);",
];

/// The `f32` loop's state every [`F32_CHECKPOINT_EVERY`] steps.
#[derive(Clone, Copy, Debug, PartialEq)]
struct F32State {
    y: i64,
    d: f32,
}

/// Steps between saved states of the `f32` run: `step(k)` replays at most this many.
const F32_CHECKPOINT_EVERY: u64 = 1024;

/// A circle prepared for stepping.
///
/// For the exact variants everything is O(1) to build and [`CircleTrace::step`] is O(1). The
/// `f32` variant cannot be predicted, so building its trace runs it once (O(R), about 6·10⁶ steps
/// at `R = 2²³`) and keeps its state every 1024 steps; `step` then replays at most 1024 steps.
/// Build it once per setup, not per frame.
#[derive(Clone, Debug, PartialEq)]
pub struct CircleTrace {
    /// The centre pixel.
    pub center: IVec2,
    /// `R`, in `0..=MAX_RADIUS` (`0..=F32_MAX_RADIUS` for `f32`).
    pub radius: i64,
    /// How `d` is computed.
    pub variant: CircleVariant,
    /// The number of decisions: the last step is `(K, y_K)` with `y_K ≤ K`.
    decisions: u64,
    /// The `f32` run's saved states (empty for the exact variants).
    f32_run: Arc<[F32State]>,
}

impl CircleTrace {
    /// Prepares the circle, or says why the input is out of range: a negative radius, one above
    /// [`MAX_RADIUS`] (or [`F32_MAX_RADIUS`] for `f32`), or pixels `centre ± R` outside `i32`.
    pub fn new(center: IVec2, radius: i64, variant: CircleVariant) -> Result<CircleTrace, Error> {
        if radius < 0 {
            return Err(Error::Input(format!(
                "the radius must be 0 or more, not {radius}"
            )));
        }
        let limit = max_radius(IVec2::ZERO, variant);
        if radius > limit {
            let why = if variant.is_exact() {
                "2^30"
            } else {
                "2^24, where single precision can no longer hold R"
            };
            return Err(Error::Input(format!(
                "the radius {radius} is more than {limit} ({why})"
            )));
        }
        if radius > max_radius(center, variant) {
            return Err(Error::Input(format!(
                "a circle of radius {radius} around ({}, {}) leaves the 32-bit grid; \
                 the largest radius there is {}",
                center.x,
                center.y,
                max_radius(center, variant)
            )));
        }
        Ok(CircleTrace::build(center, radius, variant))
    }

    /// The same circle with the radius clamped into range for `center` and `variant`; never fails.
    pub fn clamped(center: IVec2, radius: i64, variant: CircleVariant) -> CircleTrace {
        let radius = radius.clamp(0, max_radius(center, variant));
        CircleTrace::build(center, radius, variant)
    }

    fn build(center: IVec2, radius: i64, variant: CircleVariant) -> CircleTrace {
        let mut trace = CircleTrace {
            center,
            radius,
            variant,
            decisions: last_column(radius) as u64,
            f32_run: Arc::new([]),
        };
        if variant == CircleVariant::F32 {
            let (checkpoints, decisions) = run_f32(radius);
            trace.decisions = decisions;
            trace.f32_run = checkpoints.into();
        }
        trace
    }

    /// The number of decisions `K`; the first octant has `K + 1` pixels.
    pub fn decision_count(&self) -> u64 {
        self.decisions
    }

    /// Whether the last step is `SE` across the diagonal, to `(K, K − 1)`: a pixel whose mirror is
    /// the one before it.
    pub fn crosses_diagonal(&self) -> bool {
        self.radius > 0 && self.last_offset().y < self.last_offset().x
    }

    /// Whether the last first-octant pixel lies on the diagonal `x = y` (always for `R = 0`).
    pub fn ends_on_diagonal(&self) -> bool {
        let last = self.last_offset();
        last.x == last.y
    }

    fn last_offset(&self) -> IVec2 {
        match self.step(self.decisions) {
            Some(step) => step.offset,
            // `step` answers for every k in 0..=K.
            None => IVec2::new(0, self.radius as i32),
        }
    }

    /// The index of the last first-octant pixel with `x ≤ y` (the last that is not a mirror).
    pub fn last_own_index(&self) -> u64 {
        if self.crosses_diagonal() {
            self.decisions - 1
        } else {
            self.decisions
        }
    }

    /// The number of distinct pixels of the whole circle.
    pub fn pixel_count(&self) -> u64 {
        if self.radius == 0 {
            return 1;
        }
        let own = self.last_own_index() + 1;
        let diagonal = u64::from(self.ends_on_diagonal() && own > 1);
        // (0, R) has 4 distinct mirrors, a diagonal pixel 4, every other pixel 8.
        4 + 4 * diagonal + 8 * (own - 1 - diagonal)
    }

    /// Step `k`, for any `k` in `0..=decision_count`; `None` past the end. O(1) for the exact
    /// variants; for `f32` it replays up to 1024 steps from the last saved state.
    pub fn step(&self, k: u64) -> Option<CircleStep> {
        if k > self.decisions {
            return None;
        }
        self.steps_from(k).next()
    }

    /// The steps from `k` on, incrementally: the same decisions as [`CircleTrace::step`].
    pub fn steps_from(&self, k: u64) -> CircleSteps {
        let k = k.min(self.decisions + 1);
        let (r, x) = (self.radius, k as i64);
        let y = self.exact_y(k);
        let d = d_integer(r, x, y);
        let d = match self.variant {
            CircleVariant::Integer => DState::Int(d),
            // Exact: |d| < 2³² and d + ¼ needs 35 significant bits.
            CircleVariant::Float => DState::F64(d as f64 + 0.25),
            CircleVariant::SecondOrder => DState::Second {
                d,
                delta_e: 2 * x + 3,
                delta_se: 2 * (x - y) + 5,
            },
            CircleVariant::F32 => return self.f32_steps_from(k),
        };
        CircleSteps {
            trace: self.clone(),
            k,
            y,
            d,
        }
    }

    /// The `f32` run from `k` on: from the last saved state at or before `k`, replayed.
    fn f32_steps_from(&self, k: u64) -> CircleSteps {
        let saved = k / F32_CHECKPOINT_EVERY;
        let (start, state) = match self.f32_run.get(saved as usize) {
            Some(state) => (saved * F32_CHECKPOINT_EVERY, *state),
            None => (
                0,
                F32State {
                    y: self.radius,
                    d: 1.25 - self.radius as f32,
                },
            ),
        };
        let mut steps = CircleSteps {
            trace: self.clone(),
            k: start,
            y: state.y,
            d: DState::F32(state.d),
        };
        for _ in start..k {
            steps.advance();
        }
        steps
    }

    /// Every step in order, by the incremental algorithm (additions only).
    pub fn steps(&self) -> CircleSteps {
        self.steps_from(0)
    }

    /// `y_p` at step `k` of the exact variants (see the module docs for the last step).
    fn exact_y(&self, k: u64) -> i64 {
        let (r, x) = (self.radius, k as i64);
        if k == self.decisions && k > 0 {
            let y_prev = nearest_y(r, x - 1);
            if y_prev == x {
                // The final decision is made from (x − 1, x), where the column rule no longer
                // applies: E lands on the diagonal, SE crosses it.
                return if d_integer(r, x - 1, y_prev) < 0 {
                    x
                } else {
                    x - 1
                };
            }
        }
        nearest_y(r, x)
    }

    /// The first octant relative to the centre, `K + 1` offsets from `(0, R)`.
    pub fn octant(&self) -> impl Iterator<Item = IVec2> + '_ {
        self.steps().map(|step| step.offset)
    }

    /// The absolute pixel at `offset` from the centre. Offsets within `R` of the centre are
    /// always inside `i32` (the constructor checks it); anything further is clamped to the grid.
    pub fn pixel(&self, offset: IVec2) -> IVec2 {
        let p = self.center.as_i64vec2() + offset.as_i64vec2();
        let clamp = |v: i64| v.clamp(i64::from(i32::MIN), i64::from(i32::MAX)) as i32;
        IVec2::new(clamp(p.x), clamp(p.y))
    }

    /// The first-octant indices whose mirrors octant `o` owns (see [`Octant::owning`]), so that
    /// no boundary pixel repeats; walk them backwards when [`Octant::walks_back`]. May be empty.
    pub fn own_indices(&self, octant: Octant) -> RangeInclusive<u64> {
        let last = self.last_own_index();
        if !octant.walks_back() {
            return u64::from(octant.index() != 0)..=last;
        }
        let bottom = u64::from(octant.index() == 7);
        match last.checked_sub(u64::from(self.ends_on_diagonal())) {
            Some(top) => bottom..=top,
            // R = 0: the single pixel belongs to octant 0.
            None => RangeInclusive::new(1, 0),
        }
    }

    /// The distinct pixels of the whole circle, absolute, in walking order: clockwise from
    /// `(cx, cy + R)`, each boundary pixel once. Collects the first octant first (O(K) memory).
    pub fn pixels(&self) -> impl Iterator<Item = IVec2> + '_ {
        let octant: Rc<[IVec2]> = self.octant().collect();
        Octant::ALL.into_iter().flat_map(move |o| {
            let octant = Rc::clone(&octant);
            let indices = self.own_indices(o);
            let indices: Box<dyn Iterator<Item = u64>> = if o.walks_back() {
                Box::new(indices.rev())
            } else {
                Box::new(indices)
            };
            indices.map(move |i| self.pixel(o.mirror(octant[i as usize])))
        })
    }

    /// The notes' Figure 4 output with its duplicates: eight absolute pixels per step, in the
    /// order `circlepoints` plots them.
    pub fn notes_points(&self) -> impl Iterator<Item = IVec2> + '_ {
        self.octant()
            .flat_map(|p| circlepoints(p).map(|q| self.pixel(q)))
    }

    /// How many times the notes' code has plotted the pixel at `offset` after steps `0..=upto`
    /// (0 if not at all; 2 or more for the boundary pixels it repeats).
    pub fn plot_count(&self, offset: IVec2, upto: u64) -> u32 {
        let (a, b) = (offset.x.unsigned_abs(), offset.y.unsigned_abs());
        let small = a.min(b);
        let upto = upto.min(self.decisions);
        // Only the step at x = small, or the crossing step whose mirror it is, can plot it.
        let mut count = 0;
        for k in [u64::from(small), u64::from(small) + 1] {
            if k > upto {
                continue;
            }
            if let Some(step) = self.step(k) {
                count += circlepoints(step.offset)
                    .into_iter()
                    .filter(|&q| q == offset)
                    .count() as u32;
            }
        }
        count
    }

    /// `|√(x² + y²) − R|` for an offset from the centre, in pixels: how far the pixel centre is
    /// from the ideal circle. The numerator `x² + y² − R²` is exact.
    pub fn radial_error(&self, offset: IVec2) -> f64 {
        let (x, y, r) = (
            i128::from(offset.x),
            i128::from(offset.y),
            i128::from(self.radius),
        );
        let excess = x * x + y * y - r * r;
        let distance = ((x * x + y * y) as f64).sqrt();
        (excess as f64).abs() / (distance + self.radius as f64).max(f64::MIN_POSITIVE)
    }
}

/// The largest radius allowed around `center` for `variant`: every pixel `centre ± R` must stay
/// in `i32` (the candidates never go further than `R` from the centre).
pub fn max_radius(center: IVec2, variant: CircleVariant) -> i64 {
    let limit = if variant.is_exact() {
        MAX_RADIUS
    } else {
        F32_MAX_RADIUS
    };
    let room = |c: i32| {
        let c = i64::from(c);
        (i64::from(i32::MAX) - c).min(c - i64::from(i32::MIN))
    };
    limit.min(room(center.x)).min(room(center.y))
}

/// `y` nearest the circle in column `x` (`0 ≤ x ≤ R`): the `y ≥ 0` with
/// `(2y − 1)² < 4(R² − x²) < (2y + 1)²`, which is `⌈⌊√(4(R² − x²))⌋ / 2⌉`.
fn nearest_y(r: i64, x: i64) -> i64 {
    let (r, x) = (i128::from(r), i128::from(x));
    let n = (4 * (r * r - x * x)).max(0) as u128;
    n.isqrt().div_ceil(2) as i64
}

/// The integer form's `d = F(M) − ¼` at `(x_p, y_p)`: `(x_p + 1)² + y_p² − y_p − R²`. The squares
/// reach 2⁶¹, so they are formed in `i128`; the result lies in `[2x_p + 1 − 2y_p, 2x_p + 1)` and
/// fits in `i64`.
fn d_integer(r: i64, x: i64, y: i64) -> i64 {
    let (r, x, y) = (i128::from(r), i128::from(x), i128::from(y));
    ((x + 1) * (x + 1) + y * y - y - r * r) as i64
}

/// `K`: the first column whose pixel is on or below the diagonal, the smallest `k ≥ 0` with
/// `round(√(R² − k²)) ≤ k`, which is `2k² + k ≥ R²`.
fn last_column(r: i64) -> i64 {
    let r2 = i128::from(r) * i128::from(r);
    let reaches = |k: i128| 2 * k * k + k >= r2;
    let mut k = ((8 * r2 + 1) as u128).isqrt() as i128 / 4;
    while k > 0 && reaches(k - 1) {
        k -= 1;
    }
    while !reaches(k) {
        k += 1;
    }
    k as i64
}

/// Runs the `f32` loop to its end, saving its state every [`F32_CHECKPOINT_EVERY`] steps;
/// returns the saved states and the number of decisions.
fn run_f32(radius: i64) -> (Vec<F32State>, u64) {
    let (mut x, mut y) = (0i64, radius);
    let mut d = 1.25f32 - radius as f32;
    let mut saved = Vec::new();
    loop {
        if (x as u64).is_multiple_of(F32_CHECKPOINT_EVERY) {
            saved.push(F32State { y, d });
        }
        if y <= x {
            return (saved, x as u64);
        }
        if d < 0.0 {
            d += 2.0 * x as f32 + 3.0;
        } else {
            d += 2.0 * (x - y) as f32 + 5.0;
            y -= 1;
        }
        x += 1;
    }
}

/// The variant's running state.
#[derive(Clone, Copy, Debug, PartialEq)]
enum DState {
    Int(i64),
    F64(f64),
    Second { d: i64, delta_e: i64, delta_se: i64 },
    F32(f32),
}

impl DState {
    fn value(self) -> DecisionValue {
        match self {
            DState::Int(d) | DState::Second { d, .. } => DecisionValue::Int(d),
            DState::F64(d) => DecisionValue::F64(d),
            DState::F32(d) => DecisionValue::F32(d),
        }
    }
}

/// The incremental algorithm of Figure 3 in the trace's variant: yields each [`CircleStep`].
#[derive(Clone, Debug)]
pub struct CircleSteps {
    trace: CircleTrace,
    k: u64,
    y: i64,
    d: DState,
}

impl CircleSteps {
    /// The decision at the current step, if the loop has not ended, and the state after it.
    fn decide(&self) -> Option<(CircleDecision, DState)> {
        let (x, y) = (self.k as i64, self.y);
        if y <= x {
            return None;
        }
        let choice = if self.d.value().is_negative() {
            CircleChoice::E
        } else {
            CircleChoice::SE
        };
        let (delta_e, delta_se) = (2 * x + 3, 2 * (x - y) + 5);
        let next = match (self.d, choice) {
            (DState::Int(d), CircleChoice::E) => DState::Int(d + delta_e),
            (DState::Int(d), CircleChoice::SE) => DState::Int(d + delta_se),
            (DState::F64(d), CircleChoice::E) => DState::F64(d + (2.0 * x as f64 + 3.0)),
            (DState::F64(d), CircleChoice::SE) => DState::F64(d + (2.0 * (x - y) as f64 + 5.0)),
            (DState::F32(d), CircleChoice::E) => DState::F32(d + (2.0 * x as f32 + 3.0)),
            (DState::F32(d), CircleChoice::SE) => DState::F32(d + (2.0 * (x - y) as f32 + 5.0)),
            (
                DState::Second {
                    d,
                    delta_e,
                    delta_se,
                },
                choice,
            ) => {
                let (d, step_se) = match choice {
                    CircleChoice::E => (d + delta_e, 2),
                    CircleChoice::SE => (d + delta_se, 4),
                };
                DState::Second {
                    d,
                    delta_e: delta_e + 2,
                    delta_se: delta_se + step_se,
                }
            }
        };
        let decision = CircleDecision {
            d: self.d.value(),
            choice,
            delta_e,
            delta_se,
            d_next: next.value(),
        };
        Some((decision, next))
    }

    /// Moves to the next step.
    fn advance(&mut self) {
        if let Some((decision, next)) = self.decide() {
            if decision.choice == CircleChoice::SE {
                self.y -= 1;
            }
            self.d = next;
        }
        self.k += 1;
    }
}

impl Iterator for CircleSteps {
    type Item = CircleStep;

    fn next(&mut self) -> Option<CircleStep> {
        if self.k > self.trace.decisions {
            return None;
        }
        let step = CircleStep {
            k: self.k,
            // x_p ≤ K ≤ R ≤ 2³⁰ and 0 ≤ y_p ≤ R fit in i32.
            offset: IVec2::new(self.k as i32, self.y as i32),
            decision: self.decide().map(|(decision, _)| decision),
        };
        self.advance();
        Some(step)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = (self.trace.decisions + 1).saturating_sub(self.k);
        let left = usize::try_from(left).unwrap_or(usize::MAX);
        (left, Some(left))
    }
}

/// Plots every distinct pixel of the circle into `sink`, each once: the fast path, with the same
/// decisions as [`CircleTrace::steps`]. Each variant runs its own arithmetic (so timing one
/// measures that arithmetic); the exact variants light the same pixels. Inlined, with the
/// plotting forced inline too, so that the caller's sink (a frame's slice, say) stays in
/// registers instead of being reloaded after every store: circles are bound by their stores.
#[inline]
pub fn draw_circle(trace: &CircleTrace, sink: &mut impl FnMut(IVec2)) {
    let c = trace.center;
    let r = trace.radius;
    let (mut x, mut y) = (0i64, r);
    plot(c, 0, y, sink);
    // Each loop is Figure 3 in the variant's arithmetic; the pixel after the last move is
    // plotted only while it is on or above the diagonal (see the module docs).
    match trace.variant {
        CircleVariant::Integer => {
            let mut d = 1 - r;
            while y > x {
                if d < 0 {
                    d += 2 * x + 3;
                } else {
                    d += 2 * (x - y) + 5;
                    y -= 1;
                }
                x += 1;
                if x <= y {
                    plot(c, x, y, sink);
                }
            }
        }
        CircleVariant::Float => {
            let mut d = 1.25 - r as f64;
            while y > x {
                if d < 0.0 {
                    d += 2.0 * x as f64 + 3.0;
                } else {
                    d += 2.0 * (x - y) as f64 + 5.0;
                    y -= 1;
                }
                x += 1;
                if x <= y {
                    plot(c, x, y, sink);
                }
            }
        }
        CircleVariant::SecondOrder => {
            let (mut d, mut delta_e, mut delta_se) = (1 - r, 3, 5 - 2 * r);
            while y > x {
                if d < 0 {
                    d += delta_e;
                    delta_se += 2;
                } else {
                    d += delta_se;
                    delta_se += 4;
                    y -= 1;
                }
                delta_e += 2;
                x += 1;
                if x <= y {
                    plot(c, x, y, sink);
                }
            }
        }
        CircleVariant::F32 => {
            // The same expressions as `run_f32`, so the same roundings.
            let mut d = 1.25f32 - r as f32;
            while y > x {
                if d < 0.0 {
                    d += 2.0 * x as f32 + 3.0;
                } else {
                    d += 2.0 * (x - y) as f32 + 5.0;
                    y -= 1;
                }
                x += 1;
                if x <= y {
                    plot(c, x, y, sink);
                }
            }
        }
    }
}

/// The pixels `(±x, ±y)` and `(±y, ±x)` around `c` that are distinct: 1, 4 or 8 of them.
///
/// Pixels of a valid trace stay inside i32 (checked by `CircleTrace::new`), and so do x and y,
/// which never exceed R.
#[inline(always)]
fn plot(c: IVec2, x: i64, y: i64, sink: &mut impl FnMut(IVec2)) {
    let (x, y) = (x as i32, y as i32);
    let mut put = |a: i32, b: i32| sink(IVec2::new(c.x + a, c.y + b));
    if x == 0 {
        if y == 0 {
            put(0, 0);
        } else {
            put(0, y);
            put(y, 0);
            put(0, -y);
            put(-y, 0);
        }
    } else if x == y {
        put(x, x);
        put(x, -x);
        put(-x, -x);
        put(-x, x);
    } else {
        put(x, y);
        put(y, x);
        put(y, -x);
        put(x, -y);
        put(-x, -y);
        put(-y, -x);
        put(-y, x);
        put(-x, y);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn octant(r: i64, variant: CircleVariant) -> Vec<(i32, i32)> {
        CircleTrace::new(IVec2::ZERO, r, variant)
            .expect("valid")
            .octant()
            .map(|p| (p.x, p.y))
            .collect()
    }

    #[test]
    fn radius_10_matches_figure_3_by_hand() {
        // d = 1 − 10 = −9, then −6, −1, 6, −3, 8, 5 (SE steps at x = 3, 5, 6).
        let trace = CircleTrace::new(IVec2::ZERO, 10, CircleVariant::Integer).expect("valid");
        let ds: Vec<String> = trace
            .steps()
            .filter_map(|s| s.decision.map(|d| d.d.to_string()))
            .collect();
        assert_eq!(ds, ["-9", "-6", "-1", "6", "-3", "8", "5"]);
        assert_eq!(
            octant(10, CircleVariant::Integer),
            [
                (0, 10),
                (1, 10),
                (2, 10),
                (3, 10),
                (4, 9),
                (5, 9),
                (6, 8),
                (7, 7)
            ]
        );
    }

    #[test]
    fn the_float_form_is_the_integer_form_plus_a_quarter() {
        let trace = CircleTrace::new(IVec2::ZERO, 10, CircleVariant::Float).expect("valid");
        let first = trace.step(0).and_then(|s| s.decision).expect("a decision");
        assert_eq!(first.d, DecisionValue::F64(-8.75));
        assert_eq!(first.d.to_string(), "-8.75");
    }

    #[test]
    fn radius_0_is_the_centre_and_radius_2_crosses_the_diagonal() {
        assert_eq!(octant(0, CircleVariant::Integer), [(0, 0)]);
        let zero = CircleTrace::new(IVec2::new(3, -4), 0, CircleVariant::Integer).expect("ok");
        assert_eq!(zero.pixels().collect::<Vec<_>>(), [IVec2::new(3, -4)]);
        assert_eq!(zero.pixel_count(), 1);
        let two = CircleTrace::new(IVec2::ZERO, 2, CircleVariant::Integer).expect("valid");
        assert!(two.crosses_diagonal());
        assert_eq!(octant(2, CircleVariant::Integer), [(0, 2), (1, 2), (2, 1)]);
        assert_eq!(two.pixel_count(), 12);
    }

    #[test]
    fn last_column_solves_2k2_plus_k_at_least_r2() {
        for r in 0..=3000 {
            let trace = CircleTrace::new(IVec2::ZERO, r, CircleVariant::Integer).expect("ok");
            assert_eq!(trace.decision_count(), trace.steps().count() as u64 - 1);
        }
        assert!(last_column(MAX_RADIUS) > 0);
    }

    #[test]
    fn bad_input_is_an_input_error() {
        assert!(CircleTrace::new(IVec2::ZERO, -1, CircleVariant::Integer).is_err());
        assert!(CircleTrace::new(IVec2::ZERO, MAX_RADIUS + 1, CircleVariant::Integer).is_err());
        assert!(CircleTrace::new(IVec2::ZERO, F32_MAX_RADIUS + 1, CircleVariant::F32).is_err());
        let near_edge = IVec2::new(i32::MAX - 5, 0);
        assert!(CircleTrace::new(near_edge, 6, CircleVariant::Integer).is_err());
        assert!(CircleTrace::new(near_edge, 5, CircleVariant::Integer).is_ok());
        assert_eq!(
            CircleTrace::clamped(near_edge, 100, CircleVariant::Integer).radius,
            5
        );
    }

    #[test]
    fn octants_own_every_boundary_pixel_once() {
        for r in [0, 1, 2, 3, 7, 10, 11] {
            let trace = CircleTrace::new(IVec2::ZERO, r, CircleVariant::Integer).expect("ok");
            let offsets: Vec<IVec2> = trace.octant().collect();
            for octant in Octant::ALL {
                for i in trace.own_indices(octant) {
                    let p = octant.mirror(offsets[i as usize]);
                    assert_eq!(Octant::owning(p), octant, "R = {r}, {p}");
                }
            }
        }
    }

    #[test]
    fn the_notes_plot_the_axis_and_diagonal_pixels_twice() {
        let trace = CircleTrace::new(IVec2::ZERO, 7, CircleVariant::Integer).expect("ok");
        let k = trace.decision_count();
        assert_eq!(trace.plot_count(IVec2::new(0, 7), k), 2);
        assert_eq!(trace.plot_count(IVec2::new(-7, 0), k), 2);
        assert_eq!(trace.plot_count(IVec2::new(5, 5), k), 2);
        assert_eq!(trace.plot_count(IVec2::new(3, 6), k), 1);
        assert_eq!(trace.plot_count(IVec2::new(5, 5), k - 1), 0);
        let centre = CircleTrace::new(IVec2::ZERO, 0, CircleVariant::Integer).expect("ok");
        assert_eq!(centre.plot_count(IVec2::ZERO, 0), 8);
    }

    #[test]
    fn f32_steps_replay_from_checkpoints() {
        let trace = CircleTrace::new(IVec2::ZERO, 5000, CircleVariant::F32).expect("ok");
        let all: Vec<CircleStep> = trace.steps().collect();
        for k in [0, 1, 1023, 1024, 1025, 2048, all.len() as u64 - 1] {
            assert_eq!(trace.step(k), Some(all[k as usize]));
        }
        assert_eq!(trace.step(all.len() as u64), None);
    }

    #[test]
    fn every_variants_fast_path_plots_its_own_steps_once() {
        for variant in CircleVariant::ALL {
            for r in (0..=300).chain([4097, 65_537]) {
                let trace = CircleTrace::new(IVec2::new(7, -3), r, variant).expect("ok");
                let mut drawn = Vec::new();
                draw_circle(&trace, &mut |p| drawn.push(p));
                let mut expected: Vec<IVec2> = trace.pixels().collect();
                assert_eq!(drawn.len(), expected.len(), "{variant:?} R = {r}");
                drawn.sort_by_key(|p| (p.x, p.y));
                expected.sort_by_key(|p| (p.x, p.y));
                assert_eq!(drawn, expected, "{variant:?} R = {r}");
            }
        }
    }

    #[test]
    fn radial_error_is_exact_on_the_axes() {
        let trace = CircleTrace::new(IVec2::ZERO, 10, CircleVariant::Integer).expect("ok");
        assert_eq!(trace.radial_error(IVec2::new(0, 10)), 0.0);
        assert!((trace.radial_error(IVec2::new(7, 7)) - (98f64.sqrt() - 10.0).abs()).abs() < 1e-12);
    }
}
