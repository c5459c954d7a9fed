//! The explanation of one midpoint-circle decision in the first octant (notes §2).
//!
//! `F(x, y) = x² + y² − R²` is negative inside the circle. From `(x_p, y_p)` the midpoint
//! between E and SE is `M = (x_p + 1, y_p − ½)`; the next midpoint is `(x_p + 2, y_p − ½)` after
//! E and `(x_p + 2, y_p − 3/2)` after SE, so
//!
//! ```text
//! F(M′) − F(M) = (x_p + 2)² − (x_p + 1)²                              = 2x_p + 3        (E)
//! F(M′) − F(M) = (x_p + 2)² − (x_p + 1)² + (y_p − 3/2)² − (y_p − ½)²  = 2(x_p − y_p) + 5 (SE)
//! ```
//!
//! Both are shown with the current numbers. `F(M)` is an integer plus ¼, printed exactly from
//! `4F(M)` in `i128`.

use super::{ExplainStep, Explanation, LineKind, signed};
use crate::raster::circle::{CircleChoice, CircleStep, CircleTrace, CircleVariant};

impl ExplainStep for CircleTrace {
    fn explain_step(&self, step: &CircleStep) -> Option<Explanation> {
        Some(circle_step(self, step))
    }
}

/// The explanation of `step` of `trace`: the candidates, `F(M)` with its numbers, what `d` is
/// in the trace's variant, the updates derived from `F(M′) − F(M)`, and the verdict. Quiz mode
/// hides the lines that show `F(M)`, `d` or the choice.
pub fn circle_step(trace: &CircleTrace, step: &CircleStep) -> Explanation {
    let mut e = Explanation::new(format!("Step {} of {}", step.k, trace.decision_count()));
    let (x, y) = (i128::from(step.offset.x), i128::from(step.offset.y));
    let Some(decision) = step.decision else {
        e.push(
            LineKind::Note,
            format!(
                "The loop has ended (y ≤ x): (x_p, y_p) = ({x}, {y}) is the last first-octant \
                 pixel. With its mirrors the circle has {} distinct pixels.",
                trace.pixel_count()
            ),
        );
        return e;
    };
    let [east, south_east] = step.candidates();
    let r = i128::from(trace.radius);
    e.push(
        LineKind::Note,
        format!("Plotted: (x_p, y_p) = ({x}, {y}), with its 7 mirrors"),
    );
    e.push(
        LineKind::Note,
        format!(
            "Candidates: E = ({}, {}) and SE = ({}, {})",
            east.x, east.y, south_east.x, south_east.y
        ),
    );
    e.push(
        LineKind::Substituted,
        format!(
            "M = (x_p + 1, y_p − ½) = ({}, {})",
            x + 1,
            quarter(4 * y - 2)
        ),
    );
    e.push(LineKind::Formula, "F(M) = (x_p + 1)² + (y_p − ½)² − R²");
    let four_f = 4 * (x + 1) * (x + 1) + (2 * y - 1) * (2 * y - 1) - 4 * r * r;
    e.push_secret(
        LineKind::Substituted,
        format!(
            "     = {}² + {}² − {r}² = {}",
            x + 1,
            quarter(4 * y - 2),
            quarter(four_f)
        ),
    );
    e.push_secret(
        LineKind::Substituted,
        format!("d = {}  ({})", decision.d, d_meaning(trace.variant)),
    );
    let verdict = if decision.d.is_negative() {
        "d < 0: M is inside the circle, so the circle passes above M → E"
    } else {
        "d ≥ 0: M is outside the circle, so the circle passes below M → SE"
    };
    e.push_secret(LineKind::Verdict, verdict);

    // The updates, from F at the next midpoint; they do not depend on d, so the quiz shows them.
    e.push(
        LineKind::Formula,
        "Next midpoint: M′ = (x_p + 2, y_p − ½) after E, (x_p + 2, y_p − 3/2) after SE; \
         d changes by F(M′) − F(M)",
    );
    let along_x = (x + 2) * (x + 2) - (x + 1) * (x + 1);
    e.push(
        LineKind::Substituted,
        format!(
            "E:  (x_p + 2)² − (x_p + 1)² = {}² − {}² = {along_x} = 2x_p + 3 = ΔE",
            x + 2,
            x + 1
        ),
    );
    // (y − 3/2)² − (y − ½)² in quarters: ((2y − 3)² − (2y − 1)²)/4 = −2y + 2.
    let along_y = ((2 * y - 3) * (2 * y - 3) - (2 * y - 1) * (2 * y - 1)) / 4;
    e.push(
        LineKind::Substituted,
        format!(
            "SE: (x_p + 2)² − (x_p + 1)² + (y_p − 3/2)² − (y_p − ½)² = {along_x} + ({}² − {}²) \
             = {along_x} + {} = {} = 2(x_p − y_p) + 5 = ΔSE",
            quarter(4 * y - 6),
            quarter(4 * y - 2),
            signed(along_y),
            along_x + along_y
        ),
    );
    let (symbol, value) = match decision.choice {
        CircleChoice::E => ("ΔE", decision.delta_e),
        CircleChoice::SE => ("ΔSE", decision.delta_se),
    };
    e.push_secret(
        LineKind::Verdict,
        format!(
            "→ {}: d ← d + {symbol} = {} + {} = {}",
            decision.choice.name(),
            decision.d,
            signed(value),
            decision.d_next
        ),
    );
    e
}

