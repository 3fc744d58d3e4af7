"""Level 1, generated from the body: a contraction wave of W segments (``cpg.gait: wave``).

The thesis step table (:mod:`control.cpg`) is written for one body: 3 segments
contracted, a leg on every bar. This generator builds the same kind of stride for any
segment count N, any wave width W (``cpg.wave_segments``) and any leg layout
(``legs.layout``): the table of :func:`.cpg.wave_table`, one step per bar.

The W bars inside the contracted window move forward by the shortening of one segment
per step, so each bar advances W shortenings per stride: stride ~ W x (stance - swing
minimum). With W = 3 and legs on every bar the table is the thesis one (except the later
relax and lowering of step N-1, a thesis-specific tuning).

Step k ends when bar k-1 arrives: the touchdown of its leg (contact-triggered, as in the
thesis) or, for a bar without a leg, when the segment behind it has been lengthened back
to ``arrival_fraction`` of its length before its swing (a stretch-receptor event, read
from the cable length sensors). The next stride starts when step N + 2 -
``wave_overlap_steps`` begins.

Gravity sense: the accelerometers ``bar_0_gravity`` / ``bar_N_gravity`` (builder) read,
at rest, g pointing away from the ground in each bar's frame. Where gravity pulls the
body off the surface (the tail sensor's z component is negative: past vertical, on a
ceiling), the reflex (:meth:`WaveGenerator.reflex`) curls the free front end (ahead of the most
anterior leg that is down) toward the surface, in proportion to the pulled-off share of g.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Sequence

import numpy as np

from ..config import Config
from . import gravity as gravity_sense
from .cpg import Action, Kind, Modulation, StrideBook, wave_table
from .cpg import _Stride as _ThesisStride


@dataclasses.dataclass
class _Stride(_ThesisStride):
    """A stride of the thesis CPG's bookkeeping, and how this one was generated."""
    width: int = 0                  # segments contracted at once in this stride
    pulled_off: bool = False        # started with gravity pulling the body off the surface
    spawned: bool = False           # the next stride has been started from this one


