//! The scene renderer: meshes through the camera into a [`tiny_skia::Pixmap`], lit by the
//! scene's technique and shaded flat, Gouraud or Phong (notes §5.3–5.5), evaluating only what
//! the [`Plan`] lists.
//!
//! Pipeline: object → eye space (lighting happens here, as in OpenGL) → clip space → clipping
//! before the divide → screen → triangle setup (fill rule, culling) → rows in parallel bands:
//! scan and depth test into the [`Visibility`] buffer (which triangle each pixel shows), then
//! shade each covered pixel once, overflow rule → grey, gamma, halftone → sRGB encoding. An
//! edit of lighting alone ([`crate::shade::edit::redo`]) keeps the visibility buffer and runs
//! only the second pass, with the same arithmetic, so it gets the same pixels.
//!
//! Every fragment carries `β`, its barycentric coordinates in the *original* mesh triangle
//! (clipping interpolates them in clip space, the scan perspective-correctly), and every
//! attribute is `Σ β_k · a_k` from the three mesh vertices. So clipping never needs to know
//! what is interpolated, and the all-stages path (which relights the vertices at every pixel)
//! does the same arithmetic as the fast path and gets the same bits.
//!
//! The camera is `view_from_world = look_at(eye, target, up)` and the OpenGL perspective
//! `clip_from_view` with the scene's vertical field of view and the pixmap's aspect ratio.

use std::sync::Arc;
use std::time::Duration;

use glam::{DMat3, DMat4, DVec2, DVec3, IVec2};
use serde::Serialize;
use tiny_skia::Pixmap;
use web_time::Instant;

use crate::budget::{try_filled, try_vec};
use crate::colour::rgb::linear_from_srgb8;
use crate::error::Error;
use crate::light::halftone::{clustered_order, level_boundary};
use crate::raster::triangle::{
    ClipVertex, Cull, ScreenVertex, TriangleSetup, clip_polygon, inside_clip_volume,
};
use crate::scene::{Camera, Output, Overflow, Scene, Shading};
use crate::shade::edit::{Redo, redo};
use crate::shade::encode::{Encoder, encoder};
use crate::shade::lanes::{self, Factors, LANES, Lanes, Points};
use crate::shade::lighting::{
    Breakdown, EyeLight, Shader, TermCounts, apply_overflow, half_vector, luminance, rgb,
    view_vector,
};
use crate::shade::mesh::{Mesh, MeshCache};
use crate::shade::plan::{Plan, Precision, Stage};
use crate::shade::planes::{self, Planes};
use crate::work::{Step, Task};

/// Largest render, pixels per side.
pub const MAX_SIZE: u32 = 8192;

/// How many times each stage and term ran in one render.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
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

    fn add(&mut self, o: &Counters) {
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
    /// What every pixel shows, for the next lighting-only edit and the click probe.
    pub visibility: Arc<Visibility>,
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

    /// Probes pixel `pixel` of this render from its visibility buffer: what [`probe`] finds
    /// there for the same scene and size, without rendering anything.
    pub fn probe(&self, pixel: IVec2) -> Option<Probe> {
        let index = self.visibility.shown(pixel)?;
        probe_seen(
            &self.scene,
            &self.visibility.geometry,
            &self.plan,
            index,
            pixel,
        )
    }
}

/// The camera's `view_from_world` (a right-handed look-at).
pub fn view_from_world(camera: &Camera) -> DMat4 {
    let (sight, up) = camera.sight_and_up();
    DMat4::look_to_rh(DVec3::from(camera.eye), sight, up)
}

/// The camera's `clip_from_view` for a `width × height` picture: OpenGL's perspective, the
/// near plane at z = −near mapping to NDC z = −1.
pub fn clip_from_view(camera: &Camera, width: u32, height: u32) -> DMat4 {
    let aspect = f64::from(width.max(1)) / f64::from(height.max(1));
    DMat4::perspective_rh_gl(
        camera.fov_y_deg.to_radians(),
        aspect,
        camera.near,
        camera.far,
    )
}

/// Where an eye-space point lands in a `width × height` pixmap (y down); `None` behind the
/// eye or on its plane.
pub fn screen_from_view(
    clip_from_view: &DMat4,
    p: DVec3,
    width: u32,
    height: u32,
) -> Option<DVec2> {
    let c = *clip_from_view * p.extend(1.0);
    (c.w > 0.0).then(|| {
        let ndc = c.truncate() / c.w;
        DVec2::new(
            (ndc.x + 1.0) * 0.5 * f64::from(width),
            (1.0 - ndc.y) * 0.5 * f64::from(height),
        )
    })
}

/// One object in eye space: what a lighting-only edit leaves as it is.
struct ObjectGeometry {
    mesh: Arc<Mesh>,
    p_eye: Vec<DVec3>,
    n_eye: Vec<DVec3>,
    /// The transform mirrors (negative determinant): face normals from the winding flip, and
    /// so does the back-face test.
    mirrored: bool,
}

impl ObjectGeometry {
    /// The eye-space point and the interpolated (not yet unit) normal at barycentrics `beta`
    /// of triangle `tri`: one expression for the lanes, the reference and the probe, so all
    /// three get the same bits.
    #[inline]
    fn at(&self, [i, j, k]: [u32; 3], beta: &[f64; 3]) -> (DVec3, DVec3) {
        let mix = |v: &[DVec3]| {
            v[i as usize] * beta[0] + v[j as usize] * beta[1] + v[k as usize] * beta[2]
        };
        (mix(&self.p_eye), mix(&self.n_eye))
    }

    fn face(&self, t: [u32; 3]) -> (DVec3, DVec3) {
        let [a, b, c] = t.map(|i| self.p_eye[i as usize]);
        let n = (b - a).cross(c - a).normalize_or_zero();
        let n = if self.mirrored { -n } else { n };
        ((a + b + c) / 3.0, n)
    }
}

/// An object's vertices through the projection: in clip space, and on the screen where no
/// clipping can touch them.
struct ObjectVertices {
    clip: Vec<ClipVertex<3>>,
    screen: Vec<Option<ScreenVertex<3>>>,
}

/// Below this many items, a second thread costs more than it saves.
const PARALLEL_ITEMS: usize = 2048;

/// `a()` and `b()`: natively on two of the renderer's threads when there are `n` items (at
/// least [`PARALLEL_ITEMS`]), else one after the other on this one (a browser tab has no
/// threads). Either way the same results; a panic in either is the caller's.
fn both<A: Send, B: Send>(
    n: usize,
    a: impl FnOnce() -> A + Send,
    b: impl FnOnce() -> B + Send,
) -> (A, B) {
    if n >= PARALLEL_ITEMS {
        #[cfg(not(target_arch = "wasm32"))]
        return rayon::join(a, b);
    }
    (a(), b())
}

/// `work(0, mid)` and `work(mid, n)`, as [`both`].
fn halves<T: Send>(n: usize, work: impl Fn(usize, usize) -> T + Sync) -> (T, T) {
    let mid = n / 2;
    both(n, || work(0, mid), || work(mid, n))
}

/// Runs `f` natively on one of the renderer's threads (rayon's pool, whose threads wait for
/// the next frame instead of ending with this one): a frame's hand-offs between them then
/// cost a few microseconds, where starting a thread costs about 45. In a browser tab, here.
fn on_render_threads<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    #[cfg(not(target_arch = "wasm32"))]
    return rayon::scope(|_| f());
    #[cfg(target_arch = "wasm32")]
    f()
}

/// The prepared triangles in draw order, kept as the two halves [`Geometry::prepare`] made
/// them and joined by index: copying the second half after the first took a twentieth of a
/// 512² frame, on one thread.
#[derive(Default)]
struct PreparedList {
    first: Vec<Prepared>,
    second: Vec<Prepared>,
}

impl PreparedList {
    fn len(&self) -> usize {
        self.first.len() + self.second.len()
    }

    fn get(&self, index: usize) -> Option<&Prepared> {
        match index.checked_sub(self.first.len()) {
            None => self.first.get(index),
            Some(i) => self.second.get(i),
        }
    }

    fn iter(&self) -> impl Iterator<Item = &Prepared> {
        self.first.iter().chain(&self.second)
    }

    /// `work(0, first half)` and `work(its length, second half)`, as [`both`].
    fn in_halves<T: Send>(&self, work: impl Fn(usize, &[Prepared]) -> T + Sync) -> (T, T) {
        let (first, second) = (&self.first[..], &self.second[..]);
        both(self.len(), || work(0, first), || work(first.len(), second))
    }
}

impl std::ops::Index<usize> for PreparedList {
    type Output = Prepared;

    #[inline]
    fn index(&self, index: usize) -> &Prepared {
        self.get(index)
            .unwrap_or_else(|| panic!("prepared triangle {index} of {}", self.len()))
    }
}

/// A triangle (or piece of one, after clipping) ready to scan.
struct Prepared {
    setup: TriangleSetup<3>,
    object: usize,
    triangle: usize,
    /// The clip left the triangle whole: its varyings are the identity, so the interpolated
    /// barycentrics are the weights themselves (`w·1 + 0 + 0 = w` exactly), in the setup's
    /// order.
    whole: bool,
    /// The planes of its perspective-correct barycentrics in f32, for the fast path; `None`
    /// for a sliver too steep for f32, which takes [`Prepared::beta`] instead.
    planes: Option<Planes<3>>,
}

impl Prepared {
    /// The perspective-correct barycentrics of the triangle's own vertices at `pixel`, as
    /// [`TriangleSetup::interpolate`] gives them, bit for bit.
    #[inline]
    fn beta(&self, pixel: IVec2) -> [f64; 3] {
        let f = self.setup.fragment_at(pixel);
        let w = self.setup.weights(&f.b);
        match (self.whole, self.setup.front_facing) {
            // A front face's setup swapped vertices 1 and 2.
            (true, true) => [w[0], w[2], w[1]],
            (true, false) => w,
            (false, _) => self.setup.interpolate(&w),
        }
    }

    /// The barycentrics of pixels `(x + i, y)`, `i < LANES`, in f32: from the planes, or
    /// from the f64 path for a sliver without them.
    #[inline]
    fn weights(&self, x: usize, y: usize) -> [[f32; LANES]; 3] {
        let (x, y) = (x as i32, y as i32);
        match &self.planes {
            Some(planes) => planes.weights(x, y),
            None => {
                let mut w = [[0.0; LANES]; 3];
                for i in 0..LANES {
                    let beta = self.beta(IVec2::new(x + i as i32, y));
                    for (w, beta) in w.iter_mut().zip(beta) {
                        w[i] = beta as f32;
                    }
                }
                w
            }
        }
    }
}

