//! Closed-loop control (thesis Chapter 6, future work): the two-stage
//! switching law keeps a limit cycle, the predictive law removes the
//! overshoot and shrinks the cycle, the PI law settles on the set point and
//! a P law keeps the error its holding current needs, a zero set point does
//! nothing, bad controller settings are refused by name, and random set
//! points keep the state physical.
//!
//! The plant is the prototype antagonistic pair of the example scenarios
//! (examples/control-switching.toml, -predictive.toml): two prototypes, the
//! driven one pre-stretched 6 mm, fitted C = 2120 and a = 2.0, fibers from
//! 80 C, a 7 g mass; 7.8 A / 1.0 A / off, band 0.005 mm, 5 ms samples.

use proptest::prelude::*;
use smact_sim::{Recorder, RunSummary, Sample, ScenarioDoc, SimError, Simulator};

const SWITCHING: &str = include_str!("../../../examples/control-switching.toml");
const PREDICTIVE: &str = include_str!("../../../examples/control-predictive.toml");
const PID: &str = include_str!("../../../examples/control-pid.toml");
const WIRE_PID: &str = include_str!("../../../examples/straight-wire-pid.toml");

fn sim(text: &str, sets: &[&str]) -> Result<Simulator, SimError> {
    let mut doc = ScenarioDoc::parse(text)?;
    for s in sets {
        doc.set_assignment(s)?;
    }
    Simulator::new(&doc.scenario()?)
}

fn run(text: &str, sets: &[&str], every: u64) -> (RunSummary, Vec<Sample>) {
    let sim = sim(text, sets).unwrap();
    let mut rec = Recorder::new(every, sim.steps());
    let summary = sim.run(&mut rec).unwrap();
    (summary, rec.samples)
}

// Shorter than the examples' 5 s (debug builds are slow): the approach is
// over within 0.3 s; the last 1.5 s is the steady window.
const SHORT: [&str; 2] = ["time.duration_s=3.0", "input.window_s=1.5"];

#[test]
fn switching_law_keeps_a_limit_cycle() {
    let (s, _) = run(SWITCHING, &SHORT, 1000);
    let c = s.control.expect("a controlled run");
    let (target, band) = (1.0, 0.005);
    // The law switches 7.8 A off only at the first sample after the
    // contraction has passed the target, and on again only after the 1 A
    // holding current (T_ss = 25 + 2120*(1/12)^2/2 = 32 C, far below the
    // transformation) has let the fibers cool and the error grow beyond the
    // band. A cycle that keeps switching therefore spans at least from
    // below target - band to above the target: peak-to-peak > band.
    assert!(c.window_switches >= 4, "{c:?}");
    assert!(c.window_max_mm > target, "{c:?}");
    assert!(c.window_min_mm < target - band, "{c:?}");
    assert!(c.limit_cycle_pp_mm > band, "{c:?}");
    // Approach: at 7.8 A the prototype pair contracts ~2 mm in 12-19 ms
    // (rise of the 7.8 A pulse, VALIDATION-sim.md), ~0.1 mm/ms; the current
    // goes off up to one 5 ms sample after the crossing, and the 7 g mass
    // coasts on. A floor of 0.1 mm (a fifth of one sample at that rate).
    assert!(c.overshoot_mm > 0.1, "{c:?}");
}

