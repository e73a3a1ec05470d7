//! End-to-end tests of `smact compare`: inputs are bounded at the edge.

use crate::util::*;

#[test]
fn compare_takes_negative_numbers_to_the_validator() {
    // Without allow_negative_numbers clap said "unexpected argument '-1'".
    fails_with(
        &["compare", "--pressure-bar", "-1"],
        "--pressure-bar = -1 is invalid: must be between 0.001 and 100",
    );
}

#[test]
fn compare_pressure_and_currents_are_bounded() {
    fails_with(
        &["compare", "--pressure-bar", "1e9"],
        "--pressure-bar = 1e9 is invalid: must be between 0.001 and 100",
    );
    // Before: a nonsense library message ("steady temperature ... is only 1e21 C").
    fails_with(
        &["compare", "--pulse-fiber-current-a", "1e9"],
        "--pulse-fiber-current-a = 1e9 is invalid: must be a current between 0 and 1000 A",
    );
    fails_with(
        &["compare", "--rated-margin-c", "1e9"],
        "--rated-margin-c = 1e9 is invalid: must be between 0 and 500",
    );
}
