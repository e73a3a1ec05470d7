//! The stepper: plain state ([`SimState`], `Copy`) advanced by an immutable
//! [`Simulator`] built from a [`Scenario`].
//!
//! Each step does, for every actuator, the exact thermal update of Eq. 3.2
//! over the step (split at current switches, see [`crate::input`]), then
//! finds the mechanical equilibrium at the new temperatures:
//!
//! * **Force load, no mass.** The unknown is the fiber stress `sigma`. For a
//!   trial `sigma` the fiber settles (phase at `T - cm*sigma`, Eq. 3.9;
//!   strain with memory, Eq. 3.14-3.15), which gives the strain and so the
//!   stroke `x` (exact geometry); the residual is
//!   `g(sigma) = 2*Nn*sin(alpha(x))*sigma*s - F_load(x)` (Eq. 4.8). `g` is
//!   continuous and increasing in `sigma`, so the root is unique; it is
//!   bracketed with steps whose sign change is guaranteed by that
//!   monotonicity and refined by Illinois regula falsi.
//! * **Antagonistic pair, no mass.** The unknown is the driven actuator's
//!   stroke `x`, the bias one's is `X - x` with `X` fixed (Fig. 4.7). Each
//!   fiber's stress at its imposed strain is solved with stress-induced
//!   Martensite by the fiber model; the residual `F_a(x) - F_b(X - x)` is
//!   increasing in `x` and bracketed by `[0, X]`.
//! * **With a mass.** `m*x'' = F_load(x) - F_act(x) - c*x'` is integrated by
//!   semi-implicit (symplectic) Euler with the damping taken implicitly, in
//!   sub-steps no longer than `0.1/omega_max`, where `omega_max` bounds the
//!   natural frequency from the stiffest the actuator can be (Austenite
//!   modulus at the largest allowed strain). The thermal update stays exact
//!   on each sub-step.
//!
//! Trial evaluations use the fiber model's pure functions on copies of the
//! state; only the converged state is committed. Nothing allocates in the
//! stepping loop.
//!
//! # Stepping with an external current
//!
//! The controller in the loop (a Python policy, hardware in the loop, an
//! FMU's importer) gives the inputs itself instead of the scenario's
//! schedule:
//!
//! * [`Simulator::step_with_current`]`(s, supply_current_a)` and
//!   [`Simulator::step_with_inputs`]`(s, `[`Inputs`]`)` (the driven
//!   actuator's current, a pair's bias current, an external force on a single
//!   actuator's load) take one step of the run's time grid with the inputs
//!   held over it;
//! * [`Simulator::advance`]`(s, inputs, h_s)` takes a communication step of
//!   any length (FMI `doStep`): grid steps, the last one shortened;
//! * [`Simulator::sample`] reads what a controller measures (time,
//!   contraction, force, temperature, Martensite fraction, resistance, per
//!   actuator);
//! * [`SimState`] is `Copy`: copying it is saving the state (the FMU's get
//!   state), assigning a copy back restoring it (set state);
//!   [`Simulator::initial_state`] is the reset.
//!
//! Every path runs one step function: [`Simulator::step`] looks up the
//! schedule's current over the step and steps with it exactly as
//! `step_with_current` steps with the caller's (only a step across a switch
//! of the schedule is integrated piece by piece, which no single held current
//! can reproduce). Fed the schedule's own currents, the external path gives
//! bit-identical states (tested on the examples). Inputs are checked
//! ([`Simulator::check_inputs`]: currents finite and in
//! `0..=`[`crate::MAX_CURRENT_A`]); an invalid one is an
//! [`SimError::InvalidField`] naming it, never a panic.

//!
//! # Code map
//!
//! * this module: the state types, the compiled [`Simulator`], the initial
//!   state, samples and the run loop;
//! * `load`: the load kinds in one place (force at a stroke, stiffness,
//!   inputs on the load, which equilibrium solves it);
//! * `bracket`: the one bracket-and-solve routine of the equilibria;
//! * `force`, `pair`: the equilibrium of each load kind without mass (its
//!   residual and its bracketing rule);
//! * `dynamics`: the mass-damper sub-steps;
//! * `step`: the step function every path runs, the controller.

