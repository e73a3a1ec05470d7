//! Fatigue tables: interpolation by hand, inversion, round trips, clamping,
//! validation messages and the material's `[fatigue]` table.
//!
//! The shipped Flexinol table (data/flexinol-fatigue.toml) is
//! `(cycles, MPa, strain)`: (1, 600, 0.08), (100, 457, 0.06),
//! (1e5, 243, 0.04), (1e6, 172, 0.035).

use smact_fiber::fatigue::{FatiguePoint, FatigueTable, Life};
use smact_fiber::{FiberError, Material};

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

fn field_of(e: FiberError) -> String {
    match e {
        FiberError::InvalidParameter { field, .. } => field,
        FiberError::Missing { field, .. } => field,
        other => panic!("not a field error: {other}"),
    }
}

fn pt(cycles: f64, stress_mpa: f64, strain: f64) -> FatiguePoint {
    FatiguePoint {
        cycles,
        stress_mpa,
        strain,
    }
}

#[test]
fn shipped_table_has_its_four_points_and_a_source() {
    let t = FatigueTable::flexinol();
    let got: Vec<(f64, f64, f64)> = t
        .points
        .iter()
        .map(|p| (p.cycles, p.stress_mpa, p.strain))
        .collect();
    assert_eq!(
        got,
        vec![
            (1.0, 600.0, 0.08),
            (100.0, 457.0, 0.06),
            (1e5, 243.0, 0.04),
            (1e6, 172.0, 0.035)
        ]
    );
    assert!(t.source.as_deref().unwrap().contains("Dynalloy"));
}

#[test]
fn judged_stresses_lie_on_the_log_line_from_600_to_172_mpa() {
    // The header says the 100 and 1e5 cycle stresses are on the straight line
    // in log10(N) from 600 MPa (N = 1) to 172 MPa (N = 1e6), rounded to 1 MPa:
    // 600 - 428*2/6 = 457.33, 600 - 428*5/6 = 243.33.
    let t = FatigueTable::flexinol();
    for p in &t.points {
        let line = 600.0 + (172.0 - 600.0) * p.cycles.log10() / 6.0;
        assert!((p.stress_mpa - line).abs() < 0.5, "{p:?} vs {line}");
    }
}

#[test]
fn limits_at_the_points_are_the_points() {
    let t = FatigueTable::flexinol();
    for p in &t.points {
        let l = t.limits(p.cycles).unwrap();
        assert_eq!((l.stress_mpa, l.strain), (p.stress_mpa, p.strain));
    }
}

#[test]
fn limits_between_points_by_hand() {
    let t = FatigueTable::flexinol();
    // N = 10: log10 N = 1, halfway between 1 (u = 0) and 100 (u = 2):
    // stress 600 + 0.5*(457 - 600) = 528.5, strain 0.08 + 0.5*(0.06 - 0.08) = 0.07.
    let l = t.limits(10.0).unwrap();
    assert!(close(l.stress_mpa, 528.5, 1e-12));
    assert!(close(l.strain, 0.07, 1e-12));
    // N = 1000: u = 3, a third of the way from 100 (u = 2) to 1e5 (u = 5):
    // stress 457 + (243 - 457)/3 = 385.667, strain 0.06 - 0.02/3 = 0.053333.
    let l = t.limits(1000.0).unwrap();
    assert!(close(l.stress_mpa, 457.0 - 214.0 / 3.0, 1e-12));
    assert!(close(l.strain, 0.06 - 0.02 / 3.0, 1e-12));
    // N = 10^5.5: halfway from 1e5 to 1e6: 207.5 MPa, 0.0375.
    let l = t.limits(10f64.powf(5.5)).unwrap();
    assert!(close(l.stress_mpa, 207.5, 1e-12));
    assert!(close(l.strain, 0.0375, 1e-12));
}

#[test]
fn limits_never_grow_with_cycles() {
    let t = FatigueTable::flexinol();
    let mut prev = t.limits(1.0).unwrap();
    for k in 1..=600 {
        let n = 10f64.powf(k as f64 / 100.0);
        let l = t.limits(n).unwrap();
        assert!(
            l.stress_mpa <= prev.stress_mpa && l.strain <= prev.strain,
            "at {n}"
        );
        prev = l;
    }
}

