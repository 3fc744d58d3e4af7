"""Robustness: the divergence guard forced cause by cause, failed runs never
reported as successes, and bad input everywhere (property-based over config values and
terrain strings; broken files).

Every test here runs real MuJoCo; the causes are forced through the model (huge forces,
timesteps, arena sizes) or the state (NaN written into ``qpos`` / ``qvel`` / ``ctrl``).
"""

from __future__ import annotations

import dataclasses
import functools
import json
import math
import warnings

import mujoco
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

import caterpillar_mj as cm
from caterpillar_mj import cli
from caterpillar_mj import config as config_module
from caterpillar_mj.config import ConfigError
from caterpillar_mj.simulation import SimulationError, Trajectory
from caterpillar_mj.terrain import TerrainError, parse_terrain

from shared_runs import cli_crawl, shared

CONFIG = cm.load_config()
PERIOD_S = CONFIG.sim.control_period_s
DT = CONFIG.sim.timestep_s


@pytest.fixture(autouse=True)
def _mujoco_log_in_tmp(tmp_path, monkeypatch):
    """MuJoCo appends its warnings to MUJOCO_LOG.TXT in the working folder."""
    monkeypatch.chdir(tmp_path)


# --- the divergence guard, cause by cause ------------------------------------------------------

def _lift_every_leg(sim):
    sim.set_leg_commands(np.ones(sim.index.n_segments + 1, bool))


def _poke(field: str, index: int, value: float):
    def prepare(sim):
        getattr(sim.data, field)[index] = value
    return prepare


def _nan_leg_control(sim):
    """A NaN actuator control (a controller bug): leg servos are written only at the control
    period, so a value written between two periods reaches MuJoCo."""
    sim.step(1)
    sim.data.ctrl[sim.index.leg_act[2]] = np.nan


@functools.lru_cache(maxsize=None)
def tearing_force_n() -> float:
    """A strut force that overstretches a cable before MuJoCo diverges (which force does
    depends on the timestep and the other defaults, so search a few)."""
    for force in np.round(np.arange(1.2, 3.0, 0.05), 2).tolist():
        with cm.Simulation(CONFIG.replace(**{"strut.force_n": force})) as sim:
            try:
                sim.step(int(round(0.5 / DT)))
            except SimulationError as exc:
                if exc.cause == "cable_overstretch":
                    return force
    pytest.fail("no strut force overstretched a cable")


def _tear():
    return {"strut.force_n": tearing_force_n()}


# name: (overrides (or a function giving them), terrain, high level, prepare, expected cause,
# segment expected?)
FORCED = {
    "huge strut force": ({"strut.force_n": 1e6}, "flat", "hierarchy", None, "bad_qacc", True),
    "NaN velocity": ({}, "flat", "hierarchy", _poke("qvel", 7, np.nan), "nan", True),
    "Inf position": ({}, "flat", "hierarchy", _poke("qpos", 7, np.inf), "nan", True),
    "NaN control": ({}, "flat", None, _nan_leg_control, "bad_ctrl", True),
    "strut force tears a cable": (_tear, "flat", "hierarchy", None, "cable_overstretch", True),
    "falls off the ceiling": ({}, "upside_down", None, _lift_every_leg, "left_terrain", False),
}


def _make(overrides, terrain, high_level, spec_hook=None):
    if callable(overrides):
        overrides = overrides()
    return cm.Simulation(CONFIG.replace(**overrides), terrain, high_level=high_level,
                         spec_hook=spec_hook)


@pytest.mark.parametrize("name", FORCED)
def test_forced_failure_names_time_segment_and_cause(name):
    overrides, terrain, high, prepare, cause, has_segment = FORCED[name]
    with _make(overrides, terrain, high) as sim:
        if prepare:
            prepare(sim)
        t_start = sim.time_s
        with pytest.raises(SimulationError) as err:
            sim.step(int(round(1.0 / DT)))
    exc = err.value
    assert exc.cause == cause, exc
    assert math.isfinite(exc.time_s) and t_start - 1e-12 <= exc.time_s < 1.0
    assert str(exc).startswith(f"t = {exc.time_s:.4f} s")
    if has_segment:
        assert exc.segment is not None and 1 <= exc.segment <= CONFIG.geometry.n_segments
        assert f"segment H{exc.segment}:" in str(exc)


