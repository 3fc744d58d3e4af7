"""Crawl against the strut force F_s0 (thesis 8.5.2: "as long as F_s0 is above a certain
threshold, crawling is independent of the magnitude of internal pressure").

F_s0 is scaled by each of ``FACTORS`` (x0.1 .. x3) and the flat crawl measured. A run is
*degraded* when it fails, detaches, or its stride length differs from the x1 stride by more
than ``STRIDE_TOL``. The measured threshold is the smallest factor above which no run is
degraded (reported with the largest degraded factor below it).

Prediction (6.3.2): the segment's load limits are set by F_s0, its stiffness by K. The
cable tensions swing by |T - F_s0/2| <= dT about F_s0/2, and dT is made by loads (gravity on
the lifted segments, the wave's own forces) that do not depend on F_s0, so a cable goes
slack when F_s0/2 < dT: above F_s0 = 2 dT = (cable force change at x1) x F_s0 every cable
stays taut. Below it cables slacken briefly, which the crawl tolerates down to some factor
(measured: a factor ~1.3 below the slack limit).
"""

from __future__ import annotations

import numpy as np

from ..config import Config
from .common import Check, Study
from .runs import crawl

FACTORS = (0.1, 0.125, 0.15, 0.2, 0.3, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0)
STRIDE_TOL = 0.05
DURATION_S = 25.0


def sweep(config: Config, factors=FACTORS, duration_s: float = DURATION_S,
          terrain: str = "flat") -> tuple[list[dict], float, float, float]:
    """Rows per factor, the measured threshold (factor), the largest degraded factor below
    it and the predicted threshold (factor); factors are relative to ``config.strut.force_n``."""
    fs0 = config.strut.force_n
    rows = []
    for f in factors:
        r = crawl(config.replace(**{"strut.force_n": fs0 * f}), terrain, duration_s)
        m = r.metrics
        rows.append({"factor": f, "strut_force_n": fs0 * f,
                     "stride_mm": m.get("stride_length_m", np.nan) * 1e3,
                     "velocity_mm_s": m.get("velocity_m_s", np.nan) * 1e3,
                     "cable_force_change": m.get("cable_force_change", np.nan),
                     "detached": bool(m["detached"]), "failed": r.failed})
    base = next(r for r in rows if r["factor"] == 1.0)["stride_mm"]
    for r in rows:
        r["stride_vs_x1"] = r["stride_mm"] / base
        r["degraded"] = bool(r["failed"] or r["detached"] or not np.isfinite(r["stride_mm"])
                             or abs(r["stride_mm"] / base - 1) > STRIDE_TOL)
    degraded = [r["factor"] for r in rows if r["degraded"]]
    below = max(degraded) if degraded else float("nan")
    threshold = min(r["factor"] for r in rows if not r["degraded"] and
                    (not degraded or r["factor"] > max(degraded)))
    x1 = next(r for r in rows if r["factor"] == 1.0)
    predicted = float(x1["cable_force_change"])
    return rows, float(threshold), float(below), predicted


def run(config: Config) -> Study:
    rows, threshold, below, predicted = sweep(config)
    above = [r for r in rows if r["factor"] >= threshold]
    worst = max(abs(r["stride_vs_x1"] - 1) for r in above)
    checks = [
        Check("8.5.2: above the threshold the stride is independent of F_s0 (within 5 % of x1)",
              "<= 0.05", f"max |stride / stride(x1) - 1| = {worst:.3f} for x{threshold:g}..x3",
              worst <= STRIDE_TOL),
        Check("8.5.2: a threshold exists inside the sweep (some F_s0 degrades the crawl)",
              "> x0.1 degraded", f"degraded up to x{below:g}", np.isfinite(below)),
        Check("6.3.2: no cable slackens above F_s0 = 2 dT (the x1 cable force change): every "
              "factor above it is sound, and the crawl degrades within a factor 2 below it",
              f"slack limit x{predicted:.3f}", f"degraded up to x{below:g}, sound from x{threshold:g}",
              threshold <= max(predicted, min(f for f in FACTORS if f >= predicted))
              and below >= 0.5 * predicted),
    ]
    return Study("strut-threshold", "thesis 8.5.2, 6.3.2", rows, checks,
                 notes={"threshold_factor": threshold, "largest_degraded_factor": below,
                        "predicted_threshold_factor": predicted,
                        "strut_force_x1_n": config.strut.force_n})
