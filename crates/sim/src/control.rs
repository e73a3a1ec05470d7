//! Closed-loop position control of the driven actuator: the thesis's future
//! work (Chapter 6). Grant controlled the prototype with a two-stage
//! switching feedback law that switches on the sign of the error, so "limit
//! cycles always exist"; the thesis proposes to "use a well calibrated
//! dynamic model to predict the output of the system a few time steps in
//! advance" and switch before an overshoot happens.
//!
//! A controller is a current input (`[input] kind = "controller"`): every
//! `sample_s` it reads the driven actuator's contraction (a position sensor
//! with an optional quantisation `resolution_mm`), compares it with the set
//! point and holds the chosen supply current until the next sample
//! (zero-order hold). Laws, with the error `e = target - measured`:
//!
//! * **switching** (two-stage): `high_a` while `e > band_mm`, `low_a` (the
//!   holding current) while `0 < e <= band_mm`, 0 once the target is reached
//!   or passed (`e <= 0`). A set point of 0 (or less) means off.
//! * **pid**: a proportional-integral-derivative law with a continuous
//!   current, `u = clamp(kp e + I + D, 0, high_a)`: the integral
//!   `I = sum ki e Ts` (rectangular, updated at the sample it uses) supplies
//!   the holding current, so the steady error goes to zero where the
//!   switching laws keep a limit cycle; the derivative is taken on the
//!   measurement, `D = -kd (y_k - y_(k-1)) / Ts` (a set-point step gives no
//!   kick); anti-windup by conditional integration: the integral moves with
//!   the error only until the unclamped output reaches the clamp (`high_a`
//!   for a positive error, 0 for a negative one), so it is never wound past
//!   either. A set point of 0 (or less) means off and clears the integral.
//! * **predictive**: the switching law's choice, checked against a
//!   prediction. The simulator copies its plain `Copy` state, sets the
//!   candidate current and steps the copy `horizon_s` ahead with its own
//!   model; if the predicted contraction exceeds the set point at any step
//!   of the horizon, the next lower current (`high_a` -> `low_a` -> 0) is
//!   tried, so the current is switched down before the error changes sign.
//!
//! The configuration here is plain data ([`ControllerConfig`]); the
//! stepping (and the prediction) lives in [`crate::Simulator`].

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::error::SimError;

/// A set point: a constant contraction, a schedule of `[time_s, target_mm]`
/// points (linear between points, or steps with `target_hold = true`; the
/// first value holds before the first point, the last after the last), or a
/// sine (`{ mean_mm, amplitude_mm, frequency_hz, start_s }`: the tracking
/// task of a closed-loop frequency response).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum SetPoint {
    /// One contraction for the whole run, mm.
    Constant(f64),
    /// Points `[time_s, target_mm]`, times strictly increasing.
    Schedule(Vec<[f64; 2]>),
    /// `mean_mm + amplitude_mm sin(2 pi frequency_hz (t - start_s))` from
    /// `start_s`, `mean_mm` before.
    Sine(SineSetPoint),
}

/// A sinusoidal set point of the contraction.
///
/// ```
/// use smact_sim::SineSetPoint;
/// let s = SineSetPoint { mean_mm: 2.0, amplitude_mm: 1.0, frequency_hz: 0.25, start_s: 1.0 };
/// assert_eq!(s.at(0.5), 2.0); // before the start: the mean
/// assert!((s.at(2.0) - 3.0).abs() < 1e-15); // a quarter period in: the crest
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SineSetPoint {
    /// Mean contraction, mm (at least `amplitude_mm`: the set point never
    /// asks the actuator to push).
    pub mean_mm: f64,
    /// Amplitude, mm (0 or more).
    pub amplitude_mm: f64,
    /// Frequency, Hz (`crate::frequency::FREQUENCY_RANGE_HZ`).
    pub frequency_hz: f64,
    /// Start of the oscillation, s (default 0).
    #[serde(default)]
    pub start_s: f64,
}

impl SineSetPoint {
    /// The set point at `t`, mm.
    #[inline]
    pub fn at(&self, t: f64) -> f64 {
        if t <= self.start_s {
            return self.mean_mm;
        }
        let phase = (self.frequency_hz * (t - self.start_s)).fract();
        self.mean_mm + self.amplitude_mm * (2.0 * std::f64::consts::PI * phase).sin()
    }
}

/// Which feedback law the controller uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ControlLaw {
    /// Two-stage switching on the error (Grant's law): limit cycles.
    #[default]
    Switching,
    /// Switching, but switched down early when the model predicts an overshoot
    /// within `horizon_s`.
    Predictive,
    /// Proportional-integral-derivative with a continuous current between 0
    /// and `high_a`, conditional-integration anti-windup, derivative on the
    /// measurement.
    Pid,
}

impl ControlLaw {
    /// The TOML name of the law.
    pub fn name(&self) -> &'static str {
        match self {
            ControlLaw::Switching => "switching",
            ControlLaw::Predictive => "predictive",
            ControlLaw::Pid => "pid",
        }
    }
}

