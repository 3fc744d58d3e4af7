"""One-segment experiments of thesis chapter 6 and section 8.3, measured beside the analytic results.

Each experiment builds a one-segment caterpillar without gravity whose posterior bar
(``bar_0``) is held, whose feet cannot touch the terrain and whose grips are released,
applies a load at the anterior bar's centre of mass (the strut joint) and compares the
settled shape and forces with :mod:`caterpillar_mj.geometry`:

========================  ====================================================  ================
experiment                what is checked                                       thesis
========================  ====================================================  ================
``equilibrium``           no load: L_k = L0k, T_k = F_s0/2, M = 0               eqs. 6.12-6.14
``axial``                 compression F: s = L0 - F/(2K), T = (F_s0 - F)/2      eq. 6.15, Fig. 6.15a
``bending-torque``        torque M: theta = asin(2M/(K b^2)), s = L0             eq. 6.16, Fig. 6.15b
``bending-force``         force F normal to the strut: theta ~ F L0/(K b^2)      eq. 6.17, Fig. 6.15c
``tetanic``               isometric force rise at L0r after a 0 -> 1 step        Fig. 8.4, Table 8.2
========================  ====================================================  ================

The softness experiments also load a second segment to 1.25 x the analytic load limit
and report whether a cable went slack there (``overload_slack``, thesis 6.3.2: "beyond
that maximum, at least one cable becomes loose").

Sign conventions (physics_spec.md sections 1, 5): theta > 0 when the top cable is the
longer; a bending torque M > 0 turns the anterior bar about +y (its top towards +x) and
slackens the bottom cable beyond the limit; an axial force F > 0 compresses the segment
(pushes the anterior bar towards -x); a bending force F > 0 pushes the anterior bar
"down", along the strut direction turned by -90 degrees in the x-z plane, and bends the
segment to theta > 0 (like the free end of a loaded cantilever).

How the rig holds a bar: :class:`caterpillar_mj.physics.ModelIndex` requires the root
joints of ``bar_0`` and the strut joints, so they cannot be deleted from the spec. The rig
instead gives the root joints an armature of ``HOLD_ARMATURE`` (1e3 kg, kg m^2): under the
loads used here (< 0.2 N) the posterior bar then tilts less than 1e-6 rad and accelerates
less than 2e-4 m/s^2, which leaves the segment's shape unchanged (a rigid drift). The
isometric test also gives the strut joints ``ISOMETRIC_ARMATURE``. Measured on this model:
soft equality holds (``weld`` or ``joint``) let the lightly damped shear mode (damping ratio
~0.02) self-excite at the 0.5 ms step, and armatures above ~1e5 kg on the root joints make
the lowered legs chatter on their joint limits; both corrupt the measurement.

Loads: the axial load keeps its direction (a dead load along the rest direction of the
strut); a follower compression is non-conservative and, with the default K_M, makes the
shear mode flutter. The bending force follows the strut (always normal to it).

Results are :class:`ExperimentResult` objects; :func:`cli_segment` prints them for the
``caterpillar-mj segment`` command.
"""

from __future__ import annotations

import dataclasses
import os
import pathlib
from typing import Callable, Mapping

import mujoco
import numpy as np

from . import fileio, geometry, names, physics
from .config import Config
from .control import impedance
from .simulation import Simulation, SimulationError

HOLD_ARMATURE = 1.0e3
"""Armature (kg, kg m^2) of the root joints: 0.2 N accelerates the held bar by 2e-4 m/s^2."""

ISOMETRIC_ARMATURE = 1.0e5
"""Armature of the strut joints in the isometric test: the 0.27 N net pull moves the bar < 5 um in 2 s."""

SLACK_FRACTION = 0.01
"""A cable counts as slack when its tension is below this fraction of F_s0 / 2."""

OVERLOAD_FACTOR = 1.25
"""The overload run loads the segment to this multiple of the analytic load limit."""

LOAD_FRACTION = 0.4
"""Nominal axial load and bending torque as a fraction of the analytic load limit."""

