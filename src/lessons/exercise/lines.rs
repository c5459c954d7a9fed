//! The Lines exercise (notes §1): trace the midpoint algorithm, answering at each step either
//! the value of `d = 2F(M)` or the next pixel (the straight or the diagonal candidate, `E` or
//! `NE` in the notes' octant). A tie (`d = 0`) is always asked as a choice, since only the tie
//! rule decides it.
//!
//! Level 1 is the notes' octant (`0 ≤ dy ≤ dx ≤ 8`) with Figure 1's rule; level 2 any of the
//! eight octants and any tie rule, a third of its lines with slope ½ so that the first decision
//! is a tie; level 3 endpoints up to 10⁹ and lines up to 10⁶ long, asked from a step in the
//! middle, where `d` is large.

use glam::IVec2;

use super::{Case, Expected, Level, NextPixel, Question, coin, pick};
use crate::lessons::explain::line::line_step;
use crate::random::SplitMix64;
use crate::raster::line::{Choice, LineTrace, TieRule};

/// Decisions asked at levels 1 and 2 (all of a short line's) and at level 3.
const ASKED: [u64; 3] = [8, 8, 6];

/// Deals a line and asks about its decisions.
pub(super) fn deal(rng: &mut SplitMix64, level: Level) -> Case {
    let (from, du, dv, steep, signs, tie) = match level {
        Level::First => {
            let from = IVec2::new(pick(rng, 0, 4) as i32, pick(rng, 0, 4) as i32);
            let du = pick(rng, 3, 8);
            (from, du, pick(rng, 0, du), false, [1, 1], TieRule::Diagonal)
        }
        Level::Any => {
            let from = IVec2::new(pick(rng, -5, 5) as i32, pick(rng, -5, 5) as i32);
            let (du, dv) = if rng.below(3) == 0 {
                let dv = pick(rng, 1, 5);
                (2 * dv, dv)
            } else {
                let du = pick(rng, 2, 10);
                (du, pick(rng, 0, du))
            };
            (from, du, dv, coin(rng), signs(rng), tie(rng))
        }
        Level::Large => {
            let limit = 1_000_000_000;
            let from = IVec2::new(
                pick(rng, -limit, limit) as i32,
                pick(rng, -limit, limit) as i32,
            );
            let du = pick(rng, 1000, 1_000_000);
            (from, du, pick(rng, 0, du), coin(rng), signs(rng), tie(rng))
        }
    };
    let (u, v) = (du * signs[0], dv * signs[1]);
    let delta = if steep { (v, u) } else { (u, v) };
    let to = IVec2::new(from.x + delta.0 as i32, from.y + delta.1 as i32);
    let trace = LineTrace::new(from, to, tie);

    let asked = ASKED[usize::from(level.number() - 1)];
    let first = match level {
        Level::Large => pick(rng, 0, du - asked as i64) as u64,
        _ => 0,
    };
    let last = (first + asked).min(trace.decision_count());
    let questions = (first..last)
        .filter_map(|k| trace.step(k))
        .filter_map(|step| {
            let decision = step.decision?;
            let p = step.pixel;
            let explanation = line_step(&trace, &step);
            let at = format!("Step {}, plotted ({}, {})", step.k, p.x, p.y);
            let question = if decision.d != 0 && coin(rng) {
                Question {
                    prompt: format!("{at}: d = 2F(M)"),
                    expected: Expected::Number {
                        value: decision.d as f64,
                        tolerance: 0.0,
                    },
                    explanation,
                    next_pixel: None,
                }
            } else {
                let options = [Choice::Straight, Choice::Diagonal];
                Question {
                    prompt: format!("{at}: the next pixel"),
                    expected: Expected::Choice {
                        options: options.map(|c| trace.choice_name(c).to_owned()).to_vec(),
                        right: usize::from(decision.choice == Choice::Diagonal),
                    },
                    explanation,
                    next_pixel: Some(NextPixel {
                        plotted: [i64::from(p.x), i64::from(p.y)],
                        candidates: trace.candidates(p).map(|c| [c.x, c.y]).to_vec(),
                    }),
                }
            };
            Some(question)
        })
        .collect();
    Case {
        setup: vec![
            format!(
                "Midpoint line from (x0, y0) = ({}, {}) to (x1, y1) = ({}, {}).",
                from.x, from.y, to.x, to.y
            ),
            format!("Ties: {}.", tie.describe()),
            "At each step, give d = 2F(M) at the midpoint after the plotted pixel, or the next \
             pixel."
                .to_owned(),
        ],
        questions,
    }
}

/// The signs of the major and minor steps.
fn signs(rng: &mut SplitMix64) -> [i64; 2] {
    [coin(rng), coin(rng)].map(|negative| if negative { -1 } else { 1 })
}

/// A tie rule, each as likely.
fn tie(rng: &mut SplitMix64) -> TieRule {
    TieRule::ALL[rng.below(3) as usize]
}
