//! The engineer's inverse question: for a weave and strain limits, how far
//! can the actuator bend in each direction? (Built on the kinematics of
//! thesis Eq. 5.1-5.9; the limits are the SMA's recoverable strain, Ch. 3.)
//!
//! A bend is feasible when every fiber that shortens does so by at most
//! `max_contraction` (it must be heated and contract by that much; a woven
//! fiber cannot be left slack) and every fiber that lengthens is stretched
//! by at most `max_stretch` (an inactive Martensite fiber). For each bending
//! axis psi the largest feasible positive theta is found by a coarse scan
//! from 0 (so a non-monotone strain cannot hide an earlier violation
//! between samples coarser than the scan) and then bisection to
//! `ANGLE_TOL_RAD`. Negative theta at psi is positive theta at psi + 180 deg,
//! so psi over a full turn and theta >= 0 cover every direction.

use crate::bent::BentActuator;
use crate::error::{BendError, Result, positive};
use crate::geometry::Actuator;
use crate::pose::{Bend, BendAngle, MAX_SEGMENT_ANGLE_RAD};

/// Scan steps from 0 to the cap before bisecting.
const SCAN_STEPS: usize = 48;
/// Bisection stops when the bracket is narrower than this, rad (1e-10 rad
/// is 6e-9 deg, far below any actuator's precision).
const ANGLE_TOL_RAD: f64 = 1e-10;

/// Which strains the limits apply to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LimitBasis {
    /// Whole-fiber strain (the wire slides through its notches, so its
    /// strain evens out along it). The default.
    #[default]
    WholeFiber,
    /// Every segment's own strain (fibers fixed at every notch).
    EverySegment,
}

/// Strain limits of the fibers (dimensionless, positive magnitudes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StrainLimits {
    /// Largest contraction an active fiber can make, e.g. 0.04 (4 %
    /// recoverable strain of NiTi). Default 0.04.
    pub max_contraction: f64,
    /// Largest stretch allowed for an inactive fiber. Default 0.04.
    pub max_stretch: f64,
    /// Whether the limits apply to whole fibers or to every segment.
    pub basis: LimitBasis,
}

impl Default for StrainLimits {
    fn default() -> Self {
        StrainLimits {
            max_contraction: 0.04,
            max_stretch: 0.04,
            basis: LimitBasis::WholeFiber,
        }
    }
}

impl StrainLimits {
    /// Check both limits are finite and `> 0`.
    pub fn validate(&self) -> Result<()> {
        positive("max_contraction", self.max_contraction)?;
        positive("max_stretch", self.max_stretch)?;
        Ok(())
    }
}

/// What stops the bend.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Limit {
    /// Fiber `fiber` would have to contract by more than allowed; `strain`
    /// is its (negative) strain at the reachable angle.
    Contraction {
        /// Fiber index.
        fiber: usize,
        /// Its strain at the reachable angle (about `-max_contraction`).
        strain: f64,
    },
    /// Fiber `fiber` would be stretched beyond the limit.
    Stretch {
        /// Fiber index.
        fiber: usize,
        /// Its strain at the reachable angle (about `max_stretch`).
        strain: f64,
    },
    /// No strain limit up to the searched cap.
    Cap,
}

/// The reachable bend in one direction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reach {
    /// Bending-axis angle psi, rad.
    pub axis_rad: f64,
    /// Largest feasible angle, of the kind of the cap given, rad.
    pub max_angle: BendAngle,
    /// Top-disk turn (total angle) at that bend, rad.
    pub max_total_rad: f64,
    /// What stops it.
    pub limited_by: Limit,
}