BENDING_FORCE_FRACTION = 0.2
"""Nominal bending force as a fraction of its limit F_s0 b / L0. It also shears the segment by
beta ~ F s / (2 K_M): 0.2 rad here with the default K_M. Eq. 6.17 assumes negligible shear
(thesis 6.3, item 2); measured with the default K_M, theta exceeds it by 3 % at 0.2 of the
limit and by 15 % at 0.4."""

RAMP_S = 0.3      # loads rise along a cubic over this time, so the lightly damped shear mode is not kicked
HOLD_S = 0.9      # then stay constant; the axial/bending time constants are ~3C/(2K) ~ 20 ms
TETANUS_S = 2.0   # thesis Fig. 8.4: "a tetanic stimulus of 2 seconds"

EXPERIMENTS = ("equilibrium", "axial", "bending-torque", "bending-force", "tetanic")


@dataclasses.dataclass
class ExperimentResult:
    """Measured and predicted quantities of one experiment (SI units in the key names).

    Attributes:
        experiment: experiment name (one of :data:`EXPERIMENTS`).
        measured: simulated values.
        predicted: analytic (or thesis) values, with the same keys as ``measured``.
        tolerance: absolute tolerance of each key, in the key's unit (flags: 0, must match).
        load: the applied load and commands (SI units in the key names).
        source: the thesis equations, figures or tables the prediction comes from.
        reference: further analytic values for information (not checked).
    """
    experiment: str
    measured: dict[str, float | bool]
    predicted: dict[str, float | bool]
    tolerance: dict[str, float]
    load: dict[str, float] = dataclasses.field(default_factory=dict)
    source: str = ""
    reference: dict[str, float] = dataclasses.field(default_factory=dict)

    def __post_init__(self) -> None:
        if set(self.measured) != set(self.predicted) or set(self.measured) != set(self.tolerance):
            raise ValueError(f"{self.experiment}: measured, predicted and tolerance keys differ: "
                             f"{sorted(set(self.measured) ^ set(self.predicted))}")

    def error(self, key: str) -> float:
        """|measured - predicted| of ``key`` (flags: 0 if equal, else 1)."""
        m, p = self.measured[key], self.predicted[key]
        if isinstance(p, bool) or isinstance(m, bool):
            return 0.0 if bool(m) == bool(p) else 1.0
        return abs(float(m) - float(p))

    def within(self, key: str) -> bool:
        """True if ``key`` is within its tolerance (flags must be equal)."""
        if isinstance(self.predicted[key], bool):
            return self.error(key) == 0.0
        return self.error(key) <= self.tolerance[key]

    @property
    def passed(self) -> bool:
        """True if every quantity is within its tolerance."""
        return all(self.within(k) for k in self.measured)

    def to_dict(self) -> dict:
        """Plain JSON-serialisable dict (``passed`` added per key and overall)."""
        plain = lambda d: {k: (bool(v) if isinstance(v, (bool, np.bool_)) else float(v))
                           for k, v in d.items()}
        return {"experiment": self.experiment, "measured": plain(self.measured),
                "predicted": plain(self.predicted), "tolerance": plain(self.tolerance),
                "within_tolerance": {k: self.within(k) for k in self.measured},
                "passed": self.passed, "load": plain(self.load), "source": self.source,
                "reference": plain(self.reference)}


# --- the rig --------------------------------------------------------------------------------

def segment_config(config: Config, **overrides) -> Config:
    """``config`` as one segment without gravity, starting at its unloaded equilibrium.

    The strut starts at the rest length of the stance command, L0(c_stance) (eq. 6.13 with
    L01 = L02), so that no transient excites the segment before it is loaded.

    Args:
        config: the model parameters to start from.
        **overrides: further dotted overrides, written with ``__`` for the dot
            (``strut__force_n=0.1``).
    """
    law = impedance.ElementLaw.from_config(config)
    rest = float(impedance.rest_length_m(config.cpg.stance_command, law))
    dotted = {"geometry.n_segments": 1, "sim.gravity_m_s2": 0.0, "geometry.strut_length_m": rest}
    dotted.update({k.replace("__", "."): v for k, v in overrides.items()})
    return config.replace(**dotted)


