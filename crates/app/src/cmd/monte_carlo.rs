//! `smact simulate SCENARIO --monte-carlo N` (or a scenario with a
//! `[monte_carlo]` table): the scenario run N times with its varied fields
//! drawn from their distributions (`smact_sim::monte_carlo`), in parallel;
//! reported as the distribution of every summary figure and 5/50/95 %
//! bands of the driven actuator's contraction and temperature over time.
//! Memory: each run keeps its summary and [`BAND_POINTS`] points of two
//! curves (single precision), whatever its number of steps.

use std::path::Path;

#[allow(unused_imports)]
use crate::prelude::*;
use rayon::prelude::*;
use smact::sim::monte_carlo::{MonteCarlo, percentile};
use smact::sim::{RunSummary, Sample, ScenarioDoc, Simulator, Sink};
use smact_plot::{Figure, Panel, Series};

use super::simulate::run_figures as figures;
use crate::study::{Study, Table, Value};

/// Points of the time grid on which the bands are taken (at most; fewer for
/// shorter runs: every step).
pub const BAND_POINTS: u64 = 201;

/// Keeps the contraction and temperature of the driven actuator at the
/// band grid's steps: `grid[j]`, `j = 0..points`, the steps nearest to
/// `j * steps / (points - 1)`.
struct BandSink {
    grid: Vec<u64>,
    next: usize,
    contraction: Vec<f32>,
    temperature: Vec<f32>,
}

impl BandSink {
    fn new(grid: &[u64]) -> Self {
        BandSink {
            grid: grid.to_vec(),
            next: 0,
            contraction: Vec::with_capacity(grid.len()),
            temperature: Vec::with_capacity(grid.len()),
        }
    }
}

impl Sink for BandSink {
    #[inline]
    fn wants(&self, step: u64, _total: u64) -> bool {
        self.grid.get(self.next) == Some(&step)
    }
    fn record(&mut self, s: &Sample) {
        self.next += 1;
        self.contraction.push(s.actuators[0].contraction_mm as f32);
        self.temperature.push(s.actuators[0].temperature_c as f32);
    }
}

/// The steps of the band grid for a run of `steps` steps.
fn band_grid(steps: u64) -> Vec<u64> {
    let n = BAND_POINTS.min(steps + 1);
    let mut g: Vec<u64> = (0..n)
        .map(|j| ((j as f64 * steps as f64 / (n - 1).max(1) as f64).round() as u64).min(steps))
        .collect();
    g.dedup();
    g
}

