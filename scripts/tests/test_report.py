# SPDX-License-Identifier: Apache-2.0
"""scripts/report.py: the committed docs/hardware.md read back, the README
summary made from it, --check failing on a changed cell count, the page
rendered from its data (docs/hardware.json) and its words following the
numbers, and polardot-accuracy's JSON read (recorded in scripts/tests/data/)."""
import copy
import csv
import json
import os
import sys
from types import SimpleNamespace

import pytest

import report

HARDWARE = os.path.join(report.ROOT, "docs", "hardware.md")
HARDWARE_JSON = os.path.join(report.ROOT, "docs", "hardware.json")
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")


def committed():
    with open(HARDWARE) as f:
        return f.read()


def test_parse_report_reads_every_cost_row_and_formula():
    by, acc = report.parse_report(committed())
    for cfg in ("kim_pipe", "kim_seq", "ikedo_pipe", "pts_pipe", "paper_pipe", "paper_fast", "fig2",
                "pipe", "cart"):
        assert cfg in by and by[cfg]["hx8k_lut4"].isdigit()
    for f in report.manifest_formulas():
        assert acc[(f, "random")]["worst"] >= 2.0
    assert acc[("paper", "exhaustive")]["vectors"] == 2 ** 24


def test_readme_summary_is_made_of_the_report_figures():
    by, acc = report.parse_report(committed())
    text = report.readme_summary(by, acc)
    paper = by["paper_pipe"]
    assert "| `polardot_polar` | (7) | %s | %s |" % (paper["hx8k_lut4"], paper["hx8k_ram40"]) in text
    by["paper_pipe"] = dict(paper, hx8k_lut4="999")
    assert "| `polardot_polar` | (7) | 999 |" in report.readme_summary(by, acc)


def test_no_spec_section_is_cited():
    with open(report.__file__) as f:
        assert "SPEC" not in f.read()


def write_cost(path, rows):
    cols = [k for k, _ in report.COST_COLUMNS]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, delimiter="\t", extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow(r)


def check_args(tmp_path, rows):
    cost = tmp_path / "cost"
    cost.mkdir()
    write_cost(cost / "cost.tsv", rows)
    png = tmp_path / "hardware.png"
    png.write_bytes(b"\0" * 4096)
    out = tmp_path / "hardware.md"
    out.write_text(committed())
    return SimpleNamespace(out=str(out), cost=str(cost), png=str(png), against=HARDWARE)


def test_check_passes_when_the_cell_counts_agree(tmp_path):
    by, _ = report.parse_report(committed())
    assert report.check(check_args(tmp_path, [by["pts_pipe"], by["kim_seq"]])) == 0


def test_check_fails_on_a_changed_lut_count(tmp_path, capsys):
    by, _ = report.parse_report(committed())
    row = dict(by["pts_pipe"], hx8k_lut4=str(int(by["pts_pipe"]["hx8k_lut4"]) + 4))
    assert report.check(check_args(tmp_path, [row])) == 1
    assert "pts_pipe: hx8k_lut4 is" in capsys.readouterr().err


def test_check_ignores_fmax(tmp_path):
    by, _ = report.parse_report(committed())
    row = dict(by["pts_pipe"], fmax_hx8k_mhz="-", mres_s_hx8k="-")  # --no-pnr
    assert report.check(check_args(tmp_path, [row])) == 0


def saved():
    with open(HARDWARE_JSON) as f:
        return json.load(f)


def test_the_committed_page_is_its_json_rendered():
    assert report.render_report(saved()) == committed()


def test_render_from_writes_the_page(tmp_path):
    out = tmp_path / "hardware.md"
    sys.argv = ["report.py", "--render-from", HARDWARE_JSON, "--out", str(out)]
    assert report.main() == 0
    assert out.read_text() == committed()


def with_cost(data, cfg, **cells):
    d = copy.deepcopy(data)
    for r in d["cost"]:
        if r["config"] == cfg:
            r.update({k: str(v) for k, v in cells.items()})
    return d


def bullets(data):
    return "\n".join(report.conclusions(data))


def test_the_verdicts_of_the_committed_run():
    text = bullets(saved())
    assert "**Where (7) wins: against (2) and (3).**" in text
    assert "holds, by 2.0 to 2.5 times in LUTs, not by the 22 of" in text
    assert "**Where it ties: (5).**" in text and "both in favour of (7)" in text
    assert "so (7) uses less logic and more memory" in text
    assert "the Cartesian form is the cheaper block" in text
    assert "for a third of the throughput" in text
    assert "(7) and (5) are the most accurate polar forms" in text
    assert "(paper_fast) meets the 100 MHz target" in text
    assert "the direction holds" in text


