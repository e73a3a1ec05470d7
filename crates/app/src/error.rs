//! Errors of the application layer: the subsystem errors joined with
//! `#[from]`, usage errors (a bad option or combination), failures on valid
//! input (no design meets the requirement), files that cannot be read, and a
//! context chain (`--material x.toml: material file x.toml: ...`).
//!
//! [`AppError::exit_code`] is the one rule for a process's exit status:
//! 2 for a usage error (a value or combination of options the command does not
//! accept, also when a library's validation refuses it), 1 for a failure (an
//! infeasible design, a solver that found nothing, a file that cannot be read
//! or whose content is invalid).

use std::fmt::Display;

use smact::actuator::ActuatorError;
use smact::bend::BendError;
use smact::fiber::FiberError;
use smact::sim::SimError;

/// Result of the application layer.
pub type Result<T, E = AppError> = std::result::Result<T, E>;

/// An error of a command.
#[derive(Debug, thiserror::Error)]
pub enum AppError {
    /// A bad option value or combination (exit 2).
    #[error("{0}")]
    Usage(String),
    /// A failure on valid input (exit 1).
    #[error("{0}")]
    Failure(String),
    /// The fiber model refused or failed.
    #[error(transparent)]
    Fiber(#[from] FiberError),
    /// The actuator model refused or failed.
    #[error(transparent)]
    Actuator(#[from] ActuatorError),
    /// The simulator refused or failed.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// The bending model refused or failed.
    #[error(transparent)]
    Bend(#[from] BendError),
    /// A figure could not be drawn.
    #[error(transparent)]
    Plot(#[from] smact_plot::PlotError),
    /// The 3D view could not be built.
    #[error(transparent)]
    View(#[from] smact_view::ViewError),
    /// The reproduction failed.
    #[error(transparent)]
    Reproduce(#[from] smact_reproduce::ReproduceError),
    /// A CSV file could not be read.
    #[error(transparent)]
    Csv(#[from] csv::Error),
    /// A number in a file could not be read.
    #[error(transparent)]
    Number(#[from] std::num::ParseFloatError),
    /// A TOML document could not be read.
    #[error(transparent)]
    Toml(#[from] toml::de::Error),
    /// Text that is not UTF-8.
    #[error(transparent)]
    Utf8(#[from] std::string::FromUtf8Error),
    /// A file could not be read.
    #[error("cannot read {path}")]
    Read {
        /// The file.
        path: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// Something inside a file (its content is the culprit: exit 1).
    #[error("{path}")]
    File {
        /// The file, as given.
        path: String,
        /// What is wrong inside it.
        #[source]
        source: Box<AppError>,
    },
    /// An error with what was being done.
    #[error("{context}")]
    Context {
        /// What was being done (often the option and its value).
        context: String,
        /// The cause.
        #[source]
        source: Box<AppError>,
    },
}

/// A usage error from a format string: `return Err(usage!("--x {v}: ..."))`.
#[macro_export]
macro_rules! usage {
    ($($t:tt)*) => { $crate::error::AppError::Usage(format!($($t)*)) };
}

/// Returns a usage error from a format string.
#[macro_export]
macro_rules! bail {
    ($($t:tt)*) => { return Err($crate::error::AppError::Usage(format!($($t)*))) };
}

impl AppError {
    /// The process exit status for this error: 2 usage, 1 failure.
    pub fn exit_code(&self) -> u8 {
        match self {
            AppError::Usage(_) => 2,
            AppError::Failure(_)
            | AppError::Read { .. }
            | AppError::File { .. }
            | AppError::Plot(_)
            | AppError::Csv(_)
            | AppError::Number(_)
            | AppError::Toml(_)
            | AppError::Utf8(_)
            | AppError::Reproduce(_) => 1,
            AppError::Context { source, .. } => source.exit_code(),
            AppError::Fiber(e) => fiber_code(e),
            AppError::Actuator(e) => match e {
                ActuatorError::InvalidParameter { .. } | ActuatorError::UnknownPreset { .. } => 2,
                ActuatorError::Material(f) => fiber_code(f),
                _ => 1,
            },
            AppError::Sim(e) => match e.innermost() {
                SimError::InvalidField { .. } | SimError::Assignment { .. } => 2,
                _ => 1,
            },
            AppError::Bend(e) => match e {
                BendError::Parse { .. } => 1,
                _ => 2,
            },
            AppError::View(e) => match e {
                smact_view::ViewError::Bend(b) => AppError::exit_code_bend(b),
                _ => 2,
            },
        }
    }

    fn exit_code_bend(e: &BendError) -> u8 {
        match e {
            BendError::Parse { .. } => 1,
            _ => 2,
        }
    }

    /// The whole message: this error and its causes joined by ": ", as
    /// printed after `error: `.
    pub fn message(&self) -> String {
        let mut s = self.to_string();
        let mut cur: Option<&dyn std::error::Error> = std::error::Error::source(self);
        while let Some(e) = cur {
            let m = e.to_string();
            if !s.ends_with(&m) {
                s += ": ";
                s += &m;
            }
            cur = e.source();
        }
        s
    }

    /// Wraps the error of reading or interpreting a file (exit 1).
    pub fn in_file(self, path: impl Display) -> AppError {
        AppError::File {
            path: path.to_string(),
            source: Box::new(self),
        }
    }
}

fn fiber_code(e: &FiberError) -> u8 {
    match e {
        FiberError::InvalidParameter { .. }
        | FiberError::Missing { .. }
        | FiberError::UnknownPreset { .. } => 2,
        _ => 1,
    }
}

/// Adds context to errors, as `anyhow::Context` does, keeping the cause typed.
pub trait Context<T> {
    /// Wraps the error with a context.
    fn context<C: Display>(self, context: C) -> Result<T>;
    /// Wraps the error with a lazily built context.
    fn with_context<C: Display, F: FnOnce() -> C>(self, f: F) -> Result<T>;
}

impl<T, E: Into<AppError>> Context<T> for std::result::Result<T, E> {
    fn context<C: Display>(self, context: C) -> Result<T> {
        self.map_err(|e| AppError::Context {
            context: context.to_string(),
            source: Box::new(e.into()),
        })
    }
    fn with_context<C: Display, F: FnOnce() -> C>(self, f: F) -> Result<T> {
        self.map_err(|e| AppError::Context {
            context: f().to_string(),
            source: Box::new(e.into()),
        })
    }
}

impl<T> Context<T> for Option<T> {
    fn context<C: Display>(self, context: C) -> Result<T> {
        self.ok_or_else(|| AppError::Usage(context.to_string()))
    }
    fn with_context<C: Display, F: FnOnce() -> C>(self, f: F) -> Result<T> {
        self.ok_or_else(|| AppError::Usage(f().to_string()))
    }
}

/// The largest input file smact reads (a scenario, a material, a current
/// table, a tolerance file, a measured loop): 256 MiB, some 10^7 rows of a
/// CSV table. Beyond it the file is refused rather than read whole (a
/// scenario naming `/dev/zero` as its table grew the process to 24 GB).
pub const MAX_INPUT_BYTES: u64 = 256 << 20;

/// Reads a text file of at most [`MAX_INPUT_BYTES`]; the error names it
/// (exit 1).
pub fn read_text(path: &std::path::Path) -> Result<String> {
    use std::io::Read;
    let read = || -> std::io::Result<String> {
        let mut text = String::new();
        std::fs::File::open(path)?
            .take(MAX_INPUT_BYTES + 1)
            .read_to_string(&mut text)?;
        if text.len() as u64 > MAX_INPUT_BYTES {
            return Err(std::io::Error::other(format!(
                "it is larger than {} MiB, the most smact reads as an input file",
                MAX_INPUT_BYTES >> 20
            )));
        }
        Ok(text)
    };
    read().map_err(|source| AppError::Read {
        path: path.display().to_string(),
        source,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regression_an_endless_input_file_is_refused_at_the_size_limit() {
        // /dev/zero (NUL bytes, valid UTF-8) as a scenario's table was read
        // until the process held 24 GB. Now at most 256 MiB + 1 byte is read.
        let e = read_text(std::path::Path::new("/dev/zero")).unwrap_err();
        assert_eq!(e.exit_code(), 1);
        assert!(
            e.message().contains("larger than 256 MiB"),
            "{}",
            e.message()
        );
    }

    #[test]
    fn usage_and_failure_have_their_exit_codes() {
        assert_eq!(AppError::Usage("x".into()).exit_code(), 2);
        assert_eq!(AppError::Failure("x".into()).exit_code(), 1);
        // A usage error inside a file is the file's fault: exit 1.
        assert_eq!(AppError::Usage("x".into()).in_file("a.toml").exit_code(), 1);
        let e: Result<()> = Err(AppError::Usage("bad".into()));
        let e = e.context("--material a").unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert_eq!(e.message(), "--material a: bad");
    }
}