mod bracket;
mod dynamics;
mod force;
mod load;
mod pair;
mod step;
pub use load::check_external_force;
pub(crate) use step::check_communication_step;

use smact_actuator::ActuatorModel;
use smact_fiber::{FiberState, StepConstants};

use crate::control::{Control, ControlLaw, PidMemory};
use crate::error::SimError;
use crate::input::Schedule;
use crate::record::{ActuatorSample, RunSummary, Sample, Sink, SummaryTracker};
use crate::scenario::{ResolvedActuator, Scenario};
use dynamics::Dynamics;
use load::Load;

/// The state of one actuator. Plain data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActuatorState {
    /// State of its fibers (all `2*Nn` are alike): thermal, phase and mechanical memory.
    pub fiber: FiberState,
    /// Stroke, mm (extension from the fully contracted length).
    pub stroke_mm: f64,
    /// Pulling force, N.
    pub force_n: f64,
    /// Supply current at the state's time, A.
    pub supply_current_a: f64,
    /// Electrical energy delivered so far to all its fibers, J.
    pub energy_j: f64,
    /// Stroke at t = 0, mm.
    pub start_stroke_mm: f64,
}

/// The state of a whole simulation. Plain data, `Copy` (and so `Clone`):
/// save it, restore it, step copies of it. Copying it is an FMU's get state
/// and assigning a copy back its set state: a restored copy steps on bit for
/// bit as the original did (it holds the solver's hints too).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimState {
    /// Time, s.
    pub time_s: f64,
    /// Steps taken.
    pub step: u64,
    /// The actuators: `[driven, bias]` (the second is unused for a single actuator).
    pub actuators: [ActuatorState; 2],
    /// Velocity of the moving end, mm/s (zero when quasi-static).
    pub velocity_mm_s: f64,
    /// Mechanical work done by the driven actuator on its load so far, J.
    pub work_j: f64,
    /// External force on the moving end held over the last step, N,
    /// extending the driven actuator (it adds to the load); 0 unless given
    /// by [`Simulator::step_with_inputs`] or [`Simulator::advance`].
    pub external_force_n: f64,
    /// Schedule cursor (search hint).
    cursor: usize,
    /// Last secant slope of the equilibrium residual (solver hint).
    slope: f64,
    /// The `pid` controller's integral and last reading (unused otherwise).
    pid: PidMemory,
}

/// Where a step's supply current comes from.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Drive {
    /// The scenario's input schedule (split at switches inside the step).
    Schedule,
    /// The currents in the state's `supply_current_a`, held over the step
    /// (zero-order hold): a controller's, or a caller's.
    Held,
}

/// The inputs a caller holds constant over one step
/// ([`Simulator::step_with_inputs`]) or one communication step
/// ([`Simulator::advance`]). The names are those of the FMU's inputs.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Inputs {
    /// Supply current into the driven actuator, A (`0..=MAX_CURRENT_A`).
    pub supply_current_a: f64,
    /// Supply current into the bias actuator of an antagonistic pair, A
    /// (`0..=MAX_CURRENT_A`; must be 0 for a single actuator). A scheduled
    /// run never heats the bias actuator (0 A).
    pub bias_current_a: f64,
    /// External force on the moving end, N, extending the driven actuator:
    /// it adds to the load's force. Single actuator only (must be 0 for a
    /// pair), and at least `-load.force_n` so that the load never pushes.
    pub external_force_n: f64,
}

impl Inputs {
    /// Only a supply current into the driven actuator, A.
    pub const fn current(supply_current_a: f64) -> Self {
        Inputs {
            supply_current_a,
            bias_current_a: 0.0,
            external_force_n: 0.0,
        }
    }
}

impl From<f64> for Inputs {
    /// [`Inputs::current`].
    fn from(supply_current_a: f64) -> Self {
        Inputs::current(supply_current_a)
    }
}

/// What the stepping loop needs of one actuator, precomputed.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Hot {
    model: ActuatorModel,
    fiber_per_supply: f64,
    fibers: f64,
    resistance_ohm: f64,
    /// Resistance of one fiber in Martensite, ohm (equal to `resistance_ohm`
    /// for a material with one resistance).
    resistance_martensite_ohm: f64,
    max_strain: f64,
    step: StepConstants,
    step_sub: StepConstants,
    factor_min: f64,
}

