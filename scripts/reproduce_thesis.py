#!/usr/bin/env python
"""Reproduce the thesis's results (Orki 2012) with the default configuration, in one go.

    python scripts/reproduce_thesis.py [--out out/thesis] [--duration 40] [--workers 2]

1. Chapter 6 / section 8.3: the five one-segment experiments, measured next to the
   analytic predictions (equilibrium, axial, bending torque, bending force, tetanus).
2. Chapter 8: a flat-ground crawl, its metrics table beside the thesis model and the
   biological caterpillar, and the figures like 8.2, 8.3, 8.5, 8.9 and a stride diagram.
3. Section 8.4 / discussion: the thesis terrains (sweeps/terrains.yaml) with the same
   controller, velocity per terrain against flat.

Writes OUT/experiments.json, OUT/crawl.json, OUT/plots/*.png, OUT/terrains/ (sweep table
and summary plot) and OUT/summary.md. Exit code 0 if every experiment is within its
tolerance and every crawl ran without detaching, 1 otherwise, 2 on bad input.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys

REPO = pathlib.Path(__file__).resolve().parent.parent


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=REPO / "out" / "thesis")
    parser.add_argument("--duration", type=float, default=40.0, help="crawl duration (s)")
    parser.add_argument("--workers", type=int, default=2, help="processes for the terrain sweep")
    args = parser.parse_args(argv)
    if not args.duration > 0 or args.workers < 1:
        parser.error("--duration must be > 0 s and --workers >= 1")

    import caterpillar_mj as cm
    from caterpillar_mj import crawler, experiments, plots, sweep

    config = cm.load_config()
    args.out.mkdir(parents=True, exist_ok=True)
    ok, lines = True, ["# Thesis reproduction (default configuration)", ""]

    lines += ["## One-segment experiments (chapter 6, section 8.3)", ""]
    results = {}
    for name in experiments.EXPERIMENTS:
        result = experiments.run_experiment(name, config)
        results[name] = dataclass_dict(result)
        passed = all(result.within(k) for k in result.measured)
        ok &= passed
        print(experiments.format_table(result), "\n", flush=True)
        lines += [f"### {name}: {'within tolerance' if passed else 'OUT OF TOLERANCE'}", "",
                  "```", experiments.format_table(result), "```", ""]
    (args.out / "experiments.json").write_text(json.dumps(results, indent=2) + "\n")

    lines += ["## Flat-ground crawl (chapter 8)", ""]
    result = cm.crawl("flat", args.duration, config=config, progress=True)
    table = crawler.format_table(result)
    print(table, "\n", flush=True)
    crawler.write_json(result, args.out / "crawl.json")
    plots.write_plots(result, args.out / "plots")
    ok &= not result.trajectory.failed and not result.metrics["detached"]
    lines += ["```", table, "```", ""]

    lines += ["## Terrains with the same controller (section 8.4)", ""]
    spec = sweep.load_spec(REPO / "sweeps" / "terrains.yaml")
    swept = sweep.run_sweep(spec, args.out / "terrains", workers=args.workers)
    flat_v = next(float(r["velocity_m_s"]) for r in swept.rows if r["terrain"] == "flat")
    lines += ["| terrain | status | detached | distance (mm) | velocity (mm/s) | vs flat |",
              "|---|---|---|---|---|---|"]
    for row in swept.rows:
        v = float(row["velocity_m_s"]) if row["velocity_m_s"] else float("nan")
        d = float(row["distance_m"]) if row["distance_m"] else float("nan")
        ok &= row["status"] == "ok" and row["detached"] == "false"
        lines.append(f"| {row['terrain']} | {row['status']} | {row['detached']} | {d * 1e3:.1f} | "
                     f"{v * 1e3:.3f} | {v / flat_v:.0%} |")
    summary = "\n".join(lines) + "\n"
    (args.out / "summary.md").write_text(summary)
    print("\n".join(lines[-len(swept.rows) - 2:]))
    print(f"\nwrote {args.out}/summary.md, experiments.json, crawl.json, plots/, terrains/")
    return 0 if ok else 1


def dataclass_dict(result) -> dict:
    """An ExperimentResult as JSON-ready data."""
    import dataclasses

    return dataclasses.asdict(result)


if __name__ == "__main__":
    sys.exit(main())
