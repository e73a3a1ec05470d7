//! The parameter set of a shape-memory alloy fiber (thesis Appendix A), its
//! built-in presets, validation and TOML form.
//!
//! Units follow the crate-wide system (see the crate docs): temperatures in
//! degC, stresses and moduli in MPa, lengths in mm, except the physical
//! thermal properties, which keep the SI units of Appendix A (kg/m^3,
//! J/(kg degC), W/(m^2 degC), ohm/m) and say so in their names.

use serde::{Deserialize, Serialize};

use crate::error::FiberError;
use crate::fatigue::{FatigueTable, Life, Limits};
use crate::range::{Range, show};

/// Which stress-strain law a material uses (key `strain_model`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum StrainLaw {
    /// The thesis's mixture rule of Austenite and bilinear Martensite
    /// (Eq. 3.10-3.15). The default, and the law of the thesis presets.
    #[default]
    ThesisMixture,
    /// Reuss elastic strain of the mixture plus `Rm` times a transformation
    /// strain that grows with stress and saturates (Lagoudas et al. 2012):
    /// `eps = sigma*((1-Rm)/Ep + Rm/Em) + Rm*H(sigma)`,
    /// `H(sigma) = H_sat*(1 - exp(-sigma/sigma_t))`. See docs/MODEL-wire.md.
    Transformation,
}

impl StrainLaw {
    fn is_thesis(&self) -> bool {
        *self == StrainLaw::ThesisMixture
    }
}

/// How the fiber loses heat (the `[cooling]` table of a material).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CoolingModel {
    /// A constant film coefficient, `convection_w_m2_c` (the thesis's Eq. 3.1).
    #[default]
    Constant,
    /// Free convection around a horizontal cylinder in still air, from the
    /// wire's diameter and temperature (Churchill-Chu, air properties at the
    /// film temperature).
    NaturalAir,
    /// Air blown across the wire at `air_speed_m_s` (Churchill-Bernstein).
    ForcedAir,
    /// Immersed in a liquid with film coefficient `liquid_h_w_m2_c`.
    Liquid,
}

/// Heat-loss description of a material. Every field documents its unit and default.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Cooling {
    /// `constant` (default), `natural-air`, `forced-air` or `liquid`.
    #[serde(default)]
    pub model: CoolingModel,
    /// Air speed across the wire for `forced-air`, m/s (0.01 to 100).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub air_speed_m_s: Option<f64>,
    /// Film coefficient of the liquid for `liquid`, W/(m^2 degC) (1 to 1e6;
    /// still water about 500-1500, stirred water or oil a few thousand).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub liquid_h_w_m2_c: Option<f64>,
    /// Emissivity of the wire surface for radiation to ambient surroundings,
    /// 0 to 1 (default 0: no radiation).
    #[serde(default, skip_serializing_if = "is_zero")]
    pub emissivity: f64,
}

fn is_zero(v: &f64) -> bool {
    *v == 0.0
}

impl Cooling {
    fn is_default(&self) -> bool {
        *self == Cooling::default()
    }
}

/// Names of the built-in material presets, for `Material::preset`.
/// The `flexinol-lt-NNum` / `flexinol-ht-NNum` names cover the standard
/// diameters of [`FLEXINOL_DIAMETERS_UM`].
pub const PRESET_NAMES: &[&str] = &[
    "thesis-niti",
    "thesis-niti-fitted",
    "flexinol-fitted",
    "flexinol-lt",
    "flexinol-ht",
    "flexinol-lt-25um",
    "flexinol-lt-38um",
    "flexinol-lt-50um",
    "flexinol-lt-76um",
    "flexinol-lt-100um",
    "flexinol-lt-127um",
    "flexinol-lt-150um",
    "flexinol-lt-200um",
    "flexinol-lt-250um",
    "flexinol-lt-300um",
    "flexinol-lt-375um",
    "flexinol-lt-510um",
    "flexinol-ht-25um",
    "flexinol-ht-38um",
    "flexinol-ht-50um",
    "flexinol-ht-76um",
    "flexinol-ht-100um",
    "flexinol-ht-127um",
    "flexinol-ht-150um",
    "flexinol-ht-200um",
    "flexinol-ht-250um",
    "flexinol-ht-300um",
    "flexinol-ht-375um",
    "flexinol-ht-510um",
];

