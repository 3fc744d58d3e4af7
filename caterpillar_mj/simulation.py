"""Simulation: the simulation core plus a run loop and a recorder.

:class:`Simulation` wraps one :class:`caterpillar_mj.core.Core` (model, data, low level,
reset, control tick, divergence guard): per physics step MuJoCo applies the element laws
(the Python callback law through :mod:`caterpillar_mj.mjcb`, or the native actuators);
every control period the core advances the leg/grip state machines, hands touchdown
events to the high level and passes its commands down. Recording samples a
:class:`Trajectory`.
"""

from __future__ import annotations

import dataclasses
import math
import pathlib
from typing import Any, Callable

import mujoco
import numpy as np

from . import fileio, laws, randomize, views
from .config import Config, default_config
from .core import Core, HighLevel, SimulationError, State, read_state
from .terrain import Terrain, parse_terrain

__all__ = ["HighLevel", "Simulation", "SimulationError", "State", "Trajectory", "read_state"]

#: Raw per-sample buffers of Simulation._record.
_RAW = ("state", "ten_length", "site_xz", "sensordata", "com_xz_m", "cable_command",
        "grip_state", "leg_lift_command", "cpg_step", "stride", "cable_tension_n",
        "cable_tension_max_n", "cable_tension_min_n")
# One mj_getState call records these, concatenated in this order (MuJoCo's mjtState order).
_RECORDED_STATE = (mujoco.mjtState.mjSTATE_TIME | mujoco.mjtState.mjSTATE_QPOS
                   | mujoco.mjtState.mjSTATE_QVEL | mujoco.mjtState.mjSTATE_EQ_ACTIVE
                   | mujoco.mjtState.mjSTATE_MOCAP_POS)

_RECORDED = ("cable_length_m", "cable_tension_n", "cable_command", "strut_length_m",
             "strut_force_n", "bending_rad", "shear_rad", "grip_state", "leg_lift_command",
             "foot_contact", "foot_xz_m", "com_xz_m", "area_m2")


@dataclasses.dataclass
class Trajectory:
    """Recorded arrays, one row per sample (``sim.record_period_s``).

    ``qpos`` and ``mocap_pos`` / ``eq_active`` allow an exact kinematic replay
    (rendering). ``cable_tension_n`` is the tension each cable applied in the physics step
    before the sample (:class:`caterpillar_mj.core.State`); ``cable_tension_max_n`` /
    ``cable_tension_min_n`` are its extremes over every physics step since the previous
    sample (``sim.steps_per_record`` of them; None in trajectories saved before they
    existed), for measures of a peak. ``events`` lists (time_s, kind, leg) with kind ``touchdown`` or
    ``liftoff``; ``cpg_step`` / ``stride`` come from the high level (-1 without one).
    """
    time_s: np.ndarray
    qpos: np.ndarray
    mocap_pos: np.ndarray
    eq_active: np.ndarray
    cable_length_m: np.ndarray
    cable_tension_n: np.ndarray
    cable_command: np.ndarray
    strut_length_m: np.ndarray
    strut_force_n: np.ndarray
    bending_rad: np.ndarray
    shear_rad: np.ndarray
    grip_state: np.ndarray
    leg_lift_command: np.ndarray
    foot_contact: np.ndarray
    foot_xz_m: np.ndarray
    com_xz_m: np.ndarray
    area_m2: np.ndarray
    cpg_step: np.ndarray
    stride: np.ndarray
    events: list[tuple[float, str, int]]
    terrain: str
    config: dict[str, Any]
    seed: int
    failed: bool = False
    error: str = ""
    cable_tension_max_n: np.ndarray | None = None
    cable_tension_min_n: np.ndarray | None = None

    @property
    def n_segments(self) -> int:
        return self.strut_length_m.shape[1]

    def save(self, path: str | pathlib.Path) -> None:
        """Write an ``.npz`` file atomically (:func:`caterpillar_mj.fileio.atomic_path`)."""
        import json

        arrays = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)
                  if isinstance(getattr(self, f.name), np.ndarray)}
        meta = {"events": self.events, "terrain": self.terrain, "config": self.config,
                "seed": self.seed, "failed": self.failed, "error": self.error}
        with fileio.atomic_path(path, suffix=".tmp.npz") as tmp:
            with open(tmp, "wb") as fh:
                np.savez_compressed(fh, meta=np.array(json.dumps(meta)), **arrays)

    @classmethod
    def load(cls, path: str | pathlib.Path) -> "Trajectory":
        import json

        with np.load(path, allow_pickle=False) as z:
            meta = json.loads(str(z["meta"]))
            arrays = {k: z[k] for k in z.files if k != "meta"}
        meta["events"] = [tuple(e) for e in meta["events"]]
        return cls(**arrays, **meta)


