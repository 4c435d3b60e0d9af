#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Simulate a board's bitstream: the placed and routed .asc of
board/bitstream.py, turned back into Verilog by icebox_vlog, run in Icarus
with Yosys's iCE40 cell models and driven through its UART pins by
tb/board/bitstream/tb_bitstream.v, every result compared with the golden
model.

  board/bitstream_sim.py BOARD [--build DIR] [--out DIR] [--random N]
        [--seed S] [--corners] [--quick] [--jobs J] [--mutate-prom]
        [--rts-pause] [--polardot-sim EXE]

The vectors: --corners (polardot-sim --corners, 760), --quick (the first
few corners and eight vectors that read PROM1's first words), then --random
N (polardot-sim --random N --seed S); the expected results are
polardot-sim's (the golden model, its CSV's dot_code).  The frames and the
expected replies come from board/frames.py (docs/formats.md, "The UART
frames", in Python, apart from the RTL and the C++ tool), written as
$readmemh files; the bench compares every
reply frame byte for byte.  The stream: the vectors, a status query (all
five counters 0), one vector frame with a wrong check byte (notice 1, never
computed), the rest of the vectors, a status query (bad check bytes 1).
At most 16 frames are unanswered at any time (the board's vector FIFO).

The PLL: icebox_vlog keeps it as a cell (SB_PLL40_CORE or SB_PLL40_PAD);
the bench's pass-through model (tb_bitstream.v) takes its place, so the
simulation clock is the PLL's output, CLK_HZ of the build, and the UART bit
time is the build's round(CLK_HZ / BAUD) clocks.  The model checks the
divisors in the bitstream against icepll's.  For SB_PLL40_PAD, icebox_vlog
leaves the PLL's pad unconnected (the pad is the PLL's, not an I/O cell's),
so this script ties it to the CLK port of the pcf.

--jobs J splits the vectors over J vvp processes (one compile), each a
power-up and its own stream.  --mutate-prom flips one bit of PROM1's table
in the .asc (bit 0 of word 0 of the first block RAM holding PROM1's first
words) before icebox_vlog: the run must then report results that differ
from the golden model's (the exit status is inverted: 0 when the bench
caught it).

The summary (JSON) goes to standard output, the log to standard error.
Exit status: 0 every reply as expected, 1 a mismatch, 2 a tool failed.
"""
import argparse
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bitstream  # noqa: E402

ROOT = bitstream.ROOT
BENCH = os.path.join(ROOT, "tb", "board", "bitstream", "tb_bitstream.v")
ANGLE_W = 12
COS_W = 12
WINDOW = 16  # frames unanswered at most: the board's VEC_DEPTH
MAX_FRAMES = 8192  # the bench's memories
FRAME_BYTES = 10  # the bench's host frame word: a length byte, up to 9 bytes
RESULT_BYTES = 4
NOTICE_BYTES = 14  # a length byte, up to 13 bytes
QUICK_PROM_VECTORS = [(a, a, 0, 0) for a in range(8)]  # sums = a: PROM1 words 0..7


def log(msg):
    print("bitstream_sim.py: " + msg, file=sys.stderr, flush=True)


# The frames (docs/formats.md, "The UART frames"): board/frames.py, the
# contract's Python implementation, apart from the RTL and the C++ tool.
from frames import corrupt, crc7, notice_frame, query_frame, result_frame, vector_frame  # noqa: E402,F401


# ---------------------------------------------------------------- the stream

class Stream:
    """The host's frames and the replies expected, in the order of each kind
    (results, notices), with the sequence numbers running 0..63."""

    def __init__(self):
        self.frames, self.results, self.notices = [], [], []
        self.seq = 0

    def _next(self):
        s = self.seq
        self.seq = (self.seq + 1) % 64
        return s

    def vector(self, codes, dot):
        s = self._next()
        self.frames.append(vector_frame(s, codes))
        self.results.append(result_frame(s, dot))

    def query(self, counters):
        s = self._next()
        self.frames.append(query_frame(s))
        self.notices.append(notice_frame(s, 0, counters))

    def bad_check(self):
        s = self._next()
        self.frames.append(corrupt(vector_frame(s, (1, 2, 3, 4))))
        self.notices.append(notice_frame(s, 1))


def plan(vectors, corrupt_after=None):
    """(frames, results, notices) for vectors [(codes, dot)]: a status query
    after corrupt_after vectors (all counters 0), then a vector frame with a
    bad check byte (notice 1, never computed), the rest, and a final status
    query (bad check bytes 1).  The host waits for each status reply before
    it sends the next frame (write_stream)."""
    n = len(vectors)
    corrupt_after = n // 2 if corrupt_after is None else min(corrupt_after, n)
    st = Stream()
    for i in range(n + 1):
        if i == corrupt_after:
            st.query([0, 0, 0, 0, 0])
            st.bad_check()
        if i < n:
            st.vector(*vectors[i])
    st.query([0, 1, 0, 0, 0])
    return st.frames, st.results, st.notices


def hex_word(data, nbytes, with_len, barrier=False):
    """One $readmemh word: [length byte (top bit: barrier),] the bytes first
    to last, zero-padded."""
    data = list(data)
    body = data + [0] * (nbytes - len(data) - (1 if with_len else 0))
    word = ([len(data) | (0x80 if barrier else 0)] if with_len else []) + body
    return "".join("%02x" % b for b in word)


def write_hex(path, words):
    with open(path, "w", encoding="ascii") as f:
        for w in words:
            f.write(w + "\n")


def write_stream(out, name, frames, results, notices):
    files = {"frames": os.path.join(out, name + ".frames.hex"),
             "results": os.path.join(out, name + ".results.hex"),
             "notices": os.path.join(out, name + ".notices.hex")}
    # a status query is a barrier: its reply must come before the next frame goes
    write_hex(files["frames"], [hex_word(f, FRAME_BYTES, True, barrier=(f[0] & 0xC0) == 0xC0)
                                for f in frames])
    write_hex(files["results"], [hex_word(r, RESULT_BYTES, False) for r in results])
    write_hex(files["notices"], [hex_word(n, NOTICE_BYTES, True) for n in notices])
    return files


# ---------------------------------------------------------------- the golden model

def read_golden_csv(path):
    """polardot-sim's output: [((alpha_n, beta_n, alpha_l, beta_l), dot_code)]."""
    rows = []
    with open(path, newline="", encoding="utf-8") as f:
        for r in csv.DictReader(f):
            rows.append(((int(r["alpha_n"]), int(r["beta_n"]), int(r["alpha_l"]),
                          int(r["beta_l"])), int(r["dot_code"])))
    return rows


def golden(sim_exe, out, args, name):
    path = os.path.join(out, name + ".golden.csv")
    cmd = [sim_exe] + args + ["-o", path]
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if proc.returncode != 0:
        raise bitstream.ToolError("%s failed: %s" % (" ".join(cmd), proc.stdout[-500:]))
    return read_golden_csv(path)


def golden_inputs(sim_exe, out, vectors):
    path = os.path.join(out, "extra.csv")
    with open(path, "w", encoding="ascii") as f:
        for v in vectors:
            f.write("%d,%d,%d,%d\n" % v)
    return golden(sim_exe, out, ["--input", path], "extra")


def vector_set(sim_exe, out, corners, quick, random_n, seed):
    vecs = []
    if quick:
        vecs += golden_inputs(sim_exe, out, QUICK_PROM_VECTORS)
        vecs += golden(sim_exe, out, ["--corners"], "corners")[:quick]
    if corners:
        vecs += golden(sim_exe, out, ["--corners"], "corners")
    if random_n:
        vecs += golden(sim_exe, out, ["--random", str(random_n), "--seed", str(seed)], "random")
    return vecs


def split(items, n):
    return [items[i::n] for i in range(n)] if n > 1 else [items]


# ---------------------------------------------------------------- the netlist

def mutate_prom(asc_text):
    """Flip bit 0 of word 0 of the first block RAM whose word 0 is 0xffff
    (PROM1's first words, cos 0 saturated: its table starts 4095, 4095, ...).
    .ram_data line i is INIT_i, word 0 the last four hex digits of line 0."""
    lines = asc_text.split("\n")
    for i, line in enumerate(lines):
        if line.startswith(".ram_data") and i + 1 < len(lines) and lines[i + 1].endswith("ffff"):
            lines[i + 1] = lines[i + 1][:-1] + "e"
            return "\n".join(lines), line.strip()
    raise bitstream.ToolError("no block RAM with PROM1's first words (0xffff) in the .asc")


def patch_pll(netlist):
    """Name the PLL cell's module for the bench's pass-through model and,
    for SB_PLL40_PAD, connect its pad to the CLK port (icebox_vlog leaves
    it on a wire of its own).  Returns (text, the PLL primitive or None)."""
    m = re.search(r"^(SB_PLL40_(?:CORE|PAD)) #\(", netlist, re.M)
    if not m:
        return netlist, None
    prim = m.group(1)
    if len(re.findall(r"^SB_PLL40_\w+ #\(", netlist, re.M)) != 1:
        raise bitstream.ToolError("more than one PLL in the netlist")
    netlist = netlist.replace(prim + " #(", "tb_pll_passthru #(\n  .PRIMITIVE(\"%s\")," % prim, 1)
    if prim == "SB_PLL40_PAD":
        netlist, n = re.subn(r"\.PACKAGEPIN\([^)]*\)", ".PACKAGEPIN(CLK)", netlist, count=1)
        if n != 1:
            raise bitstream.ToolError("no PACKAGEPIN on the PLL")
    return netlist, prim


def netlist_module(board):
    return "polardot_%s_asc" % board


def asc_to_verilog(asc, pcf, board, out, mutate=False):
    """icebox_vlog (-p the pcf: ports by name; -c: LED[7:0] as a vector)."""
    text = open(asc, encoding="ascii").read()
    note = None
    if mutate:
        text, note = mutate_prom(text)
        asc = os.path.join(out, "mutant.asc")
        with open(asc, "w", encoding="ascii") as f:
            f.write(text)
        log("mutant: flipped bit 0 of word 0 of %s" % note)
    vlog = os.path.join(out, netlist_module(board) + ".v")
    cmd = ["icebox_vlog", "-s", "-c", "-p", pcf, "-n", netlist_module(board), asc]
    status, netlist = bitstream.run(cmd, None, check=False)
    if status != 0 or "module " not in netlist:
        raise bitstream.ToolError("icebox_vlog failed: %s" % netlist[-500:])
    netlist, prim = patch_pll(netlist)
    with open(vlog, "w", encoding="ascii") as f:
        f.write(netlist)
    return vlog, prim, note


# ---------------------------------------------------------------- Icarus

def cells_sim():
    """Yosys's iCE40 simulation models, beside the yosys on PATH."""
    yosys = shutil.which("yosys")
    path = os.path.join(os.path.dirname(os.path.realpath(yosys)), "..", "share", "yosys", "ice40",
                        "cells_sim.v") if yosys else ""
    if not os.path.isfile(path):
        path = "/usr/share/yosys/ice40/cells_sim.v"
    if not os.path.isfile(path):
        raise bitstream.ToolError("no ice40/cells_sim.v (apt-get install yosys)")
    return os.path.normpath(path)


def compile_bench(vlog, board, out):
    vvp = os.path.join(out, "tb_bitstream.vvp")
    define = "-DBOARD_HX8K" if board == "hx8k" else "-DBOARD_ICEBREAKER"
    cmd = ["iverilog", "-g2005", "-o", vvp, "-s", "tb_bitstream", "-DNO_ICE40_DEFAULT_ASSIGNMENTS",
           define, "-DDUT=" + netlist_module(board), BENCH, vlog, cells_sim()]
    bitstream.run(cmd, os.path.join(out, "iverilog.log"))
    return vvp


def plusargs(summary, files, nframes, nresults, nnotices, rts_pause):
    pll = summary["pll"]
    args = ["+clks_per_bit=%d" % summary["clks_per_bit"], "+clk_hz=%d" % summary["clk_hz"],
            "+frames=" + files["frames"], "+nframes=%d" % nframes,
            "+results=" + files["results"], "+nresults=%d" % nresults,
            "+notices=" + files["notices"], "+nnotices=%d" % nnotices,
            "+window=%d" % WINDOW, "+divr=%d" % pll["divr"], "+divf=%d" % pll["divf"],
            "+divq=%d" % pll["divq"], "+idle=%d" % 2048]
    if rts_pause:
        args.append("+rts_pause_at=%d" % max(1, nframes // 3))
        args.append("+rts_pause_bits=%d" % 400)
    return args


def start_vvp(vvp, args, logpath):
    f = open(logpath, "w", encoding="utf-8")
    return subprocess.Popen(["vvp", "-n", vvp] + args, stdout=f, stderr=subprocess.STDOUT), f


def parse_bench(text):
    """The bench's last line: tb_bitstream: PASS|FAIL key=value ..."""
    m = None
    for m in re.finditer(r"^tb_bitstream: (PASS|FAIL)\b(.*)$", text, re.M):
        pass
    if not m:
        return {"passed": False, "verdict": None}
    res = {"passed": m.group(1) == "PASS", "verdict": m.group(0)}
    for k, v in re.findall(r"(\w+)=(\d+)", m.group(2)):
        res[k] = int(v)
    return res


# ---------------------------------------------------------------- main

def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("board")
    ap.add_argument("--build", help="bitstream.py's output (default build/board/BOARD)")
    ap.add_argument("--out", help="this run's files (default BUILD/sim or BUILD/mutant)")
    ap.add_argument("--random", type=int, default=0, help="random vectors")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--corners", action="store_true", help="the 760 corner vectors")
    ap.add_argument("--quick", type=int, nargs="?", const=4, default=0,
                    help="PROM1's first words and the first N corners (default 4)")
    ap.add_argument("--jobs", type=int, default=1, help="parallel vvp processes")
    ap.add_argument("--mutate-prom", action="store_true",
                    help="flip a PROM1 bit in the .asc: the bench must catch it")
    ap.add_argument("--rts-pause", action="store_true", default=None,
                    help="HX8K: raise RTS_N for a while; the board must hold TX (default on hx8k)")
    ap.add_argument("--polardot-sim", default=os.path.join(ROOT, "build", "polardot-sim"))
    return ap.parse_args(argv)


def run_all(args):
    build = os.path.abspath(args.build or os.path.join(ROOT, "build", "board", args.board))
    summary_path = os.path.join(build, "polardot_%s.summary.json" % args.board)
    if not os.path.isfile(summary_path):
        raise bitstream.ToolError("no %s: run board/bitstream.py %s first" % (summary_path, args.board))
    summary = json.load(open(summary_path, encoding="utf-8"))
    asc = summary["files"].get("asc")
    if not summary.get("passed") or not asc:
        raise bitstream.ToolError("the build in %s did not pass" % build)
    out = os.path.abspath(args.out or os.path.join(build, "mutant" if args.mutate_prom else "sim"))
    if os.path.isdir(out):
        shutil.rmtree(out)
    os.makedirs(out)
    rts = args.rts_pause if args.rts_pause is not None else args.board == "hx8k"
    rts = rts and args.board == "hx8k"

    vecs = vector_set(args.polardot_sim, out, args.corners, args.quick, args.random, args.seed)
    if not vecs:
        raise bitstream.ToolError("no vectors: give --quick, --corners or --random N")
    vlog, prim, note = asc_to_verilog(asc, summary["pcf"], args.board, out, args.mutate_prom)
    vvp = compile_bench(vlog, args.board, out)

    shards = split(vecs, max(1, args.jobs))
    procs = []
    start = time.time()
    for k, shard in enumerate(shards):
        frames, results, notices = plan(shard)
        if len(frames) > MAX_FRAMES:
            raise bitstream.ToolError("%d frames in a shard, the bench holds %d" % (len(frames), MAX_FRAMES))
        files = write_stream(out, "shard%d" % k, frames, results, notices)
        pa = plusargs(summary, files, len(frames), len(results), len(notices), rts)
        logpath = os.path.join(out, "shard%d.log" % k)
        procs.append((k, len(shard), logpath) + start_vvp(vvp, pa, logpath))
    shard_res = []
    for k, n, logpath, proc, f in procs:
        proc.wait()
        f.close()
        text = open(logpath, encoding="utf-8", errors="replace").read()
        r = parse_bench(text)
        r.update({"shard": k, "vectors": n, "exit": proc.returncode, "log": logpath})
        shard_res.append(r)
        log("shard %d: %s" % (k, r.get("verdict")))
    seconds = time.time() - start
    clocks = sum(r.get("clocks", 0) for r in shard_res)
    caught = not all(r["passed"] for r in shard_res)
    res = {"tool": "board/bitstream_sim.py", "board": args.board, "asc": asc, "netlist": vlog,
           "pll_cell": prim, "pll_model": "pass-through (tb_pll_passthru): PLL bypassed, "
                                          "the bench clock is the PLL output",
           "clk_hz": summary["clk_hz"], "baud": summary["baud"],
           "clks_per_bit": summary["clks_per_bit"], "vectors": len(vecs), "jobs": len(shards),
           "rts_pause": rts, "mutant": note, "seconds": round(seconds, 1),
           "vectors_per_second": round(len(vecs) / seconds, 3) if seconds > 0 else None,
           "clocks_per_second": round(clocks / seconds, 1) if seconds > 0 else None,
           "shards": shard_res}
    if args.mutate_prom:
        # caught: a result differs from the golden model's (not a timeout or a framing error)
        res["caught"] = any(r.get("result_mismatches", 0) > 0 for r in shard_res)
        res["passed"] = res["caught"]
    else:
        res["passed"] = not caught
    return res


def main(argv=None):
    args = parse_args(argv)
    try:
        res = run_all(args)
    except (bitstream.ToolError, OSError) as e:
        log("FAIL: " + str(e))
        return 2
    json.dump(res, sys.stdout, indent=2)
    print()
    what = "mutant caught" if args.mutate_prom and res["passed"] else \
        "mutant NOT caught" if args.mutate_prom else "PASS" if res["passed"] else "FAIL"
    log("%s: %s, %d vectors in %.1f s (%s vectors/s, %s clocks/s, %d vvp)" % (
        args.board, what, res["vectors"], res["seconds"], res["vectors_per_second"],
        res["clocks_per_second"], res["jobs"]))
    return 0 if res["passed"] else 1


if __name__ == "__main__":
    sys.exit(main())
