//! The Circles lesson's state and everything it derives from it, without any GUI (notes,
//! section 2).
//!
//! The state is plain data: a centre, a radius, a variant of the decision variable, a stepper
//! position and the duplicates overlay. The trace, the step table, the Figure 3 and Figure 4
//! listings with their running lines marked and the quiz follow from it, so the app, the CLI and
//! the tests drive the same lesson.

use glam::IVec2;
use serde::{Deserialize, Serialize};

use super::quiz::{Quiz, QuizFeedback};
use super::{CodeLine, Preset};
use crate::error::Error;
use crate::raster::circle::{
    CIRCLEPOINTS_CODE, CircleChoice, CircleStep, CircleTrace, CircleVariant, DecisionValue,
    F32_FIRST_DIVERGENT_RADIUS, MAX_RADIUS, circlepoints,
};
use crate::raster::stepper::Stepper;

/// The lesson as the student left it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct CircleLesson {
    /// The centre pixel.
    pub center: IVec2,
    /// `R`, in pixels; kept valid by [`CircleLesson::set_circle`] (see [`CircleLesson::trace`]).
    pub radius: i64,
    /// How `d` is computed.
    pub variant: CircleVariant,
    /// How many decisions have been made.
    pub stepper: Stepper,
    /// Mark the pixels the notes' `circlepoints` plots more than once.
    pub show_duplicates: bool,
    /// Predict-the-choice mode and its score.
    pub quiz: Quiz<CircleChoice, DecisionValue>,
}

impl Default for CircleLesson {
    fn default() -> Self {
        CircleLesson {
            center: IVec2::ZERO,
            radius: 10,
            variant: CircleVariant::default(),
            stepper: Stepper::default(),
            show_duplicates: false,
            quiz: Quiz::default(),
        }
    }
}

/// The parts of the lesson that an undo restores, and that a canvas depends on.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct CircleSetup {
    /// The centre pixel.
    pub center: IVec2,
    /// `R`.
    pub radius: i64,
    /// How `d` is computed.
    pub variant: CircleVariant,
    /// Duplicates overlay on or off.
    pub show_duplicates: bool,
}

impl CircleSetup {
    /// The circle being drawn; a radius out of range for the centre is clamped.
    pub fn trace(&self) -> CircleTrace {
        CircleTrace::clamped(self.center, self.radius, self.variant)
    }
}

impl CircleLesson {
    /// The circle being drawn. The radius is clamped into range for the centre and variant in
    /// case the state was edited directly or loaded from an older save. For the `f32` variant
    /// this runs the whole octant (O(R)): build it once per setup.
    pub fn trace(&self) -> CircleTrace {
        self.setup().trace()
    }

    /// What undo and redo compare.
    pub fn setup(&self) -> CircleSetup {
        CircleSetup {
            center: self.center,
            radius: self.radius,
            variant: self.variant,
            show_duplicates: self.show_duplicates,
        }
    }

    /// Changes the circle if it is valid (see [`CircleTrace::new`]); otherwise keeps the last
    /// good one and returns the reason, for the panel to show.
    pub fn set_circle(
        &mut self,
        center: IVec2,
        radius: i64,
        variant: CircleVariant,
    ) -> Result<(), Error> {
        let trace = CircleTrace::new(center, radius, variant)?;
        self.center = center;
        self.radius = radius;
        self.variant = variant;
        self.stepper.clamp(trace.decision_count());
        Ok(())
    }

    /// Restores a setup (undo, redo), keeping the position where it is valid and the quiz as
    /// it is: stepping and answering are not edits.
    pub fn apply_setup(&mut self, setup: CircleSetup) {
        self.center = setup.center;
        self.radius = setup.radius;
        self.variant = setup.variant;
        self.show_duplicates = setup.show_duplicates;
        self.clamp();
    }

