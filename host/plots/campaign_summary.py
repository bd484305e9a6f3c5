#!/usr/bin/python3
"""campaign_summary.py CSV PNG — the summary of `attsim campaign` (its summary.csv, and manifest.json beside it):
ECDF of settle time (runs that never settled counted as censored at the run's duration, not dropped), the
settled fraction with its 95 % Clopper–Pearson interval, the histogram of final angle, and each dispersion's
drawn value against settle time (or the first metric present). Exit status 3 when matplotlib is missing."""
import json
import math
import os
import sys

from plotting import plt, read_rows, save_png  # exits with status 3 when matplotlib is missing


def clopper_pearson(k, n, confidence=0.95):
    """The exact (Clopper–Pearson) interval of a binomial proportion k/n, from beta quantiles."""
    from scipy.stats import beta
    a = 1.0 - confidence
    low = 0.0 if k == 0 else float(beta.ppf(a / 2, k, n - k + 1))
    high = 1.0 if k == n else float(beta.ppf(1 - a / 2, k + 1, n - k))
    return low, high


def number(s):
    return float(s) if s not in ("", None) else math.nan


def main(csv_path, png_path):
    rows = read_rows(csv_path)
    with open(os.path.join(os.path.dirname(os.path.abspath(csv_path)), "manifest.json")) as f:
        manifest = json.load(f)
    duration = float(manifest["duration_s"])
    # Settle times in days when the runs are longer than two days, else in seconds.
    scale, unit = (86400.0, "days") if duration > 2 * 86400.0 else (1.0, "s")
    ok = [r for r in rows if r["status"] == "ok"]
    dispersions = manifest.get("dispersions", [])
    ncols = 3
    nscatter = len(dispersions)
    nrows = 1 + (nscatter + ncols - 1) // ncols
    fig, axes = plt.subplots(nrows, ncols, figsize=(5 * ncols, 4 * nrows), squeeze=False)
    title = f"attsim campaign: {len(rows)} of {manifest['runs']} runs, {len(rows) - len(ok)} not ok, seed {manifest['seed']}"
    fig.suptitle(title)

    ax = axes[0][0]
    if ok and "settled" in ok[0] and "settle_time_s" in ok[0]:
        times = sorted(number(r["settle_time_s"]) / scale for r in ok if r["settled"] == "1")
        censored = sum(1 for r in ok if r["settled"] != "1")
        n = len(ok)
        xs = [0.0] + [t for t in times for _ in (0, 1)] + [duration / scale]
        ys = [0.0] + [y for i in range(len(times)) for y in (i / n, (i + 1) / n)] + [len(times) / n]
        ax.plot(xs, ys, drawstyle="default")
        if censored:
            ax.plot([duration / scale], [len(times) / n], "r>",
                    label=f"{censored} never settled (censored at {duration / scale:g} {unit})")
            ax.legend(loc="lower right")
        ax.set_xlim(0, duration / scale * 1.02)
        ax.set_ylim(0, 1.02)
    ax.set_xlabel(f"settle time [{unit}]")
    ax.set_ylabel("fraction of runs settled by then")
    ax.set_title("ECDF of settle time")
    ax.grid(True, alpha=0.3)

    ax = axes[0][1]
    if ok and "settled" in ok[0]:
        k = sum(1 for r in ok if r["settled"] == "1")
        n = len(ok)
        low, high = clopper_pearson(k, n)
        p = k / n
        ax.bar([0], [p], width=0.5, color="C0")
        ax.errorbar([0], [p], yerr=[[p - low], [high - p]], color="k", capsize=8)
        ax.text(0.3, p, f"{k}/{n} = {100 * p:.1f} %\n95 % CI [{100 * low:.1f}, {100 * high:.1f}] %", va="center")
        ax.set_xlim(-0.5, 1.5)
        ax.set_ylim(0, 1.05)
    ax.set_xticks([])
    ax.set_ylabel("settled fraction")
    ax.set_title("Settled fraction, 95 % Clopper–Pearson interval")

    ax = axes[0][2]
    if ok and "final_angle_deg" in ok[0]:
        ax.hist([number(r["final_angle_deg"]) for r in ok], bins=min(50, max(10, len(ok) // 10)), color="C1")
    ax.set_xlabel("final angle [deg]")
    ax.set_ylabel("runs")
    ax.set_title("Final angle")

    metric = next((m for m in ("settle_time_s", "final_angle_deg", "max_angle_deg", "max_rate_rad_s", "energy_drift")
                   if ok and m in ok[0]), None)
    for i, d in enumerate(dispersions):
        ax = axes[1 + i // ncols][i % ncols]
        if metric:
            x = [number(r[d["column"]]) for r in ok]
            if metric == "settle_time_s":
                done = [(xi, number(r[metric]) / scale) for xi, r in zip(x, ok) if r["settled"] == "1"]
                never = [xi for xi, r in zip(x, ok) if r["settled"] != "1"]
                ax.plot([a for a, _ in done], [b for _, b in done], ".", label="settled")
                if never:
                    ax.plot(never, [duration / scale] * len(never), "rx", label="never settled (at the duration)")
                ax.legend(fontsize="small")
            else:
                ax.plot(x, [number(r[metric]) for r in ok], ".")
        ax.set_xlabel(d["column"])
        ax.set_ylabel(f"settle time [{unit}]" if metric == "settle_time_s" else (metric or ""))
        ax.set_title(f"{metric} against {d['key']}")
        ax.grid(True, alpha=0.3)
    for j in range(nscatter, (nrows - 1) * ncols):
        axes[1 + j // ncols][j % ncols].axis("off")
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.45 / fig.get_figheight()))  # room for the title
    save_png(fig, png_path)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: campaign_summary.py CSV PNG")
    main(sys.argv[1], sys.argv[2])