/// First violation of `limits` in `bent`, if any.
fn violation(bent: &BentActuator, limits: &StrainLimits) -> Option<Limit> {
    let check = |fiber: usize, s: f64| {
        if s < -limits.max_contraction {
            Some(Limit::Contraction { fiber, strain: s })
        } else if s > limits.max_stretch {
            Some(Limit::Stretch { fiber, strain: s })
        } else {
            None
        }
    };
    match limits.basis {
        LimitBasis::WholeFiber => {
            (0..bent.fiber_count()).find_map(|f| check(f, bent.fiber_strain(f)))
        }
        LimitBasis::EverySegment => {
            let n = bent.segments_per_fiber().max(1);
            bent.segment_strains()
                .iter()
                .enumerate()
                .find_map(|(k, &s)| check(k / n, s))
        }
    }
}

/// The fiber closest to its limit at a feasible pose, reported as the limit.
fn binding(bent: &BentActuator, limits: &StrainLimits, kind_of: Limit) -> Limit {
    let fiber = match kind_of {
        Limit::Contraction { fiber, .. } | Limit::Stretch { fiber, .. } => fiber,
        Limit::Cap => return Limit::Cap,
    };
    let strain = match limits.basis {
        LimitBasis::WholeFiber => bent.fiber_strain(fiber),
        LimitBasis::EverySegment => {
            let n = bent.segments_per_fiber();
            let segs = &bent.segment_strains()[fiber * n..(fiber + 1) * n];
            match kind_of {
                Limit::Contraction { .. } => segs.iter().copied().fold(f64::INFINITY, f64::min),
                _ => segs.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            }
        }
    };
    match kind_of {
        Limit::Contraction { .. } => Limit::Contraction { fiber, strain },
        _ => Limit::Stretch { fiber, strain },
    }
}

/// Largest feasible bend about axis `axis_rad` up to `cap` (whose kind,
/// per segment or total, is the kind of the answer).
///
/// ```
/// use smact_bend::{BendAngle, Preset, StrainLimits, reachable_angle, Limit};
/// let act = Preset::OnePair.actuator();
/// let r = reachable_angle(&act, 90f64.to_radians(), &StrainLimits::default(),
///                         BendAngle::Total(std::f64::consts::PI))?;
/// assert!(r.max_total_rad > 0.0 && r.limited_by != Limit::Cap);
/// # Ok::<(), smact_bend::BendError>(())
/// ```
pub fn reachable_angle(
    actuator: &Actuator,
    axis_rad: f64,
    limits: &StrainLimits,
    cap: BendAngle,
) -> Result<Reach> {
    let mut work = BentActuator::default();
    reachable_angle_with(actuator, axis_rad, limits, cap, &mut work)
}

fn check_cap(actuator: &Actuator, cap: BendAngle) -> Result<()> {
    let c = cap.value_rad();
    let per_segment_max = match cap {
        BendAngle::PerSegment(_) => MAX_SEGMENT_ANGLE_RAD,
        BendAngle::Total(_) => {
            let longest = (0..actuator.segment_count())
                .map(|j| actuator.segment_length_mm(j))
                .fold(0.0, f64::max);
            MAX_SEGMENT_ANGLE_RAD * actuator.length_mm() / longest
        }
    };
    if !(c.is_finite() && c > 0.0 && c <= per_segment_max * (1.0 + 1e-12)) {
        return Err(BendError::OutOfRange {
            field: "max angle searched".into(),
            value: c.to_degrees(),
            allowed: format!("in (0, {}] deg", per_segment_max.to_degrees()),
        });
    }
    Ok(())
}

