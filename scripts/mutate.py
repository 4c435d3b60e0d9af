#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The mutation score of the RTL (docs/verification.md, "Mutation score").

Makes mutants of the shared RTL (the cosine unit, the combine, MUL1, the
pipeline register, the shell and its output stage) and of polardot_fig2 and
polardot_pipe, one edit each, by these operators:

  arith     a binary + made -, or - made +
  const     a sized constant one up or one down (1'b0 <-> 1'b1)
  cond      a condition inverted: if (x) -> if (!(x)); == <-> !=; && <-> ||;
            a ! dropped
  enable    an enable stuck: wire en... = 1'b1 or 1'b0; .en_i(1'b1)
  register  the wrong register or sum read: rg5_q for rg6_q, sum1 for sum2
  reset     one assignment of a reset branch dropped

and runs each, on every block that uses the file (polardot_fig2,
polardot_pipe, polardot_paper_fast), through these tests, cheapest first,
until one kills it (--every-level: all of them):

  lint      verilator --lint-only -Wall with rtl/lint.vlt (the lint of
            make test)
  icarus    tb/rtl/icarus/tb_polardot.v under Icarus at 12/12: corners and
            random vectors under 30 % input gaps and 30 % back-pressure, a
            vector offered in reset; every result against the contract
            (computed here from the committed table), no X or Z, stalled
            results held, nothing taken or offered in reset; and the
            handshakes and results of every clock equal to the unmutated
            block's (what make test's cycle-model comparison holds the
            Verilated blocks to)
  formal    formal/polardot_formal.sv with CHECK=props (all eight
            properties, no stage invariant) at 8/8: bmc3 finds a
            counterexample within 20 clocks, or a cover of make test
            (the block full, a result at exactly the latency) is no longer
            reached
  verilator the same testbench and comparisons built by Verilator
            (--binary --timing)

A mutant is killed when any test of any block kills it.  Survivors are
listed with their edit; docs/verification.md says why each is equivalent
(formal/mutants_equivalent.json holds the argument for each).

  scripts/mutate.py [--jobs N] [--only ID,...] [--sample] [--list] [--json FILE]
                    [--table]

--sample runs the fixed sample of make test (SAMPLE below) and fails if one
survives; --table prints the Markdown table for docs/verification.md from
--json's file.  Exit status: 0 as expected (every mutant killed or listed as
equivalent), 1 a mutant survived that is not listed, 2 bad options or a
tool that would not run.
"""
import argparse
import concurrent.futures
import hashlib
import json
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
sys.path.insert(0, os.path.join(ROOT, "formal"))
import blocks  # noqa: E402
import prove  # noqa: E402  (formal/prove.py: the harness and its build)

RTL = os.path.join(ROOT, "rtl")
TB = os.path.join(ROOT, "tb", "rtl", "icarus", "tb_polardot.v")
LINT_VLT = os.path.join(RTL, "lint.vlt")
EQUIVALENT = os.path.join(ROOT, "formal", "mutants_equivalent.json")

# The files mutated, and the blocks that use each (what runs a mutant).
CORE = ["polardot_cos.v", "polardot_combine.v", "polardot_mul.v", "polardot_pipereg.v"]
SHELL = ["polardot_skid.v", "polardot_shell.v", "polardot_outstage.v"]
FILES = {f: ["fig2", "pipe", "paper_fast"] for f in CORE}
FILES.update({f: ["pipe", "paper_fast"] for f in SHELL})
FILES["polardot_fig2.v"] = ["fig2"]
FILES["polardot_pipe.v"] = ["pipe"]
TB_DESIGN = {"fig2": 0, "pipe": 1, "paper_fast": 10}
LEVELS = ["lint", "icarus", "formal", "verilator"]
VECTORS = 1500
TIMEOUT = 120
# The fixed sample that make test runs (ctest mutate.sample): mutants of
# different operators and files, on the first block that uses each; each
# must be killed.
SAMPLE_SIZE = 6


# ------------------------------------------------------------------ generating
def code_lines(text):
    """(index, code without its comment) of each line outside generate
    branches no block of the study's three uses and outside parameter checks."""
    lines = text.split("\n")
    out = []
    skip_depth = None  # inside an unused generate branch
    depth = 0
    in_check = False
    for i, line in enumerate(lines):
        code = line.split("//", 1)[0]
        opens = len(re.findall(r"\bbegin\b", code))
        closes = len(re.findall(r"\bend\b", code))
        depth += opens - closes
        if skip_depth is None and re.search(r"\bbegin\s*:\s*g_one\b", code):
            skip_depth = depth  # the one-PROM shell: no block of these three uses it
            continue
        if skip_depth is not None:
            if depth < skip_depth:
                skip_depth = None  # the line that closes it
            continue
        if re.search(r"polardot_check\s*#", code):
            in_check = True
        if in_check:
            if re.search(r"\)\s*u_check\s*\(\s*\)\s*;", code):
                in_check = False
            continue
        stripped = code.strip()
        if not stripped or re.match(r"(module|parameter|input|output|`|endmodule|endgenerate|"
                                    r"generate|genvar)\b", stripped):
            continue
        if "unused_ok" in code or "$display" in code or "$readmem" in code or \
                "$fopen" in code or "$value$plusargs" in code or "$fatal" in code:
            continue
        out.append((i, code))
    return lines, out


