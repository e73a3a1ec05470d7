//! Calibration of the phase and transformation-strain constants from
//! measured isobaric loops ([`IsobaricLoop`]): a Levenberg-Marquardt
//! least-squares fit of the model's strain ([`predict`]) to all loops at once.
//!
//! Fitted: `Ms, Mf, As, Af` (degC), `cm` (degC/MPa), `H_sat` and `sigma_t`
//! (MPa) of the transformation law; `kappa`, `Ep`, `Em` are held at the base
//! material's values (optionally `Em` is fitted too, [`FitOptions::fit_moduli`]).
//! See docs/MODEL-fit.md for the method and the results on the shipped data.
//!
//! * **Parametrisation.** The optimiser works on the centres and the log
//!   widths of the two transformation ranges, `(Ms+Mf)/2, ln(Ms-Mf),
//!   (As+Af)/2, ln(Af-As)`, so that `Mf < Ms` and `As < Af` always hold; on
//!   `ln sigma_t` (and `ln Ep`, `ln Em`) to keep them positive; `cm` and
//!   `H_sat` directly.
//! * **Bounds.** After the fit every parameter must lie in its plausible
//!   range ([`BOUNDS`]), else the fit is refused.
//! * **Starts** come from the data: the half-strain temperature and the
//!   10-90 % width of each branch of each file; `cm` from the slope of the
//!   half-strain temperatures against stress; `H_sat` from the cold strain less
//!   the elastic part.
//! * **Identifiability.** With loops at a single stress, `cm` only shifts all
//!   four temperatures together and `sigma_t` only scales `H_sat`: both are
//!   held at the base material's values (10 MPa when the base has no
//!   `sigma_t`) and a note says so. A Jacobian whose scaled normal matrix is
//!   numerically singular (reciprocal condition number below 1e-12) is refused.
//! * **Standard errors** from `s^2 (J^T J)^-1` with the Jacobian in the
//!   physical parameters at the optimum and `s^2` the residual variance
//!   (sum of squares over `N - p`); correlations from the same matrix,
//!   `|r| > 0.95` flagged as an unidentifiable pair.

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt};
use nalgebra::storage::Owned;
use nalgebra::{DMatrix, DVector, Dyn};

use crate::error::FiberError;
use crate::fiber::FiberModel;
use crate::isobaric::{IsobaricLoop, predict};
use crate::material::{Material, StrainLaw};
use crate::phase::PhaseModel;
use crate::stress_strain::StressStrain;

/// Options of [`fit_isobaric`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FitOptions {
    /// Austenite modulus to use, MPa (default: the base material's).
    pub ep_mpa: Option<f64>,
    /// Martensite modulus to use, MPa (default: the base material's).
    pub em_mpa: Option<f64>,
    /// Fit `Em` too, with `Ep` held (default false: isobaric loops measured
    /// from their hottest point see the moduli only through `1/Em - 1/Ep`,
    /// and identify even that poorly; see docs/MODEL-fit.md).
    pub fit_moduli: bool,
    /// Name of the fitted material (default `<base>-fitted`).
    pub name: Option<&'static str>,
}

/// Names (the material's TOML keys), units and plausible ranges of the
/// parameters, in the order of [`IsobaricFit::parameters`].
pub const BOUNDS: [(&str, &str, f64, f64); 9] = [
    ("ms_c", "C", -100.0, 250.0),
    ("mf_c", "C", -100.0, 250.0),
    ("as_c", "C", -100.0, 250.0),
    ("af_c", "C", -100.0, 250.0),
    ("cm_c_per_mpa", "C/MPa", 0.0, 1.0),
    ("transformation_strain", "-", 1e-4, 0.15),
    ("transformation_stress_mpa", "MPa", 0.1, 1e4),
    ("ep_mpa", "MPa", 1e3, 3e5),
    ("em_mpa", "MPa", 1e3, 3e5),
];

/// One parameter of a fit.
#[derive(Clone, Debug, PartialEq)]
pub struct FittedParameter {
    /// The material's TOML key (`ms_c`, `transformation_strain`, ...).
    pub name: &'static str,
    /// Unit ("C", "C/MPa", "MPa", "-").
    pub unit: &'static str,
    /// Fitted (or held) value.
    pub value: f64,
    /// Standard error (NaN when held, or when the fit ran it to where the
    /// data no longer depend on it; a note then says so).
    pub std_error: f64,
    /// Starting value.
    pub start: f64,
    /// Held at its start (not fitted).
    pub held: bool,
}

