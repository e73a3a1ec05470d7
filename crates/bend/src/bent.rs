//! The bent actuator: every notch carried by its disk's rigid motion
//! (thesis Eq. 5.6-5.9, corrected) and the length and strain of every fiber
//! segment and whole fiber (Section 5.2).
//!
//! Conventions (docs/MODEL-bend.md):
//! - a segment's length is the straight distance between the two notches it
//!   joins; its strain change is `(l_bent - l_straight) / l_straight`;
//! - a fiber's strain change is the change of its total length over its
//!   total straight length (the wire may slide through the notches);
//! - negative strain: the fiber must contract (an active, heated fiber);
//!   positive: it is stretched (an inactive fiber).
//!
//! [`Actuator::bend_into`] reuses a [`BentActuator`]'s storage, so repeated
//! evaluation (sweeps, the reachable-angle search) allocates nothing.
//!
//! Length rates ([`Actuator::fiber_length_rates_into`], for the statics):
//! a segment from notch `p0` to `p1` has `dl = (p1 - p0) . (dp1 - dp0) / l`,
//! exact, with each notch's velocity from its disk's rate
//! (`pose::DiskRate`, module `pose`) in the angle theta, and in the axis
//! psi from the whole pose turning with psi about +Y while the notches stay
//! fixed on their disks: a notch at `n` on disk `i` (position `p`) moves at
//! `dp/dpsi = Y x p - Q_i (Y x n)`.

use nalgebra::{Isometry3, Matrix3, Point3, Unit, UnitQuaternion, Vector3};

use crate::arc::end_offsets;
use crate::error::Result;
use crate::geometry::Actuator;
use crate::pose::{Bend, DiskRate, disk_poses_and_rates_into, disk_poses_into};

/// Strains within this of zero count as unchanged: far above round-off of a
/// length difference (~1e-15) and far below any strain that matters for SMA
/// (recoverable strain ~1e-2).
pub const STRAIN_DEAD_BAND: f64 = 1e-9;

/// What a fiber (or segment) has to do to follow the bend.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FiberAction {
    /// It shortens: it must contract (be heated) or go slack.
    Contracts,
    /// It lengthens: it is stretched.
    Stretched,
    /// Its length is unchanged (within [`STRAIN_DEAD_BAND`]).
    Unchanged,
}

impl FiberAction {
    /// Classify a strain change.
    pub fn of_strain(strain: f64) -> FiberAction {
        if strain < -STRAIN_DEAD_BAND {
            FiberAction::Contracts
        } else if strain > STRAIN_DEAD_BAND {
            FiberAction::Stretched
        } else {
            FiberAction::Unchanged
        }
    }

    /// Lower-case name for tables: `contracts`, `stretched`, `unchanged`.
    pub fn as_str(&self) -> &'static str {
        match self {
            FiberAction::Contracts => "contracts",
            FiberAction::Stretched => "stretched",
            FiberAction::Unchanged => "unchanged",
        }
    }
}

/// The actuator in one bent pose: disk motions, notch positions, lengths
/// and strains. Made by [`Actuator::bend`] / [`Actuator::bend_into`].
#[derive(Debug, Clone, Default)]
pub struct BentActuator {
    bend: Option<Bend>,
    axis: Vector3<f64>,
    bend_direction: Vector3<f64>,
    segment_angles_rad: Vec<f64>,
    segment_heights_mm: Vec<f64>,
    disk_poses: Vec<Isometry3<f64>>,
    notch_offset: Vec<usize>,
    notch_positions: Vec<Point3<f64>>,
    segments_per_fiber: usize,
    segment_lengths_mm: Vec<f64>,
    segment_strains: Vec<f64>,
    fiber_lengths_mm: Vec<f64>,
    fiber_strains: Vec<f64>,
}

