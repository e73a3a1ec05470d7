//! The batch engine against the scalar engine: random lanes (parameters,
//! loads, currents per lane and per step) stepped in lockstep must give, lane
//! by lane, exactly the states of each lane's simulator stepped alone (the
//! issue asked for 1e-12; the batch runs the same step function, so the
//! comparison is exact, tolerance 0). The lanes are made to differ from each
//! other, so a batch that mixed up lanes, inputs or states would fail.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use smact_sim::{BLOCK_LANES, Batch, Inputs, ScenarioDoc, SimError, SimState, Simulator};

const SINGLE: &str = r#"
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
    duration_s = 2.0
    step_s = 1e-3
"#;

const PAIR: &str = r#"
    [actuator]
    preset = "thesis-prototype"
    initial_temperature_c = 80.0
    [load]
    kind = "antagonist"
    prestretch_mm = 6.0
    [load.actuator]
    preset = "thesis-prototype"
    [input]
    kind = "off"
    [time]
    duration_s = 1.0
    step_s = 1e-3
"#;

fn sim(text: &str, sets: &[String]) -> Simulator {
    let mut doc = ScenarioDoc::parse(text).unwrap();
    for s in sets {
        doc.set_assignment(s).unwrap();
    }
    Simulator::new(&doc.scenario().unwrap()).unwrap()
}

/// A random single-actuator lane: load 1-5 N (some with a spring or a
/// mass), room 15-35 C, heating constant +-10 %.
fn random_single(rng: &mut ChaCha8Rng) -> Simulator {
    let mut sets = vec![
        format!("load.force_n={}", rng.random_range(1.0..5.0)),
        format!("actuator.ambient_c={}", rng.random_range(15.0..35.0)),
        format!(
            "actuator.thermal_c_c_per_a2s={}",
            2120.0 * rng.random_range(0.9..1.1)
        ),
    ];
    if rng.random_bool(0.25) {
        sets.push("dynamics.mass_g=5.0".into());
    }
    sim(SINGLE, &sets)
}

/// Each lane's inputs at step `k`: its own pulse pattern and current, and
/// an external force on some lanes.
fn lane_inputs(lane: usize, k: usize, amp: &[f64]) -> Inputs {
    let period = 300 + 37 * (lane % 5);
    let on = (k + 11 * lane) % period < 60;
    Inputs {
        supply_current_a: if on { amp[lane] } else { 0.0 },
        bias_current_a: 0.0,
        external_force_n: if lane % 3 == 0 && k > 500 { 0.5 } else { 0.0 },
    }
}

#[test]
fn random_lanes_step_exactly_as_each_simulator_alone() {
    let mut rng = ChaCha8Rng::seed_from_u64(13);
    // More than one block, so that the parallel path runs.
    let n = BLOCK_LANES + 45;
    let sims: Vec<Simulator> = (0..n).map(|_| random_single(&mut rng)).collect();
    let amp: Vec<f64> = (0..n).map(|_| rng.random_range(4.0..12.0)).collect();
    let mut batch = Batch::new(sims.clone()).unwrap();
    let mut alone: Vec<SimState> = sims.iter().map(|s| s.initial_state().unwrap()).collect();
    let mut inputs = vec![Inputs::default(); n];
    for k in 0..1200 {
        for (i, inp) in inputs.iter_mut().enumerate() {
            *inp = lane_inputs(i, k, &amp);
        }
        batch.step(&inputs).unwrap();
        for (i, (sim, s)) in sims.iter().zip(alone.iter_mut()).enumerate() {
            sim.step_with_inputs(s, inputs[i]).unwrap();
        }
        if k % 100 == 99 {
            assert_eq!(batch.states(), &alone[..], "step {k}");
        }
    }
    assert_eq!(batch.states(), &alone[..]);
    // The lanes moved, and differently (so a mix-up would show).
    let c: Vec<f64> = (0..n)
        .map(|i| batch.sample(i).actuators[0].contraction_mm)
        .collect();
    assert!(c.iter().any(|&x| x > 0.1), "no lane contracted: {c:?}");
    let mut sorted = c.clone();
    sorted.sort_by(f64::total_cmp);
    sorted.dedup();
    assert!(
        sorted.len() > n / 2,
        "lanes alike: {} distinct",
        sorted.len()
    );
}

