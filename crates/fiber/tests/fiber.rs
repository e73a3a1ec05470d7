//! Integration tests of the fiber model against hand calculations from the
//! thesis's equations and Appendix A, and physical invariants.

use approx::assert_relative_eq;
use proptest::prelude::*;
use smact_fiber::{
    Branch, FiberError, FiberModel, Material, MechMemory, PhaseModel, StressStrain, ThermalModel,
    design,
};

fn niti() -> Material {
    Material::thesis_niti()
}

// ---------------------------------------------------------------- thermal

#[test]
fn thermal_constants_from_appendix_a() {
    // Eq. 3.3 per metre of 100 um fiber (docs/MODEL.md (errata) erratum 5):
    // s = pi*(1e-4)^2/4 = 7.853982e-9 m^2; rho*Cp*s = 6500*553*7.853982e-9 = 2.823094e-2 J/(C m)
    // C = 118 / 2.823094e-2 = 4179.8;  a = 59*pi*1e-4 / 2.823094e-2 = 1.853540e-2/2.823094e-2 = 0.65656
    let t = ThermalModel::from_material(&niti());
    assert_relative_eq!(t.c, 4179.8, max_relative = 1e-4); // 4 digits of the hand calculation
    assert_relative_eq!(t.a, 0.65656, max_relative = 1e-4);
}

#[test]
fn fitted_constants_are_used_when_given() {
    let t = ThermalModel::from_material(&Material::thesis_niti_fitted());
    assert_eq!((t.c, t.a), (2120.0, 2.0));
}

#[test]
fn step_response_matches_closed_form_for_any_step() {
    // Closed form of Eq. 3.1 from ambient: T(t) = Tinf + C i^2/a (1 - exp(-a t)).
    let t = ThermalModel::linear(4180.0, 0.657, 25.0);
    let i = 0.8;
    let closed = |time: f64| 25.0 + 4180.0 * i * i / 0.657 * (1.0 - (-0.657 * time).exp());
    for n in [1, 7, 100, 5000] {
        let dt = 0.3 / n as f64;
        let mut temp = 25.0;
        for _ in 0..n {
            temp = t.step(temp, i, dt);
        }
        // Exact integration: only rounding separates the two, about one ulp per
        // step (5000 steps x 2.2e-16 = 1.1e-12), so 1e-11 leaves a margin.
        assert_relative_eq!(temp, closed(0.3), max_relative = 1e-11);
    }
}

#[test]
fn pulse_then_cooling_matches_piecewise_closed_form() {
    // 50 ms at 1.1 A then 150 ms at 0 A (Fig. 3.2's pulse on the 100 um fiber).
    let t = ThermalModel::from_material(&niti());
    let t_ss = 25.0 + t.c * 1.21 / t.a;
    let t_end_pulse = t_ss + (25.0 - t_ss) * (-t.a * 0.05).exp();
    let t_end = 25.0 + (t_end_pulse - 25.0) * (-t.a * 0.15).exp();
    let mut temp = 25.0;
    for _ in 0..50 {
        temp = t.step(temp, 1.1, 1e-3);
    }
    assert_relative_eq!(temp, t_end_pulse, max_relative = 1e-12);
    for _ in 0..150 {
        temp = t.step(temp, 0.0, 1e-3);
    }
    assert_relative_eq!(temp, t_end, max_relative = 1e-12);
    // The 1.1 A pulse heats well past Af; a 0.6 A pulse: C*0.36*0.05 ~ 75 C of rise.
    assert!(t_end_pulse > 97.5);
}

#[test]
fn no_current_relaxes_to_ambient_and_stays() {
    let t = ThermalModel::from_material(&niti());
    assert_eq!(t.step(25.0, 0.0, 10.0), 25.0);
    assert_relative_eq!(t.step(200.0, 0.0, 1000.0), 25.0, epsilon = 1e-9);
}

