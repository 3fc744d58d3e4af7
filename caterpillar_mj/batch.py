"""Many caterpillars of one model at once: :class:`BatchSimulation`.

N worlds (one per seed) of one compiled model are stepped together by an engine
(:mod:`caterpillar_mj.engines`: ``mujoco.batch`` on C threads, or MJWarp) between control
ticks. Per world a :class:`caterpillar_mj.core.Core` runs on a :class:`WorldData`, the
world's rows of the engine's arrays, so its controller is the same code as a single
:class:`caterpillar_mj.Simulation`'s; what is the same for every world is done once for
all of them, on arrays with a leading world axis:

* the physics: one engine call per control tick steps every live world (threads);
* which worlds' high levels run this tick (:func:`caterpillar_mj.core.is_idle`: no
  touchdown and before the high level's ``idle_until_s``); an idle one is skipped, which is
  exactly a no-op;
* the recorder: one copy per sample of every world's state rows;
* the divergence screen: finite state, cable lengths and time (MuJoCo resets a world
  whose accelerations blow up) over all worlds in a few array operations; only a flagged
  world runs the full :meth:`Core.check`.

A failed world stops alone: it is no longer stepped, its trajectory ends at the failure
with ``failed=True``, and the others go on.

The laws must be MuJoCo actuators (``controller.backend: native``): an engine cannot call
a Python physics callback. Each world then matches the serial native-backend
``Simulation`` of its config and seed bit for bit (``mujoco.batch`` is bit-identical to a
loop over one ``MjData`` per world).
"""

from __future__ import annotations

import functools
import math
import time as _time
from typing import Any, Mapping, Sequence

import mujoco
import numpy as np

from . import randomize, views
from .config import Config, default_config
from .control import gravity
from .control.hierarchy import cable_commands
from .control.legbank import LegBank
from .control.lowlevel import LowLevelController, lock_feet
from .core import Core, SimulationError, make_low_level
from .engines import DERIVED_FIELDS, STATE_FIELDS, EngineError, MujocoBatchEngine
from .simulation import Trajectory, _progress, assemble
from .terrain import Terrain, parse_terrain

__all__ = ["BatchSimulation", "WorldData"]

ENGINES = ("mujoco", "warp")


class WorldData:
    """One world of an engine seen as the ``MjData`` fields the controller uses: each
    attribute is the world's row of the engine's live array (writes go to the engine)."""

    __slots__ = tuple(f for f in STATE_FIELDS + DERIVED_FIELDS if f != "time") + ("_time", "_w")

    def __init__(self, engine, world: int):
        for name in STATE_FIELDS + DERIVED_FIELDS:
            if name != "time":
                setattr(self, name, engine.field(name)[world])
        self._time, self._w = engine.field("time"), int(world)

    @property
    def time(self) -> float:
        return float(self._time[self._w])


def _make_engine(name: str, model: mujoco.MjModel, nworld: int, threads: int | None):
    if name == "mujoco":
        return MujocoBatchEngine(model, nworld, threads)
    if name == "warp":
        try:
            from .engines.warp import WarpEngine
        except ImportError as exc:
            raise ValueError(f"engine: 'warp' needs the optional dependency mujoco-warp "
                             f"(pip install 'caterpillar-mj[warp]'): {exc}") from None
        return WarpEngine(model, nworld)
    raise ValueError(f"engine: must be one of {', '.join(ENGINES)}, got {name!r}")


def _model_differences(base: mujoco.MjModel, other: mujoco.MjModel) -> list[str]:
    """Names of the expandable model fields whose values differ between two models."""
    import mujoco.batch

    out = []
    for name in sorted(mujoco.batch.MODEL_FIELDS):
        if name.startswith("opt."):
            a, b = getattr(base.opt, name[4:], None), getattr(other.opt, name[4:], None)
        else:
            a, b = getattr(base, name, None), getattr(other, name, None)
        if a is not None and not np.array_equal(np.asarray(a), np.asarray(b)):
            out.append(name)
    return out


