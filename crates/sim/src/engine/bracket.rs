//! The one bracket-and-solve routine of every equilibrium without mass: a
//! residual increasing in its unknown (the fiber stress of a force load,
//! the driven stroke of a pair) is tried at the previous solution, then one
//! secant step with the slope remembered from the last step; if those two
//! do not bracket the root, the load's own expansion rule proposes trials
//! until they do (each load knows which steps are guaranteed to change
//! sign); the Illinois solver of `smact-root` finishes inside the bracket.

use smact_root::{Point, illinois};

use super::MAX_EVALS;
use crate::error::SimError;

/// The bracket found so far: the largest point below zero, the smallest at
/// or above it.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Bracket {
    pub(super) lo: Option<Point>,
    pub(super) hi: Option<Point>,
}

impl Bracket {
    #[inline]
    fn note(&mut self, p: Point) {
        if p.f < 0.0 {
            if self.lo.is_none_or(|l| p.x > l.x) {
                self.lo = Some(p);
            }
        } else if self.hi.is_none_or(|u| p.x < u.x) {
            self.hi = Some(p);
        }
    }
}

/// How one load's equilibrium is bracketed and solved.
pub(super) struct Rules<Project, Slope, Next, Ends, XTol> {
    /// Keeps a trial inside the unknown's domain.
    pub(super) project: Project,
    /// A slope for the secant step when none is remembered.
    pub(super) default_slope: Slope,
    /// The next trial while the root is not bracketed, from the bracket so
    /// far and the last trial.
    pub(super) next: Next,
    /// The residual with the sign it is known to have at the domain's ends
    /// (rounding may say otherwise there).
    pub(super) ends: Ends,
    /// Residual tolerance.
    pub(super) f_tol: f64,
    /// Bracket width at which Illinois stops, from the bracket.
    pub(super) x_tol: XTol,
    /// Most expansion trials before giving up.
    pub(super) max_expansions: u32,
    /// Time of the step (for errors).
    pub(super) time_s: f64,
}

/// The root of the increasing residual `eval` from the first trial `p0`
/// (already evaluated): returns the accepted argument, one that `eval` was
/// called with (or `p0.x`), but not always the last one: Illinois stopping
/// on the bracket's width returns the better end, so callers compare it with
/// their last evaluation's argument and re-evaluate when it differs. `slope` is the remembered secant slope,
/// updated from the first two trials.
#[inline]
pub(super) fn bracket_and_solve<Project, Slope, Next, Ends, XTol>(
    mut eval: impl FnMut(f64) -> f64,
    p0: Point,
    slope: &mut f64,
    mut rules: Rules<Project, Slope, Next, Ends, XTol>,
) -> Result<f64, SimError>
where
    Project: Fn(f64) -> f64,
    Slope: FnOnce() -> f64,
    Next: FnMut(&Bracket, Point) -> f64,
    Ends: Fn(Point) -> Point,
    XTol: Fn(Point, Point) -> f64,
{
    let f_tol = rules.f_tol;
    if p0.f.abs() <= f_tol {
        return Ok(p0.x);
    }
    // A Newton-like step with the slope remembered from the last step.
    let k = if slope.is_finite() && *slope > 0.0 {
        *slope
    } else {
        (rules.default_slope)()
    };
    let x1 = (rules.project)(p0.x - p0.f / k);
    let f1 = eval(x1);
    if x1 != p0.x {
        let secant = (f1 - p0.f) / (x1 - p0.x);
        if secant.is_finite() && secant > 0.0 {
            *slope = secant;
        }
    }
    if f1.abs() <= f_tol {
        return Ok(x1);
    }
    let mut b = Bracket::default();
    b.note(p0);
    b.note(Point { x: x1, f: f1 });
    let mut cur = Point { x: x1, f: f1 };
    let mut guard = 0;
    while b.lo.is_none() || b.hi.is_none() {
        let x = (rules.next)(&b, cur);
        let f = eval(x);
        if f.abs() <= f_tol {
            return Ok(x);
        }
        let p = (rules.ends)(Point { x, f });
        if p.f == 0.0 {
            return Ok(x);
        }
        b.note(p);
        cur = Point { x, f };
        guard += 1;
        if guard > rules.max_expansions {
            return Err(SimError::NoConvergence {
                time_s: rules.time_s,
                residual_n: f,
                iterations: guard,
            });
        }
    }
    let (lo, hi) = (b.lo.expect("bracketed"), b.hi.expect("bracketed"));
    let solved = illinois(
        |x| Ok::<f64, SimError>(eval(x)),
        lo,
        hi,
        f_tol,
        (rules.x_tol)(lo, hi),
        MAX_EVALS,
    )?;
    if !solved.converged {
        return Err(SimError::NoConvergence {
            time_s: rules.time_s,
            residual_n: solved.f,
            iterations: solved.evals,
        });
    }
    Ok(solved.x)
}