#[test]
fn steady_current_round_trip_and_unreachable_temperature() {
    let t = ThermalModel::from_material(&niti());
    for target in [30.0, 97.5, 150.0] {
        let i = t.current_for_c(target).unwrap();
        assert_relative_eq!(t.steady_state_c(i), target, max_relative = 1e-12);
    }
    assert!(matches!(
        t.current_for_c(10.0),
        Err(FiberError::Unreachable { .. })
    ));
    assert!(
        t.time_to_reach(25.0, 500.0, 0.1).is_none(),
        "beyond the steady state"
    );
}

// ---------------------------------------------------------------- phase

#[test]
fn major_loop_at_the_characteristic_temperatures() {
    // Eq. 3.5-3.7 with kappa = 6.2: at the ends of a branch km*(T - T0m) = +-kappa/2,
    // so Rm = 1/(1+exp(+-3.1)): 0.043107 and 0.956893; at T0m, 0.5.
    let p = PhaseModel::from_material(&niti());
    let lo = 1.0 / (1.0 + 3.1f64.exp());
    let hi = 1.0 - lo;
    let cases = [
        (Branch::Heating, 87.5, hi), // As
        (Branch::Heating, 92.5, 0.5),
        (Branch::Heating, 97.5, lo), // Af
        (Branch::Cooling, 72.0, lo), // Ms
        (Branch::Cooling, 67.0, 0.5),
        (Branch::Cooling, 62.0, hi), // Mf
    ];
    for (branch, t, expected) in cases {
        assert_relative_eq!(
            p.ikuta(t, 0.0, branch, 1.0, 0.0),
            expected,
            max_relative = 1e-12
        );
    }
}

#[test]
fn stress_shifts_every_transformation_temperature_by_cm_sigma() {
    // Eq. 3.8-3.9: under 200 MPa with cm = 0.1 C/MPa the heating midpoint moves 20 C up.
    let p = PhaseModel::from_material(&niti());
    assert_relative_eq!(
        p.ikuta(112.5, 200.0, Branch::Heating, 1.0, 0.0),
        0.5,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        p.ikuta(87.0, 200.0, Branch::Cooling, 1.0, 0.0),
        0.5,
        max_relative = 1e-12
    );
}

#[test]
fn heating_from_cold_follows_the_major_curve() {
    let p = PhaseModel::from_material(&niti());
    let mut s = p.major_state(20.0, Branch::Heating);
    for k in 0..=200 {
        let t = 20.0 + k as f64 * 0.5;
        s = p.advance(&s, t);
        assert_relative_eq!(s.rm, p.major(Branch::Heating, t), max_relative = 1e-12);
    }
}

#[test]
fn minor_loop_far_from_the_other_branch_is_the_thesis_rule() {
    // Section 3.1: cooling to Rm = 0.6 then heating follows Rma = 0.6, Rmb = 0.
    // The switch happens near 66 C, where the heating curve is 1 - 1e-7 away from 1,
    // so our scaled branch equals the thesis's to about 1e-7.
    let p = PhaseModel::from_material(&niti());
    let mut s = p.major_state(130.0, Branch::Cooling);
    let mut t = 130.0;
    while s.rm < 0.6 {
        t -= 0.001;
        s = p.advance(&s, t);
    }
    let r = s.rm;
    for k in 1..=100 {
        let tk = t + k as f64;
        s = p.advance(&s, tk);
        if tk > t + p.deadband_c {
            assert_relative_eq!(
                s.rm,
                p.ikuta(tk, 0.0, Branch::Heating, r, 0.0),
                epsilon = 1e-6
            );
        }
    }
    // Heating to 100 C then cooling follows Rma = 1 - Rm, Rmb = Rm
    // (the cooling curve is 1e-9 from 0 at 100 C).
    let r2 = s.rm;
    let t2 = t + 100.0;
    for k in 1..=80 {
        let tk = t2 - k as f64;
        s = p.advance(&s, tk);
        if tk < t2 - p.deadband_c {
            assert_relative_eq!(
                s.rm,
                p.ikuta(tk, 0.0, Branch::Cooling, 1.0 - r2, r2),
                epsilon = 1e-6
            );
        }
    }
}

