//! Design of a woven tension actuator for a force and a stroke (thesis
//! Section 4.3, Eq. 4.10, and Appendix B's `actuator_GP`: `Notch_force_stroke`,
//! `Stack_force_stroke`, `actuator_length`, `actuator_Diameter`).
//!
//! Given the force `F` the actuator must pull at stroke `x` in a thermal
//! state ([`Drive`]), and all design variables but one, find the free one:
//!
//! * `Nn` and `Ns` are integers: every integer in the range is evaluated and
//!   the feasible ones (force at least `F`, constraints met) are reported
//!   with their force margins. For `Nn` the force is linear in `Nn` when
//!   the drive does not depend on it, so Eq. 4.10 gives the real-valued
//!   `Nn` directly (reported as [`DesignSolution::eq_4_10_notches`]).
//! * `La`, `D` (and `beta`) are real: `F(v) - F_req` is scanned on a fixed
//!   grid and every sign change, and every interior extremum that crosses
//!   zero between grid points, is refined by Brent's method
//!   ([`crate::root::all_roots`]), so both lengths of Fig. 4.4 are found.
//!   For `La` at a fixed Martensite fraction the same grid is searched by
//!   branch and bound (below).
//!
//! # The length scan
//!
//! At a fixed fraction the force at stroke `x` is
//! `F(La) = factor(La) * sigma(eps(La)) * s - springs(La)`, and on any range
//! `[a, b]` of lengths it is bounded from the ends alone:
//!
//! * the factor `2 Nn d/l` (exact: `d = (La + x)/(Ns-1)`; linear: `d0`)
//!   grows with `La`, the chord being fixed;
//! * the springs' push `max(0, rate (free - gap))` falls as the gaps open;
//! * the stress never falls as the strain grows (checked: a non-negative
//!   modulus on every branch of the thesis law, or the transformation law,
//!   whose strain grows with stress);
//! * the strain is unimodal in `La`: with `u = La/(Ns-1)`, `s = x/(Ns-1)`
//!   and `h(u) = u/(u^2 + L^2)`, `d ln(1 + eps)/du = h(u + s) - h(u)`, which
//!   is positive exactly for `u^2 + s u < L^2`; its largest strain is at
//!   `u* = (sqrt(s^2 + 4 L^2) - s)/2` (exact) or `u* = L` (Eq. 4.8).
//!
//! So `F <= factor(b) sigma_max s - springs(b)` and
//! `F >= factor(a) sigma_min s - springs(a)`, `sigma_max` the larger end
//! stress (or the stress at `u*` when it lies inside), `sigma_min` the
//! smaller. [`smact_root::all_roots_bounded`] splits the grid's index
//! ranges until each is root-free and unable to hold the largest grid
//! force, or is one grid cell: below `u*` the bounds are the end values
//! and the search is a bisection. A cell with a sign change is solved by
//! Brent on the same bracket as the full scan, so the roots are the same
//! bits; the peak is refined by Brent's parabolic search, not golden
//! section, and moves within its `sqrt(EPSILON)` relative noise (about
//! 4e-8 of `La` on the prototype; its force by ~1e-15 relative). About 45
//! forces instead of 220 (docs/PERFORMANCE.md). Other drives (a
//! temperature, a current: stress-induced Martensite) keep the full scan.
//!
//! When nothing in the range reaches `F`, the solver fails with
//! [`ActuatorError::NoSolution`], which carries the best force reachable and
//! where. Constraints (maximum fiber strain, maximum stress, envelope
//! diameter and length) are checked on every candidate.
//!
//! Sweeps give the relation between two design variables (Fig. 4.3-4.5):
//! the force (and strain, stress, gain) at the stroke as one variable
//! changes ([`DesignProblem::sweep`]), or, holding the force, the value of a
//! second variable that meets it ([`DesignProblem::sweep_solve`]).

use serde::{Deserialize, Serialize};

use crate::drive::Drive;
use crate::error::ActuatorError;
use crate::geometry::{Geometry, StrainModel};
use crate::model::{ActuatorModel, ForceParts};
use crate::root::{Spacing, all_roots};
use crate::spec::ActuatorSpec;
use smact_fiber::StrainLaw;
use smact_root::all_roots_bounded;

/// A design variable of the woven actuator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DesignVariable {
    /// Notches per disk Nn (integer).
    Notches,
    /// Number of disks Ns (integer).
    Disks,
    /// Contracted length La, mm.
    Length,
    /// Disk (notch-circle) diameter D, mm.
    Diameter,
    /// Offset angle beta, degrees.
    OffsetAngle,
}

