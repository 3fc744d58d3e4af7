"""``caterpillar-mj render`` and ``python -m caterpillar_mj.render`` (the child process of
:mod:`caterpillar_mj.render.backends`)."""

from __future__ import annotations

import argparse
import pathlib
import sys
from typing import Sequence

from ..config import Config
from ..terrain import parse_terrain
from .backends import announced_backend
from .camera import DEFAULT_CAMERA
from .frames import frame_times_s
from .options import VideoOptions, load_trajectory, validate_video_path
from .video import render_trajectory_to_file


def cli_render(args: argparse.Namespace, config: Config) -> int:
    """``caterpillar-mj render``: simulate (or load) a trajectory and write its video.

    Every argument, the output path and the OpenGL backend are checked before anything is simulated.
    ``args``: terrain, duration, seed, trajectory (.npz or None), out, width, height, fps, camera.

    Returns:
        0 on success, 1 if the simulation failed (the video of its partial trajectory is
        still written).
    """
    from ..simulation import Simulation

    options = VideoOptions(args.width, args.height, args.fps, args.camera)
    out = validate_video_path(args.out)
    trajectory = load_trajectory(args.trajectory) if args.trajectory is not None else None
    if trajectory is None:
        parse_terrain(args.terrain, body_length_m=config.geometry.body_length_m)
    announced_backend()
    if trajectory is None:
        with Simulation(config, args.terrain, seed=args.seed) as sim:
            trajectory = sim.run(args.duration)
    render_trajectory_to_file(trajectory, out, options.width, options.height, options.fps,
                              options.camera)
    n = len(frame_times_s(trajectory.time_s, options.fps))
    print(f"wrote {out} ({n} frames, {options.width}x{options.height}, {options.fps} fps, "
          f"camera {options.camera})")
    if trajectory.failed:
        print(f"caterpillar-mj render: simulation failed: {trajectory.error}", file=sys.stderr)
        return 1
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m caterpillar_mj.render TRAJECTORY.npz OUT.mp4 [...]`` (used for OSMesa)."""
    parser = argparse.ArgumentParser(prog="python -m caterpillar_mj.render",
                                     description="render a saved trajectory to an .mp4")
    parser.add_argument("trajectory", type=pathlib.Path)
    parser.add_argument("out", type=pathlib.Path)
    parser.add_argument("--width", type=int, default=640)
    parser.add_argument("--height", type=int, default=480)
    parser.add_argument("--fps", type=int, default=30)
    parser.add_argument("--camera", default=DEFAULT_CAMERA)
    parser.add_argument("--no-overlay", dest="overlay", action="store_false")
    args = parser.parse_args(argv)
    try:
        render_trajectory_to_file(load_trajectory(args.trajectory), args.out, args.width,
                                  args.height, args.fps, args.camera, args.overlay)
    except (ValueError, OSError) as exc:
        print(f"{parser.prog}: error: {str(exc).splitlines()[0] if str(exc) else exc!r}",
              file=sys.stderr)
        return 2
    return 0
