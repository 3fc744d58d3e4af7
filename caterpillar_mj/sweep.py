"""Sweeps: a YAML spec -> one crawl per run, each in its own process -> a results table.

A sweep spec is a YAML mapping::

    duration_s: 40                  # simulated seconds of every run (required)
    seeds: [0, 1]                   # an integer or a list of integers (default [0])
    terrains:                       # terrain strings, or a name with parameter lists (a grid)
      - flat
      - incline:angle_deg=30
      - {name: incline, params: {angle_deg: [15, 45], radius_m: 0.02}}
    overrides:                      # dotted config keys; a list is swept (grid over all keys)
      strut.force_n: [0.06, 0.08]
      cpg.shrink_time_s: 0.3
    config: my_config.yaml          # optional config file, relative to the spec file

The runs are the product terrains x overrides x seeds, in that order. Each run's
identity is its hash: sha256 of the canonical JSON of the resolved
``Config.to_dict()``, the terrain label, the seed and the duration. The config is
resolved once, in the parent process, and handed to the worker, so editing
``models/caterpillar.yaml`` during a sweep cannot mix two configs in one table;
editing it between two sweeps changes the hashes, so stale results are not reused.

Output folder::

    DIR/runs/<hash>.json   one file per finished run (written atomically, as runs finish)
    DIR/results.csv        one row per run of the spec, rebuilt from the run files at the end
    DIR/summary.png        velocity per terrain, and velocity vs slope angle if several

Rerunning a spec skips every run whose file exists (failed runs included: they are
deterministic); killing a sweep loses at most the runs in flight. On SIGTERM or Ctrl-C the
local backend stops its worker processes before exiting; after a SIGKILL the workers notice
that their parent is gone and exit within a second. A rerun removes temporary files left in
``runs/`` by a writer that was killed (one sweep per output folder at a time). A run that diverges
(``trajectory.failed``) or raises is recorded with ``status`` ``failed`` / ``error``
and its message; it does not stop the sweep.

Backends: ``local`` (``concurrent.futures.ProcessPoolExecutor`` with the ``spawn``
start method: MuJoCo state does not survive ``fork`` reliably) and ``dask``
(``dask.distributed``: a ``LocalCluster`` of single-threaded worker processes, or an
existing cluster at ``scheduler``, e.g. one started by ``dask-jobqueue`` on SLURM;
its workers need ``caterpillar_mj`` installed). Results are collected by this
process, so cluster workers need no shared file system. ``threads`` runs the crawls as
threads of this process: with ``controller.backend: native`` in the spec's overrides
(MuJoCo computes the laws and releases the GIL while stepping) that is as fast as
``local`` without a process per run.
"""

from __future__ import annotations

import concurrent.futures
import csv
import dataclasses
import hashlib
import io
import itertools
import json
import math
import multiprocessing
import os
import pathlib
import sys
import tempfile
import time
import traceback
from typing import Any, Callable, Iterable, Mapping, Sequence

from .config import Config, ConfigError, from_dict, load_config
from .errors import FieldError
from .metrics import METRIC_KEYS
from .terrain import Terrain, TerrainError, parse_terrain

SPEC_KEYS = ("duration_s", "seeds", "terrains", "overrides", "config", "description")
RUNS_DIR = "runs"
TABLE_FILE = "results.csv"
PLOT_FILE = "summary.png"
STATUS_OK, STATUS_FAILED, STATUS_ERROR = "ok", "failed", "error"
BACKENDS = ("local", "dask", "threads")
# A worker process that dies (e.g. a segfault) breaks the whole local pool; its runs are
# resubmitted to a fresh pool this many times before they are recorded as errors.
MAX_POOL_RESTARTS = 2


class SweepSpecError(FieldError):
    """A sweep spec is not valid; ``field`` names the offending key."""


@dataclasses.dataclass(frozen=True)
class Run:
    """One crawl of a sweep.

    Attributes:
        terrain: terrain string as the spec gives it (grid entries written out).
        terrain_label: canonical label with every parameter (part of the hash).
        terrain_name: terrain kind (``flat``, ``incline``, ...).
        terrain_params: every parameter of the terrain.
        seed: random seed.
        duration_s: simulated time (s).
        overrides: dotted config overrides of this run.
        config: the resolved ``Config.to_dict()``.
        hash: sha256 hex digest identifying the run.
    """
    terrain: str
    terrain_label: str
    terrain_name: str
    terrain_params: Mapping[str, float]
    seed: int
    duration_s: float
    overrides: Mapping[str, Any]
    config: Mapping[str, Any]
    hash: str

    def task(self) -> dict:
        """The picklable payload a worker needs."""
        return {"hash": self.hash, "terrain": self.terrain_label, "seed": self.seed,
                "duration_s": self.duration_s, "config": dict(self.config)}


