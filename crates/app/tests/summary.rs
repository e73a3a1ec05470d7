//! The summary figures of `smact simulate` do not depend on how the time
//! series is sampled (issue 14, class 7): the report's lag, peaks, rise,
//! settling, energy and work are the same, to the bit, whether every step is
//! kept, every 97th, only the figure's decimation (`--summary-only`), or the
//! series is streamed as CSV. The case is chosen so that a summary taken from
//! the kept samples would differ: the peak falls between two kept rows.

use smact_app::{Command, Study, Value};

/// A pulse train on the prototype against its preloading springs (4 N,
/// 0.5 N/mm): 12 A pulses of 30 ms every 0.5 s, 3 periods at 1 ms (1500
/// steps).
const SCENARIO: &str = r#"name = "pulses"
[actuator]
preset = "thesis-prototype"
[load]
kind = "spring"
stiffness_n_per_mm = 0.5
preload_n = 4.0
[input]
kind = "pulse-train"
amplitude_a = 12.0
width_s = 0.03
period_s = 0.5
[time]
duration_s = 1.5
step_s = 1.0e-3
"#;

fn study(path: &str, extra: &[&str]) -> Study {
    let mut words = vec!["simulate", path, "--quiet"];
    words.extend_from_slice(extra);
    smact_app::study(&Command::from_args(words).unwrap()).unwrap()
}

/// The report's key-value pairs, numbers in their shortest round-trip form
/// (one text per f64, so equal texts are equal bits; NaN, a figure that is
/// undefined, compares equal to itself).
fn figures(s: &Study) -> Vec<(String, String)> {
    s.summary
        .iter()
        .map(|(k, v)| {
            let v = match v {
                Value::Num(x) => format!("{x:?}"),
                other => format!("{other:?}"),
            };
            (k.clone(), v)
        })
        .collect()
}

fn num(s: &Study, key: &str) -> f64 {
    match s.get(key) {
        Some(Value::Num(x)) => *x,
        other => panic!("{key}: {other:?}"),
    }
}

#[test]
fn the_summary_figures_do_not_depend_on_the_output_sampling() {
    let dir = std::env::temp_dir().join(format!("smact-app-summary-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("steady.toml");
    std::fs::write(&path, SCENARIO).unwrap();
    let p = path.to_str().unwrap();

    let every_step = study(p, &["--series", "--every", "1"]);
    let sparse = study(p, &["--series", "--every", "97"]);
    let summary_only = study(p, &["--summary-only", "--every", "97"]);
    let streamed = study(p, &["--series", "--every", "97", "--format", "csv"]);
    assert!(
        streamed.stream.is_some(),
        "the CSV study streams its series"
    );

    let reference = figures(&every_step);
    for key in [
        "lag_s",
        "rise_time_s",
        "peak_contraction_mm",
        "peak_time_s",
        "settling_time_s",
        "peak_temperature_c",
        "min_rm",
        "energy_j",
        "work_j",
        "work_out_j",
    ] {
        assert!(
            reference.iter().any(|(k, _)| k == key),
            "{key} is not in the report: {reference:?}"
        );
    }
    assert_eq!(figures(&sparse), reference, "--every 97");
    assert_eq!(figures(&summary_only), reference, "--summary-only");
    assert_eq!(figures(&streamed), reference, "streamed CSV");

    // The figures are of every step, not of the kept rows: with every step
    // kept, the largest contraction of the series is the summary's peak (the
    // tracker and the series see the same states) ...
    let peak = num(&every_step, "peak_contraction_mm");
    let all_rows = every_step
        .table("time_series")
        .unwrap()
        .numbers("contraction_mm")
        .unwrap();
    assert_eq!(all_rows.len(), 1501, "1500 steps and the initial state");
    let largest = |v: &[f64]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(largest(&all_rows), peak);
    assert!(peak > 0.1, "the run moves: {peak} mm");
    // ... and every 97th row misses it: the peak is at a step that is not a
    // multiple of 97 (nor the last), so a summary of the kept samples would
    // give another peak and another peak time, and the comparisons above
    // would fail.
    let sparse_rows = sparse
        .table("time_series")
        .unwrap()
        .numbers("contraction_mm")
        .unwrap();
    assert_eq!(sparse_rows.len(), 17, "steps 0, 97, ..., 1455 and the last");
    let peak_step = (num(&every_step, "peak_time_s") / 1e-3).round() as u64;
    assert!(
        peak_step % 97 != 0 && peak_step != 1500,
        "the peak is at kept step {peak_step}: the case cannot tell a sampled summary"
    );
    assert!(
        largest(&sparse_rows) < peak,
        "the sparse rows hold the peak {peak}: the case cannot tell a sampled summary"
    );
    std::fs::remove_dir_all(&dir).ok();
}
