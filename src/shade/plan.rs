//! The render plan: what a scene needs computed, decided before any pixel is drawn.
//!
//! The renderer simulates only what can change the picture. [`Plan::compile`] lists the stages
//! that run and, for each light, the terms evaluated, skipping:
//!
//! - a light's specular (or ambient, or diffuse) term when its product with every object's
//!   material is zero in every channel — `0 · x = 0` for every finite `x`;
//! - attenuation for directional lights (defined as 1) and where `(k_c, k_l, k_q) = (1, 0, 0)`
//!   (`1/(1 + 0·d + 0·d²) = 1` exactly);
//! - spot math where the cutoff is 180° (the factor is 1 by definition);
//! - disabled lights, and lights all of whose products are zero, entirely;
//! - per-pixel lighting in flat shading (once per face) and Gouraud shading (once per vertex);
//! - the z-buffer when nothing can overlap: at most one object, and it is a plane or a convex
//!   shape (sphere, cube) with back-face culling — the front faces of a convex surface never
//!   cover the same pixel, and the fill rule draws shared edges once (a mirroring transform,
//!   a negative scale, reverses the winding, and the renderer's cull test reverses with it);
//! - the grey conversion unless the output is grey or bilevel, halftoning unless it is bilevel,
//!   and the gamma pass when γ = 1.
//!
//! Each skip leaves the picture bit-identical: [`Plan::all_stages`] runs everything that cannot
//! change the picture by definition (every term of every light, disabled ones evaluated and
//! discarded; lighting at every pixel; the z-buffer; the gamma pass), and the tests compare the
//! two pixel for pixel. Output choices (grey, halftone) and back-face culling change the
//! picture, so they are never forced on.

use serde::{Deserialize, Serialize};

use crate::scene::{LightKind, Output, Scene, Shading, Shape};
use crate::shade::lighting::{
    EyeLight, Products, Terms, technique_attenuates, technique_has_spots,
};

/// One stage of the renderer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Stage {
    /// Object to eye to clip space, every vertex.
    TransformVertices,
    /// Clipping to the near and far planes before the divide.
    ClipNear,
    /// Dropping triangles that face away.
    CullBackFaces,
    /// The lighting model once per triangle (flat shading).
    LightPerFace,
    /// The lighting model once per vertex (Gouraud shading).
    LightPerVertex,
    /// The lighting model at every pixel (Phong shading, or the all-stages path).
    LightPerPixel,
    /// Scan conversion with the fill rule.
    Rasterize,
    /// The depth test against the z-buffer.
    DepthTest,
    /// Interpolating vertex colours along edges and spans (Gouraud shading).
    InterpolateColours,
    /// Interpolating normals and positions (Phong shading).
    InterpolateNormals,
    /// The overflow rule, clamp or scale-to-max (notes §5.4).
    Overflow,
    /// Luminance, for grey and bilevel output.
    Grey,
    /// Raising intensities to 1/γ.
    Gamma,
    /// Clustered-dot ordered dithering to black and white.
    Halftone,
    /// sRGB encoding into the pixmap.
    Encode,
}

impl Stage {
    /// The stage's name as the plan prints it.
    pub fn name(self) -> &'static str {
        match self {
            Stage::TransformVertices => "transform vertices",
            Stage::ClipNear => "clip near and far",
            Stage::CullBackFaces => "cull back faces",
            Stage::LightPerFace => "light per face",
            Stage::LightPerVertex => "light per vertex",
            Stage::LightPerPixel => "light per pixel",
            Stage::Rasterize => "rasterize",
            Stage::DepthTest => "z-buffer",
            Stage::InterpolateColours => "interpolate colours",
            Stage::InterpolateNormals => "interpolate normals",
            Stage::Overflow => "overflow rule",
            Stage::Grey => "grey",
            Stage::Gamma => "gamma",
            Stage::Halftone => "halftone",
            Stage::Encode => "encode sRGB",
        }
    }
}

/// The terms evaluated for one light.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct LightPlan {
    /// The light's index in the scene.
    pub index: usize,
    /// Which of its terms run.
    pub terms: Terms,
}

/// The arithmetic at every pixel: the perspective-correct barycentrics, Gouraud's colours
/// and Phong's points, normals and lighting.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Precision {
    /// f32, eight points at a time ([`crate::shade::lanes`]): at most one 8-bit level from
    /// the reference over every preset, several times faster.
    #[default]
    Lanes,
    /// f64, one point at a time: the reference the lanes are tested against.
    Reference,
}

