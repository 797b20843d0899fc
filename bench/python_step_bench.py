"""What Python costs ajar: ep.step() from Python against the same steps in C++, and a Python
controller's episode against the C++ laws'. Prints the figures (README.md, "ajar from Python").

    PYTHONPATH=build/python /usr/bin/python3 bench/python_step_bench.py [--repeats 5]

1. Step cost: the kitchen's drawer from its handle, 3000 steps of ajar's own law, once stepped by
   sim::Episode::Step() in a C++ loop (ajar._ajar._cpp_step_seconds) and once by ajar.Episode.step()
   from Python (with action None, and with a joint set-point action); the difference per step is
   what the Python call, its observation and info dicts and the reward add.
2. A controller in Python: examples/python/pull_drawer.py's Pull against the C++ joint law on the
   drawer, and against the same pull law in C++ (examples/pull_controller's plugin, when
   build/test-example/libpull_controller_plugin.so is there: ctest's package_example_against_install
   builds it). Wall times are the results' wall_time_s (Reset and steps; models loaded before).
3. A sweep from Python: ajar.bench on bench/suites/default.yaml's first group (the kitchen, 50
   episodes) with jobs=1 and jobs=2, the interpreter's lock released while C++ runs.
The best of --repeats runs counts (the least disturbed by other programs on the machine).
"""
import argparse
import importlib.util
import os
import pathlib
import tempfile
import time

import ajar
from ajar import _ajar

ROOT = pathlib.Path(__file__).resolve().parents[1]
BUILD = pathlib.Path(os.environ.get("AJAR_BUILD_DIR", ROOT / "build"))


def load_pull():
    spec = importlib.util.spec_from_file_location(
        "pull_drawer", ROOT / "examples" / "python" / "pull_drawer.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.Pull


def python_steps(world, steps, action):
    ep = ajar.Episode(world, "drawer", start="grasped")
    obs, _ = ep.reset(seed=0)
    hold = obs["q"].copy() if action else None
    t0 = time.perf_counter()
    done = 0
    while done < steps:
        _, _, terminated, truncated, _ = ep.step(hold)
        done += 1
        if terminated or truncated:
            break
    return time.perf_counter() - t0, done


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--steps", type=int, default=3000)
    args = parser.parse_args()
    world = ajar.load_world(ROOT / "worlds" / "kitchen.yaml")

    cpp = min(_ajar._cpp_step_seconds(world, "drawer", "grasped", 0, args.steps)[0]
              for _ in range(args.repeats)) / args.steps
    py_none = min(python_steps(world, args.steps, False)[0] for _ in range(args.repeats)) / args.steps
    py_action = min(python_steps(world, args.steps, True)[0] for _ in range(args.repeats)) / args.steps
    print("step, kitchen drawer from its handle, best of %d x %d steps:" % (args.repeats, args.steps))
    print("  C++ Episode::Step()            %6.2f us" % (1e6 * cpp))
    print("  Python ep.step(None)           %6.2f us  (+%.2f us)" % (1e6 * py_none, 1e6 * (py_none - cpp)))
    print("  Python ep.step(set-point)      %6.2f us  (an action holding the arm: other physics, no C++ twin)" % (1e6 * py_action))

    Pull = load_pull()
    runs = {
        "C++ joint law": lambda: ajar.run_episode(world, "drawer", start="grasped"),
        "Python pull (examples/python)": lambda: ajar.run_episode(
            world, "drawer", controller=Pull(), start="grasped"),
    }
    plugin = BUILD / "test-example" / "libpull_controller_plugin.so"
    if plugin.exists():
        runs["C++ pull (examples/pull_controller)"] = lambda: ajar.run_episode(
            world, "drawer", start="grasped", controller_plugin=plugin)
    print("episode, kitchen drawer from its handle, best of %d:" % args.repeats)
    best = {}
    for name, run in runs.items():
        results = [run() for _ in range(args.repeats)]
        assert all(r["success"] for r in results), (name, results[0]["reason"])
        best[name] = min(r["wall_time_s"] for r in results)
        r = results[0]
        print("  %-36s %7.1f ms wall, %5d steps (%.2f us a step), opened in %.3f s"
              % (name, 1e3 * best[name], r["steps"], 1e6 * best[name] / r["steps"], r["time_s"]))
    python = best["Python pull (examples/python)"]
    for name in runs:
        if name.startswith("C++"):
            print("  Python pull / %s: %.2fx" % (name, python / best[name]))
    if not plugin.exists():
        print("  (no %s: run ctest -R package_example_against_install for the C++ pull)" % plugin)

    with tempfile.TemporaryDirectory() as folder:
        suite = pathlib.Path(folder) / "kitchen.yaml"
        suite.write_text("name: py-kitchen\ngroups:\n  - name: kitchen\n    world: %s\n"
                         "    mechanisms: all\n    controllers: [joint]\n    seeds: 5\n"
                         "    perturb: {mass: 0.2, damping: 0.2, friction: 0.2}\n"
                         % (ROOT / "worlds" / "kitchen.yaml"))
        wall = {}
        for jobs in (1, 2):
            t0 = time.perf_counter()
            lines = ajar.bench(suite, jobs=jobs, out=pathlib.Path(folder) / "out.jsonl",
                               force=True)
            wall[jobs] = time.perf_counter() - t0
        print("sweep, %d kitchen episodes by ajar.bench: %.2f s on 1 job, %.2f s on 2: %.2fx"
              % (len(lines), wall[1], wall[2], wall[1] / wall[2]))


if __name__ == "__main__":
    main()
