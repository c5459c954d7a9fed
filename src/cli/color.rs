//! `rasterlab color`: a light's CIE XYZ, chromaticity, linear sRGB with its gamut verdict, 8-bit
//! swatch and YIQ, as table or JSON — the numbers the Colour lesson shows.

use std::io::Write;
use std::path::PathBuf;

use clap::{ArgGroup, Args, ValueEnum};

use super::{Failure, TableOrJson};
use crate::colour::cie::{CMF_FIRST_NM, CMF_LAST_NM, Rule, STEPS_NM, xyz_from_spectrum};
use crate::colour::spectrum::{Spectrum, parse_csv};
use crate::error::Error;
use crate::lessons::colour::ColourReport;
use crate::num;

/// The light to measure and how.
#[derive(Debug, Args)]
#[command(group(
    ArgGroup::new("light")
        .required(true)
        .args(["mono", "sodium", "blackbody", "illuminant", "spectrum"])
))]
pub struct ColorCommand {
    /// Monochromatic light of wavelength NM (360 to 830 nm, the CIE tables' range).
    #[arg(long, value_name = "NM", allow_negative_numbers = true)]
    pub mono: Option<f64>,
    /// The sodium D doublet (588.995 and 589.592 nm, D2 twice as strong as D1).
    #[arg(long)]
    pub sodium: bool,
    /// A black body at temperature K, by Planck's law: 1000 to 25000 K (a candle to blue sky,
    /// the Colour lesson's range).
    #[arg(long, value_name = "K", allow_negative_numbers = true)]
    pub blackbody: Option<f64>,
    /// A CIE illuminant: D65 (daylight) or E (equal energy, a flat spectrum).
    #[arg(long, value_enum, ignore_case = true)]
    pub illuminant: Option<Illuminant>,
    /// A spectrum file of `wavelength_nm,power` lines (header optional, `#` comments).
    #[arg(long, value_name = "FILE.csv")]
    pub spectrum: Option<PathBuf>,
    /// The integration step in nm: 1, 5, 10 or 20.
    #[arg(long, value_name = "NM", default_value_t = 5)]
    pub step: u32,
    /// The integration rule: rectangle or trapezoid.
    #[arg(long, default_value = "trapezoid", value_parser = parse_rule)]
    pub rule: Rule,
    /// Output format.
    #[arg(long, value_enum, default_value_t = TableOrJson::Table)]
    pub format: TableOrJson,
}

/// The illuminants `--illuminant` knows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Illuminant {
    /// CIE standard illuminant D65.
    #[value(name = "D65")]
    D65,
    /// The equal-energy illuminant E.
    #[value(name = "E")]
    E,
}

fn parse_rule(name: &str) -> Result<Rule, String> {
    Rule::ALL
        .into_iter()
        .find(|rule| rule.name() == name)
        .ok_or_else(|| format!("unknown rule '{name}' (expected rectangle or trapezoid)"))
}

impl ColorCommand {
    /// The spectrum the options name, or why it cannot be had.
    fn spectrum(&self) -> Result<Spectrum, Error> {
        if let Some(nm) = self.mono {
            return Spectrum::monochromatic(nm);
        }
        if let Some(kelvin) = self.blackbody {
            return Spectrum::black_body(kelvin);
        }
        if let Some(path) = &self.spectrum {
            let text = crate::input::read_text(path)?;
            return parse_csv(&text).map_err(|e| Error::file(path, e));
        }
        Ok(match self.illuminant {
            Some(Illuminant::D65) => Spectrum::D65,
            Some(Illuminant::E) => Spectrum::Flat,
            // clap requires one of the group; `--sodium` is the one left.
            None => Spectrum::Sodium,
        })
    }
}

impl ColorCommand {
    /// What the light is called in messages: the file's path for `--spectrum`.
    fn light_name(&self, spectrum: &Spectrum) -> String {
        match (&self.spectrum, spectrum) {
            (Some(path), Spectrum::Sampled { samples }) => {
                format!("{} ({} samples)", path.display(), samples.len())
            }
            _ => spectrum.name(),
        }
    }
}

