#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""UP5K timing that includes the paths through combinational SB_MAC16s.

Neither place-and-route tool times such a path as Yosys maps a multiplier
(docs/hardware.md, "Timing through the DSP"):
  * nextpnr-ice40 (0.4 and 0.11) gives every SB_MAC16 port the timing class
    of a register port, whatever the DSP's registers, so a path through a
    multiplier is cut in two and never timed;
  * icetime picks the DSP's timing model from a few of its configuration
    bits.  For a plain multiply Yosys's ice40_dsp sets the adder's input
    selects (BOTADDSUB_UPPERINPUT, BOTADDSUB_LOWERINPUT = 2), which the
    output selects (BOTOUTPUT_SELECT = TOPOUTPUT_SELECT = 3: the product
    itself) make don't-cares; icetime reads them as a multiply-add
    (SB_MAC16_MAS_U_16X16), a model with no combinational path, and times
    the product as a register output (0.1 ns).

This tool writes a copy of the routed bitstream (.asc) in which the adder
input selects of every 16x16 DSP whose outputs are the bare product are
cleared, so that icetime takes the model of the plain 16x16 multiplier
(SB_MAC16_MUL_U_16X16, with its combinational A/B -> O delays from the
vendor's timing data), and runs icetime on the original and on the copy.
The cleared bits select the inputs of an adder whose result no output
uses, so the copy is the same circuit; it is written for timing only.

  scripts/dsp_timing.py ASC [--device up5k] [--package sg48] [--chipdb F]
                        [--work DIR]

prints one JSON object:
  {"tool": "icetime", "mac16": N (DSPs in use), "reclassified": K (DSPs
   given the multiplier model), "models": the model icetime takes for each
   DSP of the copy, "untimed": those of them that icetime's timing data
   lacks (their delays are placeholders, so the figure leaves them out),
   "as_mapped": {...}, "dsp_timed": {...}}
where each of as_mapped and dsp_timed is {"fmax_mhz", "path_ns",
"through_mac16": whether the critical path passes through a DSP,
"mac16_models": the models icetime used}.  Exit 1 when icetime fails or
prints no path.
"""
import argparse
import json
import os
import re
import subprocess
import sys

CHIPDB_DIRS = ["/usr/share/fpga-icestorm/chipdb", "/usr/share/icestorm", "/usr/local/share/icestorm"]
# The bits of one MAC16 this tool reads, and those it clears.
READ = ("MODE_8x8", "A_REG", "BOTOUTPUT_SELECT_0", "BOTOUTPUT_SELECT_1", "TOPOUTPUT_SELECT_0",
        "TOPOUTPUT_SELECT_1", "TOPADDSUB_CARRYSELECT_0", "TOPADDSUB_CARRYSELECT_1")
CLEAR = ("BOTADDSUB_UPPERINPUT", "BOTADDSUB_LOWERINPUT_0", "BOTADDSUB_LOWERINPUT_1",
         "TOPADDSUB_UPPERINPUT", "TOPADDSUB_LOWERINPUT_0", "TOPADDSUB_LOWERINPUT_1")


# The DSP models of icestorm's UP5K timing data (icefuzz/timings_up5k.txt,
# the CELL lines), which icetime uses; a model outside it has no delays.
TIMED_MODELS = {
    "SB_MAC16_%s_%s" % (op, mode)
    for op in ("ACC_U_16P16", "ACC_U_32P32", "ADS_U_16P16", "ADS_U_32P32", "MUL_U_8X8",
               "MUL_U_16X16", "MAC_U_8X8", "MAC_U_16X16")
    for mode in ("ALL_PIPELINE", "BYPASS")
} | {"SB_MAC16_MAS_U_8X8_ALL_PIPELINE"}


class TimingError(RuntimeError):
    pass


def find_chipdb(device):
    names = {"up5k": "chipdb-5k.txt", "hx8k": "chipdb-8k.txt", "lp8k": "chipdb-8k.txt",
             "hx1k": "chipdb-1k.txt", "lp1k": "chipdb-1k.txt"}
    if device not in names:
        raise TimingError("unknown device %s (one of %s)" % (device, ", ".join(sorted(names))))
    name = names[device]
    for d in CHIPDB_DIRS:
        p = os.path.join(d, name)
        if os.path.exists(p):
            return p
    raise TimingError("no %s in %s (Debian: fpga-icestorm-chipdb)" % (name, ", ".join(CHIPDB_DIRS)))


def read_chipdb(text):
    """(cbit_bits, macs): per tile type, CBIT name -> (row, col) of the
    IpConfig bits; per MAC16 (x, y, z), config name -> (tile x, tile y, CBIT)."""
    cbit_bits, macs = {}, {}
    section, key = None, None
    for line in text.splitlines():
        if line.startswith("."):
            parts = line.split()
            section, key = parts[0], None
            if section.endswith("_tile_bits"):
                key = section[1:-len("_bits")]  # "dsp0_tile"
                cbit_bits.setdefault(key, {})
            elif section == ".extra_cell" and parts[-1] == "MAC16":
                key = tuple(int(v) for v in parts[1:4])
                macs[key] = {}
            continue
        parts = line.split()
        if not parts or key is None:
            continue
        if section.endswith("_tile_bits") and parts[0].startswith("IpConfig.CBIT_"):
            m = re.fullmatch(r"B(\d+)\[(\d+)\]", parts[1])
            cbit_bits[key][parts[0][len("IpConfig."):]] = (int(m.group(1)), int(m.group(2)))
        elif section == ".extra_cell" and len(parts) == 4 and parts[3].startswith("CBIT_"):
            macs[key][parts[0]] = (int(parts[1]), int(parts[2]), parts[3])
    return cbit_bits, macs


def read_asc(text):
    """The .asc's lines, and per tile (x, y): (its type, e.g. "dsp0_tile",
    the index of its first bit row in the lines)."""
    lines = text.splitlines()
    tiles = {}
    for i, line in enumerate(lines):
        m = re.fullmatch(r"\.(\w+_tile) (\d+) (\d+)", line)
        if m:
            tiles[(int(m.group(2)), int(m.group(3)))] = (m.group(1), i + 1)
    return lines, tiles


def _bit_ref(cbit_bits, tiles, where):
    tx, ty, cbit = where
    if (tx, ty) not in tiles:
        return None
    ttype, first = tiles[(tx, ty)]
    if cbit not in cbit_bits.get(ttype, {}):
        return None
    row, col = cbit_bits[ttype][cbit]
    return first + row, col


def icetime_model(bit):
    """The timing model icetime picks for a DSP from its configuration bits
    (bit(name) -> bool), as icetime.cc's MAC16 case does."""
    mode_8x8, pipeline = bit("MODE_8x8"), bit("A_REG")
    botout = 2 * bit("BOTOUTPUT_SELECT_1") + bit("BOTOUTPUT_SELECT_0")
    botlwrin = 2 * bit("BOTADDSUB_LOWERINPUT_1") + bit("BOTADDSUB_LOWERINPUT_0")
    botuprin = bit("BOTADDSUB_UPPERINPUT")
    topcarry = 2 * bit("TOPADDSUB_CARRYSELECT_1") + bit("TOPADDSUB_CARRYSELECT_0")
    rules = [
        (mode_8x8 and not botuprin and botlwrin == 0 and botout == 2, "MUL_U_8X8"),
        (not mode_8x8 and not botuprin and botlwrin == 0 and botout == 3, "MUL_U_16X16"),
        (mode_8x8 and not botuprin and botlwrin == 1 and botout == 1, "MAC_U_8X8"),
        (not mode_8x8 and not botuprin and botlwrin == 2 and botout == 1, "MAC_U_16X16"),
        (mode_8x8 and not botuprin and botlwrin == 0 and botout == 1 and topcarry == 0, "ACC_U_16P16"),
        (mode_8x8 and not botuprin and botlwrin == 0 and botout == 1 and topcarry == 2, "ACC_U_32P32"),
        (mode_8x8 and botuprin and botlwrin == 0 and topcarry == 0, "ADS_U_16P16"),
        (mode_8x8 and botuprin and botlwrin == 0 and topcarry == 2, "ADS_U_32P32"),
        (mode_8x8 and botuprin and botlwrin == 1, "MAS_U_8X8"),
        (not mode_8x8 and botuprin and botlwrin == 2, "MAS_U_16X16"),
    ]
    base = next((name for hit, name in rules if hit), "MUL_U_16X16")
    return "SB_MAC16_%s_%s" % (base, "ALL_PIPELINE" if pipeline else "BYPASS")


