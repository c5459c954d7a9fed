//! The Lines lesson's state and everything it derives from it, without any GUI (notes, section 1).
//!
//! The state is plain data: two endpoints, a tie rule and a stepper position. The trace, the step
//! table, the Figure 1 listing with its highlighted line and the quiz all follow from it, so the
//! app, the CLI and the tests drive the same lesson.

use glam::IVec2;
use serde::{Deserialize, Serialize};

use super::quiz::{Quiz, QuizFeedback};
use super::{CodeLine, Preset};
use crate::error::Error;
use crate::raster::line::{Choice, LineStep, LineTrace, TieRule};
use crate::raster::stepper::Stepper;

/// The lesson as the student left it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct LineLesson {
    /// First endpoint, in pixels.
    pub from: IVec2,
    /// Last endpoint, in pixels.
    pub to: IVec2,
    /// What a tie (`d = 0`) does.
    pub tie: TieRule,
    /// How many decisions have been made.
    pub stepper: Stepper,
    /// Overlay the pixels of the reversed line `to → from`.
    pub show_reverse: bool,
    /// Predict-the-choice mode and its score.
    pub quiz: Quiz<Choice>,
}

impl Default for LineLesson {
    fn default() -> Self {
        LineLesson {
            from: IVec2::new(0, 0),
            to: IVec2::new(8, 3),
            tie: TieRule::default(),
            stepper: Stepper::default(),
            show_reverse: false,
            quiz: Quiz::default(),
        }
    }
}

/// The parts of the lesson that an undo restores: what the student set up, not how far they
/// stepped.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LineSetup {
    /// First endpoint.
    pub from: IVec2,
    /// Last endpoint.
    pub to: IVec2,
    /// Tie rule.
    pub tie: TieRule,
    /// Reverse overlay on or off.
    pub show_reverse: bool,
}

impl LineLesson {
    /// The line being drawn.
    pub fn trace(&self) -> LineTrace {
        LineTrace::new(self.from, self.to, self.tie)
    }

    /// What undo and redo compare.
    pub fn setup(&self) -> LineSetup {
        LineSetup {
            from: self.from,
            to: self.to,
            tie: self.tie,
            show_reverse: self.show_reverse,
        }
    }

    /// Restores a setup (undo, redo), keeping the position where it is valid and the quiz as
    /// it is: stepping and answering are not edits.
    pub fn apply_setup(&mut self, setup: LineSetup) {
        self.from = setup.from;
        self.to = setup.to;
        self.tie = setup.tie;
        self.show_reverse = setup.show_reverse;
        self.clamp();
    }

    /// Loads a preset: its endpoints, its tie rule if it names one, and a fresh start.
    pub fn apply(&mut self, preset: &Preset<LineCase>) {
        let case = &preset.case;
        self.from = case.from;
        self.to = case.to;
        if let Some(tie) = case.tie {
            self.tie = tie;
        }
        self.show_reverse = case.show_reverse;
        self.stepper.reset();
    }

    /// The step at the current position: the pixel just plotted and the decision about to be made.
    pub fn current(&self) -> LineStep {
        let trace = self.trace();
        let k = self.stepper.position.min(trace.decision_count());
        // `k` is clamped to `0..=du`, where `step` always answers.
        trace.step(k).unwrap_or(LineStep {
            k: 0,
            pixel: self.from,
            decision: None,
        })
    }

    /// Makes the position valid for the current line (after an edit).
    pub fn clamp(&mut self) {
        let len = self.trace().decision_count();
        self.stepper.clamp(len);
    }

