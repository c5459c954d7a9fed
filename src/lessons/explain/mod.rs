//! Explanations as data: what a stepped lesson says about its current step or point, built once
//! here and read by the app's explanation widget, by `rasterlab trace … --explain` and
//! `rasterlab light … --explain`, and by the tests.
//!
//! An explanation is an ordered list of typed lines: the formula as the notes write it, the
//! formula with the current numbers substituted, the verdict it leads to, and notes. Each line
//! says whether quiz mode hides it, so a quiz hides exactly the lines that would give the
//! answer away (the value of `d` and the choice), not "everything after the fourth line".
//!
//! Every number in a substituted line is shown with enough digits that the shown numbers
//! evaluate to the shown result (to within its last digit), which the tests check by parsing
//! the text.

pub mod circle;
pub mod lighting;
pub mod line;
pub mod transform;
pub mod triangle;
pub mod viewing;

use std::fmt;

use serde::Serialize;

use crate::raster::step_table::StepTrace;

/// A stepped trace whose steps the lessons explain: the line, the circle, the triangle. An
/// extension of [`StepTrace`] rather than part of it because an [`Explanation`] is lesson data,
/// and the raster core imports nothing from the lessons.
pub trait ExplainStep: StepTrace {
    /// The explanation of `step`, one of the trace's steps.
    fn explain_step(&self, step: &Self::Step) -> Option<Explanation>;

    /// The explanation of step `k`; `None` past the last step.
    fn explain(&self, k: u64) -> Option<Explanation> {
        self.explain_step(&self.step(k)?)
    }
}

/// What a line of an explanation is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
pub enum LineKind {
    /// A formula as the notes write it, in symbols.
    Formula,
    /// The formula above with the current numbers substituted, ending in its value.
    Substituted,
    /// What the numbers decide: the choice, its reason, the update taken.
    Verdict,
    /// Context: which pixel, which candidates, what a symbol means.
    Note,
}

/// One line of an explanation.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct ExplainLine {
    /// What the line is, for its style on screen.
    pub kind: LineKind,
    /// The text; it may span several lines (one per colour channel, say).
    pub text: String,
    /// Whether quiz mode hides the line: it shows the answer the student is asked for.
    pub quiz_hides: bool,
}

/// An explanation: a title and its lines, in reading order.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize)]
pub struct Explanation {
    /// What is explained, e.g. "Step 2 of 8".
    pub title: String,
    /// The lines, in order.
    pub lines: Vec<ExplainLine>,
}

impl Explanation {
    /// An explanation with a title and no lines yet.
    pub fn new(title: impl Into<String>) -> Explanation {
        Explanation {
            title: title.into(),
            lines: Vec::new(),
        }
    }

    /// Appends a line that quiz mode shows.
    pub fn push(&mut self, kind: LineKind, text: impl Into<String>) {
        self.lines.push(ExplainLine {
            kind,
            text: text.into(),
            quiz_hides: false,
        });
    }

    /// Appends a line that quiz mode hides, because it gives the answer away.
    pub fn push_secret(&mut self, kind: LineKind, text: impl Into<String>) {
        self.lines.push(ExplainLine {
            kind,
            text: text.into(),
            quiz_hides: true,
        });
    }

    /// The lines shown, with quiz mode on or off.
    pub fn shown(&self, quiz: bool) -> impl Iterator<Item = &ExplainLine> {
        self.lines.iter().filter(move |l| !(quiz && l.quiz_hides))
    }

    /// The lines of one kind, in order (for tests and for a caller that wants one part).
    pub fn of_kind(&self, kind: LineKind) -> impl Iterator<Item = &ExplainLine> {
        self.lines.iter().filter(move |l| l.kind == kind)
    }
}

impl fmt::Display for Explanation {
    /// The title, then every line indented by two spaces (continuation lines too), as the CLI
    /// prints it.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "{}", self.title)?;
        for line in &self.lines {
            for text in line.text.lines() {
                writeln!(f, "  {text}")?;
            }
        }
        Ok(())
    }
}

/// Formats a multiple of ½ exactly: `3`, `1.5`, `-0.5`.
pub(crate) fn half(twice: i128) -> String {
    let sign = if twice < 0 { "-" } else { "" };
    let (whole, rest) = (twice.abs() / 2, twice.abs() % 2);
    if rest == 0 {
        format!("{sign}{whole}")
    } else {
        format!("{sign}{whole}.5")
    }
}

/// A number as it stands after a plus sign: negative ones in parentheses.
pub(crate) fn signed(v: impl fmt::Display) -> String {
    let text = v.to_string();
    if text.starts_with('-') {
        format!("({text})")
    } else {
        text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quiz_hides_only_the_marked_lines() {
        let mut e = Explanation::new("Step 0 of 1");
        e.push(LineKind::Formula, "d = 2F(M)");
        e.push_secret(LineKind::Substituted, "  = -2");
        e.push(LineKind::Note, "k = 0");
        let shown: Vec<_> = e.shown(true).map(|l| l.text.as_str()).collect();
        assert_eq!(shown, ["d = 2F(M)", "k = 0"]);
        assert_eq!(e.shown(false).count(), 3);
        assert_eq!(
            e.to_string(),
            "Step 0 of 1\n  d = 2F(M)\n    = -2\n  k = 0\n"
        );
    }

    #[test]
    fn halves_and_signs_are_exact() {
        assert_eq!(half(3), "1.5");
        assert_eq!(half(-1), "-0.5");
        assert_eq!(half(-4), "-2");
        assert_eq!(signed(-3), "(-3)");
        assert_eq!(signed(3), "3");
    }
}
