"""Harder ground: ledges, steps, gaps, rough profiles drawn from the seed, and sharp corners
(geometry, errors, seeds, standing). Crawling on them: tests/test_hard_terrain_crawl.py."""

import math
import subprocess
import sys

import mujoco
import numpy as np
import pytest

import caterpillar_mj as cm
from caterpillar_mj import names
from caterpillar_mj.control.legs import Grip
from caterpillar_mj.terrain import SHARP_RADIUS_M, TerrainError, parse_terrain

HARD_TERRAINS = ["ledge", "ledge:height_m=0.01,radius_m=0.002", "step:height_m=0.002",
                 "step:height_m=-0.002", "step:height_m=0.0005", "gap", "gap:width_m=0.02",
                 "rough", "rough:rms_m=0.0004,wavelength_m=0.004,seed=7",
                 "vertical:radius_m=0.002", "incline:angle_deg=60,radius_m=0.002"]


@pytest.mark.parametrize("spec", HARD_TERRAINS)
def test_label_round_trips(spec):
    terrain = parse_terrain(spec)
    assert parse_terrain(terrain.label) == terrain


@pytest.mark.parametrize("spec, field", [
    ("step:height_m=0.0021", "step.height_m"),
    ("step:height_m=-0.003", "step.height_m"),
    ("step:radius_m=0.01", "step.radius_m"),
    ("ledge:height_m=0.2", "ledge.height_m"),
    ("ledge:height_m=0.01,radius_m=0.006", "ledge.radius_m"),   # two corners > the wall
    ("ledge:radius_m=0.001", "ledge.radius_m"),
    ("gap:width_m=-0.001", "gap.width_m"),
    ("gap:width_m=0.06", "gap.width_m"),
    ("rough:rms_m=0.003", "rough.rms_m"),
    ("rough:wavelength_m=0.001", "rough.wavelength_m"),
    ("rough:rms_m=0.0005,wavelength_m=0.004", "rough.rms_m"),   # steeper than wavelength / 10
    ("rough:seed=1.5", "rough.seed"),
    ("rough:seed=-1", "rough.seed"),
    ("vertical:radius_m=0.0019", "vertical.radius_m"),
    ("incline:radius_m=0.001", "incline.radius_m"),
])
def test_out_of_range_parameters_name_the_field(spec, field):
    with pytest.raises(TerrainError) as err:
        parse_terrain(spec)
    assert err.value.field == field
    assert str(err.value).startswith(field + ":")


def test_cli_exit_2_on_a_bad_terrain():
    proc = subprocess.run([sys.executable, "-m", "caterpillar_mj", "crawl", "--terrain",
                           "step:height_m=0.005", "--duration", "10"], capture_output=True, text=True)
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and "step.height_m" in proc.stderr
    assert "Traceback" not in proc.stderr


# --- geometry ------------------------------------------------------------------------------------

@pytest.mark.slow
@pytest.mark.parametrize("spec", HARD_TERRAINS)
def test_surface_is_continuous_and_projects_back(spec):
    """Pieces join with continuous point and tangent; points at a known arc length and normal
    height project back to them (1e-12 m); arc length increases (also across a gap)."""
    t = parse_terrain(spec)
    for prev, nxt in zip(t.pieces, t.pieces[1:]):
        (x, z), angle = prev.end()
        assert (x, z) == pytest.approx(nxt.start_xz, abs=1e-12)
        assert angle == pytest.approx(nxt.start_angle_rad, abs=1e-12)
    # heights below the tightest corner radius, so the nearest point is unique
    tight = min([1.0 / abs(p.curvature_1_m) for p in t.pieces if p.curvature_1_m] + [1.0])
    s = np.linspace(0.0, t.length_m, 6001)
    for height in (0.0, 0.5 * tight):
        pts = np.array([p + n * height for p, _, n in map(t.frame_at, s)])
        ps, _, dist = t.project(pts)
        assert np.abs(ps - s).max() < 1e-9
        assert np.abs(dist - height).max() < 1e-9
        assert np.all(np.diff(ps) > 0)


@pytest.mark.parametrize("height", [0.002, -0.002, 0.001])
def test_step_has_the_height_and_sharp_edges(height):
    t = parse_terrain(f"step:height_m={height}")
    (x_end, z_end), angle_end = t.pieces[-1].end()
    assert z_end == pytest.approx(height, abs=1e-12)
    assert angle_end == pytest.approx(0.0, abs=1e-12)
    corners = [p for p in t.pieces if p.curvature_1_m]
    assert len(corners) == 2
    assert all(1.0 / abs(p.curvature_1_m) == pytest.approx(SHARP_RADIUS_M) for p in corners)
    # up: concave (CCW) first; down: convex first
    assert math.copysign(1.0, corners[0].curvature_1_m) == math.copysign(1.0, height)
    # the wall is vertical and |H| - 2 r long
    wall = t.pieces[2]
    assert abs(math.sin(wall.start_angle_rad)) == pytest.approx(1.0)
    assert wall.length_m == pytest.approx(abs(height) - 2 * SHARP_RADIUS_M)


