//! Design optimisation of the woven tension actuator: the thesis's Section
//! 4.3 closes with "the modelling software could be used by nonlinear search
//! techniques in order to automate the design process". This module does
//! that for the whole design space at once.
//!
//! Given an envelope (diameter, length), a stroke, a thermal state
//! ([`Drive`]), fiber diameters to choose from and limits (fiber strain,
//! stress, notch pitch), it evaluates Eq. 4.8 (`F = 2 Nn sin(alpha)
//! sigma(eps, Rm) s`, exact or linearised strain, Eq. 4.1-4.4 geometry) on
//! every point of a grid of `(fiber, Nn, Ns, D, beta, La)` and returns
//!
//! * [`Goal::MaxForce`]: the designs pulling most at the stroke;
//! * [`Goal::MinMass`]: the lightest designs pulling at least a force;
//! * [`Goal::Pareto`]: the non-dominated designs of force against mass.
//!
//! The integers `Nn`, `Ns` are searched exactly over their ranges; `D`,
//! `La` and `beta` on grids ([`SearchGrid`]). The grid is evaluated in
//! parallel (rayon) without allocation per geometry; the best candidates'
//! continuous variables are then refined by coordinate-wise golden-section
//! search ([`crate::root::golden_max`]) inside their grid cells, accepting
//! only feasible improvements. Results do not depend on the number of
//! threads: every candidate carries its grid index and every comparison
//! breaks ties by it, so each reduction has one answer.
//!
//! ```
//! use smact_actuator::optimize::{Envelope, Goal, OptimizeProblem, Optimizer, RunOptions, SearchGrid};
//! use smact_actuator::{ActuatorSpec, Drive};
//! let mut p = OptimizeProblem::new(
//!     ActuatorSpec::preset("microgripper-a")?,
//!     Envelope { diameter_mm: 6.0, length_mm: 13.0 },
//!     0.3,
//!     Drive::AUSTENITE,
//! );
//! p.grid = SearchGrid { notches: (1, 6), disks: (2, 8), diameter_points: 6, length_points: 12, ..SearchGrid::default() };
//! let opt = Optimizer::new(&p)?;
//! let r = opt.run(Goal::MaxForce, &RunOptions::default())?;
//! let best = &r.designs[0];
//! assert!(best.force_n > 0.0 && best.fiber_strain <= 0.05);
//! assert_eq!(r.evaluated, opt.grid_size());
//! # Ok::<(), smact_actuator::ActuatorError>(())
//! ```

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::design::DesignParams;
use crate::drive::{Drive, Phase};
use crate::error::ActuatorError;
use crate::geometry::{Geometry, StrainModel};
use crate::model::ActuatorModel;
use crate::root::golden_max;
use crate::spec::{ActuatorSpec, SPEC_RANGES};

/// The space the actuator must fit in, mm.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Envelope {
    /// Largest outer diameter, mm: the disk diameter plus one fiber diameter must fit.
    pub diameter_mm: f64,
    /// Largest overall length at the stroke, mm: `La + stroke + disk thickness` must fit.
    pub length_mm: f64,
}

/// How the offset angle beta is searched.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum OffsetAngleGrid {
    /// `points` values `180 (j+1)/points` deg, `j = 0..points`. The force,
    /// strain and mass depend on beta only through the chord
    /// `D sin(beta/2)`, which is symmetric about 180 deg, so (0, 180] covers
    /// every design of (0, 360).
    Free {
        /// Number of angles (at least 1).
        points: usize,
    },
    /// The notch-aligned angles `k 360/Nn`, `k = 1..=Nn/2` (k and Nn-k give
    /// the same chord); `Nn = 1` has none and is skipped.
    NotchMultiples,
}

/// The grid searched. Every field's default is in [`SearchGrid::default`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct SearchGrid {
    /// Inclusive range of notches per disk Nn (default 1 to 24).
    pub notches: (u32, u32),
    /// Inclusive range of disks Ns (default 2 to 24).
    pub disks: (u32, u32),
    /// Disk diameters `Dmax (i+1)/n`, `i = 0..n`, with `Dmax` the envelope
    /// diameter minus the fiber diameter; those not above the fiber
    /// diameter are skipped (default 24).
    pub diameter_points: usize,
    /// Contracted lengths `Lmax (i+1)/n`, `i = 0..n`, with `Lmax` the
    /// envelope length minus the stroke and the disk thickness (default 48).
    pub length_points: usize,
    /// Offset angles (default 36 free angles, every 5 deg).
    pub offset_angle: OffsetAngleGrid,
}

impl Default for SearchGrid {
    fn default() -> Self {
        SearchGrid {
            notches: (1, 24),
            disks: (2, 24),
            diameter_points: 24,
            length_points: 48,
            offset_angle: OffsetAngleGrid::Free { points: 36 },
        }
    }
}

/// Limits every design must meet besides the envelope. `None`: unconstrained.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize)]
pub struct Limits {
    /// Largest fiber strain at the stroke (default: the base spec's `max_fiber_strain`).
    pub max_fiber_strain: Option<f64>,
    /// Largest fiber stress at the stroke, MPa.
    pub max_stress_mpa: Option<f64>,
    /// Smallest arc between neighbouring notches, `pi D/Nn`, mm (fiber
    /// interference, which the thesis names but does not model).
    pub min_notch_pitch_mm: Option<f64>,
}

