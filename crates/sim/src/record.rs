//! Outputs of a run: the observable [`Sample`] of each kept step, the
//! [`Sink`] that receives them (decimation is the sink's choice), and the
//! summary figures of the response ([`RunSummary`]).
//!
//! Summary definitions (all for the driven actuator; contraction is its
//! shortening since t = 0, positive when it pulls in):
//! * **lag**: from the moment the supply current first becomes non-zero until
//!   the contraction first reaches `motion_threshold_mm` (0.01 mm by
//!   default), interpolated between steps. The thesis explains it as the time
//!   to reach As (Section 4.4).
//! * **peak contraction** and its time.
//! * **rise time**: between the first crossings of 10 % and 90 % of the peak.
//! * **settling time**: from current on until the contraction stays within
//!   `settling_band` (2 %) of the peak of its final value.
//! * **energy**: electrical, `sum over fibers of R*int(i^2 dt)`, J.
//! * **work**: the net work `int F d(contraction)` done by the driven
//!   actuator on its load, J (a cycle that returns to its start does none:
//!   the load gives back on the way out what the wire gave it on the way in).
//! * **output work**: the positive part of that integral, summed step by
//!   step (`sum of max(0, dW)`): the work the actuator does while it
//!   contracts against its load, which a lifted weight, a wound spring or a
//!   driven mechanism receives, J. For a contraction that rises from its
//!   lowest point to its peak and falls back under a dead weight `F`, it is
//!   `F` times that rise.
//! * **efficiency** = output work / energy: what the SMA engineer calls the
//!   actuator's efficiency (of the order of 1 % for a NiTi wire).
//!
//! For a controlled run ([`ControlSummary`], error = set point - contraction):
//! * **limit cycle**: peak-to-peak contraction over the last `window_s` of the run.
//! * **RMS error** over the whole run and over the window (trapezoid in time).
//! * **overshoot**: the largest `contraction - set point` of the run (0 if never above).
//! * **settling time**: from t = 0 until the error stays within `settling_band`
//!   times the final set point (or `motion_threshold_mm` if that is 0) to the end.
//! * **switches**: how often the supply current changed; **mean power** over the window.

use serde::Serialize;

use crate::engine::{SimState, Simulator};

/// The observables of one actuator at one time.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct ActuatorSample {
    /// Supply current into the actuator, A.
    pub supply_current_a: f64,
    /// Current in one fiber, A.
    pub fiber_current_a: f64,
    /// Fiber temperature, degC.
    pub temperature_c: f64,
    /// Martensite fraction.
    pub rm: f64,
    /// Fiber stress, MPa.
    pub stress_mpa: f64,
    /// Fiber strain (from the memorised length).
    pub strain: f64,
    /// Pulling force of the actuator, N.
    pub force_n: f64,
    /// Stroke: extension from the fully contracted length, mm.
    pub stroke_mm: f64,
    /// Length of the actuator (position of its moving end from its fixed end), mm.
    pub length_mm: f64,
    /// Contraction since t = 0, mm (positive when shorter).
    pub contraction_mm: f64,
    /// Electrical energy delivered so far, J.
    pub energy_j: f64,
    /// Resistance between the actuator's terminals at the fibers' present
    /// phase mixture, ohm: what a self-sensing controller measures.
    pub resistance_ohm: f64,
}

