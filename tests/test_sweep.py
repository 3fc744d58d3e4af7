"""Sweeps: spec parsing and errors, resumability, failures recorded, both backends."""

import json
import os
import pathlib

import pytest

import caterpillar_mj as cm
from caterpillar_mj import cli, sweep
from caterpillar_mj.metrics import METRIC_KEYS
from caterpillar_mj.sweep import SweepSpecError, load_spec, parse_spec, run_hash, run_sweep

REPO = pathlib.Path(__file__).resolve().parent.parent
# A strut force 60 x the default-scale cable clamp makes the struts fly apart: MuJoCo reports
# bad accelerations within ~10 ms of simulated time, so a failing run costs nothing.
DIVERGING_FORCE_N = 5.0


# --- spec ----------------------------------------------------------------------------------

@pytest.mark.parametrize("name, n_runs", [("quick.yaml", 4), ("terrains.yaml", 6)])
def test_example_specs_parse(name, n_runs):
    spec = load_spec(REPO / "sweeps" / name)
    assert len(spec.runs) == n_runs
    assert len({r.hash for r in spec.runs}) == n_runs


def test_thesis_terrains_spec():
    spec = load_spec(REPO / "sweeps" / "terrains.yaml")
    assert [r.terrain for r in spec.runs] == ["flat", "incline:angle_deg=30", "incline:angle_deg=60",
                                              "vertical", "curved", "upside_down"]
    assert {r.duration_s for r in spec.runs} == {40.0}
    assert {r.seed for r in spec.runs} == {0}
    assert all(r.config == cm.load_config().to_dict() for r in spec.runs)


def test_grid_is_terrains_x_overrides_x_seeds_in_order():
    spec = parse_spec({
        "duration_s": 2,
        "terrains": ["flat", {"name": "incline", "params": {"angle_deg": [10, 20], "radius_m": 0.02}}],
        "overrides": {"strut.force_n": [0.07, 0.09], "cpg.shrink_time_s": 0.25},
        "seeds": [0, 3],
    })
    assert len(spec.runs) == 3 * 2 * 2
    first = spec.runs[0]
    assert (first.terrain, first.overrides, first.seed) == (
        "flat", {"strut.force_n": 0.07, "cpg.shrink_time_s": 0.25}, 0)
    assert spec.runs[1].seed == 3 and spec.runs[2].overrides["strut.force_n"] == 0.09
    assert [r.terrain for r in spec.runs[4::4]] == ["incline:angle_deg=10,radius_m=0.02",
                                                  "incline:angle_deg=20,radius_m=0.02"]
    assert spec.runs[4].terrain_params["angle_deg"] == 10.0
    assert spec.runs[0].config["strut"]["force_n"] == 0.07
    assert spec.runs[0].config["cpg"]["shrink_time_s"] == 0.25


def test_identical_runs_appear_once():
    spec = parse_spec({"duration_s": 1, "terrains": ["incline", "incline:angle_deg=30"],
                       "seeds": [0, 0]})
    assert len(spec.runs) == 1


def test_hash_identifies_config_terrain_seed_duration():
    config = cm.load_config()
    base = run_hash(config, "flat", 0, 40.0)
    assert base == run_hash(config.to_dict(), "flat", 0, 40)
    assert len(base) == 64 and int(base, 16) >= 0
    others = {run_hash(config, "upside_down", 0, 40.0), run_hash(config, "flat", 1, 40.0),
              run_hash(config, "flat", 0, 30.0),
              run_hash(config.replace(**{"strut.force_n": 0.07}), "flat", 0, 40.0)}
    assert base not in others and len(others) == 4


def test_config_file_is_relative_to_the_spec(tmp_path):
    (tmp_path / "cfg.yaml").write_text("strut:\n  force_n: 0.07\n")
    (tmp_path / "spec.yaml").write_text("duration_s: 1\nconfig: cfg.yaml\n")
    spec = load_spec(tmp_path / "spec.yaml")
    assert spec.runs[0].config["strut"]["force_n"] == 0.07
    assert spec.runs[0].terrain == "flat"