/// RMS strain error of one loop, by branch.
#[derive(Clone, Debug, PartialEq)]
pub struct LoopRms {
    /// The loop's label.
    pub label: String,
    /// Its mean stress, MPa.
    pub stress_mpa: f64,
    /// RMS of model minus measured strain on the heating branch.
    pub heating: f64,
    /// RMS on the cooling branch.
    pub cooling: f64,
}

/// Correlation of two fitted parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Correlation {
    /// First parameter.
    pub a: &'static str,
    /// Second parameter.
    pub b: &'static str,
    /// Correlation coefficient.
    pub r: f64,
    /// `|r| > 0.95`: the data do not separate the two.
    pub unidentifiable: bool,
}

/// Result of [`fit_isobaric`].
#[derive(Clone, Debug, PartialEq)]
pub struct IsobaricFit {
    /// The base material with the fitted values and the transformation law.
    pub material: Material,
    /// Every parameter, fitted or held, in the order of [`BOUNDS`].
    pub parameters: Vec<FittedParameter>,
    /// RMS strain per loop and branch.
    pub rms: Vec<LoopRms>,
    /// RMS strain over all rows.
    pub rms_total: f64,
    /// Correlations of the fitted parameters, largest `|r|` first (at most 10).
    pub correlations: Vec<Correlation>,
    /// Residual evaluations used by the optimiser.
    pub evaluations: usize,
    /// Remarks: held parameters, identifiability.
    pub notes: Vec<String>,
}

/// Physical parameters `[Ms, Mf, As, Af, cm, H_sat, sigma_t, Ep, Em]`.
type Phys = [f64; 9];

/// Internal coordinates from physical parameters.
fn to_internal(p: &Phys) -> Phys {
    [
        0.5 * (p[0] + p[1]),
        (p[0] - p[1]).ln(),
        0.5 * (p[2] + p[3]),
        (p[3] - p[2]).ln(),
        p[4],
        p[5],
        p[6].ln(),
        p[7].ln(),
        p[8].ln(),
    ]
}

fn to_physical(q: &Phys) -> Phys {
    let (wm, wa) = (q[1].exp(), q[3].exp());
    [
        q[0] + 0.5 * wm,
        q[0] - 0.5 * wm,
        q[2] - 0.5 * wa,
        q[2] + 0.5 * wa,
        q[4],
        q[5],
        q[6].exp(),
        q[7].exp(),
        q[8].exp(),
    ]
}

fn with_params(base: &Material, p: &Phys) -> Material {
    Material {
        strain_model: StrainLaw::Transformation,
        ms_c: p[0],
        mf_c: p[1],
        as_c: p[2],
        af_c: p[3],
        cm_c_per_mpa: p[4],
        transformation_strain: Some(p[5]),
        transformation_stress_mpa: Some(p[6]),
        ep_mpa: p[7],
        em_mpa: p[8],
        ..base.clone()
    }
}

struct Evaluator<'a> {
    loops: &'a [IsobaricLoop],
    base: Material,
    /// A validated model of the base; its phase and mechanics are replaced
    /// per evaluation (trial points are not validated).
    model: FiberModel,
    rows: usize,
}

impl Evaluator<'_> {
    fn model_at(&self, p: &Phys) -> FiberModel {
        let m = with_params(&self.base, p);
        FiberModel {
            phase: PhaseModel::from_material(&m),
            mech: StressStrain::from_material(&m),
            ..self.model
        }
    }

    fn residuals(&self, p: &Phys) -> Option<DVector<f64>> {
        let f = self.model_at(p);
        let mut r = Vec::with_capacity(self.rows);
        for l in self.loops {
            let pred = predict(&f, l);
            r.extend(pred.iter().zip(&l.samples).map(|(m, s)| m - s.strain));
        }
        r.iter()
            .all(|v| v.is_finite())
            .then(|| DVector::from_vec(r))
    }
}

