//! "Check my table": a step table traced by hand on paper — the midpoint line's or circle's
//! `k x y d choice`, the Shading triangle's `k step x y value…` — read from pasted text
//! ([`read`]) and compared row by row with the core's own trace ([`compare`]), so the student
//! learns where the first mistake is, why (the lesson's explanation of that step, with its
//! numbers), and how many rows were right.
//!
//! The reader takes what a student writes: cells separated by spaces, tabs or commas, a header
//! line or none, numbers as integers, decimals or fractions (`-8.75`, `−8.75`, `-35/4`), each
//! read exactly as a fraction so that `-35/4` *is* the notes' `5/4 − R` for R = 10. Whatever it
//! cannot read it refuses in one line: too much text (checked before anything is parsed), too
//! many rows, control characters, the wrong number of cells, a cell that is not a number.

pub mod compare;
pub mod read;

pub use compare::{CheckTable, Expected, Mistake, Report, Wrong, check};
pub use read::{Cell, Number, Table, read_table};

/// The most text a table may have, in bytes: a traced line of 10,000 steps in the CLI's
/// aligned form is about 600 KB; anything larger is not a table written by hand.
pub const MAX_TABLE_BYTES: usize = 1 << 20;

/// The most data rows a table may have.
pub const MAX_TABLE_ROWS: usize = 10_000;

/// How far a written interpolated value (the Shading triangle's `I` or `N`) may be from the
/// trace's and still be right: half a unit in the second decimal, as a value rounded to two
/// places on paper is. The line's and circle's cells are exact.
pub const VALUE_TOLERANCE: f64 = 0.005;

/// A column of a written step table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Column {
    /// The step index, from 0.
    K,
    /// The pixel's x (a circle's: its offset from the centre).
    X,
    /// The pixel's y.
    Y,
    /// The decision variable before the decision.
    D,
    /// The move taken: `E`, `NE`, `SE`, … (the line's also as the notes' `L`, `H`).
    Choice,
    /// What a triangle step does: `edge`, `span` or `pixel`.
    Step,
    /// A triangle's interpolated value, first component (the intensity, or the normal's x).
    ValueX,
    /// The normal's y.
    ValueY,
    /// The normal's z.
    ValueZ,
    /// A triangle's interpolated intensity `I`, written once for its three equal components.
    Value,
}

impl Column {
    /// The name a header writes and a message says.
    pub fn name(self) -> &'static str {
        match self {
            Column::K => "k",
            Column::X => "x",
            Column::Y => "y",
            Column::D => "d",
            Column::Choice => "choice",
            Column::Step => "step",
            Column::ValueX => "value_x",
            Column::ValueY => "value_y",
            Column::ValueZ => "value_z",
            Column::Value => "I",
        }
    }

    /// The column a header cell names: [`Column::name`] in any case, or the notes' names for
    /// it (`x_p`, `N_x`, …).
    pub fn from_header(cell: &str) -> Option<Column> {
        let column = match cell.to_lowercase().as_str() {
            "k" => Column::K,
            "x" | "x_p" | "xp" => Column::X,
            "y" | "y_p" | "yp" => Column::Y,
            "d" => Column::D,
            "choice" | "move" => Column::Choice,
            "step" => Column::Step,
            "value_x" | "n_x" | "nx" => Column::ValueX,
            "value_y" | "n_y" | "ny" => Column::ValueY,
            "value_z" | "n_z" | "nz" => Column::ValueZ,
            "i" | "value" | "intensity" => Column::Value,
            _ => return None,
        };
        Some(column)
    }

    /// Whether the column holds a word (a move, a step's kind) rather than a number.
    pub fn holds_words(self) -> bool {
        matches!(self, Column::Choice | Column::Step)
    }
}

/// Columns as a header would write them: `k x y d choice`.
pub fn column_names(columns: &[Column]) -> String {
    let names: Vec<&str> = columns.iter().map(|c| c.name()).collect();
    names.join(" ")
}

/// Every layout a table may have, as a message lists them: `k x y d choice, or x y d choice`.
pub fn layout_names(layouts: &[&[Column]]) -> String {
    let forms: Vec<String> = layouts.iter().map(|l| column_names(l)).collect();
    forms.join(", or ")
}
