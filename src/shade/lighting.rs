//! The lighting models of notes §5.3–5.4: techniques #1–#7 and OpenGL 1.x fixed-function
//! lighting (OpenGL 2.1 specification, §2.14.1), evaluated in linear light, per colour channel,
//! in eye space (the eye at the origin looking down −z).
//!
//! Every technique is one instance of the OpenGL form
//!
//! ```text
//! c = e + g + Σ_i att_i · spot_i · (a_i + d_i · max(N·L_i, 0) + f_i · s_i · dot_i^σ)
//! ```
//!
//! with the products `e, g, a_i, d_i, s_i` chosen per technique (see [`Technique`] and
//! [`Shader::new`]); `f_i = 0` where `N·L_i ≤ 0` (no highlight from a light behind the surface),
//! `dot_i = max(N·H_i, 0)` (Blinn–Phong, what OpenGL computes) or `max(R_i·V, 0)` (Phong, the
//! notes; by default each formula as written, [`SpecularModel::for_technique`]);
//! `att_i = 1/(k_c + k_l d + k_q d²)` for positional lights and 1 for directional ones (clamped
//! to 1 in #4–#7 when the scene asks for Foley's `min(·, 1)`);
//! `spot_i = max(−L_i·D_i, 0)^e` inside the cone, 0 outside, 1 when the cutoff is 180°.
//!
//! # Hard cases (each defined, none gives NaN or ∞)
//!
//! - **The light at the shaded point** (`d = 0`): `L` has no direction; rasterlab takes `L = N`
//!   (the light touching the surface lights it head-on, the limit along the normal) and `d = 0`.
//! - **A far light** (a position near 10³⁰⁸, or `w` tiny): `L` is found by dividing
//!   `position − p` by its largest component before normalising, so `‖position − p‖`
//!   overflowing (to `d = ∞`) does not lose the direction; the `L = N` fallback is only for the
//!   exact zero vector. At `d = ∞` the attenuation is 0 when `k_l` or `k_q` is positive, else
//!   `1/k_c`. A local viewer is found the same way.
//! - **`k_c + k_l d + k_q d² = 0`** (all three zero, or `k_c = 0` at `d = 0`): the attenuation
//!   1/0 is undefined; rasterlab uses 1, no attenuation. The same holds for any quotient that is
//!   not finite.
//! - **`N·L = 0`** exactly: no diffuse and, with `f_i = 0`, no specular.
//! - **Shininess 0**: `0⁰ = 1`, as OpenGL defines it, so the specular colour is added
//!   uniformly wherever `N·L > 0`. **Huge shininess**: `dot^σ` underflows to 0 (or a subnormal);
//!   never NaN, since `dot` is clamped to 0–1 first.
//! - **A local viewer at the point**: `V` has no direction; rasterlab takes `V = N`.
//! - **A zero normal** (an interpolated or given normal that cancelled): `N·L = 0`, so only
//!   emission and ambient remain. **`L + V ≈ 0`** (`|L + V| <` [`HALF_VECTOR_MIN`]: the light
//!   straight behind the point as the eye sees it, which only a back face can show): `H = 0`,
//!   so `N·H = 0`. The sum of two opposite unit vectors has no direction but its rounding
//!   error, and f32 and f64 round it differently; below the threshold both say 0.
//! - Finally the sum passes the overflow rule, which maps NaN to 0 and clamps to 0–1.

use glam::{DMat4, DVec3};
use serde::{Deserialize, Serialize};

use crate::scene::{LightKind, Material, Overflow, SpecularModel, Technique};

/// Luminance of a linear RGB colour (ITU-R BT.709 weights).
pub fn luminance(c: DVec3) -> f64 {
    0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z
}

/// The RGB part of an RGBA array.
pub fn rgb(c: [f64; 4]) -> DVec3 {
    DVec3::new(c[0], c[1], c[2])
}

/// A light in eye space, ready to evaluate.
#[derive(Clone, Debug, PartialEq)]
pub struct EyeLight {
    /// Its index in the scene's list.
    pub index: usize,
    /// Positional (true) or directional.
    pub positional: bool,
    /// The position (positional) or the unit direction towards the light (directional), eye
    /// space.
    pub position: DVec3,
    /// The light's ambient, diffuse and specular intensities `I_a`, `I_d`, `I_s` (RGB).
    pub ambient: DVec3,
    /// `I_d`, the notes' `I_p`.
    pub diffuse: DVec3,
    /// `I_s`.
    pub specular: DVec3,
    /// `(k_c, k_l, k_q)`.
    pub k: [f64; 3],
    /// The spot axis, unit, eye space (zero when there is no spot).
    pub spot_direction: DVec3,
    /// The spot exponent `e`.
    pub spot_exponent: f64,
    /// The spot cutoff in degrees (180: no spot).
    pub spot_cutoff_deg: f64,
}

impl EyeLight {
    /// All of the scene's lights, in order, moved into eye space by `view_from_world`.
    pub fn all_from_scene(
        lights: &[crate::scene::Light],
        view_from_world: &DMat4,
    ) -> Vec<EyeLight> {
        lights
            .iter()
            .enumerate()
            .map(|(i, l)| EyeLight::from_scene(l, i, view_from_world))
            .collect()
    }

    /// The scene's light `index`, moved into eye space by `view_from_world`.
    pub fn from_scene(
        light: &crate::scene::Light,
        index: usize,
        view_from_world: &DMat4,
    ) -> EyeLight {
        let p = DVec3::from(light.position);
        let positional = light.kind == LightKind::Positional;
        let position = if positional {
            view_from_world.transform_point3(p)
        } else {
            view_from_world.transform_vector3(p).normalize_or_zero()
        };
        EyeLight {
            index,
            positional,
            position,
            ambient: rgb(light.ambient),
            diffuse: rgb(light.diffuse),
            specular: rgb(light.specular),
            k: [light.k_c, light.k_l, light.k_q],
            spot_direction: view_from_world
                .transform_vector3(DVec3::from(light.spot_direction))
                .normalize_or_zero(),
            spot_exponent: light.spot_exponent,
            spot_cutoff_deg: light.spot_cutoff_deg,
        }
    }

