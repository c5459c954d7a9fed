//! The CRT's response and its correction (notes §5.1, "gamma").
//!
//! A cathode ray tube emits `I = K·V^γ` for a grid voltage `V` (normalized, 0–1), with `γ`
//! about 2.2–2.6 and `K` the intensity at full voltage. (The notes call this constant `k`,
//! the same letter as the number of levels; here it is `K`, `k_crt` in code.) To show level
//! `j` of a [`Levels`] ladder the display must therefore apply `V = (I0·r^j / K)^(1/γ)`,
//! usually from a lookup table indexed by `j`: that is gamma correction.
//!
//! Invariant: for `K > 0` and `γ` in [`GAMMA_RANGE`], both maps are monotonic and stay in 0–1
//! (voltages are clamped to the tube's range, so a level brighter than `K` saturates at
//! `V = 1`). The functions here take `K` and `γ` as plain numbers for plotting; [`check_crt`]
//! refuses values outside that domain, and [`gamma_lut`] calls it.
//!
//! The modern counterpart is the sRGB transfer function ([`crate::colour::rgb`]): an 8-bit code
//! is an already-corrected value, decoded by the display with an overall exponent near 2.2.

use std::ops::RangeInclusive;

use crate::achromatic::levels::Levels;
use crate::colour::rgb::srgb_decode;
use crate::error::Error;

/// The range of `γ` the lesson offers (the notes give 2.2–2.6 for CRTs; 1 is a linear display).
pub const GAMMA_RANGE: RangeInclusive<f64> = 1.0..=3.0;

/// Refuses a CRT constant `K` that is not finite and positive, or a `γ` outside
/// [`GAMMA_RANGE`].
pub fn check_crt(k_crt: f64, gamma: f64) -> Result<(), Error> {
    if !(k_crt.is_finite() && k_crt > 0.0) {
        return Err(Error::Input(format!(
            "the CRT constant K must be a finite number greater than 0, not {k_crt}"
        )));
    }
    if !GAMMA_RANGE.contains(&gamma) {
        return Err(Error::Input(format!(
            "γ must be between {} and {}, not {gamma}",
            GAMMA_RANGE.start(),
            GAMMA_RANGE.end()
        )));
    }
    Ok(())
}

/// Clamps to 0–1, with NaN as 0, so no input makes a NaN of its own.
fn unit(x: f64) -> f64 {
    if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) }
}

/// The intensity `I = K·V^γ` a CRT emits for grid voltage `v` (clamped to 0–1).
pub fn crt_intensity(v: f64, k_crt: f64, gamma: f64) -> f64 {
    k_crt * unit(v).powf(gamma)
}

/// The grid voltage `V = (I/K)^(1/γ)` that makes the CRT emit intensity `i` (≥ 0), clamped to
/// the tube's range 0–1.
pub fn voltage(i: f64, k_crt: f64, gamma: f64) -> f64 {
    let i = if i.is_nan() { 0.0 } else { i.max(0.0) };
    unit((i / k_crt).powf(1.0 / gamma))
}

/// One row of the gamma-correction table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LutEntry {
    /// The level, 0 ≤ j < k.
    pub j: u32,
    /// Its intensity `I0·r^j` (0–1).
    pub intensity: f64,
    /// The corrected voltage `(I0·r^j / K)^(1/γ)`, clamped to 0–1.
    pub voltage: f64,
    /// The voltage as an 8-bit DAC code, `round(255·V)`.
    pub code8: u8,
}

/// The lookup table from level `j` to grid voltage, for every level of `levels`; refuses `K`
/// and `γ` as [`check_crt`] does.
pub fn gamma_lut(levels: &Levels, k_crt: f64, gamma: f64) -> Result<Vec<LutEntry>, Error> {
    check_crt(k_crt, gamma)?;
    Ok((0..levels.k())
        .map(|j| {
            let intensity = levels.intensity(j);
            let voltage = voltage(intensity, k_crt, gamma);
            LutEntry {
                j,
                intensity,
                voltage,
                // `voltage` is in 0–1, so the product is in 0..=255.
                code8: (voltage * 255.0).round() as u8,
            }
        })
        .collect())
}

