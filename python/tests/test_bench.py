"""ajar.bench and ajar.summary: the program's sweep and table, as lists of dicts."""

import json
import subprocess

import ajar
from pull import Pull

NOT_COMPARED = {"wall_time_s", "plan_time_ms", "git_commit"}


def suite_file(tmp_path, root, name="pysweep", mechanisms="[drawer, cupboard_door]", seeds=2,
               controllers="[joint]"):
    path = tmp_path / (name + ".yaml")
    path.write_text(
        "name: %s\ngroups:\n  - name: g\n    world: %s\n    mechanisms: %s\n"
        "    controllers: %s\n    seeds: %d\n    perturb: {mass: 0.2, friction: 0.2}\n"
        % (name, root / "worlds/default.yaml", mechanisms, controllers, seeds))
    return path


def compared(line):
    return {k: v for k, v in line.items() if k not in NOT_COMPARED}


def test_bench_gives_the_programs_lines(tmp_path, root, ajar_program):
    suite = suite_file(tmp_path, root)
    ours = ajar.bench(suite, jobs=2, out=tmp_path / "ours.jsonl")
    subprocess.run([ajar_program, "bench", str(suite), "--out", str(tmp_path / "theirs.jsonl"),
                    "--jobs", "1", "--quiet"], check=True, capture_output=True)
    theirs = [json.loads(l) for l in (tmp_path / "theirs.jsonl").read_text().splitlines()]
    assert len(ours) == 4
    assert sorted(map(compared, ours), key=lambda l: l["id"]) == \
           sorted(map(compared, theirs), key=lambda l: l["id"])
    assert all(line["success"] for line in ours)
    # --resume: nothing left to run, the same lines.
    again = ajar.bench(suite, jobs=2, out=tmp_path / "ours.jsonl", resume=True)
    assert [l["id"] for l in again] == [l["id"] for l in ours]
    # As the program: a file with lines is not overwritten unless asked.
    try:
        ajar.bench(suite, jobs=2, out=tmp_path / "ours.jsonl")
    except RuntimeError as error:
        assert "--resume" in str(error) and "--force" in str(error), str(error)
    else:
        raise AssertionError("overwrote a sweep's output")
    assert len(ajar.bench(suite, jobs=2, out=tmp_path / "ours.jsonl", force=True)) == 4
    # The table: `ajar summary --json`'s rows.
    rows = ajar.summary([tmp_path / "ours.jsonl"])
    table = json.loads(subprocess.run(
        [ajar_program, "summary", str(tmp_path / "theirs.jsonl"), "--json"], check=True,
        capture_output=True, text=True).stdout)
    assert rows == table["rows"]
    assert [r["mechanism"] for r in rows] == ["drawer", "cupboard_door"]
    assert all(r["n"] == 2 and r["successes"] == 2 for r in rows)


def test_bench_runs_a_python_controller(tmp_path, root):
    # On 2 threads: each takes the interpreter's lock for its controller's calls, which it could
    # not while ajar.bench held it (the sweep would hang).
    suite = suite_file(tmp_path, root, name="pypull", mechanisms="[drawer]", seeds=2)
    lines = ajar.bench(suite, jobs=2, out=tmp_path / "pull.jsonl", controller=Pull)
    assert [l["controller"] for l in lines] == ["pull", "pull"]
    assert all(l["success"] for l in lines), [l["reason"] for l in lines]


def test_bench_reports_a_bad_suite_as_a_config_error(tmp_path, root):
    suite = suite_file(tmp_path, root, mechanisms="[no_such_mechanism]")
    try:
        ajar.bench(suite, out=tmp_path / "x.jsonl")
    except ajar.ConfigError as error:
        assert error.file == str(suite) and error.line == 5
    else:
        raise AssertionError("no ConfigError")
