"""A grounded chain of segments with low vs high internal-torque stiffness K_M (thesis 6.3.3).

Thesis 6.3.3 / Figs. 6.16-6.17: with a high K_M (shear negligible, isosceles segments) a
grounded segment "has only one DOF - the bending angle", and "several connected segments
still have only one DOF. Changing an angle of one segment necessarily changes the angle of
all other segments ... shrinking and expanding them alternately" (Fig. 6.17b); dynamically
"the rest of the segments will resist the change". A small K_M (a small shear angle) damps
the effect in the neighbouring segments (Fig. 6.18).

Rig: the full caterpillar standing on flat ground under gravity, no high level, the anterior
leg L8 lifted ("stands on flat terrain with its right leg lifted"), every other foot locked
(a pin: position fixed, rotation free). After ``SETTLE_S`` the anterior-most grounded
segment H7 (both feet locked) is commanded to bend: top cable command + ``BEND_COMMAND``,
bottom - ``BEND_COMMAND``; after ``BEND_S`` the change of every segment's bending angle and
strut length is measured against the state just before the command.

The thesis's argument is kinematic and takes the legs as rigid supports (7.2.3: two fixed
positions; 5.1.2: "used as supports"). The model's legs are servos (``legs.kp_n_m`` 20 N/m):
a grounded bar can slide along its leg, and that is a cheaper way to bend H7 than either
shearing it or bending the chain. So the rig runs twice:

* rigid legs (the thesis's assumption): after settling, every locked leg's lift slide is
  fixed where it stands by a joint equality (``RIGID_TIMESTEP_S``: K_M x100 needs a finer
  step). Measured against :func:`linear_chain_rad`, the quasi-static small-angle model of
  the same chain (pinned bars, rigid legs, cables and K_M; gravity left out);
* the model's leg servo (the crawl's legs): K_M barely matters.
"""

from __future__ import annotations

import mujoco
import numpy as np

from .. import laws, names
from ..config import Config
from ..simulation import Simulation, SimulationError
from .common import Check, Study

SETTLE_S = 1.0
BEND_S = 1.5
BEND_COMMAND = 0.25
HIGH_FACTORS = (20.0, 100.0)   # K_M x these (rigid legs); with the leg servo x50 diverges
RIGID_TIMESTEP_S = 6.25e-4     # K_M x100 diverges at the default 1.25 ms step; x1 / x20 give
                               # the same angles at 1.25 ms within 0.1 deg
RIGID_SOLREF_S = 2e-3          # time constant (s) of the joint equalities fixing the legs (with
                               # 2 x the step and the contacts as stiff, x100 folds at 0.625 ms;
                               # at a 0.25 ms step it stays and gives x100 / x1 = 0.61)


def _rigid_legs_hook(n: int):
    """MjSpec edit: an inactive joint equality per leg lift slide (activated after settling)."""
    def hook(spec):
        for j in range(n + 1):
            eq = spec.add_equality()
            eq.type = mujoco.mjtEq.mjEQ_JOINT
            eq.objtype = mujoco.mjtObj.mjOBJ_JOINT
            eq.name, eq.name1 = f"chain_rigid_leg_{j}", names.leg_lift(j)
            eq.active = False
            eq.solref = [RIGID_SOLREF_S, 1.0]
    return hook


def bend_response(config: Config, rigid_legs: bool = False) -> dict:
    """Changes (rad, m) of every segment after bending H(N-1) with L(N) lifted.

    Args:
        rigid_legs: fix every locked leg's lift slide after settling (joint equalities).

    Returns:
        ``d_theta_rad``, ``d_strut_m`` (N,), ``filtered_before`` / ``filtered_after`` (2N,)
        filtered cable commands.
    """
    n = config.geometry.n_segments
    j = n - 1
    hook = _rigid_legs_hook(n) if rigid_legs else None
    with Simulation(config, "flat", high_level=None, spec_hook=hook) as sim:
        lift = np.zeros(n + 1, dtype=bool)
        lift[n] = True
        sim.set_leg_commands(lift)
        part = sim.run(SETTLE_S)
        if part.failed:
            raise SimulationError(part.error, sim.time_s)
        m, d = sim.model, sim.data
        if rigid_legs:
            for leg in range(n):
                eq = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_EQUALITY, f"chain_rigid_leg_{leg}")
                joint = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, names.leg_lift(leg))
                m.eq_data[eq, :] = 0.0
                m.eq_data[eq, 0] = d.qpos[m.jnt_qposadr[joint]]
                d.eq_active[eq] = 1
        before = sim.state()
        c0 = config.cpg.stance_command
        cmd = np.full(2 * n, c0)
        cmd[2 * j - 2] = min(c0 + BEND_COMMAND, 1.0)
        cmd[2 * j - 1] = max(c0 - BEND_COMMAND, 0.0)
        sim.set_cable_commands(cmd)
        part = sim.run(BEND_S)
        if part.failed:
            raise SimulationError(part.error, sim.time_s)
        after = sim.state()
    return {"d_theta_rad": after.bending_rad - before.bending_rad,
            "d_strut_m": after.strut_length_m - before.strut_length_m,
            "filtered_before": np.array(before.cable_filtered_command),
            "filtered_after": np.array(after.cable_filtered_command)}


