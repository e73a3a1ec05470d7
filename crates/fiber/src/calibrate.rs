//! Calibration of the thermal constants C and a (Eq. 3.3) from a measured
//! temperature record: the thesis's "future work" (Chapter 6), which notes
//! that C and a computed from handbook data are unreliable and should be
//! identified from measurements.
//!
//! The model is Eq. 3.1 with the current held constant between samples
//! (zero-order hold), integrated exactly from the first measured temperature.
//! The fit is a Levenberg-Marquardt least-squares fit over `ln C`, `ln a`
//! (which keeps both positive) and optionally the ambient temperature, with
//! the Jacobian from exact forward sensitivities of the recursion
//! `T_{k+1} = T_ss + (T_k - T_ss) e^{-a dt}`.

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::storage::Owned;
use nalgebra::{DVector, Dyn, OMatrix, U3};

use crate::error::FiberError;
use crate::thermal::ThermalModel;

/// One sample of a temperature record.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThermalSample {
    /// Time, s (strictly increasing along a record).
    pub time_s: f64,
    /// Current in one fiber from this sample to the next, A.
    pub current_a: f64,
    /// Measured temperature, degC.
    pub temperature_c: f64,
}

/// Result of a thermal calibration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThermalFit {
    /// The fitted constants.
    pub model: ThermalModel,
    /// Root-mean-square residual of the fit, degC.
    pub rms_residual_c: f64,
    /// Residual evaluations used.
    pub evaluations: usize,
}

/// Checks a record: at least 3 samples, finite numbers, increasing time,
/// non-negative current. Errors name the row (1-based) and the column.
pub fn validate_record(record: &[ThermalSample]) -> Result<(), FiberError> {
    if record.len() < 3 {
        return Err(FiberError::invalid(
            "samples",
            record.len() as f64,
            "a record needs at least 3 samples",
        ));
    }
    for (k, s) in record.iter().enumerate() {
        let row = k + 1;
        for (name, v) in [
            ("time_s", s.time_s),
            ("current_a", s.current_a),
            ("temperature_c", s.temperature_c),
        ] {
            if !v.is_finite() {
                return Err(FiberError::invalid(
                    &format!("row {row} {name}"),
                    v,
                    "must be a finite number",
                ));
            }
        }
        crate::range::MEASURED_TEMPERATURE_C.check(
            &format!("row {row} temperature_c"),
            s.temperature_c,
            FiberError::invalid,
        )?;
        if s.current_a < 0.0 {
            return Err(FiberError::invalid(
                &format!("row {row} current_a"),
                s.current_a,
                "must not be negative",
            ));
        }
        if k > 0 && s.time_s <= record[k - 1].time_s {
            return Err(FiberError::invalid(
                &format!("row {row} time_s"),
                s.time_s,
                format!(
                    "must be after the previous row's time ({} s)",
                    record[k - 1].time_s
                ),
            ));
        }
    }
    Ok(())
}

/// Temperatures the model predicts at the record's sample times, starting
/// from the first measured temperature.
pub fn simulate_record(model: &ThermalModel, record: &[ThermalSample]) -> Vec<f64> {
    let mut out = Vec::with_capacity(record.len());
    let mut t = record.first().map_or(model.ambient_c, |s| s.temperature_c);
    out.push(t);
    for w in record.windows(2) {
        t = model.step(t, w[0].current_a, w[1].time_s - w[0].time_s);
        out.push(t);
    }
    out
}

struct Problem<'a> {
    record: &'a [ThermalSample],
    /// `[ln C, ln a, ambient]`.
    p: nalgebra::Vector3<f64>,
    fit_ambient: bool,
}

impl Problem<'_> {
    fn model(&self) -> ThermalModel {
        ThermalModel::linear(self.p[0].exp(), self.p[1].exp(), self.p[2])
    }
}

impl LeastSquaresProblem<f64, Dyn, U3> for Problem<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, U3>;
    type ParameterStorage = Owned<f64, U3>;

    fn set_params(&mut self, x: &nalgebra::Vector3<f64>) {
        self.p = *x;
    }

    fn params(&self) -> nalgebra::Vector3<f64> {
        self.p
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        let sim = simulate_record(&self.model(), self.record);
        let r = DVector::from_iterator(
            sim.len(),
            sim.iter()
                .zip(self.record)
                .map(|(m, s)| m - s.temperature_c),
        );
        r.iter().all(|v| v.is_finite()).then_some(r)
    }

    fn jacobian(&self) -> Option<OMatrix<f64, Dyn, U3>> {
        let m = self.model();
        let n = self.record.len();
        let mut j = OMatrix::<f64, Dyn, U3>::zeros(n);
        let (mut t, mut d_c, mut d_a, mut d_amb) = (self.record[0].temperature_c, 0.0, 0.0, 0.0);
        for k in 1..n {
            let i2 = self.record[k - 1].current_a.powi(2);
            let dt = self.record[k].time_s - self.record[k - 1].time_s;
            let e = (-m.a * dt).exp();
            let t_ss = m.ambient_c + m.c * i2 / m.a;
            // Forward sensitivities of T_k = T_ss + (T_{k-1} - T_ss) e.
            let new_d_c = (i2 / m.a) * (1.0 - e) + e * d_c;
            let new_d_a = (-m.c * i2 / (m.a * m.a)) * (1.0 - e) - dt * e * (t - t_ss) + e * d_a;
            let new_d_amb = (1.0 - e) + e * d_amb;
            t = t_ss + (t - t_ss) * e;
            (d_c, d_a, d_amb) = (new_d_c, new_d_a, new_d_amb);
            // Chain rule for the log parameters.
            j[(k, 0)] = d_c * m.c;
            j[(k, 1)] = d_a * m.a;
            // A held ambient has a zero column, so LM leaves it where it started.
            j[(k, 2)] = if self.fit_ambient { d_amb } else { 0.0 };
        }
        j.iter().all(|v| v.is_finite()).then_some(j)
    }
}

