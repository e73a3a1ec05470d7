//! The torque-angle statics (`smact_bend::statics`) against independent
//! expectations: symmetry (no heat, a heated pair, mirror partners), the
//! side a heated fiber bends toward, monotone and limiting behaviour in the
//! tube stiffness, a small-angle hand calculation, the equilibrium itself
//! recomputed here from the kinematics, and refusal of bad inputs.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use smact_bend::{
    Actuator, BackboneConfig, Bend, BendAngle, BendConfig, DiskConfig, DisksConfig, FiberConfig,
    FiberMountConfig, Preset, StaticsModel, WeaveConfig, angle_distance, solve_equilibrium,
};

const AMBIENT_C: f64 = 25.0;
/// Hot enough that a heated fiber is mostly Austenite at its working stress
/// (~550 MPa): (Af = 97.5 C) + cm * 550 MPa = 152.5 C is the top of the
/// stress-shifted transformation, so 150 C gives a clear bend.
const HOT_C: f64 = 150.0;

fn model(ei: Option<f64>) -> StaticsModel {
    let tube = match ei {
        Some(ei) => BackboneConfig::with_stiffness(ei),
        None => BackboneConfig::default(),
    };
    StaticsModel::new(&tube, &FiberMountConfig::default()).unwrap()
}

fn temps(act: &Actuator, heated: &[(&str, f64)]) -> Vec<f64> {
    let mut t = vec![AMBIENT_C; act.weave().fibers().len()];
    for &(name, c) in heated {
        t[act.weave().fiber_index(name).unwrap()] = c;
    }
    t
}

/// Preset geometry with straight axial fibers (beta = 0): every pair exactly
/// mirror symmetric disk by disk.
fn axial(pairs: usize) -> Actuator {
    let mut cfg = Preset::TwoPair.config();
    cfg.weave = WeaveConfig::BendingPairs {
        pairs,
        beta_deg: 0.0,
        first_pair_deg: 0.0,
    };
    cfg.disks = DisksConfig::Regular {
        count: 11,
        spacing_mm: 3.0,
        diameter_mm: 10.0,
        notch_count: 12,
        first_notch_deg: 0.0,
    };
    cfg.build().unwrap()
}

#[test]
fn no_fiber_heated_stays_straight() {
    // Equal pre-tensions on fibers placed symmetrically about the backbone:
    // their moments cancel in every direction, and any bend stretches the
    // outer fibers more than it relaxes the inner ones (restoring).
    for act in [
        Preset::TwoPair.actuator(),
        Preset::ThreePair.actuator(),
        axial(2),
    ] {
        let m = model(None);
        let eq = solve_equilibrium(&act, &m, &temps(&act, &[])).unwrap();
        assert_eq!(eq.angle_rad(), 0.0);
        for f in &eq.fibers {
            assert_eq!(f.strain, m.prestrain());
            assert!(f.tension_n > 0.0, "pre-tensioned: {f:?}");
            assert_eq!(f.rm, 1.0, "cold Martensite at ambient");
        }
    }
}

#[test]
fn heating_one_fiber_bends_toward_it() {
    // Two-pair preset: A1 at 0 deg, A2 at 90, B1 at 180, B2 at 270 deg.
    let act = Preset::TwoPair.actuator();
    for (name, side_deg) in [("A1", 0.0), ("A2", 90.0), ("B1", 180.0), ("B2", 270.0)] {
        let eq = solve_equilibrium(&act, &model(None), &temps(&act, &[(name, HOT_C)])).unwrap();
        assert!(!eq.capped);
        assert!(eq.angle_rad() > 1f64.to_radians(), "{name}: {eq:?}");
        // Tolerance 1 deg: the zig-zag (+-15 deg) is symmetric about the
        // pair's direction up to one disk of 11, a small skew at most.
        let off = angle_distance(eq.bend_direction_rad(), f64::to_radians(side_deg));
        assert!(
            off < 1f64.to_radians(),
            "{name}: bends toward {} deg",
            eq.bend_direction_rad().to_degrees()
        );
        let f = act.weave().fiber_index(name).unwrap();
        assert!(
            eq.fibers[f].strain_change < 0.0,
            "the heated fiber shortens"
        );
        assert!(eq.fibers[f].rm < 1.0, "the heated fiber has transformed");
    }
}

