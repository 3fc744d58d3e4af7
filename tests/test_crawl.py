"""The flat-ground crawl against thesis chapter 8 (Table 8.1, sections 8.2-8.5).

One 40 s crawl of the default config (module fixture), measured after 5 s of settling,
as `caterpillar-mj crawl --terrain flat --duration 40` does.
"""

import json

import numpy as np
import pytest

import caterpillar_mj as cm
from caterpillar_mj.cli import main
from caterpillar_mj.errors import FieldError
from caterpillar_mj.metrics import METRIC_KEYS


@pytest.fixture(scope="module")
def flat40(tmp_path_factory):
    out = tmp_path_factory.mktemp("crawl") / "out.json"
    assert main(["crawl", "--terrain", "flat", "--duration", "40", "--json", str(out)]) == 0
    return json.loads(out.read_text())


def test_json_contract(flat40):
    """The crawl --json keys (README, "Using it")."""
    assert {"terrain", "duration_s", "seed", "config", "metrics", "per_segment"} <= set(flat40)
    assert set(METRIC_KEYS) <= set(flat40["metrics"])
    assert len(flat40["per_segment"]) == 8


def test_crawls_forward_steadily(flat40):
    """At least 10 complete strides, no detachment, every stride within 15 % of the mean."""
    m = flat40["metrics"]
    assert m["strides"] >= 10
    assert m["detached"] is False
    strides = np.array(m["stride_lengths_m"])
    assert np.all(np.abs(strides / strides.mean() - 1) < 0.15), strides
    assert m["distance_m"] > 10 * 3e-3


@pytest.mark.parametrize("key, thesis, tol", [
    ("stride_length_m", 4.19e-3, 0.20),     # Table 8.1 / 8.2.3
    ("stride_period_s", 2.16, 0.20),
    ("stride_duration_s", 2.71, 0.20),
    ("velocity_m_s", 1.94e-3, 0.25),
    ("stance_length_m", 4.45e-3, 0.10),
    ("min_swing_length_m", 3.06e-3, 0.10),
])
def test_relative_to_thesis(flat40, key, thesis, tol):
    value = flat40["metrics"][key]
    assert abs(value / thesis - 1) <= tol, f"{key} = {value:.4g}, thesis {thesis:.4g} +- {tol:.0%}"


def test_length_change_and_duty(flat40):
    """Table 8.1: length change 31 % +- 6 points; duty factor (swing/step) 46 % +- 10 points."""
    m = flat40["metrics"]
    assert abs(m["length_change"] - 0.31) <= 0.06
    assert abs(m["duty_factor"] - 0.46) <= 0.10


def test_area_and_cable_force(flat40):
    """8.5.1: body area change <= 8 % (thesis 6.14 %); 8.3: H3 cable force change <= 18 %
    of the resting force (thesis 13.8 %)."""
    m = flat40["metrics"]
    assert m["area_change"] <= 0.08
    assert m["cable_force_change"] <= 0.18


def test_pattern_limits(flat40):
    """7.3: within a stride <= 3 legs lifted; with the overlap of strides (steps 8-9 with the
    next stride's step 1) at most 5 legs are up and 4 segments contracted at once."""
    m = flat40["metrics"]
    assert 3 <= m["max_legs_lifted"] <= 5
    assert 3 <= m["max_segments_contracting"] <= 4


def test_independent_of_strut_force(flat40):
    """8.5.2: above a threshold, crawling does not depend on F_s0 (x1, x1.5, x2)."""
    base = flat40["metrics"]["stride_length_m"]
    fs0 = cm.load_config().strut.force_n
    for factor in (1.5, 2.0):
        cfg = cm.load_config(overrides={"strut.force_n": fs0 * factor})
        r = cm.crawl("flat", 15.0, config=cfg)
        assert not r.metrics["detached"]
        assert r.metrics["stride_length_m"] == pytest.approx(base, rel=0.10), factor


def test_shortest_crawl_measures_and_a_shorter_one_is_refused():
    """crawl() needs sim.settle_time_s + 2 recording periods: at that length the velocity is
    measured (finite); a hundredth of a second less raises, naming duration_s and the minimum."""
    from caterpillar_mj.metrics import min_duration_s

    cfg = cm.load_config(overrides={"sim.settle_time_s": 1.0})
    shortest = min_duration_s(cfg)
    assert shortest == pytest.approx(1.0 + 2 * cfg.sim.record_period_s)
    assert min_duration_s(cm.load_config()) == pytest.approx(5.02)
    result = cm.crawl("flat", shortest, config=cfg)
    assert np.isfinite(result.metrics["velocity_m_s"])
    with pytest.raises(FieldError) as err:
        cm.crawl("flat", shortest - 0.01, config=cfg)
    assert err.value.field == "duration_s" and f"{shortest:g} s" in str(err.value)
    with pytest.raises(ValueError, match="^duration_s: 3.0 s is shorter .* at least 5.02 s"):
        cm.crawl("flat", 3.0)


def test_table_marks_the_reconstructed_thesis_values(capsys):
    """Velocity 1.94 mm/s and new-stride period 2.16 s are reconstructions: marked with * and
    explained under the table; every printed thesis value (stride length 4.19 mm) is not."""
    from caterpillar_mj.crawler import RECONSTRUCTED_MARK, format_table

    cfg = cm.load_config(overrides={"sim.settle_time_s": 0.5})
    table = format_table(cm.crawl("flat", 0.6, config=cfg)).splitlines()
    rows = {line.split("  ")[0]: line for line in table}
    assert "1.94" + RECONSTRUCTED_MARK in rows["velocity (mm/s)"]
    assert "2.16" + RECONSTRUCTED_MARK in rows["new-stride period (s)"]
    assert "4.19" in rows["stride length (mm)"] and RECONSTRUCTED_MARK not in rows["stride length (mm)"]
    assert sum(RECONSTRUCTED_MARK in line for line in table[3:21]) == 2
    footnote = [line for line in table if line.startswith(RECONSTRUCTED_MARK)]
    assert len(footnote) == 1 and "reconstructed" in footnote[0]
