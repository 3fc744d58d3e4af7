"""Native backend: the element laws as MuJoCo actuators; Python writes commands only.

``controller.backend: native`` builds (see ``builder._native_element_actuators``; the
coefficients come from :func:`caterpillar_mj.laws.cable_coefficients`):

* each cable as a ``general`` actuator on its tendon with ``filterexact`` dynamics
  (time constant tau = ``cable.filter_tau_s``): ``ctrl`` is the command c in [0, 1], the
  actuator state ``act`` is the filtered command cf, integrated exactly;
* its force ``gain(L) * cf + bias(L, v)`` with affine gain and bias. The cable law
  T = T0 + K(cf) (L - L0(cf)) + C v with K = Kr + dK cf and L0 = L0r - dL cf expands to

      -T = (-T0 + Kr L0r) - Kr L - C v  +  cf (dK L0r - Kr dL - dK L)  -  dK dL cf^2

  The first three terms are the bias, the cf term the gain. The cf^2 term cannot be
  written as gain * act + bias. It is carried, exactly, by two more ``filterexact``
  actuators on the same tendon with fixed gain -dK dL: after a command change at t_c
  (filter state cf_c, a = cf_c - c), cf(t) = c + a e(t) with e = exp(-(t - t_c)/tau), so

      cf^2 = (c^2 + 2 c a e)  +  a^2 e^2

  The first part is a filter of time constant tau with target c^2 started at c^2 + 2 c a
  (``cable_i_top_quadratic_slow``), the second a filter of time constant tau / 2 with
  target 0 started at a^2 (``..._quadratic_fast``). At each command change Python sets
  their ``ctrl`` (targets) and restarts their states (``act``) at those values; their sum
  is continuous (it equals cf_c^2 at t_c) and ``filterexact`` integrates both exactly at
  every physics step, so nothing is approximated and nothing runs between commands;
* tension only: the tendon's ``actuatorfrcrange = [-Tmax, 0]`` clamps the *sum* of the
  three cable actuators, damping included (the spec law: F <= 0 on F0 + K (L0 - L) - C v;
  the callback backend has the same tendon range and also clamps the elastic part to
  [0, Tmax] with its ctrlrange, which differs only for a slack cable being stretched);
* each strut as a ``general`` actuator with gain 0 and bias ``F_s0 - C v``;
* the internal torque as the stiffness ``2 K_M`` of the fixed shear tendon.

Legs and grips are handled as in the callback backend, at the control period.
"""

from __future__ import annotations

import mujoco
import numpy as np

from .. import names, views
from ..config import Config
from ..laws import quadratic_states
from ..terrain import Terrain
from .lowlevel import LowLevelController


class NativeLowLevelController(LowLevelController):
    """Low level of the native backend: commands into ``ctrl``; MuJoCo applies the laws.

    Not a physics callback: the simulation installs none for this backend. Bound to one
    ``MjData`` (``data``), whose cable ``ctrl`` / ``act`` it keeps in step with the
    commands; it writes them only when a command changes. The tempo (:meth:`set_tempo`)
    sets the filter time constants in ``dynprm`` (the model's ``actuator_dynprm``, or a
    batch world's row of it).
    """

    def __init__(self, config: Config, index: views.ModelIndex, terrain: Terrain,
                 model: mujoco.MjModel, data: mujoco.MjData, legs=None,
                 dynprm: np.ndarray | None = None):
        self._data = data
        self._dynprm = model.actuator_dynprm if dynprm is None else dynprm
        self._act_adr = np.asarray(model.actuator_actadr[index.cable_act], dtype=np.int64)
        if np.any(self._act_adr < 0):
            raise ValueError("the model has no filter state on its cable actuators: build it "
                             "with controller.backend: native")
        ids = {speed: np.array([mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR,
                                                  names.cable_quadratic(i, s, speed))
                                for i, s in index.plan.cables()])
               for speed in ("slow", "fast")}
        self._slow_act, self._fast_act = ids["slow"], ids["fast"]
        self._slow_adr = np.asarray(model.actuator_actadr[self._slow_act], dtype=np.int64)
        self._fast_adr = np.asarray(model.actuator_actadr[self._fast_act], dtype=np.int64)
        super().__init__(config, index, terrain, legs)

    def reset(self, time_s: float) -> None:
        super().reset(time_s)
        self._data.act[self._act_adr] = self._cf_start
        self._write(self._data)

    def set_cable_commands(self, commands, time_s: float) -> None:
        before = self.command
        super().set_cable_commands(commands, time_s)
        if self.command is not before:   # changed: restart the cf^2 filters
            self._write(self._data)

    def _update_law_coefficients(self) -> None:
        """Nothing: the callback law's coefficients (``LowLevelController``) are not used
        here, MuJoCo's actuators apply the law."""

    def _write(self, data: mujoco.MjData) -> None:
        c = self.command
        slow, fast = quadratic_states(c, self._cf_start)
        ctrl, act = data.ctrl, data.act
        ctrl[self.index.cable_act] = c
        ctrl[self._slow_act] = c * c
        ctrl[self._fast_act] = 0.0
        act[self._slow_adr] = slow
        act[self._fast_adr] = fast

    def rebind(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        super().rebind(model, data)
        self._data, self._dynprm = data, model.actuator_dynprm

    def _set_tempo_constants(self, tempo: float) -> None:
        """As the callback backend's, and the filter actuators' time constants: tau / tempo
        for the cable filters (cf) and the slow cf^2 part, half that for its fast part. The
        filter states are continuous across the change, and ``filterexact`` goes on
        integrating them exactly with the new constants: cf = c + (cf_c - c) e and the cf^2
        parts (c^2 + 2 c a e, a^2 e^2) stay exact when e decays at the new rate from then on."""
        super()._set_tempo_constants(tempo)
        tau, dyn = self.law.filter_tau_s, self._dynprm
        dyn[self.index.cable_act, 0] = tau
        dyn[self._slow_act, 0] = tau
        dyn[self._fast_act, 0] = tau / 2

    def __call__(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        raise RuntimeError("the native backend has no physics callback")
