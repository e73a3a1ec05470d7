//! Scenario files: plain configuration data (serde, TOML) naming the
//! actuators, the load, the current input, the time span and the outputs,
//! with validation that names the offending field, command-line style
//! overrides (`input.amplitude_a=6.0`) and one-parameter sweeps.
//!
//! ```
//! use smact_sim::ScenarioDoc;
//! let text = r#"
//!     [actuator]
//!     preset = "thesis-prototype"
//!     [load]
//!     kind = "constant-force"
//!     force_n = 1.0
//!     [input]
//!     kind = "pulse"
//!     amplitude_a = 6.0
//!     width_s = 0.05
//!     [time]
//!     duration_s = 0.2
//!     step_s = 1e-3
//! "#;
//! let mut doc = ScenarioDoc::parse(text)?;
//! doc.set_assignment("input.amplitude_a=7.5")?;
//! let scenario = doc.scenario()?;
//! assert!(matches!(scenario.input, smact_sim::CurrentInput::Pulse { amplitude_a, .. } if amplitude_a == 7.5));
//! # Ok::<(), smact_sim::SimError>(())
//! ```

use serde::{Deserialize, Serialize};
use smact_actuator::{ActuatorModel, ActuatorSpec};

use crate::error::SimError;
use crate::input::CurrentInput;

/// The tables of a scenario document that describe a study of many runs
/// rather than a run: [`crate::monte_carlo`] and [`crate::frequency`] read
/// them; a run's [`Scenario`] is read without them.
pub const STUDY_TABLES: [&str; 2] = ["monte_carlo", "frequency_response"];

/// Most steps one run may take.
pub const MAX_STEPS: u64 = 10_000_000_000;

/// The largest number a load takes (its force in N, spring rate in N/mm,
/// damping, mass in g, prestretch in mm), and the largest external force a
/// caller may add (`external_force_n`): a tonne, a meganewton, far beyond
/// any SMA actuator, and small enough that the equilibrium's arithmetic
/// stays finite.
pub const MAX_LOAD_NUMBER: f64 = 1e6;

/// One actuator of a scenario: a preset or an inline description, with
/// optional overrides of the fiber's thermal constants and initial temperature.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActuatorConfig {
    /// Built-in actuator preset (`thesis-prototype`, ...). Give this or `spec`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset: Option<String>,
    /// An inline actuator (the keys of an actuator file). Give this or `preset`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spec: Option<ActuatorSpec>,
    /// Override of the thermal constant C (Eq. 3.3), degC/(A^2 s) (default: the material's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thermal_c_c_per_a2s: Option<f64>,
    /// Override of the thermal constant a (Eq. 3.3), 1/s (default: the
    /// material's); it replaces the material's cooling law by the thesis's
    /// linear loss `a*(T - T_inf)`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thermal_a_per_s: Option<f64>,
    /// Override of the ambient temperature the fibers cool towards, degC (default: the material's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ambient_c: Option<f64>,
    /// Override of the stress coefficient cm (Eq. 3.8), degC/MPa (default: the material's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cm_c_per_mpa: Option<f64>,
    /// Fiber temperature at t = 0, degC (default: ambient). The fibers start
    /// on the heating branch of the major loop at this temperature (cold
    /// Martensite below As), then take the load.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub initial_temperature_c: Option<f64>,
}

/// An actuator resolved for simulation.
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedActuator {
    /// Where it is in the scenario (`actuator`, `load.actuator`).
    pub field: String,
    /// Its name (the spec's).
    pub name: String,
    /// The model, with the overrides applied.
    pub model: ActuatorModel,
    /// Largest fiber strain allowed (the spec's `max_fiber_strain`).
    pub max_strain: f64,
    /// Electrical resistance of one fiber, ohm.
    pub fiber_resistance_ohm: f64,
    /// Initial fiber temperature, degC.
    pub initial_temperature_c: f64,
}

fn finite_in(field: String, v: f64, lo: f64, hi: f64, what: &str) -> Result<f64, SimError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(v)
    } else {
        Err(SimError::invalid(
            field,
            v,
            format!("must be {what} between {lo} and {hi}"),
        ))
    }
}

