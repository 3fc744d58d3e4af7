"""Terrains: parsing, errors, surface geometry, and standing on every terrain."""

import math

import mujoco
import numpy as np
import pytest

import caterpillar_mj as cm
from caterpillar_mj import names
from caterpillar_mj import terrain as terrain_module
from caterpillar_mj.control.legs import Grip
from caterpillar_mj.terrain import TERRAINS, TerrainError, parse_terrain

# The thesis terrains (discussion: sharp incline, curved, upside down, vertical) and flat.
THESIS_TERRAINS = ["flat", "incline:angle_deg=30", "incline:angle_deg=60", "vertical", "curved",
                   "upside_down"]
# Arc-bearing variants too: a tight transition and a steep, tight bump.
GEOMETRY_TERRAINS = THESIS_TERRAINS + ["incline:angle_deg=90,radius_m=0.002",
                                       "curved:radius_m=0.005,angle_deg=90", "incline:angle_deg=0"]


# --- parsing ---------------------------------------------------------------------------------

@pytest.mark.parametrize("name", list(TERRAINS))
def test_every_terrain_parses_with_defaults(name):
    terrain = parse_terrain(name)
    assert terrain.name == name
    assert terrain.length_m > 0.3


@pytest.mark.parametrize("spec", GEOMETRY_TERRAINS + ["incline:angle_deg=33.33333333333"])
def test_label_round_trips(spec):
    terrain = parse_terrain(spec)
    assert parse_terrain(terrain.label) == terrain


def test_parameters_are_used():
    t = parse_terrain("incline: angle_deg = 45 , radius_m=0.02")
    assert t.params["angle_deg"] == 45.0 and t.params["radius_m"] == 0.02
    _, tangent, _ = t.frame_at(t.length_m)
    assert math.degrees(math.atan2(tangent[1], tangent[0])) == pytest.approx(45.0, abs=1e-9)
    wall = parse_terrain("vertical")
    _, tangent, _ = wall.frame_at(wall.length_m)
    assert tangent == pytest.approx([0.0, 1.0], abs=1e-12)


def test_mapping_and_yaml_file(tmp_path):
    assert parse_terrain({"name": "curved", "params": {"radius_m": 0.02}}) == parse_terrain(
        "curved:radius_m=0.02")
    path = tmp_path / "slope.yaml"
    path.write_text("name: incline\nparams:\n  angle_deg: 20\n")
    assert parse_terrain(str(path)) == parse_terrain("incline:angle_deg=20")


@pytest.mark.parametrize("spec, field", [
    ("moon", "terrain"),
    ("incline:slope=3", "incline.slope"),
    ("incline:angle_deg=abc", "incline.angle_deg"),
    ("incline:angle_deg=95", "incline.angle_deg"),
    ("incline:angle_deg=-1", "incline.angle_deg"),
    ("incline:angle_deg=nan", "incline.angle_deg"),
    ("incline:angle_deg=30,angle_deg=40", "incline.angle_deg"),
    ("incline:angle_deg", "incline.angle_deg"),
    ("curved:radius_m=0", "curved.radius_m"),
    ("flat:angle_deg=3", "flat.angle_deg"),
    ("upside_down:x=1", "upside_down.x"),
    ({"name": "incline", "params": [1]}, "incline.params"),
    ({"name": "incline", "size": 1}, "terrain.size"),
    (42, "terrain"),
])
def test_bad_terrains_name_the_field(spec, field):
    with pytest.raises(TerrainError) as err:
        parse_terrain(spec)
    assert err.value.field == field
    assert isinstance(err.value, ValueError)
    assert str(err.value).startswith(field + ":")


def test_bad_yaml_files(tmp_path):
    with pytest.raises(TerrainError, match="not found"):
        parse_terrain(str(tmp_path / "missing.yaml"))
    path = tmp_path / "bad.yaml"
    path.write_text("params: {angle_deg: 3}\n")
    with pytest.raises(TerrainError, match="'name'"):
        parse_terrain(str(path))
    path.write_text("name: [unclosed\n")
    with pytest.raises(TerrainError, match="invalid YAML"):
        parse_terrain(str(path))