#[test]
fn switching_where_the_branches_overlap_is_continuous() {
    // An alloy whose heating and cooling ranges overlap (As = 65 < Ms = 72):
    // reverse heating at 70 C. The thesis's printed rule (Rma = 1 - r, Rmb = r)
    // would jump to r + (1-r)*f_c(70) there; ours moves by at most km*deadband.
    let mut m = niti();
    m.as_c = 65.0;
    m.af_c = 75.0;
    let p = PhaseModel::from_material(&m);
    let mut s = p.major_state(20.0, Branch::Heating);
    s = p.advance(&s, 70.0);
    let r = s.rm;
    let printed_rule = r + (1.0 - r) * p.major(Branch::Cooling, 70.0);
    assert!(
        printed_rule - r > 0.05,
        "the printed rule jumps by {}",
        printed_rule - r
    );
    let after = p.advance(&s, 70.0 - 2.0 * p.deadband_c);
    assert_eq!(after.branch, Branch::Cooling);
    assert!(after.rm >= r && after.rm - r <= p.k_cool * 2.0 * p.deadband_c);
}

#[test]
fn any_start_state_is_honoured() {
    let p = PhaseModel::from_material(&niti());
    let s = p.state_at(80.0, 0.3, Branch::Heating);
    // Holding still keeps it; heating lowers it; cooling below the dead band starts a cooling branch from 0.3.
    assert_eq!(p.advance(&s, 80.0).rm, 0.3);
    assert!(p.advance(&s, 95.0).rm < 0.3);
    let c = p.advance(&s, 60.0);
    assert_eq!(c.branch, Branch::Cooling);
    assert!(c.rm >= 0.3);
}

proptest! {
    /// For any history of generalised temperature: 0 <= Rm <= 1, and Rm is
    /// Lipschitz with constant max(km) (the steepest slope any scaled branch
    /// can have, see phase.rs), so it is continuous at every switch.
    #[test]
    fn rm_bounded_and_continuous_over_random_histories(
        start in 0.0f64..150.0,
        start_rm in 0.0f64..=1.0,
        heating in any::<bool>(),
        steps in prop::collection::vec(-15.0f64..15.0, 1..300),
    ) {
        let p = PhaseModel::from_material(&niti());
        let k_max = p.k_heat.max(p.k_cool);
        let branch = if heating { Branch::Heating } else { Branch::Cooling };
        let mut s = p.state_at(start, start_rm, branch);
        let mut tg = start;
        for d in steps {
            let next = p.advance(&s, tg + d);
            prop_assert!((0.0..=1.0).contains(&next.rm), "rm = {}", next.rm);
            prop_assert!((next.rm - s.rm).abs() <= k_max * d.abs() + 1e-12,
                "jump {} for a step of {} C", next.rm - s.rm, d);
            s = next;
            tg += d;
        }
    }

    /// Heating never creates Martensite and cooling never removes it.
    #[test]
    fn rm_moves_only_with_the_branch(steps in prop::collection::vec(-10.0f64..10.0, 1..200)) {
        let p = PhaseModel::from_material(&niti());
        let mut s = p.major_state(20.0, Branch::Heating);
        let mut tg = 20.0;
        for d in steps {
            let next = p.advance(&s, tg + d);
            if d > 0.0 { prop_assert!(next.rm <= s.rm + 1e-15); }
            if d < 0.0 { prop_assert!(next.rm >= s.rm - 1e-15); }
            s = next;
            tg += d;
        }
    }
}

// ---------------------------------------------------------------- stress-strain

#[test]
fn martensite_breakpoints_by_hand() {
    // Eq. 3.11 (erratum 3): sigma(eps_y) = 55784*0.001829 = 102.028936 MPa;
    // sigma(eps_d) = 102.028936 + 15600*(0.0596 - 0.001829) = 102.028936 + 901.2276 = 1003.256536 MPa;
    // beyond: + 16800 per unit strain.
    let ss = StressStrain::from_material(&niti());
    assert_relative_eq!(ss.martensite(0.001829), 102.028936, max_relative = 1e-12);
    assert_relative_eq!(ss.martensite(0.0596), 1003.256536, max_relative = 1e-12);
    assert_relative_eq!(
        ss.martensite(0.07),
        1003.256536 + 16800.0 * 0.0104,
        max_relative = 1e-12
    );
}

