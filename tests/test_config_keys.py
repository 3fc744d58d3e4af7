"""Every config key is read by the code it configures: each section's keys somewhere in the
package, and those of the ``cpg`` and ``posture`` sections by the gait. ``cpg`` is one
section per gait (``config.CPG_GAITS``) and ``posture`` the wave gait's (none for the thesis
gait): a key that the configured gait does not read is refused where it is set, and the keys
renamed for what they do (or moved to another section) name their new key."""

from __future__ import annotations

import ast
import copy
import dataclasses
import pathlib
import re
import types

import numpy as np
import pytest

from caterpillar_mj import config as config_module
from caterpillar_mj.config import CPG_GAITS, ConfigError, Posture, load_config
from caterpillar_mj.control.hierarchy import HighLevelController

PACKAGE = pathlib.Path(config_module.__file__).parent
#: The built-in config of each gait.
GAIT_CONFIGS = {"thesis": "caterpillar", "wave": "manduca"}
#: Keys that the config itself applies when it is built (config.apply_scale).
APPLIED_BY_CONFIG = {"geometry.scale"}
#: Former cpg keys, by the dotted key that replaced them.
RENAMED = {"wall_overlap_steps": "cpg.wave_overlap_steps_axial",
           "wall_arrival_fraction": "cpg.arrival_fraction_axial",
           "wave_segments_hanging": "cpg.wave_segments_pull_off",
           "hanging_lower_advance_s": "cpg.lower_advance_pull_off_s",
           "wall_legless_stance": "posture.legless_stance_reset_axial",
           "wall_buckle_factor": "posture.span_buckle_factor",
           "gravity_sag_factor": "posture.span_sag_factor",
           **{key: f"posture.{key}" for key in (
               "legless_stance_reset_axial", "gravity_bend_command", "span_sag_factor",
               "span_buckle_factor", "search_unheld_s")}}
#: The sections read by the gait, with their class by gait (None: that gait has none).
GAIT_SECTIONS = {"cpg": CPG_GAITS, "posture": {"thesis": None, "wave": Posture}}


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


def _gait_keys(gait: str) -> set[str]:
    """The dotted keys of the sections read by ``gait`` (:data:`GAIT_SECTIONS`)."""
    return {f"{name}.{f.name}" for name, by_gait in GAIT_SECTIONS.items() if by_gait[gait]
            for f in dataclasses.fields(by_gait[gait])}


def _gait_keys_read(config, duration_s: float = 60.0) -> set[str]:
    """The dotted ``cpg`` and ``posture`` keys that a :class:`HighLevelController` of
    ``config`` reads while it runs ``duration_s`` of synthetic sensing: every lowered leg
    touches down one control period later, the cables keep their stance length, and the
    gravity sensors read flat ground, then a wall (gravity along the body), then a ceiling
    (gravity pulling the body off)."""
    traced = copy.copy(config)
    reads = {}
    for name in GAIT_SECTIONS:
        if getattr(config, name) is not None:
            reads[name] = _Reads(getattr(config, name))
            object.__setattr__(traced, name, reads[name])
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
    return {f"{name}.{key}" for name, r in reads.items() for key in r.names}


# Each gait with the variants that take its other branches (the open-loop ablation).
VARIANTS = {"thesis": ({}, {"cpg.contact_feedback": False}), "wave": ({},)}


@pytest.mark.parametrize("gait", sorted(CPG_GAITS))
def test_each_gait_reads_exactly_the_keys_of_its_sections(gait):
    keys = _gait_keys(gait)
    read = set()
    for overrides in VARIANTS[gait]:
        config = load_config(GAIT_CONFIGS[gait], overrides={"fitting.enabled": False, **overrides})
        assert type(config.cpg) is CPG_GAITS[gait]
        assert (config.posture is None) is (GAIT_SECTIONS["posture"][gait] is None)
        read |= _gait_keys_read(config)
    assert not keys - read, f"keys of the {gait} gait that it does not read: {keys - read}"
    assert read <= keys


def _other_gaits_keys(gait: str) -> list[tuple[str, object]]:
    """(dotted key, a valid value) of every cpg and posture key that ``gait`` does not read."""
    own = _gait_keys(gait)
    out = {}
    for other, name in GAIT_CONFIGS.items():
        config = load_config(name)
        for section in GAIT_SECTIONS:
            values = getattr(config, section)
            out.update({f"{section}.{f.name}": getattr(values, f.name)
                        for f in (dataclasses.fields(values) if values is not None else ())
                        if f"{section}.{f.name}" not in own})
    return sorted(out.items())


@pytest.mark.parametrize("gait, key, value", [(gait, key, value) for gait in sorted(CPG_GAITS)
                                              for key, value in _other_gaits_keys(gait)])
def test_setting_a_key_the_gait_does_not_read_is_an_error(gait, key, value):
    with pytest.raises(ConfigError) as err:
        load_config(GAIT_CONFIGS[gait], overrides={key: value})
    assert err.value.field == key
    assert f"not read by the {gait} gait" in str(err.value)


def test_a_key_of_the_other_gait_in_a_file_is_an_error(tmp_path):
    path = tmp_path / "wave.yaml"
    path.write_text("cpg:\n  gait: wave\n  open_loop_margin_s: 0.1\n")
    with pytest.raises(ConfigError, match=r"^cpg\.open_loop_margin_s: not read by the wave gait"):
        load_config(path)
    path.write_text("posture:\n  gravity_bend_command: 0.1\n")
    with pytest.raises(ConfigError, match=r"^posture\.gravity_bend_command: not read by the "
                       "thesis gait"):
        load_config(path)


def test_the_defaults_of_the_other_gait_are_no_error():
    wave = load_config(overrides={"cpg.gait": "wave", "legs.layout": "all"})
    assert type(wave.cpg) is CPG_GAITS["wave"] and not hasattr(wave.cpg, "contact_feedback")
    assert "lower_delay_step7_s" not in wave.to_dict()["cpg"]
    back = load_config("manduca").replace(**{"cpg.gait": "thesis", "legs.layout": "all"})
    assert back.cpg.lower_delay_step7_s == load_config().cpg.lower_delay_step7_s
    assert back.posture is None and "posture" not in back.to_dict() and wave.posture is not None
    assert back.cpg.hold_command == load_config("manduca").cpg.hold_command
    assert config_module.from_dict(wave.to_dict()) == wave


@pytest.mark.parametrize("old, new", sorted(RENAMED.items()))
def test_renamed_keys_name_their_new_key(old, new, tmp_path):
    how = "renamed" if new.startswith("cpg.") else "moved to"
    message = rf"^cpg\.{old}: {how} {re.escape(new)}$"
    with pytest.raises(ConfigError, match=message):
        load_config("manduca", overrides=[f"cpg.{old}=1"])
    path = tmp_path / "old.yaml"
    path.write_text(f"cpg:\n  gait: wave\n  {old}: 1\n")
    with pytest.raises(ConfigError, match=message):
        load_config(path)
    assert new in _gait_keys("wave")
