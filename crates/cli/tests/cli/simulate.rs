//! `smact simulate`: runs of the shipped example scenarios, overrides, output
//! formats, and bad input (non-zero exit, a message naming the field, no
//! output file written).

use crate::util::*;

use predicates::prelude::*;

#[test]
fn constant_force_example_reports_a_lag_and_a_time_series() {
    let ex = examples().join("constant-force-step.toml");
    let j = json(&[
        "simulate",
        ex.to_str().unwrap(),
        "--set",
        "time.duration_s=0.4",
        "--set",
        "time.step_s=1e-3",
        "--series",
    ]);
    let s = &j["summary"];
    // The 6 A step starts at 0.05 s; 0.5 A per fiber needs > 0.1 s to reach
    // the stress-shifted As from 25 C (closed form of Eq. 3.2).
    assert!(s["lag_s"].as_f64().unwrap() > 0.1, "{s}");
    assert!(s["peak_contraction_mm"].as_f64().unwrap() > 1.0);
    let rows = j["tables"]["time_series"].as_array().unwrap();
    assert_eq!(
        rows.len(),
        400 / 10 + 1,
        "every = 10 of 400 steps, plus t = 0"
    );
    for key in [
        "time_s",
        "supply_current_a",
        "temperature_c",
        "rm",
        "stress_mpa",
        "force_n",
        "stroke_mm",
        "contraction_mm",
    ] {
        assert!(rows[0].get(key).is_some(), "missing column {key}");
    }
}

#[test]
fn set_overrides_any_field() {
    let ex = examples().join("constant-force-step.toml");
    let lag = |amp: &str| {
        let j = json(&[
            "simulate",
            ex.to_str().unwrap(),
            "--summary-only",
            "--set",
            &format!("input.amplitude_a={amp}"),
            "--set",
            "time.step_s=1e-3",
        ]);
        j["summary"]["lag_s"].as_f64().unwrap()
    };
    // More current, shorter time to As.
    assert!(lag("8.0") < lag("6.0"));
}

#[test]
fn width_sweep_has_one_run_per_width_and_a_constant_lag() {
    let ex = examples().join("prototype-pulse-width.toml");
    let j = json(&[
        "simulate",
        ex.to_str().unwrap(),
        "--summary-only",
        "--set",
        "time.step_s=2e-4",
    ]);
    let runs = j["tables"]["runs"].as_array().unwrap();
    // 20 ms to 65 ms in 5 ms steps.
    assert_eq!(runs.len(), 10);
    // Same amplitude: every pulse longer than the lag starts the motion at
    // the same moment (the thesis's "constant time lag").
    let lags: Vec<f64> = runs.iter().map(|r| r["lag_s"].as_f64().unwrap()).collect();
    for l in &lags {
        assert!((l - lags[0]).abs() < 1e-9, "{lags:?}");
    }
    // Longer pulses contract further.
    let peaks: Vec<f64> = runs
        .iter()
        .map(|r| r["peak_contraction_mm"].as_f64().unwrap())
        .collect();
    assert!(peaks.windows(2).all(|w| w[1] >= w[0]), "{peaks:?}");
}

#[test]
fn csv_and_plot_files_are_written() {
    let dir = tempfile::tempdir().unwrap();
    let (csv, png) = (dir.path().join("out.csv"), dir.path().join("fig.png"));
    let ex = examples().join("table-input.toml");
    smact()
        .args([
            "simulate",
            ex.to_str().unwrap(),
            "--format",
            "csv",
            "--set",
            "time.step_s=1e-3",
        ])
        .args([
            "--out",
            csv.to_str().unwrap(),
            "--plot",
            png.to_str().unwrap(),
        ])
        .assert()
        .success();
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(
        text.lines()
            .any(|l| l.starts_with("time_s,supply_current_a,")),
        "{}",
        &text[..300.min(text.len())]
    );
    // The table's 8 A plateau (0.1-0.2 s) shows up in the current column.
    assert!(text.contains(",8,"), "plateau missing");
    assert_eq!(&std::fs::read(&png).unwrap()[..4], b"\x89PNG");
}

#[test]
fn prototype_pulse_summary_runs() {
    let j = json(&["simulate", "--prototype-pulse"]);
    assert_eq!(
        j["tables"]["pulse_amplitude_50ms"]
            .as_array()
            .unwrap()
            .len(),
        13
    );
    assert_eq!(j["summary"]["literal_reading_runs_that_move"], 0);
}

