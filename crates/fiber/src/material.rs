//! The parameter set of a shape-memory alloy fiber (thesis Appendix A), its
//! built-in presets, validation and TOML form.
//!
//! Units follow the crate-wide system (see the crate docs): temperatures in
//! degC, stresses and moduli in MPa, lengths in mm, except the physical
//! thermal properties, which keep the SI units of Appendix A (kg/m^3,
//! J/(kg degC), W/(m^2 degC), ohm/m) and say so in their names.

use serde::{Deserialize, Serialize};

use crate::error::FiberError;

/// Names of the built-in material presets, for `Material::preset`.
pub const PRESET_NAMES: &[&str] = &["thesis-niti", "thesis-niti-fitted"];

/// A NiTi (or other SMA) fiber material.
///
/// Every field carries its unit in its name, which is also its key in a
/// material TOML file. Build one with [`Material::preset`] or
/// [`Material::from_toml_str`]; both validate. A struct literal is not
/// validated until a model is built from it ([`crate::FiberModel::new`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// Free-text name of the material.
    pub name: String,
    /// Martensite start temperature at zero stress, degC (thesis: 72.0).
    pub ms_c: f64,
    /// Martensite finish temperature at zero stress, degC (thesis: 62.0).
    pub mf_c: f64,
    /// Austenite start temperature at zero stress, degC (thesis: 87.5).
    pub as_c: f64,
    /// Austenite finish temperature at zero stress, degC (thesis: 97.5).
    pub af_c: f64,
    /// Ikuta's dimensionless slope constant kappa of Eq. 3.6-3.7 (thesis: 6.2).
    pub kappa: f64,
    /// Stress coefficient c_m of Eq. 3.8: shift of every transformation
    /// temperature per unit stress, degC/MPa (thesis: 0.01 to 0.1; preset 0.1).
    pub cm_c_per_mpa: f64,
    /// Austenite Young's modulus E_p, MPa (thesis: 60000).
    pub ep_mpa: f64,
    /// Martensite elastic modulus E_m, MPa (thesis: 55784).
    pub em_mpa: f64,
    /// Martensite detwinning (plateau) modulus E_t, MPa (thesis: 15600).
    pub et_mpa: f64,
    /// Modulus of detwinned Martensite E_d, MPa (thesis: 16800).
    pub ed_mpa: f64,
    /// Martensite yield strain eps_m^y, dimensionless (thesis: 0.001829).
    pub eps_yield: f64,
    /// Strain at the end of detwinning eps_m^d, dimensionless (thesis: 0.0596).
    pub eps_detwin: f64,
    /// Spring-effect constant k_m of Martensite (Eq. 3.15), MPa (thesis: 37000).
    pub spring_km_mpa: f64,
    /// Density, kg/m^3 (thesis: 6500).
    pub density_kg_m3: f64,
    /// Specific heat, J/(kg degC) (thesis: 553).
    pub specific_heat_j_kg_c: f64,
    /// Convective heat-transfer coefficient h, W/(m^2 degC) (thesis: 59).
    pub convection_w_m2_c: f64,
    /// Electrical resistance per metre of this fiber, ohm/m (thesis: 118 for 100 um).
    pub resistance_ohm_per_m: f64,
    /// Fiber diameter, mm (thesis: 0.1).
    pub diameter_mm: f64,
    /// Ambient temperature T_inf, degC (not given by the thesis; preset 25).
    pub ambient_c: f64,
    /// Thermal constant C of Eq. 3.3 given directly, degC/(A^2 s). When absent
    /// it is computed from the physical parameters (about 4180 for the preset).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thermal_c_c_per_a2s: Option<f64>,
    /// Thermal constant a of Eq. 3.3 given directly, 1/s. When absent it is
    /// computed from the physical parameters (about 0.657 for the preset).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub thermal_a_per_s: Option<f64>,
}

