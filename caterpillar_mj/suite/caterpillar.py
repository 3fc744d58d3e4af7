"""Caterpillar domain of the dm-control suite: crawl and climb with the thesis robot.

One module plus its generated MJCF, in the layout of ``dm_control/suite/swimmer.py``:
``SUITE``, task factories with dm-control's signature, a :class:`Physics` subclass
of read-only accessors and one :class:`Caterpillar` task.

Tasks (all tagged ``no_reward_visualization``: the model has none of the
``self``/``effector``/``target`` materials that dm-control recolours):

===================== ========================== ============================================
task                  terrain                    what is asked
===================== ========================== ============================================
``crawl``             ``flat``                   crawl forward on level ground (thesis ch. 8)
``climb_incline``     ``incline:angle_deg=30``   crawl onto and up a 30 degree slope
``climb_vertical``    ``vertical``               crawl onto and up a vertical wall
``crawl_curved``      ``curved``                 crawl over a bump (concave, convex, concave)
``crawl_upside_down`` ``upside_down``            crawl along the underside of a ceiling
===================== ========================== ============================================

Factories take ``(time_limit=30.0, random=None, environment_kwargs=None)`` like every
dm-control task, plus keyword-only ``action_mode`` (``"hierarchy"`` default, or
``"direct"``) and ``config`` (a :class:`caterpillar_mj.Config`; default
``models/caterpillar.yaml``). The agent acts every control period,
``config.sim.control_period_s`` (2.5 ms by default: ``n_sub_steps`` =
control period / ``sim.timestep_s`` physics steps per action).

Actions
-------
``hierarchy`` (default): the CPG and segment ganglia of
:class:`caterpillar_mj.control.hierarchy.HighLevelController` run inside the task
and the action modulates them. The zero action (the middle of the spec) gives
scales of exactly 1.0: the thesis crawl.

===== ============= ======== ============================================================
index name          range    meaning
===== ============= ======== ============================================================
0     ``frequency`` [-1, 1]  stride-frequency scale ``2 ** a`` (0.5 .. 2): the timed commands
                             of each CPG step run that much faster
1     ``amplitude`` [-1, 1]  contraction-amplitude scale ``1 + a / 2`` (0.5 .. 1.5) on the
                             shrink and hold commands (the scaled command is clipped to [0, 1])
===== ============= ======== ============================================================

``direct``: the agent is the whole high level (learn your own gait); the thesis
hierarchy is available as :func:`reference_policy`.

============ ============================ ======= ================================================
index        name                         range   meaning
============ ============================ ======= ================================================
0 .. 2N-1    ``cable_i_top``,             [0, 1]  cable commands c (dimensionless): rest length
             ``cable_i_bottom`` (i=1..N)          and stiffness of the impedance law, low-pass
                                                  filtered (``cable.filter_tau_s``); 0 relaxed,
                                                  1 fully shrunk; ordered top/bottom per segment
2N .. 3N     ``leg_j_lift`` (j=0..N)      [0, 1]  leg command: > 0.5 lifts leg j (releases its
                                                  grip), <= 0.5 lowers it (locks on contact)
============ ============================ ======= ================================================

With the default N = 8 segments: 16 cable and 9 leg entries, 25 in all.

Bad actions: a wrong shape, a non-numeric or a non-finite (NaN, inf) entry raises
:class:`ActionError` (a ``ValueError``) naming the action entry, before anything is
changed; finite values outside the bounds are clipped to the spec, as documented here.

Observations
------------
An ``OrderedDict`` of float64 arrays (N segments, N + 1 bars/legs):

======================== ====== ======= ==================================================
key                      shape  unit    meaning
======================== ====== ======= ==================================================
``cable_length``         (2N,)  m       cable lengths, top/bottom per segment
``cable_velocity``       (2N,)  m/s     cable lengthening rates
``cable_tension``        (2N,)  N       cable tensions of the impedance law (>= 0)
``cable_command``        (2N,)  1       low-pass-filtered cable commands in [0, 1]
``strut_length``         (N,)   m       strut lengths (bar midpoint to bar midpoint)
``bending``              (N,)   rad     bending angles theta_i (> 0: top cable longer)
``shear``                (N,)   rad     shear angles beta_i (0 for a trapezoid)
``foot_contact``         (N+1,) 1       1 where foot j touches the terrain, else 0
``grip_state``           (N+1,) 1       grip state machine (thesis Fig. 7.4): 0 lifted,
                                        1 lowering, 2 locked, 3 lifting
``orientation``          (1,)   rad     mean over bars of the angle from the local surface
                                        tangent to the bar's anterior axis (> 0: toward the
                                        surface normal, away from the surface)
``velocity``             (1,)   m/s     ds/dt of the centre of mass, s = arc length along the
                                        terrain surface of its nearest surface point
``height``               (1,)   m       distance of the centre of mass from the surface
``cpg_step``             (1,)   1       hierarchy mode only: CPG step (1 .. N+1) of the newest
                                        stride; 0 before the first stride
``cpg_phase``            (1,)   s       hierarchy mode only: CPG time within that step (time
                                        since the step began, times the frequency scale)
======================== ====== ======= ==================================================

Reward and termination
----------------------
``reward = rewards.tolerance(velocity, bounds=(1.5e-3, inf), margin=1.5e-3,
value_at_margin=0, sigmoid="linear")``, i.e. ``clip(velocity / 1.5 mm/s, 0, 1)``:
full reward from 1.5 mm/s (77 % of the thesis model's 1.94 mm/s, Table 8.1), none
for standing still or going backwards. ``task.reward_terms`` logs the reward
(``velocity``) beside shaping terms that are not added to it: ``upright``
(tolerance of ``orientation`` within +-0.35 rad), ``grip`` (fraction of feet
locked) and ``effort`` (mean filtered cable command).

An episode ends with discount 0 and ``task.termination_reason`` set when no foot
has been locked for 0.05 s, when the centre of mass is more than 3 bar lengths from
the surface (the ``detached`` rule of :mod:`caterpillar_mj.metrics`), or when the
simulation fails (MuJoCo warning, non-finite state, cable stretched past 3 x its
relaxed rest length: :attr:`Physics.failure`). Otherwise it ends at the time limit
with discount 1.

Physics callback
----------------
The impedance law of :class:`caterpillar_mj.control.lowlevel.LowLevelController` runs
in MuJoCo's control callback at every physics step through
:mod:`caterpillar_mj.control.callback`. Each :class:`Physics` owns its low level,
registered for its own ``MjData`` and unregistered on :meth:`Physics.free`, on
garbage collection and when its data is replaced; :meth:`Physics.copy` gets its own
copy; compilation always runs with no Python callback installed. So several
environments, copies and renderers coexist in one process.
"""

