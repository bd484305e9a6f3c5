#!/usr/bin/python3
"""check_image.py — checks a linked attsim target program and measures what the firmware costs in it.

Check mode (run by the build after each link, tests/cross/CMakeLists.txt):
  check_image.py --target T --scalar S --elf PROG --map PROG.map --nm NM --ci-dir DIR --probe OBJ
                 (--whole-image | --archive libattsim.a) [--budget key=value ...] [--goal key=value ...]
                 [--forbid-double] [--config NAME --root FUNCTION --state-part PART] --json OUT
  --config names the firmware configuration of the row (default "standard": the simulator, its root
  attsim_step_<s> and state part "simulator"; "igrf13": the IGRF-14 C API, root attsim_igrf_field_<s>,
  state part "igrf13").
  * forbidden symbols: the program (--whole-image: a static image, every symbol it holds; otherwise the
    firmware archive's own references) must not contain malloc/free/sbrk, operator new/delete, __cxa_*,
    unwinding, abort; with --forbid-double not a single double-precision helper (__aeabi_d*, *df*).
  * firmware size: .text (code + read-only data, including .data.rel.ro), .data, .bss of the input
    sections that came from libattsim.a, summed from the linker map (only what the linker kept, after
    --gc-sections).
  * state: sizeof(attsim::Simulator<S>) and its parts, from the symbol sizes of the size probe object.
  * stack: worst-case stack of attsim_step_<s> from GCC's -fcallgraph-info=su call graph (.ci files):
    own frame + deepest callee, recursively; library functions outside the firmware (sqrtf, sinf, ...)
    have no frame information and are listed.
  * budgets: every --budget key=value ([bytes]; keys text, data, bss, state, stack) is enforced; a
    --goal key=value is only reported (marked "not met" when missed).
  Prints the figures as a table, writes them as JSON, exits 1 on any violation.

Table mode (make cross, after the tests): check_image.py --table JSON... [--markdown]
  Prints every target's figures side by side, with the stack the bare-metal images measured by
  painting when their golden run left its output next to the JSON (golden_<scalar>.out).
"""
import argparse
import json
import os
import re
import subprocess
import sys

# Symbols a firmware program must not contain, with the reason.
FORBIDDEN = [
    (r"^(malloc|free|calloc|realloc|memalign|aligned_alloc|posix_memalign|_malloc_r|_free_r|"
     r"_calloc_r|_realloc_r)$", "heap"),
    (r"^_?sbrk(_r)?$", "heap (sbrk)"),
    (r"^_Zn[wa]", "operator new"),
    (r"^_Zd[la]", "operator delete"),
    (r"^__cxa_", "C++ runtime (__cxa_*)"),
    (r"^(_Unwind_|__gxx_personality|__aeabi_unwind_cpp_pr|__cxa_begin_catch)", "unwinding"),
    (r"^(abort|_abort)$", "abort"),
]
# Double-precision helpers of the Arm EABI and of libgcc (arithmetic, compare, conversion to/from double).
DOUBLE_HELPERS = r"^(__aeabi_d\w+|__aeabi_\w+2d|__\w*df\d?)$"


def run(cmd):
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


def symbols(nm, elf):
    """Every symbol the program defines or needs (a dynamically linked program's libc calls are undefined
    references), without version suffixes. Weak undefined references are left out: they are the C
    runtime's optional hooks (crtbegin's __cxa_finalize in a Linux executable), used only if defined."""
    names = set()
    for line in run([nm, elf]).splitlines():
        parts = line.split()
        if len(parts) == 2 and parts[0] in ("w", "v"):
            continue
        if len(parts) >= 2:
            names.add(parts[-1].split("@")[0])
    return names


