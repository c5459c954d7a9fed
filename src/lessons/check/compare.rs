//! The comparison: each written row against the trace's step of the same place (data rows
//! counted from 1, row `n` is step `k = n − 1`), cell by cell from the left, so the first
//! mistake is the first wrong cell of the first wrong row. The trace is the core's own
//! ([`StepTrace`]), pulled step by step as far as the table goes, so a line of 2³² pixels costs
//! no more than the rows written; the explanation of the wrong step is the lesson's own
//! ([`ExplainStep`]).
//!
//! A line's or circle's last pixel has no decision and no row in the CSV; the CLI's table
//! writes it as `k x y - end`. A written table may end with that row or without it.

use std::fmt;

use super::read::{Cell, Row, read_table};
use super::{Column, VALUE_TOLERANCE};
use crate::error::Error;
use crate::lessons::explain::{ExplainStep, Explanation};
use crate::num;
use crate::raster::circle::{CircleStep, CircleTrace, DecisionValue};
use crate::raster::line::{Choice, LineStep, LineTrace};
use crate::raster::step_table::StepTrace;
use crate::raster::triangle::{TraceValues, TriangleStep, TriangleTrace};

/// A trace a written table can be checked against.
pub trait CheckTable: ExplainStep {
    /// The column layouts a written table of this trace may have, each with a distinct number
    /// of columns; the first is the CSV's.
    fn layouts(&self) -> &'static [&'static [Column]];

    /// What `step` has in `column`, one of its layouts' columns.
    fn expected(&self, step: &Self::Step, column: Column) -> Expected;
}

/// What a cell of the trace holds, to compare a written cell against.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Expected {
    /// An integer, exactly.
    Int(i64),
    /// A value exactly (the circle's `d`, `−8.75`, an exact binary fraction).
    Exactly(f64),
    /// An interpolated value, within [`VALUE_TOLERANCE`].
    Near(f64),
    /// A word, in any case, or the notes' other name for it (the line's `L`, `H`).
    Word(&'static str, Option<&'static str>),
    /// No value: the last pixel's `d`.
    Dash,
}

impl Expected {
    /// Whether `cell` says the same.
    pub fn matches(self, cell: &Cell) -> bool {
        match (self, cell) {
            (Expected::Int(i), Cell::Number(n)) => n.is_int(i),
            (Expected::Exactly(x), Cell::Number(n)) => n.is_exactly(x),
            (Expected::Near(x), Cell::Number(n)) => (n.as_f64() - x).abs() <= VALUE_TOLERANCE,
            (Expected::Word(name, also), Cell::Word(w)) => {
                w.eq_ignore_ascii_case(name) || also.is_some_and(|a| w.eq_ignore_ascii_case(a))
            }
            (Expected::Dash, Cell::Dash) => true,
            _ => false,
        }
    }
}

impl fmt::Display for Expected {
    /// As the trace writes it; a near value to three places with its tolerance.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Expected::Int(i) => write!(f, "{i}"),
            Expected::Exactly(x) => f.write_str(&num::exact(*x)),
            Expected::Near(x) => write!(f, "{} (within ±{VALUE_TOLERANCE})", num::fixed(*x, 3)),
            Expected::Word(name, _) => f.write_str(name),
            Expected::Dash => f.write_str("-"),
        }
    }
}

/// What is wrong at the first mistake.
#[derive(Clone, Debug, PartialEq)]
pub enum Wrong {
    /// A cell differs from the trace's.
    Cell {
        /// The column.
        column: Column,
        /// Its place among the table's columns, from 0.
        index: usize,
        /// The cell as written (shortened for a message by [`num::quote`]).
        written: String,
        /// The trace's value.
        expected: Expected,
    },
    /// The table ends before the trace: the row that should come next, in the table's columns.
    Missing(String),
    /// The trace has ended; it has this many rows.
    Extra(u64),
}

