"""Foundation: generator, names, masses, planarity, any number of segments (issue 2)."""

import filecmp
import pathlib

import mujoco
import numpy as np
import pytest

import caterpillar_mj as cm
from caterpillar_mj import names
from caterpillar_mj.models_io import MODELS_DIR, write_models

REPO = pathlib.Path(__file__).resolve().parent.parent


def test_checked_in_models_match_generator(tmp_path):
    written = write_models(out=tmp_path)
    assert written
    for path in written:
        checked_in = MODELS_DIR / path.name
        assert checked_in.exists(), f"{path.name} missing from models/"
        assert filecmp.cmp(path, checked_in, shallow=False), (
            f"models/{path.name} differs from the generator: run `caterpillar-mj generate`")


def test_generator_is_deterministic():
    assert cm.build_xml() == cm.build_xml()


def test_scene_flat_includes_robot_and_matches_builder():
    scene = mujoco.MjModel.from_xml_path(str(MODELS_DIR / "scene_flat.xml"))
    built = cm.build_model()
    assert (scene.nq, scene.nv, scene.nu, scene.ntendon, scene.nsensor, scene.neq) == (
        built.nq, built.nv, built.nu, built.ntendon, built.nsensor, built.neq)
    assert "include" in (MODELS_DIR / "scene_flat.xml").read_text()


def test_names_and_mass():
    m = cm.build_model()
    for j in range(9):
        for kind, name in ((mujoco.mjtObj.mjOBJ_BODY, names.bar(j)),
                           (mujoco.mjtObj.mjOBJ_EQUALITY, names.grip(j)),
                           (mujoco.mjtObj.mjOBJ_SENSOR, names.foot_touch(j)),
                           (mujoco.mjtObj.mjOBJ_JOINT, names.leg_lift(j))):
            assert mujoco.mj_name2id(m, kind, name) >= 0, name
    for i in range(1, 9):
        assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, names.strut_slide(i)) >= 0
        for side in ("top", "bottom"):
            assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_TENDON, names.cable(i, side)) >= 0
    cables = [m.tendon(t).name for t in range(m.ntendon) if m.tendon(t).name.startswith("cable_")]
    assert len(cables) == 16
    # thesis 8.1: 0.18 g per segment, 8 segments
    assert np.sum(m.body_mass) == pytest.approx(8 * 0.18e-3, rel=0.05)
    assert m.neq == 9 and not m.eq_active0.any()


def test_planarity_under_gravity():
    with cm.Simulation(high_level=None) as sim:
        sim.step(int(2.0 / sim.model.opt.timestep))
        d = sim.data
        assert np.abs(d.xpos[1:, 1]).max() < 1e-9
        # rotation only about y: the y axis of every body stays (0, 1, 0)
        ymat = d.xmat[1:].reshape(-1, 3, 3)[:, :, 1]
        assert np.abs(ymat - [0, 1, 0]).max() < 1e-9


@pytest.mark.parametrize("n", [1, 2, 8, 12])
def test_any_segment_count_builds_and_simulates(n):
    cfg = cm.load_config(overrides={"geometry.n_segments": n})
    with cm.Simulation(cfg, high_level=None) as sim:
        assert sim.index.n_segments == n
        sim.step(int(1.0 / sim.model.opt.timestep))
        warnings = [w.number for w in sim.data.warning]
        assert sum(warnings) == 0, warnings
        assert np.all(np.isfinite(sim.data.qpos))