/// The scene's geometry through the camera: the objects in eye space and the triangles set up
/// for scanning, in draw order.
struct Geometry {
    objects: Vec<ObjectGeometry>,
    prepared: PreparedList,
    strips: Strips,
    width: u32,
    height: u32,
    depth_test: bool,
    /// Whether each row's runs are kept left to right (for Phong shading, see `rasterize`).
    sort_runs: bool,
    /// The vertices transformed and triangles clipped, culled and set up.
    counters: Counters,
}

/// Rows in a strip of [`Strips`].
const STRIP: usize = 16;

/// The prepared triangles by strip of [`STRIP`] rows, in draw order within each: a band of
/// rows scans only the triangles that reach it, each over its strips' rows, instead of
/// looking at every triangle of the picture.
#[derive(Default)]
struct Strips {
    /// Strip `k`'s triangles are `triangles[start[k]..start[k + 1]]`.
    start: Vec<u32>,
    triangles: Vec<u32>,
}

impl Strips {
    fn new(prepared: &PreparedList, height: u32) -> Strips {
        let count = (height as usize).div_ceil(STRIP);
        let strips = |p: &Prepared| {
            let (top, bottom) = p.setup.rows();
            top as usize / STRIP..=bottom as usize / STRIP
        };
        let mut start = vec![0u32; count + 1];
        for p in prepared.iter() {
            for k in strips(p) {
                start[k + 1] += 1;
            }
        }
        for k in 0..count {
            start[k + 1] += start[k];
        }
        let mut next = start.clone();
        let mut triangles = vec![0; start[count] as usize];
        for (index, p) in prepared.iter().enumerate() {
            for k in strips(p) {
                triangles[next[k] as usize] = index as u32;
                next[k] += 1;
            }
        }
        Strips { start, triangles }
    }

    /// The triangles reaching rows `r0..r1`, strip by strip: (the strip's rows within
    /// `r0..r1`, first and after the last, the prepared triangle).
    fn triangles(&self, r0: i32, r1: i32) -> impl Iterator<Item = (i32, i32, usize)> + '_ {
        let strips = r0 as usize / STRIP..(r1 as usize).div_ceil(STRIP);
        strips.flat_map(move |k| {
            let rows = (k * STRIP) as i32;
            let (from, to) = (rows.max(r0), (rows + STRIP as i32).min(r1));
            let range = self.start[k] as usize..self.start[k + 1] as usize;
            self.triangles[range]
                .iter()
                .map(move |&t| (from, to, t as usize))
        })
    }
}

/// What a full render saw at every pixel: the triangle (hence object), as each row's runs of
/// pixels that show one triangle. The barycentrics and depth are not stored:
/// [`TriangleSetup::fragment_at`] gives them back bit for bit from the pixel, so a
/// lighting-only edit re-shades from here with no transform, clip, rasterization or depth
/// test, and gets the pixels a full render would (8 bytes a run).
pub struct Visibility {
    geometry: Geometry,
    /// Each row's runs: left to right for Phong shading, in the order the scan found them
    /// otherwise.
    runs: Vec<Vec<Run>>,
    /// Row-major, the depth-tested scan's (empty without one): 1 + the index of the prepared
    /// triangle seen, 0 where the background shows, and the z-buffer. Kept for the next
    /// frame to fill again.
    seen: Vec<u32>,
    depth: Vec<f32>,
}

impl std::fmt::Debug for Visibility {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "Visibility({}×{}, {} triangles, {} pixels covered)",
            self.geometry.width,
            self.geometry.height,
            self.geometry.prepared.len(),
            self.covered()
        )
    }
}

impl Visibility {
    /// The picture's size in pixels.
    pub fn size(&self) -> (u32, u32) {
        (self.geometry.width, self.geometry.height)
    }

    /// How many pixels show an object.
    pub fn covered(&self) -> usize {
        let runs = self.runs.iter().flatten();
        runs.map(Run::len).sum()
    }

    /// The prepared triangle seen at `pixel`, `None` for the background or outside.
    fn shown(&self, pixel: IVec2) -> Option<usize> {
        let (w, h) = self.size();
        if pixel.x < 0 || pixel.y < 0 || pixel.x as u32 >= w || pixel.y as u32 >= h {
            return None;
        }
        shown(&self.runs[pixel.y as usize], pixel.x as usize)
    }

    /// The object and NDC depth seen at `pixel`, `None` for the background or outside.
    pub fn at(&self, pixel: IVec2) -> Option<(usize, f32)> {
        let prep = &self.geometry.prepared[self.shown(pixel)?];
        // The depth the scan had, bit for bit (the buffer holds it only under a z-buffer).
        Some((prep.object, prep.setup.fragment_at(pixel).z as f32))
    }
}

/// The lighting of one frame: the compiled shaders, the colours computed once per face or
/// vertex, and the last stages' settings. Everything a lighting-only edit changes.
struct Lighting {
    shaders: Vec<Shader>,
    /// Each object's shader in f32 lanes, when Phong shading lights pixels with
    /// [`Precision::Lanes`] and the object's numbers fit f32. Unless every object has one, the
    /// whole frame takes the f64 reference (and its plan says so).
    lanes: Vec<Option<Lanes>>,
    /// The light factors a pixel keeps ([`Lanes::factor_count`], the same for every object:
    /// the scene's lights).
    factor_count: usize,
    /// Flat shading's colour of each prepared triangle and whether its sum overflowed.
    flat: Vec<(DVec3, bool)>,
    /// Gouraud shading's vertex colours (after the overflow rule) and the sum's largest
    /// component, at the corners of each prepared triangle: one load per pixel.
    corners: Vec<[(DVec3, f64); 3]>,
    /// In f32 lanes, the planes of those over `w`, and of `1/w`, per prepared triangle
    /// (`None` where they do not fit f32).
    colour_planes: Vec<Option<ColourPlanes>>,
    /// Whether pixels are interpolated (and Phong's lit) in f32 lanes: [`Precision::Lanes`]
    /// outside the all-stages path. Phong needs every object's [`Lighting::lanes`] too.
    f32_lanes: bool,
    shading: Shading,
    overflow: Overflow,
    all_stages: bool,
    grey: bool,
    gamma: Option<f64>,
    /// The clustered-dot thresholds when the output is bilevel.
    halftone: Option<Vec<f32>>,
    halftone_n: u32,
    background: DVec3,
    background_code: [u8; 4],
    /// Whether pixels are encoded as they are shaded: in f32 lanes, and none of grey, gamma
    /// and halftone runs (which need the linear colour first).
    encoded: bool,
    /// The lighting done once per face or vertex.
    counters: Counters,
}

/// The shaders of every object of `scene` under the plan's terms.
fn shaders(scene: &Scene, plan: &Plan) -> Vec<Shader> {
    let view = view_from_world(&scene.camera);
    let lights = EyeLight::all_from_scene(&scene.lights, &view);
    let terms: Vec<_> = (0..lights.len()).map(|i| plan.light_terms(i)).collect();
    let enabled: Vec<bool> = scene.lights.iter().map(|l| l.enabled).collect();
    let m_a = rgb(scene.global_ambient);
    scene
        .objects
        .iter()
        .map(|object| {
            Shader::new(
                scene.technique,
                &object.material,
                m_a,
                &lights,
                &terms,
                &enabled,
                scene.specular_model,
                scene.local_viewer,
            )
            .with_attenuation_clamp(scene.clamp_attenuation, scene.technique)
        })
        .collect()
}

impl Geometry {
    fn new(
        scene: &Scene,
        width: u32,
        height: u32,
        plan: &Plan,
        meshes: &MeshCache,
    ) -> Result<Geometry, Error> {
        scene.validate_values()?;
        if !(1..=MAX_SIZE).contains(&width) || !(1..=MAX_SIZE).contains(&height) {
            return Err(Error::Input(format!(
                "the picture is {width}×{height}; each side must be 1 to {MAX_SIZE} pixels"
            )));
        }
        let view = view_from_world(&scene.camera);
        let mut counters = Counters::default();
        let mut objects = Vec::new();
        let mut triangles = 0u64;
        for (i, object) in scene.objects.iter().enumerate() {
            let mesh = meshes
                .mesh(&object.shape, object.normals)
                .map_err(|e| Error::Input(format!("object {i}: OBJ file {e}")))?;
            // An OBJ file's faces are known only now (a file may have changed since the scene
            // was checked).
            triangles += mesh.triangles.len() as u64;
            crate::budget::check_triangles(triangles)?;
            let view_from_object = view * object.transform.world_from_object();
            let linear = DMat3::from_mat4(view_from_object);
            let normal_matrix = linear.inverse().transpose();
            let mut p_eye = try_vec(mesh.positions.len(), "the eye-space vertices")?;
            p_eye.extend(
                mesh.positions
                    .iter()
                    .map(|&p| view_from_object.transform_point3(p)),
            );
            let mut n_eye = try_vec(mesh.normals.len(), "the eye-space normals")?;
            n_eye.extend(
                mesh.normals
                    .iter()
                    .map(|&n| (normal_matrix * n).normalize_or_zero()),
            );
            counters.vertices_transformed += mesh.positions.len() as u64;
            objects.push(ObjectGeometry {
                mesh,
                p_eye,
                n_eye,
                mirrored: linear.determinant() < 0.0,
            });
        }
        let mut geometry = Geometry {
            objects,
            prepared: PreparedList::default(),
            strips: Strips::default(),
            width,
            height,
            depth_test: plan.runs(Stage::DepthTest),
            sort_runs: scene.shading == Shading::Phong,
            counters,
        };
        geometry.prepare(
            &clip_from_view(&scene.camera, width, height),
            scene.cull_back_faces,
        )?;
        geometry.strips = Strips::new(&geometry.prepared, height);
        Ok(geometry)
    }

    /// Clips, sets up and culls every triangle: natively in two halves on two threads when
    /// there are many (the halves' lists joined in draw order, so the same list).
    fn prepare(&mut self, clip_from_view: &DMat4, cull: bool) -> Result<(), Error> {
        let vertices = self.vertices(clip_from_view)?;
        let total: usize = self.objects.iter().map(|o| o.mesh.triangles.len()).sum();
        let range = |from: usize, to: usize| self.prepare_range(&vertices, from, to, cull);
        let (first, second) = halves(total, range);
        let ((first, mut c), (second, c_rest)) = (first?, second?);
        c.add(&c_rest);
        self.counters.add(&c);
        self.prepared = PreparedList { first, second };
        Ok(())
    }

