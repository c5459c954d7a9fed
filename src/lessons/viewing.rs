//! The Viewing lesson's state and what it derives from it, without any GUI (notes, section 4).
//!
//! A scene of wireframe cubes at different depths behind the screen is projected two ways: the
//! orthographic `[x, y, z, 1]ᵀ ↦ (x, y)` and the notes' perspective matrix with the eye at
//! `z = −d` ([`crate::space::projection`]). For a picked vertex the lesson shows the numbers of
//! each stage — model point, homogeneous clip point `(x, y, z, z/d + 1)`, division by `w`, screen
//! point — and Figure 6 as a live diagram in the `(z, y)` plane. The student can orbit the scene
//! (yaw, pitch) and push it along z until a cube straddles or passes the eye plane, where
//! dividing by `w ≤ 0` would be wrong and the renderer clips instead.

use glam::{DMat3, DVec2, DVec3, DVec4};
use serde::{Deserialize, Serialize};

use super::{Preset, Reasoning};
use crate::space::projection::{BehindEye, W_MIN, depth, homogenize, perspective};

/// The range of `d`, the eye's distance from the screen.
pub const D_RANGE: std::ops::RangeInclusive<f64> = 0.25..=40.0;

/// The range of the scene's shift along z.
pub const SCENE_Z_RANGE: std::ops::RangeInclusive<f64> = -20.0..=20.0;

/// The range of the scene's turn (yaw), degrees.
pub const YAW_RANGE_DEG: std::ops::RangeInclusive<f64> = -180.0..=180.0;

/// The range of the scene's tilt (pitch), degrees: short of ±90°, where the orbit flips.
pub const PITCH_RANGE_DEG: std::ops::RangeInclusive<f64> = -89.0..=89.0;

/// The lesson as the student left it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ViewingLesson {
    /// The eye's distance from the screen, `d > 0`, in world units.
    pub d: f64,
    /// The vertex whose numbers are shown: an index into [`scene_vertices`] (clamped).
    pub picked: usize,
    /// `(y, z)` of the model point `P` in the Figure 6 diagram.
    pub figure_point: [f64; 2],
    /// Orbit of the scene about [`SCENE_PIVOT`]: turn about the y axis, in degrees.
    pub yaw_deg: f64,
    /// Orbit of the scene about [`SCENE_PIVOT`]: tilt about the x axis, in degrees.
    pub pitch_deg: f64,
    /// Shift of the whole scene along z, after the orbit, in world units: negative values push
    /// it toward and past the eye.
    pub scene_z: f64,
}

impl Default for ViewingLesson {
    fn default() -> Self {
        ViewingLesson {
            d: 4.0,
            picked: 6,
            figure_point: [1.5, 3.0],
            yaw_deg: 25.0,
            pitch_deg: 15.0,
            scene_z: 0.0,
        }
    }
}

/// The two projections compared side by side.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Projection {
    /// `[x, y, z, 1]ᵀ ↦ (x, y)`: sizes do not depend on depth.
    Orthographic,
    /// The notes' matrix and the division by `w`: far things are smaller.
    #[default]
    Perspective,
}

/// An axis-aligned cube.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cube {
    /// The centre, in world units.
    pub center: DVec3,
    /// The edge length, in world units.
    pub size: f64,
}

/// The edges of a cube as pairs of indices into [`Cube::vertices`].
pub const CUBE_EDGES: [(usize, usize); 12] = [
    (0, 1),
    (1, 3),
    (3, 2),
    (2, 0),
    (4, 5),
    (5, 7),
    (7, 6),
    (6, 4),
    (0, 4),
    (1, 5),
    (2, 6),
    (3, 7),
];

impl Cube {
    /// The eight corners; bit 0 of the index picks +x, bit 1 +y, bit 2 +z.
    pub fn vertices(&self) -> [DVec3; 8] {
        let h = self.size / 2.0;
        std::array::from_fn(|i| {
            let sign = |bit: usize| if i & bit == 0 { -h } else { h };
            self.center + DVec3::new(sign(1), sign(2), sign(4))
        })
    }
}

