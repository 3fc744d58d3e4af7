"""The low level: impedance cables, hydrostatic struts, internal torque, legs and grips.

:class:`LowLevelController` is called by MuJoCo at every physics step (through
:mod:`caterpillar_mj.mjcb`) and applies the element laws of :mod:`caterpillar_mj.laws`. The
command filter is integrated exactly from the time of the last command change,
so the callback is a pure function of ``data.time`` and the state: it may run
any number of times per step (``mj_forward``, RK4) without side effects.

Legs and grips change at the control period (:meth:`LowLevelController.update_legs`),
between physics steps, so that equality toggles take effect at the next step.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from .. import laws, views
from ..config import Config
from ..terrain import Terrain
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


def edge_grip_normal(terrain: Terrain, s_m: float, edge_span_m: float) -> np.ndarray:
    """Direction (world x, z unit vector) along which a foot gripping at arc length ``s_m``
    (m) is pinned off the surface, one foot radius.

    Where the surface within ``edge_span_m / 2`` (m) of the grip turns convex (a piece of
    negative curvature: a step's top edge, a ledge's edge, the crest of a bump), it is the
    mean surface normal over that span: the normal of the chord between the surface points
    ``edge_span_m / 2`` behind and ahead. A foot that lands on a 2 mm riser just below its
    top edge is then pinned up and over the edge (the proleg hooks its crochets over it)
    instead of hanging on the vertical face, where the body folded up against the riser.
    Elsewhere (flat ground, inclines, concave corners, walls, a gap's flat sides) it is the
    normal at the grip, as before. ``edge_span_m`` 0: always the normal at the grip.
    """
    _, _, normal = terrain.frame_at(s_m)
    if edge_span_m <= 0.0:
        return normal
    lo, hi = s_m - 0.5 * edge_span_m, s_m + 0.5 * edge_span_m
    start = 0.0
    for piece in terrain.pieces:
        if start > hi:
            return normal                       # no convex piece within the span
        end = start + piece.length_m
        if piece.curvature_1_m < 0.0 and end > lo:
            break
        start = end
    else:
        return normal
    chord = terrain.frame_at(hi)[0] - terrain.frame_at(lo)[0]
    return np.array([-chord[1], chord[0]]) / math.hypot(chord[0], chord[1])


class LowLevelController:
    """Per-element controllers of one simulation (thesis 7.2).

    Args:
        config: model parameters.
        index: element ids of the compiled model.
        terrain: the surface, to pin grips on it.
    """

    def __init__(self, config: Config, index: views.ModelIndex, terrain: Terrain):
        self.config = config
        self.index = index
        self.terrain = terrain
        self.law = laws.ElementLaw.from_config(config)
        n = index.n_segments
        self._n_cables = 2 * n
        legs = config.legs
        # Leg slide: 0 is the nominal (lowered) length, +stroke lifted, down to -reach extended.
        # A lowering leg follows the cubic path to -press in move_time_s, then keeps extending
        # at search_speed until it touches or reaches -reach; a leg that locks returns from its
        # touchdown length to -press along the cubic path (kp * press ~ the body weight per leg).
        self._lowered_target_m = -legs.press_m
        self._lifted_target_m = legs.stroke_m
        self._reach_m = legs.reach_m
        self._shear_gain = -2.0 * self.law.shear_stiffness_n_m_rad   # f = 2M = -2 K_M beta
        self._law_tendons = np.concatenate([index.cable_tendon, index.shear_tendon])
        self._law_acts = np.concatenate([index.cable_act, index.shear_act])
        self._n_law = len(self._law_tendons)
        self._leg_act_list = index.leg_act.tolist()
        # Bars with a leg (legs.layout); a legless bar's lift command is kept (and recorded)
        # but drives nothing, and its grip stays LIFTED.
        has_leg = index.has_leg if index.has_leg is not None else np.ones(n + 1, dtype=bool)
        self._legged = np.flatnonzero(has_leg).tolist()
        self._legless = set(range(n + 1)) - set(self._legged)
        self._bound = None   # the MjData whose views _bind cached
        self._base_law = self.law
        self.reset(0.0)

    # --- state ---------------------------------------------------------------------------
    def reset(self, time_s: float) -> None:
        n = self.index.n_segments
        c0 = self.config.cpg.stance_command
        self.command = np.full(2 * n, c0)
        self._cf_start = self.command.copy()
        self._t_command = float(time_s)
        self._update_law_coefficients()
        self.leg_lift = np.zeros(n + 1, dtype=bool)
        self.grip = [Grip.LIFTED if j in self._legless else Grip.LOCKED for j in range(n + 1)]
        # surface normal (world x, z) where each foot last locked: what the foot feels
        self.grip_normal = np.tile([0.0, 1.0], (n + 1, 1))
        self._leg_from = np.full(n + 1, self._lowered_target_m)
        self._leg_to = np.full(n + 1, self._lowered_target_m)
        self._leg_t0 = np.full(n + 1, float(time_s))
        self._leg_search = np.zeros(n + 1, dtype=bool)
        self._moving_legs = set(self._legged)   # legs whose path ctrl must follow (update_legs)
        self._set_tempo_constants(1.0)

    # --- tempo (stride-frequency control) ----------------------------------------------------
    def _set_tempo_constants(self, tempo: float) -> None:
        legs = self.config.legs
        self.tempo = float(tempo)
        self._move_time_s = legs.move_time_s / self.tempo
        self._search_speed_m_s = legs.search_speed_m_s * self.tempo
        if self.tempo != 1.0 or self.law != self._base_law:
            self.law = dataclasses.replace(self._base_law,
                                           filter_tau_s=self._base_law.filter_tau_s / self.tempo)
        if self._bound is not None:
            self._inv_tau = 1.0 / self.law.filter_tau_s

    def set_tempo(self, tempo: float, time_s: float) -> None:
        """Run the low level's clocks ``tempo`` times faster from ``time_s`` (1 = as configured).

        The command filter's time constant becomes ``cable.filter_tau_s / tempo`` and the leg
        paths take ``legs.move_time_s / tempo`` (search at ``search_speed_m_s * tempo``), so
        a cable reaches a commanded length, and a leg its stroke, in 1 / tempo of the time.
        What is under way continues without a jump: the elapsed times of the running filter
        and leg paths are rescaled, so the filtered commands and leg targets at ``time_s``
        are unchanged. The task's ``frequency`` action sets it (docs/suite.md).

        Raises:
            ValueError: ``tempo`` is not a finite number > 0.
        """
        tempo = float(tempo)
        if not (math.isfinite(tempo) and tempo > 0.0):
            raise ValueError(f"tempo: must be a finite number > 0, got {tempo!r}")
        if tempo == self.tempo:
            return
        ratio = self.tempo / tempo   # new elapsed time per old elapsed time
        self._t_command = time_s - (time_s - self._t_command) * ratio
        self._leg_t0 = time_s - (time_s - self._leg_t0) * ratio
        self._set_tempo_constants(tempo)

    def filtered_commands(self, time_s: float) -> np.ndarray:
        """Filtered commands cf at ``time_s`` (2N,)."""
        return laws.filtered_command(self.command, self._cf_start, time_s - self._t_command,
                                          self.law.filter_tau_s)

    def set_cable_commands(self, commands, time_s: float) -> None:
        """New cable commands c in [0, 1], (2N,) ordered top/bottom per segment, from ``time_s``."""
        if (isinstance(commands, np.ndarray) and commands.shape == self.command.shape
                and (commands == self.command).all()):
            return   # unchanged (and so valid): the common case at the control period
        commands = validate_commands(commands, self._n_cables, "cable commands")
        if np.array_equal(commands, self.command):
            return
        self._cf_start = self.filtered_commands(time_s)
        self._t_command = float(time_s)
        self.command = commands
        self._update_law_coefficients()

    def _update_law_coefficients(self) -> None:
        """Coefficients of the callback's linear law ``ctrl = offset + slope * tendon length``
        for the powers 1, e, e^2 of the filter decay (:func:`laws.decay_polynomial`).

        ``_tension_poly`` (3, 6N) holds the offsets (-A for the 2N cables, 0 for the N shear
        tendons), then the slopes (-B, and -2 K_M for the shear torque f = 2M = -2 K_M beta):
        one matrix product per step gives every coefficient.
        """
        minus_a, minus_b = laws.decay_polynomial(self.command, self._cf_start, self.law)
        n = self.index.n_segments
        shear_a = np.zeros((3, n))
        shear_b = np.zeros((3, n))
        shear_b[0] = self._shear_gain
        self._tension_poly = np.concatenate([minus_a, shear_a, minus_b, shear_b], axis=1)

    def set_leg_commands(self, lift, time_s: float) -> None:
        """Lift (True) or lower (False) each leg, (N+1,) booleans, from ``time_s``."""
        if (isinstance(lift, np.ndarray) and lift.dtype == bool and lift.shape == self.leg_lift.shape
                and (lift == self.leg_lift).all()):
            return   # unchanged: the common case at the control period
        lift = np.asarray(lift)
        if lift.shape != self.leg_lift.shape:
            raise CommandError(f"leg commands: expected shape {self.leg_lift.shape}, got {lift.shape}")
        lift = lift.astype(bool)
        changed = [j for j in np.flatnonzero(lift != self.leg_lift).tolist() if j not in self._legless]
        for j in changed:
            self._leg_from[j] = self._leg_target(j, time_s)
            self._leg_to[j] = self._lifted_target_m if lift[j] else self._lowered_target_m
            self._leg_t0[j] = time_s
            self._leg_search[j] = not lift[j]
        self._moving_legs.update(changed)
        self.leg_lift = lift

    def _leg_target(self, j: int, time_s: float) -> float:
        """Servo target of leg ``j`` at ``time_s`` (m): its cubic path, then, for a lowering
        leg past the path, extending at ``search_speed_m_s`` down to ``-reach_m``."""
        move_s = self._move_time_s
        elapsed = time_s - float(self._leg_t0[j])
        end = float(self._leg_to[j])
        if self._leg_search[j] and elapsed > move_s:
            return max(end - self._search_speed_m_s * (elapsed - move_s), -self._reach_m)
        return cubic_path(float(self._leg_from[j]), end, elapsed, move_s)

    # --- physics callback ----------------------------------------------------------------
    def __call__(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Element laws, every physics step: ``ctrl`` of the cable, shear and strut actuators.

        Cables get -T, the elastic part T0 + K (L - L0) of :func:`laws.cable_tension_n` at the
        filtered command of :meth:`filtered_commands`; the model adds the damping -C v (cable
        actuator velocity bias, strut joint damping) and the clamps (see :meth:`_bind`).
        Written with four numpy operations into preallocated buffers and views of ``data``:
        it runs every step, and each operation costs ~0.7 us there.
        """
        if data is not self._bound:
            self._bind(model, data)
        dt = data.time - self._t_command
        e = math.exp(-dt * self._inv_tau) if dt > 0.0 else 1.0
        powers = self._powers
        powers[1] = e
        powers[2] = e * e
        np.dot(powers, self._tension_poly, out=self._coef)    # offsets, then slopes (see above)
        # Cables: -T (elastic tension T in [0, Tmax]); shear tendons: f = 2M = -2 K_M beta
        # (torque on the fixed tendon beta = (qA - qB)/2; each hinge gets f/2).
        out = self._out
        np.multiply(self._slope, self._ten_length[self._law_tendons], out=out)
        out += self._offset
        # MuJoCo does the rest (builder._callback_element_actuators): the ctrlrange clamps -T
        # to T in [0, Tmax], the actuator's velocity bias adds the damping -C v, and the
        # tendon's actuator force range keeps T + C v tension-only.
        self._ctrl[self._law_acts] = out
        self._ctrl[self._strut_acts] = self._strut_force

    def _bind(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Cache the views of ``data`` and the buffers the callback writes into.

        Raises:
            ValueError: the cable actuators are not as the law relies on (see
                :meth:`__call__`): ctrl clamped to [-Tmax, 0], damping -C v as their velocity
                bias, the tendon force range [-Tmax, 0].
        """
        law, m = self.law, self._n_law
        acts, tendons, tmax = self.index.cable_act, self.index.cable_tendon, law.max_tension_n
        as_built = (not model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_CLAMPCTRL
                    and model.actuator_ctrllimited[acts].all()
                    and np.allclose(model.actuator_ctrlrange[acts], [-tmax, 0.0])
                    and np.allclose(model.actuator_biasprm[acts, 2], -law.damping_n_s_m)
                    and model.tendon_actfrclimited[tendons].all()
                    and np.allclose(model.tendon_actfrcrange[tendons], [-tmax, 0.0]))
        if not as_built:
            raise ValueError("cable actuators and tendons are not as builder.build_spec makes "
                             "them (ctrlrange and tendon actuatorfrcrange [-cable.max_tension_n, "
                             "0], velocity bias -cable.damping_n_s_m): the callback law relies on it")
        self._bound = data
        self._ten_length, self._ctrl = data.ten_length, data.ctrl
        self._strut_acts = self.index.strut_act
        self._strut_force = law.strut_force_n
        self._inv_tau = 1.0 / law.filter_tau_s
        self._powers = np.ones(3)   # 1, e, e^2
        self._coef = np.empty(2 * m)
        self._offset, self._slope = self._coef[:m], self._coef[m:]
        self._out = np.empty(m)

    # --- legs and grips (control period) -----------------------------------------------------
    def initial_grips(self, data: mujoco.MjData) -> None:
        """Lock every foot where it stands (call after ``mj_forward``)."""
        for j in self._legged:
            self._lock(data, j)
        self._write_moving_targets(data.ctrl, data.time)

    def update_legs(self, data: mujoco.MjData) -> tuple[list[int], list[int]]:
        """Advance every leg's grip state machine; write leg targets and grip toggles.

        Only legs on a path (moving, searching, or just arrived) get a new target
        (:meth:`_leg_target`); the others keep their final one in ``ctrl``.

        Returns:
            (touchdowns, lift-offs): leg indices that locked / released in this period.
        """
        ix = self.index
        t = data.time
        if self._moving_legs:
            self._write_moving_targets(data.ctrl, t)
        touchdowns, liftoffs = [], []
        locked, lifted = Grip.LOCKED, Grip.LIFTED
        lift = self.leg_lift.tolist()
        contacts = None
        for j, state in enumerate(self.grip):
            up = lift[j]
            if (state is locked and not up) or (state is lifted and up) or j in self._legless:
                continue   # no transition possible (the common case; a legless bar: never)
            if contacts is None:
                contacts = views.foot_contacts(ix, data).tolist()
            done = (t - self._leg_t0[j]) >= self._move_time_s
            new, touchdown = next_state(state, up, contacts[j], done)
            if new == state:
                continue
            if touchdown:
                self._lock(data, j)
                touchdowns.append(j)
            elif state == Grip.LOCKED:
                data.eq_active[ix.grip_eq[j]] = 0
                liftoffs.append(j)
            self.grip[j] = new
        return touchdowns, liftoffs

    def _write_moving_targets(self, ctrl: np.ndarray, t: float) -> None:
        """ctrl of every leg on a path = its :meth:`_leg_target` at ``t``; a leg whose path
        has ended (and that does not search) leaves the set after this final write."""
        acts, duration = self._leg_act_list, self._move_time_s
        for j in list(self._moving_legs):
            ctrl[acts[j]] = self._leg_target(j, t)
            if not self._leg_search[j] and t - float(self._leg_t0[j]) >= duration:
                self._moving_legs.discard(j)

    def _lock(self, data: mujoco.MjData, j: int) -> None:
        ix = self.index
        foot = data.site_xpos[ix.foot_site[j]]
        # Pin the foot centre one foot radius off the terrain surface, not where the (slightly
        # penetrated) foot is, so grip and contact do not fight (docs/mujoco_notes.md).
        s, surface, _ = self.terrain.project(np.array([[foot[0], foot[2]]]), solid_only=True)
        _, _, normal = self.terrain.frame_at(float(s[0]))
        # Near a convex edge the pin lies along the mean normal (edge_grip_normal): the foot
        # hooks over a step's edge; the normal it reports to the fitting stays the local one.
        offset = edge_grip_normal(self.terrain, float(s[0]), self.config.legs.edge_span_m)
        pin = surface[0] + offset * self.config.geometry.foot_radius_m
        self.grip_normal[j] = normal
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
        self._moving_legs.add(j)

    @property
    def grip_states(self) -> np.ndarray:
        """Grip state per leg (:class:`Grip` values), (N+1,) int8."""
        return np.array(self.grip, dtype=np.int8)   # Grip is an IntEnum