def _rig_hook(hold_anterior: bool) -> Callable[[mujoco.MjSpec], None]:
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
        own = _rig_hook(hold_anterior)

        def hook(spec):
            own(spec)
            if spec_hook is not None:
                spec_hook(spec)

        self.sim = Simulation(config, high_level=None, spec_hook=hook)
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
        mid = physics.bar_mid_xz(self.sim.index, self.sim.data)
        u = mid[1] - mid[0]
        return u / np.linalg.norm(u)

    def set_load(self, force_xz=(0.0, 0.0), torque_y_n_m: float = 0.0) -> None:
        """Apply a force (N, world x and z) and a torque (N m, about +y) at the anterior bar's centre."""
        self.sim.data.xfrc_applied[self.anterior_body] = [force_xz[0], 0.0, force_xz[1],
                                                          0.0, torque_y_n_m, 0.0]

    def run(self, duration_s: float,
            load: Callable[[float, "SegmentRig"], tuple[tuple[float, float], float]] | None = None
            ) -> Sample:
        """Step ``duration_s``, updating the load every control period and sampling the state.

        Args:
            duration_s: simulated time (s).
            load: ``load(t, rig) -> ((Fx, Fz) [N], My [N m])`` evaluated at the start of every
                control period; None keeps the current ``xfrc_applied``.

        Returns:
            The state sampled at the end of every control period.
        """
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
        rows["time_s"].append(s.time_s)
        rows["strut_length_m"].append(s.strut_length_m[0])
        rows["bending_rad"].append(s.bending_rad[0])
        rows["shear_rad"].append(s.shear_rad[0])
        rows["top_length_m"].append(s.cable_length_m[0])
        rows["bottom_length_m"].append(s.cable_length_m[1])
        rows["top_tension_n"].append(s.cable_tension_n[0])
        rows["bottom_tension_n"].append(s.cable_tension_n[1])
        rows["internal_torque_n_m"].append(s.internal_torque_n_m[0])
        rows["area_m2"].append(s.area_m2)
        rows["filtered_command"].append(s.cable_filtered_command.copy())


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


def normal_load(force_n: float, **kw):
    """Force ``force_n`` (N) normal to the current strut direction (u turned by -90 deg)."""
    f = ramp(force_n, **kw)

    def load(t, rig):
        u = rig.strut_direction_xz()
        return (f(t) * u[1], -f(t) * u[0]), 0.0
    return load


def lateral_load(force_n: float, **kw):
    """Force ``force_n`` (N) normal to the strut's rest direction (turned by -90 deg; a dead load)."""
    f = ramp(force_n, **kw)

    def load(t, rig):
        u = rig.rest_direction_xz
        return (f(t) * u[1], -f(t) * u[0]), 0.0
    return load


def is_slack(top_tension_n, bottom_tension_n, law: impedance.ElementLaw) -> bool:
    """True if either cable's tension is, at any sample, below ``SLACK_FRACTION`` of F_s0 / 2."""
    lowest = min(np.min(top_tension_n), np.min(bottom_tension_n))
    return bool(lowest < SLACK_FRACTION * law.resting_tension_n)


def went_slack(sample: Sample, law: impedance.ElementLaw) -> bool:
    """True if a cable went slack at any time of ``sample`` (thesis 6.3.2: "at least one cable
    becomes loose")."""
    return is_slack(sample.top_tension_n, sample.bottom_tension_n, law)


def _settled(config: Config, load, duration_s: float = RAMP_S + HOLD_S,
             hold_anterior: bool = False) -> tuple[Sample, impedance.ElementLaw]:
    with SegmentRig(config, hold_anterior=hold_anterior) as rig:
        return rig.run(duration_s, load), rig.law


def _overload_slack(config: Config, load) -> bool:
    """Load a fresh segment beyond its limit; True if a cable went slack (or the segment collapsed)."""
    try:
        sample, law = _settled(config, load, duration_s=RAMP_S + 0.1)
    except SimulationError:
        return True
    return went_slack(sample, law)


