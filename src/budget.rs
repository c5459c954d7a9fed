//! The work budget: what an input costs before anything is made from it, and the most rasterlab
//! accepts. A scene file, a link, saved state or an edit can each be valid field by field and
//! still ask for far more than a school laptop or a browser tab has (300 spheres at the largest
//! tessellation are 600 million triangles), so every door that takes a scene checks its cost
//! here first ([`check_scene`], called by [`Scene::validate_values`]) and refuses it in one
//! line naming the budget and the cost, before a single vertex is allocated.
//!
//! # The model
//!
//! A scene's work is its triangles after tessellation, summed over its objects (each object is
//! transformed, clipped and set up whole, whatever it shares with another): a sphere of `stacks`
//! × `slices` is `2·slices·(stacks − 1)` triangles, a torus `2·rings·sides`, a cube 12, a plane
//! 2, an OBJ mesh its faces split into triangles. Its memory is about 190 bytes a triangle
//! (the mesh, the eye-space and clip-space vertices, the prepared triangles and their screen
//! strips). The limits keep the worst accepted scene at a few hundred milliseconds for a 1024²
//! frame natively and within a browser tab's memory:
//!
//! | input | cost | limit |
//! | --- | --- | --- |
//! | a scene | triangles, over all objects | [`MAX_TRIANGLES`] |
//! | a scene | objects | [`MAX_OBJECTS`] |
//! | a scene | lights | [`crate::scene::MAX_LIGHTS`] |
//! | a render | pixels, each side | [`crate::shade::render::MAX_SIZE`] |
//! | a transform stack | steps | [`MAX_TRANSFORM_STEPS`] |
//! | a spectrum file | samples | [`MAX_SPECTRUM_SAMPLES`] |
//! | an animation | frames × pixels a frame | [`MAX_ANIMATION_PIXELS`] |
//!
//! The other lessons' inputs have their bounds where they are computed: a line or circle is
//! stepped, never drawn whole (a window shows its part of it), a picture's decoded pixels
//! ([`crate::achromatic::halftone::MAX_DECODED_PIXELS`]), a text file's bytes
//! ([`crate::input::MAX_TEXT_BYTES`]); docs/ranges.md lists them all.
//!
//! Buffers sized from input are also reserved fallibly ([`try_vec`], [`try_filled`]): a machine
//! with less memory than the budget allows refuses the render in the same one line instead of
//! aborting.

use crate::error::Error;
use crate::num::count;
use crate::shape::{MAX_TESSELLATION, Shape};

/// The most triangles a scene may have, summed over its objects: a sphere of 1024 stacks by
/// 488 slices, or 500 spheres of the default 32 × 32. Measured natively, a million triangles
/// in a 1024² Phong frame with eight lights peak at about 200 MB (docs/performance.md).
pub const MAX_TRIANGLES: u64 = 1_000_000;

/// The most objects a scene may have: far more than any lesson shows.
pub const MAX_OBJECTS: usize = 256;

/// The most steps a transform stack may have: far more than any product a lesson shows.
pub const MAX_TRANSFORM_STEPS: usize = 64;

/// The most samples a spectrum file may have: one every 0.005 nm across the CIE tables'
/// 360–830 nm.
pub const MAX_SPECTRUM_SAMPLES: usize = 100_000;

/// The most pixels an animation may render, summed over its frames: 400 frames of 512 × 512,
/// seconds of drawing for a file a slide can hold.
pub const MAX_ANIMATION_PIXELS: u64 = 100_000_000;

/// Refuses an animation of `frames` frames of `width × height` past [`MAX_ANIMATION_PIXELS`],
/// in one line.
pub fn check_animation(frames: u64, width: u32, height: u32) -> Result<(), Error> {
    let pixels = frames.saturating_mul(u64::from(width) * u64::from(height));
    if pixels > MAX_ANIMATION_PIXELS {
        return Err(Error::Input(format!(
            "{} frames of {width}×{height} are {} pixels; an animation is at most {} (the work \
             budget, docs/ranges.md): fewer steps or a smaller size",
            count(frames),
            count(pixels),
            count(MAX_ANIMATION_PIXELS)
        )));
    }
    Ok(())
}

/// What a scene asks of the renderer.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SceneCost {
    /// Objects drawn.
    pub objects: usize,
    /// Triangles after tessellation, over all objects; OBJ files named by path count 0 here
    /// (their faces are known once read: [`check_triangles`]).
    pub triangles: u64,
}

/// The triangles of `shape` after tessellation; `None` for an OBJ file, whose count is known
/// only once it is read.
pub fn shape_triangles(shape: &Shape) -> Option<u64> {
    match *shape {
        Shape::Sphere { stacks, slices } => {
            let (stacks, slices) = (u64::from(stacks.max(2)), u64::from(slices.max(3)));
            Some(2 * slices * (stacks - 1))
        }
        Shape::Torus { rings, sides, .. } => {
            Some(2 * u64::from(rings.max(3)) * u64::from(sides.max(3)))
        }
        Shape::Cube => Some(12),
        Shape::Plane => Some(2),
        Shape::Obj { ref asset } => crate::shade::mesh::built_in_triangles(asset),
    }
}

/// The cost of a scene whose objects have `shapes`, without reading any file. (The shapes, not
/// the scene: the scene's own validation calls this, and the budget needs nothing else of it.)
pub fn scene_cost<'a>(shapes: impl ExactSizeIterator<Item = &'a Shape>) -> SceneCost {
    SceneCost {
        objects: shapes.len(),
        triangles: shapes
            .filter_map(shape_triangles)
            .fold(0u64, u64::saturating_add),
    }
}

