//! End-to-end tests of `smact optimize`: goals, output formats, plots and
//! errors that name the flag.

use crate::util::*;

/// A small microgripper-envelope search (6 mm x 13 mm, 0.3 mm stroke).
const SMALL: [&str; 17] = [
    "optimize",
    "--preset",
    "microgripper-a",
    "--envelope-diameter-mm",
    "6",
    "--envelope-length-mm",
    "13",
    "--stroke-mm",
    "0.3",
    "--notches-max",
    "5",
    "--disks-max",
    "5",
    "--diameter-points",
    "5",
    "--length-points",
    "6",
];

fn with(extra: &[&'static str]) -> Vec<&'static str> {
    SMALL.iter().copied().chain(extra.iter().copied()).collect()
}

/// The preset's Austenite force at 0.3 mm, from `smact actuator force-stroke`.
fn preset_force(name: &str) -> f64 {
    let j = json(&[
        "actuator",
        "force-stroke",
        "--preset",
        name,
        "--rm",
        "0",
        "--max-stroke-mm",
        "0.3",
        "--points",
        "2",
    ]);
    let rows = j["tables"]["force_stroke"].as_array().unwrap();
    let last = rows.last().unwrap();
    assert_eq!(last["stroke_mm"], 0.3);
    last["force_n"].as_f64().unwrap()
}

#[test]
fn max_force_beats_the_thesis_microgripper_and_counts_the_grid() {
    // The grid holds both thesis designs only without the default stress and
    // notch-pitch limits (microgripper B runs at about 1040 MPa), so lift them.
    let j = json(&with(&[
        "--beta-points",
        "6",
        "--top",
        "3",
        "--no-stress-limit",
        "--min-notch-pitch-mm",
        "0",
    ]));
    let s = &j["summary"];
    // 5 notch counts x 4 disk counts x 5 diameters x 6 angles x 6 lengths.
    assert_eq!(s["geometries_evaluated"], 5 * 4 * 5 * 6 * 6);
    let designs = j["tables"]["designs"].as_array().unwrap();
    assert!(!designs.is_empty() && designs.len() <= 3);
    let best = designs[0]["force_n"].as_f64().unwrap();
    for d in designs {
        assert!(d["fiber_strain"].as_f64().unwrap() <= 0.05);
        assert!(d["outer_diameter_mm"].as_f64().unwrap() <= 6.0);
        assert!(d["overall_length_mm"].as_f64().unwrap() <= 13.0 + 1e-9);
    }
    for name in ["microgripper-a", "microgripper-b"] {
        let f = preset_force(name);
        assert!(best >= f, "{best} < {name}'s {f}");
    }
}

#[test]
fn min_mass_and_pareto_goals() {
    let j = json(&with(&[
        "--goal",
        "min-mass",
        "--force-n",
        "2",
        "--max-stress-mpa",
        "400",
    ]));
    let d = &j["tables"]["designs"][0];
    assert!(d["force_n"].as_f64().unwrap() >= 2.0);
    assert!(d["stress_mpa"].as_f64().unwrap() <= 400.0);
    assert!(d["force_margin"].as_f64().unwrap() >= 0.0);
    let p = json(&with(&["--goal", "pareto", "--beta", "notch-multiples"]));
    let front = p["tables"]["pareto_front"].as_array().unwrap();
    assert!(front.len() >= 2);
    for w in front.windows(2) {
        assert!(w[0]["mass_g"].as_f64() <= w[1]["mass_g"].as_f64());
        assert!(w[0]["force_n"].as_f64() < w[1]["force_n"].as_f64());
    }
}

#[test]
fn csv_and_plots_are_written() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("front.svg");
    let out = smact()
        .args(with(&["--goal", "pareto", "--format", "csv", "--plot"]))
        .arg(&svg)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("rank,fiber_diameter_mm,notches"), "{text}");
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    let png = dir.path().join("curves.png");
    smact()
        .args(with(&["--drive", "rated", "--plot"]))
        .arg(&png)
        .assert()
        .success();
    assert!(std::fs::metadata(&png).unwrap().len() > 0);
}