/// Standard Flexinol diameters, nominal micrometres (the wire is drawn to
/// inch sizes: 0.001" = 25.4 um ... 0.020" = 508 um; see [`flexinol_diameter_mm`]).
pub const FLEXINOL_DIAMETERS_UM: [u32; 12] =
    [25, 38, 50, 76, 100, 127, 150, 200, 250, 300, 375, 510];

/// The drawn diameter of a standard Flexinol size given by its nominal
/// micrometres (the inch size, mm), or `None` for a size not in the range.
pub fn flexinol_diameter_mm(nominal_um: u32) -> Option<f64> {
    let mils = match nominal_um {
        25 => 1.0,
        38 => 1.5,
        50 => 2.0,
        76 => 3.0,
        100 => 4.0,
        127 => 5.0,
        150 => 6.0,
        200 => 8.0,
        250 => 10.0,
        300 => 12.0,
        375 => 15.0,
        510 => 20.0,
        _ => return None,
    };
    Some(mils * 0.0254)
}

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
    /// Stress-strain law: `thesis-mixture` (default) or `transformation`.
    #[serde(default, skip_serializing_if = "StrainLaw::is_thesis")]
    pub strain_model: StrainLaw,
    /// Saturated transformation strain H_sat of the `transformation` law,
    /// dimensionless (0 to 0.15; Flexinol recovers about 0.04-0.05).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub transformation_strain: Option<f64>,
    /// Stress scale sigma_t over which the transformation strain saturates,
    /// `H = H_sat*(1 - exp(-sigma/sigma_t))`, MPa (0.1 to 10000).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub transformation_stress_mpa: Option<f64>,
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
    /// Constant convective heat-transfer coefficient h, W/(m^2 degC)
    /// (thesis: 59); required when `cooling.model` is `constant` (the default).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub convection_w_m2_c: Option<f64>,
    /// Electrical resistance per metre of this fiber, ohm/m (thesis: 118 for
    /// 100 um), the same in both phases. Give this or the resistivities.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub resistance_ohm_per_m: Option<f64>,
    /// Electrical resistivity of Austenite, micro-ohm cm (Flexinol: about 100).
    /// With it the resistance follows the diameter and the phase.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub resistivity_austenite_uohm_cm: Option<f64>,
    /// Electrical resistivity of Martensite, micro-ohm cm (Flexinol: about 80;
    /// default: the Austenite value). The mixture is linear in `Rm`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub resistivity_martensite_uohm_cm: Option<f64>,
    /// Latent heat of the transformation, J/g (Flexinol: about 24; default 0,
    /// as in the thesis): absorbed while Austenite forms, released while
    /// Martensite forms.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub latent_heat_j_per_g: f64,
    /// How the fiber loses heat (default: constant `convection_w_m2_c`).
    #[serde(default, skip_serializing_if = "Cooling::is_default")]
    pub cooling: Cooling,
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
    /// Life limits: the fatigue table (key `[fatigue]`, points
    /// `[[fatigue.points]]` of `cycles`, `stress_mpa`, `strain`; see
    /// [`crate::fatigue`]). Absent: the life is unknown (the thesis presets).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fatigue: Option<FatigueTable>,
}

