//! The Colour lesson's state and what it derives from it, without any GUI (notes §5.2).
//!
//! The state is plain data: which light, its parameters, a drawn spectrum, how the CIE
//! integrals are summed, and a point picked in the chromaticity diagram. From it follow the
//! spectrum, its XYZ (normalised to Y = 1), chromaticity, linear sRGB with the gamut verdict, the
//! 8-bit swatch and YIQ — the same numbers `rasterlab color` prints.

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

use super::Preset;
use crate::colour::cie::{
    Rule, chromaticity, locus_contains, xyz_from_spectrum, xyz_from_xy, xyz_normalised,
};
use crate::colour::metamer::metamer_pair;
use crate::colour::rgb::{
    GamutReport, LINEAR_SRGB_FROM_XYZ, fit_to_gamut, rgb_for_chromaticity, srgb_encode,
    srgb8_from_rgb,
};
use crate::colour::spectrum::Spectrum;
use crate::colour::yiq::yiq_from_rgb;
use crate::error::Error;

/// Notes §5.2's opening argument: why colour can be three numbers at all.
pub const WHY_THREE_NUMBERS: super::Reasoning = super::Reasoning {
    title: "Why three numbers are enough (§5.2)",
    body: "Light is electromagnetic radiation in the narrow band of wavelengths the eye sees, \
           about 400–750 nm: radio waves, heat and infra-red are longer, ultra-violet and X-rays \
           shorter. Encoded the way audio is, by sampling its waveform at 4·10¹⁴ to 7.5·10¹⁴ Hz, \
           light would need of the order of 10¹⁶ bits per second. It need not be: the ear \
           resolves a spectrum into many frequencies, but the eye has only three kinds of cone, \
           each with a broad response, so every light is seen as three numbers, and two lights \
           that give the same three look the same whatever their spectra (metamers). That is \
           why a screen mixes three primaries, and why a colour has three coordinates, such as \
           CIE X, Y and Z.",
};

/// Which light the lesson shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Source {
    /// One wavelength, [`ColourLesson::wavelength_nm`].
    #[default]
    Monochromatic,
    /// The sodium D doublet.
    Sodium,
    /// A black body at [`ColourLesson::kelvin`].
    BlackBody,
    /// Equal power at every wavelength.
    Flat,
    /// CIE illuminant D65.
    D65,
    /// The spectrum drawn in [`ColourLesson::drawn`].
    Drawn,
}

impl Source {
    /// Every source, in the selector's order.
    pub const ALL: [Source; 6] = [
        Source::Monochromatic,
        Source::Sodium,
        Source::BlackBody,
        Source::Flat,
        Source::D65,
        Source::Drawn,
    ];

    /// The selector's label.
    pub fn name(self) -> &'static str {
        match self {
            Source::Monochromatic => "Monochromatic",
            Source::Sodium => "Sodium lamp",
            Source::BlackBody => "Black body",
            Source::Flat => "Flat",
            Source::D65 => "Daylight D65",
            Source::Drawn => "Drawn",
        }
    }
}

/// The first wavelength of the drawn spectrum, in nm.
pub const DRAWN_FIRST_NM: f64 = 380.0;
/// The spacing of the drawn spectrum's samples, in nm.
pub const DRAWN_STEP_NM: f64 = 10.0;
/// How many samples the drawn spectrum has: 380, 390, …, 780 nm.
pub const DRAWN_SAMPLES: usize = 41;

/// The wavelength of drawn sample `i` (0 to 40), in nm.
pub fn drawn_wavelength_nm(i: usize) -> f64 {
    DRAWN_FIRST_NM + DRAWN_STEP_NM * i as f64
}

/// The range of the monochromatic wavelength: the CIE tables', in nm.
pub const WAVELENGTH_RANGE_NM: std::ops::RangeInclusive<f64> = 360.0..=830.0;
pub use crate::colour::spectrum::KELVIN_RANGE;

