//! Triangle scan conversion (notes §5.5): clipping in homogeneous clip space, edge functions on
//! a sub-pixel fixed-point grid with a top-left fill rule, back-face culling, perspective-correct
//! interpolation, and a step-by-step trace of one triangle for the Shading lesson.
//!
//! # Conventions
//!
//! Screen coordinates are the pixmap's: x to the right, **y down**, pixel `(x, y)` is the square
//! `[x, x + 1) × [y, y + 1)` and is sampled at its centre `(x + ½, y + ½)`. Vertices are snapped
//! to 1/256 pixel ([`SUBPIXEL_BITS`]), so every edge function is an exact integer.
//!
//! # Invariants
//!
//! - **Shared edges are drawn exactly once.** The edge function of `a → b` at `p` is
//!   `E(p) = (b − a) × (p − a)`; with the triangle ordered so that its area `E_01(v2)` is
//!   positive, a sample is inside when all three are ≥ 0, and a sample *on* an edge (E = 0)
//!   belongs to the triangle only if the edge is a top edge (horizontal, interior below) or a
//!   left edge (going up the screen). Two triangles sharing an edge see it with opposite
//!   directions, so exactly one of them owns its samples; integer arithmetic makes the test
//!   exact.
//! - **No vertex behind the eye is divided.** [`clip_polygon`] clips against the near plane
//!   `z + w ≥ 0` (and the far plane and a guard band) *before* the divide by `w`, so every
//!   vertex divided has `w ≥ near > 0`.
//! - **Perspective-correct interpolation.** Screen-space barycentrics `b_k` are affine in
//!   screen space, but attributes are affine in eye space; `u/w` and `1/w` are affine on the
//!   screen, so the weights are `w_k = (b_k / w_k) / Σ_j (b_j / w_j)`. Depth `z/w` (NDC z) is
//!   affine on the screen and interpolated with `b_k` directly.

use glam::{DVec2, DVec3, DVec4, IVec2};

/// Bits of sub-pixel precision of snapped vertex coordinates (1/256 pixel).
pub const SUBPIXEL_BITS: u32 = 8;
const ONE: i64 = 1 << SUBPIXEL_BITS;
const HALF: i64 = ONE / 2;

/// The guard band: clip-space x and y are clipped to ±`GUARD`·w, so snapped coordinates stay
/// far inside i64 range (edge products below 2⁶⁰) whatever the viewport (up to 2¹⁶ pixels).
const GUARD: f64 = 64.0;

/// A vertex in homogeneous clip space with `N` attributes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClipVertex<const N: usize> {
    /// `(x, y, z, w)` after the projection, before the divide.
    pub clip: DVec4,
    /// Attributes interpolated across the triangle.
    pub varyings: [f64; N],
}

/// A convex polygon of at most 9 vertices: a triangle after clipping by six planes.
#[derive(Clone, Copy, Debug)]
pub struct ClippedPolygon<const N: usize> {
    vertices: [ClipVertex<N>; 9],
    len: usize,
}

impl<const N: usize> ClippedPolygon<N> {
    /// The polygon's vertices, in order.
    pub fn vertices(&self) -> &[ClipVertex<N>] {
        &self.vertices[..self.len]
    }
}

/// Signed distances of a clip-space point to each plane [`clip_polygon`] clips by: inside
/// where ≥ 0.
const CLIP_PLANES: [fn(DVec4) -> f64; 6] = [
    |c| c.z + c.w,
    |c| c.w - c.z,
    |c| GUARD * c.w - c.x,
    |c| GUARD * c.w + c.x,
    |c| GUARD * c.w - c.y,
    |c| GUARD * c.w + c.y,
];

/// Whether a clip-space point is inside every plane [`clip_polygon`] clips by: a triangle of
/// three such points comes out of it whole.
pub fn inside_clip_volume(clip: DVec4) -> bool {
    CLIP_PLANES.iter().all(|plane| plane(clip) >= 0.0)
}

/// The triangle clipped to the near and far planes (`−w ≤ z ≤ w`) and the guard band, in clip
/// space; empty when nothing is left. Attributes are interpolated linearly in clip space,
/// which is correct before the divide.
pub fn clip_polygon<const N: usize>(triangle: [ClipVertex<N>; 3]) -> ClippedPolygon<N> {
    let mut poly = ClippedPolygon {
        vertices: [triangle[0]; 9],
        len: 3,
    };
    poly.vertices[..3].copy_from_slice(&triangle);
    // Most triangles lie inside every plane: nothing to clip.
    if triangle.iter().all(|v| inside_clip_volume(v.clip)) {
        return poly;
    }
    for plane in CLIP_PLANES {
        if poly.len == 0 {
            break;
        }
        let input = poly;
        poly.len = 0;
        for i in 0..input.len {
            let a = input.vertices[i];
            let b = input.vertices[(i + 1) % input.len];
            let (da, db) = (plane(a.clip), plane(b.clip));
            if da >= 0.0 {
                push(&mut poly, a);
            }
            if (da >= 0.0) != (db >= 0.0) {
                let t = da / (da - db);
                let mut v = a;
                v.clip = a.clip + (b.clip - a.clip) * t;
                for k in 0..N {
                    v.varyings[k] = a.varyings[k] + (b.varyings[k] - a.varyings[k]) * t;
                }
                push(&mut poly, v);
            }
        }
        if poly.len < 3 {
            poly.len = 0;
        }
    }
    poly
}

