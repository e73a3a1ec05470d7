//! `smact design`: size a woven tension actuator for a force and a stroke
//! (thesis Section 4.3, Eq. 4.10): solve for one of notches, disks, length,
//! disk diameter or offset angle with the others held, or sweep one design
//! variable (Fig. 4.4, 4.5) and optionally solve another at each value.

#[allow(unused_imports)]
use crate::prelude::*;
use smact::actuator::ActuatorError;
use smact::actuator::design::{Candidate, Constraints, DesignProblem, DesignVariable, Requirement};
use smact_plot::{Figure, Panel, Series};

use super::actuator::{ActuatorSource, DriveArgs};
use super::common::{finite, linspace, points, positive, within};
use crate::output::OutputArgs;
use crate::study::{Study, Table, Value};

/// Arguments of `smact design`.
#[derive(Debug, Clone, clap::Args)]
#[command(allow_negative_numbers = true)]
pub struct Args {
    /// The base design (its other variables are held).
    #[command(flatten)]
    pub actuator: ActuatorSource,
    /// Required pulling force at the stroke, N.
    #[arg(long = "force-n")]
    pub force_n: Option<f64>,
    /// Stroke at which the force is required, mm.
    #[arg(long = "stroke-mm")]
    pub stroke_mm: f64,
    /// Variable to solve for: notches, disks, length_mm, disk_diameter_mm, offset_angle_deg
    /// (short: nn, ns, la, d, beta).
    #[arg(long)]
    pub solve: Option<String>,
    /// Search range of the solved variable, in its unit (mm, deg or a count). Default:
    /// integers up to 400; length and diameter a factor of 100 either side of the base
    /// design, cut at the envelope; offset angle 0.1 to 359.9 deg.
    #[arg(long, num_args = 2, value_names = ["LO", "HI"])]
    pub range: Option<Vec<f64>>,
    /// Sweep this variable (same names as --solve) from --from to --to.
    #[arg(long)]
    pub sweep: Option<String>,
    /// Start of the sweep, in the swept variable's unit (mm, deg or a count).
    #[arg(long)]
    pub from: Option<f64>,
    /// End of the sweep, in the swept variable's unit.
    #[arg(long)]
    pub to: Option<f64>,
    /// Points of the sweep (integers are swept one by one).
    #[arg(long, default_value_t = 60)]
    pub points: usize,
    /// A design map: the force over a grid of two design variables (same names
    /// as --solve), e.g. `--map nn ns`; with --force-n, where the requirement is met.
    #[arg(long, num_args = 2, value_names = ["X", "Y"], conflicts_with_all = ["solve", "sweep"])]
    pub map: Option<Vec<String>>,
    /// Range of the map's first variable, in its unit (default: a third to three
    /// times the base design's value; integers from their least; angles 10 to 350 deg).
    #[arg(long = "map-x", num_args = 2, value_names = ["LO", "HI"])]
    pub map_x: Option<Vec<f64>>,
    /// Range of the map's second variable, in its unit (default as --map-x).
    #[arg(long = "map-y", num_args = 2, value_names = ["LO", "HI"])]
    pub map_y: Option<Vec<f64>>,
    /// Grid points per map axis, 2 to 400 (integers are taken one by one, at most 400).
    #[arg(long = "map-points", default_value_t = 41)]
    pub map_points: usize,
    /// Thermal state in which the force is required (default: Austenite, Rm = 0).
    #[command(flatten)]
    pub drive: DriveArgs,
    /// Largest fiber strain at the stroke, dimensionless, 0 to 1 (default: the actuator's max_fiber_strain).
    #[arg(long = "max-strain")]
    pub max_strain: Option<f64>,
    /// Largest fiber stress at the stroke, MPa.
    #[arg(long = "max-stress-mpa")]
    pub max_stress_mpa: Option<f64>,
    /// Envelope diameter, mm (the disk diameter plus a fiber must fit).
    #[arg(long = "envelope-diameter-mm")]
    pub envelope_diameter_mm: Option<f64>,
    /// Envelope length, mm (La + stroke + disk thickness must fit).
    #[arg(long = "envelope-length-mm")]
    pub envelope_length_mm: Option<f64>,
    /// Life required (sets strain and stress limits from the fatigue table).
    #[command(flatten)]
    pub cycles: super::common::CyclesArg,
    /// Rows of feasible integers to list.
    #[arg(long, default_value_t = 10)]
    pub list: usize,
    /// Tolerance analysis of each solution of --solve: a TOML file with a
    /// [monte_carlo] table (runs, seed, [[monte_carlo.vary]]) whose keys are
    /// fields of the actuator description (`fiber_diameter_mm`,
    /// `material.as_c`, ...; a scenario's `actuator.spec.` prefix is
    /// accepted): the probability that the design still pulls --force-n at
    /// --stroke-mm.
    #[arg(long, value_name = "FILE", requires = "solve")]
    pub tolerances: Option<std::path::PathBuf>,
    /// Runs of the tolerance analysis (overrides monte_carlo.runs of --tolerances).
    #[arg(long, value_name = "N", requires = "tolerances", value_parser = clap::value_parser!(u64).range(1..=smact::sim::monte_carlo::MAX_MC_RUNS))]
    pub monte_carlo: Option<u64>,
    /// Output format and files.
    #[command(flatten)]
    pub out: OutputArgs,
}