/// The lesson as the student left it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ColourLesson {
    /// Which light.
    pub source: Source,
    /// The monochromatic wavelength, in nm (360–830; out-of-range values are clamped).
    pub wavelength_nm: f64,
    /// The black body's temperature, in K (positive; otherwise 6000 K is used).
    pub kelvin: f64,
    /// The drawn relative power at 380, 390, …, 780 nm ([`DRAWN_SAMPLES`] values, 0–100 in
    /// the editor; negative or non-finite values count as 0, missing ones as 0).
    pub drawn: Vec<f64>,
    /// The integration step, in nm (one of [`crate::colour::cie::STEPS_NM`]).
    pub step_nm: u32,
    /// The integration rule.
    pub rule: Rule,
    /// A chromaticity (x, y) picked in the diagram, if any.
    pub picked_xy: Option<[f64; 2]>,
}

/// The temperature used when the stored one is unusable, in K.
const FALLBACK_KELVIN: f64 = 6000.0;

impl Default for ColourLesson {
    fn default() -> Self {
        ColourLesson {
            source: Source::Monochromatic,
            wavelength_nm: 580.0,
            kelvin: FALLBACK_KELVIN,
            drawn: vec![50.0; DRAWN_SAMPLES],
            step_nm: 5,
            rule: Rule::Trapezoid,
            picked_xy: None,
        }
    }
}

/// Everything the lesson shows about its light: the numbers `rasterlab color` prints.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColourReport {
    /// CIE XYZ normalised so that Y = 1; zero when the light has no luminance.
    pub xyz: DVec3,
    /// Chromaticity (x, y); `None` when the light has no luminance.
    pub xy: Option<DVec2>,
    /// Linear sRGB of `xyz` (Y = 1 is the display's white), components possibly outside 0–1.
    pub rgb_linear: DVec3,
    /// Whether `rgb_linear` is displayable, and what the swatch shows instead.
    pub gamut: GamutReport,
    /// The swatch: `gamut.displayed` sRGB-encoded to 8 bits.
    pub srgb8: [u8; 3],
    /// YIQ of the swatch's encoded sRGB values (the notes' NTSC matrix applied to sRGB).
    pub yiq: DVec3,
}

impl ColourReport {
    /// The report for `spectrum`, summed at `step_nm` with `rule`.
    pub fn of(spectrum: &Spectrum, step_nm: u32, rule: Rule) -> ColourReport {
        let xyz = xyz_normalised(xyz_from_spectrum(spectrum, step_nm, rule));
        let xy = xyz.and_then(chromaticity).map(|c| c.truncate());
        let xyz = xyz.unwrap_or(DVec3::ZERO);
        let rgb_linear = LINEAR_SRGB_FROM_XYZ * xyz;
        let gamut = fit_to_gamut(rgb_linear);
        let encoded = gamut.displayed.to_array().map(srgb_encode);
        ColourReport {
            xyz,
            xy,
            rgb_linear,
            gamut,
            srgb8: srgb8_from_rgb(rgb_linear),
            yiq: yiq_from_rgb(DVec3::from_array(encoded)),
        }
    }
}

/// The colour at a point picked in the chromaticity diagram.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PickedColour {
    /// The chromaticity picked.
    pub xy: DVec2,
    /// Some light has this chromaticity: the point is inside the spectral locus and purple line.
    pub physical: bool,
    /// The point is inside the sRGB triangle, so the swatch shows exactly this chromaticity.
    pub in_srgb_gamut: bool,
    /// The brightest displayable linear sRGB of that chromaticity (or the nearest toward white).
    pub rgb_linear: DVec3,
    /// `rgb_linear` sRGB-encoded to 8 bits.
    pub srgb8: [u8; 3],
}