impl ActuatorConfig {
    /// A built-in preset with no overrides.
    pub fn preset(name: &str) -> Self {
        ActuatorConfig {
            preset: Some(name.to_string()),
            ..Default::default()
        }
    }

    /// The actuator spec this config names.
    pub fn spec(&self, field: &str) -> Result<ActuatorSpec, SimError> {
        let wrap = |e: smact_actuator::ActuatorError| SimError::Actuator {
            field: field.to_string(),
            message: e.to_string(),
        };
        match (&self.preset, &self.spec) {
            (Some(p), None) => ActuatorSpec::preset(p).map_err(|e| SimError::Actuator {
                field: format!("{field}.preset"),
                message: e.to_string(),
            }),
            (None, Some(s)) => {
                s.validate().map_err(wrap)?;
                Ok(s.clone())
            }
            (Some(_), Some(_)) => Err(SimError::invalid(
                format!("{field}.preset"),
                "(both)",
                "give either preset or spec, not both",
            )),
            (None, None) => Err(SimError::invalid(
                format!("{field}.preset"),
                "(missing)",
                format!(
                    "give a preset ({}) or an inline spec",
                    smact_actuator::PRESET_NAMES.join(", ")
                ),
            )),
        }
    }

    /// Validates and resolves the actuator; errors name fields under `field`.
    pub fn resolve(&self, field: &str) -> Result<ResolvedActuator, SimError> {
        let spec = self.spec(field)?;
        let wrap = |e: smact_actuator::ActuatorError| SimError::Actuator {
            field: field.to_string(),
            message: e.to_string(),
        };
        let mut model = ActuatorModel::new(&spec).map_err(wrap)?;
        let th = &mut model.fiber.thermal;
        if let Some(c) = self.thermal_c_c_per_a2s {
            *th = th.with_dissipation(finite_in(
                format!("{field}.thermal_c_c_per_a2s"),
                c,
                1e-9,
                1e12,
                "a positive number",
            )?);
        }
        if let Some(a) = self.thermal_a_per_s {
            *th = th.with_linear_loss(finite_in(
                format!("{field}.thermal_a_per_s"),
                a,
                1e-9,
                1e9,
                "a positive number",
            )?);
        }
        if let Some(t) = self.ambient_c {
            th.ambient_c = finite_in(
                format!("{field}.ambient_c"),
                t,
                -273.0,
                1000.0,
                "a temperature in degC",
            )?;
        }
        if let Some(cm) = self.cm_c_per_mpa {
            model.fiber.phase.cm_c_per_mpa = finite_in(
                format!("{field}.cm_c_per_mpa"),
                cm,
                0.0,
                1.0,
                "a coefficient in degC/MPa",
            )?;
        }
        let initial = match self.initial_temperature_c {
            Some(t) => finite_in(
                format!("{field}.initial_temperature_c"),
                t,
                -273.0,
                1000.0,
                "a temperature in degC",
            )?,
            None => model.fiber.thermal.ambient_c,
        };
        let fiber_resistance_ohm = model.fiber_resistance_ohm();
        Ok(ResolvedActuator {
            field: field.to_string(),
            name: spec.name.clone(),
            model,
            max_strain: spec.max_fiber_strain,
            fiber_resistance_ohm,
            initial_temperature_c: initial,
        })
    }
}

/// What the driven actuator pulls against. Forces pull the actuator longer
/// (they are positive when they extend it); the stroke `x` is the
/// actuator's extension from its fully contracted length (thesis Eq. 4.8).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum LoadConfig {
    /// Nothing: the actuator pulls on nothing.
    None,
    /// A dead weight: constant force.
    ConstantForce {
        /// Force, N.
        force_n: f64,
    },
    /// A linear spring with preload, such as the preloading springs between
    /// the disks (thesis Chapter 4, left out of the thesis's model), plus an
    /// optional constant force: `F(x) = force_n + max(0, preload_n - stiffness_n_per_mm * x)`.
    Spring {
        /// Spring rate, N/mm.
        stiffness_n_per_mm: f64,
        /// Spring force when the actuator is fully contracted (stroke 0), N;
        /// it falls by `stiffness_n_per_mm` per mm of stroke, down to zero.
        preload_n: f64,
        /// An extra constant force, N (default 0).
        #[serde(default)]
        force_n: f64,
    },
    /// A second actuator in an antagonistic pair (thesis Fig. 4.7). The two
    /// pull against each other with a fixed total length: the driven one's
    /// stroke plus the bias one's stays `prestretch_mm + bias_stroke_mm`.
    Antagonist {
        /// The bias (unheated) actuator.
        actuator: Box<ActuatorConfig>,
        /// Stroke to which the driven actuator was stretched in cold
        /// Martensite (by the antagonist, in the previous cycle), mm; its
        /// fibers remember it. Thesis: 6 mm.
        prestretch_mm: f64,
        /// Stroke of the bias actuator at assembly, mm (default 0: fully
        /// contracted, as its own last heating left it).
        #[serde(default)]
        bias_stroke_mm: f64,
    },
}

