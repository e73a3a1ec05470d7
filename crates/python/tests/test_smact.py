"""Tests of the Python package against analytic results, physical invariants
and the CLI's own JSON for the same inputs (SMACT_BIN names the binary; the
Rust test crates/cli/tests/cli/python.rs builds the wheel and runs this).

Tolerances: "exact" (==) where the binding and the CLI run the same Rust
function on the same numbers; 1e-12 relative where a value went through
JSON text (serde_json prints the shortest round-trip form, so it is exact
too, but a 1e-12 margin costs nothing); otherwise stated at the test.
"""

import json
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import smact

ROOT = Path(__file__).resolve().parents[3]
EXAMPLES = ROOT / "examples"
SMACT = os.environ.get("SMACT_BIN", "smact")


def cli(*args):
    """`smact ARGS --format json`, parsed."""
    out = subprocess.run([SMACT, *map(str, args), "--format", "json"], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout)


# ------------------------------------------------------------------ materials


def test_materials_lists_the_presets_and_each_loads():
    names = smact.materials()
    assert "thesis-niti" in names and "flexinol-lt" in names
    for n in names:
        m = smact.Material.preset(n)
        assert m.name and m.diameter_mm > 0


def test_material_round_trips_through_toml(tmp_path):
    m = smact.Material.preset("flexinol-lt")
    p = tmp_path / "m.toml"
    p.write_text(m.to_toml())
    back = smact.Material.from_toml(p)
    assert back.to_dict() == m.to_dict()


def test_unknown_material_raises_value_error_naming_it():
    with pytest.raises(ValueError, match="unobtainium"):
        smact.Material.preset("unobtainium")


def test_with_diameter_keeps_the_material_and_scales_the_wire():
    m = smact.Material.preset("flexinol-lt").with_diameter(0.25)
    assert m.diameter_mm == 0.25
    with pytest.raises(ValueError, match="diameter_mm"):
        smact.Material.preset("flexinol-lt").with_diameter(-1.0)


# ---------------------------------------------------------------------- fiber


def test_heat_is_the_exact_first_order_solution():
    # thesis-niti's thermal law is Eq. 3.2, dT/dt = C*I^2 - a*(T - Ta):
    # T(t) = Ta + (T0 - Ta) e^{-a t} + C I^2 / a (1 - e^{-a t}).
    # C and a come from the CLI's report of the same material.
    s = cli("fiber", "heat", "--current-a", "1.1")["summary"]
    c, a = s["thermal_c_c_per_a2s"], s["thermal_a_per_s"]
    ta = smact.Material.preset("thesis-niti").to_dict()["ambient_c"]
    # 200 ms reach 973 C, beyond the model's 400 C: warned (the warning's
    # own test is test_regression_results_beyond_the_model_are_warned_...).
    with pytest.warns(UserWarning, match="^temperature-beyond-model: "):
        out = smact.Fiber("thesis-niti").heat(current_a=1.1, dt_s=1e-3, steps=200)
    t = out["time_s"]
    expect = ta + c * 1.1**2 / a * (1 - np.exp(-a * t))
    # Stepping the exact solution 200 times compounds rounding only: 1e-9 C.
    np.testing.assert_allclose(out["temperature_c"], expect, rtol=0, atol=1e-9)
    assert out["temperature_c"].dtype == np.float64 and len(t) == 201


def test_heat_agrees_with_the_cli_during_a_pulse():
    # The CLI's 50 ms pulse: for t <= 50 ms it is a constant current from ambient.
    rows = cli("fiber", "heat", "--current-a", "0.9", "--pulse-ms", "50", "--duration-s", "0.05")
    cli_t = np.array([r["temperature_c"] for r in rows["tables"]["temperature"]])
    ours = smact.Fiber("thesis-niti").heat(0.9, 1e-3, 50)["temperature_c"]
    np.testing.assert_allclose(ours, cli_t, rtol=1e-12)


def test_phase_stays_in_zero_one_and_reaches_the_pure_phases():
    f = smact.Fiber("thesis-niti")
    m = f.material.to_dict()
    path = np.concatenate([np.linspace(20, 150, 131), np.linspace(150, 20, 131)])
    rm = f.phase(path)
    assert np.all((rm >= 0) & (rm <= 1))
    # Far below Mf: Martensite; far above Af: Austenite (Ikuta's tanh law
    # leaves < 1e-6 at 20 C beyond the ends of its range).
    assert rm[0] == pytest.approx(1.0, abs=1e-6)
    assert rm[130] == pytest.approx(0.0, abs=1e-6)
    assert rm[-1] == pytest.approx(1.0, abs=1e-6)
    # Hysteresis: on heating the fraction at (As + Af)/2 is higher than on
    # cooling at the same temperature (cooling transforms at Ms..Mf, lower).
    mid = 0.5 * (m["as_c"] + m["af_c"])
    up = f.phase([20.0, mid])[-1]
    down = f.phase([150.0, mid])[-1]
    assert up > down


def test_phase_agrees_with_the_cli_at_the_turning_points():
    path = [20.0, 95.0, 60.0, 150.0]
    step = 0.25
    rows = cli("fiber", "phase", "--path-c", ",".join(map(str, path)), "--step-c", step)["tables"]["phase"]
    ours = smact.Fiber("thesis-niti").phase(path)
    # The CLI walks each segment in ceil(|dT|/step) increments; the binding
    # jumps from turning point to turning point. The phase law promises one
    # large step gives what many small ones give (PhaseModel::advance), so
    # the rows at the segment ends agree to rounding (1e-12).
    ends = [0]
    for a, b in zip(path, path[1:]):
        ends.append(ends[-1] + math.ceil(abs(b - a) / step))
    assert len(rows) == ends[-1] + 1
    for k, r in zip(ends, ours):
        assert rows[k]["temperature_c"] == path[ends.index(k)]
        assert r == pytest.approx(rows[k]["rm"], rel=1e-12, abs=1e-15)


def test_stress_strain_is_hookean_below_yield():
    f = smact.Fiber("thesis-niti")
    m = f.material.to_dict()
    eps = np.array([1e-4, 2e-4, 5e-4])
    # Below the thesis's yield strain both phases are linear: sigma = E * eps.
    np.testing.assert_allclose(f.stress_strain(eps, rm=0.0), m["ep_mpa"] * eps, rtol=1e-12)
    np.testing.assert_allclose(f.stress_strain(eps, rm=1.0), m["em_mpa"] * eps, rtol=1e-12)
    # And the strain law inverts it (same law, solved the other way).
    # 0.02 is 793 MPa at rm 0.5, beyond Flexinol's one-cycle 600 MPa: warned.
    with pytest.warns(UserWarning, match="^stress-beyond-limit: "):
        s = f.stress_strain(np.array([0.004, 0.02]), rm=0.5)
    np.testing.assert_allclose(f.strain(s, rm=0.5), [0.004, 0.02], rtol=1e-9)


