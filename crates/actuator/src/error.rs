//! Errors of the tension-actuator model.

use thiserror::Error;

/// Everything that can go wrong describing or solving a tension actuator.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ActuatorError {
    /// A parameter is outside its allowed range.
    #[error("{field} = {value} is invalid: {allowed}")]
    InvalidParameter {
        /// Field name as written in an actuator file.
        field: String,
        /// The offending value.
        value: f64,
        /// What is allowed.
        allowed: String,
    },
    /// The fiber material is invalid.
    #[error("material: {0}")]
    Material(#[from] smact_fiber::FiberError),
    /// An actuator file could not be parsed.
    #[error("actuator file is not valid: {0}")]
    Parse(String),
    /// No built-in preset of that name.
    #[error("unknown actuator preset '{name}' (known: {known})")]
    UnknownPreset {
        /// Name asked for.
        name: String,
        /// Known presets.
        known: String,
    },
}

impl ActuatorError {
    /// Shorthand for [`ActuatorError::InvalidParameter`].
    pub fn invalid(field: &str, value: f64, allowed: impl Into<String>) -> Self {
        ActuatorError::InvalidParameter { field: field.into(), value, allowed: allowed.into() }
    }
}
