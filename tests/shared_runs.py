"""Expensive reference runs computed once and shared by every test that reads them.

A run is a call of a module-level function with hashable, ``repr``-stable arguments (configs
as override tuples, terrain strings, durations, seeds). Its result is kept in memory and on
disk under ``.pytest_cache/caterpillar-runs/``, keyed by the function, its arguments and a
hash of the code and data that produce it (every file of the ``caterpillar_mj`` package and
``models/``, the versions of Python, MuJoCo and numpy). So:

* the tests of one session share a run, also across ``pytest-xdist`` workers: the first
  worker to need it computes it under a file lock while the others wait, then read it;
* a later session reuses a run only while nothing that could change it has changed (an edit
  to the package changes the key); the simulation is deterministic, so a reused run is the
  run itself.

``CATERPILLAR_TEST_CACHE=0`` turns the disk part off (every session computes its runs).
"""

from __future__ import annotations

import fcntl
import functools
import hashlib
import os
import pathlib
import pickle
import platform
import tempfile
from typing import Any, Callable

ROOT = pathlib.Path(__file__).resolve().parent.parent
CACHE_DIR = ROOT / ".pytest_cache" / "caterpillar-runs"
_MEMORY: dict[str, Any] = {}


@functools.lru_cache(maxsize=1)
def code_hash() -> str:
    """Hash of everything a run's result depends on besides its arguments."""
    import mujoco
    import numpy

    h = hashlib.sha256()
    h.update(f"{platform.python_version()} {mujoco.__version__} {numpy.__version__}".encode())
    for folder in (ROOT / "caterpillar_mj", ROOT / "models"):
        for path in sorted(folder.rglob("*")):
            if path.is_file() and path.suffix in (".py", ".yaml", ".xml"):
                h.update(str(path.relative_to(ROOT)).encode())
                h.update(path.read_bytes())
    return h.hexdigest()[:16]


def _disk_enabled() -> bool:
    return os.environ.get("CATERPILLAR_TEST_CACHE", "1") != "0"


def shared(func: Callable, *args: Any) -> Any:
    """``func(*args)``, computed once for every test of every worker (see the module)."""
    key_text = f"{func.__module__}.{func.__qualname__}{args!r}"
    key = hashlib.sha256(f"{code_hash()} {key_text}".encode()).hexdigest()[:24]
    if key in _MEMORY:
        return _MEMORY[key]
    if not _disk_enabled():
        _MEMORY[key] = value = func(*args)
        return value
    CACHE_DIR.mkdir(parents=True, exist_ok=True)
    path = CACHE_DIR / f"{key}.pkl"
    with open(CACHE_DIR / f"{key}.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)   # one worker computes; the others wait, then read
        try:
            if path.exists():
                with open(path, "rb") as fh:
                    value = pickle.load(fh)
            else:
                value = func(*args)
                fd, tmp = tempfile.mkstemp(dir=CACHE_DIR, suffix=".tmp")
                try:
                    with os.fdopen(fd, "wb") as fh:
                        pickle.dump(value, fh, protocol=pickle.HIGHEST_PROTOCOL)
                    os.replace(tmp, path)
                except BaseException:
                    pathlib.Path(tmp).unlink(missing_ok=True)
                    raise
        finally:
            fcntl.flock(lock, fcntl.LOCK_UN)
    _MEMORY[key] = value
    return value


# --- the reference runs several test modules read -------------------------------------------

def crawl_result(config_name: str, terrain: str, duration_s: float, overrides: tuple = (),
                 seed: int = 0):
    """``caterpillar_mj.crawl`` of a built-in config (``"caterpillar"``: the defaults) with
    dotted ``overrides`` (``"key=value"`` strings), as a :class:`CrawlResult`."""
    import caterpillar_mj as cm

    config = cm.load_config(config_name, overrides=list(overrides))
    return cm.crawl(terrain, duration_s, config=config, seed=seed)


def cli_crawl(terrain: str, duration_s: float) -> dict:
    """``caterpillar-mj crawl --terrain T --duration S --json F --trajectory F.npz`` of the
    defaults, in process: ``{"json": the JSON document, "trajectory": the saved Trajectory}``."""
    import json
    import tempfile

    from caterpillar_mj.cli import main
    from caterpillar_mj.simulation import Trajectory

    with tempfile.TemporaryDirectory() as folder:
        out, npz = pathlib.Path(folder) / "out.json", pathlib.Path(folder) / "traj.npz"
        code = main(["crawl", "--terrain", terrain, "--duration", f"{duration_s:g}",
                     "--json", str(out), "--trajectory", str(npz)])
        if code != 0:
            raise RuntimeError(f"crawl --terrain {terrain} exited {code}")
        return {"json": json.loads(out.read_text()), "trajectory": Trajectory.load(npz)}


def thesis_crawl(terrain: str, duration_s: float = 40.0, overrides: tuple = (), seed: int = 0):
    """The default (thesis) config's crawl: :func:`crawl_result`, shared."""
    return shared(crawl_result, "caterpillar", terrain, float(duration_s), tuple(overrides), seed)
