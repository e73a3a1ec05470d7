//! The equilibrium of a force load without mass (a dead weight, a preload
//! spring, or both): the unknown is the fiber stress `sigma`; a trial
//! settles the fiber at `sigma` and gives the stroke from the exact
//! geometry; the residual `g(sigma) = 2*Nn*sin(alpha(x))*s*sigma - F(x)` is
//! continuous and increasing, so its root is unique. Bracketed by steps
//! whose sign change that monotonicity guarantees, then solved by
//! [`super::bracket`].

use smact_actuator::Geometry;
use smact_fiber::FiberState;
use std::cell::Cell;

use smact_root::Point;

use super::bracket::{Bracket, Rules, bracket_and_solve};
use super::load::Load;
use super::{ActuatorState, FORCE_TOL, Simulator};
use crate::error::SimError;

/// Stroke and geometric factor `2*Nn*sin(alpha)` at fiber strain `eps`, with
/// one square root: the segment length is `l = l0*(1+eps)`, the disk spacing
/// `d = sqrt(l^2 - L^2)`, the stroke `d*(Ns-1) - La` and `sin(alpha) = d/l`
/// (the same relations as `Geometry::stroke_for_strain` and `Geometry::factor`).
#[inline]
pub(super) fn stroke_and_factor(g: &Geometry, eps: f64) -> (f64, f64) {
    let l = g.segment0_mm * (1.0 + eps);
    let d2 = l * l - g.chord_mm * g.chord_mm;
    if d2 <= 0.0 {
        return (-g.length_mm, 0.0);
    }
    let d = d2.sqrt();
    (d * g.gaps() - g.length_mm, g.fibers as f64 * d / l)
}

impl Simulator {
    /// Equilibrium of the driven actuator `a` with a force load, from its
    /// state at the new temperature (old phase and memory), committed to `a`
    /// (fiber state, stroke, pulling force). With `may_hold` (when `a` was an
    /// equilibrium), a first evaluation that leaves the strain exactly
    /// unchanged keeps the previous equilibrium: only the fiber's settle is
    /// committed, the stroke and force stay. On an error `a` is unchanged.
    #[inline]
    pub(super) fn force_equilibrium(
        &self,
        a: &mut ActuatorState,
        may_hold: bool,
        slope: &mut f64,
        time_s: f64,
        load: Load,
    ) -> Result<(), SimError> {
        let h = &self.hot[0];
        let fm = &h.model.fiber;
        let sigma0 = if may_hold {
            a.fiber.stress_mpa.max(0.0)
        } else {
            0.0
        };
        // The first trial settles in place: on the quiet steps that keep the
        // equilibrium nothing else is written (the one copy is the base the
        // other trials start from).
        let base = a.fiber;
        fm.settle_stress_adiabatic(&mut a.fiber, sigma0);
        if may_hold && a.fiber.strain == base.strain {
            // Same stress, same strain: the stroke and the load are unchanged.
            return Ok(());
        }
        match self.force_solve(&base, &mut a.fiber, sigma0, slope, time_s, load) {
            Ok((x, p)) => {
                a.stroke_mm = x;
                a.force_n = p;
                Ok(())
            }
            Err(e) => {
                a.fiber = base;
                Err(e)
            }
        }
    }

    /// The equilibrium's solve once the first trial `s` (the settle of
    /// `base` at `sigma0`) has moved the strain: leaves the solution's fiber
    /// state in `s` and returns the stroke and the pulling force. Each trial
    /// settles in `s` itself (from `base`), so the last one's state is
    /// already in place when it is the solution.
    #[inline]
    fn force_solve(
        &self,
        base: &FiberState,
        s: &mut FiberState,
        sigma0: f64,
        slope: &mut f64,
        time_s: f64,
        load: Load,
    ) -> Result<(f64, f64), SimError> {
        let h = &self.hot[0];
        let fm = &h.model.fiber;
        let g = &h.model.geometry;
        let area = fm.area_mm2;
        let trial = |s: &mut FiberState, sigma: f64| {
            *s = *base;
            fm.settle_stress_adiabatic(s, sigma);
            let (x, factor) = stroke_and_factor(g, s.strain);
            let pull = area * factor * sigma.max(0.0);
            (pull - load.force(x), x, pull)
        };
        let (x0, factor0) = stroke_and_factor(g, s.strain);
        let pull0 = area * factor0 * sigma0;
        let g0 = pull0 - load.force(x0);
        // The last trial (its fiber state is `s`): stress, stroke, pull; its
        // stroke is shared with the bracketing rule.
        let mut last = (sigma0, x0, pull0);
        let last_x = Cell::new(x0);
        let eval = |sigma: f64| {
            let (gv, x, p) = trial(s, sigma);
            last = (sigma, x, p);
            last_x.set(x);
            gv
        };
        let rules = Rules {
            project: |sigma: f64| sigma.max(0.0),
            // The lower bound s*factor(x0) of dg/dsigma.
            default_slope: || area * factor0,
            // Bracket by steps whose sign change monotonicity guarantees:
            // dg/dsigma >= s*factor(x(sigma)), and factor(x) >= factor(0).
            next: |_: &Bracket, cur: Point| {
                if cur.f < 0.0 {
                    cur.x - cur.f / (area * g.factor(last_x.get()))
                } else {
                    (cur.x - cur.f / (area * h.factor_min)).max(0.0)
                }
            },
            ends: |p: Point| p,
            f_tol: FORCE_TOL * (1.0 + load.force(x0)),
            x_tol: |_: Point, hi: Point| 1e-13 * (1.0 + hi.x),
            max_expansions: 60,
            time_s,
        };
        let sigma = bracket_and_solve(eval, Point { x: sigma0, f: g0 }, slope, rules)?;
        let (x, p) = match last {
            (ls, x, p) if ls == sigma => (x, p),
            _ => {
                let (_, x, p) = trial(s, sigma);
                (x, p)
            }
        };
        self.check_force(s.strain, x, time_s, load)?;
        Ok((x, p))
    }

    /// The error of an equilibrium whose fiber strain `strain` (at stroke
    /// `x`) is beyond what the actuator holds.
    #[inline]
    pub(super) fn check_force(
        &self,
        strain: f64,
        x: f64,
        time_s: f64,
        load: Load,
    ) -> Result<(), SimError> {
        let h = &self.hot[0];
        if !smact_actuator::holds_strain(strain, h.max_strain) {
            // A caller's external force is part of the load it names.
            let field = match (load, self.load) {
                (Load::Force { f0: a, .. }, Load::Force { f0: b, .. }) if a != b => {
                    format!("{} and external_force_n", self.load_field)
                }
                _ => self.load_field.to_string(),
            };
            return Err(SimError::LoadTooLarge {
                field,
                time_s,
                load_n: load.force(x),
                strain,
                max_strain: h.max_strain,
                actuator: "actuator".into(),
            });
        }
        Ok(())
    }
}
