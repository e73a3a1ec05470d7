//! `smact bend`: the bending actuator (thesis Chapter 5). The pose of every
//! disk and the strain of every fiber for a bending axis psi and angle theta
//! (Eq. 5.1-5.9), sweeps over theta or psi, the reachable angle in every
//! direction within strain limits, the quasi-static equilibrium when some
//! fibers are heated (`--heat`, the torque-angle model of `smact_bend::statics`),
//! and 3D output: a self-contained HTML view, glTF, and a static picture (Fig. 5.5).

use std::path::{Path, PathBuf};

#[allow(unused_imports)]
use crate::prelude::*;
use smact::bend::{
    Actuator, Bend, BendAngle, BendConfig, BendError, BentActuator, Equilibrium, Limit, LimitBasis,
    Preset, StaticsModel, StrainLimits, reachable_directions, solve_equilibrium,
};
use smact_plot::{Figure, Panel, Series};
use smact_view::{
    PictureFormat, ViewOptions, build_scene, gltf_json, html_page, picture_with_options,
};

use super::common::{finite, material_flag, positive, within};
use crate::output::OutputArgs;
use crate::study::{Study, Table, Value};

/// How the angle given by `--angle-deg` is shared by the segments.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum AngleKind {
    /// The top disk's normal turns by theta (constant curvature).
    Total,
    /// Every segment bends by theta.
    PerSegment,
}

/// What a sweep varies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum SweepOver {
    /// The bend angle theta (psi fixed at --axis-deg).
    Angle,
    /// The bending axis psi (theta fixed at --angle-deg).
    Axis,
}

/// Which strains the reach limits apply to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Basis {
    /// Whole-fiber strain (the wire slides through its notches).
    Fiber,
    /// Every segment's strain (fibers fixed at every notch).
    Segment,
}

