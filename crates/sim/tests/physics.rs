//! Physics checks of the time-domain simulation against closed forms,
//! invariants and independent reference computations (not the program's own
//! output). Runs are short: each takes a few milliseconds in the dev profile.

use approx::assert_relative_eq;
use smact_actuator::{ActuatorModel, ActuatorSpec};
use smact_fiber::Branch;
use smact_sim::{Recorder, RunSummary, Sample, Scenario, ScenarioDoc, SimError, Simulator};

fn run_text(text: &str, sets: &[&str]) -> Result<(Simulator, Vec<Sample>, RunSummary), SimError> {
    let mut doc = ScenarioDoc::parse(text)?;
    for s in sets {
        doc.set_assignment(s)?;
    }
    let sc = doc.scenario()?;
    let sim = Simulator::new(&sc)?;
    let mut rec = Recorder::new(sc.output.every, sim.steps());
    let summary = sim.run(&mut rec)?;
    Ok((sim, rec.samples, summary))
}

fn prototype() -> ActuatorModel {
    ActuatorModel::new(&ActuatorSpec::preset("thesis-prototype").unwrap()).unwrap()
}

const FORCE: &str = r#"
    [actuator]
    preset = "thesis-prototype"
    [load]
    kind = "constant-force"
    force_n = 3.0
    [input]
    kind = "step"
    amplitude_a = 6.0
    [time]
    duration_s = 0.5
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
    kind = "pulse"
    amplitude_a = 7.8
    width_s = 0.05
    [time]
    duration_s = 0.5
    step_s = 2e-4
"#;

