//! `smact simulate SCENARIO.toml`: runs a time-domain scenario (thesis
//! Section 4.4) and reports its time series and summary figures; a scenario
//! with a `[sweep]` runs once per value (in parallel) and reports a family.
//! `--set KEY=VALUE` overrides any field. Also the prototype pair's pulse
//! response for the main job ([`prototype_pulse_summary`]).

use std::path::{Path, PathBuf};
use std::sync::Arc;

#[allow(unused_imports)]
use crate::prelude::*;
use rayon::prelude::*;
use smact::sim::thesis::{self, Family, ThermalReading};
use smact::sim::{
    ActuatorSample, CurrentInput, Recorder, RunSummary, Sample, Scenario, ScenarioDoc, Simulator,
    Sink,
};
use smact_plot::{Figure, Panel, Series};

use super::common::MaterialArgs;
use crate::output::OutputArgs;
use crate::render::Format;
use crate::study::{RowSource, SourceFailure, StreamedTable, Study, Table, Value};

/// Most time-series rows one command keeps in memory, for the aligned-text
/// and JSON reports (each row holds some 25 numbers; measured 2026-12-25:
/// 10^6 rows took 3.6 GB as JSON, so 5 x 10^5 stay under 2 GB). A longer
/// series is streamed in every format, as a CSV report's always is: its rows
/// are written one by one from a replay of the run, in constant memory.
pub const MAX_ROWS: u64 = 500_000;
/// Most time-series rows of a streamed report. A row is some 210 bytes of
/// CSV for one actuator, 390 for a pair, so 10^9 rows are 0.2-0.4 TB:
/// beyond that a run is a mistyped step or duration that would fill the disk
/// for hours before failing, and is refused before any work.
pub const MAX_STREAMED_ROWS: u64 = 1_000_000_000;
/// Time spans of a streamed run's figure: each keeps the samples at its
/// lowest and highest contraction, temperature and current (see
/// [`FigurePoints`]). More spans than a panel is pixels wide (some 500 at
/// the default size), so no peak of the series is lost from the figure.
const FIGURE_SPANS: usize = 1_000;
/// Most samples per run kept for the figure of a summary-only run (the
/// summary figures are streamed from every step, whatever is kept), so its
/// memory does not grow with the number of steps.
const PLOT_POINTS: u64 = 4_000;

/// Arguments of `smact simulate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Scenario file (TOML). See examples/*.toml. A [sweep], [monte_carlo]
    /// or [frequency_response] table in it makes the command a study of many
    /// runs (docs/MODEL-sim.md).
    #[arg(required_unless_present = "prototype_pulse")]
    pub scenario: Option<PathBuf>,
    /// Instead of a scenario: the prototype pair's pulse families of thesis
    /// Fig. 4.8-4.9 (the amplitude and width sweeps), summarised.
    #[arg(long, conflicts_with_all = ["scenario", "set", "every", "summary_only", "material", "diameter_mm", "shard", "monte_carlo", "check_step"])]
    pub prototype_pulse: bool,
    /// Override a scenario field, e.g. `--set input.amplitude_a=6.0` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Keep every n-th step in the time series (overrides output.every).
    #[arg(long, value_name = "N")]
    pub every: Option<u64>,
    /// Never include the time series, even with --out or --series.
    #[arg(long, conflicts_with = "series")]
    pub summary_only: bool,
    /// Include the time series in the printed report (it is included anyway
    /// when the report goes to a file with --out). Default: the summary only.
    /// As CSV the series is streamed, row by row, in memory independent of
    /// its length (up to 1e9 rows); as text or JSON it is kept in memory up
    /// to 5e5 rows and streamed beyond.
    #[arg(long)]
    pub series: bool,
    /// Never show a progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Monte Carlo tolerance analysis: N runs with the fields of the
    /// scenario's [monte_carlo] table drawn from their distributions
    /// (overrides monte_carlo.runs; a [monte_carlo] table alone also runs it).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u64).range(1..=smact::sim::monte_carlo::MAX_MC_RUNS))]
    pub monte_carlo: Option<u64>,
    /// Life required: the expected life of the driven actuator's fibers (from their
    /// peak stress and strain over the run and the material's fatigue table) must reach it.
    #[command(flatten)]
    pub cycles: super::common::CyclesArg,
    /// Fiber material and diameter for every actuator of the scenario (the driven
    /// one and an antagonist), replacing each actuator's own; the scenario's
    /// thermal overrides (thermal_c_c_per_a2s, ...) still apply on top.
    #[command(flatten)]
    pub fiber: MaterialArgs,
    /// Check the time step: run every run again at half its time.step_s and
    /// report, in a step_check table, how far each summary figure moves. The
    /// results converge at first order in the step (docs/MODEL-sim.md, "Known
    /// step dependence"), so a run's own error is about twice that move;
    /// warns (step-dependent) where that estimate exceeds 1 % of the figure.
    /// Costs twice the run's steps again.
    #[arg(long)]
    pub check_step: bool,
    /// Run only the K-th of N contiguous blocks of the sweep's runs (for a
    /// batch scheduler's job array); join the shards' JSON with `smact merge`.
    #[arg(long, value_name = "K/N")]
    pub shard: Option<super::merge::Shard>,
    /// Output format and files.
    #[command(flatten)]
    pub output: OutputArgs,
}

impl Args {
    /// Whether the report carries the time series: with --series, or when it
    /// goes to a file (--out), unless --summary-only.
    pub fn wants_series(&self) -> bool {
        !self.summary_only && (self.series || self.output.out.is_some())
    }
}

/// What a run keeps of its time series.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Keep {
    /// The summary only, and at most [`PLOT_POINTS`] samples for the figure.
    Summary,
    /// Every row of the series, as samples.
    Rows,
    /// The series' size and column scales, and [`FigurePoints`] for the figure:
    /// the rows themselves are streamed later by replaying the run.
    Stream,
}

/// A run that is ready: its label (sweep value) and its simulator.
struct Prepared {
    value: Option<f64>,
    scenario: Scenario,
    sim: Simulator,
}

struct Done {
    value: Option<f64>,
    scenario: Scenario,
    sim: Simulator,
    /// The columns of the run's time series (the sweep value first in a sweep).
    layout: SeriesLayout,
    samples: Vec<Sample>,
    summary: RunSummary,
    /// For a streamed series: the run's rows and its columns' largest magnitudes.
    scan: Option<(u64, Vec<f64>)>,
}

