"""smact: simulator and design tool for shape-memory-alloy (SMA) actuators.

The physics and every command run in Rust (the extension ``smact._smact``);
this package adds what is Python's own: the bending actuator's tables and a
frequency response as numpy arrays, and sweeps on threads or a Dask cluster.

Units are in every argument and key name: mm, N, MPa, s, A, degC; strains
are fractions (0.04, not 4 %).

>>> import smact, numpy as np
>>> fiber = smact.Fiber("thesis-niti")
>>> out = fiber.heat(current_a=1.1, dt_s=1e-3, steps=50)
>>> bool(out["temperature_c"][-1] > 97.5)   # past Af after 50 ms (thesis Fig. 3.2)
True

Errors are ``ValueError`` with the message the CLI prints (the field, the
value and what is allowed), or ``TypeError`` in the same form for a value of
the wrong type (None, a bool or a str where a number belongs). Results beyond
the model (a fiber above 400 C, a stress beyond the one-cycle limit) raise a
``UserWarning`` whose message starts with the CLI's warning code.
"""

from __future__ import annotations

from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Union
import os

import numpy as np

from ._smact import (  # noqa: F401  (re-exported)
    Actuator,
    Batch,
    Fiber,
    Material,
    Simulator,
    State,
    __version__,
    _number,
    _scenario_toml,
    actuators,
    materials,
    study,
)

__all__ = [
    "Actuator",
    "Batch",
    "Bend",
    "Fiber",
    "Material",
    "Simulator",
    "State",
    "actuators",
    "columns",
    "frequency_response",
    "materials",
    "study",
    "sweep",
    "__version__",
]


def columns(rows: Sequence[Mapping[str, Any]]) -> Dict[str, Any]:
    """A study table (a list of row dicts) as a dict of columns: numeric
    columns as float64 numpy arrays (a missing value is NaN), the others
    (labels) as lists."""
    if not rows:
        return {}
    out: Dict[str, Any] = {}
    for key in rows[0]:
        values = [r.get(key) for r in rows]
        if all(v is None or (isinstance(v, (int, float)) and not isinstance(v, bool)) for v in values):
            out[key] = np.array([np.nan if v is None else float(v) for v in values], dtype=np.float64)
        else:
            out[key] = values
    return out


class Bend:
    """The bending actuator (thesis Chapter 5): poses, fiber strains and
    statics, through the ``smact bend`` command's study.

    >>> b = Bend.preset("thesis-bending")
    >>> pose = b.pose(axis_deg=30.0, angle_deg=20.0)
    >>> sorted(pose)[:2]
    ['disks', 'fibers']
    """

    def __init__(self, words: List[str]):
        self._words = words

    @staticmethod
    def preset(name: str) -> "Bend":
        """A built-in bending actuator by name (``smact bend --preset NAME``)."""
        b = Bend(["--preset", name])
        b.config()  # validates the name now, not at the first pose
        return b

    @staticmethod
    def from_toml(path: Union[str, os.PathLike]) -> "Bend":
        """A bending actuator from its TOML configuration file."""
        b = Bend([os.fspath(path)])
        b.config()
        return b

    def config(self) -> Dict[str, Any]:
        """The configuration (every field, defaults filled in) as a dict."""
        return study("bend", *self._words, print_config=True)

    def pose(self, axis_deg: float, angle_deg: float, **options: Any) -> Dict[str, Any]:
        """The pose bent by ``angle_deg`` about the axis at ``axis_deg``:
        ``disks`` (positions and frames, mm) and ``fibers`` (length and
        strain of each) as dicts of numpy arrays, ``summary`` (tip position,
        total angle...) and ``warnings`` (strains beyond the limits).
        Both angles are required numbers (None is refused, not the
        default axis ``study()`` would take for a missing option)."""
        axis = _number("axis_deg", axis_deg)
        angle = _number("angle_deg", angle_deg)
        s = study("bend", *self._words, axis_deg=axis, angle_deg=angle, **options)
        return _with_columns(s)

    def statics(self, heat: Mapping[str, float], **options: Any) -> Dict[str, Any]:
        """The equilibrium pose when the named fibers are heated to the given
        temperatures (degC), e.g. ``heat={"A1": 150}``, against the
        backbone's stiffness (docs/MODEL-bend.md). A fiber's name is a str
        without ``=`` or ``,`` (the separators of ``--heat A1=150,B1=90``,
        which a name would split), its temperature a number."""
        if not heat:
            raise ValueError("heat: name at least one fiber and its temperature, e.g. {'A1': 150}")
        parts = []
        for name, t in heat.items():
            if not isinstance(name, str):
                raise TypeError(f"heat: the key {name!r} is invalid: a fiber's name must be a str")
            if "=" in name or "," in name or not name.strip():
                raise ValueError(
                    f"heat: the fiber name {name!r} is invalid: must be a fiber's name "
                    "(no '=' or ',', not empty), e.g. {'A1': 150}"
                )
            parts.append(f"{name}={_number(f'heat[{name!r}]', t)!r}")
        spec = ",".join(parts)
        s = study("bend", *self._words, heat=spec, **options)
        return _with_columns(s)

    def reach(self, **options: Any) -> Dict[str, Any]:
        """The largest bend in every direction within the strain limits."""
        return _with_columns(study("bend", *self._words, reach=True, **options))

    def __repr__(self) -> str:
        return f"Bend({' '.join(self._words)!r})"


