//! The Achromatic light exercise (notes §5.1): the ladder of `k` levels from `I0` to white with
//! a constant ratio `r = (1/I0)^(1/(k−1))`, a level's intensity `I_j = I0·r^j`, and the grid
//! voltage `V = (I_j/K)^(1/γ)` that makes a CRT show it (gamma correction); and which of four
//! `n × n` patterns (the notes' halftone cells, [`pattern`]) shows a level `m` of the `n² + 1`
//! a cell can show.
//!
//! `I0` is dealt in thousandths (0.005 to 0.05, the notes' 0.01–0.02 among them), `γ` in
//! tenths (2.2 to 2.6, the notes' CRT range), `K = 1`. Level 1 has `k = 4 … 8`; level 2
//! `k = 3 … 32`; level 3 `k = 33 … 64` and the levels near the top. Neighbouring levels differ
//! by `I_j·(r − 1) ≥ 0.005 · 0.087`, many times the tolerance, so an answer one level off is
//! always wrong. The patterns are `2 × 2` at level 1, `3 × 3` at level 2 and `4 × 4` at level
//! 3; the other three are the patterns of other levels, so exactly one has `m` white dots.

use super::{Case, Expected, Level, Question, pick};
use crate::achromatic::gamma::voltage;
use crate::achromatic::halftone::pattern;
use crate::achromatic::levels::Levels;
use crate::lessons::explain::{Explanation, LineKind};
use crate::num;
use crate::random::SplitMix64;

/// Intensities and the ratio are accepted to this distance.
const TOLERANCE: f64 = 0.0001;

/// Voltages are accepted to this distance.
const V_TOLERANCE: f64 = 0.001;

/// Deals `I0`, `k`, a level `j` and `γ`, and asks for `r`, `I_j` and `V`; then a pattern size
/// `n` and a level `m`, and asks which of four patterns shows it.
pub(super) fn deal(rng: &mut SplitMix64, level: Level) -> Case {
    let i0_thousandths = pick(rng, 5, 50);
    let k = match level {
        Level::First => pick(rng, 4, 8),
        Level::Any => pick(rng, 3, 32),
        Level::Large => pick(rng, 33, 64),
    };
    let j = match level {
        Level::Large => pick(rng, k - 8, k - 2),
        _ => pick(rng, 1, k - 2),
    };
    let gamma_tenths = pick(rng, 22, 26);
    let (i0, gamma) = (i0_thousandths as f64 / 1000.0, gamma_tenths as f64 / 10.0);
    // I0 in 0.005..=0.05 and 3 ≤ k ≤ 64 are within the ladder's range.
    let Ok(levels) = Levels::try_new(i0, k as u32) else {
        unreachable!("I0 = {i0} and k = {k} are in range")
    };
    let (r, i_j) = (levels.ratio(), levels.intensity(j as u32));
    let v = voltage(i_j, 1.0, gamma);
    let (i0_text, r_text, i_text) = (num::exact(i0), num::fixed(r, 6), num::fixed(i_j, 6));

    let mut ratio = Explanation::new("The ratio between levels");
    ratio.push(
        LineKind::Formula,
        "The top level is white: I0·r^(k−1) = 1, so r = (1/I0)^(1/(k−1))",
    );
    ratio.push_secret(
        LineKind::Substituted,
        format!("r = (1/{i0_text})^(1/{}) = {r_text}", k - 1),
    );
    let mut intensity = Explanation::new(format!("Level {j}"));
    intensity.push(LineKind::Formula, "I_j = I0·r^j, counting from I_0 = I0");
    intensity.push_secret(
        LineKind::Substituted,
        format!("I_{j} = {i0_text}·{r_text}^{j} = {i_text}"),
    );
    let mut gamma_corrected = Explanation::new("Gamma correction");
    gamma_corrected.push(
        LineKind::Formula,
        "A CRT emits I = K·V^γ, so it shows I with V = (I/K)^(1/γ)",
    );
    gamma_corrected.push_secret(
        LineKind::Substituted,
        format!(
            "V = ({i_text}/1)^(1/{}) = {}",
            num::exact(gamma),
            num::fixed(v, 6)
        ),
    );
    let number = |value: f64, tolerance: f64| Expected::Number { value, tolerance };
    let patterns = pattern_question(rng, level);
    Case {
        setup: vec![
            format!(
                "{k} intensity levels I_0 … I_{} from I0 = {i0_text} to white (1), with a \
                 constant ratio r between neighbours.",
                k - 1
            ),
            format!(
                "A CRT with K = 1 and γ = {} shows intensity I at grid voltage V (0 to 1).",
                num::exact(gamma)
            ),
        ],
        questions: vec![
            Question {
                prompt: "The ratio r".to_owned(),
                expected: number(r, TOLERANCE),
                explanation: ratio,
                next_pixel: None,
            },
            Question {
                prompt: format!("The intensity I_{j} of level {j}"),
                expected: number(i_j, TOLERANCE),
                explanation: intensity,
                next_pixel: None,
            },
            Question {
                prompt: format!("The voltage V that shows I_{j}"),
                expected: number(v, V_TOLERANCE),
                explanation: gamma_corrected,
                next_pixel: None,
            },
            patterns,
        ],
    }
}

