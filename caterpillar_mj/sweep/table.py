"""The results table ``results.csv`` and the figure ``summary.png``, rebuilt from the run files."""

from __future__ import annotations

import csv
import io
import math
import os
import pathlib
from typing import Any, Mapping, Sequence

from ..fileio import atomic_write
from ..metrics import METRIC_KEYS
from .records import STATUS_OK, _read_run
from .spec import SweepSpec


TABLE_FILE = "results.csv"
PLOT_FILE = "summary.png"
SPREAD_FILE = "spread.csv"


def table_columns(spec: SweepSpec) -> list[str]:
    """CSV columns: run identity, terrain parameters, overrides, status, the metrics."""
    params = list(dict.fromkeys(k for run in spec.runs for k in run.terrain_params))
    overrides = list(dict.fromkeys(k for run in spec.runs for k in run.overrides))
    return (["hash", "terrain", "terrain_name", "terrain_label"]
            + [f"terrain.{k}" for k in params] + ["seed", "duration_s"] + overrides
            + ["status", "error"] + list(METRIC_KEYS))


def build_table(spec: SweepSpec, out_dir: str | os.PathLike) -> list[dict]:
    """One row per run of ``spec`` that has a result file, in spec order (values as text). Timings
    are left out so that the table depends only on the runs' results."""
    out_dir = pathlib.Path(out_dir)
    columns = table_columns(spec)
    rows = []
    for run in spec.runs:
        doc = _read_run(out_dir, run.hash)
        if doc is None:
            continue
        row = {c: "" for c in columns}
        row.update(hash=run.hash, terrain=run.terrain, terrain_name=run.terrain_name,
                   terrain_label=run.terrain_label, seed=str(run.seed),
                   duration_s=_cell(run.duration_s), status=doc.get("status", ""),
                   error=str(doc.get("error", "")).splitlines()[0] if doc.get("error") else "")
        for k, v in run.terrain_params.items():
            row[f"terrain.{k}"] = _cell(v)
        for k, v in run.overrides.items():
            row[k] = _cell(v)
        metrics = doc.get("metrics") or {}
        for k in METRIC_KEYS:
            row[k] = _cell(metrics.get(k))
        rows.append(row)
    return rows


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else ""
    return str(value)


def write_table(rows: Sequence[Mapping[str, str]], path: str | os.PathLike,
                columns: Sequence[str] | None = None) -> pathlib.Path:
    """Write the rows as CSV atomically; returns the path."""
    path = pathlib.Path(path)
    columns = list(columns or (rows[0].keys() if rows else ["hash"]))
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=columns, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    atomic_write(path, buf.getvalue())
    return path


def read_table(path: str | os.PathLike) -> list[dict]:
    """The rows of a results CSV (values as text)."""
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def slope_angle_deg(row: Mapping[str, str]) -> float | None:
    """Slope of a flat/incline/vertical run (deg) for the velocity-vs-angle plot, else None."""
    name = row.get("terrain_name")
    if name == "flat":
        return 0.0
    if name == "vertical":
        return 90.0
    if name == "incline" and row.get("terrain.angle_deg"):
        return float(row["terrain.angle_deg"])
    return None


def terrain_spread(rows: Sequence[Mapping[str, str]]) -> list[dict]:
    """Spread per terrain (as the spec writes it) over seeds and overrides: run count, runs
    ok, and velocity mean and sample standard deviation (mm/s) of the runs ok."""
    out = []
    for terrain in dict.fromkeys(r["terrain"] for r in rows):
        mine = [r for r in rows if r["terrain"] == terrain]
        v = [float(r["velocity_m_s"]) * 1e3 for r in mine
             if r["status"] == STATUS_OK and r.get("velocity_m_s")]
        mean = sum(v) / len(v) if v else math.nan
        std = math.sqrt(sum((x - mean) ** 2 for x in v) / (len(v) - 1)) if len(v) > 1 else math.nan
        out.append({"terrain": terrain, "runs": len(mine), "ok": len(v),
                    "velocity_mean_mm_s": mean, "velocity_std_mm_s": std})
    return out


def write_summary_plot(rows: Sequence[Mapping[str, str]], path: str | os.PathLike) -> pathlib.Path:
    """Velocity (mm/s) per terrain (mean over seeds and overrides, runs as dots, failed runs
    as red crosses) and, when the sweep has several slopes, velocity vs slope angle."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    path = pathlib.Path(path)
    terrains = list(dict.fromkeys(r["terrain"] for r in rows))
    angles = {slope_angle_deg(r) for r in rows if r["status"] == STATUS_OK} - {None}
    n_panels = 2 if len(angles) >= 2 else 1
    fig, axes = plt.subplots(1, n_panels, figsize=(5.5 * n_panels, 4.0), squeeze=False)
    ax = axes[0, 0]
    spread = {row["terrain"]: row for row in terrain_spread(rows)}
    for x, terrain in enumerate(terrains):
        mine = [r for r in rows if r["terrain"] == terrain]
        ok = [float(r["velocity_m_s"]) * 1e3 for r in mine
              if r["status"] == STATUS_OK and r["velocity_m_s"]]
        if ok:
            std = spread[terrain]["velocity_std_mm_s"] if len(ok) > 1 else 0.0
            ax.bar(x, spread[terrain]["velocity_mean_mm_s"], yerr=std, capsize=3,
                   color="tab:green", alpha=0.6)
            ax.plot([x] * len(ok), ok, "k.", ms=4)
        bad = [r for r in mine if r["status"] != STATUS_OK]
        if bad:
            ax.plot([x] * len(bad), [0.0] * len(bad), "rx", ms=8)
    ax.set_xticks(range(len(terrains)), terrains, rotation=30, ha="right", fontsize=8)
    ax.set_ylabel("velocity (mm/s)")
    ax.set_title("crawl velocity per terrain (mean +- std; x: failed)")
    ax.axhline(0.0, color="0.5", lw=0.5)
    if n_panels == 2:
        ax = axes[0, 1]
        series: dict[str, list[tuple[float, float]]] = {}
        override_keys = [c for c in (rows[0].keys() if rows else [])
                         if "." in c and not c.startswith("terrain.")]
        for r in rows:
            angle = slope_angle_deg(r)
            if angle is None or r["status"] != STATUS_OK or not r["velocity_m_s"]:
                continue
            label = ", ".join(f"{k}={r[k]}" for k in override_keys) or "default config"
            series.setdefault(label, []).append((angle, float(r["velocity_m_s"]) * 1e3))
        for label, points in list(series.items())[:8]:
            points.sort()
            ax.plot([p[0] for p in points], [p[1] for p in points], "o-", label=label)
        ax.set_ylim(bottom=min(0.0, ax.get_ylim()[0]))
        ax.set_xlabel("slope angle (deg; flat 0, vertical 90)")
        ax.set_ylabel("velocity (mm/s)")
        ax.set_title("velocity vs slope")
        ax.legend(fontsize=7)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    plt.close(fig)
    atomic_write(path, buf.getvalue())
    return path