/// Eq. 3.14 exactly as printed in the thesis (independent of our inverse).
fn eq_3_14(ss: &StressStrain, sigma: f64, rm: f64) -> f64 {
    let branch1 = sigma / (ss.ep - (ss.ep - ss.em) * rm);
    if branch1 < ss.eps_y {
        return branch1;
    }
    let branch2 = (sigma + rm * (ss.et - ss.em) * ss.eps_y) / (ss.ep - (ss.ep - ss.et) * rm);
    if branch2 < ss.eps_d {
        return branch2;
    }
    (sigma + rm * ((ss.et - ss.em) * ss.eps_y + (ss.ed - ss.et) * ss.eps_d))
        / (ss.ep - (ss.ep - ss.ed) * rm)
}

proptest! {
    /// Eq. 3.13 and 3.14 are exact inverses on all three branches for all Rm,
    /// and our inverse is the thesis's printed Eq. 3.14.
    #[test]
    fn stress_strain_round_trip(eps in -0.01f64..0.08, rm in 0.0f64..=1.0) {
        let ss = StressStrain::from_material(&niti());
        let sigma = ss.stress(eps, rm);
        prop_assert!((ss.strain(sigma, rm) - eps).abs() < 1e-12);
        if eps >= 0.0 {
            prop_assert!((eq_3_14(&ss, sigma, rm) - eps).abs() < 1e-12);
        }
    }

    /// With memory the stress is continuous at the turning point, never above
    /// the loading curve, increasing in strain, and inverted exactly.
    #[test]
    fn spring_effect_curve_round_trip(eps_max in 0.0f64..0.07, frac in 0.0f64..1.0, rm in 0.0f64..=1.0) {
        let ss = StressStrain::from_material(&niti());
        let mem = MechMemory::fresh(eps_max);
        let eps = eps_max * frac;
        let sigma = ss.stress_mem(eps, rm, mem);
        prop_assert!(sigma <= ss.stress(eps, rm) + 1e-9);
        prop_assert!((ss.stress_mem(eps_max, rm, mem) - ss.stress(eps_max, rm)).abs() < 1e-9);
        prop_assert!(ss.stress_mem(eps + 1e-4, rm, mem) > sigma);
        prop_assert!((ss.strain_mem(sigma, rm, mem) - eps).abs() < 1e-10);
    }
}

#[test]
fn spring_effect_residual_strain_by_hand() {
    // Pure Martensite unloaded from 4 %: sigma0 = 102.028936 + 15600*(0.04-0.001829) = 697.496536 MPa,
    // residual = 0.04 - 697.496536/37000 = 0.021149. (Eq. 3.15, k = km.)
    let ss = StressStrain::from_material(&niti());
    assert_relative_eq!(
        ss.residual_strain(0.04, 1.0),
        0.04 - 697.496536 / 37000.0,
        max_relative = 1e-12
    );
    // Half and half: k = 0.5*37000 + 0.5*60000 = 48500; sigma0 = 0.5*2400 + 0.5*697.496536 = 1548.748268;
    // residual = 0.04 - 1548.748268/48500.
    assert_relative_eq!(
        ss.residual_strain(0.04, 0.5),
        0.04 - 1548.748268 / 48500.0,
        max_relative = 1e-12
    );
    // Austenite recovers fully.
    assert!(ss.residual_strain(0.04, 0.0).abs() < 1e-15);
    // Unloaded from inside the elastic range: nothing is left.
    assert!(ss.residual_strain(0.001, 1.0).abs() < 1e-15);
}

#[test]
fn reloading_retraces_the_unloading_line_then_rejoins_the_loading_curve() {
    let ss = StressStrain::from_material(&niti());
    let mem = MechMemory::fresh(0.03);
    let up = ss.stress_mem(0.025, 1.0, mem);
    // On the line: sigma0 - km*(0.03-0.025).
    assert_relative_eq!(
        up,
        ss.martensite(0.03) - 37000.0 * 0.005,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        ss.stress_mem(0.031, 1.0, mem),
        ss.martensite(0.031),
        max_relative = 1e-12
    );
}

