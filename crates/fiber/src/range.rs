//! Documented ranges of physical inputs: one type, so every configuration
//! (material, actuator, scenario, bend) states its limits alike and every
//! refusal reads the same ("must be between LO and HI UNIT (why)").
//!
//! A range is not a claim about what is physically possible; it is the
//! domain where the model's arithmetic stays finite and meaningful (no
//! overflow to inf, no underflow to 0 in a divisor), chosen generously
//! around every real SMA actuator. The tables are in docs/RELIABILITY.md.

/// An inclusive range of a finite input, with its unit and the reason for
/// its bounds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// Smallest allowed value.
    pub lo: f64,
    /// Largest allowed value.
    pub hi: f64,
    /// Unit, as written after a number ("mm", "MPa", "" for none).
    pub unit: &'static str,
    /// Why these bounds (typical values), for the message.
    pub why: &'static str,
}

impl Range {
    /// A range `lo..=hi` in `unit`, with the reason for its bounds.
    pub const fn new(lo: f64, hi: f64, unit: &'static str, why: &'static str) -> Self {
        Range { lo, hi, unit, why }
    }

    /// True when `v` is finite and within the bounds (NaN and inf never are).
    ///
    /// ```
    /// let r = smact_fiber::Range::new(1.0, 2.0, "mm", "");
    /// assert!(r.contains(1.0) && r.contains(2.0));
    /// assert!(!r.contains(f64::NAN) && !r.contains(f64::INFINITY) && !r.contains(2.5));
    /// ```
    pub fn contains(&self, v: f64) -> bool {
        v.is_finite() && v >= self.lo && v <= self.hi
    }

    /// `v` when the range contains it, else the error `invalid(field, v,
    /// allowed)` of the caller's crate (`FiberError::invalid`,
    /// `ActuatorError::invalid`), `allowed` being [`Range::allowed`]: every
    /// range check, one rule and one message.
    ///
    /// ```
    /// let r = smact_fiber::Range::new(1.0, 2.0, "mm", "why");
    /// let invalid = |f: &str, v: f64, a: String| format!("{f} = {v}: {a}");
    /// assert_eq!(r.check("x_mm", 1.5, invalid), Ok(1.5));
    /// assert_eq!(r.check("x_mm", 3.0, invalid).unwrap_err(), "x_mm = 3: must be between 1 and 2 mm (why)");
    /// assert!(r.check("x_mm", f64::NAN, invalid).is_err());
    /// ```
    pub fn check<E>(
        &self,
        field: &str,
        v: f64,
        invalid: impl FnOnce(&str, f64, String) -> E,
    ) -> Result<f64, E> {
        if self.contains(v) {
            Ok(v)
        } else {
            Err(invalid(field, v, self.allowed()))
        }
    }

    /// What is allowed, in words: `must be between 1 and 2 mm (why)`.
    pub fn allowed(&self) -> String {
        format!("must be {}", self.bounds())
    }

    /// The bounds in words, for messages that say "must be" themselves:
    /// `between 1 and 2 mm (why)`.
    pub fn bounds(&self) -> String {
        let unit = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        let why = if self.why.is_empty() {
            String::new()
        } else {
            format!(" ({})", self.why)
        };
        format!("between {} and {}{unit}{why}", self.lo, self.hi)
    }
}

/// The range of `field` in a table of documented ranges (`MATERIAL_RANGES`,
/// `SPEC_RANGES`). Panics when the field has none: every checked field is
/// listed, so a miss is a programming error.
///
/// ```
/// let r = smact_fiber::range::lookup(smact_fiber::MATERIAL_RANGES, "diameter_mm");
/// assert_eq!((r.lo, r.hi), (1e-3, 50.0));
/// ```
pub fn lookup<'a>(table: &'a [(&str, Range)], field: &str) -> &'a Range {
    table
        .iter()
        .find(|(f, _)| *f == field)
        .map(|(_, r)| r)
        .expect("every checked field has a range")
}

/// Highest temperature the fiber model describes, degC. NiTi wire is
/// shape-set (annealed) at about 400-550 C; above 400 C its trained memory
/// and its transformation temperatures change, and the thermal constants were
/// identified far below (the thesis's fits and Dynalloy's data end near
/// 150-200 C). A result above this is outside the model, whatever it prints:
/// every front end warns of it ([`MODEL_MAX_WHY`] says why).
pub const MODEL_MAX_C: f64 = 400.0;

/// Why a temperature above [`MODEL_MAX_C`] is outside the model, as the
/// warnings of every front end say it.
pub const MODEL_MAX_WHY: &str = "where NiTi loses its trained shape (it is shape-set at 400-550 C); the model does not hold there";

/// Temperatures of measured records (thermal records, isobaric loops): above
/// absolute zero and below 2000 C (NiTi melts near 1310 C), the range the
/// command line accepts for temperature flags.
pub const MEASURED_TEMPERATURE_C: Range = Range::new(
    -273.15,
    2000.0,
    "degC",
    "above absolute zero; NiTi melts near 1310 C",
);

/// Strains of measured loops: a wire stretched or compressed by more than
/// half its length is not a measurement of NiTi (it recovers up to 8 %).
pub const MEASURED_STRAIN: Range = Range::new(-0.5, 0.5, "", "NiTi recovers up to about 0.08");

/// Stresses of measured loops, MPa: NiTi breaks near 1500 MPa.
pub const MEASURED_STRESS_MPA: Range = Range::new(-1e4, 1e4, "MPa", "NiTi breaks near 1500 MPa");

/// A number as error messages print it: as written for ordinary
/// magnitudes, in exponent form for huge or tiny ones (so `1e308` is not
/// printed as 309 digits).
///
/// ```
/// use smact_fiber::range::show;
/// assert_eq!(show(14.0), "14");
/// assert_eq!(show(1e308), "1e308");
/// assert_eq!(show(-1e-300), "-1e-300");
/// assert_eq!(show(f64::NAN), "NaN");
/// ```
pub fn show(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 || !v.is_finite() || (1e-4..1e9).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// A count or size as a message states it: [`show`] where it is finite, in
/// words where it overflowed (`1e308 s / 1e-4 s` of steps), never `inf`.
///
/// ```
/// use smact_fiber::range::show_count;
/// assert_eq!(show_count(2e10), "2e10");
/// assert_eq!(show_count(1e308 / 1e-4), "more than 1.8e308");
/// ```
pub fn show_count(v: f64) -> String {
    if v.is_finite() {
        show(v)
    } else {
        "more than 1.8e308".to_string()
    }
}
