//! Helpers shared by the commands: loading inputs and validating numbers at
//! the edge, with messages that name the flag, the value and what is allowed.

use std::path::Path;

#[allow(unused_imports)]
use crate::prelude::*;
use smact::actuator::{ActuatorSpec, MaterialChoice};
use smact::fiber::{Material, PRESET_NAMES};
use smact::sim::{ActuatorConfig, LoadConfig, Scenario};

use crate::study::Study;

/// A material from a preset name or a TOML file path.
pub fn load_material(spec: &str) -> Result<Material> {
    if let Ok(m) = Material::preset(spec) {
        return Ok(m);
    }
    let path = Path::new(spec);
    if !path.exists() {
        bail!(
            "material '{spec}' is neither a preset ({}) nor an existing file",
            PRESET_NAMES.join(", ")
        );
    }
    load_material_file(path)
}

/// A material from a TOML file; errors name the file.
pub fn load_material_file(path: &Path) -> Result<Material> {
    let text = crate::error::read_text(path)?;
    Material::from_toml_str(&text)
        .map_err(|e| AppError::from(e).in_file(format!("material file {}", path.display())))
}

/// The `--material` flag's material (a preset name or a TOML file); errors
/// name the flag.
pub fn material_flag(spec: &str) -> Result<Material> {
    load_material(spec).with_context(|| format!("--material {spec}"))
}

/// `--material NAME|FILE` and `--diameter-mm D`: the fiber of every command
/// that builds woven actuators (flattened into its arguments). One rule,
/// [`MaterialArgs::apply`]: the material replaces the actuator's own, and the
/// wire keeps the actuator's fiber diameter unless `--diameter-mm` redraws it.
#[derive(Debug, Clone, Default, clap::Args, serde::Serialize, serde::Deserialize)]
pub struct MaterialArgs {
    /// Fiber material: a preset (thesis-niti, thesis-niti-fitted, ...) or a material
    /// TOML file. Replaces the actuator's own material (simulate: every actuator of the
    /// scenario's); default: the actuator's, e.g. thesis-niti-fitted for the presets. It
    /// is drawn to the actuator's fiber diameter (or --diameter-mm).
    #[arg(long, value_name = "NAME|FILE")]
    pub material: Option<String>,
    /// Fiber diameter, mm: the material redrawn to it (Material::with_diameter: same
    /// resistivity, resistance per metre ~ 1/d^2; fitted thermal constants carried by
    /// Eq. 3.3's trend). Default: the actuator's fiber_diameter_mm.
    #[arg(long = "diameter-mm", value_name = "D")]
    pub diameter_mm: Option<f64>,
}

impl MaterialArgs {
    /// True if either flag is given.
    pub fn given(&self) -> bool {
        self.material.is_some() || self.diameter_mm.is_some()
    }

    /// `--material` as an actuator's material choice (a preset stays a name,
    /// a file becomes an inline material).
    pub fn choice(&self) -> Result<Option<MaterialChoice>> {
        let Some(name) = &self.material else {
            return Ok(None);
        };
        let m = material_flag(name)?;
        Ok(Some(if Material::preset(name).is_ok() {
            MaterialChoice::Preset(name.clone())
        } else {
            MaterialChoice::Inline(Box::new(m))
        }))
    }

    /// `--diameter-mm`, checked.
    pub fn diameter(&self) -> Result<Option<f64>> {
        self.diameter_mm
            .map(|d| positive("--diameter-mm", d))
            .transpose()
    }

    /// Apply the flags to an actuator: `--material` replaces `spec.material`
    /// (a preset stays a name, a file becomes an inline material) and
    /// `--diameter-mm` sets `spec.fiber_diameter_mm`, to which
    /// `ActuatorSpec::fiber_material` redraws the material. The spec is
    /// validated again; errors name the flags.
    pub fn apply(&self, spec: &mut ActuatorSpec) -> Result<()> {
        if !self.given() {
            return Ok(());
        }
        if let Some(choice) = self.choice()? {
            spec.material = choice;
        }
        if let Some(d) = self.diameter()? {
            spec.fiber_diameter_mm = d;
        }
        spec.validate()
            .with_context(|| format!("actuator '{}' with {}", spec.name, self.describe()))
    }