    /// Every object's vertices through the projection.
    fn vertices(&self, clip_from_view: &DMat4) -> Result<Vec<ObjectVertices>, Error> {
        let (width, height) = (self.width, self.height);
        self.objects
            .iter()
            .map(|object| {
                let mut clip = try_vec(object.p_eye.len(), "the clip-space vertices")?;
                clip.extend(object.p_eye.iter().map(|p| ClipVertex {
                    clip: *clip_from_view * p.extend(1.0),
                    varyings: [0.0; 3],
                }));
                // Each vertex divided once (a mesh vertex is shared by about six triangles)
                // for the triangles that need no clipping: the values `from_clip` gives them.
                let mut screen = try_vec(clip.len(), "the screen-space vertices")?;
                screen.extend(clip.iter().map(|v: &ClipVertex<3>| {
                    inside_clip_volume(v.clip).then(|| ScreenVertex::from_clip(v, width, height))
                }));
                Ok(ObjectVertices { clip, screen })
            })
            .collect()
    }

    /// Prepares the triangles `from..to` of the scene (counted across its objects in order).
    fn prepare_range(
        &self,
        vertices: &[ObjectVertices],
        from: usize,
        to: usize,
        cull: bool,
    ) -> Result<(Vec<Prepared>, Counters), Error> {
        let identity = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let (width, height) = (self.width, self.height);
        let mut c = Counters::default();
        let mut prepared = try_vec(to - from, "the prepared triangles")?;
        let mut add = |screen, object: usize, triangle: usize, whole: bool, mirrored: bool| {
            // Culled as soon as the winding is known, before the rest of the setup. A mirroring
            // transform reverses every winding, so its outside faces arrive clockwise.
            let faces = match (cull, mirrored) {
                (false, _) => Cull::None,
                (true, false) => Cull::BackFaces,
                (true, true) => Cull::FrontFaces,
            };
            if cull {
                c.cull_tests += 1;
            }
            let Some(setup) = TriangleSetup::new(screen, width, height, faces) else {
                return;
            };
            c.triangles_rasterized += 1;
            prepared.push(Prepared {
                planes: planes::barycentric(&setup),
                setup,
                object,
                triangle,
                whole,
            });
        };
        let mut first = 0;
        for (o, (object, ObjectVertices { clip, screen })) in
            self.objects.iter().zip(vertices).enumerate()
        {
            let triangles = &object.mesh.triangles;
            let (lo, hi) = (from.max(first) - first, to.min(first + triangles.len()));
            let hi = hi.saturating_sub(first);
            first += triangles.len();
            for (t, &tri) in triangles.iter().enumerate().take(hi).skip(lo) {
                c.triangles_clipped += 1;
                if let [Some(a), Some(b), Some(d)] = tri.map(|i| screen[i as usize]) {
                    let mut whole = [a, b, d];
                    for (v, varyings) in whole.iter_mut().zip(identity) {
                        v.varyings = varyings;
                    }
                    add(whole, o, t, true, object.mirrored);
                    continue;
                }
                let vertices = [0, 1, 2].map(|k| ClipVertex {
                    varyings: identity[k],
                    ..clip[tri[k] as usize]
                });
                let poly = clip_polygon(vertices);
                let pieces = poly.vertices();
                let whole =
                    pieces.len() == 3 && pieces.iter().zip(identity).all(|(v, i)| v.varyings == i);
                for k in 1..pieces.len().saturating_sub(1) {
                    let screen = [pieces[0], pieces[k], pieces[k + 1]]
                        .map(|v| ScreenVertex::from_clip(&v, width, height));
                    add(screen, o, t, whole, object.mirrored);
                }
            }
        }
        Ok((prepared, c))
    }

    /// Scans the triangles over rows `y0..` (as many as `runs` holds) into each row's runs,
    /// depth-testing when the plan says so in `scratch` (the triangle seen and the depth of
    /// each pixel of the rows).
    fn rasterize(
        &self,
        y0: usize,
        runs: &mut [Vec<Run>],
        scratch: (&mut [u32], &mut [f32]),
        c: &mut Counters,
    ) {
        let w = self.width as usize;
        let (r0, r1) = (y0 as i32, (y0 + runs.len()) as i32);
        for row in runs.iter_mut() {
            row.clear();
        }
        let mut fragments = 0u64;
        if self.depth_test {
            let (seen, depth) = scratch;
            seen.fill(0);
            depth.fill(f32::INFINITY);
            for (r0, r1, index) in self.strips.triangles(r0, r1) {
                let id = index as u32 + 1;
                self.prepared[index].setup.scan(r0, r1, |f| {
                    fragments += 1;
                    let i = (f.pixel.y - y0 as i32) as usize * w + f.pixel.x as usize;
                    let z = f.z as f32;
                    if z >= depth[i] {
                        return;
                    }
                    depth[i] = z;
                    seen[i] = id;
                });
            }
            for (row, seen) in runs.iter_mut().zip(seen.chunks(w)) {
                row.extend(runs_of(seen).map(|(from, to, index)| Run::new(from, to, index)));
            }
            c.depth_tests += fragments;
        } else {
            // Nothing overlaps (the plan says so): a triangle's span of a row is a run, and
            // its depth is not needed (`Visibility::at` works it out from the pixel).
            for (r0, r1, index) in self.strips.triangles(r0, r1) {
                self.prepared[index].setup.spans(r0, r1, |y, first, last| {
                    let row = &mut runs[(y - y0 as i32) as usize];
                    row.push(Run::new(first as usize, last as usize + 1, index));
                    fragments += (last - first + 1) as u64;
                });
            }
            // Left to right for Phong shading, as the depth-tested scan finds them, so that
            // neighbouring runs of one object are lit together (flat and Gouraud shading
            // take a run at a time, and the sorting would cost them about 5 % of a frame).
            if self.sort_runs {
                for row in runs.iter_mut() {
                    row.sort_unstable_by_key(|r| r.from);
                }
            }
        }
        c.fragments += fragments;
    }
}

impl Lighting {
    /// Compiles the lighting of `scene` over `geometry` and lights each drawn face (flat) or
    /// vertex (Gouraud) once.
    fn new(scene: &Scene, geometry: &Geometry, plan: &Plan) -> Result<Lighting, Error> {
        scene.validate_values()?;
        let halftone_n = match scene.output {
            Output::Bilevel { n } => n,
            _ => 0,
        };
        let shaders = shaders(scene, plan);
        let background = apply_overflow(DVec3::from(scene.background), Overflow::Clamp).0;
        let f32_lanes = !plan.all_stages && plan.precision == Precision::Lanes;
        let in_lanes = scene.shading == Shading::Phong && f32_lanes;
        let lanes: Vec<Option<Lanes>> = shaders
            .iter()
            .zip(&geometry.objects)
            .map(|(shader, object)| {
                let extent = object
                    .p_eye
                    .iter()
                    .fold(0.0f64, |m, p| m.max(p.abs().max_element()));
                in_lanes.then(|| Lanes::new(shader, extent)).flatten()
            })
            .collect();
        let factor_count = lanes.iter().flatten().next().map_or(0, Lanes::factor_count);
        let mut light = Lighting {
            shaders,
            lanes,
            factor_count,
            flat: Vec::new(),
            corners: Vec::new(),
            colour_planes: Vec::new(),
            f32_lanes,
            shading: scene.shading,
            overflow: scene.overflow,
            all_stages: plan.all_stages,
            grey: plan.runs(Stage::Grey),
            gamma: plan.runs(Stage::Gamma).then_some(scene.gamma),
            halftone: plan
                .runs(Stage::Halftone)
                .then(|| clustered_dot_thresholds(halftone_n))
                .transpose()?,
            halftone_n,
            background,
            background_code: encoder().rgba(background),
            encoded: false,
            counters: Counters::default(),
        };
        light.encoded =
            f32_lanes && !light.grey && light.gamma.is_none() && light.halftone.is_none();
        if light.shaders.len() != geometry.objects.len() {
            return Err(Error::Input(
                "a re-shade needs the scene's objects of its last full render".into(),
            ));
        }
        light.light_faces_and_vertices(geometry);
        Ok(light)
    }

    /// `plan`, saying [`Precision::Reference`] when it asked for lanes that a number out of
    /// f32's range ruled out.
    fn honest(&self, plan: Plan) -> Plan {
        if plan.precision == Precision::Lanes && self.shading == Shading::Phong && !self.in_lanes()
        {
            plan.with_precision(Precision::Reference)
        } else {
            plan
        }
    }

    /// Whether every object's pixels are lit in f32 lanes.
    fn in_lanes(&self) -> bool {
        !self.lanes.is_empty() && self.lanes.iter().all(Option::is_some)
    }

    /// Whether `last`'s lanes left factors that light this frame's pixels too.
    fn same_factors(&self, last: &[Option<Lanes>]) -> bool {
        self.lanes.len() == last.len()
            && self.lanes.iter().zip(last).all(|(a, b)| match (a, b) {
                (Some(a), Some(b)) => a.same_factors(b),
                _ => false,
            })
    }

    fn light_faces_and_vertices(&mut self, geometry: &Geometry) {
        if self.all_stages {
            return;
        }
        let mut counts = TermCounts::default();
        let mut c = Counters::default();
        match self.shading {
            Shading::Flat => {
                let ((mut flat, c0, t0), (rest, c1, t1)) = (geometry.prepared)
                    .in_halves(|_, prepared| self.light_faces(geometry, prepared));
                flat.extend(rest);
                self.flat = flat;
                for (ci, ti) in [(c0, t0), (c1, t1)] {
                    c.add(&ci);
                    counts.add(&ti);
                }
            }
            Shading::Gouraud => {
                // Each vertex is lit once, however many triangles share it.
                let mut lit: Vec<Vec<Option<(DVec3, f64)>>> = geometry
                    .objects
                    .iter()
                    .map(|o| vec![None; o.p_eye.len()])
                    .collect();
                let mut corners = Vec::with_capacity(geometry.prepared.len());
                for prep in geometry.prepared.iter() {
                    let object = &geometry.objects[prep.object];
                    let tri = object.mesh.triangles[prep.triangle];
                    let mut corner = |i: u32| {
                        *lit[prep.object][i as usize].get_or_insert_with(|| {
                            c.vertex_lightings += 1;
                            self.vertex_colour(prep.object, object, i, &mut c, &mut counts)
                        })
                    };
                    corners.push([corner(tri[0]), corner(tri[1]), corner(tri[2])]);
                }
                if self.f32_lanes {
                    let (mut planes, rest) = geometry.prepared.in_halves(|from, prepared| {
                        let planes = prepared
                            .iter()
                            .zip(&corners[from..])
                            .map(|(p, corners)| ColourPlanes::new(&p.setup, corners));
                        planes.collect::<Vec<_>>()
                    });
                    planes.extend(rest);
                    self.colour_planes = planes;
                }
                self.corners = corners;
            }
            Shading::Phong => {}
        }
        c.terms.add(&counts);
        self.counters.add(&c);
    }

