//! What line rasterization costs and what it gets wrong (notes §1): six ways to draw a segment
//! between integer endpoints, against the exact geometry of the segment.
//!
//! - `y = mx + b`: one pixel per column, `y = round(m·x + b)` in `f64`, the first thing anyone
//!   writes. It leaves gaps on steep lines (one pixel per column however far `y` moves) and draws
//!   a vertical line as one pixel.
//! - `DDA f32`, `DDA f64`: the digital differential analyser, one step per pixel of the major
//!   axis, adding `dx/steps` and `dy/steps` and rounding (half away from zero). The accumulated
//!   sum drifts in `f32`, and its ties round differently from the midpoint rule.
//! - `midpoint`: [`crate::raster::line::draw_line`], integers only (symmetric tie rule): the
//!   reference pixel set.
//! - `Wu`: Xiaolin Wu's anti-aliased line: in each column of the major axis the two pixels that
//!   straddle the ideal line, with coverages `1 − f` and `f` (`f` the fractional part), summing
//!   to 1. Endpoints here are integers, so no end-gap weighting is needed.
//! - `tiny-skia`: tiny-skia's anti-aliased hairline (stroke width 0) through the pixel centres,
//!   read back from the pixmap's alpha as coverage.
//!
//! **Errors.** For each lit pixel (coverage > 0), the distance from its centre to the ideal
//! segment; `max_distance` is the largest, `mean_distance` the coverage-weighted mean over every
//! line. `differing_pixels` counts, summed over the lines, the pixels in one set but not the
//! other between the variant's pixels of coverage ≥ ½ (all of them for the aliased variants) and
//! the midpoint set: 0 for the midpoint line itself, and for Wu only where the line passes
//! exactly half-way between two pixels.
//!
//! **Input.** Random segments with endpoints in a 1024 × 1024 frame (all octants), fixed seed;
//! quick: 100 segments, otherwise 1000. One item is one pixel of the midpoint line
//! (`max(|dx|, |dy|) + 1` per segment), the same count for every variant.

use glam::{DVec2, IVec2};
use tiny_skia::{Paint, PathBuilder, Pixmap, Stroke, Transform};

use super::{Offer, Variant};
use crate::random::SplitMix64;
use crate::raster::line::{LineTrace, TieRule, draw_line};
use crate::work::{Step, Task};

/// The side of the frame the segments are drawn in, pixels.
pub const FRAME: u32 = 1024;

/// A way to draw a line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineVariant {
    /// `y = round(m·x + b)` per column, `f64`.
    SlopeIntercept,
    /// The DDA in single precision.
    DdaF32,
    /// The DDA in double precision.
    DdaF64,
    /// The integer midpoint algorithm, symmetric ties.
    Midpoint,
    /// Xiaolin Wu's anti-aliased line.
    Wu,
    /// tiny-skia's anti-aliased hairline.
    TinySkia,
}

impl LineVariant {
    /// Every variant, in the order the table lists them.
    pub const ALL: [LineVariant; 6] = [
        LineVariant::SlopeIntercept,
        LineVariant::DdaF32,
        LineVariant::DdaF64,
        LineVariant::Midpoint,
        LineVariant::Wu,
        LineVariant::TinySkia,
    ];

    /// The name in [`Row::variant`].
    pub fn name(self) -> &'static str {
        match self {
            LineVariant::SlopeIntercept => "y = mx + b",
            LineVariant::DdaF32 => "DDA f32",
            LineVariant::DdaF64 => "DDA f64",
            LineVariant::Midpoint => "midpoint",
            LineVariant::Wu => "Wu",
            LineVariant::TinySkia => "tiny-skia",
        }
    }

    /// The pixels the variant lights for `from → to`, each once, with coverage in (0, 1]
    /// (1 for the aliased variants). tiny-skia's pixels come from a pixmap the size of the
    /// segment's bounding box plus a margin.
    pub fn pixels(self, from: IVec2, to: IVec2) -> Vec<(IVec2, f32)> {
        let mut out = Vec::new();
        match self {
            LineVariant::TinySkia => tiny_skia_pixels(from, to, &mut out),
            _ => self.plot(from, to, &mut |p, c| out.push((p, c))),
        }
        out
    }

    /// Plots every variant but tiny-skia into `sink` (pixel, coverage); tiny-skia draws into
    /// its own pixmap, so here it plots nothing.
    fn plot(self, from: IVec2, to: IVec2, sink: &mut impl FnMut(IVec2, f32)) {
        match self {
            LineVariant::SlopeIntercept => slope_intercept(from, to, sink),
            LineVariant::DdaF32 => dda_f32(from, to, sink),
            LineVariant::DdaF64 => dda_f64(from, to, sink),
            LineVariant::Midpoint => draw_line(from, to, TieRule::Symmetric, &mut |p| sink(p, 1.0)),
            LineVariant::Wu => wu(from, to, sink),
            LineVariant::TinySkia => {}
        }
    }
}