/// Runs `smact simulate`.
pub fn study(args: &Args) -> Result<Study> {
    let Some(path) = &args.scenario else {
        let (mut report, figure) = prototype_pulse_summary()?;
        report.chart("prototype-pulse", figure);
        return Ok(report);
    };
    let text = crate::error::read_text(path)?;
    let mut doc = ScenarioDoc::parse(&text)
        .map_err(|e| AppError::from(e).in_file(format!("scenario {}", path.display())))?;
    for s in &args.set {
        doc.set_assignment(s)
            .with_context(|| format!("--set {s}"))?;
    }
    if let Some(n) = args.every {
        super::common::set_count(&mut doc, "output.every", n)?;
    }
    // The per-scenario options of every run: the material flags and a
    // table input's file (read once, relative to the scenario).
    let base_dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let table = TableCache::new();
    let prepare = |sc: &mut Scenario| -> Result<()> {
        args.fiber.apply_to_scenario(sc)?;
        load_table(sc, &base_dir, &table)
    };
    if doc.get("frequency_response").is_some() {
        // Flags of a plain run or sweep that a frequency response would
        // otherwise ignore in silence: the flag as given, and why.
        let single = "run one frequency as a plain scenario";
        let refused: [(Option<String>, String); 4] = [
            (
                args.shard.map(|sh| format!("--shard {sh}")),
                "it runs whole; --shard splits a [sweep]'s runs".into(),
            ),
            (
                args.cycles.get()?.map(|_| "--cycles".to_string()),
                format!("a frequency response reports no life; {single} with --cycles"),
            ),
            (
                args.every.map(|n| format!("--every {n}")),
                format!("it keeps no time series to decimate; {single} for its series"),
            ),
            (
                args.series.then(|| "--series".to_string()),
                format!(
                    "it reports one row per frequency, no time series; {single} for its series"
                ),
            ),
        ];
        if let Some((Some(flag), why)) = refused.into_iter().find(|(f, _)| f.is_some()) {
            bail!(
                "{flag}: scenario {} is a frequency response ([frequency_response]); {why}",
                path.display()
            );
        }
        let mut r = super::frequency::study(
            &doc,
            path,
            &args.set,
            args.check_step,
            args.monte_carlo,
            &prepare,
        )?;
        if !args.set.is_empty() {
            r.kv("overrides", args.set.join("; "));
        }
        return Ok(r);
    }
    if args.monte_carlo.is_some() || doc.get("monte_carlo").is_some() {
        // Flags of a plain run or sweep that a Monte Carlo analysis would
        // otherwise ignore in silence.
        if let Some(sh) = args.shard {
            bail!(
                "--shard {sh}: scenario {} is a Monte Carlo analysis ([monte_carlo] or --monte-carlo), \
                 which runs whole; --shard splits a [sweep]'s runs",
                path.display()
            );
        }
        if args.cycles.get()?.is_some() {
            bail!(
                "--cycles: a Monte Carlo analysis reports no life; run the nominal scenario with --cycles"
            );
        }
        if args.check_step {
            bail!(
                "--check-step: scenario {} is a Monte Carlo analysis ([monte_carlo] or --monte-carlo); \
                 check the nominal scenario's step with --check-step, then run the analysis at that step",
                path.display()
            );
        }
        return super::monte_carlo::study(
            &doc,
            path,
            &args.set,
            args.monte_carlo,
            args.wants_series(),
            &prepare,
        );
    }
    let sweep_key = doc
        .scenario()
        .map_err(|e| scenario_error(e, path, &args.set))?
        .sweep
        .map(|s| s.key);
    let runs = doc
        .expand_sweep()
        .map_err(|e| scenario_error(e, path, &args.set))?;
    let (runs, first_run) = match args.shard {
        None => (runs, None),
        Some(sh) => {
            if sweep_key.is_none() {
                bail!(
                    "--shard {sh}: scenario {} has no [sweep]; --shard splits a sweep's runs among jobs",
                    path.display()
                );
            }
            let block = sh.check("--shard", runs.len())?;
            let start = block.start;
            let runs: Vec<_> = runs.into_iter().skip(start).take(block.len()).collect();
            (runs, Some((sh, start)))
        }
    };
    // Validate and compile every run before running any.
    let mut prepared = Vec::new();
    for (value, mut scenario) in runs {
        prepare(&mut scenario)?;
        let sim = Simulator::new(&scenario).with_context(|| {
            format!(
                "scenario {}{}",
                path.display(),
                sweep_label(&scenario, value)
            )
        })?;
        prepared.push(Prepared {
            value,
            scenario,
            sim,
        });
    }
    let with_series = args.wants_series();
    let rows: u64 = prepared.iter().map(|p| p.sim.series_rows()).sum();
    let keep = if !with_series {
        Keep::Summary
    } else if args.output.format == Format::Csv || rows > MAX_ROWS {
        Keep::Stream
    } else {
        Keep::Rows
    };
    if keep == Keep::Stream && rows > MAX_STREAMED_ROWS {
        bail!(
            "the time series would have {rows} rows (steps / output.every, over {} run(s)), more than \
             {MAX_STREAMED_ROWS:.0e} (0.2-0.4 TB of CSV, more as text or JSON): raise output.every \
             (--every N) or use --summary-only",
            prepared.len()
        );
    }
    let done = execute(prepared, args.quiet, keep, sweep_key.is_some())?;
    let (mut report, figure) = build_report(&done, path, sweep_key.as_deref(), keep, args.quiet);
    limits_of_runs(&mut report, &done)?;
    if args.check_step {
        step_check(&mut report, &done, sweep_key.is_some())?;
    }
    life_of_runs(&mut report, &done, sweep_key.is_none(), args.cycles.get()?)?;
    // The overrides belong to the result (a figure in a paper must say how
    // its scenario was changed), and `merge` refuses shards whose summaries
    // differ, so shards run with other overrides are no longer joined.
    if !args.set.is_empty() {
        report.kv("overrides", args.set.join("; "));
    }
    if let Some((sh, start)) = first_run {
        report
            .kv("shard", sh.to_string())
            .kv("shard_first_run", start as i64);
    }
    report.chart("simulate", figure);
    Ok(report)
}

/// A study of many runs of one scenario (a Monte Carlo analysis, a
/// frequency response): titled `{what}: {name}` (the scenario's name, or its
/// file), its description as the first note.
pub(super) fn scenario_study(what: &str, nominal: &Scenario, path: &Path) -> (String, Study) {
    let name = if nominal.name.is_empty() {
        path.display().to_string()
    } else {
        nominal.name.clone()
    };
    let mut r = Study::new(format!("{what}: {name}"));
    if !nominal.description.is_empty() {
        r.note(nominal.description.clone());
    }
    (name, r)
}

/// The key of a `--set KEY=VALUE` assignment.
pub(super) fn set_key(assignment: &str) -> &str {
    assignment.split('=').next().unwrap_or("").trim()
}

/// A scenario's validation error with its exit code: a usage error (2) when
/// the field it names was given by `--set` (a bad option value), else an
/// error of the scenario file (1: an invalid file, as a material's or an
/// actuator file's; an out-of-range value in the file exited 2 while a type
/// error in it exited 1).
pub(super) fn scenario_error(e: smact::sim::SimError, path: &Path, sets: &[String]) -> AppError {
    let by_flag = match e.innermost() {
        // A value of the wrong type or shape that --set gave.
        smact::sim::SimError::Assignment { .. } => true,
        smact::sim::SimError::InvalidField { field, .. } => sets.iter().any(|s| {
            let key = set_key(s);
            // A rule of two fields names both (`time.duration_s / time.step_s`).
            field.split(" / ").any(|f| {
                f == key || f.starts_with(&format!("{key}.")) || key.starts_with(&format!("{f}."))
            })
        }),
        _ => false,
    };
    let what = format!("scenario {}", path.display());
    if by_flag {
        AppError::Context {
            context: what,
            source: Box::new(e.into()),
        }
    } else {
        AppError::from(e).in_file(what)
    }
}

/// The model-limit warnings of the runs ([`crate::warn::simulated_runs`]):
/// temperature beyond the model, stress beyond the one-cycle limit, fibers
/// left mostly Martensite. Run by run, in the sweep's order, so that the
/// shards of a sweep (`--shard K/N`) merge into the unsharded study's
/// warnings (a count over the runs would differ from shard to shard).
fn limits_of_runs(r: &mut Study, done: &[Done]) -> Result<()> {
    for d in done {
        crate::warn::of_simulated_run(r, &d.scenario, &d.summary, run_name(d.value))?;
    }
    Ok(())
}

/// A run's name in a warning: "the run", or "sweep value 4.2".
fn run_name(value: Option<f64>) -> String {
    match value {
        Some(v) => format!("sweep value {}", crate::format::number(v)),
        None => "the run".to_string(),
    }
}

/// Relative estimated error above which `--check-step` warns: 1 % of a
/// figure, the resolution at which an engineer reads a lag, a stroke or an
/// energy (the default steps of the examples are at or below 0.05 %).
pub const STEP_CHECK_TOLERANCE: f64 = 0.01;

/// The columns of a `step_check` table (a sweep's has `sweep_value` first).
pub(super) const STEP_CHECK_COLUMNS: [&str; 5] = [
    "figure",
    "value",
    "value_at_half_step",
    "estimated_error",
    "relative_error",
];

