//! The design optimiser against brute force, the thesis's hand-made
//! microgripper designs, its own constraints, and Pareto dominance.
//!
//! The brute force here rebuilds every grid point as an `ActuatorSpec`
//! (grid formulas written out from the documentation of `SearchGrid`) and
//! evaluates it through `ActuatorModel::new`, a path independent of the
//! optimiser's inlined hot loop.

use smact_actuator::optimize::{
    Envelope, Goal, Limits, OffsetAngleGrid, OptimizeProblem, OptimizeResult, OptimizedDesign,
    Optimizer, RunOptions, SearchGrid,
};
use smact_actuator::{ActuatorError, ActuatorModel, ActuatorSpec, Drive};

const GRIPPER_ENV: Envelope = Envelope {
    diameter_mm: 6.0,
    length_mm: 13.0,
};
const GRIPPER_STROKE_MM: f64 = 0.3;

fn small_grid() -> SearchGrid {
    SearchGrid {
        notches: (2, 5),
        disks: (2, 5),
        diameter_points: 5,
        length_points: 6,
        offset_angle: OffsetAngleGrid::Free { points: 6 },
    }
}

fn problem(drive: Drive, grid: SearchGrid) -> OptimizeProblem {
    let mut p = OptimizeProblem::new(
        ActuatorSpec::preset("microgripper-a").unwrap(),
        GRIPPER_ENV,
        GRIPPER_STROKE_MM,
        drive,
    );
    p.fiber_diameters_mm = vec![0.1, 0.2];
    p.grid = grid;
    p
}

const NO_REFINE: RunOptions = RunOptions {
    top: 3,
    refine: false,
    parallel: true,
};

/// One brute-force point: force, mass, and the design's variables.
#[derive(Clone, Copy, Debug)]
struct Point {
    force: f64,
    mass: f64,
    fiber: f64,
    notches: u32,
    disks: u32,
    d: f64,
    beta: f64,
    la: f64,
}

/// Every feasible point of `p`'s grid, by straightforward loops, in the
/// grid's order (fiber, Nn, Ns, D, beta, La).
fn brute_force(p: &OptimizeProblem) -> (Vec<Point>, u64) {
    let g = p.grid;
    let max_strain = p.limits.max_fiber_strain.unwrap_or(p.base.max_fiber_strain);
    let l_max = p.envelope.length_mm - p.stroke_mm - p.base.disk_thickness_mm;
    let mut out = Vec::new();
    let mut count = 0;
    for &fd in &p.fiber_diameters_mm {
        let d_max = p.envelope.diameter_mm - fd;
        for nn in g.notches.0..=g.notches.1 {
            for ns in g.disks.0..=g.disks.1 {
                for i in 0..g.diameter_points {
                    let d = d_max * (i + 1) as f64 / g.diameter_points as f64;
                    if d <= fd {
                        continue;
                    }
                    let betas: Vec<f64> = match g.offset_angle {
                        OffsetAngleGrid::Free { points } => (0..points)
                            .map(|j| 180.0 * (j + 1) as f64 / points as f64)
                            .collect(),
                        OffsetAngleGrid::NotchMultiples => {
                            (1..=nn / 2).map(|k| k as f64 * 360.0 / nn as f64).collect()
                        }
                    };
                    for &beta in &betas {
                        for k in 0..g.length_points {
                            count += 1;
                            let la = l_max * (k + 1) as f64 / g.length_points as f64;
                            let spec = ActuatorSpec {
                                notches: nn,
                                disks: ns,
                                disk_diameter_mm: d,
                                offset_angle_deg: beta,
                                length_mm: la,
                                fiber_diameter_mm: fd,
                                disk_mass_g: p.base.disk_mass_g
                                    * (d / p.base.disk_diameter_mm).powi(2),
                                ..p.base.clone()
                            };
                            let m = ActuatorModel::new(&spec).unwrap();
                            let pt = m.point(p.stroke_mm, &m.phase(&p.drive).unwrap());
                            let stress_ok =
                                p.limits.max_stress_mpa.is_none_or(|s| pt.stress_mpa <= s);
                            if pt.fiber_strain <= max_strain && stress_ok {
                                out.push(Point {
                                    force: pt.force_n,
                                    mass: m.mass().total_g,
                                    fiber: fd,
                                    notches: nn,
                                    disks: ns,
                                    d,
                                    beta,
                                    la,
                                });
                            }
                        }
                    }
                }
            }
        }
    }
    (out, count)
}

