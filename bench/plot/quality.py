"""The figure of `ajar plot quality` (bench/plot_quality.h): eq. (9)'s F over the hand's
floor-plane position, as the paper's Figure 1, from the CSV the command wrote.

    python3 bench/plot/quality.py quality.csv quality.png
"""
import sys

import ajar_plot


def floats(text):
    return [float(v) for v in text.split()]


def main(argv):
    plt, np, meta, rows, png_path = ajar_plot.start(argv, "draws the CSV of `ajar plot quality`")
    xs = sorted({float(r["x_m"]) for r in rows})
    ys = sorted({float(r["y_m"]) for r in rows})
    F = np.full((len(ys), len(xs)), np.nan)
    for r in rows:
        F[ys.index(float(r["y_m"])), xs.index(float(r["x_m"]))] = ajar_plot.number(r["F"])
    hand = floats(meta["hand_start_W_m"])
    base = floats(meta["arm_base_W_m"])
    grad = floats(meta["grad_b_F"])
    F_start = float(meta["F_start"])

    fig, ax = plt.subplots(figsize=(8, 8))
    X, Y = np.meshgrid(xs, ys)
    unreachable = np.ma.masked_where(~np.isnan(F), np.ones_like(F))
    ax.pcolormesh(X, Y, unreachable, cmap="Greys", vmin=0, vmax=5, shading="nearest")
    ax.fill([], [], color=plt.get_cmap("Greys")(0.2), label="mapped, out of reach on this branch")
    masked = np.ma.masked_invalid(F)
    if masked.count() >= 4:
        filled = ax.contourf(X, Y, masked, levels=20, cmap="viridis")
        ax.contour(X, Y, masked, levels=filled.levels[::2], colors="k", linewidths=0.4, alpha=0.6)
        fig.colorbar(filled, ax=ax, fraction=0.046, pad=0.04,
                     label="F(q), eq. (9): 0 at mid-range, -1/8 with every joint at a limit")

    extent_x, extent_y = [xs[0], xs[-1], base[0]], [ys[0], ys[-1], base[1]]
    styles = {"platform": ("platform footprint", dict(color="k", lw=1.8)),
              "zone": ("critical zone", dict(color="tab:red", lw=1.4, ls="--"))}
    for key, value in meta.items():
        if not key.startswith("outline "):
            continue
        pts = floats(value)
        px, py = pts[0::2] + pts[0:1], pts[1::2] + pts[1:2]
        label, style = styles.get(key.split(" ", 1)[1], (key, {}))
        ax.plot(px, py, label=label, **style)
        extent_x += px
        extent_y += py

    ax.plot(hand[0], hand[1], marker="*", ms=16, color="tab:orange", mec="k",
            ls="none", label=f"hand at the start grasp, F = {F_start:.4f}")
    ax.plot(base[0], base[1], marker="s", ms=8, color="w", mec="k", ls="none", label="arm base")

    g = np.array(grad[:2])
    if np.linalg.norm(g) > 0:
        span = max(xs[-1] - xs[0], ys[-1] - ys[0])
        d = 0.2 * span * g / np.linalg.norm(g)
        moves = "moves the base" if meta.get("has_base") == "1" else "would move a base"
        arrow = dict(arrowstyle="-|>", color="tab:blue")
        ax.annotate("", xy=(base[0] + d[0], base[1] + d[1]), xytext=(base[0], base[1]),
                    arrowprops=dict(arrow, lw=2.2))
        ax.annotate("", xy=(hand[0] - d[0], hand[1] - d[1]), xytext=(hand[0], hand[1]),
                    arrowprops=dict(arrow, lw=1.6, ls="--"))
        ax.plot([], [], color="tab:blue", lw=2.2,
                label=f"grad_b F = ({g[0]:.4f}, {g[1]:.4f}) 1/m, at the arm base: where the base "
                      f"law {moves} (Sec. 2.3)")
        ax.plot([], [], color="tab:blue", lw=1.6, ls="--",
                label="-grad_b F, at the hand: that base step seen as a hand step relative to "
                      "the base\n(a base step +db with the hand held still moves it by -db: "
                      "uphill here)")
        extent_x += [base[0] + d[0]]
        extent_y += [base[1] + d[1]]

    ax.set_aspect("equal")
    ax.set_xlim(min(extent_x) - 0.05, max(extent_x) + 0.05)
    ax.set_ylim(min(extent_y) - 0.05, max(extent_y) + 0.05)
    ax.set_xlabel("hand x in W (m)")
    ax.set_ylabel("hand y in W (m)")
    ax.set_title(f"Eq. (9)'s F over the hand's floor-plane position (the paper's Fig. 1)\n"
                 f"{meta.get('robot', '')}, start grasp on '{meta.get('mechanism', '')}', "
                 f"hand at z = {hand[2]:.3f} m", fontsize=10)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), fontsize=8, frameon=False)
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
