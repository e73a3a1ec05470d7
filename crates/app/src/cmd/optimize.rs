//! `smact optimize`: search the whole design space of the woven tension
//! actuator in an envelope (thesis Section 4.3, "automate the design
//! process") for the strongest design at a stroke, the lightest one pulling
//! a force, or the Pareto front of force against mass. Thin glue over
//! `smact::actuator::optimize`.

use std::time::Instant;

#[allow(unused_imports)]
use crate::prelude::*;
use smact::actuator::optimize::{
    Envelope, Goal, Limits, OffsetAngleGrid, OptimizeProblem, OptimizeResult, OptimizedDesign,
    Optimizer, RunOptions, SearchGrid,
};
use smact::actuator::{ActuatorModel, Drive};
use smact::fiber::Branch;
use smact_plot::{Figure, Panel, Series};

use super::actuator::{ActuatorSource, rated_margin};
use super::common::{positive, within};
use crate::output::OutputArgs;
use crate::study::{Study, Table, Value};

/// What to optimise.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize, serde::Deserialize,
)]
pub enum GoalArg {
    /// The largest force at the stroke.
    MaxForce,
    /// The lightest design pulling at least --force-n at the stroke.
    MinMass,
    /// The designs not beaten in both force and mass.
    Pareto,
}

/// Thermal state at the stroke.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize, serde::Deserialize,
)]
pub enum DriveArg {
    /// Fully Austenite (Rm = 0), no stress-induced Martensite: the fast case.
    Austenite,
    /// Fully Martensite (Rm = 1), the cold actuator.
    Martensite,
    /// The rated current: steady temperature Af + --rated-margin-c, with stress-induced Martensite.
    Rated,
    /// A fiber temperature (--temperature-c) on the heating branch, with stress-induced Martensite.
    Temperature,
}

/// How the offset angle is searched.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize, serde::Deserialize,
)]
pub enum BetaArg {
    /// --beta-points angles evenly over (0, 180] deg (the chord is symmetric about 180).
    Free,
    /// The notch-aligned angles k*360/Nn deg.
    NotchMultiples,
}

