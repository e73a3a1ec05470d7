//! An actuator resolved for computation (the thesis's `actuator_base` and
//! `actuator_FS`, Appendix B): geometry + fiber model + wiring + preloading
//! springs, built once from an [`ActuatorSpec`], and the force-stroke
//! relations on it.
//!
//! * Force at a stroke, Eq. 4.8: `F = 2*Nn*sin(alpha)*sigma(eps, Rm)*s`, with
//!   `Rm` given, or from a temperature or a steady current with
//!   stress-induced Martensite (the thesis's `Rm_T_force`), minus the push of
//!   the preloading springs (which the thesis leaves out).
//! * Stroke at a force, Eq. 4.9 (closed form in the linearised model, Brent
//!   root of the monotone force-stroke curve otherwise).
//! * The thesis's `Strain_recover` ([`ActuatorModel::strain_recover`]) and
//!   `Plastic_stroke_force` ([`ActuatorModel::unloading_force_n`],
//!   [`ActuatorModel::spring_back`]).
//! * Derived figures: wire length, resistance, mass, heating times.
//!
//! All `2*Nn` fibers of a symmetric woven actuator see the same strain,
//! stress and current, so one fiber stands for all of them. Forces are
//! pulling magnitudes, positive (the thesis writes them negative).

use smact_fiber::{Branch, FiberModel, FiberState, Material};

use crate::drive::{Drive, Phase};
use crate::error::ActuatorError;
use crate::geometry::{Geometry, StrainModel};
use crate::root::brent;
use crate::spec::{ActuatorSpec, Wiring};

/// Alloy data the actuator needs beyond the fiber model (transformation
/// temperatures for heating times and ratings, density and resistance for
/// the derived figures). Units in the field names.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AlloyData {
    /// Fiber diameter, mm.
    pub diameter_mm: f64,
    /// Density, kg/m^3.
    pub density_kg_m3: f64,
    /// Resistance per metre of one fiber in Austenite, ohm/m.
    pub resistance_ohm_per_m: f64,
    /// Resistance per metre of one fiber in Martensite, ohm/m (equal to the
    /// Austenite value for a material with one resistance).
    pub resistance_martensite_ohm_per_m: f64,
    /// Austenite start at zero stress, degC.
    pub as_c: f64,
    /// Austenite finish at zero stress, degC.
    pub af_c: f64,
    /// Martensite start at zero stress, degC.
    pub ms_c: f64,
    /// Martensite finish at zero stress, degC.
    pub mf_c: f64,
    /// Stress coefficient cm, degC/MPa.
    pub cm_c_per_mpa: f64,
}

impl AlloyData {
    fn from_material(m: &Material) -> Self {
        AlloyData {
            diameter_mm: m.diameter_mm,
            density_kg_m3: m.density_kg_m3,
            resistance_ohm_per_m: m.resistance_austenite_ohm_per_m(),
            resistance_martensite_ohm_per_m: m.resistance_martensite_ohm_per_m(),
            as_c: m.as_c,
            af_c: m.af_c,
            ms_c: m.ms_c,
            mf_c: m.mf_c,
            cm_c_per_mpa: m.cm_c_per_mpa,
        }
    }
}

/// The preloading springs between the disks. The springs of the `Ns-1` gaps
/// are in series along the stack and the disks are in equilibrium, so every
/// gap carries the same axial force; each gap's springs push
/// `rate*(free_gap - gap)` while compressed and nothing once the gap
/// exceeds their free length.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Springs {
    /// Stiffness of one gap's springs, N/mm (0: no springs).
    pub rate_n_per_mm: f64,
    /// Free length of one gap's springs, mm.
    pub free_gap_mm: f64,
}

impl Springs {
    /// Push of the springs at disk gap `gap_mm`, N (positive: extends the actuator).
    #[inline]
    pub fn push_n(&self, gap_mm: f64) -> f64 {
        (self.rate_n_per_mm * (self.free_gap_mm - gap_mm)).max(0.0)
    }
}

/// Masses of an actuator, g.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassBreakdown {
    /// All fibers (contracted length, density of the alloy), g.
    pub fibers_g: f64,
    /// All disks, g.
    pub disks_g: f64,
    /// All preloading springs, g.
    pub springs_g: f64,
    /// Sum, g.
    pub total_g: f64,
}

