"""plotting.py — what every attsim plot script shares: matplotlib without a display, the CSV rows,
and an all-or-nothing PNG write. A missing matplotlib exits with status 3, which the CLI reports as
"plot skipped" in one line."""
import csv
import os
import sys

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: F401  (re-exported for the scripts)
except ImportError:
    sys.exit(3)


def read_rows(csv_path):
    """The CSV's rows as dicts keyed by the header."""
    with open(csv_path, newline="") as f:
        return list(csv.DictReader(f))


def save_png(fig, png_path):
    """Writes the figure to a temporary file and renames it into place, so no half-written PNG is left."""
    tmp = png_path + ".partial.png"
    fig.savefig(tmp, dpi=110, bbox_inches="tight")
    os.replace(tmp, png_path)
