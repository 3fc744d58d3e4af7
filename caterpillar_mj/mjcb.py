"""The one place that touches MuJoCo's process-global ``mjcb_control`` slot.

``mujoco.set_mjcb_control`` holds a single callback for every model in the process, and while any
Python callback is installed no model can be compiled (docs/mujoco_notes.md). So one dispatcher
routes each call to the controller registered for the ``MjData`` it is called with, and it is
installed only for the duration of a step call (:func:`active`) and restored afterwards. Several
simulations, dm-control environments, model compilation and renderers in one process keep working.
"""

from __future__ import annotations

import contextlib
import threading
from typing import Callable, Iterator

import mujoco

ControlFn = Callable[[mujoco.MjModel, mujoco.MjData], None]


class _Dispatcher:
    """Routes ``mjcb_control`` calls by ``MjData`` address."""

    def __init__(self) -> None:
        self._controllers: dict[int, ControlFn] = {}
        self._lock = threading.RLock()
        self._depth = 0

    def __call__(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        fn = self._controllers.get(data._address)
        if fn is not None:
            fn(model, data)

    def register(self, data: mujoco.MjData, fn: ControlFn) -> None:
        self._controllers[data._address] = fn

    def unregister(self, data: mujoco.MjData) -> None:
        self._controllers.pop(data._address, None)

    def is_registered(self, data: mujoco.MjData) -> bool:
        return data._address in self._controllers

    @contextlib.contextmanager
    def installed(self, fn: "ControlFn | None") -> Iterator[None]:
        """``fn`` (or no callback) in MuJoCo's slot for a ``with`` block; the previous after."""
        with self._lock:
            previous = mujoco.get_mjcb_control()
            mujoco.set_mjcb_control(fn)
            try:
                yield
            finally:
                mujoco.set_mjcb_control(previous)

    def active(self) -> contextlib.AbstractContextManager[None]:
        return self.installed(self)

    def suspended(self) -> contextlib.AbstractContextManager[None]:
        return self.installed(None)


_DISPATCHER = _Dispatcher()

register = _DISPATCHER.register
unregister = _DISPATCHER.unregister
is_registered = _DISPATCHER.is_registered


def active() -> contextlib.AbstractContextManager[None]:
    """Install the dispatcher for the duration of a ``with`` block (a step call)."""
    return _DISPATCHER.active()


def suspended() -> contextlib.AbstractContextManager[None]:
    """Remove any Python control callback for the duration of a ``with`` block (compilation)."""
    return _DISPATCHER.suspended()
