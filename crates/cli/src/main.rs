//! `smact`: the command-line interface. Thin glue: parse, validate, call the
//! physics library, write outputs. Run with no arguments for the main job
//! (a summary of the built-in thesis designs).

use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod cmd;
mod output;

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
                  every option with its unit and default."
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// The main job: summary of the built-in fiber and actuator, with figures.
    Run(cmd::main_job::Args),
    /// Show or export SMA materials.
    #[command(subcommand)]
    Material(cmd::material::Command),
    /// One SMA fiber: heating, phase, stress-strain.
    #[command(subcommand)]
    Fiber(cmd::fiber::Command),
    /// The woven tension actuator: geometry and force-stroke.
    #[command(subcommand)]
    Actuator(cmd::actuator::Command),
    /// Design a tension actuator for a force and stroke.
    Design(cmd::design::Args),
    /// Search the whole design space in an envelope: strongest, lightest, Pareto front.
    Optimize(cmd::optimize::Args),
    /// Compare SMA actuators with a solenoid and a McKibben muscle (thesis Section 4.5).
    Compare(cmd::compare::Args),
    /// Simulate actuators in time from a scenario file.
    Simulate(cmd::simulate::Args),
    /// The bending actuator: pose, fiber strains, 3D view.
    Bend(cmd::bend::Args),
    /// Reproduce every figure and number of the thesis.
    Reproduce(cmd::reproduce::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        None => cmd::main_job::run(&cmd::main_job::Args::default()),
        Some(Command::Run(a)) => cmd::main_job::run(&a),
        Some(Command::Material(c)) => cmd::material::run(&c),
        Some(Command::Fiber(c)) => cmd::fiber::run(&c),
        Some(Command::Actuator(c)) => cmd::actuator::run(&c),
        Some(Command::Design(a)) => cmd::design::run(&a),
        Some(Command::Optimize(a)) => cmd::optimize::run(&a),
        Some(Command::Compare(a)) => cmd::compare::run(&a),
        Some(Command::Simulate(a)) => cmd::simulate::run(&a),
        Some(Command::Bend(a)) => cmd::bend::run(&a),
        Some(Command::Reproduce(a)) => cmd::reproduce::run(&a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}
