//! Quasi-static torque-angle model of the bending actuator: how far, and
//! toward where, it bends when some fibers are heated (the thesis's
//! Section 5.2 kinematics closed by the statics that its Chapter 6 leaves as
//! future work: "Further work needs to be done to establish the torque-angle
//! relationship of the bending actuator").
//!
//! Model (docs/MODEL-bend.md, "Statics (torque-angle)"):
//! - the backbone (rubber tube) is a linear elastic beam of bending stiffness
//!   `EI`, bent with constant curvature `kappa = theta / L`: its moment is
//!   `EI theta / L` and its strain energy `EI theta^2 / (2 L)`;
//! - fiber `i` (whole wire, bottom to top disk) has strain
//!   `eps_i = prestrain + strain change of the kinematics` (Eq. 5.1-5.9) and
//!   tension `t_i = max(sigma_i(eps_i), 0) * area` (a slack fiber pulls
//!   nothing), with `sigma_i` the fiber model's major-loop stress at the
//!   fiber's temperature including stress-induced Martensite (Eq. 3.9-3.13,
//!   `FiberModel::stress_at_temperature`, heating branch; an unheated fiber
//!   at ambient is cold Martensite);
//! - equilibrium is stationarity of the potential
//!   `U(theta, psi) = EI theta^2/(2L) + sum_i W_i(l_i)`, `dW_i/dl = t_i`:
//!   `dU/dtheta = EI theta/L + sum_i t_i dl_i/dtheta = 0` (the fibers' moment
//!   `-sum t_i dl_i/dtheta` balances the tube's) and
//!   `dU/dpsi = sum_i t_i dl_i/dpsi = 0`. The length derivatives are the
//!   kinematics' exact rates (`Actuator::fiber_length_rates_into`: the
//!   chain rule through the constant-curvature backbone, module `bent`),
//!   from the same pose whose lengths give the strains, so one moment costs
//!   one pose. `dU/dpsi` at a root of the moment makes no pose and solves
//!   no stress again: it adds the rates `dl/dpsi` to the pose of the root's
//!   own moment and takes the tensions solved there (the latest moment of
//!   each sign is kept, which holds the two ends of the root's bracket).
//!
//! Solution: for each psi of a grid, theta*(psi) is the first root of
//! `-dU/dtheta` from 0 upward (scan, then Illinois regula falsi of `smact-root`
//! to 1e-10 rad): the first stable
//! equilibrium reached from straight. The psi kept is the grid point of least
//! potential `U(theta*(psi), psi)`, refined by Illinois on the sign change of
//! `dU/dpsi` next to it; the grid's own solves at that point and its
//! neighbours, and the one at the refined root, are reused, not redone.
//! `dU/dpsi` at theta* (`= dE/dpsi`, the envelope theorem) is taken at
//! every grid point, and the potential (a Simpson rule, 16 stress solves
//! per fiber) only at the points next to a turn of it from - to +, the
//! grid's local minima, which hold the least of the grid
//! (`local_minimum_candidates`).
//!
//! Precision: the moment carries the noise of the stress solve's 1e-9
//! relative tolerance (up to ~1e-9 * 4 N * 5 mm ~ 2e-8 N mm on the
//! presets; the exact length rates add only round-off) against a slope of
//! ~80 N mm/rad, so a root is defined to a few 1e-10 rad, about the 1e-10
//! rad bracket; any change of evaluation points moves theta and psi by that
//! much (docs/PERFORMANCE.md, "Bending statics").

use smact_fiber::{Branch, FiberModel, Material, Range};
use std::convert::Infallible;

use smact_root::Point;

use crate::bent::{FiberLengths, LengthRates};
use crate::error::{BendError, Result, finite, positive};
use crate::geometry::Actuator;
use crate::pose::{Bend, BendAngle};

/// The backbone tube (`[backbone]` table): a linear elastic beam.
///
/// The bending stiffness is `EI = E * pi (OD^4 - ID^4) / 64` unless
/// `bending_stiffness_n_mm2` is given, which then wins.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BackboneConfig {
    /// Young's modulus of the tube, MPa (default 5, a silicone rubber).
    pub youngs_modulus_mpa: f64,
    /// Outer diameter of the tube, mm (default 4).
    pub outer_diameter_mm: f64,
    /// Inner diameter of the tube, mm, 0 for a solid rod (default 2).
    pub inner_diameter_mm: f64,
    /// Bending stiffness EI given directly, N mm^2 (default: none; computed
    /// from the modulus and diameters).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bending_stiffness_n_mm2: Option<f64>,
}

impl Default for BackboneConfig {
    fn default() -> Self {
        BackboneConfig {
            youngs_modulus_mpa: 5.0,
            outer_diameter_mm: 4.0,
            inner_diameter_mm: 2.0,
            bending_stiffness_n_mm2: None,
        }
    }
}

impl BackboneConfig {
    /// A tube with bending stiffness `ei_n_mm2` given directly.
    pub fn with_stiffness(ei_n_mm2: f64) -> Self {
        BackboneConfig {
            bending_stiffness_n_mm2: Some(ei_n_mm2),
            ..BackboneConfig::default()
        }
    }

