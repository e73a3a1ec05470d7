//! Supply-current inputs (steps, pulses, pulse trains, PWM, piecewise-linear
//! curves and tables) and the exact integration of the fiber temperature,
//! thesis Eq. 3.1-3.2, over a time step during which the current may switch.
//!
//! An input is compiled into a [`Schedule`]: contiguous segments on which the
//! supply current is linear in time (constant for every waveform but the
//! piecewise-linear ones). Over a step `[ta, tb]` the temperature follows
//! Eq. 3.2 exactly for constant pieces,
//! `T(tb) = T_ss + (T(ta) - T_ss)*exp(-a*h)`, and for linear pieces
//! `T(tb) = T_inf + (T(ta) - T_inf)*exp(-a*h) + C*int exp(-a*(tb-s)) i(s)^2 ds`,
//! whose integral is taken by 4-point Gauss-Legendre on sub-intervals with
//! `a*h <= 0.1` (relative error below 1e-10; `ThermalModel::step_ramp`). A step that spans a switch is
//! split at it, so the result does not depend on where the switch falls
//! inside the step: any step size is exact for piecewise-constant current.

use serde::{Deserialize, Serialize};
use smact_fiber::{StepConstants, ThermalModel};

use crate::control::ControllerConfig;
use crate::error::SimError;

/// Most segments an input may compile to (a 20 kHz PWM over 10 s has 400 000).
pub const MAX_SEGMENTS: usize = 20_000_000;

/// A switch of an input within this fraction of `time.step_s` of a step
/// boundary is moved onto it (see the docs of the stepping); also the
/// tolerance with which [`crate::Simulator::advance`] ends a communication
/// step on the run's time grid.
pub const GRID_SNAP: f64 = 1e-9;

/// Largest current smact accepts anywhere, A: every current field of an
/// input and of a controller, the current given to
/// [`crate::Simulator::step_with_current`], and the front ends' current
/// flags lie in `0..=MAX_CURRENT_A`. A 100 um fiber is past its melting
/// point within microseconds long before this; the bound keeps the exact
/// thermal solution (which squares the current) finite.
pub const MAX_CURRENT_A: f64 = 1000.0;

/// A supply-current waveform, A, as a function of time, s. The current that
/// each fiber carries follows from the actuator's wiring (parallel: divided
/// by the `2*Nn` fibers). Every field of every kind is in the TOML form.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum CurrentInput {
    /// No current.
    Off,
    /// A constant current from t = 0.
    Constant {
        /// Supply current, A.
        amplitude_a: f64,
    },
    /// `base_a` until `start_s`, then `amplitude_a` for good.
    Step {
        /// Current after the step, A.
        amplitude_a: f64,
        /// Time of the step, s (default 0).
        #[serde(default)]
        start_s: f64,
        /// Current before the step, A (default 0).
        #[serde(default)]
        base_a: f64,
    },
    /// One rectangular pulse: `amplitude_a` from `start_s` for `width_s`, `base_a` otherwise.
    Pulse {
        /// Pulse current, A.
        amplitude_a: f64,
        /// Pulse duration, s.
        width_s: f64,
        /// Pulse start, s (default 0).
        #[serde(default)]
        start_s: f64,
        /// Current outside the pulse, A (default 0).
        #[serde(default)]
        base_a: f64,
    },
    /// Repeated rectangular pulses, one every `period_s`.
    PulseTrain {
        /// Pulse current, A.
        amplitude_a: f64,
        /// Duration of each pulse, s.
        width_s: f64,
        /// Time from one pulse start to the next, s (at least `width_s`).
        period_s: f64,
        /// First pulse start, s (default 0).
        #[serde(default)]
        start_s: f64,
        /// Number of pulses (default: as many as fit in the run).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        count: Option<u32>,
        /// Current between pulses, A (default 0).
        #[serde(default)]
        base_a: f64,
    },
    /// Pulse-width modulation: `amplitude_a` for `duty` of every period `1/frequency_hz`.
    Pwm {
        /// Current while on, A.
        amplitude_a: f64,
        /// Switching frequency, Hz.
        frequency_hz: f64,
        /// Fraction of each period that is on, 0 to 1.
        duty: f64,
        /// Start of modulation, s (default 0).
        #[serde(default)]
        start_s: f64,
        /// End of modulation, s (default: the end of the run).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        stop_s: Option<f64>,
        /// Current while off, A (default 0).
        #[serde(default)]
        base_a: f64,
    },
    /// Linear interpolation between `[time_s, current_a]` points; the first
    /// value holds before the first point, the last after the last.
    PiecewiseLinear {
        /// Points `[time_s, current_a]`, times strictly increasing.
        points: Vec<[f64; 2]>,
    },
    /// A measured or generated table (`time_s`, `current_a` columns of a CSV
    /// file, read by the caller into the two arrays).
    Table {
        /// CSV file with columns `time_s,current_a` (relative to the scenario
        /// file); the command line reads it into `time_s` and `current_a`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        file: Option<String>,
        /// Times, s, strictly increasing.
        #[serde(default)]
        time_s: Vec<f64>,
        /// Currents, A.
        #[serde(default)]
        current_a: Vec<f64>,
        /// Hold each value until the next time (zero-order hold) instead of
        /// interpolating linearly (default false).
        #[serde(default)]
        hold: bool,
    },
    /// Closed-loop control of the driven actuator's contraction (see
    /// [`ControllerConfig`] and `crate::control`): the current is chosen
    /// every `sample_s` by a feedback law, not scheduled in advance.
    Controller(ControllerConfig),
}

