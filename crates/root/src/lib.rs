//! One-dimensional root finding and maximisation, shared by every physics
//! crate of smact (fiber, actuator, sim, bend): no physics here, and no
//! dependency, so every crate can use it without cycles.
//!
//! * [`illinois`]: regula falsi with the Illinois weight halving inside a
//!   bracket, bisection as its fallback (the simulator's equilibria).
//! * [`brent`]: Brent's method, inverse quadratic interpolation safeguarded
//!   by bisection (the actuator's force-stroke inversions and design solves).
//! * [`rtsafe`]: Newton's method safeguarded by a bracket and by bisection
//!   whenever a Newton step would not halve the previous one (Numerical
//!   Recipes' `rtsafe`; the fiber's stress-induced-Martensite solve), and
//!   [`rtsafe_from`], the same from a first point already evaluated.
//! * [`bisect_by`]: bisection on a predicate (the bending actuator's angle
//!   solves and strain limits).
//! * [`golden_max`] and [`all_roots`]: golden-section maximisation and a
//!   grid scan that finds every root and the peak of a function.
//! * [`brent_max`] and [`all_roots_bounded`]: Brent's parabolic
//!   maximisation, and the same grid searched by branch and bound where the
//!   caller can bound the function over a range (the actuator's length
//!   design).
//!
//! Every solver returns what it found with its cost ([`Root`]: argument,
//! value, evaluations, whether the tolerance was met), takes the function
//! as a closure, and allocates nothing (except [`all_roots`]'s list of
//! roots, the caller's). The algorithms were moved here unchanged from the
//! crates that wrote them, so their results are bit-identical to before
//! (the two added later are new algorithms, used where documented).

/// A point of a function: argument and value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    /// Argument.
    pub x: f64,
    /// Value of the function at `x`.
    pub f: f64,
}

/// What a root finder found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Root {
    /// The root (the best point found, when not converged).
    pub x: f64,
    /// The function's value at `x` (`NaN` where the solver does not
    /// evaluate its returned point, e.g. Brent's returned bracket end
    /// before any evaluation, or a predicate bisection).
    pub f: f64,
    /// Function evaluations used.
    pub evals: u32,
    /// Whether the tolerance was met (rather than the iteration limit).
    pub converged: bool,
}

/// Root of `f` in the bracket `[lo, hi]` (`lo.f <= 0 <= hi.f`, `lo.x <=
/// hi.x`) by the Illinois variant of regula falsi, to `|f| <= f_tol` or a
/// bracket narrower than `x_tol`, in at most `max_evals` evaluations. The
/// function may fail; its error is passed on. When it stops on the bracket
/// width, the end with the smaller `|f|` is returned.
///
/// ```
/// use smact_root::{illinois, Point};
/// let f = |x: f64| x * x * x - 2.0;
/// let lo = Point { x: 0.0, f: f(0.0) };
/// let hi = Point { x: 2.0, f: f(2.0) };
/// let r = illinois(|x| Ok::<_, ()>(f(x)), lo, hi, 1e-13, 1e-15, 200).unwrap();
/// assert!(r.converged && (r.x - 2f64.cbrt()).abs() < 1e-12);
/// ```
pub fn illinois<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    mut lo: Point,
    mut hi: Point,
    f_tol: f64,
    x_tol: f64,
    max_evals: u32,
) -> Result<Root, E> {
    debug_assert!(lo.f <= 0.0 && hi.f >= 0.0 && lo.x <= hi.x);
    let mut side = 0i8;
    let mut evals = 0;
    let best_of = |lo: Point, hi: Point| if lo.f.abs() <= hi.f.abs() { lo } else { hi };
    let root = |p: Point, evals: u32, converged: bool| Root {
        x: p.x,
        f: p.f,
        evals,
        converged,
    };
    while evals < max_evals {
        if hi.x - lo.x <= x_tol {
            return Ok(root(best_of(lo, hi), evals, true));
        }
        let mut x = (lo.x * hi.f - hi.x * lo.f) / (hi.f - lo.f);
        // Regula falsi stalls at an end when one side is much steeper: after
        // a few one-sided moves the weight halving breaks that; bisection
        // catches the rest (and any non-finite interpolation).
        if !(x > lo.x && x < hi.x) {
            x = 0.5 * (lo.x + hi.x);
        }
        let fx = f(x)?;
        evals += 1;
        if fx.abs() <= f_tol {
            return Ok(root(Point { x, f: fx }, evals, true));
        }
        if fx < 0.0 {
            lo = Point { x, f: fx };
            if side == -1 {
                hi.f *= 0.5;
            }
            side = -1;
        } else {
            hi = Point { x, f: fx };
            if side == 1 {
                lo.f *= 0.5;
            }
            side = 1;
        }
    }
    Ok(root(best_of(lo, hi), evals, hi.x - lo.x <= x_tol))
}

