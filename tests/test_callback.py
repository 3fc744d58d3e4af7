"""The one process-global control callback (docs/mujoco_notes.md, "The control callback").

Several simulations with different parameters must each follow their own controller, and
models must still compile between steps while simulations exist.
"""

import mujoco
import numpy as np
import pytest

import caterpillar_mj as cm
from caterpillar_mj import mjcb

N_STEPS = 600        # 0.3 s: several control periods and ~60 cable time constants
CHUNK = 37           # deliberately not a multiple of the control period (5 steps)


def _make(force_n):
    config = cm.load_config(overrides={"geometry.n_segments": 2, "strut.force_n": force_n})
    sim = cm.Simulation(config, high_level=None)
    sim.set_cable_commands([0.6, 0.2, 0.1, 0.5])
    sim.set_leg_commands([False, True, False])
    return sim


def _trajectory(sim, between=None):
    out = []
    done = 0
    while done < N_STEPS:
        k = min(CHUNK, N_STEPS - done)
        sim.step(k)
        done += k
        out.append(sim.data.qpos.copy())
        if between is not None:
            between()
    return np.array(out)


@pytest.fixture(scope="module")
def solo():
    """Each simulation stepped alone (reference trajectories)."""
    result = {}
    for force in (0.08, 0.12):
        with _make(force) as sim:
            result[force] = _trajectory(sim)
    return result


def test_parameters_change_the_trajectory(solo):
    """Sanity: F_s0 = 0.08 N and 0.12 N give different motions, so the test below can fail."""
    assert np.abs(solo[0.08] - solo[0.12]).max() > 1e-6


def test_alternating_simulations_match_solo_runs(solo):
    """Two simulations stepped alternately give bit-identical qpos to each stepped alone."""
    a, b = _make(0.08), _make(0.12)
    try:
        qa, qb = [], []
        done = 0
        while done < N_STEPS:
            k = min(CHUNK, N_STEPS - done)
            a.step(k)
            qa.append(a.data.qpos.copy())
            b.step(k)
            qb.append(b.data.qpos.copy())
            done += k
    finally:
        a.close()
        b.close()
    assert np.array_equal(np.array(qa), solo[0.08])
    assert np.array_equal(np.array(qb), solo[0.12])


def test_compile_between_steps_while_simulations_exist(solo):
    """docs/mujoco_notes.md: compiling fails while a Python callback is installed. A model compiles
    between steps (no callback left installed) and stepping goes on bit-identically."""
    compiled = []
    other = _make(0.12)

    def compile_one():
        assert mujoco.get_mjcb_control() is None
        compiled.append(cm.build_model(cm.load_config(overrides={"geometry.n_segments": 1})))
        mujoco.MjModel.from_xml_string("<mujoco><worldbody><body><freejoint/>"
                                       "<geom size='0.1'/></body></worldbody></mujoco>")

    try:
        with _make(0.08) as sim:
            q = _trajectory(sim, between=compile_one)
    finally:
        other.close()
    assert len(compiled) == int(np.ceil(N_STEPS / CHUNK))
    assert compiled[-1].nbody > 0
    assert np.array_equal(q, solo[0.08])


def test_close_unregisters_and_callback_is_restored():
    """A closed simulation is no longer dispatched to; the slot is restored after each step."""
    sim = _make(0.08)
    assert mjcb.is_registered(sim.data)
    sim.step(3)
    assert mujoco.get_mjcb_control() is None
    sim.close()
    assert not mjcb.is_registered(sim.data)
    with pytest.raises(RuntimeError):
        sim.step(1)
