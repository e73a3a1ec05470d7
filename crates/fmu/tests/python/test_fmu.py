"""smact's FMU checked by an independent importer, FMPy.

For a single actuator and an antagonistic pair, as FMI 3.0 and FMI 2.0:

* ``fmpy.validation.validate_fmu`` reports nothing;
* the FMU, fed a current pulse through FMPy's low-level API (exact
  communication points) and through ``fmpy.simulate_fmu`` (an input signal),
  gives the numbers of ``smact simulate`` of the same scenario with the same
  pulse (its JSON output) at every communication point, to 1e-9 relative;
* parameters and the external force reach the model (compared with
  ``smact simulate --set`` of the same change);
* two instances in one process are independent; reset and re-run is
  identical; a saved FMU state restores bit for bit;
* a fiber above the model's 400 C is logged once as fmiWarning;
* a bad parameter, a negative or NaN current return an FMI error with a
  logged message naming the variable, and the instance stays usable.

Run: ``SMACT_BIN=target/debug/smact python3 -m pytest crates/fmu/tests/python``
(``cargo test -p smact-cli --test cli fmu`` does it, building smact and the
FMU library first).
"""

import json
import math
import os
import shutil
import subprocess

import pytest

fmpy = pytest.importorskip("fmpy")

from fmpy import extract, read_model_description, simulate_fmu  # noqa: E402
from fmpy.fmi1 import FMICallException  # noqa: E402
from fmpy.fmi2 import (  # noqa: E402
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.fmi3 import FMU3Slave  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", "..", "..", ".."))


def find_smact():
    """$SMACT_BIN (what `cargo test` passes), else a cargo build of smact, else PATH's."""
    if os.environ.get("SMACT_BIN"):
        return os.environ["SMACT_BIN"]
    targets = [os.environ.get("CARGO_TARGET_DIR"), os.path.join(REPO, "target")]
    for t in filter(None, targets):
        for profile in ["debug", "release"]:
            p = os.path.join(t, profile, "smact")
            if os.path.isfile(p):
                return p
    return shutil.which("smact")


SMACT = find_smact()
if SMACT is None:
    pytest.skip(
        "no smact binary: build it (cargo build -p smact-cli -p smact-fmu-ffi) or set SMACT_BIN",
        allow_module_level=True,
    )

# Communication step: 10 internal steps of the scenarios' 1e-4 s, so each
# communication point is a row of `smact simulate --every 10`.
H = 1e-3
N = 200  # 0.2 s
PULSE_A = 7.8
PULSE_ON = range(10, 60)  # communication steps k with the pulse on: [10 ms, 60 ms)
QUANTITIES = ["contraction_mm", "force_n", "temperature_c", "rm", "resistance_ohm"]

# The agreement asked for. The FMU and `smact simulate` run the same step
# function (bit-identical states for a held current, docs/MODEL-sim.md);
# what separates them is the JSON report, which prints a value within 1e-9
# of its column's largest magnitude as 0 (smact_app::format::COLUMN_NOISE).
REL = 1e-9


def scenario(kind):
    return os.path.join(HERE, f"{kind}-pulse.toml")


def outputs(kind):
    names = list(QUANTITIES)
    if kind == "pair":
        names += ["bias_" + q for q in QUANTITIES]
    return names


def run_smact(*args):
    r = subprocess.run([SMACT, *args], capture_output=True, text=True)
    assert r.returncode == 0, f"smact {' '.join(args)} failed:\n{r.stderr}"
    return r.stdout


@pytest.fixture(scope="session")
def fmus(tmp_path_factory):
    """The four FMUs, written by `smact fmu`, and their unzipped folders."""
    d = tmp_path_factory.mktemp("fmu")
    made = {}
    for kind in ["single", "pair"]:
        for version in ["3", "2"]:
            path = str(d / f"{kind}-fmi{version}.fmu")
            run_smact("fmu", scenario(kind), "--out", path, "--fmi", version)
            made[(kind, version)] = (path, extract(path, str(d / f"{kind}-fmi{version}")))
    return made


def native(kind, *sets, start_s=None):
    """`smact simulate` of the scenario: column name -> values, every 10 steps."""
    args = ["simulate", scenario(kind), "--format", "json", "--series", "--every", "10", "--quiet"]
    if start_s is not None:
        sets = sets + (f"input.start_s={start_s}",)
    for s in sets:
        args += ["--set", s]
    rows = json.loads(run_smact(*args))["tables"]["time_series"]
    return {k: [r[k] for r in rows] for k in rows[0]}


class Slave:
    """One instance through FMPy's low-level API, FMI 3.0 or 2.0 alike,
    keeping the messages its logger received."""

    def __init__(self, fmu, name="instance"):
        path, unzipped = fmu
        md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.v3 = md.fmiVersion.startswith("3")
        self.messages = []
        kw = dict(
            guid=md.guid,
            unzipDirectory=unzipped,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        if self.v3:
            self.fmu = FMU3Slave(**kw)

            def log3(env, status, category, message):
                self.messages.append((status, message.decode()))

            self.fmu.instantiate(logMessage=log3)
        else:
            self.fmu = FMU2Slave(**kw)

            def log2(env, instance, status, category, message):
                self.messages.append((status, message.decode()))

            from fmpy import calloc, free

            cb = fmi2CallbackFunctions()
            cb.logger = fmi2CallbackLoggerTYPE(log2)
            cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
            cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
            self._callbacks = cb  # kept alive as long as the instance
            self.fmu.instantiate(callbacks=cb)

    def init(self, **params):
        if self.v3:
            self.fmu.enterInitializationMode(startTime=0.0)
        else:
            self.fmu.setupExperiment(startTime=0.0)
            self.fmu.enterInitializationMode()
        for k, v in params.items():
            self.set(k, v)
        self.fmu.exitInitializationMode()

    def set(self, name, value):
        f = self.fmu.setFloat64 if self.v3 else self.fmu.setReal
        f([self.vr[name]], [value])

    def get(self, names):
        f = self.fmu.getFloat64 if self.v3 else self.fmu.getReal
        return list(f([self.vr[n] for n in names]))

    def step(self, t, h):
        self.fmu.doStep(t, h)

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def pulse(k):
    return PULSE_A if k in PULSE_ON else 0.0


def run(s, names, n=N, current=pulse, inputs=None):
    """Rows of `names` at t = 0 and after each of n communication steps."""
    rows = [s.get(names)]
    for k in range(n):
        s.set("supply_current_a", current(k))
        for name, value in (inputs or {}).items():
            s.set(name, value)
        s.step(k * H, H)
        rows.append(s.get(names))
    return rows


def compare(rows, ref, names, what):
    """Every row against the reference, to REL of max(|value|, column scale)."""
    assert len(rows) == len(ref[names[0]]), what
    worst = 0.0
    for j, name in enumerate(names):
        col = ref[name]
        scale = max(abs(x) for x in col)
        for i, row in enumerate(rows):
            got, want = row[j], col[i]
            err = abs(got - want) / max(abs(want), scale, 1e-300)
            worst = max(worst, err)
            assert err <= REL, f"{what}: {name} at t = {i * H:.3f} s: FMU {got!r}, smact simulate {want!r}"
    print(f"{what}: worst relative difference {worst:.2e} over {len(rows)} points x {len(names)} outputs")
    return worst


@pytest.mark.parametrize("version", ["3", "2"])
@pytest.mark.parametrize("kind", ["single", "pair"])
def test_fmpy_validates_the_fmu(fmus, kind, version):
    assert validate_fmu(fmus[(kind, version)][0]) == []


@pytest.mark.parametrize("version", ["3", "2"])
@pytest.mark.parametrize("kind", ["single", "pair"])
def test_a_pulse_through_fmpy_matches_smact_simulate(fmus, kind, version):
    names = outputs(kind)
    ref = native(kind)
    s = Slave(fmus[(kind, version)])
    s.init()
    rows = run(s, names)
    s.free()
    # Not a trivial agreement: the pulse moves the actuator.
    assert max(r[0] for r in rows) > 0.5, "the pulse contracts the driven actuator by > 0.5 mm"
    assert max(r[2] for r in rows) > 100.0, "and heats it past 100 C"
    compare(rows, ref, names, f"{kind} FMI {version}")


def test_the_comparison_sees_a_slightly_different_current(fmus):
    """The agreement above is not a comparison that cannot fail: against
    `smact simulate` with 7.799 A instead of 7.8 A it fails."""
    names = outputs("single")
    s = Slave(fmus[("single", "3")])
    s.init()
    rows = run(s, names)
    s.free()
    with pytest.raises(AssertionError):
        compare(rows, native("single", "input.amplitude_a=7.799"), names, "7.799 A")


@pytest.mark.parametrize("version", ["3", "2"])
def test_simulate_fmu_with_an_input_signal_matches_smact_simulate(fmus, version):
    """FMPy's own driver with the pulse as an input signal. FMPy steps to the
    signal's edges (10.5 ms and 60.5 ms, half-way between output points: a
    communication step of any size, here 0.5 ms) and records them as extra
    rows; the output points every 1 ms are the native run's with the pulse
    from 10.5 ms."""
    import numpy as np

    path = fmus[("single", version)][0]
    signal = np.array(
        [(0.0, 0.0), (0.0105, 0.0), (0.0105, PULSE_A), (0.0605, PULSE_A), (0.0605, 0.0), (0.2, 0.0)],
        dtype=[("time", np.float64), ("supply_current_a", np.float64)],
    )
    res = simulate_fmu(
        path,
        stop_time=0.2,
        output_interval=H,
        input=signal,
        output=QUANTITIES,
        start_values={"external_force_n": 0.0},
    )
    at = {}
    for r in res:
        k = round(r["time"] / H)
        if abs(r["time"] - k * H) < 1e-12:
            at[k] = [r[q] for q in QUANTITIES]
    assert sorted(at) == list(range(N + 1)), "a row at every output point"
    assert len(res) > N + 1, "and rows at the signal's edges: FMPy stepped to them"
    ref = native("single", start_s=0.0105)
    compare([at[k] for k in range(N + 1)], ref, QUANTITIES, f"simulate_fmu FMI {version}")


@pytest.mark.parametrize("version", ["3", "2"])
def test_parameters_and_the_external_force_reach_the_model(fmus, version):
    names = outputs("single")
    # 1 N of load and 2 N pushed by the importer are the 3 N scenario.
    # The force is given from the start (set in initialisation mode), so the
    # initial equilibrium holds it, as the native run's holds its 3 N.
    s = Slave(fmus[("single", version)])
    s.init(load_force_n=1.0, external_force_n=2.0)
    rows = run(s, names, inputs={"external_force_n": 2.0})
    s.free()
    compare(rows, native("single"), names, "load 1 N + external 2 N")
    # The ambient temperature, against `smact simulate --set actuator.ambient_c=40`.
    s = Slave(fmus[("single", version)])
    s.init(ambient_c=40.0)
    rows = run(s, names)
    s.free()
    ref = native("single", "actuator.ambient_c=40")
    assert ref["temperature_c"][-1] != native("single")["temperature_c"][-1]
    compare(rows, ref, names, "ambient 40 C")
    # The pair's mass, against `--set dynamics.mass_g=3`.
    names = outputs("pair")
    s = Slave(fmus[("pair", version)])
    s.init(mass_g=3.0)
    rows = run(s, names, n=80)
    s.free()
    ref = native("pair", "dynamics.mass_g=3", "time.duration_s=0.08")
    compare(rows, ref, names, "pair with 3 g")


def test_a_heated_bias_actuator_pulls_the_pair_back(fmus):
    """bias_current_a (which no scheduled run has) heats the bias actuator,
    which then contracts and pulls the driven one out again."""
    names = outputs("pair")
    s = Slave(fmus[("pair", "3")])
    s.init()
    rows = run(s, names, inputs={"bias_current_a": 0.0})
    after_pulse = rows[-1]
    s.fmu.reset()
    s.init()
    rows_b = run(s, names, n=N)
    assert rows_b == rows, "reset and re-run"
    for k in range(150):
        s.set("supply_current_a", 0.0)
        s.set("bias_current_a", PULSE_A)
        s.step((N + k) * H, H)
    heated = s.get(names)
    s.free()
    i_c, i_bt = names.index("contraction_mm"), names.index("bias_temperature_c")
    assert heated[i_bt] > after_pulse[i_bt] + 20.0
    assert heated[i_c] < after_pulse[i_c] - 0.3, (heated[i_c], after_pulse[i_c])


@pytest.mark.parametrize("version", ["3", "2"])
def test_two_instances_in_one_process_are_independent(fmus, version):
    names = outputs("single")
    solo = Slave(fmus[("single", version)], "solo")
    solo.init()
    alone_pulse = run(solo, names)
    solo.free()
    a = Slave(fmus[("single", version)], "a")
    b = Slave(fmus[("single", version)], "b")
    a.init()
    b.init(load_force_n=2.0)
    rows_a, rows_b = [a.get(names)], [b.get(names)]
    for k in range(N):
        a.set("supply_current_a", pulse(k))
        b.set("supply_current_a", 0.0)
        a.step(k * H, H)
        b.step(k * H, H)
        rows_a.append(a.get(names))
        rows_b.append(b.get(names))
    a.free()
    b.free()
    assert rows_a == alone_pulse, "instance a, stepped beside b, is the solo run bit for bit"
    compare(rows_b, native("single", "load.force_n=2", "input.amplitude_a=0"), names, "instance b")


@pytest.mark.parametrize("version", ["3", "2"])
def test_reset_rerun_is_identical_and_a_saved_state_restores(fmus, version):
    names = outputs("pair")
    s = Slave(fmus[("pair", version)])
    s.init()
    first = run(s, names)
    s.fmu.reset()
    s.init()
    again = run(s, names, n=30)
    assert again == first[:31], "reset and re-run"
    state = s.fmu.getFMUState() if s.v3 else s.fmu.getFMUstate()
    rest = []
    for k in range(30, N):
        s.set("supply_current_a", pulse(k))
        s.step(k * H, H)
        rest.append(s.get(names))
    assert first[31:] == rest
    (s.fmu.setFMUState if s.v3 else s.fmu.setFMUstate)(state)
    assert s.get(names) == first[30], "the restored state is the saved one"
    for k in range(30, 40):
        s.set("supply_current_a", pulse(k))
        s.step(k * H, H)
    assert s.get(names) == first[40], "and steps on as the original did"
    (s.fmu.freeFMUState if s.v3 else s.fmu.freeFMUstate)(state)
    s.free()


@pytest.mark.parametrize("version", ["3", "2"])
def test_a_variable_type_the_fmu_has_none_of_is_refused_naming_it(fmus, version):
    s = Slave(fmus[("single", version)])
    s.init()
    vr = s.vr["supply_current_a"]
    # Every variable is a float: FMI 3.0 numbers them from 0 (the time),
    # FMI 2.0 from 1 (no time variable); the last is one below the count.
    first = 0 if s.v3 else 1
    last = max(s.vr.values())
    real = "Float64" if s.v3 else "Real"
    calls = [(s.fmu.getBoolean, "Boolean"), (s.fmu.getString, "String")]
    calls.append((s.fmu.getInt32, "Int32") if s.v3 else (s.fmu.getInteger, "Integer"))
    for get, ty in calls:
        with pytest.raises(FMICallException) as e:
            get([vr])
        assert e.value.status == 3, "fmiError"
        status, msg = s.messages[-1]
        assert status == 3 and msg.endswith(
            f"value reference {vr} is not a variable of type {ty}: every variable of this FMU "
            f"is of type {real} (value references {first} to {last})"
        ), msg
    # No value reference asked for: nothing to refuse.
    s.fmu.getBoolean([])
    s.free()


@pytest.mark.parametrize("version", ["3", "2"])
def test_bad_values_are_fmi_errors_with_a_logged_message(fmus, version):
    s = Slave(fmus[("single", version)])
    # A bad parameter: refused when the model is built (exit initialisation).
    with pytest.raises(FMICallException) as e:
        s.init(ambient_c=5000.0)
    assert e.value.status == 3, "fmiError"
    msg = s.messages[-1][1]
    assert s.messages[-1][0] == 3 and "ambient_c = 5000" in msg and "actuator.ambient_c" in msg, msg
    s.fmu.reset()
    s.init()
    # A negative current, NaN: refused when set; the value is not stored.
    for bad in [-1.0, math.nan]:
        with pytest.raises(FMICallException):
            s.set("supply_current_a", bad)
        assert "supply_current_a" in s.messages[-1][1] and "invalid" in s.messages[-1][1], s.messages[-1]
    assert s.get(["supply_current_a"]) == [0.0]
    with pytest.raises(FMICallException):
        s.set("mass_g", 1.0)
    assert "fixed parameter" in s.messages[-1][1]
    # A force that would push the load, or beyond the largest load (1e200 N
    # stepped with the actuator reported slack): refused when set, not stored.
    for bad in [-10.0, 1e200]:
        with pytest.raises(FMICallException):
            s.set("external_force_n", bad)
        assert "external_force_n" in s.messages[-1][1] and "at most 1e6 N" in s.messages[-1][1]
        assert s.get(["external_force_n"]) == [0.0]
    # A communication step beyond the longest run (1e10 steps) is refused
    # (h = 1e308 stepped for ever).
    with pytest.raises(FMICallException):
        s.step(0.0, 1e308)
    assert "h_s = 1e308" in s.messages[-1][1], s.messages[-1]
    # The instance is still usable.
    s.set("external_force_n", 0.0)
    rows = run(s, outputs("single"))
    s.free()
    compare(rows, native("single"), outputs("single"), "after the errors")


@pytest.mark.parametrize("version", ["3", "2"])
def test_a_fiber_beyond_the_model_reaches_fmpys_logger_as_a_warning(fmus, version):
    # 60 A is 5 A in each of the 12 fibers: from 80 C they gain
    # 2120*25/2*(1 - e^(-2 t)) C (Eq. 3.2), past 400 C after about 6 ms.
    # The FMU logs fmiWarning (1) once, at the first communication point
    # whose temperature FMPy reads above 400 C, and every step is fmiOK.
    s = Slave(fmus[("single", version)])
    s.init()
    temps = []
    for k in range(20):
        s.set("supply_current_a", 60.0)
        s.step(k * H, H)  # raises on anything but fmiOK or fmiWarning
        temps.append(s.get(["temperature_c"])[0])
    s.free()
    warnings = [m for st, m in s.messages if st == 1]
    assert len(warnings) == 1, s.messages
    first_hot = next(k for k, t in enumerate(temps) if t > 400.0)
    # The hand estimate: 80 + 26500 (1 - e^(-2 t)) = 400 C at t = 6.08 ms, so
    # the step ending at 7 ms (index 6); the loose bounds only guard the
    # premise: what is checked is that the message names that step's time.
    assert 3 <= first_hot <= 8, temps
    assert f"at t = {(first_hot + 1) * H:g} s" in warnings[0], (warnings[0], temps)
    assert "above 400 C" in warnings[0]