/// A moving mass and a viscous damper at the actuator's free end (or the
/// pair's joint). Without it the motion is quasi-static.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DynamicsConfig {
    /// Effective moving mass, g.
    pub mass_g: f64,
    /// Viscous damping, N s/mm (default 0).
    #[serde(default)]
    pub damping_n_s_per_mm: f64,
}

/// Time span and step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeConfig {
    /// Length of the run, s.
    pub duration_s: f64,
    /// Time step, s (the last step is shortened to end at `duration_s`).
    pub step_s: f64,
}

/// What to output.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputConfig {
    /// Keep every n-th step in the time series (default 1: all). The first
    /// and the last step are always kept. The summary figures use every step.
    #[serde(default = "default_every")]
    pub every: u64,
    /// Contraction that counts as motion for the lag, mm (default 0.01).
    #[serde(default = "default_threshold")]
    pub motion_threshold_mm: f64,
    /// Settling band, as a fraction of the peak contraction (default 0.02).
    #[serde(default = "default_band")]
    pub settling_band: f64,
}

fn default_every() -> u64 {
    1
}
fn default_threshold() -> f64 {
    0.01
}
fn default_band() -> f64 {
    0.02
}

impl Default for OutputConfig {
    fn default() -> Self {
        OutputConfig {
            every: 1,
            motion_threshold_mm: 0.01,
            settling_band: 0.02,
        }
    }
}

/// A sweep over one scenario field: the same scenario run once per value.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepConfig {
    /// Dotted key of the field to vary (`input.amplitude_a`).
    pub key: String,
    /// The values; or give `from`, `to` and `step`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub values: Option<Vec<f64>>,
    /// First value.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub from: Option<f64>,
    /// Last value (included when the steps land on it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub to: Option<f64>,
    /// Increment.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step: Option<f64>,
}

impl SweepConfig {
    /// The list of values, validated (at most 1000).
    pub fn values(&self) -> Result<Vec<f64>, SimError> {
        // A sweep varies the physics or the time grid of one run; the
        // study's own tables are no field to sweep (`monte_carlo.runs` was
        // swept as a run count 4.2 ... 7.8, silently).
        let top = self.key.split('.').next().unwrap_or("");
        if ["sweep", "name", "description"].contains(&top) || STUDY_TABLES.contains(&top) {
            return Err(SimError::invalid(
                "sweep.key",
                &self.key,
                "cannot be swept: sweep an actuator, load, input, dynamics, time or output field",
            ));
        }
        let v = match (&self.values, self.from, self.to, self.step) {
            (Some(v), None, None, None) => v.clone(),
            (None, Some(a), Some(b), Some(s)) => {
                if !(a.is_finite()
                    && b.is_finite()
                    && s.is_finite()
                    && s != 0.0
                    && (b - a) / s >= 0.0)
                {
                    return Err(SimError::invalid(
                        "sweep.step",
                        s,
                        format!("must be a non-zero number that goes from {a} towards {b}"),
                    ));
                }
                let n = ((b - a) / s + 1e-9).floor() as u64 + 1;
                if n > 1000 {
                    return Err(SimError::invalid(
                        "sweep.step",
                        s,
                        format!("gives {n} values, more than 1000"),
                    ));
                }
                // Round to 12 significant digits so 4.2 + 3*0.3 prints as 5.1.
                (0..n).map(|k| round12(a + k as f64 * s)).collect()
            }
            _ => {
                return Err(SimError::invalid(
                    "sweep.values",
                    "(missing)",
                    "give either values or from, to and step",
                ));
            }
        };
        if v.is_empty() || v.len() > 1000 {
            return Err(SimError::invalid(
                "sweep.values",
                format!("{} values", v.len()),
                "give 1 to 1000 values",
            ));
        }
        if let Some(bad) = v.iter().find(|x| !x.is_finite()) {
            return Err(SimError::invalid(
                "sweep.values",
                bad,
                "must be finite numbers",
            ));
        }
        Ok(v)
    }
}

