//! Our midpoint line and circle against the peer crates on the same workloads, in ns per pixel,
//! with a floor: the same number of byte writes to precomputed addresses.
//!
//! Every adapter draws opaque pixels into a frame held in memory: an 8-bit grey image for ours,
//! `line_drawing`, `bresenham`, `imageproc` and `embedded-graphics` (through a minimal
//! `DrawTarget` that stores each pixel), and a tiny-skia `Pixmap` for tiny-skia's aliased
//! hairline. Before timing, each adapter's distinct pixels are counted item by item and checked
//! against ours (lines: at most one pixel per line apart, since `bresenham` leaves out the last
//! endpoint; circles: within 25 %), so none can win by drawing less; the throughput of each
//! benchmark is its own count, so the figures are ns per pixel actually drawn.
//!
//! After criterion's groups, a side-by-side pass times every contender once per round, in an
//! order rotated from round to round, and reports medians and within-round ratios: on a shared
//! machine that drifts, those ratios are what stays put.
//!
//! Run: `cargo bench --no-default-features --bench peers` (about three minutes), or only the
//! side-by-side ratios (about 30 s): `cargo bench --no-default-features --bench peers --
//! side-by-side`.

use std::convert::Infallible;
use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, Throughput, criterion_group};
use embedded_graphics::pixelcolor::BinaryColor;
use embedded_graphics::prelude::{DrawTarget, OriginDimensions, Point, Primitive, Size};
use embedded_graphics::primitives::{Circle, Line, PrimitiveStyle};
use embedded_graphics::{Drawable, Pixel};
use glam::IVec2;
use image::{GrayImage, Luma};
use rasterlab::accuracy::lines::segments;
use rasterlab::random::SplitMix64;
use rasterlab::raster::circle::{CircleTrace, CircleVariant, draw_circle};
use rasterlab::raster::line::{TieRule, draw_line};
use tiny_skia::{Paint, PathBuilder, Pixmap, Stroke, Transform};

/// The frame's side: room for the circle of radius 512 around its centre.
const SIDE: u32 = 1040;
const CENTRE: IVec2 = IVec2::new(520, 520);

/// One item of a workload.
#[derive(Clone, Copy, Debug)]
enum Item {
    Line(IVec2, IVec2),
    Circle(i64),
}

impl Item {
    /// The pixels the item can touch, inclusive corners.
    fn bounds(self) -> (IVec2, IVec2) {
        match self {
            Item::Line(a, b) => (a.min(b), a.max(b)),
            Item::Circle(r) => (CENTRE - r as i32 - 1, CENTRE + r as i32 + 1),
        }
    }

    /// Our pixels, in drawing order.
    fn ours(self, sink: &mut impl FnMut(IVec2)) {
        match self {
            Item::Line(a, b) => draw_line(a, b, TieRule::Symmetric, sink),
            Item::Circle(r) => {
                // Radii here are 1–512, always valid.
                let trace = CircleTrace::clamped(CENTRE, r, CircleVariant::Integer);
                draw_circle(&trace, sink)
            }
        }
    }
}

fn random_lines() -> Vec<Item> {
    segments(256, 0x9ee5)
        .into_iter()
        .map(|(a, b)| Item::Line(a, b))
        .collect()
}

fn short_lines() -> Vec<Item> {
    let mut g = SplitMix64::new(0x5407);
    (0..4096)
        .map(|_| {
            let a = IVec2::new(16 + g.below(992) as i32, 16 + g.below(992) as i32);
            let d = IVec2::new(g.below(31) as i32 - 15, g.below(31) as i32 - 15);
            Item::Line(a, a + d)
        })
        .collect()
}

fn long_lines() -> Vec<Item> {
    let mut g = SplitMix64::new(0x1009);
    (0..256)
        .map(|_| {
            let (s, c) = (g.next_f64() * std::f64::consts::TAU).sin_cos();
            let half = glam::DVec2::new(c, s) * 500.0;
            let centre = IVec2::splat(512).as_dvec2();
            Item::Line(
                (centre - half).round().as_ivec2(),
                (centre + half).round().as_ivec2(),
            )
        })
        .collect()
}

fn circles() -> Vec<Item> {
    (1..=512).map(Item::Circle).collect()
}

