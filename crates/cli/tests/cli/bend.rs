//! End-to-end tests of `smact bend`: outputs parse, carry their units, agree
//! with closed forms, and bad input fails cleanly without writing files.

use crate::util::*;

use predicates::prelude::*;
use serde_json::Value;

fn bend_json(args: &[&str]) -> Value {
    let out = smact()
        .arg("bend")
        .args(args)
        .args(["--format", "json"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    serde_json::from_slice(&out).unwrap()
}

#[test]
fn pose_tables_follow_eq_5_4_and_the_strain_signs() {
    let v = bend_json(&[
        "--preset",
        "one-pair",
        "--axis-deg",
        "90",
        "--angle-deg",
        "30",
    ]);
    let disks = v["tables"]["disks"].as_array().unwrap();
    assert_eq!(disks.len(), 11);
    // Disk 1: 3 deg per segment (30 over 10), d = 3 mm: Eq. 5.4-5.5 toward +X.
    let t = 3f64.to_radians();
    let d1 = &disks[1];
    // Tolerance: the table prints 6 significant digits.
    assert!((d1["x_mm"].as_f64().unwrap() - 3.0 * (1.0 - t.cos()) / t).abs() < 1e-6);
    assert!((d1["y_mm"].as_f64().unwrap() - 3.0 * t.sin() / t).abs() < 1e-5);
    // Constant curvature: tip at (R(1 - cos T), R sin T), R = L/T = 30 mm / (pi/6).
    let (big_t, r) = (30f64.to_radians(), 30.0 / 30f64.to_radians());
    assert!((v["summary"]["tip_x_mm"].as_f64().unwrap() - r * (1.0 - big_t.cos())).abs() < 1e-4);
    assert!((v["summary"]["tip_y_mm"].as_f64().unwrap() - r * big_t.sin()).abs() < 1e-4);
    let fibers = v["tables"]["fibers"].as_array().unwrap();
    let by_name = |n: &str| fibers.iter().find(|f| f["fiber"] == n).unwrap();
    assert_eq!(by_name("A1")["action"], "contracts");
    assert_eq!(by_name("B1")["action"], "stretched");
    assert_eq!(by_name("A1")["partner"], "B1");
    assert!(by_name("A1")["strain"].as_f64().unwrap() < 0.0);
    assert_eq!(v["tables"]["segments"].as_array().unwrap().len(), 20);
}

#[test]
fn per_segment_and_total_agree_for_equal_disks() {
    let a = bend_json(&[
        "--preset",
        "two-pair",
        "--axis-deg",
        "30",
        "--angle-deg",
        "20",
    ]);
    let b = bend_json(&[
        "--preset",
        "two-pair",
        "--axis-deg",
        "30",
        "--angle-deg",
        "2",
        "--angle-kind",
        "per-segment",
    ]);
    assert_eq!(a["tables"]["fibers"], b["tables"]["fibers"]);
    assert_eq!(b["summary"]["total_angle_deg"].as_f64().unwrap(), 20.0);
}

#[test]
fn sweep_starts_straight_and_reach_is_symmetric() {
    let v = bend_json(&[
        "--preset",
        "three-pair",
        "--sweep",
        "angle",
        "--angle-deg",
        "20",
        "--sweep-steps",
        "5",
    ]);
    let rows = v["tables"]["sweep"].as_array().unwrap();
    // Tidy long form: a row per sweep point and fiber (three pairs: 6 fibers).
    assert_eq!(rows.len(), 5 * 6);
    let a1: Vec<f64> = rows
        .iter()
        .filter(|r| r["fiber"] == "A1")
        .map(|r| r["strain"].as_f64().unwrap())
        .collect();
    assert_eq!(a1.len(), 5);
    assert_eq!(a1[0], 0.0);
    assert_eq!(rows[rows.len() - 1]["theta_deg"].as_f64().unwrap(), 20.0);
    // Bending toward A1 (psi = 90): A1 shortens more and more.
    assert!(a1.windows(2).all(|w| w[1] < w[0]));

    let v = bend_json(&["--preset", "one-pair", "--reach", "--directions", "4"]);
    let rows = v["tables"]["reach"].as_array().unwrap();
    // psi = 90 and 270 bend toward A1 and B1: mirror images, equal reach.
    let at = |k: usize| rows[k]["max_total_angle_deg"].as_f64().unwrap();
    assert!((at(1) - at(3)).abs() < 1e-6);
    assert!(at(1) > 0.0 && at(1) < 180.0);
    // psi = 0: bending across the pair's plane, both fibers near the neutral axis.
    assert_eq!(rows[0]["limited_by"], "cap");
}

#[test]
fn config_file_and_print_config_round_trip() {
    let dir = tempfile::tempdir().unwrap();
    let out = smact()
        .args(["bend", "--preset", "two-pair", "--print-config"])
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    let path = dir.path().join("two.toml");
    std::fs::write(&path, &out).unwrap();
    let from_file = bend_json(&[path.to_str().unwrap(), "--angle-deg", "15"]);
    let from_preset = bend_json(&["--preset", "two-pair", "--angle-deg", "15"]);
    assert_eq!(from_file["tables"], from_preset["tables"]);
}

#[test]
fn outputs_are_written_and_well_formed() {
    let dir = tempfile::tempdir().unwrap();
    let p = |n: &str| dir.path().join(n).to_str().unwrap().to_string();
    smact()
        .args([
            "bend",
            "--preset",
            "three-pair",
            "--angle-deg",
            "25",
            "--axis-deg",
            "45",
        ])
        .args([
            "--view",
            &p("v.html"),
            "--gltf",
            &p("a.gltf"),
            "--plot",
            &p("pic.svg"),
            "--out",
            &p("r.csv"),
        ])
        .args(["--format", "csv", "--frames", "3"])
        .assert()
        .success();
    let html = std::fs::read_to_string(p("v.html")).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>") && html.contains("SMACT_SCENE"));
    let gltf: Value = serde_json::from_str(&std::fs::read_to_string(p("a.gltf")).unwrap()).unwrap();
    assert_eq!(gltf["asset"]["version"], "2.0");
    assert!(
        std::fs::read_to_string(p("pic.svg"))
            .unwrap()
            .contains("<svg")
    );
    assert!(
        std::fs::read_to_string(p("r.csv"))
            .unwrap()
            .contains("strain")
    );
    // A sweep's --plot is a chart of strain against the swept angle.
    smact()
        .args([
            "bend",
            "--preset",
            "one-pair",
            "--sweep",
            "axis",
            "--angle-deg",
            "10",
            "--plot",
            &p("s.png"),
        ])
        .assert()
        .success();
    assert!(std::fs::read(p("s.png")).unwrap().starts_with(b"\x89PNG"));
}

#[test]
fn bad_input_fails_cleanly_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let view = dir.path().join("v.html");
    let view = view.to_str().unwrap();
    for (args, message) in [
        (
            vec!["--preset", "four-pair", "--angle-deg", "5"],
            "one-pair, two-pair, three-pair",
        ),
        (vec!["--preset", "one-pair"], "--angle-deg is required"),
        (
            vec!["--preset", "one-pair", "--angle-deg", "nan"],
            "--angle-deg = NaN is invalid",
        ),
        (
            vec!["--preset", "one-pair", "--angle-deg", "5000"],
            "exceeds the limit of 180 deg per segment",
        ),
        (
            vec![
                "--preset",
                "one-pair",
                "--angle-deg",
                "5",
                "--gltf",
                "/no/such/dir/a.gltf",
            ],
            "does not exist",
        ),
        (
            vec![
                "--preset",
                "one-pair",
                "--angle-deg",
                "5",
                "--plot",
                "x.jpg",
            ],
            ".svg or .png",
        ),
        (
            vec![
                "--preset",
                "one-pair",
                "--reach",
                "--angle-deg",
                "5",
                "--max-contraction",
                "-0.1",
            ],
            "--max-contraction = -0.1 is invalid",
        ),
        (
            vec![
                "--preset",
                "one-pair",
                "--sweep",
                "axis",
                "--angle-deg",
                "5",
                "--sweep-steps",
                "1",
            ],
            "--sweep-steps = 1 is invalid",
        ),
    ] {
        smact()
            .arg("bend")
            .args(&args)
            .args(["--view", view])
            .assert()
            .failure()
            .stderr(predicate::str::contains(message));
        assert!(
            !std::path::Path::new(view).exists(),
            "{args:?} wrote the view"
        );
    }
    // A config whose field is out of range names it.
    let cfg = dir.path().join("bad.toml");
    let text = String::from_utf8(
        smact()
            .args(["bend", "--preset", "one-pair", "--print-config"])
            .assert()
            .success()
            .get_output()
            .stdout
            .clone(),
    )
    .unwrap()
    .replace("spacing_mm = 3.0", "spacing_mm = -2.0");
    std::fs::write(&cfg, text).unwrap();
    smact()
        .args(["bend", cfg.to_str().unwrap(), "--angle-deg", "5"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("disks.spacing_mm = -2 is invalid"));
}

#[test]
fn reach_rows_limited_by_the_cap_have_no_nan() {
    // one-pair reaches the 180 deg cap in some directions: no fiber limits it, so
    // there is no strain at a limit (was NaN in the table and CSV).
    let v = bend_json(&["--preset", "one-pair", "--reach"]);
    let rows = v["tables"]["reach"].as_array().unwrap();
    let capped: Vec<&Value> = rows.iter().filter(|r| r["limited_by"] == "cap").collect();
    assert!(!capped.is_empty(), "expected capped directions: {rows:?}");
    for r in capped {
        assert_eq!(r["strain_at_limit"], "-", "{r}");
    }
    for format in ["table", "csv"] {
        let out = smact()
            .args([
                "bend", "--preset", "one-pair", "--reach", "--format", format,
            ])
            .output()
            .unwrap();
        assert!(out.status.success());
        assert!(
            !String::from_utf8_lossy(&out.stdout).contains("NaN"),
            "{format}"
        );
    }
}

#[test]
fn frames_beyond_the_limit_are_refused() {
    // 100 million frames ran out of time and memory before the fix.
    fails_with(
        &[
            "bend",
            "--preset",
            "two-pair",
            "--angle-deg",
            "10",
            "--view",
            "v.html",
            "--frames",
            "100000000",
        ],
        "--frames = 100000000 is invalid: must be between 1 and 1000",
    );
}

#[test]
fn reach_cap_beyond_180_deg_per_segment_names_the_flag() {
    // two-pair has 10 segments: a total cap of at most 10 * 180 = 1800 deg.
    fails_with(
        &[
            "bend",
            "--preset",
            "two-pair",
            "--reach",
            "--reach-cap-deg",
            "1e9",
        ],
        "--reach-cap-deg = 1e9 is invalid: must be at most 1800 deg",
    );
}

#[test]
fn regression_print_config_as_json_is_the_same_configuration() {
    // `bend --print-config --format json` printed TOML.
    let toml_text = String::from_utf8(
        smact()
            .args(["bend", "--preset", "two-pair", "--print-config"])
            .output()
            .unwrap()
            .stdout,
    )
    .unwrap();
    let json_text = String::from_utf8(
        smact()
            .args([
                "bend",
                "--preset",
                "two-pair",
                "--print-config",
                "--format",
                "json",
            ])
            .output()
            .unwrap()
            .stdout,
    )
    .unwrap();
    let from_toml: toml::Value = toml::from_str(&toml_text).unwrap();
    let from_json: serde_json::Value = serde_json::from_str(&json_text).unwrap();
    assert_eq!(serde_json::to_value(&from_toml).unwrap(), from_json);
}
