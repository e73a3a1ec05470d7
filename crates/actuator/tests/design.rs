//! Design solvers: recover the parameters of known designs, find both
//! roots where two exist, fail clearly where none exists.

use smact_actuator::compare::{ForceTable, McKibben};
use smact_actuator::design::{Constraints, DesignProblem, DesignVariable, Requirement};
use smact_actuator::{
    ActuatorError, ActuatorModel, ActuatorSpec, Drive, PRESET_NAMES, StrainModel,
};

fn problem(name: &str, drive: Drive, force_n: Option<f64>, stroke_frac: f64) -> DesignProblem {
    let spec = ActuatorSpec::preset(name).unwrap();
    let m = ActuatorModel::new(&spec).unwrap();
    let stroke = stroke_frac * spec.length_mm;
    let f = force_n.unwrap_or_else(|| m.force_at(stroke, &m.phase(&drive).unwrap()));
    DesignProblem::new(
        &spec,
        StrainModel::Exact,
        Requirement {
            force_n: f,
            stroke_mm: stroke,
            drive,
        },
        Constraints::default(),
    )
    .unwrap()
}

#[test]
fn solvers_recover_every_parameter_of_every_preset() {
    // The force of a known design at its stroke, then each of Nn, Ns, La, D
    // solved in turn with the others held: the original comes back.
    for name in PRESET_NAMES {
        for drive in [Drive::AUSTENITE, Drive::MARTENSITE, Drive::RATED] {
            let p = problem(name, drive, None, 0.05);
            let orig = p.params;
            // Integers: the least integer reaching the force is the original
            // (Nn: force is proportional to Nn), and the original is among the
            // feasible ones with zero margin (Ns).
            let nn = p.solve(DesignVariable::Notches, None).unwrap();
            assert_eq!(
                nn.candidates[0].params.notches, orig.notches,
                "{name} {drive:?}"
            );
            assert!(nn.candidates[0].margin.abs() < 1e-9);
            // Eq. 4.10 gives the real-valued Nn: the original, exactly.
            assert!((nn.eq_4_10_notches.unwrap() - orig.notches as f64).abs() < 1e-9);
            let ns = p.solve(DesignVariable::Disks, None).unwrap();
            let c = ns
                .candidates
                .iter()
                .find(|c| c.params.disks == orig.disks)
                .expect("original Ns is feasible");
            assert!(c.margin.abs() < 1e-9);
            // Reals: the original is one of the roots, to the solver's tolerance
            // (Brent to 1e-12 relative; 1e-8 allows for the stress solve of the rated drive).
            for (var, want) in [
                (DesignVariable::Length, orig.length_mm),
                (DesignVariable::Diameter, orig.disk_diameter_mm),
            ] {
                let s = p.solve(var, None).unwrap();
                assert!(
                    s.candidates
                        .iter()
                        .any(|c| (c.value - want).abs() <= 1e-8 * want),
                    "{name} {drive:?} {var:?}: {:?} vs {want}",
                    s.candidates.iter().map(|c| c.value).collect::<Vec<_>>()
                );
                for c in &s.candidates {
                    assert!(c.margin.abs() < 1e-8, "root with margin {}", c.margin);
                }
            }
        }
    }
}

#[test]
fn length_solve_finds_both_roots_of_fig_4_4() {
    // Prototype at 2.5 mm in Austenite: force against La rises to a peak and
    // falls (Fig. 4.4). 40 N is under the peak: two lengths, with more force
    // than 40 N between them and less outside.
    let p = problem("thesis-prototype", Drive::AUSTENITE, Some(40.0), 2.5 / 14.0);
    let s = p.solve(DesignVariable::Length, None).unwrap();
    assert_eq!(s.candidates.len(), 2, "{:?}", s.candidates);
    let (a, b) = (s.candidates[0].value, s.candidates[1].value);
    assert!(a < s.best.value && s.best.value < b);
    let f = |v: f64| p.evaluate(DesignVariable::Length, v).force_n;
    assert!(f(0.5 * (a + b)) > 40.0 && f(0.9 * a) < 40.0 && f(1.1 * b) < 40.0);
    // The same two lengths for the offset angle: L = D sin(beta/2) is
    // symmetric about 180 deg, so beta and 360 - beta both solve.
    let spec = ActuatorSpec::preset("thesis-prototype").unwrap();
    let m = ActuatorModel::new(&spec).unwrap();
    let req = Requirement {
        force_n: m.force_at(2.5, &m.phase(&Drive::AUSTENITE).unwrap()),
        stroke_mm: 2.5,
        drive: Drive::AUSTENITE,
    };
    let pb = DesignProblem::new(&spec, StrainModel::Exact, req, Constraints::default()).unwrap();
    let sb = pb.solve(DesignVariable::OffsetAngle, None).unwrap();
    let betas: Vec<f64> = sb.candidates.iter().map(|c| c.value).collect();
    assert_eq!(betas.len(), 2);
    assert!(
        (betas[0] - 120.0).abs() < 1e-8 && (betas[1] - 240.0).abs() < 1e-8,
        "{betas:?}"
    );
}