    /// Apply the flags to a scenario's actuator config (its preset becomes an
    /// inline spec); `field` names it in errors.
    pub fn apply_to_config(&self, cfg: &mut ActuatorConfig, field: &str) -> Result<()> {
        if !self.given() {
            return Ok(());
        }
        let mut spec = cfg.spec(field)?;
        self.apply(&mut spec).with_context(|| field.to_string())?;
        cfg.preset = None;
        cfg.spec = Some(spec);
        Ok(())
    }

    /// Apply the flags to every actuator of a scenario (the driven one and
    /// an antagonist's bias actuator).
    pub fn apply_to_scenario(&self, scenario: &mut Scenario) -> Result<()> {
        self.apply_to_config(&mut scenario.actuator, "actuator")?;
        if let LoadConfig::Antagonist { actuator, .. } = &mut scenario.load {
            self.apply_to_config(actuator, "load.actuator")?;
        }
        Ok(())
    }

    /// The flags given, for messages.
    fn describe(&self) -> String {
        let mut parts = Vec::new();
        if let Some(m) = &self.material {
            parts.push(format!("--material {m}"));
        }
        if let Some(d) = self.diameter_mm {
            parts.push(format!("--diameter-mm {d}"));
        }
        parts.join(" ")
    }
}

pub use crate::format::quote;

/// The refusal of a flag's value, worded as every library range check words
/// it (`--stroke-mm = -1 is invalid: must be zero or a positive number`):
/// the flag, the value as [`quote`] shows it, and what is allowed.
pub fn refused<T>(flag: &str, value: f64, allowed: &str) -> Result<T> {
    refused_as(flag, quote(value), allowed)
}

/// [`refused`] for a value shown as it is (a count, a name).
pub fn refused_as<T>(flag: &str, value: impl std::fmt::Display, allowed: &str) -> Result<T> {
    bail!("{flag} = {value} is invalid: {allowed}")
}

/// `value` must be finite and strictly positive.
pub fn positive(flag: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        refused(flag, value, "must be a positive number")
    }
}

/// `value` must be finite and not negative.
pub fn non_negative(flag: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        refused(flag, value, "must be zero or a positive number")
    }
}

/// `value` must be finite and within `[lo, hi]`.
pub fn within(flag: &str, value: f64, lo: f64, hi: f64) -> Result<f64> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(value)
    } else {
        refused(flag, value, &format!("must be between {lo} and {hi}"))
    }
}

/// `value` must be finite.
pub fn finite(flag: &str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        refused(flag, value, "must be a finite number")
    }
}

/// Sets the count `key` of a scenario document from a flag (`--every`,
/// `--monte-carlo`): a TOML integer, saturated at `i64::MAX`, so the
/// scenario's own range check names the key and the value.
pub fn set_count(
    doc: &mut smact::sim::ScenarioDoc,
    key: &str,
    n: u64,
) -> std::result::Result<(), smact::sim::SimError> {
    doc.set(key, toml::Value::Integer(n.min(i64::MAX as u64) as i64))
}

/// Dead-load stresses any flag or argument accepts, MPa: 0 to 3000 (NiTi
/// breaks near 1500 MPa); the one range of `--stress-mpa` (but `fiber
/// datasheet`'s, the library's `datasheet::regenerate`) and of the Python
/// `stress_mpa` arguments.
pub const STRESS_RANGE_MPA: smact::fiber::Range =
    smact::fiber::Range::new(0.0, 3000.0, "MPa", "NiTi breaks near 1500 MPa");

/// The help of a `--stress-mpa` flag: `what`, its unit and
/// [`STRESS_RANGE_MPA`] (`Dead load on the fiber, MPa (0 to 3000)`).
pub fn stress_help(what: &str) -> String {
    let r = STRESS_RANGE_MPA;
    format!("{what}, {} ({} to {})", r.unit, r.lo, r.hi)
}

/// A dead-load stress flag: within [`STRESS_RANGE_MPA`]; the refusal names
/// `flag`, the value and the range.
pub fn stress(flag: &str, value: f64) -> Result<f64> {
    Ok(STRESS_RANGE_MPA.check(flag, value, smact::fiber::FiberError::invalid)?)
}

/// A Martensite fraction flag: the library's range,
/// [`smact::actuator::FRACTION_RANGE`] (the one of `Drive::fraction`); the
/// refusal names `flag`, the value and the range.
pub fn fraction(flag: &str, value: f64) -> Result<f64> {
    Ok(smact::actuator::FRACTION_RANGE.check(
        flag,
        value,
        smact::actuator::ActuatorError::invalid,
    )?)
}

