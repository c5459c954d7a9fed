//! What a v1 link means, frozen: the setups a v1 link's fields are read over (each lesson's
//! setup as v1 defined it) and the scenes its `scene=` values name or patch (the shipped
//! presets and [`Scene::default`] as they were when v1 was fixed, kept here as complete RON
//! files). A teacher's link in last year's slides opens the same setup after any release:
//! editing a shipped preset or a lesson's default changes what the app shows first, never what
//! an old link means.
//!
//! `tests/core/link.rs` holds the shipped presets and the lessons' defaults equal to these, so
//! a change to either is deliberate: keep them, or move what v1 means (this folder) knowing
//! that every v1 link that relied on it changes, or start v2. A preset added later is added
//! here too (a name no v1 link could have used before).

use std::sync::OnceLock;

use glam::IVec2;

use super::{CirclesSetup, LinesSetup, Setup, TransformsSetup};
use crate::accuracy::Topic;
use crate::achromatic::halftone::Method;
use crate::colour::cie::Rule;
use crate::lessons::achromatic::{AchromaticLesson, Source as Picture};
use crate::lessons::circles::CircleSetup;
use crate::lessons::colour::{ColourLesson, DRAWN_SAMPLES, Source as Light};
use crate::lessons::lines::LineSetup;
use crate::lessons::registry::LessonId;
use crate::lessons::shading::ShadingLesson;
use crate::lessons::transforms::{Camera, Object, Step, StepKind, TransformLesson};
use crate::lessons::viewing::ViewingLesson;
use crate::raster::circle::CircleVariant;
use crate::raster::line::TieRule;
use crate::raster::stepper::Stepper;
use crate::scene::Scene;

/// The scenes a v1 link may name: (name, complete RON), in the shipped presets' order.
const SCENES: [(&str, &str); 21] = [
    ("phong_sphere", include_str!("scenes/phong_sphere.ron")),
    ("techniques", include_str!("scenes/techniques.ron")),
    (
        "attenuation_brightens",
        include_str!("scenes/attenuation_brightens.ron"),
    ),
    ("gouraud_misses", include_str!("scenes/gouraud_misses.ron")),
    ("mach_bands", include_str!("scenes/mach_bands.ron")),
    ("flat_curved", include_str!("scenes/flat_curved.ron")),
    (
        "flat_near_light",
        include_str!("scenes/flat_near_light.ron"),
    ),
    (
        "flat_near_viewer",
        include_str!("scenes/flat_near_viewer.ron"),
    ),
    ("eight_lights", include_str!("scenes/eight_lights.ron")),
    ("spot_light", include_str!("scenes/spot_light.ron")),
    (
        "light_at_surface",
        include_str!("scenes/light_at_surface.ron"),
    ),
    (
        "zero_attenuation",
        include_str!("scenes/zero_attenuation.ron"),
    ),
    ("grazing", include_str!("scenes/grazing.ron")),
    ("shininess_zero", include_str!("scenes/shininess_zero.ron")),
    ("shininess_huge", include_str!("scenes/shininess_huge.ron")),
    (
        "viewer_on_surface",
        include_str!("scenes/viewer_on_surface.ron"),
    ),
    ("slivers", include_str!("scenes/slivers.ron")),
    (
        "cancelling_normals",
        include_str!("scenes/cancelling_normals.ron"),
    ),
    ("teapot", include_str!("scenes/teapot.ron")),
    (
        "phong_versus_blinn",
        include_str!("scenes/phong_versus_blinn.ron"),
    ),
    (
        "spot_cutoff_edge",
        include_str!("scenes/spot_cutoff_edge.ron"),
    ),
];

/// The scene `scene=~<patch>` patches: [`Scene::default`] as v1 fixed it.
const DEFAULT_SCENE: &str = include_str!("default_scene.ron");

/// The names of the v1 scenes, in order.
pub fn scene_names() -> impl Iterator<Item = &'static str> {
    SCENES.iter().map(|(name, _)| *name)
}