    /// Whether the attenuation can differ from 1: a positional light with (k_c, k_l, k_q) ≠
    /// (1, 0, 0).
    pub fn attenuates(&self) -> bool {
        self.positional && self.k != [1.0, 0.0, 0.0]
    }

    /// Whether the light is a spot (cutoff other than 180°).
    pub fn is_spot(&self) -> bool {
        self.spot_cutoff_deg != 180.0
    }
}

/// Which terms of one light are evaluated.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Terms {
    /// `a_i`.
    pub ambient: bool,
    /// `d_i · max(N·L, 0)`.
    pub diffuse: bool,
    /// `f_i · s_i · dot^σ`.
    pub specular: bool,
    /// `att_i` (1 when not evaluated).
    pub attenuation: bool,
    /// `spot_i` (1 when not evaluated).
    pub spot: bool,
}

impl Terms {
    /// Every term, as the all-stages path evaluates them.
    pub const ALL: Terms = Terms {
        ambient: true,
        diffuse: true,
        specular: true,
        attenuation: true,
        spot: true,
    };

    /// The terms' names in evaluation order, as the plan prints them.
    pub fn names(self) -> Vec<&'static str> {
        let mut names = Vec::new();
        for (on, name) in [
            (self.ambient, "ambient"),
            (self.diffuse, "diffuse"),
            (self.specular, "specular"),
            (self.attenuation, "attenuation"),
            (self.spot, "spot"),
        ] {
            if on {
                names.push(name);
            }
        }
        names
    }

    /// Whether the light contributes anything at all.
    pub fn any_colour(self) -> bool {
        self.ambient || self.diffuse || self.specular
    }
}

/// One light's colour products for one material.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Products {
    /// `a_i`: OpenGL `I_a ⊙ O_a`; 0 in the notes' techniques.
    pub ambient: DVec3,
    /// `d_i`: OpenGL `I_d ⊙ O_d`; the notes' `I_p k_d` (grey) or `I_pλ k_d O_dλ`.
    pub diffuse: DVec3,
    /// `s_i`: OpenGL `I_s ⊙ O_s`; the notes' `I_pλ k_s` (#6) or `I_pλ k_s O_sλ` (#7).
    pub specular: DVec3,
}

impl Products {
    /// The products of `technique` for light `light` on `material`.
    pub fn new(technique: Technique, material: &Material, light: &EyeLight) -> Products {
        let grey = |x: f64| DVec3::splat(x);
        let (o_a, o_d, o_s) = (
            rgb(material.ambient),
            rgb(material.diffuse),
            rgb(material.specular),
        );
        let i_p = light.diffuse;
        match technique {
            Technique::T1 | Technique::T2 => Products::default(),
            Technique::T3 | Technique::T4 => Products {
                diffuse: grey(luminance(i_p) * material.k_d),
                ..Products::default()
            },
            Technique::T5 => Products {
                diffuse: i_p * material.k_d * o_d,
                ..Products::default()
            },
            Technique::T6 => Products {
                diffuse: i_p * material.k_d * o_d,
                specular: i_p * material.k_s,
                ..Products::default()
            },
            Technique::T7 => Products {
                diffuse: i_p * material.k_d * o_d,
                specular: i_p * material.k_s * o_s,
                ..Products::default()
            },
            Technique::OpenGl => Products {
                ambient: light.ambient * o_a,
                diffuse: light.diffuse * o_d,
                specular: light.specular * o_s,
            },
        }
    }

    /// The terms a light needs for these products: a term whose product is zero in every
    /// channel cannot change the colour.
    pub fn nonzero(&self) -> Terms {
        Terms {
            ambient: self.ambient != DVec3::ZERO,
            diffuse: self.diffuse != DVec3::ZERO,
            specular: self.specular != DVec3::ZERO,
            attenuation: false,
            spot: false,
        }
    }
}

/// `(e, g)`: emission and global ambient of `technique` for `material` under `M_a`.
pub fn constant_terms(technique: Technique, material: &Material, m_a: DVec3) -> (DVec3, DVec3) {
    let o_d = rgb(material.diffuse);
    match technique {
        Technique::T1 => (DVec3::splat(material.k_i), DVec3::ZERO),
        Technique::T2 | Technique::T3 | Technique::T4 => {
            (DVec3::ZERO, DVec3::splat(luminance(m_a) * material.k_a))
        }
        Technique::T5 | Technique::T6 | Technique::T7 => (DVec3::ZERO, m_a * material.k_a * o_d),
        Technique::OpenGl => (rgb(material.emission), m_a * rgb(material.ambient)),
    }
}

/// Whether `technique` attenuates positional lights (#4 onwards).
pub fn technique_attenuates(technique: Technique) -> bool {
    !matches!(technique, Technique::T1 | Technique::T2 | Technique::T3)
}

/// Whether `technique` has spot lights (only the OpenGL equation).
pub fn technique_has_spots(technique: Technique) -> bool {
    technique == Technique::OpenGl
}

/// One light compiled for one material: what to evaluate and with which products.
#[derive(Clone, Debug, PartialEq)]
pub struct ShaderLight {
    /// The light.
    pub light: EyeLight,
    /// Its products with the material.
    pub products: Products,
    /// The terms evaluated.
    pub terms: Terms,
    /// Disabled lights are evaluated only by the all-stages path, and then not added.
    pub enabled: bool,
    /// `cos(cutoff)`, once per frame rather than at every point the spot lights.
    pub cos_cutoff: f64,
}

