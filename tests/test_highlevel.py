"""High level (thesis 7.3): step table, contact-triggered transitions, swing combination
(Fig. 7.9), Appendix B single-segment algorithm."""

import math

import mujoco
import numpy as np
import pytest

import caterpillar_mj as cm
from caterpillar_mj import geometry
from caterpillar_mj import laws
from caterpillar_mj.control.cpg import StrideGenerator, Kind, end_leg, step_table
from caterpillar_mj.control.ganglia import Ganglia, stance_commands, swing_commands

CFG = cm.load_config()


def test_step_table_is_the_thesis_stride():
    """Thesis 7.3.1 / 8.2.1: 9 steps; step 1 lifts L0-L2 and shrinks H1-H3; step k relaxes
    H(k-1), lifts L(k+1), shrinks H(k+2) and lowers L(k-1); <= 3 legs lifted per stride."""
    table = step_table(8, CFG.cpg)
    assert len(table) == 9
    kinds = lambda k, kind: sorted(a.index for a in table[k - 1] if a.kind is kind)
    assert kinds(1, Kind.LIFT) == [0, 1, 2] and kinds(1, Kind.SHRINK) == [1, 2, 3]
    assert kinds(1, Kind.LOWER) == [0]
    for k in range(2, 10):
        assert kinds(k, Kind.RELAX) == [k - 1]
        assert kinds(k, Kind.LOWER) == [k - 1]
        assert kinds(k, Kind.LIFT) == ([k + 1] if k + 1 <= 8 else [])
        assert kinds(k, Kind.SHRINK) == ([k + 2] if k + 2 <= 8 else [])
    # Every leg lifts once and is lowered once per stride; every segment shrinks once.
    lifts = [a.index for step in table for a in step if a.kind is Kind.LIFT]
    lowers = [a.index for step in table for a in step if a.kind is Kind.LOWER]
    shrinks = [a.index for step in table for a in step if a.kind is Kind.SHRINK]
    assert sorted(lifts) == sorted(lowers) == list(range(9))
    assert sorted(shrinks) == list(range(1, 9))
    # Within a stride at most 3 legs are up at once (step k: L(k-1), L(k), L(k+1)).
    up = set()
    for k, step in enumerate(table, 1):
        for a in step:
            if a.kind is Kind.LIFT:
                up.add(a.index)
        assert len(up) <= 3, (k, up)
        up.discard(end_leg(k))


def test_transitions_only_on_touchdown():
    """Thesis 7.3.1: the step ends when its leg touches the ground, never after a time."""
    cpg = StrideGenerator(CFG, start_s=0.0)
    cpg.update(0.0, [])
    assert cpg.phase() == (1, 1)
    for t in np.arange(0.0, 30.0, 0.01):   # a long time without touchdowns: still step 1
        cpg.update(float(t), [])
    assert cpg.phase() == (1, 1)
    assert cpg.stalled, "the watchdog reports a step that never ends"
    cpg.update(30.0, [5])                   # the wrong leg does not end step 1
    assert cpg.phase() == (1, 1)
    t = 30.0
    for k in range(1, 8):
        cpg.update(t, [end_leg(k)])
        t += 0.3
    # L6 touchdown ended step 7: stride 1 is in step 8 and stride 2 has begun.
    assert [(s.number, s.step) for s in cpg.strides] == [(1, 8), (2, 1)]
    cpg.update(t, [7])
    cpg.update(t + 0.3, [8])
    assert [(s.number, s.step) for s in cpg.strides] == [(2, 1)]
    assert cpg.completed_strides == 1


def test_commands_within_a_step_are_cut_short():
    """Thesis 7.3.1: if L0 lands early, the rest of step 1's commands are not executed."""
    cpg = StrideGenerator(CFG, start_s=0.0)
    cpg.update(0.0, [])
    assert cpg.leg_lift[0] and not cpg.leg_lift[2]   # L2 lifts only after 2 x lift_delay_s
    cpg.update(0.001, [0])                             # L0 lands at once: step 2
    cpg.update(0.5, [])
    assert not cpg.leg_lift[2], "step 1's later LIFT L2 must be dropped"