impl Material {
    /// The thesis's NiTi fiber (Appendix A, corrected per MODEL-NOTES):
    /// 100 um diameter, thermal constants computed from the physical data.
    ///
    /// Choices where the thesis is open: `cm = 0.1 degC/MPa` (the top of the
    /// thesis's range, and the closest to the 6-7 MPa/degC Clausius-Clapeyron
    /// slope commonly reported for NiTi) and an ambient of 25 degC.
    ///
    /// ```
    /// let m = smact_fiber::Material::thesis_niti();
    /// assert_eq!(m.af_c, 97.5);
    /// ```
    pub fn thesis_niti() -> Self {
        Material {
            name: "thesis-niti".into(),
            ms_c: 72.0,
            mf_c: 62.0,
            as_c: 87.5,
            af_c: 97.5,
            kappa: 6.2,
            cm_c_per_mpa: 0.1,
            ep_mpa: 60000.0,
            em_mpa: 55784.0,
            et_mpa: 15600.0,
            ed_mpa: 16800.0,
            eps_yield: 0.001829,
            eps_detwin: 0.0596,
            spring_km_mpa: 37000.0,
            density_kg_m3: 6500.0,
            specific_heat_j_kg_c: 553.0,
            convection_w_m2_c: 59.0,
            resistance_ohm_per_m: 118.0,
            diameter_mm: 0.1,
            ambient_c: 25.0,
            thermal_c_c_per_a2s: None,
            thermal_a_per_s: None,
        }
    }

    /// The thesis NiTi with the thermal constants fitted to the prototype
    /// actuator in Section 4.4: C = 2120 degC/(A^2 s), a = 2.0 1/s.
    pub fn thesis_niti_fitted() -> Self {
        Material {
            name: "thesis-niti-fitted".into(),
            thermal_c_c_per_a2s: Some(2120.0),
            thermal_a_per_s: Some(2.0),
            ..Self::thesis_niti()
        }
    }

    /// A built-in preset by name (see [`PRESET_NAMES`]).
    ///
    /// ```
    /// assert!(smact_fiber::Material::preset("thesis-niti").is_ok());
    /// assert!(smact_fiber::Material::preset("unobtainium").is_err());
    /// ```
    pub fn preset(name: &str) -> Result<Self, FiberError> {
        match name {
            "thesis-niti" => Ok(Self::thesis_niti()),
            "thesis-niti-fitted" => Ok(Self::thesis_niti_fitted()),
            _ => Err(FiberError::UnknownPreset {
                name: name.to_string(),
                known: PRESET_NAMES.join(", "),
            }),
        }
    }

    /// Parses and validates a material from TOML (the keys are the field names).
    ///
    /// ```
    /// let text = smact_fiber::Material::thesis_niti().to_toml_string();
    /// let back = smact_fiber::Material::from_toml_str(&text).unwrap();
    /// assert_eq!(back, smact_fiber::Material::thesis_niti());
    /// ```
    pub fn from_toml_str(text: &str) -> Result<Self, FiberError> {
        let m: Material = toml::from_str(text).map_err(|e| FiberError::Parse(e.to_string()))?;
        m.validate()?;
        Ok(m)
    }

