//! A stepped trace and its step table: the midpoint line's and circle's decisions, the
//! triangle's edge, span and pixel steps, each trace naming its own columns, one row per step,
//! as the app's Copy CSV copies it and `rasterlab trace … --format csv` prints it (one writer,
//! [`Csv`], for all of them).

use std::fmt;

use glam::{DVec3, IVec2};

use super::circle::{CircleStep, CircleTrace, DecisionValue};
use super::line::{LineStep, LineTrace};
use super::triangle::{TriangleStep, TriangleStepKind, TriangleTrace};

/// A scan conversion traced step by step (the midpoint line and circle, the triangle).
pub trait StepTrace {
    /// The step table's columns as in the CSV header, `k` first.
    const COLUMNS: &'static [&'static str];
    /// One step, as the trace yields it.
    type Step;
    /// One row of the step table: the cells after `k`, written as CSV.
    type Row: fmt::Display;
    /// The stepper's last position: the number of decisions (line, circle) or of steps
    /// (triangle).
    fn step_count(&self) -> u64;
    /// Step `k`; `None` past the last.
    fn step(&self, k: u64) -> Option<Self::Step>;
    /// Every step in order, incrementally (cheaper than `step(k)` for each `k`).
    fn steps(&self) -> impl Iterator<Item = Self::Step> + '_;
    /// The row of `step`, with its `k`; a line's or circle's last pixel, with no decision, has
    /// none.
    fn row(&self, step: &Self::Step) -> Option<(u64, Self::Row)>;

    /// Each row with its `k`, in order of `k`.
    fn rows(&self) -> impl Iterator<Item = (u64, Self::Row)> + '_ {
        self.steps().filter_map(|step| self.row(&step))
    }
}

/// One decision of a midpoint line or circle as the step table shows it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DecisionRow<D> {
    /// The pixel the decision is made at, as the trace names it (a line's pixel, a circle's
    /// offset from its centre).
    pub at: IVec2,
    /// The decision variable before the decision.
    pub d: D,
    /// The move taken, by name (`E`, `NE`, `SE`, …).
    pub choice: &'static str,
}

impl<D: fmt::Display> DecisionRow<D> {
    /// The cells of row `k`, `k, x, y, d, choice`, as the app's step table shows them: the
    /// CSV's, one cell each.
    pub fn cells(&self, k: u64) -> [String; 5] {
        [
            k.to_string(),
            self.at.x.to_string(),
            self.at.y.to_string(),
            self.d.to_string(),
            self.choice.to_owned(),
        ]
    }
}

/// The cells `x,y,d,choice`.
impl<D: fmt::Display> fmt::Display for DecisionRow<D> {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        let DecisionRow { at, d, choice } = self;
        write!(f, "{},{},{d},{choice}", at.x, at.y)
    }
}

/// One step of a traced triangle as the step table shows it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleRow {
    /// What the step does: `edge`, `span` or `pixel`.
    pub step: &'static str,
    /// The step's pixel (see [`TriangleStep::pixel`]).
    pub at: IVec2,
    /// The interpolated value.
    pub value: DVec3,
}

/// The cells `step,x,y,value_x,value_y,value_z`; the values in Rust's shortest form that reads
/// back to the same `f64`, as a table for other programs should.
impl fmt::Display for TriangleRow {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        let TriangleRow { step, at, value } = self;
        write!(
            f,
            "{step},{},{},{},{},{}",
            at.x, at.y, value.x, value.y, value.z
        )
    }
}

/// The rows `k < upto` of a trace as CSV, header first: `to_string()` for the app's Copy CSV,
/// `write!(out, "{csv}")` for the CLI, which streams a table of any length.
pub struct Csv<'a, T> {
    /// The trace whose rows are written.
    pub trace: &'a T,
    /// The first row not written; `u64::MAX` for all of them.
    pub upto: u64,
}

impl<T: StepTrace> fmt::Display for Csv<'_, T> {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        writeln!(f, "{}", T::COLUMNS.join(","))?;
        for (k, row) in self.trace.rows().take_while(|(k, _)| *k < self.upto) {
            writeln!(f, "{k},{row}")?;
        }
        Ok(())
    }
}