/// A piece of the schedule: current linear from `i0` at `t0` to `i1` at `t1`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// Start, s.
    pub t0: f64,
    /// End, s (`f64::INFINITY` for the last).
    pub t1: f64,
    /// Supply current at the start, A.
    pub i0: f64,
    /// Supply current at the end, A (equal to `i0` on constant pieces).
    pub i1: f64,
}

impl Segment {
    #[inline]
    fn is_constant(&self) -> bool {
        self.i0 == self.i1
    }
    #[inline]
    fn current_at(&self, t: f64) -> f64 {
        if self.is_constant() {
            self.i0
        } else {
            self.i0 + (self.i1 - self.i0) * (t - self.t0) / (self.t1 - self.t0)
        }
    }
}

/// A compiled input: contiguous segments from t = 0 to infinity.
#[derive(Clone, Debug, PartialEq)]
pub struct Schedule {
    segs: Vec<Segment>,
}

/// Result of integrating one fiber over a step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThermalStep {
    /// Temperature at the end of the step, degC.
    pub temperature_c: f64,
    /// Integral of the fiber current squared over the step, A^2 s.
    pub i2_dt: f64,
}

/// The one rule of every current (a scenario's input fields, a caller's
/// inputs, the command-line flags): finite and in `0..=MAX_CURRENT_A`, A; the
/// refusal names `field` and the value.
///
/// ```
/// assert!(smact_sim::check_current("supply_current_a", 12.0).is_ok());
/// let e = smact_sim::check_current("--current-a", 2000.0).unwrap_err();
/// assert_eq!(
///     e.to_string(),
///     "--current-a = 2000 is invalid: must be a current between 0 and 1000 A"
/// );
/// ```
pub fn check_current(field: &str, v: f64) -> Result<(), SimError> {
    if v.is_finite() && (0.0..=MAX_CURRENT_A).contains(&v) {
        Ok(())
    } else {
        Err(SimError::invalid(
            field,
            v,
            format!("must be a current between 0 and {MAX_CURRENT_A} A"),
        ))
    }
}

/// One fiber's exact thermal step over `[ta, tb]` at a constant fiber
/// current `fiber_a`, with the step's precomputed constants `k`: the one
/// constant-current step of every path (a schedule's constant piece, a
/// controller's held current, a caller's current).
#[inline]
pub(crate) fn held_step(
    temperature_c: f64,
    thermal: &ThermalModel,
    fiber_a: f64,
    rm: f64,
    ta: f64,
    tb: f64,
    k: &StepConstants,
) -> ThermalStep {
    ThermalStep {
        temperature_c: thermal.step_prepared(temperature_c, fiber_a, rm, k),
        i2_dt: fiber_a * fiber_a * (tb - ta),
    }
}

fn check_time(field: &str, v: f64) -> Result<(), SimError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(SimError::invalid(
            field,
            v,
            "must be a time of zero or more seconds",
        ))
    }
}

fn check_positive(field: &str, v: f64, what: &str) -> Result<(), SimError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(SimError::invalid(
            field,
            v,
            format!("must be a positive {what}"),
        ))
    }
}

