//! One fiber in time: the three blocks of thesis Fig. 3.1 chained
//! (current -> temperature -> Martensite fraction -> stress-strain), with the
//! fiber's thermal, phase and mechanical memory carried in a plain
//! [`FiberState`].
//!
//! Stress-induced Martensite couples stress and phase: at a given strain and
//! temperature the stress solves `sigma = stress(eps, Rm(T - cm*sigma))`
//! (the thesis's `Stress_strain_T`, solved there by bisection). Here it is a
//! safeguarded Newton iteration: `h(sigma) = sigma - stress(eps, Rm(sigma))`
//! is strictly increasing (more stress, more Martensite, and Martensite is the
//! softer phase), so the root is unique and bracketed by the stresses of pure
//! Martensite and pure Austenite.

use crate::error::FiberError;
use crate::material::{Material, StrainLaw};
use crate::phase::{Branch, PhaseModel, PhaseState};
use crate::stress_strain::{MechMemory, StressStrain};
use crate::thermal::{StepConstants, ThermalModel};

/// The temperature `T` with `T - t_sensible - latent*(rm_at(T) - rm_old) = 0`,
/// for `rm_at` non-increasing in `T` (Illinois regula falsi on the bracket
/// `[t - latent*rm_old, t + latent*(1 - rm_old)]`, to 1e-9 degC).
#[inline]
fn balance_latent(t_sensible: f64, rm_old: f64, latent: f64, rm_at: impl Fn(f64) -> f64) -> f64 {
    let g = |t: f64| t - t_sensible - latent * (rm_at(t) - rm_old);
    let g0 = g(t_sensible);
    if g0 == 0.0 {
        return t_sensible;
    }
    // The root lies on the side g points away from.
    let (a, b) = if g0 > 0.0 {
        (t_sensible - latent * rm_old, t_sensible)
    } else {
        (t_sensible, t_sensible + latent * (1.0 - rm_old))
    };
    let (fa, fb) = (g(a), g(b));
    if fa >= 0.0 {
        return a;
    }
    if fb <= 0.0 {
        return b;
    }
    // Illinois to |g| <= 1e-12 degC or a bracket of 1e-9 degC.
    let lo = smact_root::Point { x: a, f: fa };
    let hi = smact_root::Point { x: b, f: fb };
    let Ok(r) = smact_root::illinois(
        |t| Ok::<f64, std::convert::Infallible>(g(t)),
        lo,
        hi,
        1e-12,
        1e-9,
        200,
    );
    r.x
}

/// Tolerance of the latent-heat balance at a fixed stress, degC: the
/// energy balance `T - T_s - latent*(Rm(T) - Rm_old)` at the returned point,
/// or the latent heat of the returned fraction's distance to its curve.
const LATENT_TOL_C: f64 = 1e-9;

/// All the state of one fiber. Plain data, `Copy`; stepping is done by [`FiberModel`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FiberState {
    /// Temperature, degC.
    pub temperature_c: f64,
    /// Phase state (Martensite fraction and loop memory).
    pub phase: PhaseState,
    /// Mechanical memory (spring-effect turning point).
    pub mem: MechMemory,
    /// Strain from the memorised (hot, unloaded) length.
    pub strain: f64,
    /// Tensile stress, MPa.
    pub stress_mpa: f64,
}

impl FiberState {
    /// Martensite fraction.
    #[inline]
    pub fn rm(&self) -> f64 {
        self.phase.rm
    }
}

/// The model of one fiber of a given material, with every constant
/// precomputed. Cheap to copy.
///
/// ```
/// use smact_fiber::{FiberModel, Material};
/// let model = FiberModel::new(&Material::thesis_niti()).unwrap();
/// let mut s = model.rest_state();
/// // 0.2 s at 0.5 A under 100 MPa: heats, transforms, contracts.
/// for _ in 0..200 { model.step_stress(&mut s, 0.5, 1e-3, 100.0); }
/// assert!(s.temperature_c > 100.0 && s.rm() < 0.1);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FiberModel {
    /// Electro-thermal constants.
    pub thermal: ThermalModel,
    /// Phase-model constants.
    pub phase: PhaseModel,
    /// Stress-strain constants.
    pub mech: StressStrain,
    /// Cross-section area, mm^2.
    pub area_mm2: f64,
}