fn push<const N: usize>(poly: &mut ClippedPolygon<N>, v: ClipVertex<N>) {
    // Each plane adds at most one vertex to a convex polygon: 3 + 6 = 9 fit.
    if poly.len < poly.vertices.len() {
        poly.vertices[poly.len] = v;
        poly.len += 1;
    }
}

/// A vertex after the divide and the viewport mapping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScreenVertex<const N: usize> {
    /// Pixmap coordinates (y down), pixels.
    pub position: DVec2,
    /// NDC depth, −1 (near) to 1 (far).
    pub z: f64,
    /// `1/w`, for perspective correction.
    pub inv_w: f64,
    /// The attributes.
    pub varyings: [f64; N],
}

impl<const N: usize> ScreenVertex<N> {
    /// Divides a clipped vertex (w > 0) by w and maps it to a `width × height` pixmap.
    pub fn from_clip(v: &ClipVertex<N>, width: u32, height: u32) -> ScreenVertex<N> {
        let inv_w = 1.0 / v.clip.w;
        let ndc = v.clip.truncate() * inv_w;
        ScreenVertex {
            position: DVec2::new(
                (ndc.x + 1.0) * 0.5 * f64::from(width),
                (1.0 - ndc.y) * 0.5 * f64::from(height),
            ),
            z: ndc.z,
            inv_w,
            varyings: v.varyings,
        }
    }
}

/// Which triangles are drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Cull {
    /// Both sides.
    None,
    /// Only counter-clockwise triangles (seen on the screen with y up), OpenGL's front faces.
    BackFaces,
    /// Only clockwise triangles: the outside of a mirrored object, whose transform reverses
    /// every winding.
    FrontFaces,
}

/// A triangle ready to scan: snapped, ordered, bounded.
#[derive(Clone, Copy, Debug)]
pub struct TriangleSetup<const N: usize> {
    fixed: [[i64; 2]; 3],
    /// `1 / area2`, once per triangle rather than per fragment.
    inv_area: f64,
    bias: [i64; 3],
    /// The first and last pixel (inclusive) of the bounding box, inside the viewport.
    min: IVec2,
    max: IVec2,
    /// The vertices in scan order (v1 and v2 swapped for a front face).
    vertices: [ScreenVertex<N>; 3],
    /// Whether the triangle faces the viewer (counter-clockwise with y up).
    pub front_facing: bool,
}

/// One sample inside a triangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fragment {
    /// The pixel.
    pub pixel: IVec2,
    /// NDC depth, interpolated in screen space.
    pub z: f64,
    /// Screen-space barycentric coordinates of the three vertices in scan order (sum 1);
    /// [`TriangleSetup::weights`] makes them perspective-correct.
    pub b: [f64; 3],
}

fn snap(x: f64) -> i64 {
    // The guard band keeps |x| below 64·2¹⁶ pixels; the clamp only guards against NaN-free
    // but absurd inputs from direct callers.
    let limit = (1i64 << 40) as f64;
    (x * ONE as f64).round().clamp(-limit, limit) as i64
}

