//! Bands of rows and the threads that render them; every difference between the desktop and a
//! browser tab in the renderer is here.
//!
//! A frame is rendered in two passes per band of rows: the first rasterizes the band's
//! triangles into the visibility buffer (a re-shade skips it), the second shades each covered
//! pixel once. Each row is rendered on its own, so the pixels never depend on the bands.
//! Natively the bands, eight per thread, sit in one queue that each thread takes the next band
//! from, so a core slowed by other programs does fewer bands instead of holding the frame back.
//!
//! The renderer's threads are rayon's pool, which waits for the next frame instead of ending
//! with this one: a render step runs on one of its threads ([`on_render_threads`]), and the
//! halves ([`both`]) and the bands hand work to the others. Starting a thread costs about
//! 45 µs here, a hand-off between the pool's waiting threads a few. A browser tab has no
//! threads: everything runs where it is called, and a step renders a few rows at a time.

use super::counters::Counters;
use super::front::Geometry;
use super::setup::Lighting;
use super::shade::{KeptRows, Pixels};
use super::visibility::Run;

/// Below this many items, a second thread costs more than it saves.
pub(super) const PARALLEL_ITEMS: usize = 2048;

/// `a()` and `b()`: natively on two of the renderer's threads when there are `n` items (at
/// least [`PARALLEL_ITEMS`]), else one after the other on this one (a browser tab has no
/// threads). Either way the same results; a panic in either is the caller's.
pub(super) fn both<A: Send, B: Send>(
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
pub(super) fn halves<T: Send>(n: usize, work: impl Fn(usize, usize) -> T + Sync) -> (T, T) {
    let mid = n / 2;
    both(n, || work(0, mid), || work(mid, n))
}

/// Runs `f` natively on one of the renderer's threads (rayon's pool, whose threads wait for
/// the next frame instead of ending with this one): a frame's hand-offs between them then
/// cost a few microseconds, where starting a thread costs about 45. In a browser tab, here.
pub(super) fn on_render_threads<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    #[cfg(not(target_arch = "wasm32"))]
    return rayon::scope(|_| f());
    #[cfg(target_arch = "wasm32")]
    f()
}

/// Rows a step of a render renders: natively every row, in parallel bands; in a browser tab
/// (one thread) `None`, rows a few at a time until the step's time is up.
pub(super) fn rows_per_step(height: u32) -> Option<usize> {
    if cfg!(target_arch = "wasm32") {
        None
    } else {
        Some(height as usize)
    }
}

/// A band's share of the visibility buffer: the borrowed side of [`super::task::Seen`].
pub(super) enum SeenRows<'a> {
    /// Made by this frame: rasterize into these rows' runs (through the depth-tested scan's
    /// triangle seen and depth of each pixel, empty without one), then shade.
    Made(&'a mut [Vec<Run>], &'a mut [u32], &'a mut [f32]),
    /// Reused from an earlier frame: shade from the runs it found.
    Reused(&'a [Vec<Run>]),
}

/// One band of rows: its pixels, what they show, and the light factors it keeps or reuses.
pub(super) struct Band<'a> {
    pub(super) pixels: Pixels<'a>,
    pub(super) seen: SeenRows<'a>,
    pub(super) kept: KeptRows<'a>,
}

/// One band: rasterized first when its visibility is made now, then shaded.
fn band(geometry: &Geometry, lighting: &Lighting, band: Band, c: &mut Counters) {
    let Band { pixels, seen, kept } = band;
    let runs: &[Vec<Run>] = match seen {
        SeenRows::Made(runs, seen, depth) => {
            geometry.rasterize(pixels.y0, runs, (seen, depth), c);
            runs
        }
        SeenRows::Reused(runs) => runs,
    };
    lighting.shade(geometry, pixels, runs, kept, c);
}

/// Threads and rows per band for `height` rows.
#[cfg(not(target_arch = "wasm32"))]
fn band_rows(height: usize) -> (usize, usize) {
    let threads = rayon::current_num_threads().clamp(1, 8);
    // Eight bands a thread, so that the threads' shares even out as they take them.
    let band = height.div_ceil(threads * 8).max(8);
    (threads, band)
}

/// Renders `rows` (as many as its overflow flags hold), in parallel bands or all on this
/// thread (the same bands either way, so the same pixels).
#[cfg(not(target_arch = "wasm32"))]
pub(super) fn run_bands(
    geometry: &Geometry,
    lighting: &Lighting,
    rows: Band,
    parallel: bool,
) -> Counters {
    let w = geometry.width as usize;
    let Band { pixels, seen, kept } = rows;
    let (threads, band_height) = band_rows(pixels.overflow.len() / w);
    let threads = if parallel { threads } else { 1 };
    let n = band_height * w;
    let seen_bands: Vec<SeenRows> = match seen {
        SeenRows::Made(runs, seen, depth) => {
            // Without a depth test there is no per-pixel scratch: every band gets none.
            let (mut seen, mut depth) = (seen.chunks_mut(n), depth.chunks_mut(n));
            runs.chunks_mut(band_height)
                .map(|r| {
                    let scratch = (seen.next(), depth.next());
                    SeenRows::Made(
                        r,
                        scratch.0.unwrap_or_default(),
                        scratch.1.unwrap_or_default(),
                    )
                })
                .collect()
        }
        SeenRows::Reused(runs) => runs.chunks(band_height).map(SeenRows::Reused).collect(),
    };
    let count = seen_bands.len();
    let bands: Vec<Band> = pixels
        .rgba
        .chunks_mut(n * 4)
        .zip(pixels.overflow.chunks_mut(n))
        .zip(seen_bands)
        .zip(kept_bands(kept, n * lighting.factor_count, count))
        .enumerate()
        .map(|(i, (((rgba, overflow), seen), kept))| Band {
            pixels: Pixels {
                y0: pixels.y0 + i * band_height,
                rgba,
                overflow,
            },
            seen,
            kept,
        })
        .collect();
    // Each thread takes the next band when it finishes one: a core that other programs slow
    // down does fewer bands instead of holding the frame back.
    let queue = std::sync::Mutex::new(bands.into_iter());
    let work = || {
        let mut c = Counters::default();
        // The lock is held only to take a band, so a band that panics leaves the queue to the
        // other threads.
        while let Some(next) = queue.lock().ok().and_then(|mut q| q.next()) {
            band(geometry, lighting, next, &mut c);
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

/// Consecutive shares of `per_band` light factors, `count` of them.
#[cfg(not(target_arch = "wasm32"))]
fn kept_bands(kept: KeptRows, per_band: usize, count: usize) -> Vec<KeptRows> {
    match kept {
        KeptRows::Unused => (0..count).map(|_| KeptRows::Unused).collect(),
        KeptRows::Made(f) => f.chunks_mut(per_band).map(KeptRows::Made).collect(),
        KeptRows::Reused(f) => f.chunks(per_band).map(KeptRows::Reused).collect(),
    }
}

/// In a browser tab there are no threads: the rows are one band.
#[cfg(target_arch = "wasm32")]
pub(super) fn run_bands(
    geometry: &Geometry,
    lighting: &Lighting,
    rows: Band,
    _parallel: bool,
) -> Counters {
    let mut total = Counters::default();
    if !rows.pixels.overflow.is_empty() {
        band(geometry, lighting, rows, &mut total);
    }
    total
}
