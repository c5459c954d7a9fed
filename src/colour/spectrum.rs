//! Power spectra P(λ) (notes §5.2): monochromatic light, the sodium doublet, a black body
//! (Planck's law), a flat spectrum, CIE illuminant D65 and sampled spectra read from CSV.
//!
//! A spectrum is either a *line spectrum* — a few wavelengths carrying finite power each, like a
//! laser or a sodium lamp — or a *continuous* one, a power density per nanometre. The two must be
//! integrated differently: a line has zero width, so sampling it on a grid either misses it or
//! multiplies it by the grid step. [`Spectrum::lines`] gives the lines, whose tristimulus values
//! are exact (the power times the colour matching functions at the line), and
//! [`Spectrum::power`] the density of the continuous ones (0 for line spectra).
//!
//! Powers are relative: continuous spectra are scaled to the CIE's convention of 100 at a
//! reference wavelength (560 nm for D65, everywhere for the flat spectrum, the peak for a black
//! body) and a single line carries 100. Only ratios matter for chromaticity, and the lesson
//! normalises luminance to Y = 1.
//!
//! The notes' §5.2 says `P(λ)` "gives the number of photons"; it is the *power* per unit
//! wavelength, which is what the CIE integrals weigh (see docs/errata.md).

use serde::{Deserialize, Serialize};

use crate::error::Error;

/// The sodium D₂ line (3p ²P₃/₂ → 3s), in nm (in air).
pub const SODIUM_D2_NM: f64 = 588.995;
/// The sodium D₁ line (3p ²P₁/₂ → 3s), in nm (in air).
pub const SODIUM_D1_NM: f64 = 589.592;
/// Power of D₂ over D₁: 2, the ratio of the upper levels' degeneracies (2J + 1 = 4 and 2),
/// which is what an optically thin sodium vapour emits. (Real low-pressure lamps absorb some
/// of their own D₂ light and show less; the chromaticity barely changes.)
pub const SODIUM_D2_OVER_D1: f64 = 2.0;

/// Planck's second radiation constant c₂ = hc/k_B, in m·K (CODATA 2018, exact SI constants).
pub const PLANCK_C2_M_K: f64 = 1.438_776_877e-2;
/// Planck's first radiation constant for spectral radiance c₁L = 2hc², in W·m²·sr⁻¹.
pub const PLANCK_C1L_W_M2_PER_SR: f64 = 1.191_042_972e-16;
/// Wien's displacement constant b (peak of Planck's law per unit wavelength, λ_max = b/T), in
/// m·K.
pub const WIEN_B_M_K: f64 = 2.897_771_955e-3;

/// CIE illuminant D65, relative spectral power, 300–830 nm every 5 nm, S(560) = 100.
const D65_CSV: &str = include_str!("../../assets/cie/d65_5nm.csv");

/// Black-body temperatures, in kelvin: a candle's flame to blue sky. Planck's law stays finite
/// and non-zero in f64 across the visible range for every one of them, and it is the Colour
/// lesson's range, the command line's and a link's alike.
pub const KELVIN_RANGE: std::ops::RangeInclusive<f64> = 1000.0..=25_000.0;

/// A power spectrum the lesson can show and integrate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Spectrum {
    /// One line of power 100 at `wavelength_nm` (laser light).
    Monochromatic {
        /// The wavelength in nm; the colour matching functions are zero outside 360–830.
        wavelength_nm: f64,
    },
    /// The sodium D doublet: D₂ at 588.995 nm and D₁ at 589.592 nm, D₂ twice as strong, total
    /// power 100.
    Sodium,
    /// A black body (Planck's law) at `kelvin`, scaled so that its peak (at λ = b/T) is 100.
    BlackBody {
        /// The temperature in K, positive.
        kelvin: f64,
    },
    /// Equal power per nanometre, 100 everywhere (the CIE's illuminant E).
    Flat,
    /// CIE standard illuminant D65 (average daylight), 300–830 nm, 100 at 560 nm.
    D65,
    /// A continuous spectrum through `(wavelength_nm, power)` samples sorted by wavelength,
    /// linearly interpolated between them and zero outside them.
    Sampled {
        /// The samples `[wavelength_nm, power]`, strictly increasing in wavelength.
        samples: Vec<[f64; 2]>,
    },
}

