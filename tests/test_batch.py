"""Batched worlds (caterpillar_mj.batch): each world of a BatchSimulation is the serial
native-backend Simulation of its config and seed.

``mujoco.batch`` is bit-identical to one MjData per world and the controller is the same
code on the world's rows (the legs of all worlds in one LegBank), so the bound below
(1 nm after 20 s; measured 0) leaves room for rounding only.
"""

import mujoco
import numpy as np
import pytest

import caterpillar_mj as cm
from caterpillar_mj.batch import BatchSimulation
from caterpillar_mj.metrics import compute_metrics

from shared_runs import shared

POSITION_BOUND_M = 1e-9


def _native(randomize=True):
    return cm.load_config(overrides={"controller.backend": "native",
                                     "sim.randomize.enabled": randomize})


SEEDS = (0, 1, 2, 3, 4, 5, 6, 7)
MANDUCA_SEEDS = (0, 1, 2, 3)
DURATION_S = 20.0


def _thesis_batch(terrain: str):
    """The 8 randomized native worlds on ``terrain``, 20 s: (trajectories, expanded fields)."""
    # flat on two C threads, the wall on one (a batch is bit-identical either way)
    batch = BatchSimulation(_native(), terrain, list(SEEDS), threads=2 if terrain == "flat" else 1)
    return batch.run(DURATION_S), list(batch.expanded_fields)


def _serial(config_name: str, terrain: str, seed: int):
    """The serial native-backend simulation of one world of a batch (same config and seed)."""
    config = (_native() if config_name == "caterpillar" else
              cm.load_config(config_name, overrides={"controller.backend": "native",
                                                     "sim.randomize.enabled": True}))
    with cm.Simulation(config, terrain, seed=seed) as sim:
        return sim.run(DURATION_S)


def _manduca_batch(terrain: str):
    """The 4 randomized Manduca worlds on ``terrain``, 20 s, and the most worlds whose
    cable commands the gravity reflex bent in one call (``gravity.bend_many``)."""
    from caterpillar_mj.control import gravity
    rows, bend_many = [], gravity.bend_many
    gravity.bend_many = lambda reflexes, commands: rows.append(len(reflexes)) or bend_many(
        reflexes, commands)
    try:
        config = cm.load_config("manduca", overrides={"controller.backend": "native",
                                                      "sim.randomize.enabled": True})
        trajs = BatchSimulation(config, terrain, list(MANDUCA_SEEDS), threads=1).run(DURATION_S)
    finally:
        gravity.bend_many = bend_many
    return trajs, max(rows, default=0)


@pytest.mark.slow
@pytest.mark.parametrize("terrain", ["flat", "vertical"])
def test_randomized_worlds_differ(terrain):
    trajs, expanded = shared(_thesis_batch, terrain)
    assert expanded, "randomized worlds must differ in their model fields"
    strides = {round(compute_metrics(tr)[0]["stride_length_m"], 9) for tr in trajs}
    assert len(strides) > 1, "different seeds (randomized parameters) must crawl differently"


@pytest.mark.slow
@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("terrain", ["flat", "vertical"])
def test_each_world_matches_the_serial_simulation(terrain, seed):
    tr = shared(_thesis_batch, terrain)[0][seed]
    ref = _serial("caterpillar", terrain, seed)
    assert not ref.failed and not tr.failed
    assert tr.qpos.shape == ref.qpos.shape
    assert np.abs(tr.qpos - ref.qpos).max() <= POSITION_BOUND_M
    assert np.abs(tr.cable_tension_n - ref.cable_tension_n).max() <= 1e-6
    assert tr.events == ref.events
    # what the controller recorded (the batch logs it per world only when it changes)
    for key in ("cable_command", "cpg_step", "stride", "grip_state", "leg_lift_command",
                "eq_active", "foot_contact"):
        np.testing.assert_array_equal(getattr(tr, key), getattr(ref, key), err_msg=key)
    m_ref, seg_ref = compute_metrics(ref)
    m, seg = compute_metrics(tr)
    assert m["strides"] == m_ref["strides"] >= 5
    for key, value in m_ref.items():   # every chapter-8 measure
        assert m[key] == pytest.approx(value, rel=1e-9, abs=1e-12, nan_ok=True), key
    assert [s["duty_factor"] for s in seg] == pytest.approx(
        [s["duty_factor"] for s in seg_ref], rel=1e-9)