def _stance(config: Config) -> tuple[float, float, impedance.ElementLaw]:
    """(L0, K, law) of the stance command, the common rest length of both cables."""
    law = impedance.ElementLaw.from_config(config)
    c = config.cpg.stance_command
    return float(impedance.rest_length_m(c, law)), float(impedance.stiffness_n_m(c, law)), law


# --- experiments ------------------------------------------------------------------------------

def equilibrium(config: Config, commands: tuple[float, float] = (0.5, 0.3),
                duration_s: float = 3.0) -> ExperimentResult:
    """Shape change without external force (thesis 6.3.1, eqs. 6.12-6.14).

    The segment starts at the stance command; at t = 0 the cables are commanded to
    ``commands`` (top, bottom). After ``duration_s`` (~10 filter time constants) it is
    compared with L_k = L0(cf_k) (6.12), s and theta from (6.13), T_1 = T_2 = F_s0/2 and
    M = 0 (6.14), taking cf from the command filter at the measurement time.

    Args:
        config: parameters (made one-segment and gravity-free by :func:`segment_config`).
        commands: (top, bottom) cable commands in [0, 1].
        duration_s: settling time (s).
    """
    config = segment_config(config)
    b = config.geometry.bar_length_m
    with SegmentRig(config) as rig:
        rig.sim.set_cable_commands(list(commands))
        sample = rig.run(duration_s)
        law = rig.law
    cf = sample.filtered_command[-1]
    l01, l02 = (float(x) for x in impedance.rest_length_m(cf, law))
    s_pred, theta_pred = (float(x) for x in geometry.strut_and_bending(l01, l02, b))
    t0 = law.resting_tension_n
    measured = {
        "top_length_m": sample.last("top_length_m"),
        "bottom_length_m": sample.last("bottom_length_m"),
        "strut_length_m": sample.last("strut_length_m"),
        "bending_angle_rad": sample.last("bending_rad"),
        "shear_angle_rad": sample.last("shear_rad"),
        "top_tension_n": sample.last("top_tension_n"),
        "bottom_tension_n": sample.last("bottom_tension_n"),
        "internal_torque_n_m": sample.last("internal_torque_n_m"),
        "slack": went_slack(sample, law),
    }
    predicted = {"top_length_m": l01, "bottom_length_m": l02, "strut_length_m": s_pred,
                 "bending_angle_rad": theta_pred, "shear_angle_rad": 0.0,
                 "top_tension_n": t0, "bottom_tension_n": t0, "internal_torque_n_m": 0.0,
                 "slack": False}
    torque_scale = 0.5 * law.strut_force_n * b    # F_s0 b / 2, the bending torque limit
    tolerance = {"top_length_m": 0.01 * l01, "bottom_length_m": 0.01 * l02,
                 "strut_length_m": 0.01 * s_pred,
                 "bending_angle_rad": max(0.02 * abs(theta_pred), 1e-3),
                 "shear_angle_rad": 1e-3, "top_tension_n": 0.02 * t0, "bottom_tension_n": 0.02 * t0,
                 "internal_torque_n_m": 0.01 * torque_scale, "slack": 0.0}
    return ExperimentResult(
        "equilibrium", measured, predicted, tolerance,
        load={"top_command": commands[0], "bottom_command": commands[1], "settle_time_s": duration_s},
        source="thesis 6.3.1, eqs. 6.12-6.14 (physics_spec.md section 4)")


