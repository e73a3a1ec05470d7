//! Errors of the fiber model: one enum, carrying the numbers of the failure.

use thiserror::Error;

/// Everything that can go wrong when building or using a fiber model.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum FiberError {
    /// A material or fiber parameter is outside its allowed range.
    #[error("{field} = {} is invalid: {allowed}", crate::range::show(*.value))]
    InvalidParameter {
        /// Name of the field, as written in a material file (`af_c`, `ep_mpa`, ...).
        field: String,
        /// The offending value.
        value: f64,
        /// What is allowed, in words ("must be above as_c = 97 degC (Af above As)").
        allowed: String,
    },
    /// A field that the rest of the description requires is absent.
    #[error("{field} is missing: {detail}")]
    Missing {
        /// Name of the field, as written in a material file.
        field: String,
        /// Why it is needed, and what to give.
        detail: String,
    },
    /// A material file could not be parsed.
    #[error("material file is not valid TOML for a material: {0}")]
    Parse(String),
    /// No built-in preset of that name.
    #[error("unknown material preset '{name}' (known: {known})")]
    UnknownPreset {
        /// The name asked for.
        name: String,
        /// Comma-separated list of known presets.
        known: String,
    },
    /// A requested operating point cannot be reached (for example a temperature
    /// below ambient, which no current reaches).
    #[error("{what}: {detail}")]
    Unreachable {
        /// What was asked for.
        what: String,
        /// Why it cannot be reached, with numbers.
        detail: String,
    },
    /// A measured data set (an isobaric loop) is malformed or unusable: names
    /// the file (its label), the data row (1-based, header not counted) and
    /// the column where known.
    #[error("{file}{}: {detail}", data_location(.row, .column))]
    Data {
        /// Label of the data set (usually its file name).
        file: String,
        /// Data row, 1-based (the header is not counted), when one row is at fault.
        row: Option<usize>,
        /// Column name, when one column is at fault.
        column: Option<String>,
        /// What is wrong, with numbers, and what is allowed.
        detail: String,
    },
}

fn data_location(row: &Option<usize>, column: &Option<String>) -> String {
    match (row, column) {
        (Some(r), Some(c)) => format!(": row {r}, column {c}"),
        (Some(r), None) => format!(": row {r}"),
        (None, Some(c)) => format!(": column {c}"),
        (None, None) => String::new(),
    }
}

impl FiberError {
    /// Shorthand for [`FiberError::InvalidParameter`].
    pub fn invalid(field: &str, value: f64, allowed: impl Into<String>) -> Self {
        FiberError::InvalidParameter {
            field: field.to_string(),
            value,
            allowed: allowed.into(),
        }
    }

    /// Shorthand for [`FiberError::Data`].
    pub fn data(
        file: &str,
        row: Option<usize>,
        column: Option<&str>,
        detail: impl Into<String>,
    ) -> Self {
        FiberError::Data {
            file: file.to_string(),
            row,
            column: column.map(str::to_string),
            detail: detail.into(),
        }
    }
}
