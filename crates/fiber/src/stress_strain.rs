//! Stress-strain relations of the two phases and of their mixture
//! (thesis Eq. 3.10-3.15, with erratum 3 of docs/MODEL.md (errata)), and the spring
//! effect that gives a fiber mechanical memory.
//!
//! * Austenite, Eq. 3.10: `sigma_p = Ep*eps`.
//! * Martensite, Eq. 3.11 (corrected): elastic `Em*eps` up to `eps_y`, then
//!   detwinning with slope `Et` up to `eps_d`, then detwinned Martensite with
//!   slope `Ed`: `Em*eps_y + Et*(eps_d - eps_y) + Ed*(eps - eps_d)`.
//! * Mixture, Eq. 3.12-3.13: `sigma = (1-Rm)*sigma_p + Rm*sigma_m`, and its
//!   exact inverse Eq. 3.14.
//! * Spring effect, Eq. 3.15: unloading from a turning point `(eps0, sigma0)`
//!   follows the slope `k = Rm*km + (1-Rm)*Ep` and reloading follows it back.
//!
//! ## The transformation-strain law (`strain_model = "transformation"`)
//! For real wire (docs/MODEL-wire.md), after the 1D reduction of the
//! Lagoudas family of models (Lagoudas, Hartl, Chemisky, Machado, Popov 2012,
//! Int. J. Plasticity 32-33, Eq. for `H_cur`):
//!
//! * elastic strain of the mixture in series (Reuss): `sigma * J(Rm)`,
//!   `J = (1-Rm)/Ep + Rm/Em`;
//! * plus `Rm * h`, where `h` is the mean transformation strain carried by the
//!   Martensite present. Martensite that forms at stress `sigma` carries
//!   `H(sigma) = H_sat*(1 - exp(-sigma/sigma_t))` (0 for `sigma <= 0`);
//!   loading beyond it reorients (detwins) all of it up to `H(sigma)`;
//!   Martensite that reverts to Austenite takes its share with it.
//!
//! So on loading `eps = sigma*J + Rm*H(sigma)` (the loading curve), and below
//! the stress at which `H` reached the remembered `h`, unloading and reloading
//! are elastic: `eps = sigma*J + Rm*h` (this law's spring effect). Under a
//! constant stress the strain is `sigma*J + Rm*H(sigma)` whatever the history,
//! so a dead-loaded fiber follows the isobaric loop exactly.
//!
//! Choices where the thesis is silent (see docs/MODEL.md):
//! * negative strain (compression) is treated as linear elastic in both phases;
//!   a wire cannot push, so actuator models treat a slack fiber as carrying no force;
//! * the spring-effect line applies to the Martensite sublayer only, which
//!   gives exactly Eq. 3.15 for the mixture, since Austenite unloads along `Ep`
//!   anyway; it never rises above the loading curve, so a fiber unloaded from
//!   inside the elastic range unloads elastically.

use crate::material::{Material, StrainLaw};

/// Moduli and strains of the stress-strain model, from a [`Material`]. MPa.
///
/// Made by [`StressStrain::from_material`], which also derives the stresses
/// at the thesis law's knots from these fields; the fields are public for
/// reading: to change one, change the material and make a new model (a
/// debug build checks the knots against the fields).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StressStrain {
    /// Austenite modulus Ep, MPa.
    pub ep: f64,
    /// Martensite elastic modulus Em, MPa.
    pub em: f64,
    /// Detwinning modulus Et, MPa.
    pub et: f64,
    /// Detwinned modulus Ed, MPa.
    pub ed: f64,
    /// Yield strain eps_y.
    pub eps_y: f64,
    /// End-of-detwinning strain eps_d.
    pub eps_d: f64,
    /// Martensite spring constant km, MPa.
    pub km: f64,
    /// Which law the methods evaluate.
    pub law: StrainLaw,
    /// Saturated transformation strain H_sat (transformation law).
    pub h_sat: f64,
    /// Saturation stress scale sigma_t, MPa (transformation law).
    pub sigma_t: f64,
    /// The thesis law's pure-phase stresses at the knots `eps_y` and `eps_d`
    /// (Austenite `Ep*eps`, Martensite Eq. 3.11), derived from the fields
    /// above by [`StressStrain::from_material`] so that the strain's piece
    /// tests need no evaluation of the Martensite curve; the same bits as
    /// evaluating them. MPa.
    knots: Knots,
}

