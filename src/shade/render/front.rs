//! The front end: each object's mesh into eye space, its vertices through the projection,
//! and every triangle clipped, culled and set up for scanning, in draw order.
//!
//! Every fragment carries `β`, its barycentric coordinates in the *original* mesh triangle
//! (clipping interpolates them in clip space, the scan perspective-correctly), and every
//! attribute is `Σ β_k · a_k` from the three mesh vertices. So clipping never needs to know
//! what is interpolated, and the all-stages path (which relights the vertices at every pixel)
//! does the same arithmetic as the fast path and gets the same bits.
//!
//! Preparation divides each mesh vertex by `w` once, skips the clipper for triangles inside
//! the clip volume and culls a back face as soon as its winding is known; with
//! [`PARALLEL_ITEMS`] triangles or more it runs in two halves, joined in draw order. The
//! barycentrics are not stored: [`TriangleSetup::fragment_at`] evaluates the integer edge
//! functions at a pixel, which is exactly what the scan's stepping reaches, so they come back
//! bit for bit. [`Strips`], built once a frame, lists each strip of 16 rows' triangles, so a
//! band of rows never looks at the rest.

use std::sync::Arc;

use glam::{DMat3, DMat4, DVec3, IVec2};

use super::MAX_SIZE;
use super::bands::{both, halves};
use super::counters::Counters;
use crate::budget::try_vec;
use crate::error::Error;
use crate::raster::triangle::{
    ClipVertex, Cull, ScreenVertex, TriangleSetup, clip_polygon, inside_clip_volume,
};
use crate::scene::{Scene, Shading};
use crate::shade::lanes::LANES;
use crate::shade::mesh::{Mesh, MeshCache};
use crate::shade::plan::{Plan, Stage};
use crate::shade::planes::{self, Planes};

/// One object in eye space: what a lighting-only edit leaves as it is.
pub(in crate::shade) struct ObjectGeometry {
    pub(in crate::shade) mesh: Arc<Mesh>,
    pub(in crate::shade) p_eye: Vec<DVec3>,
    pub(in crate::shade) n_eye: Vec<DVec3>,
    /// The transform mirrors (negative determinant): face normals from the winding flip, and
    /// so does the back-face test.
    pub(super) mirrored: bool,
}

impl ObjectGeometry {
    /// The eye-space point and the interpolated (not yet unit) normal at barycentrics `beta`
    /// of triangle `tri`: one expression for the lanes, the reference and the probe, so all
    /// three get the same bits.
    #[inline]
    pub(in crate::shade) fn at(&self, [i, j, k]: [u32; 3], beta: &[f64; 3]) -> (DVec3, DVec3) {
        let mix = |v: &[DVec3]| {
            v[i as usize] * beta[0] + v[j as usize] * beta[1] + v[k as usize] * beta[2]
        };
        (mix(&self.p_eye), mix(&self.n_eye))
    }

    pub(in crate::shade) fn face(&self, t: [u32; 3]) -> (DVec3, DVec3) {
        let [a, b, c] = t.map(|i| self.p_eye[i as usize]);
        let n = (b - a).cross(c - a).normalize_or_zero();
        let n = if self.mirrored { -n } else { n };
        ((a + b + c) / 3.0, n)
    }
}

/// An object's vertices through the projection: in clip space, and on the screen where no
/// clipping can touch them.
pub(super) struct ObjectVertices {
    pub(super) clip: Vec<ClipVertex<3>>,
    pub(super) screen: Vec<Option<ScreenVertex<3>>>,
}

/// The prepared triangles in draw order, kept as the two halves [`Geometry::prepare`] made
/// them and joined by index: copying the second half after the first took a twentieth of a
/// 512² frame, on one thread.
#[derive(Default)]
pub(in crate::shade) struct PreparedList {
    pub(super) first: Vec<Prepared>,
    pub(super) second: Vec<Prepared>,
}

