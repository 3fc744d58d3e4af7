"""Speed control in hierarchy mode: the frequency action f = 2^a scales the velocity by f
with the stride length held (flat and vertical, 30 s after 5 s, +-15 %), the low level's
tempo is continuous, f = 1 is the thesis crawl, and the amplitude action scales the stride."""

from __future__ import annotations

import math

import numpy as np
import pytest

import caterpillar_mj.suite as suite
from caterpillar_mj.studies import speed_control
from caterpillar_mj.control.lowlevel import LowLevelController
from caterpillar_mj.simulation import Simulation

from shared_runs import shared



def measure(task, frequency, amplitude=0.0):
    """(velocity m/s, stride m) of a 35 s episode, measured over the 30 s after 5 s (each
    episode run once for every test: tests/shared_runs.py)."""
    r = shared(speed_control.measure, task, float(frequency), float(amplitude))
    assert r["reason"] == ""
    return r["velocity_m_s"], r["stride_m"]


@pytest.mark.slow
@pytest.mark.parametrize("f", [0.5, 1.5])
@pytest.mark.parametrize("task", ["crawl", "climb_vertical"])
def test_frequency_scales_velocity_with_stride_held(task, f):
    v1, stride1 = measure(task, 1.0)
    assert v1 > 1.0e-3
    v, stride = measure(task, f)
    assert (v / v1) / f == pytest.approx(1.0, abs=0.15), (f, v / v1)
    assert stride / stride1 == pytest.approx(1.0, abs=0.15), (f, stride / stride1)


@pytest.mark.slow
def test_amplitude_scales_the_stride():
    """Amplitude scale 0.5 (a = -1) halves the shrink / hold commands' contraction: the
    stride shrinks to ~half (+-20 %) at the same stride period, so the velocity does too."""
    v1, stride1 = measure("crawl", 1.0)
    v, stride = measure("crawl", 1.0, amplitude=-1.0)
    assert stride / stride1 == pytest.approx(0.5, abs=0.1)
    assert v / v1 == pytest.approx(0.5, abs=0.1)


def test_zero_action_is_the_thesis_crawl_bit_for_bit():
    """f = 1 never touches the tempo: the suite's crawl equals Simulation's (no noise)."""
    env = suite.load("crawl", task_kwargs={"random": 0})
    env.task.initial_noise_m = 0.0
    env.reset()
    sim = Simulation(terrain="flat")
    sim.reset()
    for _ in range(150):
        env.step(np.zeros(2))
    sim.run(1.5)
    assert env.physics.low.tempo == 1.0
    np.testing.assert_array_equal(env.physics.data.qpos, sim.data.qpos)


def test_tempo_change_is_continuous_and_scales_the_clocks():
    env = suite.load("crawl", task_kwargs={"random": 0})
    env.reset()
    for _ in range(60):   # into the first stride: legs lifting, cables shrinking
        env.step(np.zeros(2))
    low, d = env.physics.low, env.physics.data.ptr
    t = float(d.time)
    cf = low.filtered_commands(t)
    legs = [low._leg_target(j, t) for j in range(9)]
    tau = low.law.filter_tau_s
    low.set_tempo(1.5, t)
    np.testing.assert_allclose(low.filtered_commands(t), cf, rtol=0, atol=1e-12)
    np.testing.assert_allclose([low._leg_target(j, t) for j in range(9)], legs, atol=1e-12)
    assert low.law.filter_tau_s == pytest.approx(tau / 1.5)
    # the filter now covers in dt what it covered in 1.5 dt before
    cf_fast = low.filtered_commands(t + 0.1)
    low.set_tempo(1.0, t)
    np.testing.assert_allclose(low.filtered_commands(t + 0.15), cf_fast, atol=1e-12)
    for bad in (0.0, -1.0, math.nan, math.inf):
        with pytest.raises(ValueError, match="^tempo:"):
            low.set_tempo(bad, t)


def test_direct_mode_keeps_tempo_one():
    env = suite.load("crawl", task_kwargs={"random": 0, "action_mode": "direct"})
    env.reset()
    env.step(np.full(25, 0.3))
    assert env.physics.low.tempo == 1.0
    assert isinstance(env.physics.low, LowLevelController)
