#!/usr/bin/python3
"""interrupt_test.py ATTSIM SCENARIO WORKDIR — SIGINT and SIGTERM in the middle of `attsim simulate`.

SCENARIO must run far longer than the test (minutes). Each case starts the run, waits until it has
written rows, sends the signal and checks what contract 3 promises: exit status 128 + signal, a last
line on stderr that says truthfully what was written, and with -o neither the file nor its temporary
left behind. Exit status 0 when every case holds, 1 (with the reasons) otherwise."""
import glob
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time

WAIT_S = 60.0  # longest wait for rows to appear, and for the run to end after the signal


def start(argv):
    return subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE)


def collect(stream, sink):
    """Reads stream to its end into the bytearray sink (so that the run never blocks on a full pipe)."""
    for chunk in iter(lambda: stream.read1(65536), b""):
        sink.extend(chunk)


def wait_until(predicate, proc):
    deadline = time.monotonic() + WAIT_S
    while time.monotonic() < deadline:
        if predicate():
            return True
        if proc.poll() is not None:
            return False
        time.sleep(0.02)
    return False


def finish(proc, readers):
    try:
        proc.wait(timeout=WAIT_S)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
        return False
    for t in readers:
        t.join()
    return True


def to_file_case(attsim, scenario, work, signum):
    """simulate -o FILE interrupted: status 128 + signum, "nothing was written", no file, no temporary."""
    errors = []
    directory = os.path.join(work, "to_file_" + signal.Signals(signum).name)
    shutil.rmtree(directory, ignore_errors=True)
    os.makedirs(directory)
    target = os.path.join(directory, "run.csv")
    proc = start([attsim, "simulate", scenario, "-o", target, "--quiet"])
    out, err = bytearray(), bytearray()
    readers = [threading.Thread(target=collect, args=(proc.stdout, out)),
               threading.Thread(target=collect, args=(proc.stderr, err))]
    for t in readers:
        t.start()
    partial = os.path.join(directory, ".run.csv.partial-*")
    grown = wait_until(lambda: any(os.path.getsize(p) > 4096 for p in glob.glob(partial)), proc)
    if not grown:
        proc.kill()
    else:
        proc.send_signal(signum)
    if not finish(proc, readers):
        return ["did not end within %.0f s of %s" % (WAIT_S, signal.Signals(signum).name)]
    if not grown:
        return ["the run ended (status %d) before its temporary grew: %s" % (proc.returncode, err.decode())]
    name = signal.Signals(signum).name
    if proc.returncode != 128 + signum:
        errors.append("%s: exit status %d, expected %d" % (name, proc.returncode, 128 + signum))
    lines = err.decode().splitlines()
    expected = "attsim simulate: interrupted by %s; nothing was written" % name
    if not lines or not lines[-1].startswith(expected):
        errors.append("%s: last stderr line %r does not start with %r" % (name, lines[-1] if lines else "", expected))
    if os.path.exists(target):
        errors.append("%s: %s exists" % (name, target))
    left = glob.glob(os.path.join(directory, ".*")) + glob.glob(os.path.join(directory, "*"))
    if left:
        errors.append("%s: left behind: %s" % (name, left))
    print("%s to a file: exit %d, stderr: %s" % (name, proc.returncode, lines[-1] if lines else ""))
    return errors


def to_stdout_case(attsim, scenario):
    """simulate to stdout interrupted: status 130, and the rows and last time stderr states are stdout's."""
    errors = []
    proc = start([attsim, "simulate", scenario, "--quiet"])
    out, err = bytearray(), bytearray()
    readers = [threading.Thread(target=collect, args=(proc.stdout, out)),
               threading.Thread(target=collect, args=(proc.stderr, err))]
    for t in readers:
        t.start()
    grown = wait_until(lambda: out.count(b"\n") > 100, proc)
    if grown:
        proc.send_signal(signal.SIGINT)
    else:
        proc.kill()
    if not finish(proc, readers):
        return ["did not end within %.0f s of SIGINT" % WAIT_S]
    if not grown:
        return ["the run ended (status %d) before it wrote 100 rows: %s" % (proc.returncode, err.decode())]
    if proc.returncode != 130:
        errors.append("stdout: exit status %d, expected 130" % proc.returncode)
    lines = err.decode().splitlines()
    last = lines[-1] if lines else ""
    m = re.match(r"attsim simulate: interrupted by SIGINT; standard output has the CSV header and (\d+) rows?, "
                 r"up to t = (\S+) s$", last)
    rows = out.decode().splitlines()
    if not m:
        errors.append("stdout: last stderr line %r does not state rows and time" % last)
    else:
        claimed_rows, claimed_t = int(m.group(1)), float(m.group(2))
        if len(rows) - 1 != claimed_rows:
            errors.append("stdout: stderr claims %d rows, stdout has %d" % (claimed_rows, len(rows) - 1))
        t_last = float(rows[-1].split(",")[0])
        if abs(t_last - claimed_t) > 1e-8 * max(1.0, abs(t_last)):
            errors.append("stdout: stderr claims t = %r, the last row has t = %r" % (claimed_t, t_last))
        if len(rows[-1].split(",")) != len(rows[0].split(",")):
            errors.append("stdout: the last row is incomplete: %r" % rows[-1])
    print("SIGINT to stdout: exit %d, %d lines on stdout, stderr: %s" % (proc.returncode, len(rows), last))
    return errors


def main(attsim, scenario, work):
    os.makedirs(work, exist_ok=True)
    errors = to_file_case(attsim, scenario, work, signal.SIGINT)
    errors += to_file_case(attsim, scenario, work, signal.SIGTERM)
    errors += to_stdout_case(attsim, scenario)
    for e in errors:
        print("FAIL: " + e)
    return 1 if errors else 0


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit("usage: interrupt_test.py ATTSIM SCENARIO WORKDIR")
    sys.exit(main(*sys.argv[1:]))
