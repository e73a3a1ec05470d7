//! The closed-loop comparison figure of docs/VALIDATION-sim.md: the
//! switching, the predictive and the PID law on the prototype pair
//! (examples/control-*.toml), contraction over the whole run, the steady
//! window, and the supply current in the window.
//!
//! `cargo run --release -p smact-sim --example control_figure -- docs/sim/control.png`
use smact_plot::{Figure, ImageFormat, Panel, Series};
use smact_sim::{Recorder, ScenarioDoc, Simulator};

const SWITCHING: &str = include_str!("../../../examples/control-switching.toml");
const PREDICTIVE: &str = include_str!("../../../examples/control-predictive.toml");
const PID: &str = include_str!("../../../examples/control-pid.toml");

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "control.png".into());
    let mut whole = Panel::new("Contraction, set point 1.0 mm", "time_s", "contraction_mm");
    let mut zoom = Panel::new("Steady window (last 2 s)", "time_s", "contraction_mm");
    let mut current = Panel::new("Supply current, last 0.2 s", "time_s", "current_A");
    for (name, text, rgb) in [
        ("switching", SWITCHING, (200, 40, 40)),
        ("predictive", PREDICTIVE, (30, 90, 200)),
        ("pid", PID, (30, 150, 60)),
    ] {
        let sim = Simulator::new(&ScenarioDoc::parse(text)?.scenario()?)?;
        let mut rec = Recorder::new(1, sim.steps());
        let s = sim.run(&mut rec)?;
        let c = s.control.as_ref().expect("controlled");
        println!(
            "{name}: limit_cycle_pp_mm {:.4} window [{:.4}, {:.4}] overshoot_mm {:.4} rms_error_mm {:.4} \
             steady_rms_error_mm {:.4} switches {} energy_j {:.2}",
            c.limit_cycle_pp_mm,
            c.window_min_mm,
            c.window_max_mm,
            c.overshoot_mm,
            c.rms_error_mm,
            c.steady_rms_error_mm,
            c.window_switches,
            s.energy_j
        );
        let t_end = sim.duration_s();
        let pts = |from: f64, f: fn(&smact_sim::Sample) -> f64, stride: usize| {
            rec.samples
                .iter()
                .filter(|x| x.time_s >= from)
                .step_by(stride)
                .map(|x| (x.time_s, f(x)))
                .collect::<Vec<_>>()
        };
        let pp = c.limit_cycle_pp_mm;
        let label = if pp >= 1e-3 {
            format!("{name} (pp {pp:.3} mm)")
        } else {
            format!("{name} (pp {pp:.1e} mm)")
        };
        whole = whole.with(
            Series::line(name, pts(0.0, |x| x.actuators[0].contraction_mm, 10))
                .color(rgb.0, rgb.1, rgb.2),
        );
        zoom = zoom.with(
            Series::line(
                label,
                pts(t_end - 2.0, |x| x.actuators[0].contraction_mm, 1),
            )
            .color(rgb.0, rgb.1, rgb.2),
        );
        current = current.with(
            Series::line(
                name,
                pts(t_end - 0.2, |x| x.actuators[0].supply_current_a, 1),
            )
            .color(rgb.0, rgb.1, rgb.2),
        );
    }
    let target =
        |a: f64, b: f64| Series::dashed("set point", vec![(a, 1.0), (b, 1.0)]).color(0, 0, 0);
    whole = whole.with(target(0.0, 5.0)).x_range(0.0, 1.0);
    zoom = zoom.with(target(3.0, 5.0));
    let fig = Figure::row(
        "Prototype pair under closed-loop control (thesis Ch. 6): switching, predictive and PID laws",
        vec![whole, zoom, current],
    );
    std::fs::write(
        &out,
        fig.render(ImageFormat::from_path(&out).unwrap_or(ImageFormat::Png))?,
    )?;
    println!("wrote {out}");
    Ok(())
}