def edits_of(code, names=frozenset()):
    """(operator, new code) for every mutation of one line of code; a
    register swap only to a name the file has (`names`)."""
    found = []
    # arith: binary operators with spaces around them, outside [ranges]
    for m in re.finditer(r"(?<=\s)([+-])(?=\s)", code):
        if code[:m.start()].count("[") > code[:m.start()].count("]"):
            continue
        swap = "-" if m.group(1) == "+" else "+"
        found.append(("arith", code[:m.start()] + swap + code[m.end():]))
    # const: sized literals
    for m in re.finditer(r"\b(\d+)'([bdh])([0-9a-fA-F]+)\b", code):
        width, base, digits = int(m.group(1)), m.group(2), m.group(3)
        value = int(digits, {"b": 2, "d": 10, "h": 16}[base])
        for new in (value + 1, value - 1):
            if 0 <= new < (1 << width):
                text = {"b": format(new, "b"), "d": str(new), "h": format(new, "x")}[base]
                found.append(("const", code[:m.start()] + "%d'%s%s" % (width, base, text) +
                              code[m.end():]))
    # cond: if (...) inverted; == <-> !=; && <-> ||; a ! dropped
    for m in re.finditer(r"\bif\s*\(", code):
        start = m.end()
        depth, j = 1, start
        while j < len(code) and depth:
            depth += {"(": 1, ")": -1}.get(code[j], 0)
            j += 1
        if depth == 0:
            found.append(("cond", code[:start] + "!(" + code[start:j - 1] + "))" + code[j:]))
    for a, b in (("==", "!="), ("!=", "=="), ("&&", "||"), ("||", "&&")):
        for m in re.finditer(re.escape(a), code):
            found.append(("cond", code[:m.start()] + b + code[m.end():]))
    for m in re.finditer(r"!(?!=)(?=[\w(])", code):
        found.append(("cond", code[:m.start()] + code[m.end():]))
    # enable: an enable wire stuck, an en_i port tied
    m = re.match(r"(\s*wire\s+(?:\[[^\]]*\]\s*)?)(\w*(?:en|take|freeze|capture|free|fire)\w*)"
                 r"(\s*=\s*)(.+);", code)
    if m:
        for tied in ("1'b1", "1'b0"):
            found.append(("enable", "%s%s%s%s;" % (m.group(1), m.group(2), m.group(3), tied)))
    m = re.search(r"(\.en_i\s*\()([^)]*)(\))", code)
    if m and m.group(2).strip() not in ("1'b1", "1'b0"):
        for tied in ("1'b1", "1'b0"):
            found.append(("enable", code[:m.start(2)] + tied + code[m.end(2):]))
    # register: a sibling read instead (same stem, another digit), on the
    # right of an assignment or in a condition
    rhs_from = max(code.find("<="), code.find("= ") if "= " in code else -1)
    for m in re.finditer(r"\b(rg|sum|g)(\d)(_q|_i|_m|_p)?\b", code):
        if rhs_from >= 0 and m.start() < rhs_from and "if" not in code[:m.start()]:
            continue
        stem, digit, tail = m.group(1), int(m.group(2)), m.group(3) or ""
        siblings = {"rg": [1, 2, 3, 4, 5, 6, 7], "sum": [1, 2, 3, 4, 5, 6], "g": [1, 2]}[stem]
        group = [1, 3] if stem == "rg" and digit in (1, 3) else \
            [2, 4] if stem == "rg" and digit in (2, 4) else \
            [5, 6, 7] if stem == "rg" else siblings
        for other in group:
            if other != digit and "%s%d%s" % (stem, other, tail) in names:
                found.append(("register", code[:m.start()] + "%s%d%s" % (stem, other, tail) +
                              code[m.end():]))
    for m in re.finditer(r"\bvalid_q\[(\d)\]", code):
        for other in (1, 2, 3):
            if other != int(m.group(1)):
                found.append(("register", code[:m.start()] + "valid_q[%d]" % other +
                              code[m.end():]))
    return found