/// The midpoint line and circle's columns.
const DECISION_COLUMNS: &[&str] = &["k", "x", "y", "d", "choice"];

impl StepTrace for LineTrace {
    const COLUMNS: &'static [&'static str] = DECISION_COLUMNS;
    type Step = LineStep;
    type Row = DecisionRow<i64>;

    fn step_count(&self) -> u64 {
        self.decision_count()
    }

    fn step(&self, k: u64) -> Option<LineStep> {
        LineTrace::step(self, k)
    }

    fn steps(&self) -> impl Iterator<Item = LineStep> + '_ {
        LineTrace::steps(self)
    }

    fn row(&self, step: &LineStep) -> Option<(u64, DecisionRow<i64>)> {
        let decision = step.decision?;
        let row = DecisionRow {
            at: step.pixel,
            d: decision.d,
            choice: self.choice_name(decision.choice),
        };
        Some((step.k, row))
    }
}

impl StepTrace for CircleTrace {
    const COLUMNS: &'static [&'static str] = DECISION_COLUMNS;
    type Step = CircleStep;
    type Row = DecisionRow<DecisionValue>;

    fn step_count(&self) -> u64 {
        self.decision_count()
    }

    fn step(&self, k: u64) -> Option<CircleStep> {
        CircleTrace::step(self, k)
    }

    fn steps(&self) -> impl Iterator<Item = CircleStep> + '_ {
        CircleTrace::steps(self)
    }

    fn row(&self, step: &CircleStep) -> Option<(u64, DecisionRow<DecisionValue>)> {
        let decision = step.decision?;
        let row = DecisionRow {
            at: step.offset,
            d: decision.d,
            choice: decision.choice.name(),
        };
        Some((step.k, row))
    }
}

impl StepTrace for TriangleTrace {
    const COLUMNS: &'static [&'static str] =
        &["k", "step", "x", "y", "value_x", "value_y", "value_z"];
    type Step = TriangleStep;
    type Row = TriangleRow;

    fn step_count(&self) -> u64 {
        self.len()
    }

    fn step(&self, k: u64) -> Option<TriangleStep> {
        TriangleTrace::step(self, k).copied()
    }

    fn steps(&self) -> impl Iterator<Item = TriangleStep> + '_ {
        TriangleTrace::steps(self).iter().copied()
    }

    fn row(&self, step: &TriangleStep) -> Option<(u64, TriangleRow)> {
        let name = match step.kind {
            TriangleStepKind::Edge { .. } => "edge",
            TriangleStepKind::Span { .. } => "span",
            TriangleStepKind::Pixel => "pixel",
        };
        let row = TriangleRow {
            step: name,
            at: step.pixel,
            value: step.value,
        };
        Some((step.k, row))
    }
}

#[cfg(test)]
mod tests {
    use glam::DVec2;

    use super::*;
    use crate::raster::line::TieRule;
    use crate::raster::triangle::TraceValues;

    #[test]
    fn each_trace_writes_its_own_columns() {
        let line = LineTrace::new(IVec2::ZERO, IVec2::new(2, 1), TieRule::Diagonal);
        let csv = Csv {
            trace: &line,
            upto: u64::MAX,
        };
        assert_eq!(csv.to_string(), "k,x,y,d,choice\n0,0,0,0,NE\n1,1,1,-2,E\n");
        let triangle = TriangleTrace::new(
            [
                DVec2::new(0.5, 0.5),
                DVec2::new(7.5, 1.5),
                DVec2::new(2.5, 6.5),
            ],
            [DVec3::splat(0.5); 3],
            TraceValues::Intensities,
            8,
            8,
        );
        let csv = Csv {
            trace: &triangle,
            upto: 3,
        }
        .to_string();
        let rows: Vec<&str> = csv.lines().collect();
        assert_eq!(rows[0], "k,step,x,y,value_x,value_y,value_z");
        assert_eq!(rows.len(), 4, "{csv}");
        assert!(rows[1].starts_with("0,edge,"), "{csv}");
        assert!(
            rows[3].starts_with("2,span,") && rows[3].ends_with(",0.5,0.5,0.5"),
            "{csv}"
        );
    }
}
