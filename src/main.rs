//! With no arguments, opens the app; with a subcommand, runs the CLI. In the web build (wasm32)
//! there is no command line: `main` starts the app in the page's canvas.

#[cfg(not(target_arch = "wasm32"))]
use std::process::ExitCode;

#[cfg(not(target_arch = "wasm32"))]
use clap::Parser;
#[cfg(not(target_arch = "wasm32"))]
use clap::error::ErrorKind;
#[cfg(not(target_arch = "wasm32"))]
use rasterlab::cli::{self, Cli, Command};

#[cfg(all(target_arch = "wasm32", feature = "gui"))]
fn main() {
    rasterlab::app::web::start();
}

#[cfg(not(target_arch = "wasm32"))]
fn main() -> ExitCode {
    let args: Vec<String> = std::env::args_os()
        .skip(1)
        .map(|a| a.to_string_lossy().into_owned())
        .collect();
    if let Some(link) = cli::open::link_argument(&args) {
        return open_link(link);
    }
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) => {
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        Err(e) if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            return cli::fail("a subcommand is missing (see rasterlab --help)");
        }
        Err(e) => return cli::fail(&cli::usage_error(&e.to_string())),
    };
    match cli.command {
        Some(Command::Open(args)) => open_link(&args.link),
        Some(command) => cli::run(command),
        None => open_app(None),
    }
}

/// Opens the app at `link` once the link is known to name a lesson; what it cannot restore is
/// said on stderr too, where a script starting the app will see it.
#[cfg(not(target_arch = "wasm32"))]
fn open_link(link: &str) -> ExitCode {
    match cli::open::check(link) {
        Err(message) => cli::fail(&message),
        Ok(checked) => {
            if let Some(problem) = checked.problem {
                eprintln!("rasterlab: {problem}");
            }
            open_app(Some(link.to_owned()))
        }
    }
}

#[cfg(all(not(target_arch = "wasm32"), feature = "gui"))]
fn open_app(link: Option<String>) -> ExitCode {
    match rasterlab::app::run_native(link) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => cli::fail(&format!("cannot open the app window: {e}")),
    }
}

#[cfg(all(not(target_arch = "wasm32"), not(feature = "gui")))]
fn open_app(_link: Option<String>) -> ExitCode {
    cli::fail("this build has no app (built without the `gui` feature); try rasterlab --help")
}