def patch(asc_text, chipdb_text):
    """(patched .asc text, DSPs in use, DSPs given the multiplier model,
    the models icetime will use for the DSPs of the patched text)."""
    cbit_bits, macs = read_chipdb(chipdb_text)
    lines, tiles = read_asc(asc_text)
    rows = {}

    def get(ref):
        return lines[ref[0]][ref[1]] == "1"

    in_use = changed = 0
    models = []
    for cfg in macs.values():
        refs = {n: _bit_ref(cbit_bits, tiles, cfg[n]) for n in READ + CLEAR if n in cfg}
        if any(refs.get(n) is None for n in READ):
            continue
        bot = 2 * get(refs["BOTOUTPUT_SELECT_1"]) + get(refs["BOTOUTPUT_SELECT_0"])
        top = 2 * get(refs["TOPOUTPUT_SELECT_1"]) + get(refs["TOPOUTPUT_SELECT_0"])
        if bot == 0 and top == 0 and not any(get(r) for r in refs.values() if r):
            continue  # an unused DSP: every bit clear
        in_use += 1

        def bit(name):
            return bool(refs.get(name)) and get(refs[name])

        if bit("MODE_8x8") or bot != 3 or top != 3:
            models.append(icetime_model(bit))
            continue  # an adder or accumulator output is used: leave it
        hit = False
        for n in CLEAR:
            r = refs.get(n)
            if r and get(r):
                row = rows.setdefault(r[0], list(lines[r[0]]))
                row[r[1]] = "0"
                lines[r[0]] = "".join(row)
                hit = True
        changed += hit
        models.append(icetime_model(bit))
    return "\n".join(lines) + "\n", in_use, changed, sorted(models)