/// Arguments of `smact optimize`.
#[derive(Debug, Clone, clap::Args, serde::Serialize, serde::Deserialize)]
#[command(allow_negative_numbers = true)]
pub struct Args {
    /// The base design: material, wiring, disk thickness and disk mass (scaled with the
    /// disk area); its geometry is searched.
    #[command(flatten)]
    pub actuator: ActuatorSource,
    /// Envelope diameter, mm (disk diameter plus one fiber must fit).
    #[arg(long = "envelope-diameter-mm")]
    pub envelope_diameter_mm: f64,
    /// Envelope length, mm (La + stroke + disk thickness must fit).
    #[arg(long = "envelope-length-mm")]
    pub envelope_length_mm: f64,
    /// Stroke at which the force is evaluated, mm.
    #[arg(long = "stroke-mm")]
    pub stroke_mm: f64,
    /// Required pulling force at the stroke, N (for --goal min-mass).
    #[arg(long = "force-n")]
    pub force_n: Option<f64>,
    /// What to optimise.
    #[arg(long, value_enum, default_value_t = GoalArg::MaxForce)]
    pub goal: GoalArg,
    /// Thermal state at the stroke.
    #[arg(long, value_enum, default_value_t = DriveArg::Austenite)]
    pub drive: DriveArg,
    /// Fiber temperature for --drive temperature, degC.
    #[arg(long = "temperature-c")]
    pub temperature_c: Option<f64>,
    /// Margin of the rated steady temperature above Af, degC (--drive rated).
    #[arg(long = "rated-margin-c", default_value_t = smact::actuator::DEFAULT_RATED_MARGIN_C)]
    pub rated_margin_c: f64,
    /// Fiber diameters to choose from, mm (comma-separated; default: the base design's,
    /// or --diameter-mm).
    #[arg(
        long = "fiber-diameter-mm",
        value_delimiter = ',',
        conflicts_with = "diameter_mm"
    )]
    pub fiber_diameter_mm: Vec<f64>,
    /// Smallest number of notches per disk Nn.
    #[arg(long = "notches-min", default_value_t = 1)]
    pub notches_min: u32,
    /// Largest number of notches per disk Nn.
    #[arg(long = "notches-max", default_value_t = 24)]
    pub notches_max: u32,
    /// Smallest number of disks Ns.
    #[arg(long = "disks-min", default_value_t = 2)]
    pub disks_min: u32,
    /// Largest number of disks Ns.
    #[arg(long = "disks-max", default_value_t = 24)]
    pub disks_max: u32,
    /// Disk diameters searched: Dmax*(i+1)/n, i = 0..n, Dmax = envelope diameter - fiber.
    #[arg(long = "diameter-points", default_value_t = 24)]
    pub diameter_points: usize,
    /// Contracted lengths searched: Lmax*(i+1)/n, Lmax = envelope length - stroke - disk thickness.
    #[arg(long = "length-points", default_value_t = 48)]
    pub length_points: usize,
    /// How the offset angle is searched.
    #[arg(long, value_enum, default_value_t = BetaArg::Free)]
    pub beta: BetaArg,
    /// Offset angles searched with --beta free: 180*(j+1)/n deg.
    #[arg(long = "beta-points", default_value_t = 36)]
    pub beta_points: usize,
    /// Largest fiber strain at the stroke, 0 to 1 (default: the base design's max_fiber_strain).
    #[arg(long = "max-strain")]
    pub max_strain: Option<f64>,
    /// Largest fiber stress at the stroke, MPa. Default 600 MPa, a short-life
    /// upper bound for NiTi; about 180 MPa for millions of cycles (thesis Chapter 2).
    #[arg(long = "max-stress-mpa", default_value_t = 600.0)]
    pub max_stress_mpa: f64,
    /// Search without any stress limit (the optimum then runs straight fibers at extreme stress).
    #[arg(long, conflicts_with = "max_stress_mpa")]
    pub no_stress_limit: bool,
    /// Smallest arc between neighbouring notches, pi*D/Nn, mm (fiber interference).
    /// Default: 5 fiber diameters of the thickest fiber searched; 0 for no limit.
    #[arg(long = "min-notch-pitch-mm")]
    pub min_notch_pitch_mm: Option<f64>,
    /// Life required (tightens the strain and stress limits from the fatigue table).
    #[command(flatten)]
    pub cycles: super::common::CyclesArg,
    /// Designs to list (max-force, min-mass).
    #[arg(long, default_value_t = 5)]
    pub top: usize,
    /// Tolerance analysis of every listed design: a TOML file with a
    /// [monte_carlo] table (runs, seed, [[monte_carlo.vary]]) whose keys are
    /// fields of the actuator description (`fiber_diameter_mm`,
    /// `material.as_c`, ...; a scenario's `actuator.spec.` prefix is
    /// accepted), drawn around each design's own values: the spread of its
    /// force at --stroke-mm and, with --goal min-mass, the probability that
    /// it still pulls --force-n.
    #[arg(long, value_name = "FILE")]
    pub tolerances: Option<std::path::PathBuf>,
    /// Runs of the tolerance analysis (overrides monte_carlo.runs of --tolerances).
    #[arg(long, value_name = "N", requires = "tolerances", value_parser = clap::value_parser!(u64).range(1..=smact::sim::monte_carlo::MAX_MC_RUNS))]
    pub monte_carlo: Option<u64>,
    /// Study the grid optimum without refining D, La and beta.
    #[arg(long = "no-refine")]
    pub no_refine: bool,
    /// Evaluate on one thread (the results are identical; for timing).
    #[arg(long)]
    pub serial: bool,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
    /// Search only the K-th of N blocks of the design space (for a batch
    /// scheduler's job array); join the shards' JSON with `smact merge`.
    #[arg(long, value_name = "K/N")]
    #[serde(skip)]
    pub shard: Option<super::merge::Shard>,
    /// Output format and files.
    #[command(flatten)]
    #[serde(skip)]
    pub out: OutputArgs,
}

/// Runs `smact optimize`.
pub fn study(a: &Args) -> Result<Study> {
    if let Some(sh) = a.shard {
        return shard_study(a, sh);
    }
    let (mut r, fig) = report(a)?;
    r.chart("optimize", fig);
    Ok(r)
}

/// A request checked and compiled: everything a search, a shard of it or
/// the merge of its shards needs.
struct Prepared {
    base: smact::actuator::ActuatorSpec,
    envelope: Envelope,
    stroke: f64,
    drive: Drive,
    goal: Goal,
    p: OptimizeProblem,
    cycle_limits: Option<smact::actuator::life::CycleLimits>,
    opt: Optimizer,
    opts: RunOptions,
    /// `--tolerances`, read before the search (a bad file fails at once).
    tolerances: Option<super::tolerance::ToleranceFile>,
}

