//! End-to-end tests of `smact material` and `smact fiber`: the outputs parse,
//! carry their units, agree with closed forms, and bad input fails cleanly.

use crate::util::*;

use predicates::prelude::*;

#[test]
fn phase_json_stays_in_bounds_and_starts_austenite() {
    let v = json(&["fiber", "phase"]);
    let rows = v["tables"]["phase"].as_array().unwrap();
    assert!(rows.len() > 100);
    for r in rows {
        let rm = r["rm"].as_f64().unwrap();
        assert!((0.0..=1.0).contains(&rm));
    }
    // 130 C is 37.5 C above Af: the cooling branch's fraction 1/(1+exp(0.62*63)) ~ 1e-17.
    assert!(rows[0]["rm"].as_f64().unwrap() < 1e-10);
    // Back from 30 C (Mf - 32 C): fully Martensite at the turn, Austenite again at 130 C.
    let turn = rows.iter().find(|r| r["temperature_c"] == 30.0).unwrap();
    assert!(turn["rm"].as_f64().unwrap() > 1.0 - 1e-8);
}

#[test]
fn heat_matches_the_closed_form_at_the_end_of_the_pulse() {
    let v = json(&["fiber", "heat", "--current-a", "1.1", "--duration-s", "0.1"]);
    let rows = v["tables"]["temperature"].as_array().unwrap();
    let at = rows
        .iter()
        .find(|r| (r["time_s"].as_f64().unwrap() - 0.05).abs() < 1e-12 && r["current_a"] == 1.1)
        .unwrap();
    // T = 25 + C i^2/a (1 - exp(-a t)), C = 4179.78, a = 0.656559 (Appendix A, Eq. 3.3).
    let (c, a) = (4179.78_f64, 0.656559_f64);
    let expected = 25.0 + c * 1.21 / a * (1.0 - (-a * 0.05).exp());
    let got = at["temperature_c"].as_f64().unwrap();
    // C and a above are rounded to 6 digits, so agreement to 1e-5 relative.
    assert!((got / expected - 1.0).abs() < 1e-5, "{got} vs {expected}");
}

#[test]
fn heat_redraws_the_wire_to_the_diameter_given() {
    let steady = |d: Option<&str>| {
        let mut args = vec![
            "fiber",
            "heat",
            "--material",
            "flexinol-lt",
            "--current-a",
            "0.2",
        ];
        if let Some(d) = d {
            args.extend(["--diameter-mm", d]);
        }
        let v = json(&args);
        (
            v["summary"]["diameter_mm"].as_f64().unwrap(),
            v["tables"]["pulse_summary"][0]["steady_state_c"]
                .as_f64()
                .unwrap(),
        )
    };
    // flexinol-lt is Dynalloy's 0.004 in (0.1016 mm) wire: redrawn to its own
    // diameter it is itself (Material::with_diameter returns the same
    // material).
    let own = steady(None);
    assert_eq!(own.0, 0.1016);
    assert_eq!(steady(Some("0.1016")), own);
    // At the same current a thicker wire runs cooler: its resistance per
    // metre falls as 1/d^2 while its cooled surface grows with d.
    let thick = steady(Some("0.25"));
    assert_eq!(thick.0, 0.25);
    assert!(thick.1 < own.1 && thick.1 > 25.0, "{thick:?} vs {own:?}");
    // The diameter is held to the material's range, by the flag's name.
    let (code, err) = refusal(&["fiber", "heat", "--diameter-mm", "100"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("--diameter-mm 100: diameter_mm = 100 is invalid"),
        "{err}"
    );
    let (code, err) = refusal(&["fiber", "heat", "--diameter-mm", "-1"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("--diameter-mm = -1 is invalid"), "{err}");
}

#[test]
fn material_toml_round_trips_through_a_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("m.toml");
    smact()
        .args([
            "material",
            "show",
            "thesis-niti-fitted",
            "--format",
            "toml",
            "--out",
        ])
        .arg(&path)
        .assert()
        .success();
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.contains("thermal_c_c_per_a2s = 2120.0"));
    let v = json(&[
        "fiber",
        "heat",
        "--material",
        path.to_str().unwrap(),
        "--current-a",
        "0.5",
    ]);
    assert_eq!(v["summary"]["thermal_c_c_per_a2s"], 2120.0);
}