fn check_points(field: &str, pts: &[[f64; 2]]) -> Result<(), SimError> {
    if pts.is_empty() {
        return Err(SimError::invalid(
            field,
            "[]",
            "needs at least one [time_s, current_a] point",
        ));
    }
    for (k, p) in pts.iter().enumerate() {
        check_time(&format!("{field}[{k}].time_s"), p[0])?;
        check_current(&format!("{field}[{k}].current_a"), p[1])?;
        if k > 0 && p[0] <= pts[k - 1][0] {
            return Err(SimError::invalid(
                format!("{field}[{k}].time_s"),
                p[0],
                format!(
                    "times must increase strictly (the previous one is {} s)",
                    pts[k - 1][0]
                ),
            ));
        }
    }
    Ok(())
}

impl CurrentInput {
    /// The kind as the TOML writes it (`"pwm"`, `"pulse-train"`).
    ///
    /// ```
    /// let i = smact_sim::CurrentInput::Constant { amplitude_a: 1.0 };
    /// assert_eq!(i.kind(), "constant");
    /// ```
    pub fn kind(&self) -> &'static str {
        match self {
            CurrentInput::Off => "off",
            CurrentInput::Constant { .. } => "constant",
            CurrentInput::Step { .. } => "step",
            CurrentInput::Pulse { .. } => "pulse",
            CurrentInput::PulseTrain { .. } => "pulse-train",
            CurrentInput::Pwm { .. } => "pwm",
            CurrentInput::PiecewiseLinear { .. } => "piecewise-linear",
            CurrentInput::Table { .. } => "table",
            CurrentInput::Controller(_) => "controller",
        }
    }

    /// Checks every field; errors name the field as `{prefix}.{name}`. A
    /// controller's fields that depend on the time step (`sample_s`,
    /// `horizon_s`) are checked by [`crate::Scenario::validate`], which knows it.
    pub fn validate(&self, prefix: &str, duration_s: f64) -> Result<(), SimError> {
        let f = |n: &str| format!("{prefix}.{n}");
        match self {
            CurrentInput::Off => {}
            CurrentInput::Controller(_) => {}
            CurrentInput::Constant { amplitude_a } => {
                check_current(&f("amplitude_a"), *amplitude_a)?
            }
            CurrentInput::Step {
                amplitude_a,
                start_s,
                base_a,
            } => {
                check_current(&f("amplitude_a"), *amplitude_a)?;
                check_current(&f("base_a"), *base_a)?;
                check_time(&f("start_s"), *start_s)?;
            }
            CurrentInput::Pulse {
                amplitude_a,
                width_s,
                start_s,
                base_a,
            } => {
                check_current(&f("amplitude_a"), *amplitude_a)?;
                check_current(&f("base_a"), *base_a)?;
                check_time(&f("start_s"), *start_s)?;
                check_positive(&f("width_s"), *width_s, "duration in seconds")?;
            }
            CurrentInput::PulseTrain {
                amplitude_a,
                width_s,
                period_s,
                start_s,
                count,
                base_a,
            } => {
                check_current(&f("amplitude_a"), *amplitude_a)?;
                check_current(&f("base_a"), *base_a)?;
                check_time(&f("start_s"), *start_s)?;
                check_positive(&f("width_s"), *width_s, "duration in seconds")?;
                check_positive(&f("period_s"), *period_s, "duration in seconds")?;
                if period_s < width_s {
                    return Err(SimError::invalid(
                        f("period_s"),
                        period_s,
                        format!("must be at least width_s ({width_s} s)"),
                    ));
                }
                if *count == Some(0) {
                    return Err(SimError::invalid(
                        f("count"),
                        0,
                        "must be at least 1 (leave it out for no limit)",
                    ));
                }
                // The pulses that start within the run (the schedule holds no
                // more: a count of 10^7 in a 2 s run built 10^7 pulses).
                let fit = ((duration_s - start_s) / period_s).ceil().max(0.0) + 1.0;
                let n = count.map_or(fit, |c| (c as f64).min(fit));
                if 2.0 * n > MAX_SEGMENTS as f64 {
                    let (field, value) = match count {
                        Some(c) if (*c as f64) < fit => (f("count"), *c as f64),
                        _ => (f("period_s"), *period_s),
                    };
                    return Err(SimError::invalid(
                        field,
                        value,
                        format!(
                            "gives {n} pulses in the run, more than the limit {}",
                            MAX_SEGMENTS / 2
                        ),
                    ));
                }
            }
            CurrentInput::Pwm {
                amplitude_a,
                frequency_hz,
                duty,
                start_s,
                stop_s,
                base_a,
            } => {
                check_current(&f("amplitude_a"), *amplitude_a)?;
                check_current(&f("base_a"), *base_a)?;
                check_time(&f("start_s"), *start_s)?;
                check_positive(&f("frequency_hz"), *frequency_hz, "frequency in Hz")?;
                if !(duty.is_finite() && (0.0..=1.0).contains(duty)) {
                    return Err(SimError::invalid(
                        f("duty"),
                        duty,
                        "must be a fraction between 0 and 1",
                    ));
                }
                if let Some(stop) = stop_s {
                    check_time(&f("stop_s"), *stop)?;
                    if stop < start_s {
                        return Err(SimError::invalid(
                            f("stop_s"),
                            stop,
                            format!("must not be before start_s ({start_s} s)"),
                        ));
                    }
                }
                let end = stop_s.unwrap_or(duration_s).min(duration_s);
                let n = ((end - start_s) * frequency_hz).ceil().max(0.0);
                if 2.0 * n > MAX_SEGMENTS as f64 {
                    return Err(SimError::invalid(
                        f("frequency_hz"),
                        frequency_hz,
                        format!(
                            "gives {n} periods in the run, more than the limit {}",
                            MAX_SEGMENTS / 2
                        ),
                    ));
                }
            }
            CurrentInput::PiecewiseLinear { points } => check_points(&f("points"), points)?,
            CurrentInput::Table {
                file,
                time_s,
                current_a,
                ..
            } => {
                if time_s.is_empty() && current_a.is_empty() {
                    // A named file is read by the caller after parsing; the
                    // simulator checks that it was (see `is_loaded`).
                    if file.is_some() {
                        return Ok(());
                    }
                    return Err(SimError::invalid(
                        f("file"),
                        "(missing)",
                        "give a file, or time_s and current_a arrays",
                    ));
                }
                if time_s.len() != current_a.len() {
                    return Err(SimError::invalid(
                        f("current_a"),
                        format!("{} values", current_a.len()),
                        format!("must have as many values as time_s ({})", time_s.len()),
                    ));
                }
                if time_s.len() > MAX_SEGMENTS {
                    return Err(SimError::invalid(
                        f("time_s"),
                        time_s.len(),
                        format!("at most {MAX_SEGMENTS} rows"),
                    ));
                }
                let pts: Vec<[f64; 2]> = time_s
                    .iter()
                    .zip(current_a)
                    .map(|(&t, &i)| [t, i])
                    .collect();
                check_points(&f("rows"), &pts)?;
            }
        }
        Ok(())
    }

    /// False for a table input whose file has not been read into its arrays yet.
    pub fn is_loaded(&self) -> bool {
        !matches!(self, CurrentInput::Table { file: Some(_), time_s, .. } if time_s.is_empty())
    }

    /// The controller, if this input is one.
    pub fn controller(&self) -> Option<&ControllerConfig> {
        match self {
            CurrentInput::Controller(c) => Some(c),
            _ => None,
        }
    }

    /// The schedule of this input over a run of `duration_s` (validate first).
    pub fn schedule(&self, duration_s: f64) -> Schedule {
        let mut b = Builder::default();
        match *self {
            // No current is scheduled: the simulator asks the controller.
            CurrentInput::Off | CurrentInput::Controller(_) => {}
            CurrentInput::Constant { amplitude_a } => b.hold_from(0.0, amplitude_a),
            CurrentInput::Step {
                amplitude_a,
                start_s,
                base_a,
            } => {
                b.hold_from(0.0, base_a);
                b.hold_from(start_s, amplitude_a);
            }
            CurrentInput::Pulse {
                amplitude_a,
                width_s,
                start_s,
                base_a,
            } => {
                b.hold_from(0.0, base_a);
                b.hold_from(start_s, amplitude_a);
                b.hold_from(start_s + width_s, base_a);
            }
            CurrentInput::PulseTrain {
                amplitude_a,
                width_s,
                period_s,
                start_s,
                count,
                base_a,
            } => {
                b.hold_from(0.0, base_a);
                let mut k = 0u64;
                loop {
                    let t = start_s + k as f64 * period_s;
                    if count.is_some_and(|c| k >= c as u64) || t > duration_s {
                        break;
                    }
                    b.hold_from(t, amplitude_a);
                    b.hold_from(t + width_s, base_a);
                    k += 1;
                }
            }
            CurrentInput::Pwm {
                amplitude_a,
                frequency_hz,
                duty,
                start_s,
                stop_s,
                base_a,
            } => {
                b.hold_from(0.0, base_a);
                let stop = stop_s.unwrap_or(f64::INFINITY).min(duration_s.max(start_s));
                let period = 1.0 / frequency_hz;
                let mut k = 0u64;
                loop {
                    let t = start_s + k as f64 * period;
                    if t >= stop {
                        break;
                    }
                    b.hold_from(t, amplitude_a);
                    b.hold_from((t + duty * period).min(stop), base_a);
                    k += 1;
                }
                b.hold_from(stop, base_a);
            }
            CurrentInput::PiecewiseLinear { ref points } => {
                b.linear(points.iter().map(|p| (p[0], p[1])))
            }
            CurrentInput::Table {
                ref time_s,
                ref current_a,
                hold,
                ..
            } => {
                let pts = time_s.iter().copied().zip(current_a.iter().copied());
                if hold {
                    let mut first = true;
                    for (t, i) in pts {
                        if first {
                            b.hold_from(0.0, i);
                            first = false;
                        }
                        b.hold_from(t, i);
                    }
                } else {
                    b.linear(pts);
                }
            }
        }
        b.finish()
    }
}