/// Everything about the actuator at one stroke and thermal state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OperatingPoint {
    /// Stroke (extension from fully contracted), mm.
    pub stroke_mm: f64,
    /// Fiber strain from the memorised length.
    pub fiber_strain: f64,
    /// Fiber stress, MPa (0 when slack).
    pub stress_mpa: f64,
    /// Martensite fraction of the fibers.
    pub rm: f64,
    /// Geometric factor `2*Nn*sin(alpha)` used.
    pub factor: f64,
    /// Axial pull of the fibers, N.
    pub fiber_force_n: f64,
    /// Push of the preloading springs, N.
    pub spring_force_n: f64,
    /// Net pulling force, fibers minus springs, N.
    pub force_n: f64,
    /// Instantaneous displacement gain `1/sin(alpha)` at this stroke.
    pub gain: f64,
}

/// The parts of the net force at one stroke
/// ([`ActuatorModel::force_parts_at_geometry`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceParts {
    /// Geometric factor `2*Nn*sin(alpha)` under the strain model.
    pub factor: f64,
    /// Fiber stress, MPa (0 when slack).
    pub stress_mpa: f64,
    /// Push of the preloading springs, N.
    pub spring_force_n: f64,
}

impl ForceParts {
    /// The net pulling force of these parts for fibers of cross-section
    /// `area_mm2`, N: `factor * stress_mpa * area - spring_force_n`, in that
    /// order of operations ([`ActuatorModel::force_at_geometry`]'s bits).
    #[inline]
    pub fn net_n(&self, area_mm2: f64) -> f64 {
        self.factor * self.stress_mpa * area_mm2 - self.spring_force_n
    }
}

/// Result of [`ActuatorModel::strain_recover`]: pre-stretch cold, unload to an
/// external force, heat under it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Recovery {
    /// Stroke the cold actuator was pre-stretched to, mm.
    pub prestretch_mm: f64,
    /// Stroke of the cold actuator holding the external force, mm (below the
    /// pre-stretch by the spring-effect spring-back, or above it if the
    /// force stretches it further).
    pub cold_stroke_mm: f64,
    /// Stroke after heating under the external force, mm.
    pub hot_stroke_mm: f64,
    /// Stroke recovered on heating, `cold - hot`, mm.
    pub recovered_mm: f64,
    /// Fiber strain recovered on heating.
    pub recovered_strain: f64,
    /// Fraction of the cold stroke recovered, `recovered/cold`.
    pub recovered_fraction: f64,
    /// Martensite fraction after heating.
    pub hot_rm: f64,
    /// Fiber stress after heating, MPa.
    pub hot_stress_mpa: f64,
}

/// The spring effect at actuator level after a stretch to `turn_stroke_mm`
/// (the thesis's `Plastic_stroke_force`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpringBack {
    /// Stroke of the turning point, mm.
    pub turn_stroke_mm: f64,
    /// Stroke at which the unloading fibers carry no force, mm.
    pub residual_fiber_stroke_mm: f64,
    /// Stroke at which the actuator rests with no external force (fibers
    /// against the preloading springs), mm.
    pub free_stroke_mm: f64,
}

/// Heating times of the fibers at a constant drive current under a stress.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeatingTimes {
    /// Supply current, A.
    pub supply_current_a: f64,
    /// Current in one fiber, A.
    pub fiber_current_a: f64,
    /// Stress the fibers carry while heating, MPa.
    pub stress_mpa: f64,
    /// Dead time: ambient to the stress-shifted As, s.
    pub dead_time_s: f64,
    /// Rise time: stress-shifted As to stress-shifted Af (the contraction), s.
    pub rise_time_s: f64,
    /// Ambient to stress-shifted Af, s.
    pub total_s: f64,
}

/// Everything needed to evaluate an actuator, precomputed. `Copy` and cheap.
///
/// ```
/// use smact_actuator::{ActuatorModel, ActuatorSpec, Drive};
/// let a = ActuatorModel::new(&ActuatorSpec::preset("thesis-prototype").unwrap()).unwrap();
/// assert_eq!(a.fiber_current_a(6.0), 0.5); // 12 fibers in parallel
/// let hot = a.phase(&Drive::AUSTENITE).unwrap();
/// let f = a.force_at(2.5, &hot);
/// assert!(f > 3.0 && f < 5.0); // about 4 N at 2.5 mm (thesis Section 4.4)
/// assert!((a.stroke_at_force(f, &hot).unwrap() - 2.5).abs() < 1e-9);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActuatorModel {
    /// Geometry.
    pub geometry: Geometry,
    /// Model of one fiber.
    pub fiber: FiberModel,
    /// Electrical wiring.
    pub wiring: Wiring,
    /// Exact or linearised (Eq. 4.8) strain and factor.
    pub strain_model: StrainModel,
    /// Preloading springs.
    pub springs: Springs,
    /// Alloy data for ratings and derived figures.
    pub alloy: AlloyData,
    /// Mass of one disk, g.
    pub disk_mass_g: f64,
    /// Mass of one gap's springs, g.
    pub spring_mass_g: f64,
    /// Thickness of one disk, mm.
    pub disk_thickness_mm: f64,
    /// Largest fiber strain the design may use.
    pub max_fiber_strain: f64,
}

