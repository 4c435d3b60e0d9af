#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The formal proofs of polardot_fig2, polardot_pipe and polardot_paper_fast
(docs/verification.md, "Formal proofs"), with Debian's Yosys and ABC.

Each job elaborates formal/polardot_formal.sv around one block with Yosys,
PROM1 and MUL1 replaced by their free stand-ins, writes an AIGER model and
runs ABC on it:

  proof    CHECK=all: every property and stage invariant; bmc3 finds no
           counterexample in K frames and ind (k-induction) closes within
           K frames, so the properties hold in every reachable state.
  cover    CHECK=cover_<p>: bmc3 must find the trace that reaches <p>'s
           cover (else the property could hold vacuously).
  mutant   CHECK=<p> on a copy of the RTL with one edit from
           formal/mutants.json: bmc3 must find a counterexample.

A cover or mutant job passes only when ABC prints that an output was
asserted; an error, a timeout or no answer fails it.  Prints one line per
job, and with --json one JSON object with every job.  Exit status: 0 every
job as expected, 1 one was not, 2 bad options or a tool that would not run.

  formal/prove.py [--jobs N] [--only proof,cover,mutant] [--designs fig2,pipe]
                  [--widths 12:12,8:8] [--mutants NAME,...] [--json FILE]
"""
import argparse
import concurrent.futures
import json
import os
import re
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import blocks  # noqa: E402  (scripts/blocks.py)

FORMAL = os.path.join(ROOT, "formal")
HARNESS = os.path.join(FORMAL, "polardot_formal.sv")
STAND_INS = {"polardot_rom.v": os.path.join(FORMAL, "polardot_rom_free.v"),
             "polardot_mul.v": os.path.join(FORMAL, "polardot_mul_free.v")}
MUTANTS = os.path.join(FORMAL, "mutants.json")

DESIGNS = {"fig2": 0, "pipe": 1, "paper_fast": 2, "axis_fig2": 0, "axis_pipe": 1}
# The AXI4-Stream wrapper (rtl/polardot_axis.v) around a block: the harness's
# AXIS = 1, with its sideband FIFO's DEPTH.  Around polardot_pipe the FIFO
# (4 places) holds fewer vectors than the block (6), so s_axis_tready's
# "FIFO full" term is in play; around polardot_fig2 it is the default 8.
AXIS_DEPTH = {"axis_fig2": 8, "axis_pipe": 4}
PROPERTIES = ["integrity", "latency", "quiet", "accept", "hold", "phantom", "bounded", "in_reset"]
AXIS_PROPERTIES = PROPERTIES + ["sideband"]


def properties(design):
    """The properties the harness asserts on this design."""
    return AXIS_PROPERTIES if design in AXIS_DEPTH else PROPERTIES
PROOF_FRAMES = 24  # the deepest induction tried
INDUCTION_DEPTHS = (4, 8, 12, 16, 24)
SEARCH_FRAMES = 30  # bmc3 depth for covers and mutants
JOB_SECONDS = 300

# What each probe of the harness views, per design (flattened names; the
# harness's p_* wires are connected to them after flatten).
SHELL = {
    "p_in_spare_valid": "{s}.u_skid.spare_valid_q",
    "p_in_spare": "{s}.u_skid.spare_q",
    "p_dot_valid": "{s}.u_out.out_valid_q",
    "p_dot_q": "{s}.u_out.dot_q",
    "p_out_spare_valid": "{s}.u_out.u_skid.spare_valid_q",
    "p_valid": "{s}.g_copies.valid_q",
    "p_held": "{s}.held_q",
    "p_rd": "{s}.g_copies.rd",
    "p_cos": "{s}.cos_q",
}
PROBES = {
    "fig2": dict(
        [("p_rom_rd[0]", "g_dut.dut.u_prom1.u_rom.rd_q"),
         ("p_rom_addr", "g_dut.dut.u_prom1.u_rom.addr_q"),
         ("p_rom_data", "g_dut.dut.u_prom1.u_rom.data_o"),
         ("p_mul_a", "g_dut.dut.u_combine.u_mul1.a_eff"),
         ("p_mul_b", "g_dut.dut.u_combine.u_mul1.b_eff"),
         ("p_mul_p", "g_dut.dut.u_combine.u_mul1.p_o")] +
        [("p_rg%d" % i, "g_dut.dut.rg%d_q" % i) for i in range(1, 8)] +
        [("p_busy", "g_dut.dut.busy_q"), ("p_phase", "g_dut.dut.phase_q"),
         ("p_rd_valid", "g_dut.dut.rd_valid_q"), ("p_rd_sel", "g_dut.dut.rd_sel_q"),
         ("p_prom1_cos", "g_dut.dut.prom1_cos"), ("p_rg567_valid", "g_dut.dut.rg567_valid_q")]),
}


def shell_probes(top, combine):
    s = top + ".u_shell"
    p = {name: path.format(s=s) for name, path in SHELL.items()}
    for k in range(3):
        rom = "%s.g_copies.g_prom1[%d].u_prom1.u_rom" % (s, k)
        p["p_rom_rd[%d]" % k] = rom + ".rd_q"
        p["p_rom_addr[%d]" % k] = rom + ".addr_q"
        p["p_rom_data[%d]" % k] = rom + ".data_o"
    for port, wire in (("a", "a_eff"), ("b", "b_eff"), ("p", "p_o")):
        p["p_mul_" + port] = "%s.u_mul1.%s" % (combine, wire)
    return p


PROBES["pipe"] = shell_probes("g_dut.dut", "g_dut.dut.u_combine")
PROBES["paper_fast"] = shell_probes("g_dut.dut.u_polar", "g_dut.dut.u_polar.g_paper.u_combine")
PROBES["paper_fast"].update({
    "p_stage_valid": "g_dut.dut.u_polar.u_shell.u_out.g_stages.valid_q",
    "p_sum4_m": "g_dut.dut.u_polar.g_paper.u_combine.sum4_m",
    "p_sum5_m": "g_dut.dut.u_polar.g_paper.u_combine.sum5_m",
    "p_g2_m": "g_dut.dut.u_polar.g_paper.u_combine.g2_m",
    "p_g2_p": "g_dut.dut.u_polar.g_paper.u_combine.g2_p",
})




def wrapped(probes):
    """The probes of a bare block, seen inside polardot_axis (its g_block.u_block),
    and the wrapper's FIFO."""
    p = {k: v.replace("g_dut.dut", "g_dut.dut.g_block.u_block", 1) for k, v in probes.items()}
    fifo = "g_dut.dut.g_side.u_side."
    p.update({"p_side_count": fifo + "count_q", "p_side_rd": fifo + "rd_ptr_q",
              "p_side_wr": fifo + "wr_ptr_q",
              "p_side_mem": fifo + "mem_q"})
    return p


