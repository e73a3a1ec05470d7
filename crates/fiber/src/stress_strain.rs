//! Stress-strain relations of the two phases and of their mixture
//! (thesis Eq. 3.10-3.15, with erratum 3 of MODEL-NOTES), and the spring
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
//! Choices where the thesis is silent (see docs/MODEL.md):
//! * negative strain (compression) is treated as linear elastic in both phases;
//!   a wire cannot push, so actuator models treat a slack fiber as carrying no force;
//! * the spring-effect line applies to the Martensite sublayer only, which
//!   gives exactly Eq. 3.15 for the mixture, since Austenite unloads along `Ep`
//!   anyway; it never rises above the loading curve, so a fiber unloaded from
//!   inside the elastic range unloads elastically.

use crate::material::Material;

/// Moduli and strains of the stress-strain model, from a [`Material`]. MPa.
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
}

/// Mechanical memory of a fiber: the largest strain reached since the
/// Martensite it holds was formed (the turning point of the spring effect).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MechMemory {
    /// Strain of the last turning point `eps0`.
    pub eps_max: f64,
}

impl MechMemory {
    /// A fiber that has not been loaded beyond `eps`.
    pub fn fresh(eps: f64) -> Self {
        MechMemory {
            eps_max: eps.max(0.0),
        }
    }
}

impl StressStrain {
    /// The stress-strain constants of a material.
    pub fn from_material(m: &Material) -> Self {
        StressStrain {
            ep: m.ep_mpa,
            em: m.em_mpa,
            et: m.et_mpa,
            ed: m.ed_mpa,
            eps_y: m.eps_yield,
            eps_d: m.eps_detwin,
            km: m.spring_km_mpa,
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
        (1.0 - rm) * self.ep * eps + rm * self.martensite(eps)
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
        let sigma_y = self.stress(self.eps_y, rm);
        if sigma < sigma_y {
            sigma / (self.ep - (self.ep - self.em) * rm)
        } else if sigma < self.stress(self.eps_d, rm) {
            (sigma + rm * (self.et - self.em) * self.eps_y) / (self.ep - (self.ep - self.et) * rm)
        } else {
            (sigma + rm * ((self.et - self.em) * self.eps_y + (self.ed - self.et) * self.eps_d))
                / (self.ep - (self.ep - self.ed) * rm)
        }
    }

    /// Spring constant of a mixture, Eq. 3.15, MPa.
    #[inline]
    pub fn spring_constant(&self, rm: f64) -> f64 {
        rm * self.km + (1.0 - rm) * self.ep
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
    /// let mem = MechMemory { eps_max: 0.04 };
    /// // Unloading pure Martensite from 4 % follows the 37000 MPa spring line.
    /// let drop = ss.stress_mem(0.04, 1.0, mem) - ss.stress_mem(0.039, 1.0, mem);
    /// assert!((drop - 37.0).abs() < 1e-9);
    /// ```
    #[inline]
    pub fn stress_mem(&self, eps: f64, rm: f64, mem: MechMemory) -> f64 {
        if eps >= mem.eps_max {
            self.stress(eps, rm)
        } else {
            (1.0 - rm) * self.ep * eps + rm * self.martensite_unloading(eps, mem.eps_max)
        }
    }

    /// Strain with mechanical memory for a stress: exact inverse of
    /// [`StressStrain::stress_mem`] (piecewise linear and increasing).
    pub fn strain_mem(&self, sigma: f64, rm: f64, mem: MechMemory) -> f64 {
        let sigma_turn = self.stress(mem.eps_max, rm);
        if sigma >= sigma_turn || mem.eps_max <= 0.0 {
            return self.strain(sigma, rm);
        }
        if self.et <= self.km && self.ed <= self.km {
            // Usual case (the thesis's alloy): below the turning point the
            // Martensite part is the spring line down to where it meets the
            // elastic loading curve, and elastic below that. Both pieces are
            // linear, so each inverts in closed form.
            let top = self.martensite(mem.eps_max);
            let on_line = (sigma - rm * (top - self.km * mem.eps_max))
                / ((1.0 - rm) * self.ep + rm * self.km);
            if on_line >= self.unloading_crossing(mem.eps_max) {
                return on_line;
            }
            return sigma / ((1.0 - rm) * self.ep + rm * self.em);
        }
        // Below the turning point the curve is linear between consecutive
        // breakpoints (and below the first one), so each piece inverts exactly.
        let crossing = self.unloading_crossing(mem.eps_max);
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
    fn unloading_crossing(&self, eps_max: f64) -> f64 {
        let top = self.martensite(eps_max);
        // Solve top - km*(eps_max - e) = martensite(e) on each loading segment.
        // The loading curve is steeper than km only on the elastic segment when
        // Em > km; on the others, the line stays below.
        if self.em > self.km {
            // Below eps_y the loading curve is Em*e; the line meets it here
            // (at eps_max itself when eps_max is still elastic).
            let e = (top - self.km * eps_max) / (self.em - self.km);
            return e.clamp(0.0, self.eps_y.min(eps_max));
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
        self.strain_mem(0.0, rm, MechMemory { eps_max: eps0 })
            .max(0.0)
    }
}
