//! Monte Carlo tolerance analysis: a scenario's `[monte_carlo]` table says
//! how many runs to make and how each varied numeric field is distributed
//! (`normal`, `uniform`, `lognormal`), so that the spread of the response
//! (lag, peak, rise, energy, the time series) over manufacturing and
//! environmental tolerances can be read off percentiles.
//!
//! ```toml
//! [monte_carlo]
//! runs = 1000
//! seed = 7
//! [[monte_carlo.vary]]
//! key = "actuator.thermal_c_c_per_a2s"   # heating constant C, +-5 % (1 sd)
//! dist = "normal"
//! sd_rel = 0.05
//! [[monte_carlo.vary]]
//! key = "actuator.ambient_c"              # 15-35 C
//! dist = "uniform"
//! low = 15.0
//! high = 35.0
//! ```
//!
//! * **Nominal value**: the field's value in the scenario document (it must
//!   be written there as a number); `mean` (normal), `median` (lognormal)
//!   or `low`/`high` (uniform) may be given instead.
//! * **Seeding**: run `i` draws from its own ChaCha8 stream (seed
//!   `monte_carlo.seed`, stream `i`), in the order of the `vary` list, so a
//!   run's values depend only on the seed and its index: the same whatever
//!   the number of threads or the order the runs are done in.
//! * **Normal**: Box-Muller on two uniforms of the stream (no rejection, so
//!   every draw uses exactly two); **lognormal**: `median * exp(sigma_log *
//!   z)`; **uniform**: `low + (high - low) * u`.
//! * [`percentile`]: linear interpolation between order statistics (the
//!   "type 7" definition of R and numpy's default).
//!
//! Validation names the full key path (`monte_carlo.vary[1].sd`), the value
//! and what is allowed. Time and output fields cannot vary (every run keeps
//! the nominal time grid, so the runs' time series line up).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::error::SimError;
use crate::scenario::ScenarioDoc;

/// Most runs of one Monte Carlo analysis.
pub const MAX_MC_RUNS: u64 = 100_000;

/// A distribution of one varied field.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Distribution {
    /// Normal with mean and standard deviation.
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation (>= 0).
        sd: f64,
    },
    /// Uniform on `[low, high]`.
    Uniform {
        /// Lower end.
        low: f64,
        /// Upper end (>= low).
        high: f64,
    },
    /// Lognormal: `median * exp(sigma_log * z)`, `z` standard normal.
    LogNormal {
        /// Median (> 0).
        median: f64,
        /// Standard deviation of the logarithm (>= 0).
        sigma_log: f64,
    },
}

/// The largest magnitude of a standard normal draw of [`standard_normal`]:
/// `sqrt(-2 ln 2^-53)` (the smallest `1 - u` of a 53-bit uniform is 2^-53,
/// and `|cos| <= 1`).
pub const MAX_ABS_Z: f64 = 8.571_674_348_652_905;

impl Distribution {
    /// The interval every draw lies in: `[low, high]`, `mean +- MAX_ABS_Z sd`,
    /// `median * exp(+-MAX_ABS_Z sigma_log)` (ends that overflow are
    /// infinite: [`MonteCarlo::from_doc`] refuses such a distribution).
    ///
    /// ```
    /// use smact_sim::monte_carlo::{Distribution, MAX_ABS_Z};
    /// let d = Distribution::Normal { mean: 3.0, sd: 0.1 };
    /// assert_eq!(d.support(), (3.0 - 0.1 * MAX_ABS_Z, 3.0 + 0.1 * MAX_ABS_Z));
    /// ```
    pub fn support(&self) -> (f64, f64) {
        match *self {
            Distribution::Normal { mean, sd } => (mean - MAX_ABS_Z * sd, mean + MAX_ABS_Z * sd),
            Distribution::Uniform { low, high } => (low, high),
            Distribution::LogNormal { median, sigma_log } => (
                median * (-MAX_ABS_Z * sigma_log).exp(),
                median * (MAX_ABS_Z * sigma_log).exp(),
            ),
        }
    }

    /// One draw from `rng`.
    pub fn sample(&self, rng: &mut impl Rng) -> f64 {
        match *self {
            Distribution::Normal { mean, sd } => mean + sd * standard_normal(rng),
            Distribution::Uniform { low, high } => low + (high - low) * rng.random::<f64>(),
            Distribution::LogNormal { median, sigma_log } => {
                median * (sigma_log * standard_normal(rng)).exp()
            }
        }
    }
}

