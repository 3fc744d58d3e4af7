"""An experiment's result (measured beside predicted, with tolerances), its table and its JSON."""

from __future__ import annotations

import dataclasses
import os

import numpy as np

from .. import fileio


@dataclasses.dataclass
class ExperimentResult:
    """Measured and predicted quantities of one experiment (SI units in the key names).

    Attributes:
        experiment: experiment name (one of :data:`EXPERIMENTS`).
        measured: simulated values.
        predicted: analytic (or thesis) values, with the same keys as ``measured``.
        tolerance: absolute tolerance of each key, in the key's unit (flags: 0, must match).
        load: the applied load and commands (SI units in the key names).
        source: the thesis equations, figures or tables the prediction comes from.
        reference: further analytic values for information (not checked).
    """
    experiment: str
    measured: dict[str, float | bool]
    predicted: dict[str, float | bool]
    tolerance: dict[str, float]
    load: dict[str, float] = dataclasses.field(default_factory=dict)
    source: str = ""
    reference: dict[str, float] = dataclasses.field(default_factory=dict)

    def __post_init__(self) -> None:
        if set(self.measured) != set(self.predicted) or set(self.measured) != set(self.tolerance):
            raise ValueError(f"{self.experiment}: measured, predicted and tolerance keys differ: "
                             f"{sorted(set(self.measured) ^ set(self.predicted))}")

    def error(self, key: str) -> float:
        """|measured - predicted| of ``key`` (flags: 0 if equal, else 1)."""
        m, p = self.measured[key], self.predicted[key]
        if isinstance(p, bool) or isinstance(m, bool):
            return 0.0 if bool(m) == bool(p) else 1.0
        return abs(float(m) - float(p))

    def within(self, key: str) -> bool:
        """True if ``key`` is within its tolerance (flags must be equal)."""
        if isinstance(self.predicted[key], bool):
            return self.error(key) == 0.0
        return self.error(key) <= self.tolerance[key]

    @property
    def passed(self) -> bool:
        """True if every quantity is within its tolerance."""
        return all(self.within(k) for k in self.measured)

    def to_dict(self) -> dict:
        """Plain JSON-serialisable dict (``passed`` added per key and overall)."""
        plain = lambda d: {k: (bool(v) if isinstance(v, (bool, np.bool_)) else float(v))
                           for k, v in d.items()}
        return {"experiment": self.experiment, "measured": plain(self.measured),
                "predicted": plain(self.predicted), "tolerance": plain(self.tolerance),
                "within_tolerance": {k: self.within(k) for k in self.measured},
                "passed": self.passed, "load": plain(self.load), "source": self.source,
                "reference": plain(self.reference)}


def format_table(result: ExperimentResult) -> str:
    """Measured vs predicted as a fixed-width text table, one row per quantity."""
    head = f"{'quantity':<24} {'measured':>13} {'predicted':>13} {'|error|':>11} {'tolerance':>11}  "
    lines = [f"segment experiment: {result.experiment}", f"source: {result.source}", head,
             "-" * len(head)]
    for key in result.measured:
        m, p = result.measured[key], result.predicted[key]
        ok = "PASS" if result.within(key) else "FAIL"
        if isinstance(p, bool):
            lines.append(f"{key:<24} {str(bool(m)):>13} {str(bool(p)):>13} {'':>11} {'':>11}  {ok}")
        else:
            lines.append(f"{key:<24} {m:>13.6g} {p:>13.6g} {result.error(key):>11.3g} "
                         f"{result.tolerance[key]:>11.3g}  {ok}")
    for key, value in result.reference.items():
        lines.append(f"  {key} = {value:.6g}")
    lines.append("load: " + ", ".join(f"{k} = {v:.6g}" for k, v in result.load.items()))
    lines.append(f"overall: {'PASS' if result.passed else 'FAIL'}")
    return "\n".join(lines)


def write_json(result: ExperimentResult, path: str | os.PathLike) -> None:
    """Write ``result.to_dict()`` to ``path`` atomically (temporary file, then rename)."""
    fileio.write_json(path, result.to_dict())