@dataclasses.dataclass(frozen=True)
class SweepSpec:
    """A parsed, validated sweep: its runs in table order (duplicates removed)."""
    duration_s: float
    runs: tuple[Run, ...]
    description: str = ""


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


# --- spec --------------------------------------------------------------------------------

def run_hash(config: Config | Mapping[str, Any], terrain_label: str, seed: int,
             duration_s: float) -> str:
    """sha256 (hex) of the canonical JSON of the config dict, terrain label, seed and duration."""
    config_dict = config.to_dict() if isinstance(config, Config) else config
    payload = {"config": config_dict, "terrain": terrain_label, "seed": int(seed),
               "duration_s": float(duration_s)}
    text = json.dumps(payload, sort_keys=True, separators=(",", ":"), allow_nan=False)
    return hashlib.sha256(text.encode()).hexdigest()


def load_spec(path: str | os.PathLike) -> SweepSpec:
    """Read and validate a sweep spec file.

    Raises:
        SweepSpecError: the file cannot be read, or a key is missing, unknown or invalid.
    """
    # The one YAML reader lives in config.py (DESIGN: only config.py reads YAML).
    from .config import _read_yaml

    path = pathlib.Path(path)
    try:
        data = _read_yaml(path)
    except ConfigError as exc:
        raise SweepSpecError("spec", str(exc).removeprefix("config: ")) from None
    return parse_spec(data, base_dir=path.parent)


def parse_spec(data: Mapping[str, Any], base_dir: str | os.PathLike | None = None) -> SweepSpec:
    """Validate a sweep spec mapping and expand it into runs.

    Args:
        data: the spec (see the module docstring).
        base_dir: folder that a relative ``config`` path is relative to (default: cwd).

    Raises:
        SweepSpecError: naming the key, e.g. ``terrains[1]: incline.angle_deg: ...``.
    """
    if not isinstance(data, Mapping):
        raise SweepSpecError("spec", f"expected a mapping of keys, got {type(data).__name__}")
    for key in data:
        if key not in SPEC_KEYS:
            raise SweepSpecError(str(key), f"unknown key; allowed: {', '.join(SPEC_KEYS)}")
    duration = _duration(data)
    seeds = _seeds(data.get("seeds", [0]))
    terrains = _terrains(data)
    combos = _override_grid(data.get("overrides"))
    config_path = _config_path(data.get("config"), base_dir)
    description = data.get("description", "")
    if not isinstance(description, str):
        raise SweepSpecError("description", f"expected a string, got {description!r}")

    configs = []
    for overrides in combos:
        try:
            configs.append(load_config(config_path, overrides))
        except ConfigError as exc:
            if exc.field in overrides:
                raise SweepSpecError(f"overrides.{exc.field}",
                                     str(exc).removeprefix(f"{exc.field}: ")) from None
            raise SweepSpecError("overrides" if overrides else "config", str(exc)) from None

    runs, seen = [], set()
    for (text, terrain), (overrides, config), seed in itertools.product(
            terrains, zip(combos, configs), seeds):
        config_dict = config.to_dict()
        digest = run_hash(config_dict, terrain.label, seed, duration)
        if digest in seen:   # e.g. "incline" and "incline:angle_deg=30": one run
            continue
        seen.add(digest)
        runs.append(Run(text, terrain.label, terrain.name, dict(terrain.params), seed, duration,
                        dict(overrides), config_dict, digest))
    return SweepSpec(duration, tuple(runs), description)


def _duration(data: Mapping[str, Any]) -> float:
    if "duration_s" not in data:
        raise SweepSpecError("duration_s", "missing: the simulated seconds of each run")
    value = data["duration_s"]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not (
            math.isfinite(value) and value > 0):
        raise SweepSpecError("duration_s", f"expected a positive number of seconds, got {value!r}")
    return float(value)


def _seeds(value: Any) -> list[int]:
    values = value if isinstance(value, list) else [value]
    if not values:
        raise SweepSpecError("seeds", "empty list")
    for v in values:
        if isinstance(v, bool) or not isinstance(v, int) or v < 0:
            raise SweepSpecError("seeds", f"expected integers >= 0, got {v!r}")
    return list(dict.fromkeys(values))