# --- geometry ----------------------------------------------------------------------------------

@pytest.mark.parametrize("spec", GEOMETRY_TERRAINS)
def test_surface_is_continuous_with_continuous_tangent(spec):
    t = parse_terrain(spec)
    start = 0.0
    for prev, nxt in zip(t.pieces, t.pieces[1:]):
        (x, z), angle = prev.end()
        assert (x, z) == pytest.approx(nxt.start_xz, abs=1e-12)
        assert angle == pytest.approx(nxt.start_angle_rad, abs=1e-12)
        start += prev.length_m


@pytest.mark.parametrize("spec", GEOMETRY_TERRAINS)
@pytest.mark.parametrize("height_m", [0.0, 1.5e-3, -0.5e-3])
def test_project_inverts_the_surface_frame(spec, height_m):
    """Points at a known arc length and normal height project back to them (1e-12 m), and arc
    length stays continuous and increasing, also 20 mm past both ends of the surface."""
    t = parse_terrain(spec)
    s = np.linspace(-0.02, t.length_m + 0.02, 4001)
    pts = []
    for si in s:
        p, tangent, normal = t.frame_at(si)
        p = p + tangent * (si - np.clip(si, 0.0, t.length_m))
        pts.append(p + normal * height_m)
    ps, surface, dist = t.project(np.array(pts))
    assert np.abs(ps - s).max() < 1e-12
    assert np.abs(dist - height_m).max() < 1e-12
    assert np.all(np.diff(ps) > 0)
    assert np.abs(np.hypot(*(np.array(pts) - surface).T) - abs(height_m)).max() < 1e-12


def _box_faces(t, boxes):
    """Top face of every box: (start point, end point), in order along the surface."""
    faces = []
    for centre, angle, half in boxes:
        tangent = np.array([math.cos(angle), math.sin(angle)])
        normal = np.array([-tangent[1], tangent[0]])
        mid = centre + normal * t.thickness_m / 2
        faces.append((mid - tangent * half, mid + tangent * half))
    return faces


def _distance_to_segment(p, a, b):
    ab = b - a
    u = np.clip(((p - a) @ ab) / (ab @ ab), 0.0, 1.0)
    return float(np.hypot(*(p - (a + u * ab))))


def _segments_distance(a0, b0, a1, b1):
    """Distance between two segments: 0 where they cross or touch."""
    def cross(o, p, q):
        return (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0])

    d1, d2 = cross(a1, b1, a0), cross(a1, b1, b0)
    d3, d4 = cross(a0, b0, a1), cross(a0, b0, b1)
    if d1 * d2 < 0 and d3 * d4 < 0:
        return 0.0
    return min(_distance_to_segment(a0, a1, b1), _distance_to_segment(b0, a1, b1),
               _distance_to_segment(a1, a0, b0), _distance_to_segment(b1, a0, b0))


@pytest.mark.parametrize("spec", [s for s in GEOMETRY_TERRAINS if s != "flat"])
def test_boxes_tile_the_surface_without_cracks(spec):
    """Consecutive box faces share a point of the surface (no crack, 1e-12 m), every face
    lies on the body's side within 2 um of the exact surface (the sagitta bound), and the
    compiled scene has exactly these boxes."""
    t = parse_terrain(spec)
    boxes = t.box_geoms()
    faces = _box_faces(t, boxes)
    for (a0, b0), (a1, b1) in zip(faces, faces[1:]):
        assert _segments_distance(a0, b0, a1, b1) < 1e-12
    surface = np.concatenate([piece.point(np.linspace(0.0, piece.length_m, 2001))[0]
                              for piece in t.pieces])
    a, b = np.array([f[0] for f in faces]), np.array([f[1] for f in faces])
    ab = b - a
    rel = surface[:, None, :] - a[None]
    u = np.clip((rel * ab).sum(-1) / (ab * ab).sum(-1), 0.0, 1.0)
    gap = np.hypot(*(rel - u[..., None] * ab).transpose(2, 0, 1)).min(1)
    assert gap.max() < 2.0e-6 + 1e-9
    model = cm.build_model(terrain=t)
    n_geoms = sum(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, names.terrain_geom(k)) >= 0
                  for k in range(len(boxes) + 1))
    assert n_geoms == len(boxes)