def map_sizes(map_path):
    """Bytes of .text/.data/.bss per origin ('firmware' = libattsim.a or libattsim_closed_loop.a,
    'runtime' = other libraries,
    'program' = the program's own objects) of the input sections the linker kept."""
    sizes = {o: {"text": 0, "data": 0, "bss": 0} for o in ("firmware", "runtime", "program")}
    in_memory_map = False
    pending = None  # an input section name whose address and size are on the next line
    entry = re.compile(r"^\s+0x[0-9a-fA-F]+\s+0x([0-9a-fA-F]+)\s+(\S.*)$")
    with open(map_path, encoding="utf-8", errors="replace") as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("Linker script and memory map"):
                in_memory_map = True
                continue
            if not in_memory_map:
                continue
            m = re.match(r"^ (\.\S+|COMMON)(.*)$", line)
            if m:
                name, rest = m.group(1), m.group(2)
                if not rest.strip():
                    pending = name
                    continue
                e = entry.match(rest)
                pending = None
                if not e:
                    continue
                add_section(sizes, name, int(e.group(1), 16), e.group(2))
                continue
            if pending is not None:
                e = entry.match(line)
                if e:
                    add_section(sizes, pending, int(e.group(1), 16), e.group(2))
                pending = None
    return sizes


def add_section(sizes, name, size, origin):
    if size == 0 or name.startswith((".debug", ".comment", ".ARM.attributes", ".note", ".gnu_debug",
                                     ".stab", ".gnu.build.attributes")):
        return
    if name.startswith((".bss", ".tbss")) or name == "COMMON":
        kind = "bss"
    elif name.startswith(".data.rel.ro"):
        kind = "text"  # tables of pointers in position-independent code: read-only after relocation
    elif name.startswith((".data", ".tdata")):
        kind = "data"
    else:
        kind = "text"  # code, read-only data, tables: flash
    if re.search(r"libattsim(_closed_loop)?\.a\(", origin):
        who = "firmware"
    elif re.search(r"lib[^/()]*\.(a|so)(\(|$)", origin) or "crt" in os.path.basename(origin.split("(")[0]):
        who = "runtime"
    else:
        who = "program"
    sizes[who][kind] += size


def probe_sizes(nm, obj):
    """Symbol sizes of the size probe: {part: bytes}."""
    sizes = {}
    for line in run([nm, "-S", "--defined-only", obj]).splitlines():
        parts = line.split()
        if len(parts) == 4 and parts[3].startswith("attsim_probe_"):
            sizes[parts[3][len("attsim_probe_"):]] = int(parts[1], 16)
    return sizes


