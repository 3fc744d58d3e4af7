"""sim.randomize: per-run parameters drawn from the seed; off by default (seed-independent)."""


import numpy as np
import pytest

import caterpillar_mj as cm
from caterpillar_mj import randomize
from caterpillar_mj.config import ConfigError


def test_off_by_default_and_then_the_seed_changes_nothing():
    config = cm.load_config()
    assert config.sim.randomize.enabled is False
    assert randomize.draw(config, 5) == (config, 0.0)
    trajs = []
    for seed in (0, 1):
        with cm.Simulation(config, seed=seed) as sim:
            assert sim.config is config and sim.initial_noise_m == 0.0
            trajs.append(sim.run(1.0))
    assert np.array_equal(trajs[0].qpos, trajs[1].qpos)


def test_draws_stay_within_the_fractions_and_follow_the_seed():
    config = cm.load_config(overrides=["sim.randomize.enabled=true"])
    r = config.sim.randomize
    draws = [randomize.draw(config, seed) for seed in range(40)]
    assert randomize.draw(config, 3) == draws[3]                       # same seed, same draw
    checks = [("legs", "friction", r.friction_frac), ("masses", "segment_mass_kg", r.bar_mass_frac),
              ("strut", "force_n", r.strut_force_frac),
              ("cable", "stiffness_relaxed_n_m", r.cable_stiffness_frac),
              ("cable", "stiffness_shrunk_n_m", r.cable_stiffness_frac)]
    for section, key, frac in checks:
        base = getattr(getattr(config, section), key)
        factors = np.array([getattr(getattr(c, section), key) / base for c, _ in draws])
        assert np.all(np.abs(factors - 1.0) <= frac + 1e-12), key
        assert len(set(factors.round(12))) == 40, key                   # every seed differs
        assert factors.max() - factors.min() > frac, key               # spans the range
    for c, noise in draws:   # the ratio of the stiffnesses is kept; the drawn config is final
        assert c.cable.stiffness_shrunk_n_m / c.cable.stiffness_relaxed_n_m == pytest.approx(50 / 35)
        assert c.sim.randomize.enabled is False and noise == r.initial_noise_m


def test_seeds_give_distinct_crawls_when_enabled():
    config = cm.load_config(overrides=["sim.randomize.enabled=true"])
    ends = []
    for seed in (0, 1, 2):
        with cm.Simulation(config, seed=seed) as sim:
            assert sim.initial_noise_m == pytest.approx(1e-4)
            ends.append(sim.run(1.5).com_xz_m[-1])
    assert len({tuple(e.round(9)) for e in ends}) == 3


@pytest.mark.parametrize("override, field", [
    ("sim.randomize.friction_frac=1.5", "sim.randomize.friction_frac"),
    ("sim.randomize.initial_noise_m=-1", "sim.randomize.initial_noise_m"),
    ("sim.randomize.color=1", "sim.randomize.color"),
    ("sim.randomize.enabled=3", "sim.randomize.enabled"),
    ("sim.randomize=1", "sim.randomize"),
])
def test_bad_values_name_the_field(override, field):
    with pytest.raises(ConfigError) as err:
        cm.load_config(overrides=[override])
    assert err.value.field == field


@pytest.mark.slow
def test_sweep_over_seeds_gives_distinct_rows_and_the_spread(tmp_path):
    """Randomization on, 10 seeds, two terrains: 10 distinct rows per terrain, and the
    spread table's mean and std are those of the rows."""
    from caterpillar_mj.sweep import load_spec, run_task, terrain_spread

    spec = tmp_path / "s.yaml"
    spec.write_text("duration_s: 3\nseeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]\n"
                    "terrains: [flat, rough]\n"
                    "overrides: {sim.randomize.enabled: true, sim.settle_time_s: 0.5}\n")
    rows = []
    for run in load_spec(spec).runs:
        record = run_task(run.task())
        assert record["status"] == "ok", record["error"]
        rows.append({"terrain": run.terrain, "status": "ok",
                     "velocity_m_s": repr(record["metrics"]["velocity_m_s"]),
                     "distance_m": record["metrics"]["distance_m"]})
    for terrain in ("flat", "rough"):
        mine = [r for r in rows if r["terrain"] == terrain]
        assert len({r["distance_m"] for r in mine}) == 10
    spread = {r["terrain"]: r for r in terrain_spread(rows)}
    v = np.array([float(r["velocity_m_s"]) * 1e3 for r in rows if r["terrain"] == "flat"])
    assert spread["flat"]["runs"] == spread["flat"]["ok"] == 10
    assert spread["flat"]["velocity_mean_mm_s"] == pytest.approx(v.mean())
    assert spread["flat"]["velocity_std_mm_s"] == pytest.approx(v.std(ddof=1))
    assert spread["flat"]["velocity_std_mm_s"] > 0
