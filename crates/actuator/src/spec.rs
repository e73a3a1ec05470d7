//! The description of a Grant-Hayward woven tension actuator (thesis
//! Chapter 4, Fig. 4.1-4.2, Appendix B's `actuator_base`): disks, notches,
//! offset angle, length, fiber, wiring, masses and preloading springs, as
//! plain data with validation and TOML form, and the thesis's designs as
//! presets.
//!
//! The preset numbers the thesis does not state (disk diameter `D` and offset
//! angle `beta` of the prototype, the length `La` of the microgrippers and of
//! the muscle-size designs, the disk masses) are chosen by the rules written
//! in `docs/MODEL-actuator.md`; each preset's comment repeats its rule.

use serde::{Deserialize, Serialize};
use smact_fiber::Material;

use crate::error::ActuatorError;
use smact_fiber::Range;

/// Names of the built-in actuator presets.
pub const PRESET_NAMES: &[&str] = &[
    "thesis-prototype",
    "microgripper-a",
    "microgripper-b",
    "muscle-100um",
    "muscle-200um",
];

/// Mass of one "white aluminium" disk of Appendix A, g, taken to be a disk of
/// the prototype (notch circle 16 mm). Other presets scale it with the disk
/// area, `(D/16 mm)^2`, at the same thickness.
pub const PROTOTYPE_DISK_MASS_G: f64 = 0.63;

/// Notch-circle diameter of the prototype preset, mm (see [`ActuatorSpec::preset`]).
const PROTOTYPE_D_MM: f64 = 16.0;