fn same_design(d: &OptimizedDesign, p: &Point) -> bool {
    // The grid values are computed by the same written-out formula, so
    // they agree to rounding.
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
    d.fiber_diameter_mm == p.fiber
        && d.params.notches == p.notches
        && d.params.disks == p.disks
        && close(d.params.disk_diameter_mm, p.d)
        && close(d.params.offset_angle_deg, p.beta)
        && close(d.params.length_mm, p.la)
}

#[test]
fn max_force_on_the_grid_equals_brute_force() {
    for drive in [Drive::AUSTENITE, Drive::MARTENSITE] {
        let p = problem(drive, small_grid());
        let opt = Optimizer::new(&p).unwrap();
        let r = opt.run(Goal::MaxForce, &NO_REFINE).unwrap();
        let (pts, count) = brute_force(&p);
        assert_eq!(r.evaluated, count);
        assert_eq!(r.feasible, pts.len() as u64);
        // First maximum in grid order (the optimiser's tie-break is lighter,
        // then grid order; no two grid points here tie in force and mass).
        let best = pts
            .iter()
            .copied()
            .reduce(|a, b| if b.force > a.force { b } else { a })
            .unwrap();
        let got = &r.designs[0];
        assert!(same_design(got, &best), "{got:?} vs {best:?}");
        // Same model evaluated two ways: equal to rounding.
        assert!((got.force_n - best.force).abs() <= 1e-12 * best.force);
        assert!((got.mass_g - best.mass).abs() <= 1e-12 * best.mass);
        // The top list is in decreasing force.
        assert!(r.designs.windows(2).all(|w| w[0].force_n >= w[1].force_n));
    }
}

#[test]
fn min_mass_on_the_grid_equals_brute_force() {
    let mut p = problem(Drive::AUSTENITE, small_grid());
    p.grid.offset_angle = OffsetAngleGrid::NotchMultiples;
    p.limits.max_stress_mpa = Some(300.0);
    let opt = Optimizer::new(&p).unwrap();
    let (pts, count) = brute_force(&p);
    let strongest = pts.iter().map(|q| q.force).fold(0.0, f64::max);
    // Half the strongest force: many designs reach it.
    let need = 0.5 * strongest;
    let r = opt
        .run(Goal::MinMass { force_n: need }, &NO_REFINE)
        .unwrap();
    assert_eq!(r.evaluated, count);
    let best = pts
        .iter()
        .copied()
        .filter(|q| q.force >= need)
        .reduce(|a, b| if b.mass < a.mass { b } else { a })
        .unwrap();
    let got = &r.designs[0];
    assert!(same_design(got, &best), "{got:?} vs {best:?}");
    assert!(got.force_n >= need && got.force_margin.unwrap() >= 0.0);
    assert!((r.strongest.force_n - strongest).abs() <= 1e-12 * strongest);
}

fn check_constraints(p: &OptimizeProblem, r: &OptimizeResult) {
    let max_strain = p.limits.max_fiber_strain.unwrap_or(p.base.max_fiber_strain);
    for d in r.designs.iter().chain([&r.strongest]) {
        assert!(d.fiber_strain <= max_strain, "{d:?}");
        assert!(
            p.limits.max_stress_mpa.is_none_or(|s| d.stress_mpa <= s),
            "{d:?}"
        );
        assert!(d.outer_diameter_mm <= p.envelope.diameter_mm, "{d:?}");
        assert!(
            d.overall_length_mm <= p.envelope.length_mm * (1.0 + 1e-12),
            "{d:?}"
        );
        assert!(d.params.disk_diameter_mm > d.fiber_diameter_mm, "{d:?}");
        assert!(d.force_n.is_finite() && d.mass_g > 0.0, "{d:?}");
        if let Goal::MinMass { force_n } = r.goal {
            assert!(d.force_n >= force_n || std::ptr::eq(d, &r.strongest));
        }
        // The design rebuilt as a spec validates and pulls the reported force.
        let spec = Optimizer::new(p).unwrap().spec_of(d);
        let m = ActuatorModel::new(&spec).unwrap();
        let f = m.force_at(p.stroke_mm, &m.phase(&p.drive).unwrap());
        assert!(
            (f - d.force_n).abs() <= 1e-12 * f.abs(),
            "{f} vs {}",
            d.force_n
        );
    }
}

