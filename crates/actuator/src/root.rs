//! Scalar root finding and maximisation for the force-stroke inversions
//! (Eq. 4.9 in exact form) and the design solvers (Section 4.3, where the
//! thesis used Newton and bisection).
//!
//! Brent's method (inverse quadratic interpolation safeguarded by bisection)
//! and golden-section search, written out here rather than taken from argmin:
//! these run inside loops that must stay allocation-free and take well under
//! a microsecond, and argmin's executor (state objects, boxed observers,
//! checkpointing hooks) costs more than the function evaluations themselves
//! (see docs/PERFORMANCE.md).

/// Root of `f` in `[a, b]` by Brent's method, given `f(a)` and `f(b)` of
/// opposite signs (or one of them zero). Stops when the bracket is narrower
/// than `tol` (absolute) or after 100 iterations.
///
/// ```
/// # use smact_actuator::root::brent;
/// let r = brent(|x| x * x - 2.0, 0.0, 2.0, -2.0, 2.0, 1e-14);
/// assert!((r - 2f64.sqrt()).abs() < 1e-13);
/// ```
#[inline]
pub fn brent(f: impl Fn(f64) -> f64, a: f64, b: f64, fa: f64, fb: f64, tol: f64) -> f64 {
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    if fa == 0.0 {
        return a;
    }
    if fb == 0.0 {
        return b;
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..100 {
        if (fb > 0.0) == (fc > 0.0) {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol1 || fb == 0.0 {
            return b;
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                let qa = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * xm * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            let min1 = 3.0 * xm * q - (tol1 * q).abs();
            let min2 = (e * q).abs();
            if 2.0 * p < min1.min(min2) {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        fb = f(b);
    }
    b
}

/// Maximum of a unimodal `f` on `[a, b]` by golden-section search, to an
/// absolute width `tol`; returns `(x, f(x))`.
///
/// ```
/// # use smact_actuator::root::golden_max;
/// let (x, fx) = golden_max(|x| -(x - 1.5) * (x - 1.5), 0.0, 4.0, 1e-10);
/// assert!((x - 1.5).abs() < 1e-8 && fx <= 0.0);
/// ```
pub fn golden_max(f: impl Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> (f64, f64) {
    const R: f64 = 0.618_033_988_749_894_8; // (sqrt 5 - 1)/2
    let (mut a, mut b) = (a, b);
    let mut x1 = b - R * (b - a);
    let mut x2 = a + R * (b - a);
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..200 {
        if (b - a).abs() <= tol {
            break;
        }
        if f1 < f2 {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + R * (b - a);
            f2 = f(x2);
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - R * (b - a);
            f1 = f(x1);
        }
    }
    if f1 > f2 { (x1, f1) } else { (x2, f2) }
}

/// Spacing of the scan grid of [`all_roots`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spacing {
    /// Evenly spaced values.
    Linear,
    /// Evenly spaced logarithms (for positive ranges spanning decades).
    Log,
}

/// Where a scan found the largest value of the function.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peak {
    /// Argument of the largest value found.
    pub x: f64,
    /// The largest value found.
    pub value: f64,
}

/// The `i`-th of `n` grid points on `[lo, hi]`.
#[inline]
fn grid(lo: f64, hi: f64, n: usize, i: usize, spacing: Spacing) -> f64 {
    let t = i as f64 / (n - 1) as f64;
    match spacing {
        Spacing::Linear => lo + (hi - lo) * t,
        Spacing::Log => (lo.ln() + (hi.ln() - lo.ln()) * t).exp(),
    }
}

/// Every root of `g` on `[lo, hi]`: scans `n` grid points, refines each sign
/// change with Brent, and refines every interior local maximum and minimum
/// of the grid with golden-section search, so that a hump (or dip) that
/// crosses zero between two grid points still yields its two roots. Roots
/// are pushed to `roots` in increasing order; returns the largest value of
/// `g` found (refined at interior peaks). `tol` is relative to the root.
///
/// Two roots closer together than one grid step, on a flank of `g` that is
/// not a local extremum of the grid, can still be missed; the solvers use
/// grids fine enough for their smooth functions (docs/MODEL-actuator.md).
///
/// ```
/// # use smact_actuator::root::{all_roots, Spacing};
/// // A hump that peaks at 1 between grid points: both roots are found.
/// let g = |x: f64| 1.0 - 400.0 * (x - 0.505).powi(2) - 0.5;
/// let mut roots = Vec::new();
/// let peak = all_roots(g, 0.0, 1.0, 11, Spacing::Linear, 1e-12, &mut roots);
/// assert_eq!(roots.len(), 2);
/// assert!((peak.x - 0.505).abs() < 1e-6);
/// ```
pub fn all_roots(
    g: impl Fn(f64) -> f64,
    lo: f64,
    hi: f64,
    n: usize,
    spacing: Spacing,
    tol: f64,
    roots: &mut Vec<f64>,
) -> Peak {
    let n = n.max(3);
    let abs_tol = |x: f64| tol * x.abs().max(f64::MIN_POSITIVE) + f64::MIN_POSITIVE;
    let mut peak = Peak {
        x: lo,
        value: f64::NEG_INFINITY,
    };
    let (mut x0, mut g0) = (lo, g(lo));
    let (mut xm, mut gm) = (f64::NAN, f64::NAN); // the point before x0
    if g0 == 0.0 {
        roots.push(lo);
    }
    if g0 > peak.value {
        peak = Peak { x: lo, value: g0 };
    }
    for i in 1..n {
        let x1 = grid(lo, hi, n, i, spacing);
        let g1 = g(x1);
        if g1 > peak.value {
            peak = Peak { x: x1, value: g1 };
        }
        // An interior extremum at x0: refine it, and if it crosses zero
        // where the grid does not, the two roots around it.
        if xm.is_finite() && g0.is_finite() {
            let is_max = g0 >= gm && g0 >= g1;
            let is_min = g0 <= gm && g0 <= g1;
            if (is_max && g0 < 0.0) || (is_min && g0 > 0.0) {
                let sign = if is_max { 1.0 } else { -1.0 };
                let (xe, ge) = golden_max(|x| sign * g(x), xm, x1, abs_tol(x0) * 16.0);
                let ge = sign * ge;
                if is_max && ge > peak.value {
                    peak = Peak { x: xe, value: ge };
                }
                if ge.signum() != g0.signum() && ge != 0.0 {
                    // Both roots lie inside [xm, x1]; keep order with the
                    // sign-change root of [xm, x0] already found (none: g
                    // had one sign there) and the one of [x0, x1] (none).
                    roots.push(brent(&g, xm, xe, gm, ge, abs_tol(xe)));
                    roots.push(brent(&g, xe, x1, ge, g1, abs_tol(xe)));
                } else if ge == 0.0 {
                    roots.push(xe);
                }
            } else if is_max && g0 >= 0.0 {
                let (xe, ge) = golden_max(&g, xm, x1, abs_tol(x0) * 16.0);
                if ge > peak.value {
                    peak = Peak { x: xe, value: ge };
                }
            }
        }
        if g0 != 0.0 && g1 != 0.0 && (g0 > 0.0) != (g1 > 0.0) && g0.is_finite() && g1.is_finite() {
            roots.push(brent(&g, x0, x1, g0, g1, abs_tol(x1)));
        } else if g1 == 0.0 {
            roots.push(x1);
        }
        (xm, gm) = (x0, g0);
        (x0, g0) = (x1, g1);
    }
    roots.sort_by(|a, b| a.total_cmp(b));
    roots.dedup_by(|a, b| (*a - *b).abs() <= 4.0 * abs_tol(*b));
    peak
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brent_finds_cubic_root_to_tolerance() {
        // x^3 - x - 2 has its only real root at 1.5213797068045676 (Cardano).
        let f = |x: f64| x * x * x - x - 2.0;
        let r = brent(f, 1.0, 2.0, f(1.0), f(2.0), 1e-15);
        assert!((r - 1.521_379_706_804_567_6).abs() < 1e-14);
    }

    #[test]
    fn all_roots_of_a_sine_on_a_log_grid() {
        // sin(x) on [0.5, 20] has roots at pi, 2pi, ..., 6pi (6 roots).
        let mut roots = Vec::new();
        all_roots(f64::sin, 0.5, 20.0, 64, Spacing::Log, 1e-13, &mut roots);
        assert_eq!(roots.len(), 6, "{roots:?}");
        for (k, r) in roots.iter().enumerate() {
            let want = (k + 1) as f64 * std::f64::consts::PI;
            assert!((r - want).abs() < 1e-10, "{r} vs {want}");
        }
    }

    #[test]
    fn no_roots_reports_the_peak() {
        let mut roots = Vec::new();
        let p = all_roots(
            |x| -(x - 2.0).powi(2) - 1.0,
            0.0,
            5.0,
            7,
            Spacing::Linear,
            1e-12,
            &mut roots,
        );
        assert!(roots.is_empty());
        // Peak -1 at x = 2 (between grid points 1.67 and 2.5): refined.
        assert!((p.x - 2.0).abs() < 1e-6 && (p.value + 1.0).abs() < 1e-10);
    }
}
