"""Level 1: the stride generator (thesis 7.3.1, docs/equations.md section 8).

A stride is N + 1 steps for N segments, written as data: :func:`wave_table` lists, per step,
the timed :class:`Action` rows of a contraction wave of W segments (each bar advances W
segment shortenings per stride). Step k ends when bar k-1 arrives: at the touchdown of its
leg (step 1: L0; step k: L(k-1)) or, for a bar without a leg, when the segment behind it is
lengthened back to ``arrival_fraction`` of its length before its swing (a stretch-receptor
event, from the cable lengths); never on a clock. The next step begins at once; within a
step, commands are timed from its start and cut short when it ends. The next stride begins
with step N + 2 - (overlap) of the current one.

:class:`StrideGenerator` runs either gait (``cpg.gait``): ``thesis``, the thesis table
(:func:`step_table`) with a leg on every bar and an overlap of 2 (the next stride begins
when L(N-2) lands), where ``contact_feedback`` false (the ablation of thesis 9.2) ends each
step ``open_loop_margin_s`` after its leg is commanded down instead; or ``wave``, the table
of ``wave_segments`` for any body and leg layout, whose strides follow the decisions of the
posture reflex (:mod:`.posture`: the ``_pull_off`` and ``_axial`` keys). It emits a
*level-1 command* per segment (the same for both cables; ``None`` while the segment is in
stance) and a lift command per bar (a legless bar's drives nothing).
"""

from __future__ import annotations

import dataclasses
import math
import enum
from typing import Sequence

import numpy as np

from ..config import Config, ConfigError, Cpg, ThesisCpg


class Kind(enum.Enum):
    LIFT = "lift"        # lift leg j
    LOWER = "lower"      # lower leg j
    SHRINK = "shrink"    # segment i: cables to shrink_command
    HOLD = "hold"        # segment i: cables to hold_command
    RELAX = "relax"      # segment i: cables to relax_command


@dataclasses.dataclass(frozen=True)
class Action:
    """One timed command of a step: at ``time_s`` after the step starts, do ``kind`` on ``index``."""
    time_s: float
    kind: Kind
    index: int


def end_leg(step: int) -> int:
    """The leg whose touchdown ends ``step`` (1-based): L0 for step 1, L(k-1) for step k."""
    return max(step - 1, 0)


def wave_table(n_segments: int, width: int, cpg: Cpg, lower_advance_s: float = 0.0,
               has_leg: Sequence[bool] | None = None) -> tuple[tuple[Action, ...], ...]:
    """The stride of a contraction wave of ``width`` segments (W) as data: ``table[k - 1]``
    lists the actions of step k (k = 1 .. N+1), each step's sorted by time.

    Step 1 lifts bars 0 .. W-1 and shrinks H1 .. HW, ``lift_delay_s`` apart, and lowers bar
    0 ``lower_delay_step1_s`` into the step. Step k relaxes H(k-1), holds H(k) .. H(k+W-2),
    lifts bar k+W-2, shrinks H(k+W-1) (those that exist) and lowers bar k-1
    ``lower_delay_s`` into the step (the last step: ``lower_delay_last_s``).

    Actions name bars (LIFT / LOWER) and segments (SHRINK / HOLD / RELAX) whatever the
    legs: the lift state of a legless bar is kept (it says the bar is in the moving
    window) and drives nothing. ``lower_advance_s`` (s) lowers the legged bars (``has_leg``,
    (N+1,) bool) of steps 2 .. N+1 that much earlier (never before the step starts).
    """
    n, w, d = n_segments, width, cpg.lift_delay_s
    a = Action
    step1 = []
    for m in range(w):
        step1 += [a(m * d, Kind.LIFT, m), a(m * d, Kind.SHRINK, m + 1),
                  a(m * d + cpg.shrink_time_s, Kind.HOLD, m + 1)]
    step1.append(a(cpg.lower_delay_step1_s, Kind.LOWER, 0))
    table = [_sorted(step1)]
    for k in range(2, n + 2):
        rows = [a(0.0, Kind.HOLD, i) for i in range(k, k + w - 1) if i <= n]
        if k + w - 2 <= n:
            rows.append(a(0.0, Kind.LIFT, k + w - 2))
        if k + w - 1 <= n:
            rows += [a(0.0, Kind.SHRINK, k + w - 1), a(cpg.shrink_time_s, Kind.HOLD, k + w - 1)]
        lower = cpg.lower_delay_last_s if k == n + 1 else cpg.lower_delay_s
        if lower_advance_s and has_leg is not None and has_leg[k - 1]:
            lower = max(lower - lower_advance_s, 0.0)
        rows += [a(0.0, Kind.RELAX, k - 1), a(lower, Kind.LOWER, k - 1)]
        table.append(_sorted(rows))
    return tuple(table)