@pytest.mark.parametrize("name", FORCED)
def test_failed_run_keeps_the_partial_trajectory_marked_failed(name, tmp_path):
    overrides, terrain, high, prepare, cause, _ = FORCED[name]
    with _make(overrides, terrain, high) as sim:
        if prepare:
            prepare(sim)
        traj = sim.run(1.0)
    assert traj.failed and traj.error.startswith("t = ")
    n = len(traj.time_s)
    assert 1 <= n < int(round(1.0 / CONFIG.sim.record_period_s)) + 1
    assert traj.qpos.shape[0] == traj.cable_length_m.shape[0] == n
    # a failed run saves and loads as failed
    traj.save(tmp_path / "t.npz")
    back = Trajectory.load(tmp_path / "t.npz")
    assert back.failed and back.error == traj.error
    np.testing.assert_array_equal(back.qpos, traj.qpos)


def _arena_failure(cause: str):
    """Find an arena size (bytes) small enough that stepping fails with ``cause``: the sizes
    depend on the model, so search instead of hard-coding one."""
    for memory in range(10_000, 100_001, 2_500):
        def hook(spec, memory=memory):
            spec.memory = memory
        try:
            sim = _make({}, "flat", "hierarchy", spec_hook=hook)
        except (ValueError, mujoco.FatalError):
            continue   # too small even to build / reset
        with sim:
            try:
                sim.step(40)
            except SimulationError as exc:
                if exc.cause == cause:
                    return memory, exc, sim.run(0.1)
    pytest.fail(f"no arena size gave a {cause} failure")


@pytest.mark.parametrize("cause", ["overflow", "mujoco_error"])
def test_arena_exhaustion_is_a_clean_failure(cause):
    """Constraint buffer overflow (a MuJoCo warning) and an arena exhausted mid-step (a
    mujoco.FatalError) both stop the run as a SimulationError, never a traceback."""
    memory, exc, traj = _arena_failure(cause)
    assert str(exc).startswith("t = ")
    assert traj.failed and traj.error


def test_huge_timestep_fails_cleanly():
    """The largest allowed timestep (10 ms, 20 x the default) cannot hold the body: the run
    stops with a named cause instead of producing nonsense."""
    cfg = CONFIG.replace(**{"sim.timestep_s": 0.01, "sim.control_period_s": 0.01})
    with cm.Simulation(cfg) as sim:
        traj = sim.run(2.0)
    assert traj.failed, "a 10 ms step was expected to fail"
    assert traj.error.startswith("t = ")


def _truth_time(overrides, terrain, high, prepare, predicate, max_s=1.0):
    """First time ``predicate(sim)`` holds, stepping one physics step at a time with the
    guard switched off (the same physics: one mj_step at a time is bit-identical)."""
    with _make(overrides, terrain, high) as sim:
        sim.core._screen = lambda ids, t_before, k: {}
        if prepare:
            prepare(sim)
        while sim.time_s < max_s:
            sim.step(1)
            if predicate(sim):
                return sim.time_s
    pytest.fail("the condition never held")


def _cable_overstretched(sim):
    # the limit itself, independent of the guard's constant
    return bool(np.any(sim.data.ten_length[sim.index.cable_tendon]
                       > 3.0 * CONFIG.cable.rest_length_relaxed_m))


def _off_the_terrain(sim):
    from caterpillar_mj import views

    _, _, h = sim.terrain.project(views.bar_mid_xz(sim.index, sim.data))
    return bool(np.all(np.abs(h) > sim.world.max_height_m))


@pytest.mark.parametrize("name, predicate", [("strut force tears a cable", _cable_overstretched),
                                             ("falls off the ceiling", _off_the_terrain)])