/// A feedback controller of the driven actuator's contraction (the TOML
/// fields of `[input] kind = "controller"`). Contraction is the shortening
/// of the driven actuator since t = 0, mm.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControllerConfig {
    /// Set point of the contraction, mm: a number, or `[[time_s, target_mm], ...]`.
    /// Required. Must lie within the actuator's reach against its load (the
    /// contraction when fully Austenite), checked when the simulator is built.
    pub target_mm: SetPoint,
    /// Hold each scheduled set point until the next time (steps) instead of
    /// interpolating linearly (default false).
    #[serde(default)]
    pub target_hold: bool,
    /// Feedback law, `"switching"`, `"predictive"` or `"pid"` (default `"switching"`).
    #[serde(default)]
    pub law: ControlLaw,
    /// Supply current while the error exceeds `band_mm`, A; for `pid`, the
    /// largest current (the output's upper clamp). Required.
    pub high_a: f64,
    /// Holding supply current while `0 < error <= band_mm`, A (default 0; at
    /// most `high_a`; switching and predictive laws only: `pid` refuses it).
    #[serde(default)]
    pub low_a: f64,
    /// Error band of the holding current, mm (default 0.05; switching and
    /// predictive laws only).
    #[serde(default = "default_band_mm")]
    pub band_mm: f64,
    /// Proportional gain of the `pid` law, A per mm of error (default 0; at
    /// most 1e6; only `pid` accepts a gain).
    #[serde(default)]
    pub kp_a_per_mm: f64,
    /// Integral gain of the `pid` law, A per mm of error and second (default
    /// 0; at most 1e6).
    #[serde(default)]
    pub ki_a_per_mm_s: f64,
    /// Derivative gain of the `pid` law on the measured contraction, A s per
    /// mm (default 0; at most 1e6).
    #[serde(default)]
    pub kd_a_s_per_mm: f64,
    /// Sampling period of the controller, s (default 0.001): a whole number
    /// of `time.step_s`; the current is held between samples.
    #[serde(default = "default_sample_s")]
    pub sample_s: f64,
    /// Prediction horizon of the predictive law, s (default 0.01): at least
    /// one `time.step_s`, rounded up to whole steps; ignored by `switching`.
    #[serde(default = "default_horizon_s")]
    pub horizon_s: f64,
    /// Quantisation of the position sensor, mm (default 0: exact). The
    /// measured contraction is rounded to the nearest multiple.
    #[serde(default)]
    pub resolution_mm: f64,
    /// Standard deviation of the position sensor's noise, mm (default 0:
    /// none; at most [`MAX_NOISE_MM`]): Gaussian, independent from sample
    /// to sample, added before the quantisation.
    #[serde(default)]
    pub noise_mm: f64,
    /// Seed of the sensor noise (default 0): sample `k` draws from ChaCha8
    /// seeded with it on stream `k`, so a run's noise does not depend on
    /// how it is stepped (whole, in a batch, at half the step).
    #[serde(default)]
    pub noise_seed: u64,
    /// Length of the end of the run over which the steady-state figures
    /// (limit-cycle peak-to-peak, steady RMS error) are taken, s (default 1.0;
    /// at most the run's duration).
    #[serde(default = "default_window_s")]
    pub window_s: f64,
}

fn default_band_mm() -> f64 {
    0.05
}
fn default_sample_s() -> f64 {
    1e-3
}
fn default_horizon_s() -> f64 {
    0.01
}
fn default_window_s() -> f64 {
    1.0
}

/// Most steps a prediction horizon may span (each sample steps the model
/// this far up to [`PREDICTIONS_PER_SAMPLE`] times).
pub const MAX_HORIZON_STEPS: u64 = 10_000;

/// Most predictions the predictive law makes at a sample: the switching
/// law's current, then the holding current `low_a` (off needs none).
pub const PREDICTIONS_PER_SAMPLE: u64 = 2;

fn check(field: String, v: f64, ok: bool, allowed: impl Into<String>) -> Result<(), SimError> {
    if v.is_finite() && ok {
        Ok(())
    } else {
        Err(SimError::invalid(field, v, allowed))
    }
}