fn fails_naming(args: &[&str], field: &str) {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("never.json");
    smact()
        .args(args)
        .args(["--format", "json", "--out", out.to_str().unwrap()])
        .assert()
        .failure()
        .stderr(predicate::str::contains(field));
    assert!(
        !out.exists(),
        "an output file was written despite the error"
    );
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        0,
        "stray files left"
    );
}

#[test]
fn unknown_key_fails_naming_it() {
    let ex = examples().join("constant-force-step.toml");
    fails_naming(
        &["simulate", ex.to_str().unwrap(), "--set", "load.forse_n=2"],
        "load.forse_n",
    );
}

#[test]
fn negative_step_fails_naming_it() {
    let ex = examples().join("constant-force-step.toml");
    fails_naming(
        &[
            "simulate",
            ex.to_str().unwrap(),
            "--set",
            "time.step_s=-1e-4",
        ],
        "time.step_s",
    );
}

#[test]
fn a_load_beyond_the_actuator_fails_naming_it() {
    let ex = examples().join("constant-force-step.toml");
    fails_naming(
        &[
            "simulate",
            ex.to_str().unwrap(),
            "--set",
            "load.force_n=500",
        ],
        "load.force_n",
    );
}

#[test]
fn a_prestretch_beyond_the_fibers_fails_naming_it() {
    let ex = examples().join("prototype-pulse-amplitude.toml");
    fails_naming(
        &[
            "simulate",
            ex.to_str().unwrap(),
            "--set",
            "load.prestretch_mm=40",
        ],
        "load.prestretch_mm",
    );
}

#[test]
fn a_bad_sweep_value_fails_naming_the_field() {
    let ex = examples().join("prototype-pulse-width.toml");
    fails_naming(
        &[
            "simulate",
            ex.to_str().unwrap(),
            "--set",
            "sweep.from=-0.01",
        ],
        "input.width_s",
    );
}

#[test]
fn a_missing_table_file_fails_naming_it() {
    let ex = examples().join("table-input.toml");
    fails_naming(
        &[
            "simulate",
            ex.to_str().unwrap(),
            "--set",
            "input.file=\"nope.csv\"",
        ],
        "input.file",
    );
}

