//! Triangle meshes: the generated shapes of a scene (UV sphere, cube, torus, plane), Wavefront
//! OBJ import, and averaged vertex normals (notes §5.5, Gouraud shading step 1).
//!
//! Invariant: `positions` and `normals` have the same length, every index of `triangles` is
//! below it, triangles are wound counter-clockwise seen from the side their normals point to
//! (OpenGL's front face), and every normal is unit length or, for a vertex with no defined
//! normal, a documented fallback — never NaN.
//!
//! The averaged normal of a vertex is `Σ (b − a) × (c − a)` over its triangles, normalized: the
//! cross product's length is twice the triangle's area, so large faces weigh more and slivers,
//! whose own normals are the least reliable, weigh almost nothing.

use std::collections::HashMap;
use std::f64::consts::{PI, TAU};
use std::sync::{Arc, Mutex};
use std::time::SystemTime;

use glam::DVec3;

use crate::error::Error;
use crate::shape::{Normals, Shape};

/// The meshes built into rasterlab, usable as `Obj(asset: "name")`: (name, OBJ text).
pub const BUILT_IN_ASSETS: [(&str, &str); 3] = [
    ("teapot", include_str!("../../assets/meshes/teapot.obj")),
    ("slivers", include_str!("../../assets/meshes/slivers.obj")),
    (
        "cancelling",
        include_str!("../../assets/meshes/cancelling.obj"),
    ),
];

/// The triangles of the built-in mesh `name`, or `None` if no built-in mesh has that name;
/// each is parsed once, the first time it is asked for.
pub fn built_in_triangles(name: &str) -> Option<u64> {
    static COUNTS: std::sync::OnceLock<Vec<u64>> = std::sync::OnceLock::new();
    let counts = COUNTS.get_or_init(|| {
        BUILT_IN_ASSETS
            .iter()
            .map(|(_, text)| Mesh::from_obj(text).map_or(0, |m| m.triangles.len() as u64))
            .collect()
    });
    let i = BUILT_IN_ASSETS.iter().position(|(n, _)| *n == name)?;
    counts.get(i).copied()
}

/// An indexed triangle mesh with one normal per vertex.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Vertex positions, object space.
    pub positions: Vec<DVec3>,
    /// Unit vertex normals, object space, one per position.
    pub normals: Vec<DVec3>,
    /// Counter-clockwise triangles as indices into `positions`.
    pub triangles: Vec<[u32; 3]>,
}

impl Mesh {
    /// The mesh of a scene shape with the chosen normals; OBJ assets are built-in names or
    /// file paths.
    pub fn for_shape(shape: &Shape, normals: Normals) -> Result<Mesh, Error> {
        let mut mesh = match shape {
            Shape::Sphere { stacks, slices } => Mesh::sphere(*stacks, *slices),
            Shape::Cube => Mesh::cube(),
            Shape::Torus {
                major,
                minor,
                rings,
                sides,
            } => Mesh::torus(*major, *minor, *rings, *sides),
            Shape::Plane => Mesh::plane(),
            Shape::Obj { asset } => match BUILT_IN_ASSETS.iter().find(|(n, _)| n == asset) {
                Some((_, text)) => Mesh::from_obj(text)?,
                None => {
                    let path = std::path::Path::new(asset);
                    let text = crate::input::read_text(path)?;
                    Mesh::from_obj(&text).map_err(|e| Error::file(path, e))?
                }
            },
        };
        if normals == Normals::Averaged {
            mesh.normals = averaged_normals(&mesh);
        }
        Ok(mesh)
    }