/// What to optimise.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Goal {
    /// The largest net force at the stroke.
    MaxForce,
    /// The lightest design pulling at least `force_n` at the stroke.
    MinMass {
        /// Required force, N.
        force_n: f64,
    },
    /// The designs not beaten in both force (more) and mass (less).
    Pareto,
}

/// A design optimisation problem: plain data, checked by [`Optimizer::new`].
#[derive(Clone, Debug, PartialEq)]
pub struct OptimizeProblem {
    /// Supplies everything but the searched variables: material, wiring,
    /// disk thickness, and the disk mass, which scales with the disk area
    /// from the base's `disk_mass_g` at its `disk_diameter_mm`. It must have
    /// no preloading springs.
    pub base: ActuatorSpec,
    /// Exact (default) or Eq. 4.8's linearised strain.
    pub strain_model: StrainModel,
    /// The envelope.
    pub envelope: Envelope,
    /// Stroke at which the force is evaluated, mm.
    pub stroke_mm: f64,
    /// Thermal state at the stroke.
    pub drive: Drive,
    /// Fiber diameters to choose from, mm (default: the base's).
    pub fiber_diameters_mm: Vec<f64>,
    /// Limits.
    pub limits: Limits,
    /// The grid.
    pub grid: SearchGrid,
}

impl OptimizeProblem {
    /// A problem with the base's fiber, default limits and the default grid.
    pub fn new(base: ActuatorSpec, envelope: Envelope, stroke_mm: f64, drive: Drive) -> Self {
        OptimizeProblem {
            fiber_diameters_mm: vec![base.fiber_diameter_mm],
            base,
            strain_model: StrainModel::Exact,
            envelope,
            stroke_mm,
            drive,
            limits: Limits::default(),
            grid: SearchGrid::default(),
        }
    }
}

/// How to run a search.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RunOptions {
    /// Number of designs returned for [`Goal::MaxForce`] and [`Goal::MinMass`] (default 5).
    pub top: usize,
    /// Refine the continuous variables of the returned designs (default true).
    pub refine: bool,
    /// Evaluate the grid on all threads (default true); the results are identical either way.
    pub parallel: bool,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            top: 5,
            refine: true,
            parallel: true,
        }
    }
}

/// One design found, with everything at the stroke. Units in the names.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct OptimizedDesign {
    /// Fiber diameter, mm.
    pub fiber_diameter_mm: f64,
    /// Nn, Ns, La, D, beta.
    pub params: DesignParams,
    /// Net pulling force at the stroke, N.
    pub force_n: f64,
    /// Fiber strain at the stroke.
    pub fiber_strain: f64,
    /// Fiber stress at the stroke, MPa.
    pub stress_mpa: f64,
    /// Martensite fraction at the stroke.
    pub rm: f64,
    /// Displacement gain `1/sin(alpha)` of the contracted actuator (Eq. 4.7).
    pub gain: f64,
    /// Total mass (fibers and disks), g.
    pub mass_g: f64,
    /// Mass of the fibers, g.
    pub fiber_mass_g: f64,
    /// Mass of the disks, g.
    pub disk_mass_g: f64,
    /// Overall length at the stroke, `La + stroke + disk thickness`, mm.
    pub overall_length_mm: f64,
    /// Outer diameter, `D + fiber diameter`, mm.
    pub outer_diameter_mm: f64,
    /// `1 - strain/max strain` (0 at the limit).
    pub strain_margin: f64,
    /// `1 - stress/max stress`, when a stress limit is set.
    pub stress_margin: Option<f64>,
    /// `force/required - 1` for [`Goal::MinMass`].
    pub force_margin: Option<f64>,
    /// Envelope length left over, mm.
    pub length_margin_mm: f64,
    /// Envelope diameter left over, mm.
    pub diameter_margin_mm: f64,
    /// Index of the grid point it came from (the tie-break order).
    pub grid_index: u64,
    /// Whether the continuous variables were refined off the grid.
    pub refined: bool,
}

/// The answer of a search.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct OptimizeResult {
    /// The goal.
    pub goal: Goal,
    /// The best designs in the goal's order, or the Pareto front by increasing mass.
    pub designs: Vec<OptimizedDesign>,
    /// The strongest feasible design of the grid (before refinement).
    pub strongest: OptimizedDesign,
    /// Grid points evaluated.
    pub evaluated: u64,
    /// Grid points meeting every constraint.
    pub feasible: u64,
}

/// A grid point of the search that met every limit, as a [`Partial`]
/// carries it (plain data, serialisable, exact: the search's ordering and
/// refinement use these fields only).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GridPoint {
    /// Net force at the stroke, N.
    pub force_n: f64,
    /// Actuator mass, g.
    pub mass_g: f64,
    /// Position in the whole search grid (the tie-breaker of every order).
    pub index: u64,
    /// Which of the problem's fiber diameters.
    pub fiber: usize,
    /// Notches per disk Nn.
    pub notches: u32,
    /// Disks Ns.
    pub disks: u32,
    /// Disk diameter D, mm.
    pub diameter_mm: f64,
    /// Offset angle beta, deg.
    pub offset_angle_deg: f64,
    /// Contracted length La, mm.
    pub length_mm: f64,
    /// Already refined (always false in a partial).
    pub refined: bool,
}

