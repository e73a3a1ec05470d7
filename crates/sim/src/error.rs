//! Errors of the time-domain simulation: one enum, carrying the numbers of
//! the failure and the scenario field it comes from.

use thiserror::Error;

/// Everything that can go wrong building or running a simulation.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SimError {
    /// A scenario field is outside its allowed range.
    #[error("{field} = {value} is invalid: {allowed}")]
    InvalidField {
        /// Dotted path of the field in the scenario (`time.step_s`).
        field: String,
        /// The offending value, as written.
        value: String,
        /// What is allowed, in words.
        allowed: String,
    },
    /// The scenario text is not valid TOML, or does not have the scenario's shape
    /// (unknown key, missing key, wrong type).
    #[error("scenario: {0}")]
    Parse(String),
    /// An actuator of the scenario is invalid.
    #[error("{field}: {message}")]
    Actuator {
        /// Dotted path of the actuator in the scenario (`actuator`, `load.actuator`).
        field: String,
        /// The actuator model's message.
        message: String,
    },
    /// The load needs more fiber strain than the actuator may take: it cannot
    /// hold the load.
    #[error(
        "at t = {time_s} s the load{} (set by {field}) needs a fiber strain of {strain:.4} in \
         {actuator}, beyond its max_fiber_strain {max_strain}: the actuator cannot hold this load",
        load_text(*.load_n)
    )]
    LoadTooLarge {
        /// Scenario field that sets the load.
        field: String,
        /// Time of the failure, s.
        time_s: f64,
        /// Load force at the failure, N.
        load_n: f64,
        /// Fiber strain the equilibrium needs.
        strain: f64,
        /// Largest strain allowed.
        max_strain: f64,
        /// Which actuator (`actuator`, `load.actuator`).
        actuator: String,
    },
    /// The equilibrium solve failed to converge (a defect: please report it).
    #[error(
        "equilibrium did not converge at t = {time_s} s: residual {residual_n:e} N after \
         {iterations} iterations"
    )]
    NoConvergence {
        /// Time, s.
        time_s: f64,
        /// Force residual left, N.
        residual_n: f64,
        /// Iterations used.
        iterations: u32,
    },
    /// A state variable became NaN or infinite.
    #[error("{what} became non-finite ({value}) at t = {time_s} s")]
    NonFinite {
        /// Which quantity.
        what: &'static str,
        /// Its value.
        value: f64,
        /// Time, s.
        time_s: f64,
    },
    /// The error of one lane of a [`crate::Batch`].
    #[error("lane {lane}: {source}")]
    Lane {
        /// Index of the lane (0-based).
        lane: usize,
        /// The lane's own error.
        source: Box<SimError>,
    },
}

fn load_text(load_n: f64) -> String {
    if load_n.is_finite() {
        format!(" of {load_n:.4} N")
    } else {
        String::new()
    }
}

impl SimError {
    /// Shorthand for [`SimError::InvalidField`].
    pub fn invalid(
        field: impl Into<String>,
        value: impl ToString,
        allowed: impl Into<String>,
    ) -> Self {
        // A huge or tiny number in exponent form (1e308, not 309 digits).
        let value = value.to_string();
        let value = match value.parse::<f64>() {
            Ok(v) if value.len() > 17 => smact_fiber::range::show(v),
            _ => value,
        };
        SimError::InvalidField {
            field: field.into(),
            value,
            allowed: allowed.into(),
        }
    }

    /// The scenario field the error is about, when there is one.
    pub fn field(&self) -> Option<&str> {
        match self {
            SimError::InvalidField { field, .. }
            | SimError::Actuator { field, .. }
            | SimError::LoadTooLarge { field, .. } => Some(field),
            SimError::Lane { source, .. } => source.field(),
            _ => None,
        }
    }

    /// The error itself, or for a lane's error the lane's own (what decides
    /// whether it is a usage error).
    pub fn innermost(&self) -> &SimError {
        match self {
            SimError::Lane { source, .. } => source.innermost(),
            other => other,
        }
    }
}