/// The point the scene orbits about: the middle of its depth range.
pub const SCENE_PIVOT: DVec3 = DVec3::new(0.0, 0.0, 4.0);

/// The scene before orbit and shift: unit-ish cubes behind the screen at depths 1 to 8.
pub fn scene() -> Vec<Cube> {
    vec![
        Cube {
            center: DVec3::new(-1.6, -0.6, 1.0),
            size: 1.0,
        },
        Cube {
            center: DVec3::new(1.2, 0.4, 3.0),
            size: 1.2,
        },
        Cube {
            center: DVec3::new(-0.4, 1.4, 5.5),
            size: 1.0,
        },
        Cube {
            center: DVec3::new(2.5, -1.5, 8.0),
            size: 1.5,
        },
    ]
}

/// The world-from-scene map of the lesson: orbit about [`SCENE_PIVOT`] by yaw then pitch, then
/// shift by `scene_z`.
pub fn world_from_scene(lesson: &ViewingLesson, p: DVec3) -> DVec3 {
    let orbit = DMat3::from_rotation_x(lesson.pitch_deg.to_radians())
        * DMat3::from_rotation_y(lesson.yaw_deg.to_radians());
    SCENE_PIVOT + orbit * (p - SCENE_PIVOT) + DVec3::new(0.0, 0.0, lesson.scene_z)
}

/// Every cube's corners in world space, eight per cube in [`scene`] order (so cube `i` owns
/// `8i..8i + 8` and its edges are [`CUBE_EDGES`] offset by `8i`).
pub fn scene_vertices(lesson: &ViewingLesson) -> Vec<DVec3> {
    scene()
        .iter()
        .flat_map(|cube| cube.vertices())
        .map(|p| world_from_scene(lesson, p))
        .collect()
}

/// One vertex through the pipeline: the table clip → ÷w → screen.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProjectionRow {
    /// The model (world) point `(x, y, z)`.
    pub model: DVec3,
    /// The perspective matrix times `(x, y, z, 1)`: `(x, y, z, z/d + 1)`.
    pub clip: DVec4,
    /// `(x/w, y/w, z/w)`, or why it cannot be formed.
    pub homogenized: Result<DVec3, BehindEye>,
    /// `(x′, y′)` on the screen, when the point is in front of the near plane.
    pub screen: Option<DVec2>,
}

/// The pipeline for the vertex `p` with the eye at distance `d`.
pub fn project_vertex(p: DVec3, d: f64) -> ProjectionRow {
    let clip = perspective(d) * p.extend(1.0);
    let homogenized = homogenize(clip);
    ProjectionRow {
        model: p,
        clip,
        homogenized,
        screen: homogenized.ok().map(|h| h.truncate()),
    }
}

impl ViewingLesson {
    /// The picked vertex's pipeline row; `None` only if the scene were empty.
    pub fn picked_row(&self) -> Option<ProjectionRow> {
        let vertices = scene_vertices(self);
        let i = self.picked.min(vertices.len().checked_sub(1)?);
        Some(project_vertex(vertices[i], self.d))
    }

    /// Loads a preset.
    pub fn apply(&mut self, preset: &Preset<ViewingLesson>) {
        *self = preset.case.clone();
    }
}

/// Samples `(z, z′)` of the depth map `z′ = zd/(z + d)` at `samples` evenly spaced z in
/// `z_min..=z_max`, skipping those behind the near plane (`(z + d)/d < W_MIN`, where `z′`
/// plunges toward −∞). Empty for non-finite input, `d ≤ 0` or no samples.
pub fn depth_curve(d: f64, z_min: f64, z_max: f64, samples: usize) -> Vec<[f64; 2]> {
    if !(d.is_finite() && d > 0.0 && z_min.is_finite() && z_max.is_finite()) {
        return Vec::new();
    }
    let span = z_max - z_min;
    (0..samples)
        .map(|i| {
            let t = if samples > 1 {
                i as f64 / (samples - 1) as f64
            } else {
                0.0
            };
            z_min + span * t
        })
        .filter(|&z| (z + d) / d >= W_MIN)
        .filter_map(|z| Some([z, depth(z, d)?]))
        .collect()
}