/// The estimated error of a figure that is `a` at the step and `b` at half
/// of it: twice the change (the results converge at first order in the
/// step), and that relative to `scale` (0 for a scale of 0).
pub(super) fn step_error(a: f64, b: f64, scale: f64) -> (f64, f64) {
    let err = 2.0 * (a - b).abs();
    (err, if scale > 0.0 { err / scale } else { 0.0 })
}

/// `--check-step`: each run again at half its step (in parallel), every
/// summary figure compared. The estimated error of the run's figure is
/// `2 |x(h) - x(h/2)|` (first-order convergence: `x(h) = x* + C h`), and it
/// is judged against the figure's scale: its own magnitude, the peak
/// contraction (at least the motion threshold) for contractions, 1 for the
/// Martensite fraction, at least one step for times, at least 1 uJ for the
/// work (net and output). The peak's time (ill-conditioned on a plateau) and
/// the efficiency (output work over energy, both judged) are shown, not judged.
fn step_check(r: &mut Study, done: &[Done], sweep: bool) -> Result<()> {
    let halves: Vec<Result<RunSummary>> = done
        .par_iter()
        .map(|d| {
            let mut sc = d.scenario.clone();
            sc.time.step_s *= 0.5;
            let what = || {
                format!(
                    "--check-step: the run{} at half its time.step_s ({} s)",
                    sweep_label(&d.scenario, d.value),
                    sc.time.step_s
                )
            };
            let sim = Simulator::new(&sc).with_context(what)?;
            sim.run(&mut smact::sim::NullSink).with_context(what)
        })
        .collect();
    let mut cols = STEP_CHECK_COLUMNS.to_vec();
    if sweep {
        cols.insert(0, "sweep_value");
    }
    let mut t = Table::new("step_check", &cols);
    for (d, half) in done.iter().zip(halves) {
        let half = half?;
        let s = &d.summary;
        let mut worst: Option<(&str, f64, f64, f64)> = None;
        for (name, get) in &run_figures(s.control.is_some()) {
            let (Some(a), Some(b)) = (get(s), get(&half)) else {
                continue;
            };
            let scale = if name.ends_with("_mm") {
                s.peak_contraction_mm.abs().max(s.motion_threshold_mm)
            } else if *name == "min_rm" {
                1.0
            } else if name.ends_with("_s") {
                a.abs().max(s.step_s)
            } else if name.starts_with("work") {
                // A cycle that returns to its start does no net work: below
                // 1 uJ (1 mN over 1 mm) the work is rounding, not a figure.
                a.abs().max(1e-6)
            } else {
                a.abs()
            };
            let (err, rel) = step_error(a, b, scale);
            let mut row = vec![
                Value::from(*name),
                a.into(),
                b.into(),
                err.into(),
                rel.into(),
            ];
            if sweep {
                row.insert(0, d.value.unwrap_or(f64::NAN).into());
            }
            t.push(row);
            // The time of the peak is not judged: on a plateau (a held
            // contraction) the step at which the maximum falls is decided by
            // rounding; the peak contraction itself is.
            // Nor is the efficiency: it is output work over energy, both judged.
            let judged = !matches!(*name, "peak_time_s" | "efficiency");
            if judged && rel > STEP_CHECK_TOLERANCE && worst.is_none_or(|w| rel > w.3) {
                worst = Some((name, a, b, rel));
            }
        }
        if let Some((name, a, b, rel)) = worst {
            crate::warn::step_dependent(
                r,
                &crate::warn::StepMove {
                    what: &run_name(d.value),
                    name,
                    value: a,
                    step: &format!("time.step_s = {} s", crate::format::number(s.step_s)),
                    at_half: b,
                    relative_error: rel,
                    advice: "check again at a shorter time.step_s (a figure set by a switching \
                             controller's limit cycle may not converge)",
                },
            );
        }
    }
    r.tables.push(t);
    r.note(
        "step_check: each run again at half its time.step_s; estimated_error = 2 |value - value_at_half_step| \
         (first-order convergence), relative to the figure (contractions to the peak contraction); \
         peak_time_s and efficiency are shown but not judged (on a plateau the time of the maximum is \
         set by rounding; the efficiency is work_out_j over energy_j)",
    );
    Ok(())
}

/// The expected life of each run's driven fibers (peak stress and strain over
/// every step against the material's fatigue table), and a warning when it
/// falls short of `--cycles`.
fn life_of_runs(r: &mut Study, done: &[Done], single: bool, cycles: Option<f64>) -> Result<()> {
    for d in done {
        let m = d.scenario.actuator.spec("actuator")?.fiber_material()?;
        let Some(table) = &m.fatigue else {
            if let Some(n) = cycles {
                bail!(
                    "--cycles {}: material '{}' has no fatigue table, so its life is unknown; use a \
                     material with a [fatigue] table (the flexinol presets have Dynalloy's)",
                    super::common::quote(n),
                    m.name
                );
            }
            continue;
        };
        if let Some(n) = cycles {
            // The same range as design's and bend's --cycles: within the table.
            table
                .limits(n)
                .map_err(AppError::from)
                .with_context(|| format!("--cycles {}", super::common::quote(n)))?;
        }
        let s = &d.summary;
        let life = table.life(s.peak_stress_mpa, s.peak_fiber_strain);
        if single {
            r.kv("expected_life_cycles", crate::warn::life_value(life));
        }
        if let Some(n) = cycles
            && !life.meets(n)
        {
            r.warn(
                "life-short",
                format!(
                    "{}: expected life {life} at the peak fiber stress {} MPa and strain {} %, short of \
                     --cycles {}",
                    match d.value {
                        Some(v) => format!("run at sweep value {}", crate::format::number(v)),
                        None => "the run".to_string(),
                    },
                    crate::format::number(s.peak_stress_mpa),
                    crate::format::number(s.peak_fiber_strain * 100.0),
                    crate::format::number(n)
                ),
            );
        }
    }
    Ok(())
}

fn sweep_label(s: &Scenario, value: Option<f64>) -> String {
    match (value, &s.sweep) {
        (Some(v), _) => format!(" (sweep value {v})"),
        _ => String::new(),
    }
}

/// A current table's CSV file as read by [`load_table`] (its path and its
/// two columns), so that the runs of one command (sweep values, Monte Carlo
/// draws: all name the same file) read it once.
type TableCache = std::sync::OnceLock<(PathBuf, Vec<f64>, Vec<f64>)>;

/// Reads a `kind = "table"` input's CSV file (relative to the scenario's
/// folder), or takes it from `cache` when the file was read already.
fn load_table(scenario: &mut Scenario, base_dir: &Path, cache: &TableCache) -> Result<()> {
    let CurrentInput::Table {
        file: Some(file),
        time_s,
        current_a,
        ..
    } = &mut scenario.input
    else {
        return Ok(());
    };
    if !time_s.is_empty() || !current_a.is_empty() {
        bail!("input: give either input.file or the time_s/current_a arrays, not both");
    }
    let p = base_dir.join(&*file);
    if let Some((read, t, c)) = cache.get()
        && *read == p
    {
        time_s.extend_from_slice(t);
        current_a.extend_from_slice(c);
        return Ok(());
    }
    // Read whole, within the input size limit (a table named /dev/zero was
    // one endless record).
    let text = crate::error::read_text(&p).context("input.file")?;
    let mut rdr = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = rdr
        .headers()
        .with_context(|| format!("input.file {}: no header line", p.display()))?
        .clone();
    let col = |name: &str| {
        headers.iter().position(|h| h == name).with_context(|| {
            format!("input.file {}: no column `{name}` (the header must name time_s and current_a; found: {})", p.display(), headers.iter().collect::<Vec<_>>().join(", "))
        })
    };
    let (it, ic) = (col("time_s")?, col("current_a")?);
    for (k, rec) in rdr.records().enumerate() {
        let line = k + 2;
        let rec = rec.with_context(|| format!("input.file {} line {line}", p.display()))?;
        let num = |i: usize, name: &str| -> Result<f64> {
            let raw = rec.get(i).unwrap_or("");
            raw.parse::<f64>().with_context(|| {
                format!(
                    "input.file {} line {line}: {name} `{raw}` is not a number",
                    p.display()
                )
            })
        };
        time_s.push(num(it, "time_s")?);
        current_a.push(num(ic, "current_a")?);
    }
    if time_s.is_empty() {
        bail!("input.file {}: the table has no rows", p.display());
    }
    let _ = cache.set((p, time_s.clone(), current_a.clone()));
    Ok(())
}

