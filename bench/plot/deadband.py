"""The figure of `ajar plot deadband` (bench/plot_deadband.h): the same episode with and without the
estimator's dead-band (Sec. 2.1) under noisy velocities: the estimate error, whether the estimate
was measured, and the filtered hand speed against the dead-band, from the CSV the command wrote.

    python3 bench/plot/deadband.py deadband.csv deadband.png
"""
import math
import sys

import ajar_plot

RUNS = (("deadband", "tab:blue"), ("no_deadband", "tab:red"))
MIN_DEG = 1e-2      # the error axis is logarithmic: smaller errors are drawn at this
MIN_MM_PER_S = 1e-3  # likewise the speed axis


def run_meta(meta, name):
    """The 'run <name>: key=value ...' line as a dict of strings."""
    return dict(item.split("=", 1) for item in meta.get(f"run {name}", "").split())


def label(meta, name):
    info = run_meta(meta, name)
    band = 1000 * float(info.get("deadband_m_per_s", "nan"))
    steps = max(int(info.get("steps", "0")), 1)
    valid = int(info.get("valid_steps", "0")) / steps
    outcome = "opened" if info.get("success") == "1" else f"did not open ({info.get('reason', '?')})"
    if math.isnan(float(info.get("time_to_2cm_s", "nan"))):
        error = "the handle never travelled 2 cm"
    else:
        error = f"error after 2 cm at most {float(info['max_error_after_2cm_deg']):.2f} deg"
    return (f"dead-band {band:g} mm/s: {outcome} in {float(info.get('time_s', 'nan')):.2f} s, "
            f"valid {valid:.0%}, {error}")


def main(argv):
    plt, np, meta, rows, png_path = ajar_plot.start(argv, "draws the CSV of `ajar plot deadband`")
    fig, (ax_error, ax_valid, ax_speed) = plt.subplots(
        3, 1, figsize=(9, 9), sharex=True, gridspec_kw=dict(height_ratios=[3, 1, 3]))
    deadband_mm_per_s = 1000 * float(meta.get("deadband_m_per_s", "nan"))
    for i, (name, color) in enumerate(RUNS):
        mine = [r for r in rows if r["run"] == name]
        if not mine:
            continue
        t = ajar_plot.column(np, mine, "time_s")
        error = ajar_plot.column(np, mine, "error_deg")
        valid = ajar_plot.column(np, mine, "estimate_valid") > 0.5
        travel = ajar_plot.column(np, mine, "travel_m")
        speed = 1000 * ajar_plot.column(np, mine, "speed_m_per_s")
        ax_error.plot(t, np.maximum(error, MIN_DEG), color=color, lw=1, label=label(meta, name))
        if np.any(travel >= 0.02):
            ax_error.axvline(t[np.argmax(travel >= 0.02)], color=color, ls="--", lw=0.8)
        ax_valid.fill_between(t, i, i + 0.8, where=valid, step="mid", color=color, lw=0)
        ax_speed.plot(t, np.maximum(speed, MIN_MM_PER_S), color=color, lw=1.6,
                      label=f"filtered hand speed the controller saw ({name.replace('_', ' ')})")
        if name == "deadband":
            true_speed = 1000 * ajar_plot.column(np, mine, "true_speed_m_per_s")
            noise = 1000 * ajar_plot.column(np, mine, "noise_m_per_s")
            ax_speed.plot(t, np.maximum(true_speed, MIN_MM_PER_S), color="k", lw=0.8, ls="--",
                          label="the same filter on the true velocities (dead-band run)")
            ax_speed.plot(t, np.maximum(noise, MIN_MM_PER_S), color="tab:gray", lw=0.6,
                          alpha=0.8, label="|filtered seen - filtered true|: the noise left")
    ax_error.set_yscale("log")
    ax_error.set_ylabel(f"angle(d_hat, true tangent) (deg)\n(0 is drawn at {MIN_DEG:g})")
    ax_error.plot([], [], color="k", ls="--", lw=0.8, label="2 cm of handle travel (per run)")
    ax_error.grid(alpha=0.3, which="both")
    ax_error.legend(fontsize=7, loc="best")
    ax_valid.set_yticks([0.4, 1.4])
    ax_valid.set_yticklabels(["dead-band", "no dead-band"], fontsize=8)
    ax_valid.set_ylim(-0.1, 1.9)
    ax_valid.set_ylabel("estimate\nmeasured", fontsize=8)
    ax_speed.axhline(deadband_mm_per_s, color="tab:blue", ls=":", lw=1.5,
                     label=f"the dead-band, {deadband_mm_per_s:g} mm/s")
    ax_speed.set_yscale("log")
    ax_speed.set_ylabel("speed (mm/s)")
    ax_speed.set_xlabel("time (s)")
    ax_speed.grid(alpha=0.3, which="both")
    ax_speed.legend(fontsize=7, loc="lower right")
    ax_error.set_title(
        f"The estimator's dead-band on noisy velocities (Sec. 2.1): '{meta.get('mechanism', '')}'"
        f"\nfaults {meta.get('faults', '').split('/')[-1]}, seed {meta.get('seed', '')}, "
        f"window N = {meta.get('window_size', '')}", fontsize=10)
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