impl Actuator {
    /// Bend the actuator (see [`Actuator::bend_into`]).
    ///
    /// ```
    /// use smact_bend::{Bend, BendAngle, Preset};
    /// let act = Preset::OnePair.actuator();
    /// let bent = act.bend(&Bend::from_degrees(90.0, BendAngle::Total(20.0))?)?;
    /// // psi = 90 deg bends toward +X: fiber A1 (at 0 deg) is inside and shortens.
    /// assert!(bent.fiber_strain(0) < 0.0 && bent.fiber_strain(1) > 0.0);
    /// # Ok::<(), smact_bend::BendError>(())
    /// ```
    pub fn bend(&self, bend: &Bend) -> Result<BentActuator> {
        let mut out = BentActuator::default();
        self.bend_into(bend, &mut out)?;
        Ok(out)
    }

    /// Bend the actuator into `out`, reusing its storage: disk poses, notch
    /// positions, segment and fiber lengths and strains. Fails only if a
    /// segment would bend by more than [`crate::MAX_SEGMENT_ANGLE_RAD`].
    pub fn bend_into(&self, bend: &Bend, out: &mut BentActuator) -> Result<()> {
        disk_poses_into(self, bend, &mut out.segment_angles_rad, &mut out.disk_poses)?;
        out.bend = Some(*bend);
        out.axis = bend.axis();
        out.bend_direction = bend.bend_direction();
        if out.notch_offset != self.notch_offsets() {
            out.notch_offset.clear();
            out.notch_offset.extend_from_slice(self.notch_offsets());
        }
        out.segment_heights_mm.clear();
        out.segment_heights_mm
            .extend(self.disks().iter().map(|d| d.height_mm));

        // Notches: rigid motion of each disk applied to its local notches.
        out.notch_positions.clear();
        let local = self.local_notches();
        for (i, pose) in out.disk_poses.iter().enumerate() {
            let r = pose.rotation.to_rotation_matrix();
            let t = pose.translation.vector;
            let range = self.notch_offsets()[i]..self.notch_offsets()[i + 1];
            out.notch_positions
                .extend(local[range].iter().map(|p| Point3::from(r * p.coords + t)));
        }

        // Segments and fibers.
        let n_seg = self.segment_count();
        out.segments_per_fiber = n_seg;
        out.segment_lengths_mm.clear();
        out.segment_strains.clear();
        out.fiber_lengths_mm.clear();
        out.fiber_strains.clear();
        let n_disks = n_seg + 1;
        let flat = self.fiber_flat_notches();
        let straight = self.straight_segments_mm();
        let pos = &out.notch_positions;
        for f in 0..self.weave().fibers().len() {
            let idx = &flat[f * n_disks..(f + 1) * n_disks];
            let l0s = &straight[f * n_seg..(f + 1) * n_seg];
            let mut total = 0.0;
            for (w, &l0) in idx.windows(2).zip(l0s) {
                let l = (pos[w[1]] - pos[w[0]]).norm();
                out.segment_lengths_mm.push(l);
                out.segment_strains.push((l - l0) / l0);
                total += l;
            }
            let l0 = self.straight_fiber_mm(f);
            out.fiber_lengths_mm.push(total);
            out.fiber_strains.push((total - l0) / l0);
        }
        Ok(())
    }
}

/// The whole-fiber lengths and strains of one bent pose, and with
/// [`Actuator::fiber_length_rates_into`] their rates in theta and psi, and
/// nothing else: what the statics evaluate hundreds of times per solve.
/// Made by [`Actuator::fiber_lengths_into`] or
/// [`Actuator::fiber_length_rates_into`]; reused, it allocates nothing.
#[derive(Debug, Clone, Default)]
pub struct FiberLengths {
    segment_angles_rad: Vec<f64>,
    disk_poses: Vec<Isometry3<f64>>,
    disk_rates: Vec<DiskRate>,
    frames: Vec<(Matrix3<f64>, Vector3<f64>)>,
    lengths_mm: Vec<f64>,
    strains: Vec<f64>,
    angle_rates: Vec<f64>,
    axis_rates: Vec<f64>,
}

/// Which length rates [`Actuator::fiber_length_rates_into`] computes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LengthRates {
    /// `dl/dtheta` only (theta the bend's angle value, psi fixed).
    Angle,
    /// `dl/dtheta` and `dl/dpsi`.
    AngleAndAxis,
}

impl FiberLengths {
    /// Bent length of fiber `fiber`, mm.
    pub fn fiber_length_mm(&self, fiber: usize) -> f64 {
        self.lengths_mm[fiber]
    }

