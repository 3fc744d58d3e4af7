"""What a trajectory and a state record of the element forces is what the physics applied.

The Manduca body (models/manduca.yaml) is the case: its cables and struts have different
dampings (cable.damping_n_s_m 0.5, strut.damping_n_s_m 0.1 N s/m), so a law that takes
one damping for both records a wrong strut force. The reference for a cable tension is
MuJoCo's own force on the tendon in that step: every actuator on the cable's tendon summed
and clamped to the tendon's actuator force range, read from ``MjData.actuator_force``
after each single ``mj_step``, independently of the tension sensors the recorder reads.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

import caterpillar_mj as cm
from caterpillar_mj import laws, views

BACKENDS = ("callback", "native")


def _manduca(backend: str):
    return cm.load_config("manduca", overrides={"controller.backend": backend})


def _tendon_forces_n(model: mujoco.MjModel, data: mujoco.MjData, ix: views.ModelIndex) -> np.ndarray:
    """(2N,) cable tensions (N) from the actuator forces MuJoCo computed in the last step."""
    on_tendon = model.actuator_trntype == mujoco.mjtTrn.mjTRN_TENDON
    total = np.array([data.actuator_force[on_tendon & (model.actuator_trnid[:, 0] == t)].sum()
                      for t in ix.cable_tendon])
    lo, hi = model.tendon_actfrcrange[ix.cable_tendon].T
    return -np.clip(total, lo, hi)


def test_the_dampings_differ_in_the_manduca_body():
    config = _manduca("callback")
    assert config.cable.damping_n_s_m == 0.5 and config.strut.damping_n_s_m == 0.1
    law = laws.ElementLaw.from_config(config)
    assert (law.cable_damping_n_s_m, law.strut_damping_n_s_m) == (0.5, 0.1)


@pytest.mark.parametrize("backend", BACKENDS)
def test_recorded_tension_is_the_tension_the_step_applied(backend):
    """Every sample of a 3 s Manduca crawl (8 physics steps apart) against a second run of
    the same config stepped one physics step at a time: the sampled tension is the force of
    the step before the sample, and the sample's extremes are those of the 8 steps since the
    previous sample (1e-12 N). The sample at the reset state is what the first step applies."""
    config = _manduca(backend)
    with cm.Simulation(config, "flat") as sim:
        traj = sim.run(3.0)
    per = config.sim.steps_per_record
    assert per == 8 and traj.cable_tension_max_n.shape == traj.cable_tension_n.shape
    steps = []
    with cm.Simulation(config, "flat") as sim:
        for _ in range((len(traj.time_s) - 1) * per):
            sim.step(1)
            steps.append(_tendon_forces_n(sim.model, sim.data, sim.index))
    steps = np.array(steps).reshape(len(traj.time_s) - 1, per, -1)
    assert np.abs(traj.cable_tension_n[1:] - steps[:, -1]).max() < 1e-12
    assert np.abs(traj.cable_tension_max_n[1:] - steps.max(1)).max() < 1e-12
    assert np.abs(traj.cable_tension_min_n[1:] - steps.min(1)).max() < 1e-12
    assert np.abs(traj.cable_tension_n[0] - steps[0, 0]).max() < 1e-12
    # the extremes are not the samples: the muscles' transients are faster than 10 ms
    assert (traj.cable_tension_max_n - traj.cable_tension_n).max() > 1e-4


@pytest.mark.parametrize("backend", BACKENDS)
def test_state_tension_is_the_applied_tension(backend):
    """``Simulation.state()`` after a step reads the same tension as the step applied, and
    the old reading (the law with the filter state after the step) would differ."""
    config = _manduca(backend)
    with cm.Simulation(config, "flat") as sim:
        sim.run(1.0)
        for _ in range(40):
            sim.step(1)
            applied = _tendon_forces_n(sim.model, sim.data, sim.index)
            state = sim.state()
            assert np.abs(state.cable_tension_n - applied).max() < 1e-12
        law_after = laws.cable_tension_n(state.cable_length_m, state.cable_velocity_m_s,
                                         sim.low.filtered_commands(sim.time_s), sim.low.law)
        assert np.abs(law_after - applied).max() > 1e-6


@pytest.mark.parametrize("backend", BACKENDS)
def test_recorded_strut_force_has_the_strut_damping(backend):
    """The strut law F = F_s0 - C_strut v (thesis 7.1) with the strut's own C (0.1 N s/m),
    v the strut velocity at the sample, in every sample of a 3 s crawl and in the state;
    with the cable's C (0.5) the record would be off by more than 0.1 mN."""
    config = _manduca(backend)
    fs0, c_strut, c_cable = config.strut.force_n, config.strut.damping_n_s_m, config.cable.damping_n_s_m
    with cm.Simulation(config, "flat") as sim:
        traj = sim.run(3.0)
    velocities = []
    with cm.Simulation(config, "flat") as sim:
        for _ in range(len(traj.time_s) - 1):
            sim.step(config.sim.steps_per_record)
            velocities.append(views.strut_velocities_m_s(sim.index, sim.data))
        state = sim.state()
    v = np.array(velocities)
    assert np.abs(traj.strut_force_n[1:] - (fs0 - c_strut * v)).max() < 1e-15
    assert np.abs(traj.strut_force_n[1:] - (fs0 - c_cable * v)).max() > 1e-4
    assert np.abs(state.strut_force_n - (fs0 - c_strut * v[-1])).max() < 1e-15


@pytest.mark.parametrize("backend", BACKENDS)
def test_native_strut_actuator_uses_the_strut_damping(backend):
    """The physics' own strut damping (native: the actuator's velocity bias; callback: the
    slide joint's damping) is strut.damping_n_s_m, as the recorded law now says."""
    config = _manduca(backend)
    model = cm.build_model(config)
    ix = views.ModelIndex.from_model(model)
    if backend == "native":
        assert np.allclose(model.actuator_biasprm[ix.strut_act, 2], -config.strut.damping_n_s_m)
    else:
        assert np.allclose(model.dof_damping[ix.slide_dof], config.strut.damping_n_s_m)