impl Precision {
    /// How the plan prints it.
    pub fn name(self) -> &'static str {
        match self {
            Precision::Lanes => "f32, 8 lanes",
            Precision::Reference => "f64 (reference)",
        }
    }
}

/// What the renderer will compute for a scene.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Plan {
    /// The stages that run, in pipeline order.
    pub stage_list: Vec<Stage>,
    /// The lights evaluated, with their terms; lights not listed cost nothing.
    pub lights: Vec<LightPlan>,
    /// Whether this is the all-stages plan (nothing skipped).
    pub all_stages: bool,
    /// The per-pixel lighting's arithmetic (the all-stages plan's is the reference).
    pub precision: Precision,
}

impl Plan {
    /// The plan for `scene`, skipping everything that cannot change the picture.
    pub fn compile(scene: &Scene) -> Plan {
        Plan::build(scene, false)
    }

    /// The plan that skips nothing that the picture does not itself rule out (for the tests
    /// that prove the skipping exact, and the benches that measure it).
    pub fn all_stages(scene: &Scene) -> Plan {
        Plan::build(scene, true)
    }

    fn build(scene: &Scene, all: bool) -> Plan {
        let mut stages = vec![Stage::TransformVertices, Stage::ClipNear];
        if scene.cull_back_faces {
            stages.push(Stage::CullBackFaces);
        }
        match (all, scene.shading) {
            (false, Shading::Flat) => stages.push(Stage::LightPerFace),
            (false, Shading::Gouraud) => stages.push(Stage::LightPerVertex),
            _ => stages.push(Stage::LightPerPixel),
        }
        stages.push(Stage::Rasterize);
        if all || !no_overlap(scene) {
            stages.push(Stage::DepthTest);
        }
        match scene.shading {
            Shading::Flat => {}
            Shading::Gouraud => stages.push(Stage::InterpolateColours),
            Shading::Phong => stages.push(Stage::InterpolateNormals),
        }
        stages.push(Stage::Overflow);
        if scene.output != Output::Colour {
            stages.push(Stage::Grey);
        }
        if all || scene.gamma != 1.0 {
            stages.push(Stage::Gamma);
        }
        if matches!(scene.output, Output::Bilevel { .. }) {
            stages.push(Stage::Halftone);
        }
        stages.push(Stage::Encode);

        let lights = scene
            .lights
            .iter()
            .enumerate()
            .filter_map(|(index, light)| {
                if all {
                    return Some(LightPlan {
                        index,
                        terms: Terms::ALL,
                    });
                }
                if !light.enabled {
                    return None;
                }
                let eye = EyeLight::from_scene(light, index, &glam::DMat4::IDENTITY);
                let mut terms = Terms::default();
                for object in &scene.objects {
                    let t = Products::new(scene.technique, &object.material, &eye).nonzero();
                    terms.ambient |= t.ambient;
                    terms.diffuse |= t.diffuse;
                    terms.specular |= t.specular;
                }
                if !terms.any_colour() {
                    return None;
                }
                terms.attenuation = technique_attenuates(scene.technique)
                    && light.kind == LightKind::Positional
                    && eye.attenuates();
                terms.spot = technique_has_spots(scene.technique) && eye.is_spot();
                Some(LightPlan { index, terms })
            })
            .collect();
        Plan {
            stage_list: stages,
            lights,
            all_stages: all,
            precision: if all {
                Precision::Reference
            } else {
                Precision::Lanes
            },
        }
    }

    /// The same plan lighting pixels with `precision`.
    pub fn with_precision(self, precision: Precision) -> Plan {
        Plan { precision, ..self }
    }

    /// The names of the stages that run, in order.
    pub fn stages(&self) -> Vec<&'static str> {
        self.stage_list.iter().map(|s| s.name()).collect()
    }

    /// Whether `stage` runs.
    pub fn runs(&self, stage: Stage) -> bool {
        self.stage_list.contains(&stage)
    }

    /// The terms evaluated for scene light `index` (none for a skipped light).
    pub fn light_terms(&self, index: usize) -> Terms {
        self.lights
            .iter()
            .find(|l| l.index == index)
            .map(|l| l.terms)
            .unwrap_or_default()
    }

    /// The plan as the CLI's JSON: `{"stages":[..],"lights":[{"index":0,"terms":[..]}]}`.
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({
            "stages": self.stages(),
            "lights": self.lights.iter().map(|l| serde_json::json!({
                "index": l.index,
                "terms": l.terms.names(),
            })).collect::<Vec<_>>(),
        })
    }

    /// The plan as readable lines: the stages, then one line per evaluated light.
    pub fn to_table(&self) -> String {
        let mut text = String::from("stages:\n");
        for name in self.stages() {
            text += &format!("  {name}\n");
        }
        if self.runs(Stage::LightPerPixel) {
            text += &format!("per-pixel lighting: {}\n", self.precision.name());
        }
        if self.runs(Stage::InterpolateColours) && !self.runs(Stage::LightPerPixel) {
            text += &format!("colour interpolation: {}\n", self.precision.name());
        }
        if self.lights.is_empty() {
            text += "lights: none evaluated\n";
        } else {
            text += "lights:\n";
            for l in &self.lights {
                text += &format!("  {}: {}\n", l.index, l.terms.names().join(", "));
            }
        }
        text
    }
}

