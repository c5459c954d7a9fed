//! The cost of accuracy: every lesson's variants run on the same generated input, timed, and
//! compared with an exact (or high-precision) reference, so that what a cheaper variant loses is
//! visible beside what it saves.
//!
//! One module per topic ([`lines`], [`circles`], [`transforms`], [`shading`], [`colour`],
//! [`halftone`]); each turns its variants into [`Row`]s of the same shape, which the app's
//! lesson, the `rasterlab bench` command and the benches share.
//!
//! **Method.** Each topic builds its input from a fixed seed ([`crate::random::SplitMix64`]), so
//! every variant and every run sees the same data. A variant is run once to compute its error; then
//! its [`Timer`] runs it once more untimed (warm-up: first-call initialisation, thread start-up,
//! caches), finds how many runs make a batch of at least [`sample_ns`] (1 ms, or 100 of a coarse
//! clock's ticks), and times many such batches (`quick`: 15; otherwise 45; the lesson's
//! readout: 9). A row reports the lower quartile, fastest and slowest sample, per item, with the
//! number of samples and runs, and the clock's measured resolution. The lower quartile, of short
//! samples, because on a busy machine (a student's laptop with a browser and a video call) other
//! programs take the core from the timed thread for milliseconds at a time: they lengthen the
//! samples they interrupt, often most of them, while a short sample often runs whole between two
//! interruptions; the quarter of the samples least slowed says what the work itself costs. Where the platform
//! has one, the samples are also timed on the thread's own CPU clock ([`clock`]), which other
//! programs do not advance. Two rows whose min–max intervals overlap are tied: [`speed_ranks`]
//! gives them the same place and [`pareto_front`] does not let either dominate the other on
//! time. The times vary with the machine and (less) with its load; the errors are
//! deterministic.
//!
//! **Invariant.** Every error value is finite and non-negative (counts are whole numbers stored
//! as `f64`), and rows come out in a fixed order per topic.
//!
//! **Steps.** A measurement is a [`Measurement`] task (see [`crate::work`]) whose steps are
//! short: preparing a variant, its warm-up, or one timed batch. Each topic offers its variants
//! as [`Offer`]s that build their own input, so a variant's timing can stop between two samples
//! and go on at the next step: on a background thread natively, between the frames of a browser
//! tab, where a step must fit in a frame. [`measure`] runs it to the end, stopping, with `None`,
//! as soon as its callback returns `false`.

pub mod circles;
pub mod clock;
pub mod colour;
pub mod halftone;
pub mod lines;
pub mod shading;
pub mod transforms;

use std::fmt::Write as _;
use std::hint::black_box;

use serde::{Serialize, Serializer};

pub use clock::Clock;
use clock::resolution_ns;

use crate::work::{self, Step, Task};

/// One variant's measurement.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Row {
    /// The topic's [`Topic::name`].
    pub topic: &'static str,
    /// The variant, named as the lessons name it (e.g. a circle variant's `cli_name`).
    pub variant: String,
    /// Items in one run of the workload, in the topic's [`Topic::item_unit`].
    pub items: u64,
    /// Wall-clock nanoseconds per item: the samples' lower quartile (see the module's notes).
    pub ns_per_item: f64,
    /// Nanoseconds per item in the fastest sample.
    pub ns_min: f64,
    /// Nanoseconds per item in the slowest sample.
    pub ns_max: f64,
    /// Timed samples (batches).
    pub samples: u32,
    /// Runs of the workload in each sample.
    pub runs_per_sample: u64,
    /// The clock's resolution as measured before timing, in nanoseconds.
    pub clock_ns: f64,
    /// The clock: [`Clock::name`].
    pub clock: &'static str,
    /// Error metrics, in a fixed order: `(name, value)`, each finite and ≥ 0.
    #[serde(serialize_with = "errors_as_map")]
    pub error: Vec<(&'static str, f64)>,
}