/// Central-difference steps in internal coordinates.
const STEPS: Phys = [1e-3, 1e-5, 1e-3, 1e-5, 1e-6, 1e-6, 1e-5, 1e-5, 1e-5];

struct Problem<'a> {
    ev: Evaluator<'a>,
    /// Full internal vector; the free entries are `free`.
    q: Phys,
    free: Vec<usize>,
}

impl Problem<'_> {
    fn phys(&self) -> Phys {
        to_physical(&self.q)
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, x: &DVector<f64>) {
        for (k, &i) in self.free.iter().enumerate() {
            self.q[i] = x[k];
        }
    }

    fn params(&self) -> DVector<f64> {
        DVector::from_iterator(self.free.len(), self.free.iter().map(|&i| self.q[i]))
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        self.ev.residuals(&self.phys())
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        let mut j = DMatrix::zeros(self.ev.rows, self.free.len());
        for (k, &i) in self.free.iter().enumerate() {
            let (mut up, mut dn) = (self.q, self.q);
            up[i] += STEPS[i];
            dn[i] -= STEPS[i];
            let ru = self.ev.residuals(&to_physical(&up))?;
            let rd = self.ev.residuals(&to_physical(&dn))?;
            j.set_column(k, &((ru - rd) / (2.0 * STEPS[i])));
        }
        Some(j)
    }
}

/// Temperature at which a branch's strain first crosses `level`, walking
/// the rows in order; `falling` says the strain decreases along the branch.
fn crossing(rows: &[(f64, f64)], level: f64, falling: bool) -> Option<f64> {
    rows.windows(2).find_map(|w| {
        let (a, b) = (w[0], w[1]);
        let crossed = if falling {
            a.1 > level && b.1 <= level
        } else {
            a.1 < level && b.1 >= level
        };
        crossed.then(|| {
            let f = if b.1 != a.1 {
                (level - a.1) / (b.1 - a.1)
            } else {
                0.0
            };
            a.0 + f * (b.0 - a.0)
        })
    })
}

/// Half-strain temperature and 10-90 % width (as `Af-As`-like width) of a
/// branch: `rows` of `(temperature, strain)` from its first to last row.
fn branch_start(rows: &[(f64, f64)], falling: bool) -> Option<(f64, f64)> {
    let n = rows.len().clamp(1, 5);
    let (cold, hot) = if falling {
        let c = rows[..n].iter().map(|r| r.1).sum::<f64>() / n as f64;
        (c, rows[rows.len() - 1].1)
    } else {
        let c = rows[rows.len() - n..].iter().map(|r| r.1).sum::<f64>() / n as f64;
        (c, rows[0].1)
    };
    let level = |f: f64| hot + f * (cold - hot);
    let half = crossing(rows, level(0.5), falling)?;
    let t90 = crossing(rows, level(0.9), falling)?;
    let t10 = crossing(rows, level(0.1), falling)?;
    // A logistic of slope kappa/w spans 2 ln 9 / kappa * w between 10 and 90 %.
    let width = (t10 - t90).abs() / (2.0 * 9f64.ln() / 6.2);
    Some((half, width))
}

/// Distinct stress levels among loops (mean stresses more than 5 MPa apart).
fn distinct_stresses(loops: &[IsobaricLoop]) -> usize {
    let mut s: Vec<f64> = loops.iter().map(|l| l.mean_stress_mpa()).collect();
    s.sort_by(f64::total_cmp);
    1 + s.windows(2).filter(|w| w[1] - w[0] > 5.0).count()
}

