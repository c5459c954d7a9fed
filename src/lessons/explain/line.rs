//! The explanation of one midpoint-line decision (notes §1), in any octant and under the
//! lesson's tie rule.
//!
//! In the line's own frame, `u` along the major axis and `v` along the minor one, both counted
//! from `(x0, y0)`, the implicit line is `F(u, v) = dv·u − du·v` (zero on the line, positive
//! below it). At step `k` the pixel is `(k, v)` and the midpoint between the two candidates is
//! `M = (k + 1, v + ½)`, so `d = 2F(M) = 2(k + 1)·dv − (2v + 1)·du`, an integer. The next
//! midpoint is `M + (1, 0)` after a straight step and `M + (1, 1)` after a diagonal one, so
//! `d` changes by `2F(M′) − 2F(M) = 2dv` (`L`) or `2dv − 2du` (`H`): the derivation is shown
//! with the current numbers. All arithmetic is in `i128`, exact for any `i32` endpoints.
//!
//! What the student reads is in the true `x, y` of the line's octant: the candidates, `M`, and
//! the moves that take `M` to the next midpoint (the frame's `(1, 0)` and `(1, 1)` mapped back
//! by [`LineTrace::choice_step`]); beside a horizontal or vertical line, where `dv = 0` gives
//! the minor axis no sign, the diagonal candidate is the notes' first-octant one
//! ([`LineTrace::minor_direction`]), so the two candidates are still two pixels. The verdict
//! states the notes' sign rule: `F < 0` above the line, `M` above → `L`.

use glam::IVec2;

use super::{ExplainStep, Explanation, LineKind, half, signed};
use crate::num;
use crate::raster::line::{Choice, LineStep, LineTrace};

impl ExplainStep for LineTrace {
    fn explain_step(&self, step: &LineStep) -> Option<Explanation> {
        Some(line_step(self, step))
    }
}