/// Builds contiguous segments; later starts override the tail.
#[derive(Default)]
struct Builder {
    segs: Vec<Segment>,
}

impl Builder {
    /// From `t` on (until the next call), the current is `i`.
    fn hold_from(&mut self, t: f64, i: f64) {
        if let Some(last) = self.segs.last_mut() {
            if t <= last.t0 {
                // Same start (zero-width piece): the later value wins.
                last.i0 = i;
                last.i1 = i;
                self.merge_tail();
                return;
            }
            last.t1 = t;
            if last.is_constant() && last.i0 == i {
                last.t1 = f64::INFINITY;
                return;
            }
        } else if t > 0.0 {
            self.segs.push(Segment {
                t0: 0.0,
                t1: t,
                i0: 0.0,
                i1: 0.0,
            });
        }
        self.segs.push(Segment {
            t0: t,
            t1: f64::INFINITY,
            i0: i,
            i1: i,
        });
    }

    fn merge_tail(&mut self) {
        let n = self.segs.len();
        if n >= 2 {
            let (a, b) = (self.segs[n - 2], self.segs[n - 1]);
            if a.is_constant() && b.is_constant() && a.i0 == b.i0 {
                self.segs.pop();
                self.segs[n - 2].t1 = f64::INFINITY;
            }
        }
    }