/// How many times each term of each light ran, and how many evaluations there were.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct TermCounts {
    /// Evaluations of the whole model.
    pub evaluations: u64,
    /// Per scene light (index), per term: ambient, diffuse, specular, attenuation, spot.
    pub per_light: [[u64; 5]; crate::scene::MAX_LIGHTS],
}

impl TermCounts {
    /// Adds `other` into `self`.
    pub fn add(&mut self, other: &TermCounts) {
        self.evaluations += other.evaluations;
        for (a, b) in self.per_light.iter_mut().zip(&other.per_light) {
            for (x, y) in a.iter_mut().zip(b) {
                *x += y;
            }
        }
    }
}

/// The lighting model of one material under the scene's lights, compiled.
#[derive(Clone, Debug, PartialEq)]
pub struct Shader {
    /// `e`, emission (OpenGL's `O_e`; `k_i` in technique #1).
    pub emission: DVec3,
    /// `g`, global ambient (`M_a ⊙ O_a`, or the notes' `I_a k_a (O_d)`).
    pub global_ambient: DVec3,
    /// The lights, in scene order.
    pub lights: Vec<ShaderLight>,
    /// σ (the notes' `n`).
    pub shininess: f64,
    /// `(N·H)` or `(R·V)`, resolved for the technique (never `ByTechnique`).
    pub specular_model: SpecularModel,
    /// `V` from the point to the eye, or (0, 0, 1).
    pub local_viewer: bool,
    /// Whether attenuation is clamped to 1 (Foley's `min(·, 1)`; techniques #4–#7 only).
    pub clamp_attenuation: bool,
}

/// The per-term geometry of one light at one point.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct LightGeometry {
    /// `L`, unit, towards the light.
    pub l: DVec3,
    /// `R = 2(N·L)N − L`, the mirror direction of `L`.
    pub r: DVec3,
    /// `H = normalize(L + V)` (zero when `L + V = 0`).
    pub h: DVec3,
    /// `N·L` before clamping.
    pub n_dot_l: f64,
    /// `max(N·H, 0)` or `max(R·V, 0)`, whichever the specular model uses.
    pub specular_dot: f64,
    /// `d`, the distance to a positional light (`None` for a directional one).
    pub distance: Option<f64>,
}

/// One light's share of a colour (the GUI's click probe).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct LightTerms {
    /// The light's index in the scene.
    pub index: usize,
    /// `a_i`, before attenuation and spot.
    pub ambient: DVec3,
    /// `d_i · max(N·L, 0)`, before attenuation and spot.
    pub diffuse: DVec3,
    /// `f_i · s_i · dot^σ`, before attenuation and spot.
    pub specular: DVec3,
    /// `att_i`.
    pub attenuation: f64,
    /// `spot_i`.
    pub spot: f64,
    /// The vectors and dot products used.
    pub geometry: LightGeometry,
}

impl LightTerms {
    /// The light's contribution: `att · spot · (ambient + diffuse + specular)`.
    pub fn total(&self) -> DVec3 {
        (self.ambient + self.diffuse + self.specular) * (self.attenuation * self.spot)
    }
}

/// A colour taken apart by term (the Illumination lesson's click probe).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Breakdown {
    /// `e`.
    pub emission: DVec3,
    /// `g`.
    pub global_ambient: DVec3,
    /// Each enabled light's terms (those the plan skips are zero, and factors 1).
    pub per_light: Vec<LightTerms>,
    /// The sum, before the overflow rule.
    pub sum_before_clamp: DVec3,
    /// After the overflow rule: the colour shown (before grey, gamma and halftone).
    pub after: DVec3,
    /// Whether a component of the sum exceeded 1.
    pub overflowed: bool,
}

impl Breakdown {
    /// The interpolation `Σ w_k · b_k` of three breakdowns with the same lights (Gouraud
    /// shading's pixel from its vertices); factors and geometry are interpolated too.
    pub fn interpolate(parts: [&Breakdown; 3], w: [f64; 3]) -> Breakdown {
        let mix = |f: &dyn Fn(&Breakdown) -> DVec3| -> DVec3 {
            f(parts[0]) * w[0] + f(parts[1]) * w[1] + f(parts[2]) * w[2]
        };
        let per_light = (0..parts[0].per_light.len())
            .map(|i| {
                let t = |k: usize| &parts[k].per_light[i];
                let mixf = |f: &dyn Fn(&LightTerms) -> f64| {
                    f(t(0)) * w[0] + f(t(1)) * w[1] + f(t(2)) * w[2]
                };
                let mixv = |f: &dyn Fn(&LightTerms) -> DVec3| {
                    f(t(0)) * w[0] + f(t(1)) * w[1] + f(t(2)) * w[2]
                };
                LightTerms {
                    index: t(0).index,
                    ambient: mixv(&|x| x.ambient),
                    diffuse: mixv(&|x| x.diffuse),
                    specular: mixv(&|x| x.specular),
                    attenuation: mixf(&|x| x.attenuation),
                    spot: mixf(&|x| x.spot),
                    geometry: LightGeometry {
                        l: mixv(&|x| x.geometry.l),
                        r: mixv(&|x| x.geometry.r),
                        h: mixv(&|x| x.geometry.h),
                        n_dot_l: mixf(&|x| x.geometry.n_dot_l),
                        specular_dot: mixf(&|x| x.geometry.specular_dot),
                        distance: t(0)
                            .geometry
                            .distance
                            .map(|_| mixf(&|x| x.geometry.distance.unwrap_or(0.0))),
                    },
                }
            })
            .collect();
        Breakdown {
            emission: mix(&|b| b.emission),
            global_ambient: mix(&|b| b.global_ambient),
            per_light,
            sum_before_clamp: mix(&|b| b.sum_before_clamp),
            after: mix(&|b| b.after),
            overflowed: parts.iter().any(|b| b.overflowed),
        }
    }
}