const CANDIDATE_COLUMNS: [&str; 17] = [
    "notches",
    "fibers",
    "disks",
    "length_mm",
    "disk_diameter_mm",
    "offset_angle_deg",
    "force_n",
    "margin",
    "fiber_strain",
    "stress_mpa",
    "rm",
    "fiber_temperature_c",
    "gain",
    "overall_length_mm",
    "strain_ok",
    "stress_ok",
    "envelope_ok",
];

fn candidate_row(c: &Candidate) -> Vec<Value> {
    let p = &c.params;
    vec![
        p.notches.into(),
        p.geometry().fibers().into(),
        p.disks.into(),
        p.length_mm.into(),
        p.disk_diameter_mm.into(),
        p.offset_angle_deg.into(),
        c.force_n.into(),
        c.margin.into(),
        c.fiber_strain.into(),
        c.stress_mpa.into(),
        c.rm.into(),
        c.temperature_c.into(),
        c.gain.into(),
        c.overall_length_mm.into(),
        c.strain_ok.into(),
        c.stress_ok.into(),
        c.envelope_ok.into(),
    ]
}

fn variable(flag: &str, name: &str) -> Result<DesignVariable> {
    DesignVariable::parse(name).map_err(|e| crate::usage!("{flag} {name}: {e}"))
}

/// Runs `smact design`.
pub fn study(a: &Args) -> Result<Study> {
    let (mut r, fig) = report(a)?;
    if let Some(f) = fig {
        r.chart("design-sweep", f);
    }
    Ok(r)
}

/// The report (and figure of a sweep) of `smact design`.
pub fn report(a: &Args) -> Result<(Study, Option<Figure>)> {
    let spec = a.actuator.spec()?;
    let stroke = positive("--stroke-mm", a.stroke_mm)?;
    let drive = a.drive.single()?;
    let opt_pos = |flag: &str, v: Option<f64>| v.map(|x| positive(flag, x)).transpose();
    let mut constraints = Constraints {
        max_fiber_strain: a
            .max_strain
            .map(|e| positive("--max-strain", within("--max-strain", e, 0.0, 1.0)?))
            .transpose()?,
        max_stress_mpa: opt_pos("--max-stress-mpa", a.max_stress_mpa)?,
        envelope_diameter_mm: opt_pos("--envelope-diameter-mm", a.envelope_diameter_mm)?,
        envelope_length_mm: opt_pos("--envelope-length-mm", a.envelope_length_mm)?,
    };
    let cycle_limits = a.cycles.limits(&spec)?;
    if let Some(cl) = &cycle_limits {
        constraints = cl.constraints(constraints);
    }
    let fatigue = spec.fiber_material()?.fatigue;
    let (mut r, fig) = design_study(a, &spec, drive, constraints, stroke)?;
    if let Some(cl) = &cycle_limits {
        super::common::CyclesArg::report(cl, &mut r);
    }
    crate::warn::life_and_stress(&mut r, "design", fatigue.as_ref());
    crate::warn::table_temperatures(&mut r, "design");
    Ok((r, fig))
}