/// The first mistake of a table.
#[derive(Clone, Debug, PartialEq)]
pub struct Mistake {
    /// The data row, from 1.
    pub row: usize,
    /// What is wrong there.
    pub wrong: Wrong,
    /// The lesson's explanation of the step the row should show, with its numbers (none for an
    /// extra row).
    pub explanation: Option<Explanation>,
}

impl fmt::Display for Mistake {
    /// `row N: …`, one line.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let row = self.row;
        match &self.wrong {
            Wrong::Cell {
                column,
                written,
                expected,
                ..
            } => write!(
                f,
                "row {row}: {} is {expected}, not {}",
                column.name(),
                num::quote(written)
            ),
            Wrong::Missing(next) => write!(f, "row {row}: missing; the trace goes on with {next}"),
            Wrong::Extra(rows) => write!(f, "row {row}: extra; the trace has {rows} rows"),
        }
    }
}

/// A written table checked against the trace.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// The columns the table was read with.
    pub columns: &'static [Column],
    /// The data rows as written, each cell's text.
    pub rows: Vec<Vec<String>>,
    /// The rows the trace has: its decisions, and the last pixel's row when the table goes on
    /// past them.
    pub trace_rows: u64,
    /// The rows that agree with the trace, anywhere in the table.
    pub right: usize,
    /// The first mistake, if any.
    pub mistake: Option<Mistake>,
}

impl Report {
    /// Whether every row is right and none is missing.
    pub fn all_right(&self) -> bool {
        self.mistake.is_none()
    }

    /// The rows right before the first mistake.
    pub fn right_before_mistake(&self) -> usize {
        self.mistake.as_ref().map_or(self.rows.len(), |m| m.row - 1)
    }

    /// "N of M rows right", with the rows a short table lacks.
    pub fn summary(&self) -> String {
        let short = if (self.rows.len() as u64) < self.trace_rows {
            format!("; the table stops after row {}", self.rows.len())
        } else {
            String::new()
        };
        format!(
            "{} of {} rows right{short}",
            num::count(self.right as u64),
            num::count(self.trace_rows)
        )
    }
}

impl fmt::Display for Report {
    /// The first mistake and its explanation, then the summary, as the CLI prints them.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(mistake) = &self.mistake {
            writeln!(f, "{mistake}")?;
            if let Some(explanation) = &mistake.explanation {
                write!(f, "{explanation}")?;
            }
        }
        writeln!(f, "{}", self.summary())
    }
}

/// Reads `text` as a table of `trace` and checks it; an error when it cannot be read.
pub fn check<T: CheckTable>(trace: &T, text: &str) -> Result<Report, Error> {
    let table = read_table(text, trace.layouts())?;
    let mut steps = trace.steps();
    let mut right = 0;
    let mut mistake = None;
    let decisions = trace.step_count();
    let all_steps = decisions + u64::from(trace.step(decisions).is_some());
    for (i, row) in table.rows.iter().enumerate() {
        let Some(step) = steps.next() else {
            mistake.get_or_insert(Mistake {
                row: i + 1,
                wrong: Wrong::Extra(all_steps),
                explanation: None,
            });
            break;
        };
        match first_wrong(trace, &step, table.columns, row) {
            None => right += 1,
            Some(wrong) if mistake.is_none() => {
                mistake = Some(Mistake {
                    row: i + 1,
                    wrong,
                    explanation: trace.explain_step(&step),
                });
            }
            Some(_) => {}
        }
    }
    let rows = table.rows.len() as u64;
    if mistake.is_none()
        && rows < decisions
        && let Some(step) = trace.step(rows)
    {
        let next: Vec<String> = table
            .columns
            .iter()
            .map(|c| trace.expected(&step, *c).to_string())
            .collect();
        mistake = Some(Mistake {
            row: table.rows.len() + 1,
            wrong: Wrong::Missing(next.join(" ")),
            explanation: trace.explain_step(&step),
        });
    }
    Ok(Report {
        columns: table.columns,
        rows: table.rows.into_iter().map(|r| r.written).collect(),
        trace_rows: if rows > decisions {
            all_steps
        } else {
            decisions
        },
        right,
        mistake,
    })
}

