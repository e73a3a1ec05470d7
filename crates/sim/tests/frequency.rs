//! The frequency response (`smact_sim::frequency`) against closed forms.
//!
//! A straight wire of the thesis fiber with its thermal constants given
//! (one resistance, no latent heat, a linear loss) is a linear first-order
//! thermal system, `dT/dt = c i^2 - a (T - T_inf)`, under a square wave of
//! power: its periodic steady state is known exactly, whatever the
//! mechanics do.

use std::f64::consts::PI;

use smact_sim::frequency::{FrequencyResponse, bandwidth};
use smact_sim::{ScenarioDoc, SimError, Simulator};

/// c = 2000 degC/(A^2 s), a = 2 /s (time constant 0.5 s), ambient 25 C,
/// 0.3 A: the steady rise at the full current is c I^2 / a = 2000 * 0.09 / 2
/// = 90 degC (to 115 C: the thesis fiber is fully Austenite well below that,
/// and at 25 C fully Martensite), a duty of 0.3.
const WIRE: &str = r#"
    [actuator]
    thermal_c_c_per_a2s = 2000.0
    thermal_a_per_s = 2.0
    ambient_c = 25.0
    [actuator.spec]
    name = "straight-thesis-wire"
    offset_angle_deg = 0.0
    wires = 1
    length_mm = 100.0
    disks = 2
    disk_diameter_mm = 2.0
    disk_mass_g = 0.1
    notches = 1
    fiber_diameter_mm = 0.1
    material = "thesis-niti"
    wiring = "parallel"
    [load]
    kind = "constant-force"
    force_n = 0.5
    [input]
    kind = "pwm"
    amplitude_a = 0.3
    frequency_hz = 1.0
    duty = 0.3
    [time]
    duration_s = 10.0
    step_s = 0.01
"#;

const C: f64 = 2000.0;
const A: f64 = 2.0;
const I: f64 = 0.3;
const DUTY: f64 = 0.3;
const AMBIENT: f64 = 25.0;

fn response(table: &str) -> Result<FrequencyResponse, SimError> {
    let doc = ScenarioDoc::parse(&format!("{WIRE}\n[frequency_response]\n{table}"))?;
    Ok(FrequencyResponse::from_doc(&doc)?.expect("the table is there"))
}

fn points(fr: &FrequencyResponse) -> Vec<smact_sim::frequency::CyclePoint> {
    (0..fr.frequencies.len())
        .map(|k| {
            let (g, sc) = fr.scenario(k).unwrap();
            fr.run(g, &Simulator::new(&sc).unwrap()).unwrap().0
        })
        .collect()
}

