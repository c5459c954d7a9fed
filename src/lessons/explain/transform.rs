//! The explanation of a product of transformations read both ways (notes §3.2, "Sequences of
//! Transformations"): on points, the factors act from right to left,
//! `M·p = S₁(S₂(…(Sₙ·p)))`; on the coordinate frame, from left to right, each factor acting in
//! the frame the previous ones moved. The lesson's point is carried through the factors from the
//! right, with its coordinates after each.

use super::{Explanation, LineKind};
use crate::lessons::transforms::TransformLesson;
use crate::num;

/// The product's two readings, with the lesson's point after each factor.
pub fn product_readings(lesson: &TransformLesson) -> Explanation {
    let label = lesson.product_label();
    let mut e = Explanation::new(format!("M = {label}"));
    let enabled: Vec<String> = lesson
        .steps
        .iter()
        .filter(|s| s.enabled)
        .map(|s| format!("{:.3}", s.kind.factor()))
        .collect();
    e.push(LineKind::Formula, "M·p = S₁(S₂(…(Sₙ·p)))");
    if enabled.len() > 1 {
        let mut right_to_left = enabled.clone();
        right_to_left.reverse();
        e.push(
            LineKind::Note,
            format!(
                "On points (right to left): first {}.",
                right_to_left.join(", then ")
            ),
        );
        e.push(
            LineKind::Note,
            format!(
                "On the frame (left to right): first {} moves the frame, then each next step \
                 acts in the frame already moved: {}.",
                enabled[0],
                enabled.join(" → ")
            ),
        );
    }
    for (name, h) in lesson.point_trace() {
        e.push(
            LineKind::Substituted,
            format!(
                "{name} = ({}, {}, {}, {})",
                num::fixed(h.x, 3),
                num::fixed(h.y, 3),
                num::fixed(h.z, 3),
                num::fixed(h.w, 3)
            ),
        );
    }
    e
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_point_is_carried_from_the_right() {
        let lesson = TransformLesson::default();
        let e = product_readings(&lesson);
        let last = e
            .of_kind(LineKind::Substituted)
            .last()
            .map(|l| l.text.clone());
        let (name, h) = lesson.point_trace().last().cloned().unwrap_or_default();
        let expected = format!("{name} = ({}", num::fixed(h.x, 3));
        assert!(last.unwrap_or_default().starts_with(&expected), "{e}");
    }
}