    /// Loads a preset: its circle, its variant if it names one, its overlay, and a fresh start.
    pub fn apply(&mut self, preset: &Preset<CircleCase>) {
        let case = &preset.case;
        self.center = case.center;
        self.radius = case.radius;
        if let Some(variant) = case.variant {
            self.variant = variant;
        }
        self.show_duplicates = case.show_duplicates;
        self.stepper.reset();
    }

    /// The step at the current position in `trace` (the lesson's own trace, built once).
    pub fn current_in(&self, trace: &CircleTrace) -> CircleStep {
        let k = self.stepper.position.min(trace.decision_count());
        // `k` is clamped to `0..=K`, where `step` always answers.
        trace.step(k).unwrap_or(CircleStep {
            k: 0,
            offset: IVec2::new(0, trace.radius as i32),
            decision: None,
        })
    }

    /// The step at the current position: the pixel just plotted and the decision about to be made.
    pub fn current(&self) -> CircleStep {
        self.current_in(&self.trace())
    }

    /// Makes the radius and the position valid (after an edit or a load).
    pub fn clamp(&mut self) {
        let trace = self.trace();
        self.radius = trace.radius;
        self.stepper.clamp(trace.decision_count());
    }

    /// Answers the quiz for the current decision; advances and returns the feedback, or `None`
    /// once the octant is complete.
    pub fn answer(
        &mut self,
        guess: CircleChoice,
    ) -> Option<QuizFeedback<CircleChoice, DecisionValue>> {
        let trace = self.trace();
        let step = self.current_in(&trace);
        let decision = step.decision?;
        let feedback = QuizFeedback {
            k: step.k,
            guess,
            answer: decision.choice,
            d: decision.d,
        };
        self.quiz.record(feedback);
        self.stepper.step(trace.decision_count());
        Some(feedback)
    }
}

/// What a preset sets: a circle, its overlay, and a variant only when the case is about one
/// (otherwise the student's variant stays, so a case can be compared under each).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CircleCase {
    /// The centre.
    pub center: IVec2,
    /// `R`.
    pub radius: i64,
    /// A variant the case is about, if any.
    pub variant: Option<CircleVariant>,
    /// Whether the case turns the duplicates overlay on.
    pub show_duplicates: bool,
}

const fn preset(name: &'static str, description: &'static str, radius: i64) -> Preset<CircleCase> {
    Preset {
        name,
        description,
        case: CircleCase {
            center: IVec2::ZERO,
            radius,
            variant: None,
            show_duplicates: false,
        },
    }
}

/// The radius of the "x = y boundary" preset: its last first-octant pixel is `(5, 5)`.
pub const DIAGONAL_END_RADIUS: i64 = 7;

/// The radius of the "crossing the diagonal" preset: its last step goes from `(3, 4)` to `(4, 3)`.
pub const DIAGONAL_CROSSING_RADIUS: i64 = 5;

