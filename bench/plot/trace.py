"""The figures of `ajar plot trace` (bench/plot_trace.h): one episode from the trace of
`ajar run --trace` (ajar/sim/trace_writer.h), as four PNGs OUT_DIR/PREFIX_<figure>.png.

    python3 bench/plot/trace.py trace.csv OUT_DIR PREFIX
"""
import math
import os
import sys

import ajar_plot

# The figures, in the order `ajar plot trace` lists them (kept in step with kFigures there).
FIGURES = ("opening", "force", "estimate", "top_view")
ESTIMATE_TRAVEL_M = 0.02  # max_estimate_error_deg counts from this much handle travel (episode.h)
ARROWS = 20               # about this many arrows along the path in the top view


def vectors(np, rows, name):
    """The (steps x 3) array of the columns name_x, name_y, name_z."""
    return np.stack([ajar_plot.column(np, rows, f"{name}_{axis}") for axis in "xyz"], axis=1)


def angle_deg(np, a, b):
    """Per row, the angle between the unit vectors a and b (steps x 3), deg."""
    return np.degrees(np.arccos(np.clip(np.sum(a * b, axis=1), -1.0, 1.0)))


def title(meta, what):
    who = meta.get("mechanism", "?")
    if "controller" in meta:
        who += f", {meta['controller']} controller"
    return f"{what}: '{who}'"


def shade(ax, np, t, where, **style):
    """Shades the time spans where `where` holds, over the axes' full height."""
    if np.any(where):
        ax.fill_between(t, 0, 1, where=where, step="mid", transform=ax.get_xaxis_transform(),
                        lw=0, **style)


