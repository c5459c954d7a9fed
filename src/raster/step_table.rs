//! The step table of a stepped trace: one row per decision, `k, x, y, d, choice`, as the
//! app's Copy CSV copies it and `rasterlab trace … --format csv` prints it (one writer,
//! [`Csv`], for both).

use std::fmt;

use glam::IVec2;

use super::circle::{CircleTrace, DecisionValue};
use super::line::LineTrace;

/// The step table's columns, as in the CSV header.
pub const COLUMNS: [&str; 5] = ["k", "x", "y", "d", "choice"];

/// A scan conversion traced decision by decision (the midpoint line and circle).
pub trait StepTrace {
    /// The decision variable as the table writes it.
    type D: fmt::Display;
    /// The number of decisions: the stepper's last position.
    fn decision_count(&self) -> u64;
    /// Each decision's row, in order of `k`; the last pixel, with no decision, has none.
    fn rows(&self) -> impl Iterator<Item = StepRow<Self::D>> + '_;
}

/// One decision as the step table shows it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepRow<D> {
    /// The step index.
    pub k: u64,
    /// The pixel the decision is made at, as the trace names it (a line's pixel, a circle's
    /// offset from its centre).
    pub at: IVec2,
    /// The decision variable before the decision.
    pub d: D,
    /// The move taken, by name (`E`, `NE`, `SE`, …).
    pub choice: &'static str,
}

/// The row as a CSV line, without the line break.
impl<D: fmt::Display> fmt::Display for StepRow<D> {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        let StepRow { k, at, d, choice } = self;
        write!(f, "{k},{},{},{d},{choice}", at.x, at.y)
    }
}

/// The decisions `k < upto` of a trace as CSV, header first: `to_string()` for the app's Copy
/// CSV, `write!(out, "{csv}")` for the CLI, which streams a table of any length.
pub struct Csv<'a, T> {
    /// The trace whose rows are written.
    pub trace: &'a T,
    /// The first decision not written; `u64::MAX` for all of them.
    pub upto: u64,
}

impl<T: StepTrace> fmt::Display for Csv<'_, T> {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        writeln!(f, "{}", COLUMNS.join(","))?;
        // Every step before the last has a decision, so the rows' k count up from 0.
        for row in self.trace.rows().take_while(|row| row.k < self.upto) {
            writeln!(f, "{row}")?;
        }
        Ok(())
    }
}

impl StepTrace for LineTrace {
    type D = i64;

    fn decision_count(&self) -> u64 {
        LineTrace::decision_count(self)
    }

    fn rows(&self) -> impl Iterator<Item = StepRow<i64>> + '_ {
        self.steps().filter_map(|step| {
            let decision = step.decision?;
            Some(StepRow {
                k: step.k,
                at: step.pixel,
                d: decision.d,
                choice: self.choice_name(decision.choice),
            })
        })
    }
}

impl StepTrace for CircleTrace {
    type D = DecisionValue;

    fn decision_count(&self) -> u64 {
        CircleTrace::decision_count(self)
    }

    fn rows(&self) -> impl Iterator<Item = StepRow<DecisionValue>> + '_ {
        self.steps().filter_map(|step| {
            let decision = step.decision?;
            Some(StepRow {
                k: step.k,
                at: step.offset,
                d: decision.d,
                choice: decision.choice.name(),
            })
        })
    }
}