#[test]
fn a_bad_plot_extension_fails_before_running() {
    let ex = examples().join("constant-force-step.toml");
    smact()
        .args(["simulate", ex.to_str().unwrap(), "--plot", "x.pdf"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("--plot"));
}

#[test]
fn a_huge_time_series_is_refused_before_running() {
    // 2e5 s of 1e-4 s steps, every step a row: 2e9 rows, beyond the 1e9 a
    // streamed series may have (in every format: JSON streams too beyond
    // the 5e5 rows kept in memory).
    let ex = examples().join("constant-force-step.toml");
    fails_naming(
        &[
            "simulate",
            ex.to_str().unwrap(),
            "--set",
            "time.duration_s=200000",
            "--every",
            "1",
        ],
        "--every",
    );
}

#[test]
fn control_examples_report_the_closed_loop_figures() {
    let figures = |name: &str| {
        let ex = examples().join(name);
        let j = json(&[
            "simulate",
            ex.to_str().unwrap(),
            "--summary-only",
            "--set",
            "time.duration_s=2.0",
            "--set",
            "input.window_s=1.0",
        ]);
        j["summary"].clone()
    };
    let sw = figures("control-switching.toml");
    let pr = figures("control-predictive.toml");
    assert_eq!(sw["control_law"], "switching");
    assert_eq!(pr["control_law"], "predictive");
    let pid = figures("control-pid.toml");
    assert_eq!(pid["control_law"], "pid");
    for key in [
        "limit_cycle_pp_mm",
        "rms_error_mm",
        "steady_rms_error_mm",
        "overshoot_mm",
        "current_switches",
        "window_power_w",
        "energy_j",
    ] {
        assert!(
            sw.get(key).is_some() && pr.get(key).is_some() && pid.get(key).is_some(),
            "missing {key}"
        );
    }
    // The switching law switches 7.8 A off only after the contraction has
    // passed the 1.0 mm set point (at the next 5 ms sample); the predictive
    // law's exact model switches before (crates/sim/tests/control.rs).
    assert!(sw["overshoot_mm"].as_f64().unwrap() > 0.1, "{sw}");
    assert!(pr["overshoot_mm"].as_f64().unwrap() <= 1e-9, "{pr}");
}

#[test]
fn simulate_prints_the_summary_by_default_and_the_series_on_request() {
    // 6,500 rows of time series scrolled the summary away: the series is
    // printed with --series only, and goes to a file with --out.
    let ex = examples().join("constant-force-step.toml");
    let quick = ["--set", "time.duration_s=0.1", "--set", "time.step_s=1e-3"];
    let mut args = vec!["simulate", ex.to_str().unwrap()];
    args.extend(quick);
    let j = json(&args);
    assert!(j["tables"].get("time_series").is_none(), "{}", j["tables"]);
    assert!(j["summary"]["peak_temperature_c"].is_number());
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run.csv");
    let mut args = vec!["simulate", ex.to_str().unwrap()];
    args.extend(quick);
    args.extend(["--format", "csv", "--out", out.to_str().unwrap()]);
    smact().args(&args).assert().success();
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(text.contains("time_s,"), "{}", &text[..text.len().min(400)]);
}

#[test]
fn control_time_series_has_the_set_point() {
    let ex = examples().join("control-predictive.toml");
    let j = json(&[
        "simulate",
        ex.to_str().unwrap(),
        "--set",
        "time.duration_s=0.2",
        "--set",
        "input.window_s=0.1",
        "--every",
        "100",
        "--series",
    ]);
    let rows = j["tables"]["time_series"].as_array().unwrap();
    assert_eq!(
        rows.len(),
        2000 / 100 + 1,
        "every 100 of 2000 steps, plus t = 0"
    );
    assert!(rows.iter().all(|r| r["target_mm"].as_f64() == Some(1.0)));
}

#[test]
fn bad_controller_settings_fail_naming_the_field() {
    let ex = examples().join("control-switching.toml");
    let ex = ex.to_str().unwrap();
    for (set, named) in [
        ("input.band_mm=-0.1", "input.band_mm"),
        ("input.law=\"fuzzy\"", "input.law"),
        // A pid law with no gain (the switching example has none) names its
        // gain; a gain without the pid law is refused as such.
        ("input.law=\"pid\"", "input.kp_a_per_mm"),
        ("input.ki_a_per_mm_s=5.0", "law = \"pid\" only"),
        ("input.target_mm=3.0", "reach"),
    ] {
        fails_with(&["simulate", ex, "--set", set], named);
    }
    let pr = examples().join("control-predictive.toml");
    fails_with(
        &[
            "simulate",
            pr.to_str().unwrap(),
            "--set",
            "input.horizon_s=1e-5",
        ],
        "input.horizon_s",
    );
}

#[test]
fn material_flags_override_the_scenarios_actuators() {
    let ex = examples().join("constant-force-step.toml");
    let lag = |extra: &[&str]| {
        let mut args = vec![
            "simulate",
            ex.to_str().unwrap(),
            "--summary-only",
            "--set",
            "time.step_s=1e-3",
        ];
        args.extend_from_slice(extra);
        json(&args)["summary"]["lag_s"].as_f64()
    };
    let fitted = lag(&[]).unwrap(); // the preset's thesis-niti-fitted
    // thesis-niti's physical C = 4180 degC/(A^2 s) against the fitted 2120:
    // the early heating rate C I^2 (Eq. 3.2) about doubles, so the fibers
    // reach the stress-shifted As sooner.
    let physical = lag(&["--material", "thesis-niti"]).unwrap();
    assert!(physical < fitted, "{physical} vs {fitted}");
    // The same alloy from a file gives the same run.
    let dir = tempfile::tempdir().unwrap();
    let f = crate::actuator::material_file(dir.path(), "file-niti", |_| {});
    assert_eq!(lag(&["--material", f.to_str().unwrap()]), Some(physical));
    // Twice the diameter: C ~ 1/d^4 heats 16x slower per amp squared, and
    // 4x the section carries the load at a quarter of the stress: later, or
    // not at all within the run.
    let thick = lag(&["--diameter-mm", "0.2"]);
    assert!(thick.is_none_or(|t| t > fitted), "{thick:?}");
    // An antagonistic pair: both actuators take the material.
    let pair = examples().join("prototype-pair-mass.toml");
    let j = json(&[
        "simulate",
        pair.to_str().unwrap(),
        "--summary-only",
        "--material",
        "thesis-niti",
    ]);
    assert_eq!(j["summary"]["actuators"], 2);
    assert_eq!(j["summary"]["material"], "thesis-niti");
    fails_naming(
        &[
            "simulate",
            ex.to_str().unwrap(),
            "--material",
            "unobtainium",
        ],
        "--material unobtainium",
    );
    fails_naming(
        &["simulate", ex.to_str().unwrap(), "--diameter-mm", "0"],
        "--diameter-mm",
    );
    smact()
        .args(["simulate", "--prototype-pulse", "--material", "thesis-niti"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("--material"));
}

#[test]
fn monte_carlo_reports_distributions_bands_and_bad_tables_by_key() {
    let ex = examples().join("prototype-monte-carlo.toml");
    let p = ex.to_str().unwrap();
    // 8 runs of 0.4 s at 1 ms steps: small, but every figure is defined.
    let args = [
        "simulate",
        p,
        "--monte-carlo",
        "8",
        "--set",
        "time.step_s=1e-3",
        "--set",
        "time.duration_s=0.4",
        "--series",
    ];
    let j = json(&args);
    assert_eq!(j["summary"]["runs"], 8);
    assert_eq!(j["summary"]["runs_failed"], 0);
    let rows = j["tables"]["monte_carlo_summary"].as_array().unwrap();
    let lag = rows.iter().find(|r| r["figure"] == "lag_s").unwrap();
    assert_eq!(lag["defined_runs"], 8);
    // Percentiles are ordered.
    let q = |k: &str| lag[k].as_f64().unwrap();
    assert!(
        q("min") <= q("p5") && q("p5") <= q("p50") && q("p50") <= q("p95") && q("p95") <= q("max")
    );
    assert_eq!(j["tables"]["monte_carlo_runs"].as_array().unwrap().len(), 8);
    let bands = j["tables"]["monte_carlo_bands"].as_array().unwrap();
    assert_eq!(bands.len(), 201);
    // Same seed, same answer.
    assert_eq!(json(&args)["tables"], j["tables"]);
    // A negative spread fails naming its key path, with a failure exit code.
    fails_naming(
        &[
            "simulate",
            p,
            "--set",
            "monte_carlo.vary=[{key = \"load.force_n\", dist = \"normal\", sd = -1.0}]",
        ],
        "monte_carlo.vary[0].sd",
    );
}

#[test]
fn a_csv_series_is_streamed_to_its_file_as_printed() {
    // `--out run.csv` renders the rows straight into the temporary file; the
    // file is the report `--series` prints, and nothing else is left beside it.
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("run.csv");
    let ex = examples().join("prototype-pulse-amplitude.toml");
    let args = [
        "simulate",
        ex.to_str().unwrap(),
        "--set",
        "time.duration_s=0.05",
        "--format",
        "csv",
        "--quiet",
    ];
    smact()
        .args(args)
        .args(["--out", out.to_str().unwrap()])
        .assert()
        .success();
    let printed = smact().args(args).arg("--series").output().unwrap();
    assert!(printed.status.success());
    let written = std::fs::read(&out).unwrap();
    assert!(written == printed.stdout, "file and print differ");
    let text = String::from_utf8(written).unwrap();
    assert!(text.contains("# table: time_series\namplitude_a,time_s,"));
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        1,
        "stray files"
    );
    // Piped into a reader that stops early: no error.
    let head = std::process::Command::new("sh")
        .arg("-c")
        .arg(format!(
            "{} {} --series | head -c 100 > /dev/null",
            env!("CARGO_BIN_EXE_smact"),
            args.join(" ")
        ))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&head.stderr);
    assert!(!err.contains("panicked") && !err.contains("error"), "{err}");
}

