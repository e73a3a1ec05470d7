//! Martensite fraction versus temperature and stress: Ikuta's variable
//! sublayer model (thesis Eq. 3.4-3.9, corrected per docs/MODEL.md (errata) errata 1-2)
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
    /// Furthest generalised temperature reached on this branch, degC.
    pub extreme_tg_c: f64,
    /// The branch's logistic argument at the anchor (see [`PhaseModel`]);
    /// `-inf` for a branch that is the major curve itself.
    anchor_u: f64,
    /// `1 + exp(-|anchor_u|)`, cached for the branch ratio.
    anchor_num: f64,
}

/// `|x|` beyond which `1 + e^-|x|` is exactly 1 in f64: `e^-37.5` is
/// 5.2e-17, below half an ulp of 1 (2^-53 = 1.1e-16), so the sum rounds to 1.
const SATURATED_U: f64 = 37.5;

#[inline]
fn logistic(k: f64, x: f64) -> f64 {
    1.0 / (1.0 + (k * x).exp())
}

/// Logistic argument of a branch: `u = km*(Tg - T0m)` on heating and
/// `u = -km*(Tg - T0m)` on cooling, so that on both branches the fraction
/// still to transform is `1/(1 + exp(u))` and `u` grows as the branch advances.
#[inline]
fn branch_u(p: &PhaseModel, branch: Branch, tg_c: f64) -> f64 {
    match branch {
        Branch::Heating => p.k_heat * (tg_c - p.t0_heat_c),
        Branch::Cooling => -p.k_cool * (tg_c - p.t0_cool_c),
    }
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
    pub fn ikuta(
        &self,
        temperature_c: f64,
        stress_mpa: f64,
        branch: Branch,
        rma: f64,
        rmb: f64,
    ) -> f64 {
        let tg = self.generalised_c(temperature_c, stress_mpa);
        rma * self.major(branch, tg) + rmb
    }

    /// Major-loop Martensite fraction of a branch at generalised temperature `tg_c`
    /// (Eq. 3.9 with `Rma = 1`, `Rmb = 0`).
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
        let u = branch_u(self, branch, tg_c);
        PhaseState {
            rm,
            branch,
            anchor_tg_c: tg_c,
            anchor_rm: rm,
            extreme_tg_c: tg_c,
            anchor_u: u,
            anchor_num: 1.0 + (-u.abs()).exp(),
        }
    }

    /// The state on the major loop of `branch` at `tg_c`: the branch is the
    /// major curve itself (from fully Martensite when heating, from fully
    /// Austenite when cooling). Used to start a fiber "from rest".
    pub fn major_state(&self, tg_c: f64, branch: Branch) -> PhaseState {
        PhaseState {
            rm: self.major(branch, tg_c),
            branch,
            anchor_tg_c: tg_c,
            anchor_rm: match branch {
                Branch::Heating => 1.0,
                Branch::Cooling => 0.0,
            },
            extreme_tg_c: tg_c,
            anchor_u: f64::NEG_INFINITY,
            anchor_num: 1.0,
        }
    }

    /// `(1 + exp(u_s)) / (1 + exp(u))` for `u >= u_s`: the share of the
    /// anchor's untransformed fraction that is still untransformed at `u`,
    /// computed without overflow for any arguments.
    #[inline]
    fn ratio(s: &PhaseState, u: f64) -> f64 {
        // Below -SATURATED_U, `1 + e^x` rounds to exactly 1: the exponential
        // is skipped with the same bits (the idle fiber far from its
        // transformation, on most quiet steps).
        if s.anchor_u <= 0.0 {
            if u < -SATURATED_U {
                return s.anchor_num;
            }
            s.anchor_num / (1.0 + u.exp())
        } else {
            // (1+e^us)/(1+e^u) = e^(us-u) (1+e^-us)/(1+e^-u)
            let den = if u > SATURATED_U {
                1.0
            } else {
                1.0 + (-u).exp()
            };
            (s.anchor_u - u).exp() * s.anchor_num / den
        }
    }

    /// Fraction on the state's branch at `tg_c` beyond the anchor.
    #[inline]
    fn on_branch(&self, s: &PhaseState, tg_c: f64) -> f64 {
        let r = Self::ratio(s, branch_u(self, s.branch, tg_c)).min(1.0);
        match s.branch {
            Branch::Heating => s.anchor_rm * r,
            Branch::Cooling => 1.0 - (1.0 - s.anchor_rm) * r,
        }
    }

    /// The state after the generalised temperature moves to `tg_c`.
    /// A pure function of the previous state, so callers may evaluate trial
    /// states without committing them. A reversal beyond the dead band
    /// switches branch at the reversal point and follows the new branch
    /// from there, so one large step gives the same result as many small ones.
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
        match s.branch {
            Branch::Heating => {
                if tg_c > s.extreme_tg_c {
                    let mut n = *s;
                    n.extreme_tg_c = tg_c;
                    n.rm = self.on_branch(s, tg_c);
                    n
                } else if tg_c < s.extreme_tg_c - self.deadband_c {
                    let switch =
                        self.state_at(s.extreme_tg_c - self.deadband_c, s.rm, Branch::Cooling);
                    self.advance(&switch, tg_c)
                } else {
                    *s
                }
            }
            Branch::Cooling => {
                if tg_c < s.extreme_tg_c {
                    let mut n = *s;
                    n.extreme_tg_c = tg_c;
                    n.rm = self.on_branch(s, tg_c);
                    n
                } else if tg_c > s.extreme_tg_c + self.deadband_c {
                    let switch =
                        self.state_at(s.extreme_tg_c + self.deadband_c, s.rm, Branch::Heating);
                    self.advance(&switch, tg_c)
                } else {
                    *s
                }
            }
        }
    }

    /// [`PhaseModel::advance`] together with the derivative of the new
    /// fraction with respect to `tg_c` (0 inside the held region; the slope
    /// of the branch it switches to beyond it), both from one exponential:
    /// for Newton iterations that need the phase and its slope at each trial
    /// point (the latent-heat balance, the stress solve of stress-induced
    /// Martensite). The fraction agrees with `advance` to rounding, not bit
    /// for bit.
    #[inline]
    pub fn advance_with_slope(&self, s: &PhaseState, tg_c: f64) -> (PhaseState, f64) {
        let switch = match s.branch {
            Branch::Heating if tg_c > s.extreme_tg_c => None,
            Branch::Cooling if tg_c < s.extreme_tg_c => None,
            Branch::Heating if tg_c < s.extreme_tg_c - self.deadband_c => {
                Some(self.state_at(s.extreme_tg_c - self.deadband_c, s.rm, Branch::Cooling))
            }
            Branch::Cooling if tg_c > s.extreme_tg_c + self.deadband_c => {
                Some(self.state_at(s.extreme_tg_c + self.deadband_c, s.rm, Branch::Heating))
            }
            _ => return (*s, 0.0),
        };
        if let Some(sw) = switch {
            return self.advance_with_slope(&sw, tg_c);
        }
        let (rm, d) = self.on_branch_with_slope(s, tg_c);
        let mut n = *s;
        n.extreme_tg_c = tg_c;
        n.rm = rm;
        (n, d)
    }

    /// The fraction at `tg_c` on the state's own branch and its slope
    /// dRm/dTg, for `tg_c` beyond the furthest point in the branch's
    /// direction (no switch, no hold): the on-branch part of
    /// [`PhaseModel::advance_with_slope`], one exponential.
    #[inline]
    pub fn on_branch_with_slope(&self, s: &PhaseState, tg_c: f64) -> (f64, f64) {
        let u = branch_u(self, s.branch, tg_c);
        // r = (1 + e^us)/(1 + e^u) and the sigmoid 1/(1 + e^-u) from one
        // exponential; for us > 0, e^-u = e^-us * e^(us - u) with
        // e^-us = anchor_num - 1.
        let (r, sig) = if s.anchor_u <= 0.0 {
            let e = u.exp();
            let inv = 1.0 / (1.0 + e);
            let sig = if e.is_finite() { e * inv } else { 1.0 };
            (s.anchor_num * inv, sig)
        } else {
            let x = (s.anchor_u - u).exp();
            let inv = 1.0 / (1.0 + (s.anchor_num - 1.0) * x);
            (x * s.anchor_num * inv, inv)
        };
        let r = r.min(1.0);
        match s.branch {
            Branch::Heating => (s.anchor_rm * r, -s.anchor_rm * self.k_heat * r * sig),
            Branch::Cooling => (
                1.0 - (1.0 - s.anchor_rm) * r,
                -(1.0 - s.anchor_rm) * self.k_cool * r * sig,
            ),
        }
    }

    /// dRm/dTg on the state's branch at its furthest point, the point the
    /// fraction was last advanced to, from the stored fraction alone (no
    /// exponential: the sigmoid follows from the branch ratio). A predictor
    /// for iterations that continue the branch; exact to rounding for a
    /// state that [`PhaseModel::advance`] left on its branch.
    #[inline]
    pub fn slope_at_extreme(&self, s: &PhaseState) -> f64 {
        // Share still to transform at the anchor, now, and the branch's k.
        let (share, left, k) = match s.branch {
            Branch::Heating => (s.anchor_rm, s.rm, self.k_heat),
            Branch::Cooling => (1.0 - s.anchor_rm, 1.0 - s.rm, self.k_cool),
        };
        if share <= 0.0 {
            return 0.0;
        }
        // f = 1/(1 + e^u) = r/(1 + e^us), and 1 + e^us = num for us <= 0,
        // num/(num - 1) otherwise; dRm/dTg = -k * left * (1 - f).
        let r = left / share;
        let f = if s.anchor_u <= 0.0 {
            r / s.anchor_num
        } else {
            r * (s.anchor_num - 1.0) / s.anchor_num
        };
        -k * left * (1.0 - f)
    }
}

