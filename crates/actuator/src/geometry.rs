//! Geometry of the woven actuator (thesis Eq. 4.1-4.7) and its exact
//! large-stroke form.
//!
//! Between two successive disks there are `2*Nn` fiber segments. With disk
//! spacing `d = La/(Ns-1)` (Eq. 4.1), chord `L = D*sin(beta/2)` (Eq. 4.2),
//! segment length `l = sqrt(d^2 + L^2)` (Eq. 4.3) and pitch angle
//! `sin(alpha) = d/l` (Eq. 4.4), the actuator force is `2*Nn*sin(alpha)`
//! times the fiber tension (Eq. 4.6) and the displacement gain is
//! `1/sin(alpha)` (Eq. 4.7).
//!
//! Strain convention (docs/MODEL.md (errata)): the fibers are at their memorised length
//! when the actuator is fully contracted, at length `La`; the stroke `x` is
//! the extension from there. At stroke `x` the spacing is `(La + x)/(Ns-1)`
//! and the fiber strain is exactly `l(x)/l(0) - 1`. Eq. 4.8's
//! `x*sin(alpha)/sqrt(La^2 + (Ns-1)^2 L^2)` is its first-order term
//! ([`Geometry::strain_linear`]).

use serde::{Deserialize, Serialize};

use crate::error::ActuatorError;
use crate::spec::ActuatorSpec;

/// How fiber strain and the geometric factor follow the stroke.
///
/// The thesis's Eq. 4.8 is linearised about the contracted actuator: it uses
/// the contracted pitch `sin(alpha0)` both in the strain and in the factor.
/// The exact form uses the geometry at the stroke itself. At the prototype's
/// 2.5 mm stroke the exact strain is about 9 % larger and the factor about
/// 17 % larger, so the exact force is about 28 % above Eq. 4.8's
/// (see docs/MODEL-actuator.md).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum StrainModel {
    /// `eps = l(x)/l0 - 1` and factor `2*Nn*sin(alpha(x))` (default).
    #[default]
    Exact,
    /// Eq. 4.8 as printed: `eps = x*sin(alpha0)/((Ns-1)*l0)`, factor `2*Nn*sin(alpha0)`.
    Linear,
}

/// The geometry of an actuator, precomputed. Lengths in mm.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Geometry {
    /// Number of notches Nn.
    pub notches: u32,
    /// Number of disks Ns.
    pub disks: u32,
    /// Number of fibers: `2*Nn` woven, or a straight actuator's wires
    /// ([`crate::ActuatorSpec::fibers`]).
    pub fibers: u32,
    /// Contracted length La, mm.
    pub length_mm: f64,
    /// Chord L = D*sin(beta/2), mm (Eq. 4.2).
    pub chord_mm: f64,
    /// Contracted disk spacing d0 = La/(Ns-1), mm (Eq. 4.1).
    pub spacing0_mm: f64,
    /// Contracted segment length l0 = sqrt(d0^2 + L^2), mm (Eq. 4.3).
    pub segment0_mm: f64,
}

impl Geometry {
    /// The geometry of a validated spec.
    pub fn new(spec: &ActuatorSpec) -> Result<Self, ActuatorError> {
        spec.validate()?;
        Ok(Self::from_parts(
            spec.notches,
            spec.disks,
            spec.length_mm,
            spec.disk_diameter_mm,
            spec.offset_angle_deg,
        )
        .with_fibers(spec.fibers()))
    }

    /// The same geometry with `n` fibers (a straight actuator's wires; the
    /// woven count is `2*Nn`).
    #[inline]
    pub fn with_fibers(self, n: u32) -> Self {
        Geometry { fibers: n, ..self }
    }

