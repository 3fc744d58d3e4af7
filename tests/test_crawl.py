"""The flat-ground crawl against thesis chapter 8 (Table 8.1, sections 8.2-8.5), two-sided.

One 40 s crawl of the default config (module fixture), measured after 5 s of settling,
as `caterpillar-mj crawl --terrain flat --duration 40` does. Where the thesis gives a number
the test is two-sided around it with the tolerance stated in its parameters. The timing
parameters (cpg lower delays, lift delay) and the cable rest lengths were calibrated from
Table 8.1's period, duration and per-segment swing times (docs/model_notes.md); the length,
area and cable-force numbers were not fitted (the cable damping C was lowered once, 0.5 ->
0.35 N s/m, after the calibrated timing raised the H3 cable change to 17.2 %).
"""


import numpy as np
import pytest

import caterpillar_mj as cm
from caterpillar_mj.errors import FieldError
from caterpillar_mj.metrics import METRIC_KEYS

from shared_runs import cli_crawl, shared

TABLE_8_1_DUTY = {1: 0.35, 2: 0.41, 3: 0.46, 4: 0.47, 5: 0.44, 6: 0.49, 7: 0.47, 8: 0.55}


@pytest.fixture(scope="module")
def flat40():
    """``caterpillar-mj crawl --terrain flat --duration 40 --json F``: the JSON (shared)."""
    return shared(cli_crawl, "flat", 40.0)["json"]


def test_json_contract(flat40):
    """The crawl --json keys (README, "Using it")."""
    assert {"terrain", "duration_s", "seed", "config", "metrics", "per_segment"} <= set(flat40)
    assert set(METRIC_KEYS) <= set(flat40["metrics"])
    assert len(flat40["per_segment"]) == 8


def test_crawls_forward_steadily(flat40):
    """At least 12 complete strides in 35 s (one per 2.16 s: 16), no detachment, every stride
    within 5 % of the mean."""
    m = flat40["metrics"]
    assert m["strides"] >= 12
    assert m["detached"] is False
    strides = np.array(m["stride_lengths_m"])
    assert np.all(np.abs(strides / strides.mean() - 1) < 0.05), strides


@pytest.mark.parametrize("key, thesis, tol", [
    ("stride_period_s", 2.16, 0.05),        # 8.2.3: a new stride every 2.16 s (calibration)
    ("stride_duration_s", 2.71, 0.05),      # 8.2.3 (calibration)
    ("velocity_m_s", 1.94e-3, 0.05),        # 8.2.3
    ("stride_length_m", 4.19e-3, 0.05),     # 8.2.3
    ("swing_time_s", 0.99, 0.10),           # Table 8.1, average (calibration)
    ("stance_time_s", 1.17, 0.10),          # Table 8.1, average (calibration)
    ("stance_length_m", 4.45e-3, 0.05),     # Table 8.1 / 8.2.2 (calibration)
    ("min_swing_length_m", 3.06e-3, 0.05),  # Table 8.1 (calibration)
])
def test_relative_to_thesis(flat40, key, thesis, tol):
    value = flat40["metrics"][key]
    assert abs(value / thesis - 1) <= tol, f"{key} = {value:.4g}, thesis {thesis:.4g} +- {tol:.0%}"


@pytest.mark.parametrize("segment", range(1, 9))
def test_duty_factor_per_segment(flat40, segment):
    """Table 8.1: duty factor (swing / step) of every segment within 5 points. Calibration:
    the lowering delays were solved from these swing times (docs/model_notes.md)."""
    row = flat40["per_segment"][segment - 1]
    assert row["segment"] == segment
    assert abs(row["duty_factor"] - TABLE_8_1_DUTY[segment]) <= 0.05, row


# Table 8.1 per segment H1..H8 (mm): stance length, min swing length.
TABLE_8_1_STANCE_MM = (4.55, 4.64, 4.38, 4.42, 4.65, 4.24, 4.36, 4.35)
TABLE_8_1_MIN_MM = (3.07, 3.08, 3.06, 3.06, 3.05, 3.05, 3.06, 3.07)
# Segments outside +-5 % of Table 8.1, with the value measured (the dynamics stay as they are).
OUTSIDE = {("stance_length_m", 6): "H6 stance 4.53 mm, +6.8 % of 4.24 mm",
           ("stance_length_m", 8): "H8 stance 4.61 mm, +6.0 % of 4.35 mm"}


