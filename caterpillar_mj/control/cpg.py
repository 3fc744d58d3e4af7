"""Level 1: the central pattern generator (thesis 7.3.1, docs/equations.md section 8).

A stride is 9 steps (N + 1 for N segments). Step k ends when its leg touches down
(step 1: L0; step k: L(k-1)) and the next step begins at once: transitions are
triggered by touchdown, never by a clock. (Ablation of thesis 9.2: with
``cpg.contact_feedback`` false each step instead ends ``open_loop_margin_s`` after its
leg is commanded down, whether or not it has landed.) Within a step, commands are timed from
the step's start and cut short when the step ends. The next stride begins when
L(N-2) touches down (L6 for 8 segments), so consecutive strides overlap.

The step table is data: :func:`step_table` returns, per step, a tuple of
:class:`Action` rows. The CPG emits a *level-1 command* per segment (the same for
both cables; ``None`` while the segment is in stance) and a lift command per leg.
"""

from __future__ import annotations

import dataclasses
import math
import enum
from typing import Sequence

import numpy as np

from ..config import ConfigError, Cpg, ThesisCpg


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

    It is the wave of 3 segments (:func:`wave_table`): stage 1 (step 1) lifts L0, L1, L2 and
    shrinks H1-H3; stage 2 (steps 2 .. N-2) relaxes H(k-1), lifts L(k+1), shrinks H(k+2),
    holds H(k), H(k+1) and lowers L(k-1); stage 3 (steps N-1 .. N+1) is the same rule
    without legs or segments past the head, except that step N-1 relaxes ``lift_delay_s``
    and lowers ``lower_delay_step7_s`` into the step (docs/equations.md section 8).
    """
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
    done: set[int] = dataclasses.field(default_factory=set)   # indices of executed actions


class Modulation:
    """Bounded modulation of the pattern (dm-control ``hierarchy`` action mode): the owner
    of the tempo.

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


class StrideBook:
    """Stride bookkeeping shared by the thesis CPG and the wave generator (:mod:`.wave`):
    the active strides, their phase, the watchdog, and how a timed action is applied.

    Subclasses set ``n``, ``params`` (the ``cpg`` section) and ``modulation``.
    """

    def _reset_strides(self) -> None:
        self.strides: list = []
        self.started = False
        self.completed_strides = 0
        self.segment_command: list[float | None] = [None] * (self.n + 1)   # index 1..N
        self.leg_lift = np.zeros(self.n + 1, dtype=bool)
        self.stalled: list[tuple[float, int, int]] = []   # (time, stride, step) watchdog reports
        self.step_starts: list[tuple[float, int, int]] = []  # (time, stride, step)

    def phase(self) -> tuple[int, int]:
        """(step, stride number) of the newest stride; (0, completed strides) before one."""
        if not self.strides:
            return 0, self.completed_strides
        s = self.strides[-1]
        return s.step, s.number

    def end_swing(self, segment: int) -> None:
        """Segment ``segment`` entered stance (its anterior leg touched down)."""
        self.segment_command[segment] = None

    def _begin(self, time_s: float) -> bool:
        """Start the first stride once ``start_s`` is reached; False before that."""
        if not self.started:
            if time_s + 1e-12 < self.start_s:
                return False
            self.started = True
            self._new_stride(time_s)
        return True

    def _watch(self, stride, time_s: float) -> None:
        """The watchdog: report ``stride``'s step once it lasts longer than ``watchdog_s``."""
        if time_s - stride.start_s > self.params.watchdog_s and not self._reported(stride):
            self.stalled.append((time_s, stride.number, stride.step))

    def _reported(self, stride) -> bool:
        """The watchdog already reported this stride's current step."""
        return bool(self.stalled) and self.stalled[-1][1:] == (stride.number, stride.step)

    def _timed_until_s(self, stride, step_actions) -> float:
        """The earliest time (s) at which ``stride``'s pending actions of its current step
        (``step_actions``) or its watchdog can change anything (conservative by 2 ns)."""
        until, freq = math.inf, self.modulation.frequency_scale
        pending = [act.time_s for k, act in enumerate(step_actions) if k not in stride.done]
        if pending:
            until = min(until, stride.start_s + (min(pending) - 1e-9) / freq - 1e-9)
        if not self._reported(stride):
            until = min(until, stride.start_s + self.params.watchdog_s - 1e-9)
        return until

    def _apply(self, act: Action) -> None:
        """Carry out one timed action: a leg lift / lowering or a segment command (shrink and
        hold scaled by the amplitude modulation, clipped to [0, 1])."""
        p = self.params
        if act.kind is Kind.LIFT:
            self.leg_lift[act.index] = True
        elif act.kind is Kind.LOWER:
            self.leg_lift[act.index] = False
        elif act.kind is Kind.RELAX:
            self.segment_command[act.index] = p.relax_command
        else:
            value = p.shrink_command if act.kind is Kind.SHRINK else p.hold_command
            self.segment_command[act.index] = min(max(value * self.modulation.amplitude_scale,
                                                      0.0), 1.0)


