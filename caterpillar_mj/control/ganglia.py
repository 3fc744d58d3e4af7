"""Level 2: the segmental ganglia (thesis 7.3.2, Appendix B; docs/equations.md section 9).

Mode I (stance), once per touchdown: when L1 lands, the single-segment algorithm
fits H1 to the target angle (90 deg); when Lk lands (k >= 2), the two-segments
algorithm sets Hk and H(k-1) to the average of their measured angles. The result
is stored as the segments' stance commands (s1, s2) for the top / bottom cables.

Mode II (swing): level-1 command c (the same for both cables) is combined with the stored stance
commands, A1 = c + (s1 - s2)/2, A2 = c + (s2 - s1)/2, each bounded to [0, 1] (eq. 7.3, 7.4): level 1
sets the mean contraction, the stance half-difference keeps the terrain bend.
"""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from .. import geometry
from .. import laws


def swing_commands(level1: float, stance_top: float, stance_bottom: float) -> tuple[float, float]:
    """Eq. 7.3-7.4: combine a level-1 command with the stance commands; bounded to [0, 1]
    (:func:`commands_rows` of one swinging segment)."""
    top, bottom = commands_rows(np.array([[float(level1)]]),
                                np.array([[[float(stance_top), float(stance_bottom)]]]),
                                np.array([[True]]))[0]
    return float(top), float(bottom)


def stance_commands(l1_m: float, l2_m: float, target_angle_rad: float, bar_length_m: float,
                    leg_length_m: float, law: laws.ElementLaw) -> tuple[float, float]:
    """Single-segment algorithm (Appendix B): commands whose rest lengths fit the pinned feet.

    Returns:
        (top, bottom) commands in [0, 1] with L0(command) = the new cable lengths.
    """
    top, bottom = _stance_rows(np.array([[l1_m, l2_m]], dtype=float), target_angle_rad,
                               bar_length_m, leg_length_m, law)[0]
    return float(top), float(bottom)


def _stance_rows(lengths_m: np.ndarray, target_angle_rad: float, bar_length_m: float,
                 leg_length_m: float, law: laws.ElementLaw) -> np.ndarray:
    """:func:`stance_commands` of segments with cable lengths ``lengths_m`` (k, 2) (m),
    top / bottom: (k, 2) commands."""
    new = geometry.single_segment_lengths(lengths_m[:, 0], lengths_m[:, 1], target_angle_rad,
                                          bar_length_m, leg_length_m)
    return laws.command_for_rest_length(np.stack(new, axis=-1), law)


class Ganglia:
    """Per-segment stance fitting and swing combination.

    Args:
        n_segments: N.
        bar_length_m, leg_length_m: geometry of the Appendix B algorithm.
        law: element law (for L0(command)).
        stance_angle_deg: target angle of the single-segment case.
        initial_command: stance command of every cable at start.
        enabled: without ganglia, stance commands stay at ``initial_command`` and swing
            commands are level 1's.
    """

    def __init__(self, n_segments: int, bar_length_m: float, leg_length_m: float,
                 law: laws.ElementLaw, stance_angle_deg: float, initial_command: float,
                 enabled: bool = True):
        self.n = n_segments
        self.b, self.h, self.law = bar_length_m, leg_length_m, law
        self.target_rad = math.radians(stance_angle_deg)
        self.initial_command = initial_command
        self.enabled = enabled
        self.reset()

    def reset(self) -> None:
        self.stance = np.full((self.n + 1, 2), self.initial_command)   # rows 1..N used

    def _fitted_segments(self, leg: int) -> list[int]:
        """The segments a touchdown of leg ``leg`` refits: the one or two behind it."""
        if not self.enabled or leg < 1 or leg > self.n:
            return []
        return [1] if leg == 1 else [leg - 1, leg]

    def reset_stance(self, leg: int) -> list[int]:
        """The segments :meth:`on_touchdown` would refit for leg ``leg``, back to the initial
        stance command instead (no fit); returns them."""
        segs = self._fitted_segments(leg)
        for i in segs:
            self.stance[i] = self.initial_command
        return segs

    def on_touchdown(self, leg: int, cable_lengths_m: np.ndarray) -> list[int]:
        """Mode I for the touchdown of leg ``leg``; returns the segments refitted.

        Args:
            cable_lengths_m: (2N,) current cable lengths, top/bottom per segment.
        """
        segs = self._fitted_segments(leg)
        if not segs:
            return []
        rows = np.asarray(cable_lengths_m).reshape(self.n, 2)[[i - 1 for i in segs]]
        # one segment (L1): to the target angle; two: both to the mean of their angles
        target = (self.target_rad if leg == 1 else
                  float(np.mean(geometry.segment_angle_rad(rows[:, 0], rows[:, 1], self.b))))
        self.stance[segs] = _stance_rows(rows, target, self.b, self.h, self.law)
        return segs

    def commands(self, level1: Sequence[float | None]) -> np.ndarray:
        """(2N,) cable commands: stance commands, or Mode II where level 1 commands a segment
        (:func:`commands_rows` of this one world)."""
        return commands_rows(level1_row(level1)[None], self.stance[None, 1:],
                             np.array([[self.enabled]]))[0]


def level1_row(level1: Sequence[float | None]) -> np.ndarray:
    """Level-1 commands indexed 1..N (``None``: stance) as an (N,) array, NaN in stance."""
    return np.array([math.nan if c is None else c for c in level1[1:]], dtype=float)


def commands_rows(level1: np.ndarray, stance: np.ndarray, enabled: np.ndarray) -> np.ndarray:
    """:meth:`Ganglia.commands` of many worlds at once: level-1 commands ``level1`` (k, N)
    (NaN: the segment is in stance), the stored stance commands ``stance`` (k, N, 2) (top,
    bottom) and ``enabled`` (k, 1) bool (without ganglia a swing segment takes level 1's
    command on both cables). Returns (k, 2N)."""
    half = 0.5 * (stance[..., 0] - stance[..., 1])
    top = np.minimum(np.maximum(level1 + half, 0.0), 1.0)      # eq. 7.3-7.4
    bottom = np.minimum(np.maximum(level1 - half, 0.0), 1.0)
    swing = np.stack([np.where(enabled, top, level1), np.where(enabled, bottom, level1)], -1)
    out = np.where(np.isnan(level1)[..., None], stance, swing)
    return out.reshape(level1.shape[0], -1)
