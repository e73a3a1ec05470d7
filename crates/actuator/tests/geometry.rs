//! Geometry of every preset against hand calculations (Eq. 4.1-4.7), the
//! derived figures, and invariants of the exact and linearised strain.

use approx::assert_relative_eq;
use proptest::prelude::*;
use smact_actuator::{ActuatorModel, ActuatorSpec, Geometry, PRESET_NAMES, StrainModel};

/// Relative tolerance for closed-form values that are a few flops from
/// their inputs: a few ulps of rounding, well below any modelling effect.
const TIGHT: f64 = 1e-12;
/// Relative tolerance for the 10-digit literals of the hand calculations below.
const HAND: f64 = 1e-9;

fn geometry(name: &str) -> Geometry {
    Geometry::new(&ActuatorSpec::preset(name).unwrap()).unwrap()
}

#[test]
fn thesis_prototype_geometry_by_hand() {
    // D = 16, beta = 120, La = 14, Ns = 8, Nn = 6:
    // d0 = 14/7 = 2; L = 16 sin 60 = 8 sqrt 3 = 13.85640646, L^2 = 192;
    // l0 = sqrt(4 + 192) = 14; sin(alpha0) = 2/14 = 1/7; alpha0 = asin(1/7) = 8.213210702 deg;
    // factor 2*6/7 = 1.714285714; gain l0/d0 = 7.
    let g = geometry("thesis-prototype");
    assert_relative_eq!(g.spacing0_mm, 2.0, max_relative = TIGHT);
    assert_relative_eq!(g.chord_mm, 8.0 * 3f64.sqrt(), max_relative = TIGHT);
    assert_relative_eq!(g.segment0_mm, 14.0, max_relative = TIGHT);
    assert_relative_eq!(g.sin_alpha(0.0), 1.0 / 7.0, max_relative = TIGHT);
    assert_relative_eq!(g.alpha_deg(0.0), 8.213210702, max_relative = HAND);
    assert_relative_eq!(g.factor(0.0), 12.0 / 7.0, max_relative = TIGHT);
    assert_relative_eq!(g.gain(0.0), 7.0, max_relative = TIGHT);
    assert_eq!(g.fibers(), 12);
}

#[test]
fn microgripper_a_geometry_by_hand() {
    // D = 5, beta = 90, La = 5.3, Ns = 5, Nn = 4: d0 = 5.3/4 = 1.325;
    // L = 5 sin 45 = 3.535533906; l0 = sqrt(1.755625 + 12.5) = 3.775662194;
    // sin(alpha0) = 0.3509318186; alpha0 = 20.54431989 deg; factor 8 sin = 2.807454549; gain 2.849556373.
    let g = geometry("microgripper-a");
    assert_relative_eq!(g.spacing0_mm, 1.325, max_relative = TIGHT);
    assert_relative_eq!(g.chord_mm, 3.535533906, max_relative = HAND);
    assert_relative_eq!(g.segment0_mm, 3.775662194, max_relative = HAND);
    assert_relative_eq!(g.alpha_deg(0.0), 20.54431989, max_relative = HAND);
    assert_relative_eq!(g.factor(0.0), 2.807454549, max_relative = HAND);
    assert_relative_eq!(g.gain(0.0), 2.849556373, max_relative = HAND);
}

#[test]
fn microgripper_b_geometry_by_hand() {
    // D = 5, beta = 108, La = 5.3, Ns = 3, Nn = 5: d0 = 2.65; L = 5 sin 54 = 4.045084972;
    // l0 = sqrt(7.0225 + 16.36271243) = 4.83582593; sin(alpha0) = 0.5479932566,
    // alpha0 = 33.22945062 deg; factor 10 sin = 5.479932566; gain 1.824839974.
    let g = geometry("microgripper-b");
    assert_relative_eq!(g.spacing0_mm, 2.65, max_relative = TIGHT);
    assert_relative_eq!(g.chord_mm, 4.045084972, max_relative = HAND);
    assert_relative_eq!(g.segment0_mm, 4.83582593, max_relative = HAND);
    assert_relative_eq!(g.alpha_deg(0.0), 33.22945062, max_relative = HAND);
    assert_relative_eq!(g.factor(0.0), 5.479932566, max_relative = HAND);
    assert_relative_eq!(g.gain(0.0), 1.824839974, max_relative = HAND);
}