/// What the search found in a block of its work units (one `(fiber, Nn,
/// Ns)` each, see [`Optimizer::work_units`]): the counts, the strongest
/// point, the best points for the goal and the Pareto front. Partials of
/// blocks that cover every unit, finished together by
/// [`Optimizer::finish`] in any order, give exactly what
/// [`Optimizer::run`] gives: every order the search keeps is total (grid
/// index last). This is how a search is split over machines.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Partial {
    /// Geometries evaluated.
    pub evaluated: u64,
    /// Geometries that met every limit.
    pub feasible: u64,
    /// The strongest feasible point.
    pub strongest: Option<GridPoint>,
    /// The best `top` points for the goal (max-force, min-mass), best first.
    pub top: Vec<GridPoint>,
    /// The non-dominated points (Pareto goal), by increasing mass.
    pub front: Vec<GridPoint>,
}

/// Per fiber diameter: the model and the diameters searched.
#[derive(Clone, Debug)]
struct FiberCase {
    diameter_mm: f64,
    model: ActuatorModel,
    /// `(D, disk mass g)` of the diameter grid (None where `D <= fiber`).
    diameters: Vec<Option<(f64, f64)>>,
    /// Largest disk diameter, mm.
    d_max: f64,
}

/// A validated, precomputed optimisation problem.
#[derive(Clone, Debug)]
pub struct Optimizer {
    problem: OptimizeProblem,
    cases: Vec<FiberCase>,
    lengths: Vec<f64>,
    /// Longest length searched: the envelope's room, at most the actuator
    /// range's largest length (SPEC_RANGES).
    l_max: f64,
    /// Smallest length and disk diameter of the actuator ranges
    /// (SPEC_RANGES): no design below them is scored, so the winner is a
    /// valid actuator (the refinement once walked a length down to 4e-10 mm).
    l_min: f64,
    d_min: f64,
    /// Free angles `(beta, sin(beta/2))`.
    free_angles: Vec<(f64, f64)>,
    max_strain: f64,
    max_stress: f64,
    min_pitch: f64,
    /// Index strides.
    beta_slots: u64,
}

/// Largest grid the optimiser accepts: 1e10 geometries take 3 minutes at
/// 16 ns each (Austenite, closed-form stress) and about 20 minutes at 230 ns
/// each on two cores (rated current), docs/PERFORMANCE.md; a larger grid
/// would run for hours, so it is refused before any work.
pub const MAX_GRID_SIZE: u64 = 10_000_000_000;