def axial(config: Config, load_fraction: float = LOAD_FRACTION,
          force_n: float | None = None) -> ExperimentResult:
    """Axial compression at the anterior bar (thesis eq. 6.15, Fig. 6.15a).

    Prediction: s = L0 - F/(2K), theta = 0, T_1 = T_2 = (F_s0 - F)/2; beyond F = F_s0 both
    cables go slack.

    Args:
        config: parameters (made one-segment and gravity-free by :func:`segment_config`).
        load_fraction: the load as a fraction of the limit F_s0.
        force_n: the load (N); overrides ``load_fraction`` when given.
    """
    config = segment_config(config)
    rest, k, law = _stance(config)
    limit = float(geometry.axial_limit_n(law.strut_force_n))
    force = load_fraction * limit if force_n is None else float(force_n)
    sample, _ = _settled(config, axial_load(force))
    shortening = force / (2 * k)
    t_pred = float(geometry.axial_tension_n(law.strut_force_n, force))
    measured = {
        "strut_length_m": sample.last("strut_length_m"),
        "strut_shortening_m": rest - sample.last("strut_length_m"),
        "bending_angle_rad": sample.last("bending_rad"),
        "top_tension_n": sample.last("top_tension_n"),
        "bottom_tension_n": sample.last("bottom_tension_n"),
        "slack": went_slack(sample, law),
        "overload_slack": _overload_slack(config, axial_load(OVERLOAD_FACTOR * limit)),
    }
    predicted = {"strut_length_m": float(geometry.axial_strut_length_m(rest, force, k)),
                 "strut_shortening_m": shortening, "bending_angle_rad": 0.0,
                 "top_tension_n": max(t_pred, 0.0), "bottom_tension_n": max(t_pred, 0.0),
                 "slack": force > limit, "overload_slack": True}
    # Softness (issue 3): deflections within 10 % of the analytic ones.
    tolerance = {"strut_length_m": 0.1 * shortening, "strut_shortening_m": 0.1 * shortening,
                 "bending_angle_rad": 0.1 * shortening / config.geometry.bar_length_m,
                 "top_tension_n": 0.1 * force / 2, "bottom_tension_n": 0.1 * force / 2,
                 "slack": 0.0, "overload_slack": 0.0}
    return ExperimentResult(
        "axial", measured, predicted, tolerance,
        load={"force_n": force, "limit_n": limit, "overload_force_n": OVERLOAD_FACTOR * limit,
              "rest_length_m": rest, "stiffness_n_m": k},
        source="thesis 6.3.2, eq. 6.15, Fig. 6.15a, App. A.2.1 (physics_spec.md section 5)",
        reference={"axial_stiffness_n_m": 2 * k})


def _bending_comparison(config: Config, load, overload, theta: float):
    """Settle under ``load`` and compare with the bent-segment prediction at angle ``theta``.

    Prediction (eq. 6.18): s = L0, cable lengths L0 +- b sin(theta/2), tensions
    F_s0/2 -+ K b sin(theta/2); a cable goes slack under ``load`` only where a predicted
    tension is <= 0, and always under ``overload``. Tolerance: 10 % of the length change
    (lengths), of theta (angle) and of K times the length change (tensions).

    Returns:
        (sample, measured, predicted, tolerance), the dicts with the same keys.
    """
    rest, k, law = _stance(config)
    b = config.geometry.bar_length_m
    sample, _ = _settled(config, load)
    l1, l2 = (float(x) for x in geometry.cable_lengths(rest, theta, b))
    t1, t2 = (float(x) for x in geometry.bending_tensions_n(law.strut_force_n, k, b, theta))
    measured = {
        "strut_length_m": sample.last("strut_length_m"),
        "bending_angle_rad": sample.last("bending_rad"),
        "top_length_m": sample.last("top_length_m"),
        "bottom_length_m": sample.last("bottom_length_m"),
        "top_tension_n": sample.last("top_tension_n"),
        "bottom_tension_n": sample.last("bottom_tension_n"),
        "slack": went_slack(sample, law),
        "overload_slack": _overload_slack(config, overload),
    }
    predicted = {"strut_length_m": rest, "bending_angle_rad": theta, "top_length_m": l1,
                 "bottom_length_m": l2, "top_tension_n": t1, "bottom_tension_n": t2,
                 "slack": min(t1, t2) <= 0.0, "overload_slack": True}
    dl = abs(l1 - rest)
    tolerance = {"strut_length_m": 0.1 * dl, "bending_angle_rad": 0.1 * abs(theta),
                 "top_length_m": 0.1 * dl, "bottom_length_m": 0.1 * dl,
                 "top_tension_n": 0.1 * k * dl, "bottom_tension_n": 0.1 * k * dl,
                 "slack": 0.0, "overload_slack": 0.0}
    return sample, measured, predicted, tolerance