fn design_study(
    a: &Args,
    spec: &smact::actuator::ActuatorSpec,
    drive: smact::actuator::Drive,
    constraints: Constraints,
    stroke: f64,
) -> Result<(Study, Option<Figure>)> {
    let solve = a
        .solve
        .as_deref()
        .map(|s| variable("--solve", s))
        .transpose()?;
    let sweep = a
        .sweep
        .as_deref()
        .map(|s| variable("--sweep", s))
        .transpose()?;
    if let Some(vars) = &a.map {
        return design_map(a, spec, drive, constraints, stroke, vars);
    }
    if solve.is_none() && sweep.is_none() {
        bail!(
            "give --solve VARIABLE (with --force-n), --sweep VARIABLE --from A --to B, both, \
             or --map X Y"
        );
    }
    let force = match (a.force_n, solve) {
        (Some(f), _) => positive("--force-n", f)?,
        (None, Some(_)) => bail!("--solve needs the required force --force-n"),
        // A sweep without a solve reports forces; the requirement's force is unused.
        (None, None) => 1.0,
    };
    let range = match &a.range {
        Some(r) => {
            if !(r[0].is_finite() && r[1].is_finite() && r[0] < r[1]) {
                bail!(
                    "--range {} {}: needs two finite numbers, the first below the second",
                    r[0],
                    r[1]
                );
            }
            Some((r[0], r[1]))
        }
        None => None,
    };
    let req = Requirement {
        force_n: force,
        stroke_mm: stroke,
        drive,
    };
    let p = DesignProblem::new(spec, a.actuator.strain.into(), req, constraints)?;
    let mut r = Study::new(format!("Design from {}", spec.name));
    r.kv("stroke_mm", stroke).kv("drive", drive.label());
    if a.force_n.is_some() {
        r.kv("required_force_n", force);
    }
    match (sweep, solve) {
        (None, Some(var)) => {
            let s = match p.solve(var, range) {
                Ok(s) => s,
                // Infeasible: a failure (exit 1), not a usage error.
                Err(e @ ActuatorError::NoSolution { .. }) => {
                    return Err(crate::error::AppError::Failure(e.to_string()));
                }
                Err(e) => {
                    return Err(crate::error::AppError::from(e)).with_context(|| match range {
                        Some((lo, hi)) => format!(
                            "--solve {} --range {} {}",
                            var.key(),
                            crate::format::quote(lo),
                            crate::format::quote(hi)
                        ),
                        None => format!("--solve {}", var.key()),
                    });
                }
            };
            r.kv("solved", var.key())
                .kv("range_lo", s.range.0)
                .kv("range_hi", s.range.1);
            r.kv("solutions", s.candidates.len())
                .kv("feasible", s.feasible().count());
            if let Some(nn) = s.eq_4_10_notches {
                r.kv("notches_eq_4_10", nn);
            }
            r.kv("best_force_in_range_n", s.best.force_n)
                .kv(&format!("best_{}", var.key()), s.best.value);
            let mut t = Table::new("solutions", &CANDIDATE_COLUMNS);
            let shown = if var.is_integer() {
                a.list.max(1)
            } else {
                usize::MAX
            };
            for c in s.candidates.iter().take(shown) {
                t.push(candidate_row(c));
            }
            if var.is_integer() && s.candidates.len() > shown {
                r.note(format!(
                    "{} more integers reach the force (use --list)",
                    s.candidates.len() - shown
                ));
            }
            r.tables.push(t);
            if let Some(path) = &a.tolerances {
                let file = super::tolerance::ToleranceFile::read(path, a.monte_carlo)?;
                let strain = a.actuator.strain.into();
                let problem = |spec_i: &smact::actuator::ActuatorSpec| {
                    DesignProblem::new(spec_i, strain, req, constraints)
                };
                tolerance_table(
                    &mut r,
                    &file,
                    spec,
                    problem,
                    var,
                    &s.candidates,
                    req.force_n,
                )?;
            }
            if s.feasible().count() == 0 {
                r.note("no solution meets every constraint: see strain_ok, stress_ok, envelope_ok");
            }
            Ok((r, Some(solve_figure(&p, var, &s, force, stroke))))
        }
        (Some(var), solve) => {
            let (from, to) = match (a.from, a.to) {
                (Some(f), Some(t)) => (finite("--from", f)?, finite("--to", t)?),
                _ => bail!("--sweep needs --from and --to"),
            };
            let values: Vec<f64> = if var.is_integer() {
                let (lo, hi) = (from.min(to).ceil(), from.max(to).floor());
                if !(lo.is_finite() && hi.is_finite() && hi >= lo) {
                    bail!(
                        "--from {from} --to {to}: no integer {} in between",
                        var.key()
                    );
                }
                if hi - lo > 10_000.0 {
                    bail!("--from {from} --to {to}: more than 10000 integers");
                }
                (lo as i64..=hi as i64).map(|v| v as f64).collect()
            } else {
                linspace(from, to, points("--points", a.points)?).collect()
            };
            match solve {
                None => {
                    let pts = p
                        .sweep(var, &values)
                        .with_context(|| sweep_context(var, from, to))?;
                    let mut t = Table::new("sweep", &CANDIDATE_COLUMNS);
                    for c in &pts {
                        t.push(candidate_row(c));
                    }
                    r.kv("swept", var.key());
                    r.tables.push(t);
                    let series: Vec<(f64, f64)> =
                        pts.iter().map(|c| (c.value, c.force_n)).collect();
                    let panel = Panel::new(
                        format!(
                            "Force at {stroke} mm against {} ({})",
                            var.key(),
                            drive.label()
                        ),
                        var.key(),
                        "force_n",
                    )
                    .with(Series::line(spec.name.clone(), series));
                    Ok((r, Some(Figure::single(panel))))
                }
                Some(free) => {
                    let rel = p
                        .sweep_solve(var, &values, free, range)
                        .with_context(|| sweep_context(var, from, to))?;
                    let x_col = format!("swept_{}", var.key());
                    let mut cols = vec![x_col.as_str(), "root"];
                    cols.extend(CANDIDATE_COLUMNS);
                    let mut t = Table::new("relation", &cols);
                    let mut by_root: Vec<Vec<(f64, f64)>> = Vec::new();
                    for (x, cands) in &rel {
                        for (k, c) in cands.iter().enumerate() {
                            let mut row = vec![Value::from(*x), Value::from(k)];
                            row.extend(candidate_row(c));
                            t.push(row);
                            if !free.is_integer() {
                                if by_root.len() <= k {
                                    by_root.resize(k + 1, Vec::new());
                                }
                                by_root[k].push((*x, c.value));
                            }
                        }
                        if free.is_integer()
                            && let Some(c) = cands.first()
                        {
                            if by_root.is_empty() {
                                by_root.push(Vec::new());
                            }
                            by_root[0].push((*x, c.value));
                        }
                    }
                    r.kv("swept", var.key()).kv("solved", free.key());
                    r.tables.push(t);
                    r.note(format!(
                        "each row: a value of {} that gives {force} N at {stroke} mm for the swept {}; \
                         integers: every feasible one is listed, the plot shows the least",
                        free.key(),
                        var.key()
                    ));
                    let mut panel = Panel::new(
                        format!("{} giving {force} N at {stroke} mm", free.key()),
                        var.key(),
                        free.key(),
                    );
                    for (k, pts) in by_root.into_iter().enumerate() {
                        panel = panel.with(Series::points(format!("solution {}", k + 1), pts));
                    }
                    Ok((r, Some(Figure::single(panel))))
                }
            }
        }
        (None, None) => unreachable!("checked above"),
    }
}

