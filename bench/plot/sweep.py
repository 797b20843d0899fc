"""The figures of `ajar plot sweep` (bench/plot_sweep.h): a sweep's success and estimate error over
its grid axes, from the two CSVs the command wrote.

    python3 bench/plot/sweep.py CELLS.csv EPISODES.csv GROUP OUT.png grid|drawn FIRST:COUNT ...

`grid`: the group's figure for its labels FIRST .. FIRST+COUNT-1 (in the cells' order): one axis,
lines over it; two axes, heat maps; none, each episode against the mechanism's values as it ran
(handle radius, friction, spring stiffness, mass). `drawn`: each episode's outcome against its
random mechanism's drawn values, a colour per kind. Every figure is at most 4000 px a side: the
command splits a group's labels over several figures (kLabelsPerFigure).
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


DPI = 110
MAX_PX = 4000        # the largest side of any figure, pixels


def title(name, axes, fixed, rows, part=""):
    n = sum(int(r["n"]) for r in rows)
    ok = sum(int(r["successes"]) for r in rows)
    extra = f"; fixed {' '.join(fixed)}" if fixed else ""
    return f"group '{name}'{part}: {ok} of {n} episodes opened{extra}"


def save(fig, plt, png):
    """Writes the figure, at most MAX_PX a side (the figures are sized for it; this checks)."""
    width, height = fig.get_size_inches() * DPI
    assert max(width, height) <= MAX_PX, f"{png}: {width:.0f} x {height:.0f} px"
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.45 / fig.get_size_inches()[1]))  # room for the title
    fig.savefig(png, dpi=DPI)
    plt.close(fig)


def line_figure(plt, np, name, axes, fixed, rows, png, part=""):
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
    fig.suptitle(title(name, axes, fixed, rows, part))
    save(fig, plt, png)


def heat_figure(plt, np, name, axes, fixed, rows, png, part=""):
    """Per label a row of heat maps over the two axes: the success rate (cells: opened/episodes),
    the share of episodes whose peak force passed 110 % of the force limit (cells: over/episodes;
    lines without the limit: the median peak force instead), the median largest estimate error."""
    import matplotlib.colors as colors
    labels = list(dict.fromkeys(r["label"] for r in rows))
    _, x_ticks, _ = axis_positions([r["value_1"] for r in rows])
    _, y_ticks, _ = axis_positions([r["value_2"] for r in rows])
    limited = any(int(r.get("limited") or 0) > 0 for r in rows)
    fig, grid = plt.subplots(len(labels), 3, figsize=(16, 3.2 * len(labels) + 0.8), squeeze=False)
    for i, label in enumerate(labels):
        rate = np.full((len(y_ticks), len(x_ticks)), np.nan)
        force = np.full_like(rate, np.nan)
        error = np.full_like(rate, np.nan)
        text, force_text = {}, {}
        for r in rows:
            if r["label"] != label:
                continue
            cell = (y_ticks.index(r["value_2"]), x_ticks.index(r["value_1"]))
            rate[cell] = float(r["success_rate"])
            error[cell] = max(ajar_plot.number(r["median_max_estimate_error_deg"]), MIN_DEG)
            text[cell] = f"{r['successes']}/{r['n']}"
            if limited and int(r["limited"]) > 0:
                force[cell] = int(r["over_limit"]) / int(r["limited"])
                force_text[cell] = f"{r['over_limit']}/{r['limited']}"
            elif not limited:
                force[cell] = ajar_plot.number(r["median_peak_force_N"])
                force_text[cell] = f"{force[cell]:.0f} N"
        ax_rate, ax_force, ax_error = grid[i]
        image = ax_rate.imshow(rate, origin="lower", cmap="RdYlGn", vmin=0, vmax=1, aspect="auto")
        fig.colorbar(image, ax=ax_rate, label="success rate")
        for (y, x), t in text.items():
            ax_rate.text(x, y, t, ha="center", va="center", fontsize="small")
        if limited:
            image = ax_force.imshow(force, origin="lower", cmap="Reds", vmin=0, vmax=1,
                                    aspect="auto")
            fig.colorbar(image, ax=ax_force, label="share with peak > 1.1 force limit")
        else:
            image = ax_force.imshow(force, origin="lower", cmap="Reds", aspect="auto")
            fig.colorbar(image, ax=ax_force, label="median peak handle force (N)")
        for (y, x), t in force_text.items():
            ax_force.text(x, y, t, ha="center", va="center", fontsize="small")
        finite = error[np.isfinite(error)]
        norm = colors.LogNorm(vmin=max(finite.min(), MIN_DEG), vmax=max(finite.max(), 2 * MIN_DEG)) \
            if finite.size else None
        image = ax_error.imshow(error, origin="lower", cmap="viridis", norm=norm, aspect="auto")
        fig.colorbar(image, ax=ax_error, label="median largest estimate error (deg)")
        for ax, what in ((ax_rate, "success"),
                         (ax_force, "force limit passed" if limited else "peak force"),
                         (ax_error, "estimate error")):
            ax.set_xticks(range(len(x_ticks)))
            ax.set_xticklabels(x_ticks)
            ax.set_yticks(range(len(y_ticks)))
            ax.set_yticklabels(y_ticks)
            ax.set_xlabel(axes[0])
            ax.set_ylabel(axes[1])
            ax.set_title(f"{label}: {what}", fontsize="medium")
    fig.suptitle(title(name, axes, fixed, rows, part))
    save(fig, plt, png)


TYPE_COLOURS = {"revolute": "tab:blue", "prismatic": "tab:orange", "continuous": "tab:purple"}


def scatter_figure(plt, np, name, axes, fixed, rows, episodes, png):
    """Each episode's largest estimate error against its mechanism's values, a colour per joint
    type (their units differ: N m against N), opened as dots and failed as red crosses."""
    fig, grid = plt.subplots(2, 2, figsize=(11, 8))
    # A colour per kind where the mechanisms are random ones, else per joint type.
    by_kind = any(e.get("kind") for e in episodes)
    kind_of = (lambda e: e["kind"] or "?") if by_kind else (lambda e: e["mechanism_type"] or "?")
    types = list(dict.fromkeys(kind_of(e) for e in episodes))
    for ax, (key, xlabel) in zip(grid.flat, SCATTER_X):
        for kind in types:
            for opened in (True, False):
                subset = [e for e in episodes if kind_of(e) == kind
                          and (e["success"] == "1") == opened
                          and not (key == "handle_radius_m"
                                   and e["mechanism_type"] == "prismatic")]
                points = [(ajar_plot.number(e[key]), ajar_plot.number(e["max_estimate_error_deg"]))
                          for e in subset]
                points = [(x, y) for x, y in points if not math.isnan(x) and not math.isnan(y)]
                if not points:
                    continue
                x, y = zip(*points)
                colour = (KIND_COLOURS if by_kind else TYPE_COLOURS).get(kind, "tab:gray")
                ax.scatter(x, np.maximum(y, MIN_DEG), s=12 if opened else 40,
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
    save(fig, plt, png)


KIND_COLOURS = {"side-door": "tab:blue", "flap-door": "tab:cyan", "drawer": "tab:orange",
                "sash": "tab:brown", "crank": "tab:purple"}
DRAWN_X = (("handle_radius_m", "handle radius (m; slides: 0)"),
           ("mass_kg", "moving mass as it ran (kg)"),
           ("friction", "Coulomb friction as it ran (N m or N)"),
           ("required_force_N", "static handle force needed (N)"))


def drawn_figure(plt, np, name, axes, fixed, rows, episodes, png):
    """Each episode's outcome against its random mechanism's drawn values: the peak handle force
    over the force limit (top) and the largest estimate error (bottom), a colour per kind, opened
    as dots and failed as red crosses; every grid setting pooled."""
    fig, grid = plt.subplots(2, len(DRAWN_X), figsize=(4.2 * len(DRAWN_X), 8.5), squeeze=False)
    kinds = [k for k in KIND_COLOURS if any(e["kind"] == k for e in episodes)]
    kinds += sorted({e["kind"] for e in episodes if e["kind"] and e["kind"] not in KIND_COLOURS})
    for column, (key, xlabel) in enumerate(DRAWN_X):
        for row, outcome in enumerate(("force", "error")):
            ax = grid[row][column]
            for kind in kinds:
                for opened in (True, False):
                    points = []
                    for e in episodes:
                        if e["kind"] != kind or (e["success"] == "1") != opened:
                            continue
                        if key == "handle_radius_m" and kind in ("drawer", "sash"):
                            continue
                        x = ajar_plot.number(e[key])
                        if outcome == "force":
                            limit = ajar_plot.number(e["force_limit_N"])
                            y = ajar_plot.number(e["peak_force_N"]) / limit if limit > 0 else math.nan
                        else:
                            y = max(ajar_plot.number(e["max_estimate_error_deg"]), MIN_DEG)
                        if not math.isnan(x) and not math.isnan(y):
                            points.append((x, y))
                    if not points:
                        continue
                    x, y = zip(*points)
                    ax.scatter(x, y, s=10 if opened else 30, marker="o" if opened else "x",
                               color=KIND_COLOURS.get(kind, "tab:gray") if opened else "tab:red",
                               alpha=0.6 if opened else 0.9, linewidths=0 if opened else 1.2,
                               label=f"{kind}, {'opened' if opened else 'failed'} ({len(points)})")
            if outcome == "force":
                ax.axhline(1.0, color="k", linewidth=0.8, linestyle="--")
                ax.set_ylabel("peak handle force / force limit")
            else:
                ax.set_yscale("log")
                ax.set_ylabel("largest estimate error\nafter 2 cm (deg)")
            ax.set_xlabel(xlabel)
            ax.grid(True, alpha=0.3)
    handles, labels = grid[0][0].get_legend_handles_labels()
    for ax in grid.flat:  # the panel with the most entries holds the legend
        h, l = ax.get_legend_handles_labels()
        if len(h) > len(handles):
            handles, labels = h, l
    if handles:
        fig.legend(handles, labels, loc="lower center", ncol=min(5, len(handles)),
                   fontsize="small")
    n = len(episodes)
    ok = sum(e["success"] == "1" for e in episodes)
    fig.suptitle(f"group '{name}': {ok} of {n} episodes opened, against the random mechanisms' "
                 "drawn values (every setting pooled; dashed: the force limit)")
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    width, height = fig.get_size_inches() * DPI
    assert max(width, height) <= MAX_PX, f"{png}: {width:.0f} x {height:.0f} px"
    fig.savefig(png, dpi=DPI)
    plt.close(fig)


def main(argv):
    if len(argv) < 7 or (len(argv) - 3) % 4 != 0:
        sys.stderr.write(f"usage: {argv[0]} CELLS.csv EPISODES.csv GROUP OUT.png grid|drawn "
                         "FIRST:COUNT ...   (draws the CSVs of `ajar plot sweep`)\n")
        sys.exit(2)
    plt = ajar_plot.pyplot()
    import numpy as np
    meta, cells = ajar_plot.read_csv(argv[1])
    _, episodes = ajar_plot.read_csv(argv[2])
    figures = argv[3:]
    for name, png, what, labels in zip(figures[0::4], figures[1::4], figures[2::4], figures[3::4]):
        axes, fixed = group_meta(meta, name)
        rows = [r for r in cells if r["group"] == name]
        group_episodes = [e for e in episodes if e["group"] == name]
        if what == "drawn":
            drawn_figure(plt, np, name, axes, fixed, rows, group_episodes, png)
            continue
        if len(axes) == 0:
            scatter_figure(plt, np, name, axes, fixed, rows, group_episodes, png)
            continue
        first, count = (int(v) for v in labels.split(":"))
        names = list(dict.fromkeys(r["label"] for r in rows))
        chosen = set(names[first:first + count])
        part = "" if count >= len(names) else \
            f" ({first + 1}-{first + count} of {len(names)})"
        rows = [r for r in rows if r["label"] in chosen]
        if len(axes) == 1:
            line_figure(plt, np, name, axes, fixed, rows, png, part)
        else:
            heat_figure(plt, np, name, axes, fixed, rows, png, part)


if __name__ == "__main__":
    main(sys.argv)
