"""What ajar's plot scripts share: the matplotlib import and the CSV reader.

The scripts are run by `ajar plot quality|trace|deadband` and `ajar tune-zone` (bench/plot_script.h)
and can be run by hand on a CSV those commands wrote: `python3 bench/plot/quality.py quality.csv
out.png`, `python3 bench/plot/trace.py trace.csv OUT_DIR PREFIX`.
"""
import csv
import math
import sys

# The exit status by which a script says that matplotlib cannot be imported (kept in step with
# kPlotScriptMissingMatplotlib, bench/plot_script.h).
MISSING_MATPLOTLIB = 3


def pyplot():
    """matplotlib.pyplot on the file-only Agg backend; exits MISSING_MATPLOTLIB without it."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as error:
        sys.stderr.write(f"{sys.argv[0]}: cannot import matplotlib ({error}) into "
                         f"{sys.executable}: install Debian's python3-matplotlib "
                         "(scripts/install-deps.sh)\n")
        sys.exit(MISSING_MATPLOTLIB)
    return plt


def number(text):
    """A CSV field as a float: nan for an empty field."""
    return float(text) if text.strip() else math.nan


def read_csv(path):
    """(meta, rows): the '# key: value' lines before the header row as a dict of strings, and every
    row after it as a dict of column name to its text."""
    meta = {}
    with open(path, newline="") as f:
        lines = f.read().splitlines()
    body = []
    for line in lines:
        if line.startswith("#"):
            key, _, value = line[1:].partition(":")
            meta[key.strip()] = value.strip()
        elif line.strip():
            body.append(line)
    return meta, list(csv.DictReader(body))


def column(np, rows, name):
    """One column of read_csv's rows as a float array (nan for an empty field)."""
    return np.array([number(r[name]) for r in rows])


def start(argv, what, usage="IN.csv OUT.png"):
    """The start every script makes: its arguments (`usage` names them, the CSV in first; exits 2
    with a usage line else), pyplot and numpy, and the CSV. Returns (plt, np, meta, rows) followed
    by the arguments after the CSV (by default the PNG's path)."""
    if len(argv) != 1 + len(usage.split()):
        sys.stderr.write(f"usage: {argv[0]} {usage}   ({what})\n")
        sys.exit(2)
    plt = pyplot()
    import numpy as np
    meta, rows = read_csv(argv[1])
    return (plt, np, meta, rows, *argv[2:])