    /// The geometry from its parameters, woven (`2*Nn` fibers; no
    /// validation: callers validate).
    #[inline]
    pub fn from_parts(
        notches: u32,
        disks: u32,
        length_mm: f64,
        disk_diameter_mm: f64,
        offset_angle_deg: f64,
    ) -> Self {
        let chord = disk_diameter_mm * (0.5 * offset_angle_deg.to_radians()).sin();
        // The length's fields by the one formula, `with_length`.
        Geometry {
            notches,
            disks,
            fibers: 2 * notches,
            length_mm,
            chord_mm: chord,
            spacing0_mm: 0.0,
            segment0_mm: 0.0,
        }
        .with_length(length_mm)
    }

    /// The same geometry with another contracted length `La` (the chord
    /// does not depend on it): the fields [`Geometry::from_parts`] computes
    /// for `length_mm` (it calls this), without its trigonometry.
    ///
    /// ```
    /// use smact_actuator::Geometry;
    /// let g = Geometry::from_parts(6, 8, 14.0, 16.0, 120.0);
    /// assert_eq!(g.with_length(37.5), Geometry::from_parts(6, 8, 37.5, 16.0, 120.0));
    /// ```
    #[inline]
    pub fn with_length(&self, length_mm: f64) -> Self {
        let d0 = length_mm / (self.disks - 1) as f64;
        Geometry {
            length_mm,
            spacing0_mm: d0,
            segment0_mm: (d0 * d0 + self.chord_mm * self.chord_mm).sqrt(),
            ..*self
        }
    }

    /// Number of fibers, `2*Nn` woven (one per segment position between
    /// two disks), or a straight actuator's wires.
    #[inline]
    pub fn fibers(&self) -> u32 {
        self.fibers
    }

    /// Number of gaps between disks, `Ns - 1`.
    #[inline]
    pub fn gaps(&self) -> f64 {
        (self.disks - 1) as f64
    }

    /// Disk spacing at stroke `x`, mm.
    #[inline]
    pub fn spacing_mm(&self, stroke_mm: f64) -> f64 {
        (self.length_mm + stroke_mm) / self.gaps()
    }

    /// Segment length at stroke `x`, mm.
    #[inline]
    pub fn segment_mm(&self, stroke_mm: f64) -> f64 {
        let d = self.spacing_mm(stroke_mm);
        (d * d + self.chord_mm * self.chord_mm).sqrt()
    }

    /// `sin(alpha)` at stroke `x` (Eq. 4.4).
    #[inline]
    pub fn sin_alpha(&self, stroke_mm: f64) -> f64 {
        self.spacing_mm(stroke_mm) / self.segment_mm(stroke_mm)
    }

    /// Pitch angle alpha at stroke `x`, degrees.
    pub fn alpha_deg(&self, stroke_mm: f64) -> f64 {
        self.alpha_rad(stroke_mm).to_degrees()
    }

    /// Geometric factor `2*Nn*sin(alpha)` at stroke `x` (Eq. 4.6; the
    /// fiber count times `sin(alpha)`).
    #[inline]
    pub fn factor(&self, stroke_mm: f64) -> f64 {
        self.fibers as f64 * self.sin_alpha(stroke_mm)
    }

    /// Instantaneous displacement gain `dx/d(fiber length) = 1/sin(alpha)`
    /// (Eq. 4.7) at stroke `x`; it grows as the actuator contracts.
    #[inline]
    pub fn gain(&self, stroke_mm: f64) -> f64 {
        1.0 / self.sin_alpha(stroke_mm)
    }

    /// Exact fiber strain at stroke `x`: `l(x)/l0 - 1`.
    ///
    /// ```
    /// use smact_actuator::Geometry;
    /// let g = Geometry::from_parts(6, 8, 14.0, 16.0, 120.0);
    /// assert_eq!(g.strain(0.0), 0.0);
    /// // Eq. 4.8 is the first-order term: for a small stroke the two agree
    /// // (the relative gap is about x/(2*La) = 0.2 % at 0.05 mm).
    /// assert!((g.strain(0.05) / g.strain_linear(0.05) - 1.0).abs() < 0.01);
    /// ```
    #[inline]
    pub fn strain(&self, stroke_mm: f64) -> f64 {
        self.segment_mm(stroke_mm) / self.segment0_mm - 1.0
    }

