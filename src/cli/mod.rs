//! The command line: the same core as the app, printing what the lessons show.
//!
//! Each subcommand lives in its own module with a `run` that writes to a buffered stdout.
//! Errors print one line on stderr and exit with status 2; a closed pipe (`| head`) ends
//! quietly.

mod bench;
mod check;
mod color;
mod deck;
mod exercise;
mod export;
mod light;
pub mod open;
mod render;
mod trace;
mod transform;

use std::io::{self, Write};
use std::process::ExitCode;

use clap::{Parser, Subcommand, ValueEnum};

pub use bench::BenchArgs;
pub use color::{ColorCommand, Illuminant};
pub use exercise::{ExerciseArgs, VerifyArgs};
pub use light::{LightArgs, light_case};
pub use render::{PlanArgs, RenderArgs};
pub use trace::{TraceCommand, write_circle_trace, write_line_trace};
pub use transform::TransformArgs;

/// rasterlab: an interactive playground for a first course in computer graphics.
#[derive(Debug, Parser)]
#[command(name = "rasterlab", version, about)]
pub struct Cli {
    /// What to do; with none, the app opens.
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Print an algorithm's decisions step by step.
    #[command(subcommand)]
    Trace(TraceCommand),
    /// Check a step table traced by hand, read from standard input, against the trace.
    #[command(subcommand)]
    Check(check::CheckCommand),
    /// Print a light's CIE XYZ, chromaticity, sRGB and YIQ.
    Color(ColorCommand),
    /// Print the 4×4 matrix of a product of transformations, its inverse, and what it does to a
    /// point and a vector.
    Transform(TransformArgs),
    /// Evaluate OpenGL 1.x lighting for the vertices of a JSON case, in eye space.
    Light(LightArgs),
    /// Render a scene file to a PNG, headless.
    Render(RenderArgs),
    /// Print the plan of a scene: the stages that run and each light's terms.
    Plan(PlanArgs),
    /// Measure every lesson's variants: time per item and error against an exact reference.
    Bench(BenchArgs),
    /// Open the app at a link's setup (a link alone as the only argument does the same).
    Open(open::OpenArgs),
    /// Check a deck file and print each slide's number, title and link.
    Deck(deck::DeckArgs),
    /// Export a link's stepped run as an animated PNG or GIF, or its picture as a PNG.
    Export(export::ExportArgs),
    /// Answer a lesson's exercise dealt from a seed and a name, one answer a line; ends with a
    /// hand-in code.
    Exercise(ExerciseArgs),
    /// Read a hand-in code: the attempt, each answer right or wrong, the first mistake.
    Verify(VerifyArgs),
}

/// How results are printed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// Aligned columns for reading.
    Table,
    /// Comma-separated, with a header row.
    Csv,
    /// One JSON object.
    Json,
}

/// How commands that print one result, not rows of records, print: they offer no CSV.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum TableOrJson {
    /// Labelled lines for reading.
    Table,
    /// One JSON object.
    Json,
}

/// Why a subcommand stopped early.
#[derive(Debug)]
pub enum Failure {
    /// The user's input was refused; the message says why.
    Input(String),
    /// Writing the output failed.
    Io(io::Error),
}

impl From<io::Error> for Failure {
    fn from(e: io::Error) -> Failure {
        Failure::Io(e)
    }
}

impl From<crate::Error> for Failure {
    fn from(e: crate::Error) -> Failure {
        Failure::Input(e.to_string())
    }
}

/// Runs the CLI for an already parsed command line.
pub fn run(command: Command) -> ExitCode {
    let stdout = io::stdout();
    let mut out = io::BufWriter::new(stdout.lock());
    // A table with a wrong row, a deck with a damaged slide and an exercise whose input ended
    // early are read and printed, then exit with 1.
    let mut partly = false;
    let result = match command {
        Command::Trace(command) => trace::run(command, &mut out),
        Command::Check(command) => check::run(command, &mut out).map(|right| partly = !right),
        Command::Color(command) => color::run(command, &mut out),
        Command::Transform(args) => transform::run(args, &mut out),
        Command::Light(args) => light::run(args, &mut out),
        Command::Render(args) => render::run_render(args, &mut out),
        Command::Plan(args) => render::run_plan(args, &mut out),
        Command::Bench(args) => bench::run(args, &mut out),
        // The binary opens the app for `open` itself (see main.rs); here it can only be read.
        Command::Open(args) => open::check(&args.link)
            .and_then(|_| {
                Err(
                    "rasterlab open starts the app, which only the rasterlab program can"
                        .to_owned(),
                )
            })
            .map_err(Failure::Input),
        Command::Deck(args) => {
            deck::run(args, &mut out).map(|read| partly = read == deck::Read::Damaged)
        }
        Command::Export(args) => export::run(args, &mut out),
        Command::Exercise(args) => exercise::run(args, &mut out).map(|complete| partly = !complete),
        Command::Verify(args) => exercise::verify(args, &mut out),
    };
    match result.and_then(|()| out.flush().map_err(Failure::from)) {
        Ok(()) if partly => ExitCode::from(1),
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Io(e)) if e.kind() == io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(Failure::Io(e)) => fail(&format!("cannot write the output: {e}")),
        Err(Failure::Input(message)) => fail(&message),
    }
}

/// clap's message for a command line it could not read, as one line: its first paragraph says
/// what was wrong ("invalid value '…' for '<X0>'", "the following required arguments were not
/// provided:" and the names), each quoted value shortened as every message quotes
/// ([`crate::num::quote`]: a pasted 400-digit number stays 20 digits).
pub fn usage_error(text: &str) -> String {
    let first: Vec<&str> = text
        .lines()
        .take_while(|l| !l.trim().is_empty())
        .map(str::trim)
        .collect();
    let message = first.join(" ");
    let message = message.strip_prefix("error: ").unwrap_or(&message);
    // Quoted parts alternate with the rest: 'value' for '<X0>'.
    let shortened: Vec<String> = message
        .split('\'')
        .enumerate()
        .map(|(i, part)| {
            if i % 2 == 1 {
                let quoted = crate::num::quote(part);
                quoted[1..quoted.len() - 1].to_owned()
            } else {
                part.to_owned()
            }
        })
        .collect();
    format!("{} (see rasterlab --help)", shortened.join("'"))
}

/// Prints one line on stderr and returns the usage-error status.
pub fn fail(message: &str) -> ExitCode {
    eprintln!("rasterlab: {message}");
    ExitCode::from(2)
}