#[test]
fn limits_clamp_below_the_first_point_and_refuse_beyond_the_last() {
    // A table starting at 100 cycles: 10 cycles get the 100-cycle limits.
    let t = FatigueTable::new(vec![pt(100.0, 400.0, 0.05), pt(1e4, 200.0, 0.04)], None).unwrap();
    let l = t.limits(10.0).unwrap();
    assert_eq!((l.stress_mpa, l.strain), (400.0, 0.05));
    // Beyond the last point: refused, naming `cycles` and the last point.
    let e = t.limits(2e4).unwrap_err();
    assert!(e.to_string().contains("beyond the fatigue table"), "{e}");
    assert!(e.to_string().contains("1e4 cycles"), "{e}");
    assert_eq!(field_of(e), "cycles");
    let flex = FatigueTable::flexinol();
    assert!(flex.limits(1e6 * (1.0 + 1e-9)).is_err());
    for bad in [0.0, 0.5, -1.0, f64::NAN, f64::INFINITY] {
        assert_eq!(field_of(flex.limits(bad).unwrap_err()), "cycles");
    }
}

#[test]
fn life_by_hand() {
    let t = FatigueTable::flexinol();
    // Stress 207.5 MPa: halfway (in stress) from 243 (1e5) to 172 (1e6), so
    // log10 N = 5.5, N = 316,228.
    assert!(close(
        t.life_stress(207.5).cycles().unwrap(),
        10f64.powf(5.5),
        1e-12
    ));
    // Strain 0.05: halfway from 0.06 (100) to 0.04 (1e5): log10 N = 3.5, N = 3,162.
    assert!(close(
        t.life_strain(0.05).cycles().unwrap(),
        10f64.powf(3.5),
        1e-12
    ));
    // Both together: the strain governs.
    assert!(close(
        t.life(207.5, 0.05).cycles().unwrap(),
        10f64.powf(3.5),
        1e-12
    ));
    // Exactly the one-cycle limits: 1 cycle.
    assert_eq!(t.life(600.0, 0.08), Life::Cycles(1.0));
}

#[test]
fn life_outside_the_table() {
    let t = FatigueTable::flexinol();
    let beyond = Life::Beyond { last_cycles: 1e6 };
    let below = Life::Below { first_cycles: 1.0 };
    assert_eq!(t.life(172.0, 0.035), beyond); // the million-cycle limits themselves
    assert_eq!(t.life(150.0, 0.03), beyond);
    assert_eq!(t.life(0.0, 0.0), beyond); // a slack fiber
    assert_eq!(t.life(601.0, 0.01), below); // stress above the one-cycle limit
    assert_eq!(t.life(100.0, 0.081), below); // strain above it
    assert_eq!(t.life(f64::NAN, 0.01), below);
    assert_eq!(t.life(100.0, f64::NAN), below);
    // One quantity beyond, the other inside: the inside one governs.
    assert!(close(
        t.life(100.0, 0.05).cycles().unwrap(),
        10f64.powf(3.5),
        1e-12
    ));
}

#[test]
fn round_trip_limits_then_life() {
    // Every limit line of the shipped table falls strictly, so the life of a
    // point on the limits of N cycles is N itself, by either quantity.
    let t = FatigueTable::flexinol();
    for k in 1..600 {
        let n = 10f64.powf(k as f64 / 100.0);
        let l = t.limits(n).unwrap();
        for life in [
            t.life_stress(l.stress_mpa),
            t.life_strain(l.strain),
            t.life(l.stress_mpa, l.strain),
        ] {
            let got = life.cycles().unwrap_or_else(|| panic!("{life:?} at {n}"));
            assert!(close(got, n, 1e-9), "{got} vs {n}");
        }
    }
}

#[test]
fn round_trip_life_then_limits() {
    // limits(life(x)) admits the working point, with equality in the
    // quantity that governs.
    let t = FatigueTable::flexinol();
    for k in 0..=100 {
        let s = 172.5 + (600.0 - 172.5) * k as f64 / 100.0;
        let e = 0.0355 + (0.08 - 0.0355) * (100 - k) as f64 / 100.0;
        let life = t.life(s, e);
        let n = life.cycles().unwrap();
        let l = t.limits(n).unwrap();
        assert!(l.stress_mpa >= s * (1.0 - 1e-12) && l.strain >= e * (1.0 - 1e-12));
        let by_stress = t.life_stress(s).cycles().unwrap();
        let by_strain = t.life_strain(e).cycles().unwrap();
        if by_stress <= by_strain {
            assert!(close(l.stress_mpa, s, 1e-9));
        } else {
            assert!(close(l.strain, e, 1e-9));
        }
    }
}

#[test]
fn life_falls_as_the_working_point_worsens() {
    let t = FatigueTable::flexinol();
    let mut prev = f64::INFINITY;
    for k in 0..=200 {
        let s = 173.0 + 427.0 * k as f64 / 200.0;
        let n = t.life_stress(s).cycles().unwrap();
        assert!(n <= prev);
        prev = n;
    }
}