    /// Validated bending stiffness EI, N mm^2; errors name the field.
    ///
    /// ```
    /// use smact_bend::BackboneConfig;
    /// let tube = BackboneConfig { youngs_modulus_mpa: 5.0, outer_diameter_mm: 4.0,
    ///     inner_diameter_mm: 2.0, bending_stiffness_n_mm2: None };
    /// // 5 MPa * pi (256 - 16) / 64 mm^4 = 58.9 N mm^2
    /// assert!((tube.bending_stiffness_n_mm2().unwrap() - 58.905).abs() < 1e-3);
    /// let bad = BackboneConfig { inner_diameter_mm: 5.0, ..tube };
    /// assert!(bad.bending_stiffness_n_mm2().unwrap_err().to_string()
    ///     .contains("backbone.inner_diameter_mm = 5 is invalid"));
    /// ```
    pub fn bending_stiffness_n_mm2(&self) -> Result<f64> {
        // Ranges (docs/RELIABILITY.md): from soft silicone (1 MPa) to steel
        // (2e5 MPa) and beyond, tubes from 10 um to 1 m across; they keep
        // E*pi*d^4/64 finite.
        if let Some(ei) = self.bending_stiffness_n_mm2 {
            return within(
                "backbone.bending_stiffness_n_mm2",
                ei,
                Range::new(1e-9, 1e18, "N mm^2", "the default tube's is 58.9"),
            );
        }
        let e = within(
            "backbone.youngs_modulus_mpa",
            self.youngs_modulus_mpa,
            Range::new(1e-3, 1e6, "MPa", "silicone 1-10, steel 2e5"),
        )?;
        let od = within(
            "backbone.outer_diameter_mm",
            self.outer_diameter_mm,
            Range::new(0.01, 1000.0, "mm", "the default tube's is 4"),
        )?;
        let id = finite("backbone.inner_diameter_mm", self.inner_diameter_mm)?;
        if !(0.0..od).contains(&id) {
            return Err(BendError::OutOfRange {
                field: "backbone.inner_diameter_mm".into(),
                value: id,
                allowed: format!(">= 0 and below backbone.outer_diameter_mm ({od} mm)"),
            });
        }
        Ok(e * std::f64::consts::PI * (od.powi(4) - id.powi(4)) / 64.0)
    }
}

/// `value` within its documented range, else an error naming `field`.
fn within(field: &str, value: f64, range: Range) -> Result<f64> {
    if range.contains(value) {
        Ok(value)
    } else {
        Err(BendError::OutOfRange {
            field: field.into(),
            value,
            allowed: range.bounds(),
        })
    }
}

/// The fibers' alloy (`material` key of the `[fibers]` table): a built-in
/// material preset by name (`material = "thesis-niti-fitted"`, see
/// `smact_fiber::PRESET_NAMES`) or a whole material inline
/// (`[fibers.material]` with the keys of a material TOML file): the fiber
/// crate's [`smact_fiber::MaterialChoice`], the same TOML as an actuator's
/// `material`.
pub type FiberMaterial = smact_fiber::MaterialChoice;

/// The fibers' material, validated; errors name `fibers.material`.
///
/// ```
/// use smact_bend::statics::{FiberMaterial, resolve_material};
/// let m = resolve_material(&FiberMaterial::Preset("thesis-niti-fitted".into())).unwrap();
/// assert_eq!(m.name, "thesis-niti-fitted");
/// let err = resolve_material(&FiberMaterial::Preset("unobtainium".into())).unwrap_err();
/// assert!(err.to_string().contains("fibers.material"), "{err}");
/// ```
pub fn resolve_material(choice: &FiberMaterial) -> Result<Material> {
    let m = choice.material().map_err(material_error)?;
    m.validate().map_err(material_error)?;
    Ok(m)
}

/// A material that does not resolve or validate, as a config error naming
/// `fibers.material`.
fn material_error(e: smact_fiber::FiberError) -> BendError {
    BendError::Parse {
        message: format!("fibers.material: {e}"),
    }
}

/// How the fibers are mounted (`[fibers]` table): wire of a chosen alloy
/// (default thesis NiTi, `Material::thesis_niti`) drawn to a chosen
/// diameter, pre-stretched in Martensite on the straight actuator.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FiberMountConfig {
    /// Strain of every fiber on the straight actuator, dimensionless
    /// (default 0.02: mounted pre-stretched by 2 % in Martensite).
    pub prestrain: f64,
    /// Fiber diameter, mm (default 0.1, the thesis's 100 um wire). The
    /// material is redrawn to it (`Material::with_diameter`), whatever the
    /// diameter the material itself states.
    pub diameter_mm: f64,
    /// The fibers' alloy: a material preset name or an inline material table
    /// (default: none, thesis NiTi, `thesis-niti`). The statics use its
    /// stress-strain law, transformation temperatures, stress coefficient and
    /// ambient temperature; its thermal and electrical data play no part.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub material: Option<FiberMaterial>,
}

impl Default for FiberMountConfig {
    fn default() -> Self {
        FiberMountConfig {
            prestrain: 0.02,
            diameter_mm: 0.1,
            material: None,
        }
    }
}

/// Everything the statics needs besides the geometry, validated.
#[derive(Debug, Clone)]
pub struct StaticsModel {
    bending_stiffness_n_mm2: f64,
    prestrain: f64,
    area_mm2: f64,
    ambient_c: f64,
    material: Material,
    fiber: FiberModel,
}

