//! # smact-actuator: the Grant-Hayward woven tension actuator
//!
//! Thesis Chapter 4: SMA fibers woven in a counter-rotating helix around
//! disks, so that a small fiber strain gives a large stroke. This crate holds
//! the actuator's description ([`ActuatorSpec`]), its geometry
//! ([`Geometry`], Eq. 4.1-4.7) and, built on the fiber model, its
//! force-stroke relations and design solvers.
//!
//! Units: mm, N, MPa, s, A, degC; angles in degrees at the edges.
//! Forces are reported as positive pulling magnitudes (the thesis writes them negative).

mod error;
mod geometry;
mod model;
mod spec;

pub use error::ActuatorError;
pub use geometry::Geometry;
pub use model::ActuatorModel;
pub use spec::{ActuatorSpec, MaterialChoice, PRESET_NAMES, Wiring};
