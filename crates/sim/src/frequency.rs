//! Frequency response under cyclic drive: how much stroke an actuator gives,
//! and how late, when its PWM input is switched on and off at a frequency
//! `f`, over a log-spaced range of frequencies (a scenario's
//! `[frequency_response]` table). The question every SMA designer asks of a
//! wire: how fast can it cycle and still move the load far enough? The
//! answer is set by cooling (docs/MODEL-sim.md, "Frequency response").
//!
//! ```toml
//! [input]            # the drive: its frequency_hz is what varies
//! kind = "pwm"
//! amplitude_a = 0.41
//! frequency_hz = 0.1 # replaced at each point
//! duty = 0.5
//!
//! [frequency_response]
//! from_hz = 0.02
//! to_hz = 2.0
//! points = 11        # log-spaced, both ends included
//! settle_s = 20.0    # run before the two measured cycles (default: time.duration_s)
//! required_stroke_mm = 3.0
//! ```
//!
//! At each frequency the scenario runs for `n + 2` whole periods `P = 1/f`,
//! `n = ceil(settle_s f)`, on a grid of `m` steps a period: `m` is
//! `steps_per_cycle` or more (`ceil(P / time.step_s)` when the scenario's
//! step is finer), so that a period starts and ends on a step and the
//! scenario's step is an upper bound. Over the last period (the driven
//! actuator):
//!
//! * contraction and temperature extremes, means; stroke `pp` = max - min
//!   contraction;
//! * the first harmonic of contraction and of temperature (describing
//!   function): with `theta_j = 2 pi (t_j - start_s) / P` at the `m` steps
//!   of the period, `a1 = (2/m) sum y_j cos theta_j`, `b1 = (2/m) sum y_j
//!   sin theta_j` (the trapezoid rule of a periodic function), amplitude
//!   `sqrt(a1^2 + b1^2)` and phase `atan2(b1, a1)` measured against the
//!   drive's own first harmonic, whose phase is `pi * duty` (the middle of
//!   the on-time): `phase_deg` is negative when the response lags, unwrapped
//!   along the frequencies (a jump of more than 180 degrees between
//!   neighbours is taken as a full turn);
//! * mean electrical power, `(E_end - E_start) / P`;
//! * `drift_mm`: the largest change of the lowest or highest contraction
//!   from the period before, which is zero in a periodic steady state (the
//!   settling time was long enough).
//!
//! From the points: `bandwidth_hz`, where the stroke `pp` falls to
//! `1/sqrt(2)` of its value at the lowest frequency (-3 dB: the designer's
//! measure, flat while each half period transforms the wire fully);
//! `harmonic_bandwidth_hz`, the same of the first harmonic (the describing
//! function's, for a controller design: it falls earlier, as the
//! waveform's shape changes before its extremes do); and, given
//! `required_stroke_mm`, `max_frequency_hz`, the highest frequency at which
//! the stroke `pp` is still at least that. Each is interpolated linearly in
//! `log f` between the points that bracket the crossing (the first fall
//! below the level), `None` where the sweep does not cross.
//!
//! Closed loop: a controller tracking a sine set point (`target_mm = {
//! mean_mm, amplitude_mm, frequency_hz }`); each period is a whole number of
//! its samples (the frequency snapped to it), and the tracking gain (first
//! harmonic over the set point's amplitude) gives `tracking_bandwidth_hz`.
//!
//! Check (tests/frequency.rs): a wire that stays linear (the thesis
//! fiber: one resistance, no latent heat, a linear loss) has the closed-form
//! steady temperature ripple of a first-order system under a square wave of
//! power, and a first harmonic `U1 dT / sqrt(1 + (w/a)^2)` lagging by
//! `atan(w/a)`.

use std::f64::consts::PI;

use serde::Deserialize;
use smact_fiber::Range;

use crate::control::{SetPoint, SineSetPoint};
use crate::engine::Simulator;
use crate::error::SimError;
use crate::input::CurrentInput;
use crate::record::{RunSummary, Sample, Sink};
use crate::scenario::{MAX_STEPS, Scenario, ScenarioDoc};

/// Frequencies a response is taken at, Hz: 1e-4 (a period of 2.8 hours) to
/// 1e4 (a period of 0.1 ms, far beyond any SMA wire's thermal bandwidth).
pub const FREQUENCY_RANGE_HZ: Range = Range::new(
    1e-4,
    1e4,
    "Hz",
    "SMA wires cycle at 0.01 to 10 Hz; beyond 1e4 Hz nothing moves",
);

/// Most frequencies of one response.
pub const MAX_POINTS: u32 = 200;

