"""The default crawl handles the thesis terrains with unchanged control (8.4, 9.2).

Thesis 8.4 / 9.2: the model crawls a sharp incline, curved terrain, upside down and up a
vertical wall "using the same crawling pattern without adjusting the control scheme".
Claim checked per terrain: a 40 s crawl with the default config does not detach (some foot
always locked, the body near the surface) and keeps at least ``MIN_SPEED_OF_FLAT`` of the
flat crawl's velocity along the surface (measured 90-97 %).

The crawls are the shared reference runs (tests/shared_runs.py), which other modules read
too; ``CATERPILLAR_TERRAIN_CRAWL_S`` shortens them.
"""

import os

import pytest

from shared_runs import thesis_crawl

DURATION_S = float(os.environ.get("CATERPILLAR_TERRAIN_CRAWL_S", "40"))
TERRAINS = ["incline:angle_deg=30", "incline:angle_deg=60", "vertical", "curved", "upside_down"]
MIN_SPEED_OF_FLAT = 0.85

pytestmark = pytest.mark.slow


@pytest.mark.parametrize("terrain", TERRAINS)
def test_crawls_without_detaching(terrain):
    result, flat = thesis_crawl(terrain, DURATION_S), thesis_crawl("flat", DURATION_S)
    m = result.metrics
    velocity, flat_velocity = m["velocity_m_s"], flat.metrics["velocity_m_s"]
    summary = (f"{terrain}: velocity {velocity * 1e3:.3f} mm/s ({velocity / flat_velocity:.0%} of "
               f"flat {flat_velocity * 1e3:.3f} mm/s), distance {m['distance_m'] * 1e3:.1f} mm, "
               f"stride {m['stride_length_m'] * 1e3:.2f} mm, {m['strides']} strides, "
               f"detached {m['detached']}")
    print(summary)
    assert not result.trajectory.failed, f"{summary}; {result.trajectory.error}"
    assert m["detached"] is False, summary
    stride = m["stride_length_m"]
    assert stride == stride, f"{summary}: no two touchdowns of L0 after settling (the gait stalled)"
    assert velocity >= MIN_SPEED_OF_FLAT * flat_velocity, summary
