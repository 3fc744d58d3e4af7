"""The one-segment rig: a held posterior bar, loads ramped onto the anterior bar, and what
is sampled (see the package docstring for how the bar is held and the loads' directions)."""

from __future__ import annotations

import dataclasses
from typing import Callable

import mujoco
import numpy as np

from .. import names, views
from ..config import Config
from .. import laws
from ..simulation import Simulation


HOLD_ARMATURE = 1.0e3
"""Armature (kg, kg m^2) of the root joints: 0.2 N accelerates the held bar by 2e-4 m/s^2."""
ISOMETRIC_ARMATURE = 1.0e5
"""Armature of the strut joints in the isometric test: the 0.27 N net pull moves the bar < 5 um in 2 s."""
SLACK_FRACTION = 0.01
"""A cable counts as slack when its tension is below this fraction of F_s0 / 2."""
RAMP_S = 0.3      # loads rise along a cubic over this time, so the lightly damped shear mode is not kicked
HOLD_S = 0.9      # then stay constant; the axial/bending time constants are ~3C/(2K) ~ 20 ms


def segment_config(config: Config, **overrides) -> Config:
    """``config`` as one segment without gravity, starting at its unloaded equilibrium.

    The strut starts at the rest length of the stance command, L0(c_stance) (eq. 6.13 with
    L01 = L02), so that no transient excites the segment before it is loaded.

    Args:
        config: the model parameters to start from.
        **overrides: further dotted overrides, written with ``__`` for the dot
            (``strut__force_n=0.1``).
    """
    law = laws.ElementLaw.from_config(config)
    rest = float(laws.rest_length_m(config.cpg.stance_command, law))
    dotted = {"geometry.n_segments": 1, "sim.gravity_m_s2": 0.0, "geometry.strut_length_m": rest}
    dotted.update({k.replace("__", "."): v for k, v in overrides.items()})
    return config.replace(**dotted)


def _rig_hook(hold_anterior: bool, then: Callable[[mujoco.MjSpec], None] | None
              ) -> Callable[[mujoco.MjSpec], None]:
    def hook(spec: mujoco.MjSpec) -> None:
        for joint in names.ROOT_JOINTS:
            spec.joint(joint).armature = HOLD_ARMATURE
        if hold_anterior:
            for joint in (names.strut_hinge_posterior(1), names.strut_slide(1),
                          names.strut_hinge_anterior(1)):
                spec.joint(joint).armature = ISOMETRIC_ARMATURE
        for j in (0, 1):   # no terrain contact: the segment floats, held only at bar_0
            foot = spec.geom(names.foot(j))
            foot.contype = 0
            foot.conaffinity = 0
        if then is not None:
            then(spec)
    return hook


@dataclasses.dataclass
class Sample:
    """One segment's state, all arrays over time (SI units)."""
    time_s: np.ndarray
    strut_length_m: np.ndarray
    bending_rad: np.ndarray
    shear_rad: np.ndarray
    top_length_m: np.ndarray
    bottom_length_m: np.ndarray
    top_tension_n: np.ndarray
    bottom_tension_n: np.ndarray
    internal_torque_n_m: np.ndarray
    area_m2: np.ndarray
    filtered_command: np.ndarray      # (n, 2)

    def last(self, key: str) -> float:
        """The last sample of ``key`` as a float."""
        return float(getattr(self, key)[-1])


