"""Batched suite environments: many episodes of one task stepped together (dm_env-style).

:class:`BatchedEnvironment` runs ``num_worlds`` episodes of a suite task as the worlds of
one :class:`caterpillar_mj.batch.BatchCore` (one model, ``mujoco.batch`` on C threads, the
legs of every world in one leg bank). Each world has its own
:class:`~caterpillar_mj.suite.Caterpillar` task, the very class of the single-world suite,
seeing its world through :class:`WorldPhysics`; every step does, as
``dm_control.rl.control.Environment.step`` does for one episode, but once for all worlds:

1. worlds whose previous step was their last start a new episode instead (``FIRST``);
2. every other world's action is validated and modulates its hierarchy
   (:meth:`Caterpillar.modulate`); all their legs and grips move at once
   (:meth:`BatchCore.move_legs`); each world's control tick runs
   (:meth:`Caterpillar.control_tick`);
3. one engine call advances them ``n_sub_steps`` physics steps; a world that fails is
   rolled back to before the step, as the single-world ``Physics.step`` does, and its
   task ends the episode;
4. each task measures its world (reward, observation, termination); the time limit
   truncates (discount 1).

So world *i* of a batch is step for step the single-world environment of the same task,
config and task seed (native backend), which ``tests/test_gym.py`` checks through the
Gymnasium vector env built on this class (:class:`caterpillar_mj.gym.CaterpillarVectorEnv`).
Only the plain-terrain tasks (``crawl``, ``climb_incline``, ``climb_vertical``,
``crawl_curved``, ``crawl_upside_down``) batch: a hard-ground task draws its terrain and
parameters per episode, i.e. another model.
"""

from __future__ import annotations

import collections
import dataclasses

import mujoco
import numpy as np
from dm_env import StepType

from ..batch import BatchCore
from ..config import Config, default_config
from ..control.lowlevel import filtered_commands_rows
from ..engines import STATE_FIELDS
from .physics import SurfaceMeter, _Reads
from .task import TARGET_VELOCITY_M_S, Caterpillar, body_observations, validate_actions

#: The tasks a batch can run (one model for every episode).
BATCHABLE_TASKS = ("crawl", "climb_incline", "climb_vertical", "crawl_curved", "crawl_upside_down")


class _DataHandle:
    """``physics.data`` of a world: ``.ptr`` is the world's :class:`WorldData`."""

    __slots__ = ("ptr",)

    def __init__(self, data):
        self.ptr = data

    @property
    def time(self) -> float:
        return self.ptr.time


class WorldPhysics:
    """One world of a batch as its :class:`Caterpillar` task reads it: the core, the data,
    the failure of the latest step and the surface measurement of ``suite.Physics``."""

    def __init__(self, core, meter: SurfaceMeter):
        self.core = core
        self.model_index = core.index
        self.failure = None
        self.data = _DataHandle(core.data)
        self._reads = _Reads(core.index, core.data)
        self._surface = meter

    @property
    def config(self) -> Config:
        return self.core.config

    @property
    def terrain(self):
        return self.core.terrain

    @property
    def low(self):
        return self.core.low

    @property
    def n_segments(self) -> int:
        return self.core.index.n_segments

    def _require_core(self):
        return self.core

    def surface_state(self):
        return self._surface.measure(self._reads)


@dataclasses.dataclass
class BatchedTimeStep:
    """A ``dm_env.TimeStep`` per world, stacked: ``step_type`` (W,) ``dm_env.StepType``
    values, ``reward`` and ``discount`` (W,) (0 and 1 for ``FIRST`` worlds, where dm_env
    has None), ``observation`` a dict of (W, ...) arrays in the task's order."""
    step_type: np.ndarray
    reward: np.ndarray
    discount: np.ndarray
    observation: collections.OrderedDict

    def first(self) -> np.ndarray:
        return self.step_type == StepType.FIRST

    def last(self) -> np.ndarray:
        return self.step_type == StepType.LAST


