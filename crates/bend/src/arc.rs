//! One backbone segment bent into a circular arc of constant curvature
//! (thesis Eq. 5.1-5.5), written so that `theta -> 0` is a smooth limit.
//!
//! The backbone is inextensible: a segment of length `d` bent by `theta`
//! becomes an arc of radius `R = d/theta` (Eq. 5.2). Its far end moves, in
//! the bending plane, by
//! - `lateral = R (1 - cos theta) = d (1 - cos theta)/theta` (Eq. 5.4), toward
//!   the centre of curvature, and
//! - `axial = R sin theta = d sin(theta)/theta` (Eq. 5.5), along the
//!   segment's starting direction.
//!
//! Neither is evaluated as a quotient: with `sinc(x) = sin(x)/x`,
//! `(1 - cos t)/t = sin(t/2) * sinc(t/2)` and `sin(t)/t = sinc(t)`, and
//! `sinc` uses its Taylor series near 0, so `theta = 0` gives the straight
//! segment exactly.
//!
//! Their rates in `theta` (for the statics' length derivatives), exact and
//! likewise free of quotients that cancel near 0:
//! - `d/dt [(1 - cos t)/t] = sinc(t) - sinc(t/2)^2 / 2` (from
//!   `sin t / t - (1 - cos t)/t^2` and `(1 - cos t)/t^2 = sinc(t/2)^2 / 2`);
//! - `d/dt [sin(t)/t] = (cos t - sinc t)/t`, [`sinc_rate`], by its Taylor
//!   series for small `t`, where the difference would cancel.

/// Below this `|x|` [`sinc`] uses `1 - x^2/6`; the next term, `x^4/120`, is
/// then under `1e-18`, below `f64` resolution of 1.
const SINC_SERIES_BELOW: f64 = 1e-4;

