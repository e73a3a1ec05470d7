//! Reliability of scenario input (issue 14, class 8): type errors name the
//! full key path, with line and column when the text is known.

use smact_sim::ScenarioDoc;

const BASE: &str = r#"name = "pulse"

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

fn error_of(text: &str) -> String {
    ScenarioDoc::parse(text)
        .unwrap()
        .scenario()
        .unwrap_err()
        .to_string()
}

#[test]
fn base_scenario_is_valid() {
    // The other tests change one field of it: it must be valid as it stands.
    ScenarioDoc::parse(BASE).unwrap().scenario().unwrap();
}

#[test]
fn scenario_type_error_names_the_key_path_with_line_and_column() {
    // `amplitude_a = "six"` is on line 12 (counting from `name` on line 1); its
    // value starts after `amplitude_a = `, 14 characters in: column 15.
    let text = BASE.replace("amplitude_a = 6.0", "amplitude_a = \"six\"");
    let msg = error_of(&text);
    assert!(
        msg.contains("`input.amplitude_a` (line 12, column 15)"),
        "{msg}"
    );
    assert!(msg.contains("\"six\""), "{msg}");
}

#[test]
fn set_with_a_wrong_type_names_the_key() {
    let mut doc = ScenarioDoc::parse(BASE).unwrap();
    doc.set_assignment("time.step_s=true").unwrap();
    let msg = doc.scenario().unwrap_err().to_string();
    assert!(msg.contains("`time.step_s`"), "{msg}");
    assert!(msg.contains("true"), "{msg}");
    // And where the value came from.
    assert!(msg.contains("(set by --set time.step_s=true)"), "{msg}");
}

#[test]
fn regression_set_of_an_array_entry_is_refused_as_such() {
    // `--set monte_carlo.vary[0].sd=-1` made a table named `vary[0]` and
    // was refused later as "not a key of [monte_carlo] (allowed: runs,
    // seed, vary)", though `vary` is one.
    let mut doc = ScenarioDoc::parse(BASE).unwrap();
    let e = doc
        .set_assignment("monte_carlo.vary[0].sd=-1")
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("--set = monte_carlo.vary[0].sd is invalid: `vary[0]` indexes an array"),
        "{e}"
    );
    let e = doc
        .set_assignment("load.force n=3")
        .unwrap_err()
        .to_string();
    assert!(e.contains("`force n` is not a name"), "{e}");
    // Neither changed the document: it is the file's scenario still.
    assert_eq!(
        doc.scenario().unwrap(),
        ScenarioDoc::parse(BASE).unwrap().scenario().unwrap()
    );
}

#[test]
fn set_of_a_negative_count_names_the_key() {
    let mut doc = ScenarioDoc::parse(BASE).unwrap();
    doc.set_assignment("output.every=-1").unwrap();
    let msg = doc.scenario().unwrap_err().to_string();
    assert!(msg.contains("`output.every`"), "{msg}");
    assert!(msg.contains("-1"), "{msg}");
}

#[test]
fn three_element_point_names_its_index() {
    let text = BASE.replace(
        "kind = \"pulse\"\namplitude_a = 6.0\nwidth_s = 0.05",
        "kind = \"piecewise-linear\"\npoints = [[0.0, 0.0], [0.05, 6.0, 1.0]]",
    );
    let msg = error_of(&text);
    assert!(msg.contains("`input.points.1`"), "{msg}");
    assert!(msg.contains("line 12"), "{msg}");
}

#[test]
fn unknown_key_inside_a_tagged_table_names_its_path() {
    let text = BASE.replace("width_s = 0.05", "width_s = 0.05\nwidht_s = 0.05");
    let msg = error_of(&text);
    assert!(msg.contains("`input.widht_s`"), "{msg}");
}

#[test]
fn sweep_whose_total_steps_exceed_the_limit_is_refused_before_any_run() {
    // 1000 values of 1e8 steps each (1e4 s at 0.1 ms) are 1e11 steps, ten
    // times the limit of one run (smact_sim::MAX_STEPS = 1e10).
    let text = BASE.replace(
        "duration_s = 0.1\nstep_s = 1.0e-3",
        "duration_s = 1.0e4\nstep_s = 1.0e-4",
    ) + "\n[sweep]\nkey = \"input.amplitude_a\"\nfrom = 1.0\nto = 10.99\nstep = 0.01\n";
    let err = ScenarioDoc::parse(&text)
        .unwrap()
        .expand_sweep()
        .unwrap_err()
        .to_string();
    assert!(err.contains("sweep") && err.contains("1000 runs"), "{err}");
    assert!(err.contains("1e10"), "{err}");
}