fn round12(x: f64) -> f64 {
    if x == 0.0 {
        return 0.0;
    }
    let mag = 10f64.powi(11 - x.abs().log10().floor() as i32);
    (x * mag).round() / mag
}

/// A scenario: everything one simulation needs. Every field is a TOML key.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Short name (default empty).
    #[serde(default)]
    pub name: String,
    /// Free text (default empty).
    #[serde(default)]
    pub description: String,
    /// The driven actuator (the one the input heats).
    pub actuator: ActuatorConfig,
    /// What it pulls against (default: nothing).
    #[serde(default = "default_load")]
    pub load: LoadConfig,
    /// Supply current into the driven actuator.
    pub input: CurrentInput,
    /// Time span and step.
    pub time: TimeConfig,
    /// Mass and damper (default: none, quasi-static).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dynamics: Option<DynamicsConfig>,
    /// Output options.
    #[serde(default)]
    pub output: OutputConfig,
    /// A sweep over one field (used by the caller; a single run ignores it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sweep: Option<SweepConfig>,
}

fn default_load() -> LoadConfig {
    LoadConfig::None
}

/// The run's time grid: the end of step `k` of a run of `steps` steps of
/// `step_s` is `k * step_s`, except that the last step ends at `duration_s`.
#[inline]
/// Steps of a run of `duration_s` in steps of `step_s` (the last one
/// shortened to end at `duration_s`; at least one).
pub(crate) fn step_count(duration_s: f64, step_s: f64) -> u64 {
    let n = (duration_s / step_s * (1.0 - 1e-12)).ceil();
    (n as u64).max(1)
}

pub(crate) fn grid_time(k: u64, step_s: f64, steps: u64, duration_s: f64) -> f64 {
    if k >= steps {
        duration_s
    } else {
        k as f64 * step_s
    }
}

impl Scenario {
    /// Parses a scenario from TOML (no overrides). See [`ScenarioDoc`] for overrides.
    pub fn from_toml_str(text: &str) -> Result<Self, SimError> {
        ScenarioDoc::parse(text)?.scenario()
    }

    /// Number of steps of the run.
    pub fn steps(&self) -> u64 {
        step_count(self.time.duration_s, self.time.step_s)
    }

    /// Most model steps the run takes: its [`Scenario::steps`] and a
    /// predictive controller's look-ahead
    /// ([`crate::ControllerConfig::model_steps`]); what the work limits
    /// count (a Monte Carlo analysis's runs together).
    pub fn model_steps(&self) -> f64 {
        let steps = self.steps() as f64;
        match self.input.controller() {
            Some(c) => c.model_steps(steps, self.time.step_s),
            None => steps,
        }
    }

    /// Time at the end of step `k` of the run: `k * step_s`, and
    /// `duration_s` for the last step (the time grid the simulator steps on).
    pub fn time_at_step(&self, k: u64) -> f64 {
        grid_time(k, self.time.step_s, self.steps(), self.time.duration_s)
    }

