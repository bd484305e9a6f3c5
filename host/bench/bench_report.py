#!/usr/bin/python3
"""bench_report.py — runs attsim's benchmarks and writes out/bench.json (make bench; docs/performance.md).

Steps, each from the build directories make bench prepares:
  1. host: attsim_bench_step (Google Benchmark) with repetitions, randomly interleaved (so a change of
     the machine's load hits every benchmark alike); per benchmark the median CPU time per step [ns]
     and the spread (min, max, stddev) over the repetitions; ratios to Odeint and plain;
  2. flops: attsim_bench_flops (the counted operations of one step) and the machine's scalar throughput
     (the scalar/flops benchmark), hence the flop floor [ns] and how far the step is from it;
  3. targets: each bare-metal image under qemu-system-arm with the TCG plugin; instructions per step
     and per right-hand side, per torque set (the standard four and the passive-magnetic cases with four
     hysteresis rods), and per IGRF-14 field evaluation at degrees 4, 8, 13 (deterministic: the same on
     every run);
  4. work-precision: attsim_bench_work_precision, with the cost of each row from 1 and 3.
Prints the tables and writes one JSON object. Times are CPU times (the machine may be shared);
instruction counts do not depend on the load at all.
"""
import argparse
import json
import os
import platform
import re
import statistics
import shutil
import subprocess
import sys
import tempfile
import time

M4F_INSTRUCTION_GOAL = 2000  # issue 6: M4F float, all torques, instructions per step
M4F_IGRF13_FIELD_GOAL = 3000  # issue 15: M4F float, one IGRF-14 evaluation at degree 13, instructions
M4F_IGRF13_STEP_GOAL = 14000  # issue 15: M4F float, one RK4 step in IGRF-14 of degree 13 (all_inclined_igrf13)
HOST_IGRF13_STEP_GOAL_NS = 1500  # issue 15: host double, one RK4 step in IGRF-14 of degree 13
IGRF_DEGREES = (4, 8, 13)     # the field cases of the bench image (igrf<N>)
FLOOR_FACTOR_GOAL = 2.0      # issue 6: host double all torques within 2x of the flop floor

TARGETS = [  # (key prefix, build dir option, qemu machine, scalar)
    ("cortex-m4f", "m4f", "mps2-an386", "float"),
    ("cortex-m7", "m7", "mps2-an500", "double"),
]


def run(cmd, **kw):
    """Runs cmd, returns its CompletedProcess; exits with its output on failure."""
    p = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if p.returncode != 0:
        sys.stderr.write(p.stdout + p.stderr)
        sys.exit(f"bench_report: {' '.join(cmd)} failed with status {p.returncode}")
    return p


def machine():
    """What the host figures were measured on."""
    model = platform.processor() or "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    load = os.getloadavg() if hasattr(os, "getloadavg") else (0.0, 0.0, 0.0)
    return {"cpu": model, "cores": os.cpu_count(), "system": platform.platform(),
            "load_average_1min_at_start": round(load[0], 2)}


def run_json(make_cmd):
    """Runs make_cmd(path) with a temporary JSON output path; returns (CompletedProcess, the JSON written)."""
    with tempfile.NamedTemporaryFile(suffix=".json", delete=False) as tmp:
        path = tmp.name
    try:
        p = run(make_cmd(path))
        with open(path) as f:
            return p, json.load(f)
    finally:
        os.unlink(path)