def test_detected_within_one_control_period(name, predicate):
    overrides, terrain, high, prepare, cause, _ = FORCED[name]
    t_true = _truth_time(overrides, terrain, high, prepare, predicate)
    with _make(overrides, terrain, high) as sim:
        if prepare:
            prepare(sim)
        with pytest.raises(SimulationError) as err:
            sim.step(int(round(1.0 / DT)))   # checked as in run(): after each control period
        t_seen = err.value.time_s
    assert err.value.cause == cause
    assert t_true - 1e-9 <= t_seen <= t_true + PERIOD_S + 1e-9, (t_true, t_seen)


def test_run_reports_the_same_error_as_step():
    overrides, terrain, high, prepare, cause, _ = FORCED["strut force tears a cable"]
    with _make(overrides, terrain, high) as sim:
        traj = sim.run(1.0)
    with _make(overrides, terrain, high) as sim:
        with pytest.raises(SimulationError) as err:
            sim.step(int(round(1.0 / DT)))
    assert traj.error == str(err.value)
    assert traj.time_s[-1] <= err.value.time_s


def test_failed_crawl_is_never_written_as_a_success(tmp_path, capsys):
    """crawl(): the result says failed; the CLI exits 1 and its JSON and trajectory say so."""
    bad = {**_tear(), "sim.settle_time_s": 0.5}   # short settling: 1 s crawls are measured
    result = cm.crawl("flat", 1.0, config=CONFIG.replace(**bad))
    assert result.trajectory.failed
    doc = result.to_json_dict()
    assert doc["failed"] is True and doc["error"] == result.trajectory.error

    out_json, out_npz = tmp_path / "crawl.json", tmp_path / "crawl.npz"
    rc = cli.main(["crawl", "--duration", "1", "--set", f"strut.force_n={bad['strut.force_n']}",
                   "--set", "sim.settle_time_s=0.5",
                   "--json", str(out_json),
                   "--trajectory", str(out_npz)])
    err = capsys.readouterr().err
    assert rc == 1
    lines = [line for line in err.splitlines() if line.strip()]
    assert len(lines) == 1 and "simulation failed: t = " in lines[0] and "segment H" in lines[0]
    assert "Traceback" not in err
    doc = json.loads(out_json.read_text())
    assert doc["failed"] is True and doc["error"].startswith("t = ")
    assert Trajectory.load(out_npz).failed
    assert sorted(p.name for p in tmp_path.iterdir() if p.suffix in (".json", ".npz", ".tmp")) == [
        "crawl.json", "crawl.npz"], "no temporary files left"


def test_healthy_crawl_exits_0_and_is_not_failed(tmp_path, capsys):
    out_json = tmp_path / "ok.json"
    assert cli.main(["crawl", "--duration", "0.5", "--set", "sim.settle_time_s=0.25",
                     "--json", str(out_json)]) == 0
    capsys.readouterr()
    doc = json.loads(out_json.read_text())
    assert doc["failed"] is False and doc["error"] == ""


# --- bad input: config values (property-based) ---------------------------------------------------

BASE = CONFIG.to_dict()
FIELDS = [(section, f.name, f.metadata.get("kind", float)) for section in BASE
          for f in dataclasses.fields(getattr(CONFIG, section))]
JUNK = st.one_of(st.none(), st.text(max_size=6), st.booleans(),
                 st.lists(st.integers(), max_size=2), st.dictionaries(st.text(max_size=2),
                                                                      st.integers(), max_size=1))
FACTORS = [0.0, -1.0, 1e-300, 1e-9, 1e-3, 0.1, 0.5, 2.0, 10.0, 1e3, 1e9, 1e300]


def _value(kind, default):
    if kind is float:
        scaled = st.sampled_from(FACTORS).map(lambda f: f * default if default else f)
        return st.one_of(scaled, st.floats(allow_nan=True, allow_infinity=True),
                         st.sampled_from(["1e-3", "nan", "-inf", "0x10"]), JUNK)
    if kind is int:
        return st.one_of(st.integers(-5, 80), st.floats(allow_nan=True), JUNK)
    if kind is bool:
        return st.one_of(st.booleans(), st.integers(0, 1), JUNK)
    return st.one_of(st.sampled_from(["implicitfast", "implicit", "Euler", "RK4", "callback",
                                      "native", "IMPLICIT", ""]), JUNK)


