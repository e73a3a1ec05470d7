//! CLI tests of `smact actuator`, `smact design` and `smact compare`: the
//! outputs parse and carry their keys; bad input exits non-zero with a
//! message naming the field; no half-written output on failure.

use crate::util::*;

#[test]
fn info_of_the_prototype_has_its_geometry() {
    let j = json(&["actuator", "info", "--preset", "thesis-prototype"]);
    let s = &j["summary"];
    // Hand values (see crates/actuator/tests/geometry.rs): d0 = 2, l0 = 14, gain 7, 12 fibers.
    assert_eq!(s["disks"], 8);
    assert_eq!(s["fibers"], 12);
    assert!((s["displacement_gain"].as_f64().unwrap() - 7.0).abs() < 1e-9);
    assert!((s["segment_length_mm"].as_f64().unwrap() - 14.0).abs() < 1e-9);
    for key in [
        "wire_length_mm",
        "resistance_ohm",
        "mass_g",
        "rated_current_a",
        "current_per_fiber_a",
    ] {
        assert!(s[key].is_number(), "{key}");
    }
    assert!(j["tables"]["geometry_vs_stroke"].as_array().unwrap().len() > 2);
}

#[test]
fn every_example_actuator_file_loads() {
    for entry in std::fs::read_dir(examples_dir()).unwrap() {
        let p = entry.unwrap().path();
        if p.extension().is_some_and(|e| e == "toml") {
            let j = json(&["actuator", "info", p.to_str().unwrap()]);
            assert!(
                j["summary"]["mass_g"].as_f64().unwrap() > 0.0,
                "{}",
                p.display()
            );
        }
    }
}

#[test]
fn force_stroke_csv_and_stroke_at_force_round_trip() {
    let j = json(&[
        "actuator",
        "force-stroke",
        "--preset",
        "thesis-prototype",
        "--rm",
        "0",
        "--max-stroke-mm",
        "2.5",
        "--points",
        "2",
    ]);
    let rows = j["tables"]["force_stroke"].as_array().unwrap();
    let last = rows.last().unwrap();
    // Austenite at 2.5 mm, Eq. 4.8 with the exact strain written out (as in
    // crates/actuator/tests/force_stroke.rs): d = 16.5/7, l = sqrt(d^2 + 192),
    // eps = l/14 - 1, F = 12 (d/l) 60000 eps pi 0.05^2 = 3.757 N.
    let d: f64 = 16.5 / 7.0;
    let l = (d * d + 192.0).sqrt();
    let expected = 12.0 * (d / l) * 60000.0 * (l / 14.0 - 1.0) * std::f64::consts::PI * 0.05 * 0.05;
    assert!((last["force_n"].as_f64().unwrap() - expected).abs() < 1e-6);
    let j = json(&[
        "actuator",
        "force-stroke",
        "--rm",
        "0",
        "--force-n",
        &format!("{expected}"),
    ]);
    let x = j["tables"]["stroke_at_force"][0]["stroke_mm"]
        .as_f64()
        .unwrap();
    assert!((x - 2.5).abs() < 1e-6, "{x}");
    let out = smact()
        .args([
            "actuator",
            "force-stroke",
            "--format",
            "csv",
            "--points",
            "3",
        ])
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.lines()
            .any(|l| l.starts_with("drive,stroke_mm,force_n")),
        "{text}"
    );
}

#[test]
fn bad_actuator_input_names_the_field() {
    fails_with(&["actuator", "info", "--preset", "nope"], "nope");
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("one-disk.toml");
    let text = std::fs::read_to_string(examples_dir().join("thesis-prototype.toml"))
        .unwrap()
        .replace("disks = 8", "disks = 1");
    std::fs::write(&bad, text).unwrap();
    fails_with(&["actuator", "info", bad.to_str().unwrap()], "disks");
    fails_with(
        &["actuator", "info", "/no/such/file.toml"],
        "/no/such/file.toml",
    );
    fails_with(&["actuator", "force-stroke", "--rm", "1.5"], "--rm");
    fails_with(
        &["actuator", "force-stroke", "--max-stroke-mm", "-1"],
        "--max-stroke-mm",
    );
    // A failed command with --out leaves no file behind.
    let out = dir.path().join("report.json");
    fails_with(
        &[
            "actuator",
            "force-stroke",
            "--rm",
            "2",
            "--format",
            "json",
            "--out",
            out.to_str().unwrap(),
        ],
        "--rm",
    );
    assert!(!out.exists());
    fails_with(&["actuator", "info", "--plot", "x.gif"], "--plot");
}

