//! Electro-thermal model of one fiber: Joule heating against heat loss
//! (thesis Eq. 3.1-3.3), with the real-wire extensions of docs/MODEL-wire.md.
//!
//! Per unit length, `rho*cp*A dT/dt = i^2 R'(Rm) - q(T)`, i.e.
//! `dT/dt = C(Rm)*i^2 - L(T)` with `C(Rm) = R'(Rm)/(rho*cp*A)` and the loss
//! rate `L(T) = q(T)/(rho*cp*A)` in degC/s.
//!
//! * **Linear loss** (the thesis; a constant film coefficient and no
//!   radiation): `L = a*(T - T_inf)`. For a current that is constant over a
//!   step the solution is exact: `T(t+dt) = T_ss + (T(t) - T_ss)*exp(-a*dt)`,
//!   `T_ss = T_inf + C*i^2/a` (Eq. 3.2 for piecewise-constant `i`), whatever
//!   the step.
//! * **Non-linear loss**: natural convection around a horizontal cylinder in
//!   air (Churchill and Chu 1975), forced air across it (Churchill and
//!   Bernstein 1977), a liquid film coefficient, each with optional grey-body
//!   radiation `eps*sigma_SB*pi*d*(T^4 - T_inf^4)`. Air properties are taken
//!   at the film temperature `(T + T_inf)/2`. The step is an exponential
//!   Rosenbrock step (exact on the loss linearised at the start of each
//!   sub-step, second order otherwise) on sub-steps that move the temperature
//!   by at most [`MAX_SUBSTEP_C`]; exact for a constant film coefficient
//!   without radiation. A test bounds its error against a fine RK4 reference.
//! * **Resistance** follows the phase when the material gives resistivities:
//!   `R'(Rm)` is linear in `Rm`, so `C(Rm) = C_A + (C_M - C_A)*Rm`.
//! * **Latent heat** is not in this module: it couples temperature and phase,
//!   and [`crate::FiberModel`] applies it as an energy balance on each step
//!   (`latent_c`, the temperature equivalent `L/cp` of a full transformation).
//!
//! This module is the one home of the thermal physics: the fiber, the
//! actuator, the simulator and the datasheet all step through it.

use crate::error::FiberError;
use crate::material::{CoolingModel, Material};

/// Stefan-Boltzmann constant, W/(m^2 K^4).
pub const STEFAN_BOLTZMANN: f64 = 5.670_374_419e-8;
const KELVIN: f64 = 273.15;
/// 4-point Gauss-Legendre nodes and weights on [-1, 1] (exact to degree 7).
const GL4: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
    (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
];
const GRAVITY_M_S2: f64 = 9.806_65;
/// Largest temperature change of one sub-step of the non-linear step, degC.
pub const MAX_SUBSTEP_C: f64 = 1.0;

/// Dry air at 1 atm, fitted to Incropera & DeWitt, Table A.4, 250-600 K:
/// `k` a quadratic through 300, 400 and 600 K (0.0263, 0.0338, 0.0469
/// W/(m K); within 0.6 % of the table from 250 to 600 K),
/// `nu = 1.589e-5*(T/300)^(7/4)` m^2/s (within 2 %), `Pr = 0.70`. The forms
/// are chosen so that the film coefficient needs one logarithm and one
/// exponential.
mod air {
    pub const K_300: f64 = 0.0263;
    pub const K_EXP: f64 = 0.85;
    /// Thermal conductivity (W/(m K)) and its derivative at `t_k` kelvin.
    #[inline]
    pub fn conductivity(t_k: f64) -> (f64, f64) {
        // k = 0.0263 + b (T-300) + c (T-300)^2 through (400, 0.0338), (600, 0.0469):
        // 100 b + 1e4 c = 0.0075, 300 b + 9e4 c = 0.0206 -> c = -3.0e-8, b = 7.8e-5.
        const B: f64 = 7.8e-5;
        const C: f64 = -3.0e-8;
        let x = t_k - 300.0;
        (K_300 + x * (B + C * x), B + 2.0 * C * x)
    }
    pub const NU_300: f64 = 1.589e-5;
    pub const NU_EXP: f64 = 1.75;
    pub const PR: f64 = 0.70;
}

