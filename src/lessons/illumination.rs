//! What the Illumination lesson shows beside the renderer (notes §5.3–5.4): the errata of the
//! notes' formulas, and material and light presets to start from.
//!
//! The lesson's state is a [`crate::scene::Scene`]; the formula is
//! [`crate::scene::Technique::formula`], its numbers at a clicked point
//! [`crate::lessons::explain::lighting::lighting_at_point`], the click probe
//! [`crate::shade::probe::probe`].

use super::Reasoning;
use serde::{Deserialize, Serialize};

use crate::scene::{Light, LightKind, Material, Scene, Technique};

/// The Illumination lesson as the student left it: the scene the panels edit and the two
/// display choices. The clicked point, the previews and the undo history are the app's.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct IlluminationLesson {
    /// The scene the panels edit.
    pub scene: Scene,
    /// Whether Phong and Blinn–Phong are shown side by side.
    pub compare_specular: bool,
    /// Whether pixels that overflowed are marked.
    pub show_overflow: bool,
}

impl Default for IlluminationLesson {
    fn default() -> Self {
        IlluminationLesson {
            scene: crate::scene::preset("phong_sphere").unwrap_or_default(),
            compare_specular: false,
            show_overflow: false,
        }
    }
}

/// Technique #3: where `N·L` comes from, and why `V` is not in it.
pub const LAMBERT: Reasoning = Reasoning {
    title: "Why N·L, and why the viewer drops out (technique #3)",
    body: "A beam of cross-section A that meets the surface at an angle θ from the normal \
           spreads over an area A/cos θ, so each unit of surface receives cos θ = N·L of what it \
           would receive head-on. A matte (Lambertian) surface scatters what it receives so that \
           it looks equally bright from every direction: seen at an angle a patch looks smaller, \
           by the cosine of the viewing angle, and it sends out less light that way, by the same \
           cosine, and the two cancel. So the brightness is I_p·k_d·(N·L) wherever the eye is: V \
           drops out. (The notes' \"scattered uniformly in all directions\" means this equal \
           brightness, not equal power per direction.) N·L < 0 means the light is behind the \
           surface, hence max(N·L, 0).",
};

/// Technique #4: the roles of the three attenuation terms.
pub const ATTENUATION: Reasoning = Reasoning {
    title: "What C, L and Q are for (technique #4)",
    body: "A point source's light spreads over a sphere of area 4πd², so it falls as 1/d²: the \
           quadratic term Q·d² is the physics. Alone it would give infinite light as d → 0, so \
           the constant term C keeps a close light finite: f ≤ 1/C (so C < 1 lets f exceed 1 \
           near the light, brightening rather than dimming). Real lamps are not points, and a \
           scene lit by one lamp lacks the light that everything else would reflect, so a pure \
           1/d² falls off too harshly; the linear term L·d gives a gentler fall. In the app the \
           three are OpenGL's k_c, k_l and k_q; set k_q alone to see the theory, k_c = 1 alone \
           for no attenuation at all.",
};

/// Technique #6: why the specular term has no object colour in it.
pub const HIGHLIGHT_COLOUR: Reasoning = Reasoning {
    title: "Why a highlight takes the light's colour (technique #6)",
    body: "Diffuse light enters the surface, meets the pigment, which absorbs some wavelengths, \
           and leaves in all directions coloured by the object: hence O_dλ in the diffuse term. \
           Specular light is reflected at the surface itself, before it reaches the pigment, so \
           it keeps the colour of the light: a polished brown dresser under a white light has \
           white highlights, not brown. That is why technique #6 multiplies k_s by I_pλ only. \
           Technique #7's O_sλ allows for surfaces, such as metals, whose reflection is coloured.",
};