#[test]
fn predictive_law_removes_the_overshoot_and_shrinks_the_cycle() {
    let (sw, _) = run(SWITCHING, &SHORT, 1000);
    let (pr, samples) = run(PREDICTIVE, &SHORT, 1);
    let (sw, pr) = (sw.control.unwrap(), pr.control.unwrap());
    // The prediction steps a copy of the very state the run then steps, with
    // the same function: it is exact. A current is applied only if, held one
    // sample and then switched off, it keeps the contraction at or below the
    // set point for the 10 ms horizon (about one period of the mass's
    // 105 Hz ringing, so the coasting is covered). So no sample exceeds it.
    assert!(pr.overshoot_mm <= 1e-9, "{pr:?}");
    for s in &samples {
        assert!(s.actuators[0].contraction_mm <= 1.0 + 1e-9, "{s:?}");
    }
    // The switching cycle straddles the target (see the test above): it
    // reaches above it by what one sample at full current plus coasting
    // adds, and dips below target - band while the fibers cool. The
    // predictive cycle is bounded above by the target (just shown) and keeps
    // a dip of the same kind (the prediction guards only the upper side), so
    // what it saves is the switching cycle's part above the target. We
    // require that part to be more than a third of the switching span, i.e.
    // a ratio below 2/3: one sample of 7.8 A from inside the transformation
    // moves the pair far more than the 1 A holding current lets it fall in
    // one sample, so the rise above the target should not be the small part.
    assert!(
        pr.limit_cycle_pp_mm < (2.0 / 3.0) * sw.limit_cycle_pp_mm,
        "predictive {pr:?} vs switching {sw:?}"
    );
    assert!(pr.rms_error_mm < sw.rms_error_mm, "{pr:?} vs {sw:?}");
}

#[test]
fn pi_law_settles_on_the_set_point_where_the_switching_law_cycles() {
    let (sw, _) = run(SWITCHING, &SHORT, 1000);
    let (pi, samples) = run(PID, &SHORT, 1);
    let (sw, pi) = (sw.control.unwrap(), pi.control.unwrap());
    // With an integral, a steady state of the loop (a constant held
    // current) can only be one where the error is zero: any error left
    // would keep changing the integral, hence the current. The switching
    // law has no such state (it only has high_a, low_a and off) and cycles
    // with a span above its 0.005 mm band (test above). The PI loop
    // approaches its fixed point instead: over the steady window (the last
    // 1.5 s) the error, read every 0.1 s, stays positive and falls at every
    // reading (a cycle would turn), and its span is below a twentieth of
    // the switching band, which no cycle of the switching kind can be.
    assert!(pi.limit_cycle_pp_mm < 0.005 / 20.0, "{pi:?}");
    assert!(pi.steady_rms_error_mm < 0.005 / 20.0, "{pi:?}");
    assert!(
        pi.limit_cycle_pp_mm < sw.limit_cycle_pp_mm / 20.0,
        "{pi:?} vs {sw:?}"
    );
    let errors: Vec<f64> = samples
        .iter()
        .filter(|x| {
            x.time_s >= 1.5 - 1e-9 && ((x.time_s * 10.0).round() - x.time_s * 10.0).abs() < 1e-6
        })
        .map(|x| 1.0 - x.actuators[0].contraction_mm)
        .collect();
    assert_eq!(errors.len(), 16, "readings at 1.5, 1.6, ..., 3.0 s");
    for w in errors.windows(2) {
        assert!(w[0] > 0.0 && w[1] < w[0], "{errors:?}");
    }
    // Settled, the current holds: over the last 0.1 s it moves by what
    // the error left moves it, at most kp de + ki e dt with e below the
    // window's span (2.5e-4 mm): 10 x 2.5e-4 + 50 x 2.5e-4 x 0.1 = 3.8e-3 A;
    // and it lies strictly inside (0, high_a): a holding current, not a
    // saturated one.
    let last = &samples[samples.len() - 1].actuators[0];
    let before = &samples[samples.len() - 1001].actuators[0];
    assert!(
        (last.supply_current_a - before.supply_current_a).abs() < 3.8e-3,
        "{last:?} {before:?}"
    );
    assert!(
        last.supply_current_a > 0.0 && last.supply_current_a < 7.8,
        "{last:?}"
    );
    // kp = 10 A/mm asks for the full 7.8 A only beyond 0.78 mm of error, and
    // the integral starts at 0: the approach comes in from below without
    // passing the set point by more than the steady window allows.
    assert!(pi.overshoot_mm < 1e-3, "{pi:?}");
    // Every current lies in [0, high_a] (the law's clamp).
    for x in &samples {
        let i = x.actuators[0].supply_current_a;
        assert!((0.0..=7.8).contains(&i), "{x:?}");
    }
}