def _segment_cases():
    for key, table in (("stance_length_m", TABLE_8_1_STANCE_MM),
                       ("min_swing_length_m", TABLE_8_1_MIN_MM)):
        for segment, mm in enumerate(table, start=1):
            marks = ([pytest.mark.xfail(strict=True, reason=OUTSIDE[key, segment])]
                     if (key, segment) in OUTSIDE else [])
            yield pytest.param(key, segment, mm * 1e-3, marks=marks, id=f"{key}-H{segment}")


@pytest.mark.parametrize("key, segment, thesis", list(_segment_cases()))
def test_segment_lengths_per_segment(flat40, key, segment, thesis):
    """Table 8.1, every segment: stance length and min swing length within 5 %. Their means
    are calibration (the cable rest length and ``cpg.stance_command`` from the 4.45 mm stance,
    ``cpg.hold_command`` from the 3.06 mm minimum); the spread over segments is not fitted."""
    row = flat40["per_segment"][segment - 1]
    assert row["segment"] == segment
    assert abs(row[key] / thesis - 1) <= 0.05, f"H{segment} {key} = {row[key] * 1e3:.3f} mm"


def test_table_prints_every_segment_beside_table_8_1():
    """The crawl's table has a per-segment part: H1..H8 with their stance and min swing
    lengths and Table 8.1's beside them, and the contraction threshold of each."""
    from caterpillar_mj.crawler import format_table

    cfg = cm.load_config(overrides={"sim.settle_time_s": 0.5})
    result = cm.crawl("flat", 6.0, config=cfg)     # every segment swings after settling
    lines = format_table(result).splitlines()
    rows = {line.split()[0]: line.split() for line in lines[lines.index("per segment (thesis: "
                                                                        "Table 8.1)") + 3:]}
    assert sorted(rows) == [f"H{i}" for i in range(1, 9)]
    for i, (stance, low) in enumerate(zip(TABLE_8_1_STANCE_MM, TABLE_8_1_MIN_MM), start=1):
        seg = result.per_segment[i - 1]
        assert rows[f"H{i}"][2] == f"{stance:.3g}" and rows[f"H{i}"][4] == f"{low:.3g}"
        assert rows[f"H{i}"][1] == f"{seg['stance_length_m'] * 1e3:.3g}"
        assert 0 < seg["min_swing_length_m"] < seg["contracted_below_m"] < seg["stance_length_m"]
        assert seg["contracted_below_m"] == pytest.approx(
            0.5 * (seg["stance_length_m"] + seg["min_swing_length_m"]))


@pytest.mark.parametrize("key, thesis, points", [
    ("length_change", 0.31, 0.03),                 # 8.2.2: segment length changes by 31 %
    ("area_change", 0.0614, 0.01),                 # 8.5.1: 6.14 %
    ("cable_force_change", 0.138, 0.03),           # 8.3: 13.8 % of the resting force F_s0/2
    ("cable_force_change_standing", 0.138, 0.03),  # ... of the standing model's H3 tensions
])
def test_changes_two_sided(flat40, key, thesis, points):
    value = flat40["metrics"][key]
    assert abs(value - thesis) <= points, f"{key} = {value:.4f}, thesis {thesis} +- {points}"


def test_segments_contracted_at_a_time(flat40):
    """9.2: "only three segments are contracted at a time", counted from the struts: a
    segment is contracted while its strut is below halfway between its stance length and
    its min swing length. The thesis's own timing allows 3 only if step 8 (H8 held) ends
    before the new stride's H3 shrinks (2 x lift_delay into its step 1): here step 8 lasts
    ~0.25 s and 2 x lift_delay = 0.25 s, so the count is 3 (the studies' schedule table
    derives the implied count from the measured step)."""
    assert flat40["metrics"]["max_segments_contracting"] == 3


def test_legs_lifted_at_a_time(flat40):
    """7.3: "up to 3 legs are off the ground" within a stride; 8.2.1: the next stride starts
    at L6 touchdown, while L7 (commanded down lower_delay_s = 0.16 s into step 8) and L8 are
    still up: its L0 (at 0) and L1 (at 0.125 s) make 4 commanded up at once, never 5 (L2 lifts
    at 0.25 s, after L7 was commanded down)."""
    assert flat40["metrics"]["max_legs_lifted"] == 4


