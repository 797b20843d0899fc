"""Unusable input raises ajar.ConfigError with the program's message and its parts."""

import subprocess

import pytest

import ajar


def test_bad_world_file_names_file_line_and_field(tmp_path, root, ajar_program):
    text = (root / "worlds/default.yaml").read_text()
    assert "time_step_s: 0.001" in text
    # The world's relative paths made absolute, so that the copy reads the shipped files.
    text = text.replace("params: params/", "params: %s/worlds/params/" % root)
    text = text.replace("urdf: robots/", "urdf: %s/worlds/robots/" % root)
    bad = tmp_path / "bad_world.yaml"
    bad.write_text(text.replace("time_step_s: 0.001", "time_step_s: -1"))
    with pytest.raises(ajar.ConfigError) as caught:
        ajar.load_world(bad)
    error = caught.value
    assert isinstance(error, ValueError)
    assert error.file == str(bad)
    line = [i + 1 for i, l in enumerate(bad.read_text().split("\n"))
            if l.strip().startswith("time_step_s:")][0]
    assert (error.line, error.field, error.value) == (line, "time_step_s", "-1")
    assert error.expected
    program = subprocess.run([ajar_program, "list", "--world", str(bad)],
                             capture_output=True, text=True)
    assert program.returncode == 1
    assert str(error) in program.stderr


def test_bad_override_names_the_parameter(root):
    with pytest.raises(ajar.ConfigError) as caught:
        ajar.load_params(root / "worlds/params/default.yaml", {"joint.kappa_d_N_per_s": -5})
    error = caught.value
    assert "joint.kappa_d_N_per_s = -5" in error.file
    assert error.field.endswith("kappa_d_N_per_s")
    assert error.value == "-5"
    with pytest.raises(ajar.ConfigError, match="no_such_field|unknown"):
        ajar.load_params(root / "worlds/params/default.yaml", {"joint.no_such_field": 1})


def test_bad_override_in_an_episode_raises(kitchen):
    with pytest.raises(ajar.ConfigError):
        ajar.run_episode(kitchen, "drawer", start="grasped", params={"joint.kappa_d_N_per_s": "x"})


def test_missing_file_is_a_config_error(tmp_path):
    with pytest.raises(ajar.ConfigError):
        ajar.load_world(tmp_path / "nothing.yaml")