/// The film-coefficient law of a non-linear loss.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Film {
    /// Free convection in still air (Churchill-Chu).
    NaturalAir,
    /// Air across the wire at a speed, m/s (Churchill-Bernstein).
    ForcedAir {
        /// Air speed, m/s.
        speed_m_s: f64,
    },
    /// A constant film coefficient (a liquid, or a given h with radiation).
    Constant {
        /// Film coefficient, W/(m^2 degC).
        h_w_m2_c: f64,
    },
}

/// A non-linear heat loss: film law, geometry and radiation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Convection {
    /// How the film coefficient is found.
    pub film: Film,
    /// Wire diameter, m.
    pub diameter_m: f64,
    /// `pi*d/(rho*cp*A)`: converts a flux per area (W/m^2) to degC/s.
    pub perimeter_per_capacity: f64,
    /// Surface emissivity for radiation, 0 to 1.
    pub emissivity: f64,
    /// `g*d^3*Pr/(300 K * nu_300^2)`: Rayleigh number per degC at a film
    /// temperature of 300 K, 1/degC (natural convection).
    pub ra_coef: f64,
}

impl Convection {
    /// A non-linear loss of a wire of diameter `diameter_m` whose heat
    /// capacity per metre is `capacity_j_per_m_c`.
    pub fn new(film: Film, diameter_m: f64, capacity_j_per_m_c: f64, emissivity: f64) -> Self {
        Convection {
            film,
            diameter_m,
            perimeter_per_capacity: std::f64::consts::PI * diameter_m / capacity_j_per_m_c,
            emissivity,
            ra_coef: GRAVITY_M_S2 * diameter_m.powi(3) * air::PR
                / (300.0 * air::NU_300 * air::NU_300),
        }
    }
}

impl Convection {
    /// Film coefficient h (W/(m^2 degC)) at wire temperature `t_c` in
    /// `ambient_c`, and `dT * dh/dT` (the part of the loss derivative that
    /// comes from h moving with the temperature).
    #[inline]
    pub fn film_coefficient(&self, t_c: f64, ambient_c: f64) -> (f64, f64) {
        let d = self.diameter_m;
        let dt = t_c - ambient_c;
        let film_k = 0.5 * (t_c + ambient_c) + KELVIN;
        match self.film {
            Film::Constant { h_w_m2_c } => (h_w_m2_c, 0.0),
            Film::NaturalAir => {
                // u = T_film/300 K; nu ~ u^(7/4) (see `air`), so
                // Ra = ra_coef*|dT|*u^(-9/2) and
                // Ra^(1/6) = (ra_coef*|dT|)^(1/6) * u^(-3/4): one logarithm
                // and one exponential, with the square roots of u beside
                // them rather than before them.
                let inv_film = 1.0 / film_k;
                let u = film_k * (1.0 / 300.0);
                let (k, dk_dt) = air::conductivity(film_k);
                let su = u.sqrt();
                let u34 = 1.0 / (su * su.sqrt());
                let r6 = ((self.ra_coef * dt.abs()).ln() * (1.0 / 6.0)).exp() * u34; // 0 when dT = 0
                let cc = churchill_chu_coefficient();
                let s = 0.60 + cc * r6;
                let nu_num = s * s;
                let inv_d = 1.0 / d;
                let h = nu_num * k * inv_d;
                // dT * d(ln Ra)/dT = 1 - (9/2) dT / (2 T_film).
                let dlnra = 1.0 - 2.25 * dt * inv_film;
                let dnu = s * cc * r6 * (1.0 / 3.0) * dlnra;
                // dk/dT of the wire temperature is half dk/dT_film.
                let dk = 0.5 * dk_dt * dt;
                (h, (dnu * k + nu_num * dk) * inv_d)
            }
            Film::ForcedAir { speed_m_s } => {
                let x = (film_k / 300.0).ln();
                let k = air::K_300 * (air::K_EXP * x).exp();
                let nu = air::NU_300 * (air::NU_EXP * x).exp();
                let re = speed_m_s * d / nu;
                let pr13 = air::PR.cbrt();
                let denom = (1.0 + (0.4 / air::PR).powf(2.0 / 3.0)).powf(0.25);
                let q = (re / 282_000.0).powf(0.625);
                let core = 0.62 * re.sqrt() * pr13 / denom;
                let nu_num = 0.3 + core * (1.0 + q).powf(0.8);
                let h = nu_num * k / d;
                // d(Nu)/d(ln Re), d(ln Re)/dT = -n_nu/(2 T_film).
                let dnu_dlnre = (nu_num - 0.3) * (0.5 + 0.8 * 0.625 * q / (1.0 + q));
                let dlnre = -air::NU_EXP / (2.0 * film_k);
                let dk = k * air::K_EXP / (2.0 * film_k);
                (h, dt * (dnu_dlnre * dlnre * k + nu_num * dk) / d)
            }
        }
    }