/// The explanation of `step` of `trace`: the candidates, `d = 2F(M)` with its numbers, the
/// notes' own form in their octant, the updates `L` and `H` derived from `F(M′) − F(M)`, and the
/// verdict. Quiz mode hides every line that shows `d` or the choice.
pub fn line_step(trace: &LineTrace, step: &LineStep) -> Explanation {
    let mut e = Explanation::new(format!("Step {} of {}", step.k, trace.decision_count()));
    let p = step.pixel;
    let Some(decision) = step.decision else {
        e.push(
            LineKind::Note,
            format!(
                "The loop has ended: the last pixel (x1, y1) = ({}, {}) is plotted after it, as \
                 in Figure 1. The line has {} pixels.",
                p.x,
                p.y,
                trace.pixel_count()
            ),
        );
        return e;
    };
    let [straight, diagonal] = trace.candidates(p);
    let (s_name, d_name) = (
        trace.choice_name(Choice::Straight),
        trace.choice_name(Choice::Diagonal),
    );
    let minor = trace.minor_direction();
    let offset = p.as_i64vec2() - trace.from.as_i64vec2();
    let k = i128::from(step.k);
    let v = i128::from(offset.dot(trace.minor_step.as_i64vec2()));
    let (du, dv) = (i128::from(trace.du), i128::from(trace.dv));
    let twice_m = straight * 2 + minor.as_i64vec2();

    e.push(
        LineKind::Note,
        format!("Plotted: (x_p, y_p) = ({}, {})", p.x, p.y),
    );
    e.push(
        LineKind::Note,
        format!(
            "Candidates: {s_name} = ({}, {}) and {d_name} = ({}, {})",
            straight.x, straight.y, diagonal.x, diagonal.y
        ),
    );
    e.push(
        LineKind::Substituted,
        format!(
            "Midpoint between them: M = ({}, {})",
            half(i128::from(twice_m.x)),
            half(i128::from(twice_m.y))
        ),
    );
    let (u_axis, v_axis) = if trace.steep { ("y", "x") } else { ("x", "y") };
    e.push(
        LineKind::Note,
        format!(
            "k = {k} steps along the major axis ({u_axis}), v = {v} along the minor axis \
             ({v_axis}), from (x0, y0); du = {du}, dv = {dv}."
        ),
    );
    e.push(LineKind::Formula, "d = 2F(M) = 2(k + 1)·dv − (2v + 1)·du");
    let d = 2 * (k + 1) * dv - (2 * v + 1) * du;
    e.push_secret(
        LineKind::Substituted,
        format!("  = 2·({k} + 1)·{dv} − (2·{v} + 1)·{du} = {d}"),
    );
    e.push_secret(LineKind::Substituted, format!("F(M) = d / 2 = {}", half(d)));
    if let Some(notes) = notes_form(trace, p) {
        e.push(
            LineKind::Formula,
            "Notes: F(M) = (x_p + 1)·dy − (y_p + ½)·dx + B·dx",
        );
        e.push_secret(LineKind::Substituted, notes);
    }
    // The verdict states the notes' sign rule (§1) in their words; off their octant, "above" is
    // the side of the diagonal candidate along the minor axis, where F decreases.
    if !in_notes_frame(trace) {
        e.push(
            LineKind::Note,
            format!(
                "In this octant “above” means on the {d_name} side, one step along {v_axis} \
                 from the straight candidate: L is {s_name}, H is {d_name}."
            ),
        );
    }
    let verdict = match d.signum() {
        -1 => format!(
            "F(M) = {} < 0: M is above the line (F < 0 above, > 0 below) → L = {s_name}",
            half(d)
        ),
        1 => format!(
            "F(M) = {} > 0: M is below the line (F < 0 above, > 0 below) → H = {d_name}",
            half(d)
        ),
        _ => format!(
            "F(M) = 0: M is on the line, a tie; the {} rule takes {}",
            trace.tie.cli_name(),
            trace.choice_name(decision.choice)
        ),
    };
    e.push_secret(LineKind::Verdict, verdict);
    if let Some((_, end)) = trace
        .literal_reading_end()
        .filter(|&(tie, end)| tie == step.k && end != trace.to.as_i64vec2())
    {
        let bullet = if in_notes_frame(trace) {
            "increment x".to_owned()
        } else {
            format!("increment x, here one step {s_name}")
        };
        e.push_secret(
            LineKind::Note,
            format!(
                "Read literally, the notes' list (“if d < 0 …; else if d > 0 …”) has nothing \
                 for this tie but its first bullet, {bullet}: y and d stay, so d is 0 again at \
                 every later decision, and the line runs straight on to ({}, {}) instead of \
                 ending at ({}, {}).",
                end.x, end.y, trace.to.x, trace.to.y
            ),
        );
    }

    // The update of d, derived from F at the next midpoint, for both moves.
    let (s_step, d_step) = (
        trace.choice_step(Choice::Straight),
        trace.choice_step(Choice::Diagonal),
    );
    e.push(
        LineKind::Formula,
        format!(
            "Next midpoint: M′ = M + ({}, {}) after {s_name}, M + ({}, {}) after {d_name}; \
             d changes by 2F(M′) − 2F(M)",
            s_step.x, s_step.y, d_step.x, d_step.y
        ),
    );
    let next = |dv_steps: i128| 2 * (k + 2) * dv - (2 * (v + dv_steps) + 1) * du;
    let (d_s, d_d) = (next(0), next(1));
    e.push_secret(
        LineKind::Substituted,
        format!(
            "{s_name}: [2·{}·{dv} − {}·{du}] − [2·{}·{dv} − {}·{du}] = {d_s} − {} = {} = 2dv = L",
            k + 2,
            2 * v + 1,
            k + 1,
            2 * v + 1,
            signed(d),
            d_s - d
        ),
    );
    e.push_secret(
        LineKind::Substituted,
        format!(
            "{d_name}: [2·{}·{dv} − {}·{du}] − [2·{}·{dv} − {}·{du}] = {d_d} − {} = {} = 2(dv − du) = H",
            k + 2,
            2 * v + 3,
            k + 1,
            2 * v + 1,
            signed(d),
            d_d - d
        ),
    );
    let (name, symbol) = match decision.choice {
        Choice::Straight => (s_name, "L"),
        Choice::Diagonal => (d_name, "H"),
    };
    e.push_secret(
        LineKind::Verdict,
        format!(
            "→ {name}: d ← d + {symbol} = {} + {} = {}",
            decision.d,
            signed(decision.increment.value()),
            decision.d_next
        ),
    );
    e
}