#[test]
fn every_returned_design_meets_the_constraints_refined_or_not() {
    let mut p = problem(Drive::AUSTENITE, small_grid());
    p.limits = Limits {
        max_fiber_strain: Some(0.02),
        max_stress_mpa: Some(250.0),
        min_notch_pitch_mm: Some(1.0),
    };
    let opt = Optimizer::new(&p).unwrap();
    for goal in [Goal::MaxForce, Goal::MinMass { force_n: 1.0 }, Goal::Pareto] {
        for refine in [false, true] {
            let r = opt
                .run(
                    goal,
                    &RunOptions {
                        top: 4,
                        refine,
                        parallel: true,
                    },
                )
                .unwrap();
            check_constraints(&p, &r);
            for d in &r.designs {
                let pitch =
                    std::f64::consts::PI * d.params.disk_diameter_mm / d.params.notches as f64;
                assert!(pitch >= 1.0 - 1e-12, "{d:?}");
            }
        }
    }
}

#[test]
fn refinement_never_loses_to_the_grid() {
    let p = problem(Drive::AUSTENITE, small_grid());
    let opt = Optimizer::new(&p).unwrap();
    let grid = opt.run(Goal::MaxForce, &NO_REFINE).unwrap();
    let refined = opt
        .run(
            Goal::MaxForce,
            &RunOptions {
                refine: true,
                ..NO_REFINE
            },
        )
        .unwrap();
    assert!(refined.designs[0].force_n >= grid.designs[0].force_n);
    let need = 0.5 * grid.strongest.force_n;
    let g = opt
        .run(Goal::MinMass { force_n: need }, &NO_REFINE)
        .unwrap();
    let r = opt
        .run(
            Goal::MinMass { force_n: need },
            &RunOptions {
                refine: true,
                ..NO_REFINE
            },
        )
        .unwrap();
    assert!(r.designs[0].mass_g <= g.designs[0].mass_g);
}

#[test]
fn pareto_front_is_non_dominated_and_covers_the_grid() {
    let p = problem(Drive::AUSTENITE, small_grid());
    let r = Optimizer::new(&p)
        .unwrap()
        .run(Goal::Pareto, &NO_REFINE)
        .unwrap();
    let front = &r.designs;
    assert!(front.len() >= 2);
    // Sorted by mass up, and then force strictly up: no member dominates another.
    for w in front.windows(2) {
        assert!(
            w[0].mass_g <= w[1].mass_g && w[0].force_n < w[1].force_n,
            "{w:?}"
        );
    }
    for a in front {
        for b in front {
            let dominates = a.force_n >= b.force_n
                && a.mass_g <= b.mass_g
                && (a.force_n > b.force_n || a.mass_g < b.mass_g);
            assert!(!dominates, "{a:?} dominates {b:?}");
        }
    }
    // Every feasible grid point is matched or beaten by a front member.
    let (pts, _) = brute_force(&p);
    let tol = 1e-12; // the same model evaluated two ways
    for q in &pts {
        assert!(
            front
                .iter()
                .any(|f| f.force_n >= q.force * (1.0 - tol) && f.mass_g <= q.mass * (1.0 + tol)),
            "{q:?} is not covered"
        );
    }
    // The strongest design ends the front.
    assert_eq!(front.last().unwrap().force_n, r.strongest.force_n);
}

#[test]
fn parallel_and_serial_give_identical_results() {
    let p = problem(Drive::AUSTENITE, small_grid());
    let opt = Optimizer::new(&p).unwrap();
    for goal in [Goal::MaxForce, Goal::MinMass { force_n: 0.5 }, Goal::Pareto] {
        let par = opt.run(goal, &RunOptions::default()).unwrap();
        let ser = opt
            .run(
                goal,
                &RunOptions {
                    parallel: false,
                    ..RunOptions::default()
                },
            )
            .unwrap();
        assert_eq!(par, ser, "{goal:?}");
    }
}

#[test]
fn min_mass_with_an_impossible_force_reports_the_best_reachable() {
    let p = problem(Drive::AUSTENITE, small_grid());
    let opt = Optimizer::new(&p).unwrap();
    let strongest = opt.run(Goal::MaxForce, &NO_REFINE).unwrap().designs[0].force_n;
    let err = opt
        .run(Goal::MinMass { force_n: 1e6 }, &NO_REFINE)
        .unwrap_err();
    match &err {
        ActuatorError::NoFeasibleDesign {
            best_force_n,
            evaluated,
            ..
        } => {
            assert_eq!(*best_force_n, strongest);
            assert_eq!(*evaluated, opt.grid_size());
        }
        e => panic!("unexpected {e}"),
    }
    assert!(err.to_string().contains("1000000 N"), "{err}");
}