    fn linear(&mut self, pts: impl Iterator<Item = (f64, f64)>) {
        let pts: Vec<(f64, f64)> = pts.collect();
        let Some(&(t_first, i_first)) = pts.first() else {
            return;
        };
        self.hold_from(0.0, i_first);
        if t_first > 0.0 {
            self.hold_from(t_first, i_first);
        }
        for w in pts.windows(2) {
            let ((ta, ia), (tb, ib)) = (w[0], w[1]);
            let last = self.segs.last_mut().expect("a segment was pushed");
            if ia == ib {
                if !(last.is_constant() && last.i0 == ia) {
                    self.hold_from(ta, ia);
                }
                continue;
            }
            last.t1 = ta;
            if last.t1 <= last.t0 {
                self.segs.pop();
            }
            self.segs.push(Segment {
                t0: ta,
                t1: tb,
                i0: ia,
                i1: ib,
            });
            self.segs.push(Segment {
                t0: tb,
                t1: f64::INFINITY,
                i0: ib,
                i1: ib,
            });
        }
    }

    fn finish(mut self) -> Schedule {
        if self.segs.is_empty() {
            self.segs.push(Segment {
                t0: 0.0,
                t1: f64::INFINITY,
                i0: 0.0,
                i1: 0.0,
            });
        }
        self.segs.retain(|s| s.t1 > s.t0);
        if let Some(last) = self.segs.last_mut() {
            last.t1 = f64::INFINITY;
        }
        Schedule { segs: self.segs }
    }
}