/// The hard cases of the lesson.
pub fn presets() -> Vec<Preset<CircleCase>> {
    let max = i32::MAX;
    let min = i32::MIN;
    vec![
        preset(
            "R = 0",
            "No decision at all: the loop never runs and the circle is the centre pixel.",
            0,
        ),
        preset(
            "R = 1",
            "One decision (d = 5/4 − R = 0.25 ≥ 0, so SE; the integer variant's 1 − R = 0): \
             four pixels, each plotted four times by circlepoints (twice at (0, 1), twice again \
             at (1, 0)).",
            1,
        ),
        preset(
            "R = 2",
            "The last step crosses the diagonal to (2, 1), the mirror of (1, 2).",
            2,
        ),
        preset("R = 3", "Ends on the diagonal at (2, 2).", 3),
        preset(
            "Even R = 10",
            "d = 5/4 − R = −8.75, then −5.75, −0.75, 6.25, −2.75, 8.25, 5.25 (the integer \
             variant's −9, −6, −1, 6, −3, 8, 5 are each ¼ less): eight pixels in the first \
             octant.",
            10,
        ),
        preset("Odd R = 11", "One more pixel of radius than R = 10.", 11),
        preset(
            "x = y boundary",
            "The last first-octant pixel is (5, 5), on the diagonal: circlepoints plots its \
             four mirrors twice each.",
            DIAGONAL_END_RADIUS,
        )
        .with(|c| c.show_duplicates = true),
        preset(
            "Crossing the diagonal",
            "The last step is SE from (3, 4) to (4, 3), the mirror of the pixel before it: \
             circlepoints plots the same eight pixels again.",
            DIAGONAL_CROSSING_RADIUS,
        )
        .with(|c| c.show_duplicates = true),
        preset(
            "R = 10⁶",
            "707,107 decisions; any step is computed directly by an integer square root.",
            1_000_000,
        ),
        preset(
            "R = 2³⁰",
            "The largest radius: R² = 2⁶⁰, squares formed in 128 bits; 7.6·10⁸ decisions.",
            MAX_RADIUS,
        ),
        preset(
            "f32 breaks",
            "The first radius where single precision picks different pixels: d reaches \
             2²⁴ right after the first SE step and starts losing units.",
            F32_FIRST_DIVERGENT_RADIUS,
        )
        .with(|c| c.variant = Some(CircleVariant::F32)),
        preset(
            "Near +2³¹",
            "The top-right corner of the i32 grid: the circle touches the last column.",
            20,
        )
        .with(|c| c.center = IVec2::new(max - 20, max - 20)),
        preset(
            "Near −2³¹",
            "The bottom-left corner: the circle touches the first column and row.",
            15,
        )
        .with(|c| c.center = IVec2::new(min + 15, min + 15)),
    ]
}

/// What "first octant" means in this lesson, where the student meets the word (the Lines
/// lesson's is a different eighth of the plane).
pub const FIRST_OCTANT: &str = "The first octant here is the notes' §2 one: the arc from (0, R) at \
     the top clockwise to the diagonal x = y, the directions 45°–90° from the x axis, with the \
     moves E and SE. (In Lines, the first octant is §1's case 0 ≤ dy ≤ dx, the directions \
     0°–45°, with the moves E and NE.)";

/// Where the notes' §2 text disagrees with the math, and what the lesson does instead (the
/// lesson shows these; docs/errata.md says the same at more length).
pub const ERRATA: [(&str, &str); 4] = [
    (
        "“If d ≥ 0 … we plot L” and “If d > 0, we plot H” overlap.",
        "Both claim d > 0 and neither covers d < 0. The formulas and Figure 3 agree: d < 0 \
         moves straight (E, d + 2x_p + 3), otherwise diagonally (SE, d + 2(x_p − y_p) + 5).",
    ),
    (
        "circlepoints plots boundary pixels twice.",
        "At x = 0 and x = y two of its eight calls hit the same pixel (R = 0: all eight). \
         Harmless when opaque, wrong for XOR or alpha drawing. Here each pixel is plotted once; \
         the duplicates overlay shows the repeats.",
    ),
    (
        "The loop can step past the diagonal.",
        "For R = 1, 2, 5, 8, 9, 12, 15, 16, 18, 19, 22, … the last SE step lands on (x + 1, x), \
         the mirror of the pixel before, and circlepoints plots those eight pixels again.",
    ),
    (
        "Figures 3 and 4 only draw around the origin.",
        "A centre (cx, cy) needs pixel(cx + x, cy + y); near the edge of the integer range that \
         overflows. Here any 32-bit centre works, and circles that would leave the grid are \
         refused.",
    ),
];

/// The decisions `0..upto` as CSV: `k,x,y,d,choice`, with `(x, y)` relative to the centre as in
/// the notes' code.
pub fn table_csv(trace: &CircleTrace, upto: u64) -> Result<String, Error> {
    super::step_table_csv(
        trace,
        upto,
        "use `rasterlab trace circle` for larger circles",
    )
}