    /// Checks the scenario-level fields (time, output, load numbers, input);
    /// actuators are checked when resolved.
    pub fn validate(&self) -> Result<(), SimError> {
        let t = &self.time;
        if !(t.duration_s.is_finite() && t.duration_s > 0.0) {
            return Err(SimError::invalid(
                "time.duration_s",
                t.duration_s,
                "must be a positive number of seconds",
            ));
        }
        if !(t.step_s.is_finite() && t.step_s > 0.0) {
            return Err(SimError::invalid(
                "time.step_s",
                t.step_s,
                "must be a positive number of seconds",
            ));
        }
        // One rule of two fields: the step count, named by both (either may
        // be the one to change), every number in a readable form.
        let n = t.duration_s / t.step_s;
        if n > MAX_STEPS as f64 {
            let show = smact_fiber::range::show;
            // A count beyond f64 (1e308 s over 1e-4 s) is said in words.
            return Err(SimError::invalid(
                "time.duration_s / time.step_s",
                smact_fiber::range::show_count(n),
                format!(
                    "the number of steps (time.duration_s = {} s over time.step_s = {} s) \
                     must be at most {MAX_STEPS:.0e}: a shorter time.duration_s or a longer \
                     time.step_s",
                    show(t.duration_s),
                    show(t.step_s)
                ),
            ));
        }
        let o = &self.output;
        if o.every == 0 {
            return Err(SimError::invalid("output.every", 0, "must be at least 1"));
        }
        if !(o.motion_threshold_mm.is_finite() && o.motion_threshold_mm > 0.0) {
            return Err(SimError::invalid(
                "output.motion_threshold_mm",
                o.motion_threshold_mm,
                "must be a positive length in mm",
            ));
        }
        if !(o.settling_band.is_finite() && o.settling_band > 0.0 && o.settling_band < 1.0) {
            return Err(SimError::invalid(
                "output.settling_band",
                o.settling_band,
                "must be a fraction between 0 and 1",
            ));
        }
        let nonneg = |field: &str, v: f64, unit: &str| {
            if v.is_finite() && (0.0..=MAX_LOAD_NUMBER).contains(&v) {
                Ok(())
            } else {
                Err(SimError::invalid(
                    field,
                    v,
                    format!(
                        "must be zero or a positive number of {unit} (at most {MAX_LOAD_NUMBER:.0e})"
                    ),
                ))
            }
        };
        match &self.load {
            LoadConfig::None => {}
            LoadConfig::ConstantForce { force_n } => nonneg("load.force_n", *force_n, "N")?,
            LoadConfig::Spring {
                stiffness_n_per_mm,
                preload_n,
                force_n,
            } => {
                nonneg("load.stiffness_n_per_mm", *stiffness_n_per_mm, "N/mm")?;
                nonneg("load.preload_n", *preload_n, "N")?;
                nonneg("load.force_n", *force_n, "N")?;
            }
            LoadConfig::Antagonist {
                prestretch_mm,
                bias_stroke_mm,
                ..
            } => {
                if !(prestretch_mm.is_finite() && *prestretch_mm > 0.0 && *prestretch_mm <= 1e6) {
                    return Err(SimError::invalid(
                        "load.prestretch_mm",
                        prestretch_mm,
                        "must be a positive stroke in mm (at most 1e6)",
                    ));
                }
                nonneg("load.bias_stroke_mm", *bias_stroke_mm, "mm")?;
            }
        }
        if let Some(d) = &self.dynamics {
            // At most 1e6 g (a tonne) like every other load number: a heavier
            // mass makes the sub-step count of the dynamics overflow nothing,
            // but its motion would be the model's, not an SMA actuator's.
            if !(d.mass_g.is_finite() && d.mass_g > 0.0 && d.mass_g <= 1e6) {
                return Err(SimError::invalid(
                    "dynamics.mass_g",
                    d.mass_g,
                    "must be a positive mass in g (at most 1e6)",
                ));
            }
            nonneg(
                "dynamics.damping_n_s_per_mm",
                d.damping_n_s_per_mm,
                "N s/mm",
            )?;
        }
        self.input.validate("input", t.duration_s)?;
        if let Some(c) = self.input.controller() {
            c.validate("input", t.step_s, t.duration_s)?;
        }
        if let Some(s) = &self.sweep {
            s.values()?;
        }
        Ok(())
    }
}

/// A scenario as an editable TOML document: parse, override fields by dotted
/// key, expand sweeps, then turn into a [`Scenario`].
#[derive(Clone, Debug, PartialEq)]
pub struct ScenarioDoc {
    table: toml::Table,
    /// The text the table was parsed from, while no override has changed it
    /// (so that errors give lines and columns).
    text: Option<String>,
    /// The `KEY=VALUE` overrides applied, so that an error at an overridden
    /// key says where its value came from.
    overrides: Vec<(String, String)>,
}

