//! End-to-end tests of `smact design`: errors name the flag that caused them.

use crate::util::*;

#[test]
fn design_range_and_sweep_errors_name_the_flag() {
    let base = ["design", "--stroke-mm", "2.5", "--force-n", "4"];
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        base.iter().copied().chain(extra.iter().copied()).collect()
    };
    fails_with(
        &with(&["--solve", "la", "--range", "-5", "10"]),
        "--solve length_mm --range -5 10",
    );
    fails_with(
        &with(&["--sweep", "la", "--from=-10", "--to", "10"]),
        "--sweep length_mm --from -10 --to 10",
    );
    fails_with(
        &with(&["--sweep", "la", "--from", "nan", "--to", "10"]),
        "--from = NaN is invalid: must be a finite number",
    );
    fails_with(
        &with(&["--solve", "nn", "--max-strain", "5"]),
        "--max-strain = 5 is invalid: must be between 0 and 1",
    );
}

#[test]
fn design_takes_the_material_flags() {
    // Austenite force (Rm = 0, sigma = Ep eps) is linear in Ep and the
    // searched lengths depend on the geometry only: twice the modulus, twice
    // the best force in the range.
    let dir = tempfile::tempdir().unwrap();
    let stiff = crate::actuator::stiff_austenite(dir.path());
    let best = |extra: &[&str]| {
        let mut args = vec![
            "design",
            "--preset",
            "thesis-prototype",
            "--force-n",
            "40",
            "--stroke-mm",
            "2.5",
            "--solve",
            "la",
        ];
        args.extend_from_slice(extra);
        json(&args)["summary"]["best_force_in_range_n"]
            .as_f64()
            .unwrap()
    };
    let (f0, f1) = (best(&[]), best(&["--material", stiff.to_str().unwrap()]));
    assert!((f1 - 2.0 * f0).abs() < 1e-6 * f0, "{f1} vs 2 x {f0}");
    // A preset name is accepted; a bad one fails naming the flag.
    best(&["--material", "thesis-niti-fitted", "--diameter-mm", "0.1"]);
    let base = [
        "design",
        "--stroke-mm",
        "2.5",
        "--force-n",
        "4",
        "--solve",
        "nn",
    ];
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        base.iter().copied().chain(extra.iter().copied()).collect()
    };
    fails_with(
        &with(&["--material", "unobtainium"]),
        "--material unobtainium",
    );
    fails_with(
        &with(&["--diameter-mm", "0"]),
        "--diameter-mm = 0 is invalid",
    );
}

#[test]
fn design_map_covers_the_grid_and_force_grows_with_the_notch_count() {
    // Eq. 4.8: the pulling force is Nn times one notch group's, at a fixed
    // strain (the disk count and stroke fix the strain), so along a row of the
    // map force / notches is constant.
    let v = json(&[
        "design",
        "--map",
        "nn",
        "ns",
        "--map-x",
        "2",
        "5",
        "--map-y",
        "6",
        "9",
        "--stroke-mm",
        "2.5",
    ]);
    let rows = v["tables"]["map"].as_array().unwrap();
    assert_eq!(rows.len(), 4 * 4, "notches 2..5 by disks 6..9");
    for r in rows {
        let per_notch = r["force_n"].as_f64().unwrap() / r["notches"].as_f64().unwrap();
        let first = rows
            .iter()
            .find(|q| q["disks"] == r["disks"])
            .map(|q| q["force_n"].as_f64().unwrap() / q["notches"].as_f64().unwrap())
            .unwrap();
        // Floating-point products only: 1e-12 relative.
        assert!((per_notch / first - 1.0).abs() < 1e-12, "{r}");
    }
    // The base design (6 notches, 8 disks) is on this grid; the map must
    // agree with the force-stroke curve of the same design at the stroke.
    let v = json(&[
        "design",
        "--map",
        "nn",
        "ns",
        "--map-x",
        "6",
        "7",
        "--map-y",
        "8",
        "9",
        "--stroke-mm",
        "2.5",
    ]);
    let base = v["tables"]["map"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["notches"] == 6 && r["disks"] == 8)
        .unwrap()["force_n"]
        .as_f64()
        .unwrap();
    let fs = json(&[
        "actuator",
        "force-stroke",
        "--max-stroke-mm",
        "2.5",
        "--points",
        "2",
        "--rm",
        "0",
    ]);
    let at = fs["tables"]["force_stroke"]
        .as_array()
        .unwrap()
        .iter()
        .find(|r| r["stroke_mm"] == 2.5)
        .unwrap()["force_n"]
        .as_f64()
        .unwrap();
    assert!((base / at - 1.0).abs() < 1e-12, "{base} vs {at}");
    fails_with(
        &["design", "--map", "nn", "nn", "--stroke-mm", "2"],
        "two different",
    );
}

