"""The low level: impedance cables, hydrostatic struts, internal torque, legs and grips.

:class:`LowLevelController` is called by MuJoCo at every physics step (through
:mod:`control.callback`) and applies the element laws of :mod:`impedance`. The
command filter is integrated exactly from the time of the last command change,
so the callback is a pure function of ``data.time`` and the state: it may run
any number of times per step (``mj_forward``, RK4) without side effects.

Legs and grips change at the control period (:meth:`LowLevelController.update_legs`),
between physics steps, so that equality toggles take effect at the next step.
"""

from __future__ import annotations

import mujoco
import numpy as np

from .. import physics
from ..config import Config
from ..terrain import Terrain
from . import impedance
from .legs import Grip, cubic_path, next_state


class CommandError(ValueError):
    """A command has the wrong shape, is not finite or is outside [0, 1]."""


def validate_commands(values, size: int, field: str) -> np.ndarray:
    """Commands as a float array of ``size`` in [0, 1], or :class:`CommandError` naming ``field``."""
    arr = np.asarray(values, dtype=float)
    if arr.shape != (size,):
        raise CommandError(f"{field}: expected shape ({size},), got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise CommandError(f"{field}: commands must be finite, got {arr.tolist()}")
    if np.any(arr < 0.0) or np.any(arr > 1.0):
        raise CommandError(f"{field}: commands must lie in [0, 1], got {arr.tolist()}")
    return arr


class LowLevelController:
    """Per-element controllers of one simulation (thesis 7.2).

    Args:
        config: model parameters.
        index: element ids of the compiled model.
        terrain: the surface, to pin grips on it.
    """

    def __init__(self, config: Config, index: physics.ModelIndex, terrain: Terrain):
        self.config = config
        self.index = index
        self.terrain = terrain
        self.law = impedance.ElementLaw.from_config(config)
        n = index.n_segments
        self._n_cables = 2 * n
        legs = config.legs
        # Leg slide: 0 is the nominal (lowered) length, +stroke lifted, down to -reach extended.
        # A lowering leg follows the cubic path to -press in move_time_s, then keeps extending
        # at search_speed until it touches or reaches -reach; a locked leg holds its length
        # at touchdown, pressed by `press` (kp * press ~ the body weight per leg).
        self._lowered_target_m = -legs.press_m
        self._lifted_target_m = legs.stroke_m
        self._reach_m = legs.reach_m
        self.reset(0.0)

    # --- state ---------------------------------------------------------------------------
    def reset(self, time_s: float) -> None:
        n = self.index.n_segments
        c0 = self.config.cpg.stance_command
        self.command = np.full(2 * n, c0)
        self._cf_start = self.command.copy()
        self._t_command = float(time_s)
        self.leg_lift = np.zeros(n + 1, dtype=bool)
        self.grip = [Grip.LOCKED] * (n + 1)
        self._leg_from = np.full(n + 1, self._lowered_target_m)
        self._leg_to = np.full(n + 1, self._lowered_target_m)
        self._leg_t0 = np.full(n + 1, float(time_s))
        self._leg_search = np.zeros(n + 1, dtype=bool)

    def filtered_commands(self, time_s: float) -> np.ndarray:
        """Filtered commands cf at ``time_s`` (2N,)."""
        return impedance.filtered_command(self.command, self._cf_start, time_s - self._t_command,
                                          self.law.filter_tau_s)

    def set_cable_commands(self, commands, time_s: float) -> None:
        """New cable commands c in [0, 1], (2N,) ordered top/bottom per segment, from ``time_s``."""
        commands = validate_commands(commands, self._n_cables, "cable commands")
        if np.array_equal(commands, self.command):
            return
        self._cf_start = self.filtered_commands(time_s)
        self._t_command = float(time_s)
        self.command = commands

    def set_leg_commands(self, lift, time_s: float) -> None:
        """Lift (True) or lower (False) each leg, (N+1,) booleans, from ``time_s``."""
        lift = np.asarray(lift)
        if lift.shape != self.leg_lift.shape:
            raise CommandError(f"leg commands: expected shape {self.leg_lift.shape}, got {lift.shape}")
        lift = lift.astype(bool)
        changed = np.flatnonzero(lift != self.leg_lift)
        if changed.size:
            now = self._leg_target(time_s)
            self._leg_from[changed] = now[changed]
            self._leg_to[changed] = np.where(lift[changed], self._lifted_target_m, self._lowered_target_m)
            self._leg_t0[changed] = time_s
            self._leg_search[changed] = ~lift[changed]
            self.leg_lift = lift

    def _leg_target(self, time_s: float) -> np.ndarray:
        legs = self.config.legs
        elapsed = time_s - self._leg_t0
        target = cubic_path(self._leg_from, self._leg_to, elapsed, legs.move_time_s)
        searching = self._leg_search & (elapsed > legs.move_time_s)
        if searching.any():
            extra = legs.search_speed_m_s * (elapsed[searching] - legs.move_time_s)
            target[searching] = np.maximum(self._leg_to[searching] - extra, -self._reach_m)
        return target

    # --- physics callback ----------------------------------------------------------------
    def __call__(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Element laws, every physics step. Damping C is the tendon/joint damping of the model."""
        ix, law = self.index, self.law
        cf = self.filtered_commands(data.time)
        tension = impedance.cable_elastic_tension_n(data.ten_length[ix.cable_tendon], cf, law)
        # The tendon damping C v acts outside this law; where elastic tension + C v < 0 a slack
        # cable would push, so cancel that part: the cable stays tension-only.
        push = np.minimum(tension + law.damping_n_s_m * data.ten_velocity[ix.cable_tendon], 0.0)
        data.ctrl[ix.cable_act] = push - tension   # a tendon actuator force > 0 lengthens it
        data.ctrl[ix.strut_act] = law.strut_force_n
        # Torque on the fixed tendon beta = (qA - qB)/2 is f; each hinge gets f/2 => f = 2M.
        data.ctrl[ix.shear_act] = 2.0 * impedance.shear_torque_n_m(data.ten_length[ix.shear_tendon], law)

    # --- legs and grips (control period) -----------------------------------------------------
    def initial_grips(self, data: mujoco.MjData) -> None:
        """Lock every foot where it stands (call after ``mj_forward``)."""
        for j in range(self.index.n_segments + 1):
            self._lock(data, j)
        data.ctrl[self.index.leg_act] = self._leg_target(data.time)

    def update_legs(self, data: mujoco.MjData) -> tuple[list[int], list[int]]:
        """Advance every leg's grip state machine; write leg targets and grip toggles.

        Returns:
            (touchdowns, lift-offs): leg indices that locked / released in this period.
        """
        ix = self.index
        t = data.time
        target = self._leg_target(t)
        done = (t - self._leg_t0) >= self.config.legs.move_time_s
        contacts = physics.foot_contacts(ix, data)
        touchdowns, liftoffs = [], []
        for j, state in enumerate(self.grip):
            new, touchdown = next_state(state, bool(self.leg_lift[j]), bool(contacts[j]), bool(done[j]))
            if new == state:
                continue
            if touchdown:
                self._lock(data, j)
                touchdowns.append(j)
            elif state == Grip.LOCKED:
                data.eq_active[ix.grip_eq[j]] = 0
                liftoffs.append(j)
            self.grip[j] = new
        data.ctrl[ix.leg_act] = target
        return touchdowns, liftoffs

    def _lock(self, data: mujoco.MjData, j: int) -> None:
        ix = self.index
        foot = data.site_xpos[ix.foot_site[j]]
        # Pin the foot centre one foot radius off the terrain surface, not where the (slightly
        # penetrated) foot is, so grip and contact do not fight (MUJOCO_NOTES.md).
        s, surface, _ = self.terrain.project(np.array([[foot[0], foot[2]]]))
        _, _, normal = self.terrain.frame_at(float(s[0]))
        pin = surface[0] + normal * self.config.geometry.foot_radius_m
        data.mocap_pos[ix.grip_mocap[j]] = [pin[0], foot[1], pin[1]]
        data.eq_active[ix.grip_eq[j]] = 1
        self.grip[j] = Grip.LOCKED
        # Stop searching; the leg returns from its touchdown length to nominal (pressed) along
        # the cubic path: a leg that searched pulls its pinned bar back to standing height (on
        # a ceiling, up against gravity), one that touched down half-lifted pushes it up.
        self._leg_from[j] = float(data.qpos[ix.leg_qpos[j]])
        self._leg_to[j] = self._lowered_target_m
        self._leg_t0[j] = float(data.time)
        self._leg_search[j] = False

    @property
    def grip_states(self) -> np.ndarray:
        return np.array([int(g) for g in self.grip], dtype=np.int8)