def test_fiber_rejects_bad_numbers_with_the_field_name():
    f = smact.Fiber()
    with pytest.raises(ValueError, match="current_a"):
        f.heat(-1.0, 1e-3, 10)
    with pytest.raises(ValueError, match="rm"):
        f.stress_strain([0.01], rm=1.5)
    with pytest.raises(ValueError, match="temperature_c"):
        f.phase([20.0, float("nan")])


def test_rm_and_stress_ranges_are_the_clis():
    # Every Rm argument is held to the library's FRACTION_RANGE (0 to 1, the
    # CLI's --rm) and every stress_mpa to the one dead-load limit, 0 to
    # 3000 MPa (the CLI's --stress-mpa): both ends accepted, just beyond refused.
    f = smact.Fiber()
    a = smact.Actuator.preset("thesis-prototype")
    rm_calls = [
        lambda rm: f.stress_strain([0.01], rm=rm),
        lambda rm: f.strain([100.0], rm=rm),
        lambda rm: a.resistance_ohm(rm),
        lambda rm: f.phase([20.0, 30.0], start_rm=rm),
    ]
    for call in rm_calls:
        call(0.0)
        call(1.0)
        for rm in (1.5, -0.01, float("nan")):
            with pytest.raises(ValueError, match=r"rm = \S+ is invalid: must be between 0 and 1 \(0 = Austenite"):
                call(rm)
    f.strain([0.0, 3000.0], rm=0.0)
    f.phase([20.0, 30.0], stress_mpa=3000.0)
    for s in (3000.5, -1.0, float("nan")):
        with pytest.raises(ValueError, match=r"^stress_mpa = \S+ is invalid: must be between 0 and 3000 MPa \("):
            f.strain([s], rm=0.0)
        with pytest.raises(ValueError, match=r"^stress_mpa = \S+ is invalid: must be between 0 and 3000 MPa \("):
            f.phase([20.0, 30.0], stress_mpa=s)


# ------------------------------------------------------------------- actuator


def test_force_matches_the_cli_force_stroke_curve():
    rows = cli("actuator", "force-stroke", "--preset", "thesis-prototype", "--rm", "0", "--max-stroke-mm", "10")["tables"]
    table = next(iter(rows.values()))
    x = np.array([r["stroke_mm"] for r in table])
    cli_f = np.array([r["force_n"] for r in table])
    assert len(x) > 10
    ours = smact.Actuator.preset("thesis-prototype").force(x, rm=0.0)
    np.testing.assert_allclose(ours, cli_f, rtol=1e-12, atol=1e-12)


def test_force_at_the_readme_point_and_shapes():
    a = smact.Actuator.preset("thesis-prototype")
    # The README example, 2.5 mm in Austenite, by hand from the prototype's
    # spec (examples/actuators/thesis-prototype.toml, thesis Table 4.1):
    # chord L = D sin(beta/2) = 16 sin 60 deg mm; disk spacing d = (La + x)/(Ns - 1)
    # (d0 = 14/7 = 2 mm at x = 0); segment l = sqrt(d^2 + L^2); strain
    # eps = l/l0 - 1 = 0.00396; Austenite is linear elastic in the thesis law,
    # sigma = Ep eps with Ep = 60 GPa; force F = 2 Nn (d/l) sigma s (Eq. 4.8),
    # s = pi 0.1^2/4 mm^2: 3.757 N (the thesis reads about 4 N off Fig. 4.4).
    D, beta, La, Nn, Ns, Ep = 16.0, math.radians(120.0), 14.0, 6, 8, 60000.0
    chord = D * math.sin(beta / 2)
    l0 = math.hypot(La / (Ns - 1), chord)
    d = (La + 2.5) / (Ns - 1)
    l = math.hypot(d, chord)
    hand = 2 * Nn * (d / l) * Ep * (l / l0 - 1) * math.pi * 0.1**2 / 4
    assert hand == pytest.approx(3.757, abs=5e-4)
    # Same formulas in another order: agreement to rounding (1e-12).
    assert float(a.force(2.5)) == pytest.approx(hand, rel=1e-12)
    grid = np.linspace(0, 5, 12).reshape(3, 4)
    assert a.force(grid).shape == (3, 4)
    # Martensite is the softer phase: less force at every stroke.
    assert np.all(a.force(grid[grid > 0], rm=1.0) < a.force(grid[grid > 0], rm=0.0))


def test_force_refuses_a_drive_out_of_range_naming_the_field():
    # The ranges of the CLI's --rm and --temperature-c: 0 <= rm <= 1 and
    # -273.15 <= temperature_c <= 2000 degC (smact_actuator::Drive::fraction,
    # Drive::temperature); NaN is in no range.
    a = smact.Actuator.preset("thesis-prototype")
    for rm in (1.5, -0.01, float("nan")):
        with pytest.raises(ValueError, match=r"^rm = \S+ is invalid: must be between 0 and 1\b"):
            a.force(1.0, rm=rm)
    for t in (2000.5, -274.0, float("nan"), float("inf")):
        with pytest.raises(ValueError, match=r"^temperature_c = \S+ is invalid: must be between -273.15 and 2000 degC"):
            a.force(1.0, temperature_c=t)
    for branch in ("heating", "cooling"):
        with pytest.raises(ValueError, match=r"^temperature_c = 2500 is invalid"):
            a.force(1.0, temperature_c=2500.0, branch=branch)
    # The ends of the ranges are allowed (inclusive bounds).
    assert np.isfinite(a.force(1.0, rm=1.0)) and np.isfinite(a.force(1.0, rm=0.0))
    with pytest.warns(UserWarning, match="^temperature-beyond-model: T=2000 C"):
        assert np.isfinite(a.force(1.0, temperature_c=2000.0))


def test_solve_returns_every_root_and_each_gives_the_force():
    a = smact.Actuator.preset("thesis-prototype")
    roots = a.solve("length", force_n=40.0, stroke_mm=2.5)
    # Force against length rises to a peak and falls (thesis Fig. 4.4): two roots.
    assert len(roots) == 2 and roots[0]["value"] < roots[1]["value"]
    for r in roots:
        assert r["force_n"] == pytest.approx(40.0, rel=1e-9)
        # Independently, by hand (the formulas of the README-point test with
        # the solved La, Austenite): the solved length pulls 40 N at 2.5 mm.
        # 1e-9: the solver's force tolerance.
        La = r["value"]
        chord = 16.0 * math.sin(math.radians(120.0) / 2)
        l0 = math.hypot(La / 7, chord)
        d = (La + 2.5) / 7
        l = math.hypot(d, chord)
        hand = 2 * 6 * (d / l) * 60000.0 * (l / l0 - 1) * math.pi * 0.1**2 / 4
        assert hand == pytest.approx(40.0, rel=1e-9)


