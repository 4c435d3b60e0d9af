#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Write docs/hardware.md: the cost study of formulas (1), (2), (3), (5), (7).

Inputs, all produced by the same run (make report):
  * the accuracy of every formula's bit-exact model, from polardot-accuracy;
  * the operation counts read off the RTL by Yosys (coarse cells);
  * the cost table of synth/cost.sh (Yosys generic synth, synth_ice40 for the
    HX8K and, with -dsp, the UP5K, nextpnr-ice40 Fmax);
  * the paper's multiplier-against-adder claim, measured on a 12-bit
    multiplier and a 12-bit adder alone;
and a bar chart (gnuplot, PNG).

  scripts/report.py --build BUILD --cost DIR --out docs/hardware.md --png docs/hardware.png
                    [--json docs/hardware.json] [--quick]

  scripts/report.py --render-from docs/hardware.json --out docs/hardware.md

--quick is the reduced run of the tests: fewer random vectors, no 2^32
Cartesian sweep, whatever cost.sh rows DIR holds.  The document says so.

The run's data (--json, docs/hardware.json for make report) renders the page
again without running anything (--render-from; the chart is not redrawn).
The formulas and their accuracy come from polardot-accuracy's JSON
(--list-formulas --json, --json; scripts/tooljson.py), the RTL files from
rtl/blocks.json (scripts/blocks.py), and the page is
scripts/templates/hardware.md.j2: every comparison in its words (more /
fewer, wins / ties / loses, N times) is computed here from the figures.
"""
import argparse
import csv
import datetime
import json
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import blocks  # noqa: E402  (scripts/blocks.py: rtl/blocks.json)
import pages  # noqa: E402  (scripts/pages.py: the templates)
import tooljson  # noqa: E402  (scripts/tooljson.py: the tools' JSON)
from pages import write_atomic  # noqa: E402  (scripts/pages.py: temporary, fsync, rename)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RTL = os.path.join(ROOT, "rtl")

# The blocks whose cells are counted for each formula's operations: its
# pipelined block (rtl/blocks.json), "cart" for the Cartesian one.
def operations_block(m, formula):
    return formula + "_pipe" if formula + "_pipe" in m["blocks"] else formula


# Clocks from an input to its result (latency = 4 + STAGES, the fast block's
# STAGES = 2), for the fast block's table.
LATENCY = {"paper_pipe": 4, "paper_fast": 6}
# The paper's catalogue parts: a 12-bit multiplier (K1802BP4) and a 12-bit
# adder of three 4-bit adders (K155IM3), in integrated elements.
PAPER_MULTIPLIER_ELEMENTS, PAPER_ADDER_ELEMENTS = 11998, 540
FMAX_TARGET_MHZ = 100


# cost.sh's TSV columns shown in the Cost table, with their headers.
COST_COLUMNS = [("config", "block"), ("clocks_per_result", "clk/res"), ("generic_gates", "gates"),
                ("generic_ffs", "FFs"), ("rom_bits", "ROM bits"), ("hx8k_lut4", "HX8K LUT4"),
                ("hx8k_carry", "CARRY"), ("hx8k_ff", "FF"), ("hx8k_ram40", "RAM40"),
                ("up5k_lut4", "UP5K LUT4"), ("up5k_mac16", "MAC16"), ("up5k_ram40", "RAM40"),
                ("fmax_hx8k_mhz", "Fmax HX8K MHz"), ("fmax_up5k_mhz", "Fmax UP5K MHz"),
                ("mres_s_hx8k", "Mres/s HX8K"), ("mres_s_up5k", "Mres/s UP5K")]
# The columns that the same RTL and tools always give alike (no place and
# route): what --check compares with the committed page.
DETERMINISTIC = ["clocks_per_result", "generic_gates", "generic_ffs", "rom_bits", "hx8k_lut4",
                 "hx8k_carry", "hx8k_ff", "hx8k_ram40", "up5k_lut4", "up5k_mac16", "up5k_ram40"]


def run(cmd, **kw):
    return subprocess.run(cmd, check=True, capture_output=True, text=True, **kw).stdout


def tool_json(cmd, parse):
    """Runs a polardot tool with --json into a temporary; what `parse`
    (scripts/tooljson.py) reads from it."""
    with tempfile.TemporaryDirectory(prefix="polardot-report-") as d:
        path = os.path.join(d, "out.json")
        run(cmd + ["--json", path])
        with open(path) as fh:
            return parse(fh.read(), " ".join(os.path.basename(c) for c in cmd[:1] + cmd[1:3]))


def formulas(build):
    """The formulas of the cost study, from golden/include/polardot/formulas.hpp
    through polardot-accuracy --list-formulas --json."""
    return tool_json([os.path.join(build, "polardot-accuracy"), "--list-formulas"], tooljson.formulas)


def accuracy(build, quick, names):
    """Worst and RMS error of each formula: exhaustive 8/8, random 12/12; a
    list of {formula, mode, vectors, worst, rms, at}."""
    exe = os.path.join(build, "polardot-accuracy")
    n_random = 1000000 if quick else 10000000
    rows = []
    for f in names:
        runs = []
        if not (quick and f == "cart"):
            runs.append(["--angle-w", "8", "--cos-w", "8", "--exhaustive"])
        runs.append(["--angle-w", "12", "--cos-w", "12", "--random", str(n_random), "--seed", "1"])
        for r in runs:
            for (formula, mode), res in tool_json([exe, "--formula", f] + r,
                                                  tooljson.accuracy_sweeps).items():
                rows.append(dict(res, formula=formula, mode=mode))
    return rows, n_random


def yosys_cells(files, top, params, extra=""):
    """Coarse cell counts of a flattened top (before any techmap)."""
    chparam = " ".join(f"-set {k} {v}" for k, v in params.items())
    script = (f"read_verilog -defer {' '.join(files)}; "
              + (f"chparam {chparam} {top}; " if chparam else "")
              + f"hierarchy -top {top}; proc; flatten; opt -full; wreduce; opt_clean; {extra} stat")
    out = run(["yosys", "-q", "-p", script + "; tee -o /dev/stdout stat"])
    cells = {}
    for m in re.finditer(r"^\s+(\$\w+)\s+(\d+)\s*$", out, re.M):
        cells[m.group(1)] = int(m.group(2))
    return cells


def rtl_operations(formula_list):
    """Operations read off each formula's pipelined block by Yosys, with the
    cosine units' own (quadrant fold) counted apart."""
    m = blocks.load()
    prom = blocks.prom_table(m, "12:12")
    ops = {}
    cos_unit = yosys_cells([os.path.join(RTL, f) for f in blocks.fileset(m, "core")],
                           "polardot_cos", {"PROM_FILE": f'"{prom}"'})
    for fm in formula_list:
        f = fm["name"]
        name = operations_block(m, f)
        blk = m["blocks"][name]
        params = dict(blocks.params(m, name))
        if blk.get("angles", True):
            params["PROM_FILE"] = f'"{prom}"'
        cells = yosys_cells(blocks.sources(m, name), blk["top"], params)
        k = fm["lookups"]

        def count(names, c=cells):
            return sum(c.get(n, 0) for n in names)
        addsub = ["$add", "$sub", "$neg"]  # as Yosys keeps them: constant offsets may fold
        shifts = ["$shl", "$shr", "$sshl", "$sshr", "$shift", "$shiftx"]
        ops[f] = {
            "mult": count(["$mul"]),
            "add": count(addsub) - k * count(addsub, cos_unit),
            "fold": k * count(addsub, cos_unit),
            "shift": count(shifts) - k * count(shifts, cos_unit),
            "mem": count(["$memrd", "$memrd_v2"]),
        }
    return ops