/// Technique #6: the specular exponent between its two limits.
pub const SHININESS: Reasoning = Reasoning {
    title: "n = 1 versus n → ∞",
    body: "(R·V)ⁿ = cosⁿ α, with α the angle between the mirror direction R and the viewer V. \
           At n = 1 the highlight falls off as slowly as cos α does: half brightness at α = 60°, \
           a broad sheen over much of the object, a slightly glossy surface. The larger n, the \
           faster cosⁿ α falls away from α = 0: half brightness at 21° for n = 10, 6.7° for \
           n = 100, 0.67° for n = 10⁴. As n → ∞ only α = 0 is lit: the light is seen only in the \
           exact mirror direction, as in a perfect mirror, where a point light is a point.",
};

/// Where §5.3–5.4 of the notes and the math disagree: (what the notes say, what is right and
/// what the app does). The same entries, longer, are in `docs/errata.md`.
pub const ERRATA: [(&str, &str); 11] = [
    (
        "Technique #3: “we should use min(N·L, 0) to keep negative values out”.",
        "min keeps only the negative values. max(N·L, 0) is meant, and is what the app computes.",
    ),
    (
        "Figure 7: “V is not necessarily in the plane defined by V and N”.",
        "The plane of L and N is meant: R lies in it, V in general does not.",
    ),
    (
        "Technique #7 is “a close approximation to what OpenGL actually does”, with (R·V)^σ.",
        "OpenGL computes Blinn–Phong, (N·H)^σ with H = normalize(L + V), V = (0, 0, 1) unless \
         the viewer is local. The app offers both; n_Blinn ≈ 4·n_Phong gives a similar highlight.",
    ),
    (
        "The OpenGL equation multiplies by N·L and (R·V)^σ unclamped, for every light.",
        "OpenGL uses max(N·L, 0), max(N·H, 0), and no specular where N·L ≤ 0 (f_i = 0); \
         attenuation only for positional lights; the spot factor is max(−L·D, 0)^e inside the \
         cutoff, 0 outside, 1 at 180°. The app does the same in techniques #6 and #7, where the \
         notes' formula would light a surface from behind.",
    ),
    (
        "Technique #6: “For Phong shading … (R·V)^n”.",
        "That is Phong lighting, the illumination model; Phong shading is §5.5's interpolation \
         of normals. The app names the two apart.",
    ),
    (
        "Technique #4: f = 1/(C + Ld + Qd²), with L also the light vector.",
        "The app uses OpenGL's k_c, k_l, k_q, and defines 1/0 (all three zero, or k_c = 0 with \
         the light at the point) as 1.",
    ),
    (
        "§5.4: “reduce all values in proportion so that the greatest value is 1”.",
        "Read per pixel: its three components are divided by the largest when that exceeds 1, \
         which keeps the hue. Clamping each component shifts bright colours towards white.",
    ),
    (
        "Technique #6: Phong shading “developed by Phong Bui-Tong”.",
        "His name is Bùi Tường Phong, family name first as in Vietnamese; the model and the \
         shading carry his given name, Phong.",
    ),
    (
        "Technique #2 writes the ambient intensity I_a, technique #3 i_a.",
        "One quantity, two spellings (and I_aλ from technique #5 on). The app writes I_a, \
         OpenGL's global ambient M_a.",
    ),
    (
        "n is the specular exponent (technique #6) and the number of lights (OpenGL's sum to \
         n − 1).",
        "And, earlier, the n × n pattern size (§5.1) and a space's dimension (§3.1). Technique #7 \
         already writes the exponent σ; the app calls it the shininess and counts lights by i.",
    ),
    (
        "Technique #4 dims the light with distance: f = 1/(C + Ld + Qd²).",
        "Where C + Ld + Qd² < 1, f > 1 and the light brightens: the scene Attenuation brightens \
         has C = 0.5. The notes write no clamp; Foley et al. (eq. 16.8, §16.1.2) use min(f, 1). \
         The app computes the notes' formula unless the scene asks for the clamp; the \
         Techniques scene has C = 1, so f ≤ 1 and #4 dims.",
    ),
];