/// Result of a self-consistent stress solve at a given strain and temperature.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StressSolution {
    /// Stress, MPa.
    pub stress_mpa: f64,
    /// Phase state consistent with that stress.
    pub phase: PhaseState,
}

impl FiberModel {
    /// Validates the material and precomputes the model constants.
    pub fn new(material: &Material) -> Result<Self, FiberError> {
        material.validate()?;
        Ok(FiberModel {
            thermal: ThermalModel::from_material(material),
            phase: PhaseModel::from_material(material),
            mech: StressStrain::from_material(material),
            area_mm2: material.area_mm2(),
        })
    }

    /// A fiber at ambient temperature, unloaded, on the major loop's heating
    /// branch (fully Martensite when ambient is well below As).
    pub fn rest_state(&self) -> FiberState {
        let t = self.thermal.ambient_c;
        self.state_on_major(t, Branch::Heating)
    }

    /// An unloaded fiber at `temperature_c` on the major loop of `branch`.
    pub fn state_on_major(&self, temperature_c: f64, branch: Branch) -> FiberState {
        FiberState {
            temperature_c,
            phase: self.phase.major_state(temperature_c, branch),
            mem: MechMemory::fresh(0.0),
            strain: 0.0,
            stress_mpa: 0.0,
        }
    }

    /// An unloaded fiber at `temperature_c` with any Martensite fraction
    /// `rm` on `branch` (a start off the major loop).
    pub fn state_with_fraction(&self, temperature_c: f64, rm: f64, branch: Branch) -> FiberState {
        FiberState {
            temperature_c,
            phase: self.phase.state_at(temperature_c, rm, branch),
            mem: MechMemory::fresh(0.0),
            strain: 0.0,
            stress_mpa: 0.0,
        }
    }

    /// One step with the stress imposed (a dead load): thermal update at the
    /// resistance of the present phase mixture, phase at the new generalised
    /// temperature with the latent heat balanced (see
    /// [`FiberModel::settle_stress_adiabatic`]), strain from the stress.
    #[inline]
    pub fn step_stress(&self, s: &mut FiberState, current_a: f64, dt_s: f64, stress_mpa: f64) {
        s.temperature_c = self
            .thermal
            .step_rm(s.temperature_c, current_a, dt_s, s.phase.rm);
        self.settle_stress_adiabatic(s, stress_mpa);
    }

    /// [`FiberModel::step_stress`] with the step's constants precomputed
    /// ([`ThermalModel::prepare`](crate::ThermalModel::prepare)).
    #[inline]
    pub fn step_stress_prepared(
        &self,
        s: &mut FiberState,
        current_a: f64,
        k: &StepConstants,
        stress_mpa: f64,
    ) {
        s.temperature_c = self
            .thermal
            .step_prepared(s.temperature_c, current_a, s.phase.rm, k);
        self.settle_stress_adiabatic(s, stress_mpa);
    }

    /// Like [`FiberModel::settle_stress`], after a thermal step that ignored
    /// the latent heat: the temperature is corrected so that the heat the
    /// transformation absorbs (Austenite forming) or releases (Martensite
    /// forming) balances, `T = T_sensible + latent_c*(Rm(T) - Rm_old)`. The
    /// left side minus the right is increasing in `T`, so the root is unique
    /// and bracketed; it is solved to 1e-9 degC (the energy balance exact,
    /// the fraction within 1e-9 degC of latent heat of its curve: see
    /// `balance_latent_stress`). Without latent heat this is `settle_stress`.
    #[inline(always)]
    pub fn settle_stress_adiabatic(&self, s: &mut FiberState, stress_mpa: f64) {
        let latent = self.thermal.latent_c;
        if latent > 0.0 {
            let (t, phase) = self.balance_latent_stress(s, stress_mpa, latent);
            s.temperature_c = t;
            self.settle_stress_to(s, stress_mpa, phase);
        } else {
            self.settle_stress(s, stress_mpa);
        }
    }