/// Largest total bend searched, rad (180 deg, as the reach's default cap).
pub const STATICS_ANGLE_CAP_RAD: f64 = std::f64::consts::PI;

/// A solved theta below this counts as straight, rad: where the fibers'
/// moments cancel at theta = 0 (a symmetric load) their sum is round-off,
/// `~t * 1e-15 mm ~ 1e-14 N mm` from the exact length rates (the
/// central differences this once had: up to 1e-7 N mm), against a
/// restoring slope of order `t r^2 / L ~ 1 N mm/rad`, so a spurious root
/// sits far below 1e-7 rad; no bend of interest is that small (a 30 mm
/// actuator's tip moves 3 nm).
pub const STRAIGHT_BELOW_RAD: f64 = 1e-7;

/// The angle roots (Illinois) stop at this bracket width, rad.
const ANGLE_TOL_RAD: f64 = 1e-10;

/// Steps of the theta scan that brackets the first equilibrium.
const THETA_SCAN_STEPS: usize = 90;

/// Psi grid points over a full turn.
const PSI_GRID: usize = 72;

/// Simpson intervals for a fiber's strain energy (only ranks the
/// candidate psi, so modest accuracy suffices).
const ENERGY_INTERVALS: usize = 16;

impl StaticsModel {
    /// Build from the backbone and fiber-mount configs; errors name the field.
    /// The fibers' alloy is `fibers.material` (default thesis NiTi) drawn to
    /// `fibers.diameter_mm`.
    pub fn new(backbone: &BackboneConfig, fibers: &FiberMountConfig) -> Result<StaticsModel> {
        StaticsModel::build(backbone, fibers, None)
    }

    /// As [`StaticsModel::new`] with the fibers' alloy given by the caller:
    /// `material` replaces `fibers.material` and is drawn to
    /// `fibers.diameter_mm` (`Material::with_diameter`).
    ///
    /// ```
    /// use smact_bend::{BackboneConfig, FiberMountConfig, StaticsModel};
    /// use smact_fiber::Material;
    /// let m = StaticsModel::with_material(&BackboneConfig::default(),
    ///     &FiberMountConfig::default(), &Material::thesis_niti_fitted())?;
    /// assert_eq!(m.material().name, "thesis-niti-fitted");
    /// assert_eq!(m.material().diameter_mm, 0.1);
    /// # Ok::<(), smact_bend::BendError>(())
    /// ```
    pub fn with_material(
        backbone: &BackboneConfig,
        fibers: &FiberMountConfig,
        material: &Material,
    ) -> Result<StaticsModel> {
        StaticsModel::build(backbone, fibers, Some(material))
    }

    fn build(
        backbone: &BackboneConfig,
        fibers: &FiberMountConfig,
        material: Option<&Material>,
    ) -> Result<StaticsModel> {
        let ei = backbone.bending_stiffness_n_mm2()?;
        let pre = finite("fibers.prestrain", fibers.prestrain)?;
        if !(0.0..=0.1).contains(&pre) {
            return Err(BendError::OutOfRange {
                field: "fibers.prestrain".into(),
                value: pre,
                allowed: "in [0, 0.1] (a strain, not percent)".into(),
            });
        }
        let d = positive("fibers.diameter_mm", fibers.diameter_mm)?;
        let alloy = match (material, &fibers.material) {
            (Some(m), _) => {
                m.validate().map_err(material_error)?;
                m.clone()
            }
            (None, Some(choice)) => resolve_material(choice)?,
            (None, None) => Material::thesis_niti(),
        };
        let material = alloy.with_diameter(d);
        let fiber = FiberModel::new(&material).map_err(|e| BendError::OutOfRange {
            field: "fibers.diameter_mm".into(),
            value: d,
            allowed: format!("a valid fiber ({e})"),
        })?;
        Ok(StaticsModel {
            bending_stiffness_n_mm2: ei,
            prestrain: pre,
            area_mm2: material.area_mm2(),
            ambient_c: material.ambient_c,
            material,
            fiber,
        })
    }

    /// The fibers' material, drawn to the mounted diameter.
    pub fn material(&self) -> &Material {
        &self.material
    }

    /// Backbone bending stiffness EI, N mm^2.
    pub fn bending_stiffness_n_mm2(&self) -> f64 {
        self.bending_stiffness_n_mm2
    }

    /// Fiber strain on the straight actuator.
    pub fn prestrain(&self) -> f64 {
        self.prestrain
    }

    /// Ambient temperature of unheated fibers, degC (the material's; 25 for
    /// thesis NiTi).
    pub fn ambient_c(&self) -> f64 {
        self.ambient_c
    }

    /// Fiber cross-section, mm^2.
    pub fn fiber_area_mm2(&self) -> f64 {
        self.area_mm2
    }

    /// The fiber model (the chosen material at the chosen diameter).
    pub fn fiber_model(&self) -> &FiberModel {
        &self.fiber
    }

    /// Stress of a fiber at `temperature_c` and whole-fiber strain `strain`,
    /// MPa: the heating branch of the major loop, stress-induced Martensite
    /// included; a fiber in compression is slack (0).
    pub fn fiber_stress_mpa(&self, temperature_c: f64, strain: f64) -> f64 {
        if strain <= 0.0 {
            return 0.0;
        }
        self.fiber
            .stress_at_temperature(temperature_c, strain, Branch::Heating)
            .max(0.0)
    }