#[test]
fn bad_material_file_names_the_field_and_exits_non_zero() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.toml");
    let text = smact::fiber::Material::thesis_niti()
        .to_toml_string()
        .replace("af_c = 97.5", "af_c = 85.0");
    std::fs::write(&path, text).unwrap();
    smact()
        .args(["fiber", "phase", "--material"])
        .arg(&path)
        .assert()
        .failure()
        .stderr(predicate::str::contains(
            "af_c = 85 is invalid: must be above as_c = 87.5 degC (Af above As)",
        ));
}

#[test]
fn unknown_material_lists_the_presets() {
    smact()
        .args(["fiber", "heat", "--material", "unobtainium"])
        .assert()
        .failure()
        .stderr(predicate::str::contains("thesis-niti"));
}

#[test]
fn invalid_numbers_are_refused_with_the_flag_named() {
    for (args, flag) in [
        (vec!["fiber", "heat", "--current-a", "-1"], "--current-a"),
        (vec!["fiber", "heat", "--pulse-ms", "0"], "--pulse-ms"),
        (vec!["fiber", "phase", "--start-rm", "1.5"], "--start-rm"),
        (vec!["fiber", "stress-strain", "--rm", "2"], "--rm"),
        (
            vec!["fiber", "stress-strain", "--strain-max", "NaN"],
            "--strain-max",
        ),
    ] {
        smact()
            .args(&args)
            .assert()
            .failure()
            .stderr(predicate::str::contains(flag));
    }
}

#[test]
fn plot_is_written_and_a_bad_extension_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("ss.svg");
    smact()
        .args(["fiber", "stress-strain", "--plot"])
        .arg(&svg)
        .assert()
        .success();
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    let pdf = dir.path().join("ss.pdf");
    smact()
        .args(["fiber", "stress-strain", "--plot"])
        .arg(&pdf)
        .assert()
        .failure()
        .stderr(predicate::str::contains(".svg or .png"));
    assert!(!pdf.exists());
    // Output into a directory that does not exist: refused, nothing left behind.
    smact()
        .args(["fiber", "heat", "--out"])
        .arg(dir.path().join("nope/x.csv"))
        .assert()
        .failure();
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
}

#[test]
fn csv_header_names_units() {
    let out = smact()
        .args([
            "fiber",
            "strain-fraction",
            "--format",
            "csv",
            "--stress-mpa",
            "200,600",
        ])
        .assert()
        .success();
    let text = String::from_utf8(out.get_output().stdout.clone()).unwrap();
    let header = text.lines().find(|l| !l.starts_with('#')).unwrap();
    // Tidy long form: one observation per row, the load as a column.
    assert_eq!(header, "rm,stress_mpa,strain");
    let rows: Vec<&str> = text
        .lines()
        .filter(|l| !l.starts_with('#'))
        .skip(1)
        .collect();
    assert_eq!(rows.len(), 2 * 101, "two loads of 101 points");
    assert!(rows[1].starts_with("0,600,"), "{}", rows[1]);
}

#[test]
fn spring_effect_residual_strain_is_reported() {
    let v = json(&[
        "fiber",
        "stress-strain",
        "--rm",
        "1",
        "--unload-from",
        "0.04",
    ]);
    // 0.04 - 697.496536/37000 (Eq. 3.11 and 3.15, see the fiber crate's hand calculation).
    let expected = 0.04 - 697.496536 / 37000.0;
    assert!((v["summary"]["residual_strain@rm1"].as_f64().unwrap() - expected).abs() < 1e-12);
}