impl Row {
    /// The value of the error metric `name`, if this row has it.
    pub fn error(&self, name: &str) -> Option<f64> {
        self.error.iter().find(|(n, _)| *n == name).map(|&(_, v)| v)
    }

    /// Whether the two rows' min–max intervals overlap: neither is measurably faster.
    pub fn tied_with(&self, other: &Row) -> bool {
        self.ns_min <= other.ns_max && other.ns_min <= self.ns_max
    }

    /// Whether this row is measurably faster than `other`: its slowest sample beats the other's
    /// fastest.
    pub fn faster_than(&self, other: &Row) -> bool {
        self.ns_max < other.ns_min
    }

    /// How [`Row::ns_per_item`] was taken, for the notes under a table.
    pub fn method(&self) -> String {
        format!(
            "lower quartile of {} samples on {}, each a batch of runs lasting at least {} ms, \
             after one untimed warm-up run; clock resolution {} ns",
            self.samples,
            self.clock,
            sample_ns(self.clock_ns as u64) as f64 / 1e6,
            crate::num::ns(self.clock_ns)
        )
    }

    /// The spread and the count, for tables: `min–max, samples × runs`.
    pub fn spread(&self) -> String {
        format!(
            "{}–{}, {} × {}",
            crate::num::ns(self.ns_min),
            crate::num::ns(self.ns_max),
            self.samples,
            self.runs_per_sample
        )
    }
}

/// A row's place by time among its topic's rows: one more than the number of rows measurably
/// faster ([`Row::faster_than`]), and whether another row is tied with it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SpeedRank {
    /// 1 for the rows nothing is measurably faster than.
    pub place: usize,
    /// Another row's interval overlaps this one's, so the two are not ranked against each other.
    pub tied: bool,
}

impl std::fmt::Display for SpeedRank {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let tie = if self.tied { "=" } else { "" };
        write!(f, "{tie}{}", self.place)
    }
}

/// The [`SpeedRank`] of each row, in the rows' order.
pub fn speed_ranks(rows: &[Row]) -> Vec<SpeedRank> {
    rows.iter()
        .enumerate()
        .map(|(i, row)| SpeedRank {
            place: 1 + rows.iter().filter(|other| other.faster_than(row)).count(),
            tied: rows
                .iter()
                .enumerate()
                .any(|(j, other)| j != i && other.tied_with(row)),
        })
        .collect()
}

/// Serializes the error list as a JSON object `{"name": value, ...}` in its order.
fn errors_as_map<S: Serializer>(error: &[(&'static str, f64)], s: S) -> Result<S::Ok, S::Error> {
    s.collect_map(error.iter().map(|(name, value)| (name, value)))
}

/// The topics measured, one per lesson with variants.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Topic {
    /// Line rasterization (notes §1).
    Lines,
    /// Circle rasterization (notes §2).
    Circles,
    /// Products of transformations in `f32` and `f64`, and rotation drift (notes §3).
    Transforms,
    /// Flat, Gouraud and Phong shading of a tessellated sphere (notes §5.5).
    Shading,
    /// CIE integration and gamma encoding (notes §5.2, §5.1).
    Colour,
    /// Halftoning (notes §5.1).
    Halftone,
}

impl Topic {
    /// Every topic, in the lessons' order.
    pub const ALL: [Topic; 6] = [
        Topic::Lines,
        Topic::Circles,
        Topic::Transforms,
        Topic::Shading,
        Topic::Colour,
        Topic::Halftone,
    ];

    /// The lower-case name the CLI takes (`--topic`) and [`Row::topic`] carries.
    pub fn name(self) -> &'static str {
        match self {
            Topic::Lines => "lines",
            Topic::Circles => "circles",
            Topic::Transforms => "transforms",
            Topic::Shading => "shading",
            Topic::Colour => "colour",
            Topic::Halftone => "halftone",
        }
    }

    /// Parses a [`Topic::name`].
    pub fn from_name(name: &str) -> Option<Topic> {
        Topic::ALL.into_iter().find(|t| t.name() == name)
    }

    /// What one item is, for column headers ("ns per pixel").
    pub fn item_unit(self) -> &'static str {
        match self {
            Topic::Lines | Topic::Circles | Topic::Halftone => "pixel",
            Topic::Transforms => "product",
            Topic::Shading => "frame",
            Topic::Colour => "conversion",
        }
    }
}

