#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The formal proofs of the shader, rtl/polardot_shader.v (docs/verification.md,
"The shader"), with Debian's Yosys and ABC, as formal/prove.py does for the
blocks.

Each job elaborates formal/polardot_shader_formal.sv around the shader
with Yosys -- the dot-product unit replaced by its contract
(formal/polardot_shader_dot_free.v), the tables by free ones
(formal/polardot_ram_free.v) -- writes an AIGER model and runs ABC on it:

  proof    CHECK=all: every property and stage invariant; ind (k-induction)
           closes and bmc3 finds no counterexample in its k frames, so the
           properties hold in every reachable state.
  cover    CHECK=cover_<p>: bmc3 must reach <p>'s cover.
  mutant   CHECK=<p> on a copy of the RTL with one edit from
           formal/shader_mutants.json: bmc3 must find a counterexample.
  unit     the real UNIT 1 and UNIT 2 (rtl/polardot_shader_dot_ikedo.v,
           rtl/polardot_shader_dot_cart.v) beside the stand-in's reload
           sequencer: busy_o is the same on every clock (the contract the
           shader's proof takes), proved by k-induction.

A cover or mutant job passes only when ABC prints that an output was
asserted; an error, a timeout or no answer fails it.  Prints one line per
job, and with --json one JSON object with every job.  Exit status: 0 every
job as expected, 1 one was not, 2 bad options or a tool that would not run.

  formal/prove_shader.py [--only proof,cover,mutant,unit] [--units 0,1]
                         [--widths A:C:B:P:S,...] [--mutants NAME,...]
                         [--jobs N] [--json FILE]
"""
import argparse
import json
import os
import re
import shutil
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import prove  # noqa: E402  (formal/prove.py: run, abc, prove_aig, aiger_steps, ASSERTED, ToolError)

ROOT = prove.ROOT
RTL = os.path.join(ROOT, "rtl")
FORMAL = os.path.join(ROOT, "formal")
HARNESS = os.path.join(FORMAL, "polardot_shader_formal.sv")
UNIT_HARNESS = os.path.join(FORMAL, "polardot_shader_unit_formal.sv")
MUTANTS = os.path.join(FORMAL, "shader_mutants.json")
STAND_INS = {
    "polardot_ram.v": os.path.join(FORMAL, "polardot_ram_free.v"),
    "polardot_shader_dot7.v": os.path.join(FORMAL, "polardot_shader_dot_free.v"),
    "polardot_shader_dot_ikedo.v": os.path.join(FORMAL, "polardot_shader_dot_free.v"),
    "polardot_shader_dot_cart.v": os.path.join(FORMAL, "polardot_shader_dot_free.v"),
}
# Read beside the stand-ins: the reload sequencer the stand-ins of UNIT 1
# and UNIT 2 take (and the unit jobs check).
RELOAD_V = os.path.join(FORMAL, "polardot_shader_reload.v")
UNIT_FILES = {1: "polardot_shader_dot_ikedo.v", 2: "polardot_shader_dot_cart.v"}
UNIT_PROPERTIES = {"busy": ["busy_same"], "frozen": ["frozen"]}
UNIT_COVERS = list(UNIT_PROPERTIES)

# Each property's assertions (labels) in the harness.
PROPERTIES = {"integrity": ["integrity"], "latch": ["latch_rule"], "phantom": ["phantom"],
              "bounded": ["bounded"], "accept": ["accept"], "hold": ["hold"],
              "in_reset": ["in_reset"], "unit_env": ["unit_env"],
              "axil_hold": ["axil_hold_b", "axil_hold_r"], "axil_one": ["axil_one_b", "axil_one_r"],
              "bresp": ["bresp_ok"], "rdata": ["rdata_ok"]}
# Covers: one per property, and the reload (UNIT 1, 2: a pixel out after a
# latch's reload).
COVERS = list(PROPERTIES) + ["reload"]
# Widths: ANGLE_W : COS_W : BUMP_LOG2 : PERT_W : SPEC_A.  The first is the
# one the covers and mutants run at.
DEFAULT_WIDTHS = "4:8:1:2:4"
SEARCH_FRAMES = 40  # bmc3 depth for the mutants
COVER_FRAMES = 60  # ... for the covers (UNIT 1: two reloads of 11 clocks before a latched frame's pixel)
JOB_SECONDS = 600


def widths_of(text):
    w = tuple(int(x) for x in text.split(":"))
    if len(w) != 5:
        raise ValueError("widths %r: want ANGLE_W:COS_W:BUMP_LOG2:PERT_W:SPEC_A" % text)
    return w


def probes(unit_path):
    """The harness's p_* wires and the flattened names they view (unit_path:
    the unit's stand-in, dut.<generate blocks>.u_dot.u_free.)."""
    d = "dut."
    u = unit_path
    p = {
        "p_in_spare_valid": d + "u_in_skid.spare_valid_q",
        "p_in_spare": d + "u_in_skid.spare_q",
        "p_out_spare_valid": d + "u_out_skid.spare_valid_q",
        "p_out_spare": d + "u_out_skid.spare_q",
        "p_valid": d + "valid_q",
        "p_sof": d + "sof_q",
        "p_eol": d + "eol_q",
        "p_fg": d + "fg_q",
        "p_latched": d + "latched_q",
        "p_latch": d + "latch",
        "p_take": d + "take",
        "p_alpha0": d + "alpha0_q",
        "p_beta0": d + "beta0_q",
        "p_alpha1": d + "alpha1_q",
        "p_beta1": d + "beta1_q",
        "p_alpha_p": d + "alpha_p_q",
        "p_beta_p": d + "beta_p_q",
        "p_u0": d + "u0_q",
        "p_v0": d + "v0_q",
        "p_bump": d + "bump",
        "p_bump_words": d + "u_bump.words",
        "p_spec_words": d + "u_spec.words",
        "p_spec": d + "spec",
        "p_nl": d + "nl",
        "p_nh": d + "nh",
        "p_line": u + "line",
        "p_clean": u + "clean",
        "p_key": u + "key",
        "p_ok": u + "ok",
        "p_busy": u + "busy",
        "p_n": u + "n",
        "p_gen": u + "gen",
        "p_gen_ok": u + "gen_ok",
        "p_d_q": d + "d_q",
        "p_lit_q": d + "lit_q",
        "p_lum_q": d + "lum_q",
        "p_sp_q": d + "sp_q",
        "p_sp2_q": d + "sp2_q",
        "p_col_r": d + "col_r_q",
        "p_col_g": d + "col_g_q",
        "p_col_b": d + "col_b_q",
        "p_rgb_q": d + "rgb_q",
    }
    r = d + "u_regs."
    for name in ("light_p", "half_p", "light_a", "half_a", "colour_p", "weights_p", "colour_a",
                 "weights_a", "bank_p", "bank_a"):
        p["p_" + name] = r + name + "_q"
    p.update({"p_bg_p": r + "bg_p_q", "p_bg_a": r + "bg_a_q", "p_pending": r + "pending_q",
              "p_aw_full": r + "aw_full_q", "p_w_full": r + "w_full_q",
              "p_awaddr_q": r + "awaddr_q", "p_wdata_q": r + "wdata_q",
              "p_wstrb_q": r + "wstrb_q"})
    return p


def rtl_files(rtl_dir, replaced=True):
    files = []
    for name in prove.blocks.fileset(prove.blocks.load(), "shader"):
        if replaced and name in STAND_INS:
            continue
        files.append(os.path.join(rtl_dir, name))
    return files


def front_end(job, rtl_dir):
    """Yosys commands up to the flattened harness."""
    a, c, b, p, s = job["widths"]
    stand_ins = sorted(set(STAND_INS.values())) + [RELOAD_V]
    return [
        "read_verilog -formal %s" % " ".join(stand_ins),
        "read_verilog -defer %s" % " ".join(rtl_files(rtl_dir)),
        "read_verilog -defer -formal -sv %s" % HARNESS,
        'chparam -set UNIT %d -set ANGLE_W %d -set COS_W %d -set BUMP_LOG2 %d -set PERT_W %d '
        '-set SPEC_A %d -set CHECK "%s" polardot_shader_formal'
        % (job["unit"], a, c, b, p, s, job["check"]),
        "hierarchy -top polardot_shader_formal",
        "proc",
        "flatten",
    ]


# The shader's products, by the register each is loaded into: the site's
# name in the harness (p_mul_<site>_a, _b, _y) and its operand widths (A, B,
# as functions of COS_W).
PRODUCTS = {"lum_q": ("lum", 8, lambda c: c + 1), "sp_q": ("sp", 8, lambda c: 8),
            "col_r_q": ("col_r", 8, lambda c: c + 9), "col_g_q": ("col_g", 8, lambda c: c + 9),
            "col_b_q": ("col_b", 8, lambda c: c + 9)}
SHADER_V = "polardot_shader.v"


def find_products(job, rtl_dir, work):
    """The $mul cells of rtl/polardot_shader.v after flatten: for each, its
    name, the harness site it is (by the register on its source line), and
    its A, B and Y connections.  Each must be an exact unsigned product (Y
    as wide as A and B together) with the operand widths the harness has."""
    dump = os.path.join(work, "products.txt")
    units = os.path.join(work, "unit.txt")
    script = os.path.join(work, "products.ys")
    with open(script, "w") as f:
        f.write("\n".join(front_end(job, rtl_dir) + [
            "tee -q -o %s dump t:$mul" % dump,
            # Where the unit is (Yosys names an else-if's blocks genblk<n>).
            "tee -q -o %s select -list w:*.u_dot.u_free.line" % units]) + "\n")
    rc, out = prove.run(["yosys", "-q", "-s", script], os.path.join(work, "products.log"),
                        JOB_SECONDS)
    if rc != 0 or not os.path.exists(dump):
        raise prove.ToolError("yosys failed on the products: %s" % out.strip()[-300:])
    with open(os.path.join(rtl_dir, SHADER_V), encoding="utf-8") as f:
        lines = f.read().split("\n")
    cells, cur = [], None
    for line in open(dump, encoding="utf-8"):
        t = line.split()
        if not t:
            continue
        if t[0] == "attribute" and t[1] == "\\src":
            src = line.split('"')[1]
        elif t[0] == "cell":
            cur = {"name": t[2], "src": src, "params": {}, "conn": {}}
            cells.append(cur)
        elif t[0] == "parameter" and cur is not None:
            cur["params"][t[1].lstrip("\\")] = int(t[2])
        elif t[0] == "connect" and cur is not None:
            cur["conn"][t[1].lstrip("\\")] = " ".join(t[2:])
    c = job["widths"][1]
    found = {}
    for cell in cells:
        # src: the harness's instance of the shader, then the cell's own place
        # (and, inside a submodule, that module's instance in the shader).
        places = [x for x in cell["src"].split("|") if not x.startswith(HARNESS)]
        if len(places) != 1 or not os.path.basename(places[0]).startswith(SHADER_V + ":"):
            continue
        m = re.search(re.escape(SHADER_V) + r":(\d+)\.", places[0])
        text = lines[int(m.group(1)) - 1]
        dest = re.search(r"(\w+)\s*<=", text)
        if not dest or dest.group(1) not in PRODUCTS:
            raise prove.ToolError("a product of %s on line %s loads no known register: %r"
                                  % (SHADER_V, m.group(1), text.strip()))
        site, a_w, b_w = PRODUCTS[dest.group(1)]
        prm = cell["params"]
        if (prm["A_SIGNED"] or prm["B_SIGNED"] or prm["A_WIDTH"] != a_w or
                prm["B_WIDTH"] != b_w(c) or prm["Y_WIDTH"] < prm["A_WIDTH"] + prm["B_WIDTH"]):
            raise prove.ToolError("the product into %s is not an exact unsigned %d x %d one: %s"
                                  % (dest.group(1), a_w, b_w(c), prm))
        if site in found:
            raise prove.ToolError("two products load %s" % dest.group(1))
        found[site] = cell
    with open(units, encoding="utf-8") as f:
        unit = [line.strip().split("/", 1)[1] for line in f if line.strip()]
    if len(unit) != 1:
        raise prove.ToolError("the unit's stand-in: found %r" % unit)
    job["unit_path"] = unit[0][:-len("line")]
    if len(found) != len(PRODUCTS):
        raise prove.ToolError("products of %s: found %s, want %s"
                              % (SHADER_V, sorted(found), sorted(s for s, _, _ in PRODUCTS.values())))
    return found


def replace_products(found):
    """Delete each product and drive its output from the harness; keep its operands."""
    lines, keep, connect = [], [], []
    def pattern(name):  # a select pattern for one name: '/', '\\' and brackets matched by ?
        return re.sub(r"[\[\]*?/\\]", "?", name[1:] if name.startswith("\\") else name)
    for site, cell in sorted(found.items()):
        lines.append("delete c:%s" % pattern(cell["name"]))
        for port in ("A", "B", "Y"):
            keep.append("setattr -set keep 1 w:%s" % pattern(cell["conn"][port].split()[0]))
        sig = {port: cell["conn"][port].replace(" ", "") for port in ("A", "B", "Y")}
        connect.append("connect -set %s p_mul_%s_y" % (sig["Y"], site))
        connect.append("connect -set p_mul_%s_a %s" % (site, sig["A"]))
        connect.append("connect -set p_mul_%s_b %s" % (site, sig["B"]))
    return lines + keep, connect


def aiger_steps(aig):
    """prove.py's steps to the AIGER model without its second opt (ABC
    optimizes the gates anyway; that opt took a third of the build here),
    and the list of the model's assertions beside it (asserts.txt), whose
    sorted names are the order of write_aiger's outputs."""
    steps = prove.aiger_steps(aig)
    at = steps.index("techmap")
    if not steps[at + 1].startswith("opt "):
        raise prove.ToolError("prove.aiger_steps changed: %s" % steps)
    steps = steps[:at + 1] + steps[at + 2:]
    listing = os.path.join(os.path.dirname(aig), "asserts.txt")
    return steps[:-1] + ["tee -q -o %s select -list t:$assert" % listing] + steps[-1:]


def yosys_script(job, rtl_dir, aig, found):
    cut, connect = replace_products(found)
    names = probes(job["unit_path"])
    keep = ["setattr -set keep 1 w:%s" % n for n in sorted(set(names.values()))]
    # With the covers, the stage invariants (proved by the proof jobs) are
    # assumed: every assertion but the covers becomes an assumption.
    assume = ["chformal -assert2assume t:$assert c:c_* %d"] if job["check"] == "covers" else []
    return "\n".join(front_end(job, rtl_dir) + cut + keep + ["opt_clean"] + connect +
                     ["connect -set %s \\%s" % (p, n) for p, n in names.items()] + assume +
                     aiger_steps(aig)) + "\n"


def build(job, work, rtl_dir):
    os.makedirs(work, exist_ok=True)
    aig = os.path.join(work, "model.aig")
    script = os.path.join(work, "model.ys")
    found = find_products(job, rtl_dir, work)
    with open(script, "w") as f:
        f.write(yosys_script(job, rtl_dir, aig, found))
    rc, out = prove.run(["yosys", "-q", "-s", script], os.path.join(work, "yosys.log"),
                        JOB_SECONDS)
    if rc != 0 or not os.path.exists(aig):
        tail = "\n".join(out.strip().splitlines()[-5:])
        raise prove.ToolError("yosys failed (%s): %s" % ("timeout" if rc is None else rc, tail))
    return aig


# ------------------------------------------------------------------ the unit jobs
def unit_script(job, rtl_dir, aig):
    """The real UNIT 1 or 2 beside the reload sequencer (polardot_shader_unit_formal.sv)."""
    a, c = job["widths"][:2]
    unit = job["unit"]
    frees = [os.path.join(FORMAL, f) for f in ("polardot_rom_free.v", "polardot_mul_free.v",
                                               "polardot_ram_free.v")]
    files = [os.path.join(rtl_dir, f) for f in prove.blocks.fileset(prove.blocks.load(), "shader")
             if f in ("polardot_check.v", "polardot_check_range.v", "polardot_cos.v",
                      "polardot_pipereg.v", "polardot_combine_cart.v", UNIT_FILES[unit])]
    if unit == 1:
        top = "g_ikedo.dut."
        words = (1 << (a - 2)) * (c + 1)
        per = words + c + 1
        loaded = []
        for k in range(2):
            loaded.append(("p_loaded[%d:%d]" % (k * per + c, k * per), top + "g_vec[%d].cx_q" % k))
            loaded.append(("p_loaded[%d:%d]" % (k * per + per - 1, k * per + c + 1),
                           top + "g_vec[%d].u_ram_j.words" % k))
        extra = [("p_n", top + "n_q")]
    else:
        top = "g_cart.dut."
        w = 3 * (c + 1)
        loaded = [("p_loaded[%d:0]" % (w - 1), top + "g_load.l_comp_q"),
                  ("p_loaded[%d:%d]" % (2 * w - 1, w), top + "g_load.h_comp_q")]
        extra = [("p_ph", top + "g_load.ph_q")]
    conns = loaded + extra
    keep = ["setattr -set keep 1 w:%s" % re.sub(r"[\[\]]", "?", re.sub(r"\[\d+:\d+\]$", "", n))
            for _, n in conns]
    return "\n".join([
        "read_verilog -formal %s %s" % (" ".join(frees), RELOAD_V),
        "read_verilog -defer %s" % " ".join(files),
        "read_verilog -defer -formal -sv %s" % UNIT_HARNESS,
        'chparam -set UNIT %d -set ANGLE_W %d -set COS_W %d -set CHECK "%s" '
        "polardot_shader_unit_formal" % (unit, a, c, job["check"]),
        "hierarchy -top polardot_shader_unit_formal",
        "proc",
        "flatten",
    ] + keep + ["opt_clean"] + ["connect -set %s \\%s" % (p, n) for p, n in conns] +
        aiger_steps(aig)) + "\n"


def build_unit(job, work, rtl_dir):
    os.makedirs(work, exist_ok=True)
    aig = os.path.join(work, "model.aig")
    script = os.path.join(work, "model.ys")
    with open(script, "w") as f:
        f.write(unit_script(job, rtl_dir, aig))
    rc, out = prove.run(["yosys", "-q", "-s", script], os.path.join(work, "yosys.log"),
                        JOB_SECONDS)
    if rc != 0 or not os.path.exists(aig):
        tail = "\n".join(out.strip().splitlines()[-5:])
        raise prove.ToolError("yosys failed (%s): %s" % ("timeout" if rc is None else rc, tail))
    return aig


# ------------------------------------------------------------------ mutants
def load_mutants():
    with open(MUTANTS, encoding="utf-8") as f:
        return json.load(f)["mutants"]


def make_mutant(mutant, work):
    """A copy of the shader's files with the mutant's one edit; the edit's
    text must occur exactly once, so a stale mutant is an error."""
    rtl = os.path.join(work, "rtl")
    os.makedirs(rtl, exist_ok=True)
    for name in prove.blocks.fileset(prove.blocks.load(), "shader"):
        shutil.copy(os.path.join(RTL, name), rtl)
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


# ------------------------------------------------------------------ jobs
def outputs(aig):
    """The model's assertions in write_aiger's order: their names sorted
    (asserts.txt, written beside the model), labels without the leading \\;
    the model must have one bad-state output for each."""
    with open(os.path.join(os.path.dirname(aig), "asserts.txt"), encoding="utf-8") as f:
        names = sorted(line.strip().split("/", 1)[1] for line in f if "/" in line)
    with open(aig, "rb") as f:
        header = f.readline().decode().split()
    bad = int(header[6]) if len(header) > 6 else int(header[4])
    if bad != len(names):
        raise prove.ToolError("the model has %d assertions, asserts.txt %d" % (bad, len(names)))
    return [n[1:] if n.startswith("\\") else n for n in names]


def search(aig, work, name, first, count, frames):
    """bmc3 on outputs first .. first + count - 1: (asserted, frame or None)."""
    out = prove.abc(aig, "cone -O %d -R %d -s; orpos; bmc3 -F %d" % (first, count, frames),
                    work, "bmc-" + name)
    m = prove.ASSERTED.search(out)
    if m:
        return True, int(m.group(2))
    if prove.NO_CEX.search(out):
        return False, None
    raise prove.ToolError("bmc3 gave no answer on %s" % name)


def run_job(job):
    """A proof, or one build whose outputs several searches read: a unit's
    covers, or one mutant's properties.  Returns the job with outcome,
    passed, seconds, and for searches one result per cover or property."""
    work = os.path.join(job["out"], job["name"])
    shutil.rmtree(work, ignore_errors=True)
    start = time.monotonic()
    try:
        rtl = make_mutant(job["mutant"], work) if job.get("mutant") else RTL
        aig = (build_unit if job.get("lemma") else build)(job, work, rtl)
        if job["kind"] in ("proof", "unit"):
            job["outcome"] = prove.prove_aig(aig, work, job)
            job["passed"] = job["outcome"].startswith("proved")
        else:
            names = outputs(aig)
            props = UNIT_PROPERTIES if job.get("lemma") else PROPERTIES
            job["results"] = []
            for item in job["items"]:
                labels = ["c_" + item] if job["kind"] == "cover" else props[item]
                first = names.index(labels[0])
                if names[first:first + len(labels)] != labels:
                    raise prove.ToolError("the outputs of %s are not adjacent" % item)
                t = time.monotonic()
                frames = COVER_FRAMES if job["kind"] == "cover" else SEARCH_FRAMES
                hit, frame = search(aig, work, item, first, len(labels), frames)
                if job["kind"] == "cover":
                    text = "reached in frame %d" % frame if hit else \
                        "not reached in %d frames" % frames
                else:
                    text = "rejected: counterexample in frame %d" % frame if hit else \
                        "survived %d frames" % SEARCH_FRAMES
                job["results"].append({"item": item, "outcome": text, "passed": hit,
                                       "frame": frame, "seconds": round(time.monotonic() - t, 2)})
            job["passed"] = all(r["passed"] for r in job["results"])
            job["outcome"] = "%d of %d %s" % (sum(r["passed"] for r in job["results"]),
                                              len(job["results"]),
                                              "reached" if job["kind"] == "cover" else "rejected")
    except (prove.ToolError, OSError, ValueError, KeyError) as e:
        job["outcome"] = "error: %s" % e
        job["passed"] = False
    job["seconds"] = round(time.monotonic() - start, 2)
    job.pop("unit_path", None)
    return job


def plan(args):
    jobs = []
    out = os.path.abspath(args.out)
    widths = [widths_of(w) for w in args.widths.split(",")]
    kinds = args.only.split(",")
    units = [int(u) for u in args.units.split(",")]
    for k in kinds:
        if k not in ("proof", "cover", "mutant", "unit"):
            raise ValueError("unknown kind %r (proof, cover, mutant, unit)" % k)
    for u in units:
        if u not in (0, 1, 2):
            raise ValueError("unknown unit %r (0, 1, 2)" % u)
    first = widths[0]

    def tag(w):
        return "-".join(str(x) for x in w)
    if "proof" in kinds:
        for u in units:
            for w in widths:
                jobs.append({"kind": "proof", "unit": u, "widths": w, "check": "all",
                             "name": "proof-u%d-%s" % (u, tag(w))})
    if "unit" in kinds:
        for u in units:
            if u in UNIT_FILES:
                for w in widths:
                    jobs.append({"kind": "unit", "lemma": True, "unit": u, "widths": w,
                                 "check": "all", "name": "unit-u%d-%s" % (u, tag(w))})
    if "cover" in kinds:
        for u in units:
            jobs.append({"kind": "cover", "unit": u, "widths": first, "check": "covers",
                         "items": [c for c in COVERS if c != "reload" or u != 0],
                         "name": "covers-u%d" % u})
            if u in UNIT_FILES:
                jobs.append({"kind": "cover", "lemma": True, "unit": u, "widths": first,
                             "check": "covers", "items": UNIT_COVERS,
                             "name": "covers-unit-u%d" % u})
    if "mutant" in kinds:
        wanted = set(args.mutants.split(",")) if args.mutants else None
        for m in load_mutants():
            if wanted is not None and m["name"] not in wanted:
                continue
            lemma = m["rejected_by"][0] in UNIT_PROPERTIES
            for u in m["units"]:
                if u in units:
                    jobs.append({"kind": "mutant", "lemma": lemma, "unit": u,
                                 "widths": widths_of(m.get("widths", DEFAULT_WIDTHS)),
                                 "check": "props", "items": m["rejected_by"], "mutant": m,
                                 "name": "mutant-%s-u%d" % (m["name"], u)})
    for j in jobs:
        j["out"] = out
    # The longest first, so that --jobs workers finish together: the covers
    # of a reloading unit (deep), the proofs, then the rest.
    def cost(j):
        if j["kind"] == "cover" and not j.get("lemma"):
            return 0 if j["unit"] != 0 else 2
        return {"proof": 1, "mutant": 3}.get(j["kind"], 4)
    return sorted(jobs, key=cost)


def describe(job):
    """One line per proof, per cover, per property that must reject a mutant."""
    head = "formal %-6s UNIT %d %-10s" % (job["kind"], job["unit"],
                                          ":".join(str(x) for x in job["widths"]))
    if job["kind"] in ("proof", "unit"):
        what = "every property" if job["kind"] == "proof" else "the unit's busy, frozen"
        return "%s %-44s %s (%.1f s)" % (head, what, job["outcome"], job["seconds"])
    if "results" not in job:
        return "%s %-44s %s (%.1f s)" % (head, job["name"], job["outcome"], job["seconds"])
    lines = []
    for r in job["results"]:
        what = ("cover of %s%s" % ("unit's " if job.get("lemma") else "", r["item"])
                if job["kind"] == "cover" else
                "%s must reject %s" % (r["item"], job["mutant"]["name"]))
        lines.append("%s %-44s %s (%.1f s)" % (head, what, r["outcome"], r["seconds"]))
    lines.append("%s %-44s built and searched in %.1f s" % (head, job["name"], job["seconds"]))
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "formal", "shader"))
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--only", default="proof,unit,cover,mutant")
    ap.add_argument("--units", default="0,1,2")
    ap.add_argument("--widths", default=DEFAULT_WIDTHS,
                    help="ANGLE_W:COS_W:BUMP_LOG2:PERT_W:SPEC_A,...: proofs at each; "
                         "covers at the first; mutants at their own")
    ap.add_argument("--mutants", default="", help="only these mutants (names, comma-separated)")
    ap.add_argument("--json", help="write every job's result to this file")
    args = ap.parse_args(argv)
    for tool in ("yosys", "yosys-abc"):
        if shutil.which(tool) is None:
            print("prove_shader: %s not found (Debian package yosys)" % tool, file=sys.stderr)
            return 2
    try:
        jobs = plan(args)
    except (ValueError, OSError, KeyError) as e:
        print("prove_shader: %s" % e, file=sys.stderr)
        return 2
    if not jobs:
        print("prove_shader: nothing to run", file=sys.stderr)
        return 2
    results, failed, wall = prove.run_jobs(jobs, run_job, describe, args.jobs, "formal shader")
    if args.json:
        for j in results:
            j.pop("out", None)
            j.pop("lemma", None)
            j.pop("items", None)
            if "mutant" in j:
                j["mutant"] = j["mutant"]["name"]
            j["widths"] = ":".join(str(x) for x in j["widths"])
        with open(args.json, "w") as f:
            json.dump({"jobs": results, "wall_seconds": round(wall, 1),
                       "tools": prove.tool_versions()}, f, indent=2)
            f.write("\n")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