    /// Loss rate `L(T)` (degC/s) and its derivative `dL/dT` (1/s).
    #[inline]
    pub fn loss(&self, t_c: f64, ambient_c: f64) -> (f64, f64) {
        let (h, dh_dt) = self.film_coefficient(t_c, ambient_c);
        let dt = t_c - ambient_c;
        let p = self.perimeter_per_capacity;
        let mut l = p * h * dt;
        let mut dl = p * (h + dh_dt);
        if self.emissivity > 0.0 {
            let (tk, ak) = (t_c + KELVIN, ambient_c + KELVIN);
            let r = self.emissivity * STEFAN_BOLTZMANN * p;
            l += r * (tk * tk * tk * tk - ak * ak * ak * ak);
            dl += 4.0 * r * tk * tk * tk;
        }
        (l, dl)
    }
}

/// `expm1(x)/x` for `|x| <= 1/32`, the small arguments of a thermal
/// sub-step: the Taylor series to `x^7/8!` (the first term left out,
/// `|x|^8/9!`, is below 3e-18 of the result, under half an ulp), evaluated
/// by Estrin's scheme (a short dependency chain).
#[inline]
fn expm1_over_x_small(x: f64) -> f64 {
    const C: [f64; 8] = [
        1.0,
        1.0 / 2.0,
        1.0 / 6.0,
        1.0 / 24.0,
        1.0 / 120.0,
        1.0 / 720.0,
        1.0 / 5040.0,
        1.0 / 40320.0,
    ];
    let x2 = x * x;
    let x4 = x2 * x2;
    let lo = (C[0] + C[1] * x) + (C[2] + C[3] * x) * x2;
    let hi = (C[4] + C[5] * x) + (C[6] + C[7] * x) * x2;
    lo + hi * x4
}

/// Largest `|x|` for [`expm1_over_x_small`].
const EXPM1_SERIES_MAX: f64 = 1.0 / 32.0;

/// `0.387 / [1 + (0.559/Pr)^(9/16)]^(8/27)` of the Churchill-Chu correlation.
#[inline]
fn churchill_chu_coefficient() -> f64 {
    // For Pr = 0.70: 0.559/0.7 = 0.79857; ^(9/16) = 0.88105; 1.88105^(8/27) = 1.20609.
    0.387 / 1.206_09
}

/// How the fiber loses heat.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum HeatLoss {
    /// `L = a*(T - T_inf)`: exact steps.
    Linear,
    /// Temperature-dependent convection and/or radiation.
    Nonlinear(Convection),
}

/// Constants of a fixed-length thermal step, precomputed by
/// [`ThermalModel::prepare`] for fixed-step loops.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepConstants {
    /// Step length, s.
    pub dt_s: f64,
    /// `exp(-a*dt)` of the linear loss.
    pub decay: f64,
}

/// Thermal constants of one fiber (Eq. 3.3 and the real-wire extensions).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThermalModel {
    /// Dissipation C = R'/(rho*Cp*A) in Austenite (or of the one resistance), degC/(A^2 s).
    pub c: f64,
    /// Linear loss rate a = h*pi*d/(rho*Cp*A), 1/s (the inverse time
    /// constant). For a non-linear loss, its small-signal value at ambient.
    pub a: f64,
    /// Ambient temperature T_inf, degC.
    pub ambient_c: f64,
    /// Dissipation in Martensite, degC/(A^2 s) (equal to `c` for one resistance).
    pub c_martensite: f64,
    /// How heat leaves the fiber.
    pub loss: HeatLoss,
    /// Latent heat as a temperature, `L/cp`, degC per unit of Martensite
    /// fraction transformed (0: none, as in the thesis).
    pub latent_c: f64,
}

impl ThermalModel {
    /// The thesis's model with constant `c` and `a` (linear loss, no latent
    /// heat, one resistance).
    ///
    /// ```
    /// let t = smact_fiber::ThermalModel::linear(2120.0, 2.0, 25.0);
    /// assert_eq!(t.steady_state_c(0.0), 25.0);
    /// ```
    pub const fn linear(c: f64, a: f64, ambient_c: f64) -> Self {
        ThermalModel {
            c,
            a,
            ambient_c,
            c_martensite: c,
            loss: HeatLoss::Linear,
            latent_c: 0.0,
        }
    }

