//! The all-roots length solve (`DesignProblem::solve(Length)`, a branch and
//! bound over its scan grid) against an independent reference: a dense
//! brute-force scan of 100,000 log-spaced lengths, every sign change
//! bisected to 1e-14 relative. Several designs (strain models, fractions,
//! springs, a transformation-law wire, other presets), requirements with
//! two roots far apart, two roots close together (the force a millionth
//! below its peak) and none (just above the peak).

use smact_actuator::design::{Constraints, DesignProblem, DesignVariable, Requirement};
use smact_actuator::{ActuatorError, ActuatorSpec, Drive, MaterialChoice, StrainModel};
use smact_fiber::StrainLaw;

const BRUTE_POINTS: usize = 100_000;

/// Roots of `force - f_req` and the largest force, by brute force.
fn brute(p: &DesignProblem, f_req: f64) -> (Vec<f64>, f64) {
    let (lo, hi) = p.default_range(DesignVariable::Length);
    let f = |v: f64| p.force_n(DesignVariable::Length, v) - f_req;
    let (llo, lhi) = (lo.ln(), hi.ln());
    let x = |i: usize| (llo + (lhi - llo) * i as f64 / (BRUTE_POINTS - 1) as f64).exp();
    let mut roots = Vec::new();
    let mut best = f64::NEG_INFINITY;
    let (mut x0, mut g0) = (lo, f(lo));
    for i in 1..BRUTE_POINTS {
        let x1 = x(i);
        let g1 = f(x1);
        best = best.max(g1 + f_req);
        if (g0 > 0.0) != (g1 > 0.0) {
            let (mut a, mut b) = (x0, x1);
            let ga = g0;
            while b - a > 1e-14 * b {
                let m = 0.5 * (a + b);
                if (f(m) > 0.0) == (ga > 0.0) {
                    a = m;
                } else {
                    b = m;
                }
            }
            roots.push(0.5 * (a + b));
        }
        (x0, g0) = (x1, g1);
    }
    (roots, best)
}

fn problem(spec: &ActuatorSpec, model: StrainModel, drive: Drive, f_req: f64) -> DesignProblem {
    let req = Requirement {
        force_n: f_req,
        stroke_mm: 2.5,
        drive,
    };
    DesignProblem::new(spec, model, req, Constraints::default()).unwrap()
}

/// Solves at `f_req` and compares with brute force; returns the number of roots.
fn check(spec: &ActuatorSpec, model: StrainModel, drive: Drive, f_req: f64) -> usize {
    let p = problem(spec, model, drive, f_req);
    let (want, peak) = brute(&p, f_req);
    match p.solve(DesignVariable::Length, None) {
        Ok(s) => {
            let got: Vec<f64> = s.candidates.iter().map(|c| c.value).collect();
            assert_eq!(got.len(), want.len(), "{}: {got:?} vs {want:?}", spec.name);
            for (g, w) in got.iter().zip(&want) {
                assert!((g - w).abs() <= 1e-9 * w, "{}: {g} vs {w}", spec.name);
            }
            // The peak: at least the brute-force grid's largest force.
            assert!(s.best.force_n >= peak * (1.0 - 1e-12), "{}", spec.name);
            got.len()
        }
        Err(ActuatorError::NoSolution { best_force_n, .. }) => {
            assert!(want.is_empty(), "{}: missed {want:?}", spec.name);
            assert!(best_force_n >= peak * (1.0 - 1e-12) && best_force_n < f_req);
            0
        }
        Err(e) => panic!("{e}"),
    }
}

/// Every case at a few requirements relative to its brute-force peak.
fn check_around_peak(spec: &ActuatorSpec, model: StrainModel, drive: Drive) {
    let probe = problem(spec, model, drive, 1.0);
    let (_, peak) = brute(&probe, 1.0);
    assert!(peak > 0.0, "{}", spec.name);
    // Far apart, close together (a millionth below the peak), none.
    assert_eq!(check(spec, model, drive, 0.7 * peak), 2, "{}", spec.name);
    assert_eq!(
        check(spec, model, drive, peak * (1.0 - 1e-6)),
        2,
        "{}",
        spec.name
    );
    assert_eq!(
        check(spec, model, drive, peak * (1.0 + 1e-6)),
        0,
        "{}",
        spec.name
    );
    // A small force: roots where brute force finds them.
    check(spec, model, drive, 0.05 * peak);
}

#[test]
fn prototype_in_austenite_and_martensite() {
    let spec = ActuatorSpec::preset("thesis-prototype").unwrap();
    for model in [StrainModel::Exact, StrainModel::Linear] {
        for drive in [Drive::AUSTENITE, Drive::MARTENSITE, Drive::Fraction(0.4)] {
            check_around_peak(&spec, model, drive);
        }
    }
    // The documented example: 40 N at 2.5 mm in Austenite, two lengths.
    assert_eq!(check(&spec, StrainModel::Exact, Drive::AUSTENITE, 40.0), 2);
}

#[test]
fn prototype_with_preloading_springs() {
    let mut spec = ActuatorSpec::preset("thesis-prototype").unwrap();
    spec.spring_rate_n_per_mm = 0.8;
    spec.spring_free_gap_mm = 3.0;
    for drive in [Drive::AUSTENITE, Drive::MARTENSITE] {
        check_around_peak(&spec, StrainModel::Exact, drive);
    }
}

#[test]
fn other_presets_and_a_transformation_law_wire() {
    for name in ["microgripper-a", "muscle-100um"] {
        let spec = ActuatorSpec::preset(name).unwrap();
        check_around_peak(&spec, StrainModel::Exact, Drive::AUSTENITE);
    }
    let mut spec = ActuatorSpec::preset("thesis-prototype").unwrap();
    spec.material = MaterialChoice::Preset("flexinol-fitted".into());
    let p = problem(&spec, StrainModel::Exact, Drive::MARTENSITE, 1.0);
    assert_eq!(p.model.fiber.mech.law, StrainLaw::Transformation);
    for drive in [Drive::MARTENSITE, Drive::Fraction(0.5)] {
        check_around_peak(&spec, StrainModel::Exact, drive);
    }
}