    /// Strain change of fiber `fiber` (total length change over total
    /// straight length).
    pub fn fiber_strain(&self, fiber: usize) -> f64 {
        self.strains[fiber]
    }

    /// Rate of fiber `fiber`'s length in the bend's angle value theta (psi
    /// fixed), mm per rad; 0 unless made by
    /// [`Actuator::fiber_length_rates_into`].
    pub fn fiber_angle_rate_mm(&self, fiber: usize) -> f64 {
        self.angle_rates.get(fiber).copied().unwrap_or(0.0)
    }

    /// Rate of fiber `fiber`'s length in the bending axis psi (theta
    /// fixed), mm per rad; 0 unless made by
    /// [`Actuator::fiber_length_rates_into`] with
    /// [`LengthRates::AngleAndAxis`].
    pub fn fiber_axis_rate_mm(&self, fiber: usize) -> f64 {
        self.axis_rates.get(fiber).copied().unwrap_or(0.0)
    }
}

impl Actuator {
    /// The fiber lengths and strains of [`Actuator::bend_into`], computed by
    /// the same operations in the same order (so the same bits), without
    /// the notches no fiber uses, the segment lengths and strains, and the
    /// rest of the pose.
    ///
    /// ```
    /// use smact_bend::{Bend, BendAngle, FiberLengths, Preset};
    /// let act = Preset::ThreePair.actuator();
    /// let b = Bend::from_degrees(30.0, BendAngle::Total(40.0))?;
    /// let mut lean = FiberLengths::default();
    /// act.fiber_lengths_into(&b, &mut lean)?;
    /// let full = act.bend(&b)?;
    /// for f in 0..full.fiber_count() {
    ///     assert_eq!(lean.fiber_length_mm(f), full.fiber_length_mm(f));
    ///     assert_eq!(lean.fiber_strain(f), full.fiber_strain(f));
    /// }
    /// # Ok::<(), smact_bend::BendError>(())
    /// ```
    pub fn fiber_lengths_into(&self, bend: &Bend, out: &mut FiberLengths) -> Result<()> {
        disk_poses_into(self, bend, &mut out.segment_angles_rad, &mut out.disk_poses)?;
        out.disk_rates.clear();
        out.angle_rates.clear();
        out.axis_rates.clear();
        frames_from_poses(out);
        self.lengths_and_rates(None, false, out);
        Ok(())
    }

    /// As [`Actuator::fiber_lengths_into`] (the same lengths and strains, bit
    /// for bit), and the exact rates of every fiber's length
    /// ([`FiberLengths::fiber_angle_rate_mm`], and with
    /// [`LengthRates::AngleAndAxis`] [`FiberLengths::fiber_axis_rate_mm`]),
    /// from the disks' rates (module doc).
    ///
    /// ```
    /// use smact_bend::{Bend, BendAngle, FiberLengths, LengthRates, Preset};
    /// let act = Preset::TwoPair.actuator();
    /// let (psi, theta, h) = (0.3, 0.5, 1e-5);
    /// let mut at = FiberLengths::default();
    /// let bend = Bend { axis_rad: psi, angle: BendAngle::Total(theta) };
    /// act.fiber_length_rates_into(&bend, LengthRates::AngleAndAxis, &mut at)?;
    /// assert_eq!(at.fiber_length_mm(0), act.bend(&bend)?.fiber_length_mm(0));
    /// let len = |p: f64, t: f64| act.bend(&Bend { axis_rad: p, angle: BendAngle::Total(t) })
    ///     .unwrap().fiber_length_mm(0);
    /// // Central differences: truncation h^2 l'''/6 ~ 1e-10 mm/rad (l''' of
    /// // order the notch radius, 5 mm), rounding 1e-14 mm / h ~ 1e-9.
    /// let fd = (len(psi, theta + h) - len(psi, theta - h)) / (2.0 * h);
    /// assert!((at.fiber_angle_rate_mm(0) - fd).abs() < 1e-8);
    /// let fd = (len(psi + h, theta) - len(psi - h, theta)) / (2.0 * h);
    /// assert!((at.fiber_axis_rate_mm(0) - fd).abs() < 1e-8);
    /// # Ok::<(), smact_bend::BendError>(())
    /// ```
    pub fn fiber_length_rates_into(
        &self,
        bend: &Bend,
        rates: LengthRates,
        out: &mut FiberLengths,
    ) -> Result<()> {
        disk_poses_and_rates_into(
            self,
            bend,
            &mut out.segment_angles_rad,
            &mut out.disk_poses,
            &mut out.disk_rates,
        )?;
        frames_from_poses(out);
        let u = Some(bend.axis());
        match rates {
            LengthRates::Angle => {
                out.axis_rates.clear();
                self.lengths_and_rates(u, false, out);
            }
            LengthRates::AngleAndAxis => self.lengths_and_rates(u, true, out),
        }
        Ok(())
    }