/// Stresses of the pure phases at the thesis law's knots, MPa.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Knots {
    austenite_y: f64,
    martensite_y: f64,
    austenite_d: f64,
    martensite_d: f64,
}

/// Mechanical memory of a fiber: for the thesis law the largest strain
/// reached since the Martensite it holds was formed (the turning point of the
/// spring effect); for the transformation law the mean transformation strain
/// the Martensite carries.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MechMemory {
    /// Strain of the last turning point `eps0` (thesis law).
    pub eps_max: f64,
    /// Mean transformation strain `h` of the Martensite present
    /// (transformation law; 0 for self-accommodated Martensite).
    pub eps_t: f64,
}

impl MechMemory {
    /// A fiber that has not been loaded beyond `eps` (thesis law), whose
    /// Martensite carries no transformation strain (transformation law).
    pub fn fresh(eps: f64) -> Self {
        MechMemory {
            eps_max: eps.max(0.0),
            eps_t: 0.0,
        }
    }
}

/// Mean transformation strain after the fraction went from `rm_old` to
/// `rm_new`: new Martensite carries `h_new`, reverted Martensite takes its
/// share (the mean is unchanged when the fraction falls).
#[inline]
fn blend_eps_t(eps_t: f64, rm_old: f64, rm_new: f64, h_new: f64) -> f64 {
    if rm_new > rm_old {
        (rm_old * eps_t + (rm_new - rm_old) * h_new) / rm_new
    } else {
        eps_t
    }
}

impl StressStrain {
    /// The stress-strain constants of a material.
    pub fn from_material(m: &Material) -> Self {
        let mut ss = StressStrain {
            ep: m.ep_mpa,
            em: m.em_mpa,
            et: m.et_mpa,
            ed: m.ed_mpa,
            eps_y: m.eps_yield,
            eps_d: m.eps_detwin,
            km: m.spring_km_mpa,
            law: m.strain_model,
            h_sat: m.transformation_strain.unwrap_or(0.0),
            sigma_t: m.transformation_stress_mpa.unwrap_or(1.0),
            knots: Knots::default(),
        };
        ss.knots = ss.knots_from_fields();
        ss
    }

    /// The knots' pure-phase stresses from the public fields.
    fn knots_from_fields(&self) -> Knots {
        Knots {
            austenite_y: self.ep * self.eps_y,
            martensite_y: self.martensite(self.eps_y),
            austenite_d: self.ep * self.eps_d,
            martensite_d: self.martensite(self.eps_d),
        }
    }

    /// Transformation strain of Martensite formed (or reoriented) at
    /// `sigma`, `H_sat*(1 - exp(-sigma/sigma_t))`, 0 for compression
    /// (transformation law).
    #[inline]
    pub fn transformation_strain(&self, sigma: f64) -> f64 {
        let x = sigma / self.sigma_t;
        if x > 1.0 {
            // 1 - e^-x >= 0.63 does not cancel: exp is as accurate as expm1
            // here (an ulp or two) and cheaper.
            self.h_sat * (1.0 - (-x).exp())
        } else if sigma > 0.0 {
            -self.h_sat * (-x).exp_m1()
        } else {
            0.0
        }
    }

    /// Elastic compliance of the mixture in series, `(1-Rm)/Ep + Rm/Em`, 1/MPa.
    #[inline]
    pub fn compliance(&self, rm: f64) -> f64 {
        (1.0 - rm) / self.ep + rm / self.em
    }

    /// Stress at which `H` reaches `h` (infinite at or beyond saturation), MPa.
    #[inline]
    fn stress_for_transformation_strain(&self, h: f64) -> f64 {
        if h <= 0.0 {
            0.0
        } else if h >= self.h_sat {
            f64::INFINITY
        } else {
            -self.sigma_t * (-h / self.h_sat).ln_1p()
        }
    }

    /// Transformation law: stress on the loading curve at strain `eps`, the
    /// root of `sigma*J + Rm*H(sigma) = eps` (increasing and concave in
    /// sigma; Newton converges monotonically after its first step).
    fn transformation_stress(&self, eps: f64, rm: f64) -> f64 {
        let j = self.compliance(rm);
        if eps <= 0.0 || rm <= 0.0 {
            return eps / j;
        }
        let rh = rm * self.h_sat;
        // Root between the fully saturated line and the elastic line.
        let mut sigma = eps / j;
        for _ in 0..100 {
            let e = (-sigma / self.sigma_t).exp();
            let f = sigma * j + rh * (1.0 - e) - eps;
            let df = j + rh * e / self.sigma_t;
            let next = (sigma - f / df).max(0.0);
            if (next - sigma).abs() <= 1e-15 * sigma.abs().max(1e-300) {
                return next;
            }
            sigma = next;
        }
        sigma
    }