def host_benchmarks(exe, repetitions, min_time):
    """Per benchmark name: median, min, max, stddev of the CPU time per iteration [ns]; and the probe."""
    p, data = run_json(lambda out: [exe, f"--benchmark_repetitions={repetitions}",
                                    f"--benchmark_min_time={min_time}", "--benchmark_display_aggregates_only=true",
                                    "--benchmark_enable_random_interleaving=true", f"--benchmark_out={out}",
                                    "--benchmark_out_format=json"])
    agreement = [l for l in p.stdout.splitlines() if l.startswith("agreement")]
    times, rates = {}, {}
    for b in data["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        name = b["run_name"]
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
        times.setdefault(name, []).append(b["cpu_time"] * scale)
        if "items_per_second" in b:
            rates.setdefault(name, []).append(b["items_per_second"])
    stats = {}
    for name, v in times.items():
        stats[name] = {"median": statistics.median(v), "min": min(v), "max": max(v),
                       "stddev": statistics.stdev(v) if len(v) > 1 else 0.0, "repetitions": len(v)}
    flops_per_ns = statistics.median(rates["scalar/flops"]) / 1e9
    return stats, flops_per_ns, agreement, data.get("context", {})


def target_counts(elf, qemu_machine, plugin):
    """Instructions per interval of a bench image: {(kind, case): per repetition}."""
    with tempfile.NamedTemporaryFile(suffix=".log", delete=False) as tmp:
        log = tmp.name
    p = run(["qemu-system-arm", "-M", qemu_machine, "-nographic", "-monitor", "none", "-serial", "none",
             "-semihosting-config", "enable=on,target=native", "-kernel", elf,
             "-plugin", plugin, "-d", "plugin", "-D", log])
    marks = {}
    with open(log) as f:
        for line in f:
            w = line.split()
            if w and w[0] == "attsim-insn-mark":
                marks[int(w[1])] = int(w[2])
    os.unlink(log)
    intervals = []
    for line in (p.stdout + p.stderr).splitlines():  # semihosting output may go to either
        w = line.split()
        if len(w) == 5 and w[0] == "interval":
            first = int(w[1])
            intervals.append((w[2], w[3], int(w[4]), marks[first + 1] - marks[first]))
    empty = next(d for kind, _, _, d in intervals if kind == "empty")
    return {(kind, case): (d - empty) / reps for kind, case, reps, d in intervals if kind != "empty"}


def table(title, header, rows):
    """Prints an aligned table."""
    print(f"\n{title}")
    widths = [max(len(str(x)) for x in col) for col in zip(header, *rows)]
    for r in [header] + rows:
        print("  ".join(str(x).rjust(w) if i else str(x).ljust(w) for i, (x, w) in enumerate(zip(r, widths))))


def work_precision_rows(rows):
    """One line per dt: the max errors of double, float with the plain update and float (compensated),
    with the cost of the double and float runs."""
    by = {(r["scalar"], r["dt_s"]): r for r in rows}
    out = []
    for dt in sorted({r["dt_s"] for r in rows}):
        d, fp, f = by[("double", dt)], by[("float_plain", dt)], by[("float", dt)]
        out.append([f"{dt:g}", f"{d['max_angle_error_rad']:.1e}", f"{fp['max_angle_error_rad']:.1e}",
                    f"{f['max_angle_error_rad']:.1e}", f"{d['steps']:,}", f"{d['host_ms']:.2g} / {f['host_ms']:.2g}",
                    f"{d['target_instructions']:.2g} / {f['target_instructions']:.2g}"])
    return out


def campaign_bench(host_build, bench_dir, runs):
    """attsim_bench_campaign over the example campaign, and `mpirun -np 1/2 attsim campaign` when built with MPI."""
    name = "host/examples/campaign/tumble_campaign.toml"
    exe = os.path.join(bench_dir, "attsim_bench_campaign")
    _, b = run_json(lambda out: [exe, name, str(runs), out])
    o, full = b["overhead"], b["full_runs"]
    steps = full["steps"]
    c = {"campaign": name, "runs": runs, "steps_per_run": o["steps_per_run"], "commands": {"bench": f"{exe} {name} {runs} OUT"},
         "simulation_us_per_run": o["simulation_us_per_run"],
         "overhead_us_per_run": o["setup_us_per_run"] + o["summary_us_per_run"], "overhead_fraction": o["overhead_fraction"],
         "schedule": {"full_static_s": full["threads2_static_s"], "full_dynamic_s": full["threads2_dynamic_s"],
                      "early_static_s": b["early_stop"]["threads2_static_s"],
                      "early_dynamic_s": b["early_stop"]["threads2_dynamic_s"]}}

    def figures(wall, cores, base=None, n=runs, n_steps=steps):
        return {"wall_s": round(wall, 4), "runs_per_s": n / wall, "steps_per_s_per_core": n_steps / wall / cores,
                "speedup": (base / wall) if base else 1.0}

    c["threads1"] = figures(full["threads1_s"], 1)
    c["threads2"] = figures(full["threads2_dynamic_s"], 2, full["threads1_s"])
    attsim = os.path.join(host_build, "bin", "attsim")
    mpirun = shutil.which("mpirun")
    help_text = run([attsim, "campaign", "--help"]).stdout
    if mpirun and "built with MPI" in help_text:
        env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
        # Whole processes, the launcher's start-up included, over 1000 runs (the example with its run count
        # raised: the smallest campaign a design review asks for), --threads 1 per rank.
        # The launcher's own cost is measured too, as the same command over one run per rank, so the
        # speed-up is also given net of it.
        walls, startup, mpi_runs = {}, {}, 1000
        campaign_dir = tempfile.mkdtemp()
        mpi_name = os.path.join(campaign_dir, "tumble_campaign_1000.toml")
        with open(name) as f:
            text = re.sub(r"(?m)^runs = \d+$", f"runs = {mpi_runs}", f.read(), count=1)
        scenario = os.path.abspath(os.path.join(os.path.dirname(name), "one_orbit.toml"))
        with open(mpi_name, "w") as f:
            f.write(text.replace('scenario = "one_orbit.toml"', f'scenario = "{scenario}"', 1))
        c["mpi_campaign"] = f"{name} with runs = {mpi_runs}"

        def median_wall(cmd):
            best = []
            for _ in range(3):
                with tempfile.TemporaryDirectory() as d:
                    cmd[-1] = os.path.join(d, "out")
                    t0 = time.monotonic()
                    run(cmd, env=env)
                    best.append(time.monotonic() - t0)
            return sorted(best)[1]

        for np_ in (1, 2):
            cmd = [mpirun, "--oversubscribe", "-np", str(np_), attsim, "campaign", mpi_name, "--runs", f"0:{mpi_runs}",
                   "--threads", "1", "-q", "--no-plot", "-o", "OUT"]
            c["commands"][f"mpi_np{np_}"] = " ".join(cmd)
            walls[np_] = median_wall(cmd)
            startup[np_] = median_wall(cmd[:8] + [f"0:{np_}"] + cmd[9:])
        shutil.rmtree(campaign_dir)
        c["mpi_runs"] = mpi_runs
        for np_ in (1, 2):  # steps are not counted across processes: runs/s only
            c[f"mpi_np{np_}"] = {"wall_s": round(walls[np_], 4), "runs_per_s": mpi_runs / walls[np_],
                                 "runs_per_s_per_core": mpi_runs / walls[np_] / np_, "speedup": walls[1] / walls[np_],
                                 "startup_s": round(startup[np_], 4),
                                 "speedup_net_of_startup": (walls[1] - startup[1]) / (walls[np_] - startup[np_])}
    c["goals"] = {"two_threads_ge_1.8x_one": {"value": round(c["threads2"]["speedup"], 2), "met": c["threads2"]["speedup"] >= 1.8},
                  "per_run_overhead_le_2pct": {"value": round(100 * c["overhead_fraction"], 3),
                                               "met": c["overhead_fraction"] <= 0.02}}
    if "mpi_np2" in c:
        c["goals"]["mpirun_np2_ge_1.8x_np1"] = {"value": round(c["mpi_np2"]["speedup"], 2), "met": c["mpi_np2"]["speedup"] >= 1.8}
        net = c["mpi_np2"]["speedup_net_of_startup"]
        c["goals"]["mpirun_np2_ge_1.8x_np1_net_of_startup"] = {"value": round(net, 2), "met": net >= 1.8}
    return c


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--host-build", default="build/host", help="host build directory (configured with ATTSIM_BUILD_BENCH=ON)")
    ap.add_argument("--m4f-build", default="build/bench-m4f", help="Cortex-M4F image build directory")
    ap.add_argument("--m7-build", default="build/bench-m7", help="Cortex-M7 image build directory")
    ap.add_argument("--m4f-igrf-build", default="build/bench-m4f-igrf",
                    help="Cortex-M4F image built with ATTSIM_BENCH_IGRF_STEP (the IGRF-14 step case)")
    ap.add_argument("--out", default="out/bench.json", help="JSON file to write")
    ap.add_argument("--repetitions", type=int, default=15, help="Google Benchmark repetitions")
    ap.add_argument("--min-time", type=float, default=0.1, help="[s] minimum time per repetition")
    ap.add_argument("--campaign-runs", type=int, default=40, help="one-orbit runs of the campaign bench")
    a = ap.parse_args()

    bench_dir = os.path.join(a.host_build, "host", "bench")
    result = {"machine": machine(), "commands": {}}

    # 1-2. Host timings, flops, floor.
    step_exe = os.path.join(bench_dir, "attsim_bench_step")
    stats, flops_per_ns, agreement, context = host_benchmarks(step_exe, a.repetitions, a.min_time)
    result["commands"]["host"] = (f"{step_exe} --benchmark_repetitions={a.repetitions} "
                                  f"--benchmark_min_time={a.min_time} --benchmark_enable_random_interleaving=true")
    result["machine"]["benchmark_context"] = {k: context.get(k) for k in ("host_name", "num_cpus", "mhz_per_cpu",
                                                                       "library_build_type") if k in context}
    for line in agreement:
        print(line)
    ns, spread, ratios = {}, {}, {}
    for name, s in sorted(stats.items()):
        if name.startswith("scalar/"):
            continue
        impl, scalar, mix = name.split("/")
        key = f"{scalar}_{mix}" if impl == "attsim" else f"{impl}_{scalar}_{mix}"
        ns[key] = round(s["median"], 2)
        spread[key] = {k: round(v, 2) if isinstance(v, float) else v for k, v in s.items() if k != "median"}
    for key in [k for k in ns if k.startswith(("double_", "float_")) and f"odeint_{k}" in ns]:
        ratios[f"{key}_vs_odeint"] = round(ns[key] / ns[f"odeint_{key}"], 3)
        ratios[f"{key}_vs_plain"] = round(ns[key] / ns[f"plain_{key}"], 3)
    result["host_ns_per_step"] = ns
    result["host_ns_per_step_spread"] = spread
    result["host_ratios"] = ratios

    flops_exe = os.path.join(bench_dir, "attsim_bench_flops")
    _, flops = run_json(lambda out: [flops_exe, out])
    result["commands"]["flops"] = flops_exe
    result["flops_per_step"] = {k: v["step"]["flops"] for k, v in flops.items()}
    result["flops_per_rhs"] = {k: v["rhs"]["flops"] for k, v in flops.items()}
    result["flop_counts"] = flops
    result["scalar_throughput_flops_per_ns"] = round(flops_per_ns, 3)
    floor = {}
    for mix in ("gg", "all", "all_inclined"):
        floor_ns = flops[mix]["step"]["flops"] / flops_per_ns
        floor[f"double_{mix}"] = {"floor_ns": round(floor_ns, 2), "measured_ns": ns[f"double_{mix}"],
                                  "measured_over_floor": round(ns[f"double_{mix}"] / floor_ns, 2)}
    result["flop_floor"] = floor

    # 3. Targets.
    plugin = os.path.abspath(os.path.join(bench_dir, "libattsim_insn_count.so"))
    insns, rhs, field = {}, {}, {}
    builds = {"m4f": a.m4f_build, "m7": a.m7_build}
    for prefix, opt, qemu_machine, scalar in TARGETS:
        elf = os.path.join(builds[opt], "attsim_bench_image.elf")
        counts = target_counts(elf, qemu_machine, plugin)
        result["commands"][prefix] = (f"qemu-system-arm -M {qemu_machine} -nographic -monitor none -serial none "
                                      f"-semihosting-config enable=on,target=native -kernel {elf} "
                                      f"-plugin {plugin} -d plugin -D LOG")
        for (kind, case), v in counts.items():
            {"step": insns, "rhs": rhs, "field": field}[kind][f"{prefix}_{scalar}_{case}"] = round(v, 1)
    # The IGRF-14 degree-13 step has an image of its own (host/bench/target/bench_image.cpp): only its
    # igrf13 step case is taken from it.
    igrf_elf = os.path.join(a.m4f_igrf_build, "attsim_bench_image.elf")
    result["commands"]["cortex-m4f_igrf_step"] = result["commands"]["cortex-m4f"].replace(
        os.path.join(a.m4f_build, "attsim_bench_image.elf"), igrf_elf)
    for (kind, case), v in target_counts(igrf_elf, "mps2-an386", plugin).items():
        if kind == "step" and case.endswith("_igrf13"):
            insns[f"cortex-m4f_float_{case}"] = round(v, 1)
    result["target_instructions_per_step"] = insns
    result["target_instructions_per_rhs"] = rhs
    result["target_instructions_per_field_evaluation"] = field

    # 4. Work-precision.
    wp_exe = os.path.join(bench_dir, "attsim_bench_work_precision")
    _, wp = run_json(lambda out: [wp_exe, out])
    result["commands"]["work_precision"] = wp_exe
    for r in wp["rows"]:
        if r["scalar"] == "float_plain":  # the baseline update: an error column, not a product to cost
            continue
        r["host_ms"] = round(r["steps"] * ns[f"{r['scalar']}_{r['case']}"] / 1e6, 3)
        target = "cortex-m4f_float" if r["scalar"] == "float" else "cortex-m7_double"
        r["target"] = target.split("_")[0]
        r["target_instructions"] = round(r["steps"] * insns[f"{target}_{r['case']}"])
    result["work_precision"] = wp

    # 5. Campaigns: threads, schedules, per-run overhead; MPI ranks when attsim has MPI.
    campaign = campaign_bench(a.host_build, bench_dir, a.campaign_runs)
    result["campaign"] = campaign
    result["commands"]["campaign"] = campaign.pop("commands")

    # Goals of issue 6.
    m4f_all = insns["cortex-m4f_float_all"]
    result["goals"] = {
        "m4f_float_all_instructions_le_2000": {"value": m4f_all, "met": m4f_all <= M4F_INSTRUCTION_GOAL},
        "host_double_all_not_slower_than_odeint": {"ratio": ratios["double_all_vs_odeint"],
                                                   "met": ns["double_all"] <= ns["odeint_double_all"]},
        "host_double_all_within_2x_flop_floor": {"ratio": floor["double_all"]["measured_over_floor"],
                                                 "met": floor["double_all"]["measured_over_floor"] <= FLOOR_FACTOR_GOAL},
    }
    m4f_igrf13 = field["cortex-m4f_float_igrf13"]
    result["goals"]["m4f_float_igrf13_field_instructions_le_3000"] = {
        "value": m4f_igrf13, "met": m4f_igrf13 <= M4F_IGRF13_FIELD_GOAL}
    host_igrf13_step = ns["double_all_inclined_igrf13"]
    result["goals"]["host_double_igrf13_step_le_1500_ns"] = {
        "value": host_igrf13_step, "met": host_igrf13_step <= HOST_IGRF13_STEP_GOAL_NS}
    m4f_igrf13_step = insns["cortex-m4f_float_all_inclined_igrf13"]
    result["goals"]["m4f_float_igrf13_step_instructions_le_14000"] = {
        "value": m4f_igrf13_step, "met": m4f_igrf13_step <= M4F_IGRF13_STEP_GOAL}

    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out + ".tmp", "w") as f:
        json.dump(result, f, indent=1)
        f.write("\n")
    os.replace(a.out + ".tmp", a.out)

    # Tables.
    rows = []
    for scalar in ("double", "float"):
        for mix in ("gg", "all", "all_inclined"):
            k = f"{scalar}_{mix}"
            rows.append([f"{scalar} {mix}", f"{ns[k]:.1f}", f"{spread[k]['min']:.1f}-{spread[k]['max']:.1f}",
                         f"{ns['odeint_' + k]:.1f}", f"{ns['plain_' + k]:.1f}",
                         f"{ratios[k + '_vs_odeint']:.2f}", f"{ratios[k + '_vs_plain']:.2f}"])
    table(f"host: ns per RK4 step, median CPU time of {a.repetitions} repetitions ({result['machine']['cpu']}, "
          f"load {result['machine']['load_average_1min_at_start']})",
          ["case", "attsim", "min-max", "odeint", "plain", "/odeint", "/plain"], rows)
    table("host: one right-hand-side evaluation, all torques (median CPU ns)",
          ["scalar", "independent (throughput)", "chained (latency)", "4 x chained", "attsim step"],
          [[s, f"{ns[f'rhs-independent_{s}_all']:.1f}", f"{ns[f'rhs-chained_{s}_all']:.1f}",
            f"{4 * ns[f'rhs-chained_{s}_all']:.1f}", f"{ns[f'{s}_all']:.1f}"] for s in ("double", "float")])
    table(f"flop floor: counted flops / scalar throughput {flops_per_ns:.2f} flop/ns",
          ["case", "flops/step", "floor ns", "attsim ns", "attsim/floor"],
          [[f"double {m}", f"{flops[m]['step']['flops']:.0f}", f"{floor['double_' + m]['floor_ns']:.1f}",
            f"{floor['double_' + m]['measured_ns']:.1f}", f"{floor['double_' + m]['measured_over_floor']:.2f}"]
           for m in ("gg", "all", "all_inclined")])
    cases = ["none", "gg", "magnet", "shell", "aero", "all", "all_inclined"]
    table("targets: instructions per RK4 step (per right-hand side), qemu TCG plugin",
          ["case"] + [f"{p} {s}" for p, _, _, s in TARGETS],
          [[c] + [f"{insns[f'{p}_{s}_{c}']:.0f} ({rhs[f'{p}_{s}_{c}']:.0f})" for p, _, _, s in TARGETS]
           for c in cases])
    m4f_step = "cortex-m4f_float_"
    passive = [k[len(m4f_step):] for k in insns if k.startswith(m4f_step + "rods")]  # in the image's order
    table("passive-magnetic set, four hysteresis rods (rod capacity 8): instructions per RK4 step (per right-hand "
          "side), qemu TCG plugin; host ns per step (median CPU)",
          ["case"] + [f"{p} {s}" for p, _, _, s in TARGETS] + ["host double ns", "host float ns"],
          [[c] + [f"{insns[f'{p}_{s}_{c}']:.0f} ({rhs[f'{p}_{s}_{c}']:.0f})" for p, _, _, s in TARGETS]
           + [f"{ns[f'{s}_{c}']:.1f}" for s in ("double", "float")] for c in passive])
    print("targets: Cortex-M4F float, one RK4 step in IGRF-14 of degree 13 (all_inclined_igrf13, its own image): "
          f"{insns['cortex-m4f_float_all_inclined_igrf13']:.0f} instructions; host (median CPU ns): "
          f"double {ns['double_all_inclined_igrf13']:.0f}, float {ns['float_all_inclined_igrf13']:.0f}\n")
    table("targets: instructions per IGRF-14 field evaluation B_E(r_E), qemu TCG plugin; host ns (median CPU)",
          ["degree"] + [f"{p} {s}" for p, _, _, s in TARGETS] + ["host double ns", "host float ns"],
          [[str(n)] + [f"{field[f'{p}_{s}_igrf{n}']:.0f}" for p, _, _, s in TARGETS]
           + [f"{ns.get(f'field_{s}_igrf{n}', float('nan')):.1f}" for s in ("double", "float")]
           for n in IGRF_DEGREES])
    table(f"work-precision: default satellite, all torques, {wp['duration_s']:.0f} s, reference self-check "
          f"{wp['reference_self_check_rad']['all']:.1e} rad",
          ["dt [s]", "double [rad]", "float plain [rad]", "float [rad]", "steps", "host ms (double / float)",
           "M7 / M4F instructions"], work_precision_rows(wp["rows"]))
    c = campaign
    rows = [["1 thread", f"{c['threads1']['runs_per_s']:.1f}", f"{c['threads1']['steps_per_s_per_core']:.3g}", "1.00"],
            ["2 threads", f"{c['threads2']['runs_per_s']:.1f}", f"{c['threads2']['steps_per_s_per_core']:.3g}",
             f"{c['threads2']['speedup']:.2f}"]]
    table(f"campaign: {c['runs']} one-orbit runs of {c['campaign']} ({c['steps_per_run']:.0f} steps each), wall time",
          ["workers", "runs/s", "steps/s per core", "speedup"], rows)
    if "mpi_np1" in c:
        table(f"campaign: mpirun, {c['mpi_runs']} runs, one thread per rank, whole processes (start-up included)",
              ["ranks", "runs/s", "runs/s per core", "speedup", "start-up [s]", "speedup net of start-up"],
              [[str(n), f"{c[f'mpi_np{n}']['runs_per_s']:.1f}", f"{c[f'mpi_np{n}']['runs_per_s_per_core']:.1f}",
                f"{c[f'mpi_np{n}']['speedup']:.2f}", f"{c[f'mpi_np{n}']['startup_s']:.2f}",
                f"{c[f'mpi_np{n}']['speedup_net_of_startup']:.2f}"] for n in (1, 2)])
    table("campaign: static against dynamic distribution on 2 threads (wall s)",
          ["runs", "static", "dynamic"],
          [["full length", f"{c['schedule']['full_static_s']:.3f}", f"{c['schedule']['full_dynamic_s']:.3f}"],
           ["stop once settled", f"{c['schedule']['early_static_s']:.3f}", f"{c['schedule']['early_dynamic_s']:.3f}"]])
    print(f"campaign: per-run overhead {c['overhead_us_per_run']:.1f} us = {100 * c['overhead_fraction']:.2f} % of a "
          f"one-orbit run ({c['simulation_us_per_run'] / 1000:.2f} ms)")
    for name, g in c["goals"].items():
        print(f"  {name}: {g['value']} -> {'met' if g['met'] else 'NOT met'}")

    print("\ngoals (issues 6 and 15):")
    for name, g in result["goals"].items():
        figure = g.get("value", g.get("ratio"))
        print(f"  {name}: {figure} -> {'met' if g['met'] else 'NOT met'}")
    print(f"\nwrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