def test_wins_and_the_claim_follow_the_luts():
    d = with_cost(saved(), "kim_pipe", hx8k_lut4=700)
    text = bullets(d)
    assert "Where (7) wins" not in text and "(7) is not the cheapest" in text
    assert "does not hold" in text  # (2) now takes fewer LUTs than (7)
    d = with_cost(saved(), "ikedo_pipe", hx8k_lut4=1100)
    assert "holds only narrowly, by 1.2 to 2.5 times" in bullets(d)


def test_the_tie_follows_the_luts():
    d = with_cost(with_cost(saved(), "pts_pipe", hx8k_lut4=850), "pts_seq", hx8k_lut4=720)
    assert "both in favour of (5)" in bullets(d)
    d = with_cost(saved(), "pts_seq", hx8k_lut4=720)
    assert "in opposite directions" in bullets(d)
    d = with_cost(with_cost(saved(), "pts_pipe", hx8k_lut4=1000), "pts_seq", hx8k_lut4=900)
    text = bullets(d)
    assert "Where it ties" not in text and "**Against (5).**" in text
    assert "The paper's step from (5) to (7) saves logic here." in text


def test_cartesian_one_prom_fast_block_and_multiplier_follow_their_numbers():
    text = bullets(with_cost(saved(), "cart", up5k_lut4=400))
    assert "the Cartesian form is the dearer block" in text
    text = bullets(with_cost(saved(), "cart", hx8k_lut4=700))
    assert "so (7) uses more logic and more memory" in text
    text = bullets(with_cost(saved(), "fig2", mres_s_hx8k=31.0))
    assert "for a half of the throughput" in text
    assert "the pipelined blocks are the cheaper ones" in text
    text = bullets(with_cost(saved(), "paper_fast", fmax_hx8k_mhz=95.1))
    assert "(paper_fast) misses the 100 MHz target" in text
    d = saved()
    d["mult_vs_add"]["m12"]["gates"] = 40
    assert "the direction does not hold here" in bullets(d)


def test_accuracy_words_follow_the_sweeps():
    d = saved()
    for r in d["accuracy"]:
        if r["formula"] == "pts" and r["mode"] == "random":
            r["worst"] = 2.5
    text = bullets(d)
    assert "(7) is the most accurate polar form" in text
    assert "but their accuracy differs in this run" in text


def test_the_up5k_figure_is_the_range_of_the_table():
    assert "the polar blocks' nextpnr figure (38 to 45 MHz)" in committed()
    d = saved()
    for r in d["cost"]:
        if r["config"] != "cart":
            r["fmax_up5k_mhz"] = "42.10"
    assert "the polar blocks' nextpnr figure (about 42 MHz)" in report.render_report(d)


def fake_accuracy(monkeypatch, name):
    def run(cmd, **kw):
        with open(os.path.join(DATA, name)) as src, open(cmd[cmd.index("--json") + 1], "w") as out:
            out.write(src.read())
        return ""
    monkeypatch.setattr(report, "run", run)


def test_formulas_and_accuracy_come_from_polardot_accuracy_json(monkeypatch):
    fake_accuracy(monkeypatch, "formulas.json")
    fl = report.formulas("build")
    assert [f["equation"] for f in fl] == ["(1)", "(2)", "(3)", "(5)", "(7)"]
    fake_accuracy(monkeypatch, "accuracy-pts-8-8.json")
    rows, n = report.accuracy("build", True, ["pts"])
    assert n == 1000000
    assert rows[0] == {"formula": "pts", "mode": "exhaustive", "vectors": 2 ** 24, "worst": 2.0,
                       "rms": rows[0]["rms"], "at": "0,0,0,0"}


def test_a_malformed_accuracy_document_fails_the_report(monkeypatch, tmp_path):
    (tmp_path / "bad.json").write_text('{"tool": "polardot-accuracy", "angle_w": 8, "cos_w": 8, '
                                       '"sweeps": [{"formula": "pts", "mode": "random"}]}')
    monkeypatch.setattr(sys.modules[__name__], "DATA", str(tmp_path))
    fake_accuracy(monkeypatch, "bad.json")
    with pytest.raises(report.tooljson.ToolOutputError, match="no 'at'"):
        report.accuracy("build", True, ["pts"])


if __name__ == "__main__":
    sys.exit(pytest.main([__file__]))