/// Fits `Ms, Mf, As, Af, cm, H_sat, sigma_t` of the transformation law to
/// measured isobaric loops (all at once), starting from the data; returns
/// `base` with the fitted values, standard errors, RMS per loop and branch,
/// correlations and notes. See the module docs for the method.
pub fn fit_isobaric(
    loops: &[IsobaricLoop],
    base: &Material,
    options: FitOptions,
) -> Result<IsobaricFit, FiberError> {
    let refuse = |detail: String| FiberError::Unreachable {
        what: "isobaric fit".into(),
        detail,
    };
    if loops.is_empty() {
        return Err(FiberError::Missing {
            field: "data".into(),
            detail: "the isobaric fit needs at least one loop".into(),
        });
    }
    for l in loops {
        l.validate()?;
    }
    let mut base = base.clone();
    if let Some(ep) = options.ep_mpa {
        base.ep_mpa = ep;
    }
    if let Some(em) = options.em_mpa {
        base.em_mpa = em;
    }
    let mut notes = Vec::new();
    let stresses = distinct_stresses(loops);

    // Starts from the data.
    let mut heat = Vec::new(); // (stress, half, width)
    let mut cool = Vec::new();
    let mut amp = Vec::new(); // (stress, cold strain)
    for l in loops {
        let top = l.hottest();
        let rows: Vec<(f64, f64)> = l
            .samples
            .iter()
            .map(|s| (s.temperature_c, s.strain))
            .collect();
        let sigma = l.mean_stress_mpa();
        if let Some((h, w)) = branch_start(&rows[..=top], true) {
            heat.push((sigma, h, w));
        }
        if let Some((h, w)) = branch_start(&rows[top..], false) {
            cool.push((sigma, h, w));
        }
        amp.push((sigma, rows[0].1 - rows[top].1));
    }
    let slope = |v: &[(f64, f64, f64)]| -> Option<(f64, f64)> {
        let n = v.len() as f64;
        let ms = v.iter().map(|x| x.0).sum::<f64>() / n;
        let mt = v.iter().map(|x| x.1).sum::<f64>() / n;
        let sxy: f64 = v.iter().map(|x| (x.0 - ms) * (x.1 - mt)).sum();
        let sxx: f64 = v.iter().map(|x| (x.0 - ms).powi(2)).sum();
        (sxx > 0.0).then_some((sxy, sxx))
    };
    let cm0 = if stresses >= 2 {
        match (slope(&heat), slope(&cool)) {
            (Some(a), Some(b)) => Some((a.0 + b.0) / (a.1 + b.1)),
            (Some(a), None) | (None, Some(a)) => Some(a.0 / a.1),
            _ => None,
        }
        .filter(|c| (0.0..=1.0).contains(c))
        .unwrap_or(base.cm_c_per_mpa)
    } else {
        base.cm_c_per_mpa
    };
    let centre = |v: &[(f64, f64, f64)], fallback: f64| {
        if v.is_empty() {
            fallback
        } else {
            v.iter().map(|x| x.1 - cm0 * x.0).sum::<f64>() / v.len() as f64
        }
    };
    let width = |v: &[(f64, f64, f64)], fallback: f64| {
        if v.is_empty() {
            fallback
        } else {
            (v.iter().map(|x| x.2).sum::<f64>() / v.len() as f64).clamp(1.0, 150.0)
        }
    };
    let (cm_c, wm) = (
        centre(&cool, 0.5 * (base.ms_c + base.mf_c)),
        width(&cool, base.ms_c - base.mf_c),
    );
    let (ca, wa) = (
        centre(&heat, 0.5 * (base.as_c + base.af_c)),
        width(&heat, base.af_c - base.as_c),
    );
    let elastic = 1.0 / base.em_mpa - 1.0 / base.ep_mpa;
    let h0 = amp
        .iter()
        .map(|&(s, a)| a - s * elastic)
        .fold(f64::NEG_INFINITY, f64::max)
        .max(1e-3);
    let min_stress = amp.iter().map(|x| x.0).fold(f64::INFINITY, f64::min);
    let sigma_t_held = base.transformation_stress_mpa.unwrap_or(10.0);
    let st0 = if stresses >= 2 {
        (min_stress / 4.0).max(1.0)
    } else {
        sigma_t_held
    };
    let start: Phys = [
        cm_c + 0.5 * wm,
        cm_c - 0.5 * wm,
        ca - 0.5 * wa,
        ca + 0.5 * wa,
        cm0,
        h0,
        st0,
        base.ep_mpa,
        base.em_mpa,
    ];
    let mut free: Vec<usize> = vec![0, 1, 2, 3];
    if stresses >= 2 {
        free.push(4);
    } else {
        notes.push(format!(
            "all loops are at one stress ({:.1} MPa): cm cannot be identified (it shifts all four \
             temperatures together) and is held at the base material's {} C/MPa",
            loops[0].mean_stress_mpa(),
            base.cm_c_per_mpa
        ));
    }
    free.push(5);
    if stresses >= 2 {
        free.push(6);
    } else {
        notes.push(format!(
            "one stress only: sigma_t cannot be separated from H_sat and is held at {sigma_t_held} MPa"
        ));
    }
    if options.fit_moduli {
        free.push(8);
        notes.push(format!(
            "Em is fitted with Ep held at {} MPa: strain measured from the hottest point (Rm ~ 0) \
             depends on the moduli only through sigma*Rm*(1/Em - 1/Ep), so Ep and Em cannot both \
             be fitted; expect Em to correlate with H_sat and sigma_t",
            base.ep_mpa
        ));
    } else {
        notes.push(format!(
            "Ep = {} MPa and Em = {} MPa are held (isobaric loops identify them poorly: they only \
             enter through sigma*(1/Em - 1/Ep), a few tenths of a percent of strain that trades \
             off against H_sat and sigma_t)",
            base.ep_mpa, base.em_mpa
        ));
    }
    notes.push(format!("kappa is held at {}", base.kappa));

    let law_base = Material {
        strain_model: StrainLaw::Transformation,
        transformation_strain: Some(h0),
        transformation_stress_mpa: Some(st0),
        ..base.clone()
    };
    let model = FiberModel::new(&with_params(&law_base, &start))?;
    let rows: usize = loops.iter().map(|l| l.samples.len()).sum();
    if rows <= free.len() {
        return Err(refuse(format!(
            "{rows} rows cannot identify {} parameters",
            free.len()
        )));
    }
    let ev = Evaluator {
        loops,
        base: law_base.clone(),
        model,
        rows,
    };
    // Structural identifiability at the start.
    check_rank(&ev, &start, &free).map_err(refuse)?;
    let problem = Problem {
        ev,
        q: to_internal(&start),
        free: free.clone(),
    };
    let (done, report) = LevenbergMarquardt::new()
        .with_patience(200)
        .minimize(problem);
    let mut p = done.phys();
    // Held parameters exactly as given (not through exp(ln(.))).
    for i in 0..9 {
        if !free.contains(&i) {
            p[i] = start[i];
        }
    }
    if !report.termination.was_successful() || p.iter().any(|v| !v.is_finite()) {
        return Err(refuse(format!(
            "the fit did not converge ({:?} after {} evaluations)",
            report.termination, report.number_of_evaluations
        )));
    }
    for (i, &(name, unit, lo, hi)) in BOUNDS.iter().enumerate() {
        if !(lo..=hi).contains(&p[i]) {
            return Err(refuse(format!(
                "{name} = {} {unit} is outside its plausible range {lo} to {hi} {unit}",
                p[i]
            )));
        }
    }
    let ev = &done.ev;
    // A parameter that ran into saturation (sigma_t so small that H = H_sat
    // at every stress) no longer moves the model: it is reported without a
    // standard error and the others' errors are computed without it.
    let fitted = free.clone();
    let mut identified = free.clone();
    identified.retain(|&i| {
        let moves = column_norm(ev, &p, i) > 0.0;
        if !moves {
            notes.push(format!(
                "{} = {} {} ran to where the data no longer depend on it (for sigma_t: H(sigma) = H_sat \
                 at every fitted stress); it is bounded from one side only and has no standard error",
                BOUNDS[i].0, p[i], BOUNDS[i].1
            ));
        }
        moves
    });
    let free = identified;
    let cov = check_rank(ev, &p, &free).map_err(refuse)?;
    let r = ev
        .residuals(&p)
        .ok_or_else(|| refuse("the fitted model gives non-finite strains".into()))?;
    let ss = r.norm_squared();
    let s2 = ss / (rows - free.len()) as f64;
    let mut se = [f64::NAN; 9];
    for (k, &i) in free.iter().enumerate() {
        se[i] = (s2 * cov[(k, k)]).sqrt();
    }
    let mut correlations = Vec::new();
    for a in 0..free.len() {
        for b in a + 1..free.len() {
            let r = cov[(a, b)] / (cov[(a, a)] * cov[(b, b)]).sqrt();
            correlations.push(Correlation {
                a: BOUNDS[free[a]].0,
                b: BOUNDS[free[b]].0,
                r,
                unidentifiable: r.abs() > 0.95,
            });
        }
    }
    correlations.sort_by(|x, y| y.r.abs().total_cmp(&x.r.abs()));
    correlations.truncate(10);
    for c in correlations.iter().filter(|c| c.unidentifiable) {
        notes.push(format!(
            "{} and {} are correlated at r = {:.3}: the data do not separate them well",
            c.a, c.b, c.r
        ));
    }
    let parameters = BOUNDS
        .iter()
        .enumerate()
        .map(|(i, &(name, unit, _, _))| FittedParameter {
            name,
            unit,
            value: p[i],
            std_error: se[i],
            start: start[i],
            held: !fitted.contains(&i),
        })
        .collect();
    let fm = ev.model_at(&p);
    let rms = loops
        .iter()
        .map(|l| {
            let [h, c] = l.branch_rms(&predict(&fm, l));
            LoopRms {
                label: l.label.clone(),
                stress_mpa: l.mean_stress_mpa(),
                heating: h,
                cooling: c,
            }
        })
        .collect();
    let mut material = with_params(&base, &p);
    material.name = options
        .name
        .map(str::to_string)
        .unwrap_or_else(|| format!("{}-fitted", base.name));
    material.validate()?;
    Ok(IsobaricFit {
        material,
        parameters,
        rms,
        rms_total: (ss / rows as f64).sqrt(),
        correlations,
        evaluations: report.number_of_evaluations,
        notes,
    })
}