/// Whether the line's straight and diagonal moves are the notes' E and NE, so that "above"
/// means larger y.
fn in_notes_frame(trace: &LineTrace) -> bool {
    trace.choice_step(Choice::Straight) == IVec2::X
        && trace.choice_step(Choice::Diagonal) == IVec2::ONE
}

/// In the notes' own octant (0 ≤ dy ≤ dx), `F(M)` in the notes' form
/// `(x_p + 1)·dy − (y_p + ½)·dx + B·dx` with the current values.
fn notes_form(trace: &LineTrace, p: IVec2) -> Option<String> {
    let (dx, dy) = (
        i128::from(trace.to.x) - i128::from(trace.from.x),
        i128::from(trace.to.y) - i128::from(trace.from.y),
    );
    if !(dx > 0 && (0..=dx).contains(&dy)) {
        return None;
    }
    let (x0, y0) = (i128::from(trace.from.x), i128::from(trace.from.y));
    let b_dx = y0 * dx - x0 * dy;
    let (xp, yp) = (i128::from(p.x), i128::from(p.y));
    let two_f = 2 * (xp + 1) * dy - (2 * yp + 1) * dx + 2 * b_dx;
    Some(format!(
        "  = {}·{dy} − {}·{dx} + {} = {}",
        xp + 1,
        half(2 * yp + 1),
        signed(b_dx),
        half(two_f)
    ))
}

/// The distance of pixel `k` from the ideal line along the minor axis, as a reduced fraction
/// and a decimal: `"1/8 = 0.1250"` (at most ½).
pub fn distance_from_line(trace: &LineTrace, k: u64) -> String {
    let (num, den) = trace.minor_error(k);
    if num == 0 {
        return "0".to_owned();
    }
    let g = gcd(num.unsigned_abs(), den.unsigned_abs()).max(1) as i128;
    let (num, den) = (num.abs() / g, den / g);
    format!("{num}/{den} = {}", num::kept(num as f64 / den as f64, 4))
}

fn gcd(mut a: u128, mut b: u128) -> u128 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::line::TieRule;

    #[test]
    fn the_first_step_of_figure_1_is_substituted() {
        let trace = LineTrace::new(IVec2::new(0, 0), IVec2::new(8, 3), TieRule::Diagonal);
        let step = trace
            .step(0)
            .unwrap_or_else(|| unreachable!("the line has 8 steps"));
        let e = line_step(&trace, &step);
        let text = e.to_string();
        assert!(text.contains("= 2·(0 + 1)·3 − (2·0 + 1)·8 = -2"), "{text}");
        assert!(text.contains("= 6 = 2dv = L"), "{text}");
        assert!(text.contains("= -10 = 2(dv − du) = H"), "{text}");
        assert!(text.contains("→ E: d ← d + L = -2 + 6 = 4"), "{text}");
        // The quiz shows the formula but neither d nor the choice.
        let quiz: String = e.shown(true).map(|l| l.text.clone()).collect();
        assert!(quiz.contains("d = 2F(M)") && !quiz.contains("-2") && !quiz.contains('→'));
    }

    #[test]
    fn the_distance_from_the_line_is_a_reduced_fraction() {
        let trace = LineTrace::new(IVec2::new(0, 0), IVec2::new(8, 3), TieRule::Diagonal);
        // Pixel 1 is (1, 0); the line is at y = 3/8 there.
        assert_eq!(distance_from_line(&trace, 1), "3/8 = 0.3750");
        assert_eq!(distance_from_line(&trace, 0), "0");
    }
}