def reset_drops(lines, code):
    """Each assignment inside an `if (!rst_ni) begin ... end` branch, dropped."""
    out = []
    idx = dict(code)
    i = 0
    n = len(lines)
    while i < n:
        if re.search(r"if\s*\(\s*!rst_ni\s*\)", lines[i].split("//")[0]):
            if re.search(r"<=", lines[i].split("//")[0]):  # one-line reset
                out.append(i)
                i += 1
                continue
            depth = 0
            j = i
            while j < n:
                c = lines[j].split("//")[0]
                depth += len(re.findall(r"\bbegin\b", c)) - len(re.findall(r"\bend\b", c))
                if j > i and "<=" in c and j in idx:
                    out.append(j)
                if depth <= 0 and j > i:
                    break
                j += 1
            i = j
        i += 1
    return out


def generate():
    mutants = []
    for name in FILES:
        with open(os.path.join(RTL, name), encoding="utf-8") as f:
            text = f.read()
        lines, code = code_lines(text)
        names = frozenset(re.findall(r"\b\w+\b", "\n".join(c for _, c in code)))
        for i, c in code:
            for op, new in edits_of(c, names):
                comment = lines[i][len(lines[i].split("//", 1)[0]):]
                mutants.append({"file": name, "line": i + 1, "op": op,
                                "original": lines[i].strip(), "mutated": (new + comment).strip(),
                                "new_line": new + comment})
        for i in reset_drops(lines, code):
            mutants.append({"file": name, "line": i + 1, "op": "reset",
                            "original": lines[i].strip(), "mutated": "(line dropped)",
                            "new_line": ""})
    seen = set()
    unique = []
    for m in mutants:
        key = (m["file"], m["line"], m["new_line"])
        if key in seen or m["new_line"].strip() == m["original"]:
            continue
        seen.add(key)
        m["id"] = "%s:%d:%s:%s" % (m["file"].replace("polardot_", "").replace(".v", ""),
                                   m["line"], m["op"],
                                   hashlib.sha1(m["new_line"].encode()).hexdigest()[:6])
        m["designs"] = FILES[m["file"]]
        unique.append(m)
    return unique


def sample(mutants):
    """The fixed sample: spread over operators and files, the same every run."""
    rng = random.Random(15)
    by = {}
    for m in mutants:
        by.setdefault((m["op"], m["file"] in CORE, m["file"] in SHELL), []).append(m)
    picked = []
    for key in sorted(by):
        picked.append(rng.choice(by[key]))
    rng.shuffle(picked)
    chosen = sorted(picked[:SAMPLE_SIZE], key=lambda m: m["id"])
    return [dict(m, designs=m["designs"][:1]) for m in chosen]


