"""The leg bank (control/legbank.py) against the grip state machine it vectorises.

The bank advances only the candidate grips (a lowering foot in contact, a lifting leg past
its path, a leg whose command changed); this drives a bank of several worlds with random
commands, contacts and tick times and checks every grip against legs.next_state applied to
every leg at every tick (the machine of thesis Fig. 7.4, one leg at a time), and the
servo targets against the cubic path written out here (cubic_path).
"""

import numpy as np
import pytest

from caterpillar_mj.control.legbank import LegBank
from caterpillar_mj.control.legs import Grip, next_state

W, L = 3, 5


def _bank():
    has = np.array([True, True, False, True, True])   # bar 2 has no leg
    bank = LegBank(W, has, leg_act=np.arange(L), grip_eq=np.arange(L), touch_adr=np.arange(L))
    for w in range(W):
        bank.configure(w, press_m=1e-4, stroke_m=1e-3, reach_m=3e-3, move_time_s=0.05,
                       search_speed_m_s=0.02)
        bank.reset(w, 0.0)
    return bank, has


def test_bank_grips_follow_next_state_for_every_leg():
    bank, has = _bank()
    rng = np.random.default_rng(1)
    ref = [[Grip(int(g)) for g in row] for row in bank.grip]
    t0 = np.zeros((W, L))        # path start per leg (reference bookkeeping)
    lift = np.zeros((W, L), dtype=bool)
    ctrl, eq = np.zeros((W, L)), np.ones((W, L))
    transitions = 0
    for k in range(1, 400):
        t = np.full(W, 0.01 * k)
        contact = rng.random((W, L)) < 0.3
        sensors = contact.astype(float)
        tw, tj, ow, oj = bank.update(t, ctrl, sensors, eq)
        touched = set(zip(tw.tolist(), tj.tolist()))
        for w in range(W):
            for j in range(L):
                if not has[j]:
                    continue
                new, touchdown = next_state(ref[w][j], bool(lift[w, j]), bool(contact[w, j]),
                                            t[w] - t0[w, j] >= 0.05)
                assert touchdown == ((w, j) in touched)
                if touchdown:
                    bank.start_return(w, j, 0.0, float(t[w]))
                    t0[w, j] = t[w]
                transitions += new != ref[w][j]
                ref[w][j] = new
        assert [[Grip(int(g)) for g in row] for row in bank.grip] == ref
        for w, j in zip(ow.tolist(), oj.tolist()):
            assert eq[w, j] == 0
            eq[w, j] = 1
        if k % 7 == 0:   # new commands for one world
            w = int(rng.integers(W))
            new_lift = rng.random(L) < 0.5
            changed = (new_lift != lift[w]) & has
            t0[w, changed] = t[w]
            lift[w] = new_lift
            bank.set_lift(w, new_lift, float(t[w]))
    assert transitions > 100


def cubic_path(start: float, end: float, elapsed_s: float, duration_s: float) -> float:
    """The leg path of docs/equations.md written out for one leg: h(t) = h0 + (h1 - h0)
    (3u^2 - 2u^3), u = t / T clipped to [0, 1] (zero end velocities)."""
    u = min(max(elapsed_s / duration_s, 0.0), 1.0)
    return start + (end - start) * (3 * u ** 2 - 2 * u ** 3)


def test_bank_targets_are_the_cubic_path():
    bank, _ = _bank()
    bank.set_lift(1, np.array([True, False, False, True, False]), 0.0)
    for t in (0.01, 0.025, 0.05, 0.2):
        w, j, values = bank.path_targets(np.full(W, t))
        for wi, ji, v in zip(w.tolist(), j.tolist(), values.tolist()):
            expected = cubic_path(float(bank.leg_from[wi, ji]), float(bank.leg_to[wi, ji]),
                                  t - float(bank.leg_t0[wi, ji]), 0.05)
            assert v == pytest.approx(expected, rel=1e-12, abs=1e-15)   # (other arithmetic)
    assert not bank.moving[1, [0, 3]].any()   # the lift paths ended (and no search)