/// Which material a fiber is made of, as a TOML file names it: a preset
/// name (`material = "thesis-niti"`, see [`PRESET_NAMES`]) or a whole
/// material inline (`[material]` with the keys of a material TOML file).
/// Read through [`crate::toml_path::name_or_inline`], so an error in an
/// inline table keeps its key (`material.ep_mpa`).
///
/// ```
/// use smact_fiber::MaterialChoice;
/// #[derive(serde::Deserialize)]
/// struct Doc { material: MaterialChoice }
/// let d: Doc = toml::from_str("material = \"thesis-niti-fitted\"").unwrap();
/// assert_eq!(d.material, MaterialChoice::Preset("thesis-niti-fitted".into()));
/// assert_eq!(d.material.material().unwrap().name, "thesis-niti-fitted");
/// ```
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum MaterialChoice {
    /// A built-in material preset (`"thesis-niti"`).
    Preset(String),
    /// A full material given inline.
    Inline(Box<Material>),
}

impl<'de> Deserialize<'de> for MaterialChoice {
    /// A preset name or an inline material whose errors keep their key
    /// (`material.ep_mpa`), through [`crate::toml_path::name_or_inline`].
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use crate::toml_path::{NameOr, name_or_inline};
        Ok(match name_or_inline::<D, Material>(d)? {
            NameOr::Name(n) => MaterialChoice::Preset(n),
            NameOr::Inline(m) => MaterialChoice::Inline(Box::new(m)),
        })
    }
}

impl MaterialChoice {
    /// The material chosen: the preset ([`Material::preset`], validated) or
    /// a copy of the inline one (not validated here).
    pub fn material(&self) -> Result<Material, FiberError> {
        match self {
            MaterialChoice::Preset(name) => Material::preset(name),
            MaterialChoice::Inline(m) => Ok((**m).clone()),
        }
    }
}

