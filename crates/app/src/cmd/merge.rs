//! Splitting a sweep over a batch scheduler, and joining it again.
//!
//! `smact simulate SCENARIO --shard K/N` runs the K-th of N contiguous
//! blocks of a sweep's runs (runs `floor((K-1)R/N)` to `floor(KR/N) - 1` of
//! R, in the sweep's order), so that a Slurm job array (`--shard
//! ${SLURM_ARRAY_TASK_ID}/N`) or any batch scheduler can spread one sweep
//! over machines. Each shard's study says which block it holds (summary
//! keys `shard` = "K/N" and `shard_first_run`).
//!
//! `smact optimize ... --shard K/N` searches the K-th of N blocks of the
//! design space's work units (one per fiber diameter, notch count and disk
//! count) and reports the block's grid points (the strongest, the best
//! `--top` for the goal, the Pareto front) with the request itself; the
//! merge finishes them together (`Optimizer::finish`: refinement, order,
//! the front) into the unsharded search's study.
//!
//! `smact merge SHARD.json...` reads the shards' JSON studies (`--format
//! json`, in any order), checks that they are the N shards of one command
//! (same title, same N, every K once, the same summary figures outside the
//! shard keys), and joins them: tables row by row in shard order, `runs`
//! summed, the shard keys dropped, warnings and notes once each. The merged
//! study is the unsharded run's, whatever the format (its figures are not
//! redrawn: run `smact simulate` on the whole sweep for those).

use std::path::PathBuf;

#[allow(unused_imports)]
use crate::prelude::*;
use serde_json::Value as Json;

use crate::output::ReportArgs;
use crate::study::{Study, Table, Value, Warning};

/// Most shards one sweep may be split into.
pub const MAX_SHARDS: usize = 100_000;

/// `K/N`: the K-th (1-based) of N shards.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// Which shard, 1 to `n`.
    pub k: usize,
    /// How many shards.
    pub n: usize,
}

impl std::str::FromStr for Shard {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        let bad = || {
            format!(
                "'{s}' must be K/N with 1 <= K <= N <= {MAX_SHARDS}, such as 2/8 (the 2nd of 8 shards)"
            )
        };
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let k: usize = k.trim().parse().map_err(|_| bad())?;
        let n: usize = n.trim().parse().map_err(|_| bad())?;
        if k == 0 || k > n || n > MAX_SHARDS {
            return Err(bad());
        }
        Ok(Shard { k, n })
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.k, self.n)
    }
}

impl Shard {
    /// The runs of this shard among `total`: a contiguous block, the blocks
    /// of shards 1..=N covering `0..total` in order, their sizes differing
    /// by at most one.
    ///
    /// ```
    /// use smact_app::cmd::merge::Shard;
    /// let blocks: Vec<_> = (1..=3).map(|k| Shard { k, n: 3 }.runs(13)).collect();
    /// assert_eq!(blocks, vec![0..4, 4..8, 8..13]);
    /// ```
    pub fn runs(&self, total: usize) -> std::ops::Range<usize> {
        (self.k - 1) * total / self.n..self.k * total / self.n
    }

    /// Checks that a sweep of `total` runs gives this shard at least one run.
    pub fn check(&self, flag: &str, total: usize) -> Result<std::ops::Range<usize>> {
        self.check_of(flag, total, "the sweep has", "run", "runs")
    }

    /// Checks that a design search of `total` work units (one per fiber
    /// diameter, notch count and disk count) gives this shard at least one.
    pub fn check_units(&self, flag: &str, total: usize) -> Result<std::ops::Range<usize>> {
        self.check_of(
            flag,
            total,
            "the search has",
            "work unit",
            "work units (fiber diameter, Nn, Ns)",
        )
    }

    fn check_of(
        &self,
        flag: &str,
        total: usize,
        has: &str,
        unit: &str,
        units: &str,
    ) -> Result<std::ops::Range<usize>> {
        if self.n > total {
            bail!(
                "{flag} {self}: {has} {total} {units}, so N must be at most {total} \
                 (every shard needs at least one {unit})"
            );
        }
        Ok(self.runs(total))
    }
}

/// Arguments of `smact merge`.
#[derive(Debug, Clone, clap::Args)]
pub struct Args {
    /// The shards' studies, as written by `--format json` (any order).
    #[arg(required = true, value_name = "SHARD.json")]
    pub files: Vec<PathBuf>,
    /// Output format and file (no --plot: the shards carry no figure data).
    #[command(flatten)]
    pub out: ReportArgs,
}

