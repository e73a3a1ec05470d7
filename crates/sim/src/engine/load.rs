//! The loads an actuator works against, in one place: what each load kind
//! is (its force at a stroke, its stiffness for the dynamics' step bound,
//! what an external force does to it), how it is compiled from the
//! scenario, and which equilibrium solves it (the dead weight and spring in
//! [`super::force`], the antagonistic pair in [`super::pair`]). A new load
//! kind is a variant here and its equilibrium in a file of its own.

use super::{SimState, Simulator};
use crate::error::SimError;
use crate::scenario::{LoadConfig, ResolvedActuator};

#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Load {
    /// `F(x) = f0 + max(0, p - k*x)`.
    Force { f0: f64, p: f64, k: f64 },
    /// Antagonistic pair: strokes sum to `total`; the bias actuator is
    /// assembled at stroke `bias0`.
    Pair { total: f64, bias0: f64 },
}

impl Load {
    #[inline]
    pub(super) fn force(&self, x: f64) -> f64 {
        match *self {
            Load::Force { f0, p, k } => f0 + (p - k * x).max(0.0),
            Load::Pair { .. } => 0.0,
        }
    }

    /// The load with an external force `ext` (N, extending) added to its
    /// constant part (itself when `ext` is 0, so a scheduled run computes
    /// exactly what it did before external forces existed).
    #[inline]
    pub(super) fn with_external(self, ext: f64) -> Load {
        match self {
            Load::Force { f0, p, k } if ext != 0.0 => Load::Force { f0: f0 + ext, p, k },
            other => other,
        }
    }
}

impl Load {
    /// The load of the scenario's `[load]` table and the field named in its
    /// errors; an antagonist's bias actuator is resolved and appended to
    /// `actuators` (after the driven one).
    pub(super) fn compile(
        config: &LoadConfig,
        actuators: &mut Vec<ResolvedActuator>,
    ) -> Result<(Load, &'static str), SimError> {
        let compiled = match config {
            LoadConfig::None => (
                Load::Force {
                    f0: 0.0,
                    p: 0.0,
                    k: 0.0,
                },
                "load",
            ),
            LoadConfig::ConstantForce { force_n } => (
                Load::Force {
                    f0: *force_n,
                    p: 0.0,
                    k: 0.0,
                },
                "load.force_n",
            ),
            LoadConfig::Spring {
                stiffness_n_per_mm,
                preload_n,
                force_n,
            } => (
                Load::Force {
                    f0: *force_n,
                    p: *preload_n,
                    k: *stiffness_n_per_mm,
                },
                "load.preload_n",
            ),
            LoadConfig::Antagonist {
                actuator,
                prestretch_mm,
                bias_stroke_mm,
            } => {
                let bias = actuator.resolve("load.actuator")?;
                for (a, x, field) in [
                    (&actuators[0], *prestretch_mm, "load.prestretch_mm"),
                    (&bias, *bias_stroke_mm, "load.bias_stroke_mm"),
                ] {
                    let eps = a.model.geometry.strain(x);
                    if eps > a.max_strain {
                        return Err(SimError::invalid(
                            field,
                            x,
                            format!(
                                "stretches the fibers of {} to a strain of {eps:.4}, beyond its max_fiber_strain {}",
                                a.field, a.max_strain
                            ),
                        ));
                    }
                }
                actuators.push(bias);
                (
                    Load::Pair {
                        total: prestretch_mm + bias_stroke_mm,
                        bias0: *bias_stroke_mm,
                    },
                    "load.prestretch_mm",
                )
            }
        };
        Ok(compiled)
    }

    /// The load's own stiffness, N/mm: the largest `-dF/dx` of its force
    /// (the spring rate; the pair's stiffness is its actuators').
    pub(super) fn stiffness_n_per_mm(&self) -> f64 {
        match *self {
            Load::Force { k, .. } => k,
            Load::Pair { .. } => 0.0,
        }
    }

    /// Checks the caller's inputs that act on the load: a bias current only
    /// for a pair, an external force only for a single actuator and at
    /// least `-load.force_n`.
    pub(super) fn check_inputs(&self, inputs: &super::Inputs) -> Result<(), SimError> {
        match *self {
            Load::Force { f0, .. } => {
                if inputs.bias_current_a != 0.0 {
                    return Err(SimError::invalid(
                        "bias_current_a",
                        inputs.bias_current_a,
                        "must be 0: the scenario has no bias actuator (its load is not an antagonist)",
                    ));
                }
                check_external_force(inputs.external_force_n, f0)?;
            }
            Load::Pair { .. } => {
                if inputs.external_force_n != 0.0 {
                    return Err(SimError::invalid(
                        "external_force_n",
                        inputs.external_force_n,
                        "must be 0: an antagonistic pair takes no external force (its quasi-static \
                         equilibrium assumes the two actuators hold each other alone)",
                    ));
                }
            }
        }
        Ok(())
    }
}