/// The one load rule of every command (`actuator recover`, `simulate`, ...):
/// an actuator holds a load when the fiber strain the load's equilibrium
/// needs is finite and at most the design's largest strain. Beyond it the
/// fibers would be stretched past the limit of their alloy (and, far beyond,
/// to stresses of tens of GPa), so the result is refused, not reported.
#[inline]
pub fn holds_strain(strain: f64, max_fiber_strain: f64) -> bool {
    strain.is_finite() && strain <= max_fiber_strain
}

impl ActuatorModel {
    /// Validates the spec and resolves its material (exact strain model).
    pub fn new(spec: &ActuatorSpec) -> Result<Self, ActuatorError> {
        let geometry = Geometry::new(spec)?;
        let material: Material = spec.fiber_material()?;
        Ok(ActuatorModel {
            geometry,
            fiber: FiberModel::new(&material)?,
            wiring: spec.wiring,
            strain_model: StrainModel::Exact,
            springs: Springs {
                rate_n_per_mm: spec.spring_rate_n_per_mm,
                free_gap_mm: spec.spring_free_gap_mm,
            },
            alloy: AlloyData::from_material(&material),
            disk_mass_g: spec.disk_mass_g,
            spring_mass_g: spec.spring_mass_g,
            disk_thickness_mm: spec.disk_thickness_mm,
            max_fiber_strain: spec.max_fiber_strain,
        })
    }

    /// The same actuator with another strain model.
    pub fn with_strain_model(mut self, model: StrainModel) -> Self {
        self.strain_model = model;
        self
    }

    /// The same actuator with another geometry (same fiber and wiring); used
    /// by the design solvers. The geometry is not validated.
    #[inline]
    pub fn with_geometry(mut self, geometry: Geometry) -> Self {
        self.geometry = geometry;
        self
    }

    /// Current in one fiber for a supply current, A.
    #[inline]
    pub fn fiber_current_a(&self, supply_a: f64) -> f64 {
        self.fiber_current_at_geometry(&self.geometry, supply_a)
    }

    /// [`ActuatorModel::fiber_current_a`] of this actuator with `geometry`
    /// in place of its own: a parallel supply current divides among that
    /// geometry's `2*Nn` fibers. The one current-split rule.
    #[inline]
    pub fn fiber_current_at_geometry(&self, geometry: &Geometry, supply_a: f64) -> f64 {
        match self.wiring {
            Wiring::Parallel => supply_a / geometry.fibers() as f64,
            Wiring::Series => supply_a,
        }
    }

    /// Supply current for a current in each fiber, A.
    #[inline]
    pub fn supply_current_a(&self, fiber_a: f64) -> f64 {
        match self.wiring {
            Wiring::Parallel => fiber_a * self.geometry.fibers() as f64,
            Wiring::Series => fiber_a,
        }
    }

    /// Actuator force (N) for a fiber stress (MPa) at a stroke (mm), exact
    /// geometry, fibers only (no springs).
    #[inline]
    pub fn force_n(&self, stroke_mm: f64, stress_mpa: f64) -> f64 {
        self.geometry
            .force_n(stroke_mm, stress_mpa, self.fiber.area_mm2)
    }

    /// The steady fiber temperature for a supply current, degC.
    #[inline]
    pub fn steady_temperature_c(&self, supply_a: f64) -> f64 {
        self.steady_temperature_at_geometry(&self.geometry, supply_a)
    }

    /// [`ActuatorModel::steady_temperature_c`] of this actuator with
    /// `geometry` in place of its own (the current split reads its `Nn`).
    #[inline]
    pub fn steady_temperature_at_geometry(&self, geometry: &Geometry, supply_a: f64) -> f64 {
        self.fiber
            .thermal
            .steady_state_c(self.fiber_current_at_geometry(geometry, supply_a))
    }

    /// The rated steady temperature `Af + margin_c`, degC.
    pub fn rated_temperature_c(&self, margin_c: f64) -> f64 {
        self.alloy.af_c + margin_c
    }

