#!/usr/bin/python3
"""plot_in_step.py SCRIPT CSV PNG — runs a host/plots script the way the CLI does (ATTSIM_PYTHON names this
file), but holds its PNG write until PLOT_BARRIER_COUNT such runs have reached it (PLOT_BARRIER_DIR holds
one file per waiting run), so that concurrent runs write their PNGs at the same moment. Used by
concurrent_compare_test.py to make two runs' PNG writes overlap instead of hoping that they do."""
import os
import runpy
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[1])))
import plotting  # noqa: E402  (the scripts take save_png from this module, so they get the one below)

write_png = plotting.save_png


def save_png_in_step(fig, png_path):
    barrier, count = os.environ["PLOT_BARRIER_DIR"], int(os.environ["PLOT_BARRIER_COUNT"])
    os.makedirs(barrier, exist_ok=True)
    open(os.path.join(barrier, str(os.getpid())), "w").close()
    deadline = time.monotonic() + 60
    while len(os.listdir(barrier)) < count and time.monotonic() < deadline:
        time.sleep(0.002)
    write_png(fig, png_path)


plotting.save_png = save_png_in_step
sys.argv = sys.argv[1:]
runpy.run_path(sys.argv[0], run_name="__main__")
