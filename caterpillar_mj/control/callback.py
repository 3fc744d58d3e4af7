"""Alias of :mod:`caterpillar_mj.mjcb` (the one owner of MuJoCo's control-callback slot)."""

from ..mjcb import active, is_registered, register, suspended, unregister  # noqa: F401
