#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""A block's iCE40 netlist simulated in Icarus against its RTL (the CTests
netlist.*, tb/netlist/CMakeLists.txt).

  netlist.py synth --block B [--widths A:C] --out DIR
      synth/synth.sh --block B --out DIR (Yosys synth_ice40, check -assert,
      write_verilog -noattr) writes DIR/B_aA_cC_ice40.v; from it come
        DIR/B_aA_cC_written.v  that file with its top module renamed
                               TOP_netlist (the text otherwise untouched)
        DIR/B_aA_cC_split.v    the same netlist read back by Yosys, its
                               multi-bit wires split (splitnets, opt_clean
                               -purge) and its top renamed: the same cells
                               and connections, about 2.5 times faster in
                               Icarus; its cell counts are checked against
                               the written file's
  netlist.py sim --block B [--widths A:C] --dir DIR [--netlist split|written]
                 [--seed S] [--results N] [--mutant K [--mutation invert|bit]]
                 --work WORKDIR
      compiles tb/netlist/tb_netlist.v with the block's RTL, that netlist
      and Yosys' iCE40 cell models, and runs it (+seed, +n).  Exit 0 when
      the bench prints PASS.  With --mutant K a copy of the netlist is
      corrupted first: one SB_LUT4 that drives a flip-flop's D input,
      picked from K, gets its output inverted (LUT_INIT complemented) or,
      with --mutation bit, one LUT_INIT bit its inputs can select flipped;
      the exit is then 0 only when the bench stops on a MISMATCH (the bench
      can fail), 1 when the mutant survives.

Exit status: 0 pass, 1 fail, 2 bad usage or a tool missing.
"""
import argparse
import os
import random
import re
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import blocks  # noqa: E402  (scripts/blocks.py: rtl/blocks.json)

BENCH = os.path.join(HERE, "tb_netlist.v")
SYNTH_SH = os.path.join(ROOT, "synth", "synth.sh")
BENCH_PARAMS = {"DESIGN"}  # the manifest parameters tb_netlist passes on (polardot_axis's)


class Error(Exception):
    pass


def tag(block, widths):
    a, c = blocks.split_widths(widths)
    return "%s_a%d_c%d" % (block, a, c)


def bench_setup(m, block):
    """The block's top and the bench's -P parameters for it (BUS, DESIGN)."""
    b = blocks.block(m, block)
    params = blocks.params(m, block)
    unknown = sorted(set(params) - BENCH_PARAMS)
    if unknown:
        raise Error("block %s has parameters tb_netlist cannot set: %s" % (block, ", ".join(unknown)))
    bench = {"BUS": 1 if b.get("bus") == "axis" else 0}
    bench.update(params)
    return b["top"], bench


def rename_top(text, top, new):
    """The netlist with its one module, top, renamed new."""
    modules = re.findall(r"^module\s+(\S+?)\s*\(", text, flags=re.M)
    if modules != [top]:
        raise Error("expected one module %s in the netlist, found %s" % (top, modules or "none"))
    return re.sub(r"^module\s+%s\s*\(" % re.escape(top), "module %s(" % new, text, count=1, flags=re.M)


def cell_counts(text):
    """Instances of each iCE40 cell type (SB_*) in a write_verilog netlist."""
    counts = {}
    for cell in re.findall(r"^\s*(SB_\w+)\s*(?:#\(|\\?\S+\s*\()", text, flags=re.M):
        counts[cell] = counts.get(cell, 0) + 1
    return counts


LUT_RE = re.compile(r"SB_LUT4\s*#\(\s*\.LUT_INIT\(16'h([0-9a-fA-F]{4})\)\s*\)\s*(\\\S+|\S+)\s*\((.*?)\);",
                    re.S)


def luts(text):
    """Every SB_LUT4: (name, INIT, {pin: connection}, (start, end) of INIT's hex digits)."""
    out = []
    for mt in LUT_RE.finditer(text):
        pins = dict((p, e.strip()) for p, e in re.findall(r"\.(I[0-3]|O)\(([^()]*)\)", mt.group(3)))
        out.append((mt.group(2), int(mt.group(1), 16), pins, mt.span(1)))
    return out


def live_bits(pins):
    """The LUT_INIT bits the LUT's inputs can select: index bit k is input
    Ik; an input tied to a constant (or left open: 0) fixes that index bit,
    and two inputs on the same net select only equal bits."""
    const = {"1'h0": 0, "1'b0": 0, "1'h1": 1, "1'b1": 1}
    nets = [pins.get("I%d" % k, "1'h0") for k in range(4)]
    bits = []
    for i in range(16):
        ok = True
        for k in range(4):
            v = (i >> k) & 1
            if nets[k] in const and const[nets[k]] != v:
                ok = False
            for j in range(k):
                if nets[j] == nets[k] and nets[k] not in const and ((i >> j) & 1) != v:
                    ok = False
        if ok:
            bits.append(i)
    return bits


FF_RE = re.compile(r"^\s*SB_DFF\w*\s+(?:\\\S+|\S+)\s*\((.*?)\);", re.S | re.M)


def ff_inputs(text):
    """The nets on the D pins of the netlist's flip-flops (SB_DFF*)."""
    return set(d.strip() for body in FF_RE.findall(text) for d in re.findall(r"\.D\(([^()]*)\)", body))


def mutate(text, k, mode="invert"):
    """The netlist with one SB_LUT4 corrupted, and what was done.  The LUT
    is picked from k among those that drive a flip-flop's D input directly
    (so a wrong output is loaded, not maybe masked further on); mode
    "invert" complements its LUT_INIT (its output inverted), "bit" flips
    one LUT_INIT bit its inputs can select, also picked from k (subtler: a
    bit that only a rare input combination selects can survive a short
    run)."""
    d_nets = ff_inputs(text)
    cells = [c for c in luts(text) if live_bits(c[2]) and c[2].get("O") in d_nets]
    if not cells:
        raise Error("no SB_LUT4 drives a flip-flop's D input in the netlist")
    rng = random.Random(k)
    name, init, pins, (start, end) = cells[rng.randrange(len(cells))]
    if mode == "invert":
        new = init ^ 0xFFFF
        what = "SB_LUT4 %s: output inverted, LUT_INIT 16'h%04x -> 16'h%04x" % (name, init, new)
    else:
        bit = rng.choice(live_bits(pins))
        new = init ^ (1 << bit)
        what = "SB_LUT4 %s: LUT_INIT bit %d flipped, 16'h%04x -> 16'h%04x" % (name, bit, init, new)
    return text[:start] + "%04x" % new + text[end:], what


def verdict(output, rc, expect_mismatch):
    """(ok, line): the bench's PASS, MISMATCH or TOO FEW line and whether
    that is the outcome wanted."""
    found = {}
    for line in output.splitlines():
        for key in ("PASS block", "MISMATCH block", "TOO FEW block"):
            if line.startswith(key) and key not in found:
                found[key] = line
    if expect_mismatch:
        if rc != 0 and "MISMATCH block" in found:
            return True, found["MISMATCH block"]
        return False, found.get("PASS block") or found.get("TOO FEW block") or "no MISMATCH line"
    if rc == 0 and "PASS block" in found and len(found) == 1:
        return True, found["PASS block"]
    return False, found.get("MISMATCH block") or found.get("TOO FEW block") or "no PASS line"


def run(cmd, **kw):
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)