    /// A UV sphere of radius 1: `stacks` (≥ 2) bands from the pole at +y to the pole at −y,
    /// `slices` (≥ 3) around; `2·slices·(stacks − 1)` triangles (none degenerate at the poles)
    /// and the analytic normals `N = P`.
    pub fn sphere(stacks: u32, slices: u32) -> Mesh {
        let (stacks, slices) = (stacks.max(2), slices.max(3));
        let mut mesh = Mesh::default();
        for i in 0..=stacks {
            let theta = PI * f64::from(i) / f64::from(stacks);
            for j in 0..=slices {
                let phi = TAU * f64::from(j) / f64::from(slices);
                let p = DVec3::new(
                    theta.sin() * phi.sin(),
                    theta.cos(),
                    theta.sin() * phi.cos(),
                );
                mesh.positions.push(p);
                mesh.normals.push(p.normalize_or(DVec3::Y));
            }
        }
        let row = slices + 1;
        for i in 0..stacks {
            for j in 0..slices {
                let a = i * row + j;
                let (b, c, d) = (a + row, a + row + 1, a + 1);
                if i != stacks - 1 {
                    mesh.triangles.push([a, b, c]);
                }
                if i != 0 {
                    mesh.triangles.push([a, c, d]);
                }
            }
        }
        mesh
    }

    /// The cube [−1, 1]³: four vertices and two triangles per face, flat normals.
    pub fn cube() -> Mesh {
        let mut mesh = Mesh::default();
        for n in [
            DVec3::X,
            DVec3::NEG_X,
            DVec3::Y,
            DVec3::NEG_Y,
            DVec3::Z,
            DVec3::NEG_Z,
        ] {
            // u × v = n makes the corners below run counter-clockwise seen from outside.
            let u = n.any_orthonormal_vector();
            let v = n.cross(u);
            square(&mut mesh, n, u, v);
        }
        mesh
    }

    /// The square [−1, 1]² in the xz plane facing +y: two triangles.
    pub fn plane() -> Mesh {
        let mut mesh = Mesh::default();
        square(&mut mesh, DVec3::ZERO, DVec3::X, DVec3::NEG_Z);
        mesh.normals.iter_mut().for_each(|n| *n = DVec3::Y);
        mesh
    }

    /// A torus around the y axis (tube centre `major` from the axis, tube radius `minor`),
    /// `rings` (≥ 3) segments around the axis and `sides` (≥ 3) around the tube; analytic
    /// normals.
    pub fn torus(major: f64, minor: f64, rings: u32, sides: u32) -> Mesh {
        let (rings, sides) = (rings.max(3), sides.max(3));
        let mut mesh = Mesh::default();
        for i in 0..=rings {
            let u = TAU * f64::from(i) / f64::from(rings);
            for j in 0..=sides {
                let v = TAU * f64::from(j) / f64::from(sides);
                let n = DVec3::new(v.cos() * u.sin(), v.sin(), v.cos() * u.cos());
                let centre = DVec3::new(u.sin(), 0.0, u.cos()) * major;
                mesh.positions.push(centre + n * minor);
                mesh.normals.push(n);
            }
        }
        let row = sides + 1;
        for i in 0..rings {
            for j in 0..sides {
                let a = i * row + j;
                let (b, c, d) = (a + row, a + row + 1, a + 1);
                mesh.triangles.push([a, b, c]);
                mesh.triangles.push([a, c, d]);
            }
        }
        mesh
    }

