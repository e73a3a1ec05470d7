//! `smact actuator`: the woven tension actuator (thesis Chapter 4).
//! Geometry and derived figures (`info`), force-stroke curves and the stroke
//! at a force (`force-stroke`, Eq. 4.8-4.9), and strain recovery with the
//! spring effect (`recover`). Also the shared pieces the `design` and
//! `compare` commands use: loading an actuator, reading a drive, turning a
//! [`Chart`] into a figure.

use std::path::PathBuf;

#[allow(unused_imports)]
use crate::prelude::*;
use smact::actuator::figures::{Chart, fig_4_6};
use smact::actuator::{ActuatorModel, ActuatorSpec, Drive, StrainModel};
use smact::fiber::Branch;
use smact_plot::{Figure, Panel, Series};

use super::common::{MaterialArgs, current, non_negative, points, positive, within};
use crate::output::OutputArgs;
use crate::study::{Study, Table, Value};

/// Subcommands of `smact actuator`.
#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Geometry (Eq. 4.1-4.7) and derived figures: wire length, resistance, mass, rated current.
    Info(InfoArgs),
    /// Force-stroke curves (Eq. 4.8) and the stroke at a force (Eq. 4.9).
    ForceStroke(ForceStrokeArgs),
    /// Strain recovered on heating from a cold pre-stretch under a load, and the spring-back.
    Recover(RecoverArgs),
}

/// Which actuator: a TOML file or a preset (default: thesis-prototype).
#[derive(Debug, Clone, clap::Args, serde::Serialize, serde::Deserialize)]
pub struct ActuatorSource {
    /// Actuator TOML file (see examples/actuators/).
    #[arg(value_name = "FILE", conflicts_with = "preset")]
    pub file: Option<PathBuf>,
    /// Built-in actuator: thesis-prototype, microgripper-a, microgripper-b, muscle-100um, muscle-200um.
    #[arg(long)]
    pub preset: Option<String>,
    /// Strain model: exact large-stroke form, or the thesis's linearised Eq. 4.8.
    #[arg(long, value_enum, default_value_t = StrainArg::Exact)]
    pub strain: StrainArg,
    /// Fiber material and diameter overriding the actuator's.
    #[command(flatten)]
    pub fiber: MaterialArgs,
}

/// An actuator description from a TOML file; errors name the file.
pub fn load_actuator_file(path: &std::path::Path) -> Result<ActuatorSpec> {
    let text = crate::error::read_text(path)?;
    ActuatorSpec::from_toml_str(&text)
        .map_err(|e| AppError::from(e).in_file(format!("actuator file {}", path.display())))
}

/// The strain model on the command line.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, serde::Serialize, serde::Deserialize,
)]
pub enum StrainArg {
    /// eps = l(x)/l0 - 1, factor at the stroke.
    Exact,
    /// Eq. 4.8: linearised about the contracted actuator.
    Linear,
}

impl From<StrainArg> for StrainModel {
    fn from(s: StrainArg) -> Self {
        match s {
            StrainArg::Exact => StrainModel::Exact,
            StrainArg::Linear => StrainModel::Linear,
        }
    }
}

impl ActuatorSource {
    /// The spec, validated (file errors name the file and the field), with
    /// `--material`/`--diameter-mm` applied ([`MaterialArgs::apply`]).
    pub fn spec(&self) -> Result<ActuatorSpec> {
        let mut spec = self.own_spec()?;
        self.fiber.apply(&mut spec)?;
        Ok(spec)
    }

    /// The spec as the file or preset gives it.
    fn own_spec(&self) -> Result<ActuatorSpec> {
        match (&self.file, &self.preset) {
            (Some(path), _) => load_actuator_file(path),
            (None, Some(name)) => {
                ActuatorSpec::preset(name).with_context(|| format!("--preset {name}"))
            }
            (None, None) => Ok(ActuatorSpec::preset("thesis-prototype")?),
        }
    }

    /// The spec and its model under the chosen strain model.
    pub fn load(&self) -> Result<(ActuatorSpec, ActuatorModel)> {
        let spec = self.spec()?;
        let m = ActuatorModel::new(&spec)?.with_strain_model(self.strain.into());
        Ok((spec, m))
    }
}

/// Largest fiber strain a stroke flag may ask for: the fiber stress-strain
/// command's `--strain-max` bound too; NiTi wire breaks well before it.
pub const MAX_STROKE_STRAIN: f64 = 0.2;

