//! # smact-bend: the SMA bending actuator (thesis Chapter 5)
//!
//! Disks joined by an inextensible elastic backbone (the rubber tube) with
//! SMA fibers woven through notches on their rims in mirror-symmetric pairs
//! (Fig. 5.1-5.3). Heating some fibers bends the actuator. Given the
//! geometry, a bending axis psi and an angle theta, this crate computes the
//! rigid motion of every disk along a constant-curvature arc (Eq. 5.1-5.9,
//! corrected per docs/MODEL.md (errata) erratum 6), the position of every notch, and
//! the length and strain of every fiber segment and whole fiber; and the
//! inverse question: how far the actuator can bend in each direction within
//! the fibers' strain limits.
//!
//! - [`geometry`]: disks, notches, the validated [`Actuator`] (Fig. 5.4 frame);
//! - [`weave`]: fibers as notch lists, pair generators (Fig. 5.1-5.3);
//! - [`arc`]: one segment's constant-curvature arc (Eq. 5.1-5.5);
//! - [`pose`]: the bend and every disk's rigid motion (Eq. 5.6-5.9);
//! - [`bent`]: notch positions, segment and fiber strains;
//! - [`reach`]: reachable bending angle per direction;
//! - [`statics`]: the torque-angle equilibrium when fibers are heated;
//! - [`config`]: TOML configuration and the thesis presets.
//!
//! Units: mm and radians inside (degrees only in configs and at the CLI);
//! strain dimensionless, negative = the fiber must contract.
//!
//! ```
//! use smact_bend::{Bend, BendAngle, FiberAction, Preset};
//!
//! let act = Preset::TwoPair.actuator();
//! // Bend 30 deg in total about the axis at psi = 90 deg (toward +X).
//! let bent = act.bend(&Bend::from_degrees(90.0, BendAngle::Total(30.0))?)?;
//! let a1 = act.weave().fiber_index("A1").unwrap(); // the fiber at 0 deg
//! assert_eq!(bent.fiber_action(a1), FiberAction::Contracts);
//! // The top disk's normal has turned by the total angle.
//! assert!((bent.total_angle_rad() - 30f64.to_radians()).abs() < 1e-12);
//! # Ok::<(), smact_bend::BendError>(())
//! ```

#![warn(missing_docs)]

pub mod arc;
pub mod bent;
pub mod config;
pub mod error;
pub mod geometry;
pub mod pose;
pub mod reach;
pub mod statics;
pub mod weave;

pub use bent::{BentActuator, FiberAction, FiberLengths, LengthRates, STRAIN_DEAD_BAND};
pub use config::{BendConfig, DiskConfig, DisksConfig, FiberConfig, Preset, WeaveConfig};
pub use error::{BendError, Result};
pub use geometry::{Actuator, Disk, Notch, angle_distance, in_plane_direction};
pub use pose::{
    Bend, BendAngle, DiskRate, MAX_SEGMENT_ANGLE_RAD, disk_poses_and_rates_into, disk_poses_into,
};
pub use reach::{
    EXTREME_PSI_TOL_RAD, Limit, LimitBasis, Reach, StrainLimits, reach_extremes, reachable_angle,
    reachable_directions,
};
pub use statics::{
    BackboneConfig, Equilibrium, FiberLoad, FiberMountConfig, STATICS_ANGLE_CAP_RAD,
    STRAIGHT_BELOW_RAD, StaticsModel, solve_equilibrium,
};
pub use weave::{Fiber, Weave};