#[test]
fn flat_segments_give_the_far_end() {
    // Stress flat from 10 to 100 cycles: 300 MPa lasts to the end of the flat
    // part (100 cycles); 250 MPa is halfway down the next segment, so
    // log10 N = 2.5, N = 316.2.
    let t = FatigueTable::new(
        vec![
            pt(10.0, 300.0, 0.05),
            pt(100.0, 300.0, 0.04),
            pt(1000.0, 200.0, 0.03),
        ],
        Some("test".into()),
    )
    .unwrap();
    assert_eq!(t.life_stress(300.0), Life::Cycles(100.0));
    assert!(close(
        t.life_stress(250.0).cycles().unwrap(),
        10f64.powf(2.5),
        1e-12
    ));
    let l = t.limits(31.6).unwrap();
    assert_eq!(l.stress_mpa, 300.0);
}

#[test]
fn one_point_table() {
    let t = FatigueTable::new(vec![pt(1e6, 172.0, 0.04)], None).unwrap();
    assert_eq!(t.life(100.0, 0.03), Life::Beyond { last_cycles: 1e6 });
    assert_eq!(t.life(200.0, 0.03), Life::Below { first_cycles: 1e6 });
    assert_eq!(t.limits(10.0).unwrap().stress_mpa, 172.0);
    assert!(t.limits(2e6).is_err());
}

#[test]
fn life_helpers_and_text() {
    let beyond = Life::Beyond { last_cycles: 1e6 };
    let below = Life::Below { first_cycles: 1.0 };
    let some = Life::Cycles(3162.3);
    assert_eq!(some.min(beyond), some);
    assert_eq!(beyond.min(some), some);
    assert_eq!(some.min(below), below);
    assert_eq!(Life::Cycles(10.0).min(Life::Cycles(5.0)), Life::Cycles(5.0));
    assert!(some.meets(3000.0) && !some.meets(4000.0));
    assert!(beyond.meets(1e6) && !beyond.meets(1.1e6));
    assert!(!below.meets(1.0));
    assert_eq!(
        beyond.to_string(),
        "more than 1e6 cycles (within the table's last limits)"
    );
    assert_eq!(some.to_string(), "about 3.2e3 cycles");
    assert_eq!(
        below.to_string(),
        "fewer than 1 cycles (outside the table's first limits)"
    );
}

#[test]
fn validation_names_the_key_path() {
    let ok = || {
        vec![
            pt(1.0, 600.0, 0.08),
            pt(100.0, 457.0, 0.06),
            pt(1e5, 243.0, 0.04),
        ]
    };
    // The valid points with one field changed.
    let edit = |change: fn(&mut Vec<FatiguePoint>)| {
        let mut p = ok();
        change(&mut p);
        p
    };
    let cases: Vec<(Vec<FatiguePoint>, &str, &str)> = vec![
        (
            edit(|p| p[2].stress_mpa = 500.0),
            "fatigue.points[2].stress_mpa",
            "more cycles cannot allow more stress",
        ),
        (
            edit(|p| p[1].strain = 0.09),
            "fatigue.points[1].strain",
            "more cycles cannot allow more strain",
        ),
        (
            edit(|p| p[1].cycles = 1.0),
            "fatigue.points[1].cycles",
            "increasing cycles",
        ),
        (
            edit(|p| p[0].cycles = 0.5),
            "fatigue.points[0].cycles",
            "at least 1",
        ),
        (
            edit(|p| p[1].stress_mpa = f64::NAN),
            "fatigue.points[1].stress_mpa",
            "positive stress",
        ),
        (
            edit(|p| p[0].strain = 0.3),
            "fatigue.points[0].strain",
            "between 0 and 0.2",
        ),
        (Vec::new(), "fatigue.points", "at least one point"),
    ];
    for (points, key, words) in cases {
        let e = FatigueTable::new(points, None).unwrap_err();
        let text = e.to_string();
        assert!(text.starts_with(key), "{text}");
        assert!(text.contains(words), "{text}");
        assert_eq!(field_of(e), key);
    }
    // The message carries the offending value.
    let mut p = ok();
    p[2].stress_mpa = 500.0;
    let text = FatigueTable::new(p, None).unwrap_err().to_string();
    assert!(
        text.starts_with("fatigue.points[2].stress_mpa = 500 is invalid"),
        "{text}"
    );
    // An ordering rule names the neighbour by its key path too, its value
    // in exponent form when huge (the actuator proptest's case: 1e218
    // cycles before 1e6 was written out as 219 digits).
    let mut p = ok();
    p[1].cycles = 1e218;
    p[2].cycles = 1e6;
    assert_eq!(
        FatigueTable::new(p, None).unwrap_err().to_string(),
        "fatigue.points[2].cycles = 1000000 is invalid: must be above \
         fatigue.points[1].cycles = 1e218: points go in increasing cycles"
    );
    let mut p = ok();
    p[2].stress_mpa = 500.0;
    assert!(
        FatigueTable::new(p, None)
            .unwrap_err()
            .to_string()
            .contains("must be at most fatigue.points[1].stress_mpa = 457 MPa (at 100 cycles)"),
    );
}

