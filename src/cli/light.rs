//! `rasterlab light CASE.json`: OpenGL 1.x fixed-function lighting (OpenGL 2.1 §2.14.1) of a
//! list of vertices, with OpenGL's parameter names, in eye space (the eye at the origin looking
//! down −z).
//!
//! Missing fields take OpenGL's defaults: light model ambient (0.2, 0.2, 0.2, 1), infinite
//! viewer; material ambient (0.2, 0.2, 0.2, 1), diffuse (0.8, 0.8, 0.8, 1), specular and
//! emission (0, 0, 0, 1), shininess 0; lights at (0, 0, 1, 0) (directional, from +z), ambient
//! (0, 0, 0, 1), diffuse and specular (1, 1, 1, 1) for light 0 and (0, 0, 0, 1) for the others,
//! attenuation (1, 0, 0), spot direction (0, 0, −1), exponent 0, cutoff 180. Normals are
//! normalized (as with `GL_NORMALIZE`). Colours are clamped to 0–1 as OpenGL does, and the
//! alpha is the material's diffuse alpha.

use std::io::Write;
use std::path::PathBuf;

use glam::DVec3;
use serde::Deserialize;

use super::{Failure, Format};
use crate::lessons::explain::Explanation;
use crate::lessons::explain::lighting::{PointLighting, lighting_at_point};
use crate::scene::{MAX_EXPONENT, MAX_LIGHTS, Material, Overflow, SpecularModel, Technique};
use crate::shade::lighting::{EyeLight, Shader, TermCounts, apply_overflow, rgb};

/// The command's arguments.
#[derive(Debug, clap::Args)]
pub struct LightArgs {
    /// The case file (JSON; see the command's documentation), or - for standard input.
    pub case: PathBuf,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Json)]
    pub format: Format,
    /// Print each vertex's explanation (the OpenGL equation with its numbers) instead.
    #[arg(long, conflicts_with = "format")]
    pub explain: bool,
}

#[derive(Debug, Default, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct Case {
    light_model: LightModel,
    material: GlMaterial,
    lights: Vec<GlLight>,
    specular_model: Option<String>,
    vertices: Vec<Vertex>,
}

#[derive(Debug, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct LightModel {
    ambient: [f64; 4],
    local_viewer: bool,
}

