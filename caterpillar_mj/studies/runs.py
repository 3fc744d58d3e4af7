"""One crawl for a study: metrics, the CPG's step starts, failure (shared by the studies)."""

from __future__ import annotations

import collections
import dataclasses

import numpy as np

from ..config import Config
from ..metrics import compute_metrics
from ..simulation import Simulation, Trajectory


@dataclasses.dataclass
class Run:
    """A crawl's metrics (``compute_metrics``), its trajectory and the CPG's step starts."""
    metrics: dict
    per_segment: list[dict]
    trajectory: Trajectory
    step_starts: list[tuple[float, int, int]]

    @property
    def failed(self) -> bool:
        return bool(self.trajectory.failed)

    @property
    def ok(self) -> bool:
        """Ran to the end without detaching."""
        return not self.failed and not self.metrics["detached"]

    def step_durations_s(self, settle_s: float) -> dict[int, float]:
        """Mean duration (s) of each CPG step k over strides starting after ``settle_s``."""
        starts: dict[int, dict[int, float]] = {}
        for t, stride, k in self.step_starts:
            starts.setdefault(stride, {})[k] = t
        out: dict[int, list[float]] = {}
        for steps in starts.values():
            if steps.get(1, -1.0) < settle_s:
                continue
            for k, t in steps.items():
                if k + 1 in steps:
                    out.setdefault(k, []).append(steps[k + 1] - t)
        return {k: float(np.mean(v)) for k, v in sorted(out.items())}


#: The last few runs, by (config, terrain, duration, seed): a study that needs the same crawl
#: twice (the ablation's closed-loop flat crawl is also its calibration run; the scaling
#: study's two runs at size 1 are one config) simulates it once. Runs are deterministic.
_RECENT: "collections.OrderedDict[tuple, Run]" = collections.OrderedDict()
_RECENT_SIZE = 4


def crawl(config: Config, terrain: str = "flat", duration_s: float = 30.0, seed: int = 0) -> Run:
    """Simulate and measure; a diverged run comes back with ``failed`` set, not raised. The
    same arguments as one of the last few calls return that call's :class:`Run` (read it,
    do not change it)."""
    key = (config, str(terrain), float(duration_s), int(seed))
    if key in _RECENT:
        _RECENT.move_to_end(key)
        return _RECENT[key]
    run = _simulate(config, terrain, duration_s, seed)
    _RECENT[key] = run
    while len(_RECENT) > _RECENT_SIZE:
        _RECENT.popitem(last=False)
    return run


def _simulate(config: Config, terrain: str, duration_s: float, seed: int) -> Run:
    with Simulation(config, terrain, seed=seed) as sim:
        traj = sim.run(duration_s)
        starts = list(getattr(sim.high, "cpg").step_starts)
    try:
        metrics, per_segment = compute_metrics(traj, terrain)
    except (ValueError, IndexError):   # too short a record to measure
        metrics = {"detached": True, "velocity_m_s": float("nan"),
                   "stride_length_m": float("nan")}
        per_segment = []
    return Run(metrics, per_segment, traj, starts)
