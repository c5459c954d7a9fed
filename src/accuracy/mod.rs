//! The cost of accuracy: every lesson's variants run on the same generated input, timed, and
//! compared with an exact (or high-precision) reference, so that what a cheaper variant loses is
//! visible beside what it saves.
//!
//! One module per topic ([`lines`], [`circles`], [`transforms`], [`shading`], [`colour`],
//! [`halftone`]); each turns its variants into [`Row`]s of the same shape, which the app's
//! lesson, the `rasterlab bench` command and the benches share.
//!
//! **Method.** Each topic builds its input from a fixed seed ([`SplitMix64`]), so every variant
//! and every run sees the same data. A variant is run once to compute its error, then repeated
//! at least three times and until enough time has passed for a stable figure (`quick`: 20 ms;
//! otherwise 150 ms); its time is the median run's, divided by the items in one run. The times
//! are wall-clock on the user's machine and vary with its load; the errors are deterministic.
//!
//! **Invariant.** Every error value is finite and non-negative (counts are whole numbers stored
//! as `f64`), and rows come out in a fixed order per topic.
//!
//! **Steps.** A measurement is a [`Measurement`] task, one variant per step (see
//! [`crate::work`]), so it runs on a background thread or a variant per frame in a browser;
//! [`measure`] runs it to the end, reporting the fraction done after each variant and stopping,
//! with `None`, as soon as the callback returns `false`.

pub mod circles;
pub mod colour;
pub mod halftone;
pub mod lines;
pub mod shading;
pub mod transforms;

use std::fmt::Write as _;
use std::hint::black_box;
use std::time::{Duration, Instant};

use serde::{Serialize, Serializer};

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
    /// Wall-clock nanoseconds per item, averaged over the repetitions.
    pub ns_per_item: f64,
    /// Error metrics, in a fixed order: `(name, value)`, each finite and ≥ 0.
    #[serde(serialize_with = "errors_as_map")]
    pub error: Vec<(&'static str, f64)>,
}

impl Row {
    /// The value of the error metric `name`, if this row has it.
    pub fn error(&self, name: &str) -> Option<f64> {
        self.error.iter().find(|(n, _)| *n == name).map(|&(_, v)| v)
    }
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
/// receives the fraction done (0–1) after each variant and stops the work by returning `false`,
/// in which case the answer is `None`. Nothing here touches shared state.
pub fn measure(
    topic: Topic,
    quick: bool,
    progress: &mut dyn FnMut(f32) -> bool,
) -> Option<Vec<Row>> {
    let rows = work::run(&mut Measurement::new(topic, quick), &mut *progress)??;
    progress(1.0).then_some(rows)
}

/// [`measure`] as a [`Task`]: each step measures the next variant, alone, as [`readout`] does
/// (the topic's input is built again for it, which costs little beside the timing). Yields
/// `None` if the topic could not be measured.
pub struct Measurement {
    topic: Topic,
    quick: bool,
    /// The index of the next variant in the topic's order.
    next: usize,
    rows: Vec<Row>,
}

impl Measurement {
    /// The measurement of every variant of `topic`, nothing measured yet.
    pub fn new(topic: Topic, quick: bool) -> Measurement {
        Measurement {
            topic,
            quick,
            next: 0,
            rows: Vec::new(),
        }
    }
}

impl Task for Measurement {
    type Output = Option<Vec<Row>>;