@pytest.mark.parametrize("data, field", [
    ({}, "duration_s"),
    ({"duration_s": 0}, "duration_s"),
    ({"duration_s": "long"}, "duration_s"),
    ({"duration_s": 1, "seed": 0}, "seed"),
    ({"duration_s": 1, "seeds": [0, -1]}, "seeds"),
    ({"duration_s": 1, "seeds": [0.5]}, "seeds"),
    ({"duration_s": 1, "seeds": []}, "seeds"),
    ({"duration_s": 1, "terrains": []}, "terrains"),
    ({"duration_s": 1, "terrains": "flat"}, "terrains"),
    ({"duration_s": 1, "terrains": ["flat", "moon"]}, "terrains[1]"),
    ({"duration_s": 1, "terrains": ["incline:angle_deg=120"]}, "terrains[0]"),
    ({"duration_s": 1, "terrains": [{"name": "incline", "params": {"angle_deg": []}}]},
     "terrains[0].params.angle_deg"),
    ({"duration_s": 1, "terrains": [{"name": "incline", "kind": 1}]}, "terrains[0].kind"),
    ({"duration_s": 1, "terrains": [{"params": {}}]}, "terrains[0].name"),
    ({"duration_s": 1, "overrides": {"strut.bogus": 1}}, "overrides.strut.bogus"),
    ({"duration_s": 1, "overrides": {"strut.force_n": [0.08, -1]}}, "overrides.strut.force_n"),
    ({"duration_s": 1, "overrides": {"strut.force_n": []}}, "overrides.strut.force_n"),
    ({"duration_s": 1, "overrides": {"force_n": 1}}, "overrides.force_n"),
    ({"duration_s": 1, "overrides": ["strut.force_n=1"]}, "overrides"),
    ({"duration_s": 1, "config": "no_such_file.yaml"}, "config"),
])
def test_bad_specs_name_the_key(data, field):
    with pytest.raises(SweepSpecError) as err:
        parse_spec(data)
    assert isinstance(err.value, ValueError)
    assert err.value.field == field
    assert str(err.value).startswith(field + ":")


def test_bad_spec_files(tmp_path):
    with pytest.raises(SweepSpecError, match="not found"):
        load_spec(tmp_path / "missing.yaml")
    path = tmp_path / "bad.yaml"
    path.write_text("duration_s: [1\n")
    with pytest.raises(SweepSpecError, match="invalid YAML"):
        load_spec(path)
    path.write_text("- 1\n- 2\n")
    with pytest.raises(SweepSpecError, match="mapping"):
        load_spec(path)


def test_cli_maps_bad_input_to_exit_2(tmp_path, capsys):
    spec = tmp_path / "spec.yaml"
    spec.write_text("duration_s: 1\nterrains: [moon]\n")
    assert cli.main(["sweep", str(spec), "--out", str(tmp_path / "out")]) == 2
    assert "terrains[0]" in capsys.readouterr().err
    spec.write_text("duration_s: 1\n")
    assert cli.main(["sweep", str(spec), "--out", str(tmp_path / "out"),
                     "--scheduler", "tcp://127.0.0.1:1"]) == 2
    assert "scheduler" in capsys.readouterr().err
    assert not (tmp_path / "out" / "runs").exists() or not any((tmp_path / "out" / "runs").iterdir())


# --- running: one small sweep, both backends ----------------------------------------------------

