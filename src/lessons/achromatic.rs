//! The Achromatic light lesson's state, presets and errata, without any GUI (notes §5.1).
//!
//! The state is plain data: the ladder (`I0`, `k`), the CRT (`γ`, `K`), the halftoning method
//! with its pattern size `n`, and the picture being halftoned. The ladder, the gamma table and
//! the halftones follow from it through [`crate::achromatic`], so the app and the tests drive the
//! same lesson.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use super::Preset;
use crate::achromatic::gamma::{LutEntry, check_crt, gamma_lut};
use crate::achromatic::halftone::{GreyImage, Method, check_n, load_grey};
use crate::achromatic::levels::Levels;
use crate::error::Error;

/// The picture the halftoning part works on.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Source {
    /// A horizontal ramp from black to white.
    Gradient,
    /// The built-in test picture ([`GreyImage::test_chart`]).
    TestChart,
    /// A uniform grey of this intensity (0–1): all-black, all-white, or a grey exactly on a
    /// level or a tie.
    Flat(f32),
    /// A PNG or JPEG file the user opened.
    File(PathBuf),
}

/// The range of `I0` a student may set: a ladder needs `0 < I0 < 1`.
pub const I0_RANGE: std::ops::RangeInclusive<f64> = crate::achromatic::levels::MIN_I0..=0.99;

/// The range of `k`, the number of levels.
pub const K_RANGE: std::ops::RangeInclusive<u32> = 2..=256;

/// The range of the CRT constant `K`.
pub const K_CRT_RANGE: std::ops::RangeInclusive<f64> = 0.05..=4.0;

/// The lesson as the student left it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct AchromaticLesson {
    /// `I0`, the darkest level of the ladder (0–1, exclusive).
    pub i0: f64,
    /// `k`, the number of levels (2 to [`crate::achromatic::levels::MAX_LEVELS`]).
    pub k: u32,
    /// `γ`, the CRT's exponent (1–3).
    pub gamma: f64,
    /// `K`, the CRT's intensity at full voltage (> 0; the notes' second `k`).
    pub k_crt: f64,
    /// The ordered dithers' pattern size `n` (2–8).
    pub n: u32,
    /// The halftoning method shown large.
    pub method: Method,
    /// The picture being halftoned.
    pub source: Source,
}

impl Default for AchromaticLesson {
    /// The notes' example: `I0 = 1/50`, `k = 64`, a CRT with `γ = 2.2` and `K = 1`, 4 × 4
    /// clustered dots on the test picture.
    fn default() -> Self {
        AchromaticLesson {
            i0: 1.0 / 50.0,
            k: 64,
            gamma: 2.2,
            k_crt: 1.0,
            n: 4,
            method: Method::ClusteredDot,
            source: Source::TestChart,
        }
    }
}

impl AchromaticLesson {
    /// The ladder, or why `I0` and `k` do not make one.
    pub fn levels(&self) -> Result<Levels, Error> {
        Levels::try_new(self.i0, self.k)
    }

    /// The gamma-correction table of the ladder, or why the ladder or the CRT is invalid.
    pub fn lut(&self) -> Result<Vec<LutEntry>, Error> {
        gamma_lut(&self.levels()?, self.k_crt, self.gamma)
    }

    /// Why the CRT's `K` and `γ` are invalid, if they are.
    pub fn check_crt(&self) -> Result<(), Error> {
        check_crt(self.k_crt, self.gamma)
    }

    /// Why the pattern size is invalid, if it is.
    pub fn check_n(&self) -> Result<(), Error> {
        check_n(self.n)
    }

    /// The source picture: the synthetic ones at `width × height` pixels, a file at its own
    /// size. Reading a file takes time: call this off the UI thread.
    pub fn source_image(&self, width: u32, height: u32) -> Result<GreyImage, Error> {
        match &self.source {
            Source::Gradient => GreyImage::gradient(width, height),
            Source::TestChart => GreyImage::test_chart(width, height),
            Source::Flat(intensity) => GreyImage::flat(width, height, *intensity),
            Source::File(path) => load_grey(path),
        }
    }
}

fn preset(
    name: &'static str,
    description: &'static str,
    lesson: AchromaticLesson,
) -> Preset<AchromaticLesson> {
    Preset {
        name,
        description,
        case: lesson,
    }
}