impl Optimizer {
    /// Validates every input (naming the field) and precomputes the grid.
    pub fn new(p: &OptimizeProblem) -> Result<Self, ActuatorError> {
        p.base.validate()?;
        if p.base.spring_rate_n_per_mm != 0.0 {
            return Err(ActuatorError::invalid(
                "spring_rate_n_per_mm",
                p.base.spring_rate_n_per_mm,
                "the optimiser searches actuators without preloading springs: set it to 0",
            ));
        }
        let env = p.envelope;
        if !(env.diameter_mm.is_finite() && env.diameter_mm > 0.0) {
            return Err(ActuatorError::invalid(
                "envelope_diameter_mm",
                env.diameter_mm,
                "must be a positive diameter",
            ));
        }
        if !(env.length_mm.is_finite() && env.length_mm > 0.0) {
            return Err(ActuatorError::invalid(
                "envelope_length_mm",
                env.length_mm,
                "must be a positive length",
            ));
        }
        if !(p.stroke_mm.is_finite() && p.stroke_mm > 0.0) {
            return Err(ActuatorError::invalid(
                "stroke_mm",
                p.stroke_mm,
                "must be a positive stroke",
            ));
        }
        let l_max = env.length_mm - p.stroke_mm - p.base.disk_thickness_mm;
        let length_range = smact_fiber::range::lookup(SPEC_RANGES, "length_mm");
        let diameter_range = smact_fiber::range::lookup(SPEC_RANGES, "disk_diameter_mm");
        if l_max < length_range.lo {
            return Err(ActuatorError::invalid(
                "stroke_mm",
                p.stroke_mm,
                format!(
                    "leaves no contracted length of at least {} mm in the {} mm envelope \
                     (disk thickness {} mm)",
                    length_range.lo, env.length_mm, p.base.disk_thickness_mm
                ),
            ));
        }
        // A longer envelope than an actuator may be: searched up to the range.
        let l_max = l_max.min(length_range.hi);
        if p.fiber_diameters_mm.is_empty() {
            return Err(ActuatorError::invalid(
                "fiber_diameters_mm",
                0.0,
                "give at least one fiber diameter",
            ));
        }
        let g = p.grid;
        // The counts of every design searched: the actuator's own ranges
        // (SPEC_RANGES), the largest at least the smallest.
        for (key, (lo, hi)) in [("notches", g.notches), ("disks", g.disks)] {
            let range = smact_fiber::range::lookup(SPEC_RANGES, key);
            let (min, max) = (format!("{key}_min"), format!("{key}_max"));
            range.check(&min, lo as f64, ActuatorError::invalid)?;
            if hi < lo {
                return Err(ActuatorError::invalid(
                    &max,
                    hi as f64,
                    format!("must be at least {min} ({lo})"),
                ));
            }
            range.check(&max, hi as f64, ActuatorError::invalid)?;
        }
        for (field, n) in [
            ("diameter_points", g.diameter_points),
            ("length_points", g.length_points),
        ] {
            if !(1..=1_000_000).contains(&n) {
                return Err(ActuatorError::invalid(
                    field,
                    n as f64,
                    "must be between 1 and 1000000",
                ));
            }
        }
        if let OffsetAngleGrid::Free { points } = g.offset_angle
            && !(1..=1_000_000).contains(&points)
        {
            return Err(ActuatorError::invalid(
                "offset_angle_points",
                points as f64,
                "must be between 1 and 1000000",
            ));
        }
        let max_strain = p.limits.max_fiber_strain.unwrap_or(p.base.max_fiber_strain);
        if !(max_strain.is_finite() && max_strain > 0.0 && max_strain <= 1.0) {
            return Err(ActuatorError::invalid(
                "max_fiber_strain",
                max_strain,
                "must be between 0 (exclusive) and 1",
            ));
        }
        let pos = |field: &str, v: Option<f64>| match v {
            Some(v) if !(v.is_finite() && v > 0.0) => Err(ActuatorError::invalid(
                field,
                v,
                "must be a positive number",
            )),
            _ => Ok(()),
        };
        pos("max_stress_mpa", p.limits.max_stress_mpa)?;
        pos("min_notch_pitch_mm", p.limits.min_notch_pitch_mm)?;
        let mut cases = Vec::with_capacity(p.fiber_diameters_mm.len());
        for (k, &fd) in p.fiber_diameters_mm.iter().enumerate() {
            if !(fd.is_finite() && fd > 0.0 && 2.0 * fd < env.diameter_mm) {
                return Err(ActuatorError::invalid(
                    "fiber_diameters_mm",
                    fd,
                    format!(
                        "must be positive and below half the envelope diameter ({} mm), \
                         so that a disk larger than the fiber fits",
                        env.diameter_mm
                    ),
                ));
            }
            if p.fiber_diameters_mm[..k].contains(&fd) {
                return Err(ActuatorError::invalid(
                    "fiber_diameters_mm",
                    fd,
                    "is listed twice: give each diameter once",
                ));
            }
            let d_max = env.diameter_mm - fd;
            let spec = ActuatorSpec {
                fiber_diameter_mm: fd,
                disk_diameter_mm: d_max,
                ..p.base.clone()
            };
            let model = ActuatorModel::new(&spec)?.with_strain_model(p.strain_model);
            let n = g.diameter_points;
            let diameters = (0..n)
                .map(|i| {
                    let d = d_max * (i + 1) as f64 / n as f64;
                    (d > fd && d >= diameter_range.lo).then(|| (d, disk_mass_g(&p.base, d)))
                })
                .collect();
            cases.push(FiberCase {
                diameter_mm: fd,
                model,
                diameters,
                d_max,
            });
        }
        // The drive is validated once against the first fiber (the checks
        // do not depend on the geometry or the fiber).
        cases[0].model.phase(&p.drive)?;
        let nl = g.length_points;
        let lengths = (0..nl)
            .map(|i| l_max * (i + 1) as f64 / nl as f64)
            .filter(|&l| l >= length_range.lo)
            .collect();
        let (free_angles, beta_slots) = match g.offset_angle {
            OffsetAngleGrid::Free { points } => (
                (0..points)
                    .map(|j| {
                        let b = 180.0 * (j + 1) as f64 / points as f64;
                        (b, (0.5 * b.to_radians()).sin())
                    })
                    .collect(),
                points as u64,
            ),
            OffsetAngleGrid::NotchMultiples => (Vec::new(), (g.notches.1 / 2).max(1) as u64),
        };
        let o = Optimizer {
            problem: p.clone(),
            cases,
            lengths,
            l_max,
            l_min: length_range.lo,
            d_min: diameter_range.lo,
            free_angles,
            max_strain,
            max_stress: p.limits.max_stress_mpa.unwrap_or(f64::INFINITY),
            min_pitch: p.limits.min_notch_pitch_mm.unwrap_or(0.0),
            beta_slots,
        };
        let size = o.grid_size();
        if size > MAX_GRID_SIZE {
            return Err(ActuatorError::invalid(
                "grid",
                size as f64,
                format!("has more than {MAX_GRID_SIZE} points: use coarser grids"),
            ));
        }
        if size == 0 {
            return Err(ActuatorError::invalid(
                "grid",
                0.0,
                "has no geometry: with offset angles at multiples of 360/Nn, \
                 allow at least 2 notches",
            ));
        }
        Ok(o)
    }

    /// The problem solved.
    pub fn problem(&self) -> &OptimizeProblem {
        &self.problem
    }

    /// Number of grid points a search evaluates.
    pub fn grid_size(&self) -> u64 {
        let g = self.problem.grid;
        let per_nn: u64 = (g.notches.0..=g.notches.1)
            .map(|nn| self.angles_of(nn) as u64)
            .sum();
        let ds: u64 = self
            .cases
            .iter()
            .map(|c| c.diameters.iter().flatten().count() as u64)
            .sum();
        per_nn * ds * (g.disks.1 - g.disks.0 + 1) as u64 * self.lengths.len() as u64
    }

    fn angles_of(&self, nn: u32) -> usize {
        match self.problem.grid.offset_angle {
            OffsetAngleGrid::Free { points } => points,
            OffsetAngleGrid::NotchMultiples => (nn / 2) as usize,
        }
    }

