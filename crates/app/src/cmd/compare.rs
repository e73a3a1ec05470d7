//! `smact compare`: the thesis's Section 4.5 comparisons, computed: SMA
//! designs against a microgripper solenoid (6 mm x 13 mm, Fig. 4.10) and a
//! McKibben muscle (147 mm x 15 mm, Fig. 4.11).

use std::path::PathBuf;

#[allow(unused_imports)]
use crate::prelude::*;
use smact::actuator::compare::{
    ForceTable, McKibben, Study as CompareStudy, StudyOptions, microgripper_study, muscle_study,
};
use smact_plot::Figure;

use super::actuator::{StrainArg, chart_table, figure_of, rated_margin};
use super::common::{current, positive, within};
use crate::output::OutputArgs;
use crate::study::{Study, Table, Value};

/// Which study.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Which {
    /// Microgripper designs against the solenoid (Fig. 4.10).
    Microgripper,
    /// Muscle-size designs against the McKibben muscle (Fig. 4.11).
    Muscle,
    /// Both.
    All,
}

/// Arguments of `smact compare`.
#[derive(Debug, Clone, clap::Args)]
#[command(allow_negative_numbers = true)]
pub struct Args {
    /// Which comparison.
    #[arg(value_enum, default_value_t = Which::All)]
    pub which: Which,
    /// Strain model of the SMA designs.
    #[arg(long, value_enum, default_value_t = StrainArg::Exact)]
    pub strain: StrainArg,
    /// Margin of the rated steady temperature above Af, degC.
    #[arg(long = "rated-margin-c", default_value_t = smact::actuator::DEFAULT_RATED_MARGIN_C)]
    pub rated_margin_c: f64,
    /// Per-fiber pulse current for the rise times, A (default: the thesis-pulse rule).
    #[arg(long = "pulse-fiber-current-a")]
    pub pulse_fiber_current_a: Option<f64>,
    /// Solenoid force-stroke table, CSV with columns stroke_mm,force_n (default: built-in).
    #[arg(long, value_name = "FILE.csv")]
    pub solenoid: Option<PathBuf>,
    /// McKibben gauge pressure, bar.
    #[arg(long = "pressure-bar", default_value_t = 4.0)]
    pub pressure_bar: f64,
    /// McKibben braid angle at rest, degrees.
    #[arg(long = "mckibben-theta0-deg", default_value_t = 20.0)]
    pub mckibben_theta0_deg: f64,
    /// McKibben D0 (braid diameter at 90 deg), mm.
    #[arg(long = "mckibben-d0-mm", default_value_t = 15.0)]
    pub mckibben_d0_mm: f64,
    /// Fiber material and diameter of every SMA design, replacing the presets'.
    #[command(flatten)]
    pub fiber: super::common::MaterialArgs,
    /// Output format and files.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Runs `smact compare`.
pub fn study(a: &Args) -> Result<Study> {
    let (mut r, fig) = report(a)?;
    r.chart("compare", fig);
    Ok(r)
}

/// Reads a solenoid table: CSV with a header and columns stroke_mm, force_n.
pub fn read_force_table(path: &std::path::Path) -> Result<ForceTable> {
    let text = crate::error::read_text(path)?;
    let mut rd = csv::Reader::from_reader(text.as_bytes());
    let headers = rd.headers()?.clone();
    let col = |name: &str| headers.iter().position(|h| h.trim() == name);
    let (Some(ix), Some(iforce)) = (col("stroke_mm"), col("force_n")) else {
        bail!(
            "{}: needs columns stroke_mm and force_n (found: {})",
            path.display(),
            headers.iter().collect::<Vec<_>>().join(", ")
        );
    };
    let mut pts = Vec::new();
    for (i, rec) in rd.records().enumerate() {
        let rec = rec.with_context(|| format!("{} row {}", path.display(), i + 1))?;
        let num = |j: usize, name: &str| -> Result<f64> {
            let s = rec.get(j).unwrap_or("").trim();
            s.parse::<f64>().with_context(|| {
                format!(
                    "{} row {}: {name} '{s}' is not a number",
                    path.display(),
                    i + 1
                )
            })
        };
        pts.push((num(ix, "stroke_mm")?, num(iforce, "force_n")?));
    }
    let name = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "solenoid".into());
    ForceTable::new(name, pts).with_context(|| format!("solenoid table {}", path.display()))
}

/// The options of the studies from the arguments, validated.
pub fn options(a: &Args) -> Result<StudyOptions> {
    let solenoid = match &a.solenoid {
        Some(p) => read_force_table(p)?,
        None => ForceTable::ku_solenoid(),
    };
    let mk = McKibben {
        d0_mm: positive("--mckibben-d0-mm", a.mckibben_d0_mm)?,
        theta0_deg: a.mckibben_theta0_deg,
        length_mm: 147.0,
    };
    mk.validate().map_err(|e| {
        let flag = match &e {
            smact::actuator::ActuatorError::InvalidParameter { field, .. }
                if field == "mckibben_d0_mm" =>
            {
                "--mckibben-d0-mm"
            }
            _ => "--mckibben-theta0-deg",
        };
        crate::usage!("{flag}: {e}")
    })?;
    Ok(StudyOptions {
        strain_model: a.strain.into(),
        rated_margin_c: rated_margin("--rated-margin-c", a.rated_margin_c)?,
        pulse_fiber_current_a: a
            .pulse_fiber_current_a
            .map(|i| {
                positive(
                    "--pulse-fiber-current-a",
                    current("--pulse-fiber-current-a", i)?,
                )
            })
            .transpose()?,
        solenoid,
        mckibben: mk,
        // 100 bar is far beyond any pneumatic muscle (they run at 2 to 8
        // bar); below 1 mbar the conversion to MPa could underflow to 0 and
        // be refused under the library's name (`mckibben_pressure_mpa`).
        mckibben_pressure_mpa: within("--pressure-bar", a.pressure_bar, 1e-3, 100.0)? * 0.1,
        material: a.fiber.choice()?,
        fiber_diameter_mm: a.fiber.diameter()?,
    })
}