/// Quasi-static reference, computed here from the fiber model's closed forms
/// (Eq. 3.9 on the major cooling curve, Eq. 3.14, Eq. 4.8 with the exact
/// geometry) by plain bisection: the stroke at which the actuator at
/// temperature `t_c` holds `force_n` on a path of increasing strain.
fn quasi_static_cooling_stroke(m: &ActuatorModel, t_c: f64, force_n: f64) -> f64 {
    let f = &m.fiber;
    let g = &m.geometry;
    let stroke = |sigma: f64| {
        let rm = f.rm_at_temperature_stress(t_c, sigma, Branch::Cooling);
        g.stroke_for_strain(f.mech.strain(sigma, rm)).unwrap()
    };
    let residual = |sigma: f64| m.force_n(stroke(sigma), sigma) - force_n;
    let (mut lo, mut hi) = (0.0, 2000.0);
    assert!(residual(lo) < 0.0 && residual(hi) > 0.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if residual(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    stroke(0.5 * (lo + hi))
}

#[test]
fn constant_force_slow_ramp_follows_the_quasi_static_force_stroke_curve() {
    // Start hot (pure Austenite, held at 150 C by the current that makes it
    // the steady state), then ramp the current down slowly: Martensite forms
    // under the 3 N load and the strain only grows, so the fiber stays on its
    // loading curve and the stroke must be the quasi-static stroke at the
    // sample's temperature.
    let m = prototype();
    let i_fiber = m.fiber.thermal.current_for_c(150.0).unwrap();
    let i_supply = i_fiber * 12.0;
    let text = format!(
        r#"
        [actuator]
        preset = "thesis-prototype"
        initial_temperature_c = 150.0
        [load]
        kind = "constant-force"
        force_n = 3.0
        [input]
        kind = "piecewise-linear"
        points = [[0.0, {i_supply}], [10.0, 0.0]]
        [time]
        duration_s = 10.0
        step_s = 2e-3
        [output]
        every = 50
    "#
    );
    let (_, samples, summary) = run_text(&text, &[]).unwrap();
    let mut checked = 0;
    for s in &samples {
        let a = s.actuators[0];
        let expected = quasi_static_cooling_stroke(&m, a.temperature_c, 3.0);
        // The engine's equilibrium is converged to 1e-10 of the load and the
        // bisection to 1e-12 MPa; what is left is the 0.01 C dead band of the
        // branch logic and the sampling of Rm(T) at the steps: 1e-6 mm.
        assert!(
            (a.stroke_mm - expected).abs() < 1e-6,
            "t {} T {}: {} vs {}",
            s.time_s,
            a.temperature_c,
            a.stroke_mm,
            expected
        );
        checked += 1;
    }
    assert!(checked > 100);
    // The run spans the whole transformation: it ends cold and extended.
    assert!(summary.peak_contraction_mm < -1.0, "{summary:?}");
}

#[test]
fn temperature_follows_the_closed_form_of_eq_3_2() {
    // A 6 A step at 0.1 s: T = T_ss + (25 - T_ss) exp(-a (t - 0.1)) after it,
    // T_ss = 25 + C i^2 / a, i = 6/12 A, whatever the load does.
    let (sim, samples, _) = run_text(FORCE, &["input.start_s=0.1", "time.step_s=7e-4"]).unwrap();
    let th = sim.actuators()[0].model.fiber.thermal;
    let t_ss = 25.0 + th.c * 0.25 / th.a;
    for s in &samples {
        let dt = (s.time_s - 0.1).max(0.0);
        let expected = t_ss + (25.0 - t_ss) * (-th.a * dt).exp();
        // Exact update: only rounding is left.
        assert_relative_eq!(s.actuators[0].temperature_c, expected, max_relative = 1e-11);
    }
}

#[test]
fn no_current_nothing_moves() {
    // Off input, fibers at ambient: exactly nothing changes, for a dead
    // weight and for the pair.
    for text in [FORCE, PAIR] {
        let mut doc = ScenarioDoc::parse(text).unwrap();
        doc.set(
            "input",
            toml::Value::Table(toml::Table::from_iter([(
                "kind".to_string(),
                toml::Value::from("off"),
            )])),
        )
        .unwrap();
        doc.remove("actuator.initial_temperature_c");
        let sc = doc.scenario().unwrap();
        let sim = Simulator::new(&sc).unwrap();
        let mut rec = Recorder::new(1, sim.steps());
        let summary = sim.run(&mut rec).unwrap();
        for s in &rec.samples {
            for a in s.actuators() {
                assert_eq!(a.contraction_mm, 0.0, "t {}", s.time_s);
                assert_eq!(a.temperature_c, 25.0);
            }
        }
        assert_eq!(summary.lag_s, None);
        assert_eq!(summary.energy_j, 0.0);
    }
}

fn worst_difference(a: &[Sample], b: &[Sample]) -> f64 {
    assert_eq!(a.len(), b.len());
    let mut worst: f64 = 0.0;
    for (x, y) in a.iter().zip(b) {
        assert!((x.time_s - y.time_s).abs() < 1e-12);
        worst = worst.max((x.actuators[0].contraction_mm - y.actuators[0].contraction_mm).abs());
    }
    worst
}

#[test]
fn doubling_the_time_step_changes_little_and_converges_at_first_order() {
    // Pair pulse response at 4e-4, 2e-4 and 1e-4 s, compared on the coarse grid.
    // The thermal update is exact and each step is a converged equilibrium;
    // what depends on the step is the fiber model's spring-effect memory
    // (the turning point shrinks with the Martensite lost, applied once per
    // step from the pre-step strain), a first-order rule. So:
    // * doubling 1e-4 -> 2e-4 s moves the contraction by about 1e-3 mm
    //   (0.05 % of the 2 mm stroke); the bound is 3e-3 mm (0.15 %);
    // * the differences halve with the step (first order): their ratio
    //   between successive doublings is 2, checked within [1.5, 3].
    let (_, h1, s1) = run_text(PAIR, &["time.step_s=1e-4", "output.every=4"]).unwrap();
    let (_, h2, s2) = run_text(PAIR, &["time.step_s=2e-4", "output.every=2"]).unwrap();
    let (_, h4, _) = run_text(PAIR, &["time.step_s=4e-4"]).unwrap();
    let d12 = worst_difference(&h1, &h2);
    let d24 = worst_difference(&h2, &h4);
    assert!(d12 < 3e-3, "1e-4 vs 2e-4 s: {d12} mm");
    let order = d24 / d12;
    assert!(
        (1.5..=3.0).contains(&order),
        "ratio {order} ({d24} / {d12})"
    );
    assert!((s1.peak_contraction_mm - s2.peak_contraction_mm).abs() < 3e-3);
    // The lag is interpolated between steps: within one coarse step.
    assert!((s1.lag_s.unwrap() - s2.lag_s.unwrap()).abs() < 2e-4);
}

#[test]
fn a_full_heat_cool_cycle_closes_its_loop() {
    // 3 N dead weight, 0.2 s of 8 A (past Af), then 8 s of cooling: back to
    // ambient and fully Martensite, the actuator returns to its start stroke
    // (Martensite re-formed under load follows the loading curve back to the
    // cold strain of the same stress). The residual temperature excess after
    // 8 s is e^(-16) ~ 1e-7 of the peak: far below any effect on the stroke.
    let (_, samples, summary) = run_text(
        FORCE,
        &[
            "input.kind=\"pulse\"",
            "input.amplitude_a=8.0",
            "input.width_s=0.2",
            "time.duration_s=8.2",
        ],
    )
    .unwrap();
    let first = samples[0].actuators[0];
    let last = samples.last().unwrap().actuators[0];
    assert!(
        summary.min_rm < 1e-3 && summary.peak_contraction_mm > 1.0,
        "{summary:?}"
    );
    assert!(last.rm > 1.0 - 1e-9);
    assert!(
        (last.stroke_mm - first.stroke_mm).abs() < 1e-6,
        "{} vs {}",
        last.stroke_mm,
        first.stroke_mm
    );
    assert!((last.temperature_c - 25.0).abs() < 1e-3);
}

/// Every sample of the 6 mm pair: the strokes sum to the assembly's 6 mm to
/// rounding, and the forces balance to PAIR_TOL relative, or a 1e-10 mm
/// bracket times the pair's stiffness (a few N/mm).
fn assert_pair_balanced(samples: &[Sample]) {
    for s in samples {
        let (a, b) = (s.actuators[0], s.actuators[1]);
        assert!((a.stroke_mm + b.stroke_mm - 6.0).abs() < 1e-12);
        assert!(
            (a.force_n - b.force_n).abs() < 1e-7 * (1.0 + a.force_n),
            "t {} {} vs {}",
            s.time_s,
            a.force_n,
            b.force_n
        );
    }
}

#[test]
fn antagonistic_pair_conserves_total_length_and_balances_forces() {
    let (_, samples, summary) = run_text(PAIR, &[]).unwrap();
    let total = samples[0].actuators[0].stroke_mm + samples[0].actuators[1].stroke_mm;
    assert_relative_eq!(total, 6.0, epsilon = 1e-12);
    assert_pair_balanced(&samples);
    assert!(summary.peak_contraction_mm > 1.0, "{summary:?}");
}

#[test]
fn lag_shrinks_as_the_current_grows_and_is_the_time_to_reach_as() {
    // Single actuator, 3 N, steps of 5 to 8 A from 25 C.
    let m = prototype();
    let th = m.fiber.thermal;
    let mut last_lag = f64::INFINITY;
    for amp in [5.0, 6.0, 7.0, 8.0] {
        let (sim, samples, s) = run_text(
            FORCE,
            &[&format!("input.amplitude_a={amp}"), "time.step_s=1e-4"],
        )
        .unwrap();
        let lag = s.lag_s.expect("moves");
        assert!(lag < last_lag, "lag {lag} at {amp} A not below {last_lag}");
        last_lag = lag;
        // The heating curve is shifted by cm*sigma (Eq. 3.8). Motion of
        // 0.01 mm needs some Martensite gone: it starts after the generalised
        // temperature passes As - 5 C (Rm still > 0.998 there) and before
        // (As+Af)/2 (Rm = 0.5, half the stroke).
        let sigma0 = samples[0].actuators[0].stress_mpa;
        let shift = sim.actuators()[0].model.fiber.phase.cm_c_per_mpa * sigma0;
        let i = amp / 12.0;
        let t_lo = th.time_to_reach(25.0, 87.5 - 5.0 + shift, i).unwrap();
        let t_hi = th.time_to_reach(25.0, 92.5 + shift, i).unwrap();
        assert!(
            lag > t_lo && lag < t_hi,
            "{amp} A: lag {lag} not in ({t_lo}, {t_hi})"
        );
    }
}

#[test]
fn a_load_the_actuator_cannot_hold_is_an_error_naming_the_field() {
    let e = Simulator::new(
        &Scenario::from_toml_str(FORCE)
            .map(|mut s| {
                s.load = smact_sim::LoadConfig::ConstantForce { force_n: 500.0 };
                s
            })
            .unwrap(),
    )
    .unwrap_err();
    assert_eq!(e.field(), Some("load.force_n"), "{e}");
    assert!(e.to_string().contains("cannot hold"), "{e}");
}

#[test]
fn mass_spring_oscillates_at_the_natural_frequency() {
    // A 1 N dead weight and a 10 g mass. The load stays in the elastic range
    // of both phases, so the transformation driven by a large current only
    // changes the modulus from Em to Ep: the equilibrium moves by ~0.06 mm and
    // the mass is left oscillating about the Austenite equilibrium with a
    // small amplitude. Its period must be 2*pi*sqrt(m/K) with K = dF/dx of
    // the Austenite force law F(x) = s*factor(x)*Ep*strain(x), taken here by
    // central differences.
    let text = r#"
        [actuator]
        preset = "thesis-prototype"
        [load]
        kind = "constant-force"
        force_n = 1.0
        [input]
        kind = "constant"
        amplitude_a = 12.0
        [dynamics]
        mass_g = 10.0
        [time]
        duration_s = 0.3
        step_s = 1e-4
    "#;
    let (_, samples, _) = run_text(text, &[]).unwrap();
    let m = prototype();
    let g = m.geometry;
    let f_aus = |x: f64| m.force_n(x, m.fiber.mech.ep * g.strain(x));
    // Equilibrium stroke of Austenite under 1 N, by bisection.
    let (mut lo, mut hi) = (0.0, 5.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f_aus(mid) < 1.0 { lo = mid } else { hi = mid }
    }
    let x_eq = 0.5 * (lo + hi);
    let k = (f_aus(x_eq + 1e-4) - f_aus(x_eq - 1e-4)) / 2e-4; // N/mm
    let period = std::f64::consts::TAU * (10e-3 / (k * 1e3)).sqrt();
    // Downward zero crossings of the velocity once fully Austenite.
    let late: Vec<&Sample> = samples
        .iter()
        .filter(|s| s.actuators[0].rm < 1e-9)
        .collect();
    let mut crossings = Vec::new();
    for w in late.windows(2) {
        let (a, b) = (w[0].velocity_mm_s, w[1].velocity_mm_s);
        if a > 0.0 && b <= 0.0 {
            crossings.push(w[0].time_s + a / (a - b) * (w[1].time_s - w[0].time_s));
        }
    }
    assert!(crossings.len() >= 5, "{} crossings", crossings.len());
    let measured = (crossings.last().unwrap() - crossings[0]) / (crossings.len() - 1) as f64;
    // Symplectic Euler with >= 63 sub-steps per period shifts the frequency
    // by (omega*h)^2/24 < 0.1 %; the geometric nonlinearity over a 0.06 mm
    // amplitude adds less: 0.5 %.
    assert_relative_eq!(measured, period, max_relative = 0.005);
    // It oscillates about the Austenite equilibrium: the mean over whole
    // periods is x_eq to second order in the amplitude (< 1e-3 mm here).
    let (t0, t1) = (crossings[0], *crossings.last().unwrap());
    let window: Vec<f64> = late
        .iter()
        .filter(|s| s.time_s >= t0 && s.time_s < t1)
        .map(|s| s.actuators[0].stroke_mm)
        .collect();
    let mean = window.iter().sum::<f64>() / window.len() as f64;
    assert!((mean - x_eq).abs() < 1e-3, "mean {mean} vs {x_eq}");
}

#[test]
fn overdamped_motion_tends_to_the_quasi_static_response() {
    // A tiny mass (0.001 g) and viscous damping: the motion is overdamped and
    // lags the quasi-static one by about c/K. Halving c halves the deviation
    // (first order in c), and the deviation goes to zero with c.
    let quasi = run_text(PAIR, &[]).unwrap().1;
    let dev = |c: f64| {
        let dynamic = run_text(
            PAIR,
            &[
                "dynamics.mass_g=0.001",
                &format!("dynamics.damping_n_s_per_mm={c}"),
            ],
        )
        .unwrap()
        .1;
        worst_difference(&quasi, &dynamic)
    };
    let (d1, d2) = (dev(2e-4), dev(1e-4));
    let ratio = d1 / d2;
    assert!(
        (1.6..=2.4).contains(&ratio),
        "deviation {d1} -> {d2} mm, ratio {ratio}"
    );
    assert!(d2 < 0.05, "deviation {d2} mm");
}

mod properties {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

        /// Any pulse, any step: finite outputs, 0 <= Rm <= 1, force balance,
        /// conserved length, energy that only grows.
        #[test]
        fn any_pulse_any_step_is_well_behaved(
            amp in 0.0f64..12.0,
            width in 1e-3f64..0.2,
            dt in 5e-5f64..2e-2,
            t0 in 25.0f64..85.0,
            pair in any::<bool>(),
        ) {
            let base = if pair { PAIR } else { FORCE };
            let sets = [
                "input.kind=\"pulse\"".to_string(),
                format!("input.amplitude_a={amp}"),
                format!("input.width_s={width}"),
                format!("time.step_s={dt}"),
                "time.duration_s=0.3".to_string(),
                format!("actuator.initial_temperature_c={t0}"),
            ];
            let refs: Vec<&str> = sets.iter().map(|s| s.as_str()).collect();
            let (_, samples, summary) = run_text(base, &refs).unwrap();
            let mut energy = 0.0;
            for s in &samples {
                for a in s.actuators() {
                    for v in [a.temperature_c, a.rm, a.stress_mpa, a.force_n, a.stroke_mm, a.energy_j] {
                        prop_assert!(v.is_finite());
                    }
                    prop_assert!((0.0..=1.0).contains(&a.rm));
                }
                let a = s.actuators[0];
                prop_assert!(a.energy_j >= energy);
                energy = a.energy_j;
                if pair {
                    let b = s.actuators[1];
                    prop_assert!((a.stroke_mm + b.stroke_mm - 6.0).abs() < 1e-12);
                    prop_assert!((a.force_n - b.force_n).abs() < 1e-7 * (1.0 + a.force_n));
                } else {
                    // Dead weight of 3 N balanced to FORCE_TOL (1e-10 relative).
                    prop_assert!((a.force_n - 3.0).abs() < 1e-8, "force {}", a.force_n);
                }
            }
            // Energy of a pulse: 12 fibers * R * (amp/12)^2 * width (if it fits in the run).
            let r = 118.0 * 7.0 * 14.0 * 1e-3; // ohm/m * fiber length (7 gaps * l0 = 14 mm)
            let expected = 12.0 * r * (amp / 12.0).powi(2) * width.min(0.3);
            prop_assert!((summary.energy_j - expected).abs() <= 1e-9 * (1.0 + expected));
        }
    }
}

#[test]
fn flexinol_pair_with_latent_heat_balances_forces_and_heats_its_wire() {
    // Both actuators of the pair in Flexinol (natural convection, latent heat,
    // phase-dependent resistance, transformation law): the trial states of
    // the pair's equilibrium are settled like the committed ones, so the
    // forces balance to the solver's tolerance at every step.
    let mut sc = ScenarioDoc::parse(PAIR).unwrap().scenario().unwrap();
    let mut spec = ActuatorSpec::preset("thesis-prototype").unwrap();
    spec.material = smact_actuator::MaterialChoice::Preset("flexinol-lt".into());
    sc.actuator.preset = None;
    sc.actuator.spec = Some(spec.clone());
    if let smact_sim::LoadConfig::Antagonist { actuator, .. } = &mut sc.load {
        actuator.preset = None;
        actuator.spec = Some(spec);
    }
    let sim = Simulator::new(&sc).unwrap();
    let mut rec = Recorder::new(sc.output.every, sim.steps());
    let summary = sim.run(&mut rec).unwrap();
    assert_pair_balanced(&rec.samples);
    // The terminal resistance (the self-sensing signal) is the phase
    // mixture's: linear in Rm between the Martensite (80 micro-ohm cm) and
    // the Austenite (100) values, so R_M/R_A = 0.8 exactly.
    let model = &sim.actuators()[0].model;
    let (r_a, r_m) = (model.resistance_at_ohm(0.0), model.resistance_at_ohm(1.0));
    assert!((r_m / r_a - 0.8).abs() < 1e-12);
    for s in &rec.samples {
        let a = s.actuators[0];
        let share = (a.resistance_ohm - r_m) / (r_a - r_m);
        assert!((share - (1.0 - a.rm)).abs() < 1e-9, "{} vs {}", share, a.rm);
    }
    // 7.8 A over 12 fibers for 50 ms heats a 100 um Flexinol wire past its
    // Austenite start, so the driven actuator contracts.
    assert!(summary.peak_contraction_mm > 0.1, "{summary:?}");
}

#[test]
fn a_straight_wire_under_a_weight_contracts_by_the_transformation_strain() {
    // examples/straight-wire-dead-weight.toml: offset_angle_deg = 0 and
    // wires = 1, one straight Flexinol wire of La = 100 mm. Its stress is F/A
    // at any stroke (the factor is 1, sin(alpha) = 1), and under the
    // transformation law at a constant stress the strain is
    // eps = sigma/Ep + Rm*D, D = sigma*(1/Em - 1/Ep) + H_sat*(1 - exp(-sigma/sigma_t))
    // (docs/MODEL-wire.md), so the contraction since t = 0 is exactly
    // La*(Rm(0) - Rm)*D: a closed form in the fraction the run reports.
    let text = include_str!("../../../examples/straight-wire-dead-weight.toml");
    let (_, samples, summary) = run_text(text, &[]).unwrap();
    // flexinol-lt-150um: d = 0.1524 mm, Ep 83000, Em 28000 MPa,
    // H_sat 0.0393, sigma_t 10.2 MPa.
    let area = std::f64::consts::PI * 0.1524 * 0.1524 / 4.0;
    let sigma = 2.5 / area;
    let d = sigma * (1.0 / 28000.0 - 1.0 / 83000.0) + 0.0393 * (1.0 - (-sigma / 10.2).exp());
    // 8 s of 1 ms steps, every 10th kept, and t = 0.
    assert_eq!(samples.len(), 801);
    let rm0 = samples[0].actuators[0].rm;
    for s in &samples {
        let a = &s.actuators[0];
        // The dead weight's equilibrium holds the force to its solve's
        // tolerance; 1e-9 relative is far inside it here.
        assert_relative_eq!(a.stress_mpa, sigma, max_relative = 1e-9);
        let expected = 100.0 * (rm0 - a.rm) * d;
        // 1e-9 mm: the stroke's rounding (100 mm x a few ulp) and the stress's
        // 1e-9 relative above (d(eps)/d(sigma) x 1e-7 MPa x 100 mm < 1e-9 mm).
        assert!(
            (a.contraction_mm - expected).abs() < 1e-9,
            "t = {}: {} vs {expected}",
            s.time_s,
            a.contraction_mm
        );
    }
    // It transforms almost fully: a 4.25 % swing of which at least 99 %.
    assert!(
        summary.peak_contraction_mm > 0.99 * 100.0 * d,
        "{summary:?}"
    );

    // Two such wires in parallel with twice the weight and twice the supply
    // current are the same wire twice: each carries 0.41 A and 137 MPa, so
    // every sample's contraction and temperature agree (the arithmetic
    // differs by exact factors of 2, so to rounding: 1e-12 relative).
    let (_, pair, _) = run_text(
        text,
        &[
            "actuator.spec.wires=2",
            "load.force_n=5.0",
            "input.amplitude_a=0.82",
        ],
    )
    .unwrap();
    for (a, b) in samples.iter().zip(&pair) {
        let (a, b) = (&a.actuators[0], &b.actuators[0]);
        assert_relative_eq!(
            a.contraction_mm,
            b.contraction_mm,
            max_relative = 1e-12,
            epsilon = 1e-12
        );
        assert_relative_eq!(a.temperature_c, b.temperature_c, max_relative = 1e-12);
        assert_relative_eq!(
            2.0 * a.force_n,
            b.force_n,
            max_relative = 1e-12,
            epsilon = 1e-12
        );
    }
}

#[test]
fn regression_the_efficiency_of_a_lift_and_return_is_its_output_work_not_its_net_work() {
    // The review of 2026-12-25: one Flexinol wire lifting 2.5 N by 4.25 mm
    // and letting it down again reported work_j = 7.1e-5 J and an efficiency
    // of 4.3e-5, the net work of a cycle that returns (the weight gives back
    // on the way down what the wire gave it on the way up), where an SMA
    // engineer's efficiency is the lift's work over the electrical energy.
    let text = include_str!("../../../examples/straight-wire-dead-weight.toml");
    let mut doc = ScenarioDoc::parse(text).unwrap();
    // Every step kept, to check from the samples the shape of the
    // contraction: it sinks a little before the current comes on (the wire
    // settles towards ambient, about 3e-11 mm a step), rises to its peak
    // and falls back, each piece without a reversal.
    doc.set_assignment("output.every=1").unwrap();
    let sc = doc.scenario().unwrap();
    let sim = Simulator::new(&sc).unwrap();
    let mut rec = Recorder::new(sc.output.every, sim.steps());
    let s = sim.run(&mut rec).unwrap();
    let c: Vec<f64> = rec
        .samples
        .iter()
        .map(|x| x.actuators[0].contraction_mm)
        .collect();
    let top = c.iter().position(|&x| x == s.peak_contraction_mm).unwrap();
    let low = (0..=top).min_by(|&i, &j| c[i].total_cmp(&c[j])).unwrap();
    assert!(c[..=low].windows(2).all(|w| w[1] <= w[0]), "sinks");
    assert!(c[low..=top].windows(2).all(|w| w[1] >= w[0]), "rises");
    assert!(c[top..].windows(2).all(|w| w[1] <= w[0]), "falls");
    assert!(c[low] > -1e-6 && c[low] <= 0.0, "{}", c[low]);
    // So, with the weight's constant 2.5 N (the equilibrium holds it to 1e-9
    // relative, the trapezoid of a constant force is exact): the output work
    // is the lift from the lowest point to the peak, and the net work F x
    // the final contraction (N x mm = mJ).
    let f = 2.5;
    let lift = s.peak_contraction_mm - c[low];
    assert_relative_eq!(s.work_out_j, f * lift * 1e-3, max_relative = 1e-9);
    assert_relative_eq!(
        s.work_j,
        f * s.final_contraction_mm * 1e-3,
        max_relative = 1e-9
    );
    let eff = s.efficiency.unwrap();
    assert_relative_eq!(eff, s.work_out_j / s.energy_j, max_relative = 1e-15);
    // 10.6 mJ over about 1.6 J: a NiTi wire's efficiency is of the order of
    // 1 % (below its ~10 % thermodynamic bound); the net figure was 1e-4 of it.
    assert!((0.002..0.02).contains(&eff), "{s:?}");
}

#[test]
fn output_work_bounds_the_net_work_in_every_example() {
    // Invariants of the definitions (docs/MODEL-sim.md, "Work and
    // efficiency"): the output work is a sum of the steps' positive work, so
    // it is at least 0 and at least the net work, which is the same sum with
    // the negative steps too; the efficiency is output work over energy.
    for name in [
        "constant-force-step",
        "prototype-pair-mass",
        "control-switching",
        "straight-wire-dead-weight",
    ] {
        let path = format!("{}/../../examples/{name}.toml", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(&path).unwrap();
        let (_, _, s) = run_text(&text, &[]).unwrap();
        assert!(s.work_out_j >= 0.0, "{name}: {s:?}");
        // Rounding of the two sums: a few ulp of the work per step at most.
        let slack = 1e-15 * s.steps as f64 * s.work_out_j.abs().max(1e-9);
        assert!(s.work_out_j >= s.work_j - slack, "{name}: {s:?}");
        let eff = s.efficiency.unwrap();
        assert_relative_eq!(eff, s.work_out_j / s.energy_j, max_relative = 1e-15);
    }
}
