//! The description of a Grant-Hayward woven tension actuator (thesis
//! Chapter 4, Fig. 4.1-4.2): disks, notches, offset angle, length, fiber and
//! wiring, as plain data with validation and TOML form, and the thesis's
//! designs as presets.

use serde::{Deserialize, Serialize};
use smact_fiber::Material;

use crate::error::ActuatorError;

/// Names of the built-in actuator presets.
pub const PRESET_NAMES: &[&str] = &["thesis-prototype", "microgripper-a", "microgripper-b", "muscle-100um", "muscle-200um"];

/// Which material the fibers are made of: a preset name or an inline table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum MaterialChoice {
    /// A built-in material preset (`"thesis-niti"`).
    Preset(String),
    /// A full material given inline.
    Inline(Box<Material>),
}

/// How the fibers are connected electrically.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Wiring {
    /// All `2*Nn` fibers in parallel: the supply current divides among them.
    #[default]
    Parallel,
    /// All fibers in series: every fiber carries the supply current.
    Series,
}

/// A woven tension actuator. Lengths in mm, angles in degrees, masses in g.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActuatorSpec {
    /// Free-text name.
    pub name: String,
    /// Disk diameter D (the circle the notches lie on), mm.
    pub disk_diameter_mm: f64,
    /// Offset angle beta between the notches one fiber joins on successive disks, degrees (0 < beta < 360).
    pub offset_angle_deg: f64,
    /// Actuator length La when fully contracted (fibers at their memorised length), mm.
    pub length_mm: f64,
    /// Number of notches per disk Nn (there are `2*Nn` fibers).
    pub notches: u32,
    /// Number of disks Ns (at least 2).
    pub disks: u32,
    /// Fiber diameter, mm (the material's resistance per metre is rescaled to it).
    pub fiber_diameter_mm: f64,
    /// Fiber material.
    pub material: MaterialChoice,
    /// Electrical wiring of the fibers (default parallel).
    #[serde(default)]
    pub wiring: Wiring,
    /// Mass of one disk, g (default 0.25, the thesis's white plastic disk).
    #[serde(default = "default_disk_mass")]
    pub disk_mass_g: f64,
    /// Mass of one preloading spring, g (default 0).
    #[serde(default)]
    pub spring_mass_g: f64,
    /// Largest fiber strain the design may use, dimensionless (default 0.05).
    #[serde(default = "default_max_strain")]
    pub max_fiber_strain: f64,
}

fn default_disk_mass() -> f64 {
    0.25
}
fn default_max_strain() -> f64 {
    0.05
}

impl ActuatorSpec {
    /// A built-in preset (see [`PRESET_NAMES`]).
    ///
    /// ```
    /// let p = smact_actuator::ActuatorSpec::preset("thesis-prototype").unwrap();
    /// assert_eq!((p.disks, p.notches), (8, 6));
    /// ```
    pub fn preset(name: &str) -> Result<Self, ActuatorError> {
        let base = ActuatorSpec {
            name: name.to_string(),
            disk_diameter_mm: 16.0,
            offset_angle_deg: 120.0,
            length_mm: 14.0,
            notches: 6,
            disks: 8,
            fiber_diameter_mm: 0.1,
            material: MaterialChoice::Preset("thesis-niti-fitted".into()),
            wiring: Wiring::Parallel,
            disk_mass_g: 0.25,
            spring_mass_g: 0.0,
            max_fiber_strain: 0.05,
        };
        let spec = match name {
            // 8 disks 2 mm apart (La = 7*2 mm), 6 notches, inside a 17 mm x 30 mm
            // cylinder; beta and D are not given by the thesis (see docs/MODEL.md).
            "thesis-prototype" => base,
            // 5 disks, 4 notches, 90 deg, in a 6 mm x 13 mm envelope.
            "microgripper-a" => ActuatorSpec {
                disk_diameter_mm: 5.0,
                offset_angle_deg: 90.0,
                length_mm: 12.0,
                notches: 4,
                disks: 5,
                ..base
            },
            // 3 disks, 5 notches, 108 deg, same envelope.
            "microgripper-b" => ActuatorSpec {
                disk_diameter_mm: 5.0,
                offset_angle_deg: 108.0,
                length_mm: 12.0,
                notches: 5,
                disks: 3,
                ..base
            },
            // 24 notches, 35 disks, 90 deg, 147 mm x 15 mm McKibben envelope.
            "muscle-100um" => ActuatorSpec {
                disk_diameter_mm: 14.0,
                offset_angle_deg: 90.0,
                length_mm: 122.0,
                notches: 24,
                disks: 35,
                material: MaterialChoice::Preset("thesis-niti".into()),
                ..base
            },
            "muscle-200um" => ActuatorSpec {
                disk_diameter_mm: 14.0,
                offset_angle_deg: 90.0,
                length_mm: 122.0,
                notches: 24,
                disks: 35,
                fiber_diameter_mm: 0.2,
                material: MaterialChoice::Preset("thesis-niti".into()),
                ..base
            },
            _ => {
                return Err(ActuatorError::UnknownPreset { name: name.into(), known: PRESET_NAMES.join(", ") });
            }
        };
        Ok(spec)
    }

