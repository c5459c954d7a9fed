//! What the renderer computed at one pixel, and the other read-outs the lessons draw over a
//! scene picture: the click probe (the point, `N`, `V`, each light's `L`, `R`, `H` and the
//! colour by term, notes Figure 7), the Mach-band lesson's intensity profile along a row, and
//! the Shading lesson's vertex normals on screen.
//!
//! [`Render::probe`] reads a finished render's visibility buffer, so it renders nothing and
//! always describes the picture on screen; [`probe`] rasterizes only the probed row.

use glam::{DMat3, DMat4, DVec2, DVec3, IVec2};
use serde::Serialize;

use crate::colour::rgb::linear_from_srgb8;
use crate::error::Error;
use crate::scene::{Scene, Shading};
use crate::shade::lighting::{Breakdown, half_vector, view_vector};
use crate::shade::mesh::{Mesh, MeshCache};
use crate::shade::plan::Plan;
use crate::shade::render::{Geometry, Render, shaders};

/// A vector drawn at the probed point: its eye-space value and where its tip lands on screen.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ProbeVector {
    /// The unit vector, eye space.
    pub in_view: DVec3,
    /// The screen position (pixmap coordinates) of `point + length · vector`, where `length` is
    /// a fifth of the point's distance from the eye, so arrows look alike at any depth.
    pub tip_on_screen: DVec2,
}

/// One light's vectors at the probed point (the notes' Figure 7).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ProbeLight {
    /// The light's index in the scene.
    pub index: usize,
    /// `L`, towards the light.
    pub l: ProbeVector,
    /// `R`, the mirror direction of `L` about `N`.
    pub r: ProbeVector,
    /// `H`, halfway between `L` and `V`.
    pub h: ProbeVector,
}

/// What the renderer computed at one pixel: the point, its vectors and its colour by term.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Probe {
    /// The pixel probed.
    pub pixel: IVec2,
    /// The object seen there.
    pub object: usize,
    /// The surface point seen at the pixel, eye space.
    pub point_in_view: DVec3,
    /// The point on screen (pixmap coordinates).
    pub point_on_screen: DVec2,
    /// `N` as the shading used it (the face normal in flat shading).
    pub n: ProbeVector,
    /// `V`.
    pub v: ProbeVector,
    /// `L`, `R`, `H` of each enabled light.
    pub lights: Vec<ProbeLight>,
    /// The colour by term: evaluated at the point (Phong shading), the face (flat), or
    /// interpolated term by term from the vertices (Gouraud).
    pub breakdown: Breakdown,
}

/// Probes pixel `pixel` of the `width × height` render of `scene`: `None` when no object
/// covers it or the scene is invalid. Rasterizes only the pixel's row; [`Render::probe`]
/// reads a finished render's visibility buffer instead.
pub fn probe(scene: &Scene, width: u32, height: u32, pixel: IVec2) -> Option<Probe> {
    if pixel.x < 0 || pixel.y < 0 || pixel.x as u32 >= width || pixel.y as u32 >= height {
        return None;
    }
    let plan = Plan::compile(scene);
    let geometry = Geometry::new(scene, width, height, &plan, &MeshCache::default()).ok()?;
    let index = geometry.shown(pixel)?;
    probe_seen(scene, &geometry, &plan, index, pixel)
}

/// The probe at `pixel`, which shows prepared triangle `index`.
fn probe_seen(
    scene: &Scene,
    geometry: &Geometry,
    plan: &Plan,
    index: usize,
    pixel: IVec2,
) -> Option<Probe> {
    let prep = geometry.prepared.get(index)?;
    let object = &geometry.objects[prep.object];
    let shader = shaders(scene, plan).into_iter().nth(prep.object)?;
    let tri = object.mesh.triangles[prep.triangle];
    let beta = prep.beta(pixel);
    let (width, height) = (geometry.width, geometry.height);
    let (point, normal) = object.at(tri, &beta);
    let normal = normal.normalize_or_zero();
    let (eval_p, n, breakdown) = match scene.shading {
        Shading::Flat => {
            let (p, n) = object.face(tri);
            (p, n, shader.breakdown(p, n, scene.overflow))
        }
        Shading::Phong => (
            point,
            normal,
            shader.breakdown(point, normal, scene.overflow),
        ),
        Shading::Gouraud => {
            let parts = tri.map(|i| {
                let (p, n) = (object.p_eye[i as usize], object.n_eye[i as usize]);
                shader.breakdown(p, n, scene.overflow)
            });
            (
                point,
                normal,
                Breakdown::interpolate([&parts[0], &parts[1], &parts[2]], beta),
            )
        }
    };
    let clip_from_view = scene.camera.clip_from_view(width, height);
    let on_screen = |q: DVec3| screen_from_view(&clip_from_view, q, width, height);
    let point_on_screen = on_screen(point)?;
    let length = point.length() * 0.2;
    let arrow = |v: DVec3| {
        let v = v.normalize_or_zero();
        ProbeVector {
            in_view: v,
            tip_on_screen: on_screen(point + v * length).unwrap_or(point_on_screen),
        }
    };
    let lights = breakdown
        .per_light
        .iter()
        .map(|t| ProbeLight {
            index: t.index,
            l: arrow(t.geometry.l),
            r: arrow(
                n * (2.0 * n.dot(t.geometry.l.normalize_or_zero()))
                    - t.geometry.l.normalize_or_zero(),
            ),
            h: arrow(half_vector(
                t.geometry.l.normalize_or_zero(),
                view_vector(scene.local_viewer, eval_p, n),
            )),
        })
        .collect();
    Some(Probe {
        pixel,
        object: prep.object,
        point_in_view: point,
        point_on_screen,
        n: arrow(n),
        v: arrow(view_vector(scene.local_viewer, eval_p, n)),
        lights,
        breakdown,
    })
}

