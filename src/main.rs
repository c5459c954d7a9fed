//! With no arguments, opens the app; with a subcommand, runs the CLI. In the web build (wasm32)
//! there is no command line: `main` starts the app in the page's canvas.

#[cfg(not(target_arch = "wasm32"))]
use std::process::ExitCode;

#[cfg(not(target_arch = "wasm32"))]
use clap::Parser;
#[cfg(not(target_arch = "wasm32"))]
use clap::error::ErrorKind;
#[cfg(not(target_arch = "wasm32"))]
use rasterlab::cli::{self, Cli};

#[cfg(all(target_arch = "wasm32", feature = "gui"))]
fn main() {
    rasterlab::app::web::start();
}

#[cfg(not(target_arch = "wasm32"))]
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

#[cfg(all(not(target_arch = "wasm32"), feature = "gui"))]
fn open_app() -> ExitCode {
    match rasterlab::app::run_native() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => cli::fail(&format!("cannot open the app window: {e}")),
    }
}

#[cfg(all(not(target_arch = "wasm32"), not(feature = "gui")))]
fn open_app() -> ExitCode {
    cli::fail("this build has no app (built without the `gui` feature); try rasterlab --help")
}