impl DesignVariable {
    /// Every variable, in a fixed order.
    pub const ALL: [DesignVariable; 5] = [
        DesignVariable::Notches,
        DesignVariable::Disks,
        DesignVariable::Length,
        DesignVariable::Diameter,
        DesignVariable::OffsetAngle,
    ];

    /// The variable's key, with its unit (as in an actuator file).
    pub fn key(&self) -> &'static str {
        match self {
            DesignVariable::Notches => "notches",
            DesignVariable::Disks => "disks",
            DesignVariable::Length => "length_mm",
            DesignVariable::Diameter => "disk_diameter_mm",
            DesignVariable::OffsetAngle => "offset_angle_deg",
        }
    }

    /// The variable named by its key (or a short name: `nn`, `ns`, `la`, `d`, `beta`).
    pub fn parse(name: &str) -> Result<Self, ActuatorError> {
        Ok(match name.to_ascii_lowercase().as_str() {
            "notches" | "nn" => DesignVariable::Notches,
            "disks" | "ns" => DesignVariable::Disks,
            "length_mm" | "length" | "la" => DesignVariable::Length,
            "disk_diameter_mm" | "diameter" | "d" => DesignVariable::Diameter,
            "offset_angle_deg" | "beta" | "offset_angle" => DesignVariable::OffsetAngle,
            _ => {
                return Err(ActuatorError::Unreachable {
                    what: format!("design variable '{name}'"),
                    detail: "known: notches (nn), disks (ns), length_mm (la), disk_diameter_mm (d), offset_angle_deg (beta)"
                        .into(),
                });
            }
        })
    }

    /// Whether the variable takes integer values.
    pub fn is_integer(&self) -> bool {
        matches!(self, DesignVariable::Notches | DesignVariable::Disks)
    }
}

/// The five geometric design variables of one design.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DesignParams {
    /// Notches per disk Nn.
    pub notches: u32,
    /// Disks Ns.
    pub disks: u32,
    /// Contracted length La, mm.
    pub length_mm: f64,
    /// Disk diameter D, mm.
    pub disk_diameter_mm: f64,
    /// Offset angle beta, degrees.
    pub offset_angle_deg: f64,
    /// A straight actuator's wire count (`ActuatorSpec::wires`), fixed: no
    /// design variable (the notches do not count such wires).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wires: Option<u32>,
}

impl DesignParams {
    /// The design variables of a spec.
    pub fn of(spec: &ActuatorSpec) -> Self {
        DesignParams {
            notches: spec.notches,
            disks: spec.disks,
            length_mm: spec.length_mm,
            disk_diameter_mm: spec.disk_diameter_mm,
            offset_angle_deg: spec.offset_angle_deg,
            wires: spec.wires,
        }
    }

    /// The value of one variable.
    pub fn get(&self, var: DesignVariable) -> f64 {
        match var {
            DesignVariable::Notches => self.notches as f64,
            DesignVariable::Disks => self.disks as f64,
            DesignVariable::Length => self.length_mm,
            DesignVariable::Diameter => self.disk_diameter_mm,
            DesignVariable::OffsetAngle => self.offset_angle_deg,
        }
    }

    /// The same design with one variable changed (integers rounded); not validated.
    #[inline]
    pub fn with(mut self, var: DesignVariable, v: f64) -> Self {
        match var {
            DesignVariable::Notches => self.notches = v.round().max(0.0) as u32,
            DesignVariable::Disks => self.disks = v.round().max(0.0) as u32,
            DesignVariable::Length => self.length_mm = v,
            DesignVariable::Diameter => self.disk_diameter_mm = v,
            DesignVariable::OffsetAngle => self.offset_angle_deg = v,
        }
        self
    }

    /// Checks one variable's value, naming it: the actuator's own range of
    /// the field ([`crate::SPEC_RANGES`]; the offset angle's [0, 360)),
    /// the rule `ActuatorSpec::validate` applies, so a design the solvers
    /// accept is an actuator smact models.
    ///
    /// ```
    /// use smact_actuator::design::{DesignParams, DesignVariable};
    /// assert!(DesignParams::check(DesignVariable::Length, 14.0).is_ok());
    /// let e = DesignParams::check(DesignVariable::Length, 1e-3).unwrap_err();
    /// assert!(e.to_string().contains("length_mm = 0.001"), "{e}");
    /// assert!(DesignParams::check(DesignVariable::Disks, 1.0).is_err());
    /// assert!(DesignParams::check(DesignVariable::OffsetAngle, 360.0).is_err());
    /// ```
    pub fn check(var: DesignVariable, v: f64) -> Result<(), ActuatorError> {
        match var {
            DesignVariable::OffsetAngle => crate::spec::check_offset_angle(v),
            _ => crate::spec::check_spec_range(var.key(), v),
        }
        .map(|_| ())
    }

