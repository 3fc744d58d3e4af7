"""Figures of the studies (PNG, Matplotlib Agg): ``plot_study(result, path)``."""

from __future__ import annotations

import pathlib

import numpy as np

from ..plots import _figure, _save
from .common import Study


def _strut_threshold(study: Study, path: pathlib.Path) -> pathlib.Path:
    rows = study.rows
    f = np.array([r["factor"] for r in rows])
    fig, (a1, a2) = _figure(1, 2, figsize=(10, 3.6))
    a1.semilogx(f, [r["stride_mm"] for r in rows], "o-", label="stride length")
    a1.semilogx(f, [r["velocity_mm_s"] * 2.16 for r in rows], "s--", label="velocity x 2.16 s")
    base = next(r["stride_mm"] for r in rows if r["factor"] == 1.0)
    a1.axhspan(0.95 * base, 1.05 * base, color="tab:green", alpha=0.15, label="x1 stride +- 5 %")
    a1.axvline(study.notes["threshold_factor"], color="k", lw=0.8, label="measured threshold")
    a1.axvline(study.notes["predicted_threshold_factor"], color="tab:red", ls=":",
               label="predicted (2 dT / F_s0)")
    a1.set_xlabel("F_s0 / 80 mN")
    a1.set_ylabel("mm")
    a1.legend(fontsize=7)
    a2.loglog(f, [r["cable_force_change"] for r in rows], "o-")
    a2.axhline(1.0, color="tab:red", ls=":", label="slack (change = 100 %)")
    a2.set_xlabel("F_s0 / 80 mN")
    a2.set_ylabel("H3 cable force change / (F_s0/2)")
    a2.legend(fontsize=7)
    fig.suptitle("Crawl against strut force (thesis 8.5.2)")
    return _save(fig, path)


def _scaling(study: Study, path: pathlib.Path) -> pathlib.Path:
    fig, (a1, a2) = _figure(1, 2, figsize=(10, 3.6))
    for mode, marker in (("similarity", "o-"), ("same F_s0", "s--")):
        rows = [r for r in study.rows if r["mode"] == mode]
        k = np.array([r["scale"] for r in rows])
        a1.plot(k, [r["stride_over_k_mm"] for r in rows], marker, label=mode)
    base = next(r["stride_over_k_mm"] for r in study.rows if r["scale"] == 1.0)
    a1.axhspan(0.9 * base, 1.1 * base, color="tab:green", alpha=0.15, label="k=1 +- 10 %")
    a1.set_xlabel("scale k")
    a1.set_ylabel("stride / k (mm)")
    a1.legend(fontsize=7)
    th = [r for r in study.rows if r["mode"] == "threshold"]
    if th:
        k = np.array([r["scale"] for r in th])
        a2.loglog(k, [r["threshold_n"] for r in th], "o", label="lowest sound F_s0 (threshold)")
        a2.loglog(k, [r["largest_degraded_n"] for r in th], "x", color="tab:gray",
                  label="highest degraded F_s0")
        ref = next(r["threshold_n"] for r in th if r["scale"] == 1.0)
        kk = np.linspace(k.min(), k.max(), 50)
        a2.loglog(kk, ref * kk ** 3, "k:", label="k^3")
        a2.axhline(study.notes.get("strut_force_n", np.nan), color="tab:red", ls="--",
                   label="default F_s0")
        a2.set_xlabel("scale k")
        a2.set_ylabel("strut-force threshold (N)")
        a2.legend(fontsize=7)
    fig.suptitle("Size scaling (abstract, 9.2)")
    return _save(fig, path)


def _grounded_chain(study: Study, path: pathlib.Path) -> pathlib.Path:
    """Fig. 6.17: bend change of every segment after bending H7, measured and predicted."""
    rows = study.rows
    seg = np.arange(1, len(rows) + 1)
    fig, (a1, a2) = _figure(1, 2, figsize=(10, 3.6), sharey=True)
    keys = sorted({k[len("d_theta_rigid_x"):-len("_deg")] for r in rows for k in r
                   if k.startswith("d_theta_rigid_x")}, key=float)
    for f, colour in zip(keys, ("tab:blue", "tab:orange", "tab:red")):
        a1.plot(seg, [r[f"d_theta_rigid_x{f}_deg"] for r in rows], "o-", color=colour,
                label=f"K_M x{f} measured")
        a1.plot(seg[:-1], [r[f"predicted_x{f}_deg"] for r in rows[:-1]], "x:", color=colour,
                label=f"K_M x{f} linear model")
    a1.plot(seg[:-1], [r["predicted_one_dof_deg"] for r in rows[:-1]], "k--", lw=0.8,
            label="K_M -> infinity (one DOF)")
    a1.set_title("rigid legs (the thesis's supports)", fontsize=9)
    servo = sorted({k[len("d_theta_servo_x"):-len("_deg")] for r in rows for k in r
                    if k.startswith("d_theta_servo_x")}, key=float)
    for f, colour in zip(servo, ("tab:blue", "tab:orange")):
        a2.plot(seg, [r[f"d_theta_servo_x{f}_deg"] for r in rows], "o-", color=colour,
                label=f"K_M x{f}")
    a2.set_title("the model's leg servo", fontsize=9)
    for ax in (a1, a2):
        ax.axhline(0.0, color="0.6", lw=0.6)
        ax.set_xticks(seg, [f"H{i}" for i in seg])
        ax.set_yscale("symlog", linthresh=0.5)
        ax.legend(fontsize=6)
    a1.set_ylabel("bend change (deg)")
    fig.suptitle("Grounded chain, L8 lifted, H7 bent (thesis 6.3.3, Figs. 6.16-6.18)")
    return _save(fig, path)


_PLOTS = {"strut-threshold": _strut_threshold, "scaling": _scaling,
          "grounded-chain": _grounded_chain}


def plot_study(study: Study, path) -> pathlib.Path | None:
    """Write the study's figure to ``path``; None (and nothing written) if it has none."""
    maker = _PLOTS.get(study.name)
    if maker is None:
        print(f"study {study.name}: no figure")
        return None
    return maker(study, pathlib.Path(path))