impl Material {
    /// The thesis's NiTi fiber (Appendix A, corrected per docs/MODEL.md (errata)):
    /// 100 um diameter, thermal constants computed from the physical data.
    ///
    /// Choices where the thesis is open: `cm = 0.1 degC/MPa` (the top of the
    /// thesis's range, and the closest to the 6-7 MPa/degC Clausius-Clapeyron
    /// slope commonly reported for NiTi) and an ambient of 25 degC.
    ///
    /// No fatigue table: the thesis gives a largest fiber strain per actuator
    /// design (the actuator spec's `max_fiber_strain`) but no cycles, so the
    /// life of a thesis-material design is unknown (`fatigue = None`).
    ///
    /// ```
    /// let m = smact_fiber::Material::thesis_niti();
    /// assert_eq!(m.af_c, 97.5);
    /// ```
    pub fn thesis_niti() -> Self {
        Material {
            name: "thesis-niti".into(),
            strain_model: StrainLaw::ThesisMixture,
            transformation_strain: None,
            transformation_stress_mpa: None,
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
            convection_w_m2_c: Some(59.0),
            resistance_ohm_per_m: Some(118.0),
            resistivity_austenite_uohm_cm: None,
            resistivity_martensite_uohm_cm: None,
            latent_heat_j_per_g: 0.0,
            cooling: Cooling::default(),
            diameter_mm: 0.1,
            ambient_c: 25.0,
            thermal_c_c_per_a2s: None,
            thermal_a_per_s: None,
            fatigue: None,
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

    /// Dynalloy Flexinol wire, `lt` (70 C: Austenite start 70 C at 172 MPa)
    /// or `ht` (90 C), of a standard diameter given in nominal micrometres
    /// (100 um is 0.004" = 0.1016 mm). Datasheet constants (Dynalloy F1140:
    /// density 6450 kg/m^3, specific heat 0.2 cal/(g C) = 837 J/(kg C), latent
    /// heat 5.78 cal/g = 24.2 J/g, resistivity 100 (Austenite) and 80
    /// (Martensite) micro-ohm cm); the transformation law and the shape of the
    /// loop (widths, hysteresis, cm = 0.1255 C/MPa, H_sat = 0.0393,
    /// sigma_t = 10.2 MPa) from the isobaric fit of measured Flexinol loops
    /// (docs/MODEL-wire.md); moduli 83 GPa (Austenite) and 28 GPa
    /// (Martensite), generic NiTi values. Still air (natural convection),
    /// ambient 25 C. The thesis-law fields (`et_mpa`, ...) are the thesis's
    /// and unused by the transformation law. Life limits: the Dynalloy
    /// fatigue table [`FatigueTable::flexinol`] (the same for every size
    /// and both grades).
    ///
    /// ```
    /// let m = smact_fiber::Material::flexinol("lt", 100).unwrap();
    /// // As at 172 MPa: As0 + cm*172 = 70 C.
    /// assert!((m.as_c + m.cm_c_per_mpa * 172.0 - 70.0).abs() < 1e-9);
    /// ```
    pub fn flexinol(grade: &str, nominal_um: u32) -> Result<Self, FiberError> {
        let as_at_172 = match grade {
            "lt" => 70.0,
            "ht" => 90.0,
            _ => {
                return Err(FiberError::UnknownPreset {
                    name: format!("flexinol-{grade}"),
                    known: "flexinol-lt, flexinol-ht".into(),
                });
            }
        };
        let d = flexinol_diameter_mm(nominal_um).ok_or_else(|| FiberError::UnknownPreset {
            name: format!("flexinol-{grade}-{nominal_um}um"),
            known: format!(
                "standard diameters (um): {}",
                FLEXINOL_DIAMETERS_UM.map(|d| d.to_string()).join(", ")
            ),
        })?;
        // Loop shape of the fitted Flexinol wire (zero-stress values
        // Ms 72.48, Mf 42.40, As 62.26, Af 92.18 C), shifted so that As at
        // the recommended 172 MPa is the grade's nominal temperature.
        let cm = 0.1255;
        let shift = as_at_172 - cm * 172.0 - 62.26;
        Ok(Material {
            name: format!("flexinol-{grade}-{nominal_um}um"),
            strain_model: StrainLaw::Transformation,
            transformation_strain: Some(0.0393),
            transformation_stress_mpa: Some(10.2),
            ms_c: 72.48 + shift,
            mf_c: 42.40 + shift,
            as_c: 62.26 + shift,
            af_c: 92.18 + shift,
            kappa: 6.2,
            cm_c_per_mpa: cm,
            ep_mpa: 83000.0,
            em_mpa: 28000.0,
            density_kg_m3: 6450.0,
            specific_heat_j_kg_c: 837.0,
            convection_w_m2_c: None,
            resistance_ohm_per_m: None,
            resistivity_austenite_uohm_cm: Some(100.0),
            resistivity_martensite_uohm_cm: Some(80.0),
            latent_heat_j_per_g: 24.2,
            cooling: Cooling {
                model: CoolingModel::NaturalAir,
                ..Cooling::default()
            },
            diameter_mm: d,
            ambient_c: 25.0,
            fatigue: Some(FatigueTable::flexinol()),
            ..Self::thesis_niti()
        })
    }

    /// The Flexinol wire of the shipped isobaric loops (`examples/data/flexinol/`,
    /// 50/100/200 MPa; MIT, maestrolab/calibrating) as calibrated by
    /// `smact fiber fit` on all three loops (`data/flexinol-fitted.toml`, whose
    /// header gives the command, the fitted values and their standard errors):
    /// the `flexinol-lt` 100 um wire with its transformation temperatures, `cm`
    /// and transformation-strain law replaced by the fitted ones. It carries
    /// the base's Dynalloy fatigue table (the shipped file predates the
    /// `[fatigue]` key; a file that has one keeps its own).
    ///
    /// ```
    /// let m = smact_fiber::Material::preset("flexinol-fitted").unwrap();
    /// assert!((m.as_c - 62.2).abs() < 0.5);
    /// ```
    pub fn flexinol_fitted() -> Self {
        let mut m = Self::from_toml_str(include_str!("../data/flexinol-fitted.toml"))
            .expect("the shipped fitted material is valid");
        m.name = "flexinol-fitted".into();
        if m.fatigue.is_none() {
            m.fatigue = Some(FatigueTable::flexinol());
        }
        m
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
            "flexinol-fitted" => Ok(Self::flexinol_fitted()),
            "flexinol-lt" => Self::flexinol("lt", 100),
            "flexinol-ht" => Self::flexinol("ht", 100),
            _ if name.starts_with("flexinol-") && name.ends_with("um") && name.len() > 13 => {
                let grade = &name[9..11];
                let um = name[12..name.len() - 2].parse::<u32>().ok();
                match (um, &name[11..12]) {
                    (Some(um), "-") => Self::flexinol(grade, um),
                    _ => Err(FiberError::UnknownPreset {
                        name: name.to_string(),
                        known: PRESET_NAMES.join(", "),
                    }),
                }
            }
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
        let m: Material = crate::toml_path::from_str(text).map_err(FiberError::Parse)?;
        m.validate()?;
        Ok(m)
    }

    /// The material as TOML that [`Material::from_toml_str`] reads back.
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).expect("a material always serialises")
    }

