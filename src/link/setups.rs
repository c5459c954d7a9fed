//! Each lesson's fields in a link, each written once with its key, how it is shown and how it
//! is read back: over v1's setup of the lesson, with the lesson's own checks (a refused field
//! keeps v1's value and is named).

use glam::IVec2;

use super::text::{
    Fields, flag, name_of, number, numbers, parse_flag, parse_i32_pair, parse_list, parse_name,
    parse_number, parse_numbers, parse_u64,
};
use super::{CirclesSetup, LinesSetup, TransformsSetup};
use crate::accuracy::Topic;
use crate::achromatic::gamma::check_crt;
use crate::achromatic::halftone::{Method, check_n};
use crate::achromatic::levels::Levels;
use crate::budget::MAX_TRANSFORM_STEPS as MAX_STEPS;
use crate::colour::cie::{Rule, STEPS_NM};
use crate::lessons::Check;
use crate::lessons::achromatic::{AchromaticLesson, Source as Picture};
use crate::lessons::circles::CircleLesson;
use crate::lessons::colour::{ColourLesson, DRAWN_SAMPLES, Source as Light, WAVELENGTH_RANGE_NM};
use crate::lessons::illumination::IlluminationLesson;
use crate::lessons::lines::LineLesson;
#[cfg(doc)]
use crate::lessons::registry::lesson_table;
use crate::lessons::shading::ShadingLesson;
use crate::lessons::transforms::{Camera, Object, Step, StepKind};
use crate::lessons::viewing::{ViewingLesson, scene_vertices};
use crate::raster::circle::{CircleTrace, CircleVariant};
use crate::raster::line::{LineTrace, TieRule};
use crate::scene::Scene;
use crate::space::expr;

/// The fields of a link, in order, as `(key, value)`.
pub type Out = Vec<(&'static str, String)>;

/// A lesson's setup as a link carries it: the type its [`lesson_table`] entry names.
pub trait LinkSetup: Clone {
    /// The lesson as it first opens: what Reset shows, and the base a link to another lesson
    /// is read over.
    fn fresh() -> Self;
    /// The lesson's own check ([`Check`]), run on a link's setup before it is opened.
    fn check_setup(&self) -> Result<(), String>;
    /// Walks the link's fields in order: one walk both writes and reads them, so a field's key,
    /// its text and its reader stand side by side.
    fn fields(&mut self, pass: &mut Pass);

    /// Writes the link's fields.
    fn write(&self, out: &mut Out) {
        self.clone().fields(&mut Pass::Write(out));
    }

    /// Reads the link's fields over `self`, v1's setup of the lesson.
    fn read(&mut self, fields: &mut Fields) {
        self.fields(&mut Pass::Read(fields));
    }

    /// Every key the lesson's links may hold, in the order they are written.
    fn keys(&self) -> Vec<&'static str> {
        let mut keys = Vec::new();
        self.clone().fields(&mut Pass::Keys(&mut keys));
        keys
    }
}