def test_info_is_the_cli_study():
    a = smact.Actuator.preset("thesis-prototype")
    assert a.info()["summary"] == cli("actuator", "info", "--preset", "thesis-prototype")["summary"]


# ------------------------------------------------------------------ simulator


def test_run_matches_the_cli_summary():
    path = EXAMPLES / "constant-force-step.toml"
    ours = smact.Simulator.from_toml(path).run()
    theirs = cli("simulate", path)["summary"]
    for key in ("peak_contraction_mm", "lag_s", "rise_time_s", "energy_j", "peak_temperature_c"):
        assert ours["summary"][key] == pytest.approx(theirs[key], rel=1e-12), key
    assert np.all((ours["rm"] >= 0) & (ours["rm"] <= 1))
    assert np.all(np.isfinite(ours["contraction_mm"]))


def test_run_warns_as_the_cli_does():
    # A 60 A step on the prototype (5 A a fiber, fitted C = 2120, a = 2)
    # peaks at 25 + 2120*25/2*(1 - e^-1.9) = 22561 C (Eq. 3.2): beyond the
    # model's 400 C. The CLI's warnings of the same run, word for word.
    path = EXAMPLES / "constant-force-step.toml"
    hot = smact.Simulator.from_toml(path, {"input.amplitude_a": 60.0}).run()
    theirs = cli("simulate", path, "--summary-only", "--set", "input.amplitude_a=60")
    assert [w["code"] for w in hot["warnings"]] == ["temperature-beyond-model"]
    assert hot["warnings"] == theirs["warnings"]
    assert hot["summary"]["peak_temperature_c"] == pytest.approx(22561.0, abs=1.0)
    # The example itself (6 A: 250 C) gives none.
    assert smact.Simulator.from_toml(path).run()["warnings"] == []


@pytest.mark.parametrize("example", ["constant-force-step.toml", "prototype-pair-mass.toml"])
def test_every_run_column_is_the_cli_series_column_of_its_name(example):
    # The CLI writes its series from its own list of columns, so a column
    # whose key sat beside another quantity's values would differ here.
    # A pair's CLI `energy_j` is both actuators' sum; the others are one
    # quantity each. The CLI prints what is within 1e-9 of its column's
    # largest magnitude as 0 (its noise rule), hence the absolute part.
    path = EXAMPLES / example
    ours = smact.Simulator.from_toml(path).run()
    rows = cli("simulate", path, "--series")["tables"]["time_series"]

    def same(k, mine, theirs):
        noise = 1e-9 * np.max(np.abs(mine))
        np.testing.assert_allclose(theirs, mine, rtol=1e-12, atol=noise, err_msg=k)

    shared = [k for k in rows[0] if k in ours and k != "energy_j"]
    assert len(shared) >= 9, shared
    for k in shared:
        same(k, ours[k], [r[k] for r in rows])
    energy = ours["energy_j"] + ours.get("bias_energy_j", 0.0)
    same("energy_j", energy, [r["energy_j"] for r in rows])


def test_step_with_the_schedules_own_current_is_bit_identical_to_run():
    sim = smact.Simulator.from_toml(EXAMPLES / "constant-force-step.toml", {"output.every": 1})
    whole = sim.run()
    n = sim.steps
    got = np.empty(n)
    temp = np.empty(n)
    for k in range(n):
        i = sim.scheduled_current_a(sim.time_s)
        out = sim.step(i)
        got[k] = out["contraction_mm"]
        temp[k] = out["temperature_c"]
    assert np.array_equal(got, whole["contraction_mm"][1:])
    assert np.array_equal(temp, whole["temperature_c"][1:])


def test_state_restores_and_reset_rewinds():
    sim = smact.Simulator.from_toml(EXAMPLES / "constant-force-step.toml")
    for _ in range(600):
        sim.step(6.0)
    saved = sim.state()
    first = [sim.step(4.0)["contraction_mm"] for _ in range(100)]
    sim.set_state(saved)
    again = [sim.step(4.0)["contraction_mm"] for _ in range(100)]
    assert first == again
    sim.reset()
    assert sim.time_s == 0.0


def test_a_python_controller_holds_a_set_point():
    # Bang-bang on the measured contraction: the actuator settles near 1 mm.
    # 0.2 mm is a loose bound (a tenth of the 1.86 mm full stroke of this
    # scenario): with 0.1 ms steps the loop switches long before the
    # contraction can move that far, so only a loop that does not hold fails.
    sim = smact.Simulator.from_toml(EXAMPLES / "constant-force-step.toml")
    i = 0.0
    for _ in range(8000):
        out = sim.step(i)
        i = 8.0 if out["contraction_mm"] < 1.0 else 0.0
    assert out["contraction_mm"] == pytest.approx(1.0, abs=0.2)


def test_step_refuses_a_negative_current_and_leaves_the_state():
    sim = smact.Simulator.from_toml(EXAMPLES / "constant-force-step.toml")
    with pytest.raises(ValueError, match="supply_current_a"):
        sim.step(-1.0)
    assert sim.time_s == 0.0


def test_regression_bad_input_audit_of_the_python_front():
    # The audit of 2026-12-25 (docs/RELIABILITY.md): each of these was
    # accepted, hung, aborted the process or changed the state.
    ex = EXAMPLES / "constant-force-step.toml"
    sim = smact.Simulator.from_toml(ex)
    before = sim.sample()
    # A force the load cannot hold fails the step and leaves the state
    # (the supply current, temperature and energy had moved).
    with pytest.raises(ValueError, match="cannot hold this load"):
        sim.step(5.0, external_force_n=1e5)
    assert sim.sample() == before
    # 1e200 N was accepted and the actuator reported slack (force 0).
    with pytest.raises(ValueError, match="external_force_n = 1e200"):
        sim.step(1.0, external_force_n=1e200)
    # A communication step of 1e308 s stepped for ever; 1e10 steps of
    # 1e-4 s (1e6 s) is the most a run takes.
    with pytest.raises(ValueError, match="h_s = 1e308"):
        sim.advance(1e308, 1.0)
    assert sim.sample() == before
    # A state of another simulator (a pair's) was taken and stepped on.
    pair = smact.Simulator.from_toml(EXAMPLES / "prototype-pair-mass.toml")
    with pytest.raises(ValueError, match="another Simulator"):
        sim.set_state(pair.state())
    # run() kept every row of 1e10 steps and aborted the process: 1e10 / 1
    # + 2 rows are refused before any work, by the field to change.
    long = smact.Simulator.from_toml(
        ex, {"time.step_s": 1e-6, "time.duration_s": 1e4, "output.every": 1}
    )
    with pytest.raises(ValueError, match="output.every = 1 is invalid"):
        long.run()
    # Fiber.heat's sample times were inf for a step of 1e308 s.
    with pytest.raises(ValueError, match="dt_s = 1e308 is invalid"):
        smact.Fiber().heat(1.1, 1e308, 3)
    # Overrides: NaN was "expected value at line 1 column 1", numpy scalars
    # other than float64 were "not a number".
    with pytest.raises(ValueError, match="load.force_n = NaN is invalid: must be a finite number"):
        smact.Simulator.from_toml(ex, {"load.force_n": float("nan")})
    # (2026-12-25, evening) and the refusal printed all 401 digits of 10**400.
    with pytest.raises(ValueError, match=r"^output.every = 1e400 is invalid: an integer must be within"):
        smact.Simulator.from_toml(ex, {"output.every": 10**400})
    a = smact.Simulator.from_toml(ex, {"load.force_n": np.float32(2.5), "output.every": np.int64(20)})
    b = smact.Simulator.from_toml(ex, {"load.force_n": 2.5, "output.every": 20})
    assert np.array_equal(a.run()["contraction_mm"], b.run()["contraction_mm"])


