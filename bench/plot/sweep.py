"""The figures of `ajar plot sweep` (bench/plot_sweep.h): a sweep's success and estimate error over
its grid axes, a PNG per group, from the two CSVs the command wrote.

    python3 bench/plot/sweep.py CELLS.csv EPISODES.csv GROUP OUT.png [GROUP OUT.png ...]

A group with one axis: lines over it; two axes: heat maps; none: each episode against the
mechanism's values as it ran (handle radius, friction, spring stiffness, mass).
"""
import math
import sys

import ajar_plot

LOG_SPAN = 20        # an axis whose positive values span more than this factor is drawn log
MIN_DEG = 1e-2       # the error axes are logarithmic: smaller errors are drawn at this
SCATTER_X = (("handle_radius_m", "handle radius (m; 0: a slide)"),
             ("friction", "Coulomb friction (N m or N)"),
             ("spring_stiffness", "spring stiffness (N m/rad or N/m)"),
             ("mass_kg", "moving mass (kg)"))


def group_meta(meta, name):
    """(axes, fixed) of the '# group <name>: axes=a,b; fixed=p=v ...' line."""
    text = meta.get(f"group {name}", "")
    parts = dict(part.strip().split("=", 1) for part in text.split(";") if "=" in part)
    axes = [a for a in parts.get("axes", "").split(",") if a]
    fixed = parts.get("fixed", "").split()
    return axes, fixed


def numeric(values):
    """The values as floats, or None if one is not a number (a categorical axis)."""
    try:
        return [float(v) for v in values]
    except ValueError:
        return None


def axis_positions(values):
    """(positions, tick labels, log) of an axis's distinct values in their order: numbers at their
    value (log when all are positive and span more than LOG_SPAN), anything else evenly spaced."""
    distinct = sorted(set(values), key=lambda v: (numeric([v]) is None, numeric([v]) or [0], v))
    numbers = numeric(distinct)
    if numbers is None:
        return {v: i for i, v in enumerate(distinct)}, distinct, False
    log = min(numbers) > 0 and max(numbers) / min(numbers) > LOG_SPAN
    return {v: float(v) for v in distinct}, distinct, log


def title(name, axes, fixed, rows):
    n = sum(int(r["n"]) for r in rows)
    ok = sum(int(r["successes"]) for r in rows)
    extra = f"; fixed {' '.join(fixed)}" if fixed else ""
    return f"group '{name}': {ok} of {n} episodes opened{extra}"


def line_figure(plt, np, name, axes, fixed, rows, png):
    axis = axes[0]
    pos, ticks, log = axis_positions([r["value_1"] for r in rows])
    fig, (ax_rate, ax_error, ax_force) = plt.subplots(3, 1, figsize=(9, 10), sharex=True)
    labels = list(dict.fromkeys(r["label"] for r in rows))
    for label in labels:
        cells = sorted((r for r in rows if r["label"] == label), key=lambda r: pos[r["value_1"]])
        x = np.array([pos[r["value_1"]] for r in cells])
        rate = np.array([float(r["success_rate"]) for r in cells])
        low = np.array([float(r["ci95_low"]) for r in cells])
        high = np.array([float(r["ci95_high"]) for r in cells])
        line, = ax_rate.plot(x, rate, "o-", label=label)
        ax_rate.fill_between(x, low, high, color=line.get_color(), alpha=0.15, linewidth=0)
        error = np.array([ajar_plot.number(r["median_max_estimate_error_deg"]) for r in cells])
        ax_error.plot(x, np.maximum(error, MIN_DEG), "o-", color=line.get_color())
        force = np.array([ajar_plot.number(r["median_peak_force_N"]) for r in cells])
        ax_force.plot(x, force, "o-", color=line.get_color())
    ax_rate.set_ylabel("success rate\n(band: 95 % Wilson interval)")
    ax_rate.set_ylim(-0.05, 1.05)
    ax_rate.legend(fontsize="small", loc="best")
    ax_error.set_yscale("log")
    ax_error.set_ylabel("median largest estimate\nerror after 2 cm (deg)")
    ax_force.set_ylabel("median peak\nhandle force (N)")
    ax_force.set_xlabel(axis)
    if log:
        ax_force.set_xscale("log")
    ax_force.set_xticks([pos[t] for t in ticks])
    ax_force.set_xticklabels(ticks)
    ax_force.minorticks_off()
    for ax in (ax_rate, ax_error, ax_force):
        ax.grid(True, alpha=0.3)
    fig.suptitle(title(name, axes, fixed, rows))
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def heat_figure(plt, np, name, axes, fixed, rows, png):
    import matplotlib.colors as colors
    labels = list(dict.fromkeys(r["label"] for r in rows))
    _, x_ticks, _ = axis_positions([r["value_1"] for r in rows])
    _, y_ticks, _ = axis_positions([r["value_2"] for r in rows])
    fig, grid = plt.subplots(len(labels), 2, figsize=(11, 3.2 * len(labels) + 0.8), squeeze=False)
    for i, label in enumerate(labels):
        rate = np.full((len(y_ticks), len(x_ticks)), np.nan)
        error = np.full_like(rate, np.nan)
        text = {}
        for r in rows:
            if r["label"] != label:
                continue
            cell = (y_ticks.index(r["value_2"]), x_ticks.index(r["value_1"]))
            rate[cell] = float(r["success_rate"])
            error[cell] = max(ajar_plot.number(r["median_max_estimate_error_deg"]), MIN_DEG)
            text[cell] = f"{r['successes']}/{r['n']}"
        ax_rate, ax_error = grid[i]
        image = ax_rate.imshow(rate, origin="lower", cmap="RdYlGn", vmin=0, vmax=1, aspect="auto")
        fig.colorbar(image, ax=ax_rate, label="success rate")
        for (y, x), t in text.items():
            ax_rate.text(x, y, t, ha="center", va="center", fontsize="small")
        finite = error[np.isfinite(error)]
        norm = colors.LogNorm(vmin=max(finite.min(), MIN_DEG), vmax=max(finite.max(), 2 * MIN_DEG)) \
            if finite.size else None
        image = ax_error.imshow(error, origin="lower", cmap="viridis", norm=norm, aspect="auto")
        fig.colorbar(image, ax=ax_error, label="median largest estimate error (deg)")
        for ax, what in ((ax_rate, "success"), (ax_error, "estimate error")):
            ax.set_xticks(range(len(x_ticks)))
            ax.set_xticklabels(x_ticks)
            ax.set_yticks(range(len(y_ticks)))
            ax.set_yticklabels(y_ticks)
            ax.set_xlabel(axes[0])
            ax.set_ylabel(axes[1])
            ax.set_title(f"{label}: {what}", fontsize="medium")
    fig.suptitle(title(name, axes, fixed, rows))
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


