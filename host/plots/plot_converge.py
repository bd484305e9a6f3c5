#!/usr/bin/python3
"""plot_converge.py CSV PNG — max attitude error vs dt of `attsim converge`, log-log, with a slope-4
line through the first point. Exit status 3 when matplotlib is missing, so the caller can say so."""
import sys

from plotting import plt, read_rows, save_png  # exits with status 3 when matplotlib is missing


def main(csv_path, png_path):
    rows = read_rows(csv_path)
    dt = [float(r["dt"]) for r in rows]
    err = [float(r["max_angle_error_rad"]) for r in rows]
    fig, ax = plt.subplots(figsize=(7, 5))
    ax.loglog(dt, err, "o-", label="firmware RK4, max attitude error")
    ax.loglog(dt, [err[0] * (d / dt[0]) ** 4 for d in dt], "k--", linewidth=0.8, label="slope 4")
    ax.loglog(dt, [float(r["roundoff_floor_rad"]) for r in rows], color="gray", linewidth=0.8,
              linestyle="--", label="round-off estimate eps * steps")
    floor = [float(r["reference_self_check_rad"]) for r in rows if r.get("reference_self_check_rad")]
    if floor and floor[0] > 0:
        ax.axhline(floor[0], color="gray", linewidth=0.8, linestyle=":", label="reference self-check")
    ax.set_xlabel("dt [s]")
    ax.set_ylabel("max attitude error angle [rad]")
    ax.set_title("attsim converge: error against step")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    save_png(fig, png_path)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: plot_converge.py CSV PNG")
    main(sys.argv[1], sys.argv[2])
