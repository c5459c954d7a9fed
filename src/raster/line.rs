//! The midpoint line algorithm (notes, section 1), in all eight octants.
//!
//! The notes derive the algorithm for `0 < dy/dx < 1`: from the plotted pixel `(x_p, y_p)` the next
//! pixel is `L` (one step east) or `H` (one step north-east), chosen by the sign of
//! `F(M) = (x_p + 1)·dy − (y_p + ½)·dx + B·dx` at the midpoint `M` between them. Doubling `F` keeps
//! it integral: `d = 2F(M)` starts at `2dy − dx` and grows by `L = 2dy` after an east step or by
//! `H = 2(dy − dx)` after a north-east step.
//!
//! Every other octant is the same algorithm on the *major* axis `u` (the axis with the larger
//! extent) and the *minor* axis `v`: `du = max(|dx|, |dy|)`, `dv = min(|dx|, |dy|)`, and each step
//! moves one pixel along `u` and zero or one along `v`, in the signs of `dx` and `dy`.
//!
//! Invariant: the pixel at major step `k` has minor offset `v_k = round(k·dv/du)`, so every pixel is
//! within ½ of the ideal line along the minor axis. That closed form lets [`LineTrace::step`] jump
//! to any step in O(1), so stepping back is exact even on a line of 2³² pixels.
//!
//! All arithmetic is widened: coordinates are `i32`, extents and `d` are `i64`
//! (`|d| ≤ 2·du < 2³⁴`), and the closed form uses `i128` (`2k·dv < 2⁶⁶`). Nothing overflows for any
//! `i32` endpoints.

use std::hint::select_unpredictable;

use glam::IVec2;
use serde::{Deserialize, Serialize};

/// What to do when the midpoint lies exactly on the line (`d = 0`).
///
/// The default is the notes' Figure 1, so the app, the CLI and the notes light the same pixels;
/// [`TieRule::Symmetric`] is the fix the notes' remark "we might need a more careful choice" asks
/// for when the line must look the same drawn either way.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum TieRule {
    /// The notes' Figure 1: `d = 0` counts as `d > 0`, a diagonal step. Not reversible: ties
    /// round away from the start, so `B→A` can light other pixels than `A→B`.
    #[default]
    Diagonal,
    /// Ties round toward the smaller minor coordinate, whichever way the line is drawn, so `A→B`
    /// and `B→A` light the same pixels.
    Symmetric,
    /// `d = 0` counts as `d < 0`, a straight step. Not reversible either.
    Straight,
}

impl TieRule {
    /// Every rule, in the order a menu lists them.
    pub const ALL: [TieRule; 3] = [TieRule::Diagonal, TieRule::Symmetric, TieRule::Straight];

    /// The name the CLI takes (`--tie`).
    pub fn cli_name(self) -> &'static str {
        match self {
            TieRule::Symmetric => "symmetric",
            TieRule::Diagonal => "diagonal",
            TieRule::Straight => "straight",
        }
    }

    /// Parses a [`TieRule::cli_name`].
    pub fn from_cli_name(name: &str) -> Option<TieRule> {
        TieRule::ALL
            .into_iter()
            .find(|rule| rule.cli_name() == name)
    }

    /// A one-line description for menus and tooltips.
    pub fn describe(self) -> &'static str {
        match self {
            TieRule::Diagonal => "diagonal (the notes' Figure 1): d = 0 is treated like d > 0",
            TieRule::Symmetric => {
                "symmetric (reversible): a tie rounds toward the smaller minor coordinate"
            }
            TieRule::Straight => "straight: d = 0 is treated like d < 0",
        }
    }
}

/// The two moves the algorithm chooses between at each step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Choice {
    /// One pixel along the major axis only (the notes' `L`, east in the first octant).
    Straight,
    /// One pixel along both axes (the notes' `H`, north-east in the first octant).
    Diagonal,
}

/// Which increment updated `d`, in the notes' names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Increment {
    /// `L = 2·dv` (the notes' `2dy`), after a straight step.
    L(i64),
    /// `H = 2·(dv − du)` (the notes' `2(dy − dx)`), after a diagonal step.
    H(i64),
}

impl Increment {
    /// The amount added to `d`.
    pub fn value(self) -> i64 {
        match self {
            Increment::L(v) | Increment::H(v) => v,
        }
    }
}