/// Where a drawing lands, so that distinct pixels can be counted and cleared per item.
trait Frame {
    /// Distinct pixels drawn inside `bounds`, which are then cleared.
    fn take_count(&mut self, bounds: (IVec2, IVec2)) -> u64;
    /// Something that depends on the drawing, for `black_box`.
    fn probe(&self) -> u8;
}

impl Frame for GrayImage {
    fn take_count(&mut self, (lo, hi): (IVec2, IVec2)) -> u64 {
        let (lo, hi) = (lo.max(IVec2::ZERO), hi.min(IVec2::splat(SIDE as i32 - 1)));
        let mut count = 0;
        for y in lo.y..=hi.y {
            for x in lo.x..=hi.x {
                let p = self.get_pixel_mut(x as u32, y as u32);
                count += u64::from(p.0[0] != 0);
                p.0[0] = 0;
            }
        }
        count
    }

    fn probe(&self) -> u8 {
        self.as_raw()[SIDE as usize * 520 + 520]
    }
}

impl Frame for Pixmap {
    fn take_count(&mut self, (lo, hi): (IVec2, IVec2)) -> u64 {
        let (lo, hi) = (lo.max(IVec2::ZERO), hi.min(IVec2::splat(SIDE as i32 - 1)));
        let width = self.width() as usize;
        let data = self.data_mut();
        let mut count = 0;
        for y in lo.y..=hi.y {
            for x in lo.x..=hi.x {
                let i = 4 * (y as usize * width + x as usize);
                count += u64::from(data[i + 3] != 0);
                data[i..i + 4].fill(0);
            }
        }
        count
    }

    fn probe(&self) -> u8 {
        self.data()[3]
    }
}

/// embedded-graphics' target: the grey image, one byte per pixel.
struct EgTarget(GrayImage);

impl OriginDimensions for EgTarget {
    fn size(&self) -> Size {
        Size::new(SIDE, SIDE)
    }
}

impl DrawTarget for EgTarget {
    type Color = BinaryColor;
    type Error = Infallible;

    fn draw_iter<I: IntoIterator<Item = Pixel<BinaryColor>>>(
        &mut self,
        pixels: I,
    ) -> Result<(), Infallible> {
        let raw: &mut [u8] = &mut self.0;
        for Pixel(p, c) in pixels {
            if (0..SIDE as i32).contains(&p.x) && (0..SIDE as i32).contains(&p.y) {
                raw[p.y as usize * SIDE as usize + p.x as usize] = if c.is_on() { 255 } else { 0 };
            }
        }
        Ok(())
    }
}

impl Frame for EgTarget {
    fn take_count(&mut self, bounds: (IVec2, IVec2)) -> u64 {
        self.0.take_count(bounds)
    }

    fn probe(&self) -> u8 {
        self.0.probe()
    }
}

/// One opaque pixel. Adapters borrow the frame's bytes once per item, as the floor does, so
/// that the slice stays in registers instead of being reloaded from the image after each store.
fn put(raw: &mut [u8], p: IVec2) {
    raw[p.y as usize * SIDE as usize + p.x as usize] = 255;
}

fn grey() -> GrayImage {
    GrayImage::new(SIDE, SIDE)
}

/// tiny-skia's aliased hairline (stroke width 0) through pixel centres.
struct Skia {
    pixmap: Pixmap,
    paint: Paint<'static>,
    stroke: Stroke,
}

impl Skia {
    fn new() -> Skia {
        let mut paint = Paint::default();
        paint.set_color_rgba8(255, 255, 255, 255);
        paint.anti_alias = false;
        Skia {
            pixmap: Pixmap::new(SIDE, SIDE).expect("a valid size"),
            paint,
            stroke: Stroke {
                width: 0.0,
                ..Stroke::default()
            },
        }
    }

    fn draw(&mut self, item: Item) {
        let path = match item {
            Item::Line(a, b) => {
                let mut path = PathBuilder::new();
                path.move_to(a.x as f32 + 0.5, a.y as f32 + 0.5);
                path.line_to(b.x as f32 + 0.5, b.y as f32 + 0.5);
                path.finish()
            }
            Item::Circle(r) => {
                PathBuilder::from_circle(CENTRE.x as f32 + 0.5, CENTRE.y as f32 + 0.5, r as f32)
            }
        };
        if let Some(path) = path {
            self.pixmap.stroke_path(
                &path,
                &self.paint,
                &self.stroke,
                Transform::identity(),
                None,
            );
        }
    }
}

