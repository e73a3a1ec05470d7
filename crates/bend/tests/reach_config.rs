//! Reachable bending angles against closed-form limits, and the config's
//! validation messages.

mod common;

use std::f64::consts::PI;

use approx::assert_relative_eq;
use smact_bend::{
    BendAngle, BendConfig, BendError, DisksConfig, Limit, LimitBasis, Preset, StrainLimits,
    WeaveConfig, reachable_angle, reachable_directions,
};

use common::REGULAR;

/// One pair of straight fibers (A1 at 0 deg, B1 at 180 deg, r = 5 mm) on
/// 11 disks 3 mm apart.
fn axial_pair() -> smact_bend::Actuator {
    BendConfig {
        disks: DisksConfig::Regular {
            count: 11,
            spacing_mm: 3.0,
            diameter_mm: 10.0,
            notch_count: 12,
            first_notch_deg: 0.0,
        },
        weave: WeaveConfig::BendingPairs {
            pairs: 1,
            beta_deg: 0.0,
            first_pair_deg: 0.0,
        },
        backbone: None,
        fibers: None,
    }
    .build()
    .unwrap()
}

/// Root of a monotone decreasing `g` on [lo, hi] by plain bisection.
fn root(g: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 { lo = mid } else { hi = mid }
    }
    0.5 * (lo + hi)
}

#[test]
fn axial_pair_reach_matches_the_chord_formula() {
    // Bending toward A1 (psi = 90 deg) by t per segment: A1's segments are
    // chords 2 (R - r) sin(t/2), R = d/t, so its strain is
    // sinc(t/2) (1 - r t/d) - 1; B1's is sinc(t/2) (1 + r t/d) - 1. Both are
    // first order +-r t/d, the chord term (-t^2/24) makes A1 reach -4 % first.
    let (d, r) = (3.0_f64, 5.0_f64);
    let sinc = |x: f64| x.sin() / x;
    let inside = |t: f64| sinc(t / 2.0) * (1.0 - r * t / d) - 1.0;
    let t_limit = root(|t| inside(t) + 0.04, 1e-6, 0.5);
    let act = axial_pair();
    for basis in [LimitBasis::WholeFiber, LimitBasis::EverySegment] {
        let limits = StrainLimits {
            basis,
            ..StrainLimits::default()
        };
        let reach = reachable_angle(
            &act,
            90f64.to_radians(),
            &limits,
            BendAngle::PerSegment(0.5),
        )
        .unwrap();
        // Tolerance: bisection stops at 1e-10 rad.
        assert_relative_eq!(reach.max_angle.value_rad(), t_limit, epsilon = 1e-9);
        assert_relative_eq!(reach.max_total_rad, 10.0 * t_limit, epsilon = 1e-8);
        match reach.limited_by {
            Limit::Contraction { fiber, strain } => {
                assert_eq!(act.weave().fibers()[fiber].name, "A1");
                assert_relative_eq!(strain, -0.04, epsilon = 1e-9);
            }
            other => panic!("expected A1's contraction, got {other:?}"),
        }
    }
    // With a generous contraction limit the stretch of B1 binds instead.
    let outside = |t: f64| sinc(t / 2.0) * (1.0 + r * t / d) - 1.0;
    let t_stretch = root(|t| 0.02 - outside(t), 1e-6, 0.5);
    let limits = StrainLimits {
        max_contraction: 0.2,
        max_stretch: 0.02,
        ..StrainLimits::default()
    };
    let reach = reachable_angle(
        &act,
        90f64.to_radians(),
        &limits,
        BendAngle::PerSegment(0.5),
    )
    .unwrap();
    assert_relative_eq!(reach.max_angle.value_rad(), t_stretch, epsilon = 1e-9);
    assert!(
        matches!(reach.limited_by, Limit::Stretch { fiber: 1, .. }),
        "{:?}",
        reach.limited_by
    );
}