TYPE_COLOURS = {"revolute": "tab:blue", "prismatic": "tab:orange", "continuous": "tab:purple"}


def scatter_figure(plt, np, name, axes, fixed, rows, episodes, png):
    """Each episode's largest estimate error against its mechanism's values, a colour per joint
    type (their units differ: N m against N), opened as dots and failed as red crosses."""
    fig, grid = plt.subplots(2, 2, figsize=(11, 8))
    types = list(dict.fromkeys(e["mechanism_type"] or "?" for e in episodes))
    for ax, (key, xlabel) in zip(grid.flat, SCATTER_X):
        for kind in types:
            for opened in (True, False):
                subset = [e for e in episodes if (e["mechanism_type"] or "?") == kind
                          and (e["success"] == "1") == opened
                          and not (key == "handle_radius_m" and kind == "prismatic")]
                points = [(ajar_plot.number(e[key]), ajar_plot.number(e["max_estimate_error_deg"]))
                          for e in subset]
                points = [(x, y) for x, y in points if not math.isnan(x) and not math.isnan(y)]
                if not points:
                    continue
                x, y = zip(*points)
                colour = TYPE_COLOURS.get(kind, "tab:gray")
                ax.scatter(x, np.maximum(y, MIN_DEG), s=18 if opened else 40,
                           marker="o" if opened else "x", color=colour if opened else "tab:red",
                           edgecolors="none" if opened else None,
                           label=f"{kind}, {'opened' if opened else 'failed'} ({len(points)})")
        ax.set_yscale("log")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("largest estimate error\nafter 2 cm (deg)")
        ax.grid(True, alpha=0.3)
        if ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize="x-small", loc="best")
    fig.suptitle(title(name, axes, fixed, rows) + "\n(each episode's mechanism as it ran; errors "
                 f"under {MIN_DEG} deg drawn at it)")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def main(argv):
    if len(argv) < 5 or (len(argv) - 3) % 2 != 0:
        sys.stderr.write(f"usage: {argv[0]} CELLS.csv EPISODES.csv GROUP OUT.png [GROUP OUT.png ...]"
                         "   (draws the CSVs of `ajar plot sweep`)\n")
        sys.exit(2)
    plt = ajar_plot.pyplot()
    import numpy as np
    meta, cells = ajar_plot.read_csv(argv[1])
    _, episodes = ajar_plot.read_csv(argv[2])
    for name, png in zip(argv[3::2], argv[4::2]):
        axes, fixed = group_meta(meta, name)
        rows = [r for r in cells if r["group"] == name]
        if len(axes) == 0:
            scatter_figure(plt, np, name, axes, fixed, rows,
                           [e for e in episodes if e["group"] == name], png)
        elif len(axes) == 1:
            line_figure(plt, np, name, axes, fixed, rows, png)
        else:
            heat_figure(plt, np, name, axes, fixed, rows, png)


if __name__ == "__main__":
    main(sys.argv)