#[test]
fn muscle_geometry_by_hand_and_the_thesis_gain() {
    // D = 14, beta = 90, La = 103.6, Ns = 35, Nn = 24: d0 = 103.6/34 = 3.047058824;
    // L = 14 sin 45 = 9.899494937; l0 = sqrt(9.284567 + 98) = 10.35782639;
    // alpha0 = 17.10833523 deg; factor 48 sin = 14.12060968; gain 3.399286652.
    for name in ["muscle-100um", "muscle-200um"] {
        let g = geometry(name);
        assert_relative_eq!(g.spacing0_mm, 3.047058824, max_relative = HAND);
        assert_relative_eq!(g.chord_mm, 9.899494937, max_relative = HAND);
        assert_relative_eq!(g.segment0_mm, 10.35782639, max_relative = HAND);
        assert_relative_eq!(g.alpha_deg(0.0), 17.10833523, max_relative = HAND);
        assert_relative_eq!(g.factor(0.0), 14.12060968, max_relative = HAND);
        // The thesis's stated gain 3.4 (La was rounded to 0.1 mm: 3.3993).
        assert!((g.gain(0.0) - 3.4).abs() < 1e-3);
    }
}

#[test]
fn preset_lengths_follow_their_stated_rules() {
    // Microgripper B: Eq. 4.8 strain at 0.3 mm is the thesis's 1.7 %
    // (La = 5.30 was rounded to 0.01 mm from 5.3015: strain within 0.01 %).
    let b = geometry("microgripper-b");
    assert!(
        (b.strain_linear(0.3) - 0.017).abs() < 1e-4,
        "{}",
        b.strain_linear(0.3)
    );
    // And design A of the same length stays under the stated 1 %.
    let a = geometry("microgripper-a");
    assert!(a.strain(0.3) < 0.01 && a.strain_linear(0.3) < 0.01);
    // Muscle: 25 mm stroke gives about 2 % strain (Eq. 4.8: 2.088 %, by hand
    // 25*0.29418/(34*10.3578) = 0.020884).
    let m = geometry("muscle-100um");
    assert_relative_eq!(m.strain_linear(25.0), 0.020883566777, max_relative = HAND);
    // Every preset fits its envelope diameter with D = envelope - 1 mm.
    for (name, env) in [
        ("thesis-prototype", 17.0),
        ("microgripper-a", 6.0),
        ("muscle-100um", 15.0),
    ] {
        assert_eq!(
            ActuatorSpec::preset(name).unwrap().disk_diameter_mm,
            env - 1.0
        );
    }
}

#[test]
fn derived_figures_of_the_prototype_by_hand() {
    // 12 fibers x 7 gaps x 14 mm = 1176 mm of wire; one fiber 98 mm of
    // 118 ohm/m = 11.564 ohm, 12 in parallel 0.963667 ohm.
    // Fibers: 6500 kg/m^3 * (pi*0.05^2 mm^2) * 1176 mm = 0.0600358 g; disks 8*0.63 = 5.04 g.
    let m = ActuatorModel::new(&ActuatorSpec::preset("thesis-prototype").unwrap()).unwrap();
    assert_relative_eq!(m.wire_length_mm(), 1176.0, max_relative = TIGHT);
    assert_relative_eq!(m.fiber_resistance_ohm(), 11.564, max_relative = TIGHT);
    assert_relative_eq!(m.resistance_ohm(), 11.564 / 12.0, max_relative = TIGHT);
    let mass = m.mass();
    assert_relative_eq!(
        mass.fibers_g,
        6500.0 * std::f64::consts::PI * 0.0025 * 1176.0 * 1e-6,
        max_relative = TIGHT
    );
    assert_relative_eq!(mass.disks_g, 5.04, max_relative = TIGHT);
    assert_relative_eq!(
        mass.total_g,
        mass.fibers_g + mass.disks_g + mass.springs_g,
        max_relative = TIGHT
    );
    // The thesis's 7.8 A into 12 parallel fibers: 0.65 A each.
    assert_relative_eq!(m.fiber_current_a(7.8), 0.65, max_relative = TIGHT);
}

#[test]
fn linear_strain_is_the_first_order_term_of_the_exact_one() {
    // For every preset, exact/linear - 1 shrinks linearly with the stroke:
    // halving x halves the gap (to within 2 % of it at these small strokes).
    for name in PRESET_NAMES {
        let g = geometry(name);
        let x = 0.01 * g.length_mm;
        let gap = |x: f64| g.strain(x) / g.strain_linear(x) - 1.0;
        let ratio = gap(x) / gap(x / 2.0);
        assert!((ratio - 2.0).abs() < 0.04, "{name}: {ratio}");
    }
}

