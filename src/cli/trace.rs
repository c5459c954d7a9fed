//! `rasterlab trace`: an algorithm's decisions step by step, as table, CSV or JSON.
//!
//! Output is streamed, so a line of 2³² pixels prints in constant memory (a circle keeps only its
//! first octant).

use std::io::{self, Write};

use clap::Subcommand;
use glam::IVec2;

use super::{Failure, Format};
use crate::lessons::explain::ExplainStep;
use crate::raster::circle::{CircleTrace, CircleVariant};
use crate::raster::line::{LineTrace, TieRule};
use crate::raster::step_table::Csv;

/// The algorithms `trace` can step.
#[derive(Debug, Subcommand)]
pub enum TraceCommand {
    /// The midpoint line from (X0, Y0) to (X1, Y1), any i32 coordinates.
    #[command(allow_negative_numbers = true)]
    Line {
        #[command(flatten)]
        line: LineArgs,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
        /// Refuse lines with more pixels than this; by default every line is printed (output
        /// is streamed, so even 2³² pixels run in constant memory).
        #[arg(long)]
        limit: Option<u64>,
        /// Print each decision's explanation (the lesson's lines) instead of the table.
        #[arg(long, conflicts_with = "format")]
        explain: bool,
    },
    /// The midpoint circle of radius R (0 to 2^30) around a centre, first octant and whole circle.
    #[command(allow_negative_numbers = true)]
    Circle {
        #[command(flatten)]
        circle: CircleArgs,
        /// Output format.
        #[arg(long, value_enum, default_value_t = Format::Table)]
        format: Format,
        /// Refuse circles with more distinct pixels than this (R = 2^30 has about 6·10^9).
        #[arg(long, default_value_t = 1_000_000)]
        limit: u64,
        /// Print each decision's explanation (the lesson's lines) instead of the table.
        #[arg(long, conflicts_with = "format")]
        explain: bool,
    },
}

/// A midpoint line's endpoints and tie rule, as `trace` and `check` read them.
#[derive(Debug, clap::Args)]
pub struct LineArgs {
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
}

impl LineArgs {
    /// The line's trace.
    pub(super) fn trace(&self) -> LineTrace {
        LineTrace::new(
            IVec2::new(self.x0, self.y0),
            IVec2::new(self.x1, self.y1),
            self.tie,
        )
    }
}

/// A midpoint circle's radius, centre and variant, as `trace` and `check` read them.
#[derive(Debug, clap::Args)]
pub struct CircleArgs {
    /// The radius R, in pixels.
    radius: i64,
    /// The centre "X,Y", any i32 coordinates (e.g. --center=-5,3 or --center -5,3).
    #[arg(long, default_value = "0,0", value_parser = parse_center, allow_hyphen_values = true)]
    center: IVec2,
    /// How d is computed: float (the notes' Figure 3, d = 1.25 − R), integer (d = 1 − R),
    /// second-order, f32.
    #[arg(long, default_value = "float", value_parser = parse_variant)]
    variant: CircleVariant,
}

impl CircleArgs {
    /// The circle's trace, or why the radius is refused.
    pub(super) fn trace(&self) -> Result<CircleTrace, crate::Error> {
        CircleTrace::new(self.center, self.radius, self.variant)
    }
}

pub(super) fn parse_tie(name: &str) -> Result<TieRule, String> {
    TieRule::from_cli_name(name).ok_or_else(|| {
        let names: Vec<_> = TieRule::ALL.iter().map(|t| t.cli_name()).collect();
        format!("unknown tie rule '{name}' (expected {})", names.join(", "))
    })
}

pub(super) fn parse_variant(name: &str) -> Result<CircleVariant, String> {
    CircleVariant::from_cli_name(name).ok_or_else(|| {
        let names: Vec<_> = CircleVariant::ALL.iter().map(|v| v.cli_name()).collect();
        format!("unknown variant '{name}' (expected {})", names.join(", "))
    })
}

pub(super) fn parse_center(text: &str) -> Result<IVec2, String> {
    let malformed = || format!("'{text}' is not a centre X,Y of two 32-bit integers");
    let (x, y) = text.split_once(',').ok_or_else(malformed)?;
    let x = x.trim().parse().map_err(|_| malformed())?;
    let y = y.trim().parse().map_err(|_| malformed())?;
    Ok(IVec2::new(x, y))
}

/// Prints the decisions of the traced algorithm to `out`.
pub fn run(command: TraceCommand, out: &mut impl Write) -> Result<(), Failure> {
    match command {
        TraceCommand::Line {
            line,
            format,
            limit,
            explain,
        } => {
            let trace = line.trace();
            if let Some(limit) = limit
                && trace.pixel_count() > limit
            {
                return Err(Failure::Input(format!(
                    "the line has {} pixels, more than --limit {limit}; raise --limit to print them",
                    trace.pixel_count()
                )));
            }
            if explain {
                return Ok(write_explanations(out, &trace)?);
            }
            Ok(write_line_trace(out, &trace, format)?)
        }
        TraceCommand::Circle {
            circle,
            format,
            limit,
            explain,
        } => {
            let trace = circle.trace()?;
            if trace.pixel_count() > limit {
                return Err(Failure::Input(format!(
                    "the circle has {} pixels, more than --limit {limit}; raise --limit to print them",
                    trace.pixel_count()
                )));
            }
            if explain {
                return Ok(write_explanations(out, &trace)?);
            }
            Ok(write_circle_trace(out, &trace, format)?)
        }
    }
}

