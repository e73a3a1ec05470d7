//! The step loop: the exact thermal update of every actuator over a step
//! (split at the schedule's switches), then the load's equilibrium or the
//! mass-damper sub-steps; the scheduled, controlled and caller-driven
//! (`step_with_inputs`, `advance`) paths all run the one step function
//! `step_to`; the controller's decisions and predictions.

use smact_fiber::StepConstants;

use super::load::Load;
use super::{Drive, Inputs, SimState, Simulator};
use crate::control::{Control, ControlLaw};
use crate::error::SimError;
use crate::input::{GRID_SNAP, check_current, held_step};

/// The error of a state with a non-finite stroke, temperature or force
/// (off the hot path), or `Ok` if every one is finite (a sum that overflowed).
#[cold]
#[inline(never)]
fn non_finite(s: &SimState) -> Result<(), SimError> {
    let a = &s.actuators[0];
    let (what, value) = if !a.fiber.temperature_c.is_finite() {
        ("temperature_c", a.fiber.temperature_c)
    } else if !a.stroke_mm.is_finite() {
        ("stroke_mm", a.stroke_mm)
    } else if !a.force_n.is_finite() {
        ("force_n", a.force_n)
    } else {
        return Ok(());
    };
    Err(SimError::NonFinite {
        what,
        value,
        time_s: s.time_s,
    })
}

/// Checks a communication step `h_s` of [`Simulator::advance`] (and the
/// batch's): finite and zero or more seconds.
pub(crate) fn check_communication_step(h_s: f64) -> Result<(), SimError> {
    if h_s.is_finite() && h_s >= 0.0 {
        Ok(())
    } else {
        Err(SimError::invalid(
            "h_s",
            h_s,
            "must be a communication step of zero or more seconds",
        ))
    }
}

impl Simulator {
    /// Exact thermal update of every actuator over `[ta, tb]`: the driven
    /// actuator at the schedule's current or the held one (`drive`), the
    /// bias actuator of a pair at its held current (0 in a scheduled or
    /// controlled run).
    #[inline]
    pub(super) fn heat(
        &self,
        s: &mut SimState,
        ta: f64,
        tb: f64,
        k: [StepConstants; 2],
        drive: Drive,
    ) {
        let h = &self.hot[0];
        let a = &mut s.actuators[0];
        let thermal = &h.model.fiber.thermal;
        let rm = a.fiber.phase.rm;
        // Look up the current, then step with it: the one constant-current
        // step serves every source. Only a step across a switch (or on a
        // ramp) of the schedule is integrated piece by piece.
        let held = match drive {
            Drive::Held => Some(a.supply_current_a),
            Drive::Schedule => self.schedule.constant_over(&mut s.cursor, ta, tb),
        };
        let r = match held {
            Some(supply_a) => held_step(
                a.fiber.temperature_c,
                thermal,
                supply_a * h.fiber_per_supply,
                rm,
                ta,
                tb,
                &k[0],
            ),
            None => self.schedule.integrate_pieces(
                &mut s.cursor,
                ta,
                tb,
                a.fiber.temperature_c,
                thermal,
                h.fiber_per_supply,
                rm,
            ),
        };
        a.fiber.temperature_c = r.temperature_c;
        // Joule heat at the resistance of the phase mixture at the step's start
        // (the same resistance the thermal step heated with).
        let r_fiber = h.resistance_ohm + (h.resistance_martensite_ohm - h.resistance_ohm) * rm;
        a.energy_j += h.fibers * r_fiber * r.i2_dt;
        if let Load::Pair { .. } = self.load {
            let h = &self.hot[1];
            let b = &mut s.actuators[1];
            let rm = b.fiber.phase.rm;
            let r = held_step(
                b.fiber.temperature_c,
                &h.model.fiber.thermal,
                b.supply_current_a * h.fiber_per_supply,
                rm,
                ta,
                tb,
                &k[1],
            );
            b.fiber.temperature_c = r.temperature_c;
            let r_fiber = h.resistance_ohm + (h.resistance_martensite_ohm - h.resistance_ohm) * rm;
            b.energy_j += h.fibers * r_fiber * r.i2_dt;
        }
    }