from __future__ import annotations

import collections
import copy as _copy
import dataclasses
import math
import weakref

import mujoco as _mujoco
import numpy as np
from dm_control import mujoco
from dm_control.rl import control
from dm_control.suite import base
from dm_control.utils import containers, rewards
from dm_env import specs

from .. import names
from .. import physics as views
from ..builder import build_model, build_xml
from ..config import Config, default_config
from ..control import callback
from ..control.hierarchy import HighLevelController
from ..control.legs import Grip
from ..control.lowlevel import LowLevelController
from ..metrics import THESIS
from ..simulation import SimulationError, State, read_state
from ..terrain import Terrain, parse_terrain

_DEFAULT_TIME_LIMIT_S = 30.0

ACTION_MODES = ("hierarchy", "direct")

#: Full reward from this velocity along the surface (m/s): 77 % of the thesis model's
#: 1.94 mm/s (Table 8.1), so that the reference crawl earns it without tuning.
TARGET_VELOCITY_M_S = 1.5e-3
THESIS_VELOCITY_M_S = THESIS["velocity_m_s"]

#: Standard deviation of the initial strut-length perturbation (m): 0.02 mm, 0.45 % of
#: the 4.45 mm stance length; enough to make episodes differ, too small to disturb the gait.
INITIAL_NOISE_M = 2.0e-5

#: An episode ends when no foot has been locked for this long (s). Free fall for 0.05 s
#: drops a body 12 mm (2.5 bar lengths); random leg commands release every foot at once
#: for one control period now and then (each re-locks at the next touchdown), which
#: must not end the episode.
UNLOCKED_GRACE_S = 0.05
#: ... or when the centre of mass is farther than this many bar lengths from the surface
#: (the ``detached`` rule of :mod:`caterpillar_mj.metrics`).
DETACH_BAR_LENGTHS = 3.0
#: A cable longer than this multiple of its relaxed rest length means the simulation has
#: failed (same limit as :class:`caterpillar_mj.Simulation`).
CABLE_OVERSTRETCH = 3.0

# Hierarchy-mode action -> modulation (cpg.Modulation documents these ranges).
_FREQUENCY_BASE = 2.0          # frequency_scale = 2 ** a: 0.5 .. 2
_AMPLITUDE_GAIN = 0.5          # amplitude_scale = 1 + a / 2: 0.5 .. 1.5
_UPRIGHT_BOUND_RAD = 0.35      # ~20 degrees: the bend of a crawling body stays well inside

_STATE_SIG = _mujoco.mjtState.mjSTATE_INTEGRATION

SUITE = containers.TaggedTasks()


class ActionError(ValueError):
    """An action has the wrong shape or a non-numeric / non-finite entry."""


def get_model_and_assets(config: Config | None = None, terrain: "str | Terrain" = "flat"
                         ) -> tuple[str, dict]:
    """The MJCF text of the caterpillar on ``terrain`` and its (empty) assets dict."""
    return build_xml(config, terrain), {}