/// A standard normal draw by Box-Muller from two uniforms (`1 - u` keeps
/// the logarithm's argument in `(0, 1]`); the controller's sensor noise
/// draws with it too.
pub(crate) fn standard_normal(rng: &mut impl Rng) -> f64 {
    let u1: f64 = rng.random();
    let u2: f64 = rng.random();
    (-2.0 * (1.0 - u1).ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// A validated `[monte_carlo]` table.
#[derive(Clone, Debug, PartialEq)]
pub struct MonteCarlo {
    /// Number of runs (1..=[`MAX_MC_RUNS`]).
    pub runs: u64,
    /// Seed of every run's stream.
    pub seed: u64,
    /// The varied fields and their distributions, in the table's order.
    pub vary: Vec<Varied>,
}

/// One `[[monte_carlo.vary]]` entry, validated.
#[derive(Clone, Debug, PartialEq)]
pub struct Varied {
    /// The field's dotted scenario key (`load.force_n`).
    pub key: String,
    /// Its distribution, with the scenario's value filled in where the
    /// entry centres on it (`sd_rel`, `half_width`, ...).
    pub dist: Distribution,
    /// Whether the distribution gives its own centre (`mean`, `median`, or
    /// `low` and `high`), so that the scenario's value of the field is used
    /// by no run (a front end refuses to change it: the change would be
    /// ignored).
    pub own_centre: bool,
}

const NORMAL_KEYS: &[&str] = &["mean", "sd", "sd_rel"];
const UNIFORM_KEYS: &[&str] = &["low", "high", "half_width", "half_width_rel", "mean"];
const LOGNORMAL_KEYS: &[&str] = &["median", "sigma_log"];

impl MonteCarlo {
    /// The document's `[monte_carlo]` table, validated against the document
    /// (every varied key must hold a number there, unless the distribution
    /// gives its centre); `None` if there is none.
    pub fn from_doc(doc: &ScenarioDoc) -> Result<Option<MonteCarlo>, SimError> {
        let Some(v) = doc.get("monte_carlo") else {
            return Ok(None);
        };
        let toml::Value::Table(t) = v else {
            return Err(SimError::invalid(
                "monte_carlo",
                v,
                "must be a table ([monte_carlo] with runs, seed and [[monte_carlo.vary]])",
            ));
        };
        for k in t.keys() {
            if !["runs", "seed", "vary"].contains(&k.as_str()) {
                return Err(SimError::invalid(
                    format!("monte_carlo.{k}"),
                    &t[k],
                    "is not a key of [monte_carlo] (allowed: runs, seed, vary)",
                ));
            }
        }
        let runs = match t.get("runs") {
            Some(toml::Value::Integer(n)) if *n >= 1 && (*n as u64) <= MAX_MC_RUNS => *n as u64,
            Some(other) => {
                return Err(SimError::invalid(
                    "monte_carlo.runs",
                    other,
                    format!("must be a whole number of runs from 1 to {MAX_MC_RUNS}"),
                ));
            }
            None => {
                return Err(SimError::invalid(
                    "monte_carlo.runs",
                    "(missing)",
                    format!("is required: a whole number of runs from 1 to {MAX_MC_RUNS}"),
                ));
            }
        };
        let seed = match t.get("seed") {
            None => 0,
            Some(toml::Value::Integer(n)) if *n >= 0 => *n as u64,
            Some(other) => {
                return Err(SimError::invalid(
                    "monte_carlo.seed",
                    other,
                    "must be a whole number >= 0",
                ));
            }
        };
        let list = match t.get("vary") {
            Some(toml::Value::Array(a)) if !a.is_empty() => a,
            other => {
                return Err(SimError::invalid(
                    "monte_carlo.vary",
                    other.map_or("(missing)".to_string(), |v| v.to_string()),
                    "must list at least one varied field: [[monte_carlo.vary]] with key, dist and its parameters",
                ));
            }
        };
        let mut vary: Vec<Varied> = Vec::new();
        for (i, item) in list.iter().enumerate() {
            let path = format!("monte_carlo.vary[{i}]");
            let toml::Value::Table(e) = item else {
                return Err(SimError::invalid(
                    path,
                    item,
                    "must be a table with key, dist and its parameters",
                ));
            };
            vary.push(parse_vary(doc, &path, e)?);
        }
        for (i, Varied { key: k, .. }) in vary.iter().enumerate() {
            if vary[..i].iter().any(|v| v.key == *k) {
                return Err(SimError::invalid(
                    format!("monte_carlo.vary[{i}].key"),
                    k,
                    "is varied twice: give each field one distribution",
                ));
            }
        }
        Ok(Some(MonteCarlo { runs, seed, vary }))
    }

    /// Refuses an analysis whose runs together take more than
    /// [`crate::MAX_STEPS`] model steps (`steps_per_run` each,
    /// [`crate::Scenario::model_steps`]: a predictive controller's look-ahead
    /// counted), before any run: the limit of one run and of a sweep
    /// ([`ScenarioDoc::expand_sweep`]).
    pub fn check_work(&self, steps_per_run: f64) -> Result<(), SimError> {
        let total = self.runs as f64 * steps_per_run;
        if total > crate::MAX_STEPS as f64 {
            let show = smact_fiber::range::show_count;
            // One rule of three fields, named by all (any may be the one to
            // change), its value the count it limits.
            return Err(SimError::invalid(
                "monte_carlo.runs / time.duration_s / time.step_s",
                show(total),
                format!(
                    "the model steps of all the runs ({} runs of {}) must be at most {:.0e}: \
                     fewer runs, a shorter time.duration_s or a longer time.step_s",
                    self.runs,
                    show(steps_per_run),
                    crate::MAX_STEPS
                ),
            ));
        }
        Ok(())
    }

    /// The varied fields' values of run `index` (in the order of `vary`).
    pub fn values(&self, index: u64) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        rng.set_stream(index);
        self.vary.iter().map(|v| v.dist.sample(&mut rng)).collect()
    }

    /// The document of run `index`: `base` with the run's values set and
    /// the `[monte_carlo]` table removed; and the values.
    pub fn run_doc(
        &self,
        base: &ScenarioDoc,
        index: u64,
    ) -> Result<(Vec<f64>, ScenarioDoc), SimError> {
        let values = self.values(index);
        let mut doc = base.clone();
        doc.remove("monte_carlo");
        for (v, x) in self.vary.iter().zip(&values) {
            doc.set(&v.key, toml::Value::Float(*x))?;
        }
        Ok((values, doc))
    }
}

fn parse_vary(doc: &ScenarioDoc, path: &str, e: &toml::Table) -> Result<Varied, SimError> {
    let key = match e.get("key") {
        Some(toml::Value::String(s)) => s.trim().to_string(),
        other => {
            return Err(SimError::invalid(
                format!("{path}.key"),
                other.map_or("(missing)".to_string(), |v| v.to_string()),
                "must be the dotted key of a numeric scenario field, such as \"load.force_n\"",
            ));
        }
    };
    let top = key.split('.').next().unwrap_or("");
    if [
        "time",
        "output",
        "sweep",
        "monte_carlo",
        "frequency_response",
        "name",
        "description",
    ]
    .contains(&top)
    {
        return Err(SimError::invalid(
            format!("{path}.key"),
            &key,
            "cannot vary: time, output and frequency-response fields are shared by every run (their \
             time series and frequencies must line up); vary actuator, load, input or dynamics \
             fields",
        ));
    }
    // A count (`actuator.spec.wires`, `disks`): the distributions draw real
    // numbers, which its integer field refuses in every run.
    if doc.is_count(&key) {
        return Err(SimError::invalid(
            format!("{path}.key"),
            format!(
                "{key} = {}",
                doc.get(&key).map_or(String::new(), |v| v.to_string())
            ),
            "is a count (an integer): a distribution draws real numbers; sweep it instead \
             ([sweep] values)",
        ));
    }
    let dist = match e.get("dist") {
        Some(toml::Value::String(s)) => s.as_str(),
        other => {
            return Err(SimError::invalid(
                format!("{path}.dist"),
                other.map_or("(missing)".to_string(), |v| v.to_string()),
                "must be \"normal\", \"uniform\" or \"lognormal\"",
            ));
        }
    };
    let allowed = match dist {
        "normal" => NORMAL_KEYS,
        "uniform" => UNIFORM_KEYS,
        "lognormal" => LOGNORMAL_KEYS,
        other => {
            return Err(SimError::invalid(
                format!("{path}.dist"),
                other,
                "must be \"normal\", \"uniform\" or \"lognormal\"",
            ));
        }
    };
    let mut num = std::collections::BTreeMap::new();
    for (k, v) in e {
        if k == "key" || k == "dist" {
            continue;
        }
        if !allowed.contains(&k.as_str()) {
            return Err(SimError::invalid(
                format!("{path}.{k}"),
                v,
                format!(
                    "is not a parameter of a {dist} distribution (allowed: {})",
                    allowed.join(", ")
                ),
            ));
        }
        let x = match v {
            toml::Value::Float(x) => *x,
            toml::Value::Integer(n) => *n as f64,
            other => {
                return Err(SimError::invalid(
                    format!("{path}.{k}"),
                    other,
                    "must be a number",
                ));
            }
        };
        if !x.is_finite() {
            return Err(SimError::invalid(
                format!("{path}.{k}"),
                x,
                "must be a finite number",
            ));
        }
        num.insert(k.as_str(), x);
    }
    // Whether the distribution's centre is the scenario's value.
    let used_nominal = std::cell::Cell::new(false);
    let nominal = || -> Result<f64, SimError> {
        used_nominal.set(true);
        match doc.get(&key) {
            Some(toml::Value::Float(x)) => Ok(*x),
            Some(toml::Value::Integer(n)) => Ok(*n as f64),
            Some(other) => Err(SimError::invalid(
                format!("{path}.key"),
                format!("{key} = {other}"),
                "must name a numeric field of the scenario",
            )),
            None => Err(SimError::invalid(
                format!("{path}.key"),
                &key,
                "is not a field written in the scenario: write its nominal value there (or give the \
                 distribution's centre: mean, median, or low and high)",
            )),
        }
    };
    let nonneg = |name: &str| -> Result<Option<f64>, SimError> {
        match num.get(name) {
            Some(&x) if x < 0.0 => Err(SimError::invalid(
                format!("{path}.{name}"),
                x,
                "must be >= 0 (a spread)",
            )),
            other => Ok(other.copied()),
        }
    };
    let d = match dist {
        "normal" => {
            let mean = match num.get("mean") {
                Some(&m) => m,
                None => nominal()?,
            };
            let sd = match (nonneg("sd")?, nonneg("sd_rel")?) {
                (Some(sd), None) => sd,
                (None, Some(r)) => r * mean.abs(),
                _ => {
                    return Err(SimError::invalid(
                        path,
                        "dist = \"normal\"",
                        "needs exactly one of sd (absolute) and sd_rel (a fraction of the mean)",
                    ));
                }
            };
            Distribution::Normal { mean, sd }
        }
        "uniform" => {
            let hw = (nonneg("half_width")?, nonneg("half_width_rel")?);
            match (num.get("low"), num.get("high"), hw) {
                (Some(&low), Some(&high), (None, None)) if !num.contains_key("mean") => {
                    if low > high {
                        return Err(SimError::invalid(
                            format!("{path}.high"),
                            high,
                            format!("must be at least low ({low})"),
                        ));
                    }
                    Distribution::Uniform { low, high }
                }
                (None, None, (Some(_), None) | (None, Some(_))) => {
                    let mean = match num.get("mean") {
                        Some(&m) => m,
                        None => nominal()?,
                    };
                    let w = match hw {
                        (Some(w), None) => w,
                        (None, Some(r)) => r * mean.abs(),
                        _ => unreachable!("matched above"),
                    };
                    Distribution::Uniform {
                        low: mean - w,
                        high: mean + w,
                    }
                }
                _ => {
                    return Err(SimError::invalid(
                        path,
                        "dist = \"uniform\"",
                        "needs low and high, or one of half_width and half_width_rel (around mean, \
                         default the nominal value)",
                    ));
                }
            }
        }
        _ => {
            let median = match num.get("median") {
                Some(&m) => m,
                None => nominal()?,
            };
            if median <= 0.0 {
                return Err(SimError::invalid(
                    format!("{path}.median"),
                    median,
                    "must be > 0 (a lognormal value is positive)",
                ));
            }
            let Some(sigma_log) = nonneg("sigma_log")? else {
                return Err(SimError::invalid(
                    format!("{path}.sigma_log"),
                    "(missing)",
                    "is required: the standard deviation of ln(value), >= 0",
                ));
            };
            Distribution::LogNormal { median, sigma_log }
        }
    };
    // Every draw must be a finite number (a spread of 1e300 would hand the
    // runs an infinity): the support's ends, named by the spread's key.
    // (A uniform draw is `low + (high - low) u`: its width must be finite too.)
    let (lo, hi) = d.support();
    if !(lo.is_finite() && hi.is_finite() && (hi - lo).is_finite()) {
        let spread = [
            "sd",
            "sd_rel",
            "half_width",
            "half_width_rel",
            "sigma_log",
            "high",
        ]
        .into_iter()
        .find(|k| num.contains_key(k))
        .unwrap_or("low");
        return Err(SimError::invalid(
            format!("{path}.{spread}"),
            num.get(spread).copied().unwrap_or(f64::NAN),
            format!(
                "is too wide: the {dist} distribution's draws (up to {MAX_ABS_Z:.2} standard \
                 deviations, or its ends) must be finite numbers"
            ),
        ));
    }
    Ok(Varied {
        key,
        dist: d,
        own_centre: !used_nominal.get(),
    })
}

/// The `p`-quantile (`0 <= p <= 1`) of `sorted` (ascending, not empty) by
/// linear interpolation between order statistics: `h = (n - 1) p`,
/// `x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h])`.
///
/// ```
/// use smact_sim::monte_carlo::percentile;
/// let x = [1.0, 2.0, 3.0, 4.0, 5.0];
/// assert_eq!(percentile(&x, 0.5), 3.0);
/// assert_eq!(percentile(&x, 0.05), 1.2); // h = 0.2
/// ```
pub fn percentile(sorted: &[f64], p: f64) -> f64 {
    let n = sorted.len();
    if n == 0 {
        return f64::NAN;
    }
    let h = (n - 1) as f64 * p.clamp(0.0, 1.0);
    let i = h.floor() as usize;
    if i + 1 >= n {
        return sorted[n - 1];
    }
    sorted[i] + (h - i as f64) * (sorted[i + 1] - sorted[i])
}

#[cfg(test)]
mod tests {
    use super::*;

    const BASE: &str = r#"
        [actuator]
        preset = "thesis-prototype"
        ambient_c = 25.0
        [load]
        kind = "constant-force"
        force_n = 3.0
        [input]
        kind = "step"
        amplitude_a = 6.0
        [time]
        duration_s = 0.1
        step_s = 1e-3
    "#;

    fn mc(extra: &str) -> Result<Option<MonteCarlo>, SimError> {
        MonteCarlo::from_doc(&ScenarioDoc::parse(&format!("{BASE}\n{extra}")).unwrap())
    }

    fn err(extra: &str) -> String {
        mc(extra).unwrap_err().to_string()
    }

    #[test]
    fn box_muller_bound_is_the_largest_draw() {
        // The largest |z| of `standard_normal`: 1 - u1 = 2^-53 and cos = 1.
        let z = (-2.0 * (2f64.powi(-53)).ln()).sqrt();
        assert_eq!(z, MAX_ABS_Z);
    }

    /// Regression (the bad-input audit of 2026-12-25): spreads whose draws
    /// overflow were accepted and every run failed later with "= inf is
    /// invalid" in its note; each is now refused by its own key.
    #[test]
    fn regression_spreads_whose_draws_overflow_are_refused_by_key() {
        let vary = |body: &str| {
            format!(
                "[monte_carlo]\nruns = 5\n[[monte_carlo.vary]]\nkey = \"actuator.ambient_c\"\n{body}"
            )
        };
        for (body, key) in [
            (
                "dist = \"lognormal\"\nsigma_log = 1e300",
                "monte_carlo.vary[0].sigma_log",
            ),
            // ln(1e308 / 25) / 8.57 = 82.5: the upper end overflows at 83.
            (
                "dist = \"lognormal\"\nsigma_log = 83",
                "monte_carlo.vary[0].sigma_log",
            ),
            (
                "dist = \"uniform\"\nlow = -1e308\nhigh = 1e308",
                "monte_carlo.vary[0].high",
            ),
            (
                "dist = \"uniform\"\nhalf_width_rel = 1e308",
                "monte_carlo.vary[0].half_width_rel",
            ),
            // 8.57 x 1e308 overflows.
            ("dist = \"normal\"\nsd = 1e308", "monte_carlo.vary[0].sd"),
        ] {
            let e = err(&vary(body));
            assert!(e.starts_with(&format!("{key} = ")), "{body}: {e}");
            assert!(e.contains("too wide") && !e.contains("inf"), "{body}: {e}");
        }
        // Wide but finite spreads stay allowed (the runs judge their values):
        // 25 * e^(82 * 8.57) = 25 * e^702.9 = 8e306.
        for body in [
            "dist = \"lognormal\"\nsigma_log = 82",
            "dist = \"normal\"\nsd = 1e300",
        ] {
            assert!(mc(&vary(body)).is_ok(), "{body}");
        }
    }

    #[test]
    fn the_runs_together_keep_the_step_limit() {
        // 10^5 runs (the most allowed) of 10^5 steps each are 10^10 steps,
        // exactly the limit; 10^5 runs of 100 001 steps are 10^10 + 10^5.
        let m = mc("[monte_carlo]\nruns = 100000\n[[monte_carlo.vary]]\nkey = \"actuator.ambient_c\"\ndist = \"normal\"\nsd = 1.0")
            .unwrap()
            .unwrap();
        assert!(m.check_work(1e5).is_ok()); // 1e5 x 1e5 = 1e10
        let e = m.check_work(100_001.0).unwrap_err().to_string();
        assert!(
            e.starts_with(
                "monte_carlo.runs / time.duration_s / time.step_s = 1.00001e10 is invalid: the \
                 model steps of all the runs (100000 runs of 100001) must be at most 1e10"
            ),
            "{e}"
        );
    }

    #[test]
    fn a_table_is_read_with_nominal_values() {
        let m = mc(r#"
            [monte_carlo]
            runs = 10
            seed = 3
            [[monte_carlo.vary]]
            key = "load.force_n"
            dist = "normal"
            sd_rel = 0.1
            [[monte_carlo.vary]]
            key = "actuator.ambient_c"
            dist = "uniform"
            low = 15
            high = 35
            [[monte_carlo.vary]]
            key = "input.amplitude_a"
            dist = "lognormal"
            sigma_log = 0.05
        "#)
        .unwrap()
        .unwrap();
        assert_eq!((m.runs, m.seed), (10, 3));
        // The uniform gives its own ends; the others are centred on the
        // scenario's values.
        let own: Vec<bool> = m.vary.iter().map(|v| v.own_centre).collect();
        assert_eq!(own, [false, true, false]);
        // sd_rel 0.1 of the nominal 3 N: sd = 0.3 N.
        assert_eq!(
            m.vary[0].dist,
            Distribution::Normal {
                mean: 3.0,
                sd: 0.1 * 3.0
            }
        );
        assert_eq!(
            m.vary[1].dist,
            Distribution::Uniform {
                low: 15.0,
                high: 35.0
            }
        );
        assert_eq!(
            m.vary[2].dist,
            Distribution::LogNormal {
                median: 6.0,
                sigma_log: 0.05
            }
        );
        // The scenario itself ignores the table.
        assert!(
            ScenarioDoc::parse(&format!("{BASE}\n[monte_carlo]\nruns = 2"))
                .unwrap()
                .scenario()
                .is_ok()
        );
    }

    #[test]
    fn bad_tables_name_the_key_the_value_and_what_is_allowed() {
        let vary = |body: &str| format!("[monte_carlo]\nruns = 5\n[[monte_carlo.vary]]\n{body}");
        let e = err(&vary(
            "key = \"load.force_nn\"\ndist = \"normal\"\nsd = 0.1",
        ));
        assert!(
            e.contains("monte_carlo.vary[0].key") && e.contains("load.force_nn"),
            "{e}"
        );
        let e = err(&vary(
            "key = \"load.force_n\"\ndist = \"normal\"\nsd = -0.1",
        ));
        assert!(
            e.contains("monte_carlo.vary[0].sd") && e.contains("-0.1") && e.contains(">= 0"),
            "{e}"
        );
        let e = err(&vary("key = \"load.force_n\"\ndist = \"gauss\"\nsd = 0.1"));
        assert!(
            e.contains("monte_carlo.vary[0].dist") && e.contains("lognormal"),
            "{e}"
        );
        let e = err(&vary(
            "key = \"load.force_n\"\ndist = \"normal\"\nlow = 0.1",
        ));
        assert!(
            e.contains("monte_carlo.vary[0].low") && e.contains("sd_rel"),
            "{e}"
        );
        let e = err(&vary("key = \"time.step_s\"\ndist = \"normal\"\nsd = 0.1"));
        assert!(e.contains("cannot vary"), "{e}");
        let e = err(
            "[monte_carlo]\nruns = 100001\n[[monte_carlo.vary]]\nkey = \"load.force_n\"\ndist = \"normal\"\nsd = 0.1",
        );
        assert!(
            e.contains("monte_carlo.runs") && e.contains("100001") && e.contains("100000"),
            "{e}"
        );
        // The largest TOML integer, shown as written (not as the nearest
        // f64, 9.223372036854776e18).
        let e = err(
            "[monte_carlo]\nruns = 9223372036854775807\n[[monte_carlo.vary]]\nkey = \"load.force_n\"\ndist = \"normal\"\nsd = 0.1",
        );
        assert!(
            e.contains("monte_carlo.runs = 9223372036854775807 is invalid"),
            "{e}"
        );
        let e = err("[monte_carlo]\nruns = 5\nsed = 3");
        assert!(
            e.contains("monte_carlo.sed") && e.contains("allowed"),
            "{e}"
        );
        let e = err("[monte_carlo]\nruns = 5");
        assert!(e.contains("monte_carlo.vary"), "{e}");
    }

    /// Three fields, one of each distribution: a normal (two uniforms per
    /// draw), a uniform (one) and a lognormal (two).
    fn three_fields(runs: u64, seed: u64) -> MonteCarlo {
        MonteCarlo {
            runs,
            seed,
            vary: [
                ("a", Distribution::Normal { mean: 2.0, sd: 0.5 }),
                (
                    "b",
                    Distribution::Uniform {
                        low: 15.0,
                        high: 35.0,
                    },
                ),
                (
                    "c",
                    Distribution::LogNormal {
                        median: 6.0,
                        sigma_log: 0.05,
                    },
                ),
            ]
            .map(|(key, dist)| Varied {
                key: key.into(),
                dist,
                own_centre: true,
            })
            .to_vec(),
        }
    }

    #[test]
    fn a_runs_draws_are_those_of_its_own_stream() {
        // The reference, written out from the module docs rather than through
        // `values`: run i draws from ChaCha8 seeded with the seed, on stream
        // i, the fields in list order, a normal from two uniforms by
        // Box-Muller, a uniform from one, a lognormal as exp of a normal.
        let m = three_fields(4000, 11);
        for i in [0u64, 1, 2, 7, 3999] {
            let mut rng = ChaCha8Rng::seed_from_u64(11);
            rng.set_stream(i);
            let mut u = || rng.random::<f64>();
            let (u1, u2, u3, u4, u5) = (u(), u(), u(), u(), u());
            let z = |ua: f64, ub: f64| {
                (-2.0 * (1.0 - ua).ln()).sqrt() * (2.0 * std::f64::consts::PI * ub).cos()
            };
            let expected = vec![
                2.0 + 0.5 * z(u1, u2),
                15.0 + 20.0 * u3,
                6.0 * (0.05 * z(u4, u5)).exp(),
            ];
            assert_eq!(m.values(i), expected, "run {i}");
        }
    }

    #[test]
    fn draws_depend_only_on_the_seed_and_the_run_index() {
        let m = three_fields(4000, 11);
        let forward: Vec<Vec<f64>> = (0..m.runs).map(|i| m.values(i)).collect();
        // In reverse order, and interleaved with other runs' draws: the
        // same values (nothing carries over from one run's draws to the next).
        let mut reverse: Vec<Vec<f64>> = (0..m.runs).rev().map(|i| m.values(i)).collect();
        reverse.reverse();
        assert!(reverse == forward, "reverse order");
        for i in [0u64, 1234, 3999] {
            let _ = m.values(i + 1);
            assert_eq!(
                m.values(i),
                forward[i as usize],
                "run {i} after run {}",
                i + 1
            );
        }
        // In a set of another size: the first runs of 10 are those of 4000.
        let small = three_fields(10, 11);
        for i in 0..10 {
            assert_eq!(small.values(i), forward[i as usize], "run {i} of 10");
        }
        // On 1 and 2 threads, as the app runs them (rayon, any order).
        use rayon::prelude::*;
        for threads in [1, 2] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            let par: Vec<Vec<f64>> =
                pool.install(|| (0..m.runs).into_par_iter().map(|i| m.values(i)).collect());
            assert!(par == forward, "{threads} thread(s)");
        }
        // A field appended to the list leaves the earlier fields' draws as
        // they were (each field takes a fixed number of uniforms, in order).
        let mut more = three_fields(4000, 11);
        more.vary.push(Varied {
            key: "d".into(),
            dist: Distribution::Normal { mean: 0.0, sd: 1.0 },
            own_centre: true,
        });
        for i in [0u64, 5, 3999] {
            assert_eq!(more.values(i)[..3], forward[i as usize][..], "run {i}");
        }
        // Another seed, or another index, gives other draws: no two runs
        // share a value of any field, and seed 12 shares none with seed 11.
        for k in 0..3 {
            let mut col: Vec<f64> = forward.iter().map(|v| v[k]).collect();
            col.sort_by(f64::total_cmp);
            assert!(
                col.windows(2).all(|w| w[0] < w[1]),
                "field {k}: two runs drew the same value"
            );
        }
        let other = three_fields(4000, 12);
        for i in 0..100u64 {
            let (a, b) = (other.values(i), &forward[i as usize]);
            assert!(
                a.iter().zip(b).all(|(x, y)| x != y),
                "run {i}: seed 12 {a:?}, seed 11 {b:?}"
            );
        }
    }

    #[test]
    fn draws_follow_their_distributions() {
        // N = 4000 runs; each sample moment must lie within 4 standard errors
        // of the distribution's (a correct generator falls outside with
        // probability about 6e-5 per check, a wrong spread or centre by far
        // more). Standard errors for N draws: of a mean, sd / sqrt(N); of a
        // sample sd (n - 1), sd * sqrt((kurtosis - 1) / (4 N)), kurtosis 3
        // for a normal (sd / sqrt(2 N)) and 9/5 for a uniform.
        let m = three_fields(4000, 11);
        let draws: Vec<Vec<f64>> = (0..m.runs).map(|i| m.values(i)).collect();
        let n = m.runs as f64;
        let moments = |f: &dyn Fn(&[f64]) -> f64| {
            let x: Vec<f64> = draws.iter().map(|v| f(v)).collect();
            let mean = x.iter().sum::<f64>() / n;
            let sd = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
            (mean, sd, x)
        };
        let within = |got: f64, want: f64, se: f64, what: &str| {
            assert!(
                (got - want).abs() < 4.0 * se,
                "{what}: {got}, expected {want} +- 4 x {se}"
            );
        };
        // Normal, mean 2, sd 0.5: se of the mean 0.5/sqrt(4000) = 0.0079,
        // of the sd 0.5/sqrt(8000) = 0.0056.
        let (mean, sd, _) = moments(&|v| v[0]);
        within(mean, 2.0, 0.5 / n.sqrt(), "normal mean");
        within(sd, 0.5, 0.5 / (2.0 * n).sqrt(), "normal sd");
        // Uniform on [15, 35]: mean 25, sd 20/sqrt(12) = 5.774; se of the mean
        // 5.774/sqrt(4000) = 0.091, of the sd 5.774 sqrt(0.8/16000) = 0.041.
        let (mean, sd, x) = moments(&|v| v[1]);
        let sd_u = 20.0 / 12f64.sqrt();
        within(mean, 25.0, sd_u / n.sqrt(), "uniform mean");
        within(sd, sd_u, sd_u * (0.8 / (4.0 * n)).sqrt(), "uniform sd");
        assert!(
            x.iter().all(|v| (15.0..=35.0).contains(v)),
            "a uniform draw out of bounds"
        );
        // Both ends are reached: no draw within 0.1 of an end (1/200 of the
        // range) has probability (1 - 1/200)^4000 = e^-20.
        let (lo, hi) = x
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| {
                (l.min(v), h.max(v))
            });
        assert!(lo < 15.1 && hi > 34.9, "uniform draws span [{lo}, {hi}]");
        // Lognormal, median 6, sigma_log 0.05: ln of the draws is normal,
        // mean ln 6, sd 0.05 (se 0.05/sqrt(4000) = 7.9e-4 and 5.6e-4).
        let (mean, sd, x) = moments(&|v| v[2].ln());
        within(mean, 6f64.ln(), 0.05 / n.sqrt(), "lognormal ln mean");
        within(sd, 0.05, 0.05 / (2.0 * n).sqrt(), "lognormal ln sd");
        assert!(x.iter().all(|v| v.is_finite()), "a lognormal draw <= 0");
    }

    #[test]
    fn percentiles_interpolate_between_order_statistics() {
        // numpy.percentile([10, 20, 30, 40], [5, 50, 95]) = 11.5, 25, 38.5.
        let x = [10.0, 20.0, 30.0, 40.0];
        assert!((percentile(&x, 0.05) - 11.5).abs() < 1e-12);
        assert_eq!(percentile(&x, 0.5), 25.0);
        assert!((percentile(&x, 0.95) - 38.5).abs() < 1e-12);
        assert_eq!(percentile(&[7.0], 0.95), 7.0);
    }
}
