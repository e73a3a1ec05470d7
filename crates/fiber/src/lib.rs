//! # smact-fiber: one NiTi shape-memory-alloy fiber
//!
//! The model of thesis Chapter 3 (and Appendix A), corrected per
//! `docs/MODEL.md (errata)`: three blocks chained as in the thesis's Fig. 3.1.
//!
//! 1. **Current -> temperature** ([`ThermalModel`], Eq. 3.1-3.3): Joule
//!    heating against convection, integrated exactly for piecewise-constant
//!    current.
//! 2. **Temperature and stress -> Martensite fraction** ([`PhaseModel`],
//!    Eq. 3.4-3.9): Ikuta's sublayer model with major and minor hysteresis
//!    loops, continuous at every switch, and stress-induced Martensite.
//! 3. **Fraction -> stress-strain** ([`StressStrain`], Eq. 3.10-3.15): the
//!    mixture rule of Austenite and Martensite, its exact inverse, and the
//!    spring effect.
//!
//! [`FiberModel`] chains them and steps a [`FiberState`] in time;
//! [`design`] holds the straight-fiber sizing relations; [`isobaric`] holds
//! measured isobaric strain-temperature loops and the model's forward loop,
//! and [`fit`] calibrates the phase and transformation-strain constants to
//! them (docs/MODEL-fit.md); [`fatigue`] holds a material's life limits
//! (a fatigue table of stress and strain against cycles, docs/MODEL-life.md).
//!
//! ## Units
//! One system throughout: **mm, N, MPa (= N/mm^2), s, A, degC**. Strain and
//! Martensite fraction are dimensionless. Appendix A's physical thermal data
//! keep their SI units and say so in their field names.
//!
//! ## A tour
//! ```
//! use smact_fiber::{Branch, FiberModel, Material};
//!
//! let material = Material::preset("thesis-niti")?;
//! let fiber = FiberModel::new(&material)?;
//!
//! // Thermal: a 50 ms pulse of 1.1 A on a 100 um fiber (Fig. 3.2).
//! let t = fiber.thermal.step(material.ambient_c, 1.1, 0.050);
//! assert!(t > 200.0);
//!
//! // Phase: the heating branch is half transformed at (As+Af)/2 = 92.5 C.
//! let rm = fiber.rm_at_temperature_stress(92.5, 0.0, Branch::Heating);
//! assert!((rm - 0.5).abs() < 1e-12);
//!
//! // Stress-strain: stress and strain are exact inverses for any fraction.
//! let sigma = fiber.mech.stress(0.03, 0.4);
//! assert!((fiber.mech.strain(sigma, 0.4) - 0.03).abs() < 1e-12);
//!
//! // In time: heat a loaded fiber from rest and watch it contract.
//! let mut s = fiber.rest_state();
//! fiber.settle_stress(&mut s, 150.0);
//! let stretched = s.strain;
//! for _ in 0..500 { fiber.step_stress(&mut s, 0.4, 1e-3, 150.0); }
//! assert!(s.strain < stretched);
//! # Ok::<(), smact_fiber::FiberError>(())
//! ```

#![warn(missing_docs)]

pub mod calibrate;
pub mod datasheet;
pub mod design;
mod error;
pub mod fatigue;
mod fiber;
pub mod fit;
pub mod isobaric;
mod material;
mod phase;
pub mod range;
mod stress_strain;
mod thermal;
pub mod toml_path;

pub use error::FiberError;
pub use fatigue::FatigueTable;
pub use fiber::{FiberModel, FiberState, StressSolution};
pub use material::{
    Cooling, CoolingModel, FLEXINOL_DIAMETERS_UM, MATERIAL_RANGES, Material, MaterialChoice,
    PRESET_NAMES, StrainLaw, flexinol_diameter_mm,
};
pub use phase::{Branch, PhaseModel, PhaseState};
pub use range::Range;
pub use stress_strain::{MechMemory, StressStrain};
pub use thermal::{Convection, Film, HeatLoss, StepConstants, ThermalModel};
