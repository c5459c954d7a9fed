//! Lesson state as plain data, with what each lesson derives from it. No GUI here.

pub mod achromatic;
pub mod check;
pub mod circles;
pub mod colour;
pub mod exercise;
pub mod explain;
pub mod guide;
pub mod illumination;
pub mod lines;
pub mod quiz;
pub mod registry;
pub mod shading;
pub mod transforms;
pub mod viewing;

use crate::error::Error;
use crate::raster::step_table::{Csv, StepTrace};

/// Whether a lesson's state is one the lesson can show: every number in its documented range
/// (docs/ranges.md). Saved state and links are checked on the way in, so that a value the
/// panels could never have produced is dropped with a message instead of breaking the lesson.
pub trait Check {
    /// `Ok`, or the first field out of range, named, with its value and the range.
    fn check(&self) -> Result<(), String>;
}

/// `value` within `range`, or a message naming `field`.
pub(crate) fn within(
    field: &str,
    value: f64,
    range: std::ops::RangeInclusive<f64>,
) -> Result<(), String> {
    if value.is_finite() && range.contains(&value) {
        Ok(())
    } else {
        Err(format!(
            "{field} is {}; it must be between {} and {}",
            crate::num::general(value, 6),
            crate::num::general(*range.start(), 6),
            crate::num::general(*range.end(), 6)
        ))
    }
}

/// One line of a code listing from the notes, with the current values and whether it runs now.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CodeLine {
    /// The C source text.
    pub code: String,
    /// The current values, as a trailing comment (may be empty).
    pub values: String,
    /// Whether this line runs at the current step.
    pub active: bool,
}

impl CodeLine {
    /// A line with its values and activity.
    pub fn new(code: impl Into<String>, values: impl Into<String>, active: bool) -> CodeLine {
        CodeLine {
            code: code.into(),
            values: values.into(),
            active,
        }
    }
}

/// A piece of the notes' reasoning — why a formula has the form it has — shown beside the
/// control it explains, so the student meets the argument where they meet the formula.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Reasoning {
    /// The heading: what is explained.
    pub title: &'static str,
    /// The argument, in a few sentences.
    pub body: &'static str,
}

/// The title of a lesson's step table for `rows` decisions: "Step table (1 decision)",
/// "Step table (8 decisions)".
pub fn step_table_title(rows: u64) -> String {
    let noun = if rows == 1 { "decision" } else { "decisions" };
    format!("Step table ({rows} {noun})")
}

/// A prepared case of a lesson, one click away: `C` is what it loads, the whole state for
/// Transforms, Viewing, Achromatic light and Colour, part of a setup for Lines and Circles
/// ([`lines::LineCase`], [`circles::CircleCase`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Preset<C> {
    /// The button's label.
    pub name: &'static str,
    /// What the case shows, for the tooltip and the lesson text.
    pub description: &'static str,
    /// What it loads.
    pub case: C,
}

impl<C> Preset<C> {
    /// The preset with `edit` applied to its case: a case that differs from the plain one only
    /// in what it is about (a tie rule, a variant, an overlay).
    pub fn with(mut self, edit: impl FnOnce(&mut C)) -> Preset<C> {
        edit(&mut self.case);
        self
    }
}

/// Copying a step table is refused past this many rows (a line may have 2³² of them, a
/// circle's octant 7.6·10⁸).
pub const MAX_CSV_ROWS: u64 = 200_000;

/// The rows `0..upto` of `trace` as CSV ([`Csv`]); refused past [`MAX_CSV_ROWS`], with
/// `instead` saying what prints them all.
pub fn step_table_csv(trace: &impl StepTrace, upto: u64, instead: &str) -> Result<String, Error> {
    let upto = upto.min(trace.step_count());
    if upto > MAX_CSV_ROWS {
        return Err(Error::Input(format!(
            "the table has {upto} rows; copying is limited to {MAX_CSV_ROWS} ({instead})"
        )));
    }
    Ok(Csv { trace, upto }.to_string())
}

#[cfg(test)]
mod tests {
    #[test]
    fn one_decision_is_singular() {
        assert_eq!(super::step_table_title(1), "Step table (1 decision)");
        assert_eq!(super::step_table_title(0), "Step table (0 decisions)");
        assert_eq!(super::step_table_title(8), "Step table (8 decisions)");
    }
}