/// Which material the fibers are made of: a preset name or an inline table
/// (the fiber crate's one reading of it, re-exported).
pub use smact_fiber::MaterialChoice;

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
///
/// Every field is also the key of an actuator TOML file (see
/// `examples/actuators/`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ActuatorSpec {
    /// Free-text name.
    pub name: String,
    /// Disk diameter D: the circle the notches lie on, mm.
    pub disk_diameter_mm: f64,
    /// Offset angle beta between the notches one fiber joins on successive
    /// disks, degrees (0 <= beta < 360; 0: straight fibers, a bundle of
    /// `2*Nn` parallel wires).
    pub offset_angle_deg: f64,
    /// Actuator length La, first to last disk, when fully contracted (fibers
    /// at their memorised length), mm.
    pub length_mm: f64,
    /// Number of notches per disk Nn (there are `2*Nn` fibers).
    pub notches: u32,
    /// Number of disks Ns (at least 2).
    pub disks: u32,
    /// Number of straight wires, for a straight actuator only
    /// (`offset_angle_deg = 0`): the wires side by side between the end
    /// plates, 1 (a single wire) to 2000; `notches` is then unused.
    /// Default: the woven count `2*notches`. See [`ActuatorSpec::fibers`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wires: Option<u32>,
    /// Fiber diameter, mm (the material's resistance per metre and thermal
    /// constants are rescaled to it, see [`ActuatorSpec::fiber_material`]).
    pub fiber_diameter_mm: f64,
    /// Fiber material.
    pub material: MaterialChoice,
    /// Electrical wiring of the fibers (default parallel).
    #[serde(default)]
    pub wiring: Wiring,
    /// Mass of one disk, g (default 0.25, Appendix A's white plastic disk).
    #[serde(default = "default_disk_mass")]
    pub disk_mass_g: f64,
    /// Mass of the preloading spring(s) of one gap, g (default 0).
    #[serde(default)]
    pub spring_mass_g: f64,
    /// Stiffness of the preloading spring(s) in one gap between two disks,
    /// N/mm (default 0: no springs, as in the thesis's model).
    #[serde(default)]
    pub spring_rate_n_per_mm: f64,
    /// Free length of the preloading spring(s) of one gap, mm: the gap at
    /// which they stop pushing (default 0; must exceed the contracted gap
    /// `La/(Ns-1)` when `spring_rate_n_per_mm > 0`).
    #[serde(default)]
    pub spring_free_gap_mm: f64,
    /// Thickness of one disk, mm (default 0); counts once (half a disk at
    /// each end) in the overall length checked against an envelope.
    #[serde(default)]
    pub disk_thickness_mm: f64,
    /// Largest fiber strain the design may use, dimensionless (default 0.05;
    /// at most the alloy's detwinning strain).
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
    /// assert_eq!(p.length_mm / (p.disks - 1) as f64, 2.0); // 2 mm disk spacing
    /// ```
    pub fn preset(name: &str) -> Result<Self, ActuatorError> {
        let disk_mass = |d_mm: f64| PROTOTYPE_DISK_MASS_G * (d_mm / PROTOTYPE_D_MM).powi(2);
        let base = ActuatorSpec {
            name: name.to_string(),
            // Rule (docs/MODEL-actuator.md): D = envelope diameter - 1 mm
            // (17 mm cylinder); beta = 120 deg, a multiple of 360/Nn = 60 deg
            // and of those the one whose force at 2.5 mm is closest to 4 N.
            disk_diameter_mm: PROTOTYPE_D_MM,
            offset_angle_deg: 120.0,
            // 8 disks 2 mm apart: La = 7 * 2 mm.
            length_mm: 14.0,
            notches: 6,
            disks: 8,
            wires: None,
            fiber_diameter_mm: 0.1,
            material: MaterialChoice::Preset("thesis-niti-fitted".into()),
            wiring: Wiring::Parallel,
            disk_mass_g: PROTOTYPE_DISK_MASS_G,
            spring_mass_g: 0.0,
            spring_rate_n_per_mm: 0.0,
            spring_free_gap_mm: 0.0,
            disk_thickness_mm: 0.0,
            max_fiber_strain: 0.05,
        };
        // Microgrippers: D = 6 mm - 1 mm. The length is not stated; it is
        // pinned by the one strain the thesis states for design B (1.7 % at
        // 0.3 mm by Eq. 4.8, shorter of the two roots, 5.30 mm), and design A
        // has "the same length and diameter".
        let gripper_d = 5.0;
        let gripper_la = 5.30;
        // Muscles: D = 15 mm - 1 mm; La pinned by the stated gain 3.4:
        // d = L/sqrt(3.4^2 - 1) = 9.8995/3.2496 = 3.0464 mm, La = 34 d = 103.6 mm.
        let muscle_d = 14.0;
        let muscle_la = 103.6;
        let spec = match name {
            "thesis-prototype" => base,
            // 5 disks, 4 notches, 90 deg, in a 6 mm x 13 mm envelope.
            "microgripper-a" => ActuatorSpec {
                disk_diameter_mm: gripper_d,
                offset_angle_deg: 90.0,
                length_mm: gripper_la,
                notches: 4,
                disks: 5,
                disk_mass_g: disk_mass(gripper_d),
                ..base
            },
            // 3 disks, 5 notches, 108 deg, same envelope.
            "microgripper-b" => ActuatorSpec {
                disk_diameter_mm: gripper_d,
                offset_angle_deg: 108.0,
                length_mm: gripper_la,
                notches: 5,
                disks: 3,
                disk_mass_g: disk_mass(gripper_d),
                ..base
            },
            // 24 notches, 35 disks, 90 deg, 147 mm x 15 mm McKibben envelope.
            "muscle-100um" => ActuatorSpec {
                disk_diameter_mm: muscle_d,
                offset_angle_deg: 90.0,
                length_mm: muscle_la,
                notches: 24,
                disks: 35,
                disk_mass_g: disk_mass(muscle_d),
                ..base
            },
            "muscle-200um" => ActuatorSpec {
                disk_diameter_mm: muscle_d,
                offset_angle_deg: 90.0,
                length_mm: muscle_la,
                notches: 24,
                disks: 35,
                fiber_diameter_mm: 0.2,
                disk_mass_g: disk_mass(muscle_d),
                ..base
            },
            _ => {
                return Err(ActuatorError::UnknownPreset {
                    name: name.into(),
                    known: PRESET_NAMES.join(", "),
                });
            }
        };
        Ok(spec)
    }

    /// Parses and validates an actuator from TOML (keys are the field names).
    ///
    /// ```
    /// use smact_actuator::ActuatorSpec;
    /// let p = ActuatorSpec::preset("muscle-100um").unwrap();
    /// assert_eq!(ActuatorSpec::from_toml_str(&p.to_toml_string()).unwrap(), p);
    /// let bad = p.to_toml_string().replace("disks = 35", "disks = 1");
    /// let err = ActuatorSpec::from_toml_str(&bad).unwrap_err().to_string();
    /// assert!(err.contains("disks"), "{err}");
    /// ```
    pub fn from_toml_str(text: &str) -> Result<Self, ActuatorError> {
        let s: ActuatorSpec =
            smact_fiber::toml_path::from_str(text).map_err(ActuatorError::Parse)?;
        s.validate()?;
        Ok(s)
    }

    /// The actuator as TOML that [`ActuatorSpec::from_toml_str`] reads back.
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).expect("an actuator always serialises")
    }

    /// The fiber material at this actuator's fiber diameter.
    ///
    /// Drawn to another diameter by [`Material::with_diameter`] (same
    /// resistivity; fitted thermal constants carried by the trend of Eq. 3.3).
    pub fn fiber_material(&self) -> Result<Material, ActuatorError> {
        let m = self.material.material()?;
        m.validate()?;
        if (m.diameter_mm - self.fiber_diameter_mm).abs() <= 1e-12 {
            return Ok(m);
        }
        Ok(m.with_diameter(self.fiber_diameter_mm))
    }

    /// Checks every field, naming the first one out of range.
    pub fn validate(&self) -> Result<(), ActuatorError> {
        for (field, v) in [
            ("disk_diameter_mm", self.disk_diameter_mm),
            ("length_mm", self.length_mm),
            ("fiber_diameter_mm", self.fiber_diameter_mm),
            ("disks", self.disks as f64),
            ("notches", self.notches as f64),
            ("disk_mass_g", self.disk_mass_g),
            ("spring_mass_g", self.spring_mass_g),
            ("spring_rate_n_per_mm", self.spring_rate_n_per_mm),
            ("spring_free_gap_mm", self.spring_free_gap_mm),
            ("disk_thickness_mm", self.disk_thickness_mm),
        ] {
            check_spec_range(field, v)?;
        }
        check_offset_angle(self.offset_angle_deg)?;
        if let Some(n) = self.wires {
            check_spec_range("wires", n as f64)?;
            if self.offset_angle_deg != 0.0 {
                return Err(ActuatorError::invalid(
                    "wires",
                    n as f64,
                    format!(
                        "counts the wires of a straight actuator only (offset_angle_deg = 0, \
                         here {}): a woven one has 2 x notches fibers",
                        smact_fiber::range::show(self.offset_angle_deg)
                    ),
                ));
            }
        }
        let gap = self.length_mm / (self.disks - 1) as f64;
        if self.spring_rate_n_per_mm > 0.0 && self.spring_free_gap_mm <= gap {
            return Err(ActuatorError::invalid(
                "spring_free_gap_mm",
                self.spring_free_gap_mm,
                // A rule of four fields, named by all (any may be the one
                // to change).
                format!(
                    "must exceed the contracted disk gap La/(Ns-1) = length_mm / (disks - 1) \
                     = {} mm while springs are fitted (spring_rate_n_per_mm = {}), or the \
                     springs would not preload the fibers",
                    smact_fiber::range::show(gap),
                    smact_fiber::range::show(self.spring_rate_n_per_mm)
                ),
            ));
        }
        if self.fiber_diameter_mm >= self.disk_diameter_mm {
            return Err(ActuatorError::invalid(
                "fiber_diameter_mm",
                self.fiber_diameter_mm,
                format!(
                    "must be smaller than the disk diameter ({} mm)",
                    self.disk_diameter_mm
                ),
            ));
        }
        let m = self.fiber_material()?;
        if !(self.max_fiber_strain.is_finite()
            && self.max_fiber_strain > 0.0
            && self.max_fiber_strain <= m.eps_detwin)
        {
            return Err(ActuatorError::invalid(
                "max_fiber_strain",
                self.max_fiber_strain,
                format!(
                    "must be positive and at most the alloy's detwinning strain ({})",
                    m.eps_detwin
                ),
            ));
        }
        Ok(())
    }

    /// Number of fibers: `wires` of a straight actuator, else the woven
    /// `2*Nn` (one per segment position between two disks). The one home of
    /// the count ([`crate::Geometry::fibers`] holds it).
    ///
    /// ```
    /// let mut s = smact_actuator::ActuatorSpec::preset("thesis-prototype").unwrap();
    /// assert_eq!(s.fibers(), 12);
    /// s.offset_angle_deg = 0.0;
    /// s.wires = Some(1);
    /// assert_eq!(s.fibers(), 1);
    /// s.validate().unwrap();
    /// ```
    pub fn fibers(&self) -> u32 {
        fiber_count(self.notches, self.wires)
    }

    /// Contracted disk gap `d0 = La/(Ns-1)`, mm (Eq. 4.1).
    pub fn gap_mm(&self) -> f64 {
        self.length_mm / (self.disks.max(2) - 1) as f64
    }
}