impl ColourLesson {
    /// The spectrum of the current source. Never fails: an out-of-range wavelength is clamped
    /// to 360–830 nm, an unusable temperature replaced by 6000 K, bad drawn values read as 0.
    pub fn spectrum(&self) -> Spectrum {
        match self.source {
            Source::Monochromatic => {
                let (low, high) = WAVELENGTH_RANGE_NM.into_inner();
                let nm = if self.wavelength_nm.is_nan() {
                    580.0
                } else {
                    self.wavelength_nm.clamp(low, high)
                };
                Spectrum::Monochromatic { wavelength_nm: nm }
            }
            Source::Sodium => Spectrum::Sodium,
            Source::BlackBody => Spectrum::black_body(self.kelvin).unwrap_or(Spectrum::BlackBody {
                kelvin: FALLBACK_KELVIN,
            }),
            Source::Flat => Spectrum::Flat,
            Source::D65 => Spectrum::D65,
            Source::Drawn => Spectrum::Sampled {
                samples: (0..DRAWN_SAMPLES)
                    .map(|i| {
                        let p = self.drawn.get(i).copied().unwrap_or(0.0);
                        let p = if p.is_finite() { p.max(0.0) } else { 0.0 };
                        [drawn_wavelength_nm(i), p]
                    })
                    .collect(),
            },
        }
    }

    /// The report of the current spectrum with the lesson's step and rule.
    pub fn report(&self) -> ColourReport {
        ColourReport::of(&self.spectrum(), self.step_nm, self.rule)
    }

    /// Sets the monochromatic wavelength if it is within 360–830 nm; otherwise keeps the last
    /// good one and says why.
    pub fn set_wavelength(&mut self, wavelength_nm: f64) -> Result<(), Error> {
        Spectrum::monochromatic(wavelength_nm)?;
        self.wavelength_nm = wavelength_nm;
        Ok(())
    }

    /// Sets the temperature if it is positive and finite; otherwise keeps the last good one and
    /// says why.
    pub fn set_kelvin(&mut self, kelvin: f64) -> Result<(), Error> {
        Spectrum::black_body(kelvin)?;
        self.kelvin = kelvin;
        Ok(())
    }

    /// The colour at the picked point, if one is picked and finite.
    pub fn picked(&self) -> Option<PickedColour> {
        let xy = DVec2::from_array(self.picked_xy?);
        let xyz = xyz_from_xy(xy)?;
        let rgb_linear = rgb_for_chromaticity(xy);
        Some(PickedColour {
            xy,
            physical: locus_contains(xy),
            in_srgb_gamut: !fit_to_gamut(LINEAR_SRGB_FROM_XYZ * xyz).negative,
            rgb_linear,
            srgb8: srgb8_from_rgb(rgb_linear),
        })
    }

    /// Loads a preset's light, keeping the student's step, rule and drawing unless the preset
    /// is a drawing itself.
    pub fn apply(&mut self, preset: &Preset<ColourLesson>) {
        let keep_drawing = preset.case.source != Source::Drawn;
        let drawn = std::mem::take(&mut self.drawn);
        let (step_nm, rule) = (self.step_nm, self.rule);
        *self = preset.case.clone();
        self.step_nm = step_nm;
        self.rule = rule;
        if keep_drawing {
            self.drawn = drawn;
        }
    }
}

fn preset(
    name: &'static str,
    description: &'static str,
    lesson: ColourLesson,
) -> Preset<ColourLesson> {
    Preset {
        name,
        description,
        case: lesson,
    }
}

