"""The result type of a study: a table of measured rows and checks against the thesis."""

from __future__ import annotations

import dataclasses
import os
from typing import Any

from .. import fileio


@dataclasses.dataclass
class Check:
    """One claim: ``measured`` against ``expected`` (a number or a description), ``passed``."""
    claim: str
    expected: str
    measured: str
    passed: bool

    def __post_init__(self) -> None:
        self.passed = bool(self.passed)


@dataclasses.dataclass
class Study:
    """Rows (dicts with SI units in the key names), checks and the thesis source."""
    name: str
    source: str
    rows: list[dict[str, Any]]
    checks: list[Check]
    notes: dict[str, float] = dataclasses.field(default_factory=dict)

    @property
    def passed(self) -> bool:
        return all(c.passed for c in self.checks)

    def to_dict(self) -> dict:
        return {"study": self.name, "source": self.source, "rows": _plain(self.rows),
                "checks": _plain([dataclasses.asdict(c) for c in self.checks]),
                "notes": _plain(self.notes), "passed": bool(self.passed)}

    def format_table(self) -> str:
        lines = [f"study: {self.name}", f"source: {self.source}"]
        if self.rows:
            keys = list(self.rows[0])
            width = [max(len(k), *(len(_fmt(r.get(k))) for r in self.rows)) for k in keys]
            lines.append("  ".join(k.rjust(w) for k, w in zip(keys, width)))
            lines.append("  ".join("-" * w for w in width))
            for r in self.rows:
                lines.append("  ".join(_fmt(r.get(k)).rjust(w) for k, w in zip(keys, width)))
        for key, value in self.notes.items():
            lines.append(f"  {key} = {_fmt(value)}")
        for c in self.checks:
            lines.append(f"[{'PASS' if c.passed else 'FAIL'}] {c.claim}: expected {c.expected}; "
                         f"measured {c.measured}")
        lines.append(f"overall: {'PASS' if self.passed else 'FAIL'}")
        return "\n".join(lines)

    def write_json(self, path: str | os.PathLike) -> None:
        """Write :meth:`to_dict` atomically (:func:`caterpillar_mj.fileio.write_json`)."""
        fileio.write_json(path, self.to_dict())


def _fmt(v) -> str:
    if v is None:
        return "-"
    if isinstance(v, bool):
        return str(v).lower()
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)


def _plain(obj):
    if isinstance(obj, dict):
        return {k: _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if hasattr(obj, "item"):
        return obj.item()
    return obj
