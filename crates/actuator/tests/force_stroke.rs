//! Force-stroke relations (Eq. 4.8-4.9) against hand calculations and their
//! invariants: round trips, bounds between the phases, limits, recovery,
//! spring effect and preloading springs.

use approx::assert_relative_eq;
use proptest::prelude::*;
use smact_actuator::{
    ActuatorModel, ActuatorSpec, Drive, Geometry, PRESET_NAMES, Phase, StrainModel,
};
use smact_fiber::Branch;

fn model(name: &str) -> ActuatorModel {
    ActuatorModel::new(&ActuatorSpec::preset(name).unwrap()).unwrap()
}

/// Relative tolerance between two evaluations of the same closed form (rounding only).
const HAND: f64 = 1e-9;

#[test]
fn prototype_force_at_2_5_mm_by_hand() {
    // The closed forms written out here, independently of the crate:
    // D = 16 mm, beta = 120 deg: chord L = 16 sin 60 = sqrt(192) mm; 7 gaps; La = 14 mm.
    // Exact: d = (14 + 2.5)/7, l = sqrt(d^2 + 192), l0 = sqrt(4 + 192) = 14, eps = l/l0 - 1,
    //   sin(alpha) = d/l, F = 2*Nn*sin(alpha)*sigma*s with s = pi*0.05^2 mm^2 (Eq. 4.8).
    // Eq. 4.8 linearised: eps = x*sin(alpha0)/((Ns-1)*l0) = 2.5*(2/14)/(7*14) = 2.5/686.
    let s_area = std::f64::consts::PI * 0.05 * 0.05;
    let d: f64 = 16.5 / 7.0;
    let l = (d * d + 192.0).sqrt();
    let eps = l / 14.0 - 1.0;
    let sin_a = d / l;
    let f_austenite = 12.0 * sin_a * 60000.0 * eps * s_area;
    let sigma_m = 55784.0 * 0.001829 + 15600.0 * (eps - 0.001829);
    let f_martensite = 12.0 * sin_a * sigma_m * s_area;
    let eps_lin = 2.5 / 686.0;
    let f_lin = 12.0 * (2.0 / 14.0) * 60000.0 * eps_lin * s_area;
    // By hand to 4 digits: eps = 0.003962, F_A = 3.757 N, F_M = 2.139 N, F_lin = 2.944 N.
    assert!(
        (f_austenite - 3.757).abs() < 5e-4
            && (f_martensite - 2.139).abs() < 5e-4
            && (f_lin - 2.944).abs() < 5e-4
    );
    let m = model("thesis-prototype");
    let lin = m.with_strain_model(StrainModel::Linear);
    let (a, mt) = (Phase::Fraction(0.0), Phase::Fraction(1.0));
    // Same formulas, different code paths: agreement to rounding.
    assert_relative_eq!(m.strain(2.5), eps, max_relative = HAND);
    assert_relative_eq!(m.force_at(2.5, &a), f_austenite, max_relative = HAND);
    assert_relative_eq!(m.force_at(2.5, &mt), f_martensite, max_relative = HAND);
    assert_relative_eq!(lin.strain(2.5), eps_lin, max_relative = 1e-12);
    assert_relative_eq!(lin.force_at(2.5, &a), f_lin, max_relative = HAND);
    // The thesis: "about 4 N" in Austenite at 2.5 mm. Exact is 6 % under it.
    assert!((m.force_at(2.5, &a) - 4.0).abs() < 0.3);
}

#[test]
fn hot_temperature_is_austenite_and_cold_is_martensite() {
    // Far above Af even under stress (Tg = T - cm*sigma >> Af): Rm -> 0,
    // exp(-0.62*(400 - 0.1*240 - 92.5)) ~ 1e-77. Far below Mf: Rm = 1 on the heating branch.
    for name in PRESET_NAMES {
        let m = model(name);
        let x = 0.02 * m.geometry.length_mm;
        let hot = m.phase(&Drive::heated_to(1000.0)).unwrap();
        let cold = m.phase(&Drive::heated_to(-50.0)).unwrap();
        // The fiber's stress solve stops at |h| <= 1e-9*(1 + sigma_A) MPa:
        // a relative error of a few 1e-9 at these stresses.
        assert_relative_eq!(
            m.force_at(x, &hot),
            m.force_at(x, &Phase::Fraction(0.0)),
            max_relative = 1e-8
        );
        assert_relative_eq!(
            m.force_at(x, &cold),
            m.force_at(x, &Phase::Fraction(1.0)),
            max_relative = 1e-8
        );
    }
}

