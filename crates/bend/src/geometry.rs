//! Geometry of the straight bending actuator (thesis Sections 5.1-5.2,
//! Fig. 5.1-5.4): disks with notches stacked on an inextensible backbone.
//!
//! Coordinates follow Fig. 5.4 (I): the origin is the centre of the fixed
//! bottom disk, the bottom disk lies in the X-Z plane and its normal is +Y
//! (X, Y, Z right-handed). In the straight actuator disk `i` is centred at
//! `(0, height_mm, 0)`.
//!
//! In-plane angles (notch angles, the bending-axis angle psi) are measured
//! from +X by a right-handed turn about +Y, i.e. counter-clockwise seen from
//! the top of the actuator looking down: angle `a` points along
//! `(cos a, 0, -sin a)` (see [`in_plane_direction`]).

use nalgebra::{Point3, Vector3};

use crate::error::{BendError, Result, positive};
use crate::weave::Weave;

/// Unit vector in the X-Z plane at in-plane angle `angle_rad` from +X,
/// turning right-handed about +Y: `(cos a, 0, -sin a)`.
///
/// ```
/// use smact_bend::in_plane_direction;
/// let v = in_plane_direction(std::f64::consts::FRAC_PI_2);
/// assert!((v.z + 1.0).abs() < 1e-15); // 90 deg points along -Z
/// ```
pub fn in_plane_direction(angle_rad: f64) -> Vector3<f64> {
    let (s, c) = angle_rad.sin_cos();
    Vector3::new(c, 0.0, -s)
}

/// A notch on a disk rim: where a fiber crosses the disk.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Notch {
    /// In-plane angle of the notch from the disk's local +X, radians.
    pub angle_rad: f64,
    /// Distance of the notch from the disk centre (the backbone), mm.
    pub radius_mm: f64,
}

impl Notch {
    /// Position of the notch in its disk's local frame (disk in local X-Z), mm.
    pub fn local_position(&self) -> Point3<f64> {
        Point3::from(in_plane_direction(self.angle_rad) * self.radius_mm)
    }
}

/// One disk of the actuator.
#[derive(Debug, Clone, PartialEq)]
pub struct Disk {
    /// Arc length along the backbone from the bottom disk's centre to this
    /// disk's centre, mm (0 for the bottom disk). The backbone is
    /// inextensible, so this is also the height in the straight actuator.
    pub height_mm: f64,
    /// Disk diameter, mm (used for drawing; notches carry their own radius).
    pub diameter_mm: f64,
    /// Notches of this disk, in the order fibers refer to them.
    pub notches: Vec<Notch>,
}

impl Disk {
    /// A disk with `notch_count` notches on its rim (radius = diameter/2),
    /// evenly spaced, the first at `first_notch_rad`: the thesis's regular
    /// pattern (Fig. 4.1, 5.3).
    pub fn regular(
        height_mm: f64,
        diameter_mm: f64,
        notch_count: usize,
        first_notch_rad: f64,
    ) -> Disk {
        let step = std::f64::consts::TAU / notch_count.max(1) as f64;
        let notches = (0..notch_count)
            .map(|k| Notch {
                angle_rad: first_notch_rad + step * k as f64,
                radius_mm: diameter_mm / 2.0,
            })
            .collect();
        Disk {
            height_mm,
            diameter_mm,
            notches,
        }
    }

    /// Index of the notch whose angle is within `tol_rad` of `angle_rad`
    /// (angles compared modulo 360 deg), else the nearest angle as `Err`.
    pub fn notch_at_angle(&self, angle_rad: f64, tol_rad: f64) -> std::result::Result<usize, f64> {
        let mut best = (usize::MAX, f64::INFINITY);
        for (k, n) in self.notches.iter().enumerate() {
            let diff = angle_distance(n.angle_rad, angle_rad);
            if diff < best.1 {
                best = (k, diff);
            }
        }
        if best.1 <= tol_rad {
            Ok(best.0)
        } else if best.0 == usize::MAX {
            Err(f64::NAN)
        } else {
            Err(self.notches[best.0].angle_rad)
        }
    }
}