#[test]
fn p_law_keeps_the_error_its_holding_current_needs() {
    // ki = 0: u = clamp(kp (target - measured), 0, high_a) at every sample
    // instant, exactly (the sample's current is the decision on that
    // sample's contraction; the sensor is exact). Holding any contraction
    // takes current (without it the fibers cool and the bias actuator pulls
    // the driven one back), so the error can never settle at zero: it is
    // the held current over kp.
    let kp = 10.0;
    let (_, samples) = run(
        PID,
        &[
            "input.ki_a_per_mm_s=0.0",
            "time.duration_s=1.5",
            "input.window_s=0.5",
        ],
        1,
    );
    let mut checked = 0;
    for x in &samples {
        // Samples fall every 5 ms = 50 steps of 1e-4 s.
        let k = (x.time_s / 5e-3).round();
        if (x.time_s - k * 5e-3).abs() > 1e-9 {
            continue;
        }
        let a = &x.actuators[0];
        let u = (kp * (1.0 - a.contraction_mm)).clamp(0.0, 7.8);
        // Rounding: kp e of a few A computed from the same two numbers.
        assert!(
            (a.supply_current_a - u).abs() < 1e-12,
            "{x:?}, law gives {u}"
        );
        checked += 1;
    }
    assert_eq!(checked, 301, "samples at 0, 5 ms, ..., 1.5 s");
    let end = &samples[samples.len() - 1].actuators[0];
    assert!(end.supply_current_a > 0.0, "{end:?}");
    let error = 1.0 - end.contraction_mm;
    assert!(error > 0.0, "{end:?}");
    assert!((error - end.supply_current_a / kp).abs() < 1e-12, "{end:?}");
}

#[test]
fn a_pid_integral_held_on_its_clamp_lands_a_falling_step_from_above() {
    // The straight Flexinol wire of examples/straight-wire-pid.toml: 3.5 mm
    // held until 8 s, then a set point of 1.0 mm. kp (1.0 - 3.5) = -1.25 A
    // is far below 0 whatever the integral (at most high_a = 0.6 A), so the
    // current is off and the wire cools. Conditional integration holds the
    // integral at its value I8 of the last sample before the step while the
    // output sits on its lower clamp (integrating the -2.5 mm error over the
    // ~1.8 s fall would wind it down by about 0.5 x 2.5 x 1.8 = 2.3 A), so
    // the current returns at the first sample where kp (1 - c) + I8 > 0,
    // i.e. once the contraction c has fallen below 1 + I8/kp, and the wire
    // lands on 1.0 mm from above. A wound-down integral would keep the
    // current off until far below the set point.
    let (kp, high) = (0.5, 0.6);
    let (_, samples) = run(WIRE_PID, &[], 1);
    let at = |t: f64| {
        samples
            .iter()
            .find(|x| (x.time_s - t).abs() < 1e-9)
            .unwrap()
            .actuators[0]
    };
    // The last sample before the step (7.99 s): u = kp e + I (no D, inside
    // the clamp), so I8 = u - kp (3.5 - c).
    let hold = at(7.99);
    assert!(
        hold.supply_current_a > 0.0 && hold.supply_current_a < high,
        "{hold:?}"
    );
    let i8 = hold.supply_current_a - kp * (3.5 - hold.contraction_mm);
    let turn = 1.0 + i8 / kp;
    let after: Vec<_> = samples.iter().filter(|x| x.time_s >= 8.0 - 1e-9).collect();
    let on = after
        .iter()
        .position(|x| x.actuators[0].supply_current_a > 0.0)
        .expect("the current comes back");
    for x in &after[..on] {
        assert_eq!(x.actuators[0].supply_current_a, 0.0, "{x:?}");
    }
    // The sample that turns it on lies below the turn-on contraction and
    // above it by at most the fall of a few samples: the wire falls about
    // 1.4 mm/s there (2.6 mm at 9 s, 1.2 mm at 10 s), 0.014 mm per 10 ms
    // sample, and the integral's own step ki e Ts (0.5 x 0.5 x 0.01 =
    // 0.0025 A, 0.005 mm of kp e) may delay it by one sample more: 0.05 mm.
    let c_on = after[on].actuators[0].contraction_mm;
    assert!(
        c_on < turn && c_on > turn - 0.05,
        "on at {c_on}, turn-on {turn}, I8 {i8}"
    );
    // From above: a wound-down integral would leave the current off until
    // tenths of a millimetre below the set point; we allow 1e-3 mm below it
    // (a tenth of the 0.01 mm a typical position sensor resolves), for the
    // wire's thermal lag after the current returns. Every current lies
    // within the clamp.
    let low = after
        .iter()
        .map(|x| x.actuators[0].contraction_mm)
        .fold(f64::INFINITY, f64::min);
    assert!(low > 1.0 - 1e-3, "{low}");
    for x in &samples {
        assert!(
            (0.0..=high).contains(&x.actuators[0].supply_current_a),
            "{x:?}"
        );
    }
}