#[test]
fn the_temperature_of_a_linear_wire_matches_the_first_order_closed_form() {
    // 0.05 to 5 Hz: w/a from 0.157 to 15.7, across the thermal corner
    // (a / 2 pi = 0.318 Hz). 2000 steps a period and 10 s of settling
    // (e^(-a 10) = 2e-9 of the start's difference left).
    let fr = response(
        "from_hz = 0.05\nto_hz = 5.0\npoints = 5\nsteps_per_cycle = 2000\nsettle_s = 10.0",
    )
    .unwrap();
    let dt_full = C * I * I / A; // 90 degC
    for p in points(&fr) {
        let period = p.grid.period_s;
        let w = 2.0 * PI / period;
        // Periodic steady state of the two exponential pieces: with x =
        // e^(-a D P) and y = e^(-a (1 - D) P), the peak rise is
        // dT (1 - x) / (1 - x y), the trough the peak times y.
        let x = (-A * DUTY * period).exp();
        let y = (-A * (1.0 - DUTY) * period).exp();
        let peak = dt_full * (1.0 - x) / (1.0 - x * y);
        let trough = peak * y;
        // The switch instants fall on steps (duty 0.3 of 2000 steps = 600),
        // where the extremes are; the thermal step is exact, so the only
        // error is rounding and the 2e-9 left of the transient: 1e-6 degC.
        let f = p.grid.frequency_hz;
        assert!(
            (p.temperature_max_c - (AMBIENT + peak)).abs() < 1e-6,
            "{f} Hz: peak {} C, closed form {}",
            p.temperature_max_c,
            AMBIENT + peak
        );
        assert!(
            (p.temperature_min_c - (AMBIENT + trough)).abs() < 1e-6,
            "{f} Hz: trough {} C, closed form {}",
            p.temperature_min_c,
            AMBIENT + trough
        );
        // The mean of a linear system's periodic response is the response
        // to the mean input: D dT. The m-point mean of a function with kinks
        // (the switches, on steps) is the trapezoid rule, error O(1/m^2)
        // times the slope jump: at most c I^2 P^2 / (12 m^2) ~ 2e-6 degC at
        // 0.05 Hz; 1e-4 degC allowed.
        assert!(
            (p.temperature_mean_c - (AMBIENT + DUTY * dt_full)).abs() < 1e-4,
            "{f} Hz: mean {} C, closed form {}",
            p.temperature_mean_c,
            AMBIENT + DUTY * dt_full
        );
        // First harmonic: the square wave's is (2/pi) sin(pi D) of the
        // full power; the system passes it with gain 1/sqrt(1 + (w/a)^2)
        // and lag atan(w/a). The m-point sums alias the harmonics near m,
        // which the square wave and the low pass make below 1e-5 of the
        // first: 1e-4 relative and 0.01 degree allowed.
        let u1 = 2.0 / PI * (PI * DUTY).sin();
        let amp = dt_full * u1 / (1.0 + (w / A).powi(2)).sqrt();
        let phase = -(w / A).atan().to_degrees();
        assert!(
            (p.temperature_amplitude_c / amp - 1.0).abs() < 1e-4,
            "{f} Hz: first harmonic {} C, closed form {amp}",
            p.temperature_amplitude_c
        );
        assert!(
            (p.temperature_phase_deg - phase).abs() < 0.01,
            "{f} Hz: phase {} deg, closed form {phase}",
            p.temperature_phase_deg
        );
        // Energy: the fiber's resistance (one, 100 mm of the thesis fiber)
        // times I^2 times the duty; only positive and periodic here.
        assert!(p.mean_power_w > 0.0 && p.drift_mm.abs() < 1e-9, "{p:?}");
    }
}

#[test]
fn the_mean_power_is_the_duty_times_the_full_power() {
    // Energy is N R_fiber int i^2 dt: over a period, D P R I^2; the mean
    // power does not depend on the frequency (1e-9 relative: rounding).
    // R from the sample's own resistance (one resistance: the same at any
    // phase), so this checks the period's bookkeeping, not R.
    let fr = response("from_hz = 0.1\nto_hz = 10.0\npoints = 3\nsettle_s = 2.0").unwrap();
    let (_, sc) = fr.scenario(0).unwrap();
    let sim = Simulator::new(&sc).unwrap();
    let r = sim.sample(&sim.initial_state().unwrap()).actuators[0].resistance_ohm;
    for p in points(&fr) {
        let want = DUTY * r * I * I;
        assert!(
            (p.mean_power_w / want - 1.0).abs() < 1e-9,
            "{} Hz: {} W, D R I^2 = {want}",
            p.grid.frequency_hz,
            p.mean_power_w
        );
    }
}

/// The Flexinol wire of examples/straight-wire-dead-weight.toml (0.15 mm LT,
/// 100 mm, 2.5 N, the material's own cooling and latent heat), driven at
/// Dynalloy's 1 s current, 0.41 A, half of each period.
fn flexinol(table: &str) -> FrequencyResponse {
    let text = WIRE
        .replace(
            "thermal_c_c_per_a2s = 2000.0\n    thermal_a_per_s = 2.0\n    ambient_c = 25.0\n",
            "",
        )
        .replace("fiber_diameter_mm = 0.1", "fiber_diameter_mm = 0.1524")
        .replace("\"thesis-niti\"", "\"flexinol-lt-150um\"")
        .replace("force_n = 0.5", "force_n = 2.5")
        .replace("amplitude_a = 0.3", "amplitude_a = 0.41")
        .replace("duty = 0.3", "duty = 0.5");
    let doc = ScenarioDoc::parse(&format!("{text}\n[frequency_response]\n{table}")).unwrap();
    FrequencyResponse::from_doc(&doc).unwrap().unwrap()
}