    /// `(beta, sin(beta/2))` of angle slot `j` for `nn` notches.
    #[inline]
    fn angle(&self, nn: u32, j: usize) -> (f64, f64) {
        match self.problem.grid.offset_angle {
            OffsetAngleGrid::Free { .. } => self.free_angles[j],
            OffsetAngleGrid::NotchMultiples => {
                let b = (j + 1) as f64 * 360.0 / nn as f64;
                (b, (0.5 * b.to_radians()).sin())
            }
        }
    }

    /// The phase at `nn` notches (a supply current divides among the fibers).
    fn phase_for(&self, case: &FiberCase, nn: u32) -> Phase {
        let g = Geometry::from_parts(nn, 2, 1.0, 1.0, 90.0);
        case.model
            .phase_at_geometry(&g, &self.problem.drive)
            .expect("drive validated in Optimizer::new")
    }

    /// The spec of a found design: the base with its variables, fiber and
    /// disk mass (scaled with the disk area).
    pub fn spec_of(&self, d: &OptimizedDesign) -> ActuatorSpec {
        let b = &self.problem.base;
        ActuatorSpec {
            name: format!(
                "optimised Nn={} Ns={} D={:.4} beta={:.3} La={:.4} fiber={}",
                d.params.notches,
                d.params.disks,
                d.params.disk_diameter_mm,
                d.params.offset_angle_deg,
                d.params.length_mm,
                d.fiber_diameter_mm
            ),
            notches: d.params.notches,
            disks: d.params.disks,
            length_mm: d.params.length_mm,
            disk_diameter_mm: d.params.disk_diameter_mm,
            offset_angle_deg: d.params.offset_angle_deg,
            // The search's designs are woven (2*Nn fibers).
            wires: None,
            fiber_diameter_mm: d.fiber_diameter_mm,
            disk_mass_g: disk_mass_g(b, d.params.disk_diameter_mm),
            ..b.clone()
        }
    }

    /// The model of a design (fiber, geometry, disk mass).
    fn model_of(&self, fiber: usize, p: &DesignParams) -> ActuatorModel {
        let mut m = self.cases[fiber].model.with_geometry(p.geometry());
        m.disk_mass_g = disk_mass_g(&self.problem.base, p.disk_diameter_mm);
        m
    }

    /// Evaluates one design off the grid: `(force, mass)` if feasible.
    fn evaluate(&self, fiber: usize, p: &DesignParams) -> Option<(f64, f64)> {
        let case = &self.cases[fiber];
        let d = p.disk_diameter_mm;
        let env = self.problem.envelope;
        let within = d > case.diameter_mm
            && d >= self.d_min
            && d <= case.d_max
            && p.length_mm >= self.l_min
            && p.length_mm <= self.l_max;
        if !within
            || d + case.diameter_mm > env.diameter_mm
            || std::f64::consts::PI * d / p.notches as f64 + 1e-12 < self.min_pitch
        {
            return None;
        }
        let m = self.model_of(fiber, p);
        let x = self.problem.stroke_mm;
        let eps = m.strain(x);
        if !at_most(eps, self.max_strain) {
            return None;
        }
        let pt = m.point(x, &self.phase_for(case, p.notches));
        if !at_most(pt.stress_mpa, self.max_stress) || !pt.force_n.is_finite() {
            return None;
        }
        Some((pt.force_n, m.mass().total_g))
    }

    /// Evaluates every geometry of one `(fiber, Nn, Ns)` into `acc`.
    /// Allocation-free apart from `acc`'s amortised growth.
    fn eval_unit(&self, unit: (usize, u32, u32), acc: &mut Collector) {
        let (fi, nn, ns) = unit;
        let case = &self.cases[fi];
        let g = self.problem.grid;
        let sm = self.problem.strain_model;
        let x = self.problem.stroke_mm;
        let phase = self.phase_for(case, nn);
        let model = &case.model;
        let area = model.fiber.area_mm2;
        let gaps = (ns - 1) as f64;
        let fibers = (2 * nn) as f64;
        let nl = self.lengths.len() as u64;
        let nd = case.diameters.len() as u64;
        let nns = (g.disks.1 - g.disks.0 + 1) as u64;
        let nnn = (g.notches.1 - g.notches.0 + 1) as u64;
        let base_index =
            ((fi as u64 * nnn + (nn - g.notches.0) as u64) * nns + (ns - g.disks.0) as u64) * nd;
        let n_angles = self.angles_of(nn);
        let mut evaluated = 0u64;
        for (di, dm) in case.diameters.iter().enumerate() {
            let Some((d, disk_mass)) = *dm else { continue };
            evaluated += (n_angles * self.lengths.len()) as u64;
            if std::f64::consts::PI * d / nn as f64 + 1e-12 < self.min_pitch {
                continue;
            }
            let disks_g = disk_mass * ns as f64;
            let springs_g = model.spring_mass_g * gaps;
            for j in 0..n_angles {
                let (beta, s) = self.angle(nn, j);
                let chord = d * s;
                let row = ((base_index + di as u64) * self.beta_slots + j as u64) * nl;
                for (li, &la) in self.lengths.iter().enumerate() {
                    // Eq. 4.1-4.3, exactly as Geometry::from_parts computes them.
                    let d0 = la / gaps;
                    let geo = Geometry {
                        notches: nn,
                        disks: ns,
                        // The search is over woven designs: 2*Nn fibers.
                        fibers: 2 * nn,
                        length_mm: la,
                        chord_mm: chord,
                        spacing0_mm: d0,
                        segment0_mm: (d0 * d0 + chord * chord).sqrt(),
                    };
                    let eps = geo.strain_in(sm, x);
                    if !at_most(eps, self.max_strain) {
                        continue;
                    }
                    let (sigma, _) = model.stress_rm(eps, &phase);
                    if !at_most(sigma, self.max_stress) {
                        continue;
                    }
                    let force = geo.factor_in(sm, x) * sigma * area;
                    // As ActuatorModel::mass: density * area * wire length.
                    let mass = model.alloy.density_kg_m3
                        * area
                        * (fibers * (gaps * geo.segment0_mm))
                        * 1e-6
                        + disks_g
                        + springs_g;
                    acc.offer(GridPoint {
                        force_n: force,
                        mass_g: mass,
                        index: row + li as u64,
                        fiber: fi,
                        notches: nn,
                        disks: ns,
                        diameter_mm: d,
                        offset_angle_deg: beta,
                        length_mm: la,
                        refined: false,
                    });
                }
            }
        }
        acc.evaluated += evaluated;
    }