/// The rule of an external force `ext` (N, extending) on a load of constant
/// force `load_force_n`: finite, at least `-load_force_n` (the load may pull,
/// never push) and at most [`crate::MAX_LOAD_NUMBER`] (beyond some 1e169 N
/// the load's force overflowed in the equilibrium and the actuator was
/// reported slack). Every front end's one check (the simulator's inputs,
/// the FMU's input and its initial value).
///
/// ```
/// assert!(smact_sim::check_external_force(-3.0, 3.0).is_ok());
/// assert!(smact_sim::check_external_force(-3.5, 3.0).is_err());
/// assert!(smact_sim::check_external_force(1e200, 3.0).is_err());
/// ```
pub fn check_external_force(ext: f64, load_force_n: f64) -> Result<(), SimError> {
    let most = crate::scenario::MAX_LOAD_NUMBER;
    if ext.is_finite() && ext >= -load_force_n && ext <= most {
        return Ok(());
    }
    Err(SimError::invalid(
        "external_force_n",
        ext,
        format!(
            "must be a finite force of at least {} N (minus the load's constant force: the load \
             may pull, never push) and at most {most:.0e} N (the largest load smact takes)",
            smact_fiber::range::show(0.0 - load_force_n)
        ),
    ))
}

impl Simulator {
    /// Puts the load on the unloaded state at t = 0 and finds the first
    /// equilibrium (the force load on the driven actuator; the pair's
    /// pre-stretch, assembly and letting go).
    pub(super) fn load_at_start(&self, s: &mut SimState) -> Result<(), SimError> {
        match self.load {
            // The first equilibrium, with nothing to hold.
            Load::Force { .. } => self.equilibrium(s, self.load, false, 0.0)?,
            Load::Pair { total, bias0 } => {
                // The driven actuator was stretched to the pre-stretch in cold
                // Martensite (its fibers remember it); the bias one is at its
                // assembly stroke; then both let go into equilibrium.
                let x0 = total - bias0;
                for (a, x) in [(0, x0), (1, bias0)] {
                    let h = &self.hot[a];
                    let st = &mut s.actuators[a];
                    h.model
                        .fiber
                        .settle_strain_adiabatic(&mut st.fiber, h.model.geometry.strain(x));
                }
                let (a, b) = (s.actuators[0].fiber, s.actuators[1].fiber);
                let (x, solved) = self.pair_equilibrium(&a, &b, total, x0, &mut s.slope, 0.0)?;
                self.commit_pair(s, x, total, solved);
            }
        }
        Ok(())
    }

    /// The quasi-static equilibrium of the step just heated, committed to
    /// `s` (`may_hold`: the previous equilibrium was against the same load).
    #[inline]
    pub(super) fn equilibrium(
        &self,
        s: &mut SimState,
        load: Load,
        may_hold: bool,
        t1: f64,
    ) -> Result<(), SimError> {
        match load {
            Load::Force { .. } => {
                // In place: a copy of the actuator's state (136 bytes) was a
                // library `memcpy` call per step.
                self.force_equilibrium(&mut s.actuators[0], may_hold, &mut s.slope, t1, load)?;
            }
            Load::Pair { total, .. } => {
                if !self.hold_if_phase_unchanged(s, 2) {
                    let (a, b) = (s.actuators[0].fiber, s.actuators[1].fiber);
                    let x_old = s.actuators[0].stroke_mm;
                    let (x, solved) =
                        self.pair_equilibrium(&a, &b, total, x_old, &mut s.slope, t1)?;
                    self.commit_pair(s, x, total, solved);
                }
            }
        }
        Ok(())
    }

    /// The driven actuator's equilibrium stroke at the state's temperatures
    /// (not committed), mm.
    pub(super) fn equilibrium_stroke(&self, s: &mut SimState) -> Result<f64, SimError> {
        Ok(match self.load {
            Load::Force { .. } => {
                let mut a = s.actuators[0];
                self.force_equilibrium(&mut a, false, &mut s.slope, 0.0, self.load)?;
                a.stroke_mm
            }
            Load::Pair { total, .. } => {
                let (a, b) = (s.actuators[0].fiber, s.actuators[1].fiber);
                let x0 = s.actuators[0].stroke_mm;
                self.pair_equilibrium(&a, &b, total, x0, &mut s.slope, 0.0)?
                    .0
            }
        })
    }

    /// Settles the fibers at driven stroke `x` (no time passes) and returns
    /// the net force extending the driven actuator, N (the dynamics' force).
    #[inline]
    pub(super) fn settle_at(&self, s: &mut SimState, x: f64, load: Load) -> f64 {
        match load {
            Load::Force { .. } => {
                let h = &self.hot[0];
                let a = &mut s.actuators[0];
                h.model
                    .fiber
                    .settle_strain_adiabatic(&mut a.fiber, h.model.geometry.strain(x));
                a.stroke_mm = x;
                a.force_n = h.model.force_n(x, a.fiber.stress_mpa);
                load.force(x) - a.force_n
            }
            Load::Pair { total, .. } => {
                self.commit_pair(s, x, total, None);
                s.actuators[1].force_n - s.actuators[0].force_n
            }
        }
    }
}
