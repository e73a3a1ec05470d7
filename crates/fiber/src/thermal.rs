//! Electro-thermal model of one fiber: Joule heating against natural
//! convection (thesis Eq. 3.1-3.3).
//!
//! `dT/dt = C*i^2 - a*(T - T_inf)` with `i` the current in this fiber.
//! For a current that is constant over a step of length `dt` the solution is
//! exact: `T(t+dt) = T_ss + (T(t) - T_ss)*exp(-a*dt)`, with the steady state
//! `T_ss = T_inf + C*i^2/a` (Eq. 3.2 for piecewise-constant `i`). No Euler
//! error, whatever the step.

use crate::error::FiberError;
use crate::material::Material;

/// Thermal constants of one fiber (Eq. 3.3).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThermalModel {
    /// Dissipation C = R/(rho*Cp*V), degC/(A^2 s).
    pub c: f64,
    /// Capacitance a = h*A/(rho*Cp*V), 1/s (the inverse time constant).
    pub a: f64,
    /// Ambient temperature T_inf, degC.
    pub ambient_c: f64,
}

impl ThermalModel {
    /// Thermal constants from the material: the fitted values when the
    /// material gives them, otherwise Eq. 3.3 per unit length of fiber,
    /// `C = R'/(rho*Cp*s)`, `a = h*pi*d/(rho*Cp*s)`.
    ///
    /// ```
    /// let t = smact_fiber::ThermalModel::from_material(&smact_fiber::Material::thesis_niti());
    /// // Appendix A: 118/(6500*553*7.854e-9) = 4180, 59*pi*1e-4/(6500*553*7.854e-9) = 0.657.
    /// assert!((t.c - 4180.0).abs() < 5.0 && (t.a - 0.657).abs() < 1e-3);
    /// ```
    pub fn from_material(m: &Material) -> Self {
        let (c_phys, a_phys) = Self::physical_constants(m);
        ThermalModel {
            c: m.thermal_c_c_per_a2s.unwrap_or(c_phys),
            a: m.thermal_a_per_s.unwrap_or(a_phys),
            ambient_c: m.ambient_c,
        }
    }

    /// Eq. 3.3 computed from the physical parameters alone, `(C, a)`.
    pub fn physical_constants(m: &Material) -> (f64, f64) {
        let d_m = m.diameter_mm * 1e-3;
        let area_m2 = std::f64::consts::PI * d_m * d_m / 4.0;
        let heat_capacity_per_m = m.density_kg_m3 * m.specific_heat_j_kg_c * area_m2; // J/(degC m)
        let c = m.resistance_ohm_per_m / heat_capacity_per_m;
        let a = m.convection_w_m2_c * std::f64::consts::PI * d_m / heat_capacity_per_m;
        (c, a)
    }

    /// Steady-state temperature for a constant fiber current, degC.
    #[inline]
    pub fn steady_state_c(&self, current_a: f64) -> f64 {
        self.ambient_c + self.c * current_a * current_a / self.a
    }

    /// Temperature after `dt_s` seconds at constant current `current_a`,
    /// starting from `temperature_c` (exact solution of Eq. 3.1).
    ///
    /// ```
    /// let t = smact_fiber::ThermalModel { c: 2120.0, a: 2.0, ambient_c: 25.0 };
    /// let after = t.step(25.0, 0.5, 100.0); // long enough to settle
    /// assert!((after - t.steady_state_c(0.5)).abs() < 1e-9);
    /// ```
    #[inline]
    pub fn step(&self, temperature_c: f64, current_a: f64, dt_s: f64) -> f64 {
        let t_ss = self.steady_state_c(current_a);
        t_ss + (temperature_c - t_ss) * (-self.a * dt_s).exp()
    }

    /// Like [`ThermalModel::step`] with `exp(-a*dt)` precomputed by the caller
    /// (see [`ThermalModel::decay`]), for fixed-step loops.
    #[inline]
    pub fn step_with_decay(&self, temperature_c: f64, current_a: f64, decay: f64) -> f64 {
        let t_ss = self.steady_state_c(current_a);
        t_ss + (temperature_c - t_ss) * decay
    }

    /// `exp(-a*dt)`, the factor by which the distance to steady state shrinks in one step.
    #[inline]
    pub fn decay(&self, dt_s: f64) -> f64 {
        (-self.a * dt_s).exp()
    }

    /// Temperature `t_s` seconds after the start of one current pulse of
    /// `current_a` lasting `width_s`, from `start_c` (Eq. 3.2 in closed form:
    /// heating during the pulse, free cooling after it), degC.
    ///
    /// ```
    /// let t = smact_fiber::ThermalModel { c: 4180.0, a: 0.657, ambient_c: 25.0 };
    /// assert_eq!(t.after_pulse(25.0, 1.1, 0.05, 0.03), t.step(25.0, 1.1, 0.03));
    /// let peak = t.step(25.0, 1.1, 0.05);
    /// assert_eq!(t.after_pulse(25.0, 1.1, 0.05, 0.2), t.step(peak, 0.0, 0.15));
    /// ```
    #[inline]
    pub fn after_pulse(&self, start_c: f64, current_a: f64, width_s: f64, t_s: f64) -> f64 {
        let on = t_s.min(width_s).max(0.0);
        let end_of_pulse = self.step(start_c, current_a, on);
        self.step(end_of_pulse, 0.0, (t_s - on).max(0.0))
    }

    /// The constant current whose steady state is `temperature_c`, A.
    ///
    /// ```
    /// let t = smact_fiber::ThermalModel { c: 2120.0, a: 2.0, ambient_c: 25.0 };
    /// let i = t.current_for_c(100.0).unwrap();
    /// assert!((t.steady_state_c(i) - 100.0).abs() < 1e-9);
    /// ```
    pub fn current_for_c(&self, temperature_c: f64) -> Result<f64, FiberError> {
        if !temperature_c.is_finite() || temperature_c < self.ambient_c {
            return Err(FiberError::Unreachable {
                what: format!("steady temperature {temperature_c} C"),
                detail: format!(
                    "no current holds a fiber below ambient ({} C)",
                    self.ambient_c
                ),
            });
        }
        Ok(((temperature_c - self.ambient_c) * self.a / self.c).sqrt())
    }

    /// Time for the fiber to go from `from_c` to `to_c` at constant current,
    /// s; `None` when the target is never reached (it lies beyond the steady state).
    ///
    /// ```
    /// let t = smact_fiber::ThermalModel { c: 2120.0, a: 2.0, ambient_c: 25.0 };
    /// let dt = t.time_to_reach(25.0, 87.5, 0.65).unwrap();
    /// assert!((t.step(25.0, 0.65, dt) - 87.5).abs() < 1e-9);
    /// ```
    pub fn time_to_reach(&self, from_c: f64, to_c: f64, current_a: f64) -> Option<f64> {
        let t_ss = self.steady_state_c(current_a);
        if from_c == to_c {
            return Some(0.0);
        }
        // The share of the way to the steady state, q = (to - from)/(T_ss - from);
        // t = -ln(1 - q)/a, with ln_1p so a huge current (q ~ 1e-20) stays accurate.
        let q = (to_c - from_c) / (t_ss - from_c);
        if q > 0.0 && q < 1.0 {
            Some(-(-q).ln_1p() / self.a)
        } else {
            None
        }
    }

    /// Time constant 1/a, s.
    pub fn time_constant_s(&self) -> f64 {
        1.0 / self.a
    }
}