/// Summary keys that describe a shard, not the sweep.
const SHARD_KEYS: [&str; 2] = ["shard", "shard_first_run"];

fn value_of(j: &Json) -> Value {
    match j {
        Json::Null => Value::Num(f64::NAN),
        Json::Bool(b) => Value::Bool(*b),
        Json::Number(n) => match n.as_i64() {
            Some(i) => Value::Int(i),
            None => Value::Num(n.as_f64().unwrap_or(f64::NAN)),
        },
        Json::String(s) => Value::Text(s.clone()),
        Json::Array(a) => Value::List(a.iter().map(|x| x.as_f64().unwrap_or(f64::NAN)).collect()),
        Json::Object(_) => Value::Text(j.to_string()),
    }
}

struct Part {
    file: String,
    shard: Shard,
    json: serde_json::Map<String, Json>,
}

fn read_part(path: &std::path::Path) -> Result<Part> {
    let file = path.display().to_string();
    let text = crate::error::read_text(path)?;
    let json: Json = serde_json::from_str(&text).map_err(|e| {
        AppError::Failure(format!(
            "{file}: not a smact JSON study ({e}); write shards with --format json"
        ))
    })?;
    let Json::Object(json) = json else {
        return Err(AppError::Failure(format!("{file}: not a smact JSON study")));
    };
    let shard = json
        .get("summary")
        .and_then(|s| s.get("shard"))
        .and_then(Json::as_str)
        .ok_or_else(|| {
            AppError::Failure(format!(
                "{file}: has no summary.shard: not the output of a --shard run"
            ))
        })?
        .parse::<Shard>()
        .map_err(|e| AppError::Failure(format!("{file}: summary.shard {e}")))?;
    Ok(Part { file, shard, json })
}

fn object<'a>(p: &'a Part, key: &str) -> Result<&'a serde_json::Map<String, Json>> {
    p.json
        .get(key)
        .and_then(Json::as_object)
        .ok_or_else(|| AppError::Failure(format!("{}: no `{key}` object", p.file)))
}

