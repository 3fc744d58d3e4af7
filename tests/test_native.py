"""Native backend: the element laws as MuJoCo actuators give the callback's crawl.

The native actuators apply the callback's law exactly, the cf^2 term included (two more
filter actuators whose states sum to cf^2, see caterpillar_mj/laws.py and control/native.py). The backends could
differ only where a slack cable is being stretched (the callback clips the elastic part of
the tension before adding damping, the native clamp acts on the sum), which the default
crawl never reaches: measured after 10 s, strut lengths, centre of mass and feet agree to
~1e-15 m and the event sequences and times are identical. The bound below (1 nm) leaves
room for rounding only.
"""

import mujoco
import numpy as np
import pytest

import caterpillar_mj as cm
from caterpillar_mj import laws
from caterpillar_mj.laws import quadratic_states

STATE_BOUND_M = 1e-9          # strut lengths, centre of mass, feet after 10 s (measured 1e-15)
TIME_BOUND_S = 1e-9           # event times: the same control periods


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


@pytest.mark.slow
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


@pytest.mark.slow
def test_same_strides_and_stride_length(crawls):
    ma, mb = crawls[0].metrics, crawls[1].metrics
    assert ma["strides"] == mb["strides"] >= 3
    assert abs(mb["stride_length_m"] / ma["stride_length_m"] - 1) < 0.01
    assert abs(mb["velocity_m_s"] / ma["velocity_m_s"] - 1) < 0.01


def test_actuator_force_is_the_cable_law():
    """At every physics step of a shrink and a relax (stepped in control periods, as in a
    crawl), the three cable actuators sum to the callback's law."""
    cfg = cm.load_config(overrides={"controller.backend": "native"})
    with cm.Simulation(cfg, "flat", high_level=None) as sim:
        ix, m, d, low = sim.index, sim.model, sim.data, sim.low
        quad = np.concatenate([low._slow_act, low._fast_act])
        worst = 0.0
        for cmd_value in (1.0, 0.0):
            cmd = np.full(2 * ix.n_segments, 0.3)
            cmd[:4] = cmd_value
            sim.set_cable_commands(cmd)
            for _ in range(120):
                mujoco.mj_forward(m, d)    # forces at the current state (ctrl and act as set)
                L, v = d.ten_length[ix.cable_tendon], d.ten_velocity[ix.cable_tendon]
                cf = low.filtered_commands(d.time)
                assert np.allclose(d.act[m.actuator_actadr[ix.cable_act]], cf, atol=1e-12)
                tension = laws.cable_tension_n(L, v, cf, low.law)
                force = d.actuator_force[ix.cable_act] + d.actuator_force[quad].reshape(2, -1).sum(0)
                worst = max(worst, float(np.abs(force + tension).max()))
                sim.step(1)
        assert worst < 1e-12, worst


def test_quadratic_filters_sum_to_cf_squared():
    """cf^2 = (tau filter of c^2 from c^2 + 2ca) + (tau/2 filter of 0 from a^2), a = cf - c."""
    c, cf0 = np.array([1.0, 0.0, 0.6]), np.array([0.2, 0.7, 0.6])
    slow, fast = quadratic_states(c, cf0)
    assert np.allclose(slow + fast, cf0 ** 2)
    tau, t = 0.305, 0.137
    e = np.exp(-t / tau)
    cf = c + (cf0 - c) * e
    assert np.allclose(c * c + (slow - c * c) * e + fast * e * e, cf ** 2)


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



@pytest.mark.slow
def test_tempo_changes_match_the_callback_backend():
    """Stride-frequency control on the native backend: the filter time constants become
    tau / tempo in the model (actuator_dynprm) at each change; 15 s of the suite's crawl
    with a new random frequency action every second agrees with the callback backend
    (measured 7e-14 m)."""
    from caterpillar_mj import suite

    qpos = {}
    for backend in ("callback", "native"):
        cfg = cm.load_config(overrides={"controller.backend": backend})
        env = suite.load("crawl", task_kwargs={"random": 0, "config": cfg})
        env.reset()
        rng, rows, tempi = np.random.default_rng(3), [], set()
        for i in range(1500):
            if i % 100 == 0:
                action = rng.uniform(-1.0, 1.0, 2)
            env.step(action)
            rows.append(env.physics.data.qpos.copy())
            tempi.add(env.physics.low.tempo)
        qpos[backend] = np.array(rows)
        assert len(tempi) >= 10   # the tempo did change
    assert np.abs(qpos["callback"] - qpos["native"]).max() <= STATE_BOUND_M
