//! Kinematics and strain of the bending actuator against independent
//! expected values: the thesis's Eq. 5.4-5.5, the exact circular-arc
//! geometry of a fiber (written in cylindrical coordinates about the centre
//! of curvature, a different route from the code's rigid transforms), a
//! hand linearisation for small bends, Eq. 4.3, and symmetries.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use approx::assert_relative_eq;
use nalgebra::Vector3;
use proptest::prelude::*;
use smact_bend::{
    Actuator, Bend, BendAngle, BendConfig, Disk, DisksConfig, FiberAction, Notch, Preset, Weave,
    WeaveConfig, in_plane_direction,
};

/// Regular actuator: `count` disks `spacing` apart, diameter 10 mm, 12
/// notches from `first_notch_deg`, bending pairs with offset `beta_deg`.
fn regular(
    count: usize,
    spacing: f64,
    first_notch_deg: f64,
    pairs: usize,
    beta_deg: f64,
) -> Actuator {
    BendConfig {
        disks: DisksConfig::Regular {
            count,
            spacing_mm: spacing,
            diameter_mm: 10.0,
            notch_count: 12,
            first_notch_deg,
        },
        weave: WeaveConfig::BendingPairs {
            pairs,
            beta_deg,
            first_pair_deg: 0.0,
        },
        backbone: None,
        fibers: None,
    }
    .build()
    .unwrap()
}

fn bend(psi_deg: f64, angle: BendAngle) -> Bend {
    Bend::new(psi_deg.to_radians(), angle).unwrap()
}

#[test]
fn first_disk_centre_follows_eq_5_4_and_5_5() {
    // One segment d = 3 mm bent by theta = 0.3 rad about psi = 90 deg
    // (axis -Z, bending toward +X): Eq. 5.4 x = d(1 - cos t)/t, Eq. 5.5
    // y = d sin(t)/t, z = 0; the disk normal turns onto the arc's tangent
    // (sin t, cos t, 0).
    let act = regular(2, 3.0, 15.0, 1, 30.0);
    let (d, t) = (3.0, 0.3_f64);
    let bent = act.bend(&bend(90.0, BendAngle::PerSegment(t))).unwrap();
    let pose = bent.disk_poses()[1];
    let c = pose.translation.vector;
    // Tolerance: a few ulps of values ~1.
    assert_relative_eq!(c.x, d * (1.0 - t.cos()) / t, epsilon = 1e-14);
    assert_relative_eq!(c.y, d * t.sin() / t, epsilon = 1e-14);
    assert_relative_eq!(c.z, 0.0, epsilon = 1e-14);
    let n = pose.rotation * Vector3::y();
    assert_relative_eq!(n, Vector3::new(t.sin(), t.cos(), 0.0), epsilon = 1e-14);

    // psi = 0: the axis is +X and the actuator bends toward +Z.
    let bent = act.bend(&bend(0.0, BendAngle::PerSegment(t))).unwrap();
    let c = bent.disk_poses()[1].translation.vector;
    assert_relative_eq!(
        c,
        Vector3::new(0.0, d * t.sin() / t, d * (1.0 - t.cos()) / t),
        epsilon = 1e-14
    );
}

#[test]
fn straight_zigzag_segment_has_eq_4_3_length() {
    // Eq. 4.3: l = sqrt(d^2 + L^2), L = D sin(beta/2) (chord between notches
    // beta apart on a disk of diameter D).
    let act = regular(6, 2.5, 15.0, 3, 30.0);
    let expect = (2.5_f64.powi(2) + (10.0 * 15f64.to_radians().sin()).powi(2)).sqrt();
    for f in 0..act.weave().fibers().len() {
        for j in 0..act.segment_count() {
            assert_relative_eq!(act.straight_segment_mm(f, j), expect, epsilon = 1e-13);
        }
        assert_relative_eq!(act.straight_fiber_mm(f), 5.0 * expect, epsilon = 1e-12);
    }
}

