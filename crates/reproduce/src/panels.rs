//! Physics data as plot panels: the one place where the actuator's figure
//! data ([`Chart`]) and the simulator's response families ([`Family`]) become
//! smact-plot panels, for the reproduction and for the CLI alike.

use smact::actuator::figures::Chart;
use smact::sim::thesis::Family;
use smact_plot::{Panel, Series};

/// A chart of the actuator crate as a panel (dashed curves stay dashed).
pub fn chart_panel(c: &Chart) -> Panel {
    let mut p = Panel::new(c.title.clone(), c.x_label.clone(), c.y_label.clone());
    for curve in &c.curves {
        p = p.with(if curve.dashed {
            Series::dashed(curve.label.clone(), curve.points.clone())
        } else {
            Series::line(curve.label.clone(), curve.points.clone())
        });
    }
    p
}

/// A family of contraction-versus-time responses as a panel, one curve per run.
pub fn family_panel(f: &Family, title: &str) -> Panel {
    let mut p = Panel::new(title, "time_s", "contraction_mm");
    for c in &f.curves {
        p = p.with(Series::line(
            c.label.clone(),
            c.time_s
                .iter()
                .copied()
                .zip(c.contraction_mm.iter().copied())
                .collect(),
        ));
    }
    p
}
