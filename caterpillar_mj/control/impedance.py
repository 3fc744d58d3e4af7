"""Element laws of the low level (thesis 6.1, 7.2; spec section 2). Pure, vectorised numpy.

Sign convention: an axial force F > 0 is compression (pushes the bar ends apart),
L is the element length (m) and v = dL/dt (m/s). The general law is
``F = F0 + K (L0 - L) - C v``; a strut has K = 0 and F0 = F_s0; a cable has
F0 = -F_s0 / 2 and only pulls (F <= 0). Cable tension is T = -F >= 0.

K and L0 follow the *filtered* command cf in [0, 1]: ``tau dcf/dt = c - cf``;
c = 0 is relaxed (low K, long L0), c = 1 shrunken (high K, short L0).
"""

from __future__ import annotations

import dataclasses

import numpy as np

from ..config import Config


@dataclasses.dataclass(frozen=True)
class ElementLaw:
    """Constants of the element laws, taken from a :class:`Config`.

    Attributes:
        strut_force_n: F_s0, constant strut compression (N).
        stiffness_relaxed_n_m, stiffness_shrunk_n_m: K at cf = 0 and cf = 1 (N/m).
        rest_length_relaxed_m, rest_length_shrunk_m: L0 at cf = 0 and cf = 1 (m).
        damping_n_s_m: C, the same for cables and struts (N s/m).
        filter_tau_s: time constant of the command low-pass filter (s).
        max_tension_n: cable tension clamp (N).
        shear_stiffness_n_m_rad: K_M of the internal torque (N m/rad).
    """
    strut_force_n: float
    stiffness_relaxed_n_m: float
    stiffness_shrunk_n_m: float
    rest_length_relaxed_m: float
    rest_length_shrunk_m: float
    damping_n_s_m: float
    filter_tau_s: float
    max_tension_n: float
    shear_stiffness_n_m_rad: float

    @classmethod
    def from_config(cls, config: Config) -> "ElementLaw":
        c = config.cable
        return cls(config.strut.force_n, c.stiffness_relaxed_n_m, c.stiffness_shrunk_n_m,
                   c.rest_length_relaxed_m, c.rest_length_shrunk_m, c.damping_n_s_m,
                   c.filter_tau_s, c.max_tension_n, config.shear.stiffness_n_m_rad)

    @property
    def resting_tension_n(self) -> float:
        """T0 = F_s0 / 2: the tension of both cables in an unloaded segment (eq. 6.14)."""
        return 0.5 * self.strut_force_n


def filtered_command(command, start_value, elapsed_s, tau_s: float) -> np.ndarray:
    """Exact solution of ``tau dcf/dt = c - cf`` after ``elapsed_s`` of a constant command c."""
    decay = np.exp(-np.maximum(elapsed_s, 0.0) / tau_s)
    return command + (start_value - command) * decay


def stiffness_n_m(cf, law: ElementLaw) -> np.ndarray:
    """K(cf) = Kmin + cf (Kmax - Kmin)."""
    return law.stiffness_relaxed_n_m + cf * (law.stiffness_shrunk_n_m - law.stiffness_relaxed_n_m)


def rest_length_m(cf, law: ElementLaw) -> np.ndarray:
    """L0(cf) = L0r - cf (L0r - L0s)."""
    return law.rest_length_relaxed_m - cf * (law.rest_length_relaxed_m - law.rest_length_shrunk_m)


def command_for_rest_length(length_m, law: ElementLaw) -> np.ndarray:
    """Inverse of :func:`rest_length_m`, clipped to [0, 1] (used by the ganglia)."""
    span = law.rest_length_relaxed_m - law.rest_length_shrunk_m
    return np.clip((law.rest_length_relaxed_m - np.asarray(length_m)) / span, 0.0, 1.0)


def cable_elastic_tension_n(length_m, cf, law: ElementLaw) -> np.ndarray:
    """Tension without the damping term: T = F_s0/2 + K(cf) (L - L0(cf)), clamped to [0, Tmax]."""
    t = law.resting_tension_n + stiffness_n_m(cf, law) * (length_m - rest_length_m(cf, law))
    return np.clip(t, 0.0, law.max_tension_n)


def cable_tension_n(length_m, velocity_m_s, cf, law: ElementLaw) -> np.ndarray:
    """Full cable law: T = F_s0/2 + K (L - L0) + C v, tension only (T >= 0)."""
    t = (law.resting_tension_n + stiffness_n_m(cf, law) * (length_m - rest_length_m(cf, law))
         + law.damping_n_s_m * velocity_m_s)
    return np.clip(t, 0.0, law.max_tension_n)


def strut_force_n(velocity_m_s, law: ElementLaw) -> np.ndarray:
    """Strut law (7.1): F = F_s0 - C v (compression > 0)."""
    return law.strut_force_n - law.damping_n_s_m * np.asarray(velocity_m_s)


def shear_torque_n_m(beta_rad, law: ElementLaw) -> np.ndarray:
    """Internal torque (6.9): M = -K_M beta, applied at both strut-bar hinges."""
    return -law.shear_stiffness_n_m_rad * np.asarray(beta_rad)