    /// The same alloy drawn to another diameter: the resistance per metre
    /// scales with the inverse of the cross-section (same resistivity; a
    /// material given by resistivity follows by itself), and thermal constants
    /// fitted for the old diameter are carried over by the trend of Eq. 3.3
    /// at a constant film coefficient, as the thesis recommends:
    /// `C ~ R'/(rho Cp s) ~ 1/d^4`, `a ~ h pi d/(rho Cp s) ~ 1/d`. The one
    /// home of the diameter rule (actuator specs and bend configs use it).
    ///
    /// ```
    /// let m = smact_fiber::Material::thesis_niti_fitted().with_diameter(0.2);
    /// assert_eq!(m.resistance_ohm_per_m, Some(29.5));
    /// assert_eq!(m.thermal_c_c_per_a2s, Some(2120.0 / 16.0));
    /// ```
    pub fn with_diameter(&self, diameter_mm: f64) -> Self {
        if diameter_mm == self.diameter_mm {
            return self.clone();
        }
        let ratio = self.diameter_mm / diameter_mm;
        let scale = ratio.powi(2);
        Material {
            diameter_mm,
            resistance_ohm_per_m: self.resistance_ohm_per_m.map(|r| r * scale),
            thermal_c_c_per_a2s: self.thermal_c_c_per_a2s.map(|c| c * ratio.powi(4)),
            thermal_a_per_s: self.thermal_a_per_s.map(|a| a * ratio),
            ..self.clone()
        }
    }

    /// Cross-section area of the fiber, mm^2.
    pub fn area_mm2(&self) -> f64 {
        std::f64::consts::PI * self.diameter_mm * self.diameter_mm / 4.0
    }

    /// Electrical resistance per metre of this fiber at Martensite fraction
    /// `rm`, ohm/m: the given `resistance_ohm_per_m`, or the resistivity mixture
    /// `((1-rm)*rho_A + rm*rho_M) / area` (1 micro-ohm cm = 1e-8 ohm m).
    ///
    /// ```
    /// let m = smact_fiber::Material::thesis_niti();
    /// assert_eq!(m.resistance_per_m_at(0.3), 118.0);
    /// ```
    pub fn resistance_per_m_at(&self, rm: f64) -> f64 {
        match (
            self.resistance_ohm_per_m,
            self.resistivity_austenite_uohm_cm,
        ) {
            (Some(r), _) => r,
            (None, Some(rho_a)) => {
                let rho_m = self.resistivity_martensite_uohm_cm.unwrap_or(rho_a);
                let rho = ((1.0 - rm) * rho_a + rm * rho_m) * 1e-8; // ohm m
                rho / (self.area_mm2() * 1e-6)
            }
            (None, None) => f64::NAN,
        }
    }