/// Checks `field` against its entry in [`SPEC_RANGES`] ([`Range::check`]:
/// the error names the field, the value and the range).
pub(crate) fn check_spec_range(field: &str, v: f64) -> Result<f64, ActuatorError> {
    smact_fiber::range::lookup(SPEC_RANGES, field).check(field, v, ActuatorError::invalid)
}

/// The fiber count rule ([`ActuatorSpec::fibers`], also of a design's
/// variables): a straight actuator's `wires`, else the woven `2*Nn`.
pub(crate) fn fiber_count(notches: u32, wires: Option<u32>) -> u32 {
    wires.unwrap_or(2 * notches)
}

/// Checks the offset angle beta, the half-open range [0, 360) degrees, so
/// not a [`SPEC_RANGES`] entry. 0 is the straight actuator: every fiber runs
/// along the axis (chord 0), so the actuator is `2*Nn` parallel straight
/// wires of length `La` (docs/MODEL-actuator.md, "Straight wires"); 360
/// would wind a whole turn between two disks, the same straight segments,
/// and is refused as a second name for 0.
pub(crate) fn check_offset_angle(v: f64) -> Result<f64, ActuatorError> {
    if v.is_finite() && (0.0..360.0).contains(&v) {
        Ok(v)
    } else {
        Err(ActuatorError::invalid(
            "offset_angle_deg",
            v,
            "must be at least 0 and below 360 degrees (0: straight fibers along the axis)",
        ))
    }
}

