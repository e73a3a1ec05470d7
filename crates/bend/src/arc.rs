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