    /// Resistance per metre in Austenite (`Rm = 0`), ohm/m.
    pub fn resistance_austenite_ohm_per_m(&self) -> f64 {
        self.resistance_per_m_at(0.0)
    }

    /// Resistance per metre in Martensite (`Rm = 1`), ohm/m.
    pub fn resistance_martensite_ohm_per_m(&self) -> f64 {
        self.resistance_per_m_at(1.0)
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
            ("latent_heat_j_per_g", self.latent_heat_j_per_g),
            ("cooling.emissivity", self.cooling.emissivity),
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
            ("ms_c", self.ms_c),
            ("mf_c", self.mf_c),
            ("as_c", self.as_c),
            ("af_c", self.af_c),
            ("kappa", self.kappa),
            ("ep_mpa", self.ep_mpa),
            ("em_mpa", self.em_mpa),
            ("et_mpa", self.et_mpa),
            ("ed_mpa", self.ed_mpa),
            ("spring_km_mpa", self.spring_km_mpa),
            ("density_kg_m3", self.density_kg_m3),
            ("specific_heat_j_kg_c", self.specific_heat_j_kg_c),
            ("diameter_mm", self.diameter_mm),
        ] {
            check_range(name, v)?;
        }
        self.validate_optional()?;
        if self.mf_c >= self.ms_c {
            return Err(FiberError::invalid(
                "mf_c",
                self.mf_c,
                format!(
                    "must be below ms_c = {} degC (Mf below Ms)",
                    show(self.ms_c)
                ),
            ));
        }
        if self.af_c <= self.as_c {
            return Err(FiberError::invalid(
                "af_c",
                self.af_c,
                format!(
                    "must be above as_c = {} degC (Af above As)",
                    show(self.as_c)
                ),
            ));
        }
        // The hysteresis must run forwards: the cooling branch (Ms to Mf)
        // lies below the heating branch (As to Af) at both ends, or the
        // loop crosses itself and Rm is meaningless.
        for (field, v, above, w, why) in [
            (
                "ms_c",
                self.ms_c,
                "af_c",
                self.af_c,
                "start below where heating ends (Ms below Af)",
            ),
            (
                "mf_c",
                self.mf_c,
                "as_c",
                self.as_c,
                "end below where heating starts (Mf below As)",
            ),
        ] {
            if v >= w {
                return Err(FiberError::invalid(
                    field,
                    v,
                    format!(
                        "must be below {above} = {} degC: cooling must {why}",
                        show(w)
                    ),
                ));
            }
        }
        // Et is the detwinning plateau's slope: softer than both elastic phases.
        for (name, e) in [("ep_mpa", self.ep_mpa), ("em_mpa", self.em_mpa)] {
            if self.et_mpa >= e {
                return Err(FiberError::invalid(
                    "et_mpa",
                    self.et_mpa,
                    format!(
                        "must be below {name} = {} MPa (the detwinning modulus Et is softer \
                         than both elastic phases)",
                        show(e)
                    ),
                ));
            }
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
                    crate::range::show(self.eps_detwin)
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
        if self.ambient_c <= -273.15 || self.ambient_c > 1000.0 {
            return Err(FiberError::invalid(
                "ambient_c",
                self.ambient_c,
                "must be above absolute zero (-273.15 C) and at most 1000 C",
            ));
        }
        for (name, v) in [
            ("thermal_c_c_per_a2s", self.thermal_c_c_per_a2s),
            ("thermal_a_per_s", self.thermal_a_per_s),
        ] {
            if let Some(v) = v {
                check_range(name, v)?;
            }
        }
        if let Some(t) = &self.fatigue {
            t.validate()?;
        }
        Ok(())
    }

