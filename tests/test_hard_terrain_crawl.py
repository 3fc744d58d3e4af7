"""The default controller on hard ground: whole-body terrain fitting (grip normals + bar
orientation sensors), no-ground steps and cantilevers, and the targets of docs/terrains.md.

The targets (velocity as a fraction of the flat crawl's, 40 s crawls, default config) are the
design targets of the hard-ground work: sharp concave corners >= 70 %, the 20 mm transitions
still >= 90 %, 2 mm steps >= 70 %, rough ground >= 80 %; the ledge and the gap are crossed.
"""

import math

import numpy as np
import pytest

import caterpillar_mj as cm
from caterpillar_mj.control import fitting
from caterpillar_mj.control.hierarchy import HighLevelController
from caterpillar_mj.terrain import parse_terrain

from shared_runs import thesis_crawl


def _crawl(terrain: str, duration_s: float = 40.0, overrides: tuple = ()):
    return thesis_crawl(terrain, duration_s, overrides)


def _fraction_of_flat(terrain: str) -> float:
    flat = _crawl("flat").metrics["velocity_m_s"]
    return _crawl(terrain).metrics["velocity_m_s"] / flat


# --- the fitting's parts ---------------------------------------------------------------------

UP, WALL = (0.0, 1.0), (-1.0, 0.0)


def test_level_ground_wants_no_bend():
    axes = np.tile(UP, (9, 1))
    assert np.allclose(fitting.wanted_bends_rad(axes, np.tile(UP, (9, 1)), np.ones(9, bool),
                                                math.radians(25)), 0.0)
    assert not fitting.engaged(np.tile(UP, (9, 1)), np.ones(9, bool), math.radians(3))


def test_a_wall_at_the_head_spreads_a_concave_bend_backwards():
    """Head feet on a wall (normal -x), the rest on the floor, bars upright: the bars must turn
    by -90 deg (pitch of the wall's normal) at the head; the turn is spread backwards in
    concave bends (theta < 0: top cable shorter) of at most the bound."""
    normals = np.array([UP] * 7 + [WALL] * 2)
    bound = math.radians(25)
    theta = fitting.wanted_bends_rad(np.tile(UP, (9, 1)), normals, np.ones(9, bool), bound)
    assert np.all(theta <= 1e-12) and np.all(theta >= -bound - 1e-12)
    assert theta.sum() == pytest.approx(-math.pi / 2)
    assert theta[-1] == pytest.approx(0.0)             # both head bars on the wall
    assert np.count_nonzero(theta) == 4                # 90 deg over ceil(90 / 25) segments
    assert fitting.engaged(normals, np.ones(9, bool), math.radians(3))
    # a foot that does not grip takes its neighbours' wanted pitch
    free = np.ones(9, bool)
    free[8] = False
    theta_free = fitting.wanted_bends_rad(np.tile(UP, (9, 1)), normals, free, bound)
    assert theta_free[-1] == pytest.approx(0.0) and theta_free.sum() == pytest.approx(-math.pi / 2)


def test_no_ground_watch_ends_a_step_once():
    watch = fitting.NoGroundWatch(3, no_ground_s=0.6)
    lifted = np.array([False, True, False])
    watch.track(0.0, lifted, [])
    watch.track(1.0, np.zeros(3, bool), [])          # leg 1 lowered at t = 1 s
    assert watch.due(1.5) == [] and watch.next_deadline_s() == pytest.approx(1.6)
    assert watch.due(1.6) == [1] and watch.unsupported == {1}
    assert watch.due(5.0) == []                      # reported once
    watch.track(5.0, np.zeros(3, bool), [1])         # it touched down after all
    assert watch.unsupported == set()


def test_fitting_can_be_switched_off():
    assert HighLevelController(cm.load_config(overrides=["fitting.enabled=false"])).fitting is None
    assert HighLevelController(cm.load_config()).fitting is not None


@pytest.mark.slow
def test_flat_crawl_is_the_thesis_crawl_bit_for_bit():
    """On flat ground the fitting never engages and no foot misses the ground: the crawl is
    identical with the fitting switched off (the thesis's Mode I only)."""
    on = _crawl("flat", 12.0)
    off = _crawl("flat", 12.0, ("fitting.enabled=false",))
    assert np.array_equal(on.trajectory.qpos, off.trajectory.qpos)


# --- crawling -------------------------------------------------------------------------------

@pytest.mark.slow
@pytest.mark.parametrize("terrain, least", [
    ("vertical:radius_m=0.002", 0.70), ("incline:angle_deg=60,radius_m=0.002", 0.70),
    ("vertical", 0.90), ("incline:angle_deg=60", 0.90),
    ("step:height_m=0.002", 0.70), ("step:height_m=-0.002", 0.70),
])
def test_corners_and_steps_keep_the_pace(terrain, least):
    result = _crawl(terrain)
    assert not result.trajectory.failed, result.trajectory.error
    assert not result.metrics["detached"]
    assert _fraction_of_flat(terrain) >= least
    # past the feature (it starts at the end of the 50 mm run-up): the whole body for the
    # step, the head 20 mm up the slope or wall
    s = _feet_s(result)
    assert s[-1] > 0.05 + 0.02
    if terrain.startswith("step"):
        assert s[0] > 0.05 + 0.002