    /// The rated supply current (steady temperature `Af + margin_c`), A.
    pub fn rated_current_a(&self, margin_c: f64) -> Result<f64, ActuatorError> {
        let t = self.rated_temperature_c(margin_c);
        let i = self.fiber.thermal.current_for_c(t)?;
        Ok(self.supply_current_a(i))
    }

    /// Resolves a drive against this actuator, validating its numbers: a
    /// fraction and a temperature by the ranges of a user's drive
    /// ([`crate::FRACTION_RANGE`], [`crate::TEMPERATURE_RANGE_C`]).
    pub fn phase(&self, drive: &Drive) -> Result<Phase, ActuatorError> {
        self.phase_at_geometry(&self.geometry, drive)
    }

    /// [`ActuatorModel::phase`] of this actuator with `geometry` in place of
    /// its own: the value of `self.with_geometry(*geometry).phase(..)` (the
    /// same code, so the same bits) without copying the model. Only a
    /// [`Drive::SupplyCurrent`] reads the geometry (its split among the
    /// fibers, [`ActuatorModel::fiber_current_at_geometry`]); the design
    /// solvers resolve drives at trial geometries with it.
    pub fn phase_at_geometry(
        &self,
        geometry: &Geometry,
        drive: &Drive,
    ) -> Result<Phase, ActuatorError> {
        match *drive {
            // The ranges of a user's drive (Drive::fraction, Drive::temperature).
            Drive::Fraction(rm) => {
                Drive::fraction("rm", rm)?;
                Ok(Phase::Fraction(rm))
            }
            Drive::Temperature { celsius, branch } => {
                Drive::temperature("temperature_c", celsius, branch)?;
                Ok(Phase::Heated {
                    temperature_c: celsius,
                    branch,
                })
            }
            Drive::SupplyCurrent(a) => {
                if a.is_finite() && a >= 0.0 {
                    Ok(Phase::Heated {
                        temperature_c: self.steady_temperature_at_geometry(geometry, a),
                        branch: Branch::Heating,
                    })
                } else {
                    Err(ActuatorError::invalid(
                        "current_a",
                        a,
                        "must be zero or a positive current",
                    ))
                }
            }
            Drive::Rated { margin_c } => {
                if margin_c.is_finite() && margin_c >= 0.0 {
                    Ok(Phase::Heated {
                        temperature_c: self.rated_temperature_c(margin_c),
                        branch: Branch::Heating,
                    })
                } else {
                    Err(ActuatorError::invalid(
                        "rated_margin_c",
                        margin_c,
                        "must be zero or a positive temperature difference",
                    ))
                }
            }
        }
    }

    /// Fiber strain at stroke `x` under the model's strain model.
    #[inline]
    pub fn strain(&self, stroke_mm: f64) -> f64 {
        self.geometry.strain_in(self.strain_model, stroke_mm)
    }

    /// Geometric factor at stroke `x` under the model's strain model.
    #[inline]
    pub fn factor(&self, stroke_mm: f64) -> f64 {
        self.geometry.factor_in(self.strain_model, stroke_mm)
    }

    /// Push of the preloading springs at stroke `x`, N.
    #[inline]
    pub fn spring_force_n(&self, stroke_mm: f64) -> f64 {
        self.spring_force_at_geometry(&self.geometry, stroke_mm)
    }

    /// [`ActuatorModel::spring_force_n`] of this actuator with `geometry` in
    /// place of its own: the push of its springs at that geometry's disk gap
    /// at stroke `x`, N (0 without springs). The one spring rule of every
    /// force.
    #[inline]
    pub fn spring_force_at_geometry(&self, geometry: &Geometry, stroke_mm: f64) -> f64 {
        if self.springs.rate_n_per_mm == 0.0 {
            0.0
        } else {
            self.springs.push_n(geometry.spacing_mm(stroke_mm))
        }
    }

    /// A fiber state that follows the major curve of `branch` at any temperature.
    #[inline]
    fn major_start(&self, branch: Branch) -> FiberState {
        let far = match branch {
            Branch::Heating => -1.0e6,
            Branch::Cooling => 1.0e6,
        };
        self.fiber.state_on_major(far, branch)
    }

    /// Fiber stress (MPa, 0 when slack) and Martensite fraction at a fiber
    /// strain and thermal state.
    #[inline]
    pub fn stress_rm(&self, strain: f64, phase: &Phase) -> (f64, f64) {
        match *phase {
            Phase::Fraction(rm) => (self.fiber.mech.stress(strain, rm).max(0.0), rm),
            Phase::Heated {
                temperature_c,
                branch,
            } => {
                let start = self.major_start(branch);
                if strain <= 0.0 {
                    let tg = self.fiber.phase.generalised_c(temperature_c, 0.0);
                    return (0.0, self.fiber.phase.advance(&start.phase, tg).rm);
                }
                let sol = self.fiber.solve_stress(&start, temperature_c, strain);
                (sol.stress_mpa.max(0.0), sol.phase.rm)
            }
        }
    }

