"""Level 2, whole-body terrain fitting: every stance segment at once, from the grip normals
and the bars' orientation sensors (docs/terrains.md, "The controller": the thesis's Mode I,
7.3.2, never learns the terrain's shape and stalls at a sharp concave corner).

At each touchdown the wanted pitch p_j + e_j of each bar is that of the surface normal n_j
where its foot grips (the thesis's criterion: the bar perpendicular to the surface; its
pitch p_j from the ``bar_j_zaxis`` framezaxis sensors), a bar whose foot does not grip
taking its neighbours' (interpolated). The wanted pitches are spread so that no segment
bends by more than ``fitting.max_bend_deg`` (a backward pass from the head, then a forward
pass: a wall met by the head makes the bars behind it rear up in steps), and every segment
in stance (not commanded by level 1, both legs locked) gets the single-segment commands
(Appendix B) for its wanted bend theta_i = p'_i - p'_(i-1).

The fitting engages only while the gripping feet's normals differ by more than
``fitting.trigger_deg``; on flat ground (and wherever the body lies on one plane) Mode I of
the thesis runs unchanged, so the thesis crawl is bit for bit the same.
"""

from __future__ import annotations

import math

import numpy as np

from .. import geometry, laws
from .legs import Grip


def wanted_bends_rad(bar_axis_xz: np.ndarray, grip_normal_xz: np.ndarray, locked: np.ndarray,
                     max_bend_rad: float) -> np.ndarray:
    """Bending angle theta (rad, > 0: top cable longer) wanted for each segment, (N,).

    Args:
        bar_axis_xz: (N+1, 2) bar axes (bottom to top) in the world x-z plane.
        grip_normal_xz: (N+1, 2) surface normals at the grips (world x, z).
        locked: (N+1,) which feet grip (the others take their neighbours' wanted pitch).
        max_bend_rad: largest |theta| of a segment after the spread.
    """
    pitch = np.arctan2(bar_axis_xz[:, 0], bar_axis_xz[:, 1])      # about +y, 0 = upright
    target = np.arctan2(grip_normal_xz[:, 0], grip_normal_xz[:, 1])
    error = (target - pitch + math.pi) % (2 * math.pi) - math.pi
    # A bar whose foot does not grip has no surface to fit: it takes the wanted pitch of its
    # gripping neighbours (interpolated; the nearest one past the last gripping foot).
    j = np.flatnonzero(locked)
    if len(j) == 0:
        return np.zeros(len(pitch) - 1)
    want = np.interp(np.arange(len(pitch)), j, (pitch + error)[j])
    for j in range(len(want) - 1, 0, -1):      # from the head back: the body rears up in steps
        want[j - 1] = min(max(want[j - 1], want[j] - max_bend_rad), want[j] + max_bend_rad)
    for j in range(1, len(want)):              # and forward, so that every bend is bounded
        want[j] = min(max(want[j], want[j - 1] - max_bend_rad), want[j - 1] + max_bend_rad)
    return np.diff(want)


def engaged(grip_normal_xz: np.ndarray, locked: np.ndarray, trigger_rad: float) -> bool:
    """True when the normals at the gripping feet differ by more than ``trigger_rad``."""
    n = grip_normal_xz[locked]
    if len(n) < 2:
        return False
    ang = np.arctan2(n[:, 0], n[:, 1])
    rel = (ang - ang[0] + math.pi) % (2 * math.pi) - math.pi
    return float(rel.max() - rel.min()) > trigger_rad