    /// Advances the state by one time step of the run, with the supply
    /// current of the scenario's input (its schedule, or its controller).
    /// The step from `(k-1)*step_s` to `k*step_s` (the run's last step ends
    /// at `duration_s`). Afterwards the state's `supply_current_a` is the
    /// input's current at the new time.
    #[inline]
    pub fn step(&self, s: &mut SimState) -> Result<(), SimError> {
        let k = s.step + 1;
        let last = k >= self.steps;
        let t1 = self.time_at_step(k);
        let drive = if self.control.is_some() {
            Drive::Held
        } else {
            Drive::Schedule
        };
        // A scheduled run never heats the bias actuator nor pushes on the load.
        s.actuators[1].supply_current_a = 0.0;
        self.step_to(s, t1, last, drive, 0.0)?;
        s.actuators[0].supply_current_a = match &self.control {
            None => self.schedule.current_at(&mut s.cursor, t1),
            Some(c) if k % c.sample_steps == 0 => self.control_decision(c, s)?,
            Some(_) => s.actuators[0].supply_current_a,
        };
        self.check_finite(s)
    }

    /// The one step function of every path (scheduled, controlled, given by
    /// the caller): the physics from `s.time_s` to `t1` with the current
    /// from `drive` and the external force `ext` held, then the clock.
    #[inline]
    pub(super) fn step_to(
        &self,
        s: &mut SimState,
        t1: f64,
        last: bool,
        drive: Drive,
        ext: f64,
    ) -> Result<(), SimError> {
        // The previous equilibrium may be kept only if the load is unchanged.
        let may_hold = ext == s.external_force_n;
        s.external_force_n = ext;
        let t0 = s.time_s;
        self.physics(s, t0, t1, last, drive, may_hold)?;
        s.time_s = t1;
        s.step += 1;
        Ok(())
    }

    #[inline]
    pub(super) fn check_finite(&self, s: &SimState) -> Result<(), SimError> {
        let a = &s.actuators[0];
        // One test on the hot path: the sum is finite only if every term is
        // (an inf or a NaN propagates); finite terms whose sum overflows are
        // told apart by `non_finite`, which then returns `Ok`.
        if !(a.stroke_mm + a.fiber.temperature_c + a.force_n).is_finite() {
            return non_finite(s);
        }
        Ok(())
    }

    /// Checks inputs for [`Simulator::step_with_inputs`] and
    /// [`Simulator::advance`]: each current finite and in
    /// `0..=MAX_CURRENT_A`, a bias current only for a pair, an external
    /// force only for a single actuator and at least `-load.force_n`.
    /// Errors name the input (`supply_current_a`, `bias_current_a`,
    /// `external_force_n`) and its value.
    pub fn check_inputs(&self, inputs: &Inputs) -> Result<(), SimError> {
        check_current("supply_current_a", inputs.supply_current_a)?;
        check_current("bias_current_a", inputs.bias_current_a)?;
        self.load.check_inputs(inputs)
    }

    /// One step with the supply current given by the caller (the controller
    /// in the loop), held over the step: [`Simulator::step_with_inputs`]
    /// with [`Inputs::current`]. `supply_current_a` must be finite and in
    /// `0..=MAX_CURRENT_A` (else [`SimError::InvalidField`] naming
    /// `supply_current_a`; the state is then unchanged).
    ///
    /// ```
    /// use smact_sim::{Scenario, Simulator};
    /// let scenario = Scenario::from_toml_str(r#"
    ///     [actuator]
    ///     preset = "thesis-prototype"
    ///     [load]
    ///     kind = "constant-force"
    ///     force_n = 3.0
    ///     [input]
    ///     kind = "off" # the caller gives the current
    ///     [time]
    ///     duration_s = 1.0
    ///     step_s = 1e-3
    /// "#)?;
    /// let sim = Simulator::new(&scenario)?;
    /// let mut s = sim.initial_state()?;
    /// // A bang-bang controller holding 1 mm of contraction.
    /// let mut current_a = 0.0;
    /// for _ in 0..500 {
    ///     sim.step_with_current(&mut s, current_a)?;
    ///     let out = sim.sample(&s).actuators[0];
    ///     current_a = if out.contraction_mm < 1.0 { 8.0 } else { 0.0 };
    /// }
    /// let out = sim.sample(&s).actuators[0];
    /// assert!((out.contraction_mm - 1.0).abs() < 0.2, "{}", out.contraction_mm);
    /// assert!(sim.step_with_current(&mut s, -1.0).is_err());
    /// # Ok::<(), smact_sim::SimError>(())
    /// ```
    #[inline]
    pub fn step_with_current(
        &self,
        s: &mut SimState,
        supply_current_a: f64,
    ) -> Result<(), SimError> {
        self.step_with_inputs(s, Inputs::current(supply_current_a))
    }