    /// Flat shading's colour of each of `prepared`, lit at the face's centroid, and whether its
    /// sum overflowed; the counters and terms of the lighting.
    fn light_faces(
        &self,
        geometry: &Geometry,
        prepared: &[Prepared],
    ) -> (Vec<(DVec3, bool)>, Counters, TermCounts) {
        let (mut c, mut counts) = (Counters::default(), TermCounts::default());
        let mut flat = Vec::with_capacity(prepared.len());
        // The pieces of one clipped triangle are consecutive and share its colour.
        let mut last = None;
        for prep in prepared {
            let key = (prep.object, prep.triangle);
            if let Some((k, colour)) = last
                && k == key
            {
                flat.push(colour);
                continue;
            }
            let object = &geometry.objects[prep.object];
            let (p, n) = object.face(object.mesh.triangles[prep.triangle]);
            c.face_lightings += 1;
            let sum = self.shaders[prep.object].shade(p, n, &mut counts);
            c.overflow_rule += 1;
            let colour = apply_overflow(sum, self.overflow);
            flat.push(colour);
            last = Some((key, colour));
        }
        (flat, c, counts)
    }

    /// Shades rows `y0..` (as many as `runs` holds) from what each pixel shows, then
    /// post-processes and encodes them into `rgba`.
    #[allow(clippy::too_many_arguments)]
    fn shade(
        &self,
        geometry: &Geometry,
        y0: usize,
        runs: &[Vec<Run>],
        mut relit: Relit,
        rgba: &mut [u8],
        overflow: &mut [bool],
        c: &mut Counters,
    ) {
        let w = geometry.width as usize;
        // One row of colours at a time (none when they go straight to bytes): a buffer that
        // small is reused by the allocator, where a band's worth would be fresh pages (faults
        // and clearing) every band of every frame.
        let mut colour = if self.encoded {
            Vec::new()
        } else {
            vec![self.background; w]
        };
        let mut counts = TermCounts::default();
        let mut shaded = 0u64;
        let rows = runs
            .iter()
            .zip(overflow.chunks_mut(w))
            .zip(rgba.chunks_mut(w * 4));
        let in_lanes = self.in_lanes();
        let per_row = w * self.factor_count;
        for (row, ((runs, overflow), rgba)) in rows.enumerate() {
            let y = y0 + row;
            let colour = &mut colour[..if self.encoded { 0 } else { w }];
            // The background everywhere first; the row's shading writes its covered pixels.
            let mut out = if self.encoded {
                for px in rgba.chunks_exact_mut(4) {
                    px.copy_from_slice(&self.background_code);
                }
                c.encoded_pixels += w as u64;
                Sink::Encoded(&mut *rgba, encoder())
            } else {
                colour.fill(self.background);
                Sink::Linear(&mut *colour)
            };
            let out = &mut out;
            overflow.fill(false);
            let n = runs.iter().map(Run::len).sum::<usize>() as u64;
            shaded += n;
            let factors = row * per_row..(row + 1) * per_row;
            match (self.shading, self.all_stages, &mut relit) {
                (Shading::Phong, false, Relit::Relight(f)) if in_lanes => {
                    self.relight_row(geometry, runs, out, overflow, &f[factors]);
                    c.pixels_relit += n;
                    c.overflow_rule += n;
                }
                (Shading::Phong, false, Relit::Record(f)) if in_lanes => {
                    let record = Some(&mut f[factors]);
                    self.phong_row(geometry, y, runs, out, overflow, record, c, &mut counts);
                }
                (Shading::Phong, false, _) if in_lanes => {
                    self.phong_row(geometry, y, runs, out, overflow, None, c, &mut counts);
                }
                (Shading::Gouraud, false, _) if self.f32_lanes => {
                    self.gouraud_lanes_row(geometry, y, runs, out, overflow);
                    c.colour_interpolations += n;
                }
                (Shading::Gouraud, false, _) => {
                    self.gouraud_row(geometry, y, runs, out, overflow);
                    c.colour_interpolations += n;
                }
                _ => self.fragment_row(geometry, y, runs, out, overflow, c, &mut counts),
            }
            if !self.encoded {
                self.post_process(y as i32, w, colour, rgba, c);
            }
        }
        c.pixels_shaded += shaded;
        c.terms.add(&counts);
    }

    /// Row `y` a fragment at a time: flat shading's face colours, and the f64 reference and
    /// all-stages paths.
    #[allow(clippy::too_many_arguments)]
    fn fragment_row(
        &self,
        geometry: &Geometry,
        y: usize,
        runs: &[Run],
        out: &mut Sink,
        overflow: &mut [bool],
        c: &mut Counters,
        counts: &mut TermCounts,
    ) {
        if self.shading == Shading::Flat && !self.all_stages {
            // Flat shading's fast path needs no attribute, only the face's colour.
            for (from, to, index) in runs.iter().map(Run::parts) {
                let (colour, over) = self.flat[index];
                out.fill(from, to, colour);
                overflow[from..to].fill(over);
            }
            return;
        }
        for (x, index) in covered(runs) {
            let prep = &geometry.prepared[index];
            let object = &geometry.objects[prep.object];
            let tri = object.mesh.triangles[prep.triangle];
            let beta = prep.beta(IVec2::new(x as i32, y as i32));
            let (colour, over) = self.shade_fragment(object, tri, prep, &beta, c, counts);
            out.put(x, colour);
            overflow[x] = over;
        }
    }

    /// Gouraud shading of row `y` in f64, the reference: each pixel mixes its triangle's
    /// corner colours.
    fn gouraud_row(
        &self,
        geometry: &Geometry,
        y: usize,
        runs: &[Run],
        out: &mut Sink,
        overflow: &mut [bool],
    ) {
        for (x, index) in covered(runs) {
            let beta = geometry.prepared[index].beta(IVec2::new(x as i32, y as i32));
            let [a, b, d] = &self.corners[index];
            out.put(x, a.0 * beta[0] + b.0 * beta[1] + d.0 * beta[2]);
            overflow[x] = a.1 * beta[0] + b.1 * beta[1] + d.1 * beta[2] > 1.0;
        }
    }

    /// Gouraud's colour at vertex `i` of object `o` (after the overflow rule) and its sum's
    /// largest component, which the pixels between vertices interpolate.
    fn vertex_colour(
        &self,
        o: usize,
        object: &ObjectGeometry,
        i: u32,
        c: &mut Counters,
        counts: &mut TermCounts,
    ) -> (DVec3, f64) {
        let (p, n) = (object.p_eye[i as usize], object.n_eye[i as usize]);
        let sum = self.shaders[o].shade(p, n, counts);
        c.overflow_rule += 1;
        (apply_overflow(sum, self.overflow).0, sane_max(sum))
    }

    /// Gouraud shading of row `y` in f32 lanes: eight neighbouring pixels of a triangle at
    /// once, their colours the triangle's colour planes over `1/w`.
    fn gouraud_lanes_row(
        &self,
        geometry: &Geometry,
        y: usize,
        runs: &[Run],
        out: &mut Sink,
        overflow: &mut [bool],
    ) {
        for (from, to, index) in runs.iter().map(Run::parts) {
            match &self.colour_planes[index] {
                // The row's overflow flags are already false.
                Some(ColourPlanes::Within(planes)) => {
                    for x in (from..to).step_by(LANES) {
                        let [r, g, b, _] = planes.ratios(x as i32, y as i32);
                        out.put_lanes(x, (to - x).min(LANES), &[r, g, b]);
                    }
                    continue;
                }
                Some(ColourPlanes::Over(planes)) => {
                    for x in (from..to).step_by(LANES) {
                        let [r, g, b, max, _] = planes.ratios(x as i32, y as i32);
                        let count = (to - x).min(LANES);
                        out.put_lanes(x, count, &[r, g, b]);
                        for i in 0..count {
                            overflow[x + i] = max[i] > 1.0;
                        }
                    }
                    continue;
                }
                None => {}
            }
            // A sliver, or a sum beyond f32: mix the corners at the barycentrics (a sum's
            // largest component beyond f32 is the largest f32, which still overflows).
            let prep = &geometry.prepared[index];
            let corners = self.corners[index]
                .map(|(c, m)| [c.x as f32, c.y as f32, c.z as f32, (m as f32).min(f32::MAX)]);
            for x in (from..to).step_by(LANES) {
                let w = prep.weights(x, y);
                let mut mix = [[0.0f32; LANES]; 4];
                for (k, m) in mix.iter_mut().enumerate() {
                    for i in 0..LANES {
                        m[i] = w[0][i] * corners[0][k]
                            + w[1][i] * corners[1][k]
                            + w[2][i] * corners[2][k];
                    }
                }
                let count = (to - x).min(LANES);
                out.put_lanes(x, count, &[mix[0], mix[1], mix[2]]);
                for i in 0..count {
                    overflow[x + i] = mix[3][i] > 1.0;
                }
            }
        }
    }

    /// Phong shading of row `y` in f32 lanes: eight neighbouring pixels of one object at once,
    /// whichever triangles they show (a triangle's run of a row is often shorter than eight),
    /// their points and normals interpolated from their own triangle and lit together; with
    /// `record`, their light factors kept at their columns.
    #[allow(clippy::too_many_arguments)]
    fn phong_row(
        &self,
        geometry: &Geometry,
        y: usize,
        runs: &[Run],
        out: &mut Sink,
        overflow: &mut [bool],
        mut record: Option<&mut [Factors]>,
        c: &mut Counters,
        counts: &mut TermCounts,
    ) {
        let mut batch = Batch::default();
        for (from, to, index) in runs.iter().map(Run::parts) {
            let prep = &geometry.prepared[index];
            if self.lanes[prep.object].is_none() {
                continue;
            }
            let object = &geometry.objects[prep.object];
            let tri = object.mesh.triangles[prep.triangle];
            let corners = |v: &[DVec3]| {
                tri.map(|i| {
                    let p = v[i as usize];
                    [p.x as f32, p.y as f32, p.z as f32]
                })
            };
            let (p, n) = (corners(&object.p_eye), corners(&object.n_eye));
            for x in (from..to).step_by(LANES) {
                let count = (to - x).min(LANES);
                let w = prep.weights(x, y);
                let mut points = Points::default();
                for axis in 0..3 {
                    let lanes = points.p[axis].iter_mut().zip(&mut points.n[axis]);
                    for (i, (pv, nv)) in lanes.enumerate() {
                        *pv = w[0][i] * p[0][axis] + w[1][i] * p[1][axis] + w[2][i] * p[2][axis];
                        *nv = w[0][i] * n[0][axis] + w[1][i] * n[1][axis] + w[2][i] * n[2][axis];
                    }
                }
                // Into the batch, which is lit whenever it is full or the next pixel does not
                // continue it.
                let mut taken = 0;
                while taken < count {
                    if !batch.continues(prep.object, x + taken) {
                        self.light_batch(&mut batch, out, overflow, record.as_deref_mut(), counts);
                        batch.start(prep.object, x + taken);
                    }
                    taken += batch.take(&points, taken, count);
                    if batch.count == LANES {
                        self.light_batch(&mut batch, out, overflow, record.as_deref_mut(), counts);
                    }
                }
            }
            let n = (to - from) as u64;
            c.normal_interpolations += n;
            c.pixel_lightings += n;
            c.overflow_rule += n;
        }
        self.light_batch(&mut batch, out, overflow, record, counts);
    }