/// A CSV run refused at t = 0 (the load cannot be held) fails before any
/// output is opened: no file, the field named. (A failure in the middle of
/// writing is the unit test `a_report_that_fails_midway_leaves_no_file_and_keeps_the_old_one`
/// in crates/cli/src/write.rs.)
#[test]
fn a_csv_run_refused_at_the_start_leaves_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("never.csv");
    let ex = examples().join("constant-force-step.toml");
    smact()
        .args([
            "simulate",
            ex.to_str().unwrap(),
            "--set",
            "load.force_n=500",
        ])
        .args(["--format", "csv", "--out", out.to_str().unwrap()])
        .assert()
        .failure()
        .stderr(predicate::str::contains("load.force_n"));
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        0,
        "a file was left"
    );
}

#[test]
fn check_step_reruns_at_half_the_step_and_warns_where_a_figure_moves() {
    let ex = examples().join("constant-force-step.toml");
    let p = ex.to_str().unwrap();
    let row = |v: &serde_json::Value, fig: &str| -> serde_json::Value {
        v["tables"]["step_check"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["figure"] == fig)
            .unwrap()
            .clone()
    };
    // The half-step column is the run at half the step, as `--set` gives it
    // (the same computation: equal to the bit, JSON numbers round-trip).
    let v = json(&["simulate", p, "--summary-only", "--check-step"]);
    let half = json(&["simulate", p, "--summary-only", "--set", "time.step_s=5e-5"]);
    for fig in ["lag_s", "rise_time_s", "peak_contraction_mm", "energy_j"] {
        let r = row(&v, fig);
        assert_eq!(r["value"], v["summary"][fig], "{fig}");
        assert_eq!(r["value_at_half_step"], half["summary"][fig], "{fig}");
    }
    // The error estimate of first-order convergence, 2 |x(h) - x(h/2)|, where
    // it is above the report's noise rule (a long table mixes units in its
    // columns; what is within 1e-9 of a column's largest entry prints as 0).
    for fig in ["lag_s", "rise_time_s"] {
        let r = row(&v, fig);
        let (a, b) = (
            r["value"].as_f64().unwrap(),
            r["value_at_half_step"].as_f64().unwrap(),
        );
        assert_eq!(
            r["estimated_error"].as_f64().unwrap(),
            2.0 * (a - b).abs(),
            "{fig}"
        );
        assert!(a != b, "{fig}: the check compares two different runs");
    }
    // At the example's 1e-4 s the figures move by far less than 1 %
    // (docs/MODEL-sim.md: 0.05 % of the stroke on the prototype pulse).
    assert!(
        !warning_codes(&v).contains(&"step-dependent".to_string()),
        "{}",
        v["warnings"]
    );
    // At 5 ms the 22 ms rise spans four steps: it moves by more than 1 %.
    let v = json(&[
        "simulate",
        p,
        "--summary-only",
        "--check-step",
        "--set",
        "time.step_s=5e-3",
    ]);
    let w = warnings_of(&v, "step-dependent");
    assert_eq!(w.len(), 1, "{}", v["warnings"]);
    assert!(w[0].contains("rise_time_s"), "{}", w[0]);
    assert!(row(&v, "rise_time_s")["relative_error"].as_f64().unwrap() > 0.01);
    // A controlled run compares its closed-loop figures too, each the
    // half-step run's own. The PI example's converge (a loop settling on
    // its fixed point, no limit cycle): no warning.
    let pid = examples().join("control-pid.toml");
    let short = [
        "--set",
        "time.duration_s=2.0",
        "--set",
        "input.window_s=1.0",
    ];
    let mut args = vec!["simulate", pid.to_str().unwrap(), "--check-step"];
    args.extend(short);
    let v = json(&args);
    let mut args = vec![
        "simulate",
        pid.to_str().unwrap(),
        "--set",
        "time.step_s=5e-5",
    ];
    args.extend(short);
    let half = json(&args);
    for fig in [
        "limit_cycle_pp_mm",
        "control_settling_time_s",
        "window_power_w",
    ] {
        let r = row(&v, fig);
        assert_eq!(r["value"], v["summary"][fig], "{fig}");
        assert_eq!(r["value_at_half_step"], half["summary"][fig], "{fig}");
    }
    assert!(
        !warning_codes(&v).contains(&"step-dependent".to_string()),
        "{}",
        v["warnings"]
    );
    // A Monte Carlo analysis refuses it, saying what to do instead.
    let mc = examples().join("prototype-monte-carlo.toml");
    fails_with(
        &["simulate", mc.to_str().unwrap(), "--check-step"],
        "--check-step",
    );
}

