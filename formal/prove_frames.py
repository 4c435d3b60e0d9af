#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The formal proofs of the board's frame decoder and encoder,
rtl/polardot_frame_rx.v and rtl/polardot_frame_tx.v (docs/verification.md,
"Formal proofs"), with Debian's Yosys and ABC, as formal/prove.py does for
the blocks.

The properties live in each unit, under `ifdef FORMAL: a reference of
docs/formats.md's frames written apart from the logic, and every output
equal to it on every clock.  The decoder: a vector delivered exactly when a
good vector frame ended, with its sequence number and word; every drop with
its code; every event.  The encoder: for every result and notice taken, the
bytes that leave are exactly its frame, in order, and nothing else.  Stage
invariants let k-induction close.  The inputs are free (the reset is low on
the first clock).

  proof    every property at each width; ind closes, bmc3 finds no counterexample
  cover    POLARDOT_COVER with one cover: bmc3 must reach it
  mutant   an edit from formal/frame_mutants.json: bmc3 must find a counterexample

  formal/prove_frames.py [--units frame_rx,frame_tx] [--only proof,cover,mutant] [--json FILE]

Exit status: 0 every job as expected, 1 one was not, 2 bad options or tools."""
import argparse
import json
import os
import shutil
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import prove  # noqa: E402  (formal/prove.py: run, abc, prove_aig, ASSERTED, ToolError)

ROOT = prove.ROOT
RTL = os.path.join(ROOT, "rtl")
MUTANTS = os.path.join(ROOT, "formal", "frame_mutants.json")
INCLUDE = "polardot_frame_formal.vh"  # the units' shared formal preamble, in rtl/
# Each unit: its files, its width parameter and the widths of its proofs
# (covers and mutants at the first), its covers.  The encoder's first width
# is COS_W 10, where the result's last byte carries sign-extension bits.
UNITS = {
    "frame_rx": {"files": ["polardot_crc7.v", "polardot_frame_rx.v"], "param": "ANGLE_W",
                 "widths": [12, 4, 16],
                 "covers": ["COVER_VEC", "COVER_QUERY", "COVER_BAD_CHECK", "COVER_SHORT",
                            "COVER_FRAME_ERR", "COVER_STRAY"]},
    "frame_tx": {"files": ["polardot_crc7.v", "polardot_frame_tx.v"], "param": "COS_W",
                 "widths": [10, 12, 16],
                 "covers": ["COVER_RESULT", "COVER_STATUS", "COVER_NOTICE", "COVER_NEGATIVE"]},
}
SEARCH_FRAMES = 30


def yosys_script(unit, rtl_dir, width, defines, aig):
    files = " ".join(os.path.join(rtl_dir, f) for f in UNITS[unit]["files"])
    top = "polardot_" + unit
    return "\n".join([
        "read_verilog -formal -sv -DFORMAL -I%s %s %s" % (rtl_dir, " ".join("-D" + d for d in defines),
                                                         files),
        "chparam -set %s %d %s" % (UNITS[unit]["param"], width, top),
        "prep -top " + top,
        "flatten",
        # The unit's outputs are not properties: only its assertions are.
        "delete -output o:*",
    ] + prove.aiger_steps(aig)) + "\n"


def build(work, unit, rtl_dir, width, defines):
    os.makedirs(work, exist_ok=True)
    aig = os.path.join(work, "model.aig")
    script = os.path.join(work, "model.ys")
    with open(script, "w") as f:
        f.write(yosys_script(unit, rtl_dir, width, defines, aig))
    rc, out = prove.run(["yosys", "-q", "-s", script], os.path.join(work, "yosys.log"),
                        prove.JOB_SECONDS)
    if rc != 0 or not os.path.exists(aig):
        raise prove.ToolError("yosys failed: %s" % "\n".join(out.strip().splitlines()[-5:]))
    return aig


def mutant_rtl(mutant, work):
    """A copy of the unit's files with the mutant's one edit."""
    rtl = os.path.join(work, "rtl")
    os.makedirs(rtl, exist_ok=True)
    for f in UNITS[mutant["unit"]]["files"] + [INCLUDE]:
        shutil.copy(os.path.join(RTL, f), rtl)
    target = os.path.join(rtl, mutant["file"])
    with open(target, encoding="utf-8") as f:
        text = f.read()
    if text.count(mutant["find"]) != 1:
        raise ValueError("mutant %s: its text occurs %d times in rtl/%s, not once"
                         % (mutant["name"], text.count(mutant["find"]), mutant["file"]))
    with open(target, "w", encoding="utf-8") as f:
        f.write(text.replace(mutant["find"], mutant["replace"]))
    return rtl


def run_job(job, out):
    work = os.path.join(out, job["name"])
    shutil.rmtree(work, ignore_errors=True)
    start = time.monotonic()
    try:
        rtl = mutant_rtl(job["mutant"], work) if "mutant" in job else RTL
        aig = build(work, job["unit"], rtl, job["width"], job.get("defines", []))
        if job["kind"] == "proof":
            job["outcome"] = prove.prove_aig(aig, work, job)
            job["passed"] = job["outcome"].startswith("proved")
        else:
            text = prove.abc(aig, "orpos; bmc3 -F %d" % SEARCH_FRAMES, work, "bmc")
            m = prove.ASSERTED.search(text)
            word = "reached" if job["kind"] == "cover" else "rejected: counterexample"
            job["outcome"] = ("%s in frame %s" % (word, m.group(2)) if m else
                              "%s in %d frames" % ("not reached" if job["kind"] == "cover"
                                                   else "survived", SEARCH_FRAMES))
            job["passed"] = m is not None
    except (prove.ToolError, OSError, ValueError) as e:
        job["outcome"] = "error: %s" % e
        job["passed"] = False
    job["seconds"] = round(time.monotonic() - start, 2)
    return job


def plan(units, kinds):
    jobs = []
    with open(MUTANTS, encoding="utf-8") as f:
        mutants = json.load(f)["mutants"]
    for u in units:
        spec = UNITS[u]
        first = spec["widths"][0]
        if "proof" in kinds:
            jobs += [{"kind": "proof", "unit": u, "width": w, "name": "proof-%s-%d" % (u, w)}
                     for w in spec["widths"]]
        if "cover" in kinds:
            jobs += [{"kind": "cover", "unit": u, "width": first,
                      "defines": ["POLARDOT_COVER", c], "name": "cover-%s-%s" % (u, c.lower())}
                     for c in spec["covers"]]
        if "mutant" in kinds:
            jobs += [{"kind": "mutant", "unit": u, "width": first, "mutant": m,
                      "name": "mutant-%s-%s" % (u, m["name"])}
                     for m in mutants if m["unit"] == u]
    return jobs


def describe(job):
    what = {"proof": "every property", "cover": "cover " + job.get("defines", ["", ""])[-1],
            "mutant": "must reject " + job.get("mutant", {}).get("name", "")}[job["kind"]]
    return "formal %-6s %s %s=%-2d %-32s %s (%.1f s)" % (
        job["kind"], job["unit"], UNITS[job["unit"]]["param"], job["width"], what,
        job["outcome"], job["seconds"])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--units", default=",".join(UNITS), help="frame_rx, frame_tx")
    ap.add_argument("--only", default="proof,cover,mutant")
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "formal", "frames"))
    ap.add_argument("--json", help="write every job's result to this file")
    args = ap.parse_args(argv)
    for tool in ("yosys", "yosys-abc"):
        if shutil.which(tool) is None:
            print("prove_frames: %s not found (Debian package yosys)" % tool, file=sys.stderr)
            return 2
    try:
        units = args.units.split(",")
        for u in units:
            if u not in UNITS:
                raise ValueError("unknown unit %r (units: %s)" % (u, ", ".join(UNITS)))
        jobs = plan(units, args.only.split(","))
    except (ValueError, OSError, KeyError) as e:
        print("prove_frames: %s" % e, file=sys.stderr)
        return 2
    start = time.monotonic()
    results = []
    for job in jobs:
        results.append(run_job(job, os.path.abspath(args.out)))
        print(describe(results[-1]), flush=True)
    failed = [j["name"] for j in results if not j["passed"]]
    wall = time.monotonic() - start
    print("formal frames: %d of %d jobs as expected in %.1f s%s" % (
        len(results) - len(failed), len(results), wall,
        "; FAILED: " + ", ".join(failed) if failed else ""))
    if args.json:
        for j in results:
            if "mutant" in j:
                j["mutant"] = j["mutant"]["name"]
        with open(args.json, "w") as f:
            json.dump({"jobs": results, "wall_seconds": round(wall, 1),
                       "tools": prove.tool_versions()}, f, indent=2)
            f.write("\n")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
