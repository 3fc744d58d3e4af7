"""Running a sweep (skipping finished runs, removing stale temporary files), the
``caterpillar-mj sweep`` command (stopping the workers on SIGTERM) and the throughput benchmark."""

from __future__ import annotations

import dataclasses
import os
import pathlib
import sys
import tempfile
import time
from typing import Iterable

from .backends import BACKENDS, _execute_batch, _execute_dask, _execute_local, _execute_threads
from .records import RUNS_DIR, STATUS_OK, _read_run, _write_run
from .spec import Run, SweepSpec, SweepSpecError, load_spec
from .table import (PLOT_FILE, SPREAD_FILE, TABLE_FILE, _cell, build_table, terrain_spread,
                    write_summary_plot, write_table)


@dataclasses.dataclass(frozen=True)
class SweepResult:
    """What :func:`run_sweep` did.

    Attributes:
        executed: runs simulated by this call.
        skipped: runs already finished in the output folder.
        failed: runs (of the whole table) whose status is not ``ok``.
        table_path: the CSV.
        plot_path: the summary figure.
        rows: the table rows (as written to the CSV, strings).
        wall_s: wall time of this call (s).
    """
    executed: int
    skipped: int
    failed: int
    table_path: pathlib.Path
    plot_path: pathlib.Path
    rows: tuple[dict, ...]
    wall_s: float


def run_sweep(spec: "SweepSpec | str | os.PathLike", out_dir: str | os.PathLike, workers: int = 1,
              backend: str = "local", scheduler: str | None = None, progress: bool = True,
              retry_failed: bool = False) -> SweepResult:
    """Run every unfinished run of ``spec`` and rebuild the table and the plot (what was done:
    a :class:`SweepResult`).

    Args:
        spec: a :class:`SweepSpec` or the path of a spec file.
        out_dir: output folder (created if needed).
        workers: worker processes (local backend, or a new Dask ``LocalCluster``), or
            threads (``threads`` backend).
        backend: ``local``, ``dask``, ``threads`` (in-process, for native-backend runs) or
            ``batch`` (native-backend runs of one model as the worlds of one batch, stepped
            on ``workers`` threads).
        scheduler: address of a running Dask scheduler (``dask`` backend only).
        progress: show a progress bar (tqdm, on stderr).
        retry_failed: also rerun runs recorded as failed or errored.

    Raises:
        SweepSpecError: a bad spec or backend option.
    """
    t0 = time.perf_counter()
    if not isinstance(spec, SweepSpec):
        spec = load_spec(spec)
    if backend not in BACKENDS:
        raise SweepSpecError("backend", f"{backend!r} is not one of {', '.join(BACKENDS)}")
    if scheduler and backend != "dask":
        raise SweepSpecError("scheduler", "joining a scheduler needs the dask backend")
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise SweepSpecError("workers", f"expected a positive integer, got {workers!r}")
    if backend == "batch" and any(r.config["controller"]["backend"] != "native" for r in spec.runs):
        raise SweepSpecError("backend", "batch steps the laws as MuJoCo actuators: set "
                             "controller.backend: native in the spec's overrides")
    out_dir = pathlib.Path(out_dir)
    (out_dir / RUNS_DIR).mkdir(parents=True, exist_ok=True)
    for stale in (out_dir / RUNS_DIR).glob(".*.tmp"):   # a writer killed mid-write
        stale.unlink(missing_ok=True)

    todo = [run for run in spec.runs if (doc := _read_run(out_dir, run.hash)) is None
            or (retry_failed and doc.get("status") != STATUS_OK)]
    skipped = len(spec.runs) - len(todo)

    bar = _progress_bar(len(spec.runs), skipped, progress)
    try:
        if todo:
            execute = {"local": _execute_local, "dask": _execute_dask,
                       "threads": _execute_threads, "batch": _execute_batch}[backend]

            def finished(run: Run, record: dict) -> None:
                _write_run(out_dir, run, record)
                bar.update(1)
                if record["status"] != STATUS_OK:
                    bar.write(f"sweep: {run.terrain} seed {run.seed} {record['status']}: "
                              f"{record['error']}")

            execute(todo, workers, scheduler, finished)
    finally:
        bar.close()

    rows = build_table(spec, out_dir)
    table_path = write_table(rows, out_dir / TABLE_FILE)
    plot_path = write_summary_plot(rows, out_dir / PLOT_FILE)
    spread = [{k: _cell(v) for k, v in row.items()} for row in terrain_spread(rows)]
    write_table(spread, out_dir / SPREAD_FILE)
    failed = sum(1 for r in rows if r["status"] != STATUS_OK)
    return SweepResult(len(todo), skipped, failed, table_path, plot_path, tuple(rows),
                       time.perf_counter() - t0)