    /// Memory at a turning point: the fiber loaded to strain `eps` at fraction
    /// `rm` on the loading curve (the start of the spring effect).
    pub fn turning_memory(&self, eps: f64, rm: f64) -> MechMemory {
        match self.law {
            StrainLaw::ThesisMixture => MechMemory::fresh(eps),
            StrainLaw::Transformation => MechMemory {
                eps_max: eps.max(0.0),
                eps_t: self.transformation_strain(self.stress(eps, rm)),
            },
        }
    }

    /// Memory after a settle: the fraction went from `rm_old` to `rm_new`,
    /// the strain from `eps_old` to `eps_new`, at stress `sigma`. Thesis law:
    /// the Martensite that reverted forgets its share of the distance to the
    /// turning point, and a new maximum strain becomes the turning point.
    /// Transformation law: new Martensite carries `H(sigma)`, reverted
    /// Martensite takes its share away, loading beyond `h` reorients all.
    #[inline]
    pub fn update_memory(
        &self,
        mem: MechMemory,
        eps_old: f64,
        rm_old: f64,
        rm_new: f64,
        eps_new: f64,
        sigma: f64,
    ) -> MechMemory {
        let mut m = self.blend_memory(mem, eps_old, rm_old, rm_new, sigma);
        match self.law {
            StrainLaw::ThesisMixture => {
                if eps_new > m.eps_max {
                    m.eps_max = eps_new;
                }
            }
            StrainLaw::Transformation => {
                let h = self.transformation_strain(sigma);
                if h > m.eps_t {
                    m.eps_t = h;
                }
                m.eps_max = m.eps_max.max(eps_new);
            }
        }
        m
    }

    /// One settle at an imposed stress: the strain and the new memory after
    /// the fraction went from `rm_old` to `rm_new` at stress `sigma` (the
    /// same as [`StressStrain::blend_memory`], [`StressStrain::strain_mem`]
    /// and [`StressStrain::update_memory`] in turn, with `H(sigma)` computed
    /// once).
    #[inline]
    pub fn settle_at_stress(
        &self,
        mem: MechMemory,
        eps_old: f64,
        rm_old: f64,
        rm_new: f64,
        sigma: f64,
    ) -> (f64, MechMemory) {
        match self.law {
            StrainLaw::ThesisMixture => {
                let blended = self.blend_memory(mem, eps_old, rm_old, rm_new, sigma);
                let strain = self.strain_mem(sigma, rm_new, blended);
                (
                    strain,
                    self.update_memory(mem, eps_old, rm_old, rm_new, strain, sigma),
                )
            }
            StrainLaw::Transformation => {
                let h = self.transformation_strain(sigma);
                let mut m = mem;
                m.eps_t = blend_eps_t(mem.eps_t, rm_old, rm_new, h);
                // Elastic while H(sigma) stays below the memory, else on the
                // loading curve, where H(sigma) is the new memory.
                let eps_t = m.eps_t.max(h);
                let strain = sigma * self.compliance(rm_new) + rm_new * eps_t;
                m.eps_t = eps_t;
                m.eps_max = m.eps_max.max(strain);
                (strain, m)
            }
        }
    }

    /// The part of [`StressStrain::update_memory`] that follows the change of
    /// fraction alone (before the strain is known).
    #[inline]
    pub fn blend_memory(
        &self,
        mem: MechMemory,
        eps_old: f64,
        rm_old: f64,
        rm_new: f64,
        sigma: f64,
    ) -> MechMemory {
        match self.law {
            StrainLaw::ThesisMixture => {
                if rm_new < rm_old && mem.eps_max > eps_old {
                    let keep = if rm_old > 0.0 { rm_new / rm_old } else { 0.0 };
                    MechMemory {
                        eps_max: eps_old + (mem.eps_max - eps_old) * keep,
                        eps_t: mem.eps_t,
                    }
                } else {
                    mem
                }
            }
            StrainLaw::Transformation => {
                if rm_new > rm_old {
                    MechMemory {
                        eps_max: mem.eps_max,
                        eps_t: blend_eps_t(
                            mem.eps_t,
                            rm_old,
                            rm_new,
                            self.transformation_strain(sigma),
                        ),
                    }
                } else {
                    mem
                }
            }
        }
    }

