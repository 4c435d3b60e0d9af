# SPDX-License-Identifier: Apache-2.0
"""scripts/report.py: the committed docs/hardware.md read back, the README
summary made from it, and --check failing on a changed cell count."""
import csv
import os
import sys
from types import SimpleNamespace

import pytest

import report

HARDWARE = os.path.join(report.ROOT, "docs", "hardware.md")


def committed():
    with open(HARDWARE) as f:
        return f.read()


def test_parse_report_reads_every_cost_row_and_formula():
    by, acc = report.parse_report(committed())
    for cfg in ("kim_pipe", "kim_seq", "ikedo_pipe", "pts_pipe", "paper_pipe", "paper_fast", "fig2",
                "pipe", "cart"):
        assert cfg in by and by[cfg]["hx8k_lut4"].isdigit()
    for f in report.ORDER:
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


if __name__ == "__main__":
    sys.exit(pytest.main([__file__]))
