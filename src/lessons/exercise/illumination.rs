//! The Illumination exercise (notes §5.3–5.4): one light's terms at one point under the notes'
//! technique #7, `I_λ = I_aλ k_a O_dλ + f·I_pλ [k_d O_dλ (N·L) + k_s O_sλ (R·V)^n]` with
//! `f = 1/(k_c + k_l·d + k_q·d²)`: the ambient term, the attenuation, the diffuse and the
//! specular term (before `f`) in one dealt channel, and which channels of the sum exceed 1.
//!
//! The point is in eye space in front of the eye with the surface facing it, `N = (0, 0, 1)`,
//! the viewer local (`V` from the point to the eye at the origin); the light is positional,
//! above the surface. Every coefficient and colour is dealt in tenths, positions as integers;
//! the truth is the renderer's own [`Shader`], the explanation the lesson's
//! [`lighting_at_point`]. Level 1 keeps colours at most 1 and `n ≤ 10`; level 2 lets the
//! light's colour reach 2, so channels overflow; level 3 has exponents up to 100 and a light
//! up to 20 units away.

use glam::DVec3;

use super::{Case, Expected, Level, Question, pick};
use crate::lessons::explain::lighting::{PointLighting, lighting_at_point};
use crate::num;
use crate::random::SplitMix64;
use crate::scene::{Material, Overflow, SpecularModel, Technique};
use crate::shade::lighting::{EyeLight, Shader, Terms};

/// Terms and the attenuation are accepted to this distance.
const TOLERANCE: f64 = 0.001;

/// The channels' names, in order.
const CHANNELS: [&str; 3] = ["R", "G", "B"];

/// Deals a material, a light and a point, and asks for one light's terms and the overflow.
pub(super) fn deal(rng: &mut SplitMix64, level: Level) -> Case {
    let mut tenths = |lo: i64, hi: i64| pick(rng, lo, hi) as f64 / 10.0;
    let (light_top, far, n_top) = match level {
        Level::First => (10, 4, 10),
        Level::Any => (20, 6, 20),
        Level::Large => (20, 20, 100),
    };
    let i_p = DVec3::new(
        tenths(5, light_top),
        tenths(5, light_top),
        tenths(5, light_top),
    );
    let m_a = DVec3::new(tenths(0, 3), tenths(0, 3), tenths(0, 3));
    let o_d = [tenths(1, 10), tenths(1, 10), tenths(1, 10), 1.0];
    let o_s = [tenths(1, 10), tenths(1, 10), tenths(1, 10), 1.0];
    let (k_a, k_d, k_s) = (tenths(1, 10), tenths(1, 10), tenths(1, 10));
    let k_l = tenths(0, 5);
    let shininess = pick(rng, 1, n_top) as f64;
    let depth = pick(rng, 2, 6);
    let point = DVec3::new(
        pick(rng, -3, 3) as f64,
        pick(rng, -3, 3) as f64,
        -depth as f64,
    );
    let light_at = DVec3::new(
        pick(rng, -far, far) as f64,
        pick(rng, -far, far) as f64,
        (pick(rng, 1, far) - depth) as f64,
    );
    let channel = rng.below(3) as usize;

    let material = Material {
        diffuse: o_d,
        specular: o_s,
        shininess,
        k_a,
        k_d,
        k_s,
        ..Material::default()
    };
    let light = EyeLight {
        index: 0,
        positional: true,
        position: light_at,
        ambient: DVec3::ZERO,
        diffuse: i_p,
        specular: i_p,
        k: [1.0, k_l, 0.0],
        spot_direction: DVec3::ZERO,
        spot_exponent: 0.0,
        spot_cutoff_deg: 180.0,
    };
    let lights = [light];
    let technique = Technique::T7;
    let shader = Shader::new(
        technique,
        &material,
        m_a,
        &lights,
        &[Terms::ALL],
        &[true],
        SpecularModel::Phong,
        true,
    );
    let normal = DVec3::Z;
    let breakdown = shader.breakdown(point, normal, Overflow::Clamp);
    let explanation = lighting_at_point(&PointLighting {
        technique,
        specular_model: SpecularModel::Phong,
        clamp_attenuation: false,
        material: &material,
        global_ambient: m_a,
        lights: &lights,
        breakdown: &breakdown,
        interpolated: false,
    });
    let terms = &breakdown.per_light[0];
    // Indexed by the overflowing channels as bits: R = 1, G = 2, B = 4.
    let subsets = ["none", "R", "G", "RG", "B", "RB", "GB", "RGB"];
    let over = (0..3)
        .filter(|&i| breakdown.sum_before_clamp[i] > 1.0)
        .fold(0, |mask, i| mask | 1 << i);
    let c = CHANNELS[channel];
    let number = |value: f64| Expected::Number {
        value,
        tolerance: TOLERANCE,
    };
    let rgb = |v: DVec3| {
        format!(
            "({}, {}, {})",
            num::exact(v.x),
            num::exact(v.y),
            num::exact(v.z)
        )
    };
    let rgba = |v: [f64; 4]| rgb(DVec3::new(v[0], v[1], v[2]));
    let question = |prompt: String, expected| Question {
        prompt,
        expected,
        explanation: explanation.clone(),
        next_pixel: None,
    };
    Case {
        setup: vec![
            format!(
                "Technique #7 at the point P = {} with N = (0, 0, 1), the eye at the origin \
                 (V from P to the eye).",
                rgb(point)
            ),
            format!(
                "One positional light at {}, I_p = {}, f = 1/(1 + {}·d); ambient I_a = {}.",
                rgb(light_at),
                rgb(i_p),
                num::exact(k_l),
                rgb(m_a)
            ),
            format!(
                "Material: k_a = {}, k_d = {}, k_s = {}, n = {}, O_d = {}, O_s = {}.",
                num::exact(k_a),
                num::exact(k_d),
                num::exact(k_s),
                num::exact(shininess),
                rgba(o_d),
                rgba(o_s)
            ),
        ],
        questions: vec![
            question(
                format!("The ambient term I_a k_a O_d in {c}"),
                number(breakdown.global_ambient[channel]),
            ),
            question(
                "The light's attenuation f".to_owned(),
                number(terms.attenuation),
            ),
            question(
                format!("The diffuse term I_p k_d O_d (N·L) in {c}, before f"),
                number(terms.diffuse[channel]),
            ),
            question(
                format!("The specular term I_p k_s O_s (R·V)^n in {c}, before f"),
                number(terms.specular[channel]),
            ),
            question(
                "Which channels of the sum exceed 1".to_owned(),
                Expected::Choice {
                    options: subsets.map(str::to_owned).to_vec(),
                    right: over,
                },
            ),
        ],
    }
}
