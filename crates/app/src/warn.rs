//! Warnings with reasons: the checks every command applies to its results
//! before reporting them. One home per check, so every front end warns alike,
//! with the same code (`Warning::code`) and the same sentence.
//!
//! | code | when |
//! |---|---|
//! | `strain-beyond-limit` | a fiber strain beyond what the material recovers (or the limit asked for) |
//! | `stress-beyond-limit` | a fiber stress beyond the material's limit |
//! | `temperature-beyond-model` | a temperature above [`MODEL_MAX_C`]: a fiber heated (`bend --heat`, `--temperature-c`), a drive's steady temperature (a design's, an actuator's), a pulse's or a simulated run's peak |
//! | `on-search-bound` | an optimum on the bound of its search range |
//! | `stays-martensite` | a current that never heats the fiber to As, or a simulated run that leaves it mostly Martensite: (almost) no contraction |
//! | `beyond-reach` | a bend beyond the reachable angle in its direction |
//! | `life-short` | a run whose expected life falls short of `--cycles` |
//! | `step-dependent` | `simulate --check-step`: a summary figure that moves by more than 1 % (estimated) when the time step is halved (`cmd::simulate::step_check`; a frequency response's figures, `cmd::frequency`) |
//! | `not-periodic` | a frequency response whose last period still drifts (its lowest or highest contraction moved by more than `cmd::frequency::DRIFT_FRACTION` of the largest stroke from the period before): the settling time is too short |
//! | `not-quasi-static` | a frequency response whose lowest frequency's period does not bring the fibers within `cmd::frequency::QUASI_STATIC_SHORTFALL` of the temperatures a constant on and off current hold, so its bandwidth is relative to a falling response |

use crate::format::number;
use crate::study::Study;

/// Highest temperature the fiber model describes, degC: the one limit of
/// every front end, [`smact::fiber::range::MODEL_MAX_C`] (NiTi is shape-set
/// at 400-550 C).
pub const MODEL_MAX_C: f64 = smact::fiber::range::MODEL_MAX_C;

/// Relative margin before a limit is said to be exceeded: limits are
/// engineering figures given to two or three digits, so a result within
/// 0.1 % of one is on it, not beyond it.
const LIMIT_MARGIN: f64 = 1e-3;

/// Whether `value` is beyond `limit` by more than [`LIMIT_MARGIN`] (false
/// for a value that is not finite: that is an error elsewhere, not a warning).
fn beyond(value: f64, limit: f64) -> bool {
    value.is_finite() && value > limit * (1.0 + LIMIT_MARGIN)
}

/// A fiber strain (tension positive) beyond `limit` (dimensionless).
pub fn strain(s: &mut Study, what: &str, strain: f64, limit: f64, why: &str) {
    if beyond(strain, limit) {
        s.warn(
            "strain-beyond-limit",
            format!(
                "{what}: fiber strain {} % is beyond {} % ({why})",
                number(strain * 100.0),
                number(limit * 100.0)
            ),
        );
    }
}

/// A fiber stress beyond `limit_mpa`.
pub fn stress(s: &mut Study, what: &str, stress_mpa: f64, limit_mpa: f64, why: &str) {
    if beyond(stress_mpa, limit_mpa) {
        s.warn(
            "stress-beyond-limit",
            format!(
                "{what}: fiber stress {} MPa is beyond {} MPa ({why})",
                number(stress_mpa),
                number(limit_mpa)
            ),
        );
    }
}

/// A temperature above [`MODEL_MAX_C`].
pub fn temperature(s: &mut Study, what: &str, temperature_c: f64) {
    if temperature_c.is_finite() && temperature_c > MODEL_MAX_C {
        s.warn(
            "temperature-beyond-model",
            format!(
                "{what}: {} C is above {MODEL_MAX_C} C, {}",
                number(temperature_c),
                smact::fiber::range::MODEL_MAX_WHY
            ),
        );
    } else if temperature_c.is_infinite() {
        s.warn(
            "temperature-beyond-model",
            format!("{what}: the temperature grows without bound"),
        );
    }
}