impl Prepared {
    fn goal_name(&self) -> &'static str {
        match self.goal {
            Goal::MaxForce => "max-force",
            Goal::MinMass { .. } => "min-mass",
            Goal::Pareto => "pareto",
        }
    }
    fn title(&self) -> String {
        format!(
            "Design optimisation from {} ({})",
            self.base.name,
            self.goal_name()
        )
    }
}

/// The columns of a shard's grid-point table (`smact_actuator::optimize::GridPoint`).
const SHARD_COLUMNS: [&str; 11] = [
    "role",
    "force_n",
    "mass_g",
    "grid_index",
    "fiber",
    "notches",
    "disks",
    "diameter_mm",
    "offset_angle_deg",
    "length_mm",
    "refined",
];

/// `optimize --shard K/N`: the partial search of one block of work units,
/// as a study that `smact merge` finishes (the request is carried along as
/// `shard_request`, so the merge rebuilds the same problem).
fn shard_study(a: &Args, sh: super::merge::Shard) -> Result<Study> {
    let prep = prepare(a)?;
    let block = sh.check_units("--shard", prep.opt.work_units())?;
    let first = block.start;
    let t0 = Instant::now();
    let part = prep.opt.search(prep.goal, &prep.opts, block, &|_| {})?;
    let elapsed = t0.elapsed().as_secs_f64();
    let mut r = Study::new(prep.title());
    let request = serde_json::to_string(a)
        .map_err(|e| AppError::Failure(format!("--shard: the request cannot be recorded: {e}")))?;
    r.kv("shard", sh.to_string())
        .kv("shard_of", "optimize")
        .kv("shard_first_unit", first as i64)
        .kv("shard_request", request)
        .kv("geometries_evaluated", part.evaluated as usize)
        .kv("geometries_feasible", part.feasible as usize)
        .kv("search_time_s", elapsed);
    let mut t = Table::new("shard_grid_points", &SHARD_COLUMNS);
    let roles = part
        .strongest
        .iter()
        .map(|g| ("strongest", g))
        .chain(part.top.iter().map(|g| ("top", g)))
        .chain(part.front.iter().map(|g| ("front", g)));
    for (role, g) in roles {
        t.push(vec![
            role.into(),
            Value::Num(g.force_n),
            Value::Num(g.mass_g),
            Value::Int(g.index as i64),
            Value::Int(g.fiber as i64),
            Value::Int(g.notches as i64),
            Value::Int(g.disks as i64),
            Value::Num(g.diameter_mm),
            Value::Num(g.offset_angle_deg),
            Value::Num(g.length_mm),
            Value::Bool(g.refined),
        ]);
    }
    r.tables.push(t);
    r.note("a shard of a design search: join every shard with `smact merge` for the designs");
    Ok(r)
}

/// `smact merge` of optimize shards: the request (the same in every shard),
/// each shard's grid points, and the shards' search times, finished into
/// the study the unsharded search gives (`search_time_s` is the shards' sum).
pub fn merge_shards(
    request: &str,
    parts: Vec<smact::actuator::optimize::Partial>,
    search_time_s: f64,
) -> Result<Study> {
    let a: Args = serde_json::from_str(request)
        .map_err(|e| AppError::Failure(format!("shard_request is not an optimize request: {e}")))?;
    let prep = prepare(&a)?;
    let res = prep.opt.finish(prep.goal, &prep.opts, &parts);
    let res = match (res, prep.goal) {
        (Err(e), Goal::MinMass { .. }) => return Err(AppError::from(e)).context("--force-n"),
        (r, _) => r?,
    };
    let (mut r, fig) = finish_report(&a, &prep, &res, search_time_s)?;
    r.chart("optimize", fig);
    Ok(r)
}

