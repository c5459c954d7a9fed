//! What the Shading lesson shows beside the renderer (notes §5.5): the errata of the section.
//!
//! Flat, Gouraud and Phong shading are [`crate::scene::Shading`]; the stepped scan conversion
//! of one triangle is [`crate::raster::triangle::TriangleTrace`]; the Mach-band profile is
//! [`crate::shade::render::profile`]; vertex normals on screen are
//! [`crate::shade::render::normal_segments`].

use glam::{DVec2, DVec3};
use serde::{Deserialize, Serialize};

use crate::raster::stepper::Stepper;
use crate::raster::triangle::TriangleTrace;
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
        let values = if self.trace_normals {
            [
                DVec3::new(-0.6, 0.5, 0.62),
                DVec3::new(0.7, 0.2, 0.69),
                DVec3::new(0.0, -0.7, 0.71),
            ]
        } else {
            [DVec3::splat(0.9), DVec3::splat(0.35), DVec3::splat(0.1)]
        };
        TriangleTrace::new(vertices, values, TRACE_GRID.0, TRACE_GRID.1)
    }
}

/// Where §5.5 of the notes leaves something undefined or misnamed: (what the notes say, what
/// the app does). The same entries, longer, are in `docs/errata.md`.
pub const ERRATA: [(&str, &str); 3] = [
    (
        "Smooth shading: “averaging over the polygons that meet at the vertex”.",
        "A plain average lets a sliver count as much as a large face, and the normals can cancel \
         to zero length. The app weighs each face normal by its area and, where the sum \
         cancels, uses the normal of the largest adjacent face.",
    ),
    (
        "Gouraud shading: interpolate along edges, then along scan lines.",
        "On a perspective view, interpolating on the screen is not interpolating on the \
         surface. The renderer interpolates perspective-correctly; the stepper shows the \
         notes' screen-space scheme on one flat triangle, where the two agree.",
    ),
    (
        "Technique #6 calls the (R·V)^n highlight “Phong shading”.",
        "Phong shading is the interpolation of normals described here; (R·V)^n is Phong \
         lighting. Either lighting model works with either shading.",
    ),
];

#[cfg(test)]
mod tests {
    #[test]
    fn errata_are_written() {
        assert!(
            super::ERRATA
                .iter()
                .all(|(a, b)| a.len() > 10 && b.len() > 10)
        );
    }
}
