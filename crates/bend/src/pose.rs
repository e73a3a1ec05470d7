//! The bend: bending axis psi and angle theta, and the rigid motion of every
//! disk along the constant-curvature backbone (thesis Eq. 5.1-5.9, with
//! Eq. 5.9 corrected per docs/MODEL.md (errata) erratum 6).
//!
//! The bending axis lies in the plane of the fixed bottom disk at angle psi
//! from +X (right-handed about +Y): `u = (cos psi, 0, -sin psi)`. A positive
//! bend turns the disk normals right-handed (counter-clockwise) about `u`, so
//! the actuator bends toward `b = u x Y`, the in-plane direction at
//! `psi - 90 deg`: fibers on that side are on the inside of the bend.
//! With psi = 90 deg (`u = -Z`, `b = +X`) the first disk centre moves to
//! Eq. 5.4-5.5's `(d(1-cos theta)/theta, d sin(theta)/theta, 0)`.
//!
//! The thesis's Eq. 5.9, `T(x,y,0) Rz(theta) T(-x,-y,0)`, turns the disk
//! about its own new centre but never carries it there; the full motion of
//! disk `i+1` is: turn by the accumulated angle `Theta_i` of disk `i`, then
//! translate to `c_{i+1} = c_i + Q_i (lateral * b + axial * Y)`, i.e. the
//! rigid motion taking the centre onto the arc and the normal onto the arc's
//! tangent (erratum 6). All turns share the axis `u`, so they compose by
//! adding angles.
//!
//! Rates (for the statics' length derivatives, [`disk_poses_and_rates_into`]):
//! differentiating that recursion in the bend's angle value theta (psi
//! fixed), with segment `j` bending by `t_j = r_j theta` (`r_j = d_j / L`
//! for a total angle, 1 per segment), disk `i`'s turn `Theta_i` grows at
//! `sum_{j<i} r_j` and its centre moves at
//! `c'_{i+1} = c'_i + Theta'_i u x (Q_i w_j) + r_j Q_i w'_j`, with
//! `w_j = lateral_j b + axial_j Y` and `w'_j` its rate in `t_j`
//! (`arc::end_offset_rates`); a point `n` fixed on disk `i` moves at
//! `Theta'_i u x (Q_i n) + c'_i`.

use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};

use crate::arc::{end_offset_rates, end_offsets};
use crate::error::{BendError, Result, finite};
use crate::geometry::{Actuator, in_plane_direction};

/// Largest bend of one segment, rad (180 deg): beyond it neighbouring disks
/// of a real actuator would pass through each other long before.
pub const MAX_SEGMENT_ANGLE_RAD: f64 = std::f64::consts::PI;

/// How the user's bending angle is shared among the segments.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BendAngle {
    /// Every segment bends by this angle, rad (piecewise-constant curvature
    /// if the disks are unevenly spaced).
    PerSegment(f64),
    /// The top disk's normal turns by this angle, rad; the curvature is
    /// constant along the backbone, so segment `j` bends by
    /// `theta * d_j / length`.
    Total(f64),
}

impl BendAngle {
    /// The angle value, rad, whatever its kind.
    pub fn value_rad(&self) -> f64 {
        match *self {
            BendAngle::PerSegment(t) | BendAngle::Total(t) => t,
        }
    }

    /// The same kind with another value.
    pub fn with_value(&self, theta_rad: f64) -> BendAngle {
        match self {
            BendAngle::PerSegment(_) => BendAngle::PerSegment(theta_rad),
            BendAngle::Total(_) => BendAngle::Total(theta_rad),
        }
    }
}

/// A bend of the actuator: axis angle psi and angle theta.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bend {
    /// Bending-axis angle psi from +X in the bottom disk's plane, rad.
    pub axis_rad: f64,
    /// Bending angle theta (per segment or total), rad; positive turns the
    /// normals counter-clockwise about the axis.
    pub angle: BendAngle,
}

impl Bend {
    /// A bend, checking both angles are finite.
    pub fn new(axis_rad: f64, angle: BendAngle) -> Result<Bend> {
        finite("axis (psi)", axis_rad)?;
        finite("angle (theta)", angle.value_rad())?;
        Ok(Bend { axis_rad, angle })
    }

    /// A bend given in degrees.
    ///
    /// ```
    /// use smact_bend::{Bend, BendAngle};
    /// let b = Bend::from_degrees(90.0, BendAngle::Total(30.0)).unwrap();
    /// assert!((b.angle.value_rad() - 30f64.to_radians()).abs() < 1e-15);
    /// ```
    pub fn from_degrees(axis_deg: f64, angle_deg: BendAngle) -> Result<Bend> {
        Bend::new(
            axis_deg.to_radians(),
            angle_deg.with_value(angle_deg.value_rad().to_radians()),
        )
    }

    /// The straight actuator (theta = 0).
    pub fn straight() -> Bend {
        Bend {
            axis_rad: 0.0,
            angle: BendAngle::Total(0.0),
        }
    }

    /// Unit bending axis `u = (cos psi, 0, -sin psi)`.
    pub fn axis(&self) -> Vector3<f64> {
        in_plane_direction(self.axis_rad)
    }