#[test]
fn optimize_errors_name_the_flag() {
    fails_with(
        &with(&["--goal", "min-mass", "--force-n", "1e6"]),
        "the strongest feasible design pulls only",
    );
    fails_with(&with(&["--goal", "min-mass"]), "--force-n");
    fails_with(
        &with(&["--force-n", "3"]),
        "--force-n is the requirement of --goal min-mass",
    );
    fails_with(
        &with(&["--fiber-diameter-mm", "3.5"]),
        "--fiber-diameter-mm",
    );
    fails_with(
        &with(&["--fiber-diameter-mm", "-1"]),
        "--fiber-diameter-mm = -1 is invalid",
    );
    fails_with(&with(&["--notches-min", "0"]), "--notches-min");
    fails_with(&with(&["--length-points", "0"]), "--length-points");
    fails_with(&with(&["--drive", "temperature"]), "--temperature-c");
    // The library's range of a temperature (Drive::temperature), as for
    // `actuator --temperature-c`: it said "must be a temperature between
    // -273.15 and 2000 C" here.
    fails_with(
        &with(&["--drive", "temperature", "--temperature-c", "5000"]),
        "--temperature-c = 5000 is invalid: must be between -273.15 and 2000 degC",
    );
    fails_with(
        &with(&["--max-strain", "2"]),
        "--max-strain = 2 is invalid: must be between 0 and 1",
    );
    fails_with(&with(&["--top", "0"]), "--top = 0 is invalid");
    let mut long = SMALL.to_vec();
    long[8] = "13";
    fails_with(&long, "--stroke-mm");
}

#[test]
fn default_limits_keep_stress_and_notch_pitch_sane() {
    // Defaults: 600 MPa and a notch pitch pi*D/Nn of at least 5 fiber diameters (0.5 mm).
    let j = json(&with(&["--beta-points", "6", "--top", "5"]));
    for d in j["tables"]["designs"].as_array().unwrap() {
        assert!(d["stress_mpa"].as_f64().unwrap() <= 600.0 + 1e-6, "{d}");
        let pitch = std::f64::consts::PI * d["disk_diameter_mm"].as_f64().unwrap()
            / d["notches"].as_f64().unwrap();
        assert!(pitch >= 0.5 - 1e-9, "pitch {pitch} in {d}");
    }
}

#[test]
fn optimize_takes_the_material_flags() {
    // Without the stress limit, no constraint involves Ep, and the Austenite
    // force of every geometry is linear in it: the same optimum, pulling
    // twice as hard with twice the modulus.
    let dir = tempfile::tempdir().unwrap();
    let stiff = crate::actuator::stiff_austenite(dir.path());
    let strongest = |extra: &[&'static str], material: Option<&str>| {
        let mut args = with(&["--beta-points", "6", "--top", "1", "--no-stress-limit"]);
        args.extend_from_slice(extra);
        let mut args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
        if let Some(m) = material {
            args.extend(["--material".to_string(), m.to_string()]);
        }
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        json(&refs)
    };
    let base = strongest(&[], None);
    let twice = strongest(&[], Some(stiff.to_str().unwrap()));
    let f = |j: &serde_json::Value| j["summary"]["strongest_force_n"].as_f64().unwrap();
    assert!((f(&twice) - 2.0 * f(&base)).abs() < 1e-6 * f(&base));
    // --diameter-mm redraws the base design's wire: the one diameter searched.
    let thin = strongest(&["--diameter-mm", "0.05"], Some("thesis-niti-fitted"));
    assert_eq!(
        thin["summary"]["fiber_diameters_mm"],
        serde_json::json!([0.05])
    );
    assert_eq!(thin["tables"]["designs"][0]["fiber_diameter_mm"], 0.05);
    fails_with(
        &with(&["--material", "unobtainium"]),
        "--material unobtainium",
    );
    // Two ways of giving the diameter are refused together.
    fails_with(
        &with(&["--diameter-mm", "0.05", "--fiber-diameter-mm", "0.1"]),
        "--fiber-diameter-mm",
    );
}

/// Regression: the min-mass refinement walked the length down towards 0 (to
/// 3.9e-10 mm) and the run failed validating its own winner ("design 1:
/// length_mm = 3.938e-10 is invalid"). The search now stays within the
/// actuator range (length at least 0.01 mm, docs/RELIABILITY.md), and an
/// optimum at that edge is warned of: this goal favours ever shorter stacks.
#[test]
fn regression_min_mass_refinement_stays_within_the_length_range() {
    // The SMALL envelope and stroke, with the default diameter and length
    // grids (the refinement's step is a grid step).
    let args: Vec<&str> = SMALL[..9]
        .iter()
        .copied()
        .chain([
            "--notches-max",
            "1",
            "--disks-max",
            "20",
            "--goal",
            "min-mass",
            "--force-n",
            "0.5",
        ])
        .collect();
    let j = json(&args);
    let d = &j["tables"]["designs"][0];
    let la = d["length_mm"].as_f64().unwrap();
    assert!(la >= 0.01, "length {la} below the actuator range");
    assert!(d["force_n"].as_f64().unwrap() >= 0.5);
    // That this goal's optimum lies at the edge is smact's own result (the
    // run before the fix failed just there, walking below it); the
    // refinement then ends within 1e-9 of a grid step (13/48 mm) of it.
    assert!(la - 0.01 < 1e-6, "expected the edge of the range, got {la}");
    assert!(
        warnings_of(&j, "on-search-bound")
            .iter()
            .any(|m| m.contains("length_mm = 0.01 is the smallest")),
        "{}",
        j["warnings"]
    );
}