/// The C text of the variant's declaration of `d` and its two updates.
struct VariantCode {
    init: &'static [&'static str],
    e: &'static str,
    se: &'static str,
}

fn variant_code(variant: CircleVariant) -> VariantCode {
    match variant {
        CircleVariant::Integer => VariantCode {
            init: &["int d = 1 - radius;"],
            e: "d += 2 * x + 3;",
            se: "d += 2 * (x - y) + 5;",
        },
        CircleVariant::Float => VariantCode {
            init: &["double d = 1.25 - radius;"],
            e: "d += 2.0 * x + 3.0;",
            se: "d += 2.0 * (x - y) + 5.0;",
        },
        CircleVariant::SecondOrder => VariantCode {
            init: &[
                "int d = 1 - radius;",
                "int dE = 3;",
                "int dSE = 5 - 2 * radius;",
            ],
            e: "{ d += dE; dE += 2; dSE += 2; }",
            se: "d += dSE; dE += 2; dSE += 4;",
        },
        CircleVariant::F32 => VariantCode {
            init: &["float d = 1.25f - radius;"],
            e: "d += 2.0f * x + 3.0f;",
            se: "d += 2.0f * (x - y) + 5.0f;",
        },
    }
}

/// The listing's title: the notes' Figures 3 and 4 for the notes' own `double` form, which then
/// shows their code line for line; otherwise what the listing is, Figure 3 changed.
pub fn figures_3_4_title(variant: CircleVariant) -> &'static str {
    match variant {
        CircleVariant::Float => "Figures 3 and 4",
        CircleVariant::Integer => {
            "Figure 3 with an integer d = 1 − R (the notes' d − ¼), and Figure 4"
        }
        CircleVariant::SecondOrder => {
            "Figure 3 with second-order differences (integer d, dE, dSE), and Figure 4"
        }
        CircleVariant::F32 => "Figure 3 in single precision (float d), and Figure 4",
    }
}

/// The notes' Figure 3 in the trace's variant, with this circle's values and the lines that run
/// at `step` marked: the `circlepoints` call that plotted pixel `k`, the loop test, and the branch
/// of decision `k`.
pub fn figure_3(trace: &CircleTrace, step: &CircleStep, reveal: bool) -> Vec<CodeLine> {
    let code = variant_code(trace.variant);
    let decision = step.decision;
    let e_taken = reveal && decision.is_some_and(|d| d.choice == CircleChoice::E);
    let se_taken = reveal && decision.is_some_and(|d| d.choice == CircleChoice::SE);
    let (x, y) = (step.offset.x, step.offset.y);
    let here = format!("({x}, {y})");
    let update = |taken: bool| match decision {
        Some(d) if taken => format!("d = {} + {} = {}", d.d, d.increment(), d.d_next),
        _ => String::new(),
    };
    let mut lines = vec![
        CodeLine::new(
            "void circle (int radius) {",
            format!("R = {}", trace.radius),
            false,
        ),
        CodeLine::new("    int x = 0;", "", false),
        CodeLine::new("    int y = radius;", "", false),
    ];
    let first = trace.steps().next().and_then(|s| s.decision);
    for (i, init) in code.init.iter().enumerate() {
        let values = match (i, first) {
            (0, Some(d)) => format!("d = {}", d.d),
            (1, Some(d)) => format!("dE = {}", d.delta_e),
            (2, Some(d)) => format!("dSE = {}", d.delta_se),
            _ => String::new(),
        };
        lines.push(CodeLine::new(format!("    {init}"), values, false));
    }
    lines.extend([
        CodeLine::new(
            "    circlepoints(x, y);",
            if step.k == 0 {
                here.clone()
            } else {
                String::new()
            },
            step.k == 0,
        ),
        CodeLine::new(
            "    while (y > x) {",
            if decision.is_some() {
                format!("{y} > {x}")
            } else {
                format!("{y} > {x} is false: done")
            },
            true,
        ),
        CodeLine::new(
            "        if (d < 0)",
            decision
                .filter(|_| reveal)
                .map_or(String::new(), |d| format!("d = {}", d.d)),
            decision.is_some(),
        ),
        CodeLine::new(format!("            {}", code.e), update(e_taken), e_taken),
        CodeLine::new("        else {", "", se_taken),
        CodeLine::new(
            format!("            {}", code.se),
            update(se_taken),
            se_taken,
        ),
        CodeLine::new(
            "            y--;",
            if se_taken {
                format!("y = {}", y - 1)
            } else {
                String::new()
            },
            se_taken,
        ),
        CodeLine::new("        }", "", false),
        CodeLine::new(
            "        x++;",
            if decision.is_some() {
                format!("x = {}", x + 1)
            } else {
                String::new()
            },
            decision.is_some(),
        ),
        CodeLine::new(
            "        circlepoints(x, y);",
            if step.k > 0 { here } else { String::new() },
            step.k > 0,
        ),
        CodeLine::new("    }", "", false),
        CodeLine::new("}", "", false),
    ]);
    lines
}