impl ControllerConfig {
    /// Checks every field that does not need the actuator (the reach is
    /// checked by the simulator); errors name the field as `{prefix}.{name}`.
    pub fn validate(&self, prefix: &str, step_s: f64, duration_s: f64) -> Result<(), SimError> {
        let f = |n: &str| format!("{prefix}.{n}");
        match &self.target_mm {
            SetPoint::Constant(v) => check(
                f("target_mm"),
                *v,
                *v >= 0.0,
                "must be a contraction of 0 mm or more (the actuator only pulls in when heated)",
            )?,
            SetPoint::Sine(w) => {
                check(
                    f("target_mm.amplitude_mm"),
                    w.amplitude_mm,
                    w.amplitude_mm >= 0.0 && w.amplitude_mm <= 1e6,
                    "must be an amplitude of 0 to 1e6 mm",
                )?;
                check(
                    f("target_mm.mean_mm"),
                    w.mean_mm,
                    w.mean_mm >= w.amplitude_mm && w.mean_mm <= 2e6,
                    format!(
                        "must be at least the amplitude, {} mm (the set point stays a contraction of \
                         0 mm or more: the actuator only pulls in when heated)",
                        w.amplitude_mm
                    ),
                )?;
                crate::frequency::FREQUENCY_RANGE_HZ.check(
                    &f("target_mm.frequency_hz"),
                    w.frequency_hz,
                    |f, v, a| SimError::invalid(f, v, a),
                )?;
                check(
                    f("target_mm.start_s"),
                    w.start_s,
                    w.start_s >= 0.0,
                    "must be a time of zero or more seconds",
                )?;
            }
            SetPoint::Schedule(pts) => {
                if pts.is_empty() {
                    return Err(SimError::invalid(
                        f("target_mm"),
                        "[]",
                        "needs a number or at least one [time_s, target_mm] point",
                    ));
                }
                for (k, p) in pts.iter().enumerate() {
                    check(
                        format!("{prefix}.target_mm[{k}].time_s"),
                        p[0],
                        p[0] >= 0.0,
                        "must be a time of zero or more seconds",
                    )?;
                    check(
                        format!("{prefix}.target_mm[{k}].target_mm"),
                        p[1],
                        p[1] >= 0.0,
                        "must be a contraction of 0 mm or more",
                    )?;
                    if k > 0 && p[0] <= pts[k - 1][0] {
                        return Err(SimError::invalid(
                            format!("{prefix}.target_mm[{k}].time_s"),
                            p[0],
                            format!(
                                "times must increase strictly (the previous one is {} s)",
                                pts[k - 1][0]
                            ),
                        ));
                    }
                }
            }
        }
        crate::input::check_current(&f("high_a"), self.high_a)?;
        crate::input::check_current(&f("low_a"), self.low_a)?;
        if self.low_a > self.high_a {
            return Err(SimError::invalid(
                f("low_a"),
                self.low_a,
                format!(
                    "the holding current must not exceed high_a ({} A)",
                    self.high_a
                ),
            ));
        }
        check(
            f("band_mm"),
            self.band_mm,
            self.band_mm >= 0.0,
            "must be an error band of 0 mm or more",
        )?;
        self.validate_gains(prefix)?;
        check(
            f("resolution_mm"),
            self.resolution_mm,
            // Below 1e-9 mm (a picometre) the quantisation's quotient can
            // overflow (1e-310 gave a silently wrong run): 0 means exact.
            self.resolution_mm == 0.0 || self.resolution_mm >= 1e-9,
            "must be a sensor resolution of 0 mm (exact) or at least 1e-9 mm",
        )?;
        check(
            f("noise_mm"),
            self.noise_mm,
            (0.0..=MAX_NOISE_MM).contains(&self.noise_mm),
            format!("must be a sensor noise (standard deviation) from 0 to {MAX_NOISE_MM} mm"),
        )?;
        check(
            f("sample_s"),
            self.sample_s,
            self.sample_s > 0.0,
            "must be a positive sampling period in seconds",
        )?;
        let n = self.sample_s / step_s;
        if n < 1.0 - 1e-9 || (n - n.round()).abs() > 1e-6 * n.round() {
            return Err(SimError::invalid(
                f("sample_s"),
                self.sample_s,
                format!(
                    "must be a whole number (1 or more) of time.step_s ({step_s} s): the current \
                     changes only at step boundaries (here {n:.4} steps)"
                ),
            ));
        }
        if self.law == ControlLaw::Predictive {
            check(
                f("horizon_s"),
                self.horizon_s,
                self.horizon_s >= step_s * (1.0 - 1e-9),
                format!(
                    "must be at least one time step (time.step_s = {step_s} s): the prediction steps the model forward"
                ),
            )?;
            let h = self.horizon_steps(step_s);
            if h > MAX_HORIZON_STEPS {
                return Err(SimError::invalid(
                    f("horizon_s"),
                    self.horizon_s,
                    format!(
                        "spans {h} steps of {step_s} s, more than {MAX_HORIZON_STEPS}: use a shorter horizon or a longer step"
                    ),
                ));
            }
            // The predictions are model steps too: a run's work, look-ahead
            // included, is held to the limit of a run's steps.
            let steps = crate::scenario::step_count(duration_s, step_s) as f64;
            let work = self.model_steps(steps, step_s);
            if work > crate::MAX_STEPS as f64 {
                let show = smact_fiber::range::show_count;
                return Err(SimError::invalid(
                    f("horizon_s"),
                    self.horizon_s,
                    format!(
                        "gives up to {} model steps with the predictions ({PREDICTIONS_PER_SAMPLE} \
                         x {h} steps at each of {} samples, besides the run's {} steps), more \
                         than the limit {:.0e}: a shorter horizon_s, a longer sample_s or a \
                         shorter time.duration_s",
                        show(work),
                        show(self.samples(steps, step_s)),
                        show(steps),
                        crate::MAX_STEPS
                    ),
                ));
            }
        } else {
            check(
                f("horizon_s"),
                self.horizon_s,
                self.horizon_s > 0.0,
                "must be a positive time in seconds",
            )?;
        }
        check(
            f("window_s"),
            self.window_s,
            self.window_s > 0.0 && self.window_s <= duration_s * (1.0 + 1e-12),
            format!("must be a positive time of at most the run's duration ({duration_s} s)"),
        )?;
        Ok(())
    }