#[test]
fn sensor_noise_is_repeatable_and_filtered_by_the_plant() {
    // 0.005 mm of sensor noise on the PI example (5 ms samples).
    let with = |seed: &str| {
        let mut sets = vec!["input.noise_mm=0.005", seed];
        sets.extend(SHORT);
        run(PID, &sets, 1)
    };
    let (a, samples) = with("input.noise_seed=0");
    let (b, _) = with("input.noise_seed=0");
    let (c, _) = with("input.noise_seed=1");
    // A reading depends on the seed and the sample only: the same run, bit
    // for bit; another seed, another run.
    assert_eq!(a, b);
    assert_ne!(a, c);
    let ctl = a.control.unwrap();
    // The noise reaches the current through kp: 10 A/mm x 0.005 mm =
    // 0.05 A from sample to sample, about 1.5 % of the 3.26 A holding
    // current, so the held current now moves at every sample of the window.
    assert_eq!(ctl.window_switches, 300, "{ctl:?}");
    let window: Vec<f64> = samples
        .iter()
        .filter(|x| x.time_s >= 1.5)
        .map(|x| x.actuators[0].supply_current_a)
        .collect();
    let mean = window.iter().sum::<f64>() / window.len() as f64;
    let sd = (window.iter().map(|i| (i - mean).powi(2)).sum::<f64>() / window.len() as f64).sqrt();
    assert!(sd > 0.01 && sd < 0.2, "current sd {sd} A about {mean} A");
    // The fibers' heat balance averages the current over its time constant
    // (1/a = 0.5 s here, 100 samples), so the contraction does not follow
    // the noise: its steady RMS error is above the noiseless loop's (below
    // 1e-8 mm) but below the sensor's own 0.005 mm.
    assert!(
        ctl.steady_rms_error_mm > 1e-6 && ctl.steady_rms_error_mm < 0.005,
        "{ctl:?}"
    );
}

#[test]
fn zero_set_point_keeps_the_current_off_and_nothing_moves() {
    for text in [SWITCHING, PREDICTIVE, PID] {
        let (s, samples) = run(
            text,
            &[
                "input.target_mm=0.0",
                "time.duration_s=0.5",
                "input.window_s=0.5",
            ],
            1,
        );
        assert!(
            samples
                .iter()
                .all(|x| x.actuators[0].supply_current_a == 0.0)
        );
        assert_eq!(s.energy_j, 0.0);
        assert_eq!(s.control.as_ref().unwrap().current_switches, 0);
        // Without current the warm fibers only cool from 80 C towards 25 C,
        // which takes them away from As: on the heating branch at 80 C the
        // Martensite fraction is already 1 - 1.2e-6 (Eq. 3.9: 1/(1 +
        // e^(0.62*(80 - 92.5 - 0.1*104)))), so cooling can add at most that
        // 1.2e-6 of Martensite. The stroke change it allows is below 1e-4 mm
        // (1.2e-6 of the ~6 mm of stored stroke is 7e-6 mm).
        for x in &samples {
            assert!(x.actuators[0].contraction_mm.abs() < 1e-4, "{x:?}");
        }
    }
}

