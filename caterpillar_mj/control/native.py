"""Native backend: the element laws as MuJoCo actuators; Python writes commands only.

``controller.backend: native`` builds (``builder._native_element_actuators``, coefficients
from :func:`caterpillar_mj.laws.cable_coefficients`; the derivation is in
``docs/performance.md``, "Native backend"):

* each cable as a ``general`` actuator on its tendon with ``filterexact`` dynamics: ``ctrl`` is the
  command c, ``act`` the filtered command cf, and gain and bias are affine in the length, so its
  force is the cable law but for the term -dK dL cf^2;
* that term as two more ``filterexact`` actuators on the tendon with gain -dK dL: after a command
  change at t_c (a = cf_c - c, e = exp(-(t - t_c)/tau)), cf^2 = (c^2 + 2 c a e) + a^2 e^2, a filter
  of time constant tau with target c^2 started at c^2 + 2 c a (``..._quadratic_slow``) plus one of
  tau / 2 with target 0 started at a^2 (``..._quadratic_fast``). Python sets their ``ctrl`` and
  ``act`` at each command change only; MuJoCo integrates both exactly;
* tension only: the tendon's ``actuatorfrcrange = [-Tmax, 0]`` clamps the sum of the three cable
  actuators, damping included (the callback backend also clamps the elastic part to [0, Tmax]: the
  two differ only for a slack cable being stretched);
* each strut as a ``general`` actuator with gain 0 and bias ``F_s0 - C v``; the internal torque as
  the stiffness ``2 K_M`` of the fixed shear tendon.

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
    """Low level of the native backend: commands into ``ctrl``; MuJoCo applies the laws. Not a
    physics callback: the simulation installs none for this backend. Bound to one ``MjData``
    (``data``), whose cable ``ctrl`` / ``act`` it keeps in step with the commands; it writes
    them only when a command changes. The tempo (:meth:`set_tempo`) sets the filter time
    constants in ``dynprm`` (the model's ``actuator_dynprm``, or a batch world's row of it)."""

    def __init__(self, config: Config, index: views.ModelIndex, terrain: Terrain,
                 model: mujoco.MjModel, data: mujoco.MjData, legs=None,
                 dynprm: np.ndarray | None = None):
        self._data = data
        self._dynprm = model.actuator_dynprm if dynprm is None else dynprm
        self._act_adr = np.asarray(model.actuator_actadr[index.cable_act], dtype=np.int64)
        if np.any(self._act_adr < 0):
            raise ValueError("the model has no filter state on its cable actuators: build it "
                             "with controller.backend: native")
        self._slow_act, self._fast_act = (
            np.array([mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR,
                                        names.cable_quadratic(i, s, speed))
                      for i, s in index.plan.cables()]) for speed in ("slow", "fast"))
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
        """Nothing: MuJoCo's actuators apply the law, not the callback's coefficients."""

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
        for cf and the slow cf^2 part, half that for its fast part. The states are continuous
        across the change, and cf and both cf^2 parts stay exact with e decaying at the new
        rate from then on."""
        super()._set_tempo_constants(tempo)
        tau, dyn = self.law.filter_tau_s, self._dynprm
        dyn[self.index.cable_act, 0] = tau
        dyn[self._slow_act, 0] = tau
        dyn[self._fast_act, 0] = tau / 2

    def __call__(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        raise RuntimeError("the native backend has no physics callback")