    /// Brings the phase and strain to equilibrium with `stress_mpa` at the
    /// current temperature (no time passes).
    #[inline]
    pub fn settle_stress(&self, s: &mut FiberState, stress_mpa: f64) {
        let tg = self.phase.generalised_c(s.temperature_c, stress_mpa);
        let phase = self.phase.advance(&s.phase, tg);
        self.settle_stress_to(s, stress_mpa, phase);
    }

    /// The strain and memory part of a settle at `stress_mpa`, once the new
    /// phase state is known.
    #[inline]
    fn settle_stress_to(&self, s: &mut FiberState, stress_mpa: f64, phase: PhaseState) {
        let rm_old = s.phase.rm;
        s.phase = phase;
        let (strain, mem) = self
            .mech
            .settle_at_stress(s.mem, s.strain, rm_old, s.phase.rm, stress_mpa);
        s.strain = strain;
        s.mem = mem;
        s.stress_mpa = stress_mpa;
    }

    /// One step with the strain imposed (a fixed length): thermal update,
    /// then the self-consistent stress with stress-induced Martensite, with
    /// the latent heat balanced as in [`FiberModel::settle_stress_adiabatic`].
    #[inline]
    pub fn step_strain(&self, s: &mut FiberState, current_a: f64, dt_s: f64, strain: f64) {
        s.temperature_c = self
            .thermal
            .step_rm(s.temperature_c, current_a, dt_s, s.phase.rm);
        self.settle_strain_adiabatic(s, strain);
    }

    /// The latent-heat balance at a fixed stress: safeguarded Newton
    /// iteration on `g(T) = T - T_s - latent*(Rm(T) - Rm_old)`
    /// (`g' = 1 - latent*dRm/dT >= 1`, the phase and its slope from one
    /// exponential), inside the bracket of [`balance_latent`].
    ///
    /// * Start: when the sensible temperature continues the branch, the root
    ///   of `g` linearised at the previous step's point (the branch's furthest
    ///   generalised temperature, the old fraction and its slope, which needs
    ///   no exponential), so the first evaluation is off by second order only.
    /// * End: at an evaluated point with `|g| <= 1e-9` degC; or at the next
    ///   Newton point, without evaluating it, when that stays on the branch and
    ///   the fraction's linearisation error there is provably below
    ///   `1e-9/latent` ([`LATENT_TOL_C`]): the returned fraction is then the
    ///   linear extrapolation, so `T - latent*Rm` is conserved exactly and the
    ///   fraction is off its curve by at most that bound (a lag that the next
    ///   step's evaluation takes up; it does not accumulate).
    #[inline]
    fn balance_latent_stress(
        &self,
        s: &FiberState,
        stress_mpa: f64,
        latent: f64,
    ) -> (f64, PhaseState) {
        let (t_s, rm_old, phase) = (s.temperature_c, s.phase.rm, &s.phase);
        let (mut a, mut b) = (t_s - latent * rm_old, t_s + latent * (1.0 - rm_old));
        let p = &self.phase;
        let cm_sigma = p.cm_c_per_mpa * stress_mpa;
        // Direction in which the branch advances, and its logistic rate.
        let (dir, k) = match phase.branch {
            Branch::Heating => (1.0, p.k_heat),
            Branch::Cooling => (-1.0, p.k_cool),
        };
        let extreme = phase.extreme_tg_c;
        let on_branch = |tg: f64| dir * (tg - extreme) > 0.0;
        let tg_s = t_s - cm_sigma;
        let mut t = t_s;
        // (From the old state alone, so off the temperature's dependency chain.)
        let shrink = 1.0 / (1.0 - latent * p.slope_at_extreme(phase));
        if on_branch(tg_s) {
            let start = extreme + (tg_s - extreme) * shrink + cm_sigma;
            if start > a && start < b {
                t = start;
            }
        }
        let on_curve = |rm: f64, tg: f64| {
            let mut n = *phase;
            n.rm = rm;
            n.extreme_tg_c = tg;
            n
        };
        for _ in 0..60 {
            let tg = t - cm_sigma;
            let beyond = on_branch(tg);
            // On the branch (the usual case) without building a state.
            let (rm, d, held_or_switched) = if beyond {
                let (rm, d) = p.on_branch_with_slope(phase, tg);
                (rm, d, None)
            } else {
                let (n, d) = p.advance_with_slope(phase, tg);
                (n.rm, d, Some(n))
            };
            let g = t - t_s - latent * (rm - rm_old);
            if g.abs() <= LATENT_TOL_C || b - a <= LATENT_TOL_C {
                return (t, held_or_switched.unwrap_or_else(|| on_curve(rm, tg)));
            }
            if g > 0.0 {
                b = t;
            } else {
                a = t;
            }
            let step = -g / (1.0 - latent * d);
            let next = t + step;
            if !(next > a && next < b) {
                t = 0.5 * (a + b);
                continue;
            }
            // Taylor bound of the linearisation: |Rm''| <= k^2 * (fraction
            // still to transform) on a branch (the logistic's second
            // derivative is at most its value), and that fraction grows by at
            // most exp(k*|step|) <= 1.11 over the step for k*|step| <= 0.1.
            let left = match phase.branch {
                Branch::Heating => rm,
                Branch::Cooling => 1.0 - rm,
            };
            if beyond
                && on_branch(next - cm_sigma)
                && k * step.abs() <= 0.1
                && 0.5 * latent * k * k * left * 1.11 * step * step <= LATENT_TOL_C
            {
                let linear = rm + d * step;
                // Never beyond where the branch started from, nor outside [0, 1].
                let rm = match phase.branch {
                    Branch::Heating => linear.clamp(0.0, rm_old),
                    Branch::Cooling => linear.clamp(rm_old, 1.0),
                };
                return (next, on_curve(rm, next - cm_sigma));
            }
            t = next;
        }
        let tg = self.phase.generalised_c(t, stress_mpa);
        (t, self.phase.advance(phase, tg))
    }