def _terrains(data: Mapping[str, Any]) -> list[tuple[str, Terrain]]:
    entries = data.get("terrains", ["flat"])
    if not isinstance(entries, list) or not entries:
        raise SweepSpecError("terrains", f"expected a non-empty list of terrains, got {entries!r}")
    out = []
    for k, entry in enumerate(entries):
        field = f"terrains[{k}]"
        try:
            if isinstance(entry, str):
                out.append((entry.strip(), parse_terrain(entry)))
            elif isinstance(entry, Mapping):
                out.extend(_terrain_grid(entry, field))
            else:
                raise SweepSpecError(field, f"expected a terrain string or a mapping, got {entry!r}")
        except TerrainError as exc:
            raise SweepSpecError(field, str(exc)) from None
    return out


def _terrain_grid(entry: Mapping[str, Any], field: str) -> list[tuple[str, Terrain]]:
    unknown = sorted(set(entry) - {"name", "params"})
    if unknown:
        raise SweepSpecError(f"{field}.{unknown[0]}", "unknown key; allowed: name, params")
    name = entry.get("name")
    if not isinstance(name, str):
        raise SweepSpecError(f"{field}.name", f"expected a terrain name, got {name!r}")
    params = entry.get("params") or {}
    if not isinstance(params, Mapping):
        raise SweepSpecError(f"{field}.params", f"expected a mapping, got {params!r}")
    keys = list(params)
    axes = []
    for key in keys:
        values = params[key] if isinstance(params[key], list) else [params[key]]
        if not values:
            raise SweepSpecError(f"{field}.params.{key}", "empty list")
        axes.append(values)
    out = []
    for values in itertools.product(*axes):
        chosen = dict(zip(keys, values))
        terrain = parse_terrain({"name": name, "params": chosen})
        text = name + (":" + ",".join(f"{k}={v}" for k, v in chosen.items()) if chosen else "")
        out.append((text, terrain))
    return out


def _override_grid(value: Any) -> list[dict[str, Any]]:
    if value is None:
        return [{}]
    if not isinstance(value, Mapping):
        raise SweepSpecError("overrides", f"expected a mapping of dotted keys, got {value!r}")
    keys, axes = [], []
    for key, v in value.items():
        if not isinstance(key, str) or key.count(".") != 1:
            raise SweepSpecError(f"overrides.{key}", "keys are SECTION.KEY, e.g. strut.force_n")
        values = v if isinstance(v, list) else [v]
        if not values:
            raise SweepSpecError(f"overrides.{key}", "empty list")
        keys.append(key)
        axes.append(values)
    return [dict(zip(keys, combo)) for combo in itertools.product(*axes)]


def _config_path(value: Any, base_dir) -> pathlib.Path | None:
    if value is None:
        return None
    if not isinstance(value, str):
        raise SweepSpecError("config", f"expected a file path, got {value!r}")
    path = pathlib.Path(value)
    if not path.is_absolute() and base_dir is not None:
        path = pathlib.Path(base_dir) / path
    if not path.is_file():
        raise SweepSpecError("config", f"file not found: {path}")
    return path


# --- one run (in a worker process) --------------------------------------------------------

def run_task(task: Mapping[str, Any]) -> dict:
    """Simulate one run and return its record (never raises for a failing simulation).

    Args:
        task: :meth:`Run.task` payload.

    Returns:
        ``{"hash", "status", "error", "metrics", "wall_s", "pid"}``; ``metrics`` holds the
        crawl metrics (NaN written as None) or is empty when the run raised.
    """
    from .crawler import crawl

    t0 = time.perf_counter()
    record = {"hash": task["hash"], "status": STATUS_OK, "error": "", "metrics": {}}
    try:
        config = from_dict(task["config"])
        result = crawl(task["terrain"], task["duration_s"], config=config, seed=task["seed"])
        record["metrics"] = _json_safe(result.metrics)
        if result.trajectory.failed:
            record["status"], record["error"] = STATUS_FAILED, result.trajectory.error
    except Exception as exc:   # recorded, never fatal to the sweep
        record["status"] = STATUS_ERROR
        record["error"] = f"{type(exc).__name__}: {exc}"
        record["traceback"] = traceback.format_exc(limit=8)
    record["wall_s"] = time.perf_counter() - t0
    record["pid"] = os.getpid()
    return record


