//! Chapter 5: the bending actuator. Fig. 5.5 (graphical simulation of the
//! bend) for the thesis's 4-degree-of-freedom design (two fiber pairs), with
//! the strain of every fiber.

use smact::bend::{Bend, BendAngle, FiberAction, Preset};
use smact_view::{PictureFormat, picture};

use crate::{DataTable, FigureOut, Plot, ReproduceError, Reproduction};

impl From<smact::bend::BendError> for ReproduceError {
    fn from(e: smact::bend::BendError) -> Self {
        ReproduceError::Other(format!("bending model: {e}"))
    }
}

pub(crate) fn add(r: &mut Reproduction) -> Result<(), ReproduceError> {
    let act = Preset::TwoPair.actuator();
    let (psi, theta) = (90.0, 40.0);
    let bend = Bend::from_degrees(psi, BendAngle::Total(theta))?;
    let bent = act.bend(&bend)?;
    let title = "Fig. 5.5: two-pair bending actuator".to_string();
    let draw =
        |f| picture(&act, &bent, &title, f).map_err(|e| ReproduceError::Other(e.to_string()));
    let png = draw(PictureFormat::Png)?;
    let svg = String::from_utf8(draw(PictureFormat::Svg)?)
        .map_err(|e| ReproduceError::Other(e.to_string()))?;
    let mut data = DataTable::new(&["fiber", "fiber_strain", "contracts"]);
    let fibers = act.weave().fibers();
    let (mut contract, mut stretch) = (0, 0);
    for (i, _) in fibers.iter().enumerate() {
        let action = bent.fiber_action(i);
        contract += usize::from(action == FiberAction::Contracts);
        stretch += usize::from(action == FiberAction::Stretched);
        data.rows.push(vec![
            i as f64,
            bent.fiber_strain(i),
            if action == FiberAction::Contracts {
                1.0
            } else {
                0.0
            },
        ]);
    }
    let top = act.disks().len() - 1;
    let turned = bent.disk_turned_rad(top).to_degrees();
    let names: Vec<String> = fibers.iter().map(|f| f.name.clone()).collect();
    r.figures.push(FigureOut {
        id: "fig-5.5".into(),
        number: "5.5".into(),
        caption: "Graphical simulation of bending actuator".into(),
        thesis_says: "The software takes disk centres and notches as input and returns the dynamic strain of each fiber when \
                      the actuator bends theta about any bending axis; Fig. 5.5 shows simulation results graphically."
            .into(),
        model_shows: format!(
            "The two-pair (4 degree-of-freedom) preset bent {theta} deg about the axis at psi = {psi} deg along a \
             constant-curvature backbone (Eq. 5.1-5.9): {contract} of {} fibers ({}) must contract and {stretch} {} \
             stretched; the top disk has turned {turned:.1} deg. `smact bend --preset two-pair --axis-deg {psi} --angle-deg {theta} \
             --view out.html` shows it in 3D.",
            fibers.len(),
            names.join(", "),
            if stretch == 1 { "is" } else { "are" }
        ),
        checks: vec![
            ("the top disk turns by the total bend angle".into(), (turned - theta).abs() < 1e-9),
            ("some fibers contract and some are stretched (inside and outside of the bend)".into(), contract > 0 && stretch > 0),
        ],
        data: data.label(0, fibers.iter().map(|f| f.name.clone()).collect()),
        figure: Plot::Picture { png, svg },
    });
    for (preset, dof, text) in [
        (
            Preset::OnePair,
            2.0,
            "\"only two degree of freedoms\" with one pair",
        ),
        (
            Preset::TwoPair,
            4.0,
            "\"2 pairs of SMA fibers to achieve 4 degree of freedoms\"",
        ),
        (
            Preset::ThreePair,
            6.0,
            "\"3 pairs of SMA fibers to achieve 6 degree of freedoms\"",
        ),
    ] {
        let a = preset.actuator();
        r.claims.push(crate::Claim {
            id: format!("5.1-{}-directions", preset.name()),
            section: "5.1".into(),
            quantity: format!("independently heatable fibers (bending directions) of the {} preset", preset.name()),
            thesis: dof,
            thesis_text: text.into(),
            relation: crate::Relation::About,
            model: a.weave().fibers().len() as f64,
            tolerance: 0.0,
            tolerance_reason: "a count".into(),
            assumptions: "the thesis's 'degrees of freedom' read as bending directions: one per fiber of a mirror pair".into(),
            note: String::new(),
        });
    }
    Ok(())
}