#[test]
fn no_solution_is_a_clear_error_with_the_best_reachable_force() {
    // 100 N at 2.5 mm is above the peak of Fig. 4.4 (about 57 N).
    let p = problem(
        "thesis-prototype",
        Drive::AUSTENITE,
        Some(100.0),
        2.5 / 14.0,
    );
    match p.solve(DesignVariable::Length, None) {
        Err(ActuatorError::NoSolution {
            variable,
            best_force_n,
            best_value,
            range_lo,
            range_hi,
            ..
        }) => {
            assert_eq!(variable, "length_mm");
            assert!(best_force_n < 100.0 && best_force_n > 40.0);
            assert!(best_value > range_lo && best_value < range_hi);
            // The best reachable is a maximum: its neighbours pull less.
            let f = |v: f64| p.evaluate(DesignVariable::Length, v).force_n;
            assert!(f(best_value * 1.01) <= best_force_n && f(best_value * 0.99) <= best_force_n);
        }
        other => panic!("expected NoSolution, got {other:?}"),
    }
    let msg = p
        .solve(DesignVariable::Length, None)
        .unwrap_err()
        .to_string();
    assert!(
        msg.contains("no length_mm") && msg.contains("most force reachable"),
        "{msg}"
    );
    // Integers too: 3 notches at most cannot give 100 N.
    let e = p
        .solve(DesignVariable::Notches, Some((1.0, 3.0)))
        .unwrap_err()
        .to_string();
    assert!(e.contains("notches"), "{e}");
}

#[test]
fn constraints_flag_and_cut() {
    // An envelope length cuts the length range: La + stroke <= 10 mm.
    let spec = ActuatorSpec::preset("thesis-prototype").unwrap();
    let c = Constraints {
        envelope_length_mm: Some(10.0),
        max_fiber_strain: Some(0.001),
        ..Constraints::default()
    };
    let req = Requirement {
        force_n: 1.0,
        stroke_mm: 2.5,
        drive: Drive::AUSTENITE,
    };
    let p = DesignProblem::new(&spec, StrainModel::Exact, req, c).unwrap();
    assert_eq!(p.default_range(DesignVariable::Length).1, 7.5);
    let s = p.solve(DesignVariable::Length, None).unwrap();
    for cand in &s.candidates {
        assert!(cand.value <= 7.5 && cand.envelope_ok);
        // 1 N at 2.5 mm needs more than 0.1 % strain here: flagged.
        assert!(!cand.strain_ok && !cand.feasible());
    }
    // Bad constraints and requirements name their field.
    let bad = Constraints {
        max_stress_mpa: Some(-5.0),
        ..Constraints::default()
    };
    let e = DesignProblem::new(&spec, StrainModel::Exact, req, bad)
        .unwrap_err()
        .to_string();
    assert!(e.contains("max_stress_mpa"), "{e}");
    let e = DesignProblem::new(
        &spec,
        StrainModel::Exact,
        Requirement {
            force_n: 0.0,
            ..req
        },
        Constraints::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("force_n"), "{e}");
}

#[test]
fn sweep_solve_traces_the_relation_between_two_variables() {
    // Holding the prototype's Austenite force at 2.5 mm, the length that
    // meets it for D = 16 mm includes 14 mm (the prototype itself).
    let p = problem("thesis-prototype", Drive::AUSTENITE, None, 2.5 / 14.0);
    let rel = p
        .sweep_solve(
            DesignVariable::Diameter,
            &[12.0, 16.0, 20.0],
            DesignVariable::Length,
            None,
        )
        .unwrap();
    assert_eq!(rel.len(), 3);
    assert!(rel[1].1.iter().any(|c| (c.value - 14.0).abs() < 1e-8));
    assert!(
        p.sweep_solve(DesignVariable::Length, &[1.0], DesignVariable::Length, None)
            .is_err()
    );
}

