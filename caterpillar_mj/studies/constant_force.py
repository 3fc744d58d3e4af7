"""Constant-force cables are unstable; a critical cable stiffness exists (thesis 6.1.1, 6.1.4).

Rig: one segment without gravity, posterior bar held (the chapter-6 rig of
:mod:`caterpillar_mj.experiments`), both cables given the same stiffness K at every command.

1. Restoring (6.1.1): a torque pulse (``PULSE_FRACTION`` of the bending-torque limit
   F_s0 b / 2 for ``PULSE_S``) bends the segment; ``RELEASE_S`` after the pulse the residual
   angle is compared with the peak. Constant force (K -> 0, here ``CONSTANT_FORCE_K``) has no
   restoring stiffness (U = F_s0/2 (L1 + L2) - F_s0 s is constant on the isosceles shapes,
   L1 + L2 = 2 s): the residual stays near the peak. With impedance (the default K) the
   segment returns (6.1.4: "this time the graph has a minimum point").
2. Critical K (6.1.4: "there is a critical value of K below which the system is still
   unstable"): under a constant bending torque M the restoring torque of pure bending is
   (K b^2 / 2) sin(theta) (eq. 6.16), at most K b^2 / 2: below K_crit = 2 M / b^2 there is no
   equilibrium and the segment folds. M is ``TORQUE_FRACTION`` of the torque limit, so the
   cables stay taut (the fold is the stiffness limit, not the slack limit, because
   K_crit b / 2 < F_s0 / 2). K is swept around K_crit.
"""

from __future__ import annotations

import math

import numpy as np

from .. import geometry
from ..config import Config
from ..experiments import SegmentRig, segment_config, torque_load
from ..simulation import SimulationError
from .common import Check, Study

CONSTANT_FORCE_K = 1e-6        # N/m: K -> 0 (the law needs K > 0)
PULSE_FRACTION = 0.05          # of F_s0 b / 2
PULSE_S = 0.3
RELEASE_S = 1.0
TORQUE_FRACTION = 0.25         # M / (F_s0 b / 2) of the critical-K sweep
HOLD_S = 1.5                   # constant torque after the 0.3 s ramp
K_FACTORS = (0.0, 0.5, 0.8, 0.9, 1.1, 1.25, 2.0, 4.0)   # K / K_crit (0: constant force)
FOLDED_RAD = math.radians(100.0)   # past 90 deg pure bending has no restoring slope


def _with_k(config: Config, k_n_m: float) -> Config:
    return segment_config(config, cable__stiffness_relaxed_n_m=k_n_m,
                          cable__stiffness_shrunk_n_m=k_n_m)


def _pulse(config: Config, k_n_m: float) -> tuple[float, float]:
    """(peak, residual) bending angle (rad) of a torque pulse."""
    torque = PULSE_FRACTION * float(geometry.bending_torque_limit_n_m(
        config.strut.force_n, config.geometry.bar_length_m))
    with SegmentRig(_with_k(config, k_n_m)) as rig:
        on = rig.run(PULSE_S, lambda t, r: ((0.0, 0.0), torque))
        off = rig.run(RELEASE_S, lambda t, r: ((0.0, 0.0), 0.0))
    return float(np.max(np.abs(on.bending_rad))), float(abs(off.bending_rad[-1]))


def _under_torque(config: Config, k_n_m: float, torque_n_m: float) -> dict:
    """Settle under a constant torque: final angle, still moving, folded."""
    try:
        with SegmentRig(_with_k(config, k_n_m)) as rig:
            s = rig.run(0.3 + HOLD_S, torque_load(torque_n_m))
    except SimulationError as exc:
        return {"theta_rad": float("nan"), "folded": True, "error": str(exc)}
    theta = s.bending_rad
    tail = s.time_s >= s.time_s[-1] - 0.3
    rate = float(abs(theta[tail][-1] - theta[tail][0]) / 0.3)
    folded = bool(np.max(np.abs(theta)) > FOLDED_RAD or not np.all(np.isfinite(theta))
                  or rate > 0.05)
    return {"theta_rad": float(theta[-1]), "folded": folded, "rate_rad_s": rate}


def run(config: Config) -> Study:
    """Both parts; rows of the critical-K sweep, checks of both claims."""
    b = config.geometry.bar_length_m
    k_default = float(config.cable.stiffness_relaxed_n_m
                      + config.cpg.stance_command * (config.cable.stiffness_shrunk_n_m
                                                     - config.cable.stiffness_relaxed_n_m))
    peak0, res0 = _pulse(config, CONSTANT_FORCE_K)
    peak1, res1 = _pulse(config, k_default)
    torque = TORQUE_FRACTION * float(geometry.bending_torque_limit_n_m(config.strut.force_n, b))
    k_crit = 2 * torque / b ** 2
    rows = []
    for f in K_FACTORS:
        k = max(f * k_crit, CONSTANT_FORCE_K)
        r = _under_torque(config, k, torque)
        pred = (float(geometry.bending_torque_angle_rad(torque, k, b)) if f > 1 else float("nan"))
        rows.append({"k_over_k_crit": f, "stiffness_n_m": k, "theta_deg": math.degrees(r["theta_rad"]),
                     "theta_eq_6_16_deg": math.degrees(pred), "folded": r["folded"],
                     "folded_predicted": f < 1})
    stable = [r["stiffness_n_m"] for r in rows if not r["folded"]]
    unstable = [r["stiffness_n_m"] for r in rows if r["folded"]]
    # the largest folding and the smallest settling K of the sweep bracket the critical K
    fold_max = max(unstable) if unstable else float("nan")
    settle_min = min((s for s in stable if not unstable or s > max(unstable)), default=float("nan"))
    above = [r for r in rows if r["k_over_k_crit"] >= 1.25 and not r["folded"]]
    angle_err = max((abs(r["theta_deg"] - r["theta_eq_6_16_deg"]) / r["theta_eq_6_16_deg"]
                     for r in above), default=float("nan"))
    checks = [
        Check("6.1.1: constant-force cables have no restoring stiffness (pulse residual / peak)",
              ">= 0.8", f"{res0 / peak0:.3f} (peak {math.degrees(peak0):.2f} deg)", res0 / peak0 >= 0.8),
        Check("6.1.4: impedance cables (default K) restore the shape (residual / peak)",
              "<= 0.05", f"{res1 / peak1:.4f} (K = {k_default:.1f} N/m)", res1 / peak1 <= 0.05),
        Check("6.1.4: every K below K_crit = 2M/b^2 folds, every K above settles",
              "folded exactly where K < K_crit",
              ", ".join(f"{r['k_over_k_crit']:g}:{'fold' if r['folded'] else 'ok'}" for r in rows),
              all(r["folded"] == r["folded_predicted"] for r in rows)),
        Check("settled angle = asin(2M/(K b^2)) (eq. 6.16) for K >= 1.25 K_crit, within 10 %",
              "<= 0.10", f"{angle_err:.3f}", angle_err <= 0.10),
    ]
    return Study("constant-force", "thesis 6.1.1, 6.1.4 (Figs. 6.4, 6.5), eq. 6.16", rows, checks,
                 notes={"torque_n_m": torque, "k_crit_predicted_n_m": k_crit,
                        "largest_folding_k_n_m": fold_max, "smallest_settling_k_n_m": settle_min,
                        "pulse_peak_constant_force_deg":
                        math.degrees(peak0), "pulse_residual_constant_force_deg": math.degrees(res0),
                        "pulse_peak_impedance_deg": math.degrees(peak1),
                        "pulse_residual_impedance_deg": math.degrees(res1)})
