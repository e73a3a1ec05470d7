//! The FMU's variables, made from a scenario: which inputs, outputs and
//! parameters exist (a single actuator against its load, or an antagonistic
//! pair), their value references, units and start values, and how the
//! parameters' values are put back into the scenario to build the
//! [`Simulator`].
//!
//! One table serves both sides: `smact fmu` writes the model description
//! from it, and the shared library rebuilds it from the scenario in the
//! FMU's resources, so the value references of the XML and of the ABI are
//! the same by construction (checked by the instantiation token, a hash of
//! the scenario text).

use smact_sim::{LoadConfig, MAX_CURRENT_A, Scenario, ScenarioDoc, Simulator};

/// The FMU's model identifier: the shared library's file name in
/// `binaries/<platform>/` without its extension.
pub const MODEL_IDENTIFIER: &str = "smact_fmu";

/// What a variable is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// The independent variable (FMI 3.0 only), s.
    Time,
    /// An input, held over each communication step.
    Input(InputKind),
    /// An output of one actuator (0: the driven one, 1: the bias one of a pair).
    Output {
        /// Index of the actuator.
        actuator: usize,
        /// Which quantity.
        quantity: Quantity,
    },
    /// A fixed parameter (set before initialisation, or after a reset).
    Parameter(ParamKind),
}

/// The FMU's inputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputKind {
    /// Supply current into the driven actuator, A.
    SupplyCurrent,
    /// Supply current into the bias actuator of a pair, A.
    BiasCurrent,
    /// External force on a single actuator's moving end, N (extending).
    ExternalForce,
}

/// The outputs of each actuator (what a self-sensing controller measures).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// Shortening since t = 0, mm.
    Contraction,
    /// Pulling force, N.
    Force,
    /// Fiber temperature, degC.
    Temperature,
    /// Martensite fraction, 0..1.
    Rm,
    /// Electrical resistance of the actuator, ohm.
    Resistance,
}

/// The parameters (the scenario's main numbers).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParamKind {
    /// Ambient temperature of every actuator, degC (`actuator.ambient_c`,
    /// and `load.actuator.ambient_c` for a pair).
    Ambient,
    /// The load's constant force, N (`load.force_n`).
    LoadForce,
    /// The spring's preload, N (`load.preload_n`).
    Preload,
    /// The pair's pre-stretch of the driven actuator, mm (`load.prestretch_mm`).
    Prestretch,
    /// The moving mass, g (`dynamics.mass_g`; 0: quasi-static).
    Mass,
    /// The viscous damping, N s/mm (`dynamics.damping_n_s_per_mm`; needs a mass).
    Damping,
}

/// Causality of a variable, as the model description names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// `independent` (time).
    Independent,
    /// `input`.
    Input,
    /// `output`.
    Output,
    /// `parameter`.
    Parameter,
}

impl Causality {
    /// The attribute value.
    pub fn name(self) -> &'static str {
        match self {
            Causality::Independent => "independent",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Parameter => "parameter",
        }
    }
}

/// One variable of the FMU. Its value reference is its index in
/// [`FmuModel::variables`].
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// Name, with its unit (`supply_current_a`, `bias_temperature_c`).
    pub name: String,
    /// What it is.
    pub role: Role,
    /// Unit name in the model description's unit definitions (`None`: dimensionless).
    pub unit: Option<&'static str>,
    /// One line for the model description.
    pub description: String,
    /// Start value (inputs and parameters; outputs are calculated).
    pub start: Option<f64>,
}

impl Variable {
    /// Its causality.
    pub fn causality(&self) -> Causality {
        match self.role {
            Role::Time => Causality::Independent,
            Role::Input(_) => Causality::Input,
            Role::Output { .. } => Causality::Output,
            Role::Parameter(_) => Causality::Parameter,
        }
    }
}