/// A compiled scenario: immutable, shared by any number of runs.
#[derive(Clone, Debug)]
pub struct Simulator {
    actuators: Vec<ResolvedActuator>,
    hot: [Hot; 2],
    load: Load,
    load_field: &'static str,
    schedule: Schedule,
    dt: f64,
    duration: f64,
    steps: u64,
    dynamics: Option<Dynamics>,
    every: u64,
    motion_threshold_mm: f64,
    settling_band: f64,
    /// The feedback controller, when the input is one.
    control: Option<Control>,
}

/// Force-residual tolerance of the force equilibrium, relative to the load.
pub const FORCE_TOL: f64 = 1e-9;
/// Force-residual tolerance of the pair equilibrium, relative to the force
/// (above the 1e-9 relative accuracy of the fiber model's own stress solve).
pub const PAIR_TOL: f64 = 1e-8;
/// Stroke bracket at which the pair equilibrium stops, mm.
pub const PAIR_X_TOL: f64 = 1e-10;
const MAX_EVALS: u32 = 200;

impl Simulator {
    /// Validates the scenario and compiles it. Fails if the actuator cannot
    /// hold the load even at t = 0.
    pub fn new(scenario: &Scenario) -> Result<Self, SimError> {
        scenario.validate()?;
        if let crate::input::CurrentInput::Table { file: Some(f), .. } = &scenario.input
            && !scenario.input.is_loaded()
        {
            return Err(SimError::invalid(
                "input.file",
                f,
                "the table file must be read into input.time_s and input.current_a by the caller \
                 (the `smact simulate` command does this)",
            ));
        }
        let driven = scenario.actuator.resolve("actuator")?;
        let mut actuators = vec![driven];
        let (load, load_field) = Load::compile(&scenario.load, &mut actuators)?;
        let dt = scenario.time.step_s;
        let make_hot = |a: &ResolvedActuator| {
            let m = a.model;
            Hot {
                model: m,
                fiber_per_supply: m.fiber_current_a(1.0),
                fibers: m.geometry.fibers() as f64,
                resistance_ohm: a.fiber_resistance_ohm,
                resistance_martensite_ohm: a.fiber_resistance_ohm * m.fiber_resistance_at_ohm(1.0)
                    / m.fiber_resistance_ohm(),
                max_strain: a.max_strain,
                step: m.fiber.thermal.prepare(dt),
                step_sub: m.fiber.thermal.prepare(dt),
                factor_min: m.geometry.factor(0.0),
            }
        };
        let mut hot = [
            make_hot(&actuators[0]),
            make_hot(actuators.last().expect("one actuator")),
        ];
        let dynamics = match &scenario.dynamics {
            None => None,
            Some(d) => Some(Dynamics::compile(d, &actuators, &load, dt, &mut hot)?),
        };
        let sim = Simulator {
            actuators,
            hot,
            load,
            load_field,
            schedule: {
                let mut s = scenario.input.schedule(scenario.time.duration_s);
                s.snap_to_grid(dt, scenario.steps(), scenario.time.duration_s);
                s
            },
            dt,
            duration: scenario.time.duration_s,
            steps: scenario.steps(),
            dynamics,
            every: scenario.output.every,
            motion_threshold_mm: scenario.output.motion_threshold_mm,
            settling_band: scenario.output.settling_band,
            control: scenario
                .input
                .controller()
                .map(|c| Control::new(c, scenario.time.step_s)),
        };
        let s0 = sim.initial_state()?;
        if let Some(c) = scenario.input.controller() {
            let reach = sim.reach_mm(&s0)?;
            let target = c.max_target_mm();
            if target > reach {
                return Err(SimError::invalid(
                    "input.target_mm",
                    target,
                    format!(
                        "is beyond the actuator's reach: fully transformed to Austenite against this load \
                         it contracts at most {reach:.4} mm"
                    ),
                ));
            }
        }
        Ok(sim)
    }