/// Arguments of `smact bend`.
#[derive(Debug, Clone, clap::Args)]
#[command(allow_negative_numbers = true)]
pub struct Args {
    /// Actuator description (TOML: [disks] and [weave]; see docs/MODEL-bend.md).
    #[arg(value_name = "CONFIG.toml", conflicts_with = "preset")]
    pub config: Option<PathBuf>,
    /// A thesis design instead of a file: one-pair, two-pair, three-pair.
    #[arg(long)]
    pub preset: Option<String>,
    /// Print the actuator's configuration as TOML and stop (start a custom design from a preset).
    #[arg(long)]
    pub print_config: bool,
    /// Bending-axis angle psi in the bottom disk's plane, deg from +X
    /// (counter-clockwise seen from the top); the actuator bends toward psi - 90 deg.
    #[arg(long = "axis-deg", default_value_t = 90.0)]
    pub axis_deg: f64,
    /// Bend angle theta, deg (positive: counter-clockwise about the axis).
    #[arg(long = "angle-deg")]
    pub angle_deg: Option<f64>,
    /// Whether theta is the total bend or each segment's.
    #[arg(long = "angle-kind", value_enum, default_value_t = AngleKind::Total)]
    pub angle_kind: AngleKind,
    /// Sweep theta or psi and tabulate every fiber's strain.
    #[arg(long, value_enum, conflicts_with = "reach")]
    pub sweep: Option<SweepOver>,
    /// Sweep start, deg (default 0).
    #[arg(long = "sweep-from-deg")]
    pub sweep_from_deg: Option<f64>,
    /// Sweep end, deg (default: --angle-deg for an angle sweep, 360 for an axis sweep).
    #[arg(long = "sweep-to-deg")]
    pub sweep_to_deg: Option<f64>,
    /// Sweep points, including both ends.
    #[arg(long = "sweep-steps", default_value_t = 31)]
    pub sweep_steps: usize,
    /// Reachable bend angle in every direction within the strain limits.
    #[arg(long)]
    pub reach: bool,
    /// Directions (psi values over a full turn) for --reach.
    #[arg(long, default_value_t = 36)]
    pub directions: usize,
    /// Largest contraction of an active fiber, dimensionless strain (recoverable strain, 0.04 = 4 %).
    #[arg(long = "max-contraction", default_value_t = 0.04)]
    pub max_contraction: f64,
    /// Largest stretch of an inactive fiber, dimensionless strain (0.04 = 4 %).
    #[arg(long = "max-stretch", default_value_t = 0.04)]
    pub max_stretch: f64,
    /// Life required, thermal cycles: the fibers' strain limits (--max-contraction,
    /// --max-stretch) become at most the fatigue table's strain for N cycles, and the
    /// pose reports its expected life. The material is --material or [fibers] material
    /// (it needs a [fatigue] table, e.g. flexinol-lt).
    #[command(flatten)]
    pub cycles: super::common::CyclesArg,
    /// Whether the limits apply to whole fibers or every segment.
    #[arg(long = "limit-basis", value_enum, default_value_t = Basis::Fiber)]
    pub limit_basis: Basis,
    /// Largest angle searched by --reach, deg (of --angle-kind; default 180 total).
    #[arg(long = "reach-cap-deg")]
    pub reach_cap_deg: Option<f64>,
    /// Write the pose as a self-contained 3D HTML view (opens from disk, no network).
    #[arg(long, value_name = "FILE.html")]
    pub view: Option<PathBuf>,
    /// Animation frames from straight to theta in the HTML view, 1 to 1000.
    #[arg(long, default_value_t = 31)]
    pub frames: usize,
    /// Write the pose as glTF 2.0 (for Blender or CAD).
    #[arg(long, value_name = "FILE.gltf")]
    pub gltf: Option<PathBuf>,
    /// Solve the quasi-static bend with these fibers heated: NAME=DEGC,... (e.g. A1=120,B2=25);
    /// other fibers stay at ambient (25 C). Reports psi, theta and every fiber's load.
    #[arg(long, value_name = "FIBER=C,...", conflicts_with_all = ["sweep", "reach", "angle_deg"])]
    pub heat: Option<String>,
    /// Backbone tube Young's modulus, MPa (--heat; default [backbone] or 5).
    #[arg(long = "tube-modulus-mpa")]
    pub tube_modulus_mpa: Option<f64>,
    /// Backbone tube outer diameter, mm (--heat; default [backbone] or 4).
    #[arg(long = "tube-od-mm")]
    pub tube_od_mm: Option<f64>,
    /// Backbone tube inner diameter, mm, 0 for a rod (--heat; default [backbone] or 2).
    #[arg(long = "tube-id-mm")]
    pub tube_id_mm: Option<f64>,
    /// Backbone bending stiffness EI given directly, N mm^2 (--heat; overrides the tube flags).
    #[arg(long = "tube-ei-n-mm2", conflicts_with_all = ["tube_modulus_mpa", "tube_od_mm", "tube_id_mm"])]
    pub tube_ei_n_mm2: Option<f64>,
    /// Fiber pre-strain on the straight actuator, dimensionless (--heat; default [fibers] or 0.02).
    #[arg(long)]
    pub prestrain: Option<f64>,
    /// Fiber diameter, mm; the material is redrawn to it (--heat; default [fibers] or 0.1).
    #[arg(long = "fiber-diameter-mm", visible_alias = "diameter-mm")]
    pub fiber_diameter_mm: Option<f64>,
    /// Fiber material for the statics: a preset (thesis-niti, thesis-niti-fitted, ...) or
    /// a material TOML file; replaces [fibers] material (--heat; default [fibers] material
    /// or thesis-niti), drawn to the fiber diameter.
    #[arg(long, value_name = "NAME|FILE")]
    pub material: Option<String>,
    /// Output format and files.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Most animation frames of the HTML view (each frame is a full pose in the page).
const MAX_FRAMES: usize = 1000;

fn load(args: &Args) -> Result<(Actuator, BendConfig, String)> {
    match (&args.config, &args.preset) {
        (Some(path), None) => {
            let text = crate::error::read_text(path)?;
            let in_file =
                |e: BendError| AppError::from(e).in_file(format!("config {}", path.display()));
            let cfg = BendConfig::from_toml_str(&text).map_err(in_file)?;
            let act = cfg.build().map_err(in_file)?;
            let name = path
                .file_stem()
                .map_or_else(|| "config".into(), |s| s.to_string_lossy().into_owned());
            Ok((act, cfg, name))
        }
        (None, Some(name)) => {
            let preset = Preset::from_name(name).context("--preset")?;
            Ok((preset.actuator(), preset.config(), format!("{name} preset")))
        }
        (None, None) => bail!(
            "give a CONFIG.toml or --preset (one of: {})",
            Preset::ALL.map(|p| p.name()).join(", ")
        ),
        (Some(_), Some(_)) => bail!("give either a CONFIG.toml or --preset, not both"),
    }
}

fn angle(kind: AngleKind, theta_deg: f64) -> BendAngle {
    match kind {
        AngleKind::Total => BendAngle::Total(theta_deg.to_radians()),
        AngleKind::PerSegment => BendAngle::PerSegment(theta_deg.to_radians()),
    }
}

fn kind_name(kind: AngleKind) -> &'static str {
    match kind {
        AngleKind::Total => "total",
        AngleKind::PerSegment => "per segment",
    }
}

fn check_extension(flag: &str, path: &Path, ext: &str) -> Result<()> {
    let ok = path
        .extension()
        .is_some_and(|e| e.to_string_lossy().eq_ignore_ascii_case(ext));
    if !ok {
        bail!(
            "{flag} {}: the file name must end in .{ext}",
            path.display()
        );
    }
    Ok(())
}

