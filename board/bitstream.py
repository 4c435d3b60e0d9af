#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The bitstream of a board (make bitstream BOARD=icebreaker|hx8k|icebreaker-dvi).

For a board of board/boards.json: icepll configures the PLL for clk_mhz
(its achieved frequency is the design's CLK_HZ), Yosys synth_ice40 maps the
top, nextpnr-ice40 places and routes it with the board's .pcf, icepack
writes the .bin and icetime times the routed .asc again.  The run fails
(exit 1) unless both nextpnr's and icetime's maximum frequency reach the
PLL clock, and, on a UART board, unless the UART divisor
round(CLK_HZ / BAUD) is within 2 %.

A board of kind "video" (icebreaker-dvi: rtl/polardot_video_board.v behind
the DVI PMOD) has no UART: its top takes the tables of rtl/blocks.json's
"video" section (--prom-dir DIR: from DIR instead of rtl/prom/) and the PLL
divisors.  A board with dsp true is synthesized with -dsp but without
ice40_dsp (which packs registers into SB_MAC16 and, in Yosys 0.23, leaves
wires without a driver in the shader: docs/hardware.md): the products go
to SB_MAC16 by width class, the widest first, as many as the device has
(scripts/shader_cost.py's choose_dsp_classes), the rest to LUTs; and the
routed .asc is timed again by scripts/dsp_timing.py, whose DSP-timed
figure (icetime with the paths through the SB_MAC16s) must reach the PLL
clock too.

  board/bitstream.py BOARD [--out DIR] [--clk-mhz F] [--dsp | --no-dsp]
                     [--seed N] [--boards FILE] [--prom-dir DIR]
  board/bitstream.py BOARD --sweep [--from MHZ] [--to MHZ] [--step MHZ]
                     [--no-skip] [--write]
  board/bitstream.py BOARD --table [--out DIR]

The summary (JSON) goes to standard output, the log of each step to
standard error.  Outputs in DIR (default build/board/BOARD/):
polardot_BOARD.json (Yosys netlist), .asc, .bin, .summary.json and the
tools' logs (.yosys.log, .stat.txt, .nextpnr.log, .report.json,
.icetime.txt, .icepll.txt; with dsp, .mul.ys and .mul.il, the inventory of
the products, and .dsp_timing.json with dsp_timing.py's reports).

--sweep (UART boards: a video board's clock is its pixel clock) builds at
each PLL clock from --from down to --to (MHz) in steps of --step, each one
a multiple of the baud rate so that the UART divisor is exact (default 80 down to 18 in 3 MHz steps: 78, 75, ...), and reports the
fastest that meets both timing reports; each point in DIR/sweep/<MHz>/.
Points above 1.15 times the Fmax (the lower of nextpnr's and icetime's) of
the first point tried are skipped unless --no-skip.  --write puts the
winner into boards.json as the board's clk_mhz.  --table prints the last
build's resources and timing figures (its .summary.json) as Markdown.

Exit status: 0 built and timing met (--sweep: a point met timing), 1 timing
or a check failed, 2 a tool failed or bad options.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BOARDS = os.path.join(ROOT, "board", "boards.json")
PROM = os.path.join(ROOT, "rtl", "prom", "polardot_cos_a12_c12.hex")
REF_MHZ = 12.0  # the oscillator of both boards
BAUD_TOLERANCE = 0.02  # largest relative error of the UART bit time
TOOLS = ("yosys", "nextpnr-ice40", "icepack", "icetime", "icepll")
DEVICE_DSP = {"up5k": 8}  # SB_MAC16 of each device (scripts/fairness.py's DEVICES)
DSP_TIMING = os.path.join(ROOT, "scripts", "dsp_timing.py")

sys.path.insert(0, os.path.join(ROOT, "scripts"))
import blocks  # noqa: E402  (scripts/blocks.py: rtl/blocks.json, the one list of the RTL)


def board_rtl(filesets=None):
    """The RTL a board top needs, from the manifest, each file once: by
    default (the UART boards) the files of the AXI4-Stream wrapper's block
    (axis_fig2) and the fileset board (as sim/board/CMakeLists.txt builds
    the tops in Verilator); else the files of the given filesets."""
    m = blocks.load()
    files = blocks.sources(m, "axis_fig2") if filesets is None else []
    for name in (["board"] if filesets is None else filesets):
        files += [os.path.join(blocks.RTL, f) for f in blocks.fileset(m, name)
                  if os.path.join(blocks.RTL, f) not in files]
    return files


def video_tables(prom_dir=None):
    """The video board's tables (rtl/blocks.json, "video"): {parameter:
    absolute path}, from prom_dir instead of rtl/prom/ if given."""
    m = blocks.load()
    tables = {}
    for name, rel in m["video"]["tables"].items():
        tables[name] = (os.path.join(os.path.abspath(prom_dir), os.path.basename(rel)) if prom_dir
                        else os.path.join(blocks.RTL, rel))
    return tables


def is_video(cfg):
    return cfg.get("kind") == "video"


class ToolError(Exception):
    """A tool failed to run or gave output that could not be read."""


def log(msg):
    print("bitstream.py: " + msg, file=sys.stderr, flush=True)


# ---------------------------------------------------------------- boards

def load_boards(path=BOARDS):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def board_config(name, path=BOARDS):
    boards = load_boards(path)
    if name not in boards or not isinstance(boards[name], dict):
        names = [k for k, v in boards.items() if isinstance(v, dict)]
        raise KeyError("unknown board %s (boards.json has %s)" % (name, ", ".join(names)))
    cfg = dict(boards[name])
    cfg["name"] = name
    cfg["pcf"] = os.path.join(ROOT, cfg["pcf"])
    cfg["files"] = [os.path.join(ROOT, f) for f in cfg["files"]] + board_rtl(cfg.get("filesets"))
    cfg["tables"] = video_tables() if is_video(cfg) else {"PROM_FILE": PROM}
    return cfg


def write_clk_mhz(name, mhz, path=BOARDS):
    boards = load_boards(path)
    boards[name]["clk_mhz"] = int(mhz) if float(mhz).is_integer() else mhz
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(boards, f, indent=2)
        f.write("\n")
    os.replace(tmp, path)


# ---------------------------------------------------------------- running tools

def run(cmd, logfile=None, check=True):
    """Run cmd; its output (stdout and stderr) into logfile if given.
    Returns (exit status, output)."""
    start = time.time()
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if logfile:
        with open(logfile, "w", encoding="utf-8") as f:
            f.write(proc.stdout)
    log("%s: exit %d, %.1f s" % (os.path.basename(cmd[0]), proc.returncode, time.time() - start))
    if check and proc.returncode != 0:
        raise ToolError("%s failed (exit %d)%s" % (" ".join(cmd[:2]), proc.returncode,
                                                   ", see " + logfile if logfile else ""))
    return proc.returncode, proc.stdout


def tool_versions():
    out = {}
    for cmd in (["yosys", "-V"], ["nextpnr-ice40", "--version"]):
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True)
            out[cmd[0]] = (proc.stdout.strip() or proc.stderr.strip()).splitlines()[0]
        except (OSError, IndexError):
            out[cmd[0]] = None
    try:
        out["fpga-icestorm"] = subprocess.run(
            ["dpkg-query", "-W", "-f", "${Version}", "fpga-icestorm"],
            capture_output=True, text=True).stdout.strip() or None
    except OSError:
        out["fpga-icestorm"] = None
    return out


# ---------------------------------------------------------------- icepll

def parse_icepll(text):
    """icepll's report: the divisors, the filter range and the achieved
    frequency (MHz), checked against the divisors."""
    def field(name):
        m = re.search(r"^%s:\s*(\d+)" % name, text, re.M)
        if not m:
            raise ToolError("icepll: no %s in its output" % name)
        return int(m.group(1))
    m = re.search(r"F_PLLOUT:\s*([0-9.]+)\s*MHz\s*\(achieved\)", text)
    if not m:
        raise ToolError("icepll: no achieved frequency in its output")
    pll = {"divr": field("DIVR"), "divf": field("DIVF"), "divq": field("DIVQ"),
           "filter_range": field("FILTER_RANGE"), "achieved_mhz": float(m.group(1))}
    if "FEEDBACK: SIMPLE" not in text:
        raise ToolError("icepll: not the SIMPLE feedback path")
    exact = pll_output_mhz(REF_MHZ, pll["divr"], pll["divf"], pll["divq"])
    if abs(exact - pll["achieved_mhz"]) > 0.0015:
        raise ToolError("icepll: achieved %.3f MHz but the divisors give %.6f MHz"
                        % (pll["achieved_mhz"], exact))
    pll["exact_mhz"] = exact
    return pll


def pll_output_mhz(ref_mhz, divr, divf, divq):
    """SIMPLE feedback: F_OUT = F_REF * (DIVF + 1) / ((DIVR + 1) * 2^DIVQ)."""
    return ref_mhz * (divf + 1) / ((divr + 1) * 2 ** divq)


def icepll(mhz, pad, logfile=None):
    cmd = ["icepll", "-i", "%g" % REF_MHZ, "-o", "%g" % mhz] + (["-p"] if pad else [])
    status, text = run(cmd, logfile, check=False)
    if status != 0:
        raise ToolError("icepll cannot make %g MHz: %s" % (mhz, text.strip().splitlines()[-1:]))
    pll = parse_icepll(text)
    pll["requested_mhz"] = mhz
    pll["primitive"] = "SB_PLL40_PAD" if pad else "SB_PLL40_CORE"
    return pll


def baud_divisor(clk_hz, baud):
    """The UART's clocks per bit and the relative error of its bit time."""
    div = int(math.floor(clk_hz / baud + 0.5))
    if div < 1:
        return div, float("inf")
    return div, abs(clk_hz / (div * baud) - 1.0)


# ---------------------------------------------------------------- Yosys

def yosys_params(cfg, pll, clk_hz):
    """The top's parameters: a UART board's clock, baud rate, block and
    PROM1 table, or a video board's tables; the PLL divisors."""
    if is_video(cfg):
        params = [(k, '"%s"' % v) for k, v in sorted(cfg["tables"].items())]
    else:
        params = [("CLK_HZ", str(clk_hz)), ("BAUD", str(cfg["baud"])), ("DESIGN", str(cfg["design"])),
                  ("PROM_FILE", '"%s"' % cfg["tables"]["PROM_FILE"])]
    return params + [("PLL_DIVR", str(pll["divr"])), ("PLL_DIVF", str(pll["divf"])),
                     ("PLL_DIVQ", str(pll["divq"])), ("PLL_FILTER_RANGE", str(pll["filter_range"]))]


def yosys_script(cfg, pll, clk_hz, out_json, stat, coarse=None, selection=None):
    """The synthesis: synth_ice40 (-dsp on a dsp board) in one go; or, with
    coarse (synth_ice40's coarse commands without ice40_dsp), the coarse
    step run by hand with only the products of selection mapped to SB_MAC16
    (none when selection is empty)."""
    chparam = " ".join("-set %s %s" % p for p in yosys_params(cfg, pll, clk_hz))
    dsp = " -dsp" if cfg.get("dsp") else ""
    head = ["read_verilog -defer " + " ".join(cfg["files"]),
            "chparam %s %s" % (chparam, cfg["top"])]
    tail = ["check -assert", "tee -q -o %s stat" % stat, "write_json " + out_json]
    if coarse is None:
        return "\n".join(head + ["synth_ice40%s -top %s" % (dsp, cfg["top"])] + tail)
    steps = []
    for c in coarse:
        if c.startswith("techmap -map +/mul2dsp.v"):
            if selection:
                steps.append(c + " " + selection)
            continue
        steps.append(c)
    return "\n".join(head + ["synth_ice40 -dsp -top %s -run begin:coarse" % cfg["top"]] + steps +
                     ["check -assert", "synth_ice40 -dsp -top %s -run map_ram:" % cfg["top"]] + tail)


def inventory_script(cfg, pll, clk_hz, coarse, il):
    """Yosys up to the DSP mapping's wreduce: the $mul cells into il."""
    chparam = " ".join("-set %s %s" % p for p in yosys_params(cfg, pll, clk_hz))
    cut = coarse.index("wreduce t:$mul") + 1
    return "\n".join(["read_verilog -defer " + " ".join(cfg["files"]),
                      "chparam %s %s" % (chparam, cfg["top"]),
                      "synth_ice40 -dsp -top %s -run begin:coarse" % cfg["top"]] + coarse[:cut] +
                     ["tee -q -o %s dump t:$mul" % il])


def parse_yosys_stat(text):
    """The cell counts of a flattened design's `stat` (Yosys 0.23's
    "  SB_LUT4   894" and later versions' "  894   SB_LUT4")."""
    cells = {}
    for line in text.splitlines():
        m = re.match(r"^\s+(\$?[A-Za-z_][\w$]*)\s+(\d+)\s*$", line) or None
        if m:
            cells[m.group(1)] = cells.get(m.group(1), 0) + int(m.group(2))
            continue
        m = re.match(r"^\s+(\d+)\s+(?:[0-9.]+[KMG]?\s+)?(\$?[A-Za-z_][\w$]*)\s*$", line)
        if m:
            cells[m.group(2)] = cells.get(m.group(2), 0) + int(m.group(1))
    return cells


def yosys_resources(cells):
    return {
        "SB_LUT4": cells.get("SB_LUT4", 0),
        "SB_CARRY": cells.get("SB_CARRY", 0),
        "flip_flops": sum(n for c, n in cells.items() if c.startswith("SB_DFF")),
        "SB_RAM40_4K": sum(n for c, n in cells.items() if c.startswith("SB_RAM40_4K")),
        "SB_MAC16": cells.get("SB_MAC16", 0),
        "SB_PLL40": sum(n for c, n in cells.items() if c.startswith("SB_PLL40")),
    }


# ---------------------------------------------------------------- nextpnr

def parse_nextpnr_fmax(text):
    """Per clock, the last "Max frequency for clock" line (after routing):
    {name: {"fmax_mhz", "constraint_mhz", "pass"}}."""
    clocks = {}
    pat = re.compile(r"Max frequency for clock\s+'([^']+)':\s*([0-9.]+)\s*MHz\s*"
                     r"\((PASS|FAIL) at ([0-9.]+) MHz\)")
    for m in pat.finditer(text):
        clocks[m.group(1)] = {"fmax_mhz": float(m.group(2)), "constraint_mhz": float(m.group(4)),
                              "pass": m.group(3) == "PASS"}
    return clocks


def parse_nextpnr_utilisation(text):
    """The first "Device utilisation" table: {BEL type: {"used", "available"}}."""
    util = {}
    lines = text.splitlines()
    for i, line in enumerate(lines):
        if "Device utilisation:" in line:
            for row in lines[i + 1:]:
                m = re.match(r"^Info:\s+(\w+):\s+(\d+)/\s*(\d+)\s+\d+%", row)
                if not m:
                    break
                util[m.group(1)] = {"used": int(m.group(2)), "available": int(m.group(3))}
            break
    return util


def pll_clock(clocks, mhz):
    """The clock nextpnr timed against the PLL frequency (the lowest Fmax
    of those constrained to it), or None."""
    cands = [c for c in clocks.values() if abs(c["constraint_mhz"] - mhz) < 0.01]
    return min(cands, key=lambda c: c["fmax_mhz"]) if cands else None


def nextpnr(cfg, mhz, seed, netlist, asc, logfile, report):
    cmd = ["nextpnr-ice40", "--" + cfg["device"], "--package", cfg["package"],
           "--pcf", cfg["pcf"], "--json", netlist, "--asc", asc, "--freq", "%g" % mhz,
           "--seed", str(seed), "--report", report, "-q", "-l", logfile]
    status, _ = run(cmd, None, check=False)
    with open(logfile, encoding="utf-8", errors="replace") as f:
        text = f.read()
    clocks = parse_nextpnr_fmax(text)
    if status != 0 and not clocks:
        raise ToolError("nextpnr-ice40 failed (exit %d), see %s" % (status, logfile))
    return {"exit": status, "clocks": clocks, "utilisation": parse_nextpnr_utilisation(text),
            "routed": status == 0 and os.path.exists(asc)}


# ---------------------------------------------------------------- icetime

def parse_icetime(text):
    """icetime -t -c: the critical path's delay (ns), its frequency (MHz)
    and the verdict on the clock constraint."""
    m = re.search(r"Total path delay:\s*([0-9.]+)\s*ns\s*\(([0-9.]+)\s*MHz\)", text)
    if not m:
        raise ToolError("icetime: no 'Total path delay' in its report")
    res = {"path_ns": float(m.group(1)), "fmax_mhz": float(m.group(2))}
    c = re.search(r"Checking\s+([0-9.]+)\s*ns\s*\(([0-9.]+)\s*MHz\)\s*clock constraint:\s*(\w+)", text)
    if c:
        res["constraint_mhz"] = float(c.group(2))
        res["pass"] = c.group(3) == "PASSED"
    levels = re.search(r"Total number of logic levels:\s*(\d+)", text)
    if levels:
        res["logic_levels"] = int(levels.group(1))
    return res


def icetime(cfg, mhz, asc, reportfile):
    cmd = ["icetime", "-d", cfg["device"], "-P", cfg["package"], "-p", cfg["pcf"],
           "-c", "%g" % mhz, "-t", asc]
    _, text = run(cmd, reportfile)
    return parse_icetime(text)


def dsp_timing(cfg, p):
    """scripts/dsp_timing.py on the routed .asc: icetime as mapped and with
    the SB_MAC16s given their multiplier model (nextpnr and plain icetime
    time no path through a combinational SB_MAC16).  Its report, also into
    .dsp_timing.json; {} when it failed."""
    status, text = run([sys.executable, DSP_TIMING, p["asc"], "--device", cfg["device"],
                        "--package", cfg["package"]], None, check=False)
    try:
        doc = json.loads(text[text.index("{"):]) if status == 0 else {}
    except ValueError:
        doc = {}
    with open(p["dsp_timing.json"], "w", encoding="utf-8") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    return doc


# ---------------------------------------------------------------- one build

def paths(out, board):
    base = os.path.join(out, "polardot_" + board)
    names = ("json", "asc", "bin", "summary.json", "yosys.log", "stat.txt", "nextpnr.log",
             "report.json", "icetime.txt", "icepll.txt", "ys", "mul.ys", "mul.il", "mul.log",
             "dsp_timing.json")
    return {n: base + "." + n for n in names}


def check_inputs(cfg):
    missing = [f for f in cfg["files"] + [cfg["pcf"]] + sorted(cfg["tables"].values())
               if not os.path.isfile(f)]
    if missing:
        raise ToolError("missing: " + ", ".join(os.path.relpath(f, ROOT) for f in missing))


def timing_verdict(mhz, pnr, itime, dsp=None):
    """Problems, if any, with the two timing reports against the PLL clock
    (and, given dsp, scripts/dsp_timing.py's report: its DSP-timed figure)."""
    problems = []
    clk = pll_clock(pnr["clocks"], mhz)
    if clk is None:
        problems.append("nextpnr timed no clock at %g MHz (clocks: %s)" % (mhz, sorted(pnr["clocks"])))
    elif clk["fmax_mhz"] < mhz:
        problems.append("nextpnr Fmax %.2f MHz < PLL clock %g MHz" % (clk["fmax_mhz"], mhz))
    for name, c in pnr["clocks"].items():
        if c is not clk and c["fmax_mhz"] < c["constraint_mhz"]:
            problems.append("nextpnr clock %s: %.2f MHz < %.2f MHz"
                            % (name, c["fmax_mhz"], c["constraint_mhz"]))
    if not pnr["routed"]:
        problems.append("nextpnr wrote no routed design (exit %d)" % pnr["exit"])
    if itime is None:
        problems.append("icetime did not run")
    elif itime["fmax_mhz"] < mhz:
        problems.append("icetime Fmax %.2f MHz < PLL clock %g MHz" % (itime["fmax_mhz"], mhz))
    if dsp is not None:
        timed = dsp.get("dsp_timed") or {}
        if timed.get("fmax_mhz") is None:
            problems.append("scripts/dsp_timing.py gave no DSP-timed figure")
        elif timed["fmax_mhz"] < mhz:
            problems.append("icetime DSP-timed Fmax %.2f MHz < PLL clock %g MHz" % (timed["fmax_mhz"], mhz))
        if dsp.get("untimed"):
            problems.append("icetime has no timing data for the SB_MAC16 models %s"
                            % ", ".join(sorted(set(dsp["untimed"]))))
    return problems


def new_summary(cfg, pll, seed):
    """The summary's fixed part; a video board has no UART (baud,
    clks_per_bit, baud_error and design null)."""
    clk_hz = int(round(pll["exact_mhz"] * 1e6))
    div, err = baud_divisor(clk_hz, cfg["baud"]) if "baud" in cfg else (None, None)
    return {"tool": "board/bitstream.py", "board": cfg["name"], "kind": cfg.get("kind", "uart"),
            "device": cfg["device"], "package": cfg["package"], "top": cfg["top"],
            "design": cfg.get("design"), "dsp": bool(cfg.get("dsp")), "seed": seed, "pll": pll,
            "clk_hz": clk_hz, "baud": cfg.get("baud"), "clks_per_bit": div, "baud_error": err,
            "prom_file": cfg["tables"]["PROM_FILE"], "tables": cfg["tables"], "pcf": cfg["pcf"],
            "files": {}, "problems": []}


def dsp_selection(cfg, summary, p):
    """A dsp board's products: the $mul cells after the coarse step's
    wreduce (Yosys up to there), by width class; the widest classes the
    device's SB_MAC16s hold (shader_cost.choose_dsp_classes).  Returns
    (coarse commands without ice40_dsp, the selection of those classes)."""
    import shader_cost  # scripts/shader_cost.py: the shader's own DSP fit
    _, help_text = run(["yosys", "-p", "help synth_ice40"], None)
    coarse = shader_cost.coarse_without_dsp_packing(help_text)
    with open(p["mul.ys"], "w", encoding="utf-8") as f:
        f.write(inventory_script(cfg, summary["pll"], summary["clk_hz"], coarse, p["mul.il"]) + "\n")
    run(["yosys", "-q", "-l", p["mul.log"], "-s", p["mul.ys"]], None)
    with open(p["mul.il"], encoding="utf-8") as f:
        classes = shader_cost.mul_classes(shader_cost.parse_mul_dump(f.read()))
    chosen = shader_cost.choose_dsp_classes(classes, DEVICE_DSP.get(cfg["device"], 0))
    summary["dsp_products"] = {
        "classes": [{"a_w": a, "b_w": b, "count": n, "sb_mac16_each": each} for a, b, n, each in classes],
        "to_sb_mac16": [{"a_w": a, "b_w": b} for a, b in chosen]}
    return coarse, shader_cost.selection_for(chosen) if chosen else ""


def synthesize(cfg, summary, p):
    """Yosys; the cell counts into the summary."""
    coarse = selection = None
    if cfg.get("dsp"):
        coarse, selection = dsp_selection(cfg, summary, p)
    with open(p["ys"], "w", encoding="utf-8") as f:
        f.write(yosys_script(cfg, summary["pll"], summary["clk_hz"], p["json"], p["stat.txt"],
                             coarse, selection) + "\n")
    run(["yosys", "-q", "-l", p["yosys.log"], "-s", p["ys"]], None)
    with open(p["stat.txt"], encoding="utf-8") as f:
        summary["resources"] = {"yosys": yosys_resources(parse_yosys_stat(f.read()))}


def place_route_time(cfg, summary, p, seed):
    """nextpnr, then (when it routed) icepack and icetime; utilisation,
    timing and the verdict into the summary."""
    mhz = summary["pll"]["exact_mhz"]
    pnr = nextpnr(cfg, mhz, seed, p["json"], p["asc"], p["nextpnr.log"], p["report.json"])
    summary["resources"]["nextpnr"] = pnr["utilisation"]
    clk = pll_clock(pnr["clocks"], mhz)
    summary["timing"] = {"pll_mhz": mhz,
                         "nextpnr": {"fmax_mhz": clk["fmax_mhz"] if clk else None,
                                     "clocks": pnr["clocks"], "exit": pnr["exit"]},
                         "icetime": None}
    itime = dsp = None
    if pnr["routed"]:
        run(["icepack", p["asc"], p["bin"]], None)
        itime = icetime(cfg, mhz, p["asc"], p["icetime.txt"])
        summary["timing"]["icetime"] = itime
        if cfg.get("dsp"):
            dsp = dsp_timing(cfg, p)
            summary["timing"]["icetime_dsp"] = dsp
    summary["problems"] += timing_verdict(mhz, pnr, itime, dsp if cfg.get("dsp") else None)


def build(cfg, out, clk_mhz, seed=1):
    """Every step for one board at one PLL clock; the summary dict."""
    os.makedirs(out, exist_ok=True)
    check_inputs(cfg)
    p = paths(out, cfg["name"])
    for stale in (p["summary.json"], p["asc"], p["bin"]):
        if os.path.exists(stale):
            os.remove(stale)
    summary = new_summary(cfg, icepll(clk_mhz, cfg["pll"] == "pad", p["icepll.txt"]), seed)
    if summary["baud_error"] is not None and summary["baud_error"] > BAUD_TOLERANCE:
        summary["problems"].append("UART divisor %d at %d Hz: bit time off by %.2f %% (> 2 %%)" % (
            summary["clks_per_bit"], summary["clk_hz"], 100 * summary["baud_error"]))
    else:
        synthesize(cfg, summary, p)
        place_route_time(cfg, summary, p, seed)
    summary["files"] = {k: p[k] for k in ("json", "asc", "bin", "yosys.log", "nextpnr.log",
                                          "icetime.txt") if os.path.exists(p[k])}
    summary["passed"] = not summary["problems"]
    return summary


def save(summary, out):
    path = paths(out, summary["board"])["summary.json"]
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        json.dump(summary, f, indent=2)
        f.write("\n")
    os.replace(path + ".tmp", path)


def describe(s):
    t = s.get("timing") or {}
    itime = (t.get("icetime") or {}).get("fmax_mhz")
    timed = ""
    if "icetime_dsp" in t:
        timed = ", DSP-timed %s MHz" % (((t["icetime_dsp"] or {}).get("dsp_timed") or {}).get("fmax_mhz"))
    return "%s at %.3f MHz: nextpnr %s MHz, icetime %s MHz%s: %s" % (
        s["board"], s["pll"]["exact_mhz"], (t.get("nextpnr") or {}).get("fmax_mhz"), itime, timed,
        "meets timing" if s["passed"] else "; ".join(s["problems"]))


def resource_table(s):
    """Markdown: the resources and both timing figures of a build's summary."""
    y, n = s["resources"]["yosys"], s["resources"]["nextpnr"]
    t = s["timing"]

    def used(bel):
        u = n.get(bel)
        return "%d / %d (%d %%)" % (u["used"], u["available"], round(100.0 * u["used"] / u["available"])) \
            if u else "-"
    rows = [("logic cells (ICESTORM_LC)", used("ICESTORM_LC")),
            ("LUT4 (SB_LUT4)", str(y["SB_LUT4"])), ("carries (SB_CARRY)", str(y["SB_CARRY"])),
            ("flip-flops (SB_DFF*)", str(y["flip_flops"])),
            ("block RAM (SB_RAM40_4K)", used("ICESTORM_RAM")),
            ("DSP (SB_MAC16)", used("ICESTORM_DSP") if "ICESTORM_DSP" in n else "- (none on the device)"),
            ("PLL", used("ICESTORM_PLL")), ("I/O (SB_IO)", used("SB_IO")),
            ("global buffers (SB_GB)", used("SB_GB")),
            ("PLL clock", "%.3f MHz (%s DIVR=%d DIVF=%d DIVQ=%d FILTER_RANGE=%d)" % (
                s["pll"]["exact_mhz"], s["pll"]["primitive"], s["pll"]["divr"], s["pll"]["divf"],
                s["pll"]["divq"], s["pll"]["filter_range"])),
            ("UART", "%d baud, %d clocks a bit (%.2f %% off)" % (s["baud"], s["clks_per_bit"],
                                                                100 * s["baud_error"])
             if s.get("baud") else "none (a video board)"),
            ("Fmax, nextpnr-ice40", "%s MHz" % t["nextpnr"]["fmax_mhz"]),
            ("Fmax, icetime", "%s MHz (%s ns, %s logic levels)" % (
                (t["icetime"] or {}).get("fmax_mhz"), (t["icetime"] or {}).get("path_ns"),
                (t["icetime"] or {}).get("logic_levels")))]
    if "icetime_dsp" in t:
        timed = (t["icetime_dsp"] or {}).get("dsp_timed") or {}
        rows.append(("Fmax, icetime DSP-timed (scripts/dsp_timing.py)", "%s MHz (%s ns%s)" % (
            timed.get("fmax_mhz"), timed.get("path_ns"),
            ", through an SB_MAC16" if timed.get("through_mac16") else "")))
    what = "design %d" % s["design"] if s.get("design") is not None else s.get("kind", "video")
    lines = ["| %s (%s-%s, %s%s) | |" % (s["board"], s["device"], s["package"], what,
                                         ", -dsp" if s["dsp"] else ""), "|---|---|"]
    return "\n".join(lines + ["| %s | %s |" % r for r in rows])


# ---------------------------------------------------------------- sweep

def sweep_points(from_mhz, to_mhz, step_mhz, baud):
    """The PLL clocks to try, descending: multiples of the baud rate (so
    that the UART divisor is exact) from from_mhz down to to_mhz."""
    unit = baud / 1e6
    f = math.floor(from_mhz / unit + 1e-9) * unit
    pts = []
    while f >= to_mhz - 1e-9:
        pts.append(round(f, 6))
        f -= step_mhz
        f = math.floor(f / unit + 1e-9) * unit
    return pts


def achieved_fmax(s):
    t = s.get("timing") or {}
    figs = [(t.get("nextpnr") or {}).get("fmax_mhz"), (t.get("icetime") or {}).get("fmax_mhz")]
    figs = [f for f in figs if f is not None]
    return min(figs) if figs else None


def sweep(cfg, out, pts, seed, skip=True, margin=1.15):
    tried, winner, estimate = [], None, None
    for mhz in pts:
        if skip and estimate is not None and mhz > margin * estimate:
            tried.append({"mhz": mhz, "skipped": "above %.2f x %.2f MHz" % (margin, estimate)})
            continue
        s = build(cfg, os.path.join(out, "sweep", "%g" % mhz), mhz, seed)
        save(s, os.path.join(out, "sweep", "%g" % mhz))
        log(describe(s))
        t = s.get("timing") or {}
        tried.append({"mhz": mhz, "achieved_mhz": s["pll"]["exact_mhz"], "passed": s["passed"],
                      "nextpnr_mhz": (t.get("nextpnr") or {}).get("fmax_mhz"),
                      "icetime_mhz": (t.get("icetime") or {}).get("fmax_mhz"),
                      "problems": s["problems"]})
        if estimate is None:
            estimate = achieved_fmax(s)
        if s["passed"]:
            winner = s
            break
    return {"tool": "board/bitstream.py --sweep", "board": cfg["name"], "design": cfg["design"],
            "dsp": bool(cfg.get("dsp")), "seed": seed, "points": tried,
            "clk_mhz": winner["pll"]["requested_mhz"] if winner else None,
            "winner": winner, "passed": winner is not None}


# ---------------------------------------------------------------- command line

def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("board")
    ap.add_argument("--out", help="output directory (default build/board/BOARD)")
    ap.add_argument("--clk-mhz", type=float, help="PLL clock instead of boards.json's clk_mhz")
    ap.add_argument("--dsp", dest="dsp", action="store_true", default=None,
                    help="synth_ice40 -dsp (multipliers into SB_MAC16)")
    ap.add_argument("--no-dsp", dest="dsp", action="store_false", help="multipliers in LUTs")
    ap.add_argument("--seed", type=int, default=1, help="nextpnr placement seed (default 1)")
    ap.add_argument("--boards", default=BOARDS, help="the boards file (default board/boards.json)")
    ap.add_argument("--prom-dir", help="a video board's tables from DIR instead of rtl/prom/")
    ap.add_argument("--sweep", action="store_true", help="find the fastest PLL clock that meets timing")
    ap.add_argument("--from", dest="from_mhz", type=float, default=80.0)
    ap.add_argument("--to", dest="to_mhz", type=float, default=18.0)
    ap.add_argument("--step", dest="step_mhz", type=float, default=3.0)
    ap.add_argument("--no-skip", action="store_true", help="--sweep: try every point")
    ap.add_argument("--write", action="store_true", help="--sweep: write the winner into boards.json")
    ap.add_argument("--table", action="store_true",
                    help="print the last build's resources and timing in DIR as Markdown, build nothing")
    return ap.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    try:
        cfg = board_config(args.board, args.boards)
    except (KeyError, OSError, ValueError) as e:
        log(str(e))
        return 2
    if args.dsp is not None:
        cfg["dsp"] = args.dsp
    if args.prom_dir and is_video(cfg):
        cfg["tables"] = video_tables(args.prom_dir)
    out = os.path.abspath(args.out or os.path.join(ROOT, "build", "board", args.board))
    if args.table:
        try:
            with open(paths(out, cfg["name"])["summary.json"], encoding="utf-8") as f:
                print(resource_table(json.load(f)))
            return 0
        except (OSError, KeyError, ValueError) as e:
            log("no build summary in %s: %s" % (out, e))
            return 2
    if args.sweep and "baud" not in cfg:
        log("%s: --sweep is for a UART board; a video board runs at its pixel clock (clk_mhz)" % cfg["name"])
        return 2
    try:
        if args.sweep:
            res = sweep(cfg, out, sweep_points(args.from_mhz, args.to_mhz, args.step_mhz, cfg["baud"]),
                        args.seed, skip=not args.no_skip)
            res["versions"] = tool_versions()
            if res["passed"]:
                log("%s: fastest PLL clock meeting timing: %g MHz" % (cfg["name"], res["clk_mhz"]))
                if args.write:
                    write_clk_mhz(cfg["name"], res["clk_mhz"], args.boards)
                    log("wrote clk_mhz %g into %s" % (res["clk_mhz"], args.boards))
            json.dump(res, sys.stdout, indent=2)
            print()
            return 0 if res["passed"] else 1
        s = build(cfg, out, args.clk_mhz or cfg["clk_mhz"], args.seed)
        s["versions"] = tool_versions()
        save(s, out)
    except ToolError as e:
        log("FAIL: " + str(e))
        return 2
    log(describe(s))
    json.dump(s, sys.stdout, indent=2)
    print()
    return 0 if s["passed"] else 1


if __name__ == "__main__":
    sys.exit(main())