# --- task factories -------------------------------------------------------------------------

@SUITE.add("no_reward_visualization")
def crawl(time_limit=_DEFAULT_TIME_LIMIT_S, random=None, environment_kwargs=None, *,
          action_mode="hierarchy", config=None):
    """Crawl forward on flat ground (thesis chapter 8)."""
    return make_environment("flat", time_limit, random, environment_kwargs,
                            action_mode=action_mode, config=config)


@SUITE.add("no_reward_visualization")
def climb_incline(time_limit=_DEFAULT_TIME_LIMIT_S, random=None, environment_kwargs=None, *,
                  action_mode="hierarchy", config=None):
    """Crawl from a flat run-up onto a 30 degree slope and up it."""
    return make_environment("incline:angle_deg=30", time_limit, random, environment_kwargs,
                            action_mode=action_mode, config=config)


@SUITE.add("no_reward_visualization")
def climb_vertical(time_limit=_DEFAULT_TIME_LIMIT_S, random=None, environment_kwargs=None, *,
                   action_mode="hierarchy", config=None):
    """Crawl from a flat run-up onto a vertical wall and up it."""
    return make_environment("vertical", time_limit, random, environment_kwargs,
                            action_mode=action_mode, config=config)


@SUITE.add("no_reward_visualization")
def crawl_curved(time_limit=_DEFAULT_TIME_LIMIT_S, random=None, environment_kwargs=None, *,
                 action_mode="hierarchy", config=None):
    """Crawl over a bump of concave and convex arcs."""
    return make_environment("curved", time_limit, random, environment_kwargs,
                            action_mode=action_mode, config=config)


@SUITE.add("no_reward_visualization")
def crawl_upside_down(time_limit=_DEFAULT_TIME_LIMIT_S, random=None, environment_kwargs=None, *,
                      action_mode="hierarchy", config=None):
    """Crawl along the underside of a horizontal ceiling, held by the grips alone."""
    return make_environment("upside_down", time_limit, random, environment_kwargs,
                            action_mode=action_mode, config=config)


def make_environment(terrain: "str | Terrain", time_limit: float = _DEFAULT_TIME_LIMIT_S,
                     random=None, environment_kwargs: dict | None = None, *,
                     action_mode: str = "hierarchy", config: Config | None = None
                     ) -> control.Environment:
    """A caterpillar environment on any terrain (the task factories call this).

    Args:
        terrain: terrain string (``flat``, ``incline:angle_deg=45``, ...) or Terrain.
        time_limit: episode length (s of simulated time).
        random: seed or ``numpy.random.RandomState`` of the task (all its randomness).
        environment_kwargs: passed to ``dm_control.rl.control.Environment``. The control
            timestep defaults to ``config.sim.control_period_s`` unless ``control_timestep``
            or ``n_sub_steps`` is given.
        action_mode: ``"hierarchy"`` or ``"direct"`` (see the module docstring).
        config: model parameters (default ``models/caterpillar.yaml``).

    Raises:
        ValueError: unknown ``action_mode``; ConfigError / TerrainError for bad parameters.
    """
    config = config or default_config()
    task = Caterpillar(action_mode=action_mode, random=random)
    physics = Physics.from_config(config, terrain)
    kwargs = dict(environment_kwargs or {})
    if "n_sub_steps" not in kwargs:
        kwargs.setdefault("control_timestep", config.sim.control_period_s)
    kwargs.setdefault("legacy_step", False)   # as Physics.from_config: matches Simulation
    return control.Environment(physics, task, time_limit=time_limit, **kwargs)


# --- physics --------------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class SurfaceState:
    """The body relative to the terrain surface (SI units).

    Attributes:
        s_m: arc length along the surface of the centre of mass's nearest surface point.
        height_m: signed distance of the centre of mass from the surface (> 0 body side).
        velocity_m_s: ds/dt of the centre of mass.
        orientation_rad: mean over bars of the angle from the local surface tangent to the
            bar's anterior axis (> 0: toward the surface normal).
    """
    s_m: float
    height_m: float
    velocity_m_s: float
    orientation_rad: float


