//! Criterion benchmark of the bending statics: one full equilibrium solve
//! (72-direction psi grid, theta scan and Illinois, psi refinement).

use criterion::{Criterion, criterion_group, criterion_main};
use smact_bend::{BackboneConfig, FiberMountConfig, Preset, StaticsModel, solve_equilibrium};

fn bench(c: &mut Criterion) {
    let model =
        StaticsModel::new(&BackboneConfig::default(), &FiberMountConfig::default()).unwrap();
    for preset in [Preset::TwoPair, Preset::ThreePair] {
        let act = preset.actuator();
        let mut temps = vec![model.ambient_c(); act.weave().fibers().len()];
        temps[0] = 150.0;
        c.bench_function(&format!("statics/{}/A1=150", preset.name()), |b| {
            b.iter(|| solve_equilibrium(&act, &model, std::hint::black_box(&temps)).unwrap())
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
