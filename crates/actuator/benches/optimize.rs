//! Throughput of the design optimiser: geometries evaluated per second.
//!
//! Run: `cargo bench -p smact-actuator --bench optimize`.
//! * `optimize/austenite_{serial,parallel}`: max-force search of the
//!   microgripper envelope (6 mm x 13 mm, 0.3 mm stroke) on a grid of
//!   684,288 geometries, Austenite (a fixed fraction: closed-form stress),
//!   without refinement, so the figure is the grid's evaluation rate.
//! * `optimize/rated_{serial,parallel}`: the same at the rated current
//!   (stress-induced Martensite solved per geometry), on a grid of 57,024.
//! * `optimize/pareto_austenite_parallel`: the Pareto goal (front upkeep).

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use smact_actuator::optimize::{
    Envelope, Goal, OffsetAngleGrid, OptimizeProblem, Optimizer, RunOptions, SearchGrid,
};
use smact_actuator::{ActuatorSpec, Drive};

fn optimizer(drive: Drive, grid: SearchGrid) -> Optimizer {
    let mut p = OptimizeProblem::new(
        ActuatorSpec::preset("microgripper-a").unwrap(),
        Envelope {
            diameter_mm: 6.0,
            length_mm: 13.0,
        },
        0.3,
        drive,
    );
    p.grid = grid;
    Optimizer::new(&p).unwrap()
}

fn bench(c: &mut Criterion) {
    let big = SearchGrid {
        notches: (1, 12),
        disks: (2, 12),
        diameter_points: 12,
        length_points: 24,
        offset_angle: OffsetAngleGrid::Free { points: 18 },
    };
    let small = SearchGrid {
        diameter_points: 6,
        length_points: 12,
        offset_angle: OffsetAngleGrid::Free { points: 6 },
        ..big
    };
    let mut g = c.benchmark_group("optimize");
    g.sample_size(10);
    for (name, drive, grid) in [
        ("austenite", Drive::AUSTENITE, big),
        ("rated", Drive::RATED, small),
    ] {
        let o = optimizer(drive, grid);
        g.throughput(Throughput::Elements(o.grid_size()));
        for parallel in [false, true] {
            let opts = RunOptions {
                top: 5,
                refine: false,
                parallel,
            };
            let label = format!("{name}_{}", if parallel { "parallel" } else { "serial" });
            g.bench_function(label, |b| b.iter(|| o.run(Goal::MaxForce, &opts).unwrap()));
        }
    }
    let o = optimizer(Drive::AUSTENITE, big);
    g.throughput(Throughput::Elements(o.grid_size()));
    g.bench_function("pareto_austenite_parallel", |b| {
        b.iter(|| o.run(Goal::Pareto, &RunOptions::default()).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