/// Where the scene's formula is evaluated, said beside the shading choice: the notes' OpenGL
/// equation is a *vertex* brightness (`V_λ`), which only Gouraud shading computes as such.
pub fn where_evaluated(scene: &Scene) -> &'static str {
    use crate::scene::Shading;
    match (scene.shading, scene.technique) {
        (Shading::Phong, Technique::OpenGl) => {
            "Phong shading evaluates the formula at every pixel, with the interpolated normal. \
             The notes (and OpenGL 1.x) give this equation per vertex, V_λ = vertex brightness; \
             choose Gouraud to light only the vertices and interpolate, as OpenGL does."
        }
        (Shading::Phong, _) => {
            "Phong shading evaluates the formula at every pixel, with the interpolated normal."
        }
        (Shading::Gouraud, _) => {
            "Gouraud shading evaluates the formula at each vertex and interpolates the colours \
             across the triangle, as OpenGL 1.x does with its vertex brightness V_λ."
        }
        (Shading::Flat, _) => {
            "Flat shading evaluates the formula once per triangle, with the face's normal."
        }
    }
}

/// A way to look at a prepared scene: its technique, and Foley's attenuation clamp as the scene
/// has it or set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Look {
    /// The technique rendered.
    pub technique: Technique,
    /// The scene's `clamp_attenuation`, `None` for the scene's own.
    pub clamp_attenuation: Option<bool>,
}

impl Look {
    /// `technique`, the rest as the scene has it.
    pub const fn technique(technique: Technique) -> Look {
        Look {
            technique,
            clamp_attenuation: None,
        }
    }

    /// The prepared scene `scene` seen this way.
    pub fn apply(self, scene: &Scene) -> Scene {
        Scene {
            technique: self.technique,
            clamp_attenuation: self.clamp_attenuation.unwrap_or(scene.clamp_attenuation),
            ..scene.clone()
        }
    }
}

/// What one step of a prepared scene does to the object's pixels, with the numbers that make
/// the lesson's words true: a change counts where a pixel's brightest channel (its sRGB code,
/// 0–255) moves by more than `codes`, and the step shows it in at least `share` of the
/// object's pixels.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Change {
    /// Both pictures are flat: every pixel of the object has the picture's one colour.
    Flat,
    /// No pixel gets brighter, and `share` of them get dimmer by more than `codes`.
    Dims {
        /// Codes of the brightest channel.
        codes: u8,
        /// Fraction of the object's pixels, 0–1.
        share: f64,
    },
    /// `share` of the pixels get brighter by more than `codes` (some may dim a little).
    Brightens {
        /// Codes of the brightest channel.
        codes: u8,
        /// Fraction of the object's pixels, 0–1.
        share: f64,
    },
    /// The first picture is grey, and in the second `share` of the pixels have channels
    /// more than `codes` apart.
    Colours {
        /// Codes between the largest and the smallest channel.
        codes: u8,
        /// Fraction of the object's pixels, 0–1.
        share: f64,
    },
    /// No channel of any pixel gets darker, and `share` of the pixels gain more than `codes`
    /// in every channel that was not already at 255: a white highlight.
    AddsWhite {
        /// Codes in every channel.
        codes: u8,
        /// Fraction of the object's pixels, 0–1.
        share: f64,
    },
    /// `share` of the pixels lose more than `codes` of blue against red: the highlight takes
    /// the specular colour `O_s`, which has less blue than red.
    Tints {
        /// Codes of blue lost beyond red's change.
        codes: u8,
        /// Fraction of the object's pixels, 0–1.
        share: f64,
    },
}

/// One step the lesson's texts describe: from one look at a prepared scene to the next, the
/// words that say what happens (as they stand in docs/lessons/illumination.md, the app's
/// "Things to try"), and the change they promise. `tests/core/shade.rs` renders each step
/// and checks the change.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    /// The prepared scene (`scene::preset`).
    pub scene: &'static str,
    /// The look before.
    pub from: Look,
    /// The look after.
    pub to: Look,
    /// What the lesson says, word for word.
    pub says: &'static str,
    /// What the pictures must show.
    pub change: Change,
}

