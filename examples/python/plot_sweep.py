"""Runs a small sweep from Python and draws it with matplotlib: the joint law's time to open and
peak handle force on the default world's mechanisms over a grid of the exploration rate.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/plot_sweep.py [--out sweep.png]
"""
import argparse
import pathlib
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import ajar  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]

SUITE = """name: python-kappa
groups:
  - name: kappa
    world: {world}
    mechanisms: all
    controllers: [joint]
    grid:
      joint.kappa_d_N_per_s: [100, 200, 400]
    seeds: 3
    perturb: {{mass: 0.2, friction: 0.2}}
"""


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", default="python-kappa.png")
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        suite = pathlib.Path(folder) / "python-kappa.yaml"
        suite.write_text(SUITE.format(world=ROOT / "worlds" / "default.yaml"))
        lines = ajar.bench(suite, jobs=args.jobs, out=pathlib.Path(folder) / "sweep.jsonl")
        rows = ajar.summary([pathlib.Path(folder) / "sweep.jsonl"])
    print("%d episodes, %d opened" % (len(lines), sum(l["success"] for l in lines)))
    for r in rows:
        print("  %-14s %-34s %d/%d" % (r["mechanism"], r["overrides"], r["successes"], r["n"]))

    fig, (ax_time, ax_force) = plt.subplots(1, 2, figsize=(10, 4))
    for mechanism in sorted({l["mechanism"] for l in lines}):
        ours = [l for l in lines if l["mechanism"] == mechanism and l["success"]]
        kappa = [l["overrides"]["joint.kappa_d_N_per_s"] for l in ours]
        ax_time.scatter(kappa, [l["time_s"] for l in ours], label=mechanism)
        ax_force.scatter(kappa, [l["peak_force_N"] for l in ours], label=mechanism)
    for ax, what in ((ax_time, "time to open, s"), (ax_force, "peak handle force, N")):
        ax.set_xlabel("joint.kappa_d_N_per_s")
        ax.set_ylabel(what)
        ax.grid(True, alpha=0.3)
    ax_time.legend()
    fig.suptitle("The joint law over its exploration rate (worlds/default.yaml, 3 seeds)")
    fig.tight_layout()
    fig.savefig(args.out, dpi=100)
    print("wrote", args.out)


if __name__ == "__main__":
    main()