/// An optimum `value` of `name` on a bound of its search range `[lo, hi]`
/// (`flag` is the option that sets the bound). `tol` is how close counts as
/// on the bound, in the variable's unit.
pub fn on_bound(
    s: &mut Study,
    name: &str,
    value: f64,
    (lo, hi): (f64, f64),
    tol: f64,
    flags: (&str, &str),
) {
    let which = if (value - hi).abs() <= tol {
        Some(("upper", hi, flags.1))
    } else if (value - lo).abs() <= tol {
        Some(("lower", lo, flags.0))
    } else {
        None
    };
    if let Some((side, bound, flag)) = which {
        s.warn(
            "on-search-bound",
            format!(
                "the optimum's {name} = {} lies on the {side} bound of the search ({flag} {}): \
                 a better design may lie beyond it; widen {flag} to check",
                number(value),
                number(bound)
            ),
        );
    }
}

/// A current whose temperature `temperature_c` stays below As: the fiber
/// remains Martensite and the actuator does not contract.
pub fn stays_martensite(s: &mut Study, what: &str, temperature_c: f64, as_c: f64) {
    if temperature_c.is_finite() && temperature_c < as_c {
        s.warn(
            "stays-martensite",
            format!(
                "{what} heats the fibers to {} C only, below As = {} C: they stay Martensite \
                 and the actuator does not contract",
                number(temperature_c),
                number(as_c)
            ),
        );
    }
}

/// A bend of `angle_deg` where `reach_deg` is the most the limits allow.
pub fn beyond_reach(s: &mut Study, what: &str, angle_deg: f64, reach_deg: f64, limits: &str) {
    if angle_deg.abs() > reach_deg * (1.0 + LIMIT_MARGIN) {
        s.warn(
            "beyond-reach",
            format!(
                "{what}: {} deg is beyond the reachable {} deg in this direction ({limits})",
                number(angle_deg.abs()),
                number(reach_deg)
            ),
        );
    }
}

/// Life checks of every table in a study that has `stress_mpa` and
/// `fiber_strain` columns (force-stroke curves, design candidates, maps):
/// a `life_cycles` column from the material's fatigue table (a number, or
/// text beyond either end of the table), and a warning when a stress
/// exceeds the table's one-cycle limit (the wire yields or breaks in its
/// first cycles). A material without a table of its own is checked against
/// Flexinol's, and the warning says so; it gets no life column.
pub fn life_and_stress(s: &mut Study, what: &str, own: Option<&smact::fiber::FatigueTable>) {
    let (one_cycle, whose) = one_cycle_limit(own);
    let mut worst: Option<f64> = None;
    for t in &mut s.tables {
        let (Some(stress), Some(strain)) = (t.numbers("stress_mpa"), t.numbers("fiber_strain"))
        else {
            continue;
        };
        if let Some(m) = stress
            .iter()
            .copied()
            .filter(|v| v.is_finite())
            .reduce(f64::max)
        {
            worst = Some(worst.map_or(m, |w: f64| w.max(m)));
        }
        if let Some(table) = own
            && t.column("life_cycles").is_none()
        {
            t.columns.push("life_cycles".into());
            for (row, (&sig, &eps)) in t.rows.iter_mut().zip(stress.iter().zip(&strain)) {
                row.push(life_value(table.life(sig, eps)));
            }
        }
    }
    if let Some(w) = worst {
        stress(s, what, w, one_cycle, whose);
    }
}

/// [`temperature`] of a resolved drive's fiber temperature (none for a
/// fixed fraction), the warning naming the drive.
pub fn phase_temperature(s: &mut Study, drive: &str, phase: &smact::actuator::Phase) {
    if let smact::actuator::Phase::Heated { temperature_c, .. } = *phase {
        temperature(s, &format!("{drive}, fiber temperature"), temperature_c);
    }
}

