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
