//! Simulated steps per second.
//!
//! Run: `cargo bench -p smact-sim --bench sim`. Each benchmark steps a
//! compiled scenario (`Simulator::step` on a `SimState`, no output) for a
//! fixed number of steps, so the throughput is steps per second:
//!
//! * `single_force/*`: one prototype actuator against a 3 N dead weight,
//!   driven by a pulse train (12 A, 60 ms every 0.5 s) that heats it through
//!   the transformation and lets it cool back: lag, contraction, minor-loop
//!   cooling and the quiet phases in their natural proportions;
//!   `single_force/off` has no current (the cheapest path).
//! * `pair/*`: the prototype antagonistic pair (two actuators) on the
//!   thesis's 7.8 A, 50 ms pulse.
//! * `single_mass`: the dead weight with a 10 g mass (sub-stepped dynamics).
//! * `steps/*`: the single-actuator case for 1e3 to 1e6 steps (cost per step
//!   should not depend on the length of the run).
//! * `run_null_sink`: the whole `Simulator::run` (summary tracking included).
//! * `control/*`: the closed-loop examples (examples/control-*.toml: the
//!   prototype pair with a 7 g mass, 5 ms samples, set point 1.0 mm) in their
//!   steady limit cycle; `predictive` steps up to two copies of the state
//!   100 steps ahead at every sample (every 50 steps); `*_quasi_static`
//!   without the mass.
//! * `external/*`: the controller in the loop against the scheduled run, in
//!   the same process: `scheduled` is `Simulator::step`, `with_current` is
//!   `Simulator::step_with_current` fed the schedule's own current looked up
//!   by the caller (`Schedule::current_at`, what a caller's controller would
//!   compute in its place), on the single case and the pair; their ratio is
//!   the cost of the external path (it computes the same states bit for bit).
//!   `advance_1ms` is `Simulator::advance` by 10 steps at a time (an FMU's
//!   `doStep`) with a constant current, against `with_current/constant`.
//! * `reference/*`: a bare loop of the same simplified physics as the dead
//!   weight (exact linear thermal step under the same pulse train, the
//!   logistic major loops of the thesis fiber's phase model with a branch
//!   switch but no minor-loop memory, the stress fixed at the dead weight's
//!   rest stress, strain by the mixture rule), beside smact's own
//!   `single_force/pulse_train`, in the same process: their ratio is
//!   smact's speed as a fraction of the bare arithmetic (issue 13's goal: 0.6).
//!   `fiber_floor` is the floor of an exact step of the full model: the
//!   same pulse train and fixed stress, but smact's own thermal step and
//!   fiber settle (`FiberModel::step_stress_prepared`: the phase with its
//!   minor loops and the strain with its memory), with no equilibrium, no
//!   schedule and no bookkeeping. A dead-weight step does at least this
//!   (its stress moves with the stroke, so a moving step settles more than
//!   once), so its ratio to the bare loop bounds smact's. `pair_floor` is
//!   the same for the pair: both fibers' thermal steps and self-consistent
//!   stress solves at fixed strains (the pulse train of `pair/pulse_train`
//!   on the driven one), the least an exact pair step does (one trial
//!   stroke), beside `smact_pair`, the pair's own steps.
//! * `batch/*`: 1024 lanes of the dead weight (load 2.5-3.5 N, room 15-35 C,
//!   heating constant +-10 % across lanes), 2000 steps of 1e-4 s on the
//!   pulse train (the first 0.2 s: lag and transformation, the costly part),
//!   throughput in actuator-steps (the fresh batch is cloned outside the
//!   timing): `scalar_loop` steps the same simulators one
//!   after another with `Simulator::step` (the reference), `serial` is
//!   `Batch::step_scheduled` on one thread (all lanes swept once per step),
//!   `parallel` on rayon's pool, `run_serial`/`run_parallel` are
//!   `Batch::run_scheduled` (each block of lanes runs all its steps).

