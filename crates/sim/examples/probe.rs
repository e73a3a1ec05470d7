// Throwaway: ns per step of a scenario.
use smact_sim::*;
fn main() {
    let text = std::fs::read_to_string(std::env::args().nth(1).unwrap()).unwrap();
    let n: u64 = std::env::args()
        .nth(2)
        .map(|s| s.parse().unwrap())
        .unwrap_or(50_000);
    let doc = ScenarioDoc::parse(&text).unwrap();
    let sim = Simulator::new(&doc.scenario().unwrap()).unwrap();
    let mut s = sim.initial_state().unwrap();
    let t = std::time::Instant::now();
    for _ in 0..n {
        sim.step(&mut s).unwrap();
    }
    let el = t.elapsed().as_secs_f64();
    println!(
        "{n} steps {:.1} ns/step stroke {}",
        el / n as f64 * 1e9,
        s.actuators[0].stroke_mm
    );
}
