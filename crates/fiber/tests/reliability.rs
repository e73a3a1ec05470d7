//! Reliability of material validation: every documented range refuses what
//! lies outside it, orderings that make the model meaningless are refused
//! with the field and the relation, and pure-phase results do not depend on
//! the other phase's constants (issue 14, classes 3 and 4).

use smact_fiber::{FiberError, MATERIAL_RANGES, Material, StressStrain};

/// The fitted thesis material with one `key = value` line replaced (or
/// added), parsed and validated.
fn with(key: &str, value: &str) -> Result<Material, FiberError> {
    let text = Material::thesis_niti_fitted().to_toml_string();
    let mut found = false;
    let mut out: Vec<String> = text
        .lines()
        .map(|l| {
            if l.split('=').next().map(str::trim) == Some(key) {
                found = true;
                format!("{key} = {value}")
            } else {
                l.to_string()
            }
        })
        .collect();
    assert!(found, "{key} is not a top-level key of the fitted material");
    out.push(String::new());
    Material::from_toml_str(&out.join("\n"))
}

fn field_of(e: &FiberError) -> &str {
    match e {
        FiberError::InvalidParameter { field, .. } => field,
        other => panic!("expected an invalid parameter, got {other}"),
    }
}

#[test]
fn every_documented_material_range_refuses_values_beyond_it() {
    for (key, range) in MATERIAL_RANGES {
        // Far beyond each bound (1e308 is the catalogue's value) and just beyond
        // it: 1 % past the bound is outside whatever the bound's magnitude.
        let beyond_hi = range.hi + range.hi.abs() * 0.01 + 1e-9;
        let beyond_lo = range.lo - range.lo.abs() * 0.01 - 1e-9;
        for v in [1e308, -1e308, beyond_hi, beyond_lo] {
            let err = with(key, &format!("{v:e}")).unwrap_err();
            let msg = err.to_string();
            // Either this field's range or an ordering with it is named first;
            // for the range itself the message says what is allowed.
            if field_of(&err) == *key {
                assert!(msg.contains("must"), "{key} = {v}: {msg}");
            } else {
                assert!(
                    msg.contains(key.trim_end_matches("_c").trim_end_matches("_mpa")),
                    "{key} = {v} refused, but the message does not say why: {msg}"
                );
            }
        }
    }
}

#[test]
fn huge_moduli_are_refused_not_printed_as_inf() {
    let err = with("ep_mpa", "1e308").unwrap_err();
    assert_eq!(field_of(&err), "ep_mpa");
    assert!(err.to_string().contains("1000000"), "{err}");
}

#[test]
fn martensite_start_above_austenite_finish_is_refused() {
    // The thesis alloy: Ms 72, Mf 62, As 87.5, Af 97.5. Ms = 100 > Af runs
    // the hysteresis backwards.
    let err = with("ms_c", "100.0").unwrap_err();
    assert_eq!(field_of(&err), "ms_c");
    assert!(
        err.to_string().contains("must be below af_c = 97.5 degC"),
        "{err}"
    );
}

#[test]
fn martensite_finish_above_austenite_start_is_refused() {
    // Mf = 90 < Ms = 95 < Af = 97.5, but Mf above As = 87.5.
    let text = Material::thesis_niti_fitted()
        .to_toml_string()
        .replace("ms_c = 72.0", "ms_c = 95.0")
        .replace("mf_c = 62.0", "mf_c = 90.0");
    let err = Material::from_toml_str(&text).unwrap_err();
    assert_eq!(field_of(&err), "mf_c");
    assert!(
        err.to_string().contains("must be below as_c = 87.5 degC"),
        "{err}"
    );
}

#[test]
fn detwinning_modulus_above_the_elastic_moduli_is_refused() {
    // Em = 55784 MPa; Et = 60000 is stiffer than the elastic Martensite.
    let err = with("et_mpa", "56000.0").unwrap_err();
    assert_eq!(field_of(&err), "et_mpa");
    assert!(
        err.to_string().contains("must be below em_mpa = 55784 MPa"),
        "{err}"
    );
    // Above Ep too (60000): Ep is named first.
    let err = with("et_mpa", "70000.0").unwrap_err();
    assert!(
        err.to_string().contains("must be below ep_mpa = 60000 MPa"),
        "{err}"
    );
}

#[test]
fn strain_of_pure_martensite_does_not_depend_on_the_austenite_modulus() {
    // At Rm = 1 the mixture is pure Martensite: Eq. 3.14 reduces to the
    // Martensite curve alone, so Ep must drop out exactly (not to rounding of
    // Ep's magnitude). Below the yield stress Em*eps_y = 55784*0.001829 =
    // 102.03 MPa the strain is sigma/Em; on the plateau it is
    // eps_y + (sigma - Em*eps_y)/Et.
    let soft = Material {
        ep_mpa: 20000.0,
        ..Material::thesis_niti()
    };
    let stiff = Material {
        ep_mpa: 1.0e6,
        ..Material::thesis_niti()
    };
    let (a, b) = (
        StressStrain::from_material(&soft),
        StressStrain::from_material(&stiff),
    );
    let m = Material::thesis_niti();
    for sigma in [50.0, 200.0, 600.0, 1000.0] {
        assert_eq!(a.strain(sigma, 1.0), b.strain(sigma, 1.0), "sigma {sigma}");
    }
    assert_eq!(a.strain(50.0, 1.0), 50.0 / m.em_mpa);
    let plateau = m.eps_yield + (200.0 - m.em_mpa * m.eps_yield) / m.et_mpa;
    // Two roundings apart at most (the closed form regroups the sum).
    assert!((b.strain(200.0, 1.0) - plateau).abs() <= 4.0 * f64::EPSILON * plateau);
}