class Physics(mujoco.Physics):
    """dm-control physics of the caterpillar, with its low-level controller.

    Build it with :meth:`from_config`. The low level (cable impedance, strut pressure,
    internal torque, leg servos, grips) belongs to the physics: it runs in MuJoCo's
    control callback at every step, so ``physics.step()`` alone already applies the
    element laws; commands come from the task through :attr:`low`. Pickling keeps only
    the ``MjData`` (as in dm-control): an unpickled physics has no low level.

    Attributes:
        config: model parameters (None for a physics made from bare XML).
        terrain: the surface.
        low: the :class:`LowLevelController` registered for this physics's ``MjData``.
        model_index: element ids of the model (:class:`caterpillar_mj.physics.ModelIndex`).
        failure: the :class:`caterpillar_mj.SimulationError` of a failed step (the state was
            rolled back to before that step), or None; cleared by :meth:`reset`.
    """

    config: Config | None = None
    terrain: Terrain | None = None
    low: LowLevelController | None = None
    model_index: views.ModelIndex | None = None
    failure: SimulationError | None = None
    _finalizer: weakref.finalize | None = None

    # --- construction and lifetime -----------------------------------------------------------
    @classmethod
    def from_config(cls, config: Config | None = None, terrain: "str | Terrain" = "flat"
                    ) -> "Physics":
        """Compile the model of ``build_model(config, terrain)`` and attach a fresh low level,
        at rest.

        The model is compiled from the ``MjSpec`` (as :class:`caterpillar_mj.Simulation` does),
        not from its MJCF text: the text rounds numbers (inertias to 6 digits), and the same
        config and seed must give bit-identical trajectories here and there.

        Args:
            config: model parameters (default ``models/caterpillar.yaml``).
            terrain: terrain string or Terrain.
        """
        config = config or default_config()
        terrain = parse_terrain(terrain)
        g = config.geometry
        terrain.check_fits(g.n_segments * g.strut_length_m)
        with callback.suspended():   # no model compiles while a Python callback is installed
            model = build_model(config, terrain)
        physics = cls.from_model(mujoco.wrapper.MjModel(model))
        # No trailing mj_step1: the control period then reads the same (one physics step
        # old) derived quantities as Simulation's, e.g. a foot's position when its grip
        # locks, so both give bit-identical trajectories. Set it True for fresh ones.
        physics.legacy_step = False
        physics._install(config, terrain,
                         LowLevelController(config, physics.model_index, terrain))
        physics.reset()
        return physics

    @classmethod
    def from_xml_string(cls, xml_string, assets=None) -> "Physics":
        """Compile with no Python control callback installed (MuJoCo refuses otherwise).

        A physics made this way has no low level until :meth:`from_config` is used instead:
        its :meth:`step` raises.
        """
        with callback.suspended():
            return super().from_xml_string(xml_string, assets=assets)

    @classmethod
    def from_xml_path(cls, file_path) -> "Physics":
        """Compile with no Python control callback installed (see :meth:`from_xml_string`)."""
        with callback.suspended():
            return super().from_xml_path(file_path)

    def reload_from_xml_string(self, xml_string, assets=None) -> None:
        """Recompile with no Python callback installed; the low level is detached."""
        with callback.suspended():
            super().reload_from_xml_string(xml_string, assets=assets)

    def _reload_from_data(self, data) -> None:
        # New MjData (construction, copy, reload, unpickling): the old registration goes.
        self._uninstall()
        super()._reload_from_data(data)
        self.model_index = views.ModelIndex.from_model(self.model.ptr)
        self._state_buffer = np.empty(_mujoco.mj_stateSize(self.model.ptr, _STATE_SIG))
        self.failure = None

    def _install(self, config: Config, terrain: Terrain, low: LowLevelController) -> None:
        self._uninstall()
        self.config, self.terrain, self.low = config, terrain, low
        ptr = self.data.ptr
        callback.register(ptr, low)
        # Unregister when this physics goes away, even without free(). The finalizer holds
        # the MjData, so its address cannot be reused before the entry is removed.
        self._finalizer = weakref.finalize(self, callback.unregister, ptr)

    def _uninstall(self) -> None:
        if self._finalizer is not None:
            self._finalizer()
        self._finalizer = None
        self.config = self.terrain = self.low = None

    def copy(self, share_model: bool = False) -> "Physics":
        """An independent copy: its own ``MjData`` and its own copy of the low-level state.

        The task's high level is not part of the physics and is not copied.
        """
        new = super().copy(share_model=share_model)
        new.legacy_step = self.legacy_step
        if self.low is not None:
            shared = {id(self.config): self.config, id(self.terrain): self.terrain,
                      id(self.low.index): self.low.index}
            new._install(self.config, self.terrain, _copy.deepcopy(self.low, shared))
        new.failure = self.failure
        return new

    def free(self) -> None:
        """Unregister the low level, then free the MuJoCo structures (dm-control)."""
        self._uninstall()
        super().free()

    # --- reset and stepping ------------------------------------------------------------------
    def reset(self, keyframe_id=None) -> None:
        """Back to the model's initial pose with the low level at rest, every foot locked."""
        super().reset(keyframe_id)
        self.failure = None
        if self.low is not None:
            self.reset_controller()

    def reset_controller(self) -> None:
        """Low level to rest at the current pose: stance commands, legs lowered and every
        foot locked where it stands (as ``Simulation.reset``). Call after editing ``qpos``.
        """
        low = self._require_low()
        d = self.data.ptr
        low.reset(d.time)
        with callback.suspended():
            _mujoco.mj_forward(self.model.ptr, d)
        low.initial_grips(d)

    def step(self, nstep: int = 1) -> None:
        """Advance ``nstep`` physics steps with the impedance law in MuJoCo's callback.

        ``mj_step`` runs inside :func:`callback.active`; with ``legacy_step`` (False for a
        physics from :meth:`from_config`, so that it matches :class:`caterpillar_mj.Simulation`
        bit for bit) a trailing ``mj_step1`` brings position- and velocity-dependent fields up
        to date. Unlike dm-control's legacy step, every step is a full ``mj_step``, so grip
        toggles and anchors set between steps take effect at the next step, exactly as in
        :class:`caterpillar_mj.Simulation`.

        A failed step (MuJoCo warning, non-finite state, overstretched cable) does not raise:
        the state goes back to before this call (unless that state was itself non-finite:
        then it stays as MuJoCo's automatic reset left it) and :attr:`failure` records why,
        for the task to end the episode.

        Raises:
            RuntimeError: no low level is attached.
            SimulationError: stepping after a failure, before :meth:`reset`.
        """
        self._require_low()
        if self.failure is not None:
            raise SimulationError(f"physics failed earlier ({self.failure}); call reset()",
                                  float(self.data.time), cause="failed")
        m, d = self.model.ptr, self.data.ptr
        _mujoco.mj_getState(m, d, self._state_buffer, _STATE_SIG)
        t_before = float(d.time)   # MuJoCo resets the data (and its time) on divergence
        try:
            with self.check_invalid_state(), callback.active():
                _mujoco.mj_step(m, d, nstep)
                if self.legacy_step:
                    _mujoco.mj_step1(m, d)
        except control.PhysicsError as exc:
            failure = SimulationError(str(exc), t_before, cause="mujoco_warning")
        else:
            failure = self._health()
        if failure is not None:
            self.failure = failure
            # Roll back to the last good state; a state that was already non-finite (edited
            # by hand) stays as MuJoCo's automatic reset left it.
            if np.all(np.isfinite(self._state_buffer)):
                _mujoco.mj_setState(m, d, self._state_buffer, _STATE_SIG)
            with callback.suspended():
                _mujoco.mj_forward(m, d)

    def _health(self) -> SimulationError | None:
        d, t = self.data.ptr, float(self.data.time)
        if not (np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel))):
            return SimulationError("non-finite positions or velocities", t, cause="nan")
        lengths = views.cable_lengths_m(self.model_index, d)
        limit = CABLE_OVERSTRETCH * self.config.cable.rest_length_relaxed_m
        if np.any(lengths > limit):
            i = int(np.argmax(lengths)) // 2 + 1
            return SimulationError(f"cable length {lengths.max() * 1e3:.2f} mm exceeds "
                                   f"{CABLE_OVERSTRETCH:g} x the relaxed rest length", t,
                                   segment=i, cause="cable_overstretch")
        return None

    def _require_low(self) -> LowLevelController:
        if self.low is None:
            raise RuntimeError("this caterpillar Physics has no low-level controller: "
                               "build it with Physics.from_config(config, terrain)")
        return self.low

    # --- read-only accessors -------------------------------------------------------------------
    @property
    def n_segments(self) -> int:
        """N, the number of segments."""
        return self.model_index.n_segments

    def snapshot(self) -> State:
        """The caterpillar's :class:`caterpillar_mj.State` (SI units, fresh arrays)."""
        return read_state(self.model_index, self.data.ptr, self._require_low())

    def cable_lengths(self) -> np.ndarray:
        """Cable lengths (2N,) in m, ordered cable_1_top, cable_1_bottom, ..."""
        return views.cable_lengths_m(self.model_index, self.data.ptr)

    def strut_lengths(self) -> np.ndarray:
        """Strut lengths (N,) in m."""
        return views.strut_lengths_m(self.model_index, self.data.ptr)

    def foot_contacts(self) -> np.ndarray:
        """(N+1,) bool: foot j touches the terrain."""
        return views.foot_contacts(self.model_index, self.data.ptr)

    def grips_locked(self) -> np.ndarray:
        """(N+1,) bool: leg j's grip is locked."""
        return self._require_low().grip_states == int(Grip.LOCKED)

    def centre_of_mass_velocity(self) -> np.ndarray:
        """Velocity of the whole caterpillar's centre of mass, world (x, z) in m/s."""
        m, d = self.model.ptr, self.data.ptr
        _mujoco.mj_subtreeVel(m, d)   # derived from cvel; writes only subtree_linvel/angmom
        return d.subtree_linvel[self.model_index.bar_body[0]][[0, 2]].copy()

    def surface_state(self) -> SurfaceState:
        """Position, velocity and orientation of the body along the terrain surface."""
        ix, d = self.model_index, self.data.ptr
        com = views.centre_of_mass_xz(ix, d)
        points = np.vstack([com[None], views.bar_mid_xz(ix, d)])
        s, _, height = self.terrain.project(points)
        angle, curvature = _surface_angle_and_curvature(self.terrain, s)
        # The bar's anterior axis is its body x axis; its angle in the x-z plane is -pitch.
        rel = _wrap(-views.bar_pitch_rad(ix, d) - angle[1:])
        tangent = np.array([math.cos(angle[0]), math.sin(angle[0])])
        # Nearest-point rate: a point at height h over an arc of curvature k (> 0 turning
        # toward the body) moves along the surface at v_t / (1 - k h).
        scale = max(1.0 - float(curvature[0] * height[0]), 0.1)
        velocity = float(self.centre_of_mass_velocity() @ tangent / scale)
        return SurfaceState(float(s[0]), float(height[0]), velocity, float(rel.mean()))