    /// One step with every input given by the caller, held over the step
    /// (zero-order hold), the scenario's input schedule or controller
    /// ignored. The same physics as [`Simulator::step`] (the same function):
    /// fed the schedule's own current at each step's start, it gives
    /// bit-identical states wherever the schedule does not switch inside a
    /// step. The step ends where a run's would: at the next point of the
    /// run's time grid `k*step_s` (`duration_s` for the run's last step) if
    /// the state is on the grid, else (past the run's end, or after a
    /// shortened step of [`Simulator::advance`]) one `step_s` later.
    /// Afterwards the state's `supply_current_a` are the currents just held.
    /// Invalid inputs ([`Simulator::check_inputs`]) leave the state unchanged.
    /// Allocates nothing (except for an error's message).
    #[inline]
    pub fn step_with_inputs(&self, s: &mut SimState, inputs: Inputs) -> Result<(), SimError> {
        self.check_reach(s, self.dt, ("time_s", s.time_s))?;
        self.check_inputs(&inputs)?;
        self.step_with_checked_inputs(s, inputs)
    }

    /// [`Simulator::step_with_inputs`] for inputs the caller has checked
    /// with [`Simulator::check_inputs`] (the batch checks every lane's
    /// before any lane steps).
    #[inline]
    pub(crate) fn step_with_checked_inputs(
        &self,
        s: &mut SimState,
        inputs: Inputs,
    ) -> Result<(), SimError> {
        let (t1, last) = self.next_step_end(s);
        self.held_step_to(s, inputs, t1, last)
    }

    /// A communication step of `h_s` seconds (FMI `doStep`) with the inputs
    /// held: steps of the run's grid as [`Simulator::step_with_inputs`]
    /// takes them, the last one shortened to end at `s.time_s + h_s` (or, if
    /// that is within [`GRID_SNAP`] steps of a grid point (or a few ulps of its
    /// time), ending at the
    /// grid point). The thermal update of a shortened step is as exact as
    /// any (Eq. 3.2 for any length, with the linear loss; the non-linear
    /// loss sub-steps inside it); the mechanics are the converged equilibrium
    /// at its end, as at every step. `h_s = 0` does nothing. Errors:
    /// `h_s` not finite or negative, invalid inputs (the state unchanged),
    /// or a step's failure (the state at the failing step).
    pub fn advance(&self, s: &mut SimState, inputs: Inputs, h_s: f64) -> Result<(), SimError> {
        check_communication_step(h_s)?;
        self.check_reach(s, h_s, ("h_s", h_s))?;
        self.check_inputs(&inputs)?;
        self.advance_checked(s, inputs, h_s)
    }

    /// Refuses to take the state beyond [`crate::MAX_STEPS`] steps of
    /// `step_s` from t = 0 (`h_s` seconds from its time): the limit of a
    /// run, so that a caller's step or communication step (`h_s = 1e308`
    /// stepped for ever) is bounded like a scenario's duration, and the time
    /// always resolves a step (near 1e12 steps `time_s + step_s` rounded to
    /// `time_s` and a communication step never ended). The refusal names
    /// what the caller asked, `asked = (field, value)`: `h_s` of a
    /// communication step, the state's `time_s` of one more step, the
    /// `steps` of a batch's run.
    pub(crate) fn check_reach(
        &self,
        s: &SimState,
        h_s: f64,
        asked: (&str, f64),
    ) -> Result<(), SimError> {
        let most = crate::MAX_STEPS as f64 * self.dt;
        if s.time_s + h_s <= most {
            return Ok(());
        }
        let show = smact_fiber::range::show;
        Err(SimError::invalid(
            asked.0,
            asked.1,
            format!(
                "takes the state from t = {} s to {} s, beyond {:.0e} steps of time.step_s = {} s \
                 ({} s), the longest run smact steps",
                show(s.time_s),
                show(s.time_s + h_s),
                crate::MAX_STEPS,
                show(self.dt),
                show(most)
            ),
        ))
    }

    /// [`Simulator::advance`] for a communication step and inputs the
    /// caller has checked ([`check_communication_step`],
    /// [`Simulator::check_inputs`]).
    pub(crate) fn advance_checked(
        &self,
        s: &mut SimState,
        inputs: Inputs,
        h_s: f64,
    ) -> Result<(), SimError> {
        if h_s == 0.0 {
            return Ok(());
        }
        let t_end = s.time_s + h_s;
        let tol = (GRID_SNAP * self.dt).max(4.0 * f64::EPSILON * t_end.abs());
        loop {
            let (t1, last) = self.next_step_end(s);
            if t1 < t_end - tol {
                self.held_step_to(s, inputs, t1, last)?;
            } else if t1 <= t_end + tol {
                return self.held_step_to(s, inputs, t1, last);
            } else {
                // The shortened last step: its decays are computed.
                return self.held_step_to(s, inputs, t_end, true);
            }
        }
    }

