//! The data of the thesis's Chapter 4 figures, as plain curves (no drawing
//! here: the CLI turns a [`Chart`] into a picture).
//!
//! * Fig. 4.3: force-stroke curves in Martensite as one of `Nn`, `Ns`,
//!   `La`, `D` changes ([`fig_4_3`]).
//! * Fig. 4.4: force at the desired stroke against the length ([`fig_4_4`]).
//! * Fig. 4.5: force at the desired stroke against the number of disks ([`fig_4_5`]).
//! * Fig. 4.6: force-stroke curves of the prototype ([`fig_4_6`]).
//! * Fig. 4.10, 4.11: the Section 4.5 studies ([`crate::compare`]).
//! * Section 4.4's numbers: [`prototype_numbers`].
//!
//! Fig. 4.3-4.5 are drawn for the prototype (the thesis does not say which
//! design it used); the base and the values changed are stated in each title.

use serde::Serialize;

use crate::design::{Constraints, DesignProblem, DesignVariable, Requirement};
use crate::drive::Drive;
use crate::error::ActuatorError;
use crate::geometry::StrainModel;
use crate::model::ActuatorModel;
use crate::spec::ActuatorSpec;

/// One named curve, `(x, y)` in the chart's units.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Curve {
    /// Legend label.
    pub label: String,
    /// Points.
    pub points: Vec<(f64, f64)>,
    /// Drawn dashed (secondary curves: Martensite, references).
    pub dashed: bool,
}

/// The data of one panel: curves with axis labels that carry units.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Chart {
    /// Title.
    pub title: String,
    /// X axis label, with unit.
    pub x_label: String,
    /// Y axis label, with unit.
    pub y_label: String,
    /// Curves.
    pub curves: Vec<Curve>,
}

fn prototype(strain_model: StrainModel) -> Result<(ActuatorSpec, ActuatorModel), ActuatorError> {
    let spec = ActuatorSpec::preset("thesis-prototype")?;
    let m = ActuatorModel::new(&spec)?.with_strain_model(strain_model);
    Ok((spec, m))
}

/// Force-stroke curve of a model in a drive, `n` points to `max_stroke_mm`.
pub fn force_stroke_curve(
    model: &ActuatorModel,
    drive: &Drive,
    max_stroke_mm: f64,
    n: usize,
    label: impl Into<String>,
    dashed: bool,
) -> Result<Curve, ActuatorError> {
    let ph = model.phase(drive)?;
    let points = model
        .curve(&ph, max_stroke_mm, n)
        .iter()
        .map(|p| (p.stroke_mm, p.force_n))
        .collect();
    Ok(Curve {
        label: label.into(),
        points,
        dashed,
    })
}

/// Fig. 4.3: the prototype's force-stroke curves in Martensite, 0-4 mm,
/// with `Nn` (4, 6, 8), `Ns` (6, 8, 10), `La` (10, 14, 20 mm) and `D`
/// (12, 16, 20 mm) changed one at a time; four panels.
pub fn fig_4_3(strain_model: StrainModel) -> Result<Vec<Chart>, ActuatorError> {
    let (spec, _) = prototype(strain_model)?;
    let panels: [(DesignVariable, [f64; 3], &str); 4] = [
        (DesignVariable::Notches, [4.0, 6.0, 8.0], "Nn"),
        (DesignVariable::Disks, [6.0, 8.0, 10.0], "Ns"),
        (DesignVariable::Length, [10.0, 14.0, 20.0], "La (mm)"),
        (DesignVariable::Diameter, [12.0, 16.0, 20.0], "D (mm)"),
    ];
    let mut charts = Vec::new();
    for (var, values, short) in panels {
        let mut curves = Vec::new();
        for v in values {
            let mut s = spec.clone();
            match var {
                DesignVariable::Notches => s.notches = v as u32,
                DesignVariable::Disks => s.disks = v as u32,
                DesignVariable::Length => s.length_mm = v,
                DesignVariable::Diameter => s.disk_diameter_mm = v,
                DesignVariable::OffsetAngle => s.offset_angle_deg = v,
            }
            let m = ActuatorModel::new(&s)?.with_strain_model(strain_model);
            curves.push(force_stroke_curve(
                &m,
                &Drive::MARTENSITE,
                4.0,
                81,
                format!("{short} = {v}"),
                false,
            )?);
        }
        charts.push(Chart {
            title: format!("Fig. 4.3: Martensite, {short} changed (prototype otherwise)"),
            x_label: "stroke_mm".into(),
            y_label: "force_n".into(),
            curves,
        });
    }
    Ok(charts)
}

fn design_sweep(
    strain_model: StrainModel,
    var: DesignVariable,
    values: &[f64],
    drives: &[Drive],
    stroke_mm: f64,
) -> Result<Vec<Curve>, ActuatorError> {
    let (spec, _) = prototype(strain_model)?;
    let mut curves = Vec::new();
    for (k, drive) in drives.iter().enumerate() {
        let req = Requirement {
            force_n: 1.0,
            stroke_mm,
            drive: *drive,
        };
        let p = DesignProblem::new(&spec, strain_model, req, Constraints::default())?;
        let pts = p
            .sweep(var, values)?
            .iter()
            .map(|c| (c.value, c.force_n))
            .collect();
        curves.push(Curve {
            label: drive.label(),
            points: pts,
            dashed: k > 0,
        });
    }
    Ok(curves)
}