    /// Lights the batch's pixels (none when it is empty) and empties it.
    fn light_batch(
        &self,
        batch: &mut Batch,
        out: &mut Sink,
        overflow: &mut [bool],
        record: Option<&mut [Factors]>,
        counts: &mut TermCounts,
    ) {
        let (x, count) = (batch.x, batch.count);
        if let (Some(lanes), true) = (&self.lanes[batch.object], count > 0) {
            let l = self.factor_count;
            let kept = record.map(|r| &mut r[x * l..(x + count) * l]);
            let sums = lanes.shade(&batch.points, count, counts, kept);
            self.put_sums(&sums, x, count, out, overflow);
        }
        batch.count = 0;
    }

    /// Phong shading of one row from the light factors a re-shade kept: only colours or the
    /// shininess changed since.
    fn relight_row(
        &self,
        geometry: &Geometry,
        runs: &[Run],
        out: &mut Sink,
        overflow: &mut [bool],
        factors: &[Factors],
    ) {
        let l = self.factor_count;
        // Eight neighbouring pixels of one object at a time, whichever triangles they show:
        // the neighbouring runs of an object are one stretch of columns.
        let mut stretch: Option<(usize, usize, usize)> = None;
        let relight =
            |(object, from, to): (usize, usize, usize), out: &mut Sink, overflow: &mut [bool]| {
                let Some(lanes) = &self.lanes[object] else {
                    return;
                };
                for x in (from..to).step_by(LANES) {
                    let count = (to - x).min(LANES);
                    let sums = lanes.relight(&factors[x * l..(x + count) * l], count);
                    self.put_sums(&sums, x, count, out, overflow);
                }
            };
        for (from, to, index) in runs.iter().map(Run::parts) {
            let object = geometry.prepared[index].object;
            match &mut stretch {
                Some((o, _, end)) if *o == object && *end == from => *end = to,
                _ => {
                    if let Some(s) = stretch.replace((object, from, to)) {
                        relight(s, out, overflow);
                    }
                }
            }
        }
        if let Some(s) = stretch {
            relight(s, out, overflow);
        }
    }

    /// The first `count` of the lanes' `sums` after the overflow rule, at pixels `x..`.
    fn put_sums(
        &self,
        sums: &[[f32; LANES]; 3],
        x: usize,
        count: usize,
        out: &mut Sink,
        overflow: &mut [bool],
    ) {
        let (colour, over) = lanes::apply_overflow(sums, self.overflow);
        overflow[x..x + count].copy_from_slice(&over[..count]);
        out.put_lanes(x, count, &colour);
    }

    /// The colour of one visible fragment (after the overflow rule) and whether its sum
    /// overflowed, lit where the fragment is: the all-stages path, and Phong's f64 reference.
    /// (The plan's flat and Gouraud pixels read the colours lit once per face or vertex.)
    #[inline]
    fn shade_fragment(
        &self,
        object: &ObjectGeometry,
        tri: [u32; 3],
        prep: &Prepared,
        beta: &[f64; 3],
        c: &mut Counters,
        counts: &mut TermCounts,
    ) -> (DVec3, bool) {
        let shader = &self.shaders[prep.object];
        match self.shading {
            Shading::Flat => {
                c.pixel_lightings += 1;
                let (p, n) = object.face(tri);
                let sum = shader.shade(p, n, counts);
                c.overflow_rule += 1;
                apply_overflow(sum, self.overflow)
            }
            Shading::Gouraud => {
                c.pixel_lightings += 1;
                let mut vertex = |i| self.vertex_colour(prep.object, object, i, c, counts);
                let v = [vertex(tri[0]), vertex(tri[1]), vertex(tri[2])];
                c.colour_interpolations += 1;
                let colour = v[0].0 * beta[0] + v[1].0 * beta[1] + v[2].0 * beta[2];
                let raw = v[0].1 * beta[0] + v[1].1 * beta[1] + v[2].1 * beta[2];
                (colour, raw > 1.0)
            }
            Shading::Phong => {
                c.normal_interpolations += 1;
                let (p, n) = object.at(tri, beta);
                let n = n.normalize_or_zero();
                c.pixel_lightings += 1;
                let sum = shader.shade(p, n, counts);
                c.overflow_rule += 1;
                apply_overflow(sum, self.overflow)
            }
        }
    }

    /// Grey, gamma, halftone and encoding of one band's colours into its RGBA rows.
    fn post_process(&self, r0: i32, w: usize, colour: &[DVec3], rgba: &mut [u8], c: &mut Counters) {
        let encoder = encoder();
        if !self.grey && self.gamma.is_none() && self.halftone.is_none() {
            // Runs of one colour (the background, a flat face) are encoded once.
            let mut last = (DVec3::NAN, [0u8; 4]);
            for (col, px) in colour.iter().zip(rgba.chunks_exact_mut(4)) {
                if *col != last.0 {
                    last = (*col, encoder.rgba(*col));
                }
                px.copy_from_slice(&last.1);
            }
            c.encoded_pixels += colour.len() as u64;
            return;
        }
        for (i, (col, px)) in colour.iter().zip(rgba.chunks_exact_mut(4)).enumerate() {
            let mut v = *col;
            if self.grey {
                c.grey_pixels += 1;
                v = DVec3::splat(luminance(v));
            }
            if let Some(gamma) = self.gamma {
                c.gamma_pixels += 1;
                let e = 1.0 / gamma;
                v = DVec3::new(v.x.powf(e), v.y.powf(e), v.z.powf(e));
            }
            if let Some(thresholds) = &self.halftone {
                c.halftone_pixels += 1;
                let n = self.halftone_n as usize;
                let (x, y) = (i % w, r0 as usize + i / w);
                // In f32, as the Halftoning lesson's images are, so the two agree at ties.
                let white = (v.x as f32) >= thresholds[(y % n) * n + x % n];
                v = DVec3::splat(if white { 1.0 } else { 0.0 });
            }
            c.encoded_pixels += 1;
            px.copy_from_slice(&encoder.rgba(v));
        }
    }
}

/// Up to [`LANES`] neighbouring pixels of one object, from column `x`, waiting to be lit
/// together.
#[derive(Default)]
struct Batch {
    object: usize,
    x: usize,
    count: usize,
    points: Points,
}

impl Batch {
    /// Whether column `x` of `object` continues the batch: it holds pixels of `object` up to
    /// the one before.
    fn continues(&self, object: usize, x: usize) -> bool {
        self.count > 0 && self.object == object && self.x + self.count == x
    }

    /// Empty, to start at column `x` of `object`.
    fn start(&mut self, object: usize, x: usize) {
        (self.object, self.x, self.count) = (object, x, 0);
    }

    /// Takes lanes `from..to` of `points`, as many as there is room for; how many it took.
    fn take(&mut self, points: &Points, from: usize, to: usize) -> usize {
        let n = (to - from).min(LANES - self.count);
        for axis in 0..3 {
            let at = self.count..self.count + n;
            self.points.p[axis][at.clone()].copy_from_slice(&points.p[axis][from..from + n]);
            self.points.n[axis][at].copy_from_slice(&points.n[axis][from..from + n]);
        }
        self.count += n;
        n
    }
}

/// Gouraud's colour planes of a prepared triangle in f32 lanes: red, green and blue over `w`,
/// and `1/w`; with the plane of the sum's largest component too when a corner's exceeds 1. A
/// pixel's sum is a mix of the corners', so without such a corner none of its pixels
/// overflows and the flags need no plane.
enum ColourPlanes {
    Within(Planes<4>),
    Over(Planes<5>),
}

impl ColourPlanes {
    /// `None` where a plane does not fit f32.
    fn new(setup: &TriangleSetup<3>, corners: &[(DVec3, f64); 3]) -> Option<ColourPlanes> {
        if corners.iter().all(|&(_, m)| m <= 1.0) {
            let at = corners.map(|(c, _)| [c.x, c.y, c.z, 1.0]);
            planes::attributes(setup, &at).map(ColourPlanes::Within)
        } else {
            let at = corners.map(|(c, m)| [c.x, c.y, c.z, m, 1.0]);
            planes::attributes(setup, &at).map(ColourPlanes::Over)
        }
    }
}

/// The covered pixels of a row's runs: (column, prepared triangle).
fn covered(runs: &[Run]) -> impl Iterator<Item = (usize, usize)> + '_ {
    runs.iter().flat_map(|r| {
        let (from, to, index) = r.parts();
        (from..to).map(move |x| (x, index))
    })
}

/// Pixels `from..to` of a row, neighbours that show prepared triangle `index`: what shading
/// walks, found once by the rasterizer and kept in the visibility buffer, so that neither a
/// frame nor a re-shade looks at each pixel to find which triangle it shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Run {
    from: u16,
    to: u16,
    index: u32,
}

impl Run {
    /// The columns fit, a row being at most [`MAX_SIZE`] pixels, and so does the index: a
    /// scene's triangles are far fewer than 2³² (tessellation and OBJ files are bounded).
    fn new(from: usize, to: usize, index: usize) -> Run {
        Run {
            from: from as u16,
            to: to as u16,
            index: index as u32,
        }
    }

    /// (first column, column after the last, prepared triangle).
    #[inline]
    fn parts(&self) -> (usize, usize, usize) {
        (self.from.into(), self.to.into(), self.index as usize)
    }

    /// How many pixels.
    fn len(&self) -> usize {
        usize::from(self.to - self.from)
    }
}

/// The triangle `row`'s runs show at column `x`.
fn shown(row: &[Run], x: usize) -> Option<usize> {
    let mut runs = row.iter().map(Run::parts);
    runs.find(|&(from, to, _)| (from..to).contains(&x))
        .map(|(_, _, index)| index)
}

/// The runs of neighbouring pixels of a row of a depth-tested scan that show one triangle:
/// (first column, column after the last, prepared triangle).
fn runs_of(seen: &[u32]) -> impl Iterator<Item = (usize, usize, usize)> + '_ {
    let mut x = 0;
    std::iter::from_fn(move || {
        while x < seen.len() {
            let (from, id) = (x, seen[x]);
            x += seen[x..].iter().take_while(|&&s| s == id).count();
            if let Some(index) = id.checked_sub(1) {
                return Some((from, x, index as usize));
            }
        }
        None
    })
}