// ---------------------------------------------------------------- fiber in time

#[test]
fn stress_induced_martensite_is_self_consistent() {
    let f = FiberModel::new(&niti()).unwrap();
    for (t, eps) in [(80.0, 0.01), (95.0, 0.02), (110.0, 0.03), (130.0, 0.005)] {
        for branch in [Branch::Heating, Branch::Cooling] {
            let sigma = f.stress_at_temperature(t, eps, branch);
            let rm = f.rm_at_temperature_stress(t, sigma, branch);
            // Residual of sigma = stress(eps, Rm(T - cm sigma)) at the solver's tolerance.
            assert!(
                (sigma - f.mech.stress(eps, rm)).abs() < 1e-6,
                "T={t} eps={eps}"
            );
        }
    }
}

/// The self-consistent stress against an independent bisection of its
/// residual `h(sigma) = sigma - stress_mem(eps, Rm(T - cm*sigma))` (increasing,
/// so its root is unique), written from the public phase and stress-strain
/// functions: on both laws, with the fraction held (the solve's shortcut: the
/// stress at the old fraction when the phase keeps it there) and while the
/// fiber transforms (the safeguarded Newton iteration), both regimes counted.
#[test]
fn solve_stress_matches_a_bisection_whether_the_fraction_holds_or_moves() {
    for material in [niti(), Material::preset("flexinol-lt-100um").unwrap()] {
        let f = FiberModel::new(&material).unwrap();
        let thesis = f.mech.law == smact_fiber::StrainLaw::ThesisMixture;
        let (mut held, mut moved) = (0, 0);
        for branch in [Branch::Heating, Branch::Cooling] {
            for t0 in (0..=16).map(|i| 10.0 * i as f64) {
                let major = f.state_on_major(t0, branch);
                for eps in [0.001, 0.005, 0.01, 0.02, 0.035] {
                    // A fiber settled at this strain and temperature: a small
                    // change of temperature leaves its fraction held (inside
                    // the dead band, or saturated), a large one moves it.
                    let mut s = major;
                    let settled = f.solve_stress(&s, t0, eps);
                    f.commit_strain_solution(&mut s, eps, t0, settled);
                    for dt in [0.0, 0.004, -0.004, 3.0, -3.0, 20.0, -20.0] {
                        let t = t0 + dt;
                        let mem = if thesis && eps > s.mem.eps_max {
                            MechMemory {
                                eps_max: eps,
                                ..s.mem
                            }
                        } else {
                            s.mem
                        };
                        let h = |sigma: f64| {
                            let ph = f.phase.advance(&s.phase, f.phase.generalised_c(t, sigma));
                            let m = f.mech.blend_memory(mem, s.strain, s.phase.rm, ph.rm, sigma);
                            sigma - f.mech.stress_mem(eps, ph.rm, m)
                        };
                        let (mut lo, mut hi) = f.mech.stress_bounds(eps, mem);
                        // The solve's tolerance is 1e-9 (1 + |bound|) MPa.
                        let tol = 1e-9 * (1.0 + lo.abs().max(hi.abs()));
                        for _ in 0..200 {
                            let mid = 0.5 * (lo + hi);
                            if h(mid) < 0.0 { lo = mid } else { hi = mid }
                        }
                        let sol = f.solve_stress(&s, t, eps);
                        assert!(
                            (sol.stress_mpa - lo).abs() <= tol,
                            "{branch:?} T {t} eps {eps}: solve {} bisection {lo} tol {tol} rm {} -> {}",
                            sol.stress_mpa,
                            s.phase.rm,
                            sol.phase.rm
                        );
                        if sol.phase.rm == s.phase.rm {
                            held += 1
                        } else {
                            moved += 1
                        }
                    }
                }
            }
        }
        assert!(held > 50 && moved > 50, "held {held}, moved {moved}");
    }
}