class Simulation:
    """One caterpillar on one terrain.

    Args:
        config: parameters (defaults: the package's ``caterpillar.yaml``).
        terrain: terrain string or :class:`Terrain`.
        seed: random seed (initial-pose noise of ``initial_noise_m``; the profile of a random
            terrain such as ``rough`` whose string gives no ``seed``, fixed at construction;
            the parameters drawn by ``sim.randomize``).
        high_level: ``"hierarchy"`` (CPG + ganglia, default), ``None`` (commands stay as set
            with :meth:`set_cable_commands` / :meth:`set_leg_commands`) or a :class:`HighLevel`.
        initial_noise_m: standard deviation of a random perturbation of the strut lengths (m);
            0 takes ``sim.randomize.initial_noise_m`` when ``sim.randomize.enabled``.
        spec_hook: optional edit of the ``MjSpec`` before compilation (experiments).

    Attributes:
        core: the :class:`caterpillar_mj.core.Core`; ``model``, ``data``, ``index``, ``low``
            and ``events`` are its.
    """

    def __init__(self, config: Config | None = None, terrain: "str | Terrain" = "flat",
                 seed: int = 0, high_level: "str | HighLevel | None" = "hierarchy",
                 initial_noise_m: float = 0.0,
                 spec_hook: "Callable[[mujoco.MjSpec], None] | None" = None):
        # sim.randomize: this run's parameters drawn from the seed (unchanged when disabled)
        self.config, noise_m = randomize.draw(config or default_config(), seed)
        # a random profile: the run's seed; a default run-up: the body's
        self.terrain = parse_terrain(terrain, seed=seed,
                                     body_length_m=self.config.geometry.body_length_m)
        self.seed = int(seed)
        self.initial_noise_m = float(initial_noise_m) or noise_m
        self.model = Core.compile(self.config, self.terrain, spec_hook)
        self.data = mujoco.MjData(self.model)
        self.core = Core(self.config, self.terrain, self.model, self.data)
        self.index, self.low = self.core.index, self.core.low
        self.steps_per_control = self.core.steps_per_control
        self._state_size = mujoco.mj_stateSize(self.model, _RECORDED_STATE)
        if high_level == "hierarchy":
            from .control.hierarchy import HighLevelController
            high_level = HighLevelController(self.config)
        self.high = high_level
        self._phase = getattr(self.high, "phase", None)   # (CPG step, stride) for the record
        ix = self.index   # what _record copies per sample (derived arrays are built in run())
        self._rec_tendons = np.concatenate([ix.cable_tendon, ix.strut_tendon, ix.shear_tendon])
        self._rec_sites = np.concatenate([ix.foot_site, ix.bar_top_site, ix.bar_bottom_site])
        self._closed = False
        self.reset()

    # --- lifecycle -----------------------------------------------------------------------
    def reset(self, seed: int | None = None) -> State:
        """Back to the initial pose (all feet locked, stance commands); returns the state."""
        if seed is not None:
            self.seed = int(seed)
        mujoco.mj_resetData(self.model, self.data)
        if self.initial_noise_m > 0:
            self.core.perturb_struts(np.random.default_rng(self.seed), self.initial_noise_m)
        self.core.reset_controller()
        self.core.start(self.high)
        return self.state()

    @property
    def events(self) -> list[tuple[float, str, int]]:
        """(time_s, ``touchdown`` | ``liftoff``, leg) since the last reset."""
        return self.core.events

    def close(self) -> None:
        if not self._closed:
            self.core.close()
            self._closed = True

    def __enter__(self) -> "Simulation":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:
            pass

    # --- commands --------------------------------------------------------------------------
    def set_cable_commands(self, commands) -> None:
        """Cable commands in [0, 1], (2N,) ordered cable_1_top, cable_1_bottom, ..."""
        self.low.set_cable_commands(commands, self.data.time)

    def set_leg_commands(self, lift) -> None:
        """Leg lift commands, (N+1,) booleans (True = lift)."""
        self.low.set_leg_commands(lift, self.data.time)

    # --- stepping --------------------------------------------------------------------------
    @property
    def time_s(self) -> float:
        return float(self.data.time)

    def step(self, n: int = 1) -> None:
        """Advance ``n`` physics steps; the control tick runs whenever it falls due.

        Raises:
            SimulationError: divergence or an absurd state (see :meth:`Core.check`).
        """
        if self._closed:
            raise RuntimeError("simulation is closed")
        core, remaining, per_control = self.core, int(n), self.steps_per_control
        while remaining > 0:
            phase = core.step_count % per_control
            if phase == 0:
                core.tick(self.high)
            k = min(remaining, per_control - phase)
            core.step(k)
            remaining -= k

    # --- reading ---------------------------------------------------------------------------
    def state(self) -> State:
        """A snapshot of the current state."""
        return self.core.state()

    def run(self, duration_s: float, progress: bool = False) -> Trajectory:
        """Simulate ``duration_s`` more seconds, recording every ``sim.record_period_s``.

        A :class:`SimulationError` stops the run; the partial trajectory is returned with
        ``failed=True`` and ``error`` set (never as a success).
        """
        if not (isinstance(duration_s, (int, float)) and math.isfinite(duration_s) and duration_s > 0):
            raise ValueError(f"duration_s: must be a positive number of seconds, got {duration_s!r}")
        dt = self.config.sim.timestep_s
        per_sample = self.config.sim.steps_per_record
        n_samples = int(round(duration_s / dt)) // per_sample
        rows: dict[str, list] = {k: [] for k in _RAW}
        bar = _progress(n_samples, progress, f"crawl {self.terrain.label}")
        failed, error = False, ""
        # Install the control dispatcher once for the whole run, not once per control period
        # (nothing here compiles a model, which a Python callback would forbid).
        try:
            with self.core.dispatching():
                self._record(rows)
                for _ in range(n_samples):
                    self.step(per_sample)
                    self._record(rows)
                    bar.update(1)
        except SimulationError as exc:
            failed, error = True, str(exc)
        finally:
            bar.close()
        arrays = self._assemble({k: np.asarray(v) for k, v in rows.items()})
        return Trajectory(**arrays, events=list(self.events), terrain=self.terrain.label,
                          config=self.config.to_dict(), seed=self.seed, failed=failed, error=error)

    def _record(self, rows: dict[str, list]) -> None:
        """One sample: raw copies only; :meth:`_assemble` derives the :class:`State` fields
        for all samples at once (the same values as :func:`read_state`, vectorised)."""
        d, low, ix = self.data, self.low, self.index
        state = np.empty(self._state_size)   # time, qpos, qvel, eq_active, mocap_pos
        mujoco.mj_getState(self.model, d, state, _RECORDED_STATE)
        phase = self._phase() if self._phase is not None else (-1, -1)
        tension = self.core.cable_tensions_n()
        extremes = (views.tension_extremes_n(ix, d.history) if self.core.step_count > 0
                    else (tension, tension))   # a reset state: no step since
        for key, value in (
                ("state", state),
                ("ten_length", d.ten_length[self._rec_tendons]),
                ("site_xz", d.site_xpos[self._rec_sites][:, ::2]),
                ("sensordata", d.sensordata[ix.touch_adr]),
                ("com_xz_m", d.subtree_com[ix.bar_body[0]][::2].copy()),
                ("cable_command", low.command.copy()),
                ("grip_state", low.grip_states),
                ("leg_lift_command", low.leg_lift.copy()),
                ("cpg_step", phase[0]),
                ("stride", phase[1]),
                ("cable_tension_n", tension),
                ("cable_tension_max_n", extremes[0]),
                ("cable_tension_min_n", extremes[1])):
            rows[key].append(value)

    def _assemble(self, raw: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        return assemble(raw, self.index, self.low.law, self.model)


def assemble(raw: dict[str, np.ndarray], ix: views.ModelIndex, law: laws.ElementLaw,
             m: mujoco.MjModel) -> dict[str, np.ndarray]:
    """Trajectory arrays from raw samples (the ``_RAW`` keys of :meth:`Simulation._record`;
    ``state`` rows are ``_RECORDED_STATE`` vectors), as :func:`read_state` computes them."""
    n = ix.n_segments
    size = mujoco.mj_stateSize(m, _RECORDED_STATE)
    state = raw.pop("state").reshape(-1, size)
    bounds = np.cumsum([1, m.nq, m.nv, m.neq])
    time, qpos, qvel, eq, mocap = np.split(state, bounds, axis=1)
    raw.update(time_s=time[:, 0], qpos=qpos, eq_active=eq.astype(bool),
               mocap_pos=mocap.reshape(len(state), m.nmocap, 3))
    ten, sites = raw.pop("ten_length"), raw.pop("site_xz")
    L, strut, shear = ten[:, :2 * n], ten[:, 2 * n:3 * n], ten[:, 3 * n:]
    feet, top, bottom = sites[:, :n + 1], sites[:, n + 1:2 * n + 2], sites[:, 2 * n + 2:]
    vs = qvel[:, ix.slide_dof]
    out = {k: raw[k] for k in ("time_s", "qpos", "mocap_pos", "eq_active", "cable_command",
                               "grip_state", "leg_lift_command", "com_xz_m", "cpg_step", "stride",
                               "cable_tension_n", "cable_tension_max_n", "cable_tension_min_n")}
    out.update(
        cable_length_m=L,
        strut_length_m=strut, strut_force_n=laws.strut_force_n(vs, law),
        bending_rad=qpos[:, ix.hinge_post_qpos] + qpos[:, ix.hinge_ant_qpos], shear_rad=shear,
        foot_contact=raw["sensordata"] > 0, foot_xz_m=feet,
        area_m2=views.quad_areas_m2(top, bottom).sum(-1))
    return out


class _NoBar:
    def update(self, n):
        pass

    def close(self):
        pass


def _progress(total: int, enabled: bool, desc: str):
    if not enabled:
        return _NoBar()
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit="sample", leave=False)