def multiplier_vs_adder():
    """The paper's 11998 against 540 elements, re-measured: a 12 x 12 bit
    multiplier and a 12-bit adder, each alone, Yosys generic gates and iCE40."""
    src = """
module m12 (input wire [11:0] a, input wire [11:0] b, output wire [23:0] p);
  assign p = a * b;
endmodule
module a12 (input wire [11:0] a, input wire [11:0] b, output wire [12:0] s);
  assign s = a + b;
endmodule
"""
    res = {}
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "ops.v")
        with open(path, "w") as fh:
            fh.write(src)
        for top in ("m12", "a12"):
            g = run(["yosys", "-q", "-p", f"read_verilog {path}; synth -top {top}; "
                     "tee -o /dev/stdout stat"])
            gates = sum(int(m.group(2)) for m in re.finditer(r"^\s+(\$_\w+_)\s+(\d+)\s*$", g, re.M))
            i = run(["yosys", "-q", "-p", f"read_verilog {path}; synth_ice40 -top {top}; "
                     "tee -o /dev/stdout stat"])
            lut = sum(int(m.group(1)) for m in re.finditer(r"^\s+SB_LUT4\s+(\d+)\s*$", i, re.M))
            carry = sum(int(m.group(1)) for m in re.finditer(r"^\s+SB_CARRY\s+(\d+)\s*$", i, re.M))
            res[top] = {"gates": gates, "lut": lut, "carry": carry}
    return res


def read_cost(cost_dir):
    path = os.path.join(cost_dir, "cost.tsv")
    with open(path) as fh:
        rows = list(csv.DictReader(fh, delimiter="\t"))
    versions = ""
    vpath = os.path.join(cost_dir, "versions.txt")
    if os.path.exists(vpath):
        with open(vpath) as fh:
            versions = fh.read().strip().replace(ROOT + os.sep, "")  # paths relative to the checkout
    return rows, versions