/// A pulse train on the prototype holding a 3 N dead weight: 12 A pulses of
/// 60 ms every 0.5 s (the `sim_steps/single_force/pulse_train` benchmark,
/// which heats the fibers through their transformation and lets them cool
/// back), `cycles` periods at 1 ms.
fn pulse_train(cycles: u32) -> smact_sim::Simulator {
    let text = format!(
        r#"name = "steady"
[actuator]
preset = "thesis-prototype"
[load]
kind = "constant-force"
force_n = 3.0
[input]
kind = "pulse-train"
amplitude_a = 12.0
width_s = 0.06
period_s = 0.5
[time]
duration_s = {}
step_s = 1.0e-3
"#,
        0.5 * cycles as f64
    );
    let s = ScenarioDoc::parse(&text).unwrap().scenario().unwrap();
    smact_sim::Simulator::new(&s).unwrap()
}

#[test]
fn periodic_steady_state_does_not_drift_over_ten_thousand_cycles() {
    // The thermal model is dissipative (every step multiplies the distance
    // between two temperature histories by exp(-a dt) < 1), and the phase and
    // the strain follow the temperature and the load, so the state at the
    // start of a cycle converges to one periodic state and rounding cannot
    // accumulate: the starts of cycle 100 and of cycle 10,000 agree to 1e-9
    // mm, 1e-9 C and 1e-9 in Rm (a thousand times the rounding of one step).
    // Each pulse transforms the fibers (Rm below 0.5 at its end), so the
    // periodic state is a moving one.
    let cycles = 10_000u64;
    let sim = pulse_train(cycles as u32);
    let steps_per_cycle = 500u64;
    let mut s = sim.initial_state().unwrap();
    let mut at_100 = None;
    let mut moved = 1.0f64;
    while s.step < sim.steps() {
        sim.step(&mut s).unwrap();
        if s.step % steps_per_cycle == 60 {
            // At the end of a pulse the fibers have transformed: the test
            // is about a state that moves, not one at rest.
            moved = moved.min(s.actuators[0].fiber.phase.rm);
        }
        if s.step % steps_per_cycle == 0 {
            let a = &s.actuators[0];
            for v in [a.stroke_mm, a.fiber.temperature_c, a.fiber.phase.rm] {
                assert!(v.is_finite());
            }
            if s.step == 100 * steps_per_cycle {
                at_100 = Some((a.stroke_mm, a.fiber.temperature_c, a.fiber.phase.rm));
            }
        }
    }
    assert_eq!(s.step, cycles * steps_per_cycle);
    assert!(
        moved < 0.5,
        "the pulses leave Rm at {moved}: nothing transforms"
    );
    let (x, t, rm) = at_100.unwrap();
    let a = &s.actuators[0];
    assert!(
        (a.stroke_mm - x).abs() <= 1e-9,
        "stroke drifted {}",
        a.stroke_mm - x
    );
    assert!((a.fiber.temperature_c - t).abs() <= 1e-9, "T drifted");
    assert!((a.fiber.phase.rm - rm).abs() <= 1e-9, "Rm drifted");
}

/// Peak resident memory of this process, kB (Linux; `None` elsewhere).
fn peak_rss_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

#[test]
#[ignore = "10^8 steps: about 20 s in the dev profile; run with --ignored (or --release --ignored)"]
fn hundred_million_steps_run_in_constant_memory() {
    // Stepping writes into one caller-owned state (no sink, no trace): the
    // memory of the run is the size of SimState whatever the count. The peak
    // resident memory after 1e6 steps and after 1e8 must agree to 1 MB (a
    // run that kept one f64 per step would need 800 MB more).
    let sim = pulse_train(200_000); // 1e5 s at 1 ms = 1e8 steps
    let mut s = sim.initial_state().unwrap();
    let mut early = None;
    while s.step < sim.steps() {
        sim.step(&mut s).unwrap();
        if s.step == 1_000_000 {
            early = peak_rss_kb();
        }
    }
    assert_eq!(s.step, 100_000_000);
    assert!(s.actuators[0].stroke_mm.is_finite());
    if let (Some(a), Some(b)) = (early, peak_rss_kb()) {
        assert!(b <= a + 1024, "peak memory grew from {a} kB to {b} kB");
    }
}

#[test]
fn array_where_a_number_belongs_names_the_key() {
    // Found by the random-override proptest: `--set input.amplitude_a=[1.0,
    // 2.0, 3.0]` said only "at `input`: invalid type: sequence".
    let mut doc = ScenarioDoc::parse(BASE).unwrap();
    doc.set_assignment("input.amplitude_a=[1.0, 2.0, 3.0]")
        .unwrap();
    let msg = doc.scenario().unwrap_err().to_string();
    assert!(msg.contains("`input.amplitude_a`"), "{msg}");
}

#[test]
fn two_fields_of_the_same_wrong_value_are_both_named() {
    // Found by the random-override proptest: with `amplitude_a` and `width_s`
    // both "six", serde's message cannot say which one it met first inside
    // the tagged input table, so both are named.
    let mut doc = ScenarioDoc::parse(BASE).unwrap();
    doc.set_assignment("input.amplitude_a=six").unwrap();
    doc.set_assignment("input.width_s=six").unwrap();
    let msg = doc.scenario().unwrap_err().to_string();
    assert!(
        msg.contains("input.amplitude_a") && msg.contains("input.width_s"),
        "{msg}"
    );
}