use criterion::{BatchSize, BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use smact_sim::{Batch, Inputs, NullSink, ScenarioDoc, Simulator};
use std::hint::black_box;
use std::time::Duration;

const SINGLE: &str = r#"
    [actuator]
    preset = "thesis-prototype"
    [load]
    kind = "constant-force"
    force_n = 3.0
    [input]
    kind = "pulse-train"
    amplitude_a = 12.0
    width_s = 0.06
    period_s = 0.5
    [time]
    duration_s = 100.0
    step_s = 1e-4
"#;

const PAIR: &str = r#"
    [actuator]
    preset = "thesis-prototype"
    initial_temperature_c = 80.0
    [load]
    kind = "antagonist"
    prestretch_mm = 6.0
    [load.actuator]
    preset = "thesis-prototype"
    [input]
    kind = "pulse-train"
    amplitude_a = 7.8
    width_s = 0.05
    period_s = 0.5
    [time]
    duration_s = 100.0
    step_s = 1e-4
"#;

const SWITCHING: &str = include_str!("../../../examples/control-switching.toml");
const PREDICTIVE: &str = include_str!("../../../examples/control-predictive.toml");
const PID: &str = include_str!("../../../examples/control-pid.toml");

fn sim(text: &str, sets: &[&str]) -> Simulator {
    let mut doc = ScenarioDoc::parse(text).unwrap();
    for s in sets {
        doc.set_assignment(s).unwrap();
    }
    Simulator::new(&doc.scenario().unwrap()).unwrap()
}

fn steps(sim: &Simulator, n: u64) -> f64 {
    let mut s = sim.initial_state().unwrap();
    for _ in 0..n {
        sim.step(&mut s).unwrap();
    }
    black_box(s.actuators[0].stroke_mm)
}

/// `n` steps with the current given by the caller: the schedule's own.
fn steps_with_current(sim: &Simulator, n: u64) -> f64 {
    let mut s = sim.initial_state().unwrap();
    let mut cursor = 0;
    for _ in 0..n {
        let i = sim.schedule().current_at(&mut cursor, s.time_s);
        sim.step_with_current(&mut s, i).unwrap();
    }
    black_box(s.actuators[0].stroke_mm)
}

fn bench_external(c: &mut Criterion) {
    const N: u64 = 50_000;
    let mut g = c.benchmark_group("external");
    g.throughput(Throughput::Elements(N));
    for (name, text) in [("single", SINGLE), ("pair", PAIR)] {
        let sim = sim(text, &[]);
        g.bench_function(format!("{name}/scheduled"), |b| b.iter(|| steps(&sim, N)));
        g.bench_function(format!("{name}/with_current"), |b| {
            b.iter(|| steps_with_current(&sim, N))
        });
    }
    // The caller's constant 6 A (the scenario's schedule unused).
    let constant = sim(SINGLE, &[]);
    g.bench_function("single/with_current/constant", |b| {
        b.iter(|| {
            let mut s = constant.initial_state().unwrap();
            for _ in 0..N {
                constant.step_with_current(&mut s, 6.0).unwrap();
            }
            black_box(s.actuators[0].stroke_mm)
        })
    });
    g.bench_function("single/advance_1ms/constant", |b| {
        b.iter(|| {
            let mut s = constant.initial_state().unwrap();
            let h = 10.0 * constant.step_s();
            for _ in 0..N / 10 {
                constant.advance(&mut s, Inputs::current(6.0), h).unwrap();
            }
            black_box(s.actuators[0].stroke_mm)
        })
    });
    g.finish();
}

/// The bare reference loop: `n` steps of the simplified dead-load physics
/// of the prototype's fiber, written out with no solver, no schedule and no
/// state struct. Returns the last strain (so nothing is optimised away).
fn bare_loop(sim: &Simulator, n: u64) -> f64 {
    let a = &sim.actuators()[0];
    let fm = &a.model.fiber;
    let (th, ph, mech) = (&fm.thermal, &fm.phase, &fm.mech);
    let dt = sim.step_s();
    let decay = (-th.a * dt).exp();
    let i_on = a.model.fiber_current_a(12.0);
    let s0 = sim.initial_state().unwrap().actuators[0].fiber;
    let sigma = s0.stress_mpa;
    let (mut t, mut rm, mut heating, mut eps) = (s0.temperature_c, s0.rm(), true, 0.0);
    for k in 0..n {
        // 12 A for 60 ms of every 0.5 s (5000 steps), as the scenario.
        let i = if k % 5000 < 600 { i_on } else { 0.0 };
        let t_ss = th.ambient_c + th.c * i * i / th.a;
        t = t_ss + (t - t_ss) * decay;
        let tg = t - ph.cm_c_per_mpa * sigma;
        let (heat, cool) = (
            1.0 / (1.0 + (ph.k_heat * (tg - ph.t0_heat_c)).exp()),
            1.0 / (1.0 + (-ph.k_cool * (tg - ph.t0_cool_c)).exp()),
        );
        heating = if heating {
            i > 0.0 || heat < rm
        } else {
            i > 0.0
        };
        rm = if heating {
            rm.min(heat)
        } else {
            rm.max(1.0 - cool)
        };
        eps = sigma * (rm / mech.em + (1.0 - rm) / mech.ep);
    }
    black_box(eps + rm)
}

/// The fiber floor: `n` steps of the bare loop's pulse train at its fixed
/// stress through smact's own thermal step and fiber settle. Returns the
/// last strain and fraction (so nothing is optimised away).
fn fiber_floor(sim: &Simulator, n: u64) -> f64 {
    let a = &sim.actuators()[0];
    let fm = &a.model.fiber;
    let k = fm.thermal.prepare(sim.step_s());
    let i_on = a.model.fiber_current_a(12.0);
    let mut s = sim.initial_state().unwrap().actuators[0].fiber;
    let sigma = s.stress_mpa;
    for j in 0..n {
        let i = if j % 5000 < 600 { i_on } else { 0.0 };
        fm.step_stress_prepared(&mut s, i, &k, sigma);
    }
    black_box(s.strain + s.rm())
}

/// The pair's floor: `n` steps of both fibers of the pair at their initial
/// strains, the driven one on the pair's pulse train (7.8 A for 50 ms of
/// every 0.5 s), through smact's thermal step and self-consistent stress
/// solve (`FiberModel::settle_strain_adiabatic`). Returns the last stresses.
fn pair_floor(sim: &Simulator, n: u64) -> f64 {
    let s0 = sim.initial_state().unwrap();
    let (a, b) = (&sim.actuators()[0].model, &sim.actuators()[1].model);
    let (ka, kb) = (
        a.fiber.thermal.prepare(sim.step_s()),
        b.fiber.thermal.prepare(sim.step_s()),
    );
    let i_on = a.fiber_current_a(7.8);
    let (mut fa, mut fb) = (s0.actuators[0].fiber, s0.actuators[1].fiber);
    let (ea, eb) = (fa.strain, fb.strain);
    for j in 0..n {
        let i = if j % 5000 < 500 { i_on } else { 0.0 };
        fa.temperature_c = a
            .fiber
            .thermal
            .step_prepared(fa.temperature_c, i, fa.phase.rm, &ka);
        a.fiber.settle_strain_adiabatic(&mut fa, ea);
        fb.temperature_c = b
            .fiber
            .thermal
            .step_prepared(fb.temperature_c, 0.0, fb.phase.rm, &kb);
        b.fiber.settle_strain_adiabatic(&mut fb, eb);
    }
    black_box(fa.stress_mpa + fb.stress_mpa)
}

fn bench_reference(c: &mut Criterion) {
    const N: u64 = 50_000;
    let mut g = c.benchmark_group("reference");
    g.throughput(Throughput::Elements(N));
    let single = sim(SINGLE, &[]);
    g.bench_function("bare_loop", |b| b.iter(|| bare_loop(&single, N)));
    g.bench_function("fiber_floor", |b| b.iter(|| fiber_floor(&single, N)));
    g.bench_function("smact_single_force", |b| b.iter(|| steps(&single, N)));
    let pair = sim(PAIR, &[]);
    g.bench_function("pair_floor", |b| b.iter(|| pair_floor(&pair, N)));
    g.bench_function("smact_pair", |b| b.iter(|| steps(&pair, N)));
    g.finish();
}

fn bench_batch(c: &mut Criterion) {
    const LANES: usize = 1024;
    const STEPS: u64 = 2000;
    let sims: Vec<Simulator> = (0..LANES)
        .map(|i| {
            let u = i as f64 / LANES as f64;
            sim(
                SINGLE,
                &[
                    &format!("load.force_n={}", 2.5 + u),
                    &format!(
                        "actuator.ambient_c={}",
                        15.0 + 20.0 * ((7 * i) % LANES) as f64 / LANES as f64
                    ),
                    &format!(
                        "actuator.thermal_c_c_per_a2s={}",
                        2120.0 * (0.9 + 0.2 * ((13 * i) % LANES) as f64 / LANES as f64)
                    ),
                ],
            )
        })
        .collect();
    let mut g = c.benchmark_group("batch");
    g.throughput(Throughput::Elements(LANES as u64 * STEPS));
    g.bench_function("scalar_loop", |b| {
        b.iter(|| {
            let mut acc = 0.0;
            for sim in &sims {
                acc += steps(sim, STEPS);
            }
            black_box(acc)
        })
    });
    for (name, parallel) in [("run_serial", false), ("run_parallel", true)] {
        let batch = Batch::new(sims.clone()).unwrap().with_parallel(parallel);
        g.bench_function(name, |b| {
            b.iter_batched(
                || batch.clone(),
                |mut batch| {
                    batch.run_scheduled(STEPS).unwrap();
                    black_box(batch.states()[0].actuators[0].stroke_mm)
                },
                BatchSize::LargeInput,
            )
        });
    }
    for (name, parallel) in [("serial", false), ("parallel", true)] {
        let batch = Batch::new(sims.clone()).unwrap().with_parallel(parallel);
        g.bench_function(name, |b| {
            b.iter_batched(
                || batch.clone(),
                |mut batch| {
                    for _ in 0..STEPS {
                        batch.step_scheduled().unwrap();
                    }
                    black_box(batch.states()[0].actuators[0].stroke_mm)
                },
                BatchSize::LargeInput,
            )
        });
    }
    g.finish();
}

fn bench(c: &mut Criterion) {
    // One pulse period of the single case is 5000 steps; 50 000 = 10 periods.
    const N: u64 = 50_000;
    let mut g = c.benchmark_group("sim_steps");
    g.throughput(Throughput::Elements(N));
    let single = sim(SINGLE, &[]);
    g.bench_function("single_force/pulse_train", |b| b.iter(|| steps(&single, N)));
    let off = sim(SINGLE, &["input.kind=\"off\""]);
    g.bench_function("single_force/off", |b| b.iter(|| steps(&off, N)));
    let pair = sim(PAIR, &[]);
    g.bench_function("pair/pulse_train", |b| b.iter(|| steps(&pair, N)));
    let mass = sim(SINGLE, &["dynamics.mass_g=10.0"]);
    g.bench_function("single_mass/pulse_train", |b| b.iter(|| steps(&mass, N)));
    let run_sim = sim(SINGLE, &["time.duration_s=4.0"]);
    g.bench_function("run_null_sink", |b| {
        b.iter(|| black_box(run_sim.run(&mut NullSink).unwrap().peak_contraction_mm))
    });
    for (name, text) in [
        ("switching", SWITCHING),
        ("predictive", PREDICTIVE),
        ("pid", PID),
    ] {
        let long = ["time.duration_s=100.0", "input.window_s=1.0"];
        let ctl = sim(text, &long);
        g.bench_function(format!("control/{name}"), |b| b.iter(|| steps(&ctl, N)));
        let mut doc = ScenarioDoc::parse(text).unwrap();
        doc.remove("dynamics");
        for s in long {
            doc.set_assignment(s).unwrap();
        }
        let qs = Simulator::new(&doc.scenario().unwrap()).unwrap();
        g.bench_function(format!("control/{name}_quasi_static"), |b| {
            b.iter(|| steps(&qs, N))
        });
    }
    g.finish();

    let mut g = c.benchmark_group("sim_steps_scaling");
    for n in [1_000u64, 10_000, 100_000, 1_000_000] {
        g.throughput(Throughput::Elements(n));
        g.bench_with_input(BenchmarkId::new("single_force", n), &n, |b, &n| {
            b.iter(|| steps(&single, n))
        });
        if n <= 100_000 {
            g.bench_with_input(BenchmarkId::new("pair", n), &n, |b, &n| {
                b.iter(|| steps(&pair, n))
            });
        }
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(2)).sample_size(20);
    targets = bench, bench_external, bench_reference, bench_batch
}
criterion_main!(benches);
