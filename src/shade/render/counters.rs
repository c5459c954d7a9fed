//! How many times each stage and term ran in one render: what the plan panel shows beside
//! the plan, and what the tests read to prove that a skipped stage did not run.

use serde::{Deserialize, Serialize};

use crate::shade::lighting::TermCounts;
use crate::shade::plan::Stage;

/// How many times each stage and term ran in one render.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Counters {
    /// Vertices taken to eye and clip space.
    pub vertices_transformed: u64,
    /// Mesh triangles clipped.
    pub triangles_clipped: u64,
    /// Triangles (after clipping) tested for facing.
    pub cull_tests: u64,
    /// Triangles set up for scanning.
    pub triangles_rasterized: u64,
    /// Lighting evaluations once per face.
    pub face_lightings: u64,
    /// Lighting evaluations once per vertex.
    pub vertex_lightings: u64,
    /// Pixels lit individually.
    pub pixel_lightings: u64,
    /// Samples found inside a triangle.
    pub fragments: u64,
    /// Depth tests.
    pub depth_tests: u64,
    /// Pixels whose colour was interpolated from vertex colours.
    pub colour_interpolations: u64,
    /// Pixels whose normal and position were interpolated.
    pub normal_interpolations: u64,
    /// Applications of the overflow rule.
    pub overflow_rule: u64,
    /// Pixels converted to grey.
    pub grey_pixels: u64,
    /// Pixels through the gamma pass.
    pub gamma_pixels: u64,
    /// Pixels halftoned.
    pub halftone_pixels: u64,
    /// Pixels encoded into the pixmap.
    pub encoded_pixels: u64,
    /// Covered pixels shaded from the visibility buffer (each once, whatever the overdraw).
    pub pixels_shaded: u64,
    /// Of those, pixels re-lit from the light factors of the last re-shade.
    pub pixels_relit: u64,
    /// Every evaluation of the lighting model, per light and term.
    pub terms: TermCounts,
}

impl Counters {
    /// The counter of `stage`: zero when the stage did not run.
    pub fn stage(&self, stage: Stage) -> u64 {
        match stage {
            Stage::TransformVertices => self.vertices_transformed,
            Stage::ClipNear => self.triangles_clipped,
            Stage::CullBackFaces => self.cull_tests,
            Stage::LightPerFace => self.face_lightings,
            Stage::LightPerVertex => self.vertex_lightings,
            Stage::LightPerPixel => self.pixel_lightings,
            Stage::Rasterize => self.fragments,
            Stage::DepthTest => self.depth_tests,
            Stage::InterpolateColours => self.colour_interpolations,
            Stage::InterpolateNormals => self.normal_interpolations,
            Stage::Overflow => self.overflow_rule,
            Stage::Grey => self.grey_pixels,
            Stage::Gamma => self.gamma_pixels,
            Stage::Halftone => self.halftone_pixels,
            Stage::Encode => self.encoded_pixels,
        }
    }

    pub(super) fn add(&mut self, o: &Counters) {
        self.vertices_transformed += o.vertices_transformed;
        self.triangles_clipped += o.triangles_clipped;
        self.cull_tests += o.cull_tests;
        self.triangles_rasterized += o.triangles_rasterized;
        self.face_lightings += o.face_lightings;
        self.vertex_lightings += o.vertex_lightings;
        self.pixel_lightings += o.pixel_lightings;
        self.fragments += o.fragments;
        self.depth_tests += o.depth_tests;
        self.colour_interpolations += o.colour_interpolations;
        self.normal_interpolations += o.normal_interpolations;
        self.overflow_rule += o.overflow_rule;
        self.grey_pixels += o.grey_pixels;
        self.gamma_pixels += o.gamma_pixels;
        self.halftone_pixels += o.halftone_pixels;
        self.encoded_pixels += o.encoded_pixels;
        self.pixels_shaded += o.pixels_shaded;
        self.pixels_relit += o.pixels_relit;
        self.terms.add(&o.terms);
    }
}