/// Measures every variant of `topic`; `quick` uses smaller inputs and shorter timing (about a
/// fifth of a second per topic in a release build, the full run a few seconds). `progress`
/// receives the fraction done (0–1) after each step and stops the work by returning `false`,
/// in which case the answer is `None`. Nothing here touches shared state.
pub fn measure(
    topic: Topic,
    quick: bool,
    progress: &mut dyn FnMut(f32) -> bool,
) -> Option<Vec<Row>> {
    let rows = work::run(&mut Measurement::new(topic, quick), &mut *progress)??;
    progress(1.0).then_some(rows)
}

/// The quick measurement of one variant of `topic`, for the readout beside a lesson's variant
/// switch, run to the end (see [`Measurement::readout`]); `None` for an unknown name.
pub fn readout(topic: Topic, variant: &str) -> Option<Row> {
    work::run(&mut Measurement::readout(topic, variant), |_| true)??
        .into_iter()
        .next()
}

/// [`measure`] as a [`Task`] that can stop between any two timed samples: a step prepares the
/// next variant (builds its input and runs it once for its error), or runs its warm-up, or times
/// one batch (see [`Timer`]), so no step lasts much longer than [`sample_ns`] or one run of
/// the workload, whichever is longer. Yields `None` if a variant could not be prepared.
pub struct Measurement {
    topic: Topic,
    /// The variants not yet prepared, in the topic's order.
    offers: std::vec::IntoIter<Offer>,
    /// Variants in all, and finished, for the fraction done.
    total: usize,
    finished: usize,
    /// Timed samples per variant.
    samples: u32,
    clock: Box<dyn Clock>,
    /// Measured before the first warm-up.
    clock_resolution_ns: Option<u64>,
    /// The variant being prepared or timed.
    current: Option<Current>,
    rows: Vec<Row>,
}

impl Measurement {
    /// The measurement of every variant of `topic`, nothing measured yet.
    pub fn new(topic: Topic, quick: bool) -> Measurement {
        let samples = if quick { QUICK_SAMPLES } else { FULL_SAMPLES };
        Measurement::of(topic, offers(topic, quick), samples)
    }

    /// The quick measurement of the one variant of `topic` named `variant` (a [`Row::variant`]
    /// name as [`measure`] reports it; see each topic module): its error run, a warm-up run and
    /// [`READOUT_SAMPLES`] samples. Yields no row for an unknown name.
    pub fn readout(topic: Topic, variant: &str) -> Measurement {
        let mut offers = offers(topic, true);
        offers.retain(|o| o.name == variant);
        Measurement::of(topic, offers, READOUT_SAMPLES)
    }

    fn of(topic: Topic, offers: Vec<Offer>, samples: u32) -> Measurement {
        Measurement {
            topic,
            total: offers.len().max(1),
            offers: offers.into_iter(),
            finished: 0,
            samples,
            clock: clock::best(),
            clock_resolution_ns: None,
            current: None,
            rows: Vec::new(),
        }
    }

    /// The same measurement timed by `clock` instead of [`clock::best`].
    #[cfg(test)]
    fn with_clock(mut self, clock: Box<dyn Clock>) -> Measurement {
        self.clock = clock;
        self
    }

    fn fraction(&self, within: f32) -> f32 {
        ((self.finished as f32 + within) / self.total as f32).clamp(0.0, 1.0)
    }
}

impl Task for Measurement {
    type Output = Option<Vec<Row>>;

