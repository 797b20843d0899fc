"""The figure of `ajar tune-zone` (bench/tune_zone.h): heat maps over the critical zone's margin and
its repelling field's gain of the success rate, the smallest arm-platform distance and the mean time
to open, from the CSV the command wrote. The recommended setting is framed.

    python3 bench/plot/tune_zone.py tune_zone.csv tune_zone.png
"""
import math
import sys

import ajar_plot

PANELS = [
    ("success_rate", "success rate", "RdYlGn", "{:.0%}"),
    ("min_arm_base_distance_m", "smallest arm-platform distance (m)", "viridis", "{:.3f}"),
    ("mean_time_to_open_s", "mean time to open (s), successful tasks", "viridis_r", "{:.2f}"),
]


def main(argv):
    plt, np, _, rows, png_path = ajar_plot.start(argv, "draws the CSV of `ajar tune-zone`")
    from matplotlib.patches import Rectangle
    margins = sorted({float(r["margin_m"]) for r in rows})
    gains = sorted({float(r["gain_m_per_s"]) for r in rows})

    fig, axes = plt.subplots(1, len(PANELS), figsize=(4.6 * len(PANELS), 4.4))
    for ax, (column, title, cmap, fmt) in zip(axes, PANELS):
        grid = np.full((len(gains), len(margins)), np.nan)
        for r in rows:
            grid[gains.index(float(r["gain_m_per_s"])), margins.index(float(r["margin_m"]))] = \
                ajar_plot.number(r[column])
        limits = dict(vmin=0, vmax=1) if column == "success_rate" else {}
        image = ax.imshow(np.ma.masked_invalid(grid), origin="lower", cmap=cmap, aspect="auto",
                          **limits)
        fig.colorbar(image, ax=ax, fraction=0.046, pad=0.04)
        for (i, j), value in np.ndenumerate(grid):
            ax.text(j, i, "-" if math.isnan(value) else fmt.format(value), ha="center",
                    va="center", fontsize=9, color="k",
                    bbox=dict(boxstyle="round,pad=0.15", fc="w", ec="none", alpha=0.6))
        for r in rows:
            if r["recommended"] == "1":
                j, i = margins.index(float(r["margin_m"])), gains.index(float(r["gain_m_per_s"]))
                ax.add_patch(Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, ec="k", lw=2.5))
        ax.set_xticks(range(len(margins)), [f"{m:g}" for m in margins])
        ax.set_yticks(range(len(gains)), [f"{g:g}" for g in gains])
        ax.set_xlabel("zone margin (m)")
        ax.set_ylabel("repelling gain (m/s)")
        ax.set_title(title, fontsize=10)
    tasks = rows[0]["tasks"] if rows else "0"
    chosen = [r for r in rows if r["recommended"] == "1"]
    verdict = (f"recommended (framed): margin {float(chosen[0]['margin_m']):g} m, gain "
               f"{float(chosen[0]['gain_m_per_s']):g} m/s" if chosen else "no setting qualifies")
    fig.suptitle(f"ajar tune-zone: {tasks} tasks per setting; {verdict}", fontsize=11)
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
