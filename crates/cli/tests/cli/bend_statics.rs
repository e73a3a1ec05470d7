//! End-to-end tests of `smact bend --heat`: the quasi-static equilibrium's
//! outputs are consistent (constant-curvature tip, strain = prestrain +
//! change, tension = stress * area), respond to the tube flags as physics
//! says, feed the 3D outputs, and bad input fails cleanly.

use crate::util::*;

use serde_json::Value;

fn heat_json(extra: &[&str]) -> Value {
    let mut args = vec!["bend", "--preset", "two-pair"];
    args.extend_from_slice(extra);
    json(&args)
}

fn num(v: &Value, key: &str) -> f64 {
    v["summary"][key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key}: {v}"))
}

#[test]
fn heated_fiber_bends_toward_itself_with_consistent_loads() {
    let v = heat_json(&["--heat", "A1=150,B2=25"]);
    let theta = num(&v, "theta_deg").to_radians();
    assert!(theta > 1f64.to_radians(), "{v}");
    // A1 sits at 0 deg: bend toward 0 deg (tolerance 1 deg: zig-zag skew).
    let toward = num(&v, "bend_toward_deg");
    assert!(toward.min(360.0 - toward) < 1.0, "{toward}");
    // Constant curvature: the tip of a 30 mm backbone at L (1 - cos T)/T.
    let l = num(&v, "backbone_length_mm");
    assert!((num(&v, "tip_x_mm") - l * (1.0 - theta.cos()) / theta).abs() < 1e-4);
    let area = std::f64::consts::PI * 0.1 * 0.1 / 4.0; // 0.1 mm wire
    let fibers = v["tables"]["fibers"].as_array().unwrap();
    assert_eq!(fibers.len(), 4);
    for f in fibers {
        let g = |k: &str| f[k].as_f64().unwrap();
        // The table prints 6 significant digits: relative 1e-5.
        assert!(
            (g("strain") - 0.02 - g("strain_change")).abs() < 1e-6,
            "{f}"
        );
        assert!((g("tension_n") - g("stress_mpa") * area).abs() < 1e-5 * g("tension_n").max(1.0));
        assert!((0.0..=1.0).contains(&g("rm")));
    }
    let a1 = fibers.iter().find(|f| f["fiber"] == "A1").unwrap();
    assert_eq!(a1["temperature_c"].as_f64(), Some(150.0));
    assert!(a1["strain_change"].as_f64().unwrap() < 0.0);
    let b2 = fibers.iter().find(|f| f["fiber"] == "B2").unwrap();
    assert_eq!(b2["rm"].as_f64(), Some(1.0), "cold Martensite");
}

#[test]
fn tube_flags_change_the_bend_as_expected() {
    let soft = num(&heat_json(&["--heat", "A1=150"]), "theta_deg");
    let stiff = num(
        &heat_json(&["--heat", "A1=150", "--tube-modulus-mpa", "500"]),
        "theta_deg",
    );
    assert!(stiff < soft, "{stiff} !< {soft}");
    // EI given directly equal to the default tube's, 5 MPa * pi (4^4 - 2^4)/64 mm^4.
    let ei = 5.0 * std::f64::consts::PI * (256.0 - 16.0) / 64.0;
    let same = num(
        &heat_json(&["--heat", "A1=150", "--tube-ei-n-mm2", &ei.to_string()]),
        "theta_deg",
    );
    assert!((same - soft).abs() < 1e-5 * soft);
    // Nothing heated above ambient: straight.
    assert_eq!(num(&heat_json(&["--heat", "A1=25"]), "theta_deg"), 0.0);
}

#[test]
fn solved_pose_feeds_view_plot_and_csv() {
    let dir = tempfile::tempdir().unwrap();
    let p = |n: &str| dir.path().join(n).to_str().unwrap().to_string();
    smact()
        .args(["bend", "--preset", "three-pair", "--heat", "A2=160"])
        .args([
            "--view",
            &p("v.html"),
            "--plot",
            &p("pic.svg"),
            "--out",
            &p("r.csv"),
        ])
        .args(["--format", "csv", "--frames", "3"])
        .assert()
        .success();
    let html = std::fs::read_to_string(p("v.html")).unwrap();
    assert!(html.contains("SMACT_SCENE"));
    assert!(
        std::fs::read_to_string(p("pic.svg"))
            .unwrap()
            .contains("<svg")
    );
    let csv = std::fs::read_to_string(p("r.csv")).unwrap();
    assert!(csv.contains("stress_mpa") && csv.contains("tension_n") && csv.contains("rm"));
}