    fn step(&mut self) -> Step<Option<Vec<Row>>> {
        match self.current.take() {
            None => match self.offers.next() {
                None => Step::Done(Some(std::mem::take(&mut self.rows))),
                Some(offer) => {
                    self.current = Some(Current::Preparing(offer.prepare));
                    Step::Pending(self.fraction(0.0))
                }
            },
            Some(Current::Preparing(mut prepare)) => match prepare.step() {
                Step::Pending(_) => {
                    self.current = Some(Current::Preparing(prepare));
                    Step::Pending(self.fraction(0.0))
                }
                Step::Done(None) => Step::Done(None),
                Step::Done(Some(variant)) => {
                    let timer = Timer::new(variant.items, self.samples);
                    self.current = Some(Current::Timing(variant, timer));
                    Step::Pending(self.fraction(0.0))
                }
            },
            Some(Current::Timing(mut variant, mut timer)) => {
                let resolution = match self.clock_resolution_ns {
                    Some(r) => r,
                    None => *self
                        .clock_resolution_ns
                        .insert(resolution_ns(self.clock.as_mut())),
                };
                match timer.step(self.clock.as_mut(), &mut variant.work, resolution) {
                    None => {
                        let within = timer.samples.len() as f32 / self.samples as f32;
                        self.current = Some(Current::Timing(variant, timer));
                        Step::Pending(self.fraction(within))
                    }
                    Some(timing) => {
                        let topic = self.topic;
                        self.rows.push(row(
                            topic,
                            variant.name,
                            variant.items,
                            timing,
                            variant.error,
                        ));
                        self.finished += 1;
                        Step::Pending(self.fraction(0.0))
                    }
                }
            }
        }
    }
}

/// The variant a [`Measurement`] is on.
enum Current {
    /// Building its input and computing its error.
    Preparing(Box<dyn Task<Output = Option<Variant>> + Send>),
    /// Timing it.
    Timing(Variant, Timer),
}

/// The variants of `topic`, unprepared.
fn offers(topic: Topic, quick: bool) -> Vec<Offer> {
    match topic {
        Topic::Lines => lines::offers(quick),
        Topic::Circles => circles::offers(quick),
        Topic::Transforms => transforms::offers(quick),
        Topic::Shading => shading::offers(quick),
        Topic::Colour => colour::offers(quick),
        Topic::Halftone => halftone::offers(quick),
    }
}

/// A variant a topic offers, not yet prepared: its name, and the task that builds its input and
/// computes its error, in steps of their own (in several where that takes longer than a frame).
pub(crate) struct Offer {
    name: String,
    prepare: Box<dyn Task<Output = Option<Variant>> + Send>,
}

impl Offer {
    /// The variant `name`, prepared by `prepare` (yielding `None` if it cannot be: the
    /// measurement then ends without rows rather than panicking).
    pub fn new(
        name: impl Into<String>,
        prepare: impl Task<Output = Option<Variant>> + Send + 'static,
    ) -> Offer {
        Offer {
            name: name.into(),
            prepare: Box::new(prepare),
        }
    }
}