def test_ledge_climbs_to_a_horizontal_top():
    t = parse_terrain("ledge:height_m=0.03,radius_m=0.004")
    top = t.pieces[-1]
    assert top.start_xz[1] == pytest.approx(0.03, abs=1e-12)
    assert top.start_angle_rad == pytest.approx(0.0, abs=1e-12)
    assert t.pieces[1].curvature_1_m == pytest.approx(250.0)    # concave corner
    assert t.pieces[3].curvature_1_m == pytest.approx(-250.0)   # convex edge


def test_gap_has_no_geom_and_feet_grip_only_on_the_edges():
    t = parse_terrain("gap:width_m=0.013")
    x0, x1 = 0.05, 0.063
    boxes = t.box_geoms()
    for centre, angle, half in boxes:   # no box face over the gap
        lo, hi = centre[0] - half, centre[0] + half
        assert hi <= x0 + 1e-12 or lo >= x1 - 1e-12
    assert len(boxes) == 2
    above = np.array([[0.0535, 0.001], [0.0595, 0.001]])
    s, surface, dist = t.project(above)
    assert s == pytest.approx([0.0535, 0.0595]) and dist == pytest.approx([0.001, 0.001])
    _, solid, _ = t.project(above, solid_only=True)
    np.testing.assert_allclose(solid, [[x0, 0.0], [x1, 0.0]], atol=1e-12)
    model = cm.build_model(terrain=t)
    assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, names.terrain_geom(1)) >= 0
    assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, names.terrain_geom(2)) < 0


# --- rough ground and the seed ----------------------------------------------------------------

def _inner_heights(t):
    """Surface heights (m) over the rough window, away from its tapered ends."""
    _, p, _ = t.sample(2e-5)
    wave = t.params["wavelength_m"]
    x0 = t.params["run_up_m"]
    inner = (p[:, 0] > x0 + wave) & (p[:, 0] < x0 + 0.16 - wave)
    return p[inner, 1]


@pytest.mark.parametrize("rms, wave", [(3e-4, 0.01), (4e-4, 0.004), (2e-3, 0.02), (1e-4, 0.02)])
def test_rough_profile_has_the_rms(rms, wave):
    """The surface actually built (the arc chain) has the asked RMS height within 3 %, and
    meets the flat ground again after the window: tangent within 1 mrad, height within 2 % of
    the RMS (the arc chain integrates the knot tangents; steep profiles drift by ~1.5 %)."""
    t = parse_terrain(f"rough:rms_m={rms},wavelength_m={wave}")
    z = _inner_heights(t)
    assert np.sqrt(np.mean((z - z.mean()) ** 2)) == pytest.approx(rms, rel=0.03)
    (_, z_end), angle_end = t.pieces[-1].start_xz, t.pieces[-1].start_angle_rad
    assert abs(z_end) < 0.02 * rms and abs(angle_end) < 1e-3


def test_rough_profile_follows_the_seed():
    same = parse_terrain("rough", seed=4), parse_terrain("rough", seed=4)
    assert same[0] == same[1] and same[0].params["seed"] == 4
    profiles = [_inner_heights(parse_terrain("rough", seed=k)) for k in range(5)]
    for a in range(5):
        for b in range(a + 1, 5):
            n = min(len(profiles[a]), len(profiles[b]))
            assert np.abs(profiles[a][:n] - profiles[b][:n]).max() > 1e-4
    # a seed written in the terrain string wins over the run's
    assert parse_terrain("rough:seed=2", seed=9).params["seed"] == 2
    # the other terrains ignore the seed
    assert parse_terrain("step", seed=3) == parse_terrain("step")


def test_the_run_seed_reaches_the_terrain():
    with cm.Simulation(terrain="rough", seed=3, high_level=None) as sim:
        assert sim.terrain.params["seed"] == 3
        label = sim.terrain.label
    assert parse_terrain(label) == parse_terrain("rough", seed=3)


def test_sweep_runs_get_their_seed_profile(tmp_path):
    from caterpillar_mj.sweep import load_spec

    path = tmp_path / "s.yaml"
    path.write_text("duration_s: 1\nseeds: [0, 1]\nterrains: [rough, step]\n")
    runs = load_spec(path).runs
    labels = [r.terrain_label for r in runs]
    assert labels[0].endswith("seed=0") and labels[1].endswith("seed=1")
    assert labels[2] == labels[3] == parse_terrain("step").label
    assert len({r.hash for r in runs}) == 4


# --- standing -------------------------------------------------------------------------------------

@pytest.mark.parametrize("spec", ["ledge", "step:height_m=-0.002", "gap", "rough"])
def test_stands_one_second(spec):
    """Without a high level the body stands 1 s on the run-up of each terrain, every foot
    locked one foot radius (+-20 um) off the surface, with no MuJoCo warning."""
    config = cm.load_config()
    with cm.Simulation(config, terrain=spec, high_level=None) as sim:
        traj = sim.run(1.0)
        warnings = [i for i in range(len(sim.data.warning)) if sim.data.warning[i].number]
        terrain = sim.terrain
    assert not traj.failed, traj.error
    assert warnings == []
    assert np.all(traj.grip_state == int(Grip.LOCKED))
    _, _, height = terrain.project(traj.foot_xz_m[-1])
    assert np.abs(height - config.geometry.foot_radius_m).max() < 20e-6
