#!/usr/bin/python3
"""equilibria_map.py CSV PNG — paper 2's Fig. 4 recomputed: the number of equilibria of the axisymmetric
satellite over the (m, n) plane, as counted by `attsim map` (numeric finder), with the two astroids
m^(2/3) + n^(2/3) = 1 and = 3^(2/3) drawn on top. Exit status 3 when matplotlib is missing."""
import sys

from plotting import plt, read_rows, save_png  # exits with status 3 when matplotlib is missing
from matplotlib.colors import BoundaryNorm, ListedColormap
import numpy as np


def astroid(a, samples=721):
    """Points of |m|^(2/3) + |n|^(2/3) = a^(2/3): m = a cos^3 t, n = a sin^3 t."""
    t = np.linspace(0.0, 2.0 * np.pi, samples)
    return a * np.cos(t) ** 3, a * np.sin(t) ** 3


def main(csv_path, png_path):
    rows = read_rows(csv_path)
    m = np.array([float(r["m"]) for r in rows])
    n = np.array([float(r["n"]) for r in rows])
    count = np.array([int(r["count"]) for r in rows])
    ms, ns = np.unique(m), np.unique(n)
    grid = np.full((len(ns), len(ms)), np.nan)
    im = {v: i for i, v in enumerate(ms)}
    jn = {v: j for j, v in enumerate(ns)}
    for a, b, c in zip(m, n, count):
        grid[jn[b], im[a]] = c
    levels = sorted(set(int(c) for c in count))
    colours = {4: "#f0f0f0", 8: "#9ecae1", 12: "#fdae6b", 16: "#74c476", 20: "#bcbddc", 24: "#fb6a4a"}
    palette = [colours.get(k, "#cccccc") for k in levels]
    bounds = [k - 2 for k in levels] + [levels[-1] + 2]
    fig, ax = plt.subplots(figsize=(7, 6.2))
    dm = (ms[1] - ms[0]) if len(ms) > 1 else 1.0
    dn = (ns[1] - ns[0]) if len(ns) > 1 else 1.0
    mesh = ax.pcolormesh(np.append(ms - dm / 2, ms[-1] + dm / 2), np.append(ns - dn / 2, ns[-1] + dn / 2), grid,
                         cmap=ListedColormap(palette), norm=BoundaryNorm(bounds, len(palette)), shading="flat")
    bar = fig.colorbar(mesh, ax=ax, ticks=levels)
    bar.set_label("number of equilibria (numeric finder)")
    for a, style, label in ((1.0, "k-", "m^(2/3) + n^(2/3) = 1"), (3.0, "k--", "m^(2/3) + n^(2/3) = 3^(2/3)")):
        x, y = astroid(a)
        ax.plot(x, y, style, linewidth=1.0, label=label)
    ax.set_xlim(ms[0] - dm / 2, ms[-1] + dm / 2)
    ax.set_ylim(ns[0] - dn / 2, ns[-1] + dn / 2)
    ax.set_xlabel("m = h1 / (A - B)")
    ax.set_ylabel("n = sqrt(h2^2 + h3^2) / (A - B)")
    ax.set_title("Equilibria of an axisymmetric satellite (gravity gradient + drag)\n"
                 f"counted on {len(ms)} x {len(ns)} cells; astroids: paper 2, eqs. (17), (20)", fontsize=10)
    ax.legend(loc="upper right", fontsize=8)
    ax.set_aspect("equal")
    save_png(fig, png_path)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: equilibria_map.py CSV PNG")
    main(sys.argv[1], sys.argv[2])