def cmd_synth(a, m):
    a_w, c_w = blocks.split_widths(a.widths)
    top, _ = bench_setup(m, a.block)
    os.makedirs(a.out, exist_ok=True)
    env = dict(os.environ)
    env["PATH"] = os.path.dirname(os.path.abspath(a.yosys)) + os.pathsep + env.get("PATH", "")
    r = run(["bash", SYNTH_SH, "--out", a.out, "--block", a.block, "--angle-w", str(a_w),
             "--cos-w", str(c_w)], env=env)
    sys.stdout.write(r.stdout)
    if r.returncode != 0:
        raise Error("synth/synth.sh failed (exit %d)" % r.returncode)
    t = tag(a.block, a.widths)
    raw = os.path.join(a.out, t + "_ice40.v")
    with open(raw, encoding="utf-8") as f:
        text = f.read()
    written = os.path.join(a.out, t + "_written.v")
    with open(written, "w", encoding="utf-8") as f:
        f.write(rename_top(text, top, top + "_netlist"))
    split = os.path.join(a.out, t + "_split.v")
    r = run([a.yosys, "-q", "-p",
             "read_verilog -lib +/ice40/cells_sim.v; read_verilog %s; hierarchy -top %s; "
             "splitnets; opt_clean -purge; rename %s %s_netlist; write_verilog -noattr %s"
             % (raw, top, top, top, split)])
    if r.returncode != 0:
        sys.stdout.write(r.stdout)
        raise Error("yosys could not read back %s" % raw)
    with open(split, encoding="utf-8") as f:
        got, want = cell_counts(f.read()), cell_counts(text)
    if got != want or not want:
        raise Error("%s has cells %s, %s has %s" % (split, got, raw, want))
    print("netlist %s: %s; %s, %s" % (t, ", ".join("%d %s" % (n, c) for c, n in sorted(want.items())),
                                      written, split))