#[test]
fn axial_fibers_inside_and_outside_follow_the_arc_formula() {
    // Straight (beta = 0) fibers at r = 5 mm from the backbone, A1 at 0 deg,
    // B1 at 180 deg. Bending toward +X (psi = 90 deg) puts A1 on the inside:
    // both notches sit at radius R - r from the centre of curvature, R = d/t,
    // so the segment is the chord 2 (R - r) sin(t/2); B1 outside: 2 (R + r) sin(t/2).
    let (d, r) = (3.0, 5.0);
    let act = regular(11, d, 0.0, 1, 0.0);
    let (a1, b1) = (
        act.weave().fiber_index("A1").unwrap(),
        act.weave().fiber_index("B1").unwrap(),
    );
    for t in [0.01, 0.1, 0.5, 1.0_f64] {
        let bent = act.bend(&bend(90.0, BendAngle::PerSegment(t))).unwrap();
        let big_r = d / t;
        for j in 0..10 {
            // Tolerance: round-off of lengths ~3 mm.
            // |.|: at t = 1, R = 3 mm < r and the inside notches pass the centre.
            assert_relative_eq!(
                bent.segment_length_mm(a1, j),
                (2.0 * (big_r - r) * (t / 2.0).sin()).abs(),
                epsilon = 1e-12
            );
            assert_relative_eq!(
                bent.segment_length_mm(b1, j),
                2.0 * (big_r + r) * (t / 2.0).sin(),
                epsilon = 1e-12
            );
        }
        assert_eq!(bent.fiber_action(a1), FiberAction::Contracts);
        assert_eq!(bent.fiber_action(b1), FiberAction::Stretched);
    }
    // Small bend: the inside fiber shortens by about r*t per segment. From
    // the chord, dl = -r t - d t^2/24 + O(t^3): relative error d t/(24 r)
    // = 2.5e-5 at t = 1e-3, so 1e-4 is a safe bound.
    let t = 1e-3;
    let bent = act.bend(&bend(90.0, BendAngle::PerSegment(t))).unwrap();
    let dl = bent.segment_length_mm(a1, 0) - d;
    assert_relative_eq!(dl / (-r * t), 1.0, max_relative = 1e-4);
    let dl_out = bent.segment_length_mm(b1, 0) - d;
    assert_relative_eq!(dl_out / (r * t), 1.0, max_relative = 1e-4);
    // Strain relative to the straight length d.
    assert_relative_eq!(bent.segment_strain(a1, 0), dl / d, max_relative = 1e-9);
}

#[test]
fn total_angle_is_shared_by_arc_length() {
    // Uneven disks: Total(theta) is constant curvature, so disk i's normal
    // has turned by theta * h_i / L; PerSegment turns each segment alike.
    let heights = [0.0, 1.0, 3.0, 6.0, 10.0];
    let disks: Vec<Disk> = heights
        .iter()
        .map(|&h| Disk::regular(h, 8.0, 4, 0.0))
        .collect();
    let weave = Weave::counter_rotating_helix(&disks, 1).unwrap();
    let act = Actuator::new(disks, weave).unwrap();
    let theta = 0.8;
    let bent = act.bend(&bend(30.0, BendAngle::Total(theta))).unwrap();
    let axis = in_plane_direction(30f64.to_radians());
    let b = axis.cross(&Vector3::y());
    for (i, h) in heights.iter().enumerate() {
        let turned = theta * h / 10.0;
        let n = bent.disk_poses()[i].rotation * Vector3::y();
        // The normal turns about the axis toward b: cos * Y + sin * b.
        assert_relative_eq!(
            n,
            Vector3::y() * turned.cos() + b * turned.sin(),
            epsilon = 1e-14
        );
    }
    assert_relative_eq!(bent.total_angle_rad(), theta, epsilon = 1e-14);
    let per = act.bend(&bend(30.0, BendAngle::PerSegment(0.2))).unwrap();
    assert_relative_eq!(per.total_angle_rad(), 0.8, epsilon = 1e-14);
    // Constant curvature: every disk centre lies on one circle of radius
    // R = L/theta about the centre of curvature at R*b.
    let centre = b * (10.0 / theta);
    for pose in bent.disk_poses() {
        assert_relative_eq!(
            (pose.translation.vector - centre).norm(),
            10.0 / theta,
            epsilon = 1e-12
        );
    }
}