    /// Eq. 4.8's linearised strain `x*sin(alpha0)/sqrt(La^2 + (Ns-1)^2 L^2)`.
    #[inline]
    pub fn strain_linear(&self, stroke_mm: f64) -> f64 {
        let s0 = self.spacing0_mm / self.segment0_mm;
        stroke_mm * s0 / (self.gaps() * self.segment0_mm)
    }

    /// Stroke at which the fibers have strain `eps` (exact inverse of
    /// [`Geometry::strain`]); `None` if the fibers would have to be shorter
    /// than the chord (no such stroke).
    #[inline]
    pub fn stroke_for_strain(&self, eps: f64) -> Option<f64> {
        let l = self.segment0_mm * (1.0 + eps);
        let d2 = l * l - self.chord_mm * self.chord_mm;
        if d2 < 0.0 {
            return None;
        }
        Some(d2.sqrt() * self.gaps() - self.length_mm)
    }

    /// d(strain)/d(stroke) at stroke `x`, 1/mm.
    #[inline]
    pub fn strain_rate(&self, stroke_mm: f64) -> f64 {
        let d = self.spacing_mm(stroke_mm);
        d / (self.segment_mm(stroke_mm) * self.segment0_mm * self.gaps())
    }

    /// Actuator force (N, pulling, positive) for fiber stress `sigma` (MPa) at stroke `x`:
    /// Eq. 4.8, `2*Nn*sin(alpha)*sigma*s`. Slack fibers (compression) pull nothing.
    #[inline]
    pub fn force_n(&self, stroke_mm: f64, stress_mpa: f64, fiber_area_mm2: f64) -> f64 {
        self.factor(stroke_mm) * stress_mpa.max(0.0) * fiber_area_mm2
    }

    /// Fiber stress (MPa) that makes force `force_n` at stroke `x` (Eq. 4.9's second line).
    #[inline]
    pub fn stress_for_force(&self, stroke_mm: f64, force_n: f64, fiber_area_mm2: f64) -> f64 {
        force_n / (self.factor(stroke_mm) * fiber_area_mm2)
    }

    /// Fiber strain at stroke `x` under a strain model.
    #[inline]
    pub fn strain_in(&self, model: StrainModel, stroke_mm: f64) -> f64 {
        match model {
            StrainModel::Exact => self.strain(stroke_mm),
            StrainModel::Linear => self.strain_linear(stroke_mm),
        }
    }

    /// Geometric factor at stroke `x` under a strain model (Eq. 4.6).
    #[inline]
    pub fn factor_in(&self, model: StrainModel, stroke_mm: f64) -> f64 {
        match model {
            StrainModel::Exact => self.factor(stroke_mm),
            StrainModel::Linear => self.factor(0.0),
        }
    }

    /// Stroke at fiber strain `eps` under a strain model: the inverse of
    /// [`Geometry::strain_in`]; `None` when no stroke gives that strain.
    #[inline]
    pub fn stroke_for_strain_in(&self, model: StrainModel, eps: f64) -> Option<f64> {
        match model {
            StrainModel::Exact => self.stroke_for_strain(eps),
            StrainModel::Linear => Some(eps * self.gaps() * self.segment0_mm * self.gain(0.0)),
        }
    }

    /// Pitch angle alpha at stroke `x` in radians.
    #[inline]
    pub fn alpha_rad(&self, stroke_mm: f64) -> f64 {
        self.spacing_mm(stroke_mm).atan2(self.chord_mm)
    }

    /// Length of one fiber from the first to the last disk when contracted, mm.
    pub fn fiber_length_mm(&self) -> f64 {
        self.gaps() * self.segment0_mm
    }

    /// Total length of wire in the actuator when contracted, mm.
    pub fn total_wire_mm(&self) -> f64 {
        self.fibers() as f64 * self.fiber_length_mm()
    }
}