/// A progress bar on standard error when `total` (steps x substeps x
/// actuators) is long (above ~2 s in a release build) and not `quiet`.
fn progress_bar(quiet: bool, total: u64, len: u64, what: &str) -> Option<indicatif::ProgressBar> {
    if quiet || total <= 20_000_000 {
        return None;
    }
    let b = indicatif::ProgressBar::new(len);
    b.set_style(
        indicatif::ProgressStyle::with_template(&format!(
            "{{bar:40}} {{pos}}/{{len}} {what} ({{eta}} left)"
        ))
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    Some(b)
}

/// The progress callback of a run that advances `bar` (if any) by the steps
/// done since its last call.
fn advance(bar: Option<&indicatif::ProgressBar>) -> impl FnMut(u64, u64) + '_ {
    let mut last = 0u64;
    move |done: u64, _total: u64| {
        if let Some(b) = bar {
            b.inc(done - last);
        }
        last = done;
    }
}

/// The work of a run's steps, for the progress bar's threshold.
fn work(sim: &Simulator) -> u64 {
    sim.steps() * sim.substeps() as u64 * sim.actuator_count() as u64
}

/// Runs every prepared run (in parallel). Without the time series, each run
/// keeps at most about [`PLOT_POINTS`] samples for its figure; a streamed
/// series keeps its size, its columns' scales and [`FigurePoints`].
fn execute(prepared: Vec<Prepared>, quiet: bool, keep: Keep, sweep: bool) -> Result<Vec<Done>> {
    let total: u64 = prepared.iter().map(|p| work(&p.sim)).sum();
    let bar = progress_bar(
        quiet,
        total,
        prepared.iter().map(|p| p.sim.steps()).sum(),
        "steps",
    );
    let results: Vec<Result<Done>> = prepared
        .into_par_iter()
        .map(|p| {
            let mut progress = advance(bar.as_ref());
            let context = || format!("simulation{}", sweep_label(&p.scenario, p.value));
            let layout = SeriesLayout::new(
                &p.sim,
                &p.scenario,
                sweep.then(|| p.value.unwrap_or(f64::NAN)),
            );
            let (samples, summary, scan) = match keep {
                Keep::Summary | Keep::Rows => {
                    let every = if keep == Keep::Rows {
                        p.sim.every()
                    } else {
                        p.sim.every().max(p.sim.steps().div_ceil(PLOT_POINTS))
                    };
                    let mut rec = Recorder::new(every, p.sim.steps());
                    let summary = p
                        .sim
                        .run_with_progress(&mut rec, &mut progress)
                        .with_context(context)?;
                    (rec.samples, summary, None)
                }
                Keep::Stream => {
                    let mut scan = Scan::new(&p.sim);
                    let mut sink = SeriesSink::new(&p.sim, &layout, |s: &Sample, row: &[f64]| {
                        scan.take(s, row);
                        true
                    });
                    let summary = p
                        .sim
                        .run_with_progress(&mut sink, &mut progress)
                        .with_context(context)?;
                    let (rows, scale, samples) = scan.finish();
                    (samples, summary, Some((rows, scale)))
                }
            };
            Ok(Done {
                value: p.value,
                scenario: p.scenario,
                sim: p.sim,
                layout,
                samples,
                summary,
                scan,
            })
        })
        .collect();
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    results.into_iter().collect()
}

/// A column of a run's time series: how its value is read off a sample.
#[derive(Clone, Copy, Debug)]
enum Column {
    /// The run's sweep value.
    Value,
    /// The controller's set point at the sample's time.
    Target,
    /// A figure of the whole sample.
    Sample(fn(&Sample) -> f64),
    /// A figure of actuator `i` (0 the driven one, 1 the bias actuator).
    Actuator(usize, fn(&ActuatorSample) -> f64),
}

/// A column's name and how its value is read: one table, so that a name
/// and its value cannot drift apart.
type Accessor<T> = (&'static str, fn(&T) -> f64);

/// Whether the series has a column for the simulator's actuator figure
/// `name` of actuator `i` (0 the driven one): the currents are the driven
/// actuator's alone, and the energies are summed into [`TOTAL_COLUMNS`].
fn is_actuator_column(name: &str, i: usize) -> bool {
    match name {
        "supply_current_a" | "fiber_current_a" => i == 0,
        "energy_j" => false,
        _ => true,
    }
}

/// The whole sample's figures after the actuators'.
const TOTAL_COLUMNS: [Accessor<Sample>; 2] = [
    ("energy_j", |s| {
        s.actuators().iter().map(|a| a.energy_j).sum()
    }),
    ("work_j", |s| s.work_j),
];

/// The columns of a run's time series and how a sample becomes a row: the
/// one definition of the series, for the kept table and the streamed one.
#[derive(Clone, Debug)]
struct SeriesLayout {
    /// The sweep value of the run, as the first column of a sweep's series.
    value: Option<f64>,
    /// Each column's name (the sweep value's named by [`Self::columns`]'s
    /// key) and value, in order.
    columns: Vec<(String, Column)>,
}

impl SeriesLayout {
    fn new(sim: &Simulator, scenario: &Scenario, value: Option<f64>) -> Self {
        let mut columns: Vec<(String, Column)> = Vec::new();
        if value.is_some() {
            columns.push((String::new(), Column::Value));
        }
        columns.push(("time_s".into(), Column::Sample(|s| s.time_s)));
        if sim.target_mm_at(0.0).is_some() {
            columns.push(("target_mm".into(), Column::Target));
        }
        for (i, prefix) in ["", "bias_"].iter().enumerate().take(sim.actuator_count()) {
            // In the simulator's order of its figures.
            columns.extend(
                ActuatorSample::FIELDS
                    .iter()
                    .filter(|(name, _)| is_actuator_column(name, i))
                    .map(|&(name, f)| (format!("{prefix}{name}"), Column::Actuator(i, f))),
            );
        }
        columns.extend(
            TOTAL_COLUMNS
                .iter()
                .map(|&(name, f)| (name.to_string(), Column::Sample(f))),
        );
        if scenario.dynamics.is_some() {
            columns.push(("velocity_mm_s".into(), Column::Sample(|s| s.velocity_mm_s)));
        }
        SeriesLayout { value, columns }
    }

    /// The column names; `key` names the sweep value's column.
    fn columns(&self, key: &str) -> Vec<String> {
        self.columns
            .iter()
            .map(|(name, c)| match c {
                Column::Value => key.to_string(),
                _ => name.clone(),
            })
            .collect()
    }

    /// The row of sample `s` into `row` (cleared first).
    fn row(&self, sim: &Simulator, s: &Sample, row: &mut Vec<f64>) {
        row.clear();
        row.extend(self.columns.iter().map(|(_, c)| match *c {
            Column::Value => self.value.unwrap_or(f64::NAN),
            Column::Target => sim.target_mm_at(s.time_s).unwrap_or(f64::NAN),
            Column::Sample(f) => f(s),
            Column::Actuator(i, f) => f(&s.actuators[i]),
        }));
    }
}

/// The sink of both passes of a streamed series: keeps the steps the series
/// keeps (every `output.every`-th, [`Recorder::keeps`]), makes each one's row
/// by the run's layout and hands it, with its sample, to `take`; once `take`
/// returns false, no more.
struct SeriesSink<'a, F> {
    sim: &'a Simulator,
    layout: &'a SeriesLayout,
    every: u64,
    row: Vec<f64>,
    take: F,
    stopped: bool,
}

