"""Gymnasium environments of the caterpillar suite (docs/suite.md, "Gymnasium").

```python
import gymnasium as gym
import caterpillar_mj.gym                       # registers caterpillar_mj/<Task>-v0

env = gym.make("caterpillar_mj/Crawl-v0", action_mode="direct", render_mode="rgb_array")
obs, info = env.reset(seed=0)
obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
```

Every task of :data:`caterpillar_mj.suite.SUITE` is registered, its name in CamelCase:
``crawl`` -> ``caterpillar_mj/Crawl-v0``, ``climb_vertical`` -> ``ClimbVertical-v0``,
and so on; :func:`register_all` registers tasks added to ``SUITE`` after this import.
:class:`CaterpillarEnv` wraps the dm-control environment of :func:`caterpillar_mj.suite.load`
(same physics, actions, reward and termination) and changes only the interface:

* action: a ``Box`` with the bounds of the dm-control action spec (hierarchy ``[-1, 1]^2``:
  frequency, amplitude; direct ``[0, 1]^(3N+1)``: cable and leg commands);
* observation: a flat float64 ``Box``, the dm-control observation dict's arrays
  concatenated in its order (:attr:`CaterpillarEnv.observation_layout` gives each key's
  slice; the table is in docs/suite.md);
* ``terminated`` when the dm-control episode ends with discount 0 (detached, simulation
  failure: ``info["termination_reason"]``), ``truncated`` when it ends at the time limit;
* ``reset(seed=s)`` reseeds the task's ``RandomState`` with ``s``: the same seed and
  actions give the same episode;
* ``render_mode="rgb_array"``: ``render()`` returns an (height, width, 3) uint8 frame of
  the tracking camera.
"""

from __future__ import annotations

import math
from typing import Any

import gymnasium
import numpy as np
from gymnasium import spaces

from . import suite

NAMESPACE = "caterpillar_mj"
VERSION = 0

__all__ = ["CaterpillarEnv", "NAMESPACE", "env_id", "register_all"]


def env_id(task: str) -> str:
    """Gymnasium id of a suite task: ``climb_vertical`` -> ``caterpillar_mj/ClimbVertical-v0``."""
    camel = "".join(part[:1].upper() + part[1:] for part in task.split("_"))
    return f"{NAMESPACE}/{camel}-v{VERSION}"