/// Absolute difference of two angles modulo a full turn, in `[0, pi]`.
pub fn angle_distance(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d)
}

/// A validated bending actuator: disks on the backbone plus the weave.
///
/// Built by [`Actuator::new`] (or from a [`crate::BendConfig`] or a
/// [`crate::Preset`]); caches the straight lengths that strains refer to.
#[derive(Debug, Clone, PartialEq)]
pub struct Actuator {
    disks: Vec<Disk>,
    weave: Weave,
    /// `notch_offset[i]` = index of disk `i`'s first notch in flat notch arrays.
    notch_offset: Vec<usize>,
    /// Every notch's position in its disk's local frame, flat, mm (cached:
    /// the hot loop would otherwise spend most of its time in sin/cos).
    local_notch: Vec<Point3<f64>>,
    /// Flat notch index of every fiber on every disk, fiber-major.
    fiber_flat_notch: Vec<usize>,
    /// Straight length of every fiber segment, fiber-major, mm.
    straight_segment_mm: Vec<f64>,
    /// Straight length of every whole fiber, mm.
    straight_fiber_mm: Vec<f64>,
}

impl Actuator {
    /// Validate disks and weave and build the actuator.
    ///
    /// Rules: at least 2 disks; the bottom disk's `height_mm` is 0 and the
    /// heights increase strictly; diameters and notch radii are finite and
    /// `> 0`; notch angles are finite; every fiber names one existing notch
    /// per disk (see [`Weave::new`] for the fiber rules).
    pub fn new(disks: Vec<Disk>, weave: Weave) -> Result<Actuator> {
        if disks.len() < 2 {
            return Err(BendError::CountOutOfRange {
                field: "disks (count)".into(),
                value: disks.len(),
                allowed: "at least 2".into(),
            });
        }
        for (i, disk) in disks.iter().enumerate() {
            positive(&format!("disk[{i}].diameter_mm"), disk.diameter_mm)?;
            crate::error::finite(&format!("disk[{i}].height_mm"), disk.height_mm)?;
            for (k, n) in disk.notches.iter().enumerate() {
                crate::error::finite(&format!("disk[{i}].notch[{k}].angle"), n.angle_rad)?;
                positive(&format!("disk[{i}].notch[{k}].radius_mm"), n.radius_mm)?;
            }
        }
        if disks[0].height_mm != 0.0 {
            return Err(BendError::OutOfRange {
                field: "disk[0].height_mm".into(),
                value: disks[0].height_mm,
                allowed: "0 (the bottom disk is the origin)".into(),
            });
        }
        for i in 1..disks.len() {
            if disks[i].height_mm <= disks[i - 1].height_mm {
                return Err(BendError::HeightsNotIncreasing {
                    disk: i,
                    height_mm: disks[i].height_mm,
                    previous: i - 1,
                    previous_height_mm: disks[i - 1].height_mm,
                });
            }
        }
        for fiber in weave.fibers() {
            if fiber.notches.len() != disks.len() {
                return Err(BendError::FiberLength {
                    fiber: fiber.name.clone(),
                    given: fiber.notches.len(),
                    disks: disks.len(),
                });
            }
            for (i, (&k, disk)) in fiber.notches.iter().zip(&disks).enumerate() {
                if k >= disk.notches.len() {
                    return Err(BendError::NotchIndex {
                        fiber: fiber.name.clone(),
                        disk: i,
                        notch: k,
                        count: disk.notches.len(),
                    });
                }
            }
        }
        let mut notch_offset = Vec::with_capacity(disks.len() + 1);
        let mut total = 0;
        for d in &disks {
            notch_offset.push(total);
            total += d.notches.len();
        }
        notch_offset.push(total);

        let mut actuator = Actuator {
            disks,
            weave,
            notch_offset,
            local_notch: Vec::new(),
            fiber_flat_notch: Vec::new(),
            straight_segment_mm: Vec::new(),
            straight_fiber_mm: Vec::new(),
        };
        actuator.local_notch = actuator
            .disks
            .iter()
            .flat_map(|d| d.notches.iter().map(Notch::local_position))
            .collect();
        actuator.fiber_flat_notch = actuator
            .weave
            .fibers()
            .iter()
            .flat_map(|f| {
                f.notches
                    .iter()
                    .enumerate()
                    .map(|(i, &k)| actuator.notch_offset[i] + k)
                    .collect::<Vec<_>>()
            })
            .collect();
        // Straight lengths: distance between the notches in the straight
        // actuator (disk i at height h_i, no rotation).
        let mut seg = Vec::with_capacity(actuator.weave.fibers().len() * actuator.segment_count());
        let mut fib = Vec::with_capacity(actuator.weave.fibers().len());
        for fiber in actuator.weave.fibers() {
            let mut sum = 0.0;
            for j in 0..actuator.segment_count() {
                let a = actuator.straight_notch_position(j, fiber.notches[j]);
                let b = actuator.straight_notch_position(j + 1, fiber.notches[j + 1]);
                let l = (b - a).norm();
                seg.push(l);
                sum += l;
            }
            fib.push(sum);
        }
        actuator.straight_segment_mm = seg;
        actuator.straight_fiber_mm = fib;
        Ok(actuator)
    }

