//! The lighting of [`Shader`] at eight points at once, in f32: the per-pixel Phong path's
//! speed. Every step is a loop over the lanes with no branch a compiler cannot turn into a
//! select, so each becomes SIMD instructions (4 or 8 wide). [`Shader::shade`] in f64 stays the
//! reference; `tests/core/lanes.rs` holds the two at most one 8-bit level apart over every
//! preset, and Cost of accuracy times one against the other.
//!
//! f32 has 24 bits and a range to 10³⁸: [`Lanes::new`] takes only shaders whose numbers stay
//! well inside both (the f64 path takes lights at 10³⁰⁸).

use glam::DVec3;

use super::lighting::{Shader, TermCounts};
use crate::scene::{Overflow, SpecularModel};

/// [`super::lighting::HALF_VECTOR_MIN`] in f32.
const HALF_VECTOR_MIN: f32 = super::lighting::HALF_VECTOR_MIN as f32;

/// Points lit at once.
pub const LANES: usize = 8;

type L = [f32; LANES];

/// The largest coordinate, coefficient or intensity the f32 path takes: squares stay far from
/// f32's overflow, and a difference of two coordinates keeps its first ten bits or so even
/// for a light a unit from a surface 10⁴ units away (f32's step there is 1/1024).
const RANGE: f64 = 1e4;

/// One light, in f32.
#[derive(Clone, Debug)]
struct Light {
    index: usize,
    enabled: bool,
    /// The terms that run, in [`TermCounts`] order: ambient, diffuse, specular, attenuation,
    /// spot.
    terms: [bool; 5],
    positional: bool,
    position: [f32; 3],
    ambient: [f32; 3],
    diffuse: [f32; 3],
    specular: [f32; 3],
    k: [f32; 3],
    /// Spot axis, cos(cutoff) and exponent, when the light is a spot whose term runs.
    spot: Option<([f32; 3], f32, f32)>,
}

/// What one enabled light contributes at one point apart from the colours: `max(N·L, 0)`,
/// the specular dot clamped to 0–1 (before the power) and attenuation × spot. An edit of
/// colours or shininess only re-lights a point from these.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Factors(pub [f32; 3]);

/// The points of one batch: eye-space positions and interpolated (not yet unit) normals.
#[derive(Clone, Copy, Debug, Default)]
pub struct Points {
    /// `p`, eye space.
    pub p: [L; 3],
    /// The interpolated normal, normalized in the lanes.
    pub n: [L; 3],
}

/// A [`Shader`] compiled to f32 lanes.
#[derive(Clone, Debug)]
pub struct Lanes {
    base: [f32; 3],
    lights: Vec<Light>,
    shininess: f32,
    /// The shininess as a whole number, when it is one (powers by squaring).
    whole: Option<u32>,
    blinn: bool,
    local_viewer: bool,
    clamp_attenuation: bool,
}

fn f3(v: DVec3) -> [f32; 3] {
    [v.x as f32, v.y as f32, v.z as f32]
}

fn in_range(v: DVec3) -> bool {
    v.abs().max_element() <= RANGE
}

impl Lanes {
    /// `shader` in f32 for points whose coordinates are at most `extent` in size, or `None`
    /// when a number is outside what f32 keeps well enough (then the f64 reference lights
    /// them).
    pub fn new(shader: &Shader, extent: f64) -> Option<Lanes> {
        let base = shader.emission + shader.global_ambient;
        // At most the scene's light limit: a batch keeps that many factors a point.
        let mut ok = in_range(base)
            && shader.lights.len() <= crate::scene::MAX_LIGHTS
            && extent <= RANGE
            && (0.0..=1024.0).contains(&shader.shininess);
        let lights = shader
            .lights
            .iter()
            .map(|sl| {
                let (l, p, t) = (&sl.light, &sl.products, sl.terms);
                ok &= [
                    l.position,
                    p.ambient,
                    p.diffuse,
                    p.specular,
                    l.spot_direction,
                ]
                .into_iter()
                .all(in_range)
                    && l.k.iter().all(|k| k.abs() <= RANGE)
                    && (0.0..=128.0).contains(&l.spot_exponent);
                Light {
                    index: l.index.min(crate::scene::MAX_LIGHTS - 1),
                    enabled: sl.enabled,
                    terms: [t.ambient, t.diffuse, t.specular, t.attenuation, t.spot],
                    positional: l.positional,
                    position: f3(l.position),
                    ambient: f3(p.ambient),
                    diffuse: f3(p.diffuse),
                    specular: f3(p.specular),
                    k: l.k.map(|k| k as f32),
                    spot: (t.spot && l.is_spot()).then(|| {
                        (
                            f3(l.spot_direction),
                            sl.cos_cutoff as f32,
                            l.spot_exponent as f32,
                        )
                    }),
                }
            })
            .collect();
        let s = shader.shininess;
        ok.then(|| Lanes {
            base: f3(base),
            lights,
            shininess: s as f32,
            whole: (s.fract() == 0.0).then_some(s as u32),
            blinn: shader.specular_model == SpecularModel::BlinnPhong,
            local_viewer: shader.local_viewer,
            clamp_attenuation: shader.clamp_attenuation,
        })
    }

