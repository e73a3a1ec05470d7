//! # smact-app: one application layer for every front end
//!
//! Every smact command is one function here, from a request (plain data: the
//! command's options, with units in their names) to a [`Study`] (plain data:
//! title, summary, tables, charts, warnings, notes, and the files the request
//! asked for). The command-line tool, the reproduction, the Python package
//! and the FMU call these functions; none of them re-implements a command.
//!
//! ```
//! use smact_app::{Command, study, render::{render, Format}};
//! // `smact fiber heat` with its defaults, as a front end would build it.
//! let cmd = Command::from_args(["fiber", "heat", "--pulse-ms", "50"]).unwrap();
//! let s = study(&cmd).unwrap();
//! assert!(s.table("pulse_summary").is_some());
//! let text = render(&s, Format::Json);
//! assert!(text.contains("\"summary\""));
//! ```
//!
//! The layer reads the input files a request names (materials, scenarios,
//! measured loops) and never writes: files to write come back as
//! [`study::Artifact`]s, and rendering (text, CSV, JSON, figures) is in
//! [`render`] and `smact_plot`. Errors are [`AppError`], with the one rule
//! for exit codes ([`AppError::exit_code`]: 2 usage, 1 failure).

#![warn(missing_docs)]

pub mod charts;
pub mod cmd;
pub mod error;
pub mod format;
pub mod output;
pub mod prelude;
pub mod render;
pub mod study;
pub mod warn;

pub use error::{AppError, Result};
pub use output::{OutputArgs, ReportArgs};
pub use study::{Artifact, Chart, Study, Table, Value, Warning};

use clap::{FromArgMatches, Subcommand};

/// Every command of smact (the subcommands of the `smact` binary).
#[derive(Debug, Subcommand)]
pub enum Command {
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
    /// A co-simulation FMU (FMI 3.0 or 2.0) of a scenario's actuator and load or pair.
    Fmu(cmd::fmu::Args),
    /// The bending actuator: pose, fiber strains, 3D view.
    Bend(cmd::bend::Args),
    /// Reproduce every figure and number of the thesis.
    Reproduce(cmd::reproduce::Args),
    /// Join the JSON studies of a sweep's shards (`simulate --shard K/N`) into one.
    Merge(cmd::merge::Args),
}

impl Command {
    /// A command from its words, as on the command line without the program
    /// name (`["fiber", "heat", "--pulse-ms", "50"]`). Errors are clap's
    /// usage messages (exit 2).
    pub fn from_args<I, T>(args: I) -> Result<Command>
    where
        I: IntoIterator<Item = T>,
        T: Into<std::ffi::OsString> + Clone,
    {
        let cli = Command::augment_subcommands(
            clap::Command::new("smact")
                .subcommand_required(true)
                .no_binary_name(true),
        );
        let m = cli
            .try_get_matches_from(args)
            .map_err(|e| AppError::Usage(e.render().to_string().trim_end().to_string()))?;
        Command::from_arg_matches(&m)
            .map_err(|e| AppError::Usage(e.render().to_string().trim_end().to_string()))
    }

    /// The output options of the request (`--format`, `--out`, `--plot`), if
    /// the command has them.
    pub fn output(&self) -> Option<OutputArgs> {
        match self {
            Command::Run(_) | Command::Reproduce(_) | Command::Fmu(_) => None,
            Command::Material(c) => c.output(),
            Command::Fiber(c) => Some(c.output()),
            Command::Actuator(c) => Some(c.output().clone()),
            Command::Design(a) => Some(a.out.clone()),
            Command::Optimize(a) => Some(a.out.clone()),
            Command::Compare(a) => Some(a.out.clone()),
            Command::Simulate(a) => Some(a.output.clone()),
            Command::Bend(a) => Some(a.out.clone()),
            Command::Merge(a) => Some(a.out.output()),
        }
    }
}

/// Runs a command: the request in, the study out.
pub fn study(command: &Command) -> Result<Study> {
    match command {
        Command::Run(a) => cmd::main_job::study(a),
        Command::Material(c) => cmd::material::study(c),
        Command::Fiber(c) => cmd::fiber::study(c),
        Command::Actuator(c) => cmd::actuator::study(c),
        Command::Design(a) => cmd::design::study(a),
        Command::Optimize(a) => cmd::optimize::study(a),
        Command::Compare(a) => cmd::compare::study(a),
        Command::Simulate(a) => cmd::simulate::study(a),
        Command::Fmu(a) => cmd::fmu::study(a),
        Command::Bend(a) => cmd::bend::study(a),
        Command::Reproduce(a) => cmd::reproduce::study(a),
        Command::Merge(a) => cmd::merge::study(a),
    }
}
