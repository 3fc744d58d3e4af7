"""A grounded chain of segments with low vs high internal-torque stiffness K_M (thesis 6.3.3).

Thesis 6.3.3 / Fig. 6.17: with a high K_M (shear negligible, isosceles segments) a grounded
chain has one degree of freedom, so "changing the angle of the right segment changes the
shape of all other segments, shrinking and expanding them alternately" and "trying to change
the shape of the caterpillar model by controlling the right segment alone will simply not
work: the rest of the segments will resist the change". A small K_M (a small shear angle)
damps the effect in the neighbouring segments (Fig. 6.18).

Rig: the full caterpillar standing on flat ground under gravity, every foot locked, no high
level. The anterior leg L8 is lifted; after ``SETTLE_S`` segment H7 (the anterior-most
grounded one) is commanded to bend (top cable command + ``BEND_COMMAND``, bottom - ``BEND_COMMAND``). After ``BEND_S``
the change of every segment's bending angle and strut length is measured against the state
just before the command. Two measures per K_M:

* achieved: delta theta of the bent segment / the free-segment prediction (eqs. 6.12-6.13
  at the filtered commands);
* spread: max over H1..H(N-3) of |delta theta| / |delta theta of the bent segment| (how far
  the bend reaches into the grounded chain).

The bent segment is H(N-1), the anterior-most grounded one (both its feet locked): bending
H(N) itself, whose anterior leg is lifted, only turns the free bar L(N) and reaches no other
segment (measured: delta theta below 1e-3 deg in H1..H7 for any K_M).

Measured on the default model: the spread grows with K_M (0.047 at x1, 0.065 at x20; at
a 0.25 ms step x100 gives what x20 gives), but the bent segment reaches 0.38 of its free bend
at every K_M: the resistance comes from the locked feet and the leg servo (kp 20 N/m,
as compliant as a cable), which keep the grounded chain from being the one-DOF mechanism of
Fig. 6.16 that the thesis's kinematic argument assumes (rigid legs).
"""

from __future__ import annotations

import numpy as np

from .. import geometry
from ..config import Config
from .. import laws
from ..simulation import Simulation, SimulationError
from .common import Check, Study

SETTLE_S = 1.0
BEND_S = 1.5
BEND_COMMAND = 0.25
HIGH_FACTOR = 20.0       # high K_M = this x the default (x50 diverges at the 1.25 ms step;
                         # at 0.25 ms x100 gives the same result as x20)


def bend_response(config: Config, bent: int | None = None) -> dict:
    """Changes (rad, m) of every segment after bending segment ``bent`` (default H(N-1), the
    anterior-most grounded one) with L(N) lifted."""
    n = config.geometry.n_segments
    j = (n - 1) if bent is None else int(bent)
    with Simulation(config, "flat", high_level=None) as sim:
        lift = np.zeros(n + 1, dtype=bool)
        lift[n] = True
        sim.set_leg_commands(lift)
        for part in (sim.run(SETTLE_S),):
            if part.failed:
                raise SimulationError(part.error, sim.time_s)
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
        law = sim.low.law
    cf = after.cable_filtered_command[2 * j - 2: 2 * j]
    l01, l02 = (float(x) for x in laws.rest_length_m(cf, law))
    _, theta_free = geometry.strut_and_bending(l01, l02, config.geometry.bar_length_m)
    _, theta_before = geometry.strut_and_bending(*(float(x) for x in laws.rest_length_m(
        np.full(2, config.cpg.stance_command), law)), config.geometry.bar_length_m)
    d_theta = after.bending_rad - before.bending_rad
    d_strut = after.strut_length_m - before.strut_length_m
    predicted = float(theta_free - theta_before)
    return {"d_theta_rad": d_theta, "d_strut_m": d_strut, "predicted_rad": predicted,
            "achieved": float(d_theta[j - 1] / predicted),
            "spread": float(np.max(np.abs(d_theta[:j - 2])) / abs(d_theta[j - 1])),
            "sign_changes": int(np.sum(np.diff(np.sign(d_theta[:j - 1])) != 0))}


def run(config: Config) -> Study:
    low_km = config.shear.stiffness_n_m_rad
    high_km = HIGH_FACTOR * low_km
    low = bend_response(config)
    high = bend_response(config.replace(**{"shear.stiffness_n_m_rad": high_km,
                                           "shear.damping_n_m_s_rad":
                                               config.shear.damping_n_m_s_rad * HIGH_FACTOR ** 0.5}))
    n = config.geometry.n_segments
    rows = []
    for i in range(n):
        rows.append({"segment": f"H{i + 1}",
                     "d_theta_low_km_deg": float(np.degrees(low["d_theta_rad"][i])),
                     "d_theta_high_km_deg": float(np.degrees(high["d_theta_rad"][i])),
                     "d_strut_low_km_um": float(low["d_strut_m"][i] * 1e6),
                     "d_strut_high_km_um": float(high["d_strut_m"][i] * 1e6)})
    checks = [
        Check("6.3.3 / Fig. 6.18: low K_M damps the bend in the grounded segments "
              "(spread into H1..H(N-3))", "<= 0.1", f"{low['spread']:.3f}", low["spread"] <= 0.1),
        Check("6.3.3 / Fig. 6.17: high K_M carries the bend farther into the chain "
              "(spread, high / low)", ">= 1.3", f"{high['spread'] / low['spread']:.2f}",
              high["spread"] >= 1.3 * low["spread"]),
    ]
    return Study("grounded-chain", "thesis 6.3.3, Figs. 6.16-6.18", rows, checks,
                 notes={"k_m_low_n_m_rad": low_km, "k_m_high_n_m_rad": high_km,
                        "predicted_free_bend_deg": float(np.degrees(low["predicted_rad"])),
                        "achieved_low": low["achieved"], "achieved_high": high["achieved"],
                        "spread_low": low["spread"], "spread_high": high["spread"],
                        "sign_changes_low": low["sign_changes"],
                        "sign_changes_high": high["sign_changes"]})