    /// Runs the search for a goal.
    pub fn run(&self, goal: Goal, opts: &RunOptions) -> Result<OptimizeResult, ActuatorError> {
        self.run_with_progress(goal, opts, &|_| {})
    }

    /// Runs the search, calling `progress(n)` after each block of `n` geometries.
    pub fn run_with_progress(
        &self,
        goal: Goal,
        opts: &RunOptions,
        progress: &(dyn Fn(u64) + Sync),
    ) -> Result<OptimizeResult, ActuatorError> {
        let part = self.search(goal, opts, 0..self.work_units(), progress)?;
        self.finish(goal, opts, std::slice::from_ref(&part))
    }

    /// Work units of the search: one per fiber diameter, notch count and
    /// disk count, in that nesting order.
    pub fn work_units(&self) -> usize {
        let g = self.problem.grid;
        self.cases.len()
            * (g.notches.1 - g.notches.0 + 1) as usize
            * (g.disks.1 - g.disks.0 + 1) as usize
    }

    fn check_goal(goal: Goal, opts: &RunOptions) -> Result<(), ActuatorError> {
        if let Goal::MinMass { force_n } = goal
            && !(force_n.is_finite() && force_n > 0.0)
        {
            return Err(ActuatorError::invalid(
                "force_n",
                force_n,
                "must be a positive pulling force",
            ));
        }
        if !(1..=100_000).contains(&opts.top) {
            return Err(ActuatorError::invalid(
                "top",
                opts.top as f64,
                "must be between 1 and 100000",
            ));
        }
        Ok(())
    }

    /// Searches the work units `units` (a sub-range of
    /// `0..`[`Optimizer::work_units`]) without finishing: the partial result
    /// of one shard of a split search.
    pub fn search(
        &self,
        goal: Goal,
        opts: &RunOptions,
        units: std::ops::Range<usize>,
        progress: &(dyn Fn(u64) + Sync),
    ) -> Result<Partial, ActuatorError> {
        Self::check_goal(goal, opts)?;
        let g = self.problem.grid;
        let mut all = Vec::new();
        for fi in 0..self.cases.len() {
            for nn in g.notches.0..=g.notches.1 {
                for ns in g.disks.0..=g.disks.1 {
                    all.push((fi, nn, ns));
                }
            }
        }
        let units = all.get(units.clone()).ok_or_else(|| {
            ActuatorError::invalid(
                "units",
                units.end as f64,
                "must be within the search's work units",
            )
        })?;
        let new = || Collector::new(goal, opts.top);
        let work = |mut acc: Collector, u: &(usize, u32, u32)| {
            let before = acc.evaluated;
            self.eval_unit(*u, &mut acc);
            progress(acc.evaluated - before);
            acc
        };
        let acc = if opts.parallel {
            units
                .par_iter()
                .fold(new, work)
                .reduce(new, Collector::merge)
        } else {
            units.iter().fold(new(), work)
        };
        let acc = acc.finish();
        Ok(Partial {
            evaluated: acc.evaluated,
            feasible: acc.feasible,
            strongest: acc.strongest,
            top: acc.top,
            front: acc.front,
        })
    }

