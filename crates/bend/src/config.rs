//! The bending-actuator description read from TOML (geometry of thesis
//! Section 5.1 and Fig. 5.1-5.4), its validation, and the thesis's designs
//! as presets (one, two and three pairs of fibers: 2, 4 and 6 bending
//! directions, Fig. 5.2-5.3).
//!
//! ```toml
//! [disks]
//! layout = "regular"      # or "explicit" with [[disks.disk]] tables
//! count = 11              # number of disks, >= 2
//! spacing_mm = 3.0        # backbone length between neighbouring disks, mm
//! diameter_mm = 10.0      # disk diameter, mm (notches on the rim)
//! notch_count = 12        # notches per disk, evenly spaced
//! first_notch_deg = 15.0  # angle of notch 0 from +X, deg (default 0)
//!
//! [weave]
//! pattern = "bending-pairs"  # or "helix" (step_notches) or "explicit"
//! pairs = 2                  # 1, 2 or 3 pairs in the thesis
//! beta_deg = 30.0            # offset angle between successive notches of a fiber
//! first_pair_deg = 0.0       # direction of fiber A1, deg (default 0)
//!
//! [fibers]                   # optional, for the statics
//! prestrain = 0.02           # fiber strain on the straight actuator
//! diameter_mm = 0.1          # wire diameter, mm (the material is redrawn to it)
//! material = "thesis-niti"   # a material preset, or a [fibers.material] table
//! ```

use serde::{Deserialize, Serialize};

use crate::error::{BendError, Result, positive};
use crate::geometry::{Actuator, Disk, Notch};
use crate::statics::{BackboneConfig, FiberMountConfig, StaticsModel};
use crate::weave::{Fiber, Weave};

/// Whole bending-actuator configuration (`[disks]` and `[weave]` tables).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BendConfig {
    /// The disks.
    pub disks: DisksConfig,
    /// How the fibers are woven.
    pub weave: WeaveConfig,
    /// The backbone tube for the statics (optional `[backbone]` table;
    /// default [`BackboneConfig::default`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub backbone: Option<BackboneConfig>,
    /// How the fibers are mounted, for the statics (optional `[fibers]`
    /// table; default [`FiberMountConfig::default`]): pre-strain, diameter
    /// and `material` (a preset name or an inline `[fibers.material]`
    /// table; default thesis NiTi).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fibers: Option<FiberMountConfig>,
}

/// The disks: a regular stack or an explicit list.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "layout", rename_all = "kebab-case", deny_unknown_fields)]
pub enum DisksConfig {
    /// Equal disks, equally spaced, with evenly spaced rim notches.
    Regular {
        /// Number of disks, >= 2.
        count: usize,
        /// Backbone length between neighbouring disks, mm, > 0.
        spacing_mm: f64,
        /// Disk diameter, mm, > 0; the notches sit on the rim.
        diameter_mm: f64,
        /// Notches per disk, >= 1.
        notch_count: usize,
        /// Angle of notch 0 from +X (right-handed about +Y), deg. Default 0.
        #[serde(default)]
        first_notch_deg: f64,
    },
    /// Every disk given: any heights, diameters and notch angles.
    Explicit {
        /// The disks, bottom to top; the first at `height_mm = 0`.
        disk: Vec<DiskConfig>,
    },
}

/// One disk of an explicit layout.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DiskConfig {
    /// Arc length along the backbone from the bottom disk, mm (0 for the
    /// bottom disk, strictly increasing).
    pub height_mm: f64,
    /// Disk diameter, mm, > 0.
    pub diameter_mm: f64,
    /// Notch angles from +X (right-handed about +Y), deg.
    pub notch_deg: Vec<f64>,
    /// Distance of the notches from the centre, mm. Default: diameter/2.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub notch_radius_mm: Option<f64>,
}

/// How the fibers are woven.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "pattern", rename_all = "kebab-case", deny_unknown_fields)]
pub enum WeaveConfig {
    /// Mirror pairs of zig-zag fibers (see [`Weave::bending_pairs`]).
    BendingPairs {
        /// Number of mirror pairs, >= 1 (1, 2, 3 in the thesis).
        pairs: usize,
        /// Offset angle between a fiber's notches on successive disks,
        /// deg, in [0, 180). 0 = straight axial fibers.
        beta_deg: f64,
        /// Direction of fiber A1, deg. Default 0.
        #[serde(default)]
        first_pair_deg: f64,
    },
    /// The tension actuator's counter-rotating helix (see
    /// [`Weave::counter_rotating_helix`]).
    Helix {
        /// Notches advanced per disk, >= 1 (beta = step * 360/notch_count).
        step_notches: usize,
    },
    /// Every fiber given by its notch indices.
    Explicit {
        /// The fibers.
        fiber: Vec<FiberConfig>,
        /// Mirror pairs by fiber name. Default: none.
        #[serde(default)]
        pairs: Vec<[String; 2]>,
    },
}