#[test]
fn design_solves_and_fails_clearly() {
    let j = json(&[
        "design",
        "--preset",
        "thesis-prototype",
        "--force-n",
        "40",
        "--stroke-mm",
        "2.5",
        "--solve",
        "la",
    ]);
    assert_eq!(j["summary"]["solutions"], 2);
    fails_with(
        &[
            "design",
            "--force-n",
            "100",
            "--stroke-mm",
            "2.5",
            "--solve",
            "la",
        ],
        "most force reachable",
    );
    fails_with(
        &[
            "design",
            "--force-n",
            "1",
            "--stroke-mm",
            "2.5",
            "--solve",
            "bogus",
        ],
        "bogus",
    );
    fails_with(
        &["design", "--stroke-mm", "2.5", "--solve", "nn"],
        "--force-n",
    );
    fails_with(
        &[
            "design",
            "--force-n",
            "-3",
            "--stroke-mm",
            "2.5",
            "--solve",
            "nn",
        ],
        "--force-n",
    );
    let j = json(&[
        "design",
        "--stroke-mm",
        "2.5",
        "--sweep",
        "ns",
        "--from",
        "2",
        "--to",
        "12",
    ]);
    assert_eq!(j["tables"]["sweep"].as_array().unwrap().len(), 11);
}

#[test]
fn design_plot_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("sweep.svg");
    let out = smact()
        .args([
            "design",
            "--stroke-mm",
            "2.5",
            "--sweep",
            "la",
            "--from",
            "2",
            "--to",
            "60",
            "--points",
            "20",
        ])
        .args(["--plot", svg.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
}

#[test]
fn compare_reports_both_studies_with_thesis_numbers() {
    let j = json(&["compare"]);
    let t = &j["tables"];
    assert_eq!(t["microgripper_designs"].as_array().unwrap().len(), 2);
    assert_eq!(t["muscle_designs"].as_array().unwrap().len(), 2);
    assert!(
        t["muscle_thesis"]
            .as_array()
            .unwrap()
            .iter()
            .any(|r| r["thesis"] == "38 N")
    );
    fails_with(&["compare", "--mckibben-theta0-deg", "70"], "theta0");
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("s.csv");
    std::fs::write(&csv, "stroke_mm,force_n\n0,1\n0.2,x\n").unwrap();
    fails_with(
        &[
            "compare",
            "microgripper",
            "--solenoid",
            csv.to_str().unwrap(),
        ],
        "row 2",
    );
}

#[test]
fn info_takes_negative_numbers_to_the_validator() {
    // Without allow_negative_numbers clap said "unexpected argument '-1'".
    fails_with(
        &["actuator", "info", "--stroke-mm", "-1"],
        "--stroke-mm = -1 is invalid: must be zero or a positive number",
    );
}

#[test]
fn strokes_beyond_20_percent_fiber_strain_are_refused() {
    // Prototype (D = 16 mm, beta = 120 deg, 8 disks, La = 14 mm): a contracted fiber
    // segment is 14 mm, the chord 16 sin(60 deg) = 8 sqrt(3) (chord^2 = 192), gaps = 7.
    // At 20 % strain l = 16.8 mm, spacing = sqrt(16.8^2 - 192) = sqrt(90.24) = 9.49947 mm,
    // stroke = 7 * 9.49947 - 14 = 52.496 mm.
    smact()
        .args(["actuator", "info", "--stroke-mm", "52.4"])
        .assert()
        .success();
    fails_with(
        &["actuator", "info", "--stroke-mm", "52.6"],
        "--stroke-mm = 52.6 is invalid: must be at most 52.4963 mm",
    );
    fails_with(
        &["actuator", "force-stroke", "--max-stroke-mm", "1e6"],
        "stretches the fibers by 20 %",
    );
    fails_with(
        &["actuator", "recover", "--prestretch-mm", "1e6"],
        "--prestretch-mm = 1000000 is invalid: must be at most",
    );
}

#[test]
fn drive_temperatures_currents_and_margins_are_bounded() {
    fails_with(
        &["actuator", "force-stroke", "--temperature-c", "1e9"],
        "--temperature-c = 1e9 is invalid: must be between -273.15 and 2000 degC",
    );
    fails_with(
        &["actuator", "force-stroke", "--cooling-temperature-c=-300"],
        "--cooling-temperature-c = -300 is invalid: must be between -273.15 and 2000 degC",
    );
    fails_with(
        &["actuator", "force-stroke", "--rm", "1.5"],
        "--rm = 1.5 is invalid: must be between 0 and 1 (0 = Austenite, 1 = Martensite)",
    );
    fails_with(
        &["actuator", "force-stroke", "--current-a", "1e300"],
        "must be a current between 0 and 1000 A",
    );
    fails_with(
        &["actuator", "info", "--rated-margin-c", "1e9"],
        "--rated-margin-c = 1e9 is invalid: must be between 0 and 500",
    );
}

/// A material TOML file in `dir`: thesis NiTi (named `name`) with `edit`
/// applied. Shared by the `--material` tests of the other commands.
pub(crate) fn material_file(
    dir: &std::path::Path,
    name: &str,
    edit: impl FnOnce(&mut smact::fiber::Material),
) -> std::path::PathBuf {
    let mut m = smact::fiber::Material::thesis_niti();
    m.name = name.to_string();
    edit(&mut m);
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, m.to_toml_string()).unwrap();
    path
}

