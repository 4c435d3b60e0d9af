#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The narrowest product of (2) and (3) within each error budget
(docs/accuracy.md, "Narrower products").

For Kim's (2) and corrected Ikedo's (3) the product cos aN cos aL is rounded
to COS_W + K fraction bits before it is multiplied again
(polardot-accuracy --product-keep K).  This script runs polardot-accuracy
for each formula exact and at K = COS_W, COS_W - 1, ... down, exhaustively
at 8/8 and on --random vectors at 12/12 (seed 1), and keeps the narrowest
K of the unbroken run from COS_W down whose worst error stays within
  budget A: the formula's exact worst error + 0.5 LSB, at each width set;
  budget B: 2.0 LSB, where the exact arithmetic reaches it (else null).
K is counted from COS_W, so one K means the same at both width sets.

  scripts/narrow.py --build BUILD [--random N] [--json docs/narrowing.json]
                    [--check docs/narrowing.json]

prints the record (JSON) and writes it to --json; scripts/docs.py renders
it into docs/accuracy.md (block narrow-table).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import tooljson  # noqa: E402  (scripts/tooljson.py: the tools' JSON)
from pages import write_atomic  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RECORD = os.path.join(ROOT, "docs", "narrowing.json")
FORMULAS = ("kim", "ikedo")
WIDTHS = {"8/8": (8, 8, "exhaustive"), "12/12": (12, 12, "random")}
BUDGET_A_MARGIN = 0.5  # LSB above the exact arithmetic's worst error
BUDGET_B = 2.0  # LSB
EPS = 1e-9


def sweep(build, formula, width, keep, random_n):
    """worst and rms (LSB) of one polardot-accuracy sweep: width "8/8"
    (exhaustive) or "12/12" (random_n vectors, seed 1); keep None = exact."""
    a, c, mode = WIDTHS[width]
    cmd = [os.path.join(build, "polardot-accuracy"), "--formula", formula, "--angle-w", str(a),
           "--cos-w", str(c)]
    cmd += ["--exhaustive"] if mode == "exhaustive" else ["--random", str(random_n), "--seed", "1"]
    if keep is not None:
        cmd += ["--product-keep", str(keep)]
    with tempfile.TemporaryDirectory(prefix="polardot-narrow-") as d:
        path = os.path.join(d, "out.json")
        subprocess.run(cmd + ["--json", path], check=True, capture_output=True, text=True)
        with open(path) as fh:
            doc = tooljson.accuracy_sweeps(fh.read(), "polardot-accuracy")
    s = doc[(formula, mode)]
    return {"worst": s["worst"], "rms": s["rms"], "vectors": s["vectors"], "at": s["at"]}


def narrowest(tried, limit_of):
    """The narrowest K of the unbroken run from the widest down whose worst
    error is within limit_of(width) at every width set; tried: [(K, {width:
    sweep})] from the widest K down.  None when even the widest fails."""
    best = None
    for keep, res in tried:
        if all(res[w]["worst"] <= limit_of(w) + EPS for w in WIDTHS):
            best = keep
        else:
            break
    return best


def search(build, random_n, sweep_fn=sweep):
    record = {"random_vectors": random_n, "seed": 1, "budget_a_margin": BUDGET_A_MARGIN,
              "budget_b": BUDGET_B, "formulas": {}}
    for f in FORMULAS:
        exact = {w: sweep_fn(build, f, w, None, random_n) for w in WIDTHS}
        limit_a = {w: exact[w]["worst"] + BUDGET_A_MARGIN for w in WIDTHS}
        b_reachable = all(exact[w]["worst"] <= BUDGET_B + EPS for w in WIDTHS)
        # the search goes down until the wider of the budgets in play breaks
        stop = {w: max(limit_a[w], BUDGET_B) if b_reachable else limit_a[w] for w in WIDTHS}
        tried = []
        top = min(c for _, c, _ in WIDTHS.values())  # K <= COS_W at every width set
        for keep in range(top, 1 - top, -1):  # down to 2 - COS_W
            res = {w: sweep_fn(build, f, w, keep, random_n) for w in WIDTHS}
            tried.append((keep, res))
            if any(res[w]["worst"] > stop[w] + EPS for w in WIDTHS):
                break
        a = narrowest(tried, lambda w: limit_a[w])
        b = narrowest(tried, lambda w: BUDGET_B) if b_reachable else None
        record["formulas"][f] = {
            "exact": exact, "limit_a": limit_a, "budget_a": a, "budget_b": b,
            "budget_b_reachable": b_reachable,
            "tried": [{"keep": k, "sweeps": r} for k, r in tried],
        }
    return record