    /// Parses a Wavefront OBJ: `v x y z [w]`, `vn x y z` and `f` with `v`, `v/vt`, `v//vn` or
    /// `v/vt/vn` references (1-based, or negative counting back from the latest); polygons
    /// are split into a fan of triangles. Other statements are ignored. When every face
    /// vertex names a normal those are used (normalized); otherwise all normals are averaged.
    /// Errors name the line.
    pub fn from_obj(text: &str) -> Result<Mesh, Error> {
        let mut positions: Vec<DVec3> = Vec::new();
        let mut file_normals: Vec<DVec3> = Vec::new();
        let mut corners: Vec<[(u32, Option<u32>); 3]> = Vec::new();
        for (number, line) in text.lines().enumerate() {
            let number = number + 1;
            let line = line.split('#').next().unwrap_or("");
            let mut words = line.split_whitespace();
            let Some(keyword) = words.next() else {
                continue;
            };
            let bad = |what: String| Error::Input(format!("OBJ line {number}: {what}"));
            match keyword {
                "v" | "vn" => {
                    let numbers: Vec<f64> = words
                        .map(|w| w.parse::<f64>().ok().filter(|x| x.is_finite()))
                        .collect::<Option<_>>()
                        .ok_or_else(|| bad(format!("'{}' has a malformed number", line.trim())))?;
                    if numbers.len() < 3 {
                        return Err(bad(format!("'{keyword}' needs three coordinates")));
                    }
                    let p = DVec3::new(numbers[0], numbers[1], numbers[2]);
                    if keyword == "v" {
                        let w = numbers.get(3).copied().unwrap_or(1.0);
                        if w == 0.0 {
                            return Err(bad("a vertex with w = 0 is at infinity".into()));
                        }
                        positions.push(p / w);
                    } else {
                        file_normals.push(p);
                    }
                }
                "f" => {
                    let refs: Vec<(u32, Option<u32>)> = words
                        .map(|w| parse_reference(w, positions.len(), file_normals.len()))
                        .collect::<Result<_, String>>()
                        .map_err(bad)?;
                    if refs.len() < 3 {
                        return Err(bad("a face needs at least three vertices".into()));
                    }
                    for k in 1..refs.len() - 1 {
                        corners.push([refs[0], refs[k], refs[k + 1]]);
                    }
                }
                _ => {}
            }
        }
        if corners.is_empty() {
            return Err(Error::Input("the OBJ has no faces (f lines)".into()));
        }
        let all_have_normals = corners.iter().flatten().all(|(_, n)| n.is_some());
        let mut mesh = Mesh::default();
        if all_have_normals {
            // A position with two normals (a crease) becomes two vertices.
            let mut index: HashMap<(u32, u32), u32> = HashMap::new();
            for tri in &corners {
                let mut out = [0u32; 3];
                for (slot, &(v, n)) in out.iter_mut().zip(tri) {
                    let n = n.unwrap_or(0);
                    *slot = *index.entry((v, n)).or_insert_with(|| {
                        mesh.positions.push(positions[v as usize]);
                        mesh.normals
                            .push(file_normals[n as usize].normalize_or_zero());
                        (mesh.positions.len() - 1) as u32
                    });
                }
                mesh.triangles.push(out);
            }
            // A zero `vn` has no direction: average there instead.
            let averaged = averaged_normals(&mesh);
            for (n, a) in mesh.normals.iter_mut().zip(averaged) {
                if *n == DVec3::ZERO {
                    *n = a;
                }
            }
        } else {
            mesh.positions = positions;
            mesh.triangles = corners.iter().map(|t| t.map(|(v, _)| v)).collect();
            mesh.normals = averaged_normals(&mesh);
        }
        Ok(mesh)
    }

    /// `(b − a) × (c − a)` of triangle `t`: its normal, with length twice its area (zero for a
    /// degenerate triangle).
    pub fn face_normal(&self, t: [u32; 3]) -> DVec3 {
        let [a, b, c] = t.map(|i| self.positions[i as usize]);
        (b - a).cross(c - a)
    }
}

/// Meshes built once per shape, tessellation and normals, shared by every frame and preview
/// that holds a clone of the cache: a slider drag re-uses the sphere it drew last frame, and an
/// OBJ file is read again only when its size or modification time changed.
#[derive(Clone, Debug, Default)]
pub struct MeshCache {
    entries: Arc<Mutex<Vec<CachedMesh>>>,
}

#[derive(Debug)]
struct CachedMesh {
    shape: Shape,
    normals: Normals,
    /// For an OBJ file: its length and modification time when it was read.
    stamp: Option<(u64, SystemTime)>,
    mesh: Arc<Mesh>,
}

/// Distinct meshes kept; the least recently used goes first.
const CACHED_MESHES: usize = 32;

/// The length and modification time of the file an OBJ shape names, `None` for a generated
/// shape, a built-in asset or a file whose metadata cannot be read.
fn file_stamp(shape: &Shape) -> Option<(u64, SystemTime)> {
    let Shape::Obj { asset } = shape else {
        return None;
    };
    if BUILT_IN_ASSETS.iter().any(|(n, _)| n == asset) {
        return None;
    }
    let meta = std::fs::metadata(asset).ok()?;
    Some((meta.len(), meta.modified().ok()?))
}