def test_regression_nan_in_a_scenario_dict_sweep_or_per_lane_is_named_by_its_key_path():
    # The audit of 2026-12-25, evening: a scenario dict went through JSON text
    # whole, so a NaN anywhere in it was "scenario: expected value at line 1
    # column 92". Every value from Python now goes through the one rule of the
    # overrides (toml_value), which names the value by its full key path.
    import copy
    import tomllib

    ex = EXAMPLES / "constant-force-step.toml"
    d = tomllib.loads(ex.read_text())
    bad = copy.deepcopy(d)
    bad["load"]["force_n"] = float("nan")
    msg = r"^load.force_n = NaN is invalid: must be a finite number$"
    with pytest.raises(ValueError, match=msg):
        smact.Simulator.from_dict(bad)
    with pytest.raises(ValueError, match=msg):
        smact._scenario_toml(bad)
    # A sweep of that dict, and a sweep whose value is NaN.
    with pytest.raises(ValueError, match=msg):
        smact.sweep(bad, "input.amplitude_a", [5.0])
    with pytest.raises(ValueError, match=msg):
        smact.sweep(d, "load.force_n", [3.0, float("nan")])
    # Infinity too, printed as what it is, refused.
    bad["load"]["force_n"] = float("-inf")
    with pytest.raises(ValueError, match=r"^load.force_n = -inf is invalid: must be a finite number$"):
        smact.Simulator.from_dict(bad)
    # Inside a list (a table input's points), by its index as in a file's
    # key path (input.points.1.0).
    with pytest.raises(ValueError, match=r"^input.points.1.0 = NaN is invalid: must be a finite number$"):
        smact.Simulator.from_toml(ex, {"input.points": [[0.0, 1.0], [float("nan"), 2.0]]})
    # A Batch lane's value, from a list and from a numpy array.
    for values in ([3.0, float("nan")], np.array([3.0, np.nan])):
        with pytest.raises(ValueError, match=r"^load.force_n\[lane 1\] = NaN is invalid: must be a finite number$"):
            smact.Batch.from_toml(ex, per_lane={"load.force_n": values})
    # A key that is no str is named as such (it was a TypeError of pyo3's).
    with pytest.raises(TypeError, match=r"^load: the key 1 is invalid: a key must be a str$"):
        smact.Simulator.from_dict({**d, "load": {1: 2.0}})
    # The same dict without the NaN still builds the file's simulator (the
    # conversion changed no valid value): the summaries are equal.
    same = smact.Simulator.from_dict(copy.deepcopy(d)).run()["summary"]
    assert same == smact.Simulator.from_toml(ex).run()["summary"]


def test_regression_counts_and_numbers_of_the_wrong_sign_or_type_are_refused_by_name():
    # The audit of 2026-12-25, evening: a negative count was pyo3's
    # "OverflowError: can't convert negative int to unsigned", a wrong type a
    # TypeError that did not name the argument (pyo3 0.30 names it only in a
    # note), a bool a number and None in an array NaN. Now: a value of the
    # wrong type is a TypeError, one out of range a ValueError, both
    # "<argument> = <value> is invalid: <allowed>" (docs/PYTHON.md, Errors).
    ex = EXAMPLES / "constant-force-step.toml"
    f = smact.Fiber()
    a = smact.Actuator.preset("thesis-prototype")
    sim = smact.Simulator.from_toml(ex)
    batch = smact.Batch.from_toml(ex, lanes=2)
    value_errors = [
        # Fiber.heat's samples are 1 to fiber::MAX_SAMPLES = 1e6 (the CLI's limit).
        (lambda: f.heat(1.1, 1e-3, -1), r"steps = -1 is invalid: must be between 1 and 1000000"),
        (lambda: f.heat(1.1, 1e-3, 0), r"steps = 0 is invalid: must be between 1 and 1000000"),
        # Beyond 64 bits, shown in exponent form (not OverflowError, not 31 digits).
        (lambda: f.heat(1.1, 1e-3, 10**30), r"steps = 1e30 is invalid: must be between 1 and 1000000"),
        # Batch.step_scheduled runs 0 to MAX_STEPS = 1e10 steps (a run's limit).
        (lambda: batch.step_scheduled(-1), r"steps = -1 is invalid: must be between 0 and 1e10"),
        (lambda: smact.Batch.from_toml(ex, lanes=-1), r"lanes = -1 is invalid: a batch has 1 to 1000000 lanes"),
        # A negative lane index is no lane (not counted from the end).
        (lambda: batch.reset([-1]), r"lanes = -1 is invalid: lane indices run from 0 to 1"),
        (lambda: a._force_rust_loop(-1, 1.0, 0.0), r"n = -1 is invalid: must be between 0 and 100000000"),
        # A number beyond the floats.
        (lambda: sim.step(10**400), r"current_a = 1e400 is invalid: must be a number within"),
    ]
    for call, msg in value_errors:
        with pytest.raises(ValueError, match="^" + msg):
            call()
    type_errors = [
        (lambda: sim.step("1"), r"current_a = '1' is invalid: must be a number, not str"),
        (lambda: sim.step(None), r"current_a = None is invalid: must be a number, not NoneType"),
        (lambda: sim.step(1.0, bias_current_a=None), r"bias_current_a = None is invalid"),
        (lambda: sim.advance(None, 1.0), r"h_s = None is invalid"),
        (lambda: sim.scheduled_current_a("0"), r"time_s = '0' is invalid"),
        (lambda: f.heat(1.1, 1e-3, 2.0), r"steps = 2.0 is invalid: must be a whole number \(an int\), not float"),
        (lambda: f.heat(1.1, 1e-3, None), r"steps = None is invalid: must be a whole number"),
        (lambda: f.heat(1.1, None, 3), r"dt_s = None is invalid: must be a number"),
        (lambda: f.stress_strain([0.01], rm=None), r"rm = None is invalid"),
        (lambda: a.solve("length", None, 2.5), r"force_n = None is invalid"),
        (lambda: smact.Material.preset("thesis-niti").with_diameter("0.2"), r"diameter_mm = '0.2' is invalid"),
        (lambda: batch.step_scheduled(1.0), r"steps = 1.0 is invalid: must be a whole number"),
        (lambda: smact.Batch.from_toml(ex, lanes=2.0), r"lanes = 2.0 is invalid: must be a whole number"),
        # None where an array belongs was read as NaN (and refused as a NaN
        # temperature, stroke or current: the argument's name was right, the
        # value not the caller's); inside a list too.
        (lambda: f.phase(None), r"temperature_c = None is invalid: must be a number or an array of numbers"),
        (lambda: f.phase([20.0, None]), r"temperature_c = \[20.0, None\] is invalid: must be numbers; element 1 is None"),
        (lambda: f.stress_strain(None, 0.0), r"strain = None is invalid"),
        (lambda: f.strain(None, 0.0), r"stress_mpa = None is invalid"),
        (lambda: a.force(None), r"stroke_mm = None is invalid"),
        (lambda: batch.step(None), r"current_a = None is invalid"),
        (lambda: batch.step([1.0, None]), r"current_a = \[1.0, None\] is invalid: must be numbers; element 1 is None"),
        (lambda: batch.step(1.0, external_force_n=[0.0, None]), r"external_force_n = .* element 1 is None"),
        (lambda: batch.advance(None, 1.0), r"h_s = None is invalid"),
        # A str numpy would parse ("2" was 2 mm).
        (lambda: a.force("2"), r"stroke_mm = '2' is invalid: must be a number or an array of numbers, not str"),
    ]
    for call, msg in type_errors:
        with pytest.raises(TypeError, match="^" + msg):
            call()
    # Nothing stepped.
    assert sim.time_s == 0.0 and batch.time_s == 0.0
    # The accepted kinds still are: ints, numpy scalars and arrays of ints.
    assert sim.step(np.int64(1))["supply_current_a"] == 1.0
    assert sim.step(np.float32(2.0))["supply_current_a"] == 2.0
    assert len(f.heat(1.1, 1e-3, np.int64(3))["time_s"]) == 4
    assert np.array_equal(a.force(np.array([1, 2])), a.force([1.0, 2.0]))