/// One decision: from the plotted pixel, which of the two candidates comes next.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Decision {
    /// `d = 2F(M)` before the decision.
    pub d: i64,
    /// The move taken.
    pub choice: Choice,
    /// The increment added to `d`.
    pub increment: Increment,
    /// `d` after the decision, for the next midpoint.
    pub d_next: i64,
}

/// One step of the trace: the pixel plotted at major step `k` and, unless it is the last pixel,
/// the decision made there.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LineStep {
    /// Major-axis step index, `0..=du`.
    pub k: u64,
    /// The pixel plotted.
    pub pixel: IVec2,
    /// `None` for the last pixel, which the notes plot after the loop.
    pub decision: Option<Decision>,
}

/// A line from `from` to `to`, prepared for stepping: everything the algorithm needs, widened.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LineTrace {
    /// First endpoint.
    pub from: IVec2,
    /// Last endpoint.
    pub to: IVec2,
    /// The tie rule in force.
    pub tie: TieRule,
    /// Major extent `max(|dx|, |dy|)`: the number of decisions.
    pub du: i64,
    /// Minor extent `min(|dx|, |dy|)`.
    pub dv: i64,
    /// `true` when `y` is the major axis (`|dy| > |dx|`).
    pub steep: bool,
    /// Unit step along the major axis, in pixel coordinates.
    pub major_step: IVec2,
    /// Unit step along the minor axis (zero when `dv = 0`).
    pub minor_step: IVec2,
    /// Whether a tie (`d = 0`) takes the diagonal step.
    tie_steps: bool,
}

impl LineTrace {
    /// Prepares the line `from → to` under `tie`. Inlined: [`draw_line`] calls it once per line.
    #[inline]
    pub fn new(from: IVec2, to: IVec2, tie: TieRule) -> LineTrace {
        let dx = i64::from(to.x) - i64::from(from.x);
        let dy = i64::from(to.y) - i64::from(from.y);
        let (adx, ady) = (dx.abs(), dy.abs());
        let steep = ady > adx;
        // Random lines are steep at random: selects, not branches, keep short lines cheap.
        let du = select_unpredictable(steep, ady, adx);
        let dv = select_unpredictable(steep, adx, ady);
        let sx = dx.signum() as i32;
        let sy = dy.signum() as i32;
        let major_step = select_unpredictable(steep, IVec2::new(0, sy), IVec2::new(sx, 0));
        let minor_step = select_unpredictable(steep, IVec2::new(sx, 0), IVec2::new(0, sy));
        let minor_sign = minor_step.x + minor_step.y;
        let tie_steps = match tie {
            TieRule::Diagonal => true,
            TieRule::Straight => false,
            // A diagonal step moves the minor coordinate by `minor_sign`; it goes toward the
            // smaller coordinate exactly when that sign is negative.
            TieRule::Symmetric => minor_sign < 0,
        };
        LineTrace {
            from,
            to,
            tie,
            du,
            dv,
            steep,
            major_step,
            minor_step,
            tie_steps,
        }
    }

    /// The number of pixels, `du + 1`.
    pub fn pixel_count(&self) -> u64 {
        self.du as u64 + 1
    }

    /// The number of decisions, `du` (zero for a zero-length line).
    pub fn decision_count(&self) -> u64 {
        self.du as u64
    }

    /// `d` before the first decision: `2dv − du`.
    pub fn d_initial(&self) -> i64 {
        2 * self.dv - self.du
    }

    /// `L = 2·dv`.
    pub fn l_increment(&self) -> i64 {
        2 * self.dv
    }

    /// `H = 2·(dv − du)`.
    pub fn h_increment(&self) -> i64 {
        2 * (self.dv - self.du)
    }

    /// Whether a tie takes the diagonal step for this line (depends on the rule and, for the
    /// symmetric rule, on the direction of the minor axis).
    pub fn tie_steps(&self) -> bool {
        self.tie_steps
    }

    /// The choice for a decision value `d`.
    pub fn choose(&self, d: i64) -> Choice {
        if d > 0 || (d == 0 && self.tie_steps) {
            Choice::Diagonal
        } else {
            Choice::Straight
        }
    }