/// Why `spectrum` has no chromaticity: its XYZ sums overflowed, the integration points fell
/// between its samples, or it has no power the observer sees.
fn no_colour_reason(command: &ColorCommand, spectrum: &Spectrum, name: &str) -> String {
    let xyz = xyz_from_spectrum(spectrum, command.step, command.rule);
    if !xyz.is_finite() {
        return format!(
            "{name}: the XYZ sums are not finite ({}, {}, {}); the powers are too large, scale \
             them down",
            num::sig(xyz.x, 4),
            num::sig(xyz.y, 4),
            num::sig(xyz.z, 4)
        );
    }
    if xyz.y > 0.0 {
        return format!(
            "{name}: Y = {} is too small to scale to 1",
            num::sig(xyz.y, 4)
        );
    }
    let seen = CMF_FIRST_NM..=CMF_LAST_NM;
    let visible_power = match spectrum {
        Spectrum::Sampled { samples } => samples
            .iter()
            .any(|&[wavelength, power]| power > 0.0 && seen.contains(&wavelength)),
        _ => false,
    };
    if visible_power {
        return format!(
            "{name}: every {} nm integration point falls where the spectrum is 0, between or \
             beside its samples with power: Y = 0 at this step; try a smaller --step",
            command.step
        );
    }
    format!(
        "{name} has no power where the CIE observer sees (360–830 nm): Y = 0, so it has no \
         colour"
    )
}

/// How the XYZ sums were formed: a line spectrum reads the tables at each line, so the
/// integration step and rule play no part and are not printed.
fn sum_description(command: &ColorCommand, spectrum: &Spectrum) -> String {
    if spectrum.lines().is_some() {
        "CIE 1931 2°, the 1 nm tables read at each line (no integration), k = 683 lm/W".to_owned()
    } else {
        format!(
            "CIE 1931 2°, {} nm steps, {} rule, k = 683 lm/W",
            command.step,
            command.rule.name()
        )
    }
}

/// Prints the colour of the light `command` names.
pub fn run(command: ColorCommand, out: &mut impl Write) -> Result<(), Failure> {
    if !STEPS_NM.contains(&command.step) {
        return Err(Failure::Input(format!(
            "--step must be 1, 5, 10 or 20 nm, not {}",
            command.step
        )));
    }
    let spectrum = command.spectrum()?;
    let report = ColourReport::of(&spectrum, command.step, command.rule);
    let name = command.light_name(&spectrum);
    let Some(xy) = report.xy else {
        return Err(Failure::Input(no_colour_reason(&command, &spectrum, &name)));
    };
    let v3 = |v: glam::DVec3| [v.x, v.y, v.z];
    match command.format {
        TableOrJson::Json => {
            let value = serde_json::json!({
                "XYZ": v3(report.xyz),
                "xy": [xy.x, xy.y],
                "rgb_linear": v3(report.rgb_linear),
                "srgb8": report.srgb8,
                "in_gamut": report.gamut.in_gamut,
                "yiq": v3(report.yiq),
            });
            writeln!(out, "{value}")?;
        }
        TableOrJson::Table => {
            let [r, g, b] = report.srgb8;
            let gamut = match (report.gamut.negative, report.gamut.over_one) {
                (false, false) => "in gamut".to_owned(),
                (negative, over_one) => {
                    let mut why = Vec::new();
                    if negative {
                        why.push("a component < 0: outside the sRGB triangle");
                    }
                    if over_one {
                        why.push("a component > 1: brighter than white");
                    }
                    let shown = report.gamut.displayed;
                    format!(
                        "out of gamut ({}); shown as {} {} {}",
                        why.join(", "),
                        num::kept(shown.x, 4),
                        num::kept(shown.y, 4),
                        num::kept(shown.z, 4)
                    )
                }
            };
            let lines = [
                ("light", name),
                ("sum", sum_description(&command, &spectrum)),
                (
                    "XYZ",
                    format!(
                        "{} {} {}  (Y = 1)",
                        num::kept(report.xyz.x, 6),
                        num::kept(report.xyz.y, 6),
                        num::kept(report.xyz.z, 6)
                    ),
                ),
                (
                    "xy",
                    format!(
                        "{} {}  (z = {})",
                        num::kept(xy.x, 5),
                        num::kept(xy.y, 5),
                        num::kept(1.0 - xy.x - xy.y, 5)
                    ),
                ),
                (
                    "RGB linear",
                    format!(
                        "{} {} {}  (sRGB primaries, D65 white)",
                        num::kept(report.rgb_linear.x, 6),
                        num::kept(report.rgb_linear.y, 6),
                        num::kept(report.rgb_linear.z, 6)
                    ),
                ),
                ("gamut", gamut),
                ("sRGB 8-bit", format!("{r} {g} {b}  #{r:02x}{g:02x}{b:02x}")),
                (
                    "YIQ",
                    format!(
                        "{} {} {}  (NTSC 1953 matrix on the encoded sRGB)",
                        num::kept(report.yiq.x, 4),
                        num::kept(report.yiq.y, 4),
                        num::kept(report.yiq.z, 4)
                    ),
                ),
            ];
            for (label, value) in lines {
                writeln!(out, "{label:<11} {value}")?;
            }
        }
    }
    Ok(())
}