def bending_torque(config: Config, load_fraction: float = LOAD_FRACTION,
                   torque_n_m: float | None = None) -> ExperimentResult:
    """Bending torque at the anterior bar (thesis eq. 6.16, Fig. 6.15b).

    Prediction: s = L0, theta = asin(2M/(K b^2)), L_1,2 = s +- b sin(theta/2) (6.18),
    T_1,2 = F_s0/2 +- K b sin(theta/2); beyond |M| = (F_s0 b/2) cos(theta/2) the bottom
    cable (M > 0) goes slack.

    Args:
        config: parameters (made one-segment and gravity-free by :func:`segment_config`).
        load_fraction: the torque as a fraction of the limit F_s0 b / 2.
        torque_n_m: the torque (N m); overrides ``load_fraction`` when given.
    """
    config = segment_config(config)
    rest, k, law = _stance(config)
    b = config.geometry.bar_length_m
    torque = (load_fraction * float(geometry.bending_torque_limit_n_m(law.strut_force_n, b))
              if torque_n_m is None else float(torque_n_m))
    theta = float(geometry.bending_torque_angle_rad(torque, k, b))
    limit = float(geometry.bending_torque_limit_n_m(law.strut_force_n, b, theta))
    # The overload limit is evaluated at the angle reached there; 1.25 x the small-angle
    # limit is beyond it for any angle.
    overload = OVERLOAD_FACTOR * float(geometry.bending_torque_limit_n_m(law.strut_force_n, b))
    sample, measured, predicted, tolerance = _bending_comparison(
        config, torque_load(torque), torque_load(overload), theta)
    return ExperimentResult(
        "bending-torque", measured, predicted, tolerance,
        load={"torque_n_m": torque, "limit_n_m": limit, "overload_torque_n_m": overload,
              "rest_length_m": rest, "stiffness_n_m": k},
        source="thesis 6.3.2, eqs. 6.16, 6.18, Fig. 6.15b, App. A.2.2 (physics_spec.md section 5)",
        reference={"bending_stiffness_n_m_rad": k * b * b / 2})


def bending_force(config: Config, load_fraction: float = BENDING_FORCE_FRACTION,
                  force_n: float | None = None) -> ExperimentResult:
    """Bending force normal to the strut at the anterior bar (thesis eq. 6.17, Fig. 6.15c).

    Prediction: s ~ L0, theta ~ F L0/(K b^2), cable lengths and tensions as for a bending
    torque of F s/2; beyond |F| = F_s0 b cos(theta/2)/L0 a cable goes slack. With a finite
    K_M the segment also shears, beta ~ F s/(2 K_M) (physics_spec.md section 5).

    Args:
        config: parameters (made one-segment and gravity-free by :func:`segment_config`).
        load_fraction: the force as a fraction of the small-angle limit F_s0 b / L0 (see
            :data:`BENDING_FORCE_FRACTION` for why the default is lower than for the others).
        force_n: the force (N); overrides ``load_fraction`` when given.
    """
    config = segment_config(config)
    rest, k, law = _stance(config)
    b = config.geometry.bar_length_m
    force = (load_fraction * float(geometry.bending_force_limit_n(law.strut_force_n, rest, b))
             if force_n is None else float(force_n))
    theta = float(geometry.bending_force_angle_rad(force, rest, k, b))
    limit = float(geometry.bending_force_limit_n(law.strut_force_n, rest, b, theta))
    overload = OVERLOAD_FACTOR * float(geometry.bending_force_limit_n(law.strut_force_n, rest, b))
    sample, measured, predicted, tolerance = _bending_comparison(
        config, normal_load(force), normal_load(overload), theta)
    reference = {"bending_stiffness_n_m_rad": k * b * b / 2,
                 "measured_shear_angle_rad": sample.last("shear_rad")}
    if config.shear.stiffness_n_m_rad > 0:
        reference["predicted_shear_angle_rad"] = float(geometry.shear_angle_under_lateral_force_rad(
            force, rest, config.shear.stiffness_n_m_rad))
    return ExperimentResult(
        "bending-force", measured, predicted, tolerance,
        load={"force_n": force, "limit_n": limit, "overload_force_n": overload,
              "rest_length_m": rest, "stiffness_n_m": k},
        source="thesis 6.3.2, eqs. 6.17, 6.18, Fig. 6.15c, App. A.2.3 (physics_spec.md section 5)",
        reference=reference)


