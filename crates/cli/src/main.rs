//! `smact`: the command-line front end. Thin: parse the request (clap),
//! hand it to the application layer (`smact_app::study`), render the study
//! (`smact_app::render`), write the files, print warnings to standard error,
//! and exit 0, 1 (failure) or 2 (usage).

use std::process::ExitCode;

use clap::Parser;
use smact_app::Command;

mod write;

/// Simulator and design tool for shape-memory-alloy actuators.
///
/// With no command, runs the main job on the built-in thesis designs.
#[derive(Debug, Parser)]
#[command(
    name = "smact",
    version,
    about = "Simulator and design tool for shape-memory-alloy (SMA) actuators",
    long_about = None,
    after_help = "With no command, runs the main job (`smact run`): the thesis fiber, the \
                  prototype actuator and its pulse response, figures in ./smact-out.\n\
                  Units everywhere: mm, N, MPa, s, A, degC. `smact <command> --help` lists \
                  every option with its unit and default.\n\
                  Exit status: 0 success, 1 failure (infeasible design, unreadable or invalid \
                  file; with --deny-warnings, a warning), 2 usage error (a bad option value or \
                  combination)."
)]
struct Cli {
    #[command(flatten)]
    global: write::GlobalArgs,
    #[command(subcommand)]
    command: Option<Command>,
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            // clap prints help and version to stdout with status 0, and
            // usage errors to stderr with status 2.
            let _ = e.print();
            return ExitCode::from(e.exit_code().clamp(0, 255) as u8);
        }
    };
    let command = cli
        .command
        .unwrap_or(Command::Run(smact_app::cmd::main_job::Args::default()));
    match write::run(&command, &cli.global) {
        Ok(code) => ExitCode::from(code),
        Err(e) => {
            eprintln!("error: {}", e.message());
            ExitCode::from(e.exit_code())
        }
    }
}