    /// Tension of a fiber, N (see [`StaticsModel::fiber_stress_mpa`]).
    pub fn fiber_tension_n(&self, temperature_c: f64, strain: f64) -> f64 {
        self.fiber_stress_mpa(temperature_c, strain) * self.area_mm2
    }

    /// Strain energy per unit straight length of a fiber stretched from the
    /// prestrain to `strain`, N (= N mm / mm), Simpson's rule;
    /// `prestrain_tension_n` is the fiber's tension at the prestrain (the
    /// first node, the same for every pose: solved once by the caller).
    fn energy_density(&self, temperature_c: f64, strain: f64, prestrain_tension_n: f64) -> f64 {
        let a = self.prestrain;
        let h = (strain - a) / ENERGY_INTERVALS as f64;
        if h == 0.0 {
            return 0.0;
        }
        let mut sum = prestrain_tension_n;
        for k in 1..=ENERGY_INTERVALS {
            let w = if k == ENERGY_INTERVALS {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            sum += w * self.fiber_tension_n(temperature_c, a + h * k as f64);
        }
        sum * h / 3.0
    }
}

/// One fiber in the equilibrium pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FiberLoad {
    /// Temperature of the fiber, degC.
    pub temperature_c: f64,
    /// Strain change from the straight actuator (the kinematics).
    pub strain_change: f64,
    /// Whole-fiber strain: prestrain + strain change.
    pub strain: f64,
    /// Stress, MPa (0 if slack).
    pub stress_mpa: f64,
    /// Tension, N (0 if slack).
    pub tension_n: f64,
    /// Martensite fraction consistent with the stress and temperature.
    pub rm: f64,
}

/// The solved equilibrium.
#[derive(Debug, Clone, PartialEq)]
pub struct Equilibrium {
    /// The bend: axis psi and the total angle theta (`BendAngle::Total`).
    pub bend: Bend,
    /// Backbone moment `EI theta / L` at the solution, N mm; equals the
    /// fibers' moment about the bending axis.
    pub tube_moment_n_mm: f64,
    /// Residual `dU/dpsi / theta` at the solution, N mm (0 at an exact
    /// equilibrium; reported for checking).
    pub axis_residual_n_mm: f64,
    /// True if the fibers' moment still exceeded the tube's at
    /// [`STATICS_ANGLE_CAP_RAD`]: theta is the cap, not an equilibrium.
    pub capped: bool,
    /// Every fiber, in weave order.
    pub fibers: Vec<FiberLoad>,
}

impl Equilibrium {
    /// Total bend angle theta, rad.
    pub fn angle_rad(&self) -> f64 {
        self.bend.angle.value_rad()
    }

    /// Bending-axis angle psi in [0, 2 pi), rad.
    pub fn axis_rad(&self) -> f64 {
        self.bend.axis_rad.rem_euclid(std::f64::consts::TAU)
    }

    /// In-plane direction the actuator bends toward (psi - 90 deg) in
    /// [0, 2 pi), rad.
    pub fn bend_direction_rad(&self) -> f64 {
        (self.bend.axis_rad - std::f64::consts::FRAC_PI_2).rem_euclid(std::f64::consts::TAU)
    }
}

/// Scratch pose for the solver (reused; the search allocates nothing per
/// evaluation).
struct Work<'a> {
    act: &'a Actuator,
    model: &'a StaticsModel,
    temps: &'a [f64],
    /// Each fiber's tension on the straight actuator (at the prestrain), N:
    /// every direction's first moment is taken there.
    straight_tension_n: Vec<f64>,
    /// The fibers' moment on the straight actuator about the axes psi = 0
    /// and psi = 90 deg, N mm (see [`Work::straight_moment`]).
    straight_moments_n_mm: (f64, f64),
    /// Where every pose is made (and its tensions solved, if asked). Boxed,
    /// as are the kept ones, so that keeping a moment swaps two pointers.
    scratch: Box<Kept>,
    /// The latest moment with `-dU/dtheta > 0` (index 0) and the latest
    /// with `-dU/dtheta <= 0` (index 1), kept for [`Work::axis_force`]: a
    /// root found on the moment's sign (the theta scan, then Illinois) is an
    /// end of its last bracket, and each end is the latest moment of its
    /// sign (Illinois's `lo` where `-M < 0`, `hi` where `-M >= 0`).
    latest: [Box<Kept>; 2],
}

/// A pose (fiber lengths and strains) and the fibers' tensions in it.
#[derive(Default)]
struct Kept {
    /// The `(psi, theta)` of the pose, as bits: set for a kept moment.
    at: Option<(u64, u64)>,
    pose: FiberLengths,
    /// Each fiber's tension in the pose, N.
    tensions_n: Vec<f64>,
}

/// The key of a pose at `(psi, theta)`: the same bits, the same pose.
fn pose_key(psi: f64, theta: f64) -> (u64, u64) {
    (psi.to_bits(), theta.to_bits())
}