/// One walk over a setup's fields: writing a link, or reading one.
pub enum Pass<'a> {
    /// Writing: each field's text is appended.
    Write(&'a mut Out),
    /// Reading: each field present is parsed over the value it has.
    Read(&'a mut Fields),
    /// Listing the keys, written or not.
    Keys(&'a mut Vec<&'static str>),
}

impl Pass<'_> {
    /// The field `key`, always written, as `show` gives it.
    fn field<T>(
        &mut self,
        key: &'static str,
        value: &mut T,
        show: impl FnOnce(&T) -> String,
        parse: impl FnOnce(&str) -> Result<T, String>,
    ) {
        self.optional(key, value, |v| Some(show(v)), parse);
    }

    /// The field `key`, written only when `show` gives text: left out, it reads as v1's value.
    fn optional<T>(
        &mut self,
        key: &'static str,
        value: &mut T,
        show: impl FnOnce(&T) -> Option<String>,
        parse: impl FnOnce(&str) -> Result<T, String>,
    ) {
        match self {
            Pass::Write(out) => out.extend(show(value).map(|text| (key, text))),
            Pass::Read(fields) => {
                fields.read(key, value, parse);
            }
            Pass::Keys(keys) => keys.push(key),
        }
    }

    /// A check of fields read together, run only when reading (a written setup has passed it):
    /// `check` names the fields and why they were refused, and puts back what they replace.
    fn refuse_together(&mut self, check: impl FnOnce() -> Option<(&'static str, String)>) {
        if let Pass::Read(fields) = self
            && let Some((keys, why)) = check()
        {
            fields.refuse(keys, &why);
        }
    }
}

/// `on` for a flag that is on; an off flag is left out (v1's value).
fn on(value: &bool) -> Option<String> {
    value.then(|| flag(true).to_owned())
}

fn pair(p: &IVec2) -> String {
    format!("{},{}", p.x, p.y)
}

fn tie_names() -> Vec<(&'static str, TieRule)> {
    TieRule::ALL
        .into_iter()
        .map(|t| (t.cli_name(), t))
        .collect()
}

fn variant_names() -> Vec<(&'static str, CircleVariant)> {
    CircleVariant::ALL
        .into_iter()
        .map(|v| (v.cli_name(), v))
        .collect()
}

/// A stepper position no later than the last decision of `len`.
fn parse_step(text: &str, len: u64) -> Result<u64, String> {
    let step = parse_u64(text)?;
    if step > len {
        return Err(format!("{step} is past the last decision ({len})"));
    }
    Ok(step)
}

impl LinkSetup for LinesSetup {
    fn fresh() -> Self {
        LinesSetup {
            setup: LineLesson::default().setup(),
            step: 0,
        }
    }

    fn check_setup(&self) -> Result<(), String> {
        Ok(())
    }

    fn fields(&mut self, f: &mut Pass) {
        let s = &mut self.setup;
        f.field("from", &mut s.from, pair, parse_i32_pair);
        f.field("to", &mut s.to, pair, parse_i32_pair);
        f.field(
            "tie",
            &mut s.tie,
            |t| t.cli_name().to_owned(),
            |t| parse_name(t, &tie_names()),
        );
        let line = || LineTrace::new(s.from, s.to, s.tie).decision_count();
        f.field("step", &mut self.step, u64::to_string, |t| {
            parse_step(t, line())
        });
        f.optional("reverse", &mut s.show_reverse, on, parse_flag);
    }
}

impl LinkSetup for CirclesSetup {
    fn fresh() -> Self {
        CirclesSetup {
            setup: CircleLesson::default().setup(),
            step: 0,
        }
    }

    fn check_setup(&self) -> Result<(), String> {
        CircleLesson {
            center: self.setup.center,
            radius: self.setup.radius,
            variant: self.setup.variant,
            ..CircleLesson::default()
        }
        .check()
    }

    fn fields(&mut self, f: &mut Pass) {
        let base = self.setup;
        let s = &mut self.setup;
        f.field("center", &mut s.center, pair, parse_i32_pair);
        f.field("r", &mut s.radius, i64::to_string, |t| {
            t.parse::<i64>()
                .map_err(|_| format!("'{t}' is not a whole number"))
        });
        f.field(
            "variant",
            &mut s.variant,
            |v| v.cli_name().to_owned(),
            |t| parse_name(t, &variant_names()),
        );
        f.refuse_together(|| {
            let why = CircleTrace::new(s.center, s.radius, s.variant).err()?;
            *s = base;
            Some(("r", why.to_string()))
        });
        let circle = || s.trace().decision_count();
        f.field("step", &mut self.step, u64::to_string, |t| {
            parse_step(t, circle())
        });
        // The overlay does not depend on the circle, so a refused circle keeps it.
        f.optional("duplicates", &mut s.show_duplicates, on, parse_flag);
    }
}

/// A step as a factor of the product notation ([`crate::space::expr`]), `!` before it when it
/// is left out of the product.
fn step_text(step: &Step) -> String {
    let factor = step.kind.factor();
    if step.enabled {
        format!("{factor:#}")
    } else {
        format!("!{factor:#}")
    }
}

fn parse_steps(text: &str) -> Result<Vec<Step>, String> {
    if text.is_empty() {
        return Ok(Vec::new());
    }
    let parts: Vec<&str> = text.split('*').collect();
    if parts.len() > MAX_STEPS {
        return Err(format!("{} steps; at most {MAX_STEPS}", parts.len()));
    }
    parts
        .into_iter()
        .enumerate()
        .map(|(i, part)| {
            let (enabled, factor) = match part.strip_prefix('!') {
                Some(rest) => (false, rest),
                None => (true, part),
            };
            let parsed = expr::parse(factor).map_err(|e| format!("step {}: {e}", i + 1))?;
            let kind = match parsed[..] {
                [one] => StepKind::from_factor(one),
                _ => None,
            };
            let kind = kind.ok_or_else(|| format!("step {}: '{factor}' is not one step", i + 1))?;
            Ok(Step { kind, enabled })
        })
        .collect()
}

fn object_names() -> [(&'static str, Object); 2] {
    [("f", Object::LetterF), ("cube", Object::Cube)]
}

/// A point's or vector's coordinates, as `x,y` or `x,y,z`.
fn coordinates<const N: usize>(v: &[f64; N]) -> String {
    numbers(v)
}

impl LinkSetup for TransformsSetup {
    fn fresh() -> Self {
        TransformsSetup::default()
    }

    fn check_setup(&self) -> Result<(), String> {
        self.lesson.check()?;
        self.camera.check()
    }

    fn fields(&mut self, f: &mut Pass) {
        let l = &mut self.lesson;
        let steps = |steps: &Vec<Step>| steps.iter().map(step_text).collect::<Vec<_>>().join("*");
        f.field("steps", &mut l.steps, steps, parse_steps);
        f.field(
            "object",
            &mut l.object,
            |o| name_of(o, &object_names()).to_owned(),
            |t| parse_name(t, &object_names()),
        );
        f.field("point", &mut l.point, coordinates, parse_numbers);
        f.field("vector", &mut l.vector, coordinates, parse_numbers);
        f.field("p", &mut l.p, coordinates, parse_numbers);
        f.field("q", &mut l.q, coordinates, parse_numbers);
        f.field("alpha", &mut l.alpha, |a| number(*a), parse_number);
        f.field("u", &mut l.u, coordinates, parse_numbers);
        f.field("v", &mut l.v, coordinates, parse_numbers);
        f.optional("reversed", &mut l.compare_reversed, on, parse_flag);
        let fresh = super::v1::transforms().camera;
        f.optional(
            "view",
            &mut self.camera,
            |c| (*c != fresh).then(|| numbers(&[c.yaw_deg, c.pitch_deg, c.zoom])),
            |t| {
                let [yaw_deg, pitch_deg, zoom] = parse_numbers(t)?;
                let camera = Camera {
                    yaw_deg,
                    pitch_deg,
                    zoom,
                };
                camera.check().map(|()| camera)
            },
        );
    }
}

impl LinkSetup for ViewingLesson {
    fn fresh() -> Self {
        ViewingLesson::default()
    }

    fn check_setup(&self) -> Result<(), String> {
        self.check()
    }

    fn fields(&mut self, f: &mut Pass) {
        f.field(
            "d",
            &mut self.d,
            |d| number(*d),
            |t| {
                let d = parse_number(t)?;
                if d > 0.0 {
                    Ok(d)
                } else {
                    Err(format!(
                        "d must be greater than 0 (the eye is at z = −d), not {d}"
                    ))
                }
            },
        );
        let vertices = scene_vertices(self).len();
        f.field("pick", &mut self.picked, usize::to_string, |t| {
            let i = parse_u64(t)?;
            usize::try_from(i)
                .ok()
                .filter(|&i| i < vertices)
                .ok_or_else(|| format!("{i} is not a vertex (0 to {})", vertices - 1))
        });
        f.field("p", &mut self.figure_point, coordinates, parse_numbers);
        f.field("yaw", &mut self.yaw_deg, |a| number(*a), parse_number);
        f.field("pitch", &mut self.pitch_deg, |a| number(*a), parse_number);
        f.field("z", &mut self.scene_z, |z| number(*z), parse_number);
    }
}

fn method_names() -> [(&'static str, Method); 4] {
    [
        ("threshold", Method::Threshold),
        ("bayer", Method::Bayer),
        ("clustered", Method::ClusteredDot),
        ("floyd-steinberg", Method::FloydSteinberg),
    ]
}

fn picture_text(source: &Picture) -> String {
    match source {
        Picture::Gradient => "gradient".to_owned(),
        Picture::TestChart => "chart".to_owned(),
        Picture::Flat(i) => format!("flat:{}", number(f64::from(*i))),
        // A path names a file on the machine that made the link; it means nothing elsewhere.
        Picture::File(_) => "file".to_owned(),
    }
}

fn parse_picture(text: &str) -> Result<Picture, String> {
    match text {
        "gradient" => Ok(Picture::Gradient),
        "chart" => Ok(Picture::TestChart),
        "file" => Err("a link does not carry a picture file; open it again".to_owned()),
        _ => {
            let flat = text
                .strip_prefix("flat:")
                .ok_or_else(|| format!("'{text}' is not one of gradient, chart, flat:INTENSITY"))?;
            let i = parse_number(flat)?;
            if (0.0..=1.0).contains(&i) {
                Ok(Picture::Flat(i as f32))
            } else {
                Err(format!("a flat grey's intensity is from 0 to 1, not {i}"))
            }
        }
    }
}

/// A whole number of levels, halftone cells and the like.
fn parse_count(text: &str) -> Result<u32, String> {
    text.parse::<u32>()
        .map_err(|_| format!("'{text}' is not a whole number"))
}

impl LinkSetup for AchromaticLesson {
    fn fresh() -> Self {
        AchromaticLesson::default()
    }

    fn check_setup(&self) -> Result<(), String> {
        self.check()
    }

    fn fields(&mut self, f: &mut Pass) {
        let base = self.clone();
        let l = self;
        f.field("i0", &mut l.i0, |i| number(*i), parse_number);
        f.field("k", &mut l.k, u32::to_string, parse_count);
        f.refuse_together(|| {
            let why = Levels::try_new(l.i0, l.k).err()?;
            (l.i0, l.k) = (base.i0, base.k);
            Some(("i0 and k", why.to_string()))
        });
        f.field("gamma", &mut l.gamma, |g| number(*g), parse_number);
        f.field("K", &mut l.k_crt, |k| number(*k), parse_number);
        f.refuse_together(|| {
            let why = check_crt(l.k_crt, l.gamma).err()?;
            (l.gamma, l.k_crt) = (base.gamma, base.k_crt);
            Some(("gamma and K", why.to_string()))
        });
        f.field("n", &mut l.n, u32::to_string, |t| {
            let n = parse_count(t)?;
            check_n(n).map(|()| n).map_err(|e| e.to_string())
        });
        f.field(
            "method",
            &mut l.method,
            |m| name_of(m, &method_names()).to_owned(),
            |t| parse_name(t, &method_names()),
        );
        f.field("picture", &mut l.source, picture_text, parse_picture);
    }
}

fn light_names() -> [(&'static str, Light); 6] {
    [
        ("mono", Light::Monochromatic),
        ("sodium", Light::Sodium),
        ("blackbody", Light::BlackBody),
        ("flat", Light::Flat),
        ("d65", Light::D65),
        ("drawn", Light::Drawn),
    ]
}

fn rule_names() -> [(&'static str, Rule); 2] {
    [Rule::Rectangle, Rule::Trapezoid].map(|r| (r.name(), r))
}

impl LinkSetup for ColourLesson {
    fn fresh() -> Self {
        ColourLesson::default()
    }

    fn check_setup(&self) -> Result<(), String> {
        self.check()
    }

    fn fields(&mut self, f: &mut Pass) {
        let l = self;
        f.field(
            "light",
            &mut l.source,
            |s| name_of(s, &light_names()).to_owned(),
            |t| parse_name(t, &light_names()),
        );
        f.field(
            "nm",
            &mut l.wavelength_nm,
            |nm| number(*nm),
            |t| {
                let nm = parse_number(t)?;
                if WAVELENGTH_RANGE_NM.contains(&nm) {
                    Ok(nm)
                } else {
                    Err(format!(
                        "{nm} nm is outside the CIE tables ({} to {} nm)",
                        WAVELENGTH_RANGE_NM.start(),
                        WAVELENGTH_RANGE_NM.end()
                    ))
                }
            },
        );
        f.field(
            "kelvin",
            &mut l.kelvin,
            |k| number(*k),
            |t| {
                let k = parse_number(t)?;
                if k > 0.0 {
                    Ok(k)
                } else {
                    Err(format!("a temperature must be above 0 K, not {k}"))
                }
            },
        );
        f.field("step", &mut l.step_nm, u32::to_string, |t| {
            t.parse::<u32>()
                .ok()
                .filter(|step| STEPS_NM.contains(step))
                .ok_or_else(|| format!("'{t}' is not one of {STEPS_NM:?} nm"))
        });
        f.field(
            "rule",
            &mut l.rule,
            |r| r.name().to_owned(),
            |t| parse_name(t, &rule_names()),
        );
        let fresh = super::v1::colour().drawn;
        f.optional(
            "drawn",
            &mut l.drawn,
            |d| (*d != fresh).then(|| numbers(d)),
            |t| {
                let drawn = parse_list(t)?;
                if drawn.len() != DRAWN_SAMPLES {
                    return Err(format!(
                        "{} samples where {DRAWN_SAMPLES} belong (380 to 780 nm)",
                        drawn.len()
                    ));
                }
                match drawn.iter().find(|&&p| p < 0.0) {
                    Some(p) => Err(format!("a power cannot be negative ({p})")),
                    None => Ok(drawn),
                }
            },
        );
        f.optional(
            "xy",
            &mut l.picked_xy,
            |xy| xy.as_ref().map(coordinates),
            |t| parse_numbers(t).map(Some),
        );
    }
}

impl LinkSetup for Topic {
    fn fresh() -> Self {
        Topic::Lines
    }

    fn check_setup(&self) -> Result<(), String> {
        Ok(())
    }

    fn fields(&mut self, f: &mut Pass) {
        let names: Vec<(&str, Topic)> = Topic::ALL.into_iter().map(|t| (t.name(), t)).collect();
        f.field(
            "topic",
            self,
            |t| t.name().to_owned(),
            |t| parse_name(t, &names),
        );
    }
}

/// The Illumination lesson's setup: its scene.
impl LinkSetup for Scene {
    fn fresh() -> Self {
        IlluminationLesson::default().scene
    }

    fn check_setup(&self) -> Result<(), String> {
        self.validate_values().map_err(|e| e.to_string())
    }

    fn fields(&mut self, f: &mut Pass) {
        f.field("scene", self, super::scene::write, super::scene::read);
    }
}

/// The scene, then what differs from v1's setup: the profile's scanline, the normals overlay,
/// what the traced triangle interpolates and its step.
impl LinkSetup for ShadingLesson {
    fn fresh() -> Self {
        ShadingLesson::default()
    }

    fn check_setup(&self) -> Result<(), String> {
        self.check()
    }

    fn fields(&mut self, f: &mut Pass) {
        let l = self;
        l.scene.fields(f);
        let fresh = super::v1::shading();
        f.optional(
            "scanline",
            &mut l.scanline,
            |y| (*y != fresh.scanline).then(|| number(*y)),
            |t| {
                let y = parse_number(t)?;
                crate::lessons::within("the scanline", y, 0.0..=1.0).map(|()| y)
            },
        );
        f.optional("normals", &mut l.show_normals, on, parse_flag);
        f.optional(
            "trace",
            &mut l.trace_normals,
            |&normals| normals.then(|| "normals".to_owned()),
            |t| parse_name(t, &[("intensities", false), ("normals", true)]),
        );
        let len = l.trace().len();
        f.optional(
            "step",
            &mut l.stepper.position,
            |&step| (step > 0).then(|| step.to_string()),
            |t| parse_step(t, len),
        );
    }
}
