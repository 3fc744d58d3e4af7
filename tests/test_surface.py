"""The observations' plain-Python surface projection against Terrain.project (numpy)."""

import numpy as np
import pytest

from caterpillar_mj.surface import SurfaceProjector
from caterpillar_mj.terrain import parse_terrain

TERRAINS = ["flat", "incline:angle_deg=30", "incline:angle_deg=60,radius_m=0.005", "vertical",
            "curved", "curved:radius_m=0.01,angle_deg=60", "upside_down", "ledge:height_m=0.03",
            "step:height_m=-0.002", "gap:width_m=0.013", "rough:rms_m=0.0003",
            "rough:rms_m=0.0003,wavelength_m=0.003"]


@pytest.mark.parametrize("terrain", TERRAINS)
def test_projector_matches_terrain_project(terrain):
    t = parse_terrain(terrain)
    rng = np.random.default_rng(1)
    points = rng.normal(scale=0.04, size=(3000, 2)) + [0.06, 0.01]
    s, height, angle, curvature = SurfaceProjector(t).project(points)
    s_ref, surface, height_ref = t.project(points)
    np.testing.assert_allclose(s, s_ref, rtol=0, atol=1e-15)
    np.testing.assert_allclose(height, height_ref, rtol=0, atol=1e-15)
    # the tangent angle at s: the frame of the surface at that arc length
    for k in rng.choice(len(points), 50, replace=False):
        _, tangent, _ = t.frame_at(float(s_ref[k]))
        assert angle[k] == pytest.approx(np.arctan2(tangent[1], tangent[0]), abs=1e-12)
    curved = np.array([p.curvature_1_m != 0 for p in t.pieces]).any()
    assert bool(np.any(curvature != 0)) == bool(curved)


@pytest.mark.slow
@pytest.mark.parametrize("terrain", ["rough:rms_m=0.0003", "rough:rms_m=0.0003,wavelength_m=0.003",
                                     "gap:width_m=0.013"])
def test_pruned_projection_is_the_full_projection(terrain, monkeypatch):
    """Bounding-circle pruning of long terrains changes nothing: bit for bit the projection
    over every piece; it fails where the pruning drops a piece that holds a nearest point."""
    import caterpillar_mj.terrain as T

    t = parse_terrain(terrain)
    points = np.random.default_rng(2).normal(scale=0.03, size=(4000, 2)) + [0.06, 0.005]
    pruned = t.project(points) + t.project(points, solid_only=True)
    monkeypatch.setattr(T, "_PRUNE_ABOVE_PIECES", 10 ** 9)
    full = t.project(points) + t.project(points, solid_only=True)
    for a, b in zip(pruned, full):
        np.testing.assert_array_equal(a, b)