def test_regression_minor_coercions_of_the_python_front():
    # The audit of 2026-12-25, evening.
    ex = EXAMPLES / "constant-force-step.toml"
    bend = smact.Bend.preset("one-pair")
    # Bend.pose(None, 20) bent about the default axis (study() leaves a None
    # option out); a bool was a bare flag.
    with pytest.raises(TypeError, match=r"^axis_deg = None is invalid: must be a number"):
        bend.pose(None, 20.0)
    with pytest.raises(TypeError, match=r"^angle_deg = True is invalid: must be a number, not bool"):
        bend.pose(30.0, True)
    # A fiber name with the separators of --heat was split into two fibers
    # ("A1=5,B1" heated A1 to 5 C and B1 to 150 C).
    for name in ("A1=5,B1", "A1,B1", "A1=5", ""):
        with pytest.raises(ValueError, match=r"^heat: the fiber name .* is invalid"):
            bend.statics({name: 150})
    with pytest.raises(TypeError, match=r"^heat\['A1'\] = None is invalid: must be a number"):
        bend.statics({"A1": None})
    # Simulator.step(True) was 1 A; np.bool_ too. The state is left.
    sim = smact.Simulator.from_toml(ex)
    for b in (True, np.bool_(True)):
        with pytest.raises(TypeError, match=r"^current_a = (np.)?True_? is invalid: must be a number, not bool"):
            sim.step(b)
    with pytest.raises(TypeError, match=r"^current_a = .* is invalid: .*not bool"):
        smact.Batch.from_toml(ex, lanes=2).step(np.array([True, False]))
    assert sim.time_s == 0.0
    # Batch.reset of a list of bools took them as the indices 1 and 0
    # ([True, False, False, True] reset lanes 1 and 0, not 0 and 3): a mask.
    batch = smact.Batch.from_toml(ex, lanes=4)
    for _ in range(3):
        batch.step(6.0)
    batch.reset([True, False, False, True])
    assert list(batch.sample()["time_s"] == 0.0) == [True, False, False, True]
    # Fiber.phase of a 2-D array returned 1-D, while docs/PYTHON.md promises
    # the input's shape. The path is walked in the array's C order, so the
    # result is the flat path's phase, reshaped (invariant, exact: the same
    # arithmetic); a Fortran-ordered copy of the same values gives the same.
    f = smact.Fiber()
    grid = np.array([[20.0, 60.0, 95.0], [70.0, 150.0, 40.0]])
    out = f.phase(grid)
    assert out.shape == (2, 3)
    assert np.array_equal(out, f.phase(grid.ravel()).reshape(2, 3))
    assert np.array_equal(f.phase(np.asfortranarray(grid)), out)
    assert f.phase(20.0).shape == ()
    # The other elementwise functions keep the shape too.
    assert f.stress_strain(np.full((2, 2), 0.01), 0.0).shape == (2, 2)
    assert f.strain(np.full((3, 1), 100.0), 0.0).shape == (3, 1)
    # A per-lane sequence of 1e7 values was converted (18.7 s) before its
    # length was refused: the length comes first. This sequence fails the
    # test if it is iterated at all.
    class Long:
        def __init__(self, n=10_000_000):
            self.n = n

        def __len__(self):
            return self.n

        def __iter__(self):
            raise AssertionError("iterated before its length was checked")

    with pytest.raises(ValueError, match=r'^per_lane\["load.force_n"\] has 10000000 values: lanes = 10000000 is invalid: a batch has 1 to 1000000 lanes'):
        smact.Batch.from_toml(ex, per_lane={"load.force_n": Long()})
    # A sequence of no length (a generator) is read up to one value beyond
    # the limit, never on (this one would never end).
    import itertools

    with pytest.raises(ValueError, match=r"has more than 1000000 values: lanes = more than 1000000 is invalid"):
        smact.Batch.from_toml(ex, per_lane={"load.force_n": (3.0 for _ in itertools.count())})
    # A mismatch with lanes= is refused by length alone, before any value.
    with pytest.raises(ValueError, match=r"has 5 values, but the batch has 2 lanes"):
        smact.Batch.from_toml(ex, per_lane={"load.force_n": Long(5)}, lanes=2)


def _beyond(record, code):
    return [w for w in record if issubclass(w.category, UserWarning) and str(w.message).startswith(code + ": ")]


