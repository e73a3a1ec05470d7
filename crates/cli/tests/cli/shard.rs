//! `simulate --shard K/N` and `merge`: a sweep split over jobs and joined
//! gives the unsharded run's study.

use crate::util::{examples, fails_with, smact};
use serde_json::Value;

fn read(p: &std::path::Path) -> Value {
    serde_json::from_slice(&std::fs::read(p).unwrap()).unwrap()
}

#[test]
fn three_shards_merged_in_any_order_equal_the_unsharded_sweep() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = examples().join("prototype-pulse-amplitude.toml"); // 13 runs
    let full = dir.path().join("full.json");
    smact()
        .arg("simulate")
        .arg(&scenario)
        .args(["--format", "json", "--out"])
        .arg(&full)
        .assert()
        .success();
    let mut shards = Vec::new();
    for k in 1..=3 {
        let p = dir.path().join(format!("shard{k}.json"));
        smact()
            .arg("simulate")
            .arg(&scenario)
            .args(["--shard", &format!("{k}/3"), "--format", "json", "--out"])
            .arg(&p)
            .assert()
            .success();
        // Blocks of floor(13 k / 3): 4, 4 and 5 runs.
        let s = read(&p);
        assert_eq!(s["summary"]["runs"], [4, 4, 5][k - 1]);
        assert_eq!(s["summary"]["shard_first_run"], [0, 4, 8][k - 1]);
        shards.push(p);
    }
    let out = smact()
        .arg("merge")
        .args([&shards[2], &shards[0], &shards[1]])
        .args(["--format", "json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let merged: Value = serde_json::from_slice(&out.stdout).unwrap();
    let full = read(&full);
    // Every number bit for bit (the runs are the same computations, and
    // JSON numbers round-trip), every table row in the sweep's order.
    for key in ["title", "summary", "tables", "warnings", "notes"] {
        assert_eq!(merged[key], full[key], "{key}");
    }
    assert_eq!(merged["tables"]["runs"].as_array().unwrap().len(), 13);
}

#[test]
fn merge_refuses_a_missing_or_repeated_shard_and_foreign_files() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = examples().join("prototype-pulse-amplitude.toml");
    let mut shards = Vec::new();
    for k in 1..=2 {
        let p = dir.path().join(format!("s{k}.json"));
        smact()
            .arg("simulate")
            .arg(&scenario)
            .args(["--shard", &format!("{k}/3"), "--format", "json", "--out"])
            .arg(&p)
            .assert()
            .success();
        shards.push(p.display().to_string());
    }
    fails_with(&["merge", &shards[0], &shards[1]], "2 of 3 shards given");
    fails_with(
        &["merge", &shards[0], &shards[0], &shards[1]],
        "given twice",
    );
    let plain = dir.path().join("plain.json");
    std::fs::write(&plain, r#"{"title": "x", "summary": {}}"#).unwrap();
    fails_with(
        &["merge", &plain.display().to_string()],
        "not the output of a --shard run",
    );
}

#[test]
fn shard_counts_are_checked_before_running() {
    let sweep = examples().join("prototype-pulse-amplitude.toml");
    let sweep = sweep.to_str().unwrap();
    for bad in ["0/3", "4/3", "a/b", "3", "1/100001"] {
        let out = smact()
            .args(["simulate", sweep, "--shard", bad])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{bad}");
        assert!(
            String::from_utf8_lossy(&out.stderr).contains("K/N"),
            "{bad}"
        );
    }
    fails_with(
        &["simulate", sweep, "--shard", "1/14"],
        "the sweep has 13 runs",
    );
    let single = examples().join("constant-force-step.toml");
    fails_with(
        &["simulate", single.to_str().unwrap(), "--shard", "1/2"],
        "has no [sweep]",
    );
}

/// A design search split into shards and merged: the unsharded search's
/// designs, counts, warnings and notes exactly (the search time aside: the
/// merge reports the shards' sum). Every goal, since each keeps its own
/// order (max-force and min-mass refine the merged top, Pareto joins fronts).
#[test]
fn optimize_shards_merged_equal_the_unsharded_search() {
    let dir = tempfile::tempdir().unwrap();
    let base = [
        "optimize",
        "--preset",
        "microgripper-a",
        "--envelope-diameter-mm",
        "6",
        "--envelope-length-mm",
        "13",
        "--stroke-mm",
        "0.3",
        "--fiber-diameter-mm",
        "0.1,0.15",
        "--notches-max",
        "8",
        "--disks-max",
        "8",
        "--diameter-points",
        "6",
        "--length-points",
        "8",
        "--beta-points",
        "12",
        "--quiet",
    ];
    for goal in [
        &["--goal", "max-force"][..],
        &["--goal", "min-mass", "--force-n", "20"],
        &["--goal", "pareto"],
    ] {
        let full = crate::util::json(&[&base[..], goal].concat());
        let mut files = Vec::new();
        // 2 diameters x Nn 1..8 x Ns 2..8 = 112 work units in 4 shards.
        for k in 1..=4 {
            let p = dir.path().join(format!("o{k}.json"));
            smact()
                .args(base)
                .args(goal)
                .args(["--shard", &format!("{k}/4"), "--format", "json", "--out"])
                .arg(&p)
                .assert()
                .success();
            files.push(p);
        }
        files.reverse();
        let out = smact()
            .arg("merge")
            .args(&files)
            .args(["--format", "json"])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let mut merged: Value = serde_json::from_slice(&out.stdout).unwrap();
        let mut full = full;
        for s in [&mut merged, &mut full] {
            s["summary"]
                .as_object_mut()
                .unwrap()
                .remove("search_time_s");
        }
        for key in ["title", "summary", "tables", "warnings", "notes", "charts"] {
            assert_eq!(merged[key], full[key], "{goal:?}: {key}");
        }
    }
}

/// Regression (the bad-input audit of 2026-12-25): shards run with different
/// `--set` overrides merged without a word. The overrides are now in the
/// summary (`overrides`), which merge compares like every summary figure.
#[test]
fn regression_shards_of_different_overrides_are_not_merged() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = examples().join("prototype-pulse-amplitude.toml");
    let mut shards = Vec::new();
    for (k, ambient) in [(1, "20"), (2, "30")] {
        let p = dir.path().join(format!("shard{k}.json"));
        smact()
            .arg("simulate")
            .arg(&scenario)
            .args(["--shard", &format!("{k}/2"), "--quiet", "--format", "json"])
            .args(["--set", &format!("actuator.ambient_c={ambient}"), "--out"])
            .arg(&p)
            .assert()
            .success();
        assert_eq!(
            read(&p)["summary"]["overrides"],
            format!("actuator.ambient_c={ambient}")
        );
        shards.push(p);
    }
    fails_with(
        &[
            "merge",
            shards[0].to_str().unwrap(),
            shards[1].to_str().unwrap(),
        ],
        "differ in summary.overrides",
    );
}

/// Regression (the docs audit of 2026-12-25): a plain first shard and a
/// second with `--set` merged (exit 0, no `overrides` in the result), since
/// only the first shard's summary keys were compared.
#[test]
fn regression_overrides_of_a_later_shard_only_are_not_merged() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = examples().join("prototype-pulse-amplitude.toml");
    let shard = |k: usize, set: &[&str]| {
        let p = dir.path().join(format!("shard{k}.json"));
        smact()
            .arg("simulate")
            .arg(&scenario)
            .args(["--shard", &format!("{k}/2"), "--quiet", "--format", "json"])
            .args(set)
            .arg("--out")
            .arg(&p)
            .assert()
            .success();
        p.to_str().unwrap().to_string()
    };
    let (plain, set) = (shard(1, &[]), shard(2, &["--set", "actuator.ambient_c=30"]));
    for files in [[&plain, &set], [&set, &plain]] {
        fails_with(
            &["merge", files[0], files[1]],
            "differ in summary.overrides",
        );
    }
}