def _wrap(angle: np.ndarray) -> np.ndarray:
    """Angles to [-pi, pi)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def _surface_angle_and_curvature(terrain: Terrain, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Tangent angle (rad, CCW from +x) and signed curvature (1/m) of the surface at arc lengths s.

    Past the ends of the modelled surface the first / last (straight) piece continues.
    """
    lengths = np.array([p.length_m for p in terrain.pieces])
    starts = np.concatenate([[0.0], np.cumsum(lengths)[:-1]])
    k = np.clip(np.searchsorted(starts, s, side="right") - 1, 0, len(lengths) - 1)
    a0 = np.array([terrain.pieces[i].start_angle_rad for i in k])
    kappa = np.array([terrain.pieces[i].curvature_1_m for i in k])
    ds = np.clip(s - starts[k], 0.0, lengths[k])
    return a0 + kappa * ds, kappa


# --- task -----------------------------------------------------------------------------------

class Caterpillar(base.Task):
    """Crawl along the terrain as fast as the thesis model, or faster.

    Args:
        action_mode: ``"hierarchy"`` (the action modulates the CPG and ganglia) or
            ``"direct"`` (the action is the cable and leg commands).
        random: seed or ``numpy.random.RandomState``; the task's only source of randomness.
        initial_noise_m: standard deviation of the initial strut-length perturbation (m).
        target_velocity_m_s: velocity along the surface that earns the full reward (m/s).

    Attributes:
        termination_reason: why the episode ended (or, on the time limit's last step, should
            have ended) early; "" otherwise.
        reward_terms: the latest reward and the logged shaping terms, each in [0, 1].
        touchdowns, liftoffs: legs that locked / released at the latest control tick.
        high: the task's :class:`HighLevelController` (hierarchy mode; None in direct mode).
    """

    def __init__(self, action_mode: str = "hierarchy", random=None,
                 initial_noise_m: float = INITIAL_NOISE_M,
                 target_velocity_m_s: float = TARGET_VELOCITY_M_S):
        if action_mode not in ACTION_MODES:
            raise ValueError(f"action_mode: {action_mode!r} is not one of "
                             f"{', '.join(ACTION_MODES)}")
        if not (math.isfinite(initial_noise_m) and initial_noise_m >= 0):
            raise ValueError(f"initial_noise_m: must be a finite length >= 0 m, "
                             f"got {initial_noise_m!r}")
        if not (math.isfinite(target_velocity_m_s) and target_velocity_m_s > 0):
            raise ValueError(f"target_velocity_m_s: must be > 0 m/s, got {target_velocity_m_s!r}")
        super().__init__(random=random)
        self.action_mode = action_mode
        self.initial_noise_m = float(initial_noise_m)
        self.target_velocity_m_s = float(target_velocity_m_s)
        self.high: HighLevelController | None = None
        self.termination_reason = ""
        self.reward_terms: dict[str, float] = {}
        self.touchdowns: list[int] = []
        self.liftoffs: list[int] = []
        self._unlocked_since: float | None = None
        self._measured = None   # (physics id, time, qpos, state, surface) of the latest step
        self._spec: tuple[int, specs.BoundedArray] | None = None

    @property
    def visualize_reward(self) -> bool:
        return False

    @visualize_reward.setter
    def visualize_reward(self, value) -> None:
        if not isinstance(value, bool):
            raise ValueError(f"visualize_reward: expected a boolean, got {value!r}")
        if value:
            raise ValueError("visualize_reward: the caterpillar model has no reward materials "
                             "(its tasks are tagged no_reward_visualization)")

    # --- episode -------------------------------------------------------------------------------
    def initialize_episode(self, physics: Physics) -> None:
        """Perturb the strut lengths, re-lock every foot and start the high level."""
        ix, d = physics.model_index, physics.data.ptr
        if self.initial_noise_m > 0:
            # Struts lie along the straight run-up where every terrain starts, so the feet
            # stay on the surface.
            d.qpos[ix.slide_qpos] += self.random.normal(0.0, self.initial_noise_m, ix.n_segments)
        physics.reset_controller()
        self.termination_reason = ""
        self.touchdowns, self.liftoffs = [], []
        self._unlocked_since = None
        self._measured = None
        if self.action_mode == "hierarchy":
            self.high = HighLevelController(physics.config)
            cables, legs = self.high.reset(physics.snapshot())
            physics.low.set_cable_commands(cables, d.time)
            physics.low.set_leg_commands(legs, d.time)
        else:
            self.high = None
        super().initialize_episode(physics)   # calls after_step

    def action_spec(self, physics: Physics) -> specs.BoundedArray:
        """See the action tables of the module docstring."""
        n = physics.n_segments
        if self._spec is None or self._spec[0] != n:
            if self.action_mode == "hierarchy":
                labels, lo, hi = ["frequency", "amplitude"], -1.0, 1.0
            else:
                labels = [names.cable(i, side)
                          for i in range(1, n + 1) for side in names.CABLE_SIDES]
                labels += [names.leg_lift(j) for j in range(n + 1)]
                lo, hi = 0.0, 1.0
            shape = (len(labels),)
            # Full-shape bounds, like dm-control's MuJoCo action specs.
            spec = specs.BoundedArray(shape, np.float64, np.full(shape, lo), np.full(shape, hi),
                                      name="\t".join(labels))
            self._spec = (n, spec)
        return self._spec[1]

    def before_step(self, action, physics: Physics) -> None:
        """One control period, as ``Simulation._control_tick``: legs and grips, then commands."""
        spec = self.action_spec(physics)
        a = validate_action(action, spec)
        low, d = physics.low, physics.data.ptr
        self.touchdowns, self.liftoffs = low.update_legs(d)
        n = physics.n_segments
        if self.action_mode == "hierarchy":
            self.high.modulation.frequency_scale = _FREQUENCY_BASE ** float(a[0])
            self.high.modulation.amplitude_scale = 1.0 + _AMPLITUDE_GAIN * float(a[1])
            cables, legs = self.high.update(physics.snapshot(), self.touchdowns, self.liftoffs)
        else:
            cables, legs = a[:2 * n], a[2 * n:] > 0.5
        low.set_cable_commands(cables, d.time)
        low.set_leg_commands(legs, d.time)

    def after_step(self, physics: Physics) -> None:
        """Measure once per step: state, surface state, reward terms and termination reason.

        The reason is recorded here, not in :meth:`get_termination`, so that a failure on
        the last step of the time limit (where dm-control does not ask) is recorded too.
        """
        state, surface = self._measure(physics, refresh=True)
        locked = state.grip_state == int(Grip.LOCKED)
        if locked.any():
            self._unlocked_since = None
        elif self._unlocked_since is None:
            self._unlocked_since = state.time_s
        self.reward_terms = {
            "velocity": float(rewards.tolerance(
                surface.velocity_m_s, bounds=(self.target_velocity_m_s, float("inf")),
                margin=self.target_velocity_m_s, value_at_margin=0.0, sigmoid="linear")),
            "upright": float(rewards.tolerance(
                surface.orientation_rad, bounds=(-_UPRIGHT_BOUND_RAD, _UPRIGHT_BOUND_RAD),
                margin=_UPRIGHT_BOUND_RAD)),
            "grip": float(locked.mean()),
            "effort": float(np.mean(state.cable_filtered_command)),
        }
        if not self.termination_reason:
            self.termination_reason = self._termination_reason(physics, state, surface)

    def _termination_reason(self, physics: Physics, state: State, surface: SurfaceState) -> str:
        if physics.failure is not None:
            return f"simulation failed: {physics.failure}"
        t = state.time_s
        unlocked_s = t - self._unlocked_since if self._unlocked_since is not None else 0.0
        if unlocked_s >= UNLOCKED_GRACE_S - 1e-12:
            return f"detached: no foot locked for {unlocked_s:.3f} s (t = {t:.4f} s)"
        limit = DETACH_BAR_LENGTHS * physics.config.geometry.bar_length_m
        if abs(surface.height_m) > limit:
            return (f"detached: centre of mass {surface.height_m * 1e3:.2f} mm from the surface "
                    f"(limit {limit * 1e3:.1f} mm, t = {t:.4f} s)")
        return ""

    def _measure(self, physics: Physics, refresh: bool = False) -> tuple[State, SurfaceState]:
        d = physics.data.ptr
        cached = self._measured
        if (refresh or cached is None or cached[0] != id(physics) or cached[1] != d.time
                or not np.array_equal(cached[2], d.qpos)):
            cached = (id(physics), d.time, d.qpos.copy(), physics.snapshot(),
                      physics.surface_state())
            self._measured = cached
        return cached[3], cached[4]

    def get_observation(self, physics: Physics) -> collections.OrderedDict:
        """See the observation table of the module docstring."""
        state, surface = self._measure(physics)
        f = lambda x: np.array(x, dtype=np.float64)
        obs = collections.OrderedDict()
        obs["cable_length"] = f(state.cable_length_m)
        obs["cable_velocity"] = f(state.cable_velocity_m_s)
        obs["cable_tension"] = f(state.cable_tension_n)
        obs["cable_command"] = f(state.cable_filtered_command)
        obs["strut_length"] = f(state.strut_length_m)
        obs["bending"] = f(state.bending_rad)
        obs["shear"] = f(state.shear_rad)
        obs["foot_contact"] = f(state.foot_contact)
        obs["grip_state"] = f(state.grip_state)
        obs["orientation"] = f([surface.orientation_rad])
        obs["velocity"] = f([surface.velocity_m_s])
        obs["height"] = f([surface.height_m])
        if self.action_mode == "hierarchy":
            step, phase = _cpg_step_and_phase(self.high, state.time_s)
            obs["cpg_step"] = f([step])
            obs["cpg_phase"] = f([phase])
        return obs

    def get_reward(self, physics: Physics) -> float:
        """``reward_terms["velocity"]``: clip(velocity / target velocity, 0, 1)."""
        if not self.reward_terms:
            self.after_step(physics)
        return self.reward_terms["velocity"]

    def get_termination(self, physics: Physics) -> float | None:
        """0.0 once ``termination_reason`` is set (body detached or physics failed), else None."""
        if not self.reward_terms:   # called before any step was measured
            self.after_step(physics)
        return 0.0 if self.termination_reason else None


