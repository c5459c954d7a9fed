//! Bands of rows and the threads that render them; every difference between the desktop and a
//! browser tab in the renderer is here.
//!
//! A frame is rendered in two passes per band of rows: the first rasterizes the band's
//! triangles into the visibility buffer (a re-shade skips it), the second shades each covered
//! pixel once. Each row is rendered on its own, so the pixels never depend on the bands.
//! Natively the bands, eight per thread, sit in one queue that each thread takes the next band
//! from, so a core slowed by other programs does fewer bands instead of holding the frame back.
//!
//! **The caller works.** The thread that asks for a frame renders it itself, with helper
//! threads taking only what they can start at once: natively the asking thread is the first
//! of its own rayon pool ([`on_render_threads`]), so the halves ([`both`]) and the bands it
//! offers stay in its own queue until a running helper takes them, and whatever no helper has
//! taken when it gets there it does itself. A frame therefore never waits for the scheduler to
//! wake a thread: on a machine whose cores are busy with other programs (a build, a browser, a
//! video call), a frame handed to sleeping threads would wait for the next scheduler tick, 4 to
//! 8 ms, however little work it held. The pool is made when a thread first renders in parallel
//! and kept for the thread's life (its helpers wait for the next frame instead of ending with
//! this one: starting a thread costs about 45 µs here), so the threads that render should be
//! long-lived: the CLI's and the bench's main thread, the app's one render thread. A browser
//! tab has no threads: everything runs where it is called, and a step renders a few rows at a
//! time.

use super::counters::Counters;
use super::front::Geometry;
use super::setup::Lighting;
use super::shade::{KeptRows, Pixels};
use super::visibility::Run;

/// Below this many items, a second thread costs more than it saves.
pub(super) const PARALLEL_ITEMS: usize = 2048;

/// `a()` and `b()`: natively on this thread and a helper when there are `n` items (at least
/// [`PARALLEL_ITEMS`]) and this thread renders in parallel ([`on_render_threads`]), else one
/// after the other here (a browser tab has no threads). Either way the same results; a panic
/// in either is the caller's.
pub(super) fn both<A: Send, B: Send>(
    n: usize,
    a: impl FnOnce() -> A + Send,
    b: impl FnOnce() -> B + Send,
) -> (A, B) {
    if n >= PARALLEL_ITEMS && threads() > 1 {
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

#[cfg(not(target_arch = "wasm32"))]
thread_local! {
    /// This thread's pool, with it as the first thread (see the module's notes); `None` if no
    /// helper thread could be started, and then it renders alone.
    static POOL: Option<rayon::ThreadPool> = {
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get().min(8));
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .thread_name(|i| format!("rasterlab-render-{i}"))
            .use_current_thread()
            .build()
            .ok()
    };
}

/// Runs `f` with this thread rendering in parallel: natively as the first thread of its own
/// pool, made on the first call; in a browser tab as it is.
pub(super) fn on_render_threads<R>(f: impl FnOnce() -> R) -> R {
    #[cfg(not(target_arch = "wasm32"))]
    if rayon::current_thread_index().is_none() {
        POOL.with(|_| ());
    }
    f()
}

/// The threads a frame's work is shared among: this thread's pool's (including it), 1 outside
/// [`on_render_threads`] and in a browser tab.
fn threads() -> usize {
    #[cfg(not(target_arch = "wasm32"))]
    if rayon::current_thread_index().is_some() {
        return rayon::current_num_threads();
    }
    1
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
    let threads = threads().clamp(1, 8);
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
    // A band panicking would be a bug in this module: it is the caller's panic too. The
    // helpers' shares wait in this thread's queue for a running helper to take them; one still
    // there when this thread has no band left is run here, finds the queue empty and ends.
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