/// The shortest `L + V` whose direction the half vector takes: shorter sums are opposite unit
/// vectors to within rounding (an f32 unit vector is off by about 10⁻⁷), and `H = 0`.
pub const HALF_VECTOR_MIN: f64 = 1e-5;

/// `H = normalize(L + V)` for unit `l` and `v`; zero when they are opposite (to within
/// [`HALF_VECTOR_MIN`]).
pub fn half_vector(l: DVec3, v: DVec3) -> DVec3 {
    let h = l + v;
    if h.length() < HALF_VECTOR_MIN {
        DVec3::ZERO
    } else {
        h.normalize_or_zero()
    }
}

/// `V` at `p` with normal `n`.
pub fn view_vector(local_viewer: bool, p: DVec3, n: DVec3) -> DVec3 {
    if local_viewer {
        direction_and_length(-p).map_or(n, |(v, _)| v)
    } else {
        DVec3::Z
    }
}

impl Shader {
    /// Compiles `material` under `lights` for `technique`; `terms[i]` says which terms of
    /// light `i` run (from the plan, or [`Terms::ALL`]), less attenuation before technique #4
    /// and spots outside the OpenGL equation; `enabled[i]` whether it is on.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        technique: Technique,
        material: &Material,
        m_a: DVec3,
        lights: &[EyeLight],
        terms: &[Terms],
        enabled: &[bool],
        specular_model: SpecularModel,
        local_viewer: bool,
    ) -> Shader {
        let (emission, global_ambient) = constant_terms(technique, material, m_a);
        let lights = lights
            .iter()
            .zip(terms)
            .zip(enabled)
            .map(|((light, &terms), &enabled)| ShaderLight {
                light: light.clone(),
                products: Products::new(technique, material, light),
                // Attenuation and spots are part of the formula only from #4 and in OpenGL's:
                // not evaluating them elsewhere is what the technique means, not a saving.
                terms: Terms {
                    attenuation: terms.attenuation && technique_attenuates(technique),
                    spot: terms.spot && technique_has_spots(technique),
                    ..terms
                },
                enabled,
                cos_cutoff: light.spot_cutoff_deg.to_radians().cos(),
            })
            .collect();
        Shader {
            emission,
            global_ambient,
            lights,
            shininess: material.shininess,
            specular_model: specular_model.for_technique(technique),
            local_viewer,
            clamp_attenuation: false,
        }
    }

    /// The shader with the notes' attenuation clamped to 1 when `clamp` is set and the
    /// technique is one of the notes' (#4–#7); OpenGL's equation is left as OpenGL has it.
    pub fn with_attenuation_clamp(self, clamp: bool, technique: Technique) -> Shader {
        Shader {
            clamp_attenuation: clamp && technique != Technique::OpenGl,
            ..self
        }
    }

    /// The shader OpenGL 1.x would use for `material` under eye-space `lights`, every term
    /// evaluated (the `light` command's model).
    pub fn opengl(
        material: &Material,
        m_a: DVec3,
        lights: &[EyeLight],
        specular_model: SpecularModel,
        local_viewer: bool,
    ) -> Shader {
        let terms = vec![Terms::ALL; lights.len()];
        let enabled = vec![true; lights.len()];
        Shader::new(
            Technique::OpenGl,
            material,
            m_a,
            lights,
            &terms,
            &enabled,
            specular_model,
            local_viewer,
        )
    }

    /// The colour at eye-space point `p` with unit (or zero) normal `n`, before the overflow
    /// rule; counts the terms that ran into `counts`.
    #[inline]
    pub fn shade(&self, p: DVec3, n: DVec3, counts: &mut TermCounts) -> DVec3 {
        counts.evaluations += 1;
        let v = view_vector(self.local_viewer, p, n);
        let mut sum = self.emission + self.global_ambient;
        for sl in &self.lights {
            let (c, _) = self.light_terms::<false>(sl, p, n, v, counts);
            if sl.enabled {
                sum += c;
            }
        }
        sum
    }

    /// The colour at `p`, `n` taken apart by term, with the overflow rule applied.
    pub fn breakdown(&self, p: DVec3, n: DVec3, overflow: Overflow) -> Breakdown {
        let mut counts = TermCounts::default();
        let v = view_vector(self.local_viewer, p, n);
        let mut sum = self.emission + self.global_ambient;
        let mut per_light = Vec::new();
        for sl in &self.lights {
            let (c, terms) = self.light_terms::<true>(sl, p, n, v, &mut counts);
            if sl.enabled {
                sum += c;
                per_light.push(terms);
            }
        }
        let (after, overflowed) = apply_overflow(sum, overflow);
        Breakdown {
            emission: self.emission,
            global_ambient: self.global_ambient,
            per_light,
            sum_before_clamp: sum,
            after,
            overflowed,
        }
    }

    /// One light's contribution and, when `RECORD`, its parts (both `R` and `H`; without
    /// `RECORD` only the one the specular model needs is computed, with the same arithmetic).
    #[inline]
    fn light_terms<const RECORD: bool>(
        &self,
        sl: &ShaderLight,
        p: DVec3,
        n: DVec3,
        v: DVec3,
        counts: &mut TermCounts,
    ) -> (DVec3, LightTerms) {
        let t = sl.terms;
        let light = &sl.light;
        let count = &mut counts.per_light[light.index.min(crate::scene::MAX_LIGHTS - 1)];
        let mut parts = LightTerms {
            index: light.index,
            attenuation: 1.0,
            spot: 1.0,
            ..LightTerms::default()
        };
        let mut c = DVec3::ZERO;
        if t.ambient {
            count[0] += 1;
            parts.ambient = sl.products.ambient;
            c += parts.ambient;
        }
        let (l, distance) = if light.positional {
            match direction_and_length(light.position - p) {
                Some((l, d)) => (l, Some(d)),
                None => (n, Some(0.0)),
            }
        } else {
            (light.position, None)
        };
        let n_dot_l = n.dot(l);
        parts.geometry.l = l;
        parts.geometry.n_dot_l = n_dot_l;
        parts.geometry.distance = distance;
        if t.diffuse {
            count[1] += 1;
            parts.diffuse = sl.products.diffuse * n_dot_l.max(0.0);
            c += parts.diffuse;
        }
        if t.specular {
            count[2] += 1;
            let blinn = self.specular_model == SpecularModel::BlinnPhong;
            let r = if RECORD || !blinn {
                n * (2.0 * n_dot_l) - l
            } else {
                DVec3::ZERO
            };
            let h = if RECORD || blinn {
                half_vector(l, v)
            } else {
                DVec3::ZERO
            };
            let dot = if blinn { n.dot(h) } else { r.dot(v) };
            let dot = if dot.is_nan() {
                0.0
            } else {
                dot.clamp(0.0, 1.0)
            };
            parts.geometry.r = r;
            parts.geometry.h = h;
            parts.geometry.specular_dot = dot;
            if n_dot_l > 0.0 {
                parts.specular = sl.products.specular * power(dot, self.shininess);
                c += parts.specular;
            }
        }
        if t.attenuation {
            count[3] += 1;
            if let Some(d) = distance {
                parts.attenuation = attenuation(light.k, d);
                if self.clamp_attenuation {
                    parts.attenuation = parts.attenuation.min(1.0);
                }
            }
        }
        if t.spot {
            count[4] += 1;
            if light.is_spot() {
                let cos_angle = -l.dot(light.spot_direction);
                parts.spot = if cos_angle >= sl.cos_cutoff {
                    cos_angle.max(0.0).powf(light.spot_exponent)
                } else {
                    0.0
                };
            }
        }
        (c * (parts.attenuation * parts.spot), parts)
    }
}

