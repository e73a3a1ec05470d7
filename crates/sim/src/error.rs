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
        /// The offending value, as written ([`SimError::invalid`] shows a
        /// number by [`smact_fiber::range::show`]'s rule).
        value: String,
        /// What is allowed, in words.
        allowed: String,
    },
    /// The scenario text is not valid TOML, or does not have the scenario's shape
    /// (unknown key, missing key, wrong type).
    #[error("scenario: {0}")]
    Parse(String),
    /// A `--set` assignment ([`crate::ScenarioDoc::set_assignment`]) gave a
    /// value the scenario cannot take (wrong type or shape): a bad option,
    /// where [`SimError::Parse`] is a bad file.
    #[error("scenario: {message} (set by --set {assignment})")]
    Assignment {
        /// The assignment as given, `KEY=VALUE`.
        assignment: String,
        /// The reader's message, at the key's path.
        message: String,
    },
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

/// The value of an invalid field as its message shows it: as written,
/// but for a number that [`smact_fiber::range::show`] (the one rule of
/// numbers in messages) writes in exponent form, huge or tiny, when the text
/// is that number printed in full (Rust's printing of an f64 or of an integer
/// an f64 holds exactly; TOML's adds `.0` to an integral float): 1e308, not
/// its 309 digits. Any other text as written: a word, a number written in a
/// form of its own (`1e5`, `1.0`), an integer or a decimal longer than an
/// f64 holds (a count of 2^63 - 1, whose nearest f64 is 2^63).
fn shown(text: String) -> String {
    let Ok(v) = text.parse::<f64>() else {
        return text;
    };
    let (full, short) = (v.to_string(), smact_fiber::range::show(v));
    if short != full && text.strip_suffix(".0").unwrap_or(&text) == full {
        short
    } else {
        text
    }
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
        SimError::InvalidField {
            field: field.into(),
            value: shown(value.to_string()),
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

#[cfg(test)]
mod tests {
    use super::*;

    fn value(e: SimError) -> String {
        match e {
            SimError::InvalidField { value, .. } => value,
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn huge_and_tiny_numbers_are_shown_in_exponent_form() {
        // f64's Display writes 1e308 as 309 digits and 1e-300 with 300 zeros.
        assert_eq!(value(SimError::invalid("a", 1e308, "")), "1e308");
        assert_eq!(value(SimError::invalid("a", -1e-300, "")), "-1e-300");
        assert_eq!(value(SimError::invalid("a", 1.5e22, "")), "1.5e22");
        // The text of a toml float, whatever its form, the same.
        let t = toml::Value::Float(2.5e300);
        assert_eq!(value(SimError::invalid("a", &t, "")), "2.5e300");
        // Short values, numbers or not, as written.
        assert_eq!(value(SimError::invalid("a", 0.001, "")), "0.001");
        assert_eq!(value(SimError::invalid("a", "(missing)", "")), "(missing)");
    }

    #[test]
    fn regression_a_long_integer_is_shown_as_written_not_rounded_to_an_f64() {
        // `monte_carlo.runs = 9223372036854775807` was shown as
        // 9.223372036854776e18: 19 digits parse as a float, but the nearest
        // f64 is 2^63 = 9223372036854775808, another number.
        assert_eq!(
            value(SimError::invalid("monte_carlo.runs", i64::MAX, "")),
            "9223372036854775807"
        );
        assert_eq!(
            value(SimError::invalid("a", u64::MAX, "")),
            "18446744073709551615"
        );
        // A decimal with more digits than an f64 holds, the same.
        let long = "0.1000000000000000000000001";
        assert_eq!(value(SimError::invalid("a", long, "")), long);
        // A long integer an f64 holds exactly (10^20) may take the short form.
        assert_eq!(
            value(SimError::invalid("a", 100_000_000_000_000_000_000u128, "")),
            "1e20"
        );
    }

    #[test]
    fn regression_a_number_is_shown_by_the_rule_of_show_whatever_the_length_of_its_text() {
        // A text of at most 17 characters was shown as written, longer ones
        // in exponent form beyond 1e-4..1e9: 5e9 was shown as 5000000000
        // (10 characters) here and as 5e9 by the material and actuator
        // errors (`smact_fiber::range::show`). One rule now, by value.
        assert_eq!(value(SimError::invalid("a", 5e9, "")), "5e9");
        assert_eq!(value(SimError::invalid("a", 10_000_000_000u64, "")), "1e10");
        assert_eq!(value(SimError::invalid("a", 0.00002, "")), "2e-5");
        // Inside 1e-4..1e9, as written, whatever the type.
        assert_eq!(
            value(SimError::invalid("a", 999_999_999u64, "")),
            "999999999"
        );
        assert_eq!(value(SimError::invalid("a", 0.0001, "")), "0.0001");
        // Not the number printed in full: as written (a TOML float keeps
        // its `.0`, which tells a float from the integer a count needs).
        assert_eq!(value(SimError::invalid("a", "1e5", "")), "1e5");
        let one = toml::Value::Float(1.0);
        assert_eq!(value(SimError::invalid("a", &one, "")), "1.0");
        let big = toml::Value::Float(5e9);
        assert_eq!(value(SimError::invalid("a", &big, "")), "5e9");
        assert_eq!(value(SimError::invalid("a", "+5", "")), "+5");
        // NaN and infinities as an f64 prints them.
        assert_eq!(value(SimError::invalid("a", f64::NAN, "")), "NaN");
        assert_eq!(value(SimError::invalid("a", f64::NEG_INFINITY, "")), "-inf");
    }
}