    /// Answers the quiz for the current decision; advances and returns the feedback, or `None`
    /// at the end of the line.
    pub fn answer(&mut self, guess: Choice) -> Option<QuizFeedback<Choice>> {
        let trace = self.trace();
        let step = self.current();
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

/// What a preset sets: a line, and a tie rule only when the case is about one (otherwise the
/// student's rule stays, so a case can be compared under both).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineCase {
    /// First endpoint.
    pub from: IVec2,
    /// Last endpoint.
    pub to: IVec2,
    /// A tie rule the case is about, if any.
    pub tie: Option<TieRule>,
    /// Whether the case turns the reverse overlay on.
    pub show_reverse: bool,
}

const fn preset(
    name: &'static str,
    description: &'static str,
    from: IVec2,
    to: IVec2,
) -> Preset<LineCase> {
    Preset {
        name,
        description,
        case: LineCase {
            from,
            to,
            tie: None,
            show_reverse: false,
        },
    }
}

/// The hard cases of the lesson.
pub fn presets() -> Vec<Preset<LineCase>> {
    let max = i32::MAX;
    let min = i32::MIN;
    vec![
        preset(
            "Figure 1 case",
            "0 < dy/dx < 1, the case the notes derive: dx = 8, dy = 3, under the notes' \
             rule. The tie at k = 3 takes NE to (4, 2), as Figure 1 does.",
            IVec2::new(0, 0),
            IVec2::new(8, 3),
        )
        .with(|c| c.tie = Some(TieRule::Diagonal)),
        preset(
            "Slope ½ (ties)",
            "Every other midpoint lies exactly on the line (d = 0). With the notes' rule \
             the line drawn backwards lights different pixels.",
            IVec2::new(0, 0),
            IVec2::new(10, 5),
        )
        .with(|c| {
            c.tie = Some(TieRule::Diagonal);
            c.show_reverse = true;
        }),
        preset(
            "Slope ½, symmetric fix",
            "The same ties under the symmetric rule: every tie rounds toward the smaller \
             y, whichever end the line starts from, so both directions light one set.",
            IVec2::new(0, 0),
            IVec2::new(10, 5),
        )
        .with(|c| {
            c.tie = Some(TieRule::Symmetric);
            c.show_reverse = true;
        }),
        preset(
            "Slope 1",
            "dx = dy: d never changes and every step is diagonal.",
            IVec2::new(0, 0),
            IVec2::new(8, 8),
        ),
        preset(
            "Vertical (dx = 0)",
            "y is the major axis and dv = 0: every step is straight.",
            IVec2::new(3, 0),
            IVec2::new(3, 9),
        ),
        preset(
            "Horizontal (dy = 0)",
            "dv = 0: d stays negative and every step is straight.",
            IVec2::new(0, 2),
            IVec2::new(10, 2),
        ),
        preset(
            "Negative slope",
            "dy < 0: the diagonal move is SE instead of NE.",
            IVec2::new(0, 6),
            IVec2::new(11, 1),
        ),
        preset(
            "Steep",
            "|dy| > |dx|: y becomes the major axis and the moves are N and NE.",
            IVec2::new(1, 0),
            IVec2::new(4, 10),
        ),
        preset(
            "Swapped endpoints",
            "The Figure 1 case drawn from (8, 3) back to (0, 0): moves W and SW.",
            IVec2::new(8, 3),
            IVec2::new(0, 0),
        ),
        preset(
            "Zero length",
            "Both endpoints equal: one pixel and no decision.",
            IVec2::new(4, 4),
            IVec2::new(4, 4),
        ),
        preset(
            "Very long line",
            "3,000 pixels: the decision variable stays bounded by 2·du.",
            IVec2::new(0, 0),
            IVec2::new(2999, 1234),
        ),
        preset(
            "Near +2³¹",
            "Endpoints at the top of the i32 range: dx and d are computed in 64 bits.",
            IVec2::new(max - 12, max - 5),
            IVec2::new(max, max),
        ),
        preset(
            "Near −2³¹",
            "Endpoints at the bottom of the i32 range.",
            IVec2::new(min, min + 7),
            IVec2::new(min + 12, min),
        ),
        preset(
            "Whole i32 range",
            "From −2³¹ to 2³¹ − 1: 2³² pixels. Any step is computed directly, without overflow.",
            IVec2::new(min, min),
            IVec2::new(max, 1_000_000_007),
        ),
    ]
}

/// Where the midpoint line algorithm comes from (notes §1's opening).
pub const HISTORY: super::Reasoning = super::Reasoning {
    title: "Where the algorithm comes from",
    body: "Bresenham (1965) had the original idea, drawing lines on a digital plotter with \
           integer additions only; Pitteway (1967) gave the midpoint formulation, deciding by \
           the sign of F at the midpoint between the two candidates; the version in the notes, \
           and here, is due to Van Aken (1984).",
};

/// What "first octant" means in this lesson, where the student meets the word (the Circles
/// lesson's is a different eighth of the plane).
pub const FIRST_OCTANT: &str = "The first octant here is the notes' §1 case 0 ≤ dy ≤ dx: the \
     directions 0°–45° from the x axis, with the moves E and NE. (In Circles, the first octant is \
     §2's arc from (0, R) at the top to the diagonal x = y, the directions 45°–90°, with the \
     moves E and SE.)";

/// Where the notes' §1 text disagrees with the math, and what the lesson does instead (the
/// lesson shows these; docs/errata.md says the same at more length).
pub const ERRATA: [(&str, &str); 4] = [
    (
        "“if d < 0 … else if d > 0 …” leaves d = 0 undefined.",
        "Read literally, a tie runs only the first bullet, increment x: y and d stay, so d is \
         0 again at every later decision and the line runs straight on — (0, 0) → (8, 3) ties \
         at k = 3 and ends at (8, 1). The explanation of a line's first tie says where it would \
         end. Figure 1 treats d = 0 like d > 0; here that is the “diagonal” tie rule.",
    ),
    (
        "Treating every tie like d > 0 is not reversible.",
        "It rounds ties away from the start, so B→A lights other pixels than A→B. The notes' \
         rule is the default here, so the app lights what the notes do; the “symmetric” rule \
         is the fix: it rounds toward the smaller minor coordinate in both directions.",
    ),
    (
        "Figure 1 is for “slope less than 1”.",
        "It needs 0 ≤ dy ≤ dx (it only increments x and y) and handles slopes 0 and 1 too. The \
         listing here is the notes' code where it applies, and generalized to all eight octants \
         elsewhere.",
    ),
    (
        "L and H name pixels in the text but increments in Figure 1.",
        "Here L = 2dy and H = 2(dy − dx) are the increments, as in the code; the pixels are \
         named by their move (E, NE, …).",
    ),
];

/// The decisions `0..upto` as CSV: `k,x,y,d,choice`.
pub fn table_csv(trace: &LineTrace, upto: u64) -> Result<String, Error> {
    super::step_table_csv(trace, upto, "use `rasterlab trace line` for longer lines")
}

/// The C statement for a unit move, e.g. `x++;` or `x--; y++;`.
fn move_code(step: IVec2) -> String {
    let axis = |name: &str, s: i32| match s {
        1 => format!("{name}++;"),
        -1 => format!("{name}--;"),
        _ => String::new(),
    };
    [axis("x", step.x), axis("y", step.y)]
        .into_iter()
        .filter(|s| !s.is_empty())
        .collect::<Vec<_>>()
        .join(" ")
}

/// Whether the notes' Figure 1, exactly as printed, draws this line: `0 ≤ dy ≤ dx` (it only
/// increments x and y) under the notes' tie rule (`if (d < 0) … else …`).
pub fn figure_1_verbatim(trace: &LineTrace) -> bool {
    trace.tie == TieRule::Diagonal
        && !trace.steep
        && trace.major_step.x >= 0
        && trace.minor_step.y >= 0
}

/// The listing's title: the notes' figure, or its generalization.
pub fn figure_1_title(trace: &LineTrace) -> &'static str {
    if figure_1_verbatim(trace) {
        "Figure 1"
    } else {
        "Figure 1, generalized to this octant and tie rule"
    }
}