    /// The colours (before the overflow rule) at the first `count` points, as
    /// [`Shader::shade`] gives them but in f32; counts the terms as it does. With `record`,
    /// also each point's [`Factors`], [`Lanes::factor_count`] a point, point after point.
    pub fn shade(
        &self,
        points: &Points,
        count: usize,
        counts: &mut TermCounts,
        record: Option<&mut [Factors]>,
    ) -> [L; 3] {
        // Compiled twice, so that a frame's lighting carries none of the recording.
        match record {
            None => self.shade_keeping(points, count, counts, |_, _| {}),
            Some(record) => {
                let lights = self.factor_count();
                self.shade_keeping(points, count, counts, |j, factors: &[L; 3]| {
                    for i in 0..count {
                        let f = Factors([factors[0][i], factors[1][i], factors[2][i]]);
                        record[i * lights + j] = f;
                    }
                })
            }
        }
    }

    /// [`Lanes::shade`], handing `keep` each enabled light's index among them and factors.
    #[inline(always)]
    fn shade_keeping(
        &self,
        points: &Points,
        count: usize,
        counts: &mut TermCounts,
        mut keep: impl FnMut(usize, &[L; 3]),
    ) -> [L; 3] {
        counts.evaluations += count as u64;
        for light in &self.lights {
            for (k, &on) in light.terms.iter().enumerate() {
                if on {
                    counts.per_light[light.index][k] += count as u64;
                }
            }
        }
        let p = &points.p;
        let n = normalize(&points.n);
        let v = if self.local_viewer {
            // V towards the eye; at the eye itself, N (as the reference has it).
            let minus_p = p.map(|c| c.map(|x| -x));
            let (v, len) = unit(&minus_p);
            select3(&len, &v, &n)
        } else {
            [[0.0; LANES], [0.0; LANES], [1.0; LANES]]
        };
        let mut sum = self.base.map(|b| [b; LANES]);
        for (j, light) in self.lights.iter().filter(|l| l.enabled).enumerate() {
            let factors = self.light(light, p, &n, &v);
            let power = self.power(&factors[1]);
            colour(light, &factors, &power, &mut sum);
            keep(j, &factors);
        }
        sum
    }

    /// The [`Factors`] each point records: one per enabled light.
    pub fn factor_count(&self) -> usize {
        self.lights.iter().filter(|l| l.enabled).count()
    }

    /// Whether `other` lights every point with the same [`Factors`]: the same lights in the
    /// same places with the same terms, spots and attenuation, the same viewer and specular
    /// model. Only colours (the products, emission and global ambient) and the shininess may
    /// differ.
    pub fn same_factors(&self, other: &Lanes) -> bool {
        let key = |l: &Light| {
            (
                l.index,
                l.enabled,
                l.terms,
                l.positional,
                l.position,
                l.k,
                l.spot,
            )
        };
        self.lights.len() == other.lights.len()
            && self
                .lights
                .iter()
                .zip(&other.lights)
                .all(|(a, b)| key(a) == key(b))
            && (self.blinn, self.local_viewer, self.clamp_attenuation)
                == (other.blinn, other.local_viewer, other.clamp_attenuation)
    }