class BatchCore:
    """Worlds of one model on an engine: each world a :class:`Core` on its rows
    (:class:`WorldData`), every world's legs in one :class:`LegBank`; what
    :class:`BatchSimulation` and the batched suite environments share (the counterpart of
    :class:`Core` for many worlds).

    Args:
        configs: one config per world (``controller.backend: native``; only parameter
            values may differ: the models must have one structure).
        terrain: the surface of every world.
        threads: engine threads (None: every CPU).
        engine: ``mujoco`` or ``warp``; None: ``configs[0].sim.engine``.

    Attributes:
        cores, worlds: per world. models: each world's compiled model (one per distinct
        config). model: the engine's. legs: the leg bank. expanded_fields: the model fields
        given per-world values. engine_wall_s: wall seconds spent inside the engine's
        ``step`` since construction (the physics; the rest of a run's wall time is the
        controller, the screen and the recorder: ``caterpillar-mj bench``'s controller share).
    """

    def __init__(self, configs: Sequence[Config], terrain: Terrain, threads: int | None = None,
                 engine: str | None = None):
        self.configs = list(configs)
        if not self.configs:
            raise ValueError("seeds: need at least one seed (one world each)")
        for cfg in self.configs:
            if cfg.controller.backend != "native":
                raise ValueError("controller.backend: a batch steps the laws as MuJoCo "
                                 f"actuators; use 'native', got {cfg.controller.backend!r}")
        self.nworld, self.terrain = len(self.configs), terrain
        # One model per distinct config; the first is the engine's, the others' differing
        # (parameter) fields become the engine's per-world expanded fields.
        compiled: dict[str, mujoco.MjModel] = {}
        self.models = []
        for cfg in self.configs:
            key = repr(cfg.to_dict())
            if key not in compiled:
                compiled[key] = Core.compile(cfg, terrain)
            self.models.append(compiled[key])
        self.model = m0 = self.models[0]
        sizes = lambda m: (m.nq, m.nv, m.nu, m.na, m.neq, m.nmocap, m.ntendon, m.nsensordata)
        if any(sizes(m) != sizes(m0) for m in self.models[1:]):
            raise ValueError("overrides: every world must compile to the same structure "
                             "(only parameter values may differ)")
        engine = self.configs[0].sim.engine if engine is None else engine
        self.engine = _make_engine(engine, m0, self.nworld, threads)
        self.engine_name = engine
        self._expand_model_fields()
        self.worlds = [WorldData(self.engine, w) for w in range(self.nworld)]
        self.index = ix = views.ModelIndex.from_model(m0)
        # One leg bank for every world's legs and grips: a tick moves them all at once.
        self.legs = LegBank(self.nworld, LowLevelController._has_leg(ix), ix.leg_act,
                            ix.grip_eq, ix.touch_adr)
        # Per-world filter time constants (the tempo of stride-frequency control), where the
        # engine has per-world model fields.
        field = getattr(self.engine, "model_field", None)
        dynprm = field("actuator_dynprm") if field is not None else [None] * self.nworld
        self.cores = []
        for w, (cfg, m, wd) in enumerate(zip(self.configs, self.models, self.worlds)):
            low = make_low_level(cfg, ix, terrain, m, wd, legs=(self.legs, w), dynprm=dynprm[w])
            forward = functools.partial(self.engine.forward, np.array([w]))
            self.cores.append(Core(cfg, terrain, m, wd, ix, low, forward))
        self.steps_per_control = self.cores[0].steps_per_control
        self._screen_length_m = np.array([c._screen_length_m for c in self.cores])
        self._legged_grip_eq = ix.grip_eq[ix.has_leg]
        self._foot_radius_m = np.array([c.geometry.foot_radius_m for c in self.configs])
        self._edge_span_m = np.array([c.legs.edge_span_m for c in self.configs])
        self.engine_wall_s = 0.0

    def _expand_model_fields(self) -> None:
        """Per-world values of the model fields in which the worlds' models differ."""
        names = sorted({n for m in self.models[1:] if m is not self.model
                        for n in _model_differences(self.model, m)})
        for name in names:
            if name.startswith("opt."):
                values = np.stack([np.asarray(getattr(m.opt, name[4:])) for m in self.models])
            else:
                values = np.stack([np.asarray(getattr(m, name)) for m in self.models])
            self.engine.set_model_field(name, values)
        self.expanded_fields = names

    def move_legs(self, worlds: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Every leg and grip of ``worlds`` at once (:meth:`LegBank.update`), then every
        touchdown's grip pinned in one :func:`~caterpillar_mj.control.lowlevel.lock_feet`;
        each world's controller then takes its events in :meth:`Core.tick`. Returns the
        worlds of the touchdowns and of the lift-offs (one entry per event)."""
        e = self.engine
        ids = None if worlds.size == self.nworld else worlds
        tw, tj, ow, _ = self.legs.update(e.field("time"), e.field("ctrl"), e.field("sensordata"),
                                         e.field("eq_active"), ids)
        if tw.size:
            fields = tuple(e.field(n) for n in ("time", "site_xpos", "qpos", "mocap_pos",
                                                "eq_active"))
            lock_feet(self.terrain, self.index, self.legs, tw, tj, tw, fields,
                      self._foot_radius_m[tw], self._edge_span_m[tw])
        return tw, ow

    def set_lifts(self, lifts: list[tuple[int, np.ndarray, float]]) -> None:
        """Changed leg commands of several worlds, (world, (N+1,) bool, time s) each, in one
        :meth:`LegBank.set_lifts` (collected by :meth:`Core.tick`)."""
        if lifts:
            w, lift, t = zip(*lifts)
            self.legs.set_lifts(np.array(w), np.stack(lift), np.array(t, dtype=float))

    def gravity_shares(self, worlds: np.ndarray, needed: bool = True) -> list:
        """Per world of ``worlds`` (k,), the wave gait's (pull, tip) shares of g at every bar
        ((N+1,) each, :func:`.control.gravity.shares`), from the gravity sensors of all of
        them in one call; k Nones when not ``needed`` (no world senses gravity)."""
        if not needed:
            return [None] * len(worlds)
        rows = views.gravity_rows(self.index, self.engine.field("sensordata")[worlds])
        return list(zip(*gravity.shares(rows)))

    @staticmethod
    def finish_deferred(deferred: list, lifts: list) -> None:
        """The cable commands of every world whose update :meth:`Core.after_legs` deferred
        (``(core, high, pending commands)`` each) in one
        :func:`.control.hierarchy.cable_commands` (the ganglia's Mode II and the gravity
        reflex of all of them), then each high level's ``finish_update`` and its output
        applied (``lifts`` as in :meth:`Core.apply`)."""
        if not deferred:
            return
        cables = cable_commands([pending for _, _, pending in deferred])
        for (core, high, _), row in zip(deferred, cables):
            core.apply_output(high.finish_update(row), lifts)

    def step(self, worlds: np.ndarray, k: int) -> dict[int, SimulationError]:
        """Advance ``worlds`` by ``k`` physics steps, then screen them (vectorised
        :meth:`Core.screen`; a flagged world runs :meth:`Core.check`).

        Returns:
            The worlds that failed, with their errors (the caller decides what follows).
        """
        e = self.engine
        time = e.field("time")
        t_before = time[worlds].copy()
        ids = None if worlds.size == self.nworld else worlds
        failed: dict[int, SimulationError] = {}
        t0 = _time.perf_counter()
        try:
            e.step(ids, k)
        except EngineError as exc:
            for w, msg in zip(exc.ids, exc.messages):
                failed[w] = SimulationError(f"MuJoCo stopped: {msg}",
                                            float(t_before[np.searchsorted(worlds, w)]),
                                            cause="mujoco_error")
        finally:
            self.engine_wall_s += _time.perf_counter() - t0
        cores = self.cores
        for w in worlds.tolist():
            cores[w].step_count += k
        if failed:
            ok = np.array([w not in failed for w in worlds.tolist()], dtype=bool)
            worlds, t_before = worlds[ok], t_before[ok]
        failed.update(self._screen(worlds, t_before, k))
        return failed

    def _screen(self, worlds: np.ndarray, t_before: np.ndarray, k: int) -> dict[int, SimulationError]:
        """Vectorised :meth:`Core.screen`. A world whose time went back was reset by MuJoCo
        (NaN, Inf or huge accelerations): it failed."""
        failed: dict[int, SimulationError] = {}
        if worlds.size == 0:
            return failed
        e, ix, cores = self.engine, self.index, self.cores
        rows = (lambda a: a) if worlds.size == self.nworld else (lambda a: a[worlds])
        dt = self.model.opt.timestep
        reset = rows(e.field("time")) < t_before + 0.5 * k * dt
        bad = ~np.isfinite(rows(e.field("qpos")).sum(axis=1) + rows(e.field("qvel")).sum(axis=1))
        long = (rows(e.field("ten_length"))[:, ix.cable_tendon].max(axis=1)
                > rows(self._screen_length_m))
        free = ~(rows(e.field("eq_active"))[:, self._legged_grip_eq] > 0).any(axis=1)
        flagged = reset | bad | long | free
        due = np.array([cores[w].step_count >= cores[w]._next_terrain_check
                        for w in worlds.tolist()])
        if due.any():   # the periodic terrain check, every due world in one projection
            at = worlds[due]
            mids = e.field("site_xpos")[at][:, ix.bar_mid_site][:, :, ::2]
            _, _, height = self.terrain.project(mids.reshape(-1, 2))
            height = height.reshape(at.size, -1)
            for i, (w, f) in enumerate(zip(at.tolist(), flagged[due].tolist())):
                core = self.cores[w]
                core._next_terrain_check = core.step_count + core._terrain_check_steps
                error = core.terrain_error(height[i])
                if error is not None and not f:
                    failed[w] = error
        for i in np.flatnonzero(flagged).tolist():
            w = int(worlds[i])
            if reset[i]:
                failed[w] = SimulationError("the simulation diverged (MuJoCo reset the world: "
                                            "NaN, Inf or huge position, velocity or "
                                            "acceleration)", float(t_before[i]), cause="nan")
                continue
            try:
                self.cores[w].check(float(t_before[i]))
            except SimulationError as exc:
                failed[w] = exc
        return failed


class BatchSimulation:
    """``len(seeds)`` caterpillars of one model, stepped together (see the module docstring).

    Args:
        config: parameters shared by every world (defaults: the package's
            ``caterpillar.yaml``); ``controller.backend`` must be ``native``.
        terrain: terrain string or :class:`Terrain` (one for all worlds).
        seeds: one seed per world: its initial-pose noise and its ``sim.randomize`` draw,
            exactly as ``Simulation(config, terrain, seed)``.
        threads: engine threads (None: every CPU).
        engine: ``mujoco`` (``mujoco.batch``, C threads) or ``warp`` (MJWarp; optional
            dependency ``mujoco-warp``); None: ``config.sim.engine``.
        overrides: optional per-world config overrides, ``{dotted.key: value}`` per world,
            applied after the world's randomization (e.g. one world's ``strut.force_n``).
        initial_noise_m: as :class:`Simulation`'s (m).

    Attributes:
        batch: the :class:`BatchCore` (``cores``, ``worlds``, ``engine``, ``legs``, ...,
            also attributes of this object). failed: (W,) bool; errors: per world.

    Raises:
        ValueError: no seeds, a callback backend, an unknown engine, or worlds whose configs
            compile to models of different structure (only parameter values may differ).
    """

    def __init__(self, config: Config | None = None, terrain: "str | Terrain" = "flat",
                 seeds: Sequence[int] = (0,), threads: int | None = None,
                 engine: str | None = None,
                 overrides: Sequence[Mapping[str, Any] | None] | None = None,
                 initial_noise_m: float = 0.0):
        base = config or default_config()
        seeds = [int(s) for s in seeds]
        if overrides is not None and len(overrides) != len(seeds):
            raise ValueError(f"overrides: expected one per seed ({len(seeds)}), got {len(overrides)}")
        self.seeds, self.nworld = seeds, len(seeds)
        configs, noise = [], []
        for w, seed in enumerate(seeds):
            cfg, noise_m = randomize.draw(base, seed)
            if overrides is not None and overrides[w]:
                cfg = cfg.replace(**dict(overrides[w]))
            configs.append(cfg)
            noise.append(float(initial_noise_m) or noise_m)
        self.initial_noise_m = noise
        if not seeds:
            raise ValueError("seeds: need at least one seed (one world each)")
        terrain = parse_terrain(terrain, seed=seeds[0],
                                body_length_m=configs[0].geometry.body_length_m)
        self.batch = BatchCore(configs, terrain, threads, engine)
        b = self.batch
        self.configs, self.terrain, self.models, self.model = b.configs, b.terrain, b.models, b.model
        self.engine, self.engine_name, self.expanded_fields = b.engine, b.engine_name, b.expanded_fields
        self.worlds, self.index, self.legs, self.cores = b.worlds, b.index, b.legs, b.cores
        self.steps_per_control = b.steps_per_control
        from .control.hierarchy import HighLevelController
        self.highs = [HighLevelController(cfg) for cfg in self.configs]
        self._wave = any(h.senses_gravity for h in self.highs)   # some world senses gravity
        self._ticked: set[int] = set()   # worlds ticked since the recorder's last sample
        self._idle_until = np.full(self.nworld, -np.inf)   # the high levels' quiet times (s)
        self.failed = np.zeros(self.nworld, dtype=bool)
        self.errors = [""] * self.nworld
        ix = self.index
        self._rec_tendons = np.concatenate([ix.cable_tendon, ix.strut_tendon, ix.shear_tendon])
        self._rec_sites = np.concatenate([ix.foot_site, ix.bar_top_site, ix.bar_bottom_site])
        self.reset()

    # --- lifecycle -----------------------------------------------------------------------
    def reset(self) -> None:
        """Every world back to its initial pose (as :meth:`Simulation.reset`)."""
        e = self.engine
        e.reset(None)
        for w, core in enumerate(self.cores):
            if self.initial_noise_m[w] > 0:
                core.perturb_struts(np.random.default_rng(self.seeds[w]), self.initial_noise_m[w])
            core.begin_reset()
        e.forward(None)
        for core, high in zip(self.cores, self.highs):
            core.finish_reset()
            core.start(high)
        self._idle_until[:] = -np.inf
        self.failed[:] = False
        self.errors = [""] * self.nworld

    # --- stepping --------------------------------------------------------------------------
    @property
    def alive(self) -> np.ndarray:
        """Indices of the worlds still running."""
        return np.flatnonzero(~self.failed)

    def step(self, n: int = 1) -> None:
        """Advance every live world ``n`` physics steps, the control ticks as they fall due."""
        per_control, remaining = self.steps_per_control, int(n)
        while remaining > 0:
            alive = self.alive
            if alive.size == 0:
                return
            phase = self.cores[alive[0]].step_count % per_control
            if phase == 0:
                self._tick(alive)
            k = min(remaining, per_control - phase)
            for w, exc in self.batch.step(alive, k).items():
                self.failed[w] = True
                self.errors[w] = str(exc)
            remaining -= k

    def _tick(self, alive: np.ndarray) -> None:
        """The control tick of every live world: all legs and grips at once
        (:meth:`BatchCore.move_legs`, the touchdowns locked), then :meth:`Core.tick` (the
        events, the high level, its cable commands) of each world that has an event or whose
        high level is due (the others' high levels would return their last output unchanged),
        with the gravity sensors of all of them read in one call and all their cable
        commands made in one call (:meth:`BatchCore.finish_deferred`), then their changed
        leg commands at once (:meth:`BatchCore.set_lifts`)."""
        time = self.engine.field("time")
        tw, ow = self.batch.move_legs(alive)
        due = alive[time[alive] >= self._idle_until[alive]]
        ticking = np.union1d(due, np.union1d(tw, ow)).astype(np.int64)
        lifts: list = []
        deferred: list = []
        for w, shares in zip(ticking.tolist(), self.batch.gravity_shares(ticking, self._wave)):
            # (Core.tick does not call an idle high level)
            self.cores[w].tick(self.highs[w], lifts, deferred, shares)
        self.batch.finish_deferred(deferred, lifts)
        for w in ticking.tolist():
            self._idle_until[w] = self.highs[w].idle_until_s()
            self._ticked.add(w)
        self.batch.set_lifts(lifts)

    # --- running -----------------------------------------------------------------------------
    def run(self, duration_s: float, progress: bool = False) -> list[Trajectory]:
        """Simulate ``duration_s`` more seconds; one :class:`Trajectory` per world, recorded
        every ``sim.record_period_s`` (a failed world's ends at its failure, ``failed=True``)."""
        if not (isinstance(duration_s, (int, float)) and math.isfinite(duration_s) and duration_s > 0):
            raise ValueError(f"duration_s: must be a positive number of seconds, got {duration_s!r}")
        dt = self.config_of(0).sim.timestep_s
        per_sample = max(1, int(round(self.config_of(0).sim.record_period_s / dt)))
        n_samples = int(round(duration_s / dt)) // per_sample
        rows = _Recorder(self, n_samples + 1)
        bar = _progress(n_samples, progress, f"batch of {self.nworld} {self.terrain.label}")
        try:
            rows.record(self.alive)
            for _ in range(n_samples):
                if self.failed.all():
                    break
                self.step(per_sample)
                rows.record(self.alive)
                bar.update(1)
        finally:
            bar.close()
        return [rows.trajectory(w) for w in range(self.nworld)]

    def config_of(self, world: int) -> Config:
        """The config world ``world`` simulates (its randomization and overrides applied)."""
        return self.configs[world]


class _Recorder:
    """Samples of every live world, into arrays allocated for the whole run: per sample the
    engine's rows and the leg bank are copied once for all worlds. Each world's command
    filter state and CPG phase change only when its controller ticks: they are logged per
    world when they change (with the sample from which they hold) and expanded to every
    sample at the end, like the filtered commands.

    Args:
        sim: the batch. capacity: the most samples :meth:`record` will be called for.
    """

    def __init__(self, sim: BatchSimulation, capacity: int):
        self.sim, self.count = sim, 0
        self.buffers: dict[str, np.ndarray] | None = None   # key -> (capacity, W, ...)
        self.capacity = int(capacity)
        self.live = np.zeros((self.capacity, sim.nworld), dtype=bool)
        # per world: [(first sample, (command, step, stride)), ...]
        self.changes: list[list[tuple[int, tuple]]] = [[] for _ in range(sim.nworld)]

    def _rows(self) -> dict[str, np.ndarray]:
        """The sampled engine rows of every world now (key -> (W, ...)); the keys of
        :func:`~caterpillar_mj.simulation.assemble` (``state`` rows as ``_RECORDED_STATE``)."""
        s, e, ix = self.sim, self.sim.engine, self.sim.index
        W = s.nworld
        return {
            "state": (e.field("time")[:, None], e.field("qpos"), e.field("qvel"),
                      e.field("eq_active"), e.field("mocap_pos").reshape(W, -1)),
            "ten_length": e.field("ten_length")[:, s._rec_tendons],
            "site_xz": e.field("site_xpos")[:, s._rec_sites][:, :, ::2],
            "sensordata": e.field("sensordata")[:, ix.touch_adr],
            "com_xz_m": e.field("subtree_com")[:, ix.bar_body[0], ::2],
            "grip_state": s.legs.grip,
            "leg_lift_command": s.legs.lift,
            # the tension sensors (a world at its reset state: see record)
            "cable_tension_n": views.applied_cable_tensions_n(ix, e.field("sensordata")),
            **dict(zip(("cable_tension_max_n", "cable_tension_min_n"),
                       views.tension_extremes_n(ix, e.field("history")))),
        }

    def record(self, alive: np.ndarray) -> None:
        s, sample = self.sim, self.count
        if sample >= self.capacity:
            raise RuntimeError(f"the recorder holds {self.capacity} samples")
        rows = self._rows()
        if self.buffers is None:
            shape = lambda v: (sum(x.shape[1] for x in v),) if isinstance(v, tuple) else v.shape[1:]
            dtype = lambda v: np.float64 if isinstance(v, tuple) else v.dtype
            self.buffers = {k: np.empty((self.capacity, s.nworld) + shape(v), dtype=dtype(v))
                            for k, v in rows.items()}
        for k, v in rows.items():
            if isinstance(v, tuple):
                np.concatenate(v, axis=1, out=self.buffers[k][sample])
            else:
                self.buffers[k][sample] = v
        self.live[sample, alive] = True
        self.count += 1
        buffers = self.buffers
        for w in alive.tolist():
            core = s.cores[w]
            if core.step_count == 0:   # a reset state: the tension its first step applies
                tension = core.cable_tensions_n()
                for key in ("cable_tension_n", "cable_tension_max_n", "cable_tension_min_n"):
                    buffers[key][sample, w] = tension
        # the worlds whose controller ticked since the last sample (every world at the first)
        worlds = alive.tolist() if sample == 0 else sorted(s._ticked.intersection(alive.tolist()))
        s._ticked.clear()
        cores, highs, changes = s.cores, s.highs, self.changes
        for w in worlds:
            row = (cores[w].low.command,) + tuple(highs[w].phase())
            log = changes[w]
            if not log or not _same_row(log[-1][1], row):
                log.append((sample, (row[0].copy(),) + row[1:]))

    def trajectory(self, w: int) -> Trajectory:
        s = self.sim
        n = int(self.live[:self.count, w].sum())   # a world is live in a first run of samples
        raw = {k: v[:n, w] for k, v in self.buffers.items()}
        log = self.changes[w]
        held = np.searchsorted([first for first, _ in log], np.arange(n),
                               side="right") - 1   # the change in force at each sample
        command, step, stride = (np.asarray(v)[held] for v in zip(*(row for _, row in log)))
        raw.update(cable_command=command, cpg_step=step, stride=stride)
        core = s.cores[w]
        arrays = assemble(raw, s.index, core.low.law, s.models[w])
        return Trajectory(**arrays, events=list(core.events), terrain=s.terrain.label,
                          config=s.configs[w].to_dict(), seed=s.seeds[w],
                          failed=bool(s.failed[w]), error=s.errors[w])


def _same_row(a: tuple, b: tuple) -> bool:
    """Two recorder rows (command, step, stride) are equal."""
    return a[1:] == b[1:] and np.array_equal(a[0], b[0])