#[test]
fn stress_at_temperature_limits() {
    let f = FiberModel::new(&niti()).unwrap();
    // Far above Af even with SIM (cm*sigma ~ 180 C at 1800 MPa is still below 500 C): Austenite.
    assert_relative_eq!(
        f.stress_at_temperature(500.0, 0.03, Branch::Heating),
        1800.0,
        max_relative = 1e-6
    );
    // Far below Mf: Martensite.
    assert_relative_eq!(
        f.stress_at_temperature(-100.0, 0.03, Branch::Heating),
        f.mech.martensite(0.03),
        max_relative = 1e-6
    );
    // Hotter means stiffer at fixed strain.
    let a = f.stress_at_temperature(90.0, 0.02, Branch::Heating);
    let b = f.stress_at_temperature(100.0, 0.02, Branch::Heating);
    assert!(b > a);
}

#[test]
fn strain_at_temperature_inverts_stress_at_temperature() {
    let f = FiberModel::new(&niti()).unwrap();
    let sigma = f.stress_at_temperature(100.0, 0.02, Branch::Heating);
    assert_relative_eq!(
        f.strain_at_temperature(100.0, sigma, Branch::Heating),
        0.02,
        max_relative = 1e-6
    );
}

#[test]
fn heated_fiber_under_dead_load_contracts_to_the_austenite_strain() {
    // 150 MPa: cold strain from the Martensite curve, hot strain 150/60000 = 0.0025.
    let f = FiberModel::new(&niti()).unwrap();
    let mut s = f.rest_state();
    f.settle_stress(&mut s, 150.0);
    assert_relative_eq!(s.strain, f.mech.strain(150.0, s.rm()), max_relative = 1e-9);
    for _ in 0..3000 {
        f.step_stress(&mut s, 0.5, 1e-3, 150.0);
    }
    assert!(s.rm() < 1e-6);
    assert_relative_eq!(s.strain, 150.0 / 60000.0, max_relative = 1e-4);
}

#[test]
fn heat_cool_cycle_closes_the_phase_loop() {
    let f = FiberModel::new(&niti()).unwrap();
    let mut s = f.rest_state();
    let rm0 = s.rm();
    // 0.2 A: steady state 25 + 4180*0.04/0.657 = 279 C, far above Af + cm*50 = 102.5 C.
    for _ in 0..5000 {
        f.step_stress(&mut s, 0.2, 1e-3, 50.0);
    }
    assert!(s.rm() < 1e-6);
    // 40 s of cooling: the excess over ambient decays by exp(-0.657*40) = 4e-12.
    for _ in 0..40000 {
        f.step_stress(&mut s, 0.0, 1e-3, 50.0);
    }
    // Back at ambient (25 C): fully Martensite again, as at the start (both ~1 - 1e-10).
    assert_relative_eq!(s.temperature_c, 25.0, epsilon = 1e-6);
    assert_relative_eq!(s.rm(), rm0, epsilon = 1e-6);
}

#[test]
fn strain_driven_step_matches_the_static_solution() {
    let f = FiberModel::new(&niti()).unwrap();
    let mut s = f.rest_state();
    f.settle_strain(&mut s, 0.02);
    let sigma = s.stress_mpa;
    assert!((sigma - f.mech.stress(0.02, s.rm())).abs() < 1e-6);
    // Large steps are safe: one 5 s step at 0.5 A reaches the same state as 5000 small ones.
    let mut a = s;
    let mut b = s;
    f.step_strain(&mut a, 0.5, 5.0, 0.02);
    for _ in 0..5000 {
        f.step_strain(&mut b, 0.5, 1e-3, 0.02);
    }
    assert_relative_eq!(a.temperature_c, b.temperature_c, max_relative = 1e-10);
    assert_relative_eq!(a.stress_mpa, b.stress_mpa, max_relative = 1e-6);
    assert!(a.stress_mpa.is_finite());
}

// ---------------------------------------------------------------- design relations

