"""MJWarp engine (optional dependency ``mujoco-warp``) against MuJoCo C, on Warp's CPU device.

Skipped when ``mujoco_warp`` is not installed. The first test of a run on a machine with an
empty Warp kernel cache compiles the kernels (about 30 s on the 2-core project machine).

Reference: the same model stepped by ``mujoco.mj_step`` on a copy of the crawl's ``MjData``
with the controls held. MJWarp computes in float32; from a 2 s crawling state, over 400 substeps
(0.5 s), sites and slide joints stay within about 1e-6 m of C and hinge angles within 3e-4
rad (measured), so the tolerances are 1e-5 m and 1e-3 rad; every test also checks that the compared quantity moved or differs by well over the
tolerance, so agreement is not that of two unchanged states.
"""

from __future__ import annotations

import copy

import mujoco
import numpy as np
import pytest

pytest.importorskip("mujoco_warp")

from caterpillar_mj.config import load_config  # noqa: E402
from caterpillar_mj.engines import EngineError  # noqa: E402
from caterpillar_mj.engines.warp import WarpEngine  # noqa: E402
from caterpillar_mj.simulation import Simulation  # noqa: E402

TOL_M = 1e-5
TOL_HINGE_RAD = 1e-3
NSTEP = 400


@pytest.fixture(scope="module")
def crawl():
    """(model, data) of the native-backend thesis crawl after 2 s."""
    sim = Simulation(load_config("caterpillar").replace(**{"controller.backend": "native"}))
    sim.run(2.0)
    return sim.model, sim.data


def c_reference(model, data, nstep, edit=None):
    """``MjData`` after ``nstep`` ``mj_step`` from a copy of ``data`` (``edit(d)`` first)."""
    d = copy.copy(data)
    if edit is not None:
        edit(d)
    for _ in range(nstep):
        mujoco.mj_step(model, d)
    return d


def _slide_hinge(model):
    """qpos addresses of the slide joints (m) and of the hinge joints (rad)."""
    adr = model.jnt_qposadr
    return (adr[model.jnt_type == mujoco.mjtJoint.mjJNT_SLIDE],
            adr[model.jnt_type == mujoco.mjtJoint.mjJNT_HINGE])


def assert_world_matches(engine, w, ref, model):
    """World ``w`` of ``engine`` against the C ``MjData`` ``ref``: sites, slides, hinges."""
    slide, hinge = _slide_hinge(model)
    qpos = engine.field("qpos")[w]
    err_site = np.abs(engine.field("site_xpos")[w] - ref.site_xpos).max()
    err_slide = np.abs(qpos[slide] - ref.qpos[slide]).max()
    err_hinge = np.abs(qpos[hinge] - ref.qpos[hinge]).max()
    assert err_site < TOL_M and err_slide < TOL_M and err_hinge < TOL_HINGE_RAD, (
        f"world {w}: sites {err_site:.2e} m, slides {err_slide:.2e} m, hinges {err_hinge:.2e} rad")


def assert_differs(a, b):
    """The C runs ``a`` and ``b`` differ by well over the tolerance (the edit has an effect)."""
    diff = np.abs(a.site_xpos - b.site_xpos).max()
    assert diff > 10 * TOL_M, f"the edit moves the sites by only {diff:.2e} m"


