"""The simulation core: one caterpillar's model, data and low level, shared by every entry point.

:class:`Core` owns what :class:`caterpillar_mj.Simulation` (run loop and recorder) and the
dm-control suite's :class:`caterpillar_mj.suite.Physics` both need:

* compiling the model (:meth:`Core.compile`) and binding the low-level controller of the
  configured backend (``controller.backend``: ``callback`` registers the Python element law
  with :mod:`caterpillar_mj.mjcb`; ``native`` writes commands into MuJoCo's actuators);
* the reset sequence (:meth:`perturb_struts`, :meth:`reset_controller`, :meth:`start`):
  initial-pose noise, the low level at rest, ``mj_forward`` with no Python callback, every
  foot locked where it stands, then the high level's first commands;
* the control tick (:meth:`tick`): leg and grip state machines, touchdown / lift-off events,
  then the high level's commands;
* stepping (:meth:`step`) with the callback slot handled for the backend, and the
  divergence guard (:meth:`screen`, :meth:`check`) with its limits (module constants).

The core steps only physics; *when* the control tick runs is the caller's loop (the
simulation's fixed control period, or dm-control's ``before_step``).
"""

from __future__ import annotations

import contextlib
import copy
import dataclasses
import math
from typing import Iterator, Protocol, Sequence

import mujoco
import numpy as np

from . import laws, mjcb
from . import views
from .builder import build_model
from .config import Config
from .control import gravity
from .control.lowlevel import LowLevelController
from .terrain import Terrain

#: A cable longer than this multiple of its relaxed rest length means the simulation failed.
CABLE_OVERSTRETCH = 3.0
#: Cheap screening runs the full :meth:`Core.check` once a cable passes this fraction of the
#: overstretch limit (so the limit itself is never missed between screenings).
SCREEN_FRACTION = 2.5 / CABLE_OVERSTRETCH
#: The body has left the terrain when every bar midpoint is farther than this many
#: (bar length + leg length) from the surface.
LEFT_TERRAIN_BODY_HEIGHTS = 3.0
#: While a foot is locked the (costly) left-the-terrain check runs at this period (s);
#: with no foot locked it runs every control period.
TERRAIN_CHECK_S = 0.2


class SimulationError(RuntimeError):
    """The simulation diverged or reached a physically absurd state.

    Attributes:
        time_s: simulated time of the failure (s); segment: the segment involved (1..N) or
        None; cause: a short tag (``nan``, ``bad_qacc``, ``bad_ctrl``, ``overflow``,
        ``cable_overstretch``, ``left_terrain``, ``mujoco_error``).
    """

    def __init__(self, message: str, time_s: float, segment: int | None = None, cause: str = ""):
        self.time_s, self.segment, self.cause = time_s, segment, cause
        where = f", segment H{segment}" if segment is not None else ""
        super().__init__(f"t = {time_s:.4f} s{where}: {message}")


@dataclasses.dataclass
class State:
    """A snapshot of the caterpillar (SI units). Cable arrays (2N,), segment arrays (N,), legs (N+1,).

    ``cable_tension_n`` is the tension each cable applied in the last physics step (as
    ``cable_length_m`` and ``cable_velocity_m_s``, read after ``mj_step``, are those the step
    used; :func:`cable_tensions_n`); ``strut_force_n`` is F_s0 - C_strut v of the strut
    velocities now.
    """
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
    gravity_m_s2: np.ndarray = None   # (N+1, 3) gravity sensors in their bars' frames (NaN: none)
    bar_axis_xz: np.ndarray | None = None      # (N+1, 2) orientation sensors (world x, z)
    grip_normal_xz: np.ndarray | None = None   # (N+1, 2) surface normal felt at each grip