#[test]
fn straight_fiber_design_round_trips() {
    let ss = StressStrain::from_material(&niti());
    let area = design::area_for_force(&ss, 5.0, 2.0, 100.0, 0.2).unwrap();
    assert_relative_eq!(
        design::stroke_for_force(&ss, 5.0, area, 100.0, 0.2).unwrap(),
        2.0,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        design::length_for_stroke(&ss, 5.0, 2.0, area, 0.2).unwrap(),
        100.0,
        max_relative = 1e-12
    );
    // 100 um fiber: area pi/4*0.01 = 0.0078540 mm^2.
    assert_relative_eq!(
        design::diameter_for_area(0.0078539816),
        0.1,
        max_relative = 1e-8
    );
    assert!(design::area_for_force(&ss, -1.0, 2.0, 100.0, 0.2).is_err());
    assert!(design::area_for_force(&ss, 1.0, 2.0, 100.0, 1.5).is_err());
}

// ---------------------------------------------------------------- validation

fn field_of(e: FiberError) -> String {
    match e {
        FiberError::InvalidParameter { field, .. } => field,
        other => panic!("expected InvalidParameter, got {other:?}"),
    }
}

#[test]
fn every_invalid_field_is_named() {
    type Edit = fn(&mut Material);
    let cases: Vec<(&str, Edit)> = vec![
        ("mf_c", |m| m.mf_c = 80.0),
        ("af_c", |m| m.af_c = 85.0),
        ("ms_c", |m| m.ms_c = f64::NAN),
        ("kappa", |m| m.kappa = 0.0),
        ("cm_c_per_mpa", |m| m.cm_c_per_mpa = -0.1),
        ("ep_mpa", |m| m.ep_mpa = -1.0),
        ("em_mpa", |m| m.em_mpa = 0.0),
        ("et_mpa", |m| m.et_mpa = f64::INFINITY),
        ("ed_mpa", |m| m.ed_mpa = -5.0),
        ("eps_yield", |m| m.eps_yield = 0.07),
        ("eps_detwin", |m| m.eps_detwin = 0.5),
        ("spring_km_mpa", |m| m.spring_km_mpa = 0.0),
        ("density_kg_m3", |m| m.density_kg_m3 = 0.0),
        ("specific_heat_j_kg_c", |m| m.specific_heat_j_kg_c = -1.0),
        ("convection_w_m2_c", |m| m.convection_w_m2_c = Some(0.0)),
        ("resistance_ohm_per_m", |m| {
            m.resistance_ohm_per_m = Some(0.0)
        }),
        ("diameter_mm", |m| m.diameter_mm = 0.0),
        ("ambient_c", |m| m.ambient_c = -300.0),
        ("thermal_c_c_per_a2s", |m| {
            m.thermal_c_c_per_a2s = Some(-2.0)
        }),
        ("thermal_a_per_s", |m| m.thermal_a_per_s = Some(0.0)),
    ];
    for (field, edit) in cases {
        let mut m = niti();
        edit(&mut m);
        let err = m.validate().expect_err(field);
        assert!(err.to_string().contains(field), "{err}");
        assert_eq!(field_of(err), field);
        assert!(FiberModel::new(&m).is_err());
    }
}

#[test]
fn transformation_order_message_quotes_both_temperatures() {
    let mut m = niti();
    m.as_c = 97.0;
    m.af_c = 95.0;
    let msg = m.validate().unwrap_err().to_string();
    // Both fields named by their keys, each with its value.
    assert!(
        msg.contains("af_c = 95 is invalid: must be above as_c = 97 degC (Af above As)"),
        "{msg}"
    );
    // The same for the cooling pair and for a loop crossing itself (the
    // actuator proptest's case: a changed ms_c was refused naming only Mf).
    // Thesis NiTi: Ms 72, Mf 62, As 87.5, Af 97.5 degC.
    let mut m = niti();
    m.ms_c = 61.0;
    let msg = m.validate().unwrap_err().to_string();
    assert_eq!(
        msg,
        "mf_c = 62 is invalid: must be below ms_c = 61 degC (Mf below Ms)"
    );
    let mut m = niti();
    m.ms_c = 98.5;
    let msg = m.validate().unwrap_err().to_string();
    assert!(
        msg.starts_with("ms_c = 98.5 is invalid: must be below af_c = 97.5 degC"),
        "{msg}"
    );
}

