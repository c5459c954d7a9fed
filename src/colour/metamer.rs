//! Metamers (notes §5.2): two different spectra that the standard observer cannot tell apart,
//! because they give the same X, Y, Z — the notes' "pure yellow light" and "a particular
//! mixture of green and red light".
//!
//! A *pure* (monochromatic) yellow cannot be matched exactly by red and green: the spectral
//! locus is convex, so any positive mixture of other wavelengths has a chromaticity strictly
//! inside it, paler than the spectral yellow (small but not zero: a mix of 540 and 620 nm falls
//! 0.005 below 580 nm in y, a mix of 550 and 610 nm 0.002). The pair here is exact:
//! the yellow is a narrow band (a triangle from 570 to 590 nm, peak at 580) over a faint flat
//! pedestal of white from 380 to 780 nm, and the mixture is two narrow bands, red (610–630 nm,
//! peak 620) and green (530–550 nm, peak 540).
//!
//! The red and green powers and the pedestal's level w are solved from three linear equations,
//! XYZ(red)·p_R + XYZ(green)·p_G = XYZ(yellow band) + w·XYZ(pedestal), one per tristimulus
//! value. The pedestal carries about 4 % of the yellow's power: it is what lets a real red +
//! green pair reach the yellow's chromaticity. The sums use the CIE 5 nm table and steps, for
//! which both rules agree (both spectra vanish at 360 and 830 nm). Summed at another step the
//! two XYZ differ, relative to Y, by 1.5·10⁻⁴ at 1 nm, 8·10⁻⁴ at 10 nm and 7·10⁻³ at 20 nm: a
//! match is a statement about one observer and one calculation, not about the light.
//!
//! Every sample lies on the lesson's 10 nm drawing grid (380, 390, …, 780 nm), so the yellow
//! can be loaded as a drawn spectrum.

use glam::{DMat3, DVec3};

use super::cie::{Rule, xyz_from_spectrum};
use super::spectrum::Spectrum;

/// The step of the sums the pair is solved for, in nm.
pub const METAMER_STEP_NM: u32 = 5;

/// A triangle of unit peak at `peak_nm`, half-width 10 nm, as samples.
fn band(peak_nm: f64, power: f64) -> [[f64; 2]; 3] {
    [
        [peak_nm - 10.0, 0.0],
        [peak_nm, power],
        [peak_nm + 10.0, 0.0],
    ]
}

/// The yellow: the 580 nm band at peak 100 over a pedestal of `w`·100, sampled every 10 nm
/// from 380 to 780 nm.
fn yellow(w: f64) -> Spectrum {
    let samples = (0..=40)
        .map(|i| {
            let wavelength = 380.0 + 10.0 * f64::from(i);
            let peak = if wavelength == 580.0 { 100.0 } else { 0.0 };
            [wavelength, peak + 100.0 * w]
        })
        .collect();
    Spectrum::Sampled { samples }
}

/// The red + green mixture with peak powers 100·`p_r` and 100·`p_g`.
fn mixture(p_r: f64, p_g: f64) -> Spectrum {
    let mut samples = band(540.0, 100.0 * p_g).to_vec();
    samples.extend(band(620.0, 100.0 * p_r));
    Spectrum::Sampled { samples }
}

/// The notes' example as an exact pair: `(yellow, red + green)`, two different spectra whose
/// XYZ agree (to rounding) when summed at 5 nm with either rule.
pub fn metamer_pair() -> (Spectrum, Spectrum) {
    let xyz = |s: &Spectrum| xyz_from_spectrum(s, METAMER_STEP_NM, Rule::Trapezoid);
    let red = xyz(&mixture(1.0, 0.0));
    let green = xyz(&mixture(0.0, 1.0));
    let band_only = xyz(&yellow(0.0));
    let pedestal = xyz(&yellow(1.0)) - band_only;
    // The three columns are far from dependent (two saturated bands and a white), so the
    // inverse is well conditioned; the tests check the solution is positive.
    let unknowns = DMat3::from_cols(red, green, -pedestal).inverse() * band_only;
    let DVec3 {
        x: p_r,
        y: p_g,
        z: w,
    } = unknowns;
    // Both scaled alike by 1/(1 + w) (XYZ is linear, so they still match) to put the yellow's
    // 580 nm sample, band and pedestal together, at 100: the top of the drawing's scale, which
    // the Metamers preset loads it into. That sample is written as 100, since
    // (100 + 100w)/(1 + w) rounds a unit in the last place above it.
    let s = 1.0 / (1.0 + w);
    let Spectrum::Sampled { samples } = yellow(w) else {
        unreachable!("yellow is sampled")
    };
    let yellow = Spectrum::Sampled {
        samples: samples
            .into_iter()
            .map(|[nm, p]| [nm, if nm == 580.0 { 100.0 } else { p * s }])
            .collect(),
    };
    (yellow, mixture(p_r * s, p_g * s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_metamers_yellow_peaks_at_the_top_of_the_drawing_scale() {
        let (yellow, _) = metamer_pair();
        let Spectrum::Sampled { samples } = &yellow else {
            panic!("sampled yellow")
        };
        let peak = samples.iter().map(|s| s[1]).fold(0.0, f64::max);
        assert!((peak - 100.0).abs() < 1e-12 && peak <= 100.0, "{peak}");
    }

    #[test]
    fn the_solution_is_physical() {
        let (yellow, mix) = metamer_pair();
        let Spectrum::Sampled { samples } = &yellow else {
            panic!("sampled yellow")
        };
        assert_eq!(samples.len(), 41);
        let w = samples[0][1] / 100.0;
        assert!(w > 0.0 && w < 0.01, "pedestal {w}");
        let Spectrum::Sampled { samples } = &mix else {
            panic!("sampled mixture")
        };
        assert!(samples.iter().all(|s| s[1] >= 0.0));
        assert!(samples[1][1] > 0.0 && samples[4][1] > 0.0);
    }
}
