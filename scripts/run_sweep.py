#!/usr/bin/env python
"""Run a sweep spec: a thin wrapper of ``caterpillar-mj sweep``.

Usage:
    python scripts/run_sweep.py SPEC.yaml --out DIR [--workers N] [--backend local|dask]
        [--scheduler ADDRESS]
    python scripts/run_sweep.py --benchmark [SPEC.yaml]   # 1 vs 2 workers, JSON on stdout
"""

import json
import pathlib
import sys

REPO = pathlib.Path(__file__).resolve().parent.parent


def main(argv: list[str]) -> int:
    if argv[:1] == ["--benchmark"]:
        from caterpillar_mj.sweep import benchmark_throughput

        spec = argv[1] if len(argv) > 1 else REPO / "sweeps" / "quick.yaml"
        print(json.dumps(benchmark_throughput(spec, workers_list=(1, 2)), indent=2))
        return 0
    from caterpillar_mj.cli import main as cli_main

    return cli_main(["sweep", *argv])


if __name__ == "__main__":   # the guard matters: sweep workers are spawned processes
    sys.exit(main(sys.argv[1:]))