    /// The stress (and the temperature) that [`FiberModel::settle_strain_adiabatic`]
    /// would give at `strain` from state `s`, without committing it: a trial
    /// evaluation for equilibrium solves. Without latent heat this is
    /// [`FiberModel::solve_stress`] at the state's temperature.
    pub fn solve_strain_adiabatic(&self, s: &FiberState, strain: f64) -> (f64, StressSolution) {
        let latent = self.thermal.latent_c;
        let t = if latent > 0.0 {
            let rm_at = |t: f64| self.solve_stress(s, t, strain).phase.rm;
            balance_latent(s.temperature_c, s.phase.rm, latent, rm_at)
        } else {
            s.temperature_c
        };
        (t, self.solve_stress(s, t, strain))
    }

    /// [`FiberModel::settle_strain`] after a thermal step that ignored the
    /// latent heat (see [`FiberModel::settle_stress_adiabatic`]).
    #[inline]
    pub fn settle_strain_adiabatic(&self, s: &mut FiberState, strain: f64) {
        let latent = self.thermal.latent_c;
        if latent > 0.0 {
            let rm_old = s.phase.rm;
            let base = *s;
            let rm_at = |t: f64| self.solve_stress(&base, t, strain).phase.rm;
            s.temperature_c = balance_latent(s.temperature_c, rm_old, latent, rm_at);
        }
        self.settle_strain(s, strain);
    }

    /// Brings the phase and stress to equilibrium with `strain` at the current
    /// temperature (no time passes).
    #[inline]
    pub fn settle_strain(&self, s: &mut FiberState, strain: f64) {
        let sol = self.solve_stress(s, s.temperature_c, strain);
        self.commit_stress_solution(s, strain, sol);
    }