EQUATION = {"kim": "(2)", "ikedo": "(3) corrected"}
# The second multiplier's other operand at COS_W = C: c (C + 1 bits) for
# (2), c - 1 (C + 2 bits) for (3).
OTHER_OPERAND = {"kim": 1, "ikedo": 2}


def product_bits(cos_w, keep):
    """Bits of the (rounded) product cos aN cos aL, signed: 2 C + 2 exact,
    C + K + 2 at K < C."""
    return 2 * cos_w + 2 if keep is None or keep >= cos_w else cos_w + keep + 2


def doc_text(record):
    """docs/accuracy.md's narrow-table block from the record."""
    rows = ["| formula | exact worst 8/8 / 12/12 | budget A | narrowest K | worst at K, 8/8 / 12/12 "
            "| rms at K, 12/12 (exact) | second multiplier at 12/12 | budget B (2.0 LSB) |",
            "|---|---|---|---:|---|---|---|---|"]
    for f, r in sorted(record["formulas"].items()):
        k = r["budget_a"]
        at = next((t["sweeps"] for t in r["tried"] if t["keep"] == k), None)
        other = 12 + OTHER_OPERAND[f]
        mult = "%d x %d bits (exact: %d x %d)" % (product_bits(12, k), other, product_bits(12, None),
                                                   other)
        worst = ("%.4f / %.4f" % (at["8/8"]["worst"], at["12/12"]["worst"])) if at else "-"
        rms = ("%.4f (%.4f)" % (at["12/12"]["rms"], r["exact"]["12/12"]["rms"])) if at else "-"
        b = ("K = %d" % r["budget_b"] if r["budget_b"] is not None else
             "unreachable: the exact arithmetic's worst is above it" if not r["budget_b_reachable"]
             else "not within the searched K")
        rows.append("| %s | %.4f / %.4f | %.4f / %.4f | %s | %s | %s | %s | %s |" % (
            EQUATION[f], r["exact"]["8/8"]["worst"], r["exact"]["12/12"]["worst"],
            r["limit_a"]["8/8"], r["limit_a"]["12/12"], "-" if k is None else k, worst, rms, mult, b))
    tried = "; ".join("%s: K = %s" % (EQUATION[f], ", ".join(str(t["keep"]) for t in r["tried"]))
                      for f, r in sorted(record["formulas"].items()))
    return ("\n".join(rows) + "\n\nSearched (`make narrow`, scripts/narrow.py; 8/8 exhaustive, "
            "12/12 on %s random vectors, seed %d): %s.\n" %
            (f"{record['random_vectors']:,}".replace(",", " "), record["seed"], tried))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", required=True)
    ap.add_argument("--random", type=int, default=10_000_000)
    ap.add_argument("--json", help="write the record here too (docs/narrowing.json)")
    ap.add_argument("--check", metavar="JSON",
                    help="run the search and exit 1 unless it gives this record (docs/narrowing.json)")
    a = ap.parse_args(argv)
    try:
        record = search(a.build, a.random)
    except (subprocess.CalledProcessError, tooljson.ToolOutputError, OSError) as e:
        print("narrow.py: %s" % e, file=sys.stderr)
        return 1
    text = json.dumps(record, indent=1, sort_keys=True) + "\n"
    if a.check:
        with open(a.check) as fh:
            if json.load(fh) != json.loads(text):
                print("narrow.py: the search gives another record than %s (make narrow)" % a.check,
                      file=sys.stderr)
                return 1
        print("narrow.py: %s is what the current models give" % a.check)
        return 0
    if a.json:
        write_atomic(a.json, text)
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
