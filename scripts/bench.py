#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""make bench: how fast the simulator runs, measured, into docs/performance.md.

Every figure is results per second, the median of --reps runs of the same
vectors in this one invocation, so ratios between figures are measured on the
same machine at the same time.  What it runs:

  polardot-bench            golden model, bare loops, sweep and checking
                            benches, VCD and FST on, 1 and 2 threads
  polardot-bench-variant-*  the pipelined block built with other Verilator
                            and compiler options (CMake target bench-variants)
  PGO                       the same variant built with -fprofile-generate,
                            trained, rebuilt with -fprofile-use (own build dir)
  polardot-sim(-sc)         the C++ and the SystemC benches as a user runs them
  Icarus Verilog            tb/icarus/tb_polardot.v on the same vectors as a
                            Verilated run, whose results it must equal

The record of the last `make verify-exhaustive` (docs/verify-exhaustive.json,
written by --record-verify) is included as it stands.
"""

import argparse
import datetime
import itertools
import json
import os
import platform
import random
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from docs import write_atomic  # noqa: E402  (scripts/docs.py: temporary, fsync, rename)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RTL = os.path.join(ROOT, "rtl")
VERIFY_RECORD = os.path.join(ROOT, "docs", "verify-exhaustive.json")
# The RTL files tb_polardot.v instantiates (as tb/test_icarus.cpp compiles them).
ICARUS_RTL = ["polardot_check", "polardot_rom", "polardot_cos", "polardot_pipereg", "polardot_mul",
              "polardot_combine", "polardot_fig2", "polardot_pipe", "polardot_outstage",
              "polardot_shell", "polardot_combine_kim", "polardot_combine_ikedo",
              "polardot_combine_pts", "polardot_polar", "polardot_paper_fast"]
FIGURE = re.compile(r"bench (\S+) +results +(\d+) +median +(\S+)/s +min +(\S+)/s +max +(\S+)/s"
                    r" +reps +(\d+) +(PASS|FAIL) +fingerprint +([0-9a-f]+)")


def log(msg):
    print("bench: " + msg, file=sys.stderr, flush=True)


def run(cmd, **kw):
    """Runs a command, returns its stdout; stops the bench if it fails."""
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        sys.exit("bench: %s failed (%d):\n%s%s" % (" ".join(cmd), r.returncode, r.stdout, r.stderr))
    return r.stdout + r.stderr


def first_line(cmd):
    try:
        r = subprocess.run(cmd, capture_output=True, text=True)
        return (r.stdout or r.stderr).strip().splitlines()[0]
    except (OSError, IndexError):
        return "not found"


# ------------------------------------------------------------ machine and tools
def machine():
    m = {"cpu": "unknown", "logical_cpus": os.cpu_count(),
         "usable_cpus": len(os.sched_getaffinity(0))}
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    m["cpu"] = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    lscpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout if shutil.which("lscpu") else ""
    for key, name in (("Thread(s) per core", "threads_per_core"), ("Core(s) per socket", "cores_per_socket"),
                      ("Socket(s)", "sockets"), ("Hypervisor vendor", "hypervisor"),
                      ("L2 cache", "l2"), ("L3 cache", "l3")):
        mm = re.search(r"^%s:\s+(.+)$" % re.escape(key), lscpu, re.M)
        if mm:
            m[name] = mm.group(1).strip()
    try:
        with open("/proc/meminfo") as f:
            kb = int(f.readline().split()[1])
            m["memory"] = "%.1f GiB" % (kb / 1024 / 1024)
    except (OSError, ValueError, IndexError):
        pass
    try:
        with open("/etc/os-release") as f:
            mm = re.search(r'^PRETTY_NAME="?([^"\n]+)', f.read(), re.M)
            m["os"] = mm.group(1) if mm else platform.platform()
    except OSError:
        m["os"] = platform.platform()
    m["kernel"] = platform.release()
    return m


def systemc_version():
    try:
        with open("/usr/include/sysc/kernel/sc_ver.h") as f:
            text = f.read()
        parts = [re.search(r"#define SC_VERSION_%s\s+(\d+)" % k, text).group(1)
                 for k in ("MAJOR", "MINOR", "PATCH")]
        return "SystemC " + ".".join(parts)
    except (OSError, AttributeError):
        return "not found"


def tools():
    return {
        "verilator": first_line(["verilator", "--version"]),
        "c++": first_line(["c++", "--version"]),
        "cmake": first_line(["cmake", "--version"]),
        "iverilog": first_line(["iverilog", "-V"]).split("(")[0].strip(),
        "systemc": systemc_version(),
        "python": "Python " + platform.python_version(),
    }


# ------------------------------------------------------------ the runs
def parse_figures(text):
    figs = {}
    for m in FIGURE.finditer(text):
        figs[m.group(1)] = {"results": int(m.group(2)), "median": float(m.group(3)),
                            "min": float(m.group(4)), "max": float(m.group(5)),
                            "reps": int(m.group(6)), "passed": m.group(7) == "PASS",
                            "fingerprint": m.group(8)}
    return figs


def bench_main(build, args, tmp):
    log("polardot-bench: golden, bare, sweep, check, VCD, FST, threads (%d rounds)" % args.reps)
    out = run([os.path.join(build, "polardot-bench"), "--vectors", str(args.vectors),
               "--trace-vectors", str(args.trace_vectors), "--reps", str(args.reps),
               "--threads", "2", "--trace-dir", tmp])
    figs = parse_figures(out)
    sizes = {}
    for name in ("bench-pipe.vcd", "bench-seq.vcd", "bench-pipe.fst", "bench-seq.fst"):
        path = os.path.join(tmp, name)
        if os.path.exists(path):
            sizes[name] = os.path.getsize(path)
            os.remove(path)
    return figs, sizes


def read_variants(build):
    variants = []
    with open(os.path.join(build, "bench-variants.txt")) as f:
        for line in f:
            name, vargs, cflags = line.rstrip("\n").split("|")
            if name != "pgo":
                variants.append({"name": name, "verilator": vargs, "cxx": cflags})
    return variants


def bench_variants(build, args):
    log("building the Verilator option variants (cmake target bench-variants)")
    run(["cmake", "--build", build, "--target", "bench-variants", "-j", str(args.jobs)])
    variants = read_variants(build)
    exes = [os.path.join(build, "polardot-bench-variant-" + v["name"]) for v in variants]
    if not args.no_pgo:
        exes.append(bench_pgo(args))
        variants.append({"name": "pgo", "verilator": "-O3 --x-assign fast",
                         "cxx": "-fprofile-generate, a training run, then -fprofile-use"})
    for v, figs in zip(variants, rounds(exes, args)):
        v["figures"] = figs
    return variants


def rounds(exes, args):
    """Runs each executable once per round, args.reps rounds, so that load on
    the machine falls on every build alike; the figures of each, merged."""
    merged = [dict() for _ in exes]
    for r in range(args.reps):
        log("variants, round %d of %d" % (r + 1, args.reps))
        for exe, into in zip(exes, merged):
            for name, fig in parse_figures(run([exe, "--vectors", str(args.vectors),
                                                "--reps", "1"])).items():
                into.setdefault(name, []).append(fig)
    out = []
    for into in merged:
        figs = {}
        for name, reps in into.items():
            rates = [f["median"] for f in reps]
            figs[name] = {"results": reps[0]["results"], "median": statistics.median(rates),
                          "min": min(rates), "max": max(rates), "reps": len(rates),
                          "passed": all(f["passed"] for f in reps)
                          and len({f["fingerprint"] for f in reps}) == 1,
                          "fingerprint": reps[0]["fingerprint"]}
        out.append(figs)
    return out


def bench_pgo(args):
    """The 'project' options plus profile-guided optimisation, in its own build."""
    pgo = os.path.abspath(args.pgo_build)
    profile = os.path.join(pgo, "profile")
    shutil.rmtree(profile, ignore_errors=True)
    exe = os.path.join(pgo, "polardot-bench-variant-pgo")
    common = ["cmake", "-S", ROOT, "-B", pgo, "-DCMAKE_BUILD_TYPE=Release", "-DBUILD_TESTING=OFF",
              "-DPOLARDOT_PGO_DIR=" + profile]
    log("PGO: instrumented build in %s" % pgo)
    run(common + ["-DPOLARDOT_PGO=generate"])
    run(["cmake", "--build", pgo, "--target", "polardot-bench-variant-pgo", "-j", str(args.jobs)])
    log("PGO: training run (other vectors than the measurement's)")
    run([exe, "--vectors", str(max(args.vectors // 4, 1000)), "--reps", "1", "--seed", "7"])
    log("PGO: optimised build")
    run(common + ["-DPOLARDOT_PGO=use"])
    run(["cmake", "--build", pgo, "--target", "polardot-bench-variant-pgo", "-j", str(args.jobs)])
    return exe


def summary_rate(text):
    m = re.search(r"results per second\s+(\S+)", text)
    if not m or "PASS:" not in text:
        sys.exit("bench: no passing summary in:\n" + text)
    return float(m.group(1))


def bench_user_tools(build, args):
    """polardot-sim and polardot-sim-sc as a user runs them (summary figure)."""
    runs = [(exe, tag, design) for exe, tag in (("polardot-sim", "cpp"), ("polardot-sim-sc", "systemc"))
            for design in ("pipe", "seq")]
    rates = {"%s/%s" % (tag, design): [] for _, tag, design in runs}
    for r in range(args.reps):
        log("polardot-sim and polardot-sim-sc, round %d of %d" % (r + 1, args.reps))
        for exe, tag, design in runs:
            rates["%s/%s" % (tag, design)].append(summary_rate(run(
                [os.path.join(build, exe), "--design", design, "--random", str(args.tool_vectors),
                 "--seed", "1"])))
    return {k: {"median": statistics.median(v), "min": min(v), "max": max(v), "reps": len(v),
                "results": args.tool_vectors} for k, v in rates.items()}


def bench_icarus(build, args, tmp):
    """Icarus and the Verilated blocks on one set of vectors; results compared."""
    rng = random.Random(1)
    n = args.icarus_vectors
    vectors = [[rng.randrange(4096) for _ in range(4)] for _ in range(n)]
    csv = os.path.join(tmp, "vectors.csv")
    hexf = os.path.join(tmp, "vectors.hex")
    with open(csv, "w") as c, open(hexf, "w") as h:
        for a, b, cc, d in vectors:
            c.write("%d,%d,%d,%d\n" % (a, b, cc, d))
            h.write("%012x\n" % ((a << 36) | (b << 24) | (cc << 12) | d))
    verilated = parse_figures(run([os.path.join(build, "polardot-bench"), "--input", csv,
                                   "--reps", str(args.reps), "--only", "bare", "--only", "check"]))
    result = {"vectors": n, "verilated": verilated, "icarus": {}}
    for design, number in (("pipe", 1), ("seq", 0)):
        vvp = os.path.join(tmp, "tb_%s.vvp" % design)
        run(["iverilog", "-g2005", "-o", vvp, "-Ptb_polardot.DESIGN=%d" % number,
             '-Ptb_polardot.PROM_FILE="%s"' % os.path.join(RTL, "prom", "polardot_cos_a12_c12.hex")]
            + [os.path.join(RTL, f + ".v") for f in ICARUS_RTL]
            + [os.path.join(ROOT, "tb", "icarus", "tb_polardot.v")])
        results = os.path.join(tmp, "icarus_%s.txt" % design)
        rates = []
        for i in range(args.icarus_reps):
            log("Icarus %s, %d vectors, run %d of %d" % (design, n, i + 1, args.icarus_reps))
            t0 = time.monotonic()
            run(["vvp", "-n", vvp, "+vectors=" + hexf, "+results=" + results, "+n=%d" % n,
                 "+seed=1", "+stall_in=0", "+stall_out=0"])
            rates.append(n / (time.monotonic() - t0))
        # The second simulator must agree with the first on every result.
        sim_csv = os.path.join(tmp, "verilated_%s.csv" % design)
        run([os.path.join(build, "polardot-sim"), "--design", design, "--output", sim_csv, csv])
        with open(sim_csv) as f:
            expected = [line.split(",")[4] for line in f.read().splitlines()[1:]]
        with open(results) as f:
            got = f.read().split()
        if got != expected:
            bad = next(i for i, (g, e) in enumerate(itertools.zip_longest(got, expected)) if g != e)
            sys.exit("bench: Icarus and Verilator differ on %s vector %d" % (design, bad))
        result["icarus"][design] = {"median": statistics.median(rates), "min": min(rates),
                                    "max": max(rates), "reps": len(rates), "agree": True}
    return result


# ------------------------------------------------------------ the exhaustive record
def record_verify(summary_dir):
    """After make verify-exhaustive: keep its result with the machine it ran on."""
    with open(os.path.join(summary_dir, "summary.json")) as f:
        s = json.load(f)
    if not s.get("passed"):
        sys.exit("bench: the exhaustive run in %s has not passed (or not finished); nothing recorded"
                 % summary_dir)
    s["date"] = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    s["machine"] = machine()
    s["tools"] = tools()
    write_atomic(VERIFY_RECORD, json.dumps(s, indent=2, sort_keys=True) + "\n")
    print("bench: recorded the exhaustive run in %s" % os.path.relpath(VERIFY_RECORD, ROOT))


# ------------------------------------------------------------ the page
def si(x):
    return "%.3g" % x if x < 1000 else "{:,.0f}".format(x).replace(",", " ")


def rate(x):
    """Results per second, three significant digits, as 1.23e7."""
    return "%.3g" % x


def ns(x):
    return "%.1f" % (1e9 / x)


def pm(fig):
    """A figure's spread over its rounds: the farthest round from the median,
    in per cent of it."""
    if not fig.get("median"):
        return ""
    return " ±%.0f%%" % (100 * max(fig["max"] - fig["median"], fig["median"] - fig["min"])
                         / fig["median"])


def rs(fig):
    """Median results per second with its spread: 1.67e+07 ±3%."""
    return rate(fig["median"]) + pm(fig)


def judge(lo, mid, hi, target):
    """The verdict on `value >= target` for a value measured as median mid
    whose runs spread from lo to hi: met only when every run met it, not met
    only when none did; otherwise the margin lies inside the spread of its
    own runs, and the verdict is "within noise"."""
    if lo >= target:
        return "met"
    if hi < target:
        return "not met"
    return "within noise"


def ratio(num, den):
    """num / den of two figures, as (lo, median, hi): the lowest ratio any
    pair of their runs can give, the medians' ratio, the highest."""
    return num["min"] / den["max"], num["median"] / den["median"], num["max"] / den["min"]