#[test]
fn calibrate_recovers_the_fitted_constants_from_the_example_record() {
    // examples/fiber-thermal-record.csv was made with C = 2120, a = 2.0, ambient 25 C
    // and +-0.5 C uniform noise (see its header): the fit must land within 1 %.
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/fiber-thermal-record.csv"
    );
    let v = json(&["fiber", "calibrate", "--data", path, "--fit-ambient"]);
    let c = v["summary"]["thermal_c_c_per_a2s"].as_f64().unwrap();
    let a = v["summary"]["thermal_a_per_s"].as_f64().unwrap();
    assert!(
        (c / 2120.0 - 1.0).abs() < 0.01 && (a / 2.0 - 1.0).abs() < 0.01,
        "C = {c}, a = {a}"
    );
}

#[test]
fn calibrate_refuses_a_record_with_a_bad_row() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad.csv");
    std::fs::write(
        &path,
        "time_s,current_a,temperature_c\n0,0.1,25\n0.1,abc,26\n0.2,0.1,27\n",
    )
    .unwrap();
    smact()
        .args(["fiber", "calibrate", "--data"])
        .arg(&path)
        .assert()
        .failure()
        .stderr(predicate::str::contains("row 2 current_a"));
    std::fs::write(&path, "time,current_a,temperature_c\n0,0.1,25\n").unwrap();
    smact()
        .args(["fiber", "calibrate", "--data"])
        .arg(&path)
        .assert()
        .failure()
        .stderr(predicate::str::contains("no column 'time_s'"));
}

#[test]
fn heat_with_a_huge_current_is_refused_not_nan() {
    // 1e300 A squared overflows the exact thermal solution to inf/NaN: refused at the edge.
    fails_with(
        &["fiber", "heat", "--current-a", "0.5,1e300"],
        "must be a current between 0 and 1000 A",
    );
}

#[test]
fn heat_start_below_absolute_zero_is_refused() {
    fails_with(
        &["fiber", "heat", "--start-c=-500"],
        "--start-c = -500 is invalid: must be between -273.15 and 2000 degC",
    );
}

#[test]
fn heat_sample_count_error_names_both_flags() {
    fails_with(
        &["fiber", "heat", "--duration-s", "0.5", "--dt-ms", "1e-6"],
        "--duration-s 0.5 with --dt-ms 1e-6 gives",
    );
    // A duration shorter than half a sample interval gives one sample only.
    fails_with(
        &["fiber", "heat", "--duration-s", "0.0001", "--dt-ms", "1"],
        "--duration-s must be at least --dt-ms",
    );
}

#[test]
fn phase_repeated_turning_point_is_named() {
    fails_with(
        &["fiber", "phase", "--path-c", "130,130,30"],
        "--path-c: consecutive turning points must differ (130 then 130 C)",
    );
}

#[test]
fn plot_is_not_written_when_the_out_folder_is_missing() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("heat.svg");
    smact()
        .args(["fiber", "heat", "--plot"])
        .arg(&svg)
        .arg("--out")
        .arg(dir.path().join("missing/heat.csv"))
        .assert()
        .failure()
        .stderr(predicate::str::contains("--out"));
    assert!(
        !svg.exists(),
        "the figure was written although --out failed"
    );
}

#[test]
fn calibrate_writes_no_material_when_the_out_folder_is_missing() {
    let dir = tempfile::tempdir().unwrap();
    let toml = dir.path().join("fitted.toml");
    let data = examples().join("fiber-thermal-record.csv");
    smact()
        .args(["fiber", "calibrate", "--data"])
        .arg(&data)
        .arg("--write-material")
        .arg(&toml)
        .arg("--out")
        .arg(dir.path().join("missing/fit.csv"))
        .assert()
        .failure()
        .stderr(predicate::str::contains("--out"));
    assert!(
        !toml.exists(),
        "--write-material was written although --out failed"
    );
    fails_with(
        &[
            "fiber",
            "calibrate",
            "--data",
            data.to_str().unwrap(),
            "--write-material",
            "/nonexistent-smact-dir/m.toml",
        ],
        "--write-material /nonexistent-smact-dir/m.toml: folder /nonexistent-smact-dir does not exist",
    );
}