impl<'a, F: FnMut(&Sample, &[f64]) -> bool> SeriesSink<'a, F> {
    fn new(sim: &'a Simulator, layout: &'a SeriesLayout, take: F) -> Self {
        SeriesSink {
            sim,
            layout,
            every: sim.every(),
            row: Vec::new(),
            take,
            stopped: false,
        }
    }
}

impl<F: FnMut(&Sample, &[f64]) -> bool> Sink for SeriesSink<'_, F> {
    #[inline]
    fn wants(&self, step: u64, total: u64) -> bool {
        !self.stopped && Recorder::keeps(step, total, self.every)
    }
    fn record(&mut self, sample: &Sample) {
        self.layout.row(self.sim, sample, &mut self.row);
        self.stopped = !(self.take)(sample, &self.row);
    }
}

/// The first pass of a streamed series: counts its rows, takes the largest
/// magnitude of each column (the renderers' noise rule needs it before the
/// first row is written) and the samples of the figure, in memory
/// independent of the run's length.
struct Scan {
    rows: u64,
    scale: Vec<f64>,
    figure: FigurePoints,
}

impl Scan {
    fn new(sim: &Simulator) -> Self {
        let expected = sim.series_rows();
        Scan {
            rows: 0,
            scale: Vec::new(),
            figure: FigurePoints::new(sim.duration_s(), expected <= PLOT_POINTS),
        }
    }

    /// One row of the series and the sample it was made from.
    fn take(&mut self, sample: &Sample, row: &[f64]) {
        if self.scale.len() < row.len() {
            self.scale.resize(row.len(), 0.0);
        }
        for (m, v) in self.scale.iter_mut().zip(row) {
            if v.is_finite() {
                *m = m.max(v.abs());
            }
        }
        self.rows += 1;
        self.figure.push(sample);
    }

    fn finish(self) -> (u64, Vec<f64>, Vec<Sample>) {
        (self.rows, self.scale, self.figure.finish())
    }
}

/// The samples of a streamed run's figure, from the rows of its series:
/// every row of a short series (at most [`PLOT_POINTS`]); of a longer one,
/// the first and the last row and, in each of [`FIGURE_SPANS`] equal spans
/// of time, the rows of the lowest and highest contraction, temperature and
/// supply current of the driven actuator (the three panels), in time order.
/// The figure thus keeps every peak and trough the series has, in at most
/// `6 * FIGURE_SPANS + 2` samples whatever the run's length.
struct FigurePoints {
    keep_all: bool,
    duration_s: f64,
    span: usize,
    /// Lowest and highest of each panel's quantity in the open span.
    extremes: [Option<(f64, Sample)>; 6],
    last: Option<Sample>,
    out: Vec<Sample>,
}

impl FigurePoints {
    fn new(duration_s: f64, keep_all: bool) -> Self {
        FigurePoints {
            keep_all,
            duration_s,
            span: 0,
            extremes: [None; 6],
            last: None,
            out: Vec::new(),
        }
    }

    fn push(&mut self, s: &Sample) {
        if self.keep_all || self.out.is_empty() {
            self.out.push(*s);
            return;
        }
        let frac = if self.duration_s > 0.0 {
            s.time_s / self.duration_s
        } else {
            0.0
        };
        let span = ((frac * FIGURE_SPANS as f64) as usize).min(FIGURE_SPANS - 1);
        if span != self.span {
            self.flush();
            self.span = span;
        }
        let a = &s.actuators[0];
        for (k, v) in [a.contraction_mm, a.temperature_c, a.supply_current_a]
            .into_iter()
            .enumerate()
        {
            let (lo, hi) = (2 * k, 2 * k + 1);
            if self.extremes[lo].is_none_or(|(m, _)| v < m) {
                self.extremes[lo] = Some((v, *s));
            }
            if self.extremes[hi].is_none_or(|(m, _)| v > m) {
                self.extremes[hi] = Some((v, *s));
            }
        }
        self.last = Some(*s);
    }

    /// The open span's extremes, in time order, into the figure's samples.
    fn flush(&mut self) {
        let mut picked: Vec<Sample> = self
            .extremes
            .iter_mut()
            .filter_map(|e| e.take())
            .map(|(_, s)| s)
            .collect();
        picked.sort_by(|a, b| a.time_s.total_cmp(&b.time_s));
        for s in picked {
            if self.out.last().is_none_or(|p| s.time_s > p.time_s) {
                self.out.push(s);
            }
        }
    }

    fn finish(mut self) -> Vec<Sample> {
        self.flush();
        if let Some(s) = self.last
            && self.out.last().is_none_or(|p| s.time_s > p.time_s)
        {
            self.out.push(s);
        }
        self.out
    }
}

/// The second pass of a streamed series: replays each run (the stepping is
/// deterministic, so the replay gives the first pass's states bit for bit)
/// and hands each row to the renderer as it is made.
struct SeriesRows {
    runs: Vec<(Simulator, SeriesLayout)>,
    quiet: bool,
}

impl RowSource for SeriesRows {
    fn each_row(&self, row: &mut dyn FnMut(&[f64]) -> std::io::Result<()>) -> std::io::Result<()> {
        let total: u64 = self.runs.iter().map(|(sim, _)| work(sim)).sum();
        let len = self.runs.iter().map(|(sim, _)| sim.steps()).sum();
        let bar = progress_bar(self.quiet, total, len, "steps written");
        let mut result = Ok(());
        for (sim, layout) in &self.runs {
            // Each row to `row`; after its first error, no more rows (the
            // error is kept and returned).
            let mut error = None;
            let mut sink = SeriesSink::new(sim, layout, |_: &Sample, r: &[f64]| match row(r) {
                Ok(()) => true,
                Err(e) => {
                    error = Some(e);
                    false
                }
            });
            let run = sim.run_with_progress(&mut sink, &mut advance(bar.as_ref()));
            if let Some(e) = error {
                result = Err(e);
                break;
            }
            if let Err(e) = run {
                result = Err(SourceFailure::error(format!("simulation: {e}")));
                break;
            }
        }
        if let Some(b) = bar {
            b.finish_and_clear();
        }
        result
    }
}

fn opt(v: Option<f64>) -> Value {
    v.into()
}

