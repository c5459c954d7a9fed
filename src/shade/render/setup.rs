//! The lighting of one frame, set up before its rows: each object's compiled shader (and its
//! f32 lanes), the colours lit once per face (flat) or vertex (Gouraud), the settings of the
//! last stages, and the [`Rows`] path that shades the rows. It is everything a lighting-only
//! edit changes: a re-shade sets it up again over the last frame's geometry.
//!
//! Flat and Gouraud light once per face or vertex in f64; with [`PARALLEL_ITEMS`](super::bands::PARALLEL_ITEMS) triangles or
//! more, flat's face lighting and Gouraud's colour planes run in two halves. A shader with a
//! number beyond f32's comfortable range (a light at 10³⁰⁸) keeps Phong on the f64 reference,
//! and the frame's plan says so ([`Lighting::honest`]).

use glam::DVec3;

use super::counters::Counters;
use super::front::{Geometry, ObjectGeometry, Prepared};
use super::output::clustered_dot_thresholds;
use super::shade_lanes::ColourPlanes;
use crate::error::Error;
use crate::scene::{Output, Overflow, Scene, Shading};
use crate::shade::encode::encoder;
use crate::shade::lanes::Lanes;
use crate::shade::lighting::{EyeLight, Shader, apply_overflow, rgb};
use crate::shade::plan::{Plan, Precision, Stage};

/// The lighting of one frame: the compiled shaders, the colours computed once per face or
/// vertex, and the last stages' settings. Everything a lighting-only edit changes.
pub(super) struct Lighting {
    pub(super) shaders: Vec<Shader>,
    /// Each object's shader in f32 lanes, when Phong shading lights pixels with
    /// [`Precision::Lanes`] and the object's numbers fit f32. Unless every object has one, the
    /// whole frame takes the f64 reference (and its plan says so).
    pub(super) lanes: Vec<Option<Lanes>>,
    /// The light factors a pixel keeps ([`Lanes::factor_count`], the same for every object:
    /// the scene's lights).
    pub(super) factor_count: usize,
    /// Flat shading's colour of each prepared triangle and whether its sum overflowed.
    pub(super) flat: Vec<(DVec3, bool)>,
    /// Gouraud shading's vertex colours (after the overflow rule) and the sum's largest
    /// component, at the corners of each prepared triangle: one load per pixel.
    pub(super) corners: Vec<[(DVec3, f64); 3]>,
    /// In f32 lanes, the planes of those over `w`, and of `1/w`, per prepared triangle
    /// (`None` where they do not fit f32).
    pub(super) colour_planes: Vec<Option<ColourPlanes>>,
    /// How the rows are shaded.
    pub(super) rows: Rows,
    pub(super) shading: Shading,
    pub(super) overflow: Overflow,
    pub(super) grey: bool,
    pub(super) gamma: Option<f64>,
    /// The clustered-dot thresholds when the output is bilevel.
    pub(super) halftone: Option<Vec<f32>>,
    pub(super) halftone_n: u32,
    pub(super) background: DVec3,
    pub(super) background_code: [u8; 4],
    /// Whether pixels are encoded as they are shaded: in f32 lanes, and none of grey, gamma
    /// and halftone runs (which need the linear colour first).
    pub(super) encoded: bool,
    /// The lighting done once per face or vertex.
    pub(super) counters: Counters,
}

/// How a frame's rows are shaded, chosen once when its lighting is set up: each shading's fast
/// path beside its f64 reference, and the all-stages path.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Rows {
    /// Flat shading: each run filled with its face's colour, lit once per face (in f64).
    Faces,
    /// Gouraud shading: the colours lit once per vertex, mixed at each pixel in f32 lanes
    /// from the triangle's colour planes, or in f64 from its corners.
    Gouraud(Precision),
    /// Phong shading: each pixel's point and normal interpolated and lit, eight at a time in
    /// f32 lanes (when every object's shader fits f32), or a fragment at a time in f64.
    Phong(Precision),
    /// The all-stages plan: every fragment lit where it is, whatever the shading, in f64.
    AllStages,
}

/// The shaders of every object of `scene` under the plan's terms.
pub(in crate::shade) fn shaders(scene: &Scene, plan: &Plan) -> Vec<Shader> {
    let view = scene.camera.view_from_world();
    let lights = EyeLight::all_from_scene(&scene.lights, &view);
    let terms: Vec<_> = (0..lights.len()).map(|i| plan.light_terms(i)).collect();
    let enabled: Vec<bool> = scene.lights.iter().map(|l| l.enabled).collect();
    let m_a = rgb(scene.global_ambient);
    scene
        .objects
        .iter()
        .map(|object| {
            Shader::new(
                scene.technique,
                &object.material,
                m_a,
                &lights,
                &terms,
                &enabled,
                scene.specular_model,
                scene.local_viewer,
            )
            .with_attenuation_clamp(scene.clamp_attenuation, scene.technique)
        })
        .collect()
}

