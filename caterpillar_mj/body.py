"""The body plan: the layout every part of the package reads of a body.

A :class:`BodyPlan` says how many segments a body has, which cables each segment carries and on
which side, about which axes its segments bend, and which bars carry a leg. The names
(:mod:`caterpillar_mj.names`), the builder, the model index
(:class:`caterpillar_mj.views.ModelIndex`), the low level and the suite's action and observation
specs read the layout from it; a new body is a new plan (and the builder's geometry for it).

Index conventions: segment ``i`` (1..N) joins bar ``i - 1`` to bar ``i``; bar 0 is the
tail. Every cable array of the package is segment-major: the cables of segment 1 in
``cable_sides`` order, then segment 2's, ...
"""

from __future__ import annotations

import dataclasses

import numpy as np

from . import names


@dataclasses.dataclass(frozen=True)
class BodyPlan:
    """The layout of a body.

    Attributes:
        n_segments: N, segments (N + 1 bars).
        legs: (N+1,) bools, bar j carries leg j.
        cable_sides: the cables of every segment, by side (the planar body: ``top`` and
            ``bottom``, thesis C_i1 and C_i2).
        bend_axes: unit axes (body frame) about which each segment's joints turn (the
            planar body: +y, pitch).
    """
    n_segments: int
    legs: tuple[bool, ...]
    cable_sides: tuple[str, ...] = names.CABLE_SIDES
    bend_axes: tuple[tuple[float, float, float], ...] = ((0.0, 1.0, 0.0),)

    def __post_init__(self):
        if len(self.legs) != self.n_segments + 1:
            raise ValueError(f"legs: expected {self.n_segments + 1} bars, got {len(self.legs)}")

    @classmethod
    def from_config(cls, config) -> "BodyPlan":
        """The plan of ``config`` (``geometry.n_segments``, ``legs.layout``)."""
        n = config.geometry.n_segments
        legged = set(config.legs.bars_with_legs(n))
        return cls(n, tuple(j in legged for j in range(n + 1)))

    @property
    def n_bars(self) -> int:
        return self.n_segments + 1

    @property
    def has_leg(self) -> np.ndarray:
        """(N+1,) bool: bar j carries a leg."""
        return np.array(self.legs, dtype=bool)

    @property
    def legged_bars(self) -> tuple[int, ...]:
        """The bars (0..N) that carry a leg."""
        return tuple(j for j, leg in enumerate(self.legs) if leg)

    def cables(self) -> list[tuple[int, str]]:
        """(segment, side) of every cable, in the order of every cable array."""
        return [(i, side) for i in range(1, self.n_segments + 1) for side in self.cable_sides]

    def cable_names(self) -> list[str]:
        """The MJCF names of every cable, in that order."""
        return [names.cable(i, side) for i, side in self.cables()]