    /// Net pulling force at stroke `x` (fibers minus preloading springs), N.
    /// Allocation-free; with a [`Phase::Fraction`] a handful of flops.
    #[inline]
    pub fn force_at(&self, stroke_mm: f64, phase: &Phase) -> f64 {
        self.force_at_geometry(&self.geometry, stroke_mm, phase)
    }

    /// [`ActuatorModel::force_at`] of this actuator with `geometry` in place
    /// of its own: the value of `self.with_geometry(*geometry).force_at(..)`
    /// (the same code, so the same bits) without copying the model. The
    /// design solvers evaluate trial geometries with it.
    #[inline]
    pub fn force_at_geometry(&self, geometry: &Geometry, stroke_mm: f64, phase: &Phase) -> f64 {
        self.force_parts_at_geometry(geometry, stroke_mm, phase)
            .net_n(self.fiber.area_mm2)
    }

    /// The parts of [`ActuatorModel::force_at_geometry`]: the net force is
    /// [`ForceParts::net_n`].
    #[inline]
    pub fn force_parts_at_geometry(
        &self,
        geometry: &Geometry,
        stroke_mm: f64,
        phase: &Phase,
    ) -> ForceParts {
        let eps = geometry.strain_in(self.strain_model, stroke_mm);
        let (sigma, _) = self.stress_rm(eps, phase);
        let spring = self.spring_force_at_geometry(geometry, stroke_mm);
        ForceParts {
            factor: geometry.factor_in(self.strain_model, stroke_mm),
            stress_mpa: sigma,
            spring_force_n: spring,
        }
    }

    /// Everything at stroke `x`.
    pub fn point(&self, stroke_mm: f64, phase: &Phase) -> OperatingPoint {
        self.point_at_geometry(&self.geometry, stroke_mm, phase)
    }

    /// [`ActuatorModel::point`] of this actuator with `geometry` in place of
    /// its own (the same code, so the same bits), without copying the model.
    pub fn point_at_geometry(
        &self,
        geometry: &Geometry,
        stroke_mm: f64,
        phase: &Phase,
    ) -> OperatingPoint {
        let eps = geometry.strain_in(self.strain_model, stroke_mm);
        let (sigma, rm) = self.stress_rm(eps, phase);
        let factor = geometry.factor_in(self.strain_model, stroke_mm);
        let fiber_force = factor * sigma * self.fiber.area_mm2;
        let spring = self.spring_force_at_geometry(geometry, stroke_mm);
        OperatingPoint {
            stroke_mm,
            fiber_strain: eps,
            stress_mpa: sigma,
            rm,
            factor,
            fiber_force_n: fiber_force,
            spring_force_n: spring,
            force_n: fiber_force - spring,
            gain: geometry.gain(stroke_mm),
        }
    }

    /// The force-stroke curve from 0 to `max_stroke_mm` in `n` points.
    pub fn curve(&self, phase: &Phase, max_stroke_mm: f64, n: usize) -> Vec<OperatingPoint> {
        let n = n.max(2);
        (0..n)
            .map(|i| self.point(max_stroke_mm * i as f64 / (n - 1) as f64, phase))
            .collect()
    }