/// A temperature check of every table in a study that has a
/// `fiber_temperature_c` column (design candidates: a supply current's
/// steady fiber temperature depends on the design): one warning, at the
/// hottest row, when a row is above [`MODEL_MAX_C`].
pub fn table_temperatures(s: &mut Study, what: &str) {
    let hottest = s
        .tables
        .iter()
        .filter_map(|t| t.numbers("fiber_temperature_c"))
        .flatten()
        .reduce(f64::max); // f64::max skips the blanks (NaN) of fraction drives
    if let Some(t) = hottest {
        temperature(s, &format!("{what}, hottest fiber"), t);
    }
}

/// The stress at which the wire yields or breaks in its first cycles, MPa:
/// the first point of the material's fatigue table, or of Flexinol's when it
/// has none (and the reason, for the warning's sentence).
pub fn one_cycle_limit(own: Option<&smact::fiber::FatigueTable>) -> (f64, &'static str) {
    match own {
        Some(t) => (
            t.first().stress_mpa,
            "the one-cycle limit of the material's fatigue table",
        ),
        None => (
            smact::fiber::FatigueTable::flexinol().first().stress_mpa,
            "the one-cycle limit of Flexinol's fatigue table; the material has none of its own, docs/MODEL-life.md",
        ),
    }
}

/// Martensite fraction above which a run's fibers count as still mostly
/// Martensite (less than half of the wire's recoverable strain recovered).
pub const MOSTLY_MARTENSITE: f64 = 0.5;

/// One simulated run for [`simulated_runs`]: its name in a warning (`the
/// run`, `sweep value 4.2`, `run 17`), its summary and its material's
/// one-cycle stress limit ([`one_cycle_limit`]).
pub struct SimulatedRun<'a> {
    /// The run's name in a sentence.
    pub label: String,
    /// Its summary figures.
    pub summary: &'a smact::sim::RunSummary,
    /// Its material's one-cycle stress limit, MPa, and where it comes from.
    pub one_cycle: (f64, &'static str),
}

