//! Structured random `--set` overrides of a scenario through parse,
//! validation and the first steps of the simulator, bounded for CI (issue
//! 14, the CI side of the `set_expr` and `scenario_toml` fuzz targets):
//! either an error that names a key the case changed (by its full path),
//! or finite results with Rm in [0, 1].

use proptest::prelude::*;
use smact_sim::{ScenarioDoc, Simulator};

const BASE: &str = r#"name = "pulse"
[actuator]
preset = "thesis-prototype"
[load]
kind = "spring"
stiffness_n_per_mm = 0.5
preload_n = 4.0
[input]
kind = "pulse"
amplitude_a = 6.0
width_s = 0.05
start_s = 0.0
[time]
duration_s = 0.1
step_s = 1.0e-3
[output]
every = 10
"#;

const KEYS: [&str; 10] = [
    "input.amplitude_a",
    "input.width_s",
    "input.start_s",
    "time.duration_s",
    "time.step_s",
    "load.stiffness_n_per_mm",
    "load.preload_n",
    "output.every",
    "actuator.initial_temperature_c",
    "output.motion_threshold_mm",
];

fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        (-3.0..1.0f64).prop_map(|e| format!("{:e}", 10f64.powf(e))),
        (-308.0..308.0f64).prop_map(|e| format!("{:e}", 10f64.powf(e))),
        (-308.0..308.0f64).prop_map(|e| format!("{:e}", -(10f64.powf(e)))),
        Just("0".to_string()),
        Just("nan".to_string()),
        Just("-inf".to_string()),
        Just("six".to_string()),
        Just("true".to_string()),
        Just("[1.0, 2.0, 3.0]".to_string()),
        (-5i64..100).prop_map(|n| n.to_string()),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn random_overrides_are_refused_by_key_or_run_finite(
        changes in prop::collection::vec((0usize..KEYS.len(), value()), 1..4),
    ) {
        let mut doc = ScenarioDoc::parse(BASE).unwrap();
        for (k, v) in &changes {
            doc.set_assignment(&format!("{}={v}", KEYS[*k])).unwrap();
        }
        // The keys this case changed, by their full paths: a refusal must
        // name one of them (the base scenario is valid, so the fault is in a
        // changed field), not merely some key of the scenario.
        let changed: Vec<&str> = changes.iter().map(|(k, _)| KEYS[*k]).collect();
        let named = |msg: &str| changed.iter().any(|k| msg.contains(k));
        let scenario = match doc.scenario() {
            Ok(s) => s,
            Err(e) => {
                let msg = e.to_string();
                prop_assert!(named(&msg), "no changed key {changed:?} in: {msg}");
                return Ok(());
            }
        };
        let sim = match Simulator::new(&scenario) {
            Ok(s) => s,
            Err(e) => {
                let msg = e.to_string();
                prop_assert!(named(&msg), "no changed key {changed:?} in: {msg}");
                return Ok(());
            }
        };
        let mut s = sim.initial_state().unwrap();
        for _ in 0..sim.steps().min(20) {
            if sim.step(&mut s).is_err() {
                break;
            }
            let a = &s.actuators[0];
            prop_assert!(a.stroke_mm.is_finite() && a.force_n.is_finite());
            prop_assert!(a.fiber.temperature_c.is_finite());
            prop_assert!((0.0..=1.0).contains(&a.fiber.phase.rm));
        }
    }
}

#[test]
fn each_key_given_a_value_of_the_wrong_kind_is_named_in_its_refusal() {
    // The deterministic corner of the proptest: every key, one wrong value
    // at a time (a word, a flag, an array, NaN): refused, naming that key.
    for key in KEYS {
        for v in ["six", "true", "[1.0, 2.0, 3.0]", "nan"] {
            let mut doc = ScenarioDoc::parse(BASE).unwrap();
            doc.set_assignment(&format!("{key}={v}")).unwrap();
            let msg = match doc.scenario() {
                Err(e) => e.to_string(),
                Ok(s) => match Simulator::new(&s) {
                    Err(e) => e.to_string(),
                    Ok(_) => panic!("{key}={v} was accepted"),
                },
            };
            assert!(msg.contains(key), "{key}={v}: {msg}");
        }
    }
}

#[test]
fn huge_duration_step_count_refusal_names_both_time_fields_in_exponent_form() {
    // The proptest's regression seed (random_inputs.proptest-regressions):
    // time.duration_s = 5.606334278743326e251 s at time.step_s = 1e-3 s was
    // refused as `time.step_s = 0.001 is invalid: gives ... steps over <252
    // digits> s`, naming only the step. The count is
    // 5.606334278743326e251 / 1e-3 = 5.606334278743326e254 steps, beyond the
    // limit of 1e10 (smact_sim::MAX_STEPS).
    let mut doc = ScenarioDoc::parse(BASE).unwrap();
    doc.set_assignment("time.duration_s=5.606334278743326e251")
        .unwrap();
    let msg = doc.scenario().unwrap_err().to_string();
    assert_eq!(
        msg,
        "time.duration_s / time.step_s = 5.606334278743326e254 is invalid: the number of \
         steps (time.duration_s = 5.606334278743326e251 s over time.step_s = 0.001 s) must be \
         at most 1e10: a shorter time.duration_s or a longer time.step_s"
    );
    // Just beyond the limit from the other field: 2e7 s / 1e-3 s = 2e10 steps.
    let mut doc = ScenarioDoc::parse(BASE).unwrap();
    doc.set_assignment("time.duration_s=2e7").unwrap();
    let msg = doc.scenario().unwrap_err().to_string();
    assert!(
        msg.starts_with("time.duration_s / time.step_s = 2e10 is invalid")
            && msg.contains("time.duration_s = 20000000 s over time.step_s = 0.001 s")
            && msg.contains("must be at most 1e10"),
        "{msg}"
    );
    // A step small enough for the count: 0.1 s / 1e-12 s = 1e11 steps.
    let mut doc = ScenarioDoc::parse(BASE).unwrap();
    doc.set_assignment("time.step_s=1e-12").unwrap();
    let msg = doc.scenario().unwrap_err().to_string();
    assert!(
        msg.contains("time.duration_s = 0.1 s over time.step_s = 1e-12 s"),
        "{msg}"
    );
    // At the limit it is accepted: 1e4 s / 1e-6 s = 1e10 steps (the f64
    // quotient of the two decimal values is exactly 1e10, not one ulp above).
    let mut doc = ScenarioDoc::parse(BASE).unwrap();
    doc.set_assignment("time.duration_s=1e4").unwrap();
    doc.set_assignment("time.step_s=1e-6").unwrap();
    assert!(doc.scenario().is_ok());
}