def cable_tensions_n(index: views.ModelIndex, sensordata: np.ndarray, stepped,
                     length_m: np.ndarray, velocity_m_s: np.ndarray, cf: np.ndarray,
                     law: laws.ElementLaw) -> np.ndarray:
    """The tension (N) each cable applied in the last physics step, (..., 2N).

    Of one world, or of rows of worlds (every argument with a leading axis; ``stepped`` (k,)).
    Where ``stepped`` (a physics step ran since the reset), MuJoCo's tension sensors
    (:func:`views.applied_cable_tensions_n`); at a reset state, the law there
    (:func:`laws.cable_tension_n` of ``length_m``, ``velocity_m_s`` and the filtered command
    ``cf``), which is what the first step applies: the callback backend's reset runs
    ``mj_forward`` without the law, so its sensors hold nothing yet.
    """
    sensed = views.applied_cable_tensions_n(index, sensordata)
    stepped = np.asarray(stepped)
    if stepped.all():
        return sensed
    at_reset = laws.cable_tension_n(length_m, velocity_m_s, cf, law)
    return np.where(stepped[..., None], sensed, at_reset)


def read_state(index: views.ModelIndex, data: mujoco.MjData, low: LowLevelController,
               stepped: bool = True) -> State:
    """Snapshot of the caterpillar in ``data`` (``stepped``: a physics step ran since the
    reset, see :func:`cable_tensions_n`)."""
    ix, d, law = index, data, low.law
    L = views.cable_lengths_m(ix, d)
    v = views.cable_velocities_m_s(ix, d)
    cf = low.filtered_commands(d.time)
    beta = views.shear_angles_rad(ix, d)
    vs = views.strut_velocities_m_s(ix, d)
    return State(
        time_s=float(d.time), cable_length_m=L, cable_velocity_m_s=v,
        cable_tension_n=cable_tensions_n(ix, d.sensordata, stepped, L, v, cf, law),
        cable_command=low.command.copy(), cable_filtered_command=cf,
        strut_length_m=views.strut_lengths_m(ix, d),
        strut_force_n=laws.strut_force_n(vs, law),
        bending_rad=views.bending_angles_rad(ix, d), shear_rad=beta,
        internal_torque_n_m=laws.shear_torque_n_m(beta, law),
        grip_state=low.grip_states, leg_lift_command=low.leg_lift.copy(),
        foot_contact=views.foot_contacts(ix, d), foot_xz_m=views.foot_positions_xz(ix, d),
        bar_mid_xz_m=views.bar_mid_xz(ix, d), bar_pitch_rad=views.bar_pitch_rad(ix, d),
        com_xz_m=views.centre_of_mass_xz(ix, d),
        area_m2=float(views.segment_areas_m2(ix, d).sum()),
        gravity_m_s2=views.gravity_in_bars(ix, d),
        bar_axis_xz=views.bar_axis_xz(ix, d), grip_normal_xz=low.grip_normal.copy(),
    )


class HighLevel(Protocol):
    """What the core expects of a high-level controller."""

    def reset(self, state: State) -> tuple[np.ndarray, np.ndarray]: ...

    def update(self, state: State, touchdowns: Sequence[int],
               liftoffs: Sequence[int]) -> tuple[np.ndarray, np.ndarray]:
        """Return (cable commands (2N,) in [0, 1], leg lift commands (N+1,) bool).

        Returning the very tuple object of the previous call means "unchanged" (the core
        then skips applying it); return a new tuple after changing any array.

        Optionally a high level also has ``idle_until_s() -> float``: a time (s) before
        which, without a touchdown, :meth:`update` would return its previous tuple; the core
        then does not call it.
        """


def is_idle(high: HighLevel, touchdowns: Sequence[int], time_s: float) -> bool:
    """``high.update`` would return its previous output unchanged at ``time_s`` (s): no
    touchdown, and before the high level's ``idle_until_s()`` where it has one."""
    idle = getattr(high, "idle_until_s", None)
    return not touchdowns and idle is not None and time_s < idle()


