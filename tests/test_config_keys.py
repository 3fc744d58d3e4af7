"""Every config key is read by the code it configures: each section's keys somewhere in the
package, and the ``cpg`` section's by its gait. ``cpg`` is one section per gait
(``config.CPG_GAITS``): a key that the configured gait does not read is refused where it is
set, and the keys renamed for what they do name their new key."""

from __future__ import annotations

import ast
import copy
import dataclasses
import pathlib
import types

import numpy as np
import pytest

from caterpillar_mj import config as config_module
from caterpillar_mj.config import CPG_GAITS, ConfigError, load_config
from caterpillar_mj.control.hierarchy import HighLevelController

PACKAGE = pathlib.Path(config_module.__file__).parent
#: The built-in config of each gait.
GAIT_CONFIGS = {"thesis": "caterpillar", "wave": "manduca"}
#: Keys that the config itself applies when it is built (config.apply_scale).
APPLIED_BY_CONFIG = {"geometry.scale"}
#: Former cpg keys, by the key that replaced them.
RENAMED = {"wall_overlap_steps": "wave_overlap_steps_axial",
           "wall_arrival_fraction": "arrival_fraction_axial",
           "wall_legless_stance": "legless_stance_reset_axial",
           "wall_buckle_factor": "span_buckle_factor",
           "gravity_sag_factor": "span_sag_factor",
           "wave_segments_hanging": "wave_segments_pull_off",
           "hanging_lower_advance_s": "lower_advance_pull_off_s"}


def _sections(obj, prefix: str = ""):
    """(dotted section name, section class) of every section of ``obj``, nested ones too."""
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        if dataclasses.is_dataclass(value):
            yield prefix + f.name, type(value)
            yield from _sections(value, f"{prefix}{f.name}.")


def _attributes_read() -> set[str]:
    """Every attribute name read (``x.name``) in the package's modules other than config.py."""
    names = set()
    for path in PACKAGE.rglob("*.py"):
        if path.name != "config.py":
            names |= {node.attr for node in ast.walk(ast.parse(path.read_text()))
                      if isinstance(node, ast.Attribute)}
    return names


def _read_by_methods(read: set[str]) -> dict[str, set[str]]:
    """By class of config.py: the keys (``self.key``) that its methods and properties read,
    of those the package calls (in ``read``; ``Legs.bars_with_legs`` reads ``layout``)."""
    out: dict[str, set[str]] = {}
    for cls in ast.walk(ast.parse(pathlib.Path(config_module.__file__).read_text())):
        if isinstance(cls, ast.ClassDef):
            out[cls.name] = {node.attr for fn in cls.body if isinstance(fn, ast.FunctionDef)
                             and fn.name in read for node in ast.walk(fn)
                             if isinstance(node, ast.Attribute)}
    return out


def test_every_key_of_every_section_is_read_in_the_package():
    sections = {(name, cls) for gait in GAIT_CONFIGS.values()
                for name, cls in _sections(load_config(gait))}
    assert {cls for _, cls in sections} >= set(CPG_GAITS.values())
    read = _attributes_read()
    methods = _read_by_methods(read)
    unread = sorted(f"{name}.{f.name}" for name, cls in sections for f in dataclasses.fields(cls)
                    if f.name not in read | methods.get(cls.__name__, set())
                    and f"{name}.{f.name}" not in APPLIED_BY_CONFIG)
    assert not unread, f"config keys that no code reads: {unread}"


class _Reads:
    """A config section that records the names of the attributes read from it."""

    def __init__(self, section):
        self.section, self.names = section, set()

    def __getattr__(self, name):
        self.names.add(name)
        return getattr(self.section, name)