/// Whether no two fragments of the scene can land on the same pixel.
fn no_overlap(scene: &Scene) -> bool {
    match scene.objects.as_slice() {
        [] => true,
        [only] => match only.shape {
            Shape::Plane => true,
            Shape::Sphere { .. } | Shape::Cube => scene.cull_back_faces,
            Shape::Torus { .. } | Shape::Obj { .. } => false,
        },
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Light, Technique, preset};

    #[test]
    fn the_phong_sphere_plan() {
        let plan = Plan::compile(&preset("phong_sphere").unwrap());
        assert!(plan.runs(Stage::LightPerPixel));
        assert!(!plan.runs(Stage::DepthTest), "one convex culled object");
        assert!(!plan.runs(Stage::Gamma) && !plan.runs(Stage::Halftone));
        assert_eq!(plan.lights.len(), 3);
        // Light 0: positional with (1, 0, 0): no attenuation; light 1 directional; light 2
        // has k_l > 0. Their ambient is black: no ambient term.
        assert_eq!(plan.light_terms(0).names(), ["diffuse", "specular"]);
        assert_eq!(plan.light_terms(1).names(), ["diffuse", "specular"]);
        assert_eq!(
            plan.light_terms(2).names(),
            ["diffuse", "specular", "attenuation"]
        );
    }

    #[test]
    fn skipped_lights_and_terms() {
        let mut scene = preset("phong_sphere").unwrap();
        scene.lights[1].enabled = false;
        scene.objects[0].material.specular = [0.0, 0.0, 0.0, 1.0];
        scene.lights.push(Light {
            spot_cutoff_deg: 30.0,
            ..Light::default()
        });
        let plan = Plan::compile(&scene);
        assert!(plan.lights.iter().all(|l| l.index != 1), "disabled");
        assert!(plan.lights.iter().all(|l| !l.terms.specular));
        assert!(plan.light_terms(3).spot);
        scene.technique = Technique::T3;
        let plan = Plan::compile(&scene);
        assert!(
            plan.lights
                .iter()
                .all(|l| !l.terms.spot && !l.terms.attenuation)
        );
        scene.technique = Technique::T1;
        assert!(Plan::compile(&scene).lights.is_empty());
    }

    #[test]
    fn shading_and_output_stages() {
        let mut scene = preset("mach_bands").unwrap();
        assert!(Plan::compile(&scene).runs(Stage::LightPerFace));
        scene.shading = Shading::Gouraud;
        assert!(Plan::compile(&scene).runs(Stage::LightPerVertex));
        scene.output = Output::Bilevel { n: 4 };
        scene.gamma = 2.2;
        let plan = Plan::compile(&scene);
        assert!(plan.runs(Stage::Grey) && plan.runs(Stage::Halftone) && plan.runs(Stage::Gamma));
        let teapot = Plan::compile(&preset("teapot").unwrap());
        assert!(teapot.runs(Stage::DepthTest));
        let all = Plan::all_stages(&preset("mach_bands").unwrap());
        assert!(
            all.runs(Stage::LightPerPixel) && all.runs(Stage::DepthTest) && all.runs(Stage::Gamma)
        );
    }

    #[test]
    fn json_has_the_documented_shape() {
        let json = Plan::compile(&preset("phong_sphere").unwrap()).to_json();
        assert!(
            json["stages"]
                .as_array()
                .unwrap()
                .iter()
                .any(|s| s == "light per pixel")
        );
        assert_eq!(json["lights"][2]["index"], 2);
        assert_eq!(
            json["lights"][2]["terms"],
            serde_json::json!(["diffuse", "specular", "attenuation"])
        );
    }
}