/// A figure of a run: its name and its getter (`None` where the figure is
/// undefined, or a closed-loop figure of an open-loop run).
pub(crate) type RunFigure = (&'static str, fn(&RunSummary) -> Option<f64>);

/// The open-loop summary figures of a run, in report order: [`summary_pairs`]
/// and [`run_figures`] read them.
pub(crate) const SUMMARY_FIGURES: &[RunFigure] = &[
    ("lag_s", |s| s.lag_s),
    ("rise_time_s", |s| s.rise_time_s),
    ("peak_contraction_mm", |s| Some(s.peak_contraction_mm)),
    ("peak_time_s", |s| Some(s.peak_time_s)),
    ("final_contraction_mm", |s| Some(s.final_contraction_mm)),
    ("settling_time_s", |s| s.settling_time_s),
    ("peak_temperature_c", |s| Some(s.peak_temperature_c)),
    ("peak_stress_mpa", |s| Some(s.peak_stress_mpa)),
    ("peak_fiber_strain", |s| Some(s.peak_fiber_strain)),
    ("min_rm", |s| Some(s.min_rm)),
    ("energy_j", |s| Some(s.energy_j)),
    ("work_j", |s| Some(s.work_j)),
    ("work_out_j", |s| Some(s.work_out_j)),
    ("efficiency", |s| s.efficiency),
];

fn summary_pairs(s: &RunSummary) -> Vec<(&'static str, Value)> {
    SUMMARY_FIGURES
        .iter()
        .map(|&(name, get)| (name, opt(get(s))))
        .collect()
}

/// The closed-loop figures of a controlled run that vary from run to run,
/// in report order: [`control_pairs`] and [`run_figures`] read them.
const CONTROL_FIGURES: &[RunFigure] = &[
    ("limit_cycle_pp_mm", |s| {
        s.control.as_ref().map(|c| c.limit_cycle_pp_mm)
    }),
    ("window_min_contraction_mm", |s| {
        s.control.as_ref().map(|c| c.window_min_mm)
    }),
    ("window_max_contraction_mm", |s| {
        s.control.as_ref().map(|c| c.window_max_mm)
    }),
    ("rms_error_mm", |s| {
        s.control.as_ref().map(|c| c.rms_error_mm)
    }),
    ("steady_rms_error_mm", |s| {
        s.control.as_ref().map(|c| c.steady_rms_error_mm)
    }),
    ("overshoot_mm", |s| {
        s.control.as_ref().map(|c| c.overshoot_mm)
    }),
    ("control_settling_time_s", |s| {
        s.control.as_ref().and_then(|c| c.settling_time_s)
    }),
    ("current_switches", |s| {
        s.control.as_ref().map(|c| c.current_switches as f64)
    }),
    ("window_current_switches", |s| {
        s.control.as_ref().map(|c| c.window_switches as f64)
    }),
    ("window_power_w", |s| {
        s.control.as_ref().map(|c| c.window_power_w)
    }),
];

/// The figures of [`CONTROL_FIGURES`] that are counts (reported as integers).
const CONTROL_COUNTS: [&str; 2] = ["current_switches", "window_current_switches"];

/// The figures of a run that `--check-step` compares and a Monte Carlo
/// analysis gives the distributions of: every open-loop summary figure and,
/// for a controlled scenario, every closed-loop one (limit cycle, errors,
/// overshoot, settling, switches, power).
pub(crate) fn run_figures(controlled: bool) -> Vec<RunFigure> {
    let control: &[RunFigure] = if controlled { CONTROL_FIGURES } else { &[] };
    [SUMMARY_FIGURES, control].concat()
}

/// The closed-loop figures of a controlled run (empty otherwise): the
/// controller's law, window and settling band, then [`CONTROL_FIGURES`].
fn control_pairs(s: &RunSummary) -> Vec<(&'static str, Value)> {
    let Some(c) = &s.control else {
        return Vec::new();
    };
    let mut v: Vec<(&'static str, Value)> = vec![
        ("control_law", c.law.into()),
        ("control_window_s", c.window_s.into()),
        ("control_settling_tol_mm", c.settling_tol_mm.into()),
    ];
    v.extend(CONTROL_FIGURES.iter().map(|&(name, get)| {
        let value = match get(s) {
            Some(n) if CONTROL_COUNTS.contains(&name) => Value::Int(n as i64),
            x => opt(x),
        };
        (name, value)
    }));
    v
}

/// All summary figures of a run: the open-loop ones, then the closed-loop ones.
fn all_pairs(s: &RunSummary) -> Vec<(&'static str, Value)> {
    let mut v = summary_pairs(s);
    v.extend(control_pairs(s));
    v
}

/// The kept time series of a run; `key` names the sweep value's column.
fn series_table(d: &Done, key: &str) -> Table {
    let cols = d.layout.columns(key);
    let col_refs: Vec<&str> = cols.iter().map(String::as_str).collect();
    let mut t = Table::new("time_series", &col_refs);
    let mut row = Vec::with_capacity(cols.len());
    for s in &d.samples {
        d.layout.row(&d.sim, s, &mut row);
        t.push_nums(&row);
    }
    t
}

/// The streamed time series of the runs (in order, as the kept table's rows
/// would be), from the first pass's sizes and scales.
fn series_stream(done: &[Done], key: Option<&str>, quiet: bool) -> StreamedTable {
    let runs: Vec<(Simulator, SeriesLayout)> = done
        .iter()
        .map(|d| (d.sim.clone(), d.layout.clone()))
        .collect();
    let columns = runs[0].1.columns(key.unwrap_or(""));
    let mut scale = vec![0.0_f64; columns.len()];
    let mut rows = 0;
    for (n, s) in done.iter().filter_map(|d| d.scan.as_ref()) {
        rows += n;
        for (m, v) in scale.iter_mut().zip(s) {
            *m = m.max(*v);
        }
    }
    StreamedTable {
        name: "time_series".into(),
        columns,
        rows,
        scale,
        source: Arc::new(SeriesRows { runs, quiet }),
    }
}

fn sweep_column(key: &str) -> String {
    // `input.amplitude_a` -> `amplitude_a`: the leaf keeps its unit.
    key.rsplit('.').next().unwrap_or(key).to_string()
}

fn build_report(
    done: &[Done],
    path: &Path,
    sweep_key: Option<&str>,
    keep: Keep,
    quiet: bool,
) -> (Study, Figure) {
    let first = &done[0];
    let name = if first.scenario.name.is_empty() {
        path.display().to_string()
    } else {
        first.scenario.name.clone()
    };
    let mut r = Study::new(format!("Simulation: {name}"));
    if !first.scenario.description.is_empty() {
        r.note(first.scenario.description.clone());
    }
    // The driven actuator's material (after any --material/--diameter-mm).
    if let Ok(m) = first
        .scenario
        .actuator
        .spec("actuator")
        .map_err(crate::error::AppError::from)
        .and_then(|s| Ok(s.fiber_material()?))
    {
        r.kv("material", m.name)
            .kv("fiber_diameter_mm", m.diameter_mm);
    }
    r.kv("actuators", first.sim.actuator_count() as i64)
        .kv("steps", first.sim.steps() as i64)
        .kv("step_s", first.sim.step_s())
        .kv("duration_s", first.sim.duration_s())
        .kv("substeps", first.sim.substeps() as i64);
    match sweep_key {
        None => {
            for (k, v) in all_pairs(&first.summary) {
                r.kv(k, v);
            }
            match keep {
                Keep::Summary => {}
                Keep::Rows => r.tables.push(series_table(first, "")),
                Keep::Stream => r.stream = Some(series_stream(done, None, quiet)),
            }
        }
        Some(key) => {
            let leaf = sweep_column(key);
            r.kv("sweep_key", key).kv("runs", done.len() as i64);
            let mut cols = vec![leaf.clone()];
            cols.extend(all_pairs(&first.summary).iter().map(|(k, _)| k.to_string()));
            let refs: Vec<&str> = cols.iter().map(String::as_str).collect();
            let mut t = Table::new("runs", &refs);
            for d in done {
                let mut row = vec![opt(d.value)];
                row.extend(all_pairs(&d.summary).into_iter().map(|(_, v)| v));
                t.push(row);
            }
            r.tables.push(t);
            if keep == Keep::Stream {
                r.stream = Some(series_stream(done, Some(&leaf), quiet));
            } else if keep == Keep::Rows {
                let mut all: Option<Table> = None;
                for d in done {
                    let part = series_table(d, &leaf);
                    match &mut all {
                        None => all = Some(part),
                        Some(t) => t.rows.extend(part.rows),
                    }
                }
                r.tables.extend(all);
            }
        }
    }
    let (mth, band) = first.sim.summary_thresholds();
    r.note(format!(
        "contraction = shortening of the driven actuator since t = 0; lag = current on until contraction >= {mth} mm; \
         rise = 10-90 % of the peak; settling = within {} % of the final value",
        band * 100.0
    ));
    if let Some(law) = first.sim.control_law() {
        r.note(format!(
            "closed loop ({} law): error = target_mm - contraction; limit_cycle_pp_mm = peak-to-peak contraction over \
             the last control_window_s; overshoot = largest contraction beyond the set point; control settling = \
             error within control_settling_tol_mm to the end (NaN: never settles)",
            law.name()
        ));
    }
    if first.sim.actuator_count() == 2 {
        r.note("antagonistic pair: columns without prefix are the driven actuator, bias_* the bias actuator; strokes sum to a constant");
    }
    (r, figure(done, &name, sweep_key.unwrap_or("")))
}

fn figure(done: &[Done], name: &str, key: &str) -> Figure {
    let mut contraction = Panel::new(
        "Contraction of the driven actuator",
        "time_s",
        "contraction_mm",
    );
    let mut temperature = Panel::new("Fiber temperature", "time_s", "temperature_C");
    let mut current = Panel::new("Supply current", "time_s", "current_A");
    let many = done.len() > 1;
    for d in done {
        let label = match d.value {
            Some(v) if many => value_label(key, v),
            _ => "driven".to_string(),
        };
        let pts = |f: fn(&Sample) -> f64| {
            d.samples
                .iter()
                .map(|s| (s.time_s, f(s)))
                .collect::<Vec<_>>()
        };
        // A sweep's curves are coloured by their value, with a colour bar
        // instead of a legend entry per run.
        let valued = |series: Series| match d.value {
            Some(v) if many => series.with_value(v),
            _ => series,
        };
        contraction = contraction.with(valued(Series::line(
            label.clone(),
            pts(|s| s.actuators[0].contraction_mm),
        )));
        if d.sim.target_mm_at(0.0).is_some() {
            let target = d
                .samples
                .iter()
                .map(|s| (s.time_s, d.sim.target_mm_at(s.time_s).unwrap_or(f64::NAN)))
                .collect();
            let tl = if many {
                format!("set point, {label}")
            } else {
                "set point".to_string()
            };
            contraction = contraction.with(Series::line(tl, target));
        }
        temperature = temperature.with(valued(Series::line(
            label.clone(),
            pts(|s| s.actuators[0].temperature_c),
        )));
        current = current.with(valued(Series::line(
            label,
            pts(|s| s.actuators[0].supply_current_a),
        )));
    }
    // A closed-loop run settles into a limit cycle of a few micrometres that
    // the whole-run axis flattens: an inset on the last fifth of the run
    // shows it on its own scale.
    if let [d] = done
        && d.sim.target_mm_at(0.0).is_some()
        && let Some(inset) = limit_cycle_inset(d)
    {
        contraction = contraction.inset(inset, (0.42, 0.45, 0.55, 0.5));
    }
    let values: Vec<f64> = done.iter().filter_map(|d| d.value).collect();
    let mut panels = vec![contraction, temperature, current];
    if many && !values.is_empty() {
        let (lo, hi) = values
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
                (l.min(v), h.max(v))
            });
        let leaf = key.rsplit('.').next().unwrap_or(key);
        panels = panels
            .into_iter()
            .map(|p| p.colour_bar(smact_plot::axis_title(leaf), lo, hi))
            .collect();
    }
    Figure::row(name.to_string(), panels)
}

