//! What shading costs and what it gets wrong (notes §5.5): flat, Gouraud and Phong shading of a
//! tessellated sphere, rendered by [`crate::shade::render::render`], against the sphere itself.
//!
//! **Reference.** For every pixel centre, the eye ray through it (the inverse of the renderer's
//! own projection) is intersected with the true unit sphere; the hit point and its exact normal
//! are lit by the same compiled [`Shader`] the renderer uses, with the same overflow rule, and
//! sRGB-encoded without rounding. So the reference differs from a rendering only by the
//! tessellation, the shading's interpolation and the renderer's 8-bit output.
//!
//! **Errors**, in sRGB-encoded units (0–1, one 8-bit code is 1/255), over the pixels that both
//! the rendering and the reference cover, all three channels: `rmse` and `max_error`; and
//! `silhouette_pixels`, the pixels covered by only one of them (the polygonal outline).
//!
//! **Input.** The scene of [`scene`]: a white sphere with a specular highlight under one
//! directional light, `stacks` bands of latitude and `2·stacks` of longitude for `stacks` in
//! [`QUICK_LEVELS`] or [`LEVELS`], rendered at 96 × 96 (quick) or 256 × 256. One item is one
//! frame, so the time is per frame (with the renderer's setup), timed with every band on one
//! thread ([`crate::shade::render::Rendering::on_this_thread`]): handing a small frame's bands to
//! another thread costs a scheduler wait on a busy machine, milliseconds that would swamp it.
//!
//! Variant names: `flat 8×16`, `gouraud 8×16`, `phong 8×16` ([`variant_name`]), and
//! `gouraud 8×16 f64`, `phong 8×16 f64`: the pixels' interpolation (and Phong's lighting) in
//! the f64 reference instead of the renderer's f32 lanes, so the table shows what the lanes
//! save and what they cost.

use glam::{DVec3, DVec4};

use super::{Offer, Variant};
use crate::colour::rgb::srgb_encode;
use crate::scene::{Light, Material, Object, Scene, Shading, Shape};
use crate::shade::lighting::{EyeLight, Shader, TermCounts, apply_overflow, rgb};
use crate::shade::plan::{Plan, Precision};
use crate::shade::render::Rendering;
use crate::work::once;

/// The background, a blue that the grey sphere can never produce, so coverage can be read back
/// from the picture.
const BACKGROUND: [f64; 3] = [0.0, 0.0, 1.0];

/// The tessellation levels (stacks) of the full measurement.
pub const LEVELS: [u32; 5] = [4, 8, 16, 32, 64];

/// The tessellation levels (stacks) of the quick measurement.
pub const QUICK_LEVELS: [u32; 3] = [4, 8, 16];

/// The [`Row::variant`] of `shading` at `stacks` (with `2·stacks` slices), e.g. `phong 8×16`.
pub fn variant_name(shading: Shading, stacks: u32) -> String {
    let mode = match shading {
        Shading::Flat => "flat",
        Shading::Gouraud => "gouraud",
        Shading::Phong => "phong",
    };
    format!("{mode} {stacks}×{}", 2 * stacks)
}

/// The measured scene: a unit sphere at the origin of `stacks × 2·stacks`, `shading`, one white
/// directional light from the upper left, the default camera.
pub fn scene(shading: Shading, stacks: u32) -> Scene {
    let material = Material {
        diffuse: [0.7, 0.7, 0.7, 1.0],
        specular: [0.6, 0.6, 0.6, 1.0],
        shininess: 40.0,
        ..Material::default()
    };
    Scene {
        objects: vec![Object {
            shape: Shape::Sphere {
                stacks,
                slices: 2 * stacks,
            },
            material,
            ..Object::default()
        }],
        lights: vec![Light {
            position: [-1.0, 1.0, 1.5],
            ..Light::default()
        }],
        shading,
        background: BACKGROUND,
        ..Scene::default()
    }
}

