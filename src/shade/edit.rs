//! What an edit of a scene forces the renderer to redo, decided from the scene before and
//! after alone.
//!
//! The visibility of a picture (which triangle each pixel shows, and where on it) depends on
//! the meshes, the object transforms, the camera and back-face culling, and on nothing else;
//! the picture's size is the caller's to compare. Every other field is lighting or output: an
//! edit of only those re-shades from the last full render's visibility buffer (see
//! [`crate::shade::render::Visibility`]), with no transform, clip, rasterization or depth test,
//! and the renderer's tests check that the pixels are those of a full render.

use crate::scene::{Object, Scene};

/// What a scene edit makes the renderer redo.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Redo {
    /// Only lighting or output changed: shade again from the visibility buffer.
    Reshade,
    /// The geometry or the camera changed: transform, clip, rasterize and shade.
    Full,
}

/// What going from `old` to `new` makes the renderer redo (at the same picture size).
pub fn redo(old: &Scene, new: &Scene) -> Redo {
    // Every field named, so that a field added to the scene must be sorted into one kind.
    let Scene {
        version: _,
        objects,
        lights: _,
        global_ambient: _,
        local_viewer: _,
        camera,
        shading: _,
        technique: _,
        specular_model: _,
        clamp_attenuation: _,
        overflow: _,
        output: _,
        gamma: _,
        cull_back_faces,
        background: _,
    } = old;
    let same_shape = |a: &Object, b: &Object| {
        let Object {
            shape,
            transform,
            material: _,
            normals,
        } = a;
        *shape == b.shape && *transform == b.transform && *normals == b.normals
    };
    let same_objects = objects.len() == new.objects.len()
        && objects
            .iter()
            .zip(&new.objects)
            .all(|(a, b)| same_shape(a, b));
    if same_objects && *camera == new.camera && *cull_back_faces == new.cull_back_faces {
        Redo::Reshade
    } else {
        Redo::Full
    }
}