/// The lesson's prepared cases.
pub fn presets() -> Vec<Preset<ColourLesson>> {
    let base = ColourLesson::default();
    let mono = |nm: f64| ColourLesson {
        source: Source::Monochromatic,
        wavelength_nm: nm,
        ..base.clone()
    };
    let hot = |kelvin: f64| ColourLesson {
        source: Source::BlackBody,
        kelvin,
        ..base.clone()
    };
    let only = |source: Source| ColourLesson {
        source,
        ..base.clone()
    };
    // The metamers' yellow is sampled on the drawing grid; the other arm only keeps this total.
    let drawn = match metamer_pair().0 {
        Spectrum::Sampled { samples } => samples.iter().map(|s| s[1]).collect(),
        _ => vec![0.0; DRAWN_SAMPLES],
    };
    let yellow = ColourLesson {
        source: Source::Drawn,
        drawn,
        ..base.clone()
    };
    vec![
        preset(
            "Yellow 580 nm",
            "Monochromatic yellow: on the spectral locus, and outside the sRGB triangle — the \
             display shows a paler yellow.",
            mono(580.0),
        ),
        preset(
            "Sodium lamp",
            "Two lines 0.6 nm apart (D₂ 588.995 nm twice as strong as D₁ 589.592 nm): almost \
             monochromatic, and almost the same point as 589 nm alone.",
            only(Source::Sodium),
        ),
        preset(
            "Sun, 6000 K",
            "The notes' black body for sunlight: near white, a little warmer than D65.",
            hot(6000.0),
        ),
        preset(
            "Candle, 1900 K",
            "A cool black body: most of its power is infrared, and the visible part is orange.",
            hot(1900.0),
        ),
        preset(
            "Daylight D65",
            "CIE illuminant D65 lands on the sRGB white point (0.3127, 0.3290): RGB = (1, 1, 1).",
            only(Source::D65),
        ),
        preset(
            "Flat spectrum",
            "Equal power at every wavelength (illuminant E) is white at (1/3, 1/3), a little \
             pink next to D65.",
            only(Source::Flat),
        ),
        preset(
            "Deep blue 460 nm",
            "Far outside the sRGB triangle: G goes negative and B is far above 1, and the swatch \
             is desaturated toward grey until it can be shown.",
            mono(460.0),
        ),
        preset(
            "Metamers",
            "A yellow band over a faint white pedestal, matched exactly by a red + green mixture: \
             different spectra, same XYZ, same swatch.",
            yellow,
        ),
    ]
}

/// Where the notes' §5.2 is wrong or loose: (what the notes say, what is right).
pub const ERRATA: &[(&str, &str)] = &[
    (
        "k is “680 lumens/watt for a cathode ray tube”.",
        "k = 683 lm/W, the maximum luminous efficacy of the eye (at 555 nm, by the definition \
         of the candela); it has nothing to do with the display. Here k = 683, and after \
         normalising to Y = 1 it cancels anyway.",
    ),
    (
        "Normalising so that X + Y + Z = 1 gives the chromaticity (X, Y, Z), “its colour”.",
        "Chromaticity is (x, y, z) = (X, Y, Z)/(X + Y + Z), written in lower case; only two \
         are independent (z = 1 − x − y), which is why the diagram is flat. It is not the \
         colour: orange and brown share a chromaticity and differ in luminance Y.",
    ),
    (
        "P(λ) “gives the number of photons as a function of the wavelength”.",
        "The CIE integrals weigh power per unit wavelength (W/nm), not photon counts; a photon \
         count weighs long wavelengths more, by λ/hc.",
    ),
    (
        "Our eyes “have receptors for only three different frequencies”, responding to red, \
         green and blue.",
        "The three cone types (L, M, S) each respond to a broad, overlapping band, peaking near \
         560, 530 and 420 nm (yellow-green, green, violet); the rods add a fourth, used in dim \
         light. Three broad responses, not three frequencies.",
    ),
    (
        "“We cannot distinguish pure yellow light from a particular mixture of green and red \
         light.”",
        "Almost: the spectral locus is convex, so no positive mixture of other wavelengths \
         reaches a monochromatic yellow exactly; red + green falls slightly inside. The match is \
         exact for a yellow that is not quite pure (the Metamers preset).",
    ),
    (
        "The YIQ matrix turns “RGB” into YIQ.",
        "It is the NTSC 1953 matrix, for gamma-corrected R′G′B′ with the NTSC primaries; its Y \
         is luma, not CIE luminance. The notes' rounding is right and each of the I and Q rows \
         sums to 0, so greys have no chrominance. Here it is applied to encoded sRGB, and said \
         so.",
    ),
    (
        "Visible light has “wavelengths between 400 nm and 700 nm”.",
        "The CIE tables run from 360 to 830 nm; the eye is weakly sensitive well beyond \
         400–700 nm (380–780 nm is the usual range).",
    ),
];