#[test]
fn table_toml_round_trip_and_integer_cycles() {
    let t = FatigueTable::flexinol();
    assert_eq!(FatigueTable::from_toml_str(&t.to_toml_string()).unwrap(), t);
    // Cycles may be written as TOML integers.
    let t =
        FatigueTable::from_toml_str("[[points]]\ncycles = 100\nstress_mpa = 300\nstrain = 0.05\n")
            .unwrap();
    assert_eq!(t.points[0].cycles, 100.0);
    // Unknown keys are refused.
    assert!(
        FatigueTable::from_toml_str(
            "[[points]]\ncycles = 100\nstress_mpa = 300\nstrain = 0.05\nstroke = 1\n"
        )
        .is_err()
    );
}

#[test]
fn fatigue_table_parse_errors_name_the_key_path() {
    // Regression: the table's own parser said only "invalid type" without
    // saying where; now the key path and the line, as a material file's.
    let e = FatigueTable::from_toml_str(
        "[[points]]\ncycles = 100\nstress_mpa = 300\nstrain = 0.05\n\
         [[points]]\ncycles = 1000\nstress_mpa = \"high\"\nstrain = 0.04\n",
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("points[1].stress_mpa"), "{e}");
    assert!(e.contains("line 7"), "{e}");
}

#[test]
fn presets_carry_the_dynalloy_table_or_none() {
    let table = FatigueTable::flexinol();
    for name in [
        "flexinol-lt",
        "flexinol-ht",
        "flexinol-lt-25um",
        "flexinol-ht-510um",
        "flexinol-fitted",
    ] {
        let m = Material::preset(name).unwrap();
        assert_eq!(m.fatigue.as_ref(), Some(&table), "{name}");
    }
    for name in ["thesis-niti", "thesis-niti-fitted"] {
        let m = Material::preset(name).unwrap();
        assert!(m.fatigue.is_none(), "{name}");
        assert!(m.life(100.0, 0.03).is_none());
        assert!(m.fatigue_limits(1e6).unwrap().is_none());
    }
    // Drawn to another diameter, the alloy keeps its table.
    let m = Material::preset("flexinol-lt").unwrap().with_diameter(0.3);
    assert_eq!(m.fatigue.as_ref(), Some(&table));
}

#[test]
fn material_life_and_limits() {
    let m = Material::preset("flexinol-lt").unwrap();
    let l = m.fatigue_limits(1e5).unwrap().unwrap();
    assert_eq!((l.stress_mpa, l.strain), (243.0, 0.04));
    assert!(m.fatigue_limits(1e7).is_err());
    assert_eq!(m.life(150.0, 0.03), Some(Life::Beyond { last_cycles: 1e6 }));
}

#[test]
fn material_toml_round_trip_with_and_without_fatigue() {
    let m = Material::preset("flexinol-lt").unwrap();
    let text = m.to_toml_string();
    assert!(
        text.contains("[fatigue]") && text.contains("[[fatigue.points]]"),
        "{text}"
    );
    assert_eq!(Material::from_toml_str(&text).unwrap(), m);
    let thesis = Material::thesis_niti();
    let text = thesis.to_toml_string();
    assert!(!text.contains("fatigue"));
    assert_eq!(Material::from_toml_str(&text).unwrap(), thesis);
}

#[test]
fn material_file_with_a_bad_fatigue_table_names_the_key() {
    let mut text = Material::thesis_niti().to_toml_string();
    text.push_str(
        "\n[fatigue]\nsource = \"test\"\n\
         [[fatigue.points]]\ncycles = 1\nstress_mpa = 600\nstrain = 0.08\n\
         [[fatigue.points]]\ncycles = 1000\nstress_mpa = 300\nstrain = 0.05\n\
         [[fatigue.points]]\ncycles = 1e6\nstress_mpa = 350\nstrain = 0.03\n",
    );
    let e = Material::from_toml_str(&text).unwrap_err();
    assert_eq!(field_of(e), "fatigue.points[2].stress_mpa");
    // The same file with the stress corrected loads, and keeps its table.
    let fixed = text.replace("stress_mpa = 350", "stress_mpa = 150");
    let m = Material::from_toml_str(&fixed).unwrap();
    assert_eq!(m.fatigue.unwrap().points.len(), 3);
}