    /// The colours at the first `count` points from their recorded `factors` (point after
    /// point, as [`Lanes::shade`] records them; see [`Lanes::same_factors`]): the very
    /// operations of [`Lanes::shade`] after the geometry, so the same bits.
    pub fn relight(&self, factors: &[Factors], count: usize) -> [L; 3] {
        let lights = self.factor_count();
        let mut sum = self.base.map(|b| [b; LANES]);
        for (j, light) in self.lights.iter().filter(|l| l.enabled).enumerate() {
            let mut f = [[0.0f32; LANES]; 3];
            for i in 0..count {
                let Factors(point) = factors[i * lights + j];
                for (f, v) in f.iter_mut().zip(point) {
                    f[i] = v;
                }
            }
            let power = self.power(&f[1]);
            colour(light, &f, &power, &mut sum);
        }
        sum
    }

    /// One light's factors at every lane: `max(N·L, 0)`, the specular dot (clamped to 0–1)
    /// and attenuation × spot.
    #[inline(always)]
    fn light(&self, light: &Light, p: &[L; 3], n: &[L; 3], v: &[L; 3]) -> [L; 3] {
        let attenuation = light.terms[3];
        let (l, distance) = if light.positional {
            let d: [L; 3] = std::array::from_fn(|k| {
                let mut d = [0.0; LANES];
                for i in 0..LANES {
                    d[i] = light.position[k] - p[k][i];
                }
                d
            });
            let (l, len) = unit(&d);
            // At the light itself L is N, as the reference has it.
            (select3(&len, &l, n), len)
        } else {
            (light.position.map(|x| [x; LANES]), [f32::INFINITY; LANES])
        };
        let n_dot_l = dot(n, &l);
        let mut positive = [0.0f32; LANES];
        for i in 0..LANES {
            positive[i] = n_dot_l[i].max(0.0);
        }
        let mut specular_dot = [0.0f32; LANES];
        if light.terms[2] {
            let mut s = if self.blinn {
                let mut h = [[0.0; LANES]; 3];
                for k in 0..3 {
                    for i in 0..LANES {
                        h[k][i] = l[k][i] + v[k][i];
                    }
                }
                // Opposite L and V (to within rounding) have no half vector, as the
                // reference has it (`lighting::half_vector`).
                let (h, len) = unit(&h);
                let d = dot(n, &h);
                let mut s = [0.0; LANES];
                for i in 0..LANES {
                    s[i] = if len[i] >= HALF_VECTOR_MIN { d[i] } else { 0.0 };
                }
                s
            } else {
                let r: [L; 3] = std::array::from_fn(|k| {
                    let mut r = [0.0; LANES];
                    for i in 0..LANES {
                        r[i] = n[k][i] * (2.0 * n_dot_l[i]) - l[k][i];
                    }
                    r
                });
                dot(&r, v)
            };
            for x in &mut s {
                // NaN fails both comparisons and becomes 0.
                *x = if *x > 0.0 { x.min(1.0) } else { 0.0 };
            }
            specular_dot = s;
        }
        let mut factor = [1.0f32; LANES];
        if attenuation && light.positional {
            let [k_c, k_l, k_q] = light.k;
            for i in 0..LANES {
                let d = distance[i];
                // A zero coefficient drops its term, so 0·∞ makes no NaN.
                let lin = if k_l != 0.0 { k_l * d } else { 0.0 };
                let quad = if k_q != 0.0 { k_q * d * d } else { 0.0 };
                let att = 1.0 / (k_c + lin + quad);
                let att = if att.is_finite() { att } else { 1.0 };
                factor[i] = if self.clamp_attenuation {
                    att.min(1.0)
                } else {
                    att
                };
            }
        }
        if let Some((axis, cos_cutoff, exponent)) = light.spot {
            for i in 0..LANES {
                let cos_angle = -(l[0][i] * axis[0] + l[1][i] * axis[1] + l[2][i] * axis[2]);
                let spot = if cos_angle >= cos_cutoff {
                    cos_angle.max(0.0).powf(exponent)
                } else {
                    0.0
                };
                factor[i] *= spot;
            }
        }
        [positive, specular_dot, factor]
    }

    /// `x^σ` at every lane, by squaring when σ is whole (as the reference's `powi`).
    fn power(&self, x: &L) -> L {
        let Some(mut e) = self.whole else {
            return x.map(|x| x.powf(self.shininess));
        };
        let (mut base, mut out) = (*x, [1.0f32; LANES]);
        loop {
            if e & 1 == 1 {
                for i in 0..LANES {
                    out[i] *= base[i];
                }
            }
            e >>= 1;
            // No square after the last bit: a dependent multiplication whose result no lane uses.
            if e == 0 {
                return out;
            }
            for b in &mut base {
                *b *= *b;
            }
        }
    }
}