    /// The most the driven actuator can contract from the state `s0` against
    /// its load, mm: the equilibrium with its fibers fully Austenite (their
    /// generalised temperature 40/k above the heating branch's midpoint even
    /// at the largest stress allowed, so Rm < e^-40), the bias actuator cold.
    pub fn reach_mm(&self, s0: &SimState) -> Result<f64, SimError> {
        let h = &self.hot[0];
        let ph = &h.model.fiber.phase;
        let sigma_cap = h.model.fiber.mech.ep.max(h.model.fiber.mech.em) * h.max_strain;
        let hot_c = ph.t0_heat_c + 40.0 / ph.k_heat + ph.cm_c_per_mpa * sigma_cap;
        let mut s = *s0;
        s.actuators[0].fiber.temperature_c = hot_c;
        let stroke = self.equilibrium_stroke(&mut s)?;
        Ok(s0.actuators[0].start_stroke_mm - stroke)
    }

    /// The controller's set point at `t`, mm (`None` unless the input is a controller).
    pub fn target_mm_at(&self, t: f64) -> Option<f64> {
        self.control.as_ref().map(|c| c.target_at(t))
    }

    /// The feedback law of the input, if it is a controller.
    pub fn control_law(&self) -> Option<ControlLaw> {
        self.control.as_ref().map(|c| c.law)
    }

    /// The length of the end of the run over which steady-state control
    /// figures are taken, s (`None` unless the input is a controller).
    pub(crate) fn control_window_s(&self) -> Option<f64> {
        self.control.as_ref().map(|c| c.window_s)
    }

    /// Number of actuators (1, or 2 for an antagonistic pair).
    pub fn actuator_count(&self) -> usize {
        self.actuators.len()
    }

    /// The resolved actuators, driven first.
    pub fn actuators(&self) -> &[ResolvedActuator] {
        &self.actuators
    }

    /// Number of steps of a full run.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Time step, s.
    pub fn step_s(&self) -> f64 {
        self.dt
    }

    /// Length of a run, s.
    pub fn duration_s(&self) -> f64 {
        self.duration
    }

    /// Time at the end of step `k` of a full run (the run's time grid:
    /// `k * step_s`, and `duration_s` for the last step).
    #[inline]
    pub fn time_at_step(&self, k: u64) -> f64 {
        crate::scenario::grid_time(k, self.dt, self.steps, self.duration)
    }

    /// Decimation of the time series asked for by the scenario.
    pub fn every(&self) -> u64 {
        self.every
    }

    /// At most the rows a time series of a full run keeps, every `every`-th
    /// step with the first and the last: `steps / every + 2` (what the
    /// front ends bound before keeping or streaming a series).
    pub fn series_rows(&self) -> u64 {
        self.steps / self.every + 2
    }

    /// Sub-steps per step of the mass-damper integration (1 when quasi-static).
    pub fn substeps(&self) -> u32 {
        self.dynamics.map_or(1, |d| d.substeps)
    }

    /// The compiled current input.
    pub fn schedule(&self) -> &Schedule {
        &self.schedule
    }

    /// Contraction that counts as motion, mm, and the settling band (fraction).
    pub fn summary_thresholds(&self) -> (f64, f64) {
        (self.motion_threshold_mm, self.settling_band)
    }

    /// The state at t = 0: fibers at their initial temperature, loaded, in
    /// equilibrium, at rest.
    pub fn initial_state(&self) -> Result<SimState, SimError> {
        let blank = |h: &Hot, t0: f64| ActuatorState {
            fiber: h
                .model
                .fiber
                .state_on_major(t0, smact_fiber::Branch::Heating),
            stroke_mm: 0.0,
            force_n: 0.0,
            supply_current_a: 0.0,
            energy_j: 0.0,
            start_stroke_mm: 0.0,
        };
        let last = self.actuators.len() - 1;
        let mut s = SimState {
            time_s: 0.0,
            step: 0,
            actuators: [
                blank(&self.hot[0], self.actuators[0].initial_temperature_c),
                blank(&self.hot[1], self.actuators[last].initial_temperature_c),
            ],
            velocity_mm_s: 0.0,
            work_j: 0.0,
            external_force_n: 0.0,
            cursor: 0,
            slope: 0.0,
            pid: PidMemory::default(),
        };
        self.load_at_start(&mut s)?;
        for a in s.actuators.iter_mut() {
            a.start_stroke_mm = a.stroke_mm;
        }
        s.actuators[0].supply_current_a = match &self.control {
            None => {
                let mut cursor = 0;
                self.schedule.current_at(&mut cursor, 0.0)
            }
            Some(c) => self.control_decision(c, &mut s)?,
        };
        Ok(s)
    }