#[test]
fn regression_a_callers_inputs_beyond_a_run_are_refused_and_leave_the_state() {
    // The audit of the Python and FMU fronts (2026-12-25): an external force
    // of 1e200 N was accepted and the actuator reported slack (force 0: the
    // load overflowed in the equilibrium); a communication step of 1e308 s
    // stepped for ever (and from about 1e12 steps on, `time_s + step_s`
    // rounds to `time_s`); a batch asked for 1e15 scheduled steps too.
    use smact_sim::{Batch, Inputs, Simulator};
    let sim = Simulator::new(&ScenarioDoc::parse(BASE).unwrap().scenario().unwrap()).unwrap();
    let mut s = sim.initial_state().unwrap();
    let before = format!("{s:?}");
    let push = |f: f64| Inputs {
        external_force_n: f,
        ..Inputs::current(1.0)
    };
    let e = sim.step_with_inputs(&mut s, push(1e200)).unwrap_err();
    assert_eq!(e.field(), Some("external_force_n"), "{e}");
    assert!(e.to_string().contains("at most 1e6 N"), "{e}");
    // 1e10 steps of 1e-3 s is 1e7 s: the most a state may reach.
    let e = sim
        .advance(&mut s, Inputs::current(1.0), 1e308)
        .unwrap_err();
    assert_eq!(e.field(), Some("h_s"), "{e}");
    assert!(e.to_string().contains("(10000000 s)"), "{e}");
    assert!(
        sim.advance(&mut s, Inputs::current(0.0), 1e7 + 1.0)
            .is_err()
    );
    assert_eq!(format!("{s:?}"), before, "a refused input leaves the state");
    // A force within the bound that the actuator cannot hold names the
    // external force beside the load's own.
    let e = sim
        .step_with_inputs(&mut s, push(1e5))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("(set by load.force_n and external_force_n)"),
        "{e}"
    );
    // The refusal names what was asked: one more step of a state at the
    // limit (1e7 s) names its time, a batch's run its steps (they were all
    // "h_s", which neither call has).
    let mut end = s;
    end.time_s = 1e7;
    let e = sim
        .step_with_inputs(&mut end, Inputs::current(0.0))
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("time_s = 10000000 is invalid: takes the state from t = 10000000 s"),
        "{e}"
    );
    let mut b = Batch::new(vec![sim.clone(), sim]).unwrap();
    let e = b
        .run_scheduled(1_000_000_000_000_000)
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("lane 0: steps = 1e15 is invalid"), "{e}");
}

#[test]
fn regression_a_count_is_swept_as_integers_and_refused_by_a_distribution() {
    // The review of 2026-12-25: `[sweep] key = "actuator.spec.wires"` wrote
    // each value as a TOML float and every run was refused ("invalid type:
    // floating point 1.0, expected u32"); a Monte Carlo draw of it failed in
    // every run the same way, after all of them ran.
    let text = r#"
        [actuator.spec]
        name = "wire"
        offset_angle_deg = 0.0
        wires = 1
        length_mm = 100.0
        disks = 2
        disk_diameter_mm = 2.0
        notches = 1
        fiber_diameter_mm = 0.1524
        material = "flexinol-lt-150um"
        [load]
        kind = "constant-force"
        force_n = 2.5
        [input]
        kind = "off"
        [time]
        duration_s = 0.01
        step_s = 1e-3
    "#;
    let swept = format!("{text}\n[sweep]\nkey = \"actuator.spec.wires\"\nvalues = [1, 2, 3]\n");
    let runs = ScenarioDoc::parse(&swept).unwrap().expand_sweep().unwrap();
    let wires: Vec<Option<u32>> = runs
        .iter()
        .map(|(_, s)| s.actuator.spec.as_ref().unwrap().wires)
        .collect();
    assert_eq!(wires, [Some(1), Some(2), Some(3)]);
    let drawn = format!(
        "{text}\n[monte_carlo]\nruns = 10\n[[monte_carlo.vary]]\nkey = \"actuator.spec.wires\"\n\
         dist = \"uniform\"\nlow = 1\nhigh = 3\n"
    );
    let e = smact_sim::monte_carlo::MonteCarlo::from_doc(&ScenarioDoc::parse(&drawn).unwrap())
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("monte_carlo.vary[0].key = actuator.spec.wires = 1 is invalid: is a count"),
        "{e}"
    );
    // A real number written as an integer (`force_n = 2`) is no count: it
    // is drawn as before (the first version of this refusal took any
    // integer in the file for a count, and refused `--set actuator.ambient_c=30`).
    let real = format!(
        "{}\n[monte_carlo]\nruns = 10\n[[monte_carlo.vary]]\nkey = \"load.force_n\"\n\
         dist = \"uniform\"\nlow = 1\nhigh = 3\n",
        text.replace("force_n = 2.5", "force_n = 2")
    );
    let mc = smact_sim::monte_carlo::MonteCarlo::from_doc(&ScenarioDoc::parse(&real).unwrap())
        .unwrap()
        .unwrap();
    assert_eq!(mc.vary[0].key, "load.force_n");
}
