//! End-to-end tests of `smact reproduce` that stay fast: destinations are
//! checked before the (long) reproduction runs.

use crate::util::*;

#[test]
fn reproduce_checks_destinations_before_writing_anything() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("figures");
    let validation = dir.path().join("missing/VALIDATION.md");
    smact()
        .args(["reproduce", "--out"])
        .arg(&out)
        .arg("--validation")
        .arg(&validation)
        .assert()
        .failure()
        .stderr(predicates::str::contains("--validation"));
    assert!(
        !out.exists(),
        "figures were written although --validation fails"
    );
    // --out naming an existing file.
    let file = dir.path().join("a-file");
    std::fs::write(&file, "x").unwrap();
    fails_with(
        &["reproduce", "--out", file.to_str().unwrap()],
        "exists and is not a folder",
    );
}