#[test]
fn bending_along_the_neutral_plane_reaches_the_cap() {
    // psi = 0: the actuator bends toward +Z, both fibers lie on the neutral
    // axis and only shorten by the chord effect, 1 - sinc(t/2) ~ t^2/24:
    // 0.4 % at pi/10 rad per segment, well inside 4 %.
    let act = axial_pair();
    let reach = reachable_angle(&act, 0.0, &StrainLimits::default(), BendAngle::Total(PI)).unwrap();
    assert_eq!(reach.limited_by, Limit::Cap);
    assert_relative_eq!(reach.max_total_rad, PI, epsilon = 1e-12);
}

#[test]
fn reach_has_the_presets_symmetry() {
    // Two pairs at 0/180 and 90/270 deg: a quarter turn maps the weave to
    // itself up to the zig-zag phase, which leaves strains unchanged (see
    // the kinematics tests), so the reach repeats every 90 deg of psi; the
    // mirror of pair 2 (psi -> 180 - psi) maps 45 deg to 135 deg.
    let act = Preset::TwoPair.actuator();
    let reaches =
        reachable_directions(&act, 8, &StrainLimits::default(), BendAngle::Total(PI)).unwrap();
    for r in &reaches {
        assert!(r.max_total_rad > 0.0 && r.max_total_rad < PI, "{r:?}");
    }
    for k in 0..6 {
        // Tolerance: bisection to 1e-10 rad.
        assert_relative_eq!(
            reaches[k].max_total_rad,
            reaches[k + 2].max_total_rad,
            epsilon = 1e-9
        );
    }
    assert_relative_eq!(
        reaches[1].max_total_rad,
        reaches[3].max_total_rad,
        epsilon = 1e-9
    );
    // Between two pairs (diagonal) the fibers are less favourably placed,
    // cos 45 deg from the bend: a larger angle before the same strain.
    assert!(reaches[1].max_total_rad > reaches[0].max_total_rad);
}

#[test]
fn reach_rejects_bad_limits() {
    let act = Preset::OnePair.actuator();
    let bad = StrainLimits {
        max_contraction: -0.01,
        ..StrainLimits::default()
    };
    let err = reachable_angle(&act, 0.0, &bad, BendAngle::Total(1.0)).unwrap_err();
    assert!(
        err.to_string()
            .contains("max_contraction = -0.01 is invalid"),
        "{err}"
    );
    let err = reachable_angle(
        &act,
        0.0,
        &StrainLimits::default(),
        BendAngle::PerSegment(4.0),
    )
    .unwrap_err();
    assert!(err.to_string().contains("max angle searched"), "{err}");
    assert!(
        reachable_directions(&act, 0, &StrainLimits::default(), BendAngle::Total(1.0)).is_err()
    );
}