mod fits {
    use smact_fiber::ThermalModel;
    use smact_fiber::calibrate::{ThermalSample, fit_thermal, simulate_record};
    use smact_fiber::isobaric::IsobaricLoop;

    /// A 0.3 A pulse of 0.5 s then cooling, sampled every 10 ms, as the
    /// thesis-fitted model (C = 2120, a = 2) heats it.
    fn record() -> Vec<ThermalSample> {
        let mut rec: Vec<ThermalSample> = (0..200)
            .map(|k| ThermalSample {
                time_s: k as f64 * 0.01,
                current_a: if k < 50 { 0.3 } else { 0.0 },
                temperature_c: 25.0,
            })
            .collect();
        let temps = simulate_record(&ThermalModel::linear(2120.0, 2.0, 25.0), &rec);
        for (s, t) in rec.iter_mut().zip(temps) {
            s.temperature_c = t;
        }
        rec
    }

    fn guess() -> ThermalModel {
        ThermalModel::linear(4000.0, 0.6, 25.0)
    }

    #[test]
    fn calibration_of_a_heated_record_at_constant_temperature_is_refused() {
        // Current flows but the temperature never moves: nothing identifies
        // C or a (the catalogue got a = 6.5e-39 as a result).
        let rec: Vec<ThermalSample> = record()
            .into_iter()
            .map(|s| ThermalSample {
                temperature_c: 25.0,
                ..s
            })
            .collect();
        let err = fit_thermal(&rec, guess(), false).unwrap_err().to_string();
        assert!(err.contains("spans only 0 C"), "{err}");
    }

    #[test]
    fn calibration_sample_below_absolute_zero_is_refused() {
        let mut rec = record();
        rec[7].temperature_c = -300.0;
        let err = fit_thermal(&rec, guess(), false).unwrap_err().to_string();
        assert!(err.contains("row 8 temperature_c = -300"), "{err}");
    }

    #[test]
    fn calibration_of_a_good_record_still_recovers_the_constants() {
        // The refusals must not refuse the identifiable case: the record is
        // the model's own, so the fit returns C = 2120 and a = 2 to the
        // solver's tolerance (1e-6 relative, as in the module's example).
        let fit = fit_thermal(&record(), guess(), true).unwrap();
        assert!((fit.model.c / 2120.0 - 1.0).abs() < 1e-6);
        assert!((fit.model.a / 2.0 - 1.0).abs() < 1e-6);
    }

    #[test]
    fn calibration_that_cannot_separate_c_and_a_is_refused() {
        // Heated from the start and sampled only once the wire is at its
        // steady temperature T = 25 + C I^2 / a (2120*0.09/2 = 95.4 C, reached
        // to 1e-9 after 10 time constants): the record fixes only C/a, so the
        // Jacobian in (ln C, ln a) has two opposite columns (rank 1). A small
        // wobble keeps the span above the minimum.
        let steady = 25.0 + 2120.0 * 0.09 / 2.0;
        let rec: Vec<ThermalSample> = (0..50)
            .map(|k| ThermalSample {
                time_s: 10.0 + k as f64 * 0.01,
                current_a: 0.3,
                temperature_c: steady + if k % 2 == 0 { 0.01 } else { -0.01 },
            })
            .collect();
        let err = fit_thermal(&rec, guess(), false).unwrap_err().to_string();
        // The rank test must be what refuses it (not the range check
        // that a drifting fit would trip later).
        assert!(err.contains("rank-deficient"), "{err}");
        // And it names the pair the record cannot tell apart (equal
        // weights in the null direction, so either order).
        assert!(
            err.ends_with("the record cannot separate C and a")
                || err.ends_with("the record cannot separate a and C"),
            "{err}"
        );
    }

    #[test]
    fn isobaric_sample_below_absolute_zero_is_refused() {
        let text = include_str!("../../../examples/data/flexinol/filtered_data_100MPa.txt");
        let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
        let fields: Vec<&str> = lines[3].split_whitespace().collect();
        lines[3] = format!("-300 {} {}", fields[1], fields[2]);
        let err = IsobaricLoop::parse("loop.txt", &lines.join("\n"))
            .unwrap_err()
            .to_string();
        // Line 4 of the file is data row 3 (the header is not counted).
        assert!(err.contains("row 3, column temperature"), "{err}");
        assert!(err.contains("-273.15"), "{err}");
    }
}

#[test]
fn every_material_range_is_documented_in_reliability_md() {
    // docs/RELIABILITY.md is where users read the ranges: each key and both
    // bounds as written there (1e6 as 1e6, 0.001 as 0.001, ...).
    let doc = include_str!("../../../docs/RELIABILITY.md");
    for (key, _) in MATERIAL_RANGES {
        assert!(
            doc.contains(&format!("`{key}`")),
            "{key} is not in docs/RELIABILITY.md"
        );
    }
}