#[test]
fn rated_force_lies_between_martensite_and_austenite() {
    for name in PRESET_NAMES {
        let m = model(name);
        let rated = m.phase(&Drive::RATED).unwrap();
        for k in 1..=10 {
            let x = 0.005 * k as f64 * m.geometry.length_mm;
            let f = m.force_at(x, &rated);
            let fa = m.force_at(x, &Phase::Fraction(0.0));
            let fm = m.force_at(x, &Phase::Fraction(1.0));
            assert!(
                f >= fm * (1.0 - 1e-9) && f <= fa * (1.0 + 1e-9),
                "{name} {x}: {fm} {f} {fa}"
            );
        }
    }
}

#[test]
fn rated_current_reaches_the_rated_temperature() {
    // Steady state of Eq. 3.1: T = Tinf + C i^2 / a with i = I/(2 Nn).
    let m = model("thesis-prototype");
    let i = m.rated_current_a(10.0).unwrap();
    // 25 + 2120*(i/12)^2/2 = 107.5  =>  i = 12*sqrt(82.5/1060) = 3.34780 A.
    assert_relative_eq!(i, 12.0 * (82.5f64 / 1060.0).sqrt(), max_relative = 1e-12);
    let by_current = m.phase(&Drive::SupplyCurrent(i)).unwrap();
    let rated = m.phase(&Drive::RATED).unwrap();
    assert_relative_eq!(
        m.force_at(2.5, &by_current),
        m.force_at(2.5, &rated),
        max_relative = 1e-9
    );
}

#[test]
fn no_stroke_no_force_and_slack_fibers_pull_nothing() {
    for name in PRESET_NAMES {
        let m = model(name);
        for drive in [Drive::AUSTENITE, Drive::MARTENSITE, Drive::RATED] {
            let ph = m.phase(&drive).unwrap();
            assert_eq!(m.force_at(0.0, &ph), 0.0);
            assert_eq!(m.force_at(-0.5, &ph), 0.0);
        }
    }
}

#[test]
fn linear_stroke_at_force_is_eq_4_9_in_closed_form() {
    // Eq. 4.9 for the prototype in Austenite at 2.944016439 N (the Eq. 4.8
    // force at 2.5 mm above): sigma = F/((12/7) s), eps = sigma/60000,
    // dLa = 7*14*7*eps = 2.5 mm.
    let lin = model("thesis-prototype").with_strain_model(StrainModel::Linear);
    let x = lin
        .stroke_at_force(2.944016439, &Phase::Fraction(0.0))
        .unwrap();
    assert_relative_eq!(x, 2.5, max_relative = 1e-9);
}

#[test]
fn unreachable_and_invalid_inputs_are_errors_not_nan() {
    let m = model("thesis-prototype");
    assert!(m.stroke_at_force(-1.0, &Phase::Fraction(0.0)).is_err());
    assert!(m.stroke_at_force(f64::NAN, &Phase::Fraction(0.0)).is_err());
    // 1e6 N would need more than 50 % fiber strain.
    let e = m
        .stroke_at_force(1e6, &Phase::Fraction(1.0))
        .unwrap_err()
        .to_string();
    assert!(e.contains("50 %"), "{e}");
    assert!(
        m.phase(&Drive::Fraction(1.5))
            .unwrap_err()
            .to_string()
            .contains("rm")
    );
    assert!(m.phase(&Drive::SupplyCurrent(-1.0)).is_err());
    assert!(m.phase(&Drive::heated_to(f64::INFINITY)).is_err());
    // A drive built without its constructor is held to the same ranges:
    // Rm 0 to 1, temperatures -273.15 to 2000 degC, both ends included.
    // The messages written out (not the checker's own output compared with
    // itself).
    let allowed = "is invalid: must be between 0 and 1 (0 = Austenite, 1 = Martensite)";
    assert_eq!(
        m.phase(&Drive::Fraction(1.5)).unwrap_err().to_string(),
        format!("rm = 1.5 {allowed}")
    );
    for (rm, shown) in [(1.5, "1.5"), (f64::NAN, "NaN")] {
        assert_eq!(
            m.spring_back(6.0, rm).unwrap_err().to_string(),
            format!("rm = {shown} {allowed}")
        );
    }
    let e = m.phase(&Drive::heated_to(2000.5)).unwrap_err().to_string();
    assert!(
        e.starts_with("temperature_c = 2000.5 is invalid: must be between -273.15 and 2000 degC"),
        "{e}"
    );
    for t in [-273.15, 2000.0] {
        assert_eq!(
            m.phase(&Drive::heated_to(t)),
            Ok(Phase::Heated {
                temperature_c: t,
                branch: Branch::Heating
            })
        );
    }
}

