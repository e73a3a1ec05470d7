//! `smact fiber`: one fiber. Heating under current pulses (thesis Fig. 3.2),
//! Martensite fraction along a temperature path with major and minor loops
//! (Fig. 3.4-3.6), stress-strain curves (Fig. 3.10) and strain versus
//! Martensite fraction (Fig. 3.9).

#[allow(unused_imports)]
use crate::prelude::*;
use smact::fiber::calibrate::ThermalSample;
use smact::fiber::fit::{FitOptions, fit_isobaric};
use smact::fiber::isobaric::{IsobaricLoop, isobaric_loop, predict};
use smact::fiber::{Branch, FiberModel, Material};
use smact_plot::{Figure, Panel, Series};

use super::common::{
    current, fraction, linspace, load_material, points, positive, stress, temperature, within,
};
use crate::output::OutputArgs;
use crate::study::{Study, Table, Value};

/// Subcommands of `smact fiber`.
#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Temperature versus time for current pulses (thesis Fig. 3.2).
    Heat(HeatArgs),
    /// Martensite fraction along a temperature path: major and minor loops (Fig. 3.4-3.6).
    Phase(PhaseArgs),
    /// Stress versus strain at fixed Martensite fractions or temperatures (Fig. 3.10).
    StressStrain(StressStrainArgs),
    /// Strain versus Martensite fraction at fixed loads (Fig. 3.9).
    StrainFraction(StrainFractionArgs),
    /// Fit the thermal constants C and a to a measured temperature record (CSV).
    Calibrate(CalibrateArgs),
    /// Fit Ms, Mf, As, Af, cm, H_sat and sigma_t to measured isobaric
    /// strain-temperature loops (docs/MODEL-fit.md) and write the material.
    Fit(FitArgs),
    /// Strain versus temperature of a dead-loaded fiber heated and cooled
    /// quasi-statically (an isobaric loop), optionally against measured loops.
    Isobaric(IsobaricArgs),
    /// The Flexinol datasheet (resistance, pull force, 1 s current, cooling
    /// time per standard diameter) regenerated from a material, beside Dynalloy's.
    Datasheet(super::datasheet::DatasheetArgs),
}

/// Arguments of `smact fiber fit`.
#[derive(Debug, Clone, clap::Args)]
#[command(allow_negative_numbers = true)]
pub struct FitArgs {
    /// Measured loop: whitespace (header `Temperature Strain Stress`) or CSV
    /// (columns temperature_c, strain, stress_mpa); one heating then one
    /// cooling branch, strain from the hottest point. Repeat for each stress.
    #[arg(long, value_name = "FILE", required = true)]
    pub data: Vec<std::path::PathBuf>,
    /// Base material (preset name or TOML file): supplies everything not
    /// fitted (moduli, kappa, thermal data, diameter).
    #[arg(long, default_value = "flexinol-lt")]
    pub material: String,
    /// Write the fitted material to this TOML file (atomically).
    #[arg(long, value_name = "FILE.toml")]
    pub out: std::path::PathBuf,
    /// Austenite modulus to hold, MPa (default: the base material's).
    #[arg(long = "ep-mpa")]
    pub ep_mpa: Option<f64>,
    /// Martensite modulus to hold, MPa (default: the base material's).
    #[arg(long = "em-mpa")]
    pub em_mpa: Option<f64>,
    /// Fit Em too, with Ep held (strain from the hottest point sees only 1/Em - 1/Ep).
    #[arg(long)]
    pub fit_moduli: bool,
    /// Output format of the report.
    #[arg(long, value_enum, default_value_t = crate::render::Format::Table)]
    pub format: crate::render::Format,
    /// Render measured and fitted loops to this file (.svg or .png).
    #[arg(long, value_name = "FILE.svg|FILE.png")]
    pub plot: Option<std::path::PathBuf>,
}