fn slope_intercept(from: IVec2, to: IVec2, sink: &mut impl FnMut(IVec2, f32)) {
    let (a, b) = if from.x <= to.x {
        (from, to)
    } else {
        (to, from)
    };
    if a.x == b.x {
        // m is infinite: the one column gets the one pixel at its start.
        sink(a, 1.0);
        return;
    }
    let m = f64::from(b.y - a.y) / f64::from(b.x - a.x);
    let intercept = f64::from(a.y) - m * f64::from(a.x);
    for x in a.x..=b.x {
        // |y| ≤ 2³¹ within the segment's own range, so the cast is exact after rounding.
        let y = (m * f64::from(x) + intercept).round() as i32;
        sink(IVec2::new(x, y), 1.0);
    }
}

/// The DDA in the float type `$t`: `steps = max(|dx|, |dy|)` increments of `(dx, dy)/steps`.
macro_rules! dda {
    ($name:ident, $t:ty) => {
        fn $name(from: IVec2, to: IVec2, sink: &mut impl FnMut(IVec2, f32)) {
            let (dx, dy) = (to.x - from.x, to.y - from.y);
            let steps = dx.abs().max(dy.abs());
            if steps == 0 {
                sink(from, 1.0);
                return;
            }
            let (x_inc, y_inc) = (dx as $t / steps as $t, dy as $t / steps as $t);
            let (mut x, mut y) = (from.x as $t, from.y as $t);
            for _ in 0..=steps {
                sink(IVec2::new(x.round() as i32, y.round() as i32), 1.0);
                x += x_inc;
                y += y_inc;
            }
        }
    };
}

dda!(dda_f32, f32);
dda!(dda_f64, f64);

fn wu(from: IVec2, to: IVec2, sink: &mut impl FnMut(IVec2, f32)) {
    let steep = (to.y - from.y).abs() > (to.x - from.x).abs();
    // Work in (major, minor) coordinates, major increasing.
    let swap = |p: IVec2| if steep { IVec2::new(p.y, p.x) } else { p };
    let (mut a, mut b) = (swap(from), swap(to));
    if a.x > b.x {
        std::mem::swap(&mut a, &mut b);
    }
    let du = b.x - a.x;
    let gradient = if du == 0 {
        0.0
    } else {
        f64::from(b.y - a.y) / f64::from(du)
    };
    for k in 0..=du {
        let v = f64::from(a.y) + gradient * f64::from(k);
        let floor = v.floor();
        let f = (v - floor) as f32;
        let (u, v) = (a.x + k, floor as i32);
        sink(swap(IVec2::new(u, v)), 1.0 - f);
        if f > 0.0 {
            sink(swap(IVec2::new(u, v + 1)), f);
        }
    }
}

/// The hairline from pixel centre to pixel centre, black, anti-aliased.
fn stroke_hairline(pixmap: &mut Pixmap, from: DVec2, to: DVec2) {
    let mut path = PathBuilder::new();
    path.move_to(from.x as f32, from.y as f32);
    path.line_to(to.x as f32, to.y as f32);
    // A zero-length path has no segment, and tiny-skia draws nothing for it.
    let Some(path) = path.finish() else {
        return;
    };
    let mut paint = Paint::default();
    paint.set_color_rgba8(0, 0, 0, 255);
    paint.anti_alias = true;
    let stroke = Stroke {
        width: 0.0,
        ..Stroke::default()
    };
    pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
}

