//! Cost of force-stroke evaluations and design solves.
//!
//! Run: `cargo bench -p smact-actuator --bench actuator`.
//! * `force_eval/*`: 1000 force evaluations along the prototype's stroke,
//!   with a fixed Martensite fraction (exact and Eq. 4.8 strain) and at the
//!   rated current (stress-induced Martensite solved at each point).
//! * `stroke_at_force/*`: one Eq. 4.9 inversion.
//! * `design/*`: one design solve for all roots (length, diameter) and an
//!   integer scan (disks, 2..400).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use smact_actuator::design::{Constraints, DesignProblem, DesignVariable, Requirement};
use smact_actuator::{ActuatorModel, ActuatorSpec, Drive, StrainModel};
use std::hint::black_box;

const EVALS: u64 = 1000;

fn bench(c: &mut Criterion) {
    let spec = ActuatorSpec::preset("thesis-prototype").unwrap();
    let exact = ActuatorModel::new(&spec).unwrap();
    let linear = exact.with_strain_model(StrainModel::Linear);
    let aus = exact.phase(&Drive::AUSTENITE).unwrap();
    let rated = exact.phase(&Drive::RATED).unwrap();

    let mut g = c.benchmark_group("force_eval");
    g.throughput(Throughput::Elements(EVALS));
    for (name, m, ph) in [
        ("fraction_exact", exact, aus),
        ("fraction_linear", linear, aus),
        ("rated_sim", exact, rated),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                let mut s = 0.0;
                for k in 0..EVALS {
                    s += m.force_at(black_box(k as f64 * 0.004), &ph);
                }
                s
            })
        });
    }
    g.finish();

    let mut g = c.benchmark_group("stroke_at_force");
    g.bench_function("fraction_exact", |b| {
        b.iter(|| exact.stroke_at_force(black_box(3.0), &aus).unwrap())
    });
    g.bench_function("fraction_linear_closed_form", |b| {
        b.iter(|| linear.stroke_at_force(black_box(3.0), &aus).unwrap())
    });
    g.bench_function("rated_sim", |b| {
        b.iter(|| exact.stroke_at_force(black_box(3.0), &rated).unwrap())
    });
    g.finish();

    let mut g = c.benchmark_group("design");
    let req = Requirement {
        force_n: 40.0,
        stroke_mm: 2.5,
        drive: Drive::AUSTENITE,
    };
    let p = DesignProblem::new(&spec, StrainModel::Exact, req, Constraints::default()).unwrap();
    g.bench_function("length_all_roots", |b| {
        b.iter(|| black_box(&p).solve(DesignVariable::Length, None).unwrap())
    });
    g.bench_function("diameter_all_roots", |b| {
        b.iter(|| black_box(&p).solve(DesignVariable::Diameter, None).unwrap())
    });
    g.bench_function("disks_scan_2_400", |b| {
        b.iter(|| black_box(&p).solve(DesignVariable::Disks, None).unwrap())
    });
    let req_r = Requirement {
        force_n: 3.0,
        stroke_mm: 2.5,
        drive: Drive::RATED,
    };
    let pr = DesignProblem::new(&spec, StrainModel::Exact, req_r, Constraints::default()).unwrap();
    g.bench_function("length_all_roots_rated_sim", |b| {
        b.iter(|| black_box(&pr).solve(DesignVariable::Length, None).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