/// Runs `smact merge`.
pub fn study(a: &Args) -> Result<Study> {
    let mut parts = a
        .files
        .iter()
        .map(|p| read_part(p))
        .collect::<Result<Vec<_>>>()?;
    parts.sort_by_key(|p| p.shard.k);
    let n = parts[0].shard.n;
    for (i, p) in parts.iter().enumerate() {
        if p.shard.n != n {
            bail!(
                "{} is shard {} but {} is shard {}: the shards of one sweep share N",
                p.file,
                p.shard,
                parts[0].file,
                parts[0].shard
            );
        }
        if p.shard.k != i + 1 {
            let dup = parts.iter().filter(|q| q.shard.k == p.shard.k).count() > 1;
            bail!(
                "{}: {} of {n} shards given; shard {}/{n} is {}",
                if dup {
                    "a shard given twice"
                } else {
                    "a shard missing"
                },
                parts.len(),
                // Sorted by K: the repeated shard is this one's K; a gap is
                // the K this position should have had.
                if dup { p.shard.k } else { i + 1 },
                if dup {
                    format!("given twice ({})", p.file)
                } else {
                    "missing".to_string()
                }
            );
        }
    }
    if parts.len() != n {
        bail!("{} of {n} shards given; give all {n}", parts.len());
    }
    let first = &parts[0];
    if object(first, "summary")?
        .get("shard_of")
        .and_then(Json::as_str)
        == Some("optimize")
    {
        return merge_optimize(&parts);
    }
    let title = first.json.get("title").and_then(Json::as_str).unwrap_or("");
    let mut r = Study::new(title);

    // Summary: the same figures in every shard, `runs` summed.
    let base = object(first, "summary")?;
    let mut runs = 0i64;
    for p in &parts {
        if p.json.get("title").and_then(Json::as_str).unwrap_or("") != title {
            bail!(
                "{} is a study of another command than {} (titles differ)",
                p.file,
                first.file
            );
        }
        let s = object(p, "summary")?;
        // A figure in a later shard only (its --set overrides, say) differs
        // too: the keys of both are compared.
        if let Some(k) = s
            .keys()
            .find(|k| !base.contains_key(*k) && !SHARD_KEYS.contains(&k.as_str()) && *k != "runs")
        {
            bail!(
                "{} and {} differ in summary.{k} (nothing against {}): not shards of one sweep",
                first.file,
                p.file,
                s[k]
            );
        }
        for (k, v) in base {
            if SHARD_KEYS.contains(&k.as_str()) || k == "runs" {
                continue;
            }
            if s.get(k) != Some(v) {
                bail!(
                    "{} and {} differ in summary.{k} ({} against {}): not shards of one sweep",
                    first.file,
                    p.file,
                    v,
                    s.get(k).map(|x| x.to_string()).unwrap_or("nothing".into())
                );
            }
        }
        runs += s.get("runs").and_then(Json::as_i64).unwrap_or(0);
    }
    for (k, v) in base {
        match k.as_str() {
            k if SHARD_KEYS.contains(&k) => {}
            "runs" => {
                r.kv("runs", runs);
            }
            _ => {
                r.kv(k, value_of(v));
            }
        }
    }

    // Tables: the first shard's, the others' rows appended in shard order.
    for (name, rows) in object(first, "tables")? {
        let columns: Vec<String> = rows
            .as_array()
            .and_then(|r| r.first())
            .and_then(Json::as_object)
            .map(|o| o.keys().cloned().collect())
            .unwrap_or_default();
        let mut t = Table {
            name: name.clone(),
            columns: columns.clone(),
            rows: Vec::new(),
        };
        for p in &parts {
            let Some(rows) = object(p, "tables")?.get(name).and_then(Json::as_array) else {
                bail!("{}: no table `{name}` (the other shards have it)", p.file);
            };
            for row in rows {
                let o = row.as_object();
                let same = o.is_some_and(|o| o.keys().eq(columns.iter()));
                if !same {
                    bail!(
                        "{}: table `{name}` has other columns than in {}",
                        p.file,
                        first.file
                    );
                }
                t.rows.push(
                    o.into_iter()
                        .flat_map(|o| o.values())
                        .map(value_of)
                        .collect(),
                );
            }
        }
        r.tables.push(t);
    }

    // Warnings and notes, each once, in order of appearance.
    for p in &parts {
        for w in p
            .json
            .get("warnings")
            .and_then(Json::as_array)
            .into_iter()
            .flatten()
        {
            let w = Warning {
                code: w.get("code").and_then(Json::as_str).unwrap_or("").into(),
                message: w.get("message").and_then(Json::as_str).unwrap_or("").into(),
            };
            if !r.warnings.contains(&w) {
                r.warnings.push(w);
            }
        }
        for note in p
            .json
            .get("notes")
            .and_then(Json::as_array)
            .into_iter()
            .flatten()
        {
            let note = note.as_str().unwrap_or("").to_string();
            if !r.notes.contains(&note) {
                r.notes.push(note);
            }
        }
    }
    Ok(r)
}

/// Optimize shards: the same request in every one; their grid points
/// finished together by the optimiser (`smact_actuator::optimize::Optimizer::finish`).
fn merge_optimize(parts: &[Part]) -> Result<Study> {
    let request = |p: &Part| -> Result<String> {
        object(p, "summary")?
            .get("shard_request")
            .and_then(Json::as_str)
            .map(str::to_string)
            .ok_or_else(|| AppError::Failure(format!("{}: no summary.shard_request", p.file)))
    };
    let req = request(&parts[0])?;
    let mut partials = Vec::new();
    let mut time = 0.0;
    for p in parts {
        if request(p)? != req {
            bail!(
                "{} and {} are shards of different optimize requests (their shard_request differ)",
                parts[0].file,
                p.file
            );
        }
        let s = object(p, "summary")?;
        let count = |k: &str| s.get(k).and_then(Json::as_u64).unwrap_or(0);
        time += s.get("search_time_s").and_then(Json::as_f64).unwrap_or(0.0);
        let rows: Vec<serde_json::Map<String, Json>> = object(p, "tables")?
            .get("shard_grid_points")
            .and_then(Json::as_array)
            .ok_or_else(|| AppError::Failure(format!("{}: no table shard_grid_points", p.file)))?
            .iter()
            .filter_map(|r| r.as_object().cloned())
            .collect();
        partials.push(
            super::optimize::partial_of(
                &rows,
                count("geometries_evaluated"),
                count("geometries_feasible"),
            )
            .with_context(|| p.file.clone())?,
        );
    }
    super::optimize::merge_shards(&req, partials, time)
}