/// A figure of an [`ActuatorSample`]: its key (the field's name, unit
/// included) and how it is read.
pub type ActuatorField = (&'static str, fn(&ActuatorSample) -> f64);

impl ActuatorSample {
    /// Every figure of an actuator's sample, in the struct's order: the one
    /// list of names beside their values that the front ends' columns are
    /// drawn from (the CLI's time series, Python's arrays), so a name cannot
    /// drift from its value.
    ///
    /// ```
    /// use smact_sim::ActuatorSample;
    /// let s = ActuatorSample { rm: 0.25, ..Default::default() };
    /// let (name, get) = ActuatorSample::FIELDS[3];
    /// assert_eq!((name, get(&s)), ("rm", 0.25));
    /// ```
    pub const FIELDS: [ActuatorField; 12] = [
        ("supply_current_a", |a| a.supply_current_a),
        ("fiber_current_a", |a| a.fiber_current_a),
        ("temperature_c", |a| a.temperature_c),
        ("rm", |a| a.rm),
        ("stress_mpa", |a| a.stress_mpa),
        ("strain", |a| a.strain),
        ("force_n", |a| a.force_n),
        ("stroke_mm", |a| a.stroke_mm),
        ("length_mm", |a| a.length_mm),
        ("contraction_mm", |a| a.contraction_mm),
        ("energy_j", |a| a.energy_j),
        ("resistance_ohm", |a| a.resistance_ohm),
    ];
}

/// The observables of the whole system at one time.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    /// Time, s.
    pub time_s: f64,
    /// Velocity of the moving end (extension rate of the driven actuator), mm/s.
    pub velocity_mm_s: f64,
    /// Work done by the driven actuator so far, J.
    pub work_j: f64,
    /// Number of actuators in `actuators` that are in use.
    pub count: usize,
    /// `[driven, bias]`.
    pub actuators: [ActuatorSample; 2],
}

impl Sample {
    /// The actuators in use.
    pub fn actuators(&self) -> &[ActuatorSample] {
        &self.actuators[..self.count]
    }
}

/// Receives the samples of a run. `wants` is asked before a sample is built,
/// so a decimating sink costs nothing on the steps it skips.
pub trait Sink {
    /// Whether the sample of step `step` (0 is the initial state, `total` the last) is wanted.
    #[inline]
    fn wants(&self, _step: u64, _total: u64) -> bool {
        true
    }
    /// Takes one sample.
    fn record(&mut self, sample: &Sample);
}

/// Keeps nothing (for benchmarks and summary-only runs).
#[derive(Clone, Copy, Debug, Default)]
pub struct NullSink;

impl Sink for NullSink {
    #[inline]
    fn wants(&self, _step: u64, _total: u64) -> bool {
        false
    }
    fn record(&mut self, _sample: &Sample) {}
}

/// Keeps every `every`-th sample, and always the first and the last.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Recorder {
    /// Decimation.
    pub every: u64,
    /// The samples kept.
    pub samples: Vec<Sample>,
}

impl Recorder {
    /// A recorder for a run of `steps` steps, with its memory reserved up front.
    pub fn new(every: u64, steps: u64) -> Self {
        let every = every.max(1);
        let n = (steps / every + 2).min(50_000_000) as usize;
        Recorder {
            every,
            samples: Vec::with_capacity(n),
        }
    }

    /// Whether step `step` of a run of `total` steps is kept when every
    /// `every`-th sample is (`every` >= 1): the multiples of `every`, and
    /// always the first (0) and the last. The one rule of a decimated
    /// series, for the recorder and for any sink that keeps what it would.
    #[inline]
    pub fn keeps(step: u64, total: u64, every: u64) -> bool {
        step % every == 0 || step == total
    }
}

impl Sink for Recorder {
    #[inline]
    fn wants(&self, step: u64, total: u64) -> bool {
        Recorder::keeps(step, total, self.every)
    }
    fn record(&mut self, sample: &Sample) {
        self.samples.push(*sample);
    }
}

impl<S: Sink + ?Sized> Sink for &mut S {
    #[inline]
    fn wants(&self, step: u64, total: u64) -> bool {
        (**self).wants(step, total)
    }
    fn record(&mut self, sample: &Sample) {
        (**self).record(sample)
    }
}