    /// Add to `out`, a pose this actuator made ([`Actuator::fiber_lengths_into`]
    /// or [`Actuator::fiber_length_rates_into`]), the rates of its fibers'
    /// lengths in the axis psi, without making the pose again: the same bits
    /// as [`LengthRates::AngleAndAxis`] at its bend. Its lengths and strains
    /// come out the same bits, its angle rates (if any) are kept.
    pub(crate) fn add_fiber_axis_rates(&self, out: &mut FiberLengths) {
        self.lengths_and_rates(None, true, out);
    }

    /// The fiber lengths and strains from `out`'s disk frames, one loop over
    /// every fiber's notches; with `angle` (the bending axis `u`) also their
    /// rates in theta from its disk rates, and with `axis` their rates in
    /// psi (module doc). Each output it fills is cleared first; the others
    /// are left as they are. Inlined, so that each caller's loop keeps only
    /// what it asks for.
    #[inline(always)]
    fn lengths_and_rates(&self, angle: Option<Vector3<f64>>, axis: bool, out: &mut FiberLengths) {
        let n_disks = self.segment_count() + 1;
        let flat = self.fiber_flat_notches();
        let local = self.local_notches();
        let frames = &out.frames;
        out.lengths_mm.clear();
        out.strains.clear();
        if angle.is_some() {
            out.angle_rates.clear();
        }
        if axis {
            out.axis_rates.clear();
        }
        for f in 0..self.weave().fibers().len() {
            // Entry `k` of a fiber's notches is on disk `k`.
            let idx = &flat[f * n_disks..(f + 1) * n_disks];
            let (mut total, mut dl_theta, mut dl_psi) = (0.0, 0.0, 0.0);
            let mut prev = (Vector3::zeros(), Vector3::zeros(), Vector3::zeros());
            for (k, (&notch, (r, t))) in idx.iter().zip(frames).enumerate() {
                let n = local[notch].coords;
                // The notch's offset from the disk centre, position, and
                // velocities in theta and psi (module doc), those asked.
                let turned = r * n;
                let p = turned + t;
                let v_theta = match angle {
                    Some(u) => {
                        let rate = &out.disk_rates[k];
                        u.cross(&turned) * rate.turn + rate.centre
                    }
                    None => Vector3::zeros(),
                };
                let v_psi = if axis {
                    Vector3::new(p.z, 0.0, -p.x) - r * Vector3::new(n.z, 0.0, -n.x)
                } else {
                    Vector3::zeros()
                };
                if k > 0 {
                    let chord = p - prev.0;
                    let l = chord.norm();
                    total += l;
                    if angle.is_some() {
                        dl_theta += chord.dot(&(v_theta - prev.1)) / l;
                    }
                    if axis {
                        dl_psi += chord.dot(&(v_psi - prev.2)) / l;
                    }
                }
                prev = (p, v_theta, v_psi);
            }
            if angle.is_some() {
                out.angle_rates.push(dl_theta);
            }
            if axis {
                out.axis_rates.push(dl_psi);
            }
            let l0 = self.straight_fiber_mm(f);
            out.lengths_mm.push(total);
            out.strains.push((total - l0) / l0);
        }
    }
}

/// Every disk's rotation matrix and translation from `out`'s disk poses.
fn frames_from_poses(out: &mut FiberLengths) {
    out.frames.clear();
    out.frames.extend(out.disk_poses.iter().map(|pose| {
        (
            *pose.rotation.to_rotation_matrix().matrix(),
            pose.translation.vector,
        )
    }));
}