/// Runs `smact bend`.
pub fn study(args: &Args) -> Result<Study> {
    let (act, cfg, name) = load(args)?;
    if args.print_config {
        let mut r = Study::new(format!("Configuration of {name}"));
        r.document = Some(match args.out.format {
            // The same configuration as JSON (keys as in the TOML file).
            crate::render::Format::Json => {
                let v: toml::Value = toml::from_str(&cfg.to_toml_string())?;
                serde_json::to_string_pretty(&v).unwrap_or_default() + "\n"
            }
            crate::render::Format::Csv => {
                bail!("--print-config prints TOML (or JSON with --format json), not CSV")
            }
            crate::render::Format::Table => cfg.to_toml_string(),
        });
        return Ok(r);
    }
    // In the flags' own unit (the library's check is in radians and named
    // `angle (theta)`): 1e6 degrees, some 2800 turns, is far beyond any
    // bend and within the library's 1e6 rad.
    within("--axis-deg", args.axis_deg, -1e6, 1e6)?;
    if let Some(t) = args.angle_deg {
        within("--angle-deg", t, -1e6, 1e6)?;
    }
    if let Some(p) = &args.view {
        check_extension("--view", p, "html")?;
        super::common::count("--frames", args.frames, 1, MAX_FRAMES)?;
    }
    if let Some(p) = &args.gltf {
        check_extension("--gltf", p, "gltf")?;
    }
    if args.heat.is_none() {
        for (flag, given) in [
            ("--tube-modulus-mpa", args.tube_modulus_mpa.is_some()),
            ("--tube-od-mm", args.tube_od_mm.is_some()),
            ("--tube-id-mm", args.tube_id_mm.is_some()),
            ("--tube-ei-n-mm2", args.tube_ei_n_mm2.is_some()),
            ("--prestrain", args.prestrain.is_some()),
            ("--fiber-diameter-mm", args.fiber_diameter_mm.is_some()),
            // --material also sets the fatigue table of --cycles.
            (
                "--material",
                args.material.is_some() && args.cycles.cycles.is_none(),
            ),
        ] {
            if given {
                bail!(
                    "{flag} applies to the statics (and --material to --cycles): give --heat FIBER=DEGC,... too"
                );
            }
        }
    }
    let statics = match &args.heat {
        Some(spec) => Some(solve_statics(args, &act, &cfg, spec)?),
        None => None,
    };
    let needs_pose =
        args.view.is_some() || args.gltf.is_some() || (!args.reach && args.sweep.is_none());
    let pose_bend = match args.angle_deg {
        _ if statics.is_some() => statics.as_ref().map(|(eq, _)| eq.bend),
        Some(t) => Some(Bend::new(
            args.axis_deg.to_radians(),
            angle(args.angle_kind, t),
        )?),
        None if needs_pose || args.sweep == Some(SweepOver::Axis) => {
            bail!("--angle-deg is required (the bend angle theta, deg)")
        }
        None => None,
    };
    if let Some(b) = &pose_bend {
        // Checks the per-segment limit once, with its message.
        act.bend(b).with_context(|| {
            format!(
                "--angle-deg {} ({}, {} segments)",
                args.angle_deg.unwrap_or_default(),
                kind_name(args.angle_kind),
                act.segment_count()
            )
        })?;
    }

    let title_pose = |b: &Bend| {
        format!(
            "{name}: psi = {} deg, theta = {} deg ({})",
            crate::format::number(b.axis_rad.to_degrees()),
            crate::format::number(b.angle.value_rad().to_degrees()),
            kind_name(args.angle_kind)
        )
    };

    let (mut report, figure): (Study, Option<Figure>) = if let Some((eq, model)) = &statics {
        (statics_report(&act, eq, model, &name)?, None)
    } else if args.reach {
        reach(args, &cfg, &act, &name)?
    } else if let Some(over) = args.sweep {
        sweep(args, &act, &name, over)?
    } else {
        let b = pose_bend.expect("checked above");
        let bent = act.bend(&b)?;
        let mut r = pose_report(&act, &bent, &title_pose(&b));
        pose_warnings(&mut r, args, &cfg, &act, &bent)?;
        (r, None)
    };

    // 3D outputs of the pose, and its picture when there is no chart; the
    // statics view shows which fibers are heated, and how hot.
    let heated: Vec<(String, f64)> = match &args.heat {
        Some(spec) => heated_fibers(&act, spec)?
            .into_iter()
            .zip(act.weave().fibers())
            .filter_map(|(t, f)| t.map(|t| (f.name.clone(), t)))
            .collect(),
        None => Vec::new(),
    };
    for (fiber, t) in &heated {
        crate::warn::temperature(&mut report, &format!("--heat {fiber}"), *t);
    }
    let view_options = ViewOptions {
        title: name.clone(),
        frames: args.frames,
        heated,
        ..ViewOptions::default()
    };
    if let Some(b) = &pose_bend {
        let bent = act.bend(b)?;
        if let Some(path) = &args.view {
            let scene = build_scene(&act, b, &view_options)?;
            report.artifact(path, html_page(&scene), "3D view");
        }
        if let Some(path) = &args.gltf {
            report.artifact(path, gltf_json(&act, &bent, &name), "glTF model");
        }
        if figure.is_none()
            && let Some(path) = &args.out.plot
        {
            let format = PictureFormat::from_path(&path.to_string_lossy())
                .context("--plot: the file name must end in .svg or .png")?;
            let bytes = picture_with_options(&act, &bent, &view_options, format)?;
            report.artifact(path, bytes, "picture");
        }
    }
    if let Some(fig) = figure {
        report.chart("bend", fig);
    }
    Ok(report)
}