/// `1/(k_c + k_l d + k_q d²)` for a distance `d` in 0–∞: 0 at `d = ∞` when `k_l` or `k_q` is
/// positive (a zero coefficient drops its term, so `0·∞` never makes a NaN), and 1 when the
/// quotient is not finite (a zero denominator).
fn attenuation([k_c, k_l, k_q]: [f64; 3], d: f64) -> f64 {
    let mut denominator = k_c;
    if k_l != 0.0 {
        denominator += k_l * d;
    }
    if k_q != 0.0 {
        denominator += k_q * d * d;
    }
    let att = 1.0 / denominator;
    if att.is_finite() { att } else { 1.0 }
}

/// The unit direction of `v` and its length (∞ when the length overflows or a component is
/// infinite); `None` when `v` is exactly zero or has a NaN.
///
/// `v` is divided by its largest component first, so that `‖v‖` cannot overflow to ∞ (a light
/// at 10³⁰⁸) or underflow to 0 (a light 10⁻³⁰⁰ from the point) on the way to the direction. An
/// infinite component (a subtraction that overflowed) is the limit where the infinite
/// components outweigh the finite ones.
fn direction_and_length(v: DVec3) -> Option<(DVec3, f64)> {
    if v.is_nan() {
        return None;
    }
    let m = v.abs().max_element();
    if m == 0.0 {
        return None;
    }
    if m.is_infinite() {
        let dominant = DVec3::select(v.abs().cmpeq(DVec3::INFINITY), v.signum(), DVec3::ZERO);
        return Some((dominant.normalize(), f64::INFINITY));
    }
    let scaled = v / m;
    let length = scaled.length();
    Some((scaled / length, m * length))
}

/// `x^s` for `x` in 0–1: by repeated multiplication when `s` is a whole number up to 1024
/// (most shininess values; several times faster than a general power), otherwise `powf`.
/// `0⁰ = 1` either way, as OpenGL defines it; large `s` underflows to 0.
#[inline]
fn power(x: f64, s: f64) -> f64 {
    if s.fract() == 0.0 && (0.0..=1024.0).contains(&s) {
        x.powi(s as i32)
    } else {
        x.powf(s)
    }
}

/// The overflow rule of §5.4 on a summed colour: (the colour in 0–1, whether a component
/// exceeded 1). NaN becomes 0 and negative components 0.
pub fn apply_overflow(c: DVec3, rule: Overflow) -> (DVec3, bool) {
    let c = DVec3::new(sane(c.x), sane(c.y), sane(c.z));
    let max = c.max_element();
    let overflowed = max > 1.0;
    let out = match rule {
        Overflow::Clamp => c.min(DVec3::ONE),
        Overflow::ScaleToMax if overflowed => c / max,
        Overflow::ScaleToMax => c,
    };
    (out.clamp(DVec3::ZERO, DVec3::ONE), overflowed)
}

fn sane(x: f64) -> f64 {
    if x.is_nan() {
        0.0
    } else {
        x.clamp(0.0, f64::MAX)
    }
}

