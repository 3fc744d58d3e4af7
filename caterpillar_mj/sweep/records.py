"""One run in a worker (:func:`run_task`) and its result file ``DIR/runs/<hash>.json``,
which is also what a resumed sweep reads to skip finished runs."""

from __future__ import annotations

import json
import os
import pathlib
import time
import traceback
from typing import Any, Mapping

from ..config import from_dict
from ..fileio import json_safe, write_json
from .spec import Run


RUNS_DIR = "runs"
STATUS_OK, STATUS_FAILED, STATUS_ERROR = "ok", "failed", "error"


def run_task(task: Mapping[str, Any]) -> dict:
    """Simulate one run and return its record (never raises for a failing simulation).

    Args:
        task: :meth:`Run.task` payload.

    Returns:
        ``{"hash", "status", "error", "metrics", "wall_s", "pid"}``; ``metrics`` holds the
        crawl metrics (NaN written as None) or is empty when the run raised.
    """
    from ..crawler import crawl

    t0 = time.perf_counter()
    record = {"hash": task["hash"], "status": STATUS_OK, "error": "", "metrics": {}}
    try:
        config = from_dict(task["config"])
        result = crawl(task["terrain"], task["duration_s"], config=config, seed=task["seed"])
        record["metrics"] = json_safe(result.metrics)
        if result.trajectory.failed:
            record["status"], record["error"] = STATUS_FAILED, result.trajectory.error
    except Exception as exc:   # recorded, never fatal to the sweep
        record.update(status=STATUS_ERROR, error=f"{type(exc).__name__}: {exc}",
                      traceback=traceback.format_exc(limit=8))
    record.update(wall_s=time.perf_counter() - t0, pid=os.getpid())
    return record


def run_batch(tasks: "list[Mapping[str, Any]]", threads: int) -> list[dict]:
    """Simulate runs of one model (the same config, terrain and duration; one seed each) as
    the worlds of one :class:`caterpillar_mj.BatchSimulation`; one record per task, as
    :func:`run_task` makes it (a world that fails is recorded alone)."""
    from ..batch import BatchSimulation
    from ..crawler import check_duration
    from ..metrics import compute_metrics

    t0 = time.perf_counter()
    records = [{"hash": t["hash"], "status": STATUS_OK, "error": "", "metrics": {}} for t in tasks]
    try:
        first = tasks[0]
        config = from_dict(first["config"])
        check_duration(config, first["duration_s"])
        sim = BatchSimulation(config, first["terrain"], [t["seed"] for t in tasks], threads=threads)
        trajs = sim.run(first["duration_s"])
        for record, traj in zip(records, trajs):
            metrics, _ = compute_metrics(traj, sim.terrain)
            record["metrics"] = json_safe(metrics)
            if traj.failed:
                record["status"], record["error"] = STATUS_FAILED, traj.error
    except Exception as exc:   # recorded, never fatal to the sweep
        for record in records:
            record.update(status=STATUS_ERROR, error=f"{type(exc).__name__}: {exc}",
                          traceback=traceback.format_exc(limit=8), metrics={})
    wall = (time.perf_counter() - t0) / len(tasks)
    for record in records:
        record["wall_s"], record["pid"] = wall, os.getpid()
    return records


def _error_record(run: Run, exc: BaseException) -> dict:
    return {"hash": run.hash, "status": STATUS_ERROR, "error": f"{type(exc).__name__}: {exc}",
            "metrics": {}, "wall_s": None}


def run_path(out_dir: str | os.PathLike, digest: str) -> pathlib.Path:
    """The result file of a run: ``DIR/runs/<hash>.json``."""
    return pathlib.Path(out_dir) / RUNS_DIR / f"{digest}.json"


def _write_run(out_dir: pathlib.Path, run: Run, record: Mapping[str, Any]) -> None:
    doc = {"hash": run.hash, "terrain": run.terrain, "terrain_label": run.terrain_label,
           "seed": run.seed, "duration_s": run.duration_s, "overrides": json_safe(run.overrides),
           "status": record["status"], "error": record["error"], "metrics": record["metrics"],
           "wall_s": record.get("wall_s"), "config": run.config}
    if "traceback" in record:
        doc["traceback"] = record["traceback"]
    write_json(run_path(out_dir, run.hash), doc)


def _read_run(out_dir: pathlib.Path, digest: str) -> dict | None:
    path = run_path(out_dir, digest)
    try:
        doc = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    return doc if isinstance(doc, dict) and doc.get("hash") == digest else None
