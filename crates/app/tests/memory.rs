//! `smact simulate` without the time series, and with the time series
//! streamed as CSV, uses memory independent of the number of steps: a
//! counting global allocator (this test binary only) records the peak of the
//! bytes live during the study of the same scenario at 10^5 and 10^6 steps
//! (and, for the series, its rendering into a writer).

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use smact_app::Command;
use smact_app::render::Format;

struct Counting;
static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let now = LIVE.fetch_add(layout.size(), Ordering::SeqCst) + layout.size();
        PEAK.fetch_max(now, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        LIVE.fetch_sub(layout.size(), Ordering::SeqCst);
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// The counter is global: the tests of this binary take turns.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

const SCENARIO: &str = r#"
[actuator]
preset = "thesis-prototype"
[load]
kind = "constant-force"
force_n = 3.0
[input]
kind = "pulse-train"
amplitude_a = 8.0
width_s = 0.04
period_s = 0.2
[time]
duration_s = 0.5
step_s = 1e-4
"#;

/// The test scenario written into a fresh directory named after `tag`
/// (removed by the caller): the directory and the file's path.
fn scenario_file(tag: &str) -> (std::path::PathBuf, std::path::PathBuf) {
    let dir = std::env::temp_dir().join(format!("{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("scenario.toml");
    std::fs::write(&path, SCENARIO).unwrap();
    (dir, path)
}

/// The peak of `simulate --series --format csv` (every step a row: the
/// series streamed) and of rendering the study in `format` into a writer
/// that drops the bytes, and the bytes rendered.
fn peak_of_streamed_series(path: &str, steps: u64, format: Format) -> (usize, u64) {
    let step = format!("time.step_s={}", 0.5 / steps as f64);
    let cmd = Command::from_args([
        "simulate", path, "--set", &step, "--every", "1", "--series", "--format", "csv", "--quiet",
    ])
    .unwrap();
    struct Counted(u64);
    impl std::io::Write for Counted {
        fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
            self.0 += b.len() as u64;
            Ok(b.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }
    let base = LIVE.load(Ordering::SeqCst);
    PEAK.store(base, Ordering::SeqCst);
    let study = smact_app::study(&cmd).unwrap();
    let mut out = Counted(0);
    smact_app::render::render_to(&study, format, &mut out).unwrap();
    let peak = PEAK.load(Ordering::SeqCst) - base;
    assert_eq!(study.stream.as_ref().map(|t| t.rows), Some(steps + 1));
    (peak, out.0)
}

fn peak_of_study(path: &str, steps: u64) -> usize {
    let step = format!("time.step_s={}", 0.5 / steps as f64);
    let cmd = Command::from_args([
        "simulate",
        path,
        "--set",
        &step,
        "--summary-only",
        "--quiet",
    ])
    .unwrap();
    let base = LIVE.load(Ordering::SeqCst);
    PEAK.store(base, Ordering::SeqCst);
    let study = smact_app::study(&cmd).unwrap();
    let peak = PEAK.load(Ordering::SeqCst) - base;
    let reported = study
        .summary
        .iter()
        .find(|(k, _)| k == "steps")
        .map(|(_, v)| v.clone());
    assert_eq!(reported, Some(smact_app::Value::from(steps as i64)));
    assert!(study.tables.is_empty(), "summary only: no time series");
    peak
}

#[test]
fn a_summary_only_simulation_uses_memory_independent_of_its_length() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let (dir, path) = scenario_file("smact-app-memory");
    let p = path.to_str().unwrap();
    let medium = peak_of_study(p, 100_000);
    let long = peak_of_study(p, 1_000_000);
    std::fs::remove_dir_all(&dir).ok();
    // Both keep the same: the summary tracker's ~4000 blocks (a few hundred
    // bytes each) and at most ~4000 samples for the figure (208 bytes
    // each); a recorder of every step would add 187 MB at 10^6 steps. The
    // slack, 256 kB, covers the 82 more blocks of the longer run and the
    // allocator's rounding of the reserved vectors.
    assert!(long < 8_000_000, "10^6 steps peaked at {long} bytes");
    assert!(
        long.abs_diff(medium) < 256 * 1024,
        "{medium} vs {long} bytes"
    );
}

#[test]
fn a_streamed_time_series_uses_memory_independent_of_its_length() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let (dir, path) = scenario_file("smact-app-memory-series");
    let p = path.to_str().unwrap();
    let (medium, medium_bytes) = peak_of_streamed_series(p, 100_000, Format::Csv);
    let (long, long_bytes) = peak_of_streamed_series(p, 1_000_000, Format::Csv);
    std::fs::remove_dir_all(&dir).ok();
    // Every step is a row of some 210 bytes of CSV.
    assert!(
        long_bytes > 9 * medium_bytes && long_bytes > 200_000_000,
        "{long_bytes} bytes"
    );
    // Both hold the same: the summary tracker's ~4000 blocks (twice in
    // turn: the run and its replay), the figure's samples (at most 6002 of
    // 208 bytes, 1.25 MB: the extremes of 1000 spans of time) and the CSV
    // writer's buffer; keeping the rows would take 208 bytes a step as
    // samples and some 600 as table values, 0.8 GB at 10^6 steps. The
    // slack, 256 kB, covers the 82 more blocks of the longer run and the
    // allocator's rounding of the reserved vectors.
    // Measured: 2.78 MB and 2.79 MB (2026-12-16).
    assert!(long < 8_000_000, "10^6 rows peaked at {long} bytes");
    assert!(
        long.abs_diff(medium) < 256 * 1024,
        "{medium} vs {long} bytes"
    );
}

#[test]
fn a_streamed_time_series_as_json_or_text_uses_memory_independent_of_its_length() {
    // The renderers of JSON (one replay, each row printed in the kept
    // table's place) and aligned text (two replays: the columns' widths,
    // then the rows) hold one row at a time, as CSV's. Keeping the rows
    // would take some 0.8 kB a row (samples and table values), 0.3 GB at
    // 4 x 10^5 rows; the slack is the CSV test's.
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let (dir, path) = scenario_file("smact-app-memory-json");
    let p = path.to_str().unwrap();
    for format in [Format::Json, Format::Table] {
        let (medium, medium_bytes) = peak_of_streamed_series(p, 100_000, format);
        let (long, long_bytes) = peak_of_streamed_series(p, 400_000, format);
        assert!(
            long_bytes > 3 * medium_bytes,
            "{format:?}: {long_bytes} bytes"
        );
        assert!(
            long < 8_000_000,
            "{format:?}: 4 x 10^5 rows peaked at {long} bytes"
        );
        assert!(
            long.abs_diff(medium) < 256 * 1024,
            "{format:?}: {medium} vs {long} bytes"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}