/// Steps per period, at least: 20 resolves a period's extremes to about
/// 1 % of the stroke; 1e5 is far beyond any need.
pub const STEPS_PER_CYCLE_RANGE: Range = Range::new(
    20.0,
    1e5,
    "",
    "the default 200 puts the first harmonic within 1e-4 of its limit",
);

/// Settling time before the measured periods, s.
pub const SETTLE_RANGE_S: Range = Range::new(
    0.0,
    1e6,
    "s",
    "a few thermal time constants: 1 to 100 s for wires of 0.025 to 0.5 mm",
);

/// The `[frequency_response]` table of a scenario, as written.
#[derive(Clone, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrequencyResponseConfig {
    /// Lowest frequency, Hz ([`FREQUENCY_RANGE_HZ`]).
    pub from_hz: f64,
    /// Highest frequency, Hz (above `from_hz`, [`FREQUENCY_RANGE_HZ`]).
    pub to_hz: f64,
    /// Number of frequencies, log-spaced with both ends (2 to
    /// [`MAX_POINTS`]; default 13).
    #[serde(default = "default_points")]
    pub points: u32,
    /// Time run before the two measured periods, s (default: the scenario's
    /// `time.duration_s`; [`SETTLE_RANGE_S`]).
    #[serde(default)]
    pub settle_s: Option<f64>,
    /// Least steps per period (default 200; [`STEPS_PER_CYCLE_RANGE`]).
    #[serde(default = "default_steps_per_cycle")]
    pub steps_per_cycle: u32,
    /// The stroke the application needs (peak-to-peak contraction of the
    /// driven actuator), mm (optional, positive, at most 1e6): the response
    /// reports the highest frequency that still gives it.
    #[serde(default)]
    pub required_stroke_mm: Option<f64>,
}

fn default_points() -> u32 {
    13
}

fn default_steps_per_cycle() -> u32 {
    200
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Wrapper {
    frequency_response: FrequencyResponseConfig,
}

/// What a frequency response drives at each frequency.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Drive {
    /// Open loop: the scenario's PWM (`[input] kind = "pwm"`), its
    /// `frequency_hz` varied; periods counted from its `start_s`; the first
    /// harmonics are measured against the PWM's, whose phase is `pi duty`.
    Pwm {
        /// Current while on, A.
        amplitude_a: f64,
        /// Current while off, A.
        base_a: f64,
        /// Fraction of each period that is on.
        duty: f64,
        /// Start of the modulation, s.
        start_s: f64,
    },
    /// Closed loop: the scenario's controller tracking a sine set point
    /// (`target_mm = { mean_mm, amplitude_mm, frequency_hz }`), its
    /// frequency varied; the first harmonics are measured against the set
    /// point's (a sine: phase `pi/2` from its `start_s`).
    Tracking(SineSetPoint),
}

impl Drive {
    /// The phase origin (s) and the reference phase (rad) the first
    /// harmonics are measured against.
    fn reference(&self) -> (f64, f64) {
        match *self {
            Drive::Pwm { duty, start_s, .. } => (start_s, PI * duty),
            Drive::Tracking(w) => (w.start_s, PI / 2.0),
        }
    }
}

/// A validated frequency response of one scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct FrequencyResponse {
    /// The table as written.
    pub config: FrequencyResponseConfig,
    /// The settling time used, s.
    pub settle_s: f64,
    /// The frequencies, Hz, increasing (for a controller, each snapped to a
    /// period of a whole number of the scenario's steps).
    pub frequencies: Vec<f64>,
    /// What is driven.
    pub drive: Drive,
    nominal: Scenario,
}

/// The time grid of one frequency's run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CycleGrid {
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// Period, s.
    pub period_s: f64,
    /// Steps per period.
    pub steps_per_cycle: u64,
    /// Whole periods run (the settling ones and the two measured).
    pub cycles: u64,
}

impl CycleGrid {
    /// Steps of the run.
    pub fn steps(&self) -> u64 {
        self.steps_per_cycle * self.cycles
    }
}