/// Adds a study's tables to a report, with table names prefixed by `key`.
pub fn add_study(r: &mut Study, key: &str, s: &CompareStudy) {
    let mut t = Table::new(
        &format!("{key}_designs"),
        &[
            "design",
            "notches",
            "disks",
            "offset_angle_deg",
            "length_mm",
            "disk_diameter_mm",
            "fiber_diameter_mm",
            "stroke_mm",
            "force_rated_n",
            "force_austenite_n",
            "force_martensite_n",
            "stress_rated_mpa",
            "rm_rated",
            "fiber_strain_exact",
            "fiber_strain_eq_4_8",
            "gain_contracted",
            "gain_at_stroke",
            "mass_g",
            "rated_current_a",
            "pulse_current_a",
            "dead_time_ms",
            "rise_time_ms",
            "fits_envelope",
        ],
    );
    for d in &s.designs {
        t.push(vec![
            d.name.clone().into(),
            d.notches.into(),
            d.disks.into(),
            d.offset_angle_deg.into(),
            d.length_mm.into(),
            d.disk_diameter_mm.into(),
            d.fiber_diameter_mm.into(),
            s.stroke_mm.into(),
            d.force_rated_n.into(),
            d.force_austenite_n.into(),
            d.force_martensite_n.into(),
            d.stress_rated_mpa.into(),
            d.rm_rated.into(),
            d.strain_exact.into(),
            d.strain_linear.into(),
            d.gain_contracted.into(),
            d.gain_at_stroke.into(),
            d.mass_g.into(),
            d.rated_current_a.into(),
            d.pulse_current_a.into(),
            (1e3 * d.dead_time_s).into(),
            (1e3 * d.rise_time_s).into(),
            d.fits_envelope.into(),
        ]);
    }
    r.tables.push(t);
    let mut rf = Table::new(
        &format!("{key}_reference"),
        &["actuator", "stroke_mm", "force_at_stroke_n", "max_force_n"],
    );
    rf.push(vec![
        s.reference.name.clone().into(),
        s.stroke_mm.into(),
        s.reference.force_at_stroke_n.into(),
        s.reference.max_force_n.into(),
    ]);
    r.tables.push(rf);
    let mut th = Table::new(
        &format!("{key}_thesis"),
        &["quantity", "thesis", "model", "unit"],
    );
    for n in &s.thesis {
        th.push(vec![
            n.quantity.clone().into(),
            n.thesis.clone().into(),
            Value::Num(n.model),
            n.unit.clone().into(),
        ]);
    }
    r.tables.push(th);
    r.tables
        .push(chart_table(&format!("{key}_curves"), &s.chart));
    for n in &s.notes {
        if !r.notes.contains(n) {
            r.note(n.clone());
        }
    }
}

/// The report and figure of `smact compare`.
pub fn report(a: &Args) -> Result<(Study, Figure)> {
    let o = options(a)?;
    let mut r =
        Study::new("SMA actuators against a solenoid and a McKibben muscle (thesis Section 4.5)");
    let mut charts = Vec::new();
    if matches!(a.which, Which::Microgripper | Which::All) {
        let s = microgripper_study(&o)?;
        add_study(&mut r, "microgripper", &s);
        rated_warnings(&mut r, &s);
        charts.push(s.chart);
    }
    if matches!(a.which, Which::Muscle | Which::All) {
        let s = muscle_study(&o)?;
        add_study(&mut r, "muscle", &s);
        rated_warnings(&mut r, &s);
        charts.push(s.chart);
    }
    Ok((r, figure_of("Section 4.5 comparisons", &charts)))
}

/// The rated current of a Section 4.5 design that leaves its fibers mostly
/// Martensite at the study's stroke: its "rated" curve is then the
/// Martensite curve (thesis Fig. 4.10 and 4.11 show them apart).
fn rated_warnings(r: &mut Study, s: &CompareStudy) {
    for d in &s.designs {
        if d.rm_rated > 0.5 {
            r.warn(
                "stays-martensite",
                format!(
                    "{}: at the study's stroke the rated current (steady {} C) leaves the fibers mostly \
                     Martensite (Rm = {}, {} MPa raises the transformation by cm * stress): its rated-current \
                     curve lies on the Martensite curve there (docs/MODEL-actuator.md, rated current)",
                    d.name,
                    crate::format::number(d.rated_temperature_c),
                    crate::format::number(d.rm_rated),
                    crate::format::number(d.stress_rated_mpa)
                ),
            );
        }
    }
}