    /// Parses and validates an actuator from TOML (keys are the field names).
    pub fn from_toml_str(text: &str) -> Result<Self, ActuatorError> {
        let s: ActuatorSpec = toml::from_str(text).map_err(|e| ActuatorError::Parse(e.to_string()))?;
        s.validate()?;
        Ok(s)
    }

    /// The actuator as TOML that [`ActuatorSpec::from_toml_str`] reads back.
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).expect("an actuator always serialises")
    }

    /// The fiber material at this actuator's fiber diameter.
    pub fn fiber_material(&self) -> Result<Material, ActuatorError> {
        let m = match &self.material {
            MaterialChoice::Preset(n) => Material::preset(n)?,
            MaterialChoice::Inline(m) => (**m).clone(),
        };
        m.validate()?;
        if (m.diameter_mm - self.fiber_diameter_mm).abs() > 1e-12 {
            Ok(m.with_diameter(self.fiber_diameter_mm))
        } else {
            Ok(m)
        }
    }

    /// Checks every field, naming the first one out of range.
    pub fn validate(&self) -> Result<(), ActuatorError> {
        let pos = |field: &str, v: f64| {
            if v.is_finite() && v > 0.0 { Ok(()) } else { Err(ActuatorError::invalid(field, v, "must be a positive number")) }
        };
        pos("disk_diameter_mm", self.disk_diameter_mm)?;
        pos("length_mm", self.length_mm)?;
        pos("fiber_diameter_mm", self.fiber_diameter_mm)?;
        if !(self.offset_angle_deg.is_finite() && self.offset_angle_deg > 0.0 && self.offset_angle_deg < 360.0) {
            return Err(ActuatorError::invalid("offset_angle_deg", self.offset_angle_deg, "must be between 0 and 360 degrees (exclusive)"));
        }
        if self.disks < 2 {
            return Err(ActuatorError::invalid("disks", self.disks as f64, "an actuator needs at least 2 disks"));
        }
        if self.notches < 1 {
            return Err(ActuatorError::invalid("notches", self.notches as f64, "needs at least 1 notch per disk"));
        }
        for (f, v) in [("disk_mass_g", self.disk_mass_g), ("spring_mass_g", self.spring_mass_g)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ActuatorError::invalid(f, v, "must be zero or positive"));
            }
        }
        if self.fiber_diameter_mm >= self.disk_diameter_mm {
            return Err(ActuatorError::invalid(
                "fiber_diameter_mm",
                self.fiber_diameter_mm,
                format!("must be smaller than the disk diameter ({} mm)", self.disk_diameter_mm),
            ));
        }
        let m = self.fiber_material()?;
        if !(self.max_fiber_strain.is_finite() && self.max_fiber_strain > 0.0 && self.max_fiber_strain <= m.eps_detwin) {
            return Err(ActuatorError::invalid(
                "max_fiber_strain",
                self.max_fiber_strain,
                format!("must be positive and at most the alloy's detwinning strain ({})", m.eps_detwin),
            ));
        }
        Ok(())
    }
}