    /// The life limits for `cycles` thermal cycles from the material's
    /// fatigue table ([`FatigueTable::limits`]); `Ok(None)` when the material
    /// has no table.
    ///
    /// ```
    /// let m = smact_fiber::Material::preset("flexinol-lt")?;
    /// let l = m.fatigue_limits(1.0e6)?.unwrap();
    /// assert_eq!(l.stress_mpa, 172.0);
    /// assert!(smact_fiber::Material::thesis_niti().fatigue_limits(1.0e6)?.is_none());
    /// # Ok::<(), smact_fiber::FiberError>(())
    /// ```
    pub fn fatigue_limits(&self, cycles: f64) -> Result<Option<Limits>, FiberError> {
        self.fatigue.as_ref().map(|t| t.limits(cycles)).transpose()
    }

    /// Expected life of a working point (largest stress MPa and recoverable
    /// strain over a cycle) from the material's fatigue table
    /// ([`FatigueTable::life`]); `None` (unknown) when it has none.
    pub fn life(&self, stress_mpa: f64, strain: f64) -> Option<Life> {
        self.fatigue.as_ref().map(|t| t.life(stress_mpa, strain))
    }

    /// The optional groups: resistance, cooling, latent heat, strain law.
    fn validate_optional(&self) -> Result<(), FiberError> {
        let positive = |name: &str, v: Option<f64>, lo: f64, hi: f64, what: &str| match v {
            Some(v) if !(v.is_finite() && v >= lo && v <= hi) => Err(FiberError::invalid(
                name,
                v,
                format!("must be between {lo} and {hi} {what}"),
            )),
            _ => Ok(()),
        };
        positive(
            "resistance_ohm_per_m",
            self.resistance_ohm_per_m,
            1e-6,
            1e9,
            "ohm/m",
        )?;
        positive(
            "resistivity_austenite_uohm_cm",
            self.resistivity_austenite_uohm_cm,
            1e-3,
            1e6,
            "micro-ohm cm (NiTi: 76-100)",
        )?;
        positive(
            "resistivity_martensite_uohm_cm",
            self.resistivity_martensite_uohm_cm,
            1e-3,
            1e6,
            "micro-ohm cm (NiTi: 76-100)",
        )?;
        match (
            self.resistance_ohm_per_m,
            self.resistivity_austenite_uohm_cm,
        ) {
            (Some(r), Some(_)) => {
                return Err(FiberError::invalid(
                    "resistance_ohm_per_m",
                    r,
                    "give either resistance_ohm_per_m or resistivity_austenite_uohm_cm, not both",
                ));
            }
            (None, None) => {
                return Err(FiberError::Missing {
                    field: "resistance_ohm_per_m".into(),
                    detail: "give resistance_ohm_per_m (ohm/m) or resistivity_austenite_uohm_cm (micro-ohm cm)".into(),
                });
            }
            _ => {}
        }
        if self.resistance_ohm_per_m.is_some()
            && let Some(rho) = self.resistivity_martensite_uohm_cm
        {
            return Err(FiberError::invalid(
                "resistivity_martensite_uohm_cm",
                rho,
                "needs resistivity_austenite_uohm_cm instead of resistance_ohm_per_m",
            ));
        }
        if !(0.0..=200.0).contains(&self.latent_heat_j_per_g) {
            return Err(FiberError::invalid(
                "latent_heat_j_per_g",
                self.latent_heat_j_per_g,
                "must be between 0 and 200 J/g (NiTi: 10-30)",
            ));
        }
        if !(0.0..=1.0).contains(&self.cooling.emissivity) {
            return Err(FiberError::invalid(
                "cooling.emissivity",
                self.cooling.emissivity,
                "must be between 0 and 1",
            ));
        }
        positive(
            "convection_w_m2_c",
            self.convection_w_m2_c,
            1e-3,
            1e7,
            "W/(m^2 degC)",
        )?;
        positive(
            "cooling.air_speed_m_s",
            self.cooling.air_speed_m_s,
            0.01,
            100.0,
            "m/s",
        )?;
        positive(
            "cooling.liquid_h_w_m2_c",
            self.cooling.liquid_h_w_m2_c,
            1.0,
            1e6,
            "W/(m^2 degC)",
        )?;
        let needs = |key: &str, v: Option<f64>, model: &str| match v {
            Some(_) => Ok(()),
            None => Err(FiberError::Missing {
                field: key.into(),
                detail: format!("cooling.model = \"{model}\" requires it"),
            }),
        };
        match self.cooling.model {
            CoolingModel::Constant => {
                needs("convection_w_m2_c", self.convection_w_m2_c, "constant")?
            }
            CoolingModel::ForcedAir => needs(
                "cooling.air_speed_m_s",
                self.cooling.air_speed_m_s,
                "forced-air",
            )?,
            CoolingModel::Liquid => needs(
                "cooling.liquid_h_w_m2_c",
                self.cooling.liquid_h_w_m2_c,
                "liquid",
            )?,
            CoolingModel::NaturalAir => {}
        }
        positive(
            "transformation_strain",
            self.transformation_strain,
            1e-6,
            0.15,
            "(strain; NiTi recovers up to about 0.08)",
        )?;
        positive(
            "transformation_stress_mpa",
            self.transformation_stress_mpa,
            0.1,
            1e4,
            "MPa",
        )?;
        if self.strain_model == StrainLaw::Transformation {
            for (key, v) in [
                ("transformation_strain", self.transformation_strain),
                ("transformation_stress_mpa", self.transformation_stress_mpa),
            ] {
                if v.is_none() {
                    return Err(FiberError::Missing {
                        field: key.into(),
                        detail: "strain_model = \"transformation\" requires it".into(),
                    });
                }
            }
        }
        Ok(())
    }
}

