//! The weave: which notch each SMA fiber passes on every disk (thesis
//! Section 5.1, Fig. 5.1-5.3), as plain data, with generators for the
//! thesis's patterns.
//!
//! A fiber is one wire from the bottom to the top disk; between two disks it
//! is a straight *segment* from its notch on disk `i` to its notch on disk
//! `i+1`. Fibers come in mirror-symmetric pairs so that, when both contract,
//! their twisting and radial pulls cancel and only the axial pull is left
//! (as in the counter-rotating helix of Chapter 4).
//!
//! Generators:
//! - [`Weave::bending_pairs`]: `n` pairs of zig-zag fibers (1 pair = 2
//!   bending directions, 2 pairs = 4, 3 pairs = 6; Fig. 5.1-5.3). Fiber `An`
//!   zig-zags between the notches at `gamma - beta/2` and `gamma + beta/2`
//!   (one counter-rotating helix step of offset `beta` up, one back), with
//!   `gamma = first + n*180/pairs`; its partner `Bn` is its mirror image in the
//!   plane through the backbone perpendicular to `gamma`, so it lies on the
//!   opposite side (`gamma + 180`) and turns the other way on every segment.
//! - [`Weave::counter_rotating_helix`]: the tension actuator's weave of
//!   Chapter 4 (`2*Nn` fibers, notch index `k +- i*step`).

use crate::error::{BendError, Result};
use crate::geometry::Disk;

/// Angle tolerance for finding a generated notch on a disk, rad (1e-6 rad is
/// far below any machining tolerance and far above round-off of `k*step`).
const NOTCH_ANGLE_TOL_RAD: f64 = 1e-6;

/// One SMA fiber: the notch it passes on every disk, bottom to top.
#[derive(Debug, Clone, PartialEq)]
pub struct Fiber {
    /// Unique name, used in tables and the 3D view.
    pub name: String,
    /// `notches[i]` = index of the notch on disk `i`; one entry per disk.
    pub notches: Vec<usize>,
}

/// The fibers and which of them are mirror pairs.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Weave {
    fibers: Vec<Fiber>,
    pairs: Vec<(usize, usize)>,
}

impl Weave {
    /// Build a weave from fibers and pairs (indices into `fibers`).
    ///
    /// Fiber names must be unique; a pair joins two different fibers and a
    /// fiber belongs to at most one pair. Notch indices are checked against
    /// the disks by [`crate::Actuator::new`].
    pub fn new(fibers: Vec<Fiber>, pairs: Vec<(usize, usize)>) -> Result<Weave> {
        for (i, f) in fibers.iter().enumerate() {
            if fibers[..i].iter().any(|g| g.name == f.name) {
                return Err(BendError::DuplicateFiber {
                    name: f.name.clone(),
                });
            }
        }
        let name = |i: usize| {
            fibers
                .get(i)
                .map_or_else(|| format!("#{i}"), |f| f.name.clone())
        };
        let mut used = vec![false; fibers.len()];
        for &(a, b) in &pairs {
            let reason = if a >= fibers.len() || b >= fibers.len() {
                Some(format!("there are only {} fibers", fibers.len()))
            } else if a == b {
                Some("a fiber cannot pair with itself".to_string())
            } else if used[a] || used[b] {
                Some("a fiber belongs to at most one pair".to_string())
            } else {
                None
            };
            if let Some(reason) = reason {
                return Err(BendError::BadPair {
                    first: name(a),
                    second: name(b),
                    reason,
                });
            }
            used[a] = true;
            used[b] = true;
        }
        Ok(Weave { fibers, pairs })
    }

    /// The fibers.
    pub fn fibers(&self) -> &[Fiber] {
        &self.fibers
    }

    /// Mirror pairs, as fiber indices.
    pub fn pairs(&self) -> &[(usize, usize)] {
        &self.pairs
    }

    /// Index of the fiber called `name`.
    pub fn fiber_index(&self, name: &str) -> Option<usize> {
        self.fibers.iter().position(|f| f.name == name)
    }

    /// The mirror partner of fiber `f`, if it is in a pair.
    pub fn partner(&self, f: usize) -> Option<usize> {
        self.pairs.iter().find_map(|&(a, b)| {
            if a == f {
                Some(b)
            } else if b == f {
                Some(a)
            } else {
                None
            }
        })
    }