    /// Finishes a search from the partials of blocks that cover every work
    /// unit once (in any order): the best designs (refined), the front, the
    /// counts, as [`Optimizer::run`] gives them.
    pub fn finish(
        &self,
        goal: Goal,
        opts: &RunOptions,
        parts: &[Partial],
    ) -> Result<OptimizeResult, ActuatorError> {
        Self::check_goal(goal, opts)?;
        let mut acc = Collector::new(goal, opts.top);
        for p in parts {
            let mut c = Collector::new(goal, opts.top);
            c.evaluated = p.evaluated;
            c.feasible = p.feasible;
            c.strongest = p.strongest;
            c.top = p.top.clone();
            c.front = p.front.clone();
            acc = acc.merge(c);
        }
        let acc = acc.finish();
        let Some(strongest) = acc.strongest else {
            return Err(ActuatorError::Unreachable {
                what: format!(
                    "a design in the {} mm x {} mm envelope at {} mm stroke",
                    self.problem.envelope.diameter_mm,
                    self.problem.envelope.length_mm,
                    self.problem.stroke_mm
                ),
                detail: format!(
                    "none of the {} geometries meets the limits (max fiber strain {}, \
                     max stress {} MPa, min notch pitch {} mm)",
                    acc.evaluated, self.max_strain, self.max_stress, self.min_pitch
                ),
            });
        };
        let mut cands = match goal {
            Goal::Pareto => acc.front,
            _ => acc.top,
        };
        if let Goal::MinMass { force_n } = goal
            && cands.is_empty()
        {
            return Err(ActuatorError::NoFeasibleDesign {
                force_n,
                stroke_mm: self.problem.stroke_mm,
                best_force_n: strongest.force_n,
                evaluated: acc.evaluated,
            });
        }
        if opts.refine && goal != Goal::Pareto {
            for c in &mut cands {
                *c = self.refine(goal, *c);
            }
            cands.sort_by(|a, b| goal_order(goal, a, b));
            // Neighbouring grid points often refine to the same optimum.
            let mut kept: Vec<GridPoint> = Vec::with_capacity(cands.len());
            for c in cands {
                let dup = kept.iter().any(|k| {
                    k.fiber == c.fiber
                        && k.notches == c.notches
                        && k.disks == c.disks
                        && (k.force_n - c.force_n).abs() <= 1e-9 * k.force_n.abs()
                        && (k.mass_g - c.mass_g).abs() <= 1e-9 * k.mass_g.abs()
                });
                if !dup {
                    kept.push(c);
                }
            }
            cands = kept;
        }
        let designs = cands.iter().map(|c| self.design(goal, c)).collect();
        Ok(OptimizeResult {
            goal,
            designs,
            strongest: self.design(goal, &strongest),
            evaluated: acc.evaluated,
            feasible: acc.feasible,
        })
    }

    /// Coordinate-wise golden-section refinement of `La`, `D` (and a free
    /// `beta`) within one grid step either side, three sweeps; only feasible
    /// improvements in the goal's order are kept.
    fn refine(&self, goal: Goal, c: GridPoint) -> GridPoint {
        let g = self.problem.grid;
        let case = &self.cases[c.fiber];
        let h_l = self.l_max / g.length_points as f64;
        let h_d = case.d_max / g.diameter_points as f64;
        let free_beta = match g.offset_angle {
            OffsetAngleGrid::Free { points } => Some(180.0 / points as f64),
            OffsetAngleGrid::NotchMultiples => None,
        };
        let params = |c: &GridPoint| DesignParams {
            notches: c.notches,
            disks: c.disks,
            length_mm: c.length_mm,
            disk_diameter_mm: c.diameter_mm,
            offset_angle_deg: c.offset_angle_deg,
            wires: None,
        };
        let score = |c: &GridPoint| match goal {
            Goal::MaxForce | Goal::Pareto => c.force_n,
            Goal::MinMass { force_n } => {
                if c.force_n >= force_n {
                    -c.mass_g
                } else {
                    f64::NEG_INFINITY
                }
            }
        };
        let trial = |c: &GridPoint, var: usize, v: f64| -> Option<GridPoint> {
            let mut t = *c;
            match var {
                0 => t.length_mm = v,
                1 => t.diameter_mm = v,
                _ => t.offset_angle_deg = v,
            }
            let (force, mass) = self.evaluate(t.fiber, &params(&t))?;
            t.force_n = force;
            t.mass_g = mass;
            t.refined = true;
            Some(t)
        };
        let mut best = c;
        for _ in 0..3 {
            for var in 0..3 {
                let (v0, h, lo_bound, hi_bound) = match var {
                    0 => (best.length_mm, h_l, self.l_min, self.l_max),
                    1 => (
                        best.diameter_mm,
                        h_d,
                        case.diameter_mm.max(self.d_min),
                        case.d_max,
                    ),
                    _ => match free_beta {
                        Some(h) => (best.offset_angle_deg, h, 0.0, 180.0),
                        None => continue,
                    },
                };
                let lo = (v0 - h).max(lo_bound + 1e-9 * h);
                let hi = (v0 + h).min(hi_bound);
                if hi <= lo {
                    continue;
                }
                let f = |v: f64| trial(&best, var, v).map_or(f64::NEG_INFINITY, |t| score(&t));
                let (v, _) = golden_max(f, lo, hi, 1e-9 * h);
                if let Some(t) = trial(&best, var, v)
                    && score(&t) > score(&best)
                {
                    best = t;
                }
            }
        }
        best
    }

    fn design(&self, goal: Goal, c: &GridPoint) -> OptimizedDesign {
        let params = DesignParams {
            notches: c.notches,
            disks: c.disks,
            length_mm: c.length_mm,
            disk_diameter_mm: c.diameter_mm,
            offset_angle_deg: c.offset_angle_deg,
            wires: None,
        };
        let case = &self.cases[c.fiber];
        let m = self.model_of(c.fiber, &params);
        let x = self.problem.stroke_mm;
        let p = m.point(x, &self.phase_for(case, c.notches));
        let mass = m.mass();
        let env = self.problem.envelope;
        let overall = m.overall_length_mm(x);
        OptimizedDesign {
            fiber_diameter_mm: case.diameter_mm,
            params,
            force_n: p.force_n,
            fiber_strain: p.fiber_strain,
            stress_mpa: p.stress_mpa,
            rm: p.rm,
            gain: m.geometry.gain(0.0),
            mass_g: mass.total_g,
            fiber_mass_g: mass.fibers_g,
            disk_mass_g: mass.disks_g,
            overall_length_mm: overall,
            outer_diameter_mm: c.diameter_mm + case.diameter_mm,
            strain_margin: 1.0 - p.fiber_strain / self.max_strain,
            stress_margin: self
                .problem
                .limits
                .max_stress_mpa
                .map(|s| 1.0 - p.stress_mpa / s),
            force_margin: match goal {
                Goal::MinMass { force_n } => Some(p.force_n / force_n - 1.0),
                _ => None,
            },
            length_margin_mm: env.length_mm - overall,
            diameter_margin_mm: env.diameter_mm - (c.diameter_mm + case.diameter_mm),
            grid_index: c.index,
            refined: c.refined,
        }
    }
}

