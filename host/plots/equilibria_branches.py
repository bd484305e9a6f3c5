#!/usr/bin/python3
"""equilibria_branches.py CSV PNG — paper 2's Figs. 5-23 recomputed: a11 of every equilibrium against n at
fixed m, from `attsim branches`. Solid: second variation not positive definite; dashed: positive definite
(energy minimum, the branches paper 2 dashes). Red crosses: paper 2's printed conditions (27)/(30) hold but
the second variation is not positive definite. Exit status 3 when matplotlib is missing."""
import sys
from collections import defaultdict

from plotting import plt, read_rows, save_png  # exits with status 3 when matplotlib is missing


def main(csv_path, png_path):
    rows = read_rows(csv_path)
    if not rows:
        sys.exit("equilibria_branches.py: empty table")
    m = float(rows[0]["m"])
    by_branch = defaultdict(list)
    for r in rows:
        by_branch[int(r["branch"])].append(r)
    fig, ax = plt.subplots(figsize=(7.5, 5.5))
    colour = {1: "tab:blue", 2: "tab:orange", 0: "tab:gray"}
    labelled = set()
    for pts in by_branch.values():
        pts.sort(key=lambda r: float(r["n"]))
        case = int(pts[0]["case"])
        # Runs of equal energy-minimum flag, each drawn as one line (sharing the point where the flag flips).
        runs, start = [], 0
        for i in range(1, len(pts) + 1):
            if i == len(pts) or pts[i]["energy_minimum"] != pts[start]["energy_minimum"]:
                runs.append((pts[start]["energy_minimum"] == "1", pts[start:min(i + 1, len(pts))]))
                start = i
        for minimum, run in runs:
            key = (case, minimum)
            label = None
            if key not in labelled:
                labelled.add(key)
                label = f"case {case}" + (", energy minimum" if minimum else "")
            ax.plot([float(r["n"]) for r in run], [float(r["a11"]) for r in run],
                    linestyle=(0, (4, 2)) if minimum else "-", color=colour.get(case, "k"),
                    linewidth=2.0 if minimum else 1.0, label=label)
    odd = [r for r in rows if r["paper_condition"] == "1" and r["energy_minimum"] == "0"]
    if odd:
        ax.plot([float(r["n"]) for r in odd], [float(r["a11"]) for r in odd], "x", color="red", markersize=4,
                label="(27)/(30) as printed hold, not a minimum")
    ax.set_xlabel("n")
    ax.set_ylabel("a11")
    ax.set_ylim(-1.05, 1.05)
    ax.axvline(0.0, color="gray", linewidth=0.5)
    ax.axhline(0.0, color="gray", linewidth=0.5)
    ax.set_title(f"Equilibria of the axisymmetric satellite, m = {m:g} (attsim branches)")
    ax.legend(fontsize=8, loc="lower left")
    ax.grid(True, alpha=0.3)
    save_png(fig, png_path)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: equilibria_branches.py CSV PNG")
    main(sys.argv[1], sys.argv[2])