#[test]
fn the_stroke_falls_with_frequency_from_the_quasi_static_one_to_nothing() {
    // At 0.01 Hz (50 s on, 50 s off: tens of the wire's cooling times) the
    // wire transforms fully both ways: the stroke is the quasi-static one.
    // At 10 Hz the temperature ripple is a few degrees around a mean that
    // half the power holds: too little to cross the hysteresis.
    let fr = flexinol("from_hz = 0.01\nto_hz = 10.0\npoints = 7\nsettle_s = 30.0");
    let pts = points(&fr);
    let pp: Vec<f64> = pts.iter().map(|p| p.stroke_pp_mm()).collect();
    // Quasi-static stroke, independently: from rest (cold, under the
    // load: contraction 0), the contraction after a long constant 0.41 A
    // (60 s).
    let (_, mut sc) = fr.scenario(0).unwrap();
    sc.input = smact_sim::CurrentInput::Constant { amplitude_a: 0.41 };
    sc.time.duration_s = 60.0;
    let hot = Simulator::new(&sc)
        .unwrap()
        .run(&mut smact_sim::NullSink)
        .unwrap()
        .final_contraction_mm;
    // The periodic cold end returns to the rest state (50 s off); within
    // 1 % (the cold end after a full cycle need not be the first rest
    // state exactly: the strain law's memory of the first heating).
    assert!(hot > 3.0, "Flexinol gives about 4 % of 100 mm: {hot}");
    assert!(
        (pp[0] / hot - 1.0).abs() < 1e-2,
        "lowest frequency {} mm, quasi-static {hot} mm",
        pp[0]
    );
    // Falling (the ripple of a first-order thermal system shrinks with the
    // frequency, and the stroke follows the extremes), to almost nothing.
    for k in 1..pp.len() {
        assert!(
            pp[k] <= pp[k - 1] + 1e-9,
            "not falling at point {k}: {pp:?}"
        );
    }
    assert!(pp[pp.len() - 1] < 0.05 * pp[0], "{pp:?}");
    // The phase lags more at each frequency where the stroke is defined.
    let ph: Vec<f64> = pts.iter().map(|p| p.stroke_phase_deg).collect();
    assert!(ph[0] < 0.0, "{ph:?}");
    let bw = bandwidth(&pts, Some(0.5 * pp[0]), 0.01);
    // A stroke below the motion threshold at the lowest frequency has no
    // bandwidth: the same points with a threshold above their 4.25 mm.
    let none = bandwidth(&pts, None, 5.0);
    assert_eq!(
        (none.bandwidth_hz, none.harmonic_bandwidth_hz),
        (None, None)
    );
    let b = bw.bandwidth_hz.expect("crossed within 0.01-10 Hz");
    let h = bw.harmonic_bandwidth_hz.expect("crossed within 0.01-10 Hz");
    assert!(h < b, "the first harmonic falls first: {bw:?}");
    let m = bw
        .max_frequency_hz
        .expect("half the stroke is lost within the sweep");
    assert!(b > 0.01 && b < 10.0 && m > 0.01 && m < 10.0, "{bw:?}");
    assert_eq!(bw.required_met_at_lowest, Some(true));
    // Every point periodic: the settling (30 s) is long enough.
    for p in &pts {
        assert!(p.drift_mm < 1e-3 * pp[0], "{p:?}");
    }
}