#[test]
fn toml_round_trip_and_parse_errors() {
    let m = Material::thesis_niti_fitted();
    assert_eq!(Material::from_toml_str(&m.to_toml_string()).unwrap(), m);
    let unknown = m.to_toml_string() + "\nbogus_key = 1.0\n";
    assert!(
        matches!(Material::from_toml_str(&unknown), Err(FiberError::Parse(msg)) if msg.contains("bogus_key"))
    );
    let bad = m.to_toml_string().replace("af_c = 97.5", "af_c = 80.0");
    assert_eq!(field_of(Material::from_toml_str(&bad).unwrap_err()), "af_c");
    assert!(matches!(
        Material::preset("nope"),
        Err(FiberError::UnknownPreset { .. })
    ));
}

#[test]
fn rescaled_diameter_keeps_resistivity() {
    // 200 um has 4x the area, so a quarter of the resistance per metre: 118/4 = 29.5 ohm/m.
    let m = niti().with_diameter(0.2);
    assert_relative_eq!(
        m.resistance_austenite_ohm_per_m(),
        29.5,
        max_relative = 1e-12
    );
    // C scales as 1/d^4 (R'/area), a as 1/d.
    let (c1, a1) = ThermalModel::physical_constants(&niti());
    let (c2, a2) = ThermalModel::physical_constants(&m);
    assert_relative_eq!(c1 / c2, 16.0, max_relative = 1e-12);
    assert_relative_eq!(a1 / a2, 2.0, max_relative = 1e-12);
}

proptest! {
    /// Regression (one 5 s heating step once stayed Martensite): a reversal
    /// followed by a large move gives the same fraction as the same move in
    /// small steps, because the new branch starts at the reversal point.
    #[test]
    fn phase_is_step_size_independent(start in 20.0f64..120.0, jump in -120.0f64..120.0, heating in any::<bool>()) {
        let p = PhaseModel::from_material(&niti());
        let branch = if heating { Branch::Heating } else { Branch::Cooling };
        let s0 = p.major_state(start, branch);
        let big = p.advance(&s0, start + jump);
        let mut small = s0;
        for k in 1..=1000 {
            small = p.advance(&small, start + jump * k as f64 / 1000.0);
        }
        // The paths differ only in where inside the dead band the switch lands
        // (at most one small step, 0.12 C): km * 0.12 C bounds the difference.
        prop_assert!((big.rm - small.rm).abs() <= p.k_heat.max(p.k_cool) * (jump.abs() / 1000.0 + p.deadband_c) + 1e-12,
            "big {} small {}", big.rm, small.rm);
    }
}

#[test]
fn regression_turning_point_inside_the_elastic_range_inverts_exactly() {
    // Found by the round-trip property: with eps_max < eps_y the unloading is
    // the elastic loading curve itself, sigma = ((1-Rm)*Ep + Rm*Em)*eps.
    let ss = StressStrain::from_material(&niti());
    let mem = MechMemory::fresh(0.00107);
    let rm = 0.776;
    let eps = 0.00086;
    let sigma = ((1.0 - rm) * 60000.0 + rm * 55784.0) * eps;
    assert_relative_eq!(ss.stress_mem(eps, rm, mem), sigma, max_relative = 1e-12);
    assert_relative_eq!(ss.strain_mem(sigma, rm, mem), eps, max_relative = 1e-12);
}

#[test]
fn regression_time_to_reach_with_a_huge_current_is_tiny_not_unreachable() {
    // 1000 A: C i^2 = 4.18e9 C/s, so 62.5 C of heating takes about 62.5/4.18e9 = 1.5e-8 s.
    // Computed as -ln(ratio) with ratio = 1 - 1e-8 it once rounded to "never".
    let t = ThermalModel::from_material(&niti());
    let dt = t.time_to_reach(25.0, 87.5, 1000.0).unwrap();
    assert_relative_eq!(dt, 62.5 / (t.c * 1e6), max_relative = 1e-6);
    // Cooling toward ambient works the same way.
    assert!(t.time_to_reach(200.0, 100.0, 0.0).unwrap() > 0.0);
}