/// A unit: its name, its SI base-unit exponents, factor and offset
/// (`value in SI = factor * value + offset`).
pub type Unit = (&'static str, &'static [(&'static str, i32)], f64, f64);

/// The units the variables use.
pub const UNITS: &[Unit] = &[
    ("s", &[("s", 1)], 1.0, 0.0),
    ("A", &[("A", 1)], 1.0, 0.0),
    ("N", &[("kg", 1), ("m", 1), ("s", -2)], 1.0, 0.0),
    ("mm", &[("m", 1)], 1e-3, 0.0),
    ("degC", &[("K", 1)], 1.0, 273.15),
    (
        "Ohm",
        &[("kg", 1), ("m", 2), ("s", -3), ("A", -2)],
        1.0,
        0.0,
    ),
    ("g", &[("kg", 1)], 1e-3, 0.0),
    ("N.s/mm", &[("kg", 1), ("s", -1)], 1e3, 0.0),
];

/// The FMU of one scenario: its variables and the scenario they come from.
#[derive(Clone, Debug)]
pub struct FmuModel {
    /// The scenario text the FMU carries in `resources/scenario.toml`.
    pub scenario_text: String,
    /// The scenario's name (or "smact actuator").
    pub name: String,
    /// The scenario's description.
    pub description: String,
    /// Whether the load is an antagonistic pair.
    pub pair: bool,
    /// The scenario's internal time step, s.
    pub step_s: f64,
    /// The scenario's duration, s (the default experiment's stop time).
    pub duration_s: f64,
    /// Every variable; the value reference is the index.
    pub variables: Vec<Variable>,
    /// The instantiation token (FMI 3.0) and GUID (FMI 2.0): a hash of the
    /// scenario text and of this crate's version.
    pub token: String,
    /// The scenario text parsed once, edited by [`FmuModel::build`].
    doc: ScenarioDoc,
    /// Its load.
    load: LoadConfig,
    /// The simulator of the scenario as it is, built once (what
    /// [`FmuModel::build`] gives while no parameter differs from its start).
    sim: Simulator,
}

/// The FMU's scenario from a user's scenario text: the same document with
/// `--set` overrides applied, `[input]` replaced by `kind = "off"` (the
/// importer gives the currents) and checked to build a [`Simulator`].
/// A `[sweep]` is refused (an FMU is one run).
pub fn fmu_scenario_text(text: &str, sets: &[String]) -> Result<String, String> {
    fmu_model(text, sets).map(|m| m.scenario_text)
}

/// The FMU's model from a user's scenario text: [`fmu_scenario_text`]'s
/// scenario (in [`FmuModel::scenario_text`]) and its variables, the
/// simulator built once.
pub fn fmu_model(text: &str, sets: &[String]) -> Result<FmuModel, String> {
    let mut doc = ScenarioDoc::parse(text).map_err(|e| e.to_string())?;
    for s in sets {
        doc.set_assignment(s)
            .map_err(|e| format!("--set {s}: {e}"))?;
    }
    let scenario = doc.scenario().map_err(|e| e.to_string())?;
    if scenario.sweep.is_some() {
        return Err(
            "the scenario has a [sweep]: an FMU is one run; remove the [sweep] table \
                    (or pick its value with --set)"
                .to_string(),
        );
    }
    let mut off = toml::Table::new();
    off.insert("kind".into(), toml::Value::String("off".into()));
    doc.set("input", toml::Value::Table(off))
        .map_err(|e| e.to_string())?;
    let body = doc.to_toml_string();
    let text = format!(
        "# The scenario of a smact FMU (written by `smact fmu`). [input] is off: the\n\
         # importer gives supply_current_a (and bias_current_a) at every communication step.\n{body}"
    );
    FmuModel::from_scenario_text(&text)
}

/// 64-bit FNV-1a of `bytes` from `seed`.
fn fnv1a(seed: u64, bytes: &[u8]) -> u64 {
    let mut h = seed;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The instantiation token of a scenario text: a GUID-shaped hash of the
/// text and of this crate's version.
pub fn token_of(scenario_text: &str) -> String {
    let v = env!("CARGO_PKG_VERSION");
    let a = fnv1a(
        fnv1a(0xcbf2_9ce4_8422_2325, v.as_bytes()),
        scenario_text.as_bytes(),
    );
    let b = fnv1a(
        fnv1a(0x84222325_cbf29ce4, scenario_text.as_bytes()),
        v.as_bytes(),
    );
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        (a >> 32) as u32,
        (a >> 16) as u16,
        a as u16,
        (b >> 48) as u16,
        b & 0xffff_ffff_ffff
    )
}

fn parse(text: &str) -> Result<(ScenarioDoc, Scenario), String> {
    let doc = ScenarioDoc::parse(text).map_err(|e| format!("resources/scenario.toml: {e}"))?;
    let scenario = doc
        .scenario()
        .map_err(|e| format!("resources/scenario.toml: {e}"))?;
    Ok((doc, scenario))
}

impl FmuModel {
    /// The model of a scenario text (as [`fmu_scenario_text`] writes it).
    /// Parses the text and builds the simulator once, to check that the
    /// scenario runs, and keeps both for [`FmuModel::build`].
    pub fn from_scenario_text(text: &str) -> Result<FmuModel, String> {
        let (doc, scenario) = parse(text)?;
        let sim = Simulator::new(&scenario).map_err(|e| format!("scenario: {e}"))?;
        let pair = matches!(scenario.load, LoadConfig::Antagonist { .. });
        let ambient_c = sim.actuators()[0].model.fiber.thermal.ambient_c;
        let mut v = vec![Variable {
            name: "time".into(),
            role: Role::Time,
            unit: Some("s"),
            description: "simulation time".into(),
            start: None,
        }];
        let input = |name: &str, kind, unit, description: &str| Variable {
            name: name.into(),
            role: Role::Input(kind),
            unit: Some(unit),
            description: description.into(),
            start: Some(0.0),
        };
        v.push(input(
            "supply_current_a",
            InputKind::SupplyCurrent,
            "A",
            &format!(
                "supply current into the driven actuator, held over each communication step \
                 (0 to {MAX_CURRENT_A} A)"
            ),
        ));
        if pair {
            v.push(input(
                "bias_current_a",
                InputKind::BiasCurrent,
                "A",
                &format!(
                    "supply current into the bias actuator, held over each communication step \
                     (0 to {MAX_CURRENT_A} A)"
                ),
            ));
        } else {
            v.push(input(
                "external_force_n",
                InputKind::ExternalForce,
                "N",
                "external force on the moving end, extending the actuator (added to the load; \
                 at least minus the load's constant force)",
            ));
        }
        let quantities = [
            (
                Quantity::Contraction,
                "contraction_mm",
                Some("mm"),
                "shortening since t = 0",
            ),
            (Quantity::Force, "force_n", Some("N"), "pulling force"),
            (
                Quantity::Temperature,
                "temperature_c",
                Some("degC"),
                "fiber temperature",
            ),
            (Quantity::Rm, "rm", None, "Martensite fraction (0..1)"),
            (
                Quantity::Resistance,
                "resistance_ohm",
                Some("Ohm"),
                "electrical resistance",
            ),
        ];
        for (actuator, (prefix, who)) in [("", "driven actuator"), ("bias_", "bias actuator")]
            .into_iter()
            .enumerate()
            .take(if pair { 2 } else { 1 })
        {
            for (quantity, name, unit, what) in quantities {
                v.push(Variable {
                    name: format!("{prefix}{name}"),
                    role: Role::Output { actuator, quantity },
                    unit,
                    description: format!("{what} of the {who}"),
                    start: None,
                });
            }
        }
        let param = |name: &str, kind, unit, start: f64, description: String| Variable {
            name: name.into(),
            role: Role::Parameter(kind),
            unit: Some(unit),
            description,
            start: Some(start),
        };
        v.push(param(
            "ambient_c",
            ParamKind::Ambient,
            "degC",
            ambient_c,
            format!(
                "ambient temperature (actuator.ambient_c{})",
                if pair {
                    " and load.actuator.ambient_c"
                } else {
                    ""
                }
            ),
        ));
        match &scenario.load {
            LoadConfig::None => {}
            LoadConfig::ConstantForce { force_n } => v.push(param(
                "load_force_n",
                ParamKind::LoadForce,
                "N",
                *force_n,
                "the load's constant force (load.force_n)".into(),
            )),
            LoadConfig::Spring {
                preload_n, force_n, ..
            } => {
                v.push(param(
                    "preload_n",
                    ParamKind::Preload,
                    "N",
                    *preload_n,
                    "the spring's force at stroke 0 (load.preload_n)".into(),
                ));
                v.push(param(
                    "load_force_n",
                    ParamKind::LoadForce,
                    "N",
                    *force_n,
                    "the load's constant force beside the spring (load.force_n)".into(),
                ));
            }
            LoadConfig::Antagonist { prestretch_mm, .. } => v.push(param(
                "prestretch_mm",
                ParamKind::Prestretch,
                "mm",
                *prestretch_mm,
                "the driven actuator's pre-stretch (load.prestretch_mm)".into(),
            )),
        }
        let (mass_g, damping) = scenario
            .dynamics
            .map(|d| (d.mass_g, d.damping_n_s_per_mm))
            .unwrap_or((0.0, 0.0));
        v.push(param(
            "mass_g",
            ParamKind::Mass,
            "g",
            mass_g,
            "moving mass at the free end (dynamics.mass_g; 0: quasi-static)".into(),
        ));
        v.push(param(
            "damping_n_s_per_mm",
            ParamKind::Damping,
            "N.s/mm",
            damping,
            "viscous damping (dynamics.damping_n_s_per_mm; needs mass_g > 0)".into(),
        ));
        Ok(FmuModel {
            scenario_text: text.to_string(),
            name: if scenario.name.is_empty() {
                "smact actuator".into()
            } else {
                scenario.name.clone()
            },
            description: scenario.description.clone(),
            pair,
            step_s: sim.step_s(),
            duration_s: sim.duration_s(),
            variables: v,
            token: token_of(text),
            doc,
            load: scenario.load,
            sim,
        })
    }

    /// The variable at a value reference.
    pub fn variable(&self, vr: u32) -> Option<&Variable> {
        self.variables.get(vr as usize)
    }

    /// The value reference of a variable by name.
    pub fn value_reference(&self, name: &str) -> Option<u32> {
        self.variables
            .iter()
            .position(|v| v.name == name)
            .map(|i| i as u32)
    }

    /// The start values of every variable (NaN for those without one).
    pub fn start_values(&self) -> Vec<f64> {
        self.variables
            .iter()
            .map(|v| v.start.unwrap_or(f64::NAN))
            .collect()
    }

    /// Checks a value about to be set, before it is stored. Errors name the
    /// variable, the value and what is allowed.
    pub fn check_value(&self, var: &Variable, value: f64) -> Result<(), String> {
        let bad = |allowed: &str| Err(format!("{} = {value} is invalid: {allowed}", var.name));
        if !value.is_finite() {
            return bad("must be a finite number");
        }
        match var.role {
            // The simulator's one current rule, with its message.
            Role::Input(InputKind::SupplyCurrent | InputKind::BiasCurrent) => {
                smact_sim::check_current(&var.name, value).map_err(|e| e.to_string())
            }
            Role::Parameter(ParamKind::Mass) if value < 0.0 => {
                bad("must be 0 (quasi-static) or a positive mass in g")
            }
            Role::Parameter(ParamKind::Damping) if value < 0.0 => {
                bad("must be 0 or a positive damping in N s/mm")
            }
            _ => Ok(()),
        }
    }

    /// The load's constant force with the parameters in `values`, N (what
    /// an external force may not fall below the negative of).
    pub fn load_force_n(&self, values: &[f64]) -> f64 {
        self.variables
            .iter()
            .position(|v| v.role == Role::Parameter(ParamKind::LoadForce))
            .map(|i| values[i])
            .unwrap_or(0.0)
    }

    /// Builds the simulator with the parameter values in `values` (indexed
    /// by value reference): the scenario with every parameter that differs
    /// from its start value written into it. `external0_n`, the external
    /// force at t = 0 (single actuator), is built into the load's constant
    /// force so that the initial equilibrium holds it; the caller then steps
    /// with the external force minus it. Errors name the parameters set and
    /// the scenario field the simulator refused. With every parameter at its
    /// start value and no initial external force, the simulator built when
    /// the model was read (the same scenario, so the same simulator).
    pub fn build(&self, values: &[f64], external0_n: f64) -> Result<Simulator, String> {
        self.build_from(values, external0_n).map(|(sim, _)| sim)
    }

    /// [`FmuModel::build`], and where its simulator came from (what the
    /// tests check: a simulator built anew from the same scenario is the
    /// same, so its value alone cannot tell).
    fn build_from(&self, values: &[f64], external0_n: f64) -> Result<(Simulator, Built), String> {
        let at_start =
            self.variables
                .iter()
                .zip(values)
                .all(|(var, x)| match (var.role, var.start) {
                    (Role::Parameter(_), Some(start)) => x.to_bits() == start.to_bits(),
                    _ => true,
                });
        if at_start && external0_n == 0.0 {
            return Ok((self.sim.clone(), Built::Cached));
        }
        let mut doc = self.doc.clone();
        if external0_n != 0.0 {
            let f0 = self.load_force_n(values);
            let r = match self.load {
                LoadConfig::None => {
                    let mut t = toml::Table::new();
                    t.insert("kind".into(), toml::Value::String("constant-force".into()));
                    t.insert("force_n".into(), toml::Value::Float(external0_n));
                    doc.set("load", toml::Value::Table(t))
                }
                LoadConfig::ConstantForce { .. } | LoadConfig::Spring { .. } => {
                    doc.set("load.force_n", toml::Value::Float(f0 + external0_n))
                }
                LoadConfig::Antagonist { .. } => {
                    return Err(format!(
                        "external_force_n = {external0_n} is invalid: must be 0 for an antagonistic pair"
                    ));
                }
            };
            r.map_err(|e| e.to_string())?;
        }
        let mut changed = Vec::new();
        let value_of = |kind: ParamKind| {
            self.variables
                .iter()
                .position(|v| v.role == Role::Parameter(kind))
                .map(|i| values[i])
        };
        let mass = value_of(ParamKind::Mass).unwrap_or(0.0);
        for (i, var) in self.variables.iter().enumerate() {
            let (Role::Parameter(kind), Some(start)) = (var.role, var.start) else {
                continue;
            };
            let x = values[i];
            if x.to_bits() == start.to_bits() {
                continue;
            }
            changed.push(format!("{} = {}", var.name, smact_fiber::range::show(x)));
            let num = toml::Value::Float(x);
            let r = match kind {
                ParamKind::Ambient => {
                    let r = doc.set("actuator.ambient_c", num.clone());
                    if self.pair {
                        r.and_then(|_| doc.set("load.actuator.ambient_c", num))
                    } else {
                        r
                    }
                }
                // With an initial external force, the load's force was set above.
                ParamKind::LoadForce if external0_n != 0.0 => Ok(()),
                ParamKind::LoadForce => doc.set("load.force_n", num),
                ParamKind::Preload => doc.set("load.preload_n", num),
                ParamKind::Prestretch => doc.set("load.prestretch_mm", num),
                ParamKind::Mass if x == 0.0 => {
                    doc.remove("dynamics");
                    Ok(())
                }
                ParamKind::Mass => doc.set("dynamics.mass_g", num),
                ParamKind::Damping if mass == 0.0 && x != 0.0 => {
                    return Err(format!(
                        "damping_n_s_per_mm = {x} is invalid: a damping needs a moving mass \
                         (set mass_g > 0 g)"
                    ));
                }
                ParamKind::Damping if mass == 0.0 => Ok(()),
                ParamKind::Damping => doc.set("dynamics.damping_n_s_per_mm", num),
            };
            r.map_err(|e| e.to_string())?;
        }
        let with = if changed.is_empty() {
            String::new()
        } else {
            format!(" (with parameter {})", changed.join(", "))
        };
        let scenario = doc
            .scenario()
            .map_err(|e| format!("the scenario{with} is invalid: {e}"))?;
        Simulator::new(&scenario)
            .map(|sim| (sim, Built::Anew))
            .map_err(|e| format!("the scenario{with} cannot run: {e}"))
    }
}

/// Where a simulator of [`FmuModel::build`] came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Built {
    /// The one built when the model was read ([`FmuModel::from_scenario_text`]).
    Cached,
    /// Built anew from the edited scenario.
    Anew,
}

#[cfg(test)]
mod tests {
    use super::*;

    const SINGLE: &str = include_str!("../../../examples/constant-force-step.toml");
    const PAIR: &str = include_str!("../../../examples/prototype-pair-mass.toml");

    fn model(text: &str) -> FmuModel {
        fmu_model(text, &[]).unwrap()
    }

    fn names(m: &FmuModel) -> Vec<&str> {
        m.variables.iter().map(|v| v.name.as_str()).collect()
    }

    #[test]
    fn a_single_actuator_has_a_force_input_and_one_set_of_outputs() {
        let m = model(SINGLE);
        assert!(!m.pair);
        assert_eq!(
            names(&m),
            [
                "time",
                "supply_current_a",
                "external_force_n",
                "contraction_mm",
                "force_n",
                "temperature_c",
                "rm",
                "resistance_ohm",
                "ambient_c",
                "load_force_n",
                "mass_g",
                "damping_n_s_per_mm"
            ]
        );
        // Start values are the scenario's: 3 N dead weight, no mass.
        let f = m.value_reference("load_force_n").unwrap();
        assert_eq!(m.variable(f).unwrap().start, Some(3.0));
        assert_eq!(
            m.variables[m.value_reference("mass_g").unwrap() as usize].start,
            Some(0.0)
        );
    }

    #[test]
    fn a_pair_has_a_bias_current_and_outputs_for_both_actuators() {
        let m = model(PAIR);
        assert!(m.pair);
        let n = names(&m);
        assert!(n.contains(&"bias_current_a") && !n.contains(&"external_force_n"));
        for q in [
            "contraction_mm",
            "force_n",
            "temperature_c",
            "rm",
            "resistance_ohm",
        ] {
            assert!(
                n.contains(&q) && n.contains(&format!("bias_{q}").as_str()),
                "{q}"
            );
        }
        let p = m.value_reference("prestretch_mm").unwrap();
        assert_eq!(m.variable(p).unwrap().start, Some(6.0));
        let mass = m.value_reference("mass_g").unwrap();
        assert_eq!(m.variable(mass).unwrap().start, Some(7.0));
    }

    #[test]
    fn the_fmu_scenario_turns_the_input_off_and_refuses_a_sweep() {
        let t = fmu_scenario_text(SINGLE, &[]).unwrap();
        let (_, s) = parse(&t).unwrap();
        assert_eq!(s.input, smact_sim::CurrentInput::Off);
        let swept = format!("{SINGLE}\n[sweep]\nkey = \"load.force_n\"\nvalues = [1.0, 2.0]\n");
        assert!(
            fmu_scenario_text(&swept, &[])
                .unwrap_err()
                .contains("[sweep]")
        );
        // --set is applied before embedding.
        let t = fmu_scenario_text(SINGLE, &["load.force_n=2.5".into()]).unwrap();
        let m = FmuModel::from_scenario_text(&t).unwrap();
        let f = m.value_reference("load_force_n").unwrap();
        assert_eq!(m.variable(f).unwrap().start, Some(2.5));
    }

    #[test]
    fn parameters_reach_the_scenario_and_bad_ones_name_the_field() {
        let m = model(SINGLE);
        let mut v = m.start_values();
        let amb = m.value_reference("ambient_c").unwrap() as usize;
        v[amb] = 5000.0;
        let e = m.build(&v, 0.0).unwrap_err();
        assert!(
            e.contains("ambient_c = 5000") && e.contains("actuator.ambient_c"),
            "{e}"
        );
        let mut v = m.start_values();
        let damping = m.value_reference("damping_n_s_per_mm").unwrap() as usize;
        v[damping] = 0.1;
        assert!(m.build(&v, 0.0).unwrap_err().contains("mass_g"));
        let mass = m.value_reference("mass_g").unwrap() as usize;
        v[mass] = 5.0;
        let sim = m.build(&v, 0.0).unwrap();
        assert!(sim.substeps() > 1, "a mass makes sub-steps");
        let supply = m
            .variable(m.value_reference("supply_current_a").unwrap())
            .unwrap();
        assert!(
            m.check_value(supply, -1.0)
                .unwrap_err()
                .contains("supply_current_a = -1")
        );
        assert!(m.check_value(supply, f64::NAN).is_err());
        assert!(m.check_value(supply, 2.0).is_ok());
    }

    #[test]
    fn the_simulator_read_with_the_model_serves_only_the_start_values() {
        let m = model(SINGLE);
        let start = m.start_values();
        // At the start values: the simulator read with the model, which is
        // the scenario's own (the same initial state, bit for bit, as one
        // built anew from the scenario text).
        let (_, sc) = parse(&m.scenario_text).unwrap();
        let fresh = Simulator::new(&sc).unwrap().initial_state().unwrap();
        let (sim, built) = m.build_from(&start, 0.0).unwrap();
        assert_eq!(built, Built::Cached);
        assert_eq!(sim.initial_state().unwrap(), fresh);
        // A changed parameter is built into a new simulator: another load
        // force stretches the actuator to another initial state.
        let f = m.value_reference("load_force_n").unwrap() as usize;
        let mut v = start.clone();
        v[f] = start[f] + 1.0;
        let (sim, built) = m.build_from(&v, 0.0).unwrap();
        assert_eq!(built, Built::Anew);
        let moved = sim.initial_state().unwrap();
        assert_ne!(moved, fresh);
        // As does an initial external force with every parameter at start.
        let (sim, built) = m.build_from(&start, 1.0).unwrap();
        assert_eq!(built, Built::Anew);
        let pulled = sim.initial_state().unwrap();
        assert_ne!(pulled, fresh);
        // And the same load as an initial external force is the same state
        // as the changed parameter (both give the load force start + 1 N).
        assert_eq!(pulled, moved);
        // A parameter set back to its start value (bit for bit) is at start
        // again; one that differs only in sign of zero is not.
        let mass = m.value_reference("mass_g").unwrap() as usize;
        assert_eq!(start[mass], 0.0);
        let mut v = start.clone();
        v[mass] = -0.0;
        assert_eq!(m.build_from(&v, 0.0).unwrap().1, Built::Anew);
        v[mass] = 0.0;
        assert_eq!(m.build_from(&v, 0.0).unwrap().1, Built::Cached);
        // `build` gives the same simulator as its source.
        assert_eq!(
            m.build(&start, 0.0).unwrap().initial_state().unwrap(),
            fresh
        );
    }

    #[test]
    fn the_token_depends_on_the_scenario_text() {
        let a = token_of("a");
        assert_eq!(a, token_of("a"));
        assert_ne!(a, token_of("b"));
        assert_eq!(a.len(), 38, "{a}");
    }
}
