//! With no arguments, opens the app; with a subcommand, runs the CLI.

use std::process::ExitCode;

use clap::Parser;
use clap::error::ErrorKind;
use rasterlab::cli::{self, Cli};

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) => {
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) => {
            // clap's message spans several lines; the first says what was wrong.
            let text = e.to_string();
            let first = text.lines().next().unwrap_or("invalid arguments");
            let first = first.strip_prefix("error: ").unwrap_or(first);
            return cli::fail(&format!("{first} (see rasterlab --help)"));
        }
    };
    match cli.command {
        Some(command) => cli::run(command),
        None => open_app(),
    }
}

#[cfg(feature = "gui")]
fn open_app() -> ExitCode {
    match rasterlab::app::run_native() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => cli::fail(&format!("cannot open the app window: {e}")),
    }
}

#[cfg(not(feature = "gui"))]
fn open_app() -> ExitCode {
    cli::fail("this build has no app (built without the `gui` feature); try rasterlab --help")
}