/// The live Figure 6, in the `(z, y)` diagram plane (z to the right, y up).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Figure6 {
    /// The eye `E = (−d, 0)`.
    pub eye: DVec2,
    /// The screen plane's z (0).
    pub screen_z: f64,
    /// The model point `P = (z, y)`.
    pub p: DVec2,
    /// The foot of `P` on the axis, `(z, 0)`: the big triangle is `E`, this, `P`.
    pub p_foot: DVec2,
    /// The image `P′ = (0, yd/(z + d))` on the screen; `None` when `P` is on or behind the near
    /// plane, where the ray from `E` does not pass through `P` toward the screen.
    pub p_image: Option<DVec2>,
    /// The screen's centre `(0, 0)`: the small triangle is `E`, this, `P′`.
    pub image_foot: DVec2,
    /// `w = (z + d)/d`: the ratio of the big triangle to the small one.
    pub w: f64,
}

/// Figure 6 for the lesson's `d` and `P`.
pub fn figure6(lesson: &ViewingLesson) -> Figure6 {
    let d = lesson.d;
    let [y, z] = lesson.figure_point;
    let w = (z + d) / d;
    let p_image = homogenize(DVec4::new(0.0, y, z, w))
        .ok()
        .map(|h| DVec2::new(0.0, h.y))
        .filter(|q| q.is_finite());
    Figure6 {
        eye: DVec2::new(-d, 0.0),
        screen_z: 0.0,
        p: DVec2::new(z, y),
        p_foot: DVec2::new(z, 0.0),
        p_image,
        image_foot: DVec2::ZERO,
        w,
    }
}

/// The lesson's prepared cases.
pub fn presets() -> Vec<Preset<ViewingLesson>> {
    let base = ViewingLesson::default();
    vec![
        Preset {
            name: "Default scene",
            description: "Four cubes at depths 1 to 8 behind the screen, eye at d = 4: in \
                          perspective the far cubes shrink, in orthographic they do not.",
            case: base.clone(),
        },
        Preset {
            name: "Straddling the eye plane",
            description: "The nearest cube is pushed across z = −d: some of its corners have \
                          w ≤ 0. Dividing by w would fling them to the far side of the screen; \
                          the renderer clips its edges at the near plane instead.",
            case: ViewingLesson {
                yaw_deg: 0.0,
                pitch_deg: 0.0,
                scene_z: -5.0,
                picked: 0,
                ..base.clone()
            },
        },
        Preset {
            name: "Behind the eye",
            description: "The scene pushed further: the nearest cube is wholly behind the eye \
                          (w < 0 at every corner) and is dropped, the next straddles the eye \
                          plane and is clipped, the far ones are still in front.",
            case: ViewingLesson {
                yaw_deg: 0.0,
                pitch_deg: 0.0,
                scene_z: -7.0,
                picked: 0,
                ..base.clone()
            },
        },
        Preset {
            name: "Small d: wide angle",
            description: "d = 1: the eye is close to the screen, depth differences dominate and \
                          the near cubes loom large.",
            case: ViewingLesson {
                d: 1.0,
                ..base.clone()
            },
        },
        Preset {
            name: "Large d: nearly orthographic",
            description: "d = 200: w = z/d + 1 is close to 1 for every cube, so perspective \
                          differs from the orthographic projection only slightly.",
            case: ViewingLesson { d: 200.0, ..base },
        },
    ]
}