/// What one frequency's run gives (the driven actuator, over its last period).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CyclePoint {
    /// The grid it was run on.
    pub grid: CycleGrid,
    /// Lowest contraction, mm.
    pub contraction_min_mm: f64,
    /// Highest contraction, mm.
    pub contraction_max_mm: f64,
    /// Mean contraction, mm.
    pub contraction_mean_mm: f64,
    /// First-harmonic amplitude of the contraction, mm.
    pub stroke_amplitude_mm: f64,
    /// Its phase against the drive's first harmonic, degrees (negative: lags).
    pub stroke_phase_deg: f64,
    /// Lowest fiber temperature, degC.
    pub temperature_min_c: f64,
    /// Highest fiber temperature, degC.
    pub temperature_max_c: f64,
    /// Mean fiber temperature, degC.
    pub temperature_mean_c: f64,
    /// First-harmonic amplitude of the temperature, degC.
    pub temperature_amplitude_c: f64,
    /// Its phase against the drive's first harmonic, degrees.
    pub temperature_phase_deg: f64,
    /// Set point amplitude, mm (NaN open loop).
    pub target_amplitude_mm: f64,
    /// RMS of the set point minus the contraction over the period, mm (NaN
    /// open loop).
    pub tracking_rms_error_mm: f64,
    /// Lowest Martensite fraction of the driven fibers.
    pub rm_min: f64,
    /// Highest Martensite fraction of the driven fibers.
    pub rm_max: f64,
    /// Mean electrical power over the period, W.
    pub mean_power_w: f64,
    /// Largest change of the lowest or highest contraction from the period
    /// before, mm (0 in a periodic steady state).
    pub drift_mm: f64,
}

impl CyclePoint {
    /// Stroke: peak-to-peak contraction over the period, mm.
    pub fn stroke_pp_mm(&self) -> f64 {
        self.contraction_max_mm - self.contraction_min_mm
    }

    /// Closed loop: the first harmonic of the contraction over the set
    /// point's amplitude (1: tracked; NaN open loop or for a zero amplitude).
    pub fn tracking_gain(&self) -> f64 {
        if self.target_amplitude_mm > 0.0 {
            self.stroke_amplitude_mm / self.target_amplitude_mm
        } else {
            f64::NAN
        }
    }
}

impl FrequencyResponse {
    /// The document's `[frequency_response]` table, validated against its
    /// scenario; `None` if there is none. The scenario must be driven by
    /// `[input] kind = "pwm"` without `stop_s` or by a controller tracking a
    /// sine, and have no `[sweep]` (a `[monte_carlo]` table beside it is the
    /// caller's: each draw's response, `smact simulate`).
    pub fn from_doc(doc: &ScenarioDoc) -> Result<Option<FrequencyResponse>, SimError> {
        let Some(v) = doc.get("frequency_response") else {
            return Ok(None);
        };
        let toml::Value::Table(t) = v else {
            return Err(SimError::invalid(
                "frequency_response",
                v,
                "must be a table ([frequency_response] with from_hz, to_hz, points)",
            ));
        };
        let mut wrapper = toml::Table::new();
        wrapper.insert("frequency_response".into(), toml::Value::Table(t.clone()));
        let config = smact_fiber::toml_path::from_table::<Wrapper>(&wrapper)
            .map_err(SimError::Parse)?
            .frequency_response;
        let nominal = doc.scenario()?;
        Self::new(config, nominal).map(Some)
    }