/// A shard's grid points back from its table (`SHARD_COLUMNS`).
pub fn partial_of(
    rows: &[serde_json::Map<String, serde_json::Value>],
    evaluated: u64,
    feasible: u64,
) -> Result<smact::actuator::optimize::Partial> {
    use smact::actuator::optimize::GridPoint;
    let mut part = smact::actuator::optimize::Partial {
        evaluated,
        feasible,
        ..Default::default()
    };
    for row in rows {
        let num = |k: &str| {
            row.get(k)
                .and_then(serde_json::Value::as_f64)
                .ok_or_else(|| {
                    AppError::Failure(format!("shard_grid_points: a row has no number `{k}`"))
                })
        };
        let int = |k: &str| {
            row.get(k)
                .and_then(serde_json::Value::as_u64)
                .ok_or_else(|| {
                    AppError::Failure(format!("shard_grid_points: a row has no count `{k}`"))
                })
        };
        let g = GridPoint {
            force_n: num("force_n")?,
            mass_g: num("mass_g")?,
            index: int("grid_index")?,
            fiber: int("fiber")? as usize,
            notches: int("notches")? as u32,
            disks: int("disks")? as u32,
            diameter_mm: num("diameter_mm")?,
            offset_angle_deg: num("offset_angle_deg")?,
            length_mm: num("length_mm")?,
            refined: row
                .get("refined")
                .and_then(serde_json::Value::as_bool)
                .unwrap_or(false),
        };
        match row.get("role").and_then(serde_json::Value::as_str) {
            Some("strongest") => part.strongest = Some(g),
            Some("top") => part.top.push(g),
            Some("front") => part.front.push(g),
            other => bail!("shard_grid_points: unknown role {other:?}"),
        }
    }
    Ok(part)
}

fn drive(a: &Args) -> Result<Drive> {
    if a.temperature_c.is_some() && a.drive != DriveArg::Temperature {
        bail!("--temperature-c needs --drive temperature");
    }
    rated_margin("--rated-margin-c", a.rated_margin_c)?;
    Ok(match a.drive {
        DriveArg::Austenite => Drive::AUSTENITE,
        DriveArg::Martensite => Drive::MARTENSITE,
        DriveArg::Rated => Drive::Rated {
            margin_c: a.rated_margin_c,
        },
        DriveArg::Temperature => match a.temperature_c {
            Some(t) => Drive::temperature("--temperature-c", t, Branch::Heating)?,
            None => bail!("--drive temperature needs --temperature-c"),
        },
    })
}

/// The report and figure of `smact optimize`.
pub fn report(a: &Args) -> Result<(Study, Figure)> {
    let prep = prepare(a)?;
    let total = prep.opt.grid_size();
    // A progress bar when the search is long (a few seconds in a release build).
    let bar = (!a.quiet && total > 20_000_000).then(|| {
        let b = indicatif::ProgressBar::new(total);
        b.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} geometries ({eta} left)")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        b
    });
    let progress = |n: u64| {
        if let Some(b) = &bar {
            b.inc(n);
        }
    };
    let t0 = Instant::now();
    let res = prep.opt.run_with_progress(prep.goal, &prep.opts, &progress);
    let elapsed = t0.elapsed().as_secs_f64();
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    // No feasible design is a failure of the request (exit 1), not a usage error.
    let res = match (res, prep.goal) {
        (Err(e), Goal::MinMass { .. }) => return Err(AppError::from(e)).context("--force-n"),
        (r, _) => r?,
    };
    finish_report(a, &prep, &res, elapsed)
}

