//! `smact simulate` of a scenario with a `[frequency_response]` table: the
//! shipped example, its figures checked against the table it prints, its
//! warnings, and the flags and values it refuses.

use crate::util::*;

fn example() -> String {
    examples()
        .join("straight-wire-frequency-response.toml")
        .to_str()
        .unwrap()
        .to_string()
}

fn col(rows: &[serde_json::Value], key: &str) -> Vec<f64> {
    rows.iter().map(|r| r[key].as_f64().unwrap()).collect()
}

#[test]
fn the_example_falls_from_the_quasi_static_stroke_and_its_bandwidth_is_its_tables() {
    let ex = example();
    let j = json(&["simulate", &ex]);
    let rows = j["tables"]["frequency_response"].as_array().unwrap();
    assert_eq!(rows.len(), 13);
    let f = col(rows, "frequency_hz");
    // Log-spaced from 0.01 to 10 Hz: each a factor 10^(3/12) = 1.778 above
    // the one before (1e-12: the powers' rounding).
    assert_eq!((f[0], f[12]), (0.01, 10.0));
    for k in 1..13 {
        assert!(
            (f[k] / f[k - 1] / 10f64.powf(0.25) - 1.0).abs() < 1e-12,
            "{f:?}"
        );
    }
    // Every period has at least 200 steps and the run whole periods.
    for r in rows {
        let (p, dt) = (
            r["period_s"].as_f64().unwrap(),
            r["step_s"].as_f64().unwrap(),
        );
        assert!(p / dt >= 200.0 - 1e-9, "{r}");
    }
    // Flexinol under 137 MPa: about 4.25 % of 100 mm at 0.01 Hz (the
    // isobaric loops of examples/data/flexinol give 4-4.6 % at 100-200 MPa).
    let pp = col(rows, "stroke_pp_mm");
    assert!(pp[0] > 4.0 && pp[0] < 4.6, "{pp:?}");
    assert_eq!(
        j["summary"]["low_frequency_stroke_mm"].as_f64(),
        Some(pp[0])
    );
    for k in 1..13 {
        assert!(pp[k] <= pp[k - 1] + 1e-9, "{pp:?}");
    }
    // The -3 dB points, recomputed from the printed table: the stroke (and
    // its first harmonic) at the bandwidth, interpolated linearly in log f
    // between its neighbours, is 1/sqrt(2) of the lowest frequency's
    // (1e-9 relative: the JSON carries every digit).
    let amp = col(rows, "stroke_amplitude_mm");
    for (key, y) in [("bandwidth_hz", &pp), ("harmonic_bandwidth_hz", &amp)] {
        let bw = j["summary"][key].as_f64().unwrap();
        let level = y[0] / 2f64.sqrt();
        let k = f.iter().position(|&x| x > bw).unwrap();
        assert!(y[k - 1] >= level && y[k] < level, "{key}: {bw} Hz, {y:?}");
        let w = (bw.ln() - f[k - 1].ln()) / (f[k].ln() - f[k - 1].ln());
        let at = y[k - 1] + w * (y[k] - y[k - 1]);
        assert!((at / level - 1.0).abs() < 1e-9, "{key}: {at} at {bw} Hz");
    }
    // The first harmonic falls first: the waveform's shape changes before
    // its extremes do (the stroke stays flat while each half period
    // transforms the wire fully).
    assert!(
        j["summary"]["harmonic_bandwidth_hz"].as_f64() < j["summary"]["bandwidth_hz"].as_f64(),
        "{}",
        j["summary"]
    );
    // The highest frequency giving the required 3 mm, the same way on pp.
    let req = j["summary"]["required_stroke_mm"].as_f64().unwrap();
    assert_eq!(req, 3.0);
    let fm = j["summary"]["max_frequency_hz"].as_f64().unwrap();
    let k = f.iter().position(|&x| x > fm).unwrap();
    let w = (fm.ln() - f[k - 1].ln()) / (f[k].ln() - f[k - 1].ln());
    let at = pp[k - 1] + w * (pp[k] - pp[k - 1]);
    assert!((at / req - 1.0).abs() < 1e-9, "{at} mm at {fm} Hz");
    // A response lags: every defined phase is negative, and the
    // temperature's approaches the first-order -90 degrees at 10 Hz.
    for key in ["stroke_phase_deg", "temperature_phase_deg"] {
        assert!(col(rows, key).iter().all(|&p| p < 0.0), "{key}");
    }
    let tp = col(rows, "temperature_phase_deg");
    assert!(tp[12] < -85.0 && tp[12] > -90.0, "{tp:?}");
    // Periodic at every frequency with 40 s of settling: no warning.
    assert!(warning_codes(&j).is_empty(), "{}", j["warnings"]);
}