    /// The disks, bottom to top.
    pub fn disks(&self) -> &[Disk] {
        &self.disks
    }

    /// The weave (fibers and mirror pairs).
    pub fn weave(&self) -> &Weave {
        &self.weave
    }

    /// Number of backbone segments (disks - 1).
    pub fn segment_count(&self) -> usize {
        self.disks.len() - 1
    }

    /// Backbone length from the bottom to the top disk, mm.
    pub fn length_mm(&self) -> f64 {
        self.disks[self.disks.len() - 1].height_mm
    }

    /// Length of backbone segment `j` (disk `j` to disk `j+1`), mm.
    pub fn segment_length_mm(&self, j: usize) -> f64 {
        self.disks[j + 1].height_mm - self.disks[j].height_mm
    }

    /// Total number of notches over all disks.
    pub fn notch_count(&self) -> usize {
        self.notch_offset[self.disks.len()]
    }

    /// Index of notch `k` of disk `i` in flat notch arrays
    /// (see [`crate::BentActuator::notch_positions`]).
    pub fn flat_notch_index(&self, disk: usize, notch: usize) -> usize {
        self.notch_offset[disk] + notch
    }

    pub(crate) fn notch_offsets(&self) -> &[usize] {
        &self.notch_offset
    }

    /// Flat notch indices of every fiber on every disk, fiber-major.
    pub(crate) fn fiber_flat_notches(&self) -> &[usize] {
        &self.fiber_flat_notch
    }

    /// Local positions of all notches, flat (see [`Notch::local_position`]).
    pub(crate) fn local_notches(&self) -> &[Point3<f64>] {
        &self.local_notch
    }

    /// Position of notch `k` of disk `i` in the straight actuator, mm.
    pub fn straight_notch_position(&self, disk: usize, notch: usize) -> Point3<f64> {
        let p = self.disks[disk].notches[notch].local_position();
        Point3::new(p.x, p.y + self.disks[disk].height_mm, p.z)
    }

    /// Straight length of segment `j` of fiber `f`, mm.
    pub fn straight_segment_mm(&self, fiber: usize, segment: usize) -> f64 {
        self.straight_segment_mm[fiber * self.segment_count() + segment]
    }

    /// Straight lengths of all segments, fiber-major, mm.
    pub fn straight_segments_mm(&self) -> &[f64] {
        &self.straight_segment_mm
    }

    /// Straight length of the whole fiber `f` (bottom to top disk), mm.
    pub fn straight_fiber_mm(&self, fiber: usize) -> f64 {
        self.straight_fiber_mm[fiber]
    }
}
