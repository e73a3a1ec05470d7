//! The harness of every fuzz target: each input goes through parse,
//! validation and the first steps of the model, and everything the model
//! returns for an accepted input must be finite (Rm in [0, 1]). A panic, an
//! abort or a failed assertion is a finding (docs/RELIABILITY.md).

use smact_actuator::{ActuatorModel, ActuatorSpec, Drive};
use smact_bend::{Bend, BendAngle, BendConfig};
use smact_fiber::calibrate::{ThermalSample, fit_thermal};
use smact_fiber::isobaric::{IsobaricLoop, isobaric_loop};
use smact_fiber::{FiberModel, Material};
use smact_sim::{ScenarioDoc, Simulator};

/// Steps of a simulation the harness takes (the first steps of the model).
const SIM_STEPS: u64 = 20;

fn finite(what: &str, v: f64) {
    assert!(v.is_finite(), "{what} = {v} for an accepted input");
}

/// A material file: parsed, validated, heated and cooled a few steps.
pub fn material_toml(text: &str) {
    let Ok(m) = Material::from_toml_str(text) else {
        return;
    };
    fiber_steps(&m);
}

fn fiber_steps(m: &Material) {
    let Ok(f) = FiberModel::new(m) else {
        return;
    };
    let mut s = f.rest_state();
    for k in 0..10 {
        let current = if k < 5 { 0.5 } else { 0.0 };
        // A dead load of 100 MPa, as the isobaric experiments hold.
        f.step_stress(&mut s, current, 0.01, 100.0);
        finite("temperature_c", s.temperature_c);
        finite("strain", s.strain);
        finite("stress_mpa", s.stress_mpa);
        assert!((0.0..=1.0).contains(&s.phase.rm), "rm = {}", s.phase.rm);
    }
}

/// An actuator file: parsed, validated, its force-stroke points and derived
/// figures evaluated.
pub fn actuator_toml(text: &str) {
    let Ok(spec) = ActuatorSpec::from_toml_str(text) else {
        return;
    };
    let Ok(model) = ActuatorModel::new(&spec) else {
        return;
    };
    for drive in [Drive::AUSTENITE, Drive::MARTENSITE] {
        let Ok(phase) = model.phase(&drive) else {
            continue;
        };
        for p in model.curve(&phase, 1.0, 5) {
            finite("force_n", p.force_n);
            finite("stress_mpa", p.stress_mpa);
        }
    }
    finite("resistance_ohm", model.resistance_ohm());
    finite("mass", model.mass().total_g);
    finite("wire_length_mm", model.wire_length_mm());
}

/// A scenario file: parsed, validated, compiled and stepped.
pub fn scenario_toml(text: &str) {
    let Ok(doc) = ScenarioDoc::parse(text) else {
        return;
    };
    scenario_steps(&doc);
}

fn scenario_steps(doc: &ScenarioDoc) {
    // A frequency response: every frequency's grid, and the first steps of
    // up to three of its runs.
    let runs: Vec<smact_sim::Scenario> =
        match smact_sim::frequency::FrequencyResponse::from_doc(doc) {
            Ok(Some(fr)) => {
                for k in 0..fr.frequencies.len() {
                    let g = fr.grid(k);
                    finite("frequency_hz", g.frequency_hz);
                    assert!(g.steps_per_cycle >= 20 && g.cycles >= 2, "{g:?}");
                }
                (0..fr.frequencies.len().min(3))
                    .filter_map(|k| fr.scenario(k).ok().map(|(_, s)| s))
                    .collect()
            }
            Err(_) => return,
            Ok(None) => match doc.expand_sweep() {
                Ok(runs) => runs.into_iter().map(|(_, s)| s).collect(),
                Err(_) => return,
            },
        };
    for scenario in runs.into_iter().take(3) {
        let Ok(sim) = Simulator::new(&scenario) else {
            continue;
        };
        let Ok(mut s) = sim.initial_state() else {
            continue;
        };
        for _ in 0..SIM_STEPS.min(sim.steps()) {
            if sim.step(&mut s).is_err() {
                break;
            }
            finite("time_s", s.time_s);
            for a in &s.actuators[..sim.actuator_count()] {
                finite("stroke_mm", a.stroke_mm);
                finite("force_n", a.force_n);
                finite("temperature_c", a.fiber.temperature_c);
                assert!((0.0..=1.0).contains(&a.fiber.phase.rm));
            }
        }
    }
}