/// The search space contains the thesis's microgripper designs' integers,
/// so with refinement of D, beta and La the optimum pulls at least as much
/// as each hand-made design, at the same drive.
#[test]
fn optimum_in_the_microgripper_envelope_beats_the_thesis_designs() {
    for drive in [Drive::AUSTENITE, Drive::RATED] {
        let mut forces = Vec::new();
        for name in ["microgripper-a", "microgripper-b"] {
            let spec = ActuatorSpec::preset(name).unwrap();
            // The presets fit the envelope: D + fiber = 5.1 mm, La + x = 5.6 mm.
            assert!(spec.disk_diameter_mm + spec.fiber_diameter_mm <= GRIPPER_ENV.diameter_mm);
            assert!(spec.length_mm + GRIPPER_STROKE_MM <= GRIPPER_ENV.length_mm);
            let m = ActuatorModel::new(&spec).unwrap();
            let f = m.force_at(GRIPPER_STROKE_MM, &m.phase(&drive).unwrap());
            forces.push((spec, f));
        }
        let grid = SearchGrid {
            notches: (1, 6),
            disks: (2, 6),
            diameter_points: 6,
            length_points: 10,
            offset_angle: OffsetAngleGrid::Free { points: 10 },
        };
        let mut p = problem(drive, grid);
        p.fiber_diameters_mm = vec![0.1];
        let opt = Optimizer::new(&p).unwrap();
        let r = opt.run(Goal::MaxForce, &RunOptions::default()).unwrap();
        check_constraints(&p, &r);
        for (spec, f) in &forces {
            assert!(
                r.designs[0].force_n >= *f,
                "{drive:?}: {} < {} ({})",
                r.designs[0].force_n,
                f,
                spec.name
            );
            // The same holds with the search pinned to the preset's integers.
            let mut q = p.clone();
            q.grid.notches = (spec.notches, spec.notches);
            q.grid.disks = (spec.disks, spec.disks);
            let best = Optimizer::new(&q)
                .unwrap()
                .run(Goal::MaxForce, &RunOptions::default())
                .unwrap();
            assert!(
                best.designs[0].force_n >= *f,
                "{drive:?} {}: {} < {f}",
                spec.name,
                best.designs[0].force_n
            );
        }
    }
}

#[test]
fn notch_multiple_angles_are_multiples_of_360_over_nn() {
    let mut p = problem(Drive::AUSTENITE, small_grid());
    p.grid.offset_angle = OffsetAngleGrid::NotchMultiples;
    let r = Optimizer::new(&p)
        .unwrap()
        .run(Goal::Pareto, &NO_REFINE)
        .unwrap();
    for d in &r.designs {
        let k = d.params.offset_angle_deg * d.params.notches as f64 / 360.0;
        assert!((k - k.round()).abs() < 1e-9 && k.round() >= 1.0, "{d:?}");
    }
}

#[test]
fn the_grid_counts_are_the_actuators_own_ranges() {
    // Notches 1 to 1000 and disks 2 to 10000 per design (SPEC_RANGES, the
    // ranges of an actuator file), each end of the grid alike; the largest
    // at least the smallest.
    let base = problem(Drive::AUSTENITE, small_grid());
    let refused = |notches: (u32, u32), disks: (u32, u32)| {
        let mut p = base.clone();
        p.grid.notches = notches;
        p.grid.disks = disks;
        Optimizer::new(&p).unwrap_err().to_string()
    };
    let n = "must be between 1 and 1000 (needs at least 1 notch per disk)";
    let d = "must be between 2 and 10000 (an actuator needs at least 2 disks)";
    assert_eq!(
        refused((0, 3), (2, 3)),
        format!("notches_min = 0 is invalid: {n}")
    );
    assert_eq!(
        refused((1, 1001), (2, 3)),
        format!("notches_max = 1001 is invalid: {n}")
    );
    assert_eq!(
        refused((4, 3), (2, 3)),
        "notches_max = 3 is invalid: must be at least notches_min (4)"
    );
    assert_eq!(
        refused((1, 3), (1, 3)),
        format!("disks_min = 1 is invalid: {d}")
    );
    assert_eq!(
        refused((1, 3), (2, 10001)),
        format!("disks_max = 10001 is invalid: {d}")
    );
    assert_eq!(
        refused((1, 3), (5, 4)),
        "disks_max = 4 is invalid: must be at least disks_min (5)"
    );
}