#[test]
fn backbone_keeps_its_length() {
    // Chord between neighbouring disk centres of an arc of length d bent by
    // t: 2 R sin(t/2) = d sin(t/2)/(t/2). The sampled backbone polyline of
    // a finely divided arc is a little shorter than the arc: each of n
    // pieces loses d_piece * (1 - sinc(t_piece/2)) ~ d t^2/(24 n^3).
    let act = Preset::ThreePair.actuator();
    let t = 0.2;
    let bent = act.bend(&bend(47.0, BendAngle::PerSegment(t))).unwrap();
    let poses = bent.disk_poses();
    for w in poses.windows(2) {
        let chord = (w[1].translation.vector - w[0].translation.vector).norm();
        assert_relative_eq!(chord, 3.0 * (t / 2.0).sin() / (t / 2.0), epsilon = 1e-13);
    }
    let pts = bent.backbone_polyline(50);
    let len: f64 = pts.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
    assert_relative_eq!(len, 30.0, max_relative = 1e-6);
    // The polyline passes through every disk centre.
    for (i, pose) in poses.iter().enumerate() {
        assert_relative_eq!(pts[i * 50].coords, pose.translation.vector, epsilon = 1e-12);
    }
}

#[test]
fn zero_bend_gives_exactly_zero_strain() {
    for preset in Preset::ALL {
        let act = preset.actuator();
        for psi in [0.0, 33.0, 270.0] {
            for angle in [
                BendAngle::Total(0.0),
                BendAngle::PerSegment(0.0),
                BendAngle::Total(-0.0),
            ] {
                let bent = act.bend(&bend(psi, angle)).unwrap();
                assert!(bent.segment_strains().iter().all(|&s| s == 0.0));
                assert!(bent.fiber_strains().iter().all(|&s| s == 0.0));
                assert!(
                    (0..bent.fiber_count()).all(|f| bent.fiber_action(f) == FiberAction::Unchanged)
                );
            }
        }
    }
}

/// First-order strain of a segment for a small bend `t` (hand derivation):
/// notch a at p_a on disk j, notch b at p_b on disk j+1 (local positions),
/// straight vector v0 = d Y + p_b - p_a, length l. For small t the top
/// notch moves by t (d/2 b + u x p_b) = t (d/2 b - (p_b . b) Y), so
/// dl = v0 . dv / l = -t d (p_a + p_b) . b / (2 l), strain = dl / l.
fn first_order_strain_per_rad(act: &Actuator, psi: f64, fiber: usize, seg: usize) -> f64 {
    let f = &act.weave().fibers()[fiber];
    let pa = act.disks()[seg].notches[f.notches[seg]]
        .local_position()
        .coords;
    let pb = act.disks()[seg + 1].notches[f.notches[seg + 1]]
        .local_position()
        .coords;
    let d = act.segment_length_mm(seg);
    let l = act.straight_segment_mm(fiber, seg);
    let b = in_plane_direction(psi - FRAC_PI_2);
    -d * (pa + pb).dot(&b) / (2.0 * l * l)
}