/// The built-in picture for the YIQ views, `width × height` sRGB pixels: fully saturated hues
/// across the top fading to white downward, with a grey ramp along the bottom eighth, so the
/// black-and-white receiver's view shows how differently bright equally "strong" hues are.
pub fn test_card(width: u32, height: u32) -> image::RgbaImage {
    let ramp_from = height - height / 8;
    image::RgbaImage::from_fn(width, height, |x, y| {
        let t = f64::from(x) / f64::from(width.max(2) - 1);
        if y >= ramp_from {
            let v = (t * 255.0).round() as u8;
            return image::Rgba([v, v, v, 255]);
        }
        // Hue t around the colour wheel, then mixed toward white by how far down we are.
        let h = t * 6.0;
        let rgb = [h, h - 2.0, h - 4.0].map(|k| {
            let k = (k + 6.0) % 6.0;
            (if k < 1.0 {
                k
            } else if k < 3.0 {
                1.0
            } else if k < 4.0 {
                4.0 - k
            } else {
                0.0
            })
            .clamp(0.0, 1.0)
        });
        let white = f64::from(y) / f64::from(ramp_from.max(1));
        let [r, g, b] = rgb.map(|c| ((c + (1.0 - c) * white) * 255.0).round() as u8);
        image::Rgba([r, g, b, 255])
    })
}