/// Thesis NiTi with twice the Austenite modulus (120000 MPa).
pub(crate) fn stiff_austenite(dir: &std::path::Path) -> std::path::PathBuf {
    material_file(dir, "stiff-austenite", |m| m.ep_mpa *= 2.0)
}

#[test]
fn material_and_diameter_flags_replace_the_actuators_fiber() {
    let info = |extra: &[&str]| {
        let mut args = vec!["actuator", "info"];
        args.extend_from_slice(extra);
        json(&args)["summary"].clone()
    };
    let num = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap_or_else(|| panic!("{k}: {v}"));
    let base = info(&[]);
    assert_eq!(base["material"], "thesis-niti-fitted", "the preset's own");
    assert_eq!(num(&base, "resistance_ohm_per_m"), 118.0);
    // The same alloy drawn to twice the diameter: 4x the cross-section at
    // the same resistivity, so a quarter of the resistance per metre, and
    // (same fiber length, same wiring) a quarter of the terminal resistance.
    let thick = info(&["--diameter-mm", "0.2"]);
    assert_eq!(num(&thick, "fiber_diameter_mm"), 0.2);
    assert!((num(&thick, "resistance_ohm_per_m") - 118.0 / 4.0).abs() < 1e-9);
    assert!(
        (num(&thick, "resistance_ohm") - num(&base, "resistance_ohm") / 4.0).abs()
            < 1e-9 * num(&base, "resistance_ohm")
    );
    // A preset by name: the thesis's physical thermal constants (C = 4180,
    // a = 0.657) instead of the fitted ones (2120, 2.0) change the current
    // that holds Af + margin, not the resistance.
    let plain = info(&["--material", "thesis-niti"]);
    assert_eq!(plain["material"], "thesis-niti");
    assert_eq!(num(&plain, "resistance_ohm_per_m"), 118.0);
    assert!((num(&plain, "rated_current_a") - num(&base, "rated_current_a")).abs() > 1e-3);
    // A file, on another actuator.
    let dir = tempfile::tempdir().unwrap();
    let f = material_file(dir.path(), "custom", |m| {
        m.resistance_ohm_per_m = Some(200.0)
    });
    let custom = info(&[
        "--preset",
        "muscle-100um",
        "--material",
        f.to_str().unwrap(),
    ]);
    assert_eq!(custom["material"], "custom");
    assert_eq!(num(&custom, "resistance_ohm_per_m"), 200.0);
    // force-stroke: the Austenite force (Rm = 0, sigma = Ep eps) is linear
    // in Ep, so twice the modulus pulls exactly twice as hard.
    let force = |extra: &[&str]| {
        let mut args = vec![
            "actuator",
            "force-stroke",
            "--rm",
            "0",
            "--max-stroke-mm",
            "2.5",
            "--points",
            "2",
        ];
        args.extend_from_slice(extra);
        let j = json(&args);
        j["tables"]["force_stroke"]
            .as_array()
            .unwrap()
            .last()
            .unwrap()["force_n"]
            .as_f64()
            .unwrap()
    };
    let stiff = stiff_austenite(dir.path());
    let (f0, f1) = (force(&[]), force(&["--material", stiff.to_str().unwrap()]));
    assert!((f1 - 2.0 * f0).abs() < 1e-9 * f0, "{f1} vs 2 x {f0}");
}

#[test]
fn bad_material_flags_fail_naming_the_flag() {
    fails_with(
        &["actuator", "info", "--material", "unobtainium"],
        "--material unobtainium",
    );
    fails_with(
        &[
            "actuator",
            "force-stroke",
            "--material",
            "no/such/file.toml",
        ],
        "--material",
    );
    fails_with(
        &["actuator", "recover", "--diameter-mm", "-0.1"],
        "--diameter-mm",
    );
    // A wire thicker than the 16 mm disk circle: the spec's check, named by the flag.
    fails_with(
        &["actuator", "info", "--diameter-mm", "20"],
        "--diameter-mm 20",
    );
    let dir = tempfile::tempdir().unwrap();
    let bad = material_file(dir.path(), "bad", |m| m.ep_mpa = -1.0);
    fails_with(
        &["actuator", "info", "--material", bad.to_str().unwrap()],
        "ep_mpa",
    );
}
