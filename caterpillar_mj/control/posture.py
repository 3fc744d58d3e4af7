"""Level 2: the posture reflex, the body's response to gravity (``posture`` section; the
wave gait's: ``Config.posture`` is None for the thesis gait; docs/manduca.md, "Gravity sense
and the posture reflex").

At each update the reflex takes from the accelerometers on the legged bars the shares of g
pulling the body off the surface and tipping an end over at every bar
(:func:`.gravity.shares`) and, from the bars held by a leg that is down, decides whether the
body is *pulled off* (a ceiling, past 30 degrees beyond a wall) or *axially loaded* (a wall),
for the stride generator (the ``cpg`` keys ending in ``_pull_off`` and ``_axial``). It bends
the cable commands of every hanging part back toward the surface (:meth:`PostureReflex.reflex`),
resets the stance of the segments behind a legless bar that arrives axially loaded, which a
length fit would keep compressed (:meth:`PostureReflex.resets_stance`), and counts a leg
lowered ``search_unheld_s`` ago that has not touched down as holding nothing.
"""

from __future__ import annotations

import math

import numpy as np

from ..config import Config
from . import gravity


class PostureReflex:
    """The posture reflex of one world (see the module docstring).

    Args:
        config: the model (``posture``, geometry, ``legs.layout``).
    """

    def __init__(self, config: Config):
        self.params = config.posture
        self.legless = ~config.plan.has_leg
        self.reset()

    def reset(self) -> None:
        self._pull, self._tip = np.zeros(self.legless.size), np.zeros(self.legless.size)

    def sense(self, pull: np.ndarray, tip: np.ndarray) -> None:
        """Take the shares of g pulling off the surface and tipping an end over at every bar,
        (N+1,) each (:func:`.gravity.shares`, computed by the high level for every ticking
        world at once)."""
        self._pull, self._tip = pull, tip

    def pulled_off(self, held: np.ndarray) -> bool:
        """Most of the bars ``held`` ((N+1,) bool) by a leg that is down sense gravity pulling
        the body off the surface (pull-off share > 0.5, :func:`.gravity.pull_and_tip`: past 30
        degrees beyond a wall)."""
        return gravity.median_above(self._pull[held])

    def axially_loaded(self, held: np.ndarray) -> bool:
        """Most of the bars ``held`` sense gravity along the body tipping an end over (tip
        share > 0.5, :func:`.gravity.pull_and_tip`: a wall)."""
        return gravity.median_above(np.abs(self._tip[held]))

    def resets_stance(self, bar: int, held: np.ndarray) -> bool:
        """The arrival of ``bar`` sets the stance commands of the two segments behind it (those
        the ganglia would fit) to ``cpg.stance_command`` instead of fitting them to their
        lengths: with ``legless_stance_reset_axial``, for a legless bar while the body is
        axially loaded (:meth:`axially_loaded`): the weight of the body above has compressed
        them, and a fit would keep them short, stride after stride."""
        return bool(self.params.legless_stance_reset_axial and 1 <= bar < self.legless.size
                    and self.legless[bar] and self.axially_loaded(held))

    def reflex(self, cpg, time_s: float) -> gravity.Reflex | None:
        """The gravity bend at ``time_s`` (s) of the stride generator ``cpg``'s body, as data for
        :func:`.gravity.bend_many` (a batch bends every world's commands in one call): every segment
        not held at both ends by a leg that is down hangs, and is bent back toward the surface by
        ``gravity_bend_command`` x the share of g (:func:`.gravity.bend_commands`). The cable filter
        lags by ~tau: the legs that the next step lifts count as lifted already
        (:meth:`.cpg.StrideGenerator.held_ahead`). None where the reflex leaves the commands as they
        are: no gain, no bar feeling gravity pull it off or tip it over (flat ground and gentle
        slopes: the bend would be 0), or no bar held."""
        p = self.params
        if p.gravity_bend_command <= 0.0 or not (self._pull.any() or self._tip.any()):
            return None
        held = cpg.held_ahead()
        deadlines = self._search_deadlines_s(cpg.lowered_s)
        if deadlines is not None:   # a leg lowered this long without touching down holds nothing
            held &= ~(deadlines <= time_s + 1e-12)
        if not held.any():
            return None
        return gravity.Reflex(held, self._pull, self._tip, p.gravity_bend_command,
                              p.span_sag_factor, p.span_buckle_factor)

    def quiet_until_s(self, lowered_s: np.ndarray, time_s: float) -> float:
        """The next time (s) after ``time_s`` at which a leg lowered at ``lowered_s`` ((N+1,),
        inf: none) stops counting as holding (conservative by 1 ns); inf: none."""
        deadlines = self._search_deadlines_s(lowered_s)
        later = deadlines[deadlines > time_s] if deadlines is not None else ()
        return float(later.min()) - 1e-9 if len(later) else math.inf

    def _search_deadlines_s(self, lowered_s: np.ndarray) -> np.ndarray | None:
        """(N+1,) times (s) at which each leg lowered at ``lowered_s`` that has not touched
        down stops counting as holding (``search_unheld_s`` after its lowering); None with
        that key 0 (off)."""
        if self.params.search_unheld_s > 0.0:
            return lowered_s + self.params.search_unheld_s
        return None