/// A stroke flag, mm: finite, at least zero, and at most the stroke that
/// stretches the fibers by [`MAX_STROKE_STRAIN`].
pub fn stroke(flag: &str, x: f64, m: &ActuatorModel) -> Result<f64> {
    let x = non_negative(flag, x)?;
    let most = max_stroke_mm(m);
    if x > most {
        return super::common::refused(
            flag,
            x,
            &format!(
                "must be at most {} mm: that stroke already stretches the fibers by {} %",
                crate::format::number(most),
                100.0 * MAX_STROKE_STRAIN
            ),
        );
    }
    Ok(x)
}

/// The largest stroke [`stroke`] accepts for an actuator, mm: the one that
/// stretches its fibers by `MAX_STROKE_STRAIN` (infinite if none does).
pub fn max_stroke_mm(m: &ActuatorModel) -> f64 {
    m.geometry
        .stroke_for_strain_in(m.strain_model, MAX_STROKE_STRAIN)
        .unwrap_or(f64::INFINITY)
}

/// Largest margin of the rated temperature above Af, degC (Af + 500 C is
/// already beyond any NiTi's working range).
const MAX_RATED_MARGIN_C: f64 = 500.0;

/// The `--rated-margin-c` flag: `0 <= margin <= MAX_RATED_MARGIN_C`.
pub fn rated_margin(flag: &str, v: f64) -> Result<f64> {
    within(flag, v, 0.0, MAX_RATED_MARGIN_C)
}

/// Thermal states to evaluate in; several may be given, each adds a curve.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct DriveArgs {
    /// Martensite fraction(s), 0 = Austenite to 1 = Martensite (comma-separated).
    #[arg(long, value_delimiter = ',')]
    pub rm: Vec<f64>,
    /// Fiber temperature(s) on the heating branch, degC, with stress-induced Martensite (comma-separated).
    #[arg(long = "temperature-c", value_delimiter = ',')]
    pub temperature_c: Vec<f64>,
    /// Fiber temperature(s) on the cooling branch, degC (comma-separated).
    #[arg(long = "cooling-temperature-c", value_delimiter = ',')]
    pub cooling_temperature_c: Vec<f64>,
    /// Steady supply current(s), A (comma-separated).
    #[arg(long = "current-a", value_delimiter = ',')]
    pub current_a: Vec<f64>,
    /// The rated current: steady temperature Af + --rated-margin-c.
    #[arg(long)]
    pub rated: bool,
    /// Margin of the rated steady temperature above Af, degC.
    #[arg(long = "rated-margin-c", default_value_t = smact::actuator::DEFAULT_RATED_MARGIN_C)]
    pub rated_margin_c: f64,
}

impl DriveArgs {
    /// The drives asked for, validated; `default` when none is given.
    pub fn drives(&self, default: &[Drive]) -> Result<Vec<Drive>> {
        rated_margin("--rated-margin-c", self.rated_margin_c)?;
        let mut d = Vec::new();
        // The library's ranges of a drive (FRACTION_RANGE, TEMPERATURE_RANGE_C),
        // the error naming the flag.
        for &rm in &self.rm {
            d.push(Drive::fraction("--rm", rm)?);
        }
        for &t in &self.temperature_c {
            d.push(Drive::temperature("--temperature-c", t, Branch::Heating)?);
        }
        for &t in &self.cooling_temperature_c {
            d.push(Drive::temperature(
                "--cooling-temperature-c",
                t,
                Branch::Cooling,
            )?);
        }
        for &i in &self.current_a {
            current("--current-a", i)?;
            d.push(Drive::SupplyCurrent(i));
        }
        if self.rated {
            d.push(Drive::Rated {
                margin_c: self.rated_margin_c,
            });
        }
        if d.is_empty() {
            d = default
                .iter()
                .map(|dr| match dr {
                    Drive::Rated { .. } => Drive::Rated {
                        margin_c: self.rated_margin_c,
                    },
                    other => *other,
                })
                .collect();
        }
        Ok(d)
    }

    /// Exactly one drive (the design solver's), default Austenite.
    pub fn single(&self) -> Result<Drive> {
        let d = self.drives(&[Drive::AUSTENITE])?;
        if d.len() > 1 {
            bail!(
                "give one thermal state (--rm, --temperature-c, --current-a or --rated), not {}",
                d.len()
            );
        }
        Ok(d[0])
    }
}