def read_call_graph(ci_dir):
    """Nodes {title: (bytes or None, label)} and edges {title: set(callee)} of every .ci file under ci_dir."""
    nodes, edges = {}, {}
    node_re = re.compile(r'^node: \{ title: "([^"]+)" label: "([^"]*)"(.*)\}$')
    edge_re = re.compile(r'^edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
    for root, _, files in os.walk(ci_dir):
        for name in files:
            if not name.endswith(".ci"):
                continue
            with open(os.path.join(root, name), encoding="utf-8", errors="replace") as f:
                for line in f:
                    m = node_re.match(line.strip())
                    if m:
                        title, label, rest = m.groups()
                        s = re.search(r"\\n(\d+) bytes \((\w+)", label)
                        if s:
                            qualifier = s.group(2)
                            nodes[title] = (int(s.group(1)) if qualifier == "static" else None, label)
                        elif title not in nodes:
                            nodes[title] = ("external", label)
                        continue
                    m = edge_re.match(line.strip())
                    if m:
                        edges.setdefault(m.group(1), set()).add(m.group(2))
    return nodes, edges


def worst_stack(nodes, edges, root):
    """(bytes, path, externals) of the deepest call chain from root; bytes None if unbounded."""
    externals = set()
    memo = {}

    def visit(title, active):
        if title in active:
            return None, [title + " (recursion)"]
        if title in memo:
            return memo[title]
        own, _ = nodes.get(title, ("external", ""))
        if own == "external":
            externals.add(title)
            memo[title] = (0, [title + " (library)"])
            return memo[title]
        if own is None:
            return None, [title + " (dynamic frame)"]
        best, best_path = 0, []
        for callee in sorted(edges.get(title, ())):
            b, p = visit(callee, active | {title})
            if b is None:
                return None, [title] + p
            if b > best:
                best, best_path = b, p
        memo[title] = (own + best, [title] + best_path)
        return memo[title]

    total, path = visit(root, frozenset())
    return total, path, sorted(externals)


def demangled_path(path, nodes):
    out = []
    for title in path:
        base = title.split(" (")[0]
        lines = nodes.get(base, (0, base))[1].split("\\n")
        label = lines[0]
        if not label or label[0] in ")>":  # GCC labels some lambdas by their template arguments only
            label = "lambda at " + (os.path.basename(lines[1]) if len(lines) > 1 else base)
        label = re.sub(r"\[with .*", "", label)
        while True:  # collapse template arguments, innermost first
            shorter = re.sub(r"<[^<>]*>", "‹›", label)
            if shorter == label:
                break
            label = shorter
        label = label.replace("‹›", "<…>")
        own = nodes.get(base, (None,))[0]
        out.append(f"{label.strip()} [{own if isinstance(own, int) else '-'}]")
    return out


def check(args):
    problems = []
    # A static (bare-metal) image is checked whole; a dynamically linked program's C runtime is the
    # system's (glibc's _start references abort), so there the firmware's own needs are checked.
    names = symbols(args.nm, args.elf if args.whole_image else args.archive)
    for pattern, reason in FORBIDDEN:
        hits = sorted(s for s in names if re.match(pattern, s))
        if hits:
            problems.append(f"forbidden symbols ({reason}): {' '.join(hits)}")
    double_helpers = sorted(s for s in names if re.match(DOUBLE_HELPERS, s))
    if args.forbid_double and double_helpers:
        problems.append("double-precision helpers in a float build: " + " ".join(double_helpers))

    sizes = map_sizes(args.map)
    probe = probe_sizes(args.nm, args.probe)
    nodes, edges = read_call_graph(args.ci_dir)
    root = args.root or f"attsim_step_{args.scalar[0]}"
    if root not in nodes:
        problems.append(f"{root} not found in the call graph under {args.ci_dir} (was -fcallgraph-info=su used?)")
        stack, path, externals = None, [], []
    else:
        stack, path, externals = worst_stack(nodes, edges, root)
    if stack is None and root in nodes:
        problems.append("the stack of a step is unbounded: " + " -> ".join(path))

    figures = {
        "target": args.target, "scalar": args.scalar, "config": args.config, "root": root,
        "text": sizes["firmware"]["text"], "data": sizes["firmware"]["data"], "bss": sizes["firmware"]["bss"],
        "runtime_text": sizes["runtime"]["text"], "runtime_data": sizes["runtime"]["data"],
        "runtime_bss": sizes["runtime"]["bss"],
        "program_text": sizes["program"]["text"],
        "state": probe.get(args.state_part), "state_parts": probe,
        "stack": stack, "stack_path": demangled_path(path, nodes), "stack_externals": externals,
        "double_helpers": len(double_helpers), "budgets": {},
    }
    figures["goals"] = {}
    for option, kind in ((args.budget, "budgets"), (args.goal, "goals")):
        for item in option or []:
            key, _, value = item.partition("=")
            if key not in ("text", "data", "bss", "state", "stack") or not value.isdigit():
                problems.append(f"bad --{kind[:-1]} '{item}': expected text|data|bss|state|stack=<bytes>")
                continue
            figures[kind][key] = int(value)
    for key, limit in figures["budgets"].items():
        measured = figures[key]
        if measured is None or measured > limit:
            problems.append(f"{key} budget exceeded: {measured} B > {limit} B")

    print_check(figures)
    with open(args.json + ".tmp", "w", encoding="utf-8") as f:
        json.dump(figures, f, indent=1)
    os.replace(args.json + ".tmp", args.json)
    for p in problems:
        print(f"attsim image check ({args.target}, {args.scalar}): FAIL: {p}", file=sys.stderr)
    return 1 if problems else 0


def fmt_budget(figures, key):
    """'measured / budget' and, when a goal is set and missed, '(goal G not met)'."""
    value = figures[key]
    limit = figures["budgets"].get(key)
    goal = figures.get("goals", {}).get(key)
    text = "?" if value is None else str(value)
    if limit is not None:
        text += f" / {limit}"
    if goal is not None and (value is None or value > goal):
        text += f" (goal {goal} not met)"
    return text


def print_check(f):
    print(f"attsim image check: {f['target']} ({f['scalar']}, {f.get('config', 'standard')}) — firmware in the"
          " linked program, bytes (measured / enforced budget)")
    rows = [("text (code + rodata)", fmt_budget(f, "text")), (".data", fmt_budget(f, "data")),
            (".bss", fmt_budget(f, "bss")),
            ("state: " + (f"sizeof(Simulator<{f['scalar']}>)" if f.get("config", "standard") == "standard"
                          else "the model's storage"), fmt_budget(f, "state")),
            (f"stack of {f.get('root', 'a step')} (call graph)", fmt_budget(f, "stack")),
            ("C runtime text/data/bss", f"{f['runtime_text']}/{f['runtime_data']}/{f['runtime_bss']}"),
            ("double-precision helpers", str(f["double_helpers"]))]
    for name, value in rows:
        print(f"  {name:<34} {value}")
    parts = f["state_parts"]
    if parts:
        print("  state parts: " + ", ".join(f"{k} {v}" for k, v in sorted(parts.items()) if k != "simulator"))
    if f["stack_path"]:
        print("  deepest step path [frame bytes]: " + " -> ".join(f["stack_path"]))
    if f["stack_externals"]:
        print("  library calls on the step's paths (frames not in the call graph): "
              + " ".join(f["stack_externals"]))


def painted_stack(json_path, scalar):
    out = os.path.join(os.path.dirname(json_path), f"golden_{scalar}.out")
    if not os.path.exists(out):
        return None
    with open(out, encoding="utf-8") as f:
        m = re.search(r"stack of one step \(painted[^:]*: (\d+) B", f.read())
    return int(m.group(1)) if m else None


def fmt_painted(figures, painted):
    """The painted stack with its goal mark (the image itself enforces its limit)."""
    if painted is None:
        return "-"
    goal = figures.get("goals", {}).get("stack")
    return str(painted) + (f" (goal {goal} not met)" if goal is not None and painted > goal else "")


def table(paths, markdown):
    rows = []
    for p in paths:
        with open(p, encoding="utf-8") as f:
            fig = json.load(f)
        config = fig.get("config", "standard")
        painted = painted_stack(p, fig["scalar"]) if config == "standard" else None
        rows.append([fig["target"], fig["scalar"], config, fmt_budget(fig, "text"), fmt_budget(fig, "data"),
                     fmt_budget(fig, "bss"), fmt_budget(fig, "state"), fmt_budget(fig, "stack"),
                     fmt_painted(fig, painted), str(fig["runtime_text"])])
    head = ["target", "scalar", "config", "text", "data", "bss", "state", "stack (graph)", "stack (painted)",
            "C runtime text"]
    if markdown:
        print("| " + " | ".join(head) + " |")
        print("|" + "|".join("---" for _ in head) + "|")
        for r in rows:
            print("| " + " | ".join(r) + " |")
    else:
        widths = [max(len(x) for x in col) for col in zip(head, *rows)]
        print("attsim firmware per target [bytes] (measured / budget where one is enforced)")
        for r in [head] + rows:
            print("  " + "  ".join(x.ljust(w) for x, w in zip(r, widths)))
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--table", nargs="+", metavar="JSON")
    ap.add_argument("--markdown", action="store_true")
    ap.add_argument("--target")
    ap.add_argument("--scalar", choices=["float", "double"])
    ap.add_argument("--elf")
    ap.add_argument("--map")
    ap.add_argument("--nm")
    ap.add_argument("--ci-dir")
    ap.add_argument("--probe")
    ap.add_argument("--budget", action="append", help="key=bytes, enforced")
    ap.add_argument("--goal", action="append", help="key=bytes, reported when missed")
    ap.add_argument("--forbid-double", action="store_true")
    ap.add_argument("--archive", help="libattsim.a: its references are checked when not --whole-image")
    ap.add_argument("--whole-image", action="store_true", help="check every symbol of the (static) image")
    ap.add_argument("--config", default="standard", help="configuration the row describes")
    ap.add_argument("--root", help="call-graph root of the stack figure (default attsim_step_<s>)")
    ap.add_argument("--state-part", default="simulator", help="size-probe part reported as the state")
    ap.add_argument("--json")
    args = ap.parse_args()
    if args.table:
        return table(args.table, args.markdown)
    missing = [k for k in ("target", "scalar", "elf", "map", "nm", "ci_dir", "probe", "json") if not getattr(args, k)]
    if not args.whole_image and not args.archive:
        missing.append("archive")
    if missing:
        ap.error("check mode needs --" + ", --".join(m.replace("_", "-") for m in missing))
    return check(args)


if __name__ == "__main__":
    sys.exit(main())
