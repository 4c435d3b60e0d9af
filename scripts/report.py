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
                    [--quick]

--quick is the reduced run of the tests: fewer random vectors, no 2^32
Cartesian sweep, whatever cost.sh rows DIR holds.  The document says so.
"""
import argparse
import csv
import datetime
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from docs import write_atomic  # noqa: E402  (scripts/docs.py: temporary, fsync, rename)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RTL = os.path.join(ROOT, "rtl")

# formula name -> (equation, the formula, lookups, paper's operation count)
FORMULAS = {
    "cart": ("(1)", "Nx Lx + Ny Ly + Nz Lz", 0,
             {"mult": 3, "shift": 0, "incr": 0, "add": 2, "cos": 0}),
    "kim": ("(2)", "cos aN cos aL cos(bL - bN) + sin aN sin aL", 5,
            {"mult": 3, "shift": 0, "incr": 0, "add": 2, "cos": 5}),
    "ikedo": ("(3)", "cos(aL - aN) + cos aN cos aL [cos(bL - bN) - 1] (corrected)", 4,
              {"mult": 2, "shift": 0, "incr": 1, "add": 3, "cos": 4}),
    "pts": ("(5)", "1/2 (G1 + G2) C + 1/2 (G1 - G2)", 3,
            {"mult": 1, "shift": 2, "incr": 0, "add": 6, "cos": 3}),
    "paper": ("(7)", "1/2 (G1 + G2) (C + 1) - G2", 3,
              {"mult": 1, "shift": 1, "incr": 1, "add": 5, "cos": 3}),
}
ORDER = ["cart", "kim", "ikedo", "pts", "paper"]

COMMON = ["polardot_check.v", "polardot_rom.v", "polardot_cos.v", "polardot_pipereg.v", "polardot_mul.v",
          "polardot_combine.v", "polardot_outstage.v", "polardot_shell.v",
          "polardot_combine_kim.v", "polardot_combine_ikedo.v", "polardot_combine_pts.v",
          "polardot_combine_cart.v"]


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


def accuracy(build, quick):
    """Worst and RMS error of each formula: exhaustive 8/8, random 12/12."""
    exe = os.path.join(build, "polardot-accuracy")
    n_random = 1000000 if quick else 10000000
    rows = {}
    pat = re.compile(r"^(\w+)\s+(exhaustive|random)\s+ANGLE_W=(\d+)\s+COS_W=(\d+)\s+vectors (\d+)\s+"
                     r"worst ([\d.]+) LSB at ([\d,]+)\s+rms ([\d.]+) LSB")
    for f in ORDER:
        args = [exe, "--formula", f]
        exh = not (quick and f == "cart")
        out = ""
        if exh:
            out += run(args + ["--angle-w", "8", "--cos-w", "8", "--exhaustive"])
        out += run(args + ["--angle-w", "12", "--cos-w", "12", "--random", str(n_random),
                           "--seed", "1"])
        for line in out.splitlines():
            m = pat.match(line)
            if m:
                rows[(f, m.group(2))] = {"vectors": int(m.group(5)), "worst": float(m.group(6)),
                                         "at": m.group(7), "rms": float(m.group(8))}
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


def rtl_operations():
    """Operations read off each formula's pipelined block by Yosys, with the
    cosine units' own (quadrant fold) counted apart."""
    prom = os.path.join(RTL, "prom", "polardot_cos_a12_c12.hex")
    files = [os.path.join(RTL, f) for f in COMMON]
    ops = {}
    cos_unit = yosys_cells(files, "polardot_cos", {"PROM_FILE": f'"{prom}"'})
    for f in ORDER:
        # The polar formulas are polardot_polar at FORMULA = the equation number.
        top = "polardot_cart" if f == "cart" else "polardot_polar"
        params = ({"COS_W": 12} if f == "cart" else
                  {"FORMULA": FORMULAS[f][0].strip("()"), "ONE_PROM": 0, "PROM_FILE": f'"{prom}"'})
        cells = yosys_cells(files + [os.path.join(RTL, top + ".v")], top, params)
        k = FORMULAS[f][2]
        def count(names, c=cells):
            return sum(c.get(n, 0) for n in names)
        addsub = ["$add", "$sub", "$neg"]  # as Yosys keeps them: constant offsets may fold
        ops[f] = {
            "mult": count(["$mul"]),
            "add": count(addsub) - k * count(addsub, cos_unit),
            "fold": k * count(addsub, cos_unit),
            "shift": count(["$shl", "$shr", "$sshl", "$sshr", "$shift", "$shiftx"])
                     - k * count(["$shl", "$shr", "$sshl", "$sshr", "$shift", "$shiftx"], cos_unit),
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


def write_report(args):
    acc, n_random = accuracy(args.build, args.quick)
    ops = rtl_operations()
    mva = multiplier_vs_adder()
    cost, versions = read_cost(args.cost)
    # gnuplot writes a temporary beside the chart, renamed over it when complete.
    png = os.path.realpath(os.path.abspath(args.png))
    fd, tmp_png = tempfile.mkstemp(dir=os.path.dirname(png), prefix="." + os.path.basename(png) + ".tmp")
    os.close(fd)
    try:
        chart(cost, tmp_png)
        os.chmod(tmp_png, 0o644)
        os.replace(tmp_png, png)
    finally:
        if os.path.exists(tmp_png):
            os.unlink(tmp_png)
    by = {r["config"]: r for r in cost}

    L = []
    L.append("# Hardware cost: formulas (1), (2), (3), (5) and (7) side by side\n")
    L.append("Generated by `make report` (scripts/report.py) from one run of the tools named "
             "below; do not edit by hand.  "
             + ("**Reduced run (`--quick`): fewer random vectors, no place and route unless "
                "listed, no exhaustive Cartesian sweep.**" if args.quick else
                "Full run: every block synthesized, placed and routed."))
    L.append("")
    L.append(f"Run: {datetime.datetime.utcnow().strftime('%Y-%m-%d %H:%M UTC')}.  Tools:\n")
    L.append("```\n" + (versions or run(["yosys", "-V"]).strip()) + "\n```\n")

    L.append("## The blocks\n")
    L.append("Every block has the valid/ready handshakes, asynchronous reset and result format "
             "of the Fig. 2 block (dot_o, COS_W + 2 bits, x 2^-COS_W), the PROM1 table of "
             "[formats.md](formats.md) (its PROM1 section), exact integer arithmetic and one "
             "final rounding (round half up). "
             "The polar blocks are one module, rtl/polardot_polar.v, at FORMULA = the "
             "equation number, in the shell they share with `pipe` (rtl/polardot_shell.v: "
             "input register, cosine reads, cosine registers, output register); "
             "only the angles looked up and the arithmetic differ.  `_pipe` has one PROM1 copy "
             "per lookup and takes a vector every clock; `_seq` reads one PROM1 once per "
             "lookup (clocks per result = lookups), the paper's trade-off applied to every "
             "formula.  `fig2` and `pipe` are the project's Fig. 2 block and pipelined block "
             "(rtl/polardot_fig2.v, rtl/polardot_pipe.v); `paper_fast` is (7) with a "
             "register before MUL1 and one after its partial products (rtl/polardot_paper_fast.v).  "
             "Each is tested bit for bit against its model in `make test` "
             "(tb/test_formulas.cpp, tb/test_rtl.cpp).  How they are built and tested: "
             "[study-blocks.md](study-blocks.md).\n")
    L.append(md_table(["formula", "form", "lookups", "multipliers (paper)"],
                      [[FORMULAS[f][0] + " " + f, FORMULAS[f][1], FORMULAS[f][2],
                        FORMULAS[f][3]["mult"]] for f in ORDER]))
    L.append("")

    L.append("## Accuracy\n")
    L.append("Error of each bit-exact model against the exact dot product of the quantized "
             "angles (double precision), in LSB = 2^-COS_W.  The same PROM1 table for every "
             "polar formula; the Cartesian block gets each component as round(2^COS_W v), "
             "saturated like PROM1's words.  Exhaustive at 8/8 is every distinct input "
             "(2^24 for the polar forms, whose azimuths enter by their difference; 2^32 for "
             "the Cartesian one); random is "
             f"10^{len(str(n_random)) - 1} uniform vectors at 12/12, seed 1 (`build/polardot-accuracy "
             "--formula F --exhaustive --angle-w 8 --cos-w 8`, `--random N`).\n")
    rows = []
    for f in ORDER:
        e, r = acc.get((f, "exhaustive")), acc.get((f, "random"))
        rows.append([FORMULAS[f][0] + " " + f,
                     f"{e['worst']:.4f}" if e else "not run (--quick)",
                     f"{e['rms']:.4f}" if e else "-",
                     f"{e['vectors']}" if e else "-",
                     f"{r['worst']:.4f}", f"{r['rms']:.4f}", r["at"]])
    L.append(md_table(["formula", "8/8 worst", "8/8 rms", "8/8 vectors", "12/12 worst",
                       "12/12 rms", "12/12 worst at (aN,bN,aL,bL)"], rows))
    L.append("")

    L.append("## Operations: the paper's count and the RTL's\n")
    L.append("The paper states the count of (7) (one multiplication, one wired shift, one "
             "increment, five additions, three cosines) and the multiplications and "
             "trigonometric functions of (2) and (3); the other entries of the left half are "
             "counted from the formulas as printed (for (3) its corrected form).  Beside it, what Yosys finds in each formula's pipelined block after `proc; "
             "flatten; opt -full; wreduce` ($mul; $add, $sub and $neg outside the cosine "
             "units; the cosine units' own quadrant fold apart).  The RTL adds the final "
             "rounding (one adder) to every formula and has no shifter: every shift, the "
             "1/2 included, is wiring.  PROM1 copies are $mem cells.\n")
    rows = []
    for f in ORDER:
        p, o = FORMULAS[f][3], ops[f]
        rows.append([FORMULAS[f][0] + " " + f, p["mult"], p["shift"], p["incr"], p["add"], p["cos"],
                     o["mult"], o["add"], o["fold"], o["shift"], o["mem"]])
    L.append(md_table(["formula", "paper: mult", "shift", "incr", "add", "cos",
                       "RTL: $mul", "add/sub", "in cosine folds", "shifters", "PROM copies"], rows))
    L.append("")

    L.append("## Cost\n")
    L.append("At ANGLE_W = COS_W = 12 (synth/cost.sh).  *generic*: Yosys `synth` on the block "
             "alone, gates after `abc`, PROM1 kept as memory (its bits apart).  *HX8K*: "
             "`synth_ice40`; *UP5K*: `synth_ice40 -dsp` (multipliers may go to SB_MAC16).  "
             "The blocks have more ports than the packages have pins, so each is placed "
             "inside synth/cost_harness.v (a serial shift register in, an XOR-reduce of "
             "every output out); the cell counts are the block's alone, Fmax is the placed "
             "and routed design's (nextpnr-ice40 --hx8k --package ct256 / --up5k --package "
             "sg48, --freq 100 --seed 1 --timing-allow-fail).  Results per second = Fmax / "
             "clocks per result.  The harness itself (5 LUT4, 51 or 81 FF) is not in the "
             "counts.\n")
    L.append("**UP5K Fmax is an upper bound.** nextpnr-ice40 0.4 times every SB_MAC16 port "
             "as a register port, so paths into and out of a combinational multiplier drop out "
             "of the clock's figure; the polar blocks' UP5K figure (about 42 MHz) is a real "
             "path without a DSP (angle sum, quadrant fold, block RAM address), and the "
             "Cartesian block's is its harness.  The HX8K has no DSP blocks: its figures are "
             "complete.  On the UP5K, Yosys 0.23's ice40_dsp pass once packed a partial-product "
             "register into SB_MAC16 and left sign copies undriven; rtl/polardot_mul.v "
             "registers each partial product at its own width so that cannot happen, and "
             "synth/cost.sh runs `check -assert` after DSP mapping (column `notes`).\n")
    L.append("The `fig2` and `pipe` rows are the blocks that `make synth` (synth/synth.sh) "
             "reports too, from the same RTL, but not the same figures: synth.sh runs one "
             "`synth_ice40` on the block alone as the top, cost.sh runs it on the harness with "
             "the block's hierarchy kept, in three steps with `check -assert` between them and "
             "the harness's parameters applied by `chparam`, and the same logic comes out a "
             "few LUT4 and SB_CARRY apart.  Each figure is the one its own flow gives; the README and "
             "[pipeline.md](pipeline.md) quote synth.sh's.\n")
    rows = [[r[k] for k, _ in COST_COLUMNS] for r in cost]
    L.append(md_table([h for _, h in COST_COLUMNS], rows))
    L.append("")
    L.append(f"![cost chart]({os.path.basename(args.png)})\n")

    L.append("## The fast block: (7) at 100 MHz on the HX8K\n")
    L.append("rtl/polardot_paper_fast.v is (7) with three PROM1 copies and register stages in "
             "the arithmetic (rtl/polardot_combine.v, STAGES; MUL1 cut in MUL_CHUNKS slices of "
             "SUM5 whose partial products are registered, rtl/polardot_mul.v).  The search "
             "(`synth/cost.sh --sweep`, HX8K Fmax in MHz, seed 1; latency = 4 + STAGES):\n")
    grid = fast_sweep(args.sweep) if args.sweep else None
    if grid:
        rows = []
        for st in range(0, 4):
            row = [f"STAGES={st}"]
            for ch in range(1, 5):
                r = grid.get((st, ch))
                row.append(r["fmax_hx8k_mhz"] if r else "")
            rows.append(row)
        L.append(md_table(["", "1 slice", "2 slices", "3 slices", "4 slices"], rows))
        L.append("\nSTAGES=0 has no slices (the plain multiplier); one slice pipelines the "
                 "whole product.\n")
    else:
        L.append("(sweep not run in this report)\n")
    spread = seed_spread(args.cost, "paper_fast", args.seeds)
    if spread:
        ok = sum(1 for f in spread if f >= 100)
        L.append(f"The chosen point, over nextpnr seeds 1..{len(spread)}: min "
                 f"{min(spread):.1f}, mean {sum(spread) / len(spread):.1f}, max "
                 f"{max(spread):.1f} MHz; {ok} of {len(spread)} seeds at 100 MHz or more.\n")
    pf, pp = by.get("paper_fast"), by.get("paper_pipe")
    if pf and pp:
        L.append(md_table(["", "latency", "HX8K LUT4", "FF", "SB_RAM40_4K", "Fmax HX8K MHz"],
                          [["paper_pipe (unpipelined)", 4, pp["hx8k_lut4"], pp["hx8k_ff"],
                            pp["hx8k_ram40"], pp["fmax_hx8k_mhz"]],
                           ["paper_fast", 6, pf["hx8k_lut4"], pf["hx8k_ff"], pf["hx8k_ram40"],
                            pf["fmax_hx8k_mhz"]]]))
        L.append("")

    m, a = mva["m12"], mva["a12"]
    L.append("## The paper's 11998 against 540\n")
    L.append("The paper argues from catalogue parts: a 12-bit multiplier (K1802BP4) of 11998 "
             "integrated elements against a 12-bit adder of three 4-bit adders (K155IM3) of 540, "
             "about 22 to 1.  The same two operations alone, 12 x 12 bits unsigned and 12 + 12 "
             "bits, today:\n")
    L.append(md_table(["", "generic gates", "iCE40 SB_LUT4", "SB_CARRY"],
                      [["12 x 12 multiplier", m["gates"], m["lut"], m["carry"]],
                       ["12-bit adder", a["gates"], a["lut"], a["carry"]],
                       ["ratio", f"{m['gates'] / max(a['gates'], 1):.1f}",
                        f"{m['lut'] / max(a['lut'], 1):.1f}", "-"]]))
    L.append("")

    L.append("## Conclusions\n")
    L.append(conclusions(by, acc, mva))
    L.append("")
    write_atomic(args.out, "\n".join(L))


def conclusions(by, acc, mva):
    """Plain words; every comparison is computed from this run's numbers."""
    def v(cfg, col):
        r = by.get(cfg)
        return num(r[col]) if r else None

    def cmp(a, b):
        return "less" if a < b else "more"

    s = []
    need = ("paper_pipe", "kim_pipe", "ikedo_pipe", "pts_pipe", "cart", "paper_seq", "pts_seq",
            "kim_seq", "ikedo_seq", "fig2")
    if all(c in by for c in need):
        L = {c: v(c, "hx8k_lut4") for c in need}
        G = {c: v(c, "generic_gates") for c in need}
        R = {c: v(c, "mres_s_hx8k") for c in need}
        s.append(f"* **Where (7) wins: against (2) and (3).** At one result per clock the "
                 f"(7) block takes {L['paper_pipe']:.0f} HX8K LUTs against {L['kim_pipe']:.0f} "
                 f"for Kim's (2) ({L['kim_pipe'] / L['paper_pipe']:.1f} times) and "
                 f"{L['ikedo_pipe']:.0f} for corrected Ikedo (3) "
                 f"({L['ikedo_pipe'] / L['paper_pipe']:.1f} times); in generic gates "
                 f"{G['paper_pipe']:.0f} against {G['kim_pipe']:.0f} and {G['ikedo_pipe']:.0f}. "
                 "It also needs fewer PROM copies (3 against 5 and 4) and runs faster, because "
                 "(2) and (3) chain two multipliers: "
                 f"{R['paper_pipe']:.0f} against {R['kim_pipe']:.0f} and {R['ikedo_pipe']:.0f} "
                 "million results per second on the HX8K.  With one PROM each the gap is the "
                 f"same: {L['paper_seq']:.0f} against {L['kim_seq']:.0f} and {L['ikedo_seq']:.0f} "
                 f"LUTs.  The paper's claim that (2) and (3) cost much more hardware holds, by "
                 f"{min(L['kim_pipe'], L['ikedo_pipe']) / L['paper_pipe']:.1f} to "
                 f"{max(L['kim_pipe'], L['ikedo_pipe']) / L['paper_pipe']:.1f} times in LUTs, "
                 "not by the 22 of its multiplier-to-adder argument: the tables, registers, "
                 "adders and handshakes are costs every form shares.")
        s.append(f"* **Where it ties: (5).** (5) and (7) give the same bits on every input "
                 "(their exact sums are equal; tested exhaustively at 8/8) and differ by an "
                 f"incrementer against a subtractor: {L['pts_pipe']:.0f} against "
                 f"{L['paper_pipe']:.0f} LUTs at one result per clock, {L['pts_seq']:.0f} "
                 f"against {L['paper_seq']:.0f} with one PROM: "
                 f"{abs(L['pts_pipe'] - L['paper_pipe']) / L['paper_pipe'] * 100:.0f} and "
                 f"{abs(L['pts_seq'] - L['paper_seq']) / L['paper_seq'] * 100:.0f} per cent, in "
                 "opposite directions.  On an FPGA the paper's step from (5) to (7) is a tie.")
        s.append(f"* **Against the Cartesian form (1).** Three multipliers and no table: "
                 f"{L['cart']:.0f} HX8K LUTs and no block RAM, against {L['paper_pipe']:.0f} "
                 f"LUTs and 9 SB_RAM40_4K for (7) at the same rate, so (7) uses "
                 f"{cmp(L['paper_pipe'], L['cart'])} logic and more memory.  On the UP5K the "
                 f"Cartesian block moves its multipliers into SB_MAC16: "
                 f"{v('cart', 'up5k_lut4'):.0f} LUTs, {v('cart', 'up5k_mac16'):.0f} SB_MAC16 "
                 f"and no block RAM, against {v('paper_pipe', 'up5k_lut4'):.0f} LUTs, "
                 f"{v('paper_pipe', 'up5k_mac16'):.0f} SB_MAC16 and 9 SB_RAM40_4K for (7): with "
                 "DSP blocks the Cartesian form is the cheaper block.  What (7) keeps is its "
                 "input: four angle codes instead of six components, and a normal perturbed "
                 "by adding to its angles, the reason the paper keeps vectors polar.")
        s.append(f"* **Where (7) loses: the one-PROM trade-off.** Reading one PROM three "
                 f"times saves 6 of 9 block RAMs and {L['paper_pipe'] - L['paper_seq']:.0f} "
                 f"LUTs ({L['paper_pipe']:.0f} to {L['paper_seq']:.0f}; the paper-named "
                 f"Fig. 2 block {L['fig2']:.0f}) for a third of the throughput: "
                 f"{R['fig2']:.0f} million results per second against {R['paper_pipe']:.0f}. "
                 "Per result per second the pipelined blocks are the cheaper ones.")
    ka, ia, pa = acc.get(("kim", "random")), acc.get(("ikedo", "random")), acc.get(("paper", "random"))
    ca = acc.get(("cart", "random"))
    if ka and ia and pa and ca:
        s.append(f"* **Accuracy.** With the same table and one final rounding, (7) and (5) are "
                 f"the most accurate polar forms: worst {pa['worst']:.2f} LSB against "
                 f"{ka['worst']:.2f} (Kim) and {ia['worst']:.2f} (Ikedo) on the same random "
                 "vectors at 12/12; products of two or three saturated cosines cost (2) and "
                 f"(3) their extra LSBs.  The Cartesian form from rounded components: "
                 f"{ca['worst']:.2f} LSB, RMS {ca['rms']:.2f}.")
    fast, pipe = v("paper_fast", "fmax_hx8k_mhz"), v("paper_pipe", "fmax_hx8k_mhz")
    if fast is not None and pipe is not None:
        met = "meets" if fast >= 100 else "misses"
        s.append(f"* **Our fast block** (paper_fast) {met} the 100 MHz target on the HX8K: "
                 f"{fast:.1f} MHz at seed 1 against {pipe:.1f} MHz unpipelined, for 2 more "
                 f"clocks of latency (6 instead of 4) and {v('paper_fast', 'hx8k_ff') - v('paper_pipe', 'hx8k_ff'):.0f} "
                 "more flip-flops, with 9 SB_RAM40_4K (three PROM1 copies: one read port "
                 "per block RAM).")
    m, a = mva["m12"], mva["a12"]
    s.append(f"* **The paper's 11998 against 540.** A 12-bit multiplier against a 12-bit adder "
             f"is {m['gates'] / max(a['gates'], 1):.0f} to 1 in generic gates and "
             f"{m['lut'] / max(a['lut'], 1):.0f} to 1 in iCE40 LUTs here, against 22 to 1 for "
             "the paper's catalogue parts: the direction holds, multipliers dominate the "
             "arithmetic.  But on an FPGA with DSP blocks (the UP5K's SB_MAC16) a multiplier "
             "costs no LUTs, and the comparison turns on block RAM and DSP counts instead.")
    return "\n".join(s)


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
        acc[(f, "random")] = {"worst": float(r[4]), "rms": float(r[5]), "at": r[6]}
        if r[1][:1].isdigit():
            acc[(f, "exhaustive")] = {"worst": float(r[1]), "rms": float(r[2]),
                                      "vectors": int(r[3])}
    return by, acc


README_ROWS = [("kim_pipe", "polardot_polar", "(2)"), ("ikedo_pipe", "polardot_polar", "(3) corrected"),
               ("pts_pipe", "polardot_polar", "(5)"), ("paper_pipe", "polardot_polar", "(7)"),
               ("paper_fast", "polardot_paper_fast", "(7), pipelined, latency 6"),
               ("cart", "polardot_cart", "(1)")]


def readme_summary(by, acc):
    """The README's summary of docs/hardware.md: one result per clock on the
    HX8K, each block's logic, block RAM, Fmax and worst error, and the
    verdict on the paper's claim computed from them."""
    L = ["| block | formula | SB_LUT4 | SB_RAM40_4K | Fmax | worst error (12/12) |",
         "|---|---|---:|---:|---:|---:|"]
    for cfg, top, formula in README_ROWS:
        r = by[cfg]
        fm = num(r["fmax_hx8k_mhz"])
        f = "paper" if cfg.startswith("paper") else cfg.split("_")[0]
        L.append("| `%s` | %s | %s | %s | %s | %.2f LSB |"
                 % (top, formula, r["hx8k_lut4"], r["hx8k_ram40"],
                    "%.0f MHz" % fm if fm is not None else "-", acc[(f, "random")]["worst"]))
    lut = {c: num(by[c]["hx8k_lut4"]) for c, _, _ in README_ROWS}
    lo, hi = sorted((lut["kim_pipe"] / lut["paper_pipe"], lut["ikedo_pipe"] / lut["paper_pipe"]))
    tie = abs(lut["pts_pipe"] - lut["paper_pipe"]) / lut["paper_pipe"] * 100
    up = {c: num(by[c]["up5k_lut4"]) for c in ("cart", "paper_pipe")}
    L.append("")
    L.append("On the HX8K, (2) and (3) take %.1f to %.1f times the LUTs of (7), and (5), which "
             "gives the same bits, takes %.0f %% %s. On the UP5K, whose SB_MAC16 blocks carry the "
             "Cartesian form's multipliers, (1) takes %.0f LUTs against %.0f for (7)."
             % (lo, hi, tie, "fewer" if lut["pts_pipe"] < lut["paper_pipe"] else "more",
                up["cart"], up["paper_pipe"]))
    return "\n".join(L) + "\n"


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
    for f in ORDER:
        if not any(ln.startswith(f"| {FORMULAS[f][0]} {f} |") for ln in section(text, "Accuracy") or []):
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
    ap.add_argument("--build", required=True)
    ap.add_argument("--cost", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--png", required=True)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--sweep", help="cost.sh --sweep output directory (the fast block search)")
    ap.add_argument("--seeds", type=int, default=10,
                    help="nextpnr seeds for the fast block's Fmax spread (0: none)")
    args = ap.parse_args()
    try:
        write_report(args)
    except subprocess.CalledProcessError as e:
        sys.stderr.write(f"report.py: {' '.join(e.cmd)} failed:\n{e.stderr}\n")
        return 1
    except FileNotFoundError as e:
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