impl MeshCache {
    /// Whether `other` is a clone of this cache (the same meshes), not another cache: for the
    /// app's tests that a lesson's previews share theirs.
    #[cfg(all(test, feature = "gui"))]
    pub(crate) fn is_shared_with(&self, other: &MeshCache) -> bool {
        Arc::ptr_eq(&self.entries, &other.entries)
    }

    /// The mesh of `shape` with `normals` ([`Mesh::for_shape`]), built on first use.
    pub fn mesh(&self, shape: &Shape, normals: Normals) -> Result<Arc<Mesh>, Error> {
        let is_file = matches!(shape, Shape::Obj { asset } if !BUILT_IN_ASSETS.iter().any(|(n, _)| n == asset));
        let stamp = if is_file { file_stamp(shape) } else { None };
        // A poisoned lock only means another thread panicked while holding it; the entries
        // are whole meshes, never half-written, so they are still good.
        let mut entries = self.entries.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(k) = entries
            .iter()
            .position(|e| e.normals == normals && e.shape == *shape && e.stamp == stamp)
        {
            let entry = entries.remove(k);
            let mesh = Arc::clone(&entry.mesh);
            entries.push(entry);
            return Ok(mesh);
        }
        drop(entries);
        let mesh = Arc::new(Mesh::for_shape(shape, normals)?);
        if is_file && stamp.is_none() {
            return Ok(mesh);
        }
        let mut entries = self.entries.lock().unwrap_or_else(|e| e.into_inner());
        entries.retain(|e| !(e.normals == normals && e.shape == *shape));
        if entries.len() >= CACHED_MESHES {
            entries.remove(0);
        }
        entries.push(CachedMesh {
            shape: shape.clone(),
            normals,
            stamp,
            mesh: Arc::clone(&mesh),
        });
        Ok(mesh)
    }
}

/// Appends the square centre ± u ± v (with normal u × v) as two counter-clockwise triangles.
fn square(mesh: &mut Mesh, centre: DVec3, u: DVec3, v: DVec3) {
    let base = mesh.positions.len() as u32;
    let normal = u.cross(v).normalize_or(DVec3::Y);
    for (s, t) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
        mesh.positions.push(centre + u * s + v * t);
        mesh.normals.push(normal);
    }
    mesh.triangles.push([base, base + 1, base + 2]);
    mesh.triangles.push([base, base + 2, base + 3]);
}

/// One `f` reference `v`, `v/vt`, `v//vn` or `v/vt/vn` as 0-based (position, normal) indices.
fn parse_reference(
    word: &str,
    positions: usize,
    normals: usize,
) -> Result<(u32, Option<u32>), String> {
    let mut parts = word.split('/');
    let resolve = |text: &str, count: usize, what: &str| -> Result<u32, String> {
        let i: i64 = text
            .parse()
            .map_err(|_| format!("'{word}' is not a vertex reference"))?;
        let count = count as i64;
        let index = if i > 0 { i - 1 } else { count + i };
        if i == 0 || index < 0 || index >= count {
            return Err(format!(
                "'{word}' refers to {what} {i}, but only {count} are defined so far"
            ));
        }
        Ok(index as u32)
    };
    let v = resolve(parts.next().unwrap_or(""), positions, "vertex")?;
    let _texture = parts.next();
    let n = match parts.next() {
        Some(text) if !text.is_empty() => Some(resolve(text, normals, "normal")?),
        _ => None,
    };
    Ok((v, n))
}