/// The Figure 1 listing for this line, with its values and the lines that run at `step` marked:
/// the notes' code as printed when it draws this line ([`figure_1_verbatim`]), otherwise its
/// generalization to every octant and tie rule. At the last pixel, only the final
/// `pixel(x1, y1)` runs. Without `reveal` (a quiz question still open) `d` and the branch taken
/// stay hidden.
pub fn figure_1(trace: &LineTrace, step: &LineStep, reveal: bool) -> Vec<CodeLine> {
    if figure_1_verbatim(trace) {
        notes_figure_1(trace, step, reveal)
    } else {
        generalized_figure_1(trace, step, reveal)
    }
}

/// The notes' Figure 1, line for line.
fn notes_figure_1(trace: &LineTrace, step: &LineStep, reveal: bool) -> Vec<CodeLine> {
    let decision = step.decision;
    let in_loop = decision.is_some();
    let shown = decision.filter(|_| reveal);
    let straight = shown.is_some_and(|d| d.choice == Choice::Straight);
    let diagonal = shown.is_some_and(|d| d.choice == Choice::Diagonal);
    let when = |active: bool, values: String| if active { values } else { String::new() };
    let fixed = |code: &str| CodeLine::new(code, "", false);
    vec![
        fixed("void line (int x0, int y0, int x1, int y1)"),
        fixed("{"),
        CodeLine::new("    int dx = x1 - x0;", format!("dx = {}", trace.du), false),
        CodeLine::new("    int dy = y1 - y0;", format!("dy = {}", trace.dv), false),
        CodeLine::new(
            "    int d = 2 * dy - dx;",
            format!("d = {}", trace.d_initial()),
            false,
        ),
        CodeLine::new(
            "    int L = 2 * dy;",
            format!("L = {}", trace.l_increment()),
            false,
        ),
        CodeLine::new(
            "    int H = 2 * (dy - dx);",
            format!("H = {}", trace.h_increment()),
            false,
        ),
        fixed("    int x = x0;"),
        fixed("    int y = y0;"),
        CodeLine::new(
            "    for (; x < x1; x++)",
            when(in_loop, format!("x = {}", step.pixel.x)),
            in_loop,
        ),
        fixed("    {"),
        CodeLine::new(
            "        pixel(x, y);",
            when(in_loop, format!("({}, {})", step.pixel.x, step.pixel.y)),
            in_loop,
        ),
        CodeLine::new(
            "        if (d < 0)",
            shown.map_or(String::new(), |d| format!("d = {}", d.d)),
            in_loop,
        ),
        CodeLine::new(
            "            d += L;",
            when(straight, trace.choice_name(Choice::Straight).to_owned()),
            straight,
        ),
        CodeLine::new("        else", "", diagonal),
        fixed("        {"),
        CodeLine::new(
            "            d += H;",
            when(diagonal, trace.choice_name(Choice::Diagonal).to_owned()),
            diagonal,
        ),
        CodeLine::new("            y++;", "", diagonal),
        fixed("        }"),
        fixed("    }"),
        CodeLine::new(
            "    pixel(x1, y1);",
            when(!in_loop, format!("({}, {})", trace.to.x, trace.to.y)),
            !in_loop,
        ),
        fixed("}"),
    ]
}

