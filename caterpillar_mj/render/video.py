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
    """Write frames to an ``.mp4`` through a hidden temporary file in the same folder.

    The temporary file is renamed to ``path`` only once every frame is encoded; on any
    error (or interrupt) it is removed, so ``path`` is either complete or untouched.

    Args:
        frames: (height, width, 3) uint8 frames, all the same size (even width and height).
        path: output ``.mp4``.
        fps: frames per second.

    Returns:
        The number of frames written.
    """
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
    """Render ``trajectory`` to an ``.mp4`` video at ``path`` (written atomically).

    Args:
        trajectory: the recording.
        path: output file, ``.mp4``; its folder must exist.
        width, height: frame size (pixels, even).
        fps: frames per second; the video plays in real time.
        camera: one of :data:`CAMERAS` (default ``follow``).
        overlay: draw time, stride, terrain and legend.

    Returns:
        The path written.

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
