"""The static experiments of thesis chapter 6: ``equilibrium`` (no load), ``axial``
(compression), ``bending-torque`` and ``bending-force``, each settled shape compared with
:mod:`caterpillar_mj.geometry`, plus the overload check of thesis 6.3.2. Each takes the model's
``config`` and makes it one segment without gravity (:func:`segment_config`)."""

from __future__ import annotations

from .. import geometry
from ..config import Config
from .. import laws
from ..simulation import SimulationError
from .results import ExperimentResult
from .rig import (HOLD_S, RAMP_S, Sample, SegmentRig, axial_load, normal_load, segment_config,
                  torque_load, went_slack)


OVERLOAD_FACTOR = 1.25
"""The overload run loads the segment to this multiple of the analytic load limit."""
LOAD_FRACTION = 0.4
"""Nominal axial load and bending torque as a fraction of the analytic load limit."""
BENDING_FORCE_FRACTION = 0.2
"""Nominal bending force as a fraction of its limit F_s0 b / L0. It also shears the segment by
beta ~ F s / (2 K_M): 0.2 rad here with the default K_M. Eq. 6.17 assumes negligible shear
(thesis 6.3, item 2); measured with the default K_M, theta exceeds it by 3 % at 0.2 of the
limit and by 15 % at 0.4."""


def _settled(config: Config, load, duration_s: float = RAMP_S + HOLD_S,
             hold_anterior: bool = False) -> tuple[Sample, laws.ElementLaw]:
    with SegmentRig(config, hold_anterior=hold_anterior) as rig:
        return rig.run(duration_s, load), rig.law


def _overload_slack(config: Config, load) -> bool:
    """Load a fresh segment beyond its limit; True if a cable went slack (or the segment collapsed)."""
    try:
        sample, law = _settled(config, load, duration_s=RAMP_S + 0.1)
    except SimulationError:
        return True
    return went_slack(sample, law)


def _stance(config: Config) -> tuple[float, float, laws.ElementLaw]:
    """(L0, K, law) of the stance command, the common rest length of both cables."""
    law = laws.ElementLaw.from_config(config)
    c = config.cpg.stance_command
    return float(laws.rest_length_m(c, law)), float(laws.stiffness_n_m(c, law)), law


def equilibrium(config: Config, commands: tuple[float, float] = (0.5, 0.3),
                duration_s: float = 3.0) -> ExperimentResult:
    """Shape change without external force (thesis 6.3.1, eqs. 6.12-6.14).

    The segment starts at the stance command; at t = 0 the cables are commanded to
    ``commands`` (top, bottom). After ``duration_s`` (~10 filter time constants) it is
    compared with L_k = L0(cf_k) (6.12), s and theta from (6.13), T_1 = T_2 = F_s0/2 and
    M = 0 (6.14), taking cf from the command filter at the measurement time.

    Args:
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
    l01, l02 = (float(x) for x in laws.rest_length_m(cf, law))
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
        source="thesis 6.3.1, eqs. 6.12-6.14 (docs/equations.md section 4)")


def axial(config: Config, load_fraction: float = LOAD_FRACTION,
          force_n: float | None = None) -> ExperimentResult:
    """Axial compression at the anterior bar (thesis eq. 6.15, Fig. 6.15a).

    Prediction: s = L0 - F/(2K), theta = 0, T_1 = T_2 = (F_s0 - F)/2; beyond F = F_s0 both
    cables go slack.

    Args:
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
    # Softness: deflections within 10 % of the analytic ones.
    tolerance = {"strut_length_m": 0.1 * shortening, "strut_shortening_m": 0.1 * shortening,
                 "bending_angle_rad": 0.1 * shortening / config.geometry.bar_length_m,
                 "top_tension_n": 0.1 * force / 2, "bottom_tension_n": 0.1 * force / 2,
                 "slack": 0.0, "overload_slack": 0.0}
    return ExperimentResult(
        "axial", measured, predicted, tolerance,
        load={"force_n": force, "limit_n": limit, "overload_force_n": OVERLOAD_FACTOR * limit,
              "rest_length_m": rest, "stiffness_n_m": k},
        source="thesis 6.3.2, eq. 6.15, Fig. 6.15a, App. A.2.1 (docs/equations.md section 5)",
        reference={"axial_stiffness_n_m": 2 * k})


def _bending_comparison(config: Config, load, overload, theta: float):
    """Settle under ``load`` and compare with the bent-segment prediction at angle ``theta``:
    (sample, measured, predicted, tolerance), the dicts with the same keys. Prediction (eq. 6.18):
    s = L0, cable lengths L0 +- b sin(theta/2), tensions F_s0/2 -+ K b sin(theta/2); a cable goes
    slack under ``load`` only where a predicted tension is <= 0, and always under ``overload``.
    Tolerance: 10 % of the length change (lengths), of theta (angle) and of K times the length
    change (tensions)."""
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
        source="thesis 6.3.2, eqs. 6.16, 6.18, Fig. 6.15b, App. A.2.2 (docs/equations.md section 5)",
        reference={"bending_stiffness_n_m_rad": k * b * b / 2})


def bending_force(config: Config, load_fraction: float = BENDING_FORCE_FRACTION,
                  force_n: float | None = None) -> ExperimentResult:
    """Bending force normal to the strut at the anterior bar (thesis eq. 6.17, Fig. 6.15c).

    Prediction: s ~ L0, theta ~ F L0/(K b^2), cable lengths and tensions as for a bending
    torque of F s/2; beyond |F| = F_s0 b cos(theta/2)/L0 a cable goes slack. With a finite
    K_M the segment also shears, beta ~ F s/(2 K_M) (docs/equations.md section 5).

    Args:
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
        source="thesis 6.3.2, eqs. 6.17, 6.18, Fig. 6.15c, App. A.2.3 (docs/equations.md section 5)",
        reference=reference)