impl Spectrum {
    /// Monochromatic light, or why not: the wavelength must lie in the CIE tables' 360–830 nm.
    pub fn monochromatic(wavelength_nm: f64) -> Result<Spectrum, Error> {
        crate::lessons::within(
            "the wavelength λ (nm, the CIE tables' range)",
            wavelength_nm,
            360.0..=830.0,
        )
        .map_err(Error::Input)?;
        Ok(Spectrum::Monochromatic { wavelength_nm })
    }

    /// A black body, or why not: the temperature must be in [`KELVIN_RANGE`].
    pub fn black_body(kelvin: f64) -> Result<Spectrum, Error> {
        crate::lessons::within("the temperature T (K)", kelvin, KELVIN_RANGE)
            .map_err(Error::Input)?;
        Ok(Spectrum::BlackBody { kelvin })
    }

    /// A short name for labels, e.g. "monochromatic 580 nm", "black body 6000 K".
    pub fn name(&self) -> String {
        match self {
            Spectrum::Monochromatic { wavelength_nm } => {
                format!(
                    "monochromatic {} nm",
                    crate::num::general(*wavelength_nm, 3)
                )
            }
            Spectrum::Sodium => "sodium D doublet".to_owned(),
            Spectrum::BlackBody { kelvin } => {
                format!("black body {} K", crate::num::general(*kelvin, 1))
            }
            Spectrum::Flat => "flat (illuminant E)".to_owned(),
            Spectrum::D65 => "CIE illuminant D65".to_owned(),
            Spectrum::Sampled { samples } => format!("sampled ({} samples)", samples.len()),
        }
    }

    /// The lines `(wavelength_nm, power)` of a line spectrum; `None` for continuous spectra.
    pub fn lines(&self) -> Option<Vec<(f64, f64)>> {
        match self {
            Spectrum::Monochromatic { wavelength_nm } => Some(vec![(*wavelength_nm, 100.0)]),
            Spectrum::Sodium => {
                let d1 = 100.0 / (1.0 + SODIUM_D2_OVER_D1);
                Some(vec![
                    (SODIUM_D2_NM, SODIUM_D2_OVER_D1 * d1),
                    (SODIUM_D1_NM, d1),
                ])
            }
            _ => None,
        }
    }

    /// The relative power density at `wavelength_nm` of a continuous spectrum (0 for line
    /// spectra, whose power is in [`Spectrum::lines`]). Never negative, never NaN.
    pub fn power(&self, wavelength_nm: f64) -> f64 {
        if wavelength_nm.is_nan() {
            return 0.0;
        }
        match self {
            Spectrum::Monochromatic { .. } | Spectrum::Sodium => 0.0,
            Spectrum::BlackBody { kelvin } => black_body_relative(wavelength_nm, *kelvin),
            Spectrum::Flat => 100.0,
            Spectrum::D65 => interpolate(d65_samples(), |s| *s, wavelength_nm),
            Spectrum::Sampled { samples } => {
                let value = interpolate(samples, |s| (s[0], s[1]), wavelength_nm);
                if value.is_finite() {
                    value.max(0.0)
                } else {
                    0.0
                }
            }
        }
    }
}

/// Planck's law: the spectral radiance of a black body at `kelvin`, in W·sr⁻¹·m⁻³ (per metre
/// of wavelength): B(λ, T) = c₁L / (λ⁵ (exp(c₂/(λT)) − 1)). 0 for a non-positive or non-finite
/// wavelength or temperature, and where the value underflows (λT ≲ 2·10⁻⁵ m·K).
pub fn planck(wavelength_nm: f64, kelvin: f64) -> f64 {
    if !(wavelength_nm.is_finite() && wavelength_nm > 0.0 && kelvin.is_finite() && kelvin > 0.0) {
        return 0.0;
    }
    let lambda_m = wavelength_nm * 1e-9;
    // expm1 keeps the Rayleigh–Jeans end (c₂/λT ≪ 1) accurate.
    let b = PLANCK_C1L_W_M2_PER_SR
        / (lambda_m.powi(5) * (PLANCK_C2_M_K / (lambda_m * kelvin)).exp_m1());
    if b.is_finite() { b } else { 0.0 }
}