/// A variant ready to time. Its workload owns its input, so its timing can stop after any
/// sample and go on at the next step.
pub(crate) struct Variant {
    name: String,
    /// Items in one run of the workload.
    items: u64,
    /// The error metrics, computed while preparing.
    error: Vec<(&'static str, f64)>,
    /// One run of the workload.
    work: Box<dyn FnMut() + Send>,
}

impl Variant {
    /// `work` is one run of `items` items; it returns anything derived from its output, which is
    /// passed through [`black_box`] so that the optimizer cannot drop the work.
    pub fn new<T>(
        name: impl Into<String>,
        items: u64,
        error: Vec<(&'static str, f64)>,
        mut work: impl FnMut() -> T + Send + 'static,
    ) -> Variant {
        Variant {
            name: name.into(),
            items,
            error,
            work: Box::new(move || {
                black_box(work());
            }),
        }
    }
}

/// The indices of the rows that have the error metric `error` and are not dominated in
/// (time, that error): no other such row is at least as fast and at least as accurate and
/// strictly better in one. "At least as fast" is measurably faster or tied
/// ([`Row::tied_with`]), and "strictly better" in time means measurably faster, so of two tied
/// rows only a lower error can decide; the front does not flip between them from run to run.
/// Sorted by time ([`Row::ns_per_item`]), fastest first; rows with a non-finite value are left out.
pub fn pareto_front(rows: &[Row], error: &str) -> Vec<usize> {
    let points: Vec<(usize, &Row, f64)> = rows
        .iter()
        .enumerate()
        .filter_map(|(i, r)| {
            let e = r.error(error)?;
            let finite = [r.ns_per_item, r.ns_min, r.ns_max]
                .iter()
                .all(|t| t.is_finite());
            (e.is_finite() && finite).then_some((i, r, e))
        })
        .collect();
    let dominates = |(_, a, e_a): (usize, &Row, f64), (_, b, e_b): (usize, &Row, f64)| {
        let faster = a.faster_than(b);
        (faster || a.tied_with(b)) && e_a <= e_b && (faster || e_a < e_b)
    };
    let mut front: Vec<(usize, &Row, f64)> = points
        .iter()
        .copied()
        .filter(|&p| !points.iter().any(|&q| q.0 != p.0 && dominates(q, p)))
        .collect();
    front.sort_by(|a, b| {
        a.1.ns_per_item
            .total_cmp(&b.1.ns_per_item)
            .then(a.0.cmp(&b.0))
    });
    front.into_iter().map(|(i, _, _)| i).collect()
}

/// The rows as CSV: `topic,variant,items,ns_per_item,ns_min,ns_max,samples,runs_per_sample,
/// clock_ns,clock` and then one column per error metric (the union over the rows, in first-seen
/// order), empty where a row lacks it.
pub fn to_csv(rows: &[Row]) -> String {
    let mut names: Vec<&'static str> = Vec::new();
    for (name, _) in rows.iter().flat_map(|r| &r.error) {
        if !names.contains(name) {
            names.push(name);
        }
    }
    let mut out = String::from(
        "topic,variant,items,ns_per_item,ns_min,ns_max,samples,runs_per_sample,clock_ns,clock",
    );
    for name in &names {
        out.push(',');
        out.push_str(name);
    }
    out.push('\n');
    for row in rows {
        // Writing to a String cannot fail.
        let _ = write!(
            out,
            "{},{},{},{},{},{},{},{},{},{}",
            row.topic,
            csv_field(&row.variant),
            row.items,
            row.ns_per_item,
            row.ns_min,
            row.ns_max,
            row.samples,
            row.runs_per_sample,
            row.clock_ns,
            csv_field(row.clock)
        );
        for name in &names {
            out.push(',');
            if let Some(v) = row.error(name) {
                let _ = write!(out, "{v}");
            }
        }
        out.push('\n');
    }
    out
}

/// Quotes a field that holds a comma, quote or line break.
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

/// The shortest timed sample with a fine clock: short enough that most samples on a busy
/// machine run whole between two of the scheduler's interruptions (a few milliseconds apart).
pub const MIN_SAMPLE_NS: u64 = 1_000_000;

/// The shortest timed sample with a clock of `clock_ns` resolution: [`MIN_SAMPLE_NS`], or 100
/// ticks of a coarse clock (10 ms for a browser's, coarsened to 100 µs against timing attacks),
/// so that the clock measures it to 1 % and a short variant is not timed by the clock's tick.
pub fn sample_ns(clock_ns: u64) -> u64 {
    MIN_SAMPLE_NS.max(clock_ns.saturating_mul(100))
}

/// Samples per variant in a quick run, a full run and the lesson's readout: enough that a
/// quarter of them is several samples.
const QUICK_SAMPLES: u32 = 15;
const FULL_SAMPLES: u32 = 45;
const READOUT_SAMPLES: u32 = 9;

/// What a [`Timer`] measured for one variant, per item.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Timing {
    quartile_ns: f64,
    min_ns: f64,
    max_ns: f64,
    samples: u32,
    runs_per_sample: u64,
    clock_ns: f64,
    clock: &'static str,
}

/// The timing of one variant, a batch per step: one untimed warm-up run (first-call
/// initialisation, caches); batches grown until one takes [`sample_ns`], which is the first
/// sample; then more batches of that size, `wanted` in all. The result is the lower quartile,
/// fastest and slowest sample per item (see the module's notes for why the lower quartile).
struct Timer {
    items: u64,
    wanted: u32,
    warmed: bool,
    /// Runs per batch.
    runs: u64,
    /// Nanoseconds per item of each sample so far.
    samples: Vec<f64>,
}

impl Timer {
    fn new(items: u64, wanted: u32) -> Timer {
        Timer {
            items,
            wanted: wanted.max(1),
            warmed: false,
            runs: 1,
            samples: Vec::with_capacity(wanted as usize),
        }
    }