#[test]
fn equilibrium_balances_the_tube() {
    // Recompute the generalised forces at the solution from the kinematics
    // with a different difference step (1e-5 rad, error ~1e-10 relative):
    // dU/dtheta = EI theta/L + sum t_i dl_i/dtheta = 0, dU/dpsi = 0.
    let act = Preset::ThreePair.actuator();
    let m = model(None);
    let t = temps(&act, &[("A2", HOT_C), ("A1", 110.0)]);
    let eq = solve_equilibrium(&act, &m, &t).unwrap();
    assert!(eq.angle_rad() > 0.01);
    let (psi, theta) = (eq.axis_rad(), eq.angle_rad());
    let len = |p: f64, th: f64, f: usize| {
        act.bend(&Bend {
            axis_rad: p,
            angle: BendAngle::Total(th),
        })
        .unwrap()
        .fiber_length_mm(f)
    };
    let h = 1e-5;
    let (mut fiber_moment, mut axis_force, mut scale) = (0.0, 0.0, 0.0);
    for (f, load) in eq.fibers.iter().enumerate() {
        let tension = m.fiber_tension_n(t[f], load.strain);
        assert!((tension - load.tension_n).abs() < 1e-12);
        fiber_moment -= tension * (len(psi, theta + h, f) - len(psi, theta - h, f)) / (2.0 * h);
        axis_force += tension * (len(psi + h, theta, f) - len(psi - h, theta, f)) / (2.0 * h);
        scale += tension * 5.0; // tension times the notch radius: moment scale
    }
    let tube = m.bending_stiffness_n_mm2() * theta / act.length_mm();
    assert!((tube - eq.tube_moment_n_mm).abs() < 1e-12);
    // Bisection to 1e-10 rad leaves a residual ~ slope (< 100 N mm/rad) * 1e-10.
    assert!(
        (fiber_moment - tube).abs() < 1e-6 * scale,
        "{fiber_moment} vs {tube}"
    );
    // psi bisected to 1e-10 rad; the axis force's slope is ~ the moment scale.
    assert!(axis_force.abs() < 1e-6 * scale * theta, "{axis_force}");
}

#[test]
fn stiffer_tube_bends_less_and_a_rigid_one_not_at_all() {
    let act = Preset::TwoPair.actuator();
    let t = temps(&act, &[("A1", HOT_C)]);
    let mut last = f64::INFINITY;
    for ei in [1.0, 10.0, 100.0, 1e3, 1e4, 1e5] {
        let theta = solve_equilibrium(&act, &model(Some(ei)), &t)
            .unwrap()
            .angle_rad();
        assert!(theta < last, "EI {ei}: {theta} not below {last}");
        last = theta;
    }
    // Limit: theta <= t r L / EI (the heated fiber's full pull as a moment,
    // t < 5 N, r = 5 mm, L = 30 mm): below 1e-6 rad for EI = 1e9.
    let theta = solve_equilibrium(&act, &model(Some(1e9)), &t)
        .unwrap()
        .angle_rad();
    assert!(theta < 1e-6, "{theta}");
}

/// One straight axial fiber at radius `r` on 11 disks 3 mm apart.
fn single_fiber(r: f64) -> Actuator {
    BendConfig {
        disks: DisksConfig::Explicit {
            disk: (0..11)
                .map(|i| DiskConfig {
                    height_mm: 3.0 * i as f64,
                    diameter_mm: 2.0 * r,
                    notch_deg: vec![0.0],
                    notch_radius_mm: Some(r),
                })
                .collect(),
        },
        weave: WeaveConfig::Explicit {
            fiber: vec![FiberConfig {
                name: "F".into(),
                notches: vec![0; 11],
            }],
            pairs: vec![],
        },
        backbone: None,
        fibers: None,
    }
    .build()
    .unwrap()
}

#[test]
fn small_angle_hand_calculation() {
    // A straight fiber at radius r on a constant-curvature backbone: segment
    // j (length d_j, bend t_j = theta d_j / L) has the chord between its
    // notches 2 (d_j/t_j - r) sin(t_j/2) = d_j - r t_j + O(t_j^2), so the
    // fiber length is l = L - r theta + O(theta^2) and dl/dtheta = -r.
    // Equilibrium EI theta / L = -t dl/dtheta = t r gives
    //     theta = t r L / EI.
    // With EI = 1e8 N mm^2, t ~ 4 N, r = 5 mm, L = 30 mm: theta ~ 6e-6 rad;
    // the fiber's strain change r theta / L ~ 1e-6 moves its tension by
    // ~ (dsigma/deps < 6e4 MPa) * 1e-6 / 550 MPa < 1.1e-4 relative, and the
    // O(theta) correction to dl/dtheta is ~ theta: tolerance 2e-4.
    let (r, ei) = (5.0, 1e8);
    let act = single_fiber(r);
    let m = model(Some(ei));
    for hot in [AMBIENT_C, 120.0, HOT_C, 200.0] {
        let eq = solve_equilibrium(&act, &m, &[hot]).unwrap();
        let t = m.fiber_tension_n(hot, m.prestrain());
        let hand = t * r * act.length_mm() / ei;
        assert!(
            (eq.angle_rad() / hand - 1.0).abs() < 2e-4,
            "{hot} C: {} vs {hand}",
            eq.angle_rad()
        );
        // Toward the fiber at 0 deg: psi = 90 deg (to the bisection's 1e-6 rad).
        assert!(
            angle_distance(eq.axis_rad(), FRAC_PI_2) < 1e-6,
            "{}",
            eq.axis_rad()
        );
    }
}