def write_mutant(m, design, work):
    """A copy of every RTL file with the mutant's edit (the testbench names
    every block, and Verilator resolves all its branches)."""
    rtl = os.path.join(work, "rtl")
    os.makedirs(rtl, exist_ok=True)
    for path in blocks.all_sources(blocks.load()):
        shutil.copy(path, rtl)
    if m is None:
        return rtl  # the unmutated RTL
    target = os.path.join(rtl, m["file"])
    with open(target, encoding="utf-8") as f:
        lines = f.read().split("\n")
    lines[m["line"] - 1] = m["new_line"]
    with open(target, "w", encoding="utf-8") as f:
        f.write("\n".join(lines))
    return rtl


# ------------------------------------------------------------------ the contract
class Contract:
    """docs/formats.md in Python integers, from the committed PROM table."""

    def __init__(self, a, c):
        self.a, self.c = a, c
        path = blocks.prom_table(blocks.load(), (a, c))
        with open(path) as f:
            self.words = [int(line, 16) for line in f.read().splitlines()
                          if line.strip() and not line.startswith("//")]
        assert len(self.words) == 1 << (a - 2), path

    def cos(self, code):
        code %= 1 << self.a
        quarter = 1 << (self.a - 2)
        q, r = code >> (self.a - 2), code % quarter
        mag = self.words[r] if q in (0, 2) else (0 if r == 0 else self.words[quarter - r])
        return -mag if q in (1, 2) else mag

    def dot(self, an, bn, al, bl):
        one = 1 << self.c
        g2, g1, cc = self.cos(an + al), self.cos(an - al), self.cos(bn - bl)
        d = (g1 + g2) * (cc + one) - g2 * 2 * one
        return (2 * d + 2 * one) // (4 * one)  # floor(D / 2^(C+1) + 1/2)


def vectors(a, n, seed):
    rng = random.Random(seed)
    top = (1 << a) - 1
    q = 1 << (a - 2)
    special = [0, 1, q - 1, q, q + 1, 2 * q - 1, 2 * q, 2 * q + 1, 3 * q, top]
    out = [(x, y, z, w) for x in special[::3] for y in special[::4] for z in special[::3]
           for w in special[::5]]
    while len(out) < n:
        out.append(tuple(rng.randrange(top + 1) for _ in range(4)))
    return out[:n]


# ------------------------------------------------------------------ the tests
def run(cmd, timeout, cwd=None, env=None):
    try:
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                           timeout=timeout, cwd=cwd, env=env)
        return p.returncode, p.stdout
    except subprocess.TimeoutExpired as e:
        out = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        return None, out


def level_formal(m, design, rtl, work):
    """The properties (a counterexample kills), then two covers of make test
    that a mutant can make unreachable (bounded: the block full; latency: a
    result at exactly the latency)."""
    job = {"kind": "cover", "design": design, "widths": (8, 8), "check": "props",
           "name": "formal", "out": work, "rtl_dir": rtl}
    try:
        aig = prove.build(job, os.path.join(work, "formal"))
    except prove.ToolError as e:
        return False, "not elaborated by the harness (%s)" % str(e)[:80]
    rc, out = run(["yosys-abc", "-c", "read_aiger %s; fold; orpos; bmc3 -F 20 -T 40" % aig], 90)
    mm = prove.ASSERTED.search(out or "")
    if mm:
        return True, "counterexample in frame %s" % mm.group(2)
    # The covers are searched as deep as prove.py searches them (make test's
    # covers): the unmutated paper_fast needs 17 frames for cover_latency
    # since the skid buffers.  Only a search that ran every frame kills; one
    # cut short by its time limit says nothing (the mutant then survives
    # this level, visibly).
    frames = prove.SEARCH_FRAMES
    for cover in ("cover_bounded", "cover_latency"):
        job = dict(job, check=cover)
        aig = prove.build(job, os.path.join(work, cover))
        rc, out = run(["yosys-abc", "-c", "read_aiger %s; fold; orpos; bmc3 -F %d -T 60"
                       % (aig, frames)], 90)
        if prove.ASSERTED.search(out or ""):
            continue
        if rc == 0 and re.search(r"No output asserted in %d frames" % frames, out or ""):
            return True, "%s not reached in %d clocks" % (cover, frames)
        return False, "%s: bmc3 gave no answer in its time (not a kill)" % cover
    return False, "no counterexample in 20 clocks, covers reached"


