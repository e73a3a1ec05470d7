//! The `modelDescription.xml` of an [`FmuModel`], for FMI 3.0 or FMI 2.0
//! co-simulation: the unit definitions, the default experiment (the
//! scenario's duration and step), the variables and the model structure
//! (every output is an output and an initial unknown).

use crate::model::{Causality, FmuModel, MODEL_IDENTIFIER, Role, UNITS, Variable};

/// The FMI version of a model description.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FmiVersion {
    /// FMI 2.0 co-simulation.
    Fmi2,
    /// FMI 3.0 co-simulation.
    Fmi3,
}

impl FmiVersion {
    /// From the number given on the command line (2 or 3).
    pub fn from_number(n: u32) -> Option<FmiVersion> {
        match n {
            2 => Some(FmiVersion::Fmi2),
            3 => Some(FmiVersion::Fmi3),
            _ => None,
        }
    }

    /// The platform folder of `binaries/` for this machine, if FMI names it
    /// (FMI 3.0: `x86_64-linux`, FMI 2.0: `linux64`, ...).
    pub fn platform(self) -> Option<&'static str> {
        let (arch, os) = (std::env::consts::ARCH, std::env::consts::OS);
        Some(match (self, arch, os) {
            (FmiVersion::Fmi3, "x86_64", "linux") => "x86_64-linux",
            (FmiVersion::Fmi3, "aarch64", "linux") => "aarch64-linux",
            (FmiVersion::Fmi3, "x86_64", "windows") => "x86_64-windows",
            (FmiVersion::Fmi3, "x86_64", "macos") => "x86_64-darwin",
            (FmiVersion::Fmi3, "aarch64", "macos") => "aarch64-darwin",
            (FmiVersion::Fmi2, "x86_64", "linux") => "linux64",
            (FmiVersion::Fmi2, "x86_64", "windows") => "win64",
            (FmiVersion::Fmi2, _, "macos") => "darwin64",
            _ => return None,
        })
    }
}

/// Escapes text for an XML attribute.
fn esc(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\n' | '\r' | '\t' => o.push(' '),
            c => o.push(c),
        }
    }
    o
}

/// A number as XML: the shortest text that reads back to the same f64.
fn num(x: f64) -> String {
    format!("{x:?}")
}

fn units_xml() -> String {
    let mut s = String::from("  <UnitDefinitions>\n");
    for (name, base, factor, offset) in UNITS {
        let mut attrs: String = base.iter().map(|(u, e)| format!(" {u}=\"{e}\"")).collect();
        if *factor != 1.0 {
            attrs += &format!(" factor=\"{}\"", num(*factor));
        }
        if *offset != 0.0 {
            attrs += &format!(" offset=\"{}\"", num(*offset));
        }
        s += &format!(
            "    <Unit name=\"{}\">\n      <BaseUnit{attrs}/>\n    </Unit>\n",
            esc(name)
        );
    }
    s + "  </UnitDefinitions>\n"
}

fn header(m: &FmuModel, version: FmiVersion) -> String {
    let (v, token_attr) = match version {
        FmiVersion::Fmi2 => ("2.0", "guid"),
        FmiVersion::Fmi3 => ("3.0", "instantiationToken"),
    };
    let extra = match version {
        FmiVersion::Fmi2 => " numberOfEventIndicators=\"0\"",
        FmiVersion::Fmi3 => "",
    };
    let description = if m.description.is_empty() {
        format!(
            "smact: {} in time (co-simulation)",
            if m.pair {
                "an antagonistic pair of SMA actuators"
            } else {
                "an SMA actuator against its load"
            }
        )
    } else {
        m.description.clone()
    };
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription fmiVersion=\"{v}\" \
         modelName=\"{}\" {token_attr}=\"{}\" description=\"{}\" generationTool=\"smact {}\" \
         variableNamingConvention=\"flat\"{extra}>\n",
        esc(&m.name),
        esc(&m.token),
        esc(&description),
        env!("CARGO_PKG_VERSION")
    )
}

fn footer(m: &FmuModel) -> String {
    format!(
        "  <LogCategories>\n    <Category name=\"logStatusError\" description=\"errors\"/>\n    \
         <Category name=\"logStatusWarning\" description=\"results outside the model (a fiber above 400 C)\"/>\n    \
         <Category name=\"logEvents\" description=\"what the FMU does\"/>\n  </LogCategories>\n  \
         <DefaultExperiment startTime=\"0\" stopTime=\"{}\" stepSize=\"{}\"/>\n",
        num(m.duration_s),
        num(m.step_s)
    )
}

fn variability(v: &Variable) -> &'static str {
    match v.role {
        Role::Parameter(_) => "fixed",
        _ => "continuous",
    }
}