impl ScenarioDoc {
    /// Parses TOML text (the shape is checked by [`ScenarioDoc::scenario`]).
    pub fn parse(text: &str) -> Result<Self, SimError> {
        let table: toml::Table = text
            .parse()
            .map_err(|e: toml::de::Error| SimError::Parse(e.to_string()))?;
        Ok(ScenarioDoc {
            table,
            text: Some(text.to_string()),
            overrides: Vec::new(),
        })
    }

    /// The document as TOML text.
    pub fn to_toml_string(&self) -> String {
        toml::to_string(&self.table).unwrap_or_default()
    }

    /// Sets the field at a dotted key (`input.amplitude_a`), creating tables
    /// on the way. Whether the key exists in a scenario is checked by
    /// [`ScenarioDoc::scenario`].
    pub fn set(&mut self, key: &str, value: toml::Value) -> Result<(), SimError> {
        let parts: Vec<&str> = key.split('.').collect();
        if parts.iter().any(|p| p.trim().is_empty()) {
            return Err(SimError::invalid(
                "--set",
                key,
                "the key must be dotted names, such as input.amplitude_a",
            ));
        }
        // TOML's bare keys: a part such as `vary[0]` would be taken as a
        // table's name and refused later as an unknown key of its table.
        let bare = |p: &str| {
            p.chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
        };
        if let Some(p) = parts.iter().map(|p| p.trim()).find(|p| !bare(p)) {
            let why = if p.contains('[') {
                format!(
                    "`{p}` indexes an array, which a key cannot: change the array's entry in the \
                     file, or give the whole array (KEY=[...])"
                )
            } else {
                format!("`{p}` is not a name (letters, digits, `_` and `-`)")
            };
            return Err(SimError::invalid("--set", key, why));
        }
        self.text = None;
        let mut t = &mut self.table;
        for (k, part) in parts.iter().enumerate() {
            let part = part.trim();
            if k + 1 == parts.len() {
                t.insert(part.to_string(), value);
                return Ok(());
            }
            let entry = t
                .entry(part.to_string())
                .or_insert_with(|| toml::Value::Table(toml::Table::new()));
            t = match entry {
                toml::Value::Table(inner) => inner,
                other => {
                    return Err(SimError::invalid(
                        key,
                        other.to_string(),
                        format!(
                            "`{}` is a value, not a table: it has no field `{}`",
                            parts[..=k].join("."),
                            parts[k + 1]
                        ),
                    ));
                }
            };
        }
        Ok(())
    }

    /// Applies `KEY=VALUE` (the VALUE is read as a TOML value: a number,
    /// `true`, `"text"`, `[1, 2]`; anything else is taken as text).
    pub fn set_assignment(&mut self, assignment: &str) -> Result<(), SimError> {
        let Some((key, raw)) = assignment.split_once('=') else {
            return Err(SimError::invalid(
                "--set",
                assignment,
                "must be KEY=VALUE, such as input.amplitude_a=6.0",
            ));
        };
        let raw = raw.trim();
        let value = match format!("v = {raw}").parse::<toml::Table>() {
            Ok(mut t) => t.remove("v").expect("parsed key"),
            Err(_) => toml::Value::String(raw.to_string()),
        };
        self.set(key.trim(), value)?;
        self.overrides
            .push((key.trim().to_string(), assignment.trim().to_string()));
        Ok(())
    }

    /// The value at a dotted key, if the document has it.
    pub fn get(&self, key: &str) -> Option<&toml::Value> {
        let mut parts = key.split('.').map(str::trim).peekable();
        let mut t = &self.table;
        while let Some(part) = parts.next() {
            let v = t.get(part)?;
            if parts.peek().is_none() {
                return Some(v);
            }
            match v {
                toml::Value::Table(inner) => t = inner,
                _ => return None,
            }
        }
        None
    }