    /// Commits a trial of [`FiberModel::solve_strain_adiabatic`] made from
    /// the state `s` at `strain`, `(temperature_c, sol)`, instead of solving
    /// again: the same bits as [`FiberModel::settle_strain_adiabatic`] from
    /// that state (the same latent balance and stress solve from the same
    /// start). An equilibrium solve whose last trial is its root commits it
    /// so.
    ///
    /// ```
    /// use smact_fiber::{Branch, FiberModel, Material};
    /// // Without latent heat (the thesis) and with it (Flexinol), cooling
    /// // into the transformation so that the phase moves.
    /// for material in [Material::thesis_niti(), Material::preset("flexinol-lt-100um").unwrap()] {
    ///     let m = FiberModel::new(&material).unwrap();
    ///     let mut base = m.state_on_major(90.0, Branch::Heating);
    ///     m.settle_strain_adiabatic(&mut base, 0.01);
    ///     base.temperature_c = 50.0;
    ///     let (t, sol) = m.solve_strain_adiabatic(&base, 0.012);
    ///     let mut committed = base;
    ///     m.commit_strain_solution(&mut committed, 0.012, t, sol);
    ///     let mut settled = base;
    ///     m.settle_strain_adiabatic(&mut settled, 0.012);
    ///     assert_eq!(committed, settled);
    ///     assert_eq!(committed.strain, 0.012);
    ///     assert!(committed.phase.rm > base.phase.rm, "{} -> {}", base.phase.rm, committed.phase.rm);
    /// }
    /// ```
    #[inline]
    pub fn commit_strain_solution(
        &self,
        s: &mut FiberState,
        strain: f64,
        temperature_c: f64,
        sol: StressSolution,
    ) {
        s.temperature_c = temperature_c;
        self.commit_stress_solution(s, strain, sol);
    }

    /// The phase, memory, strain and stress of a stress solve at `strain`.
    #[inline]
    fn commit_stress_solution(&self, s: &mut FiberState, strain: f64, sol: StressSolution) {
        let rm_old = s.phase.rm;
        s.phase = sol.phase;
        s.mem =
            self.mech
                .update_memory(s.mem, s.strain, rm_old, s.phase.rm, strain, sol.stress_mpa);
        s.strain = strain;
        s.stress_mpa = sol.stress_mpa;
    }

    /// Stress the fiber would carry at `temperature_c` and `strain`, starting
    /// from state `s` (which is not changed): solves stress-induced
    /// Martensite self-consistently: the root of the increasing residual
    /// `h(sigma) = sigma - stress(strain, Rm(T - cm*sigma))`. Where the phase
    /// keeps its fraction at the stress of the old fraction, that stress is
    /// returned (an exact root); otherwise safeguarded Newton iteration
    /// (`smact_root::rtsafe`) to `1e-9 (1 + |bound|)` MPa.
    pub fn solve_stress(&self, s: &FiberState, temperature_c: f64, strain: f64) -> StressSolution {
        let thesis = self.mech.law == StrainLaw::ThesisMixture;
        let mem = if thesis && strain > s.mem.eps_max {
            MechMemory {
                eps_max: strain,
                ..s.mem
            }
        } else {
            s.mem
        };
        // a: the stress of pure Austenite, b: of the softest Martensite; the
        // root lies between them.
        let (a, b) = if thesis {
            self.mech.mixture_ends(strain, mem)
        } else {
            let (lo, hi) = self.mech.stress_bounds(strain, mem);
            (hi, lo)
        };
        // A fraction that does not move: the residual `h(sigma) = sigma -
        // stress(Rm(sigma))` is increasing, so where the stress at the old
        // fraction leaves the phase at that fraction, `h` is zero there to
        // the bit and that stress is the root. The usual case away from a
        // transformation: one phase evaluation (no exponential where the
        // phase is held in its dead band) instead of Newton's two or three.
        // Otherwise that evaluation (with the phase's slope, from the same
        // exponential) is Newton's first point: each moving solve costs one
        // phase evaluation less than a test followed by a fresh iteration.
        let rm0 = s.phase.rm;
        let held = if thesis {
            crate::stress_strain::mix(a, b, rm0)
        } else {
            // `blend_memory` leaves `mem` as it is when the fraction stays.
            self.mech.stress_mem(strain, rm0, mem)
        };
        // The phase and its slope dRm/dTg from one exponential (a separate
        // slope function took two more per Newton step).
        let phase_at = |sigma: f64| {
            self.phase
                .advance_with_slope(&s.phase, self.phase.generalised_c(temperature_c, sigma))
        };
        let (phase, d_rm) = phase_at(held);
        if phase.rm == rm0 {
            return StressSolution {
                stress_mpa: held,
                phase,
            };
        }
        let residual = |sigma: f64, ph: &PhaseState| {
            let stress = if thesis {
                // `stress_mem` of the thesis law, the same bits.
                crate::stress_strain::mix(a, b, ph.rm)
            } else {
                let m = self
                    .mech
                    .blend_memory(mem, s.strain, s.phase.rm, ph.rm, sigma);
                self.mech.stress_mem(strain, ph.rm, m)
            };
            sigma - stress
        };
        let eval = |sigma: f64| {
            let (ph, d_rm) = phase_at(sigma);
            (residual(sigma, &ph), ph, d_rm)
        };
        let (lo, hi) = if a < b { (a, b) } else { (b, a) };
        let tol = 1e-9 * (1.0 + hi.abs());
        // The phase and dRm/dTg of the last evaluation (the slope is asked
        // at the point just evaluated), primed with the first point's.
        let last = std::cell::Cell::new((phase, d_rm));
        let first = smact_root::Point {
            x: held,
            f: residual(held, &phase),
        };
        let root = smact_root::rtsafe_from(
            |sigma| {
                let (h, ph, d_rm) = eval(sigma);
                last.set((ph, d_rm));
                h
            },
            // h'(sigma) = 1 + cm * dRm/dTg * (sigma_m - sigma_p) >= 1.
            |_| 1.0 + self.phase.cm_c_per_mpa * last.get().1 * (b - a),
            lo,
            hi,
            // From the stress at the old fraction (where the fraction moves
            // little, closer to the root than the previous stress).
            first,
            tol,
            100,
        );
        let phase = if root.converged {
            last.get().0
        } else {
            eval(root.x).1
        };
        StressSolution {
            stress_mpa: root.x,
            phase,
        }
    }