/// The exit code and the standard error of a refused command.
fn refusal(args: &[&str]) -> (Option<i32>, String) {
    let out = smact().args(args).output().unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn regression_every_temperature_and_stress_flag_is_refused_by_the_library_range() {
    // `--start-c`, `--path-c` and `fiber stress-strain --temperature-c` said
    // "must be a temperature between -273.15 and 2000 C" while `actuator
    // --temperature-c` gave the library's range (Drive::temperature);
    // `--stress-mpa` said "must be between 0 and 3000", without its unit.
    // Now each is the one range of its quantity, in its words.
    let temperature = "is invalid: must be between -273.15 and 2000 degC \
                       (above absolute zero; NiTi melts near 1310 C)";
    for (args, named) in [
        (&["fiber", "heat", "--start-c=-500"][..], "--start-c = -500"),
        (
            &["fiber", "phase", "--path-c", "130,2500"][..],
            "--path-c = 2500",
        ),
        (
            &["fiber", "stress-strain", "--temperature-c", "nan"][..],
            "--temperature-c = NaN",
        ),
    ] {
        let (code, err) = refusal(args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(
            err.contains(&format!("{named} {temperature}")),
            "{args:?}: {err}"
        );
    }
    let stress = "is invalid: must be between 0 and 3000 MPa (NiTi breaks near 1500 MPa)";
    for (args, named) in [
        (
            &["fiber", "phase", "--stress-mpa", "3000.5"][..],
            "--stress-mpa = 3000.5",
        ),
        (
            &["fiber", "isobaric", "--stress-mpa=-1"][..],
            "--stress-mpa = -1",
        ),
    ] {
        let (code, err) = refusal(args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(
            err.contains(&format!("{named} {stress}")),
            "{args:?}: {err}"
        );
    }
    // Both ends of the stress range are allowed.
    for s in ["0", "3000"] {
        smact()
            .args(["fiber", "phase", "--stress-mpa", s, "--path-c", "20,30"])
            .assert()
            .success();
    }
}

#[test]
fn regression_the_isobaric_stress_help_states_the_range_the_flag_is_held_to() {
    // The help wrote "(0 to 3000)" by hand beside the rule's constant; it is
    // now made from it. The range is the documented one (docs/RELIABILITY.md).
    smact()
        .args(["fiber", "isobaric", "--help"])
        .assert()
        .success()
        .stdout(predicate::str::contains(
            "Dead load on the fiber, MPa (0 to 3000)",
        ));
}

#[test]
fn regression_datasheet_stress_is_refused_by_the_library_rule_naming_the_flag() {
    // `fiber datasheet` held --stress-mpa to 0-1000 MPa by a check of its
    // own, a copy of the library's (`datasheet::regenerate`); then the
    // library's rule refused it under the library's field name, and only
    // after the material had loaded. Now the one range
    // (`datasheet::STRESS_RANGE_MPA`) is checked first, under the flag.
    let (code, err) = refusal(&["fiber", "datasheet", "--stress-mpa", "2000"]);
    assert_eq!(code, Some(2), "{err}");
    assert!(
        err.contains("--stress-mpa = 2000 is invalid: must be between 0 and 1000 MPa"),
        "{err}"
    );
    // A bad stress is named even beside a bad material.
    let (code, err) = refusal(&[
        "fiber",
        "datasheet",
        "--material",
        "unobtainium",
        "--stress-mpa=-1",
    ]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("--stress-mpa = -1 is invalid"), "{err}");
}
