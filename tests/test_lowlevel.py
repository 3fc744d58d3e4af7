"""Low-level controllers against the analytic one-segment results.

One segment, posterior bar held, no gravity, loads at the anterior bar's centre
(caterpillar_mj.experiments). Each test names the thesis equation, figure or table it
checks and the tolerance it uses.
"""

import numpy as np
import pytest

import caterpillar_mj as cm
from caterpillar_mj import experiments as ex
from caterpillar_mj import geometry, views
from caterpillar_mj import laws

B = 5.0e-3  # bar length b of the defaults (m); checked in test_config_assumptions


@pytest.fixture(scope="module")
def config():
    return cm.load_config()


def test_config_assumptions(config):
    """The tolerances below assume the default geometry: b = 5 mm, one segment buildable."""
    assert config.geometry.bar_length_m == B
    assert ex.segment_config(config).geometry.n_segments == 1


# --- shape change without external force (thesis 6.3.1) ------------------------------------

@pytest.mark.parametrize("commands", [(0.2, 0.2), (0.5, 0.3), (0.1, 0.6)])
def test_equilibrium_lengths_forces_and_shape(config, commands):
    """Eqs. 6.12-6.14: L_k = L0(cf_k) (1 %), T_1 = T_2 = F_s0/2 (2 %), M ~ 0, and the bending
    angle of eq. 6.13, theta = 2 asin((L01 - L02)/(2b)), from geometry.strut_and_bending."""
    r = ex.equilibrium(config, commands)
    m, p = r.measured, r.predicted
    law = laws.ElementLaw.from_config(config)
    l01, l02 = p["top_length_m"], p["bottom_length_m"]
    # the prediction really is the law's virtual length at (nearly) the command
    assert l01 == pytest.approx(float(laws.rest_length_m(commands[0], law)), rel=1e-3)
    assert l02 == pytest.approx(float(laws.rest_length_m(commands[1], law)), rel=1e-3)
    assert m["top_length_m"] == pytest.approx(l01, rel=0.01)
    assert m["bottom_length_m"] == pytest.approx(l02, rel=0.01)
    t0 = config.strut.force_n / 2
    assert m["top_tension_n"] == pytest.approx(t0, rel=0.02)
    assert m["bottom_tension_n"] == pytest.approx(t0, rel=0.02)
    assert abs(m["internal_torque_n_m"]) < 0.01 * config.strut.force_n * B / 2
    s, theta = geometry.strut_and_bending(l01, l02, B)
    assert m["strut_length_m"] == pytest.approx(float(s), rel=0.01)
    assert m["bending_angle_rad"] == pytest.approx(float(theta), rel=0.02, abs=1e-3)
    assert not m["slack"]
    assert r.passed, ex.format_table(r)


def test_equilibrium_shape_independent_of_stiffness(config):
    """Thesis 6.3.1: "the stiffness coefficients of the cables do not have any effect" on the
    shape: doubling K leaves s and theta unchanged (0.1 %)."""
    soft = ex.equilibrium(config, (0.5, 0.3)).measured
    stiff = ex.equilibrium(config.replace(**{"cable.stiffness_relaxed_n_m": 70.0,
                                             "cable.stiffness_shrunk_n_m": 100.0}),
                           (0.5, 0.3)).measured
    assert stiff["strut_length_m"] == pytest.approx(soft["strut_length_m"], rel=1e-3)
    assert stiff["bending_angle_rad"] == pytest.approx(soft["bending_angle_rad"], rel=1e-3)


def test_callback_applies_the_cable_law(config):
    """docs/equations.md section 2 / thesis 7.2: each cable actuator pulls with T = F_s0/2 + K(cf)(L - L0(cf))
    (damping -C v is the cable actuator's velocity bias), each strut pushes with F_s0."""
    with ex.SegmentRig(ex.segment_config(config)) as rig:
        rig.sim.set_cable_commands([0.7, 0.1])
        rig.run(0.1)
        sim = rig.sim
        # mj_step ran the callback at the start of its step: at t - dt, with the lengths that
        # mj_step leaves in ten_length (computed before integration).
        cf = sim.low.filtered_commands(sim.time_s - sim.model.opt.timestep)
        lengths = views.cable_lengths_m(sim.index, sim.data)
        expected = (config.strut.force_n / 2 + laws.stiffness_n_m(cf, rig.law)
                    * (lengths - laws.rest_length_m(cf, rig.law)))
        np.testing.assert_allclose(-sim.data.ctrl[sim.index.cable_act], expected, rtol=1e-9)
        np.testing.assert_allclose(sim.data.ctrl[sim.index.strut_act], config.strut.force_n)


# --- softness (thesis 6.3.2, Fig. 6.15) -------------------------------------------------------