class CaterpillarEnv(gymnasium.Env):
    """One task of :mod:`caterpillar_mj.suite` behind the Gymnasium API.

    Args:
        task: a suite task name (``crawl``, ``climb_vertical``, ...).
        action_mode: ``"hierarchy"`` (default) or ``"direct"``.
        render_mode: None or ``"rgb_array"``.
        time_limit_s: episode length in simulated seconds (default 30 s).
        target_velocity_m_s: velocity along the surface that earns the full reward (m/s;
            default the animal's 3.03 mm/s).
        config: a :class:`caterpillar_mj.Config` (default ``models/caterpillar.yaml``).
        width, height: rendered frame size (pixels).
        camera: camera name or id of ``render()``.

    Raises:
        ValueError: unknown task, action mode or render mode, or a bad number (named).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 100}

    def __init__(self, task: str = "crawl", action_mode: str = "hierarchy",
                 render_mode: str | None = None, time_limit_s: float = 30.0,
                 target_velocity_m_s: float = suite.task.TARGET_VELOCITY_M_S,
                 config=None, width: int = 320, height: int = 240, camera: str | int = "track"):
        if task not in suite.SUITE:
            raise ValueError(f"task: unknown caterpillar task {task!r}; "
                             f"allowed: {', '.join(suite.SUITE)}")
        if action_mode not in suite.ACTION_MODES:
            raise ValueError(f"action_mode: {action_mode!r} is not one of "
                             f"{', '.join(suite.ACTION_MODES)}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode: {render_mode!r} is not one of None, 'rgb_array'")
        for name, value in (("time_limit_s", time_limit_s),
                            ("target_velocity_m_s", target_velocity_m_s)):
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise ValueError(f"{name}: must be a finite number > 0, got {value!r}")
        for name, value in (("width", width), ("height", height)):
            if not (isinstance(value, int) and 1 <= value <= 4096):
                raise ValueError(f"{name}: must be an integer in [1, 4096] pixels, got {value!r}")
        self.task_name, self.action_mode, self.render_mode = task, action_mode, render_mode
        self._width, self._height, self._camera = width, height, camera
        kwargs = {"time_limit": float(time_limit_s), "action_mode": action_mode, "random": 0}
        if config is not None:
            kwargs["config"] = config
        self._env = suite.load(task, task_kwargs=kwargs)
        self._env.task.target_velocity_m_s = float(target_velocity_m_s)
        self._env.task.random.seed(np.random.SeedSequence().generate_state(1)[0])
        spec = self._env.action_spec()
        self.action_names: tuple[str, ...] = tuple(spec.name.split("\t"))
        self.action_space = spaces.Box(spec.minimum.astype(np.float32),
                                       spec.maximum.astype(np.float32), dtype=np.float32)
        layout, start = {}, 0
        for key, obs_spec in self._env.observation_spec().items():
            size = int(np.prod(obs_spec.shape))
            layout[key] = slice(start, start + size)
            start += size
        self.observation_layout: dict[str, slice] = layout
        self.observation_space = spaces.Box(-np.inf, np.inf, (start,), dtype=np.float64)
        self._last_time_step = None

    @property
    def dm_env(self):
        """The wrapped ``dm_control.rl.control.Environment`` (physics, task)."""
        return self._env

    def flatten(self, observation: dict) -> np.ndarray:
        """The flat observation of a dm-control observation dict."""
        return np.concatenate([np.asarray(v, dtype=np.float64).ravel()
                               for v in observation.values()])

    def _info(self) -> dict[str, Any]:
        task, physics = self._env.task, self._env.physics
        return {"time_s": float(physics.data.time),
                "termination_reason": task.termination_reason,
                "reward_terms": dict(task.reward_terms),
                "velocity_m_s": float(self._last_obs[self.observation_layout["velocity"]][0]),
                "frequency_scale": float(physics.low.tempo) if task.high is not None else 1.0}

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """Start an episode; ``seed`` reseeds the task (initial perturbation)."""
        super().reset(seed=seed)
        if seed is not None:
            self._env.task.random.seed(int(seed) % 2 ** 32)
        time_step = self._env.reset()
        self._last_time_step = time_step
        self._last_obs = self.flatten(time_step.observation)
        return self._last_obs, self._info()

    def step(self, action):
        """One control period (``config.sim.control_period_s``)."""
        if self._last_time_step is None:
            raise RuntimeError("call reset() before step()")
        time_step = self._env.step(np.asarray(action, dtype=np.float64))
        self._last_time_step = time_step
        terminated = bool(time_step.last() and time_step.discount == 0.0)
        truncated = bool(time_step.last() and not terminated)
        self._last_obs = self.flatten(time_step.observation)
        return self._last_obs, float(time_step.reward), terminated, truncated, self._info()

    def render(self):
        """An (height, width, 3) uint8 frame (``render_mode="rgb_array"``), else None."""
        if self.render_mode != "rgb_array":
            return None
        return self._env.physics.render(height=self._height, width=self._width,
                                        camera_id=self._camera)

    def close(self):
        if getattr(self, "_env", None) is not None:
            self._env.close()
            self._env.physics.free()
            self._env = None


def register_all() -> list[str]:
    """Register every task of ``suite.SUITE`` not yet registered; returns all their ids."""
    ids = []
    for task in suite.SUITE:
        gid = env_id(task)
        if gid not in gymnasium.registry:
            gymnasium.register(gid, entry_point=f"{__name__}:CaterpillarEnv",
                               kwargs={"task": task})
        ids.append(gid)
    return ids


ENV_IDS = register_all()
