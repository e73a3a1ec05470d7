//! The equilibrium of an antagonistic pair without mass (Fig. 4.7): the
//! strokes sum to a constant `X`; the unknown is the driven actuator's
//! stroke `x`; each fiber's stress at its imposed strain is solved with
//! stress-induced Martensite; the residual `F_a(x) - F_b(X - x)` is
//! increasing and `[0, X]` always brackets it. Solved by [`super::bracket`].

use std::cell::Cell;

use smact_fiber::{FiberState, StressSolution};
use smact_root::Point;

use super::bracket::{Bracket, Rules, bracket_and_solve};
use super::{Hot, PAIR_TOL, PAIR_X_TOL, SimState, Simulator};
use crate::error::SimError;

/// One trial of the pair's equilibrium: for each actuator the temperature
/// and stress solution of [`smact_fiber::FiberModel::solve_strain_adiabatic`].
pub(super) type PairTrial = [(f64, StressSolution); 2];

impl Simulator {
    /// Equilibrium stroke of the driven actuator in the pair, from the fiber
    /// states `base_a`, `base_b` (new temperatures, old phase and memory).
    pub(super) fn pair_equilibrium(
        &self,
        base_a: &FiberState,
        base_b: &FiberState,
        total: f64,
        x_guess: f64,
        slope: &mut f64,
        time_s: f64,
    ) -> Result<(f64, Option<PairTrial>), SimError> {
        let (ha, hb) = (&self.hot[0], &self.hot[1]);
        let (ga, gb) = (&ha.model.geometry, &hb.model.geometry);
        let last: Cell<Option<(f64, PairTrial)>> = Cell::new(None);
        let eval2 = |x: f64| -> (f64, f64) {
            // Trial states as the commit would settle them (latent heat
            // balanced; without latent heat, the plain stress solve).
            let a = ha.model.fiber.solve_strain_adiabatic(base_a, ga.strain(x));
            let b = hb
                .model
                .fiber
                .solve_strain_adiabatic(base_b, gb.strain(total - x));
            let fa = ha.model.force_n(x, a.1.stress_mpa);
            last.set(Some((x, [a, b])));
            (fa - hb.model.force_n(total - x, b.1.stress_mpa), fa)
        };
        let x0 = x_guess.clamp(0.0, total);
        let (h0, fa0) = eval2(x0);
        // Expand geometrically towards the missing side; the ends of [0, X]
        // always bracket (h(0) <= 0 <= h(X)).
        let step = Cell::new(0.0);
        let rules = Rules {
            project: |x: f64| x.clamp(0.0, total),
            // Stiffness of both in Austenite, a fair first guess of dh/dx.
            default_slope: || {
                let kx = |h: &Hot, x: f64| {
                    h.model.fiber.area_mm2
                        * h.model.geometry.factor(x)
                        * h.model.fiber.mech.ep
                        * h.model.geometry.strain_rate(x)
                };
                kx(ha, x0) + kx(hb, total - x0)
            },
            next: |b: &Bracket, cur: Point| {
                if step.get() == 0.0 {
                    // The first expansion: from the secant step's length.
                    step.set((cur.x - x0).abs().max(1e-9));
                }
                step.set(step.get() * 2.0);
                match (b.lo, b.hi) {
                    (Some(l), _) => (l.x + step.get()).min(total),
                    (None, Some(u)) => (u.x - step.get()).max(0.0),
                    (None, None) => unreachable!("x0 and x1 were noted"),
                }
            },
            // At the ends the sign is known even if rounding says otherwise.
            ends: |mut p: Point| {
                if p.x == 0.0 && p.f > 0.0 {
                    p.f = 0.0;
                }
                if p.x == total && p.f < 0.0 {
                    p.f = 0.0;
                }
                p
            },
            f_tol: PAIR_TOL * (1.0 + fa0.abs()),
            x_tol: |_: Point, _: Point| PAIR_X_TOL,
            max_expansions: 200,
            time_s,
        };
        let x = bracket_and_solve(|x| eval2(x).0, Point { x: x0, f: h0 }, slope, rules)?;
        // The last trial is the commit's own computation if it was at the root.
        let solved = last.get().and_then(|(lx, t)| (lx == x).then_some(t));
        self.check_pair(x, total, time_s).map(|x| (x, solved))
    }

    pub(super) fn check_pair(&self, x: f64, total: f64, time_s: f64) -> Result<f64, SimError> {
        for (i, xi) in [(0, x), (1, total - x)] {
            let h = &self.hot[i];
            let eps = h.model.geometry.strain(xi);
            if !smact_actuator::holds_strain(eps, h.max_strain) {
                return Err(SimError::LoadTooLarge {
                    field: self.load_field.to_string(),
                    time_s,
                    load_n: f64::NAN,
                    strain: eps,
                    max_strain: h.max_strain,
                    actuator: self.actuators[i].field.clone(),
                });
            }
        }
        Ok(x)
    }

    /// The quiet-phase shortcut: if, at the new temperatures and the present
    /// stresses, the phase model leaves every Martensite fraction exactly as
    /// it was (held inside a hysteresis loop, or saturated), the previous
    /// equilibrium still holds (to rounding: the solve would accept its first
    /// evaluation there), so only the phase bookkeeping is committed.
    /// Returns whether it applied.
    #[inline]
    pub(super) fn hold_if_phase_unchanged(&self, s: &mut SimState, n: usize) -> bool {
        let mut next = [s.actuators[0].fiber.phase, s.actuators[1].fiber.phase];
        for (i, ph) in next.iter_mut().enumerate().take(n) {
            let f = &s.actuators[i].fiber;
            let pm = &self.hot[i].model.fiber.phase;
            *ph = pm.advance(&f.phase, pm.generalised_c(f.temperature_c, f.stress_mpa));
            if ph.rm != f.phase.rm {
                return false;
            }
        }
        for (i, ph) in next.into_iter().enumerate().take(n) {
            s.actuators[i].fiber.phase = ph;
        }
        true
    }

    /// Settles both actuators of the pair at driven stroke `x`; `solved`,
    /// the equilibrium's trial at `x` from these states, is committed as it
    /// is (the same bits as settling again: no second pair of stress solves).
    #[inline]
    pub(super) fn commit_pair(
        &self,
        s: &mut SimState,
        x: f64,
        total: f64,
        solved: Option<PairTrial>,
    ) {
        for (i, xi) in [(0, x), (1, total - x)] {
            let h = &self.hot[i];
            let a = &mut s.actuators[i];
            let strain = h.model.geometry.strain(xi);
            match solved {
                Some(trial) => {
                    let (t, sol) = trial[i];
                    h.model
                        .fiber
                        .commit_strain_solution(&mut a.fiber, strain, t, sol)
                }
                None => h.model.fiber.settle_strain_adiabatic(&mut a.fiber, strain),
            }
            a.stroke_mm = xi;
            a.force_n = h.model.force_n(xi, a.fiber.stress_mpa);
        }
    }
}
