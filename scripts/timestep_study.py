#!/usr/bin/env python
"""Timestep / solver study: the largest timestep whose chapter-8 metrics stay within 3 %
of a reference run at a quarter of that timestep (issue 8).

For every candidate setting (timestep dt, contact time constant, control period, solver
options) the flat crawl is run twice, at dt and at dt / 4, with everything else equal,
so the difference measured is the time-discretisation error alone. A setting passes when
every continuous chapter-8 metric is within ``--tolerance`` (3 %) of its reference, the
integer metrics (strides, max legs lifted, max segments contracting) and ``detached`` are
equal, and neither run diverged.

Usage::

    .venv/bin/python scripts/timestep_study.py [--duration 40] [--workers 2]
        [--json out/timestep_study.json] [--markdown out/timestep_study.md]

The markdown table is what docs/performance.md quotes. Crawls are deterministic, so the
table is reproducible; only the wall times in it depend on the machine.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import json
import multiprocessing
import pathlib
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

# Relative-tolerance metrics (continuous chapter-8 measures) and exact ones.
RELATIVE = ("stride_length_m", "stride_duration_s", "stride_period_s", "velocity_m_s",
            "distance_m", "stance_length_m", "min_swing_length_m", "length_change",
            "stance_time_s", "swing_time_s", "step_time_s", "duty_factor", "area_change",
            "cable_force_change")
EXACT = ("strides", "max_legs_lifted", "max_segments_contracting", "detached")

# Candidates: (label, overrides). Contact / constraint time constant ~2-4 x dt
# (MUJOCO_NOTES.md); the control period must be a multiple of dt and dt / 4.
CANDIDATES = [
    ("dt 0.5 ms (old default)", {"sim.timestep_s": 5e-4, "sim.contact_timeconst_s": 1e-3,
                                 "sim.control_period_s": 2.5e-3}),
    ("dt 1 ms", {"sim.timestep_s": 1e-3, "sim.contact_timeconst_s": 2e-3,
                 "sim.control_period_s": 5e-3}),
    ("dt 1 ms, control 10 ms", {"sim.timestep_s": 1e-3, "sim.contact_timeconst_s": 2e-3,
                                "sim.control_period_s": 1e-2}),
    ("dt 0.5 ms, control 10 ms", {"sim.timestep_s": 5e-4, "sim.contact_timeconst_s": 1e-3,
                                  "sim.control_period_s": 1e-2}),
    ("dt 1 ms, contact 4 ms", {"sim.timestep_s": 1e-3, "sim.contact_timeconst_s": 4e-3,
                               "sim.control_period_s": 5e-3}),
    ("dt 1 ms, implicit", {"sim.timestep_s": 1e-3, "sim.contact_timeconst_s": 2e-3,
                           "sim.control_period_s": 5e-3, "sim.integrator": "implicit"}),
    ("dt 1.25 ms", {"sim.timestep_s": 1.25e-3, "sim.contact_timeconst_s": 2.5e-3,
                    "sim.control_period_s": 5e-3}),
    ("dt 1.25 ms, contact 4 ms", {"sim.timestep_s": 1.25e-3, "sim.contact_timeconst_s": 4e-3,
                                  "sim.control_period_s": 5e-3}),
    ("dt 1.667 ms", {"sim.timestep_s": 5e-3 / 3, "sim.contact_timeconst_s": 5e-3,
                     "sim.control_period_s": 5e-3}),
    ("dt 2.5 ms", {"sim.timestep_s": 2.5e-3, "sim.contact_timeconst_s": 8e-3,
                   "sim.control_period_s": 5e-3}),
]


def _crawl(args):
    overrides, duration_s = args
    import caterpillar_mj as cm

    cfg = cm.load_config(overrides=overrides)
    t0 = time.perf_counter()
    result = cm.crawl("flat", duration_s, cfg)
    wall = time.perf_counter() - t0
    m = {k: result.metrics[k] for k in RELATIVE + EXACT}
    return {"metrics": m, "failed": result.trajectory.failed, "error": result.trajectory.error,
            "wall_s": wall, "rtf": duration_s / wall}


def compare(run: dict, ref: dict, tolerance: float) -> tuple[bool, float, str]:
    """(passes, worst relative error, worst metric) of ``run`` against ``ref``."""
    if run["failed"] or ref["failed"]:
        return False, float("inf"), "diverged"
    worst, which = 0.0, ""
    for k in RELATIVE:
        a, b = run["metrics"][k], ref["metrics"][k]
        if a is None or b is None or a != a or b != b:
            return False, float("inf"), k
        err = abs(a / b - 1.0) if b != 0 else abs(a)
        if err > worst:
            worst, which = err, k
    exact = all(run["metrics"][k] == ref["metrics"][k] for k in EXACT)
    ok = worst <= tolerance and exact
    if not exact:
        which = "+".join(k for k in EXACT if run["metrics"][k] != ref["metrics"][k]) or which
    return ok, worst, which


def study(candidates, duration_s: float, workers: int, tolerance: float) -> list[dict]:
    jobs = []
    for label, ov in candidates:
        ref = dict(ov)
        ref["sim.timestep_s"] = ov["sim.timestep_s"] / 4
        jobs.append((ov, duration_s))
        jobs.append((ref, duration_s))
    ctx = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(workers, mp_context=ctx) as pool:
        results = list(pool.map(_crawl, jobs))
    rows = []
    for k, (label, ov) in enumerate(candidates):
        run, ref = results[2 * k], results[2 * k + 1]
        ok, worst, which = compare(run, ref, tolerance)
        rows.append({"label": label, "overrides": ov, "run": run, "reference": ref,
                     "passes": ok, "worst_error": worst, "worst_metric": which})
    return rows


def markdown(rows: list[dict], tolerance: float, duration_s: float) -> str:
    head = ("| setting | dt (ms) | contact tc (ms) | control (ms) | worst metric error vs dt/4 "
            "| worst metric | strides | stride length (mm) | velocity (mm/s) | passes |")
    lines = [f"Flat crawl of {duration_s:g} s, metrics after the settle time, each setting against "
             f"a reference at dt/4 with the same other settings; pass = every continuous metric "
             f"within {tolerance:.0%}, integer metrics equal.", "", head,
             "|" + "---|" * 10]
    for r in rows:
        ov, m = r["overrides"], r["run"]["metrics"]
        err = "diverged" if r["worst_error"] == float("inf") else f"{100 * r['worst_error']:.2f} %"
        stride = m["stride_length_m"]
        vel = m["velocity_m_s"]
        lines.append(
            f"| {r['label']} | {ov['sim.timestep_s'] * 1e3:.3g} | "
            f"{ov['sim.contact_timeconst_s'] * 1e3:.3g} | {ov['sim.control_period_s'] * 1e3:.3g} | "
            f"{err} | {r['worst_metric']} | {m['strides']} | "
            f"{(stride or float('nan')) * 1e3:.3f} | {(vel or float('nan')) * 1e3:.3f} | "
            f"{'yes' if r['passes'] else 'no'} |")
    return "\n".join(lines)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--duration", type=float, default=40.0, help="simulated seconds per crawl")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--tolerance", type=float, default=0.03)
    p.add_argument("--only", nargs="*", help="labels (substrings) of candidates to run")
    p.add_argument("--json", type=pathlib.Path)
    p.add_argument("--markdown", type=pathlib.Path)
    args = p.parse_args(argv)
    cands = CANDIDATES
    if args.only:
        cands = [c for c in CANDIDATES if any(s in c[0] for s in args.only)]
    rows = study(cands, args.duration, args.workers, args.tolerance)
    md = markdown(rows, args.tolerance, args.duration)
    print(md)
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(rows, indent=1, default=str) + "\n")
    if args.markdown:
        args.markdown.parent.mkdir(parents=True, exist_ok=True)
        args.markdown.write_text(md + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
