//! The Colour exercise (notes §5.2): the chromaticity `x, y` of a colour given by its CIE
//! `X, Y, Z`; whether the display can show it (inside the sRGB gamut: every linear component of
//! `RGB = M·XYZ` in 0–1); and the luminance `Y` of YIQ for gamma-encoded `R′G′B′`, the
//! notes' `Y = 0.299R′ + 0.587G′ + 0.114B′`.
//!
//! `X, Y, Z` are dealt in hundredths at level 1 and in thousandths from level 2 on (the lesson
//! has no large values that mean more); `R′G′B′` as 8-bit codes over 255.

use glam::DVec3;

use super::{Case, Expected, Level, Question, pick};
use crate::colour::cie::chromaticity;
use crate::colour::rgb::{LINEAR_SRGB_FROM_XYZ, fit_to_gamut};
use crate::colour::yiq::yiq_from_rgb;
use crate::lessons::explain::{Explanation, LineKind};
use crate::num;
use crate::random::SplitMix64;

/// Chromaticities and luminances are accepted to this distance.
const TOLERANCE: f64 = 0.001;

/// Deals `X, Y, Z` and `R′G′B′`, and asks for `x, y`, the gamut and `Y`.
pub(super) fn deal(rng: &mut SplitMix64, level: Level) -> Case {
    let unit = if level == Level::First { 100 } else { 1000 };
    let mut component = || pick(rng, unit / 20, unit) as f64 / unit as f64;
    let xyz = DVec3::new(component(), component(), component());
    let codes = [0; 3].map(|_| pick(rng, 0, 255));
    let rgb_encoded = DVec3::from_array(codes.map(|c| c as f64 / 255.0));
    // Every component is at least 0.05, so the sum is positive.
    let Some(c) = chromaticity(xyz) else {
        unreachable!("X + Y + Z > 0")
    };
    let rgb_linear = LINEAR_SRGB_FROM_XYZ * xyz;
    let gamut = fit_to_gamut(rgb_linear);
    let luma = yiq_from_rgb(rgb_encoded).x;
    let text = |v: DVec3| {
        format!(
            "({}, {}, {})",
            num::fixed(v.x, 4),
            num::fixed(v.y, 4),
            num::fixed(v.z, 4)
        )
    };
    let xyz_text = format!(
        "(X, Y, Z) = ({}, {}, {})",
        num::exact(xyz.x),
        num::exact(xyz.y),
        num::exact(xyz.z)
    );

    let mut xy = Explanation::new("Chromaticity");
    xy.push(
        LineKind::Formula,
        "x = X / (X + Y + Z), y = Y / (X + Y + Z)",
    );
    xy.push_secret(
        LineKind::Substituted,
        format!(
            "X + Y + Z = {}; x = {}, y = {}",
            num::fixed(xyz.x + xyz.y + xyz.z, 4),
            num::fixed(c.x, 4),
            num::fixed(c.y, 4)
        ),
    );
    let mut in_gamut = Explanation::new("The sRGB gamut");
    in_gamut.push(
        LineKind::Formula,
        "Linear RGB = M·XYZ (M: the sRGB matrix); shown as it is only if every component is \
         in 0–1",
    );
    in_gamut.push_secret(
        LineKind::Substituted,
        format!("(R, G, B) = {}", text(rgb_linear)),
    );
    let why = match (gamut.negative, gamut.over_one) {
        (true, _) => "a component is negative: outside the primaries' triangle",
        (false, true) => "a component is above 1: brighter than the display's white",
        (false, false) => "every component is in 0–1: in the gamut",
    };
    in_gamut.push_secret(LineKind::Verdict, why);
    let mut y = Explanation::new("Luminance of YIQ");
    y.push(LineKind::Formula, "Y = 0.299R′ + 0.587G′ + 0.114B′");
    y.push_secret(
        LineKind::Substituted,
        format!(
            "Y = 0.299·{}/255 + 0.587·{}/255 + 0.114·{}/255 = {}",
            codes[0],
            codes[1],
            codes[2],
            num::fixed(luma, 4)
        ),
    );
    Case {
        setup: vec![
            format!("A colour {xyz_text}, Y = 1 being the display's white."),
            format!(
                "A pixel with gamma-encoded (R′, G′, B′) = ({}, {}, {})/255.",
                codes[0], codes[1], codes[2]
            ),
        ],
        questions: vec![
            Question {
                prompt: format!("The chromaticity of {xyz_text}"),
                expected: Expected::Numbers {
                    names: vec!["x".to_owned(), "y".to_owned()],
                    values: vec![c.x, c.y],
                    tolerance: TOLERANCE,
                },
                explanation: xy,
                next_pixel: None,
            },
            Question {
                prompt: format!("Is {xyz_text} inside the sRGB gamut"),
                expected: Expected::Choice {
                    options: vec!["in".to_owned(), "out".to_owned()],
                    right: usize::from(!gamut.in_gamut),
                },
                explanation: in_gamut,
                next_pixel: None,
            },
            Question {
                prompt: "The Y of YIQ for the pixel".to_owned(),
                expected: Expected::Number {
                    value: luma,
                    tolerance: TOLERANCE,
                },
                explanation: y,
                next_pixel: None,
            },
        ],
    }
}