/// Arguments of `smact fiber isobaric`.
#[derive(Debug, Clone, clap::Args)]
#[command(allow_negative_numbers = true)]
pub struct IsobaricArgs {
    /// Material: preset name or TOML file.
    #[arg(long, default_value = "flexinol-lt")]
    pub material: String,
    /// Dead load on the fiber, MPa (`common::STRESS_RANGE_MPA`).
    #[arg(long = "stress-mpa", help = super::common::stress_help("Dead load on the fiber"))]
    pub stress_mpa: f64,
    /// Cold end of the loop, degC (default 20, or the coldest --data point).
    #[arg(long = "from-c")]
    pub from_c: Option<f64>,
    /// Hot end of the loop, degC (default 150, or the hottest --data point).
    #[arg(long = "to-c")]
    pub to_c: Option<f64>,
    /// Points per branch.
    #[arg(long, default_value_t = 261)]
    pub points: usize,
    /// Measured loops to overlay (same formats as `smact fiber fit`); each
    /// is compared with the model at its own mean stress.
    #[arg(long, value_name = "FILE")]
    pub data: Vec<std::path::PathBuf>,
    /// Output format and files.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Arguments of `smact fiber calibrate`.
#[derive(Debug, Clone, clap::Args)]
#[command(allow_negative_numbers = true)]
pub struct CalibrateArgs {
    /// CSV with columns time_s, current_a (in one fiber, held until the next row), temperature_c.
    #[arg(long, value_name = "FILE.csv")]
    pub data: std::path::PathBuf,
    /// Material whose constants start the fit (and are replaced in --write-material).
    #[arg(long, default_value = "thesis-niti")]
    pub material: String,
    /// Fit the ambient temperature too (otherwise the material's is used).
    #[arg(long)]
    pub fit_ambient: bool,
    /// Write the material with the fitted constants to this TOML file.
    #[arg(long, value_name = "FILE.toml")]
    pub write_material: Option<std::path::PathBuf>,
    /// Output format and files.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Arguments of `smact fiber heat`.
#[derive(Debug, Clone, clap::Args)]
#[command(allow_negative_numbers = true)]
pub struct HeatArgs {
    /// Material: preset name or TOML file.
    #[arg(long, default_value = "thesis-niti")]
    pub material: String,
    /// Wire diameter, mm: the material redrawn to it (Material::with_diameter:
    /// resistance per metre ~ 1/d^2, natural convection from the new diameter,
    /// fitted thermal constants carried by Eq. 3.3's trend). Default: the
    /// material's own.
    #[arg(long = "diameter-mm", value_name = "D")]
    pub diameter_mm: Option<f64>,
    /// Pulse amplitudes in one fiber, A, 0 to 1000 (comma-separated).
    #[arg(long = "current-a", value_delimiter = ',', default_values_t = vec![0.6, 0.7, 0.8, 0.9, 1.0, 1.1])]
    pub current_a: Vec<f64>,
    /// Pulse width, ms.
    #[arg(long = "pulse-ms", default_value_t = 50.0)]
    pub pulse_ms: f64,
    /// Simulated time, s.
    #[arg(long = "duration-s", default_value_t = 0.5)]
    pub duration_s: f64,
    /// Output sample interval, ms (the integration is exact at any step).
    #[arg(long = "dt-ms", default_value_t = 1.0)]
    pub dt_ms: f64,
    /// Starting temperature, degC (default: the material's ambient).
    #[arg(long = "start-c")]
    pub start_c: Option<f64>,
    /// Output format and files.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Arguments of `smact fiber phase`.
#[derive(Debug, Clone, clap::Args)]
#[command(allow_negative_numbers = true)]
pub struct PhaseArgs {
    /// Material: preset name or TOML file.
    #[arg(long, default_value = "thesis-niti")]
    pub material: String,
    /// Temperature turning points of the path, degC (comma-separated). The
    /// default runs the major loop: 130 C down to 30 C and back.
    #[arg(long = "path-c", value_delimiter = ',', default_values_t = vec![130.0, 30.0, 130.0])]
    pub path_c: Vec<f64>,
    /// Constant stress on the fiber, MPa (shifts the loop by cm*stress).
    #[arg(long = "stress-mpa", default_value_t = 0.0)]
    pub stress_mpa: f64,
    /// Martensite fraction at the start of the path, 0 to 1 (default: on the major loop).
    #[arg(long = "start-rm")]
    pub start_rm: Option<f64>,
    /// Temperature step along the path, degC.
    #[arg(long = "step-c", default_value_t = 0.25)]
    pub step_c: f64,
    /// Output format and files.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Arguments of `smact fiber stress-strain`.
#[derive(Debug, Clone, clap::Args)]
#[command(allow_negative_numbers = true)]
pub struct StressStrainArgs {
    /// Material: preset name or TOML file.
    #[arg(long, default_value = "thesis-niti")]
    pub material: String,
    /// Martensite fractions, 0 to 1, one curve each (comma-separated).
    #[arg(long, value_delimiter = ',', default_values_t = vec![0.0, 0.5, 1.0], conflicts_with = "temperature_c")]
    pub rm: Vec<f64>,
    /// Temperatures instead of fractions, degC: stress-induced Martensite is
    /// solved self-consistently on the heating branch (comma-separated).
    #[arg(long = "temperature-c", value_delimiter = ',')]
    pub temperature_c: Option<Vec<f64>>,
    /// Largest strain of the curves, dimensionless (0.06 = 6 %; at most 0.2).
    #[arg(long = "strain-max", default_value_t = 0.06)]
    pub strain_max: f64,
    /// Unload from this strain (dimensionless, e.g. 0.04) back to zero stress (spring effect, Eq. 3.15).
    #[arg(long = "unload-from")]
    pub unload_from: Option<f64>,
    /// Points per curve.
    #[arg(long, default_value_t = 121)]
    pub points: usize,
    /// Output format and files.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Arguments of `smact fiber strain-fraction`.
#[derive(Debug, Clone, clap::Args)]
#[command(allow_negative_numbers = true)]
pub struct StrainFractionArgs {
    /// Material: preset name or TOML file.
    #[arg(long, default_value = "thesis-niti")]
    pub material: String,
    /// Loads, MPa (comma-separated); the thesis uses 200 to 1000 in 100 MPa steps.
    #[arg(long = "stress-mpa", value_delimiter = ',', default_values_t = vec![200.0, 300.0, 400.0, 500.0, 600.0, 700.0, 800.0, 900.0, 1000.0])]
    pub stress_mpa: Vec<f64>,
    /// Points per curve.
    #[arg(long, default_value_t = 101)]
    pub points: usize,
    /// Output format and files.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Runs `smact fiber`.
pub fn study(cmd: &Command) -> Result<Study> {
    let (mut r, f) = match cmd {
        Command::Heat(a) => heat(a)?,
        Command::Phase(a) => phase(a)?,
        Command::StressStrain(a) => stress_strain(a)?,
        Command::StrainFraction(a) => strain_fraction(a)?,
        Command::Calibrate(a) => calibrate(a)?,
        Command::Fit(a) => fit(a)?,
        Command::Isobaric(a) => isobaric(a)?,
        Command::Datasheet(a) => super::datasheet::datasheet(a)?,
    };
    r.chart(cmd.name(), f);
    Ok(r)
}

impl Command {
    /// The subcommand's name (`heat`, `phase`, ...).
    pub fn name(&self) -> &'static str {
        match self {
            Command::Heat(_) => "heat",
            Command::Phase(_) => "phase",
            Command::StressStrain(_) => "stress-strain",
            Command::StrainFraction(_) => "strain-fraction",
            Command::Calibrate(_) => "calibrate",
            Command::Fit(_) => "fit",
            Command::Isobaric(_) => "isobaric",
            Command::Datasheet(_) => "datasheet",
        }
    }