def _cpg_keys_read(config, duration_s: float = 60.0) -> set[str]:
    """The ``cpg`` keys that a :class:`HighLevelController` of ``config`` reads while it runs
    ``duration_s`` of synthetic sensing: every lowered leg touches down one control period
    later, the cables keep their stance length, and the gravity sensors read flat ground, then
    a wall (gravity along the body), then a ceiling (gravity pulling the body off)."""
    reads = _Reads(config.cpg)
    traced = copy.copy(config)
    object.__setattr__(traced, "cpg", reads)
    g = config.geometry
    high = HighLevelController(traced, start_s=0.0)
    has_leg = np.zeros(g.n_segments + 1, dtype=bool)
    has_leg[list(config.legs.bars_with_legs(g.n_segments))] = True
    state = types.SimpleNamespace(time_s=0.0, gravity_m_s2=None,
                                  cable_length_m=np.full(2 * g.n_segments, g.strut_length_m))
    lifted = high.reset(state)[1]
    touchdowns: list[int] = []
    steps = int(round(duration_s / config.sim.control_period_s))
    for k in range(steps):
        up = ((0.0, 0.0, 1.0), (1.0, 0.0, 0.0), (0.0, 0.0, -1.0))[3 * k // steps]
        state.time_s = k * config.sim.control_period_s
        state.gravity_m_s2 = np.tile(np.array(up) * 9.81, (g.n_segments + 1, 1))
        lift = high.update(state, touchdowns)[1]
        touchdowns = [int(j) for j in np.flatnonzero(lifted & ~lift & has_leg)]
        lifted = lift
    assert high.cpg.completed_strides >= 3, "the synthetic run must complete strides"
    return reads.names


# Each gait with the variants that take its other branches (the open-loop ablation).
VARIANTS = {"thesis": ({}, {"cpg.contact_feedback": False}), "wave": ({},)}


@pytest.mark.parametrize("gait", sorted(CPG_GAITS))
def test_each_gait_reads_exactly_the_keys_of_its_section(gait):
    keys = {f.name for f in dataclasses.fields(CPG_GAITS[gait])}
    read = set()
    for overrides in VARIANTS[gait]:
        config = load_config(GAIT_CONFIGS[gait], overrides={"fitting.enabled": False, **overrides})
        assert type(config.cpg) is CPG_GAITS[gait]
        read |= _cpg_keys_read(config)
    assert not keys - read, f"cpg keys of the {gait} gait that it does not read: {keys - read}"
    assert read <= keys


def _other_gaits_keys(gait: str) -> list[tuple[str, object]]:
    """(key, a valid value) of every cpg key that ``gait`` does not read."""
    own = {f.name for f in dataclasses.fields(CPG_GAITS[gait])}
    out = {}
    for other, name in GAIT_CONFIGS.items():
        section = load_config(name).cpg
        out.update({f.name: getattr(section, f.name) for f in dataclasses.fields(section)
                    if f.name not in own})
    return sorted(out.items())


@pytest.mark.parametrize("gait, key, value", [(gait, key, value) for gait in sorted(CPG_GAITS)
                                              for key, value in _other_gaits_keys(gait)])
def test_setting_a_key_the_gait_does_not_read_is_an_error(gait, key, value):
    with pytest.raises(ConfigError) as err:
        load_config(GAIT_CONFIGS[gait], overrides={f"cpg.{key}": value})
    assert err.value.field == f"cpg.{key}"
    assert f"not read by the {gait} gait" in str(err.value)


def test_a_key_of_the_other_gait_in_a_file_is_an_error(tmp_path):
    path = tmp_path / "wave.yaml"
    path.write_text("cpg:\n  gait: wave\n  open_loop_margin_s: 0.1\n")
    with pytest.raises(ConfigError, match=r"^cpg\.open_loop_margin_s: not read by the wave gait"):
        load_config(path)


def test_the_defaults_of_the_other_gait_are_no_error():
    wave = load_config(overrides={"cpg.gait": "wave", "legs.layout": "all"})
    assert type(wave.cpg) is CPG_GAITS["wave"] and not hasattr(wave.cpg, "contact_feedback")
    assert "lower_delay_step7_s" not in wave.to_dict()["cpg"]
    back = load_config("manduca").replace(**{"cpg.gait": "thesis", "legs.layout": "all"})
    assert back.cpg.lower_delay_step7_s == load_config().cpg.lower_delay_step7_s
    assert back.cpg.hold_command == load_config("manduca").cpg.hold_command
    assert config_module.from_dict(wave.to_dict()) == wave


@pytest.mark.parametrize("old, new", sorted(RENAMED.items()))
def test_renamed_keys_name_their_new_key(old, new, tmp_path):
    message = rf"^cpg\.{old}: renamed cpg\.{new}$"
    with pytest.raises(ConfigError, match=message):
        load_config("manduca", overrides=[f"cpg.{old}=1"])
    path = tmp_path / "old.yaml"
    path.write_text(f"cpg:\n  gait: wave\n  {old}: 1\n")
    with pytest.raises(ConfigError, match=message):
        load_config(path)
    assert new in {f.name for f in dataclasses.fields(CPG_GAITS["wave"])}
