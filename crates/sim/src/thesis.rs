//! The thesis's open-loop experiments on the prototype antagonistic pair
//! (Section 4.4, Fig. 4.8-4.9): 50 ms pulses from 4.2 A to 7.8 A in 0.3 A
//! steps, and 7.8 A pulses lasting 20 ms to 65 ms, with the fitted thermal
//! constants C = 2120 and a = 2.0 and a 6 mm pre-stretch.
//!
//! The scenarios are the files `examples/prototype-pulse-amplitude.toml` and
//! `examples/prototype-pulse-width.toml` (compiled in), so the command line
//! and this module run exactly the same thing.
//!
//! **Thermal reading.** Read literally (fibers starting at the 25 C ambient)
//! no pulse of the family heats a fiber above 68 C, far below As = 87.5 C,
//! and nothing moves. The example scenarios assume the fibers start warm, at
//! 80 C ([`ThermalReading::WarmStart`]); [`ThermalReading::Literal`] runs the
//! same scenarios from ambient. See docs/MODEL-sim.md.
//!
//! ```no_run
//! use smact_sim::thesis::{pulse_amplitude_family, ThermalReading};
//! let fam = pulse_amplitude_family(ThermalReading::WarmStart)?;
//! assert_eq!(fam.curves.len(), 13);
//! # Ok::<(), smact_sim::SimError>(())
//! ```

use crate::engine::Simulator;
use crate::error::SimError;
use crate::record::{Recorder, RunSummary, Sample};
use crate::scenario::ScenarioDoc;

/// The amplitude sweep of Fig. 4.8 (left) / 4.9, as TOML.
pub const AMPLITUDE_SCENARIO: &str =
    include_str!("../../../examples/prototype-pulse-amplitude.toml");
/// The width sweep of Fig. 4.8 (right), as TOML.
pub const WIDTH_SCENARIO: &str = include_str!("../../../examples/prototype-pulse-width.toml");

/// Initial fiber temperature of the warm-start reading, degC.
pub const WARM_START_C: f64 = 80.0;

/// How the thesis's thermal data are read (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ThermalReading {
    /// Fibers start at 80 C (the example scenarios as shipped).
    WarmStart,
    /// Fibers start at the 25 C ambient: the thesis's numbers taken literally.
    Literal,
}

impl ThermalReading {
    /// Short label for legends and tables.
    pub fn label(&self) -> &'static str {
        match self {
            ThermalReading::WarmStart => "warm start (fibers at 80 C)",
            ThermalReading::Literal => "literal (fibers at 25 C)",
        }
    }
}

/// One curve of a family: the response to one value of the swept field.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    /// Value of the swept field (A or s).
    pub value: f64,
    /// Legend label with unit (`5.1 A`, `35 ms`).
    pub label: String,
    /// Times, s.
    pub time_s: Vec<f64>,
    /// Contraction of the driven actuator, mm.
    pub contraction_mm: Vec<f64>,
    /// Fiber temperature of the driven actuator, degC.
    pub temperature_c: Vec<f64>,
    /// Martensite fraction of the driven actuator.
    pub rm: Vec<f64>,
    /// Summary figures of the run.
    pub summary: RunSummary,
}

/// A family of responses over one swept field.
#[derive(Clone, Debug, PartialEq)]
pub struct Family {
    /// Title (which experiment, which reading).
    pub title: String,
    /// Dotted key of the swept field.
    pub key: String,
    /// The reading used.
    pub reading: ThermalReading,
    /// One curve per value.
    pub curves: Vec<Curve>,
}

/// Runs every scenario of a sweep document (after `overrides`, `KEY=VALUE`)
/// and collects stroke-versus-time curves of the driven actuator.
pub fn run_family(
    text: &str,
    overrides: &[String],
    reading: ThermalReading,
) -> Result<Family, SimError> {
    let mut doc = ScenarioDoc::parse(text)?;
    if reading == ThermalReading::Literal {
        doc.remove("actuator.initial_temperature_c");
    }
    for o in overrides {
        doc.set_assignment(o)?;
    }
    let base = doc.scenario()?;
    let key = base
        .sweep
        .as_ref()
        .map(|s| s.key.clone())
        .unwrap_or_default();
    let mut curves = Vec::new();
    for (value, scenario) in doc.expand_sweep()? {
        let sim = Simulator::new(&scenario)?;
        let mut rec = Recorder::new(scenario.output.every, sim.steps());
        let summary = sim.run(&mut rec)?;
        let v = value.unwrap_or(f64::NAN);
        let label = if key.ends_with("_s") {
            format!("{} ms", round3(v * 1e3))
        } else if key.ends_with("_a") {
            format!("{} A", round3(v))
        } else {
            format!("{}", round3(v))
        };
        let col = |f: fn(&Sample) -> f64| rec.samples.iter().map(f).collect::<Vec<f64>>();
        curves.push(Curve {
            value: v,
            label,
            time_s: col(|s| s.time_s),
            contraction_mm: col(|s| s.actuators[0].contraction_mm),
            temperature_c: col(|s| s.actuators[0].temperature_c),
            rm: col(|s| s.actuators[0].rm),
            summary,
        });
    }
    Ok(Family {
        title: format!("{} ({})", base.description, reading.label()),
        key,
        reading,
        curves,
    })
}

fn round3(v: f64) -> f64 {
    (v * 1e3).round() / 1e3
}

/// Fig. 4.8 (left) / 4.9: 50 ms pulses, 4.2 A to 7.8 A in 0.3 A steps (13 curves).
pub fn pulse_amplitude_family(reading: ThermalReading) -> Result<Family, SimError> {
    run_family(AMPLITUDE_SCENARIO, &[], reading)
}

/// Fig. 4.8 (right): 7.8 A pulses lasting 20 ms to 65 ms in 5 ms steps (10 curves).
pub fn pulse_width_family(reading: ThermalReading) -> Result<Family, SimError> {
    run_family(WIDTH_SCENARIO, &[], reading)
}

/// One pulse response of the prototype pair (the amplitude scenario without
/// its sweep, at `amplitude_a` and `width_s`): its kept samples and summary.
pub fn prototype_pulse(
    amplitude_a: f64,
    width_s: f64,
    reading: ThermalReading,
) -> Result<(Vec<Sample>, RunSummary), SimError> {
    let mut doc = ScenarioDoc::parse(AMPLITUDE_SCENARIO)?;
    doc.remove("sweep");
    if reading == ThermalReading::Literal {
        doc.remove("actuator.initial_temperature_c");
    }
    doc.set("input.amplitude_a", toml::Value::Float(amplitude_a))?;
    doc.set("input.width_s", toml::Value::Float(width_s))?;
    let scenario = doc.scenario()?;
    let sim = Simulator::new(&scenario)?;
    let mut rec = Recorder::new(scenario.output.every, sim.steps());
    let summary = sim.run(&mut rec)?;
    Ok((rec.samples, summary))
}
