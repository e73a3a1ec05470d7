// Throwaway: hash every sample of every step of the given scenarios.
use smact_sim::*;
use std::hash::{Hash, Hasher};
fn main() {
    for path in std::env::args().skip(1) {
        let text = std::fs::read_to_string(&path).unwrap();
        let doc = ScenarioDoc::parse(&text).unwrap();
        let Ok(sc) = doc.scenario() else {
            println!("{path}: skip");
            continue;
        };
        let Ok(sim) = Simulator::new(&sc) else {
            println!("{path}: skip");
            continue;
        };
        let mut s = sim.initial_state().unwrap();
        let mut h = std::collections::hash_map::DefaultHasher::new();
        for _ in 0..sim.steps() {
            sim.step(&mut s).unwrap();
            let smp = sim.sample(&s);
            smp.time_s.to_bits().hash(&mut h);
            for a in smp.actuators() {
                for v in [
                    a.temperature_c,
                    a.rm,
                    a.stress_mpa,
                    a.strain,
                    a.force_n,
                    a.stroke_mm,
                    a.energy_j,
                ] {
                    v.to_bits().hash(&mut h);
                }
            }
        }
        println!("{path}: {} steps {:016x}", sim.steps(), h.finish());
    }
}
