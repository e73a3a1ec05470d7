//! The mass and damper: `m x'' = F_load(x) - F_act(x) - c x'` by
//! semi-implicit (symplectic) Euler with the damping implicit, in sub-steps
//! no longer than `0.1/omega_max`, `omega_max` from a bound of the
//! stiffness over the allowed range (docs/MODEL-sim.md, "Mass and damper").
//! The thermal update stays exact on every sub-step.

use super::load::Load;
use super::{Drive, Hot, SimState, Simulator};
use crate::error::SimError;
use crate::scenario::{DynamicsConfig, ResolvedActuator};

#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Dynamics {
    /// 1/m in (mm/s^2) per N: 1e6/mass_g.
    pub(super) inv_mass: f64,
    /// Damping, N s/mm.
    pub(super) damping: f64,
    /// Sub-steps per step.
    pub(super) substeps: u32,
}

impl Dynamics {
    /// The sub-step count and constants of `[dynamics]` for these actuators
    /// and load at the step `dt`; prepares the sub-step's thermal constants
    /// in `hot`. Refuses a stiffness that would need more than 100 000
    /// sub-steps per step (`dynamics.mass_g`).
    pub(super) fn compile(
        d: &DynamicsConfig,
        actuators: &[ResolvedActuator],
        load: &Load,
        dt: f64,
        hot: &mut [Hot; 2],
    ) -> Result<Dynamics, SimError> {
        let k_max: f64 =
            actuators.iter().map(stiffness_bound_n_per_mm).sum::<f64>() + load.stiffness_n_per_mm();
        let inv_mass = 1e6 / d.mass_g;
        let omega = (k_max * inv_mass).sqrt(); // rad/s
        let substeps = (dt * omega / 0.1).ceil().max(1.0);
        if substeps > 100_000.0 {
            return Err(SimError::invalid(
                "dynamics.mass_g",
                d.mass_g,
                format!(
                    "with a stiffness up to {k_max:.3} N/mm the oscillation period can be as short as \
                     {:.3e} s, which would need {substeps:.0} sub-steps per time.step_s ({dt} s): \
                     use a smaller step, a larger mass, or no [dynamics] (quasi-static)",
                    std::f64::consts::TAU / omega
                ),
            ));
        }
        let substeps = substeps as u32;
        for h in hot.iter_mut() {
            h.step_sub = h.model.fiber.thermal.prepare(dt / substeps as f64);
        }
        Ok(Dynamics {
            inv_mass,
            damping: d.damping_n_s_per_mm,
            substeps,
        })
    }
}

/// An upper bound of the actuator's stiffness dF/dx over its allowed range,
/// N/mm: `F = s*sigma*factor(x)` with `dsigma/deps <= max(Ep, Em)`, the
/// largest factor and strain rate at the largest stroke, the largest
/// `dfactor/dx = 2*Nn*L^2/(l^3*(Ns-1))` at stroke 0.
fn stiffness_bound_n_per_mm(a: &ResolvedActuator) -> f64 {
    let g = &a.model.geometry;
    let m = &a.model.fiber;
    let x_max = g.stroke_for_strain(a.max_strain).unwrap_or(0.0).max(0.0);
    let e = m.mech.ep.max(m.mech.em);
    let sigma_max = e * a.max_strain;
    let l0 = g.segment0_mm;
    let dfactor = g.fibers as f64 * g.chord_mm * g.chord_mm / (l0 * l0 * l0 * g.gaps());
    m.area_mm2 * (g.factor(x_max) * e * g.strain_rate(x_max) + dfactor * sigma_max)
}

impl Simulator {
    #[allow(clippy::too_many_arguments)] // plain values of the one step, no struct per step
    pub(super) fn step_dynamic(
        &self,
        s: &mut SimState,
        t0: f64,
        t1: f64,
        last: bool,
        d: Dynamics,
        drive: Drive,
        load: Load,
    ) -> Result<(), SimError> {
        let n = d.substeps;
        let h = (t1 - t0) / n as f64;
        let k = if last {
            [
                self.hot[0].model.fiber.thermal.prepare(h),
                self.hot[1].model.fiber.thermal.prepare(h),
            ]
        } else {
            [self.hot[0].step_sub, self.hot[1].step_sub]
        };
        for j in 0..n {
            let ta = t0 + j as f64 * h;
            let tb = if j + 1 == n {
                t1
            } else {
                t0 + (j + 1) as f64 * h
            };
            self.heat(s, ta, tb, k, drive);
            let x = s.actuators[0].stroke_mm;
            let f_net = self.settle_at(s, x, load);
            let f_act = s.actuators[0].force_n;
            let v = (s.velocity_mm_s + h * f_net * d.inv_mass) / (1.0 + h * d.damping * d.inv_mass);
            let x_new = x + h * v;
            s.velocity_mm_s = v;
            s.work_j += f_act * (x - x_new) * 1e-3;
            s.actuators[0].stroke_mm = x_new;
        }
        let x = s.actuators[0].stroke_mm;
        self.settle_at(s, x, load);
        self.check_dynamic(s, t1, load)
    }

    pub(super) fn check_dynamic(
        &self,
        s: &SimState,
        time_s: f64,
        load: Load,
    ) -> Result<(), SimError> {
        for i in 0..self.actuators.len() {
            let h = &self.hot[i];
            let eps = s.actuators[i].fiber.strain;
            if !smact_actuator::holds_strain(eps, h.max_strain) {
                return Err(SimError::LoadTooLarge {
                    field: self.load_field.to_string(),
                    time_s,
                    load_n: load.force(s.actuators[0].stroke_mm),
                    strain: eps,
                    max_strain: h.max_strain,
                    actuator: self.actuators[i].field.clone(),
                });
            }
        }
        Ok(())
    }
}
