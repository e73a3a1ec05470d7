//! Helpers shared by the commands: loading inputs and validating numbers at
//! the edge, with messages that name the flag, the value and what is allowed.

use std::path::Path;

use anyhow::{Context, Result, bail};
use smact::fiber::{Material, PRESET_NAMES};

/// A material from a preset name or a TOML file path.
pub fn load_material(spec: &str) -> Result<Material> {
    if let Ok(m) = Material::preset(spec) {
        return Ok(m);
    }
    let path = Path::new(spec);
    if !path.exists() {
        bail!(
            "material '{spec}' is neither a preset ({}) nor an existing file",
            PRESET_NAMES.join(", ")
        );
    }
    let text =
        std::fs::read_to_string(path).with_context(|| format!("reading material file {spec}"))?;
    Material::from_toml_str(&text).with_context(|| format!("material file {spec}"))
}

/// `value` must be finite and strictly positive.
pub fn positive(flag: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        bail!("{flag} ({value}) must be a positive number")
    }
}

/// `value` must be finite and not negative.
pub fn non_negative(flag: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        bail!("{flag} ({value}) must be zero or a positive number")
    }
}

/// `value` must be finite and within `[lo, hi]`.
pub fn within(flag: &str, value: f64, lo: f64, hi: f64) -> Result<f64> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(value)
    } else {
        bail!("{flag} ({value}) must be between {lo} and {hi}")
    }
}

/// `value` must be finite.
pub fn finite(flag: &str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        bail!("{flag} ({value}) must be a finite number")
    }
}

/// Largest current any flag accepts, A. A 100 um fiber is past its melting
/// point within microseconds long before this; the bound only keeps the
/// exact thermal solution (which squares the current) finite.
pub const MAX_CURRENT_A: f64 = 1000.0;

/// Temperatures any flag accepts, degC: absolute zero up to 2000 C (NiTi melts near 1310 C).
pub const TEMPERATURE_RANGE_C: (f64, f64) = (-273.15, 2000.0);

/// A current flag: finite, `0 <= value <= MAX_CURRENT_A`.
pub fn current(flag: &str, value: f64) -> Result<f64> {
    if value.is_finite() && (0.0..=MAX_CURRENT_A).contains(&value) {
        Ok(value)
    } else {
        bail!("{flag} ({value}) must be a current between 0 and {MAX_CURRENT_A} A")
    }
}

/// A temperature flag: finite, within [`TEMPERATURE_RANGE_C`].
pub fn temperature(flag: &str, value: f64) -> Result<f64> {
    let (lo, hi) = TEMPERATURE_RANGE_C;
    if value.is_finite() && (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        bail!("{flag} ({value}) must be a temperature between {lo} and {hi} C")
    }
}

/// A count of points for a curve: at least 2, at most 10 million.
pub fn points(flag: &str, n: usize) -> Result<usize> {
    if (2..=10_000_000).contains(&n) {
        Ok(n)
    } else {
        bail!("{flag} ({n}) must be between 2 and 10000000")
    }
}

/// `n` evenly spaced values from `a` to `b` inclusive.
pub fn linspace(a: f64, b: f64, n: usize) -> impl Iterator<Item = f64> {
    let step = if n > 1 { (b - a) / (n - 1) as f64 } else { 0.0 };
    (0..n).map(move |i| if i + 1 == n { b } else { a + step * i as f64 })
}