impl PreparedList {
    pub(super) fn len(&self) -> usize {
        self.first.len() + self.second.len()
    }

    pub(in crate::shade) fn get(&self, index: usize) -> Option<&Prepared> {
        match index.checked_sub(self.first.len()) {
            None => self.first.get(index),
            Some(i) => self.second.get(i),
        }
    }

    pub(super) fn iter(&self) -> impl Iterator<Item = &Prepared> {
        self.first.iter().chain(&self.second)
    }

    /// `work(0, first half)` and `work(its length, second half)`, as [`both`].
    pub(super) fn in_halves<T: Send>(
        &self,
        work: impl Fn(usize, &[Prepared]) -> T + Sync,
    ) -> (T, T) {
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
pub(in crate::shade) struct Prepared {
    pub(super) setup: TriangleSetup<3>,
    pub(in crate::shade) object: usize,
    pub(in crate::shade) triangle: usize,
    /// The clip left the triangle whole: its varyings are the identity, so the interpolated
    /// barycentrics are the weights themselves (`w·1 + 0 + 0 = w` exactly), in the setup's
    /// order.
    pub(super) whole: bool,
    /// The planes of its perspective-correct barycentrics in f32, for the fast path; `None`
    /// for a sliver too steep for f32, which takes [`Prepared::beta`] instead.
    pub(super) planes: Option<Planes<3>>,
}

impl Prepared {
    /// The perspective-correct barycentrics of the triangle's own vertices at `pixel`, as
    /// [`TriangleSetup::interpolate`] gives them, bit for bit.
    #[inline]
    pub(in crate::shade) fn beta(&self, pixel: IVec2) -> [f64; 3] {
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
    pub(super) fn weights(&self, x: usize, y: usize) -> [[f32; LANES]; 3] {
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
pub(in crate::shade) struct Geometry {
    pub(in crate::shade) objects: Vec<ObjectGeometry>,
    pub(in crate::shade) prepared: PreparedList,
    pub(super) strips: Strips,
    pub(in crate::shade) width: u32,
    pub(in crate::shade) height: u32,
    pub(in crate::shade) depth_test: bool,
    /// Whether each row's runs are kept left to right (for Phong shading, see `rasterize`).
    pub(super) sort_runs: bool,
    /// The vertices transformed and triangles clipped, culled and set up.
    pub(super) counters: Counters,
}

/// Rows in a strip of [`Strips`].
pub(super) const STRIP: usize = 16;

/// The prepared triangles by strip of [`STRIP`] rows, in draw order within each: a band of
/// rows scans only the triangles that reach it, each over its strips' rows, instead of
/// looking at every triangle of the picture.
#[derive(Default)]
pub(super) struct Strips {
    /// Strip `k`'s triangles are `triangles[start[k]..start[k + 1]]`.
    pub(super) start: Vec<u32>,
    pub(super) triangles: Vec<u32>,
}

impl Strips {
    pub(super) fn new(prepared: &PreparedList, height: u32) -> Strips {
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
    pub(super) fn triangles(
        &self,
        r0: i32,
        r1: i32,
    ) -> impl Iterator<Item = (i32, i32, usize)> + '_ {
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

impl Geometry {
    pub(in crate::shade) fn new(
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
        let view = scene.camera.view_from_world();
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
            &scene.camera.clip_from_view(width, height),
            scene.cull_back_faces,
        )?;
        geometry.strips = Strips::new(&geometry.prepared, height);
        Ok(geometry)
    }

    /// Clips, sets up and culls every triangle: natively in two halves on two threads when
    /// there are many (the halves' lists joined in draw order, so the same list).
    pub(super) fn prepare(&mut self, clip_from_view: &DMat4, cull: bool) -> Result<(), Error> {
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
    pub(super) fn vertices(&self, clip_from_view: &DMat4) -> Result<Vec<ObjectVertices>, Error> {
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
    pub(super) fn prepare_range(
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
}