@pytest.fixture(scope="module")
def small_spec(tmp_path_factory):
    """2 terrains x (default strut force, a diverging one): 2 runs of 2 s and 2 that fail at
    once. Settling is shortened so that 2 s give a velocity."""
    default_force = cm.load_config().strut.force_n
    path = tmp_path_factory.mktemp("spec") / "small.yaml"
    path.write_text(json.dumps({   # JSON is YAML
        "duration_s": 2.0,
        "terrains": ["flat", "incline:angle_deg=30"],
        "overrides": {"sim.settle_time_s": 0.5, "strut.force_n": [default_force, DIVERGING_FORCE_N]},
    }))
    return path


@pytest.fixture(scope="module")
def local_sweep(small_spec, tmp_path_factory):
    out = tmp_path_factory.mktemp("local")
    cwd = os.getcwd()
    os.chdir(out)   # MuJoCo writes MUJOCO_LOG.TXT into the working folder on a divergence
    try:
        result = run_sweep(small_spec, out / "sweep", workers=2, backend="local", progress=False)
    finally:
        os.chdir(cwd)
    return out / "sweep", result


@pytest.mark.slow
def test_local_sweep_writes_runs_table_and_plot(local_sweep):
    out, result = local_sweep
    assert (result.executed, result.skipped, result.failed) == (4, 0, 2)
    spec_rows = result.rows
    assert len(spec_rows) == 4
    assert sorted(p.name for p in (out / "runs").iterdir()) == sorted(
        f"{r['hash']}.json" for r in spec_rows), "one file per run, no temporary files left"
    table = sweep.read_table(result.table_path)
    assert table == [dict(r) for r in spec_rows]
    assert set(METRIC_KEYS) <= set(table[0])
    assert {"hash", "terrain", "seed", "status", "error", "strut.force_n",
            "sim.settle_time_s", "terrain.angle_deg"} <= set(table[0])
    assert result.plot_path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_a_diverging_run_is_recorded_and_does_not_stop_the_sweep(local_sweep):
    out, result = local_sweep
    by_force = {}
    for row in result.rows:
        by_force.setdefault(float(row["strut.force_n"]), []).append(row)
    bad = by_force.pop(DIVERGING_FORCE_N)
    (good,) = by_force.values()
    assert [r["status"] for r in bad] == ["failed", "failed"]
    assert all(r["error"] for r in bad)
    assert [r["status"] for r in good] == ["ok", "ok"]
    assert all(float(r["velocity_m_s"]) > 0 and r["detached"] == "false" for r in good)
    doc = json.loads((out / "runs" / f"{bad[0]['hash']}.json").read_text())
    assert doc["status"] == "failed" and doc["error"] and doc["config"]["strut"]["force_n"] == 5.0


def test_second_run_does_no_work(local_sweep, small_spec, capsys):
    out, first = local_sweep
    files = sorted((out / "runs").iterdir())
    mtimes = [p.stat().st_mtime_ns for p in files]
    again = run_sweep(small_spec, out, workers=2, progress=False)
    assert (again.executed, again.skipped) == (0, 4)
    assert [p.stat().st_mtime_ns for p in sorted((out / "runs").iterdir())] == mtimes
    assert again.rows == first.rows
    # ... and through the CLI
    assert cli.main(["sweep", str(small_spec), "--out", str(out), "--workers", "2"]) == 0
    assert "0 executed, 4 already done" in capsys.readouterr().out


@pytest.mark.slow
def test_resumes_after_losing_a_run(local_sweep, small_spec, tmp_path):
    """A sweep killed mid-way has the finished runs' files only: the rerun does the rest."""
    out, first = local_sweep
    partial = tmp_path / "partial"
    (partial / "runs").mkdir(parents=True)
    keep = [r["hash"] for r in first.rows][:3]
    for digest in keep:
        (partial / "runs" / f"{digest}.json").write_bytes((out / "runs" / f"{digest}.json").read_bytes())
    (partial / "runs" / ".stale.json.tmp").write_text("{")   # a write cut short: ignored
    resumed = run_sweep(small_spec, partial, workers=1, progress=False)
    assert (resumed.executed, resumed.skipped) == (1, 3)
    assert resumed.table_path.read_bytes() == first.table_path.read_bytes()


