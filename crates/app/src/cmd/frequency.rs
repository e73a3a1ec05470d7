//! `smact simulate SCENARIO` of a scenario with a `[frequency_response]`
//! table: the actuator, driven by PWM (open loop) or by its controller
//! tracking a sine set point (closed loop), run at each frequency of a
//! log-spaced range to its periodic steady state (`smact_sim::frequency`),
//! in parallel; reported as a table of the last period's figures per
//! frequency (stroke, extremes, first harmonics and phases of contraction
//! and temperature, Martensite range, mean power, drift; closed loop the
//! tracking gain and error too), the -3 dB bandwidths and the highest
//! frequency that gives the required stroke, and a two-panel figure
//! (stroke and phase against frequency, log axes). Memory: each run keeps
//! two periods of five numbers, whatever its settling time.

use std::path::Path;

#[allow(unused_imports)]
use crate::prelude::*;
use rayon::prelude::*;
use smact::sim::frequency::{Bandwidth, CyclePoint, Drive, FrequencyResponse, unwrap_phases};
use smact::sim::monte_carlo::{MonteCarlo, percentile};
use smact::sim::{RunSummary, ScenarioDoc, Simulator};
use smact_plot::{Figure, Panel, Series};

use crate::format::number;
use crate::study::{Study, Table};

