//! Errors of the bending-actuator subsystem: each variant carries the field
//! and the numbers that failed so a message can quote the bad input.

use thiserror::Error;

/// Everything that can go wrong while building or bending an actuator.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BendError {
    /// A scalar input outside its allowed range (or not finite).
    #[error("{field} = {} is invalid: must be {allowed}", smact_fiber::range::show(*.value))]
    OutOfRange {
        /// Dotted path of the input, e.g. `disks.spacing_mm`.
        field: String,
        /// The value given.
        value: f64,
        /// What is allowed, e.g. `> 0`.
        allowed: String,
    },
    /// A count (of disks, notches, pairs, ...) outside its allowed range.
    #[error("{field} = {value} is invalid: must be {allowed}")]
    CountOutOfRange {
        /// Dotted path of the input.
        field: String,
        /// The count given.
        value: usize,
        /// What is allowed.
        allowed: String,
    },
    /// Disk heights along the backbone must increase strictly.
    #[error(
        "disk[{disk}].height_mm ({height_mm} mm) must be above disk[{previous}].height_mm ({previous_height_mm} mm)"
    )]
    HeightsNotIncreasing {
        /// Index of the offending disk.
        disk: usize,
        /// Its height, mm.
        height_mm: f64,
        /// Index of the disk below it.
        previous: usize,
        /// Height of the disk below, mm.
        previous_height_mm: f64,
    },
    /// A fiber must name one notch on every disk, bottom to top.
    #[error(
        "fiber \"{fiber}\" names {given} notches but the actuator has {disks} disks (one notch per disk, bottom to top)"
    )]
    FiberLength {
        /// Name of the fiber.
        fiber: String,
        /// Number of notches it lists.
        given: usize,
        /// Number of disks.
        disks: usize,
    },
    /// A fiber names a notch that its disk does not have.
    #[error(
        "fiber \"{fiber}\" uses notch {notch} on disk {disk}, which has only {count} notches (0..{count})"
    )]
    NotchIndex {
        /// Name of the fiber.
        fiber: String,
        /// Disk index.
        disk: usize,
        /// Notch index used.
        notch: usize,
        /// Number of notches on that disk.
        count: usize,
    },
    /// A weave generator needed a notch at an angle that the disk lacks.
    #[error(
        "weave: fiber \"{fiber}\" needs a notch at {angle_deg} deg on disk {disk}; the nearest notch is at {nearest_deg} deg"
    )]
    NoNotchAtAngle {
        /// Name of the fiber being generated.
        fiber: String,
        /// Disk index.
        disk: usize,
        /// Angle wanted, degrees.
        angle_deg: f64,
        /// Nearest notch angle on that disk, degrees.
        nearest_deg: f64,
    },
    /// Two fibers with one name.
    #[error("two fibers are named \"{name}\"; fiber names must be unique")]
    DuplicateFiber {
        /// The repeated name.
        name: String,
    },
    /// A pair refers to a fiber that does not exist, or a fiber to itself.
    #[error("weave pair ({first}, {second}): {reason}")]
    BadPair {
        /// First fiber of the pair.
        first: String,
        /// Second fiber of the pair.
        second: String,
        /// Why the pair is rejected.
        reason: String,
    },
    /// The per-segment bend is too large for the constant-curvature model.
    #[error(
        "bend of {segment_deg} deg on segment {segment} exceeds the limit of {limit_deg} deg per segment (the disks would pass through each other)"
    )]
    SegmentBendTooLarge {
        /// Index of the segment (0 = bottom).
        segment: usize,
        /// Its bend angle, degrees.
        segment_deg: f64,
        /// The limit, degrees.
        limit_deg: f64,
    },
    /// An unknown preset name.
    #[error("unknown bending-actuator preset \"{name}\"; choose one of: {allowed}")]
    UnknownPreset {
        /// The name given.
        name: String,
        /// The names allowed, comma separated.
        allowed: String,
    },
    /// The configuration text is not valid TOML for [`crate::BendConfig`].
    #[error("bending-actuator config: {message}")]
    Parse {
        /// The TOML parser's message (quotes the line).
        message: String,
    },
}

/// Result alias of this crate.
pub type Result<T> = std::result::Result<T, BendError>;

/// Largest magnitude of any length (mm) or angle (deg) of a bending-actuator
/// config, and the smallest positive length: a bending actuator is
/// millimetres to a metre long; these bounds (1 km, 1 nm) keep every product
/// of lengths (areas, I = pi d^4/64) and every sum of disk heights finite.
pub const MAGNITUDE_LIMIT: f64 = 1e6;
/// Smallest positive length of a bending-actuator config, mm.
pub const LENGTH_FLOOR_MM: f64 = 1e-6;
/// Most disks (and notches per disk) a config may ask for: every disk is a
/// pose, a row and a mesh in the 3D view.
pub const MAX_COUNT: usize = 10_000;

/// Check `value` is finite, positive and within [`LENGTH_FLOOR_MM`] to
/// [`MAGNITUDE_LIMIT`], naming `field` on failure.
pub(crate) fn positive(field: &str, value: f64) -> Result<f64> {
    if value.is_finite() && (LENGTH_FLOOR_MM..=MAGNITUDE_LIMIT).contains(&value) {
        Ok(value)
    } else {
        Err(BendError::OutOfRange {
            field: field.to_string(),
            value,
            allowed: format!("between {LENGTH_FLOOR_MM} and {MAGNITUDE_LIMIT}"),
        })
    }
}

/// Check `value` is finite and at most [`MAGNITUDE_LIMIT`] in magnitude,
/// naming `field` on failure.
pub(crate) fn finite(field: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value.abs() <= MAGNITUDE_LIMIT {
        Ok(value)
    } else {
        Err(BendError::OutOfRange {
            field: field.to_string(),
            value,
            allowed: format!("finite, between -{MAGNITUDE_LIMIT} and {MAGNITUDE_LIMIT}"),
        })
    }
}