/// Root of `f` in `[a, b]` by Brent's method, given `f(a)` and `f(b)` of
/// opposite signs (or one of them zero). Stops when the bracket is narrower
/// than `tol` (absolute) or after 100 iterations (then not converged).
///
/// ```
/// let r = smact_root::brent(|x| x * x - 2.0, 0.0, 2.0, -2.0, 2.0, 1e-14);
/// assert!(r.converged && (r.x - 2f64.sqrt()).abs() < 1e-13);
/// ```
#[inline]
pub fn brent(f: impl Fn(f64) -> f64, a: f64, b: f64, fa: f64, fb: f64, tol: f64) -> Root {
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    let done = |x: f64, fx: f64, evals: u32, converged: bool| Root {
        x,
        f: fx,
        evals,
        converged,
    };
    if fa == 0.0 {
        return done(a, fa, 0, true);
    }
    if fb == 0.0 {
        return done(b, fb, 0, true);
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for evals in 0..100 {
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
            return done(b, fb, evals, true);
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
    done(b, fb, 100, false)
}

/// Root of an increasing `f` in `[lo, hi]` by Newton's method from `x0`
/// (clamped into the bracket), safeguarded: a Newton step is taken only if
/// it stays inside the bracket and is shorter than half the previous step,
/// otherwise the bracket is bisected (without this, Newton on a steep
/// sigmoid can jump between the two ends without shrinking the bracket).
/// `slope(x)` is asked only right after `f(x)` and only when a step is to
/// be taken (so it may reuse what `f` computed at `x`). Stops at
/// `|f| <= tol` or a bracket narrower than `tol`, or after `max_iter`
/// evaluations (then the last point is returned, not evaluated: `f` NaN).
///
/// ```
/// // x^3 + x - 3 is increasing; its root is 1.2134116627622296.
/// let r = smact_root::rtsafe(|x| x * x * x + x - 3.0, |x| 3.0 * x * x + 1.0, 0.0, 2.0, 0.0, 1e-14, 100);
/// assert!(r.converged && (r.x - 1.213_411_662_762_229_6).abs() < 1e-13);
/// ```
#[inline]
pub fn rtsafe(
    mut f: impl FnMut(f64) -> f64,
    slope: impl FnMut(f64) -> f64,
    lo: f64,
    hi: f64,
    x0: f64,
    tol: f64,
    max_iter: u32,
) -> Root {
    // max/min, not clamp: a non-finite bracket must give a NaN the caller
    // refuses, never a panic.
    let x = x0.max(lo).min(hi);
    if max_iter == 0 {
        return Root {
            x,
            f: f64::NAN,
            evals: 0,
            converged: false,
        };
    }
    let first = Point { x, f: f(x) };
    rtsafe_from(f, slope, lo, hi, first, tol, max_iter)
}

/// [`rtsafe`] from a first point the caller has already evaluated
/// (`first.f = f(first.x)`, counted as the first of the `max_iter`
/// evaluations; `first.x` in the bracket): for a caller whose own test at
/// its starting point computed `f` there (the fiber's stress solve, whose
/// held-fraction test is the residual at its Newton start). `slope` is
/// first asked at `first.x` without a call of `f` before it, so a slope
/// that reuses `f`'s work must be primed with `first`'s. The same points
/// and result as `rtsafe` from `first.x` (which is how `rtsafe` runs).
///
/// ```
/// let f = |x: f64| x * x * x + x - 3.0;
/// let first = smact_root::Point { x: 0.5, f: f(0.5) };
/// let r = smact_root::rtsafe_from(f, |x| 3.0 * x * x + 1.0, 0.0, 2.0, first, 1e-14, 100);
/// let same = smact_root::rtsafe(f, |x| 3.0 * x * x + 1.0, 0.0, 2.0, 0.5, 1e-14, 100);
/// assert_eq!(r, same);
/// assert!(r.converged && (r.x - 1.213_411_662_762_229_6).abs() < 1e-13);
/// ```
#[inline]
pub fn rtsafe_from(
    mut f: impl FnMut(f64) -> f64,
    mut slope: impl FnMut(f64) -> f64,
    lo: f64,
    hi: f64,
    first: Point,
    tol: f64,
    max_iter: u32,
) -> Root {
    let (mut lo, mut hi) = (lo, hi);
    let Point { mut x, f: mut h } = first;
    let mut dx_old = hi - lo;
    let mut evals = 1;
    loop {
        if h.abs() <= tol || hi - lo <= tol {
            return Root {
                x,
                f: h,
                evals,
                converged: true,
            };
        }
        if h > 0.0 {
            hi = x;
        } else {
            lo = x;
        }
        let newton = x - h / slope(x);
        if newton > lo && newton < hi && (newton - x).abs() < 0.5 * dx_old {
            dx_old = (newton - x).abs();
            x = newton;
        } else {
            dx_old = 0.5 * (hi - lo);
            x = 0.5 * (lo + hi);
        }
        if evals >= max_iter {
            return Root {
                x,
                f: f64::NAN,
                evals: max_iter,
                converged: false,
            };
        }
        h = f(x);
        evals += 1;
    }
}

/// A bracket left by [`bisect_by`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bracket {
    /// The end where the predicate is false.
    pub lo: f64,
    /// The end where the predicate is true.
    pub hi: f64,
    /// Evaluations of the predicate.
    pub evals: u32,
}

impl Bracket {
    /// Midpoint of the bracket.
    pub fn mid(&self) -> f64 {
        0.5 * (self.lo + self.hi)
    }
}

/// Bisection on a predicate that is false at `lo` and true at `hi`: halves
/// `[lo, hi]` until it is at most `x_tol` wide, keeping the predicate false
/// at `lo` and true at `hi`. The predicate may fail; its error is passed on.
///
/// ```
/// let b = smact_root::bisect_by(|x| Ok::<_, ()>(x * x >= 2.0), 0.0, 2.0, 1e-12).unwrap();
/// assert!((b.mid() - 2f64.sqrt()).abs() < 1e-12);
/// ```
pub fn bisect_by<E>(
    mut is_hi: impl FnMut(f64) -> Result<bool, E>,
    lo: f64,
    hi: f64,
    x_tol: f64,
) -> Result<Bracket, E> {
    let (mut lo, mut hi) = (lo, hi);
    let mut evals = 0;
    while hi - lo > x_tol {
        let mid = 0.5 * (lo + hi);
        evals += 1;
        if is_hi(mid)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(Bracket { lo, hi, evals })
}

/// Maximum of a unimodal `f` on `[a, b]` by golden-section search, to an
/// absolute width `tol`; returns `(x, f(x))`.
///
/// ```
/// let (x, fx) = smact_root::golden_max(|x| -(x - 1.5) * (x - 1.5), 0.0, 4.0, 1e-10);
/// assert!((x - 1.5).abs() < 1e-8 && fx <= 0.0);
/// ```
pub fn golden_max(f: impl Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> (f64, f64) {
    match try_golden_max(|x| Ok::<f64, std::convert::Infallible>(f(x)), a, b, tol) {
        Ok(best) => best,
        Err(never) => match never {},
    }
}

/// [`golden_max`] of a function that may fail (a physics evaluation): the
/// first error stops the search and is returned.
///
/// ```
/// let r = smact_root::try_golden_max(|x| if x < 3.0 { Ok(-(x - 1.5).powi(2)) } else { Err("too far") }, 0.0, 2.9, 1e-10);
/// assert!((r.unwrap().0 - 1.5).abs() < 1e-8);
/// assert_eq!(smact_root::try_golden_max(|_| Err::<f64, _>("no"), 0.0, 1.0, 1e-3), Err("no"));
/// ```
pub fn try_golden_max<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    a: f64,
    b: f64,
    tol: f64,
) -> Result<(f64, f64), E> {
    const R: f64 = 0.618_033_988_749_894_8; // (sqrt 5 - 1)/2
    let (mut a, mut b) = (a, b);
    let mut x1 = b - R * (b - a);
    let mut x2 = a + R * (b - a);
    let (mut f1, mut f2) = (f(x1)?, f(x2)?);
    for _ in 0..200 {
        if (b - a).abs() <= tol {
            break;
        }
        if f1 < f2 {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + R * (b - a);
            f2 = f(x2)?;
        } else {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - R * (b - a);
            f1 = f(x1)?;
        }
    }
    Ok(if f1 > f2 { (x1, f1) } else { (x2, f2) })
}

/// Maximum of `f` on `[a, b]` by Brent's method (parabolic interpolation
/// safeguarded by golden section; Brent 1973, `localmin`), to an absolute
/// width `tol` plus `sqrt(EPSILON)` relative (below it the rounding of `f`,
/// not its shape, decides where its maximum is); returns `(x, f(x))`. A
/// smooth maximum takes about a dozen evaluations where [`golden_max`]
/// takes ~45 to the same width.
///
/// ```
/// let (x, fx) = smact_root::brent_max(|x| -(x - 1.5) * (x - 1.5) + 2.0, 0.0, 4.0, 1e-10);
/// assert!((x - 1.5).abs() < 1e-7 && (fx - 2.0).abs() < 1e-14);
/// ```
pub fn brent_max(f: impl Fn(f64) -> f64, a: f64, b: f64, tol: f64) -> (f64, f64) {
    const CGOLD: f64 = 0.381_966_011_250_105_1; // (3 - sqrt 5)/2
    let (mut a, mut b) = (a.min(b), a.max(b));
    let mut x = a + CGOLD * (b - a);
    let (mut w, mut v) = (x, x);
    // Minimise -f.
    let mut fx = -f(x);
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for _ in 0..200 {
        let xm = 0.5 * (a + b);
        let tol1 = f64::EPSILON.sqrt() * x.abs() + 0.5 * tol;
        let tol2 = 2.0 * tol1;
        if (x - xm).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            let e_prev = e;
            e = d;
            if p.abs() < (0.5 * q * e_prev).abs() && p > q * (a - x) && p < q * (b - x) {
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = tol1.copysign(xm - x);
                }
                golden = false;
            }
        }
        if golden {
            e = if x >= xm { a - x } else { b - x };
            d = CGOLD * e;
        }
        let u = if d.abs() >= tol1 {
            x + d
        } else {
            x + tol1.copysign(d)
        };
        let fu = -f(u);
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, fv) = (w, fw);
            (w, fw) = (x, fx);
            (x, fx) = (u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv) = (w, fw);
                (w, fw) = (u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    (x, -fx)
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
/// # use smact_root::{all_roots, Spacing};
/// // A hump that peaks at 0.5 between the grid points 0.5 and 0.6, where g
/// // is -0.5: no sign change on the grid, both roots found from the peak.
/// let g = |x: f64| 1.0 - 400.0 * (x - 0.55).powi(2) - 0.5;
/// let mut roots = Vec::new();
/// let peak = all_roots(g, 0.0, 1.0, 11, Spacing::Linear, 1e-12, &mut roots);
/// assert_eq!(roots.len(), 2);
/// assert!((peak.x - 0.55).abs() < 1e-6);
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
    let abs_tol = |x: f64| abs_tol(tol, x);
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
                    roots.push(brent(&g, xm, xe, gm, ge, abs_tol(xe)).x);
                    roots.push(brent(&g, xe, x1, ge, g1, abs_tol(xe)).x);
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
            roots.push(brent(&g, x0, x1, g0, g1, abs_tol(x1)).x);
        } else if g1 == 0.0 {
            roots.push(x1);
        }
        (xm, gm) = (x0, g0);
        (x0, g0) = (x1, g1);
    }
    sort_roots(roots, tol);
    peak
}