/// Summary figures of a run (see the module docs for the definitions).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunSummary {
    /// Steps taken.
    pub steps: u64,
    /// Time step, s.
    pub step_s: f64,
    /// Length of the run, s.
    pub duration_s: f64,
    /// When the supply current first became non-zero, s.
    pub current_on_s: Option<f64>,
    /// Lag before motion, s.
    pub lag_s: Option<f64>,
    /// Rise time, 10 % to 90 % of the peak contraction, s.
    pub rise_time_s: Option<f64>,
    /// Largest contraction (signed: negative if the actuator only extended), mm.
    pub peak_contraction_mm: f64,
    /// Time of the peak, s.
    pub peak_time_s: f64,
    /// Contraction at the end, mm.
    pub final_contraction_mm: f64,
    /// Settling time from current on, s.
    pub settling_time_s: Option<f64>,
    /// Highest fiber temperature of the driven actuator, degC.
    pub peak_temperature_c: f64,
    /// Largest fiber stress of the driven actuator over the run (every step), MPa.
    pub peak_stress_mpa: f64,
    /// Largest fiber strain of the driven actuator over the run (every step).
    pub peak_fiber_strain: f64,
    /// Lowest Martensite fraction of the driven actuator.
    pub min_rm: f64,
    /// Electrical energy delivered to all fibers, J.
    pub energy_j: f64,
    /// Net mechanical work done by the driven actuator on its load, J
    /// (zero for a cycle that returns to its start).
    pub work_j: f64,
    /// Output work: the work the driven actuator does while it contracts
    /// against its load (the positive part of the work, step by step), J.
    pub work_out_j: f64,
    /// Output work over electrical energy (`work_out_j / energy_j`).
    pub efficiency: Option<f64>,
    /// Contraction that counted as motion, mm.
    pub motion_threshold_mm: f64,
    /// Settling band, fraction of the peak.
    pub settling_band: f64,
    /// Closed-loop figures, when the input is a controller.
    pub control: Option<ControlSummary>,
}

/// Summary figures of a closed-loop run (see the module docs). Contraction
/// and set point are those of the driven actuator, mm.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ControlSummary {
    /// Feedback law (`switching`, `predictive`).
    pub law: &'static str,
    /// Length of the steady-state window at the end of the run, s.
    pub window_s: f64,
    /// Peak-to-peak contraction over the window (the limit-cycle amplitude), mm.
    pub limit_cycle_pp_mm: f64,
    /// Lowest and highest contraction over the window, mm.
    pub window_min_mm: f64,
    /// Highest contraction over the window, mm.
    pub window_max_mm: f64,
    /// RMS of the error over the whole run, mm.
    pub rms_error_mm: f64,
    /// RMS of the error over the window, mm.
    pub steady_rms_error_mm: f64,
    /// Largest contraction beyond the set point, mm (0 if never beyond).
    pub overshoot_mm: f64,
    /// Tolerance of the settling time, mm.
    pub settling_tol_mm: f64,
    /// Time from t = 0 after which the error stays within the tolerance, s
    /// (`None` if it is outside at the end: a limit cycle larger than the tolerance).
    pub settling_time_s: Option<f64>,
    /// Changes of the supply current over the run.
    pub current_switches: u64,
    /// Changes of the supply current within the window.
    pub window_switches: u64,
    /// Mean electrical power over the window, W.
    pub window_power_w: f64,
}

/// Streams the closed-loop figures (every step, no allocation).
struct ControlTracker {
    window_start: f64,
    window_s: f64,
    prev_e2: f64,
    sum_e2: f64,
    window_e2: f64,
    window_min: f64,
    window_max: f64,
    overshoot: f64,
    settling_tol: f64,
    inside_since: Option<f64>,
    switches: u64,
    window_switches: u64,
    prev_current: f64,
    window_energy0: f64,
}

/// One block of consecutive steps of a run: the state before its first
/// step (a checkpoint to replay it from) and the range of the contraction
/// over its steps.
#[derive(Clone, Copy)]
struct Block {
    start: SimState,
    lo: f64,
    hi: f64,
}

