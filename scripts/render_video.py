#!/usr/bin/env python
"""Render one crawl video per terrain of sweeps/terrains.yaml (or a default list).

    python scripts/render_video.py [--out out/videos] [--duration 30] [--terrains T ...]
                                   [--spec sweeps/terrains.yaml] [--width 640 --height 480]
                                   [--fps 30] [--camera follow] [--config FILE] [--set K=V]...

The spec may be a list of terrain strings, or a mapping whose ``terrains`` entry is
such a list (entries may also be ``{name: ..., params: {...}}``); its ``duration_s``
(if any) is the default duration. Without a spec: flat, incline 30 and 60 degrees,
vertical, curved, upside_down. Each video is ``OUT/<terrain>.mp4``. Exit code 0 if
every crawl ran to the end, 1 if some simulation failed (its partial video is still
written), 2 on bad input.
"""

from __future__ import annotations

import argparse
import pathlib
import re
import sys

REPO = pathlib.Path(__file__).resolve().parent.parent
DEFAULT_SPEC = REPO / "sweeps" / "terrains.yaml"
DEFAULT_TERRAINS = ("flat", "incline:angle_deg=30", "incline:angle_deg=60", "vertical", "curved",
                    "upside_down")
DEFAULT_DURATION_S = 30.0


def terrains_from_spec(path: pathlib.Path) -> tuple[list, float | None]:
    """(terrain entries, duration_s or None) from a YAML spec file."""
    import yaml

    data = yaml.safe_load(path.read_text())
    duration = None
    if isinstance(data, dict):
        duration = data.get("duration_s")
        data = data.get("terrains", data.get("terrain"))
    if isinstance(data, (str, dict)):
        data = [data]
    if not isinstance(data, list) or not data:
        raise ValueError(f"{path}: expected a list of terrains or a mapping with 'terrains'")
    return data, duration


def video_name(label: str) -> str:
    """File name for a terrain label: ``incline:angle_deg=30`` -> ``incline_angle_deg30.mp4``."""
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", label.replace("=", "")).strip("_") + ".mp4"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=pathlib.Path, default=REPO / "out" / "videos")
    parser.add_argument("--spec", type=pathlib.Path, default=DEFAULT_SPEC)
    parser.add_argument("--terrains", nargs="+", help="terrain strings (instead of the spec)")
    parser.add_argument("--duration", type=float, help="simulated seconds per terrain")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--width", type=int, default=640)
    parser.add_argument("--height", type=int, default=480)
    parser.add_argument("--fps", type=int, default=30)
    parser.add_argument("--camera", default="follow")
    parser.add_argument("--config", type=pathlib.Path)
    parser.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE")
    args = parser.parse_args(argv)

    import caterpillar_mj
    from caterpillar_mj import render

    try:
        if args.terrains:
            entries, spec_duration = list(args.terrains), None
        elif args.spec.is_file():
            entries, spec_duration = terrains_from_spec(args.spec)
        else:
            print(f"render_video: {args.spec} not found; using the default terrains", file=sys.stderr)
            entries, spec_duration = list(DEFAULT_TERRAINS), None
        duration = args.duration or spec_duration or DEFAULT_DURATION_S
        terrains = [(e if isinstance(e, str) else None, caterpillar_mj.parse_terrain(e))
                    for e in entries]
        config = caterpillar_mj.load_config(args.config, args.overrides)
        options = render.VideoOptions(args.width, args.height, args.fps, args.camera)
        args.out.mkdir(parents=True, exist_ok=True)
        render.announced_backend()
    except (ValueError, OSError) as exc:
        print(f"render_video: error: {str(exc).splitlines()[0]}", file=sys.stderr)
        return 2

    failed = 0
    for entry, terrain in terrains:
        path = args.out / video_name(entry or terrain.label)
        with caterpillar_mj.Simulation(config, terrain, seed=args.seed) as sim:
            trajectory = sim.run(duration)
        render.render_trajectory_to_file(trajectory, path, options.width, options.height,
                                         options.fps, options.camera)
        note = f"  (simulation failed: {trajectory.error})" if trajectory.failed else ""
        failed += trajectory.failed
        print(f"{terrain.label}: wrote {path}{note}", flush=True)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