#[test]
fn instantaneous_gain_grows_as_the_actuator_contracts() {
    // Eq. 4.7's remark: the gain 1/sin(alpha) is largest fully contracted.
    for name in PRESET_NAMES {
        let g = geometry(name);
        let mut prev = g.gain(0.0);
        for k in 1..=20 {
            let x = 0.05 * k as f64 * g.length_mm;
            assert!(g.gain(x) < prev, "{name} at {x}");
            prev = g.gain(x);
        }
    }
}

#[test]
fn every_preset_validates_and_round_trips_through_toml() {
    for name in PRESET_NAMES {
        let p = ActuatorSpec::preset(name).unwrap();
        p.validate().unwrap();
        assert_eq!(ActuatorSpec::from_toml_str(&p.to_toml_string()).unwrap(), p);
    }
}

#[test]
fn a_zero_offset_angle_is_a_bundle_of_straight_wires() {
    // beta = 0: chord 0, so every segment is the disk spacing and the 2*Nn
    // fibers are straight wires of length La in parallel: strain x/La,
    // factor 2*Nn (sin(alpha) = 1), gain 1, force 2*Nn*sigma*A.
    let spec = ActuatorSpec {
        offset_angle_deg: 0.0,
        notches: 1,
        disks: 2,
        length_mm: 100.0,
        ..ActuatorSpec::preset("thesis-prototype").unwrap()
    };
    spec.validate().unwrap();
    let g = Geometry::new(&spec).unwrap();
    assert_eq!(g.chord_mm, 0.0);
    assert_eq!(g.fibers(), 2);
    for x in [0.0, 1.0, 4.0] {
        // x/100 in floating point: (100 + x)/100 - 1 rounds within 2 ulp of 1.
        assert!((g.strain(x) - x / 100.0).abs() <= 4.0 * f64::EPSILON, "{x}");
        assert_eq!(g.factor(x), 2.0);
        assert_eq!(g.gain(x), 1.0);
        assert_eq!(g.strain_rate(x), 1.0 / 100.0);
        // 200 MPa on two wires of 0.01 mm^2 pulls 4 N.
        assert_eq!(g.force_n(x, 200.0, 0.01), 4.0);
    }
    assert_eq!(g.stroke_for_strain(0.04), Some(4.0));
    assert_eq!(g.fiber_length_mm(), 100.0);
    assert_eq!(g.total_wire_mm(), 200.0);
}

#[test]
fn wires_count_a_straight_actuators_fibers_and_only_its() {
    let straight = ActuatorSpec {
        offset_angle_deg: 0.0,
        wires: Some(1),
        disks: 2,
        length_mm: 100.0,
        ..ActuatorSpec::preset("thesis-prototype").unwrap()
    };
    let m = ActuatorModel::new(&straight).unwrap();
    let g = m.geometry;
    // One wire: factor 1, so the force is sigma*A; the whole supply current
    // runs through it; its resistance is the wire's, 118 ohm/m x 0.1 m.
    assert_eq!((g.fibers(), g.factor(2.0)), (1, 1.0));
    assert_eq!(g.force_n(2.0, 300.0, 0.02), 6.0);
    assert_relative_eq!(m.resistance_ohm(), 11.8, max_relative = 1e-12);
    // Written out and read back, the count stays; a woven spec writes none.
    let text = straight.to_toml_string();
    assert!(text.contains("wires = 1"), "{text}");
    assert_eq!(ActuatorSpec::from_toml_str(&text).unwrap(), straight);
    let woven = ActuatorSpec::preset("thesis-prototype").unwrap();
    assert!(!woven.to_toml_string().contains("wires"));
    // A woven actuator has 2 x notches fibers: wires there is refused, by
    // name, as is a count outside 1..=2000.
    for (spec, needle) in [
        (
            ActuatorSpec {
                wires: Some(3),
                ..woven.clone()
            },
            "wires = 3 is invalid: counts the wires of a straight actuator only",
        ),
        (
            ActuatorSpec {
                wires: Some(0),
                ..straight.clone()
            },
            "wires = 0 is invalid",
        ),
    ] {
        let e = spec.validate().unwrap_err().to_string();
        assert!(e.contains(needle), "{e}");
    }
}

