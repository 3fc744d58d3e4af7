"""Learning curves of the ARS baselines (docs/baselines.md) from their progress.csv files.

    PYTHONPATH=. python scripts/plot_baselines.py RUN_DIR... --out docs/baselines.png

Each RUN_DIR is a ``caterpillar-mj train --out`` folder; the curve is the unperturbed
policy's return per iteration (``policy_return``) and the mean of the perturbed
episodes, against episodes run, labelled with the folder's name. A dashed line marks
each run's first unperturbed return (hierarchy mode: the zero-action start).
"""

from __future__ import annotations

import argparse
import csv
import pathlib


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", type=pathlib.Path)
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("docs/baselines.png"))
    args = ap.parse_args()
    import matplotlib.pyplot as plt

    cols = min(3, len(args.runs))
    nrows = -(-len(args.runs) // cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(4.6 * cols, 3.4 * nrows), squeeze=False)
    for ax in axes.flat[len(args.runs):]:
        ax.set_visible(False)
    for ax, run in zip(axes.flat, args.runs):
        rows = list(csv.DictReader((run / "progress.csv").open()))
        ep = [int(r["episodes"]) for r in rows]
        ax.plot(ep, [float(r["policy_return"]) for r in rows], "-", label="policy (unperturbed)")
        ax.plot(ep, [float(r["mean_return"]) for r in rows], "-", alpha=0.6,
                label="mean of perturbed")
        ax.axhline(float(rows[0]["policy_return"]), color="grey", ls="--", lw=0.8,
                   label=f"first row (iteration {rows[0]['iteration']})")
        hours = float(rows[-1]["wall_s"]) / 3600
        ax.set(title=f"{run.name} ({len(rows)} it., {hours:.2f} h)", xlabel="episodes",
               ylabel="return per training episode")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