class _NoBar:
    def update(self, n: int) -> None:
        pass

    def write(self, text: str) -> None:
        print(text, file=sys.stderr)

    def close(self) -> None:
        pass


def _progress_bar(total: int, done: int, enabled: bool):
    if not enabled:
        return _NoBar()
    from tqdm import tqdm

    return tqdm(total=total, initial=done, desc="sweep", unit="run", file=sys.stderr)


def cli_sweep(args) -> int:
    """``caterpillar-mj sweep SPEC.yaml --out DIR [--workers N] [--backend B] [--scheduler A]``.

    Returns:
        0 when every run of the spec has a result (failed runs are results: they are listed
        on stderr and in the table's ``status`` column). Bad input raises ``ValueError``
        (exit 2 in the CLI).
    """
    import signal

    spec = load_spec(args.spec)

    def terminated(signum, frame):   # unwind (stopping the workers) instead of dying at once
        raise SystemExit(128 + signum)

    previous = signal.signal(signal.SIGTERM, terminated)
    try:
        result = run_sweep(spec, args.out, workers=args.workers, backend=args.backend,
                           scheduler=args.scheduler, progress=True)
    finally:
        signal.signal(signal.SIGTERM, previous)
    print(f"sweep: {len(spec.runs)} runs: {result.executed} executed, {result.skipped} already "
          f"done, {result.failed} failed ({result.wall_s:.1f} s)")
    for row in terrain_spread(result.rows):
        print(f"  {row['terrain']}: {row['ok']}/{row['runs']} ok, velocity "
              f"{row['velocity_mean_mm_s']:.3f} +- {row['velocity_std_mm_s']:.3f} mm/s (mean +- std)")
    print(f"wrote {result.table_path}")
    print(f"wrote {result.plot_path}")
    return 0


def benchmark_throughput(spec: "SweepSpec | str | os.PathLike",
                         workers_list: Iterable[int] = (1, 2), backend: str = "local",
                         out_dir: str | os.PathLike | None = None) -> dict:
    """Wall time of the same sweep with each worker count, in one process, from scratch.

    Every measurement runs the whole spec in a fresh output folder (nothing is skipped) and
    includes starting the worker pool.

    Args:
        spec: the sweep (e.g. ``sweeps/quick.yaml``); it should have at least twice as many
            runs as the largest worker count.
        workers_list: worker counts to time.
        backend: ``local`` or ``dask``.
        out_dir: where to put the throw-away outputs (default: a temporary folder).

    Returns:
        ``{"runs", "cpus", "wall_s": {workers: s}, "ratio": {workers: wall / wall of the
        first}, "target_ratio_2_workers": 0.6, "tables_equal": bool}``.
    """
    if not isinstance(spec, SweepSpec):
        spec = load_spec(spec)
    workers_list = list(workers_list)
    wall, tables = {}, []
    with tempfile.TemporaryDirectory(dir=out_dir) as tmp:
        for workers in workers_list:
            result = run_sweep(spec, pathlib.Path(tmp) / f"workers_{workers}", workers=workers,
                               backend=backend, progress=False)
            wall[workers] = result.wall_s
            tables.append(result.rows)
    first = wall[workers_list[0]]
    return {"runs": len(spec.runs), "cpus": os.cpu_count(), "backend": backend,
            "wall_s": wall, "ratio": {w: t / first for w, t in wall.items()},
            "target_ratio_2_workers": 0.6, "tables_equal": all(t == tables[0] for t in tables)}