impl Lighting {
    /// Compiles the lighting of `scene` over `geometry` and lights each drawn face (flat) or
    /// vertex (Gouraud) once.
    pub(super) fn new(scene: &Scene, geometry: &Geometry, plan: &Plan) -> Result<Lighting, Error> {
        scene.validate_values()?;
        let halftone_n = match scene.output {
            Output::Bilevel { n } => n,
            _ => 0,
        };
        let shaders = shaders(scene, plan);
        let background = apply_overflow(DVec3::from(scene.background), Overflow::Clamp).0;
        let f32_lanes = !plan.all_stages && plan.precision == Precision::Lanes;
        let in_lanes = scene.shading == Shading::Phong && f32_lanes;
        let precision = |lanes| {
            if lanes {
                Precision::Lanes
            } else {
                Precision::Reference
            }
        };
        let lanes: Vec<Option<Lanes>> = shaders
            .iter()
            .zip(&geometry.objects)
            .map(|(shader, object)| {
                let extent = object
                    .p_eye
                    .iter()
                    .fold(0.0f64, |m, p| m.max(p.abs().max_element()));
                in_lanes.then(|| Lanes::new(shader, extent)).flatten()
            })
            .collect();
        let factor_count = lanes.iter().flatten().next().map_or(0, Lanes::factor_count);
        let rows = match scene.shading {
            _ if plan.all_stages => Rows::AllStages,
            Shading::Flat => Rows::Faces,
            Shading::Gouraud => Rows::Gouraud(precision(f32_lanes)),
            Shading::Phong => {
                let every = !lanes.is_empty() && lanes.iter().all(Option::is_some);
                Rows::Phong(precision(in_lanes && every))
            }
        };
        let mut light = Lighting {
            shaders,
            lanes,
            factor_count,
            flat: Vec::new(),
            corners: Vec::new(),
            colour_planes: Vec::new(),
            rows,
            shading: scene.shading,
            overflow: scene.overflow,
            grey: plan.runs(Stage::Grey),
            gamma: plan.runs(Stage::Gamma).then_some(scene.gamma),
            halftone: plan
                .runs(Stage::Halftone)
                .then(|| clustered_dot_thresholds(halftone_n))
                .transpose()?,
            halftone_n,
            background,
            background_code: encoder().rgba(background),
            encoded: false,
            counters: Counters::default(),
        };
        light.encoded =
            f32_lanes && !light.grey && light.gamma.is_none() && light.halftone.is_none();
        if light.shaders.len() != geometry.objects.len() {
            return Err(Error::Input(
                "a re-shade needs the scene's objects of its last full render".into(),
            ));
        }
        light.light_faces_and_vertices(geometry);
        Ok(light)
    }

    /// `plan`, saying [`Precision::Reference`] when it asked for lanes that a number out of
    /// f32's range ruled out.
    pub(super) fn honest(&self, plan: Plan) -> Plan {
        if plan.precision == Precision::Lanes && self.shading == Shading::Phong && !self.in_lanes()
        {
            plan.with_precision(Precision::Reference)
        } else {
            plan
        }
    }

    /// Whether every object's pixels are lit in f32 lanes.
    pub(super) fn in_lanes(&self) -> bool {
        self.rows == Rows::Phong(Precision::Lanes)
    }

    /// Whether `last`'s lanes left factors that light this frame's pixels too.
    pub(super) fn same_factors(&self, last: &[Option<Lanes>]) -> bool {
        self.lanes.len() == last.len()
            && self.lanes.iter().zip(last).all(|(a, b)| match (a, b) {
                (Some(a), Some(b)) => a.same_factors(b),
                _ => false,
            })
    }

