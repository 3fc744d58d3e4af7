"""`caterpillar-mj segment`: the one-segment experiments' results, table and JSON.

The physics of each experiment is checked in tests/test_lowlevel.py; here every experiment
runs once through the public entry points and must agree with its prediction.
"""

import json

import numpy as np
import pytest

import caterpillar_mj as cm
from caterpillar_mj import cli, geometry
from caterpillar_mj import experiments as ex


@pytest.fixture(scope="module")
def results():
    config = cm.load_config()
    return {name: ex.run_experiment(name, config) for name in ex.EXPERIMENTS}


@pytest.mark.parametrize("name", ex.EXPERIMENTS)
def test_experiment_agrees_with_its_prediction(results, name):
    """Thesis eqs. 6.12-6.17 and Table 8.2: every quantity within its stated tolerance; the
    measured and predicted dicts have the same keys, SI units in the names."""
    r = results[name]
    assert r.experiment == name
    assert set(r.measured) == set(r.predicted) == set(r.tolerance)
    assert all(k.endswith(("_m", "_rad", "_n", "_n_m", "_s")) or "slack" in k for k in r.measured)
    assert r.passed, ex.format_table(r)


def test_softness_experiments_report_slack_past_the_limit(results):
    """Thesis 6.3.2: "beyond that maximum, at least one cable becomes loose" (1.25 x the limit)."""
    for name in ("axial", "bending-torque", "bending-force"):
        assert results[name].measured["overload_slack"] is True
        assert results[name].measured["slack"] is False


def test_tetanic_times_from_a_known_curve():
    """The crossing-time analysis recovers the analytic 50 % / 80 % times of the law
    (geometry.tetanic_fraction sampled every 2.5 ms) within 0.5 ms."""
    tau, kmin, kmax = 0.305, 35.0, 50.0
    t = np.arange(0.0, 2.0 + 1e-9, 2.5e-3)
    tension = 0.04 + 0.16 * geometry.tetanic_fraction(t, tau, kmin, kmax)
    t50, t80 = ex.tetanic_times_s(t + 1.0, tension)       # times are measured from the start
    peak = float(geometry.tetanic_fraction(2.0, tau, kmin, kmax))
    assert t50 == pytest.approx(geometry.tetanic_time_to_fraction_s(0.5 * peak, tau, kmin, kmax),
                                abs=5e-4)
    assert t80 == pytest.approx(geometry.tetanic_time_to_fraction_s(0.8 * peak, tau, kmin, kmax),
                                abs=5e-4)


def test_result_rejects_mismatched_keys():
    with pytest.raises(ValueError, match="keys differ"):
        ex.ExperimentResult("x", {"a_m": 1.0}, {"b_m": 1.0}, {"a_m": 0.1})


def test_within_tolerance_can_fail():
    r = ex.ExperimentResult("x", {"a_m": 1.0, "slack": True}, {"a_m": 1.2, "slack": False},
                            {"a_m": 0.1, "slack": 0.0})
    assert not r.within("a_m") and not r.within("slack") and not r.passed
    assert "FAIL" in ex.format_table(r)


def test_cli_segment_prints_table_and_writes_json(tmp_path, capsys):
    """`caterpillar-mj segment axial --json FILE`: exit 0, a PASS/FAIL table, and the JSON
    written atomically (no temporary file left) with identical measured/predicted keys."""
    out = tmp_path / "axial.json"
    assert cli.main(["segment", "axial", "--json", str(out)]) == 0
    text = capsys.readouterr().out
    assert "strut_shortening_m" in text and "PASS" in text and "overall: PASS" in text
    data = json.loads(out.read_text())
    assert data["experiment"] == "axial"
    assert set(data["measured"]) == set(data["predicted"]) == set(data["tolerance"])
    assert data["passed"] is True
    assert [p.name for p in tmp_path.iterdir()] == ["axial.json"]


def test_cli_segment_overrides_reach_the_experiment(tmp_path):
    """--set strut.force_n=0.16 doubles the axial load limit F_s0 (eq. 6.15)."""
    out = tmp_path / "a.json"
    assert cli.main(["segment", "axial", "--set", "strut.force_n=0.16", "--json", str(out)]) == 0
    assert json.loads(out.read_text())["load"]["limit_n"] == pytest.approx(0.16)


def test_cli_segment_bad_input_exits_2(tmp_path, capsys):
    """docs/interface.md: bad input exits 2 with a one-line message."""
    with pytest.raises(SystemExit) as exc:
        cli.main(["segment", "no-such-experiment"])
    assert exc.value.code == 2
    capsys.readouterr()
    assert cli.main(["segment", "axial", "--json", str(tmp_path / "missing" / "a.json")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "does not exist" in err[0]