PROBES["axis_fig2"] = wrapped(PROBES["fig2"])
PROBES["axis_pipe"] = wrapped(PROBES["pipe"])


# Probes that only the stage invariants (CHECK=all) read.  Without the
# invariants, and in a mutant that stops using one, the register they view
# may feed nothing the properties look at, so Yosys removes its name; these
# probes then stay free.
INVARIANT_ONLY = {"p_dot_q", "p_in_spare", "p_side_mem", "p_side_rd", "p_side_wr"}


def probe_connections(design, widths, check="all"):
    """connect commands; the multi-copy slices are given by element."""
    a, c = widths
    aw = a - 2
    lines = []
    for probe, path in PROBES[design].items():
        if probe in INVARIANT_ONLY and check != "all":
            continue
        m = re.fullmatch(r"(p_rom_(rd|addr|data))\[(\d)\]", probe)
        if m:
            width = {"rd": 1, "addr": aw, "data": c}[m.group(2)]
            k = int(m.group(3))
            lhs = "%s [%d:%d]" % (m.group(1), (k + 1) * width - 1, k * width)
            lhs = lhs.replace(" ", "")
        else:
            lhs = probe
        lines.append("connect -set %s \\%s" % (lhs, path))
    return lines


class ToolError(Exception):
    pass