/// The first cell of `row` that differs from `step`.
fn first_wrong<T: CheckTable>(
    trace: &T,
    step: &T::Step,
    columns: &[Column],
    row: &Row,
) -> Option<Wrong> {
    columns
        .iter()
        .zip(&row.cells)
        .enumerate()
        .find_map(|(index, (column, cell))| {
            let expected = trace.expected(step, *column);
            (!expected.matches(cell)).then(|| Wrong::Cell {
                column: *column,
                index,
                written: row.written[index].clone(),
                expected,
            })
        })
}

/// The midpoint line's and circle's layouts: the CLI's and the notes' `k x y d choice`, or the
/// same without `k`.
const DECISION_LAYOUTS: &[&[Column]] = &[
    &[Column::K, Column::X, Column::Y, Column::D, Column::Choice],
    &[Column::X, Column::Y, Column::D, Column::Choice],
];

/// A decision step's cell; the last pixel's `d` is a dash and its choice `end`.
fn decision_cell(
    column: Column,
    k: u64,
    at: glam::IVec2,
    decision: Option<(Expected, Expected)>,
) -> Expected {
    match column {
        Column::K => Expected::Int(k as i64),
        Column::X => Expected::Int(i64::from(at.x)),
        Column::Y => Expected::Int(i64::from(at.y)),
        Column::D => decision.map_or(Expected::Dash, |(d, _)| d),
        Column::Choice => decision.map_or(Expected::Word("end", None), |(_, choice)| choice),
        // Not a column of the decision layouts.
        _ => Expected::Dash,
    }
}

impl CheckTable for LineTrace {
    fn layouts(&self) -> &'static [&'static [Column]] {
        DECISION_LAYOUTS
    }

    fn expected(&self, step: &LineStep, column: Column) -> Expected {
        let decision = step.decision.map(|dec| {
            let notes = match dec.choice {
                Choice::Straight => "L",
                Choice::Diagonal => "H",
            };
            (
                Expected::Int(dec.d),
                Expected::Word(self.choice_name(dec.choice), Some(notes)),
            )
        });
        decision_cell(column, step.k, step.pixel, decision)
    }
}

impl CheckTable for CircleTrace {
    fn layouts(&self) -> &'static [&'static [Column]] {
        DECISION_LAYOUTS
    }

    fn expected(&self, step: &CircleStep, column: Column) -> Expected {
        let decision = step.decision.map(|dec| {
            let d = match dec.d {
                DecisionValue::Int(d) => Expected::Int(d),
                DecisionValue::F64(d) => Expected::Exactly(d),
                DecisionValue::F32(d) => Expected::Exactly(f64::from(d)),
            };
            (d, Expected::Word(dec.choice.name(), None))
        });
        decision_cell(column, step.k, step.offset, decision)
    }
}

/// The triangle's layouts: the CSV's three components, with or without `k`.
const TRIANGLE_LAYOUTS: &[&[Column]] = &[
    &[
        Column::K,
        Column::Step,
        Column::X,
        Column::Y,
        Column::ValueX,
        Column::ValueY,
        Column::ValueZ,
    ],
    &[
        Column::Step,
        Column::X,
        Column::Y,
        Column::ValueX,
        Column::ValueY,
        Column::ValueZ,
    ],
];

/// Gouraud shading's layouts: also one intensity `I` for the three equal components.
const INTENSITY_LAYOUTS: &[&[Column]] = &[
    TRIANGLE_LAYOUTS[0],
    TRIANGLE_LAYOUTS[1],
    &[Column::K, Column::Step, Column::X, Column::Y, Column::Value],
    &[Column::Step, Column::X, Column::Y, Column::Value],
];