    /// Stroke at which the actuator pulls `force_n` (Eq. 4.9): the thesis's
    /// `Stroke_force`. Closed form in the linearised model with a fixed
    /// fraction and no springs; otherwise the root of the force-stroke
    /// curve, which increases with stroke (both the factor and the stress do,
    /// and the springs push less as the gaps open).
    pub fn stroke_at_force(&self, force_n: f64, phase: &Phase) -> Result<f64, ActuatorError> {
        if !(force_n.is_finite() && force_n >= 0.0) {
            return Err(ActuatorError::invalid(
                "force_n",
                force_n,
                "must be zero or a positive pulling force",
            ));
        }
        if let (StrainModel::Linear, Phase::Fraction(rm), 0.0) =
            (self.strain_model, *phase, self.springs.rate_n_per_mm)
        {
            let sigma = force_n / (self.geometry.factor(0.0) * self.fiber.area_mm2);
            let eps = self.fiber.mech.strain(sigma, rm);
            return Ok(self
                .geometry
                .stroke_for_strain_in(StrainModel::Linear, eps)
                .unwrap_or(0.0));
        }
        let g = |x: f64| self.force_at(x, phase) - force_n;
        let g0 = g(0.0);
        if g0 >= 0.0 {
            return Ok(0.0);
        }
        // Bracket: strokes at growing fiber strains up to 50 %.
        let mut lo = 0.0;
        let mut glo = g0;
        for eps in [0.002, 0.005, 0.01, 0.02, 0.04, 0.0596, 0.1, 0.2, 0.5] {
            let hi = self
                .geometry
                .stroke_for_strain_in(self.strain_model, eps)
                .unwrap_or(0.0);
            if hi <= lo {
                continue;
            }
            let ghi = g(hi);
            if ghi >= 0.0 {
                return Ok(brent(g, lo, hi, glo, ghi, 1e-13 * hi));
            }
            lo = hi;
            glo = ghi;
        }
        // The force itself, not `glo + force_n`: for a huge load that sum
        // cancels to 0 (1e20 N printed "pulls only 0.0000 N").
        let show = smact_fiber::range::show;
        Err(ActuatorError::Unreachable {
            what: format!("stroke at {} N", show(force_n)),
            detail: format!(
                "the actuator pulls only {:.4} N at 50 % fiber strain (stroke {lo:.4} mm)",
                self.force_at(lo, phase)
            ),
        })
    }

    /// Force at stroke `x` on the unloading line after the actuator, at fixed
    /// fraction `rm`, was stretched to `turn_stroke_mm` (spring effect,
    /// Eq. 3.15, at actuator level: the thesis's `Plastic_stroke_force`). N, net of springs.
    pub fn unloading_force_n(&self, stroke_mm: f64, turn_stroke_mm: f64, rm: f64) -> f64 {
        let mem = self
            .fiber
            .mech
            .turning_memory(self.strain(turn_stroke_mm), rm);
        let sigma = self
            .fiber
            .mech
            .stress_mem(self.strain(stroke_mm), rm, mem)
            .max(0.0);
        self.factor(stroke_mm) * sigma * self.fiber.area_mm2 - self.spring_force_n(stroke_mm)
    }

    /// Where the actuator comes to rest after a stretch to `turn_stroke_mm` at
    /// fixed fraction `rm` and release (spring effect at actuator level).
    pub fn spring_back(&self, turn_stroke_mm: f64, rm: f64) -> Result<SpringBack, ActuatorError> {
        if !(turn_stroke_mm.is_finite() && turn_stroke_mm >= 0.0) {
            return Err(ActuatorError::invalid(
                "turn_stroke_mm",
                turn_stroke_mm,
                "must be zero or a positive stroke",
            ));
        }
        crate::FRACTION_RANGE.check("rm", rm, ActuatorError::invalid)?;
        let eps_res = self
            .fiber
            .mech
            .residual_strain(self.strain(turn_stroke_mm), rm);
        let residual = self
            .geometry
            .stroke_for_strain_in(self.strain_model, eps_res)
            .unwrap_or(0.0)
            .max(0.0);
        // With springs the rest point is where the unloading pull balances
        // their push, between the residual stroke and the turning point.
        let g = |x: f64| self.unloading_force_n(x, turn_stroke_mm, rm);
        let free = if self.springs.rate_n_per_mm == 0.0 || turn_stroke_mm == residual {
            residual
        } else {
            let (gl, gh) = (g(residual), g(turn_stroke_mm));
            if gh <= 0.0 {
                turn_stroke_mm
            } else if gl >= 0.0 {
                residual
            } else {
                brent(g, residual, turn_stroke_mm, gl, gh, 1e-13 * turn_stroke_mm)
            }
        };
        Ok(SpringBack {
            turn_stroke_mm,
            residual_fiber_stroke_mm: residual,
            free_stroke_mm: free,
        })
    }

