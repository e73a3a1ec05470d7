use smact_sim::*;
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let text = std::fs::read_to_string(&args[0]).unwrap();
    let mut doc = ScenarioDoc::parse(&text).unwrap();
    for a in &args[1..] {
        doc.set_assignment(a).unwrap();
    }
    for (v, sc) in doc.expand_sweep().unwrap() {
        let sim = match Simulator::new(&sc) {
            Ok(s) => s,
            Err(e) => {
                println!("{v:?}: {e}");
                continue;
            }
        };
        let mut rec = Recorder::new(sim.steps() / 30, sim.steps());
        let t = std::time::Instant::now();
        let sum = sim.run(&mut rec);
        let el = t.elapsed();
        match sum {
            Ok(s) => {
                println!(
                    "{v:?}: lag {:?} rise {:?} peak {:.4} @ {:.4} final {:.4} Tpk {:.1} minrm {:.3} E {:.4} W {:.5} eff {:?} settle {:?} ({:.1} ns/step)",
                    s.lag_s,
                    s.rise_time_s,
                    s.peak_contraction_mm,
                    s.peak_time_s,
                    s.final_contraction_mm,
                    s.peak_temperature_c,
                    s.min_rm,
                    s.energy_j,
                    s.work_j,
                    s.efficiency,
                    s.settling_time_s,
                    el.as_nanos() as f64 / sim.steps() as f64
                );
                if args.iter().any(|a| a == "trace=1") || std::env::var("TRACE").is_ok() {
                    for smp in &rec.samples {
                        let a = smp.actuators[0];
                        let b = smp.actuators[1];
                        println!(
                            "  t {:.4} I {:.2} T {:.2} rm {:.4} sig {:.2} eps {:.5} F {:.4} x {:.4} c {:.4} | b: T {:.1} rm {:.3} sig {:.2} F {:.4} x {:.4}",
                            smp.time_s,
                            a.supply_current_a,
                            a.temperature_c,
                            a.rm,
                            a.stress_mpa,
                            a.strain,
                            a.force_n,
                            a.stroke_mm,
                            a.contraction_mm,
                            b.temperature_c,
                            b.rm,
                            b.stress_mpa,
                            b.force_n,
                            b.stroke_mm
                        );
                    }
                }
            }
            Err(e) => println!("{v:?}: ERROR {e}"),
        }
    }
}