    /// The request's output options.
    pub fn output(&self) -> OutputArgs {
        match self {
            Command::Heat(a) => a.out.clone(),
            Command::Phase(a) => a.out.clone(),
            Command::StressStrain(a) => a.out.clone(),
            Command::StrainFraction(a) => a.out.clone(),
            Command::Calibrate(a) => a.out.clone(),
            // `--out` of `fiber fit` is the fitted material (an artifact); the
            // report goes to standard output.
            Command::Fit(a) => OutputArgs {
                format: a.format,
                out: None,
                plot: a.plot.clone(),
            },
            Command::Isobaric(a) => a.out.clone(),
            Command::Datasheet(a) => a.out.clone(),
        }
    }
}

/// Most rows of a `fiber heat` study (the samples of every current
/// together), of a `fiber phase` path, and samples of the Python
/// `Fiber.heat`: the table is kept in memory (measured 2026-12-25: 6 x 10^6
/// rows took 1.9 GB as CSV, 3.1 GB as text, 5.7 GB as JSON, so 10^6 stay
/// under 1 GB).
pub const MAX_SAMPLES: usize = 1_000_000;

fn model(material: &str) -> Result<(Material, FiberModel)> {
    let m = load_material(material)?;
    let f = FiberModel::new(&m)?;
    Ok((m, f))
}

fn amp_label(i: f64) -> String {
    format!("{i:.2} A")
}

/// Temperature of a fiber under one current pulse for each amplitude.
pub fn heat(a: &HeatArgs) -> Result<(Study, Figure)> {
    let (m, f) = match a.diameter_mm {
        None => model(&a.material)?,
        Some(d) => {
            let flag = || {
                format!(
                    "--material {} --diameter-mm {}",
                    a.material,
                    crate::format::quote(d)
                )
            };
            let m = load_material(&a.material)?.with_diameter(positive("--diameter-mm", d)?);
            let f = FiberModel::new(&m).with_context(flag)?;
            (m, f)
        }
    };
    if a.current_a.is_empty() {
        bail!("--current-a: give at least one current");
    }
    for &i in &a.current_a {
        current("--current-a", i)?;
    }
    let pulse_s = positive("--pulse-ms", a.pulse_ms)? * 1e-3;
    let duration = positive("--duration-s", a.duration_s)?;
    let dt = positive("--dt-ms", a.dt_ms)? * 1e-3;
    let start = temperature("--start-c", a.start_c.unwrap_or(m.ambient_c))?;
    let samples = (duration / dt).round() + 1.0;
    // Every current's curve is a table row per sample: the limit is on
    // their sum (a count beyond f64 is said in words, not as inf).
    let rows = samples * a.current_a.len() as f64;
    if !(samples >= 2.0 && rows <= MAX_SAMPLES as f64) {
        let (quote, count) = (crate::format::quote, smact::fiber::range::show_count);
        bail!(
            "--duration-s {} with --dt-ms {} gives {} samples for each of {} current(s), {} rows; \
             allowed 2 samples to {MAX_SAMPLES} rows in all (--duration-s must be at least \
             --dt-ms; a longer --dt-ms or fewer --current-a for more)",
            quote(duration),
            quote(a.dt_ms),
            count(samples),
            a.current_a.len(),
            count(rows)
        );
    }
    let steps = samples as usize - 1;

    let mut cols = vec!["time_s".to_string()];
    cols.extend(a.current_a.iter().map(|i| format!("temperature_c@{i}a")));
    let mut table = Table {
        name: "temperature".into(),
        columns: cols,
        rows: Vec::new(),
    };
    let mut temps = vec![start; a.current_a.len()];
    let mut series: Vec<Vec<(f64, f64)>> = vec![vec![(0.0, start)]; a.current_a.len()];
    table.push(
        std::iter::once(Value::Num(0.0))
            .chain(temps.iter().map(|&t| Value::Num(t)))
            .collect(),
    );
    for k in 1..=steps {
        let t1 = k as f64 * dt;
        for (j, &i) in a.current_a.iter().enumerate() {
            temps[j] = f.thermal.after_pulse(start, i, pulse_s, t1);
            series[j].push((t1, temps[j]));
        }
        table.push(
            std::iter::once(Value::Num(t1))
                .chain(temps.iter().map(|&t| Value::Num(t)))
                .collect(),
        );
    }

    let mut r = Study::new(format!(
        "Fiber heating: {} ms pulses, {} um fiber",
        crate::format::quote(a.pulse_ms),
        crate::format::quote(m.diameter_mm * 1000.0)
    ));
    r.kv("material", m.name.as_str())
        .kv("diameter_mm", m.diameter_mm)
        .kv("thermal_c_c_per_a2s", f.thermal.c)
        .kv("thermal_a_per_s", f.thermal.a)
        .kv("time_constant_s", f.thermal.time_constant_s())
        .kv("ambient_c", m.ambient_c);
    let mut peaks = Table::new(
        "pulse_summary",
        &[
            "current_a",
            "peak_temperature_c",
            "time_to_as_s",
            "time_to_af_s",
            "steady_state_c",
        ],
    );
    for &i in &a.current_a {
        // Exact, not sampled: under a held current the temperature moves
        // monotonically toward its steady state, and after the pulse it
        // relaxes toward ambient, so the peak is at the start or at the end
        // of the pulse (or of the run, if that comes first).
        let peak = start.max(
            f.thermal
                .after_pulse(start, i, pulse_s, pulse_s.min(duration)),
        );
        crate::warn::temperature(&mut r, &format!("{i} A pulse: peak"), peak);
        if f.thermal.steady_state_c(i) > crate::warn::MODEL_MAX_C && pulse_s >= duration {
            crate::warn::temperature(
                &mut r,
                &format!("{i} A held: the steady temperature"),
                f.thermal.steady_state_c(i),
            );
        }
        let reach = |target: f64| match f.thermal.time_to_reach(start, target, i) {
            Some(t) if t <= pulse_s => Value::Num(t),
            _ => Value::Text("not reached".into()),
        };
        peaks.push(vec![
            i.into(),
            peak.into(),
            reach(m.as_c),
            reach(m.af_c),
            f.thermal.steady_state_c(i).into(),
        ]);
    }
    r.tables.push(peaks);
    if a.current_a
        .iter()
        .any(|&i| f.thermal.steady_state_c(i) > 500.0)
    {
        r.note(
            "steady_state_c is where Eq. 3.1 would settle under a sustained current; above a few hundred C the \
             linear convection model no longer holds (radiation, annealing, NiTi melts near 1300 C): such currents \
             are for short pulses only",
        );
    }
    let n_cur = a.current_a.len();
    let labels: Vec<Value> = a.current_a.iter().map(|&i| i.into()).collect();
    r.tables.push(table.melt(
        &(1..=n_cur).collect::<Vec<_>>(),
        "current_a",
        &labels,
        "temperature_c",
    ));

    let mut panel = Panel::new(
        format!(
            "Temperature-current relationship ({} ms pulses)",
            a.pulse_ms
        ),
        "time_s",
        "temperature_C",
    );
    let mut detail =
        Panel::new("Detail", "time_s", "temperature_C").x_range(0.0, (3.0 * pulse_s).min(duration));
    for (j, &i) in a.current_a.iter().enumerate() {
        panel = panel.with(Series::line(amp_label(i), series[j].clone()));
        detail = detail.with(Series::line(
            amp_label(i),
            series[j]
                .iter()
                .copied()
                .filter(|p| p.0 <= 3.0 * pulse_s)
                .collect(),
        ));
    }
    Ok((
        r,
        Figure::row(
            "Fig. 3.2: fiber temperature under current pulses",
            vec![panel, detail],
        ),
    ))
}

/// Martensite fraction along a temperature path.
pub fn phase(a: &PhaseArgs) -> Result<(Study, Figure)> {
    let (m, f) = model(&a.material)?;
    if a.path_c.len() < 2 {
        bail!("--path-c: give at least two temperatures (start and end)");
    }
    for &t in &a.path_c {
        temperature("--path-c", t)?;
    }
    if let Some(w) = a.path_c.windows(2).find(|w| w[0] == w[1]) {
        bail!(
            "--path-c: consecutive turning points must differ ({} then {} C)",
            w[0],
            w[1]
        );
    }
    let stress = stress("--stress-mpa", a.stress_mpa)?;
    let step = within("--step-c", a.step_c, 1e-4, 100.0)?;
    let p = f.phase;
    let start_rm = a
        .start_rm
        .map(|rm| fraction("--start-rm", rm))
        .transpose()?;
    let mut s = phase_start(&p, a.path_c[0], a.path_c[1] > a.path_c[0], stress, start_rm);
    let mut table = Table::new("phase", &["temperature_c", "rm", "branch"]);
    let mut segments: Vec<(Branch, Vec<(f64, f64)>)> = Vec::new();
    let mut push = |t: f64, s: &smact::fiber::PhaseState, table: &mut Table| {
        table.push(vec![t.into(), s.rm.into(), branch_name(s.branch).into()]);
        match segments.last_mut() {
            Some((b, pts)) if *b == s.branch => pts.push((t, s.rm)),
            _ => segments.push((s.branch, vec![(t, s.rm)])),
        }
    };
    push(a.path_c[0], &s, &mut table);
    let total: f64 = a
        .path_c
        .windows(2)
        .map(|w| ((w[1] - w[0]).abs() / step).ceil())
        .sum();
    if total + 1.0 > MAX_SAMPLES as f64 {
        bail!(
            "--path-c with --step-c {step} gives {} rows; at most {MAX_SAMPLES} (use a larger --step-c)",
            total + 1.0
        );
    }
    for w in a.path_c.windows(2) {
        let n = ((w[1] - w[0]).abs() / step).ceil().max(1.0) as usize;
        for k in 1..=n {
            let t = w[0] + (w[1] - w[0]) * k as f64 / n as f64;
            s = p.advance(&s, p.generalised_c(t, stress));
            push(t, &s, &mut table);
        }
    }
    let mut r = Study::new(format!(
        "Martensite fraction along a temperature path at {stress} MPa"
    ));
    r.kv("material", m.name.as_str())
        .kv("stress_mpa", stress)
        .kv("shift_c", p.cm_c_per_mpa * stress)
        .kv("ms_c", m.ms_c)
        .kv("mf_c", m.mf_c)
        .kv("as_c", m.as_c)
        .kv("af_c", m.af_c)
        .kv("kappa", m.kappa);
    r.tables.push(table);
    let mut panel = Panel::new(
        "Martensite fraction versus temperature",
        "temperature_C",
        "Rm (Martensite fraction)",
    )
    .y_range(-0.02, 1.02);
    let (mut heat_done, mut cool_done) = (false, false);
    for (b, pts) in segments {
        let label = match b {
            Branch::Heating if !heat_done => {
                heat_done = true;
                "heating"
            }
            Branch::Cooling if !cool_done => {
                cool_done = true;
                "cooling"
            }
            _ => "",
        };
        panel = panel.with(match b {
            Branch::Heating => Series::line(label, pts).color(214, 39, 40),
            Branch::Cooling => Series::dashed(label, pts).color(31, 119, 180),
        });
    }
    Ok((r, Figure::single(panel)))
}

/// The phase state a temperature path starts from: at `first_c` under
/// `stress_mpa`, on the branch of the first move (`heating` or cooling), on
/// its major loop or at the fraction `start_rm` (checked by the caller).
pub fn phase_start(
    p: &smact::fiber::PhaseModel,
    first_c: f64,
    heating: bool,
    stress_mpa: f64,
    start_rm: Option<f64>,
) -> smact::fiber::PhaseState {
    let tg0 = p.generalised_c(first_c, stress_mpa);
    let branch = if heating {
        Branch::Heating
    } else {
        Branch::Cooling
    };
    match start_rm {
        Some(rm) => p.state_at(tg0, rm, branch),
        None => p.major_state(tg0, branch),
    }
}

fn branch_name(b: Branch) -> &'static str {
    match b {
        Branch::Heating => "heating",
        Branch::Cooling => "cooling",
    }
}

/// Stress-strain curves at fixed fractions or temperatures.
pub fn stress_strain(a: &StressStrainArgs) -> Result<(Study, Figure)> {
    let (m, f) = model(&a.material)?;
    let eps_max = within("--strain-max", a.strain_max, 1e-6, 0.2)?;
    let n = points("--points", a.points)?;
    let mut r = Study::new("Stress-strain relationship");
    r.kv("material", m.name.as_str())
        .kv("ep_mpa", m.ep_mpa)
        .kv("em_mpa", m.em_mpa)
        .kv("et_mpa", m.et_mpa)
        .kv("ed_mpa", m.ed_mpa);
    let mut panel = Panel::new(
        "Stress-strain at different phases",
        "strain (-)",
        "stress_MPa",
    );
    let (labels, curves): (Vec<String>, Vec<Vec<(f64, f64)>>) = match &a.temperature_c {
        Some(temps) => {
            let mut out = (Vec::new(), Vec::new());
            for &t in temps {
                temperature("--temperature-c", t)?;
                out.0.push(format!("stress_mpa@{t}c"));
                out.1.push(
                    linspace(0.0, eps_max, n)
                        .map(|e| (e, f.stress_at_temperature(t, e, Branch::Heating)))
                        .collect(),
                );
            }
            out
        }
        None => {
            let mut out = (Vec::new(), Vec::new());
            for &rm in &a.rm {
                fraction("--rm", rm)?;
                out.0.push(format!("stress_mpa@rm{rm}"));
                out.1.push(
                    linspace(0.0, eps_max, n)
                        .map(|e| (e, f.mech.stress(e, rm)))
                        .collect(),
                );
            }
            out
        }
    };
    if curves.is_empty() {
        bail!("--rm / --temperature-c: give at least one value");
    }
    let mut cols = vec!["strain".to_string()];
    cols.extend(labels.iter().cloned());
    let mut t = Table {
        name: "stress_strain".into(),
        columns: cols,
        rows: Vec::new(),
    };
    for k in 0..n {
        t.push(
            std::iter::once(Value::Num(curves[0][k].0))
                .chain(curves.iter().map(|c| Value::Num(c[k].1)))
                .collect(),
        );
    }
    let (curve_col, curve_labels): (&str, Vec<Value>) = match &a.temperature_c {
        Some(temps) => ("temperature_c", temps.iter().map(|&t| t.into()).collect()),
        None => ("rm", a.rm.iter().map(|&rm| rm.into()).collect()),
    };
    r.tables.push(t.melt(
        &(1..=curves.len()).collect::<Vec<_>>(),
        curve_col,
        &curve_labels,
        "stress_mpa",
    ));
    for (l, c) in labels.iter().zip(&curves) {
        panel = panel.with(Series::line(l.trim_start_matches("stress_mpa@"), c.clone()));
    }
    if let Some(eps0) = a.unload_from {
        let eps0 = within("--unload-from", eps0, 1e-6, 0.2)?;
        let mut cycle = Table::new(
            "spring_effect",
            &["rm", "strain", "stress_mpa", "phase_of_cycle"],
        );
        let rms: Vec<f64> = if a.temperature_c.is_some() {
            vec![1.0]
        } else {
            a.rm.clone()
        };
        for &rm in &rms {
            let mem = smact::fiber::MechMemory::fresh(eps0);
            let residual = f.mech.residual_strain(eps0, rm);
            let mut pts = Vec::new();
            for e in linspace(0.0, eps0, n) {
                pts.push((e, f.mech.stress(e, rm)));
                cycle.push(vec![
                    rm.into(),
                    e.into(),
                    f.mech.stress(e, rm).into(),
                    "loading".into(),
                ]);
            }
            for e in linspace(eps0, residual, n) {
                let s = f.mech.stress_mem(e, rm, mem);
                pts.push((e, s));
                cycle.push(vec![rm.into(), e.into(), s.into(), "unloading".into()]);
            }
            r.kv(&format!("residual_strain@rm{rm}"), residual);
            panel = panel.with(Series::dashed(format!("unload rm {rm}"), pts));
        }
        r.tables.push(cycle);
    }
    Ok((r, Figure::single(panel)))
}

/// Strain versus Martensite fraction at fixed loads.
pub fn strain_fraction(a: &StrainFractionArgs) -> Result<(Study, Figure)> {
    let (m, f) = model(&a.material)?;
    let n = points("--points", a.points)?;
    if a.stress_mpa.is_empty() {
        bail!("--stress-mpa: give at least one load");
    }
    for &s in &a.stress_mpa {
        stress("--stress-mpa", s)?;
    }
    let mut cols = vec!["rm".to_string()];
    cols.extend(a.stress_mpa.iter().map(|s| format!("strain@{s}mpa")));
    let mut t = Table {
        name: "strain_fraction".into(),
        columns: cols,
        rows: Vec::new(),
    };
    let mut panel = Panel::new(
        "Strain versus Martensite fraction for various loads",
        "Rm (Martensite fraction)",
        "strain (-)",
    );
    let rms: Vec<f64> = linspace(0.0, 1.0, n).collect();
    for &rm in &rms {
        t.push(
            std::iter::once(Value::Num(rm))
                .chain(
                    a.stress_mpa
                        .iter()
                        .map(|&s| Value::Num(f.mech.strain(s, rm))),
                )
                .collect(),
        );
    }
    for &s in &a.stress_mpa {
        panel = panel.with(Series::line(
            format!("{s} MPa"),
            rms.iter().map(|&rm| (rm, f.mech.strain(s, rm))).collect(),
        ));
    }
    let mut r = Study::new("Strain versus Martensite fraction");
    r.kv("material", m.name.as_str())
        .kv("eps_yield", m.eps_yield)
        .kv("eps_detwin", m.eps_detwin);
    let loads: Vec<Value> = a.stress_mpa.iter().map(|&s| s.into()).collect();
    r.tables.push(t.melt(
        &(1..=a.stress_mpa.len()).collect::<Vec<_>>(),
        "stress_mpa",
        &loads,
        "strain",
    ));
    Ok((r, Figure::single(panel)))
}

/// Reads a temperature record: header `time_s,current_a,temperature_c`.
fn read_record(path: &std::path::Path) -> Result<Vec<ThermalSample>> {
    let text = crate::error::read_text(path)?;
    let mut rdr = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let headers = rdr.headers()?.clone();
    let col = |name: &str| {
        headers.iter().position(|h| h == name).with_context(|| {
            format!(
                "{}: no column '{name}' (need time_s, current_a, temperature_c)",
                path.display()
            )
        })
    };
    let (ct, ci, cx) = (col("time_s")?, col("current_a")?, col("temperature_c")?);
    let mut out = Vec::new();
    for (k, rec) in rdr.records().enumerate() {
        let rec = rec.with_context(|| format!("{}: row {}", path.display(), k + 1))?;
        let num = |c: usize, name: &str| -> Result<f64> {
            let cell = rec.get(c).unwrap_or("");
            cell.parse::<f64>().with_context(|| {
                format!(
                    "{}: row {} {name}: '{cell}' is not a number",
                    path.display(),
                    k + 1
                )
            })
        };
        out.push(ThermalSample {
            time_s: num(ct, "time_s")?,
            current_a: num(ci, "current_a")?,
            temperature_c: num(cx, "temperature_c")?,
        });
    }
    smact::fiber::calibrate::validate_record(&out).with_context(|| path.display().to_string())?;
    Ok(out)
}

/// Fits the thermal constants to a record.
pub fn calibrate(a: &CalibrateArgs) -> Result<(Study, Figure)> {
    let (m, f) = model(&a.material)?;
    let rec = read_record(&a.data)?;
    let fit = smact::fiber::calibrate::fit_thermal(&rec, f.thermal, a.fit_ambient)?;
    let sim = smact::fiber::calibrate::simulate_record(&fit.model, &rec);
    let mut r = Study::new(format!("Thermal calibration from {}", a.data.display()));
    r.kv("samples", rec.len())
        .kv("thermal_c_c_per_a2s", fit.model.c)
        .kv("thermal_a_per_s", fit.model.a)
        .kv("ambient_c", fit.model.ambient_c)
        .kv("time_constant_s", 1.0 / fit.model.a)
        .kv("rms_residual_c", fit.rms_residual_c)
        .kv("start_thermal_c_c_per_a2s", f.thermal.c)
        .kv("start_thermal_a_per_s", f.thermal.a);
    let mut t = Table::new(
        "fit",
        &["time_s", "current_a", "measured_c", "model_c", "residual_c"],
    );
    for (s, &mc) in rec.iter().zip(&sim) {
        t.push(vec![
            s.time_s.into(),
            s.current_a.into(),
            s.temperature_c.into(),
            mc.into(),
            (mc - s.temperature_c).into(),
        ]);
    }
    r.tables.push(t);
    if let Some(path) = &a.write_material {
        let fitted = Material {
            name: format!("{}-calibrated", m.name),
            thermal_c_c_per_a2s: Some(fit.model.c),
            thermal_a_per_s: Some(fit.model.a),
            ambient_c: fit.model.ambient_c,
            ..m.clone()
        };
        r.kv("material_written", path.display().to_string());
        r.artifact(path, fitted.to_toml_string(), "calibrated material");
    }
    let panel = Panel::new(
        "Thermal calibration: measured and fitted temperature",
        "time_s",
        "temperature_C",
    )
    .with(Series::points(
        "measured",
        rec.iter().map(|s| (s.time_s, s.temperature_c)).collect(),
    ))
    .with(Series::line(
        "fitted model",
        rec.iter().zip(&sim).map(|(s, &t)| (s.time_s, t)).collect(),
    ));
    Ok((r, Figure::single(panel)))
}

/// Reads one measured isobaric loop (whitespace or CSV, detected from the
/// header); errors name the file, row and column.
fn read_loop(path: &std::path::Path) -> Result<IsobaricLoop> {
    let text =
        crate::error::read_text(path).with_context(|| format!("--data {}", path.display()))?;
    Ok(IsobaricLoop::parse(&path.display().to_string(), &text)?)
}

/// File name of a path, for labels and summary keys.
fn file_label(l: &IsobaricLoop) -> String {
    std::path::Path::new(&l.label)
        .file_name()
        .map_or_else(|| l.label.clone(), |n| n.to_string_lossy().into_owned())
}

/// A colour per loop, cycled.
fn loop_color(k: usize) -> (u8, u8, u8) {
    const C: [(u8, u8, u8); 6] = [
        (31, 119, 180),
        (214, 39, 40),
        (44, 160, 44),
        (148, 103, 189),
        (255, 127, 14),
        (140, 86, 75),
    ];
    C[k % C.len()]
}

/// Fits the phase and transformation constants to measured loops.
pub fn fit(a: &FitArgs) -> Result<(Study, Figure)> {
    let base = load_material(&a.material).with_context(|| format!("--material {}", a.material))?;
    if let Some(v) = a.ep_mpa {
        positive("--ep-mpa", v)?;
    }
    if let Some(v) = a.em_mpa {
        positive("--em-mpa", v)?;
    }
    let loops = a
        .data
        .iter()
        .map(|p| read_loop(p))
        .collect::<Result<Vec<_>>>()?;
    let options = FitOptions {
        ep_mpa: a.ep_mpa,
        em_mpa: a.em_mpa,
        fit_moduli: a.fit_moduli,
        name: None,
    };
    let fit = fit_isobaric(&loops, &base, options)?;
    let model = FiberModel::new(&fit.material)?;

    let mut r = Study::new(format!(
        "Isobaric fit of {} loop(s) from base material {}",
        loops.len(),
        base.name
    ));
    r.kv("material", fit.material.name.as_str())
        .kv("base_material", base.name.as_str())
        .kv("loops", loops.len())
        .kv("rows", loops.iter().map(|l| l.samples.len()).sum::<usize>())
        .kv("evaluations", fit.evaluations)
        .kv("rms_strain", fit.rms_total)
        .kv("kappa", fit.material.kappa);
    let mut params = Table::new(
        "parameters",
        &["parameter", "value", "std_error", "unit", "start", "held"],
    );
    for p in &fit.parameters {
        params.push(vec![
            p.name.into(),
            p.value.into(),
            p.std_error.into(),
            p.unit.into(),
            p.start.into(),
            p.held.into(),
        ]);
    }
    r.tables.push(params);
    let mut rms = Table::new(
        "rms",
        &[
            "file",
            "stress_mpa",
            "heating_rms_strain",
            "cooling_rms_strain",
        ],
    );
    for x in &fit.rms {
        rms.push(vec![
            x.label.as_str().into(),
            x.stress_mpa.into(),
            x.heating.into(),
            x.cooling.into(),
        ]);
    }
    r.tables.push(rms);
    let mut corr = Table::new("correlations", &["a", "b", "r", "unidentifiable"]);
    for c in &fit.correlations {
        corr.push(vec![
            c.a.into(),
            c.b.into(),
            c.r.into(),
            c.unidentifiable.into(),
        ]);
    }
    r.tables.push(corr);
    for n in &fit.notes {
        r.note(n.as_str());
    }

    let files: Vec<String> = loops.iter().map(file_label).collect();
    let header = format!(
        "# {name}: written by `smact fiber fit` (docs/MODEL-fit.md).\n\
         # Base material: {base}. Fitted on the isobaric loops {files}\n\
         # (RMS strain {rms:.5}). Ms, Mf, As, Af, cm_c_per_mpa, transformation_strain\n\
         # and transformation_stress_mpa are fitted; the rest is the base's.\n",
        name = fit.material.name,
        base = base.name,
        files = files.join(", "),
        rms = fit.rms_total,
    );
    let toml = format!("{header}{}", fit.material.to_toml_string());
    // The text written must read back as the same material.
    smact::fiber::Material::from_toml_str(&toml)
        .context("the fitted material does not read back")?;

    let mut panel = Panel::new(
        "Isobaric loops: measured (points) and fitted model (lines)",
        "temperature_C",
        "strain (-)",
    );
    for (k, l) in loops.iter().enumerate() {
        let (cr, cg, cb) = loop_color(k);
        let pred = predict(&model, l);
        panel = panel
            .with(
                Series::points(
                    format!("{} measured", files[k]),
                    l.samples
                        .iter()
                        .map(|s| (s.temperature_c, s.strain))
                        .collect(),
                )
                .color(cr, cg, cb),
            )
            .with(
                Series::line(
                    format!("{:.0} MPa model", l.mean_stress_mpa()),
                    l.samples
                        .iter()
                        .zip(&pred)
                        .map(|(s, &e)| (s.temperature_c, e))
                        .collect(),
                )
                .color(cr, cg, cb),
            );
    }
    r.kv("material_written", a.out.display().to_string());
    r.artifact(&a.out, toml, "fitted material");
    Ok((r, Figure::single(panel)))
}

/// The model's isobaric loop, optionally against measured loops.
pub fn isobaric(a: &IsobaricArgs) -> Result<(Study, Figure)> {
    let (m, f) = model(&a.material)?;
    let stress = stress("--stress-mpa", a.stress_mpa)?;
    let n = points("--points", a.points)?;
    let loops = a
        .data
        .iter()
        .map(|p| read_loop(p))
        .collect::<Result<Vec<_>>>()?;
    let temps = || {
        loops
            .iter()
            .flat_map(|l| l.samples.iter().map(|s| s.temperature_c))
    };
    let from = temperature(
        "--from-c",
        a.from_c.unwrap_or_else(|| {
            if loops.is_empty() {
                20.0
            } else {
                temps().fold(f64::INFINITY, f64::min)
            }
        }),
    )?;
    let to = temperature(
        "--to-c",
        a.to_c.unwrap_or_else(|| {
            if loops.is_empty() {
                150.0
            } else {
                temps().fold(f64::NEG_INFINITY, f64::max)
            }
        }),
    )?;
    if to <= from {
        return super::common::refused(
            "--to-c",
            to,
            &format!(
                "must be above --from-c ({} degC)",
                super::common::quote(from)
            ),
        );
    }
    let pts = isobaric_loop(&f, stress, from, to, n);
    let mut table = Table::new("loop", &["temperature_c", "strain", "branch"]);
    for p in &pts {
        table.push(vec![
            p.temperature_c.into(),
            p.strain.into(),
            branch_name(p.branch).into(),
        ]);
    }
    let mut r = Study::new(format!("Isobaric loop at {stress} MPa"));
    r.kv("material", m.name.as_str())
        .kv("stress_mpa", stress)
        .kv("from_c", from)
        .kv("to_c", to)
        .kv("cold_strain", pts[0].strain)
        .kv("cold_strain_after_cooling", pts[pts.len() - 1].strain)
        .kv("shift_c", f.phase.cm_c_per_mpa * stress);
    if m.strain_model != smact::fiber::StrainLaw::Transformation {
        r.note(
            "this material uses the thesis mixture law; the measured Flexinol loops are fitted with \
             strain_model = \"transformation\" (see `smact fiber fit`)",
        );
    }
    let mut panel = Panel::new(
        format!("Isobaric strain-temperature loop at {stress} MPa"),
        "temperature_C",
        "strain (-)",
    )
    .with(
        Series::line(
            format!("heating, {stress} MPa"),
            pts.iter()
                .filter(|p| p.branch == Branch::Heating)
                .map(|p| (p.temperature_c, p.strain))
                .collect(),
        )
        .color(214, 39, 40),
    )
    .with(
        Series::dashed(
            format!("cooling, {stress} MPa"),
            pts.iter()
                .filter(|p| p.branch == Branch::Cooling)
                .map(|p| (p.temperature_c, p.strain))
                .collect(),
        )
        .color(31, 119, 180),
    );
    if !loops.is_empty() {
        let mut rms = Table::new(
            "data_rms",
            &[
                "file",
                "stress_mpa",
                "heating_rms_strain",
                "cooling_rms_strain",
            ],
        );
        for (k, l) in loops.iter().enumerate() {
            let name = file_label(l);
            let [h, c] = l.branch_rms(&predict(&f, l));
            r.kv(&format!("rms_heating_strain@{name}"), h)
                .kv(&format!("rms_cooling_strain@{name}"), c);
            rms.push(vec![
                name.as_str().into(),
                l.mean_stress_mpa().into(),
                h.into(),
                c.into(),
            ]);
            let (cr, cg, cb) = loop_color(k + 2);
            panel = panel.with(
                Series::points(
                    format!("{name} ({:.0} MPa)", l.mean_stress_mpa()),
                    l.samples
                        .iter()
                        .map(|s| (s.temperature_c, s.strain))
                        .collect(),
                )
                .color(cr, cg, cb),
            );
        }
        r.tables.push(rms);
        r.note(
            "each measured loop is compared with the model at its own mean stress, along its own \
             temperature sequence; the drawn model loop is at --stress-mpa",
        );
    }
    r.tables.push(table);
    Ok((r, Figure::single(panel)))
}