/// Every root of `g` on `[lo, hi]` and its peak, as [`all_roots`] on the
/// same `n`-point grid, but evaluating only the grid points that a bound
/// cannot settle (branch and bound on the grid's index ranges).
///
/// `eval(x)` returns `g(x)` and whatever the caller's bound needs of `x`;
/// `bound(a, ta, b, tb)` returns `(lower, upper)` with
/// `lower <= g(x) <= upper` for every `x` in `[a, b]` (exact arithmetic;
/// `slack` absorbs the rounding: a range counts as root-free when
/// `upper < -slack` or `lower > slack`). A bound of
/// `(-inf, inf)` makes this the plain grid scan.
///
/// An index range `[i, j]` is split at its middle grid point unless the
/// bound shows it root-free and unable to hold a grid value above the best
/// one found so far. A single grid cell with a sign change is solved by
/// Brent exactly as [`all_roots`] does (the same bracket, so the same
/// root); a cell without one that the bound cannot clear is bisected (up
/// to 12 times) for a hump or dip crossing zero, whose two roots are then
/// solved in their own sub-cells. The largest grid value is refined
/// between its grid neighbours, as [`all_roots`] does, but by
/// [`brent_max`] (to `sqrt(EPSILON)` relative, within which the rounding of
/// `g` decides; [`all_roots`]'s golden section goes on to `16 tol` through
/// that noise). Hence the roots are those of [`all_roots`] wherever that finds
/// them by a sign change of the grid, and a hump that [`all_roots`] finds
/// at an interior grid extremum is found here too (its roots to `tol`,
/// from other brackets). Roots in increasing order, pushed to `roots`.
///
/// ```
/// # use smact_root::{all_roots_bounded, Spacing};
/// // g = 1 - x^2 / 2 is decreasing on [0.1, 10]: the bound from the ends
/// // of a range is exact, and the scan needs only a bisection's points.
/// let g = |x: f64| 1.0 - 0.5 * x * x;
/// let evals = std::cell::Cell::new(0);
/// let mut roots = Vec::new();
/// let peak = all_roots_bounded(
///     |x| { evals.set(evals.get() + 1); (g(x), ()) },
///     |a, _, b, _| (g(b), g(a)),
///     0.1, 10.0, 160, Spacing::Log, 1e-12, 1e-14, &mut roots,
/// );
/// assert_eq!(roots.len(), 1);
/// assert!((roots[0] - 2f64.sqrt()).abs() < 1e-11);
/// assert_eq!(peak.x, 0.1);
/// assert!(evals.get() < 40, "{}", evals.get());
/// ```
#[allow(clippy::too_many_arguments)]
pub fn all_roots_bounded<T: Copy>(
    eval: impl Fn(f64) -> (f64, T),
    bound: impl Fn(f64, &T, f64, &T) -> (f64, f64),
    lo: f64,
    hi: f64,
    n: usize,
    spacing: Spacing,
    tol: f64,
    slack: f64,
    roots: &mut Vec<f64>,
) -> Peak {
    let n = n.max(3);
    let g = |x: f64| eval(x).0;
    let mut s = BoundedScan {
        eval: &eval,
        bound: &bound,
        lo,
        hi,
        ln_lo: lo.ln(),
        ln_hi: hi.ln(),
        n,
        spacing,
        tol,
        slack,
        peak: Peak {
            x: lo,
            value: f64::NEG_INFINITY,
        },
        best_index: 0,
        best_grid: f64::NEG_INFINITY,
        roots,
        point_data: std::marker::PhantomData,
    };
    let (x_first, x_last) = (s.x(0), s.x(n - 1));
    let first = s.grid_point(0, x_first);
    let last = s.grid_point(n - 1, x_last);
    s.range(0, x_first, first, n - 1, x_last, last);
    // The largest grid value, refined between its neighbours (by Brent's
    // parabolic search where `all_roots` uses golden section: the same
    // maximum to sqrt(EPSILON) relative, in a quarter of the evaluations).
    let k = s.best_index;
    if k > 0 && k < n - 1 {
        let (xm, x1) = (s.x(k - 1), s.x(k + 1));
        let x0 = s.x(k);
        let (xe, ge) = brent_max(g, xm, x1, s.abs_tol(x0) * 16.0);
        if ge > s.peak.value {
            s.peak = Peak { x: xe, value: ge };
        }
    }
    let peak = s.peak;
    sort_roots(roots, tol);
    peak
}