#[test]
fn bad_specs_name_the_field() {
    let base = ActuatorSpec::preset("thesis-prototype").unwrap();
    let cases: Vec<(ActuatorSpec, &str)> = vec![
        (
            ActuatorSpec {
                disks: 1,
                ..base.clone()
            },
            "disks",
        ),
        (
            ActuatorSpec {
                notches: 0,
                ..base.clone()
            },
            "notches",
        ),
        (
            ActuatorSpec {
                offset_angle_deg: 360.0,
                ..base.clone()
            },
            "offset_angle_deg",
        ),
        (
            ActuatorSpec {
                offset_angle_deg: -1.0,
                ..base.clone()
            },
            "offset_angle_deg",
        ),
        (
            ActuatorSpec {
                length_mm: -1.0,
                ..base.clone()
            },
            "length_mm",
        ),
        (
            ActuatorSpec {
                disk_diameter_mm: f64::NAN,
                ..base.clone()
            },
            "disk_diameter_mm",
        ),
        (
            ActuatorSpec {
                fiber_diameter_mm: 20.0,
                ..base.clone()
            },
            "fiber_diameter_mm",
        ),
        (
            ActuatorSpec {
                max_fiber_strain: 0.08,
                ..base.clone()
            },
            "max_fiber_strain",
        ),
        (
            ActuatorSpec {
                spring_rate_n_per_mm: 1.0,
                spring_free_gap_mm: 1.5,
                ..base.clone()
            },
            "spring_free_gap_mm",
        ),
    ];
    for (spec, field) in cases {
        let e = spec.validate().unwrap_err().to_string();
        assert!(e.contains(field), "{field}: {e}");
    }
    // The spring rule joins four fields and names them all: the prototype's
    // gap is La/(Ns-1) = 14 mm / 7 = 2 mm.
    let e = ActuatorSpec {
        spring_rate_n_per_mm: 1.0,
        spring_free_gap_mm: 1.5,
        ..base.clone()
    }
    .validate()
    .unwrap_err()
    .to_string();
    assert_eq!(
        e,
        "spring_free_gap_mm = 1.5 is invalid: must exceed the contracted disk gap La/(Ns-1) = \
         length_mm / (disks - 1) = 2 mm while springs are fitted (spring_rate_n_per_mm = 1), \
         or the springs would not preload the fibers"
    );
    assert!(
        ActuatorSpec::preset("nope")
            .unwrap_err()
            .to_string()
            .contains("thesis-prototype")
    );
    let unknown = base.to_toml_string() + "\nbogus_key = 1\n";
    assert!(
        ActuatorSpec::from_toml_str(&unknown)
            .unwrap_err()
            .to_string()
            .contains("bogus_key")
    );
}

#[test]
fn fitted_thermal_constants_follow_eq_3_3_to_another_diameter() {
    // C ~ 1/d^4 and a ~ 1/d: 2120/16 = 132.5 and 2.0/2 = 1.0 for 200 um.
    let m = ActuatorModel::new(&ActuatorSpec::preset("muscle-200um").unwrap()).unwrap();
    assert_relative_eq!(m.fiber.thermal.c, 132.5, max_relative = TIGHT);
    assert_relative_eq!(m.fiber.thermal.a, 1.0, max_relative = TIGHT);
    // Resistance per metre scales with 1/d^2: 118/4.
    assert_relative_eq!(m.alloy.resistance_ohm_per_m, 29.5, max_relative = TIGHT);
}

proptest! {
    #[test]
    fn stroke_for_strain_inverts_strain(
        la in 1.0f64..200.0, d in 1.0f64..40.0, beta in 5.0f64..355.0, ns in 2u32..60, x in 0.0f64..30.0,
    ) {
        let g = Geometry::from_parts(6, ns, la, d, beta);
        for model in [StrainModel::Exact, StrainModel::Linear] {
            let eps = g.strain_in(model, x);
            let back = g.stroke_for_strain_in(model, eps).unwrap();
            // Relative to the actuator's size: the inverse is a sqrt and a
            // subtraction of La, so cancellation costs a few ulps of La.
            prop_assert!((back - x).abs() <= 1e-9 * (la + x), "{model:?}: {back} vs {x}");
        }
    }

    #[test]
    fn strain_rate_is_the_derivative_of_strain(
        la in 1.0f64..200.0, d in 1.0f64..40.0, beta in 5.0f64..355.0, ns in 2u32..60, x in 0.0f64..30.0,
    ) {
        let g = Geometry::from_parts(6, ns, la, d, beta);
        let h = 1e-5 * (la + x);
        let fd = (g.strain(x + h) - g.strain(x - h)) / (2.0 * h);
        // Central difference error O(h^2) plus rounding eps/h ~ 1e-11/h.
        prop_assert!((fd - g.strain_rate(x)).abs() <= 1e-6 * g.strain_rate(x).abs() + 1e-9);
    }
}