#[test]
fn small_bends_are_linear_and_smooth_through_zero() {
    let act = Preset::ThreePair.actuator();
    let psi = 20f64.to_radians();
    for t in [1e-300, 1e-12, 1e-7, -1e-7] {
        let bent = act
            .bend(&Bend::new(psi, BendAngle::PerSegment(t)).unwrap())
            .unwrap();
        for f in 0..bent.fiber_count() {
            for j in 0..bent.segments_per_fiber() {
                let s = bent.segment_strain(f, j);
                assert!(s.is_finite());
                let lin = first_order_strain_per_rad(&act, psi, f, j) * t;
                // Tolerance: the neglected second-order term, ~t^2 (t <=
                // 1e-7 gives <= 1e-14), plus round-off of (l - l0)/l0 ~ 1e-15.
                assert!(
                    (s - lin).abs() <= 2e-14 + 1e-6 * lin.abs(),
                    "t {t}: {s} vs {lin}"
                );
            }
        }
    }
    // Across the switch of sinc to its series (|x| = 1e-4, at t = 2e-4 for
    // the half angle and 1e-4 for the full) the strain is continuous:
    // its change over a relative step of 1e-9 is ~1e-9 * strain ~ 1e-13.
    for t0 in [1e-4, 2e-4] {
        let s = |t: f64| {
            act.bend(&Bend::new(psi, BendAngle::PerSegment(t)).unwrap())
                .unwrap()
                .segment_strain(0, 0)
        };
        let (below, above) = (s(t0 * (1.0 - 1e-9)), s(t0 * (1.0 + 1e-9)));
        assert!(
            (below - above).abs() < 1e-15 + 1e-8 * below.abs(),
            "{below} {above}"
        );
    }
}

