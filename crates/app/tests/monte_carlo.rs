//! `smact simulate --monte-carlo`: the study's figures come from runs that
//! the scalar simulator reproduces one by one, and they do not depend on the
//! number of threads.

use smact::sim::monte_carlo::MonteCarlo;
use smact::sim::{NullSink, ScenarioDoc, Simulator};
use smact_app::Command;

const SCENARIO: &str = r#"
[actuator]
preset = "thesis-prototype"
ambient_c = 25.0
[load]
kind = "constant-force"
force_n = 3.0
[input]
kind = "step"
amplitude_a = 6.0
start_s = 0.01
[time]
duration_s = 0.3
step_s = 5e-4
[monte_carlo]
runs = 9
seed = 5
[[monte_carlo.vary]]
key = "actuator.ambient_c"
dist = "uniform"
low = 15.0
high = 35.0
[[monte_carlo.vary]]
key = "load.force_n"
dist = "normal"
sd_rel = 0.05
"#;

fn row(study: &smact_app::Study, figure: &str) -> Vec<f64> {
    let t = study.table("monte_carlo_summary").expect("summary table");
    let r = t
        .rows
        .iter()
        .find(|r| r[0] == smact_app::Value::from(figure))
        .expect("figure row");
    r[1..]
        .iter()
        .map(|v| match v {
            smact_app::Value::Num(x) => *x,
            smact_app::Value::Int(n) => *n as f64,
            _ => f64::NAN,
        })
        .collect()
}