    /// Unit direction toward the centre of curvature in the bottom disk's
    /// plane, `b = u x Y` (in-plane angle psi - 90 deg).
    pub fn bend_direction(&self) -> Vector3<f64> {
        in_plane_direction(self.axis_rad - std::f64::consts::FRAC_PI_2)
    }

    /// Bend angle of segment `j` of `actuator`, rad.
    pub fn segment_angle_rad(&self, actuator: &Actuator, j: usize) -> f64 {
        match self.angle {
            BendAngle::PerSegment(t) => t,
            BendAngle::Total(t) => t * actuator.segment_length_mm(j) / actuator.length_mm(),
        }
    }

    /// Rate of segment `j`'s bend angle in the angle value, rad per rad:
    /// `d_j / L` for a total angle, 1 per segment.
    pub fn segment_angle_rate(&self, actuator: &Actuator, j: usize) -> f64 {
        match self.angle {
            BendAngle::PerSegment(_) => 1.0,
            BendAngle::Total(_) => actuator.segment_length_mm(j) / actuator.length_mm(),
        }
    }
}

/// Rate of one disk's rigid motion in the bend's angle value theta (psi
/// fixed): see the module doc.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DiskRate {
    /// Rate of the disk's turn about the bending axis, rad per rad.
    pub turn: f64,
    /// Velocity of the disk's centre, mm per rad.
    pub centre: Vector3<f64>,
}

/// Fill `angles` with every segment's bend angle and `poses` with every
/// disk's rigid motion (bottom disk = identity), checking each segment's
/// angle against [`MAX_SEGMENT_ANGLE_RAD`]. Reuses the vectors' storage.
pub fn disk_poses_into(
    actuator: &Actuator,
    bend: &Bend,
    angles: &mut Vec<f64>,
    poses: &mut Vec<Isometry3<f64>>,
) -> Result<()> {
    poses_into(actuator, bend, angles, poses, None)
}

/// As [`disk_poses_into`] (the same poses, bit for bit), and `rates` with
/// every disk's [`DiskRate`] in the bend's angle value (module doc).
pub fn disk_poses_and_rates_into(
    actuator: &Actuator,
    bend: &Bend,
    angles: &mut Vec<f64>,
    poses: &mut Vec<Isometry3<f64>>,
    rates: &mut Vec<DiskRate>,
) -> Result<()> {
    poses_into(actuator, bend, angles, poses, Some(rates))
}

/// A segment end's `(lateral, axial)` offsets, mm (`arc::end_offsets`), or
/// their rates in the segment's angle, mm per rad (`arc::end_offset_rates`).
type EndOffsets = (f64, f64);

/// The poses, and their rates if asked: one recursion for both.
fn poses_into(
    actuator: &Actuator,
    bend: &Bend,
    angles: &mut Vec<f64>,
    poses: &mut Vec<Isometry3<f64>>,
    mut rates: Option<&mut Vec<DiskRate>>,
) -> Result<()> {
    let n_seg = actuator.segment_count();
    angles.clear();
    for j in 0..n_seg {
        let t = bend.segment_angle_rad(actuator, j);
        if !t.is_finite() || t.abs() > MAX_SEGMENT_ANGLE_RAD {
            return Err(BendError::SegmentBendTooLarge {
                segment: j,
                segment_deg: t.to_degrees(),
                limit_deg: MAX_SEGMENT_ANGLE_RAD.to_degrees(),
            });
        }
        angles.push(t);
    }
    let u = bend.axis();
    let axis = Unit::new_unchecked(u);
    let b = bend.bend_direction();
    let y = Vector3::y();
    poses.clear();
    let mut turned = 0.0;
    let mut centre = Vector3::zeros();
    let mut q = UnitQuaternion::identity();
    poses.push(Isometry3::identity());
    let mut rate = DiskRate::default();
    if let Some(r) = rates.as_deref_mut() {
        r.clear();
        r.push(rate);
    }
    // Equal segments (the usual case) share their end offsets and, if asked,
    // their rates: skip the sines. One cache for both: they have the same key
    // (d, t), and whether the rates are asked holds for the whole call.
    let with_rates = rates.is_some();
    let mut last: Option<(f64, f64, EndOffsets, EndOffsets)> = None;
    for (j, &t) in angles.iter().enumerate() {
        let d = actuator.segment_length_mm(j);
        let ((lateral, axial), (d_lateral, d_axial)) = match last {
            Some((ld, lt, offsets, offset_rates)) if ld == d && lt == t => (offsets, offset_rates),
            _ => {
                let offsets = end_offsets(d, t);
                let offset_rates = if with_rates {
                    end_offset_rates(d, t)
                } else {
                    (0.0, 0.0)
                };
                last = Some((d, t, offsets, offset_rates));
                (offsets, offset_rates)
            }
        };
        let step = q * (b * lateral + y * axial);
        if let Some(r) = rates.as_deref_mut() {
            let r_j = bend.segment_angle_rate(actuator, j);
            rate.centre += u.cross(&step) * rate.turn + q * (b * d_lateral + y * d_axial) * r_j;
            rate.turn += r_j;
            r.push(rate);
        }
        centre += step;
        turned += t;
        // From the accumulated angle, not by composing turns, so round-off
        // does not build up along long actuators.
        q = UnitQuaternion::from_axis_angle(&axis, turned);
        poses.push(Isometry3::from_parts(Translation3::from(centre), q));
    }
    Ok(())
}