TB_FILES = {}


def stimulus(work):
    """The vectors (hex) and the contract's results at 12/12."""
    if "vectors" not in TB_FILES:
        c = Contract(12, 12)
        vs = vectors(12, VECTORS, 7)
        TB_FILES["vectors"] = "".join("%012x\n" % ((a << 36) | (b << 24) | (x << 12) | y)
                                      for a, b, x, y in vs)
        TB_FILES["expected"] = [c.dot(*v) for v in vs]
    path = os.path.join(work, "vectors.hex")
    with open(path, "w") as f:
        f.write(TB_FILES["vectors"])
    return path, TB_FILES["expected"]


def judge_tb(out, results_path, expected):
    """(killed, why) from the testbench's summary and its results."""
    m = re.search(r"tb_polardot: design \d+, (\d+) vectors, (\d+) results, \d+ clocks, (\d+) x/z, "
                  r"(\d+) hold errors, (\d+) of \d+ reset clocks", out or "")
    if not m:
        return True, "no summary (%s)" % ("TIMEOUT" if "TIMEOUT" in (out or "") else "crash")
    if int(m.group(3)):
        return True, "X or Z on the outputs"
    if int(m.group(4)):
        return True, "a stalled result changed"
    if int(m.group(5)):
        return True, "in_ready or out_valid high in reset"
    try:
        with open(results_path) as f:
            got = [int(x) for x in f.read().split()]
    except OSError:
        return True, "no results file"
    if len(got) != len(expected):
        return True, "%d results for %d vectors" % (len(got), len(expected))
    for i, (g, e) in enumerate(zip(got, expected)):
        if g != e:
            return True, "vector %d gave %d, want %d" % (i, g, e)
    return False, "every result right"


def plusargs(vec, results, n, trace):
    return ["+vectors=" + vec, "+results=" + results, "+n=%d" % n, "+seed=3", "+stall_in=30",
            "+stall_out=30", "+reset_clocks=3", "+poison=%x" % 0x123456789ab, "+trace=" + trace]


# The unmutated block's trace, per simulator and block: what the cycle-model
# comparison of make test holds a block to, clock by clock.
REFERENCE = {}


def reference_trace(level, design, out_dir):
    key = (level, design)
    if key not in REFERENCE:
        with tempfile.TemporaryDirectory(dir=out_dir) as work:
            rtl = write_mutant(None, design, work)
            simulate = {"icarus": icarus_sim, "verilator": verilator_sim}[level]
            ok, why, trace = simulate(design, rtl, work)
            if not ok or trace is None:
                raise RuntimeError("the unmutated %s fails under %s: %s" % (design, level, why))
            REFERENCE[key] = trace
    return REFERENCE[key]


def judge(level, design, out_dir, result):
    """A simulation's verdict: its own checks, then its trace against the
    unmutated block's."""
    reference = reference_trace(level, design, out_dir)  # raises if the harness is broken
    passed, why, trace = result
    if not passed:
        return True, why
    if trace != reference:
        a, b = trace.splitlines(), reference.splitlines()
        i = next((k for k, (x, y) in enumerate(zip(a, b)) if x != y), min(len(a), len(b)))
        return True, "handshake or result differs from the unmutated block's in clock %d" % i
    return False, "every result right, every clock as the unmutated block's"


def read_trace(path):
    try:
        with open(path) as f:
            return f.read()
    except OSError:
        return None


def design_files(design, rtl):
    """The block's RTL files in the mutant's copy, and PROM1's 12/12 table."""
    m = blocks.load()
    return ([os.path.join(rtl, os.path.basename(f)) for f in blocks.sources(m, design)],
            blocks.prom_table(m, (12, 12)))