#[test]
fn bad_statics_input_fails_cleanly_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let view = dir.path().join("v.html");
    let view = view.to_str().unwrap();
    for (args, needle) in [
        (
            vec!["--heat", "C9=120"],
            "no fiber named \"C9\"; fibers: A1, B1, A2, B2",
        ),
        (vec!["--heat", "A1"], "expected FIBER=DEGC"),
        (vec!["--heat", "A1=hot"], "not a temperature"),
        (vec!["--heat", "A1=900"], "--heat A1 = 900 is invalid"),
        (vec!["--heat", "A1=120,A1=130"], "given twice"),
        (vec!["--heat", ","], "names no fiber"),
        (
            vec!["--heat", "A1=120", "--tube-modulus-mpa", "-2"],
            "--tube-modulus-mpa = -2 is invalid",
        ),
        (
            vec!["--heat", "A1=120", "--tube-id-mm", "5"],
            "backbone.inner_diameter_mm = 5 is invalid",
        ),
        (
            vec!["--heat", "A1=120", "--prestrain", "2"],
            "fibers.prestrain = 2 is invalid",
        ),
        (
            vec!["--heat", "A1=120", "--fiber-diameter-mm", "0"],
            "--fiber-diameter-mm = 0 is invalid",
        ),
        (vec!["--heat", "A1=120", "--angle-deg", "5"], "--angle-deg"),
        (vec!["--tube-od-mm", "3", "--angle-deg", "5"], "--heat"),
    ] {
        let mut full = vec!["bend", "--preset", "two-pair", "--view", view];
        full.extend_from_slice(&args);
        fails_with(&full, needle);
        assert!(
            !std::path::Path::new(view).exists(),
            "{args:?} wrote the view"
        );
    }
}

#[test]
fn material_flag_sets_the_fibers_alloy() {
    let base = heat_json(&["--heat", "A1=150"]);
    assert_eq!(base["summary"]["material"], "thesis-niti", "the default");
    let theta = |v: &Value| num(v, "theta_deg");
    // Naming the default changes nothing.
    let same = heat_json(&["--heat", "A1=150", "--material", "thesis-niti"]);
    assert_eq!(theta(&same), theta(&base));
    // The fitted preset differs only in thermal constants, which the
    // statics do not use.
    let fitted = heat_json(&["--heat", "A1=150", "--material", "thesis-niti-fitted"]);
    assert_eq!(fitted["summary"]["material"], "thesis-niti-fitted");
    assert_eq!(theta(&fitted), theta(&base));
    // Twice the Austenite modulus: the heated (mostly Austenite) A1 pulls
    // harder at the same heat against the same tube and cold antagonist,
    // so the bend grows.
    let dir = tempfile::tempdir().unwrap();
    let stiff = crate::actuator::stiff_austenite(dir.path());
    let s = heat_json(&["--heat", "A1=150", "--material", stiff.to_str().unwrap()]);
    assert_eq!(s["summary"]["material"], "stiff-austenite");
    assert!(
        theta(&s) > 1.05 * theta(&base),
        "{} vs {}",
        theta(&s),
        theta(&base)
    );
    // --diameter-mm is --fiber-diameter-mm: the material redrawn.
    let a = heat_json(&["--heat", "A1=150", "--diameter-mm", "0.2"]);
    let b = heat_json(&["--heat", "A1=150", "--fiber-diameter-mm", "0.2"]);
    assert_eq!(a, b);
    assert_eq!(num(&a, "fiber_diameter_mm"), 0.2);
    assert!((num(&a, "fiber_area_mm2") - std::f64::consts::PI * 0.04 / 4.0).abs() < 1e-9);
    // A config's [fibers] material is read, and the flag replaces it.
    let text = smact::bend::Preset::TwoPair.config().to_toml_string()
        + "\n[fibers]\nmaterial = \"thesis-niti-fitted\"\n";
    let cfg = dir.path().join("fitted.toml");
    std::fs::write(&cfg, text).unwrap();
    let c = cfg.to_str().unwrap();
    let from_cfg = json(&["bend", c, "--heat", "A1=150"]);
    assert_eq!(from_cfg["summary"]["material"], "thesis-niti-fitted");
    let flag = json(&["bend", c, "--heat", "A1=150", "--material", "thesis-niti"]);
    assert_eq!(flag["summary"]["material"], "thesis-niti");
    // Bad input names the flag or the key.
    fails_with(
        &[
            "bend",
            "--preset",
            "two-pair",
            "--heat",
            "A1=150",
            "--material",
            "unobtainium",
        ],
        "--material unobtainium",
    );
    fails_with(
        &["bend", "--preset", "two-pair", "--material", "thesis-niti"],
        "--material applies to the statics",
    );
    let bad = dir.path().join("bad.toml");
    std::fs::write(
        &bad,
        smact::bend::Preset::TwoPair.config().to_toml_string()
            + "\n[fibers]\nmaterial = \"unobtainium\"\n",
    )
    .unwrap();
    fails_with(
        &["bend", bad.to_str().unwrap(), "--heat", "A1=150"],
        "fibers.material",
    );
}
