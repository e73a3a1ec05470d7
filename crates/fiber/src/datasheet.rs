//! The Flexinol datasheet, regenerated from the model (docs/MODEL-wire.md).
//!
//! Dynalloy publishes, per standard diameter, the resistance per length, the
//! pull force at the recommended stress (172 MPa), the "approximate current
//! for 1 second contraction" and the cooling time of its 70 C (LT) and 90 C
//! (HT) wires in still air. [`flexinol_table`] holds those numbers (from
//! `data/flexinol.toml`, each with its source), and [`regenerate`] computes
//! the same figures from a [`Material`] alone, so the two can be compared:
//!
//! * `resistance_ohm_per_m`: the Austenite resistance per metre (the
//!   datasheet's values match 100 micro-ohm cm, the Austenite resistivity);
//! * `pull_force_n`: the stress times the cross-section;
//! * `current_1s_a`: the constant current that takes the wire from ambient
//!   (fully Martensite, under the stress) to 95 % Austenite (`Rm = 0.05`) in
//!   exactly 1 s, latent heat included (bisection on the current, each trial
//!   a time-domain run of [`FiberModel::step_stress`]);
//! * `cooling_time_s`: from that contracted state, current off, still under
//!   the stress, the time until the wire is back to 95 % Martensite
//!   (`Rm = 0.95`). The datasheet says only "static air, room temperature"
//!   (the definition is ours, stated with the comparison).
//!
//! Crossing times are interpolated linearly between steps of at most 1/4000
//! of the time being measured, so they are accurate to about 1e-4 relative.

use serde::Deserialize;

use crate::error::FiberError;
use crate::fiber::FiberModel;
use crate::material::Material;
use crate::range::Range;

/// The stresses a datasheet row is regenerated at, MPa: 0 to 1000 (Dynalloy
/// rates its wire at 172 MPa; well beyond, the wire yields and the rated
/// times mean nothing). The one rule of `regenerate` and of the CLI's
/// `fiber datasheet --stress-mpa`.
pub const STRESS_RANGE_MPA: Range =
    Range::new(0.0, 1000.0, "MPa", "Dynalloy rates its wire at 172 MPa");

/// The datasheet file, embedded.
pub const FLEXINOL_TOML: &str = include_str!("../data/flexinol.toml");

/// One row of Dynalloy's table.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
pub struct DatasheetRow {
    /// Nominal diameter, um.
    pub diameter_um: u32,
    /// Resistance per metre, ohm/m (datasheet ohm/inch converted).
    pub resistance_ohm_per_m: f64,
    /// Pull force at 172 MPa, N.
    pub pull_force_n: f64,
    /// Approximate current for a 1 s contraction, A.
    pub current_1s_a: f64,
    /// Cooling time of the 70 C (LT) wire, s.
    pub cooling_lt_s: f64,
    /// Cooling time of the 90 C (HT) wire, s.
    pub cooling_ht_s: f64,
}

#[derive(Deserialize)]
struct File {
    wire: Vec<DatasheetRow>,
}

/// Dynalloy's Flexinol table, smallest diameter first.
///
/// ```
/// let t = smact_fiber::datasheet::flexinol_table();
/// assert_eq!(t.len(), 12);
/// assert_eq!(t[4].diameter_um, 100);
/// assert_eq!(t[4].current_1s_a, 0.20);
/// ```
pub fn flexinol_table() -> Vec<DatasheetRow> {
    let f: File = toml::from_str(FLEXINOL_TOML).expect("the embedded datasheet parses");
    f.wire
}

/// The model's datasheet figures for one wire.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModelRow {
    /// Wire diameter, mm.
    pub diameter_mm: f64,
    /// Austenite resistance per metre, ohm/m.
    pub resistance_ohm_per_m: f64,
    /// Martensite resistance per metre, ohm/m.
    pub resistance_martensite_ohm_per_m: f64,
    /// Pull force at the stress, N.
    pub pull_force_n: f64,
    /// Current completing the contraction in 1 s, A.
    pub current_1s_a: f64,
    /// Cooling time back to 95 % Martensite, s.
    pub cooling_time_s: f64,
}

/// Fraction that counts as contracted (95 % Austenite).
pub const CONTRACTED_RM: f64 = 0.05;
/// Fraction that counts as cooled (95 % Martensite).
pub const COOLED_RM: f64 = 0.95;

/// Time for a dead-loaded fiber in `state` to reach `target` Martensite
/// fraction at a constant current, s (`None` if not within `limit_s`), and
/// the state then.
fn time_to_fraction(
    f: &FiberModel,
    mut s: crate::FiberState,
    current_a: f64,
    stress_mpa: f64,
    target: f64,
    dt: f64,
    limit_s: f64,
) -> Option<(f64, crate::FiberState)> {
    let falling = s.phase.rm > target;
    let steps = (limit_s / dt).ceil() as u64;
    let k = f.thermal.prepare(dt);
    for n in 0..steps {
        let before = s.phase.rm;
        f.step_stress_prepared(&mut s, current_a, &k, stress_mpa);
        let after = s.phase.rm;
        let crossed = if falling {
            after <= target
        } else {
            after >= target
        };
        if crossed {
            let frac = if after != before {
                (target - before) / (after - before)
            } else {
                1.0
            };
            return Some(((n as f64 + frac) * dt, s));
        }
    }
    None
}

