"""README.md's performance table, measured on the user's path: the `ajar` program's episodes and
the micro-benchmarks, each beside plain Bullet's step of an arm holding a door
(BM_RawBulletArmAndDoorStep, physics::ReferenceArmAndDoor) measured in the same rounds, as ratios.

    /usr/bin/python3 bench/perf_table.py [--rounds 5] [--cpu 1] [--sweep]

Every figure is taken once a round, the rounds interleaved (the machine's drift falls on all
figures alike), each process pinned to one core with taskset; the table gives the median of the
rounds and, for the per-step figures, the ratio to the raw Bullet step's median.
- Per step of an episode: `ajar run ... --json`'s wall_time_s / steps (the episode's set-up, its
  start IK and every step of the 1 kHz loop; loading the world files is not in it).
- The micro-benchmarks: Google Benchmark's real time (ajar_benchmarks, its own figures).
- Where ajar_benchmarks was built with MuJoCo (libmujoco-dev installed when CMake ran), the same
  scene's raw MuJoCo step (BM_RawMujocoArmAndDoorStep, bench/mujoco_reference.h) is measured in
  the same rounds and a second ratio column gives the per-step figures over it.
- --sweep adds 1000 random mechanisms on worlds/default.yaml through `ajar bench --jobs 2`
  (unpinned: both cores), about half a minute a round.
Set AJAR_BUILD_DIR for a build directory other than build/.
"""
import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
BUILD = pathlib.Path(os.environ.get("AJAR_BUILD_DIR", ROOT / "build"))
AJAR = BUILD / "bench" / "ajar"
BENCHMARKS = BUILD / "bench" / "ajar_benchmarks"

# (label, arguments of `ajar run`): the episodes whose cost per step the table gives.
EPISODES = [
    ("kitchen door (`worlds/kitchen.yaml`, cupboard_left, grasped)",
     ["--world", "worlds/kitchen.yaml", "--mechanism", "cupboard_left", "--start", "grasped"]),
    ("the same door in `worlds/default.yaml` (3 mechanisms)",
     ["--world", "worlds/default.yaml", "--mechanism", "cupboard_door", "--start", "grasped"]),
    ("the main job (kitchen from home, approach included)", []),
    ("mobile manipulator's door (`worlds/mobile.yaml`, grasped)",
     ["--world", "worlds/mobile.yaml", "--mechanism", "cupboard_door", "--start", "grasped"]),
]

# (label, benchmark filter, unit of the figure): Google Benchmark figures.
MICRO = [
    ("raw Bullet step, arm holding a door", "^BM_RawBulletArmAndDoorStep$", "us"),
    ("`BM_DoorEpisode` per step (the default world's door)", "^BM_DoorEpisode", "us/step"),
    ("one mobile control cycle (`BM_MobileControlCycle`)", "^BM_MobileControlCycle$", "us"),
    ("LWR approach plans in the kitchen (`BM_PlanKitchenApproach`, 10 mechanisms)",
     "^BM_PlanKitchenApproach/", "ms"),
    ("mobile approach plans (`BM_PlanMobileApproach`, 3 mechanisms)", "^BM_PlanMobileApproach/",
     "ms"),
]
# The MuJoCo peer of the raw step, where it was built.
MUJOCO = ("raw MuJoCo step, the same scene", "^BM_RawMujocoArmAndDoorStep$", "us")


def has_mujoco():
    listed = subprocess.run([str(BENCHMARKS), "--benchmark_list_tests"], capture_output=True,
                            text=True, check=True).stdout.split()
    return "BM_RawMujocoArmAndDoorStep" in listed


def pinned(cpu, command):
    return (["taskset", "-c", str(cpu)] if cpu is not None else []) + command


def episode_us_per_step(cpu, args):
    out = subprocess.run(pinned(cpu, [str(AJAR), "run", "--json"] + args), cwd=ROOT,
                         capture_output=True, text=True, check=True).stdout
    result = json.loads(out.splitlines()[0])
    return 1e6 * result["wall_time_s"] / result["steps"]