impl Default for LightModel {
    fn default() -> Self {
        LightModel {
            ambient: [0.2, 0.2, 0.2, 1.0],
            local_viewer: false,
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct GlMaterial {
    emission: [f64; 4],
    ambient: [f64; 4],
    diffuse: [f64; 4],
    specular: [f64; 4],
    shininess: f64,
}

impl Default for GlMaterial {
    fn default() -> Self {
        let m = Material::default();
        GlMaterial {
            emission: m.emission,
            ambient: m.ambient,
            diffuse: m.diffuse,
            specular: m.specular,
            shininess: m.shininess,
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct GlLight {
    position: [f64; 4],
    ambient: [f64; 4],
    diffuse: Option<[f64; 4]>,
    specular: Option<[f64; 4]>,
    constant_attenuation: f64,
    linear_attenuation: f64,
    quadratic_attenuation: f64,
    spot_direction: [f64; 3],
    spot_exponent: f64,
    spot_cutoff: f64,
}

impl Default for GlLight {
    fn default() -> Self {
        GlLight {
            position: [0.0, 0.0, 1.0, 0.0],
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: None,
            specular: None,
            constant_attenuation: 1.0,
            linear_attenuation: 0.0,
            quadratic_attenuation: 0.0,
            spot_direction: [0.0, 0.0, -1.0],
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Vertex {
    position: [f64; 3],
    #[serde(default = "default_normal")]
    normal: [f64; 3],
}

fn default_normal() -> [f64; 3] {
    [0.0, 0.0, 1.0]
}

/// A parsed case: the shader OpenGL would use, what it was built from, and the vertices.
struct Lit {
    shader: Shader,
    material: Material,
    m_a: DVec3,
    lights: Vec<EyeLight>,
    /// `(position, unit normal)`, eye space.
    vertices: Vec<(DVec3, DVec3)>,
}

/// The lit, clamped RGBA colour of each vertex of the JSON case `text`.
pub fn light_case(text: &str) -> Result<Vec<[f64; 4]>, crate::Error> {
    let lit = parse_case(text)?;
    let alpha = lit.material.diffuse[3].clamp(0.0, 1.0);
    let mut counts = TermCounts::default();
    Ok(lit
        .vertices
        .iter()
        .map(|&(p, n)| {
            let c = lit.shader.shade(p, n, &mut counts);
            let (c, _) = apply_overflow(c, Overflow::Clamp);
            [c.x, c.y, c.z, alpha]
        })
        .collect())
}

/// The explanation of each vertex's colour in the JSON case `text`: the OpenGL equation with
/// the vertex's numbers substituted, as the Illumination lesson shows a clicked point.
pub fn explain_case(text: &str) -> Result<Vec<Explanation>, crate::Error> {
    let lit = parse_case(text)?;
    Ok(lit
        .vertices
        .iter()
        .enumerate()
        .map(|(i, &(p, n))| {
            let breakdown = lit.shader.breakdown(p, n, Overflow::Clamp);
            let mut e = lighting_at_point(&PointLighting {
                technique: Technique::OpenGl,
                specular_model: lit.shader.specular_model,
                clamp_attenuation: false,
                material: &lit.material,
                global_ambient: lit.m_a,
                lights: &lit.lights,
                breakdown: &breakdown,
                interpolated: false,
            });
            e.title = format!("vertex {i}: {}", e.title);
            e
        })
        .collect())
}

fn parse_case(text: &str) -> Result<Lit, crate::Error> {
    let bad = |m: String| crate::Error::Input(m);
    // serde reads a struct from a JSON array too (fields in order), so `[]` would be a case
    // with every default; the documented form is an object.
    if !text.trim_start().starts_with('{') {
        return Err(bad(
            "the case file must be a JSON object ({\"lights\": [...], \"vertices\": [...]}) \
             at the top level"
                .into(),
        ));
    }
    let case: Case = serde_json::from_str(text).map_err(|e| {
        bad(format!(
            "the case file, line {}, column {}: {e}",
            e.line(),
            e.column()
        ))
    })?;
    let model = match case.specular_model.as_deref() {
        None | Some("blinn-phong") => SpecularModel::BlinnPhong,
        Some("phong") => SpecularModel::Phong,
        Some(other) => {
            return Err(bad(format!(
                "unknown specular_model '{other}' (expected blinn-phong or phong)"
            )));
        }
    };
    if case.lights.len() > MAX_LIGHTS {
        return Err(bad(format!(
            "the case has {} lights; at most {MAX_LIGHTS} are allowed",
            case.lights.len()
        )));
    }
    let m = &case.material;
    let material = Material {
        emission: m.emission,
        ambient: m.ambient,
        diffuse: m.diffuse,
        specular: m.specular,
        shininess: m.shininess,
        ..Material::default()
    };
    let mut numbers: Vec<f64> = [
        m.emission,
        m.ambient,
        m.diffuse,
        m.specular,
        case.light_model.ambient,
    ]
    .concat();
    numbers.push(m.shininess);
    if !(0.0..=MAX_EXPONENT).contains(&m.shininess) {
        return Err(bad(format!(
            "shininess {} must be 0 to {MAX_EXPONENT}",
            m.shininess
        )));
    }
    let mut lights = Vec::new();
    for (i, l) in case.lights.iter().enumerate() {
        let white_if_first = if i == 0 {
            [1.0; 4]
        } else {
            [0.0, 0.0, 0.0, 1.0]
        };
        let diffuse = l.diffuse.unwrap_or(white_if_first);
        let specular = l.specular.unwrap_or(white_if_first);
        numbers.extend(
            l.position
                .iter()
                .chain(&l.ambient)
                .chain(&diffuse)
                .chain(&specular),
        );
        numbers.extend(&l.spot_direction);
        let k = [
            l.constant_attenuation,
            l.linear_attenuation,
            l.quadratic_attenuation,
        ];
        if k.iter().any(|k| k.is_nan() || *k < 0.0) {
            return Err(bad(format!(
                "light {i}: attenuation coefficients must be ≥ 0"
            )));
        }
        let cutoff_ok = l.spot_cutoff == 180.0 || (0.0..=90.0).contains(&l.spot_cutoff);
        if !cutoff_ok {
            return Err(bad(format!(
                "light {i}: spot_cutoff {} must be 0–90 or 180",
                l.spot_cutoff
            )));
        }
        if !(0.0..=MAX_EXPONENT).contains(&l.spot_exponent) {
            return Err(bad(format!(
                "light {i}: spot_exponent must be 0 to {MAX_EXPONENT}"
            )));
        }
        let [x, y, z, w] = l.position;
        let positional = w != 0.0;
        let position = if positional {
            DVec3::new(x, y, z) / w
        } else {
            DVec3::new(x, y, z).normalize_or_zero()
        };
        lights.push(EyeLight {
            index: i,
            positional,
            position,
            ambient: rgb(l.ambient),
            diffuse: rgb(diffuse),
            specular: rgb(specular),
            k,
            spot_direction: DVec3::from(l.spot_direction).normalize_or_zero(),
            spot_exponent: l.spot_exponent,
            spot_cutoff_deg: l.spot_cutoff,
        });
    }
    for v in &case.vertices {
        numbers.extend(v.position.iter().chain(&v.normal));
    }
    if numbers.iter().any(|x| !x.is_finite()) {
        return Err(bad("every number in the case must be finite".into()));
    }
    let m_a = rgb(case.light_model.ambient);
    let shader = Shader::opengl(
        &material,
        m_a,
        &lights,
        model,
        case.light_model.local_viewer,
    );
    let vertices = case
        .vertices
        .iter()
        .map(|v| {
            (
                DVec3::from(v.position),
                DVec3::from(v.normal).normalize_or_zero(),
            )
        })
        .collect();
    Ok(Lit {
        shader,
        material,
        m_a,
        lights,
        vertices,
    })
}

/// Runs `rasterlab light`.
pub fn run(args: LightArgs, out: &mut impl Write) -> Result<(), Failure> {
    let text = if args.case.as_os_str() == "-" {
        crate::input::text_from(std::io::stdin(), crate::input::MAX_TEXT_BYTES)
            .map_err(|e| Failure::Input(format!("cannot read standard input: {e}")))?
    } else {
        crate::input::read_text(&args.case).map_err(|e| Failure::Input(e.to_string()))?
    };
    let located = |e: crate::Error| match args.case.as_os_str() == "-" {
        true => Failure::from(e),
        false => Failure::Input(format!("{}: {e}", args.case.display())),
    };
    if args.explain {
        for e in explain_case(&text).map_err(located)? {
            write!(out, "{e}")?;
        }
        return Ok(());
    }
    let colors = light_case(&text).map_err(located)?;
    match args.format {
        Format::Json => {
            let json = serde_json::json!({ "colors": colors });
            writeln!(out, "{json}")?;
        }
        Format::Csv => {
            writeln!(out, "vertex,r,g,b,a")?;
            for (i, [r, g, b, a]) in colors.iter().enumerate() {
                writeln!(out, "{i},{r},{g},{b},{a}")?;
            }
        }
        Format::Table => {
            writeln!(
                out,
                "{:>6}  {:>9} {:>9} {:>9} {:>9}",
                "vertex", "r", "g", "b", "a"
            )?;
            for (i, [r, g, b, a]) in colors.iter().enumerate() {
                writeln!(out, "{i:>6}  {r:>9.6} {g:>9.6} {b:>9.6} {a:>9.6}")?;
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_opengl_s() {
        // Light 0 from +z on a +z normal: 0.2·0.2 + 0.8·1 (no specular: O_s = 0).
        let colors = light_case(r#"{"lights":[{}],"vertices":[{"position":[0,0,-1]}]}"#).unwrap();
        let expected = 0.04 + 0.8;
        for c in &colors[0][..3] {
            assert!((c - expected).abs() < 1e-12);
        }
        assert_eq!(colors[0][3], 1.0);
        // Light 1 defaults to black diffuse and specular.
        let colors = light_case(
            r#"{"lights":[{"diffuse":[0,0,0,1]},{}],"vertices":[{"position":[0,0,0]}]}"#,
        )
        .unwrap();
        assert!((colors[0][0] - 0.04).abs() < 1e-12);
    }

    #[test]
    fn a_far_positional_light_is_not_taken_for_a_light_at_the_point() {
        // w = 1e-300 puts the light at (1e300, 1e300, 1e300): L = (1, 1, 1)/√3, d overflows to ∞
        // and k = (1, 0, 0) leaves the attenuation 1/k_c = 1. OpenGL defaults: a_global·O_a =
        // 0.2·0.2, I_d·O_d = 1·0.8, no specular (O_s = 0).
        let colors = light_case(
            r#"{"lights":[{"position":[1,1,1,1e-300]}],
                "vertices":[{"position":[0,0,0],"normal":[0,1,0]}]}"#,
        )
        .unwrap();
        let expected = 0.04 + 0.8 / 3.0_f64.sqrt();
        for c in &colors[0][..3] {
            assert!((c - expected).abs() < 1e-12, "{c} vs {expected}");
        }
        // position − p overflows to (−∞, 0, 1): the light is far along −x, so a +z normal gets
        // no diffuse and a −x normal all of it.
        let colors = light_case(
            r#"{"lights":[{"position":[-1e308,0,0,1]}],
                "vertices":[{"position":[1e308,0,-1]},
                            {"position":[1e308,0,-1],"normal":[-1,0,0]}]}"#,
        )
        .unwrap();
        assert!((colors[0][0] - 0.04).abs() < 1e-12, "{:?}", colors[0]);
        assert!((colors[1][0] - 0.84).abs() < 1e-12, "{:?}", colors[1]);
        // With k_l > 0 the infinitely far light is attenuated to nothing.
        let colors = light_case(
            r#"{"lights":[{"position":[1,1,1,1e-300],"linear_attenuation":1}],
                "vertices":[{"position":[0,0,0],"normal":[0,1,0]}]}"#,
        )
        .unwrap();
        assert!((colors[0][0] - 0.04).abs() < 1e-12, "{:?}", colors[0]);
    }

    #[test]
    fn a_top_level_array_is_refused() {
        for text in [
            "[]",
            "  [{}, {}]",
            "[{\"ambient\": [0.2, 0.2, 0.2, 1]}]",
            "3",
            "",
        ] {
            let err = light_case(text).unwrap_err().to_string();
            assert!(err.contains("JSON object"), "{text}: {err}");
        }
        assert!(light_case(" \n{}").unwrap().is_empty());
    }

    #[test]
    fn bad_cases_are_refused_with_a_reason() {
        let cases = [
            (r#"{"vertices": [}"#, "line 1"),
            (r#"{"specular_model": "cook"}"#, "cook"),
            (r#"{"lights":[{"spot_cutoff": 100}]}"#, "spot_cutoff"),
            (r#"{"lights":[{"linear_attenuation": -1}]}"#, "attenuation"),
            (r#"{"lightz": []}"#, "lightz"),
        ];
        for (text, needle) in cases {
            let err = light_case(text).unwrap_err().to_string();
            assert!(err.contains(needle), "{text}: {err}");
        }
    }
}