/// The last fifth of a controlled run, contraction and set point, zoomed on
/// the deviation; `None` when the deviation is not small against the
/// response (then the main axis shows it well enough).
fn limit_cycle_inset(d: &Done) -> Option<Panel> {
    let end = d.samples.last()?.time_s;
    let from = 0.8 * end;
    let tail: Vec<(f64, f64, f64)> = d
        .samples
        .iter()
        .filter(|s| s.time_s >= from)
        .map(|s| {
            let target = d.sim.target_mm_at(s.time_s).unwrap_or(f64::NAN);
            (s.time_s, s.actuators[0].contraction_mm, target)
        })
        .collect();
    let full = d
        .samples
        .iter()
        .map(|s| s.actuators[0].contraction_mm.abs())
        .fold(0.0, f64::max);
    let (lo, hi) = tail
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &(_, c, t)| {
            (l.min(c).min(t), h.max(c).max(t))
        });
    let span = hi - lo;
    if tail.len() < 4 || !(span.is_finite() && full > 0.0) || span > 0.1 * full {
        return None;
    }
    let pad = 0.15 * span.max(1e-6);
    Some(
        Panel::new(
            format!("last {} s", crate::format::number(end - from)),
            "time_s",
            "contraction_mm",
        )
        .with(Series::line(
            "contraction",
            tail.iter().map(|&(t, c, _)| (t, c)).collect(),
        ))
        .with(Series::dashed(
            "set point",
            tail.iter().map(|&(t, _, g)| (t, g)).collect(),
        ))
        .x_range(from, end)
        .y_range(lo - pad, hi + pad),
    )
}

fn value_label(key: &str, v: f64) -> String {
    if key.ends_with("_s") {
        format!("{} ms", (v * 1e6).round() / 1e3)
    } else if key.ends_with("_a") {
        format!("{} A", (v * 1e3).round() / 1e3)
    } else {
        format!("{v}")
    }
}

fn family_table(f: &Family, name: &str, leaf: &str) -> Table {
    let mut t = Table::new(
        name,
        &[
            leaf,
            "lag_s",
            "rise_time_s",
            "peak_contraction_mm",
            "peak_temperature_c",
            "min_rm",
            "energy_j",
            "efficiency",
        ],
    );
    for c in &f.curves {
        let s = &c.summary;
        t.push(vec![
            c.value.into(),
            opt(s.lag_s),
            opt(s.rise_time_s),
            s.peak_contraction_mm.into(),
            s.peak_temperature_c.into(),
            s.min_rm.into(),
            s.energy_j.into(),
            opt(s.efficiency),
        ]);
    }
    t
}

/// The prototype pair's pulse response (thesis Section 4.4, Fig. 4.8-4.9),
/// for the main job: the amplitude family (50 ms, 4.2-7.8 A) and the width
/// family (7.8 A, 20-65 ms) under the warm-start reading, with the literal
/// reading's peak temperatures for contrast. Returns the report and a
/// two-panel figure of contraction against time.
pub fn prototype_pulse_summary() -> Result<(Study, Figure)> {
    let amp = thesis::pulse_amplitude_family(ThermalReading::WarmStart)?;
    let width = thesis::pulse_width_family(ThermalReading::WarmStart)?;
    let literal = thesis::pulse_amplitude_family(ThermalReading::Literal)?;
    let mut r =
        Study::new("Prototype antagonistic pair: open-loop pulse response (thesis Fig. 4.8-4.9)");
    let lags: Vec<f64> = amp.curves.iter().filter_map(|c| c.summary.lag_s).collect();
    let moved = amp
        .curves
        .iter()
        .filter(|c| c.summary.lag_s.is_some())
        .count();
    r.kv("amplitude_runs", amp.curves.len() as i64)
        .kv("amplitude_runs_that_move", moved as i64)
        .kv(
            "lag_longest_s",
            lags.iter().copied().fold(f64::NAN, f64::max),
        )
        .kv(
            "lag_shortest_s",
            lags.iter().copied().fold(f64::NAN, f64::min),
        )
        .kv(
            "peak_contraction_7_8a_mm",
            amp.curves
                .last()
                .map_or(f64::NAN, |c| c.summary.peak_contraction_mm),
        )
        .kv(
            "literal_reading_peak_temperature_max_c",
            literal
                .curves
                .iter()
                .map(|c| c.summary.peak_temperature_c)
                .fold(f64::NAN, f64::max),
        )
        .kv(
            "literal_reading_runs_that_move",
            literal
                .curves
                .iter()
                .filter(|c| c.summary.lag_s.is_some())
                .count() as i64,
        );
    r.tables
        .push(family_table(&amp, "pulse_amplitude_50ms", "amplitude_a"));
    r.tables
        .push(family_table(&width, "pulse_width_7_8a", "width_s"));
    r.note(
        "thermal reading: C = 2120, a = 2.0, supply current / 12 fibers; fibers start warm at 80 C (read literally, \
         from 25 C, no pulse heats a fiber past As = 87.5 C and nothing moves); see docs/MODEL-sim.md",
    );
    r.note("lag = pulse start until 0.01 mm of contraction; the bias actuator is a second prototype, the driven one pre-stretched 6 mm");
    let fig = Figure::row(
        "Prototype pair, open-loop pulse response (warm start)",
        vec![
            smact_reproduce::panels::family_panel(
                &amp,
                "50 ms pulses, 4.2-7.8 A",
                "Pulse amplitude (A)",
                1.0,
                false,
            ),
            smact_reproduce::panels::family_panel(
                &width,
                "7.8 A pulses, 20-65 ms",
                "Pulse width (ms)",
                1e3,
                false,
            ),
        ],
    );
    Ok((r, fig))
}