/// The fibers' material for life checks: `--material`, else `[fibers]
/// material`, else the statics default (thesis-niti).
fn fiber_material(args: &Args, cfg: &BendConfig) -> Result<smact::fiber::Material> {
    if let Some(name) = &args.material {
        return material_flag(name);
    }
    Ok(
        match cfg.fibers.as_ref().and_then(|f| f.material.as_ref()) {
            Some(m) => smact::bend::statics::resolve_material(m)?,
            None => smact::fiber::Material::thesis_niti(),
        },
    )
}

/// A fatigue table and the cycles asked of it.
type TableAndCycles = (smact::fiber::FatigueTable, f64);

/// The strain limits of the request: `--max-contraction` and `--max-stretch`,
/// each at most the fatigue table's strain for `--cycles` (with the table
/// and the cycles, for the life report).
fn strain_limits(args: &Args, cfg: &BendConfig) -> Result<(f64, f64, Option<TableAndCycles>)> {
    // Checked for every request (a pose's warnings and a reach's limits).
    for (flag, v) in [
        ("--max-contraction", args.max_contraction),
        ("--max-stretch", args.max_stretch),
    ] {
        if !(v.is_finite() && v > 0.0 && v <= 1.0) {
            return super::common::refused(
                flag,
                v,
                "must be a strain above 0 and at most 1 (e.g. 0.04 for 4 %)",
            );
        }
    }
    let (mut c, mut st) = (args.max_contraction, args.max_stretch);
    let Some(n) = args.cycles.get()? else {
        return Ok((c, st, None));
    };
    let m = fiber_material(args, cfg)?;
    let Some(table) = m.fatigue.clone() else {
        bail!(
            "--cycles {}: material '{}' has no fatigue table, so its life is unknown; give \
             --material with a [fatigue] table (the flexinol presets have Dynalloy's)",
            super::common::quote(n),
            m.name
        );
    };
    let lim = table
        .limits(n)
        .map_err(AppError::from)
        .with_context(|| format!("--cycles {}", super::common::quote(n)))?;
    c = c.min(lim.strain);
    st = st.min(lim.strain);
    Ok((c, st, Some((table, n))))
}

/// The top disk's centre, mm, in the summary.
fn tip_summary(r: &mut Study, act: &Actuator, bent: &BentActuator) {
    let top = bent.disk_centre(act.disks().len() - 1);
    r.kv("tip_x_mm", top.x)
        .kv("tip_y_mm", top.y)
        .kv("tip_z_mm", top.z);
}

/// Warnings of a pose: fibers asked to contract or stretch beyond the strain
/// limits (`--max-contraction`, `--max-stretch`), and a bend beyond the
/// reachable angle in its direction under those limits.
fn pose_warnings(
    r: &mut Study,
    args: &Args,
    cfg: &BendConfig,
    act: &Actuator,
    bent: &BentActuator,
) -> Result<()> {
    let (max_contraction, max_stretch, life) = strain_limits(args, cfg)?;
    if let Some((table, n)) = &life {
        let worst = (0..act.weave().fibers().len())
            .map(|f| bent.fiber_strain(f).abs())
            .fold(0.0, f64::max);
        let l = table.life_strain(worst);
        r.kv("cycles_required", *n)
            .kv(
                "max_fiber_strain_for_cycles",
                max_contraction.min(max_stretch),
            )
            .kv("expected_life_cycles", crate::warn::life_value(l));
    }
    let why_c = "--max-contraction (or --cycles): what a heated fiber recovers";
    let why_s = "--max-stretch (or --cycles): what a cold fiber may be stretched";
    for (f, fiber) in act.weave().fibers().iter().enumerate() {
        let e = bent.fiber_strain(f);
        let what = format!("fiber {}", fiber.name);
        if e < 0.0 {
            crate::warn::strain(
                r,
                &format!("{what} must contract"),
                -e,
                max_contraction,
                why_c,
            );
        } else {
            crate::warn::strain(r, &format!("{what} is stretched"), e, max_stretch, why_s);
        }
    }
    if !r.warnings.is_empty() {
        let limits = StrainLimits {
            max_contraction,
            max_stretch,
            basis: match args.limit_basis {
                Basis::Fiber => LimitBasis::WholeFiber,
                Basis::Segment => LimitBasis::EverySegment,
            },
        };
        let b = bent.bend();
        // A negative angle about psi is a positive one about psi + 180 deg.
        let axis = if bent.total_angle_rad() < 0.0 {
            b.axis_rad + std::f64::consts::PI
        } else {
            b.axis_rad
        };
        let cap = BendAngle::Total(std::f64::consts::PI);
        if let Ok(reach) = smact::bend::reachable_angle(act, axis, &limits, cap) {
            crate::warn::beyond_reach(
                r,
                "the bend",
                bent.total_angle_rad().to_degrees(),
                reach.max_total_rad.to_degrees(),
                &format!(
                    "limits {} % contraction, {} % stretch; see --reach",
                    crate::format::number(max_contraction * 100.0),
                    crate::format::number(max_stretch * 100.0)
                ),
            );
        }
    }
    Ok(())
}