def test_regression_results_beyond_the_model_are_warned_as_run_warns():
    # The audit of 2026-12-25, evening: Fiber.heat at 1000 A reached 3e9 C,
    # Fiber.stress_strain gave 30000 MPa and Simulator.step 1e3-1e6 C with no
    # warning, while run() and the FMU warn above the model's 400 C
    # (smact::fiber::range::MODEL_MAX_C). Each now raises the app's warning
    # (smact_app::warn, the words of run()'s) as a UserWarning "code: message".
    import warnings

    f = smact.Fiber()
    m = f.material.to_dict()
    # C and a as the CLI reports them for the same material.
    s = cli("fiber", "heat", "--current-a", "1.1")["summary"]
    c, a, ta = s["thermal_c_c_per_a2s"], s["thermal_a_per_s"], m["ambient_c"]

    def peak(i, t):
        # Eq. 3.2 from ambient (the closed form of test_heat_is_the_exact_...).
        return ta + c * i**2 / a * (1 - math.exp(-a * t))

    def caught(call):
        with warnings.catch_warnings(record=True) as w:
            warnings.simplefilter("always")
            call()
        return w

    # 1000 A for 1 s is far beyond 400 C by Eq. 3.2; 0.9 A for 50 ms far below.
    assert peak(1000.0, 1.0) > 1e6 and peak(0.9, 0.05) < 400.0
    hot = _beyond(caught(lambda: f.heat(1000.0, 1e-3, 1000)), "temperature-beyond-model")
    assert len(hot) == 1 and "above 400 C" in str(hot[0].message), [str(x.message) for x in hot]
    assert caught(lambda: f.heat(0.9, 1e-3, 50)) == []
    # Stress: Austenite is linear in the thesis law (test_stress_strain_is_
    # hookean...), so strain 0.5 is Ep * 0.5 = 30000 MPa, beyond any fatigue
    # table's one-cycle limit (at most 1e4 MPa, FatigueTable::validate);
    # strain 1e-4 is 6 MPa, below any (Flexinol's first point is 600 MPa,
    # the limit a material without a table is held to).
    assert m["ep_mpa"] * 0.5 > 1e4 and m["ep_mpa"] * 1e-4 < 600.0
    w = _beyond(caught(lambda: f.stress_strain([1e-4, 0.5], 0.0)), "stress-beyond-limit")
    assert len(w) == 1 and "30000 MPa" in str(w[0].message)
    assert caught(lambda: f.stress_strain([1e-4], 0.0)) == []
    # An actuator's drive at 1000 C, as `actuator force-stroke` warns of it.
    act = smact.Actuator.preset("thesis-prototype")
    assert len(_beyond(caught(lambda: act.force(1.0, temperature_c=1000.0)), "temperature-beyond-model")) == 1
    assert caught(lambda: act.force(1.0, temperature_c=100.0)) == []
    # Simulator.step at 1000 A (83 A a fiber of the prototype's 12) is beyond
    # 400 C after the first 0.1 ms step: 2120 * (1000/12)^2 * 1e-4 = 1472 C by
    # Eq. 3.2's first-order term. Warned once per simulator, not per step,
    # and again after a reset (a new run), as the FMU does.
    ex = EXAMPLES / "constant-force-step.toml"
    sim = smact.Simulator.from_toml(ex)

    def steps(n, i):
        for _ in range(n):
            out = sim.step(i)
        return out

    w = caught(lambda: steps(5, 1000.0))
    assert len(_beyond(w, "temperature-beyond-model")) == 1 and len(w) == 1
    assert "Simulator at t = 0.0001 s" in str(w[0].message)
    assert caught(lambda: steps(5, 1000.0)) == []
    sim.reset()
    assert len(caught(lambda: sim.advance(1e-3, 1000.0))) == 1
    # The example's own 6 A (250 C at its peak, test_run_warns_as_the_cli_does)
    # is never warned of, over a whole run of steps.
    quiet = smact.Simulator.from_toml(ex)
    n = quiet.steps
    assert caught(lambda: [quiet.step(quiet.scheduled_current_a(quiet.time_s)) for _ in range(n)]) == []
    # A batch warns once, naming the lane.
    batch = smact.Batch.from_toml(ex, lanes=3)
    w = caught(lambda: [batch.step([0.0, 1000.0, 0.0]) for _ in range(3)])
    assert len(w) == 1 and "Batch lane 1 at t = 0.0001 s" in str(w[0].message)


def test_regression_a_warning_raised_as_an_error_leaves_the_state():
    # Under `-W error` (pytest's filterwarnings = error) the hot step's
    # warning raised, but the step had been kept and the warning disarmed:
    # every later step ran on silently. Now a raise leaves the state as it
    # was and the warning armed, for a Simulator and a Batch alike.
    import warnings

    ex = EXAMPLES / "constant-force-step.toml"
    sim = smact.Simulator.from_toml(ex)
    batch = smact.Batch.from_toml(ex, lanes=2)
    start = batch.sample()["temperature_c"].tolist()
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for _ in range(2):  # 1000 A is beyond 400 C at the first step
            with pytest.raises(UserWarning, match="temperature-beyond-model"):
                sim.step(1000.0)
            assert sim.time_s == 0.0
            with pytest.raises(UserWarning, match="temperature-beyond-model"):
                batch.step([1000.0, 0.0])
            assert batch.time_s == 0.0
            assert batch.sample()["temperature_c"].tolist() == start


def test_regression_bools_and_huge_ints_are_refused_by_the_number_rule():
    # The review of 2026-12-25: numpy read [True, 50.0] as floats, so the
    # bool passed as 1 (a list of bools alone was refused); np.array(True)
    # passed as a number; a bare 10**400 raised a raw OverflowError without
    # the argument's name (in a list it was named); an override of np.True_
    # became 1.0 and a bool field refused it.
    f = smact.Fiber()
    sim = smact.Simulator.from_toml(EXAMPLES / "constant-force-step.toml")
    batch = smact.Batch.from_toml(EXAMPLES / "constant-force-step.toml", lanes=3)
    for call in [
        lambda: f.phase([True, 50.0]),
        lambda: f.phase([[50.0], [False]]),
        lambda: batch.step([True, 1.0, 2.0]),
        lambda: sim.step(np.array(True)),
    ]:
        with pytest.raises(TypeError, match="is invalid: must be a number"):
            call()
    with pytest.raises(ValueError, match=r"temperature_c = 1e400 is invalid"):
        f.phase(10**400)
    ctrl = EXAMPLES / "control-switching.toml"
    a = smact.Simulator.from_toml(ctrl, overrides={"input.target_hold": np.True_})
    b = smact.Simulator.from_toml(ctrl, overrides={"input.target_hold": True})
    assert a.to_toml() == b.to_toml()