def icetime(asc, device, package, report):
    cmd = ["icetime", "-d", device, "-P", package, "-t", "-r", report, asc]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        raise TimingError("%s failed (%d): %s" % (" ".join(cmd), done.returncode, done.stderr.strip()))
    with open(report) as fh:
        text = fh.read()
    return parse_report(text)


def parse_report(text):
    m = re.search(r"Total path delay: ([\d.]+) ns \(([\d.]+) MHz\)", text)
    if not m:
        raise TimingError("icetime printed no path delay")
    path = text[:m.start()]
    models = sorted(set(re.findall(r"\((SB_MAC16_\w+)\)", path)))
    return {"fmax_mhz": float(m.group(2)), "path_ns": float(m.group(1)),
            "through_mac16": bool(models), "mac16_models": models}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("asc")
    ap.add_argument("--device", default="up5k")
    ap.add_argument("--package", default="sg48")
    ap.add_argument("--chipdb")
    ap.add_argument("--work", help="directory for the copy and the reports (default: beside ASC)")
    a = ap.parse_args(argv)
    try:
        chipdb = a.chipdb or find_chipdb(a.device)
        with open(chipdb) as fh:
            chipdb_text = fh.read()
        with open(a.asc) as fh:
            asc_text = fh.read()
        work = a.work or os.path.dirname(os.path.abspath(a.asc))
        os.makedirs(work, exist_ok=True)
        base = os.path.join(work, os.path.basename(a.asc)[:-len(".asc")] if a.asc.endswith(".asc")
                            else os.path.basename(a.asc))
        patched, in_use, changed, models = patch(asc_text, chipdb_text)
        with open(base + ".dsptimed.asc", "w") as fh:
            fh.write(patched)
        untimed = [m for m in models if m not in TIMED_MODELS]
        doc = {"tool": "icetime", "asc": a.asc, "mac16": in_use, "reclassified": changed,
               "models": models, "untimed": untimed,
               "as_mapped": icetime(a.asc, a.device, a.package, base + ".icetime.txt"),
               "dsp_timed": icetime(base + ".dsptimed.asc", a.device, a.package,
                                    base + ".dsptimed.icetime.txt")}
    except (OSError, TimingError) as e:
        print("dsp_timing.py: %s" % e, file=sys.stderr)
        return 1
    print(json.dumps(doc, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
