//! `rasterlab check line|circle`: a step table traced by hand, read from standard input and
//! checked against the core's trace of the same case (the arguments and defaults are
//! `trace`'s). Exit status 0 when every row is right, 1 at the first wrong row (printed as
//! `row N: …` with the explanation of that step), 2 with one line for a table that cannot be
//! read. Standard input is read up to [`MAX_TABLE_BYTES`] and no further.

use std::io::{self, Write};

use clap::Subcommand;
use glam::IVec2;

use super::Failure;
use super::trace::{parse_center, parse_tie, parse_variant};
use crate::lessons::check::{MAX_TABLE_BYTES, Report, check};
use crate::raster::circle::{CircleTrace, CircleVariant};
use crate::raster::line::{LineTrace, TieRule};

/// The algorithms whose tables `check` reads.
#[derive(Debug, Subcommand)]
pub enum CheckCommand {
    /// The midpoint line from (X0, Y0) to (X1, Y1): rows `k x y d choice` (or `x y d choice`).
    #[command(allow_negative_numbers = true)]
    Line {
        /// First endpoint, x.
        x0: i32,
        /// First endpoint, y.
        y0: i32,
        /// Last endpoint, x.
        x1: i32,
        /// Last endpoint, y.
        y1: i32,
        /// What d = 0 does: diagonal (the notes' Figure 1), symmetric (reversible), straight.
        #[arg(long, default_value = "diagonal", value_parser = parse_tie)]
        tie: TieRule,
    },
    /// The midpoint circle of radius R, first octant: rows `k x y d choice` (or `x y d choice`).
    #[command(allow_negative_numbers = true)]
    Circle {
        /// The radius R, in pixels.
        radius: i64,
        /// The centre "X,Y", any i32 coordinates (e.g. --center=-5,3 or --center -5,3).
        #[arg(long, default_value = "0,0", value_parser = parse_center, allow_hyphen_values = true)]
        center: IVec2,
        /// How d is computed: float (the notes' Figure 3, d = 1.25 − R), integer (d = 1 − R),
        /// second-order, f32.
        #[arg(long, default_value = "float", value_parser = parse_variant)]
        variant: CircleVariant,
    },
}

/// Checks the table on standard input and prints the report to `out`; the exit status says
/// whether every row was right. `check` is the one command with a third status, so it maps its
/// own result to one.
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
        CheckCommand::Line {
            x0,
            y0,
            x1,
            y1,
            tie,
        } => check(
            &LineTrace::new(IVec2::new(x0, y0), IVec2::new(x1, y1), tie),
            text,
        ),
        CheckCommand::Circle {
            radius,
            center,
            variant,
        } => check(&CircleTrace::new(center, radius, variant)?, text),
    };
    Ok(report?)
}
