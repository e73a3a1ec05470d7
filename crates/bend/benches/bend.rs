//! Strain evaluation per pose of the bending actuator.
//!
//! `cargo bench -p smact-bend --bench bend`

use criterion::{Criterion, criterion_group, criterion_main};
use smact_bend::{
    Actuator, Bend, BendAngle, BendConfig, BentActuator, DisksConfig, Preset, StrainLimits,
    WeaveConfig, reachable_angle,
};
use std::hint::black_box;

/// 100 disks 1 mm apart, 24 notches, 6 pairs = 12 zig-zag fibers.
fn hundred_disks() -> Actuator {
    BendConfig {
        disks: DisksConfig::Regular {
            count: 100,
            spacing_mm: 1.0,
            diameter_mm: 10.0,
            notch_count: 24,
            first_notch_deg: 7.5,
        },
        weave: WeaveConfig::BendingPairs {
            pairs: 6,
            beta_deg: 15.0,
            first_pair_deg: 0.0,
        },
        backbone: None,
        fibers: None,
    }
    .build()
    .unwrap()
}

fn bench(c: &mut Criterion) {
    let big = hundred_disks();
    assert_eq!(big.weave().fibers().len(), 12);
    let bend = Bend::from_degrees(37.0, BendAngle::Total(60.0)).unwrap();
    let mut work = BentActuator::default();
    c.bench_function("pose+strain 100 disks 12 fibers (bend_into)", |b| {
        b.iter(|| {
            big.bend_into(black_box(&bend), &mut work).unwrap();
            black_box(work.fiber_strain(0))
        })
    });
    c.bench_function("pose+strain 100 disks 12 fibers (bend, allocating)", |b| {
        b.iter(|| black_box(big.bend(black_box(&bend)).unwrap().fiber_strain(0)))
    });
    let three = Preset::ThreePair.actuator();
    c.bench_function("pose+strain three-pair preset (11 disks, 6 fibers)", |b| {
        b.iter(|| {
            three.bend_into(black_box(&bend), &mut work).unwrap();
            black_box(work.fiber_strain(0))
        })
    });
    c.bench_function("reachable angle, one direction, three-pair preset", |b| {
        b.iter(|| {
            reachable_angle(
                &three,
                black_box(1.0),
                &StrainLimits::default(),
                BendAngle::Total(std::f64::consts::PI),
            )
            .unwrap()
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