    /// The geometry of these variables (Eq. 4.1-4.4).
    #[inline]
    pub fn geometry(&self) -> Geometry {
        Geometry::from_parts(
            self.notches,
            self.disks,
            self.length_mm,
            self.disk_diameter_mm,
            self.offset_angle_deg,
        )
        .with_fibers(crate::spec::fiber_count(self.notches, self.wires))
    }
}

/// What the actuator must do: pull `force_n` at `stroke_mm` in `drive`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Requirement {
    /// Net pulling force required, N.
    pub force_n: f64,
    /// Stroke at which it is required, mm.
    pub stroke_mm: f64,
    /// Thermal state in which it is required.
    pub drive: Drive,
}

/// Limits a real design obeys. `None` means unconstrained.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct Constraints {
    /// Largest fiber strain at the stroke (default: the spec's `max_fiber_strain`).
    pub max_fiber_strain: Option<f64>,
    /// Largest fiber stress at the stroke, MPa.
    pub max_stress_mpa: Option<f64>,
    /// Envelope diameter, mm: the disk diameter plus one fiber diameter must fit.
    pub envelope_diameter_mm: Option<f64>,
    /// Envelope length, mm: `La + stroke + disk thickness` must fit.
    pub envelope_length_mm: Option<f64>,
}

/// One evaluated design.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Candidate {
    /// Value of the free variable.
    pub value: f64,
    /// All design variables of this candidate.
    pub params: DesignParams,
    /// Net force at the stroke, N.
    pub force_n: f64,
    /// Force margin `force/required - 1` (0 at a root).
    pub margin: f64,
    /// Fiber strain at the stroke.
    pub fiber_strain: f64,
    /// Fiber stress at the stroke, MPa.
    pub stress_mpa: f64,
    /// Martensite fraction at the stroke.
    pub rm: f64,
    /// Fiber temperature of the drive at this design, degC (a supply
    /// current's steady temperature depends on how many fibers share it);
    /// `None` for a fixed Martensite fraction.
    pub temperature_c: Option<f64>,
    /// Displacement gain `1/sin(alpha)` of the contracted actuator.
    pub gain: f64,
    /// Overall length at the stroke, mm.
    pub overall_length_mm: f64,
    /// Fiber strain within the limit.
    pub strain_ok: bool,
    /// Stress within the limit.
    pub stress_ok: bool,
    /// Fits the envelope.
    pub envelope_ok: bool,
}

impl Candidate {
    /// Every constraint met.
    pub fn feasible(&self) -> bool {
        self.strain_ok && self.stress_ok && self.envelope_ok
    }
}

/// The answer of a design solve.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DesignSolution {
    /// The free variable.
    pub variable: DesignVariable,
    /// Range searched.
    pub range: (f64, f64),
    /// Roots (real variables, in increasing order) or integers reaching the
    /// force (integer variables), each with its constraint flags.
    pub candidates: Vec<Candidate>,
    /// The design of largest force in the range.
    pub best: Candidate,
    /// Real-valued Nn of Eq. 4.10 (notch solves whose drive does not depend on Nn).
    pub eq_4_10_notches: Option<f64>,
}

impl DesignSolution {
    /// The candidates that meet every constraint.
    pub fn feasible(&self) -> impl Iterator<Item = &Candidate> {
        self.candidates.iter().filter(|c| c.feasible())
    }
}

/// A design problem: a base design, a requirement and constraints.
///
/// ```
/// use smact_actuator::design::{Constraints, DesignProblem, DesignVariable, Requirement};
/// use smact_actuator::{ActuatorSpec, Drive, StrainModel};
/// let spec = ActuatorSpec::preset("thesis-prototype")?;
/// let req = Requirement { force_n: 40.0, stroke_mm: 2.5, drive: Drive::AUSTENITE };
/// let p = DesignProblem::new(&spec, StrainModel::Exact, req, Constraints::default())?;
/// let s = p.solve(DesignVariable::Length, None)?;
/// // Force against length rises to a peak (about 57 N near 135 mm) then
/// // falls (Fig. 4.4): two lengths give 40 N.
/// assert_eq!(s.candidates.len(), 2);
/// # Ok::<(), smact_actuator::ActuatorError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct DesignProblem {
    /// The base actuator (fiber, wiring, springs, masses).
    pub model: ActuatorModel,
    /// The base design variables.
    pub params: DesignParams,
    /// What the design must do.
    pub requirement: Requirement,
    /// Limits.
    pub constraints: Constraints,
}

/// Bounds of the net force over a range of contracted lengths
/// `[a, b]` (module doc, "The length scan").
#[derive(Clone, Copy, Debug)]
struct LengthBound {
    /// The length of largest fiber strain, mm.
    peak_length: f64,
    /// The fiber stress there, MPa.
    peak_stress: f64,
    /// Rounding allowance of the force, N.
    slack: f64,
}