/// Figure 1 generalized to every octant (by the major and minor axes) and every tie rule.
fn generalized_figure_1(trace: &LineTrace, step: &LineStep, reveal: bool) -> Vec<CodeLine> {
    let straight = move_code(trace.major_step);
    let diagonal = move_code(trace.choice_step(Choice::Diagonal));
    let straight = if straight.is_empty() {
        "/* zero length */".to_owned()
    } else {
        straight
    };
    let test = if trace.tie_steps() {
        "if (d < 0)"
    } else {
        "if (d <= 0)"
    };
    let tie_note = match (trace.tie, trace.tie_steps()) {
        (TieRule::Symmetric, true) => "symmetric: d = 0 takes H here",
        (TieRule::Symmetric, false) => "symmetric: d = 0 takes L here",
        (_, true) => "d = 0 takes H",
        (_, false) => "d = 0 takes L",
    };
    let (u, v) = if trace.steep { ("y", "x") } else { ("x", "y") };
    let decision = step.decision;
    let in_loop = decision.is_some();
    let shown = decision.filter(|_| reveal);
    let straight_taken = shown.is_some_and(|d| d.choice == Choice::Straight);
    let diagonal_taken = shown.is_some_and(|d| d.choice == Choice::Diagonal);
    let d_now = shown.map_or(String::new(), |d| format!("d = {}", d.d));
    let line = |code: String, values: String, active: bool| CodeLine {
        code,
        values,
        active,
    };
    vec![
        line(
            "void line(int x0, int y0, int x1, int y1)".into(),
            String::new(),
            false,
        ),
        line("{".into(), String::new(), false),
        line(
            format!("    int du = |{u}1 - {u}0|;  /* major */"),
            format!("du = {}", trace.du),
            false,
        ),
        line(
            format!("    int dv = |{v}1 - {v}0|;  /* minor */"),
            format!("dv = {}", trace.dv),
            false,
        ),
        line(
            "    int d = 2 * dv - du;".into(),
            format!("d = {}", trace.d_initial()),
            false,
        ),
        line(
            "    int L = 2 * dv;".into(),
            format!("L = {}", trace.l_increment()),
            false,
        ),
        line(
            "    int H = 2 * (dv - du);".into(),
            format!("H = {}", trace.h_increment()),
            false,
        ),
        line("    int x = x0, y = y0;".into(), String::new(), false),
        line(
            "    for (int k = 0; k < du; k++)".into(),
            if in_loop {
                format!("k = {}", step.k)
            } else {
                String::new()
            },
            in_loop,
        ),
        line("    {".into(), String::new(), false),
        line(
            "        pixel(x, y);".into(),
            if in_loop {
                format!("({}, {})", step.pixel.x, step.pixel.y)
            } else {
                String::new()
            },
            in_loop,
        ),
        line(
            format!("        {test}"),
            format!("{d_now}  {tie_note}"),
            in_loop,
        ),
        line(
            format!("            {{ d += L; {straight} }}"),
            if straight_taken {
                trace.choice_name(Choice::Straight).to_owned()
            } else {
                String::new()
            },
            straight_taken,
        ),
        line("        else".into(), String::new(), diagonal_taken),
        line(
            format!("            {{ d += H; {diagonal} }}"),
            if diagonal_taken {
                trace.choice_name(Choice::Diagonal).to_owned()
            } else {
                String::new()
            },
            diagonal_taken,
        ),
        line("    }".into(), String::new(), false),
        line(
            "    pixel(x1, y1);".into(),
            if in_loop {
                String::new()
            } else {
                format!("({}, {})", trace.to.x, trace.to.y)
            },
            !in_loop,
        ),
        line("}".into(), String::new(), false),
    ]
}