/// The notes' Figure 4 for the pixel of `step`: all eight `pixel` calls run, each with the
/// absolute pixel it plots; repeats within the call, and calls that repeat the previous step's
/// pixels (the last step across the diagonal), are marked.
pub fn figure_4(trace: &CircleTrace, step: &CircleStep) -> Vec<CodeLine> {
    let points = circlepoints(step.offset);
    let previous = step
        .k
        .checked_sub(1)
        .and_then(|k| trace.step(k))
        .map(|s| circlepoints(s.offset));
    let mut lines = vec![CodeLine::new(
        "void circlepoints (int x, int y) {",
        format!("x = {}, y = {}", step.offset.x, step.offset.y),
        false,
    )];
    for (i, (code, offset)) in CIRCLEPOINTS_CODE.iter().zip(points).enumerate() {
        let p = trace.pixel(offset);
        let mut values = format!("({}, {})", p.x, p.y);
        if let Some(j) = points[..i].iter().position(|&q| q == offset) {
            values.push_str(&format!("  again, as {}", CIRCLEPOINTS_CODE[j]));
        } else if previous.is_some_and(|prev| prev.contains(&offset)) {
            values.push_str("  again, as in the previous step");
        }
        lines.push(CodeLine::new(format!("    {code}"), values, true));
    }
    lines.push(CodeLine::new("}", "", false));
    lines
}

/// The comparison checks first octants pixel by pixel up to this many steps (past the f32
/// divergence radius, whose octant has about 5.9 million).
pub const COMPARE_STEPS_MAX: u64 = 8_000_000;

/// One variant in the side-by-side comparison of [`compare_variants`].
#[derive(Clone, Debug)]
pub struct VariantRow {
    /// The variant.
    pub variant: CircleVariant,
    /// Its trace; `None` where the variant refuses the radius (f32 past 2²⁴).
    pub trace: Option<CircleTrace>,
    /// Whether it walks the same first octant as the integer form.
    pub verdict: &'static str,
}

/// Every variant on the circle of `setup` (its own variant ignored), each compared pixel by
/// pixel with the integer form. Costs up to a few runs of an octant of
/// [`COMPARE_STEPS_MAX`] steps, so the app runs it as a background job ([`Comparing`]);
/// `keep_going` is told the fraction done and stops the work (`None`) when it returns false.
pub fn compare_variants(
    setup: &CircleSetup,
    keep_going: &mut dyn FnMut(f32) -> bool,
) -> Option<Vec<VariantRow>> {
    crate::work::run(&mut Comparing::new(*setup), keep_going)
}