#[test]
fn a_short_settling_and_a_high_first_frequency_are_warned_of() {
    let ex = example();
    // No settling: the two measured periods are the first two, from rest,
    // and differ.
    let j = json(&[
        "simulate",
        &ex,
        "--set",
        "frequency_response.settle_s=0",
        "--set",
        "frequency_response.points=4",
    ]);
    let w = warnings_of(&j, "not-periodic");
    assert_eq!(w.len(), 1, "{}", j["warnings"]);
    assert!(w[0].contains("frequency_response.settle_s"), "{}", w[0]);
    // From 0.1 Hz (5 s on, 5 s off) the wire cools to 49 C only, not to
    // the 25 C ambient a current off holds: not quasi-static. From 0.03 Hz
    // (16.7 s each way) it does (25.3 C, 0.2 % of the 156 C swing short):
    // no warning, whatever the spacing of the points.
    let j = json(&[
        "simulate",
        &ex,
        "--set",
        "frequency_response.from_hz=0.1",
        "--set",
        "frequency_response.points=4",
    ]);
    let w = warnings_of(&j, "not-quasi-static");
    assert_eq!(w.len(), 1, "{}", j["warnings"]);
    assert!(
        w[0].contains("frequency_response.from_hz") && w[0].contains("0.1 Hz"),
        "{}",
        w[0]
    );
    for points in ["2", "13"] {
        let j = json(&[
            "simulate",
            &ex,
            "--set",
            "frequency_response.from_hz=0.03",
            "--set",
            &format!("frequency_response.points={points}"),
        ]);
        assert!(
            warnings_of(&j, "not-quasi-static").is_empty(),
            "{}",
            j["warnings"]
        );
    }
}

#[test]
fn flags_and_values_a_frequency_response_cannot_take_are_refused() {
    let ex = example();
    for (flags, needle) in [
        (vec!["--shard", "1/2"], "--shard 1/2"),
        (vec!["--cycles", "1000"], "--cycles"),
        (vec!["--series"], "--series"),
        (vec!["--every", "10"], "--every 10"),
    ] {
        let mut args = vec!["simulate", ex.as_str()];
        args.extend(flags);
        let err = stderr_of(&args, 2);
        assert!(
            err.contains(needle) && err.contains("[frequency_response]"),
            "{err}"
        );
    }
    // --monte-carlo N needs a [monte_carlo] table saying what varies.
    let err = stderr_of(&["simulate", ex.as_str(), "--monte-carlo", "4"], 2);
    assert!(
        err.contains("--monte-carlo 4") && err.contains("no [monte_carlo] table"),
        "{err}"
    );
    // A bad value by --set: usage (2), named by its key path.
    for (set, field) in [
        ("frequency_response.points=1", "frequency_response.points"),
        ("frequency_response.to_hz=0.001", "frequency_response.to_hz"),
        (
            "frequency_response.from_hz=nan",
            "frequency_response.from_hz",
        ),
        (
            "frequency_response.steps_per_cycle=3",
            "frequency_response.steps_per_cycle",
        ),
        ("input.stop_s=3.0", "input.stop_s"),
    ] {
        let err = stderr_of(&["simulate", &ex, "--set", set], 2);
        assert!(
            err.contains(field) && !err.contains("panicked"),
            "{set}: {err}"
        );
    }
    // A file whose drive is not PWM: the file's fault (1), named.
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.toml");
    let text = std::fs::read_to_string(&ex).unwrap().replace(
        "kind = \"pwm\"\namplitude_a = 0.41\nfrequency_hz = 0.1   # replaced at each frequency of the response\nduty = 0.5",
        "kind = \"constant\"\namplitude_a = 0.41",
    );
    assert!(text.contains("kind = \"constant\""));
    std::fs::write(&bad, text).unwrap();
    let err = stderr_of(&["simulate", bad.to_str().unwrap()], 1);
    assert!(
        err.contains("input.kind") && err.contains("\"pwm\""),
        "{err}"
    );
}