/// Every v1 scene, parsed once: (name, scene).
pub fn scenes() -> &'static [(&'static str, Scene)] {
    static PARSED: OnceLock<Vec<(&'static str, Scene)>> = OnceLock::new();
    PARSED.get_or_init(|| {
        SCENES
            .iter()
            // Every file parses (`every_v1_scene_is_a_shipped_preset`); one that did not would
            // be a name no link can open, not a crash.
            .filter_map(|&(name, text)| Scene::from_ron(text).ok().map(|s| (name, s)))
            .collect()
    })
}

/// The v1 scene called `name`.
pub fn scene(name: &str) -> Option<&'static Scene> {
    scenes().iter().find(|(n, _)| *n == name).map(|(_, s)| s)
}

/// [`Scene::default`] as v1 fixed it.
pub fn default_scene() -> &'static Scene {
    static PARSED: OnceLock<Scene> = OnceLock::new();
    PARSED.get_or_init(|| Scene::from_ron(DEFAULT_SCENE).unwrap_or_default())
}

/// The setup a v1 link to `lesson` is read over: a field the link leaves out has this value.
pub fn default_of(lesson: LessonId) -> Setup {
    match lesson {
        LessonId::Lines => Setup::Lines(LinesSetup {
            setup: LineSetup {
                from: IVec2::new(0, 0),
                to: IVec2::new(8, 3),
                tie: TieRule::Diagonal,
                show_reverse: false,
            },
            step: 0,
        }),
        LessonId::Circles => Setup::Circles(CirclesSetup {
            setup: CircleSetup {
                center: IVec2::ZERO,
                radius: 10,
                variant: CircleVariant::Float,
                show_duplicates: false,
            },
            step: 0,
        }),
        LessonId::Transforms => Setup::Transforms(transforms()),
        LessonId::Viewing => Setup::Viewing(ViewingLesson {
            d: 4.0,
            picked: 6,
            figure_point: [1.5, 3.0],
            yaw_deg: 25.0,
            pitch_deg: 15.0,
            scene_z: 0.0,
        }),
        LessonId::Achromatic => Setup::Achromatic(AchromaticLesson {
            i0: 1.0 / 50.0,
            k: 64,
            gamma: 2.2,
            k_crt: 1.0,
            n: 4,
            method: Method::ClusteredDot,
            source: Picture::TestChart,
        }),
        LessonId::Colour => Setup::Colour(colour()),
        LessonId::Illumination => Setup::Illumination(named("phong_sphere")),
        LessonId::Shading => Setup::Shading(shading()),
        LessonId::Accuracy => Setup::Accuracy(Topic::Lines),
    }
}

/// The v1 scene `name`, or the default scene if v1 has none of that name (it has every name
/// this module uses).
fn named(name: &str) -> Scene {
    scene(name).cloned().unwrap_or_default()
}

/// The Transforms lesson's v1 setup: the notes' `T`, a translation along x, then `Rz`.
pub fn transforms() -> TransformsSetup {
    TransformsSetup {
        lesson: TransformLesson {
            steps: vec![
                Step::new(StepKind::Translate { t: [3.0, 0.0, 0.0] }),
                Step::new(StepKind::RotateZ { angle_deg: 30.0 }),
            ],
            object: Object::LetterF,
            point: [1.0, 1.0, 0.0],
            vector: [1.0, 1.0, 0.0],
            p: [-2.0, -1.0],
            q: [2.0, 1.5],
            alpha: 0.25,
            u: [2.0, 0.5],
            v: [0.5, 2.0],
            compare_reversed: false,
        },
        camera: Camera {
            yaw_deg: 35.0,
            pitch_deg: 25.0,
            zoom: 0.75,
        },
    }
}

/// The Colour lesson's v1 setup: the sodium-yellow 580 nm line.
pub fn colour() -> ColourLesson {
    ColourLesson {
        source: Light::Monochromatic,
        wavelength_nm: 580.0,
        kelvin: 6000.0,
        drawn: vec![50.0; DRAWN_SAMPLES],
        step_nm: 5,
        rule: Rule::Trapezoid,
        picked_xy: None,
    }
}

/// The Shading lesson's v1 setup: the Mach bands scene, profiled across its middle.
pub fn shading() -> ShadingLesson {
    ShadingLesson {
        scene: named("mach_bands"),
        scanline: 0.5,
        show_normals: false,
        trace_normals: false,
        // The triangle stepper at its first decision; how it plays is not part of a link.
        stepper: Stepper::default(),
    }
}
