"""The figure of `ajar tune-zone` (bench/tune_zone.h), from the CSV the command wrote: heat maps over
the first two axes of the settings (by default the zone's margin and its field's gain) of the success
rate, the share of episodes with the arm in the zone, the 5th percentile of the arm-platform
distance and the median time to open, and the Pareto front of that clearance against the time. The
recommended setting is framed (heat maps) and starred (front). With one axis the heat maps are one
column; with more than two the heat maps are left out (the front shows every setting).

    python3 bench/plot/tune_zone.py tune_zone.csv tune_zone.png
"""
import math
import sys

import ajar_plot

PANELS = [
    ("success_rate", "opened", "RdYlGn", "{:.0%}", (0, 1)),
    ("entered_share", "arm in the zone", "RdYlGn_r", "{:.1%}", (0, None)),
    ("p5_arm_base_distance_m", "arm-platform distance, 5th pct (m)", "viridis", "{:.3f}", None),
    ("median_time_to_open_s", "median time to open (s)", "viridis_r", "{:.2f}", None),
]


def main(argv):
    plt, np, meta, rows, png_path = ajar_plot.start(argv, "draws the CSV of `ajar tune-zone`")
    from matplotlib.patches import Rectangle
    axes_paths = [a for a in meta.get("axes", "").split(",") if a]
    heat = 1 <= len(axes_paths) <= 2
    panels = len(PANELS) + 1 if heat else 1
    fig, axes = plt.subplots(1, panels, figsize=(4.4 * panels, 4.4), squeeze=False)
    axes = axes[0]
    chosen = [r for r in rows if r["recommended"] == "1"]

    if heat:
        xs_path = axes_paths[0]
        ys_path = axes_paths[1] if len(axes_paths) == 2 else None
        xs = list(dict.fromkeys(r[xs_path] for r in rows))
        ys = list(dict.fromkeys(r[ys_path] for r in rows)) if ys_path else [""]
        for ax, (column, title, cmap, fmt, limits) in zip(axes, PANELS):
            grid = np.full((len(ys), len(xs)), np.nan)
            for r in rows:
                grid[ys.index(r[ys_path]) if ys_path else 0, xs.index(r[xs_path])] = \
                    ajar_plot.number(r[column])
            vmin, vmax = limits if limits else (None, None)
            if column == "entered_share":
                vmax = max(0.05, np.nanmax(grid) if np.isfinite(grid).any() else 0.05)
            image = ax.imshow(np.ma.masked_invalid(grid), origin="lower", cmap=cmap,
                              aspect="auto", vmin=vmin, vmax=vmax)
            fig.colorbar(image, ax=ax, fraction=0.046, pad=0.04)
            for (i, j), value in np.ndenumerate(grid):
                ax.text(j, i, "-" if math.isnan(value) else fmt.format(value), ha="center",
                        va="center", fontsize=9, color="k",
                        bbox=dict(boxstyle="round,pad=0.15", fc="w", ec="none", alpha=0.6))
            for r in chosen:
                j = xs.index(r[xs_path])
                i = ys.index(r[ys_path]) if ys_path else 0
                ax.add_patch(Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, ec="k", lw=2.5))
            ax.set_xticks(range(len(xs)), xs)
            ax.set_yticks(range(len(ys)), ys)
            ax.set_xlabel(xs_path, fontsize=8)
            ax.set_ylabel(ys_path or "", fontsize=8)
            ax.set_title(title, fontsize=10)

    ax = axes[-1]
    time = ajar_plot.column(np, rows, "median_time_to_open_s")
    clearance = ajar_plot.column(np, rows, "p5_arm_base_distance_m")
    front = np.array([r["pareto"] == "1" for r in rows])
    ax.scatter(time[~front], clearance[~front], c="0.6", label="dominated")
    order = np.argsort(time[front])
    ax.plot(time[front][order], clearance[front][order], "o-", c="C0", label="Pareto front")
    for r, t, c in zip(rows, time, clearance):
        if math.isfinite(t):
            ax.annotate(r["setting"], (t, c), textcoords="offset points", xytext=(4, 4),
                        fontsize=8)
    for r in chosen:
        ax.scatter([float(r["median_time_to_open_s"])], [float(r["p5_arm_base_distance_m"])],
                   marker="*", s=250, c="C3", zorder=5, label="recommended")
    ax.set_xlabel("median time to open (s)")
    ax.set_ylabel("arm-platform distance, 5th percentile (m)")
    ax.set_title("clearance against time (setting numbers as in the CSV)", fontsize=10)
    ax.legend(fontsize=8)

    episodes = rows[0]["episodes"] if rows else "0"
    if chosen:
        values = ", ".join(f"{p}={chosen[0][p]}" for p in axes_paths)
        verdict = f"recommended (framed, starred): setting {chosen[0]['setting']}, {values}"
    else:
        verdict = "no setting qualifies"
    fig.suptitle(f"ajar tune-zone: {episodes} episodes per setting; {verdict}", fontsize=11)
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