def keep_probe_targets(design):
    """setattr commands that keep the wires the probes view (select
    patterns: each [ or ] of a name matched by ?)."""
    names = sorted(set(PROBES[design].values()))
    return ["setattr -set keep 1 w:%s" % re.sub(r"[\[\]]", "?", n) for n in names]


def rtl_files(design, rtl_dir):
    m = blocks.load()
    files = []
    for path in blocks.sources(m, design):
        name = os.path.basename(path)
        if name in STAND_INS:
            continue
        files.append(os.path.join(rtl_dir, name) if rtl_dir else path)
    return files


def yosys_script(design, widths, check, rtl_dir, aig):
    a, c = widths
    return "\n".join([
        "read_verilog -formal %s %s" % (STAND_INS["polardot_rom.v"], STAND_INS["polardot_mul.v"]),
        "read_verilog -defer %s" % " ".join(rtl_files(design, rtl_dir)),
        "read_verilog -defer -formal -sv %s" % HARNESS,
        'chparam -set DESIGN %d -set AXIS %d -set AXIS_DEPTH %d -set ANGLE_W %d -set COS_W %d '
        '-set CHECK "%s" -set PROM_FILE "(free: formal/polardot_rom_free.v)" polardot_formal'
        % (DESIGNS[design], design in AXIS_DEPTH, AXIS_DEPTH.get(design, 8), a, c, check),
        "hierarchy -top polardot_formal",
        "proc",
        "flatten",
        # A probe's register may feed nothing the property checked reads
        # (a mutant's, or a CHECK of one property): keep its name, so that
        # the probe views it.
    ] + keep_probe_targets(design) + [
        # connect -set misses readers of a wire that still has aliases
        # (wire x = p[..]); opt_clean merges them first.
        "opt_clean",
    ] + probe_connections(design, widths, check) + aiger_steps(aig)) + "\n"


def aiger_steps(aig):
    """A flattened design with its assertions to an AIGER model for ABC:
    the asynchronous resets made synchronous, undriven bits free, the
    registers without reset starting at 0 unless free (-zinit)."""
    return [
        "async2sync",
        "dffunmap",
        "setundef -anyseq -undriven",
        "opt -fast -nosdff -nodffe",
        "techmap",
        "opt -fast -nosdff -nodffe",
        "abc -g AND -fast",
        "opt_clean",
        "write_aiger -zinit %s" % aig,
    ]


def run(cmd, log, timeout):
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                           timeout=timeout)
    except subprocess.TimeoutExpired as e:
        out = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        with open(log, "w") as f:
            f.write(out + "\n(timed out after %d s)\n" % timeout)
        return None, out
    with open(log, "w") as f:
        f.write(p.stdout)
    return p.returncode, p.stdout


def build(job, work):
    os.makedirs(work, exist_ok=True)
    aig = os.path.join(work, "model.aig")
    script = os.path.join(work, "model.ys")
    with open(script, "w") as f:
        f.write(yosys_script(job["design"], job["widths"], job["check"], job.get("rtl_dir"), aig))
    rc, out = run(["yosys", "-q", "-s", script], os.path.join(work, "yosys.log"), JOB_SECONDS)
    if rc != 0 or not os.path.exists(aig):
        tail = "\n".join(out.strip().splitlines()[-5:])
        raise ToolError("yosys failed (%s): %s" % ("timeout" if rc is None else rc, tail))
    return aig


ASSERTED = re.compile(r"Output (\d+) of miter .* was asserted in frame (\d+)")
NO_CEX = re.compile(r"No output asserted in (\d+) frames")


def abc(aig, commands, work, name):
    rc, out = run(["yosys-abc", "-c", "read_aiger %s; fold; %s" % (aig, commands)],
                  os.path.join(work, name + ".log"), JOB_SECONDS)
    if rc is None:
        raise ToolError("yosys-abc timed out after %d s" % JOB_SECONDS)
    if rc != 0 or "Error" in out:
        raise ToolError("yosys-abc failed: %s" % out.strip().splitlines()[-1:])
    return out


