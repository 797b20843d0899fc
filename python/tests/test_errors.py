"""Unusable input raises ajar.ConfigError with the program's message and its parts."""

import subprocess

import pytest

import ajar


def test_bad_world_file_names_file_line_and_field(tmp_path, root, ajar_program):
    text = (root / "worlds/default.yaml").read_text()
    assert "time_step_s: 0.001" in text
    bad = tmp_path / "bad_world.yaml"
    bad.write_text(text.replace("time_step_s: 0.001", "time_step_s: -1"))
    # Relative paths in the world file are relative to it: keep it beside the shipped files.
    bad_here = root / "worlds" / ".pytest_bad_world.yaml"
    bad_here.write_text(bad.read_text())
    try:
        with pytest.raises(ajar.ConfigError) as caught:
            ajar.load_world(bad_here)
        error = caught.value
        assert isinstance(error, ValueError)
        assert error.file == str(bad_here)
        line = [i + 1 for i, l in enumerate(bad_here.read_text().split("\n"))
                if l.strip().startswith("time_step_s:")][0]
        assert error.line == line
        assert error.field == "time_step_s"
        assert error.value == "-1"
        assert error.expected
        program = subprocess.run([ajar_program, "list", "--world", str(bad_here)],
                                 capture_output=True, text=True)
        assert program.returncode == 1
        assert str(error) in program.stderr
    finally:
        bad_here.unlink()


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