/// Streams the summary figures during a run, in memory independent of the
/// run's length. The lag, the peak and the extremes are tracked at every
/// step. Rise and settling need the final peak and final value, known only
/// at the end: the run is cut into at most [`MAX_BLOCKS`] blocks of steps,
/// each remembered by its checkpoint state and its contraction range; at the
/// end the block that holds a crossing is found from the ranges and replayed
/// from its checkpoint (the stepping is deterministic, so the replay gives
/// the run's states bit for bit), which gives the same crossings as a scan
/// of every step of the trajectory.
pub(crate) struct SummaryTracker {
    t_on: Option<f64>,
    threshold: f64,
    band: f64,
    start: f64,
    prev: (f64, f64),
    lag: Option<f64>,
    peak: (f64, f64),
    peak_temp: f64,
    peak_stress: f64,
    peak_strain: f64,
    min_rm: f64,
    /// The net work at the last step, J.
    work_prev: f64,
    /// The sum of the steps' positive work, J.
    work_out: f64,
    block_steps: u64,
    blocks: Vec<Block>,
    control: Option<ControlTracker>,
}

/// Most blocks a run is cut into (each holds a state of a few hundred bytes).
pub(crate) const MAX_BLOCKS: u64 = 4096;
/// Fewest steps per block (so that short runs do not copy their state at every step).
const MIN_BLOCK_STEPS: u64 = 16;

impl SummaryTracker {
    pub(crate) fn new(sim: &Simulator, s: &SimState) -> Self {
        let (threshold, band) = sim.summary_thresholds();
        let block_steps = sim.steps().div_ceil(MAX_BLOCKS).max(MIN_BLOCK_STEPS);
        let blocks = Vec::with_capacity(sim.steps().div_ceil(block_steps).max(1) as usize);
        let a = &s.actuators[0];
        let control = sim.control_window_s().map(|w| {
            let e = sim.target_mm_at(s.time_s).unwrap_or(0.0);
            let final_target = sim.target_mm_at(sim.duration_s()).unwrap_or(0.0);
            let settling_tol = if final_target > 0.0 {
                band * final_target
            } else {
                threshold
            };
            ControlTracker {
                window_start: (sim.duration_s() - w).max(0.0),
                window_s: w.min(sim.duration_s()),
                prev_e2: e * e,
                sum_e2: 0.0,
                window_e2: 0.0,
                window_min: f64::INFINITY,
                window_max: f64::NEG_INFINITY,
                overshoot: 0.0,
                settling_tol,
                inside_since: (e.abs() <= settling_tol).then_some(s.time_s),
                switches: 0,
                window_switches: 0,
                prev_current: a.supply_current_a,
                window_energy0: a.energy_j,
            }
        });
        let t_on = match control {
            // A controller's current is not known in advance: on from the
            // first sample that turns it on.
            Some(_) => (a.supply_current_a != 0.0).then_some(s.time_s),
            None => sim.schedule().first_on_s(),
        };
        SummaryTracker {
            t_on,
            threshold,
            band,
            start: a.start_stroke_mm,
            prev: (s.time_s, 0.0),
            lag: None,
            peak: (0.0, s.time_s),
            peak_temp: a.fiber.temperature_c,
            peak_stress: a.fiber.stress_mpa,
            peak_strain: a.fiber.strain,
            min_rm: a.fiber.rm(),
            work_prev: s.work_j,
            work_out: 0.0,
            block_steps,
            blocks,
            control,
        }
    }

    /// To be called with the state before each step (`s.step` steps taken so
    /// far): opens a block when one starts there.
    #[inline]
    pub(crate) fn before_step(&mut self, s: &SimState) {
        if s.step % self.block_steps == 0 {
            self.blocks.push(Block {
                start: *s,
                lo: f64::INFINITY,
                hi: f64::NEG_INFINITY,
            });
        }
    }