def _cpg_step_and_phase(high: HighLevelController | None, time_s: float) -> tuple[int, float]:
    """(step, time within the step scaled by the frequency scale) of the newest stride."""
    if high is None or not high.cpg.strides:   # before the first episode or stride
        return 0, 0.0
    cpg = high.cpg
    stride = cpg.strides[-1]
    return stride.step, (time_s - stride.start_s) * high.modulation.frequency_scale


def validate_action(action, spec: specs.BoundedArray) -> np.ndarray:
    """``action`` as a float array clipped to ``spec``'s bounds.

    Raises:
        ActionError: wrong shape, a non-numeric entry or a non-finite entry (named by the
            spec's entry names); nothing has been changed.
    """
    labels = spec.name.split("\t")
    layout = ", ".join(labels) if len(labels) <= 4 else f"{labels[0]} .. {labels[-1]}"
    try:
        arr = np.asarray(action, dtype=np.float64)
    except (TypeError, ValueError):
        raise ActionError(f"action: expected {spec.shape[0]} numbers ({layout}), "
                          f"got {action!r}") from None
    if arr.shape != spec.shape:
        raise ActionError(f"action: expected shape {spec.shape} ({layout}), got shape {arr.shape}")
    bad = np.flatnonzero(~np.isfinite(arr))
    if bad.size:
        which = ", ".join(f"{labels[i]}={arr[i]}" for i in bad)
        raise ActionError(f"action: entries must be finite, got {which}")
    return np.clip(arr, spec.minimum, spec.maximum)