impl LengthBound {
    /// `(lower, upper)` of `force - f_req` on `[a, b]`: the factor grows
    /// with the length, the springs' push falls, and the stress follows the
    /// strain, which rises up to `peak_length` and falls after it.
    #[inline]
    fn bounds(
        &self,
        a: f64,
        pa: &ForceParts,
        b: f64,
        pb: &ForceParts,
        area: f64,
        f_req: f64,
    ) -> (f64, f64) {
        let mut s_max = pa.stress_mpa.max(pb.stress_mpa);
        if a < self.peak_length && self.peak_length < b {
            s_max = s_max.max(self.peak_stress);
        }
        let s_min = pa.stress_mpa.min(pb.stress_mpa);
        (
            pa.factor * s_min * area - pa.spring_force_n - f_req,
            pb.factor * s_max * area - pb.spring_force_n - f_req,
        )
    }
}

const GRID_POINTS: usize = 160;
const ANGLE_GRID_POINTS: usize = 181;
const INTEGER_SCAN_MAX: f64 = 400.0;

impl DesignProblem {
    /// Validates the base design, the requirement and the constraints.
    pub fn new(
        spec: &ActuatorSpec,
        strain_model: StrainModel,
        requirement: Requirement,
        constraints: Constraints,
    ) -> Result<Self, ActuatorError> {
        let model = ActuatorModel::new(spec)?.with_strain_model(strain_model);
        if !(requirement.force_n.is_finite() && requirement.force_n > 0.0) {
            return Err(ActuatorError::invalid(
                "force_n",
                requirement.force_n,
                "must be a positive pulling force",
            ));
        }
        if !(requirement.stroke_mm.is_finite() && requirement.stroke_mm > 0.0) {
            return Err(ActuatorError::invalid(
                "stroke_mm",
                requirement.stroke_mm,
                "must be a positive stroke",
            ));
        }
        model.phase(&requirement.drive)?;
        let pos = |f: &str, v: Option<f64>| match v {
            Some(v) if !(v.is_finite() && v > 0.0) => {
                Err(ActuatorError::invalid(f, v, "must be a positive number"))
            }
            _ => Ok(()),
        };
        pos("max_fiber_strain", constraints.max_fiber_strain)?;
        pos("max_stress_mpa", constraints.max_stress_mpa)?;
        pos("envelope_diameter_mm", constraints.envelope_diameter_mm)?;
        pos("envelope_length_mm", constraints.envelope_length_mm)?;
        Ok(DesignProblem {
            model,
            params: DesignParams::of(spec),
            requirement,
            constraints,
        })
    }

    /// Evaluates the base design with one variable set to `v` (no checks on `v`).
    #[inline]
    pub fn evaluate(&self, var: DesignVariable, v: f64) -> Candidate {
        self.evaluate_params(self.params.with(var, v), var)
    }

    /// Evaluates the design `params`; the candidate's `value` is `var`'s.
    fn evaluate_params(&self, params: DesignParams, var: DesignVariable) -> Candidate {
        self.evaluate_at(params, params.geometry(), var)
    }

    /// [`DesignProblem::evaluate_params`] with the geometry of `params`
    /// given (the same values, computed by the caller without trigonometry
    /// where it can), the model not copied.
    fn evaluate_at(&self, params: DesignParams, g: Geometry, var: DesignVariable) -> Candidate {
        let x = self.requirement.stroke_mm;
        // The drive was validated in `new`; resolving it at the trial
        // geometry redoes the current split of a supply current.
        let phase = self
            .model
            .phase_at_geometry(&g, &self.requirement.drive)
            .unwrap_or(crate::Phase::Fraction(1.0));
        let p = self.model.point_at_geometry(&g, x, &phase);
        let c = &self.constraints;
        let max_strain = c.max_fiber_strain.unwrap_or(self.model.max_fiber_strain);
        let overall = self.model.overall_length_at_geometry(&g, x);
        let fiber_d = self.model.alloy.diameter_mm;
        Candidate {
            value: params.get(var),
            params,
            force_n: p.force_n,
            margin: p.force_n / self.requirement.force_n - 1.0,
            fiber_strain: p.fiber_strain,
            stress_mpa: p.stress_mpa,
            rm: p.rm,
            temperature_c: match phase {
                crate::Phase::Heated { temperature_c, .. } => Some(temperature_c),
                crate::Phase::Fraction(_) => None,
            },
            gain: g.gain(0.0),
            overall_length_mm: overall,
            strain_ok: p.fiber_strain <= max_strain,
            stress_ok: c.max_stress_mpa.is_none_or(|s| p.stress_mpa <= s),
            envelope_ok: c
                .envelope_diameter_mm
                .is_none_or(|e| params.disk_diameter_mm + fiber_d <= e * (1.0 + 1e-12))
                && c.envelope_length_mm
                    .is_none_or(|e| overall <= e * (1.0 + 1e-12)),
        }
    }

