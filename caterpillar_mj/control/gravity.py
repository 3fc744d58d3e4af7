"""The posture reflex's (:mod:`.posture`) gravity sense and bend, as array functions.

The accelerometers ``bar_j_gravity`` (builder) read, at rest, g pointing away from the ground in
their bars' frames: +z of the bar on flat ground, 0 on a wall, -z on a ceiling. From each bar's
reading the reflex takes two shares of g (:func:`pull_and_tip`): how much of it pulls the body off
the surface, and how much tips an end above the bar over. The bend of a hanging part back toward the
surface weighs them with the gravity moments the segments carry (:func:`hanging_moments`) and shifts
the cable commands (:func:`bend_commands`). Every function takes arrays whose last axis runs over
bars (N+1) or segments (N) and any leading axes, so one call serves one world or a batch of them.
"""

from __future__ import annotations

import dataclasses
from typing import Sequence

import numpy as np

#: Unit of the reflex: the moment at the root of a hanging end of 6 segments (m^2/2).
MOMENT_UNIT = 18.0


def pull_and_tip(unit: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """What gravity does at each bar, from its unit reading ``unit`` (..., k, 3); both shares
    are 0 for a bar without a sensor (a NaN reading):

    * pull (..., k): the share of g pulling the body off the surface, 0..1;
    * tip (..., k): the share tipping an end above the bar over, -1..1 (+ toward the head). An end
      above its support tips over unless gravity presses it on the surface: fully on a wall, not on
      a 60 degree slope (along 0.87, pressing 0.5: 0.87 - 2 x 0.5 < 0).
    """
    u = np.asarray(unit, dtype=float)
    normal, along = u[..., 2], u[..., 0]
    known = np.isfinite(along)
    normal, along = np.where(known, normal, 0.0), np.where(known, along, 0.0)
    press = np.maximum(normal, 0.0)
    tip = np.minimum(np.maximum(np.abs(along) - 2.0 * press, 0.0), 1.0)
    pull = np.minimum(np.maximum(-normal, 0.0), 1.0)
    return np.where(known, pull, 0.0), np.where(known, np.where(along > 0, tip, -tip), 0.0)


def shares(gravity_m_s2: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:func:`pull_and_tip` of raw readings (..., k, 3) (m/s^2), as unit vectors (NaN rows,
    bars without a sensor, stay NaN)."""
    g = np.asarray(gravity_m_s2, dtype=float)
    return pull_and_tip(g / np.maximum(np.linalg.norm(g, axis=-1), 1e-9)[..., None])


def median_above(values: np.ndarray, threshold: float = 0.5) -> bool:
    """The median of ``values`` (1-D, any order) exceeds ``threshold``; False when empty."""
    n = values.size
    if not n:
        return False
    s = np.sort(values)
    return bool(0.5 * (s[(n - 1) // 2] + s[n // 2]) > threshold)


def _neighbours(held: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For every bar j of ``held`` (..., N+1) bool: the last held bar <= j (-1: none) and the
    first held bar >= j (N+1: none)."""
    k = held.shape[-1]
    j = np.arange(k)
    before = np.maximum.accumulate(np.where(held, j, -1), axis=-1)
    after = np.flip(np.minimum.accumulate(np.flip(np.where(held, j, k), -1), axis=-1), -1)
    return before, after


def hanging_moments(held: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Gravity moments the segments carry, in units of one segment's weight x one segment length,
    from the bars ``held`` (..., N+1) bool by a leg that is down: (rear, front, span), each (...,
    N). A free end of m segments out to its tip carries m^2 / 2 (rear: behind the first held bar,
    front: ahead of the last); a span of L segments between two held bars carries x (L - x) / 2 at x
    from one end; 0 elsewhere (and everywhere when no bar is held)."""
    held = np.asarray(held, dtype=bool)
    return _moments(held, *_neighbours(held))


def _moments(held: np.ndarray, before: np.ndarray, after: np.ndarray
             ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`hanging_moments` with the held neighbours (:func:`_neighbours`) at hand."""
    n = held.shape[-1] - 1
    seg = np.arange(1, n + 1)                        # segment i joins bars i-1 and i
    i = seg - 1
    first, last = after[..., :1], before[..., -1:]   # first and last held bar
    rear = np.where(i < first, seg ** 2 / 2.0, 0.0)  # segments 1..j hang behind bar j
    front = np.where((i >= last) & (last >= 0), (n + 1 - seg) ** 2 / 2.0, 0.0)
    a, b = before[..., :-1], after[..., 1:]          # held bars around each segment
    inside = (a >= 0) & (b <= n) & (b - a > 1)
    x = seg - 0.5 - a                                # segment middle from bar a
    span = np.where(inside, x * ((b - a) - x) / 2.0, 0.0)
    return rear, front, span


def bend_commands(commands: np.ndarray, held: np.ndarray, pull: np.ndarray, tip: np.ndarray,
                  gain, sag_factor, buckle_factor) -> np.ndarray:
    """Cable commands (..., 2N) with the gravity bend (see :meth:`.posture.PostureReflex.reflex`)
    for the bars ``held`` (..., N+1) bool and the shares ``pull`` / ``tip`` (..., N+1) of
    :func:`pull_and_tip`. At a free end (a cantilever, convex on its ventral side) the ventral
    (bottom) cable shortens and the dorsal one lengthens by ``gain`` x the end's share; in a span
    between two held bars (which sags, concave ventrally) the reverse. An end reads the sensor of
    the bar it hangs from; a span the mean of its two bars: it sags when pulled off (x
    ``sag_factor``) and buckles away from the surface when gravity along it compresses it (a wall; x
    ``buckle_factor``, counted where the body is not pulled off). A pair that would leave [0, 1] is
    shifted back, keeping its difference. Rows with no held bar are returned unchanged. The gains
    are scalars or arrays broadcasting against (..., 1)."""
    held = np.asarray(held, dtype=bool)
    n = held.shape[-1] - 1
    out = np.array(commands, dtype=float).reshape(held.shape[:-1] + (n, 2))
    before, after = _neighbours(held)
    rear, front, span = _moments(held, before, after)
    first, last = np.maximum(after[..., :1], 0), np.maximum(before[..., -1:], 0)
    take = lambda v, j: np.take_along_axis(v, np.minimum(j, n), axis=-1)  # noqa: E731
    pull_r, tip_r = take(pull, first), take(tip, first)
    pull_f, tip_f = take(pull, last), take(tip, last)
    term = sag_factor * pull + buckle_factor * np.abs(tip) * (1.0 - pull)   # per held bar
    a, b = before[..., :-1], after[..., 1:]
    between = (a >= 0) & (b <= n)
    span_pull = np.where(between, 0.5 * (take(term, np.maximum(a, 0)) + take(term, b)), 0.0)
    sign = ((pull_r + np.maximum(-tip_r, 0.0)) * rear + (pull_f + np.maximum(tip_f, 0.0)) * front
            - span_pull * span) / MOMENT_UNIT
    out[..., 0] -= gain * sign
    out[..., 1] += gain * sign
    out -= np.maximum(out.max(-1) - 1.0, 0.0)[..., None]
    out += np.maximum(-out.min(-1), 0.0)[..., None]
    bent = np.clip(out, 0.0, 1.0).reshape(held.shape[:-1] + (2 * n,))
    none = ~held.any(-1)
    if none.any():
        bent[none] = np.asarray(commands, dtype=float).reshape(bent.shape)[none]
    return bent


@dataclasses.dataclass(frozen=True)
class Reflex:
    """One world's inputs to :func:`bend_commands` besides its commands (arrays of that
    world, gains scalars)."""
    held: np.ndarray          # (N+1,) bool
    pull: np.ndarray          # (N+1,)
    tip: np.ndarray           # (N+1,)
    gain: float
    sag_factor: float
    buckle_factor: float


def bend_many(reflexes: Sequence[Reflex], commands: np.ndarray) -> np.ndarray:
    """:func:`bend_commands` of several worlds in one call: ``commands`` (k, 2N) bent by the
    worlds' ``reflexes`` (k of them, in row order)."""
    stack = lambda name: np.stack([getattr(r, name) for r in reflexes])  # noqa: E731
    gains = lambda name: np.array([[getattr(r, name)] for r in reflexes], dtype=float)  # noqa: E731
    return bend_commands(commands, stack("held"), stack("pull"), stack("tip"),
                         gains("gain"), gains("sag_factor"), gains("buckle_factor"))