/// The values of one map axis: integers one by one (at most 400), other
/// variables on `n` evenly spaced points.
fn map_axis(
    flag: &str,
    var: DesignVariable,
    range: Option<&Vec<f64>>,
    base: f64,
    n: usize,
) -> Result<Vec<f64>> {
    let least = match var {
        DesignVariable::Notches => 1.0,
        DesignVariable::Disks => 2.0,
        _ => 0.0,
    };
    let (lo, hi) = match range {
        Some(r) => {
            if !(r[0].is_finite() && r[1].is_finite() && r[0] < r[1]) {
                bail!(
                    "{flag} {} {}: needs two finite numbers, the first below the second",
                    r[0],
                    r[1]
                );
            }
            (r[0], r[1])
        }
        None => match var {
            DesignVariable::OffsetAngle => (10.0, 350.0),
            _ if var.is_integer() => (least, (3.0 * base).max(least + 1.0)),
            _ => (base / 3.0, base * 3.0),
        },
    };
    for v in [lo, hi] {
        smact::actuator::design::DesignParams::check(var, v)
            .map_err(AppError::from)
            .with_context(|| {
                format!(
                    "{flag} {} {}",
                    crate::format::quote(lo),
                    crate::format::quote(hi)
                )
            })?;
    }
    if var.is_integer() {
        let (a, b) = (lo.ceil(), hi.floor());
        if b < a {
            bail!("{flag} {lo} {hi}: no integer {} in between", var.key());
        }
        if b - a >= 400.0 {
            bail!("{flag} {lo} {hi}: more than 400 integers");
        }
        Ok((a as i64..=b as i64).map(|v| v as f64).collect())
    } else {
        Ok(linspace(lo, hi, n).collect())
    }
}