def prove_aig(aig, work, job):
    """k-induction (ABC ind) at k = 4, 8, ... up to PROOF_FRAMES, then the
    base case: bmc3 over the k frames the induction needed."""
    for k in INDUCTION_DEPTHS:
        step = abc(aig, "orpos; ind -F %d" % k, work, "ind")
        if "Networks are equivalent" in step:
            break
    else:
        base = abc(aig, "orpos; bmc3 -F %d" % PROOF_FRAMES, work, "bmc")
        m = ASSERTED.search(base)
        if m:
            return "counterexample in frame %s" % m.group(2)
        return "induction undecided at k = %d (no counterexample in %d frames)" % (
            PROOF_FRAMES, PROOF_FRAMES)
    job["k"] = k
    base = abc(aig, "orpos; bmc3 -F %d" % k, work, "bmc")
    m = ASSERTED.search(base)
    if m:
        return "counterexample in frame %s" % m.group(2)
    if not NO_CEX.search(base):
        return "bmc3 gave no answer"
    return "proved (k-induction, k = %d; base case bmc3 %d frames)" % (k, k)


def run_job(job):
    """Runs one job; returns it with outcome, passed and seconds."""
    work = os.path.join(job["out"], job["name"])
    shutil.rmtree(work, ignore_errors=True)
    start = time.monotonic()
    try:
        if job.get("mutant"):
            job["rtl_dir"] = make_mutant(job["mutant"], job["design"], work)
        aig = build(job, work)
        if job["kind"] == "proof":
            job["outcome"] = prove_aig(aig, work, job)
            job["passed"] = job["outcome"].startswith("proved")
        else:
            out = abc(aig, "orpos; bmc3 -F %d" % SEARCH_FRAMES, work, "bmc")
            m = ASSERTED.search(out)
            if m:
                job["outcome"] = ("reached in frame %s" if job["kind"] == "cover"
                                  else "rejected: counterexample in frame %s") % m.group(2)
                job["frame"] = int(m.group(2))
            elif NO_CEX.search(out):
                job["outcome"] = ("not reached" if job["kind"] == "cover" else "survived") + \
                    " in %d frames" % SEARCH_FRAMES
            else:
                job["outcome"] = "bmc3 gave no answer"
            job["passed"] = m is not None
    except (ToolError, OSError, ValueError) as e:
        job["outcome"] = "error: %s" % e
        job["passed"] = False
    job["seconds"] = round(time.monotonic() - start, 2)
    job.pop("rtl_dir", None)
    return job


# ------------------------------------------------------------------ mutants
def load_mutants():
    with open(MUTANTS, encoding="utf-8") as f:
        return json.load(f)["mutants"]


def make_mutant(mutant, design, work):
    """A copy of the design's RTL with the mutant's one edit; the edit's
    text must occur exactly once, so a stale mutant is an error."""
    rtl = os.path.join(work, "rtl")
    os.makedirs(rtl, exist_ok=True)
    for path in blocks.sources(blocks.load(), design):
        shutil.copy(path, rtl)
    target = os.path.join(rtl, mutant["file"])
    with open(target, encoding="utf-8") as f:
        text = f.read()
    count = text.count(mutant["find"])
    if count != 1:
        raise ValueError("mutant %s: %r occurs %d times in rtl/%s, not once"
                         % (mutant["name"], mutant["find"], count, mutant["file"]))
    with open(target, "w", encoding="utf-8") as f:
        f.write(text.replace(mutant["find"], mutant["replace"]))
    return rtl