    /// Thermal constants from the material: the fitted values when the
    /// material gives them, otherwise Eq. 3.3 per unit length of fiber,
    /// `C = R'/(rho*Cp*s)`, `a = h*pi*d/(rho*Cp*s)`, and the cooling law of
    /// its `[cooling]` table.
    ///
    /// ```
    /// let t = smact_fiber::ThermalModel::from_material(&smact_fiber::Material::thesis_niti());
    /// // Appendix A: 118/(6500*553*7.854e-9) = 4180, 59*pi*1e-4/(6500*553*7.854e-9) = 0.657.
    /// assert!((t.c - 4180.0).abs() < 5.0 && (t.a - 0.657).abs() < 1e-3);
    /// ```
    pub fn from_material(m: &Material) -> Self {
        let (c_phys, a_phys) = Self::physical_constants(m);
        let cap = Self::heat_capacity_per_m(m);
        let c = m.thermal_c_c_per_a2s.unwrap_or(c_phys);
        let c_martensite = match m.thermal_c_c_per_a2s {
            Some(c) => c,
            None => m.resistance_martensite_ohm_per_m() / cap,
        };
        // A constant film without radiation (the thesis, a liquid) and any
        // fitted a are linear: every step exact. Otherwise the film law.
        let film = Self::film_of(m);
        let linear = m.thermal_a_per_s.is_some()
            || (matches!(film, Film::Constant { .. }) && m.cooling.emissivity == 0.0);
        let loss = if linear {
            HeatLoss::Linear
        } else {
            HeatLoss::Nonlinear(Convection::new(
                film,
                m.diameter_mm * 1e-3,
                cap,
                m.cooling.emissivity,
            ))
        };
        ThermalModel {
            c,
            // The physical a is the constant film's rate, or the small-signal
            // rate of a temperature-dependent loss.
            a: m.thermal_a_per_s.unwrap_or(a_phys),
            ambient_c: m.ambient_c,
            c_martensite,
            loss,
            latent_c: Self::latent_of(m),
        }
    }

    /// The film law of a material's `[cooling]` table.
    fn film_of(m: &Material) -> Film {
        match m.cooling.model {
            CoolingModel::Constant => Film::Constant {
                h_w_m2_c: m.convection_w_m2_c.unwrap_or(0.0),
            },
            CoolingModel::Liquid => Film::Constant {
                h_w_m2_c: m.cooling.liquid_h_w_m2_c.unwrap_or(1000.0),
            },
            CoolingModel::NaturalAir => Film::NaturalAir,
            CoolingModel::ForcedAir => Film::ForcedAir {
                speed_m_s: m.cooling.air_speed_m_s.unwrap_or(1.0),
            },
        }
    }

    /// The same model with the dissipation C set to `c` (the Martensite
    /// value keeps its ratio to it): an override of fitted constants.
    pub fn with_dissipation(mut self, c: f64) -> Self {
        self.c_martensite = if self.c_martensite == self.c {
            c
        } else {
            self.c_martensite * c / self.c
        };
        self.c = c;
        self
    }

    /// The same model with a linear loss of rate `a` (1/s) in place of its
    /// own loss law: an override of fitted constants (the thesis's Eq. 3.1).
    pub fn with_linear_loss(mut self, a: f64) -> Self {
        self.a = a;
        self.loss = HeatLoss::Linear;
        self
    }

    fn latent_of(m: &Material) -> f64 {
        m.latent_heat_j_per_g * 1000.0 / m.specific_heat_j_kg_c
    }

    /// Heat capacity per metre of fiber, `rho*cp*A`, J/(degC m).
    pub fn heat_capacity_per_m(m: &Material) -> f64 {
        let d_m = m.diameter_mm * 1e-3;
        let area_m2 = std::f64::consts::PI * d_m * d_m / 4.0;
        m.density_kg_m3 * m.specific_heat_j_kg_c * area_m2
    }