/// Checks the request and compiles the problem.
fn prepare(a: &Args) -> Result<Prepared> {
    let base = a.actuator.spec()?;
    let envelope = Envelope {
        diameter_mm: positive("--envelope-diameter-mm", a.envelope_diameter_mm)?,
        length_mm: positive("--envelope-length-mm", a.envelope_length_mm)?,
    };
    let stroke = positive("--stroke-mm", a.stroke_mm)?;
    let drive = drive(a)?;
    let goal = match (a.goal, a.force_n) {
        (GoalArg::MinMass, Some(f)) => Goal::MinMass {
            force_n: positive("--force-n", f)?,
        },
        (GoalArg::MinMass, None) => bail!("--goal min-mass needs the required force --force-n"),
        (_, Some(_)) => bail!("--force-n is the requirement of --goal min-mass"),
        (GoalArg::MaxForce, None) => Goal::MaxForce,
        (GoalArg::Pareto, None) => Goal::Pareto,
    };
    for &d in &a.fiber_diameter_mm {
        positive("--fiber-diameter-mm", d)?;
    }
    if a.beta_points != 36 && a.beta != BetaArg::Free {
        bail!("--beta-points applies to --beta free only");
    }
    super::common::count("--top", a.top, 1, 100_000)?;
    let mut p = OptimizeProblem::new(base.clone(), envelope, stroke, drive);
    p.strain_model = a.actuator.strain.into();
    if !a.fiber_diameter_mm.is_empty() {
        p.fiber_diameters_mm = a.fiber_diameter_mm.clone();
    }
    p.limits = Limits {
        max_fiber_strain: a
            .max_strain
            .map(|e| positive("--max-strain", within("--max-strain", e, 0.0, 1.0)?))
            .transpose()?,
        max_stress_mpa: if a.no_stress_limit {
            None
        } else {
            Some(positive("--max-stress-mpa", a.max_stress_mpa)?)
        },
        min_notch_pitch_mm: match a.min_notch_pitch_mm {
            Some(0.0) => None,
            Some(v) => Some(positive("--min-notch-pitch-mm", v)?),
            None => Some(5.0 * p.fiber_diameters_mm.iter().copied().fold(0.0, f64::max)),
        },
    };
    let cycle_limits = a.cycles.limits(&base)?;
    if let Some(cl) = &cycle_limits {
        p.limits = cl.search_limits(p.limits);
    }
    p.grid = SearchGrid {
        notches: (a.notches_min, a.notches_max),
        disks: (a.disks_min, a.disks_max),
        diameter_points: a.diameter_points,
        length_points: a.length_points,
        offset_angle: match a.beta {
            BetaArg::Free => OffsetAngleGrid::Free {
                points: a.beta_points,
            },
            BetaArg::NotchMultiples => OffsetAngleGrid::NotchMultiples,
        },
    };
    // Library field names -> the flags that set them.
    let flag_of = |msg: String| -> String {
        [
            ("envelope_diameter_mm", "--envelope-diameter-mm"),
            ("envelope_length_mm", "--envelope-length-mm"),
            ("stroke_mm", "--stroke-mm"),
            ("fiber_diameters_mm", "--fiber-diameter-mm"),
            ("notches_min", "--notches-min"),
            ("notches_max", "--notches-max"),
            ("disks_min", "--disks-min"),
            ("disks_max", "--disks-max"),
            ("diameter_points", "--diameter-points"),
            ("length_points", "--length-points"),
            ("offset_angle_points", "--beta-points"),
            ("max_fiber_strain", "--max-strain"),
            ("max_stress_mpa", "--max-stress-mpa"),
            ("min_notch_pitch_mm", "--min-notch-pitch-mm"),
        ]
        .iter()
        .find(|(field, _)| msg.starts_with(field))
        .map_or(msg.clone(), |(field, flag)| {
            format!("{flag} ({field}): {msg}")
        })
    };
    let opt = Optimizer::new(&p).map_err(|e| AppError::Usage(flag_of(e.to_string())))?;
    let opts = RunOptions {
        top: a.top,
        refine: !a.no_refine,
        parallel: !a.serial,
    };
    let tolerances = a
        .tolerances
        .as_deref()
        .map(|path| super::tolerance::ToleranceFile::read(path, a.monte_carlo))
        .transpose()?;
    Ok(Prepared {
        base,
        envelope,
        stroke,
        drive,
        goal,
        p,
        cycle_limits,
        opt,
        opts,
        tolerances,
    })
}