/// Norm of the model's change per unit change of physical parameter `i`.
fn column_norm(ev: &Evaluator, p: &Phys, i: usize) -> f64 {
    let h = step(p, i);
    let (mut up, mut dn) = (*p, *p);
    up[i] += h;
    dn[i] -= h;
    match (ev.residuals(&up), ev.residuals(&dn)) {
        (Some(a), Some(b)) => (a - b).norm() / (2.0 * h),
        _ => f64::NAN,
    }
}

/// Physical finite-difference steps: 1e-3 C for temperatures, relative 1e-5 otherwise.
fn step(p: &Phys, i: usize) -> f64 {
    if i < 4 {
        1e-3
    } else {
        1e-5 * p[i].abs().max(1e-3)
    }
}

/// `(J^T J)^-1` of the physical free parameters at `p`, or why not
/// ([`inverse_normal`]'s rank rule).
fn check_rank(ev: &Evaluator, p: &Phys, free: &[usize]) -> Result<DMatrix<f64>, String> {
    let mut j = DMatrix::zeros(ev.rows, free.len());
    for (k, &i) in free.iter().enumerate() {
        let h = step(p, i);
        let (mut up, mut dn) = (*p, *p);
        up[i] += h;
        dn[i] -= h;
        let ru = ev.residuals(&up).ok_or("non-finite model strains")?;
        let rd = ev.residuals(&dn).ok_or("non-finite model strains")?;
        j.set_column(k, &((ru - rd) / (2.0 * h)));
    }
    let names: Vec<&str> = free.iter().map(|&i| BOUNDS[i].0).collect();
    inverse_normal(&j, &names, "the data")
}