# ------------------------------------------------------------------ the plan
def plan(args):
    jobs = []
    out = os.path.abspath(args.out)
    widths = [tuple(int(x) for x in w.split(":")) for w in args.widths.split(",")]
    kinds = args.only.split(",")
    designs = args.designs.split(",")
    for d in designs:
        if d not in DESIGNS:
            raise ValueError("unknown design %r (designs: %s)" % (d, ", ".join(DESIGNS)))
    if "proof" in kinds:
        for d in designs:
            for w in widths:
                jobs.append({"kind": "proof", "design": d, "widths": w, "check": "all",
                             "name": "proof-%s-%d-%d" % (d, w[0], w[1])})
    if "cover" in kinds:
        for d in designs:
            for p in properties(d):
                w = widths[0]
                jobs.append({"kind": "cover", "design": d, "widths": w, "check": "cover_" + p,
                             "property": p, "name": "cover-%s-%s" % (d, p)})
    if "mutant" in kinds:
        wanted = set(args.mutants.split(",")) if args.mutants else None
        for m in load_mutants():
            if wanted is not None and m["name"] not in wanted:
                continue
            for d in m["designs"]:
                if d not in designs:
                    continue
                for p in m["rejected_by"]:
                    if p not in properties(d):
                        continue  # formal/structure.py's checks
                    jobs.append({"kind": "mutant", "design": d, "widths": tuple(m.get("widths", [8, 8])),
                                 "check": p, "property": p, "mutant": m,
                                 "name": "mutant-%s-%s-%s" % (m["name"], d, p)})
    for j in jobs:
        j["out"] = out
    return jobs


def describe(job):
    what = {"proof": "every property", "cover": "cover of " + job.get("property", ""),
            "mutant": "%s must reject mutant %s" % (job.get("property"),
                                                    job.get("mutant", {}).get("name"))}[job["kind"]]
    return "formal %-5s %-10s %2d/%-2d %-45s %s (%.1f s)" % (
        job["kind"], job["design"], job["widths"][0], job["widths"][1], what,
        job["outcome"], job["seconds"])


def run_jobs(jobs, run_one, describe_one, workers, label):
    """Run every job on `workers` threads, printing describe_one(job) as
    each ends, then one summary line "<label>: N of M jobs as expected";
    returns the results in plan order, the failed ones and the wall time."""
    start = time.monotonic()
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, workers)) as pool:
        for job in pool.map(run_one, jobs):
            print(describe_one(job), flush=True)
            results.append(job)
    failed = [j for j in results if not j["passed"]]
    wall = time.monotonic() - start
    print("%s: %d of %d jobs as expected in %.1f s%s" % (
        label, len(results) - len(failed), len(results), wall,
        "" if not failed else "; FAILED: " + ", ".join(j["name"] for j in failed)))
    return results, failed, wall


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "formal"))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--only", default="proof,cover,mutant")
    ap.add_argument("--designs", default=",".join(DESIGNS))
    ap.add_argument("--widths", default="12:12,8:8",
                    help="proofs at each; covers at the first; mutants at their own")
    ap.add_argument("--mutants", default="", help="only these mutants (names, comma-separated)")
    ap.add_argument("--json", help="write every job's result to this file")
    args = ap.parse_args(argv)
    for tool in ("yosys", "yosys-abc"):
        if shutil.which(tool) is None:
            print("prove: %s not found (Debian package yosys; make deps installs it)" % tool,
                  file=sys.stderr)
            return 2
    try:
        jobs = plan(args)
    except (ValueError, OSError, KeyError) as e:
        print("prove: %s" % e, file=sys.stderr)
        return 2
    if not jobs:
        print("prove: nothing to run", file=sys.stderr)
        return 2
    results, failed, wall = run_jobs(jobs, run_job, describe, args.jobs, "formal")
    if args.json:
        for j in results:
            j.pop("out", None)
            if "mutant" in j:
                j["mutant"] = j["mutant"]["name"]
            j["widths"] = "%d:%d" % j["widths"]
        with open(args.json, "w") as f:
            json.dump({"jobs": results, "wall_seconds": round(wall, 1),
                       "tools": tool_versions()}, f, indent=2)
            f.write("\n")
    return 1 if failed else 0


def tool_versions():
    v = subprocess.run(["yosys", "-V"], stdout=subprocess.PIPE, text=True).stdout.strip()
    return {"yosys": v, "abc": "yosys-abc (with " + v.split(" (")[0] + ")"}


if __name__ == "__main__":
    sys.exit(main())