/// One finished run.
struct McRun {
    values: Vec<f64>,
    summary: RunSummary,
    /// The run's material's one-cycle stress limit ([`crate::warn::one_cycle_limit`]).
    one_cycle: (f64, &'static str),
    contraction: Vec<f32>,
    temperature: Vec<f32>,
}

/// Runs the Monte Carlo analysis of `doc` (its `[monte_carlo]` table, with
/// `runs` overridden by `--monte-carlo N`). `prepare` applies the command's
/// per-scenario options (material, table input) to each run's scenario.
/// `sets` are the `--set` assignments already applied to `doc`: a value
/// they gave that is refused is a bad option (exit 2), one of the file an
/// invalid file (exit 1; [`super::simulate::scenario_error`]).
pub fn study(
    doc: &ScenarioDoc,
    path: &Path,
    sets: &[String],
    runs_override: Option<u64>,
    with_series: bool,
    prepare: &(dyn Fn(&mut smact::sim::Scenario) -> Result<()> + Sync),
) -> Result<Study> {
    let (doc, given) = with_runs(doc, path, sets, runs_override)?;
    let refused = |e| super::simulate::scenario_error(e, path, &given);
    let mc = MonteCarlo::from_doc(&doc)
        .map_err(refused)?
        .context("no [monte_carlo] table")?;
    refuse_replaced_sets(&mc, sets, path)?;
    let nominal = doc.scenario().map_err(refused)?;
    if nominal.sweep.is_some() {
        bail!(
            "scenario {}: a [sweep] and a [monte_carlo] table cannot be combined: run the sweep's values \
             one at a time (--set) or drop the sweep",
            path.display()
        );
    }
    mc.check_work(nominal.model_steps()).map_err(refused)?;
    // The nominal scenario is a valid run (its actuator, load and input:
    // a value every run would refuse, or one the draws replace, is told
    // now, by its field, rather than as a failure of every run).
    {
        let mut sc = nominal.clone();
        prepare(&mut sc)?;
        Simulator::new(&sc).map_err(refused)?;
    }
    let grid = band_grid(nominal.steps());
    let one = |i: u64| -> std::result::Result<McRun, String> {
        let (values, rdoc) = mc.run_doc(&doc, i).map_err(|e| e.to_string())?;
        let mut sc = rdoc.scenario().map_err(|e| e.to_string())?;
        prepare(&mut sc).map_err(|e| e.to_string())?;
        let sim = Simulator::new(&sc).map_err(|e| e.to_string())?;
        let material = sc
            .actuator
            .spec("actuator")
            .map_err(|e| e.to_string())?
            .fiber_material()
            .map_err(|e| e.to_string())?;
        let one_cycle = crate::warn::one_cycle_limit(material.fatigue.as_ref());
        let mut sink = BandSink::new(&grid);
        let summary = sim.run(&mut sink).map_err(|e| e.to_string())?;
        Ok(McRun {
            values,
            summary,
            one_cycle,
            contraction: sink.contraction,
            temperature: sink.temperature,
        })
    };
    let (ok, failed) = run_all(&mc, one, path)?;
    let ok: Vec<(u64, &McRun)> = ok.iter().map(|(i, m)| (*i, m)).collect();
    let (name, mut r) = super::simulate::scenario_study("Monte Carlo", &nominal, path);
    r.kv("runs", mc.runs as i64)
        .kv("runs_failed", failed.len() as i64)
        .kv("seed", mc.seed as i64)
        .kv("steps", nominal.steps() as i64)
        .kv("step_s", nominal.time.step_s)
        .kv("duration_s", nominal.time.duration_s)
        .kv("varied", varied(&mc));
    // The distribution of every summary figure, the closed-loop ones too
    // when the scenario has a controller.
    let controlled = ok.iter().any(|(_, m)| m.summary.control.is_some());
    let figures = figures(controlled);
    let mut t = Table::new("monte_carlo_summary", SUMMARY_COLUMNS);
    for (fig, get) in &figures {
        let v: Vec<f64> = ok.iter().filter_map(|(_, m)| get(&m.summary)).collect();
        t.push(distribution_row(fig, v));
    }
    r.tables.push(t);
    let checked: Vec<crate::warn::SimulatedRun<'_>> = ok
        .iter()
        .map(|(i, m)| crate::warn::SimulatedRun {
            label: format!("run {i}"),
            summary: &m.summary,
            one_cycle: m.one_cycle,
        })
        .collect();
    crate::warn::simulated_runs(&mut r, &checked);
    // Bands over time.
    let times: Vec<f64> = grid.iter().map(|&k| nominal.time_at_step(k)).collect();
    let band = |pick: fn(&McRun) -> &Vec<f32>| -> Vec<[f64; 3]> {
        (0..grid.len())
            .map(|j| {
                let mut col: Vec<f64> = ok
                    .iter()
                    .filter_map(|(_, m)| pick(m).get(j).map(|&x| x as f64))
                    .collect();
                col.sort_by(f64::total_cmp);
                [
                    percentile(&col, 0.05),
                    percentile(&col, 0.5),
                    percentile(&col, 0.95),
                ]
            })
            .collect()
    };
    let cb = band(|m| &m.contraction);
    let tb = band(|m| &m.temperature);
    if with_series {
        let mut b = Table::new(
            "monte_carlo_bands",
            &[
                "time_s",
                "contraction_p5_mm",
                "contraction_p50_mm",
                "contraction_p95_mm",
                "temperature_p5_c",
                "temperature_p50_c",
                "temperature_p95_c",
            ],
        );
        for j in 0..grid.len() {
            b.push_nums(&[
                times[j], cb[j][0], cb[j][1], cb[j][2], tb[j][0], tb[j][1], tb[j][2],
            ]);
        }
        r.tables.push(b);
        let mut cols: Vec<String> = vec!["run".into()];
        cols.extend(mc.vary.iter().map(|v| v.key.clone()));
        cols.extend(figures.iter().map(|(f, _)| f.to_string()));
        let refs: Vec<&str> = cols.iter().map(String::as_str).collect();
        let mut runs = Table::new("monte_carlo_runs", &refs);
        for (i, m) in &ok {
            let mut row: Vec<Value> = vec![(*i as i64).into()];
            row.extend(m.values.iter().map(|&v| Value::Num(v)));
            row.extend(
                figures
                    .iter()
                    .map(|(_, g)| Value::Num(g(&m.summary).unwrap_or(f64::NAN))),
            );
            runs.push(row);
        }
        r.tables.push(runs);
    }
    if let Some((i, e)) = failed.first() {
        r.note(format!(
            "{} of {} runs failed and are left out of the figures; the first, run {i}: {e}",
            failed.len(),
            mc.runs
        ));
    }
    r.note(format!(
        "each run draws its values from its own stream (seed {}, stream = run index), so the result does not \
         depend on the thread count; percentiles interpolate linearly between order statistics; bands on \
         {} points of the time grid",
        mc.seed,
        grid.len()
    ));
    r.chart("monte-carlo", band_figure(&name, &times, &cb, &tb));
    Ok(r)
}

/// `doc` with `--monte-carlo N` applied (`runs_override`: the runs of its
/// `[monte_carlo]` table, which it must have), and what the options gave:
/// the `--set` assignments and `monte_carlo.runs=N` (so that a value they
/// gave that is refused exits 2). The one rule of every Monte Carlo study.
pub(super) fn with_runs(
    doc: &ScenarioDoc,
    path: &Path,
    sets: &[String],
    runs_override: Option<u64>,
) -> Result<(ScenarioDoc, Vec<String>)> {
    let mut doc = doc.clone();
    if let Some(n) = runs_override {
        if doc.get("monte_carlo").is_none() {
            bail!(
                "--monte-carlo {n}: scenario {} has no [monte_carlo] table saying what varies; add one \
                 with [[monte_carlo.vary]] entries (key, dist and its parameters; see docs/MODEL-sim.md)",
                path.display()
            );
        }
        super::common::set_count(&mut doc, "monte_carlo.runs", n).context("--monte-carlo")?;
    }
    let given: Vec<String> = sets
        .iter()
        .cloned()
        .chain(runs_override.map(|n| format!("monte_carlo.runs={n}")))
        .collect();
    Ok((doc, given))
}

/// The runs of an analysis that succeeded and those that failed (with why),
/// each with its run index.
pub(super) type Outcomes<R> = (Vec<(u64, R)>, Vec<(u64, String)>);

/// Runs `one` for every run index of `mc`, in parallel, the results in
/// index order whatever the thread count (each run's values depend on its
/// index alone): the runs that succeeded and those that failed, with their
/// indices. Fails when every run failed (naming the first).
pub(super) fn run_all<R: Send>(
    mc: &MonteCarlo,
    one: impl Fn(u64) -> std::result::Result<R, String> + Sync + Send,
    path: &Path,
) -> Result<Outcomes<R>> {
    let results: Vec<std::result::Result<R, String>> =
        (0..mc.runs).into_par_iter().map(one).collect();
    let (mut ok, mut failed) = (Vec::new(), Vec::new());
    for (i, r) in results.into_iter().enumerate() {
        match r {
            Ok(r) => ok.push((i as u64, r)),
            Err(e) => failed.push((i as u64, e)),
        }
    }
    if ok.is_empty() {
        let (i, e) = &failed[0];
        bail!(
            "scenario {}: every Monte Carlo run failed; run {i}: {e}",
            path.display()
        );
    }
    Ok((ok, failed))
}

/// The varied fields' keys, in the table's order, for a summary.
pub(super) fn varied(mc: &MonteCarlo) -> String {
    let keys: Vec<&str> = mc.vary.iter().map(|v| v.key.as_str()).collect();
    keys.join(", ")
}

/// Refuses a `--set` of a field whose distribution gives its own centre
/// (mean, median, or low and high): every run would replace it, in silence.
/// The one rule of a Monte Carlo analysis and of a frequency response's.
pub(super) fn refuse_replaced_sets(mc: &MonteCarlo, sets: &[String], path: &Path) -> Result<()> {
    for s in sets {
        let key = super::simulate::set_key(s);
        if let Some(i) = mc.vary.iter().position(|v| v.key == key && v.own_centre) {
            return Err(AppError::Usage(format!(
                "--set {s}: scenario {} draws {key} in every run from monte_carlo.vary[{i}], whose \
                 distribution gives its own centre (mean, median, or low and high), so the value \
                 set would be ignored: change the distribution in the file, or centre it on the \
                 scenario's value (no mean, median, low or high) so that --set moves it",
                path.display()
            )));
        }
    }
    Ok(())
}

/// The columns of a `monte_carlo_summary` table ([`distribution_row`]).
pub(super) const SUMMARY_COLUMNS: &[&str] = &[
    "figure",
    "defined_runs",
    "mean",
    "sd",
    "min",
    "p5",
    "p50",
    "p95",
    "max",
];

/// The row of the `monte_carlo_summary` table of one figure from its
/// values over the runs where it is defined (non-finite values left out):
/// the figure's name, the count, the mean, the sample standard deviation
/// (divided by n - 1; NaN for a single value), min, 5/50/95 % percentiles
/// and max.
pub(super) fn distribution_row(figure: &str, mut v: Vec<f64>) -> Vec<Value> {
    v.retain(|x| x.is_finite());
    v.sort_by(f64::total_cmp);
    let n = v.len();
    let mean = v.iter().sum::<f64>() / n as f64;
    let sd = if n > 1 {
        (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
    } else {
        f64::NAN
    };
    let q = |p: f64| percentile(&v, p);
    vec![
        figure.into(),
        (n as i64).into(),
        mean.into(),
        sd.into(),
        q(0.0).into(),
        q(0.05).into(),
        q(0.5).into(),
        q(0.95).into(),
        q(1.0).into(),
    ]
}

fn band_figure(name: &str, times: &[f64], cb: &[[f64; 3]], tb: &[[f64; 3]]) -> Figure {
    let panel = |title: &str, y: &str, b: &[[f64; 3]], rgb: (u8, u8, u8)| {
        let pts = |k: usize| -> Vec<(f64, f64)> {
            times.iter().zip(b).map(|(&t, q)| (t, q[k])).collect()
        };
        Panel::new(title, "Time (s)", y)
            .with(Series::band("5-95 % of runs", &pts(0), &pts(2)).color(rgb.0, rgb.1, rgb.2))
            .with(Series::line("median", pts(1)).color(rgb.0, rgb.1, rgb.2))
    };
    Figure::row(
        format!("{name}: 5/50/95 % bands"),
        vec![
            panel(
                "Contraction of the driven actuator",
                "Contraction (mm)",
                cb,
                (31, 119, 180),
            ),
            panel("Fiber temperature", "Temperature (°C)", tb, (214, 39, 40)),
        ],
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn nums(row: &[Value]) -> Vec<f64> {
        row[1..]
            .iter()
            .map(|v| match v {
                Value::Num(x) => *x,
                Value::Int(n) => *n as f64,
                other => panic!("{other:?}"),
            })
            .collect()
    }

    #[test]
    fn the_mean_and_the_sample_sd_of_a_figure_by_hand() {
        // 4, 1, 3, 2 (in run order) and an undefined run (NaN, left out):
        // n = 4, mean 10/4 = 2.5; deviations -1.5, -0.5, 0.5, 1.5, squares
        // 2.25 + 0.25 + 0.25 + 2.25 = 5, sample sd sqrt(5 / (4 - 1)) =
        // sqrt(5/3) = 1.2909944487358056 (over n it would be sqrt(5/4) =
        // 1.118). Percentiles (h = 3p): p5 = 1 + 0.15 (2 - 1) = 1.15, p50 =
        // 2 + 0.5 (3 - 2) = 2.5, p95 = 3 + 0.85 (4 - 3) = 3.85. Each within
        // 1e-15 (a few roundings of numbers of order 1).
        let row = distribution_row("peak_contraction_mm", vec![4.0, 1.0, f64::NAN, 3.0, 2.0]);
        assert_eq!(row[0], Value::from("peak_contraction_mm"));
        let got = nums(&row);
        let want = [4.0, 2.5, (5.0f64 / 3.0).sqrt(), 1.0, 1.15, 2.5, 3.85, 4.0];
        for (k, (g, w)) in got.iter().zip(want).enumerate() {
            assert!((g - w).abs() <= 1e-15, "cell {k}: {g}, by hand {w}");
        }
        // One value: its mean, and no spread to estimate (NaN, shown as a dash).
        let got = nums(&distribution_row("lag_s", vec![0.25]));
        assert_eq!(got[..2], [1.0, 0.25]);
        assert!(got[2].is_nan(), "sd of one value: {}", got[2]);
    }
}
