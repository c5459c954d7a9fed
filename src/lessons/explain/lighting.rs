//! The explanation of the lighting at one point (notes §5.3–5.4): the technique's formula, the
//! attenuation of each positional light, and the formula with the point's numbers substituted,
//! one line per colour channel for the colour techniques, ending in the sum before the
//! overflow rule.
//!
//! The shown numbers must evaluate to the shown result. Inputs are printed to six decimals
//! (trailing zeros dropped), and the base of the specular power `x^n` to `6 + log₁₀ n`
//! decimals, because the power multiplies the base's rounding error by about `n`: at `n = 40`
//! a base rounded to three decimals moved the result by a hundredth.

use glam::DVec3;

use super::{Explanation, LineKind};
use crate::scene::{Material, SpecularModel, Technique};
use crate::shade::lighting::{Breakdown, EyeLight, LightTerms, luminance, technique_attenuates};

/// Everything the lighting at one point depends on, as the renderer evaluated it.
#[derive(Clone, Copy, Debug)]
pub struct PointLighting<'a> {
    /// The formula.
    pub technique: Technique,
    /// `(R·V)` or `(N·H)`, as the renderer used it (resolved for the technique).
    pub specular_model: SpecularModel,
    /// Whether the notes' attenuation is clamped to 1 (Foley's `min(·, 1)`).
    pub clamp_attenuation: bool,
    /// The material of the object at the point.
    pub material: &'a Material,
    /// `M_a`, the notes' `I_a`.
    pub global_ambient: DVec3,
    /// The lights (their colours and coefficients; positions are not used), found by
    /// [`LightTerms::index`].
    pub lights: &'a [EyeLight],
    /// The point's colour by term.
    pub breakdown: &'a Breakdown,
    /// Whether the breakdown was interpolated from vertices (Gouraud shading), where the
    /// products hold only approximately.
    pub interpolated: bool,
}

/// The explanation of the lighting at one point.
pub fn lighting_at_point(p: &PointLighting) -> Explanation {
    let t = p.technique;
    let mut e = Explanation::new(format!("{} at the point", t.label()));
    e.push(LineKind::Formula, t.formula(p.specular_model));
    let attenuates = technique_attenuates(t);
    let clamps = p.clamp_attenuation && attenuates && t != Technique::OpenGl;
    if attenuates {
        e.push(
            LineKind::Formula,
            if clamps {
                "f = min(1/(k_c + k_l·d + k_q·d²), 1): Foley's clamp, so a light never brightens"
            } else {
                "f = 1/(k_c + k_l·d + k_q·d²) for a positional light, 1 for a directional one"
            },
        );
    }
    let light_of = |terms: &LightTerms| p.lights.iter().find(|l| l.index == terms.index);
    for terms in &p.breakdown.per_light {
        if let (true, Some(light), Some(d)) = (attenuates, light_of(terms), terms.geometry.distance)
        {
            e.push(
                LineKind::Substituted,
                attenuation_line(terms.index, light.k, d, terms.attenuation, clamps),
            );
        }
    }
    if p.interpolated {
        e.push(
            LineKind::Note,
            "Gouraud shading: every number is interpolated from the triangle's vertices, so the \
             products below hold only approximately.",
        );
    }
    e.push(LineKind::Substituted, substituted(p));
    let (after, sum) = (p.breakdown.after, p.breakdown.sum_before_clamp);
    if p.breakdown.overflowed {
        e.push(
            LineKind::Verdict,
            format!(
                "A component exceeds 1: ({}, {}, {}) is shown as ({}, {}, {}) by the overflow rule.",
                result(sum.x),
                result(sum.y),
                result(sum.z),
                result(after.x),
                result(after.y),
                result(after.z)
            ),
        );
    }
    e
}

/// `f_i = 1/(k_c + k_l·d + k_q·d²)` with the numbers, or the app's definition where the
/// denominator is 0.
fn attenuation_line(
    index: usize,
    [k_c, k_l, k_q]: [f64; 3],
    d: f64,
    f: f64,
    clamps: bool,
) -> String {
    let quotient = format!(
        "1/({} + {}·{} + {}·{}²)",
        num(k_c),
        num(k_l),
        num(d),
        num(k_q),
        num(d)
    );
    let denominator = k_c + k_l * d + k_q * d * d;
    if denominator == 0.0 || !d.is_finite() {
        return format!("f_{index} = {quotient} is not a number: the app takes f = 1");
    }
    if clamps {
        format!("f_{index} = min({quotient}, 1) = {}", result(f))
    } else {
        format!("f_{index} = {quotient} = {}", result(f))
    }
}

