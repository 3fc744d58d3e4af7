"""The wave gait's gravity sense and reflex as arrays over worlds (caterpillar_mj.control.gravity).

The shares are checked against the surfaces they describe (flat ground, a 60 degree slope,
a wall, a ceiling); the batched forms against the same functions row by row, so a leading
(world) axis that mixes worlds fails.
"""

import numpy as np
import pytest

from caterpillar_mj.control import gravity

G = 9.81


@pytest.mark.parametrize("reading, pull, tip", [
    ((0.0, 0.0, 1.0), 0.0, 0.0),                                   # flat: pressed on the ground
    ((np.sin(np.radians(60)), 0.0, np.cos(np.radians(60))), 0.0, 0.0),  # 60 deg: still pressed
    ((1.0, 0.0, 0.0), 0.0, 1.0),                                   # wall, head up: tips headward
    ((-1.0, 0.0, 0.0), 0.0, -1.0),                                 # wall, head down
    ((0.0, 0.0, -1.0), 1.0, 0.0),                                  # ceiling: pulled off
    ((np.nan, np.nan, np.nan), 0.0, 0.0),                          # a bar without a sensor
])
def test_shares_of_each_surface(reading, pull, tip):
    p, t = gravity.shares(np.array([reading]) * G)
    assert p[0] == pytest.approx(pull, abs=1e-12)
    assert t[0] == pytest.approx(tip, abs=1e-12)


def _random_worlds(rng, k, n=11):
    held = rng.random((k, n + 1)) < 0.5
    held[0, :] = False            # a world holding nothing: its commands pass unchanged
    readings = rng.normal(size=(k, n + 1, 3)) * G
    readings[:, ::4] = np.nan     # legless bars carry no sensor
    pull, tip = gravity.shares(readings)
    commands = rng.random((k, 2 * n))
    commands[1, :4] = [0.98, 0.99, 0.01, 0.02]    # pairs near the bounds get shifted
    return commands, held, pull, tip


def test_moments_and_bend_of_many_worlds_are_each_worlds_own():
    rng = np.random.default_rng(7)
    commands, held, pull, tip = _random_worlds(rng, 6)
    rear, front, span = gravity.hanging_moments(held)
    reflexes = [gravity.Reflex(held[w], pull[w], tip[w], 0.3 + 0.1 * w, 1.0 + w, 0.5 * w)
                for w in range(6)]
    together = gravity.bend_many(reflexes, commands)
    for w, r in enumerate(reflexes):
        alone = gravity.bend_many([r], commands[w:w + 1])[0]
        np.testing.assert_array_equal(together[w], alone)
        for both, one in zip((rear, front, span), gravity.hanging_moments(held[w])):
            np.testing.assert_array_equal(both[w], one)
    np.testing.assert_array_equal(together[0], commands[0])        # nothing held: unchanged
    assert not np.array_equal(together[1:], commands[1:])           # the reflex acted
    assert together.min() >= 0.0 and together.max() <= 1.0


def test_a_hanging_end_bends_toward_the_surface():
    """On a ceiling (every bar pulled off), an end ahead of the last held bar is a cantilever
    convex ventrally: its bottom (ventral) cable shortens, a higher command, and the top
    (dorsal) one lengthens, most at the root (where the moment is largest)."""
    n = 11
    held = np.zeros(n + 1, dtype=bool)
    held[:6] = True
    pull, tip = gravity.shares(np.tile([0.0, 0.0, -G], (n + 1, 1)))
    cmd = np.full(2 * n, 0.5)
    out = gravity.bend_many([gravity.Reflex(held, pull, tip, 0.3, 1.0, 1.0)], cmd[None])[0]
    dorsal, ventral = out.reshape(n, 2).T
    assert np.all(dorsal[:5] == 0.5) and np.all(ventral[:5] == 0.5)   # between held bars: still
    assert np.all(np.diff(dorsal[5:]) > 0) and np.all(dorsal[5:] < 0.5)      # toward the tip: less
    assert np.all(np.diff(ventral[5:]) < 0) and np.all(ventral[5:] > 0.5)
    # the root segment carries m^2/2 = 18 units (6 segments out): the full gain
    assert ventral[5] - 0.5 == pytest.approx(0.3)


def test_median_above():
    assert not gravity.median_above(np.array([]))
    assert gravity.median_above(np.array([0.9, 0.1, 0.8]))
    assert not gravity.median_above(np.array([0.9, 0.1, 0.2]))
    assert gravity.median_above(np.array([0.6, 0.5]))                # mean of the middle two
    assert not gravity.median_above(np.array([0.5, 0.5]))


def test_the_hierarchy_takes_a_full_state_snapshot_too():
    """A high level fed a ``core.State`` (no batch-computed shares) reads the raw gravity
    sensors itself: the same commands as from the tick's lazy state."""
    import caterpillar_mj as cm
    from caterpillar_mj.control.hierarchy import HighLevelController
    from caterpillar_mj.core import TickState
    cfg = cm.load_config("manduca")
    with cm.Simulation(cfg, "upside_down", seed=0) as sim:
        sim.run(6.0)
        full, lazy = sim.world.state(), TickState(sim.world)
        a, b = HighLevelController(cfg), HighLevelController(cfg)
        a.reset(full)
        b.reset(full)
        out_full, out_lazy = a.update(full, []), b.update(lazy, [])
    np.testing.assert_array_equal(out_full[0], out_lazy[0])
    np.testing.assert_array_equal(out_full[1], out_lazy[1])
    assert not np.array_equal(out_full[0], a.ganglia.commands(a.cpg.segment_command)), \
        "on a ceiling the gravity reflex bends the commands"