    /// Validates `config` against the scenario it varies.
    pub fn new(config: FrequencyResponseConfig, nominal: Scenario) -> Result<Self, SimError> {
        let c = &config;
        let invalid = |f: &str, v: f64, a: String| SimError::invalid(f, v, a);
        FREQUENCY_RANGE_HZ.check("frequency_response.from_hz", c.from_hz, invalid)?;
        FREQUENCY_RANGE_HZ.check("frequency_response.to_hz", c.to_hz, invalid)?;
        if c.to_hz <= c.from_hz {
            return Err(SimError::invalid(
                "frequency_response.to_hz",
                c.to_hz,
                format!("must be above frequency_response.from_hz = {}", c.from_hz),
            ));
        }
        if !(2..=MAX_POINTS).contains(&c.points) {
            return Err(SimError::invalid(
                "frequency_response.points",
                c.points,
                format!("must be a whole number of frequencies from 2 to {MAX_POINTS}"),
            ));
        }
        STEPS_PER_CYCLE_RANGE.check(
            "frequency_response.steps_per_cycle",
            c.steps_per_cycle as f64,
            invalid,
        )?;
        if let Some(s) = c.required_stroke_mm
            && !(s.is_finite() && s > 0.0 && s <= 1e6)
        {
            return Err(SimError::invalid(
                "frequency_response.required_stroke_mm",
                s,
                "must be a positive stroke in mm (at most 1e6)",
            ));
        }
        let settle_s = match c.settle_s {
            Some(s) => SETTLE_RANGE_S.check("frequency_response.settle_s", s, invalid)?,
            None => SETTLE_RANGE_S
                .check("time.duration_s", nominal.time.duration_s, |f, v, a| {
                    SimError::invalid(
                        f,
                        v,
                        format!("{a}; it is the settling time of the frequency response when frequency_response.settle_s is not given"),
                    )
                })?,
        };
        let drive = match &nominal.input {
            CurrentInput::Pwm {
                stop_s: None,
                amplitude_a,
                base_a,
                duty,
                start_s,
                ..
            } => Drive::Pwm {
                amplitude_a: *amplitude_a,
                base_a: *base_a,
                duty: *duty,
                start_s: *start_s,
            },
            CurrentInput::Pwm {
                stop_s: Some(s), ..
            } => {
                return Err(SimError::invalid(
                    "input.stop_s",
                    s,
                    "cannot be given with [frequency_response]: the drive runs to the end of \
                     every run (leave stop_s out)",
                ));
            }
            CurrentInput::Controller(c) => match &c.target_mm {
                SetPoint::Sine(w) => Drive::Tracking(*w),
                _ => {
                    return Err(SimError::invalid(
                        "input.target_mm",
                        "(not a sine)",
                        "must be a sine { mean_mm, amplitude_mm, frequency_hz } with \
                         [frequency_response]: its frequency is what the response varies (a \
                         closed-loop tracking response)",
                    ));
                }
            },
            other => {
                return Err(SimError::invalid(
                    "input.kind",
                    other.kind(),
                    "must be \"pwm\" with [frequency_response] (open loop: its frequency_hz is \
                     what the response varies; amplitude_a, duty, base_a and start_s are kept), \
                     or \"controller\" with a sine target_mm (closed loop)",
                ));
            }
        };
        if nominal.sweep.is_some() {
            return Err(SimError::invalid(
                "frequency_response",
                "(with [sweep])",
                "cannot be combined with a [sweep]: the response is a sweep of \
                 input.frequency_hz itself; vary other fields with --set, one response each",
            ));
        }
        let (lo, hi, n) = (c.from_hz, c.to_hz, c.points);
        let frequencies: Vec<f64> = (0..n)
            .map(|k| {
                if k == 0 {
                    lo
                } else if k == n - 1 {
                    hi
                } else {
                    lo * (hi / lo).powf(k as f64 / (n - 1) as f64)
                }
            })
            .collect();
        let frequencies = match drive {
            Drive::Pwm { .. } => frequencies,
            Drive::Tracking(_) => {
                // The controller's sampling fixes the step, and a periodic
                // response needs the samples to fall at the same instants of
                // every period: each period is a whole number of samples,
                // the frequency snapped to it (within 1/(2 n) of the
                // log-spaced one, n samples a period), and at least
                // steps_per_cycle steps; frequencies that snap to the same
                // period are one.
                let step = nominal.time.step_s;
                let quantum = sample_period_s(&nominal);
                let least = (c.steps_per_cycle as f64 * step / quantum).ceil() * quantum;
                let most = 1.0 / least;
                if c.to_hz > most * (1.0 + 1e-9) {
                    return Err(SimError::invalid(
                        "frequency_response.to_hz",
                        c.to_hz,
                        format!(
                            "must be at most {} Hz with a controller: each period is a whole \
                             number of its samples (sample_s = {} s) and at least \
                             frequency_response.steps_per_cycle = {} steps of time.step_s = {} s; \
                             a lower to_hz, a shorter time.step_s or fewer steps_per_cycle",
                            smact_fiber::range::show(most),
                            smact_fiber::range::show(quantum),
                            c.steps_per_cycle,
                            smact_fiber::range::show(step),
                        ),
                    ));
                }
                let per_sample = (quantum / step).round() as u64;
                let mut periods: Vec<u64> = frequencies
                    .iter()
                    .map(|f| ((1.0 / f / quantum).round() as u64).max(1) * per_sample)
                    .collect();
                periods.dedup();
                periods.iter().map(|&m| 1.0 / (m as f64 * step)).collect()
            }
        };
        let fr = FrequencyResponse {
            config,
            settle_s,
            frequencies,
            drive,
            nominal,
        };
        let total: f64 = (0..fr.frequencies.len())
            .map(|k| fr.grid(k).steps() as f64)
            .sum();
        if total > MAX_STEPS as f64 {
            return Err(SimError::invalid(
                "frequency_response.settle_s / frequency_response.to_hz / frequency_response.points / frequency_response.steps_per_cycle",
                smact_fiber::range::show_count(total),
                format!(
                    "the steps of all the frequencies must be at most {MAX_STEPS:.0e}: a shorter \
                     settle_s, a lower to_hz, fewer points or fewer steps_per_cycle"
                ),
            ));
        }
        Ok(fr)
    }

    /// [`bandwidth`] of this response's points: its required stroke, and its
    /// scenario's `output.motion_threshold_mm` as the least stroke.
    pub fn bandwidth(&self, points: &[CyclePoint]) -> Bandwidth {
        bandwidth(
            points,
            self.config.required_stroke_mm,
            self.nominal.output.motion_threshold_mm,
        )
    }

