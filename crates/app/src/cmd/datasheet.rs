//! `smact fiber datasheet`: Dynalloy's Flexinol table regenerated from a
//! material (docs/MODEL-wire.md, section 5): resistance, pull force, the
//! current for a 1 s contraction and the cooling time, per standard diameter,
//! beside the datasheet's numbers.

#[allow(unused_imports)]
use crate::prelude::*;
use smact::fiber::datasheet::{CONTRACTED_RM, COOLED_RM, compare};
use smact_plot::{Figure, Panel, Series};

use super::common::{load_material, quote};
use crate::output::OutputArgs;
use crate::study::{Study, Table, Value};

/// Arguments of `smact fiber datasheet`.
#[derive(Debug, Clone, clap::Args)]
pub struct DatasheetArgs {
    /// Material (preset name or TOML file), drawn to every standard diameter.
    #[arg(long, default_value = "flexinol-lt")]
    pub material: String,
    /// Stress the wire carries while heating and cooling, MPa (Dynalloy's recommended 172).
    #[arg(long, default_value_t = 172.0)]
    pub stress_mpa: f64,
    /// Output format and files.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// The report and figure of `smact fiber datasheet`.
pub fn datasheet(a: &DatasheetArgs) -> Result<(Study, Figure)> {
    // The library's range of a datasheet's stress (`datasheet::regenerate`'s),
    // checked first and under the flag's name.
    let stress = smact::fiber::datasheet::STRESS_RANGE_MPA.check(
        "--stress-mpa",
        a.stress_mpa,
        smact::fiber::FiberError::invalid,
    )?;
    let m = load_material(&a.material)?;
    let rows = compare(&m, stress)
        .with_context(|| format!("the datasheet at --stress-mpa {}", quote(stress)))?;
    let mut t = Table::new(
        "datasheet",
        &[
            "diameter_um",
            "diameter_mm",
            "resistance_ohm_per_m",
            "resistance_martensite_ohm_per_m",
            "datasheet_resistance_ohm_per_m",
            "pull_force_n",
            "datasheet_pull_force_n",
            "current_1s_a",
            "datasheet_current_1s_a",
            "current_ratio",
            "cooling_time_s",
            "datasheet_cooling_time_s",
            "cooling_ratio",
        ],
    );
    for r in &rows {
        t.push(vec![
            Value::from(r.datasheet.diameter_um),
            r.model.diameter_mm.into(),
            r.model.resistance_ohm_per_m.into(),
            r.model.resistance_martensite_ohm_per_m.into(),
            r.datasheet.resistance_ohm_per_m.into(),
            r.model.pull_force_n.into(),
            r.datasheet.pull_force_n.into(),
            r.model.current_1s_a.into(),
            r.datasheet.current_1s_a.into(),
            r.current_ratio().into(),
            r.model.cooling_time_s.into(),
            r.datasheet_cooling_s.into(),
            r.cooling_ratio().into(),
        ]);
    }
    let worst_current = rows
        .iter()
        .map(|r| (r.current_ratio() - 1.0).abs())
        .fold(0.0f64, f64::max);
    let worst_cooling = rows
        .iter()
        .map(|r| {
            let q = r.cooling_ratio();
            q.max(1.0 / q)
        })
        .fold(0.0f64, f64::max);
    let mut r = Study::new(format!(
        "Flexinol datasheet regenerated from {} at {stress} MPa",
        m.name
    ));
    r.kv("material", m.name.as_str())
        .kv("stress_mpa", stress)
        .kv("ambient_c", m.ambient_c)
        .kv("worst_current_error", worst_current)
        .kv("worst_cooling_factor", worst_cooling);
    r.tables.push(t);
    r.note(format!(
        "current_1s_a: the constant current taking the wire from ambient (fully Martensite) to \
         {:.0} % Austenite (Rm = {CONTRACTED_RM}) in 1 s under the stress, latent heat included; \
         cooling_time_s: from there, current off, until {:.0} % Martensite (Rm = {COOLED_RM}).",
        100.0 * (1.0 - CONTRACTED_RM),
        100.0 * COOLED_RM
    ));
    r.note(
        "Datasheet: Dynalloy, Technical Characteristics of Flexinol Actuator Wires (F1140); \
         each value's source is in crates/fiber/data/flexinol.toml. Where and why the model \
         departs (thick-wire currents below the adiabatic minimum, the 25 um cooling): \
         docs/MODEL-wire.md.",
    );
    let um = |r: &smact::fiber::datasheet::ComparisonRow| r.datasheet.diameter_um as f64;
    let current = Panel::new("Current for a 1 s contraction", "diameter_um", "current_A")
        .with(Series::line(
            "model",
            rows.iter().map(|r| (um(r), r.model.current_1s_a)).collect(),
        ))
        .with(Series::points(
            "Dynalloy",
            rows.iter()
                .map(|r| (um(r), r.datasheet.current_1s_a))
                .collect(),
        ))
        .log_y();
    let cooling = Panel::new("Cooling time", "diameter_um", "cooling_time_s")
        .with(Series::line(
            "model",
            rows.iter()
                .map(|r| (um(r), r.model.cooling_time_s))
                .collect(),
        ))
        .with(Series::points(
            "Dynalloy",
            rows.iter()
                .map(|r| (um(r), r.datasheet_cooling_s))
                .collect(),
        ))
        .log_y();
    Ok((
        r,
        Figure::row(
            format!("{} against the Flexinol datasheet", m.name),
            vec![current, cooling],
        ),
    ))
}