def test_a_scenarios_own_pid_controller_runs_in_run_with_its_sensor_noise():
    path = EXAMPLES / "control-pid.toml"
    short = {"time.duration_s": 3.0, "input.window_s": 1.5}
    s = smact.Simulator.from_toml(path, overrides=short).run()["summary"]
    assert s["control"]["law"] == "pid"
    # With an integral the only steady state is zero error; the example
    # settles in 0.6 s, so the last 1.5 s stay within a twentieth of the
    # switching law's 0.005 mm band (crates/sim/tests/control.rs).
    assert s["control"]["steady_rms_error_mm"] < 0.005 / 20
    # Sensor noise by override: a reading depends on the seed and the sample
    # only, so the same seed repeats the run and another seed changes it.
    noisy = lambda seed: smact.Simulator.from_toml(
        path, overrides={**short, "input.noise_mm": 0.005, "input.noise_seed": seed}
    ).run()["summary"]
    assert noisy(0) == noisy(0)
    assert noisy(0) != noisy(1)
    with pytest.raises(ValueError, match=r"input\.noise_mm = -1 is invalid"):
        smact.Simulator.from_toml(path, overrides={"input.noise_mm": -1.0})
    with pytest.raises(ValueError, match=r"input\.kp_a_per_mm = 0 is invalid"):
        smact.Simulator.from_toml(path, overrides={"input.kp_a_per_mm": 0.0, "input.ki_a_per_mm_s": 0.0})


def test_from_dict_equals_the_file_and_bad_fields_are_named():
    import tomllib

    path = EXAMPLES / "constant-force-step.toml"
    d = tomllib.loads(path.read_text())
    a = smact.Simulator.from_dict(d).run()["summary"]
    b = smact.Simulator.from_toml(path).run()["summary"]
    assert a == b
    d["input"]["amplitude_a"] = -3.0
    with pytest.raises(ValueError, match="amplitude_a"):
        smact.Simulator.from_dict(d)


# ---------------------------------------------------------------------- batch


def test_batch_lanes_are_bit_identical_to_simulators_stepped_alone():
    # Eight actuators lifting 2..4 N in rooms of 15..35 C, each under its own
    # bang-bang controller (numpy, vectorised): lane by lane the batch must
    # give exactly what one Simulator per lane gives with the same currents.
    path = EXAMPLES / "constant-force-step.toml"
    force = np.linspace(2.0, 4.0, 8)
    room = np.linspace(15.0, 35.0, 8)
    batch = smact.Batch.from_toml(
        path, per_lane={"load.force_n": force, "actuator.ambient_c": room}
    )
    alone = [
        smact.Simulator.from_toml(path, {"load.force_n": f, "actuator.ambient_c": t})
        for f, t in zip(force, room)
    ]
    assert batch.lanes == len(batch) == 8 and batch.actuator_count == 1
    target = np.linspace(0.4, 1.2, 8)
    current = np.zeros(8)
    for _ in range(3000):
        out = batch.step(current)
        ref = [sim.step(i) for sim, i in zip(alone, current)]
        for key in ("contraction_mm", "temperature_c", "rm", "force_n"):
            assert np.array_equal(out[key], [r[key] for r in ref]), key
        current = np.where(out["contraction_mm"] < target, 8.0, 0.0)
    # The lanes differ (a mix-up of lanes would show) and each holds its set
    # point within the same 0.2 mm as the single controller's test.
    assert len(set(out["temperature_c"])) == 8
    assert np.all(np.abs(out["contraction_mm"] - target) < 0.2)
    assert batch.time_s == pytest.approx(3000 * batch.step_s, rel=1e-12)


def test_batch_scheduled_steps_equal_run_and_reset_rewinds():
    path = EXAMPLES / "constant-force-step.toml"
    batch = smact.Batch.from_toml(path, per_lane={"input.amplitude_a": [5.0, 6.0, 7.0]})
    runs = [
        smact.Simulator.from_toml(path, {"input.amplitude_a": a, "output.every": 1}).run()
        for a in (5.0, 6.0, 7.0)
    ]
    out = batch.step_scheduled(batch.steps)
    for lane, run in enumerate(runs):
        assert out["contraction_mm"][lane] == run["contraction_mm"][-1]
        assert out["energy_j"][lane] == run["energy_j"][-1]
    batch.reset()
    assert batch.time_s == 0.0


def test_batch_resets_the_lanes_whose_episode_ended():
    path = EXAMPLES / "constant-force-step.toml"
    batch = smact.Batch.from_toml(path, lanes=4)
    for _ in range(700):
        out = batch.step(np.array([6.0, 6.0, 0.0, 6.0]))
    hot = out["temperature_c"].copy()
    fresh = smact.Batch.from_toml(path, lanes=4).sample()
    batch.reset(np.array([True, False, False, True]))
    now = batch.sample()
    for lane in (0, 3):
        assert now["temperature_c"][lane] == fresh["temperature_c"][lane]
        assert now["time_s"][lane] == 0.0
    for lane in (1, 2):
        assert now["temperature_c"][lane] == hot[lane]
    batch.reset([1])
    assert batch.sample()["time_s"][1] == 0.0
    with pytest.raises(ValueError, match="lanes = 9 is invalid: lane indices run from 0 to 3"):
        batch.reset([9])
    with pytest.raises(ValueError, match="a mask needs one bool per lane"):
        batch.reset(np.array([True, False]))


def test_batch_refuses_bad_shapes_and_values_naming_them():
    path = EXAMPLES / "constant-force-step.toml"
    batch = smact.Batch.from_toml(path, lanes=3)
    with pytest.raises(ValueError, match=r"current_a: give one float, or an array of one value per lane \(3\)"):
        batch.step(np.ones(4))
    with pytest.raises(ValueError, match="lane 1: supply_current_a = -1 is invalid"):
        batch.step([1.0, -1.0, 1.0])
    assert batch.time_s == 0.0
    with pytest.raises(ValueError, match="has 2 values, but the batch has 3 lanes"):
        smact.Batch.from_toml(path, per_lane={"load.force_n": [1.0, 2.0]}, lanes=3)
    with pytest.raises(ValueError, match="lane 1: .*force_n"):
        smact.Batch.from_toml(path, per_lane={"load.force_n": [1.0, -2.0]})


def test_regression_a_batch_lane_failing_mid_step_leaves_every_lane_unchanged():
    # 500 N on lane 1 is far beyond what the actuator's fibers hold (some
    # 14 GPa): the lane's equilibrium fails inside the step, after lanes 0 and
    # 2 stepped. It used to leave them one step on; now the call is all or
    # nothing.
    batch = smact.Batch.from_toml(EXAMPLES / "constant-force-step.toml", lanes=3)
    batch.step(6.0)
    before = batch.sample()
    with pytest.raises(ValueError, match=r"lane 1: .*cannot hold this load"):
        batch.step(6.0, external_force_n=[0.0, 500.0, 0.0])
    after = batch.sample()
    for key, value in before.items():
        np.testing.assert_array_equal(after[key], value, err_msg=key)


# ----------------------------------------------------------------------- bend