    #[inline]
    pub(crate) fn observe(&mut self, sim: &Simulator, s: &SimState) {
        let a = &s.actuators[0];
        let c = self.start - a.stroke_mm;
        let t = s.time_s;
        if self.lag.is_none()
            && let Some(t_on) = self.t_on
            && t > t_on
            && c.abs() >= self.threshold
        {
            let (tp, cp) = self.prev;
            let frac = ((self.threshold - cp.abs()) / (c.abs() - cp.abs())).clamp(0.0, 1.0);
            let t_cross = (tp + frac * (t - tp)).max(t_on);
            self.lag = Some(t_cross - t_on);
        }
        if c.abs() > self.peak.0.abs() {
            self.peak = (c, t);
        }
        self.peak_temp = self.peak_temp.max(a.fiber.temperature_c);
        self.peak_stress = self.peak_stress.max(a.fiber.stress_mpa);
        self.peak_strain = self.peak_strain.max(a.fiber.strain);
        self.min_rm = self.min_rm.min(a.fiber.rm());
        // Work the actuator gave its load over this step (its own sign: the
        // load giving work back to the fiber is not output).
        self.work_out += (s.work_j - self.work_prev).max(0.0);
        self.work_prev = s.work_j;
        if let Some(b) = self.blocks.last_mut() {
            b.lo = b.lo.min(c);
            b.hi = b.hi.max(c);
        }
        if let Some(k) = &mut self.control {
            let i = a.supply_current_a;
            if self.t_on.is_none() && i != 0.0 {
                self.t_on = Some(t);
            }
            let target = sim.target_mm_at(t).unwrap_or(0.0);
            k.observe(target, t, self.prev.0, c, i, a.energy_j);
        }
        self.prev = (t, c);
    }

    /// The trajectory's points `(time, contraction)` of block `k`'s steps,
    /// replayed from its checkpoint, preceded by the point before them;
    /// `extra` more steps beyond the block (the run's own, where it has them).
    fn replay(
        &self,
        sim: &Simulator,
        k: usize,
        extra: u64,
        mut visit: impl FnMut((f64, f64), (f64, f64)) -> bool,
    ) {
        let b = &self.blocks[k];
        let mut s = b.start;
        // The initial point is at contraction 0 (see `new`).
        let mut prev = if s.step == 0 {
            (s.time_s, 0.0)
        } else {
            (s.time_s, self.start - s.actuators[0].stroke_mm)
        };
        let end = ((k as u64 + 1) * self.block_steps + extra).min(sim.steps());
        while s.step < end {
            if sim.step(&mut s).is_err() {
                return;
            }
            let p = (s.time_s, self.start - s.actuators[0].stroke_mm);
            if visit(prev, p) {
                return;
            }
            prev = p;
        }
    }

    /// First time `sign*c` reaches `target`, interpolated between the steps
    /// around it (the initial point, c = 0, if it already does).
    fn first_crossing(&self, sim: &Simulator, sign: f64, target: f64) -> Option<f64> {
        if 0.0 >= target {
            // The initial point: block 0 starts at the initial state.
            return self.blocks.first().map(|b| b.start.time_s);
        }
        let k = self.blocks.iter().position(|b| {
            let top = if sign >= 0.0 { b.hi } else { -b.lo };
            top >= target
        })?;
        let mut found = None;
        self.replay(sim, k, 0, |(tp, cp), (t, c)| {
            let (yp, y) = (sign * cp, sign * c);
            if y >= target {
                found = Some(if y > yp {
                    tp + (target - yp) / (y - yp) * (t - tp)
                } else {
                    t
                });
                return true;
            }
            false
        });
        found
    }

