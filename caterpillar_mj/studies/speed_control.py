"""Speed control: a hierarchy-mode episode at a constant action, measured (docs/suite.md)."""

from __future__ import annotations

import math

import numpy as np

#: Settling time before the measurement window, and the window (s).
SETTLE_S, WINDOW_S = 5.0, 30.0


def measure(task: str, frequency: float, amplitude: float = 0.0, seed: int = 0,
            settle_s: float = SETTLE_S, window_s: float = WINDOW_S) -> dict:
    """One ``task`` episode at the constant action (log2 ``frequency``, ``amplitude``).

    Returns:
        ``velocity_m_s`` (progress along the surface over [settle_s, settle_s + window_s]
        divided by the time), ``period_s`` (mean time between stride starts in the window),
        ``stride_m`` (velocity x period) and ``reason`` (the task's termination reason, ""
        if the episode ran to its end).
    """
    from .. import suite

    env = suite.load(task, task_kwargs={"random": seed, "time_limit": settle_s + window_s})
    action = np.array([math.log2(frequency), amplitude])
    ts, s0, t0 = env.reset(), None, None
    while not ts.last():
        ts = env.step(action)
        if s0 is None and env.physics.data.time >= settle_s - 1e-9:
            s0, t0 = env.physics.surface_state().s_m, float(env.physics.data.time)
    s1, t1 = env.physics.surface_state().s_m, float(env.physics.data.time)
    starts = [t for (t, _, step) in env.task.high.cpg.step_starts if step == 1 and t >= t0]
    velocity = (s1 - s0) / (t1 - t0)
    period = float(np.diff(starts).mean())
    return {"velocity_m_s": velocity, "period_s": period, "stride_m": velocity * period,
            "reason": env.task.termination_reason}
