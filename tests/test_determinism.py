"""Determinism: the same config and seed give bit-identical trajectories across
two runs, across processes, and across the three entry points: the CLI
(``caterpillar-mj crawl --trajectory/--json``), the Python API (``caterpillar_mj.crawl``)
and the dm-control suite (``caterpillar_mj.suite``, hierarchy mode, zero action).
"""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

import caterpillar_mj as cm
from caterpillar_mj.simulation import Trajectory

DURATION_S = 3.0
CONFIG = cm.load_config(overrides={"sim.settle_time_s": 0.5})   # metrics from a short run
ARRAYS = ("time_s", "qpos", "mocap_pos", "eq_active", "cable_length_m", "cable_tension_n",
          "strut_length_m", "grip_state", "foot_contact", "com_xz_m")


@pytest.fixture(scope="module")
def api_crawl():
    return cm.crawl("flat", DURATION_S, config=CONFIG, seed=0)


def assert_identical(a: Trajectory, b: Trajectory) -> None:
    for key in ARRAYS:
        x, y = getattr(a, key), getattr(b, key)
        assert x.shape == y.shape and x.dtype == y.dtype, key
        assert np.array_equal(x, y), f"{key} differs by up to {np.max(np.abs(x - y))}"
    assert a.events == b.events


def test_two_runs_in_one_process_are_bit_identical(api_crawl):
    again = cm.crawl("flat", DURATION_S, config=CONFIG, seed=0)
    assert_identical(api_crawl.trajectory, again.trajectory)
    assert json.dumps(api_crawl.to_json_dict()) == json.dumps(again.to_json_dict())
    assert api_crawl.trajectory.events, "the run should have gait events to compare"


def test_seed_and_noise_change_the_trajectory():
    """The comparison can fail: a different initial-noise draw gives a different run."""
    def run(seed):
        with cm.Simulation(CONFIG, seed=seed, initial_noise_m=2e-5) as sim:
            return sim.run(0.5)
    a, b, c = run(1), run(1), run(2)
    assert_identical(a, b)
    assert not np.array_equal(a.qpos, c.qpos)


@pytest.mark.slow
def test_cli_matches_the_api_bit_for_bit(api_crawl, tmp_path):
    """A separate process running the CLI writes the same trajectory and the same JSON."""
    npz, js = tmp_path / "t.npz", tmp_path / "m.json"
    cmd = [sys.executable, "-m", "caterpillar_mj", "crawl", "--duration", str(DURATION_S),
           "--seed", "0", "--set", "sim.settle_time_s=0.5", "--trajectory", str(npz),
           "--json", str(js)]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert_identical(api_crawl.trajectory, Trajectory.load(npz))
    doc = json.loads(js.read_text())
    assert doc == json.loads(json.dumps(api_crawl.to_json_dict()))
    assert doc["failed"] is False and doc["metrics"]["distance_m"] > 0


def _suite_run(env, duration_s):
    """qpos after every control step of the zero-action hierarchy task."""
    physics = env.physics
    ts = env.reset()
    times, qpos = [physics.data.time], [physics.data.qpos.copy()]
    while physics.data.time < duration_s - 1e-9:
        ts = env.step(np.zeros(2))
        assert not ts.last(), env.task.termination_reason
        times.append(physics.data.time)
        qpos.append(physics.data.qpos.copy())
    return np.array(times), np.array(qpos)


def test_suite_matches_the_api_bit_for_bit(api_crawl):
    """``caterpillar_mj.suite.load('crawl')`` with the zero action (the thesis hierarchy) and no
    initial noise follows the API crawl exactly: same compiled model, same control period,
    same state read at each period."""
    import caterpillar_mj.suite as suite

    env = suite.load("crawl", task_kwargs={"random": 0, "config": CONFIG,
                                           "time_limit": DURATION_S + 1.0})
    env.task.initial_noise_m = 0.0   # Simulation's default; the suite perturbs by default
    times, qpos = _suite_run(env, DURATION_S)
    traj = api_crawl.trajectory
    idx = np.searchsorted(times, traj.time_s - 1e-12)
    np.testing.assert_array_equal(times[idx], traj.time_s)
    diff = np.abs(qpos[idx] - traj.qpos).max(axis=1)
    assert not diff.any(), f"first difference at t = {traj.time_s[np.argmax(diff > 0)]} s"
    # ... and two suite episodes from the same seed agree too (with the default noise)
    a = suite.load("crawl", task_kwargs={"random": 3, "config": CONFIG, "time_limit": 1.0})
    b = suite.load("crawl", task_kwargs={"random": 3, "config": CONFIG, "time_limit": 1.0})
    np.testing.assert_array_equal(_suite_run(a, 0.5)[1], _suite_run(b, 0.5)[1])