/// The steps of the prepared scenes that the lesson describes, in the order the student takes
/// them: the notes' techniques #1 → #7 on the `techniques` scene, then the `C < 1` erratum on
/// `attenuation_brightens`. The thresholds are what 128 × 128 renders show with a margin
/// (`every_described_step_changes_the_picture_as_the_lesson_says` prints the measured shares).
pub const STEPS: [Step; 8] = [
    Step {
        scene: "techniques",
        from: Look::technique(Technique::T1),
        to: Look::technique(Technique::T2),
        says: "#1 and #2 are flat discs",
        change: Change::Flat,
    },
    Step {
        scene: "techniques",
        from: Look::technique(Technique::T2),
        to: Look::technique(Technique::T3),
        says: "#3 gives the shape",
        change: Change::Brightens {
            codes: 20,
            share: 0.4,
        },
    },
    Step {
        scene: "techniques",
        from: Look::technique(Technique::T3),
        to: Look::technique(Technique::T4),
        says: "#4 dims it with distance",
        change: Change::Dims {
            codes: 10,
            share: 0.4,
        },
    },
    Step {
        scene: "techniques",
        from: Look::technique(Technique::T4),
        to: Look::technique(Technique::T5),
        says: "#5 colours it",
        change: Change::Colours {
            codes: 20,
            share: 0.9,
        },
    },
    Step {
        scene: "techniques",
        from: Look::technique(Technique::T5),
        to: Look::technique(Technique::T6),
        says: "#6 adds a white highlight",
        change: Change::AddsWhite {
            codes: 10,
            share: 0.02,
        },
    },
    Step {
        scene: "techniques",
        from: Look::technique(Technique::T6),
        to: Look::technique(Technique::T7),
        says: "#7 tints it",
        change: Change::Tints {
            codes: 5,
            share: 0.02,
        },
    },
    Step {
        scene: "attenuation_brightens",
        from: Look::technique(Technique::T3),
        to: Look::technique(Technique::T4),
        says: "#4 brightens the near side of the sphere",
        change: Change::Brightens {
            codes: 3,
            share: 0.2,
        },
    },
    Step {
        scene: "attenuation_brightens",
        from: Look::technique(Technique::T4),
        to: Look {
            technique: Technique::T4,
            clamp_attenuation: Some(true),
        },
        says: "Foley's clamp takes the brightening away",
        change: Change::Dims {
            codes: 3,
            share: 0.2,
        },
    },
];

/// The classic OpenGL material table (from *Advanced Graphics Programming Using OpenGL*,
/// McReynolds and Blythe): (name, material), shininess as the table's value × 128.
pub fn material_presets() -> Vec<(&'static str, Material)> {
    let m = |ambient: [f64; 3], diffuse: [f64; 3], specular: [f64; 3], shininess: f64| {
        let rgba = |c: [f64; 3]| [c[0], c[1], c[2], 1.0];
        Material {
            ambient: rgba(ambient),
            diffuse: rgba(diffuse),
            specular: rgba(specular),
            shininess,
            ..Material::default()
        }
    };
    vec![
        (
            "brass",
            m(
                [0.329412, 0.223529, 0.027451],
                [0.780392, 0.568627, 0.113725],
                [0.992157, 0.941176, 0.807843],
                27.897_44,
            ),
        ),
        (
            "bronze",
            m(
                [0.2125, 0.1275, 0.054],
                [0.714, 0.4284, 0.18144],
                [0.393548, 0.271906, 0.166721],
                25.6,
            ),
        ),
        (
            "chrome",
            m(
                [0.25, 0.25, 0.25],
                [0.4, 0.4, 0.4],
                [0.774597, 0.774597, 0.774597],
                76.8,
            ),
        ),
        (
            "copper",
            m(
                [0.19125, 0.0735, 0.0225],
                [0.7038, 0.27048, 0.0828],
                [0.256777, 0.137622, 0.086014],
                12.8,
            ),
        ),
        (
            "gold",
            m(
                [0.24725, 0.1995, 0.0745],
                [0.75164, 0.60648, 0.22648],
                [0.628281, 0.555802, 0.366065],
                51.2,
            ),
        ),
        (
            "silver",
            m(
                [0.19225, 0.19225, 0.19225],
                [0.50754, 0.50754, 0.50754],
                [0.508273, 0.508273, 0.508273],
                51.2,
            ),
        ),
        (
            "emerald",
            m(
                [0.0215, 0.1745, 0.0215],
                [0.07568, 0.61424, 0.07568],
                [0.633, 0.727811, 0.633],
                76.8,
            ),
        ),
        (
            "pearl",
            m(
                [0.25, 0.20725, 0.20725],
                [1.0, 0.829, 0.829],
                [0.296648, 0.296648, 0.296648],
                11.264,
            ),
        ),
        (
            "black plastic",
            m([0.0, 0.0, 0.0], [0.01, 0.01, 0.01], [0.5, 0.5, 0.5], 32.0),
        ),
        (
            "red plastic",
            m([0.0, 0.0, 0.0], [0.5, 0.0, 0.0], [0.7, 0.6, 0.6], 32.0),
        ),
        (
            "white plastic",
            m([0.0, 0.0, 0.0], [0.55, 0.55, 0.55], [0.7, 0.7, 0.7], 32.0),
        ),
        (
            "black rubber",
            m(
                [0.02, 0.02, 0.02],
                [0.01, 0.01, 0.01],
                [0.4, 0.4, 0.4],
                10.0,
            ),
        ),
        (
            "red rubber",
            m([0.05, 0.0, 0.0], [0.5, 0.4, 0.4], [0.7, 0.04, 0.04], 10.0),
        ),
    ]
}