@pytest.mark.slow
def test_step_up_stalls_with_the_feet_pinned_on_the_riser():
    """What climbs the 2 mm step: feet that land on the riser just below its top edge hook
    over the edge (legs.edge_span_m). Pinned on the vertical face instead, the head folds
    up against the riser (65 % of flat, docs/terrains.md)."""
    result = _crawl("step:height_m=0.002", 40.0, ("legs.edge_span_m=0",))
    assert result.metrics["velocity_m_s"] < 0.70 * _crawl("flat").metrics["velocity_m_s"]


def _pin_normal(terrain, s_m, span_m):
    return terrain.pin_normals(np.array([s_m]), np.array([span_m]))[0]


def test_edge_grip_normal_tilts_only_near_a_convex_edge():
    span = 5e-3
    up = parse_terrain("step:height_m=0.002")
    # on the riser 0.2 mm below the top edge (riser from s = 50 to 52 mm): the chord from
    # s = 49.3 mm (floor, x = 49.3 mm) to 54.3 mm (top, x = 52.3 mm) rises 2 mm over 3 mm
    n = _pin_normal(up, 0.0518, span)
    assert math.degrees(math.atan2(n[0], n[1])) == pytest.approx(-math.degrees(math.atan2(2, 3)),
                                                                 abs=0.5)
    assert np.hypot(*n) == pytest.approx(1.0)
    # far from the edge, or with no span: the normal at the grip
    assert np.array_equal(_pin_normal(up, 0.06, span), up.frame_at(0.06)[2])
    riser = up.frame_at(0.0518)[2]
    assert np.allclose(riser, [-1.0, 0.0])
    assert np.array_equal(_pin_normal(up, 0.0518, 0.0), riser)
    # a concave corner and its wall (no convex piece): unchanged, so the corners climb as before
    wall = parse_terrain("vertical:radius_m=0.002")
    for s in (0.0505, 0.052, 0.06):
        assert np.array_equal(_pin_normal(wall, s, span), wall.frame_at(s)[2])


@pytest.mark.slow
def test_sharp_corner_stalls_without_the_fitting():
    """The fitting is what climbs the sharp corner: the thesis's Mode I alone stalls there."""
    result = _crawl("incline:angle_deg=60,radius_m=0.002", 40.0, ("fitting.enabled=false",))
    flat = _crawl("flat").metrics["velocity_m_s"]
    assert result.metrics["velocity_m_s"] < 0.3 * flat


def _feet_s(result):
    t = parse_terrain(result.terrain)
    s, _, _ = t.project(result.trajectory.foot_xz_m[-1])
    return s


@pytest.mark.slow
def test_crosses_the_13_mm_gap_and_keeps_crawling():
    result = _crawl("gap:width_m=0.013", 60.0)
    far_edge = 0.05 + 0.013
    s = _feet_s(result)
    assert not result.trajectory.failed
    assert s[0] > far_edge + 0.02     # the tail is 20 mm past the far edge
    assert np.all(np.diff(s) > 0)     # the body lies in order along the surface


@pytest.mark.slow
def test_a_body_that_falls_into_the_gap_is_detached():
    """A randomized draw (seed 2) does not reach the far edge: its front droops into the gap,
    the body swings under the run-up and hangs there by its tail feet, still gripping, its
    centre of mass 8 mm behind the surface. That is detached (more than one bar length
    behind); the crossing body never goes below +1.9 mm, nor a ledge crawl below -1.6 mm."""
    drawn = ("sim.randomize.enabled=true",)
    fell = thesis_crawl("gap:width_m=0.013", 30.0, drawn, seed=2)
    assert fell.metrics["detached"] and fell.metrics["velocity_m_s"] < 0.5e-3   # crossing: 1.47
    assert not thesis_crawl("gap:width_m=0.013", 30.0, drawn, seed=3).metrics["detached"]


@pytest.mark.slow
def test_climbs_the_ledge_and_crawls_over_its_top():
    result = _crawl("ledge:height_m=0.03", 60.0)
    t = parse_terrain(result.terrain)
    top_edge = sum(p.length_m for p in t.pieces[:4])
    s = _feet_s(result)
    assert s[-1] > top_edge + 0.02    # the head is 20 mm past the top edge
    assert s[0] > top_edge            # the whole body is on the top


@pytest.mark.slow
@pytest.mark.parametrize("seed", [0, 1])
def test_rough_ground_keeps_the_pace(seed):
    result = thesis_crawl("rough:rms_m=0.0003", 40.0, seed=seed)
    assert result.terrain.endswith(f"seed={seed}")
    assert result.metrics["velocity_m_s"] >= 0.8 * _crawl("flat").metrics["velocity_m_s"]


# --- suite ----------------------------------------------------------------------------------

def test_suite_tasks_draw_the_profile_from_random():
    from caterpillar_mj import suite

    envs = [suite.load("crawl_rough", task_kwargs={"random": k}) for k in (3, 3, 4)]
    labels = [env.physics.terrain.label for env in envs]
    assert labels[0] == labels[1] != labels[2]
    assert labels[0].endswith("seed=3")
    for task, name in [("climb_corner", "vertical"), ("climb_ledge", "ledge"),
                       ("cross_step", "step"), ("cross_gap", "gap")]:
        env = suite.load(task, task_kwargs={"random": 0})
        assert env.physics.terrain.name == name
        env.reset()
        step = env.step(np.zeros(2))
        assert np.isfinite(step.reward)