    /// The minor offset `v_k = round(k·dv/du)` of pixel `k`, with ties broken as the rule says.
    fn minor_offset(&self, k: u64) -> i64 {
        if self.du == 0 {
            return 0;
        }
        let (k, du, dv) = (i128::from(k), i128::from(self.du), i128::from(self.dv));
        // round half up is ⌊(2k·dv + du) / 2du⌋, round half down is ⌊(2k·dv + du − 1) / 2du⌋;
        // the numerators are non-negative, so integer division is the floor.
        let bias = if self.tie_steps { du } else { du - 1 };
        ((2 * k * dv + bias) / (2 * du)) as i64
    }

    /// The pixel at major offset `k` and minor offset `v`.
    fn pixel_at(&self, k: i64, v: i64) -> IVec2 {
        let from = self.from.as_i64vec2();
        let p = from + self.major_step.as_i64vec2() * k + self.minor_step.as_i64vec2() * v;
        // Every pixel lies between the endpoints, so it fits in i32.
        IVec2::new(p.x as i32, p.y as i32)
    }

    /// `d = 2F(M)` at the midpoint after pixel `k` with minor offset `v`:
    /// `2(k + 1)·dv − (2v + 1)·du`. The products reach 2⁶⁶, so they are formed in `i128`; the
    /// difference is within `[2(dv − du), 2dv]` and fits in `i64`.
    fn d_at(&self, k: i64, v: i64) -> i64 {
        let (k, v) = (i128::from(k), i128::from(v));
        let (du, dv) = (i128::from(self.du), i128::from(self.dv));
        (2 * (k + 1) * dv - (2 * v + 1) * du) as i64
    }

    /// Step `k` in O(1), for any `k` in `0..=du`; `None` past the end.
    pub fn step(&self, k: u64) -> Option<LineStep> {
        if k > self.decision_count() {
            return None;
        }
        let v = self.minor_offset(k);
        let ki = k as i64;
        let decision = (k < self.decision_count()).then(|| {
            let d = self.d_at(ki, v);
            self.decide(d)
        });
        Some(LineStep {
            k,
            pixel: self.pixel_at(ki, v),
            decision,
        })
    }

    /// The decision for `d`: the choice, the increment and the next `d`.
    fn decide(&self, d: i64) -> Decision {
        let choice = self.choose(d);
        let increment = match choice {
            Choice::Straight => Increment::L(self.l_increment()),
            Choice::Diagonal => Increment::H(self.h_increment()),
        };
        Decision {
            d,
            choice,
            increment,
            d_next: d + increment.value(),
        }
    }

    /// The first decision that is a tie (`d = 0`), if the line has one: ties are where
    /// `2(k + 1)·dv / du` is an odd integer, so with `g = gcd(2dv, du)` the first is at
    /// `k + 1 = du/g` when `2dv/g` is odd (and never otherwise). O(1).
    pub fn first_tie(&self) -> Option<u64> {
        if self.du == 0 {
            return None;
        }
        let (a, b) = (2 * self.dv, self.du);
        let g = gcd(a, b);
        let k = b / g - 1;
        ((a / g) % 2 == 1 && k < self.du).then_some(k as u64)
    }

    /// The notes' iteration list read literally ("if d < 0 …; else if d > 0 …", with nothing
    /// for `d = 0` but the first bullet, "increment x"): at the first tie the line steps
    /// straight and `d` stays 0, so every later decision is a tie too and the line runs
    /// straight on along the major axis. `(k of the first tie, the pixel it then ends on)`, or
    /// `None` for a line without a tie. The ending pixel is in 64 bits like the candidates.
    pub fn literal_reading_end(&self) -> Option<(u64, glam::I64Vec2)> {
        let k = self.first_tie()?;
        let at_tie = self.step(k)?.pixel.as_i64vec2();
        let rest = (self.du as u64 - k) as i64;
        Some((k, at_tie + self.major_step.as_i64vec2() * rest))
    }

