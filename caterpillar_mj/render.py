"""Offline video of a recorded :class:`~caterpillar_mj.simulation.Trajectory`.

Rendering never steps physics. The model is rebuilt from the trajectory's own
config and terrain; for every frame the recorded ``qpos``, ``mocap_pos`` and
``eq_active`` are written into a fresh ``MjData``, ``mj_forward`` places the
bodies and tendons, element colours are set from the recorded forces, and
``mujoco.Renderer`` draws the frame offscreen. Frames are written with mediapy
(Debian's ``ffmpeg``) to a temporary file beside the target, renamed into place
only when complete, so no partial video is ever left behind.

Frame ``k`` shows time ``t0 + k / fps``: continuous quantities (joint positions,
tensions, forces) are interpolated linearly between recorded samples (every
joint is a hinge or a slide, so ``qpos`` interpolates exactly); discrete ones
(grip states, stride count, active grips) are taken from the last sample at or
before that time. A trajectory spanning ``D`` seconds gives ``floor(D * fps)``
frames.

Colours:
    cables (``cable_i_top/bottom``): grey and thin when slack (tension below 1 mN),
        otherwise pale to deep red and thicker with tension, saturating at the
        tension of a fully shrunk cable at stance length.
    struts (``strut_i``): pale to deep blue with compression (deepest at twice the
        nominal strut force F_s0); orange if ever pulled.
    feet (``foot_j``): green locked, amber lowering (locking enabled), light grey free.

Cameras (``camera=``):
    ``follow`` (default): a free camera from the -y side that follows the smoothed
        body and zooms to fit it, looking slightly down at a floor and up at a
        ceiling (normal of the surface under the centre of mass); works on every
        terrain (:class:`FollowCamera`).
    ``track``: the model's camera that follows the centre of mass at a fixed offset.
    ``side``: the model's fixed camera at the start.

Backends: see :mod:`caterpillar_mj.gl` (EGL, else OSMesa in a child process).
Speed: shadows, reflections and multisampling are off. At 640x480 on 2 CPU cores
without a GPU (EGL on Mesa llvmpipe), 40-55 frames/s rendered and ~45 frames/s
written to a file, encoding included (measured on a shared, loaded machine).
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import math
import os
import pathlib
import subprocess
import sys
import tempfile
from typing import Iterable, Iterator, Sequence

import mujoco
import numpy as np

from . import gl, names
from .builder import build_model
from .config import Config, from_dict
from .control import callback
from .fileio import TMP_SUFFIX, atomic_write
from .control.legs import Grip
from .physics import ModelIndex
from .simulation import Trajectory
from .terrain import Terrain, parse_terrain

FOLLOW_CAMERA = "follow"
CAMERAS = (FOLLOW_CAMERA, names.TRACKING_CAMERA, names.SIDE_CAMERA)
DEFAULT_CAMERA = FOLLOW_CAMERA
MIN_SIZE_PX = 16
MAX_SIZE_PX = 4096
MAX_FPS = 240
VIDEO_SUFFIX = ".mp4"

# Cables: the resting tension at the stance command is ~40 mN (measured); 1 mN is well
# below it and well above the numerical noise of a slack, pull-only cable (exactly 0).
SLACK_TENSION_N = 1e-3
_RGBA_SLACK = (0.55, 0.55, 0.55, 1.0)
_RGB_CABLE_LOW = (1.0, 0.70, 0.70)
_RGB_CABLE_HIGH = (0.72, 0.0, 0.0)
_RGB_STRUT_LOW = (0.72, 0.82, 1.0)
_RGB_STRUT_HIGH = (0.05, 0.15, 0.75)
_RGBA_STRUT_PULLED = (1.0, 0.55, 0.0, 1.0)
_RGBA_FOOT = {Grip.LOCKED: (0.10, 0.75, 0.20, 1.0), Grip.LOWERING: (1.0, 0.72, 0.10, 1.0),
              Grip.LIFTING: (0.88, 0.88, 0.88, 1.0), Grip.LIFTED: (0.88, 0.88, 0.88, 1.0)}

# Scene decoration added to the render-only model (visual assets only: qpos, mocap and
# equality layouts are unchanged, checked against the trajectory).
_SKY_TEXTURE = "render_sky"
_GROUND_TEXTURE = "render_ground"
_GROUND_MATERIAL = "render_ground"
_GROUND_SQUARE_M = 5e-3          # checker squares of 5 mm: about one segment (4.45 mm)

# Follow camera.
_FOLLOW_FILL = 0.72              # fraction of the frame the body's extent may fill
_FOLLOW_ELEVATION_DEG = 12.0     # look down at a floor (up at a ceiling) by this much
_FOLLOW_SMOOTH_S = 1.0           # moving-average window of the look-at point
_FOLLOW_ZOOM_S = 6.0             # window of the zoom: about one stride (~6 s on flat ground)


class RenderError(ValueError):
    """Bad rendering input: camera, size, frame rate, output path or trajectory."""


# --- validation --------------------------------------------------------------------------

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


# --- colours (pure) -----------------------------------------------------------------------

def _ramp(low: Sequence[float], high: Sequence[float], frac: np.ndarray) -> np.ndarray:
    frac = np.clip(frac, 0.0, 1.0)[:, None]
    rgb = (1.0 - frac) * np.asarray(low) + frac * np.asarray(high)
    return np.concatenate([rgb, np.ones((rgb.shape[0], 1))], axis=1)


def cable_style(tension_n: np.ndarray, full_n: float) -> tuple[np.ndarray, np.ndarray]:
    """Colours and width factors of cables.

    Args:
        tension_n: cable tensions (N), any shape (k,).
        full_n: tension drawn in the deepest red (N).

    Returns:
        (rgba (k, 4), width factor (k,)): slack cables grey at half width; taut ones
        from pale to deep red, 0.8x to 1.6x width.
    """
    tension_n = np.asarray(tension_n, dtype=float)
    frac = tension_n / full_n
    rgba = _ramp(_RGB_CABLE_LOW, _RGB_CABLE_HIGH, frac)
    width = 0.8 + 0.8 * np.clip(frac, 0.0, 1.0)
    slack = tension_n < SLACK_TENSION_N
    rgba[slack] = _RGBA_SLACK
    width[slack] = 0.5
    return rgba, width


def strut_style(force_n: np.ndarray, nominal_n: float) -> np.ndarray:
    """Colours (k, 4) of struts from their forces (N, > 0 compression); deepest at 2 x nominal."""
    force_n = np.asarray(force_n, dtype=float)
    rgba = _ramp(_RGB_STRUT_LOW, _RGB_STRUT_HIGH, force_n / (2.0 * nominal_n))
    rgba[force_n < 0.0] = _RGBA_STRUT_PULLED
    return rgba


def foot_style(grip_state: np.ndarray) -> np.ndarray:
    """Colours (k, 4) of feet from their :class:`~caterpillar_mj.control.legs.Grip` states."""
    return np.array([_RGBA_FOOT[Grip(int(g))] for g in np.asarray(grip_state).ravel()])


# --- sampling ------------------------------------------------------------------------------

def frame_times_s(time_s: np.ndarray, fps: int) -> np.ndarray:
    """Times (s) shown by the frames of a trajectory recorded at ``time_s``: ``t0 + k / fps``."""
    time_s = np.asarray(time_s, dtype=float)
    span = float(time_s[-1] - time_s[0]) if time_s.size else 0.0
    n = max(1, int(math.floor(span * fps + 1e-6)))
    return float(time_s[0]) + np.arange(n) / fps if time_s.size else np.zeros(1)


@dataclasses.dataclass(frozen=True)
class _Sample:
    """Where time t falls in the recording: rows i0 <= i1, weight w of i1, discrete row."""
    i0: int
    i1: int
    w: float
    discrete: int

    @classmethod
    def at(cls, time_s: np.ndarray, t: float) -> "_Sample":
        last = len(time_s) - 1
        i0 = int(np.clip(np.searchsorted(time_s, t, side="right") - 1, 0, last))
        i1 = min(i0 + 1, last)
        dt = time_s[i1] - time_s[i0]
        w = float(np.clip((t - time_s[i0]) / dt, 0.0, 1.0)) if dt > 0 else 0.0
        return cls(i0, i1, w, i1 if w >= 1.0 else i0)

    def lerp(self, rows: np.ndarray) -> np.ndarray:
        return (1.0 - self.w) * rows[self.i0] + self.w * rows[self.i1]


def _moving_average(x: np.ndarray, window: int) -> np.ndarray:
    """Centred moving average along axis 0 with edge padding (same length)."""
    if window <= 1 or len(x) < 2:
        return x.astype(float)
    pad = window // 2
    padded = np.concatenate([np.repeat(x[:1], pad, 0), x, np.repeat(x[-1:], pad, 0)], 0)
    kernel = np.ones(2 * pad + 1) / (2 * pad + 1)
    return np.stack([np.convolve(padded[:, k], kernel, mode="valid") for k in range(x.shape[1])], 1)


def body_boxes_xz(model: mujoco.MjModel, index: ModelIndex, qpos: np.ndarray) -> np.ndarray:
    """Bounding boxes of the body (bar ends and feet) in world x-z, one per qpos row.

    Returns:
        (T, 4) array of (x_min, x_max, z_min, z_max) in metres.
    """
    data = mujoco.MjData(model)
    sites = np.concatenate([index.bar_top_site, index.bar_bottom_site, index.foot_site])
    boxes = np.empty((len(qpos), 4))
    for k, row in enumerate(qpos):
        data.qpos[:] = row
        mujoco.mj_kinematics(model, data)
        xz = data.site_xpos[sites][:, [0, 2]]
        boxes[k] = xz[:, 0].min(), xz[:, 0].max(), xz[:, 1].min(), xz[:, 1].max()
    return boxes


def _rolling_max(x: np.ndarray, window: int) -> np.ndarray:
    """Centred rolling maximum along axis 0 (same length)."""
    if window <= 1 or len(x) < 2:
        return x
    half = window // 2
    return np.array([x[max(0, k - half): k + half + 1].max(0) for k in range(len(x))])


class FollowCamera:
    """Free camera that follows the caterpillar along any terrain.

    It looks along +y (at the side of the planar body) at the centre of the body's
    bounding box, averaged over ``_FOLLOW_SMOOTH_S`` (the body lurches forward each
    step), from a distance at which the body's extent (its largest over
    ``_FOLLOW_ZOOM_S``, so that the zoom does not breathe with every stride) fills
    ``_FOLLOW_FILL`` of the frame. The surface normal under the centre of mass
    (``Terrain.project`` / ``frame_at``) sets the elevation: slightly down at a floor,
    level at a wall, slightly up at a ceiling. MuJoCo's free camera cannot roll, so
    inclines look inclined and gravity stays down.

    Args:
        time_s: sample times (s), (T,).
        boxes_xz: body bounding boxes per sample (m), (T, 4) from :func:`body_boxes_xz`.
        com_xz: centre of mass per sample (m), (T, 2).
        terrain: the surface.
        fovy_deg: vertical field of view of the free camera (degrees).
        aspect: frame width / height.
    """

    def __init__(self, time_s: np.ndarray, boxes_xz: np.ndarray, com_xz: np.ndarray,
                 terrain: Terrain, fovy_deg: float, aspect: float):
        t = np.asarray(time_s, dtype=float)
        dt = float(np.median(np.diff(t))) if len(t) > 1 else 1.0
        smooth = max(1, int(round(_FOLLOW_SMOOTH_S / dt)))
        zoom = max(1, int(round(_FOLLOW_ZOOM_S / dt)))
        boxes = np.asarray(boxes_xz, dtype=float)
        centre = _moving_average(np.stack([boxes[:, :2].mean(1), boxes[:, 2:].mean(1)], 1), smooth)
        extent = np.stack([boxes[:, 1] - boxes[:, 0], boxes[:, 3] - boxes[:, 2]], 1)
        extent = _moving_average(_rolling_max(extent, zoom), zoom)
        half = math.tan(math.radians(fovy_deg) / 2)
        self._distance = np.maximum(0.5 * extent[:, 1] / (_FOLLOW_FILL * half),
                                    0.5 * extent[:, 0] / (_FOLLOW_FILL * aspect * half))
        s, _, _ = terrain.project(_moving_average(np.asarray(com_xz, dtype=float), smooth))
        normal_z = np.array([terrain.frame_at(si)[2][1] for si in s])
        self._elevation = _moving_average(-_FOLLOW_ELEVATION_DEG * normal_z[:, None], smooth)[:, 0]
        self._t, self._centre = t, centre

    def at(self, time_s: float) -> mujoco.MjvCamera:
        """The camera at ``time_s`` (s)."""
        cam = mujoco.MjvCamera()
        cam.type = mujoco.mjtCamera.mjCAMERA_FREE
        interp = lambda y: float(np.interp(time_s, self._t, y))
        cam.lookat[:] = [interp(self._centre[:, 0]), 0.0, interp(self._centre[:, 1])]
        cam.distance = interp(self._distance)
        cam.azimuth = 90.0      # looking along +y, from the -y side
        cam.elevation = interp(self._elevation)
        return cam


# --- text overlay --------------------------------------------------------------------------

class _TextPainter:
    """Draws single lines of text into uint8 RGB frames (FreeType via matplotlib, no figure)."""

    def __init__(self, size_px: int):
        import matplotlib
        from matplotlib import ft2font

        path = pathlib.Path(matplotlib.get_data_path()) / "fonts" / "ttf" / "DejaVuSansMono.ttf"
        self._font = ft2font.FT2Font(str(path))
        self._font.set_size(size_px, 72)    # at 72 dpi, points are pixels
        self.size_px = size_px
        # Every line shares one baseline, whatever its letters.
        self._ascent_px = int(math.ceil(self._font.ascender * size_px / self._font.units_per_EM))
        self._cache: dict[str, tuple[np.ndarray, int]] = {}

    def _bitmap(self, text: str) -> tuple[np.ndarray, int]:
        """(coverage in [0, 1] (h, w), rows to skip above it to reach the shared baseline)."""
        if text not in self._cache:
            if len(self._cache) > 512:    # status lines change every frame
                self._cache.clear()
            self._font.set_text(text, 0.0)
            self._font.draw_glyphs_to_bitmap(antialiased=True)
            alpha = np.asarray(self._font.get_image(), dtype=np.float32) / 255.0
            descent = int(round(self._font.get_descent() / 64.0))
            self._cache[text] = (alpha, max(0, self._ascent_px - (alpha.shape[0] - descent)))
        return self._cache[text]

    def width(self, text: str) -> int:
        return self._bitmap(text)[0].shape[1]

    def draw(self, frame: np.ndarray, text: str, x: int, y: int,
             rgb: Sequence[float] = (1.0, 1.0, 1.0)) -> int:
        """Draw ``text`` in the line whose top is at pixel row y, from column x; returns the x after it."""
        alpha, skip = self._bitmap(text)
        y += skip
        h, w = alpha.shape
        y1, x1 = min(frame.shape[0], y + h), min(frame.shape[1], x + w)
        if y1 <= y or x1 <= x:
            return x + w
        a = alpha[: y1 - y, : x1 - x, None]
        region = frame[y:y1, x:x1].astype(np.float32)
        colour = np.asarray(rgb, dtype=np.float32) * 255.0
        frame[y:y1, x:x1] = (region * (1.0 - a) + colour * a + 0.5).astype(np.uint8)
        return x + w


def _shade(frame: np.ndarray, x0: int, y0: int, x1: int, y1: int, alpha: float = 0.55) -> None:
    """Darken a rectangle (text background)."""
    x0, y0 = max(0, x0), max(0, y0)
    x1, y1 = min(frame.shape[1], x1), min(frame.shape[0], y1)
    if x1 > x0 and y1 > y0:
        frame[y0:y1, x0:x1] = (frame[y0:y1, x0:x1] * (1.0 - alpha)).astype(np.uint8)


def _swatch(frame: np.ndarray, x: int, y: int, size: int, rgba: Sequence[float]) -> int:
    frame[y:y + size, x:x + size] = np.asarray(rgba[:3]) * 255.0
    return x + size


# --- the renderer -------------------------------------------------------------------------

def _decorate_scene(spec: mujoco.MjSpec) -> None:
    """Visual-only assets for video: a sky gradient and a checker on a ground plane."""
    T, B = mujoco.mjtTexture, mujoco.mjtBuiltin
    spec.add_texture(name=_SKY_TEXTURE, type=T.mjTEXTURE_SKYBOX, builtin=B.mjBUILTIN_GRADIENT,
                     rgb1=[0.60, 0.74, 0.88], rgb2=[0.97, 0.98, 1.0], width=64, height=384)
    spec.add_texture(name=_GROUND_TEXTURE, type=T.mjTEXTURE_2D, builtin=B.mjBUILTIN_CHECKER,
                     rgb1=[0.80, 0.78, 0.73], rgb2=[0.70, 0.68, 0.63], width=64, height=64)
    material = spec.add_material(name=_GROUND_MATERIAL, texuniform=True, reflectance=0.0,
                                 texrepeat=[1.0 / (2 * _GROUND_SQUARE_M)] * 2)
    material.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = _GROUND_TEXTURE
    # Only on the ground plane: neighbouring boxes of curved terrains overlap slightly, and
    # differently textured coplanar faces would flicker (z-fighting); plain faces do not.
    for geom in spec.geoms:
        if (geom.name.startswith(names.TERRAIN_PREFIX + "_")
                and geom.type == mujoco.mjtGeom.mjGEOM_PLANE):
            geom.material = _GROUND_MATERIAL
            geom.rgba = [1.0, 1.0, 1.0, 1.0]
    spec.visual.headlight.ambient = [0.35, 0.35, 0.35]
    spec.visual.headlight.diffuse = [0.55, 0.55, 0.55]


class TrajectoryRenderer:
    """Draws frames of one trajectory (needs a backend that works in this process).

    Args:
        trajectory: the recording to replay.
        options: size, camera and overlay (``fps`` is used by :meth:`frames`).

    Raises:
        RenderError: bad options, or a trajectory that does not fit its own model.
        gl.BackendError: no OpenGL backend works in this process.

    Use as a context manager, or call :meth:`close`. Robot parts are in geom group 1
    (bars, legs) and 0 (feet, terrain); cables and struts are tendons of group 0.
    """

    def __init__(self, trajectory: Trajectory, options: VideoOptions = VideoOptions()):
        backend = announced_backend()
        if not backend.in_process:
            raise gl.BackendError(
                f"this process cannot render ({backend.replaced} failed); set "
                f"MUJOCO_GL={backend.name} before importing caterpillar_mj, or use "
                f"render_trajectory_to_file (it renders in a subprocess)")
        self.trajectory, self.options = trajectory, options
        try:
            self.config = from_dict(trajectory.config)
            self.terrain = parse_terrain(trajectory.terrain)
        except ValueError as exc:
            raise RenderError(f"trajectory: {exc}") from None
        model = build_model(self.config, self.terrain, spec_hook=_decorate_scene)
        self._check_layout(model, trajectory)
        # Speed (MUJOCO_NOTES.md): no multisampling, no shadows; framebuffer big enough.
        model.vis.quality.offsamples = 0
        model.vis.global_.offwidth = max(model.vis.global_.offwidth, options.width)
        model.vis.global_.offheight = max(model.vis.global_.offheight, options.height)
        self.model, self.data = model, mujoco.MjData(model)
        self.index = ModelIndex.from_model(model)
        self._foot_geom = np.array([mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, names.foot(j))
                                    for j in range(self.index.n_segments + 1)])
        # Drawn 1.5x the model's width: 0.12 mm cables are ~2 px wide in a 640 px frame.
        self._cable_width = 1.5 * model.tendon_width[self.index.cable_tendon]
        model.tendon_width[self.index.strut_tendon] *= 1.5
        cab, g = self.config.cable, self.config.geometry
        # Deepest red: a fully shrunk cable held at the stance length,
        # K_max (s0 - L0_min) = 50 N/m x (4.45 - 2.2) mm = 0.11 N with the defaults.
        self._full_tension_n = cab.stiffness_shrunk_n_m * max(
            g.strut_length_m - cab.rest_length_shrunk_m, 1e-4)
        self._strut_nominal_n = self.config.strut.force_n
        self._follow = None
        if options.camera == FOLLOW_CAMERA:
            self._follow = FollowCamera(
                trajectory.time_s, body_boxes_xz(model, self.index, np.asarray(trajectory.qpos)),
                trajectory.com_xz_m, self.terrain, fovy_deg=model.vis.global_.fovy,
                aspect=options.width / options.height)
        self._renderer = mujoco.Renderer(model, options.height, options.width)
        flags = self._renderer.scene.flags
        flags[mujoco.mjtRndFlag.mjRND_SHADOW] = False
        flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = False
        flags[mujoco.mjtRndFlag.mjRND_SKYBOX] = True
        #: Visualisation options of every frame (e.g. ``geomgroup`` / ``tendongroup`` to hide parts).
        self.scene_option = mujoco.MjvOption()
        self._text = _TextPainter(max(10, round(options.height / 30))) if options.overlay else None

    @staticmethod
    def _check_layout(model: mujoco.MjModel, trajectory: Trajectory) -> None:
        if len(trajectory.time_s) == 0:
            raise RenderError("trajectory: no samples")
        for field, have, want in (("qpos", np.shape(trajectory.qpos)[1:], (model.nq,)),
                                  ("mocap_pos", np.shape(trajectory.mocap_pos)[1:], (model.nmocap, 3)),
                                  ("eq_active", np.shape(trajectory.eq_active)[1:], (model.neq,))):
            if tuple(have) != want:
                raise RenderError(f"trajectory: {field} rows have shape {tuple(have)}, but its model "
                                  f"needs {want} (config or terrain changed?)")

    # --- lifecycle ---
    def close(self) -> None:
        """Free the OpenGL context (explicitly: OSMesa complains if left to exit)."""
        renderer, self._renderer = getattr(self, "_renderer", None), None
        if renderer is not None:
            renderer.close()

    def __enter__(self) -> "TrajectoryRenderer":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # --- frames ---
    def frame_times_s(self) -> np.ndarray:
        """Times (s) of the frames at ``options.fps``."""
        return frame_times_s(self.trajectory.time_s, self.options.fps)

    def frames(self) -> Iterator[np.ndarray]:
        """Every frame, (height, width, 3) uint8, in order."""
        for t in self.frame_times_s():
            yield self.render_at(float(t))

    def render_at(self, time_s: float) -> np.ndarray:
        """The frame showing trajectory time ``time_s`` (s): (height, width, 3) uint8."""
        if self._renderer is None:
            raise RuntimeError("renderer is closed")
        tr, m, d, ix = self.trajectory, self.model, self.data, self.index
        at = _Sample.at(np.asarray(tr.time_s, dtype=float), time_s)
        d.qpos[:] = at.lerp(tr.qpos)
        d.qvel[:] = 0.0
        d.mocap_pos[:] = tr.mocap_pos[at.discrete]
        d.eq_active[:] = tr.eq_active[at.discrete]
        d.time = time_s
        with callback.suspended():
            mujoco.mj_forward(m, d)

        rgba, width = cable_style(at.lerp(tr.cable_tension_n), self._full_tension_n)
        m.tendon_rgba[ix.cable_tendon] = rgba
        m.tendon_width[ix.cable_tendon] = self._cable_width * width
        m.tendon_rgba[ix.strut_tendon] = strut_style(at.lerp(tr.strut_force_n), self._strut_nominal_n)
        m.geom_rgba[self._foot_geom] = foot_style(tr.grip_state[at.discrete])

        camera = self._follow.at(time_s) if self._follow is not None else self.options.camera
        self._renderer.update_scene(d, camera=camera, scene_option=self.scene_option)
        frame = self._renderer.render()
        if self._text is not None:
            self._overlay(frame, time_s, int(tr.stride[at.discrete]))
        return frame

    def _overlay(self, frame: np.ndarray, time_s: float, stride: int) -> None:
        text, px = self._text, self._text.size_px
        pad = max(2, px // 3)
        line_h = px + pad
        status = f"t = {time_s:.2f} s" + (f"   stride {stride}" if stride >= 0 else "")
        lines = [status, self.trajectory.terrain]
        _shade(frame, 0, 0, max(text.width(s) for s in lines) + 2 * pad, len(lines) * line_h + pad)
        for k, line in enumerate(lines):
            text.draw(frame, line, pad, pad + k * line_h)
        self._legend(frame, pad, line_h)

    def _legend(self, frame: np.ndarray, pad: int, line_h: int) -> None:
        """Bottom-left key of the element colours."""
        text, px = self._text, self._text.size_px
        sw, gap = max(6, px * 2 // 3), max(4, px // 2)
        taut = _ramp(_RGB_CABLE_LOW, _RGB_CABLE_HIGH, np.array([0.25, 1.0]))
        items = [("cable", [_RGBA_SLACK, taut[0], taut[1]], "slack..taut"),
                 ("strut", [_ramp(_RGB_STRUT_LOW, _RGB_STRUT_HIGH, np.array([0.5]))[0]], "push"),
                 ("foot", [_RGBA_FOOT[Grip.LOCKED]], "locked"),
                 ("", [_RGBA_FOOT[Grip.LOWERING]], "lowering"),
                 ("", [_RGBA_FOOT[Grip.LIFTED]], "free")]
        y = frame.shape[0] - line_h
        widths = [(text.width(label) + gap // 2 if label else 0) + len(colours) * (sw + 1)
                  + gap // 2 + text.width(meaning) + gap for label, colours, meaning in items]
        fits = int(np.searchsorted(np.cumsum(widths) + pad, frame.shape[1], side="right"))
        if fits == 0:
            return
        _shade(frame, 0, y - pad, pad + sum(widths[:fits]), frame.shape[0])
        x = pad
        for label, colours, meaning in items[:fits]:      # narrow frames: what fits
            if label:
                x = text.draw(frame, label, x, y) + gap // 2
            for c in colours:
                x = _swatch(frame, x, y + max(0, (px - sw) // 2), sw, c) + 1
            x = text.draw(frame, meaning, x + gap // 2, y, rgb=(0.85, 0.85, 0.85)) + gap


@functools.cache
def announced_backend() -> gl.Backend:
    """The OpenGL backend (:func:`gl.render_backend`), printed once per process to stderr."""
    backend = gl.render_backend()
    print(f"caterpillar-mj render: {backend.describe()}", file=sys.stderr)
    return backend


def render_frames(trajectory: Trajectory, width: int = 640, height: int = 480, fps: int = 30,
                  camera: str = DEFAULT_CAMERA, overlay: bool = True) -> list[np.ndarray]:
    """All frames of ``trajectory`` in memory, each (height, width, 3) uint8.

    Args:
        trajectory: the recording.
        width, height: frame size (pixels, even).
        fps: frames per second of trajectory time.
        camera: one of :data:`CAMERAS`.
        overlay: draw time, stride, terrain and legend.
    """
    options = VideoOptions(width, height, fps, camera, overlay)
    with TrajectoryRenderer(trajectory, options) as renderer:
        return list(renderer.frames())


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


# --- command line ------------------------------------------------------------------------

def cli_render(args: argparse.Namespace, config: Config) -> int:
    """``caterpillar-mj render``: simulate (or load) a trajectory and write its video.

    Every argument, the output path and the OpenGL backend are checked before anything
    is simulated. ``args``: terrain, duration, seed, trajectory (.npz or None), out,
    width, height, fps, camera.

    Returns:
        0 on success, 1 if the simulation failed (the video of its partial trajectory is
        still written).
    """
    from .simulation import Simulation

    options = VideoOptions(args.width, args.height, args.fps, args.camera)
    out = validate_video_path(args.out)
    trajectory = load_trajectory(args.trajectory) if args.trajectory is not None else None
    if trajectory is None:
        parse_terrain(args.terrain)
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


if __name__ == "__main__":
    sys.exit(main())