    /// Net force at the required stroke with one variable set to `v`: the
    /// lean function the root finder scans (no constraint checks).
    #[inline]
    pub fn force_n(&self, var: DesignVariable, v: f64) -> f64 {
        let g = self.params.with(var, v).geometry();
        match self.model.phase_at_geometry(&g, &self.requirement.drive) {
            Ok(phase) => self
                .model
                .force_at_geometry(&g, self.requirement.stroke_mm, &phase),
            Err(_) => f64::NAN,
        }
    }

    /// The range searched for `var` when none is given: integers from their
    /// minimum to 400; `La` and `D` over a factor of 100 either side of the
    /// base value, cut at the envelope and at the actuator's range of the
    /// field ([`crate::SPEC_RANGES`]: the prototype's 16 mm disk would
    /// reach 1600 mm, beyond the 1000 mm smact models); `beta` over (0, 360).
    pub fn default_range(&self, var: DesignVariable) -> (f64, f64) {
        let (lo, hi) = self.scaled_range(var);
        match var {
            DesignVariable::Length | DesignVariable::Diameter => {
                let r = smact_fiber::range::lookup(crate::SPEC_RANGES, var.key());
                (lo.max(r.lo), hi.min(r.hi))
            }
            _ => (lo, hi),
        }
    }

    /// [`DesignProblem::default_range`] before the cut at the field's range.
    fn scaled_range(&self, var: DesignVariable) -> (f64, f64) {
        let c = &self.constraints;
        let base = self.params.get(var);
        match var {
            DesignVariable::Notches => (1.0, INTEGER_SCAN_MAX),
            DesignVariable::Disks => (2.0, INTEGER_SCAN_MAX),
            DesignVariable::Length => {
                let hi = c
                    .envelope_length_mm
                    .map(|e| e - self.requirement.stroke_mm - self.model.disk_thickness_mm)
                    .unwrap_or(f64::INFINITY)
                    .min(base * 100.0);
                (base / 100.0, hi)
            }
            DesignVariable::Diameter => {
                let fd = self.model.alloy.diameter_mm;
                let hi = c
                    .envelope_diameter_mm
                    .map(|e| e - fd)
                    .unwrap_or(f64::INFINITY)
                    .min(base * 100.0);
                ((base / 100.0).max(2.0 * fd), hi)
            }
            DesignVariable::OffsetAngle => (0.1, 359.9),
        }
    }

    /// Refuses a variable a straight actuator with `wires` does not have:
    /// its wires fix the fiber count (not the notches) and the straight
    /// layout (`wires` is refused at any other offset angle), so the disk
    /// diameter and the number of disks move nothing either; its length is
    /// its one design variable.
    fn check_variable(&self, var: DesignVariable) -> Result<(), ActuatorError> {
        match (var, self.params.wires) {
            (DesignVariable::Length, _) | (_, None) => Ok(()),
            (_, Some(n)) => Err(ActuatorError::invalid(
                var.key(),
                self.params.get(var),
                format!(
                    "is no design variable of a straight actuator with wires = {n} (its length \
                     is; the wires fix its fibers and its straight layout: change wires in the \
                     actuator)"
                ),
            )),
        }
    }

    /// Checks a value a sweep or a map evaluates: [`DesignParams::check`]
    /// (the actuator's own range of the variable: a swept length of
    /// 1.7e306 mm was evaluated), and a disk wider than the fiber (a
    /// narrower one gave a 3029 N row), as `ActuatorSpec::validate` asks of
    /// every actuator.
    pub fn check_value(&self, var: DesignVariable, v: f64) -> Result<(), ActuatorError> {
        self.check_variable(var)?;
        DesignParams::check(var, v)?;
        let fd = self.model.alloy.diameter_mm;
        if var == DesignVariable::Diameter && v <= fd {
            return Err(ActuatorError::invalid(
                var.key(),
                v,
                format!("must be larger than the fiber diameter ({fd} mm)"),
            ));
        }
        Ok(())
    }

    fn check_range(
        &self,
        var: DesignVariable,
        range: (f64, f64),
    ) -> Result<(f64, f64), ActuatorError> {
        let (lo, hi) = range;
        self.check_variable(var)?;
        DesignParams::check(var, lo)?;
        DesignParams::check(var, hi)?;
        if lo >= hi {
            return Err(ActuatorError::invalid(
                "range",
                lo,
                format!(
                    "the lower end must be below the upper end ({hi}) for {}",
                    var.key()
                ),
            ));
        }
        Ok(range)
    }