    /// The unit step the diagonal move adds to the straight one, in pixel coordinates: the
    /// minor step, or, on a line with `dv = 0` (horizontal or vertical), where the minor axis
    /// has no sign, the one of the notes' first octant: `+y` beside a horizontal line (E and
    /// NE), `+x` beside a vertical one (N and NE, or S and SE). Such a line never takes the
    /// diagonal move (`d = −du < 0` throughout), but its two candidates are still two pixels.
    /// `(0, 0)` only for a zero-length line, which has no decision.
    pub fn minor_direction(&self) -> IVec2 {
        match (self.minor_step, self.major_step) {
            (IVec2::ZERO, IVec2::ZERO) => IVec2::ZERO,
            (IVec2::ZERO, major) if major.x == 0 => IVec2::X,
            (IVec2::ZERO, _) => IVec2::Y,
            (minor, _) => minor,
        }
    }

    /// The two candidates for the pixel after `pixel`: `[straight, diagonal]`, in 64 bits: on
    /// a line along the edge of the 32-bit grid the candidate never taken lies one past it.
    /// They differ in every line with a decision ([`LineTrace::minor_direction`]).
    pub fn candidates(&self, pixel: IVec2) -> [glam::I64Vec2; 2] {
        let straight = pixel.as_i64vec2() + self.major_step.as_i64vec2();
        [straight, straight + self.minor_direction().as_i64vec2()]
    }

    /// The unit move of `choice` in pixel coordinates: the major step, plus
    /// [`LineTrace::minor_direction`] for the diagonal move.
    pub fn choice_step(&self, choice: Choice) -> IVec2 {
        match choice {
            Choice::Straight => self.major_step,
            Choice::Diagonal => self.major_step + self.minor_direction(),
        }
    }

    /// The compass name of a move from this line's pixels (`E`, `NE`, `N`, …; y up).
    pub fn choice_name(&self, choice: Choice) -> &'static str {
        compass_name(self.choice_step(choice))
    }

    /// The signed minor-axis distance of pixel `k` from the ideal line, as the exact fraction
    /// `numerator / (2·du)`; its magnitude is at most ½. Zero for a zero-length line.
    pub fn minor_error(&self, k: u64) -> (i128, i128) {
        if self.du == 0 {
            return (0, 1);
        }
        let v = i128::from(self.minor_offset(k));
        let (du, dv) = (i128::from(self.du), i128::from(self.dv));
        (2 * du * v - 2 * i128::from(k) * dv, 2 * du)
    }

    /// The major step index of the pixel whose major coordinate is `major`, if it lies on the line.
    pub fn k_at_major(&self, major: i64) -> Option<u64> {
        let (start, sign) = if self.steep {
            (i64::from(self.from.y), i64::from(self.major_step.y))
        } else {
            (i64::from(self.from.x), i64::from(self.major_step.x))
        };
        let k = if sign == 0 { 0 } else { (major - start) * sign };
        (k >= 0 && k <= self.du && (sign != 0 || major == start)).then_some(k as u64)
    }

    /// Every step in order, by the incremental algorithm of the notes (additions only).
    pub fn steps(&self) -> LineSteps {
        LineSteps {
            trace: *self,
            k: 0,
            v: 0,
            d: self.d_initial(),
        }
    }
}

/// The incremental midpoint algorithm: yields each [`LineStep`] using only additions.
#[derive(Clone, Debug)]
pub struct LineSteps {
    trace: LineTrace,
    k: i64,
    v: i64,
    d: i64,
}

impl Iterator for LineSteps {
    type Item = LineStep;

    fn next(&mut self) -> Option<LineStep> {
        if self.k > self.trace.du {
            return None;
        }
        let pixel = self.trace.pixel_at(self.k, self.v);
        let decision = (self.k < self.trace.du).then(|| {
            let decision = self.trace.decide(self.d);
            self.d = decision.d_next;
            if decision.choice == Choice::Diagonal {
                self.v += 1;
            }
            decision
        });
        let step = LineStep {
            k: self.k as u64,
            pixel,
            decision,
        };
        self.k += 1;
        Some(step)
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left = usize::try_from(self.trace.du + 1 - self.k).unwrap_or(usize::MAX);
        (left, Some(left))
    }
}

/// The greatest common divisor of two non-negative numbers, `gcd(0, b) = b`.
fn gcd(mut a: i64, mut b: i64) -> i64 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// The compass name of a unit step (y up, as in the notes' diagrams).
pub fn compass_name(step: IVec2) -> &'static str {
    match (step.x.signum(), step.y.signum()) {
        (1, 0) => "E",
        (1, 1) => "NE",
        (0, 1) => "N",
        (-1, 1) => "NW",
        (-1, 0) => "W",
        (-1, -1) => "SW",
        (0, -1) => "S",
        (1, -1) => "SE",
        _ => "stay",
    }
}