#[test]
fn scheduled_and_advanced_lanes_match_the_scalar_engine() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let sims: Vec<Simulator> = (0..20).map(|_| random_single(&mut rng)).collect();
    let mut batch = Batch::new(sims.clone()).unwrap();
    let mut alone: Vec<SimState> = sims.iter().map(|s| s.initial_state().unwrap()).collect();
    for _ in 0..800 {
        batch.step_scheduled().unwrap();
        for (sim, s) in sims.iter().zip(alone.iter_mut()) {
            sim.step(s).unwrap();
        }
    }
    assert_eq!(batch.states(), &alone[..]);
    // Many steps at once, block by block: the same states.
    let mut blocks = Batch::new(sims.clone()).unwrap();
    blocks.run_scheduled(800).unwrap();
    assert_eq!(blocks.states(), &alone[..]);
    // Communication steps of 2.5 ms (two grid steps and a half).
    let inputs: Vec<Inputs> = (0..20).map(|i| Inputs::current(i as f64 * 0.5)).collect();
    for _ in 0..40 {
        batch.advance(&inputs, 2.5e-3).unwrap();
        for (i, (sim, s)) in sims.iter().zip(alone.iter_mut()).enumerate() {
            sim.advance(s, inputs[i], 2.5e-3).unwrap();
        }
    }
    assert_eq!(batch.states(), &alone[..]);
}

#[test]
fn pairs_with_bias_currents_match_the_scalar_engine() {
    let sims: Vec<Simulator> = (0..6)
        .map(|i| {
            sim(
                PAIR,
                &[format!("load.prestretch_mm={}", 4.0 + 0.5 * i as f64)],
            )
        })
        .collect();
    let mut batch = Batch::new(sims.clone()).unwrap();
    let mut alone: Vec<SimState> = sims.iter().map(|s| s.initial_state().unwrap()).collect();
    for k in 0..600 {
        let inputs: Vec<Inputs> = (0..6)
            .map(|i| Inputs {
                supply_current_a: if k % 200 < 50 { 7.8 } else { 0.0 },
                bias_current_a: if (k + 100 * i) % 200 < 40 { 6.0 } else { 0.0 },
                external_force_n: 0.0,
            })
            .collect();
        batch.step(&inputs).unwrap();
        for (i, (sim, s)) in sims.iter().zip(alone.iter_mut()).enumerate() {
            sim.step_with_inputs(s, inputs[i]).unwrap();
        }
    }
    assert_eq!(batch.states(), &alone[..]);
}

#[test]
fn one_thread_and_the_pool_give_the_same_states() {
    let mut rng = ChaCha8Rng::seed_from_u64(99);
    let sims: Vec<Simulator> = (0..2 * BLOCK_LANES + 3)
        .map(|_| random_single(&mut rng))
        .collect();
    let run = |parallel: bool, threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let mut b = Batch::new(sims.clone()).unwrap().with_parallel(parallel);
            for _ in 0..300 {
                b.step_scheduled().unwrap();
            }
            b.states().to_vec()
        })
    };
    let serial = run(false, 1);
    assert_eq!(serial, run(true, 1));
    assert_eq!(serial, run(true, 4));
}

#[test]
fn bad_inputs_name_the_lane_and_change_no_state() {
    let sims: Vec<Simulator> = (0..4).map(|_| sim(SINGLE, &[])).collect();
    let mut batch = Batch::new(sims).unwrap();
    batch.step(&[Inputs::current(6.0); 4]).unwrap();
    let before = batch.states().to_vec();
    let mut inputs = vec![Inputs::current(6.0); 4];
    inputs[2].supply_current_a = f64::NAN;
    let e = batch.step(&inputs).unwrap_err();
    assert!(matches!(e, SimError::Lane { lane: 2, .. }), "{e:?}");
    let msg = e.to_string();
    assert!(
        msg.starts_with("lane 2: supply_current_a = NaN is invalid"),
        "{msg}"
    );
    assert!(matches!(e.innermost(), SimError::InvalidField { .. }));
    assert_eq!(batch.states(), &before[..]);
    // One entry per lane.
    let e = batch.step(&[Inputs::current(6.0); 3]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "inputs = 3 entries is invalid: needs one entry per lane (4)"
    );
    // Saved states restore exactly; one per lane.
    let mut restored = Batch::new(batch.simulators().to_vec()).unwrap();
    restored.set_states(&before).unwrap();
    assert_eq!(restored.states(), &before[..]);
    assert!(restored.set_states(&before[..3]).is_err());
    // Resetting some lanes rewinds those only; a bad index changes nothing.
    let mut partial = batch.clone();
    partial.reset_lanes(&[1, 3]).unwrap();
    let fresh = Batch::new(partial.simulators().to_vec()).unwrap();
    assert_eq!(partial.states()[1], fresh.states()[1]);
    assert_eq!(partial.states()[3], fresh.states()[3]);
    assert_eq!(partial.states()[0], before[0]);
    assert_eq!(partial.states()[2], before[2]);
    let e = partial.reset_lanes(&[0, 4]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "lanes = 4 is invalid: lane indices run from 0 to 3"
    );
    assert_eq!(partial.states()[0], before[0]);
    let e = batch.advance(&[Inputs::current(1.0); 4], -1.0).unwrap_err();
    assert!(e.to_string().starts_with("h_s = -1 is invalid"), "{e}");
    assert_eq!(batch.states(), &before[..]);
}