    /// Eq. 3.3 computed from the physical parameters alone, `(C, a)`: C in
    /// Austenite, and a from the constant film coefficient; for a
    /// temperature-dependent loss (natural or forced air, radiation), the
    /// small-signal rate `dL/dT` 1 degC above ambient.
    pub fn physical_constants(m: &Material) -> (f64, f64) {
        let d_m = m.diameter_mm * 1e-3;
        let heat_capacity_per_m = Self::heat_capacity_per_m(m); // J/(degC m)
        let c = m.resistance_austenite_ohm_per_m() / heat_capacity_per_m;
        let constant = |h: f64| h * std::f64::consts::PI * d_m / heat_capacity_per_m;
        let film = Self::film_of(m);
        let a = match film {
            Film::Constant { h_w_m2_c } if m.cooling.emissivity == 0.0 => constant(h_w_m2_c),
            film => {
                Convection::new(film, d_m, heat_capacity_per_m, m.cooling.emissivity)
                    .loss(m.ambient_c + 1.0, m.ambient_c)
                    .1
            }
        };
        (c, a)
    }

    /// Whether the loss is linear (every step exact).
    #[inline]
    pub fn is_linear(&self) -> bool {
        matches!(self.loss, HeatLoss::Linear)
    }

    /// Dissipation at Martensite fraction `rm`, degC/(A^2 s).
    #[inline]
    pub fn dissipation(&self, rm: f64) -> f64 {
        self.c + (self.c_martensite - self.c) * rm
    }

    /// Loss rate `L(T)`, degC/s, and `dL/dT`, 1/s.
    #[inline]
    pub fn loss_rate(&self, temperature_c: f64) -> (f64, f64) {
        match self.loss {
            HeatLoss::Linear => (self.a * (temperature_c - self.ambient_c), self.a),
            HeatLoss::Nonlinear(cv) => cv.loss(temperature_c, self.ambient_c),
        }
    }

    /// Steady-state temperature for a constant fiber current, degC (Austenite resistance).
    #[inline]
    pub fn steady_state_c(&self, current_a: f64) -> f64 {
        self.steady_state_with(self.c * current_a * current_a)
    }

    /// Steady-state temperature at Martensite fraction `rm`, degC.
    pub fn steady_state_rm(&self, current_a: f64, rm: f64) -> f64 {
        self.steady_state_with(self.dissipation(rm) * current_a * current_a)
    }

    /// The temperature at which the loss rate equals `q` degC/s.
    fn steady_state_with(&self, q: f64) -> f64 {
        match self.loss {
            HeatLoss::Linear => self.ambient_c + q / self.a,
            HeatLoss::Nonlinear(cv) => {
                // L is increasing: bracket the root by doubling the rise,
                // then safeguarded Newton from above (`smact_root::rtsafe`;
                // it converges monotonically for a convex L) to a loss
                // within 1e-12 of q, relative.
                let (mut lo, mut hi) = (self.ambient_c, self.ambient_c + 1.0);
                while cv.loss(hi, self.ambient_c).0 < q && hi < 1e7 {
                    lo = hi;
                    hi = self.ambient_c + 2.0 * (hi - self.ambient_c);
                }
                let loss = |t: f64| cv.loss(t, self.ambient_c);
                let tol = 1e-12 * (1.0 + q.abs());
                smact_root::rtsafe(|t| loss(t).0 - q, |t| loss(t).1, lo, hi, hi, tol, 200).x
            }
        }
    }

    /// Temperature after `dt_s` seconds at constant current `current_a`,
    /// starting from `temperature_c` (Austenite resistance): exact for a
    /// linear loss, the sub-stepped exponential step otherwise.
    ///
    /// ```
    /// let t = smact_fiber::ThermalModel::linear(2120.0, 2.0, 25.0);
    /// let after = t.step(25.0, 0.5, 100.0); // long enough to settle
    /// assert!((after - t.steady_state_c(0.5)).abs() < 1e-9);
    /// ```
    #[inline]
    pub fn step(&self, temperature_c: f64, current_a: f64, dt_s: f64) -> f64 {
        self.step_heat(temperature_c, self.c * current_a * current_a, dt_s)
    }

    /// [`ThermalModel::step`] at Martensite fraction `rm` (the resistance of the mixture).
    #[inline]
    pub fn step_rm(&self, temperature_c: f64, current_a: f64, dt_s: f64, rm: f64) -> f64 {
        self.step_heat(
            temperature_c,
            self.dissipation(rm) * current_a * current_a,
            dt_s,
        )
    }