impl super::Check for LineLesson {
    /// Any two 32-bit endpoints make a line; only the stepper's speed can be out of range.
    fn check(&self) -> Result<(), String> {
        self.stepper.check()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_lists_the_decisions_made() {
        let lesson = LineLesson::default();
        let csv = table_csv(&lesson.trace(), 3).expect("short table");
        assert_eq!(csv, "k,x,y,d,choice\n0,0,0,-2,E\n1,1,0,4,NE\n2,2,1,-6,E\n");
    }

    #[test]
    fn csv_of_a_huge_table_is_refused() {
        let trace = LineTrace::new(
            IVec2::new(i32::MIN, 0),
            IVec2::new(i32::MAX, 0),
            TieRule::Symmetric,
        );
        assert!(table_csv(&trace, u64::MAX).is_err());
    }

    /// The notes' Figure 1, ported line for line: what the listing must show and light.
    fn notes_figure_1_pixels(x0: i32, y0: i32, x1: i32, y1: i32) -> Vec<IVec2> {
        let mut pixels = Vec::new();
        let (dx, dy) = (x1 - x0, y1 - y0);
        let (mut d, l, h) = (2 * dy - dx, 2 * dy, 2 * (dy - dx));
        let (mut x, mut y) = (x0, y0);
        while x < x1 {
            pixels.push(IVec2::new(x, y));
            if d < 0 {
                d += l;
            } else {
                d += h;
                y += 1;
            }
            x += 1;
        }
        pixels.push(IVec2::new(x1, y1));
        pixels
    }

    const NOTES_FIGURE_1: &str = "void line (int x0, int y0, int x1, int y1)
{
    int dx = x1 - x0;
    int dy = y1 - y0;
    int d = 2 * dy - dx;
    int L = 2 * dy;
    int H = 2 * (dy - dx);
    int x = x0;
    int y = y0;
    for (; x < x1; x++)
    {
        pixel(x, y);
        if (d < 0)
            d += L;
        else
        {
            d += H;
            y++;
        }
    }
    pixel(x1, y1);
}";

    #[test]
    fn the_default_is_the_notes_figure_1() {
        let lesson = LineLesson::default();
        let trace = lesson.trace();
        let pixels: Vec<IVec2> = trace.steps().map(|s| s.pixel).collect();
        assert_eq!(pixels, notes_figure_1_pixels(0, 0, 8, 3));
        assert!(
            pixels.contains(&IVec2::new(4, 2)),
            "the tie at k = 3 goes NE"
        );
        assert_eq!(figure_1_title(&trace), "Figure 1");
        let code: Vec<String> = figure_1(&trace, &lesson.current(), true)
            .into_iter()
            .map(|l| l.code)
            .collect();
        assert_eq!(code.join("\n"), NOTES_FIGURE_1);
    }

    #[test]
    fn the_figure_1_preset_lights_what_the_notes_light_under_any_rule() {
        let case = presets()
            .into_iter()
            .find(|p| p.name == "Figure 1 case")
            .expect("the preset");
        for tie in TieRule::ALL {
            let mut lesson = LineLesson {
                tie,
                ..LineLesson::default()
            };
            lesson.apply(&case);
            let pixels: Vec<IVec2> = lesson.trace().steps().map(|s| s.pixel).collect();
            assert_eq!(pixels, notes_figure_1_pixels(0, 0, 8, 3), "from {tie:?}");
        }
    }

    #[test]
    fn other_octants_and_rules_get_the_generalized_listing() {
        let steep = LineTrace::new(IVec2::ZERO, IVec2::new(2, 9), TieRule::Diagonal);
        let symmetric = LineTrace::new(IVec2::ZERO, IVec2::new(8, 3), TieRule::Symmetric);
        for trace in [steep, symmetric] {
            assert_ne!(figure_1_title(&trace), "Figure 1");
        }
        let first = symmetric.step(0).expect("first step");
        let code: Vec<String> = figure_1(&symmetric, &first, true)
            .into_iter()
            .map(|l| l.code.trim().to_owned())
            .collect();
        assert!(code.contains(&"if (d <= 0)".to_owned()));
    }

    #[test]
    fn figure_1_marks_the_branch_taken_and_the_final_pixel() {
        let mut lesson = LineLesson::default();
        let trace = lesson.trace();
        let active = |lesson: &LineLesson| -> Vec<String> {
            figure_1(&trace, &lesson.current(), true)
                .into_iter()
                .filter(|l| l.active)
                .map(|l| l.code.trim().to_owned())
                .collect()
        };
        assert!(active(&lesson).contains(&"d += L;".to_owned()));
        assert!(!active(&lesson).contains(&"y++;".to_owned()));
        lesson.stepper.position = 1;
        assert!(active(&lesson).contains(&"d += H;".to_owned()));
        assert!(active(&lesson).contains(&"y++;".to_owned()));
        lesson.stepper.position = trace.decision_count();
        assert_eq!(active(&lesson), ["pixel(x1, y1);"]);
    }

    #[test]
    fn quiz_counts_right_and_wrong_answers() {
        let mut lesson = LineLesson::default();
        lesson.answer(Choice::Straight);
        lesson.answer(Choice::Straight);
        assert_eq!((lesson.quiz.asked, lesson.quiz.correct), (2, 1));
        assert_eq!(lesson.stepper.position, 2);
    }

    #[test]
    fn every_preset_has_a_consistent_trace() {
        for preset in presets() {
            let mut lesson = LineLesson::default();
            lesson.apply(&preset);
            let trace = lesson.trace();
            let last = trace.step(trace.decision_count()).expect("last step");
            assert_eq!(last.pixel, preset.case.to, "{}", preset.name);
        }
    }
}