/// Plots the line `from → to` into `sink`, in drawing order: the fast path, the same decisions as
/// [`LineTrace::steps`].
///
/// The loop is branch-free: which move to make depends on the line's slope in a pattern a branch
/// predictor cannot learn across random lines, so the minor step is masked in rather than jumped
/// to. A tie (`d = 0`) steps diagonally exactly when the rule says so; `d` is an integer, so that
/// is `d > −1` instead of `d > 0`. The major axis gets its own loop so each step updates two
/// scalars, not two vectors. The set-up selects rather than branches on the octant too, and the
/// function is inlined into its caller's sink: on lines of a dozen pixels a mispredicted branch
/// or a call costs as much as the pixels themselves.
#[inline]
pub fn draw_line(from: IVec2, to: IVec2, tie: TieRule, sink: &mut impl FnMut(IVec2)) {
    let trace = LineTrace::new(from, to, tie);
    let (l, h) = (trace.l_increment(), trace.h_increment());
    let threshold = if trace.tie_steps { -1 } else { 0 };
    let d = trace.d_initial();
    let (u, v) = select_unpredictable(trace.steep, (from.y, from.x), (from.x, from.y));
    let (du_sign, dv_sign) = (
        trace.major_step.x + trace.major_step.y,
        trace.minor_step.x + trace.minor_step.y,
    );
    let walk = Walk {
        du: trace.du,
        d,
        l,
        h,
        threshold,
        du_sign,
        dv_sign,
    };
    if trace.steep {
        walk.run(u, v, |u, v| sink(IVec2::new(v, u)));
    } else {
        walk.run(u, v, |u, v| sink(IVec2::new(u, v)));
    }
}

/// [`draw_line`]'s loop in (major, minor) coordinates.
struct Walk {
    du: i64,
    d: i64,
    l: i64,
    h: i64,
    threshold: i64,
    du_sign: i32,
    dv_sign: i32,
}

