// Throwaway: every sample's stroke and temperature of a scenario, as bits-free text.
use smact_sim::*;
fn main() {
    let path = std::env::args().nth(1).unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    let doc = ScenarioDoc::parse(&text).unwrap();
    let sim = Simulator::new(&doc.scenario().unwrap()).unwrap();
    let mut s = sim.initial_state().unwrap();
    for _ in 0..sim.steps() {
        sim.step(&mut s).unwrap();
        let a = sim.sample(&s).actuators[0];
        println!("{:e} {:e} {:e}", a.stroke_mm, a.temperature_c, a.force_n);
    }
}