def _json_safe(value: Any) -> Any:
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, Mapping):
        return {str(k): _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    if hasattr(value, "item"):   # numpy scalars
        return _json_safe(value.item())
    return value


# --- files ---------------------------------------------------------------------------------

def _atomic_write_bytes(path: pathlib.Path, data: bytes) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
            fh.flush()
            os.fsync(fh.fileno())
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        pathlib.Path(tmp).unlink(missing_ok=True)
        raise


def run_path(out_dir: str | os.PathLike, digest: str) -> pathlib.Path:
    """The result file of a run: ``DIR/runs/<hash>.json``."""
    return pathlib.Path(out_dir) / RUNS_DIR / f"{digest}.json"


def _write_run(out_dir: pathlib.Path, run: Run, record: Mapping[str, Any]) -> None:
    doc = {"hash": run.hash, "terrain": run.terrain, "terrain_label": run.terrain_label,
           "seed": run.seed, "duration_s": run.duration_s, "overrides": _json_safe(run.overrides),
           "status": record["status"], "error": record["error"], "metrics": record["metrics"],
           "wall_s": record.get("wall_s"), "config": run.config}
    if "traceback" in record:
        doc["traceback"] = record["traceback"]
    text = json.dumps(doc, indent=2, sort_keys=False, allow_nan=False) + "\n"
    _atomic_write_bytes(run_path(out_dir, run.hash), text.encode())


def _read_run(out_dir: pathlib.Path, digest: str) -> dict | None:
    path = run_path(out_dir, digest)
    try:
        doc = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    return doc if isinstance(doc, dict) and doc.get("hash") == digest else None


# --- running -------------------------------------------------------------------------------

def run_sweep(spec: "SweepSpec | str | os.PathLike", out_dir: str | os.PathLike, workers: int = 1,
              backend: str = "local", scheduler: str | None = None, progress: bool = True,
              retry_failed: bool = False) -> SweepResult:
    """Run every unfinished run of ``spec`` and rebuild the table and the plot.

    Args:
        spec: a :class:`SweepSpec` or the path of a spec file.
        out_dir: output folder (created if needed).
        workers: worker processes (local backend, or a new Dask ``LocalCluster``), or
            threads (``threads`` backend).
        backend: ``local``, ``dask`` or ``threads`` (in-process, for native-backend runs).
        scheduler: address of a running Dask scheduler (``dask`` backend only).
        progress: show a progress bar (tqdm, on stderr).
        retry_failed: also rerun runs recorded as failed or errored.

    Returns:
        A :class:`SweepResult`.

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
    out_dir = pathlib.Path(out_dir)
    (out_dir / RUNS_DIR).mkdir(parents=True, exist_ok=True)
    for stale in (out_dir / RUNS_DIR).glob(".*.tmp"):   # a writer killed mid-write
        stale.unlink(missing_ok=True)

    todo = []
    for run in spec.runs:
        doc = _read_run(out_dir, run.hash)
        if doc is None or (retry_failed and doc.get("status") != STATUS_OK):
            todo.append(run)
    skipped = len(spec.runs) - len(todo)

    bar = _progress_bar(len(spec.runs), skipped, progress)
    try:
        if todo:
            execute = {"local": _execute_local, "dask": _execute_dask,
                       "threads": _execute_threads}[backend]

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
    failed = sum(1 for r in rows if r["status"] != STATUS_OK)
    return SweepResult(len(todo), skipped, failed, table_path, plot_path, tuple(rows),
                       time.perf_counter() - t0)


def _exit_with_parent(parent_pid: int) -> None:
    """Worker initializer: exit when the sweep process dies (e.g. SIGKILL), instead of
    waiting forever for work that will not come."""
    import threading

    def watch() -> None:
        while os.getppid() == parent_pid:
            time.sleep(0.25)
        os._exit(1)

    threading.Thread(target=watch, name="exit-with-parent", daemon=True).start()


def _stop_workers(pool: concurrent.futures.ProcessPoolExecutor) -> None:
    """Interrupted: drop the queued runs and stop the running ones now (their results would
    be lost anyway); finished runs are already on disk."""
    processes = list((getattr(pool, "_processes", None) or {}).values())
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes:
        if process.is_alive():
            process.terminate()
    for process in processes:
        process.join(timeout=5)


def _execute_local(runs: Sequence[Run], workers: int, scheduler, finished: Callable) -> None:
    context = multiprocessing.get_context("spawn")
    pending = {run.hash: run for run in runs}
    restarts = 0
    while pending:
        broken = []
        pool = concurrent.futures.ProcessPoolExecutor(
            max_workers=min(workers, len(pending)), mp_context=context,
            initializer=_exit_with_parent, initargs=(os.getpid(),))
        try:
            futures = {pool.submit(run_task, run.task()): run for run in pending.values()}
            for future in concurrent.futures.as_completed(futures):
                run = futures[future]
                try:
                    record = future.result()
                except concurrent.futures.process.BrokenProcessPool:
                    broken.append(run)
                    continue
                except Exception as exc:   # e.g. the record could not be sent back
                    record = _error_record(run, exc)
                finished(run, record)
                pending.pop(run.hash)
        except BaseException:
            _stop_workers(pool)
            raise
        pool.shutdown(wait=True)
        if broken:
            restarts += 1
            if restarts > MAX_POOL_RESTARTS:
                for run in broken:
                    finished(run, _error_record(run, RuntimeError(
                        "the worker process died (the pool broke repeatedly)")))
                    pending.pop(run.hash)


def _execute_dask(runs: Sequence[Run], workers: int, scheduler: str | None,
                  finished: Callable) -> None:
    import logging

    from dask.distributed import Client, LocalCluster, as_completed

    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=logging.ERROR)
        client = Client(cluster)
    try:
        futures = {client.submit(run_task, run.task(), key=f"caterpillar-run-{run.hash}",
                                 pure=False): run for run in runs}
        for future in as_completed(futures):
            run = futures[future]
            try:
                record = future.result()
            except Exception as exc:   # KilledWorker, lost connection, ...
                record = _error_record(run, exc)
            finished(run, record)
            future.release()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def _execute_threads(runs: Sequence[Run], workers: int, scheduler, finished: Callable) -> None:
    """Runs as threads of this process. ``mj_step`` releases the GIL, so with the native
    backend (laws in MuJoCo, Python only at the control period) ``workers`` threads run
    nearly in parallel in one process (2 threads: 0.54 x the time of sequential crawls),
    sharing its memory and start-up. Callback-backend runs hold MuJoCo's process-wide control
    callback for their whole run, so they are correct here but run one at a time."""
    with concurrent.futures.ThreadPoolExecutor(max_workers=min(workers, len(runs)),
                                               thread_name_prefix="sweep-run") as pool:
        futures = {pool.submit(run_task, run.task()): run for run in runs}
        try:
            for future in concurrent.futures.as_completed(futures):
                finished(futures[future], future.result())   # run_task records its errors
        except BaseException:
            pool.shutdown(wait=False, cancel_futures=True)   # running crawls finish first
            raise


def _error_record(run: Run, exc: BaseException) -> dict:
    return {"hash": run.hash, "status": STATUS_ERROR, "error": f"{type(exc).__name__}: {exc}",
            "metrics": {}, "wall_s": None}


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


# --- table and plot --------------------------------------------------------------------------

def table_columns(spec: SweepSpec) -> list[str]:
    """CSV columns: run identity, terrain parameters, overrides, status, the metrics."""
    params = list(dict.fromkeys(k for run in spec.runs for k in run.terrain_params))
    overrides = list(dict.fromkeys(k for run in spec.runs for k in run.overrides))
    return (["hash", "terrain", "terrain_name", "terrain_label"]
            + [f"terrain.{k}" for k in params] + ["seed", "duration_s"] + overrides
            + ["status", "error"] + list(METRIC_KEYS))


def build_table(spec: SweepSpec, out_dir: str | os.PathLike) -> list[dict]:
    """One row per run of ``spec`` that has a result file, in spec order (values as text).

    Timings are left out so that the table depends only on the runs' results.
    """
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
    _atomic_write_bytes(path, buf.getvalue().encode())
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
    for x, terrain in enumerate(terrains):
        mine = [r for r in rows if r["terrain"] == terrain]
        ok = [float(r["velocity_m_s"]) * 1e3 for r in mine
              if r["status"] == STATUS_OK and r["velocity_m_s"]]
        if ok:
            ax.bar(x, sum(ok) / len(ok), color="tab:green", alpha=0.6)
            ax.plot([x] * len(ok), ok, "k.", ms=4)
        bad = [r for r in mine if r["status"] != STATUS_OK]
        if bad:
            ax.plot([x] * len(bad), [0.0] * len(bad), "rx", ms=8)
    ax.set_xticks(range(len(terrains)), terrains, rotation=30, ha="right", fontsize=8)
    ax.set_ylabel("velocity (mm/s)")
    ax.set_title("crawl velocity per terrain (x: failed)")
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
    _atomic_write_bytes(path, buf.getvalue())
    return path


# --- CLI and benchmark -----------------------------------------------------------------------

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
