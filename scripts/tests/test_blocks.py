# SPDX-License-Identifier: Apache-2.0
"""rtl/blocks.json, the one list of the blocks: every file it names exists,
every RTL file is in it, each block's top is defined in its files, and
every width set it supports has its PROM1 table."""
import glob
import os
import re

import pytest

import blocks

M = blocks.load()


def modules_defined(path):
    with open(path, encoding="utf-8") as f:
        return re.findall(r"^\s*module\s+(\w+)", f.read(), re.M)


@pytest.mark.parametrize("name", list(M["blocks"]))
def test_each_block_names_existing_files_and_defines_its_top(name):
    files = blocks.sources(M, name)
    assert all(os.path.isfile(f) for f in files), files
    defined = [mod for f in files for mod in modules_defined(f)]
    assert M["blocks"][name]["top"] in defined
    assert len(defined) == len(set(defined)), "a module defined twice in %s" % files


def test_every_rtl_file_is_in_the_manifest():
    # In a block's files, or in a fileset no block lists (the board's).
    listed = set(blocks.all_sources(M, relative=True))
    for name in M["filesets"]:
        listed |= set(blocks.fileset(M, name))
    on_disk = {os.path.basename(p) for p in glob.glob(os.path.join(blocks.RTL, "*.v"))}
    assert on_disk - listed == set()


@pytest.mark.parametrize("name", list(M["blocks"]))
def test_width_sets_are_supported_and_have_tables(name):
    b = M["blocks"][name]
    assert set(b.get("verilated", [])) <= set(b["width_sets"]) <= set(M["width_sets"])
    for w in b["width_sets"]:
        assert os.path.isfile(blocks.prom_table(M, w)), w


def test_the_bus_wrappers_are_not_in_the_cost_study():
    # synth/cost.sh reads `names --without bus`: formulas only.
    wrappers = [n for n, b in M["blocks"].items() if "bus" in b]
    assert wrappers == ["axis_pipe", "axis_fig2"]
    study = blocks.names(M, without="bus")
    assert not set(wrappers) & set(study)
    assert all("formula" in M["blocks"][n] for n in study)
    assert blocks.main(["names", "--without", "bus"]) == 0


def test_the_command_line_prints_one_item_a_line(capsys):
    assert blocks.main(["files", "fig2", "--relative"]) == 0
    out = capsys.readouterr().out.split()
    assert out[0] == "polardot_check.v" and out[-1] == "polardot_fig2.v"
    assert blocks.main(["params", "kim_seq"]) == 0
    assert capsys.readouterr().out.split() == ["FORMULA=2", "ONE_PROM=1"]


def test_an_unknown_block_is_an_error(capsys):
    assert blocks.main(["files", "no_such_block"]) == 2
    assert "no block 'no_such_block'" in capsys.readouterr().err


def test_the_sweep_runs_every_slicing_only_where_the_multiplier_is_sliced():
    m = blocks.load()
    assert blocks.sweep_blocks(m) == ["cart", "kim_pipe_a", "ikedo_pipe_a", "pts_pipe", "paper_pipe"]
    assert blocks.sliced(m, "kim_pipe_a", 1) == [1]  # STAGES 1: between the multipliers only
    assert blocks.sliced(m, "kim_pipe_a", 2) == [1, 2, 3, 4]
    assert blocks.sliced(m, "paper_pipe", 1) == [1, 2, 3, 4]
    try:
        blocks.sliced(m, "fig2", 1)
    except blocks.ManifestError:
        pass
    else:
        raise AssertionError("fig2 is not in the sweep")