/// B(λ, T) / B(λ_max, T) · 100, computed through logarithms so that no temperature overflows:
/// with a = c₂/(λT), B ∝ λ⁻⁵ / (eᵃ − 1) and ln(eᵃ − 1) = a + ln(1 − e⁻ᵃ).
fn black_body_relative(wavelength_nm: f64, kelvin: f64) -> f64 {
    if !(wavelength_nm.is_finite() && wavelength_nm > 0.0 && kelvin.is_finite() && kelvin > 0.0) {
        return 0.0;
    }
    let peak_m = WIEN_B_M_K / kelvin;
    let lambda_m = wavelength_nm * 1e-9;
    let ln_denominator = |a: f64| a + (-(-a).exp_m1()).ln();
    let a = PLANCK_C2_M_K / (lambda_m * kelvin);
    let a_peak = PLANCK_C2_M_K / (peak_m * kelvin);
    let ln_ratio = 5.0 * (peak_m / lambda_m).ln() + ln_denominator(a_peak) - ln_denominator(a);
    let value = 100.0 * ln_ratio.exp();
    // The peak is the maximum, so the ratio is at most 1 up to rounding.
    if value.is_finite() {
        value.clamp(0.0, 100.0)
    } else {
        0.0
    }
}

/// Linear interpolation in samples sorted by wavelength, read through `at` as
/// `(wavelength_nm, value)`; 0 outside the samples. Unsorted samples give some sample's value,
/// never a panic.
fn interpolate<T>(samples: &[T], at: impl Fn(&T) -> (f64, f64), wavelength_nm: f64) -> f64 {
    let (Some(first), Some(last)) = (samples.first(), samples.last()) else {
        return 0.0;
    };
    if !(at(first).0..=at(last).0).contains(&wavelength_nm) {
        return 0.0;
    }
    let i = samples.partition_point(|s| at(s).0 <= wavelength_nm);
    match (
        i.checked_sub(1).and_then(|j| samples.get(j)),
        samples.get(i),
    ) {
        (Some(a), Some(b)) if at(b).0 > at(a).0 => {
            let ((wa, va), (wb, vb)) = (at(a), at(b));
            va + (vb - va) * (wavelength_nm - wa) / (wb - wa)
        }
        (Some(a), _) => at(a).1,
        _ => 0.0,
    }
}

/// The D65 table, parsed once.
fn d65_samples() -> &'static [(f64, f64)] {
    static TABLE: std::sync::OnceLock<Vec<(f64, f64)>> = std::sync::OnceLock::new();
    // The CSV is compiled in and never changes at run time; the unit test
    // `d65_table_is_complete` parses the same bytes, so this cannot fail in a build whose
    // tests pass.
    TABLE.get_or_init(|| {
        D65_CSV
            .lines()
            .skip(1)
            .map(|line| {
                let (w, p) = line.split_once(',')?;
                Some((w.trim().parse().ok()?, p.trim().parse().ok()?))
            })
            .collect::<Option<Vec<_>>>()
            .expect("the embedded D65 table")
    })
}

