//! Tolerance analysis of a design (`design --tolerances`, `optimize
//! --tolerances`): a `[monte_carlo]` table (smact_sim::monte_carlo: per-run
//! streams, so the result does not depend on the thread count) whose keys
//! are fields of the actuator description; each run redraws the description
//! around the design's own values and evaluates its force at the stroke
//! with the caller's evaluation (the solver's own). The one home of the
//! file's reading, the key rule, the runs and the table's statistics.

use rayon::prelude::*;
use smact::actuator::{ActuatorSpec, MaterialChoice};
use smact::sim::ScenarioDoc;
use smact::sim::monte_carlo::{MonteCarlo, percentile};

use crate::prelude::*;
use crate::study::Value;

/// A `--tolerances` file, read and checked: its `[monte_carlo]` table with
/// a scenario's `actuator.spec.` prefix stripped.
pub struct ToleranceFile {
    mc_table: toml::Table,
    runs: Option<u64>,
    ctx: String,
}

/// The forces of one design over the runs.
pub struct Forces {
    /// Runs drawn.
    pub runs: u64,
    /// Forces of the runs that evaluated, N, sorted.
    pub forces_n: Vec<f64>,
    /// Runs whose description or force failed.
    pub failed: usize,
    /// The first failed run's error, if any.
    pub first_failure: Option<String>,
}

/// Warns when runs of a tolerance analysis failed (a drawn description the
/// model refuses, such as As above Af): the probability and the force
/// percentiles are then over the runs that evaluated only, which the table's
/// `runs_failed` column shows but a script reading `p_meets_force` would
/// not. `forces` are the analysis's rows; the worst is quoted.
pub fn warn_failed_runs(r: &mut crate::study::Study, forces: &[Forces]) {
    let Some(worst) = forces.iter().max_by_key(|f| f.failed) else {
        return;
    };
    if worst.failed == 0 {
        return;
    }
    r.warn(
        "tolerance-runs-failed",
        format!(
            "tolerance analysis: {} of {} runs failed (the first: {}); p_meets_force and the \
             force percentiles are over the runs that evaluated, so they hold for the drawn \
             actuators the model accepts, not for every wire the tolerances describe",
            worst.failed,
            worst.runs,
            worst.first_failure.as_deref().unwrap_or("unknown")
        ),
    );
}

impl Forces {
    /// The fraction of evaluated runs pulling at least `required_n` (to the
    /// solvers' relative 1e-12).
    pub fn p_at_least(&self, required_n: f64) -> f64 {
        let meets = self
            .forces_n
            .iter()
            .filter(|&&f| f >= required_n * (1.0 - 1e-12))
            .count();
        meets as f64 / self.forces_n.len() as f64
    }

    /// A row of the `tolerance_analysis` table: the caller's leading cells,
    /// `runs`, `runs_failed`, with a `required_n` the `p_meets_force`, then
    /// the 5/50/95 % forces (the columns of [`ToleranceFile::columns`]).
    pub fn row(&self, mut lead: Vec<Value>, required_n: Option<f64>) -> Vec<Value> {
        lead.push((self.runs as i64).into());
        lead.push((self.failed as i64).into());
        if let Some(req) = required_n {
            lead.push(Value::Num(self.p_at_least(req)));
        }
        for p in [0.05, 0.5, 0.95] {
            lead.push(Value::Num(percentile(&self.forces_n, p)));
        }
        lead
    }
}

