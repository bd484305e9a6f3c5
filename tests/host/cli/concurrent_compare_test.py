#!/usr/bin/python3
"""concurrent_compare_test.py ATTSIM SCENARIO WORKDIR — two `attsim compare` at once, in different output
directories and then in one, must both succeed with complete files and leave no temporary.

SCENARIO should make one compare take about a second. The plot scripts run through plot_in_step.py, which
holds each pair's two plots until both are ready, so that their PNG writes overlap. For each run: exit
status 0, a JSON object whose "csv" has one row per report and, when it names a "png", a PNG file that is
whole; no plot that failed; no `.NAME.partial-*` left in the directory. Exit status 0 when every check
holds, 1 otherwise."""
import glob
import json
import os
import shutil
import subprocess
import sys


IN_STEP = os.path.join(os.path.dirname(os.path.abspath(__file__)), "plot_in_step.py")


def run_pair(attsim, scenario, dirs, barrier):
    """Starts `attsim compare --json` into each of dirs at once, their plots in step (barrier: an empty
    directory for plot_in_step.py); returns [(dir, status, stdout, stderr)]."""
    env = dict(os.environ, ATTSIM_PYTHON=IN_STEP, PLOT_BARRIER_DIR=barrier, PLOT_BARRIER_COUNT=str(len(dirs)))
    procs = [(d, subprocess.Popen([attsim, "compare", scenario, "--json", "--out-dir", d], env=env,
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE)) for d in dirs]
    results = []
    for d, p in procs:
        out, err = p.communicate(timeout=600)
        results.append((d, p.returncode, out.decode(), err.decode()))
    return results


def check(results, expected_rows):
    errors = []
    for d, rc, out, err in results:
        label = "compare into %s" % d
        if rc != 0:
            errors.append("%s: exit status %d: %s" % (label, rc, err.strip()))
            continue
        if "failed" in err:
            errors.append("%s: %s" % (label, err.strip()))
        j = json.loads(out)
        with open(j["csv"]) as f:
            rows = len(f.read().splitlines()) - 1
        if rows != expected_rows:
            errors.append("%s: %s has %d rows, expected %d" % (label, j["csv"], rows, expected_rows))
        if "png" in j:
            with open(j["png"], "rb") as f:
                data = f.read()
            if not data.startswith(b"\x89PNG\r\n\x1a\n") or not data.endswith(b"IEND\xaeB`\x82"):
                errors.append("%s: %s is not a whole PNG" % (label, j["png"]))
        left = glob.glob(os.path.join(d, ".*partial*"))
        if left:
            errors.append("%s: temporaries left: %s" % (label, left))
        print("%s: exit 0, %d rows%s" % (label, rows, ", " + j["png"] if "png" in j else " (plot skipped)"))
    return errors


def main(attsim, scenario, work, expected_rows):
    shutil.rmtree(work, ignore_errors=True)
    a, b, shared = (os.path.join(work, n) for n in ("a", "b", "shared"))
    errors = check(run_pair(attsim, scenario, [a, b], os.path.join(work, "barrier_ab")), expected_rows)
    errors += check(run_pair(attsim, scenario, [shared, shared], os.path.join(work, "barrier_shared")), expected_rows)
    for e in errors:
        print("FAIL: " + e)
    return 1 if errors else 0


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit("usage: concurrent_compare_test.py ATTSIM SCENARIO WORKDIR ROWS")
    sys.exit(main(sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])))
