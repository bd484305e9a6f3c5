"""plotting.py — what every attsim plot script shares: matplotlib without a display, the CSV rows,
and an all-or-nothing PNG write. A missing matplotlib exits with status 3, which the CLI reports as
"plot skipped" in one line. SIGINT and SIGTERM end a script with status 130 / 143 (no traceback), after
the PNG's temporary is removed."""
import csv
import os
import signal
import sys


def _stop(signum, _frame):
    raise SystemExit(128 + signum)


signal.signal(signal.SIGINT, _stop)
signal.signal(signal.SIGTERM, _stop)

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


def _create_temporary(png_path):
    """A new file `.NAME.partial-XXXXXXXX.png` beside png_path, opened for writing; its name is this call's
    alone (O_EXCL), and mode 0666 gets the umask from the kernel, as an ordinary create would."""
    directory, name = os.path.split(png_path)
    while True:
        tmp = os.path.join(directory, "." + name + ".partial-" + os.urandom(4).hex() + ".png")
        try:
            return tmp, os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL | getattr(os, "O_CLOEXEC", 0), 0o666)
        except FileExistsError:
            continue


def save_png(fig, png_path):
    """Writes the figure to a temporary file of its own and renames it into place, so no half-written PNG
    is left and concurrent runs never write into one another's temporary."""
    tmp, fd = _create_temporary(png_path)
    try:
        with os.fdopen(fd, "wb") as f:
            fig.savefig(f, format="png", dpi=110, bbox_inches="tight")
        os.replace(tmp, png_path)
    except BaseException:
        try:
            os.remove(tmp)
        except FileNotFoundError:
            pass
        raise