    pub(super) fn light_faces_and_vertices(&mut self, geometry: &Geometry) {
        if self.rows == Rows::AllStages {
            return;
        }
        let mut c = Counters::default();
        match self.shading {
            Shading::Flat => {
                let ((mut flat, c0), (rest, c1)) = (geometry.prepared)
                    .in_halves(|_, prepared| self.light_faces(geometry, prepared));
                flat.extend(rest);
                self.flat = flat;
                c.add(&c0);
                c.add(&c1);
            }
            Shading::Gouraud => {
                // Each vertex is lit once, however many triangles share it.
                let mut lit: Vec<Vec<Option<(DVec3, f64)>>> = geometry
                    .objects
                    .iter()
                    .map(|o| vec![None; o.p_eye.len()])
                    .collect();
                let mut corners = Vec::with_capacity(geometry.prepared.len());
                for prep in geometry.prepared.iter() {
                    let object = &geometry.objects[prep.object];
                    let tri = object.mesh.triangles[prep.triangle];
                    let mut corner = |i: u32| {
                        *lit[prep.object][i as usize].get_or_insert_with(|| {
                            c.vertex_lightings += 1;
                            self.vertex_colour(prep.object, object, i, &mut c)
                        })
                    };
                    corners.push([corner(tri[0]), corner(tri[1]), corner(tri[2])]);
                }
                if self.rows == Rows::Gouraud(Precision::Lanes) {
                    let (mut planes, rest) = geometry.prepared.in_halves(|from, prepared| {
                        let planes = prepared
                            .iter()
                            .zip(&corners[from..])
                            .map(|(p, corners)| ColourPlanes::new(&p.setup, corners));
                        planes.collect::<Vec<_>>()
                    });
                    planes.extend(rest);
                    self.colour_planes = planes;
                }
                self.corners = corners;
            }
            Shading::Phong => {}
        }
        self.counters.add(&c);
    }

    /// Flat shading's colour of each of `prepared`, lit at the face's centroid, and whether its
    /// sum overflowed; the counters (and terms) of the lighting.
    pub(super) fn light_faces(
        &self,
        geometry: &Geometry,
        prepared: &[Prepared],
    ) -> (Vec<(DVec3, bool)>, Counters) {
        let mut c = Counters::default();
        let mut flat = Vec::with_capacity(prepared.len());
        // The pieces of one clipped triangle are consecutive and share its colour.
        let mut last = None;
        for prep in prepared {
            let key = (prep.object, prep.triangle);
            if let Some((k, colour)) = last
                && k == key
            {
                flat.push(colour);
                continue;
            }
            let object = &geometry.objects[prep.object];
            let (p, n) = object.face(object.mesh.triangles[prep.triangle]);
            c.face_lightings += 1;
            let sum = self.shaders[prep.object].shade(p, n, &mut c.terms);
            c.overflow_rule += 1;
            let colour = apply_overflow(sum, self.overflow);
            flat.push(colour);
            last = Some((key, colour));
        }
        (flat, c)
    }

    /// Gouraud's colour at vertex `i` of object `o` (after the overflow rule) and its sum's
    /// largest component, which the pixels between vertices interpolate.
    pub(super) fn vertex_colour(
        &self,
        o: usize,
        object: &ObjectGeometry,
        i: u32,
        c: &mut Counters,
    ) -> (DVec3, f64) {
        let (p, n) = (object.p_eye[i as usize], object.n_eye[i as usize]);
        let sum = self.shaders[o].shade(p, n, &mut c.terms);
        c.overflow_rule += 1;
        (apply_overflow(sum, self.overflow).0, sane_max(sum))
    }
}

pub(super) fn sane_max(c: DVec3) -> f64 {
    let m = c.max_element();
    if m.is_nan() { 0.0 } else { m }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::preset;
    use crate::shade::mesh::MeshCache;
    use crate::shade::render::bands::PARALLEL_ITEMS;

    #[test]
    fn preparing_and_lighting_in_halves_is_doing_it_in_one_go() {
        let mut scene = preset("phong_sphere").unwrap();
        scene.objects.truncate(1);
        scene.objects[0].shape = crate::scene::Shape::Sphere {
            stacks: 50,
            slices: 100,
        };
        scene.shading = Shading::Flat;
        let plan = Plan::compile(&scene);
        let geometry = Geometry::new(&scene, 200, 160, &plan, &MeshCache::default()).unwrap();
        let lighting = Lighting::new(&scene, &geometry, &plan).unwrap();
        // Enough triangles that the halves ran on two threads.
        let total = 2 * 50 * 100;
        assert!(total >= PARALLEL_ITEMS && geometry.prepared.len() >= PARALLEL_ITEMS);
        let clip_from_view = scene.camera.clip_from_view(200, 160);
        let vertices = geometry.vertices(&clip_from_view).unwrap();
        let (one_go, _) = geometry
            .prepare_range(&vertices, 0, total, scene.cull_back_faces)
            .unwrap();
        let key = |p: &Prepared| {
            (
                p.object,
                p.triangle,
                p.whole,
                p.setup.rows(),
                p.planes.is_some(),
            )
        };
        assert_eq!(
            geometry.prepared.iter().map(key).collect::<Vec<_>>(),
            one_go.iter().map(key).collect::<Vec<_>>()
        );
        let (flat, _) = lighting.light_faces(&geometry, &one_go);
        assert_eq!(lighting.flat, flat);
    }
}
