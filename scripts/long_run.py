#!/usr/bin/env python
"""Long-run benchmark: a long flat crawl stays steady and memory stays flat.

Runs, each in its own process (so that its peak RSS is its own):

* a ``--duration`` (default 600 s) flat crawl recorded at the default ``sim.record_period_s``:
  every stride length (L0 touchdown to touchdown along the surface) relative to the first
  steady stride (the first after ``sim.settle_time_s``), and every segment's stance length
  (mean strut length between two swings) stride by stride, relative to its first stance;
* the same crawl for ``--short`` (default 60 s) recorded every ``--record-period`` (default
  1 s), and for ``--duration`` recorded as many times (every 10 s by default): peak RSS of
  each. A recorded sample costs memory (~8 KB at the peak, raw buffers plus the assembled
  arrays), so decimation is what keeps a long run's memory flat; what remains grows with
  the duration is the gait-event list and the CPG step log (~1 KB per simulated second).

Criteria: stride lengths within 10 % of the first steady stride, stance lengths within 5 %,
peak RSS of the long decimated run within 5 % of the short one. Prints the numbers and
writes them as JSON (``--json``, default ``out/long_run.json``). Exit status 1 if a
criterion fails.

    .venv/bin/python scripts/long_run.py [--duration 600] [--short 60] [--json out/long_run.json]
"""

from __future__ import annotations

import argparse
import json
import pathlib
import resource
import subprocess
import sys
import time

STRIDE_TOLERANCE = 0.10
STANCE_TOLERANCE = 0.05
RSS_TOLERANCE = 0.05


def stride_stability(traj, terrain, settle_s: float) -> dict:
    """Stride lengths and per-segment stance lengths, stride by stride, after ``settle_s``.

    Returns:
        ``{"stride_lengths_m", "stride_rel_min", "stride_rel_max", "stance_lengths_m"
        (per segment, per stance), "stance_rel_spread" (per segment: max |x / first - 1|),
        "stance_rel_max"}``; relative values are ratios to the first steady stride / stance.
    """
    import numpy as np

    from caterpillar_mj.metrics import compute_metrics, swing_windows

    metrics, _ = compute_metrics(traj, terrain, settle_s=settle_s)
    strides = np.asarray(metrics["stride_lengths_m"], dtype=float)
    rel = strides / strides[0] if strides.size else strides
    t = traj.time_s
    stances, spreads = [], []
    for i in range(1, traj.n_segments + 1):
        windows = swing_windows(traj, i, settle_s)
        length = traj.strut_length_m[:, i - 1]
        per = []
        for (_, end), (start, _) in zip(windows[:-1], windows[1:]):
            m = (t > end) & (t < start)
            if m.any():
                per.append(float(length[m].mean()))
        stances.append(per)
        spreads.append(float(np.max(np.abs(np.asarray(per) / per[0] - 1.0))) if per else float("nan"))
    return {
        "strides": int(strides.size),
        "stride_lengths_m": strides.tolist(),
        "first_steady_stride_m": float(strides[0]) if strides.size else float("nan"),
        "stride_rel_min": float(rel.min()) if rel.size else float("nan"),
        "stride_rel_max": float(rel.max()) if rel.size else float("nan"),
        "stance_lengths_m": stances,
        "stance_rel_spread": spreads,
        "stance_rel_max": float(np.nanmax(spreads)) if spreads else float("nan"),
    }


def child(duration_s: float, record_period_s: float | None, analyse: bool) -> dict:
    """One crawl in this process; its numbers and this process's peak RSS."""
    import caterpillar_mj as cm
    from caterpillar_mj.terrain import parse_terrain

    overrides = {"sim.record_period_s": record_period_s} if record_period_s else {}
    config = cm.load_config(overrides=overrides)
    terrain = parse_terrain("flat")
    t0 = time.perf_counter()
    with cm.Simulation(config, terrain, seed=0) as sim:
        traj = sim.run(duration_s)
    wall = time.perf_counter() - t0
    out = {"duration_s": duration_s, "record_period_s": config.sim.record_period_s,
           "timestep_s": config.sim.timestep_s, "control_period_s": config.sim.control_period_s,
           "backend": config.controller.backend,
           "samples": int(len(traj.time_s)), "failed": traj.failed, "error": traj.error,
           "wall_s": wall, "real_time_factor": duration_s / wall,
           "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0}
    if analyse:
        out.update(stride_stability(traj, terrain, config.sim.settle_time_s))
    return out


def spawn(duration_s: float, record_period_s: float | None, analyse: bool) -> subprocess.Popen:
    cmd = [sys.executable, __file__, "--child", str(duration_s),
           "--record-period", str(record_period_s or 0), *(["--analyse"] if analyse else [])]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True)


