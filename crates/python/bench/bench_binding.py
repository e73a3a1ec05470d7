"""The binding's overhead, measured in one process (docs/PYTHON.md):

* `Actuator.force` on 10^6 strokes (numpy in, validation, numpy out) against
  the same `force_at` loop in plain Rust (`Actuator._force_rust_loop`);
* `Simulator.step` driven from a Python loop (the sample dict built every
  step), against the same loop calling a Python function that returns a
  dict of the same size (what any Python-level step costs at the least);
* `Batch.step` of 1000 lanes under a vectorised bang-bang policy (numpy),
  against the same lanes as 1000 `Simulator.step` calls per step.

Run:  python3 crates/python/bench/bench_binding.py   (with smact installed;
build it with `pip install ./crates/python` for release speed).
"""

import sys
import time
from pathlib import Path

import numpy as np

import smact


def best(f, repeat=5):
    t = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        t.append(time.perf_counter() - t0)
    return min(t)


def main():
    a = smact.Actuator.preset("thesis-prototype")
    n = 1_000_000
    x = np.linspace(0.0, 5.0, n)
    t_py = best(lambda: a.force(x, rm=0.0))
    t_rs = best(lambda: a._force_rust_loop(n, 5.0, 0.0))
    print(f"force, {n} strokes: binding {t_py*1e3:.1f} ms, Rust loop {t_rs*1e3:.1f} ms, ratio {t_py/t_rs:.2f}")

    scen = Path(__file__).resolve().parents[3] / "examples" / "constant-force-step.toml"
    sim = smact.Simulator.from_toml(scen)
    steps = 200_000

    def drive():
        sim.reset()
        i = 0.0
        for _ in range(steps):
            out = sim.step(i)
            i = 8.0 if out["contraction_mm"] < 1.0 else 0.0

    keys = list(sim.sample())

    def fake_step(i, _k=keys):
        return dict.fromkeys(_k, 0.5)

    def drive_ref():
        i = 0.0
        for _ in range(steps):
            out = fake_step(i)
            i = 8.0 if out["contraction_mm"] < 1.0 else 0.0

    t_step = best(drive, 3)
    t_ref = best(drive_ref, 3)
    print(
        f"step from Python with a bang-bang policy: {steps/t_step/1e6:.2f} M steps/s "
        f"(pure-Python step returning a {len(keys)}-key dict: {steps/t_ref/1e6:.2f} M/s; ratio {t_step/t_ref:.2f})"
    )

    lanes, bsteps = 1000, 300
    force = np.linspace(2.0, 4.0, lanes)
    batch = smact.Batch.from_toml(scen, per_lane={"load.force_n": force})
    sims = [smact.Simulator.from_toml(scen, {"load.force_n": f}) for f in force]

    def drive_batch():
        batch.reset()
        i = np.zeros(lanes)
        for _ in range(bsteps):
            out = batch.step(i)
            i = np.where(out["contraction_mm"] < 1.0, 8.0, 0.0)

    def drive_loop():
        for s in sims:
            s.reset()
        i = [0.0] * lanes
        for _ in range(bsteps):
            i = [8.0 if s.step(c)["contraction_mm"] < 1.0 else 0.0 for s, c in zip(sims, i)]

    t_batch = best(drive_batch, 3)
    t_loop = best(drive_loop, 3)
    n_as = lanes * bsteps
    print(
        f"{lanes} lanes x {bsteps} steps: Batch.step {n_as/t_batch/1e6:.2f} M actuator-steps/s, "
        f"a Simulator.step per lane {n_as/t_loop/1e6:.2f} M/s (ratio {t_loop/t_batch:.1f})"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