fn build_err(text: &str) -> String {
    match BendConfig::from_toml_str(text).and_then(|c| c.build()) {
        Ok(_) => panic!("config should be rejected:\n{text}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn regular_config_builds_and_errors_name_the_field() {
    let act = BendConfig::from_toml_str(REGULAR).unwrap().build().unwrap();
    assert_eq!(act.disks().len(), 5);
    assert_eq!(act.weave().fibers().len(), 4);
    for (from, to, field) in [
        (
            "count = 5",
            "count = 1",
            "disks.count = 1 is invalid: must be between 2 and 10000",
        ),
        (
            "spacing_mm = 3.0",
            "spacing_mm = 0.0",
            "disks.spacing_mm = 0 is invalid",
        ),
        (
            "spacing_mm = 3.0",
            "spacing_mm = nan",
            "disks.spacing_mm = NaN is invalid",
        ),
        (
            "diameter_mm = 10.0",
            "diameter_mm = -1",
            "disks.diameter_mm = -1 is invalid",
        ),
        (
            "notch_count = 12",
            "notch_count = 0",
            "disks.notch_count = 0 is invalid",
        ),
        ("pairs = 2", "pairs = 0", "weave.pairs = 0 is invalid"),
        (
            "beta_deg = 30.0",
            "beta_deg = 200.0",
            "weave.beta_deg = 200 is invalid",
        ),
    ] {
        let err = build_err(&REGULAR.replace(from, to));
        assert!(err.contains(field), "{to}: {err}");
    }
    // A generated fiber needing a notch the disk lacks names fiber, disk, angle.
    let err = build_err(&REGULAR.replace("first_notch_deg = 15.0", "first_notch_deg = 0.0"));
    assert!(
        err.contains("\"A1\"") && err.contains("345 deg") && err.contains("disk 0"),
        "{err}"
    );
    // Unknown keys are rejected with their name.
    let err = build_err(&REGULAR.replace("count = 5", "count = 5\nspacing = 3"));
    assert!(err.contains("spacing"), "{err}");
    let err = build_err(&REGULAR.replace("\"regular\"", "\"spiral\""));
    assert!(err.contains("spiral"), "{err}");
}

#[test]
fn explicit_config_builds_and_errors_name_the_field() {
    let text = r#"
[disks]
layout = "explicit"
[[disks.disk]]
height_mm = 0.0
diameter_mm = 10.0
notch_deg = [0.0, 100.0, 200.0]
[[disks.disk]]
height_mm = 2.0
diameter_mm = 9.0
notch_deg = [10.0, 190.0]
notch_radius_mm = 4.0
[[disks.disk]]
height_mm = 5.0
diameter_mm = 9.0
notch_deg = [5.0, 185.0]
[weave]
pattern = "explicit"
pairs = [["left", "right"]]
[[weave.fiber]]
name = "left"
notches = [0, 0, 0]
[[weave.fiber]]
name = "right"
notches = [2, 1, 1]
"#;
    let act = BendConfig::from_toml_str(text).unwrap().build().unwrap();
    assert_eq!(act.weave().pairs(), &[(0, 1)]);
    assert_relative_eq!(act.disks()[1].notches[0].radius_mm, 4.0);
    assert_relative_eq!(act.disks()[2].notches[0].radius_mm, 4.5);
    let cases = [
        (
            "height_mm = 2.0",
            "height_mm = 6.0",
            "disk[2].height_mm (5 mm) must be above disk[1].height_mm (6 mm)",
        ),
        (
            "notches = [2, 1, 1]",
            "notches = [2, 2, 1]",
            "notch 2 on disk 1, which has only 2 notches",
        ),
        (
            "notches = [2, 1, 1]",
            "notches = [2, 1]",
            "names 2 notches but the actuator has 3 disks",
        ),
        (
            "name = \"right\"",
            "name = \"left\"",
            "two fibers are named \"left\"",
        ),
        (
            "notch_radius_mm = 4.0",
            "notch_radius_mm = 0.0",
            "disks.disk[1].notch_radius_mm = 0 is invalid",
        ),
        (
            "[\"left\", \"right\"]",
            "[\"left\", \"middle\"]",
            "names no fiber \"middle\"",
        ),
        (
            "[\"left\", \"right\"]",
            "[\"left\", \"left\"]",
            "cannot pair with itself",
        ),
        (
            "height_mm = 0.0",
            "height_mm = 1.0",
            "disk[0].height_mm = 1 is invalid",
        ),
    ];
    for (from, to, msg) in cases {
        let err = build_err(&text.replacen(from, to, 1));
        assert!(err.contains(msg), "{to}: {err}");
    }
}

#[test]
fn presets_round_trip_through_toml_and_match_the_thesis_designs() {
    for (preset, fibers) in [
        (Preset::OnePair, 2),
        (Preset::TwoPair, 4),
        (Preset::ThreePair, 6),
    ] {
        let text = preset.config().to_toml_string();
        let back = BendConfig::from_toml_str(&text).unwrap();
        assert_eq!(back, preset.config());
        let act = preset.actuator();
        // 2 fibers per pair: 2, 4, 6 bending directions (Fig. 5.2-5.3).
        assert_eq!(act.weave().fibers().len(), fibers);
        assert_eq!(act.weave().pairs().len(), fibers / 2);
        assert_eq!(preset.name().parse::<Preset>().unwrap(), preset);
    }
    assert!(matches!(
        Preset::from_name("x"),
        Err(BendError::UnknownPreset { .. })
    ));
}
