//! `smact fmu`: the FMU's zip (model description, shared library, scenario),
//! its errors, and the FMPy checks of crates/fmu/tests/python run from
//! `cargo test` (skipped with a printed reason when python3, FMPy, pytest or
//! numpy is missing, unless `SMACT_REQUIRE_PYTHON=1`).

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::Command as Process;

use crate::util::{examples, fails_with, smact};

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Builds the FMU's shared library (crate smact-fmu-ffi, a cdylib no test
/// target depends on) beside the `smact` binary under test, where `smact fmu`
/// looks for it: a nested `cargo build` of the same profile and target
/// directory, once per test process (up to date after the first).
fn build_library() {
    static BUILT: std::sync::OnceLock<()> = std::sync::OnceLock::new();
    BUILT.get_or_init(|| {
        let profile_dir = crate::util::profile_dir();
        let target = crate::util::target_dir();
        let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
        let mut cmd = Process::new(cargo);
        cmd.args(["build", "--quiet", "-p", "smact-fmu-ffi"])
            .current_dir(repo())
            .env("CARGO_TARGET_DIR", target);
        match profile_dir.file_name().and_then(|n| n.to_str()) {
            Some("debug") => {}
            Some("release") => {
                cmd.arg("--release");
            }
            Some(other) => {
                cmd.args(["--profile", other]);
            }
            None => {}
        }
        let o = cmd.output().expect("cargo can be started");
        assert!(
            o.status.success(),
            "cargo build -p smact-fmu-ffi: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    });
}

fn write_fmu(scenario: &Path, out: &Path, extra: &[&str]) -> String {
    build_library();
    let o = smact()
        .arg("fmu")
        .arg(scenario)
        .arg("--out")
        .arg(out)
        .args(extra)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "smact fmu: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn entries(path: &Path) -> Vec<(String, Vec<u8>)> {
    let mut z = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    (0..z.len())
        .map(|i| {
            let mut f = z.by_index(i).unwrap();
            let mut bytes = Vec::new();
            f.read_to_end(&mut bytes).unwrap();
            (f.name().to_string(), bytes)
        })
        .collect()
}

#[test]
fn the_fmu_is_a_zip_of_description_library_and_scenario() {
    if !cfg!(all(target_os = "linux", target_arch = "x86_64")) {
        return; // the platform folders below are Linux x86-64's
    }
    let dir = tempfile::tempdir().unwrap();
    for (fmi, platform, version) in [("3", "x86_64-linux", "3.0"), ("2", "linux64", "2.0")] {
        let out = dir.path().join(format!("pair{fmi}.fmu"));
        let text = write_fmu(
            &examples().join("prototype-pair-mass.toml"),
            &out,
            &["--fmi", fmi],
        );
        assert!(text.contains("bias_current_a"), "{text}");
        let e = entries(&out);
        let names: Vec<&str> = e.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(
            names,
            [
                "modelDescription.xml",
                &format!("binaries/{platform}/smact_fmu.so"),
                "resources/scenario.toml"
            ]
        );
        let xml = String::from_utf8(e[0].1.clone()).unwrap();
        assert!(xml.contains(&format!("fmiVersion=\"{version}\"")));
        for v in [
            "supply_current_a",
            "bias_current_a",
            "bias_temperature_c",
            "mass_g",
        ] {
            assert!(xml.contains(&format!("name=\"{v}\"")), "{v}");
        }
        assert!(
            !xml.contains("name=\"external_force_n\""),
            "a pair takes no external force"
        );
        // The library is a shared object exporting the FMI functions.
        assert_eq!(&e[1].1[..4], b"\x7fELF");
        assert!(e[1].1.windows(10).any(|w| w == b"fmi3DoStep"));
        // The scenario is the example's, its input off.
        let scenario = String::from_utf8(e[2].1.clone()).unwrap();
        assert!(scenario.contains("kind = \"off\"") && scenario.contains("prestretch_mm = 6.0"));
    }
}

#[test]
fn bad_requests_say_what_is_wrong() {
    build_library();
    let dir = tempfile::tempdir().unwrap();
    let scenario = examples().join("constant-force-step.toml");
    let s = scenario.to_str().unwrap();
    let out = dir.path().join("a.fmu");
    let o = out.to_str().unwrap();
    fails_with(&["fmu", s, "--out", "a.zip"], "must end in .fmu");
    fails_with(&["fmu", s, "--out", o, "--fmi", "1"], "--fmi 1: must be 2");
    fails_with(
        &[
            "fmu",
            s,
            "--out",
            o,
            "--lib",
            "/nonexistent/libsmact_fmu.so",
        ],
        "cargo build --release -p smact-fmu-ffi",
    );
    fails_with(
        &["fmu", s, "--out", o, "--lib", s],
        "not the smact-fmu shared library",
    );
    // A device or a folder is no library, and exists (both said "no such file").
    fails_with(
        &["fmu", s, "--out", o, "--lib", "/dev/null"],
        "--lib /dev/null: not a regular file",
    );
    let d = dir.path().to_str().unwrap();
    fails_with(
        &["fmu", s, "--out", o, "--lib", d],
        &format!("--lib {d}: a folder, not a file"),
    );
    fails_with(
        &["fmu", s, "--out", o, "--set", "load.force_n=-1"],
        "load.force_n",
    );
    fails_with(
        &["fmu", s, "--out", "/nonexistent/dir/a.fmu"],
        "does not exist",
    );
    let swept = dir.path().join("swept.toml");
    std::fs::write(
        &swept,
        std::fs::read_to_string(&scenario).unwrap()
            + "\n[sweep]\nkey = \"load.force_n\"\nvalues = [1.0, 2.0]\n",
    )
    .unwrap();
    fails_with(&["fmu", swept.to_str().unwrap(), "--out", o], "[sweep]");
    assert!(!out.exists(), "nothing written on failure");
}

/// Why the FMPy checks cannot run here, if they cannot.
fn python_missing() -> Option<String> {
    match Process::new("python3")
        .args(["-c", "import fmpy, pytest, numpy"])
        .output()
    {
        Err(e) => Some(format!("python3 cannot be started ({e})")),
        Ok(o) if !o.status.success() => Some(format!(
            "python3 lacks fmpy, pytest or numpy ({}); install them with `python3 -m pip \
             install fmpy pytest numpy`",
            String::from_utf8_lossy(&o.stderr)
                .trim()
                .lines()
                .last()
                .unwrap_or("")
        )),
        Ok(_) => None,
    }
}

/// The FMPy checks (crates/fmu/tests/python/test_fmu.py): validation, a
/// pulse against `smact simulate`, independence, reset, saved states, errors.
#[test]
fn fmpy_checks_the_fmu() {
    if let Some(why) = python_missing() {
        if std::env::var("SMACT_REQUIRE_PYTHON").is_ok_and(|v| v == "1") {
            panic!("SMACT_REQUIRE_PYTHON=1 but {why}");
        }
        eprintln!("skipped fmpy_checks_the_fmu: {why}");
        println!("skipped fmpy_checks_the_fmu: {why}");
        return;
    }
    build_library();
    let tests = repo().join("crates/fmu/tests/python");
    let o = Process::new("python3")
        .args(["-m", "pytest", "-q", "-p", "no:cacheprovider"])
        .arg(&tests)
        .env("SMACT_BIN", env!("CARGO_BIN_EXE_smact"))
        .env("PYTHONDONTWRITEBYTECODE", "1")
        .current_dir(std::env::temp_dir())
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(
        o.status.success(),
        "pytest of the FMU failed:\n{stdout}\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    println!("{stdout}");
    assert!(stdout.contains(" passed"), "{stdout}");
    assert!(
        !stdout.contains("skipped"),
        "every FMPy check ran: {stdout}"
    );
}