/// A number given in quarters, printed exactly: `-35` → `-8.75`.
fn quarter(four: i128) -> String {
    let sign = if four < 0 { "-" } else { "" };
    let (whole, rest) = (four.abs() / 4, four.abs() % 4);
    let fraction = ["", ".25", ".5", ".75"][rest as usize];
    format!("{sign}{whole}{fraction}")
}

/// What `d` is in each variant, relative to `F(M)`.
fn d_meaning(variant: CircleVariant) -> &'static str {
    match variant {
        CircleVariant::Integer | CircleVariant::SecondOrder => "F(M) − ¼: same sign, integers only",
        CircleVariant::Float => "F(M) in f64, from 5/4 − R",
        CircleVariant::F32 => {
            "F(M) in f32: its ¼ is lost from 2²², harmlessly; from 2²⁴ odd values round too"
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::IVec2;

    fn first(radius: i64) -> Explanation {
        let trace = CircleTrace::new(IVec2::ZERO, radius, CircleVariant::Integer)
            .unwrap_or_else(|e| unreachable!("{e}"));
        let step = trace
            .step(0)
            .unwrap_or_else(|| unreachable!("R ≥ 1 has a step"));
        circle_step(&trace, &step)
    }

    #[test]
    fn f_of_m_is_printed_exactly() {
        // R = 10, first step: F(1, 9.5) = 1 + 90.25 − 100 = −8.75.
        assert!(first(10).to_string().contains("= 1² + 9.5² − 10² = -8.75"));
        // R = 1: F(1, 0.5) = 1 + 0.25 − 1 = 0.25.
        assert!(first(1).to_string().contains("= 1² + 0.5² − 1² = 0.25"));
    }

    #[test]
    fn the_updates_are_derived_with_the_numbers() {
        // R = 10 at (0, 10): ΔE = 2·0 + 3 = 3; ΔSE = 2(0 − 10) + 5 = −15.
        let text = first(10).to_string();
        assert!(text.contains("= 2² − 1² = 3 = 2x_p + 3"), "{text}");
        assert!(
            text.contains("= 3 + (8.5² − 9.5²) = 3 + (-18) = -15 = 2(x_p − y_p) + 5"),
            "{text}"
        );
    }

    #[test]
    fn quarters_are_exact() {
        assert_eq!(quarter(-35), "-8.75");
        assert_eq!(quarter(2), "0.5");
        assert_eq!(quarter(8), "2");
    }
}