def step_table(n_segments: int, p: ThesisCpg) -> tuple[tuple[Action, ...], ...]:
    """The thesis stride as data: ``table[k - 1]`` lists the actions of step k (k = 1 .. N+1).
    It is the wave of 3 segments (:func:`wave_table`; the thesis's stages 1-3,
    docs/equations.md section 8), except that step N-1 relaxes ``lift_delay_s`` and lowers
    ``lower_delay_step7_s`` into the step."""
    n = n_segments
    if n < 4:
        raise ConfigError("geometry.n_segments",
                          f"{n} is too few for the crawl: the CPG needs at least 4 segments")
    table = list(wave_table(n, 3, p))
    later = {Kind.RELAX: p.lift_delay_s, Kind.LOWER: p.lower_delay_step7_s}
    table[n - 2] = _sorted([dataclasses.replace(act, time_s=later.get(act.kind, act.time_s))
                            for act in table[n - 2]])
    return tuple(table)


def _sorted(rows: Sequence[Action]) -> tuple[Action, ...]:
    """A step's actions in the order they fall due (a stable sort by time)."""
    return tuple(sorted(rows, key=lambda x: x.time_s))


@dataclasses.dataclass
class _Stride:
    number: int
    step: int
    start_s: float
    table: tuple[tuple[Action, ...], ...]   # the steps this stride runs
    width: int                      # segments contracted at once
    done: set[int] = dataclasses.field(default_factory=set)   # indices of executed actions
    spawned: bool = False           # the next stride has been started from this one


class Modulation:
    """Bounded modulation of the pattern (dm-control ``hierarchy`` action mode), owner of the tempo.

    Attributes:
        frequency_scale: > 1 runs the timed commands of each step faster (0.5 .. 2); the
            low level follows it (``follower``, set by the core when the high level starts
            on a world: the command filter and leg paths run at the same tempo).
        amplitude_scale: scales shrink / hold commands toward 0 (0.5 .. 1.5, result clipped).
    """

    def __init__(self, frequency_scale: float = 1.0, amplitude_scale: float = 1.0):
        self.follower = None   # called with each new frequency_scale
        self._frequency = float(frequency_scale)
        self.amplitude_scale = float(amplitude_scale)

    @property
    def frequency_scale(self) -> float:
        return self._frequency

    @frequency_scale.setter
    def frequency_scale(self, value: float) -> None:
        if self.follower is not None:
            self.follower(value)
        self._frequency = float(value)