def test_axial_softness(config):
    """Eq. 6.15: an axial compression F shortens the strut by F/(2K) (10 %), theta = 0 and
    T = (F_s0 - F)/2 (10 % of F/2); beyond F_s0 both cables go slack."""
    r = ex.axial(config)
    m, p = r.measured, r.predicted
    assert p["strut_shortening_m"] > 1e-4        # a real deflection (0.4 mm)
    assert m["strut_shortening_m"] == pytest.approx(p["strut_shortening_m"], rel=0.10)
    assert abs(m["bending_angle_rad"]) < 0.01
    force = r.load["force_n"]
    for key in ("top_tension_n", "bottom_tension_n"):
        assert m[key] == pytest.approx((config.strut.force_n - force) / 2, abs=0.1 * force / 2)
    assert not m["slack"]
    assert m["overload_slack"], "1.25 x F_s0 in compression must slacken the cables"
    assert r.passed, ex.format_table(r)


def test_bending_torque_softness(config):
    """Eq. 6.16: a torque M bends the segment by theta = asin(2M/(K b^2)) (10 %) at s = L0;
    eq. 6.18 lengths; beyond (F_s0 b/2) cos(theta/2) the bottom cable goes slack."""
    r = ex.bending_torque(config)
    m, p = r.measured, r.predicted
    assert p["bending_angle_rad"] > 0.1
    assert m["bending_angle_rad"] == pytest.approx(p["bending_angle_rad"], rel=0.10)
    dl = p["top_length_m"] - p["strut_length_m"]
    assert m["strut_length_m"] == pytest.approx(p["strut_length_m"], abs=0.1 * dl)
    assert m["top_length_m"] - m["bottom_length_m"] == pytest.approx(2 * dl, rel=0.10)
    assert m["top_tension_n"] > m["bottom_tension_n"]     # M > 0 loads the top cable
    assert not m["slack"]
    assert m["overload_slack"]
    assert r.passed, ex.format_table(r)


def test_bending_force_softness(config):
    """Eq. 6.17: a force F normal to the strut bends the segment by theta ~ F L0/(K b^2) (10 %)
    at s ~ L0, with the shear of docs/equations.md section 5, beta ~ F s/(2 K_M) (10 %); beyond the limit
    F_s0 b cos(theta/2)/L0 a cable goes slack."""
    r = ex.bending_force(config)
    m, p = r.measured, r.predicted
    assert m["bending_angle_rad"] == pytest.approx(p["bending_angle_rad"], rel=0.10)
    dl = p["top_length_m"] - p["strut_length_m"]
    assert m["strut_length_m"] == pytest.approx(p["strut_length_m"], abs=0.1 * dl)
    assert r.reference["measured_shear_angle_rad"] == pytest.approx(
        r.reference["predicted_shear_angle_rad"], rel=0.10)
    assert not m["slack"]
    assert m["overload_slack"]
    assert r.passed, ex.format_table(r)


def test_bending_force_formula_holds_when_shear_is_negligible(config):
    """Thesis 6.3 item 2 assumes a shear angle small enough to neglect: with K_M ten times the
    default, eq. 6.17 holds within 2 % even at 0.4 of the load limit."""
    stiff = config.replace(**{"shear.stiffness_n_m_rad": 10 * config.shear.stiffness_n_m_rad})
    r = ex.bending_force(stiff, load_fraction=0.4)
    assert r.measured["bending_angle_rad"] == pytest.approx(r.predicted["bending_angle_rad"], rel=0.02)


def test_stiffness_depends_on_K_not_on_strut_force(config):
    """Thesis 6.3.2: "segment stiffness is determined by the stiffness coefficient K, not by the
    initial force F_s0; the load limit depends on F_s0 but not on K". Same loads (0.03 N axial,
    6e-5 N m torque): doubling K halves the deflection (10 %), doubling F_s0 leaves it (10 %)."""
    double_k = {"cable.stiffness_relaxed_n_m": 2 * config.cable.stiffness_relaxed_n_m,
                "cable.stiffness_shrunk_n_m": 2 * config.cable.stiffness_shrunk_n_m}
    double_f = {"strut.force_n": 2 * config.strut.force_n}
    force, torque = 0.03, 6e-5
    base = ex.axial(config, force_n=force).measured["strut_shortening_m"]
    stiff = ex.axial(config.replace(**double_k), force_n=force).measured["strut_shortening_m"]
    pressed = ex.axial(config.replace(**double_f), force_n=force).measured["strut_shortening_m"]
    assert stiff / base == pytest.approx(0.5, rel=0.10)
    assert pressed / base == pytest.approx(1.0, rel=0.10)
    base_t = ex.bending_torque(config, torque_n_m=torque).measured["bending_angle_rad"]
    stiff_t = ex.bending_torque(config.replace(**double_k), torque_n_m=torque).measured[
        "bending_angle_rad"]
    pressed_t = ex.bending_torque(config.replace(**double_f), torque_n_m=torque).measured[
        "bending_angle_rad"]
    assert stiff_t / base_t == pytest.approx(0.5, rel=0.10)
    assert pressed_t / base_t == pytest.approx(1.0, rel=0.10)