/// The one run of a scenario given as TOML text, for front ends that build
/// scenarios themselves (the Python package): `overrides` (dotted key,
/// TOML value) applied as `--set` would, a `[sweep]` table ignored (the
/// base run), a current table's `input.file` read relative to `base_dir`,
/// and the simulator compiled (every field validated). `origin` names the
/// text in error messages (a file name, or "scenario").
pub fn scenario_from_text(
    text: &str,
    origin: &str,
    base_dir: &Path,
    overrides: &[(String, toml::Value)],
) -> Result<(Scenario, Simulator)> {
    let doc = ScenarioDoc::parse(text).map_err(|e| AppError::from(e).in_file(origin))?;
    scenario_from_doc(doc, origin, base_dir, overrides, &TableCache::new())
}

/// [`scenario_from_text`] for many runs of one text (the lanes of a batch):
/// the text parsed once, its `input.file` read once; `runs[i]` the overrides
/// of run `i`. The error of the first failing run, with its index (a text
/// that does not parse fails as run 0).
pub fn simulators_from_text(
    text: &str,
    origin: &str,
    base_dir: &Path,
    runs: &[Vec<(String, toml::Value)>],
) -> std::result::Result<Vec<Simulator>, (usize, AppError)> {
    let doc = ScenarioDoc::parse(text).map_err(|e| (0, AppError::from(e).in_file(origin)))?;
    let table = TableCache::new();
    runs.iter()
        .enumerate()
        .map(|(i, sets)| {
            scenario_from_doc(doc.clone(), origin, base_dir, sets, &table)
                .map(|(_, sim)| sim)
                .map_err(|e| (i, e))
        })
        .collect()
}

fn scenario_from_doc(
    mut doc: ScenarioDoc,
    origin: &str,
    base_dir: &Path,
    overrides: &[(String, toml::Value)],
    table: &TableCache,
) -> Result<(Scenario, Simulator)> {
    for (key, value) in overrides {
        doc.set(key, value.clone())?;
    }
    let mut scenario = doc.scenario().with_context(|| origin.to_string())?;
    load_table(&mut scenario, base_dir, table)?;
    let sim = Simulator::new(&scenario).with_context(|| origin.to_string())?;
    Ok((scenario, sim))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(t: f64, c: f64) -> Sample {
        let mut s = Sample {
            time_s: t,
            count: 1,
            ..Sample::default()
        };
        s.actuators[0].contraction_mm = c;
        s.actuators[0].temperature_c = 25.0 + c;
        s
    }

    #[test]
    fn each_series_column_holds_the_figure_it_is_named_for() {
        // A pair with a mass (bias_* and velocity columns) in a sweep: every
        // figure of the sample a distinct number, each column's value looked
        // up by its name here, independently of the layout's table.
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
        let text = std::fs::read_to_string(dir.join("prototype-pair-mass.toml")).unwrap();
        let (scenario, sim) = scenario_from_text(&text, "scenario", &dir, &[]).unwrap();
        assert_eq!(sim.actuator_count(), 2);
        let layout = SeriesLayout::new(&sim, &scenario, Some(7.0));
        let mut s = Sample {
            time_s: 0.5,
            count: 2,
            work_j: 0.25,
            velocity_mm_s: -3.0,
            ..Sample::default()
        };
        for (i, a) in s.actuators.iter_mut().enumerate() {
            let b = 100.0 * i as f64;
            *a = ActuatorSample {
                supply_current_a: b + 1.0,
                fiber_current_a: b + 2.0,
                temperature_c: b + 3.0,
                rm: b + 4.0,
                stress_mpa: b + 5.0,
                strain: b + 6.0,
                force_n: b + 7.0,
                stroke_mm: b + 8.0,
                length_mm: b + 9.0,
                contraction_mm: b + 10.0,
                energy_j: b + 11.0,
                resistance_ohm: b + 12.0,
            };
        }
        let per_actuator = [
            "temperature_c",
            "rm",
            "stress_mpa",
            "strain",
            "force_n",
            "stroke_mm",
            "length_mm",
            "contraction_mm",
            "resistance_ohm",
        ];
        let mut expected: Vec<(String, f64)> = vec![
            ("amplitude_a".into(), 7.0),
            ("time_s".into(), 0.5),
            ("supply_current_a".into(), 1.0),
            ("fiber_current_a".into(), 2.0),
        ];
        for (prefix, b) in [("", 0.0), ("bias_", 100.0)] {
            for (name, v) in per_actuator
                .iter()
                .zip([3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0, 10.0, 12.0])
            {
                expected.push((format!("{prefix}{name}"), b + v));
            }
        }
        expected.push(("energy_j".into(), 11.0 + 111.0));
        expected.push(("work_j".into(), 0.25));
        expected.push(("velocity_mm_s".into(), -3.0));
        let mut row = Vec::new();
        layout.row(&sim, &s, &mut row);
        let got: Vec<(String, f64)> = layout.columns("amplitude_a").into_iter().zip(row).collect();
        assert_eq!(got, expected);
    }

    #[test]
    fn the_replay_writes_no_row_after_the_first_write_error() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
        let text = std::fs::read_to_string(dir.join("constant-force-step.toml")).unwrap();
        let (scenario, sim) = scenario_from_text(&text, "scenario", &dir, &[]).unwrap();
        assert!(sim.steps() / sim.every() > 10, "a series of many rows");
        let layout = SeriesLayout::new(&sim, &scenario, None);
        let rows = SeriesRows {
            runs: vec![(sim.clone(), layout.clone()), (sim, layout)],
            quiet: true,
        };
        let mut calls = 0;
        let r = rows.each_row(&mut |_| {
            calls += 1;
            Err(std::io::Error::other("disk full"))
        });
        assert_eq!(r.unwrap_err().to_string(), "disk full");
        assert_eq!(calls, 1, "rows were written after the first error");
    }

    #[test]
    fn the_figure_of_a_long_series_keeps_its_peaks_in_bounded_samples() {
        // 10^6 rows, flat but for a one-row spike up and one down: an
        // every-n-th decimation to a few thousand points would miss both.
        let n = 1_000_000u64;
        let mut f = FigurePoints::new(1.0, false);
        for k in 0..=n {
            let c = match k {
                123_457 => 2.5,
                654_321 => -1.5,
                _ => 0.0,
            };
            f.push(&sample(k as f64 / n as f64, c));
        }
        let pts = f.finish();
        assert!(pts.len() <= 6 * FIGURE_SPANS + 2, "{} samples", pts.len());
        assert!(
            pts.windows(2).all(|w| w[0].time_s < w[1].time_s),
            "time order"
        );
        assert_eq!(pts[0].time_s, 0.0);
        assert_eq!(pts.last().map(|s| s.time_s), Some(1.0));
        let c: Vec<f64> = pts.iter().map(|s| s.actuators[0].contraction_mm).collect();
        assert!(c.contains(&2.5) && c.contains(&-1.5), "a peak was lost");
        // A short series keeps every row.
        let mut f = FigurePoints::new(1.0, true);
        for k in 0..=10 {
            f.push(&sample(k as f64 / 10.0, 0.0));
        }
        assert_eq!(f.finish().len(), 11);
    }
}