    /// The temperature of the hottest fiber of a state beyond the fiber
    /// model's range (above [`smact_fiber::range::MODEL_MAX_C`], over the
    /// scenario's actuators: a pair's both), degC, or `None` within it: the
    /// rule of the stepping front ends' warning (the FMU's `doStep`,
    /// Python's `step` and `advance`), as `smact simulate` warns of a run's
    /// peak.
    pub fn fiber_beyond_model_c(&self, s: &SimState) -> Option<f64> {
        let hottest = s
            .actuators
            .iter()
            .take(self.actuators.len())
            .map(|a| a.fiber.temperature_c)
            .fold(f64::NEG_INFINITY, f64::max);
        (hottest > smact_fiber::range::MODEL_MAX_C).then_some(hottest)
    }

    /// The observable quantities of a state.
    pub fn sample(&self, s: &SimState) -> Sample {
        let mut out = Sample {
            time_s: s.time_s,
            velocity_mm_s: s.velocity_mm_s,
            work_j: s.work_j,
            count: self.actuators.len(),
            actuators: [ActuatorSample::default(); 2],
        };
        for i in 0..self.actuators.len() {
            let h = &self.hot[i];
            let a = &s.actuators[i];
            out.actuators[i] = ActuatorSample {
                supply_current_a: a.supply_current_a,
                fiber_current_a: a.supply_current_a * h.fiber_per_supply,
                temperature_c: a.fiber.temperature_c,
                rm: a.fiber.rm(),
                stress_mpa: a.fiber.stress_mpa,
                strain: a.fiber.strain,
                force_n: a.force_n,
                stroke_mm: a.stroke_mm,
                length_mm: h.model.geometry.length_mm + a.stroke_mm,
                contraction_mm: a.start_stroke_mm - a.stroke_mm,
                energy_j: a.energy_j,
                resistance_ohm: h.model.resistance_at_ohm(a.fiber.rm()),
            };
        }
        out
    }

    /// Runs from the initial state to the end, feeding `sink` and returning
    /// the summary figures (computed from every step, whatever the sink keeps).
    pub fn run<S: Sink>(&self, sink: &mut S) -> Result<RunSummary, SimError> {
        self.run_with_progress(sink, &mut |_, _| {})
    }

    /// [`Simulator::run`] calling `progress(done, total)` every 65536 steps and at the end.
    pub fn run_with_progress<S: Sink>(
        &self,
        sink: &mut S,
        progress: &mut dyn FnMut(u64, u64),
    ) -> Result<RunSummary, SimError> {
        let mut s = self.initial_state()?;
        let mut tracker = SummaryTracker::new(self, &s);
        if sink.wants(0, self.steps) {
            sink.record(&self.sample(&s));
        }
        for k in 1..=self.steps {
            tracker.before_step(&s);
            self.step(&mut s)?;
            tracker.observe(self, &s);
            if sink.wants(k, self.steps) {
                sink.record(&self.sample(&s));
            }
            if k & 0xFFFF == 0 {
                progress(k, self.steps);
            }
        }
        progress(self.steps, self.steps);
        Ok(tracker.finish(self, &s))
    }
}

#[cfg(test)]
mod tests {
    use super::force::stroke_and_factor;
    use super::*;
    use crate::MAX_CURRENT_A;
    use proptest::prelude::*;
    use smact_actuator::ActuatorSpec;

    const EXAMPLES: [(&str, &str); 4] = [
        (
            "constant-force-step",
            include_str!("../../../../examples/constant-force-step.toml"),
        ),
        (
            "spring-pulse-train",
            include_str!("../../../../examples/spring-pulse-train.toml"),
        ),
        (
            "prototype-pair-mass",
            include_str!("../../../../examples/prototype-pair-mass.toml"),
        ),
        (
            "pwm-hold",
            include_str!("../../../../examples/pwm-hold.toml"),
        ),
    ];

