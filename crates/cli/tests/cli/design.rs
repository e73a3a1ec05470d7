//! End-to-end tests of `smact design`: errors name the flag that caused them.

use crate::util::*;

#[test]
fn design_range_and_sweep_errors_name_the_flag() {
    let base = ["design", "--stroke-mm", "2.5", "--force-n", "4"];
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        base.iter().copied().chain(extra.iter().copied()).collect()
    };
    fails_with(
        &with(&["--solve", "la", "--range", "-5", "10"]),
        "--solve length_mm --range -5 10",
    );
    fails_with(
        &with(&["--sweep", "la", "--from=-10", "--to", "10"]),
        "--sweep length_mm --from -10 --to 10",
    );
    fails_with(
        &with(&["--sweep", "la", "--from", "nan", "--to", "10"]),
        "--from (NaN) must be a finite number",
    );
    fails_with(
        &with(&["--solve", "nn", "--max-strain", "5"]),
        "--max-strain (5) must be between 0 and 1",
    );
}