MANDUCA_TERRAINS = ["vertical", "upside_down"]


@pytest.mark.slow
@pytest.mark.parametrize("terrain", MANDUCA_TERRAINS)
def test_manduca_batch_bends_several_worlds_in_one_call(terrain):
    """The wave gait's gravity sense and reflex run for all worlds at once in a batch
    (control.gravity), on a wall and a ceiling where the reflex acts."""
    assert shared(_manduca_batch, terrain)[1] > 1, "the batch must bend several worlds in one call"


@pytest.mark.slow
@pytest.mark.parametrize("seed", MANDUCA_SEEDS)
@pytest.mark.parametrize("terrain", MANDUCA_TERRAINS)
def test_manduca_worlds_match_the_serial_simulation(terrain, seed):
    """Each Manduca world of a batch is still its serial simulation (the default run-up of
    the 61 mm body on the wall is 75 mm)."""
    tr = shared(_manduca_batch, terrain)[0][seed]
    ref = _serial("manduca", terrain, seed)
    assert not ref.failed and not tr.failed
    assert np.abs(tr.qpos - ref.qpos).max() <= POSITION_BOUND_M
    assert tr.events == ref.events
    np.testing.assert_array_equal(tr.cable_command, ref.cable_command)
    assert compute_metrics(tr)[0]["strides"] == compute_metrics(ref)[0]["strides"] >= 3


def test_a_divergent_world_fails_alone():
    overrides = [None, {"strut.force_n": 1e9}, None]
    batch = BatchSimulation(_native(), "flat", [0, 1, 2], threads=2, overrides=overrides)
    trajs = batch.run(3.0)
    assert [t.failed for t in trajs] == [False, True, False]
    assert "diverged" in trajs[1].error and trajs[1].time_s[-1] < 0.1
    assert trajs[0].time_s[-1] == pytest.approx(3.0) and trajs[2].time_s[-1] == pytest.approx(3.0)
    with cm.Simulation(_native(), "flat", seed=0) as sim:   # the others are unaffected
        np.testing.assert_array_equal(trajs[0].qpos, sim.run(3.0).qpos)
    assert batch.failed.tolist() == [False, True, False]


def test_bad_arguments_name_the_field():
    with pytest.raises(ValueError, match="^controller.backend"):
        BatchSimulation(cm.load_config(), "flat", [0])
    with pytest.raises(ValueError, match="^seeds"):
        BatchSimulation(_native(), "flat", [])
    with pytest.raises(ValueError, match="^overrides"):
        BatchSimulation(_native(), "flat", [0, 1], overrides=[None])
    with pytest.raises(ValueError, match="^engine"):
        BatchSimulation(_native(), "flat", [0], engine="cuda")
    with pytest.raises(ValueError, match="^duration_s"):
        BatchSimulation(_native(), "flat", [0]).run(-1.0)


def test_warp_quaternion_to_xmat_matches_mujoco():
    """mujoco-warp >= 4.2 has no ``xmat``: the engine derives it from ``xquat``; the
    conversion equals ``mju_quat2Mat`` (it needs no mujoco-warp, so it runs everywhere)."""
    from caterpillar_mj.engines.warp import _quat_to_mat

    rng = np.random.default_rng(3)
    quats = rng.normal(size=(2, 5, 4))
    quats /= np.linalg.norm(quats, axis=-1, keepdims=True)
    mats = _quat_to_mat(quats)
    assert mats.shape == (2, 5, 9)
    for q, m in zip(quats.reshape(-1, 4), mats.reshape(-1, 9)):
        ref = np.zeros(9)
        mujoco.mju_quat2Mat(ref, q)
        np.testing.assert_allclose(m, ref, atol=1e-15)
