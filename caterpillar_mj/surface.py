"""What the simulation needs of a surface (:class:`Surface`), and fast projection onto it.

:class:`Surface` is the seam between the simulation and the ground it crawls on: the core
screens and pins grips through it, the builder adds its geoms, the suite measures the body
along it. :class:`caterpillar_mj.terrain.Terrain` (a chain of lines and arcs in the x-z
plane) implements it; a new surface is a new class with these methods.

:meth:`caterpillar_mj.Terrain.project` is vectorised numpy: right for many points, but for the
ten points an observation projects every control period (centre of mass and bar midpoints)
its cost is numpy's per-call overhead, repeated for every piece. :class:`SurfaceProjector`
does the same exact line / arc geometry with ``math`` on floats; a test checks that both
give the same arc lengths, points and distances (to 1e-15 m).
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING, Mapping, Protocol

import numpy as np

if TYPE_CHECKING:
    from .terrain import Terrain

_TWO_PI = 2.0 * math.pi


@dataclasses.dataclass(frozen=True)
class SurfaceGeom:
    """One MuJoCo geom of a surface, in the world frame: ``kind`` ``plane`` (collides with
    the feet) or ``box`` (collides with the feet and the bars); ``pos`` (m), ``quat``
    (w, x, y, z), ``size`` (m, MuJoCo's half sizes)."""
    kind: str
    pos: tuple[float, float, float]
    quat: tuple[float, float, float, float]
    size: tuple[float, float, float]


class Surface(Protocol):
    """What the simulation needs of a surface (lengths in m; points and directions in the
    world's x-z plane, (k, 2), for today's planar bodies).

    Attributes:
        name: the surface kind. params: its parameters. label: its canonical string.
        start_s_m: surface coordinate (arc length) where the tail starts.
    """

    name: str
    params: Mapping[str, float]
    start_s_m: float

    @property
    def label(self) -> str: ...

    def check_fits(self, body_length_m: float) -> None:
        """Raise a ``FieldError`` if a body of this length cannot start on the surface."""

    def project(self, points_xz: np.ndarray, solid_only: bool = False
                ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Nearest surface points: (surface coordinates s (k,), points (k, 2), signed
        heights (k,), > 0 on the body's side); ``solid_only``: only where a foot can grip."""

    def frames_at(self, s_m: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The frame at surface coordinates ``s_m`` (k,): points (k, 2), unit tangents
        (k, 2) (the direction of travel) and unit normals (k, 2) (toward the body)."""

    def pin_normals(self, s_m: np.ndarray, edge_span_m: np.ndarray,
                    normals: np.ndarray | None = None) -> np.ndarray:
        """The edge query of a grip: directions (k, 2) along which feet gripping at ``s_m``
        are pinned off the surface (the mean normal over ``edge_span_m`` at a convex edge)."""

    def geoms(self) -> list[SurfaceGeom]:
        """The geoms the builder adds for the surface."""


class SurfaceProjector:
    """Exact projection onto ``terrain``'s pieces (lines and arcs), one point at a time. Past both
    ends of the modelled surface the first / last straight piece continues, as in
    :meth:`Terrain.project`."""

    def __init__(self, terrain: "Terrain"):
        self._terrain = terrain
        self._pieces = []
        start, last = 0.0, len(terrain.pieces) - 1
        for k, p in enumerate(terrain.pieces):
            a0, kappa = p.start_angle_rad, p.curvature_1_m
            lo = -math.inf if k == 0 else 0.0
            hi = math.inf if k == last else p.length_m
            self._pieces.append((p.start_xz[0], p.start_xz[1], a0, math.cos(a0), math.sin(a0),
                                 kappa, p.length_m, start, lo, hi))
            start += p.length_m

    def project_one(self, x: float, z: float, pieces=None) -> tuple[float, float, float, float]:
        """(arc length s [m], signed distance [m] (> 0 on the body's side), tangent angle
        [rad, CCW from +x], curvature [1/m]) of the nearest surface point of (x, z), searched
        among ``pieces`` (indices; default all)."""
        best = None
        table = self._pieces if pieces is None else [self._pieces[k] for k in pieces]
        for x0, z0, a0, c0, s0, k, length, start, lo, hi in table:
            rx, rz = x - x0, z - z0
            if k == 0.0:
                ds = min(max(rx * c0 + rz * s0, lo), hi)
                px, pz, a = x0 + ds * c0, z0 + ds * s0, a0
            else:
                sign = -math.copysign(1.0, k)
                ux, uz = sign * (rx + s0 / k), sign * (rz - c0 / k)
                turned = math.atan2(-ux, uz)
                mid = 0.5 * k * length
                turn = mid + (turned - a0 - mid + math.pi) % _TWO_PI - math.pi
                ds = min(max(turn / k, 0.0), length)
                a = a0 + k * ds
                px = x0 + (math.sin(a) - s0) / k
                pz = z0 - (math.cos(a) - c0) / k
            d2 = (x - px) ** 2 + (z - pz) ** 2
            if best is None or d2 < best[0]:
                best = (d2, start + ds, px, pz, a, k, ds, length)
        _, s, px, pz, a, k, ds, length = best
        height = (x - px) * -math.sin(a) + (z - pz) * math.cos(a)
        curvature = k if 0.0 <= ds <= length else 0.0
        return s, height, a, curvature

    def project(self, points_xz: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                      np.ndarray]:
        """:meth:`project_one` for each row of ``points_xz`` (n, 2): arrays (n,) of arc
        length (m), signed distance (m), tangent angle (rad) and curvature (1/m)."""
        points = np.asarray(points_xz, dtype=float)
        mask = self._terrain.candidate_mask(points)   # exact pruning on long terrains
        rows = [self.project_one(x, z, None if mask is None else np.flatnonzero(mask[i]))
                for i, (x, z) in enumerate(points.tolist())]
        return tuple(np.array(col) for col in zip(*rows))
