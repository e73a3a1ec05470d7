//! Errors of the tension-actuator model.

use smact_fiber::range::show;
use thiserror::Error;

/// Everything that can go wrong describing or solving a tension actuator.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ActuatorError {
    /// A parameter is outside its allowed range.
    #[error("{field} = {} is invalid: {allowed}", smact_fiber::range::show(*.value))]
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
    /// A design problem has no solution in the range searched.
    #[error(
        "no {variable} in [{}, {}] gives {} N at {} mm: the most force reachable there is {} N \
         (at {variable} = {})",
        show(*range_lo), show(*range_hi), show(*force_n), show(*stroke_mm),
        show(*best_force_n), show(*best_value)
    )]
    NoSolution {
        /// The free design variable (`length_mm`, `notches`, ...).
        variable: String,
        /// Force asked for, N.
        force_n: f64,
        /// Stroke asked for, mm.
        stroke_mm: f64,
        /// Lower end of the range searched.
        range_lo: f64,
        /// Upper end of the range searched.
        range_hi: f64,
        /// Largest force found in the range, N.
        best_force_n: f64,
        /// Where it was found.
        best_value: f64,
    },
    /// No design in an optimiser's search space pulls the required force
    /// within the constraints ([`crate::optimize`]).
    #[error(
        "no design in the search space pulls {force_n} N at {stroke_mm} mm within the \
         constraints: the strongest feasible design pulls only {best_force_n} N \
         ({evaluated} geometries evaluated); lower the force, or widen the envelope or the grid"
    )]
    NoFeasibleDesign {
        /// Force asked for, N.
        force_n: f64,
        /// Stroke asked for, mm.
        stroke_mm: f64,
        /// Largest force of a feasible design, N.
        best_force_n: f64,
        /// Geometries evaluated.
        evaluated: u64,
    },
    /// A requested operating point cannot be reached.
    #[error("{what}: {detail}")]
    Unreachable {
        /// What was asked for.
        what: String,
        /// Why not, with numbers.
        detail: String,
    },
    /// A load needs more fiber strain than the design's largest: the
    /// actuator cannot hold it ([`crate::model::holds_strain`], the rule the
    /// simulator applies too).
    #[error(
        "a load of {} N needs a fiber strain of {} ({when}), beyond the \
         actuator's max_fiber_strain {max_strain}: the actuator cannot hold this load",
        smact_fiber::range::show(*.force_n),
        strain_text(*.strain)
    )]
    LoadTooLarge {
        /// The load, N.
        force_n: f64,
        /// Which state needs the strain (`cold`, `heated`).
        when: String,
        /// Fiber strain the load's equilibrium needs.
        strain: f64,
        /// Largest strain allowed.
        max_strain: f64,
    },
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
        ActuatorError::InvalidParameter {
            field: field.into(),
            value,
            allowed: allowed.into(),
        }
    }
}

/// A strain as the errors print it: four decimals where that is readable,
/// the exponent form beyond (a load of 1e30 N printed a 27-digit strain), and
/// words where it overflowed.
fn strain_text(strain: f64) -> String {
    if !strain.is_finite() {
        "more than any finite value".to_string()
    } else if strain.abs() < 1e6 {
        format!("{strain:.4}")
    } else {
        smact_fiber::range::show(strain)
    }
}