    /// The thesis's `Strain_recover`: the cold actuator (ambient, Martensite)
    /// is pre-stretched to `prestretch_mm`, then holds `external_force_n`
    /// (springing back along the spring-effect line, or stretching further
    /// if the force is larger), then is heated to `hot` under that force.
    /// Uses the fiber's own state machine, so the Martensite that turns to
    /// Austenite forgets its deformation as in the time-domain model.
    pub fn strain_recover(
        &self,
        prestretch_mm: f64,
        external_force_n: f64,
        hot: &Phase,
    ) -> Result<Recovery, ActuatorError> {
        if !(prestretch_mm.is_finite() && prestretch_mm >= 0.0) {
            return Err(ActuatorError::invalid(
                "prestretch_mm",
                prestretch_mm,
                "must be zero or a positive stroke",
            ));
        }
        if !(external_force_n.is_finite() && external_force_n >= 0.0) {
            return Err(ActuatorError::invalid(
                "force_n",
                external_force_n,
                "must be zero or a positive pulling force",
            ));
        }
        let mut s = self.fiber.rest_state();
        self.fiber.settle_strain(&mut s, self.strain(prestretch_mm));
        let cold = self.hold_force(&s, external_force_n, |st, sigma| {
            self.fiber.settle_stress(st, sigma)
        })?;
        let hot_state = match *hot {
            Phase::Heated { temperature_c, .. } => {
                self.hold_force(&cold, external_force_n, |st, sigma| {
                    st.temperature_c = temperature_c;
                    self.fiber.settle_stress(st, sigma)
                })?
            }
            Phase::Fraction(rm_hot) => {
                // Fixed fraction: apply the fiber model's forgetting rule
                // (memory shrinks in proportion to the Martensite left).
                let rm_cold = cold.phase.rm;
                let mem = self.fiber.mech.blend_memory(
                    cold.mem,
                    cold.strain,
                    rm_cold,
                    rm_hot,
                    cold.stress_mpa,
                );
                self.hold_force(&cold, external_force_n, |st, sigma| {
                    st.phase.rm = rm_hot;
                    st.strain = self.fiber.mech.strain_mem(sigma, rm_hot, mem);
                    st.stress_mpa = sigma;
                })?
            }
        };
        for (st, when) in [(&cold, "cold"), (&hot_state, "heated")] {
            if !holds_strain(st.strain, self.max_fiber_strain) {
                return Err(ActuatorError::LoadTooLarge {
                    force_n: external_force_n,
                    when: when.into(),
                    strain: st.strain,
                    max_strain: self.max_fiber_strain,
                });
            }
        }
        let stroke = |st: &FiberState| {
            self.geometry
                .stroke_for_strain_in(self.strain_model, st.strain)
                .unwrap_or(0.0)
                .max(0.0)
        };
        let (xc, xh) = (stroke(&cold), stroke(&hot_state));
        Ok(Recovery {
            prestretch_mm,
            cold_stroke_mm: xc,
            hot_stroke_mm: xh,
            recovered_mm: xc - xh,
            recovered_strain: cold.strain - hot_state.strain,
            recovered_fraction: if xc > 0.0 { (xc - xh) / xc } else { 0.0 },
            hot_rm: hot_state.phase.rm,
            hot_stress_mpa: hot_state.stress_mpa,
        })
    }

    /// The state reached from `from` when the actuator holds `force_n`, with
    /// `settle(state, sigma)` bringing a fiber to equilibrium at stress sigma.
    /// The stress is the root of `factor(x(sigma))*sigma*s - springs(x(sigma)) = F`,
    /// increasing in sigma.
    fn hold_force(
        &self,
        from: &FiberState,
        force_n: f64,
        settle: impl Fn(&mut FiberState, f64),
    ) -> Result<FiberState, ActuatorError> {
        let trial = |sigma: f64| {
            let mut st = *from;
            settle(&mut st, sigma);
            st
        };
        let s = self.fiber.area_mm2;
        let excess = |st: &FiberState, sigma: f64| {
            let x = self
                .geometry
                .stroke_for_strain_in(self.strain_model, st.strain)
                .unwrap_or(0.0);
            self.factor(x) * sigma * s - self.spring_force_n(x) - force_n
        };
        let g = |sigma: f64| excess(&trial(sigma), sigma);
        let g0 = g(0.0);
        if g0 >= 0.0 {
            return Ok(trial(0.0));
        }
        let mut hi = (force_n + self.spring_force_n(0.0)) / (self.factor(0.0) * s);
        let mut ghi = g(hi);
        for _ in 0..60 {
            if ghi >= 0.0 {
                break;
            }
            hi *= 2.0;
            ghi = g(hi);
        }
        if ghi < 0.0 {
            return Err(ActuatorError::Unreachable {
                what: format!("holding {force_n} N"),
                detail: "no fiber stress balances the force".into(),
            });
        }
        let sigma = brent(g, 0.0, hi, g0, ghi, 1e-12 * hi);
        Ok(trial(sigma))
    }

    /// Length of wire in one fiber (first to last disk, contracted), mm.
    pub fn fiber_length_mm(&self) -> f64 {
        self.geometry.fiber_length_mm()
    }

    /// Total length of wire in the actuator (contracted), mm.
    pub fn wire_length_mm(&self) -> f64 {
        self.geometry.total_wire_mm()
    }

