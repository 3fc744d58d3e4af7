#!/usr/bin/env python
"""Timestep / solver study: the largest timestep whose chapter-8 metrics stay within 3 %
of a reference run at a quarter of that timestep (docs/performance.md).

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
# (docs/mujoco_notes.md); the control period must be a multiple of dt and dt / 4.
CANDIDATES = [  # contact / constraint time constant 2 x dt (the minimum MuJoCo allows)
    ("dt 0.5 ms, control 2.5 ms (old default)", {"sim.timestep_s": 5e-4, "sim.contact_timeconst_s": 1e-3,
                                                "sim.control_period_s": 2.5e-3}),
    ("dt 1 ms", {"sim.timestep_s": 1e-3, "sim.contact_timeconst_s": 2e-3,
                 "sim.control_period_s": 1e-2}),
    ("dt 1.25 ms, control 5 ms", {"sim.timestep_s": 1.25e-3, "sim.contact_timeconst_s": 2.5e-3,
                                  "sim.control_period_s": 5e-3}),
    ("dt 1.25 ms (new default)", {"sim.timestep_s": 1.25e-3, "sim.contact_timeconst_s": 2.5e-3,
                                  "sim.control_period_s": 1e-2}),
    ("dt 1.25 ms, implicit", {"sim.timestep_s": 1.25e-3, "sim.contact_timeconst_s": 2.5e-3,
                              "sim.control_period_s": 1e-2, "sim.integrator": "implicit"}),
    ("dt 1.67 ms", {"sim.timestep_s": 1e-2 / 6, "sim.contact_timeconst_s": 1e-2 / 3,
                    "sim.control_period_s": 1e-2}),
    ("dt 2.5 ms", {"sim.timestep_s": 2.5e-3, "sim.contact_timeconst_s": 5e-3,
                   "sim.control_period_s": 1e-2}),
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


#: A peak deviation normalised by the resting force (max |T - T0| / T0 of the H3 cables): a
#: small difference of large numbers, so it is compared in points of the resting force
#: (|a - b| <= tolerance), not relative to itself (see docs/performance.md).
POINTS = ("cable_force_change",)


def compare(run: dict, ref: dict, tolerance: float) -> tuple[bool, float, str, float]:
    """(passes, worst relative error, its metric, H3 cable force change difference in
    points of the resting force) of ``run`` against ``ref``."""
    inf = float("inf")
    if run["failed"] or ref["failed"]:
        return False, inf, "diverged", inf
    worst, which = 0.0, ""
    for k in RELATIVE:
        a, b = run["metrics"][k], ref["metrics"][k]
        if a is None or b is None or a != a or b != b:
            return False, inf, k, inf
        if k in POINTS:
            continue
        err = abs(a / b - 1.0) if b != 0 else abs(a)
        if err > worst:
            worst, which = err, k
    points = max(abs(run["metrics"][k] - ref["metrics"][k]) for k in POINTS)
    exact = all(run["metrics"][k] == ref["metrics"][k] for k in EXACT)
    ok = worst <= tolerance and points <= tolerance and exact
    if not exact:
        which = "+".join(k for k in EXACT if run["metrics"][k] != ref["metrics"][k]) or which
    return ok, worst, which, points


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
        ok, worst, which, points = compare(run, ref, tolerance)
        rows.append({"label": label, "overrides": ov, "run": run, "reference": ref,
                     "passes": ok, "worst_error": worst, "worst_metric": which,
                     "cable_force_points": points})
    return rows


def markdown(rows: list[dict], tolerance: float, duration_s: float) -> str:
    head = ("| setting | dt (ms) | contact tc (ms) | control (ms) | worst relative error vs dt/4 "
            "| its metric | H3 cable force change vs dt/4 | strides | stride length (mm) "
            "| velocity (mm/s) | RTF | passes |")
    lines = [f"Flat crawl of {duration_s:g} s (callback backend), metrics after the settle time, "
             f"each setting against a reference at dt/4 with the same other settings; pass = "
             f"every continuous metric within {tolerance:.0%} relative (the H3 cable force "
             f"change within {100 * tolerance:g} points of the resting force), integer metrics "
             f"and `detached` equal. RTF: this run's real-time factor, 2 crawls in parallel.",
             "", head, "|" + "---|" * 12]
    for r in rows:
        ov, m = r["overrides"], r["run"]["metrics"]
        err = "diverged" if r["worst_error"] == float("inf") else f"{100 * r['worst_error']:.2f} %"
        stride = m["stride_length_m"]
        vel = m["velocity_m_s"]
        cfc, cfc_ref = m["cable_force_change"], r["reference"]["metrics"]["cable_force_change"]
        cfc_s = ("-" if r["cable_force_points"] == float("inf") else
                 f"{100 * cfc:.1f} vs {100 * cfc_ref:.1f} % ({100 * r['cable_force_points']:.1f} points)")
        lines.append(
            f"| {r['label']} | {ov['sim.timestep_s'] * 1e3:.3g} | "
            f"{ov['sim.contact_timeconst_s'] * 1e3:.3g} | {ov['sim.control_period_s'] * 1e3:.3g} | "
            f"{err} | {r['worst_metric']} | {cfc_s} | {m['strides']} | "
            f"{(stride or float('nan')) * 1e3:.3f} | {(vel or float('nan')) * 1e3:.3f} | "
            f"{r['run']['rtf']:.1f} | {'yes' if r['passes'] else 'no'} |")
    return "\n".join(lines)


SOLVER_VARIANTS = [   # (label, MjOption changes) on the default model
    ("Newton, dense (default)", {}),
    ("tolerance 1e-4", {"tolerance": 1e-4}),
    ("iterations 3", {"iterations": 3}),
    ("ls_iterations 3", {"ls_iterations": 3}),
    ("CG", {"solver": "mjSOL_CG"}),
    ("PGS", {"solver": "mjSOL_PGS"}),
    ("sparse Jacobian", {"jacobian": 1}),
    ("no warm start", {"disableflags": "mjDSBL_WARMSTART"}),
]


def solver_speeds(duration_s: float = 6.0, repeats: int = 5) -> list[tuple[str, float, float]]:
    """(label, RTF, ratio to the default) of bare stepping the default crawl's states with
    each solver variant (caterpillar_mj.bench's replay of the crawl, interleaved, medians)."""
    import copy
    import statistics

    import mujoco

    import caterpillar_mj as cm
    from caterpillar_mj.bench import _bare_rtf, _tick_states

    model, states, spc = _tick_states(cm.load_config(), duration_s)
    models = []
    for _, changes in SOLVER_VARIANTS:
        m = copy.deepcopy(model)
        for key, value in changes.items():
            if key == "solver":
                value = getattr(mujoco.mjtSolver, value)
            elif key == "disableflags":
                value = int(getattr(mujoco.mjtDisableBit, value))
            setattr(m.opt, key, value)
        models.append(m)
    rtf = [[] for _ in models]
    for _ in range(repeats):
        for k, m in enumerate(models):
            rtf[k].append(_bare_rtf(m, states, spc))
    med = [statistics.median(r) for r in rtf]
    return [(label, med[k], med[k] / med[0]) for k, (label, _) in enumerate(SOLVER_VARIANTS)]


def solver_markdown(rows) -> str:
    lines = ["| solver setting | bare RTF | vs default |", "|---|---|---|"]
    lines += [f"| {label} | {rtf:.1f}x | {ratio:.2f} |" for label, rtf, ratio in rows]
    return "\n".join(lines)


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--duration", type=float, default=40.0, help="simulated seconds per crawl")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--tolerance", type=float, default=0.03)
    p.add_argument("--only", nargs="*", help="labels (substrings) of candidates to run")
    p.add_argument("--json", type=pathlib.Path)
    p.add_argument("--markdown", type=pathlib.Path)
    p.add_argument("--solver", action="store_true",
                   help="also time solver variants on the default model (bare stepping)")
    args = p.parse_args(argv)
    cands = CANDIDATES
    if args.only:
        cands = [c for c in CANDIDATES if any(s in c[0] for s in args.only)]
    rows = study(cands, args.duration, args.workers, args.tolerance)
    md = markdown(rows, args.tolerance, args.duration)
    if args.solver:
        md += "\n\n" + solver_markdown(solver_speeds())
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