impl Technique {
    /// The technique's formula as the notes write it, for the lesson (with the specular dot
    /// product of `model`).
    pub fn formula(self, model: SpecularModel) -> &'static str {
        let blinn = model.for_technique(self) == SpecularModel::BlinnPhong;
        match self {
            Technique::T1 => "I = k_i",
            Technique::T2 => "I = I_a k_a",
            Technique::T3 => "I = I_a k_a + I_p k_d max(N·L, 0)",
            Technique::T4 => "I = I_a k_a + f I_p k_d max(N·L, 0),   f = 1/(C + L d + Q d²)",
            Technique::T5 => "I_λ = I_aλ k_a O_dλ + f I_pλ k_d O_dλ max(N·L, 0)",
            Technique::T6 if blinn => {
                "I_λ = I_aλ k_a O_dλ + f I_pλ (k_d O_dλ max(N·L, 0) + k_s max(N·H, 0)^n)"
            }
            Technique::T6 => {
                "I_λ = I_aλ k_a O_dλ + f I_pλ (k_d O_dλ max(N·L, 0) + k_s max(R·V, 0)^n)"
            }
            Technique::T7 if blinn => {
                "I_λ = I_aλ k_a O_dλ + f I_pλ (k_d O_dλ max(N·L, 0) + k_s O_sλ max(N·H, 0)^σ)"
            }
            Technique::T7 => {
                "I_λ = I_aλ k_a O_dλ + f I_pλ (k_d O_dλ max(N·L, 0) + k_s O_sλ max(R·V, 0)^σ)"
            }
            Technique::OpenGl if blinn => {
                "V_λ = O_eλ + M_aλ O_aλ + Σ_i att_i spot_i [I_aλ O_aλ + max(N·L, 0) I_dλ O_dλ \
                 + f_i max(N·H, 0)^σ I_sλ O_sλ]_i"
            }
            Technique::OpenGl => {
                "V_λ = O_eλ + M_aλ O_aλ + Σ_i att_i spot_i [I_aλ O_aλ + max(N·L, 0) I_dλ O_dλ \
                 + f_i max(R·V, 0)^σ I_sλ O_sλ]_i"
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn light(position: DVec3, positional: bool) -> EyeLight {
        EyeLight {
            index: 0,
            positional,
            position: if positional {
                position
            } else {
                position.normalize()
            },
            ambient: DVec3::ZERO,
            diffuse: DVec3::ONE,
            specular: DVec3::ONE,
            k: [1.0, 0.0, 0.0],
            spot_direction: DVec3::NEG_Z,
            spot_exponent: 0.0,
            spot_cutoff_deg: 180.0,
        }
    }

    fn material() -> Material {
        Material {
            emission: [0.0, 0.0, 0.0, 1.0],
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.5, 0.5, 0.5, 1.0],
            shininess: 10.0,
            ..Material::default()
        }
    }

    fn shade(shader: &Shader, p: DVec3, n: DVec3) -> DVec3 {
        shader.shade(p, n, &mut TermCounts::default())
    }

    fn close(a: DVec3, b: DVec3) {
        assert!((a - b).abs().max_element() < 1e-12, "{a} vs {b}");
    }

    #[test]
    fn a_far_light_keeps_its_direction_and_an_infinite_distance_attenuates() {
        let (l, d) = direction_and_length(DVec3::new(1.5e308, 1.5e308, 0.0)).unwrap();
        assert!(
            (l - DVec3::new(1.0, 1.0, 0.0).normalize()).length() < 1e-15,
            "{l}"
        );
        assert_eq!(d, f64::INFINITY);
        let (l, d) = direction_and_length(DVec3::new(f64::NEG_INFINITY, 3.0, 1.0)).unwrap();
        assert_eq!((l, d), (DVec3::NEG_X, f64::INFINITY));
        let (l, d) = direction_and_length(DVec3::new(0.0, 3e-300, 4e-300)).unwrap();
        assert!((l - DVec3::new(0.0, 0.6, 0.8)).length() < 1e-15, "{l}");
        assert!((d - 5e-300).abs() < 1e-314, "{d}");
        assert_eq!(direction_and_length(DVec3::ZERO), None);
        assert_eq!(attenuation([1.0, 0.0, 0.0], f64::INFINITY), 1.0);
        assert_eq!(attenuation([2.0, 0.0, 0.0], f64::INFINITY), 0.5);
        assert_eq!(attenuation([1.0, 1e-9, 0.0], f64::INFINITY), 0.0);
        assert_eq!(attenuation([1.0, 0.0, 1.0], 1e200), 0.0);
        assert_eq!(attenuation([0.0, 0.0, 0.0], 3.0), 1.0);
        assert_eq!(attenuation([1.0, 1.0, 1.0], 1.0), 1.0 / 3.0);
    }

    #[test]
    fn each_opengl_term_by_hand() {
        let m_a = DVec3::splat(0.2);
        // Emission and global ambient only: the light is behind the surface.
        let mut m = material();
        m.emission = [0.1, 0.0, 0.0, 1.0];
        let behind = light(DVec3::new(0.0, 0.0, -1.0), false);
        let s = Shader::opengl(
            &m,
            m_a,
            std::slice::from_ref(&behind),
            SpecularModel::BlinnPhong,
            false,
        );
        close(
            shade(&s, DVec3::ZERO, DVec3::Z),
            DVec3::new(0.1 + 0.04, 0.04, 0.04),
        );

        // Diffuse at 60°: N·L = 0.5; specular with H = normalize(L + (0,0,1)).
        let l = DVec3::new(3f64.sqrt() / 2.0, 0.0, 0.5);
        let lit = light(l, false);
        let s = Shader::opengl(
            &material(),
            m_a,
            std::slice::from_ref(&lit),
            SpecularModel::BlinnPhong,
            false,
        );
        let h = (l + DVec3::Z).normalize();
        let expected = 0.04 + 0.8 * 0.5 + 0.5 * h.z.powf(10.0);
        close(shade(&s, DVec3::ZERO, DVec3::Z), DVec3::splat(expected));

        // Phong's R·V: R = 2(N·L)N − L = (−√3/2, 0, 0.5), R·V = 0.5.
        let s = Shader::opengl(
            &material(),
            m_a,
            std::slice::from_ref(&lit),
            SpecularModel::Phong,
            false,
        );
        let expected = 0.04 + 0.8 * 0.5 + 0.5 * 0.5f64.powf(10.0);
        close(shade(&s, DVec3::ZERO, DVec3::Z), DVec3::splat(expected));

        // Light ambient: I_a ⊙ O_a with no dependence on N.
        let mut amb = behind.clone();
        amb.ambient = DVec3::splat(0.5);
        let s = Shader::opengl(&material(), m_a, &[amb], SpecularModel::BlinnPhong, false);
        close(shade(&s, DVec3::ZERO, DVec3::Z), DVec3::splat(0.04 + 0.1));
    }

    #[test]
    fn attenuation_and_spot_by_hand() {
        let mut l = light(DVec3::new(0.0, 0.0, 2.0), true);
        l.k = [1.0, 0.5, 0.25];
        l.specular = DVec3::ZERO;
        let s = Shader::opengl(
            &material(),
            DVec3::ZERO,
            &[l.clone()],
            SpecularModel::BlinnPhong,
            false,
        );
        // d = 2: 1/(1 + 1 + 1) = 1/3; N·L = 1.
        close(shade(&s, DVec3::ZERO, DVec3::Z), DVec3::splat(0.8 / 3.0));

        // Spot along −z with cutoff 30°: the point straight below is inside with factor 1^e.
        l.k = [1.0, 0.0, 0.0];
        l.spot_cutoff_deg = 30.0;
        l.spot_exponent = 2.0;
        let s = Shader::opengl(
            &material(),
            DVec3::ZERO,
            &[l.clone()],
            SpecularModel::BlinnPhong,
            false,
        );
        close(shade(&s, DVec3::ZERO, DVec3::Z), DVec3::splat(0.8));
        // At 45° off-axis (point (2, 0, 0)): outside the cone, 0.
        let p = DVec3::new(2.0, 0.0, 0.0);
        close(shade(&s, p, DVec3::Z), DVec3::ZERO);
        // At 20°: inside, cos(20°)² times the diffuse at N·L = cos 20°.
        let p = DVec3::new(2.0 * 20f64.to_radians().tan(), 0.0, 0.0);
        let c = 20f64.to_radians().cos();
        close(shade(&s, p, DVec3::Z), DVec3::splat(0.8 * c * c * c));
    }

    #[test]
    fn the_notes_techniques_by_hand() {
        let mut m = material();
        m.k_i = 0.7;
        m.k_a = 0.5;
        m.k_d = 0.6;
        m.k_s = 0.4;
        m.diffuse = [1.0, 0.5, 0.25, 1.0];
        m.specular = [0.5, 0.5, 1.0, 1.0];
        m.shininess = 2.0;
        let m_a = DVec3::splat(0.2);
        let mut l = light(DVec3::new(0.0, 0.0, 2.0), true);
        l.k = [0.0, 0.0, 1.0];
        let run = |t: Technique| {
            let terms = [Terms::ALL];
            let s = Shader::new(
                t,
                &m,
                m_a,
                &[l.clone()],
                &terms,
                &[true],
                SpecularModel::Phong,
                true,
            );
            // The eye at the origin and the point at (0, 0, −1): V = N = L = +z, R·V = 1.
            shade(&s, DVec3::new(0.0, 0.0, -1.0), DVec3::Z)
        };
        close(run(Technique::T1), DVec3::splat(0.7));
        close(run(Technique::T2), DVec3::splat(0.2 * 0.5));
        close(run(Technique::T3), DVec3::splat(0.1 + 0.6));
        // d = 3, f = 1/9.
        close(run(Technique::T4), DVec3::splat(0.1 + 0.6 / 9.0));
        let o_d = DVec3::new(1.0, 0.5, 0.25);
        close(run(Technique::T5), 0.2 * 0.5 * o_d + o_d * 0.6 / 9.0);
        close(
            run(Technique::T6),
            0.1 * o_d + (o_d * 0.6 + DVec3::splat(0.4)) / 9.0,
        );
        let o_s = DVec3::new(0.5, 0.5, 1.0);
        close(
            run(Technique::T7),
            0.1 * o_d + (o_d * 0.6 + o_s * 0.4) / 9.0,
        );
    }

    #[test]
    fn hard_cases_are_defined() {
        let m_a = DVec3::ZERO;
        // The light at the point: L = N, d = 0, attenuation 1/k_c.
        let mut at = light(DVec3::ZERO, true);
        at.k = [2.0, 1.0, 1.0];
        at.specular = DVec3::ZERO;
        let s = Shader::opengl(
            &material(),
            m_a,
            &[at.clone()],
            SpecularModel::BlinnPhong,
            false,
        );
        close(shade(&s, DVec3::ZERO, DVec3::Z), DVec3::splat(0.4));
        // k_c = k_l = k_q = 0: attenuation 1.
        at.k = [0.0; 3];
        let s = Shader::opengl(
            &material(),
            m_a,
            &[at.clone()],
            SpecularModel::BlinnPhong,
            false,
        );
        close(shade(&s, DVec3::ZERO, DVec3::Z), DVec3::splat(0.8));
        // N·L = 0: nothing, not even 0⁰ specular.
        let mut m = material();
        m.shininess = 0.0;
        let grazing = light(DVec3::X, false);
        let s = Shader::opengl(&m, m_a, &[grazing], SpecularModel::BlinnPhong, false);
        assert_eq!(shade(&s, DVec3::ZERO, DVec3::Z), DVec3::ZERO);
        // Shininess 0 with N·L > 0: (N·H)⁰ = 1.
        let above = light(DVec3::new(1.0, 0.0, 1.0), false);
        let s = Shader::opengl(
            &m,
            m_a,
            std::slice::from_ref(&above),
            SpecularModel::BlinnPhong,
            false,
        );
        let expected = 0.8 * 0.5f64.sqrt() + 0.5;
        close(shade(&s, DVec3::ZERO, DVec3::Z), DVec3::splat(expected));
        // Shininess 10⁴ off the highlight underflows to exactly the diffuse part.
        m.shininess = 1e4;
        let s = Shader::opengl(&m, m_a, &[above], SpecularModel::BlinnPhong, false);
        close(
            shade(&s, DVec3::ZERO, DVec3::Z),
            DVec3::splat(0.8 * 0.5f64.sqrt()),
        );
        // A local viewer at the point: V = N.
        let s = Shader::opengl(
            &material(),
            m_a,
            &[light(DVec3::Z, false)],
            SpecularModel::Phong,
            true,
        );
        close(shade(&s, DVec3::ZERO, DVec3::Z), DVec3::splat(0.8 + 0.5));
        // A zero normal: only emission and ambient.
        let s = Shader::opengl(
            &material(),
            DVec3::ONE,
            &[light(DVec3::Z, false)],
            SpecularModel::BlinnPhong,
            true,
        );
        close(
            shade(&s, DVec3::new(0.0, 0.0, -1.0), DVec3::ZERO),
            DVec3::splat(0.2),
        );
    }

    #[test]
    fn overflow_rules() {
        let c = DVec3::new(2.0, 1.0, 0.5);
        assert_eq!(
            apply_overflow(c, Overflow::Clamp),
            (DVec3::new(1.0, 1.0, 0.5), true)
        );
        assert_eq!(
            apply_overflow(c, Overflow::ScaleToMax),
            (DVec3::new(1.0, 0.5, 0.25), true)
        );
        let ok = DVec3::new(0.5, 0.25, 1.0);
        assert_eq!(apply_overflow(ok, Overflow::ScaleToMax), (ok, false));
        let bad = DVec3::new(f64::NAN, f64::INFINITY, -1.0);
        assert_eq!(
            apply_overflow(bad, Overflow::ScaleToMax).0,
            DVec3::new(0.0, 1.0, 0.0)
        );
    }

    #[test]
    fn breakdown_adds_up_to_the_shaded_colour() {
        let mut l = light(DVec3::new(1.0, 2.0, 3.0), true);
        l.k = [1.0, 0.1, 0.01];
        l.spot_cutoff_deg = 80.0;
        l.spot_exponent = 2.0;
        l.spot_direction = DVec3::new(-1.0, -2.0, -4.0).normalize();
        l.ambient = DVec3::splat(0.1);
        let s = Shader::opengl(
            &material(),
            DVec3::splat(0.2),
            &[l],
            SpecularModel::BlinnPhong,
            true,
        );
        let (p, n) = (
            DVec3::new(0.1, 0.2, -1.0),
            DVec3::new(0.2, 0.1, 1.0).normalize(),
        );
        let b = s.breakdown(p, n, Overflow::Clamp);
        assert_eq!(b.sum_before_clamp, shade(&s, p, n));
        let total = b.emission + b.global_ambient + b.per_light[0].total();
        close(total, b.sum_before_clamp);
        assert!(b.per_light[0].spot > 0.0 && b.per_light[0].spot < 1.0);
        assert!(b.per_light[0].attenuation < 1.0);
    }

    proptest! {
        #[test]
        fn no_nan_or_infinity_reaches_a_colour(
            p in prop::array::uniform3(-1e3f64..1e3),
            n in prop::array::uniform3(-1.0f64..1.0),
            lp in prop::array::uniform3(-1e3f64..1e3),
            k in prop::array::uniform3(prop_oneof![Just(0.0), 0.0f64..1e3]),
            shininess in prop_oneof![Just(0.0), Just(1e6), 0.0f64..200.0],
            exponent in prop_oneof![Just(0.0), 0.0f64..200.0],
            cutoff in prop_oneof![Just(180.0), Just(0.0), Just(90.0), 0.0f64..90.0],
            positional: bool,
            local: bool,
            blinn: bool,
            pick_zero in 0u8..4,
        ) {
            let p = DVec3::from(p);
            // Sometimes the normal is zero, the light is at the point, or p is the eye.
            let n = if pick_zero == 0 { DVec3::ZERO } else { DVec3::from(n).normalize_or_zero() };
            let lp = if pick_zero == 1 { p } else { DVec3::from(lp) };
            let p = if pick_zero == 2 { DVec3::ZERO } else { p };
            let mut l = light(lp, positional);
            if !positional {
                l.position = lp.normalize_or(DVec3::Z);
            }
            l.k = k;
            l.ambient = DVec3::splat(0.3);
            l.spot_exponent = exponent;
            l.spot_cutoff_deg = cutoff;
            l.spot_direction = DVec3::new(0.3, -1.0, 0.2).normalize();
            let mut m = material();
            m.shininess = shininess;
            let model = if blinn { SpecularModel::BlinnPhong } else { SpecularModel::Phong };
            for t in Technique::ALL {
                let s = Shader::new(t, &m, DVec3::splat(0.2), &[l.clone()], &[Terms::ALL], &[true], model, local);
                let b = s.breakdown(p, n, Overflow::ScaleToMax);
                prop_assert!(b.sum_before_clamp.is_finite(), "{t:?} {b:?}");
                prop_assert!(b.after.is_finite() && b.after.min_element() >= 0.0 && b.after.max_element() <= 1.0);
            }
        }
    }
}