def test_matches_mujoco_c(crawl):
    """Every 50 of 400 substeps: sites, slides, site tendons within 1e-5 m, hinges 1e-3 rad.

    Measured (2 worlds, 0.5 s from the 2 s crawl state): sites 1e-6 m, slides 2e-7 m, hinge
    angles 3e-4 rad (a leg contact that flickers on and off every substep in C too makes a
    short strut's hinges chatter by 1e-4 rad in float32; its sites move by < 1e-6 m).
    """
    model, data = crawl
    slide, hinge = _slide_hinge(model)
    # Spatial (site) tendons, in m; the fixed tendons are sums of joint angles (rad).
    spatial = model.wrap_type[model.tendon_adr] == mujoco.mjtWrap.mjWRAP_SITE
    engine = WarpEngine(model, 2, device="cpu", data=data)
    ref = copy.copy(data)
    err = {"site_xpos": 0.0, "subtree_com": 0.0, "slide": 0.0, "hinge": 0.0, "ten_length": 0.0}
    for _ in range(NSTEP // 50):
        engine.step(None, 50)
        for _ in range(50):
            mujoco.mj_step(model, ref)
        qpos = engine.field("qpos")
        err["slide"] = max(err["slide"], np.abs(qpos[:, slide] - ref.qpos[slide]).max())
        err["hinge"] = max(err["hinge"], np.abs(qpos[:, hinge] - ref.qpos[hinge]).max())
        # Derived fields after step: those before the last substep, as MjData after mj_step.
        for name in ("site_xpos", "subtree_com"):
            err[name] = max(err[name], np.abs(engine.field(name) - getattr(ref, name)).max())
        err["ten_length"] = max(err["ten_length"], np.abs(
            engine.field("ten_length")[:, spatial] - ref.ten_length[spatial]).max())
        np.testing.assert_array_equal(engine.field("time"), ref.time)
    moved = np.abs(ref.site_xpos - data.site_xpos).max()
    assert moved > 100 * TOL_M, f"the reference barely moved ({moved:.2e} m)"
    print("max error over 400 substeps:", {k: f"{v:.2e}" for k, v in err.items()})
    assert err.pop("hinge") < TOL_HINGE_RAD, err
    assert max(err.values()) < TOL_M, err
    # After forward: those of the current state (C: mj_forward of the same data).
    mujoco.mj_forward(model, ref)
    engine.forward()
    assert np.abs(engine.field("site_xpos") - ref.site_xpos).max() < TOL_M
    assert engine.field("qpos").dtype == np.float64


def _write_ctrl(fields, w):
    fields["ctrl"][w, 0] = 1.0                         # cable_1_top fully shrunk


def _write_eq_active(fields, w):
    fields["eq_active"][w, 8] = 0.0                    # release grip_8


def _write_mocap_pos(fields, w):
    fields["mocap_pos"][w, 4, 0] += 2e-3               # drag grip_4's anchor 2 mm forward


WRITES = {"ctrl": _write_ctrl, "eq_active": _write_eq_active, "mocap_pos": _write_mocap_pos}


@pytest.mark.parametrize("name", sorted(WRITES))
def test_write_changes_only_its_world(crawl, name):
    model, data = crawl
    nstep = 200
    assert data.eq_active[8] and data.eq_active[4], "grips 4 and 8 are expected on"
    engine = WarpEngine(model, 2, device="cpu", data=data)
    fields = {k: engine.field(k) for k in ("ctrl", "eq_active", "mocap_pos")}
    WRITES[name](fields, 1)
    engine.step(None, nstep)

    def edit(d):
        c_fields = {"ctrl": d.ctrl[None], "eq_active": d.eq_active[None],
                    "mocap_pos": d.mocap_pos[None]}
        WRITES[name](c_fields, 0)

    plain = c_reference(model, data, nstep)
    edited = c_reference(model, data, nstep, edit)
    assert_differs(edited, plain)
    assert_world_matches(engine, 0, plain, model)
    assert_world_matches(engine, 1, edited, model)


def test_step_ids_leaves_other_worlds(crawl):
    model, data = crawl
    engine = WarpEngine(model, 2, device="cpu", data=data)
    nstep = 200
    before = {k: engine.field(k)[1].copy() for k in ("time", "qpos", "qvel", "act", "site_xpos")}
    engine.step([0], nstep)
    for k, v in before.items():
        np.testing.assert_array_equal(engine.field(k)[1], v, err_msg=k)
    ref = c_reference(model, data, nstep)
    assert_world_matches(engine, 0, ref, model)
    # World 1 then advances from its own state, and world 0 stays.
    world0 = engine.field("qpos")[0].copy()
    engine.step([1], nstep)
    np.testing.assert_array_equal(engine.field("qpos")[0], world0)
    assert_world_matches(engine, 1, ref, model)
    assert engine.field("time")[1] == ref.time


def test_per_world_model_field(crawl):
    model, data = crawl
    nstep = 200
    engine = WarpEngine(model, 2, device="cpu", data=data)
    gain = np.tile(model.actuator_gainprm, (2, 1, 1))
    gain[1, 0, 0] *= 3.0                                # cable_1_top 3x stiffer
    engine.set_model_field("actuator_gainprm", gain)
    engine.step(None, nstep)
    stiff = copy.copy(model)
    stiff.actuator_gainprm[0, 0] *= 3.0
    plain, edited = c_reference(model, data, nstep), c_reference(stiff, data, nstep)
    assert_differs(edited, plain)
    assert_world_matches(engine, 0, plain, model)
    assert_world_matches(engine, 1, edited, model)
    with pytest.raises(NotImplementedError, match="body_parentid"):
        engine.set_model_field("body_parentid", np.zeros((2, model.nbody)))
    with pytest.raises(ValueError, match="actuator_gainprm"):
        engine.set_model_field("actuator_gainprm", gain[:1])


def test_bad_world_fails_alone(crawl):
    model, data = crawl
    engine = WarpEngine(model, 2, device="cpu", data=data)
    engine.field("qvel")[1, 0] = np.nan
    bad_qpos = engine.field("qpos")[1].copy()
    with pytest.raises(EngineError) as info:
        engine.step(None, 10)
    assert info.value.ids == [1]
    np.testing.assert_array_equal(engine.field("qpos")[1], bad_qpos)
    assert_world_matches(engine, 0, c_reference(model, data, 10), model)


def test_batch_simulation_flat_crawl_matches_c_engine():
    """1 s flat crawl, 2 randomized worlds: ``engine="warp"`` against ``engine="mujoco"``.

    Measured (mujoco-warp 4.0): feet 1.1e-7 m, centre of mass 1.4e-8 m, cable and strut
    lengths 1.3e-7 m. With mujoco-warp 4.2: world 0 within 1.9e-8 m; world 1 within 1e-8 m
    until the touchdown at 0.67 s, where its rear foot differs by 8.1e-6 m for one record
    and 0.59e-6 m after (float32 contact onset). The grips, strides and events are the
    same. The two worlds' feet differ by 1.3e-4 m (their drawn parameters are per-world
    model fields), over ten times the tolerance: agreement within it is not that of two
    worlds that could not differ.
    """
    from caterpillar_mj.batch import BatchSimulation

    config = load_config("caterpillar").replace(**{
        "controller.backend": "native", "sim.randomize.enabled": True})
    runs = {engine: BatchSimulation(config, "flat", seeds=[0, 1], engine=engine).run(1.0)
            for engine in ("mujoco", "warp")}
    worst = 0.0
    for c, w in zip(runs["mujoco"], runs["warp"]):
        assert not c.failed and not w.failed, (c.error, w.error)
        for name in ("foot_xz_m", "com_xz_m", "cable_length_m", "strut_length_m"):
            err = np.abs(getattr(w, name) - getattr(c, name)).max()
            assert err < TOL_M, f"{name}: {err:.2e} m"
            worst = max(worst, err)
        np.testing.assert_array_equal(w.grip_state, c.grip_state)
        np.testing.assert_array_equal(w.eq_active, c.eq_active)
        np.testing.assert_array_equal(w.stride, c.stride)
        assert w.events == c.events
    moved = np.ptp(runs["mujoco"][0].foot_xz_m[..., 0], axis=0).max()
    assert moved > 100 * TOL_M, f"the feet moved only {moved:.2e} m"
    between = np.abs(runs["mujoco"][0].foot_xz_m - runs["mujoco"][1].foot_xz_m).max()
    assert between > 10 * TOL_M, f"worlds differ by {between:.2e} m, engines by {worst:.2e} m"