#[test]
fn bad_inputs_name_the_field() {
    let base = problem(Drive::AUSTENITE, small_grid());
    type Edit = Box<dyn Fn(&mut OptimizeProblem)>;
    let cases: Vec<(Edit, &str)> = vec![
        (
            Box::new(|p| p.envelope.diameter_mm = -1.0),
            "envelope_diameter_mm",
        ),
        (
            Box::new(|p| p.envelope.length_mm = f64::NAN),
            "envelope_length_mm",
        ),
        (Box::new(|p| p.stroke_mm = 0.0), "stroke_mm"),
        (Box::new(|p| p.stroke_mm = 13.0), "stroke_mm"),
        (
            Box::new(|p| p.fiber_diameters_mm = vec![]),
            "fiber_diameters_mm",
        ),
        (
            Box::new(|p| p.fiber_diameters_mm = vec![3.5]),
            "fiber_diameters_mm",
        ),
        (
            Box::new(|p| p.fiber_diameters_mm = vec![0.1, 0.1]),
            "fiber_diameters_mm",
        ),
        (Box::new(|p| p.grid.notches = (0, 3)), "notches_min"),
        (Box::new(|p| p.grid.notches = (4, 3)), "notches_max"),
        (Box::new(|p| p.grid.disks = (1, 3)), "disks_min"),
        (Box::new(|p| p.grid.length_points = 0), "length_points"),
        (Box::new(|p| p.grid.diameter_points = 0), "diameter_points"),
        (
            Box::new(|p| p.grid.offset_angle = OffsetAngleGrid::Free { points: 0 }),
            "offset_angle_points",
        ),
        (
            Box::new(|p| p.limits.max_fiber_strain = Some(0.0)),
            "max_fiber_strain",
        ),
        (
            Box::new(|p| p.limits.max_stress_mpa = Some(-5.0)),
            "max_stress_mpa",
        ),
        (
            Box::new(|p| p.limits.min_notch_pitch_mm = Some(f64::INFINITY)),
            "min_notch_pitch_mm",
        ),
        (Box::new(|p| p.drive = Drive::Fraction(1.5)), "rm"),
        (
            Box::new(|p| {
                p.grid.notches = (1, 1);
                p.grid.offset_angle = OffsetAngleGrid::NotchMultiples;
            }),
            "grid",
        ),
        (
            Box::new(|p| {
                p.base.spring_rate_n_per_mm = 1.0;
                p.base.spring_free_gap_mm = 10.0;
            }),
            "spring_rate_n_per_mm",
        ),
    ];
    for (edit, field) in cases {
        let mut p = base.clone();
        edit(&mut p);
        let err = Optimizer::new(&p).unwrap_err().to_string();
        assert!(err.contains(field), "expected '{field}' in: {err}");
    }
    let opt = Optimizer::new(&base).unwrap();
    let err = opt
        .run(Goal::MinMass { force_n: -1.0 }, &NO_REFINE)
        .unwrap_err()
        .to_string();
    assert!(err.contains("force_n"), "{err}");
    let err = opt
        .run(
            Goal::MaxForce,
            &RunOptions {
                top: 0,
                ..NO_REFINE
            },
        )
        .unwrap_err()
        .to_string();
    assert!(err.contains("top"), "{err}");
}

/// A search split into blocks of work units (as `optimize --shard K/N`
/// splits it over machines), finished from the blocks' partials in a
/// shuffled order, is the unsplit search exactly: every goal, refined or
/// not. The blocks are uneven on purpose (1, 10 and the rest of 32 units).
#[test]
fn a_search_split_into_blocks_finishes_to_the_unsplit_result() {
    let p = problem(Drive::AUSTENITE, small_grid());
    let opt = Optimizer::new(&p).unwrap();
    let n = opt.work_units();
    assert_eq!(n, 2 * 4 * 4); // 2 fiber diameters x Nn 2..5 x Ns 2..5
    let none = |_: u64| {};
    for goal in [Goal::MaxForce, Goal::MinMass { force_n: 0.5 }, Goal::Pareto] {
        for refine in [false, true] {
            let opts = RunOptions {
                top: 4,
                refine,
                parallel: true,
            };
            let whole = opt.run(goal, &opts).unwrap();
            let blocks = [11..n, 0..1, 1..11];
            let parts: Vec<_> = blocks
                .iter()
                .map(|b| opt.search(goal, &opts, b.clone(), &none).unwrap())
                .collect();
            assert_eq!(
                parts.iter().map(|p| p.evaluated).sum::<u64>(),
                whole.evaluated
            );
            let split = opt.finish(goal, &opts, &parts).unwrap();
            assert_eq!(split, whole, "{goal:?}, refine {refine}");
        }
    }
    // A range beyond the units is refused, not a panic.
    assert!(
        opt.search(Goal::MaxForce, &NO_REFINE, 0..n + 1, &none)
            .is_err()
    );
}