/// The documented range of every numeric actuator field (docs/RELIABILITY.md):
/// generous around every woven actuator (the thesis's micro-grippers are 2-6 mm
/// across, its muscles 10-20 mm), and small enough that geometry, masses and
/// forces stay finite. The counts bound the work of every solver and the size of
/// every table (a disk per row, a fiber per notch).
pub const SPEC_RANGES: &[(&str, Range)] = &[
    (
        "disk_diameter_mm",
        Range::new(
            0.1,
            1000.0,
            "mm",
            "the thesis's actuators are 2 to 17 mm across",
        ),
    ),
    (
        "length_mm",
        Range::new(0.01, 10000.0, "mm", "the thesis prototype is 14 mm long"),
    ),
    (
        "fiber_diameter_mm",
        Range::new(0.001, 50.0, "mm", "the material's diameter range"),
    ),
    (
        "disks",
        Range::new(2.0, 10000.0, "", "an actuator needs at least 2 disks"),
    ),
    (
        "notches",
        Range::new(1.0, 1000.0, "", "needs at least 1 notch per disk"),
    ),
    (
        "wires",
        Range::new(1.0, 2000.0, "", "a straight actuator has at least 1 wire"),
    ),
    (
        "disk_mass_g",
        Range::new(0.0, 10000.0, "g", "the prototype's disks weigh 0.63 g"),
    ),
    ("spring_mass_g", Range::new(0.0, 10000.0, "g", "")),
    (
        "spring_rate_n_per_mm",
        Range::new(0.0, 1e6, "N/mm", "0 for no preload springs"),
    ),
    ("spring_free_gap_mm", Range::new(0.0, 10000.0, "mm", "")),
    ("disk_thickness_mm", Range::new(0.0, 1000.0, "mm", "")),
];