def num(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return None


def chart(rows, png):
    """Bar chart: HX8K LUT4 and results per second (HX8K) of each block."""
    data = [r for r in rows if num(r["hx8k_lut4"]) is not None]
    with tempfile.TemporaryDirectory() as d:
        dat = os.path.join(d, "cost.dat")
        with open(dat, "w") as fh:
            for r in data:
                mres = num(r["mres_s_hx8k"])
                fh.write(f'"{r["config"]}" {r["hx8k_lut4"]} {mres if mres is not None else 0}\n')
        gp = os.path.join(d, "chart.gp")
        with open(gp, "w") as fh:
            fh.write(f"""set terminal pngcairo size 1000,520 font "DejaVu Sans,10"
set output "{png}"
set termoption noenhanced
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.85 border -1
set boxwidth 0.9
set xtics rotate by -35
set ytics nomirror
set y2tics
set ylabel "iCE40 HX8K SB_LUT4"
set y2label "million results per second (HX8K Fmax / clocks per result)"
set yrange [0:*]
set y2range [0:*]
set key top left
set grid ytics
set title "Cost study: logic and throughput of each formula's block (ANGLE_W = COS_W = 12)"
plot "{dat}" using 2:xtic(1) title "SB_LUT4" lc rgb "#4477aa" axes x1y1, \\
     "" using 3 title "Mresults/s (HX8K)" lc rgb "#ee7733" axes x1y2
""")
        subprocess.run(["gnuplot", gp], check=True)


def md_table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


# ------------------------------------------------------------ the run
def run_minutes(versions, now):
    """Minutes from synth/cost.sh's start (the "date:" line of its
    versions.txt) to this page, or None when that line is missing."""
    m = re.search(r"^date: (\S+)Z$", versions or "", re.M)
    if not m:
        return None
    start = datetime.datetime.strptime(m.group(1), "%Y-%m-%dT%H:%M:%S").replace(
        tzinfo=datetime.timezone.utc)
    return round((now - start).total_seconds() / 60, 1)


def collect(args):
    """Runs the tools; the report's data (what --json keeps)."""
    fl = formulas(args.build)
    acc, n_random = accuracy(args.build, args.quick, [f["name"] for f in fl])
    cost, versions = read_cost(args.cost)
    grid = fast_sweep(args.sweep) if args.sweep else None
    spread = seed_spread(args.cost, "paper_fast", args.seeds)
    now = datetime.datetime.now(datetime.timezone.utc)
    return {
        "date": now.strftime("%Y-%m-%d %H:%M UTC"),
        "minutes": run_minutes(versions, now),
        "quick": bool(args.quick), "versions": versions or run(["yosys", "-V"]).strip(),
        "formulas": fl, "accuracy": acc, "n_random": n_random,
        "operations": rtl_operations(fl), "mult_vs_add": multiplier_vs_adder(),
        "cost": cost, "png": os.path.basename(args.png),
        "sweep": None if grid is None else
        {"%d,%d" % k: r["fmax_hx8k_mhz"] for k, r in sorted(grid.items())},
        "seed_spread": None if not spread else
        {"seeds": len(spread), "min": min(spread), "mean": sum(spread) / len(spread),
         "max": max(spread), "at_target": sum(1 for f in spread if f >= FMAX_TARGET_MHZ)},
    }


def draw_chart(cost, png):
    """gnuplot writes a temporary beside the chart, renamed over it when complete."""
    png = os.path.realpath(os.path.abspath(png))
    fd, tmp_png = tempfile.mkstemp(dir=os.path.dirname(png), prefix="." + os.path.basename(png) + ".tmp")
    os.close(fd)
    try:
        chart(cost, tmp_png)
        os.chmod(tmp_png, 0o644)
        os.replace(tmp_png, png)
    finally:
        if os.path.exists(tmp_png):
            os.unlink(tmp_png)


def write_report(args):
    data = collect(args)
    draw_chart(data["cost"], args.png)
    if getattr(args, "json", None):
        write_atomic(args.json, json.dumps(data, indent=2, sort_keys=True) + "\n")
    write_atomic(args.out, render_report(data))
    return data


# ------------------------------------------------------------ the page
NUMBER_WORDS = ["no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten"]


def count_words(n, noun, plural=None):
    """3, "addition" -> "three additions"."""
    word = NUMBER_WORDS[n] if 0 <= n < len(NUMBER_WORDS) else str(n)
    return "%s %s" % (word, noun if n == 1 else (plural or noun + "s"))


def fraction_words(x):
    """0.31 -> "a third"; a share not near 1/2 .. 1/5 as a per cent."""
    for n, word in ((2, "half"), (3, "third"), (4, "quarter"), (5, "fifth")):
        if abs(x * n - 1) < 0.1:
            return "a " + word
    return "%.0f%%" % (100 * x)


def accuracy_by(data):
    """(formula, mode) -> {vectors, worst, rms, at}."""
    return {(r["formula"], r["mode"]): r for r in data["accuracy"]}


def cost_value(by, cfg, col):
    r = by.get(cfg)
    return num(r[col]) if r else None


def formula_rows(data):
    return [[f["equation"] + " " + f["name"], f["text"], f["lookups"],
             f["paper_operations"]["mult"]] for f in data["formulas"]]


def accuracy_rows(data):
    acc = accuracy_by(data)
    rows = []
    for f in data["formulas"]:
        e, r = acc.get((f["name"], "exhaustive")), acc.get((f["name"], "random"))
        rows.append([f["equation"] + " " + f["name"],
                     f"{e['worst']:.4f}" if e else "not run (--quick)",
                     f"{e['rms']:.4f}" if e else "-",
                     f"{e['vectors']}" if e else "-",
                     f"{r['worst']:.4f}", f"{r['rms']:.4f}", r["at"]])
    return rows


def operation_rows(data):
    rows = []
    for f in data["formulas"]:
        p, o = f["paper_operations"], data["operations"][f["name"]]
        rows.append([f["equation"] + " " + f["name"], p["mult"], p["shift"], p["incr"], p["add"],
                     p["cos"], o["mult"], o["add"], o["fold"], o["shift"], o["mem"]])
    return rows


def paper_count(data):
    """(7)'s operations as the paper states them, in words."""
    p = next(f for f in data["formulas"] if f["name"] == "paper")["paper_operations"]
    return ", ".join([count_words(p["mult"], "multiplication"), count_words(p["shift"], "wired shift"),
                      count_words(p["incr"], "increment"), count_words(p["add"], "addition"),
                      count_words(p["cos"], "cosine")])


def shifter_words(data):
    n = sum(o["shift"] for o in data["operations"].values())
    if n == 0:
        return "has no shifter: every shift, the 1/2 included, is wiring"
    return "has %s besides the wired ones" % count_words(n, "shifter")


def up5k_polar_fmax(data, m):
    """The range of the polar blocks' UP5K Fmax, in words."""
    polar = {n for n, b in m["blocks"].items() if b.get("angles", True)}
    f = [num(r["fmax_up5k_mhz"]) for r in data["cost"] if r["config"] in polar]
    f = [x for x in f if x is not None]
    if not f:
        return "not placed in this run"
    lo, hi = round(min(f)), round(max(f))
    return "about %d MHz" % lo if lo == hi else "%d to %d MHz" % (lo, hi)


def sweep_rows(data):
    if not data["sweep"]:
        return None
    rows = []
    for st in range(0, 4):
        rows.append([f"STAGES={st}"] + [data["sweep"].get("%d,%d" % (st, ch), "") for ch in range(1, 5)])
    return rows


def fast_rows(by):
    pf, pp = by.get("paper_fast"), by.get("paper_pipe")
    if not (pf and pp):
        return None
    return [["paper_pipe (unpipelined)", LATENCY["paper_pipe"], pp["hx8k_lut4"], pp["hx8k_ff"],
             pp["hx8k_ram40"], pp["fmax_hx8k_mhz"]],
            ["paper_fast", LATENCY["paper_fast"], pf["hx8k_lut4"], pf["hx8k_ff"], pf["hx8k_ram40"],
             pf["fmax_hx8k_mhz"]]]


def render_report(data):
    """docs/hardware.md from the report's data (scripts/templates/hardware.md.j2)."""
    m = blocks.load()
    by = {r["config"]: r for r in data["cost"]}
    mva = data["mult_vs_add"]
    shell = ["rtl/" + f for f in blocks.fileset(m, "shell")]
    own = {b: "rtl/" + m["blocks"][b]["files"][-1] for b in ("fig2", "pipe", "paper_fast")}
    polar = "rtl/" + m["blocks"]["kim_pipe"]["files"][-1]  # the polar study blocks' one top
    ctx = {
        "d": data, "md_table": md_table, "own": own, "shell": shell, "polar": polar,
        "formula_rows": formula_rows(data), "accuracy_rows": accuracy_rows(data),
        "operation_rows": operation_rows(data), "paper_count": paper_count(data),
        "shifters": shifter_words(data), "up5k_polar": up5k_polar_fmax(data, m),
        "cost_header": [h for _, h in COST_COLUMNS],
        "cost_rows": [[r[k] for k, _ in COST_COLUMNS] for r in data["cost"]],
        "random_exp": len(str(data["n_random"])) - 1,
        "sweep_rows": sweep_rows(data), "spread": data.get("seed_spread"),
        "fast_rows": fast_rows(by), "fmax_target": FMAX_TARGET_MHZ,
        "paper_ratio": PAPER_MULTIPLIER_ELEMENTS / PAPER_ADDER_ELEMENTS,
        "paper_elements": (PAPER_MULTIPLIER_ELEMENTS, PAPER_ADDER_ELEMENTS),
        "mva_rows": [["12 x 12 multiplier", mva["m12"]["gates"], mva["m12"]["lut"], mva["m12"]["carry"]],
                     ["12-bit adder", mva["a12"]["gates"], mva["a12"]["lut"], mva["a12"]["carry"]],
                     ["ratio", f"{mva['m12']['gates'] / max(mva['a12']['gates'], 1):.1f}",
                      f"{mva['m12']['lut'] / max(mva['a12']['lut'], 1):.1f}", "-"]],
        "conclusions": conclusions(data),
    }
    return pages.render("hardware.md.j2", **ctx)


def more_or_less(a, b, more="more", less="less"):
    return less if a < b else more


def wins(data):
    """(7) against (2) and (3) at one result per clock and with one PROM."""
    by = {r["config"]: r for r in data["cost"]}
    L = {c: cost_value(by, c, "hx8k_lut4") for c in by}
    G = {c: cost_value(by, c, "generic_gates") for c in by}
    R = {c: cost_value(by, c, "mres_s_hx8k") for c in by}
    ops = data["operations"]
    p, k, i = L["paper_pipe"], L["kim_pipe"], L["ikedo_pipe"]
    lo, hi = sorted((k / p, i / p))
    cheaper = p < k and p < i
    head = ("Where (7) wins: against (2) and (3)." if cheaper else
            "Against (2) and (3), (7) is not the cheapest.")
    mem = (ops["paper"]["mem"], ops["kim"]["mem"], ops["ikedo"]["mem"])
    fewer_proms = mem[0] < mem[1] and mem[0] < mem[2]
    faster = R["paper_pipe"] > R["kim_pipe"] and R["paper_pipe"] > R["ikedo_pipe"]
    also = []
    if fewer_proms:
        also.append("needs fewer PROM copies (%d against %d and %d)" % mem)
    if faster:
        also.append("runs faster, because (2) and (3) chain two multipliers")
    parts = [f"At one result per clock the (7) block takes {p:.0f} HX8K LUTs against {k:.0f} "
             f"for Kim's (2) ({k / p:.1f} times) and {i:.0f} for corrected Ikedo (3) "
             f"({i / p:.1f} times); in generic gates {G['paper_pipe']:.0f} against "
             f"{G['kim_pipe']:.0f} and {G['ikedo_pipe']:.0f}."]
    if also:
        parts.append(" It also %s: " % " and ".join(also))
    else:
        parts.append(" Its PROM copies (%d against %d and %d) and its speed: " % mem)
    parts.append(f"{R['paper_pipe']:.0f} against {R['kim_pipe']:.0f} and {R['ikedo_pipe']:.0f} "
                 "million results per second on the HX8K.")
    ps, ks, iss = L["paper_seq"], L["kim_seq"], L["ikedo_seq"]
    same_order = (ps < ks and ps < iss) == cheaper
    parts.append(f"  With one PROM each the {'gap is the same' if same_order else 'order changes'}: "
                 f"{ps:.0f} against {ks:.0f} and {iss:.0f} LUTs.")
    claim = ("holds" if lo >= 1.5 else "holds only narrowly" if lo > 1 else "does not hold")
    by_paper = (f", not by the {data_ratio():.0f} of its multiplier-to-adder argument: the tables, "
                "registers, adders and handshakes are costs every form shares."
                if hi < data_ratio() else ".")
    parts.append(f"  The paper's claim that (2) and (3) cost much more hardware {claim}, by "
                 f"{lo:.1f} to {hi:.1f} times in LUTs{by_paper}")
    return "**%s** %s" % (head, "".join(parts))


def data_ratio():
    return PAPER_MULTIPLIER_ELEMENTS / PAPER_ADDER_ELEMENTS


def same_bits(data, a, b):
    """Whether formulas a and b show the same accuracy (worst, rms, where)
    on every sweep run for both."""
    acc = accuracy_by(data)
    keys = [mode for (f, mode) in acc if f == a and (b, mode) in acc]
    return bool(keys) and all({k: acc[(a, mode)][k] for k in ("worst", "rms", "at")}
                              == {k: acc[(b, mode)][k] for k in ("worst", "rms", "at")}
                              for mode in keys)


def ties(data):
    """(5) against (7): the same bits, an incrementer against a subtractor."""
    by = {r["config"]: r for r in data["cost"]}
    L = {c: cost_value(by, c, "hx8k_lut4") for c in by}
    d_pipe = (L["pts_pipe"] - L["paper_pipe"]) / L["paper_pipe"]
    d_seq = (L["pts_seq"] - L["paper_seq"]) / L["paper_seq"]
    tie = abs(d_pipe) < 0.05 and abs(d_seq) < 0.05
    if (d_pipe < 0) != (d_seq < 0):
        direction = "in opposite directions"
    else:
        direction = "both in favour of %s" % ("(5)" if d_pipe < 0 else "(7)")
    verdict = ("On an FPGA the paper's step from (5) to (7) is a tie." if tie else
               "The paper's step from (5) to (7) %s logic here." % (
                   "saves" if d_pipe > 0 and d_seq > 0 else "costs" if d_pipe < 0 and d_seq < 0
                   else "both saves and costs"))
    bits = ("(5) and (7) give the same bits on every input (their exact sums are equal; tested "
            "exhaustively at 8/8)" if same_bits(data, "pts", "paper") else
            "(5) and (7) should give the same bits (their exact sums are equal), but their "
            "accuracy differs in this run")
    return (f"**{'Where it ties: (5).' if tie else 'Against (5).'}** {bits} and differ by an "
            f"incrementer against a subtractor: {L['pts_pipe']:.0f} against "
            f"{L['paper_pipe']:.0f} LUTs at one result per clock, {L['pts_seq']:.0f} against "
            f"{L['paper_seq']:.0f} with one PROM: {abs(d_pipe) * 100:.0f} and "
            f"{abs(d_seq) * 100:.0f} per cent, {direction}.  {verdict}")


def cartesian(data):
    by = {r["config"]: r for r in data["cost"]}
    v = lambda c, col: cost_value(by, c, col)  # noqa: E731
    ops = data["operations"]["cart"]
    ram, pram = v("cart", "hx8k_ram40"), v("paper_pipe", "hx8k_ram40")
    rams = lambda n: "no block RAM" if not n else "%.0f SB_RAM40_4K" % n  # noqa: E731
    same_rate = v("cart", "clocks_per_result") == v("paper_pipe", "clocks_per_result")
    logic = more_or_less(v("paper_pipe", "hx8k_lut4"), v("cart", "hx8k_lut4"))
    memory = more_or_less(pram, ram, less="less")
    if pram == ram:
        memory = "as much"
    dsp_moves = v("cart", "up5k_mac16") >= ops["mult"] > 0
    cheaper_up5k = v("cart", "up5k_lut4") < v("paper_pipe", "up5k_lut4") and ram <= pram
    return (f"**Against the Cartesian form (1).** {count_words(ops['mult'], 'multiplier').capitalize()} "
            f"and {'no table' if not ops['mem'] else count_words(ops['mem'], 'table')}: "
            f"{v('cart', 'hx8k_lut4'):.0f} HX8K LUTs and {rams(ram)}, against "
            f"{v('paper_pipe', 'hx8k_lut4'):.0f} LUTs and {rams(pram)} for (7)"
            f"{' at the same rate' if same_rate else ''}, so (7) uses {logic} logic and "
            f"{memory} memory.  On the UP5K the Cartesian block "
            f"{'moves its multipliers into SB_MAC16' if dsp_moves else 'keeps multipliers in logic'}: "
            f"{v('cart', 'up5k_lut4'):.0f} LUTs, {v('cart', 'up5k_mac16'):.0f} SB_MAC16 and "
            f"{rams(v('cart', 'up5k_ram40'))}, against {v('paper_pipe', 'up5k_lut4'):.0f} LUTs, "
            f"{v('paper_pipe', 'up5k_mac16'):.0f} SB_MAC16 and {rams(v('paper_pipe', 'up5k_ram40'))} "
            f"for (7): with DSP blocks the Cartesian form is the "
            f"{'cheaper' if cheaper_up5k else 'dearer'} block.  What (7) keeps is its input: four "
            "angle codes instead of six components, and a normal perturbed by adding to its angles, "
            "the reason the paper keeps vectors polar.")


def one_prom(data):
    by = {r["config"]: r for r in data["cost"]}
    L = {c: cost_value(by, c, "hx8k_lut4") for c in by}
    R = {c: cost_value(by, c, "mres_s_hx8k") for c in by}
    ram = {c: cost_value(by, c, "hx8k_ram40") for c in ("paper_pipe", "paper_seq")}
    lookups = next(f for f in data["formulas"] if f["name"] == "paper")["lookups"]
    saved = L["paper_pipe"] - L["paper_seq"]
    per_pipe, per_seq = L["paper_pipe"] / R["paper_pipe"], L["paper_seq"] / R["paper_seq"]
    loses = R["fig2"] < R["paper_pipe"]
    return (f"**{'Where (7) loses: the one-PROM trade-off.' if loses else 'The one-PROM trade-off.'}** "
            f"Reading one PROM {count_words(lookups, 'time')} saves "
            f"{ram['paper_pipe'] - ram['paper_seq']:.0f} of {ram['paper_pipe']:.0f} block RAMs and "
            f"{'%.0f LUTs' % saved if saved >= 0 else 'no LUTs (it costs %.0f more)' % -saved} "
            f"({L['paper_pipe']:.0f} to {L['paper_seq']:.0f}; the paper-named Fig. 2 block "
            f"{L['fig2']:.0f}) for {fraction_words(R['fig2'] / R['paper_pipe'])} of the "
            f"throughput: {R['fig2']:.0f} million results per second against "
            f"{R['paper_pipe']:.0f}. Per result per second the "
            f"{'pipelined' if per_pipe < per_seq else 'one-PROM'} blocks are the cheaper ones.")


def accuracy_words(data):
    acc = accuracy_by(data)
    ka, ia, pa, sa = (acc.get((f, "random")) for f in ("kim", "ikedo", "paper", "pts"))
    ca = acc.get(("cart", "random"))
    best = min(x["worst"] for x in (ka, ia, pa, sa))
    leaders = [n for n, x in (("(7)", pa), ("(5)", sa)) if x["worst"] == best]
    lead = (" and ".join(leaders) + (" are the most accurate polar forms" if len(leaders) == 2
                                     else " is the most accurate polar form")
            if leaders else "(2) or (3), not (7), is the most accurate polar form")
    worse = ka["worst"] > pa["worst"] and ia["worst"] > pa["worst"]
    return (f"**Accuracy.** With the same table and one final rounding, {lead}: worst "
            f"{pa['worst']:.2f} LSB against {ka['worst']:.2f} (Kim) and {ia['worst']:.2f} (Ikedo) "
            "on the same random vectors at 12/12"
            + ("; products of two or three saturated cosines cost (2) and (3) their extra LSBs."
               if worse else ".")
            + f"  The Cartesian form from rounded components: {ca['worst']:.2f} LSB, "
            f"RMS {ca['rms']:.2f}.")


def fast_words(data):
    by = {r["config"]: r for r in data["cost"]}
    v = lambda c, col: cost_value(by, c, col)  # noqa: E731
    fast, pipe = v("paper_fast", "fmax_hx8k_mhz"), v("paper_pipe", "fmax_hx8k_mhz")
    if fast is None or pipe is None:
        return None
    met = "meets" if fast >= FMAX_TARGET_MHZ else "misses"
    extra_ff = v("paper_fast", "hx8k_ff") - v("paper_pipe", "hx8k_ff")
    extra_clk = LATENCY["paper_fast"] - LATENCY["paper_pipe"]
    copies = data["operations"]["paper"]["mem"]
    return (f"**Our fast block** (paper_fast) {met} the {FMAX_TARGET_MHZ} MHz target on the HX8K: "
            f"{fast:.1f} MHz at seed 1 against {pipe:.1f} MHz unpipelined, for {extra_clk} more "
            f"clock{'' if extra_clk == 1 else 's'} of latency ({LATENCY['paper_fast']} instead of "
            f"{LATENCY['paper_pipe']}) and {abs(extra_ff):.0f} {'more' if extra_ff >= 0 else 'fewer'} "
            f"flip-flops, with {v('paper_fast', 'hx8k_ram40'):.0f} SB_RAM40_4K "
            f"({count_words(copies, 'PROM1 copy', 'PROM1 copies')}: one read port per block RAM).")


def multiplier_words(data):
    m, a = data["mult_vs_add"]["m12"], data["mult_vs_add"]["a12"]
    g, lut = m["gates"] / max(a["gates"], 1), m["lut"] / max(a["lut"], 1)
    holds = ("the direction holds, multipliers dominate the arithmetic" if g > 1 and lut > 1 else
             "the direction does not hold here")
    return (f"**The paper's {PAPER_MULTIPLIER_ELEMENTS} against {PAPER_ADDER_ELEMENTS}.** A 12-bit "
            f"multiplier against a 12-bit adder is {g:.0f} to 1 in generic gates and {lut:.0f} to 1 in "
            f"iCE40 LUTs here, against {data_ratio():.0f} to 1 for the paper's catalogue parts: "
            f"{holds}.  But on an FPGA with DSP blocks (the UP5K's SB_MAC16) a multiplier costs no "
            "LUTs, and the comparison turns on block RAM and DSP counts instead.")


def conclusions(data):
    """Plain words; every comparison is computed from this run's numbers.
    The bullets whose blocks or sweeps this run lacks are left out."""
    by = {r["config"]: r for r in data["cost"]}
    acc = accuracy_by(data)
    out = []
    need = ("paper_pipe", "kim_pipe", "ikedo_pipe", "pts_pipe", "cart", "paper_seq", "pts_seq",
            "kim_seq", "ikedo_seq", "fig2")
    if all(c in by for c in need):
        out += [wins(data), ties(data), cartesian(data), one_prom(data)]
    if all((f, "random") in acc for f in ("kim", "ikedo", "paper", "pts", "cart")):
        out.append(accuracy_words(data))
    fast = fast_words(data)
    if fast:
        out.append(fast)
    out.append(multiplier_words(data))
    return out


def fast_sweep(sweep_dir):
    """Fmax of polardot_polar at FORMULA 7 over STAGES and MUL_CHUNKS (cost.sh --sweep)."""
    path = os.path.join(sweep_dir, "cost.tsv")
    if not os.path.exists(path):
        return None
    with open(path) as fh:
        rows = list(csv.DictReader(fh, delimiter="\t"))
    grid = {}
    for r in rows:
        m = re.match(r"paper_s(\d)m(\d)", r["config"])
        if m:
            grid[(int(m.group(1)), int(m.group(2)))] = r
    return grid


def seed_spread(cost_dir, config, seeds):
    """HX8K Fmax of one placed block over nextpnr seeds 1..seeds."""
    json_path = os.path.join(cost_dir, f"{config}.hx8k.json")
    if seeds == 0 or not os.path.exists(json_path):
        return None
    fmax = []
    with tempfile.TemporaryDirectory() as d:
        for seed in range(1, seeds + 1):
            log = os.path.join(d, f"s{seed}.log")
            subprocess.run(["nextpnr-ice40", "--hx8k", "--package", "ct256", "--json", json_path,
                            "--pcf-allow-unconstrained", "--timing-allow-fail", "--freq", "100",
                            "--seed", str(seed), "-q", "-l", log], check=True,
                           capture_output=True)
            with open(log) as fh:
                found = re.findall(r"Max frequency for clock +'clk_i[^']*': ([\d.]+) MHz", fh.read())
            if found:
                fmax.append(float(found[-1]))
    return fmax


def md_rows(lines):
    """The cells of markdown table lines, without the header's rule."""
    return [[c.strip() for c in ln.strip().strip("|").split("|")] for ln in lines
            if not set(ln.replace("|", "").strip()) <= set("-: ")]


def parse_report(text):
    """The Cost and Accuracy tables of a written docs/hardware.md, as
    (cost rows by config, keyed like cost.tsv; accuracy keyed like
    accuracy()): what the README's summary is made from."""
    cost = section(text, "Cost")
    accuracy = section(text, "Accuracy")
    if not cost or not accuracy:
        raise ValueError("docs/hardware.md has no Cost or Accuracy table")
    head, *rows = md_rows(cost)
    if head != [h for _, h in COST_COLUMNS]:
        raise ValueError("docs/hardware.md: unexpected Cost columns %s" % head)
    by = {r[0]: dict(zip([k for k, _ in COST_COLUMNS], r)) for r in rows}
    acc = {}
    for r in md_rows(accuracy)[1:]:
        f = r[0].split()[-1]
        acc[(f, "random")] = {"worst": float(r[4]), "rms": float(r[5]), "at": r[6],
                              "equation": r[0].split()[0]}
        if r[1][:1].isdigit():
            acc[(f, "exhaustive")] = {"worst": float(r[1]), "rms": float(r[2]),
                                      "vectors": int(r[3])}
    return by, acc


# The README's rows: block, and the formula's label beside its equation.
README_ROWS = [("kim_pipe", ""), ("ikedo_pipe", " corrected"), ("pts_pipe", ""), ("paper_pipe", ""),
               ("paper_fast", ", pipelined, latency %d" % LATENCY["paper_fast"]), ("cart", "")]


def readme_summary(by, acc):
    """The README's summary of docs/hardware.md (its generated block
    cost-summary, scripts/templates/cost-summary.md.j2): one result per clock
    on the HX8K, each block's logic, block RAM, Fmax and worst error, and the
    verdict on the paper's claim computed from them."""
    m = blocks.load()
    rows = []
    for cfg, label in README_ROWS:
        r, blk = by[cfg], m["blocks"][cfg]
        fm = num(r["fmax_hx8k_mhz"])
        rows.append({"top": blk["top"],
                     "formula": acc[(blk["formula"], "random")]["equation"] + label,
                     "lut": r["hx8k_lut4"], "ram": r["hx8k_ram40"],
                     "fmax": "%.0f MHz" % fm if fm is not None else "-",
                     "worst": acc[(blk["formula"], "random")]["worst"]})
    lut = {c: num(by[c]["hx8k_lut4"]) for c, _ in README_ROWS}
    lo, hi = sorted((lut["kim_pipe"] / lut["paper_pipe"], lut["ikedo_pipe"] / lut["paper_pipe"]))
    def figures(f, mode):
        a = acc.get((f, mode)) or {}
        return {k: a.get(k) for k in ("worst", "rms", "at", "vectors")}
    same = all(figures("pts", k) == figures("paper", k) for k in ("random", "exhaustive"))
    return pages.render(
        "cost-summary.md.j2", rows=rows, lo=lo, hi=hi,
        tie=abs(lut["pts_pipe"] - lut["paper_pipe"]) / lut["paper_pipe"] * 100,
        fewer_or_more="fewer" if lut["pts_pipe"] < lut["paper_pipe"] else "more",
        same_bits="which gives the same bits" if same else "whose bits differ in this run",
        up={c: num(by[c]["up5k_lut4"]) for c in ("cart", "paper_pipe")})


def manifest_formulas():
    """Every formula a block of rtl/blocks.json computes."""
    return sorted({b["formula"] for b in blocks.load()["blocks"].values()})


def section(text, title):
    """The lines of a section's table, from '## title' to the next '## '."""
    part = text.split("## " + title, 1)
    if len(part) < 2:
        return None
    body = part[1].split("\n## ", 1)[0]
    return [ln for ln in body.splitlines() if ln.startswith("| ")]


def check(args):
    """The written report is complete, and the committed one agrees with it
    where the results are deterministic (accuracy at 8/8, operation counts)."""
    problems = []
    with open(args.out) as fh:
        text = fh.read()
    cost, _ = read_cost(args.cost)
    for r in cost:
        if not any(ln.startswith(f"| {r['config']} |") for ln in section(text, "Cost") or []):
            problems.append(f"cost row {r['config']} missing")
    for f in manifest_formulas():
        if not any(ln.split("|")[1].strip().endswith(") " + f)
                   for ln in section(text, "Accuracy") or []):
            problems.append(f"accuracy row {f} missing")
    if not os.path.exists(args.png) or os.path.getsize(args.png) < 2000:
        problems.append(f"chart {args.png} missing or empty")
    if args.against:
        with open(args.against) as fh:
            committed = fh.read()
        ops_new, ops_old = section(text, "Operations"), section(committed, "Operations")
        if ops_new != ops_old:
            problems.append("operation counts differ from " + args.against)
        acc_new = {ln.split("|")[1]: ln.split("|")[2:5] for ln in section(text, "Accuracy")}
        for ln in section(committed, "Accuracy") or []:
            key = ln.split("|")[1]
            if key in acc_new and "not run" not in acc_new[key][0] and \
                    acc_new[key] != ln.split("|")[2:5] and "---" not in key:
                problems.append(f"8/8 accuracy of {key.strip()} differs from {args.against}")
        # The cell counts of every block this run synthesized: the same RTL
        # and tools give the same counts, so the committed page must agree.
        committed_cost = {}
        try:
            committed_cost, _ = parse_report(committed)
        except ValueError as e:
            problems.append(str(e))
        for r in cost:
            old = committed_cost.get(r["config"])
            if old is None:
                continue
            for k in DETERMINISTIC:
                if str(r[k]) != str(old[k]):
                    problems.append(f"{r['config']}: {k} is {r[k]} now, {old[k]} in "
                                    f"{args.against} (make report regenerates it)")
        for name in ("kim_pipe", "kim_seq", "ikedo_pipe", "ikedo_seq", "pts_pipe", "pts_seq",
                     "paper_pipe", "paper_seq", "paper_fast", "fig2", "pipe", "cart"):
            if not any(ln.startswith(f"| {name} |") for ln in section(committed, "Cost") or []):
                problems.append(f"{args.against} has no cost row for {name}")
    for p in problems:
        sys.stderr.write("report check: " + p + "\n")
    return 1 if problems else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true",
                    help="after writing, check the report (and --against, the committed one)")
    ap.add_argument("--against", help="the committed docs/hardware.md, for --check")
    ap.add_argument("--build")
    ap.add_argument("--cost")
    ap.add_argument("--out", required=True)
    ap.add_argument("--png")
    ap.add_argument("--json", help="also keep the run's data in this file (docs/hardware.json)")
    ap.add_argument("--render-from", metavar="JSON",
                    help="run nothing: write the page (--out) from a saved --json")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--sweep", help="cost.sh --sweep output directory (the fast block search)")
    ap.add_argument("--seeds", type=int, default=10,
                    help="nextpnr seeds for the fast block's Fmax spread (0: none)")
    args = ap.parse_args()
    if args.render_from:
        with open(args.render_from) as fh:
            write_atomic(args.out, render_report(json.load(fh)))
        print(f"report.py: wrote {args.out} from {args.render_from}")
        return 0
    missing = [o for o in ("build", "cost", "png") if not getattr(args, o)]
    if missing:
        ap.error("the following arguments are required: " + ", ".join("--" + o for o in missing))
    try:
        write_report(args)
    except subprocess.CalledProcessError as e:
        sys.stderr.write(f"report.py: {' '.join(e.cmd)} failed:\n{e.stderr}\n")
        return 1
    except (FileNotFoundError, tooljson.ToolOutputError) as e:
        sys.stderr.write(f"report.py: {e}\n")
        return 1
    print(f"report.py: wrote {args.out} and {args.png}")
    if args.check:
        status = check(args)
        print("report.py: check " + ("ok" if status == 0 else "FAILED"))
        return status
    return 0


if __name__ == "__main__":
    sys.exit(main())