@pytest.mark.parametrize("spec", THESIS_TERRAINS)
def test_body_spawns_on_the_straight_run_up(spec):
    """The default body (tail at start_s_m, N struts of stance length) starts on the first,
    straight piece, with the head at least 2 mm before any bend."""
    config = cm.load_config()
    t = parse_terrain(spec)
    body = config.geometry.n_segments * config.geometry.strut_length_m
    first = t.pieces[0]
    assert first.curvature_1_m == 0.0
    assert t.start_s_m + body + 2e-3 <= first.length_m


# --- standing: every terrain, 1 s, all feet locked, no warnings ------------------------------------

@pytest.fixture(scope="module")
def config():
    return cm.load_config()


@pytest.mark.parametrize("spec", THESIS_TERRAINS)
def test_stands_one_second_on_every_terrain(spec, config):
    """Without a high level, the caterpillar stands 1 s: every foot stays locked, touching,
    with its centre one foot radius (+-20 um) off the surface, and MuJoCo warns of nothing."""
    with cm.Simulation(config, terrain=spec, high_level=None) as sim:
        traj = sim.run(1.0)
        warnings = {mujoco.mjtWarning(i).name: sim.data.warning[i].number
                    for i in range(len(sim.data.warning)) if sim.data.warning[i].number}
        terrain = sim.terrain
    assert not traj.failed, traj.error
    assert warnings == {}
    assert np.all(traj.grip_state == int(Grip.LOCKED))
    assert traj.foot_contact[-1].all()
    _, _, height = terrain.project(traj.foot_xz_m[-1])
    assert np.abs(height - config.geometry.foot_radius_m).max() < 20e-6
    _, _, com_height = terrain.project(traj.com_xz_m)
    assert np.all(com_height > 0), "the body is on the surface's side"


# --- run-up defaults from the body ----------------------------------------------------------

RUN_UP_SPECS = ("incline", "vertical", "curved", "ledge", "step", "gap", "rough")


@pytest.mark.parametrize("name", RUN_UP_SPECS)
@pytest.mark.parametrize("config_name, expected_m", [("caterpillar", 0.05), ("manduca", 0.075)])
def test_default_run_up_follows_the_body(name, config_name, expected_m):
    """A terrain string without ``run_up_m`` gets the body's run-up: the thesis body's 50 mm
    (its head 4.4 mm short of the transition) and Manduca's 75 mm (61 mm body: 4.1 mm short),
    the body spawns on it, and the label carries it; an explicit value is kept."""
    g = cm.load_config(config_name).geometry
    t = parse_terrain(name, body_length_m=g.body_length_m)
    assert t.params["run_up_m"] == expected_m
    assert t.start_s_m + g.body_length_m + 4e-3 <= t.pieces[0].length_m
    t.check_fits(g.body_length_m)
    assert parse_terrain(t.label) == t
    explicit = parse_terrain(f"{name}:run_up_m=0.3", body_length_m=g.body_length_m)
    assert explicit.params["run_up_m"] == 0.3
    assert parse_terrain(name).params["run_up_m"] == terrain_module.RUN_UP_M   # no body given


def test_default_run_up_rounds_up_to_5_mm():
    assert terrain_module.default_run_up_m(0.0) == 0.05
    assert terrain_module.default_run_up_m(0.0361) == 0.055   # 50.1 mm needed
    assert terrain_module.default_run_up_m(0.2) == 0.215      # 214 mm needed


def test_an_explicit_run_up_too_short_for_the_body_names_the_field():
    config = cm.load_config("manduca")
    with pytest.raises(TerrainError, match=r"^vertical\.run_up_m: 0\.05 is too short"):
        cm.Simulation(config, "vertical:run_up_m=0.05")