    fn step(&mut self) -> Step<Option<Vec<Row>>> {
        let mut always = |_| true;
        let mut run = Run::new(self.quick, Some(Only::Index(self.next)), &mut always);
        let Some(rows) = measure_with(self.topic, &mut run) else {
            return Step::Done(None);
        };
        self.rows.extend(rows);
        self.next += 1;
        // `seen` counts every variant the topic offered, wanted or not.
        if self.next >= run.seen {
            Step::Done(Some(std::mem::take(&mut self.rows)))
        } else {
            Step::Pending(self.next as f32 / run.seen as f32)
        }
    }
}

/// The quick measurement of one variant of `topic`, for the readout beside a lesson's variant
/// switch: `variant` is a [`Row::variant`] name as [`measure`] reports it (see each topic
/// module for the names). Takes well under 100 ms in a release build; `None` for an unknown
/// name.
pub fn readout(topic: Topic, variant: &str) -> Option<Row> {
    let mut always = |_| true;
    let mut run = Run::new(true, Some(Only::Name(variant)), &mut always);
    run.min_time = Duration::from_millis(5);
    measure_with(topic, &mut run)?.into_iter().next()
}

fn measure_with(topic: Topic, run: &mut Run) -> Option<Vec<Row>> {
    match topic {
        Topic::Lines => lines::measure(run),
        Topic::Circles => circles::measure(run),
        Topic::Transforms => transforms::measure(run),
        Topic::Shading => shading::measure(run),
        Topic::Colour => colour::measure(run),
        Topic::Halftone => halftone::measure(run),
    }
}

/// The indices of the rows that have the error metric `error` and are not dominated in
/// (`ns_per_item`, that error): no other such row is at least as fast and at least as accurate
/// and strictly better in one. Sorted by time, fastest first; rows with a non-finite value are
/// left out.
pub fn pareto_front(rows: &[Row], error: &str) -> Vec<usize> {
    let points: Vec<(usize, f64, f64)> = rows
        .iter()
        .enumerate()
        .filter_map(|(i, r)| {
            let e = r.error(error)?;
            (e.is_finite() && r.ns_per_item.is_finite()).then_some((i, r.ns_per_item, e))
        })
        .collect();
    let mut front: Vec<(usize, f64, f64)> = points
        .iter()
        .copied()
        .filter(|&(i, t, e)| {
            !points
                .iter()
                .any(|&(j, u, f)| j != i && u <= t && f <= e && (u < t || f < e))
        })
        .collect();
    front.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
    front.into_iter().map(|(i, _, _)| i).collect()
}

/// The rows as CSV: `topic,variant,items,ns_per_item` and then one column per error metric
/// (the union over the rows, in first-seen order), empty where a row lacks it.
pub fn to_csv(rows: &[Row]) -> String {
    let mut names: Vec<&'static str> = Vec::new();
    for (name, _) in rows.iter().flat_map(|r| &r.error) {
        if !names.contains(name) {
            names.push(name);
        }
    }
    let mut out = String::from("topic,variant,items,ns_per_item");
    for name in &names {
        out.push(',');
        out.push_str(name);
    }
    out.push('\n');
    for row in rows {
        // Writing to a String cannot fail.
        let _ = write!(
            out,
            "{},{},{},{}",
            row.topic,
            csv_field(&row.variant),
            row.items,
            row.ns_per_item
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

/// SplitMix64 (Steele, Lea and Flood 2014): a tiny, fast, deterministic generator, good enough
/// for test inputs and with no dependency. Every topic seeds its own.
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator from `seed`; the same seed gives the same sequence on every machine.
    pub fn new(seed: u64) -> SplitMix64 {
        SplitMix64(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// A uniform number in `[0, 1)`, with 53 random bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// A uniform integer in `0..n` (0 when `n` is 0); the bias of the multiply-shift is below
    /// 2⁻³² for the small `n` used here.
    pub fn below(&mut self, n: u32) -> u32 {
        (((self.next_u64() >> 32) * u64::from(n)) >> 32) as u32
    }
}

/// Which one variant a [`Run`] measures.
enum Only<'a> {
    /// The variant of this name (the readout).
    Name(&'a str),
    /// The variant at this index in the topic's order (a [`Measurement`] step).
    Index(usize),
}

/// A measurement in progress: which variants to run, how long to time them, and where to report.
pub(crate) struct Run<'a> {
    /// Smaller inputs.
    pub quick: bool,
    /// Run only this variant; every variant when `None`.
    only: Option<Only<'a>>,
    /// Variants offered so far through [`Run::wants`].
    seen: usize,
    min_time: Duration,
    progress: &'a mut dyn FnMut(f32) -> bool,
    /// Variants finished and expected, for the fraction reported.
    done: usize,
    total: usize,
}

impl<'a> Run<'a> {
    fn new(
        quick: bool,
        only: Option<Only<'a>>,
        progress: &'a mut dyn FnMut(f32) -> bool,
    ) -> Run<'a> {
        let min_time = Duration::from_millis(if quick { 20 } else { 150 });
        Run {
            quick,
            only,
            seen: 0,
            min_time,
            progress,
            done: 0,
            total: 1,
        }
    }

    /// Declares how many variants the topic will run, for the progress fraction.
    pub fn expect(&mut self, variants: usize) {
        self.total = variants.max(1);
    }

    /// Whether `variant` is to be measured; a skipped variant still counts as done.
    pub fn wants(&mut self, variant: &str) -> bool {
        let index = self.seen;
        self.seen += 1;
        let wanted = match self.only {
            None => true,
            Some(Only::Name(name)) => name == variant,
            Some(Only::Index(i)) => i == index,
        };
        if !wanted {
            self.done += 1;
        }
        wanted
    }

    fn report(&mut self, fraction: f32) -> bool {
        (self.progress)(fraction.clamp(0.0, 1.0))
    }

    /// Times `work` (one run of the workload, `items` items, returning anything to keep the
    /// optimizer honest) at least three times and until [`Run::min_time`] has passed; the median
    /// run's nanoseconds per item (the median, because another program's burst on a shared
    /// machine lengthens a few runs, not all), or `None` if cancelled. Counts one variant done.
    pub fn time<T>(&mut self, items: u64, mut work: impl FnMut() -> T) -> Option<f64> {
        let start = Instant::now();
        let mut runs: Vec<f64> = Vec::new();
        loop {
            let run_start = Instant::now();
            black_box(work());
            runs.push(run_start.elapsed().as_nanos() as f64);
            let elapsed = start.elapsed();
            let within = (elapsed.as_secs_f64() / self.min_time.as_secs_f64()).min(1.0) as f32;
            let fraction = (self.done as f32 + within) / self.total as f32;
            if !self.report(fraction) {
                return None;
            }
            if elapsed >= self.min_time && runs.len() >= 3 {
                self.done += 1;
                runs.sort_by(f64::total_cmp);
                let median = runs[runs.len() / 2];
                // A run too short for the clock to see still took some time.
                return Some(median.max(1.0) / items.max(1) as f64);
            }
        }
    }

    /// Checks for a cancel between stages that are not timed.
    pub fn keep_going(&mut self) -> bool {
        let fraction = self.done as f32 / self.total as f32;
        self.report(fraction)
    }
}

/// A row of `topic`.
pub(crate) fn row(
    topic: Topic,
    variant: impl Into<String>,
    items: u64,
    ns_per_item: f64,
    error: Vec<(&'static str, f64)>,
) -> Row {
    Row {
        topic: topic.name(),
        variant: variant.into(),
        items,
        ns_per_item,
        error,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn topic_names_round_trip() {
        for topic in Topic::ALL {
            assert_eq!(Topic::from_name(topic.name()), Some(topic));
        }
        assert_eq!(Topic::from_name("Lines"), None);
    }

    #[test]
    fn splitmix_is_the_published_sequence() {
        // The first outputs for seed 0, as in the reference implementation.
        let mut g = SplitMix64::new(0);
        assert_eq!(g.next_u64(), 0xe220_a839_7b1d_cdaf);
        assert_eq!(g.next_u64(), 0x6e78_9e6a_a1b9_65f4);
        let x = SplitMix64::new(7).next_f64();
        assert!((0.0..1.0).contains(&x));
        assert!((0..1000).all(|_| g.below(10) < 10));
    }

    #[test]
    fn a_measurement_in_steps_has_the_rows_of_one_whole_run() {
        // Times differ from run to run; everything else is deterministic.
        let strip = |rows: Vec<Row>| -> Vec<Row> {
            rows.into_iter()
                .map(|r| Row {
                    ns_per_item: 0.0,
                    ..r
                })
                .collect()
        };
        for topic in [Topic::Lines, Topic::Transforms] {
            let mut always = |_| true;
            let mut run = Run::new(true, None, &mut always);
            let whole = measure_with(topic, &mut run).expect("not cancelled");
            let mut task = Measurement::new(topic, true);
            let mut steps = 0;
            let stepped = work::run(&mut task, |_| {
                steps += 1;
                true
            });
            let stepped = stepped.expect("not cancelled").expect("measured");
            assert_eq!(steps + 1, whole.len(), "{topic:?}: one variant per step");
            assert_eq!(strip(stepped), strip(whole), "{topic:?}");
        }
    }

    #[test]
    fn csv_quotes_awkward_names() {
        assert_eq!(csv_field("a,b"), "\"a,b\"");
        assert_eq!(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
        assert_eq!(csv_field("plain"), "plain");
    }
}