def cmd_sim(a, m):
    top, bench = bench_setup(m, a.block)
    t = tag(a.block, a.widths)
    a_w, c_w = blocks.split_widths(a.widths)
    src = os.path.join(a.dir, "%s_%s.v" % (t, a.netlist))
    if not os.path.isfile(src):
        raise Error("no netlist %s (netlist.py synth --block %s --out %s)" % (src, a.block, a.dir))
    os.makedirs(a.work, exist_ok=True)
    net = src
    if a.mutant is not None:
        with open(src, encoding="utf-8") as f:
            text, what = mutate(f.read(), a.mutant, a.mutation)
        net = os.path.join(a.work, "%s_mutant%d_%s.v" % (t, a.mutant, a.mutation))
        with open(net, "w", encoding="utf-8") as f:
            f.write(text)
        print("mutant %d of %s: %s" % (a.mutant, os.path.basename(src), what))
    cells = a.cells or os.path.join(os.path.dirname(os.path.realpath(a.yosys)), "..", "share", "yosys",
                                    "ice40", "cells_sim.v")
    if not os.path.isfile(cells):
        raise Error("no iCE40 cell models %s (give --cells)" % cells)
    vvp_file = os.path.join(a.work, "tb.vvp")
    params = {"BLOCK": '"%s"' % a.block, "ANGLE_W": a_w, "COS_W": c_w,
              "PROM_FILE": '"%s"' % blocks.prom_table(m, a.widths)}
    params.update(bench)
    cmd = [a.iverilog, "-g2005", "-DNO_ICE40_DEFAULT_ASSIGNMENTS", "-DRTL_TOP=" + top,
           "-DNET_TOP=%s_netlist" % top, "-s", "tb_netlist", "-o", vvp_file]
    cmd += ["-Ptb_netlist.%s=%s" % kv for kv in sorted(params.items())]
    cmd += [cells, net] + blocks.sources(m, a.block) + [BENCH]
    r = run(cmd)
    if r.returncode != 0:
        sys.stdout.write(r.stdout)
        raise Error("iverilog failed (exit %d)" % r.returncode)
    plus = ["+seed=%d" % a.seed, "+n=%d" % a.results]
    if a.reset_at is not None:
        plus.append("+reset_at=%d" % a.reset_at)
    r = run([a.vvp, "-n", vvp_file] + plus, cwd=a.work)
    sys.stdout.write(r.stdout)
    ok, line = verdict(r.stdout, r.returncode, a.mutant is not None)
    if a.mutant is None:
        print("%s: %s" % ("ok" if ok else "FAIL", line))
    elif ok:
        print("ok: the bench caught the mutant: %s" % line)
    else:
        print("FAIL: the mutant survived (the bench did not report a mismatch): %s" % line)
    return 0 if ok else 1


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    for name in ("synth", "sim"):
        p = sub.add_parser(name)
        p.add_argument("--block", required=True)
        p.add_argument("--widths", default="12:12", help="ANGLE_W:COS_W")
        p.add_argument("--yosys", default="yosys")
    p = sub.choices["synth"]
    p.add_argument("--out", required=True, help="directory of the netlists")
    p = sub.choices["sim"]
    p.add_argument("--dir", required=True, help="netlist.py synth's --out")
    p.add_argument("--netlist", choices=("split", "written"), default="split")
    p.add_argument("--work", required=True, help="directory of this run's files")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--results", type=int, default=1000)
    p.add_argument("--reset-at", type=int, help="clock of the reset mid-run (bench default: --results)")
    p.add_argument("--mutant", type=int, help="corrupt one LUT_INIT bit first; pass only on a MISMATCH")
    p.add_argument("--mutation", choices=("invert", "bit"), default="invert",
                   help="--mutant's corruption: the LUT's output inverted, or one LUT_INIT bit flipped")
    p.add_argument("--iverilog", default="iverilog")
    p.add_argument("--vvp", default="vvp")
    p.add_argument("--cells", help="Yosys' ice40/cells_sim.v (default: beside the yosys given)")
    a = ap.parse_args(argv)
    try:
        tools = [a.yosys] + ([a.iverilog, a.vvp] if a.cmd == "sim" else [])
        for tool in tools:
            if not shutil.which(tool):
                raise Error("%s not found" % tool)
        a.yosys = shutil.which(a.yosys)
        m = blocks.load()
        if a.cmd == "synth":
            cmd_synth(a, m)
            return 0
        return cmd_sim(a, m)
    except (Error, blocks.ManifestError, ValueError, OSError) as e:
        print("netlist.py: %s" % e, file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
