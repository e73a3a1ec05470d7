//! # smact-sim: SMA actuators in time
//!
//! Thesis Section 4.4 (Fig. 4.7-4.9) and the future work of Chapter 6: how a
//! woven tension actuator moves when driven by current, against the load it
//! really meets.
//!
//! * [`CurrentInput`]: supply-current waveforms (steps, pulses, pulse
//!   trains, PWM, piecewise-linear, tables), divided among parallel fibers.
//! * Loads ([`LoadConfig`]): a constant force, a linear spring with preload
//!   (the disks' preloading springs), an antagonistic second actuator
//!   (Fig. 4.7), optionally with a mass and damper ([`DynamicsConfig`]).
//! * [`Scenario`] (plain configuration, TOML) -> [`Simulator`] (compiled,
//!   immutable) which steps a [`SimState`] (plain `Copy` data) and writes
//!   [`Sample`]s into a caller's [`Sink`]; a run returns a [`RunSummary`]
//!   (lag, rise time, peak, settling, energy, net and output work, efficiency).
//! * Closed-loop control ([`ControllerConfig`], `[input] kind = "controller"`):
//!   the thesis's future work (Chapter 6), a two-stage switching law, a
//!   predictive law that steps copies of the state ahead to switch before an
//!   overshoot, and a PID law with a continuous current and anti-windup;
//!   [`ControlSummary`] gives the limit cycle, RMS error, overshoot and
//!   settling.
//! * The controller in the loop: [`Simulator::step_with_current`],
//!   [`Simulator::step_with_inputs`] and [`Simulator::advance`] step with
//!   the caller's currents (and an external force) instead of the schedule,
//!   with the same physics, bit for bit (see the engine's docs and
//!   docs/MODEL-sim.md, "Stepping with an external current").
//! * [`Batch`]: many actuators (lanes, each its own simulator and state)
//!   stepped in lockstep on one time grid, with per-lane inputs, in parallel;
//!   each lane bit-identical to its simulator stepped alone.
//! * [`monte_carlo`]: tolerance analysis, the `[monte_carlo]` table of a
//!   scenario (distributions of any numeric field, per-run seeding, percentiles).
//! * [`frequency`]: the frequency response under PWM, the
//!   `[frequency_response]` table (stroke, first harmonic and phase per
//!   frequency; the -3 dB bandwidth; the highest frequency giving a stroke).
//! * [`thesis`]: the prototype pair's open-loop pulse experiments.
//!
//! Units: mm, N, MPa, s, A, degC, J. Forces pull (positive magnitudes).
//!
//! ```
//! use smact_sim::{Recorder, Scenario, Simulator};
//! let scenario = Scenario::from_toml_str(r#"
//!     [actuator]
//!     preset = "thesis-prototype"
//!     [load]
//!     kind = "constant-force"
//!     force_n = 3.0
//!     [input]
//!     kind = "step"
//!     amplitude_a = 6.0
//!     [time]
//!     duration_s = 1.0
//!     step_s = 1e-3
//! "#)?;
//! let sim = Simulator::new(&scenario)?;
//! let mut rec = Recorder::new(10, sim.steps());
//! let summary = sim.run(&mut rec)?;
//! // 0.5 A per fiber heats past As: after a lag the 3 N weight is lifted.
//! assert!(summary.lag_s.unwrap() > 0.0 && summary.peak_contraction_mm > 0.5);
//! # Ok::<(), smact_sim::SimError>(())
//! ```

#![warn(missing_docs)]

mod batch;
mod control;
mod engine;
mod error;
pub mod frequency;
mod input;
pub mod monte_carlo;
mod record;
mod scenario;
pub mod thesis;

pub use batch::{BLOCK_LANES, Batch, MAX_LANES, check_lane_count, check_lane_index};
pub use control::{
    ControlLaw, ControllerConfig, MAX_GAIN, MAX_HORIZON_STEPS, MAX_NOISE_MM,
    PREDICTIONS_PER_SAMPLE, SetPoint, SineSetPoint,
};
pub use engine::{
    ActuatorState, FORCE_TOL, Inputs, PAIR_TOL, PAIR_X_TOL, SimState, Simulator,
    check_external_force,
};
pub use error::SimError;
pub use input::{
    CurrentInput, GRID_SNAP, MAX_CURRENT_A, MAX_SEGMENTS, Schedule, Segment, ThermalStep,
    check_current,
};
pub use record::{
    ActuatorField, ActuatorSample, ControlSummary, NullSink, Recorder, RunSummary, Sample, Sink,
};
pub use scenario::{
    ActuatorConfig, DynamicsConfig, LoadConfig, MAX_LOAD_NUMBER, MAX_STEPS, OutputConfig,
    ResolvedActuator, Scenario, ScenarioDoc, SweepConfig, TimeConfig,
};