def test_the_run_time_is_from_cost_sh_start_to_the_page():
    import datetime
    now = datetime.datetime(2026, 12, 15, 3, 41, 15, tzinfo=datetime.timezone.utc)
    assert report.run_minutes("date: 2026-12-15T03:34:45Z\nyosys: Yosys 0.23", now) == 6.5
    assert report.run_minutes("yosys: Yosys 0.23", now) is None


def test_the_readme_verdict_follows_the_figures():
    by, acc = report.parse_report(committed())
    lut = lambda b: {c: float(b[c]["hx8k_lut4"]) for c, _ in report.README_ROWS}  # noqa: E731
    up = lambda b: {c: float(b[c]["up5k_lut4"]) for c in ("cart", "paper_pipe")}  # noqa: E731
    assert "(7) wins against (2) and (3)" in report.summary_verdict(by, lut(by), up(by))
    by["pts_pipe"] = dict(by["pts_pipe"], hx8k_lut4=str(float(by["paper_pipe"]["hx8k_lut4"]) * 1.02))
    assert "ties with (5)" in report.summary_verdict(by, lut(by), up(by))
    by["kim_pipe"] = dict(by["kim_pipe"], hx8k_lut4="10")
    assert "does not beat both (2) and (3)" in report.summary_verdict(by, lut(by), up(by))
    by["cart"] = dict(by["cart"], up5k_lut4="9999")
    assert "keeps its lead over the Cartesian form" in report.summary_verdict(by, lut(by), up(by))


def test_the_toolchain_words_follow_both_runs():
    d = saved()
    assert d.get("cost_pypi"), "docs/hardware.json has no PyPI run"
    assert "holds under both" in report.toolchain_words(d)
    for r in d["cost_pypi"]:
        if r["config"] == "paper_pipe":
            r["hx8k_lut4"] = "5000"
    words = report.toolchain_words(d)
    assert "holds with Debian's tools only" in words and "with PyPI's" in words
    for r in d["cost_pypi"]:
        if r["config"] == "pipe":
            r["notes"] = "up5k:ice40_dsp-bug,keep-mul-out"
    assert "failed for no block with Debian's tools and pipe with PyPI's" in report.toolchain_words(d)


def test_the_goal_words_name_what_missed():
    d = saved()
    assert "**The Fmax goal is not met**" in report.goal_words(d)
    for devs in d["seed_spreads"].values():
        for s in devs.values():
            s["at_goal"] = s["seeds"]
    assert report.goal_words(d).startswith("**The Fmax goal is met**")


def _sweep_row(config, lut, fmax, cpr=1, ram=3, mac=0):
    return {"config": config, "clocks_per_result": str(cpr), "hx8k_lut4": str(lut),
            "hx8k_ram40": str(ram), "fmax_hx8k_mhz": str(fmax), "up5k_lut4": str(lut),
            "up5k_ram40": str(ram), "up5k_mac16": str(mac), "fmax_up5k_mhz": str(fmax / 2),
            "fmax_up5k_icetime_mhz": "-"}


def test_the_equal_effort_verdict_follows_the_numbers():
    # (7) at 100 MHz for 500 LUTs; (1) as cheap in LUTs but without block RAM,
    # (2), (3) dearer; (5) within 5 %: the words must say wins, ties and loses.
    rows = [_sweep_row("paper_pipe_s0m1", 520, 60), _sweep_row("paper_pipe_s2m4", 500, 100),
            _sweep_row("pts_pipe_s2m4", 510, 100), _sweep_row("kim_pipe_a_s3m2", 1000, 90, ram=5),
            _sweep_row("ikedo_pipe_a_s3m2", 800, 95, ram=4), _sweep_row("cart_s2m2", 700, 120, ram=0)]
    data = {"sweep_all": rows, "cost": [_sweep_row("paper_seq", 450, 100, cpr=3, ram=1)]}
    words = report.fair_words(data)
    hx = words[0]
    assert hx.startswith("**HX8K, Debian's tools")
    assert "At 90.0 million results per second" in hx  # Kim's best is the common rate
    assert "by LUT4 (7) is cheaper than (1) (1.40 times), (2) (2.00 times), (3) (1.60 times); and ties with (5) (1.02 times)" in hx
    assert "loses to (1)" in hx.split("by LUT + EBR + DSP", 1)[1]  # no block RAM: 700 < 500 + 3 x 240
    assert any("On the HX8K" in w and "does not hold" in w for w in words)
    assert words[-1].startswith("**The paper's 11998 against 540.**")
    # a formula with no point at all: no verdict is made up
    assert report.fair_words({"sweep_all": rows[:2], "cost": []}) is None
