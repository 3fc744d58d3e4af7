"""Velocity and stride length vs the hierarchy action's frequency scale (docs/suite.md).

Constant actions (frequency a = log2 f, amplitude 0), 35 s episodes, measured over the
30 s after the 5 s settling time; writes docs/speed_control.png and prints the table.

    PYTHONPATH=. python scripts/speed_control.py [--out docs/speed_control.png]
"""

from __future__ import annotations

import argparse


from caterpillar_mj.studies.speed_control import measure

SCALES = (0.5, 0.625, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0)
TASKS = ("crawl", "climb_vertical")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="docs/speed_control.png")
    args = ap.parse_args()
    import matplotlib.pyplot as plt
    results = {task: [measure(task, f) for f in SCALES] for task in TASKS}
    print("| task | f | velocity (mm/s) | v / v(f=1) | stride period (s) | stride (mm) | stride / stride(f=1) |")
    print("|---|---|---|---|---|---|---|")
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.6))
    for task, rows in results.items():
        ref = rows[SCALES.index(1.0)]
        for f, r in zip(SCALES, rows):
            print(f"| {task} | {f:g} | {r['velocity_m_s'] * 1e3:.3f} | "
                  f"{r['velocity_m_s'] / ref['velocity_m_s']:.3f} | {r['period_s']:.3f} | "
                  f"{r['stride_m'] * 1e3:.3f} | {r['stride_m'] / ref['stride_m']:.3f} |"
                  + (f" {r['reason']}" if r["reason"] else ""))
        ax1.plot(SCALES, [r["velocity_m_s"] * 1e3 for r in rows], "o-", label=task)
        ax2.plot(SCALES, [r["stride_m"] * 1e3 for r in rows], "o-", label=task)
    ax1.plot(SCALES, [f * results["crawl"][SCALES.index(1.0)]["velocity_m_s"] * 1e3
                      for f in SCALES], "k:", label="f x v(f=1), crawl")
    ax1.axhline(3.03, color="grey", lw=0.8, ls="--", label="animal 3.03 mm/s")
    ax1.set(xlabel="frequency scale f = 2^a", ylabel="velocity (mm/s)",
            title="velocity, 30 s after 5 s")
    ax2.set(xlabel="frequency scale f = 2^a", ylabel="stride length (mm)", ylim=(0, 6),
            title="stride length")
    ax1.legend(fontsize=7); ax2.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