#[test]
fn csv_and_a_figure_are_written() {
    let ex = example();
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("fr.csv");
    let png = dir.path().join("fr.png");
    smact()
        .args(["simulate", &ex, "--set", "frequency_response.points=3"])
        .args(["--format", "csv", "--out", csv.to_str().unwrap()])
        .args(["--plot", png.to_str().unwrap()])
        .assert()
        .success();
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(
        text.contains("frequency_hz,period_s,step_s,cycles,stroke_pp_mm"),
        "{text}"
    );
    assert!(std::fs::metadata(&png).unwrap().len() > 1000);
}

#[test]
fn the_tracking_example_reports_its_gain_and_its_bandwidth_from_its_table() {
    let ex = examples().join("straight-wire-tracking.toml");
    let j = json(&["simulate", ex.to_str().unwrap()]);
    assert_eq!(j["summary"]["drive"], "controller");
    assert_eq!(j["summary"]["control_law"], "pid");
    let rows = j["tables"]["frequency_response"].as_array().unwrap();
    assert_eq!(rows.len(), 11);
    let f = col(rows, "frequency_hz");
    let gain = col(rows, "tracking_gain");
    // The gain is the first harmonic over the set point's 1 mm.
    let amp = col(rows, "stroke_amplitude_mm");
    for k in 0..rows.len() {
        assert!((gain[k] - amp[k] / 1.0).abs() < 1e-12, "{k}");
        assert_eq!(rows[k]["target_amplitude_mm"].as_f64(), Some(1.0));
    }
    // Integral action: perfect tracking at low frequency (1 % for the
    // 100 s period's residual dynamics).
    assert!((gain[0] - 1.0).abs() < 1e-2, "{gain:?}");
    assert_eq!(
        j["summary"]["low_frequency_tracking_gain"].as_f64(),
        Some(gain[0])
    );
    // -3 dB of perfect tracking, from the printed gains.
    let bw = j["summary"]["tracking_bandwidth_hz"].as_f64().unwrap();
    let level = 0.5f64.sqrt();
    let k = f.iter().position(|&x| x > bw).unwrap();
    assert!(gain[k - 1] >= level && gain[k] < level, "{bw} {gain:?}");
    let w = (bw.ln() - f[k - 1].ln()) / (f[k].ln() - f[k - 1].ln());
    let at = gain[k - 1] + w * (gain[k] - gain[k - 1]);
    assert!((at / level - 1.0).abs() < 1e-9, "{at} at {bw} Hz");
    // The RMS error grows with frequency once the loop stops following: at
    // 0.01 Hz it is the residual of a gain within 1 % of 1 (at most about
    // 0.01 mm / sqrt(2) for the first harmonic's part); at 2 Hz the gain is
    // below 1/sqrt(2) with a lag past 45 degrees (tests/frequency.rs of the
    // sim crate), and Parseval puts the error at |1 - g e^(i phi)| / sqrt(2)
    // of the 1 mm amplitude or more, above 0.5 mm for any g <= 0.29 or lag
    // past 90 degrees, as the table's first harmonic of about 0.12 mm is.
    let e = col(rows, "tracking_rms_error_mm");
    assert!(e[0] < 0.01 && e[rows.len() - 1] > 0.5, "{e:?}");
    assert!(warning_codes(&j).is_empty(), "{}", j["warnings"]);
}