#[test]
fn mckibben_model_by_hand() {
    // Chou-Hannaford with D0 = 15 mm, theta0 = 20 deg, L = 147 mm, 4 bar:
    // at rest pi*225/4*0.4*(3 cos^2 20 - 1) = 70.686*1.64907 = 116.5657 N.
    // At 25 mm: eps = 25/147, cos = (1 - eps)*0.939693 = 0.779881, 3c^2 - 1 = 0.824643, F = 58.2906 N.
    let m = McKibben::bridgestone();
    assert!((m.force_n(0.4, 0.0) - 116.5657).abs() < 1e-3);
    assert!((m.force_n(0.4, 25.0) - 58.2906).abs() < 1e-3);
    // No force at the largest contraction (3 cos^2 = 1), none beyond.
    assert!(m.force_n(0.4, m.max_contraction_mm()).abs() < 1e-9);
    assert_eq!(m.force_n(0.4, m.max_contraction_mm() + 1.0), 0.0);
    assert!(
        McKibben {
            theta0_deg: 60.0,
            ..m
        }
        .validate()
        .is_err()
    );
}

#[test]
fn force_table_interpolates_and_validates() {
    let t = ForceTable::new("t", vec![(0.0, 2.0), (1.0, 1.0), (2.0, 0.0)]).unwrap();
    assert_eq!(t.force_n(0.5), Some(1.5));
    assert_eq!(t.force_n(2.0), Some(0.0));
    assert_eq!(t.force_n(2.5), None);
    let e = ForceTable::new("t", vec![(0.0, 1.0), (0.0, 2.0)])
        .unwrap_err()
        .to_string();
    assert!(e.contains("row 2"), "{e}");
    assert!(ForceTable::new("t", vec![(0.0, -1.0), (1.0, 0.0)]).is_err());
    // The built-in solenoid passes the thesis's only number: 1 N at 0.3 mm.
    assert!((ForceTable::ku_solenoid().force_n(0.3).unwrap() - 1.0).abs() < 1e-12);
}

/// Regression (reliability, class 7): the design map's strongest feasible
/// design was the best grid point, so its force depended on `--map-points`.
/// Refined, it reaches the maximum a brute force over a 201 x 201 grid of
/// the same neighbourhood finds, and never falls below the coarse grid.
#[test]
fn design_map_best_is_refined_not_the_grid_point() {
    use smact_actuator::design::{Constraints, DesignProblem, DesignVariable as V, Requirement};
    use smact_actuator::{ActuatorSpec, Drive, StrainModel};
    let spec = ActuatorSpec::preset("thesis-prototype").unwrap();
    let req = Requirement {
        force_n: 1.0,
        stroke_mm: 2.5,
        drive: Drive::AUSTENITE,
    };
    let p = DesignProblem::new(&spec, StrainModel::Exact, req, Constraints::default()).unwrap();
    let xs: Vec<f64> = (0..6).map(|i| 40.0 + 40.0 * i as f64).collect(); // La 40..240 mm
    let ys: Vec<f64> = (0..5).map(|i| 8.0 + 4.0 * i as f64).collect(); // D 8..24 mm
    let grid = p.map((V::Length, &xs), (V::Diameter, &ys)).unwrap();
    let grid_best = grid
        .iter()
        .filter(|c| c.feasible())
        .max_by(|a, b| a.force_n.total_cmp(&b.force_n))
        .unwrap();
    let best = p
        .map_best((V::Length, &xs), (V::Diameter, &ys), &grid)
        .unwrap();
    assert!(best.feasible());
    assert!(best.force_n >= grid_best.force_n);
    // The brute force over the grid cells around the coarse best.
    let (x0, y0) = (
        grid_best.params.get(V::Length),
        grid_best.params.get(V::Diameter),
    );
    let fine = |v: f64, step: f64, lo: f64, hi: f64| -> Vec<f64> {
        let (a, b) = ((v - step).max(lo), (v + step).min(hi));
        (0..201).map(|i| a + (b - a) * i as f64 / 200.0).collect()
    };
    let fx = fine(x0, 40.0, 40.0, 240.0);
    let fy = fine(y0, 4.0, 8.0, 24.0);
    let brute = p
        .map((V::Length, &fx), (V::Diameter, &fy))
        .unwrap()
        .into_iter()
        .filter(|c| c.feasible())
        .map(|c| c.force_n)
        .fold(f64::NEG_INFINITY, f64::max);
    // Within the force change over one brute-force step (0.2 mm of La,
    // 0.02 mm of D), bounded here by 1e-3 relative.
    assert!(
        best.force_n >= brute * (1.0 - 1e-3),
        "refined {} N, brute force {} N, grid {} N",
        best.force_n,
        brute,
        grid_best.force_n
    );
    println!(
        "grid {} N, refined {} N, brute {} N",
        grid_best.force_n, best.force_n, brute
    );
}