#[cfg(test)]
mod saturation_tests {
    use super::SATURATED_U;

    #[test]
    fn one_plus_a_saturated_exponential_is_exactly_one() {
        // The skip in `ratio` relies on this: beyond the threshold the sum
        // is 1 to the bit, so skipping the exponential changes nothing.
        for u in [SATURATED_U, 37.6, 40.0, 100.0, 745.0, 1e300, f64::INFINITY] {
            assert_eq!(1.0 + (-u).exp(), 1.0, "u = {u}");
        }
        // And the threshold is not far beyond where the sum stops being 1
        // (e^-36 = 2.3e-16 > 2^-53), so little is left on the table.
        assert!(1.0 + (-36.0f64).exp() > 1.0);
    }
}

#[cfg(test)]
mod slope_tests {
    use super::{Branch, PhaseModel, PhaseState};
    use crate::Material;

    /// States on both branches: the major curves and minor loops anchored
    /// below and above the branch's centre (`anchor_u` of either sign).
    fn states(p: &PhaseModel) -> Vec<PhaseState> {
        let mut v = vec![
            p.major_state(p.t0_heat_c - 30.0, Branch::Heating),
            p.major_state(p.t0_cool_c + 30.0, Branch::Cooling),
        ];
        for (rm, dt) in [(0.2, -3.0), (0.7, 4.0), (0.5, 0.0)] {
            v.push(p.state_at(p.t0_heat_c + dt, rm, Branch::Heating));
            v.push(p.state_at(p.t0_cool_c + dt, rm, Branch::Cooling));
        }
        v
    }