impl super::Check for ColourLesson {
    fn check(&self) -> Result<(), String> {
        use super::within;
        within("λ", self.wavelength_nm, WAVELENGTH_RANGE_NM)?;
        within("T", self.kelvin, KELVIN_RANGE)?;
        if self.drawn.len() != DRAWN_SAMPLES {
            return Err(format!(
                "the drawn spectrum has {} samples; it must have {DRAWN_SAMPLES}",
                self.drawn.len()
            ));
        }
        for &power in &self.drawn {
            within("a drawn power", power, 0.0..=100.0)?;
        }
        for v in self.picked_xy.iter().flatten() {
            within("the picked chromaticity", *v, 0.0..=1.0)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_is_monochromatic_580_at_5_nm_trapezoid() {
        let lesson = ColourLesson::default();
        assert_eq!(
            lesson.spectrum(),
            Spectrum::Monochromatic {
                wavelength_nm: 580.0
            }
        );
        assert_eq!((lesson.step_nm, lesson.rule), (5, Rule::Trapezoid));
        assert_eq!(lesson.drawn.len(), DRAWN_SAMPLES);
        assert_eq!(drawn_wavelength_nm(DRAWN_SAMPLES - 1), 780.0);
    }

    #[test]
    fn bad_state_still_gives_a_spectrum() {
        let lesson = ColourLesson {
            source: Source::BlackBody,
            kelvin: f64::NAN,
            ..ColourLesson::default()
        };
        assert_eq!(lesson.spectrum(), Spectrum::BlackBody { kelvin: 6000.0 });
        let lesson = ColourLesson {
            source: Source::Drawn,
            drawn: vec![f64::INFINITY, -3.0, 7.0],
            ..ColourLesson::default()
        };
        let Spectrum::Sampled { samples } = lesson.spectrum() else {
            panic!("drawn is sampled")
        };
        assert_eq!(samples.len(), DRAWN_SAMPLES);
        assert_eq!(
            (samples[0][1], samples[1][1], samples[2][1]),
            (0.0, 0.0, 7.0)
        );
        let lesson = ColourLesson {
            wavelength_nm: 1e9,
            ..ColourLesson::default()
        };
        assert_eq!(
            lesson.spectrum(),
            Spectrum::Monochromatic {
                wavelength_nm: 830.0
            }
        );
    }

    #[test]
    fn setters_keep_the_last_good_value() {
        let mut lesson = ColourLesson::default();
        assert!(lesson.set_wavelength(900.0).is_err());
        assert_eq!(lesson.wavelength_nm, 580.0);
        assert!(lesson.set_kelvin(-5.0).is_err());
        assert!(lesson.set_kelvin(2856.0).is_ok());
        assert_eq!(lesson.kelvin, 2856.0);
    }

    #[test]
    fn presets_keep_step_and_rule() {
        let mut lesson = ColourLesson {
            step_nm: 1,
            rule: Rule::Rectangle,
            ..ColourLesson::default()
        };
        lesson.drawn[3] = 99.0;
        let all = presets();
        let d65 = all.iter().find(|p| p.name == "Daylight D65").expect("D65");
        lesson.apply(d65);
        assert_eq!(
            (lesson.source, lesson.step_nm, lesson.rule),
            (Source::D65, 1, Rule::Rectangle)
        );
        assert_eq!(lesson.drawn[3], 99.0, "the drawing survives");
        let metamers = all.iter().find(|p| p.name == "Metamers").expect("metamers");
        lesson.apply(metamers);
        assert_eq!(lesson.source, Source::Drawn);
        assert_eq!(lesson.drawn.len(), DRAWN_SAMPLES);
    }

    #[test]
    fn deep_blue_preset_says_only_g_goes_negative() {
        let all = presets();
        let preset = all
            .iter()
            .find(|p| p.name == "Deep blue 460 nm")
            .expect("460 nm");
        let mut lesson = ColourLesson::default();
        lesson.apply(preset);
        let rgb = lesson.report().rgb_linear;
        assert!(rgb.x > 0.0 && rgb.y < 0.0 && rgb.z > 1.0, "{rgb}");
        assert!(preset.description.contains("G goes negative"));
        assert!(preset.description.contains("B is far above 1"));
        assert!(!preset.description.contains("R and G"));
    }

    #[test]
    fn preset_temperatures_fit_the_slider() {
        for preset in presets() {
            if preset.case.source == Source::BlackBody {
                assert!(
                    KELVIN_RANGE.contains(&preset.case.kelvin),
                    "{}",
                    preset.name
                );
            }
        }
        assert!(KELVIN_RANGE.contains(&ColourLesson::default().kelvin));
    }

    #[test]
    fn a_black_spectrum_reports_no_chromaticity() {
        let lesson = ColourLesson {
            source: Source::Drawn,
            drawn: vec![0.0; DRAWN_SAMPLES],
            ..ColourLesson::default()
        };
        let report = lesson.report();
        assert_eq!(report.xy, None);
        assert_eq!(report.srgb8, [0, 0, 0]);
        assert!(report.gamut.in_gamut);
    }

    #[test]
    fn picking_inside_and_outside_the_locus() {
        let mut lesson = ColourLesson {
            picked_xy: Some([0.3127, 0.3290]),
            ..ColourLesson::default()
        };
        let white = lesson.picked().expect("picked");
        assert!(white.physical && white.in_srgb_gamut);
        assert_eq!(white.srgb8, [255, 255, 255]);
        lesson.picked_xy = Some([0.05, 0.05]);
        let impossible = lesson.picked().expect("picked");
        assert!(!impossible.physical && !impossible.in_srgb_gamut);
        lesson.picked_xy = Some([0.3, 0.0]);
        assert_eq!(lesson.picked(), None);
    }

    #[test]
    fn the_test_card_has_hues_above_a_grey_ramp() {
        let card = test_card(64, 32);
        assert_eq!(card.dimensions(), (64, 32));
        let [r, g, b, _] = card.get_pixel(40, 31).0;
        assert!(r == g && g == b, "the bottom rows are grey");
        let [r, g, b, _] = card.get_pixel(20, 0).0;
        assert!(
            r.max(g).max(b) == 255 && r.min(g).min(b) == 0,
            "the top row is saturated"
        );
    }
}