    /// The same response at half the step, for a step check: twice the
    /// steps a period (at most the range's 1e5) and half the scenario's
    /// `time.step_s` (a controller's `sample_s` is then twice as many steps:
    /// the same samples and the same snapped frequencies).
    pub fn at_half_step(&self) -> Result<FrequencyResponse, SimError> {
        let mut config = self.config.clone();
        config.steps_per_cycle = (2 * config.steps_per_cycle).min(STEPS_PER_CYCLE_RANGE.hi as u32);
        config.settle_s = Some(self.settle_s);
        let mut nominal = self.nominal.clone();
        nominal.time.step_s *= 0.5;
        FrequencyResponse::new(config, nominal)
    }

    /// The scenario the response varies (as written, before any frequency).
    pub fn nominal(&self) -> &Scenario {
        &self.nominal
    }

    /// The time grid of frequency `k`.
    pub fn grid(&self, k: usize) -> CycleGrid {
        let f = self.frequencies[k];
        let step = self.nominal.time.step_s;
        let (period_s, m) = match self.drive {
            Drive::Pwm { .. } => {
                let period_s = 1.0 / f;
                let finest = (period_s / step * (1.0 - 1e-12)).ceil();
                let m = (self.config.steps_per_cycle as f64).max(finest).min(1e12) as u64;
                (period_s, m)
            }
            Drive::Tracking(_) => {
                // Snapped in `new`: the period is m steps exactly.
                let m = ((1.0 / f / step).round() as u64).max(1);
                (m as f64 * step, m)
            }
        };
        let settle = (self.settle_s * f * (1.0 - 1e-12)).ceil().min(1e12) as u64;
        CycleGrid {
            frequency_hz: f,
            period_s,
            steps_per_cycle: m,
            cycles: settle + 2,
        }
    }

    /// The scenario of frequency `k`: the nominal one with the PWM at that
    /// frequency, run for [`CycleGrid::cycles`] periods of
    /// [`CycleGrid::steps_per_cycle`] steps.
    pub fn scenario(&self, k: usize) -> Result<(CycleGrid, Scenario), SimError> {
        let g = self.grid(k);
        let mut s = self.nominal.clone();
        match &mut s.input {
            CurrentInput::Pwm { frequency_hz, .. } => {
                *frequency_hz = g.frequency_hz;
                s.time.step_s = g.period_s / g.steps_per_cycle as f64;
            }
            CurrentInput::Controller(c) => {
                if let SetPoint::Sine(w) = &mut c.target_mm {
                    w.frequency_hz = g.frequency_hz;
                }
                // The controller's window: the measured (last) period.
                c.window_s = g.period_s;
            }
            _ => unreachable!("validated: PWM or a controller"),
        }
        s.time.duration_s = g.period_s * g.cycles as f64;
        s.validate()?;
        Ok((g, s))
    }

    /// Runs frequency `k` (with the caller's `prepare`d scenario, e.g. a
    /// material replaced) and measures its last period.
    pub fn run(
        &self,
        grid: CycleGrid,
        sim: &Simulator,
    ) -> Result<(CyclePoint, RunSummary), SimError> {
        // The grid's whole periods are the run's steps (`scenario` made
        // them so); a simulator of another grid would misplace the periods.
        if sim.steps() != grid.steps() {
            return Err(SimError::invalid(
                "time.step_s",
                sim.step_s(),
                format!(
                    "must be the frequency response's own step, {} s ({} steps of {} periods)",
                    grid.period_s / grid.steps_per_cycle as f64,
                    grid.steps(),
                    grid.cycles
                ),
            ));
        }
        let mut sink = CycleSink::new(grid.steps(), grid.steps_per_cycle);
        let summary = sim.run(&mut sink)?;
        let point = sink.measure(grid, &self.drive);
        Ok((point, summary))
    }
}

impl FrequencyResponse {
    /// The temperatures a constant current would hold the driven fibers at,
    /// degC (`None` for a controller): the PWM's on current at the period's lowest Martensite
    /// fraction (hot) and its base current at the highest (cold), each a
    /// steady state of the thermal model (`ThermalModel::steady_state_rm`:
    /// the loss law and the phase's resistance; no latent heat in a steady
    /// state). A period long enough to be quasi-static reaches both.
    pub fn steady_temperatures(&self, sim: &Simulator, point: &CyclePoint) -> Option<(f64, f64)> {
        let Drive::Pwm {
            amplitude_a: on,
            base_a: base,
            ..
        } = self.drive
        else {
            // A controller's current follows its law: no on and off to hold.
            return None;
        };
        let model = &sim.actuators()[0].model;
        let th = &model.fiber.thermal;
        Some((
            th.steady_state_rm(model.fiber_current_a(on), point.rm_min),
            th.steady_state_rm(model.fiber_current_a(base), point.rm_max),
        ))
    }

