#!/usr/bin/env python3
"""campaign_cli_test.py — `attsim campaign` end to end, one case per ctest entry.

    campaign_cli_test.py CASE --attsim BIN --src DIR --work DIR [--mpiexec MPIRUN] [--np N] [--file F]

Cases: threads, splits, mpi (with --np), resume_refused, resume_different_campaign, interrupt, plot_interrupt,
rerun, rerun_bad_index, rerun_conflicts, rerun_interrupt, rods, invalid_runs, settle_threshold_180, bad_file
(with --file), help. Every comparison of summary.csv is byte for byte against a --threads 1 run of the same
campaign made by the case itself. Exit status 0 when the case holds, 1 with a one-line reason otherwise.
"""
import argparse
import csv
import hashlib
import io
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import time


class Failure(Exception):
    pass


def check(cond, what):
    if not cond:
        raise Failure(what)


def run(args, cmd, expect=0, env=None):
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if expect is not None and p.returncode != expect:
        raise Failure(f"{' '.join(cmd)}: exit {p.returncode}, expected {expect}; stderr: {p.stderr.strip()}")
    return p


def campaign(args, name, out, *extra, expect=0):
    return run(args, [args.attsim, "campaign", os.path.join(args.src, name), "-o", out, "-q", "--no-plot", *extra],
               expect=expect)