#[test]
fn check_step_runs_the_response_at_half_the_step_and_warns_where_it_moves() {
    let ex = example();
    // At the defaults the figures converge: 200 and 400 steps a period put
    // the stroke's -3 dB point within 0.05 % (measured 0.048 %), under the
    // 1 % of the run's step check; no warning.
    let j = json(&["simulate", &ex, "--check-step"]);
    let rows = j["tables"]["step_check"].as_array().unwrap();
    let bw = rows.iter().find(|r| r["figure"] == "bandwidth_hz").unwrap();
    assert_eq!(bw["value"], j["summary"]["bandwidth_hz"]);
    let (a, b) = (
        bw["value"].as_f64().unwrap(),
        bw["value_at_half_step"].as_f64().unwrap(),
    );
    assert!((bw["estimated_error"].as_f64().unwrap() - 2.0 * (a - b).abs()).abs() < 1e-15);
    assert!(bw["relative_error"].as_f64().unwrap() < 0.01, "{bw}");
    assert!(
        warnings_of(&j, "step-dependent").is_empty(),
        "{}",
        j["warnings"]
    );
    // 20 steps a period (the range's least) and a step too long to refine
    // it: the bandwidths move by several per cent and are warned of.
    let j = json(&[
        "simulate",
        &ex,
        "--check-step",
        "--set",
        "frequency_response.steps_per_cycle=20",
        "--set",
        "time.step_s=10",
        "--set",
        "frequency_response.points=7",
    ]);
    let w = warnings_of(&j, "step-dependent");
    assert_eq!(w.len(), 1, "{}", j["warnings"]);
    assert!(
        w[0].contains("frequency_response.steps_per_cycle"),
        "{}",
        w[0]
    );
}

#[test]
fn the_monte_carlo_example_spreads_the_bandwidth_around_the_nominal_response() {
    let ex = examples().join("straight-wire-frequency-response-monte-carlo.toml");
    let j = json(&[
        "simulate",
        ex.to_str().unwrap(),
        "--monte-carlo",
        "12",
        "--quiet",
    ]);
    assert_eq!(j["summary"]["runs"], 12);
    assert_eq!(j["summary"]["runs_failed"], 0);
    let rows = j["tables"]["monte_carlo_summary"].as_array().unwrap();
    let bw = rows.iter().find(|r| r["figure"] == "bandwidth_hz").unwrap();
    let q = |k: &str| bw[k].as_f64().unwrap();
    assert!(
        q("min") <= q("p5") && q("p5") <= q("p50") && q("p50") <= q("p95") && q("p95") <= q("max")
    );
    // The nominal response is in the spread of its draws (a room of 15-35 C
    // around the example's 25 C, the diameter around its 0.1524 mm).
    let nominal = j["summary"]["bandwidth_hz"].as_f64().unwrap();
    assert!(
        q("min") < nominal && nominal < q("max"),
        "{nominal} outside {bw}"
    );
    // Bands per frequency, ordered, and the same again for the same seed.
    for b in j["tables"]["frequency_response_bands"].as_array().unwrap() {
        let (lo, mid, hi) = (
            b["stroke_pp_p5_mm"].as_f64().unwrap(),
            b["stroke_pp_p50_mm"].as_f64().unwrap(),
            b["stroke_pp_p95_mm"].as_f64().unwrap(),
        );
        assert!(lo <= mid && mid <= hi, "{b}");
    }
    let again = json(&[
        "simulate",
        ex.to_str().unwrap(),
        "--monte-carlo",
        "12",
        "--quiet",
    ]);
    assert_eq!(again["tables"], j["tables"]);
    // A --set the draws would replace is refused (the room is drawn from
    // its own 15-35 C in every run), as in any Monte Carlo analysis.
    let ex = ex.to_str().unwrap();
    let err = stderr_of(&["simulate", ex, "--set", "actuator.ambient_c=30"], 2);
    assert!(err.contains("monte_carlo.vary[0]"));
    // --check-step is the nominal response's business.
    stderr_of(&["simulate", ex, "--check-step"], 2);
}