class StrideGenerator:
    """Level 1: contact-triggered strides from a step table (see the module docstring).

    Args:
        config: the model (geometry, ``legs.layout``, ``cpg``).
        posture: the posture reflex whose decisions shape the wave gait's strides
            (:class:`.posture.PostureReflex`; None: the body is never pulled off nor
            axially loaded).
        start_s: time of the first stride's start (s).
    """

    def __init__(self, config: Config, posture=None, start_s: float = 0.2):
        plan = config.plan
        self.n = n = plan.n_segments
        self.params = p = config.cpg
        self.posture, self.start_s, self.modulation = posture, start_s, Modulation()
        self.has_leg = plan.has_leg
        # (width, table) of a stride, by whether it starts pulled off; the overlap (steps) and
        # where axially loaded (-1: the same); open loop: the margin (s), else None
        if p.gait == "thesis":
            self.tables = {False: (3, step_table(n, p))}
            self.overlap, self.overlap_axial = 2, -1
            self.open_loop_margin_s = None if p.contact_feedback else p.open_loop_margin_s
        else:
            pull = p.wave_segments_pull_off or p.wave_segments
            self.tables = {False: (p.wave_segments, wave_table(n, p.wave_segments, p)),
                           True: (pull, wave_table(n, pull, p, p.lower_advance_pull_off_s,
                                                   self.has_leg))}
            self.overlap, self.overlap_axial = p.wave_overlap_steps, p.wave_overlap_steps_axial
            self.open_loop_margin_s = None
        self.reset()

    def reset(self) -> None:
        self.strides: list[_Stride] = []
        self.started = False
        self.completed_strides = 0
        self.segment_command: list[float | None] = [None] * (self.n + 1)   # index 1..N
        self.leg_lift = np.zeros(self.n + 1, dtype=bool)
        self.lowered_s = np.full(self.n + 1, np.inf)   # lowering not yet touched down (s)
        self.stalled: list[tuple[float, int, int]] = []   # (time, stride, step) watchdog reports
        self.step_starts: list[tuple[float, int, int]] = []  # (time, stride, step)
        self._ref_length = np.full(self.n + 1, np.nan)   # mean cable length before each swing
        self._lengths: np.ndarray | None = None          # mean cable lengths, now
        self._previous: np.ndarray | None = None         # at the previous reading

    # --- what the hierarchy calls --------------------------------------------------------
    def phase(self) -> tuple[int, int]:
        """(step, stride number) of the newest stride; (0, completed strides) before one."""
        if not self.strides:
            return 0, self.completed_strides
        s = self.strides[-1]
        return s.step, s.number

    def end_swing(self, segment: int) -> None:
        """Segment ``segment`` entered stance (its anterior leg touched down)."""
        self.segment_command[segment] = None

    def held(self) -> np.ndarray:
        """(N+1,) bool: the bars held by a leg that is down."""
        return self.has_leg & ~self.leg_lift

    def held_ahead(self) -> np.ndarray:
        """:meth:`held` less the bars that the next step of a stride lifts (with a next
        stride that starts at the next step, its first step's)."""
        held = self.held()
        for stride in self.strides:
            if stride.step + stride.width - 1 <= self.n:
                held[stride.step + stride.width - 1] = False
            if not stride.spawned and stride.step >= self.n + 1 - self._overlap_steps():
                held[:self.tables[self._pulled_off()][0]] = False
        return held

    def arrivals(self, state) -> list[int]:
        """Legless bars that arrive now, from the cable lengths of ``state`` (the stretch receptors,
        read each period): in the step that lowers them, once lowered, the segment behind is back to
        ``arrival_fraction`` (axially loaded: ``arrival_fraction_axial`` where set) of its length
        before its swing or has stopped lengthening (shorter than one control period before)."""
        if self.has_leg.all():
            return []
        self._previous = self._lengths
        self._lengths = np.asarray(state.cable_length_m).reshape(self.n, 2).mean(1)
        frac = self.params.arrival_fraction
        if self.params.arrival_fraction_axial and self.strides and self._axially_loaded():
            frac = self.params.arrival_fraction_axial   # the weight above slows the last part
        out = []
        for stride in self.strides:
            bar = stride.step - 1
            if bar < 1 or self.has_leg[bar] or self.leg_lift[bar]:
                continue   # a legged bar, or not lowered yet
            ref, now = self._ref_length[bar], self._lengths[bar - 1]
            stopped = self._previous is not None and now <= self._previous[bar - 1]
            if not math.isfinite(ref) or now >= frac * ref or stopped:
                out.append(bar)
        return out

    def update(self, time_s: float, arrivals: Sequence[int]) -> None:
        """Advance the steps whose bars arrived (open loop: whose timers ran out), then
        execute the due actions of every active stride."""
        self.lowered_s[list(arrivals)] = np.inf
        if not self.started:   # the first stride starts at start_s
            if time_s + 1e-12 < self.start_s:
                return
            self.started = True
            self._new_stride(time_s)
        if self.open_loop_margin_s is None:
            for bar in arrivals:
                for stride in list(self.strides):
                    if end_leg(stride.step) == bar:
                        self._advance(stride, time_s)
        else:   # ablation: each step ends on a timer (its lowering time + a margin)
            for stride in list(self.strides):
                while stride in self.strides and time_s + 1e-9 >= self._timer_end_s(stride):
                    self._advance(stride, self._timer_end_s(stride))
        for stride in self.strides:
            self._execute(stride, time_s)
            if time_s - stride.start_s > self.params.watchdog_s and not self._reported(stride):
                self.stalled.append((time_s, stride.number, stride.step))

    def quiet_until_s(self) -> float:
        """A time (s) before which :meth:`update` without arrivals changes nothing: no timed
        action falls due, no watchdog report, no first stride, no legless bar awaited
        (conservative by 2 ns)."""
        if not self.started:
            return self.start_s - 1e-12 - 1e-9
        if any(s.step >= 2 and not self.has_leg[s.step - 1] for s in self.strides):
            return -math.inf   # a legless bar's arrival is looked for every period
        until, freq = math.inf, self.modulation.frequency_scale
        for stride in self.strides:
            pending = [a.time_s for k, a in enumerate(stride.table[stride.step - 1])
                       if k not in stride.done]
            if pending:
                until = min(until, stride.start_s + (min(pending) - 1e-9) / freq - 1e-9)
            if not self._reported(stride):
                until = min(until, stride.start_s + self.params.watchdog_s - 1e-9)
            if self.open_loop_margin_s is not None:
                until = min(until, self._timer_end_s(stride) - 2e-9)
        return until

    # --- internals -------------------------------------------------------------------------
    def _pulled_off(self) -> bool:
        return self.posture is not None and self.posture.pulled_off(self.held())

    def _axially_loaded(self) -> bool:
        return self.posture is not None and self.posture.axially_loaded(self.held())

    def _overlap_steps(self) -> int:
        """Steps of a stride that run with the next stride's first steps: the overlap, or
        axially loaded the axial one where that is set (>= 0) and differs."""
        if self.overlap_axial >= 0 and self.overlap_axial != self.overlap \
                and self._axially_loaded():
            return self.overlap_axial
        return self.overlap

    def _reported(self, stride: _Stride) -> bool:
        """The watchdog already reported this stride's current step."""
        return bool(self.stalled) and self.stalled[-1][1:] == (stride.number, stride.step)

    def _timer_end_s(self, stride: _Stride) -> float:
        """Open loop: when ``stride``'s current step ends (s), its lowering time plus
        ``open_loop_margin_s`` after the step's start (scaled by the frequency modulation)."""
        lower = max(a.time_s for a in stride.table[stride.step - 1] if a.kind is Kind.LOWER)
        return stride.start_s + (lower + self.open_loop_margin_s) / self.modulation.frequency_scale

    def _new_stride(self, time_s: float) -> None:
        number = (self.strides[-1].number + 1) if self.strides else self.completed_strides + 1
        width, table = self.tables[self._pulled_off()]
        self.strides.append(_Stride(number, 1, time_s, table, width))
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

    def _execute(self, stride: _Stride, time_s: float) -> None:
        """Carry out ``stride``'s due actions: a leg lift / lowering or a segment command
        (shrink and hold scaled by the amplitude modulation, clipped to [0, 1])."""
        p, elapsed = self.params, (time_s - stride.start_s) * self.modulation.frequency_scale
        for k, act in enumerate(stride.table[stride.step - 1]):
            if k in stride.done or act.time_s > elapsed + 1e-9:
                continue
            stride.done.add(k)
            i = act.index
            if act.kind is Kind.LIFT:
                self.leg_lift[i], self.lowered_s[i] = True, np.inf
            elif act.kind is Kind.LOWER:
                self.leg_lift[i] = False
                if self.has_leg[i]:
                    self.lowered_s[i] = time_s
            elif act.kind is Kind.RELAX:
                self.segment_command[i] = p.relax_command
            else:
                if act.kind is Kind.SHRINK and self._lengths is not None:
                    self._ref_length[i] = self._lengths[i - 1]   # the length before the swing
                value = p.shrink_command if act.kind is Kind.SHRINK else p.hold_command
                self.segment_command[i] = min(max(value * self.modulation.amplitude_scale,
                                                  0.0), 1.0)