#[test]
fn mirror_partner_gives_the_mirrored_bend() {
    // Pair p points at gamma; mirroring in the plane through the backbone
    // perpendicular to gamma maps the in-plane angle a to 2 gamma + 180 - a.
    let act = Preset::ThreePair.actuator();
    let m = model(None);
    for p in 0..3 {
        let gamma = (60.0 * p as f64).to_radians();
        let a =
            solve_equilibrium(&act, &m, &temps(&act, &[(&format!("A{}", p + 1), HOT_C)])).unwrap();
        let b =
            solve_equilibrium(&act, &m, &temps(&act, &[(&format!("B{}", p + 1), HOT_C)])).unwrap();
        // The two solves follow different grids of psi: agreement to the
        // solver's tolerances (1e-10 rad bisection), with margin.
        assert!((a.angle_rad() - b.angle_rad()).abs() < 1e-7, "pair {p}");
        let mirrored = (2.0 * gamma + PI - a.bend_direction_rad()).rem_euclid(TAU);
        assert!(
            angle_distance(b.bend_direction_rad(), mirrored) < 1e-6,
            "pair {p}"
        );
    }
}

#[test]
fn heating_both_fibers_of_a_pair_does_not_bend() {
    // Exactly symmetric axial fibers: the pair's tensions cancel, as do the
    // cold pair's: theta = 0 (to the straight threshold).
    let act = axial(2);
    let eq = solve_equilibrium(
        &act,
        &model(None),
        &temps(&act, &[("A1", HOT_C), ("B1", HOT_C)]),
    )
    .unwrap();
    assert_eq!(eq.angle_rad(), 0.0);
    // Zig-zag preset: each fiber of a pair is the other's mirror image, so
    // any bend must be along the mirror plane; the fibers' skew is small.
    // Compare with one fiber heated: at most 1 % of that bend.
    let act = Preset::TwoPair.actuator();
    let m = model(None);
    let one = solve_equilibrium(&act, &m, &temps(&act, &[("A1", HOT_C)])).unwrap();
    let both = solve_equilibrium(&act, &m, &temps(&act, &[("A1", HOT_C), ("B1", HOT_C)])).unwrap();
    assert!(
        both.angle_rad() <= 0.01 * one.angle_rad(),
        "{} vs {}",
        both.angle_rad(),
        one.angle_rad()
    );
    // Pure contraction: the inextensible backbone cannot shorten, so the
    // heated pair's pull shows as more tension than the cold pair's.
    let a1 = act.weave().fiber_index("A1").unwrap();
    let a2 = act.weave().fiber_index("A2").unwrap();
    assert!(both.fibers[a1].tension_n > both.fibers[a2].tension_n);
}

#[test]
fn bad_backbone_and_fiber_parameters_are_refused_by_name() {
    let base = Preset::TwoPair.config().to_toml_string();
    assert!(!base.contains("backbone"), "presets print as before");
    for (table, needle) in [
        (
            "[backbone]\nyoungs_modulus_mpa = -1.0",
            "backbone.youngs_modulus_mpa = -1 is invalid",
        ),
        (
            "[backbone]\nouter_diameter_mm = 0.0",
            "backbone.outer_diameter_mm = 0 is invalid",
        ),
        (
            "[backbone]\nouter_diameter_mm = 3.0\ninner_diameter_mm = 3.0",
            "backbone.inner_diameter_mm = 3 is invalid",
        ),
        (
            "[backbone]\ninner_diameter_mm = -0.5",
            "backbone.inner_diameter_mm = -0.5 is invalid",
        ),
        (
            "[backbone]\nbending_stiffness_n_mm2 = 0.0",
            "backbone.bending_stiffness_n_mm2 = 0 is invalid",
        ),
        (
            "[fibers]\nprestrain = 2.0",
            "fibers.prestrain = 2 is invalid",
        ),
        (
            "[fibers]\ndiameter_mm = -0.1",
            "fibers.diameter_mm = -0.1 is invalid",
        ),
    ] {
        let cfg = BendConfig::from_toml_str(&format!("{base}\n{table}\n")).unwrap();
        let err = cfg.statics_model().unwrap_err().to_string();
        assert!(err.contains(needle), "{table}: {err}");
        cfg.build().unwrap(); // the geometry itself is still valid
    }
    let err =
        BendConfig::from_toml_str(&format!("{base}\n[backbone]\nmodulus = 3.0\n")).unwrap_err();
    assert!(err.to_string().contains("modulus"), "{err}");
    // A good table is read.
    let cfg = BendConfig::from_toml_str(&format!(
        "{base}\n[backbone]\nbending_stiffness_n_mm2 = 42.0\n"
    ))
    .unwrap();
    assert_eq!(cfg.statics_model().unwrap().bending_stiffness_n_mm2(), 42.0);
    // Temperatures: one per fiber, finite.
    let act = Preset::TwoPair.actuator();
    let m = model(None);
    assert!(
        solve_equilibrium(&act, &m, &[25.0; 3])
            .unwrap_err()
            .to_string()
            .contains("one per fiber (4)")
    );
    let err = solve_equilibrium(&act, &m, &[25.0, f64::NAN, 25.0, 25.0])
        .unwrap_err()
        .to_string();
    assert!(err.contains("\"B1\""), "{err}");
}