#[test]
fn a_bad_table_is_refused_by_its_field() {
    let e = |t: &str| response(t).unwrap_err().to_string();
    let m = e("from_hz = 0.0\nto_hz = 1.0");
    assert!(
        m.contains("frequency_response.from_hz") && m.contains("Hz"),
        "{m}"
    );
    let m = e("from_hz = 2.0\nto_hz = 1.0");
    assert!(
        m.contains("frequency_response.to_hz") && m.contains("above"),
        "{m}"
    );
    let m = e("from_hz = 0.1\nto_hz = 1.0\npoints = 1");
    assert!(m.contains("frequency_response.points"), "{m}");
    let m = e("from_hz = 0.1\nto_hz = 1.0\nsteps_per_cycle = 5");
    assert!(m.contains("frequency_response.steps_per_cycle"), "{m}");
    let m = e("from_hz = 0.1\nto_hz = 1.0\nrequired_stroke_mm = nan");
    assert!(m.contains("frequency_response.required_stroke_mm"), "{m}");
    let m = e("from_hz = 0.1\nto_hz = 1.0\nsettle_s = inf");
    assert!(m.contains("frequency_response.settle_s"), "{m}");
    let m = e("from_hz = 0.1\nto_hz = 1.0\nsetle_s = 3.0");
    assert!(m.contains("frequency_response.setle_s"), "{m}");
    // Work: 200 points up to 1e4 Hz for 1e6 s is 1e12 steps and more.
    let m = e("from_hz = 1.0\nto_hz = 1e4\npoints = 200\nsettle_s = 1e6");
    assert!(m.contains("at most 1e10"), "{m}");
    // Not a PWM input.
    let doc = ScenarioDoc::parse(&format!(
        "{}\n[frequency_response]\nfrom_hz = 0.1\nto_hz = 1.0",
        WIRE.replace("kind = \"pwm\"", "kind = \"pulse-train\"")
            .replace(
                "frequency_hz = 1.0\n    duty = 0.3",
                "width_s = 0.5\n    period_s = 1.0"
            )
    ))
    .unwrap();
    let m = FrequencyResponse::from_doc(&doc).unwrap_err().to_string();
    assert!(
        m.contains("input.kind") && m.contains("pulse-train") && m.contains("pwm"),
        "{m}"
    );
    // A stop of the drive.
    let doc = ScenarioDoc::parse(&format!(
        "{}\n[frequency_response]\nfrom_hz = 0.1\nto_hz = 1.0",
        WIRE.replace("duty = 0.3", "duty = 0.3\n    stop_s = 5.0")
    ))
    .unwrap();
    let m = FrequencyResponse::from_doc(&doc).unwrap_err().to_string();
    assert!(m.contains("input.stop_s"), "{m}");
}

#[test]
fn the_steady_temperatures_and_the_shortfall_by_hand() {
    // Linear loss, one resistance: a constant 0.3 A holds 25 + 90 = 115 C,
    // no current the ambient 25 C (whatever the phase). At 0.05 Hz the
    // period peaks dT (1 - x)/(1 - x y) above ambient (x = e^(-a D P) =
    // e^(-12), y = e^(-28)): short of 115 C by 90 (1 - that), a fraction
    // (x - x y)/(1 - x y) ~ 6.1e-6 of the swing, and the trough is y of
    // the peak above 25 C; the larger is the shortfall. Temperatures within
    // 1e-12 C (rounding), the fraction within 1e-9.
    let fr = response(
        "from_hz = 0.05\nto_hz = 0.5\npoints = 2\nsteps_per_cycle = 2000\nsettle_s = 10.0",
    )
    .unwrap();
    let (g, sc) = fr.scenario(0).unwrap();
    let sim = Simulator::new(&sc).unwrap();
    let (p, _) = fr.run(g, &sim).unwrap();
    let (hot, cold) = fr.steady_temperatures(&sim, &p).expect("a PWM drive");
    assert!(
        (hot - 115.0).abs() < 1e-12 && (cold - 25.0).abs() < 1e-12,
        "{hot} {cold}"
    );
    let x = (-A * DUTY * 20.0f64).exp();
    let y = (-A * (1.0 - DUTY) * 20.0f64).exp();
    let peak = (1.0 - x) / (1.0 - x * y);
    let want = (1.0 - peak).max(peak * y);
    let got = FrequencyResponse::shortfall(&p, (hot, cold));
    assert!((got - want).abs() < 1e-9, "{got} vs {want}");
    // At 0.5 Hz (0.6 s on, 1.4 s off: about one time constant on) far short.
    let (g, sc) = fr.scenario(1).unwrap();
    let sim = Simulator::new(&sc).unwrap();
    let (p, _) = fr.run(g, &sim).unwrap();
    let steady = fr.steady_temperatures(&sim, &p).expect("a PWM drive");
    assert!(FrequencyResponse::shortfall(&p, steady) > 0.2);
}