@pytest.mark.slow
def test_dask_backend_gives_the_same_table(local_sweep, small_spec, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)   # MUJOCO_LOG.TXT of the diverging runs goes here
    out, first = local_sweep
    result = run_sweep(small_spec, tmp_path / "dask", workers=2, backend="dask", progress=False)
    assert result.executed == 4
    assert result.table_path.read_bytes() == first.table_path.read_bytes()


@pytest.mark.slow
def test_threads_backend_gives_the_same_table(local_sweep, small_spec, tmp_path, monkeypatch):
    """In-process threads: callback-backend runs take turns on MuJoCo's one control-callback
    slot, diverging runs included, and give the process backend's table byte for byte."""
    monkeypatch.chdir(tmp_path)
    out, first = local_sweep
    result = run_sweep(small_spec, tmp_path / "threads", workers=2, backend="threads",
                       progress=False)
    assert result.executed == 4
    assert result.table_path.read_bytes() == first.table_path.read_bytes()


@pytest.mark.slow
def test_threads_backend_runs_native_crawls_like_processes(tmp_path):
    """Native-backend runs (the case threads are for) give the process backend's table."""
    spec = sweep.parse_spec({"duration_s": 2.0, "seeds": [0, 1], "terrains": ["flat"],
                             "overrides": {"sim.settle_time_s": 0.5,
                                           "controller.backend": "native"}})
    tables = [run_sweep(spec, tmp_path / backend, workers=2, backend=backend,
                        progress=False).table_path.read_bytes()
              for backend in ("local", "threads")]
    assert tables[0] == tables[1]
    assert b",ok," in tables[0]


@pytest.mark.slow
def test_batch_backend_runs_native_crawls_like_processes(tmp_path):
    """Runs of one model as the worlds of one BatchSimulation (randomized: every seed its
    own parameters) give the process backend's table; callback runs are refused."""
    spec = sweep.parse_spec({"duration_s": 2.0, "seeds": [0, 1, 2], "terrains": ["flat", "vertical"],
                             "overrides": {"sim.settle_time_s": 0.5, "sim.randomize.enabled": True,
                                           "controller.backend": "native"}})
    tables = [run_sweep(spec, tmp_path / backend, workers=2, backend=backend,
                        progress=False).table_path.read_bytes()
              for backend in ("local", "batch")]
    assert tables[0] == tables[1]
    assert tables[0].count(b",ok,") == 6
    callback = sweep.parse_spec({"duration_s": 2.0, "seeds": [0], "terrains": ["flat"]})
    with pytest.raises(sweep.SweepSpecError, match="^backend"):
        run_sweep(callback, tmp_path / "cb", backend="batch", progress=False)


def test_worker_exception_is_recorded():
    """An exception inside a run (not a divergence) becomes an ``error`` record."""
    record = sweep.run_task({"hash": "x", "terrain": "moon", "seed": 0, "duration_s": 1.0,
                             "config": cm.load_config().to_dict()})
    assert record["status"] == "error" and "TerrainError" in record["error"]


@pytest.mark.slow
def test_a_script_without_a_main_guard_is_told_why_its_workers_die(tmp_path):
    """Local workers are spawned and import the main module: a script that starts a sweep at
    module level makes every worker start one too, and each dies. The error says so."""
    import subprocess
    import sys

    script = tmp_path / "no_guard.py"
    script.write_text("from caterpillar_mj.sweep import parse_spec\n"
                      "from caterpillar_mj.sweep.runner import benchmark_throughput\n"
                      "benchmark_throughput(parse_spec(dict(terrains=['flat'], seeds=[0], "
                      "duration_s=6.0)), (1,))\n")
    proc = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                          timeout=300, cwd=tmp_path)
    assert 'if __name__ == "__main__":' in proc.stderr
    assert "the worker process died" in proc.stderr