class WaveGenerator(StrideBook):
    """Level 1 of the wave gait, with the interface of :class:`cpg.CentralPatternGenerator`.

    Args:
        config: the model (geometry, ``legs.layout``, ``cpg``).
        start_s: time of the first stride's start (s).
    """

    def __init__(self, config: Config, start_s: float = 0.2):
        self.n = n = config.geometry.n_segments
        self.params = p = config.cpg
        self.width = p.wave_segments
        # Where gravity pulls the body off the surface, strides contract fewer segments.
        self.width_pull_off = p.wave_segments_pull_off or p.wave_segments
        self.has_leg = np.zeros(n + 1, dtype=bool)
        self.has_leg[list(config.legs.bars_with_legs(n))] = True
        # Tables by (width, pulled off): a stride started pulled off lowers its legs earlier.
        self.tables = {(w, False): wave_table(n, w, p) for w in {self.width, self.width_pull_off}}
        self.tables[(self.width_pull_off, True)] = wave_table(
            n, self.width_pull_off, p, p.lower_advance_pull_off_s, self.has_leg)
        self.table = self.tables[(self.width, False)]
        self.start_s = start_s
        self.modulation = Modulation()
        self.reset()

    def reset(self) -> None:
        self._reset_strides()
        self._ref_length = np.full(self.n + 1, np.nan)   # mean cable length before each swing
        self._lengths: np.ndarray | None = None
        self._previous: np.ndarray | None = None   # at the previous reading
        self._sensed = False                             # gravity read at least once
        # per bar: shares of g pulling off the surface and tipping an end (gravity.pull_and_tip)
        self._pull, self._tip = np.zeros(self.n + 1), np.zeros(self.n + 1)
        self._lowered_at = np.full(self.n + 1, np.inf)   # lowering not yet touched down (s)
        self._time_s: float | None = None                # of the last update

    # --- what the hierarchy calls --------------------------------------------------------
    def sense(self, cable_lengths_m: np.ndarray, gravity: np.ndarray | None = None,
              shares: tuple[np.ndarray, np.ndarray] | None = None) -> None:
        """Read the proprioceptive (cable lengths, (2N,)) and gravity ((N+1, 3), m/s^2)
        sensors; ``shares``: their (pull, tip) shares (:func:`.gravity.shares`) where a batch
        computed them for every world at once (then ``gravity`` is not read)."""
        self._previous = self._lengths
        self._lengths = np.asarray(cable_lengths_m).reshape(self.n, 2).mean(1)
        self._pull, self._tip = shares if shares is not None else gravity_sense.shares(gravity)
        self._sensed = True

    def _held_bars(self) -> np.ndarray:
        """Indices of the bars held by a leg that is down."""
        return np.flatnonzero(self.has_leg & ~self.leg_lift)

    def pulled_off(self) -> bool:
        """Most legs that are down sense gravity pulling the body off the surface (pull-off
        share > 0.5, see :func:`.gravity.pull_and_tip`: past 30 degrees beyond a wall)."""
        return gravity_sense.median_above(self._pull[self._held_bars()])

    def axially_loaded(self) -> bool:
        """Most legs that are down sense gravity along the body tipping an end over (tip
        share > 0.5, see :func:`.gravity.pull_and_tip`: a wall)."""
        return gravity_sense.median_above(np.abs(self._tip[self._held_bars()]))

    def keeps_stance(self, bar: int) -> bool:
        """The arrival of ``bar`` sets the stance commands of the two segments behind it
        (those the ganglia would fit) to ``stance_command`` instead of fitting them to their
        lengths: with ``legless_stance_reset_axial``, for a legless bar while the body is
        axially loaded (:meth:`axially_loaded`): the weight of the body above has compressed
        them, and a fit would keep them short, stride after stride."""
        return (self.params.legless_stance_reset_axial and 1 <= bar <= self.n
                and not self.has_leg[bar] and self.axially_loaded())

    def _next_width(self) -> int:
        """Segments the next stride contracts: ``wave_segments_pull_off`` where pulled off
        (:meth:`pulled_off`), else ``wave_segments``."""
        return self.width_pull_off if self.pulled_off() else self.width

    def reflex(self) -> gravity_sense.Reflex | None:
        """The gravity reflex now, as data for :func:`.gravity.bend_many` (a batch bends every
        world's commands in one call). Where gravity pulls the body off the surface, every
        segment not held by a leg that is down at both ends hangs: at a free end (behind the
        first or ahead of the last leg that is down: a cantilever, convex on its ventral side)
        it shortens its ventral (bottom) cable and lengthens the dorsal one by
        ``gravity_bend_command`` x the pulled-off share of g; in a span between two legs that
        are down (which sags, concave on its ventral side) the reverse. Both bend the hanging
        part back toward the surface (:func:`.gravity.bend_commands`). None where the reflex
        leaves the commands as they are: no
        gain, no bar held, nothing sensed, or no bar feeling gravity pull it off or tip it
        over (flat ground and gentle slopes; the bend would be 0)."""
        gain = self.params.gravity_bend_command
        if gain <= 0.0 or not self._sensed or not (self._pull.any() or self._tip.any()):
            return None
        held = self.has_leg & ~self.leg_lift
        deadlines = self._search_deadlines_s()
        if deadlines is not None:
            # a leg lowered this long without touching down (the surface is out of its reach)
            # holds nothing: the part around it hangs, and the reflex bends it back
            held &= ~(deadlines <= self._time_s + 1e-12)
        # The cable filter lags by ~tau: bend the parts that hang in the next step as well
        # (the legs that step lifts count as lifted).
        for stride in self.strides:
            nxt = stride.step + stride.width - 1
            if nxt <= self.n:
                held[nxt] = False
            if not stride.spawned and stride.step >= self.n + 1 - self._overlap_steps():
                held[:self._next_width()] = False   # the next stride starts at the next step
        if not held.any():
            return None
        p = self.params
        return gravity_sense.Reflex(held, self._pull, self._tip, gain, p.span_sag_factor,
                                    p.span_buckle_factor)

    def arrivals(self, time_s: float) -> list[int]:
        """Legless bars that arrive now: in the step that lowers them, once lowered, the
        segment behind is back to ``arrival_fraction`` (axially loaded, :meth:`axially_loaded`:
        ``arrival_fraction_axial`` where set) of its length before its swing or has stopped
        lengthening (shorter than one control period before)."""
        out = []
        if self._lengths is None:
            return out
        frac = self.params.arrival_fraction
        if self.params.arrival_fraction_axial and self.strides and self.axially_loaded():
            frac = self.params.arrival_fraction_axial   # the weight above slows the last part
        for stride in self.strides:
            bar = stride.step - 1
            if bar < 1 or self.has_leg[bar] or self.leg_lift[bar]:
                continue   # a legged bar, or not lowered yet
            ref, now = self._ref_length[bar], self._lengths[bar - 1]
            stopped = self._previous is not None and now <= self._previous[bar - 1]
            if not math.isfinite(ref) or now >= frac * ref or stopped:
                out.append(bar)
        return out

    def pending_arrival(self) -> bool:
        """Some stride waits for a legless bar (the hierarchy must then look every period)."""
        return any(s.step >= 2 and not self.has_leg[s.step - 1] for s in self.strides)

    def update(self, time_s: float, touchdowns: Sequence[int]) -> None:
        """Advance steps on arrivals (touchdowns and legless arrivals), then run due actions."""
        self._time_s = time_s
        self._lowered_at[list(touchdowns)] = np.inf
        if not self._begin(time_s):
            return
        for bar in touchdowns:
            for stride in list(self.strides):
                if max(stride.step - 1, 0) == bar:
                    self._advance(stride, time_s)
        for stride in list(self.strides):
            self._execute(stride, time_s)
            self._watch(stride, time_s)

    def quiet_until_s(self) -> float:
        """A time (s) before which :meth:`update` without arrivals changes nothing."""
        if not self.started:
            return self.start_s - 1e-12 - 1e-9
        if self.pending_arrival():
            return -math.inf
        until = math.inf
        for stride in self.strides:
            until = min(until, self._timed_until_s(stride, self._table(stride)[stride.step - 1]))
        deadlines = self._search_deadlines_s()
        if deadlines is not None:   # a searching leg stops holding then
            later = deadlines[deadlines > self._time_s]
            if later.size:
                until = min(until, float(later.min()) - 1e-9)
        return until

    def _search_deadlines_s(self) -> np.ndarray | None:
        """(N+1,) times (s) at which each lowered leg that has not touched down stops
        counting as holding (``cpg.search_unheld_s`` after its lowering; inf: not
        searching); None with that key off or before the first update."""
        if self.params.search_unheld_s > 0.0 and self._time_s is not None:
            return self._lowered_at + self.params.search_unheld_s
        return None

    # --- internals -------------------------------------------------------------------------
    def _new_stride(self, time_s: float) -> None:
        number = (self.strides[-1].number + 1) if self.strides else self.completed_strides + 1
        pulled_off = self.pulled_off()
        self.strides.append(_Stride(number, 1, time_s, width=self.width_pull_off if pulled_off
                                    else self.width, pulled_off=pulled_off))
        self.step_starts.append((time_s, number, 1))

    def _advance(self, stride: _Stride, time_s: float) -> None:
        if stride.step == self.n + 1:
            self.strides.remove(stride)
            self.completed_strides = max(self.completed_strides, stride.number)
            if not stride.spawned:   # no overlap (or none decided in time): start it now
                self._new_stride(time_s)
            return
        stride.step += 1
        stride.start_s = time_s
        stride.done = set()
        self.step_starts.append((time_s, stride.number, stride.step))
        # The overlap can change between steps (axial load on and off): the next stride starts
        # at the first step that reaches it, exactly once (checking for equality skipped it
        # when the overlap grew between two steps, and the gait stopped).
        if not stride.spawned and stride.step >= self.n + 2 - self._overlap_steps():
            stride.spawned = True
            self._new_stride(time_s)

    def _overlap_steps(self) -> int:
        """Steps of a stride that run with the next stride's first steps: ``wave_overlap_steps``,
        or axially loaded (:meth:`axially_loaded`) ``wave_overlap_steps_axial`` where that is
        set (>= 0)."""
        p = self.params
        if p.wave_overlap_steps_axial >= 0 and p.wave_overlap_steps_axial != p.wave_overlap_steps \
                and self.axially_loaded():
            return p.wave_overlap_steps_axial
        return p.wave_overlap_steps

    def _table(self, stride: _Stride) -> tuple[tuple[Action, ...], ...]:
        pulled_off = stride.pulled_off and stride.width == self.width_pull_off
        return self.tables[(stride.width, pulled_off)]

    def _execute(self, stride: _Stride, time_s: float) -> None:
        elapsed = (time_s - stride.start_s) * self.modulation.frequency_scale
        for k, act in enumerate(self._table(stride)[stride.step - 1]):
            if k in stride.done or act.time_s > elapsed + 1e-9:
                continue
            if act.kind is Kind.SHRINK and self._lengths is not None:
                self._ref_length[act.index] = self._lengths[act.index - 1]
            if act.kind is Kind.LOWER and self.has_leg[act.index]:
                self._lowered_at[act.index] = time_s
            elif act.kind is Kind.LIFT:
                self._lowered_at[act.index] = np.inf
            self._apply(act)
            stride.done.add(k)
