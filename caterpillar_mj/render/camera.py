"""Cameras: the names of :data:`CAMERAS` and the ``follow`` camera that keeps the body in view."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from .. import names
from ..views import ModelIndex
from ..terrain import Terrain


FOLLOW_CAMERA = "follow"
CAMERAS = (FOLLOW_CAMERA, names.TRACKING_CAMERA, names.SIDE_CAMERA)
DEFAULT_CAMERA = FOLLOW_CAMERA
# Follow camera.
_FOLLOW_FILL = 0.72              # fraction of the frame the body's extent may fill
_FOLLOW_ELEVATION_DEG = 12.0     # look down at a floor (up at a ceiling) by this much
_FOLLOW_SMOOTH_S = 1.0           # moving-average window of the look-at point
_FOLLOW_ZOOM_S = 6.0             # window of the zoom: about one stride (~6 s on flat ground)


def _moving_average(x: np.ndarray, window: int) -> np.ndarray:
    """Centred moving average along axis 0 with edge padding (same length)."""
    if window <= 1 or len(x) < 2:
        return x.astype(float)
    pad = window // 2
    padded = np.concatenate([np.repeat(x[:1], pad, 0), x, np.repeat(x[-1:], pad, 0)], 0)
    kernel = np.ones(2 * pad + 1) / (2 * pad + 1)
    return np.stack([np.convolve(padded[:, k], kernel, mode="valid") for k in range(x.shape[1])], 1)


def body_boxes_xz(model: mujoco.MjModel, index: ModelIndex, qpos: np.ndarray) -> np.ndarray:
    """Bounding boxes of the body (bar ends and feet) in world x-z, one per qpos row: (T, 4)
    rows of (x_min, x_max, z_min, z_max) in metres."""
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

    It looks along +y (at the side of the planar body) at the centre of the body's bounding box,
    averaged over ``_FOLLOW_SMOOTH_S`` (the body lurches forward each step), from a distance at
    which the body's extent (its largest over ``_FOLLOW_ZOOM_S``, so that the zoom does not breathe
    with every stride) fills ``_FOLLOW_FILL`` of the frame. The surface normal under the centre of
    mass (``Terrain.project`` / ``frame_at``) sets the elevation: slightly down at a floor, level at
    a wall, slightly up at a ceiling. MuJoCo's free camera cannot roll, so inclines look inclined
    and gravity stays down.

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
