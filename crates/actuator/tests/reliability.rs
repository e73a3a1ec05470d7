//! Reliability of actuator inputs (issue 14): huge or tiny values are
//! refused with the field and its range instead of panicking or printing
//! inf; one load rule for recovery and simulation.

use smact_actuator::{
    ActuatorError, ActuatorModel, ActuatorSpec, Drive, SPEC_RANGES, compare::McKibben,
};

fn prototype_with(key: &str, value: &str) -> Result<ActuatorSpec, ActuatorError> {
    let text = ActuatorSpec::preset("thesis-prototype")
        .unwrap()
        .to_toml_string();
    let mut found = false;
    let lines: Vec<String> = text
        .lines()
        .map(|l| {
            if l.split('=').next().map(str::trim) == Some(key) {
                found = true;
                format!("{key} = {value}")
            } else {
                l.to_string()
            }
        })
        .collect();
    let mut text = lines.join("\n");
    if !found {
        text = format!("{key} = {value}\n{text}");
    }
    ActuatorSpec::from_toml_str(&text)
}

fn field(e: &ActuatorError) -> String {
    match e {
        ActuatorError::InvalidParameter { field, .. } => field.clone(),
        other => panic!("expected an invalid parameter, got {other}"),
    }
}

#[test]
fn huge_actuator_length_is_refused_not_a_panic() {
    // The catalogue's case: length_mm = 1e308 panicked in a clamp with NaN
    // bounds (the gap 1.4e307 mm made every strain NaN).
    let err = prototype_with("length_mm", "1e308").unwrap_err();
    assert_eq!(field(&err), "length_mm");
    assert!(err.to_string().contains("10000 mm"), "{err}");
    // The value in exponent form, not as 309 digits.
    assert!(err.to_string().contains("length_mm = 1e308 "), "{err}");
}

#[test]
fn huge_disk_diameter_is_refused_not_a_panic() {
    let err = prototype_with("disk_diameter_mm", "1e300").unwrap_err();
    assert_eq!(field(&err), "disk_diameter_mm");
}

#[test]
fn tiny_actuator_length_is_refused_not_printed_as_inf() {
    let err = prototype_with("length_mm", "1e-300").unwrap_err();
    assert_eq!(field(&err), "length_mm");
}

#[test]
fn huge_disk_mass_is_refused_not_printed_as_inf() {
    let err = prototype_with("disk_mass_g", "1e308").unwrap_err();
    assert_eq!(field(&err), "disk_mass_g");
}

#[test]
fn every_documented_actuator_range_refuses_values_beyond_it() {
    for (key, range) in SPEC_RANGES {
        let counts = matches!(*key, "disks" | "notches" | "wires");
        let beyond = [range.hi * 2.0, range.lo - 1.0];
        for v in beyond {
            // Counts are unsigned integers in the file: below the range is
            // a type error (negative) or 0, refused by the range.
            let text = if counts {
                format!("{}", v.max(0.0) as u64)
            } else {
                format!("{v:e}")
            };
            match prototype_with(key, &text) {
                Ok(_) => panic!("{key} = {text} was accepted"),
                Err(ActuatorError::Parse(_)) if counts => {}
                Err(e) => assert_eq!(field(&e), *key, "{key} = {text}: {e}"),
            }
        }
    }
}

#[test]
fn huge_mckibben_diameter_is_refused_not_printed_as_inf() {
    let m = McKibben {
        d0_mm: 1e308,
        ..McKibben::bridgestone()
    };
    let err = m.validate().unwrap_err();
    assert_eq!(field(&err), "mckibben_d0_mm");
}

#[test]
fn recovery_refuses_a_load_the_simulator_refuses() {
    // The catalogue's case: 1000 N on the prototype reported 12,821 MPa and a
    // 129 mm stroke. By hand: 12 fibers of 0.1 mm (area 7.854e-3 mm^2 each)
    // holding 1000 N need at least 1000/(12*7.854e-3) = 10,610 MPa, far past
    // the Martensite plateau, so the strain is beyond max_fiber_strain 0.05.
    let model = ActuatorModel::new(&ActuatorSpec::preset("thesis-prototype").unwrap()).unwrap();
    let hot = model.phase(&Drive::AUSTENITE).unwrap();
    match model.strain_recover(6.0, 1000.0, &hot) {
        Err(ActuatorError::LoadTooLarge {
            max_strain, strain, ..
        }) => {
            assert_eq!(max_strain, 0.05);
            assert!(strain > 0.05);
        }
        other => panic!("expected LoadTooLarge, got {other:?}"),
    }
    // One newton is well within reach (about 11 MPa), so the rule does not
    // refuse ordinary loads.
    assert!(model.strain_recover(6.0, 1.0, &hot).is_ok());
}

#[test]
fn type_error_in_an_inline_material_names_its_full_key() {
    // An inline [material] table with a string modulus: the message names
    // `material.ep_mpa` (serde's untagged enum used to say only "data did
    // not match any variant").
    let m = smact_fiber::Material::thesis_niti_fitted()
        .to_toml_string()
        .replace("ep_mpa = 60000.0", "ep_mpa = \"stiff\"");
    let text = ActuatorSpec::preset("thesis-prototype")
        .unwrap()
        .to_toml_string()
        .replace("material = \"thesis-niti-fitted\"\n", "")
        + "\n[material]\n"
        + &m;
    let err = ActuatorSpec::from_toml_str(&text).unwrap_err().to_string();
    assert!(err.contains("`material.ep_mpa`"), "{err}");
    assert!(err.contains("\"stiff\""), "{err}");
}

#[test]
fn every_actuator_range_is_documented_in_reliability_md() {
    let doc = include_str!("../../../docs/RELIABILITY.md");
    for (key, _) in SPEC_RANGES {
        assert!(
            doc.contains(&format!("`{key}`")),
            "{key} is not in docs/RELIABILITY.md"
        );
    }
}