def collect(proc: subprocess.Popen) -> dict:
    out, _ = proc.communicate()
    if proc.returncode != 0:
        raise SystemExit(f"long_run: a child run failed (exit {proc.returncode})")
    return json.loads(out.strip().splitlines()[-1])


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--duration", type=float, default=600.0, help="long crawl (s)")
    p.add_argument("--short", type=float, default=60.0, help="short crawl for the RSS comparison (s)")
    p.add_argument("--record-period", type=float, default=1.0,
                   help="decimated recording period of the RSS runs (s)")
    p.add_argument("--json", type=pathlib.Path, default=pathlib.Path("out/long_run.json"))
    p.add_argument("--jobs", type=int, default=2, help="runs at once")
    p.add_argument("--child", type=float, help=argparse.SUPPRESS)
    p.add_argument("--analyse", action="store_true", help=argparse.SUPPRESS)
    args = p.parse_args(argv)
    if args.child is not None:
        print(json.dumps(child(args.child, args.record_period or None, args.analyse)))
        return 0

    t0 = time.perf_counter()
    long_period = args.record_period * args.duration / args.short   # the same sample count
    jobs = [(args.duration, None, True), (args.short, args.record_period, False),
            (args.duration, long_period, False)]
    results, running = [None] * len(jobs), []
    for k, job in enumerate(jobs):
        running.append((k, spawn(*job)))
        while len(running) >= max(1, args.jobs) or (k == len(jobs) - 1 and running):
            idx, proc = running.pop(0)
            results[idx] = collect(proc)
    full, short, long = results

    stride_ok = (full["strides"] > 0 and full["stride_rel_min"] >= 1 - STRIDE_TOLERANCE
                 and full["stride_rel_max"] <= 1 + STRIDE_TOLERANCE)
    stance_ok = full["stance_rel_max"] <= STANCE_TOLERANCE
    rss_growth = long["peak_rss_mb"] / short["peak_rss_mb"] - 1.0
    rss_ok = rss_growth <= RSS_TOLERANCE
    report = {
        "duration_s": args.duration, "failed": full["failed"], "error": full["error"],
        "timestep_s": full["timestep_s"], "control_period_s": full["control_period_s"],
        "backend": full["backend"],
        "real_time_factor": full["real_time_factor"], "wall_s": full["wall_s"],
        "strides": full["strides"], "first_steady_stride_m": full["first_steady_stride_m"],
        "stride_rel_min": full["stride_rel_min"], "stride_rel_max": full["stride_rel_max"],
        "stride_tolerance": STRIDE_TOLERANCE, "stride_ok": stride_ok,
        "stance_rel_spread_per_segment": full["stance_rel_spread"],
        "stance_rel_max": full["stance_rel_max"], "stance_tolerance": STANCE_TOLERANCE,
        "stance_ok": stance_ok,
        "stride_lengths_m": full["stride_lengths_m"],
        "rss": {"short": {k: short[k] for k in ("duration_s", "record_period_s", "samples",
                                                "peak_rss_mb", "wall_s")},
                "long": {k: long[k] for k in ("duration_s", "record_period_s", "samples",
                                              "peak_rss_mb", "wall_s")},
                "full_recording_samples": full["samples"],
                "full_recording_long_peak_rss_mb": full["peak_rss_mb"],
                "growth": rss_growth, "tolerance": RSS_TOLERANCE, "ok": rss_ok},
        "total_wall_s": time.perf_counter() - t0,
        "ok": bool(stride_ok and stance_ok and rss_ok and not full["failed"]),
    }
    print(f"long run: {args.duration:g} s flat crawl, {full['strides']} steady strides, "
          f"real-time factor {full['real_time_factor']:.1f} (timestep {full['timestep_s'] * 1e3:g} ms, "
          f"control period {full['control_period_s'] * 1e3:g} ms, {full['backend']} backend)"
          + (f", FAILED: {full['error']}" if full["failed"] else ""))
    print(f"  stride length / first steady stride ({full['first_steady_stride_m'] * 1e3:.3f} mm): "
          f"min {full['stride_rel_min']:.4f}, max {full['stride_rel_max']:.4f} "
          f"(within {STRIDE_TOLERANCE:.0%}: {stride_ok})")
    print("  stance length spread per segment (max |x / first - 1|): "
          + ", ".join(f"H{i + 1} {v:.2%}" for i, v in enumerate(full["stance_rel_spread"]))
          + f" (within {STANCE_TOLERANCE:.0%}: {stance_ok})")
    print(f"  peak RSS with decimated recording ({short['samples']} samples each): "
          f"{short['duration_s']:g} s every {short['record_period_s']:g} s "
          f"{short['peak_rss_mb']:.1f} MB, {long['duration_s']:g} s every "
          f"{long['record_period_s']:g} s {long['peak_rss_mb']:.1f} MB (growth {rss_growth:+.2%}, "
          f"within {RSS_TOLERANCE:.0%}: {rss_ok}); full recording, {args.duration:g} s "
          f"({full['samples']} samples): {full['peak_rss_mb']:.1f} MB")
    args.json.parent.mkdir(parents=True, exist_ok=True)
    from caterpillar_mj.fileio import write_json

    write_json(args.json, report)
    print(f"wrote {args.json}")
    return 0 if report["ok"] else 1


if __name__ == "__main__":
    sys.exit(main())
