//! The thermal state an actuator is evaluated in: a Martensite fraction, a
//! temperature (with stress-induced Martensite), a steady supply current, or
//! the "rated current" of the thesis's Section 4.5.
//!
//! "Rated current" is not defined in the thesis. Here it is the steady
//! current whose steady-state fiber temperature is `Af + margin` (default
//! margin 10 degC, one transformation width `Af - As` of the thesis alloy):
//! an unloaded fiber is then fully Austenite, while a loaded one keeps the
//! stress-induced Martensite that its stress implies (Eq. 3.9). See
//! docs/MODEL-actuator.md.

use serde::{Deserialize, Serialize};
use smact_fiber::Branch;
use smact_fiber::range::{MEASURED_TEMPERATURE_C, Range};

use crate::ActuatorError;

/// Default margin of the rated steady temperature above Af, degC.
pub const DEFAULT_RATED_MARGIN_C: f64 = 10.0;

/// The Martensite fraction a user may give: 0 (Austenite) to 1 (Martensite).
pub const FRACTION_RANGE: Range = Range::new(0.0, 1.0, "", "0 = Austenite, 1 = Martensite");

/// The fiber temperature a user may give, degC: the one temperature range of
/// every input, [`smact_fiber::range::MEASURED_TEMPERATURE_C`] (the command
/// line's temperature flags too).
pub const TEMPERATURE_RANGE_C: Range = MEASURED_TEMPERATURE_C;

/// How the fibers are heated, as a user states it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Drive {
    /// A fixed Martensite fraction, 0 (Austenite) to 1 (Martensite), with no
    /// stress dependence (the thesis's `Force_stroke` with `Rm` given).
    Fraction(f64),
    /// A fiber temperature, degC, reached on the heating branch of the major
    /// loop (from cold) or the cooling branch (from hot); stress-induced
    /// Martensite is solved self-consistently.
    Temperature {
        /// Fiber temperature, degC.
        celsius: f64,
        /// Which major-loop branch the fiber is on.
        branch: Branch,
    },
    /// A constant supply current held until steady state, A; the steady
    /// temperature, then as [`Drive::Temperature`] on the heating branch.
    SupplyCurrent(f64),
    /// The rated current: steady temperature `Af + margin_c`, then as
    /// [`Drive::Temperature`] on the heating branch.
    Rated {
        /// Margin of the steady temperature above Af, degC.
        margin_c: f64,
    },
}

impl Drive {
    /// Pure Martensite (`Rm = 1`), the cold actuator.
    pub const MARTENSITE: Drive = Drive::Fraction(1.0);
    /// Pure Austenite (`Rm = 0`), the hot actuator without stress-induced Martensite.
    pub const AUSTENITE: Drive = Drive::Fraction(0.0);
    /// The rated current with the default margin.
    pub const RATED: Drive = Drive::Rated {
        margin_c: DEFAULT_RATED_MARGIN_C,
    };

    /// A fixed Martensite fraction a user gave as `field`, checked against
    /// [`FRACTION_RANGE`]: the error names `field`, the value and the range.
    ///
    /// ```
    /// use smact_actuator::Drive;
    /// assert_eq!(Drive::fraction("rm", 0.25), Ok(Drive::Fraction(0.25)));
    /// let e = Drive::fraction("rm", 1.5).unwrap_err().to_string();
    /// assert!(e.starts_with("rm = 1.5 is invalid: must be between 0 and 1"), "{e}");
    /// ```
    pub fn fraction(field: &str, rm: f64) -> Result<Drive, ActuatorError> {
        FRACTION_RANGE
            .check(field, rm, ActuatorError::invalid)
            .map(Drive::Fraction)
    }

    /// A fiber temperature on `branch` a user gave as `field`, degC, checked
    /// against [`TEMPERATURE_RANGE_C`]: the error names `field`, the value and
    /// the range.
    pub fn temperature(field: &str, celsius: f64, branch: Branch) -> Result<Drive, ActuatorError> {
        TEMPERATURE_RANGE_C
            .check(field, celsius, ActuatorError::invalid)
            .map(|celsius| Drive::Temperature { celsius, branch })
    }

    /// A temperature on the heating branch (heated from cold).
    pub fn heated_to(celsius: f64) -> Drive {
        Drive::Temperature {
            celsius,
            branch: Branch::Heating,
        }
    }

    /// A short label for tables and legends (`Rm=1`, `T=120C`, `I=3A`, `rated`).
    pub fn label(&self) -> String {
        match *self {
            Drive::Fraction(1.0) => "Martensite (Rm=1)".into(),
            Drive::Fraction(0.0) => "Austenite (Rm=0)".into(),
            Drive::Fraction(rm) => format!("Rm={rm}"),
            Drive::Temperature {
                celsius,
                branch: Branch::Heating,
            } => format!("T={celsius} C heating"),
            Drive::Temperature {
                celsius,
                branch: Branch::Cooling,
            } => format!("T={celsius} C cooling"),
            Drive::SupplyCurrent(a) => format!("I={a} A steady"),
            Drive::Rated { margin_c } => format!("rated current (Af+{margin_c} C)"),
        }
    }
}

/// A drive resolved against an actuator: what the force evaluation needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Phase {
    /// Fixed Martensite fraction.
    Fraction(f64),
    /// Fiber temperature and branch (stress-induced Martensite applies).
    Heated {
        /// Fiber temperature, degC.
        temperature_c: f64,
        /// Major-loop branch.
        branch: Branch,
    },
}
