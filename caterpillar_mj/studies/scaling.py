"""Size scaling (thesis abstract and 9.2: "our model is able to use the same strut force
regardless of model size"; Lin et al.: the caterpillar's pressure stays constant while its
mass grows 10,000-fold).

``geometry.scale`` = k multiplies every length by k and every mass by k^3, with the
controller's lengths and the leg servo following (:data:`caterpillar_mj.config.SCALED_KEYS`);
stiffnesses and the strut force stay as configured. Two statements, for ``SCALES``:

(a) similarity: cable stiffness and damping x k^2, internal-torque stiffness and damping
    x k^4, strut force and the tension clamp x k^3. Gravity strains (m g / (K L) ~ k^3 /
    (k^2 k)) and tension ratios (m g L / (F_s0 b) ~ k^4 / k^4) are then size-independent, so
    the stride should be k x the k = 1 stride (+-10 %), the cable force change the same
    (+-3 points), with no detachment.
(b) the thesis's claim: the same but with the default strut force (80 mN) at every size.
    The strut-force threshold (:mod:`.strut_threshold`) is measured at each k on the grid
    ``THRESHOLD_FACTORS`` x k^3 x F_s0; the loads that set it are gravity moments ~ m g L ~
    k^4 against the cable couple F_s0 b / 2 ~ F_s0 k, so it should grow as k^3 (body
    weight). Wherever 80 mN is above that size's threshold the stride should be k x the
    k = 1 stride (+-10 %).
"""

from __future__ import annotations

import numpy as np

from ..config import Config
from .common import Check, Study
from .runs import crawl

SCALES = (0.5, 1.0, 1.5, 2.0)
THRESHOLD_FACTORS = (0.1, 0.125, 0.15, 0.2)   # x k^3 x F_s0 (x1 is the similarity run)
DURATION_S = 20.0
STRIDE_TOL = 0.05   # degraded: stride off the similarity run's by more than this


def similarity_overrides(config: Config, k: float, strut_factor: float | None = None) -> dict:
    """Dotted overrides of the similarity scaling at size ``k`` (strut force x
    ``strut_factor`` instead of k^3 when given)."""
    c, sh, st = config.cable, config.shear, config.strut
    f = k ** 3 if strut_factor is None else strut_factor
    return {"geometry.scale": k,
            "cable.stiffness_relaxed_n_m": c.stiffness_relaxed_n_m * k ** 2,
            "cable.stiffness_shrunk_n_m": c.stiffness_shrunk_n_m * k ** 2,
            "cable.damping_n_s_m": c.damping_n_s_m * k ** 2,
            "cable.max_tension_n": c.max_tension_n * max(k ** 3, 1.0),
            "strut.damping_n_s_m": st.damping_n_s_m * k ** 2,
            "shear.stiffness_n_m_rad": sh.stiffness_n_m_rad * k ** 4,
            "shear.damping_n_m_s_rad": sh.damping_n_m_s_rad * k ** 4,
            "strut.force_n": st.force_n * f}


def _row(mode: str, k: float, fs0: float, run) -> dict:
    m = run.metrics
    stride = m.get("stride_length_m", np.nan)
    return {"mode": mode, "scale": k, "strut_force_n": fs0, "stride_mm": stride * 1e3,
            "stride_over_k_mm": stride * 1e3 / k, "velocity_mm_s": m.get("velocity_m_s", np.nan) * 1e3,
            "cable_force_change": m.get("cable_force_change", np.nan),
            "detached": bool(m["detached"]), "failed": run.failed}


def run(config: Config, scales=SCALES) -> Study:
    fs0 = config.strut.force_n
    rows, sim, same, threshold = [], {}, {}, {}
    for k in scales:
        r = crawl(config.replace(**similarity_overrides(config, k)), "flat", DURATION_S)
        sim[k] = _row("similarity", k, fs0 * k ** 3, r)
        rows.append(sim[k])
        r = crawl(config.replace(**similarity_overrides(config, k, 1.0)), "flat", DURATION_S)
        same[k] = _row("same F_s0", k, fs0, r)
        rows.append(same[k])
        ref = sim[k]["stride_mm"]
        sound = []
        for f in THRESHOLD_FACTORS:
            r = crawl(config.replace(**similarity_overrides(config, k, f * k ** 3)), "flat",
                      DURATION_S)
            row = _row("sweep", k, fs0 * f * k ** 3, r)
            ok = (not row["failed"] and not row["detached"]
                  and abs(row["stride_mm"] / ref - 1) <= STRIDE_TOL)
            sound.append((f, ok))
        bad = [f for f, ok in sound if not ok]
        first = min([f for f, ok in sound if not bad or f > max(bad)] + [1.0])
        threshold[k] = fs0 * first * k ** 3
        rows.append({"mode": "threshold", "scale": k, "strut_force_n": fs0,
                     "threshold_n": threshold[k], "threshold_over_k3_n": threshold[k] / k ** 3,
                     "largest_degraded_n": fs0 * max(bad) * k ** 3 if bad else float("nan")})
    base = sim[1.0]
    ratio = {k: sim[k]["stride_over_k_mm"] / base["stride_over_k_mm"] for k in scales}
    dcable = {k: sim[k]["cable_force_change"] - base["cable_force_change"] for k in scales}
    above = [k for k in scales if fs0 > threshold[k]]
    below = [k for k in scales if fs0 <= threshold[k]]
    same_ratio = {k: same[k]["stride_over_k_mm"] / base["stride_over_k_mm"] for k in scales}
    growth = {k: threshold[k] / threshold[1.0] / k ** 3 for k in scales}
    checks = [
        Check("(a) similarity: stride / k within 10 % of k = 1",
              "|ratio - 1| <= 0.10", ", ".join(f"k={k:g}: {ratio[k]:.3f}" for k in scales),
              all(abs(ratio[k] - 1) <= 0.10 for k in scales)),
        Check("(a) similarity: cable force change within 3 points of k = 1", "<= 0.03",
              ", ".join(f"k={k:g}: {dcable[k]:+.3f}" for k in scales),
              all(abs(dcable[k]) <= 0.03 for k in scales)),
        Check("(a) similarity: no detachment", "none",
              ", ".join(f"k={k:g}: {sim[k]['detached'] or sim[k]['failed']}" for k in scales),
              not any(sim[k]["detached"] or sim[k]["failed"] for k in scales)),
        Check("(b) default F_s0: stride / k within 10 % of k = 1 wherever F_s0 > threshold(k)",
              "|ratio - 1| <= 0.10 for k above",
              ", ".join(f"k={k:g}: {same_ratio[k]:.3f}" for k in above),
              all(abs(same_ratio[k] - 1) <= 0.10 and not same[k]["detached"] for k in above)),
        Check("(b) threshold(k) / threshold(1) = k^3 within 30 % (grows with body weight)",
              "|ratio / k^3 - 1| <= 0.30", ", ".join(f"k={k:g}: {growth[k]:.2f}" for k in scales),
              all(abs(growth[k] - 1) <= 0.30 for k in scales)),
    ]
    notes = {"strut_force_n": fs0, **{f"threshold_k{k:g}_n": threshold[k] for k in scales}}
    if below:
        notes["sizes_below_threshold"] = ", ".join(f"{k:g}" for k in below)
    return Study("scaling", "thesis abstract, 9.2, 6.3.2", rows, checks, notes=notes)
