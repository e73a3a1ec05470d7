//! The one number formatter of every report and message.
//!
//! - [`number`]: a value for a person to read (six significant digits, no
//!   trailing zeros, exponent form outside 1e-4..1e6; NaN, "not applicable",
//!   as a dash). It lives in `smact_plot` so that the reproduction's report,
//!   which does not depend on this crate, prints numbers the same way.
//! - [`quote`]: a value quoted back in an error message, exactly as given
//!   (plain for ordinary magnitudes, exponent form for huge or tiny ones).
//! - [`snap`]: solver noise within a stated tolerance of zero becomes 0.

pub use smact_plot::number;

/// A number as the user would read it back in an error (the one formatter,
/// `smact_fiber::range::show`): plain for ordinary
/// magnitudes, in exponent form for huge or tiny ones (1e308 rather than its
/// 309 digits).
///
/// ```
/// use smact_app::format::quote;
/// assert_eq!(quote(0.25), "0.25");
/// assert_eq!(quote(1e308), "1e308");
/// ```
pub fn quote(value: f64) -> String {
    smact::fiber::range::show(value)
}

/// `v`, or 0 when it lies within `tol` of zero (a solver's tolerance).
///
/// ```
/// assert_eq!(smact_app::format::snap(-1.53e-14, 1e-9), 0.0);
/// assert_eq!(smact_app::format::snap(0.2, 1e-9), 0.2);
/// ```
pub fn snap(v: f64, tol: f64) -> f64 {
    if v.abs() <= tol { 0.0 } else { v }
}

/// Relative size, against the largest magnitude of its column, below which a
/// table entry is solver noise and prints as 0. The solvers behind the tables
/// converge to 1e-10 relative or better (actuator `root`, sim `root`), so
/// anything below 1e-9 of the column's scale carries no information; it is
/// also three orders below the six digits printed.
pub const COLUMN_NOISE: f64 = 1e-9;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_keep_six_significant_digits() {
        assert_eq!(number(4179.6543), "4179.65");
        assert_eq!(number(0.65652), "0.65652");
        assert_eq!(number(-12.5), "-12.5");
        assert_eq!(number(1.5e-7), "1.5e-7");
        assert_eq!(number(1.234567e9), "1.23457e9");
        assert_eq!(number(1e6), "1e6");
        assert_eq!(number(999999.4), "999999");
    }

    #[test]
    fn numbers_parse_back_to_six_digits() {
        // Every printed number reads back within half a unit of the sixth digit.
        for &v in &[1.0 / 3.0, 2.0e-5, 7.77777e7, -0.000123456, 123456.7] {
            let back: f64 = number(v).parse().unwrap();
            assert!(((back - v) / v).abs() <= 5e-6, "{v} -> {}", number(v));
        }
    }

    #[test]
    fn non_finite_never_prints_nan() {
        assert_eq!(number(f64::NAN), "-");
        assert_eq!(number(f64::INFINITY), "inf");
    }
}