/// The PI-controlled Flexinol wire of examples/straight-wire-tracking.toml
/// (kp 0.5 A/mm, ki 0.5 A/(mm s), 0-0.6 A, 10 ms samples, 1 ms steps)
/// tracking a sine of 1 mm around 2.5 mm.
fn tracking(table: &str) -> Result<FrequencyResponse, SimError> {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/straight-wire-tracking.toml"
    ))
    .unwrap();
    let base = &text[..text.find("[frequency_response]").unwrap()];
    let doc = ScenarioDoc::parse(&format!("{base}\n[frequency_response]\n{table}"))?;
    Ok(FrequencyResponse::from_doc(&doc)?.expect("the table is there"))
}

#[test]
fn a_pi_loop_tracks_a_slow_sine_and_its_error_obeys_parseval() {
    let fr = tracking("from_hz = 0.01\nto_hz = 2.0\npoints = 5\nsettle_s = 60.0").unwrap();
    // Snapped to whole samples: each period is n 10 ms samples, and the
    // frequency within half a sample of the log-spaced one (1/(2n)).
    for (k, &f) in fr.frequencies.iter().enumerate() {
        let n = (1.0 / f / 0.01).round();
        assert!(
            (1.0 / f - n * 0.01).abs() < 1e-12,
            "{f} Hz is not {n} samples"
        );
        let spaced = 0.01 * 200f64.powf(k as f64 / 4.0);
        assert!(
            (f / spaced - 1.0).abs() <= 0.5 / n + 1e-12,
            "{f} vs {spaced}"
        );
    }
    let pts = points(&fr);
    // The integral removes the error at zero frequency: at 0.01 Hz (100 s a
    // period, the loop settles in about 2 s) the gain is 1 within 1 % and
    // the lag under 1 degree; at 2 Hz the cooling cannot follow: the gain
    // is below 1/sqrt(2) and the contraction lags by more than 45 degrees.
    let (lo, hi) = (&pts[0], &pts[pts.len() - 1]);
    assert!((lo.tracking_gain() - 1.0).abs() < 1e-2, "{lo:?}");
    assert!(lo.stroke_phase_deg.abs() < 1.0, "{lo:?}");
    assert!(
        hi.tracking_gain() < 0.5f64.sqrt() && hi.stroke_phase_deg < -45.0,
        "{hi:?}"
    );
    let bw = fr.bandwidth(&pts);
    let b = bw.tracking_bandwidth_hz.expect("crossed within 0.01-2 Hz");
    assert!(b > 0.01 && b < 2.0, "{bw:?}");
    // Parseval: the error's mean square is its mean squared plus half the
    // squared amplitude of each harmonic, so at least the mean's and the
    // first harmonic's: (c_mean - 2.5)^2 + |A - g A e^(i phi)|^2 / 2. The
    // equality would hold for a sinusoidal response; the margin is the
    // higher harmonics'. 1e-9 mm^2 of rounding allowed.
    for p in &pts {
        let a = 1.0;
        let (g, phi) = (p.tracking_gain(), p.stroke_phase_deg.to_radians());
        let first = ((a - g * a * phi.cos()).powi(2) + (g * a * phi.sin()).powi(2)) / 2.0;
        let mean = (p.contraction_mean_mm - 2.5).powi(2);
        let ms = p.tracking_rms_error_mm.powi(2);
        assert!(
            ms >= mean + first - 1e-9,
            "{} Hz: {ms} < {mean} + {first}",
            p.grid.frequency_hz
        );
        // Periodic: the samples fall at the same instants of each period.
        assert!(p.drift_mm < 1e-6, "{p:?}");
    }
}

#[test]
fn a_tracking_response_refuses_what_it_cannot_run() {
    // 10 ms samples and 200 steps of 1 ms a period: at most 1/0.2 s = 5 Hz.
    let m = tracking("from_hz = 0.1\nto_hz = 10.0")
        .unwrap_err()
        .to_string();
    assert!(
        m.contains("frequency_response.to_hz") && m.contains("at most 5 Hz"),
        "{m}"
    );
    // A controller without a sine set point.
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/straight-wire-tracking.toml"
    ))
    .unwrap()
    .replace(
        "target_mm = { mean_mm = 2.5, amplitude_mm = 1.0, frequency_hz = 0.1 }",
        "target_mm = 2.5",
    );
    let m = FrequencyResponse::from_doc(&ScenarioDoc::parse(&text).unwrap())
        .unwrap_err()
        .to_string();
    assert!(m.contains("input.target_mm") && m.contains("sine"), "{m}");
}
