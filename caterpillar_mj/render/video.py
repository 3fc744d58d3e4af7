"""Writing frames to an ``.mp4`` (atomically, through :mod:`caterpillar_mj.fileio`)."""

from __future__ import annotations

import os
import pathlib
from typing import Iterable

import numpy as np

from ..fileio import TMP_SUFFIX, atomic_write
from ..simulation import Trajectory
from .backends import _render_in_child, announced_backend
from .camera import DEFAULT_CAMERA
from .frames import TrajectoryRenderer
from .options import RenderError, VIDEO_SUFFIX, VideoOptions, validate_video_path


def write_video(frames: Iterable[np.ndarray], path: "str | os.PathLike", fps: int) -> int:
    """Write ``frames`` ((height, width, 3) uint8, all one size, even width and height) to the
    ``.mp4`` ``path`` at ``fps`` frames per second; returns how many were written. Through a hidden
    temporary file in the same folder, renamed to ``path`` only once every frame is encoded; on any
    error (or interrupt) it is removed, so ``path`` is either complete or untouched."""
    import mediapy

    path = validate_video_path(path)
    frames = iter(frames)
    first = next(frames, None)
    if first is None:
        raise RenderError(f"cannot write {path}: no frames")
    count = 0

    def encode(tmp: pathlib.Path) -> None:
        nonlocal count
        with mediapy.VideoWriter(tmp, shape=first.shape[:2], fps=fps) as writer:
            writer.add_image(first)
            count = 1
            for frame in frames:
                writer.add_image(frame)
                count += 1

    atomic_write(path, encode, suffix=TMP_SUFFIX + VIDEO_SUFFIX)
    return count


def render_trajectory_to_file(trajectory: Trajectory, path: "str | os.PathLike", width: int = 640,
                              height: int = 480, fps: int = 30, camera: str = DEFAULT_CAMERA,
                              overlay: bool = True) -> pathlib.Path:
    """Render ``trajectory`` to the ``.mp4`` video ``path`` (its folder must exist; written
    atomically) and return ``path``. The options are those of :class:`VideoOptions` (size in
    pixels, even; at ``fps`` frames per second the video plays in real time).

    Raises:
        RenderError: bad arguments (nothing is written).
        gl.BackendError: no OpenGL backend works (names the packages to install).
    """
    options = VideoOptions(width, height, fps, camera, overlay)
    path = validate_video_path(path)
    backend = announced_backend()
    if not backend.in_process:
        _render_in_child(trajectory, path, options, backend)
        return path
    with TrajectoryRenderer(trajectory, options) as renderer:
        write_video(renderer.frames(), path, options.fps)
    return path