    /// The lowest and highest stress any fraction and memory can give at
    /// strain `eps`, MPa: the bracket of self-consistent stress solves.
    #[inline]
    pub fn stress_bounds(&self, eps: f64, mem: MechMemory) -> (f64, f64) {
        match self.law {
            StrainLaw::ThesisMixture => {
                let a = self.stress_mem(eps, 0.0, mem);
                let b = self.stress_mem(eps, 1.0, mem);
                if a < b { (a, b) } else { (b, a) }
            }
            StrainLaw::Transformation => {
                let hi = eps * self.ep;
                let lo = (eps - self.h_sat.max(mem.eps_t)) * self.em;
                (lo.min(hi), hi.max(lo))
            }
        }
    }

    /// Stress of pure Martensite on its loading curve, Eq. 3.11 (corrected), MPa.
    #[inline]
    pub fn martensite(&self, eps: f64) -> f64 {
        if eps < self.eps_y {
            self.em * eps
        } else if eps < self.eps_d {
            self.em * self.eps_y + self.et * (eps - self.eps_y)
        } else {
            self.em * self.eps_y
                + self.et * (self.eps_d - self.eps_y)
                + self.ed * (eps - self.eps_d)
        }
    }

    /// Stress of the mixture on the loading curve, Eq. 3.13, MPa.
    ///
    /// ```
    /// let ss = smact_fiber::StressStrain::from_material(&smact_fiber::Material::thesis_niti());
    /// assert_eq!(ss.stress(0.01, 0.0), 600.0); // Austenite: 60000 MPa * 1 %
    /// ```
    #[inline]
    pub fn stress(&self, eps: f64, rm: f64) -> f64 {
        match self.law {
            StrainLaw::ThesisMixture => mix(self.ep * eps, self.martensite(eps), rm),
            StrainLaw::Transformation => self.transformation_stress(eps, rm),
        }
    }

    /// Strain on the loading curve for a stress, Eq. 3.14 (exact inverse of
    /// [`StressStrain::stress`]).
    ///
    /// ```
    /// let ss = smact_fiber::StressStrain::from_material(&smact_fiber::Material::thesis_niti());
    /// let eps = ss.strain(400.0, 0.7);
    /// assert!((ss.stress(eps, 0.7) - 400.0).abs() < 1e-9);
    /// ```
    #[inline]
    pub fn strain(&self, sigma: f64, rm: f64) -> f64 {
        if self.law == StrainLaw::Transformation {
            return sigma * self.compliance(rm) + rm * self.transformation_strain(sigma);
        }
        // The loading curve's stresses at the knots: `stress(eps_y, rm)` and
        // `stress(eps_d, rm)`, from the stored pure-phase stresses.
        let k = &self.knots;
        debug_assert_eq!(
            *k,
            self.knots_from_fields(),
            "a field changed after from_material"
        );
        if sigma < mix(k.austenite_y, k.martensite_y, rm) {
            sigma / mix(self.ep, self.em, rm)
        } else if sigma < mix(k.austenite_d, k.martensite_d, rm) {
            (sigma + rm * (self.et - self.em) * self.eps_y) / mix(self.ep, self.et, rm)
        } else {
            (sigma + rm * ((self.et - self.em) * self.eps_y + (self.ed - self.et) * self.eps_d))
                / mix(self.ep, self.ed, rm)
        }
    }

    /// Spring constant of a mixture, Eq. 3.15, MPa.
    #[inline]
    pub fn spring_constant(&self, rm: f64) -> f64 {
        match self.law {
            StrainLaw::ThesisMixture => rm * self.km + (1.0 - rm) * self.ep,
            StrainLaw::Transformation => 1.0 / self.compliance(rm),
        }
    }

    /// Martensite stress below the turning point `eps_max`: the spring-effect
    /// line from the loading curve at `eps_max`, never above the loading curve.
    #[inline]
    fn martensite_unloading(&self, eps: f64, eps_max: f64) -> f64 {
        let line = self.martensite(eps_max) - self.km * (eps_max - eps);
        line.min(self.martensite(eps))
    }