    /// Stress at a temperature and strain on the major loop of `branch`
    /// (the thesis's `Stress_strain_T`), MPa.
    ///
    /// ```
    /// use smact_fiber::{Branch, FiberModel, Material};
    /// let m = FiberModel::new(&Material::thesis_niti()).unwrap();
    /// // Hot enough for pure Austenite even under load: Ep * eps.
    /// let s = m.stress_at_temperature(200.0, 0.005, Branch::Heating);
    /// assert!((s - 300.0).abs() < 1e-3);
    /// ```
    pub fn stress_at_temperature(&self, temperature_c: f64, strain: f64, branch: Branch) -> f64 {
        let start = self.major_start(branch);
        self.solve_stress(&start, temperature_c, strain).stress_mpa
    }

    /// Martensite fraction consistent with the stress at a temperature and
    /// strain on the major loop of `branch` (the thesis's `Rm_T_epsilon`).
    pub fn rm_at_temperature_strain(&self, temperature_c: f64, strain: f64, branch: Branch) -> f64 {
        let start = self.major_start(branch);
        self.solve_stress(&start, temperature_c, strain).phase.rm
    }

    /// Strain at a temperature and stress on the major loop of `branch`
    /// (the thesis's `Strain_stress_T`).
    pub fn strain_at_temperature(
        &self,
        temperature_c: f64,
        stress_mpa: f64,
        branch: Branch,
    ) -> f64 {
        let rm = self.rm_at_temperature_stress(temperature_c, stress_mpa, branch);
        self.mech.strain(stress_mpa, rm)
    }

    /// Martensite fraction on the major loop at a temperature and stress
    /// (the thesis's `Rm_T_sigma`, Eq. 3.9 with Rma = 1, Rmb = 0).
    #[inline]
    pub fn rm_at_temperature_stress(
        &self,
        temperature_c: f64,
        stress_mpa: f64,
        branch: Branch,
    ) -> f64 {
        self.phase
            .major(branch, self.phase.generalised_c(temperature_c, stress_mpa))
    }

    /// A state that follows the major curve of `branch` for any temperature.
    fn major_start(&self, branch: Branch) -> FiberState {
        let far = match branch {
            Branch::Heating => -1.0e6,
            Branch::Cooling => 1.0e6,
        };
        let mut s = self.state_on_major(far, branch);
        s.mem = MechMemory::fresh(0.0);
        s
    }

    /// Tension of the fiber, N (stress times cross-section).
    #[inline]
    pub fn tension_n(&self, stress_mpa: f64) -> f64 {
        stress_mpa * self.area_mm2
    }
}
