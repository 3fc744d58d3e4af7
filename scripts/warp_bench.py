"""Measure the MJWarp engine: kernel compile time (cold and warm cache) and ms per step.

Needs the optional dependency (``pip install 'caterpillar-mj[warp]'``). The numbers are
those of docs/performance.md, section "MJWarp engine". Usage::

    python scripts/warp_bench.py [--device cpu] [--nworld 1 2 8 64] [--steps 200] [--json out.json]

* **cold**: a fresh, empty Warp kernel cache (a temporary directory, in a subprocess), so
  every kernel is generated and compiled, as on a clean CI machine: seconds from
  ``WarpEngine(...)`` to the end of its first ``step``.
* **warm**: the same in a subprocess with the default cache already filled.
* **ms/step**: from a crawling state (2 s of the native-backend crawl), ``step(None, steps)``
  with the controls held, after one warm-up call; the median of 3 repeats, each followed by
  the same ``steps`` of the same worlds on ``mujoco.batch`` with one thread (the C reference).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

_FIRST_STEP = r"""
import time, sys
t0 = time.perf_counter()
from caterpillar_mj.engines.warp import WarpEngine
from caterpillar_mj.simulation import Simulation
from caterpillar_mj.config import load_config
sim = Simulation(load_config("caterpillar").replace(**{"controller.backend": "native"}))
t1 = time.perf_counter()
engine = WarpEngine(sim.model, 2, device=sys.argv[1], data=sim.data)
engine.step(None, 1)
print(time.perf_counter() - t1)
"""


def first_step_s(device: str, cache_dir: str | None) -> float:
    """Seconds from ``WarpEngine(...)`` to the end of the first step, in a fresh process."""
    env = dict(os.environ)
    if cache_dir is not None:
        env["WARP_CACHE_PATH"] = cache_dir
    out = subprocess.run([sys.executable, "-c", _FIRST_STEP, device], env=env, check=True,
                         capture_output=True, text=True).stdout
    return float(out.strip().splitlines()[-1])


def ms_per_step(device: str, nworlds: list[int], steps: int,
                repeats: int = 3) -> tuple[dict[int, float], dict[int, float]]:
    """Median wall ms per step of ``nworld`` worlds from a crawling state: MJWarp, and
    ``mujoco.batch`` on one thread (the C reference), interleaved repeat by repeat."""
    from caterpillar_mj.config import load_config
    from caterpillar_mj.engines import MujocoBatchEngine
    from caterpillar_mj.engines.warp import WarpEngine
    from caterpillar_mj.simulation import Simulation

    sim = Simulation(load_config("caterpillar").replace(**{"controller.backend": "native"}))
    sim.run(2.0)
    warp_ms, c_ms = {}, {}
    for n in nworlds:
        engine = WarpEngine(sim.model, n, device=device, data=sim.data)
        c_engine = MujocoBatchEngine(sim.model, n, nthread=1)
        for name in ("time", "qpos", "qvel", "act", "ctrl", "mocap_pos", "eq_active"):
            c_engine.field(name)[:] = engine.field(name)
        engine.step(None, 1)
        c_engine.step(None, 1)
        times, c_times = [], []
        for _ in range(repeats):
            t = time.perf_counter()
            engine.step(None, steps)
            times.append((time.perf_counter() - t) / steps * 1e3)
            t = time.perf_counter()
            c_engine.step(None, steps)
            c_times.append((time.perf_counter() - t) / steps * 1e3)
        warp_ms[n] = sorted(times)[len(times) // 2]
        c_ms[n] = sorted(c_times)[len(c_times) // 2]
    return warp_ms, c_ms


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--device", default="cpu")
    parser.add_argument("--nworld", type=int, nargs="+", default=[1, 2, 8, 64])
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--skip-cold", action="store_true")
    parser.add_argument("--json")
    args = parser.parse_args(argv)
    report: dict = {"device": args.device}
    if not args.skip_cold:
        with tempfile.TemporaryDirectory() as cache:
            report["cold_first_step_s"] = first_step_s(args.device, cache)
    report["warm_first_step_s"] = first_step_s(args.device, None)
    warp_ms, c_ms = ms_per_step(args.device, args.nworld, args.steps)
    report["ms_per_step"] = warp_ms
    report["world_steps_per_s"] = {n: n * 1e3 / ms for n, ms in warp_ms.items()}
    report["c_1thread_ms_per_step"] = c_ms
    report["warp_over_c_time"] = {n: warp_ms[n] / c_ms[n] for n in warp_ms}
    text = json.dumps(report, indent=2)
    print(text)
    if args.json:
        with open(args.json, "w") as fh:
            fh.write(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
