//! Each lesson's fields in a link: how its setup is written, and how it is read back over v1's
//! setup of the lesson with the lesson's own checks (a refused field keeps v1's value and is
//! named).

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
use crate::lessons::circles::CircleSetup;
use crate::lessons::colour::{ColourLesson, DRAWN_SAMPLES, Source as Light, WAVELENGTH_RANGE_NM};
use crate::lessons::shading::ShadingLesson;
use crate::lessons::transforms::{Camera, Object, Step, StepKind};
use crate::lessons::viewing::{ViewingLesson, scene_vertices};
use crate::raster::circle::{CircleTrace, CircleVariant};
use crate::raster::line::{LineTrace, TieRule};
use crate::space::expr::{self, Factor};
use crate::space::transform::rows;

/// The fields of a link, in order, as `(key, value)`.
pub type Out = Vec<(&'static str, String)>;

fn pair(p: IVec2) -> String {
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

pub fn write_lines(s: &LinesSetup, out: &mut Out) {
    out.push(("from", pair(s.setup.from)));
    out.push(("to", pair(s.setup.to)));
    out.push(("tie", s.setup.tie.cli_name().to_owned()));
    out.push(("step", s.step.to_string()));
    if s.setup.show_reverse {
        out.push(("reverse", flag(true).to_owned()));
    }
}

pub fn read_lines(f: &mut Fields, s: &mut LinesSetup) {
    f.read("from", &mut s.setup.from, parse_i32_pair);
    f.read("to", &mut s.setup.to, parse_i32_pair);
    f.read("tie", &mut s.setup.tie, |t| parse_name(t, &tie_names()));
    f.read("reverse", &mut s.setup.show_reverse, parse_flag);
    let len = LineTrace::new(s.setup.from, s.setup.to, s.setup.tie).decision_count();
    f.read("step", &mut s.step, |t| parse_step(t, len));
}

pub fn write_circles(s: &CirclesSetup, out: &mut Out) {
    out.push(("center", pair(s.setup.center)));
    out.push(("r", s.setup.radius.to_string()));
    out.push(("variant", s.setup.variant.cli_name().to_owned()));
    out.push(("step", s.step.to_string()));
    if s.setup.show_duplicates {
        out.push(("duplicates", flag(true).to_owned()));
    }
}

pub fn read_circles(f: &mut Fields, s: &mut CirclesSetup) {
    let base = s.setup;
    f.read("center", &mut s.setup.center, parse_i32_pair);
    f.read("r", &mut s.setup.radius, |t| {
        t.parse::<i64>()
            .map_err(|_| format!("'{t}' is not a whole number"))
    });
    f.read("variant", &mut s.setup.variant, |t| {
        parse_name(t, &variant_names())
    });
    f.read("duplicates", &mut s.setup.show_duplicates, parse_flag);
    let setup = s.setup;
    let len = match CircleTrace::new(setup.center, setup.radius, setup.variant) {
        Ok(trace) => trace.decision_count(),
        Err(why) => {
            f.refuse("r", &why.to_string());
            // The overlay does not depend on the circle, so it is kept.
            s.setup = CircleSetup {
                show_duplicates: setup.show_duplicates,
                ..base
            };
            s.setup.trace().decision_count()
        }
    };
    f.read("step", &mut s.step, |t| parse_step(t, len));
}

/// A step as a factor of the product notation ([`crate::space::expr`]), `!` before it when it
/// is left out of the product.
fn step_text(step: &Step) -> String {
    let triple = |v: &[f64; 3]| numbers(v);
    let factor = match &step.kind {
        StepKind::Translate { t } => format!("T({})", triple(t)),
        StepKind::Scale { s } => format!("S({})", triple(s)),
        StepKind::RotateX { angle_deg } => format!("Rx({})", number(*angle_deg)),
        StepKind::RotateY { angle_deg } => format!("Ry({})", number(*angle_deg)),
        StepKind::RotateZ { angle_deg } => format!("Rz({})", number(*angle_deg)),
        StepKind::Matrix { rows } => format!("M({})", numbers(rows.as_flattened())),
    };
    if step.enabled {
        factor
    } else {
        format!("!{factor}")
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
            let kind = match expr::parse(factor).map_err(|e| format!("step {}: {e}", i + 1))?[..] {
                [Factor::Translate(t)] => StepKind::Translate { t: t.to_array() },
                [Factor::Scale(s)] => StepKind::Scale { s: s.to_array() },
                [Factor::RotateX(a)] => StepKind::RotateX { angle_deg: a },
                [Factor::RotateY(a)] => StepKind::RotateY { angle_deg: a },
                [Factor::RotateZ(a)] => StepKind::RotateZ { angle_deg: a },
                [Factor::Matrix(m)] => StepKind::Matrix { rows: rows(&m) },
                _ => return Err(format!("step {}: '{factor}' is not one step", i + 1)),
            };
            Ok(Step { kind, enabled })
        })
        .collect()
}

fn object_names() -> [(&'static str, Object); 2] {
    [("f", Object::LetterF), ("cube", Object::Cube)]
}

pub fn write_transforms(s: &TransformsSetup, out: &mut Out) {
    let l = &s.lesson;
    let steps: Vec<String> = l.steps.iter().map(step_text).collect();
    out.push(("steps", steps.join("*")));
    out.push(("object", name_of(&l.object, &object_names()).to_owned()));
    out.push(("point", numbers(&l.point)));
    out.push(("vector", numbers(&l.vector)));
    out.push(("p", numbers(&l.p)));
    out.push(("q", numbers(&l.q)));
    out.push(("alpha", number(l.alpha)));
    out.push(("u", numbers(&l.u)));
    out.push(("v", numbers(&l.v)));
    if l.compare_reversed {
        out.push(("reversed", flag(true).to_owned()));
    }
    if s.camera != super::v1::transforms().camera {
        let c = &s.camera;
        out.push(("view", numbers(&[c.yaw_deg, c.pitch_deg, c.zoom])));
    }
}

pub fn read_transforms(f: &mut Fields, s: &mut TransformsSetup) {
    let l = &mut s.lesson;
    f.read("steps", &mut l.steps, parse_steps);
    f.read("object", &mut l.object, |t| parse_name(t, &object_names()));
    f.read("point", &mut l.point, parse_numbers);
    f.read("vector", &mut l.vector, parse_numbers);
    f.read("p", &mut l.p, parse_numbers);
    f.read("q", &mut l.q, parse_numbers);
    f.read("alpha", &mut l.alpha, parse_number);
    f.read("u", &mut l.u, parse_numbers);
    f.read("v", &mut l.v, parse_numbers);
    f.read("reversed", &mut l.compare_reversed, parse_flag);
    f.read("view", &mut s.camera, |t| {
        let [yaw_deg, pitch_deg, zoom] = parse_numbers(t)?;
        let camera = Camera {
            yaw_deg,
            pitch_deg,
            zoom,
        };
        camera.check().map(|()| camera)
    });
}

pub fn write_viewing(l: &ViewingLesson, out: &mut Out) {
    out.push(("d", number(l.d)));
    out.push(("pick", l.picked.to_string()));
    out.push(("p", numbers(&l.figure_point)));
    out.push(("yaw", number(l.yaw_deg)));
    out.push(("pitch", number(l.pitch_deg)));
    out.push(("z", number(l.scene_z)));
}

pub fn read_viewing(f: &mut Fields, l: &mut ViewingLesson) {
    f.read("d", &mut l.d, |t| {
        let d = parse_number(t)?;
        if d > 0.0 {
            Ok(d)
        } else {
            Err(format!(
                "d must be greater than 0 (the eye is at z = −d), not {d}"
            ))
        }
    });
    let vertices = scene_vertices(l).len();
    f.read("pick", &mut l.picked, |t| {
        let i = parse_u64(t)?;
        usize::try_from(i)
            .ok()
            .filter(|&i| i < vertices)
            .ok_or_else(|| format!("{i} is not a vertex (0 to {})", vertices - 1))
    });
    f.read("p", &mut l.figure_point, parse_numbers);
    f.read("yaw", &mut l.yaw_deg, parse_number);
    f.read("pitch", &mut l.pitch_deg, parse_number);
    f.read("z", &mut l.scene_z, parse_number);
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

pub fn write_achromatic(l: &AchromaticLesson, out: &mut Out) {
    out.push(("i0", number(l.i0)));
    out.push(("k", l.k.to_string()));
    out.push(("gamma", number(l.gamma)));
    out.push(("K", number(l.k_crt)));
    out.push(("n", l.n.to_string()));
    out.push(("method", name_of(&l.method, &method_names()).to_owned()));
    out.push(("picture", picture_text(&l.source)));
}

pub fn read_achromatic(f: &mut Fields, l: &mut AchromaticLesson) {
    let base = l.clone();
    let count = |t: &str| {
        t.parse::<u32>()
            .map_err(|_| format!("'{t}' is not a whole number"))
    };
    f.read("i0", &mut l.i0, parse_number);
    f.read("k", &mut l.k, count);
    if let Err(why) = Levels::try_new(l.i0, l.k) {
        f.refuse("i0 and k", &why.to_string());
        (l.i0, l.k) = (base.i0, base.k);
    }
    f.read("gamma", &mut l.gamma, parse_number);
    f.read("K", &mut l.k_crt, parse_number);
    if let Err(why) = check_crt(l.k_crt, l.gamma) {
        f.refuse("gamma and K", &why.to_string());
        (l.gamma, l.k_crt) = (base.gamma, base.k_crt);
    }
    f.read("n", &mut l.n, |t| {
        let n = count(t)?;
        check_n(n).map(|()| n).map_err(|e| e.to_string())
    });
    f.read("method", &mut l.method, |t| parse_name(t, &method_names()));
    f.read("picture", &mut l.source, parse_picture);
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

pub fn write_colour(l: &ColourLesson, out: &mut Out) {
    out.push(("light", name_of(&l.source, &light_names()).to_owned()));
    out.push(("nm", number(l.wavelength_nm)));
    out.push(("kelvin", number(l.kelvin)));
    out.push(("step", l.step_nm.to_string()));
    out.push(("rule", l.rule.name().to_owned()));
    if l.drawn != super::v1::colour().drawn {
        out.push(("drawn", numbers(&l.drawn)));
    }
    if let Some(xy) = l.picked_xy {
        out.push(("xy", numbers(&xy)));
    }
}

pub fn read_colour(f: &mut Fields, l: &mut ColourLesson) {
    f.read("light", &mut l.source, |t| parse_name(t, &light_names()));
    f.read("nm", &mut l.wavelength_nm, |t| {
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
    });
    f.read("kelvin", &mut l.kelvin, |t| {
        let k = parse_number(t)?;
        if k > 0.0 {
            Ok(k)
        } else {
            Err(format!("a temperature must be above 0 K, not {k}"))
        }
    });
    f.read("step", &mut l.step_nm, |t| {
        t.parse::<u32>()
            .ok()
            .filter(|step| STEPS_NM.contains(step))
            .ok_or_else(|| format!("'{t}' is not one of {STEPS_NM:?} nm"))
    });
    f.read("rule", &mut l.rule, |t| parse_name(t, &rule_names()));
    f.read("drawn", &mut l.drawn, |t| {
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
    });
    f.read("xy", &mut l.picked_xy, |t| parse_numbers(t).map(Some));
}

pub fn write_accuracy(topic: Topic, out: &mut Out) {
    out.push(("topic", topic.name().to_owned()));
}

pub fn read_accuracy(f: &mut Fields, topic: &mut Topic) {
    let names: Vec<(&str, Topic)> = Topic::ALL.into_iter().map(|t| (t.name(), t)).collect();
    f.read("topic", topic, |t| parse_name(t, &names));
}

pub fn write_scene(scene: &crate::scene::Scene, out: &mut Out) {
    out.push(("scene", super::scene::write(scene)));
}

pub fn read_scene(f: &mut Fields, scene: &mut crate::scene::Scene) {
    f.read("scene", scene, super::scene::read);
}

/// The scene, then what differs from v1's setup: the profile's scanline, the normals overlay,
/// what the traced triangle interpolates and its step.
pub fn write_shading(l: &ShadingLesson, out: &mut Out) {
    write_scene(&l.scene, out);
    let fresh = super::v1::shading();
    if l.scanline != fresh.scanline {
        out.push(("scanline", number(l.scanline)));
    }
    if l.show_normals {
        out.push(("normals", flag(true).to_owned()));
    }
    if l.trace_normals {
        out.push(("trace", "normals".to_owned()));
    }
    if l.stepper.position > 0 {
        out.push(("step", l.stepper.position.to_string()));
    }
}

pub fn read_shading(f: &mut Fields, l: &mut ShadingLesson) {
    read_scene(f, &mut l.scene);
    f.read("scanline", &mut l.scanline, |t| {
        let y = parse_number(t)?;
        crate::lessons::within("the scanline", y, 0.0..=1.0).map(|()| y)
    });
    f.read("normals", &mut l.show_normals, parse_flag);
    f.read("trace", &mut l.trace_normals, |t| {
        parse_name(t, &[("intensities", false), ("normals", true)])
    });
    let len = l.trace().len();
    f.read("step", &mut l.stepper.position, |t| parse_step(t, len));
}
