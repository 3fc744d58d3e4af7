"""Legs: cubic lift/lower path and the grip state machine of thesis Fig. 7.4."""

from __future__ import annotations

import enum


class Grip(enum.IntEnum):
    """Leg states of Fig. 7.4."""
    LIFTED = 0      # up, locking disabled
    LOWERING = 1    # commanded down: locking enabled, waiting for contact
    LOCKED = 2      # pinned to the terrain (position fixed, rotation free)
    LIFTING = 3     # commanded up: locking disabled, released


def next_state(state: Grip, lift_command: bool, contact: bool, path_done: bool) -> tuple[Grip, bool]:
    """One transition of the grip state machine.

    Args:
        state: current state.
        lift_command: True while the high level commands the leg up.
        contact: the foot touches the terrain (only counts while locking is enabled).
        path_done: the lift path has reached its end.

    Returns:
        (new state, touchdown) where touchdown is True exactly on entering LOCKED.
    """
    if state == Grip.LOWERING:
        if lift_command:
            return Grip.LIFTING, False
        if contact:
            return Grip.LOCKED, True
        return state, False
    if state == Grip.LOCKED:
        return (Grip.LIFTING, False) if lift_command else (state, False)
    if state == Grip.LIFTING:
        if not lift_command:
            return Grip.LOWERING, False
        return (Grip.LIFTED, False) if path_done else (state, False)
    # LIFTED
    return (Grip.LOWERING, False) if not lift_command else (state, False)


def cubic_path(start: float, end: float, elapsed_s: float, duration_s: float) -> float:
    """h(t) = h0 + (h1 - h0)(3u^2 - 2u^3), u = t / T clipped to [0, 1]: zero end velocities.

    Plain floats: one leg at a time, at the control period."""
    u = min(max(elapsed_s / duration_s, 0.0), 1.0)
    return start + (end - start) * (u * u * (3.0 - 2.0 * u))   # 3u^2 - 2u^3, fewer operations