/// `smact design --map X Y`: force over a grid of two design variables.
fn design_map(
    a: &Args,
    spec: &smact::actuator::ActuatorSpec,
    drive: smact::actuator::Drive,
    constraints: Constraints,
    stroke: f64,
    vars: &[String],
) -> Result<(Study, Option<Figure>)> {
    let vx = variable("--map", &vars[0])?;
    let vy = variable("--map", &vars[1])?;
    if vx == vy {
        bail!(
            "--map {} {}: give two different variables",
            vars[0],
            vars[1]
        );
    }
    super::common::count("--map-points", a.map_points, 2, 400)?;
    let force = match a.force_n {
        Some(f) => Some(positive("--force-n", f)?),
        None => None,
    };
    let req = Requirement {
        force_n: force.unwrap_or(1.0),
        stroke_mm: stroke,
        drive,
    };
    let p = DesignProblem::new(spec, a.actuator.strain.into(), req, constraints)?;
    let base = smact::actuator::design::DesignParams::of(spec);
    let xs = map_axis("--map-x", vx, a.map_x.as_ref(), base.get(vx), a.map_points)?;
    let ys = map_axis("--map-y", vy, a.map_y.as_ref(), base.get(vy), a.map_points)?;
    let grid = p.map((vx, &xs), (vy, &ys))?;
    let mut r = Study::new(format!(
        "Design map of {}: force at {stroke} mm over {} and {}",
        spec.name,
        vx.key(),
        vy.key()
    ));
    r.kv("stroke_mm", stroke)
        .kv("drive", drive.label())
        .kv("map_x", vx.key())
        .kv("map_y", vy.key())
        .kv("grid_points", grid.len());
    let (kx, ky) = (vx.key(), vy.key());
    let mut cols = vec![kx, ky, "force_n"];
    if force.is_some() {
        cols.push("meets_force");
    }
    cols.extend([
        "fiber_strain",
        "stress_mpa",
        "rm",
        "strain_ok",
        "stress_ok",
        "envelope_ok",
    ]);
    let mut t = Table::new("map", &cols);
    for c in &grid {
        let cell = |v: DesignVariable| -> Value {
            if v.is_integer() {
                Value::Int(c.params.get(v) as i64)
            } else {
                c.params.get(v).into()
            }
        };
        let mut row: Vec<Value> = vec![cell(vx), cell(vy), c.force_n.into()];
        if let Some(f) = force {
            row.push((c.force_n >= f).into());
        }
        row.extend([
            c.fiber_strain.into(),
            c.stress_mpa.into(),
            c.rm.into(),
            c.strain_ok.into(),
            c.stress_ok.into(),
            c.envelope_ok.into(),
        ]);
        t.push(row);
    }
    let refined = p.map_best((vx, &xs), (vy, &ys), &grid);
    if let Some(best) = &refined {
        r.kv("best_feasible_force_n", best.force_n)
            .kv(&format!("best_{kx}"), best.params.get(vx))
            .kv(&format!("best_{ky}"), best.params.get(vy));
        crate::warn::on_bound(
            &mut r,
            kx,
            best.params.get(vx),
            (xs[0], xs[xs.len() - 1]),
            1e-9 * xs[xs.len() - 1].abs().max(1.0),
            ("--map-x", "--map-x"),
        );
        crate::warn::on_bound(
            &mut r,
            ky,
            best.params.get(vy),
            (ys[0], ys[ys.len() - 1]),
            1e-9 * ys[ys.len() - 1].abs().max(1.0),
            ("--map-y", "--map-y"),
        );
        r.note(
            "best_feasible_force_n: the strongest feasible grid point, refined by golden-section search of \
             the map's real variables within one grid step (to 1e-9 of the step)",
        );
    } else {
        r.note("no grid point meets every constraint (strain, stress, envelope)");
    }
    let feasible = |c: &&Candidate| c.feasible();
    if let Some(f) = force {
        let meets = grid
            .iter()
            .filter(feasible)
            .filter(|c| c.force_n >= f)
            .count();
        r.kv("required_force_n", f)
            .kv("points_meeting_the_force", meets);
    }
    r.tables.push(t);
    let best = refined.map(|c| {
        (
            "strongest feasible design",
            (c.params.get(vx), c.params.get(vy)),
        )
    });
    let fig = crate::charts::map_figure(
        &format!("Force at {stroke} mm ({})", drive.label()),
        (kx, &xs),
        (ky, &ys),
        &grid.iter().map(|c| c.force_n).collect::<Vec<_>>(),
        force,
        &best.into_iter().collect::<Vec<_>>(),
    );
    Ok((r, Some(fig)))
}