/// Segment length from the exact arc geometry in cylindrical coordinates
/// about the centre of curvature (an independent route): a point with
/// component rho toward the centre of curvature and zeta along the axis
/// sits at radius R - rho; the two disks are t apart in angle, so
/// l^2 = (R - rho_a)^2 + (R - rho_b)^2 - 2 (R - rho_a)(R - rho_b) cos t + (zeta_b - zeta_a)^2.
fn arc_segment_length(act: &Actuator, psi: f64, t: f64, fiber: usize, seg: usize) -> f64 {
    let f = &act.weave().fibers()[fiber];
    let pa = act.disks()[seg].notches[f.notches[seg]]
        .local_position()
        .coords;
    let pb = act.disks()[seg + 1].notches[f.notches[seg + 1]]
        .local_position()
        .coords;
    let u = in_plane_direction(psi);
    let b = in_plane_direction(psi - FRAC_PI_2);
    let big_r = act.segment_length_mm(seg) / t;
    let (ra, rb) = (big_r - pa.dot(&b), big_r - pb.dot(&b));
    (ra * ra + rb * rb - 2.0 * ra * rb * t.cos() + (pb.dot(&u) - pa.dot(&u)).powi(2)).sqrt()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn every_segment_matches_the_arc_geometry(psi_deg in 0.0..360.0f64, t in prop_oneof![-1.0..-0.02f64, 0.02..1.0f64]) {
        let act = Preset::ThreePair.actuator();
        let psi = psi_deg.to_radians();
        let bent = act.bend(&Bend::new(psi, BendAngle::PerSegment(t)).unwrap()).unwrap();
        for f in 0..bent.fiber_count() {
            for j in 0..bent.segments_per_fiber() {
                // Tolerance: the formula loses ~R^2 * eps / l ~ (3/0.02)^2 * 1e-16 / 4
                // ~ 1e-12 mm at the smallest |t| to cancellation.
                let expect = arc_segment_length(&act, psi, t, f, j);
                prop_assert!((bent.segment_length_mm(f, j) - expect).abs() < 1e-10,
                    "fiber {f} seg {j}: {} vs {expect}", bent.segment_length_mm(f, j));
            }
        }
    }

    #[test]
    fn rigid_motion_keeps_distances_within_each_disk(
        psi in 0.0..TAU,
        t in -1.5..1.5f64,
        angles in proptest::collection::vec(0.0..TAU, 3..7),
        radii in proptest::collection::vec(0.5..8.0f64, 7),
        gaps in proptest::collection::vec(0.3..4.0f64, 4),
    ) {
        // Random explicit disks (any notch angles and radii, uneven spacing).
        let mut h = 0.0;
        let mut disks = Vec::new();
        for (i, gap) in std::iter::once(0.0).chain(gaps.iter().copied()).enumerate() {
            h += gap;
            let notches = angles.iter().enumerate().map(|(k, &a)| Notch {
                angle_rad: a + 0.1 * i as f64,
                radius_mm: radii[k],
            }).collect();
            disks.push(Disk { height_mm: h, diameter_mm: 16.0, notches });
        }
        let weave = Weave::new(vec![], vec![]).unwrap();
        let act = Actuator::new(disks, weave).unwrap();
        let bent = act.bend(&Bend::new(psi, BendAngle::Total(t)).unwrap()).unwrap();
        for (i, disk) in act.disks().iter().enumerate() {
            let centre = nalgebra::Point3::from(bent.disk_poses()[i].translation.vector);
            for a in 0..disk.notches.len() {
                let pa = bent.notch_position(i, a);
                // Distance to the centre is the notch radius.
                prop_assert!(((pa - centre).norm() - disk.notches[a].radius_mm).abs() < 1e-12);
                for b in 0..a {
                    let pb = bent.notch_position(i, b);
                    let straight = (act.straight_notch_position(i, a) - act.straight_notch_position(i, b)).norm();
                    // Tolerance: round-off of coordinates ~10 mm.
                    prop_assert!(((pa - pb).norm() - straight).abs() < 1e-12);
                }
            }
        }
    }

    #[test]
    fn mirror_partners_swap_under_the_mirrored_bend(psi_deg in 0.0..360.0f64, t in -0.5..0.5f64) {
        // B_n is A_n mirrored in the plane perpendicular to gamma_n; the
        // mirror carries the bend about psi to the bend about 2 gamma - psi
        // (same theta), so strain_A(psi) = strain_B(2 gamma - psi), segment by segment.
        for preset in Preset::ALL {
            let act = preset.actuator();
            let pairs = act.weave().pairs().len();
            for (p, &(a, b)) in act.weave().pairs().iter().enumerate() {
                let gamma = 180.0 * p as f64 / pairs as f64;
                let here = act.bend(&bend(psi_deg, BendAngle::PerSegment(t))).unwrap();
                let there = act.bend(&bend(2.0 * gamma - psi_deg, BendAngle::PerSegment(t))).unwrap();
                for j in 0..here.segments_per_fiber() {
                    // Tolerance: round-off of strains ~1e-15 relative to lengths.
                    prop_assert!((here.segment_strain(a, j) - there.segment_strain(b, j)).abs() < 1e-13);
                    prop_assert!((here.segment_strain(b, j) - there.segment_strain(a, j)).abs() < 1e-13);
                }
            }
        }
    }

    #[test]
    fn pairs_swap_at_psi_and_psi_plus_180(psi_deg in 0.0..360.0f64, t in -0.5..0.5f64) {
        // A half turn about the backbone maps the bend about psi to the bend
        // about psi + 180 and A_n (a -> b zig-zag at gamma) to the zig-zag at
        // gamma + 180 with the same phase; B_n is that zig-zag with the
        // phase swapped (b + 180 -> a + 180). A constant-curvature segment is
        // symmetric in the plane bisecting it, which swaps its two disks, so
        // a segment a -> b is as long as b -> a: the phase does not matter
        // and the partners swap exactly, segment by segment, for every psi.
        let axial = regular(8, 3.0, 0.0, 3, 0.0);
        for act in [Preset::OnePair.actuator(), Preset::ThreePair.actuator(), axial] {
            let here = act.bend(&bend(psi_deg, BendAngle::Total(t))).unwrap();
            let there = act.bend(&bend(psi_deg + 180.0, BendAngle::Total(t))).unwrap();
            for &(a, b) in act.weave().pairs() {
                for j in 0..here.segments_per_fiber() {
                    prop_assert!((here.segment_strain(a, j) - there.segment_strain(b, j)).abs() < 1e-13);
                    prop_assert!((here.segment_strain(b, j) - there.segment_strain(a, j)).abs() < 1e-13);
                }
            }
        }
    }

    #[test]
    fn negative_angle_is_the_opposite_axis(psi_deg in 0.0..360.0f64, t in -1.0..1.0f64) {
        let act = Preset::TwoPair.actuator();
        let a = act.bend(&bend(psi_deg, BendAngle::Total(-t))).unwrap();
        let b = act.bend(&bend(psi_deg + 180.0, BendAngle::Total(t))).unwrap();
        let c = act.bend(&bend(psi_deg + 360.0, BendAngle::Total(-t))).unwrap();
        for (k, p) in a.notch_positions().iter().enumerate() {
            prop_assert!((p - b.notch_positions()[k]).norm() < 1e-12);
            prop_assert!((p - c.notch_positions()[k]).norm() < 1e-12);
        }
    }
}