class SegmentRig:
    """One segment, posterior bar held, no gravity, no terrain contact, grips released.

    Args:
        config: parameters; use :func:`segment_config` to get one segment without gravity.
        hold_anterior: also hold the anterior bar (isometric experiments).
        spec_hook: a further edit of the ``MjSpec`` (applied after the rig's own).
    """

    def __init__(self, config: Config, hold_anterior: bool = False,
                 spec_hook: Callable[[mujoco.MjSpec], None] | None = None):
        if config.geometry.n_segments != 1:
            raise ValueError(f"geometry.n_segments: the rig needs 1 segment, got "
                             f"{config.geometry.n_segments}")
        self.sim = Simulation(config, high_level=None,
                              spec_hook=_rig_hook(hold_anterior, spec_hook))
        self.law = self.sim.low.law
        self.release_grips()
        self.rest_direction_xz = self.strut_direction_xz()

    def release_grips(self) -> None:
        """Deactivate both grip equalities (``Simulation.reset`` locks them again)."""
        self.sim.data.eq_active[self.sim.index.grip_eq] = 0

    def close(self) -> None:
        self.sim.close()

    def __enter__(self) -> "SegmentRig":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    @property
    def anterior_body(self) -> int:
        return int(self.sim.index.bar_body[1])

    def strut_direction_xz(self) -> np.ndarray:
        """Unit vector from the posterior to the anterior bar midpoint, world (x, z)."""
        mid = views.bar_mid_xz(self.sim.index, self.sim.data)
        u = mid[1] - mid[0]
        return u / np.linalg.norm(u)

    def set_load(self, force_xz=(0.0, 0.0), torque_y_n_m: float = 0.0) -> None:
        """Apply a force (N, world x and z) and a torque (N m, about +y) at the anterior bar's centre."""
        self.sim.data.xfrc_applied[self.anterior_body] = [force_xz[0], 0.0, force_xz[1],
                                                          0.0, torque_y_n_m, 0.0]

    def run(self, duration_s: float,
            load: Callable[[float, "SegmentRig"], tuple[tuple[float, float], float]] | None = None
            ) -> Sample:
        """Step ``duration_s`` (s) with the load ``load(t, rig) -> ((Fx, Fz) [N], My [N m])``
        set at the start of every control period (None keeps the current ``xfrc_applied``);
        returns the state sampled at the end of every control period."""
        sim = self.sim
        chunk = sim.steps_per_control
        n = max(1, int(round(duration_s / (chunk * sim.config.sim.timestep_s))))
        rows: dict[str, list] = {f.name: [] for f in dataclasses.fields(Sample)}
        for _ in range(n):
            if load is not None:
                force, torque = load(sim.time_s, self)
                self.set_load(force, torque)
            sim.step(chunk)
            self._sample(rows)
        return Sample(**{k: np.asarray(v) for k, v in rows.items()})

    def _sample(self, rows: dict[str, list]) -> None:
        s = self.sim.state()
        values = (s.time_s, s.strut_length_m[0], s.bending_rad[0], s.shear_rad[0],
                  s.cable_length_m[0], s.cable_length_m[1], s.cable_tension_n[0],
                  s.cable_tension_n[1], s.internal_torque_n_m[0], s.area_m2,
                  s.cable_filtered_command.copy())
        for row, value in zip(rows.values(), values, strict=True):   # Sample's field order
            row.append(value)


def ramp(amplitude: float, start_s: float = 0.0, ramp_s: float = RAMP_S) -> Callable[[float], float]:
    """A load that rises from 0 to ``amplitude`` along the cubic 3u^2 - 2u^3 (zero end slopes)."""
    def f(t: float) -> float:
        u = min(max((t - start_s) / ramp_s, 0.0), 1.0)
        return amplitude * (3 * u * u - 2 * u ** 3)
    return f


def axial_load(force_n: float, **kw):
    """Compression ``force_n`` (N) along the strut's rest direction, towards the posterior bar (a dead load)."""
    f = ramp(force_n, **kw)
    return lambda t, rig: (tuple(-f(t) * rig.rest_direction_xz), 0.0)


def torque_load(torque_n_m: float, **kw):
    """Torque ``torque_n_m`` (N m) about +y on the anterior bar."""
    f = ramp(torque_n_m, **kw)
    return lambda t, rig: ((0.0, 0.0), f(t))


def _across(force_n: float, u: np.ndarray) -> tuple[tuple[float, float], float]:
    """A force ``force_n`` (N) along the unit vector ``u`` (x, z) turned by -90 deg; no torque."""
    return (force_n * u[1], -force_n * u[0]), 0.0


def normal_load(force_n: float, **kw):
    """Force ``force_n`` (N) normal to the current strut direction (u turned by -90 deg)."""
    f = ramp(force_n, **kw)
    return lambda t, rig: _across(f(t), rig.strut_direction_xz())


def lateral_load(force_n: float, **kw):
    """Force ``force_n`` (N) normal to the strut's rest direction (turned by -90 deg; a dead load)."""
    f = ramp(force_n, **kw)
    return lambda t, rig: _across(f(t), rig.rest_direction_xz)


def is_slack(top_tension_n, bottom_tension_n, law: laws.ElementLaw) -> bool:
    """True if either cable's tension is, at any sample, below ``SLACK_FRACTION`` of F_s0 / 2."""
    lowest = min(np.min(top_tension_n), np.min(bottom_tension_n))
    return bool(lowest < SLACK_FRACTION * law.resting_tension_n)


def went_slack(sample: Sample, law: laws.ElementLaw) -> bool:
    """True if a cable went slack at any time of ``sample`` (thesis 6.3.2: "at least one cable
    becomes loose")."""
    return is_slack(sample.top_tension_n, sample.bottom_tension_n, law)