impl Frame for Skia {
    fn take_count(&mut self, bounds: (IVec2, IVec2)) -> u64 {
        self.pixmap.take_count(bounds)
    }

    fn probe(&self) -> u8 {
        self.pixmap.probe()
    }
}

/// One implementation on one workload: its pixel count and a pass that draws every item once.
struct Contender<'a> {
    name: &'static str,
    pixels: u64,
    pass: Box<dyn FnMut() -> u8 + 'a>,
}

/// Counts `draw`'s pixels item by item and checks them against ours, so that no contender can
/// win by drawing less, then wraps the drawing as a pass over all items into its own frame.
fn contender<'a, F: Frame + 'a>(
    name: &'static str,
    items: &'a [Item],
    ours: u64,
    mut frame: F,
    draw: impl Fn(&mut F, Item) + 'a,
) -> Contender<'a> {
    let mut count = 0;
    for &item in items {
        draw(&mut frame, item);
        count += frame.take_count(item.bounds());
    }
    let lines = items.iter().filter(|i| matches!(i, Item::Line(..))).count() as u64;
    let ok = if lines > 0 {
        count.abs_diff(ours) <= lines
    } else {
        count.abs_diff(ours) * 4 <= ours
    };
    assert!(ok, "{name} drew {count} pixels where ours drew {ours}");
    Contender {
        name,
        pixels: count,
        pass: Box::new(move || {
            for &item in items {
                draw(&mut frame, item);
            }
            frame.probe()
        }),
    }
}

/// The floor: our pixels' addresses, precomputed, written in the same order.
fn floor(items: &[Item]) -> Contender<'static> {
    let mut addresses = Vec::new();
    for &item in items {
        item.ours(&mut |p| addresses.push(p.y as usize * SIDE as usize + p.x as usize));
    }
    let mut frame = grey();
    Contender {
        name: FLOOR,
        pixels: addresses.len() as u64,
        pass: Box::new(move || {
            let raw: &mut [u8] = &mut frame;
            for &a in &addresses {
                raw[a] = 255;
            }
            raw[0]
        }),
    }
}

const OURS: &str = "rasterlab";
const FLOOR: &str = "floor (precomputed writes)";

/// Every contender on the workload, ours first and the floor last.
fn contenders(items: &[Item]) -> Vec<Contender<'_>> {
    let mut ours = 0;
    let mut frame = grey();
    for &item in items {
        item.ours(&mut |p| put(&mut frame, p));
        ours += frame.take_count(item.bounds());
    }
    let mut all = vec![contender(OURS, items, ours, grey(), |f, item| {
        let raw: &mut [u8] = f;
        item.ours(&mut |p| put(raw, p))
    })];
    if matches!(items[0], Item::Line(..)) {
        all.push(contender("line_drawing", items, ours, grey(), |f, item| {
            if let Item::Line(a, b) = item {
                let raw: &mut [u8] = f;
                for (x, y) in line_drawing::Bresenham::new((a.x, a.y), (b.x, b.y)) {
                    put(raw, IVec2::new(x, y));
                }
            }
        }));
        all.push(contender("bresenham", items, ours, grey(), |f, item| {
            if let Item::Line(a, b) = item {
                let raw: &mut [u8] = f;
                let (a, b) = ((a.x as isize, a.y as isize), (b.x as isize, b.y as isize));
                for (x, y) in bresenham::Bresenham::new(a, b) {
                    put(raw, IVec2::new(x as i32, y as i32));
                }
            }
        }));
    }
    all.push(contender(
        "imageproc",
        items,
        ours,
        grey(),
        |f, item| match item {
            Item::Line(a, b) => imageproc::drawing::draw_line_segment_mut(
                f,
                (a.x as f32, a.y as f32),
                (b.x as f32, b.y as f32),
                Luma([255]),
            ),
            Item::Circle(r) => imageproc::drawing::draw_hollow_circle_mut(
                f,
                (CENTRE.x, CENTRE.y),
                r as i32,
                Luma([255]),
            ),
        },
    ));
    let style = PrimitiveStyle::with_stroke(BinaryColor::On, 1);
    all.push(contender(
        "embedded-graphics",
        items,
        ours,
        EgTarget(grey()),
        move |f, item| {
            let _ = match item {
                Item::Line(a, b) => Line::new(Point::new(a.x, a.y), Point::new(b.x, b.y))
                    .into_styled(style)
                    .draw(f),
                Item::Circle(r) => {
                    let top_left = Point::new(CENTRE.x - r as i32, CENTRE.y - r as i32);
                    Circle::new(top_left, 2 * r as u32 + 1)
                        .into_styled(style)
                        .draw(f)
                }
            };
        },
    ));
    all.push(contender(
        "tiny-skia",
        items,
        ours,
        Skia::new(),
        |f, item| f.draw(item),
    ));
    all.push(floor(items));
    all
}