fn edge(a: [i64; 2], b: [i64; 2], p: [i64; 2]) -> i64 {
    (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
}

fn is_top_left(a: [i64; 2], b: [i64; 2]) -> bool {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    (dy == 0 && dx > 0) || dy < 0
}

/// One edge function `e + k·s` along a scan's rows, `k` the column from the bounding box's
/// left: where on a row it is ≥ 0 is a half-line of columns, bounded by `⌊e/|s|⌋` (columns
/// from `−⌊e/s⌋ = ⌈−e/s⌉` on when `s > 0`, up to `⌊e/|s|⌋` when `s < 0`). The quotient and its
/// remainder step with the row's own (the classic DDA), so a row costs additions and only the
/// setting up divides.
#[derive(Clone, Copy)]
struct EdgeWalk {
    /// The edge function at the row's first column.
    e: i64,
    step_y: i64,
    sign: std::cmp::Ordering,
    /// `|s|` (1 when `s = 0`, where only the sign of `e` counts).
    d: i64,
    /// `⌊e/d⌋` and its remainder; the row step's.
    q: i64,
    r: i64,
    dq: i64,
    dr: i64,
}

impl EdgeWalk {
    fn new(e: i64, step_x: i64, step_y: i64) -> EdgeWalk {
        let d = step_x.abs().max(1);
        EdgeWalk {
            e,
            step_y,
            sign: step_x.cmp(&0),
            d,
            q: e.div_euclid(d),
            r: e.rem_euclid(d),
            dq: step_y.div_euclid(d),
            dr: step_y.rem_euclid(d),
        }
    }

    #[inline]
    fn next_row(&mut self) {
        self.e += self.step_y;
        self.q += self.dq;
        self.r += self.dr;
        if self.r >= self.d {
            self.r -= self.d;
            self.q += 1;
        }
    }
}

/// The columns `k` in `0..=last` at which all three edge functions are ≥ 0 on the edges'
/// current row, as one range, or `None`.
#[inline]
fn span(edges: &[EdgeWalk; 3], last: i64) -> Option<(i64, i64)> {
    let (mut from, mut to) = (0, last);
    for edge in edges {
        match edge.sign {
            std::cmp::Ordering::Greater => from = from.max(-edge.q),
            std::cmp::Ordering::Less => to = to.min(edge.q),
            std::cmp::Ordering::Equal if edge.e < 0 => return None,
            std::cmp::Ordering::Equal => {}
        }
    }
    (from <= to).then_some((from, to))
}

impl<const N: usize> TriangleSetup<N> {
    /// Snaps and orders a screen triangle for a `width × height` viewport; `None` when it has
    /// zero area after snapping, is culled, or lies outside the viewport.
    pub fn new(
        vertices: [ScreenVertex<N>; 3],
        width: u32,
        height: u32,
        cull: Cull,
    ) -> Option<TriangleSetup<N>> {
        if vertices.iter().any(|v| !v.position.is_finite()) {
            return None;
        }
        let mut fixed = vertices.map(|v| [snap(v.position.x), snap(v.position.y)]);
        let mut vertices = vertices;
        let area2 = edge(fixed[0], fixed[1], fixed[2]);
        if area2 == 0 {
            return None;
        }
        // In y-down coordinates a counter-clockwise (y-up) triangle has negative area.
        let front_facing = area2 < 0;
        match cull {
            Cull::BackFaces if !front_facing => return None,
            Cull::FrontFaces if front_facing => return None,
            _ => {}
        }
        if area2 < 0 {
            fixed.swap(1, 2);
            vertices.swap(1, 2);
        }
        let area2 = area2.abs();
        let bias = [(1, 2), (2, 0), (0, 1)].map(|(a, b)| {
            if is_top_left(fixed[a], fixed[b]) {
                0
            } else {
                -1
            }
        });
        let lo = |k: usize| fixed.iter().map(|f| f[k]).min().unwrap_or(0);
        let hi = |k: usize| fixed.iter().map(|f| f[k]).max().unwrap_or(0);
        // Pixel x is sampled at x·ONE + HALF: the first centre ≥ lo and the last ≤ hi.
        let first =
            |v: i64| (v - HALF).div_euclid(ONE) + i64::from((v - HALF).rem_euclid(ONE) != 0);
        let last = |v: i64| (v - HALF).div_euclid(ONE);
        let min = IVec2::new(first(lo(0)).max(0) as i32, first(lo(1)).max(0) as i32);
        let max = IVec2::new(
            last(hi(0)).min(i64::from(width) - 1) as i32,
            last(hi(1)).min(i64::from(height) - 1) as i32,
        );
        if min.x > max.x || min.y > max.y {
            return None;
        }
        Some(TriangleSetup {
            fixed,
            inv_area: 1.0 / area2 as f64,
            bias,
            min,
            max,
            vertices,
            front_facing,
        })
    }

    /// The rows the triangle may cover, first and last inclusive.
    pub fn rows(&self) -> (i32, i32) {
        (self.min.y, self.max.y)
    }

    /// Calls `f(y, first, last)` with the covered pixels `first..=last` of every row `y` in
    /// `row_from..row_to` (exclusive) that has any, top to bottom: each row's span solved from
    /// the three edge functions (exact integers, so the same pixels as testing each one of the
    /// bounding box).
    pub fn spans(&self, row_from: i32, row_to: i32, mut f: impl FnMut(i32, i32, i32)) {
        self.scan_rows(row_from, row_to, |y, from, to, _| {
            f(y, self.min.x + from as i32, self.min.x + to as i32);
        });
    }

    /// Calls `f` for every covered pixel in rows `row_from..row_to` (exclusive), left to right,
    /// top to bottom.
    pub fn scan(&self, row_from: i32, row_to: i32, mut f: impl FnMut(Fragment)) {
        let step_x = self.steps().0;
        self.scan_rows(row_from, row_to, |y, from, to, mut e| {
            for k in from..=to {
                f(self.fragment(IVec2::new(self.min.x + k as i32, y), e));
                for k in 0..3 {
                    e[k] += step_x[k];
                }
            }
        });
    }

    /// Each edge function's step per pixel in x and in y.
    fn steps(&self) -> ([i64; 3], [i64; 3]) {
        let [v0, v1, v2] = self.fixed;
        let edges = [(v1, v2), (v2, v0), (v0, v1)];
        (
            edges.map(|(a, b)| -(b[1] - a[1]) * ONE),
            edges.map(|(a, b)| (b[0] - a[0]) * ONE),
        )
    }

    /// The biased edge functions at `pixel`.
    #[inline]
    fn edges_at(&self, pixel: IVec2) -> [i64; 3] {
        let [v0, v1, v2] = self.fixed;
        let p = [
            i64::from(pixel.x) * ONE + HALF,
            i64::from(pixel.y) * ONE + HALF,
        ];
        [
            edge(v1, v2, p) + self.bias[0],
            edge(v2, v0, p) + self.bias[1],
            edge(v0, v1, p) + self.bias[2],
        ]
    }

    /// Calls `f(y, from, to, e)` for every row with covered pixels, `from..=to` counted from
    /// the bounding box's left and `e` the edge functions at `from`.
    #[inline(always)]
    fn scan_rows(&self, row_from: i32, row_to: i32, mut f: impl FnMut(i32, i64, i64, [i64; 3])) {
        let (y0, y1) = (self.min.y.max(row_from), self.max.y.min(row_to - 1));
        if y0 > y1 {
            return;
        }
        let (step_x, step_y) = self.steps();
        let row = self.edges_at(IVec2::new(self.min.x, y0));
        let mut edges = [0, 1, 2].map(|k| EdgeWalk::new(row[k], step_x[k], step_y[k]));
        let last = i64::from(self.max.x - self.min.x);
        for y in y0..=y1 {
            if let Some((from, to)) = span(&edges, last) {
                f(
                    y,
                    from,
                    to,
                    [0, 1, 2].map(|k| edges[k].e + from * step_x[k]),
                );
            }
            for edge in &mut edges {
                edge.next_row();
            }
        }
    }

    /// The planes of the attributes over `w`, which are affine on the screen (so is `1/w`, and
    /// perspective-correct interpolation divides one by the other; when the attributes are
    /// barycentrics, their sum is `1/w`): for each attribute, its value at the centre of the
    /// bounding box's first pixel (returned too) and its steps per pixel in x and in y, from
    /// the same edge functions as the scan.
    pub fn planes(&self) -> (IVec2, [[f64; 3]; N]) {
        let (step_x, step_y) = self.steps();
        let e = self.edges_at(self.min);
        let at = |k: usize| {
            [
                (e[k] - self.bias[k]) as f64 * self.inv_area,
                step_x[k] as f64 * self.inv_area,
                step_y[k] as f64 * self.inv_area,
            ]
        };
        let b = [at(0), at(1), at(2)];
        let attributes = std::array::from_fn(|j| {
            let c = self.vertices.map(|v| v.inv_w * v.varyings[j]);
            [0, 1, 2].map(|i| b[0][i] * c[0] + b[1][i] * c[1] + b[2][i] * c[2])
        });
        (self.min, attributes)
    }

    /// The fragment at `pixel` from its biased edge values `e`.
    #[inline(always)]
    fn fragment(&self, pixel: IVec2, e: [i64; 3]) -> Fragment {
        let inv_area = self.inv_area;
        // Undo the bias for the weights: it only decides ties. (Written out rather than with
        // array maps, which are not always inlined in this, the hottest loop.)
        let bias = self.bias;
        let b = [
            (e[0] - bias[0]) as f64 * inv_area,
            (e[1] - bias[1]) as f64 * inv_area,
            (e[2] - bias[2]) as f64 * inv_area,
        ];
        let [v0, v1, v2] = &self.vertices;
        Fragment {
            pixel,
            z: b[0] * v0.z + b[1] * v1.z + b[2] * v2.z,
            b,
        }
    }

    /// The fragment [`TriangleSetup::scan`] yields at `pixel`, bit for bit (edge functions are
    /// exact integers, so evaluating one directly equals stepping to it), whether or not the
    /// pixel is covered: a visibility buffer stores only which triangle a pixel shows and
    /// gets its barycentrics back from here.
    #[inline]
    pub fn fragment_at(&self, pixel: IVec2) -> Fragment {
        self.fragment(pixel, self.edges_at(pixel))
    }

    /// The perspective-correct weights `(b_k / w_k) / Σ_j (b_j / w_j)` of a fragment's
    /// screen-space barycentrics.
    #[inline]
    pub fn weights(&self, b: &[f64; 3]) -> [f64; 3] {
        let [a, c, d] = &self.vertices;
        let p = [b[0] * a.inv_w, b[1] * c.inv_w, b[2] * d.inv_w];
        let inv_sum = 1.0 / (p[0] + p[1] + p[2]);
        [p[0] * inv_sum, p[1] * inv_sum, p[2] * inv_sum]
    }

    /// The attributes at perspective-correct weights `weights`: `Σ w_k · varyings_k`.
    #[inline]
    pub fn interpolate(&self, w: &[f64; 3]) -> [f64; N] {
        let [a, b, c] = &self.vertices;
        let mut out = [0.0; N];
        for (k, o) in out.iter_mut().enumerate() {
            *o = w[0] * a.varyings[k] + w[1] * b.varyings[k] + w[2] * c.varyings[k];
        }
        out
    }
}

/// What one step of the traced scan conversion does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TriangleStepKind {
    /// Interpolate along the edge from vertex `from` to vertex `to` (indices into the trace's
    /// vertices) to where it crosses the scanline's centre, at `x`.
    Edge {
        /// The edge's first vertex.
        from: usize,
        /// The edge's second vertex.
        to: usize,
        /// Where the edge crosses the centre line of the scanline, pixels.
        x: f64,
    },
    /// The span of pixels of this scanline, between the two edge crossings: pixels `first` to
    /// `last` inclusive (`first > last` when no pixel centre lies inside).
    Span {
        /// The first pixel's x.
        first: i32,
        /// The last pixel's x.
        last: i32,
    },
    /// One pixel of the span, with the value interpolated along it.
    Pixel,
}