    /// Settling: from current on until the contraction stays within `band`
    /// of `final_c` to the end (`Some(0)` if it always is).
    fn settling(&self, sim: &Simulator, final_c: f64, band: f64, t_on: f64) -> Option<f64> {
        let outside = |c: f64| (c - final_c).abs() > band;
        // `|c - f|` rounds monotonically in `c`, so a block holds a point
        // outside the band exactly when its lowest or highest one is.
        let k = self
            .blocks
            .iter()
            .rposition(|b| b.lo <= b.hi && (outside(b.lo) || outside(b.hi)));
        // The last point outside and the next one.
        let mut pair: Option<((f64, f64), (f64, f64))> = None;
        match k {
            Some(k) => {
                let (mut last_out, mut after) = (None, None);
                self.replay(sim, k, 1, |_, q| {
                    if outside(q.1) {
                        (last_out, after) = (Some(q), None);
                    } else if last_out.is_some() && after.is_none() {
                        after = Some(q);
                    }
                    false
                });
                pair = last_out.zip(after);
            }
            None if outside(0.0) => {
                if !self.blocks.is_empty() {
                    self.replay(sim, 0, 0, |p, q| {
                        pair = Some((p, q));
                        true
                    });
                }
            }
            None => return Some(0.0),
        }
        let ((t0, c0), (t1, c1)) = pair?;
        let (d0, d1) = ((c0 - final_c).abs(), (c1 - final_c).abs());
        let frac = if d0 > d1 {
            ((d0 - band) / (d0 - d1)).clamp(0.0, 1.0)
        } else {
            1.0
        };
        Some((t0 + frac * (t1 - t0) - t_on).max(0.0))
    }

    pub(crate) fn finish(self, sim: &Simulator, s: &SimState) -> RunSummary {
        let (peak, peak_t) = self.peak;
        let final_c = self.prev.1;
        let moved = self.lag.is_some() && peak != 0.0;
        let t_on = self.t_on.unwrap_or(0.0);
        let sign = peak.signum();
        let rise = if moved {
            match (
                self.first_crossing(sim, sign, 0.1 * peak.abs()),
                self.first_crossing(sim, sign, 0.9 * peak.abs()),
            ) {
                (Some(a), Some(b)) => Some(b - a),
                _ => None,
            }
        } else {
            None
        };
        let settling = if moved {
            self.settling(sim, final_c, self.band * peak.abs(), t_on)
        } else {
            None
        };
        let control = self.control.map(|k| {
            let law = sim.control_law().map_or("", |l| l.name());
            k.finish(law, s.time_s, s.actuators[0].energy_j)
        });
        let energy: f64 = s.actuators[..sim.actuator_count()]
            .iter()
            .map(|a| a.energy_j)
            .sum();
        RunSummary {
            steps: s.step,
            step_s: sim.step_s(),
            duration_s: s.time_s,
            current_on_s: self.t_on,
            lag_s: self.lag,
            rise_time_s: rise,
            peak_contraction_mm: peak,
            peak_time_s: peak_t,
            final_contraction_mm: final_c,
            settling_time_s: settling,
            peak_temperature_c: self.peak_temp,
            peak_stress_mpa: self.peak_stress,
            peak_fiber_strain: self.peak_strain,
            min_rm: self.min_rm,
            energy_j: energy,
            work_j: s.work_j,
            work_out_j: self.work_out,
            efficiency: if energy > 0.0 {
                Some(self.work_out / energy)
            } else {
                None
            },
            motion_threshold_mm: self.threshold,
            settling_band: self.band,
            control,
        }
    }
}