impl Walk {
    #[inline(always)]
    fn run(self, mut u: i32, mut v: i32, mut emit: impl FnMut(i32, i32)) {
        let mut d = self.d;
        for _ in 0..self.du {
            emit(u, v);
            let diagonal = d > self.threshold;
            u += self.du_sign;
            v += self.dv_sign & -i32::from(diagonal);
            d += if diagonal { self.h } else { self.l };
        }
        emit(u, v);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pixels(from: (i32, i32), to: (i32, i32), tie: TieRule) -> Vec<(i32, i32)> {
        LineTrace::new(from.into(), to.into(), tie)
            .steps()
            .map(|s| (s.pixel.x, s.pixel.y))
            .collect()
    }

    /// The notes' iteration list, read literally, in the line's own frame: `(k of the first
    /// tie, the last pixel)`.
    fn literal_list(trace: &LineTrace) -> (Option<u64>, glam::I64Vec2) {
        let (mut u, mut v, mut d) = (0i64, 0i64, 2 * trace.dv - trace.du);
        let mut first_tie = None;
        for k in 0..trace.du {
            u += 1;
            if d < 0 {
                d += 2 * trace.dv;
            } else if d > 0 {
                v += 1;
                d += 2 * (trace.dv - trace.du);
            } else {
                first_tie.get_or_insert(k as u64);
            }
        }
        let end = trace.from.as_i64vec2()
            + trace.major_step.as_i64vec2() * u
            + trace.minor_step.as_i64vec2() * v;
        (first_tie, end)
    }

    #[test]
    fn the_literal_reading_of_the_tie_runs_straight_on() {
        for dx in -12..=12 {
            for dy in -12..=12 {
                let trace = LineTrace::new(
                    IVec2::new(1, 2),
                    IVec2::new(1 + dx, 2 + dy),
                    TieRule::Diagonal,
                );
                let (tie, end) = literal_list(&trace);
                assert_eq!(trace.first_tie(), tie, "{dx}, {dy}");
                let first = trace
                    .steps()
                    .position(|s| s.decision.is_some_and(|d| d.d == 0));
                assert_eq!(first.map(|k| k as u64), tie, "{dx}, {dy}");
                match trace.literal_reading_end() {
                    Some((_, literal)) => assert_eq!(literal, end, "{dx}, {dy}"),
                    None => assert_eq!(end, trace.to.as_i64vec2(), "{dx}, {dy}"),
                }
            }
        }
        // The notes' own example: (0, 0) → (8, 3) ties at k = 3 and ends at (8, 1).
        let trace = LineTrace::new(IVec2::ZERO, IVec2::new(8, 3), TieRule::Diagonal);
        assert_eq!(
            trace.literal_reading_end(),
            Some((3, glam::I64Vec2::new(8, 1)))
        );
    }

    #[test]
    fn first_octant_matches_figure_1() {
        // dx = 8, dy = 3: d starts at 2·3 − 8 = −2, L = 6, H = −10.
        let trace = LineTrace::new(IVec2::ZERO, IVec2::new(8, 3), TieRule::Diagonal);
        let ds: Vec<i64> = trace
            .steps()
            .filter_map(|s| s.decision.map(|d| d.d))
            .collect();
        assert_eq!(ds, [-2, 4, -6, 0, -10, -4, 2, -8]);
        assert_eq!(
            pixels((0, 0), (8, 3), TieRule::Diagonal),
            [
                (0, 0),
                (1, 0),
                (2, 1),
                (3, 1),
                (4, 2),
                (5, 2),
                (6, 2),
                (7, 3),
                (8, 3)
            ]
        );
    }

    #[test]
    fn zero_length_line_is_one_pixel_and_no_decision() {
        let trace = LineTrace::new(IVec2::new(5, -7), IVec2::new(5, -7), TieRule::Symmetric);
        let steps: Vec<_> = trace.steps().collect();
        assert_eq!(steps.len(), 1);
        assert_eq!(steps[0].pixel, IVec2::new(5, -7));
        assert!(steps[0].decision.is_none());
    }

    #[test]
    fn slope_half_ties_depend_on_rule_and_direction() {
        // (0,0)→(4,2) has ties at x = 1 and x = 3.
        let forward = pixels((0, 0), (4, 2), TieRule::Diagonal);
        let mut backward = pixels((4, 2), (0, 0), TieRule::Diagonal);
        backward.reverse();
        assert_ne!(forward, backward, "the notes' rule is not reversible");
        let forward = pixels((0, 0), (4, 2), TieRule::Symmetric);
        let mut backward = pixels((4, 2), (0, 0), TieRule::Symmetric);
        backward.reverse();
        assert_eq!(forward, backward);
        assert_eq!(forward, [(0, 0), (1, 0), (2, 1), (3, 1), (4, 2)]);
    }

    #[test]
    fn closed_form_d_does_not_overflow_across_the_whole_range() {
        let trace = LineTrace::new(
            IVec2::new(i32::MIN, i32::MIN),
            IVec2::new(i32::MAX, i32::MAX - 1),
            TieRule::Symmetric,
        );
        let k = trace.decision_count() - 1;
        let d = trace
            .step(k)
            .and_then(|s| s.decision)
            .expect("last decision")
            .d;
        assert!(d >= trace.h_increment() && d <= trace.l_increment());
    }

    #[test]
    fn compass_names_follow_the_octant() {
        let steep_back = LineTrace::new(IVec2::ZERO, IVec2::new(-2, -9), TieRule::Symmetric);
        assert_eq!(steep_back.choice_name(Choice::Straight), "S");
        assert_eq!(steep_back.choice_name(Choice::Diagonal), "SW");
    }

    #[test]
    fn k_at_major_inverts_the_major_coordinate() {
        let trace = LineTrace::new(IVec2::new(10, 0), IVec2::new(2, 3), TieRule::Symmetric);
        assert_eq!(trace.k_at_major(10), Some(0));
        assert_eq!(trace.k_at_major(2), Some(8));
        assert_eq!(trace.k_at_major(11), None);
        let point = LineTrace::new(IVec2::ONE, IVec2::ONE, TieRule::Symmetric);
        assert_eq!(point.k_at_major(1), Some(0));
        assert_eq!(point.k_at_major(2), None);
    }
}