    fn sim_of(text: &str, sets: &[&str]) -> Simulator {
        let mut doc = crate::ScenarioDoc::parse(text).unwrap();
        for s in sets {
            doc.set_assignment(s).unwrap();
        }
        Simulator::new(&doc.scenario().unwrap()).unwrap()
    }

    /// `b` (stepped with held currents) with the two fields that only a
    /// scheduled run keeps taken from `a`: the schedule's search cursor (a
    /// hint: `Schedule::seek` finds the same segment from any cursor) and the
    /// driven supply current, which a scheduled state holds as the input's
    /// current at the state's time (the next step's) and a held one as the
    /// current of the step just taken.
    fn as_scheduled(a: &SimState, b: &SimState) -> SimState {
        let mut b = *b;
        b.cursor = a.cursor;
        b.actuators[0].supply_current_a = a.actuators[0].supply_current_a;
        b
    }

    /// The controller in the loop computes what the schedule does: fed the
    /// schedule's own current at each step's start (looked up as the engine
    /// does, `Schedule::current_at`), `step_with_current` gives bit-identical
    /// states to `step` (and so to `run`, which is `step` in a loop) at every
    /// step of four examples: a dead weight, a spring with a pulse train, the
    /// pair with a mass (sub-stepped dynamics), PWM.
    #[test]
    fn stepping_with_the_schedules_current_is_bit_identical() {
        for (name, text) in EXAMPLES {
            let sim = sim_of(text, &[]);
            let mut a = sim.initial_state().unwrap();
            let mut b = a;
            let mut cursor = 0;
            let (t_start, mut t_peak) = (a.actuators[0].fiber.temperature_c, 0.0f64);
            let mut moved = 0.0f64;
            for k in 1..=sim.steps() {
                let i = sim.schedule().current_at(&mut cursor, b.time_s);
                assert_eq!(i, a.actuators[0].supply_current_a, "{name}: step {k}");
                sim.step(&mut a).unwrap();
                sim.step_with_current(&mut b, i).unwrap();
                assert_eq!(b.actuators[0].supply_current_a, i);
                assert_eq!(as_scheduled(&a, &b), a, "{name}: step {k}");
                t_peak = t_peak.max(a.actuators[0].fiber.temperature_c);
                moved =
                    moved.max((a.actuators[0].start_stroke_mm - a.actuators[0].stroke_mm).abs());
            }
            assert_eq!(a.time_s, sim.duration_s(), "{name}");
            // The examples heat and move: the identity is not that of a resting state.
            assert!(t_peak > t_start + 10.0, "{name}: peak {t_peak} degC");
            assert!(moved > 0.0, "{name}");
        }
    }

    /// A communication step of 2.5 steps is two full steps and a half step,
    /// bit for bit, from states in the middle of a transformation (single
    /// actuator, spring, and the pair with a mass and a bias current).
    #[test]
    fn advance_is_full_steps_and_a_shortened_last_one() {
        for (name, text) in EXAMPLES {
            let sim = sim_of(text, &[]);
            let pair = sim.actuator_count() == 2;
            let inputs = Inputs {
                supply_current_a: 7.0,
                bias_current_a: if pair { 1.0 } else { 0.0 },
                external_force_n: 0.0,
            };
            let mut s0 = sim.initial_state().unwrap();
            // Into the transformation (the pulses start at or before 0.05 s).
            for _ in 0..(0.06 / sim.step_s()) as u64 {
                sim.step_with_inputs(&mut s0, inputs).unwrap();
            }
            let dt = sim.step_s();
            let mut b = s0;
            sim.step_with_inputs(&mut b, inputs).unwrap();
            sim.step_with_inputs(&mut b, inputs).unwrap();
            let t2 = b.time_s;
            sim.advance(&mut b, inputs, 0.5 * dt).unwrap();
            // t2 + dt/2 - t0 is exact (Sterbenz: t0 <= t2 + dt/2 <= 2*t0), so
            // t0 + h lands on the very end of b's half step.
            let h = (t2 + 0.5 * dt) - s0.time_s;
            let mut a = s0;
            sim.advance(&mut a, inputs, h).unwrap();
            assert_eq!(a.time_s, t2 + 0.5 * dt, "{name}");
            assert_eq!(a.step, s0.step + 3, "{name}");
            assert_eq!(a, b, "{name}");
            // The half step did something and is not a full one.
            let mut full = s0;
            for _ in 0..3 {
                sim.step_with_inputs(&mut full, inputs).unwrap();
            }
            assert!(full.actuators[0].fiber.temperature_c != a.actuators[0].fiber.temperature_c);
            assert!(a.actuators[0].fiber.temperature_c != s0.actuators[0].fiber.temperature_c);
            // After a shortened step the state is off the grid: the next step is a full
            // `step_s` long.
            let t = a.time_s;
            sim.step_with_inputs(&mut a, inputs).unwrap();
            assert_eq!(a.time_s, t + dt, "{name}");
        }
    }