    /// Whether the field at `key` is a count (`actuator.spec.wires`,
    /// `disks`): the document writes an integer there, and the scenario (its
    /// sweep and Monte Carlo tables aside) reads with it but not with a
    /// fraction in its place. Told by the field's type, not by how the file
    /// writes it (`ambient_c = 25` is a real number written as an integer).
    /// The one rule of the sweep (a count is swept as integers) and the Monte
    /// Carlo analysis (a distribution of a count is refused).
    pub fn is_count(&self, key: &str) -> bool {
        let Some(toml::Value::Integer(n)) = self.get(key) else {
            return false;
        };
        let mut base = self.clone();
        base.remove("sweep");
        for k in STUDY_TABLES {
            base.remove(k);
        }
        let mut fraction = base.clone();
        fraction
            .set(key, toml::Value::Float(*n as f64 + 0.5))
            .is_ok()
            && base.scenario().is_ok()
            && matches!(fraction.scenario(), Err(SimError::Parse(_)))
    }

    /// Removes the field at a dotted key, if present (so it takes its default).
    pub fn remove(&mut self, key: &str) {
        self.text = None;
        let parts: Vec<&str> = key.split('.').collect();
        let mut t = &mut self.table;
        for (k, part) in parts.iter().enumerate() {
            if k + 1 == parts.len() {
                t.remove(*part);
                return;
            }
            match t.get_mut(*part) {
                Some(toml::Value::Table(inner)) => t = inner,
                _ => return,
            }
        }
    }

    /// The scenario, with its shape and values checked. An unknown key is
    /// reported with its dotted path.
    pub fn scenario(&self) -> Result<Scenario, SimError> {
        // A Monte Carlo or frequency-response table is the caller's
        // (crate::monte_carlo, crate::frequency), not a run's: a document
        // with one is read from its table without it (the text's
        // line and column are lost then, the key path is not).
        let parsed = match &self.text {
            Some(text) if !STUDY_TABLES.iter().any(|k| self.table.contains_key(*k)) => {
                smact_fiber::toml_path::from_str::<Scenario>(text)
            }
            _ => {
                let mut table = self.table.clone();
                for k in STUDY_TABLES {
                    table.remove(k);
                }
                smact_fiber::toml_path::from_table::<Scenario>(&table)
            }
        };
        let s = parsed.map_err(|msg| {
            if msg.contains("untagged enum SetPoint") {
                return SimError::Parse(format!(
                    "input.target_mm must be a contraction in mm (1.0), a schedule \
                     [[time_s, target_mm], ...] or a sine {{ mean_mm, amplitude_mm, frequency_hz, \
                     start_s }} ({msg})"
                ));
            }
            // Say where an overridden key's value came from.
            match self
                .overrides
                .iter()
                .rev()
                .find(|(k, _)| msg.starts_with(&format!("at `{k}`")))
            {
                Some((_, a)) => SimError::Assignment {
                    assignment: a.clone(),
                    message: msg,
                },
                None => SimError::Parse(msg),
            }
        })?;
        s.validate()?;
        Ok(s)
    }