def linear_chain_rad(config: Config, k_m_n_m_rad: float, filtered_before, filtered_after
                     ) -> np.ndarray:
    """Quasi-static small-angle prediction of the bending changes (rad) of H1..H(N-1) when
    the cables' filtered commands go from ``filtered_before`` to ``filtered_after`` (2N,).

    Bars 0..N-1 stand on locked feet (pins, a distance h = ``geometry.pin_offset_m`` below
    the bar bottom, rigid legs); bar j turns by phi_j about its pin. Segment i then bends by
    theta_i = phi_i - phi_(i-1) and shears by beta_i = -(phi_(i-1) + phi_i) / 2 (isosceles
    when the bars mirror each other). A cable at height y above the pins changes length by
    y theta_i (top y = h + b, bottom y = h); the prestress F_s0/2 of the cables and the strut
    force F_s0 cancel to first order (the strut length changes by (h + b/2) theta_i). So the
    energy is sum_i [K_top/2 ((h+b) theta_i - dL0_top)^2 + K_bot/2 (h theta_i - dL0_bot)^2
    + K_M beta_i^2 / 2], with dL0 the rest-length changes and K(cf) the stiffnesses after
    the change; its minimum over phi is returned. K_M -> infinity gives the one-DOF chain of
    Fig. 6.17: equal bends of alternating sign. Gravity (the bars as inverted pendulums on
    their pins, ~5e-6 N m/rad each) is left out.
    """
    law = laws.ElementLaw.from_config(config)
    n = config.geometry.n_segments
    g = n - 1                                   # grounded segments H1..H(N-1)
    b, h = config.geometry.bar_length_m, config.geometry.pin_offset_m
    cf0 = np.asarray(filtered_before, dtype=float).reshape(n, 2)[:g]
    cf1 = np.asarray(filtered_after, dtype=float).reshape(n, 2)[:g]
    k = laws.stiffness_n_m(cf1, law)            # (g, 2): top, bottom
    dl0 = laws.rest_length_m(cf1, law) - laws.rest_length_m(cf0, law)
    heights = np.array([h + b, h])
    stiff = (k * heights ** 2).sum(1)           # d2E / dtheta_i^2
    load = (k * heights * dl0).sum(1)           # -dE / dtheta_i at theta = 0
    bend = np.zeros((g, g + 1))
    shear = np.zeros((g, g + 1))
    for i in range(g):
        bend[i, i], bend[i, i + 1] = -1.0, 1.0
        shear[i, i] = shear[i, i + 1] = -0.5
    a = bend.T @ np.diag(stiff) @ bend + k_m_n_m_rad * shear.T @ shear
    phi = np.linalg.lstsq(a, bend.T @ load, rcond=None)[0]   # K_M = 0: phi up to a common turn
    return bend @ phi


def _with_k_m(config: Config, factor: float, timestep_s: float | None = None) -> Config:
    changes = {"shear.stiffness_n_m_rad": config.shear.stiffness_n_m_rad * factor,
               "shear.damping_n_m_s_rad": config.shear.damping_n_m_s_rad * factor ** 0.5}
    if timestep_s is not None:
        changes["sim.timestep_s"] = timestep_s
    return config.replace(**changes)


def _alternates(values: np.ndarray) -> bool:
    """Consecutive values change sign."""
    return bool(np.all(np.sign(values[1:]) == -np.sign(values[:-1])) and np.all(values != 0))


def _free_bend_deg(config: Config, response: dict, segment: int) -> float:
    """Bend change (deg) of segment ``segment`` if it were free: (dL0_top - dL0_bottom) / b."""
    law = laws.ElementLaw.from_config(config)
    pair = slice(2 * segment - 2, 2 * segment)
    dl0 = (laws.rest_length_m(response["filtered_after"][pair], law)
           - laws.rest_length_m(response["filtered_before"][pair], law))
    return float(np.degrees((dl0[0] - dl0[1]) / config.geometry.bar_length_m))