    /// Finds the free variable `var` that meets the requirement, in `range`
    /// (or [`DesignProblem::default_range`]).
    pub fn solve(
        &self,
        var: DesignVariable,
        range: Option<(f64, f64)>,
    ) -> Result<DesignSolution, ActuatorError> {
        let range = match range {
            Some(r) => r,
            None => {
                let r = self.default_range(var);
                if r.0 >= r.1 {
                    return Err(ActuatorError::Unreachable {
                        what: format!("design of {}", var.key()),
                        detail: format!(
                            "the envelope leaves no room: the range would be [{}, {}]",
                            r.0, r.1
                        ),
                    });
                }
                r
            }
        };
        let (lo, hi) = self.check_range(var, range)?;
        let f_req = self.requirement.force_n;
        let (candidates, best) = if var.is_integer() {
            let (lo_i, hi_i) = (lo.ceil() as u32, hi.floor() as u32);
            let mut best: Option<Candidate> = None;
            let mut found = Vec::new();
            for n in lo_i..=hi_i {
                let c = self.evaluate(var, n as f64);
                if best.is_none_or(|b| c.force_n > b.force_n) {
                    best = Some(c);
                }
                // A relative tolerance of 1e-12 keeps an exact design (margin 0
                // up to rounding) among the solutions.
                if c.force_n >= f_req * (1.0 - 1e-12) {
                    found.push(c);
                }
            }
            let best =
                best.ok_or_else(|| ActuatorError::invalid("range", lo, "contains no integer"))?;
            (found, best)
        } else {
            let (n, spacing) = match var {
                DesignVariable::OffsetAngle => (ANGLE_GRID_POINTS, Spacing::Linear),
                _ => (GRID_POINTS, Spacing::Log),
            };
            let mut roots = Vec::with_capacity(4);
            // The force of `evaluate` (the same model, phase and arithmetic,
            // so the same bits) without the constraint bookkeeping, and with
            // what does not depend on `v` computed once: the drive resolves
            // against the geometry only through Nn (the current split), an
            // integer variable, so its phase is the base design's; a trial
            // length keeps the base chord (`Geometry::with_length`, no
            // trigonometry); the model is not copied per trial
            // (`ActuatorModel::force_at_geometry`).
            let x = self.requirement.stroke_mm;
            let base = self.params.geometry();
            let phase = self
                .model
                .phase_at_geometry(&base, &self.requirement.drive)
                .unwrap_or(crate::Phase::Fraction(1.0));
            let force = |v: f64| {
                let g = match var {
                    DesignVariable::Length => base.with_length(v),
                    _ => self.params.with(var, v).geometry(),
                };
                self.model.force_at_geometry(&g, x, &phase)
            };
            // The length bound (a stress solve) only where it is used.
            let bound = match var {
                DesignVariable::Length => self.length_bound(&base, &phase),
                _ => None,
            };
            let peak = match bound {
                Some(b) => {
                    let eval = |v: f64| {
                        let p = self
                            .model
                            .force_parts_at_geometry(&base.with_length(v), x, &phase);
                        (p.net_n(self.model.fiber.area_mm2) - f_req, p)
                    };
                    let bound = |a: f64, pa: &ForceParts, b_: f64, pb: &ForceParts| {
                        b.bounds(a, pa, b_, pb, self.model.fiber.area_mm2, f_req)
                    };
                    all_roots_bounded(eval, bound, lo, hi, n, spacing, 1e-12, b.slack, &mut roots)
                }
                _ => all_roots(|v| force(v) - f_req, lo, hi, n, spacing, 1e-12, &mut roots),
            };
            let candidate = |v: f64| match var {
                DesignVariable::Length => {
                    self.evaluate_at(self.params.with(var, v), base.with_length(v), var)
                }
                _ => self.evaluate(var, v),
            };
            let found: Vec<Candidate> = roots.iter().map(|&v| candidate(v)).collect();
            (found, candidate(peak.x))
        };
        if candidates.is_empty() {
            return Err(ActuatorError::NoSolution {
                variable: var.key().into(),
                force_n: f_req,
                stroke_mm: self.requirement.stroke_mm,
                range_lo: lo,
                range_hi: hi,
                best_force_n: best.force_n,
                best_value: best.value,
            });
        }
        let eq_4_10_notches = (var == DesignVariable::Notches
            && !matches!(self.requirement.drive, Drive::SupplyCurrent(_)))
        .then(|| {
            // Eq. 4.10: Nn = (F + springs) / (2 sin(alpha) sigma s), from the
            // fiber pull of one notch (two fibers) at the stroke.
            let g1 = self.params.with(var, 1.0).geometry();
            let phase = self
                .model
                .phase_at_geometry(&g1, &self.requirement.drive)
                .unwrap_or(crate::Phase::Fraction(1.0));
            let p = self
                .model
                .point_at_geometry(&g1, self.requirement.stroke_mm, &phase);
            (f_req + p.spring_force_n) / p.fiber_force_n
        });
        Ok(DesignSolution {
            variable: var,
            range: (lo, hi),
            candidates,
            best,
            eq_4_10_notches,
        })
    }

