#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The JSON documents the C++ tools write for the scripts (docs/formats.md,
"JSON for the scripts"), read and checked.

  bench_figures(text)   polardot-bench --json, polardot-bench-variant-* --json
  accuracy_sweeps(text) polardot-accuracy --json (after sweeps)
  formulas(text)        polardot-accuracy --list-formulas --json
  sim_summary(text)     polardot-sim --summary-json, polardot-sim-sc --summary-json

Each returns plain dicts shaped as the scripts keep them (bench_figures:
name -> {results, median, min, max, reps, passed, fingerprint}, the shape of
docs/performance.json).  A document that is not JSON, lacks a field, or holds
a field of the wrong type raises ToolOutputError naming the tool, the record
and the field, so that a changed tool fails the script loudly instead of
filling a page with wrong figures.
"""
import json
import math
import re


class ToolOutputError(ValueError):
    pass


def _load(text, what):
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as e:
        raise ToolOutputError("%s: not JSON (%s)" % (what, e)) from None
    if not isinstance(doc, dict):
        raise ToolOutputError("%s: expected a JSON object, got %s" % (what, type(doc).__name__))
    return doc


def _is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def _is_count(v):
    return isinstance(v, int) and not isinstance(v, bool) and v >= 0


CHECKS = {
    "number": (_is_number, "a finite number"),
    "count": (_is_count, "a whole number >= 0"),
    "string": (lambda v: isinstance(v, str), "a string"),
    "bool": (lambda v: isinstance(v, bool), "true or false"),
    "list": (lambda v: isinstance(v, list), "a list"),
    "object": (lambda v: isinstance(v, dict), "an object"),
    "hex16": (lambda v: isinstance(v, str) and re.fullmatch(r"[0-9a-f]{16}", v) is not None,
              "16 hex digits"),
}


def _field(record, key, kind, where):
    """record[key], checked to be of `kind` (a key of CHECKS)."""
    if not isinstance(record, dict):
        raise ToolOutputError("%s: expected an object, got %s" % (where, json.dumps(record)))
    if key not in record:
        raise ToolOutputError("%s: no '%s'" % (where, key))
    ok, wanted = CHECKS[kind]
    value = record[key]
    if not ok(value):
        raise ToolOutputError("%s: '%s' must be %s, got %s" % (where, key, wanted, json.dumps(value)))
    return value


def _tool(doc, what, *names):
    tool = _field(doc, "tool", "string", what)
    if tool not in names:
        raise ToolOutputError("%s: written by %s, expected %s" % (what, tool, " or ".join(names)))
    return tool


def bench_figures(text, what="polardot-bench --json"):
    """name -> {results, median, min, max, reps, passed, fingerprint}."""
    doc = _load(text, what)
    _tool(doc, what, "polardot-bench", "polardot-bench-variant")
    figures = {}
    for i, f in enumerate(_field(doc, "figures", "list", what)):
        where = "%s: figures[%d]" % (what, i)
        name = _field(f, "name", "string", where)
        where += " (%s)" % name
        if name in figures:
            raise ToolOutputError("%s: a second figure of that name" % where)
        fig = {"results": _field(f, "results", "count", where),
               "median": _field(f, "median", "number", where),
               "min": _field(f, "min", "number", where),
               "max": _field(f, "max", "number", where),
               "reps": _field(f, "reps", "count", where),
               "passed": _field(f, "passed", "bool", where),
               "fingerprint": _field(f, "fingerprint", "hex16", where)}
        if not fig["min"] <= fig["median"] <= fig["max"]:
            raise ToolOutputError("%s: median %r is not between min %r and max %r"
                                  % (where, fig["median"], fig["min"], fig["max"]))
        if fig["reps"] < 1:
            raise ToolOutputError("%s: no repetitions" % where)
        figures[name] = fig
    if not figures:
        raise ToolOutputError("%s: no figures" % what)
    return figures


def accuracy_sweeps(text, what="polardot-accuracy --json"):
    """(formula, mode) -> {vectors, worst, rms, at}, `at` as "aN,bN,aL,bL"."""
    doc = _load(text, what)
    _tool(doc, what, "polardot-accuracy")
    _field(doc, "angle_w", "count", what)
    _field(doc, "cos_w", "count", what)
    sweeps = {}
    for i, s in enumerate(_field(doc, "sweeps", "list", what)):
        where = "%s: sweeps[%d]" % (what, i)
        key = (_field(s, "formula", "string", where), _field(s, "mode", "string", where))
        at = _field(s, "at", "object", where)
        codes = [str(_field(at, k, "count", where + ": at"))
                 for k in ("alpha_n", "beta_n", "alpha_l", "beta_l")]
        sweeps[key] = {"vectors": _field(s, "vectors", "count", where),
                       "worst": _field(s, "worst", "number", where),
                       "rms": _field(s, "rms", "number", where),
                       "at": ",".join(codes)}
    return sweeps


def formulas(text, what="polardot-accuracy --list-formulas --json"):
    """The formulas in the library's order: name, equation, text, lookups,
    multipliers and paper_operations {mult, shift, incr, add, cos}."""
    doc = _load(text, what)
    _tool(doc, what, "polardot-accuracy")
    out = []
    for i, f in enumerate(_field(doc, "formulas", "list", what)):
        where = "%s: formulas[%d]" % (what, i)
        ops = _field(f, "paper_operations", "object", where)
        out.append({"name": _field(f, "name", "string", where),
                    "equation": _field(f, "equation", "string", where),
                    "text": _field(f, "text", "string", where),
                    "lookups": _field(f, "lookups", "count", where),
                    "multipliers": _field(f, "multipliers", "count", where),
                    "paper_operations": {k: _field(ops, k, "count", where + ": paper_operations")
                                         for k in ("mult", "shift", "incr", "add", "cos")}})
    if not out:
        raise ToolOutputError("%s: no formulas" % what)
    return out


def shade_summary(text, what="polardot-shade --summary-json"):
    """polardot-shade's figures: unit, pixels, differing_pixels, seconds,
    pixels_per_second, clocks_per_pixel, psnr_db, passed."""
    doc = _load(text, what)
    _tool(doc, what, "polardot-shade")
    return {"unit": _field(doc, "unit", "string", what),
            "pixels": _field(doc, "pixels", "count", what),
            "differing_pixels": _field(doc, "differing_pixels", "count", what),
            "clocks_per_pixel": _field(doc, "clocks_per_pixel", "number", what),
            "seconds": _field(doc, "seconds", "number", what),
            "pixels_per_second": _field(doc, "pixels_per_second", "number", what),
            "passed": _field(doc, "passed", "bool", what)}


def sim_summary(text, what="polardot-sim --summary-json"):
    """The summary's figures: results, seconds, results_per_second, passed,
    mismatches, clocks_per_result, design."""
    doc = _load(text, what)
    _tool(doc, what, "polardot-sim", "polardot-sim-sc")
    return {"design": _field(doc, "design", "string", what),
            "results": _field(doc, "results", "count", what),
            "mismatches": _field(doc, "mismatches", "count", what),
            "clocks_per_result": _field(doc, "clocks_per_result", "number", what),
            "seconds": _field(doc, "seconds", "number", what),
            "results_per_second": _field(doc, "results_per_second", "number", what),
            "passed": _field(doc, "passed", "bool", what)}