/// `v <= limit`, false for NaN (a failed evaluation is never feasible).
#[inline]
fn at_most(v: f64, limit: f64) -> bool {
    v <= limit
}

/// Disk mass at diameter `d`: the base's disk scaled with the disk area.
fn disk_mass_g(base: &ActuatorSpec, d: f64) -> f64 {
    base.disk_mass_g * (d / base.disk_diameter_mm).powi(2)
}

/// Strongest first; then lighter; then the grid order.
fn force_order(a: &GridPoint, b: &GridPoint) -> std::cmp::Ordering {
    b.force_n
        .total_cmp(&a.force_n)
        .then(a.mass_g.total_cmp(&b.mass_g))
        .then(a.index.cmp(&b.index))
}

/// Lightest first; then stronger; then the grid order.
fn mass_order(a: &GridPoint, b: &GridPoint) -> std::cmp::Ordering {
    a.mass_g
        .total_cmp(&b.mass_g)
        .then(b.force_n.total_cmp(&a.force_n))
        .then(a.index.cmp(&b.index))
}

fn goal_order(goal: Goal, a: &GridPoint, b: &GridPoint) -> std::cmp::Ordering {
    match goal {
        Goal::MinMass { .. } => mass_order(a, b),
        Goal::MaxForce | Goal::Pareto => force_order(a, b),
    }
}

/// Keeps the non-dominated points of `v`, sorted by increasing mass: a
/// point survives if it is stronger than every point before it in the
/// order (mass up, force down, grid index up). The order is total, so the
/// front of a union does not depend on how the union was split.
fn compact_front(v: &mut Vec<GridPoint>) {
    v.sort_unstable_by(mass_order);
    let mut best = f64::NEG_INFINITY;
    v.retain(|c| {
        if c.force_n > best {
            best = c.force_n;
            true
        } else {
            false
        }
    });
}

/// Partial results of a search: merged in any order to the same answer.
struct Collector {
    goal: Goal,
    top_n: usize,
    top: Vec<GridPoint>,
    strongest: Option<GridPoint>,
    front: Vec<GridPoint>,
    front_cap: usize,
    evaluated: u64,
    feasible: u64,
}

impl Collector {
    fn new(goal: Goal, top_n: usize) -> Self {
        let front_cap = if goal == Goal::Pareto { 4096 } else { 0 };
        Collector {
            goal,
            top_n,
            top: Vec::with_capacity(top_n + 1),
            strongest: None,
            front: Vec::with_capacity(front_cap),
            front_cap,
            evaluated: 0,
            feasible: 0,
        }
    }

    #[inline]
    fn offer(&mut self, c: GridPoint) {
        self.feasible += 1;
        if self
            .strongest
            .is_none_or(|s| force_order(&c, &s) == std::cmp::Ordering::Less)
        {
            self.strongest = Some(c);
        }
        match self.goal {
            Goal::MaxForce => self.offer_top(c, force_order),
            Goal::MinMass { force_n } => {
                if c.force_n >= force_n {
                    self.offer_top(c, mass_order)
                }
            }
            Goal::Pareto => {
                self.front.push(c);
                if self.front.len() >= self.front_cap {
                    compact_front(&mut self.front);
                    if self.front.len() * 2 > self.front_cap {
                        self.front_cap *= 2;
                    }
                }
            }
        }
    }

    #[inline]
    fn offer_top(&mut self, c: GridPoint, order: fn(&GridPoint, &GridPoint) -> std::cmp::Ordering) {
        use std::cmp::Ordering::Less;
        if self.top.len() == self.top_n && order(&c, &self.top[self.top_n - 1]) != Less {
            return;
        }
        let at = self.top.partition_point(|t| order(t, &c) == Less);
        self.top.insert(at, c);
        self.top.truncate(self.top_n);
    }

    fn merge(mut self, other: Collector) -> Collector {
        self.evaluated += other.evaluated;
        self.feasible += other.feasible;
        self.strongest = match (self.strongest, other.strongest) {
            (Some(a), Some(b)) => Some(if force_order(&a, &b).is_le() { a } else { b }),
            (a, b) => a.or(b),
        };
        let order = match self.goal {
            Goal::MinMass { .. } => mass_order,
            _ => force_order,
        };
        self.top.extend(other.top);
        self.top.sort_by(order);
        self.top.truncate(self.top_n);
        self.front.extend(other.front);
        if !self.front.is_empty() {
            compact_front(&mut self.front);
        }
        self.front_cap = self
            .front_cap
            .max(other.front_cap)
            .max(self.front.len() * 2);
        self
    }

    fn finish(mut self) -> Collector {
        compact_front(&mut self.front);
        self
    }
}
