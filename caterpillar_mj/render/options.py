"""What to render and checking it before anything is simulated: frame size, frame rate,
the output ``.mp4`` path and a saved trajectory file."""

from __future__ import annotations

import dataclasses
import os
import pathlib

import numpy as np

from ..simulation import Trajectory
from .camera import CAMERAS, DEFAULT_CAMERA


MIN_SIZE_PX = 16
MAX_SIZE_PX = 4096
MAX_FPS = 240
VIDEO_SUFFIX = ".mp4"


class RenderError(ValueError):
    """Bad rendering input: camera, size, frame rate, output path or trajectory."""


@dataclasses.dataclass(frozen=True)
class VideoOptions:
    """What to render.

    Attributes:
        width: frame width (pixels, even: H.264 with 4:2:0 chroma needs even sizes).
        height: frame height (pixels, even).
        fps: frames per second of video (and of trajectory time).
        camera: one of :data:`CAMERAS`.
        overlay: draw time, stride count, terrain and a colour legend.
    """
    width: int = 640
    height: int = 480
    fps: int = 30
    camera: str = DEFAULT_CAMERA
    overlay: bool = True

    def __post_init__(self):
        for field, value, lo, hi in (("width", self.width, MIN_SIZE_PX, MAX_SIZE_PX),
                                     ("height", self.height, MIN_SIZE_PX, MAX_SIZE_PX),
                                     ("fps", self.fps, 1, MAX_FPS)):
            if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
                raise RenderError(f"{field}: expected an integer, got {value!r}")
            if not lo <= value <= hi:
                raise RenderError(f"{field}: {value} is outside the allowed range [{lo}, {hi}]")
        for field, value in (("width", self.width), ("height", self.height)):
            if value % 2:
                raise RenderError(f"{field}: {value} must be even (H.264 video needs even sizes)")
        if self.camera not in CAMERAS:
            raise RenderError(f"camera: unknown camera {self.camera!r}; allowed: {', '.join(CAMERAS)}")


def validate_video_path(path: "str | os.PathLike") -> pathlib.Path:
    """Check that ``path`` is an ``.mp4`` file we can create; returns it as a Path.

    Raises:
        RenderError: wrong suffix, an existing folder, a missing or unwritable folder.
    """
    path = pathlib.Path(path)
    if path.suffix.lower() != VIDEO_SUFFIX:
        raise RenderError(f"cannot write {path}: the video must be an {VIDEO_SUFFIX} file")
    if path.is_dir():
        raise RenderError(f"cannot write {path}: it is a folder")
    parent = path.resolve().parent
    if not parent.is_dir():
        raise RenderError(f"cannot write {path}: folder {parent} does not exist")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise RenderError(f"cannot write {path}: folder {parent} is not writable")
    return path


def load_trajectory(path: "str | os.PathLike") -> Trajectory:
    """Read a trajectory saved with :meth:`Trajectory.save`.

    Raises:
        RenderError: the file is missing or is not a trajectory.
    """
    path = pathlib.Path(path)
    if not path.is_file():
        raise RenderError(f"trajectory {path}: file not found")
    try:
        return Trajectory.load(path)
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise RenderError(f"trajectory {path}: not a saved trajectory ({type(exc).__name__})") from None