#[test]
fn bending_toward_a_fiber_shortens_it_and_stretches_its_partner() {
    // Fiber A_n sits at gamma = 60 n deg; bending toward it means the bend
    // direction psi - 90 deg is gamma.
    let act = Preset::ThreePair.actuator();
    for (p, &(a, b)) in act.weave().pairs().iter().enumerate() {
        let gamma = 60.0 * p as f64;
        let toward_a = act
            .bend(&bend(gamma + 90.0, BendAngle::Total(0.3)))
            .unwrap();
        assert_eq!(toward_a.fiber_action(a), FiberAction::Contracts);
        assert_eq!(toward_a.fiber_action(b), FiberAction::Stretched);
        // A is the most shortened fiber of all.
        let min = toward_a
            .fiber_strains()
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
        assert_eq!(toward_a.fiber_strain(a), min);
    }
}

#[test]
fn helix_pairs_are_mirror_images_through_their_start_notch() {
    // cw{k} and ccw{k} are mirrored in the plane through notch k (angle
    // phi_k): alpha -> 2 phi_k - alpha, which maps the bend about psi to the
    // bend about 2 phi_k + 180 - psi.
    let disks: Vec<Disk> = (0..8)
        .map(|i| Disk::regular(2.0 * i as f64, 16.0, 6, 0.0))
        .collect();
    let act = Actuator::new(
        disks.clone(),
        Weave::counter_rotating_helix(&disks, 1).unwrap(),
    )
    .unwrap();
    // Eq. 4.3 with beta = 60 deg.
    let l = (4.0_f64 + (16.0 * 30f64.to_radians().sin()).powi(2)).sqrt();
    assert_relative_eq!(act.straight_segment_mm(3, 2), l, epsilon = 1e-13);
    let psi = 17.0;
    for (k, &(cw, ccw)) in act.weave().pairs().iter().enumerate() {
        let phi = 60.0 * k as f64;
        let here = act.bend(&bend(psi, BendAngle::Total(0.4))).unwrap();
        let there = act
            .bend(&bend(2.0 * phi + 180.0 - psi, BendAngle::Total(0.4)))
            .unwrap();
        assert_relative_eq!(
            here.fiber_strain(cw),
            there.fiber_strain(ccw),
            epsilon = 1e-13
        );
    }
}

#[test]
fn per_segment_limit_is_enforced() {
    let act = Preset::OnePair.actuator();
    let err = act
        .bend(&bend(0.0, BendAngle::PerSegment(PI + 0.1)))
        .unwrap_err();
    assert!(err.to_string().contains("segment 0"), "{err}");
    assert!(Bend::new(f64::NAN, BendAngle::Total(0.1)).is_err());
    assert!(Bend::new(0.0, BendAngle::Total(f64::INFINITY)).is_err());
}

#[test]
fn reused_buffers_give_the_same_answer() {
    let act = Preset::ThreePair.actuator();
    let other = regular(4, 2.0, 0.0, 1, 0.0);
    let mut work = other.bend(&bend(10.0, BendAngle::Total(0.3))).unwrap();
    let b = bend(123.0, BendAngle::Total(0.7));
    act.bend_into(&b, &mut work).unwrap();
    let fresh = act.bend(&b).unwrap();
    assert_eq!(work.segment_strains(), fresh.segment_strains());
    assert_eq!(work.notch_positions(), fresh.notch_positions());
}