/// `design` of the thesis prototype for 3 N at 2.5 mm, then `extra`.
fn prototype_3n_at_2_5mm<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    [
        "design",
        "--preset",
        "thesis-prototype",
        "--stroke-mm",
        "2.5",
        "--force-n",
        "3",
    ]
    .into_iter()
    .chain(extra.iter().copied())
    .collect()
}

/// Regression (the bad-input audit of 2026-12-25): a sweep's or a map's
/// values skipped the actuator's ranges, so lengths of 1.7e306 mm were
/// evaluated and a disk narrower than the fiber gave a 3029 N row. Each
/// value is now checked as an actuator's field is (docs/RELIABILITY.md).
#[test]
fn regression_sweep_and_map_values_keep_the_actuator_ranges() {
    let with = prototype_3n_at_2_5mm;
    fails_with(
        &with(&["--sweep", "la", "--from", "1e-300", "--to", "1e308"]),
        "--sweep length_mm --from 1e-300 --to 1e308: length_mm = 1e-300 is invalid: must be \
         between 0.01 and 10000 mm",
    );
    // The prototype's fiber is 0.1 mm: a 0.1 mm disk is no wider.
    fails_with(
        &with(&["--sweep", "d", "--from", "0.1", "--to", "20"]),
        "disk_diameter_mm = 0.1 is invalid: must be larger than the fiber diameter (0.1 mm)",
    );
    fails_with(
        &with(&["--map", "la", "d", "--map-y", "1e-300", "1e308"]),
        "disk_diameter_mm = 1e-300 is invalid",
    );
}

/// Regression (the bad-input audit of 2026-12-25): with runs failing (a
/// drawn As below Mf is refused by the material's validation), the
/// probability was over the runs that evaluated only, with no warning, so
/// `--deny-warnings` passed a `p_meets_force` of 1 with 32 of 50 runs
/// failed. The count in the warning is the table's own `runs_failed`.
#[test]
fn regression_failed_tolerance_runs_are_warned() {
    let dir = tempfile::tempdir().unwrap();
    let tol = dir.path().join("tol.toml");
    // As = 87.5 +-30 C (1 sd): a draw outside (Mf, Af) = (62, 97.5) C is
    // refused, with probability 1 - (Phi(0.333) - Phi(-0.85)) = 0.57 (about
    // 28 of 50 runs; any seed fails some).
    std::fs::write(
        &tol,
        "[monte_carlo]\nruns = 50\n[[monte_carlo.vary]]\nkey = \"material.as_c\"\ndist = \"normal\"\nsd = 30\n",
    )
    .unwrap();
    let j = json(&prototype_3n_at_2_5mm(&[
        "--solve",
        "la",
        "--tolerances",
        tol.to_str().unwrap(),
    ]));
    let failed = j["tables"]["tolerance_analysis"][0]["runs_failed"]
        .as_i64()
        .unwrap();
    assert!(failed > 0, "{}", j["tables"]["tolerance_analysis"]);
    let w = warnings_of(&j, "tolerance-runs-failed");
    assert_eq!(w.len(), 1, "{}", j["warnings"]);
    assert!(
        w[0].starts_with(&format!("tolerance analysis: {failed} of 50 runs failed")),
        "{}",
        w[0]
    );
}