# --- reference policy -------------------------------------------------------------------------

def reference_policy(env: control.Environment):
    """The thesis hierarchy as a policy for a ``direct``-mode environment.

    The returned callable maps a ``TimeStep`` to a direct-mode action. It runs its own
    :class:`HighLevelController` on the environment's physics: on a FIRST step it resets
    it, otherwise it updates it with the touchdowns and lift-offs of the latest control
    tick (``env.task.touchdowns`` / ``liftoffs``; the policy acts before the next tick, so
    it reacts to them one control period later than the built-in hierarchy does).

    Raises:
        ValueError: ``env`` is not a caterpillar environment in ``direct`` mode.
    """
    task, physics = env.task, env.physics
    if not isinstance(task, Caterpillar) or not isinstance(physics, Physics):
        raise ValueError("env: expected a caterpillar environment (caterpillar_mj.suite.load)")
    if task.action_mode != "direct":
        raise ValueError("env: reference_policy drives direct mode; in hierarchy mode the "
                         "reference crawl is the zero action")
    high = HighLevelController(physics.config)

    def policy(time_step) -> np.ndarray:
        state = physics.snapshot()
        if time_step.first():
            cables, legs = high.reset(state)
        else:
            cables, legs = high.update(state, task.touchdowns, task.liftoffs)
        return np.concatenate([np.asarray(cables, dtype=np.float64),
                               np.asarray(legs, dtype=np.float64)])

    return policy
