//! Quick steps-per-second probe (the criterion bench is the reference):
//! `cargo run --release -p smact-sim --example steprate`.
use smact_sim::{ScenarioDoc, Simulator};
use std::time::Instant;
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
    duration_s = 1000.0
    step_s = 1e-4
"#;
fn main() {
    for sets in [
        vec![],
        vec!["input.kind=\"off\""],
        vec![
            "load.kind=\"antagonist\"",
            "load.prestretch_mm=6.0",
            "load.actuator.preset=\"thesis-prototype\"",
            "actuator.initial_temperature_c=80",
        ],
    ] {
        let mut doc = ScenarioDoc::parse(SINGLE).unwrap();
        if sets.len() > 1 {
            doc.remove("load");
        }
        for s in &sets {
            doc.set_assignment(s).unwrap();
        }
        let sim = Simulator::new(&doc.scenario().unwrap()).unwrap();
        let n = if sets.len() > 1 { 400_000 } else { 4_000_000 };
        let mut best = f64::INFINITY;
        for _ in 0..5 {
            let mut s = sim.initial_state().unwrap();
            let t = Instant::now();
            for _ in 0..n {
                sim.step(&mut s).unwrap();
            }
            best = best.min(t.elapsed().as_secs_f64() / n as f64);
            std::hint::black_box(s);
        }
        println!(
            "{sets:?}: {:.1} ns/step, {:.2} M steps/s",
            best * 1e9,
            1e-6 / best
        );
    }
}