    /// Temperature after `dt_s` with a heating rate `q` (degC/s, `C*i^2`).
    #[inline]
    pub fn step_heat(&self, temperature_c: f64, q: f64, dt_s: f64) -> f64 {
        match self.loss {
            HeatLoss::Linear => {
                let t_ss = self.ambient_c + q / self.a;
                t_ss + (temperature_c - t_ss) * (-self.a * dt_s).exp()
            }
            HeatLoss::Nonlinear(cv) => self.step_nonlinear(&cv, temperature_c, q, dt_s),
        }
    }

    /// Sub-stepped exponential Rosenbrock integration of `dT/dt = q - L(T)`.
    #[inline]
    fn step_nonlinear(&self, cv: &Convection, t0: f64, q: f64, dt_s: f64) -> f64 {
        let mut t = t0;
        let mut left = dt_s;
        // A bound on sub-steps keeps a pathological input from looping long;
        // 1e5 sub-steps of 1 degC cover any physical excursion.
        for _ in 0..100_000 {
            if left <= 0.0 {
                break;
            }
            let (l, dl) = cv.loss(t, self.ambient_c);
            let f = q - l;
            let lam = dl.max(1e-12);
            // Sub-step that moves T by at most MAX_SUBSTEP_C (the Euler
            // estimate |f|*h bounds the exponential's move) and spans at most
            // one linearised time constant (so a long step converges on the
            // true steady state, not the linearised one).
            let h = if f.abs() * left > MAX_SUBSTEP_C {
                (MAX_SUBSTEP_C / f.abs()).min(1.0 / lam)
            } else if left * lam <= 1.0 {
                left
            } else {
                1.0 / lam
            };
            // The linearised move (f/lam)*(1 - exp(-lam*h)), as
            // f*h*expm1(x)/x with x = -lam*h: no division for small x.
            let x = -lam * h;
            t += if x.abs() <= EXPM1_SERIES_MAX {
                f * h * expm1_over_x_small(x)
            } else {
                f / lam * -x.exp_m1()
            };
            left -= h;
        }
        t
    }

    /// Constants of a fixed step of `dt_s`, for [`ThermalModel::step_prepared`].
    #[inline]
    pub fn prepare(&self, dt_s: f64) -> StepConstants {
        StepConstants {
            dt_s,
            decay: (-self.a * dt_s).exp(),
        }
    }

    /// One fixed step prepared by [`ThermalModel::prepare`], at Martensite
    /// fraction `rm`: the same result as [`ThermalModel::step_rm`].
    #[inline]
    pub fn step_prepared(
        &self,
        temperature_c: f64,
        current_a: f64,
        rm: f64,
        k: &StepConstants,
    ) -> f64 {
        let q = self.dissipation(rm) * current_a * current_a;
        match self.loss {
            HeatLoss::Linear => {
                let t_ss = self.ambient_c + q / self.a;
                t_ss + (temperature_c - t_ss) * k.decay
            }
            HeatLoss::Nonlinear(ref cv) => self.step_nonlinear(cv, temperature_c, q, k.dt_s),
        }
    }

    /// Like [`ThermalModel::step`] with `exp(-a*dt)` precomputed by the caller
    /// (see [`ThermalModel::decay`]), for fixed-step loops. Linear loss only;
    /// [`ThermalModel::step_prepared`] serves any loss.
    #[inline]
    pub fn step_with_decay(&self, temperature_c: f64, current_a: f64, decay: f64) -> f64 {
        let t_ss = self.steady_state_c(current_a);
        t_ss + (temperature_c - t_ss) * decay
    }

    /// `exp(-a*dt)`, the factor by which the distance to steady state shrinks
    /// in one step of a linear loss.
    #[inline]
    pub fn decay(&self, dt_s: f64) -> f64 {
        (-self.a * dt_s).exp()
    }