/// A pattern as one line of its rows, `■` black and `□` white: `■□ □■`.
fn drawn(n: u32, cells: &[bool]) -> String {
    cells
        .chunks(n as usize)
        .map(|row| row.iter().map(|&b| if b { '■' } else { '□' }).collect())
        .collect::<Vec<String>>()
        .join(" ")
}

/// Which of four patterns of an `n × n` cell, listed in the prompt in a dealt order, is level
/// `m`'s.
fn pattern_question(rng: &mut SplitMix64, level: Level) -> Question {
    let n: u32 = match level {
        Level::First => 2,
        Level::Any => 3,
        Level::Large => 4,
    };
    let top = i64::from(n * n);
    let m = pick(rng, 1, top - 1);
    // Three other levels near m, within 0 … n²: the nearest first, so that a student counting
    // one dot off picks a wrong one.
    let mut levels = vec![m];
    for step in [1, -1, 2, -2, 3, -3, 4] {
        let other = m + step;
        if levels.len() < 4 && (0..=top).contains(&other) {
            levels.push(other);
        }
    }
    // The right pattern's place among the four, then the others in level order.
    let at = pick(rng, 0, 3) as usize;
    let mut others: Vec<i64> = levels[1..].to_vec();
    others.sort_unstable();
    let mut shown = others;
    shown.insert(at, m);
    let labels = super::answer::letters(4);
    let listed: Vec<String> = shown
        .iter()
        .zip(&labels)
        .map(|(&j, label)| {
            // 2 ≤ n ≤ 4 and 0 ≤ j ≤ n² are in the patterns' range.
            let Ok(cells) = pattern(n, j as u32) else {
                unreachable!("n = {n}, level {j} are in range")
            };
            format!("{label}: {}", drawn(n, &cells))
        })
        .collect();
    let mut explanation = Explanation::new(format!("Level {m} of a {n} × {n} cell"));
    explanation.push(
        LineKind::Formula,
        format!(
            "A {n} × {n} cell shows {} levels: level j has j white dots and {} − j black, so it \
             looks like intensity j/{}",
            top + 1,
            top,
            top
        ),
    );
    explanation.push_secret(
        LineKind::Substituted,
        format!(
            "Level {m}: {m} white {} of {top}, intensity {m}/{top}: pattern {}",
            if m == 1 { "dot" } else { "dots" },
            labels[at]
        ),
    );
    Question {
        prompt: format!(
            "Which {n} × {n} pattern shows level {m} (■ black, □ white, rows left to right): {}",
            listed.join(";  ")
        ),
        expected: Expected::Choice {
            options: labels,
            right: at,
        },
        explanation,
        next_pixel: None,
    }
}