/// The three gradient ramps of the lesson. Each asks for intensities rising evenly from 0 to 1
/// across the ramp and answers the intensity actually displayed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ramp {
    /// The requested intensity `x` is sent straight to the CRT as a voltage: it shows `K·x^γ`,
    /// too dark in the middle.
    Uncorrected,
    /// The voltage is corrected, `V = (x/K)^(1/γ)`: the CRT shows `x` (capped at `K`).
    Corrected,
    /// `x` is an sRGB code sent to an sRGB display: it shows `srgb_decode(x)`, close to the
    /// uncorrected ramp at γ ≈ 2.2 in intensity, yet evenly spaced in perceived lightness,
    /// which is why images are stored encoded.
    Srgb,
}

impl Ramp {
    /// Top to bottom, as the canvas draws them.
    pub const ALL: [Ramp; 3] = [Ramp::Uncorrected, Ramp::Corrected, Ramp::Srgb];

    /// A short label for the GUI.
    pub fn name(self) -> &'static str {
        match self {
            Ramp::Uncorrected => "uncorrected: V = x",
            Ramp::Corrected => "corrected: V = (x/K)^(1/γ)",
            Ramp::Srgb => "sRGB code x",
        }
    }

    /// The displayed intensity (0–1, and at most `K`) where the ramp asks for `x` (0–1).
    pub fn displayed(self, x: f64, k_crt: f64, gamma: f64) -> f64 {
        let x = unit(x);
        let shown = match self {
            Ramp::Uncorrected => crt_intensity(x, k_crt, gamma),
            Ramp::Corrected => crt_intensity(voltage(x, k_crt, gamma), k_crt, gamma),
            Ramp::Srgb => srgb_decode(x),
        };
        unit(shown)
    }

    /// The displayed intensities of `width` columns, the request rising from 0 at the first
    /// column to 1 at the last (a single column asks for 0).
    pub fn samples(self, width: u32, k_crt: f64, gamma: f64) -> Vec<f64> {
        let last = f64::from(width.saturating_sub(1).max(1));
        (0..width)
            .map(|i| self.displayed(f64::from(i) / last, k_crt, gamma))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn correction_inverts_the_crt() {
        for gamma in [1.0, 2.2, 2.5, 3.0] {
            for i in [0.0, 0.02, 0.18, 0.5, 1.0] {
                let v = voltage(i, 1.0, gamma);
                assert!((crt_intensity(v, 1.0, gamma) - i).abs() < 1e-12);
            }
        }
        // A dim tube (K = 0.8) cannot reach white: the voltage saturates.
        assert_eq!(voltage(1.0, 0.8, 2.2), 1.0);
    }

    #[test]
    fn the_lut_follows_the_notes_formula() {
        let levels = Levels::try_new(0.02, 64).expect("valid");
        let lut = gamma_lut(&levels, 1.0, 2.2).expect("valid CRT");
        assert_eq!(lut.len(), 64);
        assert!((lut[0].voltage - 0.02_f64.powf(1.0 / 2.2)).abs() < 1e-12);
        assert_eq!((lut[63].voltage, lut[63].code8), (1.0, 255));
    }

    #[test]
    fn bad_crt_constants_are_refused() {
        for (k_crt, gamma) in [
            (0.0, 2.2),
            (-1.0, 2.2),
            (f64::NAN, 2.2),
            (f64::INFINITY, 2.2),
        ] {
            assert!(check_crt(k_crt, gamma).is_err());
        }
        for gamma in [0.99, 3.01, f64::NAN] {
            assert!(check_crt(1.0, gamma).is_err());
        }
    }

    #[test]
    fn ramps_end_at_black_and_white() {
        for ramp in Ramp::ALL {
            let samples = ramp.samples(256, 1.0, 2.2);
            assert_eq!((samples[0], samples[255]), (0.0, 1.0), "{}", ramp.name());
            assert!(samples.windows(2).all(|w| w[0] <= w[1]));
        }
        let middle = 0.5_f64;
        assert!((Ramp::Corrected.displayed(middle, 1.0, 2.2) - 0.5).abs() < 1e-12);
        assert!((Ramp::Uncorrected.displayed(middle, 1.0, 2.2) - 0.5_f64.powf(2.2)).abs() < 1e-12);
        assert_eq!(Ramp::Srgb.samples(1, 1.0, 2.2), [0.0]);
    }
}
