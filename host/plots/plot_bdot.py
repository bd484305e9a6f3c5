#!/usr/bin/python3
"""plot_bdot.py CSV PNG — the body rate |ω| [deg/s] against time of the B-dot detumbling run that
tests/firmware/c_api/bdot_test.c writes when ATTSIM_BDOT_TRACE is set (columns t_s, wx/wy/wz_rad_s),
with the 0.5 deg/s mark. Exit status 3 when matplotlib is missing."""
import math
import sys

from plotting import plt, read_rows, save_png  # exits with status 3 when matplotlib is missing

ORBIT_S = 5676.98  # period of the 500 km orbit


def main(csv_path, png_path):
    rows = read_rows(csv_path)
    t = [float(r["t_s"]) / ORBIT_S for r in rows]
    rate = [math.degrees(math.sqrt(sum(float(r[k]) ** 2 for k in ("wx_rad_s", "wy_rad_s", "wz_rad_s"))))
            for r in rows]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.semilogy(t, rate, label="|ω| of the plant (firmware, double)")
    ax.axhline(0.5, color="gray", linewidth=0.8, linestyle="--", label="0.5 deg/s")
    ax.set_xlabel("time [orbits of 5677 s]")
    ax.set_ylabel("body rate |ω_BN_B| [deg/s]")
    ax.set_title("B-dot detumbling, 500 km 51.6° orbit, 0.2 A m² per axis, k = 1.5e5 A m² s/T")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    save_png(fig, png_path)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: plot_bdot.py CSV PNG")
    main(sys.argv[1], sys.argv[2])