@pytest.mark.slow
def test_suite_native_backend_matches_the_api():
    """With ``controller.backend: native`` the suite runs on the same core as the API: the
    zero-action crawl task follows ``caterpillar_mj.crawl`` for 20 s (positions within 1e-9 m;
    in practice bit-identical). The comparison can fail: the suite's default initial noise
    (0.02 mm) moves the trajectory by far more."""
    import caterpillar_mj.suite as suite

    duration_s = 20.0
    native = cm.load_config(overrides={"controller.backend": "native"})
    env = suite.load("crawl", task_kwargs={"random": 0, "config": native,
                                           "time_limit": duration_s + 1.0})
    env.task.initial_noise_m = 0.0
    times, qpos = _suite_run(env, duration_s)
    traj = cm.crawl("flat", duration_s, config=native, seed=0).trajectory
    idx = np.searchsorted(times, traj.time_s - 1e-12)
    np.testing.assert_array_equal(times[idx], traj.time_s)
    assert np.abs(qpos[idx] - traj.qpos).max() <= 1e-9
    assert traj.qpos[-1, 0] - traj.qpos[0, 0] > 0.02, "the native crawl should progress"
    env.physics.free()
    noisy = suite.load("crawl", task_kwargs={"random": 0, "config": native, "time_limit": 2.0})
    times, qpos = _suite_run(noisy, 1.0)
    assert np.abs(qpos[-1] - traj.qpos[np.searchsorted(traj.time_s, times[-1] - 1e-12)]).max() > 1e-7


def test_suite_model_is_the_simulation_model():
    """The suite compiles the same MjSpec (its MJCF text would round inertias)."""
    import caterpillar_mj.suite as suite

    physics = suite.Physics.from_config(CONFIG, "incline:angle_deg=30")
    with cm.Simulation(CONFIG, "incline:angle_deg=30") as sim:
        for field in ("body_inertia", "body_mass", "dof_M0", "geom_size", "jnt_range",
                      "tendon_lengthspring", "actuator_gainprm"):
            np.testing.assert_array_equal(getattr(physics.model, field), getattr(sim.model, field),
                                          err_msg=field)
    physics.free()


def test_a_trajectory_saved_with_x_z_positions_loads_as_3_vectors(api_crawl, tmp_path):
    """A file written before positions were 3-vectors (``foot_xz_m``, ``com_xz_m`` arrays)
    loads with y = 0 (the planar body), its x-z views the saved arrays, everything else as
    saved; a file of today round-trips exactly."""
    tr = api_crawl.trajectory
    path = tmp_path / "new.npz"
    tr.save(path)
    assert_identical(tr, Trajectory.load(path))
    with np.load(path) as z:
        arrays = {k: z[k] for k in z.files}
    arrays["foot_xz_m"] = arrays.pop("foot_pos_m")[..., ::2]
    arrays["com_xz_m"] = arrays.pop("com_pos_m")[..., ::2]
    old = tmp_path / "old.npz"
    np.savez(old, **arrays)
    loaded = Trajectory.load(old)
    assert loaded.foot_pos_m.shape == tr.foot_pos_m.shape and loaded.com_pos_m.shape == (len(tr.time_s), 3)
    np.testing.assert_array_equal(loaded.foot_xz_m, tr.foot_xz_m)
    np.testing.assert_array_equal(loaded.com_xz_m, tr.com_xz_m)
    assert not loaded.foot_pos_m[..., 1].any() and not loaded.com_pos_m[..., 1].any()
    np.testing.assert_array_equal(loaded.qpos, tr.qpos)