def test_swing_combination_fig_7_9():
    """Fig. 7.9: level-1 (0.7, 0.7) with resting (0, 0.4) gives outputs (0.5, 0.9)."""
    top, bottom = swing_commands(0.7, 0.0, 0.4)
    assert (top, bottom) == pytest.approx((0.5, 0.9))
    # eq. 7.4: bounded to [0, 1]
    assert swing_commands(0.95, 0.0, 0.4) == pytest.approx((0.75, 1.0))
    assert swing_commands(0.1, 0.5, 0.0) == pytest.approx((0.35, 0.0))


def test_ganglia_two_segment_average():
    """Thesis 7.3.2: on Lk touchdown, Hk and H(k-1) are set to their average angle."""
    law = laws.ElementLaw.from_config(CFG)
    b, h = CFG.geometry.bar_length_m, CFG.geometry.leg_length_m
    g = Ganglia(8, b, h, law, 90.0, 0.3)
    L = np.full(16, 4.45e-3)
    L[2:4] = geometry.cable_lengths(4.45e-3, math.radians(10), b)   # H2 bent by 10 deg
    assert g.on_touchdown(2, L) == [1, 2]
    bends = []
    for i in (1, 2):
        l1, l2 = (laws.rest_length_m(c, law) for c in g.stance[i])
        bends.append(geometry.strut_and_bending(l1, l2, b)[1])
    assert bends[0] == pytest.approx(bends[1], abs=1e-9)
    assert math.degrees(bends[0]) == pytest.approx(5.0, abs=0.3)
    assert g.on_touchdown(0, L) == []   # L0 touchdown: nothing


def _grip_force(sim) -> float:
    """Sum of |grip| and |contact| constraint forces on the feet (N)."""
    d = sim.data
    rows = np.isin(d.efc_type, [mujoco.mjtConstraint.mjCNSTR_EQUALITY,
                                mujoco.mjtConstraint.mjCNSTR_CONTACT_PYRAMIDAL,
                                mujoco.mjtConstraint.mjCNSTR_CONTACT_ELLIPTIC])
    return float(np.abs(d.efc_force[rows]).sum()) if rows.any() else 0.0


@pytest.mark.parametrize("target_deg", [80.0, 94.0])  # within the L0 range
def test_appendix_b_zero_reaction_without_gravity(target_deg):
    """Appendix B: with both feet pinned and no gravity, the single-segment commands bend the
    segment with zero ground reaction and zero internal torque; other commands do not."""
    # Without weight to carry the legs do not press (legs.press_m preloads foot and grip).
    cfg = cm.load_config(overrides={"geometry.n_segments": 1, "sim.gravity_m_s2": 0.0,
                                    "legs.press_m": 0.0})
    law = laws.ElementLaw.from_config(cfg)
    b, h = cfg.geometry.bar_length_m, cfg.geometry.pin_offset_m
    results = {}
    for label in ("fitted", "unfitted"):
        with cm.Simulation(cfg, high_level=None) as sim:
            sim.step(400)
            L = sim.state().cable_length_m
            fitted = stance_commands(L[0], L[1], math.radians(target_deg), b, h, law)
            commands = fitted if label == "fitted" else (fitted[0] + 0.15, fitted[1] + 0.15)
            sim.set_cable_commands(np.clip(commands, 0, 1))
            sim.step(int(3.0 / cfg.sim.timestep_s))
            st = sim.state()
            alpha = geometry.segment_angle_rad(st.cable_length_m[0], st.cable_length_m[1], b)
            results[label] = (_grip_force(sim), abs(st.internal_torque_n_m[0]), math.degrees(alpha))
    force, torque, alpha = results["fitted"]
    assert alpha == pytest.approx(target_deg, abs=0.5)
    weightless_scale = cfg.strut.force_n   # reactions compared with the 80 mN prestress
    assert force < 5e-3 * weightless_scale, results
    assert torque < 1e-3 * cfg.shear.stiffness_n_m_rad, results
    assert results["unfitted"][0] > 50 * max(force, 1e-9), results