/// §4: why the perspective matrix keeps z.
pub const KEEPING_Z: Reasoning = Reasoning {
    title: "Why keeping z makes P(d) invertible",
    body: "Every point on one ray from the eye lands on the same screen point (x′, y′): a map \
           to (x′, y′) alone sends a whole line to one point, and nothing can undo it (as a \
           matrix it has a zero row, determinant 0). P(d) keeps a third coordinate, \
           z′ = zd/(z + d), which differs along the ray (it increases with z in front of the \
           eye), so no two points of the ray collide: from (x′, y′, z′) come back \
           z = z′d/(d − z′), then x = x′(z + d)/d and y = y′(z + d)/d. As a matrix, P(d) has \
           determinant 1 and its inverse is the same matrix with −1/d in place of 1/d. That is \
           what picking needs: a click gives (x′, y′), the depth buffer gives z′, and P(d)⁻¹ \
           gives back the point in the scene.",
};

/// Where the notes' §4 is wrong or incomplete; the lesson shows these beside the plot and the
/// table.
pub const ERRATA: &[&str] = &[
    "§4: \"transformed z values depend monotonically on the original z values\" holds only in \
     front of the eye (z > −d), where z′ = zd/(z + d) increases from −∞ toward d. At z = −d the \
     map has a pole, and behind the eye z′ > d, further than anything in front: points behind \
     the eye must be clipped before the depth comparison, not merely divided.",
    "§4 divides by w = z/d + 1 without a word about w ≤ 0. A vertex on the eye plane (z = −d) \
     has w = 0 and no image; behind the eye w < 0 and the division turns the point through the \
     centre of the screen. Renderers clip edges at a near plane w = w_min > 0 before dividing; \
     the app does so with w_min = 0.001.",
    "§4: inverting P(d) \"is useful for transforming normal vectors\". Normals are not \
     transformed by P(d) or its inverse: lighting is computed before the projection, and a \
     normal goes through the model-view matrix's inverse transpose (of its 3 × 3 linear part), \
     which keeps it perpendicular to the surface when the model-view scales unevenly or \
     shears. P(d)⁻¹ is what picking (\"selecting objects\") needs.",
];

impl super::Check for ViewingLesson {
    fn check(&self) -> Result<(), String> {
        use super::within;
        within("d", self.d, D_RANGE)?;
        within("yaw", self.yaw_deg, YAW_RANGE_DEG)?;
        within("pitch", self.pitch_deg, PITCH_RANGE_DEG)?;
        within("scene z", self.scene_z, SCENE_Z_RANGE)?;
        for v in self.figure_point {
            within("Figure 6's P", v, crate::space::COORDINATE_RANGE)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cube_edges_have_length_size() {
        let cube = Cube {
            center: DVec3::new(1.0, 2.0, 3.0),
            size: 2.0,
        };
        let v = cube.vertices();
        for (a, b) in CUBE_EDGES {
            assert!((v[a].distance(v[b]) - 2.0).abs() < 1e-12);
        }
        assert_eq!(v[0], DVec3::new(0.0, 1.0, 2.0));
        assert_eq!(v[7], DVec3::new(2.0, 3.0, 4.0));
    }

    #[test]
    fn figure6_is_the_similar_triangles() {
        let lesson = ViewingLesson {
            d: 2.0,
            figure_point: [3.0, 4.0],
            ..ViewingLesson::default()
        };
        let f = figure6(&lesson);
        assert_eq!(f.eye, DVec2::new(-2.0, 0.0));
        assert_eq!(f.p, DVec2::new(4.0, 3.0));
        assert_eq!(f.p_image, Some(DVec2::new(0.0, 1.0)));
        assert_eq!(f.w, 3.0);
        let behind = ViewingLesson {
            figure_point: [3.0, -2.5],
            ..lesson
        };
        assert_eq!(figure6(&behind).p_image, None);
    }

    #[test]
    fn depth_curve_skips_the_pole() {
        let curve = depth_curve(2.0, -4.0, 4.0, 9);
        assert_eq!(curve.first(), Some(&[-1.0, -2.0]));
        assert_eq!(curve.len(), 6);
        assert!(depth_curve(f64::NAN, 0.0, 1.0, 5).is_empty());
        assert_eq!(depth_curve(1.0, 3.0, 9.0, 1), vec![[3.0, 0.75]]);
    }
}
