#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The cost study at equal accuracy and equal effort (docs/hardware.md,
"Equal accuracy, equal effort"), from synth/cost.sh's rows: pure functions,
no tool is run here (scripts/report.py runs them and fills the page).

- Equal accuracy: each formula's blocks at budget A (rtl/blocks.json; (2)
  and (3) with the narrowest KEEP of docs/narrowing.json, the others exact).
- Equal effort: each formula's pipelined block over the same search,
  STAGES 0..3 x MUL_CHUNKS 1..4 (synth/cost.sh --sweep), and its one-PROM
  block (one result every LOOKUPS clocks).
- Cost: the device's SB_LUT4, and LUT + EBR + DSP counted in LUT4 by the
  device's own proportions (an SB_RAM40_4K is worth LUTs / EBRs LUT4, an
  SB_MAC16 LUTs / DSPs): the share of the part a block takes.
- Rate: million results per second, Fmax / clocks per result; on the UP5K
  icetime's DSP-timed Fmax where it has one, else nextpnr's, which leaves
  the SB_MAC16 paths out and is then an upper bound (flagged).
"""
import re

import blocks

# The parts: SB_LUT4, SB_RAM40_4K and SB_MAC16 of each device (iCE40 HX8K,
# iCE40 UltraPlus UP5K data sheets).
DEVICES = {
    "hx8k": {"name": "HX8K", "lut": 7680, "ebr": 32, "dsp": 0},
    "up5k": {"name": "UP5K", "lut": 5280, "ebr": 30, "dsp": 8},
}
# The formulas in the paper's order, with their labels.
LABELS = {"cart": "(1)", "kim": "(2)", "ikedo": "(3)", "pts": "(5)", "paper": "(7)"}
SWEEP_RE = re.compile(r"^(?P<block>.+)_s(?P<stages>[0-3])m(?P<chunks>[1-4])$")


def num(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return None


def block_of(config):
    """The manifest block a cost.sh configuration is built from, and its
    (STAGES, MUL_CHUNKS) when it is a point of the search (else None)."""
    m = SWEEP_RE.match(config)
    if m:
        return m.group("block"), (int(m.group("stages")), int(m.group("chunks")))
    return config, None


def budget_a_blocks(manifest):
    """Per formula, the blocks of the budget-A comparison: the search's block
    (sweep) and the one-PROM blocks of the same arithmetic."""
    out = {}
    for name in blocks.sweep_blocks(manifest):
        b = manifest["blocks"][name]
        same = [n for n, o in manifest["blocks"].items()
                if o["top"] == b["top"] and o["formula"] == b["formula"] and n != name and
                {k: v for k, v in o["params"].items() if k != "ONE_PROM"} ==
                {k: v for k, v in b["params"].items() if k != "ONE_PROM"} and
                o["params"].get("ONE_PROM") == 1]
        out[b["formula"]] = {"sweep": name, "one_prom": same}
    return out


def point(row, device):
    """One configuration as a point of the chart: its cost and rate on the
    device, or None when it was not placed and routed."""
    d = DEVICES[device]
    lut, ebr = num(row.get(device + "_lut4")), num(row.get(device + "_ram40"))
    dsp = num(row.get("up5k_mac16")) if device == "up5k" else 0.0
    cpr = num(row.get("clocks_per_result"))
    fmax = num(row.get("fmax_%s_mhz" % device))
    if None in (lut, ebr, dsp, cpr, fmax) or cpr <= 0:
        return None
    source, bound = "nextpnr", False
    if device == "up5k" and dsp:
        it = num(row.get("fmax_up5k_icetime_mhz"))
        if it is not None:
            fmax, source = it, "icetime"
        else:
            bound = True
    luteq = lut + ebr * d["lut"] / d["ebr"] + (dsp * d["lut"] / d["dsp"] if d["dsp"] else 0.0)
    return {"config": row["config"], "lut": lut, "luteq": luteq, "ebr": ebr, "dsp": dsp,
            "fmax": fmax, "rate": fmax / cpr, "source": source, "upper_bound": bound}


def formula_points(rows, manifest, device):
    """The budget-A points of each formula on a device: formula -> points."""
    groups = budget_a_blocks(manifest)
    out = {f: [] for f in groups}
    for r in rows:
        blk, sm = block_of(r["config"])
        for f, g in groups.items():
            if (sm is not None and blk == g["sweep"]) or (sm is None and blk in g["one_prom"]):
                p = point(r, device)
                if p is not None:
                    out[f].append(p)
    return out


def pareto(points, cost="lut"):
    """The points no other point beats: none has a rate as high or higher at
    a cost as low or lower, one of them strictly.  Sorted by rate."""
    front = []
    for p in points:
        beaten = any(q is not p and q["rate"] >= p["rate"] and q[cost] <= p[cost] and
                     (q["rate"] > p["rate"] or q[cost] < p[cost]) for q in points)
        if not beaten:
            front.append(p)
    # equal points (same rate and cost) once
    seen, out = set(), []
    for p in sorted(front, key=lambda p: (p["rate"], p[cost])):
        key = (p["rate"], p[cost])
        if key not in seen:
            seen.add(key)
            out.append(p)
    return out


def best_of_search(rows, block, device="hx8k"):
    """The search's pick for a block: the highest Fmax on the device over
    STAGES x MUL_CHUNKS, fewer LUTs breaking a tie.  None without rows."""
    cands = []
    for r in rows:
        blk, sm = block_of(r["config"])
        fm, lut = num(r.get("fmax_%s_mhz" % device)), num(r.get("%s_lut4" % device))
        if blk == block and sm is not None and fm is not None and lut is not None:
            cands.append((-fm, lut, sm, r))
    if not cands:
        return None
    _, _, sm, r = min(cands, key=lambda c: (c[0], c[1], c[2]))
    return {"stages": sm[0], "chunks": sm[1], "row": r}


def common_rate(points_by_formula):
    """The highest rate every formula reaches on the device (million
    results per second), or None when a formula has no point."""
    tops = [max(p["rate"] for p in pts) for pts in points_by_formula.values() if pts]
    if len(tops) < len(points_by_formula):
        return None
    return min(tops)


def cheapest_at(points, rate, cost="lut"):
    """The cheapest point at the rate or faster (None if there is none)."""
    ok = [p for p in points if p["rate"] >= rate * (1 - 1e-9)]
    return min(ok, key=lambda p: (p[cost], -p["rate"])) if ok else None


def comparison(points_by_formula, cost="lut"):
    """(7) against every other formula on one device and one cost measure:
    at the highest rate they all reach, and at any rate (the cheapest
    point).  formula -> {"at_rate": ratio, "cheapest": ratio, ...}."""
    rate = common_rate(points_by_formula)
    if rate is None or not points_by_formula.get("paper"):
        return None
    ref_rate = cheapest_at(points_by_formula["paper"], rate, cost)
    ref_low = min(points_by_formula["paper"], key=lambda p: p[cost])
    out = {"rate": rate, "paper_at_rate": ref_rate, "paper_cheapest": ref_low, "formulas": {}}
    for f, pts in points_by_formula.items():
        if f == "paper":
            continue
        at = cheapest_at(pts, rate, cost)
        low = min(pts, key=lambda p: p[cost])
        out["formulas"][f] = {
            "at_rate": at, "cheapest": low,
            "ratio_at_rate": at[cost] / ref_rate[cost],
            "ratio_cheapest": low[cost] / ref_low[cost],
        }
    return out