/// The example's `amplitude_a = 6.0` written as `file_value` in a scenario
/// file (exit 1: an invalid file) and given as `input.amplitude_a=<set>` by
/// `--set` (exit 2: a bad option); both outputs.
fn amplitude_in_file_and_by_set(
    file_value: &str,
    set: &str,
) -> (std::process::Output, std::process::Output) {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.toml");
    let text = std::fs::read_to_string(examples().join("constant-force-step.toml")).unwrap();
    let written = format!("amplitude_a = {file_value}");
    let text = text.replace("amplitude_a = 6.0", &written);
    assert!(text.contains(&written), "the example's current moved");
    std::fs::write(&bad, text).unwrap();
    let file = smact().arg("simulate").arg(&bad).output().unwrap();
    let flag = smact()
        .arg("simulate")
        .arg(examples().join("constant-force-step.toml"))
        .args(["--set", &format!("input.amplitude_a={set}")])
        .output()
        .unwrap();
    let err = |o: &std::process::Output| String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(file.status.code(), Some(1), "{}", err(&file));
    assert_eq!(flag.status.code(), Some(2), "{}", err(&flag));
    (file, flag)
}

/// Regression (the bad-input audit of 2026-12-25): an out-of-range value in a
/// scenario file exited 2 (usage) while a type error in the same file, and a
/// range error in a material or actuator file, exit 1 (an invalid file,
/// ARCHITECTURE.md "Exit codes"). The same value given by `--set` is a bad
/// option: 2. Both messages name the key and the value.
#[test]
fn regression_a_bad_value_in_the_file_exits_1_and_by_set_exits_2() {
    let (file, flag) = amplitude_in_file_and_by_set("-6.0", "-6");
    for out in [&file, &flag] {
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains("input.amplitude_a = -6 is invalid"), "{err}");
    }
}

