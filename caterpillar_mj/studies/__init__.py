"""Studies of thesis claims that need more than one simulation (sweeps, ablations, scaling).

Each study returns a :class:`~caterpillar_mj.studies.common.Study`: a table of measured rows
and a list of checks (claim, prediction, measurement, verdict), printed by
``caterpillar-mj study NAME`` and written as JSON with ``--json``.

==================  ==========================================================  ===============
study               what is measured                                            thesis
==================  ==========================================================  ===============
constant-force      constant-force cables (K -> 0) have no restoring stiffness;  6.1.1, 6.1.4
                    under a bending torque the segment folds below
                    K_crit = 2 M / b^2 (eq. 6.16 has no solution there)
grounded-chain      a grounded chain, L8 lifted, H7 bent: K_M x1 / x20 / x100,   6.3.3, Fig 6.17
                    rigid legs (vs a linear model) and the leg servo
tetanic-table       Table 8.2 both rows: model cable (calibrated) and muscle     8.3, Table 8.2
strut-threshold     crawl vs strut force F_s0 x0.1 .. x3: the threshold          8.5.2
ablation            contact feedback on / off (timed CPG) on flat, vertical,     9.2
                    upside down
scaling             geometry.scale k = 0.5 .. 2: similarity and same-F_s0 runs   abstract, 9.2
==================  ==========================================================  ===============
"""

from .common import Check, Study

__all__ = ["Check", "STUDIES", "Study", "run_study"]

#: study name -> module (each has ``run(config) -> Study``)
STUDIES = {"constant-force": "constant_force", "grounded-chain": "chain",
           "tetanic-table": "tetanic_table", "strut-threshold": "strut_threshold",
           "ablation": "ablation", "scaling": "scaling", "schedule": "schedule"}


def run_study(name: str, config):
    """Run the study called ``name`` (one of :data:`STUDIES`)."""
    import importlib

    if name not in STUDIES:
        raise ValueError(f"study: {name!r} is not one of {', '.join(STUDIES)}")
    return importlib.import_module(f".{STUDIES[name]}", __name__).run(config)