/// The lesson's cases: the notes' example and the edges of each part.
pub fn presets() -> Vec<Preset<AchromaticLesson>> {
    let notes = AchromaticLesson::default();
    vec![
        preset(
            "The notes' example",
            "I0 = 1/50 and k = 64 give r = 50^(1/63) ≈ 1.064; a CRT with γ = 2.2.",
            notes.clone(),
        ),
        preset(
            "Bilevel (k = 2)",
            "Two levels, I0 and 1, as for printing text: r = 1/I0; thresholded.",
            AchromaticLesson {
                k: 2,
                method: Method::Threshold,
                ..notes.clone()
            },
        ),
        preset(
            "256 levels",
            "k = 256 from I0 = 1/100: r ≈ 1.018, steps of under 2 %, about what the eye can \
             just tell apart.",
            AchromaticLesson {
                i0: 0.01,
                k: 256,
                ..notes.clone()
            },
        ),
        preset(
            "γ = 1",
            "A linear display: the correction does nothing and both ramps agree.",
            AchromaticLesson {
                gamma: 1.0,
                source: Source::Gradient,
                ..notes.clone()
            },
        ),
        preset(
            "γ = 2.5",
            "A CRT at the dark end of the notes' range: the uncorrected ramp is mostly black.",
            AchromaticLesson {
                gamma: 2.5,
                source: Source::Gradient,
                ..notes.clone()
            },
        ),
        preset(
            "2 × 2 patterns",
            "The notes' five levels: 0 to 4 white dots in each 2 × 2 cell, on a gradient.",
            AchromaticLesson {
                n: 2,
                source: Source::Gradient,
                ..notes.clone()
            },
        ),
        preset(
            "8 × 8 patterns",
            "65 levels, but the dots are 8 pixels apart: a coarse screen you can see.",
            AchromaticLesson {
                n: 8,
                ..notes.clone()
            },
        ),
        preset(
            "Threshold tie",
            "A flat grey of exactly 0.5: the tie rule makes every pixel white.",
            AchromaticLesson {
                method: Method::Threshold,
                source: Source::Flat(0.5),
                ..notes.clone()
            },
        ),
        preset(
            "Level boundary",
            "A flat grey exactly between 4 × 4 levels 8 and 9 (8.5/16): it takes the lighter \
             level, 9 white dots per cell.",
            AchromaticLesson {
                source: Source::Flat(8.5 / 16.0),
                ..notes.clone()
            },
        ),
        preset(
            "All black",
            "Intensity 0: every method prints every dot.",
            AchromaticLesson {
                method: Method::FloydSteinberg,
                source: Source::Flat(0.0),
                ..notes.clone()
            },
        ),
        preset(
            "All white",
            "Intensity 1: no method prints a dot.",
            AchromaticLesson {
                method: Method::FloydSteinberg,
                source: Source::Flat(1.0),
                ..notes
            },
        ),
    ]
}

/// Where the notes' §5.1 text is wrong, incomplete or ambiguous, and what the lesson does: the
/// data of the lesson's *Where the notes are wrong* panel. Each claim is, word for word, the
/// title of an entry of docs/errata.md's §5.1 section, in its order, where the entry is longer
/// (`the_errata_are_those_of_docs_errata` checks it).
pub const ERRATA: &[(&str, &str)] = &[
    (
        "k means two things.",
        "It is the number of levels in r = (1/I0)^(1/(k−1)) and the CRT's constant in \
         I = kV^γ, and both meet in V = (I0·r^j/k)^(1/γ). Here the levels are k and the CRT's \
         constant is K.",
    ),
    (
        "The 2 × 2 patterns are missing.",
        "They are “shown below”, but no figure follows. The lesson draws them: level j has j \
         white dots out of 4, intensity j/4 (0, ¼, ½, ¾, 1). The pattern table shows every n \
         from 2 to 8.",
    ),
    (
        "Intensity, luminance and brightness are not synonyms.",
        "Intensity and luminance measure light (luminance weighted by the eye's sensitivity); \
         brightness is what is perceived. The ladder spaces levels evenly in log intensity \
         because perceived brightness is roughly logarithmic over a middle range — closer to a \
         cube root (CIE L*) overall.",
    ),
    (
        "Patterns enlarge the image.",
        "Replacing each pixel by an n × n pattern makes the image n times larger each way. \
         Ordered dithering compares the image with an n × n threshold matrix tiled at the \
         image's own resolution, which gives the same pattern in flat areas; the lesson does \
         that.",
    ),
    (
        "“Dithering” is wider than clustered-dot ordered dithering.",
        "Dispersed-dot (Bayer) ordered dithering and error diffusion (Floyd–Steinberg) are \
         dithering too; the lesson compares all of them with a plain threshold.",
    ),
    (
        "Ties are not discussed.",
        "A grey exactly between two levels — 0.5 for a threshold, (j + ½)/n² for an n × n \
         screen — goes to the lighter level, in every method.",
    ),
    (
        "Printing halftones vary the dot size (an imprecision).",
        "A printed halftone has one dot per cell of a fixed screen and varies its size with the \
         grey. Clustered-dot ordered dithering imitates that with dots all of one size, growing \
         a cluster of them from the cell's centre, as the lesson's patterns do.",
    ),
];

