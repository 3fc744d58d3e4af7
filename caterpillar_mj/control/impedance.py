"""Alias of :mod:`caterpillar_mj.laws` (the element laws live there)."""

from ..laws import *  # noqa: F401,F403
from ..laws import ElementLaw  # noqa: F401
