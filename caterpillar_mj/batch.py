"""Many caterpillars of one model at once: :class:`BatchSimulation`.

N worlds (one per seed) are one :class:`caterpillar_mj.core.Core` on a batch engine
(``mujoco.batch`` on C threads, or MJWarp), with the run loop and recorder of a single
:class:`caterpillar_mj.Simulation`. A failed world stops alone (its trajectory ends with
``failed=True``); the others go on. The laws must be MuJoCo actuators (``controller.backend:
native``); each world then matches the serial native ``Simulation`` of its config and seed
bit for bit.
"""

from __future__ import annotations

from typing import Any, Mapping, Sequence

from .config import Config
from .core import Core, WorldData
from .simulation import Runs, Trajectory, draw_worlds
from .terrain import Terrain

__all__ = ["BatchSimulation", "WorldData"]

class BatchSimulation(Runs):
    """``len(seeds)`` caterpillars of one model, stepped together (see the module docstring).

    Args:
        config: parameters shared by every world (defaults: the package's
            ``caterpillar.yaml``); ``controller.backend`` must be ``native``.
        terrain: terrain string or :class:`Terrain` (one for all worlds).
        seeds: one seed per world: its initial-pose noise and its ``sim.randomize`` draw,
            exactly as ``Simulation(config, terrain, seed)``.
        threads: engine threads (None: every CPU).
        engine: ``mujoco`` (``mujoco.batch``, C threads) or ``warp`` (MJWarp; optional
            dependency ``mujoco-warp``); None: ``config.sim.engine``.
        overrides: optional per-world config overrides, ``{dotted.key: value}`` per world,
            applied after the world's randomization (e.g. one world's ``strut.force_n``).
        initial_noise_m: as :class:`Simulation`'s (m).

    Attributes:
        core: the :class:`caterpillar_mj.core.Core` (``worlds``, ``engine``, ``legs``,
            ``models``, ... also attributes of this object). failed: (W,) bool; errors:
            per world ("" where it has not failed).

    Raises:
        ValueError: no seeds, a callback backend, an unknown engine, or worlds whose configs
            compile to models of different structure (only parameter values may differ).
    """

    def __init__(self, config: Config | None = None, terrain: "str | Terrain" = "flat",
                 seeds: Sequence[int] = (0,), threads: int | None = None,
                 engine: str | None = None,
                 overrides: Sequence[Mapping[str, Any] | None] | None = None,
                 initial_noise_m: float = 0.0):
        seeds = [int(s) for s in seeds]
        if overrides is not None and len(overrides) != len(seeds):
            raise ValueError(f"overrides: expected one per seed ({len(seeds)}), got {len(overrides)}")
        if not seeds:
            raise ValueError("seeds: need at least one seed (one world each)")
        configs, self.initial_noise_m, terrain = draw_worlds(config, terrain, seeds,
                                                             initial_noise_m, overrides)
        if engine == "single":
            raise ValueError("engine: must be one of mujoco, warp, got 'single'")
        core = Core(configs, terrain, engine or configs[0].sim.engine, threads)
        from .control.hierarchy import HighLevelController
        super().__init__(core, [HighLevelController(cfg) for cfg in core.configs], seeds,
                         self.initial_noise_m)
        self.configs, self.terrain, self.models, self.model = (core.configs, core.terrain,
                                                               core.models, core.model)
        self.engine, self.engine_name = core.engine, core.engine_name
        self.expanded_fields, self.index, self.legs = core.expanded_fields, core.index, core.legs
        self.worlds = core.worlds
        self.reset()

    def reset(self) -> None:
        """Every world back to its initial pose (as :meth:`Simulation.reset`)."""
        self._reset_worlds()

    def step(self, n: int = 1) -> None:
        """Advance every live world ``n`` physics steps, the control ticks as they fall due."""
        self._step(n)

    def run(self, duration_s: float, progress: bool = False) -> list[Trajectory]:
        """Simulate ``duration_s`` more seconds; one :class:`Trajectory` per world, recorded
        every ``sim.record_period_s`` (a failed world's ends at its failure, ``failed=True``)."""
        return self._run(duration_s, progress, f"batch of {self.nworld} {self.terrain.label}")
