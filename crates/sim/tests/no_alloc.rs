//! The stepping loop allocates nothing: a counting global allocator watches
//! `Simulator::step` (and a decimated run into a pre-reserved recorder), and
//! the external-input stepping (`step_with_inputs`, `advance`, `sample`).

use std::sync::atomic::Ordering;

use smact_sim::{Inputs, Recorder, ScenarioDoc, Simulator};

mod counting;
use counting::ALLOCS;

const CASES: [&str; 6] = [
    // Dead weight, pulse train through heating and cooling.
    r#"
    [actuator]
    preset = "thesis-prototype"
    [load]
    kind = "constant-force"
    force_n = 3.0
    [input]
    kind = "pulse-train"
    amplitude_a = 8.0
    width_s = 0.04
    period_s = 0.2
    [time]
    duration_s = 0.6
    step_s = 1e-4
    "#,
    // The antagonistic pair.
    r#"
    [actuator]
    preset = "thesis-prototype"
    initial_temperature_c = 80.0
    [load]
    kind = "antagonist"
    prestretch_mm = 6.0
    [load.actuator]
    preset = "thesis-prototype"
    [input]
    kind = "pulse"
    amplitude_a = 7.8
    width_s = 0.05
    [time]
    duration_s = 0.3
    step_s = 1e-4
    "#,
    // A mass, a spring and a piecewise-linear current.
    r#"
    [actuator]
    preset = "thesis-prototype"
    [load]
    kind = "spring"
    stiffness_n_per_mm = 0.5
    preload_n = 4.0
    [input]
    kind = "piecewise-linear"
    points = [[0.0, 0.0], [0.05, 9.0], [0.1, 0.0]]
    [dynamics]
    mass_g = 5.0
    damping_n_s_per_mm = 0.001
    [time]
    duration_s = 0.3
    step_s = 1e-4
    "#,
    // Closed loop, predictive: every sample steps copies of the state ahead.
    r#"
    [actuator]
    preset = "thesis-prototype"
    initial_temperature_c = 80.0
    [load]
    kind = "antagonist"
    prestretch_mm = 6.0
    [load.actuator]
    preset = "thesis-prototype"
    [input]
    kind = "controller"
    law = "predictive"
    target_mm = [[0.0, 0.5], [0.15, 1.0]]
    high_a = 7.8
    low_a = 1.0
    band_mm = 0.005
    sample_s = 5e-3
    horizon_s = 1e-2
    resolution_mm = 0.001
    window_s = 0.1
    [time]
    duration_s = 0.3
    step_s = 1e-4
    "#,
    // Closed loop, PID (the example: the prototype pair with a mass): the
    // integral and the last reading live in the state.
    include_str!("../../../examples/control-pid.toml"),
    // Closed loop, switching, with a mass (sub-stepped dynamics).
    r#"
    [actuator]
    preset = "thesis-prototype"
    initial_temperature_c = 80.0
    [load]
    kind = "antagonist"
    prestretch_mm = 6.0
    [load.actuator]
    preset = "thesis-prototype"
    [dynamics]
    mass_g = 7.0
    damping_n_s_per_mm = 0.0005
    [input]
    kind = "controller"
    target_mm = 1.0
    high_a = 7.8
    low_a = 1.0
    sample_s = 1e-3
    window_s = 0.1
    [time]
    duration_s = 0.3
    step_s = 1e-4
    "#,
];

#[test]
fn stepping_allocates_nothing() {
    counting::track_this_thread();
    for text in CASES {
        let sim = Simulator::new(&ScenarioDoc::parse(text).unwrap().scenario().unwrap()).unwrap();
        let mut s = sim.initial_state().unwrap();
        let before = ALLOCS.load(Ordering::SeqCst);
        for _ in 0..sim.steps() {
            sim.step(&mut s).unwrap();
        }
        let after = ALLOCS.load(Ordering::SeqCst);
        assert_eq!(
            after - before,
            0,
            "{} allocations in {} steps",
            after - before,
            sim.steps()
        );
        assert!(s.actuators[0].fiber.temperature_c > 25.0);

        // The controller in the loop: steps and communication steps (with a
        // shortened last step) with the caller's inputs, and the outputs read.
        let mut s = sim.initial_state().unwrap();
        let pair = sim.actuator_count() == 2;
        let inputs = Inputs {
            supply_current_a: 7.0,
            bias_current_a: if pair { 0.5 } else { 0.0 },
            external_force_n: 0.0,
        };
        let mut sum = 0.0;
        let before = ALLOCS.load(Ordering::SeqCst);
        for _ in 0..1000 {
            sim.step_with_inputs(&mut s, inputs).unwrap();
            sum += sim.sample(&s).actuators()[0].resistance_ohm;
        }
        for _ in 0..100 {
            sim.advance(&mut s, inputs, 2.5 * sim.step_s()).unwrap();
            sum += sim.sample(&s).actuators()[0].contraction_mm;
        }
        let after = ALLOCS.load(Ordering::SeqCst);
        assert_eq!(
            after - before,
            0,
            "{} allocations with external inputs",
            after - before
        );
        assert!(sum.is_finite());

        // A whole run allocates only up front (the recorder and the summary
        // trace are reserved before the loop): a constant number, whatever
        // the number of steps.
        let count = |sim: &Simulator| {
            let mut rec = Recorder::new(10, sim.steps());
            let before = ALLOCS.load(Ordering::SeqCst);
            sim.run(&mut rec).unwrap();
            ALLOCS.load(Ordering::SeqCst) - before
        };
        let short = count(&sim);
        let mut doc = ScenarioDoc::parse(text).unwrap();
        let twice = 2.0 * sim.duration_s();
        doc.set_assignment(&format!("time.duration_s={twice}"))
            .unwrap();
        let long = Simulator::new(&doc.scenario().unwrap()).unwrap();
        assert_eq!(count(&long), short, "allocations grew with the run length");
    }
}
