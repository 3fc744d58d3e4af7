"""Engines that step the worlds of one model: one ``MjData``, MuJoCo's C thread pool, or MJWarp.

An engine holds ``nworld`` simulations of one compiled model and exposes their MjData
fields as host (numpy) arrays with a leading world axis, ``engine.field(name)`` of shape
``(nworld, ...)``. The core (:class:`caterpillar_mj.core.Core`) reads and writes those
arrays between calls to :meth:`Engine.step`; nothing else moves state in or out. Two
kinds of field:

* **state** (:data:`STATE_FIELDS`): ``time``, ``qpos``, ``qvel``, ``act``, ``ctrl``,
  ``mocap_pos``, ``eq_active``. Writable; a write is the world's state at its next call.
  ``eq_active`` is float (1.0 on, 0.0 off), as ``mujoco.batch`` binds it.
* **derived** (:data:`DERIVED_FIELDS`): ``ten_length``, ``ten_velocity``, ``site_xpos``,
  ``sensordata``, ``subtree_com``, ``xmat``, ``history`` (the sensors' sample buffers: the
  recorder reads the cable tensions of every step from it). Read-only; after :meth:`Engine.step` they are
  those of the state before the last substep, exactly as ``MjData`` after ``mj_step``, and
  after :meth:`Engine.forward` those of the current state.

:class:`SingleEngine` is one world on one ``MjData`` (the caller's or a
dm-control ``Physics``'s); it alone can run a Python physics callback (the callback law,
:mod:`caterpillar_mj.mjcb`). :class:`MujocoBatchEngine` (``mujoco.batch.Batch``) is
bit-identical to stepping one ``MjData`` per world. The MJWarp engine (``caterpillar_mj.engines.warp``, optional
dependency ``mujoco-warp``) has the same interface.
"""

from __future__ import annotations

from typing import Protocol, Sequence

import mujoco
import numpy as np

from .. import mjcb

#: Fields that are the worlds' state: writable between calls.
STATE_FIELDS = ("time", "qpos", "qvel", "act", "ctrl", "mocap_pos", "eq_active")
#: Fields computed by the engine: read-only host copies.
DERIVED_FIELDS = ("ten_length", "ten_velocity", "site_xpos", "sensordata", "subtree_com", "xmat",
                  "history")


class EngineError(RuntimeError):
    """The engine stopped some worlds (``ids``) with an error (``messages``, one per id)."""

    def __init__(self, ids: Sequence[int], messages: Sequence[str]):
        self.ids, self.messages = [int(i) for i in ids], list(messages)
        super().__init__("; ".join(f"world {i}: {m}" for i, m in zip(self.ids, self.messages)))


class Engine(Protocol):
    """What the core (:class:`caterpillar_mj.core.Core`) needs of an engine (optionally also
    ``warnings()``: MuJoCo's warning counts, which the core's screen then reads)."""

    nworld: int

    def field(self, name: str) -> np.ndarray:
        """Live ``(nworld, ...)`` host array of the MjData field ``name`` (float64)."""

    def set_model_field(self, name: str, values: np.ndarray) -> None:
        """Per-world values ``(nworld, ...)`` of the MjModel field ``name``."""

    def model_field(self, name: str) -> np.ndarray:
        """Live ``(nworld, ...)`` per-world values of the MjModel field ``name`` (writes take
        effect at the next step). Optional: an engine without it has one model for all."""

    def step(self, ids: np.ndarray | None, nstep: int) -> None:
        """Advance worlds ``ids`` (all if None) by ``nstep`` calls to ``mj_step``.

        Raises:
            EngineError: the engine stopped some worlds (their state is that before the call).
        """

    def forward(self, ids: np.ndarray | None = None) -> None:
        """``mj_forward`` of worlds ``ids`` (derived fields of the current state)."""

    def reset(self, ids: np.ndarray | None = None) -> None:
        """Worlds ``ids`` (all if None) to the model's defaults, as ``mj_resetData``."""