/// Area-weighted averaged vertex normals (see the module docs). A vertex whose face normals
/// cancel (sum of zero length) takes the unit normal of its largest adjacent face (the first
/// such face on ties); a vertex with no face of non-zero area, or used by no triangle, gets
/// +z. No result is NaN.
pub fn averaged_normals(mesh: &Mesh) -> Vec<DVec3> {
    let n = mesh.positions.len();
    let mut sum = vec![DVec3::ZERO; n];
    let mut largest = vec![(0.0f64, DVec3::Z); n];
    for &t in &mesh.triangles {
        let face = mesh.face_normal(t);
        let area = face.length();
        if !area.is_finite() || area == 0.0 {
            continue;
        }
        for i in t {
            let i = i as usize;
            sum[i] += face;
            if area > largest[i].0 {
                largest[i] = (area, face / area);
            }
        }
    }
    sum.iter()
        .zip(&largest)
        .map(|(s, &(_, fallback))| {
            let length = s.length();
            // Relative to the largest face: sums that cancel to rounding noise are treated as
            // cancelled too, instead of pointing in a random direction.
            if length.is_finite() && length > 1e-12 * fallback.length().max(1.0) && length > 0.0 {
                *s / length
            } else {
                fallback
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_consistent(mesh: &Mesh) {
        assert_eq!(mesh.positions.len(), mesh.normals.len());
        for n in &mesh.normals {
            assert!((n.length() - 1.0).abs() < 1e-9, "normal {n}");
        }
        for &t in &mesh.triangles {
            assert!(t.iter().all(|&i| (i as usize) < mesh.positions.len()));
            let face = mesh.face_normal(t);
            let vertex_sum: DVec3 = t.iter().map(|&i| mesh.normals[i as usize]).sum();
            assert!(
                face.dot(vertex_sum) > 0.0,
                "triangle {t:?} is wound against its normals"
            );
        }
    }

    #[test]
    fn generated_shapes_face_outwards() {
        assert_consistent(&Mesh::sphere(8, 12));
        assert_consistent(&Mesh::sphere(2, 3));
        assert_consistent(&Mesh::cube());
        assert_consistent(&Mesh::torus(1.0, 0.3, 12, 8));
        assert_consistent(&Mesh::plane());
        for t in &Mesh::sphere(5, 7).triangles {
            assert!(
                Mesh::sphere(5, 7).face_normal(*t).length() > 0.0,
                "no degenerate pole triangle"
            );
        }
    }

    #[test]
    fn triangle_counts() {
        assert_eq!(Mesh::sphere(64, 48).triangles.len(), 6048);
        assert_eq!(Mesh::cube().triangles.len(), 12);
        assert_eq!(Mesh::torus(1.0, 0.25, 10, 6).triangles.len(), 120);
        assert_eq!(Mesh::plane().triangles.len(), 2);
    }

    #[test]
    fn sphere_normals_are_analytic_and_averaged_ones_close() {
        let mesh = Mesh::sphere(32, 32);
        for (p, n) in mesh.positions.iter().zip(&mesh.normals) {
            assert!((*p - *n).length() < 1e-12);
        }
        let averaged = averaged_normals(&mesh);
        let used: std::collections::HashSet<u32> =
            mesh.triangles.iter().flatten().copied().collect();
        for (i, (a, n)) in averaged.iter().zip(&mesh.normals).enumerate() {
            if used.contains(&(i as u32)) {
                assert!(a.dot(*n) > 0.98, "{a} vs {n}");
            }
        }
    }

    #[test]
    fn obj_reference_forms_and_polygons() {
        let text = "# square\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvn 0 0 2\n\
                    f 1//1 2//1 3//1 4//1\n";
        let mesh = Mesh::from_obj(text).unwrap();
        assert_eq!(mesh.triangles.len(), 2);
        assert_eq!(mesh.positions.len(), 4);
        assert!(mesh.normals.iter().all(|n| *n == DVec3::Z));
        let negative = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3/1 -2/1 -1/1\n";
        let mesh = Mesh::from_obj(negative).unwrap();
        assert_eq!(mesh.triangles, vec![[0, 1, 2]]);
        assert_eq!(mesh.normals[0], DVec3::Z, "no vn: averaged");
        let full = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\n";
        assert_eq!(Mesh::from_obj(full).unwrap().triangles.len(), 1);
    }

    #[test]
    fn obj_errors_name_the_line() {
        let cases = [
            ("v 0 0 0\nv 1 x 0\n", "line 2"),
            ("v 0 0 0\nv 1 0 0\n\nf 1 2 3\n", "line 4"),
            ("v 0 0 0\nf 1 1\n", "line 2"),
            ("v 0 0\n", "line 1"),
            ("v 0 0 0\nf 0 1 1\n", "line 2"),
            ("v 0 0 0\nv 1 0 0\nv 0 1 0\n", "no faces (f lines)"),
            ("", "no faces"),
        ];
        for (text, line) in cases {
            let err = Mesh::from_obj(text).unwrap_err().to_string();
            assert!(err.contains(line), "{text:?}: {err}");
        }
    }

    #[test]
    fn cancelling_normals_fall_back_to_the_largest_face() {
        let mesh = Mesh::for_shape(
            &Shape::Obj {
                asset: "cancelling".into(),
            },
            Normals::Mesh,
        )
        .unwrap();
        assert_eq!(mesh.normals[0], DVec3::Z, "first of two equal faces");
        assert_eq!(mesh.normals[3], DVec3::NEG_Z);
        assert!(mesh.normals.iter().all(|n| n.is_finite()));
    }

    #[test]
    fn zero_area_triangles_give_finite_normals() {
        let mesh = Mesh::for_shape(
            &Shape::Obj {
                asset: "slivers".into(),
            },
            Normals::Averaged,
        )
        .unwrap();
        assert!(
            mesh.normals
                .iter()
                .all(|n| n.is_finite() && (n.length() - 1.0).abs() < 1e-9)
        );
        let lonely = Mesh {
            positions: vec![DVec3::ZERO; 3],
            normals: vec![],
            triangles: vec![[0, 1, 2]],
        };
        assert_eq!(averaged_normals(&lonely), vec![DVec3::Z; 3]);
    }

    #[test]
    fn the_teapot_is_closed_enough_and_outward() {
        let mesh = Mesh::for_shape(
            &Shape::Obj {
                asset: "teapot".into(),
            },
            Normals::Mesh,
        )
        .unwrap();
        assert_eq!(mesh.triangles.len(), 4032);
        // Outward: the mesh's signed volume (divergence theorem) is positive.
        let volume: f64 = mesh
            .triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
                a.dot(b.cross(c)) / 6.0
            })
            .sum();
        assert!(volume > 10.0, "volume {volume}");
    }

    #[test]
    fn the_cache_builds_each_mesh_once_and_shares_it_between_clones() {
        let cache = MeshCache::default();
        let sphere = Shape::Sphere {
            stacks: 8,
            slices: 12,
        };
        let a = cache.mesh(&sphere, Normals::Mesh).unwrap();
        let b = cache.clone().mesh(&sphere, Normals::Mesh).unwrap();
        assert!(Arc::ptr_eq(&a, &b));
        let finer = Shape::Sphere {
            stacks: 9,
            slices: 12,
        };
        assert!(!Arc::ptr_eq(
            &a,
            &cache.mesh(&finer, Normals::Mesh).unwrap()
        ));
        let averaged = cache.mesh(&sphere, Normals::Averaged).unwrap();
        assert!(!Arc::ptr_eq(&a, &averaged));
        assert_eq!(
            *averaged,
            Mesh::for_shape(&sphere, Normals::Averaged).unwrap()
        );
        let teapot = Shape::Obj {
            asset: "teapot".into(),
        };
        let t = cache.mesh(&teapot, Normals::Mesh).unwrap();
        assert!(Arc::ptr_eq(
            &t,
            &cache.mesh(&teapot, Normals::Mesh).unwrap()
        ));
    }

    #[test]
    fn the_cache_reads_an_obj_file_again_only_when_it_changed() {
        let dir = std::env::temp_dir().join(format!("rasterlab-mesh-cache-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("tri.obj");
        std::fs::write(&path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
        let shape = Shape::Obj {
            asset: path.display().to_string(),
        };
        let cache = MeshCache::default();
        let first = cache.mesh(&shape, Normals::Mesh).unwrap();
        assert!(Arc::ptr_eq(
            &first,
            &cache.mesh(&shape, Normals::Mesh).unwrap()
        ));
        std::fs::write(
            &path,
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n",
        )
        .unwrap();
        let second = cache.mesh(&shape, Normals::Mesh).unwrap();
        assert_eq!(second.triangles.len(), 2, "a longer file has a new stamp");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
