"""fileio: atomic writes leave a complete file or nothing; JSON NaN -> null; YAML errors."""

from __future__ import annotations

import json
import os
import stat

import pytest

from caterpillar_mj import fileio
from caterpillar_mj.config import ConfigError
from caterpillar_mj.errors import FieldError


def _names(folder):
    return sorted(p.name for p in folder.iterdir())


def test_text_and_bytes_are_written_with_open_permissions(tmp_path):
    mask = os.umask(0)
    os.umask(mask)
    fileio.atomic_write(tmp_path / "a.txt", "héllo\n")
    fileio.atomic_write(tmp_path / "b.bin", b"\x00\x01")
    assert (tmp_path / "a.txt").read_text(encoding="utf-8") == "héllo\n"
    assert (tmp_path / "b.bin").read_bytes() == b"\x00\x01"
    for name in ("a.txt", "b.bin"):   # what open(path, "w") gives, not mkstemp's 0o600
        assert stat.S_IMODE((tmp_path / name).stat().st_mode) == 0o666 & ~mask
    assert _names(tmp_path) == ["a.txt", "b.bin"]


def test_a_writer_callback_writes_through_a_temporary_file_beside_the_target(tmp_path):
    seen = []

    def write(tmp):
        seen.append(tmp)
        tmp.write_text("done")

    fileio.atomic_write(tmp_path / "out.mp4", write, suffix=".tmp.mp4")
    assert seen[0].parent == tmp_path and seen[0].name.endswith(".tmp.mp4")
    assert seen[0].name.startswith(".out.mp4.")
    assert _names(tmp_path) == ["out.mp4"]


@pytest.mark.parametrize("interrupt", [RuntimeError("disk full"), KeyboardInterrupt()])
def test_failure_mid_write_leaves_no_file_and_no_temporary_file(tmp_path, interrupt):
    def write(tmp):
        tmp.write_text("half of it")
        raise interrupt

    with pytest.raises(type(interrupt)):
        fileio.atomic_write(tmp_path / "result.json", write)
    assert _names(tmp_path) == []


def test_failure_mid_write_keeps_the_previous_file(tmp_path):
    target = tmp_path / "result.json"
    fileio.write_json(target, {"v": 1})

    def write(tmp):
        tmp.write_text("{")
        raise OSError("no space left")

    with pytest.raises(OSError):
        fileio.atomic_write(target, write)
    assert json.loads(target.read_text()) == {"v": 1}
    assert _names(tmp_path) == ["result.json"]


def test_json_writes_nan_and_infinities_as_null(tmp_path):
    import numpy as np

    path = tmp_path / "m.json"
    fileio.write_json(path, {"a": float("nan"), "b": [1.5, float("inf"), -float("inf")],
                             "c": np.float64("nan"), "d": np.int64(3), "e": (np.array([0.5, np.nan]))})
    text = path.read_text()
    assert "NaN" not in text and "Infinity" not in text and text.endswith("}\n")
    assert json.loads(text) == {"a": None, "b": [1.5, None, None], "c": None, "d": 3,
                                "e": [0.5, None]}


def test_json_of_an_unserialisable_object_leaves_no_file(tmp_path):
    with pytest.raises(TypeError):
        fileio.write_json(tmp_path / "x.json", {"obj": object()})
    assert _names(tmp_path) == []


@pytest.mark.parametrize("text, expect", [
    ("a: [1, 2\n", r"spec: invalid YAML in .*bad\.yaml \(line 2\)"),
    ("- 1\n- 2\n", r"spec: .*bad\.yaml must hold a mapping, got list"),
])
def test_bad_yaml_raises_a_field_error_naming_the_field(tmp_path, text, expect):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(FieldError, match=expect) as info:
        fileio.read_yaml(path, "spec")
    assert info.value.field == "spec"


def test_missing_or_unreadable_yaml_raises_the_given_error_class(tmp_path):
    with pytest.raises(ConfigError, match=r"^config: file not found: ") as info:
        fileio.read_yaml(tmp_path / "none.yaml", "config", ConfigError)
    assert info.value.field == "config"
    with pytest.raises(FieldError, match=r"^terrain: cannot read "):
        fileio.read_yaml(tmp_path, "terrain")   # a folder


def test_yaml_mapping_and_empty_file(tmp_path):
    (tmp_path / "a.yaml").write_text("sim: {seed: 3}\n")
    (tmp_path / "empty.yaml").write_text("")
    assert fileio.read_yaml(tmp_path / "a.yaml", "config") == {"sim": {"seed": 3}}
    assert fileio.read_yaml(tmp_path / "empty.yaml", "config") == {}


def test_an_interrupt_as_the_temporary_file_appears_leaves_nothing(tmp_path, monkeypatch):
    """A SIGTERM (raised as SystemExit by the sweep) or Ctrl-C can land right after the
    temporary file is created: it is made inside the block that removes it, so nothing is
    left behind and the destination is untouched."""
    dest = tmp_path / "run.json"
    dest.write_text("old")
    real_open = os.open

    def open_then_interrupt(path, flags, *args):
        fd = real_open(path, flags, *args)
        if flags & os.O_EXCL:   # the temporary file now exists
            os.close(fd)
            raise KeyboardInterrupt
        return fd

    monkeypatch.setattr(fileio.os, "open", open_then_interrupt)
    with pytest.raises(KeyboardInterrupt):
        fileio.write_json(dest, {"a": 1})
    monkeypatch.undo()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run.json"]
    assert dest.read_text() == "old"
