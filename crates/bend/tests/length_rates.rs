//! The exact fiber-length rates (`Actuator::fiber_length_rates_into`:
//! `dl/dtheta` from the disks' rates along the constant-curvature backbone,
//! `dl/dpsi` from the pose turning about +Y) against central differences of
//! the exact lengths (`Actuator::bend`), on the presets, an uneven
//! explicit layout, straight and strongly bent, total and per-segment
//! angles; and the lengths that come with them, bit for bit those of a
//! full pose.
//!
//! Tolerance: a central difference with step `h` is off by
//! `h^2 |l'''| / 6` (truncation) plus `~n eps l / h` (rounding of the
//! lengths). Here `l` is at most ~60 mm and `|l'''|` is of order the
//! actuator length plus the notch radius (a centre on the arc moves
//! laterally as `L (1 - cos theta)/theta`, whose third derivative is at most
//! `L/4`; a notch offset `r` turns, third derivative `r`): under 100 mm/rad^3
//! on these layouts. With `h = 1e-4` the truncation is under `1.7e-7` and
//! the rounding (`~20 * 1.1e-16 * 60 mm / 1e-4`) under `1.4e-9` mm/rad,
//! so the rates must agree to 3e-7 mm/rad, against rates of order the
//! notch radius (mm/rad): a wrong term would show as ~1.

use smact_bend::{
    Actuator, Bend, BendAngle, BendConfig, DiskConfig, DisksConfig, FiberConfig, FiberLengths,
    LengthRates, Preset, WeaveConfig,
};

const H: f64 = 1e-4;
const TOL_MM_PER_RAD: f64 = 3e-7;

/// Unevenly spaced disks, notches at three radii, two fibers that zig-zag.
fn uneven() -> Actuator {
    let heights = [0.0, 2.0, 5.5, 7.0, 11.0, 12.5, 17.0];
    BendConfig {
        disks: DisksConfig::Explicit {
            disk: heights
                .iter()
                .enumerate()
                .map(|(i, &h)| DiskConfig {
                    height_mm: h,
                    diameter_mm: 8.0 + i as f64,
                    notch_deg: vec![10.0, 100.0, 230.0],
                    notch_radius_mm: None,
                })
                .collect(),
        },
        weave: WeaveConfig::Explicit {
            fiber: vec![
                FiberConfig {
                    name: "F".into(),
                    notches: vec![0, 1, 0, 1, 0, 1, 0],
                },
                FiberConfig {
                    name: "G".into(),
                    notches: vec![2, 2, 1, 2, 0, 2, 2],
                },
            ],
            pairs: vec![],
        },
        backbone: None,
        fibers: None,
    }
    .build()
    .unwrap()
}

fn check(act: &Actuator, psi: f64, angle: BendAngle) {
    let theta = angle.value_rad();
    let full = |p: f64, t: f64| {
        act.bend(&Bend {
            axis_rad: p,
            angle: angle.with_value(t),
        })
        .unwrap()
    };
    let bend = Bend {
        axis_rad: psi,
        angle,
    };
    let mut both = FiberLengths::default();
    act.fiber_length_rates_into(&bend, LengthRates::AngleAndAxis, &mut both)
        .unwrap();
    let mut angle_only = FiberLengths::default();
    act.fiber_length_rates_into(&bend, LengthRates::Angle, &mut angle_only)
        .unwrap();
    let at = full(psi, theta);
    let (t_lo, t_hi) = (full(psi, theta - H), full(psi, theta + H));
    let (p_lo, p_hi) = (full(psi - H, theta), full(psi + H, theta));
    for f in 0..at.fiber_count() {
        assert_eq!(both.fiber_length_mm(f), at.fiber_length_mm(f));
        assert_eq!(both.fiber_strain(f), at.fiber_strain(f));
        assert_eq!(angle_only.fiber_length_mm(f), at.fiber_length_mm(f));
        let d_theta = (t_hi.fiber_length_mm(f) - t_lo.fiber_length_mm(f)) / (2.0 * H);
        let d_psi = (p_hi.fiber_length_mm(f) - p_lo.fiber_length_mm(f)) / (2.0 * H);
        let ctx = format!("fiber {f}, psi {psi}, {angle:?}");
        assert!(
            (both.fiber_angle_rate_mm(f) - d_theta).abs() < TOL_MM_PER_RAD,
            "{ctx}: dl/dtheta {} vs {d_theta}",
            both.fiber_angle_rate_mm(f)
        );
        assert!(
            (both.fiber_axis_rate_mm(f) - d_psi).abs() < TOL_MM_PER_RAD,
            "{ctx}: dl/dpsi {} vs {d_psi}",
            both.fiber_axis_rate_mm(f)
        );
        // The same theta rate whether or not psi's is asked too.
        assert_eq!(
            angle_only.fiber_angle_rate_mm(f),
            both.fiber_angle_rate_mm(f)
        );
        assert_eq!(angle_only.fiber_axis_rate_mm(f), 0.0, "not asked");
    }
}

#[test]
fn rates_match_central_differences_of_the_lengths() {
    let acts = [
        Preset::OnePair.actuator(),
        Preset::TwoPair.actuator(),
        Preset::ThreePair.actuator(),
        uneven(),
    ];
    for act in &acts {
        for psi_deg in [0.0, 37.0, 90.0, 200.0, 313.0] {
            let psi = f64::to_radians(psi_deg);
            // Straight (the series branches), small, the statics' range,
            // and strongly bent (the direct branches of the arc rates).
            for theta_deg in [0.0, 0.01, 6.0, 75.0, 170.0] {
                let theta = f64::to_radians(theta_deg);
                check(act, psi, BendAngle::Total(theta));
                check(act, psi, BendAngle::Total(-theta));
                let per_segment = theta / act.segment_count() as f64;
                check(act, psi, BendAngle::PerSegment(per_segment));
            }
        }
    }
}

#[test]
fn plain_lengths_carry_no_rates() {
    let act = Preset::TwoPair.actuator();
    let bend = Bend::from_degrees(30.0, BendAngle::Total(20.0)).unwrap();
    let mut out = FiberLengths::default();
    act.fiber_length_rates_into(&bend, LengthRates::AngleAndAxis, &mut out)
        .unwrap();
    // Reused for plain lengths: the rates of the earlier pose are gone.
    act.fiber_lengths_into(&bend, &mut out).unwrap();
    assert_eq!(out.fiber_angle_rate_mm(0), 0.0);
    assert_eq!(out.fiber_axis_rate_mm(0), 0.0);
}