/// One step of [`TriangleTrace`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleStep {
    /// The step index, from 0.
    pub k: u64,
    /// What the step does.
    pub kind: TriangleStepKind,
    /// The pixel concerned: for an edge, the pixel the crossing falls in; for a span, its first
    /// pixel; for a pixel, itself.
    pub pixel: IVec2,
    /// The interpolated value: the edge crossing's, the span's left end's, or the pixel's — an
    /// intensity (Gouraud shading) or a normal, not yet normalized (Phong shading).
    pub value: DVec3,
}

/// What a traced triangle's vertex values are, which says how they read: Gouraud shading
/// interpolates intensities, Phong shading normals.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TraceValues {
    /// Intensities (Gouraud shading).
    Intensities,
    /// Normals, interpolated without normalizing (Phong shading).
    Normals,
}

/// The scan conversion of one triangle as the notes describe Gouraud shading: along each
/// scanline, interpolate the vertex values along the two edges it crosses, then along the span
/// between them, pixel by pixel. The pixels are decided by the same snapped edge functions and
/// fill rule as [`TriangleSetup::scan`], so the trace lights exactly the pixels the renderer
/// does; values are interpolated linearly on the screen (the triangle is taken as flat on the
/// screen, w = 1).
#[derive(Clone, Debug, PartialEq)]
pub struct TriangleTrace {
    vertices: [DVec2; 3],
    values: [DVec3; 3],
    values_kind: TraceValues,
    steps: Vec<TriangleStep>,
}