/// The model-limit checks of simulated runs (a scenario's run, a sweep's
/// runs, a Monte Carlo analysis's): a peak fiber temperature above
/// [`MODEL_MAX_C`], a peak fiber stress beyond the one-cycle limit, and a
/// current that never moves the actuator (no lag: the contraction never
/// reaches the motion threshold) while the driven fibers stay mostly
/// Martensite ([`MOSTLY_MARTENSITE`]; an actuator started warm, Austenite,
/// that does not move is not warned of). One warning per check over all the runs, naming
/// the runs it concerns (up to five) and the worst value among them. A fiber
/// strain beyond the actuator's `max_fiber_strain` is not checked here: the
/// simulator refuses it as an error.
pub fn simulated_runs(s: &mut Study, runs: &[SimulatedRun<'_>]) {
    let n = runs.len();
    // "run 2" alone, or "3 of 11 runs (run 1, run 4, run 7)", five named at most.
    let who = |hit: &[&SimulatedRun<'_>]| -> String {
        if hit.len() == 1 {
            return hit[0].label.clone();
        }
        let names: Vec<&str> = hit.iter().take(5).map(|r| r.label.as_str()).collect();
        let tail = match hit.len() - names.len() {
            0 => String::new(),
            more => format!(" and {more} more"),
        };
        format!("{} of {n} runs ({}{tail})", hit.len(), names.join(", "))
    };
    // `temperature` words the warning (and a runaway, +inf, is above too).
    let hot: Vec<&SimulatedRun<'_>> = runs
        .iter()
        .filter(|r| r.summary.peak_temperature_c > MODEL_MAX_C)
        .collect();
    if !hot.is_empty() {
        let worst = hot
            .iter()
            .map(|r| r.summary.peak_temperature_c)
            .fold(f64::NEG_INFINITY, f64::max);
        temperature(s, &format!("{}, peak fiber temperature", who(&hot)), worst);
    }
    let strained: Vec<&SimulatedRun<'_>> = runs
        .iter()
        .filter(|r| beyond(r.summary.peak_stress_mpa, r.one_cycle.0))
        .collect();
    if let Some(w) = strained.iter().max_by(|a, b| {
        (a.summary.peak_stress_mpa / a.one_cycle.0)
            .total_cmp(&(b.summary.peak_stress_mpa / b.one_cycle.0))
    }) {
        stress(
            s,
            &format!(
                "{} at {} peak",
                who(&strained),
                if strained.len() == 1 { "its" } else { "their" }
            ),
            w.summary.peak_stress_mpa,
            w.one_cycle.0,
            w.one_cycle.1,
        );
    }
    let cold: Vec<&SimulatedRun<'_>> = runs
        .iter()
        .filter(|r| {
            let m = r.summary;
            m.current_on_s.is_some() && m.lag_s.is_none() && m.min_rm > MOSTLY_MARTENSITE
        })
        .collect();
    if !cold.is_empty() {
        let rm = cold
            .iter()
            .map(|r| r.summary.min_rm)
            .fold(f64::INFINITY, f64::min);
        let peak = cold
            .iter()
            .map(|r| r.summary.peak_temperature_c)
            .fold(f64::NEG_INFINITY, f64::max);
        s.warn(
            "stays-martensite",
            format!(
                "{}: the current heats the driven fibers to {} C at most, which leaves them mostly \
                 Martensite (Martensite fraction {}), and the actuator never contracts by \
                 the {} mm that counts as motion: a larger current, a longer pulse or a warmer \
                 start heats them through As (raised by the load's stress)",
                who(&cold),
                number(peak),
                if cold.len() == 1 {
                    number(rm)
                } else {
                    format!("at least {}", number(rm))
                },
                number(cold[0].summary.motion_threshold_mm)
            ),
        );
    }
}

/// The model-limit warnings of one simulated run of `scenario`
/// ([`simulated_runs`] with its driven actuator's material's one-cycle
/// limit), named `label` ("the run", "sweep value 4.2"): what `smact
/// simulate` says of a run, and Python's `Simulator.run()`.
pub fn of_simulated_run(
    s: &mut Study,
    scenario: &smact::sim::Scenario,
    summary: &smact::sim::RunSummary,
    label: String,
) -> crate::Result<()> {
    let m = scenario.actuator.spec("actuator")?.fiber_material()?;
    let run = SimulatedRun {
        label,
        summary,
        one_cycle: one_cycle_limit(m.fatigue.as_ref()),
    };
    simulated_runs(s, std::slice::from_ref(&run));
    Ok(())
}

/// A life as a table value: the number of cycles, or why there is none.
pub fn life_value(life: smact::fiber::fatigue::Life) -> crate::study::Value {
    use smact::fiber::fatigue::Life;
    match life {
        Life::Cycles(n) => crate::study::Value::Num(n),
        Life::Beyond { last_cycles } => {
            crate::study::Value::Text(format!("more than {}", number(last_cycles)))
        }
        Life::Below { first_cycles } => {
            crate::study::Value::Text(format!("less than {}", number(first_cycles)))
        }
    }
}

/// A figure that moves by more than the step check's tolerance when the
/// step is halved.
pub struct StepMove<'a> {
    /// Whose figure ("the run", "sweep value 4.2", "the frequency response").
    pub what: &'a str,
    /// The figure's key.
    pub name: &'a str,
    /// Its value at the step.
    pub value: f64,
    /// The step, in words ("time.step_s = 0.001 s").
    pub step: &'a str,
    /// Its value at half the step.
    pub at_half: f64,
    /// The estimated relative error.
    pub relative_error: f64,
    /// What to do about it.
    pub advice: &'a str,
}

/// The `step-dependent` warning of a [`StepMove`].
pub fn step_dependent(s: &mut Study, m: &StepMove<'_>) {
    s.warn(
        "step-dependent",
        format!(
            "{}: {} is {} at {} and {} at half that step, an estimated error of {} % (twice the \
             change, the results converging at first order in the step); {}",
            m.what,
            m.name,
            number(m.value),
            m.step,
            number(m.at_half),
            number(100.0 * m.relative_error),
            m.advice
        ),
    );
}

