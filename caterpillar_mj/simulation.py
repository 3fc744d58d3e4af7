"""Simulation: owns the model, the data and the controllers; steps and records.

Per physics step MuJoCo calls the low level (impedance law) through the
dispatcher of :mod:`control.callback`. Every control period the simulation
advances the leg/grip state machines, hands touchdown events to the high level
and passes its commands down. Recording samples a :class:`Trajectory`.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import pathlib
from typing import Any, Callable, Protocol, Sequence

import mujoco
import numpy as np

from . import physics
from .builder import build_model
from .config import Config, default_config
from .control import callback, impedance
from .control.legs import Grip
from .control.lowlevel import LowLevelController
from .terrain import Terrain, parse_terrain


class SimulationError(RuntimeError):
    """The simulation diverged or reached a physically absurd state."""

    def __init__(self, message: str, time_s: float, segment: int | None = None, cause: str = ""):
        self.time_s, self.segment, self.cause = time_s, segment, cause
        where = f", segment H{segment}" if segment is not None else ""
        super().__init__(f"t = {time_s:.4f} s{where}: {message}")


@dataclasses.dataclass
class State:
    """A snapshot of the caterpillar (SI units). Cable arrays (2N,), segment arrays (N,), legs (N+1,)."""
    time_s: float
    cable_length_m: np.ndarray
    cable_velocity_m_s: np.ndarray
    cable_tension_n: np.ndarray
    cable_command: np.ndarray
    cable_filtered_command: np.ndarray
    strut_length_m: np.ndarray
    strut_force_n: np.ndarray
    bending_rad: np.ndarray
    shear_rad: np.ndarray
    internal_torque_n_m: np.ndarray
    grip_state: np.ndarray
    leg_lift_command: np.ndarray
    foot_contact: np.ndarray
    foot_xz_m: np.ndarray
    bar_mid_xz_m: np.ndarray
    bar_pitch_rad: np.ndarray
    com_xz_m: np.ndarray
    area_m2: float


def read_state(index: physics.ModelIndex, data: mujoco.MjData, low: LowLevelController) -> State:
    """Snapshot of the caterpillar in ``data`` (also used by the dm-control suite)."""
    ix, d, law = index, data, low.law
    L = physics.cable_lengths_m(ix, d)
    v = physics.cable_velocities_m_s(ix, d)
    cf = low.filtered_commands(d.time)
    beta = physics.shear_angles_rad(ix, d)
    vs = physics.strut_velocities_m_s(ix, d)
    return State(
        time_s=float(d.time), cable_length_m=L, cable_velocity_m_s=v,
        cable_tension_n=impedance.cable_tension_n(L, v, cf, law),
        cable_command=low.command.copy(), cable_filtered_command=cf,
        strut_length_m=physics.strut_lengths_m(ix, d),
        strut_force_n=impedance.strut_force_n(vs, law),
        bending_rad=physics.bending_angles_rad(ix, d), shear_rad=beta,
        internal_torque_n_m=impedance.shear_torque_n_m(beta, law),
        grip_state=low.grip_states, leg_lift_command=low.leg_lift.copy(),
        foot_contact=physics.foot_contacts(ix, d), foot_xz_m=physics.foot_positions_xz(ix, d),
        bar_mid_xz_m=physics.bar_mid_xz(ix, d), bar_pitch_rad=physics.bar_pitch_rad(ix, d),
        com_xz_m=physics.centre_of_mass_xz(ix, d),
        area_m2=float(physics.segment_areas_m2(ix, d).sum()),
    )


class HighLevel(Protocol):
    """What the simulation expects of a high-level controller."""

    def reset(self, state: State) -> tuple[np.ndarray, np.ndarray]: ...

    def update(self, state: State, touchdowns: Sequence[int],
               liftoffs: Sequence[int]) -> tuple[np.ndarray, np.ndarray]:
        """Return (cable commands (2N,) in [0, 1], leg lift commands (N+1,) bool).

        Returning the very tuple object of the previous call means "unchanged" (the
        simulation then skips applying it); return a new tuple after changing any array.
        """


#: Simulation.run checks for leaving the terrain at this period (s), not every control period.
_TERRAIN_CHECK_S = 0.2
#: Raw per-sample buffers of Simulation._record.
_RAW = ("state", "ten_length", "cable_velocity_m_s", "site_xz", "sensordata", "com_xz_m",
        "cable_filtered_command", "cable_command", "grip_state", "leg_lift_command", "cpg_step",
        "stride")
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
    (rendering). ``events`` lists (time_s, kind, leg) with kind ``touchdown`` or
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

    @property
    def n_segments(self) -> int:
        return self.strut_length_m.shape[1]

    def save(self, path: str | pathlib.Path) -> None:
        """Write an ``.npz`` file atomically (temporary file, then rename)."""
        import json
        import os
        import tempfile

        path = pathlib.Path(path)
        arrays = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)
                  if isinstance(getattr(self, f.name), np.ndarray)}
        meta = {"events": self.events, "terrain": self.terrain, "config": self.config,
                "seed": self.seed, "failed": self.failed, "error": self.error}
        fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".npz.tmp")
        try:
            with os.fdopen(fd, "wb") as fh:
                np.savez_compressed(fh, meta=np.array(json.dumps(meta)), **arrays)
            os.replace(tmp, path)
        except BaseException:
            pathlib.Path(tmp).unlink(missing_ok=True)
            raise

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
        config: parameters (defaults from ``models/caterpillar.yaml``).
        terrain: terrain string or :class:`Terrain`.
        seed: random seed (initial-pose noise of ``initial_noise_m``).
        high_level: ``"hierarchy"`` (CPG + ganglia, default), ``None`` (commands stay as set
            with :meth:`set_cable_commands` / :meth:`set_leg_commands`) or a :class:`HighLevel`.
        initial_noise_m: standard deviation of a random perturbation of the strut lengths (m).
        spec_hook: optional edit of the ``MjSpec`` before compilation (experiments).
    """

    def __init__(self, config: Config | None = None, terrain: "str | Terrain" = "flat",
                 seed: int = 0, high_level: "str | HighLevel | None" = "hierarchy",
                 initial_noise_m: float = 0.0,
                 spec_hook: "Callable[[mujoco.MjSpec], None] | None" = None):
        self.config = config or default_config()
        self.terrain = parse_terrain(terrain)
        g = self.config.geometry
        self.terrain.check_fits(g.n_segments * g.strut_length_m)
        self.seed = int(seed)
        self.initial_noise_m = float(initial_noise_m)
        self.model = build_model(self.config, self.terrain, spec_hook)
        self.data = mujoco.MjData(self.model)
        self.index = physics.ModelIndex.from_model(self.model)
        self._native = self.config.controller.backend == "native"
        self._state_size = mujoco.mj_stateSize(self.model, _RECORDED_STATE)
        # Views into MjData (its arrays never move): warning counts, qpos, qvel, tendon lengths
        self._screen_views = (self.data.warning.number, self.data.qpos, self.data.qvel,
                              self.data.ten_length)
        self._dispatching = False   # True while run() holds the callback dispatcher installed
        if self._native:
            from .control.native import NativeLowLevelController
            self.low = NativeLowLevelController(self.config, self.index, self.terrain,
                                                self.model, self.data)
        else:
            self.low = LowLevelController(self.config, self.index, self.terrain)
        if high_level == "hierarchy":
            from .control.hierarchy import HighLevelController
            high_level = HighLevelController(self.config)
        self.high = high_level
        self._phase = getattr(self.high, "phase", None)   # (CPG step, stride) for the record
        dt = self.config.sim.timestep_s
        self.steps_per_control = max(1, int(round(self.config.sim.control_period_s / dt)))
        # "left the terrain": every bar midpoint farther than this from the surface (m)
        self._max_height_m = 3.0 * (self.config.geometry.bar_length_m + self.config.geometry.leg_length_m)
        self._terrain_check_steps = max(1, int(round(_TERRAIN_CHECK_S / dt)))
        self._screen_length_m = 2.5 * self.config.cable.rest_length_relaxed_m   # _check: 3x
        self._next_terrain_check = 0
        ix = self.index   # what _record copies per sample (derived arrays are built in run())
        self._rec_tendons = np.concatenate([ix.cable_tendon, ix.strut_tendon, ix.shear_tendon])
        self._rec_sites = np.concatenate([ix.foot_site, ix.bar_top_site, ix.bar_bottom_site])
        self._closed = False
        self.events: list[tuple[float, str, int]] = []
        if not self._native:
            callback.register(self.data, self.low)
        self.reset()

    # --- lifecycle -----------------------------------------------------------------------
    def reset(self, seed: int | None = None) -> State:
        """Back to the initial pose (all feet locked, stance commands); returns the state."""
        if seed is not None:
            self.seed = int(seed)
        mujoco.mj_resetData(self.model, self.data)
        if self.initial_noise_m > 0:
            rng = np.random.default_rng(self.seed)
            self.data.qpos[self.index.slide_qpos] += rng.normal(
                0.0, self.initial_noise_m, self.index.n_segments)
        self.low.reset(self.data.time)
        self._step_count = 0
        self._next_terrain_check = 0
        self.events = []
        with callback.suspended():
            mujoco.mj_forward(self.model, self.data)
        self.low.initial_grips(self.data)
        state = self.state()
        self._last_high_output = None
        if self.high is not None:
            cables, legs = self.high.reset(state)
            self.low.set_cable_commands(cables, self.data.time)
            self.low.set_leg_commands(legs, self.data.time)
        return state

    def close(self) -> None:
        if not self._closed:
            callback.unregister(self.data)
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
        """Advance ``n`` physics steps; the control period runs whenever it falls due."""
        if self._closed:
            raise RuntimeError("simulation is closed")
        remaining, per_control = int(n), self.steps_per_control
        while remaining > 0:
            phase = self._step_count % per_control
            if phase == 0:
                self._control_tick()
            k = min(remaining, per_control - phase)
            t_before = self.data.time
            try:
                if self._native:   # laws in MuJoCo's actuators: no Python callback
                    self.low.advance(self.data, k)
                    if mujoco.get_mjcb_control() is None:
                        mujoco.mj_step(self.model, self.data, nstep=k)
                    else:
                        with callback.suspended():
                            mujoco.mj_step(self.model, self.data, nstep=k)
                elif self._dispatching:   # run() keeps the dispatcher installed
                    mujoco.mj_step(self.model, self.data, nstep=k)
                else:
                    with callback.active():
                        mujoco.mj_step(self.model, self.data, nstep=k)
            except mujoco.FatalError as exc:   # e.g. arena (memory) exhausted mid-step
                raise SimulationError(f"MuJoCo stopped: {str(exc).splitlines()[0]}", t_before,
                                      cause="mujoco_error") from None
            self._step_count += k
            remaining -= k
            self._screen(t_before)

    def _control_tick(self) -> None:
        touchdowns, liftoffs = self.low.update_legs(self.data)
        t = float(self.data.time)
        if touchdowns or liftoffs:
            self.events.extend((t, "touchdown", j) for j in touchdowns)
            self.events.extend((t, "liftoff", j) for j in liftoffs)
        if self.high is not None:
            out = self.high.update(_TickState(self), touchdowns, liftoffs)
            if out is not self._last_high_output:   # the same tuple object: unchanged
                self._last_high_output = out
                self.low.set_cable_commands(out[0], t)
                self.low.set_leg_commands(out[1], t)

    def _screen(self, t_before: float) -> None:
        """Cheap screening after every batch: the full :meth:`_check` runs when MuJoCo raised
        any warning, a position or velocity is not finite, a cable is near its length limit,
        no foot is locked, or the periodic terrain check is due (so a healthy crawl skips most
        of its cost, and every cause is still detected within one control period)."""
        warnings, qpos, qvel, lengths = self._screen_views
        if (warnings.any() or not math.isfinite(qpos.sum() + qvel.sum())
                or lengths[self.index.cable_tendon].max() > self._screen_length_m
                or self._step_count >= self._next_terrain_check
                or Grip.LOCKED not in self.low.grip):   # free body: may leave the terrain
            self._check(t_before)

    def _check(self, t_before: float) -> None:
        """Stop on divergence or an absurd state, naming the time, the segment and the cause.

        Runs after every control period. ``t_before`` is the time at the start of the period
        (MuJoCo resets the data on bad accelerations, so ``data.time`` is no longer valid).
        """
        d, ix, W = self.data, self.index, mujoco.mjtWarning
        # MuJoCo resets the data on each of these (so the state now is the initial one).
        for w, what, cause in ((W.mjWARN_BADQPOS, "position", "nan"),
                               (W.mjWARN_BADQVEL, "velocity", "nan"),
                               (W.mjWARN_BADQACC, "acceleration", "bad_qacc")):
            bad = d.warning[w]
            if bad.number > 0:
                info = int(bad.lastinfo)
                dof = self._dof_of_qpos(info) if w == W.mjWARN_BADQPOS else info
                raise SimulationError(f"the simulation diverged (MuJoCo: NaN, Inf or huge {what} "
                                      f"at {'qpos' if w == W.mjWARN_BADQPOS else 'DOF'} {info})",
                                      t_before, self._segment_of_dof(dof), cause=cause)
        if d.warning[W.mjWARN_BADCTRL].number > 0:
            act = int(d.warning[W.mjWARN_BADCTRL].lastinfo)
            name = mujoco.mj_id2name(self.model, mujoco.mjtObj.mjOBJ_ACTUATOR, act) or str(act)
            raise SimulationError(f"NaN, Inf or huge control of actuator {name} (MuJoCo zeroed "
                                  "the controls)", t_before, self._segment_of_actuator(act),
                                  cause="bad_ctrl")
        for w, what in ((W.mjWARN_CNSTRFULL, "constraint"), (W.mjWARN_CONTACTFULL, "contact")):
            if d.warning[w].number > 0:
                raise SimulationError(f"MuJoCo's {what} buffer overflowed", t_before, cause="overflow")
        if not (np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel))):
            raise SimulationError("non-finite positions or velocities", t_before, cause="nan")
        lengths = d.ten_length[ix.cable_tendon]
        limit = 3.0 * self.config.cable.rest_length_relaxed_m
        if np.any(lengths > limit):
            i = int(np.argmax(lengths)) // 2 + 1
            raise SimulationError(f"cable length {lengths.max() * 1e3:.2f} mm exceeds 3 x the relaxed "
                                  f"rest length", self.time_s, segment=i, cause="cable_overstretch")
        if self._step_count < self._next_terrain_check and Grip.LOCKED in self.low.grip:
            # The terrain projection is the costly part: while a foot is locked (pinned to
            # the surface, so the body cannot be far from it) only every _TERRAIN_CHECK_S;
            # with no foot locked every control period.
            return
        self._next_terrain_check = self._step_count + self._terrain_check_steps
        _, _, height = self.terrain.project(physics.bar_mid_xz(ix, d))
        far = np.abs(height) > self._max_height_m
        if far.all():
            raise SimulationError(f"the body left the terrain ({np.abs(height).min() * 1e3:.1f} mm "
                                  "from the surface)", self.time_s, cause="left_terrain")

    def _segment_of_actuator(self, act: int) -> int | None:
        """The segment of the joint or cable that actuator ``act`` drives (None if neither)."""
        m = self.model
        if not 0 <= act < m.nu:
            return None
        target = int(m.actuator_trnid[act, 0])
        if m.actuator_trntype[act] == mujoco.mjtTrn.mjTRN_JOINT:
            return self._segment_of_dof(int(m.jnt_dofadr[target]))
        cables = list(self.index.cable_tendon)
        if m.actuator_trntype[act] == mujoco.mjtTrn.mjTRN_TENDON and target in cables:
            return cables.index(target) // 2 + 1
        return None

    def _dof_of_qpos(self, qpos_index: int) -> int:
        """The first DOF of the joint that owns ``qpos_index`` (-1 if none)."""
        adr = self.model.jnt_qposadr
        owners = np.nonzero(adr <= qpos_index)[0]
        return int(self.model.jnt_dofadr[owners[np.argmax(adr[owners])]]) if owners.size else -1

    def _segment_of_dof(self, dof: int) -> int | None:
        """The segment whose joints include ``dof`` (legs count with their bar's segment)."""
        if dof < 0 or dof >= self.model.nv:
            return None
        body = int(self.model.dof_bodyid[dof])
        bars = list(self.index.bar_body)
        while body not in bars and body > 0:
            body = int(self.model.body_parentid[body])
        return max(bars.index(body), 1) if body in bars else None

    # --- reading ---------------------------------------------------------------------------
    def state(self) -> State:
        """A snapshot of the current state."""
        return read_state(self.index, self.data, self.low)

    def run(self, duration_s: float, progress: bool = False) -> Trajectory:
        """Simulate ``duration_s`` more seconds, recording every ``sim.record_period_s``.

        A :class:`SimulationError` stops the run; the partial trajectory is returned with
        ``failed=True`` and ``error`` set (never as a success).
        """
        if not (isinstance(duration_s, (int, float)) and math.isfinite(duration_s) and duration_s > 0):
            raise ValueError(f"duration_s: must be a positive number of seconds, got {duration_s!r}")
        dt = self.config.sim.timestep_s
        per_sample = max(1, int(round(self.config.sim.record_period_s / dt)))
        n_samples = int(round(duration_s / dt)) // per_sample
        rows: dict[str, list] = {k: [] for k in _RAW}
        bar = _progress(n_samples, progress, f"crawl {self.terrain.label}")
        failed, error = False, ""
        # Install the control dispatcher once for the whole run, not once per control period
        # (nothing here compiles a model, which a Python callback would forbid).
        dispatching = contextlib.nullcontext() if self._native else callback.active()
        try:
            with dispatching:
                self._dispatching = not self._native
                self._record(rows)
                for _ in range(n_samples):
                    self.step(per_sample)
                    self._record(rows)
                    bar.update(1)
        except SimulationError as exc:
            failed, error = True, str(exc)
        finally:
            self._dispatching = False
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
        for key, value in (
                ("state", state),
                ("ten_length", d.ten_length[self._rec_tendons]),
                ("cable_velocity_m_s", d.ten_velocity[ix.cable_tendon]),
                ("site_xz", d.site_xpos[self._rec_sites][:, ::2]),
                ("sensordata", d.sensordata[ix.touch_adr]),
                ("com_xz_m", d.subtree_com[ix.bar_body[0]][::2].copy()),
                ("cable_filtered_command", low.filtered_commands(d.time)),
                ("cable_command", low.command.copy()),
                ("grip_state", low.grip_states),
                ("leg_lift_command", low.leg_lift.copy()),
                ("cpg_step", phase[0]),
                ("stride", phase[1])):
            rows[key].append(value)


    def _assemble(self, raw: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        """Trajectory arrays from the raw samples of :meth:`_record` (as :func:`read_state`)."""
        ix, law, n, m = self.index, self.low.law, self.index.n_segments, self.model
        state = raw.pop("state").reshape(-1, self._state_size)
        bounds = np.cumsum([1, m.nq, m.nv, m.neq])
        time, qpos, qvel, eq, mocap = np.split(state, bounds, axis=1)
        raw.update(time_s=time[:, 0], qpos=qpos, eq_active=eq.astype(self.data.eq_active.dtype),
                   mocap_pos=mocap.reshape(len(state), m.nmocap, 3))
        ten, sites = raw.pop("ten_length"), raw.pop("site_xz")
        L, strut, shear = ten[:, :2 * n], ten[:, 2 * n:3 * n], ten[:, 3 * n:]
        feet, top, bottom = sites[:, :n + 1], sites[:, n + 1:2 * n + 2], sites[:, 2 * n + 2:]
        vs, v, cf = qvel[:, ix.slide_dof], raw.pop("cable_velocity_m_s"), raw.pop("cable_filtered_command")
        out = {k: raw[k] for k in ("time_s", "qpos", "mocap_pos", "eq_active", "cable_command",
                                   "grip_state", "leg_lift_command", "com_xz_m", "cpg_step", "stride")}
        out.update(
            cable_length_m=L, cable_tension_n=impedance.cable_tension_n(L, v, cf, law),
            strut_length_m=strut, strut_force_n=impedance.strut_force_n(vs, law),
            bending_rad=qpos[:, ix.hinge_post_qpos] + qpos[:, ix.hinge_ant_qpos], shear_rad=shear,
            foot_contact=raw["sensordata"] > 0, foot_xz_m=feet,
            area_m2=physics.quad_areas_m2(top, bottom).sum(-1))
        return out


class _TickState:
    """What a high level reads at the control period, computed only when it is read.

    ``time_s`` and ``cable_length_m`` (all the hierarchy uses) are cheap; any other
    :class:`State` field computes the full snapshot once.
    """
    __slots__ = ("_sim", "_full", "time_s")

    def __init__(self, sim: "Simulation"):
        self._sim, self._full, self.time_s = sim, None, float(sim.data.time)

    @property
    def cable_length_m(self) -> np.ndarray:
        return self._sim.data.ten_length[self._sim.index.cable_tendon]

    def __getattr__(self, name: str):
        if name.startswith("_"):
            raise AttributeError(name)
        if self._full is None:
            self._full = self._sim.state()
        return getattr(self._full, name)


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