def verdict(v):
    if v is True or v is False:  # a record written before verdicts had three values
        v = "met" if v else "not met"
    return "**%s**" % v


def write_page(path, data):
    m, t = data["machine"], data["tools"]
    f = data["figures"]
    L = []
    add = L.append
    add("# Performance")
    add("")
    add("Generated by `make bench` (scripts/bench.py) on %s; do not edit by hand. The figures "
        "are kept in docs/performance.json; `scripts/bench.py --render-from "
        "docs/performance.json` rewrites this page from them." % data["date"])
    add("Every figure is results per second, the **median of %d rounds** (Icarus: %d runs) on "
        "the same vectors. Each round runs every figure once, so a burst of load on the machine "
        "falls on all of them alike, and all were measured in this one run: the ratios compare "
        "like with like. Absolute rates move with the machine and its load; the ratios are what "
        "to read. A figure's ± is its farthest round from the median; a target whose margin lies "
        "inside the spread of its own runs is judged **within noise**, neither met nor missed."
        % (data["reps"], data["icarus_reps"]))
    add("")
    add("## Machine and tools")
    add("")
    add("| | |")
    add("|---|---|")
    add("| CPU | %s |" % m["cpu"])
    add("| cores | %s usable (%s logical; %s socket(s) x %s core(s) x %s thread(s) per core) |"
        % (m["usable_cpus"], m["logical_cpus"], m.get("sockets", "?"), m.get("cores_per_socket", "?"),
           m.get("threads_per_core", "?")))
    if "hypervisor" in m:
        add("| virtualised | %s |" % m["hypervisor"])
    add("| caches | L2 %s, L3 %s |" % (m.get("l2", "?"), m.get("l3", "?")))
    add("| memory | %s |" % m.get("memory", "?"))
    add("| OS | %s, Linux %s |" % (m["os"], m["kernel"]))
    for k in ("verilator", "c++", "cmake", "iverilog", "systemc", "python"):
        add("| %s | %s |" % (k, t[k]))
    add("")
    add("Vectors: %d random (seed 1) for the C++ loops, %d for the runs with a waveform, %d for "
        "the Icarus comparison; ANGLE_W = COS_W = 12." % (data["vectors"], data["trace_vectors"],
                                                          data["icarus"]["vectors"]))
    add("")

    bare = f["bare/pipe"]["median"]
    add("## Results per second")
    add("")
    add("| what | pipelined block | Fig. 2 block | pipe: ns per result | pipe: share of bare loop |")
    add("|---|---|---|---|---|")
    rows = [("golden model alone (`GoldenModel::dot`, table built once)", "golden", None),
            ("bare evaluation loop: pins driven, nothing checked (the practical limit)", "bare/pipe", "bare/seq"),
            ("sweep: every result against the golden model, error against the exact product "
             "(polardot-verify's loop)", "sweep/pipe", "sweep/seq"),
            ("full checking bench: scoreboard, error, cycle model compared every clock "
             "(polardot-sim's loop)", "check/pipe", "check/seq"),
            ("full checking bench, every clock traced to VCD", "vcd/pipe", "vcd/seq"),
            ("full checking bench, every clock traced to FST", "fst/pipe", "fst/seq")]
    for label, pipe, seq in rows:
        p = f[pipe]["median"]
        add("| %s | %s | %s | %s | %s |" % (label, rs(f[pipe]), rs(f[seq]) if seq else "",
                                           ns(p), "%.0f%%" % (100 * p / bare) if pipe != "golden" else ""))
    u = data["user_tools"]
    add("| polardot-sim as a user runs it (%d random vectors, summary figure) | %s | %s | %s | %.0f%% |"
        % (u["cpp/pipe"]["results"], rs(u["cpp/pipe"]), rs(u["cpp/seq"]),
           ns(u["cpp/pipe"]["median"]), 100 * u["cpp/pipe"]["median"] / bare))
    add("| SystemC build: polardot-sim-sc, sc_clock, driver and monitor threads | %s | %s | %s | %.0f%% |"
        % (rs(u["systemc/pipe"]), rs(u["systemc/seq"]),
           ns(u["systemc/pipe"]["median"]), 100 * u["systemc/pipe"]["median"] / bare))
    ic = data["icarus"]
    add("| Icarus Verilog (vvp) on tb/icarus/tb_polardot.v, same RTL, %d vectors | %s | %s | %s | %.2f%% |"
        % (ic["vectors"], rs(ic["icarus"]["pipe"]), rs(ic["icarus"]["seq"]),
           ns(ic["icarus"]["pipe"]["median"]), 100 * ic["icarus"]["pipe"]["median"] / bare))
    add("")
    add("The harness clocks a model with two `eval()` calls: the inputs settle with the clock "
        "low, then the rising edge; with no trace open the falling edge is left for the next "
        "settle to see (no logic of these blocks moves on it). The clock it had before, four "
        "evaluations (a settle the edge repeated, and one after the falling edge), runs the bare "
        "loop at %s (pipelined) and %s (Fig. 2): the two-evaluation clock is %.2fx and %.2fx "
        "as fast." % (rate(f["bare4/pipe"]["median"]), rate(f["bare4/seq"]["median"]),
                      bare / f["bare4/pipe"]["median"],
                      f["bare/seq"]["median"] / f["bare4/seq"]["median"]))
    add("")
    add("The Fig. 2 block takes 3 clocks a result, the pipelined one 1, so per clock the Fig. 2 "
        "model runs %.1f times as many clocks a second in the bare loop (%s against %s clocks/s)."
        % (3 * f["bare/seq"]["median"] / bare, rate(3 * f["bare/seq"]["median"]), rate(bare)))
    sizes = data["trace_sizes"]
    if sizes:
        add("Waveform sizes for %d vectors: %s." % (data["trace_vectors"], ", ".join(
            "%s %.1f MB" % (k.replace("bench-", ""), v / 1e6) for k, v in sorted(sizes.items()))))
    add("Every loop's results, folded into one fingerprint, equal the golden model's for the same "
        "vectors (tb/test_verify.cpp checks it), so no loop measures work the compiler dropped.")
    add("")

    add("### Threads: N model instances on N threads")
    add("")
    add("| loop | 1 thread | 2 threads | 2 against 1 (lowest to highest the runs allow) |")
    add("|---|---|---|---|")
    for loop in ("bare", "sweep"):
        f1, f2 = f["threads1/%s/pipe" % loop], f["threads2/%s/pipe" % loop]
        lo, mid, hi = ratio(f2, f1)
        add("| %s, pipelined block | %s | %s | %.2fx (%.2fx to %.2fx) |" % (loop, rs(f1), rs(f2),
                                                                       mid, lo, hi))
    add("")
    add("Each thread owns its VerilatedContext and model and runs its own copy of the vectors; "
        "the figure is all results over the wall time. The exhaustive sweep is this, with one "
        "thread per core.")
    add("")

    add("### Icarus against Verilator, on the same vectors")
    add("")
    vb, vc = ic["verilated"]["bare/pipe"]["median"], ic["verilated"]["check/pipe"]["median"]
    vbs, vcs = ic["verilated"]["bare/seq"]["median"], ic["verilated"]["check/seq"]["median"]
    ip, iq = ic["icarus"]["pipe"]["median"], ic["icarus"]["seq"]["median"]
    add("| block | Icarus | Verilated, checking bench | ratio | Verilated, bare loop | ratio |")
    add("|---|---|---|---|---|---|")
    icv, ici = ic["verilated"], ic["icarus"]
    add("| pipelined | %s | %s | %.0fx | %s | %.0fx |" % (rs(ici["pipe"]), rs(icv["check/pipe"]), vc / ip,
                                                      rs(icv["bare/pipe"]), vb / ip))
    add("| Fig. 2 | %s | %s | %.0fx | %s | %.0fx |" % (rs(ici["seq"]), rs(icv["check/seq"]), vcs / iq,
                                                   rs(icv["bare/seq"]), vbs / iq))
    add("")
    add("The Icarus time is the whole `vvp` run: loading the vectors and the PROM tables, "
        "simulating, and writing every result to a file; its testbench also checks the outputs for "
        "X and Z and that a stalled output holds. Its results were compared with polardot-sim's on "
        "every vector of the run: they agree.")
    add("")

    add("## Verilator and compiler options")
    add("")
    add("The pipelined block built each way, timed by the same loops in one run "
        "(`polardot-bench-variant-<name>`, CMake target `bench-variants`; PGO in its own build "
        "directory). Ratios are against the project's options.")
    add("")
    add("| build | Verilator | C++ (after CMake Release -O3) | bare | sweep | check | bare vs project |")
    add("|---|---|---|---|---|---|---|")
    proj = next(v for v in data["variants"] if v["name"] == "project")["figures"]
    pb = proj["bare/pipe/project"]["median"]
    best = None
    for v in data["variants"]:
        fg = v["figures"]
        b = fg["bare/pipe/%s" % v["name"]]["median"]
        s = fg["sweep/pipe/%s" % v["name"]]["median"]
        c = fg["check/pipe/%s" % v["name"]]["median"]
        add("| %s | %s | %s | %s | %s | %s | %.2fx |" % (
            v["name"], v["verilator"] or "(defaults)", v["cxx"] or "-",
            rs(fg["bare/pipe/%s" % v["name"]]), rs(fg["sweep/pipe/%s" % v["name"]]),
            rs(fg["check/pipe/%s" % v["name"]]), b / pb))
        if best is None or b > best[1]:
            best = (v["name"], b)
    add("")
    add("Fastest median bare loop in this run: %s (%.2fx the project's options). %s" % (
        best[0], best[1] / pb, options_note(data["variants"])))
    add("")

    add("## Targets")
    add("")
    tg = targets(data)
    add("| target | measured | verdict |")
    add("|---|---|---|")
    for row in tg:
        add("| %s | %s | %s |" % (row["target"], row["measured"], verdict(row["met"])))
    add("")
    for row in tg:
        if row.get("why"):
            add("- **%s**: %s" % (row["short"], row["why"]))
    add("")

    add("## Exhaustive verification: every input at 12/12")
    add("")
    add(EXHAUSTIVE_METHOD)
    add("")
    rec = data.get("verify")
    if rec is None and os.path.exists(VERIFY_RECORD):
        with open(VERIFY_RECORD) as fv:
            rec = json.load(fv)
    if rec:
        rm = rec["machine"]
        wall = rec["wall_seconds"]
        add("Last full run (`make verify-exhaustive`, recorded in docs/verify-exhaustive.json):")
        add("")
        add("| | |")
        add("|---|---|")
        add("| date | %s |" % rec["date"])
        add("| machine | %s, %s usable CPUs |" % (rm["cpu"], rm["usable_cpus"]))
        add("| SUM3 test | %d (beta_n, beta_l) pairs, %d mismatches, %.1f s |"
            % (rec["sum3_pairs"], rec["sum3_mismatches"], rec["sum3_seconds"]))
        add("| inputs checked | %d of 2^36 = %d (%d units of 2^24) |"
            % (rec["vectors"], 1 << 36, rec["units_done"]))
        add("| mismatches | **%d** |" % rec["mismatches"])
        add("| worst error against the exact dot product | %.4f LSB, at %s |"
            % (rec["worst_lsb"], rec["worst_vector"]))
        add("| fingerprint of all results | %s |" % rec["fingerprint"])
        if wall:
            add("| wall time | %s on %d threads (%.3g inputs/s) |"
                % (hms(wall), rec["threads"], rec["vectors"] / wall))
        add("| thread time | %s |" % hms(rec["thread_seconds"]))
        add("| result | **%s** |" % ("PASS" if rec["passed"] else "FAIL"))
        add("")
    else:
        add("No full run is on record yet: run `make verify-exhaustive`.")
        add("")
    add(EXHAUSTIVE_RECIPES)
    add("")
    add("## Reproduce")
    add("")
    add("```sh")
    add("make bench                 # this page (this run: %s, builds included)" % hms(data["seconds"]))
    add("make verify-exhaustive     # the full sweep; re-run to resume")
    add("build/polardot-bench --help")
    add("```")
    write_atomic(path, "\n".join(L) + "\n")