@st.composite
def any_overrides(draw):
    out = {}
    for _ in range(draw(st.integers(1, 3))):
        section, name, kind = draw(st.sampled_from(FIELDS))
        out[f"{section}.{name}"] = draw(_value(kind, BASE[section][name]))
    return out


@st.composite
def plausible_overrides(draw):
    """1-3 numeric fields scaled by 0.5 .. 2 from their defaults (n_segments 4 .. 12)."""
    out = {}
    numeric = [(s, n, k) for s, n, k in FIELDS if k in (float, int)]
    for _ in range(draw(st.integers(1, 3))):
        section, name, kind = draw(st.sampled_from(numeric))
        default = BASE[section][name]
        if kind is int:
            out[f"{section}.{name}"] = draw(st.integers(4, 12))
        elif default == 0:
            continue
        else:
            out[f"{section}.{name}"] = default * draw(st.floats(0.5, 2.0))
    return out


def _names_a_key(exc: ValueError, keys) -> bool:
    return getattr(exc, "field", None) in keys or any(k in str(exc) for k in keys)


def _simulate(config, terrain="flat", duration_s=0.5):
    """(trajectory, MuJoCo warning counts, Python warnings) of a short run."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        with cm.Simulation(config, terrain) as sim:
            traj = sim.run(duration_s)
            counts = [int(w.number) for w in sim.data.warning]
    return traj, counts, [str(w.message) for w in caught]


@pytest.mark.slow
@settings(max_examples=300, deadline=None, derandomize=True, database=None,
          suppress_health_check=list(HealthCheck))
@given(any_overrides())
def test_any_config_value_is_refused_by_name_or_runs_cleanly(overrides):
    """Any override either raises ConfigError naming the field (or a field it depends on,
    mentioned in the message), or builds a model that simulates 0.5 s; a run that goes wrong
    stops as a failed trajectory (SimulationError), never with another exception or a
    MuJoCo warning left unreported."""
    try:
        config = cm.load_config(overrides=overrides)
    except ConfigError as exc:
        assert _names_a_key(exc, overrides), (overrides, str(exc))
        return
    try:
        sim_config = config
        # the tiniest timesteps are valid but slow: simulate the same number of steps as
        # 0.5 s at 0.1 ms at most
        duration = min(0.5, 5000 * config.sim.timestep_s)
        traj, counts, py_warnings = _simulate(sim_config, duration_s=duration)
    except (ConfigError, TerrainError) as exc:   # e.g. the CPG needs >= 4 segments
        assert _names_a_key(exc, overrides), (overrides, str(exc))
        return
    if traj.failed:
        assert traj.error.startswith("t = "), traj.error
    else:
        assert not any(counts), (overrides, counts)


@pytest.mark.slow
@settings(max_examples=60, deadline=None, derandomize=True, database=None,
          suppress_health_check=list(HealthCheck))
@given(plausible_overrides())
def test_plausible_configs_simulate_without_warnings(overrides):
    """Values within a factor of 2 of the defaults either raise ConfigError naming the field
    (e.g. a shrunk rest length above the relaxed one) or simulate 0.5 s with no failure, no
    MuJoCo warning and no Python warning."""
    try:
        config = cm.load_config(overrides=overrides)
    except ConfigError as exc:
        assert _names_a_key(exc, overrides), (overrides, str(exc))
        return
    try:
        traj, counts, py_warnings = _simulate(config)
    except TerrainError as exc:   # a body too long for the flat start
        assert _names_a_key(exc, overrides) or "body" in str(exc), (overrides, str(exc))
        return
    assert not traj.failed, (overrides, traj.error)
    assert not any(counts), (overrides, counts)
    assert not py_warnings, (overrides, py_warnings)


@pytest.mark.parametrize("overrides, field", [
    ({"geometry.bar_length_m": 5e-9}, "geometry.bar_length_m"),          # fromto too close
    ({"geometry.bar_radius_m": 2.5e-6}, "geometry.bar_radius_m"),        # inertia < mjMINVAL
    ({"masses.segment_mass_kg": 1.8e-6}, "masses.leg_mass_kg"),          # no mass left for bars
    ({"masses.leg_mass_kg": 5e-4}, "masses.leg_mass_kg"),
    ({"masses.leg_mass_kg": 1e-300}, "masses.leg_mass_kg"),
    ({"sim.timestep_s": 1e-9}, "sim.timestep_s"),                        # 5e8 steps for 0.5 s
    ({"sim.timestep_s": 0.004, "sim.control_period_s": 0.002}, "sim.control_period_s"),
    ({"geometry.n_segments": 2}, "geometry.n_segments"),                 # the CPG needs 4
])
def test_values_that_mujoco_or_the_controller_would_refuse_name_the_field(overrides, field):
    """These used to reach MuJoCo's compiler (a ValueError naming an MJCF element) or run
    for hours; now they are ConfigErrors naming the field and the allowed range."""
    with pytest.raises(ConfigError) as err:
        config = cm.load_config(overrides=overrides)
        cm.Simulation(config).close()
    assert err.value.field == field
    assert str(err.value).startswith(field + ":")


# --- bad input: terrain strings (property-based) -----------------------------------------------

TERRAIN_NAMES = ["flat", "incline", "vertical", "curved", "upside_down"]
TERRAIN_PARAMS = ["angle_deg", "radius_m", "run_up_m"]
NUMBER_TEXT = st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr),
                        st.sampled_from(["0", "-1", "0.002", "0.02", "0.05", "1", "45", "90",
                                         "nan", "inf", "abc", "", "1e400", "0x10", "1_0"]))


@st.composite
def terrain_strings(draw):
    name = draw(st.one_of(st.sampled_from(TERRAIN_NAMES), st.text(max_size=6)))
    items = draw(st.lists(st.tuples(st.one_of(st.sampled_from(TERRAIN_PARAMS),
                                              st.text(max_size=4)), NUMBER_TEXT), max_size=3))
    sep = draw(st.sampled_from([":", ": ", ":,", "::"]))
    body = ",".join(f"{k}={v}" if draw(st.booleans()) else f"{k}{v}" for k, v in items)
    return name + (sep + body if items or draw(st.booleans()) else "")


@pytest.mark.slow
@settings(max_examples=250, deadline=None, derandomize=True, database=None,
          suppress_health_check=list(HealthCheck))
@given(terrain_strings())
def test_any_terrain_string_is_refused_by_name_or_runs_cleanly(text):
    try:
        terrain = parse_terrain(text)
    except TerrainError as exc:
        assert exc.field and str(exc).startswith(exc.field + ":")
        name = text.partition(":")[0].strip()
        assert exc.field == "terrain" or exc.field.startswith(("terrain.", f"{name}.")), (
            text, str(exc))
        return
    assert parse_terrain(terrain.label) == terrain   # the label reads back
    try:
        traj, counts, _ = _simulate(CONFIG, terrain)
    except TerrainError as exc:   # run-up too short for the body
        assert exc.field == f"{terrain.name}.run_up_m", str(exc)
        return
    assert not traj.failed, (text, traj.error)
    assert not any(counts), (text, counts)


@st.composite
def in_range_terrains(draw):
    name = draw(st.sampled_from(["incline", "vertical", "curved"]))
    ranges = {"incline": {"angle_deg": (0.0, 90.0), "radius_m": (0.002, 1.0), "run_up_m": (0.02, 1.0)},
              "vertical": {"radius_m": (0.002, 1.0), "run_up_m": (0.02, 1.0)},
              "curved": {"radius_m": (0.005, 1.0), "angle_deg": (1.0, 90.0), "run_up_m": (0.02, 1.0)}}
    params = {k: draw(st.one_of(st.sampled_from(lim), st.floats(*lim)))
              for k, lim in ranges[name].items() if draw(st.booleans())}
    return {"name": name, "params": params}


@pytest.mark.slow
@settings(max_examples=40, deadline=None, derandomize=True, database=None,
          suppress_health_check=list(HealthCheck))
@given(in_range_terrains())
def test_in_range_terrain_parameters_stand_or_name_the_run_up(spec):
    """Every parameter inside its documented range gives a terrain that the default body
    crawls on for 0.5 s without a warning, except a run-up too short for the body, which is
    refused naming ``run_up_m`` (it used to diverge at once: the head spawned in the wall)."""
    terrain = parse_terrain(spec)
    try:
        traj, counts, py_warnings = _simulate(CONFIG, terrain)
    except TerrainError as exc:
        assert exc.field == f"{terrain.name}.run_up_m" and "must be >=" in str(exc)
        body = CONFIG.geometry.n_segments * CONFIG.geometry.strut_length_m
        assert terrain.params["run_up_m"] < terrain.start_s_m + body
        return
    assert not traj.failed, (spec, traj.error)
    assert not any(counts) and not py_warnings, (spec, counts, py_warnings)


@pytest.mark.parametrize("spec, field", [
    ({"name": [1]}, "terrain.name"),
    ({"name": "incline", "params": {1: 2}}, "incline.1"),
    ({"name": "incline", 3: 4}, "terrain.3"),
    ({"name": "incline", "params": [1]}, "incline.params"),
    ({"name": "incline", "params": {"angle_deg": None}}, "incline.angle_deg"),
    ("incline:angle_deg=30,angle_deg=40", "incline.angle_deg"),
    ("vertical:run_up_m=0.02", "vertical.run_up_m"),
])
def test_bad_terrain_mappings_name_the_field(spec, field):
    with pytest.raises(TerrainError) as err:
        cm.Simulation(CONFIG, parse_terrain(spec)).close()
    assert err.value.field == field


# --- bad input: files --------------------------------------------------------------------------

def _broken_yaml_files(tmp_path):
    """(description, path) of files that load_config and the terrain reader must refuse."""
    text = config_module.DEFAULTS.read_text()
    out = []
    files = {
        "unclosed list": "strut:\n  force_n: [0.08\n",
        "tab indentation": "strut:\n\tforce_n: 0.08\n",
        "binary": b"\x00\xff\xfe\x80garbage",
        "a list, not a mapping": "- 1\n- 2\n",
        "a scalar": "42\n",
        "unknown section": "struts:\n  force_n: 0.08\n",
        "section not a mapping": "strut: 3\n",
        "duplicate anchors": "a: &x 1\nb: *y\n",
        "a number as a string": "strut:\n  force_n: 'eighty'\n",
    }
    for name, content in files.items():
        path = tmp_path / f"{name.replace(' ', '_')}.yaml"
        (path.write_bytes if isinstance(content, bytes) else path.write_text)(content)
        out.append((name, path))
    for cut in range(0, len(text), max(1, len(text) // 40)):   # truncated anywhere
        path = tmp_path / f"truncated_{cut}.yaml"
        path.write_text(text[:cut])
        out.append((f"truncated at {cut}", path))
    folder = tmp_path / "a_folder.yaml"
    folder.mkdir()
    blocker = tmp_path / "regular_file"
    blocker.write_text("x")
    out += [("a folder", folder), ("missing", tmp_path / "missing.yaml"),
            ("under a regular file", blocker / "c.yaml"), ("unreadable /proc file", "/proc/self/mem")]
    return out


def test_broken_config_files_raise_config_error(tmp_path):
    """Every broken file raises ConfigError (field ``config`` or the bad key); a truncated
    defaults file is either still valid (a subset of keys merges over the defaults) or refused."""
    outcomes = {"ConfigError": 0, "valid": 0}
    for name, path in _broken_yaml_files(tmp_path):
        try:
            cm.load_config(path)
        except ConfigError as exc:
            assert exc.field and str(exc).startswith(exc.field + ":"), (name, str(exc))
            assert "\n" not in str(exc), (name, str(exc))
            outcomes["ConfigError"] += 1
        else:
            assert name.startswith("truncated"), name
            outcomes["valid"] += 1
    assert outcomes["ConfigError"] >= 13


def test_broken_terrain_files_raise_terrain_error(tmp_path):
    n = 0
    for name, path in _broken_yaml_files(tmp_path):
        if name.startswith("truncated"):
            continue
        with pytest.raises(TerrainError) as err:
            parse_terrain(str(path) if str(path).endswith(".yaml") else f"{path}.yaml")
        assert err.value.field == "terrain", (name, str(err.value))
        n += 1
    good = tmp_path / "t.yaml"
    good.write_text("name: incline\nparams: {angle_deg: 45}\n")
    assert parse_terrain(str(good)).params["angle_deg"] == 45.0
    good.write_text("params: {angle_deg: 45}\n")
    with pytest.raises(TerrainError, match="name"):
        parse_terrain(str(good))
    assert n >= 10, n




# --- long runs: the criteria of scripts/long_run.py on a short run --------------------------------

@pytest.mark.slow
def test_steady_crawl_keeps_stride_and_stance_lengths():
    """scripts/long_run.py checks 600 s; here the same criteria over 40 s (about 16 strides):
    every stride within 10 % of the first steady stride, every segment's stance length
    within 5 % of its first stance."""
    import importlib.util
    import pathlib

    path = pathlib.Path(__file__).resolve().parent.parent / "scripts" / "long_run.py"
    spec = importlib.util.spec_from_file_location("long_run", path)
    long_run = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(long_run)
    terrain = parse_terrain("flat")
    traj = shared(cli_crawl, "flat", 40.0)["trajectory"]   # crawl --duration 40 (test_crawl's)
    assert not traj.failed, traj.error
    numbers = long_run.stride_stability(traj, terrain, CONFIG.sim.settle_time_s)
    assert numbers["strides"] >= 12
    assert 1 - long_run.STRIDE_TOLERANCE <= numbers["stride_rel_min"]
    assert numbers["stride_rel_max"] <= 1 + long_run.STRIDE_TOLERANCE
    assert all(len(s) >= 10 for s in numbers["stance_lengths_m"])
    assert numbers["stance_rel_max"] <= long_run.STANCE_TOLERANCE, numbers["stance_rel_spread"]


# --- bad input: the Python API ------------------------------------------------------------------

@pytest.mark.parametrize("kwargs, field", [
    ({"duration_s": -1.0}, "duration_s"),
    ({"duration_s": 0}, "duration_s"),
    ({"duration_s": float("nan")}, "duration_s"),
    ({"duration_s": float("inf")}, "duration_s"),
    ({"duration_s": "10"}, "duration_s"),
    ({"duration_s": True}, "duration_s"),
    ({"seed": -1}, "seed"),
    ({"seed": 1.5}, "seed"),
    ({"seed": "0"}, "seed"),
    ({"seed": None}, "seed"),
    ({"terrain": "moon"}, "terrain"),
    ({"terrain": 42}, "terrain"),
    ({"terrain": {"name": "incline", "params": {"angle_deg": 91}}}, "incline.angle_deg"),
    ({"config": {"strut": {"force_n": 1}}}, "config"),
])
def test_crawl_api_refuses_bad_arguments_by_name(kwargs, field):
    args = {"terrain": "flat", "duration_s": 0.1, **kwargs}
    with pytest.raises((ValueError, TypeError)) as err:
        cm.crawl(**args)
    assert str(err.value).startswith(field + ":"), str(err.value)


def test_simulation_run_refuses_bad_durations():
    with cm.Simulation(CONFIG) as sim:
        for bad in (-1.0, 0.0, float("nan"), float("inf"), "1"):
            with pytest.raises(ValueError, match="^duration_s:"):
                sim.run(bad)
        assert sim.time_s == 0.0, "nothing was simulated"