def icarus_sim(design, rtl, work):
    """(passed, why, trace) of the testbench under Icarus."""
    vec, expected = stimulus(work)
    files, table = design_files(design, rtl)
    vvp = os.path.join(work, "tb.vvp")
    rc, out = run(["iverilog", "-g2012", "-o", vvp, "-s", "tb_polardot",
                   "-Ptb_polardot.DESIGN=%d" % TB_DESIGN[design],
                   '-Ptb_polardot.PROM_FILE="%s"' % table, "-Ptb_polardot.MAX_N=%d" % VECTORS,
                   TB] + files, 120)
    if rc != 0:
        last = (out or "").strip().splitlines()[-1:] or [""]
        return False, "does not compile: " + last[0][:100], None
    results, trace = os.path.join(work, "icarus.txt"), os.path.join(work, "icarus.trace")
    rc, out = run(["vvp", "-n", vvp] + plusargs(vec, results, VECTORS, trace), TIMEOUT)
    killed, why = judge_tb(out, results, expected)
    return not killed, why, read_trace(trace)


def verilator_sim(design, rtl, work):
    """(passed, why, trace) of the testbench built by Verilator (every RTL
    file: it resolves the testbench's unused branches too)."""
    vec, expected = stimulus(work)
    files = sorted(os.path.join(rtl, f) for f in os.listdir(rtl) if f.endswith(".v"))
    table = design_files(design, rtl)[1]
    obj = os.path.join(work, "obj_dir")
    rc, out = run(["verilator", "--binary", "--timing", "-Wno-fatal", "-Wno-lint", "-Wno-style",
                   "--Mdir", obj, "--top-module", "tb_polardot", "-j", "1",
                   "-GDESIGN=%d" % TB_DESIGN[design], '-GPROM_FILE="%s"' % table,
                   "-GMAX_N=%d" % VECTORS, "-CFLAGS", "-O0", TB] + files, 300,
                  env=dict(os.environ, OBJCACHE=shutil.which("ccache") or ""))
    if rc != 0:
        return False, "does not build under Verilator", None
    results, trace = os.path.join(work, "verilator.txt"), os.path.join(work, "verilator.trace")
    rc, out = run([os.path.join(obj, "Vtb_polardot")] + plusargs(vec, results, VECTORS, trace),
                  TIMEOUT)
    killed, why = judge_tb(out, results, expected)
    return not killed, why, read_trace(trace)


def level_icarus(m, design, rtl, work):
    return judge("icarus", design, os.path.dirname(work), icarus_sim(design, rtl, work))


def level_lint(m, design, rtl, work):
    files, table = design_files(design, rtl)
    top = blocks.load()["blocks"][design]["top"]
    rc, out = run(["verilator", "--lint-only", "-Wall", LINT_VLT, "--top-module", top,
                   '-GPROM_FILE="%s"' % table] + files, 120)
    if rc != 0:
        first = [line for line in (out or "").splitlines() if line.startswith("%")][:1]
        return True, (first[0][:110] if first else "fails")
    return False, "clean"


def level_verilator(m, design, rtl, work):
    return judge("verilator", design, os.path.dirname(work), verilator_sim(design, rtl, work))


LEVEL_RUN = {"lint": level_lint, "icarus": level_icarus, "formal": level_formal,
             "verilator": level_verilator}


def harness_id():
    """16 hex digits over what decides a verdict: this script, the formal
    harness and its driver, the Icarus/Verilator testbench, the lint waivers
    and every RTL file.  A record of another harness is not reused."""
    h = hashlib.sha256()
    paths = [os.path.abspath(__file__), TB, LINT_VLT]
    paths += sorted(os.path.join(ROOT, "formal", f) for f in os.listdir(os.path.join(ROOT, "formal"))
                    if f.endswith((".py", ".sv", ".v")))
    paths += sorted(os.path.join(RTL, f) for f in os.listdir(RTL) if f.endswith(".v"))
    for path in paths:
        with open(path, "rb") as f:
            h.update(hashlib.sha256(f.read()).hexdigest().encode() + b"  " +
                     os.path.relpath(path, ROOT).encode() + b"\n")
    return h.hexdigest()[:16]


