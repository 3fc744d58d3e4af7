"""Terrains: a planar surface curve in the x-z plane, its MuJoCo geoms and its geometry.

A terrain is a chain of straight pieces and circular arcs, parametrised by arc
length ``s`` (metres). The caterpillar always starts on a straight run-up and
travels along the tangent; its body lies on the side of the surface normal,
which is the tangent turned +90 degrees in the (x, z) plane. On the ceiling
(``upside_down``) the tangent points to -x, so the normal points down.

Terrain strings: ``flat``, ``incline:angle_deg=30``, ``vertical``,
``curved:radius_m=0.02``, ``upside_down``, or the path of a YAML file holding
``{name: ..., params: {...}}``.
"""

from __future__ import annotations

import dataclasses
import math
import pathlib
from typing import Any, Mapping

import numpy as np


class TerrainError(ValueError):
    """A terrain name or parameter is not valid."""

    def __init__(self, field: str, message: str):
        self.field = field
        super().__init__(f"{field}: {message}")


@dataclasses.dataclass(frozen=True)
class Piece:
    """A straight piece (``curvature_1_m == 0``) or a circular arc of the surface.

    Attributes:
        start_xz: start point (m).
        start_angle_rad: tangent angle at the start, CCW from +x in the (x, z) plane.
        length_m: arc length of the piece.
        curvature_1_m: signed curvature (1/m); > 0 turns the tangent CCW.
    """
    start_xz: tuple[float, float]
    start_angle_rad: float
    length_m: float
    curvature_1_m: float = 0.0

    def point(self, ds: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Points and tangent angles at arc lengths ``ds`` from the start."""
        ds = np.asarray(ds, dtype=float)
        a0, k = self.start_angle_rad, self.curvature_1_m
        x0, z0 = self.start_xz
        if k == 0.0:
            return (np.stack([x0 + ds * math.cos(a0), z0 + ds * math.sin(a0)], -1),
                    np.full_like(ds, a0))
        ang = a0 + k * ds
        x = x0 + (np.sin(ang) - math.sin(a0)) / k
        z = z0 - (np.cos(ang) - math.cos(a0)) / k
        return np.stack([x, z], -1), ang

    def end(self) -> tuple[tuple[float, float], float]:
        p, a = self.point(np.array([self.length_m]))
        return (float(p[0, 0]), float(p[0, 1])), float(a[0])


def _chain(start_xz, start_angle, spec: list[tuple[float, float]]) -> tuple[Piece, ...]:
    """Pieces from ``(length_m, curvature_1_m)`` pairs, each starting where the last ended."""
    pieces, p, a = [], start_xz, start_angle
    for length, k in spec:
        piece = Piece((float(p[0]), float(p[1])), float(a), float(length), float(k))
        pieces.append(piece)
        p, a = piece.end()
    return tuple(pieces)


@dataclasses.dataclass(frozen=True)
class Terrain:
    """A surface the caterpillar crawls on.

    Attributes:
        name: terrain kind (``flat``, ``incline``, ...).
        params: the parameters it was made with (for reports).
        pieces: the surface, as a chain of pieces.
        start_s_m: arc length where the tail (bar_0) starts.
        thickness_m: thickness of the terrain geoms behind the surface.
        infinite_plane: use a MuJoCo plane instead of boxes (flat only).
    """
    name: str
    params: Mapping[str, float]
    pieces: tuple[Piece, ...]
    start_s_m: float
    thickness_m: float = 2.0e-3
    infinite_plane: bool = False

    @property
    def label(self) -> str:
        """Canonical terrain string, e.g. ``incline:angle_deg=30``."""
        if not self.params:
            return self.name
        return self.name + ":" + ",".join(f"{k}={v:g}" for k, v in self.params.items())

    @property
    def length_m(self) -> float:
        return sum(p.length_m for p in self.pieces)

    def sample(self, spacing_m: float = 5e-5) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Dense samples of the surface: (s [m], points (n, 2) [m], tangent angles [rad])."""
        s_all, p_all, a_all, s0 = [], [], [], 0.0
        for piece in self.pieces:
            n = max(2, int(math.ceil(piece.length_m / spacing_m)) + 1)
            ds = np.linspace(0.0, piece.length_m, n)
            p, a = piece.point(ds)
            s_all.append(s0 + ds)
            p_all.append(p)
            a_all.append(a)
            s0 += piece.length_m
        return np.concatenate(s_all), np.concatenate(p_all), np.concatenate(a_all)

    def frame_at(self, s_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Point (m), unit tangent and unit normal of the surface at arc length ``s_m``."""
        s_m = float(np.clip(s_m, 0.0, self.length_m))
        start = 0.0
        for piece in self.pieces:
            if s_m <= start + piece.length_m or piece is self.pieces[-1]:
                p, a = piece.point(np.array([s_m - start]))
                a = float(a[0])
                t = np.array([math.cos(a), math.sin(a)])
                return p[0], t, np.array([-t[1], t[0]])
            start += piece.length_m
        raise AssertionError("unreachable")

    def project(self, points_xz: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Nearest surface points of ``points_xz`` (n, 2).

        Returns:
            (arc lengths s [m] (n,), surface points (n, 2) [m], signed normal distances (n,) [m]:
            > 0 on the body's side of the surface).
        """
        pts = np.atleast_2d(np.asarray(points_xz, dtype=float))
        s, samples, ang = self._samples()
        d2 = ((pts[:, None, :] - samples[None, :, :]) ** 2).sum(-1)
        idx = d2.argmin(1)
        normal = np.stack([-np.sin(ang[idx]), np.cos(ang[idx])], -1)
        # Refine along the local tangent so that s is continuous between samples.
        tangent = np.stack([np.cos(ang[idx]), np.sin(ang[idx])], -1)
        along = ((pts - samples[idx]) * tangent).sum(-1)
        along = np.clip(along, -5e-5, 5e-5)
        surface = samples[idx] + along[:, None] * tangent
        dist = ((pts - surface) * normal).sum(-1)
        return s[idx] + along, surface, dist

    def _samples(self):
        cache = self.__dict__.get("_sample_cache")
        if cache is None:
            cache = self.sample()
            object.__setattr__(self, "_sample_cache", cache)
        return cache

    def box_geoms(self, max_box_length_m: float = 1.0e-3) -> list[tuple[np.ndarray, float, float]]:
        """Boxes approximating the surface: (centre xz [m], tangent angle [rad], half length [m]).

        Each box has its face on the surface and its body behind it (away from the normal).
        Arcs are split into boxes no longer than ``max_box_length_m``.
        """
        boxes = []
        for piece in self.pieces:
            n = 1 if piece.curvature_1_m == 0.0 else max(
                1, int(math.ceil(piece.length_m / max_box_length_m)))
            edges = np.linspace(0.0, piece.length_m, n + 1)
            p, a = piece.point(edges)
            for k in range(n):
                mid = 0.5 * (p[k] + p[k + 1])
                chord = p[k + 1] - p[k]
                angle = math.atan2(chord[1], chord[0])
                half = 0.5 * float(np.hypot(*chord))
                normal = np.array([-math.sin(angle), math.cos(angle)])
                # Overlap neighbours slightly on curves so that no crack opens between boxes.
                extra = 0.0 if piece.curvature_1_m == 0.0 else 0.5 * self.thickness_m * abs(
                    piece.curvature_1_m) * half + 1e-5
                boxes.append((mid - normal * self.thickness_m / 2, angle, half + extra))
        return boxes


def _float_param(params: Mapping[str, Any], name: str, default: float, lo: float, hi: float,
                 terrain: str) -> float:
    value = params.get(name, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise TerrainError(f"{terrain}.{name}", f"expected a number, got {value!r}")
    if not lo <= value <= hi:
        raise TerrainError(f"{terrain}.{name}", f"{value!r} is outside the allowed range [{lo:g}, {hi:g}]")
    return float(value)


RUN_UP_M = 0.08          # straight run-up: the 8-segment body is ~40 mm long
TERRAIN_LENGTH_M = 0.4   # enough for several minutes of crawling at ~2 mm/s


def flat(**params) -> Terrain:
    """Horizontal ground at z = 0."""
    _no_params("flat", params, ())
    return Terrain("flat", {}, _chain((-0.05, 0.0), 0.0, [(TERRAIN_LENGTH_M, 0.0)]),
                   start_s_m=0.05, infinite_plane=True)


def incline(**params) -> Terrain:
    """A flat run-up, a rounded transition of radius ``radius_m`` and a slope of ``angle_deg``."""
    _no_params("incline", params, ("angle_deg", "radius_m", "run_up_m"))
    angle = math.radians(_float_param(params, "angle_deg", 30.0, 0.0, 90.0, "incline"))
    radius = _float_param(params, "radius_m", 0.01, 0.002, 1.0, "incline")
    run_up = _float_param(params, "run_up_m", RUN_UP_M, 0.05, 1.0, "incline")
    spec = [(run_up, 0.0)]
    if angle > 0:
        spec.append((radius * angle, 1.0 / radius))
    spec.append((TERRAIN_LENGTH_M, 0.0))
    return Terrain("incline", {"angle_deg": math.degrees(angle), "radius_m": radius},
                   _chain((0.0, 0.0), 0.0, spec), start_s_m=0.01)


def vertical(**params) -> Terrain:
    """A flat run-up turning up into a vertical wall (incline of 90 degrees)."""
    _no_params("vertical", params, ("radius_m",))
    radius = _float_param(params, "radius_m", 0.01, 0.002, 1.0, "vertical")
    t = incline(angle_deg=90.0, radius_m=radius)
    return dataclasses.replace(t, name="vertical", params={"radius_m": radius})


def curved(**params) -> Terrain:
    """A flat run-up, then a convex and a concave arc of ``radius_m`` turning by ``angle_deg``."""
    _no_params("curved", params, ("radius_m", "angle_deg"))
    radius = _float_param(params, "radius_m", 0.03, 0.005, 1.0, "curved")
    angle = math.radians(_float_param(params, "angle_deg", 30.0, 1.0, 90.0, "curved"))
    spec = [(RUN_UP_M, 0.0), (radius * angle, 1.0 / radius), (2 * radius * angle, -1.0 / radius),
            (radius * angle, 1.0 / radius), (TERRAIN_LENGTH_M, 0.0)]
    return Terrain("curved", {"radius_m": radius, "angle_deg": math.degrees(angle)},
                   _chain((0.0, 0.0), 0.0, spec), start_s_m=0.01)


def upside_down(**params) -> Terrain:
    """The underside of a horizontal ceiling at z = 0 (gravity unchanged): tangent -x, normal -z."""
    _no_params("upside_down", params, ())
    return Terrain("upside_down", {}, _chain((0.05, 0.0), math.pi, [(TERRAIN_LENGTH_M, 0.0)]),
                   start_s_m=0.05)


TERRAINS = {"flat": flat, "incline": incline, "vertical": vertical, "curved": curved,
            "upside_down": upside_down}


def _no_params(name: str, params: Mapping[str, Any], allowed: tuple[str, ...]) -> None:
    for key in params:
        if key not in allowed:
            hint = ", ".join(allowed) if allowed else "none"
            raise TerrainError(f"{name}.{key}", f"unknown parameter; allowed: {hint}")


def parse_terrain(spec: "str | Terrain | Mapping[str, Any]") -> Terrain:
    """Turn ``name:key=value,...``, a YAML file path or a mapping into a :class:`Terrain`.

    Raises:
        TerrainError: unknown name, unknown parameter, or a value out of range.
    """
    if isinstance(spec, Terrain):
        return spec
    if isinstance(spec, Mapping):
        name, params = spec.get("name"), dict(spec.get("params") or {})
    elif isinstance(spec, str):
        text = spec.strip()
        if text.endswith((".yaml", ".yml")) or pathlib.Path(text).is_file():
            return parse_terrain(_read_terrain_file(pathlib.Path(text)))
        name, _, rest = text.partition(":")
        params = {}
        for item in filter(None, (p.strip() for p in rest.split(","))):
            key, eq, value = item.partition("=")
            if not eq:
                raise TerrainError(f"{name}.{item}", "expected key=value")
            try:
                params[key.strip()] = float(value)
            except ValueError:
                raise TerrainError(f"{name}.{key.strip()}", f"expected a number, got {value!r}") from None
    else:
        raise TerrainError("terrain", f"expected a terrain string, got {spec!r}")
    if name not in TERRAINS:
        raise TerrainError("terrain", f"unknown terrain {name!r}; allowed: {', '.join(TERRAINS)}")
    return TERRAINS[name](**params)


def _read_terrain_file(path: pathlib.Path) -> Mapping[str, Any]:
    import yaml  # local import: only config-like files are read here

    try:
        data = yaml.safe_load(path.read_text())
    except (OSError, UnicodeDecodeError) as exc:
        raise TerrainError("terrain", f"cannot read {path}: {exc}") from None
    except yaml.YAMLError:
        raise TerrainError("terrain", f"invalid YAML in {path}") from None
    if not isinstance(data, Mapping) or "name" not in data:
        raise TerrainError("terrain", f"{path} must hold a mapping with 'name' and optional 'params'")
    return data