    /// The scenarios of the document's sweep, one per value with the value
    /// set at the sweep's key; a document without a sweep gives itself.
    pub fn expand_sweep(&self) -> Result<Vec<(Option<f64>, Scenario)>, SimError> {
        let base = self.scenario()?;
        let Some(sweep) = &base.sweep else {
            return Ok(vec![(None, base)]);
        };
        let values = sweep.values()?;
        // The sweep's work is its runs times the model steps of each (a
        // predictive controller's look-ahead counted): the one limit of a
        // single run holds for the whole sweep, refused before any run starts.
        let total = values.len() as f64 * base.model_steps();
        if total > MAX_STEPS as f64 {
            return Err(SimError::invalid(
                "sweep",
                values.len() as f64,
                format!(
                    "gives {} runs of {} model steps, {total:.3e} in all, more than the \
                     limit {MAX_STEPS:.0e}: fewer values or a longer time.step_s",
                    values.len(),
                    smact_fiber::range::show_count(base.model_steps())
                ),
            ));
        }
        let count = self.is_count(&sweep.key);
        let mut out = Vec::new();
        for v in values {
            let mut doc = self.clone();
            doc.remove("sweep");
            // A count is swept as integers: a float is refused by its u32 field.
            let value = if count && v.fract() == 0.0 && v.abs() < 9e15 {
                toml::Value::Integer(v as i64)
            } else {
                toml::Value::Float(v)
            };
            doc.set(&sweep.key, value).map_err(|e| match e {
                SimError::InvalidField { value, allowed, .. } => SimError::InvalidField {
                    field: "sweep.key".into(),
                    value,
                    allowed,
                },
                other => other,
            })?;
            let s = doc.scenario().map_err(|e| match e {
                SimError::Parse(m) => {
                    SimError::Parse(format!("sweep.key `{}` = {v}: {m}", sweep.key))
                }
                other => other,
            })?;
            out.push((Some(v), s));
        }
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const BASE: &str = r#"
        [actuator]
        preset = "thesis-prototype"
        [load]
        kind = "constant-force"
        force_n = 1.0
        [input]
        kind = "pulse"
        amplitude_a = 6.0
        width_s = 0.05
        [time]
        duration_s = 0.2
        step_s = 1e-3
    "#;

    #[test]
    fn unknown_key_is_named_with_its_path() {
        let mut doc = ScenarioDoc::parse(BASE).unwrap();
        doc.set_assignment("load.forse_n=2").unwrap();
        let e = doc.scenario().unwrap_err().to_string();
        assert!(e.contains("forse_n") && e.contains("load.forse_n"), "{e}");
    }

    #[test]
    fn negative_step_is_named() {
        let mut doc = ScenarioDoc::parse(BASE).unwrap();
        doc.set_assignment("time.step_s=-0.001").unwrap();
        let e = doc.scenario().unwrap_err();
        assert_eq!(e.field(), Some("time.step_s"), "{e}");
    }

    #[test]
    fn set_rejects_descending_into_a_value() {
        let mut doc = ScenarioDoc::parse(BASE).unwrap();
        let e = doc.set_assignment("input.amplitude_a.x=1").unwrap_err();
        assert!(e.to_string().contains("not a table"), "{e}");
    }

    #[test]
    fn sweep_from_to_step_lands_on_the_thesis_amplitudes() {
        let s = SweepConfig {
            key: "input.amplitude_a".into(),
            values: None,
            from: Some(4.2),
            to: Some(7.8),
            step: Some(0.3),
        };
        let v = s.values().unwrap();
        // 4.2 to 7.8 A in 0.3 A steps: (7.8 - 4.2)/0.3 + 1 = 13 values.
        assert_eq!(v.len(), 13);
        assert_eq!(v[3], 5.1);
        assert_eq!(*v.last().unwrap(), 7.8);
    }

    #[test]
    fn sweep_expands_into_scenarios() {
        let text = format!("{BASE}\n[sweep]\nkey = \"input.width_s\"\nvalues = [0.02, 0.065]\n");
        let runs = ScenarioDoc::parse(&text).unwrap().expand_sweep().unwrap();
        assert_eq!(runs.len(), 2);
        assert!(matches!(runs[1].1.input, CurrentInput::Pulse { width_s, .. } if width_s == 0.065));
        assert!(runs[1].1.sweep.is_none());
    }

    /// Regression (the bad-input audit of 2026-12-25): `sweep.key =
    /// "monte_carlo.runs"` ran 13 identical runs, the values taken as counts.
    #[test]
    fn regression_a_study_table_is_no_sweep_key() {
        for key in ["monte_carlo.runs", "sweep.step", "name"] {
            let text = format!("{BASE}\n[sweep]\nkey = \"{key}\"\nvalues = [1, 2]\n");
            let e = ScenarioDoc::parse(&text)
                .unwrap()
                .expand_sweep()
                .unwrap_err()
                .to_string();
            assert!(
                e.starts_with(&format!("sweep.key = {key} is invalid: cannot be swept")),
                "{e}"
            );
        }
        // A convergence study over the step stays allowed.
        let text = format!("{BASE}\n[sweep]\nkey = \"time.step_s\"\nvalues = [1e-3, 5e-4]\n");
        assert_eq!(
            ScenarioDoc::parse(&text)
                .unwrap()
                .expand_sweep()
                .unwrap()
                .len(),
            2
        );
    }

    #[test]
    fn steps_cover_the_duration() {
        let s = Scenario::from_toml_str(BASE).unwrap();
        assert_eq!(s.steps(), 200);
    }
}
