"""Where the runs execute: ``local`` worker processes, ``dask``, ``threads``, or ``batch``
(runs of one model as the worlds of one :class:`caterpillar_mj.BatchSimulation`); the local
workers' exit when the sweep process is killed or interrupted."""

from __future__ import annotations

import concurrent.futures
import multiprocessing
import os
import time
from typing import Callable, Sequence

from .records import _error_record, run_batch, run_task
from .spec import Run


BACKENDS = ("local", "dask", "threads", "batch")
#: The batch backend's largest batch (worlds per BatchSimulation).
MAX_BATCH_WORLDS = 64
# A worker process that dies (e.g. a segfault) breaks the whole local pool; its runs are
# resubmitted to a fresh pool this many times before they are recorded as errors.
MAX_POOL_RESTARTS = 2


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
                        "the worker process died (the pool broke repeatedly; workers are "
                        "spawned and import the main module, so a script that starts a local "
                        "sweep must do it under `if __name__ == \"__main__\":`)")))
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


def _execute_batch(runs: Sequence[Run], workers: int, scheduler, finished: Callable) -> None:
    """Runs grouped by model (config, terrain, duration: only the seed differs) into batches
    of at most :data:`MAX_BATCH_WORLDS` worlds, each stepped on ``workers`` threads by
    ``mujoco.batch`` with one vectorised controller (native-backend runs only)."""
    import json

    groups: dict[str, list[Run]] = {}
    for run in runs:
        key = json.dumps([run.config, run.terrain_label, run.duration_s], sort_keys=True)
        groups.setdefault(key, []).append(run)
    for group in groups.values():
        for i in range(0, len(group), MAX_BATCH_WORLDS):
            chunk = group[i:i + MAX_BATCH_WORLDS]
            for run, record in zip(chunk, run_batch([r.task() for r in chunk], workers)):
                finished(run, record)