    /// Temperature after `h_s` with the fiber current going linearly from
    /// `ia` to `ib` at Martensite fraction `rm`. Linear loss: exact up to a
    /// 4-point Gauss-Legendre quadrature on pieces with `a*h <= 0.1`
    /// (relative error below 1e-12). Non-linear loss: pieces with the exact
    /// mean of `i^2` over each (second order).
    pub fn step_ramp(&self, t0: f64, ia: f64, ib: f64, h_s: f64, rm: f64) -> f64 {
        let c = self.dissipation(rm);
        match self.loss {
            HeatLoss::Linear => {
                let parts = ((self.a * h_s) / 0.1).ceil().clamp(1.0, 1e6);
                let n = parts as usize;
                let hp = h_s / parts;
                let decay = (-self.a * hp).exp();
                let mut temp = t0;
                for p in 0..n {
                    let (u, w) = (p as f64 * hp, (p + 1) as f64 * hp);
                    let mut integral = 0.0;
                    for (x, wt) in GL4 {
                        let s = 0.5 * (u + w) + 0.5 * hp * x;
                        let i = ia + (ib - ia) * s / h_s;
                        integral += wt * (-self.a * (w - s)).exp() * i * i;
                    }
                    integral *= 0.5 * hp;
                    temp = self.ambient_c + (temp - self.ambient_c) * decay + c * integral;
                }
                temp
            }
            HeatLoss::Nonlinear(cv) => {
                let n = 64usize;
                let hp = h_s / n as f64;
                let mut temp = t0;
                for p in 0..n {
                    let (ua, ub) = (p as f64 / n as f64, (p + 1) as f64 / n as f64);
                    let (ja, jb) = (ia + (ib - ia) * ua, ia + (ib - ia) * ub);
                    let i2 = (ja * ja + ja * jb + jb * jb) / 3.0;
                    temp = self.step_nonlinear(&cv, temp, c * i2, hp);
                }
                temp
            }
        }
    }

    /// Temperature `t_s` seconds after the start of one current pulse of
    /// `current_a` lasting `width_s`, from `start_c` (Eq. 3.2 in closed form:
    /// heating during the pulse, free cooling after it), degC.
    ///
    /// ```
    /// let t = smact_fiber::ThermalModel::linear(4180.0, 0.657, 25.0);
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

    /// The constant current whose steady state is `temperature_c`, A
    /// (Austenite resistance).
    ///
    /// ```
    /// let t = smact_fiber::ThermalModel::linear(2120.0, 2.0, 25.0);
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
        Ok((self.loss_rate(temperature_c).0 / self.c).sqrt())
    }

    /// Time for the fiber to go from `from_c` to `to_c` at constant current
    /// (Austenite resistance), s; `None` when the target is never reached
    /// (it lies beyond the steady state).
    ///
    /// ```
    /// let t = smact_fiber::ThermalModel::linear(2120.0, 2.0, 25.0);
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
        if !(q > 0.0 && q < 1.0) {
            return None;
        }
        let u_end = -(-q).ln_1p();
        match self.loss {
            HeatLoss::Linear => Some(u_end / self.a),
            HeatLoss::Nonlinear(cv) => {
                // t = int dT/(C i^2 - L(T)); with T = T_ss - (T_ss - from) e^-u,
                // dT = (T_ss - T) du and the integrand (T_ss - T)/(C i^2 - L(T))
                // is smooth (about 1/L'(T)). Composite 4-point Gauss-Legendre.
                let heat = self.c * current_a * current_a;
                let panels = 64;
                let hp = u_end / panels as f64;
                let mut total = 0.0;
                for p in 0..panels {
                    let mid = (p as f64 + 0.5) * hp;
                    for (x, w) in GL4 {
                        let u = mid + 0.5 * hp * x;
                        let gap = (t_ss - from_c) * (-u).exp();
                        let t = t_ss - gap;
                        let rate = heat - cv.loss(t, self.ambient_c).0;
                        total += w * 0.5 * hp * gap / rate;
                    }
                }
                Some(total)
            }
        }
    }

    /// Time constant at ambient, `1/L'(T_inf)`, s (`1/a` for a linear loss).
    pub fn time_constant_s(&self) -> f64 {
        1.0 / self.a
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn expm1_series_matches_exp_m1() {
        // x*series within 3 ulp (3 * 2^-52 relative) of exp_m1 on the
        // series' range: half an ulp of truncation, the rounding of the
        // Estrin sums and of the product with x, and exp_m1's own half ulp.
        // An error of 1e-15 of one step's temperature change is far below
        // the sub-step's own (second-order) error.
        for i in 0..=20_000 {
            let x = EXPM1_SERIES_MAX * (2.0 * i as f64 / 20_000.0 - 1.0);
            let (got, want) = (x * expm1_over_x_small(x), x.exp_m1());
            assert!(
                (got - want).abs() <= 3.0 * f64::EPSILON * want.abs(),
                "{x}: {got} vs {want}"
            );
        }
        assert_eq!(expm1_over_x_small(0.0), 1.0);
    }
}