impl CheckTable for TriangleTrace {
    fn layouts(&self) -> &'static [&'static [Column]] {
        match self.values_kind() {
            TraceValues::Intensities => INTENSITY_LAYOUTS,
            TraceValues::Normals => TRIANGLE_LAYOUTS,
        }
    }

    fn expected(&self, step: &TriangleStep, column: Column) -> Expected {
        match column {
            Column::K => Expected::Int(step.k as i64),
            Column::Step => Expected::Word(self.row(step).map_or("", |(_, row)| row.step), None),
            Column::X => Expected::Int(i64::from(step.pixel.x)),
            Column::Y => Expected::Int(i64::from(step.pixel.y)),
            Column::ValueX | Column::Value => Expected::Near(step.value.x),
            Column::ValueY => Expected::Near(step.value.y),
            Column::ValueZ => Expected::Near(step.value.z),
            // Not a column of the triangle's layouts.
            Column::D | Column::Choice => Expected::Dash,
        }
    }
}

#[cfg(test)]
mod tests {
    use glam::IVec2;

    use super::*;
    use crate::lessons::explain::LineKind;
    use crate::raster::circle::CircleVariant;
    use crate::raster::line::TieRule;

    /// The notes' Figure 1 run by hand on the line (0, 0) → (8, 3): `d = 2dy − dx = −2`,
    /// `L = 2dy = 6`, `H = 2(dy − dx) = −10`, the tie at k = 3 taken as `d > 0`.
    const FIGURE_1: &str = "k x y d choice
0 0 0 -2 E
1 1 0 4 NE
2 2 1 -6 E
3 3 1 0 NE
4 4 2 -10 E
5 5 2 -4 E
6 6 2 2 NE
7 7 3 -8 E
";

    /// Figure 3 by hand for R = 10: `d = 5/4 − R = −8.75`, then `d += 2x + 3` after E and
    /// `d += 2(x − y) + 5` after SE, until `y ≤ x` at (7, 7).
    const FIGURE_3_R10: &str = "x, y, d, choice
0, 10, -35/4, E
1, 10, -5.75, E
2, 10, −0.75, E
3, 10, 6.25, SE
4, 9, -2.75, E
5, 9, 8.25, SE
6, 8, 5.25, SE
7, 7, -, end
";

    fn figure_1() -> LineTrace {
        LineTrace::new(IVec2::ZERO, IVec2::new(8, 3), TieRule::Diagonal)
    }

    fn checked<T: CheckTable>(trace: &T, text: &str) -> Report {
        check(trace, text).unwrap_or_else(|e| panic!("{e}"))
    }

    #[test]
    fn the_notes_figure_1_by_hand_is_right() {
        let report = checked(&figure_1(), FIGURE_1);
        assert!(report.all_right(), "{report}");
        assert_eq!(report.summary(), "8 of 8 rows right");
        // With the CLI's last row too, and the notes' L and H for the moves.
        let with_end = format!("{}8 8 3 - end\n", FIGURE_1.replace(" E\n", " L\n"));
        let report = checked(&figure_1(), &with_end);
        assert!(report.all_right(), "{report}");
        assert_eq!(report.summary(), "9 of 9 rows right");
    }

    #[test]
    fn the_notes_figure_3_by_hand_is_right() {
        let trace = CircleTrace::new(IVec2::ZERO, 10, CircleVariant::Float)
            .unwrap_or_else(|e| panic!("{e}"));
        let report = checked(&trace, FIGURE_3_R10);
        assert!(report.all_right(), "{report}");
        // The integer form's d = 1 − R is not the float variant's.
        let integer = FIGURE_3_R10.replace("-35/4", "-9");
        let report = checked(&trace, &integer);
        assert_eq!(
            report.mistake.as_ref().map(ToString::to_string).as_deref(),
            Some("row 1: d is -8.75, not '-9'")
        );
    }

