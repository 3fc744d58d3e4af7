"""The stride schedule per CPG step: legs lifted and segments contracting, measured beside the
thesis's schedule (7.3, Fig. 7.7, 8.2.1, 9.2).

Thesis schedule (within one stride, N = 8): step 1 lifts L0-L2 and shrinks H1-H3 (Fig. 7.7); in step
k = 2..6 L(k-1) is being lowered, L(k) and L(k+1) are up, H(k)..H(k+2) are contracted and H(k-1)
extends; in stage 3 (steps 7-9) the legs and segments past the head drop out. 7.3: "In each step, up
to three segments are in various stages of contraction and up to 3 legs are off the ground"; 9.2:
"In our model, only three segments are contracted at a time". 8.2.1: "the next stride begins when
leg L6 touches the ground", i.e. while the previous stride is in steps 8-9 (L7, L8 up, H8 held):
legs of both strides are up together (5 at most: L7, L8 and the new L0-L2), and H8 is still held
when the new stride shrinks H1, H2, H3 at 0, ``lift_delay_s``, 2 ``lift_delay_s`` into its step 1.
So by the thesis's own timing the count of contracted segments stays 3 only if step 8 ends (H8
relaxes at the start of step 9) before H3 starts to shrink: step 8 shorter than 2 ``lift_delay_s``.

Measured: for every stride after the settling time and each of its steps, the legs commanded up and
the segments contracting (mean cable command >= 0.5, as
:func:`caterpillar_mj.metrics.compute_metrics` counts them), from all strides at once; the table
lists the most at any sample of the step and the leg / segment sets of the stride's own schedule.
"""

from __future__ import annotations

import numpy as np

from ..config import Config
from .common import Check, Study
from .runs import crawl


def thesis_schedule(n: int) -> dict[int, tuple[list[int], list[int]]]:
    """Step k -> (legs up, segments contracted) within one stride (thesis 7.3, 8.2.1)."""
    out = {1: ([0, 1, 2], [1, 2, 3])}
    for k in range(2, n + 2):
        legs = [j for j in (k - 1, k, k + 1) if j <= n]
        segs = [i for i in (k, k + 1, k + 2) if i <= n]
        if k == n - 1:   # 8.2.1: stage 3 keeps H(N-2)..H(N) shrunk, H(N-2) relaxes lift_delay in
            segs = [n - 2, n - 1, n]
        out[k] = (legs, segs)
    return out


def measure(run, n: int, settle_s: float) -> dict[int, dict]:
    """Per step k: most legs up / segments contracting at any sample (all strides), mean step
    duration."""
    traj = run.trajectory
    t = traj.time_s
    lifted = traj.leg_lift_command.sum(1)
    contracting = (traj.cable_command.reshape(len(t), n, 2).mean(2) >= 0.5).sum(1)
    starts: dict[int, dict[int, float]] = {}
    for time_s, stride, k in run.step_starts:
        starts.setdefault(stride, {})[k] = time_s
    last_down = [e[0] for e in traj.events if e[1] == "touchdown" and e[2] == n]
    rows: dict[int, dict] = {}
    for steps in starts.values():
        if steps.get(1, -1.0) < settle_s or n + 1 not in steps:
            continue
        end_final = [x for x in last_down if x > steps[n + 1]]
        if not end_final:
            continue
        for k in range(1, n + 2):
            a = steps[k]
            b = steps[k + 1] if k + 1 in steps else end_final[0]
            m = (t >= a) & (t < b)
            if not m.any():
                continue
            r = rows.setdefault(k, {"legs": 0, "segments": 0, "dur": []})
            r["legs"] = max(r["legs"], int(lifted[m].max()))
            r["segments"] = max(r["segments"], int(contracting[m].max()))
            r["dur"].append(b - a)
    for r in rows.values():
        r["duration_s"] = float(np.mean(r.pop("dur")))
    return rows


def run(config: Config, duration_s: float = 30.0) -> Study:
    n = config.geometry.n_segments
    r = crawl(config, "flat", duration_s)
    measured = measure(r, n, config.sim.settle_time_s)
    thesis = thesis_schedule(n)
    rows = []
    for k in range(1, n + 2):
        legs, segs = thesis[k]
        mk = measured.get(k, {})
        rows.append({"step": k, "thesis_legs_up": " ".join(f"L{j}" for j in legs),
                     "thesis_contracted": " ".join(f"H{i}" for i in segs),
                     "measured_max_legs_up": mk.get("legs"),
                     "measured_max_contracting": mk.get("segments"),
                     "step_duration_s": mk.get("duration_s")})
    d = config.cpg.lift_delay_s
    t8 = measured.get(n, {}).get("duration_s", float("nan"))
    implied = 3 if t8 < 2 * d else 4
    most = r.metrics["max_segments_contracting"]
    checks = [
        Check("9.2: segments contracted at a time = the count the thesis's timing implies "
              f"(step {n} {t8:.3f} s vs 2 x lift_delay {2 * d:.3f} s)", str(implied), str(most),
              most == implied),
        Check("7.3: within a stride at most 3 legs up (overlap with the next stride: <= 5)",
              "<= 5", str(r.metrics["max_legs_lifted"]), r.metrics["max_legs_lifted"] <= 5),
    ]
    return Study("schedule", "thesis 7.3, Fig. 7.7, 8.2.1, 9.2", rows, checks,
                 notes={"lift_delay_s": d, "step_n_duration_s": t8,
                        "max_segments_contracting": most, "max_legs_lifted":
                        r.metrics["max_legs_lifted"]})