#[test]
fn a_user_drive_is_checked_against_the_documented_ranges() {
    // Rm from 0 to 1 and temperatures from -273.15 to 2000 degC, both ends
    // included; NaN and infinities are in no range. The error names the
    // field as the caller gave it, the value and the range.
    for rm in [0.0, 0.5, 1.0] {
        assert_eq!(Drive::fraction("rm", rm), Ok(Drive::Fraction(rm)));
    }
    for (rm, shown) in [(1.5, "1.5"), (-0.01, "-0.01"), (f64::NAN, "NaN")] {
        assert_eq!(
            Drive::fraction("--rm", rm).unwrap_err().to_string(),
            format!(
                "--rm = {shown} is invalid: must be between 0 and 1 (0 = Austenite, 1 = Martensite)"
            )
        );
    }
    for t in [-273.15, 20.0, 2000.0] {
        assert_eq!(
            Drive::temperature("temperature_c", t, Branch::Cooling),
            Ok(Drive::Temperature {
                celsius: t,
                branch: Branch::Cooling
            })
        );
    }
    for t in [-273.16, 2000.5, f64::INFINITY, f64::NAN] {
        let e = Drive::temperature("temperature_c", t, Branch::Heating)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("temperature_c = ")
                && e.contains(" is invalid: must be between -273.15 and 2000 degC"),
            "{e}"
        );
    }
}

#[test]
fn preloading_springs_subtract_their_push_by_hand() {
    // 0.5 N/mm per gap, free gap 3 mm: at 2.5 mm the gap is 16.5/7 = 2.357143 mm,
    // push = 0.5*(3 - 2.357143) = 0.3214286 N; at 7 mm the gap is 3 mm: no push.
    let spec = ActuatorSpec {
        spring_rate_n_per_mm: 0.5,
        spring_free_gap_mm: 3.0,
        ..ActuatorSpec::preset("thesis-prototype").unwrap()
    };
    let m = ActuatorModel::new(&spec).unwrap();
    let a = Phase::Fraction(0.0);
    assert_relative_eq!(
        m.spring_force_n(2.5),
        0.5 * (3.0 - 16.5 / 7.0),
        max_relative = 1e-12
    );
    assert_relative_eq!(
        m.force_at(2.5, &a),
        3.757173772 - 0.5 * (3.0 - 16.5 / 7.0),
        max_relative = HAND
    );
    assert_eq!(m.spring_force_n(7.0), 0.0);
    assert_eq!(m.spring_force_n(9.0), 0.0);
    // Preload at rest: 0.5*(3 - 2) = 0.5 N of push with the fibers slack.
    assert_relative_eq!(m.force_at(0.0, &a), -0.5, max_relative = 1e-12);
    // Stroke at zero external force: the fibers balance the preload.
    let x0 = m.stroke_at_force(0.0, &a).unwrap();
    let p = m.point(x0, &a);
    assert!(x0 > 0.0 && (p.fiber_force_n - p.spring_force_n).abs() < 1e-9);
}

