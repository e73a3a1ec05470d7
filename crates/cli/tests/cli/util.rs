//! Helpers shared by the CLI tests: run the binary, parse its JSON, expect failures.

use std::path::PathBuf;

use assert_cmd::Command;
use serde_json::Value;

/// The `smact` binary under test.
pub fn smact() -> Command {
    Command::cargo_bin("smact").unwrap()
}

/// Runs `smact ARGS --format json`, which must succeed, and parses its output.
/// The arguments may be `&str` or paths (`OsStr`).
pub fn json<S: AsRef<std::ffi::OsStr> + std::fmt::Debug>(args: &[S]) -> Value {
    let out = smact()
        .args(args)
        .args(["--format", "json"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// Runs `smact ARGS`, which must fail without a panic and say `needle` on stderr.
pub fn fails_with(args: &[&str], needle: &str) {
    let out = smact().args(args).output().unwrap();
    assert!(!out.status.success(), "{args:?} should fail");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains(needle),
        "{args:?}: stderr lacks '{needle}': {err}"
    );
    assert!(!err.contains("panicked"), "{err}");
}

/// Runs `smact ARGS`, which must exit with `code`, and returns its stderr.
pub fn stderr_of(args: &[&str], code: i32) -> String {
    let out = smact().args(args).output().unwrap();
    assert_eq!(out.status.code(), Some(code), "{args:?}");
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The repository's `examples/` directory.
pub fn examples() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

/// The example actuator files.
pub fn examples_dir() -> PathBuf {
    examples().join("actuators")
}

/// The profile folder of the binary under test (`<target>/debug`, `<target>/release`).
pub fn profile_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_BIN_EXE_smact"))
        .parent()
        .unwrap()
        .to_path_buf()
}

/// The target directory of the binary under test (for nested builds that
/// must reuse its artifacts).
pub fn target_dir() -> PathBuf {
    profile_dir().parent().unwrap().to_path_buf()
}

/// The codes of a JSON study's warnings, in order.
pub fn warning_codes(v: &Value) -> Vec<String> {
    v["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w["code"].as_str().unwrap().to_string())
        .collect()
}

/// The messages of a JSON study's warnings with `code`, in order.
pub fn warnings_of(v: &Value, code: &str) -> Vec<String> {
    v["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|w| w["code"] == code)
        .map(|w| w["message"].as_str().unwrap().to_string())
        .collect()
}