def _with_columns(s: Dict[str, Any]) -> Dict[str, Any]:
    out = {name: columns(rows) for name, rows in s["tables"].items()}
    out["summary"] = s["summary"]
    out["warnings"] = s["warnings"]
    return out


def _scenario_text(scenario: Union[str, os.PathLike, Mapping[str, Any]]) -> tuple:
    """(TOML text, base directory) of a scenario given as a path or a dict."""
    if isinstance(scenario, Mapping):
        return _scenario_toml(dict(scenario)), "."
    path = os.fspath(scenario)
    with open(path, encoding="utf-8") as f:
        return f.read(), os.path.dirname(os.path.abspath(path))


def _run_one(text: str, base_dir: str, key: str, value: Any) -> Dict[str, Any]:
    """One run of a sweep (module level, so that Dask can ship it)."""
    out = Simulator.from_toml_str(text, {key: value}, base_dir).run()
    out[key] = value
    return out


def sweep(
    scenario: Union[str, os.PathLike, Mapping[str, Any]],
    key: str,
    values: Iterable[Any],
    client: Optional[Any] = None,
    max_workers: Optional[int] = None,
) -> List[Dict[str, Any]]:
    """Runs ``scenario`` once per value of the field ``key`` (a dotted
    scenario key, e.g. ``"input.amplitude_a"``) and returns the runs'
    results (the dicts of ``Simulator.run``, each with ``key`` added), in
    the order of ``values``.

    Locally (``client=None``) the runs go to a thread pool (the simulation
    releases the GIL). With a Dask ``distributed.Client`` they go to the
    cluster's workers (which need smact installed); the results are the
    same numbers, bit for bit, as the local run's.
    """
    text, base_dir = _scenario_text(scenario)
    values = list(values)
    # Every run's simulator, built here: a bad key or value is refused before
    # anything runs or is shipped; the local runs use these, a cluster's
    # workers rebuild them from the text.
    sims = [Simulator.from_toml_str(text, {key: v}, base_dir) for v in values]
    if client is None:
        from concurrent.futures import ThreadPoolExecutor

        def run(sim_value):
            out = sim_value[0].run()
            out[key] = sim_value[1]
            return out

        with ThreadPoolExecutor(max_workers=max_workers) as pool:
            return list(pool.map(run, zip(sims, values)))
    n = len(values)
    futures = client.map(_run_one, [text] * n, [base_dir] * n, [key] * n, values, pure=False)
    return client.gather(futures)


def _toml_value(name: str, v: Any) -> str:
    """A Python value as the TOML text of a ``--set KEY=VALUE``."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        import json

        return json.dumps(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(name, x) for x in v) + "]"
    if isinstance(v, int):
        return str(v)
    return repr(_number(name, v))


def frequency_response(
    scenario: Union[str, os.PathLike],
    overrides: Optional[Mapping[str, Any]] = None,
    check_step: bool = False,
) -> Dict[str, Any]:
    """The frequency response of the scenario file's ``[frequency_response]``
    table (``smact simulate SCENARIO``; docs/MODEL-sim.md, "Frequency
    response"): open loop for a PWM input, closed loop for a controller
    tracking a sine set point. ``overrides`` are ``--set`` fields
    (``{"frequency_response.points": 25, "input.duty": 0.3}``).

    Returns the table's columns as float64 numpy arrays, one value per
    frequency (``frequency_hz``, ``stroke_pp_mm``, ``stroke_amplitude_mm``,
    ``stroke_phase_deg``, ``temperature_max_c``, ..., closed loop also
    ``tracking_gain``), with ``summary`` (``bandwidth_hz``,
    ``max_frequency_hz``, ...), ``warnings`` and, with ``check_step``, the
    ``step_check`` rows (the whole response again at half the step). With a
    ``[monte_carlo]`` table in the scenario, also ``monte_carlo_summary``
    (the rows of each summary figure's distribution) and ``bands`` (the
    5/50/95 % stroke at each frequency, numpy columns).

    >>> fr = frequency_response("examples/straight-wire-frequency-response.toml",
    ...                         {"frequency_response.points": 4})  # doctest: +SKIP
    >>> fr["frequency_hz"]                                        # doctest: +SKIP
    array([ 0.01,  0.1 ,  1.  , 10.  ])
    """
    words: List[str] = [os.fspath(scenario)]
    for key, value in (overrides or {}).items():
        if not isinstance(key, str):
            raise TypeError(f"overrides: the key {key!r} is invalid: must be a dotted field name (a str)")
        words += ["--set", f"{key}={_toml_value(key, value)}"]
    if check_step:
        words.append("--check-step")
    s = study("simulate", *words)
    if "frequency_response" not in s["tables"]:
        raise ValueError(
            f"scenario {os.fspath(scenario)} has no [frequency_response] table: add one "
            "(from_hz, to_hz, points; docs/MODEL-sim.md), or use Simulator.from_toml for one run"
        )
    out = columns(s["tables"]["frequency_response"])
    out["summary"] = s["summary"]
    out["warnings"] = s["warnings"]
    if check_step:
        out["step_check"] = s["tables"]["step_check"]
    if "monte_carlo_summary" in s["tables"]:
        out["monte_carlo_summary"] = s["tables"]["monte_carlo_summary"]
        out["bands"] = columns(s["tables"]["frequency_response_bands"])
    return out