    /// Runs the warm-up or one batch of `work` timed by `clock`; the timing once the last sample
    /// is in (`resolution` is the clock's, reported with it).
    fn step(
        &mut self,
        clock: &mut dyn Clock,
        work: &mut dyn FnMut(),
        resolution: u64,
    ) -> Option<Timing> {
        if !self.warmed {
            work();
            self.warmed = true;
            return None;
        }
        let start = clock.now_ns();
        for _ in 0..self.runs {
            work();
        }
        let elapsed = clock.now_ns().saturating_sub(start);
        let target = sample_ns(resolution);
        if self.samples.is_empty() && elapsed < target {
            // Aim a fifth past the target; grow at most 100-fold a round, so that a batch the
            // clock saw as 0 ns cannot jump to an absurd size.
            let per_run = elapsed.max(1) as f64 / self.runs as f64;
            let wanted = (1.2 * target as f64 / per_run).ceil() as u64;
            self.runs = wanted.clamp(self.runs + 1, self.runs.saturating_mul(100));
            return None;
        }
        self.samples
            .push(elapsed as f64 / (self.runs as f64 * self.items.max(1) as f64));
        if self.samples.len() < self.wanted as usize {
            return None;
        }
        let mut samples = std::mem::take(&mut self.samples);
        samples.sort_by(f64::total_cmp);
        Some(Timing {
            quartile_ns: samples[(samples.len() - 1) / 4],
            min_ns: samples[0],
            max_ns: samples[samples.len() - 1],
            samples: self.wanted,
            runs_per_sample: self.runs,
            clock_ns: resolution as f64,
            clock: clock.name(),
        })
    }
}

/// A row of `topic`.
fn row(
    topic: Topic,
    variant: impl Into<String>,
    items: u64,
    timing: Timing,
    error: Vec<(&'static str, f64)>,
) -> Row {
    Row {
        topic: topic.name(),
        variant: variant.into(),
        items,
        ns_per_item: timing.quartile_ns,
        ns_min: timing.min_ns,
        ns_max: timing.max_ns,
        samples: timing.samples,
        runs_per_sample: timing.runs_per_sample,
        clock_ns: timing.clock_ns,
        clock: timing.clock,
        error,
    }
}
#[cfg(test)]
mod tests {
    use std::sync::Arc;
    use std::sync::atomic::{AtomicU64, Ordering};

    use super::*;

    #[test]
    fn topic_names_round_trip() {
        for topic in Topic::ALL {
            assert_eq!(Topic::from_name(topic.name()), Some(topic));
        }
        assert_eq!(Topic::from_name("Lines"), None);
    }

    /// A deterministic cost model: a shared counter of nanoseconds that the work advances and
    /// the clock reads, `tick` at a time (a coarse clock rounds down to its tick), and that
    /// every read advances by 1 ns.
    struct FakeClock {
        now: Arc<AtomicU64>,
        tick: u64,
    }

    impl Clock for FakeClock {
        fn now_ns(&mut self) -> u64 {
            let t = self.now.fetch_add(1, Ordering::Relaxed);
            t / self.tick * self.tick
        }

        fn name(&self) -> &'static str {
            "a test's clock"
        }
    }

    /// Times work whose first call costs `first` ns and every later call `steady` ns, through a
    /// whole [`Measurement`] of one variant; the row, and the most fake time one step took.
    fn time_fake(tick: u64, first: u64, steady: u64, items: u64) -> (Timing, u64) {
        time_costs(
            tick,
            move |call| if call == 0 { first } else { steady },
            items,
        )
    }

    /// [`time_fake`] with the `n`th run (0 the warm-up) costing `cost(n)` ns.
    fn time_costs(
        tick: u64,
        cost: impl Fn(u64) -> u64 + Send + 'static,
        items: u64,
    ) -> (Timing, u64) {
        let now = Arc::new(AtomicU64::new(0));
        let clock = FakeClock {
            now: Arc::clone(&now),
            tick,
        };
        let (spend, calls) = (Arc::clone(&now), AtomicU64::new(0));
        let work = move || {
            let cost = cost(calls.fetch_add(1, Ordering::Relaxed));
            spend.fetch_add(cost, Ordering::Relaxed);
        };
        let offer = Offer::new(
            "fake",
            work::once(move || Some(Variant::new("fake", items, vec![], work))),
        );
        let mut task =
            Measurement::of(Topic::Lines, vec![offer], QUICK_SAMPLES).with_clock(Box::new(clock));
        let mut longest = 0;
        let row = loop {
            let before = now.load(Ordering::Relaxed);
            let step = task.step();
            longest = longest.max(now.load(Ordering::Relaxed) - before);
            if let Step::Done(rows) = step {
                break rows.expect("prepared").remove(0);
            }
        };
        let timing = Timing {
            quartile_ns: row.ns_per_item,
            min_ns: row.ns_min,
            max_ns: row.ns_max,
            samples: row.samples,
            runs_per_sample: row.runs_per_sample,
            clock_ns: row.clock_ns,
            clock: row.clock,
        };
        (timing, longest)
    }

    #[test]
    fn no_step_times_more_than_one_batch() {
        // 3 µs a run: a batch of about 12 ms is the longest step, well inside a 50 ms frame,
        // however many samples the variant needs.
        let (t, longest) = time_fake(1, 3_000, 3_000, 1);
        assert!(longest < 2 * MIN_SAMPLE_NS, "{longest} ns in one step");
        assert!(t.runs_per_sample * 3_000 >= MIN_SAMPLE_NS, "{t:?}");
        // A run longer than a sample is one run a step.
        let (_, longest) = time_fake(1, 30_000_000, 30_000_000, 1);
        assert!(longest < 31_000_000, "{longest} ns in one step");
    }

    #[test]
    fn a_slow_first_call_does_not_reach_the_reported_cost() {
        // First call 50 ms (initialisation), then 2 µs a run of 10 items: 200 ns per item.
        let (t, _) = time_fake(1, 50_000_000, 2_000, 10);
        for v in [t.quartile_ns, t.min_ns, t.max_ns] {
            assert!((v - 200.0).abs() < 0.01, "{t:?}");
        }
        assert_eq!(t.samples, QUICK_SAMPLES);
        assert!(t.runs_per_sample * 2_000 >= MIN_SAMPLE_NS, "{t:?}");
        assert_eq!(t.clock_ns, 1.0);
    }

    #[test]
    fn samples_another_program_slowed_do_not_reach_the_reported_cost() {
        // Runs of 2 ms, one a sample; three samples in five interrupted for 4 ms more, as
        // another program on a busy core does: the median sample would be 6 ms.
        let (t, _) = time_costs(1, |n| if n % 5 < 3 { 6_000_000 } else { 2_000_000 }, 1);
        // (The fake clock moves a tick each time it is read.)
        assert!((t.quartile_ns - 2e6).abs() < 10.0, "{t:?}");
        assert!((t.max_ns - 6e6).abs() < 10.0, "{t:?}");
    }

    #[test]
    fn a_coarse_clock_still_measures_a_short_run() {
        // A 100 µs clock (a browser's, coarsened) and a run of 3 µs, 30 times shorter.
        let (t, _) = time_fake(100_000, 3_000, 3_000, 1);
        assert_eq!(t.clock_ns, 100_000.0);
        assert!(
            t.min_ns >= 3_000.0 * 0.98 && t.max_ns <= 3_000.0 * 1.02,
            "{t:?}"
        );
    }

    fn timed(variant: &str, min: f64, typical: f64, max: f64, e: f64) -> Row {
        Row {
            topic: "lines",
            variant: variant.to_owned(),
            items: 1,
            ns_per_item: typical,
            ns_min: min,
            ns_max: max,
            samples: 5,
            runs_per_sample: 1,
            clock_ns: 1.0,
            clock: "a test's clock",
            error: vec![("e", e)],
        }
    }

    #[test]
    fn overlapping_intervals_are_tied_and_do_not_flip_the_front() {
        // b's time is below a's, but the intervals overlap: a is as fast and more accurate,
        // and b drops off the front whichever time happens to be lower.
        for (a_time, b_time) in [(10.0, 9.5), (9.5, 10.0)] {
            let rows = [
                timed("a", 9.0, a_time, 11.0, 0.0),
                timed("b", 9.2, b_time, 10.5, 1.0),
                timed("c", 20.0, 21.0, 22.0, 0.0),
            ];
            assert_eq!(pareto_front(&rows, "e"), [0]);
            let ranks = speed_ranks(&rows);
            assert_eq!(
                ranks[0],
                SpeedRank {
                    place: 1,
                    tied: true
                }
            );
            assert_eq!(
                ranks[1],
                SpeedRank {
                    place: 1,
                    tied: true
                }
            );
            assert_eq!(
                ranks[2],
                SpeedRank {
                    place: 3,
                    tied: false
                }
            );
            assert_eq!(ranks[0].to_string(), "=1");
        }
        // Measurably faster and less accurate: both on the front.
        let rows = [
            timed("fast", 1.0, 1.1, 1.2, 5.0),
            timed("exact", 9.0, 9.5, 10.0, 0.0),
        ];
        assert_eq!(pareto_front(&rows, "e"), [0, 1]);
    }

    #[test]
    fn a_measurement_stops_between_samples_and_keeps_the_topic_order() {
        for topic in [Topic::Lines, Topic::Transforms] {
            let names: Vec<String> = offers(topic, true).into_iter().map(|o| o.name).collect();
            let mut task = Measurement::new(topic, true);
            let (mut steps, mut last) = (0, 0.0);
            let rows = work::run(&mut task, |fraction| {
                assert!(fraction >= last, "{topic:?}: the fraction went back");
                (steps, last) = (steps + 1, fraction);
                true
            });
            let rows = rows.expect("not cancelled").expect("measured");
            // Each variant: its preparation, its warm-up and at least one step per sample.
            let least = names.len() * (QUICK_SAMPLES as usize + 2);
            assert!(
                steps >= least,
                "{topic:?}: {steps} steps, fewer than {least}"
            );
            let measured: Vec<&str> = rows.iter().map(|r| r.variant.as_str()).collect();
            assert_eq!(measured, names, "{topic:?}");
        }
    }

    #[test]
    fn a_readout_measures_only_the_named_variant() {
        let row = readout(Topic::Lines, "midpoint").expect("a line variant");
        assert_eq!(
            (row.variant.as_str(), row.samples),
            ("midpoint", READOUT_SAMPLES)
        );
        assert_eq!(row.error("differing_pixels"), Some(0.0));
        assert!(readout(Topic::Lines, "no such line").is_none());
    }

    #[test]
    fn csv_quotes_awkward_names() {
        assert_eq!(csv_field("a,b"), "\"a,b\"");
        assert_eq!(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
        assert_eq!(csv_field("plain"), "plain");
    }
}