/// Where the lesson's own choices need a word beside §5.1, which the notes do not get wrong:
/// the panel's *Notes on the app*. Each claim is the title of a §5.1 entry of docs/errata.md's
/// *Notes on the app*, without its "§5.1: ", in its order.
pub const NOTES_ON_THE_APP: &[(&str, &str)] = &[
    (
        "The corrected voltage can leave the tube's range.",
        "Voltages are normalized to 0–1, so a level brighter than K needs V > 1: with K < 1 the \
         top levels saturate. The table clamps V to 1 and shows it.",
    ),
    (
        "The two ways of making greys differ.",
        "n × n patterns give j/n², j = 0 … n², including true black; the ladder starts at I0 > 0 \
         and grows by a ratio. Each is as the notes describe it; the lesson shows both.",
    ),
];

impl super::Check for AchromaticLesson {
    fn check(&self) -> Result<(), String> {
        use super::within;
        within("I0", self.i0, I0_RANGE)?;
        if !K_RANGE.contains(&self.k) {
            return Err(format!(
                "k is {}; it must be {} to {}",
                self.k,
                K_RANGE.start(),
                K_RANGE.end()
            ));
        }
        within("γ", self.gamma, crate::achromatic::gamma::GAMMA_RANGE)?;
        within("K", self.k_crt, K_CRT_RANGE)?;
        check_n(self.n).map_err(|e| e.to_string())
    }
}

#[cfg(test)]
mod tests {

    /// The titles of the numbered entries of `section`, as plain text (no backticks); with a
    /// `prefix`, only those that start with it, without it and with the first letter in
    /// capitals. "Checked and correct" is not an entry.
    fn titles(section: &str, prefix: &str) -> Vec<String> {
        section
            .lines()
            .filter_map(|l| {
                let (number, rest) = l.split_once(". **")?;
                number.trim().parse::<u32>().ok()?;
                let title = rest.split("**").next()?.replace('`', "");
                let title = title.strip_prefix(prefix)?;
                if prefix.is_empty() {
                    return Some(title.to_owned());
                }
                // "§5.1: the corrected voltage …" is the sentence "The corrected voltage …".
                let mut chars = title.chars();
                let first = chars.next()?.to_uppercase().collect::<String>();
                Some(first + chars.as_str())
            })
            .filter(|t| !t.starts_with("Checked and correct"))
            .collect()
    }

    #[test]
    fn the_errata_are_those_of_docs_errata() {
        let errata = include_str!("../../docs/errata.md");
        let start = errata
            .find("## §5.1 Achromatic Light")
            .expect("the section");
        let end = start + 3 + errata[start + 3..].find("\n## ").expect("the next section");
        let claims: Vec<&str> = ERRATA.iter().map(|(claim, _)| *claim).collect();
        assert_eq!(titles(&errata[start..end], ""), claims);
        let notes = errata.find("## Notes on the app").expect("the notes");
        let claims: Vec<&str> = NOTES_ON_THE_APP.iter().map(|(claim, _)| *claim).collect();
        assert_eq!(titles(&errata[notes..], "§5.1: "), claims);
    }

    use super::*;

    #[test]
    fn the_default_is_the_notes_example() {
        let lesson = AchromaticLesson::default();
        let levels = lesson.levels().expect("valid");
        assert!((levels.ratio() - 1.064).abs() < 5e-4);
        assert_eq!(lesson.lut().expect("valid").len(), 64);
    }

    #[test]
    fn every_preset_is_a_valid_lesson() {
        for preset in presets() {
            let lesson = &preset.case;
            assert!(lesson.levels().is_ok(), "{}", preset.name);
            assert!(lesson.check_crt().is_ok(), "{}", preset.name);
            assert!(lesson.check_n().is_ok(), "{}", preset.name);
            assert!(lesson.source_image(16, 8).is_ok(), "{}", preset.name);
        }
    }

    #[test]
    fn bad_settings_say_why() {
        let lesson = AchromaticLesson {
            n: 9,
            gamma: f64::NAN,
            ..AchromaticLesson::default()
        };
        assert!(lesson.check_n().is_err());
        assert!(lesson.check_crt().is_err());
        assert!(lesson.lut().is_err());
        let missing = AchromaticLesson {
            source: Source::File(PathBuf::from("/nonexistent/picture.png")),
            ..lesson
        };
        assert!(matches!(
            missing.source_image(4, 4),
            Err(Error::File { .. })
        ));
    }

    #[test]
    fn the_state_round_trips_through_json() {
        let lesson = AchromaticLesson {
            source: Source::File(PathBuf::from("photo.jpg")),
            ..AchromaticLesson::default()
        };
        let json = serde_json::to_string(&lesson).expect("serializes");
        let back: AchromaticLesson = serde_json::from_str(&json).expect("deserializes");
        assert_eq!(back, lesson);
    }
}