    /// Stress with mechanical memory: the loading curve at or beyond the
    /// turning point, the spring-effect line (Eq. 3.15) below it. MPa.
    ///
    /// ```
    /// use smact_fiber::{Material, MechMemory, StressStrain};
    /// let ss = StressStrain::from_material(&Material::thesis_niti());
    /// let mem = MechMemory::fresh(0.04);
    /// // Unloading pure Martensite from 4 % follows the 37000 MPa spring line.
    /// let drop = ss.stress_mem(0.04, 1.0, mem) - ss.stress_mem(0.039, 1.0, mem);
    /// assert!((drop - 37.0).abs() < 1e-9);
    /// ```
    #[inline]
    pub fn stress_mem(&self, eps: f64, rm: f64, mem: MechMemory) -> f64 {
        if self.law == StrainLaw::Transformation {
            // Elastic below the stress at which H reached the memory h.
            let j = self.compliance(rm);
            let elastic = (eps - rm * mem.eps_t) / j;
            if elastic <= self.stress_for_transformation_strain(mem.eps_t) {
                return elastic;
            }
            return self.transformation_stress(eps, rm);
        }
        let (austenite, martensite) = self.mixture_ends(eps, mem);
        mix(austenite, martensite, rm)
    }

    /// The thesis law's stresses of pure Austenite and pure Martensite at
    /// `eps` with memory `mem` (the Martensite on its loading curve at or
    /// beyond the turning point, on the spring-effect line below it), MPa:
    /// the mixture's stress is linear between them in Rm, and
    /// [`StressStrain::stress_mem`] is `(1 - Rm)*a + Rm*b` of these two
    /// numbers exactly, so a solve over Rm at one strain computes them once.
    /// Meaningful for the thesis law only.
    ///
    /// ```
    /// use smact_fiber::{Material, MechMemory, StressStrain};
    /// let ss = StressStrain::from_material(&Material::thesis_niti());
    /// let mem = MechMemory::fresh(0.04);
    /// let (a, b) = ss.mixture_ends(0.03, mem);
    /// assert_eq!(a, ss.stress_mem(0.03, 0.0, mem));
    /// assert_eq!(b, ss.stress_mem(0.03, 1.0, mem));
    /// assert_eq!((1.0 - 0.3) * a + 0.3 * b, ss.stress_mem(0.03, 0.3, mem));
    /// ```
    #[inline]
    pub fn mixture_ends(&self, eps: f64, mem: MechMemory) -> (f64, f64) {
        let martensite = if eps >= mem.eps_max {
            self.martensite(eps)
        } else {
            self.martensite_unloading(eps, mem.eps_max)
        };
        (self.ep * eps, martensite)
    }

    /// Strain with mechanical memory for a stress: exact inverse of
    /// [`StressStrain::stress_mem`] (piecewise linear and increasing).
    pub fn strain_mem(&self, sigma: f64, rm: f64, mem: MechMemory) -> f64 {
        if self.law == StrainLaw::Transformation {
            if sigma <= self.stress_for_transformation_strain(mem.eps_t) {
                return sigma * self.compliance(rm) + rm * mem.eps_t;
            }
            return self.strain(sigma, rm);
        }
        // The Martensite stress at the turning point, once for the turn test,
        // the spring line and its crossing.
        let top = self.martensite(mem.eps_max);
        let sigma_turn = mix(self.ep * mem.eps_max, top, rm);
        if sigma >= sigma_turn || mem.eps_max <= 0.0 {
            return self.strain(sigma, rm);
        }
        if self.et <= self.km && self.ed <= self.km {
            // Usual case (the thesis's alloy): below the turning point the
            // Martensite part is the spring line down to where it meets the
            // elastic loading curve, and elastic below that. Both pieces are
            // linear, so each inverts in closed form.
            let on_line = (sigma - rm * (top - self.km * mem.eps_max))
                / ((1.0 - rm) * self.ep + rm * self.km);
            if on_line >= self.crossing_below(top, mem.eps_max) {
                return on_line;
            }
            return sigma / ((1.0 - rm) * self.ep + rm * self.em);
        }
        // Below the turning point the curve is linear between consecutive
        // breakpoints (and below the first one), so each piece inverts exactly.
        let crossing = self.crossing_below(top, mem.eps_max);
        let mut pts = [crossing, self.eps_y, self.eps_d, mem.eps_max];
        pts.sort_by(|a, b| a.total_cmp(b));
        let mut lo: Option<f64> = None;
        for &hi in pts.iter().filter(|&&e| e <= mem.eps_max) {
            if lo.is_some_and(|lo| hi <= lo) {
                continue;
            }
            let hi_sigma = self.stress_mem(hi, rm, mem);
            if sigma <= hi_sigma {
                let lo_eps = lo.unwrap_or(hi - 1.0);
                let slope = (hi_sigma - self.stress_mem(lo_eps, rm, mem)) / (hi - lo_eps);
                return hi - (hi_sigma - sigma) / slope;
            }
            lo = Some(hi);
        }
        self.strain(sigma, rm)
    }