impl TriangleTrace {
    /// Traces the triangle with pixmap-coordinate `vertices` and per-vertex `values` of
    /// `values_kind`,
    /// clipped to a `width × height` grid. A zero-area triangle has no steps.
    pub fn new(
        vertices: [DVec2; 3],
        values: [DVec3; 3],
        values_kind: TraceValues,
        width: u32,
        height: u32,
    ) -> TriangleTrace {
        let mut trace = TriangleTrace {
            vertices,
            values,
            values_kind,
            steps: Vec::new(),
        };
        let screen = [0, 1, 2].map(|k| ScreenVertex {
            position: vertices[k],
            z: 0.0,
            inv_w: 1.0,
            varyings: [k as f64],
        });
        let Some(setup) = TriangleSetup::new(screen, width, height, Cull::None) else {
            return trace;
        };
        // The snapped positions, so crossings agree with the fill rule's decisions.
        let p = setup
            .fixed
            .map(|f| DVec2::new(f[0] as f64, f[1] as f64) / ONE as f64);
        let order = setup.vertices.map(|v| v.varyings[0] as usize);
        let (y0, y1) = setup.rows();
        for y in y0..=y1 {
            let yc = f64::from(y) + 0.5;
            let mut crossings: Vec<(f64, DVec3, usize, usize)> = Vec::new();
            for (a, b) in [(0, 1), (1, 2), (2, 0)] {
                let (pa, pb) = (p[a], p[b]);
                let (lo, hi) = if pa.y < pb.y {
                    (pa.y, pb.y)
                } else {
                    (pb.y, pa.y)
                };
                if pa.y == pb.y || yc < lo || yc > hi {
                    continue;
                }
                let t = (yc - pa.y) / (pb.y - pa.y);
                let x = pa.x + (pb.x - pa.x) * t;
                let (va, vb) = (values[order[a]], values[order[b]]);
                crossings.push((x, va + (vb - va) * t, order[a], order[b]));
            }
            // A scanline through a vertex crosses two edges there; keep the outermost pair.
            crossings.sort_by(|a, b| a.0.total_cmp(&b.0));
            let (Some(&left), Some(&right)) = (crossings.first(), crossings.last()) else {
                continue;
            };
            for (x, value, from, to) in [left, right] {
                trace.steps.push(TriangleStep {
                    k: trace.steps.len() as u64,
                    kind: TriangleStepKind::Edge { from, to, x },
                    pixel: IVec2::new(x.floor() as i32, y),
                    value,
                });
            }
            let mut pixels = Vec::new();
            setup.scan(y, y + 1, |f| pixels.push(f.pixel.x));
            let (first, last) = match (pixels.first(), pixels.last()) {
                (Some(&a), Some(&b)) => (a, b),
                _ => (left.0.ceil() as i32, left.0.ceil() as i32 - 1),
            };
            trace.steps.push(TriangleStep {
                k: trace.steps.len() as u64,
                kind: TriangleStepKind::Span { first, last },
                pixel: IVec2::new(first, y),
                value: left.1,
            });
            let width = right.0 - left.0;
            for x in pixels {
                let t = if width > 0.0 {
                    (f64::from(x) + 0.5 - left.0) / width
                } else {
                    0.0
                };
                trace.steps.push(TriangleStep {
                    k: trace.steps.len() as u64,
                    kind: TriangleStepKind::Pixel,
                    pixel: IVec2::new(x, y),
                    value: left.1 + (right.1 - left.1) * t,
                });
            }
        }
        trace
    }

    /// The triangle's vertices as given.
    pub fn vertices(&self) -> [DVec2; 3] {
        self.vertices
    }

    /// The vertices as the trace uses them, snapped to the 1/256-pixel grid of the fill rule.
    pub fn snapped_vertices(&self) -> [DVec2; 3] {
        self.vertices
            .map(|v| DVec2::new(snap(v.x) as f64, snap(v.y) as f64) / ONE as f64)
    }

    /// The values at the vertices as given.
    pub fn values(&self) -> [DVec3; 3] {
        self.values
    }