/// One fiber of an explicit weave.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FiberConfig {
    /// Unique name.
    pub name: String,
    /// Index of the notch the fiber passes on each disk, bottom to top
    /// (0-based, in the order of the disk's `notch_deg`).
    pub notches: Vec<usize>,
}

impl BendConfig {
    /// Parse TOML text (does not validate; see [`BendConfig::build`]).
    pub fn from_toml_str(text: &str) -> Result<BendConfig> {
        smact_fiber::toml_path::from_str(text).map_err(|message| BendError::Parse { message })
    }

    /// The configuration as TOML text.
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self).unwrap_or_default()
    }

    /// Validate and build the actuator; errors name the offending field.
    ///
    /// ```
    /// use smact_bend::BendConfig;
    /// let cfg = BendConfig::from_toml_str(r#"
    ///     [disks]
    ///     layout = "regular"
    ///     count = 5
    ///     spacing_mm = -3.0
    ///     diameter_mm = 10.0
    ///     notch_count = 4
    ///     [weave]
    ///     pattern = "helix"
    ///     step_notches = 1
    /// "#).unwrap();
    /// let err = cfg.build().unwrap_err().to_string();
    /// assert!(err.contains("disks.spacing_mm = -3 is invalid"), "{err}");
    /// ```
    pub fn build(&self) -> Result<Actuator> {
        let disks = self.disks.build()?;
        let weave = self.weave.build(&disks)?;
        Actuator::new(disks, weave)
    }

    /// Validate the `[backbone]` and `[fibers]` tables (defaults where
    /// absent) into the statics model; errors name the offending field.
    ///
    /// ```
    /// use smact_bend::Preset;
    /// let mut cfg = Preset::TwoPair.config();
    /// assert_eq!(cfg.statics_model().unwrap().material().name, "thesis-niti");
    /// let text = cfg.to_toml_string() + "[fibers]\nmaterial = \"thesis-niti-fitted\"\n";
    /// cfg = smact_bend::BendConfig::from_toml_str(&text).unwrap();
    /// assert_eq!(cfg.statics_model().unwrap().material().name, "thesis-niti-fitted");
    /// ```
    pub fn statics_model(&self) -> Result<StaticsModel> {
        StaticsModel::new(
            &self.backbone.clone().unwrap_or_default(),
            &self.fibers.clone().unwrap_or_default(),
        )
    }
}

impl DisksConfig {
    fn build(&self) -> Result<Vec<Disk>> {
        match self {
            DisksConfig::Regular {
                count,
                spacing_mm,
                diameter_mm,
                notch_count,
                first_notch_deg,
            } => {
                let max = crate::error::MAX_COUNT;
                if !(2..=max).contains(count) {
                    return Err(BendError::CountOutOfRange {
                        field: "disks.count".into(),
                        value: *count,
                        allowed: format!("between 2 and {max}"),
                    });
                }
                if !(1..=max).contains(notch_count) {
                    return Err(BendError::CountOutOfRange {
                        field: "disks.notch_count".into(),
                        value: *notch_count,
                        allowed: format!("between 1 and {max}"),
                    });
                }
                positive("disks.spacing_mm", *spacing_mm)?;
                positive("disks.diameter_mm", *diameter_mm)?;
                crate::error::finite("disks.first_notch_deg", *first_notch_deg)?;
                Ok((0..*count)
                    .map(|i| {
                        Disk::regular(
                            i as f64 * spacing_mm,
                            *diameter_mm,
                            *notch_count,
                            first_notch_deg.to_radians(),
                        )
                    })
                    .collect())
            }
            DisksConfig::Explicit { disk } => disk
                .iter()
                .enumerate()
                .map(|(i, d)| {
                    let field = |name: &str| format!("disks.disk[{i}].{name}");
                    crate::error::finite(&field("height_mm"), d.height_mm)?;
                    positive(&field("diameter_mm"), d.diameter_mm)?;
                    let radius = match d.notch_radius_mm {
                        Some(r) => positive(&field("notch_radius_mm"), r)?,
                        None => d.diameter_mm / 2.0,
                    };
                    let notches = d
                        .notch_deg
                        .iter()
                        .enumerate()
                        .map(|(k, &a)| {
                            crate::error::finite(&format!("{}[{k}]", field("notch_deg")), a)?;
                            Ok(Notch {
                                angle_rad: a.to_radians(),
                                radius_mm: radius,
                            })
                        })
                        .collect::<Result<Vec<_>>>()?;
                    Ok(Disk {
                        height_mm: d.height_mm,
                        diameter_mm: d.diameter_mm,
                        notches,
                    })
                })
                .collect(),
        }
    }
}