class CentralPatternGenerator(StrideBook):
    """Level 1: contact-triggered strides.

    Args:
        n_segments: N (>= 4).
        params: the ``cpg`` config section of the thesis gait.
        start_s: time of the first stride's start (s).
    """

    def __init__(self, n_segments: int, params: ThesisCpg, start_s: float = 0.2):
        self.n = n_segments
        self.params = params
        self.table = step_table(n_segments, params)
        self.start_s = start_s
        self.modulation = Modulation()
        self.reset()

    def reset(self) -> None:
        self._reset_strides()

    def update(self, time_s: float, touchdowns: Sequence[int]) -> None:
        """Advance steps on touchdown, then execute the due actions of every active stride."""
        if not self._begin(time_s):
            return
        if self.params.contact_feedback:
            for leg in touchdowns:
                for stride in list(self.strides):
                    if end_leg(stride.step) == leg:
                        self._advance(stride, time_s)
        else:   # ablation: each step ends on a timer (its lowering time + a margin)
            for stride in list(self.strides):
                while stride in self.strides and time_s + 1e-9 >= self._timer_end_s(stride):
                    self._advance(stride, self._timer_end_s(stride))
        for stride in self.strides:
            self._execute(stride, time_s)
            self._watch(stride, time_s)

    def quiet_until_s(self) -> float:
        """A time (s) before which :meth:`update` without touchdowns changes nothing: no timed
        action falls due, no watchdog report, no first stride (conservative by 2 ns)."""
        if not self.started:
            return self.start_s - 1e-12 - 1e-9
        until = math.inf
        for stride in self.strides:
            until = min(until, self._timed_until_s(stride, self.table[stride.step - 1]))
            if not self.params.contact_feedback:
                until = min(until, self._timer_end_s(stride) - 2e-9)
        return until

    def _timer_end_s(self, stride: _Stride) -> float:
        """Open loop: when ``stride``'s current step ends (s), its lowering time plus
        ``open_loop_margin_s`` after the step's start (scaled by the frequency modulation)."""
        lower = max(a.time_s for a in self.table[stride.step - 1] if a.kind is Kind.LOWER)
        return stride.start_s + (lower + self.params.open_loop_margin_s) / self.modulation.frequency_scale

    def _new_stride(self, time_s: float) -> None:
        number = (self.strides[-1].number + 1) if self.strides else self.completed_strides + 1
        stride = _Stride(number, 1, time_s)
        self.strides.append(stride)
        self.step_starts.append((time_s, number, 1))

    def _advance(self, stride: _Stride, time_s: float) -> None:
        if stride.step == self.n + 1:
            self.strides.remove(stride)
            self.completed_strides = max(self.completed_strides, stride.number)
            return
        stride.step += 1
        stride.start_s = time_s
        stride.done = set()
        self.step_starts.append((time_s, stride.number, stride.step))
        if stride.step == self.n:   # L(N-2) touched down: the next stride begins
            self._new_stride(time_s)

    def _execute(self, stride: _Stride, time_s: float) -> None:
        elapsed = (time_s - stride.start_s) * self.modulation.frequency_scale
        for k, act in enumerate(self.table[stride.step - 1]):
            if k in stride.done or act.time_s > elapsed + 1e-9:
                continue
            stride.done.add(k)
            self._apply(act)
