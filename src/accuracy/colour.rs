//! What colour arithmetic costs and what it gets wrong: the CIE integral at coarser steps and
//! with either rule (notes §5.2), and the sRGB encoding by `powf` or by a lookup table (§5.1).
//!
//! **CIE integration.** [`xyz_from_spectrum`] at every step of [`STEPS_NM`] with each [`Rule`],
//! on six continuous spectra: black bodies at 2000, 3500, 5000, 6500 and 10,000 K and
//! illuminant D65. The reference is the integral of the spectrum times the CIE 1 nm table
//! (linearly interpolated, as [`crate::colour::cie::CmfTable::at`] does), by the trapezoid rule
//! on a 0.1 nm grid: its own error is below 10⁻⁷ in x and y, far under every variant's. Errors:
//! `max_xy_error` and `mean_xy_error`, the distance in the (x, y) plane over the six spectra.
//! Steps that are multiples of 5 nm read the CIE 5 nm table, so their error is that of the
//! coarse sampling, not of a different table (the 5 nm table is the 1 nm one's every fifth
//! row). One item is one spectrum converted. Names: `5 nm trapezoid`, … ([`cmf_variant_name`]).
//!
//! **Gamma.** Encoding linear intensities to 8-bit sRGB codes: `gamma powf` is
//! [`srgb8_from_linear`] (a `powf` per value), `gamma lut N` looks the code up in a table of `N`
//! entries indexed by `round(x·(N − 1))`. The inputs are decoded from uniformly random encoded
//! values, so every output code is equally likely (a uniform linear input would hide the dark
//! codes, where a small table is worst). Errors against `powf`: `max_code_error` (codes) and
//! `wrong_codes` (the fraction of values given another code). One item is one value (65,536
//! quick, else 1,000,000).

use glam::{DVec2, DVec3};

use super::{Offer, Variant};
use crate::colour::cie::{
    CMF_FIRST_NM, CMF_LAST_NM, LUMINOUS_EFFICACY, Rule, STEPS_NM, chromaticity, cmf_1nm,
    xyz_from_spectrum,
};
use crate::colour::rgb::{srgb_decode, srgb8_from_linear};
use crate::colour::spectrum::Spectrum;
use crate::random::SplitMix64;
use crate::work::once;

/// The reference grid's step, nm.
pub const REFERENCE_STEP_NM: f64 = 0.1;

/// The lookup-table sizes measured.
pub const LUT_SIZES: [usize; 3] = [256, 1024, 4096];

/// The [`Row::variant`] of a CIE integration, e.g. `5 nm trapezoid`.
pub fn cmf_variant_name(step_nm: u32, rule: Rule) -> String {
    format!("{step_nm} nm {}", rule.name())
}

/// The spectra integrated.
pub fn spectra() -> Vec<Spectrum> {
    let mut spectra: Vec<Spectrum> = [2000.0, 3500.0, 5000.0, 6500.0, 10_000.0]
        .into_iter()
        .map(|kelvin| Spectrum::BlackBody { kelvin })
        .collect();
    spectra.push(Spectrum::D65);
    spectra
}

/// The chromaticity (x, y) of `spectrum` by the trapezoid rule on a grid of `step_nm` (the
/// reference uses [`REFERENCE_STEP_NM`]) over the linearly interpolated 1 nm table; `None` for a
/// step that is not positive and finite or a spectrum without light.
pub fn reference_xy(spectrum: &Spectrum, step_nm: f64) -> Option<DVec2> {
    if !(step_nm.is_finite() && step_nm > 0.0) {
        return None;
    }
    let table = cmf_1nm();
    let n = ((CMF_LAST_NM - CMF_FIRST_NM) / step_nm).round() as usize;
    let mut sum = DVec3::ZERO;
    for i in 0..=n {
        let wavelength = CMF_FIRST_NM + i as f64 * step_nm;
        let weight = if i == 0 || i == n { 0.5 } else { 1.0 };
        sum += weight * spectrum.power(wavelength) * table.at(wavelength);
    }
    Some(chromaticity(LUMINOUS_EFFICACY * step_nm * sum)?.truncate())
}