/// Parse `--heat NAME=C,...` into one temperature per fiber (ambient default).
fn heat_temperatures(act: &Actuator, spec: &str, ambient_c: f64) -> Result<Vec<f64>> {
    Ok(heated_fibers(act, spec)?
        .into_iter()
        .map(|t| t.unwrap_or(ambient_c))
        .collect())
}

/// The fibers `--heat` names, with their temperatures (`None`: not named,
/// at ambient), in weave order.
fn heated_fibers(act: &Actuator, spec: &str) -> Result<Vec<Option<f64>>> {
    let weave = act.weave();
    let names = || {
        weave
            .fibers()
            .iter()
            .map(|f| f.name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut temps = vec![None; weave.fibers().len()];
    let mut seen = vec![false; temps.len()];
    for item in spec.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        let Some((name, value)) = item.split_once('=') else {
            bail!("--heat \"{item}\": expected FIBER=DEGC, e.g. A1=120");
        };
        let name = name.trim();
        let Some(f) = weave.fiber_index(name) else {
            bail!("--heat: no fiber named \"{name}\"; fibers: {}", names());
        };
        if seen[f] {
            bail!("--heat: fiber \"{name}\" is given twice");
        }
        seen[f] = true;
        let t: f64 = value.trim().parse().with_context(|| {
            format!(
                "--heat {name}=\"{}\": not a temperature in degC",
                value.trim()
            )
        })?;
        // The statics' own range (`solve_equilibrium`'s), under the flag.
        smact::bend::statics::FIBER_TEMPERATURE_RANGE_C.check(
            &format!("--heat {name}"),
            t,
            smact::fiber::FiberError::invalid,
        )?;
        temps[f] = Some(t);
    }
    if !seen.iter().any(|&s| s) {
        bail!(
            "--heat \"{spec}\" names no fiber; give FIBER=DEGC,... (fibers: {})",
            names()
        );
    }
    Ok(temps)
}

/// The statics model from the config's `[backbone]`/`[fibers]` with the
/// flags' overrides, and the equilibrium.
fn solve_statics(
    args: &Args,
    act: &Actuator,
    cfg: &BendConfig,
    spec: &str,
) -> Result<(Equilibrium, StaticsModel)> {
    let mut tube = cfg.backbone.clone().unwrap_or_default();
    if let Some(v) = args.tube_modulus_mpa {
        tube.youngs_modulus_mpa = positive("--tube-modulus-mpa", v)?;
    }
    if let Some(v) = args.tube_od_mm {
        tube.outer_diameter_mm = positive("--tube-od-mm", v)?;
    }
    if let Some(v) = args.tube_id_mm {
        tube.inner_diameter_mm = finite("--tube-id-mm", v)?;
    }
    if args.tube_modulus_mpa.is_some() || args.tube_od_mm.is_some() || args.tube_id_mm.is_some() {
        // The tube flags describe the tube: a config's EI no longer applies.
        tube.bending_stiffness_n_mm2 = None;
    }
    if let Some(v) = args.tube_ei_n_mm2 {
        tube.bending_stiffness_n_mm2 = Some(positive("--tube-ei-n-mm2", v)?);
    }
    let mut mount = cfg.fibers.clone().unwrap_or_default();
    if let Some(v) = args.prestrain {
        mount.prestrain = finite("--prestrain", v)?;
    }
    if let Some(v) = args.fiber_diameter_mm {
        mount.diameter_mm = positive("--fiber-diameter-mm", v)?;
    }
    let context = "statics (--tube-modulus-mpa/--tube-od-mm/--tube-id-mm/--tube-ei-n-mm2/--prestrain/--fiber-diameter-mm/--material or the [backbone]/[fibers] tables)";
    let model = match &args.material {
        Some(name) => StaticsModel::with_material(&tube, &mount, &material_flag(name)?),
        None => StaticsModel::new(&tube, &mount),
    }
    .context(context)?;
    let temps = heat_temperatures(act, spec, model.ambient_c())?;
    let eq = solve_equilibrium(act, &model, &temps).context("--heat")?;
    Ok((eq, model))
}

fn statics_report(
    act: &Actuator,
    eq: &Equilibrium,
    model: &StaticsModel,
    name: &str,
) -> Result<Study> {
    let mut r = Study::new(format!("{name}: quasi-static bend with heated fibers"));
    r.kv("psi_deg", eq.axis_rad().to_degrees());
    r.kv("theta_deg", eq.angle_rad().to_degrees());
    r.kv("angle_kind", "total");
    r.kv("bend_toward_deg", eq.bend_direction_rad().to_degrees());
    r.kv("capped", eq.capped);
    r.kv("tube_moment_n_mm", eq.tube_moment_n_mm);
    r.kv("bending_stiffness_n_mm2", model.bending_stiffness_n_mm2());
    r.kv("backbone_length_mm", act.length_mm());
    r.kv("prestrain", model.prestrain());
    r.kv("material", model.material().name.clone());
    r.kv("fiber_diameter_mm", model.material().diameter_mm);
    r.kv("fiber_area_mm2", model.fiber_area_mm2());
    let bent = act.bend(&eq.bend)?;
    tip_summary(&mut r, act, &bent);
    let mut fibers = Table::new(
        "fibers",
        &[
            "fiber",
            "temperature_c",
            "strain_change",
            "strain",
            "stress_mpa",
            "tension_n",
            "rm",
        ],
    );
    for (f, load) in eq.fibers.iter().enumerate() {
        fibers.push(vec![
            act.weave().fibers()[f].name.clone().into(),
            load.temperature_c.into(),
            load.strain_change.into(),
            load.strain.into(),
            load.stress_mpa.into(),
            load.tension_n.into(),
            load.rm.into(),
        ]);
    }
    r.tables.push(fibers);
    r.note("equilibrium of the tube's moment EI theta/L with the fibers' tensions (work-conjugate moment), psi at least potential energy; see docs/MODEL-bend.md, Statics");
    r.note("strain = prestrain + strain_change (kinematics); tension = max(stress, 0) * area, a slack fiber pulls nothing; rm = Martensite fraction");
    if eq.capped {
        r.note("capped: the fibers still out-pull the tube at 180 deg; theta is the search cap, not an equilibrium");
    }
    Ok(r)
}

fn pose_report(act: &Actuator, bent: &BentActuator, title: &str) -> Study {
    let mut r = Study::new(title);
    let b = bent.bend();
    r.kv("psi_deg", b.axis_rad.to_degrees());
    r.kv("theta_deg", b.angle.value_rad().to_degrees());
    r.kv(
        "angle_kind",
        match b.angle {
            BendAngle::Total(_) => "total",
            BendAngle::PerSegment(_) => "per segment",
        },
    );
    r.kv("total_angle_deg", bent.total_angle_rad().to_degrees());
    r.kv("disks", act.disks().len());
    r.kv("fibers", act.weave().fibers().len());
    r.kv("backbone_length_mm", act.length_mm());
    let dir = bent.bend_direction();
    // The direction comes from a unit vector computed to about 1e-15; 1e-6 deg
    // (2e-8 rad) is far above that noise and far below any meaningful angle.
    let toward = (-dir.z).atan2(dir.x).to_degrees().rem_euclid(360.0);
    r.kv_tol(
        "bend_toward_deg",
        if (toward - 360.0).abs() < 1e-6 {
            0.0
        } else {
            toward
        },
        1e-6,
    );
    tip_summary(&mut r, act, bent);

    let mut disks = Table::new(
        "disks",
        &[
            "disk",
            "height_mm",
            "x_mm",
            "y_mm",
            "z_mm",
            "normal_x",
            "normal_y",
            "normal_z",
            "turned_deg",
        ],
    );
    for (i, d) in act.disks().iter().enumerate() {
        let n = bent.disk_normal(i);
        let c = bent.disk_centre(i);
        disks.push(vec![
            i.into(),
            d.height_mm.into(),
            c.x.into(),
            c.y.into(),
            c.z.into(),
            n.x.into(),
            n.y.into(),
            n.z.into(),
            bent.disk_turned_rad(i).to_degrees().into(),
        ]);
    }
    r.tables.push(disks);

    let weave = act.weave();
    let mut fibers = Table::new(
        "fibers",
        &[
            "fiber",
            "partner",
            "straight_length_mm",
            "bent_length_mm",
            "strain",
            "action",
            "min_segment_strain",
            "max_segment_strain",
        ],
    );
    let n = bent.segments_per_fiber();
    for (f, fiber) in weave.fibers().iter().enumerate() {
        let segs = &bent.segment_strains()[f * n..(f + 1) * n];
        fibers.push(vec![
            fiber.name.clone().into(),
            weave
                .partner(f)
                .map_or_else(|| "-".to_string(), |p| weave.fibers()[p].name.clone())
                .into(),
            act.straight_fiber_mm(f).into(),
            bent.fiber_length_mm(f).into(),
            bent.fiber_strain(f).into(),
            bent.fiber_action(f).as_str().into(),
            segs.iter().copied().fold(f64::INFINITY, f64::min).into(),
            segs.iter()
                .copied()
                .fold(f64::NEG_INFINITY, f64::max)
                .into(),
        ]);
    }
    r.tables.push(fibers);

    let mut segments = Table::new(
        "segments",
        &[
            "fiber",
            "segment",
            "from_notch",
            "to_notch",
            "straight_length_mm",
            "bent_length_mm",
            "strain",
            "action",
        ],
    );
    for (f, fiber) in weave.fibers().iter().enumerate() {
        for j in 0..n {
            let s = bent.segment_strain(f, j);
            segments.push(vec![
                fiber.name.clone().into(),
                j.into(),
                fiber.notches[j].into(),
                fiber.notches[j + 1].into(),
                act.straight_segment_mm(f, j).into(),
                bent.segment_length_mm(f, j).into(),
                s.into(),
                smact::bend::FiberAction::of_strain(s).as_str().into(),
            ]);
        }
    }
    r.tables.push(segments);
    r.note("strain = (l_bent - l_straight)/l_straight; negative = the fiber must contract, positive = it is stretched");
    r.note("fiber strain = total length change over total straight length; segment strain per disk-to-disk piece");
    r
}

fn sweep(
    args: &Args,
    act: &Actuator,
    name: &str,
    over: SweepOver,
) -> Result<(Study, Option<Figure>)> {
    super::common::count("--sweep-steps", args.sweep_steps, 2, 100_000)?;
    let from = finite("--sweep-from-deg", args.sweep_from_deg.unwrap_or(0.0))?;
    let to = match (over, args.sweep_to_deg, args.angle_deg) {
        (_, Some(t), _) => finite("--sweep-to-deg", t)?,
        (SweepOver::Axis, None, _) => 360.0,
        (SweepOver::Angle, None, Some(t)) => t,
        (SweepOver::Angle, None, None) => {
            bail!("an angle sweep needs --sweep-to-deg or --angle-deg (its end, deg)")
        }
    };
    let fibers: Vec<String> = act
        .weave()
        .fibers()
        .iter()
        .map(|f| f.name.clone())
        .collect();
    let mut columns = vec![
        "psi_deg".to_string(),
        "theta_deg".into(),
        "total_angle_deg".into(),
    ];
    columns.extend(fibers.iter().map(|f| format!("strain@{f}")));
    columns.extend(["tip_x_mm".into(), "tip_y_mm".into(), "tip_z_mm".into()]);
    let mut table = Table {
        name: "sweep".into(),
        columns,
        rows: Vec::new(),
    };
    let mut work = BentActuator::default();
    let mut series: Vec<Vec<(f64, f64)>> = vec![Vec::new(); fibers.len()];
    for value in super::common::linspace(from, to, args.sweep_steps) {
        let (psi, theta) = match over {
            SweepOver::Angle => (args.axis_deg, value),
            SweepOver::Axis => (
                args.axis_deg_for_sweep(value),
                args.angle_deg.unwrap_or(0.0),
            ),
        };
        let b = Bend::new(psi.to_radians(), angle(args.angle_kind, theta))?;
        act.bend_into(&b, &mut work)
            .with_context(|| format!("sweep at {} = {value} deg", sweep_name(over)))?;
        let top = work.disk_centre(act.disks().len() - 1);
        let mut row: Vec<Value> = vec![
            psi.into(),
            theta.into(),
            work.total_angle_rad().to_degrees().into(),
        ];
        for (f, s) in series.iter_mut().enumerate() {
            row.push(work.fiber_strain(f).into());
            s.push((value, 100.0 * work.fiber_strain(f)));
        }
        row.extend([top.x.into(), top.y.into(), top.z.into()]);
        table.push(row);
    }
    let mut r = Study::new(format!(
        "{name}: sweep of {} from {} to {} deg ({})",
        sweep_name(over),
        crate::format::number(from),
        crate::format::number(to),
        kind_name(args.angle_kind)
    ));
    r.kv("points", args.sweep_steps);
    let labels: Vec<Value> = fibers.iter().map(|f| f.as_str().into()).collect();
    r.tables.push(table.melt(
        &(3..3 + fibers.len()).collect::<Vec<_>>(),
        "fiber",
        &labels,
        "strain",
    ));
    r.note("strain = the fiber's whole-length strain change; negative = must contract");
    let x_label = match over {
        SweepOver::Angle => "theta_deg",
        SweepOver::Axis => "psi_deg",
    };
    let mut panel = Panel::new("Fiber strain change", x_label, "fiber_strain_percent");
    for (f, pts) in series.into_iter().enumerate() {
        panel = panel.with(Series::line(fibers[f].clone(), pts));
    }
    Ok((r, Some(Figure::single(panel))))
}

fn sweep_name(over: SweepOver) -> &'static str {
    match over {
        SweepOver::Angle => "theta",
        SweepOver::Axis => "psi",
    }
}

