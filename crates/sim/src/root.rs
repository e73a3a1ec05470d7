//! A safeguarded 1-D root finder for the equilibrium solves: the Illinois
//! variant of regula falsi inside a bracket, with bisection as a fallback.
//! Allocation-free; the function may fail (its error is passed on).
//!
//! Every equilibrium residual in this crate is continuous and non-decreasing
//! in its unknown, so a bracket, once found, always holds the unique root
//! and the iteration always converges.

/// A point of the residual: argument and value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Point {
    pub x: f64,
    pub f: f64,
}

/// Outcome of [`illinois`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Solved {
    /// Best point found.
    pub best: Point,
    /// Function evaluations used.
    pub evals: u32,
    /// Whether the tolerance was met.
    pub converged: bool,
}

/// Root of `f` in the bracket `[lo, hi]` (`lo.f <= 0 <= hi.f`), to
/// `|f| <= f_tol` or a bracket narrower than `x_tol`.
pub(crate) fn illinois<E>(
    mut f: impl FnMut(f64) -> Result<f64, E>,
    mut lo: Point,
    mut hi: Point,
    f_tol: f64,
    x_tol: f64,
    max_evals: u32,
) -> Result<Solved, E> {
    debug_assert!(lo.f <= 0.0 && hi.f >= 0.0 && lo.x <= hi.x);
    let mut side = 0i8;
    let mut evals = 0;
    let best_of = |lo: Point, hi: Point| if lo.f.abs() <= hi.f.abs() { lo } else { hi };
    while evals < max_evals {
        if hi.x - lo.x <= x_tol {
            return Ok(Solved {
                best: best_of(lo, hi),
                evals,
                converged: true,
            });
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
            return Ok(Solved {
                best: Point { x, f: fx },
                evals,
                converged: true,
            });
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
    Ok(Solved {
        best: best_of(lo, hi),
        evals,
        converged: hi.x - lo.x <= x_tol,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn solve(f: impl Fn(f64) -> f64, a: f64, b: f64) -> Solved {
        let lo = Point { x: a, f: f(a) };
        let hi = Point { x: b, f: f(b) };
        illinois(|x| Ok::<_, ()>(f(x)), lo, hi, 1e-13, 1e-15, 200).unwrap()
    }

    #[test]
    fn finds_cube_root_of_two() {
        // x^3 - 2 = 0 has the root 2^(1/3) = 1.259921049894873.
        let s = solve(|x| x * x * x - 2.0, 0.0, 2.0);
        assert!(
            s.converged && (s.best.x - 2f64.cbrt()).abs() < 1e-12,
            "{s:?}"
        );
        // Illinois converges superlinearly: far fewer than bisection's ~50 halvings.
        assert!(s.evals < 20, "{s:?}");
    }

    #[test]
    fn handles_a_kinked_monotone_function() {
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
        assert!((s.best.x - 1.5).abs() < 1e-12, "{s:?}");
    }

    #[test]
    fn flat_zero_region_is_accepted() {
        let s = solve(
            |x: f64| if x.abs() < 1.0 { 0.0 } else { x - x.signum() },
            -3.0,
            5.0,
        );
        assert!(s.best.f == 0.0 && s.best.x.abs() <= 1.0);
    }
}