    /// How far the period at `point` falls short of the steady temperatures
    /// `(hot, cold)` ([`FrequencyResponse::steady_temperatures`]), as a
    /// fraction of their difference: the larger of `(hot - T_max)` and
    /// `(T_min - cold)` over `hot - cold` (0 when the period reaches both;
    /// 0 when the two are the same temperature).
    pub fn shortfall(point: &CyclePoint, (hot, cold): (f64, f64)) -> f64 {
        let swing = hot - cold;
        if swing.is_nan() || swing <= 0.0 {
            return 0.0;
        }
        ((hot - point.temperature_max_c).max(point.temperature_min_c - cold) / swing).max(0.0)
    }
}

/// The sampling period of the scenario's controller, s (validated: a whole
/// number of steps).
fn sample_period_s(s: &Scenario) -> f64 {
    match &s.input {
        CurrentInput::Controller(c) => c.sample_steps(s.time.step_s) as f64 * s.time.step_s,
        _ => s.time.step_s,
    }
}

/// Keeps the driven actuator's time, contraction, temperature, Martensite
/// fraction and energy at the steps of the last two periods (`2 m + 1`
/// samples: memory independent of the settling time).
struct CycleSink {
    first: u64,
    t: Vec<f64>,
    c: Vec<f64>,
    temp: Vec<f64>,
    rm: Vec<f64>,
    e: Vec<f64>,
}

impl CycleSink {
    fn new(steps: u64, m: u64) -> Self {
        let n = (2 * m + 1) as usize;
        CycleSink {
            first: steps - 2 * m,
            t: Vec::with_capacity(n),
            c: Vec::with_capacity(n),
            temp: Vec::with_capacity(n),
            rm: Vec::with_capacity(n),
            e: Vec::with_capacity(n),
        }
    }

    fn measure(&self, grid: CycleGrid, drive: &Drive) -> CyclePoint {
        let (origin, reference) = drive.reference();
        let m = grid.steps_per_cycle as usize;
        let last = m..=2 * m;
        let range = |v: &[f64]| {
            v.iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
                    (lo.min(x), hi.max(x))
                })
        };
        let (cmin, cmax) = range(&self.c[last.clone()]);
        let (pmin, pmax) = range(&self.c[..=m]);
        let (tmin, tmax) = range(&self.temp[last.clone()]);
        let (rm_min, rm_max) = range(&self.rm[last.clone()]);
        // The m steps of the period (its end is the next period's start).
        let (c_mean, c_amp, c_phase) = harmonic(
            &self.t[m..2 * m],
            &self.c[m..2 * m],
            grid.period_s,
            reference,
            origin,
        );
        let (t_mean, t_amp, t_phase) = harmonic(
            &self.t[m..2 * m],
            &self.temp[m..2 * m],
            grid.period_s,
            reference,
            origin,
        );
        let (target_amplitude_mm, tracking_rms_error_mm) = match drive {
            Drive::Pwm { .. } => (f64::NAN, f64::NAN),
            Drive::Tracking(w) => {
                let w = SineSetPoint {
                    frequency_hz: grid.frequency_hz,
                    ..*w
                };
                let e2: f64 = self.t[m..2 * m]
                    .iter()
                    .zip(&self.c[m..2 * m])
                    .map(|(&t, &c)| (w.at(t) - c).powi(2))
                    .sum();
                (w.amplitude_mm, (e2 / m as f64).sqrt())
            }
        };
        CyclePoint {
            grid,
            contraction_min_mm: cmin,
            contraction_max_mm: cmax,
            contraction_mean_mm: c_mean,
            stroke_amplitude_mm: c_amp,
            stroke_phase_deg: c_phase,
            temperature_min_c: tmin,
            temperature_max_c: tmax,
            temperature_mean_c: t_mean,
            temperature_amplitude_c: t_amp,
            temperature_phase_deg: t_phase,
            target_amplitude_mm,
            tracking_rms_error_mm,
            rm_min,
            rm_max,
            mean_power_w: (self.e[2 * m] - self.e[m]) / grid.period_s,
            drift_mm: (cmin - pmin).abs().max((cmax - pmax).abs()),
        }
    }
}

impl Sink for CycleSink {
    #[inline]
    fn wants(&self, step: u64, _total: u64) -> bool {
        step >= self.first
    }
    fn record(&mut self, s: &Sample) {
        let a = &s.actuators[0];
        self.t.push(s.time_s);
        self.c.push(a.contraction_mm);
        self.temp.push(a.temperature_c);
        self.rm.push(a.rm);
        self.e.push(a.energy_j);
    }
}

