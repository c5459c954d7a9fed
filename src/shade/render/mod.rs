//! The scene renderer: meshes through the camera into a [`tiny_skia::Pixmap`], lit by the
//! scene's technique and shaded flat, Gouraud or Phong (notes §5.3–5.5), evaluating only what
//! the [`Plan`] lists. One file per stage of its pipeline:
//!
//! object → eye space (lighting happens here, as in OpenGL) → clip space → clipping before the
//! divide → screen → triangle setup (fill rule, culling) ([`front`]) → rows in parallel bands
//! ([`bands`]): scan and depth test into the visibility buffer ([`visibility`]), then shade
//! each covered pixel once ([`shade`] in f64, [`shade_lanes`] in f32 lanes; the frame's
//! lighting is set up first, [`setup`]), overflow rule → grey, gamma, halftone → sRGB encoding
//! ([`output`]). [`task`] steps a render and reuses the last frame; [`counters`] count what
//! ran; [`parcel`] carries a render made in another instance of the program (the browser's
//! render worker). The camera's matrices are [`crate::scene::Camera`]'s; the click probe, the Mach-band
//! profile and the normal overlay are [`crate::shade::probe`].
//!
//! An edit of lighting alone ([`crate::shade::edit::redo`]) keeps the visibility buffer and
//! runs only the second pass, with the same arithmetic, so it gets the same pixels.
//! [`Plan::all_stages`] runs everything, and the tests check that both give the same pixels
//! bit for bit.

mod bands;
mod buffers;
mod counters;
mod front;
mod output;
pub mod parcel;
mod setup;
mod shade;
mod shade_lanes;
mod task;
mod visibility;

use std::sync::Arc;
use std::time::Duration;

use tiny_skia::Pixmap;

pub use counters::Counters;
pub(in crate::shade) use front::Geometry;
pub(in crate::shade) use setup::shaders;
pub use task::{LightFactors, Rendering};
pub use visibility::Visibility;

use crate::error::Error;
use crate::scene::Scene;
use crate::shade::plan::Plan;

/// Largest render, pixels per side.
pub const MAX_SIZE: u32 = 8192;

/// A finished picture and what it took.
#[derive(Clone, Debug)]
pub struct Render {
    /// The picture, sRGB-encoded, opaque.
    pub pixmap: Pixmap,
    /// The scene drawn.
    pub scene: Scene,
    /// The plan that was followed.
    pub plan: Plan,
    /// How often each stage and term ran.
    pub counters: Counters,
    /// Whether the frame was re-shaded from an earlier frame's visibility buffer (no vertex
    /// transformed, no triangle rasterized) rather than rendered in full.
    pub reshaded: bool,
    /// Row-major, one per pixel: whether the colour's sum exceeded 1 before the overflow rule.
    pub overflow: Vec<bool>,
    /// What every pixel shows, for the next lighting-only edit and the click probe; `None`
    /// for a render made elsewhere and received as a [`parcel`] (the buffers stay there).
    pub visibility: Option<Arc<Visibility>>,
    /// A Phong re-shade's light factors at every pixel, for an edit of colours or the
    /// shininess after it.
    pub factors: Option<Arc<LightFactors>>,
    /// Wall-clock time of the render.
    pub elapsed: Duration,
}

impl Render {
    /// What the frame ran and what it reused, as the plan panel and `rasterlab plan` say it.
    pub fn summary(&self) -> String {
        let c = &self.counters;
        if c.pixels_relit > 0 {
            format!(
                "re-lit {} pixels from the cached visibility buffer and light factors (only \
                 colours or the shininess changed); rasterized {} triangles",
                crate::num::count(c.pixels_relit),
                crate::num::count(c.triangles_rasterized),
            )
        } else if self.reshaded {
            format!(
                "re-shaded {} pixels from the cached visibility buffer; rasterized {} triangles",
                crate::num::count(c.pixels_shaded),
                crate::num::count(c.triangles_rasterized),
            )
        } else {
            format!(
                "rendered in full: transformed {} vertices, rasterized {} triangles into {} \
                 fragments, shaded {} pixels",
                crate::num::count(c.vertices_transformed),
                crate::num::count(c.triangles_rasterized),
                crate::num::count(c.fragments),
                crate::num::count(c.pixels_shaded),
            )
        }
    }
}

/// Renders `scene` into a `width × height` pixmap (each 1 to [`MAX_SIZE`]), following its
/// compiled plan: [`Rendering`] with nothing changed.
pub fn render(scene: &Scene, width: u32, height: u32) -> Result<Render, Error> {
    Rendering::new(scene.clone(), width, height).run()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::preset;

    #[test]
    fn a_sphere_renders_lit_in_the_middle_and_background_at_the_corner() {
        let r = render(&preset("phong_sphere").unwrap(), 64, 64).unwrap();
        let px = |x: u32, y: u32| r.pixmap.pixel(x, y).unwrap();
        assert_eq!((px(0, 0).red(), px(0, 0).green()), (0, 0));
        assert!(px(32, 32).red() > 40);
        assert_eq!(r.overflow.len(), 64 * 64);
    }

    #[test]
    fn a_bad_size_is_refused() {
        let scene = preset("phong_sphere").unwrap();
        assert!(render(&scene, 0, 10).is_err());
        assert!(render(&scene, 10, MAX_SIZE + 1).is_err());
    }
}