/// Refuses a scene whose objects' `shapes` cost more than the budget, in one line.
pub fn check_scene<'a>(shapes: impl ExactSizeIterator<Item = &'a Shape>) -> Result<(), Error> {
    let cost = scene_cost(shapes);
    if cost.objects > MAX_OBJECTS {
        return Err(Error::Input(format!(
            "the scene has {} objects; at most {} (the work budget, docs/ranges.md)",
            count(cost.objects as u64),
            count(MAX_OBJECTS as u64)
        )));
    }
    check_triangles(cost.triangles)
}

/// Refuses `triangles` past [`MAX_TRIANGLES`], in one line.
pub fn check_triangles(triangles: u64) -> Result<(), Error> {
    if triangles > MAX_TRIANGLES {
        return Err(Error::Input(format!(
            "the scene has {} triangles; at most {} (the work budget, docs/ranges.md)",
            count(triangles),
            count(MAX_TRIANGLES)
        )));
    }
    Ok(())
}

/// The largest tessellation count from `min` to [`MAX_TESSELLATION`] whose
/// `triangles` stay within `room` (at least `min`, which an edit may always choose): the top of
/// a tessellation field's range, so that dragging it stops at the budget.
pub fn largest_count(room: u64, min: u32, triangles: impl Fn(u32) -> u64) -> u32 {
    let (mut lo, mut hi) = (min, MAX_TESSELLATION);
    // The triangles grow with the count: the largest within room, by bisection.
    while lo < hi {
        let mid = lo + (hi - lo).div_ceil(2);
        if triangles(mid) <= room {
            lo = mid;
        } else {
            hi = mid - 1;
        }
    }
    lo
}

/// The refusal of an allocation that failed: `bytes` for `what`.
fn out_of_memory(what: &str, bytes: u64) -> Error {
    Error::Input(format!(
        "not enough memory for {what} ({} MB); try a smaller picture or scene",
        count(bytes.div_ceil(1_000_000))
    ))
}

/// An empty vector with room for `n` items, or a one-line refusal when memory cannot be had.
pub fn try_vec<T>(n: usize, what: &str) -> Result<Vec<T>, Error> {
    let mut v = Vec::new();
    v.try_reserve_exact(n)
        .map_err(|_| out_of_memory(what, (n as u64).saturating_mul(size_of::<T>() as u64)))?;
    Ok(v)
}

/// `n` copies of `value`, or a one-line refusal when memory cannot be had.
pub fn try_filled<T: Clone>(value: T, n: usize, what: &str) -> Result<Vec<T>, Error> {
    let mut v = try_vec(n, what)?;
    v.resize(n, value);
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Object, Scene};
    use crate::shade::mesh::Mesh;

    #[test]
    fn the_model_counts_the_triangles_the_meshes_have() {
        for shape in [
            Shape::Sphere {
                stacks: 2,
                slices: 3,
            },
            Shape::Sphere {
                stacks: 17,
                slices: 40,
            },
            Shape::Torus {
                major: 1.0,
                minor: 0.3,
                rings: 9,
                sides: 5,
            },
            Shape::Cube,
            Shape::Plane,
            Shape::Obj {
                asset: "teapot".into(),
            },
        ] {
            let mesh = Mesh::for_shape(&shape, crate::scene::Normals::Mesh).unwrap();
            assert_eq!(
                shape_triangles(&shape),
                Some(mesh.triangles.len() as u64),
                "{shape:?}"
            );
        }
    }

    #[test]
    fn a_scene_over_the_budget_is_refused_by_its_cost() {
        let sphere = |stacks, slices| Object {
            shape: Shape::Sphere { stacks, slices },
            ..Object::default()
        };
        let mut scene = Scene {
            objects: vec![sphere(1024, 488)],
            ..Scene::default()
        };
        assert!(check_scene(scene.shapes()).is_ok());
        scene.objects[0] = sphere(1024, 1024);
        let e = check_scene(scene.shapes()).unwrap_err().to_string();
        assert_eq!(
            e,
            "the scene has 2,095,104 triangles; at most 1,000,000 (the work budget, \
             docs/ranges.md)"
        );
        // 200 spheres each within every range: 419 million triangles, counted without a
        // single one made.
        scene.objects = vec![sphere(1024, 1024); 200];
        assert!(
            check_scene(scene.shapes())
                .unwrap_err()
                .to_string()
                .contains("419,020,800")
        );
    }

    #[test]
    fn the_most_a_count_may_be_keeps_the_scene_within_the_budget() {
        for room in [0, 1, 100, 5000, MAX_TRIANGLES] {
            for other in [2u32, 3, 17, 1024] {
                let stacks = largest_count(room, 2, |n| 2 * u64::from(other) * u64::from(n - 1));
                let cost = 2 * u64::from(other) * u64::from(stacks - 1);
                assert!(stacks == 2 || cost <= room, "{room} {other}: {stacks}");
                let next = 2 * u64::from(other) * u64::from(stacks);
                assert!(stacks == MAX_TESSELLATION || next > room);
            }
        }
    }

    #[test]
    fn too_many_objects_are_refused_by_count() {
        let scene = Scene {
            objects: vec![
                Object {
                    shape: Shape::Cube,
                    ..Object::default()
                };
                MAX_OBJECTS + 1
            ],
            ..Scene::default()
        };
        let e = check_scene(scene.shapes()).unwrap_err().to_string();
        assert!(
            e.starts_with("the scene has 257 objects; at most 256"),
            "{e}"
        );
    }

    #[test]
    fn an_impossible_allocation_is_a_refusal() {
        let e = try_vec::<u64>(usize::MAX / 4, "the test").unwrap_err();
        assert!(
            e.to_string().starts_with("not enough memory for the test"),
            "{e}"
        );
        assert_eq!(try_filled(7u8, 3, "three").unwrap(), vec![7, 7, 7]);
    }
}