/// The code of `x` by a table of `lut.len()` entries.
fn lut_code(lut: &[u8], x: f64) -> u8 {
    let last = lut.len().saturating_sub(1);
    let i = (x.clamp(0.0, 1.0) * last as f64).round() as usize;
    lut.get(i).copied().unwrap_or(0)
}

/// The table of `size` (≥ 2) codes at `i/(size − 1)`.
pub fn gamma_lut(size: usize) -> Vec<u8> {
    let last = size.max(2) - 1;
    (0..=last)
        .map(|i| srgb8_from_linear(i as f64 / last as f64))
        .collect()
}

pub(super) fn offers(quick: bool) -> Vec<Offer> {
    let values = if quick { 65_536 } else { 1_000_000 };
    let mut offers: Vec<Offer> = STEPS_NM
        .into_iter()
        .flat_map(|step| Rule::ALL.map(|rule| (step, rule)))
        .map(|(step, rule)| {
            Offer::new(
                cmf_variant_name(step, rule),
                once(move || Some(prepare_cmf(step, rule))),
            )
        })
        .collect();
    offers.push(Offer::new(
        "gamma powf",
        once(move || Some(prepare_gamma(None, values))),
    ));
    offers.extend(LUT_SIZES.map(|n| {
        Offer::new(
            format!("gamma lut {n}"),
            once(move || Some(prepare_gamma(Some(n), values))),
        )
    }));
    offers
}

/// CIE integration at `step` nm by `rule` over [`spectra`], with its chromaticity error against
/// the [`REFERENCE_STEP_NM`] integration.
fn prepare_cmf(step: u32, rule: Rule) -> Variant {
    let spectra = spectra();
    let errors: Vec<f64> = spectra
        .iter()
        .filter_map(|s| {
            let want = reference_xy(s, REFERENCE_STEP_NM)?;
            let xy = chromaticity(xyz_from_spectrum(s, step, rule))?.truncate();
            Some(xy.distance(want))
        })
        .collect();
    let max = errors.iter().copied().fold(0.0, f64::max);
    let mean = errors.iter().sum::<f64>() / errors.len().max(1) as f64;
    let error = vec![("max_xy_error", max), ("mean_xy_error", mean)];
    let items = spectra.len() as u64;
    Variant::new(cmf_variant_name(step, rule), items, error, move || {
        spectra
            .iter()
            .map(|s| xyz_from_spectrum(s, step, rule))
            .fold(DVec3::ZERO, |a, b| a + b)
    })
}

/// Gamma encoding of `values` random linear intensities by `powf` (`lut: None`) or a table of
/// `lut` codes, with its code errors against `powf`.
fn prepare_gamma(lut: Option<usize>, values: usize) -> Variant {
    let mut g = SplitMix64::new(0xc0_10e5);
    let inputs: Vec<f64> = (0..values).map(|_| srgb_decode(g.next_f64())).collect();
    let name = match lut {
        Some(n) => format!("gamma lut {n}"),
        None => "gamma powf".to_owned(),
    };
    let lut = lut.map(gamma_lut);
    let encode = move |x: f64| match &lut {
        Some(lut) => lut_code(lut, x),
        None => srgb8_from_linear(x),
    };
    let (mut max, mut wrong) = (0u8, 0u64);
    for &x in &inputs {
        let (got, want) = (encode(x), srgb8_from_linear(x));
        max = max.max(got.abs_diff(want));
        wrong += u64::from(got != want);
    }
    let error = vec![
        ("max_code_error", f64::from(max)),
        ("wrong_codes", wrong as f64 / inputs.len().max(1) as f64),
    ];
    Variant::new(name, inputs.len() as u64, error, move || {
        inputs
            .iter()
            .fold(0u32, |sum, &x| sum.wrapping_add(u32::from(encode(x))))
    })
}