impl Render {
    /// Probes pixel `pixel` of this render from its visibility buffer: what [`probe`] finds
    /// there for the same scene and size, without rendering anything. A render received
    /// without its buffers is probed by [`probe`] itself.
    pub fn probe(&self, pixel: IVec2) -> Option<Probe> {
        let Some(visibility) = &self.visibility else {
            let (w, h) = (self.pixmap.width(), self.pixmap.height());
            return probe(&self.scene, w, h, pixel);
        };
        let index = visibility.shown(pixel)?;
        probe_seen(&self.scene, &visibility.geometry, &self.plan, index, pixel)
    }
}

/// Where an eye-space point lands in a `width × height` pixmap (y down); `None` behind the
/// eye or on its plane.
fn screen_from_view(clip_from_view: &DMat4, p: DVec3, width: u32, height: u32) -> Option<DVec2> {
    let c = *clip_from_view * p.extend(1.0);
    (c.w > 0.0).then(|| {
        let ndc = c.truncate() / c.w;
        DVec2::new(
            (ndc.x + 1.0) * 0.5 * f64::from(width),
            (1.0 - ndc.y) * 0.5 * f64::from(height),
        )
    })
}

/// The linear intensities (R, G, B, 0–1) along row `y` of a render, decoded from its pixels:
/// the Mach-band lesson's profile. Empty for a row outside the picture.
pub fn profile(render: &Render, y: u32) -> Vec<[f32; 3]> {
    let (w, h) = (render.pixmap.width(), render.pixmap.height());
    if y >= h {
        return Vec::new();
    }
    let row = &render.pixmap.pixels()[(y * w) as usize..((y + 1) * w) as usize];
    row.iter()
        .map(|p| {
            let c = p.demultiply();
            [c.red(), c.green(), c.blue()].map(|v| linear_from_srgb8(v) as f32)
        })
        .collect()
}

/// The vertex normals of object `object` as screen segments (from the vertex to a tip `length`
/// world units along the normal), for vertices in front of the eye: the Shading lesson's
/// normal overlay.
pub fn normal_segments(
    scene: &Scene,
    width: u32,
    height: u32,
    object: usize,
    length: f64,
) -> Result<Vec<[DVec2; 2]>, Error> {
    scene.validate_values()?;
    let Some(o) = scene.objects.get(object) else {
        return Err(Error::Input(format!("there is no object {object}")));
    };
    let mesh = Mesh::for_shape(&o.shape, o.normals)
        .map_err(|e| Error::Input(format!("object {object}: OBJ file {e}")))?;
    let world_from_object = o.transform.world_from_object();
    let normal_matrix = DMat3::from_mat4(world_from_object).inverse().transpose();
    let view = scene.camera.view_from_world();
    let clip = scene.camera.clip_from_view(width, height);
    let near = scene.camera.near;
    Ok(mesh
        .positions
        .iter()
        .zip(&mesh.normals)
        .filter_map(|(&p, &n)| {
            let base = world_from_object.transform_point3(p);
            let tip = base + (normal_matrix * n).normalize_or_zero() * length;
            let (b, t) = (view.transform_point3(base), view.transform_point3(tip));
            if b.z > -near || t.z > -near {
                return None;
            }
            Some([
                screen_from_view(&clip, b, width, height)?,
                screen_from_view(&clip, t, width, height)?,
            ])
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::colour::rgb::srgb8_from_linear;
    use crate::scene::preset;
    use crate::shade::render::render;

    #[test]
    fn profile_reads_back_a_row() {
        let r = render(&preset("mach_bands").unwrap(), 40, 30).unwrap();
        let row = profile(&r, 15);
        assert_eq!(row.len(), 40);
        assert!(row.iter().any(|c| c[0] > 0.05));
        assert!(profile(&r, 30).is_empty());
    }

    #[test]
    fn the_probe_breakdown_matches_the_pixel() {
        let scene = preset("phong_sphere").unwrap();
        let r = render(&scene, 48, 48).unwrap();
        let p = probe(&scene, 48, 48, IVec2::new(20, 20)).unwrap();
        let shown = r.pixmap.pixel(20, 20).unwrap();
        let after = p.breakdown.after;
        assert_eq!(srgb8_from_linear(after.x), shown.red());
        assert_eq!(srgb8_from_linear(after.z), shown.blue());
        assert_eq!(p.lights.len(), 3);
        assert!((p.n.in_view.length() - 1.0).abs() < 1e-9);
        assert!(
            probe(&scene, 48, 48, IVec2::new(0, 0)).is_none(),
            "background"
        );
        assert!(probe(&scene, 48, 48, IVec2::new(-1, 5)).is_none());
    }

    #[test]
    fn normal_segments_start_on_the_object() {
        let scene = preset("mach_bands").unwrap();
        let segments = normal_segments(&scene, 64, 64, 0, 0.2).unwrap();
        assert!(!segments.is_empty());
        assert!(normal_segments(&scene, 64, 64, 5, 0.2).is_err());
    }
}
