"""Packaging: the defaults are package data, built-in configs by name, `generate --out`."""

import pathlib
import subprocess
import sys

import pytest

import caterpillar_mj as cm
from caterpillar_mj import cli, config as config_module
from caterpillar_mj.models_io import write_models

REPO = pathlib.Path(__file__).resolve().parent.parent


def test_defaults_are_package_data_inside_the_package():
    package_dir = pathlib.Path(cm.__file__).resolve().parent
    defaults = pathlib.Path(str(config_module.DEFAULTS)).resolve()
    assert defaults.parent == package_dir / "configs"
    assert "strut:" in config_module.DEFAULTS.read_text()
    assert "caterpillar" in config_module.builtin_configs()


def test_pyproject_ships_the_configs_as_package_data():
    text = (REPO / "pyproject.toml").read_text()
    assert "[tool.setuptools.package-data]" in text and '"configs/*.yaml"' in text


def test_builtin_config_by_name_equals_the_defaults():
    assert cm.load_config("caterpillar") == cm.load_config()
    tuned = cm.load_config("caterpillar", ["strut.force_n=0.1"])
    assert tuned.strut.force_n == 0.1


def test_unknown_builtin_name_is_refused_by_field():
    with pytest.raises(config_module.ConfigError) as err:
        cm.load_config("no_such_config")
    assert err.value.field == "config"
    assert "built-in" in str(err.value) and "caterpillar" in str(err.value)


def test_a_path_always_names_a_file(tmp_path, monkeypatch):
    """pathlib.Path("caterpillar") and "./caterpillar" are files, never the built-in config."""
    monkeypatch.chdir(tmp_path)
    for arg in (pathlib.Path("caterpillar"), "./caterpillar"):
        with pytest.raises(config_module.ConfigError, match="file not found"):
            cm.load_config(arg)
    (tmp_path / "caterpillar").write_text("strut:\n  force_n: 0.09\n")
    assert cm.load_config("./caterpillar").strut.force_n == 0.09
    assert cm.load_config("caterpillar").strut.force_n == cm.load_config().strut.force_n


def test_cli_config_by_name_and_generate_out(tmp_path, capsys):
    out = tmp_path / "m"
    assert cli.main(["generate", "--config", "caterpillar", "--out", str(out)]) == 0
    assert (out / "caterpillar.xml").is_file()
    assert (out / "caterpillar.yaml").read_text() == config_module.DEFAULTS.read_text()
    capsys.readouterr()
    assert cli.main(["generate", "--config", "manduca_nope", "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "config:" in err and "built-in" in err


def test_generated_yaml_of_a_changed_config_reloads_to_the_same_config(tmp_path):
    cfg = cm.load_config(overrides={"geometry.n_segments": 3, "sim.timestep_s": 1e-3})
    write_models(cfg, tmp_path)
    assert cm.load_config(tmp_path / "caterpillar.yaml") == cfg


def test_generate_default_out_is_models_in_the_current_folder(tmp_path):
    r = subprocess.run([sys.executable, "-m", "caterpillar_mj", "generate"], cwd=tmp_path,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "models" / "caterpillar.xml").is_file()
    assert (tmp_path / "models" / "caterpillar.yaml").is_file()
