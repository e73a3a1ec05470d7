//! What a request asks of its outputs: the format, the report file and the
//! figure file. Plain data: the application layer only records them (a
//! command may check that `--plot` has a figure to draw); the front end
//! renders and writes.

use std::path::PathBuf;

use crate::render::Format;

/// The output options shared by every command.
#[derive(Clone, Debug, Default, clap::Args)]
pub struct OutputArgs {
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Write the report to this file instead of standard output (its extension
    /// must agree with --format: .txt, .csv, .json).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Render the command's figure to this file (.svg or .png).
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    pub plot: Option<PathBuf>,
}

/// The output options of a command that has no figure (`smact merge`: the
/// shards carry no figure data): `--format` and `--out`, no `--plot`.
#[derive(Clone, Debug, Default, clap::Args)]
pub struct ReportArgs {
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Table)]
    pub format: Format,
    /// Write the report to this file instead of standard output (its extension
    /// must agree with --format: .txt, .csv, .json).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

impl ReportArgs {
    /// As the output options of every command, with no figure.
    pub fn output(&self) -> OutputArgs {
        OutputArgs {
            format: self.format,
            out: self.out.clone(),
            plot: None,
        }
    }
}