/// Fits C and a (and the ambient temperature when `fit_ambient`) to a
/// record, starting from `guess`.
///
/// ```
/// use smact_fiber::calibrate::{fit_thermal, simulate_record, ThermalSample};
/// use smact_fiber::ThermalModel;
/// let truth = ThermalModel::linear(2120.0, 2.0, 25.0);
/// // A 0.3 A pulse of 0.5 s, then cooling, sampled every 10 ms.
/// let mut rec: Vec<ThermalSample> = (0..200)
///     .map(|k| ThermalSample { time_s: k as f64 * 0.01, current_a: if k < 50 { 0.3 } else { 0.0 }, temperature_c: 0.0 })
///     .collect();
/// rec[0].temperature_c = 25.0;
/// let temps = simulate_record(&truth, &rec);
/// for (s, t) in rec.iter_mut().zip(temps) { s.temperature_c = t; }
/// let guess = ThermalModel::linear(4000.0, 0.6, 25.0);
/// let fit = fit_thermal(&rec, guess, false).unwrap();
/// assert!((fit.model.c / 2120.0 - 1.0).abs() < 1e-6 && (fit.model.a / 2.0 - 1.0).abs() < 1e-6);
/// ```
pub fn fit_thermal(
    record: &[ThermalSample],
    guess: ThermalModel,
    fit_ambient: bool,
) -> Result<ThermalFit, FiberError> {
    validate_record(record)?;
    if !(guess.c > 0.0 && guess.a > 0.0 && guess.ambient_c.is_finite()) {
        return Err(FiberError::invalid(
            "guess",
            guess.c.min(guess.a),
            "the initial C and a must be positive",
        ));
    }
    let heated = record.iter().any(|s| s.current_a > 0.0);
    if !heated {
        return Err(FiberError::Unreachable {
            what: "thermal calibration".into(),
            detail: "the record has no current, so C cannot be identified".into(),
        });
    }
    // The data must move: a record at one temperature (a thermocouple off
    // the wire, a stuck logger) carries no information on C or a, and the
    // fit would drive them to any extreme (a = 6.5e-39 was reported).
    let (lo, hi) = record
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |a, s| {
            (a.0.min(s.temperature_c), a.1.max(s.temperature_c))
        });
    if hi - lo < MIN_SPAN_C {
        return Err(FiberError::Unreachable {
            what: "thermal calibration".into(),
            detail: format!(
                "the measured temperature spans only {} C ({lo} to {hi} C), less than \
                 {MIN_SPAN_C} C: a record that does not heat cannot identify C and a",
                hi - lo
            ),
        });
    }
    let problem = Problem {
        record,
        p: nalgebra::Vector3::new(guess.c.ln(), guess.a.ln(), guess.ambient_c),
        fit_ambient,
    };
    let (done, report) = LevenbergMarquardt::new().minimize(problem);
    let model = done.model();
    if !(report.termination.was_successful() && model.c.is_finite() && model.a.is_finite()) {
        return Err(FiberError::Unreachable {
            what: "thermal calibration".into(),
            detail: format!("the fit did not converge ({:?})", report.termination),
        });
    }
    identifiable(&done, fit_ambient)?;
    for (name, v) in [
        ("thermal_c_c_per_a2s", model.c),
        ("thermal_a_per_s", model.a),
    ] {
        let range = crate::range::lookup(crate::MATERIAL_RANGES, name);
        if !range.contains(v) {
            return Err(FiberError::Unreachable {
                what: "thermal calibration".into(),
                detail: format!(
                    "the fit ran to {name} = {v:e}, outside the material's range ({}): \
                     the record does not determine it",
                    range.allowed()
                ),
            });
        }
    }
    let sim = simulate_record(&model, record);
    let ss: f64 = sim
        .iter()
        .zip(record)
        .map(|(m, s)| (m - s.temperature_c).powi(2))
        .sum();
    Ok(ThermalFit {
        model,
        rms_residual_c: (ss / record.len() as f64).sqrt(),
        evaluations: report.number_of_evaluations,
    })
}

/// Smallest temperature span of a record that can be calibrated, degC (a
/// tenth of a thermocouple's resolution).
pub const MIN_SPAN_C: f64 = 0.01;

pub use crate::fit::MIN_RECIPROCAL_CONDITION;

/// Refuses a fit whose Jacobian (in `ln C`, `ln a` and the ambient) is
/// rank-deficient at the solution: the rank rule of every fit,
/// [`crate::fit`]'s (a zero column, or a reciprocal condition number of the
/// scaled normal matrix at most [`MIN_RECIPROCAL_CONDITION`]).
fn identifiable(done: &Problem<'_>, fit_ambient: bool) -> Result<(), FiberError> {
    let refuse = |detail: String| FiberError::Unreachable {
        what: "thermal calibration".into(),
        detail,
    };
    let Some(j) = done.jacobian() else {
        return Err(refuse(
            "the model's sensitivities are not finite at the fit".into(),
        ));
    };
    let n = if fit_ambient { 3 } else { 2 };
    let names = ["C", "a", "the ambient temperature"];
    let j = j.columns(0, n).into_owned();
    crate::fit::inverse_normal(&j, &names[..n], "the record")
        .map(drop)
        .map_err(refuse)
}