/// The model description of `m` as FMI `version` co-simulation.
pub fn model_description(m: &FmuModel, version: FmiVersion) -> String {
    let mut s = header(m, version);
    let cs = "canHandleVariableCommunicationStepSize=\"true\"";
    match version {
        FmiVersion::Fmi3 => {
            s += &format!(
                "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" {cs} canGetAndSetFMUState=\"true\" \
                 canSerializeFMUState=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" \
                 fixedInternalStepSize=\"{}\" hasEventMode=\"false\"/>\n",
                num(m.step_s)
            );
        }
        FmiVersion::Fmi2 => {
            s += &format!(
                "  <CoSimulation modelIdentifier=\"{MODEL_IDENTIFIER}\" {cs} canGetAndSetFMUstate=\"true\" \
                 canSerializeFMUstate=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" \
                 canNotUseMemoryManagementFunctions=\"true\"/>\n"
            );
        }
    }
    s += &units_xml();
    s += &footer(m);
    s += "  <ModelVariables>\n";
    // FMI 2.0 has no time variable; its model structure counts variables from 1.
    let listed: Vec<(u32, &Variable)> = m
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| version == FmiVersion::Fmi3 || v.role != Role::Time)
        .map(|(i, v)| (i as u32, v))
        .collect();
    for (vr, v) in &listed {
        let causality = v.causality();
        let initial = match causality {
            Causality::Output => " initial=\"calculated\"",
            Causality::Parameter => " initial=\"exact\"",
            _ => "",
        };
        let unit = v
            .unit
            .map(|u| format!(" unit=\"{}\"", esc(u)))
            .unwrap_or_default();
        let start = v
            .start
            .map(|x| format!(" start=\"{}\"", num(x)))
            .unwrap_or_default();
        let common = format!(
            "name=\"{}\" valueReference=\"{vr}\" description=\"{}\" causality=\"{}\" \
             variability=\"{}\"{initial}",
            esc(&v.name),
            esc(&v.description),
            causality.name(),
            variability(v)
        );
        match version {
            FmiVersion::Fmi3 => s += &format!("    <Float64 {common}{unit}{start}/>\n"),
            FmiVersion::Fmi2 => {
                s += &format!(
                    "    <ScalarVariable {common}>\n      <Real{unit}{start}/>\n    </ScalarVariable>\n"
                )
            }
        }
    }
    s += "  </ModelVariables>\n  <ModelStructure>\n";
    let outputs: Vec<String> = listed
        .iter()
        .enumerate()
        .filter(|(_, (_, v))| v.causality() == Causality::Output)
        .map(|(index, (vr, _))| match version {
            FmiVersion::Fmi3 => format!("valueReference=\"{vr}\""),
            FmiVersion::Fmi2 => format!("index=\"{}\"", index + 1),
        })
        .collect();
    match version {
        FmiVersion::Fmi3 => {
            for o in &outputs {
                s += &format!("    <Output {o}/>\n");
            }
            for o in &outputs {
                s += &format!("    <InitialUnknown {o}/>\n");
            }
        }
        FmiVersion::Fmi2 => {
            s += "    <Outputs>\n";
            for o in &outputs {
                s += &format!("      <Unknown {o}/>\n");
            }
            s += "    </Outputs>\n    <InitialUnknowns>\n";
            for o in &outputs {
                s += &format!("      <Unknown {o}/>\n");
            }
            s += "    </InitialUnknowns>\n";
        }
    }
    s += "  </ModelStructure>\n</fmiModelDescription>\n";
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::fmu_scenario_text;

    fn model() -> FmuModel {
        let t = fmu_scenario_text(
            include_str!("../../../examples/constant-force-step.toml"),
            &[],
        )
        .unwrap();
        FmuModel::from_scenario_text(&t).unwrap()
    }

    #[test]
    fn fmi3_lists_time_and_every_output_by_value_reference() {
        let m = model();
        let x = model_description(&m, FmiVersion::Fmi3);
        assert!(x.contains("fmiVersion=\"3.0\""));
        assert!(x.contains("name=\"time\" valueReference=\"0\""));
        let n_out = m
            .variables
            .iter()
            .filter(|v| v.causality() == Causality::Output)
            .count();
        assert_eq!(x.matches("<Output ").count(), n_out);
        assert_eq!(x.matches("<InitialUnknown ").count(), n_out);
        assert!(x.contains(&m.token));
    }

    #[test]
    fn fmi2_has_no_time_variable_and_indexes_from_one() {
        let m = model();
        let x = model_description(&m, FmiVersion::Fmi2);
        assert!(x.contains("fmiVersion=\"2.0\"") && !x.contains("name=\"time\""));
        // supply_current_a (vr 1) is the first variable; contraction_mm (vr 3) the third.
        let first_output = m
            .variables
            .iter()
            .position(|v| v.causality() == Causality::Output)
            .unwrap();
        assert_eq!(first_output, 3);
        assert!(x.contains("<Unknown index=\"3\"/>"));
    }

    #[test]
    fn attribute_text_is_escaped() {
        assert_eq!(esc("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
        assert_eq!(num(1e-4), "0.0001");
    }
}