    /// Communication steps of ten steps each (1 ms, summed with rounding)
    /// stay on the run's grid (`GRID_SNAP`): 200 of them equal 2000
    /// single steps bit for bit.
    #[test]
    fn whole_communication_steps_stay_on_the_grid() {
        let (_, text) = EXAMPLES[0];
        let sim = sim_of(text, &[]);
        let mut a = sim.initial_state().unwrap();
        let mut b = a;
        let h = 10.0 * sim.step_s();
        for c in 1..=200u64 {
            sim.advance(&mut a, Inputs::current(6.0), h).unwrap();
            for _ in 0..10 {
                sim.step_with_current(&mut b, 6.0).unwrap();
            }
            assert_eq!(a, b, "communication step {c}");
        }
        assert!(a.actuators[0].start_stroke_mm - a.actuators[0].stroke_mm > 0.01);
    }

    /// An external force adds to the load exactly: 1 N of load plus 2 N
    /// external is the 3 N scenario, bit for bit, quasi-static and with a
    /// mass.
    #[test]
    fn external_force_adds_to_the_load() {
        let (_, text) = EXAMPLES[0];
        for mass in [None, Some("dynamics.mass_g=10.0")] {
            let extra: Vec<&str> = mass.into_iter().collect();
            let three = sim_of(text, &extra);
            let mut sets = vec!["load.force_n=1.0"];
            sets.extend(&extra);
            let one = sim_of(text, &sets);
            let mut a = three.initial_state().unwrap();
            // The 3 N equilibrium is one of the 1 N scenario with 2 N external.
            let mut b = a;
            b.external_force_n = 2.0;
            let inputs = Inputs {
                supply_current_a: 6.0,
                bias_current_a: 0.0,
                external_force_n: 2.0,
            };
            for k in 0..3000 {
                three.step_with_current(&mut a, 6.0).unwrap();
                one.step_with_inputs(&mut b, inputs).unwrap();
                let mut b0 = b;
                b0.external_force_n = 0.0;
                assert_eq!(b0, a, "{mass:?} step {k}");
            }
            assert!(a.actuators[0].start_stroke_mm - a.actuators[0].stroke_mm > 0.5);
            // Taking the external force away lets the actuator contract
            // further (the previous equilibrium is not kept; with the mass it
            // swings towards the new one, undamped here).
            let before = b.actuators[0].stroke_mm;
            let mut least = before;
            for _ in 0..500 {
                one.step_with_current(&mut b, 6.0).unwrap();
                least = least.min(b.actuators[0].stroke_mm);
            }
            assert!(least < before - 0.01, "{mass:?}: {least} vs {before}");
        }
    }