/// Octant steps one [`Comparing`] step compares, a few milliseconds' worth: whole octants of
/// millions of steps would stall a browser's frame for a second.
const COMPARE_STEPS_PER_STEP: u64 = 200_000;

/// [`compare_variants`] in steps: one variant's trace per step, then each variant's comparison
/// with the integer form, [`COMPARE_STEPS_PER_STEP`] steps of the octant at a time.
pub struct Comparing {
    setup: CircleSetup,
    traces: Vec<(CircleVariant, Option<CircleTrace>)>,
    rows: Vec<VariantRow>,
    /// The next step of the current variant's octant to compare with the reference's.
    compared: u64,
}

impl Comparing {
    /// The comparison on the circle of `setup`, nothing done yet.
    pub fn new(setup: CircleSetup) -> Comparing {
        Comparing {
            setup,
            traces: Vec::new(),
            rows: Vec::new(),
            compared: 0,
        }
    }
}

impl crate::work::Task for Comparing {
    type Output = Vec<VariantRow>;

    fn step(&mut self) -> crate::work::Step<Vec<VariantRow>> {
        use crate::work::Step;
        let all = CircleVariant::ALL;
        let count = all.len();
        if self.traces.len() < count {
            let variant = all[self.traces.len()];
            let trace = CircleTrace::new(self.setup.center, self.setup.radius, variant).ok();
            self.traces.push((variant, trace));
            return Step::Pending(self.traces.len() as f32 / (2 * count) as f32);
        }
        let reference = self
            .traces
            .iter()
            .find(|(v, _)| *v == CircleVariant::Integer)
            .and_then(|(_, t)| t.as_ref())
            .filter(|t| t.decision_count() <= COMPARE_STEPS_MAX);
        let (variant, trace) = &self.traces[self.rows.len()];
        let verdict = match (trace, reference) {
            (None, _) => "not available for this radius",
            (Some(t), Some(reference)) if t.decision_count() != reference.decision_count() => {
                "DIFFERENT pixels"
            }
            (Some(t), Some(reference)) => {
                let k = self.compared;
                let same = t
                    .steps_from(k)
                    .take(COMPARE_STEPS_PER_STEP as usize)
                    .map(|s| s.offset)
                    .eq(reference
                        .steps_from(k)
                        .take(COMPARE_STEPS_PER_STEP as usize)
                        .map(|s| s.offset));
                self.compared = k + COMPARE_STEPS_PER_STEP;
                if same && self.compared <= t.decision_count() {
                    let within = self.compared as f32 / (t.decision_count() + 1) as f32;
                    let done = count as f32 + self.rows.len() as f32 + within;
                    return Step::Pending(done / (2 * count) as f32);
                }
                if same {
                    "same pixels"
                } else {
                    "DIFFERENT pixels"
                }
            }
            (Some(_), None) if variant.is_exact() => "same pixels (proved by the tests)",
            (Some(_), None) => "too long to compare here",
        };
        self.rows.push(VariantRow {
            variant: *variant,
            trace: trace.clone(),
            verdict,
        });
        self.compared = 0;
        if self.rows.len() == count {
            Step::Done(std::mem::take(&mut self.rows))
        } else {
            Step::Pending((count + self.rows.len()) as f32 / (2 * count) as f32)
        }
    }
}