/// A bend config: parsed, built, bent, and its statics model built.
pub fn bend_toml(text: &str) {
    let Ok(cfg) = BendConfig::from_toml_str(text) else {
        return;
    };
    let Ok(act) = cfg.build() else {
        return;
    };
    if let Ok(b) = Bend::new(0.3, BendAngle::Total(0.5))
        && let Ok(bent) = act.bend(&b)
    {
        for k in 0..bent.fiber_count() {
            finite("fiber_strain", bent.fiber_strain(k));
        }
    }
    if let Ok(st) = cfg.statics_model() {
        finite("tension", st.fiber_tension_n(120.0, 0.01));
    }
}

/// A current table (`time_s,current_a` rows) as a scenario's table input.
pub fn current_table(text: &str) {
    let mut t = Vec::new();
    let mut i = Vec::new();
    for line in text.lines().skip(1).take(256) {
        let mut cells = line.split(',').map(str::trim);
        let (Some(a), Some(b)) = (cells.next(), cells.next()) else {
            return;
        };
        let (Ok(a), Ok(b)) = (a.parse::<f64>(), b.parse::<f64>()) else {
            return;
        };
        t.push(toml::Value::Float(a));
        i.push(toml::Value::Float(b));
    }
    let mut doc = ScenarioDoc::parse(BASE_SCENARIO).expect("the base scenario parses");
    doc.set("input.kind", toml::Value::String("table".into()))
        .expect("a key");
    doc.remove("input.amplitude_a");
    doc.remove("input.width_s");
    doc.set("input.time_s", toml::Value::Array(t))
        .expect("a key");
    doc.set("input.current_a", toml::Value::Array(i))
        .expect("a key");
    scenario_steps(&doc);
}

/// A temperature record (`time_s,current_a,temperature_c` rows) calibrated.
pub fn calibration_csv(text: &str) {
    let mut rec = Vec::new();
    let rows = text.lines().filter(|l| !l.trim_start().starts_with('#'));
    for line in rows.skip(1).take(64) {
        let v: Vec<f64> = line
            .split(',')
            .filter_map(|c| c.trim().parse().ok())
            .collect();
        if v.len() != 3 {
            return;
        }
        rec.push(ThermalSample {
            time_s: v[0],
            current_a: v[1],
            temperature_c: v[2],
        });
    }
    let guess = smact_fiber::ThermalModel::linear(2120.0, 2.0, 25.0);
    if let Ok(fit) = fit_thermal(&rec, guess, rec.len() % 2 == 0) {
        finite("C", fit.model.c);
        finite("a", fit.model.a);
        finite("rms", fit.rms_residual_c);
        assert!(fit.model.c > 0.0 && fit.model.a > 0.0);
    }
}

/// An isobaric loop file: parsed, validated, and the model's loop at its
/// stress.
pub fn isobaric_data(text: &str) {
    let Ok(l) = IsobaricLoop::parse("fuzz", text) else {
        return;
    };
    let m = Material::preset("flexinol-fitted").expect("a preset");
    let f = FiberModel::new(&m).expect("a valid preset");
    let stress = l.mean_stress_mpa();
    finite("mean stress", stress);
    for p in isobaric_loop(&f, stress.clamp(0.0, 1000.0), 20.0, 140.0, 21) {
        finite("strain", p.strain);
    }
}

/// `--set KEY=VALUE` lines applied to a base scenario, which is then run.
pub fn set_expr(text: &str) {
    let mut doc = ScenarioDoc::parse(BASE_SCENARIO).expect("the base scenario parses");
    for line in text.lines().take(8) {
        if doc.set_assignment(line).is_err() {
            return;
        }
    }
    scenario_steps(&doc);
}

/// The scenario the table and `--set` targets start from.
pub const BASE_SCENARIO: &str = r#"
name = "fuzz"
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
duration_s = 0.1
step_s = 1.0e-3
"#;