/// The state of [`all_roots_bounded`]'s branch and bound.
struct BoundedScan<'a, T, E, B> {
    eval: &'a E,
    bound: &'a B,
    lo: f64,
    hi: f64,
    /// `lo.ln()` and `hi.ln()`, once.
    ln_lo: f64,
    ln_hi: f64,
    n: usize,
    spacing: Spacing,
    tol: f64,
    slack: f64,
    peak: Peak,
    best_index: usize,
    best_grid: f64,
    roots: &'a mut Vec<f64>,
    point_data: std::marker::PhantomData<T>,
}

/// Bisections of a grid cell searched for a hump crossing zero.
const CELL_DEPTH: u32 = 12;

impl<T: Copy, E: Fn(f64) -> (f64, T), B: Fn(f64, &T, f64, &T) -> (f64, f64)>
    BoundedScan<'_, T, E, B>
{
    /// Grid point `i`: the lower end itself, then [`all_roots`]'s grid.
    fn x(&self, i: usize) -> f64 {
        if i == 0 {
            return self.lo;
        }
        // `grid`'s arithmetic with its logarithms taken once: the same bits.
        let t = i as f64 / (self.n - 1) as f64;
        match self.spacing {
            Spacing::Linear => self.lo + (self.hi - self.lo) * t,
            Spacing::Log => (self.ln_lo + (self.ln_hi - self.ln_lo) * t).exp(),
        }
    }

    fn abs_tol(&self, x: f64) -> f64 {
        abs_tol(self.tol, x)
    }

    fn g(&self, x: f64) -> f64 {
        (self.eval)(x).0
    }

    /// Evaluates at `x`, keeping the peak (and a zero as a root).
    fn point(&mut self, x: f64) -> (f64, T) {
        let (v, t) = (self.eval)(x);
        if v > self.peak.value {
            self.peak = Peak { x, value: v };
        }
        if v == 0.0 {
            self.roots.push(x);
        }
        (v, t)
    }

    fn grid_point(&mut self, i: usize, x: f64) -> (f64, T) {
        let p = self.point(x);
        if p.0 > self.best_grid {
            self.best_grid = p.0;
            self.best_index = i;
        }
        p
    }

    /// Whether `[a, b]` holds no root by the bound.
    fn root_free(&self, a: f64, ta: &T, b: f64, tb: &T) -> (bool, f64) {
        let (lower, upper) = (self.bound)(a, ta, b, tb);
        (upper < -self.slack || lower > self.slack, upper)
    }

    fn range(&mut self, i: usize, xi: f64, pi: (f64, T), j: usize, xj: f64, pj: (f64, T)) {
        let (free, upper) = self.root_free(xi, &pi.1, xj, &pj.1);
        if free && upper <= self.best_grid {
            return;
        }
        if j == i + 1 {
            let (g0, g1) = (pi.0, pj.0);
            let usable = g0 != 0.0 && g1 != 0.0 && g0.is_finite() && g1.is_finite();
            if usable && (g0 > 0.0) != (g1 > 0.0) {
                let r = brent(|x| self.g(x), xi, xj, g0, g1, self.abs_tol(xj)).x;
                self.roots.push(r);
            } else if usable && !free {
                self.cell(xi, pi, xj, pj, CELL_DEPTH);
            }
            return;
        }
        let m = (i + j) / 2;
        let xm = self.x(m);
        let pm = self.grid_point(m, xm);
        self.range(i, xi, pi, m, xm, pm);
        self.range(m, xm, pm, j, xj, pj);
    }

    /// A cell whose ends have one sign but whose bound allows a crossing
    /// (the caller has asked `root_free`): bisect it for the crossing (a hump
    /// or dip between grid points).
    fn cell(&mut self, a: f64, pa: (f64, T), b: f64, pb: (f64, T), depth: u32) {
        if depth == 0 {
            // Unresolved by the bound: the extremum between, as `all_roots`.
            let sign = if pa.0 < 0.0 { 1.0 } else { -1.0 };
            let (xe, ge) = golden_max(|x| sign * self.g(x), a, b, self.abs_tol(a) * 16.0);
            let ge = sign * ge;
            if ge > self.peak.value {
                self.peak = Peak { x: xe, value: ge };
            }
            if ge == 0.0 {
                self.roots.push(xe);
            } else if ge.signum() != pa.0.signum() {
                let r1 = brent(|x| self.g(x), a, xe, pa.0, ge, self.abs_tol(xe)).x;
                let r2 = brent(|x| self.g(x), xe, b, ge, pb.0, self.abs_tol(xe)).x;
                self.roots.push(r1);
                self.roots.push(r2);
            }
            return;
        }
        let m = match self.spacing {
            Spacing::Linear => 0.5 * (a + b),
            Spacing::Log => (a * b).sqrt(),
        };
        let pm = self.point(m);
        if pm.0 == 0.0 {
            return;
        }
        for (x0, p0, x1, p1) in [(a, pa, m, pm), (m, pm, b, pb)] {
            if (p0.0 > 0.0) != (p1.0 > 0.0) {
                let r = brent(|x| self.g(x), x0, x1, p0.0, p1.0, self.abs_tol(x1)).x;
                self.roots.push(r);
            } else if !self.root_free(x0, &p0.1, x1, &p1.1).0 {
                self.cell(x0, p0, x1, p1, depth - 1);
            }
        }
    }
}