/// Reads a spectrum from CSV text: one `wavelength_nm,power` sample a line, sorted by strictly
/// increasing wavelength, powers finite and non-negative, at least two samples. A first line
/// whose first field is not a number and that has letters is taken as a header (so `400;1`
/// is a malformed sample, not a header); `#` starts a comment; blank lines are skipped.
/// A malformed line is named by its number (from 1).
pub fn parse_csv(text: &str) -> Result<Spectrum, Error> {
    let mut samples: Vec<[f64; 2]> = Vec::new();
    let mut last_line = 0;
    let mut seen_data_or_header = false;
    for (index, raw) in text.lines().enumerate() {
        let number = index + 1;
        let line = raw.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        let is_header = !seen_data_or_header
            && fields.first().is_some_and(|f| f.parse::<f64>().is_err())
            && line.chars().any(char::is_alphabetic);
        seen_data_or_header = true;
        if is_header {
            continue;
        }
        let bad = |why: String| Error::Input(format!("line {number}: {why}"));
        let [w, p] = fields[..] else {
            return Err(bad(format!(
                "expected wavelength_nm,power (two comma-separated fields), found {} in {}",
                fields.len(),
                crate::num::quote(line)
            )));
        };
        let wavelength: f64 = w.parse().map_err(|_| {
            bad(format!(
                "the wavelength {} is not a number",
                crate::num::quote(w)
            ))
        })?;
        let power: f64 = p.parse().map_err(|_| {
            bad(format!(
                "the power {} is not a number",
                crate::num::quote(p)
            ))
        })?;
        if !wavelength.is_finite() || wavelength <= 0.0 {
            return Err(bad(format!(
                "the wavelength {} is not a positive, finite number of nm",
                crate::num::quote(w)
            )));
        }
        if !power.is_finite() {
            return Err(bad(format!(
                "the power {} is not finite",
                crate::num::quote(p)
            )));
        }
        if power < 0.0 {
            return Err(bad(format!(
                "the power {} is negative",
                crate::num::quote(p)
            )));
        }
        if let Some(previous) = samples.last()
            && wavelength <= previous[0]
        {
            return Err(bad(format!(
                "the wavelength {} nm does not increase on {} nm (line {last_line}); \
                 samples must be sorted, without repeats",
                crate::num::general(wavelength, 3),
                crate::num::general(previous[0], 3)
            )));
        }
        if samples.len() == crate::budget::MAX_SPECTRUM_SAMPLES {
            return Err(bad(format!(
                "the spectrum has more than {} samples, the most it may have (the work \
                 budget, docs/ranges.md)",
                crate::num::count(crate::budget::MAX_SPECTRUM_SAMPLES as u64)
            )));
        }
        samples.push([wavelength, power]);
        last_line = number;
    }
    if samples.len() < 2 {
        return Err(Error::Input(format!(
            "the spectrum has {} sample{}; at least 2 are needed",
            samples.len(),
            if samples.len() == 1 { "" } else { "s" }
        )));
    }
    Ok(Spectrum::Sampled { samples })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn d65_table_is_complete() {
        let table = d65_samples();
        assert_eq!(table.len(), 107);
        assert_eq!(D65_CSV.lines().count(), 108, "every row parsed");
        for (i, (w, _)) in table.iter().enumerate() {
            assert_eq!(*w, 300.0 + 5.0 * i as f64);
        }
        assert_eq!(Spectrum::D65.power(560.0), 100.0);
        assert_eq!(Spectrum::D65.power(299.0), 0.0);
    }

    #[test]
    fn sodium_lines_carry_the_stated_ratio() {
        let lines = Spectrum::Sodium.lines().expect("a line spectrum");
        assert_eq!(lines.len(), 2);
        assert!((lines[0].1 / lines[1].1 - 2.0).abs() < 1e-12);
        assert!((lines[0].1 + lines[1].1 - 100.0).abs() < 1e-12);
        assert_eq!(Spectrum::Sodium.power(589.0), 0.0);
    }

    #[test]
    fn black_body_peaks_at_wien_and_never_overflows() {
        let s = Spectrum::BlackBody { kelvin: 5000.0 };
        let peak_nm = WIEN_B_M_K / 5000.0 * 1e9;
        assert!((s.power(peak_nm) - 100.0).abs() < 1e-9);
        assert!(s.power(peak_nm - 20.0) < 100.0 && s.power(peak_nm + 20.0) < 100.0);
        // The relative form agrees with Planck's law itself.
        let ratio = planck(450.0, 5000.0) / planck(peak_nm, 5000.0);
        assert!((s.power(450.0) / 100.0 - ratio).abs() < 1e-12);
        for kelvin in [1e-300, 1.0, 20.0, 1e6, 1e300] {
            for nm in [1e-3, 360.0, 830.0, 1e9] {
                let p = Spectrum::BlackBody { kelvin }.power(nm);
                assert!(
                    p.is_finite() && (0.0..=100.0).contains(&p),
                    "{kelvin} K {nm} nm"
                );
            }
        }
        assert_eq!(planck(500.0, -1.0), 0.0);
        assert_eq!(planck(f64::NAN, 5000.0), 0.0);
    }

    #[test]
    fn sampled_spectra_interpolate_and_vanish_outside() {
        let s = Spectrum::Sampled {
            samples: vec![[500.0, 0.0], [510.0, 10.0]],
        };
        assert!((s.power(505.0) - 5.0).abs() < 1e-12);
        assert_eq!(s.power(510.0), 10.0);
        assert_eq!(s.power(499.9), 0.0);
        assert_eq!(s.power(510.1), 0.0);
        assert_eq!(s.power(f64::NAN), 0.0);
        let empty = Spectrum::Sampled { samples: vec![] };
        assert_eq!(empty.power(500.0), 0.0);
    }

    #[test]
    fn csv_with_header_and_comments() {
        let text = "# a test\nwavelength_nm,power\n400, 1\n\n500,2 # peak\n600,0\n";
        let s = parse_csv(text).expect("valid");
        assert_eq!(
            s,
            Spectrum::Sampled {
                samples: vec![[400.0, 1.0], [500.0, 2.0], [600.0, 0.0]]
            }
        );
    }

    #[test]
    fn a_first_line_without_letters_is_not_taken_for_a_header() {
        let message = parse_csv("400;1\n500,1\n600,1\n")
            .expect_err("not a header")
            .to_string();
        assert!(
            message.starts_with("line 1: expected wavelength_nm,power"),
            "{message}"
        );
        let message = parse_csv("400,1;\n500,1\n600,1\n")
            .expect_err("a bad power")
            .to_string();
        assert!(message.starts_with("line 1:"), "{message}");
        assert!(parse_csv("λ / nm, P\n400,1\n500,1\n").is_ok());
    }

    #[test]
    fn csv_errors_name_the_line() {
        let cases = [
            ("400,1\n500,x\n", "line 2"),
            ("400,1\n500,-1\n", "line 2"),
            ("400,1\n500,inf\n", "line 2"),
            ("400,1\n400,2\n", "line 2"),
            ("400,1\n#\n390,2\n", "line 3"),
            ("400,1,2\n", "line 1"),
            ("header\nwavelength,power\n", "line 2"),
            ("400,1\nNaN,2\n", "line 2"),
        ];
        for (text, line) in cases {
            let message = parse_csv(text).expect_err(text).to_string();
            assert!(message.starts_with(line), "{text:?}: {message}");
        }
        let message = parse_csv("400,1\n").expect_err("one sample").to_string();
        assert!(message.contains("at least 2"), "{message}");
        assert!(parse_csv("").is_err());
        // Pasted numbers are quoted short, and the samples have a budget.
        let long = format!("400,1\n500,{}\n", "9".repeat(400));
        let message = parse_csv(&long).expect_err("not finite").to_string();
        assert!(message.len() < 80, "{message}");
        let many: String = (0..=crate::budget::MAX_SPECTRUM_SAMPLES)
            .map(|i| format!("{},1\n", 360.0 + i as f64 * 0.004))
            .collect();
        let message = parse_csv(&many).expect_err("too many").to_string();
        assert!(message.contains("more than 100,000 samples"), "{message}");
    }

    #[test]
    fn constructors_refuse_what_the_tables_cannot_see() {
        assert!(Spectrum::monochromatic(359.9).is_err());
        assert!(Spectrum::monochromatic(f64::NAN).is_err());
        assert!(Spectrum::monochromatic(830.0).is_ok());
        assert!(Spectrum::black_body(0.0).is_err());
        assert!(Spectrum::black_body(f64::INFINITY).is_err());
        assert!(Spectrum::black_body(1900.0).is_ok());
    }
}