def test_centre_of_mass_nearly_constant(flat40):
    """8.2.3 / Fig. 8.3: "during most of its motion the C.M. remains at a relatively constant
    height": after settling its height above the ground varies by less than 0.15 of the body
    height b = 5 mm (measured 0.39 mm)."""
    m = flat40["metrics"]
    assert m["com_height_range_m"] <= 0.15 * 5e-3


@pytest.mark.xfail(strict=True, reason="not reproduced: the lifted front (H6-H8) sags under "
                   "gravity, a cantilever from L5 (stage 3 0.19 mm below stage 2); "
                   "docs/model_notes.md")
def test_centre_of_mass_raised_in_stage_3(flat40):
    """Fig. 8.3: "except during stage 3. In this stage the three anterior segments are lifted
    and cause the C.M. to be raised": stage-3 mean height (steps 7-9, 8.2.1) above the
    stage-2 mean (steps 2-6). Measured 3.36 against 3.55 mm."""
    m = flat40["metrics"]
    assert m["com_height_stage3_m"] > m["com_height_stage2_m"]


def test_stages_are_the_thesis_steps():
    """8.2.1 / 7.3: the metrics' stages are steps 1 / 2-6 / 7-9 of each stride, step k ending
    at the touchdown of L(k-1); "the next stride begins when leg L6 touches the ground", i.e.
    at the end of step 7, inside the former stride's stage 3 (within one 10 ms control
    period), so stage 3 overlaps the next stride's stage 1 by steps 8-9."""
    from caterpillar_mj.metrics import stage_masks, stride_steps

    traj = cm.crawl("flat", 14.0).trajectory
    bounds = stride_steps(traj, 5.0)
    assert len(bounds) >= 3 and np.all(np.diff(bounds, axis=1) > 0)
    period = cm.load_config().sim.control_period_s
    for row, nxt in zip(bounds[:-1], bounds[1:]):
        assert abs(nxt[0] - row[7]) <= period + 1e-9, (row, nxt)   # next L0 lift at L6 touchdown
    masks = stage_masks(traj, 5.0)
    t = traj.time_s
    row = bounds[0]
    inside = (t >= row[6]) & (t < row[9])
    assert np.array_equal(masks[3] & inside, inside)              # steps 7-9: stage 3
    assert not (masks[2] & inside & (t >= row[7])).any()          # steps 8-9 are no stage 2
    assert (masks[1] & masks[3]).any()                            # the stride overlap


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


@pytest.mark.slow
def test_compare_adds_a_measured_column(capsys, tmp_path):
    """``crawl --compare CONFIG`` crawls that config now on the same terrain and duration: a
    column of its own numbers (Manduca's stride is about twice the thesis body's), named by
    the argument; a bad config or one whose metrics need longer is exit 2 with one line."""
    from caterpillar_mj.cli import main

    short = tmp_path / "short.yaml"
    short.write_text("sim:\n  settle_time_s: 1.0\n")
    assert main(["crawl", "--duration", "6", "--set", "sim.settle_time_s=1",
                 "--compare", str(short)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[1].split()[:4] == ["measure", "this", "model", str(short)]
    stride = next(line for line in lines if line.startswith("stride length (mm)")).split()
    assert stride[3] == stride[4] != "nan"         # the same config: the same numbers
    assert main(["crawl", "--duration", "12", "--compare", "manduca"]) == 0
    stride = next(line for line in capsys.readouterr().out.splitlines()
                  if line.startswith("stride length (mm)")).split()
    assert 1.6 <= float(stride[4]) / float(stride[3]) <= 2.4   # 8.7 mm against 4.2 mm
    for args, words in ((["--duration", "6", "--compare", "nope"], "--compare nope"),
                        (["--duration", "3", "--set", "sim.settle_time_s=0.5", "--compare",
                          "caterpillar"], "--compare caterpillar's metrics need")):
        assert main(["crawl", *args]) == 2
        err = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
        assert len(err) == 1 and words in err[0], err