fn refused(text: &str, sets: &[&str]) -> SimError {
    match sim(text, sets) {
        Err(e) => e,
        Ok(_) => panic!("{sets:?} was accepted"),
    }
}

#[test]
fn bad_controller_settings_are_refused_by_name() {
    let e = refused(SWITCHING, &["input.band_mm=-0.1"]);
    assert_eq!(e.field(), Some("input.band_mm"), "{e}");
    let e = refused(PREDICTIVE, &["input.horizon_s=5e-5"]);
    assert_eq!(e.field(), Some("input.horizon_s"), "{e}");
    assert!(e.to_string().contains("time step"), "{e}");
    let e = refused(SWITCHING, &["input.sample_s=2.5e-4"]);
    assert_eq!(e.field(), Some("input.sample_s"), "{e}");
    let e = refused(SWITCHING, &["input.low_a=9.0"]);
    assert_eq!(e.field(), Some("input.low_a"), "{e}");
    // The controller's currents follow the one current rule of every
    // current (smact_sim::check_current), message and all.
    for (set, field, value) in [
        ("input.high_a=1500.0", "input.high_a", 1500.0),
        ("input.high_a=-1.0", "input.high_a", -1.0),
        ("input.low_a=-0.5", "input.low_a", -0.5),
    ] {
        let e = refused(SWITCHING, &[set]);
        assert_eq!(e.field(), Some(field), "{e}");
        assert_eq!(
            e.to_string(),
            smact_sim::check_current(field, value)
                .unwrap_err()
                .to_string(),
        );
    }
    let e = refused(SWITCHING, &["input.target_mm=-0.5"]);
    assert_eq!(e.field(), Some("input.target_mm"), "{e}");
    // The pair starts at a driven stroke of ~4.15 mm, but the cold bias
    // actuator resists: fully Austenite the driven one contracts ~2.1 mm
    // (the saturated pulses of Fig. 4.8). 3 mm is out of reach, and so is
    // anything beyond the stroke it starts at.
    for target in ["3.0", "5.0"] {
        let e = refused(SWITCHING, &[&format!("input.target_mm={target}")]);
        assert_eq!(e.field(), Some("input.target_mm"), "{e}");
        assert!(e.to_string().contains("reach"), "{e}");
    }
    // An unknown law given by --set: an assignment the scenario cannot take.
    let e = refused(SWITCHING, &["input.law=\"fuzzy\""]);
    assert!(matches!(e, SimError::Assignment { .. }), "{e}");
    assert!(
        e.to_string().contains("input.law") && e.to_string().contains("fuzzy"),
        "{e}"
    );
    // The gains: the pid law's only, each 0 to 1e6 in its unit, kp or ki
    // above 0, and no holding current beside the integral.
    let e = refused(SWITCHING, &["input.kp_a_per_mm=2.0"]);
    assert_eq!(e.field(), Some("input.kp_a_per_mm"), "{e}");
    assert!(e.to_string().contains("law = \"pid\" only"), "{e}");
    let e = refused(PREDICTIVE, &["input.kd_a_s_per_mm=0.1"]);
    assert_eq!(e.field(), Some("input.kd_a_s_per_mm"), "{e}");
    for (set, field) in [
        ("input.kp_a_per_mm=-1.0", "input.kp_a_per_mm"),
        ("input.ki_a_per_mm_s=2e6", "input.ki_a_per_mm_s"),
        ("input.kd_a_s_per_mm=nan", "input.kd_a_s_per_mm"),
        ("input.kp_a_per_mm=inf", "input.kp_a_per_mm"),
        ("input.low_a=1.0", "input.low_a"),
    ] {
        let e = refused(PID, &[set]);
        assert_eq!(e.field(), Some(field), "{set}: {e}");
    }
    let e = refused(PID, &["input.kp_a_per_mm=0.0", "input.ki_a_per_mm_s=0.0"]);
    assert_eq!(e.field(), Some("input.kp_a_per_mm"), "{e}");
    assert!(
        e.to_string().contains("needs kp_a_per_mm or ki_a_per_mm_s"),
        "{e}"
    );
    let e = refused(SWITCHING, &["input.target_mm=\"high\""]);
    assert!(e.to_string().contains("input.target_mm"), "{e}");
}