    /// What the values are.
    pub fn values_kind(&self) -> TraceValues {
        self.values_kind
    }

    /// Every step, in order.
    pub fn steps(&self) -> &[TriangleStep] {
        &self.steps
    }

    /// How many steps there are (the stepper's length).
    pub fn len(&self) -> u64 {
        self.steps.len() as u64
    }

    /// Whether the triangle covers no scanline (zero area or outside the grid).
    pub fn is_empty(&self) -> bool {
        self.steps.is_empty()
    }

    /// Step `k` (0-based), if there is one.
    pub fn step(&self, k: u64) -> Option<&TriangleStep> {
        usize::try_from(k).ok().and_then(|k| self.steps.get(k))
    }

    /// The pixels shaded in the first `k` steps, with their values.
    pub fn pixels_before(&self, k: u64) -> impl Iterator<Item = (IVec2, DVec3)> + '_ {
        let k = usize::try_from(k)
            .unwrap_or(usize::MAX)
            .min(self.steps.len());
        self.steps[..k]
            .iter()
            .filter(|s| s.kind == TriangleStepKind::Pixel)
            .map(|s| (s.pixel, s.value))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use std::collections::HashMap;

    fn screen(p: DVec2) -> ScreenVertex<0> {
        ScreenVertex {
            position: p,
            z: 0.0,
            inv_w: 1.0,
            varyings: [],
        }
    }

    fn coverage(triangles: &[[DVec2; 3]], size: u32) -> HashMap<IVec2, u32> {
        let mut count = HashMap::new();
        for t in triangles {
            if let Some(setup) = TriangleSetup::new(t.map(screen), size, size, Cull::None) {
                setup.scan(0, size as i32, |f| *count.entry(f.pixel).or_insert(0) += 1);
            }
        }
        count
    }

    fn inside_polygon(poly: &[DVec2], p: DVec2) -> bool {
        // Strictly inside a convex counter-clockwise-or-clockwise polygon.
        let sign = |a: DVec2, b: DVec2| (b - a).perp_dot(p - a);
        let s: Vec<f64> = (0..poly.len())
            .map(|i| sign(poly[i], poly[(i + 1) % poly.len()]))
            .collect();
        s.iter().all(|&x| x > 1e-9) || s.iter().all(|&x| x < -1e-9)
    }

    #[test]
    fn a_fan_sharing_a_vertex_covers_every_pixel_once() {
        let centre = DVec2::new(32.3, 31.7);
        let n = 17;
        let rim: Vec<DVec2> = (0..n)
            .map(|k| {
                let a = std::f64::consts::TAU * k as f64 / n as f64;
                centre + DVec2::new(a.cos(), a.sin()) * 25.0
            })
            .collect();
        let fan: Vec<[DVec2; 3]> = (0..n).map(|k| [centre, rim[k], rim[(k + 1) % n]]).collect();
        let count = coverage(&fan, 64);
        assert!(count.values().all(|&c| c == 1), "a pixel drawn twice");
        for y in 0..64 {
            for x in 0..64 {
                let p = DVec2::new(x as f64 + 0.5, y as f64 + 0.5);
                if inside_polygon(&rim, p) {
                    assert_eq!(count.get(&IVec2::new(x, y)), Some(&1), "gap at {x},{y}");
                }
            }
        }
    }

