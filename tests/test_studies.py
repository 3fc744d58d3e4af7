"""Thesis claims that need several simulations (caterpillar_mj.studies): chapter 6
(constant-force cables, critical K, grounded chain), Table 8.2, 8.5.2 (strut-force
threshold), 9.2 (contact-feedback ablation, size scaling), the 7.3 / 9.2 schedule.

Each study is run once (a shared run); every check it reports is a test of its own.
"""

import json

import pytest

import caterpillar_mj as cm
from caterpillar_mj.cli import main
from caterpillar_mj.studies import run_study

from shared_runs import shared

CFG = cm.load_config()


def _run_study(name: str):
    return run_study(name, cm.load_config())


def study(name):
    """The study ``name`` of the defaults, run once for every test (tests/shared_runs.py)."""
    return shared(_run_study, name)


def _checks(name, count):
    return [pytest.param(name, i, id=f"{name}-{i}") for i in range(count)]


@pytest.mark.slow
@pytest.mark.parametrize("name, index", _checks("constant-force", 4) + _checks("tetanic-table", 4)
                         + _checks("grounded-chain", 5) + _checks("strut-threshold", 3)
                         + _checks("ablation", 3) + _checks("scaling", 5)
                         + _checks("schedule", 2))
def test_study_check(name, index):
    s = study(name)
    assert len(s.checks) > index, f"{name} reports {len(s.checks)} checks"
    c = s.checks[index]
    assert c.passed, f"{c.claim}: expected {c.expected}, measured {c.measured}"


@pytest.mark.slow
def test_constant_force_critical_k_is_eq_6_16():
    """6.1.4: folds below K_crit = 2M/b^2, settles at asin(2M/(K b^2)) above it."""
    s = study("constant-force")
    assert s.notes["largest_folding_k_n_m"] < s.notes["k_crit_predicted_n_m"] < \
        s.notes["smallest_settling_k_n_m"]
    rows = {r["k_over_k_crit"]: r for r in s.rows}
    assert rows[0.9]["folded"] and not rows[1.1]["folded"]
    assert rows[2.0]["theta_deg"] == pytest.approx(30.0, abs=1.0)   # asin(1/2)


@pytest.mark.slow
def test_strut_threshold_independence_above():
    """8.5.2: x0.2 .. x3 give the x1 stride within 1 % (the prestress cancels in the law)."""
    s = study("strut-threshold")
    for r in s.rows:
        if r["factor"] >= 0.2:
            assert r["stride_vs_x1"] == pytest.approx(1.0, abs=0.01), r
    assert 0.1 <= s.notes["threshold_factor"] <= 0.2


@pytest.mark.slow
def test_scaling_same_strut_force_fails_only_past_threshold():
    """9.2: with 80 mN at k = 2 (threshold ~96 mN) a cable goes slack and the stride drops."""
    s = study("scaling")
    same = {r["scale"]: r for r in s.rows if r["mode"] == "same F_s0"}
    assert same[2.0]["cable_force_change"] >= 1.0          # slack
    assert same[1.5]["cable_force_change"] < 1.0


def test_cli_study_writes_json(tmp_path, capsys):
    out = tmp_path / "s.json"
    assert main(["study", "tetanic-table", "--json", str(out)]) == 0
    assert "Table 8.2" in capsys.readouterr().out
    data = json.loads(out.read_text())
    assert data["study"] == "tetanic-table" and len(data["checks"]) == 4


def test_cli_study_bad_input_exits_2(tmp_path, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["study", "nonsense"])
    assert exc.value.code == 2
    assert main(["study", "tetanic-table", "--json", str(tmp_path / "no" / "s.json")]) == 2


@pytest.mark.slow
def test_grounded_chain_figure(tmp_path):
    """The Fig. 6.17 figure of the grounded-chain study is a PNG (the cached study)."""
    from caterpillar_mj.studies.plots import plot_study

    out = plot_study(study("grounded-chain"), tmp_path / "chain.png")
    assert out is not None and out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_linear_chain_one_dof_limit():
    """6.3.3: with K_M -> infinity the linear chain is the one-DOF mechanism of Fig. 6.17b:
    every grounded segment bends by the same angle, alternating in sign; with K_M = 0 the
    bend stays in the bent segment (a grounded chain of independent pinned segments)."""
    import numpy as np

    from caterpillar_mj.studies.chain import linear_chain_rad

    n = CFG.geometry.n_segments
    before = np.full(2 * n, CFG.cpg.stance_command)
    after = before.copy()
    after[2 * n - 4], after[2 * n - 3] = before[0] + 0.25, before[0] - 0.25   # H(N-1)
    stiff = linear_chain_rad(CFG, 1e3, before, after)
    assert np.allclose(np.abs(stiff), abs(stiff[-1]), rtol=0.01)
    assert np.all(np.sign(stiff[1:]) == -np.sign(stiff[:-1]))
    free = linear_chain_rad(CFG, 0.0, before, after)
    assert np.allclose(free[:-1], 0.0, atol=1e-12) and free[-1] < 0


def test_a_study_simulates_a_repeated_crawl_once(monkeypatch):
    """The same (config, terrain, duration, seed) within a study's last few runs is one
    simulation: the ablation's calibration run is its closed-loop flat crawl."""
    from caterpillar_mj.studies import runs

    monkeypatch.setattr(runs, "_RECENT", type(runs._RECENT)())
    calls = []
    simulate = runs._simulate
    monkeypatch.setattr(runs, "_simulate", lambda *a: calls.append(a) or simulate(*a))
    cfg = cm.load_config(overrides={"sim.settle_time_s": 0.3})
    first = runs.crawl(cfg, "flat", 0.4)
    assert runs.crawl(cm.load_config(overrides={"sim.settle_time_s": 0.3}), "flat", 0.4) is first
    other = runs.crawl(cfg, "flat", 0.4, seed=1)
    assert other is not first and len(calls) == 2
    for k in range(runs._RECENT_SIZE):        # older runs leave the memory
        runs.crawl(cfg.replace(**{"strut.force_n": 0.08 + 0.001 * (k + 1)}), "flat", 0.4)
    assert runs.crawl(cfg, "flat", 0.4) is not first and len(calls) == 3 + runs._RECENT_SIZE
