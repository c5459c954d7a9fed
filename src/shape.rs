//! What an object's mesh is: the shape a scene names (a generated sphere, cube, torus or plane,
//! or an OBJ asset) and where its vertex normals come from (notes §5.5).
//!
//! The description only, as scene files hold it: [`crate::scene`] is made of these, and
//! [`crate::shade::mesh`] builds triangles from them, so both import this module and neither
//! imports the other for it. The counts' ranges are checked with the rest of a scene
//! ([`crate::scene::Scene::validate`]).

use serde::{Deserialize, Serialize};

/// Largest tessellation count of a sphere or torus, per direction.
pub const MAX_TESSELLATION: u32 = 1024;

/// Where vertex normals come from (notes §5.5, Gouraud shading step 1).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Normals {
    /// The mesh's own: analytic for the sphere and torus, per face for the cube and plane, the
    /// file's `vn` for an OBJ (averaged when the file has none).
    #[default]
    Mesh,
    /// The area-weighted average of the face normals around each vertex.
    Averaged,
}

/// The meshes an object can be.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Shape {
    /// A UV sphere of radius 1 around the origin, poles on ±y; `stacks` (2–1024) bands of
    /// latitude and `slices` (3–1024) of longitude; analytic normals.
    Sphere {
        /// Bands from pole to pole.
        stacks: u32,
        /// Segments around the axis.
        slices: u32,
    },
    /// The cube [−1, 1]³ with flat faces.
    Cube,
    /// A torus around the y axis: tube centre at distance `major` from the axis, tube radius
    /// `minor` (both > 0); `rings` (3–1024) around the axis, `sides` (3–1024) around the tube.
    Torus {
        /// Distance from the axis to the tube's centre.
        major: f64,
        /// Radius of the tube.
        minor: f64,
        /// Segments around the y axis.
        rings: u32,
        /// Segments around the tube.
        sides: u32,
    },
    /// The square [−1, 1]² in the xz plane, facing +y, as two triangles.
    Plane,
    /// A Wavefront OBJ mesh: a built-in asset name (see [`crate::shade::mesh::BUILT_IN_ASSETS`])
    /// or a path to a `.obj` file.
    Obj {
        /// Built-in name or file path.
        asset: String,
    },
}

impl Default for Shape {
    fn default() -> Self {
        Shape::Sphere {
            stacks: 32,
            slices: 32,
        }
    }
}
