"""Config features used by the thesis studies: ``geometry.scale`` (size scaling, 9.2) and
``cpg.contact_feedback`` (the open-loop ablation of 9.2)."""

import pytest

import caterpillar_mj as cm
from caterpillar_mj.cli import main
from caterpillar_mj.config import ConfigError
from caterpillar_mj.control.cpg import StrideGenerator, Kind, end_leg, step_table

BASE = cm.load_config()


def test_scale_multiplies_lengths_masses_and_leg_servo():
    """k = 2: lengths x2, masses x8, rotational armature x32, leg kp x4 (press force ~ weight),
    kv x2^2.5; cable / strut / internal-torque stiffness and strut force as configured."""
    c = cm.load_config(overrides={"geometry.scale": 2.0})
    g, b = c.geometry, BASE.geometry
    assert g.bar_length_m == pytest.approx(2 * b.bar_length_m)
    assert g.strut_length_m == pytest.approx(2 * b.strut_length_m)
    assert c.cable.rest_length_relaxed_m == pytest.approx(2 * BASE.cable.rest_length_relaxed_m)
    assert c.masses.segment_mass_kg == pytest.approx(8 * BASE.masses.segment_mass_kg)
    assert c.strut.hinge_armature_kg_m2 == pytest.approx(32 * BASE.strut.hinge_armature_kg_m2)
    assert c.legs.kp_n_m == pytest.approx(4 * BASE.legs.kp_n_m)
    assert c.legs.kv_n_s_m == pytest.approx(2 ** 2.5 * BASE.legs.kv_n_s_m)
    assert c.legs.press_m * c.legs.kp_n_m == pytest.approx(8 * BASE.legs.press_m * BASE.legs.kp_n_m)
    assert c.cable.stiffness_relaxed_n_m == BASE.cable.stiffness_relaxed_n_m
    assert c.strut.force_n == BASE.strut.force_n
    assert c.shear.stiffness_n_m_rad == BASE.shear.stiffness_n_m_rad


def test_scale_is_applied_once():
    """The built config holds scale 1: to_dict / replace round-trip without scaling again."""
    c = cm.load_config(overrides={"geometry.scale": 1.5})
    assert c.geometry.scale == 1.0
    again = c.replace(**{"strut.force_n": 0.1})
    assert again.geometry.bar_length_m == pytest.approx(c.geometry.bar_length_m)


@pytest.mark.parametrize("value", [0.0, -1.0, 0.3, 3.5, "big"])
def test_bad_scale_names_the_field(value):
    with pytest.raises(ConfigError, match="geometry.scale"):
        cm.load_config(overrides={"geometry.scale": value})


def test_bad_scale_on_the_command_line_exits_2(capsys):
    assert main(["crawl", "--duration", "1", "--set", "geometry.scale=5"]) == 2
    err = capsys.readouterr().err
    assert "geometry.scale" in err and len(err.strip().splitlines()) == 1


def _open_loop_cpg(margin_s=0.08):
    config = BASE.replace(**{"cpg.contact_feedback": False, "cpg.open_loop_margin_s": margin_s})
    return StrideGenerator(config, start_s=0.0), config.cpg


def _lower_time(params, step):
    return max(a.time_s for a in step_table(8, params)[step - 1] if a.kind is Kind.LOWER)


def test_open_loop_steps_end_on_timers_not_touchdowns():
    """Ablation: with contact_feedback false step k ends at its lowering time + the margin,
    without any touchdown, and a touchdown does not end it early."""
    cpg, params = _open_loop_cpg()
    cpg.update(0.0, [])
    t_end = _lower_time(params, 1) + params.open_loop_margin_s
    cpg.update(t_end - 0.02, [end_leg(1)])          # L0 lands early: ignored
    assert cpg.phase() == (1, 1)
    cpg.update(t_end + 0.001, [])
    assert cpg.phase() == (2, 1)
    assert cpg.step_starts[-1][0] == pytest.approx(t_end)   # on the timer, not the tick


def test_open_loop_stride_period_is_the_sum_of_timers():
    """Steps 1..N-1 of a stride on timers: the next stride starts after their sum."""
    cpg, params = _open_loop_cpg(0.05)
    expected = sum(_lower_time(params, k) + 0.05 for k in range(1, 8))
    t = 0.0
    while t < 5.0 and len(cpg.strides) < 2:
        cpg.update(t, [])
        t += 0.01
    assert [s.number for s in cpg.strides] == [1, 2]
    assert cpg.strides[1].start_s == pytest.approx(expected)


def test_closed_loop_ignores_timers():
    """Default (contact feedback): no touchdown, no transition, however long."""
    cpg = StrideGenerator(BASE, start_s=0.0)
    for i in range(500):
        cpg.update(i * 0.01, [])
    assert cpg.phase() == (1, 1)