impl Args {
    /// In an axis sweep the swept value is psi itself.
    fn axis_deg_for_sweep(&self, value: f64) -> f64 {
        value
    }
}

fn reach(
    args: &Args,
    cfg: &BendConfig,
    act: &Actuator,
    name: &str,
) -> Result<(Study, Option<Figure>)> {
    super::common::count("--directions", args.directions, 1, 100_000)?;
    let (max_contraction, max_stretch, life) = strain_limits(args, cfg)?;
    let limits = StrainLimits {
        max_contraction,
        max_stretch,
        basis: match args.limit_basis {
            Basis::Fiber => LimitBasis::WholeFiber,
            Basis::Segment => LimitBasis::EverySegment,
        },
    };
    let cap_deg = match (args.reach_cap_deg, args.angle_kind) {
        (Some(c), _) => positive("--reach-cap-deg", c)?,
        (None, AngleKind::Total) => 180.0,
        (None, AngleKind::PerSegment) => 180.0 / act.segment_count() as f64,
    };
    // The library refuses more than 180 deg per segment; say so in the flag's terms.
    let per_segment_cap = match args.angle_kind {
        AngleKind::Total => cap_deg / act.segment_count() as f64,
        AngleKind::PerSegment => cap_deg,
    };
    if per_segment_cap > 180.0 {
        let most = match args.angle_kind {
            AngleKind::Total => 180.0 * act.segment_count() as f64,
            AngleKind::PerSegment => 180.0,
        };
        return super::common::refused(
            "--reach-cap-deg",
            cap_deg,
            &format!(
                "must be at most {most} deg ({} angle, {} segments, at most 180 deg each)",
                kind_name(args.angle_kind),
                act.segment_count()
            ),
        );
    }
    let cap = angle(args.angle_kind, cap_deg);
    let reaches = reachable_directions(act, args.directions, &limits, cap).context("--reach")?;
    let mut table = Table::new(
        "reach",
        &[
            "psi_deg",
            "bend_toward_deg",
            "max_theta_deg",
            "max_total_angle_deg",
            "limited_by",
            "fiber",
            "strain_at_limit",
        ],
    );
    let weave = act.weave();
    let mut pts = Vec::with_capacity(reaches.len());
    for r in &reaches {
        let psi = r.axis_rad.to_degrees();
        let (what, fiber, strain) = match r.limited_by {
            Limit::Contraction { fiber, strain } => (
                "contraction",
                weave.fibers()[fiber].name.clone(),
                Some(strain),
            ),
            Limit::Stretch { fiber, strain } => {
                ("stretch", weave.fibers()[fiber].name.clone(), Some(strain))
            }
            Limit::Cap => ("cap", "-".to_string(), None),
        };
        let strain = match strain {
            Some(s) => Value::Num(s),
            // No fiber limits the bend: there is no strain at a limit.
            None => Value::Text("-".into()),
        };
        table.push(vec![
            psi.into(),
            (psi - 90.0).rem_euclid(360.0).into(),
            r.max_angle.value_rad().to_degrees().into(),
            r.max_total_rad.to_degrees().into(),
            what.into(),
            fiber.into(),
            strain,
        ]);
        pts.push((psi, r.max_total_rad.to_degrees()));
    }
    let mut rep = Study::new(format!(
        "{name}: reachable bend per direction (contraction <= {}, stretch <= {}, {})",
        crate::format::number(max_contraction),
        crate::format::number(max_stretch),
        match args.limit_basis {
            Basis::Fiber => "whole-fiber strain",
            Basis::Segment => "every segment",
        }
    ));
    if let Some((_, n)) = &life {
        rep.kv("cycles_required", *n)
            .kv("max_contraction_for_cycles", max_contraction)
            .kv("max_stretch_for_cycles", max_stretch);
    }
    // The extremes over every direction, refined between the samples (to
    // 1e-9 rad in psi), so they do not depend on --directions.
    let (lo, _, hi, _) =
        smact::bend::reach_extremes(act, &reaches, &limits, cap).context("--reach")?;
    rep.kv("directions", reaches.len());
    rep.kv("min_total_angle_deg", lo.to_degrees());
    rep.kv("max_total_angle_deg", hi.to_degrees());
    rep.kv("cap_deg", cap_deg);
    rep.tables.push(table);
    rep.note("a fiber that shortens must contract (at most --max-contraction); one that lengthens is stretched (at most --max-stretch); theta >= 0, psi over a full turn covers every direction");
    // Close the curve: psi = 360 deg is psi = 0.
    if let Some(&(psi0, first)) = pts.first() {
        pts.push((psi0 + 360.0, first));
    }
    let panel = Panel::new("Reachable bend", "psi_deg", "max_total_angle_deg")
        .with(Series::line("reach", pts))
        .x_range(0.0, 360.0);
    Ok((rep, Some(Figure::single(panel))))
}