    /// The `pid` law's gains: each finite, 0 to [`MAX_GAIN`], at least one
    /// of `kp` and `ki` above 0, and no holding current; any other law
    /// refuses a gain (it would be ignored).
    fn validate_gains(&self, prefix: &str) -> Result<(), SimError> {
        let gains = [
            ("kp_a_per_mm", self.kp_a_per_mm, "A/mm"),
            ("ki_a_per_mm_s", self.ki_a_per_mm_s, "A/(mm s)"),
            ("kd_a_s_per_mm", self.kd_a_s_per_mm, "A s/mm"),
        ];
        if self.law != ControlLaw::Pid {
            if let Some((name, v, _)) = gains.iter().find(|g| g.1 != 0.0) {
                return Err(SimError::invalid(
                    format!("{prefix}.{name}"),
                    *v,
                    format!(
                        "is a gain of law = \"pid\" only (law = \"{}\" switches between high_a, \
                         low_a and off): set law = \"pid\" or leave it out",
                        self.law.name()
                    ),
                ));
            }
            return Ok(());
        }
        for (name, v, unit) in gains {
            check(
                format!("{prefix}.{name}"),
                v,
                (0.0..=MAX_GAIN).contains(&v),
                format!("must be a gain from 0 to {MAX_GAIN:e} {unit}"),
            )?;
        }
        if self.kp_a_per_mm == 0.0 && self.ki_a_per_mm_s == 0.0 {
            return Err(SimError::invalid(
                format!("{prefix}.kp_a_per_mm"),
                self.kp_a_per_mm,
                "law = \"pid\" needs kp_a_per_mm or ki_a_per_mm_s above 0 (with neither, the \
                 current would follow only the contraction's rate)",
            ));
        }
        if self.low_a != 0.0 {
            return Err(SimError::invalid(
                format!("{prefix}.low_a"),
                self.low_a,
                "is the switching laws' holding current; law = \"pid\" finds its holding \
                 current by its integral: leave low_a out",
            ));
        }
        Ok(())
    }

    /// Most model steps a run of `steps` steps of `step_s` takes with this
    /// controller: the run's own, and for the predictive law
    /// [`PREDICTIONS_PER_SAMPLE`] horizons at every sample (for a valid
    /// configuration: `sample_s` a whole number of steps).
    ///
    /// ```
    /// use smact_sim::{ControlLaw, ControllerConfig};
    /// let mut c: ControllerConfig = toml::from_str("target_mm = 1.0\nhigh_a = 8.0").unwrap();
    /// // 1000 steps of 1e-4 s; the default 1 ms sampling is 10 steps.
    /// assert_eq!(c.model_steps(1000.0, 1e-4), 1000.0);
    /// c.law = ControlLaw::Predictive;
    /// // The default 10 ms horizon is 100 steps: 100 samples x 2 x 100 more.
    /// assert_eq!(c.model_steps(1000.0, 1e-4), 1000.0 + 100.0 * 2.0 * 100.0);
    /// ```
    pub fn model_steps(&self, steps: f64, step_s: f64) -> f64 {
        if self.law != ControlLaw::Predictive {
            return steps;
        }
        let per_sample = (PREDICTIONS_PER_SAMPLE * self.horizon_steps(step_s)) as f64;
        steps + self.samples(steps, step_s) * per_sample
    }

    /// Samples of a run of `steps` steps of `step_s` (at most: every
    /// `sample_s`, a whole number of steps).
    fn samples(&self, steps: f64, step_s: f64) -> f64 {
        (steps / (self.sample_s / step_s).round().max(1.0)).ceil()
    }

    /// Steps of the prediction horizon (`horizon_s` rounded up to whole steps).
    pub fn horizon_steps(&self, step_s: f64) -> u64 {
        ((self.horizon_s / step_s) * (1.0 - 1e-9)).ceil().max(1.0) as u64
    }

    /// Steps between samples (`sample_s / step_s`, validated to be whole).
    pub fn sample_steps(&self, step_s: f64) -> u64 {
        (self.sample_s / step_s).round().max(1.0) as u64
    }

    /// The largest set point of the run, mm.
    pub fn max_target_mm(&self) -> f64 {
        match &self.target_mm {
            SetPoint::Constant(v) => *v,
            SetPoint::Schedule(p) => p.iter().map(|p| p[1]).fold(0.0, f64::max),
            SetPoint::Sine(w) => w.mean_mm + w.amplitude_mm,
        }
    }
}

/// Largest gain of the `pid` law, in its unit (A/mm, A/(mm s), A s/mm): a
/// micrometre of error then asks for 1 A already, and `gain x error` stays
/// far from overflow for any contraction a model gives.
pub const MAX_GAIN: f64 = 1e6;

/// Largest sensor noise, mm (standard deviation): a metre, far beyond any
/// actuator's stroke, so that any reading stays a finite number.
pub const MAX_NOISE_MM: f64 = 1000.0;