#[test]
fn regression_default_brackets_stay_within_the_actuator_ranges() {
    // The default bracket of a free length or disk diameter spans a factor
    // of 100 either side of the base value; for the prototype's 16 mm disk
    // that reached 1600 mm, beyond the 1000 mm of SPEC_RANGES, and the solve
    // checked its ends with a looser second copy of the ranges ("positive").
    // Now both ends are cut at the field's range: the lower end is
    // max(16/100, 2 x the 0.1 mm fiber) = 0.2 mm, the upper min(1600, 1000).
    let p = problem("thesis-prototype", Drive::AUSTENITE, Some(1.0), 0.05);
    assert_eq!(p.default_range(DesignVariable::Diameter), (0.2, 1000.0));
    // The length: 14 mm / 100 = 0.14 mm to 14 mm * 100 = 1400 mm, inside
    // 0.01 to 10000 mm, so not cut.
    assert_eq!(p.default_range(DesignVariable::Length), (0.14, 1400.0));
    // A given bracket is checked by the same ranges, by the field's name.
    for (var, range) in [
        (DesignVariable::Length, (0.001, 5.0)),
        (DesignVariable::Diameter, (2.0, 5000.0)),
        (DesignVariable::Disks, (2.0, 20000.0)),
    ] {
        let e = p.solve(var, Some(range)).unwrap_err().to_string();
        assert!(
            e.contains(var.key()) && e.contains("must be between"),
            "{e}"
        );
    }
}

#[test]
fn a_straight_wire_is_designed_by_its_length_not_its_notches() {
    // One straight wire (offset_angle_deg = 0, wires = 1) of 100 mm: its
    // Austenite force at a stroke is sigma(x/La)*A, so the length that pulls
    // the wire's own force at 1 mm is 100 mm again (the solve recovers it),
    // and the notches, which count no fiber of it, are no design variable.
    let spec = ActuatorSpec {
        offset_angle_deg: 0.0,
        wires: Some(1),
        disks: 2,
        length_mm: 100.0,
        ..ActuatorSpec::preset("thesis-prototype").unwrap()
    };
    let m = ActuatorModel::new(&spec).unwrap();
    let f = m.force_at(1.0, &m.phase(&Drive::AUSTENITE).unwrap());
    let p = DesignProblem::new(
        &spec,
        StrainModel::Exact,
        Requirement {
            force_n: f,
            stroke_mm: 1.0,
            drive: Drive::AUSTENITE,
        },
        Constraints::default(),
    )
    .unwrap();
    let s = p.solve(DesignVariable::Length, None).unwrap();
    // 1e-6 mm: far coarser than the root solve's tolerance on La.
    assert!(
        s.feasible()
            .any(|c| (c.value - 100.0).abs() < 1e-6 && c.params.wires == Some(1)),
        "{:?}",
        s.candidates
    );
    // Every other variable is refused by its name: the wires fix the fiber
    // count and the straight layout (a swept beta made 1-fiber "woven"
    // actuators that validate() refuses), and D and Ns move nothing then.
    for (var, value) in [
        (DesignVariable::Notches, "6"),
        (DesignVariable::OffsetAngle, "0"),
        (DesignVariable::Diameter, "16"),
        (DesignVariable::Disks, "2"),
    ] {
        let e = p.solve(var, None).unwrap_err().to_string();
        let head = format!(
            "{} = {value} is invalid: is no design variable of a straight actuator with wires = 1",
            var.key()
        );
        assert!(e.starts_with(&head), "{e}");
        assert!(p.sweep(var, &[1.0, 2.0]).is_err(), "{var:?}");
    }
}