def draw_opening(plt, np, meta, t, opening):
    fig, ax = plt.subplots(figsize=(8, 4.5))
    unit = meta.get("opening_unit")
    scale, label = {"rad": (180 / math.pi, "opening (deg)"), "m": (1.0, "opening (m)")}.get(
        unit, (1.0, "opening (rad or m: the trace does not say which)"))
    ax.plot(t, opening * scale, color="tab:blue", label="opening")
    if "target" in meta:
        ax.axhline(float(meta["target"]) * scale, color="k", ls="--", lw=1, label="target")
    ax.set_xlabel("time (s)")
    ax.set_ylabel(label)
    ax.set_title(title(meta, "Opening over time"), fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def draw_force(plt, np, meta, rows, t, f, tangent):
    along = np.sum(f * tangent, axis=1)
    across = np.linalg.norm(f - along[:, None] * tangent, axis=1)
    fig, ax = plt.subplots(figsize=(8, 4.5))
    ax.plot(t, np.linalg.norm(f, axis=1), color="0.7", lw=1, label="|f|, the true handle force")
    ax.plot(t, along, color="tab:green", label="along the true motion, f . t (signed)")
    ax.plot(t, across, color="tab:red", label="across it, |f - (f . t) t|")
    if "f_hat_WE_N_x" in rows[0]:
        believed = np.linalg.norm(vectors(np, rows, "f_hat_WE_N"), axis=1)
        ax.plot(t, believed, color="tab:purple", lw=0.8, ls=":",
                label="|f_hat|, the force the controller believes it applies")
    if "force_limit_N" in meta:
        ax.axhline(float(meta["force_limit_N"]), color="k", ls="--", lw=1,
                   label=f"force limit {float(meta['force_limit_N']):g} N (on |f_hat|)")
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("force (N)")
    ax.set_title(title(meta, "Handle force along and across the true motion"), fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def draw_estimate(plt, np, meta, rows, t, tangent, d_hat, travel):
    error = angle_deg(np, d_hat, tangent)
    fig, ax = plt.subplots(figsize=(8, 4.5))
    if "estimate_valid" in rows[0]:
        shade(ax, np, t, ajar_plot.column(np, rows, "estimate_valid") < 0.5, color="0.85",
              label="inside the dead-band: the estimate is held (Sec. 2.1)")
    if "searching" in rows[0]:
        shade(ax, np, t, ajar_plot.column(np, rows, "searching") > 0.5, color="tab:orange",
              alpha=0.15, label="start-up search sweeping")
    ax.plot(t, angle_deg(np, vectors(np, rows, "explore_W"), tangent), color="tab:gray", lw=0.8,
            alpha=0.7, label="angle(exploration direction, t)")
    ax.plot(t, error, color="tab:blue", label="angle(d_hat, t), the estimate error")
    counted = travel >= ESTIMATE_TRAVEL_M
    if np.any(counted):
        t0 = t[np.argmax(counted)]
        ax.axvline(t0, color="k", ls="--", lw=1,
                   label=f"{100 * ESTIMATE_TRAVEL_M:g} cm of handle travel; after it at most "
                         f"{np.max(error[counted]):.2f} deg")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("angle to the true tangent t (deg)")
    ax.set_ylim(bottom=0)
    ax.set_title(title(meta, "Estimate error"), fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return fig


def draw_top_view(plt, np, meta, rows, p, tangent, d_hat):
    fig, ax = plt.subplots(figsize=(7.5, 7.5))
    base = np.stack([ajar_plot.column(np, rows, "base_x_m"),
                     ajar_plot.column(np, rows, "base_y_m")], axis=1)
    mobile = meta.get("has_base") == "1" or bool(np.any(base != 0))
    points = np.concatenate([p[:, :2], base]) if mobile else p[:, :2]
    extent = max(float(np.max(np.ptp(points, axis=0))), 0.1)
    length = 0.12 * extent
    every = max(1, len(p) // ARROWS)
    at = slice(0, len(p), every)
    arrow = dict(angles="xy", scale_units="xy", scale=1 / length)
    ax.plot(p[:, 0], p[:, 1], color="k", lw=1.2, zorder=1, label="handle path")
    ax.quiver(p[at, 0], p[at, 1], tangent[at, 0], tangent[at, 1], color="tab:green", alpha=0.3,
              width=0.008, zorder=2, label=f"true tangent t (every {every} samples)", **arrow)
    ax.quiver(p[at, 0], p[at, 1], d_hat[at, 0], d_hat[at, 1], color="tab:blue", width=0.004,
              zorder=3, label="estimate d_hat", **arrow)
    ax.plot(p[0, 0], p[0, 1], "o", color="k", ms=6, label="handle at the start")
    if mobile:
        ax.plot(base[:, 0], base[:, 1], color="tab:red", lw=1.5, label="platform path")
        ax.plot(base[0, 0], base[0, 1], "s", color="tab:red", ms=6, label="platform at the start")
    vertical = float(np.ptp(p[:, 2])) > float(np.max(np.ptp(p[:, :2], axis=0)))
    ax.set_aspect("equal")
    ax.margins(0.1)
    ax.set_xlabel("x in W (m)")
    ax.set_ylabel("y in W (m)")
    note = "\n(the handle moves mostly vertically: the arrows are their x-y parts)" if vertical else ""
    ax.set_title(title(meta, "Top view of the handle path") + note, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    return fig


def main(argv):
    plt, np, meta, rows, out_dir, prefix = ajar_plot.start(
        argv, "draws the trace of `ajar run --trace`", usage="TRACE.csv OUT_DIR PREFIX")
    if not rows:
        sys.stderr.write(f"{argv[0]}: {argv[1]} has no rows\n")
        return 1
    t = ajar_plot.column(np, rows, "time_s")
    opening = ajar_plot.column(np, rows, "opening")
    f = vectors(np, rows, "f_WH_N")
    tangent = vectors(np, rows, "tangent_W")
    p = vectors(np, rows, "p_WH_m")
    d_hat = vectors(np, rows, "d_hat_W")
    travel = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(p, axis=0), axis=1))])
    figures = {
        "opening": draw_opening(plt, np, meta, t, opening),
        "force": draw_force(plt, np, meta, rows, t, f, tangent),
        "estimate": draw_estimate(plt, np, meta, rows, t, tangent, d_hat, travel),
        "top_view": draw_top_view(plt, np, meta, rows, p, tangent, d_hat),
    }
    for name in FIGURES:
        figures[name].tight_layout()
        figures[name].savefig(os.path.join(out_dir, f"{prefix}_{name}.png"), dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
