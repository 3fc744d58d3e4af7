"""Per-run random model parameters (``sim.randomize``), drawn from the run's seed.

With ``sim.randomize.enabled`` a run's config is the base config with, each drawn once per
run from ``numpy.random.default_rng([seed, 0x72616e64])`` (a stream of its own):

* ``legs.friction`` x U(1 - ``friction_frac``, 1 + ``friction_frac``);
* ``masses.segment_mass_kg`` x U(1 +- ``bar_mass_frac``) (every bar's share of the body mass);
* ``strut.force_n`` x U(1 +- ``strut_force_frac``);
* ``cable.stiffness_relaxed_n_m`` and ``cable.stiffness_shrunk_n_m`` x the same
  U(1 +- ``cable_stiffness_frac``) (their ratio, which fits the thesis's Table 8.2, is kept);

and the initial strut lengths get N(0, ``initial_noise_m``) noise (:class:`Simulation`'s
``initial_noise_m``). The drawn config has ``sim.randomize.enabled: false``: it is the
config that was simulated, so a trajectory's recorded config rebuilds the same model.
Disabled (the default), the config is returned unchanged and the seed changes nothing.
"""

from __future__ import annotations

import numpy as np

from .config import Config

_STREAM = 0x72616E64   # "rand"


def draw(config: Config, seed: int) -> tuple[Config, float]:
    """The run's config and initial strut-length noise (std, m) for ``seed``: ``config``
    unchanged and 0 when ``sim.randomize.enabled`` is false."""
    r = config.sim.randomize
    if not r.enabled:
        return config, 0.0
    rng = np.random.default_rng([int(seed), _STREAM])
    f_friction, f_mass, f_strut, f_cable = (
        1.0 + rng.uniform(-frac, frac) for frac in
        (r.friction_frac, r.bar_mass_frac, r.strut_force_frac, r.cable_stiffness_frac))
    drawn = config.replace(**{
        "legs.friction": config.legs.friction * f_friction,
        "masses.segment_mass_kg": config.masses.segment_mass_kg * f_mass,
        "strut.force_n": config.strut.force_n * f_strut,
        "cable.stiffness_relaxed_n_m": config.cable.stiffness_relaxed_n_m * f_cable,
        "cable.stiffness_shrunk_n_m": config.cable.stiffness_shrunk_n_m * f_cable,
        "sim.randomize.enabled": False,
    })
    return drawn, float(r.initial_noise_m)