    #[test]
    fn a_grid_of_quads_covers_every_pixel_once() {
        // Vertices on exact pixel centres and edges make every tie rule matter.
        let mut triangles = Vec::new();
        for i in 0..6 {
            for j in 0..6 {
                let p = |a: i32, b: i32| DVec2::new(f64::from(a) * 5.5, f64::from(b) * 5.5);
                let (a, b, c, d) = (p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
                triangles.push([a, b, c]);
                triangles.push([a, c, d]);
            }
        }
        let count = coverage(&triangles, 40);
        assert!(count.values().all(|&c| c == 1));
        for y in 0..33 {
            for x in 0..33 {
                assert_eq!(count.get(&IVec2::new(x, y)), Some(&1), "gap at {x},{y}");
            }
        }
    }

    #[test]
    fn back_faces_are_culled_and_winding_is_read_with_y_up() {
        // Counter-clockwise with y up is clockwise in pixmap coordinates (y down).
        let ccw_y_up = [
            DVec2::new(1.0, 9.0),
            DVec2::new(9.0, 9.0),
            DVec2::new(1.0, 1.0),
        ];
        let front = TriangleSetup::new(ccw_y_up.map(screen), 10, 10, Cull::BackFaces).unwrap();
        assert!(front.front_facing);
        let back = [ccw_y_up[0], ccw_y_up[2], ccw_y_up[1]];
        assert!(TriangleSetup::new(back.map(screen), 10, 10, Cull::BackFaces).is_none());
        assert!(TriangleSetup::new(back.map(screen), 10, 10, Cull::None).is_some());
        assert!(TriangleSetup::new(back.map(screen), 10, 10, Cull::FrontFaces).is_some());
        assert!(TriangleSetup::new(ccw_y_up.map(screen), 10, 10, Cull::FrontFaces).is_none());
    }

    #[test]
    fn zero_area_and_slivers_neither_panic_nor_cover_wrongly() {
        let p = DVec2::new;
        let collinear = [p(0.0, 0.0), p(5.0, 5.0), p(10.0, 10.0)];
        assert!(TriangleSetup::new(collinear.map(screen), 16, 16, Cull::None).is_none());
        let repeated = [p(3.0, 3.0), p(3.0, 3.0), p(9.0, 1.0)];
        assert!(TriangleSetup::new(repeated.map(screen), 16, 16, Cull::None).is_none());
        let sliver = [p(0.0, 0.5), p(16.0, 0.5), p(0.0, 0.5001)];
        let count = coverage(&[sliver], 16);
        assert!(count.len() <= 16);
        let nan = [p(f64::NAN, 0.0), p(1.0, 1.0), p(2.0, 0.0)];
        assert!(TriangleSetup::new(nan.map(screen), 16, 16, Cull::None).is_none());
    }

    #[test]
    fn near_clipping_never_leaves_a_vertex_behind_the_eye() {
        // One vertex behind the eye (w < 0), one beyond the far plane.
        let v = |x: f64, y: f64, z: f64, w: f64| ClipVertex {
            clip: DVec4::new(x, y, z, w),
            varyings: [w],
        };
        let tri = [
            v(0.0, 0.0, -2.0, -1.0),
            v(1.0, 0.0, 0.5, 1.0),
            v(0.0, 1.0, 3.0, 2.0),
        ];
        let poly = clip_polygon(tri);
        assert!(poly.vertices().len() >= 3);
        for c in poly.vertices() {
            assert!(c.clip.z + c.clip.w >= -1e-12, "in front of the near plane");
            assert!(c.clip.w - c.clip.z >= -1e-12, "behind the far plane");
            assert!(c.clip.w > 0.0, "w > 0: the divide is safe");
            assert!(
                (c.varyings[0] - c.clip.w).abs() < 1e-12,
                "attributes follow"
            );
        }
        // Entirely behind the eye: nothing.
        let behind = [
            v(0.0, 0.0, -2.0, -1.0),
            v(1.0, 0.0, -3.0, -2.0),
            v(0.0, 1.0, -2.0, -1.5),
        ];
        assert!(clip_polygon(behind).vertices().is_empty());
    }

    #[test]
    fn interpolation_is_perspective_correct() {
        // A quad's diagonal half receding in depth: w = 1 at the left, 4 at the right. The
        // attribute u = x_eye is linear in eye space; on the screen the midpoint pixel column
        // sees u where 1/w is the average, not the average u.
        let verts = [
            (DVec4::new(-1.0, -1.0, 0.0, 1.0), -1.0),
            (DVec4::new(4.0, -4.0, 0.0, 4.0), 4.0),
            (DVec4::new(-1.0, 1.0, 0.0, 1.0), -1.0),
        ];
        let screen_v = verts.map(|(c, u)| {
            ScreenVertex::from_clip(
                &ClipVertex {
                    clip: c,
                    varyings: [u, 1.0],
                },
                100,
                100,
            )
        });
        let setup = TriangleSetup::new(screen_v, 100, 100, Cull::None).unwrap();
        let mut checked = 0;
        setup.scan(0, 100, |f| {
            let [u, one] = setup.interpolate(&setup.weights(&f.b));
            assert!((one - 1.0).abs() < 1e-12);
            // Analytic: on the line y = 0 the screen x_s = (x/w + 1)·50 with x = u, w the
            // linear function of u through (−1, 1) and (4, 4): w = (3u + 8)/5.
            let xs = f64::from(f.pixel.x) + 0.5;
            let ndc = xs / 50.0 - 1.0;
            // Solve u / ((3u + 8)/5) = ndc.
            let exact = 8.0 * ndc / (5.0 - 3.0 * ndc);
            if f.pixel.y == 49 || f.pixel.y == 50 {
                assert!(
                    (u - exact).abs() < 0.02 * (1.0 + exact.abs()),
                    "{u} vs {exact}"
                );
                checked += 1;
            }
        });
        assert!(checked > 10);
    }

    #[test]
    fn the_trace_steps_edges_then_spans_then_pixels() {
        let v = [
            DVec2::new(2.0, 1.0),
            DVec2::new(12.0, 4.0),
            DVec2::new(5.0, 11.0),
        ];
        let trace = TriangleTrace::new(
            v,
            [DVec3::X, DVec3::Y, DVec3::Z],
            TraceValues::Normals,
            16,
            16,
        );
        assert!(!trace.is_empty());
        let kinds: Vec<_> = trace.steps().iter().take(3).map(|s| s.kind).collect();
        assert!(matches!(kinds[0], TriangleStepKind::Edge { .. }));
        assert!(matches!(kinds[1], TriangleStepKind::Edge { .. }));
        assert!(matches!(kinds[2], TriangleStepKind::Span { .. }));
        assert_eq!(trace.step(trace.len()), None);
        let shaded = trace.pixels_before(trace.len()).count();
        assert_eq!(shaded, coverage(&[v], 16).len());
    }

    proptest! {
        #[test]
        fn the_trace_makes_the_fast_path_s_decisions(
            a in prop::array::uniform2(0.0f64..24.0),
            b in prop::array::uniform2(0.0f64..24.0),
            c in prop::array::uniform2(0.0f64..24.0),
        ) {
            let v = [DVec2::from(a), DVec2::from(b), DVec2::from(c)];
            let values = [DVec3::new(1.0, 0.0, 0.5), DVec3::new(0.0, 1.0, 0.5), DVec3::new(0.0, 0.0, 2.0)];
            let trace = TriangleTrace::new(v, values, TraceValues::Intensities, 24, 24);
            let screen_v = [0, 1, 2].map(|k| ScreenVertex {
                position: v[k],
                z: 0.0,
                inv_w: 1.0,
                varyings: values[k].to_array(),
            });
            let mut fast = Vec::new();
            if let Some(setup) = TriangleSetup::new(screen_v, 24, 24, Cull::None) {
                setup.scan(0, 24, |f| fast.push((f.pixel, DVec3::from(setup.interpolate(&setup.weights(&f.b))))));
            }
            let traced: Vec<(IVec2, DVec3)> = trace.pixels_before(trace.len()).collect();
            prop_assert_eq!(traced.len(), fast.len());
            for ((p, v), (q, w)) in traced.iter().zip(&fast) {
                prop_assert_eq!(p, q);
                // Edge-then-span interpolation equals the barycentric one up to rounding, and
                // up to the 1/256-pixel snapping of the vertices for the span values.
                prop_assert!((*v - *w).abs().max_element() < 1e-6, "{} vs {}", v, w);
            }
        }
    }

    proptest! {
        /// The spans stepped row to row cover exactly the pixels of the bounding box whose
        /// three biased edge functions are ≥ 0, slivers and huge triangles among them, whichever
        /// row a scan starts on (a band's, or a strip's, first).
        #[test]
        fn a_row_s_span_is_the_pixels_the_edge_functions_accept(
            a in prop::array::uniform2(prop_oneof![-8.0f64..40.0, -1e6f64..1e6]),
            b in prop::array::uniform2(prop_oneof![-8.0f64..40.0, -1e6f64..1e6]),
            c in prop::array::uniform2(-8.0f64..40.0),
            split in 0i32..=32,
        ) {
            let v = [DVec2::from(a), DVec2::from(b), DVec2::from(c)];
            let Some(setup) = TriangleSetup::new(v.map(screen), 32, 32, Cull::None) else {
                return Ok(());
            };
            let mut scanned = Vec::new();
            setup.scan(0, split, |f| scanned.push(f.pixel));
            setup.scan(split, 32, |f| scanned.push(f.pixel));
            let [v0, v1, v2] = setup.fixed;
            let mut tested = Vec::new();
            for y in setup.min.y..=setup.max.y {
                for x in setup.min.x..=setup.max.x {
                    let p = [i64::from(x) * ONE + HALF, i64::from(y) * ONE + HALF];
                    let e = [edge(v1, v2, p), edge(v2, v0, p), edge(v0, v1, p)];
                    if (0..3).all(|k| e[k] + setup.bias[k] >= 0) {
                        tested.push(IVec2::new(x, y));
                    }
                }
            }
            prop_assert_eq!(scanned, tested);
        }
    }

    proptest! {
        #[test]
        fn fragment_at_is_the_scanned_fragment_bit_for_bit(
            a in prop::array::uniform2(-8.0f64..40.0),
            b in prop::array::uniform2(-8.0f64..40.0),
            c in prop::array::uniform2(-8.0f64..40.0),
            z in prop::array::uniform3(-1.0f64..1.0),
        ) {
            let v = [DVec2::from(a), DVec2::from(b), DVec2::from(c)];
            let screen_v = [0, 1, 2].map(|k| ScreenVertex { z: z[k], ..screen(v[k]) });
            if let Some(setup) = TriangleSetup::new(screen_v, 32, 32, Cull::None) {
                setup.scan(0, 32, |f| assert_eq!(setup.fragment_at(f.pixel), f));
            }
        }

        #[test]
        fn the_planes_over_w_give_the_perspective_correct_attributes(
            a in prop::array::uniform2(-8.0f64..40.0),
            b in prop::array::uniform2(-8.0f64..40.0),
            c in prop::array::uniform2(-8.0f64..40.0),
            w in prop::array::uniform3(0.01f64..100.0),
        ) {
            // Barycentric varyings, so the planes' sum is 1/w and their ratios the weights.
            let identity = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
            let v = [DVec2::from(a), DVec2::from(b), DVec2::from(c)];
            let screen_v = [0, 1, 2].map(|k| ScreenVertex {
                position: v[k],
                z: 0.0,
                inv_w: 1.0 / w[k],
                varyings: identity[k],
            });
            let Some(setup) = TriangleSetup::new(screen_v, 32, 32, Cull::None) else {
                return Ok(());
            };
            let (origin, planes) = setup.planes();
            setup.scan(0, 32, |f| {
                let (dx, dy) = (f64::from(f.pixel.x - origin.x), f64::from(f.pixel.y - origin.y));
                let q = planes.map(|[at, sx, sy]| at + dx * sx + dy * sy);
                let sum = q[0] + q[1] + q[2];
                let exact = setup.interpolate(&setup.weights(&f.b));
                for j in 0..3 {
                    assert!((q[j] / sum - exact[j]).abs() < 1e-9, "{q:?} {exact:?}");
                }
            });
        }
    }
}