/// A current flag: the simulator's rule for every current
/// ([`smact::sim::check_current`]: finite, `0 <= value <= MAX_CURRENT_A`);
/// the refusal names `flag`, the value and the range.
pub fn current(flag: &str, value: f64) -> Result<f64> {
    smact::sim::check_current(flag, value)?;
    Ok(value)
}

/// A temperature flag: the library's range,
/// [`smact::actuator::TEMPERATURE_RANGE_C`] (the one of `Drive::temperature`,
/// and of every temperature flag); the refusal names `flag`, the value and
/// the range.
pub fn temperature(flag: &str, value: f64) -> Result<f64> {
    Ok(smact::actuator::TEMPERATURE_RANGE_C.check(
        flag,
        value,
        smact::actuator::ActuatorError::invalid,
    )?)
}

/// A count flag: within `lo..=hi`; the refusal names `flag`, the count and
/// the bounds.
pub fn count(flag: &str, n: usize, lo: usize, hi: usize) -> Result<usize> {
    count_shown(flag, Some(n), n, lo, hi)
}

/// [`count`] of a number that may be no `usize` at all (`n` is `None`: a
/// negative or huge Python int), shown in the refusal as `shown`.
pub fn count_shown(
    flag: &str,
    n: Option<usize>,
    shown: impl std::fmt::Display,
    lo: usize,
    hi: usize,
) -> Result<usize> {
    match n {
        Some(n) if (lo..=hi).contains(&n) => Ok(n),
        _ => {
            let show = |n: usize| smact::fiber::range::show_count(n as f64);
            refused_as(
                flag,
                shown,
                &format!("must be between {} and {}", show(lo), show(hi)),
            )
        }
    }
}

/// Most points of a curve (`--points`): 10^5, a hundred points per pixel of
/// the widest figure. The curves are kept in memory as tables (measured
/// 2026-12-25: 10^6 points of `actuator force-stroke` took 7.6 GB as JSON,
/// of `fiber stress-strain` 2.9 GB).
pub const MAX_POINTS: usize = 100_000;

/// A count of points for a curve: at least 2, at most [`MAX_POINTS`].
pub fn points(flag: &str, n: usize) -> Result<usize> {
    count(flag, n, 2, MAX_POINTS)
}

/// `n` evenly spaced values from `a` to `b` inclusive.
pub fn linspace(a: f64, b: f64, n: usize) -> impl Iterator<Item = f64> {
    let step = if n > 1 { (b - a) / (n - 1) as f64 } else { 0.0 };
    (0..n).map(move |i| if i + 1 == n { b } else { a + step * i as f64 })
}

/// `--cycles N`: the life a design must reach. The fiber material's fatigue
/// table (docs/MODEL-life.md) sets the strain and stress limits for N
/// thermal cycles, and the expected life of each working point is reported.
#[derive(Debug, Clone, Default, clap::Args, serde::Serialize, serde::Deserialize)]
pub struct CyclesArg {
    /// Life required, thermal cycles (at least 1, at most the end of the material's
    /// fatigue table, 1e6 for Flexinol): sets the strain and stress limits for N cycles
    /// from the table (docs/MODEL-life.md). Needs a material with a [fatigue] table.
    #[arg(long, value_name = "N")]
    pub cycles: Option<f64>,
}

impl CyclesArg {
    /// The count, checked to be a finite number of at least 1.
    pub fn get(&self) -> Result<Option<f64>> {
        match self.cycles {
            Some(n) if !(n.is_finite() && n >= 1.0) => {
                refused("--cycles", n, "must be a number of cycles of at least 1")
            }
            n => Ok(n),
        }
    }

    /// The limits for the cycles asked (if any) of an actuator's material;
    /// errors name the flag.
    pub fn limits(
        &self,
        spec: &ActuatorSpec,
    ) -> Result<Option<smact::actuator::life::CycleLimits>> {
        let Some(n) = self.get()? else {
            return Ok(None);
        };
        Ok(Some(
            smact::actuator::life::cycle_limits(spec, n)
                .map_err(AppError::from)
                .with_context(|| format!("--cycles {}", quote(n)))?,
        ))
    }

    /// Reports the cycle limits in a study's summary.
    pub fn report(limits: &smact::actuator::life::CycleLimits, s: &mut Study) {
        s.kv("cycles_required", limits.cycles)
            .kv("max_fiber_strain_for_cycles", limits.max_fiber_strain())
            .kv("max_stress_mpa_for_cycles", limits.max_stress_mpa());
    }
}