#[test]
fn every_force_of_a_trial_geometry_pushes_with_its_own_gap() {
    // The springs of the test above (0.5 N/mm, free gap 3 mm) on a trial
    // geometry 17.5 mm long: its gap at stroke 0 is 17.5/7 = 2.5 mm, push
    // 0.5*(3 - 2.5) = 0.25 N, where the model's own 14 mm gives 0.5*(3 - 2)
    // = 0.5 N. Every force of a geometry (spring push alone, force parts,
    // operating point) reads the trial gap, not the model's.
    let base = ActuatorSpec {
        spring_rate_n_per_mm: 0.5,
        spring_free_gap_mm: 3.0,
        ..ActuatorSpec::preset("thesis-prototype").unwrap()
    };
    let m = ActuatorModel::new(&base).unwrap();
    let g = Geometry::new(&ActuatorSpec {
        length_mm: 17.5,
        ..base.clone()
    })
    .unwrap();
    let a = Phase::Fraction(0.0);
    // 1e-12: one subtraction and one product off the hand value.
    assert_relative_eq!(m.spring_force_n(0.0), 0.5, max_relative = 1e-12);
    assert_relative_eq!(
        m.spring_force_at_geometry(&g, 0.0),
        0.25,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        m.force_parts_at_geometry(&g, 0.0, &a).spring_force_n,
        0.25,
        max_relative = 1e-12
    );
    let p = m.point_at_geometry(&g, 0.0, &a);
    assert_relative_eq!(p.spring_force_n, 0.25, max_relative = 1e-12);
    // Fibers slack at stroke 0: the net force is the push alone.
    assert_relative_eq!(p.force_n, -0.25, max_relative = 1e-12);
    // At stroke 3.5 mm the trial gap is 21/7 = 3 mm: no push.
    assert_eq!(m.spring_force_at_geometry(&g, 3.5), 0.0);
    // Without springs no push at any gap, even a closed one.
    let bare = ActuatorModel::new(&ActuatorSpec::preset("thesis-prototype").unwrap()).unwrap();
    assert_eq!(bare.spring_force_at_geometry(&g, 0.0), 0.0);
}

#[test]
fn a_supply_current_resolves_at_a_trial_geometry_by_its_own_fibers() {
    // The prototype has Nn = 6 (12 fibers in parallel); a trial geometry
    // with Nn = 3 has 6. A 3 A supply current is 0.25 A per fiber on the
    // model's own geometry and 3/6 = 0.5 A on the trial one, so the phase
    // at the trial geometry is the steady temperature at 0.5 A.
    let m = model("thesis-prototype");
    let trial = Geometry::new(&ActuatorSpec {
        notches: 3,
        ..ActuatorSpec::preset("thesis-prototype").unwrap()
    })
    .unwrap();
    let drive = Drive::SupplyCurrent(3.0);
    let heated = |t: f64| Phase::Heated {
        temperature_c: t,
        branch: Branch::Heating,
    };
    assert_eq!(m.fiber_current_at_geometry(&trial, 3.0), 0.5);
    assert_eq!(m.fiber_current_a(3.0), 0.25);
    assert_eq!(
        m.phase_at_geometry(&trial, &drive).unwrap(),
        heated(m.fiber.thermal.steady_state_c(0.5))
    );
    assert_eq!(
        m.phase(&drive).unwrap(),
        heated(m.fiber.thermal.steady_state_c(0.25))
    );
    // The other drives do not read the geometry.
    for d in [Drive::AUSTENITE, Drive::Rated { margin_c: 10.0 }] {
        assert_eq!(
            m.phase_at_geometry(&trial, &d).unwrap(),
            m.phase(&d).unwrap()
        );
    }
    // A bad current is refused at any geometry.
    assert!(
        m.phase_at_geometry(&trial, &Drive::SupplyCurrent(-1.0))
            .is_err()
    );
}