def test_load_limit_depends_on_strut_force_not_K(config):
    """Eq. 6.15 limit F < F_s0: 0.1 N of compression slackens the cables at F_s0 = 0.08 N, even
    with K doubled, but not at F_s0 = 0.16 N."""
    assert ex.axial(config, force_n=0.1).measured["slack"]
    stiff = config.replace(**{"cable.stiffness_relaxed_n_m": 2 * config.cable.stiffness_relaxed_n_m,
                              "cable.stiffness_shrunk_n_m": 2 * config.cable.stiffness_shrunk_n_m})
    assert ex.axial(stiff, force_n=0.1).measured["slack"]
    pressed = config.replace(**{"strut.force_n": 0.16})
    assert not ex.axial(pressed, force_n=0.1).measured["slack"]


# --- shear and area conservation (thesis 6.2) -------------------------------------------------

def _lateral_run(config, force_n, duration_s=0.3):
    with ex.SegmentRig(ex.segment_config(config)) as rig:
        area0 = float(views.segment_areas_m2(rig.sim.index, rig.sim.data)[0])
        sample = rig.run(duration_s, ex.lateral_load(force_n, ramp_s=0.1))
    return sample, area0


def test_shear_without_internal_torque(config):
    """Thesis 6.2.2-6.2.3, Fig. 4.4: with K_M = 0 the segment is a shear mechanism, so a lateral
    load of 5 mN shears it more than 10 x as much as with the default K_M; with the default
    K_M the shear is beta ~ F s/(2 K_M) (10 %) and the area loss (eq. 6.8) stays below 2 %."""
    force = 5e-3
    held, area0 = _lateral_run(config, force)
    free, _ = _lateral_run(config.replace(**{"shear.stiffness_n_m_rad": 0.0}), force)
    beta = abs(held.last("shear_rad"))
    rest = float(laws.rest_length_m(config.cpg.stance_command,
                                         laws.ElementLaw.from_config(config)))
    assert beta == pytest.approx(float(geometry.shear_angle_under_lateral_force_rad(
        force, rest, config.shear.stiffness_n_m_rad)), rel=0.10)
    assert np.abs(free.shear_rad).max() > 10 * beta
    area_loss = 1.0 - held.area_m2.min() / area0
    assert 0.0 <= area_loss < 0.02
    # the analytic area (eq. 6.7) agrees with the shoelace area of the sheared quadrilateral
    assert held.area_m2[-1] == pytest.approx(
        float(geometry.segment_area_m2(held.last("strut_length_m"), B, held.last("shear_rad"))),
        rel=0.01)


# --- stability (thesis 6.1.4, 6.2.4) ---------------------------------------------------------------

def test_impulse_perturbation_returns_to_equilibrium(config):
    """Thesis 6.1.4 / 6.2.4 (potential-energy minimum): after a 0.2 s impulse of force and torque
    at the anterior bar, the segment returns to its unloaded shape within 1 s (strut 0.1 %,
    theta and beta within 1e-3 rad)."""
    with ex.SegmentRig(ex.segment_config(config)) as rig:
        before = rig.run(0.05)
        rig.set_load((-0.01, 0.01), 3e-5)
        pushed = rig.run(0.2)
        rig.set_load((0.0, 0.0), 0.0)
        after = rig.run(1.0)
    assert abs(pushed.last("shear_rad")) > 0.05          # the impulse really deformed it
    assert abs(pushed.last("strut_length_m") - before.last("strut_length_m")) > 5e-5
    assert after.last("strut_length_m") == pytest.approx(before.last("strut_length_m"), rel=1e-3)
    assert abs(after.last("bending_rad") - before.last("bending_rad")) < 1e-3
    assert abs(after.last("shear_rad")) < 1e-3


# --- force development (thesis 8.3) ---------------------------------------------------------------

def test_calibration_tetanic_force_development_at_resting_length(config):
    """Calibration, not a prediction: ``cable.filter_tau_s`` (0.305 s) was solved from these
    very numbers (Table 8.2 / Fig. 8.4a, model cable: 50 % of the peak tension at 0.26 s, 80 %
    at 0.56 s; docs/equations.md), so this checks the solve and the simulated experiment, not
    the model. Under a 2 s tetanic stimulus at resting length the tension reaches 50 % of its
    peak at 0.26 +- 0.04 s and 80 % at 0.56 +- 0.08 s; it follows the law's
    f = (r cf + cf^2)/(1 + r) within 5 ms and the test is isometric (0.2 % of L0r)."""
    r = ex.tetanic(config)
    m = r.measured
    assert m["t50_s"] == pytest.approx(0.26, abs=0.04)
    assert m["t80_s"] == pytest.approx(0.56, abs=0.08)
    assert m["t50_s"] == pytest.approx(r.reference["formula_t50_s"], abs=5e-3)
    assert m["t80_s"] == pytest.approx(r.reference["formula_t80_s"], abs=5e-3)
    assert m["length_change_m"] < 2e-3 * config.cable.rest_length_relaxed_m
    assert r.passed, ex.format_table(r)
