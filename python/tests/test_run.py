"""Loading and running episodes: what `ajar run` gives, from Python."""

import json
import subprocess

import pytest

import ajar

WALL = {"wall_time_s", "plan_time_ms"}


def program_json(program, *args):
    out = subprocess.run([program, "run", "--json", *args], check=True, capture_output=True,
                         text=True).stdout
    return json.loads(out)


def without_wall_times(result):
    return {k: v for k, v in result.items() if k not in WALL}


def test_the_drawer_opens_from_its_handle(kitchen):
    result = ajar.run_episode(kitchen, "drawer", start="grasped")
    assert result["success"] is True
    assert result["reason"] == "target-reached"
    assert result["opening"] >= result["target"]
    assert result.peak_force_N < 60


def test_world_lists_its_mechanisms_as_ajar_list_does(kitchen, ajar_program, root):
    listed = subprocess.run([ajar_program, "list", "--world", str(root / "worlds/kitchen.yaml")],
                            check=True, capture_output=True, text=True).stdout.split("\n")
    ours = ["%s %s" % (m.name, m.type) for m in kitchen.mechanisms]
    assert ours == [line for line in listed if line]


def test_result_equals_the_programs_json_but_wall_times(kitchen, ajar_program, root):
    ours = ajar.run_episode(kitchen, "drawer", start="grasped", seed=3,
                            faults=root / "worlds/faults/realistic.yaml")
    theirs = program_json(ajar_program, "--world", str(root / "worlds/kitchen.yaml"),
                          "--mechanism", "drawer", "--start", "grasped", "--seed", "3",
                          "--faults", str(root / "worlds/faults/realistic.yaml"))
    assert list(ours.keys()) == list(theirs.keys())
    assert without_wall_times(ours) == without_wall_times(theirs)


def test_overrides_by_dotted_path_are_the_programs_set(kitchen, ajar_program, root):
    overrides = {"joint.kappa_d_N_per_s": 400, "force_limit.limit_N": 45.5}
    ours = ajar.run_episode(kitchen, kitchen.mechanisms[0], start="grasped",
                            params=overrides)
    theirs = program_json(ajar_program, "--world", str(root / "worlds/kitchen.yaml"),
                          "--mechanism", kitchen.mechanisms[0].name, "--start", "grasped",
                          "--set", "joint.kappa_d_N_per_s=400", "--set", "force_limit.limit_N=45.5")
    assert without_wall_times(ours) == without_wall_times(theirs)
    plain = ajar.run_episode(kitchen, kitchen.mechanisms[0], start="grasped")
    assert plain["time_s"] != ours["time_s"]  # the override reached the law
    params = ajar.load_params(root / "worlds/params/default.yaml", overrides)
    assert without_wall_times(ajar.run_episode(kitchen, kitchen.mechanisms[0], start="grasped",
                                               params=params)) == without_wall_times(ours)


def test_random_mechanism_is_the_programs(default_world, ajar_program, root):
    drawn = ajar.random_mechanism(default_world, 12)
    assert drawn.name == "random_12" and drawn.seed == 12 and drawn.kind
    ours = ajar.run_episode(default_world, drawn, start="grasped")
    theirs = program_json(ajar_program, "--world", str(root / "worlds/default.yaml"),
                          "--random-mechanism", "12", "--start", "grasped")
    assert ours["success"] is True
    assert without_wall_times(ours) == without_wall_times(theirs)


def test_same_seed_gives_the_programs_trace(kitchen, ajar_program, root, tmp_path):
    faults = str(root / "worlds/faults/realistic.yaml")
    ours = ajar.run_episode(kitchen, "drawer", start="grasped", seed=7, faults=faults, trace=True)
    again = ajar.run_episode(kitchen, "drawer", start="grasped", seed=7, faults=faults, trace=True)
    csv = tmp_path / "drawer.csv"
    subprocess.run([ajar_program, "run", "--world", str(root / "worlds/kitchen.yaml"),
                    "--mechanism", "drawer", "--start", "grasped", "--seed", "7",
                    "--faults", faults, "--trace", str(csv)], check=True, capture_output=True)
    theirs, meta = ajar.read_trace(csv)
    assert list(ours.trace) == list(theirs)
    assert len(ours.trace["time_s"]) == ours["steps"] > 1000
    for name, column in theirs.items():
        assert (ours.trace[name] == column).all(), name
        assert (again.trace[name] == column).all(), name
    assert ours.trace_meta["reason"] == meta["reason"] == "target-reached"
    other = ajar.run_episode(kitchen, "drawer", start="grasped", seed=8, faults=faults, trace=True)
    assert not (other.trace["q0_rad"][:1000] == ours.trace["q0_rad"][:1000]).all()


def test_start_from_home_needs_a_home(default_world, root):
    world = ajar.load_world(root / "worlds/kitchen.yaml")
    assert world.has_home
    with pytest.raises(ValueError, match="start"):
        ajar.run_episode(world, "drawer", start="somewhere")
    with pytest.raises(KeyError, match="no mechanism 'nothing'"):
        ajar.run_episode(world, "nothing", start="grasped")
    with pytest.raises(ValueError, match="cartesian"):
        ajar.run_episode(world, "drawer", controller="cartesian", start="grasped")


def test_from_home_the_result_is_the_programs(kitchen, ajar_program, root):
    ours = ajar.run_episode(kitchen, "drawer")  # start="home", the default, as the program's
    theirs = program_json(ajar_program, "--world", str(root / "worlds/kitchen.yaml"),
                          "--mechanism", "drawer")
    assert ours["success"] is True and ours["approach_time_s"] > 0
    assert without_wall_times(ours) == without_wall_times(theirs)


def test_running_an_episode_needs_no_numpy(root):
    # So the bar's one-liner runs under any CPython 3.11 on PYTHONPATH, NumPy installed or not.
    import os
    import sys
    code = ("import sys, ajar; w = ajar.load_world('worlds/kitchen.yaml'); "
            "print(ajar.run_episode(w, 'drawer', start='grasped')['success'], "
            "'numpy' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True,
                         text=True, cwd=root, env=dict(os.environ)).stdout.split()
    assert out == ["True", "False"]