/// The absolute x tolerance of the grid scans at `x` for relative `tol`
/// (never zero, also at `x = 0`).
#[inline]
fn abs_tol(tol: f64, x: f64) -> f64 {
    tol * x.abs().max(f64::MIN_POSITIVE) + f64::MIN_POSITIVE
}

/// The grid scans' roots in order, those within four tolerances of the
/// next one merged (a root found from both of its cells).
fn sort_roots(roots: &mut Vec<f64>, tol: f64) {
    roots.sort_by(|a, b| a.total_cmp(b));
    roots.dedup_by(|a, b| (*a - *b).abs() <= 4.0 * abs_tol(tol, *b));
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solve(f: impl Fn(f64) -> f64, a: f64, b: f64) -> Root {
        let lo = Point { x: a, f: f(a) };
        let hi = Point { x: b, f: f(b) };
        illinois(|x| Ok::<_, ()>(f(x)), lo, hi, 1e-13, 1e-15, 200).unwrap()
    }

    #[test]
    fn illinois_finds_cube_root_of_two() {
        // x^3 - 2 = 0 has the root 2^(1/3) = 1.259921049894873.
        let s = solve(|x| x * x * x - 2.0, 0.0, 2.0);
        assert!(s.converged && (s.x - 2f64.cbrt()).abs() < 1e-12, "{s:?}");
        // Illinois converges superlinearly: far fewer than bisection's ~50 halvings.
        assert!(s.evals < 20, "{s:?}");
    }

    #[test]
    fn illinois_handles_a_kinked_monotone_function() {
        // Piecewise linear with a 1000:1 change of slope at x = 1, root at 1.5.
        let s = solve(
            |x| {
                if x < 1.0 {
                    0.001 * (x - 1.0) - 0.5
                } else {
                    x - 1.5
                }
            },
            -5.0,
            10.0,
        );
        assert!((s.x - 1.5).abs() < 1e-12, "{s:?}");
    }

    #[test]
    fn illinois_accepts_a_flat_zero_region() {
        let s = solve(
            |x: f64| if x.abs() < 1.0 { 0.0 } else { x - x.signum() },
            -3.0,
            5.0,
        );
        assert!(s.f == 0.0 && s.x.abs() <= 1.0);
    }

    #[test]
    fn rtsafe_survives_a_steep_sigmoid() {
        // h(x) = x + 50 tanh(20 (x - 1)) - 1 is increasing with its root at
        // x = 1 (h(1) = 0) and a slope of 1001 there, 1 far from it: plain
        // Newton from 0 overshoots to the far end; the safeguard bisects.
        let r = rtsafe(
            |x| x + 50.0 * (20.0 * (x - 1.0)).tanh() - 1.0,
            |x| 1.0 + 1000.0 * (1.0 - (20.0 * (x - 1.0)).tanh().powi(2)),
            -60.0,
            60.0,
            -60.0,
            1e-12,
            100,
        );
        assert!(r.converged && (r.x - 1.0).abs() < 1e-12, "{r:?}");
    }

    #[test]
    fn rtsafe_from_takes_the_given_first_point_and_never_evaluates_it_again() {
        // The steep sigmoid above (root x = 1): from a given first point the
        // solver follows the points `rtsafe` follows from it, with one call
        // of `f` fewer (the caller's), and counts that point as an
        // evaluation. The start 3 is right of the root, -7 left of it.
        let h = |x: f64| x + 50.0 * (20.0 * (x - 1.0)).tanh() - 1.0;
        let dh = |x: f64| 1.0 + 1000.0 * (1.0 - (20.0 * (x - 1.0)).tanh().powi(2));
        for x0 in [3.0, -7.0] {
            let mut calls = 0;
            let first = Point { x: x0, f: h(x0) };
            let from = rtsafe_from(
                |x| {
                    calls += 1;
                    h(x)
                },
                dh,
                -60.0,
                60.0,
                first,
                1e-12,
                100,
            );
            assert_eq!(from, rtsafe(h, dh, -60.0, 60.0, x0, 1e-12, 100));
            assert!(from.converged && (from.x - 1.0).abs() < 1e-12, "{from:?}");
            assert_eq!(calls, from.evals - 1);
        }
        // A first point that meets the tolerance is the root, with no call.
        let at_root = rtsafe_from(
            |_| panic!("not called"),
            dh,
            0.0,
            2.0,
            Point { x: 1.0, f: 0.0 },
            1e-12,
            100,
        );
        assert_eq!(
            (at_root.x, at_root.evals, at_root.converged),
            (1.0, 1, true)
        );
        // One evaluation allowed: the next point is returned unevaluated, as
        // `rtsafe` does when its limit is reached.
        let one = rtsafe_from(
            |_| panic!("not called"),
            dh,
            -60.0,
            60.0,
            Point { x: 3.0, f: h(3.0) },
            1e-12,
            1,
        );
        let same = rtsafe(h, dh, -60.0, 60.0, 3.0, 1e-12, 1);
        // (Root's f is NaN in both, and NaN != NaN: compare the rest.)
        assert_eq!(
            (one.x, one.evals, one.converged),
            (same.x, same.evals, same.converged)
        );
        assert!(!one.converged && one.f.is_nan() && same.f.is_nan() && one.evals == 1);
    }

    #[test]
    fn bisection_keeps_its_ends() {
        // The predicate x >= 1/3 (not a dyadic number): 2^-40 wide bracket.
        let b = bisect_by(|x| Ok::<_, ()>(x >= 1.0 / 3.0), 0.0, 1.0, 2f64.powi(-40)).unwrap();
        assert!(b.lo < 1.0 / 3.0 && b.hi >= 1.0 / 3.0 && b.hi - b.lo <= 2f64.powi(-40));
        assert_eq!(b.evals, 40);
    }

    #[test]
    fn brent_finds_cubic_root_to_tolerance() {
        // x^3 - x - 2 has its only real root at 1.5213797068045676 (Cardano).
        let f = |x: f64| x * x * x - x - 2.0;
        let r = brent(f, 1.0, 2.0, f(1.0), f(2.0), 1e-15).x;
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
    fn bounded_scan_without_a_bound_is_the_grid_scan() {
        // sin on [0.5, 20], log grid: the roots k pi, k = 1..6, from the
        // same cells as `all_roots`, so the same bits.
        let mut plain = Vec::new();
        all_roots(f64::sin, 0.5, 20.0, 64, Spacing::Log, 1e-13, &mut plain);
        let mut bounded = Vec::new();
        let inf = f64::INFINITY;
        all_roots_bounded(
            |x: f64| (x.sin(), ()),
            |_, _, _, _| (-inf, inf),
            0.5,
            20.0,
            64,
            Spacing::Log,
            1e-13,
            0.0,
            &mut bounded,
        );
        assert_eq!(plain, bounded);
    }

    #[test]
    fn bounded_scan_finds_a_hump_between_grid_points() {
        // Peak 0.5 at 0.55, above zero only on (0.515, 0.585): inside the
        // cell (0.5, 0.6) of the 11-point grid, whose ends are both at -0.5
        // (no sign change on the grid); a Lipschitz bound (|g'| = 800|x -
        // 0.55| <= 440 on [0, 1]) cannot clear that cell, which is then
        // bisected.
        let g = |x: f64| 0.5 - 400.0 * (x - 0.55).powi(2);
        let mut roots = Vec::new();
        let peak = all_roots_bounded(
            |x| (g(x), ()),
            |a, _, b, _| {
                let (ga, gb) = (g(a), g(b));
                let reach = 440.0 * (b - a);
                (ga.min(gb) - reach, ga.max(gb) + reach)
            },
            0.0,
            1.0,
            11,
            Spacing::Linear,
            1e-12,
            0.0,
            &mut roots,
        );
        let d = (0.5f64 / 400.0).sqrt();
        assert_eq!(roots.len(), 2, "{roots:?}");
        assert!((roots[0] - (0.55 - d)).abs() < 1e-11 && (roots[1] - (0.55 + d)).abs() < 1e-11);
        // The hump's top is 0.5; a maximiser within 1e-6 of x = 0.55 leaves
        // at most 400 * (1e-6)^2 = 4e-10 of it.
        assert!((peak.value - 0.5).abs() < 1e-9, "{peak:?}");
    }

    #[test]
    fn brent_max_of_an_asymmetric_peak() {
        // x e^-x has its maximum 1/e at x = 1.
        let (x, fx) = brent_max(|x| x * (-x).exp(), 0.0, 5.0, 1e-12);
        assert!(
            (x - 1.0).abs() < 1e-7 && (fx - (-1f64).exp()).abs() < 1e-15,
            "{x} {fx}"
        );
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
