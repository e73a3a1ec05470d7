//! Martensite fraction versus temperature and stress: Ikuta's variable
//! sublayer model (thesis Eq. 3.4-3.9, corrected per MODEL-NOTES errata 1-2)
//! with switching between major and minor hysteresis loops (Section 3.1).
//!
//! On the major loop,
//! `Rm = Rma / (1 + exp(km*(T - T0m - cm*sigma))) + Rmb` with
//! `T0m = (Ms+Mf)/2`, `km = kappa/(Ms-Mf)` on cooling and
//! `T0m = (As+Af)/2`, `km = kappa/(Af-As)` on heating. Stress enters only
//! through the *generalised temperature* `Tg = T - cm*sigma`.
//!
//! ## Minor loops, made continuous
//! The thesis switches, at a reversal where the fraction is `r`, to
//! `Rma = r, Rmb = 0` (cooling -> heating) or `Rma = 1-r, Rmb = r`
//! (heating -> cooling). That is continuous only when the reversal lies far
//! from the other branch. We keep the thesis's shapes and their end points
//! (heating goes to 0, cooling goes to 1) but scale each new branch so that it
//! passes through the switching point `(Tg_s, r)`:
//!
//! * heating: `Rm(Tg) = r * f_h(Tg) / f_h(Tg_s)` for `Tg >= Tg_s`,
//! * cooling: `Rm(Tg) = 1 - (1-r) * (1-f_c(Tg)) / (1-f_c(Tg_s))` for `Tg <= Tg_s`,
//!
//! where `f(Tg) = 1/(1+exp(km*(Tg-T0m)))` is the major-loop fraction of each
//! branch. Far from the other branch (`f_h(Tg_s) ~ 1`, `f_c(Tg_s) ~ 0`) these
//! are exactly the thesis's minor loops. A branch is followed only while `Tg`
//! moves further in its direction; a move back is ignored (Rm held) until it
//! exceeds a dead band, when the other branch starts at the current point.
//! So Rm is continuous at every switch and stays in `[0, 1]`.

use crate::material::Material;

/// Direction of the transformation being followed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Branch {
    /// Austenite forming: Rm falls as the generalised temperature rises.
    Heating,
    /// Martensite forming: Rm rises as the generalised temperature falls.
    Cooling,
}

/// Constants of the phase model, precomputed from a [`Material`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhaseModel {
    /// `T0m` on cooling, `(Ms+Mf)/2`, degC.
    pub t0_cool_c: f64,
    /// `km` on cooling, `kappa/(Ms-Mf)`, 1/degC.
    pub k_cool: f64,
    /// `T0m` on heating, `(As+Af)/2`, degC.
    pub t0_heat_c: f64,
    /// `km` on heating, `kappa/(Af-As)`, 1/degC.
    pub k_heat: f64,
    /// Stress coefficient `cm`, degC/MPa.
    pub cm_c_per_mpa: f64,
    /// Dead band on the generalised temperature before a reversal is taken
    /// as a switch of branch, degC (default 0.01).
    pub deadband_c: f64,
}

/// The phase state of a fiber: its Martensite fraction and the branch it is
/// on, anchored at the last switching point. Plain data, `Copy`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhaseState {
    /// Martensite fraction Rm, in [0, 1].
    pub rm: f64,
    /// Branch being followed.
    pub branch: Branch,
    /// Generalised temperature of the last switching point, degC.
    pub anchor_tg_c: f64,
    /// Martensite fraction at the last switching point.
    pub anchor_rm: f64,
    /// Major-loop fraction of the branch at the anchor (`f_h(Tg_s)` on
    /// heating, `1 - f_c(Tg_s)` on cooling): the branch's scale factor.
    anchor_scale: f64,
    /// Furthest generalised temperature reached on this branch, degC.
    pub extreme_tg_c: f64,
}

#[inline]
fn logistic(k: f64, x: f64) -> f64 {
    1.0 / (1.0 + (k * x).exp())
}

impl PhaseModel {
    /// Phase constants of a material.
    pub fn from_material(m: &Material) -> Self {
        PhaseModel {
            t0_cool_c: 0.5 * (m.ms_c + m.mf_c),
            k_cool: m.kappa / (m.ms_c - m.mf_c),
            t0_heat_c: 0.5 * (m.as_c + m.af_c),
            k_heat: m.kappa / (m.af_c - m.as_c),
            cm_c_per_mpa: m.cm_c_per_mpa,
            deadband_c: 0.01,
        }
    }

    /// Generalised temperature `T - cm*sigma`, degC.
    #[inline]
    pub fn generalised_c(&self, temperature_c: f64, stress_mpa: f64) -> f64 {
        temperature_c - self.cm_c_per_mpa * stress_mpa
    }

    /// Eq. 3.9 (corrected) as the thesis prints it, with given `Rma`, `Rmb`.
    ///
    /// ```
    /// use smact_fiber::{Branch, Material, PhaseModel};
    /// let p = PhaseModel::from_material(&Material::thesis_niti());
    /// // At T0m the major loop is half transformed, on either branch.
    /// let half = p.ikuta(p.t0_heat_c, 0.0, Branch::Heating, 1.0, 0.0);
    /// assert!((half - 0.5).abs() < 1e-12);
    /// ```
    pub fn ikuta(&self, temperature_c: f64, stress_mpa: f64, branch: Branch, rma: f64, rmb: f64) -> f64 {
        let tg = self.generalised_c(temperature_c, stress_mpa);
        rma * self.major(branch, tg) + rmb
    }