/// The formula with the numbers substituted, one line per channel for the colour techniques.
fn substituted(p: &PointLighting) -> String {
    let m = p.material;
    let m_a = p.global_ambient;
    let sum = p.breakdown.sum_before_clamp;
    let light_of = |terms: &LightTerms| {
        p.lights
            .iter()
            .find(|l| l.index == terms.index)
            .map_or((DVec3::ZERO, DVec3::ZERO, DVec3::ZERO), |l| {
                (l.ambient, l.diffuse, l.specular)
            })
    };
    match p.technique {
        Technique::T1 => format!("I = k_i = {} = {}", num(m.k_i), result(sum.x)),
        Technique::T2 => format!(
            "I = I_a k_a = {}·{} = {}",
            num(luminance(m_a)),
            num(m.k_a),
            result(sum.x)
        ),
        Technique::T3 | Technique::T4 => {
            let mut text = format!("I = {}·{}", num(luminance(m_a)), num(m.k_a));
            for terms in &p.breakdown.per_light {
                let f = if p.technique == Technique::T4 {
                    format!("{}·", num(terms.attenuation))
                } else {
                    String::new()
                };
                text += &format!(
                    " + {f}{}·{}·max({}, 0)",
                    num(luminance(light_of(terms).1)),
                    num(m.k_d),
                    num(terms.geometry.n_dot_l)
                );
            }
            text + &format!(" = {}", result(sum.x))
        }
        Technique::T5 | Technique::T6 | Technique::T7 | Technique::OpenGl => {
            let mut lines = Vec::new();
            for (channel, name) in ["r", "g", "b"].iter().enumerate() {
                let mut text = if p.technique == Technique::OpenGl {
                    format!(
                        "V_{name} = {} + {}·{}",
                        num(m.emission[channel]),
                        num(m_a[channel]),
                        num(m.ambient[channel])
                    )
                } else {
                    format!(
                        "I_{name} = {}·{}·{}",
                        num(m_a[channel]),
                        num(m.k_a),
                        num(m.diffuse[channel])
                    )
                };
                for terms in &p.breakdown.per_light {
                    let (ambient, diffuse, specular) = light_of(terms);
                    text += &light_term(p, terms, channel, ambient, diffuse, specular);
                }
                text += &format!(" = {}", result(sum[channel]));
                lines.push(text);
            }
            lines.join("\n")
        }
    }
}

/// One light's share of channel `channel`, after a plus sign.
fn light_term(
    p: &PointLighting,
    terms: &LightTerms,
    channel: usize,
    ambient: DVec3,
    diffuse: DVec3,
    specular: DVec3,
) -> String {
    let m = p.material;
    let g = &terms.geometry;
    let ndl = format!("max({}, 0)", num(g.n_dot_l));
    // f_i = 0 where N·L ≤ 0: no highlight from a light behind the surface.
    let spec = format!(
        "{}{}^{}",
        if g.n_dot_l > 0.0 { "" } else { "0·" },
        power_base(g.specular_dot, m.shininess),
        num(m.shininess)
    );
    let f = num(terms.attenuation);
    match p.technique {
        Technique::T5 => format!(
            " + {f}·{}·{}·{}·{ndl}",
            num(diffuse[channel]),
            num(m.k_d),
            num(m.diffuse[channel])
        ),
        Technique::T6 | Technique::T7 => {
            let o_s = if p.technique == Technique::T7 {
                format!("·{}", num(m.specular[channel]))
            } else {
                String::new()
            };
            format!(
                " + {f}·{}·({}·{}·{ndl} + {}{o_s}·{spec})",
                num(diffuse[channel]),
                num(m.k_d),
                num(m.diffuse[channel]),
                num(m.k_s)
            )
        }
        _ => format!(
            " + {f}·{}·[{}·{} + {ndl}·{}·{} + {spec}·{}·{}]",
            num(terms.spot),
            num(ambient[channel]),
            num(m.ambient[channel]),
            num(diffuse[channel]),
            num(m.diffuse[channel]),
            num(specular[channel]),
            num(m.specular[channel])
        ),
    }
}

/// An input of a substituted formula: six decimals, trailing zeros dropped.
pub fn num(x: f64) -> String {
    crate::num::fixed(x, 6)
}

/// The base `x` of a power `x^n`, with `6 + ⌈log₁₀ n⌉` decimals (at most 15): `x^n` moves by
/// about `n·x^(n−1)` per unit of `x`, so each factor of ten in `n` costs a digit.
pub fn power_base(x: f64, n: f64) -> String {
    let extra = if n > 1.0 {
        n.log10().ceil() as usize
    } else {
        0
    };
    crate::num::fixed(x, 6 + extra)
}

/// A result: three decimals, kept (the last digit says the precision).
pub fn result(x: f64) -> String {
    crate::num::kept(x, 3)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_keep_the_digits_the_result_needs() {
        assert_eq!(num(0.3), "0.3");
        assert_eq!(num(-0.0), "0");
        assert_eq!(num(std::f64::consts::FRAC_1_SQRT_2), "0.707107");
        assert_eq!(power_base(0.987_654_321_9, 40.0), "0.98765432");
        assert_eq!(result(0.5), "0.500");
        assert_eq!(result(-0.000_1), "0.000");
    }
}