impl BentActuator {
    /// The bend this pose was made with (straight if never bent).
    pub fn bend(&self) -> Bend {
        self.bend.unwrap_or_else(Bend::straight)
    }

    /// Bend angle of every backbone segment, rad.
    pub fn segment_angles_rad(&self) -> &[f64] {
        &self.segment_angles_rad
    }

    /// Angle between the bottom and top disk normals (sum of segment
    /// angles), rad.
    pub fn total_angle_rad(&self) -> f64 {
        self.segment_angles_rad.iter().sum()
    }

    /// Rigid motion of every disk from its straight pose at the origin
    /// (disk `i`'s local frame: centre at the origin, plane X-Z), bottom
    /// disk = identity.
    pub fn disk_poses(&self) -> &[Isometry3<f64>] {
        &self.disk_poses
    }

    /// Centre of disk `disk`, mm.
    pub fn disk_centre(&self, disk: usize) -> Point3<f64> {
        Point3::from(self.disk_poses[disk].translation.vector)
    }

    /// Unit normal of disk `disk` (the backbone's tangent there).
    pub fn disk_normal(&self, disk: usize) -> Vector3<f64> {
        self.disk_poses[disk].rotation * Vector3::y()
    }

    /// Angle disk `disk`'s normal has turned from +Y, rad (sum of the
    /// segment angles below it).
    pub fn disk_turned_rad(&self, disk: usize) -> f64 {
        self.segment_angles_rad[..disk].iter().sum()
    }

    /// Every notch's position, mm, all disks flattened bottom to top
    /// (index with [`Actuator::flat_notch_index`]).
    pub fn notch_positions(&self) -> &[Point3<f64>] {
        &self.notch_positions
    }

    /// Position of notch `notch` of disk `disk`, mm.
    pub fn notch_position(&self, disk: usize, notch: usize) -> Point3<f64> {
        self.notch_positions[self.notch_offset[disk] + notch]
    }

    /// Number of segments of each fiber (disks - 1).
    pub fn segments_per_fiber(&self) -> usize {
        self.segments_per_fiber
    }

    /// Number of fibers.
    pub fn fiber_count(&self) -> usize {
        self.fiber_strains.len()
    }

    /// Bent length of segment `segment` of fiber `fiber`, mm.
    pub fn segment_length_mm(&self, fiber: usize, segment: usize) -> f64 {
        self.segment_lengths_mm[fiber * self.segments_per_fiber + segment]
    }

    /// Strain change of segment `segment` of fiber `fiber`,
    /// `(l_bent - l_straight)/l_straight`.
    pub fn segment_strain(&self, fiber: usize, segment: usize) -> f64 {
        self.segment_strains[fiber * self.segments_per_fiber + segment]
    }

    /// All segment strains, fiber-major.
    pub fn segment_strains(&self) -> &[f64] {
        &self.segment_strains
    }

    /// Bent length of the whole fiber, mm.
    pub fn fiber_length_mm(&self, fiber: usize) -> f64 {
        self.fiber_lengths_mm[fiber]
    }

    /// Strain change of the whole fiber (total length change over total
    /// straight length).
    pub fn fiber_strain(&self, fiber: usize) -> f64 {
        self.fiber_strains[fiber]
    }

    /// All whole-fiber strains.
    pub fn fiber_strains(&self) -> &[f64] {
        &self.fiber_strains
    }

    /// What fiber `fiber` has to do: contract, be stretched, or nothing.
    pub fn fiber_action(&self, fiber: usize) -> FiberAction {
        FiberAction::of_strain(self.fiber_strains[fiber])
    }

    /// Point of the backbone at arc length `s_mm` from the bottom disk
    /// (clamped to the actuator), mm.
    pub fn backbone_point(&self, s_mm: f64) -> Point3<f64> {
        let h = &self.segment_heights_mm;
        let n_seg = self.segment_angles_rad.len();
        if n_seg == 0 {
            return Point3::origin();
        }
        let s = s_mm.clamp(0.0, h[n_seg]);
        let j = h[1..n_seg].partition_point(|&hj| hj <= s);
        let d = h[j + 1] - h[j];
        let frac = (s - h[j]) / d;
        let pose = &self.disk_poses[j];
        let (lateral, axial) = end_offsets(frac * d, frac * self.segment_angles_rad[j]);
        // The bend direction and Y, turned with disk j.
        let turned_b = pose.rotation * self.bend_direction;
        let turned_y = pose.rotation * Vector3::y();
        Point3::from(pose.translation.vector + turned_b * lateral + turned_y * axial)
    }

