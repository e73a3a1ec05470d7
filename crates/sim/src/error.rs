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

/// The value of an invalid field as its message shows it: a huge or tiny
/// number written out in full (an f64's `Display`: 1e308 has 309 digits) in
/// exponent form ([`smact_fiber::range::show`]), but only when that form
/// denotes the very number written; anything else as written, such as an
/// integer or a decimal longer than an f64 holds (a count of 2^63 - 1, whose
/// nearest f64 is 9.223372036854776e18).
fn shown(text: String) -> String {
    if text.len() <= 17 {
        return text;
    }
    let Ok(v) = text.parse::<f64>() else {
        return text;
    };
    let short = smact_fiber::range::show(v);
    if decimal(&text).is_some_and(|d| decimal(&short) == Some(d)) {
        short
    } else {
        text
    }
}

/// A decimal numeral (`-12.5e3`) as the number it denotes: its sign, its
/// significant digits (no leading or trailing zeros) and the power of ten
/// of the first of them (zero as no digits, of either sign); `None` for
/// anything else (`nan`, `inf`, a word).
fn decimal(s: &str) -> Option<(bool, String, i64)> {
    let (negative, s) = match s.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, s.strip_prefix('+').unwrap_or(s)),
    };
    let (mantissa, exp) = match s.find(['e', 'E']) {
        Some(i) => (&s[..i], s[i + 1..].parse::<i64>().ok()?),
        None => (s, 0),
    };
    let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let digits = format!("{int}{frac}");
    if digits.is_empty() || !digits.bytes().all(|c| c.is_ascii_digit()) {
        return None;
    }
    let significant = digits.trim_start_matches('0');
    let leading = (digits.len() - significant.len()) as i64;
    let significant = significant.trim_end_matches('0');
    if significant.is_empty() {
        return Some((false, String::new(), 0));
    }
    let first = int.len() as i64 - 1 - leading + exp;
    Some((negative, significant.to_string(), first))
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
    fn decimals_compare_by_the_number_they_denote() {
        let d = |s: &str| decimal(s).unwrap();
        assert_eq!(d("1500"), d("1.5e3"));
        assert_eq!(d("0.00015"), d("1.5e-4"));
        assert_eq!(d("-0.0"), d("0"));
        assert_ne!(d("-1.5"), d("1.5"));
        assert_ne!(d("15"), d("1.5"));
        assert_eq!(decimal("nan"), None);
        assert_eq!(decimal("1e"), None);
        assert_eq!(decimal("."), None);
    }
}