#[test]
fn the_overall_length_of_a_trial_geometry_is_its_own_length() {
    // La + x + one disk thickness (half a disk each end): a 17.5 mm trial
    // stack with 1 mm disks at 2.5 mm stroke is 17.5 + 2.5 + 1 = 21 mm; the
    // model's own 14 mm gives 17.5 mm.
    let base = ActuatorSpec {
        disk_thickness_mm: 1.0,
        ..ActuatorSpec::preset("thesis-prototype").unwrap()
    };
    let m = ActuatorModel::new(&base).unwrap();
    let trial = Geometry::new(&ActuatorSpec {
        length_mm: 17.5,
        ..base.clone()
    })
    .unwrap();
    assert_eq!(m.overall_length_at_geometry(&trial, 2.5), 21.0);
    assert_eq!(m.overall_length_mm(2.5), 17.5);
}

#[test]
fn strain_recover_in_austenite_without_load_recovers_everything() {
    // Pure Austenite at zero stress has zero strain (Eq. 3.10), so the
    // stroke after heating with no load is 0 whatever the pre-stretch.
    let m = model("thesis-prototype");
    let r = m.strain_recover(6.0, 0.0, &Phase::Fraction(0.0)).unwrap();
    assert!(r.hot_stroke_mm.abs() < 1e-9);
    assert!((r.recovered_fraction - 1.0).abs() < 1e-9);
    // Unloaded cold, the actuator springs back to the residual stroke of
    // the spring effect (Eq. 3.15 from the turning point at 6 mm).
    let sb = m.spring_back(6.0, 1.0).unwrap();
    assert!(
        (r.cold_stroke_mm - sb.residual_fiber_stroke_mm).abs() < 1e-6,
        "{} vs {}",
        r.cold_stroke_mm,
        sb.residual_fiber_stroke_mm
    );
}

#[test]
fn strain_recover_under_load_ends_where_the_hot_curve_holds_the_load() {
    // Heated fully under F, the stroke is Eq. 4.9's stroke at F in Austenite
    // (an independent path: root of the force curve, not the fiber state machine).
    let m = model("thesis-prototype");
    for f in [0.5, 1.0, 2.0] {
        let r = m.strain_recover(6.0, f, &Phase::Fraction(0.0)).unwrap();
        let x = m.stroke_at_force(f, &Phase::Fraction(0.0)).unwrap();
        assert!(
            (r.hot_stroke_mm - x).abs() < 1e-7,
            "{f}: {} vs {x}",
            r.hot_stroke_mm
        );
        let hot = m.phase(&Drive::heated_to(1000.0)).unwrap();
        let rt = m.strain_recover(6.0, f, &hot).unwrap();
        assert!(
            (rt.hot_stroke_mm - x).abs() < 1e-6,
            "{f}: {} vs {x}",
            rt.hot_stroke_mm
        );
        // A larger load recovers less.
        assert!(r.recovered_mm > 0.0 && r.hot_rm == 0.0);
    }
    let light = m.strain_recover(6.0, 0.5, &Phase::Fraction(0.0)).unwrap();
    let heavy = m.strain_recover(6.0, 2.0, &Phase::Fraction(0.0)).unwrap();
    assert!(heavy.hot_stroke_mm > light.hot_stroke_mm);
}

#[test]
fn spring_back_is_zero_in_austenite_and_partial_in_martensite() {
    let m = model("thesis-prototype");
    let a = m.spring_back(6.0, 0.0).unwrap();
    assert!(a.residual_fiber_stroke_mm.abs() < 1e-9);
    let mt = m.spring_back(6.0, 1.0).unwrap();
    assert!(mt.residual_fiber_stroke_mm > 0.0 && mt.residual_fiber_stroke_mm < 6.0);
    // The unloading line carries no force at the residual stroke and the
    // loading force at the turning point.
    assert!(
        m.unloading_force_n(mt.residual_fiber_stroke_mm, 6.0, 1.0)
            .abs()
            < 1e-9
    );
    assert_relative_eq!(
        m.unloading_force_n(6.0, 6.0, 1.0),
        m.force_at(6.0, &Phase::Fraction(1.0)),
        max_relative = 1e-12
    );
}