/// Writes every step's explanation, the lesson's lines, in order.
fn write_explanations(out: &mut impl Write, trace: &impl ExplainStep) -> io::Result<()> {
    for step in trace.steps() {
        if let Some(explanation) = trace.explain_step(&step) {
            write!(out, "{explanation}")?;
        }
    }
    Ok(())
}

/// Writes the step table of `trace` in `format`.
pub fn write_line_trace(out: &mut impl Write, trace: &LineTrace, format: Format) -> io::Result<()> {
    match format {
        Format::Table => {
            writeln!(
                out,
                "{:>10} {:>11} {:>11} {:>12}  choice",
                "k", "x", "y", "d"
            )?;
            for step in trace.steps() {
                let (d, choice) = match step.decision {
                    Some(dec) => (dec.d.to_string(), trace.choice_name(dec.choice)),
                    None => ("-".to_owned(), "end"),
                };
                writeln!(
                    out,
                    "{:>10} {:>11} {:>11} {:>12}  {choice}",
                    step.k, step.pixel.x, step.pixel.y, d
                )?;
            }
        }
        Format::Csv => write!(
            out,
            "{}",
            Csv {
                trace,
                upto: u64::MAX
            }
        )?,
        Format::Json => {
            write!(
                out,
                "{{\"algorithm\":\"midpoint-line\",\"from\":[{},{}],\"to\":[{},{}],\"pixels\":[",
                trace.from.x, trace.from.y, trace.to.x, trace.to.y
            )?;
            for (i, step) in trace.steps().enumerate() {
                let sep = if i == 0 { "" } else { "," };
                write!(out, "{sep}[{},{}]", step.pixel.x, step.pixel.y)?;
            }
            write!(out, "],\"steps\":[")?;
            for step in trace.steps() {
                if let Some(dec) = step.decision {
                    let sep = if step.k == 0 { "" } else { "," };
                    write!(
                        out,
                        "{sep}{{\"k\":{},\"x\":{},\"y\":{},\"d\":{},\"choice\":\"{}\"}}",
                        step.k,
                        step.pixel.x,
                        step.pixel.y,
                        dec.d,
                        trace.choice_name(dec.choice)
                    )?;
                }
            }
            writeln!(out, "]}}")?;
        }
    }
    Ok(())
}

/// Writes the first octant's steps of `trace` in `format`; JSON adds the octant and the whole
/// circle's distinct pixels.
pub fn write_circle_trace(
    out: &mut impl Write,
    trace: &CircleTrace,
    format: Format,
) -> io::Result<()> {
    match format {
        Format::Table => {
            writeln!(
                out,
                "{:>10} {:>11} {:>11} {:>14}  choice",
                "k", "x", "y", "d"
            )?;
            for step in trace.steps() {
                let (d, choice) = match step.decision {
                    Some(dec) => (dec.d.to_string(), dec.choice.name()),
                    None => ("-".to_owned(), "end"),
                };
                writeln!(
                    out,
                    "{:>10} {:>11} {:>11} {:>14}  {choice}",
                    step.k, step.offset.x, step.offset.y, d
                )?;
            }
        }
        Format::Csv => write!(
            out,
            "{}",
            Csv {
                trace,
                upto: u64::MAX
            }
        )?,
        Format::Json => {
            write!(
                out,
                "{{\"algorithm\":\"midpoint-circle\",\"variant\":\"{}\",\"center\":[{},{}],\
                 \"radius\":{},\"steps\":[",
                trace.variant.cli_name(),
                trace.center.x,
                trace.center.y,
                trace.radius
            )?;
            for step in trace.steps() {
                if let Some(dec) = step.decision {
                    let sep = if step.k == 0 { "" } else { "," };
                    write!(
                        out,
                        "{sep}{{\"k\":{},\"x\":{},\"y\":{},\"d\":{},\"choice\":\"{}\"}}",
                        step.k,
                        step.offset.x,
                        step.offset.y,
                        dec.d,
                        dec.choice.name()
                    )?;
                }
            }
            write!(out, "],\"octant\":[")?;
            for (i, p) in trace.octant().enumerate() {
                let sep = if i == 0 { "" } else { "," };
                write!(out, "{sep}[{},{}]", p.x, p.y)?;
            }
            write!(out, "],\"pixels\":[")?;
            for (i, p) in trace.pixels().enumerate() {
                let sep = if i == 0 { "" } else { "," };
                write!(out, "{sep}[{},{}]", p.x, p.y)?;
            }
            writeln!(out, "]}}")?;
        }
    }
    Ok(())
}
