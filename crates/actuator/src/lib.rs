//! # smact-actuator: the Grant-Hayward woven tension actuator
//!
//! Thesis Chapter 4 (Sections 1-3 and 5) and Appendix B's `actuator_base`,
//! `actuator_FS` and `actuator_GP`: SMA fibers woven in a counter-rotating
//! helix around disks, so that a small fiber strain gives a large stroke.
//!
//! * [`ActuatorSpec`]: the description (TOML, validation, presets).
//! * [`Geometry`]: Eq. 4.1-4.7, exact and linearised ([`StrainModel`]).
//! * [`ActuatorModel`]: force-stroke (Eq. 4.8-4.9) for a Martensite
//!   fraction, a temperature or a current ([`Drive`]), with stress-induced
//!   Martensite, spring effect, strain recovery and preloading springs.
//! * [`design`]: solvers for `Nn`, `Ns`, `La`, `D` (Eq. 4.10, Section 4.3)
//!   and sweeps between design variables (Fig. 4.3-4.5).
//! * [`compare`]: the Section 4.5 studies against a solenoid and a
//!   McKibben muscle.
//! * [`optimize`]: exhaustive parallel search of the whole design space
//!   (Section 4.3's "automate the design process").
//! * [`figures`]: the data of the thesis's Fig. 4.3-4.6, 4.10, 4.11.
//! * [`life`]: design limits for a number of thermal cycles from the fiber
//!   material's fatigue table, and the expected life of a working point.
//!
//! Units: mm, N, MPa, s, A, degC; angles in degrees at the edges.
//! Forces are reported as positive pulling magnitudes (the thesis writes them negative).
//!
//! ```
//! use smact_actuator::{ActuatorModel, ActuatorSpec, Drive, StrainModel};
//! let spec = ActuatorSpec::preset("thesis-prototype")?;
//! let exact = ActuatorModel::new(&spec)?;
//! let linear = exact.with_strain_model(StrainModel::Linear);
//! let hot = exact.phase(&Drive::AUSTENITE)?;
//! // The exact large-stroke form pulls more than Eq. 4.8's linearisation.
//! assert!(exact.force_at(2.5, &hot) > linear.force_at(2.5, &hot));
//! # Ok::<(), smact_actuator::ActuatorError>(())
//! ```

#![warn(missing_docs)]

pub mod compare;
pub mod design;
mod drive;
mod error;
pub mod figures;
mod geometry;
pub mod life;
mod model;
pub mod optimize;
pub mod root;
mod spec;

pub use drive::{DEFAULT_RATED_MARGIN_C, Drive, FRACTION_RANGE, Phase, TEMPERATURE_RANGE_C};
pub use error::ActuatorError;
pub use geometry::{Geometry, StrainModel};
pub use model::{
    ActuatorModel, AlloyData, ForceParts, HeatingTimes, MassBreakdown, OperatingPoint, Recovery,
    SpringBack, Springs, holds_strain,
};
pub use spec::{
    ActuatorSpec, MaterialChoice, PRESET_NAMES, PROTOTYPE_DISK_MASS_G, SPEC_RANGES, Wiring,
};