/// Where a row's shading writes its pixels: linear colours for grey, gamma and halftone to
/// follow, or, when none of them runs, sRGB bytes at once (no row of colours to write and
/// read back).
enum Sink<'a> {
    Linear(&'a mut [DVec3]),
    Encoded(&'a mut [u8], &'static Encoder),
}

impl Sink<'_> {
    /// Pixel `x` is `colour`.
    #[inline]
    fn put(&mut self, x: usize, colour: DVec3) {
        match self {
            Sink::Linear(row) => row[x] = colour,
            Sink::Encoded(rgba, encoder) => {
                rgba[x * 4..x * 4 + 4].copy_from_slice(&encoder.rgba(colour));
            }
        }
    }

    /// Pixels `x..x + count` are the first `count` lanes of `colour` (channel by channel).
    #[inline]
    fn put_lanes(&mut self, x: usize, count: usize, colour: &[[f32; LANES]; 3]) {
        match self {
            Sink::Linear(row) => {
                for i in 0..count {
                    row[x + i] = DVec3::new(
                        f64::from(colour[0][i]),
                        f64::from(colour[1][i]),
                        f64::from(colour[2][i]),
                    );
                }
            }
            Sink::Encoded(rgba, encoder) => encoder.encode_lanes(colour, count, &mut rgba[x * 4..]),
        }
    }

    /// Pixels `from..to` are `colour`.
    fn fill(&mut self, from: usize, to: usize, colour: DVec3) {
        match self {
            Sink::Linear(row) => row[from..to].fill(colour),
            Sink::Encoded(rgba, encoder) => {
                let code = encoder.rgba(colour);
                for px in rgba[from * 4..to * 4].chunks_exact_mut(4) {
                    px.copy_from_slice(&code);
                }
            }
        }
    }
}

/// One band of rows: its first row, its RGBA bytes, its overflow flags and what its pixels
/// show (written by a full render, read by a re-shade).
#[cfg(not(target_arch = "wasm32"))]
type Band<'a> = (usize, &'a mut [u8], &'a mut [bool], Seen<'a>);

/// A band's share of the visibility buffer.
enum Seen<'a> {
    /// A full render: rasterize into these rows' runs (through the depth-tested scan's
    /// triangle seen and depth of each pixel, empty without one), then shade.
    Fresh(&'a mut [Vec<Run>], &'a mut [u32], &'a mut [f32]),
    /// A re-shade: shade from the runs an earlier render found, and its light factors.
    Cached(&'a [Vec<Run>], Relit<'a>),
}

