//! A streamed time series (`simulate --format csv` with `--series` or
//! `--out`: rows rendered one by one from a replay of the run) gives the
//! bytes of the kept table's CSV, for a single run, a sweep, a closed loop
//! and a pair with a mass; the streamed study keeps no rows.

use smact_app::render::{Format, render, render_to};
use smact_app::{Command, Study};

fn examples() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

fn study(args: &[&str], format: &str) -> Study {
    let mut words = vec!["simulate".to_string()];
    words.extend(args.iter().map(|s| s.to_string()));
    words.extend(["--series", "--quiet", "--format", format].map(String::from));
    smact_app::study(&Command::from_args(words).unwrap()).unwrap()
}

/// The CSV of the streamed study against the CSV rendering of the same run
/// with its rows kept (the in-memory path: the study as built for --format
/// table, rendered as CSV).
fn same_bytes(args: &[&str]) -> usize {
    let kept = study(args, "table");
    assert!(kept.stream.is_none());
    let expected = render(&kept, Format::Csv);
    let streamed = study(args, "csv");
    let st = streamed.stream.as_ref().expect("a streamed series");
    assert!(
        streamed.tables.iter().all(|t| t.name != "time_series"),
        "the streamed study keeps no series rows"
    );
    let mut bytes = Vec::new();
    render_to(&streamed, Format::Csv, &mut bytes).unwrap();
    let got = String::from_utf8(bytes).unwrap();
    assert_eq!(got.len(), expected.len(), "{args:?}: lengths differ");
    assert!(got == expected, "{args:?}: bytes differ");
    // `render` of the streamed study (a replay into memory) agrees too.
    assert!(render(&streamed, Format::Csv) == expected);
    // And so do the streamed text (two replays) and JSON reports.
    for format in [Format::Json, Format::Table] {
        let mut bytes = Vec::new();
        render_to(&streamed, format, &mut bytes).unwrap();
        let expected = render(&kept, format);
        assert!(
            String::from_utf8(bytes).unwrap() == expected,
            "{args:?}: {format:?} differs"
        );
    }
    let rows = kept.table("time_series").unwrap().rows.len();
    assert_eq!(st.rows, rows as u64);
    rows
}

#[test]
fn a_streamed_series_has_the_bytes_of_the_kept_one() {
    let ex = |name: &str| examples().join(name).to_str().unwrap().to_string();
    // Open loop, one actuator, every step: 1.0 s / 1e-4 s + the t = 0 row.
    let rows = same_bytes(&[&ex("constant-force-step.toml"), "--every", "1"]);
    assert_eq!(rows, 10_001);
    // A sweep: one table of every run's rows, the sweep value first.
    same_bytes(&[
        &ex("prototype-pulse-amplitude.toml"),
        "--set",
        "time.duration_s=0.1",
    ]);
    // A closed loop (the set point column) and a pair with a mass (bias_* and velocity).
    same_bytes(&[
        &ex("control-switching.toml"),
        "--set",
        "time.duration_s=0.5",
        "--set",
        "input.window_s=0.2",
    ]);
    same_bytes(&[&ex("prototype-pair-mass.toml")]);
    // A row count that is not a multiple of `every` keeps the last step.
    same_bytes(&[&ex("spring-pulse-train.toml"), "--every", "7"]);
}

#[test]
fn a_series_beyond_the_kept_rows_streams_in_every_format() {
    let ex = examples().join("constant-force-step.toml");
    let p = ex.to_str().unwrap();
    let words = |duration: &'static str, format: &'static str| {
        [
            "simulate", p, "--set", duration, "--every", "1", "--series", "--format", format,
            "--quiet",
        ]
    };
    // 60 s of 1e-4 s steps, every step: 600 001 rows and the summary's
    // last, beyond the 500 000 kept in memory (it was refused for JSON and
    // text: "use --format csv"). Now streamed, as CSV always is; 30 s
    // (300 001 rows) stay kept.
    for format in ["json", "table"] {
        let s = smact_app::study(&Command::from_args(words("time.duration_s=60", format)).unwrap())
            .unwrap();
        assert_eq!(s.stream.as_ref().map(|t| t.rows), Some(600_001), "{format}");
        assert!(s.tables.iter().all(|t| t.name != "time_series"), "{format}");
        let s = smact_app::study(&Command::from_args(words("time.duration_s=30", format)).unwrap())
            .unwrap();
        assert!(
            s.stream.is_none() && s.table("time_series").is_some(),
            "{format}"
        );
    }
    // ... and beyond the streamed limit of 10^9 rows (checked before any work).
    let e = smact_app::study(
        &Command::from_args([
            "simulate",
            p,
            "--set",
            "time.duration_s=200000",
            "--every",
            "1",
            "--series",
            "--format",
            "csv",
        ])
        .unwrap(),
    )
    .unwrap_err();
    assert!(e.message().contains("1e9"), "{}", e.message());
}
