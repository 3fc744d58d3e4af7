"""The default crawl handles the thesis terrains with unchanged control (8.4, 9.2).

Thesis 8.4 / 9.2: the model crawls a sharp incline, curved terrain, upside down and up a
vertical wall "using the same crawling pattern without adjusting the control scheme".
Claim checked per terrain: a 40 s crawl with the default config does not detach (some foot
always locked, the body near the surface) and keeps at least ``MIN_SPEED_OF_FLAT`` of the
flat crawl's velocity along the surface (measured 90-97 %).

The six crawls (flat is the reference for the velocity ratio) run in parallel through the
sweep machinery, ~1-2 min on 2 cores. ``CATERPILLAR_TERRAIN_CRAWL_S`` shortens them.
"""

import os

import pytest

from caterpillar_mj.sweep import parse_spec, run_sweep

DURATION_S = float(os.environ.get("CATERPILLAR_TERRAIN_CRAWL_S", "40"))
TERRAINS = ["incline:angle_deg=30", "incline:angle_deg=60", "vertical", "curved", "upside_down"]
MIN_SPEED_OF_FLAT = 0.85

pytestmark = pytest.mark.slow


@pytest.fixture(scope="module")
def crawls(tmp_path_factory):
    """Result rows by terrain: one 40 s crawl per terrain, default config, seed 0."""
    out = tmp_path_factory.mktemp("terrain_crawl")
    spec = parse_spec({"duration_s": DURATION_S, "seeds": [0], "terrains": ["flat"] + TERRAINS})
    cwd = os.getcwd()
    os.chdir(out)   # MUJOCO_LOG.TXT, if any run diverges
    try:
        result = run_sweep(spec, out / "sweep", workers=min(2, os.cpu_count() or 1),
                           progress=False)
    finally:
        os.chdir(cwd)
    return {row["terrain"]: row for row in result.rows}


def _number(row, key):
    return float(row[key]) if row[key] else float("nan")


@pytest.mark.parametrize("terrain", TERRAINS)
def test_crawls_without_detaching(terrain, crawls):
    row, flat = crawls[terrain], crawls["flat"]
    velocity, flat_velocity = _number(row, "velocity_m_s"), _number(flat, "velocity_m_s")
    distance, stride = _number(row, "distance_m"), _number(row, "stride_length_m")
    summary = (f"{terrain}: velocity {velocity * 1e3:.3f} mm/s ({velocity / flat_velocity:.0%} of "
               f"flat {flat_velocity * 1e3:.3f} mm/s), distance {distance * 1e3:.1f} mm, "
               f"stride {stride * 1e3:.2f} mm, {row['strides']} strides, detached {row['detached']}")
    print(summary)
    assert row["status"] == "ok", f"{summary}; {row['error']}"
    assert row["detached"] == "false", summary
    assert stride == stride, f"{summary}: no two touchdowns of L0 after settling (the gait stalled)"
    assert velocity >= MIN_SPEED_OF_FLAT * flat_velocity, summary