    /// Major-loop Martensite fraction of a branch at generalised temperature `tg_c`.
    #[inline]
    pub fn major(&self, branch: Branch, tg_c: f64) -> f64 {
        match branch {
            Branch::Heating => logistic(self.k_heat, tg_c - self.t0_heat_c),
            Branch::Cooling => logistic(self.k_cool, tg_c - self.t0_cool_c),
        }
    }

    /// A state at fraction `rm` on `branch`, anchored at generalised
    /// temperature `tg_c` (any start, not only the major loop).
    ///
    /// ```
    /// use smact_fiber::{Branch, Material, PhaseModel};
    /// let p = PhaseModel::from_material(&Material::thesis_niti());
    /// let s = p.state_at(80.0, 0.3, Branch::Heating);
    /// assert_eq!(s.rm, 0.3);
    /// ```
    pub fn state_at(&self, tg_c: f64, rm: f64, branch: Branch) -> PhaseState {
        let rm = rm.clamp(0.0, 1.0);
        let mut s = PhaseState {
            rm,
            branch,
            anchor_tg_c: tg_c,
            anchor_rm: rm,
            anchor_scale: 1.0,
            extreme_tg_c: tg_c,
        };
        s.anchor_scale = self.scale_at(branch, tg_c);
        s
    }

    /// The state on the major loop at `tg_c`: fully Martensite cold
    /// (`Branch::Heating` when `tg_c` is below the heating midpoint) or on
    /// the cooling branch from fully Austenite when hot. Used to start a
    /// fiber "from rest" at a temperature.
    pub fn major_state(&self, tg_c: f64, branch: Branch) -> PhaseState {
        let rm = self.major(branch, tg_c);
        // Anchor at the branch's far end, so the branch is the major curve itself.
        let mut s = self.state_at(tg_c, rm, branch);
        match branch {
            Branch::Heating => {
                s.anchor_rm = 1.0;
                s.anchor_scale = 1.0;
            }
            Branch::Cooling => {
                s.anchor_rm = 0.0;
                s.anchor_scale = 1.0;
            }
        }
        s
    }

    #[inline]
    fn scale_at(&self, branch: Branch, tg_c: f64) -> f64 {
        match branch {
            Branch::Heating => self.major(Branch::Heating, tg_c),
            Branch::Cooling => 1.0 - self.major(Branch::Cooling, tg_c),
        }
    }

    /// Fraction on the state's current branch at `tg_c`, assuming `tg_c` lies
    /// beyond the anchor in the branch's direction.
    #[inline]
    fn on_branch(&self, s: &PhaseState, tg_c: f64) -> f64 {
        match s.branch {
            Branch::Heating => {
                let f = self.major(Branch::Heating, tg_c);
                if s.anchor_scale > 0.0 {
                    (s.anchor_rm * f / s.anchor_scale).min(s.anchor_rm)
                } else {
                    0.0
                }
            }
            Branch::Cooling => {
                let g = 1.0 - self.major(Branch::Cooling, tg_c);
                if s.anchor_scale > 0.0 {
                    (1.0 - (1.0 - s.anchor_rm) * g / s.anchor_scale).max(s.anchor_rm)
                } else {
                    1.0
                }
            }
        }
    }

    /// The state after the generalised temperature moves to `tg_c`.
    /// Pure function of the previous state: callers may evaluate trial
    /// states without committing them.
    ///
    /// ```
    /// use smact_fiber::{Branch, Material, PhaseModel};
    /// let p = PhaseModel::from_material(&Material::thesis_niti());
    /// let cold = p.major_state(20.0, Branch::Heating);
    /// let hot = p.advance(&cold, 150.0);
    /// assert!(hot.rm < 1e-3 && cold.rm > 0.999);
    /// ```
    #[inline]
    pub fn advance(&self, s: &PhaseState, tg_c: f64) -> PhaseState {
        let mut n = *s;
        match s.branch {
            Branch::Heating => {
                if tg_c > s.extreme_tg_c {
                    n.extreme_tg_c = tg_c;
                    n.rm = self.on_branch(s, tg_c);
                } else if tg_c < s.extreme_tg_c - self.deadband_c {
                    n = self.state_at(tg_c, s.rm, Branch::Cooling);
                }
            }
            Branch::Cooling => {
                if tg_c < s.extreme_tg_c {
                    n.extreme_tg_c = tg_c;
                    n.rm = self.on_branch(s, tg_c);
                } else if tg_c > s.extreme_tg_c + self.deadband_c {
                    n = self.state_at(tg_c, s.rm, Branch::Heating);
                }
            }
        }
        n
    }

    /// Derivative of Rm along the current branch with respect to `tg`, at
    /// `tg_c` beyond the extreme (0 inside the held region). Used by Newton
    /// solves of stress-induced Martensite.
    #[inline]
    pub fn slope(&self, s: &PhaseState, tg_c: f64) -> f64 {
        match s.branch {
            Branch::Heating if tg_c > s.extreme_tg_c && s.anchor_scale > 0.0 => {
                let f = self.major(Branch::Heating, tg_c);
                // d f/d tg = -k f (1-f)
                -s.anchor_rm / s.anchor_scale * self.k_heat * f * (1.0 - f)
            }
            Branch::Cooling if tg_c < s.extreme_tg_c && s.anchor_scale > 0.0 => {
                let f = self.major(Branch::Cooling, tg_c);
                // Rm = 1 - (1-r)(1-f)/S ; dRm/dtg = (1-r)/S * df/dtg = -(1-r)/S k f(1-f)
                -(1.0 - s.anchor_rm) / s.anchor_scale * self.k_cool * f * (1.0 - f)
            }
            _ => 0.0,
        }
    }
}
