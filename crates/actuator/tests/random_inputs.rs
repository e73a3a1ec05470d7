//! Structured random inputs through the paths the fuzz targets take (parse,
//! validation, the first steps of the model), bounded for CI (issue 14): a
//! material or actuator file with any field set to any magnitude, sign or
//! type is either refused with an error naming a key the case changed (by
//! its full path), or accepted with finite results and Rm in [0, 1]. Never
//! a panic.

use proptest::prelude::*;
use smact_actuator::{ActuatorModel, ActuatorSpec, Drive};
use smact_fiber::{FiberModel, Material};

/// A value for a TOML field: ordinary, huge, tiny, negative, zero, or of
/// the wrong type.
fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        (-3.0..3.0f64).prop_map(|e| format!("{:e}", 10f64.powf(e))),
        (-308.0..308.0f64).prop_map(|e| format!("{:e}", 10f64.powf(e))),
        (-308.0..308.0f64).prop_map(|e| format!("{:e}", -(10f64.powf(e)))),
        Just("0.0".to_string()),
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("\"six\"".to_string()),
        Just("true".to_string()),
        Just("[1.0, 2.0]".to_string()),
        (0u64..100_000).prop_map(|n| n.to_string()),
    ]
}

/// The full key path of each `key = ...` line of `text`, in order, as
/// error messages write it: `section.key` below a `[section]` header,
/// `array[i].key` in the `i`-th table of an `[[array]]`.
fn key_lines(text: &str) -> Vec<Option<String>> {
    let mut section = String::new();
    let mut arrays: std::collections::HashMap<String, usize> = Default::default();
    text.lines()
        .map(|l| {
            let t = l.trim();
            if let Some(name) = t.strip_prefix("[[").and_then(|t| t.strip_suffix("]]")) {
                let name = name.trim().to_string();
                let i = arrays.entry(name.clone()).or_insert(0);
                section = format!("{name}[{i}]");
                *i += 1;
                return None;
            }
            if let Some(name) = t.strip_prefix('[').and_then(|t| t.strip_suffix(']')) {
                section = name.trim().to_string();
                return None;
            }
            let (k, _) = t.split_once('=')?;
            let k = k.trim();
            if k.is_empty() || k.starts_with('#') {
                return None;
            }
            Some(if section.is_empty() {
                k.to_string()
            } else {
                format!("{section}.{k}")
            })
        })
        .collect()
}

/// `text` with the line of key path `key` set to `v`.
fn set(text: &str, key: &str, v: &str) -> String {
    text.lines()
        .zip(key_lines(text))
        .map(|(l, k)| match k {
            Some(k) if k == key => {
                let bare = key.rsplit('.').next().unwrap_or(key);
                format!("{bare} = {v}")
            }
            _ => l.to_string(),
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The full key paths of `text`.
fn keys(text: &str) -> Vec<String> {
    key_lines(text).into_iter().flatten().collect()
}

/// Whether `msg` names `key` as a whole key path: not as a part of a longer
/// one (`disks` is not named by `disks_total`, `ep_mpa` not by
/// `material.ep_mpa`).
fn names(msg: &str, key: &str) -> bool {
    let part = |c: char| c.is_ascii_alphanumeric() || c == '_' || c == '.';
    msg.match_indices(key).any(|(i, _)| {
        let before = msg[..i].chars().next_back();
        let after = msg[i + key.len()..].chars().next();
        !before.is_some_and(part) && !after.is_some_and(|c| c.is_ascii_alphanumeric() || c == '_')
    })
}

/// A refusal must name a key the case changed (the base file is valid, so
/// the fault is in a changed field), by its full path, not merely some key
/// of the file.
fn check_error_names_a_changed_key(msg: &str, changed: &[&str]) -> Result<(), TestCaseError> {
    prop_assert!(
        changed.iter().any(|k| names(msg, k)),
        "no changed key {changed:?} in: {msg}"
    );
    Ok(())
}

#[test]
fn names_matches_whole_key_paths_only() {
    assert!(names("disks = 1 is invalid", "disks"));
    assert!(names(
        "material: material.ep_mpa = 0 is invalid",
        "material.ep_mpa"
    ));
    assert!(!names("disks_total = 1 is invalid", "disks"));
    assert!(!names("material.ep_mpa = 0 is invalid", "ep_mpa"));
    assert!(!names("no key here", "disks"));
    // A key at the end of a sentence is still named.
    assert!(names("must be below disks.", "disks"));
}

#[test]
fn set_changes_the_line_of_a_key_path_only() {
    let text = "a = 1\n[t]\na = 2\nb = 3";
    assert_eq!(keys(text), ["a", "t.a", "t.b"]);
    assert_eq!(set(text, "t.a", "9"), "a = 1\n[t]\na = 9\nb = 3");
    assert_eq!(set(text, "a", "9"), "a = 9\n[t]\na = 2\nb = 3");
    let text = "[[f.p]]\nc = 1\n[[f.p]]\nc = 2";
    assert_eq!(keys(text), ["f.p[0].c", "f.p[1].c"]);
    assert_eq!(set(text, "f.p[1].c", "9"), "[[f.p]]\nc = 1\n[[f.p]]\nc = 9");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    #[test]
    fn random_material_files_are_refused_by_key_or_give_finite_results(
        preset in 0usize..3,
        changes in prop::collection::vec((0usize..64, value()), 1..4),
    ) {
        let base = ["thesis-niti", "thesis-niti-fitted", "flexinol-lt"][preset];
        let mut text = Material::preset(base).unwrap().to_toml_string();
        let ks = keys(&text);
        for (k, v) in &changes {
            text = set(&text, &ks[k % ks.len()], v);
        }
        let changed: Vec<&str> = changes.iter().map(|(k, _)| ks[k % ks.len()].as_str()).collect();
        match Material::from_toml_str(&text) {
            Err(e) => check_error_names_a_changed_key(&e.to_string(), &changed)?,
            Ok(m) => {
                let f = FiberModel::new(&m).unwrap();
                let mut s = f.rest_state();
                for k in 0..20 {
                    f.step_stress(&mut s, if k < 10 { 0.3 } else { 0.0 }, 0.01, 100.0);
                    prop_assert!(s.temperature_c.is_finite() && s.strain.is_finite());
                    prop_assert!((0.0..=1.0).contains(&s.phase.rm));
                }
            }
        }
    }

    #[test]
    fn random_actuator_files_are_refused_by_key_or_give_finite_results(
        preset in 0usize..3,
        changes in prop::collection::vec((0usize..64, value()), 1..4),
    ) {
        let base = ["thesis-prototype", "microgripper-a", "muscle-100um"][preset];
        let mut text = ActuatorSpec::preset(base).unwrap().to_toml_string();
        let ks = keys(&text);
        for (k, v) in &changes {
            text = set(&text, &ks[k % ks.len()], v);
        }
        let changed: Vec<&str> = changes.iter().map(|(k, _)| ks[k % ks.len()].as_str()).collect();
        match ActuatorSpec::from_toml_str(&text) {
            Err(e) => check_error_names_a_changed_key(&e.to_string(), &changed)?,
            Ok(spec) => {
                let m = ActuatorModel::new(&spec).unwrap();
                for drive in [Drive::AUSTENITE, Drive::MARTENSITE] {
                    let ph = m.phase(&drive).unwrap();
                    for p in m.curve(&ph, 1.0, 5) {
                        prop_assert!(p.force_n.is_finite() && p.stress_mpa.is_finite());
                    }
                }
                prop_assert!(m.resistance_ohm().is_finite() && m.mass().total_g.is_finite());
            }
        }
    }
}