class BatchedEnvironment:
    """``num_worlds`` episodes of one suite task, stepped together (see the module docstring).

    Args:
        task: one of :data:`BATCHABLE_TASKS`.
        num_worlds: number of worlds (episodes run at once).
        action_mode: ``"hierarchy"`` or ``"direct"``.
        config: model parameters; ``controller.backend`` must be ``native`` (default: the
            package's defaults with the native backend).
        time_limit: episode length (s of simulated time).
        seeds: per-world task seeds (the initial perturbation); default 0, 1, ...
        threads: engine threads (None: every CPU). engine: ``mujoco`` or ``warp``.
        target_velocity_m_s: the velocity that earns the full reward (m/s).

    Raises:
        ValueError: an unknown or unbatchable task, a callback backend, a bad size (named).
    """

    def __init__(self, task: str = "crawl", num_worlds: int = 16, *,
                 action_mode: str = "hierarchy", config: Config | None = None,
                 time_limit: float = 30.0, seeds=None, threads: int | None = None,
                 engine: str | None = None,
                 target_velocity_m_s: float = TARGET_VELOCITY_M_S):
        from . import load

        if task not in BATCHABLE_TASKS:
            raise ValueError(f"task: {task!r} cannot be batched; allowed: "
                             f"{', '.join(BATCHABLE_TASKS)}")
        if isinstance(num_worlds, bool) or not isinstance(num_worlds, int) or num_worlds < 1:
            raise ValueError(f"num_worlds: must be a positive integer, got {num_worlds!r}")
        config = config or default_config().replace(**{"controller.backend": "native"})
        if config.controller.backend != "native":
            raise ValueError("controller.backend: batched worlds step the laws as MuJoCo "
                             f"actuators; use 'native', got {config.controller.backend!r}")
        # The single-world environment of the task: its terrain, control step and specs.
        template = load(task, task_kwargs={"random": 0, "action_mode": action_mode,
                                           "config": config, "time_limit": time_limit})
        try:
            terrain = template.physics.terrain
            self._n_sub_steps = template._n_sub_steps
            self._step_limit = template._step_limit
            self._action_spec = template.action_spec()
            self._observation_spec = template.observation_spec()
        finally:
            template.close()
            template.physics.free()
        self.task_name, self.action_mode, self.num_worlds = task, action_mode, num_worlds
        self.batch = BatchCore([config] * num_worlds, terrain, threads, engine)
        self._meter = meter = SurfaceMeter(terrain)
        self.physics = [WorldPhysics(core, meter) for core in self.batch.cores]
        self._obs: collections.OrderedDict | None = None   # the latest observation, (W, ...)
        seeds = range(num_worlds) if seeds is None else list(seeds)
        if len(seeds) != num_worlds:
            raise ValueError(f"seeds: expected {num_worlds}, got {len(seeds)}")
        self.tasks = [Caterpillar(action_mode=action_mode, random=int(s),
                                  target_velocity_m_s=target_velocity_m_s) for s in seeds]
        self._step_count = np.zeros(num_worlds, dtype=np.int64)
        self._reset_next = np.ones(num_worlds, dtype=bool)
        self._dt = self.batch.model.opt.timestep
        engine_ = self.batch.engine
        field = getattr(engine_, "model_field", None)
        self._disableflags = field("opt.disableflags") if field is not None else None

    # --- dm_env-style API ---------------------------------------------------------------------
    def action_spec(self):
        """One world's action spec (the single-world task's)."""
        return self._action_spec

    def observation_spec(self):
        """One world's observation spec (the single-world task's)."""
        return self._observation_spec

    def reset(self, worlds=None) -> BatchedTimeStep:
        """Start a new episode in ``worlds`` (all if None); every world's step is returned,
        ``FIRST`` for the reset ones."""
        ids = np.arange(self.num_worlds) if worlds is None else np.asarray(worlds, dtype=np.int64)
        obs = {}
        for w in ids.tolist():
            obs[w] = self._reset_world(w)
        step_type = np.full(self.num_worlds, StepType.MID, dtype=object)
        step_type[ids] = StepType.FIRST
        return self._assemble(obs, {}, step_type)

    def step(self, actions) -> BatchedTimeStep:
        """One control period of every world: ``actions`` (W, action size)."""
        actions = np.asarray(actions, dtype=np.float64)
        if actions.ndim != 2 or actions.shape[0] != self.num_worlds:
            raise ValueError(f"actions: expected shape ({self.num_worlds}, "
                             f"{self._action_spec.shape[0]}), got {actions.shape}")
        obs: dict[int, dict] = {}
        rewards: dict[int, tuple[float, float]] = {}
        step_type = np.full(self.num_worlds, StepType.MID, dtype=object)
        for w in np.flatnonzero(self._reset_next).tolist():
            obs[w] = self._reset_world(w)
            step_type[w] = StepType.FIRST
        run = np.flatnonzero(step_type != StepType.FIRST)
        if run.size:
            tasks, physics = self.tasks, self.physics
            valid = validate_actions(actions[run], self._action_spec)
            acts = [tasks[w].modulate_validated(a, physics[w]) for w, a in zip(run.tolist(), valid)]
            self.batch.move_legs(run)
            lifts: list = []
            deferred: list = []   # every world's cable commands, made in one call
            high = tasks[run[0]].high   # (the worlds share one config)
            shares = self.batch.gravity_shares(run, high is not None and high.senses_gravity)
            for w, a, sh in zip(run.tolist(), acts, shares):
                tasks[w].control_tick(a, physics[w], lifts, deferred, sh)
            self.batch.finish_deferred(deferred, lifts)
            self.batch.set_lifts(lifts)
            self._physics_step(run)
            body, surfaces = self._measure(run)
            scalars = []
            for i, w in enumerate(run.tolist()):
                task, phys = tasks[w], physics[w]
                task.after_step_measured(phys, {k: v[i] for k, v in body.items()}, surfaces[i])
                reward = task.get_reward(phys)
                scalars.append(task.scalar_observations(surfaces[i], phys.data.time))
                self._step_count[w] += 1
                if self._step_count[w] >= self._step_limit:
                    discount = 1.0
                else:
                    discount = task.get_termination(phys)
                if discount is not None:
                    step_type[w] = StepType.LAST
                    self._reset_next[w] = True
                rewards[w] = (reward, 1.0 if discount is None else discount)
            body.update(zip(self.tasks[0].scalar_observation_keys,
                            np.array(scalars, dtype=np.float64).T[:, :, None]))
            self._write_rows(run, body)
        return self._assemble(obs, rewards, step_type)

    def close(self) -> None:
        for core in self.batch.cores:
            core.close()

    # --- pieces ---------------------------------------------------------------------------------
    def _reset_world(self, w: int) -> dict:
        """dm-control's ``Environment.reset`` of world ``w``: the physics reset (the model's
        defaults, the low level at rest), the task's episode start, then a forward pass
        with actuation disabled (``Physics.after_reset``)."""
        ids = np.array([w])
        core, phys, task = self.batch.cores[w], self.physics[w], self.tasks[w]
        self.batch.engine.reset(ids)
        phys.failure = None
        core.reset_controller()
        task.initialize_episode(phys)
        self._forward_without_actuation(ids)
        self._step_count[w] = 0
        self._reset_next[w] = False
        return task.get_observation(phys)

    def _forward_without_actuation(self, ids: np.ndarray) -> None:
        flags = self._disableflags
        if flags is None:   # an engine without per-world options: a plain forward
            self.batch.engine.forward(ids)
            return
        before = flags[ids].copy()
        flags[ids] = before | int(mujoco.mjtDisableBit.mjDSBL_ACTUATION)
        try:
            self.batch.engine.forward(ids)
        finally:
            flags[ids] = before

    def _physics_step(self, run: np.ndarray) -> None:
        """``n_sub_steps`` of the worlds ``run``; a failed world goes back to its state before
        the step (unless that state was not finite) and records the failure."""
        e = self.batch.engine
        saved = {name: e.field(name)[run].copy() for name in STATE_FIELDS}
        failures = self.batch.step(run, self._n_sub_steps)
        for w, exc in failures.items():
            self.physics[w].failure = exc
            i = int(np.searchsorted(run, w))
            if all(np.all(np.isfinite(v[i])) for v in saved.values()):
                for name, value in saved.items():
                    e.field(name)[w] = value[i]
            e.forward(np.array([w]))

    def _measure(self, run: np.ndarray) -> tuple[dict[str, np.ndarray], list]:
        """The body observations ((k, ...) arrays, :func:`body_observations`) and surface
        states of the worlds ``run`` (k,), all at once from the engine's arrays."""
        e, ix, cores = self.batch.engine, self.batch.index, self.batch.cores
        field = e.field
        lows = [cores[w].low for w in run.tolist()]
        cf = filtered_commands_rows(lows, field("time")[run])
        body = body_observations(ix, field("ten_length")[run], field("ten_velocity")[run],
                                 field("qpos")[run], field("sensordata")[run], cf,
                                 self.batch.legs.grip[run], lows[0].law,
                                 np.array([cores[w].step_count > 0 for w in run.tolist()]))
        adr = int(ix.com_velocity_adr[0])
        surfaces = self._meter.measure_rows(
            field("subtree_com")[run, int(ix.bar_body[0])], field("sensordata")[run, adr:adr + 3],
            field("xmat")[run].reshape(run.size, -1), field("site_xpos")[run], ix)
        return body, surfaces

    def _write_rows(self, worlds: np.ndarray, rows: dict[str, np.ndarray]) -> None:
        """Observations (key -> (k, ...)) of ``worlds`` into the latest observation of every
        world (key -> (W, ...))."""
        if self._obs is None:
            self._obs = collections.OrderedDict(
                (k, np.zeros((self.num_worlds,) + spec.shape)) for k, spec in
                self._observation_spec.items())
        for k, v in rows.items():
            self._obs[k][worlds] = v

    def _assemble(self, obs: dict[int, dict], rewards: dict[int, tuple[float, float]],
                  step_type: np.ndarray) -> BatchedTimeStep:
        """The batched time step: ``obs`` holds the per-world observations of the worlds
        that started an episode (the others' rows were written by :meth:`_write_rows`)."""
        W = self.num_worlds
        for w, o in obs.items():
            self._write_rows(np.array([w]), {k: np.asarray(v, dtype=np.float64)[None]
                                             for k, v in o.items()})
        stacked = collections.OrderedDict((k, v.copy()) for k, v in self._obs.items())
        reward = np.zeros(W)
        discount = np.ones(W)
        for w, (r, d) in rewards.items():
            reward[w], discount[w] = r, d
        return BatchedTimeStep(np.array([int(t) for t in step_type]), reward, discount, stacked)

    @property
    def n_sub_steps(self) -> int:
        return self._n_sub_steps

    @property
    def control_timestep(self) -> float:
        return self._n_sub_steps * self._dt

    def __len__(self) -> int:
        return self.num_worlds

    @property
    def time_limit_steps(self) -> float:
        """Steps per episode (dm-control's ``time_limit / control_timestep``)."""
        return self._step_limit
