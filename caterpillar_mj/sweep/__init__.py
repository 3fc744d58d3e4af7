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
the defaults (``caterpillar_mj/configs/caterpillar.yaml``) during a sweep cannot mix two configs in one table;
editing it between two sweeps changes the hashes, so stale results are not reused.

Output folder::

    DIR/runs/<hash>.json   one file per finished run (written atomically, as runs finish)
    DIR/results.csv        one row per run of the spec, rebuilt from the run files at the end
    DIR/summary.png        velocity per terrain (mean +- std), and velocity vs slope angle if several
    DIR/spread.csv         per terrain: runs, runs ok, velocity mean and std (mm/s) over seeds

Rerunning a spec skips every run whose file exists (failed runs included: they are deterministic);
killing a sweep loses at most the runs in flight. On SIGTERM or Ctrl-C the local backend stops its
worker processes before exiting; after a SIGKILL the workers notice that their parent is gone and
exit within a second. A rerun removes temporary files left in ``runs/`` by a writer that was killed
(one sweep per output folder at a time). A run that diverges (``trajectory.failed``) or raises is
recorded with ``status`` ``failed`` / ``error`` and its message; it does not stop the sweep.

Backends: ``local`` (``concurrent.futures.ProcessPoolExecutor`` with the ``spawn`` start method:
MuJoCo state does not survive ``fork`` reliably) and ``dask`` (``dask.distributed``: a
``LocalCluster`` of single-threaded worker processes, or an existing cluster at ``scheduler``, e.g.
one started by ``dask-jobqueue`` on SLURM; its workers need ``caterpillar_mj`` installed). Results
are collected by this process, so cluster workers need no shared file system. ``threads`` runs the
crawls as threads of this process: with ``controller.backend: native`` in the spec's overrides
(MuJoCo computes the laws and releases the GIL while stepping) that is as fast as ``local`` without
a process per run.
"""

from __future__ import annotations

from .spec import Run, SPEC_KEYS, SweepSpec, SweepSpecError, load_spec, parse_spec, run_hash
from .records import RUNS_DIR, STATUS_ERROR, STATUS_FAILED, STATUS_OK, run_path, run_task
from .backends import BACKENDS, MAX_POOL_RESTARTS
from .table import (PLOT_FILE, SPREAD_FILE, TABLE_FILE, build_table, read_table, slope_angle_deg,
                    table_columns, terrain_spread, write_summary_plot, write_table)
from .runner import SweepResult, benchmark_throughput, cli_sweep, run_sweep

__all__ = ["BACKENDS", "MAX_POOL_RESTARTS", "PLOT_FILE", "RUNS_DIR", "Run", "SPEC_KEYS",
           "STATUS_ERROR", "STATUS_FAILED", "STATUS_OK", "SweepResult", "SweepSpec",
           "SweepSpecError", "SPREAD_FILE", "TABLE_FILE", "terrain_spread", "benchmark_throughput", "build_table",
           "cli_sweep", "load_spec", "parse_spec", "read_table", "run_hash", "run_path",
           "run_sweep", "run_task", "slope_angle_deg", "table_columns",
           "write_summary_plot", "write_table"]