def run_mutant(args):
    """The levels in order, cheapest first, on each block that uses the
    file; the first kill ends it (with every_level, all of them run)."""
    m, out_dir, every_level, harness = args
    result = {k: v for k, v in m.items() if k != "new_line"}
    result["harness"] = harness
    result["levels"] = {}
    start = time.monotonic()
    for design in m["designs"]:
        for level in LEVELS:
            if not every_level and any(v["killed"] for v in result["levels"].values()):
                break
            with tempfile.TemporaryDirectory(dir=out_dir) as work:
                rtl = write_mutant(m, design, work)
                try:
                    killed, why = LEVEL_RUN[level](m, design, rtl, work)
                except (prove.ToolError, OSError) as e:
                    killed, why = False, "error: %s" % e
            entry = result["levels"].setdefault(level, {"killed": False, "by": []})
            if killed:
                entry["killed"] = True
                entry["by"].append("%s: %s" % (design, why))
    result["killed"] = any(v["killed"] for v in result["levels"].values())
    result["seconds"] = round(time.monotonic() - start, 1)
    return result


# ------------------------------------------------------------------ the table
def load_equivalent():
    if not os.path.exists(EQUIVALENT):
        return {}
    with open(EQUIVALENT, encoding="utf-8") as f:
        return {e["id"]: e for e in json.load(f)["equivalent"]}


def table(report):
    rows = report["mutants"]
    n = len(rows)
    lines = ["| test, in this order | mutants it ran on | killed | share of those |",
             "|---|---:|---:|---:|"]
    for level in LEVELS:
        ran = sum(1 for r in rows if level in r["levels"])
        k = sum(1 for r in rows if r["levels"].get(level, {}).get("killed"))
        lines.append("| %s | %d | %d | %.1f %% |" % (level, ran, k, 100.0 * k / max(ran, 1)))
    k = sum(1 for r in rows if r["killed"])
    eq = load_equivalent()
    survivors = [r for r in rows if not r["killed"]]
    explained = [r for r in survivors if r["id"] in eq]
    lines.append("| any | %d | %d | %.1f %% |" % (n, k, 100.0 * k / max(n, 1)))
    lines.append("")
    lines.append("By operator: " + ", ".join(
        "%s %d/%d" % (op, sum(1 for r in rows if r["op"] == op and r["killed"]),
                      sum(1 for r in rows if r["op"] == op))
        for op in ("arith", "const", "cond", "enable", "register", "reset")) + ".")
    lines.append("")
    lines.append("Survivors: %d, of which %d shown equivalent (formal/mutants_equivalent.json); "
                 "%d not explained. Of the mutants not equivalent, %d of %d (%.1f %%) are killed."
                 % (len(survivors), len(explained), len(survivors) - len(explained), k,
                    n - len(explained), 100.0 * k / max(n - len(explained), 1)))
    return "\n".join(lines) + "\n"


def survivors_text(report):
    eq = load_equivalent()
    rows = ["| survivor | edit | why no test can tell it |", "|---|---|---|"]
    for r in report["mutants"]:
        if not r["killed"]:
            why = eq.get(r["id"], {}).get("why", "**not explained**")
            rows.append("| `%s` | `%s` -> `%s` | %s |" % (r["id"], r["original"].replace("|", "\\|"),
                                                        r["mutated"].replace("|", "\\|"), why))
    return "\n".join(rows) + "\n"


RECORD = os.path.join(ROOT, "docs", "mutation.json")


def doc_text(record):
    """The generated block of docs/verification.md (scripts/docs.py renders
    it from docs/mutation.json)."""
    busy = sum(r["seconds"] for r in record["mutants"]) / 60
    return ("Last full run (`make mutate`, %s, %d mutants, %.0f minutes of mutant runs on 2 "
            "workers; Debian 12's Verilator 5.006, Icarus 11 and Yosys 0.23):\n\n"
            % (record["date"], len(record["mutants"]), busy) +
            table(record) + "\n" + survivors_text(record))