/// A re-shade's use of the light factors ([`Factors`]), [`Lighting::factor_count`] a pixel.
enum Relit<'a> {
    /// None kept: not Phong in lanes, or too large a buffer.
    Unused,
    /// Lit in full, keeping each pixel's factors for the next edit.
    Record(&'a mut [Factors]),
    /// Re-lit from the last re-shade's factors: only colours or the shininess changed.
    Relight(&'a [Factors]),
}

impl<'a> Relit<'a> {
    /// The share of rows `from..to` of the factors `source` holds (`per_row` a row).
    fn of(source: &'a mut FactorSource, per_row: usize, from: usize, to: usize) -> Relit<'a> {
        match source {
            FactorSource::Unused => Relit::Unused,
            FactorSource::Record(f) => Relit::Record(&mut f[from * per_row..to * per_row]),
            FactorSource::Relight(f) => Relit::Relight(&f.factors[from * per_row..to * per_row]),
        }
    }

    /// Consecutive shares of `per_band` factors, `count` of them.
    #[cfg(not(target_arch = "wasm32"))]
    fn bands(self, per_band: usize, count: usize) -> Vec<Relit<'a>> {
        match self {
            Relit::Unused => (0..count).map(|_| Relit::Unused).collect(),
            Relit::Record(f) => f.chunks_mut(per_band).map(Relit::Record).collect(),
            Relit::Relight(f) => f.chunks(per_band).map(Relit::Relight).collect(),
        }
    }
}

/// The light factors a Phong re-shade kept of every pixel, and the lanes that lit them.
#[derive(Debug)]
pub struct LightFactors {
    lanes: Vec<Option<Lanes>>,
    /// Row-major, [`Lighting::factor_count`] a pixel (the background's unused).
    factors: Vec<Factors>,
}

/// The most light factors a re-shade keeps (48 MiB): beyond, every edit lights in full.
const MAX_FACTORS: usize = 4 << 20;

/// Where a re-shade's factors come from and go.
enum FactorSource {
    Unused,
    Record(Vec<Factors>),
    Relight(Arc<LightFactors>),
}

/// Renders `scene` into a `width × height` pixmap (each 1 to [`MAX_SIZE`]), following its
/// compiled plan.
pub fn render(scene: &Scene, width: u32, height: u32) -> Result<Render, Error> {
    render_with(scene, width, height, Plan::compile(scene), true)
}

/// [`render`] with the per-pixel lighting in f64, [`Precision::Reference`]: what the f32
/// lanes are measured against, and what the all-stages path must match bit for bit.
pub fn render_reference(scene: &Scene, width: u32, height: u32) -> Result<Render, Error> {
    let plan = Plan::compile(scene).with_precision(Precision::Reference);
    render_with(scene, width, height, plan, true)
}

/// [`render`] with every band on the calling thread and the given per-pixel `precision`: the
/// same pixels, without handing bands to other threads. On a busy machine each hand-off waits
/// for the scheduler (milliseconds, far more than a small frame), so the Cost of accuracy
/// lesson times this to compare the shading methods themselves.
pub fn render_on_this_thread(
    scene: &Scene,
    width: u32,
    height: u32,
    precision: Precision,
) -> Result<Render, Error> {
    let plan = Plan::compile(scene).with_precision(precision);
    render_with(scene, width, height, plan, false)
}

/// The same picture with nothing skipped that the picture does not rule out (see
/// [`Plan::all_stages`]): bit-identical to [`render`], and slower.
pub fn render_all_stages(scene: &Scene, width: u32, height: u32) -> Result<Render, Error> {
    render_with(scene, width, height, Plan::all_stages(scene), true)
}

/// `scene` after `last`: re-shaded from `last`'s visibility buffer when [`redo`] says only
/// the lighting changed and the size is the same, rendered in full otherwise. Either way the
/// pixels are [`render`]'s.
pub fn rerender(last: &Render, scene: &Scene, width: u32, height: u32) -> Result<Render, Error> {
    let mut task = Rendering::new(scene.clone(), width, height).reusing(last);
    loop {
        if let Step::Done(result) = task.step() {
            return result;
        }
    }
}

fn render_with(
    scene: &Scene,
    width: u32,
    height: u32,
    plan: Plan,
    parallel: bool,
) -> Result<Render, Error> {
    let render = || {
        let start = Instant::now();
        let meshes = MeshCache::default();
        let mut bands = Bands::full(scene, width, height, plan, &meshes, None, parallel)?;
        bands.rows(height as usize);
        Ok(bands.finish(start.elapsed()))
    };
    if parallel {
        on_render_threads(render)
    } else {
        render()
    }
}

/// [`render`] as a [`Task`]: the first step compiles the plan and prepares the triangles (or,
/// re-using an earlier frame, only the lighting), the next ones render bands of rows. Natively
/// one step renders every row, in parallel bands as [`render`] does; in a browser tab (one
/// thread) a step renders rows, a few at a time, for about 4 ms. The pixels never depend on the bands (each row is rendered on its own), and
/// [`Render::elapsed`] is the time spent in the steps.
pub struct Rendering {
    /// What to render, until the first step.
    request: Option<Request>,
    bands: Option<Bands>,
    /// Rows per step: `None` renders rows until the step has taken [`STEP_TARGET`].
    fixed_rows: Option<usize>,
    elapsed: Duration,
}

struct Request {
    scene: Scene,
    width: u32,
    height: u32,
    meshes: MeshCache,
    /// An earlier frame's visibility to re-shade from.
    reuse: Option<Arc<Visibility>>,
    /// A finished render whose buffers this one may fill again.
    spare: Option<Render>,
    precision: Precision,
    /// The earlier frame's light factors, when re-shading from it.
    factors: Option<Arc<LightFactors>>,
}

/// The buffers of a render: the pixmap, the overflow flags, and the visibility buffer's runs
/// and depth-tested scan. A frame fills every element of each, so a finished render's buffers
/// of the same size are reused as they are: fresh ones cost a page fault and a cleared page
/// every 4 KiB, about a quarter of a flat frame.
struct Buffers {
    pixmap: Pixmap,
    overflow: Vec<bool>,
    runs: Vec<Vec<Run>>,
    seen: Vec<u32>,
    depth: Vec<f32>,
}

impl Buffers {
    /// `spare`'s buffers when it is `width × height`, new ones otherwise; the visibility
    /// buffer only when no other render shares it and this frame rasterizes (`scan`: whether
    /// its scan is depth-tested, which needs a triangle and a depth per pixel).
    fn new(
        width: u32,
        height: u32,
        spare: Option<Render>,
        scan: Option<bool>,
    ) -> Result<Buffers, Error> {
        let pixels = (width as usize) * (height as usize);
        let spare = spare.filter(|r| r.pixmap.width() == width && r.pixmap.height() == height);
        let (pixmap, overflow, visibility) = match spare {
            Some(r) => (
                Some(r.pixmap),
                Some(r.overflow),
                Arc::try_unwrap(r.visibility).ok(),
            ),
            None => (None, None, None),
        };
        let pixmap = match pixmap {
            Some(p) => p,
            None => {
                let refused = || Error::Input(format!("cannot make a {width}×{height} pixmap"));
                let size = tiny_skia::IntSize::from_wh(width, height).ok_or_else(refused)?;
                let data = try_filled(0u8, 4 * pixels, "the picture")?;
                Pixmap::from_vec(data, size).ok_or_else(refused)?
            }
        };
        let (mut runs, seen, depth) = match visibility {
            Some(v) if scan.is_some() => (v.runs, v.seen, v.depth),
            _ => (Vec::new(), Vec::new(), Vec::new()),
        };
        // Each row's runs keep their room from the last frame.
        runs.resize_with(if scan.is_some() { height as usize } else { 0 }, Vec::new);
        let (seen, depth) = match scan {
            Some(true) if seen.len() == pixels && depth.len() == pixels => (seen, depth),
            Some(true) => (
                try_filled(0, pixels, "the visibility buffer")?,
                try_filled(f32::INFINITY, pixels, "the depth buffer")?,
            ),
            _ => (Vec::new(), Vec::new()),
        };
        Ok(Buffers {
            pixmap,
            overflow: match overflow.filter(|o| o.len() == pixels) {
                Some(o) => o,
                None => try_filled(false, pixels, "the overflow map")?,
            },
            runs,
            seen,
            depth,
        })
    }
}

/// How long a step of [`Rendering`] renders rows for in a browser tab.
const STEP_TARGET: Duration = Duration::from_millis(4);
/// Rows rendered between two looks at the clock: at most a millisecond or two even on a
/// 1024-pixel-wide Phong frame in a browser.
const ROWS_PER_CHECK: usize = 8;

impl Rendering {
    /// The render of `scene` at `width × height`, nothing done yet.
    pub fn new(scene: Scene, width: u32, height: u32) -> Rendering {
        let fixed_rows = if cfg!(target_arch = "wasm32") {
            None
        } else {
            Some(height as usize)
        };
        Rendering {
            request: Some(Request {
                scene,
                width,
                height,
                meshes: MeshCache::default(),
                reuse: None,
                spare: None,
                precision: Precision::default(),
                factors: None,
            }),
            bands: None,
            fixed_rows,
            elapsed: Duration::ZERO,
        }
    }

    /// The same render, `rows` rows (at least 1) per step.
    pub fn rows_per_step(mut self, rows: usize) -> Rendering {
        self.fixed_rows = Some(rows.max(1));
        self
    }

    /// The same render taking its meshes from `meshes` (and leaving the ones it builds there).
    pub fn with_meshes(mut self, meshes: &MeshCache) -> Rendering {
        if let Some(r) = &mut self.request {
            r.meshes = meshes.clone();
        }
        self
    }

    /// The same render filling `spare`'s buffers again (when it has this size and no other
    /// render shares its visibility buffer) instead of allocating new ones: pass the render
    /// this one replaces.
    pub fn recycling(mut self, spare: Render) -> Rendering {
        if let Some(r) = &mut self.request {
            r.spare = Some(spare);
        }
        self
    }

    /// The same render lighting its pixels with `precision` (by default
    /// [`Precision::Lanes`]).
    pub fn precision(mut self, precision: Precision) -> Rendering {
        if let Some(r) = &mut self.request {
            r.precision = precision;
        }
        self
    }

    /// The same render re-shaded from `last`'s visibility buffer when only the lighting
    /// changed since `last` ([`redo`]) and the size is the same.
    pub fn reusing(mut self, last: &Render) -> Rendering {
        if let Some(r) = &mut self.request
            && last.visibility.size() == (r.width, r.height)
            && redo(&last.scene, &r.scene) == Redo::Reshade
        {
            r.reuse = Some(Arc::clone(&last.visibility));
            r.factors = last.factors.clone();
        }
        self
    }
}

impl Task for Rendering {
    type Output = Result<Render, Error>;

    fn step(&mut self) -> Step<Result<Render, Error>> {
        on_render_threads(|| self.advance())
    }
}

impl Rendering {
    /// [`Task::step`], on whichever thread it is called.
    fn advance(&mut self) -> Step<Result<Render, Error>> {
        let start = Instant::now();
        if let Some(request) = self.request.take() {
            match Bands::new(request) {
                Ok(bands) => self.bands = Some(bands),
                Err(e) => return Step::Done(Err(e)),
            }
            self.elapsed += start.elapsed();
            return Step::Pending(0.0);
        }
        let Some(bands) = &mut self.bands else {
            // A finished task is not stepped again (see `Task`).
            return Step::Pending(1.0);
        };
        let done = match self.fixed_rows {
            Some(rows) => bands.rows(rows),
            // A few rows at a time until the step's time is up: a row's cost varies too much
            // (background above a sphere, then the sphere) to predict a band's from the last.
            None => loop {
                let done = bands.rows(ROWS_PER_CHECK);
                if done || start.elapsed() >= STEP_TARGET {
                    break done;
                }
            },
        };
        self.elapsed += start.elapsed();
        if done {
            match self.bands.take() {
                Some(bands) => Step::Done(Ok(bands.finish(self.elapsed))),
                None => Step::Pending(1.0),
            }
        } else {
            Step::Pending(bands.next_row as f32 / bands.height() as f32)
        }
    }
}

/// The visibility buffer of a render in progress.
enum Source {
    /// Being written by this render.
    Fresh(Box<Visibility>),
    /// An earlier render's, read only.
    Cached(Arc<Visibility>),
}

/// A render in progress: the geometry, the lighting and the rows done so far.
struct Bands {
    source: Source,
    lighting: Lighting,
    scene: Scene,
    plan: Plan,
    pixmap: Pixmap,
    overflow: Vec<bool>,
    counters: Counters,
    next_row: usize,
    /// Whether bands go to other threads (natively; a browser tab has one thread).
    parallel: bool,
    factors: FactorSource,
}

impl Bands {
    fn new(request: Request) -> Result<Bands, Error> {
        let Request {
            scene,
            width,
            height,
            meshes,
            reuse,
            spare,
            precision,
            factors,
        } = request;
        let plan = Plan::compile(&scene).with_precision(precision);
        match reuse {
            Some(visibility) => Bands::reshade(scene, plan, visibility, spare, factors),
            None => Bands::full(&scene, width, height, plan, &meshes, spare, true),
        }
    }

    fn full(
        scene: &Scene,
        width: u32,
        height: u32,
        plan: Plan,
        meshes: &MeshCache,
        spare: Option<Render>,
        parallel: bool,
    ) -> Result<Bands, Error> {
        let geometry = Geometry::new(scene, width, height, &plan, meshes)?;
        let lighting = Lighting::new(scene, &geometry, &plan)?;
        let plan = lighting.honest(plan);
        let mut counters = geometry.counters;
        counters.add(&lighting.counters);
        let buffers = Buffers::new(width, height, spare, Some(geometry.depth_test))?;
        let visibility = Visibility {
            geometry,
            runs: buffers.runs,
            seen: buffers.seen,
            depth: buffers.depth,
        };
        Ok(Bands {
            source: Source::Fresh(Box::new(visibility)),
            lighting,
            scene: scene.clone(),
            plan,
            pixmap: buffers.pixmap,
            overflow: buffers.overflow,
            counters,
            next_row: 0,
            parallel,
            factors: FactorSource::Unused,
        })
    }

    fn reshade(
        scene: Scene,
        plan: Plan,
        visibility: Arc<Visibility>,
        spare: Option<Render>,
        last: Option<Arc<LightFactors>>,
    ) -> Result<Bands, Error> {
        let lighting = Lighting::new(&scene, &visibility.geometry, &plan)?;
        let plan = lighting.honest(plan);
        let counters = lighting.counters;
        let (width, height) = visibility.size();
        let count = width as usize * height as usize * lighting.factor_count;
        // The replaced frame's factors, when nothing else holds them: filled again, not made.
        let mut spare = spare;
        let recycled = spare
            .as_mut()
            .and_then(|r| r.factors.take())
            .and_then(|f| Arc::try_unwrap(f).ok())
            .map(|f| f.factors)
            .filter(|f| f.len() == count);
        let buffers = Buffers::new(width, height, spare, None)?;
        let factors = match last {
            _ if !lighting.in_lanes() || count == 0 || count > MAX_FACTORS => FactorSource::Unused,
            Some(last) if last.factors.len() == count && lighting.same_factors(&last.lanes) => {
                FactorSource::Relight(last)
            }
            // Every covered pixel's factors are written before they are read.
            _ => FactorSource::Record(recycled.unwrap_or_else(|| vec![Factors::default(); count])),
        };
        Ok(Bands {
            source: Source::Cached(visibility),
            lighting,
            scene,
            plan,
            pixmap: buffers.pixmap,
            overflow: buffers.overflow,
            counters,
            next_row: 0,
            parallel: true,
            factors,
        })
    }

    fn height(&self) -> usize {
        self.pixmap.height() as usize
    }

    /// Renders up to `rows` more rows; true when every row is done.
    fn rows(&mut self, rows: usize) -> bool {
        let (w, h) = (self.pixmap.width() as usize, self.height());
        let (y0, y1) = (self.next_row, (self.next_row + rows).min(h));
        let rgba = &mut self.pixmap.data_mut()[y0 * w * 4..y1 * w * 4];
        let overflow = &mut self.overflow[y0 * w..y1 * w];
        let range = y0 * w..y1 * w;
        let counters = match &mut self.source {
            Source::Fresh(v) => {
                let Visibility {
                    geometry,
                    runs,
                    seen,
                    depth,
                } = &mut **v;
                let seen = Seen::Fresh(
                    &mut runs[y0..y1],
                    seen.get_mut(range.clone()).unwrap_or_default(),
                    depth.get_mut(range).unwrap_or_default(),
                );
                run_bands(
                    geometry,
                    &self.lighting,
                    y0,
                    rgba,
                    overflow,
                    seen,
                    self.parallel,
                )
            }
            Source::Cached(v) => {
                let relit = Relit::of(&mut self.factors, w * self.lighting.factor_count, y0, y1);
                let seen = Seen::Cached(&v.runs[y0..y1], relit);
                run_bands(
                    &v.geometry,
                    &self.lighting,
                    y0,
                    rgba,
                    overflow,
                    seen,
                    self.parallel,
                )
            }
        };
        self.counters.add(&counters);
        self.next_row = y1;
        y1 == h
    }

    fn finish(self, elapsed: Duration) -> Render {
        let (visibility, reshaded) = match self.source {
            Source::Fresh(v) => (Arc::new(*v), false),
            Source::Cached(v) => (v, true),
        };
        let factors = match self.factors {
            FactorSource::Unused => None,
            FactorSource::Record(factors) => Some(Arc::new(LightFactors {
                lanes: self.lighting.lanes.clone(),
                factors,
            })),
            FactorSource::Relight(last) => Some(last),
        };
        Render {
            pixmap: self.pixmap,
            scene: self.scene,
            plan: self.plan,
            counters: self.counters,
            reshaded,
            overflow: self.overflow,
            visibility,
            factors,
            elapsed,
        }
    }
}

/// Threads and rows per band for `height` rows.
#[cfg(not(target_arch = "wasm32"))]
fn band_rows(height: usize) -> (usize, usize) {
    let threads = rayon::current_num_threads().clamp(1, 8);
    // Eight bands a thread, so that the threads' shares even out as they take them.
    let band = height.div_ceil(threads * 8).max(8);
    (threads, band)
}

/// One band: rasterized first in a full render, then shaded.
fn band(
    geometry: &Geometry,
    lighting: &Lighting,
    y0: usize,
    rgba: &mut [u8],
    overflow: &mut [bool],
    seen: Seen,
    c: &mut Counters,
) {
    let (runs, relit): (&[Vec<Run>], Relit) = match seen {
        Seen::Fresh(runs, seen, depth) => {
            geometry.rasterize(y0, runs, (seen, depth), c);
            (runs, Relit::Unused)
        }
        Seen::Cached(runs, relit) => (runs, relit),
    };
    lighting.shade(geometry, y0, runs, relit, rgba, overflow, c);
}

/// Renders rows `y0..` (as many as `overflow` holds) into `rgba` and `overflow`, in parallel
/// bands or all on this thread (the same bands either way, so the same pixels).
#[cfg(not(target_arch = "wasm32"))]
fn run_bands(
    geometry: &Geometry,
    lighting: &Lighting,
    y0: usize,
    rgba: &mut [u8],
    overflow: &mut [bool],
    seen: Seen,
    parallel: bool,
) -> Counters {
    let w = geometry.width as usize;
    let (threads, band_height) = band_rows(overflow.len() / w);
    let threads = if parallel { threads } else { 1 };
    let n = band_height * w;
    let seen_bands: Vec<Seen> = match seen {
        Seen::Fresh(runs, seen, depth) => {
            // Without a depth test there is no per-pixel scratch: every band gets none.
            let (mut seen, mut depth) = (seen.chunks_mut(n), depth.chunks_mut(n));
            runs.chunks_mut(band_height)
                .map(|r| {
                    let scratch = (seen.next(), depth.next());
                    Seen::Fresh(
                        r,
                        scratch.0.unwrap_or_default(),
                        scratch.1.unwrap_or_default(),
                    )
                })
                .collect()
        }
        Seen::Cached(runs, relit) => {
            let count = runs.len().div_ceil(band_height);
            runs.chunks(band_height)
                .zip(relit.bands(n * lighting.factor_count, count))
                .map(|(r, f)| Seen::Cached(r, f))
                .collect()
        }
    };
    let bands: Vec<Band> = rgba
        .chunks_mut(n * 4)
        .zip(overflow.chunks_mut(n))
        .zip(seen_bands)
        .enumerate()
        .map(|(i, ((px, ov), seen))| (y0 + i * band_height, px, ov, seen))
        .collect();
    // Each thread takes the next band when it finishes one: a core that other programs slow
    // down does fewer bands instead of holding the frame back.
    let queue = std::sync::Mutex::new(bands.into_iter());
    let work = || {
        let mut c = Counters::default();
        // The lock is held only to take a band, so a band that panics leaves the queue to the
        // other threads.
        while let Some((y0, px, ov, seen)) = queue.lock().ok().and_then(|mut q| q.next()) {
            band(geometry, lighting, y0, px, ov, seen, &mut c);
        }
        c
    };
    if threads == 1 {
        return work();
    }
    // A band panicking would be a bug in this module: it is the caller's panic too.
    let shares = std::sync::Mutex::new(Counters::default());
    rayon::scope(|scope| {
        for _ in 1..threads {
            scope.spawn(|_| {
                let c = work();
                if let Ok(mut total) = shares.lock() {
                    total.add(&c);
                }
            });
        }
        let c = work();
        if let Ok(mut total) = shares.lock() {
            total.add(&c);
        }
    });
    shares.into_inner().unwrap_or_default()
}

/// In a browser tab there are no threads: the rows are one band.
#[cfg(target_arch = "wasm32")]
fn run_bands(
    geometry: &Geometry,
    lighting: &Lighting,
    y0: usize,
    rgba: &mut [u8],
    overflow: &mut [bool],
    seen: Seen,
    _parallel: bool,
) -> Counters {
    let mut total = Counters::default();
    if !overflow.is_empty() {
        band(geometry, lighting, y0, rgba, overflow, seen, &mut total);
    }
    total
}

fn sane_max(c: DVec3) -> f64 {
    let m = c.max_element();
    if m.is_nan() { 0.0 } else { m }
}

/// The clustered-dot thresholds of the Halftoning lesson for an `n × n` cell (row-major): a
/// pixel is white where its intensity reaches its cell's threshold, so ties take the lighter
/// level, exactly as [`crate::light::halftone::halftone`] draws `Method::ClusteredDot`.
fn clustered_dot_thresholds(n: u32) -> Result<Vec<f32>, Error> {
    let top = n * n;
    Ok(clustered_order(n)?
        .iter()
        .map(|&rank| level_boundary(n, top - rank - 1))
        .collect())
}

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
    let w = if geometry.depth_test {
        width as usize
    } else {
        0
    };
    let (mut seen, mut depth) = (vec![0; w], vec![f32::INFINITY; w]);
    let mut runs = [Vec::new()];
    geometry.rasterize(
        pixel.y as usize,
        &mut runs,
        (&mut seen, &mut depth),
        &mut Counters::default(),
    );
    let index = shown(&runs[0], pixel.x as usize)?;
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
    let clip_from_view = clip_from_view(&scene.camera, width, height);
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
    let view = view_from_world(&scene.camera);
    let clip = clip_from_view(&scene.camera, width, height);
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
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;
    use crate::colour::rgb::srgb8_from_linear;
    use crate::scene::preset;

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(12))]
        #[test]
        fn a_render_in_bands_of_any_height_is_the_same_render(
            rows in 1usize..40,
            which in 0usize..3,
            width in 1u32..60,
            height in 1u32..50,
        ) {
            let name = ["phong_sphere", "gouraud_misses", "mach_bands"][which];
            let Some(scene) = preset(name) else {
                return Err(proptest::test_runner::TestCaseError::fail(format!("no preset {name}")));
            };
            let whole = render(&scene, width, height).unwrap();
            let mut task = Rendering::new(scene, width, height).rows_per_step(rows);
            let mut steps = 0;
            let banded = crate::work::run(&mut task, |_| {
                steps += 1;
                true
            });
            let banded = banded.unwrap().unwrap();
            proptest::prop_assert_eq!(banded.pixmap.data(), whole.pixmap.data());
            proptest::prop_assert_eq!(&banded.overflow, &whole.overflow);
            proptest::prop_assert_eq!(banded.counters, whole.counters);
            proptest::prop_assert_eq!(steps, (height as usize).div_ceil(rows));
        }
    }

    proptest::proptest! {
        #[test]
        fn runs_are_the_row_s_groups_of_one_triangle(
            row in proptest::collection::vec((0u32..3, 1usize..20), 0..12),
        ) {
            let seen: Vec<u32> = row.iter().flat_map(|&(id, n)| std::iter::repeat_n(id, n)).collect();
            // One pixel at a time: a run ends where the value changes.
            let mut naive = Vec::new();
            for (x, &id) in seen.iter().enumerate() {
                match naive.last_mut() {
                    Some((_, to, last)) if *last == id && *to == x => *to = x + 1,
                    _ => naive.push((x, x + 1, id)),
                }
            }
            let naive: Vec<_> = naive
                .into_iter()
                .filter(|&(_, _, id)| id > 0)
                .map(|(from, to, id)| (from, to, id as usize - 1))
                .collect();
            proptest::prop_assert_eq!(runs_of(&seen).collect::<Vec<_>>(), naive);
        }
    }

    #[test]
    fn preparing_and_lighting_in_halves_is_doing_it_in_one_go() {
        let mut scene = preset("phong_sphere").unwrap();
        scene.objects.truncate(1);
        scene.objects[0].shape = crate::scene::Shape::Sphere {
            stacks: 50,
            slices: 100,
        };
        scene.shading = Shading::Flat;
        let plan = Plan::compile(&scene);
        let geometry = Geometry::new(&scene, 200, 160, &plan, &MeshCache::default()).unwrap();
        let lighting = Lighting::new(&scene, &geometry, &plan).unwrap();
        // Enough triangles that the halves ran on two threads.
        let total = 2 * 50 * 100;
        assert!(total >= PARALLEL_ITEMS && geometry.prepared.len() >= PARALLEL_ITEMS);
        let clip_from_view = clip_from_view(&scene.camera, 200, 160);
        let vertices = geometry.vertices(&clip_from_view).unwrap();
        let (one_go, _) = geometry
            .prepare_range(&vertices, 0, total, scene.cull_back_faces)
            .unwrap();
        let key = |p: &Prepared| {
            (
                p.object,
                p.triangle,
                p.whole,
                p.setup.rows(),
                p.planes.is_some(),
            )
        };
        assert_eq!(
            geometry.prepared.iter().map(key).collect::<Vec<_>>(),
            one_go.iter().map(key).collect::<Vec<_>>()
        );
        let (flat, _, _) = lighting.light_faces(&geometry, &one_go);
        assert_eq!(lighting.flat, flat);
    }

    #[test]
    fn a_batch_takes_neighbouring_pixels_of_one_object_up_to_its_lanes() {
        let mut points = Points::default();
        for i in 0..LANES {
            points.p[0][i] = i as f32;
            points.n[2][i] = -(i as f32);
        }
        let mut batch = Batch::default();
        assert!(
            !batch.continues(0, 0),
            "an empty batch is started, not continued"
        );
        batch.start(1, 10);
        assert_eq!(batch.take(&points, 2, 5), 3);
        assert!(batch.continues(1, 13));
        assert!(!batch.continues(1, 14) && !batch.continues(0, 13));
        // Only the room left: five more of the eight lanes.
        assert_eq!(batch.take(&points, 0, LANES), LANES - 3);
        assert_eq!(batch.count, LANES);
        assert_eq!(&batch.points.p[0][..4], &[2.0, 3.0, 4.0, 0.0]);
        assert_eq!(batch.points.n[2][LANES - 1], -((LANES - 4) as f32));
    }

    #[test]
    fn a_refused_scene_ends_the_task_with_its_message() {
        let mut scene = preset("phong_sphere").unwrap();
        scene.gamma = -1.0;
        let mut task = Rendering::new(scene.clone(), 8, 8);
        let outcome = crate::work::run(&mut task, |_| true).unwrap();
        assert_eq!(
            outcome.map(|_| ()).unwrap_err().to_string(),
            render(&scene, 8, 8).map(|_| ()).unwrap_err().to_string()
        );
    }

    #[test]
    fn bilevel_output_is_the_halftone_lessons_clustered_dot() {
        use crate::light::halftone::{GreyImage, Method, N_RANGE, halftone};
        let (w, h) = (24u32, 16u32);
        for n in N_RANGE {
            let levels = (0..=n * n).map(|j| f64::from(level_boundary(n, j)));
            for grey in levels.chain([0.0, 0.37, 1.0]) {
                let scene = Scene {
                    objects: Vec::new(),
                    background: [grey, grey, grey],
                    output: Output::Bilevel { n },
                    ..preset("phong_sphere").unwrap()
                };
                let picture = render(&scene, w, h).unwrap();
                let i = luminance(DVec3::splat(grey)) as f32;
                let image = GreyImage {
                    width: w,
                    height: h,
                    pixels: vec![i; (w * h) as usize],
                };
                let expected = halftone(&image, Method::ClusteredDot, n, &mut |_| true)
                    .unwrap()
                    .unwrap();
                let ink: Vec<bool> = picture
                    .pixmap
                    .pixels()
                    .iter()
                    .map(|p| p.red() == 0)
                    .collect();
                assert_eq!(ink, expected.ink, "n = {n}, grey {grey}");
            }
        }
    }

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