def test_bend_pose_matches_the_cli():
    b = smact.Bend.preset("one-pair")
    ours = b.pose(axis_deg=30.0, angle_deg=20.0)
    theirs = cli("bend", "--preset", "one-pair", "--axis-deg", "30", "--angle-deg", "20")
    assert ours["summary"] == theirs["summary"]
    strains = [r["strain"] for r in theirs["tables"]["fibers"]]
    np.testing.assert_array_equal(ours["fibers"]["strain"], strains)
    # A straight pose strains no fiber beyond its prestrain.
    flat = b.pose(axis_deg=0.0, angle_deg=0.0)
    for k, v in flat["fibers"].items():
        if "strain" in k and isinstance(v, np.ndarray):
            assert np.allclose(v, v[0], atol=1e-12), k


def test_bend_statics_heats_the_named_fiber():
    b = smact.Bend.preset("one-pair")
    s = b.statics(heat={"A1": 150})
    assert s["summary"]["theta_deg"] > 0
    with pytest.raises(ValueError):
        b.statics(heat={})


# ---------------------------------------------------------------------- study


def test_study_is_the_cli_json():
    ours = smact.study("fiber heat", current_a=[1.1], pulse_ms=50)
    theirs = cli("fiber", "heat", "--current-a", "1.1", "--pulse-ms", "50")
    assert ours == theirs


def test_study_errors_are_the_cli_messages():
    with pytest.raises(ValueError) as e:
        smact.study("fiber heat", current_a=[-2])
    out = subprocess.run([SMACT, "fiber", "heat", "--current-a", "-2"], capture_output=True, text=True)
    assert out.returncode == 2
    assert str(e.value) in out.stderr
    with pytest.raises(ValueError, match="writes nothing"):
        smact.study("fiber heat", plot="x.png")


def test_a_frequency_response_is_a_study_with_numpy_columns():
    # The shipped response on 4 frequencies (0.01, 0.1, 1, 10 Hz): the
    # CLI's study, word for word, and its table as numpy columns.
    path = EXAMPLES / "straight-wire-frequency-response.toml"
    ours = smact.study("simulate", str(path), set="frequency_response.points=4")
    theirs = cli("simulate", path, "--set", "frequency_response.points=4")
    assert ours == theirs
    t = smact.columns(ours["tables"]["frequency_response"])
    assert np.allclose(t["frequency_hz"], [0.01, 0.1, 1.0, 10.0], rtol=1e-12)
    # The stroke falls with frequency; the Martensite fraction stays in [0, 1].
    assert np.all(np.diff(t["stroke_pp_mm"]) <= 1e-9)
    assert np.all((t["rm_min"] >= 0) & (t["rm_max"] <= 1))
    # A value refused by its key, as a Python ValueError.
    with pytest.raises(ValueError, match="frequency_response.points"):
        smact.study("simulate", str(path), set="frequency_response.points=1")


def test_frequency_response_gives_numpy_columns_and_the_clis_summary():
    path = EXAMPLES / "straight-wire-frequency-response.toml"
    fr = smact.frequency_response(path, {"frequency_response.points": 4, "input.duty": 0.5})
    theirs = cli("simulate", path, "--set", "frequency_response.points=4", "--set", "input.duty=0.5")
    assert fr["summary"] == theirs["summary"]
    rows = theirs["tables"]["frequency_response"]
    assert isinstance(fr["stroke_pp_mm"], np.ndarray) and fr["stroke_pp_mm"].dtype == np.float64
    assert fr["stroke_pp_mm"].tolist() == [r["stroke_pp_mm"] for r in rows]
    assert fr["warnings"] == []
    # The closed loop's tracking columns, and the step check on request.
    tr = smact.frequency_response(
        EXAMPLES / "straight-wire-tracking.toml", {"frequency_response.points": 3}, check_step=True
    )
    assert tr["tracking_gain"][0] == pytest.approx(1.0, abs=1e-2)  # integral action
    assert {r["figure"] for r in tr["step_check"]} >= {"tracking_bandwidth_hz", "bandwidth_hz"}
    # Tolerances: the bands as numpy columns, ordered at every frequency.
    mc = smact.frequency_response(
        EXAMPLES / "straight-wire-frequency-response-monte-carlo.toml",
        {"frequency_response.points": 3, "monte_carlo.runs": 6},
    )
    b = mc["bands"]
    assert np.all(b["stroke_pp_p5_mm"] <= b["stroke_pp_p50_mm"])
    assert np.all(b["stroke_pp_p50_mm"] <= b["stroke_pp_p95_mm"])
    assert {r["figure"] for r in mc["monte_carlo_summary"]} >= {"bandwidth_hz"}
    # Bad input: a value refused by its key, a key that is no str, a file
    # without the table.
    with pytest.raises(ValueError, match="frequency_response.points"):
        smact.frequency_response(path, {"frequency_response.points": 1})
    with pytest.raises(TypeError, match="overrides"):
        smact.frequency_response(path, {3: 1})
    with pytest.raises(ValueError, match="no \\[frequency_response\\] table"):
        smact.frequency_response(EXAMPLES / "constant-force-step.toml")


# --------------------------------------------------------------------- sweeps


def _sweep_scenario():
    import tomllib

    d = tomllib.loads((EXAMPLES / "constant-force-step.toml").read_text())
    d["time"]["duration_s"] = 0.3
    return d


def test_sweep_runs_in_order_and_equals_single_runs():
    d = _sweep_scenario()
    values = [7.0, 5.0, 6.0]
    runs = smact.sweep(d, "input.amplitude_a", values)
    assert [r["input.amplitude_a"] for r in runs] == values
    for v, r in zip(values, runs):
        one = smact.Simulator.from_dict(d, {"input.amplitude_a": v}).run()
        assert np.array_equal(r["contraction_mm"], one["contraction_mm"])
    # More current, hotter sooner: peak temperature rises with amplitude.
    peaks = {v: r["summary"]["peak_temperature_c"] for v, r in zip(values, runs)}
    assert peaks[5.0] < peaks[6.0] < peaks[7.0]


def test_sweep_refuses_a_bad_value_before_running():
    with pytest.raises(ValueError, match="amplitude_a"):
        smact.sweep(_sweep_scenario(), "input.amplitude_a", [6.0, -1.0])


def test_sweep_on_a_dask_cluster_equals_the_local_run():
    distributed = pytest.importorskip("distributed")
    d = _sweep_scenario()
    values = [4.5, 6.0, 7.5, 5.0]
    local = smact.sweep(d, "input.amplitude_a", values)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            remote = smact.sweep(d, "input.amplitude_a", values, client=client)
    assert len(remote) == len(local)
    for a, b in zip(local, remote):
        assert a["input.amplitude_a"] == b["input.amplitude_a"]
        assert np.array_equal(a["contraction_mm"], b["contraction_mm"])
        assert a["summary"] == b["summary"]
