//! The Achromatic light exercise (notes §5.1): the ladder of `k` levels from `I0` to white with
//! a constant ratio `r = (1/I0)^(1/(k−1))`, a level's intensity `I_j = I0·r^j`, and the grid
//! voltage `V = (I_j/K)^(1/γ)` that makes a CRT show it (gamma correction).
//!
//! `I0` is dealt in thousandths (0.005 to 0.05, the notes' 0.01–0.02 among them), `γ` in
//! tenths (2.2 to 2.6, the notes' CRT range), `K = 1`. Level 1 has `k = 4 … 8`; level 2
//! `k = 3 … 32`; level 3 `k = 33 … 64` and the levels near the top. Neighbouring levels differ
//! by `I_j·(r − 1) ≥ 0.005 · 0.087`, many times the tolerance, so an answer one level off is
//! always wrong.

use super::{Case, Expected, Level, Question, pick};
use crate::achromatic::gamma::voltage;
use crate::achromatic::levels::Levels;
use crate::lessons::explain::{Explanation, LineKind};
use crate::num;
use crate::random::SplitMix64;

/// Intensities and the ratio are accepted to this distance.
const TOLERANCE: f64 = 0.0001;

/// Voltages are accepted to this distance.
const V_TOLERANCE: f64 = 0.001;

/// Deals `I0`, `k`, a level `j` and `γ`, and asks for `r`, `I_j` and `V`.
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
            },
            Question {
                prompt: format!("The intensity I_{j} of level {j}"),
                expected: number(i_j, TOLERANCE),
                explanation: intensity,
            },
            Question {
                prompt: format!("The voltage V that shows I_{j}"),
                expected: number(v, V_TOLERANCE),
                explanation: gamma_corrected,
            },
        ],
    }
}