/// The documented range of every numeric material field that has one
/// (docs/RELIABILITY.md lists them): the domain where the model stays finite
/// and meaningful, generous around every real NiTi wire. Other fields have
/// their own rules in [`Material::validate`] (orderings, optional groups).
pub const MATERIAL_RANGES: &[(&str, Range)] = &[
    ("ms_c", TRANSFORMATION_C),
    ("mf_c", TRANSFORMATION_C),
    ("as_c", TRANSFORMATION_C),
    ("af_c", TRANSFORMATION_C),
    (
        "kappa",
        Range::new(
            0.1,
            100.0,
            "",
            "Ikuta's breadth constant; the thesis uses 6.2",
        ),
    ),
    ("ep_mpa", MODULUS_MPA),
    ("em_mpa", MODULUS_MPA),
    ("et_mpa", MODULUS_MPA),
    ("ed_mpa", MODULUS_MPA),
    ("spring_km_mpa", MODULUS_MPA),
    (
        "density_kg_m3",
        Range::new(100.0, 1e5, "kg/m^3", "NiTi: 6450"),
    ),
    (
        "specific_heat_j_kg_c",
        Range::new(10.0, 1e5, "J/(kg degC)", "NiTi: 450-840"),
    ),
    (
        "diameter_mm",
        Range::new(
            1e-3,
            50.0,
            "mm",
            "SMA wire is drawn from about 0.01 to 5 mm",
        ),
    ),
    (
        "thermal_c_c_per_a2s",
        Range::new(
            1e-6,
            1e12,
            "degC/(A^2 s)",
            "the thesis fits 2120 for 100 um",
        ),
    ),
    (
        "thermal_a_per_s",
        Range::new(1e-6, 1e6, "1/s", "the thesis fits 2 for 100 um"),
    ),
];

const TRANSFORMATION_C: Range = Range::new(
    -273.15,
    1000.0,
    "degC",
    "NiTi transforms between about -100 and 120 C, high-temperature alloys up to 500 C",
);

const MODULUS_MPA: Range = Range::new(1.0, 1e6, "MPa", "NiTi: 20000-90000");

/// Checks `field` against its entry in [`MATERIAL_RANGES`].
fn check_range(field: &str, v: f64) -> Result<(), FiberError> {
    crate::range::lookup(MATERIAL_RANGES, field)
        .check(field, v, FiberError::invalid)
        .map(drop)
}