    /// The bound of the force over a range of lengths, when it is proven
    /// (module doc, "The length scan"): a fixed Martensite fraction and a
    /// stress law whose stress does not fall as the strain grows.
    fn length_bound(&self, base: &Geometry, phase: &crate::Phase) -> Option<LengthBound> {
        let crate::Phase::Fraction(rm) = *phase else {
            return None;
        };
        let mech = &self.model.fiber.mech;
        let monotone = (0.0..=1.0).contains(&rm)
            && match mech.law {
                StrainLaw::ThesisMixture => {
                    mech.ep >= 0.0
                        && mech.em >= 0.0
                        && mech.et >= 0.0
                        && mech.ed >= 0.0
                        && mech.eps_y <= mech.eps_d
                }
                StrainLaw::Transformation => {
                    mech.ep > 0.0 && mech.em > 0.0 && mech.h_sat >= 0.0 && mech.sigma_t > 0.0
                }
            };
        let springs = self.model.springs;
        if !(monotone && springs.rate_n_per_mm >= 0.0 && springs.free_gap_mm.is_finite()) {
            return None;
        }
        let (c, gaps, x) = (base.chord_mm, base.gaps(), self.requirement.stroke_mm);
        // The length of largest strain: d0 solving d0^2 + (x/gaps) d0 = c^2
        // (exact strain), d0 = c (Eq. 4.8's linear strain).
        let d0 = match self.model.strain_model {
            StrainModel::Exact => {
                let s = x / gaps;
                0.5 * ((s * s + 4.0 * c * c).sqrt() - s)
            }
            StrainModel::Linear => c,
        };
        let peak_length = gaps * d0;
        let peak_stress = self
            .model
            .force_parts_at_geometry(&base.with_length(peak_length), x, phase)
            .stress_mpa;
        // Rounding: near a root the fibers pull about the requirement plus
        // the springs' push, at most rate * free gap.
        let max_spring = springs.rate_n_per_mm * springs.free_gap_mm.max(0.0);
        Some(LengthBound {
            peak_length,
            peak_stress,
            slack: 1e-12 * (2.0 * self.requirement.force_n + 2.0 * max_spring),
        })
    }

    /// The force (and strain, stress, gain) at the required stroke as `var`
    /// takes each of `values` (Fig. 4.4, 4.5 and their like).
    pub fn sweep(
        &self,
        var: DesignVariable,
        values: &[f64],
    ) -> Result<Vec<Candidate>, ActuatorError> {
        values
            .iter()
            .map(|&v| {
                self.check_value(var, v)?;
                Ok(self.evaluate(var, v))
            })
            .collect()
    }

    /// A design map: the force (and strain, stress, constraints) at the
    /// required stroke over the grid of `x.0` taking the values `x.1` and
    /// `y.0` taking `y.1` (the thesis's "sometimes three design variables",
    /// two at a time). Row-major: every `x` for the first `y`, then the next.
    /// Each candidate's `value` is its `x` value; both are in its `params`.
    ///
    /// ```
    /// use smact_actuator::design::{Constraints, DesignProblem, DesignVariable as V, Requirement};
    /// use smact_actuator::{ActuatorSpec, Drive, StrainModel};
    /// let spec = ActuatorSpec::preset("thesis-prototype")?;
    /// let req = Requirement { force_n: 2.0, stroke_mm: 2.5, drive: Drive::AUSTENITE };
    /// let p = DesignProblem::new(&spec, StrainModel::Exact, req, Constraints::default())?;
    /// let map = p.map((V::Notches, &[4.0, 6.0]), (V::Disks, &[6.0, 8.0, 10.0]))?;
    /// assert_eq!(map.len(), 6);
    /// // The base design (6 notches, 8 disks) is on the grid, and evaluates as it does alone.
    /// let base = p.evaluate(V::Notches, 6.0);
    /// assert_eq!(map[3].force_n, base.force_n);
    /// # Ok::<(), smact_actuator::ActuatorError>(())
    /// ```
    pub fn map(
        &self,
        x: (DesignVariable, &[f64]),
        y: (DesignVariable, &[f64]),
    ) -> Result<Vec<Candidate>, ActuatorError> {
        if x.0 == y.0 {
            return Err(ActuatorError::invalid(
                "map",
                0.0,
                format!(
                    "the two variables of a map must differ (both {})",
                    x.0.key()
                ),
            ));
        }
        for &v in x.1 {
            self.check_value(x.0, v)?;
        }
        for &v in y.1 {
            self.check_value(y.0, v)?;
        }
        let mut out = Vec::with_capacity(x.1.len() * y.1.len());
        for &b in y.1 {
            let row = self.params.with(y.0, b);
            for &a in x.1 {
                out.push(self.evaluate_params(row.with(x.0, a), x.0));
            }
        }
        Ok(out)
    }