/// Fig. 4.4: force at 2.5 mm against the length La (2-600 mm) for the
/// prototype's Nn, Ns, D, beta, in Austenite and Martensite. Below the peak
/// force two lengths meet a required force.
pub fn fig_4_4(strain_model: StrainModel) -> Result<Chart, ActuatorError> {
    // Wide enough to show the peak (about 135 mm in Austenite) and both roots.
    let values: Vec<f64> = (0..=299).map(|i| 2.0 + 2.0 * i as f64).collect();
    Ok(Chart {
        title: "Fig. 4.4: force at 2.5 mm against length (prototype Nn, Ns, D, beta)".into(),
        x_label: "length_mm".into(),
        y_label: "force_n".into(),
        curves: design_sweep(
            strain_model,
            DesignVariable::Length,
            &values,
            &[Drive::AUSTENITE, Drive::MARTENSITE],
            2.5,
        )?,
    })
}

/// Fig. 4.5: force at 2.5 mm against the number of disks Ns (2-40) for the
/// prototype's Nn, La, D, beta, in Austenite and Martensite.
pub fn fig_4_5(strain_model: StrainModel) -> Result<Chart, ActuatorError> {
    let values: Vec<f64> = (2..=40).map(f64::from).collect();
    Ok(Chart {
        title: "Fig. 4.5: force at 2.5 mm against number of disks (prototype Nn, La, D, beta)"
            .into(),
        x_label: "disks".into(),
        y_label: "force_n".into(),
        curves: design_sweep(
            strain_model,
            DesignVariable::Disks,
            &values,
            &[Drive::AUSTENITE, Drive::MARTENSITE],
            2.5,
        )?,
    })
}

/// Fig. 4.6: the prototype's force-stroke curves, 0-4 mm, in Austenite,
/// at Rm = 0.5, in Martensite, and at the rated current.
pub fn fig_4_6(strain_model: StrainModel) -> Result<Chart, ActuatorError> {
    let (_, m) = prototype(strain_model)?;
    let mut curves = Vec::new();
    for (drive, dashed) in [
        (Drive::AUSTENITE, false),
        (Drive::Fraction(0.5), false),
        (Drive::MARTENSITE, false),
        (Drive::RATED, true),
    ] {
        curves.push(force_stroke_curve(
            &m,
            &drive,
            4.0,
            81,
            drive.label(),
            dashed,
        )?);
    }
    Ok(Chart {
        title: "Fig. 4.6: prototype (8 disks, 6 notches, D 16 mm, beta 120 deg, La 14 mm)".into(),
        x_label: "stroke_mm".into(),
        y_label: "force_n".into(),
        curves,
    })
}

/// Section 4.4's numbers for the prototype, model beside thesis.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PrototypeNumbers {
    /// Austenite force at 2.5 mm, exact strain, N (thesis: about 4 N).
    pub force_austenite_exact_n: f64,
    /// Austenite force at 2.5 mm, Eq. 4.8, N.
    pub force_austenite_linear_n: f64,
    /// Martensite force at 2.5 mm, exact, N.
    pub force_martensite_exact_n: f64,
    /// Fiber strain at 2.5 mm, exact.
    pub strain_exact: f64,
    /// Fiber strain at 2.5 mm, Eq. 4.8.
    pub strain_linear: f64,
    /// Mass, g (thesis: 6 g).
    pub mass_g: f64,
    /// Overall length at 2.5 mm without disk thickness, mm (thesis envelope 30 mm).
    pub length_at_stroke_mm: f64,
    /// Supply current per fiber at 7.8 A, A (thesis: divided by twelve).
    pub fiber_current_at_7_8a: f64,
}

/// Section 4.4's numbers of the prototype (4 N at 2.5 mm, 6 g, 12 fibers).
pub fn prototype_numbers() -> Result<PrototypeNumbers, ActuatorError> {
    let (_, exact) = prototype(StrainModel::Exact)?;
    let linear = exact.with_strain_model(StrainModel::Linear);
    let a = exact.phase(&Drive::AUSTENITE)?;
    let mt = exact.phase(&Drive::MARTENSITE)?;
    Ok(PrototypeNumbers {
        force_austenite_exact_n: exact.force_at(2.5, &a),
        force_austenite_linear_n: linear.force_at(2.5, &a),
        force_martensite_exact_n: exact.force_at(2.5, &mt),
        strain_exact: exact.strain(2.5),
        strain_linear: linear.strain(2.5),
        mass_g: exact.mass().total_g,
        length_at_stroke_mm: exact.overall_length_mm(2.5),
        fiber_current_at_7_8a: exact.fiber_current_a(7.8),
    })
}
