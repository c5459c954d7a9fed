//! What the Shading lesson shows beside the renderer (notes §5.5): the errata of the section,
//! notes on where the app goes beyond the textbook methods, and flat shading's three
//! assumptions with a prepared scene for each.
//!
//! Flat, Gouraud and Phong shading are [`crate::scene::Shading`]; the stepped scan conversion
//! of one triangle is [`crate::raster::triangle::TriangleTrace`]; the Mach-band profile is
//! [`crate::shade::probe::profile`]; vertex normals on screen are
//! [`crate::shade::probe::normal_segments`].

use super::Reasoning;
use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

use crate::raster::stepper::Stepper;
use crate::raster::triangle::{TraceValues, TriangleTrace};
use crate::scene::Scene;

/// The Shading lesson as the student left it: the scene shown three ways, the profile's
/// scanline, the display choices and the triangle stepper. Previews, readouts and the undo
/// history are the app's.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ShadingLesson {
    /// The scene shown three ways.
    pub scene: Scene,
    /// Where the Mach-band profile is taken, as a fraction of the height (0 top, 1 bottom).
    pub scanline: f64,
    /// Whether vertex normals are drawn.
    pub show_normals: bool,
    /// Whether the traced triangle interpolates normals (Phong) rather than intensities.
    pub trace_normals: bool,
    /// The triangle stepper.
    pub stepper: Stepper,
}

impl Default for ShadingLesson {
    fn default() -> Self {
        ShadingLesson {
            scene: crate::scene::preset("mach_bands").unwrap_or_default(),
            scanline: 0.5,
            show_normals: false,
            trace_normals: false,
            stepper: Stepper::default(),
        }
    }
}

/// The traced triangle's grid, in pixels.
pub const TRACE_GRID: (u32, u32) = (20, 14);

impl ShadingLesson {
    /// The traced triangle: fixed vertices on the grid, with the values Gouraud shading would
    /// interpolate (three intensities) or Phong shading (three normals).
    pub fn trace(&self) -> TriangleTrace {
        let vertices = [
            DVec2::new(2.4, 1.3),
            DVec2::new(17.7, 5.6),
            DVec2::new(6.2, 12.8),
        ];
        let (values, kind) = if self.trace_normals {
            (
                [
                    DVec3::new(-0.6, 0.5, 0.62),
                    DVec3::new(0.7, 0.2, 0.69),
                    DVec3::new(0.0, -0.7, 0.71),
                ],
                TraceValues::Normals,
            )
        } else {
            (
                [DVec3::splat(0.9), DVec3::splat(0.35), DVec3::splat(0.1)],
                TraceValues::Intensities,
            )
        };
        TriangleTrace::new(vertices, values, kind, TRACE_GRID.0, TRACE_GRID.1)
    }
}

/// Where §5.5 of the notes is wrong or leaves out what the method needs: (what the notes say,
/// what is right and what the app does). The same entries, longer, are in `docs/errata.md`.
pub const ERRATA: [(&str, &str); 2] = [
    (
        "Technique #6 calls the (R·V)^n highlight “Phong shading”.",
        "Phong shading is the interpolation of normals described here; (R·V)^n is Phong \
         lighting. Either lighting model works with either shading.",
    ),
    (
        "Phong shading “interpolates the normals rather than the intensities”.",
        "An interpolated normal is shorter than 1 between the vertices (the chord of an arc), \
         so it must be renormalised before lighting, or N·L and the highlight dim in the middle \
         of every triangle. The renderer renormalises at every pixel.",
    ),
];

/// Where the app does more than the textbook methods the notes describe, which are not
/// errors: (what the notes describe, what the app does and why).
pub const APP_NOTES: [(&str, &str); 2] = [
    (
        "Smooth shading: “averaging over the polygons that meet at the vertex”.",
        "The plain average is the textbook method. A sliver then counts as much as a large \
         face, and normals can cancel to zero length, so the app weighs each face normal by its \
         area and, where the sum cancels, uses the normal of the largest adjacent face.",
    ),
    (
        "Gouraud shading: interpolate along edges, then along scan lines.",
        "That is Gouraud's screen-space method. On a perspective view, interpolating on the \
         screen is not interpolating on the surface, so the renderer interpolates \
         perspective-correctly; the stepper shows the notes' screen-space scheme on one flat \
         triangle, where the two agree.",
    ),
];

/// Flat shading's three assumptions (§5.5), what breaks when each fails, and the prepared scene
/// (a [`crate::scene::presets`] name) that shows it.
pub const FLAT_ASSUMPTIONS: [(Reasoning, &str); 3] = [
    (
        Reasoning {
            title: "1. The polygon is really flat",
            body: "When polygons approximate a curved surface, the true normal turns across \
                   each face but flat shading uses one. Each face gets one colour, the object \
                   looks like the polyhedron it is, and the Mach effect makes every edge look \
                   sharper still. Gouraud and Phong shading use the surface's normals at the \
                   vertices instead.",
        },
        "flat_curved",
    ),
    (
        Reasoning {
            title: "2. N·L is constant: the light is infinitely far away",
            body: "A light at a finite distance is seen in a different direction L from every \
                   point, and at a different distance d, so N·L and the attenuation change \
                   across a polygon even when N does not. One value per polygon, taken at its \
                   centre, is right only there: a lamp just above a large floor should light a \
                   bright spot that fades to the corners, and flat shading lights each triangle \
                   evenly.",
        },
        "flat_near_light",
    ),
    (
        Reasoning {
            title: "3. N·V is constant: the viewer is infinitely far away",
            body: "A viewer at a finite distance sees every point in a different direction V. \
                   The diffuse term does not care, but the specular term (R·V)ⁿ, or (N·H)ⁿ, \
                   does: a highlight sits where the mirror direction meets the eye, inside a \
                   polygon, and one V per polygon either misses it or lights a whole face. With \
                   OpenGL's default viewer at infinity, V = (0, 0, 1) everywhere.",
        },
        "flat_near_viewer",
    ),
];

impl super::Check for ShadingLesson {
    fn check(&self) -> Result<(), String> {
        self.scene.validate_values().map_err(|e| e.to_string())?;
        super::within("scanline", self.scanline, 0.0..=1.0)?;
        self.stepper.check()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_assumption_names_a_shipped_flat_scene() {
        for (reasoning, name) in FLAT_ASSUMPTIONS {
            let scene = crate::scene::preset(name).unwrap_or_else(|| panic!("{name}"));
            assert_eq!(
                scene.shading,
                crate::scene::Shading::Flat,
                "{}",
                reasoning.title
            );
        }
    }
}
