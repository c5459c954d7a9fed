//! The Circles exercise (notes §2): trace the first octant of the midpoint circle, answering at
//! each step either `d` or the next pixel (`E` or `SE`), and from level 2 on where a plotted
//! pixel lands in another octant (the notes' `circlepoints`).
//!
//! Level 1 is the notes' Figure 3 (`d = 5/4 − R` in double precision, centre at the origin,
//! `5 ≤ R ≤ 12`); level 2 any of the exact variants (the integer form `d = 1 − R` has ties,
//! `d = 0`, which go `SE`), a centre off the origin and `2 ≤ R ≤ 20`; level 3 radii up to 10⁶,
//! asked from a step in the middle of the octant.

use glam::IVec2;

use super::{Case, Expected, Level, NextPixel, Question, coin, pick};
use crate::lessons::explain::circle::circle_step;
use crate::lessons::explain::{Explanation, LineKind};
use crate::random::SplitMix64;
use crate::raster::circle::{CircleChoice, CircleTrace, CircleVariant, Octant};

/// Decisions asked at each level.
const ASKED: [u64; 3] = [8, 8, 6];

/// The variants dealt from level 2 on: the exact ones (`f32` is the accuracy lesson's).
const EXACT: [CircleVariant; 3] = [
    CircleVariant::Float,
    CircleVariant::Integer,
    CircleVariant::SecondOrder,
];

/// Deals a circle and asks about its decisions.
pub(super) fn deal(rng: &mut SplitMix64, level: Level) -> Case {
    let (center, radius, variant) = match level {
        Level::First => (IVec2::ZERO, pick(rng, 5, 12), CircleVariant::Float),
        Level::Any => (
            IVec2::new(pick(rng, -5, 5) as i32, pick(rng, -5, 5) as i32),
            pick(rng, 2, 20),
            EXACT[rng.below(3) as usize],
        ),
        Level::Large => (
            IVec2::new(
                pick(rng, -1_000_000, 1_000_000) as i32,
                pick(rng, -1_000_000, 1_000_000) as i32,
            ),
            pick(rng, 1000, 1_000_000),
            EXACT[rng.below(3) as usize],
        ),
    };
    // Every dealt radius is below 2³⁰ and every centre ± R inside i32.
    let trace = CircleTrace::clamped(center, radius, variant);
    let asked = ASKED[usize::from(level.number() - 1)];
    let decisions = trace.decision_count();
    let first = match level {
        Level::Large => pick(rng, 0, decisions.saturating_sub(asked) as i64) as u64,
        _ => 0,
    };
    let last = (first + asked).min(decisions);
    let mut questions: Vec<Question> = (first..last)
        .filter_map(|k| trace.step(k))
        .filter_map(|step| {
            let decision = step.decision?;
            let p = trace.pixel(step.offset);
            let at = format!(
                "Step {}, plotted (x_p, y_p) = ({}, {}) from the centre, pixel ({}, {})",
                step.k, step.offset.x, step.offset.y, p.x, p.y
            );
            let explanation = circle_step(&trace, &step);
            let tie = decision.d.as_f64() == 0.0;
            Some(if !tie && coin(rng) {
                Question {
                    prompt: format!("{at}: d"),
                    expected: Expected::Number {
                        value: decision.d.as_f64(),
                        tolerance: 0.0,
                    },
                    explanation,
                    next_pixel: None,
                }
            } else {
                Question {
                    prompt: format!("{at}: the next pixel"),
                    expected: Expected::Choice {
                        options: vec!["E".to_owned(), "SE".to_owned()],
                        right: usize::from(decision.choice == CircleChoice::SE),
                    },
                    explanation,
                    next_pixel: Some(NextPixel {
                        plotted: on_grid(&trace, step.offset),
                        candidates: step.candidates().map(|c| on_grid(&trace, c)).to_vec(),
                    }),
                }
            })
        })
        .collect();
    if level != Level::First
        && let Some(step) = trace.step(pick(rng, first as i64, last as i64) as u64)
    {
        let octant = Octant::ALL[1 + rng.below(7) as usize];
        questions.push(mirror_question(&trace, step.offset, octant));
    }
    Case {
        setup: vec![
            format!(
                "Midpoint circle of radius R = {} around ({}, {}), the first octant from (0, R) \
                 clockwise to the diagonal.",
                trace.radius, center.x, center.y
            ),
            format!("Decision variable: {}.", variant.describe()),
            "At each step, give d at the midpoint M = (x_p + 1, y_p − ½), or the next pixel."
                .to_owned(),
        ],
        questions,
    }
}

/// Where the first-octant pixel at `offset` is drawn in `octant`, as a pixel.
fn mirror_question(trace: &CircleTrace, offset: IVec2, octant: Octant) -> Question {
    let image = trace.pixel(octant.mirror(offset));
    let (c, m) = (trace.center, octant.mirror(offset));
    let mut explanation = Explanation::new(format!("Octant {}", octant.index()));
    explanation.push(
        LineKind::Formula,
        format!(
            "circlepoints draws (x, y) in octant {} as {}, from the centre",
            octant.index(),
            octant.formula()
        ),
    );
    explanation.push_secret(
        LineKind::Substituted,
        format!(
            "(x, y) = ({}, {}) → ({}, {}); plus the centre ({}, {}) = ({}, {})",
            offset.x, offset.y, m.x, m.y, c.x, c.y, image.x, image.y
        ),
    );
    Question {
        prompt: format!(
            "The pixel (x_p, y_p) = ({}, {}) from the centre, drawn in octant {} (numbered \
             clockwise from 0 at the top): its pixel x, y",
            offset.x,
            offset.y,
            octant.index()
        ),
        expected: Expected::Numbers {
            names: vec!["x".to_owned(), "y".to_owned()],
            values: vec![f64::from(image.x), f64::from(image.y)],
            tolerance: 0.0,
        },
        explanation,
        next_pixel: None,
    }
}

/// The pixel at `offset` from the circle's centre, unclamped.
fn on_grid(trace: &CircleTrace, offset: IVec2) -> [i64; 2] {
    let p = trace.center.as_i64vec2() + offset.as_i64vec2();
    [p.x, p.y]
}