    #[test]
    fn a_wrong_d_is_explained_with_that_step_s_numbers() {
        // A slip at k = 4: d = 0 + H = -10 written as d = 0 + L = 6.
        let table = FIGURE_1.replace("4 4 2 -10 E", "4 4 2 6 E");
        let report = checked(&figure_1(), &table);
        let mistake = report.mistake.clone().unwrap_or_else(|| panic!("{report}"));
        assert_eq!(mistake.row, 5);
        assert!(matches!(
            mistake.wrong,
            Wrong::Cell {
                column: Column::D,
                index: 3,
                ..
            }
        ));
        assert_eq!(mistake.to_string(), "row 5: d is -10, not '6'");
        let explanation = mistake.explanation.unwrap_or_default();
        assert_eq!(explanation.title, "Step 4 of 8");
        let substituted: Vec<&str> = explanation
            .of_kind(LineKind::Substituted)
            .map(|l| l.text.as_str())
            .collect();
        assert!(
            substituted.contains(&"  = 2·(4 + 1)·3 − (2·2 + 1)·8 = -10"),
            "{substituted:?}"
        );
        assert_eq!(report.right_before_mistake(), 4);
        // The rows after the slip are still compared with the trace: all right.
        assert_eq!(report.summary(), "7 of 8 rows right");
    }

    #[test]
    fn numbers_past_any_trace_are_wrong_cells_not_failures() {
        let nines = "9".repeat(30);
        let table = format!("0 2147483648 0 -2 E\n1 1 0 {nines} NE\n");
        let report = checked(&figure_1(), &table);
        assert_eq!(
            report.mistake.as_ref().map(ToString::to_string).as_deref(),
            Some("row 1: x is 0, not '2147483648'")
        );
        assert_eq!(report.right, 0);
        let circle = CircleTrace::new(IVec2::ZERO, 10, CircleVariant::Float)
            .unwrap_or_else(|e| panic!("{e}"));
        let report = checked(&circle, &format!("0 0 10 -{nines}/4 E"));
        assert!(matches!(
            report.mistake.map(|m| m.wrong),
            Some(Wrong::Cell {
                column: Column::D,
                ..
            })
        ));
    }

    #[test]
    fn missing_and_extra_rows_are_reported() {
        let short: String = FIGURE_1.lines().take(6).map(|l| format!("{l}\n")).collect();
        let report = checked(&figure_1(), &short);
        assert_eq!(
            report.mistake.as_ref().map(ToString::to_string).as_deref(),
            Some("row 6: missing; the trace goes on with 5 5 2 -4 E")
        );
        assert_eq!(
            report.summary(),
            "5 of 8 rows right; the table stops after row 5"
        );
        let long = format!("{FIGURE_1}8 8 3 - end\n9 9 3 - end\n");
        let report = checked(&figure_1(), &long);
        assert_eq!(
            report.mistake.as_ref().map(ToString::to_string).as_deref(),
            Some("row 10: extra; the trace has 9 rows")
        );
    }

    #[test]
    fn a_triangle_s_intensities_are_right_within_the_tolerance() {
        let trace = crate::lessons::shading::ShadingLesson::default().trace();
        let rows: Vec<String> = trace
            .steps()
            .iter()
            .map(|s| {
                let (_, row) = trace.row(s).unwrap_or_else(|| unreachable!("every step"));
                format!("{} {} {} {:.3}", row.step, s.pixel.x, s.pixel.y, s.value.x)
            })
            .collect();
        let report = checked(&trace, &rows.join("\n"));
        assert!(report.all_right(), "{report}");
        let off = rows[0].rsplit_once(' ').map(|(head, v)| {
            let v: f64 = v.parse().unwrap_or_default();
            format!("{head} {:.3}", v + 0.006)
        });
        let mut wrong = rows.clone();
        wrong[0] = off.unwrap_or_default();
        let report = checked(&trace, &wrong.join("\n"));
        let mistake = report
            .mistake
            .unwrap_or_else(|| unreachable!("0.006 is too far"));
        assert!(matches!(
            mistake.wrong,
            Wrong::Cell {
                column: Column::Value,
                ..
            }
        ));
        assert!(mistake.to_string().contains("(within ±0.005)"), "{mistake}");
    }
}
