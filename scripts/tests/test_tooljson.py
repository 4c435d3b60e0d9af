# SPDX-License-Identifier: Apache-2.0
"""scripts/tooljson.py on the tools' JSON recorded in scripts/tests/data/
(polardot-bench --vectors 300 --reps 2, polardot-accuracy at 8/8 and on 1000
random vectors, --list-formulas, polardot-sim --summary-json): read into
the scripts' shapes, and every malformed document refused with its field
named."""
import copy
import json
import os

import pytest

import tooljson

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")


def recorded(name):
    with open(os.path.join(DATA, name)) as f:
        return f.read()


def test_bench_figures_from_a_recorded_run():
    figs = tooljson.bench_figures(recorded("bench.json"))
    assert {"golden", "bare/pipe", "bare/seq", "bare4/pipe", "bare4/seq", "sweep/pipe",
            "check/seq", "vcd/pipe", "fst/seq", "threads1/bare/pipe",
            "threads2/sweep/pipe"} <= set(figs)
    g = figs["golden"]
    assert set(g) == {"results", "median", "min", "max", "reps", "passed", "fingerprint"}
    assert g["results"] == 300 and g["reps"] == 2 and g["passed"] is True
    assert g["min"] <= g["median"] <= g["max"]
    # Every untraced loop gives the golden model's stream, the traced ones another.
    assert figs["bare/seq"]["fingerprint"] == g["fingerprint"]
    assert figs["vcd/pipe"]["fingerprint"] == figs["fst/seq"]["fingerprint"] != g["fingerprint"]
    assert figs["threads2/bare/pipe"]["results"] == 600


def test_accuracy_sweeps_and_formulas_from_recorded_runs():
    pts = tooljson.accuracy_sweeps(recorded("accuracy-pts-8-8.json"))
    exh = pts[("pts", "exhaustive")]
    assert (exh["vectors"], exh["worst"], exh["at"]) == (2 ** 24, 2.0, "0,0,0,0")
    assert 0.43 < exh["rms"] < 0.44
    kim = tooljson.accuracy_sweeps(recorded("accuracy-kim-random.json"))
    assert kim[("kim", "random")]["vectors"] == 1000
    assert len(kim[("kim", "random")]["at"].split(",")) == 4
    fl = tooljson.formulas(recorded("formulas.json"))
    assert [f["name"] for f in fl] == ["cart", "kim", "ikedo", "pts", "paper"]
    paper = fl[-1]
    assert paper["equation"] == "(7)" and paper["text"] == "1/2 (G1 + G2) (C + 1) - G2"
    assert paper["paper_operations"] == {"mult": 1, "shift": 1, "incr": 1, "add": 5, "cos": 3}


def test_sim_summary_from_a_recorded_run():
    s = tooljson.sim_summary(recorded("sim-summary.json"))
    assert s["passed"] and s["results"] == 1000 and s["design"] == "pipe"
    assert s["results_per_second"] == pytest.approx(1000 / s["seconds"])


def bench_doc():
    return json.loads(recorded("bench.json"))


def broken(mutate):
    doc = bench_doc()
    mutate(doc)
    return json.dumps(doc)


@pytest.mark.parametrize("text, message", [
    ("bench golden results 300 median 1e8/s", "not JSON"),
    ("[1, 2]", "expected a JSON object"),
    (broken(lambda d: d.pop("figures")), "no 'figures'"),
    (broken(lambda d: d["figures"][0].pop("median")), r"figures\[0\] \(golden\): no 'median'"),
    (broken(lambda d: d["figures"][1].update(median=None)),
     r"figures\[1\] \(bare/pipe\): 'median' must be a finite number, got null"),
    (broken(lambda d: d["figures"][0].update(results=True)), "'results' must be a whole number"),
    (broken(lambda d: d["figures"][0].update(results=-3)), "'results' must be a whole number"),
    (broken(lambda d: d["figures"][0].update(passed="yes")), "'passed' must be true or false"),
    (broken(lambda d: d["figures"][0].update(fingerprint=12345)), "'fingerprint' must be 16 hex digits"),
    (broken(lambda d: d["figures"][0].update(median=1e12)), "is not between min"),
    (broken(lambda d: d["figures"].append(copy.deepcopy(d["figures"][0]))), "a second figure"),
    (broken(lambda d: d.update(figures=[])), "no figures"),
    (broken(lambda d: d.update(tool="polardot-sim")), "written by polardot-sim"),
])
def test_malformed_bench_json_is_refused_naming_the_field(text, message):
    with pytest.raises(tooljson.ToolOutputError, match=message):
        tooljson.bench_figures(text)


def test_malformed_accuracy_formulas_and_summary_are_refused():
    acc = json.loads(recorded("accuracy-pts-8-8.json"))
    acc["sweeps"][0]["at"].pop("beta_l")
    with pytest.raises(tooljson.ToolOutputError, match=r"sweeps\[0\]: at: no 'beta_l'"):
        tooljson.accuracy_sweeps(json.dumps(acc))
    acc = json.loads(recorded("accuracy-pts-8-8.json"))
    acc["sweeps"][0]["worst"] = "2.0"
    with pytest.raises(tooljson.ToolOutputError, match="'worst' must be a finite number"):
        tooljson.accuracy_sweeps(json.dumps(acc))
    fl = json.loads(recorded("formulas.json"))
    fl["formulas"][2]["paper_operations"].pop("incr")
    with pytest.raises(tooljson.ToolOutputError, match=r"formulas\[2\]: paper_operations: no 'incr'"):
        tooljson.formulas(json.dumps(fl))
    with pytest.raises(tooljson.ToolOutputError, match="no formulas"):
        tooljson.formulas(json.dumps({"tool": "polardot-accuracy", "formulas": []}))
    s = json.loads(recorded("sim-summary.json"))
    s["results_per_second"] = None
    with pytest.raises(tooljson.ToolOutputError, match="'results_per_second' must be a finite number"):
        tooljson.sim_summary(json.dumps(s))
    with pytest.raises(tooljson.ToolOutputError, match="not JSON"):
        tooljson.sim_summary(recorded("sim-summary.json")[:-20])