impl<'a> Work<'a> {
    fn new(act: &'a Actuator, model: &'a StaticsModel, temps: &'a [f64]) -> Work<'a> {
        let mut w = Work {
            act,
            model,
            temps,
            straight_tension_n: temps
                .iter()
                .map(|&t_c| model.fiber_tension_n(t_c, model.prestrain))
                .collect(),
            straight_moments_n_mm: (0.0, 0.0),
            scratch: Box::default(),
            latest: Default::default(),
        };
        w.straight_moments_n_mm = (
            w.net_moment(0.0, 0.0),
            w.net_moment(std::f64::consts::FRAC_PI_2, 0.0),
        );
        w
    }

    /// `-dU/dtheta` at theta = 0 about the axis psi, N mm, from the two
    /// axes of [`Work::new`]: every direction shares the straight pose, and
    /// there a notch's velocity in theta is linear in the axis `u` and the
    /// bend direction `b` (module `pose`: `Q_i = I`, `w_j = d_j Y`,
    /// `w'_j = d_j b / 2`), which are `cos psi (u, b)(0) + sin psi (u,
    /// b)(90 deg)`; so are the length rates and the moment (the tube's is 0
    /// at theta = 0). Equal to the direct moment within round-off (tested).
    fn straight_moment(&self, psi: f64) -> f64 {
        let (s, c) = psi.sin_cos();
        let (m0, m90) = self.straight_moments_n_mm;
        c * m0 + s * m90
    }

    /// Per grid psi `k * 2 pi / PSI_GRID`: (theta*, capped, `dU/dpsi` at
    /// theta*; 0 where straight).
    fn psi_grid(&mut self) -> Vec<(f64, bool, f64)> {
        let step = std::f64::consts::TAU / PSI_GRID as f64;
        (0..PSI_GRID)
            .map(|k| {
                let psi = step * k as f64;
                let (theta, capped) = self.solve_angle(psi);
                let g = if theta == 0.0 {
                    0.0
                } else {
                    self.axis_force(psi, theta)
                };
                (theta, capped, g)
            })
            .collect()
    }

    /// Fiber lengths and strains at (psi, theta) in the scratch pose, and
    /// their rates if asked.
    fn bend(&mut self, psi: f64, theta: f64, rates: Option<LengthRates>) {
        let b = Bend {
            axis_rad: psi,
            angle: BendAngle::Total(theta),
        };
        // Angles are kept within the cap, far below the segment limit.
        match rates {
            Some(r) => self
                .act
                .fiber_length_rates_into(&b, r, &mut self.scratch.pose),
            None => self.act.fiber_lengths_into(&b, &mut self.scratch.pose),
        }
        .expect("statics angles stay below the segment limit");
    }

    /// Tension of fiber `f` in the scratch pose, N.
    fn tension(&self, f: usize) -> f64 {
        let strain = self.scratch.pose.fiber_strain(f);
        if strain == 0.0 {
            return self.straight_tension_n[f];
        }
        self.model
            .fiber_tension_n(self.temps[f], self.model.prestrain + strain)
    }

    /// Every fiber's tension in the scratch pose, into its `tensions_n`.
    fn solve_tensions(&mut self) {
        let mut t = std::mem::take(&mut self.scratch.tensions_n);
        t.clear();
        t.extend((0..self.temps.len()).map(|f| self.tension(f)));
        self.scratch.tensions_n = t;
    }

    /// `-dU/dtheta`: fibers' moment minus the tube's, N mm, from one pose
    /// and its exact length rates `dl/dtheta`; the pose and its tensions
    /// are kept as the latest moment of its sign ([`Work::latest`]).
    fn net_moment(&mut self, psi: f64, theta: f64) -> f64 {
        self.bend(psi, theta, Some(LengthRates::Angle));
        self.solve_tensions();
        let s = &self.scratch;
        let mut m = 0.0;
        for (f, &t) in s.tensions_n.iter().enumerate() {
            if t == 0.0 {
                continue;
            }
            m -= t * s.pose.fiber_angle_rate_mm(f);
        }
        let m = m - self.model.bending_stiffness_n_mm2 * theta / self.act.length_mm();
        self.scratch.at = Some(pose_key(psi, theta));
        // Index 0 if m > 0, else 1 (a NaN too, as Illinois puts it at `hi`).
        std::mem::swap(
            &mut self.scratch,
            &mut self.latest[usize::from(m <= 0.0 || m.is_nan())],
        );
        m
    }

    /// `dU/dpsi`, N mm, at (psi, theta), from the exact length rates
    /// `dl/dpsi` of the pose there: a kept moment's pose and tensions if
    /// one is at (psi, theta) (the same bits as made again), else a pose
    /// made without the rates in theta.
    fn axis_force(&mut self, psi: f64, theta: f64) -> f64 {
        let act = self.act;
        let at = Some(pose_key(psi, theta));
        let kept = match self.latest.iter().position(|k| k.at == at) {
            Some(i) => &mut self.latest[i],
            None => {
                self.bend(psi, theta, None);
                self.solve_tensions();
                &mut self.scratch
            }
        };
        act.add_fiber_axis_rates(&mut kept.pose);
        let mut g = 0.0;
        for (f, &t) in kept.tensions_n.iter().enumerate() {
            g += t * kept.pose.fiber_axis_rate_mm(f);
        }
        g
    }

    /// Potential energy U(theta, psi) relative to the straight actuator, N mm.
    fn energy(&mut self, psi: f64, theta: f64) -> f64 {
        self.bend(psi, theta, None);
        let mut u = 0.5 * self.model.bending_stiffness_n_mm2 * theta * theta / self.act.length_mm();
        for (f, &t_c) in self.temps.iter().enumerate() {
            let eps = self.model.prestrain + self.scratch.pose.fiber_strain(f);
            u += self.act.straight_fiber_mm(f)
                * self
                    .model
                    .energy_density(t_c, eps, self.straight_tension_n[f]);
        }
        u
    }

    /// First equilibrium theta >= 0 at `psi` and whether the cap was hit.
    fn solve_angle(&mut self, psi: f64) -> (f64, bool) {
        let m0 = self.straight_moment(psi);
        if m0 <= 0.0 {
            return (0.0, false);
        }
        let step = STATICS_ANGLE_CAP_RAD / THETA_SCAN_STEPS as f64;
        let (mut lo, mut m_lo) = (0.0, m0);
        for k in 1..=THETA_SCAN_STEPS {
            let hi = step * k as f64;
            let m_hi = self.net_moment(psi, hi);
            if m_hi <= 0.0 {
                // Illinois on -M (increasing through the first stable
                // equilibrium), to a bracket of ANGLE_TOL_RAD.
                let Ok(r) = smact_root::illinois(
                    |t| Ok::<f64, Infallible>(-self.net_moment(psi, t)),
                    Point { x: lo, f: -m_lo },
                    Point { x: hi, f: -m_hi },
                    0.0,
                    ANGLE_TOL_RAD,
                    200,
                );
                return (r.x, false);
            }
            (lo, m_lo) = (hi, m_hi);
        }
        (STATICS_ANGLE_CAP_RAD, true)
    }
}

/// Grid indices next to a turn of `dE/dpsi` from - to + (index order, round
/// the turn), where `grid[k].2` is `dE/dpsi = dU/dpsi` at `theta*(psi_k)`
/// (the envelope theorem: `dU/dtheta = 0` there), 0 where straight: the
/// pairs `(k, k+1)` with `g_k < 0 <= g_{k+1}` or `g_k <= 0 < g_{k+1}`, and
/// every bent point with `g_k = 0`.
///
/// The grid point of least `E(psi) = U(theta*(psi), psi)` is among them if
/// `E` has at most one critical point between neighbouring grid points
/// (the resolution the 5 deg grid's ranking assumes anyway): at that point
/// `E_k <= E_{k-1}, E_{k+1}`; if `g_k < 0`, `E` falls from `psi_k` and is
/// back up by `psi_{k+1}`, so it passes one minimum in between and rises
/// into `psi_{k+1}` (`g_{k+1} >= 0`), and likewise below for `g_k > 0`. So
/// only these few need the potential's Simpson rule (16 stress solves per
/// fiber), and the least of them is the least of the grid.
fn local_minimum_candidates(grid: &[(f64, bool, f64)]) -> Vec<usize> {
    let n = grid.len();
    let g = |k: usize| grid[k % n].2;
    let turns = |k: usize| {
        let (a, b) = (g(k), g(k + 1));
        (a < 0.0 && b >= 0.0) || (a <= 0.0 && b > 0.0)
    };
    (0..n)
        .filter(|&k| turns(k) || turns(k + n - 1) || (grid[k].0 > 0.0 && grid[k].2 == 0.0))
        .collect()
}

/// The temperatures a heated fiber of the statics may have, degC: -100 to
/// 500, the span over which the phase model and its stress solve are used
/// here (the transformation lies between); the one rule of
/// [`solve_equilibrium`] and of the CLI's `bend --heat`.
pub const FIBER_TEMPERATURE_RANGE_C: smact_fiber::Range = smact_fiber::Range::new(
    -100.0,
    500.0,
    "degC",
    "the span of the statics' phase model",
);

/// Solve the quasi-static equilibrium of `actuator` with fiber `i` at
/// `temperatures_c[i]` degC (weave order; use the model's ambient for an
/// unheated fiber).
///
/// ```
/// use smact_bend::{Preset, StaticsModel, BackboneConfig, FiberMountConfig, solve_equilibrium};
/// let act = Preset::TwoPair.actuator();
/// let model = StaticsModel::new(&BackboneConfig::default(), &FiberMountConfig::default())?;
/// let mut temps = vec![model.ambient_c(); 4];
/// temps[act.weave().fiber_index("A1").unwrap()] = 150.0;
/// let eq = solve_equilibrium(&act, &model, &temps)?;
/// // A1 sits at 0 deg: the actuator bends toward it (psi near 90 deg).
/// assert!(eq.angle_rad() > 0.0);
/// assert!((eq.axis_rad().to_degrees() - 90.0).abs() < 5.0);
/// # Ok::<(), smact_bend::BendError>(())
/// ```
pub fn solve_equilibrium(
    actuator: &Actuator,
    model: &StaticsModel,
    temperatures_c: &[f64],
) -> Result<Equilibrium> {
    let n = actuator.weave().fibers().len();
    if temperatures_c.len() != n {
        return Err(BendError::CountOutOfRange {
            field: "fiber temperatures".into(),
            value: temperatures_c.len(),
            allowed: format!("one per fiber ({n})"),
        });
    }
    for (f, &t) in temperatures_c.iter().enumerate() {
        let field = format!(
            "temperature of fiber \"{}\" (degC)",
            actuator.weave().fibers()[f].name
        );
        finite(&field, t)?;
        within(&field, t, FIBER_TEMPERATURE_RANGE_C)?;
    }
    let mut w = Work::new(actuator, model, temperatures_c);
    let step = std::f64::consts::TAU / PSI_GRID as f64;
    let grid = w.psi_grid();
    // The potential ranks only the grid's local minima in psi (see
    // `local_minimum_candidates`); if there are none, every grid point.
    let candidates = local_minimum_candidates(&grid);
    let energy_at = |w: &mut Work, k: usize| w.energy(step * k as f64, grid[k].0);
    let ks = if candidates.is_empty() {
        (0..PSI_GRID).collect()
    } else {
        candidates
    };
    let ranked: Vec<(usize, f64)> = ks.into_iter().map(|k| (k, energy_at(&mut w, k))).collect();
    let &(best, _) = ranked
        .iter()
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .expect("the psi grid is not empty");
    let (theta0, capped0, _) = grid[best];
    let theta0 = if theta0 < STRAIGHT_BELOW_RAD {
        0.0
    } else {
        theta0
    };
    let (mut psi, mut theta, mut capped) = (step * best as f64, theta0, capped0);
    if theta > 0.0 {
        // dE/dpsi = dU/dpsi at theta*(psi): refine where it turns - to +.
        // Every solve is kept, so the grid's thetas (the best point and its
        // neighbours) and the root's are not solved again.
        let mut solved: Vec<(f64, f64, bool)> = Vec::with_capacity(32);
        let de = |w: &mut Work, solved: &mut Vec<(f64, f64, bool)>, p: f64| {
            let (t, c) = w.solve_angle(p);
            solved.push((p, t, c));
            if t == 0.0 { 0.0 } else { w.axis_force(p, t) }
        };
        // At a grid point (index taken round the turn): the grid's own.
        let de_grid = |k: isize| grid[k.rem_euclid(PSI_GRID as isize) as usize].2;
        let best = best as isize;
        let g0 = de_grid(best);
        let bracket = if g0 > 0.0 {
            Some((best - 1, best))
        } else if g0 < 0.0 {
            Some((best, best + 1))
        } else {
            None
        };
        if let Some((ka, kb)) = bracket {
            // One end is the best point itself, whose dU/dpsi is g0.
            let (da, db) = if ka == best {
                (g0, de_grid(kb))
            } else {
                (de_grid(ka), g0)
            };
            // The bracket's ends are the grid points `step * k` (the best
            // one is `psi` itself; the other is `psi -/+ step` within
            // rounding).
            let (a, b) = (step * ka as f64, step * kb as f64);
            let at_grid = |k: isize| {
                let g = grid[k.rem_euclid(PSI_GRID as isize) as usize];
                (g.0, g.1)
            };
            if da < 0.0 && db > 0.0 {
                let Ok(r) = smact_root::illinois(
                    |m| Ok::<f64, Infallible>(de(&mut w, &mut solved, m)),
                    Point { x: a, f: da },
                    Point { x: b, f: db },
                    0.0,
                    ANGLE_TOL_RAD,
                    200,
                );
                psi = r.x;
                let (t, c) = match solved.iter().rev().find(|s| s.0 == psi) {
                    Some(&(_, t, c)) => (t, c),
                    None if psi == a => at_grid(ka),
                    None if psi == b => at_grid(kb),
                    None => w.solve_angle(psi),
                };
                theta = if t < STRAIGHT_BELOW_RAD { 0.0 } else { t };
                capped = c;
            }
        }
    } else {
        psi = 0.0;
    }
    let psi = psi.rem_euclid(std::f64::consts::TAU);
    let axis_residual = if theta > 0.0 {
        w.axis_force(psi, theta) / theta
    } else {
        0.0
    };
    w.bend(psi, theta, None);
    let fibers = temperatures_c
        .iter()
        .enumerate()
        .map(|(f, &t_c)| {
            let change = w.scratch.pose.fiber_strain(f);
            let strain = model.prestrain + change;
            let stress = model.fiber_stress_mpa(t_c, strain);
            let rm = model
                .fiber
                .rm_at_temperature_stress(t_c, stress, Branch::Heating);
            FiberLoad {
                temperature_c: t_c,
                strain_change: change,
                strain,
                stress_mpa: stress,
                tension_n: stress * model.area_mm2,
                rm,
            }
        })
        .collect();
    Ok(Equilibrium {
        bend: Bend {
            axis_rad: psi,
            angle: BendAngle::Total(theta),
        },
        tube_moment_n_mm: model.bending_stiffness_n_mm2 * theta / actuator.length_mm(),
        axis_residual_n_mm: axis_residual,
        capped,
        fibers,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::Preset;

    /// Runs `check` on the statics work of each preset with one fiber heated
    /// to 150 degC (the default backbone and mounting).
    fn for_each_heated(mut check: impl FnMut(Preset, &str, &mut Work)) {
        for (preset, heated) in [
            (Preset::OnePair, "A1"),
            (Preset::TwoPair, "A1"),
            (Preset::TwoPair, "B2"),
            (Preset::ThreePair, "B3"),
        ] {
            let act = preset.actuator();
            let model = StaticsModel::new(&BackboneConfig::default(), &FiberMountConfig::default())
                .unwrap();
            let mut temps = vec![model.ambient_c(); act.weave().fibers().len()];
            temps[act.weave().fiber_index(heated).unwrap()] = 150.0;
            check(preset, heated, &mut Work::new(&act, &model, &temps));
        }
    }

    /// The straight moment from its two axes equals the direct one: both
    /// are sums of a few terms `t dl/dtheta` of ~3 N * 5 mm each, every one
    /// rounded to ~2e-15 N mm, through a few dozen operations: they agree
    /// to under 1e-13 N mm (1e-12 allowed, against moments of order 1).
    #[test]
    fn straight_moment_from_two_axes() {
        for_each_heated(|preset, heated, w| {
            let mut largest: f64 = 0.0;
            for k in 0..PSI_GRID {
                let psi = std::f64::consts::TAU * k as f64 / PSI_GRID as f64 + 0.01;
                let direct = w.net_moment(psi, 0.0);
                largest = largest.max(direct.abs());
                let combined = w.straight_moment(psi);
                assert!(
                    (combined - direct).abs() < 1e-12,
                    "{preset:?} {heated}, psi {psi}: {combined} vs {direct}"
                );
            }
            assert!(largest > 1e-3, "{preset:?} {heated}: a real moment");
        });
    }

    /// The theta root of every bent grid direction is one of the kept
    /// moments (the ends of its bracket), so `dU/dpsi` there makes no pose
    /// again; and it is the same bits as `dU/dpsi` from a pose made anew.
    #[test]
    fn axis_force_at_a_root_reuses_its_moment() {
        for_each_heated(|preset, heated, w| {
            let mut bent = 0;
            for k in 0..PSI_GRID {
                let psi = std::f64::consts::TAU * k as f64 / PSI_GRID as f64;
                let (theta, capped) = w.solve_angle(psi);
                if theta == 0.0 || capped {
                    continue;
                }
                bent += 1;
                let at = Some(pose_key(psi, theta));
                assert!(
                    w.latest.iter().any(|m| m.at == at),
                    "{preset:?} {heated}, psi {psi}: the root's moment is kept"
                );
                let kept = w.axis_force(psi, theta);
                for m in &mut w.latest {
                    m.at = None;
                }
                let anew = w.axis_force(psi, theta);
                assert_eq!(
                    kept.to_bits(),
                    anew.to_bits(),
                    "{preset:?} {heated}, psi {psi}"
                );
            }
            assert!(bent > 0, "{preset:?} {heated}: some directions bend");
        });
    }

    /// A preset, its heated fibers (name, degC) and a tube stiffness
    /// (default tube if none).
    type Load = (Preset, &'static [(&'static str, f64)], Option<f64>);

    /// The grid point of least potential among the local-minimum
    /// candidates is the least of the whole grid, on the presets under the
    /// loads the solver tests use and each fiber heated alone: the
    /// resolution assumption of `local_minimum_candidates` holds there.
    #[test]
    fn candidates_hold_the_least_grid_energy() {
        let loads: &[Load] = &[
            (Preset::OnePair, &[("A1", 150.0)], None),
            (Preset::TwoPair, &[("A1", 140.0)], None),
            (Preset::TwoPair, &[("A1", 150.0), ("A2", 110.0)], None),
            (Preset::TwoPair, &[("A1", 150.0)], Some(20.0)),
            (Preset::TwoPair, &[("A2", 150.0)], None),
            (Preset::TwoPair, &[("B1", 150.0)], None),
            (Preset::TwoPair, &[("B2", 130.0)], None),
            (Preset::ThreePair, &[("A1", 150.0)], None),
            (Preset::ThreePair, &[("A1", 130.0), ("B1", 100.0)], None),
            (Preset::ThreePair, &[("A1", 150.0)], Some(200.0)),
            (Preset::ThreePair, &[("B3", 150.0), ("A1", 120.0)], None),
        ];
        for &(preset, heated, ei) in loads {
            let act = preset.actuator();
            let tube = ei.map_or_else(BackboneConfig::default, BackboneConfig::with_stiffness);
            let model = StaticsModel::new(&tube, &FiberMountConfig::default()).unwrap();
            let mut temps = vec![model.ambient_c(); act.weave().fibers().len()];
            for &(name, c) in heated {
                temps[act.weave().fiber_index(name).unwrap()] = c;
            }
            let mut w = Work::new(&act, &model, &temps);
            let grid = w.psi_grid();
            let step = std::f64::consts::TAU / PSI_GRID as f64;
            let energies: Vec<f64> = (0..PSI_GRID)
                .map(|k| w.energy(step * k as f64, grid[k].0))
                .collect();
            let least = |ks: &mut dyn Iterator<Item = usize>| {
                ks.min_by(|&a, &b| energies[a].total_cmp(&energies[b]))
                    .unwrap()
            };
            let all = least(&mut (0..PSI_GRID));
            let candidates = local_minimum_candidates(&grid);
            assert!(!candidates.is_empty(), "{preset:?} {heated:?}");
            assert!(grid[all].0 > 0.01, "{preset:?} {heated:?}: bends");
            assert_eq!(
                least(&mut candidates.iter().copied()),
                all,
                "{preset:?} {heated:?}: candidates {candidates:?}"
            );
        }
    }
}