    /// Bad inputs are errors naming the input and its value; the state is
    /// untouched and nothing panics.
    #[test]
    fn inputs_are_validated() {
        let single = sim_of(EXAMPLES[0].1, &[]);
        let pair = sim_of(EXAMPLES[2].1, &[]);
        let field = |r: Result<(), SimError>| match r {
            Err(SimError::InvalidField { field, value, .. }) => (field, value),
            other => panic!("{other:?}"),
        };
        for (sim, inputs, want) in [
            (&single, Inputs::current(-1.0), ("supply_current_a", "-1")),
            (
                &single,
                Inputs::current(f64::NAN),
                ("supply_current_a", "NaN"),
            ),
            (
                &single,
                Inputs::current(f64::INFINITY),
                ("supply_current_a", "inf"),
            ),
            (
                &single,
                Inputs::current(MAX_CURRENT_A * 1.5),
                ("supply_current_a", "1500"),
            ),
            (
                &single,
                Inputs {
                    bias_current_a: 1.0,
                    ..Inputs::current(1.0)
                },
                ("bias_current_a", "1"),
            ),
            (
                &single,
                Inputs {
                    external_force_n: -3.5,
                    ..Inputs::current(1.0)
                },
                ("external_force_n", "-3.5"),
            ),
            (
                &pair,
                Inputs {
                    bias_current_a: -0.5,
                    ..Inputs::current(1.0)
                },
                ("bias_current_a", "-0.5"),
            ),
            (
                &pair,
                Inputs {
                    external_force_n: 0.1,
                    ..Inputs::current(1.0)
                },
                ("external_force_n", "0.1"),
            ),
        ] {
            let s0 = sim.initial_state().unwrap();
            let mut s = s0;
            let got = field(sim.step_with_inputs(&mut s, inputs));
            assert_eq!((got.0.as_str(), got.1.as_str()), want);
            assert_eq!(s, s0);
            let got = field(sim.advance(&mut s, inputs, sim.step_s()));
            assert_eq!((got.0.as_str(), got.1.as_str()), want);
            assert_eq!(s, s0);
        }
        let mut s = single.initial_state().unwrap();
        assert_eq!(field(single.advance(&mut s, 1.0.into(), -1e-3)).0, "h_s");
        assert_eq!(field(single.advance(&mut s, 1.0.into(), f64::NAN)).0, "h_s");
        // The limits themselves are allowed: 0 A, MAX_CURRENT_A, -load.force_n.
        single.step_with_current(&mut s, 0.0).unwrap();
        let s0 = s;
        single.advance(&mut s, 1.0.into(), 0.0).unwrap();
        assert_eq!(s, s0, "h = 0 does nothing");
        let inputs = Inputs {
            external_force_n: -3.0,
            ..Inputs::current(MAX_CURRENT_A)
        };
        assert!(single.check_inputs(&inputs).is_ok());
        // A huge current drives the fibers far past any allowed state: an
        // error or a state, never a panic.
        let _ = single.step_with_current(&mut s, MAX_CURRENT_A);
    }

    /// Saving a state is copying it: a restored copy replays bit for bit.
    #[test]
    fn a_copied_state_replays_identically() {
        let sim = sim_of(EXAMPLES[2].1, &[]);
        let mut s = sim.initial_state().unwrap();
        for _ in 0..300 {
            sim.step_with_current(&mut s, 7.8).unwrap();
        }
        let saved = s; // `Copy`: the FMU's get state

        let run = |s: &mut SimState| {
            for k in 0..200 {
                sim.step_with_current(s, if k < 100 { 7.8 } else { 0.0 })
                    .unwrap();
            }
            *s
        };
        let first = run(&mut s);
        let mut restored = saved;
        assert_eq!(run(&mut restored), first);
        assert_ne!(first, saved);
    }

    proptest! {
        /// The one-sqrt stroke and factor agree with the actuator crate's
        /// `stroke_for_strain` and `factor` (the definitions), for every preset.
        #[test]
        fn stroke_and_factor_match_the_geometry(eps in 0.0f64..0.06, preset in 0usize..5) {
            let spec = ActuatorSpec::preset(smact_actuator::PRESET_NAMES[preset]).unwrap();
            let g = smact_actuator::Geometry::new(&spec).unwrap();
            let (x, f) = stroke_and_factor(&g, eps);
            let x_ref = g.stroke_for_strain(eps).unwrap();
            // Both are a few flops from the same lengths: rounding only.
            prop_assert!((x - x_ref).abs() <= 1e-12 * (1.0 + x_ref.abs()));
            prop_assert!((f - g.factor(x_ref)).abs() <= 1e-12 * f);
        }
    }
}