def write_doc(report):
    """Keeps the run in docs/mutation.json and refills the table of
    docs/verification.md from it (scripts/docs.py)."""
    import datetime
    record = {"date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d"),
              "vectors": report["vectors"],
              "mutants": [{k: r[k] for k in ("id", "file", "line", "op", "original", "mutated",
                                             "designs", "levels", "killed", "seconds")}
                          for r in report["mutants"]]}
    tmp = RECORD + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:  # one mutant a line
        f.write('{"date": %s, "vectors": %d, "mutants": [\n' % (json.dumps(record["date"]),
                                                                record["vectors"]))
        f.write(",\n".join(json.dumps(m, sort_keys=True) for m in record["mutants"]))
        f.write("\n]}\n")
    os.replace(tmp, RECORD)
    subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "docs.py"), "write",
                    "--only", "mutation-table"], check=True)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--only", help="mutant ids, comma-separated")
    ap.add_argument("--sample", action="store_true", help="the fixed sample of make test")
    ap.add_argument("--list", action="store_true", help="print the mutants and stop")
    ap.add_argument("--every-level", action="store_true",
                    help="run every level on every mutant (default: stop at the first kill)")
    ap.add_argument("--json", help="write every mutant's result here")
    ap.add_argument("--table", metavar="JSON", help="print the table from a --json file")
    ap.add_argument("--write-doc", action="store_true",
                    help="with a full run: write the table into docs/verification.md")
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "mutate"))
    args = ap.parse_args(argv)
    if args.table:
        with open(args.table) as f:
            sys.stdout.write(table(json.load(f)))
        return 0
    mutants = generate()
    if args.sample:
        mutants = sample(mutants)
    if args.only:
        wanted = set(args.only.split(","))
        mutants = [m for m in mutants if m["id"] in wanted]
    if args.list:
        for m in mutants:
            print("%s  %s  ->  %s  [%s]" % (m["id"], m["original"], m["mutated"],
                                           ",".join(m["designs"])))
        print("%d mutants" % len(mutants))
        return 0
    for tool in ("yosys", "yosys-abc", "iverilog", "vvp", "verilator"):
        if shutil.which(tool) is None:
            print("mutate: %s not found" % tool, file=sys.stderr)
            return 2
    os.makedirs(args.out, exist_ok=True)
    start = time.monotonic()
    # Each result is appended to results.jsonl as it ends; a run again skips
    # the mutants on record there (an id names the file, line and edit) that
    # the same harness judged (harness_id: the script, tests and RTL).
    log = os.path.join(args.out, "results.jsonl" if not args.sample else "sample.jsonl")
    harness = harness_id()
    done = {}
    if os.path.exists(log) and not args.sample:
        with open(log) as f:
            for line in f:
                try:
                    r = json.loads(line)
                except ValueError:
                    continue  # a line cut short by a kill
                if r.get("harness") == harness:
                    done[r["id"]] = r
    results = [done[m["id"]] for m in mutants if m["id"] in done]
    todo = [m for m in mutants if m["id"] not in done]
    if results:
        print("mutate: %d of %d mutants on record in %s, %d to run" % (
            len(results), len(mutants), log, len(todo)), flush=True)
    with open(log, "a") as logf, \
            concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        for r in pool.map(run_mutant, [(m, args.out, args.every_level, harness) for m in todo]):
            results.append(r)
            logf.write(json.dumps(r) + "\n")
            logf.flush()
            print("mutant %-40s %-8s %s (%.0f s)" % (
                r["id"], "killed" if r["killed"] else "SURVIVED",
                "; ".join("%s %s" % (lv, "x" if r["levels"][lv]["killed"] else "-")
                          for lv in LEVELS if lv in r["levels"]), r["seconds"]), flush=True)
    report = {"mutants": results, "wall_seconds": round(time.monotonic() - start, 1),
              "vectors": VECTORS}
    if args.json:
        with open(args.json, "w") as f:
            json.dump(report, f, indent=1)
            f.write("\n")
    eq = load_equivalent()
    unexplained = [r for r in results if not r["killed"] and r["id"] not in eq]
    sys.stdout.write(table(report))
    if args.write_doc and not args.sample and not args.only:
        write_doc(report)
    if args.sample:
        return 1 if any(not r["killed"] for r in results) else 0
    return 1 if unexplained else 0


if __name__ == "__main__":
    sys.exit(main())