fn tiny_skia_pixels(from: IVec2, to: IVec2, out: &mut Vec<(IVec2, f32)>) {
    const MARGIN: i32 = 2;
    let origin = from.min(to) - IVec2::splat(MARGIN);
    let size = (from - to).abs() + IVec2::splat(2 * MARGIN + 1);
    let Some(mut pixmap) = Pixmap::new(size.x as u32, size.y as u32) else {
        return;
    };
    let centre = |p: IVec2| (p - origin).as_dvec2() + DVec2::splat(0.5);
    stroke_hairline(&mut pixmap, centre(from), centre(to));
    let width = size.x as usize;
    for (i, px) in pixmap.pixels().iter().enumerate() {
        if px.alpha() > 0 {
            let p = IVec2::new((i % width) as i32, (i / width) as i32) + origin;
            out.push((p, f32::from(px.alpha()) / 255.0));
        }
    }
}

/// The distance from `p` to the segment `a–b`.
fn distance_to_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let t = if ab == DVec2::ZERO {
        0.0
    } else {
        ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0)
    };
    p.distance(a + t * ab)
}

/// The error of one segment's pixels against the ideal segment and the midpoint set.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LineError {
    /// The largest distance of a lit pixel's centre from the segment, pixels.
    pub max_distance: f64,
    /// Σ coverage · distance over the lit pixels.
    pub weighted_distance: f64,
    /// Σ coverage.
    pub coverage: f64,
    /// Pixels in exactly one of (coverage ≥ ½) and the midpoint set.
    pub differing_pixels: u64,
}

impl LineError {
    /// Measures `pixels` (as [`LineVariant::pixels`] gives them) for `from → to`.
    pub fn of(from: IVec2, to: IVec2, pixels: &[(IVec2, f32)]) -> LineError {
        let (a, b) = (from.as_dvec2(), to.as_dvec2());
        let mut e = LineError::default();
        let mut strong: Vec<(i32, i32)> = Vec::with_capacity(pixels.len());
        for &(p, c) in pixels.iter().filter(|(_, c)| *c > 0.0) {
            let d = distance_to_segment(p.as_dvec2(), a, b);
            e.max_distance = e.max_distance.max(d);
            e.weighted_distance += f64::from(c) * d;
            e.coverage += f64::from(c);
            if c >= 0.5 {
                strong.push((p.x, p.y));
            }
        }
        let mut midpoint: Vec<(i32, i32)> = LineTrace::new(from, to, TieRule::Symmetric)
            .steps()
            .map(|s| (s.pixel.x, s.pixel.y))
            .collect();
        e.differing_pixels = symmetric_difference(&mut strong, &mut midpoint);
        e
    }

    /// Adds another segment's error to this total.
    fn add(&mut self, other: &LineError) {
        self.max_distance = self.max_distance.max(other.max_distance);
        self.weighted_distance += other.weighted_distance;
        self.coverage += other.coverage;
        self.differing_pixels += other.differing_pixels;
    }
}

/// The number of distinct elements in exactly one of `a` and `b` (both are sorted here).
fn symmetric_difference(a: &mut Vec<(i32, i32)>, b: &mut Vec<(i32, i32)>) -> u64 {
    for v in [&mut *a, &mut *b] {
        v.sort_unstable();
        v.dedup();
    }
    let (mut i, mut j, mut only) = (0, 0, 0u64);
    while i < a.len() && j < b.len() {
        match a[i].cmp(&b[j]) {
            std::cmp::Ordering::Less => (only, i) = (only + 1, i + 1),
            std::cmp::Ordering::Greater => (only, j) = (only + 1, j + 1),
            std::cmp::Ordering::Equal => (i, j) = (i + 1, j + 1),
        }
    }
    only + (a.len() - i) as u64 + (b.len() - j) as u64
}

/// The segments of the workload: `count` random pairs of endpoints in the frame.
pub fn segments(count: usize, seed: u64) -> Vec<(IVec2, IVec2)> {
    let mut g = SplitMix64::new(seed);
    let mut point = || IVec2::new(g.below(FRAME) as i32, g.below(FRAME) as i32);
    (0..count).map(|_| (point(), point())).collect()
}

pub(super) fn offers(quick: bool) -> Vec<Offer> {
    LineVariant::ALL
        .into_iter()
        .map(|variant| Offer::new(variant.name(), Preparing::new(variant, quick)))
        .collect()
}