class BodyFitting:
    """Whole-body stance fitting (see the module docstring).

    Args:
        max_bend_deg: bound of a segment's wanted bend.
        trigger_deg: engage when the grip normals differ by more than this.
        bar_length_m, pin_offset_m: geometry of the single-segment algorithm.
        law: element law (L0(command)).
    """

    def __init__(self, max_bend_deg: float, trigger_deg: float, bar_length_m: float,
                 pin_offset_m: float, law, level_deg: float = 30.0):
        self.max_bend_rad = math.radians(max_bend_deg)
        self.level_rad = math.radians(level_deg)
        self.trigger_rad = math.radians(trigger_deg)
        self.b, self.h, self.law = bar_length_m, pin_offset_m, law

    def _level_ahead(self, normals: np.ndarray, locked: np.ndarray) -> bool:
        """The most anterior gripping foot stands on level ground (normal within
        ``level_deg`` of gravity-up): a missing surface ahead is a gap to cantilever over."""
        j = np.flatnonzero(locked)
        if len(j) == 0:
            return False
        n = normals[j[-1]]
        return abs(math.atan2(n[0], n[1])) <= self.level_rad

    def refit(self, stance: np.ndarray, state, in_swing, unsupported=frozenset()) -> list[int] | None:
        """Refit ``stance`` ((N+1, 2) commands, rows 1..N) in place from ``state``.

        Args:
            in_swing: ``in_swing(i)`` is True while level 1 commands segment i.
            unsupported: legs lowered that found no ground (:class:`NoGroundWatch`): the
                fitting engages, and a segment in stance with such a foot is refitted too
                (its bars then keep the wanted pitch of the gripping ones: a straight
                cantilever, held against gravity by the orientation sensors).

        Returns:
            The segments refitted, or None when not engaged (then Mode I of the thesis runs).
        """
        locked = np.asarray(state.grip_state) == int(Grip.LOCKED)
        normals = np.asarray(state.grip_normal_xz)
        if unsupported and not self._level_ahead(normals, locked):
            unsupported = frozenset()   # past a wall's edge: no cantilever, Mode I as before
        if not unsupported and not engaged(normals, locked, self.trigger_rad):
            return None
        theta = wanted_bends_rad(np.asarray(state.bar_axis_xz), normals, locked, self.max_bend_rad)
        L = np.asarray(state.cable_length_m).reshape(-1, 2)
        done = []
        for i in range(1, len(theta) + 1):
            held = [locked[j] or j in unsupported for j in (i - 1, i)]
            if in_swing(i) or not all(held):
                continue
            alpha = 0.5 * math.pi + 0.5 * float(theta[i - 1])
            l1, l2 = geometry.single_segment_lengths(L[i - 1, 0], L[i - 1, 1], alpha, self.b, self.h)
            stance[i] = (float(laws.command_for_rest_length(l1, self.law)),
                         float(laws.command_for_rest_length(l2, self.law)))
            done.append(i)
        return done


class NoGroundWatch:
    """Legs lowered that find no ground (a gap, past an edge): after ``no_ground_s`` of
    lowering and searching without a touchdown, the step they end is ended anyway, so the
    gait goes on with that foot unsupported (it keeps searching and grips if it touches).
    On ground every lowered foot touches within ~0.1 s, so this never fires there.

    Args:
        n_legs: N + 1.
        no_ground_s: lowering time without touchdown that counts as "no ground" (s).
    """

    def __init__(self, n_legs: int, no_ground_s: float):
        self.no_ground_s = no_ground_s
        self.reset(n_legs)

    def reset(self, n_legs: int | None = None) -> None:
        n = len(self._since) if n_legs is None else n_legs
        self._since = np.full(n, math.inf)     # when each leg began lowering (inf: not)
        self._lifted = np.zeros(n, dtype=bool)
        self.unsupported: set[int] = set()     # lowered, no ground found, not yet touched
        self.events: list[tuple[float, int]] = []   # (time_s, leg) of "no ground" steps

    def next_deadline_s(self) -> float:
        return float(self._since.min()) + self.no_ground_s

    def due(self, time_s: float) -> list[int]:
        """Legs whose lowering ran out at ``time_s`` (each reported once per lowering)."""
        if self._since.min() + self.no_ground_s > time_s + 1e-12:
            return []   # (the same test on the earliest lowering: rounding is monotonic)
        legs = np.flatnonzero(self._since + self.no_ground_s <= time_s + 1e-12).tolist()
        for j in legs:
            self._since[j] = math.inf
            self.unsupported.add(j)
            self.events.append((time_s, j))
        return legs

    def track(self, time_s: float, leg_lift: np.ndarray, touchdowns) -> None:
        """Note the lowerings begun (lift command falling) and the touchdowns."""
        if not touchdowns and np.array_equal(leg_lift, self._lifted):
            return   # nothing begun or ended since the last call (lifted legs are already cleared)
        lowered = self._lifted & ~leg_lift
        self._since[lowered] = time_s
        self._since[leg_lift] = math.inf
        for j in touchdowns:
            self._since[j] = math.inf
        self.unsupported.difference_update(list(touchdowns) + np.flatnonzero(leg_lift).tolist())
        self._lifted = leg_lift.copy()
