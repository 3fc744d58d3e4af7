"""Leg-contact feedback ablation (thesis 9.2: "stride timing is strongly dependent on the
signals that the legs send"; 7.3.1: transitions are triggered by touchdown).

Closed loop: the default CPG (a step ends when its leg touches down). Open loop:
``cpg.contact_feedback: false``, each step ends ``cpg.open_loop_margin_s`` after its leg is
commanded down. The margin is calibrated here on flat ground so that the open loop has the
same mean step time as the closed loop: margin = mean over steps of (measured closed-loop
step duration - the step's lowering time). Both run on flat, vertical and upside-down.

Claim checked: on vertical or upside-down the open loop loses >= 50 % of its closed-loop
speed or detaches, while the closed loop does not (>= 85 % of flat, attached).
"""

from __future__ import annotations

import numpy as np

from ..config import Config
from ..control.cpg import Kind, step_table
from .common import Check, Study
from .runs import crawl

TERRAINS = ("flat", "vertical", "upside_down")
DURATION_S = 30.0


def calibrated_margin_s(config: Config, duration_s: float = DURATION_S) -> tuple[float, dict]:
    """(margin (s), closed-loop step durations) from a closed-loop flat crawl."""
    run = crawl(config, "flat", duration_s)
    steps = run.step_durations_s(config.sim.settle_time_s)
    table = step_table(config.geometry.n_segments, config.cpg)
    lower = {k: max(a.time_s for a in table[k - 1] if a.kind is Kind.LOWER) for k in steps}
    return float(np.mean([steps[k] - lower[k] for k in steps])), steps


def run(config: Config) -> Study:
    margin, closed_steps = calibrated_margin_s(config)
    open_cfg = config.replace(**{"cpg.contact_feedback": False, "cpg.open_loop_margin_s": margin})
    rows, res = [], {}
    for terrain in TERRAINS:
        for mode, cfg in (("closed", config), ("open", open_cfg)):
            r = crawl(cfg, terrain, DURATION_S)
            v = r.metrics.get("velocity_m_s", float("nan"))
            res[terrain, mode] = r
            rows.append({"terrain": terrain, "loop": mode, "velocity_mm_s": v * 1e3,
                         "stride_period_s": r.metrics.get("stride_period_s", float("nan")),
                         "detached": bool(r.metrics["detached"]), "failed": r.failed,
                         "error": r.trajectory.error.split(":")[-1][:40].strip()})
    flat_closed = res["flat", "closed"].metrics["velocity_m_s"]
    for row in rows:
        base = res[row["terrain"], "closed"].metrics["velocity_m_s"]
        row["speed_vs_closed"] = row["velocity_mm_s"] * 1e-3 / base if base else float("nan")

    def lost(terrain):
        r, c = res[terrain, "open"], res[terrain, "closed"]
        return (not r.ok) or r.metrics["velocity_m_s"] <= 0.5 * c.metrics["velocity_m_s"]

    def holds(terrain):
        c = res[terrain, "closed"]
        return c.ok and c.metrics["velocity_m_s"] >= 0.85 * flat_closed

    open_period = res["flat", "open"].metrics.get("stride_period_s", float("nan"))
    closed_period = res["flat", "closed"].metrics["stride_period_s"]
    checks = [
        Check("open loop on timers has the closed loop's mean step time (flat stride period)",
              f"{closed_period:.3f} s +- 5 %", f"{open_period:.3f} s",
              abs(open_period / closed_period - 1) <= 0.05),
        Check("9.2: closed loop keeps >= 85 % of flat speed, attached, on vertical and upside down",
              "both", ", ".join(f"{t}: {holds(t)}" for t in TERRAINS[1:]),
              all(holds(t) for t in TERRAINS[1:])),
        Check("9.2: open loop loses >= 50 % of the speed or detaches on vertical or upside down",
              "at least one", ", ".join(f"{t}: {lost(t)}" for t in TERRAINS[1:]),
              any(lost(t) for t in TERRAINS[1:])),
    ]
    return Study("ablation", "thesis 7.3.1, 9.2 (leg-contact feedback)", rows, checks,
                 notes={"open_loop_margin_s": margin,
                        **{f"closed_step_{k}_s": v for k, v in closed_steps.items()}})