/// A compiled controller: what the stepping loop needs.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Control {
    pub(crate) law: ControlLaw,
    pub(crate) high_a: f64,
    pub(crate) low_a: f64,
    pub(crate) band_mm: f64,
    pub(crate) resolution_mm: f64,
    noise_mm: f64,
    noise_seed: u64,
    pub(crate) sample_steps: u64,
    pub(crate) horizon_steps: u64,
    pub(crate) window_s: f64,
    kp: f64,
    ki: f64,
    kd: f64,
    /// The sampling period the law integrates and differentiates over, s.
    sample_period_s: f64,
    target: Target,
}

/// A compiled set point.
#[derive(Clone, Debug, PartialEq)]
enum Target {
    /// Points `[time_s, target_mm]` (a constant is one point), linear or held.
    Points { points: Vec<[f64; 2]>, hold: bool },
    /// A sine.
    Sine(SineSetPoint),
}

/// What the `pid` law remembers between samples (plain data, part of the
/// simulator's `Copy` state, so a predicted or reset copy carries it).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct PidMemory {
    /// The integral term, A.
    integral_a: f64,
    /// The previous sample's measured contraction, mm (valid once `primed`).
    last_measured_mm: f64,
    /// Whether a sample has been taken (the first has no derivative).
    primed: bool,
}

impl Control {
    pub(crate) fn new(c: &ControllerConfig, step_s: f64) -> Self {
        let target = match &c.target_mm {
            SetPoint::Constant(v) => Target::Points {
                points: vec![[0.0, *v]],
                hold: c.target_hold,
            },
            SetPoint::Schedule(p) => Target::Points {
                points: p.clone(),
                hold: c.target_hold,
            },
            SetPoint::Sine(w) => Target::Sine(*w),
        };
        let sample_steps = c.sample_steps(step_s);
        Control {
            law: c.law,
            high_a: c.high_a,
            low_a: c.low_a,
            band_mm: c.band_mm,
            resolution_mm: c.resolution_mm,
            noise_mm: c.noise_mm,
            noise_seed: c.noise_seed,
            sample_steps,
            horizon_steps: c.horizon_steps(step_s),
            window_s: c.window_s,
            kp: c.kp_a_per_mm,
            ki: c.ki_a_per_mm_s,
            kd: c.kd_a_s_per_mm,
            sample_period_s: sample_steps as f64 * step_s,
            target,
        }
    }

    /// The set point at `t`, mm (binary search: no allocation, no state).
    #[inline]
    pub(crate) fn target_at(&self, t: f64) -> f64 {
        let (p, hold) = match &self.target {
            Target::Points { points, hold } => (points, *hold),
            Target::Sine(w) => return w.at(t),
        };
        // Index of the first point later than t.
        let j = p.partition_point(|q| q[0] <= t);
        if j == 0 {
            return p[0][1];
        }
        if j == p.len() || hold {
            return p[j - 1][1];
        }
        let (a, b) = (p[j - 1], p[j]);
        a[1] + (b[1] - a[1]) * (t - a[0]) / (b[0] - a[0])
    }

    /// The sensor's reading of a contraction at sample `k` (the `k`-th
    /// sampling instant of the run, from 0), mm: plus its noise (a draw of
    /// ChaCha8 seeded with `noise_seed` on stream `k`), then quantised.
    #[inline]
    pub(crate) fn measure(&self, contraction_mm: f64, k: u64) -> f64 {
        let y = if self.noise_mm > 0.0 {
            let mut rng = ChaCha8Rng::seed_from_u64(self.noise_seed);
            rng.set_stream(k);
            contraction_mm + self.noise_mm * crate::monte_carlo::standard_normal(&mut rng)
        } else {
            contraction_mm
        };
        if self.resolution_mm > 0.0 {
            (y / self.resolution_mm).round() * self.resolution_mm
        } else {
            y
        }
    }

    /// The two-stage switching law: supply current, A.
    #[inline]
    pub(crate) fn switching(&self, target_mm: f64, measured_mm: f64) -> f64 {
        if target_mm <= 0.0 {
            return 0.0;
        }
        let e = target_mm - measured_mm;
        if e > self.band_mm {
            self.high_a
        } else if e > 0.0 {
            self.low_a
        } else {
            0.0
        }
    }

    /// The `pid` law at a sample: supply current, A, and the memory updated.
    /// `u = clamp(kp e + I + D, 0, high_a)` with `e = target - measured`,
    /// `I` the integral `I + ki e Ts`, integrated only up to the value that
    /// puts the unclamped output on the clamp the error pushes towards
    /// (conditional integration: it neither winds up past `high_a` nor
    /// down past 0, and never moves against the error), and
    /// `D = -kd (measured - previous) / Ts` (0 at the first sample). A set
    /// point of 0 or less is off and clears the integral.
    #[inline]
    pub(crate) fn pid(&self, m: &mut PidMemory, target_mm: f64, measured_mm: f64) -> f64 {
        let ts = self.sample_period_s;
        let d = if m.primed {
            -self.kd * (measured_mm - m.last_measured_mm) / ts
        } else {
            0.0
        };
        m.last_measured_mm = measured_mm;
        m.primed = true;
        if target_mm <= 0.0 {
            m.integral_a = 0.0;
            return 0.0;
        }
        let e = target_mm - measured_mm;
        let p = self.kp * e;
        let (old, integral) = (m.integral_a, m.integral_a + self.ki * e * ts);
        // Integrate up to the clamp the error pushes towards, never past it
        // and never backwards (a term P + D already beyond the clamp keeps
        // the integral where it was).
        m.integral_a = if e > 0.0 {
            integral.min(old.max(self.high_a - p - d))
        } else {
            integral.max(old.min(-p - d))
        };
        (p + m.integral_a + d).clamp(0.0, self.high_a)
    }