impl Schedule {
    /// Moves every switch that lies within [`GRID_SNAP`] steps (or a few
    /// ulps of its time) of a point of the run's time grid (`k*dt`, and
    /// `duration_s` for the last step) onto that point, dropping pieces
    /// that vanish. A switch meant to fall on a step boundary but rounded
    /// beside it (`3*0.4` is one ulp above `12000*1e-4`) then does: the
    /// step after it is at the new current all along, rather than split
    /// into a piece of 2e-16 s at the old one and the rest at the new, and
    /// the current read at the boundary is the new one.
    pub(crate) fn snap_to_grid(&mut self, dt: f64, steps: u64, duration_s: f64) {
        let grid = |k: u64| crate::scenario::grid_time(k, dt, steps, duration_s);
        let snap = |t: f64| {
            if !t.is_finite() {
                return t;
            }
            let k = (t / dt).round().max(0.0) as u64;
            let g = grid(k.min(steps));
            let tol = (GRID_SNAP * dt).max(4.0 * f64::EPSILON * t.abs());
            if (t - g).abs() <= tol { g } else { t }
        };
        for i in 0..self.segs.len() {
            let t1 = snap(self.segs[i].t1);
            self.segs[i].t1 = t1;
            if let Some(next) = self.segs.get_mut(i + 1) {
                next.t0 = t1;
            }
        }
        self.segs.retain(|s| s.t1 > s.t0);
        if self.segs.is_empty() {
            self.segs.push(Segment {
                t0: 0.0,
                t1: f64::INFINITY,
                i0: 0.0,
                i1: 0.0,
            });
        }
        self.segs[0].t0 = 0.0;
    }

    /// The segments, in time order.
    pub fn segments(&self) -> &[Segment] {
        &self.segs
    }

    /// Supply current at `t` (right-continuous at switches), A. `cursor` is
    /// a search hint that only moves forward; start it at 0.
    #[inline]
    pub fn current_at(&self, cursor: &mut usize, t: f64) -> f64 {
        self.seek(cursor, t);
        self.segs[*cursor].current_at(t)
    }

    /// Time at which the current first becomes non-zero, s (`None` if never).
    pub fn first_on_s(&self) -> Option<f64> {
        self.segs
            .iter()
            .find(|s| s.i0 != 0.0 || s.i1 != 0.0)
            .map(|s| s.t0)
    }

    #[inline]
    fn seek(&self, cursor: &mut usize, t: f64) {
        // Cursors only move forward in a run; a restart (t before the
        // cursor's segment) searches from the beginning.
        if t < self.segs[*cursor].t0 {
            *cursor = 0;
        }
        while t >= self.segs[*cursor].t1 {
            *cursor += 1;
        }
    }

    /// Integrates one fiber's temperature over `[ta, tb]` exactly (see the
    /// module docs). `fiber_per_supply` converts supply to fiber current;
    /// `rm` is the fibers' Martensite fraction (it sets their resistance) and
    /// `k` the constants of the step, which the caller precomputes
    /// ([`ThermalModel::prepare`]) for its fixed step.
    #[inline]
    #[allow(clippy::too_many_arguments)] // plain scalars on the hot path, no struct to build per step
    pub fn integrate(
        &self,
        cursor: &mut usize,
        ta: f64,
        tb: f64,
        temperature_c: f64,
        thermal: &ThermalModel,
        fiber_per_supply: f64,
        rm: f64,
        k: &StepConstants,
    ) -> ThermalStep {
        match self.constant_over(cursor, ta, tb) {
            // The common case: one constant piece covers the whole step.
            Some(supply_a) => held_step(
                temperature_c,
                thermal,
                supply_a * fiber_per_supply,
                rm,
                ta,
                tb,
                k,
            ),
            None => {
                self.integrate_pieces(cursor, ta, tb, temperature_c, thermal, fiber_per_supply, rm)
            }
        }
    }

    /// The supply current over `[ta, tb]`, A, if one constant piece covers
    /// the whole step (`None` if the current switches or ramps inside it).
    /// `cursor` as for [`Schedule::current_at`].
    #[inline]
    pub fn constant_over(&self, cursor: &mut usize, ta: f64, tb: f64) -> Option<f64> {
        self.seek(cursor, ta);
        let seg = self.segs[*cursor];
        (seg.is_constant() && tb <= seg.t1).then_some(seg.i0)
    }

