#!/usr/bin/env python
"""Benchmarks: a thin wrapper of ``caterpillar-mj bench``.

Usage:
    python scripts/benchmark.py [--quick] [--json FILE]

Prints the generated page docs/benchmarks.md: real-time factors of the full crawl
(callback and native backends), the bare step rate of the same model, dm-control's
swimmer6 as a reference, sweep throughput with 1 and 2 workers and the peak memory of one
crawl process; every ratio is measured in the same run, interleaved, median of repeats.
"""

import sys


def main(argv: list[str]) -> int:
    from caterpillar_mj.cli import main as cli_main

    return cli_main(["bench", *argv])


if __name__ == "__main__":   # the guard matters: sweep workers are spawned processes
    sys.exit(main(sys.argv[1:]))