#[test]
fn regression_a_monte_carlo_by_set_exits_2_and_refuses_a_value_its_draws_replace() {
    // examples/prototype-monte-carlo.toml draws actuator.ambient_c from a
    // uniform of its own (15 to 35 C) and load.force_n around the file's
    // 3 N (sd_rel 0.02). Before: `--set monte_carlo.runs=0` exited 1 like an
    // invalid file, as did a --set step that made the runs too many steps
    // (refused by monte_carlo.runs alone); `--set actuator.ambient_c=1e9`
    // (or any value) ran 200 runs that never used it; an invalid nominal
    // value was reported only as a failure of every run.
    let mc = examples().join("prototype-monte-carlo.toml");
    let run = |set: &str| {
        smact()
            .arg("simulate")
            .arg(&mc)
            .args(["--quiet", "--set", set])
            .output()
            .unwrap()
    };
    for (set, says) in [
        ("monte_carlo.runs=0", "monte_carlo.runs = 0 is invalid"),
        ("actuator.ambient_c=30", "--set actuator.ambient_c=30: "),
        ("actuator.ambient_c=1e9", "monte_carlo.vary[2]"),
        ("load.force_n=-4", "load.force_n = -4 is invalid"),
        // 200 runs of 1 s / 1e-9 s = 1e9 steps: 2e11 model steps in all.
        (
            "time.step_s=1e-9",
            "monte_carlo.runs / time.duration_s / time.step_s = 2e11 is invalid",
        ),
    ] {
        let out = run(set);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{set}: {err}");
        assert!(err.contains(says) && out.stdout.is_empty(), "{set}: {err}");
    }
    // The flag's range is the library's (MAX_MC_RUNS), not u64's.
    let out = smact()
        .arg("simulate")
        .arg(&mc)
        .args(["--quiet", "--monte-carlo", "0"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.code() == Some(2) && err.contains("1..=100000"),
        "{err}"
    );
    // A value its distribution is centred on moves it: 4 N +-2 % runs.
    let out = run("load.force_n=4");
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn regression_a_wrong_type_by_set_exits_2_as_in_a_file_1() {
    // `--set input.amplitude_a=` (an empty string where a number goes) was
    // a parse error of the scenario and exited 1, like an invalid file,
    // though its message said "(set by --set ...)". The same value in the
    // file still exits 1.
    let (_, flag) = amplitude_in_file_and_by_set("\"\"", "");
    let err = String::from_utf8_lossy(&flag.stderr);
    assert!(
        err.contains("at `input.amplitude_a`") && err.contains("(set by --set input.amplitude_a=)"),
        "{err}"
    );
}