    /// Strain below which the spring-effect line from `eps_max` would rise
    /// above the Martensite loading curve (where the unloading rejoins it).
    /// `top` is `martensite(eps_max)`.
    #[inline]
    fn crossing_below(&self, top: f64, eps_max: f64) -> f64 {
        // Solve top - km*(eps_max - e) = martensite(e) on each loading segment.
        // The loading curve is steeper than km only on the elastic segment when
        // Em > km; on the others, the line stays below.
        if self.em > self.km {
            // Below eps_y the loading curve is Em*e; the line meets it here
            // (at eps_max itself when eps_max is still elastic).
            let e = (top - self.km * eps_max) / (self.em - self.km);
            // max/min, not clamp: never a panic, even for a compressive eps_max.
            return e.max(0.0).min(self.eps_y.min(eps_max));
        }
        0.0
    }

    /// Residual strain after releasing the load from `(eps0)` at fraction `rm`
    /// (the thesis's `Plastic_strain_stress`): where [`StressStrain::stress_mem`] is zero.
    ///
    /// ```
    /// use smact_fiber::{Material, StressStrain};
    /// let ss = StressStrain::from_material(&Material::thesis_niti());
    /// // Pure Austenite remembers nothing.
    /// assert!(ss.residual_strain(0.03, 0.0).abs() < 1e-12);
    /// ```
    pub fn residual_strain(&self, eps0: f64, rm: f64) -> f64 {
        self.strain_mem(0.0, rm, self.turning_memory(eps0, rm))
            .max(0.0)
    }
}

/// The mixture `(1-Rm)*a + Rm*b` of two moduli, written so that pure
/// Martensite (`Rm = 1`) gives exactly `b` and pure Austenite exactly `a`,
/// whatever the other modulus (`a - (a-b)*Rm` leaves a rounding error of
/// the order of `a`'s last digit at `Rm = 1`).
#[inline]
pub(crate) fn mix(a: f64, b: f64, rm: f64) -> f64 {
    (1.0 - rm) * a + rm * b
}

#[cfg(test)]
mod knot_tests {
    use super::StressStrain;
    use crate::material::{Material, PRESET_NAMES, StrainLaw};

    /// The stored knot stresses are the public loading curve's own, to the
    /// bit (the strain's piece tests read them instead of evaluating the
    /// curve): `stress(eps, 0)` is pure Austenite's and `stress(eps, 1)` pure
    /// Martensite's, since `mix(a, b, 0) = a` and `mix(a, b, 1) = b` exactly;
    /// and the strain is continuous across each knot: at the knot's stress
    /// both neighbouring pieces give the knot's strain.
    #[test]
    fn knot_stresses_are_the_curve_and_the_strain_is_continuous_there() {
        let mut materials = vec![Material::thesis_niti()];
        materials.extend(PRESET_NAMES.iter().map(|n| Material::preset(n).unwrap()));
        for m in materials {
            let ss = StressStrain::from_material(&m);
            if ss.law != StrainLaw::ThesisMixture {
                continue;
            }
            let k = ss.knots;
            assert_eq!(k.austenite_y.to_bits(), ss.stress(ss.eps_y, 0.0).to_bits());
            assert_eq!(k.martensite_y.to_bits(), ss.stress(ss.eps_y, 1.0).to_bits());
            assert_eq!(k.austenite_d.to_bits(), ss.stress(ss.eps_d, 0.0).to_bits());
            assert_eq!(k.martensite_d.to_bits(), ss.stress(ss.eps_d, 1.0).to_bits());
            for rm in [0.0, 0.3, 0.7, 1.0] {
                for knot in [ss.eps_y, ss.eps_d] {
                    let sigma = ss.stress(knot, rm);
                    // Just below and at the knot's stress: the two pieces
                    // meet there, so both strains are the knot's, to a few
                    // ulps of the strain (one division and a product each).
                    for s in [sigma * (1.0 - 1e-15), sigma] {
                        let eps = ss.strain(s, rm);
                        assert!(
                            (eps - knot).abs() <= 1e-14 * knot,
                            "rm {rm} knot {knot}: {eps}"
                        );
                    }
                }
            }
        }
    }
}