def fresh(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    return path


def read(path, mode="r"):
    with open(path, mode) as f:
        return f.read()


def rows(path):
    return list(csv.DictReader(io.StringIO(read(path))))


def reference(args, name):
    """summary.csv of a --threads 1 run of `name`, made in this case's own work directory."""
    out = fresh(os.path.join(args.work, "reference-" + name))
    campaign(args, name, out, "--threads", "1")
    return read(os.path.join(out, "summary.csv"), "rb")


def same_summary(args, out, ref, what):
    got = read(os.path.join(out, "summary.csv"), "rb")
    check(got == ref, f"{what}: summary.csv differs from the --threads 1 run ({len(got)} vs {len(ref)} bytes)")


def case_threads(args):
    ref = reference(args, "dispersed.toml")
    out = fresh(os.path.join(args.work, "threads2"))
    campaign(args, "dispersed.toml", out, "--threads", "2")
    same_summary(args, out, ref, "--threads 2")
    table = rows(os.path.join(out, "summary.csv"))
    check([int(r["index"]) for r in table] == list(range(40)), "summary.csv: not runs 0..39 in order")
    check({r["settled"] for r in table} == {"0", "1"}, "the test campaign should have settled and unsettled runs")
    for col in ["initial.angles_deg[0]", "initial.rate_rel[1]", "torques.magnet.dipole[0]",
                "torques.magnet.dipole.offset_deg", "satellite.inertia[2]", "settle_time_s", "energy_drift"]:
        check(col in table[0], f"summary.csv lacks the column {col}")
    m = json.loads(read(os.path.join(out, "manifest.json")))
    check(m["campaign_sha256"] == hashlib.sha256(read(os.path.join(args.src, "dispersed.toml"), "rb")).hexdigest(),
          "manifest: campaign_sha256 is not the SHA-256 of the campaign file")
    check(m["scenario_sha256"] == hashlib.sha256(read(os.path.join(args.src, "base.toml"), "rb")).hexdigest(),
          "manifest: scenario_sha256 is not the SHA-256 of the base scenario")
    check(m["seed"] == 20240611 and m["runs"] == 40, "manifest: seed or runs wrong")
    check(m["done"] == [{"first": 0, "end": 40}] and m["complete"] is True, f"manifest: done {m['done']}")
    check(re.fullmatch(r"\d+\.\d+\.\d+", m["attsim_version"]) is not None and m["git_revision"] != "",
          "manifest: version or revision missing")


def case_splits(args):
    ref = reference(args, "dispersed.toml")
    out = fresh(os.path.join(args.work, "splits"))
    campaign(args, "dispersed.toml", out, "--runs", "0:13", "--threads", "2")
    m = json.loads(read(os.path.join(out, "manifest.json")))
    check(m["done"] == [{"first": 0, "end": 13}] and m["complete"] is False, f"after 0:13 the manifest says {m['done']}")
    campaign(args, "dispersed.toml", out, "--resume", "--runs", "29:40", "--threads", "1")
    campaign(args, "dispersed.toml", out, "--resume", "--runs", "13:29", "--threads", "2")
    same_summary(args, out, ref, "runs 0:13 + 29:40 + 13:29")
    before = sorted(os.listdir(os.path.join(out, "shards")))
    campaign(args, "dispersed.toml", out, "--resume")  # nothing left: merges only
    same_summary(args, out, ref, "a resume with nothing to do")
    m = json.loads(read(os.path.join(out, "manifest.json")))
    check(m["done"] == [{"first": 0, "end": 40}] and m["complete"] is True, f"after the splits: {m['done']}")
    check(len(before) >= 3, "each invocation's workers write their own shards")


def case_mpi(args):
    ref = reference(args, "dispersed.toml")
    out = fresh(os.path.join(args.work, f"mpi{args.np}"))
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    run(args, [args.mpiexec, "--oversubscribe", "-np", str(args.np), args.attsim, "campaign",
               os.path.join(args.src, "dispersed.toml"), "-o", out, "-q", "--no-plot"], env=env)
    same_summary(args, out, ref, f"mpirun -np {args.np}")
    hosts = {name.rsplit("-", 1)[0] for name in os.listdir(os.path.join(out, "shards"))}
    check(len(hosts) == args.np, f"expected one shard per rank ({args.np}), got {sorted(hosts)}")


def case_resume_refused(args):
    d = fresh(os.path.join(args.work, "refused"))
    os.makedirs(d)
    for f in ["dispersed.toml", "base.toml"]:
        shutil.copy(os.path.join(args.src, f), d)
    out = os.path.join(d, "out")
    name = os.path.join(d, "dispersed.toml")
    run(args, [args.attsim, "campaign", name, "-o", out, "-q", "--no-plot", "--runs", "0:5"])
    p = run(args, [args.attsim, "campaign", name, "-o", out, "-q", "--no-plot"], expect=1)
    check("--resume" in p.stderr, f"a second start without --resume: {p.stderr.strip()}")
    with open(os.path.join(d, "base.toml"), "a") as f:
        f.write("# an edit\n")
    p = run(args, [args.attsim, "campaign", name, "-o", out, "-q", "--no-plot", "--resume"], expect=1)
    check("base scenario" in p.stderr and "base.toml" in p.stderr, f"edited base scenario: {p.stderr.strip()}")
    shutil.copy(os.path.join(args.src, "base.toml"), d)
    with open(name, "a") as f:
        f.write("# an edit\n")
    p = run(args, [args.attsim, "campaign", name, "-o", out, "-q", "--no-plot", "--resume"], expect=1)
    check("dispersed.toml" in p.stderr and "changed" in p.stderr, f"edited campaign file: {p.stderr.strip()}")
    check(len(rows(os.path.join(out, "summary.csv"))) == 5, "a refused resume leaves the results as they were")


def case_resume_different_campaign(args):
    # A DIR written by another campaign file is refused, naming the file its manifest records, with or
    # without --resume; it is not taken for an edit of this file.
    d = fresh(os.path.join(args.work, "different"))
    os.makedirs(d)
    for f in ["dispersed.toml", "rotation.toml", "base.toml"]:
        shutil.copy(os.path.join(args.src, f), d)
    out = os.path.join(d, "out")
    first = os.path.join(d, "dispersed.toml")
    run(args, [args.attsim, "campaign", first, "-o", out, "-q", "--no-plot", "--runs", "0:5"])
    for extra in [["--resume"], []]:
        p = run(args, [args.attsim, "campaign", os.path.join(d, "rotation.toml"), "-o", out, "-q", "--no-plot", *extra],
                expect=1)
        check("different campaign" in p.stderr and first in p.stderr and "changed" not in p.stderr,
              f"another campaign file {extra}: {p.stderr.strip()}")
    check(len(rows(os.path.join(out, "summary.csv"))) == 5, "a refused campaign leaves the results as they were")


def case_interrupt(args):
    ref = reference(args, "interrupt.toml")
    out = fresh(os.path.join(args.work, "interrupted"))
    p = subprocess.Popen([args.attsim, "campaign", os.path.join(args.src, "interrupt.toml"), "-o", out, "-q",
                          "--no-plot", "--threads", "2"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    shards = os.path.join(out, "shards")
    deadline = time.time() + 60
    while time.time() < deadline and p.poll() is None:  # interrupt once some runs are recorded
        if os.path.isdir(shards) and sum(read(os.path.join(shards, s)).count("\n") for s in os.listdir(shards)) > 4:
            break
        time.sleep(0.005)
    check(p.poll() is None, "the campaign ended before it could be interrupted")
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=60)
    check(p.returncode == 130, f"SIGINT: exit {p.returncode}, expected 130; {err.strip()}")
    check("interrupted by SIGINT" in err and "--resume" in err, f"SIGINT message: {err.strip()}")
    m = json.loads(read(os.path.join(out, "manifest.json")))
    recorded = sum(r["end"] - r["first"] for r in m["done"])
    check(m["complete"] is False and 0 < recorded < 100, f"interrupted manifest: {m['done']}")
    check(len(rows(os.path.join(out, "summary.csv"))) == recorded, "summary.csv holds what the manifest says")
    campaign(args, "interrupt.toml", out, "--resume", "--threads", "2")
    same_summary(args, out, ref, "interrupted, then resumed")


def case_plot_interrupt(args):
    # SIGINT or SIGTERM while summary.png is drawn (by a stand-in interpreter that waits, named by
    # ATTSIM_PYTHON): exit 128 + signal, and the last stderr line says what was written; no success line.
    d = fresh(os.path.join(args.work, "plot-interrupt"))
    os.makedirs(d)
    started = os.path.join(d, "plot-started")
    python = os.path.join(d, "slow_python")
    with open(python, "w") as f:
        f.write("#!/usr/bin/python3\nimport os, time\nopen(os.environ['PLOT_STARTED'], 'w').close()\ntime.sleep(60)\n")
    os.chmod(python, 0o755)
    env = dict(os.environ, ATTSIM_PYTHON=python, PLOT_STARTED=started)
    for sig in [signal.SIGINT, signal.SIGTERM]:
        out = os.path.join(d, "out-" + sig.name)
        if os.path.exists(started):
            os.remove(started)
        p = subprocess.Popen([args.attsim, "campaign", os.path.join(args.src, "dispersed.toml"), "-o", out, "-q",
                              "--runs", "0:4", "--threads", "1"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
        deadline = time.time() + 60
        while time.time() < deadline and p.poll() is None and not os.path.exists(started):
            time.sleep(0.005)
        check(p.poll() is None and os.path.exists(started), f"the plot did not start (exit {p.returncode})")
        p.send_signal(sig)
        stdout, err = p.communicate(timeout=60)
        what = f"{sig.name} in the plot"
        check(p.returncode == 128 + sig, f"{what}: exit {p.returncode}, expected {128 + sig}; {err.strip()}")
        last = err.strip().splitlines()[-1] if err.strip() else ""
        check(last == f"attsim campaign: interrupted by {sig.name}; 4 of 40 runs recorded (0 not ok) in {out}; "
                      "written: summary.csv, manifest.json (no plot)", f"{what}: last stderr line {last!r}")
        check(stdout == "" and len(rows(os.path.join(out, "summary.csv"))) == 4,
              f"{what}: stdout {stdout!r}, or summary.csv not written")


def quaternion_angle_to_radial_deg(qw, qx, qy, qz):
    """Angle between body z and orbital z for q_OB (v_O = C_OB v_B): C_OB[2][2] = 1 - 2 (qx^2 + qy^2)."""
    n2 = qw * qw + qx * qx + qy * qy + qz * qz
    c33 = 1.0 - 2.0 * (qx * qx + qy * qy) / n2
    return math.degrees(math.acos(max(-1.0, min(1.0, c33))))


def case_rerun(args):
    # Rotation campaign: the drawn attitude and magnet strength, written into a scenario file by this test,
    # give the same trajectory through `attsim simulate` and the same metrics as a one-run campaign.
    out = fresh(os.path.join(args.work, "rerun"))
    campaign(args, "rotation.toml", out)
    table = read(os.path.join(out, "summary.csv")).splitlines()
    header = table[0].split(",")
    base = read(os.path.join(args.src, "base.toml"))
    settled = 0
    for k in [0, 7, 23]:
        row = dict(zip(header, table[k + 1].split(",")))
        traj = os.path.join(out, f"run{k}.csv")
        p = run(args, [args.attsim, "campaign", os.path.join(args.src, "rotation.toml"), "--rerun", str(k), "-o", traj])
        check(p.stdout.splitlines() == [table[0], table[k + 1]], f"--rerun {k}: its row differs from summary.csv's")
        q = [row[f"initial.quaternion[{i}]"] for i in range(4)]
        text = re.sub(r"(?m)^angles_deg = .*$", "quaternion = [" + ", ".join(q) + "]", base)
        text = re.sub(r"(?m)^dipole = .*$", "dipole = [0.0, 0.0, " + row["torques.magnet.dipole[2]"] + "]", text)
        check(text != base, "the scenario with the drawn values differs from the base")
        scenario = os.path.join(out, f"run{k}.toml")
        with open(scenario, "w") as f:
            f.write(text)
        sim = os.path.join(out, f"sim{k}.csv")
        run(args, [args.attsim, "simulate", scenario, "-o", sim, "-q"])
        rerun_lines, sim_lines = read(traj).splitlines(), read(sim).splitlines()
        check(len(rerun_lines) > 2 and sim_lines[:len(rerun_lines)] == rerun_lines,
              f"run {k}: the rerun's trajectory is not the simulation of the drawn values")
        one = os.path.join(out, f"one{k}.toml")
        with open(one, "w") as f:
            f.write(read(os.path.join(args.src, "rotation.toml")).split("[[dispersion]]")[0]
                    .replace('scenario = "base.toml"', f'scenario = "run{k}.toml"').replace("runs = 24", "runs = 1"))
        run(args, [args.attsim, "campaign", one, "-o", os.path.join(out, f"one{k}"), "-q", "--no-plot"])
        single = rows(os.path.join(out, f"one{k}", "summary.csv"))[0]
        for metric in ["settled", "settle_time_s", "final_angle_deg", "final_rotation_to_field_deg", "max_angle_deg", "max_rate_rad_s", "energy_drift"]:
            check(single[metric] == row[metric], f"run {k}: {metric} {single[metric]} from the written scenario, {row[metric]} in the campaign")
        settled += row["settled"] == "1"
        if row["settled"] == "1":
            check(len(rerun_lines) < len(sim_lines), f"run {k} settled: it should have stopped before the end")
    # Dispersed campaign: final_angle_deg is the angle of body z from the radial at the last report, computed
    # here from the rerun's quaternion.
    out2 = fresh(os.path.join(args.work, "rerun-dispersed"))
    campaign(args, "dispersed.toml", out2)
    for r in rows(os.path.join(out2, "summary.csv"))[:6]:
        traj = os.path.join(out2, f"run{r['index']}.csv")
        run(args, [args.attsim, "campaign", os.path.join(args.src, "dispersed.toml"), "--rerun", r["index"], "-o", traj])
        last = rows(traj)[-1]
        angle = quaternion_angle_to_radial_deg(*(float(last[c]) for c in ["qw", "qx", "qy", "qz"]))
        check(abs(angle - float(r["final_angle_deg"])) < 1e-9, f"run {r['index']}: final angle {r['final_angle_deg']} vs {angle} from the CSV")
        check(float(last["t"]) == 600.0, "stop_when_settled = false runs to the end")


def case_rerun_bad_index(args):
    # A run index outside 0 .. runs - 1, negative ones included, is refused before anything is written.
    out = fresh(os.path.join(args.work, "rerun-bad"))
    os.makedirs(out)
    for k in ["-5", "-1", "40"]:
        traj = os.path.join(out, f"run{k}.csv")
        p = run(args, [args.attsim, "campaign", os.path.join(args.src, "dispersed.toml"), "--rerun", k, "-o", traj],
                expect=1)
        check(p.stderr.strip() == f"attsim campaign: --rerun {k}: must be a run index 0 to 39",
              f"--rerun {k}: {p.stderr.strip()}")
        check(not os.path.exists(traj), f"--rerun {k} wrote {traj}")


def case_rerun_conflicts(args):
    # --runs, --resume and --threads mean nothing to one rerun: each is refused with it, naming the pair.
    out = fresh(os.path.join(args.work, "rerun-conflicts"))
    os.makedirs(out)
    traj = os.path.join(out, "run1.csv")
    for extra in [["--runs", "7:30"], ["--resume"], ["--threads", "3"]]:
        cmd = [args.attsim, "campaign", os.path.join(args.src, "dispersed.toml"), "--rerun", "1", "-o", traj, *extra]
        p = run(args, cmd, expect=None)
        check(p.returncode != 0, f"--rerun with {extra[0]}: exit 0")
        lines = p.stderr.strip().splitlines()
        check(len(lines) == 1 and extra[0] in lines[0] and "--rerun" in lines[0] and "excludes" in lines[0],
              f"--rerun with {extra[0]}: stderr {lines}")
        check(not os.path.exists(traj), f"--rerun with {extra[0]} wrote {traj}")


def case_rerun_interrupt(args):
    # SIGINT or SIGTERM in the middle of a rerun (of 10^7 steps, far longer than the test): exit 128 +
    # signal, the last stderr line says so and that nothing was written, run.csv keeps its old bytes, no
    # temporary is left and no summary row is printed.
    d = fresh(os.path.join(args.work, "rerun-interrupt"))
    os.makedirs(d)
    with open(os.path.join(d, "long.toml"), "w") as f:
        f.write(read(os.path.join(args.src, "base.toml")).replace("duration = 600.0", "duration = 1.0e6"))
    name = os.path.join(d, "long_campaign.toml")
    with open(name, "w") as f:
        f.write('[campaign]\nscenario = "long.toml"\nruns = 2\nseed = 3\n[settle]\nstop_when_settled = false\n'
                '[[dispersion]]\nkey = "initial.rate_rel[0]"\ndistribution = "normal"\nsigma = 1e-3\n')
    for sig in [signal.SIGINT, signal.SIGTERM]:
        traj = os.path.join(d, "run.csv")
        with open(traj, "w") as f:
            f.write("the previous bytes\n")
        p = subprocess.Popen([args.attsim, "campaign", name, "--rerun", "1", "-o", traj],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        partial = lambda: [n for n in os.listdir(d) if n.startswith(".run.csv.partial-")]
        deadline = time.time() + 60
        while time.time() < deadline and p.poll() is None:  # signal once rows are being written
            if any(os.path.getsize(os.path.join(d, n)) > 4096 for n in partial()):
                break
            time.sleep(0.005)
        check(p.poll() is None, f"the rerun ended (exit {p.returncode}) before it could be interrupted")
        p.send_signal(sig)
        out, err = p.communicate(timeout=60)
        check(p.returncode == 128 + sig, f"{sig.name}: exit {p.returncode}, expected {128 + sig}; {err.strip()}")
        last = err.strip().splitlines()[-1] if err.strip() else ""
        check(last.startswith(f"attsim campaign: interrupted by {sig.name}; nothing was written"),
              f"{sig.name}: last stderr line {last!r}")
        check(read(traj) == "the previous bytes\n", f"{sig.name}: run.csv was replaced")
        check(partial() == [] and out == "", f"{sig.name}: temporaries {partial()}, stdout {out!r}")


def case_rods(args):
    # A rod's dispersed volume and coercivity reach the passive-magnetic run: the rerun's trajectory (with
    # the rods' flux columns) is `attsim simulate` of the base with the drawn values written in by this test.
    out = fresh(os.path.join(args.work, "rods"))
    campaign(args, "rods.toml", out)
    table = rows(os.path.join(out, "summary.csv"))
    check(len(table) == 6 and all(r["status"] == "ok" for r in table), "six rod runs, all ok")
    base = read(os.path.join(args.src, "rods_base.toml"))
    for r in table[:2]:
        k = r["index"]
        traj = os.path.join(out, f"run{k}.csv")
        run(args, [args.attsim, "campaign", os.path.join(args.src, "rods.toml"), "--rerun", k, "-o", traj])
        head, rest = base.rsplit("[[torques.hysteresis_rod]]", 1)
        rest = re.sub(r"(?m)^volume = .*$", "volume = " + r["torques.hysteresis_rod[1].volume"], rest)
        rest = re.sub(r"(?m)^coercivity = .*$", "coercivity = " + r["torques.hysteresis_rod[1].coercivity"], rest)
        scenario = os.path.join(out, f"run{k}.toml")
        with open(scenario, "w") as f:
            f.write(head + "[[torques.hysteresis_rod]]" + rest)
        sim = os.path.join(out, f"sim{k}.csv")
        run(args, [args.attsim, "simulate", scenario, "-o", sim, "-q"])
        lines = read(traj).splitlines()
        check(lines[0].endswith(",energy,rod1_B,rod2_B"), "the rerun's trajectory carries the rods' flux densities")
        check(len(lines) == 8 and lines == read(sim).splitlines(),
              f"run {k}: the rerun's trajectory is not the simulation of the drawn rod")
        check(float(rows(traj)[-1]["rod2_B"]) != 0.0, f"run {k}: the second rod's flux moved")


def case_invalid_runs(args):
    out = fresh(os.path.join(args.work, "invalid"))
    p = campaign(args, "invalid_runs.toml", out)
    table = rows(os.path.join(out, "summary.csv"))
    check(len(table) == 30, f"{len(table)} rows, expected 30")
    expected_bad = [r["index"] for r in table if float(r["satellite.inertia[2]"]) > 0.06]  # C > A + B
    got_bad = [r["index"] for r in table if r["status"] != "ok"]
    check(0 < len(expected_bad) < 30, "the draw should break the triangle inequality in some runs only")
    check(got_bad == expected_bad, f"invalid runs {got_bad}, expected those with C > A + B: {expected_bad}")
    for r in table:
        if r["status"] != "ok":
            check(r["status"] == "invalid" and "satellite.inertia" in r["detail"] and r["max_rate_rad_s"] == "",
                  f"run {r['index']}: {r['status']} {r['detail']}")
        else:
            check(r["max_rate_rad_s"] != "" and r["detail"] == "", f"run {r['index']} ok but without its metrics")
    check(list(table[0].keys()) == ["index", "status", "satellite.inertia[2]", "max_rate_rad_s", "energy_drift", "detail"],
          f"metrics subset: columns {list(table[0].keys())}")
    m = json.loads(read(os.path.join(out, "manifest.json")))
    check(m["failed"] == len(expected_bad), "manifest: failed count")
    check(f"({len(expected_bad)} not ok)" in p.stdout, f"summary line: {p.stdout.strip()}")


def case_settle_threshold_180(args):
    # [settle] threshold_deg takes (0, 180], as a scenario's [settle] does: 180 runs (every run settles at
    # once), 180.5 is refused in the same words.
    d = fresh(os.path.join(args.work, "threshold"))
    os.makedirs(d)
    base = os.path.join(args.src, "base.toml")
    for threshold, expect in [("180.0", 0), ("180.5", 1)]:
        name = os.path.join(d, f"threshold_{threshold}.toml")
        with open(name, "w") as f:
            f.write(f'[campaign]\nscenario = {json.dumps(base)}\nruns = 3\nseed = 1\n'
                    f'[settle]\nthreshold_deg = {threshold}\nwindow_s = 60.0\n')
        out = os.path.join(d, "out-" + threshold)
        p = run(args, [args.attsim, "campaign", name, "-o", out, "-q", "--no-plot"], expect=expect)
        if expect == 0:
            check([r["settled"] for r in rows(os.path.join(out, "summary.csv"))] == ["1"] * 3,
                  "threshold 180: every run settles")
        else:
            check("key 'settle.threshold_deg': must be in (0, 180] [deg], got 180.5" in p.stderr,
                  f"threshold 180.5: {p.stderr.strip()}")


def case_bad_file(args):
    first = read(args.file).splitlines()[0]
    key = first.replace("# expect-key: ", "")
    stem = os.path.basename(args.file)
    out = fresh(os.path.join(args.work, "bad", stem))
    p = run(args, [args.attsim, "campaign", args.file, "-o", out, "-q"], expect=1)
    lines = p.stderr.strip().splitlines()
    check(len(lines) == 1, f"expected one line on stderr, got {lines}")
    if key == "(syntax)":
        pattern = re.escape(stem) + r":\d+:\d+: TOML syntax error"
    else:
        pattern = re.escape(stem) + r":\d+:\d+: key '" + re.escape(key) + "'"
    check(re.search(pattern, lines[0]) is not None, f"stderr {lines[0]!r} does not match {pattern!r}")
    check(not os.path.exists(out), "a rejected campaign writes nothing")


def case_help(args):
    p = run(args, [args.attsim, "campaign", "--help"])
    check("MPI" in p.stdout, "--help says whether MPI is available")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--attsim", required=True)
    ap.add_argument("--src", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--mpiexec")
    ap.add_argument("--np", type=int, default=2)
    ap.add_argument("--file")
    args = ap.parse_args()
    args.work = os.path.join(args.work, args.case + (str(args.np) if args.case == "mpi" else "") +
                             ("-" + os.path.basename(args.file) if args.file else ""))
    try:
        globals()["case_" + args.case](args)
    except Failure as e:
        print(f"{args.case}: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
