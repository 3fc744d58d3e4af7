"""Table 8.2, both rows: force development under a tetanic stimulus at resting length.

The isometric experiment is :func:`caterpillar_mj.experiments.tetanic` (both bars held, the
cables at the relaxed rest length, command 0 -> 1 for 2 s). Its times to 50 % and 80 % of
the peak force are compared with both rows of Table 8.2:

* the thesis's model cable (0.26 s, 0.56 s). ``cable.filter_tau_s`` (0.305 s) and the
  stiffness ratio K_max / K_min (50 / 35) were solved from this row, so agreement here is a
  check of the implementation, not a prediction;
* the caterpillar muscle (Woods et al., 0.27 s, 0.41 s), which nothing was fitted to: the
  50 % time agrees, the 80 % time is later in the model by 0.15 s in the thesis's own table
  (0.56 - 0.41), and the test checks that this model reproduces that discrepancy.
"""

from __future__ import annotations

from ..config import Config
from ..experiments import tetanic
from .common import Check, Study

MUSCLE_T50_S, MUSCLE_T80_S = 0.27, 0.41       # Table 8.2, caterpillar muscle
MODEL_T50_S, MODEL_T80_S = 0.26, 0.56         # Table 8.2, thesis model cable (calibrated)
TOL_T50_S, TOL_T80_S = 0.03, 0.04


def run(config: Config) -> Study:
    r = tetanic(config)
    t50, t80 = r.measured["t50_s"], r.measured["t80_s"]
    rows = [
        {"row": "caterpillar muscle (Table 8.2)", "t50_s": MUSCLE_T50_S, "t80_s": MUSCLE_T80_S,
         "fitted": False},
        {"row": "thesis model cable (Table 8.2)", "t50_s": MODEL_T50_S, "t80_s": MODEL_T80_S,
         "fitted": True},
        {"row": "this model's cable (measured)", "t50_s": t50, "t80_s": t80, "fitted": "-"},
    ]
    checks = [
        Check("model cable t50 (calibrated: tau solved from this row)",
              f"{MODEL_T50_S} +- {TOL_T50_S} s", f"{t50:.3f} s", abs(t50 - MODEL_T50_S) <= TOL_T50_S),
        Check("model cable t80 (calibrated)", f"{MODEL_T80_S} +- {TOL_T80_S} s", f"{t80:.3f} s",
              abs(t80 - MODEL_T80_S) <= TOL_T80_S),
        Check("muscle t50 (not fitted)", f"{MUSCLE_T50_S} +- {TOL_T50_S} s", f"{t50:.3f} s",
              abs(t50 - MUSCLE_T50_S) <= TOL_T50_S),
        Check("muscle t80 (not fitted): the model rises later, by the table's 0.15 s",
              f"t80 - {MUSCLE_T80_S} = {MODEL_T80_S - MUSCLE_T80_S:.2f} +- {TOL_T80_S} s",
              f"{t80 - MUSCLE_T80_S:.3f} s",
              abs((t80 - MUSCLE_T80_S) - (MODEL_T80_S - MUSCLE_T80_S)) <= TOL_T80_S),
    ]
    return Study("tetanic-table", "thesis 8.3, Fig. 8.4, Table 8.2", rows, checks,
                 notes={"filter_tau_s": config.cable.filter_tau_s})