def run(config: Config) -> Study:
    n = config.geometry.n_segments
    j = n - 1                                    # the bent segment (1-based)
    low_km = config.shear.stiffness_n_m_rad
    factors = (1.0,) + HIGH_FACTORS
    rigid = {f: bend_response(_with_k_m(config, f, RIGID_TIMESTEP_S), rigid_legs=True)
             for f in factors}
    servo = {f: bend_response(_with_k_m(config, f)) for f in (1.0, HIGH_FACTORS[0])}
    ref = rigid[1.0]
    predicted = {f: linear_chain_rad(config, low_km * f, ref["filtered_before"],
                                     ref["filtered_after"]) for f in factors + (1e6,)}
    hi = HIGH_FACTORS[-1]
    rows = []
    for i in range(n):
        row = {"segment": f"H{i + 1}"}
        for f in factors:
            row[f"d_theta_rigid_x{f:g}_deg"] = float(np.degrees(rigid[f]["d_theta_rad"][i]))
            if i < n - 1:
                row[f"predicted_x{f:g}_deg"] = float(np.degrees(predicted[f][i]))
        if i < n - 1:
            row["predicted_one_dof_deg"] = float(np.degrees(predicted[1e6][i]))
        row[f"d_strut_rigid_x{hi:g}_um"] = float(rigid[hi]["d_strut_m"][i] * 1e6)
        for f in servo:
            row[f"d_theta_servo_x{f:g}_deg"] = float(np.degrees(servo[f]["d_theta_rad"][i]))
        rows.append(row)

    def bent(r):
        return float(r["d_theta_rad"][j - 1])

    def neighbour(r):
        return float(r["d_theta_rad"][j - 2] / r["d_theta_rad"][j - 1])

    low_err = bent(rigid[1.0]) / float(predicted[1.0][j - 1]) - 1
    resist = bent(rigid[hi]) / bent(rigid[1.0])
    resist_pred = float(predicted[hi][j - 1] / predicted[1.0][j - 1])
    nb_hi, nb_hi_pred = neighbour(rigid[hi]), float(predicted[hi][j - 2] / predicted[hi][j - 1])
    nb_lo, nb_lo_pred = neighbour(rigid[1.0]), float(predicted[1.0][j - 2] / predicted[1.0][j - 1])
    tail = rigid[hi]["d_theta_rad"][j - 3: j][::-1]     # H(N-1), H(N-2), H(N-3)
    struts = rigid[hi]["d_strut_m"][j - 3: j][::-1]
    servo_ratio = bent(servo[HIGH_FACTORS[0]]) / bent(servo[1.0])
    checks = [
        Check("6.3.3 / Fig. 6.16: a grounded segment has one DOF; rigid legs, low K_M: H7's "
              "bend is the pinned-feet prediction (linear_chain_rad)", "within 10 %",
              f"{np.degrees(bent(rigid[1.0])):.2f} vs {np.degrees(predicted[1.0][j - 1]):.2f} deg"
              f" ({100 * low_err:+.1f} %)", abs(low_err) <= 0.10),
        Check(f"6.3.3: high K_M, the rest of the segments resist: H7's bend x{hi:g} / x1 "
              "(rigid legs)", f"{resist_pred:.2f} +- 0.10 (linear)", f"{resist:.2f}",
              abs(resist - resist_pred) <= 0.10),
        Check(f"Fig. 6.17b: high K_M (x{hi:g}) changes the others, shrinking and expanding them "
              "alternately: H7, H6, H5 bends and struts alternate; H6 / H7 bend",
              f"alternating, {nb_hi_pred:.2f} +- 0.15 (linear)",
              f"{np.round(np.degrees(tail), 2).tolist()} deg, "
              f"{np.round(struts * 1e6, 0).tolist()} um, {nb_hi:.2f}",
              _alternates(tail) and _alternates(struts) and abs(nb_hi - nb_hi_pred) <= 0.15),
        Check("Fig. 6.18: low K_M damps the bend in the neighbour: H6 / H7 bend (rigid legs)",
              f"{nb_lo_pred:.2f} +- 0.10 (linear)", f"{nb_lo:.2f}", abs(nb_lo - nb_lo_pred) <= 0.10),
        Check(f"model artefact: with the leg servo (kp {config.legs.kp_n_m:g} N/m) K_M does not "
              f"matter: H7's bend x{HIGH_FACTORS[0]:g} / x1", "1.00 +- 0.05",
              f"{servo_ratio:.3f}", abs(servo_ratio - 1) <= 0.05),
    ]
    notes = {"k_m_low_n_m_rad": low_km, "rigid_timestep_s": RIGID_TIMESTEP_S,
             "free_bend_deg": _free_bend_deg(config, ref, j),
             "resist_ratio": resist, "resist_ratio_predicted": resist_pred,
             "neighbour_ratio_high": nb_hi, "neighbour_ratio_low": nb_lo,
             "servo_ratio": servo_ratio}
    return Study("grounded-chain", "thesis 6.3.3, Figs. 6.16-6.18", rows, checks, notes=notes)
