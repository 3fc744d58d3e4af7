"""Legs: the grip state machine of thesis Fig. 7.4 (the cubic lift/lower paths of every leg are control.legbank)."""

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
        new = Grip.LIFTING if lift_command else Grip.LOCKED if contact else state
    elif state == Grip.LOCKED:
        new = Grip.LIFTING if lift_command else state
    elif state == Grip.LIFTING:
        new = (Grip.LIFTED if path_done else state) if lift_command else Grip.LOWERING
    else:   # LIFTED
        new = state if lift_command else Grip.LOWERING
    return new, new == Grip.LOCKED and state != Grip.LOCKED