/// `sin(x)/x`, with `sinc(0) = 1`, accurate to round-off for every `x`.
///
/// ```
/// use smact_bend::arc::sinc;
/// assert_eq!(sinc(0.0), 1.0);
/// assert!((sinc(std::f64::consts::PI / 2.0) - 2.0 / std::f64::consts::PI).abs() < 1e-15);
/// ```
pub fn sinc(x: f64) -> f64 {
    if x.abs() < SINC_SERIES_BELOW {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// Below this `|x|` [`sinc_rate`] uses its Taylor series through `x^13`:
/// the first term left out, `16 x^15 / 17!`, is under `1.5e-18` there,
/// against `|sinc'(x)| >= 0.16`, so it is below `f64` resolution. Above,
/// the direct `(cos x - sinc x)/x` loses `~2 eps / (x^2/3) < 6e-15`
/// relative to cancellation.
const SINC_RATE_SERIES_BELOW: f64 = 0.5;

/// `d/dx sinc(x) = (cos x - sin(x)/x) / x`, with `sinc'(0) = 0`, accurate to
/// ~5e-16 absolute for every `x` (round-off of `cos x - sinc x`, at most
/// ~2.2e-16, over `x >= 0.5`; the series to its own round-off).
///
/// ```
/// use smact_bend::arc::sinc_rate;
/// assert_eq!(sinc_rate(0.0), 0.0);
/// let x = 1.0f64;
/// assert!((sinc_rate(x) - (x.cos() - x.sin())).abs() < 1e-15);
/// // Near 0: -x/3 to first order (the next term, x^3/30, is 3e-11 here).
/// assert!((sinc_rate(1e-3) + 1e-3 / 3.0).abs() < 1e-10);
/// ```
pub fn sinc_rate(x: f64) -> f64 {
    if x.abs() < SINC_RATE_SERIES_BELOW {
        // sum_{n>=1} (-1)^n 2n x^(2n-1) / (2n+1)!, n = 1..7, Horner in x^2.
        let y = x * x;
        x * (-1.0 / 3.0
            + y * (1.0 / 30.0
                + y * (-1.0 / 840.0
                    + y * (1.0 / 45_360.0
                        + y * (-1.0 / 3_991_680.0
                            + y * (1.0 / 518_918_400.0 + y * (-1.0 / 93_405_312_000.0)))))))
    } else {
        (x.cos() - sinc(x)) / x
    }
}

/// Offsets of the far end of a segment of length `d_mm` bent by `theta_rad`:
/// `(lateral, axial)` in mm, Eq. 5.4 and 5.5.
///
/// ```
/// use smact_bend::arc::end_offsets;
/// // A quarter circle of length d: radius R = 2d/pi, end at (R, R).
/// let d = 3.0;
/// let (x, y) = end_offsets(d, std::f64::consts::FRAC_PI_2);
/// let r = 2.0 * d / std::f64::consts::PI;
/// assert!((x - r).abs() < 1e-14 && (y - r).abs() < 1e-14);
/// ```
pub fn end_offsets(d_mm: f64, theta_rad: f64) -> (f64, f64) {
    let half = 0.5 * theta_rad;
    (d_mm * half.sin() * sinc(half), d_mm * sinc(theta_rad))
}

/// Rates of [`end_offsets`] in the bend angle: `(d lateral / d theta,
/// d axial / d theta)` in mm per rad, for a segment of length `d_mm` bent by
/// `theta_rad` (see the module doc for the forms).
///
/// ```
/// use smact_bend::arc::{end_offset_rates, end_offsets};
/// // Straight: the end moves sideways at d/2 per rad, not axially.
/// assert_eq!(end_offset_rates(3.0, 0.0), (1.5, 0.0));
/// // Against a central difference: truncation ~h^2 d / 6 ~ 5e-13, rounding
/// // of the offsets (~1 mm) ~1e-16 mm / h ~ 1e-10 mm/rad.
/// let (d, t, h) = (3.0, 0.7, 1e-6);
/// let ((l1, a1), (l0, a0)) = (end_offsets(d, t + h), end_offsets(d, t - h));
/// let (dl, da) = end_offset_rates(d, t);
/// assert!((dl - (l1 - l0) / (2.0 * h)).abs() < 1e-9);
/// assert!((da - (a1 - a0) / (2.0 * h)).abs() < 1e-9);
/// ```
pub fn end_offset_rates(d_mm: f64, theta_rad: f64) -> (f64, f64) {
    let s_half = sinc(0.5 * theta_rad);
    (
        d_mm * (sinc(theta_rad) - 0.5 * s_half * s_half),
        d_mm * sinc_rate(theta_rad),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `sinc_rate` on both branches against a central difference of `sinc`
    /// (step 1e-4: truncation `h^2 |sinc'''| / 6 < 1e-8 * 0.2 / 6 ~ 3e-10`,
    /// rounding `1.1e-16 / 1e-4 ~ 1e-12`), so 1e-9; and the two branches
    /// agree across the switch at 0.5 (direct form good to ~6e-15 relative
    /// there, series to round-off).
    #[test]
    fn sinc_rate_matches_the_difference_of_sinc() {
        let h = 1e-4;
        for x in [1e-3, 0.05, 0.2, 0.35, 0.49, 0.5, 0.51, 0.8, 1.5, 3.0, 6.0] {
            for x in [x, -x] {
                let fd = (sinc(x + h) - sinc(x - h)) / (2.0 * h);
                assert!(
                    (sinc_rate(x) - fd).abs() < 1e-9,
                    "x {x}: {} vs {fd}",
                    sinc_rate(x)
                );
            }
        }
        let below = sinc_rate(SINC_RATE_SERIES_BELOW * (1.0 - f64::EPSILON));
        let direct = (0.5f64.cos() - sinc(0.5)) / 0.5;
        assert!(
            (below - direct).abs() < 1e-14 * direct.abs(),
            "{below} vs {direct}"
        );
    }
}
