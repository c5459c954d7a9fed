//! `rasterlab check line|circle`: a step table traced by hand, read from standard input and
//! checked against the core's trace of the same case (the arguments and defaults are
//! `trace`'s). Exit status 0 when every row is right, 1 at the first wrong row (printed as
//! `row N: …` with the explanation of that step), 2 with one line for a table that cannot be
//! read. Standard input is read up to [`MAX_TABLE_BYTES`] and no further.

use std::io::{self, Write};

use clap::Subcommand;

use super::Failure;
use super::trace::{CircleArgs, LineArgs};
use crate::lessons::check::{MAX_TABLE_BYTES, Report, check};

/// The algorithms whose tables `check` reads.
#[derive(Debug, Subcommand)]
pub enum CheckCommand {
    /// The midpoint line from (X0, Y0) to (X1, Y1): rows `k x y d choice` (or `x y d choice`).
    #[command(allow_negative_numbers = true)]
    Line(LineArgs),
    /// The midpoint circle of radius R, first octant: rows `k x y d choice` (or `x y d choice`).
    #[command(allow_negative_numbers = true)]
    Circle(CircleArgs),
}

/// Checks the table on standard input and prints the report to `out`; `Ok(false)` when a row
/// is wrong (the CLI then exits with 1).
pub fn run(command: CheckCommand, out: &mut impl Write) -> Result<bool, Failure> {
    let report = table_from_stdin().and_then(|text| report(command, &text))?;
    write!(out, "{report}")?;
    Ok(report.all_right())
}

/// Standard input as text, at most [`MAX_TABLE_BYTES`] of it.
fn table_from_stdin() -> Result<String, Failure> {
    crate::input::text_from(io::stdin().lock(), MAX_TABLE_BYTES as u64)
        .map_err(|why| Failure::Input(format!("the table on standard input is {why}")))
}

/// The table `text` checked against the trace `command` names.
fn report(command: CheckCommand, text: &str) -> Result<Report, Failure> {
    let report = match command {
        CheckCommand::Line(line) => check(&line.trace(), text),
        CheckCommand::Circle(circle) => check(&circle.trace()?, text),
    };
    Ok(report?)
}