impl WeaveConfig {
    fn build(&self, disks: &[Disk]) -> Result<Weave> {
        match self {
            WeaveConfig::BendingPairs {
                pairs,
                beta_deg,
                first_pair_deg,
            } => {
                crate::error::finite("weave.beta_deg", *beta_deg)?;
                Weave::bending_pairs(
                    disks,
                    *pairs,
                    beta_deg.to_radians(),
                    first_pair_deg.to_radians(),
                )
            }
            WeaveConfig::Helix { step_notches } => {
                if *step_notches < 1 {
                    return Err(BendError::CountOutOfRange {
                        field: "weave.step_notches".into(),
                        value: *step_notches,
                        allowed: ">= 1".into(),
                    });
                }
                Weave::counter_rotating_helix(disks, *step_notches)
            }
            WeaveConfig::Explicit { fiber, pairs } => {
                let fibers: Vec<Fiber> = fiber
                    .iter()
                    .map(|f| Fiber {
                        name: f.name.clone(),
                        notches: f.notches.clone(),
                    })
                    .collect();
                // Names first (duplicates), then the pairs that refer to them.
                let unpaired = Weave::new(fibers, vec![])?;
                let index = |name: &str, other: &str| {
                    unpaired
                        .fiber_index(name)
                        .ok_or_else(|| BendError::BadPair {
                            first: name.to_string(),
                            second: other.to_string(),
                            reason: format!("weave.pairs names no fiber \"{name}\""),
                        })
                };
                let pair_idx = pairs
                    .iter()
                    .map(|[a, b]| Ok((index(a, b)?, index(b, a)?)))
                    .collect::<Result<Vec<_>>>()?;
                Weave::new(unpaired.fibers().to_vec(), pair_idx)
            }
        }
    }
}

/// The thesis's bending-actuator designs (Fig. 5.1-5.3).
///
/// The thesis gives no dimensions for its bending actuator; the presets use
/// 11 disks of 10 mm diameter, 3 mm apart (30 mm backbone), 12 rim notches
/// 30 deg apart starting at 15 deg, and zig-zag fibers with offset angle
/// `beta = 30 deg` (docs/MODEL-bend.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Preset {
    /// One mirror pair (A1 at 0 deg, B1 at 180 deg): 2 bending directions.
    OnePair,
    /// Two pairs, 90 deg apart: 4 bending directions.
    TwoPair,
    /// Three pairs, 60 deg apart: 6 bending directions (Fig. 5.3).
    ThreePair,
}

impl Preset {
    /// All presets.
    pub const ALL: [Preset; 3] = [Preset::OnePair, Preset::TwoPair, Preset::ThreePair];

    /// The preset's name: `one-pair`, `two-pair`, `three-pair`.
    pub fn name(&self) -> &'static str {
        match self {
            Preset::OnePair => "one-pair",
            Preset::TwoPair => "two-pair",
            Preset::ThreePair => "three-pair",
        }
    }

    /// Look a preset up by name.
    ///
    /// ```
    /// use smact_bend::Preset;
    /// assert_eq!(Preset::from_name("two-pair").unwrap(), Preset::TwoPair);
    /// assert!(Preset::from_name("four-pair").unwrap_err().to_string().contains("one-pair"));
    /// ```
    pub fn from_name(name: &str) -> Result<Preset> {
        Preset::ALL
            .into_iter()
            .find(|p| p.name() == name)
            .ok_or_else(|| BendError::UnknownPreset {
                name: name.to_string(),
                allowed: Preset::ALL.map(|p| p.name()).join(", "),
            })
    }

    /// The preset as a configuration (print it to start a custom design).
    pub fn config(&self) -> BendConfig {
        let pairs = match self {
            Preset::OnePair => 1,
            Preset::TwoPair => 2,
            Preset::ThreePair => 3,
        };
        BendConfig {
            disks: DisksConfig::Regular {
                count: 11,
                spacing_mm: 3.0,
                diameter_mm: 10.0,
                notch_count: 12,
                first_notch_deg: 15.0,
            },
            weave: WeaveConfig::BendingPairs {
                pairs,
                beta_deg: 30.0,
                first_pair_deg: 0.0,
            },
            backbone: None,
            fibers: None,
        }
    }

    /// The preset actuator.
    pub fn actuator(&self) -> Actuator {
        self.config()
            .build()
            .expect("presets are valid (checked by the crate's tests)")
    }
}

impl std::str::FromStr for Preset {
    type Err = BendError;
    fn from_str(s: &str) -> Result<Preset> {
        Preset::from_name(s)
    }
}