    #[test]
    fn advance_with_slope_is_the_derivative_of_advance() {
        for material in [
            Material::thesis_niti(),
            Material::preset("flexinol-lt-100um").unwrap(),
        ] {
            let p = PhaseModel::from_material(&material);
            let k = p.k_heat.max(p.k_cool);
            // Central difference step, degC. Its truncation error is
            // h^2/6 |Rm'''| and |Rm'''| <= k^3 for the logistic branches
            // (k^3 times the third derivative of the logistic, at most 1/8),
            // its rounding error ~2e-16/h: with h = 1e-5 both are far below
            // the tolerance k^3 h^2 + 1e-10.
            let h = 1e-5;
            let tol = k.powi(3) * h * h + 1e-10;
            let mut checked = 0;
            for s in states(&p) {
                // Kinks of advance in tg: the extreme (the held region's
                // edge) and the switch points a dead band beyond it.
                let kinks = [
                    s.extreme_tg_c,
                    s.extreme_tg_c - p.deadband_c,
                    s.extreme_tg_c + p.deadband_c,
                ];
                for i in 0..=400 {
                    let tg = s.extreme_tg_c - 40.0 + 0.2 * i as f64;
                    if kinks.iter().any(|&c| (tg - c).abs() < 4.0 * h) {
                        continue;
                    }
                    let (n, d) = p.advance_with_slope(&s, tg);
                    let plain = p.advance(&s, tg);
                    assert!(
                        (n.rm - plain.rm).abs() <= 4.0 * f64::EPSILON,
                        "{}: rm {} vs {} at {tg}",
                        material.name,
                        n.rm,
                        plain.rm
                    );
                    assert_eq!(n.branch, plain.branch);
                    let fd = (p.advance(&s, tg + h).rm - p.advance(&s, tg - h).rm) / (2.0 * h);
                    assert!(
                        (d - fd).abs() <= tol,
                        "{}: slope {d} vs central difference {fd} at tg {tg} from {s:?}",
                        material.name
                    );
                    if d != 0.0 {
                        checked += 1;
                    }
                }
            }
            // The grid must reach the transforming parts, not only held ones.
            assert!(
                checked > 500,
                "{}: {checked} transforming points",
                material.name
            );
        }
    }
}
