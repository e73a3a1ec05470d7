//! An actuator resolved for computation: its geometry, its fiber model and
//! its wiring, built once from an [`ActuatorSpec`].

use smact_fiber::{FiberModel, Material};

use crate::error::ActuatorError;
use crate::geometry::Geometry;
use crate::spec::{ActuatorSpec, Wiring};

/// Everything needed to evaluate an actuator, precomputed. `Copy` and cheap.
///
/// All `2*Nn` fibers of a symmetric woven actuator see the same strain,
/// stress and current, so one fiber stands for all of them.
///
/// ```
/// use smact_actuator::{ActuatorModel, ActuatorSpec};
/// let a = ActuatorModel::new(&ActuatorSpec::preset("thesis-prototype").unwrap()).unwrap();
/// assert_eq!(a.fiber_current_a(6.0), 0.5); // 12 fibers in parallel
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActuatorModel {
    /// Geometry.
    pub geometry: Geometry,
    /// Model of one fiber.
    pub fiber: FiberModel,
    /// Electrical wiring.
    pub wiring: Wiring,
}

impl ActuatorModel {
    /// Validates the spec and resolves its material.
    pub fn new(spec: &ActuatorSpec) -> Result<Self, ActuatorError> {
        let geometry = Geometry::new(spec)?;
        let material: Material = spec.fiber_material()?;
        Ok(ActuatorModel { geometry, fiber: FiberModel::new(&material)?, wiring: spec.wiring })
    }

    /// Current in one fiber for a supply current, A.
    #[inline]
    pub fn fiber_current_a(&self, supply_a: f64) -> f64 {
        match self.wiring {
            Wiring::Parallel => supply_a / self.geometry.fibers() as f64,
            Wiring::Series => supply_a,
        }
    }

    /// Actuator force (N) for a fiber stress (MPa) at a stroke (mm).
    #[inline]
    pub fn force_n(&self, stroke_mm: f64, stress_mpa: f64) -> f64 {
        self.geometry.force_n(stroke_mm, stress_mpa, self.fiber.area_mm2)
    }
}