    /// The material as TOML that [`Material::from_toml_str`] reads back.
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).expect("a material always serialises")
    }

    /// The same alloy drawn to another diameter: the resistance per metre scales
    /// with the inverse of the cross-section (same resistivity). Fitted thermal
    /// constants, if any, are dropped, since they belong to the old diameter.
    pub fn with_diameter(&self, diameter_mm: f64) -> Self {
        let scale = (self.diameter_mm / diameter_mm).powi(2);
        Material {
            diameter_mm,
            resistance_ohm_per_m: self.resistance_ohm_per_m * scale,
            thermal_c_c_per_a2s: None,
            thermal_a_per_s: None,
            ..self.clone()
        }
    }

    /// Cross-section area of the fiber, mm^2.
    pub fn area_mm2(&self) -> f64 {
        std::f64::consts::PI * self.diameter_mm * self.diameter_mm / 4.0
    }

    /// Checks every field; the first violation is returned, naming the field,
    /// its value and what is allowed.
    pub fn validate(&self) -> Result<(), FiberError> {
        let fields: [(&str, f64); 20] = [
            ("ms_c", self.ms_c),
            ("mf_c", self.mf_c),
            ("as_c", self.as_c),
            ("af_c", self.af_c),
            ("kappa", self.kappa),
            ("cm_c_per_mpa", self.cm_c_per_mpa),
            ("ep_mpa", self.ep_mpa),
            ("em_mpa", self.em_mpa),
            ("et_mpa", self.et_mpa),
            ("ed_mpa", self.ed_mpa),
            ("eps_yield", self.eps_yield),
            ("eps_detwin", self.eps_detwin),
            ("spring_km_mpa", self.spring_km_mpa),
            ("density_kg_m3", self.density_kg_m3),
            ("specific_heat_j_kg_c", self.specific_heat_j_kg_c),
            ("convection_w_m2_c", self.convection_w_m2_c),
            ("resistance_ohm_per_m", self.resistance_ohm_per_m),
            ("diameter_mm", self.diameter_mm),
            ("ambient_c", self.ambient_c),
            (
                "thermal_c_c_per_a2s",
                self.thermal_c_c_per_a2s.unwrap_or(1.0),
            ),
        ];
        for (name, v) in fields {
            if !v.is_finite() {
                return Err(FiberError::invalid(name, v, "must be a finite number"));
            }
        }
        for (name, v) in [
            ("kappa", self.kappa),
            ("ep_mpa", self.ep_mpa),
            ("em_mpa", self.em_mpa),
            ("et_mpa", self.et_mpa),
            ("ed_mpa", self.ed_mpa),
            ("spring_km_mpa", self.spring_km_mpa),
            ("density_kg_m3", self.density_kg_m3),
            ("specific_heat_j_kg_c", self.specific_heat_j_kg_c),
            ("convection_w_m2_c", self.convection_w_m2_c),
            ("resistance_ohm_per_m", self.resistance_ohm_per_m),
            ("diameter_mm", self.diameter_mm),
        ] {
            if v <= 0.0 {
                return Err(FiberError::invalid(name, v, "must be positive"));
            }
        }
        if self.mf_c >= self.ms_c {
            return Err(FiberError::invalid(
                "mf_c",
                self.mf_c,
                format!("Mf ({} C) must be below Ms ({} C)", self.mf_c, self.ms_c),
            ));
        }
        if self.af_c <= self.as_c {
            return Err(FiberError::invalid(
                "af_c",
                self.af_c,
                format!("Af ({} C) must be above As ({} C)", self.af_c, self.as_c),
            ));
        }
        if !(0.0..=1.0).contains(&self.cm_c_per_mpa) {
            return Err(FiberError::invalid(
                "cm_c_per_mpa",
                self.cm_c_per_mpa,
                "must be between 0 and 1 degC/MPa (the thesis uses 0.01 to 0.1)",
            ));
        }
        if !(self.eps_yield > 0.0 && self.eps_yield < self.eps_detwin) {
            return Err(FiberError::invalid(
                "eps_yield",
                self.eps_yield,
                format!(
                    "must be positive and below eps_detwin ({})",
                    self.eps_detwin
                ),
            ));
        }
        if self.eps_detwin >= 0.2 {
            return Err(FiberError::invalid(
                "eps_detwin",
                self.eps_detwin,
                "must be below 0.2 (20 % strain; NiTi detwins by about 6-8 %)",
            ));
        }
        if self.ambient_c <= -273.15 {
            return Err(FiberError::invalid(
                "ambient_c",
                self.ambient_c,
                "must be above absolute zero (-273.15 C)",
            ));
        }
        for (name, v) in [
            ("thermal_c_c_per_a2s", self.thermal_c_c_per_a2s),
            ("thermal_a_per_s", self.thermal_a_per_s),
        ] {
            if let Some(v) = v
                && !(v.is_finite() && v > 0.0)
            {
                return Err(FiberError::invalid(
                    name,
                    v,
                    "must be a positive finite number",
                ));
            }
        }
        Ok(())
    }
}