    /// The backbone as a polyline with `samples_per_segment` (>= 1) pieces
    /// per segment, bottom to top, mm.
    pub fn backbone_polyline(&self, samples_per_segment: usize) -> Vec<Point3<f64>> {
        let n = samples_per_segment.max(1);
        let h = &self.segment_heights_mm;
        let mut pts = Vec::with_capacity(self.segment_angles_rad.len() * n + 1);
        for j in 0..self.segment_angles_rad.len() {
            for k in 0..n {
                pts.push(self.backbone_point(h[j] + (h[j + 1] - h[j]) * k as f64 / n as f64));
            }
        }
        if let Some(&top) = h.last() {
            pts.push(self.backbone_point(top));
        }
        pts
    }

    /// The bending axis `u` of this pose (unit, in the bottom disk's plane).
    pub fn axis(&self) -> Vector3<f64> {
        self.axis
    }

    /// Rotation of the top disk.
    pub fn top_rotation(&self) -> UnitQuaternion<f64> {
        self.disk_poses
            .last()
            .map_or_else(UnitQuaternion::identity, |p| p.rotation)
    }

    /// Centre of curvature's direction in the bottom disk plane (unit).
    pub fn bend_direction(&self) -> Unit<Vector3<f64>> {
        Unit::new_unchecked(self.bend_direction)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Preset;
    use crate::pose::BendAngle;

    /// The rates in psi added to a kept pose are those of a pose made with
    /// both rates, bit for bit (the same operations on the same frames), and
    /// the kept pose's lengths, strains and rates in theta do not change:
    /// on the presets, straight to strongly bent, total and per-segment
    /// angles, axes round the turn.
    #[test]
    fn axis_rates_added_to_a_kept_pose_are_those_made_with_it() {
        for preset in [Preset::OnePair, Preset::TwoPair, Preset::ThreePair] {
            let act = preset.actuator();
            for (psi, theta) in [(0.0, 0.0), (0.3, 0.05), (2.0, 0.8), (-1.1, 2.5)] {
                for angle in [BendAngle::Total(theta), BendAngle::PerSegment(theta / 4.0)] {
                    let bend = Bend {
                        axis_rad: psi,
                        angle,
                    };
                    let mut both = FiberLengths::default();
                    act.fiber_length_rates_into(&bend, LengthRates::AngleAndAxis, &mut both)
                        .unwrap();
                    let mut kept = FiberLengths::default();
                    act.fiber_length_rates_into(&bend, LengthRates::Angle, &mut kept)
                        .unwrap();
                    act.add_fiber_axis_rates(&mut kept);
                    let mut lean = FiberLengths::default();
                    act.fiber_lengths_into(&bend, &mut lean).unwrap();
                    act.add_fiber_axis_rates(&mut lean);
                    let bits = |p: &FiberLengths| -> Vec<[u64; 4]> {
                        (0..act.weave().fibers().len())
                            .map(|f| {
                                [
                                    p.fiber_length_mm(f).to_bits(),
                                    p.fiber_strain(f).to_bits(),
                                    p.fiber_angle_rate_mm(f).to_bits(),
                                    p.fiber_axis_rate_mm(f).to_bits(),
                                ]
                            })
                            .collect()
                    };
                    let case = format!("{preset:?} psi {psi} {angle:?}");
                    assert_eq!(bits(&kept), bits(&both), "{case}");
                    // Made without the rates in theta: those stay 0.
                    let without_angle: Vec<[u64; 4]> = bits(&both)
                        .into_iter()
                        .map(|[l, s, _, a]| [l, s, 0f64.to_bits(), a])
                        .collect();
                    assert_eq!(bits(&lean), without_angle, "{case}");
                }
            }
        }
    }
}