/// A column of the `frequency_response` table: its name and how it is read.
pub type PointColumn = (&'static str, fn(&CyclePoint) -> f64);

/// The columns of the `frequency_response` table: name (unit in the key)
/// and how each is read from a point, in order: the one list the table and
/// its tests read.
pub const COLUMNS: &[PointColumn] = &[
    ("frequency_hz", |p| p.grid.frequency_hz),
    ("period_s", |p| p.grid.period_s),
    ("step_s", |p| {
        p.grid.period_s / p.grid.steps_per_cycle as f64
    }),
    ("cycles", |p| p.grid.cycles as f64),
    ("stroke_pp_mm", |p| p.stroke_pp_mm()),
    ("contraction_min_mm", |p| p.contraction_min_mm),
    ("contraction_max_mm", |p| p.contraction_max_mm),
    ("contraction_mean_mm", |p| p.contraction_mean_mm),
    ("stroke_amplitude_mm", |p| p.stroke_amplitude_mm),
    ("stroke_phase_deg", |p| p.stroke_phase_deg),
    ("temperature_min_c", |p| p.temperature_min_c),
    ("temperature_max_c", |p| p.temperature_max_c),
    ("temperature_mean_c", |p| p.temperature_mean_c),
    ("temperature_amplitude_c", |p| p.temperature_amplitude_c),
    ("temperature_phase_deg", |p| p.temperature_phase_deg),
    ("rm_min", |p| p.rm_min),
    ("rm_max", |p| p.rm_max),
    ("mean_power_w", |p| p.mean_power_w),
    ("drift_mm", |p| p.drift_mm),
];

/// The closed loop's columns, after [`COLUMNS`]: the set point's
/// amplitude, the tracking gain (the contraction's first harmonic over it)
/// and the RMS tracking error over the period.
pub const TRACKING_COLUMNS: &[PointColumn] = &[
    ("target_amplitude_mm", |p| p.target_amplitude_mm),
    ("tracking_gain", |p| p.tracking_gain()),
    ("tracking_rms_error_mm", |p| p.tracking_rms_error_mm),
];

/// A point whose lowest or highest contraction moved by more than this
/// fraction of the sweep's largest stroke over its last period is not in
/// its periodic steady state: 1e-3, a tenth of the 1 % at which
/// `--check-step` calls a figure step-dependent.
pub const DRIFT_FRACTION: f64 = 1e-3;

/// A lowest frequency whose period does not bring the fibers within this
/// fraction of the temperatures a constant on and off current hold
/// (`FrequencyResponse::shortfall`) is not quasi-static, and the -3 dB
/// bandwidth taken from it is relative to a response already falling: 1 %
/// of the temperature swing.
pub const QUASI_STATIC_SHORTFALL: f64 = 0.01;

/// One frequency's run, ready: its grid, its simulator and its material's
/// one-cycle stress limit.
struct Prepared {
    grid: smact::sim::frequency::CycleGrid,
    sim: Simulator,
    one_cycle: (f64, &'static str),
}

/// What the runs of a response give: each frequency's last period (phases
/// unwrapped along the frequencies) and its run's summary with its
/// one-cycle limit; and the prepared runs.
struct Measured {
    points: Vec<CyclePoint>,
    summaries: Vec<(RunSummary, (f64, &'static str))>,
    prepared: Vec<Prepared>,
}

/// What every response of a request is run with: the scenario's file (for
/// messages), the options' assignments (a value they gave that is refused
/// exits 2) and the command's per-scenario options.
struct Runner<'a> {
    path: &'a Path,
    sets: &'a [String],
    prepare: &'a (dyn Fn(&mut smact::sim::Scenario) -> Result<()> + Sync),
}

impl Runner<'_> {
    /// A refused scenario value as the command's error.
    fn refused(&self, e: smact::sim::SimError) -> AppError {
        super::simulate::scenario_error(e, self.path, self.sets)
    }
}

/// Validates and compiles every frequency's run of `fr` before running any,
/// then runs them in parallel.
fn measure(fr: &FrequencyResponse, run: &Runner<'_>) -> Result<Measured> {
    let (path, prepare) = (run.path, run.prepare);
    let refused = |e| run.refused(e);
    let mut prepared = Vec::new();
    for k in 0..fr.frequencies.len() {
        let (grid, mut sc) = fr.scenario(k).map_err(refused)?;
        prepare(&mut sc)?;
        let sim = Simulator::new(&sc).map_err(refused)?;
        let material = sc.actuator.spec("actuator")?.fiber_material()?;
        let one_cycle = crate::warn::one_cycle_limit(material.fatigue.as_ref());
        prepared.push(Prepared {
            grid,
            sim,
            one_cycle,
        });
    }
    let results: Vec<std::result::Result<(CyclePoint, RunSummary), smact::sim::SimError>> =
        prepared
            .par_iter()
            .map(|p| fr.run(p.grid, &p.sim))
            .collect();
    let mut points = Vec::new();
    let mut summaries = Vec::new();
    for (r, p) in results.into_iter().zip(&prepared) {
        let (point, s) = r.map_err(|e| {
            AppError::from(e).in_file(format!(
                "scenario {}, frequency_response at {} Hz",
                path.display(),
                number(p.grid.frequency_hz)
            ))
        })?;
        points.push(point);
        summaries.push((s, p.one_cycle));
    }
    let mut stroke_phase: Vec<f64> = points.iter().map(|p| p.stroke_phase_deg).collect();
    let mut temp_phase: Vec<f64> = points.iter().map(|p| p.temperature_phase_deg).collect();
    unwrap_phases(&mut stroke_phase);
    unwrap_phases(&mut temp_phase);
    for (p, (s, t)) in points.iter_mut().zip(stroke_phase.iter().zip(&temp_phase)) {
        p.stroke_phase_deg = *s;
        p.temperature_phase_deg = *t;
    }
    Ok(Measured {
        points,
        summaries,
        prepared,
    })
}

/// The summary figures of a response, in report order: each name (unit in
/// the key) and its value, `None` where undefined. The one list the
/// summary, `--check-step` and the Monte Carlo distributions read.
fn figures(
    fr: &FrequencyResponse,
    points: &[CyclePoint],
    bw: &Bandwidth,
) -> Vec<(&'static str, Option<f64>)> {
    let low = &points[0];
    let mut v = vec![
        ("low_frequency_stroke_mm", Some(low.stroke_pp_mm())),
        ("low_frequency_amplitude_mm", Some(low.stroke_amplitude_mm)),
        ("bandwidth_hz", bw.bandwidth_hz),
        ("harmonic_bandwidth_hz", bw.harmonic_bandwidth_hz),
    ];
    if let Drive::Tracking(_) = fr.drive {
        v.push(("low_frequency_tracking_gain", Some(low.tracking_gain())));
        v.push(("tracking_bandwidth_hz", bw.tracking_bandwidth_hz));
    }
    if fr.config.required_stroke_mm.is_some() {
        v.push(("max_frequency_hz", bw.max_frequency_hz));
    }
    v
}

/// [`figures`] of a response's points, their bandwidths computed here.
fn figures_of(fr: &FrequencyResponse, points: &[CyclePoint]) -> Vec<(&'static str, Option<f64>)> {
    figures(fr, points, &fr.bandwidth(points))
}

/// Runs the frequency response of `doc`. `prepare` applies the command's
/// per-scenario options (material, diameter) to each frequency's scenario.
/// With `check_step`, the whole response again at half the step
/// (`FrequencyResponse::at_half_step`), its summary figures compared in a
/// `step_check` table as `smact simulate --check-step` compares a run's.
pub fn study(
    doc: &ScenarioDoc,
    path: &Path,
    sets: &[String],
    check_step: bool,
    runs_override: Option<u64>,
    prepare: &(dyn Fn(&mut smact::sim::Scenario) -> Result<()> + Sync),
) -> Result<Study> {
    let (doc, given) = super::monte_carlo::with_runs(doc, path, sets, runs_override)?;
    let sets = &given[..];
    let runner = Runner {
        path,
        sets,
        prepare,
    };
    let refused = |e| runner.refused(e);
    let mc = MonteCarlo::from_doc(&doc).map_err(refused)?;
    if let Some(mc) = &mc {
        super::monte_carlo::refuse_replaced_sets(mc, sets, path)?;
    }
    if mc.is_some() && check_step {
        bail!(
            "--check-step: scenario {} draws its response's fields from [monte_carlo]; check the \
             nominal response's step without the table, then run the analysis at that step",
            path.display()
        );
    }
    let fr = FrequencyResponse::from_doc(&doc)
        .map_err(refused)?
        .context("no [frequency_response] table")?;
    let Measured {
        points,
        summaries,
        prepared,
    } = measure(&fr, &runner)?;
    let required = fr.config.required_stroke_mm;
    let bw = fr.bandwidth(&points);

    let nominal = fr.nominal();
    let (name, mut r) = super::simulate::scenario_study("Frequency response", nominal, path);
    let low = &points[0];
    match fr.drive {
        Drive::Pwm {
            amplitude_a,
            base_a,
            duty,
            ..
        } => {
            r.kv("drive", "pwm")
                .kv("amplitude_a", amplitude_a)
                .kv("base_a", base_a)
                .kv("duty", duty);
        }
        Drive::Tracking(w) => {
            let law = nominal.input.controller().map_or("", |c| c.law.name());
            r.kv("drive", "controller")
                .kv("control_law", law)
                .kv("target_mean_mm", w.mean_mm)
                .kv("target_amplitude_mm", w.amplitude_mm);
        }
    }
    r.kv("from_hz", fr.config.from_hz)
        .kv("to_hz", fr.config.to_hz)
        .kv("points", points.len())
        .kv("settle_s", fr.settle_s)
        .kv(
            "steps",
            prepared.iter().map(|p| p.grid.steps() as i64).sum::<i64>(),
        );
    let nominal_figures = figures(&fr, &points, &bw);
    for &(name, value) in &nominal_figures {
        if let (Some(req), "max_frequency_hz") = (required, name) {
            // The requirement beside what it gives.
            r.kv("required_stroke_mm", req);
        }
        r.kv(name, value);
    }
    let columns: Vec<PointColumn> = match fr.drive {
        Drive::Pwm { .. } => COLUMNS.to_vec(),
        Drive::Tracking(_) => [COLUMNS, TRACKING_COLUMNS].concat(),
    };
    let names: Vec<&str> = columns.iter().map(|c| c.0).collect();
    let mut t = Table::new("frequency_response", &names);
    for p in &points {
        t.push_nums(&columns.iter().map(|c| (c.1)(p)).collect::<Vec<_>>());
    }
    r.tables.push(t);

    // Warnings: the runs' model limits, periodicity, the plateau.
    let checked: Vec<crate::warn::SimulatedRun<'_>> = points
        .iter()
        .zip(&summaries)
        .map(|(p, (s, one_cycle))| crate::warn::SimulatedRun {
            label: format!("{} Hz", number(p.grid.frequency_hz)),
            summary: s,
            one_cycle: *one_cycle,
        })
        .collect();
    crate::warn::simulated_runs(&mut r, &checked);
    let largest = points
        .iter()
        .map(CyclePoint::stroke_pp_mm)
        .fold(0.0, f64::max);
    let drifting: Vec<(f64, f64)> = points
        .iter()
        .filter(|p| p.drift_mm > DRIFT_FRACTION * largest.max(1e-9))
        .map(|p| (p.grid.frequency_hz, p.drift_mm))
        .collect();
    crate::warn::not_periodic(&mut r, &drifting, largest, fr.settle_s);
    if let Some(steady) = fr.steady_temperatures(&prepared[0].sim, low) {
        let short = FrequencyResponse::shortfall(low, steady);
        if short > QUASI_STATIC_SHORTFALL {
            crate::warn::not_quasi_static(&mut r, fr.config.from_hz, low, steady, short);
        }
    }
    let moves = nominal.output.motion_threshold_mm;
    if low.stroke_pp_mm() < moves {
        r.note(format!(
            "the stroke at {} Hz, {} mm, is below the {} mm that counts as motion \
             (output.motion_threshold_mm): nothing moves, so no bandwidth is given",
            number(fr.config.from_hz),
            number(low.stroke_pp_mm()),
            number(moves)
        ));
    } else if bw.bandwidth_hz.is_none() {
        r.note(format!(
            "the stroke stays above 1/sqrt(2) of its value at {} Hz up to {} Hz: \
             the bandwidth is above the sweep (raise frequency_response.to_hz)",
            number(fr.config.from_hz),
            number(fr.config.to_hz)
        ));
    }
    if let Some(req) = required {
        match (bw.required_met_at_lowest, bw.max_frequency_hz) {
            (Some(false), _) => {
                r.note(format!(
                    "the required stroke {} mm is not reached even at {} Hz ({} mm): a longer wire, \
                     or a current that transforms it fully (see the Martensite fraction's range, \
                     rm_min to rm_max)",
                    number(req),
                    number(fr.config.from_hz),
                    number(low.stroke_pp_mm())
                ));
            }
            (Some(true), None) => {
                r.note(format!(
                    "the required stroke {} mm is reached at every frequency up to {} Hz",
                    number(req),
                    number(fr.config.to_hz)
                ));
            }
            _ => {}
        }
    }
    let grid = match fr.drive {
        Drive::Pwm { .. } => format!(
            "on at least {} steps a period (more where time.step_s is finer)",
            fr.config.steps_per_cycle
        ),
        Drive::Tracking(_) => format!(
            "on the scenario's time.step_s, each period a whole number of the controller's samples \
             (the frequencies snapped to that, within half a sample) and at least {} steps",
            fr.config.steps_per_cycle
        ),
    };
    r.note(format!(
        "each frequency runs {} s of settling (frequency_response.settle_s) in whole periods, then two \
         measured periods, {grid}; figures are the driven actuator's over the last period; phases \
         are of the first harmonic against the drive's (the middle of a PWM's on-time; a \
         controller's sine set point), negative when lagging; bandwidth_hz is where the stroke \
         (peak to peak) falls to 1/sqrt(2) of its value at the lowest frequency, \
         harmonic_bandwidth_hz the same of its first harmonic, tracking_bandwidth_hz (closed loop) \
         where the first harmonic falls below 1/sqrt(2) of the set point's amplitude, each \
         interpolated in log frequency (docs/MODEL-sim.md, \"Frequency response\")",
        number(fr.settle_s),
    ));
    if check_step {
        let half = fr.at_half_step().map_err(refused)?;
        let hm = measure(&half, &runner)
            .context("--check-step: the frequency response at half the step")?;
        let mut t = Table::new("step_check", &super::simulate::STEP_CHECK_COLUMNS);
        let mut worst: Option<(&str, f64, f64, f64)> = None;
        for (&(name, a), (_, b)) in nominal_figures.iter().zip(figures_of(&half, &hm.points)) {
            let (Some(a), Some(b)) = (a, b) else {
                continue;
            };
            let (err, rel) = super::simulate::step_error(a, b, a.abs());
            t.push(vec![
                name.into(),
                a.into(),
                b.into(),
                err.into(),
                rel.into(),
            ]);
            if rel > super::simulate::STEP_CHECK_TOLERANCE && worst.is_none_or(|w| rel > w.3) {
                worst = Some((name, a, b, rel));
            }
        }
        r.tables.push(t);
        if let Some((name, a, b, rel)) = worst {
            let step = format!("{} steps a period at least", fr.config.steps_per_cycle);
            crate::warn::step_dependent(
                &mut r,
                &crate::warn::StepMove {
                    what: "the frequency response",
                    name,
                    value: a,
                    step: &step,
                    at_half: b,
                    relative_error: rel,
                    advice: "raise frequency_response.steps_per_cycle (and lower time.step_s) and \
                             check again",
                },
            );
        }
        r.note(format!(
            "step_check: the whole response again at half the step ({} steps a period at least{}); \
             estimated_error = 2 |value - value_at_half_step| (first-order convergence), relative to \
             the value",
            half.config.steps_per_cycle,
            match fr.drive {
                Drive::Pwm { .. } => ", time.step_s halved",
                Drive::Tracking(_) => ", time.step_s halved, the same samples",
            }
        ));
    }
    let bands = match &mc {
        Some(mc) => Some(tolerances(&mut r, mc, &doc, &fr, &points, &runner)?),
        None => None,
    };
    // The figure marks the headline -3 dB point: the stroke's (open loop)
    // or the tracking gain's on the first harmonic (closed loop).
    let (target_pp, marked, level, what) = match fr.drive {
        Drive::Tracking(w) => (
            Some(2.0 * w.amplitude_mm),
            bw.tracking_bandwidth_hz,
            w.amplitude_mm,
            "tracking ",
        ),
        Drive::Pwm { .. } => (None, bw.bandwidth_hz, low.stroke_pp_mm(), ""),
    };
    let mark = marked.map(|b| {
        (
            b,
            level / 2f64.sqrt(),
            format!("{what}-3 dB at {} Hz", number(b)),
        )
    });
    r.chart(
        "frequency-response",
        figure(&name, &points, required, target_pp, mark, bands.as_deref()),
    );
    Ok(r)
}

fn figure(
    name: &str,
    points: &[CyclePoint],
    required: Option<f64>,
    target_pp: Option<f64>,
    mark: Option<(f64, f64, String)>,
    bands: Option<&[[f64; 3]]>,
) -> Figure {
    let xy = |get: fn(&CyclePoint) -> f64| -> Vec<(f64, f64)> {
        points
            .iter()
            .map(|p| (p.grid.frequency_hz, get(p)))
            .filter(|(_, y)| y.is_finite())
            .collect()
    };
    let (f0, f1) = (
        points[0].grid.frequency_hz,
        points[points.len() - 1].grid.frequency_hz,
    );
    let mut stroke = Panel::new("Stroke", "Frequency (Hz)", "Stroke (mm)").log_x();
    if let Some(b) = bands {
        let at = |k: usize| -> Vec<(f64, f64)> {
            points
                .iter()
                .zip(b)
                .map(|(p, q)| (p.grid.frequency_hz, q[k]))
                .filter(|(_, y)| y.is_finite())
                .collect()
        };
        stroke = stroke.with(Series::band("5-95 % of runs", &at(0), &at(2)).color(31, 119, 180));
    }
    stroke = stroke
        .with(Series::line("peak to peak", xy(|p| p.stroke_pp_mm())).color(31, 119, 180))
        .with(Series::dashed("first harmonic", xy(|p| p.stroke_amplitude_mm)).color(31, 119, 180));
    if let Some(req) = required {
        stroke = stroke.with(
            Series::dashed(
                format!("required {} mm", number(req)),
                vec![(f0, req), (f1, req)],
            )
            .color(127, 127, 127),
        );
    }
    if let Some(t) = target_pp {
        stroke = stroke.with(
            Series::dashed(
                format!("set point, {} mm peak to peak", number(t)),
                vec![(f0, t), (f1, t)],
            )
            .color(44, 160, 44),
        );
    }
    if let Some((x, y, label)) = mark {
        stroke = stroke.with(Series::points(label, vec![(x, y)]).color(214, 39, 40));
    }
    let phase = Panel::new(
        "Phase against the drive",
        "Frequency (Hz)",
        "Phase (degrees)",
    )
    .log_x()
    .with(Series::line("contraction", xy(|p| p.stroke_phase_deg)).color(31, 119, 180))
    .with(Series::line("temperature", xy(|p| p.temperature_phase_deg)).color(214, 39, 40));
    Figure::row(format!("{name}: frequency response"), vec![stroke, phase])
}

/// The Monte Carlo analysis of a response (its scenario's `[monte_carlo]`
/// table): each run draws its fields, as `smact_sim::monte_carlo` does, and
/// runs the whole response; adds the distribution of every summary figure
/// (`monte_carlo_summary`) and the 5/50/95 % of the stroke at each frequency
/// (`frequency_response_bands`, returned for the figure) to `r`.
fn tolerances(
    r: &mut Study,
    mc: &MonteCarlo,
    doc: &ScenarioDoc,
    fr: &FrequencyResponse,
    nominal: &[CyclePoint],
    run: &Runner<'_>,
) -> Result<Vec<[f64; 3]>> {
    let steps: f64 = nominal.iter().map(|p| p.grid.steps() as f64).sum();
    mc.check_work(steps).map_err(|e| run.refused(e))?;
    type Run = (Vec<Option<f64>>, Vec<f64>);
    let one = |i: u64| -> std::result::Result<Run, String> {
        let (_, rdoc) = mc.run_doc(doc, i).map_err(|e| e.to_string())?;
        let fri = FrequencyResponse::from_doc(&rdoc)
            .map_err(|e| e.to_string())?
            .ok_or("no [frequency_response] table")?;
        if fri.frequencies != fr.frequencies {
            return Err(format!(
                "its frequencies differ from the nominal response's (a controller's sample_s \
                 drawn to {} s snaps them elsewhere): vary other fields",
                fri.nominal()
                    .input
                    .controller()
                    .map_or(f64::NAN, |c| c.sample_s)
            ));
        }
        let m = measure(&fri, run).map_err(|e| e.to_string())?;
        let figs = figures_of(&fri, &m.points)
            .into_iter()
            .map(|(_, v)| v)
            .collect();
        let pp = m.points.iter().map(CyclePoint::stroke_pp_mm).collect();
        Ok((figs, pp))
    };
    let (ok, failed) = super::monte_carlo::run_all(mc, one, run.path)?;
    let ok: Vec<&Run> = ok.iter().map(|(_, r)| r).collect();
    r.kv("runs", mc.runs as i64)
        .kv("runs_failed", failed.len() as i64)
        .kv("seed", mc.seed as i64)
        .kv("varied", super::monte_carlo::varied(mc));
    let names: Vec<&str> = figures_of(fr, nominal)
        .into_iter()
        .map(|(n, _)| n)
        .collect();
    let mut t = Table::new("monte_carlo_summary", super::monte_carlo::SUMMARY_COLUMNS);
    for (k, name) in names.iter().enumerate() {
        let v: Vec<f64> = ok.iter().filter_map(|(f, _)| f[k]).collect();
        t.push(super::monte_carlo::distribution_row(name, v));
    }
    r.tables.push(t);
    let mut b = Table::new(
        "frequency_response_bands",
        &[
            "frequency_hz",
            "stroke_pp_p5_mm",
            "stroke_pp_p50_mm",
            "stroke_pp_p95_mm",
        ],
    );
    let mut bands = Vec::new();
    for (k, &f) in fr.frequencies.iter().enumerate() {
        let mut col: Vec<f64> = ok.iter().map(|(_, pp)| pp[k]).collect();
        col.sort_by(f64::total_cmp);
        let q = [
            percentile(&col, 0.05),
            percentile(&col, 0.5),
            percentile(&col, 0.95),
        ];
        b.push_nums(&[f, q[0], q[1], q[2]]);
        bands.push(q);
    }
    r.tables.push(b);
    if let Some((i, e)) = failed.first() {
        r.note(format!(
            "{} of {} Monte Carlo runs failed and are left out of the distributions; the first, run \
             {i}: {e}",
            failed.len(),
            mc.runs
        ));
    }
    r.note(format!(
        "Monte Carlo: {} runs of the whole response, each drawing its values from its own stream \
         (seed {}, stream = run index), so the result does not depend on the thread count; the \
         frequency_response table and the warnings are the nominal scenario's; percentiles \
         interpolate linearly between order statistics",
        mc.runs, mc.seed
    ));
    Ok(bands)
}