def hms(s):
    s = int(round(s))
    return "%d:%02d:%02d" % (s // 3600, s // 60 % 60, s % 60)


EXHAUSTIVE_METHOD = """\
`make verify-exhaustive` runs `build/polardot-verify`, which checks the Verilated pipelined
block against the golden model on every distinct input at ANGLE_W = COS_W = 12:

- **The reduction.** In rtl/polardot_pipe.v the azimuths beta_n and beta_l (rg2_q, rg4_q) feed
  nothing but SUM3 = beta_n - beta_l, so the result is a function of (alpha_n, alpha_l, SUM3):
  2^36 distinct inputs instead of 2^48.
- **The SUM3 test** rests the reduction on the hardware: all 2^24 (beta_n, beta_l) pairs go
  through the block, and after each edge the SUM3 wire, read from the model, must equal
  beta_n - beta_l mod 2^12, and each result the golden model's.
- **The sweep**: 4096 units, one per alpha_n; each unit is every alpha_l and every SUM3
  (2^24 vectors), with beta_l running through every code so the azimuth inputs keep moving.
  Each result is compared bit for bit with the golden model and its error against the exact
  dot product of the codes measured.
- **Cores, shards, restarts.** Units go to one model per thread (`--threads`, default all
  cores). `--shard K/N` takes the K-th of N contiguous slices of the units. Each shard appends
  one record per finished unit to `<out>/shard-K-of-N.log` and syncs it to disk; a re-run of
  the same command skips what is on record (a line cut short by a kill is dropped), so only
  unfinished work is redone. `--merge` adds up every shard log in the directory into one summary
  (and `summary.json`), checking that no unit is missing, none was run twice with different
  results, and the SUM3 test passed. `--list-unfinished N` prints the shards still to run.
- A progress line with the rate and the ETA goes to standard error (every second on a
  terminal, every 30 s otherwise)."""

EXHAUSTIVE_RECIPES = """\
### Splitting the sweep across machines

All shards write into one directory (a shared file system), one split per directory.

Slurm job array, 64 shards, as `job.sh` (`sbatch job.sh`):

```sh
#!/bin/sh
#SBATCH --array=1-64 --cpus-per-task=8 --time=01:00:00
build/polardot-verify --out /shared/polardot-verify --threads 8 \\
  --shard ${SLURM_ARRAY_TASK_ID}/64
```

Resubmit only what did not finish, then merge:

```sh
sbatch --array=$(build/polardot-verify --out /shared/polardot-verify --list-unfinished 64) job.sh
build/polardot-verify --out /shared/polardot-verify --merge
```

GNU parallel over hosts (each with the project built at the same path and the directory shared),
one shard per job slot:

```sh
seq 1 64 | parallel -S 8/host1,8/host2 --joblog verify.joblog \\
  'cd /path/to/polardot && build/polardot-verify --out /shared/polardot-verify --threads 1 --shard {}/64'
# after an interruption: the same command with --resume-failed, or simply run it again
build/polardot-verify --out /shared/polardot-verify --merge
```

On one machine, `make verify-exhaustive SHARD=2/4` runs one slice with all cores."""


def targets(data):
    f = data["figures"]
    out = []
    bare, sweep, check = f["bare/pipe"]["median"], f["sweep/pipe"]["median"], f["check/pipe"]["median"]
    lo, share, hi = ratio(f["check/pipe"], f["bare/pipe"])
    row = {"short": "Checking bench at 75% of the bare loop",
           "target": "checking bench of the pipelined block >= 75% of its bare loop",
           "measured": "%.0f%%, runs %.0f%% to %.0f%% (check %s, bare %s)"
                       % (100 * share, 100 * lo, 100 * hi, rs(f["check/pipe"]), rs(f["bare/pipe"])),
           "met": judge(lo, share, hi, 0.75)}
    def extra(fast, slow):
        d = 1e9 / slow - 1e9 / fast
        return "%.1f ns" % d if d > 0.05 else "nothing measurable"
    row["why"] = (
        "per result the bare loop costs %s ns (two `eval()` calls of the Verilated model a clock). "
        "Checking every result against the golden model through a ring, with the error against the "
        "exact product, adds %s (the sweep runs at %.0f%% of bare); the full bench's stall "
        "patterns, scoreboard queue, and the cycle model stepped with all 12 registers of the block compared "
        "every clock add %s more." % (ns(bare), extra(bare, sweep), 100 * sweep / bare,
                                      extra(sweep, check)))
    if row["met"] != "met":
        g = f["golden"]["median"]
        budget = 1e9 / (0.75 * bare) - 1e9 / bare
        row["why"] += (
            " The model is so small that checking it costs more than running it: the golden model "
            "alone takes %s ns a result, and the full bench evaluates the arithmetic twice a clock "
            "(the scoreboard's expectation and the cycle model's step) besides the queue, the "
            "error and the register comparison. 75%% would leave %.1f ns a result for all of "
            "that, about two golden evaluations. Meeting it needs the checker on a second core "
            "(the simulation thread passing pins and registers through a queue), which this "
            "project does not do; the sweep, the loop polardot-verify uses, keeps %.0f%%."
            % (ns(g), budget, 100 * sweep / bare))
    out.append(row)
    ic = data["icarus"]
    lo, r, hi = ratio(ic["verilated"]["check/pipe"], ic["icarus"]["pipe"])
    rb = ic["verilated"]["bare/pipe"]["median"] / ic["icarus"]["pipe"]["median"]
    out.append({"short": "Verilator against Icarus",
                "target": "Verilated pipelined block >= 100x Icarus on the same vectors",
                "measured": "%.0fx with the full checking bench (runs %.0fx to %.0fx), %.0fx bare"
                            % (r, lo, hi, rb),
                "met": judge(lo, r, hi, 100)})
    fg = f["golden"]
    g = fg["median"]
    gv = judge(fg["min"], g, fg["max"], 1e8)
    out.append({"short": "Golden model",
                "target": "golden model >= 10^8 results/s per core",
                "measured": "%s results/s on one core (%s ns a result; runs %s to %s)"
                            % (rate(g), ns(g), rate(fg["min"]), rate(fg["max"])),
                "met": gv,
                "why": None if gv == "met" else (
                    "one result is three table reads and a 64-bit multiply-add, %s ns here; %s"
                    % (ns(g), "the target lies inside the spread of the rounds (min %s, max %s), "
                       "so this run neither meets nor misses it." % (rate(fg["min"]), rate(fg["max"]))
                       if gv == "within noise" else "every round was below it."))})
    m = data["machine"]
    for loop in ("bare", "sweep"):
        f1, f2 = f["threads1/%s/pipe" % loop], f["threads2/%s/pipe" % loop]
        one, two = f1["median"], f2["median"]
        lo, mid, hi = ratio(f2, f1)
        v = judge(lo, mid, hi, 1.8)
        why = None
        if v != "met":
            why = ("%s usable CPUs, %s thread(s) per core%s. The threads share nothing but the "
                   "read-only golden tables and each runs the same loop as one thread alone, so "
                   "the shortfall is the machine: other load, the shared L3 and memory, the "
                   "hypervisor's scheduling; repeated runs here scatter by %.0f%% (one thread) "
                   "and %.0f%% (two)."
                   % (m["usable_cpus"], m.get("threads_per_core", "?"),
                      ", under %s" % m["hypervisor"] if "hypervisor" in m else "",
                      100 * spread(f["threads1/%s/pipe" % loop]),
                      100 * spread(f["threads2/%s/pipe" % loop])))
        if v == "within noise":
            why = ("%.2fx at the medians, but the rounds allow %.2fx to %.2fx: 1.8x lies inside "
                   "that spread, so this run cannot tell. " % (mid, lo, hi)) + why
        out.append({"short": "Two threads, %s loop" % loop,
                    "target": "2 threads >= 1.8x one (%s loop)" % loop,
                    "measured": "%.2fx, runs %.2fx to %.2fx (%s against %s)"
                                % (mid, lo, hi, rs(f2), rs(f1)),
                    "met": v, "why": why})
    return out


def readme_summary(data):
    """The README's summary of the page (its generated block bench-summary):
    the headline figures with their spread and the verdicts of targets()."""
    f, ic = data["figures"], data["icarus"]
    tg = {row["short"]: row for row in targets(data)}
    bare = f["bare/pipe"]
    lo, share, hi = ratio(f["check/pipe"], bare)
    slo, sshare, shi = ratio(f["sweep/pipe"], bare)
    m = data["machine"]
    L = ["From the run of %s (%s, %s usable cores%s), the median of %d rounds, ± the farthest "
         "round from it:" % (data["date"], m["cpu"], m["usable_cpus"],
                             ", under %s" % m["hypervisor"] if "hypervisor" in m else "",
                             data["reps"]), "",
         "| | results per second | |", "|---|---|---|"]
    L.append("| golden model | %s | %s ns a result; >= 10^8/s: %s |"
             % (rs(f["golden"]), ns(f["golden"]["median"]), verdict(tg["Golden model"]["met"])))
    L.append("| pipelined block, bare loop | %s | the practical limit |" % rs(bare))
    L.append("| pipelined block, full checking bench | %s | %.0f%% of bare (runs %.0f%% to %.0f%%): "
             ">= 75%%: %s |" % (rs(f["check/pipe"]), 100 * share, 100 * lo, 100 * hi,
                               verdict(tg["Checking bench at 75% of the bare loop"]["met"])))
    L.append("| pipelined block, polardot-verify's sweep | %s | %.0f%% of bare (runs %.0f%% to "
             "%.0f%%) |" % (rs(f["sweep/pipe"]), 100 * sshare, 100 * slo, 100 * shi))
    vc = ic["verilated"]["check/pipe"]["median"] / ic["icarus"]["pipe"]["median"]
    vb = ic["verilated"]["bare/pipe"]["median"] / ic["icarus"]["pipe"]["median"]
    L.append("| Icarus, same RTL and vectors | %s | Verilator %.0fx (checking) to %.0fx (bare); "
             ">= 100x: %s |" % (rs(ic["icarus"]["pipe"]), vc, vb,
                               verdict(tg["Verilator against Icarus"]["met"])))
    cells = []
    for loop in ("bare", "sweep"):
        lo2, mid2, hi2 = ratio(f["threads2/%s/pipe" % loop], f["threads1/%s/pipe" % loop])
        cells.append("%.2fx %s (runs %.2fx to %.2fx): %s"
                     % (mid2, loop, lo2, hi2, verdict(tg["Two threads, %s loop" % loop]["met"])))
    L.append("| two threads against one, >= 1.8x | %s | |" % "; ".join(cells))
    L.append("")
    projf = next(v for v in data["variants"] if v["name"] == "project")["figures"]["bare/pipe/project"]
    ahead = [v["name"] for v in data["variants"] if v["name"] != "project"
             and v["figures"]["bare/pipe/%s" % v["name"]]["min"] > projf["max"]]
    best = max((v for v in data["variants"] if v["name"] != "project"),
               key=lambda v: v["figures"]["bare/pipe/%s" % v["name"]]["median"])
    bm = best["figures"]["bare/pipe/%s" % best["name"]]["median"]
    L.append("Other Verilator and compiler options: the fastest median is %s, %+.0f%% on the "
             "project's `-O3 --x-assign fast`, whose own rounds spread by %.0f%%; %s."
             % (best["name"], 100 * (bm / projf["median"] - 1), 100 * spread(projf),
                "ahead in every round: " + ", ".join(ahead) if ahead
                else "no option is ahead in every round, so the lead is within noise"))
    return "\n".join(L) + "\n"


def spread(fig):
    """(max - min) / median of a figure's repetitions."""
    return (fig["max"] - fig["min"]) / fig["median"]


def options_note(variants):
    projf = next(v for v in variants if v["name"] == "project")["figures"]["bare/pipe/project"]
    proj = projf["median"]
    scatter = spread(projf)
    parts, better, worse = [], [], []
    for v in variants:
        if v["name"] == "project":
            continue
        fig = v["figures"]["bare/pipe/%s" % v["name"]]
        b = fig["median"]
        parts.append("%s %+.0f%%" % (v["name"], 100 * (b / proj - 1)))
        # Ahead only when its slowest run beats the project's fastest: a lead
        # inside the two builds' spreads is within noise.
        if fig["min"] > projf["max"]:
            better.append(v["name"])
        elif fig["max"] < projf["min"]:
            worse.append(v["name"])
    return ("Against the project's options (Verilator `-O3 --x-assign fast`, C++ -O3): %s. "
            "The project build's own runs spread by %.0f%% between the slowest and the fastest. "
            "A variant is ahead only when its slowest run beats the project's fastest: %s%s."
            % (", ".join(parts), 100 * scatter,
               ", ".join(better) if better else
               "none in this run (every lead is within noise), so the build keeps its options",
               "; behind in every run: " + ", ".join(worse) if worse else ""))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "performance.md"))
    ap.add_argument("--json", default=os.path.join(ROOT, "docs", "performance.json"),
                    help="every figure, the page's data (default docs/performance.json)")
    ap.add_argument("--render-from", metavar="JSON",
                    help="measure nothing: write the page (--out) from a saved --json")
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--vectors", type=int, default=2000000)
    ap.add_argument("--trace-vectors", type=int, default=100000)
    ap.add_argument("--tool-vectors", type=int, default=1000000)
    ap.add_argument("--icarus-vectors", type=int, default=100000)
    ap.add_argument("--icarus-reps", type=int, default=3)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--pgo-build", default="build-pgo")
    ap.add_argument("--no-pgo", action="store_true", help="skip the profile-guided build")
    ap.add_argument("--record-verify", metavar="DIR",
                    help="only record the finished exhaustive run in DIR (docs/verify-exhaustive.json)")
    args = ap.parse_args()
    if args.record_verify:
        record_verify(args.record_verify)
        return
    if args.render_from:
        with open(args.render_from) as f:
            write_page(args.out, json.load(f))
        log("wrote %s from %s" % (os.path.relpath(args.out, ROOT), args.render_from))
        return
    build = os.path.abspath(args.build)
    t0 = time.monotonic()
    data = {"date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "machine": machine(), "tools": tools(), "reps": args.reps, "vectors": args.vectors,
            "trace_vectors": args.trace_vectors, "icarus_reps": args.icarus_reps}
    with tempfile.TemporaryDirectory(prefix="polardot-bench-") as tmp:
        data["figures"], data["trace_sizes"] = bench_main(build, args, tmp)
        data["user_tools"] = bench_user_tools(build, args)
        data["icarus"] = bench_icarus(build, args, tmp)
    data["variants"] = bench_variants(build, args)
    failed = [k for k, v in data["figures"].items() if not v["passed"]]
    if failed:
        sys.exit("bench: a checked run mismatched: " + ", ".join(failed))
    data["seconds"] = time.monotonic() - t0
    if args.json:
        write_atomic(args.json, json.dumps(data, indent=2, sort_keys=True) + "\n")
    write_page(args.out, data)
    # Print the page's figures too.
    with open(args.out) as f:
        sys.stdout.write(f.read())
    log("wrote %s in %s" % (os.path.relpath(args.out, ROOT), hms(data["seconds"])))


if __name__ == "__main__":
    main()