fn sweep_context(var: DesignVariable, from: f64, to: f64) -> String {
    let q = crate::format::quote;
    format!("--sweep {} --from {} --to {}", var.key(), q(from), q(to))
}

/// The force at the stroke across the solve's range, the required force,
/// and the solutions marked.
fn solve_figure(
    p: &DesignProblem,
    var: DesignVariable,
    s: &smact::actuator::design::DesignSolution,
    force: f64,
    stroke: f64,
) -> Figure {
    let (lo, hi) = s.range;
    let xs: Vec<f64> = if var.is_integer() {
        (lo.ceil() as i64..=hi.floor() as i64)
            .map(|v| v as f64)
            .collect()
    } else if var == DesignVariable::OffsetAngle {
        linspace(lo, hi, 200).collect()
    } else {
        linspace(lo.ln(), hi.ln(), 200).map(f64::exp).collect()
    };
    let curve: Vec<(f64, f64)> = xs.iter().map(|&v| (v, p.force_n(var, v))).collect();
    let marks: Vec<(f64, f64)> = s
        .candidates
        .iter()
        .take(50)
        .map(|c| (c.value, c.force_n))
        .collect();
    let panel = Panel::new(
        format!("Force at {stroke} mm against {}", var.key()),
        var.key(),
        "force_n",
    )
    .with(Series::line("force at the stroke", curve))
    .with(Series::dashed("required", vec![(lo, force), (hi, force)]))
    .with(Series::points("solutions", marks));
    Figure::single(panel)
}

/// The probability that each solution still meets the requirement under the
/// distributions of `--tolerances` ([`super::tolerance`]): each run redraws
/// the actuator description, rebuilds the design problem and evaluates the
/// solution's design exactly as the solver does; it meets the requirement if
/// its force at the stroke is at least the required force (to the solver's
/// relative 1e-12).
/// `problem` builds the design problem of a drawn description, the
/// requirement's force being `force_n`.
fn tolerance_table(
    r: &mut Study,
    file: &super::tolerance::ToleranceFile,
    spec: &smact::actuator::ActuatorSpec,
    problem: impl Fn(
        &smact::actuator::ActuatorSpec,
    ) -> Result<DesignProblem, smact::actuator::ActuatorError>
    + Sync,
    var: DesignVariable,
    candidates: &[Candidate],
    force_n: f64,
) -> Result<()> {
    use super::tolerance::ToleranceFile;
    let mut t = Table::new(
        "tolerance_analysis",
        &ToleranceFile::columns(&[var.key()], true),
    );
    // One set of draws for every candidate (they depend on the description only).
    let draws = file.draws(spec)?;
    let mut all = Vec::new();
    for c in candidates {
        let f = draws.forces(|spec_i| {
            let p = problem(spec_i).map_err(|e| e.to_string())?;
            Ok(p.evaluate(var, c.value).force_n)
        })?;
        t.push(f.row(vec![Value::Num(c.value)], Some(force_n)));
        all.push(f);
    }
    r.tables.push(t);
    super::tolerance::warn_failed_runs(r, &all);
    Ok(())
}