/// The study of a finished search.
fn finish_report(
    a: &Args,
    prep: &Prepared,
    res: &OptimizeResult,
    elapsed: f64,
) -> Result<(Study, Figure)> {
    let Prepared {
        base,
        envelope,
        stroke,
        drive,
        goal,
        p,
        cycle_limits,
        opt,
        opts,
        tolerances,
    } = prep;
    let (envelope, stroke, goal) = (*envelope, *stroke, *goal);
    let goal_name = prep.goal_name();
    let mut r = Study::new(prep.title());
    r.kv("goal", goal_name)
        .kv("envelope_diameter_mm", envelope.diameter_mm)
        .kv("envelope_length_mm", envelope.length_mm)
        .kv("stroke_mm", stroke)
        .kv("drive", drive.label());
    if let Goal::MinMass { force_n } = goal {
        r.kv("required_force_n", force_n);
    }
    r.kv("fiber_diameters_mm", p.fiber_diameters_mm.clone())
        .kv("geometries_evaluated", res.evaluated as usize)
        .kv("geometries_feasible", res.feasible as usize)
        .kv("search_time_s", elapsed)
        .kv("strongest_force_n", res.strongest.force_n);
    let table_name = if goal == Goal::Pareto {
        "pareto_front"
    } else {
        "designs"
    };
    r.tables
        .push(design_table(table_name, p, goal, &res.designs));
    if goal == Goal::Pareto {
        r.note("the Pareto front is the grid's (not refined), in increasing mass and force");
    } else if opts.refine {
        r.note("D, La and beta refined by golden-section search within one grid step");
    }
    r.note("disk mass scales with the disk area from the base design's disk; fiber interference enters only as the minimum notch pitch");
    if p.limits.max_stress_mpa.is_none() {
        r.note(
            "no stress limit: the optimum runs straight, highly stressed fibers; NiTi recovers about 180 MPa \
             over many cycles (thesis Chapter 2), so set --max-stress-mpa for a design meant to last",
        );
    }
    // An optimum on a bound of the integer search says the bound, not the
    // physics, chose it (the envelope bounds D and La by design, so those
    // are constraints, not search bounds).
    if goal != Goal::Pareto
        && let Some(best) = res.designs.first()
    {
        let q = &best.params;
        crate::warn::on_bound(
            &mut r,
            "notches",
            q.notches as f64,
            (a.notches_min as f64, a.notches_max as f64),
            0.5,
            ("--notches-min", "--notches-max"),
        );
        crate::warn::on_bound(
            &mut r,
            "disks",
            q.disks as f64,
            (a.disks_min as f64, a.disks_max as f64),
            0.5,
            ("--disks-min", "--disks-max"),
        );
        // The length is searched over the envelope's room within the
        // actuator range: an optimum at the range's end is the model's edge,
        // not a search bound the user can widen.
        let lr = smact::fiber::range::lookup(smact::actuator::SPEC_RANGES, "length_mm");
        // On it within the refinement's resolution (1e-9 of a grid step).
        let tol = 1e-7 * p.envelope.length_mm.min(lr.hi);
        for (end, side) in [(lr.lo, "smallest"), (lr.hi, "largest")] {
            if (q.length_mm - end).abs() <= tol {
                r.warn(
                    "on-search-bound",
                    format!(
                        "the optimum's length_mm = {} is the {side} actuator length smact \
                         models ({} mm): the goal would go beyond it, so this design is at the \
                         edge of the model, not an optimum within it",
                        crate::format::number(q.length_mm),
                        crate::format::number(end)
                    ),
                );
            }
        }
        let ds = &p.fiber_diameters_mm;
        if ds.len() > 1 {
            let (lo, hi) = ds
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &d| {
                    (l.min(d), h.max(d))
                });
            crate::warn::on_bound(
                &mut r,
                "fiber diameter (mm)",
                best.fiber_diameter_mm,
                (lo, hi),
                1e-9,
                ("--fiber-diameter-mm", "--fiber-diameter-mm"),
            );
        }
    }
    if let Some(file) = tolerances {
        tolerance_table(&mut r, file, prep, goal, &res.designs)?;
    }
    if let Some(cl) = &cycle_limits {
        super::common::CyclesArg::report(cl, &mut r);
    }
    crate::warn::life_and_stress(&mut r, "optimum", base.fiber_material()?.fatigue.as_ref());
    if let Drive::Temperature { celsius, .. } = *drive {
        crate::warn::temperature(&mut r, "--temperature-c, fiber temperature", celsius);
    }
    let fig = figure(opt, p, goal, res)?;
    Ok((r, fig))
}

/// `--tolerances`: each listed design's force at the stroke under the
/// file's distributions ([`super::tolerance`]), evaluated as the search
/// evaluates a design (the same model, strain model and drive), and for
/// `--goal min-mass` the probability that it still pulls the required force.
fn tolerance_table(
    r: &mut Study,
    file: &super::tolerance::ToleranceFile,
    prep: &Prepared,
    goal: Goal,
    ds: &[OptimizedDesign],
) -> Result<()> {
    use super::tolerance::ToleranceFile;
    let p = &prep.p;
    let required = match goal {
        Goal::MinMass { force_n } => Some(force_n),
        _ => None,
    };
    let mut t = Table::new(
        "tolerance_analysis",
        &ToleranceFile::columns(&["rank", "force_n"], required.is_some()),
    );
    let mut all = Vec::new();
    for (k, d) in ds.iter().enumerate() {
        let spec = prep.opt.spec_of(d);
        let f = file.forces(&spec, |spec_i| {
            let m = ActuatorModel::new(spec_i)
                .map_err(|e| e.to_string())?
                .with_strain_model(p.strain_model);
            let phase = m.phase(&p.drive).map_err(|e| e.to_string())?;
            Ok(m.force_at(p.stroke_mm, &phase))
        })?;
        t.push(f.row(
            vec![((k + 1) as i64).into(), Value::Num(d.force_n)],
            required,
        ));
        all.push(f);
    }
    r.tables.push(t);
    super::tolerance::warn_failed_runs(r, &all);
    Ok(())
}

