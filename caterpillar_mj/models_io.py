"""Write the checked-in ``models/*.xml`` files from the generator (deterministic)."""

from __future__ import annotations

import os
import pathlib
import tempfile
import xml.sax.saxutils as su

from .builder import build_spec
from .config import Config, DEFAULTS_PATH, default_config
from .terrain import TERRAINS

MODELS_DIR = DEFAULTS_PATH.parent
ROBOT_FILE = "caterpillar.xml"


def _atomic_write(path: pathlib.Path, text: str) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
    try:
        with os.fdopen(fd, "w") as fh:
            fh.write(text)
        os.chmod(tmp, 0o644)
        os.replace(tmp, path)
    except BaseException:
        pathlib.Path(tmp).unlink(missing_ok=True)
        raise


def flat_scene_xml(robot_file: str = ROBOT_FILE) -> str:
    """``scene_flat.xml``: the robot file plus a ground plane and a light."""
    spec = build_spec(terrain="flat")
    plane = spec.geom("terrain_0")
    light = spec.light("sun")
    return (
        '<mujoco model="caterpillar_flat">\n'
        f'  <include file={su.quoteattr(robot_file)}/>\n'
        "  <worldbody>\n"
        f'    <light name="sun" pos="{light.pos[0]:g} 0 {light.pos[2]:g}" dir="0 0 -1" '
        'directional="true" castshadow="false" diffuse="0.8 0.8 0.8"/>\n'
        f'    <geom name="terrain_0" type="plane" size="0 0 {plane.size[2]:g}" contype="0" '
        f'conaffinity="1" condim="3" rgba="{" ".join(f"{v:g}" for v in plane.rgba)}"/>\n'
        "  </worldbody>\n"
        "</mujoco>\n"
    )


def write_models(config: Config | None = None, out: str | os.PathLike | None = None) -> list[pathlib.Path]:
    """Write ``caterpillar.xml`` (robot only), ``scene_flat.xml`` (includes it) and one
    standalone ``scene_<terrain>.xml`` per other terrain (default parameters).

    Returns:
        The paths written.
    """
    config = config or default_config()
    out = pathlib.Path(out) if out is not None else MODELS_DIR
    out.mkdir(parents=True, exist_ok=True)
    written = []
    files = {ROBOT_FILE: build_spec(config, "flat", robot_only=True).to_xml(),
             "scene_flat.xml": flat_scene_xml()}
    for name in TERRAINS:
        if name != "flat":
            files[f"scene_{name}.xml"] = build_spec(config, name).to_xml()
    for fname, text in files.items():
        path = out / fname
        _atomic_write(path, text)
        written.append(path)
    return written
