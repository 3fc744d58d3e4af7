"""The experiments by name and ``caterpillar-mj segment EXPERIMENT [--json FILE]``."""

from __future__ import annotations

import pathlib
from typing import Callable, Mapping

from ..config import Config
from .results import ExperimentResult, format_table, write_json
from .statics import axial, bending_force, bending_torque, equilibrium
from .tetanus import tetanic


EXPERIMENTS = ("equilibrium", "axial", "bending-torque", "bending-force", "tetanic")
RUNNERS: Mapping[str, Callable[[Config], ExperimentResult]] = {
    "equilibrium": equilibrium, "axial": axial, "bending-torque": bending_torque,
    "bending-force": bending_force, "tetanic": tetanic}


def run_experiment(name: str, config: Config) -> ExperimentResult:
    """Run the experiment called ``name`` (one of :data:`EXPERIMENTS`) with its default load."""
    if name not in RUNNERS:
        raise ValueError(f"experiment: {name!r} is not one of {', '.join(EXPERIMENTS)}")
    return RUNNERS[name](config)


def cli_segment(args, config: Config) -> int:
    """``caterpillar-mj segment EXPERIMENT [--json FILE]``. Prints measured vs predicted with
    PASS/FAIL per quantity and writes ``--json`` atomically. Returns 0 whenever the experiment ran
    (a FAIL is a finding about the model, reported in the table and in the JSON ``passed`` fields,
    not a failure of the command); a diverging simulation raises :class:`SimulationError` (exit code
    1 in the CLI)."""
    if args.json is not None and not pathlib.Path(args.json).resolve().parent.is_dir():
        raise ValueError(f"--json: folder {pathlib.Path(args.json).resolve().parent} does not exist")
    result = run_experiment(args.experiment, config)
    print(format_table(result))
    if args.json is not None:
        write_json(result, args.json)
    return 0