impl super::Check for CircleLesson {
    fn check(&self) -> Result<(), String> {
        let limit = crate::raster::circle::max_radius(self.center, self.variant);
        if !(0..=limit).contains(&self.radius) {
            return Err(format!(
                "R is {}; it must be 0 to {limit} for this centre and variant",
                self.radius
            ));
        }
        self.stepper.check()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The notes' Figure 3, ported line for line (in `f64`, as printed): the first octant.
    fn notes_figure_3(radius: i32) -> Vec<(i32, i32)> {
        let (mut x, mut y) = (0, radius);
        let mut d = 1.25 - f64::from(radius);
        let mut octant = vec![(x, y)];
        while y > x {
            if d < 0.0 {
                d += 2.0 * f64::from(x) + 3.0;
            } else {
                d += 2.0 * f64::from(x - y) + 5.0;
                y -= 1;
            }
            x += 1;
            octant.push((x, y));
        }
        octant
    }

    /// The radii an erratum lists after "R = ", up to its "…".
    fn listed_radii(text: &str) -> Vec<i32> {
        let start = text.find("R = 1, 2, 5").expect("the list") + "R = ".len();
        let end = start + text[start..].find('…').expect("an open list");
        text[start..end]
            .split(',')
            .filter_map(|r| r.trim().parse().ok())
            .collect()
    }

    #[test]
    fn the_diagonal_crossing_radii_are_those_of_figure_3() {
        let crossing = |r: i32| {
            let &(x, y) = notes_figure_3(r).last().expect("a pixel");
            y < x
        };
        let erratum = ERRATA
            .iter()
            .find(|(claim, _)| claim.contains("past the diagonal"))
            .expect("the erratum")
            .1;
        let errata = include_str!("../../docs/errata.md");
        let lesson = include_str!("../../docs/lessons/circles.md");
        for listed in [erratum, errata, lesson].map(listed_radii) {
            let last = *listed.last().expect("radii");
            let derived: Vec<i32> = (1..=last).filter(|&r| crossing(r)).collect();
            assert_eq!(listed, derived);
        }
        for r in 0..=300 {
            let trace = CircleTrace::new(IVec2::ZERO, i64::from(r), CircleVariant::Integer)
                .expect("small circle");
            assert_eq!(trace.crosses_diagonal(), crossing(r), "R = {r}");
        }
    }

    #[test]
    fn circlepoints_plots_each_pixel_of_r_1_four_times() {
        let mut counts = std::collections::HashMap::new();
        for (x, y) in notes_figure_3(1) {
            for p in [
                (x, y),
                (-x, y),
                (x, -y),
                (-x, -y),
                (y, x),
                (-y, x),
                (y, -x),
                (-y, -x),
            ] {
                *counts.entry(p).or_insert(0) += 1;
            }
        }
        assert_eq!(counts.len(), 4);
        assert!(counts.values().all(|&n| n == 4));
        let r1 = presets()
            .into_iter()
            .find(|p| p.case.radius == 1)
            .expect("preset");
        assert!(r1.description.contains("four times"), "{}", r1.description);
    }

    #[test]
    fn csv_lists_the_decisions_made() {
        let lesson = CircleLesson::default();
        let csv = table_csv(&lesson.trace(), 4).expect("short table");
        assert_eq!(
            csv,
            "k,x,y,d,choice\n0,0,10,-8.75,E\n1,1,10,-5.75,E\n2,2,10,-0.75,E\n3,3,10,6.25,SE\n"
        );
        let integer = CircleTrace::new(IVec2::ZERO, 10, CircleVariant::Integer).expect("valid");
        let csv = table_csv(&integer, 4).expect("short table");
        assert_eq!(
            csv,
            "k,x,y,d,choice\n0,0,10,-9,E\n1,1,10,-6,E\n2,2,10,-1,E\n3,3,10,6,SE\n"
        );
    }

    #[test]
    fn the_even_r_10_case_lists_the_default_variant_s_d() {
        let why = presets()
            .into_iter()
            .find(|p| p.name == "Even R = 10")
            .expect("preset")
            .description;
        let trace = CircleTrace::new(IVec2::ZERO, 10, CircleVariant::default()).expect("valid");
        let ds: Vec<String> = trace
            .steps()
            .filter_map(|s| {
                s.decision
                    .map(|d| d.d.as_f64().to_string().replace('-', "−"))
            })
            .collect();
        assert_eq!(ds.len(), 7);
        assert!(
            why.contains(&ds.join(", ").replacen(", ", ", then ", 1)),
            "{why} {ds:?}"
        );
    }

    #[test]
    fn csv_of_a_huge_table_is_refused() {
        let trace = CircleTrace::new(IVec2::ZERO, MAX_RADIUS, CircleVariant::Integer).expect("ok");
        assert!(table_csv(&trace, u64::MAX).is_err());
    }

    #[test]
    fn figure_3_marks_the_branch_taken_and_the_end() {
        let mut lesson = CircleLesson::default();
        let trace = lesson.trace();
        let active = |lesson: &CircleLesson| -> Vec<String> {
            figure_3(&trace, &lesson.current(), true)
                .into_iter()
                .filter(|l| l.active)
                .map(|l| l.code.trim().to_owned())
                .collect()
        };
        assert_eq!(
            active(&lesson),
            [
                "circlepoints(x, y);",
                "while (y > x) {",
                "if (d < 0)",
                "d += 2.0 * x + 3.0;",
                "x++;"
            ]
        );
        lesson.stepper.position = 3;
        assert!(active(&lesson).contains(&"y--;".to_owned()));
        lesson.stepper.position = trace.decision_count();
        assert_eq!(active(&lesson), ["while (y > x) {", "circlepoints(x, y);"]);
    }

    #[test]
    fn figure_4_marks_the_repeated_pixels() {
        let trace = CircleTrace::new(IVec2::new(100, 0), 7, CircleVariant::Integer).expect("ok");
        let first = figure_4(&trace, &trace.step(0).expect("step 0"));
        assert_eq!(first.len(), 10);
        assert_eq!(first[1].values, "(100, 7)");
        assert!(first[2].values.contains("again, as pixel(x, y);"));
        let crossing = CircleTrace::new(IVec2::ZERO, 5, CircleVariant::Integer).expect("ok");
        let last = crossing.step(crossing.decision_count()).expect("last step");
        let lines = figure_4(&crossing, &last);
        assert!(lines[1..9].iter().all(|l| l.values.contains("again")));
    }

    #[test]
    fn quiz_counts_right_and_wrong_answers() {
        let mut lesson = CircleLesson::default();
        lesson.answer(CircleChoice::E);
        lesson.answer(CircleChoice::SE);
        assert_eq!((lesson.quiz.asked, lesson.quiz.correct), (2, 1));
        assert_eq!(lesson.stepper.position, 2);
    }

    #[test]
    fn an_invalid_circle_keeps_the_last_good_one() {
        let mut lesson = CircleLesson::default();
        let near_edge = IVec2::new(i32::MAX - 3, 0);
        assert!(
            lesson
                .set_circle(near_edge, 4, CircleVariant::Integer)
                .is_err()
        );
        assert_eq!((lesson.center, lesson.radius), (IVec2::ZERO, 10));
        assert!(
            lesson
                .set_circle(near_edge, 3, CircleVariant::Integer)
                .is_ok()
        );
        lesson.radius = 1000;
        lesson.clamp();
        assert_eq!(lesson.radius, 3);
    }

    #[test]
    fn every_preset_is_valid_and_shows_what_it_says() {
        for preset in presets() {
            let mut lesson = CircleLesson::default();
            lesson.apply(&preset);
            let variant = lesson.variant;
            assert!(
                CircleTrace::new(preset.case.center, preset.case.radius, variant).is_ok(),
                "{}",
                preset.name
            );
        }
        let diagonal =
            CircleTrace::new(IVec2::ZERO, DIAGONAL_END_RADIUS, CircleVariant::Integer).expect("ok");
        assert!(diagonal.ends_on_diagonal() && !diagonal.crosses_diagonal());
        let crossing = CircleTrace::new(
            IVec2::ZERO,
            DIAGONAL_CROSSING_RADIUS,
            CircleVariant::Integer,
        )
        .expect("ok");
        assert!(crossing.crosses_diagonal());
    }
}