/// The exact picture of `scene`'s first object taken as the unit sphere it approximates:
/// row-major, top row first, the sRGB-encoded colour of each covered pixel.
pub fn reference(scene: &Scene, width: u32, height: u32) -> Vec<Option<DVec3>> {
    let view = scene.camera.view_from_world();
    let view_from_clip = scene.camera.clip_from_view(width, height).inverse();
    let lights = EyeLight::all_from_scene(&scene.lights, &view);
    let plan = Plan::compile(scene);
    let terms: Vec<_> = (0..lights.len()).map(|i| plan.light_terms(i)).collect();
    let enabled: Vec<bool> = scene.lights.iter().map(|l| l.enabled).collect();
    let material = scene
        .objects
        .first()
        .map(|o| o.material.clone())
        .unwrap_or_default();
    let shader = Shader::new(
        scene.technique,
        &material,
        rgb(scene.global_ambient),
        &lights,
        &terms,
        &enabled,
        scene.specular_model,
        scene.local_viewer,
    );
    let centre = view.transform_point3(DVec3::ZERO);
    let mut counts = TermCounts::default();
    let (w, h) = (f64::from(width), f64::from(height));
    let mut out = Vec::with_capacity((width * height) as usize);
    for py in 0..height {
        for px in 0..width {
            let ndc_x = (f64::from(px) + 0.5) / w * 2.0 - 1.0;
            let ndc_y = 1.0 - (f64::from(py) + 0.5) / h * 2.0;
            let near = view_from_clip * DVec4::new(ndc_x, ndc_y, -1.0, 1.0);
            let d = (near.truncate() / near.w).normalize_or_zero();
            // |t·d − c|² = 1 with |d| = 1: t = d·c − √((d·c)² − |c|² + 1), the nearer root.
            let dc = d.dot(centre);
            let disc = dc * dc - centre.length_squared() + 1.0;
            if disc < 0.0 || d == DVec3::ZERO {
                out.push(None);
                continue;
            }
            let p = (dc - disc.sqrt()) * d;
            let n = (p - centre).normalize_or_zero();
            let c = apply_overflow(shader.shade(p, n, &mut counts), scene.overflow).0;
            out.push(Some(c.map(srgb_encode)));
        }
    }
    out
}

/// The error of an 8-bit RGBA picture (background [`BACKGROUND`]) against a reference.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ShadingError {
    /// Root-mean-square channel difference over the pixels both cover, sRGB-encoded units.
    pub rmse: f64,
    /// The largest channel difference there.
    pub max_error: f64,
    /// Pixels covered by one of the two only.
    pub silhouette_pixels: u64,
}

impl ShadingError {
    /// Compares premultiplied opaque RGBA bytes with [`reference`]'s pixels.
    pub fn of(rgba: &[u8], reference: &[Option<DVec3>]) -> ShadingError {
        let background = [0u8, 0, 255];
        let (mut sum_sq, mut n, mut e) = (0.0, 0u64, ShadingError::default());
        for (px, exact) in rgba.chunks_exact(4).zip(reference) {
            let covered = px[..3] != background;
            match (covered, exact) {
                (true, Some(c)) => {
                    for (code, want) in px[..3].iter().zip(c.to_array()) {
                        let diff = (f64::from(*code) / 255.0 - want).abs();
                        sum_sq += diff * diff;
                        e.max_error = e.max_error.max(diff);
                        n += 1;
                    }
                }
                (false, None) => {}
                _ => e.silhouette_pixels += 1,
            }
        }
        e.rmse = (sum_sq / n.max(1) as f64).sqrt();
        e
    }
}

pub(super) fn offers(quick: bool) -> Vec<Offer> {
    let (size, stacks): (u32, &[u32]) = if quick {
        (96, &QUICK_LEVELS)
    } else {
        (256, &LEVELS)
    };
    // Gouraud and Phong twice: in the renderer's f32 lanes, and in the f64 reference they
    // replace. (Flat shading's pixels copy a face's colour: no per-pixel arithmetic.)
    let modes = [
        (Shading::Flat, Precision::Lanes),
        (Shading::Gouraud, Precision::Lanes),
        (Shading::Gouraud, Precision::Reference),
        (Shading::Phong, Precision::Lanes),
        (Shading::Phong, Precision::Reference),
    ];
    stacks
        .iter()
        .flat_map(|&level| modes.map(|(shading, precision)| (shading, precision, level)))
        .map(|(shading, precision, level)| {
            Offer::new(
                named(shading, precision, level),
                once(move || prepare(shading, precision, level, size)),
            )
        })
        .collect()
}

/// [`variant_name`], with ` f64` after the reference's.
fn named(shading: Shading, precision: Precision, stacks: u32) -> String {
    match precision {
        Precision::Lanes => variant_name(shading, stacks),
        Precision::Reference => format!("{} f64", variant_name(shading, stacks)),
    }
}

/// The sphere at `stacks`, shaded by `shading` at `size`², with its error against
/// [`reference`].
fn prepare(shading: Shading, precision: Precision, stacks: u32, size: u32) -> Option<Variant> {
    let scene = scene(shading, stacks);
    let exact = reference(&scene, size, size);
    // The scene is fixed and valid (the tests render every level), so the render does not fail
    // here; if it ever did, the topic would end without rows rather than panic.
    let on_this_thread = move |scene: &Scene| {
        Rendering::new(scene.clone(), size, size)
            .precision(precision)
            .on_this_thread()
            .run()
    };
    let rendered = on_this_thread(&scene).ok()?;
    let error = ShadingError::of(rendered.pixmap.data(), &exact);
    let error = vec![
        ("rmse", error.rmse),
        ("max_error", error.max_error),
        ("silhouette_pixels", error.silhouette_pixels as f64),
    ];
    // On this thread: a frame handed to another thread waits for the scheduler on a busy
    // machine, which would time the machine's load, not the shading.
    Some(Variant::new(
        named(shading, precision, stacks),
        1,
        error,
        move || on_this_thread(&scene).map(|r| r.counters.fragments),
    ))
}