/// Reciprocal condition number of the scaled normal matrix below which a fit
/// is refused as unidentifiable: the one rank rule of the isobaric fit and of
/// the thermal calibration ([`crate::calibrate`]).
pub const MIN_RECIPROCAL_CONDITION: f64 = 1e-12;

/// The rank rule of every fit: `(J^T J)^-1` of a Jacobian `j` whose columns
/// are the sensitivities to the parameters `names`, or why not. `J` is
/// rank-deficient when a column is zero (or not finite), or when the normal
/// matrix scaled to unit diagonal has a reciprocal condition number at or
/// below [`MIN_RECIPROCAL_CONDITION`]; the message then names the
/// parameters that dominate the null direction. `data` is what was fitted,
/// as the message says it ("the data", "the record").
pub(crate) fn inverse_normal(
    j: &DMatrix<f64>,
    names: &[&str],
    data: &str,
) -> Result<DMatrix<f64>, String> {
    let n = j.ncols();
    let jtj = j.transpose() * j;
    let d: Vec<f64> = (0..n).map(|k| jtj[(k, k)].sqrt()).collect();
    if let Some(k) = d.iter().position(|&v| !(v > 0.0 && v.is_finite())) {
        return Err(format!(
            "the Jacobian is rank-deficient: no point of {data} depends on {}",
            names[k]
        ));
    }
    let scaled = DMatrix::from_fn(n, n, |a, b| jtj[(a, b)] / (d[a] * d[b]));
    let eig = scaled.clone().symmetric_eigen();
    let (lo, hi) = eig
        .eigenvalues
        .iter()
        .fold((f64::INFINITY, 0.0f64), |a, &v| (a.0.min(v), a.1.max(v)));
    if lo.is_nan() || lo <= MIN_RECIPROCAL_CONDITION * hi {
        // Name the parameters that dominate the null direction.
        let k = eig
            .eigenvalues
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(b.1))
            .map(|x| x.0)
            .unwrap_or(0);
        let v = eig.eigenvectors.column(k);
        let mut weights: Vec<(f64, &str)> = names
            .iter()
            .enumerate()
            .map(|(a, &name)| (v[a].abs(), name))
            .collect();
        weights.sort_by(|x, y| y.0.total_cmp(&x.0));
        return Err(format!(
            "the Jacobian is rank-deficient (reciprocal condition number {:.2e}, at most \
             {MIN_RECIPROCAL_CONDITION:e}): {data} cannot separate {} and {}",
            lo / hi,
            weights[0].1,
            weights.get(1).map_or("the others", |n| n.1)
        ));
    }
    let inv = scaled
        .try_inverse()
        .ok_or("the normal matrix is singular")?;
    Ok(DMatrix::from_fn(n, n, |a, b| inv[(a, b)] / (d[a] * d[b])))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rank_rule_inverts_a_full_rank_normal_matrix() {
        // J = [[1, 0], [0, 2], [0, 0]]: J^T J = diag(1, 4), whose inverse is
        // diag(1, 0.25) by hand. 1e-15: two divisions and a 2x2 inverse of
        // the identity, a few roundings.
        let j = DMatrix::from_row_slice(3, 2, &[1.0, 0.0, 0.0, 2.0, 0.0, 0.0]);
        let inv = inverse_normal(&j, &["a", "b"], "the data").unwrap();
        let want = [[1.0, 0.0], [0.0, 0.25]];
        for (r, row) in want.iter().enumerate() {
            for (c, &w) in row.iter().enumerate() {
                assert!((inv[(r, c)] - w).abs() < 1e-15, "{inv}");
            }
        }
    }

    #[test]
    fn the_rank_rule_names_a_parameter_nothing_depends_on() {
        let j = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 3.0, 0.0]);
        let e = inverse_normal(&j, &["a", "b"], "the record").unwrap_err();
        assert_eq!(
            e,
            "the Jacobian is rank-deficient: no point of the record depends on b"
        );
        // A column that is not finite is refused alike.
        let j = DMatrix::from_row_slice(2, 2, &[f64::INFINITY, 1.0, 0.0, 2.0]);
        let e = inverse_normal(&j, &["a", "b"], "the data").unwrap_err();
        assert!(e.ends_with("depends on a"), "{e}");
    }

    #[test]
    fn the_rank_rule_names_the_pair_of_parallel_columns() {
        // Columns a = (1, 2, 0) and b = (2, 4, 0) are parallel, c = (0, 0, 1)
        // is independent: the scaled normal matrix is [[1, 1, 0], [1, 1, 0],
        // [0, 0, 1]], eigenvalues 0, 1, 2, null direction (1, -1, 0)/sqrt 2,
        // so a and b (equal weights, either order) and never c.
        let j = DMatrix::from_row_slice(3, 3, &[1.0, 2.0, 0.0, 2.0, 4.0, 0.0, 0.0, 0.0, 1.0]);
        let e = inverse_normal(&j, &["a", "b", "c"], "the data").unwrap_err();
        assert!(
            e.starts_with("the Jacobian is rank-deficient (reciprocal condition number"),
            "{e}"
        );
        assert!(
            e.ends_with("the data cannot separate a and b")
                || e.ends_with("the data cannot separate b and a"),
            "{e}"
        );
    }
}
