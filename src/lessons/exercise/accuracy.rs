//! The Cost of accuracy exercise (notes §2 and the lesson's measurements): predict, before
//! measuring, how four ways of drawing a circle of radius `R` rank by what they get wrong —
//! the gaps they leave and the pixels they plot more than once — as the lesson's
//! [`CircleError`] counts them. Both are whole counts of the same pixels on every machine, so
//! the ordering is checked exactly; orderings by time are not asked, since a time measured on
//! the student's machine cannot be checked against a code.
//!
//! The methods are dealt in a shuffled order and labelled `A`–`D`; methods that tie may be
//! given in either order. Level 1 deals `10 ≤ R ≤ 40`, level 2 `41 ≤ R ≤ 200`, level 3
//! `201 ≤ R ≤ 2000`, where 64 parametric steps leave more gaps.

use super::{Case, Expected, Level, Question, pick};
use crate::accuracy::circles::{CircleError, CircleMethod, plotted};
use crate::lessons::explain::{Explanation, LineKind};
use crate::random::SplitMix64;
use crate::raster::circle::CircleVariant;

/// The methods compared.
const METHODS: [CircleMethod; 4] = [
    CircleMethod::SqrtPerColumn,
    CircleMethod::Parametric(64),
    CircleMethod::ParametricEightR,
    CircleMethod::Midpoint(CircleVariant::Integer),
];

/// Deals a radius and an order of the methods, and asks for their ranking by gaps and by
/// duplicates.
pub(super) fn deal(rng: &mut SplitMix64, level: Level) -> Case {
    let r = match level {
        Level::First => pick(rng, 10, 40),
        Level::Any => pick(rng, 41, 200),
        Level::Large => pick(rng, 201, 2000),
    };
    // A Fisher–Yates shuffle, in integers.
    let mut methods = METHODS;
    for i in (1..methods.len()).rev() {
        methods.swap(i, rng.below(i as u32 + 1) as usize);
    }
    let errors: Vec<CircleError> = methods
        .iter()
        // Every dealt radius is in the methods' range, 1 to 2²⁴.
        .map(|&m| CircleError::of(r, &plotted(m, r).unwrap_or_default()))
        .collect();
    let letters = super::answer::letters(methods.len());
    let names: Vec<String> = methods.iter().map(|m| m.name()).collect();
    let ranking = |what: &str, keys: Vec<u64>| {
        let mut e = Explanation::new(format!("{what} at R = {r}"));
        e.push(
            LineKind::Note,
            "gaps: steps between angularly consecutive pixels that are not 8-neighbours; \
             duplicates: plots of a pixel beyond its first",
        );
        for ((letter, name), key) in letters.iter().zip(&names).zip(&keys) {
            e.push_secret(
                LineKind::Substituted,
                format!("{letter} = {name}: {key} {what}"),
            );
        }
        let expected = Expected::Order {
            items: names.clone(),
            keys,
        };
        (expected, e)
    };
    let (by_gaps, gaps_e) = ranking("gaps", errors.iter().map(|e| e.gaps).collect());
    let (by_duplicates, duplicates_e) =
        ranking("duplicates", errors.iter().map(|e| e.duplicates).collect());
    let listed: Vec<String> = letters
        .iter()
        .zip(&names)
        .map(|(l, n)| format!("{l} = {n}"))
        .collect();
    Case {
        setup: vec![
            format!(
                "A circle of radius R = {r} around the origin, drawn four ways: {}.",
                listed.join(", ")
            ),
            "sqrt per column: two pixels per column from √(R² − x²); parametric N: N samples of \
             (R cos θ, R sin θ), 8R of them for parametric 8R; integer: the midpoint algorithm."
                .to_owned(),
        ],
        questions: vec![
            Question {
                prompt: "The four ordered by gaps left, fewest first".to_owned(),
                expected: by_gaps,
                explanation: gaps_e,
                next_pixel: None,
            },
            Question {
                prompt: "The four ordered by duplicate plots, fewest first".to_owned(),
                expected: by_duplicates,
                explanation: duplicates_e,
                next_pixel: None,
            },
        ],
    }
}