#[test]
fn monte_carlo_figures_are_the_scalar_runs_percentiles_whatever_the_threads() {
    let dir = std::env::temp_dir().join(format!("smact-app-mc-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("mc.toml");
    std::fs::write(&path, SCENARIO).unwrap();
    let p = path.to_str().unwrap();
    let cmd = Command::from_args(["simulate", p, "--monte-carlo", "9", "--quiet"]).unwrap();
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let two = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    let a = one.install(|| smact_app::study(&cmd)).unwrap();
    let b = two.install(|| smact_app::study(&cmd)).unwrap();
    assert_eq!(a.tables, b.tables, "1 and 2 threads give the same figures");

    // The reference: each run built and stepped here by the scalar engine.
    let doc = ScenarioDoc::parse(SCENARIO).unwrap();
    let mc = MonteCarlo::from_doc(&doc).unwrap().unwrap();
    let in_run_order: Vec<f64> = (0..9)
        .map(|i| {
            let (_, d) = mc.run_doc(&doc, i).unwrap();
            let sim = Simulator::new(&d.scenario().unwrap()).unwrap();
            sim.run(&mut NullSink).unwrap().peak_contraction_mm
        })
        .collect();
    let mut peaks = in_run_order.clone();
    peaks.sort_by(f64::total_cmp);
    // defined, mean, sd, min, p5, p50, p95, max
    let got = row(&a, "peak_contraction_mm");
    assert_eq!(got[0], 9.0);
    assert_eq!(got[3], peaks[0]);
    assert_eq!(got[7], peaks[8]);
    // p5 of 9 values: h = 8 * 0.05 = 0.4, between the two smallest.
    assert_eq!(got[4], peaks[0] + 0.4 * (peaks[1] - peaks[0]));
    assert_eq!(got[5], peaks[4]);
    // The mean and the sample standard deviation (divided by n - 1 = 8, as
    // docs/MODEL-sim.md says), by hand from the nine peaks: within 1e-12
    // relative, room for the rounding of sums of nine terms taken in another
    // order than the study's (run order here, ascending there; some 1e-16
    // each, amplified in the deviations by mean/sd, kept below 1e3 here).
    let n = in_run_order.len() as f64;
    let mean = in_run_order.iter().sum::<f64>() / n;
    let ss: f64 = in_run_order.iter().map(|p| (p - mean) * (p - mean)).sum();
    let sd = (ss / (n - 1.0)).sqrt();
    assert!(mean / sd < 1e3, "mean {mean}, sd {sd}");
    assert!(
        (got[1] - mean).abs() <= 1e-12 * mean.abs(),
        "mean {} vs {mean}",
        got[1]
    );
    assert!((got[2] - sd).abs() <= 1e-12 * sd, "sd {} vs {sd}", got[2]);
    // Over n the sd would be sqrt(8/9) = 0.943 of it: the check tells them apart.
    assert!((got[2] - (ss / n).sqrt()).abs() > 1e-3 * sd);
    // The varied runs differ (otherwise the test could not tell them apart).
    assert!(peaks[8] - peaks[0] > 1e-3, "{peaks:?}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_controlled_monte_carlo_reports_the_closed_loop_figures_of_its_runs() {
    // The same plant and tolerances under PI control of its contraction:
    // the distributions cover the closed-loop figures too (an engineer's
    // question is how the settling and the error spread), each one the
    // scalar runs' own; an open-loop scenario has none of them.
    let controlled = SCENARIO.replace(
        "kind = \"step\"\namplitude_a = 6.0\nstart_s = 0.01",
        "kind = \"controller\"\nlaw = \"pid\"\ntarget_mm = 1.0\nhigh_a = 8.0\n\
         kp_a_per_mm = 5.0\nki_a_per_mm_s = 20.0\nsample_s = 5e-3\nwindow_s = 0.1",
    );
    assert_ne!(controlled, SCENARIO);
    let dir = std::env::temp_dir().join(format!("smact-app-mc-pid-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let study = |text: &str| {
        let path = dir.join("mc.toml");
        std::fs::write(&path, text).unwrap();
        let cmd =
            Command::from_args(["simulate", path.to_str().unwrap(), "--monte-carlo", "9"]).unwrap();
        smact_app::study(&cmd).unwrap()
    };
    let open = study(SCENARIO);
    let t = open.table("monte_carlo_summary").unwrap();
    assert!(
        !t.rows
            .iter()
            .any(|r| r[0] == smact_app::Value::from("overshoot_mm")),
        "an open-loop run has no closed-loop figures"
    );
    let closed = study(&controlled);
    let doc = ScenarioDoc::parse(&controlled).unwrap();
    let mc = MonteCarlo::from_doc(&doc).unwrap().unwrap();
    let runs: Vec<_> = (0..9)
        .map(|i| {
            let (_, d) = mc.run_doc(&doc, i).unwrap();
            let sim = Simulator::new(&d.scenario().unwrap()).unwrap();
            sim.run(&mut NullSink).unwrap().control.unwrap()
        })
        .collect();
    for (figure, get) in [
        (
            "rms_error_mm",
            (|c| c.rms_error_mm) as fn(&smact::sim::ControlSummary) -> f64,
        ),
        ("overshoot_mm", |c| c.overshoot_mm),
        ("current_switches", |c| c.current_switches as f64),
        ("window_power_w", |c| c.window_power_w),
    ] {
        let mut v: Vec<f64> = runs.iter().map(get).collect();
        v.sort_by(f64::total_cmp);
        let got = row(&closed, figure);
        // defined, mean, sd, min, p5, p50, p95, max: the extremes and the
        // median are order statistics of the nine runs, exactly.
        assert_eq!(
            (got[0], got[3], got[5], got[7]),
            (9.0, v[0], v[4], v[8]),
            "{figure}"
        );
        if figure == "rms_error_mm" {
            assert!(v[8] > v[0], "the drawn runs differ: {v:?}");
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn design_tolerances_give_the_probability_of_meeting_the_force() {
    // In Austenite at a fixed stroke the fiber stress is Ep * strain, set by
    // the geometry alone, so the force scales with the fiber's area: a
    // solution that pulls exactly F at the nominal diameter d0 pulls F
    // (d/d0)^2 with diameter d, and meets F exactly when d >= d0. The
    // probability must then be the fraction of runs whose drawn diameter is
    // at least d0 (computed here from the draws themselves).
    let dir = std::env::temp_dir().join(format!("smact-app-tol-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("tol.toml");
    let tol = r#"
[monte_carlo]
runs = 40
seed = 9
[[monte_carlo.vary]]
key = "actuator.spec.fiber_diameter_mm"
dist = "normal"
sd_rel = 0.02
"#;
    std::fs::write(&path, tol).unwrap();
    let p = path.to_str().unwrap();
    let cmd = Command::from_args([
        "design",
        "--preset",
        "thesis-prototype",
        "--force-n",
        "3",
        "--stroke-mm",
        "2.5",
        "--solve",
        "la",
        "--tolerances",
        p,
    ])
    .unwrap();
    let study = smact_app::study(&cmd).unwrap();
    let t = study.table("tolerance_analysis").expect("tolerance table");
    assert!(!t.rows.is_empty());
    // The reference: the same draws, on the description's own keys.
    let spec_doc = ScenarioDoc::parse(&format!(
        "fiber_diameter_mm = 0.1\n{}",
        tol.replace("actuator.spec.", "")
    ))
    .unwrap();
    let mc = MonteCarlo::from_doc(&spec_doc).unwrap().unwrap();
    let above = (0..40).filter(|&i| mc.values(i)[0] >= 0.1).count();
    assert!(above > 5 && above < 35, "the draws straddle d0: {above}");
    let col = t.column("p_meets_force").unwrap();
    for row in &t.rows {
        assert_eq!(
            row[col],
            smact_app::Value::Num(above as f64 / 40.0),
            "{row:?}"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn optimize_tolerances_scale_each_designs_force_with_the_fiber_area() {
    // In Austenite a design's force at the stroke is Ep * strain * factor *
    // area: the strain and factor are fixed by its geometry, so under drawn
    // fiber diameters d_i around the design's own d0 the forces are exactly
    // F_nom * (d_i / d0)^2. With 41 runs the 5, 50 and 95 % percentiles are
    // order statistics (h = 0.05 * 40 = 2, 20, 38), so they are the nominal
    // force scaled by the drawn diameter of the same rank (to rounding,
    // 1e-12), and p_meets_force is the fraction of draws with
    // F_nom (d_i/d0)^2 >= the required force.
    let dir = std::env::temp_dir().join(format!("smact-app-opt-tol-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("tol.toml");
    let tol = "[monte_carlo]\nruns = 41\nseed = 3\n[[monte_carlo.vary]]\n\
               key = \"actuator.spec.fiber_diameter_mm\"\ndist = \"normal\"\nsd_rel = 0.15\n";
    std::fs::write(&path, tol).unwrap();
    // The lightest designs of this grid pull 4.4-5.3 N; a 15 % spread of
    // the diameter (30 % of the area) takes some runs below 3.3 N.
    let required = 3.3;
    let cmd = Command::from_args([
        "optimize",
        "--preset",
        "microgripper-a",
        "--envelope-diameter-mm",
        "6",
        "--envelope-length-mm",
        "13",
        "--stroke-mm",
        "0.3",
        "--goal",
        "min-mass",
        "--force-n",
        &required.to_string(),
        "--top",
        "3",
        "--notches-max",
        "6",
        "--disks-max",
        "6",
        "--diameter-points",
        "6",
        "--length-points",
        "6",
        "--beta-points",
        "6",
        "--quiet",
        "--tolerances",
        path.to_str().unwrap(),
    ])
    .unwrap();
    let study = smact_app::study(&cmd).unwrap();
    let designs = study.table("designs").unwrap();
    let t = study.table("tolerance_analysis").unwrap();
    assert_eq!(t.rows.len(), designs.rows.len());
    let num = |v: &smact_app::Value| match v {
        smact_app::Value::Num(x) => *x,
        smact_app::Value::Int(i) => *i as f64,
        other => panic!("{other:?}"),
    };
    let col = |tab: &smact_app::Table, name: &str| tab.column(name).unwrap();
    let mut strictly_between = 0;
    for (drow, trow) in designs.rows.iter().zip(&t.rows) {
        let f_nom = num(&drow[col(designs, "force_n")]);
        let d0 = num(&drow[col(designs, "fiber_diameter_mm")]);
        assert_eq!(num(&trow[col(t, "force_n")]), f_nom);
        // The reference draws: the same table on a description whose
        // fiber_diameter_mm is the design's.
        let doc = ScenarioDoc::parse(&format!(
            "fiber_diameter_mm = {d0}\n{}",
            tol.replace("actuator.spec.", "")
        ))
        .unwrap();
        let mc = MonteCarlo::from_doc(&doc).unwrap().unwrap();
        let mut f: Vec<f64> = (0..41)
            .map(|i| f_nom * (mc.values(i)[0] / d0).powi(2))
            .collect();
        f.sort_by(f64::total_cmp);
        // The order statistics h = 40 p (above), not the crate's percentile.
        for (name, k) in [("force_p5_n", 2), ("force_p50_n", 20), ("force_p95_n", 38)] {
            let got = num(&trow[col(t, name)]);
            let want = f[k];
            assert!(
                (got - want).abs() <= 1e-12 * want,
                "{name}: {got} vs {want}"
            );
        }
        let meets = f.iter().filter(|&&x| x >= required).count() as f64 / 41.0;
        let p = num(&trow[col(t, "p_meets_force")]);
        assert_eq!(p, meets, "design of {f_nom} N");
        if p > 0.0 && p < 1.0 {
            strictly_between += 1;
        }
    }
    // At least one design close enough to the requirement that the
    // tolerances matter (else the test would not test the threshold).
    assert!(strictly_between >= 1, "{:?}", t.rows);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn monte_carlo_refuses_the_flags_it_would_ignore() {
    // Regression: `--shard` and `--cycles` on a [monte_carlo] scenario were
    // silently ignored (the analysis ran whole and reported no life).
    let dir = std::env::temp_dir().join(format!("smact-app-mc-flags-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("mc.toml");
    std::fs::write(&path, SCENARIO).unwrap();
    let p = path.to_str().unwrap();
    for (flag, value, says) in [
        ("--shard", "1/2", "runs whole"),
        ("--cycles", "1000", "reports no life"),
    ] {
        let cmd = Command::from_args(["simulate", p, flag, value, "--quiet"]).unwrap();
        let e = smact_app::study(&cmd).unwrap_err();
        assert_eq!(e.exit_code(), 2, "{flag}");
        assert!(e.message().contains(says), "{flag}: {}", e.message());
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_frequency_response_monte_carlo_is_its_runs_responses_whatever_the_threads() {
    // The Flexinol wire's frequency response (5 frequencies, 0.01-10 Hz)
    // with the room at 15-35 C and the wire's diameter +-2 % (1 sd): each
    // run is a whole response; its bandwidth's distribution and the stroke
    // bands must be those of the responses built here, one per drawn run,
    // through smact_sim alone.
    let base = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/straight-wire-frequency-response.toml"
    ))
    .unwrap()
    .replace("points = 13", "points = 5");
    let text = format!(
        "{base}\n[monte_carlo]\nruns = 9\nseed = 11\n\
         [[monte_carlo.vary]]\nkey = \"actuator.ambient_c\"\ndist = \"uniform\"\nlow = 15.0\nhigh = 35.0\n\
         [[monte_carlo.vary]]\nkey = \"actuator.spec.fiber_diameter_mm\"\ndist = \"normal\"\nsd_rel = 0.02\n"
    );
    let dir = std::env::temp_dir().join(format!("smact-app-mc-fr-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("fr.toml");
    std::fs::write(&path, &text).unwrap();
    let cmd = Command::from_args(["simulate", path.to_str().unwrap(), "--quiet"]).unwrap();
    let pool = |n| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
    };
    let a = pool(1).install(|| smact_app::study(&cmd)).unwrap();
    let b = pool(2).install(|| smact_app::study(&cmd)).unwrap();
    assert_eq!(a.tables, b.tables, "1 and 2 threads give the same figures");

    // The reference: each run's document, its response through smact_sim.
    use smact::sim::frequency::{CyclePoint, FrequencyResponse};
    let doc = ScenarioDoc::parse(&text).unwrap();
    let mc = MonteCarlo::from_doc(&doc).unwrap().unwrap();
    let (mut bws, mut pp_at_01hz) = (Vec::new(), Vec::new());
    for i in 0..9 {
        let (_, d) = mc.run_doc(&doc, i).unwrap();
        let fr = FrequencyResponse::from_doc(&d).unwrap().unwrap();
        let pts: Vec<CyclePoint> = (0..fr.frequencies.len())
            .map(|k| {
                let (g, sc) = fr.scenario(k).unwrap();
                fr.run(g, &Simulator::new(&sc).unwrap()).unwrap().0
            })
            .collect();
        bws.push(fr.bandwidth(&pts).bandwidth_hz.unwrap());
        pp_at_01hz.push(pts[1].stroke_pp_mm()); // 0.01 * 1000^(1/4) = 0.0562 Hz
    }
    let mut sorted = bws.clone();
    sorted.sort_by(f64::total_cmp);
    // defined, mean, sd, min, p5, p50, p95, max: order statistics exactly
    // (p50 of 9 values is the fifth), the mean to the rounding of 9 terms.
    let got = row(&a, "bandwidth_hz");
    assert_eq!(got[0], 9.0);
    assert_eq!((got[3], got[5], got[7]), (sorted[0], sorted[4], sorted[8]));
    let mean = bws.iter().sum::<f64>() / 9.0;
    assert!(
        (got[1] - mean).abs() <= 1e-12 * mean,
        "{} vs {mean}",
        got[1]
    );
    // The draws matter: the room and the diameter move the bandwidth (by 4 %
    // over these nine runs on this coarse grid; 2 % would still tell a study
    // that ignored the draws, which would give nine equal values).
    assert!(sorted[8] / sorted[0] > 1.02, "{sorted:?}");
    // The stroke band at the second frequency: the runs' median.
    let bands = a.table("frequency_response_bands").unwrap();
    let mut pp = pp_at_01hz.clone();
    pp.sort_by(f64::total_cmp);
    assert_eq!(bands.rows[1][2], smact_app::Value::Num(pp[4]));
    std::fs::remove_dir_all(&dir).ok();
}