impl ControlTracker {
    /// One step ending at `t` (the previous ended at `t_prev`) with
    /// contraction `c`, the current `i` held from `t` on, and the driven
    /// actuator's energy so far.
    #[inline]
    #[allow(clippy::too_many_arguments)] // plain scalars, once per step
    fn observe(&mut self, target: f64, t: f64, t_prev: f64, c: f64, i: f64, energy_j: f64) {
        let e = target - c;
        let e2 = e * e;
        let dt = t - t_prev;
        let area = 0.5 * (self.prev_e2 + e2) * dt;
        self.sum_e2 += area;
        let in_window = t > self.window_start;
        if in_window {
            // The part of the step inside the window (the first may straddle it).
            let inside = ((t - self.window_start) / dt).min(1.0);
            self.window_e2 += area * inside;
            self.window_min = self.window_min.min(c);
            self.window_max = self.window_max.max(c);
        } else {
            self.window_energy0 = energy_j;
        }
        self.prev_e2 = e2;
        self.overshoot = self.overshoot.max(-e);
        if i != self.prev_current {
            self.switches += 1;
            if in_window {
                self.window_switches += 1;
            }
            self.prev_current = i;
        }
        self.inside_since = if e.abs() <= self.settling_tol {
            self.inside_since.or(Some(t))
        } else {
            None
        };
    }

    fn finish(self, law: &'static str, duration_s: f64, energy_j: f64) -> ControlSummary {
        let span = self.window_s.max(f64::MIN_POSITIVE);
        let (lo, hi) = if self.window_min <= self.window_max {
            (self.window_min, self.window_max)
        } else {
            (f64::NAN, f64::NAN)
        };
        ControlSummary {
            law,
            window_s: self.window_s,
            limit_cycle_pp_mm: hi - lo,
            window_min_mm: lo,
            window_max_mm: hi,
            rms_error_mm: (self.sum_e2 / duration_s.max(f64::MIN_POSITIVE)).sqrt(),
            steady_rms_error_mm: (self.window_e2 / span).sqrt(),
            overshoot_mm: self.overshoot,
            settling_tol_mm: self.settling_tol,
            settling_time_s: self.inside_since,
            current_switches: self.switches,
            window_switches: self.window_switches,
            window_power_w: (energy_j - self.window_energy0) / span,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_decimated_series_keeps_the_multiples_of_every_and_the_last_step() {
        // 10 steps, every 3rd: steps 0, 3, 6, 9 and the last, 10.
        let kept: Vec<u64> = (0..=10).filter(|&k| Recorder::keeps(k, 10, 3)).collect();
        assert_eq!(kept, [0, 3, 6, 9, 10]);
        // Every step when every = 1; the last is not kept twice when it is a multiple.
        assert!((0..=10).all(|k| Recorder::keeps(k, 10, 1)));
        let kept: Vec<u64> = (0..=9).filter(|&k| Recorder::keeps(k, 9, 3)).collect();
        assert_eq!(kept, [0, 3, 6, 9]);
    }
}

#[cfg(test)]
mod field_tests {
    use super::ActuatorSample;

    /// Every name of `FIELDS` reads the field of that name: a sample whose
    /// fields are 1..=12 in declaration order, written out by name here, so
    /// the expected value of each name is independent of the table.
    #[test]
    fn each_field_name_reads_its_own_field() {
        let s = ActuatorSample {
            supply_current_a: 1.0,
            fiber_current_a: 2.0,
            temperature_c: 3.0,
            rm: 4.0,
            stress_mpa: 5.0,
            strain: 6.0,
            force_n: 7.0,
            stroke_mm: 8.0,
            length_mm: 9.0,
            contraction_mm: 10.0,
            energy_j: 11.0,
            resistance_ohm: 12.0,
        };
        let expected = [
            ("supply_current_a", 1.0),
            ("fiber_current_a", 2.0),
            ("temperature_c", 3.0),
            ("rm", 4.0),
            ("stress_mpa", 5.0),
            ("strain", 6.0),
            ("force_n", 7.0),
            ("stroke_mm", 8.0),
            ("length_mm", 9.0),
            ("contraction_mm", 10.0),
            ("energy_j", 11.0),
            ("resistance_ohm", 12.0),
        ];
        for ((name, get), (want_name, want)) in ActuatorSample::FIELDS.iter().zip(expected) {
            assert_eq!((*name, get(&s)), (want_name, want));
        }
    }
}
