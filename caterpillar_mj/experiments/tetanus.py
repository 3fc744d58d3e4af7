"""The ``tetanic`` experiment (thesis Fig. 8.4, Table 8.2): the isometric force rise of a
cable after a 0 -> 1 command step."""

from __future__ import annotations

import numpy as np

from .. import geometry
from ..config import Config
from .. import laws
from .results import ExperimentResult
from .rig import SegmentRig, segment_config


TETANUS_S = 2.0   # thesis Fig. 8.4: "a tetanic stimulus of 2 seconds"
# Thesis Table 8.2, model cable: 50 % of the peak force at 0.26 s, 80 % at 0.56 s.
THESIS_T50_S = 0.26
THESIS_T80_S = 0.56


def tetanic_times_s(time_s: np.ndarray, tension_n: np.ndarray,
                    fractions=(0.5, 0.8)) -> list[float]:
    """Times (s, from the first sample) at which the tension rise first reaches each fraction of its
    peak. The rise is T(t) - T(t_0), normalised by its maximum over the record; crossing times are
    interpolated linearly between samples."""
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
    (docs/equations.md section 2, :func:`geometry.tetanic_time_to_fraction_s`).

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
    cf_end = float(laws.filtered_command(1.0, 0.0, duration_s, law.filter_tau_s))
    peak_pred = float(laws.stiffness_n_m(cf_end, law)
                      * (cab.rest_length_relaxed_m - laws.rest_length_m(cf_end, law)))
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
               "(docs/equations.md section 2)",
        reference={"formula_t50_s": formula[0.5], "formula_t80_s": formula[0.8]})
