//! Illumination and shading (notes §5.3–5.5): meshes, the lighting models, the plan that
//! decides what a scene needs computed, and the renderer.

pub mod edit;
pub mod encode;
pub mod lanes;
pub mod lighting;
pub mod mesh;
pub mod plan;
pub mod planes;
pub mod probe;
pub mod render;