# Thesis Table 8.2, model cable: 50 % of the peak force at 0.26 s, 80 % at 0.56 s.
THESIS_T50_S = 0.26
THESIS_T80_S = 0.56


def tetanic_times_s(time_s: np.ndarray, tension_n: np.ndarray,
                    fractions=(0.5, 0.8)) -> list[float]:
    """Times (s, from the first sample) at which the tension rise first reaches each fraction of its peak.

    The rise is T(t) - T(t_0), normalised by its maximum over the record; crossing times are
    interpolated linearly between samples.
    """
    t = np.asarray(time_s, dtype=float)
    rise = np.asarray(tension_n, dtype=float) - float(tension_n[0])
    f = rise / rise.max()
    out = []
    for q in fractions:
        i = int(np.argmax(f >= q))
        if i == 0:
            out.append(float(t[0]))
            continue
        w = (q - f[i - 1]) / (f[i] - f[i - 1])
        out.append(float(t[i - 1] + w * (t[i] - t[i - 1]) - t[0]))
    return out


def tetanic(config: Config, duration_s: float = TETANUS_S) -> ExperimentResult:
    """Force development under a tetanic stimulus at resting length (thesis 8.3, Fig. 8.4, Table 8.2).

    Both bars are held (isometric), the strut and both cables at the relaxed rest length
    L0r, the command filter at cf = 0. At t = 0 both cables are commanded 0 -> 1 for
    ``duration_s``; the top cable's tension rise, normalised by its peak over the record, is
    compared with the thesis model cable (50 % at 0.26 s, 80 % at 0.56 s, tolerances
    0.04 s and 0.08 s). ``reference`` holds the values of the law, f = (r cf + cf^2)/(1 + r)
    (physics_spec.md section 2, :func:`geometry.tetanic_time_to_fraction_s`).

    Args:
        config: parameters (made one-segment and gravity-free).
        duration_s: stimulus duration (s).
    """
    cab = config.cable
    config = segment_config(config, cpg__stance_command=0.0,
                            geometry__strut_length_m=cab.rest_length_relaxed_m)
    with SegmentRig(config, hold_anterior=True) as rig:
        before = rig.run(rig.sim.config.sim.control_period_s)
        t_on = rig.sim.time_s
        rig.sim.set_cable_commands([1.0, 1.0])
        sample = rig.run(duration_s)
        law = rig.law
    time = np.concatenate([[t_on], sample.time_s])
    tension = np.concatenate([[before.last("top_tension_n")], sample.top_tension_n])
    t50, t80 = tetanic_times_s(time, tension)
    lengths = np.concatenate([sample.top_length_m, sample.bottom_length_m])
    formula = {q: geometry.tetanic_time_to_fraction_s(
        q * float(geometry.tetanic_fraction(duration_s, cab.filter_tau_s, cab.stiffness_relaxed_n_m,
                                             cab.stiffness_shrunk_n_m)),
        cab.filter_tau_s, cab.stiffness_relaxed_n_m, cab.stiffness_shrunk_n_m) for q in (0.5, 0.8)}
    cf_end = float(impedance.filtered_command(1.0, 0.0, duration_s, law.filter_tau_s))
    peak_pred = float(impedance.stiffness_n_m(cf_end, law)
                      * (cab.rest_length_relaxed_m - impedance.rest_length_m(cf_end, law)))
    measured = {"t50_s": t50, "t80_s": t80,
                "peak_tension_rise_n": float(tension.max() - tension[0]),
                "length_change_m": float(np.abs(lengths - cab.rest_length_relaxed_m).max())}
    predicted = {"t50_s": THESIS_T50_S, "t80_s": THESIS_T80_S, "peak_tension_rise_n": peak_pred,
                 "length_change_m": 0.0}
    # Isometric within 0.2 % of L0r: the tension error K dL is then < 0.5 % of the peak.
    tolerance = {"t50_s": 0.04, "t80_s": 0.08, "peak_tension_rise_n": 0.02 * peak_pred,
                 "length_change_m": 2e-3 * cab.rest_length_relaxed_m}
    return ExperimentResult(
        "tetanic", measured, predicted, tolerance,
        load={"command_from": 0.0, "command_to": 1.0, "duration_s": duration_s,
              "length_m": cab.rest_length_relaxed_m},
        source="thesis 8.3, Fig. 8.4a, Table 8.2 (model cable); peak from the law "
               "(physics_spec.md section 2)",
        reference={"formula_t50_s": formula[0.5], "formula_t80_s": formula[0.8]})