/// Lights to start from: (name, light), in world space.
pub fn light_presets() -> Vec<(&'static str, Light)> {
    let white = [1.0, 1.0, 1.0, 1.0];
    vec![
        ("OpenGL default (light 0)", Light::default()),
        (
            "key, directional from upper right",
            Light {
                position: [1.0, 1.0, 1.0],
                ..Light::default()
            },
        ),
        (
            "fill, cool and dim",
            Light {
                position: [-1.0, 0.3, 0.8],
                diffuse: [0.25, 0.3, 0.45, 1.0],
                specular: [0.1, 0.1, 0.1, 1.0],
                ..Light::default()
            },
        ),
        (
            "warm bulb, attenuated",
            Light {
                kind: LightKind::Positional,
                position: [2.0, 2.0, 2.0],
                diffuse: [1.0, 0.85, 0.6, 1.0],
                specular: white,
                k_c: 1.0,
                k_l: 0.1,
                k_q: 0.05,
                ..Light::default()
            },
        ),
        (
            "spot from above",
            Light {
                kind: LightKind::Positional,
                position: [0.0, 3.0, 0.0],
                spot_direction: [0.0, -1.0, 0.0],
                spot_cutoff_deg: 25.0,
                spot_exponent: 10.0,
                ..Light::default()
            },
        ),
        (
            "ambient only",
            Light {
                ambient: [0.3, 0.3, 0.3, 1.0],
                diffuse: [0.0, 0.0, 0.0, 1.0],
                specular: [0.0, 0.0, 0.0, 1.0],
                ..Light::default()
            },
        ),
    ]
}

impl super::Check for IlluminationLesson {
    fn check(&self) -> Result<(), String> {
        self.scene.validate_values().map_err(|e| e.to_string())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Scene, preset};

    #[test]
    fn every_preset_makes_a_valid_scene() {
        let base = preset("phong_sphere").unwrap();
        for (name, material) in material_presets() {
            let mut s: Scene = base.clone();
            s.objects[0].material = material;
            s.validate().unwrap_or_else(|e| panic!("{name}: {e}"));
        }
        for (name, light) in light_presets() {
            let mut s = base.clone();
            s.lights = vec![light];
            s.validate().unwrap_or_else(|e| panic!("{name}: {e}"));
        }
        let brass = &material_presets()[0].1;
        assert_eq!(brass.diffuse[0], 0.780392);
        assert!(ERRATA.iter().all(|(a, b)| !a.is_empty() && !b.is_empty()));
    }
}