/// The workloads, each with its title.
fn workloads() -> [(&'static str, Vec<Item>); 4] {
    [
        ("lines, 256 random in 1024²", random_lines()),
        ("lines, 4096 short (< 16 px)", short_lines()),
        ("lines, 256 long (1000 px)", long_lines()),
        ("circles, radius 1 to 512", circles()),
    ]
}

fn peers(c: &mut Criterion) {
    for (title, items) in workloads() {
        let mut group = c.benchmark_group(title);
        for mut contender in contenders(&items) {
            group.throughput(Throughput::Elements(contender.pixels));
            group.bench_function(contender.name, |b| b.iter(|| black_box((contender.pass)())));
        }
        group.finish();
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(20);
    targets = peers
}

/// Rounds of the side-by-side pass: enough for a median that one busy spell cannot move.
const ROUNDS: usize = 21;

/// The ratios, measured so that the machine's noise cancels: each round times every contender
/// once, in an order rotated from round to round, and the ratios are taken within the round
/// before the median is taken across rounds. A slow spell then slows a whole round, not one
/// contender.
fn side_by_side(rounds: usize) {
    if rounds == 1 {
        println!("\nSide by side, one round: a check that every pass runs, not a measurement");
    } else {
        println!("\nSide by side: ns per pixel drawn, medians of {rounds} interleaved rounds");
    }
    for (title, items) in workloads() {
        let mut all = contenders(&items);
        let passes = passes_for(&mut all[0]);
        let mut ns = vec![Vec::with_capacity(rounds); all.len()];
        for round in 0..rounds {
            for k in 0..all.len() {
                let i = (k + round) % all.len();
                let c = &mut all[i];
                let start = Instant::now();
                for _ in 0..passes {
                    black_box((c.pass)());
                }
                let elapsed = start.elapsed().as_nanos() as f64;
                ns[i].push(elapsed / (passes * c.pixels) as f64);
            }
        }
        let medians: Vec<String> = all
            .iter()
            .zip(&ns)
            .map(|(c, ns)| format!("{} {:.2}", c.name, median(ns)))
            .collect();
        println!("{title} ({} px)\n  {}", all[0].pixels, medians.join(" · "));
        let floor = all.len() - 1;
        // The fastest peer has the lowest median; ratios are taken within each round.
        let fastest = (1..floor)
            .min_by(|&a, &b| median(&ns[a]).total_cmp(&median(&ns[b])))
            .expect("every workload has peers");
        let ratio = |other: usize| -> f64 {
            median(
                &(0..rounds)
                    .map(|r| ns[other][r] / ns[0][r])
                    .collect::<Vec<_>>(),
            )
        };
        println!(
            "  fastest peer {} ÷ ours: {:.2}×   ours ÷ floor: {:.2}×",
            all[fastest].name,
            ratio(fastest),
            1.0 / ratio(floor),
        );
    }
}

/// Passes of `c` that take about 5 ms, so a round's timings stand above the clock's resolution.
fn passes_for(c: &mut Contender<'_>) -> u64 {
    let start = Instant::now();
    black_box((c.pass)());
    let once = start.elapsed().as_secs_f64().max(1e-7);
    (0.005 / once).ceil().clamp(1.0, 1000.0) as u64
}

fn median(values: &[f64]) -> f64 {
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted[sorted.len() / 2]
}

/// Criterion's benchmarks, then the side-by-side ratios. Under `cargo test` (no `--bench`) the
/// side-by-side pass runs one round, so the adapters and their pixel checks are exercised.
fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let filtered = args.iter().any(|a| !a.starts_with('-'));
    if args.iter().any(|a| a == "--bench") {
        if !filtered || args.iter().any(|a| a == "side-by-side") {
            side_by_side(ROUNDS);
        }
    } else {
        side_by_side(1);
    }
}
