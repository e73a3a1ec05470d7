//! The statics solver (psi grid, theta scan and Illinois, psi refinement;
//! moments from one pose and its exact length rates, refinement reusing
//! the grid's solves) against a
//! reference written here from the model's definition alone: the net
//! moment `-dU/dtheta` by a central difference over three full poses
//! (`Actuator::bend`), its first root from straight by a 0.05 deg scan and
//! bisection, and `dU/dpsi` at that root on either side of the solved axis.
//!
//! Tolerance: the moment is a central difference of fiber lengths times
//! tensions from an iterative stress solve (1e-9 relative), so it carries
//! rounding noise of ~3e-8 N mm against a slope of ~80 N mm/rad: a root of
//! the moment is defined to ~4e-10 rad, whatever the solver. The solved
//! theta must equal the reference's to 5e-9 rad (ten times that noise).

use smact_bend::{
    Actuator, BackboneConfig, Bend, BendAngle, FiberMountConfig, Preset, StaticsModel,
    solve_equilibrium,
};

const H: f64 = 1e-6;

/// `-dU/dtheta` at (psi, theta), N mm, from three full poses.
fn moment(act: &Actuator, m: &StaticsModel, temps: &[f64], psi: f64, theta: f64) -> f64 {
    let pose = |t: f64| {
        act.bend(&Bend {
            axis_rad: psi,
            angle: BendAngle::Total(t),
        })
        .unwrap()
    };
    let (lo, mid, hi) = (pose(theta - H), pose(theta), pose(theta + H));
    let mut sum = 0.0;
    for (f, &t_c) in temps.iter().enumerate() {
        let t = m.fiber_tension_n(t_c, m.prestrain() + mid.fiber_strain(f));
        sum -= t * (hi.fiber_length_mm(f) - lo.fiber_length_mm(f)) / (2.0 * H);
    }
    sum - m.bending_stiffness_n_mm2() * theta / act.length_mm()
}

/// `dU/dpsi` at (psi, theta), N mm.
fn axis_force(act: &Actuator, m: &StaticsModel, temps: &[f64], psi: f64, theta: f64) -> f64 {
    let pose = |p: f64| {
        act.bend(&Bend {
            axis_rad: p,
            angle: BendAngle::Total(theta),
        })
        .unwrap()
    };
    let (lo, mid, hi) = (pose(psi - H), pose(psi), pose(psi + H));
    let mut sum = 0.0;
    for (f, &t_c) in temps.iter().enumerate() {
        let t = m.fiber_tension_n(t_c, m.prestrain() + mid.fiber_strain(f));
        sum += t * (hi.fiber_length_mm(f) - lo.fiber_length_mm(f)) / (2.0 * H);
    }
    sum
}

/// First root of the moment from straight: 0.05 deg scan, then bisection.
fn first_root(act: &Actuator, m: &StaticsModel, temps: &[f64], psi: f64) -> f64 {
    let step = 0.05f64.to_radians();
    let mut lo = 0.0;
    if moment(act, m, temps, psi, 0.0) <= 0.0 {
        return 0.0;
    }
    loop {
        let hi = lo + step;
        assert!(hi < std::f64::consts::PI, "no root below the cap");
        if moment(act, m, temps, psi, hi) <= 0.0 {
            let (mut a, mut b) = (lo, hi);
            while b - a > 1e-13 {
                let c = 0.5 * (a + b);
                if moment(act, m, temps, psi, c) > 0.0 {
                    a = c;
                } else {
                    b = c;
                }
            }
            return 0.5 * (a + b);
        }
        lo = hi;
    }
}

fn check(preset: Preset, heated: &[(&str, f64)], ei: Option<f64>) {
    let act = preset.actuator();
    let tube = ei.map_or_else(BackboneConfig::default, BackboneConfig::with_stiffness);
    let m = StaticsModel::new(&tube, &FiberMountConfig::default()).unwrap();
    let mut temps = vec![m.ambient_c(); act.weave().fibers().len()];
    for &(name, c) in heated {
        temps[act.weave().fiber_index(name).unwrap()] = c;
    }
    let eq = solve_equilibrium(&act, &m, &temps).unwrap();
    let (psi, theta) = (eq.axis_rad(), eq.angle_rad());
    assert!(theta > 0.01, "{preset:?} {heated:?}: {theta}");
    let want = first_root(&act, &m, &temps, psi);
    assert!(
        (theta - want).abs() <= 5e-9,
        "{preset:?} {heated:?}: theta {theta} vs reference {want}"
    );
    // psi is where dU/dpsi at the equilibrium turns from - to + (a minimum
    // of the potential along the axis), seen 1e-5 rad either side.
    let de = |p: f64| axis_force(&act, &m, &temps, p, first_root(&act, &m, &temps, p));
    let (below, above) = (de(psi - 1e-5), de(psi + 1e-5));
    assert!(
        below < 0.0 && above > 0.0,
        "{preset:?} {heated:?}: dU/dpsi {below} .. {above}"
    );
}

#[test]
fn two_pair_loads() {
    check(Preset::TwoPair, &[("A1", 150.0)], None);
    check(Preset::TwoPair, &[("A1", 140.0)], None);
    check(Preset::TwoPair, &[("A1", 150.0), ("A2", 110.0)], None);
    check(Preset::TwoPair, &[("A1", 150.0)], Some(20.0));
}

#[test]
fn three_pair_loads() {
    check(Preset::ThreePair, &[("A1", 150.0)], None);
    check(Preset::ThreePair, &[("A1", 130.0), ("B1", 100.0)], None);
    check(Preset::ThreePair, &[("A1", 150.0)], Some(200.0));
}

#[test]
fn one_pair_load() {
    check(Preset::OnePair, &[("A1", 150.0)], None);
}