    /// Electrical resistance of one fiber in Austenite, ohm.
    pub fn fiber_resistance_ohm(&self) -> f64 {
        self.alloy.resistance_ohm_per_m * self.fiber_length_mm() * 1e-3
    }

    /// Electrical resistance of one fiber at Martensite fraction `rm`, ohm
    /// (linear in `rm` between the phases' resistivities): what a
    /// self-sensing controller measures.
    pub fn fiber_resistance_at_ohm(&self, rm: f64) -> f64 {
        let per_m = self.alloy.resistance_ohm_per_m
            + (self.alloy.resistance_martensite_ohm_per_m - self.alloy.resistance_ohm_per_m) * rm;
        per_m * self.fiber_length_mm() * 1e-3
    }

    /// Electrical resistance of the actuator between its terminals, ohm.
    pub fn resistance_ohm(&self) -> f64 {
        let n = self.geometry.fibers() as f64;
        match self.wiring {
            Wiring::Parallel => self.fiber_resistance_ohm() / n,
            Wiring::Series => self.fiber_resistance_ohm() * n,
        }
    }

    /// Electrical resistance between the terminals at Martensite fraction
    /// `rm`, ohm (the fibers' phase mixture; see
    /// [`ActuatorModel::fiber_resistance_at_ohm`]).
    pub fn resistance_at_ohm(&self, rm: f64) -> f64 {
        let n = self.geometry.fibers() as f64;
        match self.wiring {
            Wiring::Parallel => self.fiber_resistance_at_ohm(rm) / n,
            Wiring::Series => self.fiber_resistance_at_ohm(rm) * n,
        }
    }

    /// Masses of fibers, disks and springs, g.
    pub fn mass(&self) -> MassBreakdown {
        // kg/m^3 * mm^2 * mm = 1e-9 kg = 1e-6 g.
        let fibers_g =
            self.alloy.density_kg_m3 * self.fiber.area_mm2 * self.wire_length_mm() * 1e-6;
        let disks_g = self.disk_mass_g * self.geometry.disks as f64;
        let springs_g = self.spring_mass_g * self.geometry.gaps();
        MassBreakdown {
            fibers_g,
            disks_g,
            springs_g,
            total_g: fibers_g + disks_g + springs_g,
        }
    }

    /// Overall length at stroke `x`, disks included (half a disk each end), mm.
    pub fn overall_length_mm(&self, stroke_mm: f64) -> f64 {
        self.overall_length_at_geometry(&self.geometry, stroke_mm)
    }

    /// [`ActuatorModel::overall_length_mm`] of this actuator with `geometry`
    /// in place of its own, mm.
    #[inline]
    pub fn overall_length_at_geometry(&self, geometry: &Geometry, stroke_mm: f64) -> f64 {
        geometry.length_mm + stroke_mm + self.disk_thickness_mm
    }

    /// Heating times at a constant supply current while the fibers carry
    /// `stress_mpa`: dead time from ambient to the stress-shifted As
    /// (`As + cm*sigma`, Eq. 3.8), rise time from there to the shifted Af.
    pub fn heating_times(
        &self,
        supply_current_a: f64,
        stress_mpa: f64,
    ) -> Result<HeatingTimes, ActuatorError> {
        if !(supply_current_a.is_finite() && supply_current_a > 0.0) {
            return Err(ActuatorError::invalid(
                "current_a",
                supply_current_a,
                "must be a positive current",
            ));
        }
        let i = self.fiber_current_a(supply_current_a);
        let shift = self.alloy.cm_c_per_mpa * stress_mpa.max(0.0);
        let (a_s, a_f) = (self.alloy.as_c + shift, self.alloy.af_c + shift);
        let th = &self.fiber.thermal;
        let amb = th.ambient_c;
        let unreachable = |target: f64| ActuatorError::Unreachable {
            what: format!("heating to {target:.1} C at {supply_current_a} A"),
            detail: format!(
                "the steady temperature at {i:.4} A per fiber is only {:.1} C",
                th.steady_state_c(i)
            ),
        };
        let to_as = if amb >= a_s {
            0.0
        } else {
            th.time_to_reach(amb, a_s, i)
                .ok_or_else(|| unreachable(a_s))?
        };
        let to_af = if amb >= a_f {
            0.0
        } else {
            th.time_to_reach(amb, a_f, i)
                .ok_or_else(|| unreachable(a_f))?
        };
        Ok(HeatingTimes {
            supply_current_a,
            fiber_current_a: i,
            stress_mpa,
            dead_time_s: to_as,
            rise_time_s: to_af - to_as,
            total_s: to_af,
        })
    }
}