/// Arguments of `smact actuator info`.
#[derive(Debug, Clone, clap::Args)]
#[command(allow_negative_numbers = true)]
pub struct InfoArgs {
    /// The actuator (a file or a preset).
    #[command(flatten)]
    pub actuator: ActuatorSource,
    /// Stroke at which to report strain, pitch and gain, mm (at most 20 % fiber strain).
    #[arg(long = "stroke-mm")]
    pub stroke_mm: Option<f64>,
    /// Supply current for the current per fiber, A (default: the rated current).
    #[arg(long = "current-a")]
    pub current_a: Option<f64>,
    /// Margin of the rated steady temperature above Af, degC.
    #[arg(long = "rated-margin-c", default_value_t = smact::actuator::DEFAULT_RATED_MARGIN_C)]
    pub rated_margin_c: f64,
    /// Number of rows of the geometry-against-stroke table.
    #[arg(long, default_value_t = 11)]
    pub points: usize,
    /// Output format and files.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Arguments of `smact actuator force-stroke`.
#[derive(Debug, Clone, clap::Args)]
#[command(allow_negative_numbers = true)]
pub struct ForceStrokeArgs {
    /// The actuator (a file or a preset).
    #[command(flatten)]
    pub actuator: ActuatorSource,
    /// The thermal states of the curves.
    #[command(flatten)]
    pub drive: DriveArgs,
    /// Largest stroke of the curves, mm (default: 4 % fiber strain; at most 20 %).
    #[arg(long = "max-stroke-mm")]
    pub max_stroke_mm: Option<f64>,
    /// Points per curve.
    #[arg(long, default_value_t = 41)]
    pub points: usize,
    /// Also report the stroke at which each curve pulls this force, N (Eq. 4.9).
    #[arg(long = "force-n")]
    pub force_n: Option<f64>,
    /// Output format and files.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Arguments of `smact actuator recover`.
#[derive(Debug, Clone, clap::Args)]
#[command(allow_negative_numbers = true)]
pub struct RecoverArgs {
    /// The actuator (a file or a preset).
    #[command(flatten)]
    pub actuator: ActuatorSource,
    /// Thermal state after heating (default: the rated current).
    /// The thermal states of the curves.
    #[command(flatten)]
    pub drive: DriveArgs,
    /// Cold pre-stretch, mm (thesis Section 4.4: 6 mm; at most 20 % fiber strain).
    #[arg(long = "prestretch-mm", default_value_t = 6.0)]
    pub prestretch_mm: f64,
    /// External force held while heating, N (comma-separated for several).
    #[arg(long = "load-n", value_delimiter = ',', default_values_t = vec![0.0, 0.5, 1.0, 2.0])]
    pub load_n: Vec<f64>,
    /// Output format and files.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Runs `smact actuator`.
pub fn study(cmd: &Command) -> Result<Study> {
    match cmd {
        Command::Info(a) => {
            let (mut r, f) = info(a)?;
            r.chart("info", f);
            Ok(r)
        }
        Command::ForceStroke(a) => {
            let (mut r, f) = force_stroke(a)?;
            r.chart("force-stroke", f);
            Ok(r)
        }
        Command::Recover(a) => recover(a),
    }
}

impl Command {
    /// The request's output options.
    pub fn output(&self) -> &OutputArgs {
        match self {
            Command::Info(a) => &a.out,
            Command::ForceStroke(a) => &a.out,
            Command::Recover(a) => &a.out,
        }
    }
}

/// Charts as a figure: one panel each, side by side.
pub fn figure_of(title: &str, charts: &[Chart]) -> Figure {
    if charts.len() == 1 {
        let mut f = Figure::single(smact_reproduce::panels::chart_panel(&charts[0]));
        f.title = title.into();
        f
    } else {
        Figure::row(
            title,
            charts
                .iter()
                .map(smact_reproduce::panels::chart_panel)
                .collect(),
        )
    }
}

/// A chart's curves as one long table `(curve, x, y)` named by the axis labels.
pub fn chart_table(name: &str, chart: &Chart) -> Table {
    let mut t = Table::new(name, &["curve", &chart.x_label, &chart.y_label]);
    for c in &chart.curves {
        for &(x, y) in &c.points {
            t.push(vec![Value::from(c.label.clone()), x.into(), y.into()]);
        }
    }
    t
}

fn geometry_summary(r: &mut Study, spec: &ActuatorSpec, m: &ActuatorModel) {
    let g = &m.geometry;
    r.kv("name", spec.name.clone())
        .kv("notches", spec.notches)
        .kv("disks", spec.disks)
        .kv("fibers", g.fibers())
        .kv("offset_angle_deg", spec.offset_angle_deg)
        .kv("disk_diameter_mm", spec.disk_diameter_mm)
        .kv("length_mm", spec.length_mm)
        .kv("fiber_diameter_mm", spec.fiber_diameter_mm)
        .kv("disk_spacing_mm", g.spacing0_mm)
        .kv("chord_mm", g.chord_mm)
        .kv("segment_length_mm", g.segment0_mm)
        .kv("pitch_angle_deg", g.alpha_deg(0.0))
        .kv("geometric_factor", g.factor(0.0))
        .kv("displacement_gain", g.gain(0.0));
}

/// The report and figure of `smact actuator info`.
pub fn info(a: &InfoArgs) -> Result<(Study, Figure)> {
    let (spec, m) = a.actuator.load()?;
    rated_margin("--rated-margin-c", a.rated_margin_c)?;
    let n = points("--points", a.points)?;
    let g = &m.geometry;
    let kind = if spec.offset_angle_deg == 0.0 {
        "Straight-wire actuator"
    } else {
        "Woven tension actuator"
    };
    let mut r = Study::new(format!("{kind}: {}", spec.name));
    geometry_summary(&mut r, &spec, &m);
    let mass = m.mass();
    let rated_t = m.rated_temperature_c(a.rated_margin_c);
    let rated_i = m.rated_current_a(a.rated_margin_c)?;
    let supply = match a.current_a {
        Some(i) => positive("--current-a", current("--current-a", i)?)?,
        None => rated_i,
    };
    r.kv("material", spec.fiber_material()?.name)
        .kv("resistance_ohm_per_m", m.alloy.resistance_ohm_per_m)
        .kv("fiber_length_mm", m.fiber_length_mm())
        .kv("wire_length_mm", m.wire_length_mm())
        .kv("wiring", format!("{:?}", spec.wiring).to_lowercase())
        .kv("resistance_ohm", m.resistance_ohm())
        .kv("rated_temperature_c", rated_t)
        .kv("rated_current_a", rated_i)
        .kv("supply_current_a", supply)
        .kv("current_per_fiber_a", m.fiber_current_a(supply))
        .kv("steady_temperature_c", m.steady_temperature_c(supply))
        .kv("supply_voltage_v", supply * m.resistance_ohm())
        .kv("power_w", supply * supply * m.resistance_ohm())
        .kv("mass_fibers_g", mass.fibers_g)
        .kv("mass_disks_g", mass.disks_g)
        .kv("mass_springs_g", mass.springs_g)
        .kv("mass_g", mass.total_g);
    let max_x = g.stroke_for_strain(0.04).unwrap_or(g.length_mm);
    if let Some(x) = a.stroke_mm {
        let x = stroke("--stroke-mm", x, &m)?;
        r.kv("stroke_mm", x)
            .kv("fiber_strain_at_stroke", m.strain(x))
            .kv("fiber_strain_exact_at_stroke", g.strain(x))
            .kv("fiber_strain_eq_4_8_at_stroke", g.strain_linear(x))
            .kv("pitch_angle_at_stroke_deg", g.alpha_deg(x))
            .kv("gain_at_stroke", g.gain(x));
    }
    let mut t = Table::new(
        "geometry_vs_stroke",
        &[
            "stroke_mm",
            "disk_spacing_mm",
            "segment_length_mm",
            "pitch_angle_deg",
            "gain",
            "fiber_strain_exact",
            "fiber_strain_eq_4_8",
        ],
    );
    let mut gain_pts = Vec::new();
    let mut strain_pts = Vec::new();
    let mut lin_pts = Vec::new();
    for i in 0..n {
        let x = max_x * i as f64 / (n - 1) as f64;
        t.push_nums(&[
            x,
            g.spacing_mm(x),
            g.segment_mm(x),
            g.alpha_deg(x),
            g.gain(x),
            g.strain(x),
            g.strain_linear(x),
        ]);
        gain_pts.push((x, g.gain(x)));
        strain_pts.push((x, 100.0 * g.strain(x)));
        lin_pts.push((x, 100.0 * g.strain_linear(x)));
    }
    r.tables.push(t);
    r.note(
        "stroke: extension from the fully contracted length La (fibers at their memorised length)",
    );
    r.note(format!(
        "rated current: steady fiber temperature Af + {} C",
        a.rated_margin_c
    ));
    let fig = Figure::row(
        format!("Geometry of {}", spec.name),
        vec![
            Panel::new(
                "Instantaneous displacement gain (Eq. 4.7)",
                "stroke_mm",
                "gain",
            )
            .with(Series::line("1/sin(alpha)", gain_pts)),
            Panel::new("Fiber strain", "stroke_mm", "fiber_strain_percent")
                .with(Series::line("exact l(x)/l0 - 1", strain_pts))
                .with(Series::dashed("Eq. 4.8 (linear)", lin_pts)),
        ],
    );
    Ok((r, fig))
}

/// The report and figure of `smact actuator force-stroke`.
pub fn force_stroke(a: &ForceStrokeArgs) -> Result<(Study, Figure)> {
    let (spec, m) = a.actuator.load()?;
    let drives = a
        .drive
        .drives(&[Drive::AUSTENITE, Drive::MARTENSITE, Drive::RATED])?;
    let n = points("--points", a.points)?;
    let max_x = match a.max_stroke_mm {
        Some(x) => positive("--max-stroke-mm", stroke("--max-stroke-mm", x, &m)?)?,
        None => m
            .geometry
            .stroke_for_strain_in(m.strain_model, 0.04)
            .unwrap_or(m.geometry.length_mm),
    };
    let mut r = Study::new(format!("Force-stroke of {} (Eq. 4.8)", spec.name));
    r.kv(
        "strain_model",
        format!("{:?}", m.strain_model).to_lowercase(),
    )
    .kv("max_stroke_mm", max_x);
    let mut t = Table::new(
        "force_stroke",
        &[
            "drive",
            "stroke_mm",
            "force_n",
            "fiber_force_n",
            "spring_force_n",
            "fiber_strain",
            "stress_mpa",
            "rm",
            "gain",
        ],
    );
    let mut panel = Panel::new(
        format!("Force-stroke: {}", spec.name),
        "stroke_mm",
        "force_n",
    );
    let mut at_force = Table::new("stroke_at_force", &["drive", "force_n", "stroke_mm"]);
    for d in &drives {
        let ph = m.phase(d)?;
        let label = d.label();
        crate::warn::phase_temperature(&mut r, &label, &ph);
        let curve = m.curve(&ph, max_x, n);
        for p in &curve {
            t.push(vec![
                label.clone().into(),
                p.stroke_mm.into(),
                p.force_n.into(),
                p.fiber_force_n.into(),
                p.spring_force_n.into(),
                p.fiber_strain.into(),
                p.stress_mpa.into(),
                p.rm.into(),
                p.gain.into(),
            ]);
        }
        panel = panel.with(Series::line(
            label.clone(),
            curve.iter().map(|p| (p.stroke_mm, p.force_n)).collect(),
        ));
        if let Some(last) = curve.last() {
            crate::warn::strain(
                &mut r,
                &format!("{label} at {} mm", crate::format::number(last.stroke_mm)),
                last.fiber_strain,
                spec.max_fiber_strain,
                "the actuator's max_fiber_strain",
            );
        }
        // A current meant to heat the fibers that leaves them mostly
        // Martensite (stress-induced: the load raises As by cm * stress):
        // say where, and mark the point on the figure.
        if matches!(d, Drive::Rated { .. } | Drive::SupplyCurrent(_))
            && let Some(p) = curve.iter().find(|p| p.rm > 0.5)
        {
            r.warn(
                "stays-martensite",
                format!(
                    "{label}: from {} mm of stroke on ({} MPa in the fibers) the fibers are mostly \
                     Martensite (Rm = {}): the load's stress-induced Martensite keeps them there, so \
                     this curve is the Martensite curve beyond that point",
                    crate::format::number(p.stroke_mm),
                    crate::format::number(p.stress_mpa),
                    crate::format::number(p.rm)
                ),
            );
            panel = panel.with(
                Series::points(
                    format!("{label}: mostly Martensite from here"),
                    vec![(p.stroke_mm, p.force_n)],
                )
                .color(0, 0, 0),
            );
        }
        if let Some(f) = a.force_n {
            let f = non_negative("--force-n", f)?;
            let x = m
                .stroke_at_force(f, &ph)
                .with_context(|| format!("--force-n {} with {label}", crate::format::quote(f)))?;
            at_force.push(vec![label.into(), f.into(), x.into()]);
        }
    }
    r.tables.push(t);
    if a.force_n.is_some() {
        r.tables.push(at_force);
    }
    r.note("forces are pulling magnitudes, positive; net of the preloading springs when the actuator has them");
    crate::warn::life_and_stress(
        &mut r,
        "force-stroke",
        spec.fiber_material()?.fatigue.as_ref(),
    );
    Ok((r, Figure::single(panel)))
}

/// The report of `smact actuator recover`.
pub fn recover(a: &RecoverArgs) -> Result<Study> {
    let (spec, m) = a.actuator.load()?;
    let drive = {
        let d = a.drive.drives(&[Drive::RATED])?;
        if d.len() > 1 {
            bail!("give one thermal state after heating, not {}", d.len());
        }
        d[0]
    };
    let x0 = stroke("--prestretch-mm", a.prestretch_mm, &m)?;
    let ph = m.phase(&drive)?;
    let mut r = Study::new(format!(
        "Strain recovery of {} (thesis Strain_recover)",
        spec.name
    ));
    crate::warn::phase_temperature(&mut r, &drive.label(), &ph);
    r.kv("prestretch_mm", x0).kv("heated_to", drive.label());
    let sb = m.spring_back(x0, 1.0)?;
    r.kv("cold_residual_stroke_mm", sb.residual_fiber_stroke_mm)
        .kv("cold_free_stroke_mm", sb.free_stroke_mm);
    let mut t = Table::new(
        "recovery",
        &[
            "load_n",
            "cold_stroke_mm",
            "hot_stroke_mm",
            "recovered_mm",
            "recovered_strain",
            "recovered_fraction",
            "hot_rm",
            "hot_stress_mpa",
        ],
    );
    for &f in &a.load_n {
        let f = non_negative("--load-n", f)?;
        let rc = m
            .strain_recover(x0, f, &ph)
            .with_context(|| format!("--load-n {}", crate::format::quote(f)))?;
        t.push_nums(&[
            f,
            rc.cold_stroke_mm,
            rc.hot_stroke_mm,
            rc.recovered_mm,
            rc.recovered_strain,
            rc.recovered_fraction,
            rc.hot_rm,
            rc.hot_stress_mpa,
        ]);
    }
    r.tables.push(t);
    r.note("cold: ambient, Martensite; pre-stretched, then holding the load (spring-effect spring-back), then heated under it");
    Ok(r)
}

/// Geometry and the Austenite and Martensite force-stroke curves of the
/// thesis prototype (Fig. 4.6), for the main job.
pub fn prototype_summary() -> Result<(Study, Figure)> {
    let spec = ActuatorSpec::preset("thesis-prototype")?;
    let m = ActuatorModel::new(&spec)?;
    let lin = m.with_strain_model(StrainModel::Linear);
    let mut r = Study::new("Thesis prototype woven actuator (Chapter 4)");
    geometry_summary(&mut r, &spec, &m);
    let a = m.phase(&Drive::AUSTENITE)?;
    let mt = m.phase(&Drive::MARTENSITE)?;
    r.kv("force_austenite_at_2_5mm_n", m.force_at(2.5, &a))
        .kv("force_austenite_at_2_5mm_eq_4_8_n", lin.force_at(2.5, &a))
        .kv("force_martensite_at_2_5mm_n", m.force_at(2.5, &mt))
        .kv("fiber_strain_at_2_5mm", m.strain(2.5))
        .kv("mass_g", m.mass().total_g)
        .kv(
            "rated_current_a",
            m.rated_current_a(smact::actuator::DEFAULT_RATED_MARGIN_C)?,
        );
    let chart = fig_4_6(StrainModel::Exact)?;
    r.tables.push(chart_table("force_stroke", &chart));
    r.note("thesis Section 4.4: about 4 N in Austenite at 2.5 mm; D = 16 mm and beta = 120 deg are this model's choices");
    Ok((r, figure_of("Thesis prototype (Fig. 4.6)", &[chart])))
}