/// Adds one light's colour at every lane to `sum`, from its factors (see [`Lanes::light`])
/// and the specular dot's power: the same operations whether the factors were just worked
/// out or kept from the last frame, so the same bits.
#[inline(always)]
fn colour(light: &Light, factors: &[L; 3], power: &L, sum: &mut [L; 3]) {
    let [ambient, diffuse, specular, _, _] = light.terms;
    let [positive, _, factor] = factors;
    for (k, s) in sum.iter_mut().enumerate() {
        let a = if ambient { light.ambient[k] } else { 0.0 };
        let d = if diffuse { light.diffuse[k] } else { 0.0 };
        let sp = if specular { light.specular[k] } else { 0.0 };
        for i in 0..LANES {
            // No highlight where the light is behind the surface (NaN fails and gets none).
            let lit = if positive[i] > 0.0 { power[i] } else { 0.0 };
            s[i] += (a + d * positive[i] + sp * lit) * factor[i];
        }
    }
}

/// [`crate::shade::lighting::apply_overflow`] at every lane, in f32: the colours within 0–1
/// by `rule` (NaN as 0), and whether each sum overflowed.
#[inline]
pub fn apply_overflow(sum: &[L; 3], rule: Overflow) -> ([L; 3], [bool; LANES]) {
    let mut c = [[0.0f32; LANES]; 3];
    for (c, s) in c.iter_mut().zip(sum) {
        for i in 0..LANES {
            c[i] = if s[i] > 0.0 { s[i].min(f32::MAX) } else { 0.0 };
        }
    }
    let mut max = [0.0f32; LANES];
    let mut over = [false; LANES];
    for i in 0..LANES {
        max[i] = c[0][i].max(c[1][i]).max(c[2][i]);
        over[i] = max[i] > 1.0;
    }
    // The rule chosen once, so that each arm is one loop over the lanes.
    match rule {
        Overflow::Clamp => {
            for c in &mut c {
                for x in c.iter_mut() {
                    *x = x.min(1.0);
                }
            }
        }
        Overflow::ScaleToMax => {
            for c in &mut c {
                for i in 0..LANES {
                    c[i] = if over[i] { c[i] / max[i] } else { c[i] };
                }
            }
        }
    }
    (c, over)
}

#[inline(always)]
fn dot(a: &[L; 3], b: &[L; 3]) -> L {
    let mut d = [0.0; LANES];
    for i in 0..LANES {
        d[i] = a[0][i] * b[0][i] + a[1][i] * b[1][i] + a[2][i] * b[2][i];
    }
    d
}

/// The unit vectors and lengths; zero (and length 0) where a vector is zero or not finite.
#[inline(always)]
fn unit(v: &[L; 3]) -> ([L; 3], L) {
    let len2 = dot(v, v);
    let mut len = [0.0; LANES];
    let mut inv = [0.0; LANES];
    for i in 0..LANES {
        let l = len2[i].sqrt();
        let ok = l > 0.0 && l.is_finite();
        len[i] = if ok { l } else { 0.0 };
        inv[i] = if ok { 1.0 / l } else { 0.0 };
    }
    let mut u = [[0.0; LANES]; 3];
    for (u, v) in u.iter_mut().zip(v) {
        for i in 0..LANES {
            // Selected, not multiplied by 0: a NaN component times 0 is still NaN.
            let x = v[i] * inv[i];
            u[i] = if len[i] > 0.0 { x } else { 0.0 };
        }
    }
    (u, len)
}

#[inline(always)]
fn normalize(v: &[L; 3]) -> [L; 3] {
    unit(v).0
}

/// `a` where `len > 0`, else `b`.
#[inline(always)]
fn select3(len: &L, a: &[L; 3], b: &[L; 3]) -> [L; 3] {
    std::array::from_fn(|k| {
        let mut out = [0.0; LANES];
        for i in 0..LANES {
            out[i] = if len[i] > 0.0 { a[k][i] } else { b[k][i] };
        }
        out
    })
}