    /// The strongest feasible design of a [`DesignProblem::map`] grid,
    /// refined: the grid's best feasible point, then coordinate-wise
    /// golden-section search of each real variable of the map within one
    /// grid step either side (three sweeps, to 1e-9 of the step), keeping
    /// only feasible improvements; integer variables stay on the grid, which
    /// holds every integer of its range. `None` when no grid point is
    /// feasible. The result is never weaker than the best grid point.
    ///
    /// ```
    /// use smact_actuator::design::{Constraints, DesignProblem, DesignVariable as V, Requirement};
    /// use smact_actuator::{ActuatorSpec, Drive, StrainModel};
    /// let spec = ActuatorSpec::preset("thesis-prototype")?;
    /// let req = Requirement { force_n: 1.0, stroke_mm: 2.5, drive: Drive::AUSTENITE };
    /// let p = DesignProblem::new(&spec, StrainModel::Exact, req, Constraints::default())?;
    /// let (xs, ys) = ([60.0, 100.0, 140.0, 180.0], [12.0, 16.0, 20.0]);
    /// let grid = p.map((V::Length, &xs), (V::Diameter, &ys))?;
    /// let best = p.map_best((V::Length, &xs), (V::Diameter, &ys), &grid).unwrap();
    /// let grid_best = grid.iter().filter(|c| c.feasible()).map(|c| c.force_n).fold(0.0, f64::max);
    /// assert!(best.feasible() && best.force_n >= grid_best);
    /// # Ok::<(), smact_actuator::ActuatorError>(())
    /// ```
    pub fn map_best(
        &self,
        x: (DesignVariable, &[f64]),
        y: (DesignVariable, &[f64]),
        grid: &[Candidate],
    ) -> Option<Candidate> {
        let mut best = *grid
            .iter()
            .filter(|c| c.feasible())
            .max_by(|a, b| a.force_n.total_cmp(&b.force_n))?;
        // The grid neighbours of a value: one step either side, clipped to the grid.
        let cell = |values: &[f64], v: f64| -> Option<(f64, f64)> {
            let i = values.iter().position(|&g| g == v)?;
            let lo = if i > 0 { values[i - 1] } else { v };
            let hi = values.get(i + 1).copied().unwrap_or(v);
            Some((lo.min(hi), lo.max(hi)))
        };
        for _ in 0..3 {
            for (var, values) in [x, y] {
                if var.is_integer() {
                    continue;
                }
                let Some((lo, hi)) = cell(values, best.params.get(var)) else {
                    continue;
                };
                if hi <= lo {
                    continue;
                }
                let base = best.params;
                let force = |v: f64| {
                    let c = self.evaluate_params(base.with(var, v), var);
                    if c.feasible() {
                        c.force_n
                    } else {
                        f64::NEG_INFINITY
                    }
                };
                let (v, f) = smact_root::golden_max(force, lo, hi, 1e-9 * (hi - lo));
                if f > best.force_n {
                    best = self.evaluate_params(base.with(var, v), var);
                }
            }
        }
        Some(best)
    }

    /// Holding the required force, the values of `free` that meet it as
    /// `var` takes each of `values`: the relation between two design
    /// variables. A value of `var` for which no `free` exists gives an empty list.
    pub fn sweep_solve(
        &self,
        var: DesignVariable,
        values: &[f64],
        free: DesignVariable,
        range: Option<(f64, f64)>,
    ) -> Result<Vec<(f64, Vec<Candidate>)>, ActuatorError> {
        if var == free {
            return Err(ActuatorError::invalid(
                "sweep",
                0.0,
                format!(
                    "the swept variable and the solved one must differ (both {})",
                    var.key()
                ),
            ));
        }
        let mut out = Vec::with_capacity(values.len());
        for &v in values {
            self.check_value(var, v)?;
            let mut p = self.clone();
            p.params = p.params.with(var, v);
            match p.solve(free, range) {
                Ok(s) => out.push((v, s.candidates)),
                Err(ActuatorError::NoSolution { .. }) => out.push((v, Vec::new())),
                Err(e) => return Err(e),
            }
        }
        Ok(out)
    }
}