/// Segments whose error one preparation step measures: tiny-skia's are read from a pixmap of
/// the segment's bounding box, up to a million pixels each, and all of them in one step would
/// outlast a browser's frame.
const SEGMENTS_PER_STEP: usize = 10;

/// A variant on its segments, its error measured [`SEGMENTS_PER_STEP`] segments a step.
struct Preparing {
    variant: LineVariant,
    segments: Vec<(IVec2, IVec2)>,
    measured: usize,
    total: LineError,
}

impl Preparing {
    fn new(variant: LineVariant, quick: bool) -> Preparing {
        Preparing {
            variant,
            segments: segments(if quick { 100 } else { 1000 }, 0x11_2e5),
            measured: 0,
            total: LineError::default(),
        }
    }

    /// The variant, timed on the segments, once every error is in.
    fn variant(&mut self) -> Option<Variant> {
        let (variant, segments) = (self.variant, std::mem::take(&mut self.segments));
        let items: u64 = segments
            .iter()
            .map(|&(a, b)| LineTrace::new(a, b, TieRule::Symmetric).pixel_count())
            .sum();
        let total = &self.total;
        let mean = if total.coverage > 0.0 {
            total.weighted_distance / total.coverage
        } else {
            0.0
        };
        let error = vec![
            ("max_distance", total.max_distance),
            ("mean_distance", mean),
            ("differing_pixels", total.differing_pixels as f64),
        ];
        let name = variant.name();
        Some(if variant == LineVariant::TinySkia {
            let mut pixmap = Pixmap::new(FRAME, FRAME)?;
            let centre = |p: IVec2| p.as_dvec2() + DVec2::splat(0.5);
            Variant::new(name, items, error, move || {
                for &(a, b) in &segments {
                    stroke_hairline(&mut pixmap, centre(a), centre(b));
                }
                pixmap.pixels()[0].alpha()
            })
        } else {
            Variant::new(name, items, error, move || {
                let mut sum = 0u32;
                for &(a, b) in &segments {
                    variant.plot(a, b, &mut |p, c| {
                        sum = sum.wrapping_add((p.x ^ p.y) as u32 ^ c.to_bits())
                    });
                }
                sum
            })
        })
    }
}

impl Task for Preparing {
    type Output = Option<Variant>;

    fn step(&mut self) -> Step<Option<Variant>> {
        let end = (self.measured + SEGMENTS_PER_STEP).min(self.segments.len());
        for &(a, b) in &self.segments[self.measured..end] {
            self.total
                .add(&LineError::of(a, b, &self.variant.pixels(a, b)));
        }
        self.measured = end;
        if end < self.segments.len() {
            Step::Pending(end as f32 / self.segments.len() as f32)
        } else {
            Step::Done(self.variant())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wu_coverage_sums_to_one_per_column() {
        let pixels = LineVariant::Wu.pixels(IVec2::new(0, 0), IVec2::new(10, 3));
        for x in 0..=10 {
            let sum: f32 = pixels
                .iter()
                .filter(|(p, _)| p.x == x)
                .map(|(_, c)| c)
                .sum();
            assert!((sum - 1.0).abs() < 1e-6, "column {x}: {sum}");
        }
    }

    #[test]
    fn slope_intercept_leaves_gaps_on_steep_lines() {
        let steep = LineVariant::SlopeIntercept.pixels(IVec2::ZERO, IVec2::new(2, 20));
        assert_eq!(steep.len(), 3);
        let e = LineError::of(IVec2::ZERO, IVec2::new(2, 20), &steep);
        assert_eq!(e.differing_pixels, 21 - 3);
    }

    #[test]
    fn distance_to_a_segment_clamps_to_its_ends() {
        let (a, b) = (DVec2::ZERO, DVec2::new(4.0, 0.0));
        assert_eq!(distance_to_segment(DVec2::new(2.0, 3.0), a, b), 3.0);
        assert_eq!(distance_to_segment(DVec2::new(7.0, 4.0), a, b), 5.0);
        assert_eq!(distance_to_segment(DVec2::new(1.0, 1.0), a, a), 2f64.sqrt());
    }
}
