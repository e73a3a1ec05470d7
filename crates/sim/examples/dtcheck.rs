use smact_sim::*;
fn run(text: &str, dt: f64, every: u64) -> Vec<Sample> {
    let mut doc = ScenarioDoc::parse(text).unwrap();
    doc.remove("sweep");
    doc.set_assignment(&format!("time.step_s={dt}")).unwrap();
    let sc = doc.scenario().unwrap();
    let sim = Simulator::new(&sc).unwrap();
    let mut rec = Recorder::new(every, sim.steps());
    sim.run(&mut rec).unwrap();
    rec.samples
}
fn main() {
    let text = std::fs::read_to_string(std::env::args().nth(1).unwrap()).unwrap();
    let base = 1e-4;
    let r0 = run(&text, base / 4.0, 40);
    for (dt, every) in [(base, 10), (base / 2.0, 20)] {
        let r = run(&text, dt, every);
        let mut worst = (0.0, 0.0);
        for (a, b) in r.iter().zip(&r0) {
            let d = (a.actuators[0].contraction_mm - b.actuators[0].contraction_mm).abs();
            if d > worst.0 {
                worst = (d, a.time_s);
            }
        }
        println!("dt {dt}: worst {:.3e} at t {:.4}", worst.0, worst.1);
    }
}