    /// The currents below `u` that the predictive law may fall back to, in
    /// descending order (`low_a`, then 0).
    #[inline]
    pub(crate) fn fallbacks(&self, u: f64) -> [Option<f64>; 2] {
        let low = (self.low_a < u && self.low_a > 0.0).then_some(self.low_a);
        [low, (u > 0.0).then_some(0.0)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg() -> ControllerConfig {
        ControllerConfig {
            target_mm: SetPoint::Constant(1.0),
            target_hold: false,
            law: ControlLaw::Switching,
            high_a: 7.8,
            low_a: 2.0,
            band_mm: 0.05,
            sample_s: 1e-3,
            horizon_s: 0.01,
            resolution_mm: 0.0,
            noise_mm: 0.0,
            noise_seed: 0,
            window_s: 1.0,
            kp_a_per_mm: 0.0,
            ki_a_per_mm_s: 0.0,
            kd_a_s_per_mm: 0.0,
        }
    }

    #[test]
    fn switching_law_has_two_stages_and_off() {
        let c = Control::new(&cfg(), 1e-4);
        assert_eq!(c.switching(1.0, 0.0), 7.8);
        assert_eq!(c.switching(1.0, 0.97), 2.0);
        assert_eq!(c.switching(1.0, 1.0), 0.0);
        assert_eq!(c.switching(1.0, 1.2), 0.0);
        assert_eq!(c.switching(0.0, -0.5), 0.0);
        assert_eq!(c.sample_steps, 10);
        assert_eq!(c.horizon_steps, 100);
    }

    fn pid(kp: f64, ki: f64, kd: f64) -> Control {
        let mut k = cfg();
        k.law = ControlLaw::Pid;
        k.low_a = 0.0;
        (k.kp_a_per_mm, k.ki_a_per_mm_s, k.kd_a_s_per_mm) = (kp, ki, kd);
        assert!(k.validate("input", 1e-4, 5.0).is_ok());
        Control::new(&k, 1e-4)
    }

    #[test]
    fn pid_law_terms_by_hand() {
        // Ts = sample_s = 1e-3 s (10 steps of 1e-4 s), high_a = 7.8 A.
        // P: 2 A/mm x (1 - 0.25) mm = 1.5 A; beyond 3.9 mm of error it
        // clamps at 7.8 A; a negative error is off.
        let c = pid(2.0, 0.0, 0.0);
        let mut m = PidMemory::default();
        assert_eq!(c.pid(&mut m, 1.0, 0.25), 1.5);
        assert_eq!(c.pid(&mut m, 5.0, 0.0), 7.8);
        assert_eq!(c.pid(&mut m, 1.0, 1.2), 0.0);
        // I: 10 A/(mm s) x 0.5 mm x 1e-3 s = 0.005 A a sample, summed and
        // used at the sample that adds it.
        let c = pid(0.0, 10.0, 0.0);
        let mut m = PidMemory::default();
        assert!((c.pid(&mut m, 1.0, 0.5) - 0.005).abs() < 1e-15);
        assert!((c.pid(&mut m, 1.0, 0.5) - 0.010).abs() < 1e-15);
        // D on the measurement: 0.1 A s/mm x -(0.21 - 0.2) mm / 1e-3 s =
        // -1 A beside the P term's 2 x 0.79 = 1.58 A; the first sample has
        // none, and a step of the set point adds none.
        let c = pid(2.0, 0.0, 0.1);
        let mut m = PidMemory::default();
        assert!((c.pid(&mut m, 1.0, 0.2) - 1.6).abs() < 1e-12);
        assert!((c.pid(&mut m, 1.0, 0.21) - 0.58).abs() < 1e-12);
        assert!((c.pid(&mut m, 2.0, 0.21) - 3.58).abs() < 1e-12);
        // A set point of 0 is off and clears the integral.
        let c = pid(1.0, 100.0, 0.0);
        let mut m = PidMemory::default();
        c.pid(&mut m, 1.0, 0.0);
        assert!(m.integral_a > 0.0);
        assert_eq!(c.pid(&mut m, 0.0, 0.5), 0.0);
        assert_eq!(m.integral_a, 0.0);
    }

    #[test]
    fn pid_integral_does_not_wind_up_while_saturated() {
        // ki = 1000 A/(mm s) at an error of 1 mm adds 1 A a sample (Ts =
        // 1e-3 s). Held 100 samples against the 7.8 A clamp, a free
        // integral would reach 100 A and keep the output at 7.8 A for some
        // 900 samples after the error turned negative. Conditional
        // integration stops it where the output meets the clamp (kp = 0:
        // the integral is the output, 7.8 A after the eighth sample), so
        // the first sample of a small negative error (-0.1 mm: -0.1 A)
        // already brings the current below 7.8 A.
        let c = pid(0.0, 1000.0, 0.0);
        let mut m = PidMemory::default();
        for k in 1..=100 {
            let u = c.pid(&mut m, 1.0, 0.0);
            assert_eq!(u, f64::min(k as f64, 7.8), "sample {k}");
        }
        assert!((m.integral_a - 7.8).abs() < 1e-12, "{m:?}");
        let u = c.pid(&mut m, 1.0, 1.1);
        assert!((u - 7.7).abs() < 1e-12, "{u}");
        // The lower clamp likewise: -2 A a sample reaches exactly 0 (after
        // four samples 7.7 - 8 < 0 is cut to 0), not below, so the next
        // positive error (0.1 mm: +0.1 A) turns the current on at once.
        for _ in 0..100 {
            assert!(c.pid(&mut m, 1.0, 3.0) >= 0.0);
        }
        assert_eq!(m.integral_a, 0.0, "{m:?}");
        assert!((c.pid(&mut m, 1.0, 0.9) - 0.1).abs() < 1e-12, "{m:?}");
        // With a P term the clamp is met by P + I: kp = 2 A/mm at 3 mm of
        // error gives 6 A, so the integral stops at 1.8 A; and a P term
        // alone beyond the clamp (5 mm: 10 A) leaves the integral where it
        // was rather than driving it down.
        let c = pid(2.0, 1000.0, 0.0);
        let mut m = PidMemory::default();
        for _ in 0..10 {
            c.pid(&mut m, 3.0, 0.0);
        }
        assert!((m.integral_a - 1.8).abs() < 1e-12, "{m:?}");
        assert_eq!(c.pid(&mut m, 5.0, 0.0), 7.8);
        assert!((m.integral_a - 1.8).abs() < 1e-12, "{m:?}");
    }

    #[test]
    fn schedule_interpolates_or_holds() {
        let mut k = cfg();
        k.target_mm = SetPoint::Schedule(vec![[1.0, 0.5], [2.0, 1.5]]);
        let c = Control::new(&k, 1e-4);
        assert_eq!(c.target_at(0.0), 0.5);
        assert_eq!(c.target_at(1.5), 1.0);
        assert_eq!(c.target_at(3.0), 1.5);
        k.target_hold = true;
        let c = Control::new(&k, 1e-4);
        assert_eq!(c.target_at(1.5), 0.5);
        assert_eq!(c.target_at(2.0), 1.5);
    }

    #[test]
    fn sensor_quantises_to_nearest() {
        let mut k = cfg();
        k.resolution_mm = 0.01;
        let c = Control::new(&k, 1e-4);
        assert!((c.measure(0.123, 0) - 0.12).abs() < 1e-12);
        assert!((c.measure(0.126, 7) - 0.13).abs() < 1e-12);
    }

    #[test]
    fn sensor_noise_is_gaussian_per_sample_and_repeatable() {
        // 20 000 readings of a contraction of 1 mm with 0.01 mm of noise:
        // their mean lies within 4 standard errors (4 x 0.01 / sqrt(20000)
        // = 2.8e-4 mm) of 1 mm, their standard deviation within 4 of its
        // standard errors (0.01 / sqrt(2 x 20000) = 5e-5 mm) of 0.01 mm.
        // A reading depends on the seed and the sample index only.
        let mut k = cfg();
        k.noise_mm = 0.01;
        k.noise_seed = 42;
        assert!(k.validate("input", 1e-4, 5.0).is_ok());
        let c = Control::new(&k, 1e-4);
        let n = 20_000;
        let y: Vec<f64> = (0..n).map(|i| c.measure(1.0, i)).collect();
        let mean = y.iter().sum::<f64>() / n as f64;
        let sd = (y.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt();
        assert!(
            (mean - 1.0).abs() < 4.0 * 0.01 / (n as f64).sqrt(),
            "{mean}"
        );
        assert!(
            (sd - 0.01).abs() < 4.0 * 0.01 / (2.0 * n as f64).sqrt(),
            "{sd}"
        );
        // Neighbouring samples are independent: their correlation is within
        // 4 / sqrt(n) of 0.
        let r = y
            .windows(2)
            .map(|w| (w[0] - mean) * (w[1] - mean))
            .sum::<f64>()
            / ((n - 1) as f64 * sd * sd);
        assert!(r.abs() < 4.0 / (n as f64).sqrt(), "{r}");
        assert_eq!(c.measure(1.0, 17), y[17]);
        k.noise_seed = 43;
        assert_ne!(Control::new(&k, 1e-4).measure(1.0, 17), y[17]);
        // Noise first, then the quantisation: every reading a multiple of
        // the resolution.
        k.resolution_mm = 0.005;
        let q = Control::new(&k, 1e-4);
        for i in 0..100 {
            let v = q.measure(1.0, i) / 0.005;
            assert!((v - v.round()).abs() < 1e-9, "{v}");
        }
    }

    #[test]
    fn validation_names_the_field() {
        let field = |k: ControllerConfig| {
            k.validate("input", 1e-4, 5.0)
                .unwrap_err()
                .field()
                .map(str::to_string)
        };
        let mut k = cfg();
        k.band_mm = -0.1;
        assert_eq!(field(k).as_deref(), Some("input.band_mm"));
        let mut k = cfg();
        k.law = ControlLaw::Predictive;
        k.horizon_s = 5e-5;
        assert_eq!(field(k).as_deref(), Some("input.horizon_s"));
        let mut k = cfg();
        k.sample_s = 1.5e-4;
        assert_eq!(field(k).as_deref(), Some("input.sample_s"));
        let mut k = cfg();
        k.low_a = 9.0;
        assert_eq!(field(k).as_deref(), Some("input.low_a"));
        let mut k = cfg();
        k.window_s = 6.0;
        assert_eq!(field(k).as_deref(), Some("input.window_s"));
        for bad in [-1e-3, f64::NAN, f64::INFINITY, 2e3] {
            let mut k = cfg();
            k.noise_mm = bad;
            assert_eq!(field(k).as_deref(), Some("input.noise_mm"), "{bad}");
        }
        assert!(cfg().validate("input", 1e-4, 5.0).is_ok());
    }

    #[test]
    fn a_sine_set_point_is_checked_by_field_and_compiled_to_its_values() {
        let sine = |mean_mm, amplitude_mm, frequency_hz, start_s| {
            let mut k = cfg();
            k.target_mm = SetPoint::Sine(SineSetPoint {
                mean_mm,
                amplitude_mm,
                frequency_hz,
                start_s,
            });
            k
        };
        let field = |k: ControllerConfig| {
            k.validate("input", 1e-4, 5.0)
                .unwrap_err()
                .field()
                .map(str::to_string)
        };
        // The trough would ask for -0.5 mm: refused by the mean.
        assert_eq!(
            field(sine(0.5, 1.0, 1.0, 0.0)).as_deref(),
            Some("input.target_mm.mean_mm")
        );
        for (k, name) in [
            (sine(2.0, -1.0, 1.0, 0.0), "input.target_mm.amplitude_mm"),
            (
                sine(2.0, f64::NAN, 1.0, 0.0),
                "input.target_mm.amplitude_mm",
            ),
            (sine(2.0, 1.0, 0.0, 0.0), "input.target_mm.frequency_hz"),
            (
                sine(2.0, 1.0, f64::INFINITY, 0.0),
                "input.target_mm.frequency_hz",
            ),
            (sine(2.0, 1.0, 1.0, -1.0), "input.target_mm.start_s"),
        ] {
            assert_eq!(field(k).as_deref(), Some(name));
        }
        let k = sine(2.0, 1.0, 0.5, 0.25);
        assert!(k.validate("input", 1e-4, 5.0).is_ok());
        assert_eq!(k.max_target_mm(), 3.0);
        // Compiled: the mean before the start, then 2 + sin(pi (t - 0.25)):
        // the crest a quarter period (0.5 s) in, the mean half a period in,
        // the trough at three quarters (rounding of sin near pi: 1e-15).
        let c = Control::new(&k, 1e-4);
        assert_eq!(c.target_at(0.0), 2.0);
        for (t, want) in [(0.75, 3.0), (1.25, 2.0), (1.75, 1.0), (2.25, 2.0)] {
            assert!(
                (c.target_at(t) - want).abs() < 1e-15,
                "{t}: {}",
                c.target_at(t)
            );
        }
    }

    #[test]
    fn regression_the_predictions_count_against_the_step_limit() {
        // A 1 s horizon (10^4 steps of 1e-4 s, the most a horizon may span)
        // sampled every step was accepted for any run the step count
        // allowed, and ran for hours. Each sample predicts at most twice
        // (the switching current, then the holding current): 40 s are
        // 4e5 steps and 4e5 x 2 x 1e4 = 8e9 predicted steps, 8.0004e9 in
        // all, within 1e10; 100 s are 1e6 + 1e6 x 2 x 1e4 = 2.0001e10.
        let mut k = cfg();
        k.law = ControlLaw::Predictive;
        k.sample_s = 1e-4;
        k.horizon_s = 1.0;
        assert_eq!(k.model_steps(4e5, 1e-4), 8.0004e9);
        assert!(k.validate("input", 1e-4, 40.0).is_ok());
        let e = k.validate("input", 1e-4, 100.0).unwrap_err();
        assert_eq!(e.field(), Some("input.horizon_s"));
        let text = e.to_string();
        assert!(
            text.contains("up to 2.0001e10 model steps")
                && text.contains("2 x 10000 steps at each of 1000000 samples"),
            "{text}"
        );
        // The switching law predicts nothing: the same run is within the limit.
        k.law = ControlLaw::Switching;
        assert!(k.validate("input", 1e-4, 100.0).is_ok());
    }
}