#[test]
fn lanes_on_other_time_grids_or_shapes_are_refused() {
    let a = sim(SINGLE, &[]);
    let e = Batch::new(vec![a.clone(), sim(SINGLE, &["time.step_s=5e-4".into()])]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "lane 1: time.step_s = 0.0005 is invalid: must equal lane 0's 0.001: the lanes step on one time grid"
    );
    let pair = Simulator::new(
        &ScenarioDoc::parse(&PAIR.replace("duration_s = 1.0", "duration_s = 2.0"))
            .unwrap()
            .scenario()
            .unwrap(),
    )
    .unwrap();
    let e = Batch::new(vec![a, pair]).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("lane 1: load.kind = antagonist is invalid"),
        "{e}"
    );
    let e = Batch::new(vec![]).unwrap_err();
    assert!(e.to_string().starts_with("lanes = 0 is invalid"), "{e}");
}

#[test]
fn regression_a_lane_that_fails_mid_step_leaves_every_lane_unchanged() {
    // Lane 1 gets an external force far beyond what the fibers can hold
    // (500 N on two 0.15 mm fibers is some 14 GPa): its equilibrium fails
    // inside the step, after the other lanes' steps ran. The call is all or
    // nothing: it used to leave lanes 0 and 2 one step on, lane 1 not.
    let sims: Vec<Simulator> = (0..3).map(|_| sim(SINGLE, &[])).collect();
    for parallel in [false, true] {
        let mut batch = Batch::new(sims.clone()).unwrap().with_parallel(parallel);
        batch.step(&[Inputs::current(6.0); 3]).unwrap();
        let before = batch.states().to_vec();
        let mut inputs = vec![Inputs::current(0.0); 3];
        inputs[1].external_force_n = 500.0;
        let e = batch.step(&inputs).unwrap_err();
        assert!(matches!(e, SimError::Lane { lane: 1, .. }), "{e:?}");
        assert!(
            matches!(e.innermost(), SimError::LoadTooLarge { .. }),
            "{e:?}"
        );
        assert_eq!(batch.states(), &before[..]);
        let e = batch.advance(&inputs, 0.01).unwrap_err();
        assert!(matches!(e, SimError::Lane { lane: 1, .. }), "{e:?}");
        assert_eq!(batch.states(), &before[..]);
        // The batch goes on from there: the good inputs step every lane as
        // each would step alone.
        inputs[1].external_force_n = 0.0;
        batch.step(&inputs).unwrap();
        let mut alone = before[0];
        sims[0].step_with_inputs(&mut alone, inputs[0]).unwrap();
        assert_eq!(batch.states(), &[alone; 3][..]);
    }
}

#[test]
fn of_two_failing_lanes_in_different_blocks_the_lowest_is_reported() {
    // Lanes 1 and BLOCK_LANES + 1 fail, in the first and the second block
    // (each block a rayon task): the error names lane 1 whichever block
    // finishes first, serially and in parallel.
    let n = BLOCK_LANES + 2;
    let sims: Vec<Simulator> = (0..n).map(|_| sim(SINGLE, &[])).collect();
    let mut inputs = vec![Inputs::current(0.0); n];
    inputs[1].external_force_n = 500.0;
    inputs[BLOCK_LANES + 1].external_force_n = 500.0;
    for parallel in [false, true] {
        let mut batch = Batch::new(sims.clone()).unwrap().with_parallel(parallel);
        let before = batch.states().to_vec();
        let e = batch.step(&inputs).unwrap_err();
        assert!(matches!(e, SimError::Lane { lane: 1, .. }), "{e:?}");
        // All or nothing across blocks too (the parallel path's).
        assert_eq!(batch.states(), &before[..]);
    }
}

#[test]
fn undo_takes_back_the_last_successful_call_once() {
    let sims: Vec<Simulator> = (0..3).map(|_| sim(SINGLE, &[])).collect();
    let mut batch = Batch::new(sims).unwrap();
    assert!(!batch.undo(), "nothing to take back yet");
    batch.step(&[Inputs::current(6.0); 3]).unwrap();
    let one = batch.states().to_vec();
    batch.step(&[Inputs::current(6.0); 3]).unwrap();
    assert_ne!(batch.states(), &one[..]);
    assert!(batch.undo());
    assert_eq!(batch.states(), &one[..]);
    assert!(!batch.undo(), "once");
    assert_eq!(batch.states(), &one[..]);
    // A failed call leaves nothing to take back (its copy overwrote it).
    batch.step(&[Inputs::current(6.0); 3]).unwrap();
    let mut bad = vec![Inputs::current(0.0); 3];
    bad[1].external_force_n = 500.0;
    let two = batch.states().to_vec();
    assert!(batch.step(&bad).is_err());
    assert!(!batch.undo());
    assert_eq!(batch.states(), &two[..]);
    // Nor does a reset.
    batch.step(&[Inputs::current(6.0); 3]).unwrap();
    batch.reset().unwrap();
    assert!(!batch.undo());
}
