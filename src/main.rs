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
        Err(e) if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            return cli::fail("a subcommand is missing (see rasterlab --help)");
        }
        Err(e) => {
            // clap's message spans several lines; its first paragraph says what was wrong, e.g.
            // "the following required arguments were not provided:" and then the names.
            let text = e.to_string();
            let first: Vec<&str> = text
                .lines()
                .take_while(|l| !l.trim().is_empty())
                .map(str::trim)
                .collect();
            let message = first.join(" ");
            let message = message.strip_prefix("error: ").unwrap_or(&message);
            return cli::fail(&format!("{message} (see rasterlab --help)"));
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
