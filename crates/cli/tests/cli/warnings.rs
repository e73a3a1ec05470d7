//! Warnings with reasons (stderr in text, a `warnings` array in JSON),
//! `--deny-warnings`, and the exit codes: 0 success, 1 failure, 2 usage.

use crate::util::*;

#[test]
fn regression_readme_bend_beyond_reach_warns() {
    // The README's `bend --axis-deg 30 --angle-deg 40` asked A2 for +5.67 %
    // strain while `--reach` on the same preset gives 28.3 deg there.
    let v = json(&[
        "bend",
        "--preset",
        "two-pair",
        "--axis-deg",
        "30",
        "--angle-deg",
        "40",
    ]);
    let codes = warning_codes(&v);
    assert!(codes.contains(&"beyond-reach".to_string()), "{codes:?}");
    assert!(
        codes.contains(&"strain-beyond-limit".to_string()),
        "{codes:?}"
    );
    // Within reach: no warning.
    let v = json(&[
        "bend",
        "--preset",
        "two-pair",
        "--axis-deg",
        "30",
        "--angle-deg",
        "20",
    ]);
    assert!(warning_codes(&v).is_empty(), "{}", v["warnings"]);
}

/// `optimize` of a 5 mm stroke in a 20 x 60 mm envelope on a small grid
/// (diameter, length and beta points, no refinement), then `extra`.
fn small_optimize<'a>(points: [&'a str; 3], extra: &[&'a str]) -> Vec<&'a str> {
    let mut a = vec![
        "optimize",
        "--envelope-diameter-mm",
        "20",
        "--envelope-length-mm",
        "60",
        "--stroke-mm",
        "5",
        "--quiet",
        "--diameter-points",
        points[0],
        "--length-points",
        points[1],
        "--beta-points",
        points[2],
        "--no-refine",
    ];
    a.extend_from_slice(extra);
    a
}

#[test]
fn regression_optimum_on_the_notch_bound_warns_with_the_flag() {
    let v = json(&small_optimize(["6", "8", "6"], &[]));
    let best = v["tables"]["designs"][0]["notches"].as_i64().unwrap();
    let on_bound = v["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .any(|w| w["message"].as_str().unwrap().contains("--notches-max 24"));
    assert_eq!(best == 24, on_bound, "{}", v["warnings"]);
}

#[test]
fn stresses_beyond_the_one_cycle_limit_and_hot_pulses_warn() {
    // The default force-stroke runs Austenite to 2400 MPa (4 % strain at
    // Ep = 60000 MPa): far beyond the 600 MPa one-cycle limit of the table.
    let v = json(&["actuator", "force-stroke"]);
    assert!(warning_codes(&v).contains(&"stress-beyond-limit".to_string()));
    // A 3 A pulse of 50 ms heats a 100 um thesis fiber far past 400 C
    // (Eq. 3.2: 25 + C i^2/a (1 - e^{-a t}) = 25 + 4179.8*9/0.6566*0.0323 = 1875 C).
    let v = json(&["fiber", "heat", "--current-a", "3", "--pulse-ms", "50"]);
    assert!(warning_codes(&v).contains(&"temperature-beyond-model".to_string()));
    let v = json(&["fiber", "heat", "--current-a", "0.6", "--pulse-ms", "50"]);
    assert!(warning_codes(&v).is_empty(), "{}", v["warnings"]);
}

#[test]
fn deny_warnings_fails_after_writing_and_exit_codes_tell_usage_from_failure() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("fs.json");
    let o = smact()
        .args([
            "actuator",
            "force-stroke",
            "--format",
            "json",
            "--deny-warnings",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    assert!(
        out.exists(),
        "the report is written before the warnings fail the run"
    );
    assert!(String::from_utf8_lossy(&o.stderr).contains("warning:"));
    // Usage: a bad value (2).
    let o = smact()
        .args(["fiber", "heat", "--pulse-ms", "-1"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    // Usage: --out whose extension contradicts --format (2), and nothing written.
    let bad = dir.path().join("x.json");
    let o = smact()
        .args(["fiber", "heat", "--out"])
        .arg(&bad)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--format"));
    assert!(!bad.exists());
    // Failure: a file that does not exist (1).
    let o = smact()
        .args(["actuator", "info", "/no/such/file.toml"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1));
    // Failure: no design meets the requirement (1).
    let o = smact()
        .args([
            "optimize",
            "--envelope-diameter-mm",
            "3",
            "--envelope-length-mm",
            "10",
            "--stroke-mm",
            "5",
            "--goal",
            "min-mass",
            "--force-n",
            "1000",
            "--quiet",
        ])
        .output()
        .unwrap();
    assert_eq!(
        o.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    // Failure: no length gives the force (1). Regression (the docs audit of
    // 2026-12-25): design exited 2 here. 1000 N is far beyond the
    // prototype at any length (thesis Fig. 4.4: its force at 2.5 mm over the
    // length is tens of newtons at most).
    let o = smact()
        .args([
            "design",
            "--preset",
            "thesis-prototype",
            "--force-n",
            "1000",
            "--stroke-mm",
            "2.5",
            "--solve",
            "la",
        ])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("no length_mm in"), "{err}");
}

#[test]
fn regression_simulate_reported_a_22561_c_fiber_without_a_warning() {
    // examples/constant-force-step.toml at 60 A: 5 A in each of the 12
    // fibers, heated for 0.95 s from 25 C with the fitted C = 2120 and
    // a = 2 (Eq. 3.2): 25 + 2120*25/2*(1 - e^-1.9) = 22561 C, which
    // `simulate` printed as its peak with no warning.
    let ex = examples().join("constant-force-step.toml");
    let p = ex.to_str().unwrap();
    let v = json(&[
        "simulate",
        p,
        "--summary-only",
        "--set",
        "input.amplitude_a=60",
    ]);
    let peak = v["summary"]["peak_temperature_c"].as_f64().unwrap();
    assert!((peak - 22561.0).abs() < 1.0, "{peak}");
    let w = warnings_of(&v, "temperature-beyond-model");
    assert_eq!(w.len(), 1, "{}", v["warnings"]);
    assert!(
        w[0].starts_with("the run, peak fiber temperature: 22561"),
        "{}",
        w[0]
    );
    // The example itself (6 A: 25 + 2120*0.25/2*0.8504 = 250 C) is within
    // every limit.
    let v = json(&["simulate", p, "--summary-only"]);
    assert!(warning_codes(&v).is_empty(), "{}", v["warnings"]);
}

#[test]
fn simulated_pulses_that_never_move_the_actuator_warn_as_the_thesis_reading_predicts() {
    // docs/MODEL-sim.md, the pulse experiments (C = 2120, a = 2, I/12 per
    // fiber, 50 ms: T = T_ss + (T0 - T_ss) e^-0.1, T_ss = 25 + 1060 i^2).
    // Read literally (T0 = 25 C) the 13 pulses reach 37.4-67.6 C, below
    // As = 97.9 C under the pre-stretch: none moves. From the warm start
    // (T0 = 80 C) 5.1 A reaches 216.5 - 136.5*0.905 = 93.0 C, still below
    // As, and so do 4.2-4.8 A; that 5.4 A and up move (9 of 13, the docs'
    // table) is the phase model's gradual onset, smact's own result.
    // One warning per run (a sweep's shards merge into the whole sweep's
    // warnings), in the sweep's order.
    let sweep = |file: &str| {
        let p = examples().join(file);
        let v = json(&["simulate", p.to_str().unwrap(), "--summary-only"]);
        warnings_of(&v, "stays-martensite")
            .iter()
            .map(|w| w.split(':').next().unwrap().to_string())
            .collect::<Vec<_>>()
    };
    let literal = sweep("prototype-pulse-literal.toml");
    assert_eq!(literal.len(), 13, "{literal:?}");
    assert_eq!(literal[0], "sweep value 4.2");
    assert_eq!(literal[12], "sweep value 7.8");
    assert_eq!(
        sweep("prototype-pulse-amplitude.toml"),
        [
            "sweep value 4.2",
            "sweep value 4.5",
            "sweep value 4.8",
            "sweep value 5.1"
        ]
    );
}

#[test]
fn a_monte_carlo_warning_counts_the_runs_its_table_shows_beyond_the_limit() {
    // 7.74 A puts the nominal wire at the model's 400 C edge after 0.95 s of
    // heating (25 + 2120/2*(7.74/12)^2*(1 - e^-1.9) = 400.0 C), so the
    // tolerances put some runs on either side. The warning must count
    // exactly the runs whose row in the runs table is above 400 C.
    let ex = examples().join("prototype-monte-carlo.toml");
    let v = json(&[
        "simulate",
        ex.to_str().unwrap(),
        "--monte-carlo",
        "8",
        "--set",
        "time.step_s=1e-3",
        "--set",
        "input.amplitude_a=7.74",
        "--series",
    ]);
    let rows = v["tables"]["monte_carlo_runs"].as_array().unwrap();
    let above = rows
        .iter()
        .filter(|r| r["peak_temperature_c"].as_f64().unwrap() > 400.0)
        .count();
    // The seed gives runs on both sides (not a test of nothing).
    assert!(above > 0 && above < 8, "{above}");
    let w = warnings_of(&v, "temperature-beyond-model");
    assert_eq!(w.len(), 1, "{}", v["warnings"]);
    assert!(w[0].starts_with(&format!("{above} of 8 runs")), "{}", w[0]);
}

#[test]
fn regression_a_steady_current_beyond_the_model_went_unwarned_in_actuator_and_design() {
    // The prototype's fitted fiber (C = 2120 degC/(A^2 s), a = 2 1/s, 25 C
    // ambient) under a steady supply current I shared by its 2 nn fibers
    // settles at 25 + C (I / (2 nn))^2 / a (Eq. 3.2 at t -> infinity).
    // 20 A on the 6-notch prototype: 25 + 2120*(20/12)^2/2 = 2969.4 C.
    let v = json(&["actuator", "force-stroke", "--current-a", "20"]);
    let w = warnings_of(&v, "temperature-beyond-model");
    assert_eq!(w.len(), 1, "{}", v["warnings"]);
    assert!(w[0].contains("2969.4"), "{}", w[0]);
    // 5 A: 25 + 2120*(5/12)^2/2 = 209 C, within the model.
    let v = json(&["actuator", "force-stroke", "--current-a", "5"]);
    assert!(warnings_of(&v, "temperature-beyond-model").is_empty());
    // A design's candidates each split the current among their own fibers:
    // the new fiber_temperature_c column is the formula, and the warning
    // quotes the hottest listed design.
    let v = json(&[
        "design",
        "--force-n",
        "5",
        "--stroke-mm",
        "3",
        "--current-a",
        "20",
        "--solve",
        "notches",
        "--list",
        "5",
    ]);
    let rows = v["tables"]["solutions"].as_array().unwrap();
    assert_eq!(rows.len(), 5);
    let mut hottest = f64::NEG_INFINITY;
    for r in rows {
        let nn = r["notches"].as_f64().unwrap();
        let t = r["fiber_temperature_c"].as_f64().unwrap();
        let expected = 25.0 + 2120.0 * (20.0 / (2.0 * nn)).powi(2) / 2.0;
        // Rounding only: the same formula in another order.
        assert!(
            (t - expected).abs() < 1e-9 * expected,
            "{nn}: {t} vs {expected}"
        );
        hottest = hottest.max(t);
    }
    let w = warnings_of(&v, "temperature-beyond-model");
    assert_eq!(w.len(), 1, "{}", v["warnings"]);
    // 7 notches: 25 + 2120*(20/14)^2/2 = 2188.27 C.
    assert!((hottest - 2188.265).abs() < 0.01, "{hottest}");
    assert!(w[0].contains("2188.27"), "{}", w[0]);
}

#[test]
fn a_given_fiber_temperature_beyond_the_model_warns_in_bend_and_optimize() {
    // 450 C is inside the statics' input range (-100-500 C) and the
    // temperature flags' range, but above the model's 400 C.
    let hot = |t: &str| {
        let bend = json(&["bend", "--preset", "two-pair", "--heat", &format!("A1={t}")]);
        let opt = json(&small_optimize(
            ["4", "4", "4"],
            &["--drive", "temperature", "--temperature-c", t],
        ));
        (
            warnings_of(&bend, "temperature-beyond-model"),
            warnings_of(&opt, "temperature-beyond-model"),
        )
    };
    let (bend, opt) = hot("450");
    assert!(
        bend.len() == 1 && bend[0].starts_with("--heat A1: 450 C"),
        "{bend:?}"
    );
    assert!(opt.len() == 1 && opt[0].contains("450 C"), "{opt:?}");
    let (bend, opt) = hot("150");
    assert!(bend.is_empty() && opt.is_empty(), "{bend:?} {opt:?}");
}

/// Regressions of the bad-input audit of 2026-12-25: values the commands
/// took silently or turned into a 19 GB allocation; each is now refused
/// before any work, naming its flag or key.
#[test]
fn regression_audit_inputs_are_refused_by_name() {
    let ex = examples();
    let switching = ex.join("control-switching.toml");
    let switching = switching.to_str().unwrap();
    // A pose checked its strain limits only with --reach: -inf silently
    // removed the check (and printed "beyond -inf %").
    fails_with(
        &[
            "bend",
            "--preset",
            "two-pair",
            "--angle-deg",
            "40",
            "--max-contraction=-inf",
        ],
        "--max-contraction = -inf is invalid",
    );
    // 8 x a 10000 x 10000 figure: 80000^2 pixels, beyond 1e8; refused
    // before any work, so nothing is written.
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("b.png");
    fails_with(
        &[
            "--scale",
            "8",
            "--size",
            "10000x10000",
            "fiber",
            "heat",
            "--plot",
            png.to_str().unwrap(),
        ],
        "a PNG of 80000 x 80000 pixels",
    );
    assert!(!png.exists());
    // A subnormal sensor resolution overflowed the quantisation's quotient
    // and gave a silently different run (1 switch instead of 363).
    fails_with(
        &["simulate", switching, "--set", "input.resolution_mm=1e-310"],
        "input.resolution_mm = 1e-310 is invalid",
    );
    // simulate took --cycles beyond the fatigue table (design and bend
    // refuse it): Flexinol's table ends at 1e6 cycles.
    let step = ex.join("constant-force-step.toml");
    fails_with(
        &[
            "simulate",
            step.to_str().unwrap(),
            "--material",
            "flexinol-lt",
            "--cycles",
            "1e308",
        ],
        "--cycles 1e308: cycles = 1e308 is invalid: is beyond the fatigue table, whose last point \
         is 1e6 cycles",
    );
    // Refusals in the flag's own name and unit: 5e-324 bar became 0 MPa
    // and was refused as `mckibben_pressure_mpa`; 1e308 deg as the angle in
    // radians under the library's name `angle (theta)`.
    fails_with(
        &["compare", "--pressure-bar", "5e-324"],
        "--pressure-bar = 5e-324 is invalid: must be between 0.001 and 100",
    );
    fails_with(
        &["bend", "--preset", "two-pair", "--angle-deg", "1e308"],
        "--angle-deg = 1e308 is invalid",
    );
    // 6 currents x 200001 samples = 1200006 rows, beyond 1e6 in memory.
    fails_with(
        &["fiber", "heat", "--duration-s", "200", "--dt-ms", "1"],
        "gives 200001 samples for each of 6 current(s), 1200006 rows",
    );
    // A duration beyond f64's range is said in words, not as inf.
    let out = smact()
        .args(["fiber", "heat", "--duration-s", "1e308"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("more than 1.8e308 samples") && !err.contains("inf"),
        "{err}"
    );
}

/// Regression (the bad-input audit of 2026-12-25): the force an actuator
/// reaches at 50 % strain was printed as `(its force - the load) + the load`,
/// which cancels to 0 for a load of 1e20 N; it is the actuator's own force,
/// the same whatever load was asked. Huge loads print in exponent form and an
/// overflowing strain in words, never as inf or in 300 digits.
#[test]
fn regression_unreachable_load_messages_keep_their_numbers() {
    let reach = |load: &str| {
        let out = smact()
            .args([
                "actuator",
                "force-stroke",
                "--preset",
                "thesis-prototype",
                "--force-n",
                load,
            ])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(1), "{load}");
        let err = String::from_utf8_lossy(&out.stderr).to_string();
        let pulls = err
            .split("pulls only ")
            .nth(1)
            .and_then(|r| r.split(' ').next())
            .unwrap_or_else(|| panic!("{err}"))
            .to_string();
        (err, pulls)
    };
    let (e5, f5) = reach("1e5");
    let (e20, f20) = reach("1e20");
    assert_eq!(f5, f20, "{e5}\n{e20}");
    assert!(f20.parse::<f64>().unwrap() > 1000.0, "{e20}");
    assert!(e20.contains("--force-n 1e20 with"), "{e20}");
    let out = smact()
        .args([
            "actuator",
            "recover",
            "--preset",
            "thesis-prototype",
            "--load-n",
            "1e308",
        ])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("a load of 1e308 N needs a fiber strain of more than any finite value")
            && !err.contains("inf"),
        "{err}"
    );
}