def make_low_level(config: Config, index: views.ModelIndex, terrain: Terrain,
                   model: mujoco.MjModel, data: mujoco.MjData,
                   legs=None, dynprm=None) -> LowLevelController:
    """The low-level controller of ``config.controller.backend`` for ``data`` (``legs``: a
    row of a shared leg bank, see :class:`LowLevelController`; ``dynprm``: where a native
    controller sets its filter time constants, by default ``model.actuator_dynprm``)."""
    if config.controller.backend == "native":
        from .control.native import NativeLowLevelController
        return NativeLowLevelController(config, index, terrain, model, data, legs, dynprm)
    return LowLevelController(config, index, terrain, legs)


class Core:
    """One caterpillar in one ``MjModel`` / ``MjData`` pair (see the module docstring).

    Args:
        config: model parameters.
        terrain: the surface the model was built on.
        model, data: the compiled model (:meth:`compile`) and its data; the core does not
            own them (a dm-control ``Physics`` may).
        forward: what runs ``mj_forward`` on ``data`` at a reset (None: ``mj_forward``; a
            batch world: its engine's forward of that world).

    Attributes:
        index: element ids of the model. low: the low-level controller. events: list of
        (time_s, ``touchdown`` | ``liftoff``, leg) since the last :meth:`reset_controller`.
        step_count: physics steps since then.
    """

    def __init__(self, config: Config, terrain: Terrain, model: mujoco.MjModel,
                 data: mujoco.MjData, index: views.ModelIndex | None = None,
                 low: LowLevelController | None = None, forward=None):
        self.config, self.terrain, self.model, self.data = config, terrain, model, data
        # mj_forward of this core's data (a batch world: its engine's forward of that world)
        self._forward = forward
        self.index = index if index is not None else views.ModelIndex.from_model(model)
        self.native = config.controller.backend == "native"
        self.low = low if low is not None else make_low_level(config, self.index, terrain,
                                                              model, data)
        if not self.native:
            mjcb.register(data, self.low)
        self._registered = not self.native
        dt = config.sim.timestep_s
        g = config.geometry
        self.steps_per_control = max(1, int(round(config.sim.control_period_s / dt)))
        self.max_height_m = LEFT_TERRAIN_BODY_HEIGHTS * (g.bar_length_m + g.leg_length_m)
        self.overstretch_m = CABLE_OVERSTRETCH * config.cable.rest_length_relaxed_m
        self._screen_length_m = SCREEN_FRACTION * self.overstretch_m
        self._terrain_check_steps = max(1, int(round(TERRAIN_CHECK_S / dt)))
        # Views into MjData (its arrays never move): warning counts, qpos, qvel, tendon lengths
        # (a world of a batch engine has no warning counters: its engine screens it)
        warning = getattr(data, "warning", None)
        self._screen_views = (warning.number if warning is not None else np.zeros(1),
                              data.qpos, data.qvel, data.ten_length)
        self._dispatching = False
        self._last_out = None
        self.events: list[tuple[float, str, int]] = []
        self.step_count = 0
        self._next_terrain_check = 0

    @staticmethod
    def compile(config: Config, terrain: Terrain, spec_hook=None) -> mujoco.MjModel:
        """``build_model(config, terrain)`` after checking that the body fits the terrain."""
        g = config.geometry
        terrain.check_fits(g.n_segments * g.strut_length_m)
        return build_model(config, terrain, spec_hook)

    def copy_to(self, model: mujoco.MjModel, data: mujoco.MjData) -> "Core":
        """A core on another ``MjData`` (a copy of this one's) with a copy of the controller
        state; the config, terrain and index are shared (immutable)."""
        memo = {id(self.config): self.config, id(self.terrain): self.terrain,
                id(self.index): self.index, id(self.low.law): self.low.law,
                id(self.data): data, id(self.model): model}
        low = copy.deepcopy(self.low, memo)
        low.rebind(model, data)
        new = Core(self.config, self.terrain, model, data, self.index, low)
        new.events, new.step_count = list(self.events), self.step_count
        new._next_terrain_check = self._next_terrain_check
        return new

    def close(self) -> None:
        """Unregister the callback law (idempotent)."""
        if self._registered:
            mjcb.unregister(self.data)
            self._registered = False

    # --- reset -------------------------------------------------------------------------------
    def perturb_struts(self, rng: np.random.Generator | np.random.RandomState,
                       noise_m: float) -> None:
        """Add N(0, noise_m) to every strut length (m): struts lie along the straight run-up
        where every terrain starts, so the feet stay on the surface."""
        if noise_m > 0:
            self.data.qpos[self.index.slide_qpos] += rng.normal(0.0, noise_m,
                                                                self.index.n_segments)

    def reset_controller(self) -> None:
        """Low level to rest at the current pose: stance commands, legs lowered, ``mj_forward``
        with no Python callback, and every foot locked where it stands."""
        self.begin_reset()
        if self._forward is not None:
            self._forward()
        else:
            with mjcb.suspended():
                mujoco.mj_forward(self.model, self.data)
        self.finish_reset()

    def begin_reset(self) -> None:
        """First half of :meth:`reset_controller`: the low level at rest, counters cleared
        (a batch runs one ``mj_forward`` for all its worlds, then :meth:`finish_reset`)."""
        self.low.reset(self.data.time)
        self.step_count = 0
        self._next_terrain_check = 0
        self.events = []
        self._last_out = None

    def finish_reset(self) -> None:
        """Second half of :meth:`reset_controller` (after ``mj_forward``): every foot locked."""
        self.low.initial_grips(self.data)

    def start(self, high: HighLevel | None) -> None:
        """Apply the high level's first commands (after :meth:`reset_controller`)."""
        if high is not None:
            self.apply(*high.reset(self.state()))

    def state(self) -> State:
        """A snapshot of the current state."""
        return read_state(self.index, self.data, self.low, self.step_count > 0)

    def cable_tensions_n(self) -> np.ndarray:
        """(2N,) tension (N) each cable applied in the last physics step (:func:`cable_tensions_n`)."""
        ix, d, low = self.index, self.data, self.low
        if self.step_count > 0:   # the common case (every recorded sample): the sensors alone
            return views.applied_cable_tensions_n(ix, d.sensordata)
        return cable_tensions_n(ix, d.sensordata, False, views.cable_lengths_m(ix, d),
                                views.cable_velocities_m_s(ix, d), low.filtered_commands(d.time),
                                low.law)

    # --- control -----------------------------------------------------------------------------
    def apply(self, cables, legs, lifts: list | None = None) -> None:
        """Cable commands (2N,) in [0, 1] and leg lift commands (N+1,) from now on.

        Args:
            lifts: a batch's list that collects the changed leg commands as (bank world,
                commands, time) for one :meth:`LegBank.set_lifts` of every world; None: set
                them now.
        """
        t = self.data.time
        self.low.set_cable_commands(cables, t)
        if lifts is None:
            self.low.set_leg_commands(legs, t)
        else:
            lift = self.low.changed_lift(legs)
            if lift is not None:
                lifts.append((self.low.world, lift, t))

    def tick(self, high: HighLevel | None = None, lifts: list | None = None,
             deferred: list | None = None, gravity_shares=None) -> tuple[list[int], list[int]]:
        """One control tick: legs and grips, events, then ``high``'s commands (if given;
        ``lifts``, ``deferred`` and ``gravity_shares`` as in :meth:`after_legs`).

        Returns:
            (touchdowns, lift-offs) of this tick (leg indices).
        """
        touchdowns, liftoffs = self.low.update_legs(self.data)
        self.after_legs(high, touchdowns, liftoffs, lifts, deferred, gravity_shares)
        return touchdowns, liftoffs

    def after_legs(self, high: HighLevel | None, touchdowns: list[int],
                   liftoffs: list[int], lifts: list | None = None,
                   deferred: list | None = None, gravity_shares=None) -> None:
        """The rest of :meth:`tick` once the legs have moved: the events, then ``high``'s
        commands (a batch moves every world's legs at once, then calls this per world).

        Args:
            lifts: as in :meth:`apply`.
            deferred: a batch's list: a high level that has ``begin_update`` appends
                ``(core, high, pending commands)`` to it, and the batch makes every world's
                cable commands in one call (:func:`.control.hierarchy.cable_commands`), then
                calls ``finish_update`` and :meth:`apply_output`; None: all of it here.
            gravity_shares: the (pull, tip) shares of this world's gravity sensors where a
                batch computed them for all its worlds (:class:`TickState`).
        """
        if touchdowns or liftoffs:
            t = float(self.data.time)
            self.events.extend((t, "touchdown", j) for j in touchdowns)
            self.events.extend((t, "liftoff", j) for j in liftoffs)
        if high is None or is_idle(high, touchdowns, self.data.time):
            return   # (idle: the high level would return its last output unchanged)
        state = TickState(self, gravity_shares)
        if deferred is not None and hasattr(high, "begin_update"):
            deferred.append((self, high, high.begin_update(state, touchdowns)))
            return
        self.apply_output(high.update(state, touchdowns, liftoffs), lifts)

    def apply_output(self, out: tuple[np.ndarray, np.ndarray], lifts: list | None = None) -> None:
        """Apply a high level's output tuple unless it is the very tuple applied last
        (the high level's "unchanged")."""
        if out is not self._last_out:
            self._last_out = out
            self.apply(*out, lifts=lifts)

    # --- stepping ----------------------------------------------------------------------------
    @contextlib.contextmanager
    def dispatching(self) -> Iterator[None]:
        """Keep the control dispatcher installed for a whole run (callback backend), instead
        of once per :meth:`step`; nothing may compile a model meanwhile."""
        if self.native:
            yield
            return
        with mjcb.active():
            self._dispatching = True
            try:
                yield
            finally:
                self._dispatching = False

    def step(self, n: int) -> None:
        """Advance ``n`` physics steps (no control tick), then :meth:`screen`.

        Raises:
            SimulationError: MuJoCo stopped (e.g. its arena is full) or :meth:`check` failed.
        """
        m, d = self.model, self.data
        t_before = d.time
        try:
            if self.native:   # the laws are MuJoCo actuators: no Python callback may run
                if mujoco.get_mjcb_control() is None:
                    mujoco.mj_step(m, d, nstep=n)
                else:
                    with mjcb.suspended():
                        mujoco.mj_step(m, d, nstep=n)
            elif self._dispatching:
                mujoco.mj_step(m, d, nstep=n)
            else:
                with mjcb.active():
                    mujoco.mj_step(m, d, nstep=n)
        except mujoco.FatalError as exc:   # e.g. arena (memory) exhausted mid-step
            raise SimulationError(f"MuJoCo stopped: {str(exc).splitlines()[0]}", t_before,
                                  cause="mujoco_error") from None
        self.step_count += n
        self.screen(t_before)

    # --- divergence guard --------------------------------------------------------------------
    def screen(self, t_before: float) -> None:
        """Cheap screening after every batch of steps: the full :meth:`check` runs when MuJoCo
        raised any warning, a position or velocity is not finite, a cable is near its length
        limit, no foot is locked, or the periodic terrain check is due (so a healthy crawl
        skips most of its cost, and every cause is still detected within one control period)."""
        warnings, qpos, qvel, lengths = self._screen_views
        if (warnings.any() or not math.isfinite(qpos.sum() + qvel.sum())
                or lengths[self.index.cable_tendon].max() > self._screen_length_m
                or self.step_count >= self._next_terrain_check
                or not self.low.any_locked()):   # free body: may leave the terrain
            self.check(t_before)

    def check(self, t_before: float) -> None:
        """Raise :class:`SimulationError` on divergence or an absurd state, naming the time,
        the segment and the cause.

        ``t_before`` is the time before the last batch of steps (MuJoCo resets the data on
        bad accelerations, so ``data.time`` is then no longer valid).
        """
        d, ix = self.data, self.index
        if getattr(d, "warning", None) is not None:   # (a batch world: its engine screens)
            self._check_warnings(t_before)
        if not (np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel))):
            raise SimulationError("non-finite positions or velocities", t_before, cause="nan")
        lengths = d.ten_length[ix.cable_tendon]
        if np.any(lengths > self.overstretch_m):
            i = int(np.argmax(lengths)) // 2 + 1
            raise SimulationError(f"cable length {lengths.max() * 1e3:.2f} mm exceeds "
                                  f"{CABLE_OVERSTRETCH:g} x the relaxed rest length",
                                  float(d.time), segment=i, cause="cable_overstretch")
        if self.step_count < self._next_terrain_check and self.low.any_locked():
            # The terrain projection is the costly part: while a foot is locked (pinned to
            # the surface, so the body cannot be far from it) only every TERRAIN_CHECK_S;
            # with no foot locked every time.
            return
        self._next_terrain_check = self.step_count + self._terrain_check_steps
        _, _, height = self.terrain.project(views.bar_mid_xz(ix, d))
        error = self.terrain_error(height)
        if error is not None:
            raise error

    def terrain_error(self, height_m: np.ndarray) -> SimulationError | None:
        """The error for bar midpoints at ``height_m`` (N+1,) (m) from the surface, if every
        one is farther than ``max_height_m`` (the body left the terrain), else None."""
        if (np.abs(height_m) > self.max_height_m).all():
            return SimulationError(f"the body left the terrain ({np.abs(height_m).min() * 1e3:.1f} "
                                   "mm from the surface)", float(self.data.time),
                                   cause="left_terrain")
        return None

    def _check_warnings(self, t_before: float) -> None:
        """The part of :meth:`check` that reads MuJoCo's warning counters."""
        m, d, W = self.model, self.data, mujoco.mjtWarning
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
            name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_ACTUATOR, act) or str(act)
            raise SimulationError(f"NaN, Inf or huge control of actuator {name} (MuJoCo zeroed "
                                  "the controls)", t_before, self._segment_of_actuator(act),
                                  cause="bad_ctrl")
        for w, what in ((W.mjWARN_CNSTRFULL, "constraint"), (W.mjWARN_CONTACTFULL, "contact")):
            if d.warning[w].number > 0:
                raise SimulationError(f"MuJoCo's {what} buffer overflowed", t_before, cause="overflow")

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