/// A frequency response's points that have not reached their periodic
/// steady state: `(frequency_hz, drift_mm)` of each, the sweep's largest
/// stroke and the settling time they ran.
pub fn not_periodic(s: &mut Study, drifting: &[(f64, f64)], largest_mm: f64, settle_s: f64) {
    let Some(worst) = drifting.iter().max_by(|a, b| a.1.total_cmp(&b.1)) else {
        return;
    };
    let at: Vec<String> = drifting
        .iter()
        .take(5)
        .map(|(f, _)| format!("{} Hz", number(*f)))
        .collect();
    let more = match drifting.len().saturating_sub(5) {
        0 => String::new(),
        n => format!(" and {n} more"),
    };
    s.warn(
        "not-periodic",
        format!(
            "frequency response at {}{more}: the contraction still drifts from one period to the next \
             (by up to {} mm at {} Hz, against a largest stroke of {} mm) after {} s of settling, so \
             the figures there are not the periodic steady state's: raise frequency_response.settle_s",
            at.join(", "),
            number(worst.1),
            number(worst.0),
            number(largest_mm),
            number(settle_s)
        ),
    );
}

/// A frequency response whose lowest frequency `from_hz` is not
/// quasi-static: its period (`low`) falls short of the steady temperatures
/// `(hot, cold)` by `shortfall` of their difference.
pub fn not_quasi_static(
    s: &mut Study,
    from_hz: f64,
    low: &smact::sim::frequency::CyclePoint,
    (hot, cold): (f64, f64),
    shortfall: f64,
) {
    s.warn(
        "not-quasi-static",
        format!(
            "frequency response: at the lowest frequency, {} Hz, the fibers swing between {} and {} C, \
             short of the {} and {} C a constant on and off current hold by {} % of the difference, so \
             that period is not quasi-static and the bandwidth is relative to a response already \
             falling: lower frequency_response.from_hz",
            number(from_hz),
            number(low.temperature_min_c),
            number(low.temperature_max_c),
            number(cold),
            number(hot),
            number(100.0 * shortfall)
        ),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_warn_only_beyond_their_margin() {
        let mut s = Study::new("t");
        strain(&mut s, "x", 0.04, 0.04, "recoverable");
        strain(&mut s, "x", 0.04 * (1.0 + 0.5e-3), 0.04, "recoverable");
        assert!(s.warnings.is_empty());
        strain(&mut s, "x", 0.0567, 0.04, "recoverable");
        assert_eq!(s.warnings.len(), 1);
        assert!(s.warnings[0].message.contains("5.67 %"), "{:?}", s.warnings);
    }

    #[test]
    fn on_bound_names_the_flag() {
        let mut s = Study::new("t");
        on_bound(
            &mut s,
            "notches",
            24.0,
            (1.0, 24.0),
            0.5,
            ("--notches-min", "--notches-max"),
        );
        assert!(
            s.warnings[0].message.contains("--notches-max 24"),
            "{:?}",
            s.warnings
        );
        let mut s = Study::new("t");
        on_bound(
            &mut s,
            "notches",
            12.0,
            (1.0, 24.0),
            0.5,
            ("--notches-min", "--notches-max"),
        );
        assert!(s.warnings.is_empty());
    }

    /// A run of 1 s at 1e-4 s that the current heats from t = 0, moves
    /// (lag 50 ms) and leaves Austenite, at 250 C and 190 MPa: within every
    /// limit.
    fn quiet_run() -> smact::sim::RunSummary {
        smact::sim::RunSummary {
            steps: 10_000,
            step_s: 1e-4,
            duration_s: 1.0,
            current_on_s: Some(0.0),
            lag_s: Some(0.05),
            rise_time_s: Some(0.1),
            peak_contraction_mm: 2.0,
            peak_time_s: 0.5,
            final_contraction_mm: 2.0,
            settling_time_s: Some(0.3),
            peak_temperature_c: 250.0,
            peak_stress_mpa: 190.0,
            peak_fiber_strain: 0.03,
            min_rm: 0.0,
            energy_j: 30.0,
            work_j: 0.005,
            work_out_j: 0.005,
            efficiency: Some(0.005 / 30.0),
            motion_threshold_mm: 0.01,
            settling_band: 0.02,
            control: None,
        }
    }

    fn check(summaries: &[smact::sim::RunSummary]) -> Study {
        let mut s = Study::new("t");
        let runs: Vec<SimulatedRun<'_>> = summaries
            .iter()
            .enumerate()
            .map(|(i, m)| SimulatedRun {
                label: format!("run {i}"),
                summary: m,
                one_cycle: (600.0, "a 600 MPa limit"),
            })
            .collect();
        simulated_runs(&mut s, &runs);
        s
    }

    #[test]
    fn simulated_runs_warn_at_their_limits_only() {
        let ok = quiet_run();
        assert!(check(std::slice::from_ref(&ok)).warnings.is_empty());
        // On the limits: 400 C is the model's edge, 600 MPa * (1 + 1e-3)
        // the stress margin.
        let mut edge = ok.clone();
        edge.peak_temperature_c = MODEL_MAX_C;
        edge.peak_stress_mpa = 600.0 * (1.0 + 0.5e-3);
        assert!(check(&[edge]).warnings.is_empty());
        let mut hot = ok.clone();
        hot.peak_temperature_c = 401.0;
        hot.peak_stress_mpa = 700.0;
        let w = check(&[hot]).warnings;
        let codes: Vec<&str> = w.iter().map(|w| w.code.as_str()).collect();
        assert_eq!(codes, ["temperature-beyond-model", "stress-beyond-limit"]);
        assert!(w[1].message.contains("700 MPa") && w[1].message.contains("a 600 MPa limit"));
        let mut runaway = ok.clone();
        runaway.peak_temperature_c = f64::INFINITY;
        assert!(
            check(&[runaway]).warnings[0]
                .message
                .contains("without bound")
        );
    }

    #[test]
    fn only_runs_that_never_move_and_stay_martensite_are_cold() {
        let ok = quiet_run();
        // Heated, never moving, fraction 0.9: warned.
        let mut cold = ok.clone();
        cold.lag_s = None;
        cold.min_rm = 0.9;
        cold.peak_temperature_c = 70.0;
        let w = check(std::slice::from_ref(&cold)).warnings;
        assert_eq!(w.len(), 1);
        assert_eq!(w[0].code, "stays-martensite");
        assert!(w[0].message.contains("70 C") && w[0].message.contains("0.01 mm"));
        // Moving, even if partly Martensite (a short pulse): not warned.
        let mut partial = ok.clone();
        partial.min_rm = 0.9;
        assert!(check(&[partial]).warnings.is_empty());
        // Not moving because it started Austenite (warm), or never heated:
        // not warned.
        let mut warm = ok.clone();
        warm.lag_s = None;
        warm.min_rm = 0.0;
        let mut off = cold.clone();
        off.current_on_s = None;
        assert!(check(&[warm, off]).warnings.is_empty());
    }

    #[test]
    fn one_warning_names_at_most_five_of_the_runs_it_concerns() {
        let mut runs = vec![quiet_run(); 9];
        for r in &mut runs[1..8] {
            r.peak_temperature_c = 450.0;
        }
        runs[4].peak_temperature_c = 512.0;
        let w = check(&runs).warnings;
        assert_eq!(w.len(), 1);
        assert!(
            w[0].message
                .starts_with("7 of 9 runs (run 1, run 2, run 3, run 4, run 5 and 2 more)"),
            "{}",
            w[0].message
        );
        // The worst of them is the value quoted.
        assert!(w[0].message.contains("512 C"), "{}", w[0].message);
        // One run of several is named alone.
        let mut runs = vec![quiet_run(); 3];
        runs[2].peak_temperature_c = 450.0;
        assert!(check(&runs).warnings[0].message.starts_with("run 2, peak"));
    }

    #[test]
    fn temperatures_above_the_model_warn() {
        let mut s = Study::new("t");
        temperature(&mut s, "peak", 273.8);
        assert!(s.warnings.is_empty());
        temperature(&mut s, "peak", 7728.1);
        assert_eq!(s.warnings[0].code, "temperature-beyond-model");
    }
}