/// Mean, first-harmonic amplitude and phase (degrees, in (-180, 180],
/// negative when lagging a reference harmonic `cos(theta - reference)`,
/// `theta = 2 pi (t - start_s) / period_s`; NaN when the amplitude
/// is below 1e-9 of `1 + |mean|`, rounding) of one period sampled at `m`
/// equally spaced times `t` (the period's end left out).
fn harmonic(t: &[f64], y: &[f64], period_s: f64, reference: f64, start_s: f64) -> (f64, f64, f64) {
    let m = y.len() as f64;
    let (mut s0, mut a, mut b) = (0.0, 0.0, 0.0);
    for (&tj, &yj) in t.iter().zip(y) {
        let theta = 2.0 * PI * ((tj - start_s) / period_s).rem_euclid(1.0);
        s0 += yj;
        a += yj * theta.cos();
        b += yj * theta.sin();
    }
    let (a, b) = (2.0 * a / m, 2.0 * b / m);
    let (mean, amp) = (s0 / m, a.hypot(b));
    // No phase of a response that does not oscillate (to the rounding of
    // its mean): atan2 of rounding errors.
    if amp <= 1e-9 * (1.0 + mean.abs()) {
        return (mean, amp, f64::NAN);
    }
    let lag = b.atan2(a) - reference;
    (mean, amp, wrap_deg(-lag.to_degrees()))
}

/// `deg` brought into (-180, 180].
fn wrap_deg(deg: f64) -> f64 {
    let w = (deg + 180.0).rem_euclid(360.0) - 180.0;
    if w == -180.0 { 180.0 } else { w }
}

/// Unwraps a list of phases (degrees) along increasing frequency: a jump of
/// more than 180 degrees between neighbours is taken as a full turn. The
/// first phase is brought into (-270, 90] (a response lags, by up to 270
/// degrees at its lowest frequency). NaN phases (no oscillation) are
/// skipped: the next finite one is unwrapped against the last finite one.
pub fn unwrap_phases(phases: &mut [f64]) {
    let mut prev: Option<f64> = None;
    for p in phases.iter_mut().filter(|p| p.is_finite()) {
        let Some(before) = prev else {
            if *p > 90.0 {
                *p -= 360.0;
            }
            prev = Some(*p);
            continue;
        };
        let prev_p = before;
        while *p - prev_p > 180.0 {
            *p -= 360.0;
        }
        while *p - prev_p < -180.0 {
            *p += 360.0;
        }
        prev = Some(*p);
    }
}

/// The frequency where `y` first falls from at least `level` to below it,
/// interpolated linearly in `log f` between the bracketing points; `None`
/// when `y[0]` is already below or `y` never falls below. `f` increasing.
///
/// ```
/// use smact_sim::frequency::first_fall;
/// // y = 1, 0.5 at 1 and 100 Hz: 0.75 is crossed half-way in log f, at 10 Hz.
/// let f = first_fall(&[1.0, 100.0], &[1.0, 0.5], 0.75).unwrap();
/// assert!((f - 10.0).abs() < 1e-12);
/// ```
pub fn first_fall(f: &[f64], y: &[f64], level: f64) -> Option<f64> {
    if y.first().is_none_or(|&y0| y0.is_nan() || y0 < level) {
        return None;
    }
    let k = (1..y.len()).find(|&k| y[k] < level)?;
    let (y0, y1) = (y[k - 1], y[k]);
    let (l0, l1) = (f[k - 1].ln(), f[k].ln());
    let w = (y0 - level) / (y0 - y1);
    if w <= 0.0 {
        return Some(f[k - 1]);
    }
    Some((l0 + w * (l1 - l0)).exp())
}

/// The -3 dB frequencies of the stroke and of its first harmonic, each
/// relative to the lowest frequency's, and (with a required stroke) the
/// highest frequency that still gives it: see the module docs.
///
/// `moves_mm` is the least stroke that counts as motion (the scenario's
/// `output.motion_threshold_mm`): below it at the lowest frequency nothing
/// moves, and the stroke bandwidths are undefined (rounding noise would
/// otherwise fall by 3 dB somewhere).
pub fn bandwidth(
    points: &[CyclePoint],
    required_stroke_mm: Option<f64>,
    moves_mm: f64,
) -> Bandwidth {
    let f: Vec<f64> = points.iter().map(|p| p.grid.frequency_hz).collect();
    let amp: Vec<f64> = points.iter().map(|p| p.stroke_amplitude_mm).collect();
    let pp: Vec<f64> = points.iter().map(CyclePoint::stroke_pp_mm).collect();
    let moves = pp.first().is_some_and(|&p| p >= moves_mm);
    let at_3db = |y: &[f64]| {
        let y0 = y.first().copied().unwrap_or(f64::NAN);
        // Nothing moves at the lowest frequency: no bandwidth to speak of.
        if moves && y0 > 0.0 {
            first_fall(&f, y, y0 / 2f64.sqrt())
        } else {
            None
        }
    };
    let gain: Vec<f64> = points.iter().map(CyclePoint::tracking_gain).collect();
    let tracking = gain.first().is_some_and(|g| !g.is_nan());
    Bandwidth {
        bandwidth_hz: at_3db(&pp),
        harmonic_bandwidth_hz: at_3db(&amp),
        tracking_bandwidth_hz: if tracking {
            first_fall(&f, &gain, 1.0 / 2f64.sqrt())
        } else {
            None
        },
        max_frequency_hz: required_stroke_mm.and_then(|r| first_fall(&f, &pp, r)),
        required_met_at_lowest: required_stroke_mm.map(|r| pp.first().is_some_and(|&p| p >= r)),
    }
}