fn design_table(name: &str, p: &OptimizeProblem, goal: Goal, ds: &[OptimizedDesign]) -> Table {
    let stress = p.limits.max_stress_mpa.is_some();
    let force = matches!(goal, Goal::MinMass { .. });
    let mut cols = vec![
        "rank",
        "fiber_diameter_mm",
        "notches",
        "disks",
        "disk_diameter_mm",
        "offset_angle_deg",
        "length_mm",
        "force_n",
        "fiber_strain",
        "stress_mpa",
        "rm",
        "gain",
        "mass_g",
        "fiber_mass_g",
        "disk_mass_g",
        "overall_length_mm",
        "outer_diameter_mm",
        "strain_margin",
    ];
    if stress {
        cols.push("stress_margin");
    }
    if force {
        cols.push("force_margin");
    }
    cols.extend(["length_margin_mm", "diameter_margin_mm", "refined"]);
    let mut t = Table::new(name, &cols);
    for (k, d) in ds.iter().enumerate() {
        let q = &d.params;
        let mut row: Vec<Value> = vec![
            (k + 1).into(),
            d.fiber_diameter_mm.into(),
            q.notches.into(),
            q.disks.into(),
            q.disk_diameter_mm.into(),
            q.offset_angle_deg.into(),
            q.length_mm.into(),
            d.force_n.into(),
            d.fiber_strain.into(),
            d.stress_mpa.into(),
            d.rm.into(),
            d.gain.into(),
            d.mass_g.into(),
            d.fiber_mass_g.into(),
            d.disk_mass_g.into(),
            d.overall_length_mm.into(),
            d.outer_diameter_mm.into(),
            d.strain_margin.into(),
        ];
        if let (true, Some(m)) = (stress, d.stress_margin) {
            row.push(m.into());
        }
        if let (true, Some(m)) = (force, d.force_margin) {
            row.push(m.into());
        }
        row.extend([
            d.length_margin_mm.into(),
            d.diameter_margin_mm.into(),
            d.refined.into(),
        ]);
        t.push(row);
    }
    t
}

/// The Pareto front (force against mass), or the best designs' force-stroke curves.
fn figure(
    opt: &Optimizer,
    p: &OptimizeProblem,
    goal: Goal,
    res: &OptimizeResult,
) -> Result<Figure> {
    if goal == Goal::Pareto {
        let pts: Vec<(f64, f64)> = res.designs.iter().map(|d| (d.mass_g, d.force_n)).collect();
        let panel = Panel::new(
            format!("Pareto front at {} mm ({})", p.stroke_mm, p.drive.label()),
            "mass_g",
            "force_n",
        )
        .with(Series::line("non-dominated designs", pts.clone()))
        .with(Series::points("front", pts));
        return Ok(Figure::single(panel));
    }
    let mut panel = Panel::new(
        format!("Force-stroke of the best designs ({})", p.drive.label()),
        "stroke_mm",
        "force_n",
    );
    let mut marks = Vec::new();
    for (k, d) in res.designs.iter().take(5).enumerate() {
        let spec = opt.spec_of(d);
        let m = ActuatorModel::new(&spec)
            .with_context(|| format!("design {}", k + 1))?
            .with_strain_model(p.strain_model);
        let phase = m.phase(&p.drive)?;
        let curve: Vec<(f64, f64)> = m
            .curve(&phase, 2.0 * p.stroke_mm, 80)
            .iter()
            .map(|q| (q.stroke_mm, q.force_n))
            .collect();
        panel = panel.with(Series::line(
            format!(
                "{}: Nn={} Ns={} D={:.2} beta={:.1} La={:.2}",
                k + 1,
                d.params.notches,
                d.params.disks,
                d.params.disk_diameter_mm,
                d.params.offset_angle_deg,
                d.params.length_mm
            ),
            curve,
        ));
        marks.push((p.stroke_mm, d.force_n));
    }
    Ok(Figure::single(
        panel.with(Series::points("at the stroke", marks)),
    ))
}
