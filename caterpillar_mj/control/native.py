"""Native backend: the element laws as MuJoCo actuators; Python writes commands only.

``controller.backend: native`` builds (see ``builder._native_element_actuators``):

* each cable as a ``general`` actuator on its tendon with ``filterexact`` dynamics
  (time constant ``cable.filter_tau_s``): ``ctrl`` is the command c in [0, 1], the
  actuator state ``act`` is the filtered command cf, integrated exactly;
* its force ``gain(L) * cf + bias(L, v)`` with affine gain and bias. The cable law
  T = T0 + K(cf) (L - L0(cf)) + C v with K = Kr + dK cf and L0 = L0r - dL cf expands to

      -T = (-T0 + Kr L0r) - Kr L - C v  +  cf (dK L0r - Kr dL - dK L)  -  dK dL cf^2

  The first three terms are the bias, the cf term the gain. The cf^2 term cannot be
  written as gain * act + bias, so a second, direct actuator on the same tendon
  (``cable_i_top_quadratic``) carries it: at every call of :meth:`advance` (each batch
  of physics steps, i.e. each control period) its ``ctrl`` is set to ``-dK dL`` times the
  mean of cf^2 over the physics steps of the batch. The filter is analytic, so that mean
  is exact; the only error is that the term is held constant within the batch instead of
  following cf^2 step by step: at most ``dK dL |d(cf^2)/dt| P / 2`` with period P
  (0.05 N x 6.6 /s x 2.5 ms = 0.8 mN right after a full command step, 2 % of the 40 mN
  resting tension, zero on average over each period, and far smaller in steady phases);
* tension only: the tendon's ``actuatorfrcrange = [-Tmax, 0]`` clamps the *sum* of the
  two cable actuators, damping included (the spec law: F <= 0 on F0 + K (L0 - L) - C v);
* each strut as a ``general`` actuator with gain 0 and bias ``F_s0 - C v``;
* the internal torque as the stiffness ``2 K_M`` of the fixed shear tendon.

Legs and grips are handled as in the callback backend, at the control period.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from .. import names, physics
from ..config import Config
from ..terrain import Terrain
from .lowlevel import LowLevelController


def cable_quadratic(i: int, side: str) -> str:
    """Name of the direct actuator that carries the cf^2 term of cable (i, side)."""
    return f"{names.cable(i, side)}_quadratic"


@dataclasses.dataclass(frozen=True)
class CableCoefficients:
    """Affine gain / bias of a native cable actuator (force > 0 lengthens the tendon).

    force = (gain0 + gain1 L) cf + bias0 + bias1 L + bias2 v + quadratic * cf^2
    """
    gain0_n: float
    gain1_n_m: float
    bias0_n: float
    bias1_n_m: float
    bias2_n_s_m: float
    quadratic_n: float


def cable_coefficients(config: Config) -> CableCoefficients:
    """Coefficients of the cable law of :mod:`impedance` for the native actuators."""
    c = config.cable
    t0 = 0.5 * config.strut.force_n
    kr, dk = c.stiffness_relaxed_n_m, c.stiffness_shrunk_n_m - c.stiffness_relaxed_n_m
    l0r, dl = c.rest_length_relaxed_m, c.rest_length_relaxed_m - c.rest_length_shrunk_m
    return CableCoefficients(gain0_n=dk * l0r - kr * dl, gain1_n_m=-dk,
                             bias0_n=-t0 + kr * l0r, bias1_n_m=-kr,
                             bias2_n_s_m=-c.damping_n_s_m, quadratic_n=-dk * dl)


def mean_square_filtered(command: np.ndarray, start: np.ndarray, n_steps: int, dt_s: float,
                         tau_s: float) -> np.ndarray:
    """Mean of cf^2 over the ``n_steps`` physics steps from a filter state ``start``.

    cf_n = c + (cf_0 - c) r^n with r = exp(-dt / tau) (``filterexact``), n = 0 .. n_steps-1.
    """
    r = math.exp(-dt_s / tau_s)
    k = max(int(n_steps), 1)
    if r >= 1.0 or k == 1:
        m1 = m2 = 1.0
    else:
        m1 = (1.0 - r ** k) / (k * (1.0 - r))
        m2 = (1.0 - r ** (2 * k)) / (k * (1.0 - r * r))
    a = start - command
    return command * command + 2.0 * command * a * m1 + a * a * m2


class NativeLowLevelController(LowLevelController):
    """Low level of the native backend: commands into ``ctrl``; MuJoCo applies the laws.

    Not a physics callback: the simulation installs none for this backend. Bound to one
    ``MjData`` (``data``), whose cable ``ctrl`` / ``act`` it keeps in step with the
    commands.
    """

    def __init__(self, config: Config, index: physics.ModelIndex, terrain: Terrain,
                 model: mujoco.MjModel, data: mujoco.MjData):
        self._data = data
        self._dt_s = float(model.opt.timestep)
        self._act_adr = np.asarray(model.actuator_actadr[index.cable_act], dtype=np.int64)
        if np.any(self._act_adr < 0):
            raise ValueError("the model has no filter state on its cable actuators: build it "
                             "with controller.backend: native")
        n = index.n_segments
        self._quad_act = np.array([mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR,
                                                     cable_quadratic(i, s))
                                   for i in range(1, n + 1) for s in names.CABLE_SIDES])
        self._quad_n = cable_coefficients(config).quadratic_n
        self._fmax = config.cable.max_tension_n
        self._means: dict[int, tuple[float, float]] = {}   # n_steps -> (mean r^n, mean r^2n)
        super().__init__(config, index, terrain)

    def reset(self, time_s: float) -> None:
        super().reset(time_s)
        d = self._data
        d.act[self._act_adr] = self._cf_start
        d.ctrl[self.index.cable_act] = self.command
        self.advance(d, 1)

    def set_cable_commands(self, commands, time_s: float) -> None:
        super().set_cable_commands(commands, time_s)
        self._data.ctrl[self.index.cable_act] = self.command

    def _update_law_coefficients(self) -> None:
        super()._update_law_coefficients()
        # quad * mean(cf^2) = P + Q e m1 + W e^2 m2 with cf = c + delta e (mean_square_filtered)
        c, delta, q = self.command, self._cf_start - self.command, self._quad_n
        self._msq = (q * c * c, 2.0 * q * c * delta, q * delta * delta)

    def advance(self, data: mujoco.MjData, n_steps: int) -> None:
        """Before ``n_steps`` physics steps: the cf^2 term, as its mean over those steps
        (= ``quadratic_n * mean_square_filtered(...)``, with the coefficients cached)."""
        means = self._means.get(n_steps)
        if means is None:
            r = math.exp(-self._dt_s / self.law.filter_tau_s)
            k = max(int(n_steps), 1)
            m1 = 1.0 if k == 1 else (1.0 - r ** k) / (k * (1.0 - r))
            m2 = 1.0 if k == 1 else (1.0 - r ** (2 * k)) / (k * (1.0 - r * r))
            means = self._means[n_steps] = (m1, m2)
        e = math.exp(-max(data.time - self._t_command, 0.0) / self.law.filter_tau_s)
        p, q, w = self._msq
        value = p + q * (e * means[0]) + w * (e * e * means[1])
        if -self._quad_n > self._fmax:
            np.clip(value, -self._fmax, 0.0, out=value)
        data.ctrl[self._quad_act] = value

    def __call__(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        raise RuntimeError("the native backend has no physics callback")
