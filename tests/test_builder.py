"""Foundation: generator, scenes, names, masses, planarity, any number of segments."""

import pathlib
import re

import mujoco
import numpy as np
import pytest

import caterpillar_mj as cm
from caterpillar_mj import names
from caterpillar_mj.models_io import write_models
from caterpillar_mj.terrain import TERRAINS

REPO = pathlib.Path(__file__).resolve().parent.parent
MODELS_DIR = REPO / "models"  # the checked-in generated output


def test_checked_in_models_match_generator(tmp_path):
    written = write_models(out=tmp_path)
    # models/caterpillar.yaml is a copy of the package data: it must not drift either
    assert {"caterpillar.xml", "scene_flat.xml", "caterpillar.yaml"} <= {p.name for p in written}
    for path in written:
        checked_in = MODELS_DIR / path.name
        assert checked_in.exists(), f"{path.name} missing from models/"
        assert _same_text_and_numbers(path.read_text(), checked_in.read_text()), (
            f"models/{path.name} differs from the generator: run `caterpillar-mj generate`")


_NUMBER = re.compile(r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")


def _same_text_and_numbers(a: str, b: str, rel: float = 1e-9) -> bool:
    """The same text, numbers equal to ``rel`` (relative, and 1e-15 absolute): the last of
    a generated number's 12 digits can flip with the numpy build (a 1-ulp difference in a
    terrain geometry computed with trigonometry)."""
    if _NUMBER.sub("#", a) != _NUMBER.sub("#", b):
        return False
    xs, ys = _NUMBER.findall(a), _NUMBER.findall(b)
    return len(xs) == len(ys) and all(
        x == y or abs(float(x) - float(y)) <= rel * max(abs(float(x)), abs(float(y))) + 1e-15
        for x, y in zip(xs, ys))


def test_model_comparison_tolerates_only_the_last_digit():
    a = '<geom size="0.000142114211686 0.01" name="terrain_3"/>'
    assert _same_text_and_numbers(a, a.replace("211686", "211685"))       # 1 ulp-level digit
    assert not _same_text_and_numbers(a, a.replace("0.01", "0.02"))       # a real change
    assert not _same_text_and_numbers(a, a.replace("terrain_3", "terrain_4"))
    assert not _same_text_and_numbers(a, a.replace('name=', 'class='))


def test_generator_is_deterministic():
    assert cm.build_xml() == cm.build_xml()


@pytest.mark.parametrize("terrain", sorted(TERRAINS))
def test_scenes_include_the_robot_and_match_the_builder(terrain):
    """Every scene includes caterpillar.xml and adds only the terrain (geoms, a light, the
    start keyframe); after a reset to its keyframe the body stands exactly where the
    simulation's own model (built for that terrain) puts it, on the same terrain geoms."""
    path = MODELS_DIR / f"scene_{terrain}.xml"
    text = path.read_text()
    assert '<include file="caterpillar.xml"/>' in text
    assert "<body" not in text and "<tendon" not in text and "<actuator" not in text
    scene = mujoco.MjModel.from_xml_path(str(path))
    built = cm.build_model(terrain=terrain)
    assert (scene.nq, scene.nv, scene.nu, scene.ntendon, scene.nsensor, scene.neq,
            scene.ngeom) == (built.nq, built.nv, built.nu, built.ntendon, built.nsensor,
                             built.neq, built.ngeom)
    d_scene, d_built = mujoco.MjData(scene), mujoco.MjData(built)
    if scene.nkey:
        mujoco.mj_resetDataKeyframe(scene, d_scene, 0)
    mujoco.mj_forward(scene, d_scene)
    mujoco.mj_forward(built, d_built)
    for j in range(built.nbody):
        name = mujoco.mj_id2name(built, mujoco.mjtObj.mjOBJ_BODY, j)
        if name.startswith("grip_") or j == 0:
            continue   # mocap anchors are parked off-scene until a grip locks
        k = mujoco.mj_name2id(scene, mujoco.mjtObj.mjOBJ_BODY, name)
        np.testing.assert_allclose(d_scene.xpos[k], d_built.xpos[j], atol=1e-12, err_msg=name)
        np.testing.assert_allclose(d_scene.xmat[k], d_built.xmat[j], atol=1e-12, err_msg=name)
    for k in range(built.ngeom):
        name = mujoco.mj_id2name(built, mujoco.mjtObj.mjOBJ_GEOM, k)
        if name and name.startswith(names.TERRAIN_PREFIX):
            g = mujoco.mj_name2id(scene, mujoco.mjtObj.mjOBJ_GEOM, name)
            np.testing.assert_allclose(d_scene.geom_xpos[g], d_built.geom_xpos[k], atol=1e-12)
            np.testing.assert_allclose(scene.geom_size[g], built.geom_size[k], atol=1e-12)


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