class MujocoBatchEngine:
    """``nworld`` worlds on ``mujoco.batch.Batch`` (C threads; the caller's thread included).

    Args:
        model: the compiled model (native backend: a Python physics callback is refused).
        nworld: number of worlds.
        nthread: threads (None or 0: every CPU).
    """

    def __init__(self, model: mujoco.MjModel, nworld: int, nthread: int | None = None):
        import mujoco.batch

        self.nworld = int(nworld)
        self._batch = mujoco.batch.Batch(model, nsim=self.nworld, nthread=int(nthread or 0))
        self._fields: dict[str, np.ndarray] = {}
        for name in STATE_FIELDS + DERIVED_FIELDS:
            self._fields[name] = self._batch.bind(name)

    @property
    def nthread(self) -> int:
        return int(self._batch.nthread)

    def field(self, name: str) -> np.ndarray:
        return self._fields[name]

    def set_model_field(self, name: str, values: np.ndarray) -> None:
        self._batch.expand(name)[:] = values

    def model_field(self, name: str) -> np.ndarray:
        return self._batch.expand(name)

    def step(self, ids: np.ndarray | None, nstep: int) -> None:
        import mujoco.batch

        try:
            self._batch.step(ids, nstep=int(nstep))
        except mujoco.batch.SimulationError as exc:
            raise EngineError(exc.ids, [self._batch.error(int(i)) for i in exc.ids]) from None

    def forward(self, ids: np.ndarray | None = None) -> None:
        self._batch.forward(ids)

    def reset(self, ids: np.ndarray | None = None) -> None:
        """Worlds ``ids`` (all if None) to the model's defaults, as ``mj_resetData`` (the
        solver warm starts included); no forward pass."""
        self._batch.reset(ids, stage=mujoco.mjtStage.mjSTAGE_NONE)

    def get_data(self, world: int) -> mujoco.MjData:
        """A new ``MjData`` holding world ``world``'s state (for rendering)."""
        return self._batch.get_data(int(world))


class SingleEngine:
    """One world on one ``MjData``: the fields are ``(1, ...)`` views of its arrays.

    ``time`` is a ``(1,)`` array that the engine keeps equal to ``data.time``: a value
    written into it goes into ``data`` at the next call, and every call reads ``data.time``
    back; whoever changes ``data.time`` outside the engine calls :meth:`sync`.
    ``eq_active`` is the data's own ``uint8`` array. The only engine with MuJoCo's warning
    counters (:meth:`warnings`) and a Python physics callback (``callback``: step inside
    :func:`caterpillar_mj.mjcb.active`, a reset's forward without it); one world has one
    model, so no per-world model fields.

    Args:
        model, data: the compiled model and its data (not owned).
        callback: the low level is the Python callback law.
    """

    nworld = 1

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, callback: bool = False):
        self.model, self.data, self.callback = model, data, bool(callback)
        self._time = np.array([data.time])
        self._synced = float(data.time)   # the value of _time that data.time holds
        self._fields = {name: getattr(data, name)[None] for name in STATE_FIELDS + DERIVED_FIELDS
                        if name != "time"}
        self._fields["time"] = self._time
        self._warnings = data.warning.number   # a live view of the counters
        self.dispatching = False   # the callback dispatcher is installed for a whole run

    def field(self, name: str) -> np.ndarray:
        return self._fields[name]

    def warnings(self) -> np.ndarray:
        """MuJoCo's warning counts of the data (``mjNWARNING``,)."""
        return self._warnings

    def sync(self) -> None:
        """Take ``data.time`` (after a change of ``data`` outside the engine)."""
        self._time[0] = self._synced = self.data.time

    def _push_time(self) -> None:
        if self._time[0] != self._synced:   # written since the last call
            self.data.time = self._time[0]

    def step(self, ids: np.ndarray | None, nstep: int) -> None:
        m, d = self.model, self.data
        self._push_time()
        try:
            if not self.callback:   # the laws are MuJoCo actuators: no Python callback may run
                if mujoco.get_mjcb_control() is None:
                    mujoco.mj_step(m, d, nstep=nstep)
                else:
                    with mjcb.suspended():
                        mujoco.mj_step(m, d, nstep=nstep)
            elif self.dispatching:
                mujoco.mj_step(m, d, nstep=nstep)
            else:
                with mjcb.active():
                    mujoco.mj_step(m, d, nstep=nstep)
        except mujoco.FatalError as exc:   # e.g. arena (memory) exhausted mid-step
            raise EngineError([0], [str(exc).splitlines()[0]]) from None
        finally:
            self.sync()

    def forward(self, ids: np.ndarray | None = None) -> None:
        """``mj_forward`` with no Python callback (a reset: the law is at rest)."""
        self._push_time()
        with mjcb.suspended():
            mujoco.mj_forward(self.model, self.data)
        self.sync()

    def reset(self, ids: np.ndarray | None = None) -> None:
        mujoco.mj_resetData(self.model, self.data)
        self.sync()

