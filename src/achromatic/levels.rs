//! The notes' ladder of intensity levels (§5.1): `k` brightnesses `I0, I0·r, I0·r², …, 1` with a
//! constant ratio `r` between neighbours, because the eye responds roughly to ratios, not
//! differences, of intensity.
//!
//! The top level is white, `I0·r^(k−1) = 1`, so `r = (1/I0)^(1/(k−1))`. Invariant: `0 < I0 < 1`
//! and `2 ≤ k ≤ MAX_LEVELS`, hence `r > 1`, the ladder is increasing, finite, starts at `I0` and
//! ends at exactly 1. Intensities are linear (proportional to emitted light), 0 = black,
//! 1 = white.

use crate::error::Error;

/// The most levels a ladder may have (a 12-bit display has 4096).
pub const MAX_LEVELS: u32 = 4096;

/// The smallest `I0` accepted: a contrast ratio of 10⁹ : 1, far beyond any display, and small
/// enough that `1/I0` and `r` stay finite.
pub const MIN_I0: f64 = 1e-9;

/// A valid ladder of `k` intensity levels from `I0` up to 1.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Levels {
    i0: f64,
    k: u32,
}

impl Levels {
    /// The ladder from `i0` (the darkest level, `MIN_I0 ≤ I0 < 1`) in `k` levels
    /// (`2 ≤ k ≤ MAX_LEVELS`); anything else is refused with the reason.
    pub fn try_new(i0: f64, k: u32) -> Result<Levels, Error> {
        if !i0.is_finite() {
            return Err(Error::Input(format!(
                "I0 must be a finite number between 0 and 1, not {i0}"
            )));
        }
        if i0 <= 0.0 {
            return Err(Error::Input(format!(
                "I0 must be greater than 0 (the ratio r = (1/I0)^(1/(k−1)) needs 1/I0); got {i0}"
            )));
        }
        if i0 < MIN_I0 {
            return Err(Error::Input(format!(
                "I0 = {i0} is below {MIN_I0:e}, a contrast ratio no display has"
            )));
        }
        if i0 >= 1.0 {
            return Err(Error::Input(format!(
                "I0 must be less than 1 (1 is white, the top of the ladder); got {i0}"
            )));
        }
        if k < 2 {
            return Err(Error::Input(format!(
                "k must be at least 2 (I0 and white); with k = {k} the ratio r = \
                 (1/I0)^(1/(k−1)) is undefined"
            )));
        }
        if k > MAX_LEVELS {
            return Err(Error::Input(format!(
                "k = {k} is more than the {MAX_LEVELS} levels supported"
            )));
        }
        Ok(Levels { i0, k })
    }

    /// `I0`, the darkest level (0–1, exclusive).
    pub fn i0(&self) -> f64 {
        self.i0
    }

    /// `k`, the number of levels (2 to [`MAX_LEVELS`]).
    pub fn k(&self) -> u32 {
        self.k
    }

    /// `r = (1/I0)^(1/(k−1))`, the ratio between neighbouring levels (> 1).
    pub fn ratio(&self) -> f64 {
        (1.0 / self.i0).powf(1.0 / f64::from(self.k - 1))
    }

    /// Level `j` (0 ≤ j < k), `I0·r^j`; exactly 1 at `j = k − 1`. A larger `j` is clamped to
    /// the top level.
    pub fn intensity(&self, j: u32) -> f64 {
        let top = self.k - 1;
        if j >= top {
            // r^(k−1) is 1/I0 only up to rounding; the top level is white by definition.
            return 1.0;
        }
        // `j < k ≤ 4096` fits an i32.
        (self.i0 * self.ratio().powi(j as i32)).min(1.0)
    }

    /// All `k` levels, darkest first.
    pub fn ladder(&self) -> Vec<f64> {
        (0..self.k).map(|j| self.intensity(j)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_ladder_starts_at_i0_and_ends_at_white() {
        let levels = Levels::try_new(0.02, 64).expect("valid");
        let ladder = levels.ladder();
        assert_eq!(ladder.len(), 64);
        assert_eq!(ladder[0], 0.02);
        assert_eq!(ladder[63], 1.0);
        assert!(ladder.windows(2).all(|w| w[0] < w[1]));
        // The level below the top is 1/r, as the constant ratio demands.
        assert!((ladder[62] * levels.ratio() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn extreme_ladders_stay_finite() {
        for (i0, k) in [(MIN_I0, 2), (MIN_I0, MAX_LEVELS), (1.0 - 1e-12, MAX_LEVELS)] {
            let levels = Levels::try_new(i0, k).expect("valid");
            assert!(levels.ratio().is_finite() && levels.ratio() >= 1.0);
            let ladder = levels.ladder();
            assert!(
                ladder
                    .iter()
                    .all(|i| i.is_finite() && *i > 0.0 && *i <= 1.0)
            );
            assert!(ladder.windows(2).all(|w| w[0] <= w[1]));
        }
        assert_eq!(Levels::try_new(0.5, 3).expect("valid").intensity(99), 1.0);
    }
}
