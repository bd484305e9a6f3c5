#!/usr/bin/python3
"""instruction_budgets.py — enforces the Cortex-M4F instruction budgets (make bench-check, so make test).

Runs the M4F bench image (build/bench-m4f, built by make bench-build) under qemu-system-arm with the
project's counting plugin, as bench_report.py does, and checks each budgeted case. Instruction counts are
deterministic, so this is a check, not a timing. A goal that is met is the budget; a goal that is not met
is reported, and the case is held at a budget just above its measured count so that it cannot grow
unnoticed (docs/performance.md). Exits 1 when a case is over its budget or missing from the image.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_report import M4F_IGRF13_FIELD_GOAL, target_counts  # noqa: E402

# (kind, case, budget, goal, what): instructions per RK4 step ("step") or per IGRF-14 field evaluation
# ("field") in the M4F float image (host/bench/bench_cases.hpp, host/bench/target/bench_image.cpp).
BUDGETS = [
    ("step", "all", 1300, 1300, "all four torques, the compensated update included"),
    ("step", "rods4", 2580, 2000, "all four torques and four hysteresis rods in two identical pairs"),
    ("step", "rods4_distinct", 2970, 2000, "all four torques and four hysteresis rods on four axes"),
    ("field", "igrf13", M4F_IGRF13_FIELD_GOAL, M4F_IGRF13_FIELD_GOAL, "one IGRF-14 evaluation at degree 13"),
]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--host-build", default="build/host", help="host build directory (the plugin)")
    ap.add_argument("--m4f-build", default="build/bench-m4f", help="Cortex-M4F image build directory")
    a = ap.parse_args()
    plugin = os.path.abspath(os.path.join(a.host_build, "host", "bench", "libattsim_insn_count.so"))
    elf = os.path.join(a.m4f_build, "attsim_bench_image.elf")
    for path in (plugin, elf):
        if not os.path.exists(path):
            sys.exit(f"instruction_budgets.py: {path} is missing (make bench-build builds it)")
    counts = target_counts(elf, "mps2-an386", plugin)
    failed = False
    print("Cortex-M4F float, instructions (qemu TCG plugin): measured / budget, goal")
    for kind, case, budget, goal, what in BUDGETS:
        measured = counts.get((kind, case))
        if measured is None:
            print(f"  {kind} {case}: not in the image ({what})")
            failed = True
            continue
        over = measured > budget
        failed = failed or over
        goal_note = "goal met" if measured <= goal else f"goal {goal} not met, held"
        print(f"  {kind:5} {case:15} {measured:8.1f} / {budget:5}  {goal_note}{'  OVER BUDGET' if over else ''}"
              f"  ({what})")
    if failed:
        sys.exit("instruction_budgets.py: a case is over its budget (docs/performance.md says how they are set)")


if __name__ == "__main__":
    main()