/// What [`bandwidth`] finds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bandwidth {
    /// Where the stroke (peak to peak) is 1/sqrt(2) of the lowest
    /// frequency's, Hz (`None`: not within the sweep, or no stroke at all).
    pub bandwidth_hz: Option<f64>,
    /// Where the stroke's first harmonic is 1/sqrt(2) of the lowest
    /// frequency's, Hz (the describing function's -3 dB point).
    pub harmonic_bandwidth_hz: Option<f64>,
    /// Closed loop: where the tracking gain (the contraction's first
    /// harmonic over the set point's amplitude) falls below 1/sqrt(2), Hz
    /// (-3 dB of perfect tracking; `None` open loop or not within the sweep).
    pub tracking_bandwidth_hz: Option<f64>,
    /// The highest frequency with a stroke of at least the required one, Hz
    /// (`None`: no requirement, not met at the lowest frequency, or met at
    /// every frequency of the sweep).
    pub max_frequency_hz: Option<f64>,
    /// With a requirement: whether the lowest frequency meets it.
    pub required_met_at_lowest: Option<bool>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_harmonic_of_a_cosine_by_hand() {
        // y = 2 + 3 cos(theta - 0.5 + pi/4 ... ): take a drive of duty 0.25,
        // whose first harmonic peaks at theta = pi/4; a response
        // y = 2 + 3 cos(theta - pi/4 - 0.5) lags it by 0.5 rad = 28.6479 deg.
        // Sampled at 64 points the sums are exact to rounding (a pure
        // harmonic), so within 1e-12.
        let (p, m, start) = (0.5, 64, 0.125);
        let t: Vec<f64> = (0..m)
            .map(|j| start + 3.0 * p + j as f64 * p / m as f64)
            .collect();
        let y: Vec<f64> = t
            .iter()
            .map(|&tj| {
                let th = 2.0 * PI * (tj - start) / p;
                2.0 + 3.0 * (th - PI / 4.0 - 0.5).cos()
            })
            .collect();
        let (mean, amp, phase) = harmonic(&t, &y, p, PI * 0.25, start);
        assert!((mean - 2.0).abs() < 1e-12, "{mean}");
        assert!((amp - 3.0).abs() < 1e-12, "{amp}");
        assert!((phase + 0.5f64.to_degrees()).abs() < 1e-10, "{phase}");
    }

    #[test]
    fn phases_unwrap_across_the_half_turn() {
        // -170, then 175 (really -185), then 150 (really -210).
        let mut p = [-170.0, 175.0, 150.0];
        unwrap_phases(&mut p);
        assert_eq!(p, [-170.0, -185.0, -210.0]);
        // A first phase above 90 degrees is a lag of more than 270.
        let mut q = [100.0];
        unwrap_phases(&mut q);
        assert_eq!(q, [-260.0]);
        // Undefined phases are passed over.
        let mut r = [-170.0, f64::NAN, 175.0];
        unwrap_phases(&mut r);
        assert_eq!((r[0], r[2]), (-170.0, -185.0));
        assert!(r[1].is_nan());
        assert_eq!(wrap_deg(-180.0), 180.0);
        assert_eq!(wrap_deg(540.0 + 30.0), -150.0);
    }

    #[test]
    fn first_fall_needs_a_start_at_or_above_the_level() {
        assert_eq!(first_fall(&[1.0, 10.0], &[0.5, 0.4], 0.6), None);
        assert_eq!(first_fall(&[1.0, 10.0], &[1.0, 0.9], 0.6), None);
        assert_eq!(first_fall(&[1.0, 10.0], &[f64::NAN, 0.1], 0.6), None);
        // Equal to the level at the first point, below at the second: the
        // crossing is at the first point (w = 0).
        assert_eq!(first_fall(&[2.0, 20.0], &[0.6, 0.1], 0.6), Some(2.0));
    }
}