#[test]
fn heating_times_by_hand() {
    // Prototype fiber: C = 2120, a = 2, Tinf = 25; 0.65 A per fiber (7.8 A supply):
    // Tss = 25 + 2120*0.4225/2 = 472.85 C. Unstressed As = 87.5, Af = 97.5:
    // t(As) = ln((472.85-25)/(472.85-87.5))/2 = 0.075116 s; t(Af) = ln(447.85/375.35)/2 = 0.088302 s.
    let m = model("thesis-prototype");
    let h = m.heating_times(7.8, 0.0).unwrap();
    let tss: f64 = 25.0 + 2120.0 * 0.4225 / 2.0;
    let t_as = ((tss - 25.0) / (tss - 87.5)).ln() / 2.0;
    let t_af = ((tss - 25.0) / (tss - 97.5)).ln() / 2.0;
    assert_relative_eq!(h.dead_time_s, t_as, max_relative = 1e-9);
    assert_relative_eq!(h.total_s, t_af, max_relative = 1e-9);
    // Under 100 MPa everything shifts up by cm*sigma = 10 C: longer.
    assert!(m.heating_times(7.8, 100.0).unwrap().total_s > h.total_s);
    // A current too small to reach Af is an error with numbers.
    let e = m.heating_times(1.0, 0.0).unwrap_err().to_string();
    assert!(e.contains("steady temperature"), "{e}");
}

fn drives() -> impl Strategy<Value = Drive> {
    prop_oneof![
        (0.0f64..=1.0).prop_map(Drive::Fraction),
        (20.0f64..250.0).prop_map(Drive::heated_to),
        (60.0f64..120.0).prop_map(|c| Drive::Temperature {
            celsius: c,
            branch: Branch::Cooling
        }),
        (0.0f64..30.0).prop_map(|m| Drive::Rated { margin_c: m }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn stroke_at_force_inverts_force_at(
        preset in 0usize..5, frac in 0.001f64..0.1, drive in drives(), linear in any::<bool>(),
    ) {
        let m = model(PRESET_NAMES[preset]);
        let m = if linear { m.with_strain_model(StrainModel::Linear) } else { m };
        let ph = m.phase(&drive).unwrap();
        let x = frac * m.geometry.length_mm;
        let f = m.force_at(x, &ph);
        prop_assume!(f > 0.0);
        let back = m.stroke_at_force(f, &ph).unwrap();
        // Brent to 1e-13 relative; the stress solve inside carries 1e-9
        // relative error, which the stiff force curve turns into ~1e-9 of x.
        prop_assert!((back - x).abs() <= 1e-7 * x, "{back} vs {x}");
    }

    #[test]
    fn force_grows_with_stroke(preset in 0usize..5, drive in drives()) {
        let m = model(PRESET_NAMES[preset]);
        let ph = m.phase(&drive).unwrap();
        let mut prev = 0.0;
        for k in 1..=30 {
            let x = 0.003 * k as f64 * m.geometry.length_mm;
            let f = m.force_at(x, &ph);
            prop_assert!(f >= prev, "at {x}: {f} < {prev}");
            prev = f;
        }
    }
}

#[test]
fn regression_stress_solve_does_not_stall_on_the_sigmoid() {
    // Found by `force_grows_with_stroke`: at 116.53 C the fiber's Newton
    // iteration jumped between the ends of its bracket and returned an
    // unconverged stress (180.7 MPa instead of 249.65 MPa, found here by
    // bisection of h(sigma) = sigma - stress(eps, Rm(T - cm*sigma))).
    let m = model("microgripper-a");
    let t = 97.5 + 19.031430074666975;
    let x = 0.003 * 17.0 * m.geometry.length_mm;
    let eps = m.strain(x);
    let f = &m.fiber;
    let h = |s: f64| {
        s - f.mech.stress(
            eps,
            f.phase.major(Branch::Heating, t - f.phase.cm_c_per_mpa * s),
        )
    };
    let (mut lo, mut hi) = (0.0, 2000.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if h(mid) > 0.0 { hi = mid } else { lo = mid }
    }
    let (sigma, _) = m.stress_rm(eps, &m.phase(&Drive::heated_to(t)).unwrap());
    // Tolerance: the solver's 1e-9*(1 + sigma_A) MPa, sigma_A ~ 385 MPa.
    assert!((sigma - lo).abs() < 1e-6, "{sigma} vs {lo}");
}