def micro(cpu, pattern):
    """Google Benchmark's figures of one filter: per benchmark name, in us (ms for the plans);
    an episode benchmark per simulated step."""
    out = subprocess.run(
        pinned(cpu, [str(BENCHMARKS), "--benchmark_filter=" + pattern, "--benchmark_format=json"]),
        cwd=ROOT, capture_output=True, text=True, check=True).stdout
    figures = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3}[b["time_unit"]]  # to us
        value = b["real_time"] * scale
        if "sim_s_per_episode" in b:  # an episode: per step of 1 ms
            value /= b["sim_s_per_episode"] / 0.001
        figures[b["run_name"]] = value
    return figures


def sweep_seconds():
    with tempfile.TemporaryDirectory() as tmp:
        suite = pathlib.Path(tmp) / "random_1000.yaml"
        suite.write_text("name: random_1000\ngroups:\n  - name: random\n"
                         "    world: %s\n" % (ROOT / "worlds" / "default.yaml") +
                         "    random_mechanisms: {first_seed: 700000, count: 1000}\n    seeds: 1\n")
        start = time.perf_counter()
        subprocess.run([str(AJAR), "bench", str(suite), "--jobs", "2", "--quiet", "--out",
                        str(pathlib.Path(tmp) / "out.jsonl")], cwd=ROOT, check=True,
                       capture_output=True)
        return time.perf_counter() - start


def spread(values):
    return "%.2f (%.2f-%.2f)" % (statistics.median(values), min(values), max(values))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--cpu", type=int, default=1, help="core to pin to (-1: none)")
    parser.add_argument("--sweep", action="store_true", help="also 1000 random mechanisms")
    args = parser.parse_args()
    cpu = None if args.cpu < 0 else args.cpu
    for tool in (AJAR, BENCHMARKS):
        if not tool.exists():
            sys.exit("%s not built (cmake --build build)" % tool)

    micro_figures = MICRO + ([MUJOCO] if has_mujoco() else [])
    episodes = {label: [] for label, _ in EPISODES}
    micros = {}  # label -> {benchmark name -> [values]}
    sweeps = []
    for round_index in range(args.rounds):
        print("round %d of %d" % (round_index + 1, args.rounds), file=sys.stderr)
        for label, run_args in EPISODES:
            episodes[label].append(episode_us_per_step(cpu, run_args))
        for label, pattern, _ in micro_figures:
            for name, value in micro(cpu, pattern).items():
                micros.setdefault(label, {}).setdefault(name, []).append(value)
        if args.sweep:
            sweeps.append(sweep_seconds())

    def median_of(label):
        return statistics.median(next(iter(micros[label].values())))

    raw_us = median_of(MICRO[0][0])
    mujoco_us = median_of(MUJOCO[0]) if MUJOCO[0] in micros else None
    print("Medians of %d interleaved rounds%s; ratio: to the raw Bullet step (%.2f us)%s." %
          (args.rounds, ", pinned to core %d" % cpu if cpu is not None else "", raw_us,
           "; MuJoCo: to the raw MuJoCo step of the same scene (%.2f us)" % mujoco_us
           if mujoco_us else ""))
    print()

    def ratios(value_us):
        return "%.2fx |" % (value_us / raw_us) + (" %.2fx |" % (value_us / mujoco_us)
                                                  if mujoco_us else "")

    blank = " |" + (" |" if mujoco_us else "")
    print("| figure | median (min-max) | ratio |" + (" MuJoCo |" if mujoco_us else ""))
    print("|---|---|---|" + ("---|" if mujoco_us else ""))
    for label, values in episodes.items():
        print("| %s, us per step | %s | %s" %
              (label, spread(values), ratios(statistics.median(values))))
    for label, _, unit in micro_figures:
        named = micros[label]
        if len(named) == 1:
            values = next(iter(named.values()))
            per_step = unit != "ms"
            shown = values if per_step else [v / 1e3 for v in values]
            print("| %s, %s | %s |%s" % (label, unit, spread(shown),
                                         " " + ratios(statistics.median(values)) if per_step
                                         else blank))
        else:  # one benchmark per mechanism: the range of their medians
            medians = sorted(statistics.median(v) / 1e3 for v in named.values())
            print("| %s, %s | %.1f-%.1f (median over them %.1f) |%s" %
                  (label, unit, medians[0], medians[-1], statistics.median(medians), blank))
    if sweeps:
        print("| 1000 random mechanisms, `ajar bench --jobs 2`, s | %s |%s" % (spread(sweeps), blank))


if __name__ == "__main__":
    main()