    /// `pairs` mirror pairs of zig-zag fibers for bending (Fig. 5.1-5.3).
    ///
    /// Pair `p` (0-based) points at `gamma_p = first_pair_rad + p*pi/pairs`.
    /// Fiber `A{p+1}` passes `gamma_p - beta/2` on even disks and
    /// `gamma_p + beta/2` on odd disks; `B{p+1}` is its mirror image in the
    /// plane through the backbone perpendicular to `gamma_p`: it passes
    /// `gamma_p + pi + beta/2` on even disks and `gamma_p + pi - beta/2` on odd
    /// ones. `beta = 0` gives straight axial fibers. Every angle must be a
    /// notch of the disk (within 1e-6 rad), else [`BendError::NoNotchAtAngle`].
    pub fn bending_pairs(
        disks: &[Disk],
        pairs: usize,
        beta_rad: f64,
        first_pair_rad: f64,
    ) -> Result<Weave> {
        if pairs == 0 {
            return Err(BendError::CountOutOfRange {
                field: "weave.pairs".into(),
                value: pairs,
                allowed: ">= 1".into(),
            });
        }
        if !(beta_rad.is_finite() && (0.0..std::f64::consts::PI).contains(&beta_rad)) {
            return Err(BendError::OutOfRange {
                field: "weave.beta_deg".into(),
                value: beta_rad.to_degrees(),
                allowed: "in [0, 180)".into(),
            });
        }
        crate::error::finite("weave.first_pair_deg", first_pair_rad)?;
        let pi = std::f64::consts::PI;
        let mut fibers = Vec::with_capacity(2 * pairs);
        let mut pair_idx = Vec::with_capacity(pairs);
        for p in 0..pairs {
            let gamma = first_pair_rad + p as f64 * pi / pairs as f64;
            let a_angle = |i: usize| {
                if i % 2 == 0 {
                    gamma - beta_rad / 2.0
                } else {
                    gamma + beta_rad / 2.0
                }
            };
            // Mirror in the plane perpendicular to gamma: a -> 2*gamma + pi - a.
            let b_angle = |i: usize| 2.0 * gamma + pi - a_angle(i);
            for (name, angle) in [
                (format!("A{}", p + 1), &a_angle as &dyn Fn(usize) -> f64),
                (format!("B{}", p + 1), &b_angle),
            ] {
                let notches = disks
                    .iter()
                    .enumerate()
                    .map(|(i, disk)| {
                        let want = angle(i);
                        disk.notch_at_angle(want, NOTCH_ANGLE_TOL_RAD)
                            .map_err(|nearest| BendError::NoNotchAtAngle {
                                fiber: name.clone(),
                                disk: i,
                                angle_deg: want.to_degrees().rem_euclid(360.0),
                                nearest_deg: nearest.to_degrees().rem_euclid(360.0),
                            })
                    })
                    .collect::<Result<Vec<_>>>()?;
                fibers.push(Fiber { name, notches });
            }
            pair_idx.push((2 * p, 2 * p + 1));
        }
        Weave::new(fibers, pair_idx)
    }

    /// The counter-rotating helix of the tension actuator (Chapter 4): on
    /// disks with `Nn` notches each, fiber `cw{k}` passes notch
    /// `(k + i*step) mod Nn` on disk `i` and `ccw{k}` passes
    /// `(k - i*step) mod Nn`; `(cw{k}, ccw{k})` are mirror pairs. The offset
    /// angle is `beta = step * 360/Nn` when the notches are evenly spaced and
    /// listed in angle order (as [`Disk::regular`] makes them).
    pub fn counter_rotating_helix(disks: &[Disk], step_notches: usize) -> Result<Weave> {
        let nn = disks.first().map_or(0, |d| d.notches.len());
        if nn == 0 {
            return Err(BendError::CountOutOfRange {
                field: "disks.notch_count".into(),
                value: 0,
                allowed: ">= 1".into(),
            });
        }
        if let Some(d) = disks.iter().find(|d| d.notches.len() != nn) {
            return Err(BendError::CountOutOfRange {
                field: "disks.notch_count (every disk, for the helix weave)".into(),
                value: d.notches.len(),
                allowed: format!("equal to the bottom disk's {nn}"),
            });
        }
        let mut fibers = Vec::with_capacity(2 * nn);
        let mut pairs = Vec::with_capacity(nn);
        for k in 0..nn {
            let cw = (0..disks.len())
                .map(|i| (k + i * step_notches) % nn)
                .collect();
            let ccw = (0..disks.len())
                .map(|i| (k + nn - (i * step_notches) % nn) % nn)
                .collect();
            fibers.push(Fiber {
                name: format!("cw{k}"),
                notches: cw,
            });
            fibers.push(Fiber {
                name: format!("ccw{k}"),
                notches: ccw,
            });
            pairs.push((2 * k, 2 * k + 1));
        }
        Weave::new(fibers, pairs)
    }
}