RUNNERS: Mapping[str, Callable[[Config], ExperimentResult]] = {
    "equilibrium": equilibrium, "axial": axial, "bending-torque": bending_torque,
    "bending-force": bending_force, "tetanic": tetanic}


def run_experiment(name: str, config: Config) -> ExperimentResult:
    """Run the experiment called ``name`` (one of :data:`EXPERIMENTS`) with its default load."""
    try:
        runner = RUNNERS[name]
    except KeyError:
        raise ValueError(f"experiment: {name!r} is not one of {', '.join(EXPERIMENTS)}") from None
    return runner(config)


# --- command line ------------------------------------------------------------------------------

def format_table(result: ExperimentResult) -> str:
    """Measured vs predicted as a fixed-width text table, one row per quantity."""
    head = f"{'quantity':<24} {'measured':>13} {'predicted':>13} {'|error|':>11} {'tolerance':>11}  "
    lines = [f"segment experiment: {result.experiment}", f"source: {result.source}", head,
             "-" * len(head)]
    for key in result.measured:
        m, p = result.measured[key], result.predicted[key]
        ok = "PASS" if result.within(key) else "FAIL"
        if isinstance(p, bool):
            lines.append(f"{key:<24} {str(bool(m)):>13} {str(bool(p)):>13} {'':>11} {'':>11}  {ok}")
        else:
            lines.append(f"{key:<24} {m:>13.6g} {p:>13.6g} {result.error(key):>11.3g} "
                         f"{result.tolerance[key]:>11.3g}  {ok}")
    for key, value in result.reference.items():
        lines.append(f"  {key} = {value:.6g}")
    lines.append("load: " + ", ".join(f"{k} = {v:.6g}" for k, v in result.load.items()))
    lines.append(f"overall: {'PASS' if result.passed else 'FAIL'}")
    return "\n".join(lines)


def write_json(result: ExperimentResult, path: str | os.PathLike) -> None:
    """Write ``result.to_dict()`` to ``path`` atomically (temporary file, then rename)."""
    fileio.write_json(path, result.to_dict())


def cli_segment(args, config: Config) -> int:
    """``caterpillar-mj segment EXPERIMENT [--json FILE]``.

    Prints measured vs predicted with PASS/FAIL per quantity and writes ``--json``
    atomically. Returns 0 whenever the experiment ran (a FAIL is a finding about the
    model, reported in the table and in the JSON ``passed`` fields, not a failure of the
    command); a diverging simulation raises :class:`SimulationError` (exit code 1 in the CLI).
    """
    if args.json is not None and not pathlib.Path(args.json).resolve().parent.is_dir():
        raise ValueError(f"--json: folder {pathlib.Path(args.json).resolve().parent} does not exist")
    result = run_experiment(args.experiment, config)
    print(format_table(result))
    if args.json is not None:
        write_json(result, args.json)
    return 0


__all__ = ["EXPERIMENTS", "ExperimentResult", "SegmentRig", "Sample", "axial", "bending_force",
           "bending_torque", "cli_segment", "equilibrium", "format_table", "is_slack",
           "run_experiment", "segment_config", "tetanic", "tetanic_times_s", "write_json"]