impl ToleranceFile {
    /// The columns of [`Forces::row`] after the caller's leading ones.
    pub fn columns<'a>(lead: &[&'a str], with_p: bool) -> Vec<&'a str> {
        let mut c = lead.to_vec();
        c.extend(["runs", "runs_failed"]);
        if with_p {
            c.push("p_meets_force");
        }
        c.extend(["force_p5_n", "force_p50_n", "force_p95_n"]);
        c
    }

    /// Reads `path`; `runs` overrides `monte_carlo.runs` (`--monte-carlo N`).
    pub fn read(path: &std::path::Path, runs: Option<u64>) -> Result<Self> {
        let ctx = format!("--tolerances {}", path.display());
        let text = crate::error::read_text(path)?;
        let file: toml::Table = match text.parse() {
            Ok(t) => t,
            Err(e) => {
                let e: toml::de::Error = e;
                bail!("{ctx}: {}", e.message());
            }
        };
        let Some(toml::Value::Table(mut mc_table)) = file.get("monte_carlo").cloned() else {
            bail!("{ctx}: no [monte_carlo] table (runs, seed, [[monte_carlo.vary]])");
        };
        // A scenario's keys name the actuator description under actuator.spec.
        if let Some(toml::Value::Array(list)) = mc_table.get_mut("vary") {
            for (i, item) in list.iter_mut().enumerate() {
                if let Some(toml::Value::String(k)) = item.get_mut("key") {
                    if let Some(rest) = k.strip_prefix("actuator.spec.") {
                        *k = rest.to_string();
                    } else if ["actuator.", "load.", "input.", "dynamics."]
                        .iter()
                        .any(|p| k.starts_with(p))
                    {
                        bail!(
                            "{ctx}: monte_carlo.vary[{i}].key = \"{k}\" is a field of a scenario, not of the \
                             actuator description that a design varies (use the description's keys, such as \
                             fiber_diameter_mm or material.as_c, or a scenario's actuator.spec.*)"
                        );
                    }
                }
            }
        }
        Ok(ToleranceFile {
            mc_table,
            runs,
            ctx,
        })
    }

    /// The forces of the design `spec` over the runs: [`ToleranceFile::draws`]
    /// then [`Draws::forces`].
    pub fn forces<F>(&self, spec: &ActuatorSpec, force: F) -> Result<Forces>
    where
        F: Fn(&ActuatorSpec) -> std::result::Result<f64, String> + Sync,
    {
        self.draws(spec)?.forces(force)
    }

    /// The runs' descriptions of the design `spec`: run `i` draws the
    /// description (its material written out inline, so that the material's
    /// numbers are fields the table can vary; means default to the design's
    /// own values). Draw once, evaluate many (one per design candidate).
    pub fn draws(&self, spec: &ActuatorSpec) -> Result<Draws> {
        let ctx = &self.ctx;
        let mut inline = spec.clone();
        inline.material = MaterialChoice::Inline(Box::new(spec.fiber_material()?));
        let mut table = match toml::Value::try_from(&inline) {
            Ok(toml::Value::Table(t)) => t,
            _ => bail!("{ctx}: the actuator description cannot be written as TOML"),
        };
        table.insert(
            "monte_carlo".into(),
            toml::Value::Table(self.mc_table.clone()),
        );
        let Ok(text) = toml::to_string(&table) else {
            bail!("{ctx}: the actuator description cannot be written as TOML");
        };
        let mut doc = ScenarioDoc::parse(&text)?;
        if let Some(n) = self.runs {
            super::common::set_count(&mut doc, "monte_carlo.runs", n)?;
        }
        let mc = MonteCarlo::from_doc(&doc)
            .with_context(|| format!("{ctx} (keys are fields of the actuator description)"))?
            .context("no [monte_carlo] table")?;
        let specs = (0..mc.runs)
            .into_par_iter()
            .map(|i| {
                let (_, d) = mc.run_doc(&doc, i).map_err(|e| e.to_string())?;
                toml::from_str(&d.to_toml_string()).map_err(|e| e.message().to_string())
            })
            .collect();
        Ok(Draws {
            runs: mc.runs,
            specs,
            ctx: ctx.clone(),
        })
    }
}

/// The drawn descriptions of one design ([`ToleranceFile::draws`]), a run's
/// error in its place.
pub struct Draws {
    runs: u64,
    specs: Vec<std::result::Result<ActuatorSpec, String>>,
    ctx: String,
}

impl Draws {
    /// The forces `force` gives the drawn descriptions. Fails when every run
    /// fails.
    pub fn forces<F>(&self, force: F) -> Result<Forces>
    where
        F: Fn(&ActuatorSpec) -> std::result::Result<f64, String> + Sync,
    {
        let ctx = &self.ctx;
        let all: Vec<std::result::Result<f64, String>> = self
            .specs
            .par_iter()
            .map(|spec_i| {
                let f = force(spec_i.as_ref().map_err(Clone::clone)?)?;
                if f.is_finite() {
                    Ok(f)
                } else {
                    Err(format!("the force is {f}"))
                }
            })
            .collect();
        let mut forces_n: Vec<f64> = all
            .iter()
            .filter_map(|f| f.as_ref().ok())
            .copied()
            .collect();
        let failed = all.len() - forces_n.len();
        let first_failure = all.iter().find_map(|f| f.as_ref().err()).cloned();
        if forces_n.is_empty() {
            let first = first_failure.unwrap_or_default();
            bail!("{ctx}: every run failed; the first: {first}");
        }
        forces_n.sort_by(f64::total_cmp);
        Ok(Forces {
            runs: self.runs,
            forces_n,
            failed,
            first_failure,
        })
    }
}
