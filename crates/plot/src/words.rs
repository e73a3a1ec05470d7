//! Numbers and axis titles for people. [`number`]: the one number formatter
//! of smact's reports (six significant digits, no trailing zeros).
//! Axis titles in words: a column key with its unit suffix (`temperature_c`,
//! `force_n`, `stress_MPa`) becomes the title a paper prints
//! ("Temperature (°C)", "Force (N)", "Stress (MPa)"). Titles already in
//! words (anything with a space) are kept as given. The unit suffixes are
//! the project's key convention (ARCHITECTURE.md, "One unit system").

/// Unit suffixes of keys, and how a title prints them.
const UNITS: [(&str, &str); 22] = [
    ("c", "°C"),
    ("k", "K"),
    ("mm", "mm"),
    ("um", "µm"),
    ("m", "m"),
    ("n", "N"),
    ("mpa", "MPa"),
    ("s", "s"),
    ("ms", "ms"),
    ("a", "A"),
    ("ma", "mA"),
    ("v", "V"),
    ("w", "W"),
    ("j", "J"),
    ("g", "g"),
    ("deg", "deg"),
    ("ohm", "Ω"),
    ("bar", "bar"),
    ("hz", "Hz"),
    ("pct", "%"),
    ("mm2", "mm²"),
    ("c_per_s", "°C/s"),
];

/// Names that read better spelled out.
const NAMES: [(&str, &str); 5] = [
    ("rm", "Martensite fraction Rm"),
    ("work out", "Output work"),
    ("la", "Length La"),
    ("psi", "Bending axis psi"),
    ("theta", "Bend angle theta"),
];

/// The axis title of a key: `"stroke_mm"` -> `"Stroke (mm)"`,
/// `"temperature_C"` -> `"Temperature (°C)"`, `"fiber_strain"` ->
/// `"Fiber strain (-)"` (strains and fractions are dimensionless); a label
/// with a space is returned unchanged.
///
/// ```
/// use smact_plot::axis_title;
/// assert_eq!(axis_title("temperature_C"), "Temperature (°C)");
/// assert_eq!(axis_title("force_n"), "Force (N)");
/// assert_eq!(axis_title("fiber_strain"), "Fiber strain (-)");
/// assert_eq!(axis_title("work_out_j"), "Output work (J)");
/// assert_eq!(axis_title("Rm (Martensite fraction)"), "Rm (Martensite fraction)");
/// ```
pub fn axis_title(label: &str) -> String {
    if label.is_empty() || label.contains(' ') || label.contains('(') {
        return label.to_string();
    }
    let lower = label.to_ascii_lowercase();
    let parts: Vec<&str> = lower.split('_').collect();
    // The longest unit suffix (two tokens first: "c_per_s").
    let mut unit = None;
    let mut name_len = parts.len();
    for take in [3usize, 1] {
        if parts.len() > take {
            let suffix = parts[parts.len() - take..].join("_");
            if let Some((_, u)) = UNITS.iter().find(|(k, _)| *k == suffix) {
                unit = Some(*u);
                name_len = parts.len() - take;
                break;
            }
        }
    }
    let name = parts[..name_len].join(" ");
    let name = NAMES
        .iter()
        .find(|(k, _)| *k == name)
        .map_or(name.clone(), |(_, v)| v.to_string());
    let mut words = name;
    if let Some(first) = words.get(0..1) {
        words = first.to_uppercase() + &words[1..];
    }
    let dimensionless = ["strain", "fraction", "rm", "gain", "margin", "efficiency"]
        .iter()
        .any(|w| lower.ends_with(w));
    match unit {
        Some(u) => format!("{words} ({u})"),
        None if dimensionless => format!("{words} (-)"),
        None => words,
    }
}

/// Numbers with six significant digits, without trailing noise.
///
/// ```
/// use smact_plot::number;
/// assert_eq!(number(4179.6543), "4179.65");
/// assert_eq!(number(2.0), "2");
/// assert_eq!(number(1.5e-7), "1.5e-7");
/// assert_eq!(number(f64::NAN), "-");
/// ```
pub fn number(v: f64) -> String {
    // Commands use NaN for "not applicable" (no lag in a run that never moves).
    if v.is_nan() {
        return "-".into();
    }
    if !v.is_finite() {
        return if v > 0.0 { "inf".into() } else { "-inf".into() };
    }
    if v == 0.0 {
        return "0".into();
    }
    let mag = v.abs().log10().floor() as i32;
    if !(-4..6).contains(&mag) {
        // Mantissa with up to six significant digits, trailing zeros dropped.
        let s = format!("{v:.5e}");
        let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
        let m = if m.contains('.') {
            m.trim_end_matches('0').trim_end_matches('.')
        } else {
            m
        };
        return format!("{m}e{e}");
    }
    let decimals = (5 - mag).max(0) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_become_words_with_units() {
        assert_eq!(axis_title("stroke_mm"), "Stroke (mm)");
        assert_eq!(axis_title("stress_MPa"), "Stress (MPa)");
        assert_eq!(axis_title("time_s"), "Time (s)");
        assert_eq!(axis_title("peak_contraction_mm"), "Peak contraction (mm)");
        assert_eq!(axis_title("rm"), "Martensite fraction Rm (-)");
        assert_eq!(axis_title("notches"), "Notches");
        assert_eq!(axis_title("heating_rate_c_per_s"), "Heating rate (°C/s)");
        assert_eq!(axis_title("strain (-)"), "strain (-)");
    }
}