/// The datasheet figures of `material` under `stress_mpa` (Dynalloy's
/// definitions, see the module docs).
///
/// ```
/// let m = smact_fiber::Material::preset("flexinol-lt-100um").unwrap();
/// let row = smact_fiber::datasheet::regenerate(&m, 172.0).unwrap();
/// assert!(row.current_1s_a > 0.1 && row.current_1s_a < 0.3);
/// ```
pub fn regenerate(material: &Material, stress_mpa: f64) -> Result<ModelRow, FiberError> {
    STRESS_RANGE_MPA.check("stress_mpa", stress_mpa, FiberError::invalid)?;
    let f = FiberModel::new(material)?;
    let mut rest = f.rest_state();
    f.settle_stress(&mut rest, stress_mpa);
    if rest.phase.rm < COOLED_RM {
        return Err(FiberError::Unreachable {
            what: "datasheet figures".into(),
            detail: format!(
                "at ambient ({} C) under {stress_mpa} MPa the wire is only {:.0} % Martensite, \
                 so it has no contraction to time",
                material.ambient_c,
                100.0 * rest.phase.rm
            ),
        });
    }
    let dt = 1.0 / 4000.0;
    let contract = |i: f64| time_to_fraction(&f, rest, i, stress_mpa, CONTRACTED_RM, dt, 2.0);
    // Bracket the current: a small one takes longer than 1 s, grow it until
    // the contraction takes less.
    let (mut lo, mut hi) = (0.0f64, 1e-3f64);
    while contract(hi).is_none_or(|(t, _)| t > 1.0) {
        lo = hi;
        hi *= 2.0;
        if hi > 1e4 {
            return Err(FiberError::Unreachable {
                what: "1 s contraction".into(),
                detail: "no current up to 10 kA contracts the wire in 1 s".into(),
            });
        }
    }
    // Then bisect to 1e-7 of the bracket's top (within 2e-7 of the current:
    // the top is at most twice it).
    let Ok(bracket) = smact_root::bisect_by(
        |i| Ok::<_, std::convert::Infallible>(contract(i).is_some_and(|(t, _)| t <= 1.0)),
        lo,
        hi,
        1e-7 * hi,
    );
    let current = bracket.mid();
    let (_, hot) = contract(current).ok_or_else(|| FiberError::Unreachable {
        what: "1 s contraction".into(),
        detail: "the bisection lost its bracket".into(),
    })?;
    // Cooling: a first run with a coarse step finds the scale, a second
    // measures with 1/4000 of it.
    let coarse = time_to_fraction(&f, hot, 0.0, stress_mpa, COOLED_RM, 1e-2, 1e4)
        .map(|(t, _)| t)
        .ok_or_else(|| FiberError::Unreachable {
            what: "cooling time".into(),
            detail: format!(
                "the wire does not return to {:.0} % Martensite within 10^4 s at ambient {} C",
                100.0 * COOLED_RM,
                material.ambient_c
            ),
        })?;
    let fine_dt = (coarse / 4000.0).max(1e-6);
    let cooling = time_to_fraction(
        &f,
        hot,
        0.0,
        stress_mpa,
        COOLED_RM,
        fine_dt,
        2.0 * coarse + 1.0,
    )
    .map_or(coarse, |(t, _)| t);
    Ok(ModelRow {
        diameter_mm: material.diameter_mm,
        resistance_ohm_per_m: material.resistance_austenite_ohm_per_m(),
        resistance_martensite_ohm_per_m: material.resistance_martensite_ohm_per_m(),
        pull_force_n: stress_mpa * material.area_mm2(),
        current_1s_a: current,
        cooling_time_s: cooling,
    })
}

/// One diameter of the comparison: the model's figures beside Dynalloy's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ComparisonRow {
    /// Dynalloy's row.
    pub datasheet: DatasheetRow,
    /// Cooling time of the grade compared, from the datasheet, s.
    pub datasheet_cooling_s: f64,
    /// The model's figures.
    pub model: ModelRow,
}

impl ComparisonRow {
    /// Model current over the datasheet's.
    pub fn current_ratio(&self) -> f64 {
        self.model.current_1s_a / self.datasheet.current_1s_a
    }
    /// Model cooling time over the datasheet's.
    pub fn cooling_ratio(&self) -> f64 {
        self.model.cooling_time_s / self.datasheet_cooling_s
    }
}

/// The whole table regenerated for `material` drawn to every standard
/// diameter (with [`Material::with_diameter`]; a `flexinol-*` preset is
/// rebuilt per diameter, which is the same wire), compared with the cooling
/// times of the datasheet's `lt` (As below 80 C at 172 MPa) or `ht` grade.
///
/// ```
/// let m = smact_fiber::Material::preset("flexinol-ht").unwrap();
/// let rows = smact_fiber::datasheet::compare(&m, 172.0).unwrap();
/// assert_eq!(rows.len(), 12);
/// ```
pub fn compare(material: &Material, stress_mpa: f64) -> Result<Vec<ComparisonRow>, FiberError> {
    // The grade whose cooling column applies: LT wire starts at 70 C under
    // 172 MPa, HT at 90 C; split at 80 C.
    let as_loaded = material.as_c + material.cm_c_per_mpa * 172.0;
    let ht = as_loaded >= 80.0;
    flexinol_table()
        .into_iter()
        .map(|row| {
            let d = crate::material::flexinol_diameter_mm(row.diameter_um)
                .expect("the table lists standard diameters");
            let wire = material.with_diameter(d);
            Ok(ComparisonRow {
                datasheet: row,
                datasheet_cooling_s: if ht {
                    row.cooling_ht_s
                } else {
                    row.cooling_lt_s
                },
                model: regenerate(&wire, stress_mpa)?,
            })
        })
        .collect()
}
