"""The OpenGL backend of this process (see :mod:`caterpillar_mj.gl`), and rendering in a
child process when it must use another one (OSMesa)."""

from __future__ import annotations

import functools
import pathlib
import subprocess
import sys
import tempfile

from .. import gl
from ..simulation import Trajectory
from .options import VideoOptions


@functools.cache
def announced_backend() -> gl.Backend:
    """The OpenGL backend (:func:`gl.render_backend`), printed once per process to stderr."""
    backend = gl.render_backend()
    print(f"caterpillar-mj render: {backend.describe()}", file=sys.stderr)
    return backend


def _render_in_child(trajectory: Trajectory, path: pathlib.Path, options: VideoOptions,
                     backend: gl.Backend) -> None:
    """Re-run the rendering in a child Python process whose MUJOCO_GL is ``backend.name``."""
    with tempfile.TemporaryDirectory(prefix="caterpillar_render_") as tmp:
        saved = pathlib.Path(tmp) / "trajectory.npz"
        trajectory.save(saved)
        command = [sys.executable, "-m", "caterpillar_mj.render", str(saved), str(path),
                   "--width", str(options.width), "--height", str(options.height),
                   "--fps", str(options.fps), "--camera", options.camera]
        if not options.overlay:
            command.append("--no-overlay")
        done = subprocess.run(command, env=gl.child_env(backend.name), capture_output=True, text=True)
    if done.returncode != 0:
        lines = [ln for ln in done.stderr.splitlines() if ln.strip()]
        raise RuntimeError(f"rendering with MUJOCO_GL={backend.name} in a subprocess failed: "
                           f"{lines[-1] if lines else f'exit code {done.returncode}'}")