#[test]
fn reach_bounds_every_open_loop_contraction() {
    // The reach is the equilibrium with the driven fibers fully Austenite; no
    // heating can contract further. The longest 7.8 A pulse of Fig. 4.8
    // (65 ms) heats past the stress-shifted Af, so it comes within a few
    // percent of it (its spring-effect memory is updated step by step).
    let sim = sim(SWITCHING, &[]).unwrap();
    let reach = sim.reach_mm(&sim.initial_state().unwrap()).unwrap();
    let pulse = r#"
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
        width_s = 0.065
        [time]
        duration_s = 0.1
        step_s = 1e-4
    "#;
    let p = Simulator::new(&smact_sim::Scenario::from_toml_str(pulse).unwrap()).unwrap();
    let peak = p.run(&mut smact_sim::NullSink).unwrap().peak_contraction_mm;
    assert!(peak <= reach + 1e-9, "pulse {peak} vs reach {reach}");
    assert!(peak >= 0.95 * reach, "pulse {peak} vs reach {reach}");
}

#[test]
fn a_step_schedule_of_set_points_is_followed_from_below() {
    // Quasi-static plant (no mass), 0.5 mm then 1.2 mm from 0.8 s.
    let sets = [
        "input.target_mm=[[0.0, 0.5], [0.8, 1.2]]",
        "input.target_hold=true",
        "time.duration_s=1.6",
        "input.window_s=0.4",
    ];
    let mut doc = ScenarioDoc::parse(PREDICTIVE).unwrap();
    doc.remove("dynamics");
    for s in sets {
        doc.set_assignment(s).unwrap();
    }
    let sim = Simulator::new(&doc.scenario().unwrap()).unwrap();
    let mut rec = Recorder::new(1, sim.steps());
    let summary = sim.run(&mut rec).unwrap();
    for x in &rec.samples {
        let target = sim.target_mm_at(x.time_s).unwrap();
        assert!(x.actuators[0].contraction_mm <= target + 1e-9, "{x:?}");
    }
    let at = |t: f64| {
        rec.samples
            .iter()
            .find(|x| x.time_s >= t)
            .unwrap()
            .actuators[0]
            .contraction_mm
    };
    // Within the band and the cycle of each set point (the band is 0.005 mm).
    assert!((at(0.75) - 0.5).abs() < 0.05, "{}", at(0.75));
    assert!((at(1.55) - 1.2).abs() < 0.05, "{}", at(1.55));
    assert!(summary.control.unwrap().overshoot_mm <= 1e-9);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 6, ..ProptestConfig::default() })]
    /// Random set points and laws: the run stays finite and physical.
    #[test]
    fn random_set_points_stay_physical(target in 0.0f64..1.9, law in 0u32..3, sample in 1u32..6) {
        let text = [SWITCHING, PREDICTIVE, PID][law as usize];
        let sets = [
            format!("input.target_mm={target}"),
            format!("input.sample_s={}", sample as f64 * 1e-3),
            "time.duration_s=0.3".to_string(),
            "time.step_s=2e-4".to_string(),
            "input.window_s=0.1".to_string(),
        ];
        let refs: Vec<&str> = sets.iter().map(String::as_str).collect();
        let (s, samples) = run(text, &refs, 1);
        let total = samples[0].actuators[0].stroke_mm + samples[0].actuators[1].stroke_mm;
        for x in &samples {
            for a in x.actuators() {
                prop_assert!(a.rm >= 0.0 && a.rm <= 1.0, "{x:?}");
                prop_assert!(a.temperature_c.is_finite() && a.force_n.is_finite(), "{x:?}");
            }
            let sum = x.actuators[0].stroke_mm + x.actuators[1].stroke_mm;
            prop_assert!((sum - total).abs() < 1e-9, "{x:?}");
        }
        let c = s.control.unwrap();
        prop_assert!(c.rms_error_mm.is_finite() && c.limit_cycle_pp_mm >= 0.0);
    }
}