    /// The exact integration over `[ta, tb]` piece by piece, for a step in
    /// which the current switches or ramps.
    #[cold]
    #[allow(clippy::too_many_arguments)] // the same plain scalars as `integrate`
    pub(crate) fn integrate_pieces(
        &self,
        cursor: &mut usize,
        ta: f64,
        tb: f64,
        temperature_c: f64,
        thermal: &ThermalModel,
        k: f64,
        rm: f64,
    ) -> ThermalStep {
        let mut t = ta;
        let mut temp = temperature_c;
        let mut i2 = 0.0;
        let mut c = *cursor;
        loop {
            let seg = self.segs[c];
            let end = seg.t1.min(tb);
            let h = end - t;
            if h > 0.0 {
                let (ia, ib) = (seg.current_at(t) * k, seg.current_at(end) * k);
                if seg.is_constant() {
                    temp = thermal.step_rm(temp, ia, h, rm);
                    i2 += ia * ia * h;
                } else {
                    temp = thermal.step_ramp(temp, ia, ib, h, rm);
                    // Exact integral of a squared linear function.
                    i2 += h * (ia * ia + ia * ib + ib * ib) / 3.0;
                }
            }
            if end >= tb {
                break;
            }
            c += 1;
            t = end;
        }
        *cursor = c;
        ThermalStep {
            temperature_c: temp,
            i2_dt: i2,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    const TH: ThermalModel = ThermalModel::linear(2120.0, 2.0, 25.0);

    fn run(sched: &Schedule, t_end: f64, dt: f64) -> (f64, f64) {
        let mut cur = 0;
        let mut temp = TH.ambient_c;
        let mut i2 = 0.0;
        let n = (t_end / dt).round() as usize;
        for k in 0..n {
            let (ta, tb) = (k as f64 * dt, (k + 1) as f64 * dt);
            let r = sched.integrate(&mut cur, ta, tb, temp, &TH, 1.0, 0.0, &TH.prepare(tb - ta));
            temp = r.temperature_c;
            i2 += r.i2_dt;
        }
        (temp, i2)
    }

    #[test]
    fn pulse_temperature_matches_closed_form_for_any_step() {
        // A 0.5 A pulse from 10 ms to 60 ms, observed at 100 ms. Closed form:
        // heating 50 ms from 25 C towards T_ss = 25 + 2120*0.25/2 = 290 C,
        // then cooling 40 ms towards 25 C.
        let p = CurrentInput::Pulse {
            amplitude_a: 0.5,
            width_s: 0.05,
            start_s: 0.01,
            base_a: 0.0,
        }
        .schedule(1.0);
        let t_ss = 25.0 + 2120.0 * 0.25 / 2.0;
        let peak = t_ss + (25.0 - t_ss) * (-2.0f64 * 0.05).exp();
        let expected = 25.0 + (peak - 25.0) * (-2.0f64 * 0.04).exp();
        // Steps that do and do not fall on the switches (0.1/7 s does not).
        for dt in [1e-4, 1e-3, 0.1 / 7.0, 0.02, 0.1] {
            let (t, i2) = run(&p, 0.1, dt);
            assert_relative_eq!(t, expected, max_relative = 1e-12);
            assert_relative_eq!(i2, 0.25 * 0.05, max_relative = 1e-12);
        }
    }

    #[test]
    fn linear_ramp_matches_closed_form() {
        // i = q*t, dT/dt = C q^2 t^2 - a (T - Tinf), T(0) = Tinf. Exact:
        // T - Tinf = C q^2 [t^2/a - 2t/a^2 + 2/a^3 (1 - e^{-a t})].
        let q = 2.0; // A/s
        let p = CurrentInput::PiecewiseLinear {
            points: vec![[0.0, 0.0], [1.0, q]],
        }
        .schedule(1.0);
        let t = 0.8;
        let a = TH.a;
        let exact = 25.0
            + TH.c
                * q
                * q
                * (t * t / a - 2.0 * t / (a * a) + 2.0 / (a * a * a) * (1.0 - (-a * t).exp()));
        for dt in [1e-3, 0.1, 0.8] {
            let (temp, i2) = run(&p, t, dt);
            // GL3 is exact to degree 5; on pieces with a*h <= 0.1 the neglected
            // (a*h)^6/6! term of exp leaves a relative error near 1e-11.
            assert_relative_eq!(temp, exact, max_relative = 1e-10);
            assert_relative_eq!(i2, q * q * t * t * t / 3.0, max_relative = 1e-12);
        }
    }

    #[test]
    fn pwm_averages_its_duty() {
        // 1 kHz, 25 % duty of 2 A: mean square current 0.25 * 4 = 1 A^2.
        let p = CurrentInput::Pwm {
            amplitude_a: 2.0,
            frequency_hz: 1000.0,
            duty: 0.25,
            start_s: 0.0,
            stop_s: None,
            base_a: 0.0,
        }
        .schedule(0.5);
        let (_, i2) = run(&p, 0.5, 0.01);
        assert_relative_eq!(i2, 0.5, max_relative = 1e-9);
    }

    #[test]
    fn pulse_train_counts_pulses() {
        let p = CurrentInput::PulseTrain {
            amplitude_a: 1.0,
            width_s: 0.01,
            period_s: 0.1,
            start_s: 0.0,
            count: Some(3),
            base_a: 0.0,
        }
        .schedule(1.0);
        let (_, i2) = run(&p, 1.0, 1e-3);
        assert_relative_eq!(i2, 0.03, max_relative = 1e-9);
        let mut c = 0;
        assert_eq!(p.current_at(&mut c, 0.205), 1.0);
        assert_eq!(p.current_at(&mut c, 0.305), 0.0);
    }

    /// Regression (the bad-input audit of 2026-12-25): `count = 10^7` in a
    /// 2 s run built all 10^7 pulses (633 MB) though 5 start in the run.
    #[test]
    fn regression_pulse_count_beyond_the_run_builds_only_the_run() {
        let p = CurrentInput::PulseTrain {
            amplitude_a: 1.0,
            width_s: 0.1,
            period_s: 0.4,
            start_s: 0.0,
            count: Some(10_000_000),
            base_a: 0.0,
        };
        assert!(p.validate("input", 2.0).is_ok());
        // Pulses start at 0, 0.4, ..., 2.0 (t <= duration): 6, each an on
        // and an off switch after the initial hold: at most 13 segments.
        let s = p.schedule(2.0);
        assert!(s.segments().len() <= 13, "{}", s.segments().len());
        // The same as the train without a count.
        let free = CurrentInput::PulseTrain {
            amplitude_a: 1.0,
            width_s: 0.1,
            period_s: 0.4,
            start_s: 0.0,
            count: None,
            base_a: 0.0,
        }
        .schedule(2.0);
        assert_eq!(s.segments(), free.segments());
    }

    #[test]
    fn table_hold_and_linear() {
        let lin = CurrentInput::Table {
            file: None,
            time_s: vec![0.1, 0.2],
            current_a: vec![1.0, 3.0],
            hold: false,
        };
        let hold = CurrentInput::Table {
            file: None,
            time_s: vec![0.1, 0.2],
            current_a: vec![1.0, 3.0],
            hold: true,
        };
        let (l, h) = (lin.schedule(1.0), hold.schedule(1.0));
        let (mut c1, mut c2) = (0, 0);
        assert_eq!(l.current_at(&mut c1, 0.05), 1.0);
        assert_relative_eq!(l.current_at(&mut c1, 0.15), 2.0);
        assert_eq!(h.current_at(&mut c2, 0.15), 1.0);
        assert_eq!(h.current_at(&mut c2, 0.25), 3.0);
    }

    #[test]
    fn validation_names_fields() {
        let bad = CurrentInput::Pulse {
            amplitude_a: 1.0,
            width_s: -0.01,
            start_s: 0.0,
            base_a: 0.0,
        };
        let e = bad.validate("input", 1.0).unwrap_err();
        assert_eq!(e.field(), Some("input.width_s"));
        let bad = CurrentInput::PiecewiseLinear {
            points: vec![[0.0, 1.0], [0.0, 2.0]],
        };
        assert_eq!(
            bad.validate("input", 1.0).unwrap_err().field(),
            Some("input.points[1].time_s")
        );
        let pending = CurrentInput::Table {
            file: Some("x.csv".into()),
            time_s: vec![],
            current_a: vec![],
            hold: false,
        };
        assert!(pending.validate("input", 1.0).is_ok() && !pending.is_loaded());
        let bad = CurrentInput::Table {
            file: None,
            time_s: vec![],
            current_a: vec![],
            hold: false,
        };
        assert_eq!(
            bad.validate("input", 1.0).unwrap_err().field(),
            Some("input.file")
        );
    }

    #[test]
    fn off_is_zero_everywhere() {
        let s = CurrentInput::Off.schedule(1.0);
        assert_eq!(s.first_on_s(), None);
        assert_eq!(s.segments().len(), 1);
    }
}