class TickState:
    """What a high level reads at the control tick, computed only when it is read.

    ``time_s``, ``cable_length_m`` and what the stance fitting and the gravity reflex read
    (``grip_state``, ``grip_normal_xz``, ``bar_axis_xz``, ``gravity_m_s2``,
    ``gravity_shares``) are cheap; any
    other :class:`State` field computes the full snapshot once.
    """
    __slots__ = ("_core", "_full", "_shares", "time_s")

    def __init__(self, core: Core, gravity_shares: tuple[np.ndarray, np.ndarray] | None = None):
        self._core, self._full, self.time_s = core, None, float(core.data.time)
        self._shares = gravity_shares

    @property
    def cable_length_m(self) -> np.ndarray:
        return self._core.data.ten_length[self._core.index.cable_tendon]

    @property
    def gravity_m_s2(self) -> np.ndarray:
        """The wave gait's gravity sensors (cheap: no full snapshot)."""
        return views.gravity_in_bars(self._core.index, self._core.data)

    @property
    def gravity_shares(self) -> tuple[np.ndarray, np.ndarray]:
        """(pull, tip) shares of g at each bar (:func:`.control.gravity.shares`), (N+1,)
        each: as a batch computed them for all its worlds, or from this world's sensors."""
        if self._shares is None:
            self._shares = gravity.shares(self.gravity_m_s2)
        return self._shares

    # what the stance fitting reads at a touchdown (cheap: no full snapshot)
    @property
    def grip_state(self) -> np.ndarray:
        return self._core.low.grip_states

    @property
    def grip_normal_xz(self) -> np.ndarray:
        return self._core.low.grip_normal.copy()

    @property
    def bar_axis_xz(self) -> np.ndarray:
        return views.bar_axis_xz(self._core.index, self._core.data)

    def __getattr__(self, name: str):
        if name.startswith("_"):
            raise AttributeError(name)
        if self._full is None:
            self._full = self._core.state()
        return getattr(self._full, name)
