#!/usr/bin/python3
"""plot_compare.py CSV PNG — attitude error vs time of `attsim compare` (firmware double, float, the float
floor and the reference self-check), log scale. Exit status 3 when matplotlib is missing, so the caller can say so."""
import sys

from plotting import plt, read_rows, save_png  # exits with status 3 when matplotlib is missing


def main(csv_path, png_path):
    rows = read_rows(csv_path)
    t = [float(r["t"]) for r in rows]
    fig, ax = plt.subplots(figsize=(9, 5))
    series = [("double_angle_error_rad", "firmware RK4, double"),
              ("float_angle_error_rad", "firmware RK4, float"),
              ("float_floor_angle_error_rad", "float floor (float right-hand side, long double state)"),
              ("reference_self_check_rad", "reference self-check (tol vs tol/100)")]
    for column, label in series:
        # Zeros cannot be drawn on a log axis; they are left out of the line.
        pts = [(ti, float(r[column])) for ti, r in zip(t, rows) if r[column] and float(r[column]) > 0]
        if pts:
            ax.semilogy([p[0] for p in pts], [p[1] for p in pts], label=label, linewidth=0.8)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("attitude error angle [rad]")
    ax.set_title("attsim compare: firmware against the reference")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    save_png(fig, png_path)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: plot_compare.py CSV PNG")
    main(sys.argv[1], sys.argv[2])