    /// The end of the next step from `s` and whether its thermal constants
    /// must be computed (a step of other length than `step_s`).
    #[inline]
    pub(super) fn next_step_end(&self, s: &SimState) -> (f64, bool) {
        if s.step < self.steps && s.time_s == self.time_at_step(s.step) {
            let k = s.step + 1;
            (self.time_at_step(k), k >= self.steps)
        } else {
            (s.time_s + self.dt, false)
        }
    }

    #[inline]
    pub(super) fn held_step_to(
        &self,
        s: &mut SimState,
        inputs: Inputs,
        t1: f64,
        last: bool,
    ) -> Result<(), SimError> {
        s.actuators[0].supply_current_a = inputs.supply_current_a;
        if self.actuators.len() > 1 {
            s.actuators[1].supply_current_a = inputs.bias_current_a;
        }
        self.step_to(s, t1, last, Drive::Held, inputs.external_force_n)?;
        self.check_finite(s)
    }

    /// The controller's supply current for the state `s` (a sample instant).
    /// Switching: the two-stage law on the sensor's reading. Pid: the
    /// continuous law, which updates the state's integral. Predictive: the
    /// same choice, stepped down (`high_a` -> `low_a` -> 0) while a copy of
    /// the state stepped `horizon_steps` ahead under that choice contracts
    /// past the set point at any step of the horizon.
    pub(super) fn control_decision(&self, c: &Control, s: &mut SimState) -> Result<f64, SimError> {
        let a = &s.actuators[0];
        let measured = c.measure(a.start_stroke_mm - a.stroke_mm, s.step / c.sample_steps);
        let target = c.target_at(s.time_s);
        if c.law == ControlLaw::Pid {
            return Ok(c.pid(&mut s.pid, target, measured));
        }
        let u = c.switching(target, measured);
        if c.law == ControlLaw::Switching || u == 0.0 {
            return Ok(u);
        }
        if !self.predicts_overshoot(c, s, u)? {
            return Ok(u);
        }
        for v in c.fallbacks(u).into_iter().flatten() {
            if v == 0.0 || !self.predicts_overshoot(c, s, v)? {
                return Ok(v);
            }
        }
        Ok(0.0)
    }

    /// Whether applying the supply current `u` now contracts the driven
    /// actuator past the set point within the horizon, even though the
    /// controller switches it off at the next sample: the prediction holds
    /// `u` for one sampling period, then 0, on a copy of the state. (The
    /// model's own contraction, not the sensor's reading: the model is the
    /// plant.) A current whose overshoot only a later sample could cause is
    /// left to that sample's decision, so the law is not more timid than it
    /// needs to be.
    pub(super) fn predicts_overshoot(
        &self,
        c: &Control,
        s: &SimState,
        u: f64,
    ) -> Result<bool, SimError> {
        let mut p = *s;
        p.actuators[0].supply_current_a = u;
        let start = p.actuators[0].start_stroke_mm;
        let t0 = s.time_s;
        for j in 1..=c.horizon_steps {
            if j == c.sample_steps + 1 {
                p.actuators[0].supply_current_a = 0.0;
            }
            let (ta, tb) = (t0 + (j - 1) as f64 * self.dt, t0 + j as f64 * self.dt);
            self.physics(&mut p, ta, tb, false, Drive::Held, true)?;
            if start - p.actuators[0].stroke_mm > c.target_at(tb) {
                return Ok(true);
            }
        }
        Ok(false)
    }

    /// The physics of one step `[t0, t1]` (heat, then equilibrium or the
    /// mass-damper sub-steps), against the load with the state's external
    /// force. `last` marks a step of other length than `dt`, whose decays
    /// are computed rather than precomputed; `may_hold` that the previous
    /// equilibrium was against the same load.
    #[inline]
    pub(super) fn physics(
        &self,
        s: &mut SimState,
        t0: f64,
        t1: f64,
        last: bool,
        drive: Drive,
        may_hold: bool,
    ) -> Result<(), SimError> {
        let load = self.load.with_external(s.external_force_n);
        match self.dynamics {
            None => {
                let k = if last {
                    [
                        self.hot[0].model.fiber.thermal.prepare(t1 - t0),
                        self.hot[1].model.fiber.thermal.prepare(t1 - t0),
                    ]
                } else {
                    [self.hot[0].step, self.hot[1].step]
                };
                self.heat(s, t0, t1, k, drive);
                let (x_old, f_old) = (s.actuators[0].stroke_mm, s.actuators[0].force_n);
                self.equilibrium(s, load, may_hold, t1)?;
                let a = &s.actuators[0];
                // Work on the load: pulling force times contraction (trapezoid), N mm -> J.
                s.work_j += 0.5 * (f_old + a.force_n) * (x_old - a.stroke_mm) * 1e-3;
            }
            Some(d) => self.step_dynamic(s, t0, t1, last, d, drive, load)?,
        }
        Ok(())
    }
}