fn reachable_angle_with(
    actuator: &Actuator,
    axis_rad: f64,
    limits: &StrainLimits,
    cap: BendAngle,
    work: &mut BentActuator,
) -> Result<Reach> {
    limits.validate()?;
    check_cap(actuator, cap)?;
    crate::error::finite("axis (psi)", axis_rad)?;
    let at = |theta: f64, work: &mut BentActuator| -> Result<Option<Limit>> {
        let bend = Bend {
            axis_rad,
            angle: cap.with_value(theta),
        };
        actuator.bend_into(&bend, work)?;
        Ok(violation(work, limits))
    };
    let c = cap.value_rad();
    let mut lo = 0.0;
    let mut hi = None;
    for k in 1..=SCAN_STEPS {
        let theta = c * k as f64 / SCAN_STEPS as f64;
        if let Some(v) = at(theta, work)? {
            hi = Some((theta, v));
            break;
        }
        lo = theta;
    }
    let limited_by = match hi {
        None => Limit::Cap,
        Some((h, mut v)) => {
            let b = smact_root::bisect_by(
                |mid| {
                    Ok(match at(mid, work)? {
                        Some(vm) => {
                            v = vm;
                            true
                        }
                        None => false,
                    })
                },
                lo,
                h,
                ANGLE_TOL_RAD,
            )?;
            lo = b.lo;
            at(lo, work)?;
            binding(work, limits, v)
        }
    };
    if matches!(limited_by, Limit::Cap) {
        at(lo, work)?;
    }
    Ok(Reach {
        axis_rad,
        max_angle: cap.with_value(lo),
        max_total_rad: work.total_angle_rad(),
        limited_by,
    })
}

/// [`reachable_angle`] for `directions` bending axes evenly spread over a
/// full turn, psi = k * 360/directions deg, reusing one work buffer.
pub fn reachable_directions(
    actuator: &Actuator,
    directions: usize,
    limits: &StrainLimits,
    cap: BendAngle,
) -> Result<Vec<Reach>> {
    if directions == 0 {
        return Err(BendError::CountOutOfRange {
            field: "directions".into(),
            value: 0,
            allowed: ">= 1".into(),
        });
    }
    let mut work = BentActuator::default();
    (0..directions)
        .map(|k| {
            let psi = std::f64::consts::TAU * k as f64 / directions as f64;
            reachable_angle_with(actuator, psi, limits, cap, &mut work)
        })
        .collect()
}

/// Tolerance in the direction `psi` of [`reach_extremes`], rad.
pub const EXTREME_PSI_TOL_RAD: f64 = 1e-9;

/// The least and the most total reachable angle over every direction, rad,
/// refined between the samples of [`reachable_directions`]: around the best
/// sample (within one sample spacing on either side) a golden-section search
/// to [`EXTREME_PSI_TOL_RAD`] in `psi`, so the figures do not depend on how
/// many directions were sampled (an extremum between two samples is found;
/// the result is never worse than the best sample). Returns
/// `(min, psi_of_min, max, psi_of_max)`.
pub fn reach_extremes(
    actuator: &Actuator,
    reaches: &[Reach],
    limits: &StrainLimits,
    cap: BendAngle,
) -> Result<(f64, f64, f64, f64)> {
    let Some(first) = reaches.first() else {
        return Err(BendError::CountOutOfRange {
            field: "directions".into(),
            value: 0,
            allowed: ">= 1".into(),
        });
    };
    let spacing = std::f64::consts::TAU / reaches.len() as f64;
    let mut work = BentActuator::default();
    let mut total = |psi: f64| -> Result<f64> {
        Ok(reachable_angle_with(actuator, psi, limits, cap, &mut work)?.max_total_rad)
    };
    let mut refine = |sign: f64| -> Result<(f64, f64)> {
        let best = reaches
            .iter()
            .max_by(|a, b| (sign * a.max_total_rad).total_cmp(&(sign * b.max_total_rad)))
            .unwrap_or(first);
        let (psi, v) = smact_root::try_golden_max(
            |psi| Ok::<f64, BendError>(sign * total(psi)?),
            best.axis_rad - spacing,
            best.axis_rad + spacing,
            EXTREME_PSI_TOL_RAD,
        )?;
        Ok(if v >= sign * best.max_total_rad {
            (sign * v, psi.rem_euclid(std::f64::consts::TAU))
        } else {
            (best.max_total_rad, best.axis_rad)
        })
    };
    let (lo, psi_lo) = refine(-1.0)?;
    let (hi, psi_hi) = refine(1.0)?;
    Ok((lo, psi_lo, hi, psi_hi))
}
