"""Native backend (issue 8): the element laws as MuJoCo actuators give the callback's crawl.

The two backends differ only in how the cf^2 term of the cable law is applied (held at
its mean over each batch of physics steps, see control/native.py), so trajectories agree
closely; the bounds below are ~20x the measured differences (strut lengths 1e-6 m,
centre of mass 2e-6 m after 10 s; identical event sequences).
"""

import mujoco
import numpy as np
import pytest

import caterpillar_mj as cm
from caterpillar_mj.control import impedance
from caterpillar_mj.control.native import cable_coefficients, mean_square_filtered

STATE_BOUND_M = 2e-5          # strut lengths, centre of mass, feet after 10 s
TIME_BOUND_S = 0.011          # event times: at most two 5 ms control periods apart


def _pair(duration_s, overrides=None):
    out = {}
    for backend in ("callback", "native"):
        cfg = cm.load_config(overrides=dict(overrides or {}, **{"controller.backend": backend}))
        out[backend] = cm.crawl("flat", duration_s, cfg)
    return out["callback"], out["native"]


@pytest.fixture(scope="module")
def crawls():
    """12 s crawls of both backends, metrics after 2 s (so that 4 strides count)."""
    return _pair(12.0, {"sim.settle_time_s": 2.0})


def test_trajectories_agree_after_10_s(crawls):
    a, b = crawls[0].trajectory, crawls[1].trajectory
    assert not a.failed and not b.failed
    k = int(np.searchsorted(a.time_s, 10.0))
    assert abs(a.time_s[k] - 10.0) < 1e-9 and np.array_equal(a.time_s[: k + 1], b.time_s[: k + 1])
    for key in ("strut_length_m", "com_xz_m", "foot_xz_m"):
        diff = np.abs(getattr(a, key)[: k + 1] - getattr(b, key)[: k + 1]).max()
        assert diff < STATE_BOUND_M, f"{key}: {diff:.3g} m"
    ev_a = [e for e in a.events if e[0] <= 10.0]
    ev_b = [e for e in b.events if e[0] <= 10.0]
    assert [e[1:] for e in ev_a] == [e[1:] for e in ev_b]
    assert max(abs(x[0] - y[0]) for x, y in zip(ev_a, ev_b)) <= TIME_BOUND_S


def test_same_strides_and_stride_length(crawls):
    ma, mb = crawls[0].metrics, crawls[1].metrics
    assert ma["strides"] == mb["strides"] >= 3
    assert abs(mb["stride_length_m"] / ma["stride_length_m"] - 1) < 0.01
    assert abs(mb["velocity_m_s"] / ma["velocity_m_s"] - 1) < 0.01


def test_actuator_force_is_the_cable_law():
    """At every step of a shrink, the two cable actuators sum to the callback's law."""
    cfg = cm.load_config(overrides={"controller.backend": "native"})
    with cm.Simulation(cfg, "flat", high_level=None) as sim:
        ix, m, d, low = sim.index, sim.model, sim.data, sim.low
        cmd = np.full(2 * ix.n_segments, 0.3)
        cmd[:4] = 1.0
        sim.set_cable_commands(cmd)
        worst = 0.0
        for _ in range(200):
            sim.step(1)
            mujoco.mj_forward(m, d)
            L, v = d.ten_length[ix.cable_tendon], d.ten_velocity[ix.cable_tendon]
            cf = low.filtered_commands(d.time)
            assert np.allclose(d.act[m.actuator_actadr[ix.cable_act]], cf, atol=1e-12)
            tension = impedance.cable_tension_n(L, v, cf, low.law)
            force = d.actuator_force[ix.cable_act] + d.actuator_force[low._quad_act]
            worst = max(worst, float(np.abs(force + tension).max()))
        # The cf^2 term is held per control batch: error <= dK dL |d(cf^2)/dt| P / 2.
        co = cable_coefficients(cfg)
        p = sim.steps_per_control * cfg.sim.timestep_s
        bound = abs(co.quadratic_n) * 2 / cfg.cable.filter_tau_s * p / 2
        assert worst <= bound, (worst, bound)


def test_mean_square_filtered_matches_steps():
    c, cf0, tau, dt, k = np.array([1.0, 0.0]), np.array([0.2, 0.7]), 0.305, 1e-3, 5
    r = np.exp(-dt / tau)
    steps = [c + (cf0 - c) * r ** n for n in range(k)]
    assert np.allclose(mean_square_filtered(c, cf0, k, dt, tau), np.mean(np.square(steps), 0))


def test_native_model_layout():
    cfg = cm.load_config(overrides={"controller.backend": "native"})
    m = cm.build_model(cfg)
    callback_model = cm.build_model()
    assert (m.nq, m.nv) == (callback_model.nq, callback_model.nv)
    ten = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_TENDON, "cable_3_top")
    assert m.tendon_actfrclimited[ten] and tuple(m.tendon_actfrcrange[ten]) == (-cfg.cable.max_tension_n, 0)
    act = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, "cable_3_top")
    assert m.actuator_dyntype[act] == mujoco.mjtDyn.mjDYN_FILTEREXACT
    assert m.actuator_dynprm[act][0] == pytest.approx(cfg.cable.filter_tau_s)
    shear = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_TENDON, "shear_3")
    assert m.tendon_stiffness[shear] == pytest.approx(2 * cfg.shear.stiffness_n_m_rad)
