# SPDX-License-Identifier: Apache-2.0
"""board/bitstream.py reads the tools' text: icepll, Yosys's stat,
nextpnr-ice40's log and icetime's report, here on outputs captured from
Debian's tools (board/tests/data/*.log)."""
import os

import pytest

import bitstream

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")


def data(name):
    with open(os.path.join(DATA, name), encoding="utf-8") as f:
        return f.read()


def test_icepll_core_48():
    pll = bitstream.parse_icepll(data("icepll-48.log"))
    assert (pll["divr"], pll["divf"], pll["divq"], pll["filter_range"]) == (0, 63, 4, 1)
    assert pll["achieved_mhz"] == 48.0 and pll["exact_mhz"] == 48.0


def test_icepll_reports_the_achieved_not_the_requested_frequency():
    pll = bitstream.parse_icepll(data("icepll-80-pad.log"))
    assert (pll["divr"], pll["divf"], pll["divq"]) == (0, 52, 3)
    assert pll["achieved_mhz"] == 79.5
    assert pll["exact_mhz"] == pytest.approx(12.0 * 53 / 8)


def test_icepll_divisors_must_agree_with_the_frequency():
    text = data("icepll-48.log").replace("DIVF: 63", "DIVF: 62")
    with pytest.raises(bitstream.ToolError, match="divisors give"):
        bitstream.parse_icepll(text)


def test_icepll_without_output_is_an_error():
    with pytest.raises(bitstream.ToolError):
        bitstream.parse_icepll("Error: PLL output frequency 12.000 MHz is outside range\n")


def test_pll_formula():
    assert bitstream.pll_output_mhz(12, 0, 63, 4) == 48.0
    assert bitstream.pll_output_mhz(12, 0, 79, 5) == 30.0


def test_baud_divisor():
    assert bitstream.baud_divisor(48_000_000, 3_000_000) == (16, 0.0)
    # rounded half up, like rtl/polardot_board.v's (CLK_HZ + BAUD / 2) / BAUD
    div, err = bitstream.baud_divisor(79_500_000, 3_000_000)
    assert div == 27 and err == pytest.approx(1 - 79.5 / 81)
    assert bitstream.baud_divisor(80_000_000, 3_000_000)[1] < bitstream.BAUD_TOLERANCE  # 27: 1.2 %
    assert bitstream.baud_divisor(52_500_000, 3_000_000)[1] > bitstream.BAUD_TOLERANCE  # 18: 2.8 %


def test_yosys_stat():
    cells = bitstream.parse_yosys_stat(data("hx8k.yosys-stat.log"))
    res = bitstream.yosys_resources(cells)
    assert res == {"SB_LUT4": 1956, "SB_CARRY": 215, "flip_flops": 950 + 444 + 9 + 14 + 6,
                   "SB_RAM40_4K": 3, "SB_MAC16": 0, "SB_PLL40": 1}


def test_yosys_stat_newer_layout():
    text = "   Number of cells:   12\n     894   SB_LUT4\n      10 SB_DFFE\n       2   SB_MAC16\n"
    res = bitstream.yosys_resources(bitstream.parse_yosys_stat(text))
    assert (res["SB_LUT4"], res["flip_flops"], res["SB_MAC16"]) == (894, 10, 2)


def test_nextpnr_fmax_is_the_last_report_after_routing():
    clocks = bitstream.parse_nextpnr_fmax(data("hx8k-48mhz.nextpnr.log"))
    assert clocks == {"clk_$glb_clk": {"fmax_mhz": 64.78, "constraint_mhz": 48.0, "pass": True}}
    assert bitstream.pll_clock(clocks, 48.0)["fmax_mhz"] == 64.78
    assert bitstream.pll_clock(clocks, 60.0) is None


def test_nextpnr_failing_run_keeps_its_figure():
    clocks = bitstream.parse_nextpnr_fmax(data("fail-150mhz.nextpnr.log"))
    assert clocks["clk"] == {"fmax_mhz": 108.87, "constraint_mhz": 150.0, "pass": False}


def test_nextpnr_utilisation():
    util = bitstream.parse_nextpnr_utilisation(data("hx8k-48mhz.nextpnr.log"))
    assert util["ICESTORM_LC"] == {"used": 3077, "available": 7680}
    assert util["ICESTORM_RAM"] == {"used": 3, "available": 32}
    assert util["SB_IO"] == {"used": 13, "available": 256}
    assert util["ICESTORM_PLL"] == {"used": 1, "available": 2}


def test_icetime():
    t = bitstream.parse_icetime(data("hx8k-48mhz.icetime.log"))
    assert t["path_ns"] == 15.34 and t["fmax_mhz"] == 65.19
    assert t["constraint_mhz"] == 48.0 and t["pass"] is True
    assert t["logic_levels"] == 30


def test_icetime_without_a_path_is_an_error():
    with pytest.raises(bitstream.ToolError):
        bitstream.parse_icetime("// Reading input .asc file..\n")


def test_timing_verdict():
    pnr = {"clocks": {"clk": {"fmax_mhz": 64.78, "constraint_mhz": 63.0, "pass": True}},
           "routed": True, "exit": 0}
    assert bitstream.timing_verdict(63.0, pnr, {"fmax_mhz": 65.2}) == []
    assert "icetime Fmax 62.00" in bitstream.timing_verdict(63.0, pnr, {"fmax_mhz": 62.0})[0]
    slow = {"clocks": {"clk": {"fmax_mhz": 60.0, "constraint_mhz": 63.0, "pass": False}},
            "routed": False, "exit": 1}
    problems = bitstream.timing_verdict(63.0, slow, None)
    assert any("nextpnr Fmax 60.00" in p for p in problems)
    assert any("icetime did not run" in p for p in problems)


def test_sweep_points_are_multiples_of_the_baud_rate():
    assert bitstream.sweep_points(80, 60, 3, 3_000_000) == [78, 75, 72, 69, 66, 63, 60]
    assert bitstream.sweep_points(30, 18, 6, 3_000_000) == [30, 24, 18]


def test_boards_file_names_existing_pins_files():
    boards = bitstream.load_boards()
    for name in ("icebreaker", "hx8k"):
        cfg = bitstream.board_config(name)
        assert os.path.isfile(cfg["pcf"])
        assert cfg["files"][0].endswith(cfg["top"] + ".v")
        assert boards[name]["baud"] == 3_000_000
        assert cfg["pll"] in ("pad", "core")


def test_pcf_files_are_plain_set_io():
    for name in ("icebreaker", "hx8k", "icebreaker-dvi"):
        with open(bitstream.board_config(name)["pcf"], encoding="utf-8") as f:
            for line in f:
                line = line.split("#")[0].split()
                if line:
                    assert line[0] == "set_io" and len(line) == 3, line


def test_resource_table():
    s = {"board": "hx8k", "device": "hx8k", "package": "ct256", "design": 0, "dsp": False,
         "baud": 3000000, "clks_per_bit": 19, "baud_error": 0.0,
         "pll": {"exact_mhz": 57.0, "primitive": "SB_PLL40_CORE", "divr": 0, "divf": 75, "divq": 4,
                 "filter_range": 1},
         "resources": {"yosys": bitstream.yosys_resources(
                           bitstream.parse_yosys_stat(data("hx8k.yosys-stat.log"))),
                       "nextpnr": bitstream.parse_nextpnr_utilisation(data("hx8k-48mhz.nextpnr.log"))},
         "timing": {"nextpnr": {"fmax_mhz": 64.84}, "icetime": {"fmax_mhz": 65.73, "path_ns": 15.21,
                                                               "logic_levels": 32}}}
    table = bitstream.resource_table(s).splitlines()
    assert "| logic cells (ICESTORM_LC) | 3077 / 7680 (40 %) |" in table
    assert "| LUT4 (SB_LUT4) | 1956 |" in table
    assert "| DSP (SB_MAC16) | - (none on the device) |" in table
    assert any(r.startswith("| Fmax, icetime | 65.73 MHz") for r in table)


def test_video_board_config():
    """icebreaker-dvi: a video board, its top first, the video fileset's
    files and the tables of rtl/blocks.json's video section."""
    cfg = bitstream.board_config("icebreaker-dvi")
    assert bitstream.is_video(cfg) and cfg["dsp"] and cfg["device"] == "up5k"
    assert os.path.isfile(cfg["pcf"])
    assert cfg["files"][0].endswith(cfg["top"] + ".v")
    names = [os.path.basename(f) for f in cfg["files"]]
    assert "polardot_video_board.v" in names and "polardot_por.v" in names
    assert len(names) == len(set(names))
    assert sorted(cfg["tables"]) == ["ASIN_FILE", "BUMP_FILE", "LINE_FILE", "PROM_FILE", "SPEC_FILE"]
    assert all(os.path.isabs(p) for p in cfg["tables"].values())
    moved = bitstream.video_tables("/tmp/tables")
    assert moved["LINE_FILE"] == "/tmp/tables/polardot_video_line_r200.hex"
    summary = bitstream.new_summary(cfg, {"exact_mhz": 25.125}, 1)
    assert summary["baud"] is None and summary["baud_error"] is None and summary["design"] is None


def test_video_board_yosys_script_maps_only_the_selection_to_dsps():
    cfg = bitstream.board_config("icebreaker-dvi")
    pll = {"divr": 0, "divf": 66, "divq": 5, "filter_range": 1}
    coarse = ["wreduce t:$mul", "techmap -map +/mul2dsp.v -map +/ice40/dsp_map.v -D DSP_NAME=$__MUL16X16",
              "alumacc"]
    script = bitstream.yosys_script(cfg, pll, 25125000, "o.json", "o.stat", coarse, "t:$mul r:A_WIDTH=8 %i")
    lines = script.splitlines()
    assert "synth_ice40 -dsp -top polardot_icebreaker_dvi -run begin:coarse" in lines
    assert any(ln.startswith("techmap -map +/mul2dsp.v") and ln.endswith("t:$mul r:A_WIDTH=8 %i")
               for ln in lines)
    assert not any("ice40_dsp" in ln for ln in lines)
    assert "-set LINE_FILE" in script and "-set PLL_DIVF 66" in script and "CLK_HZ" not in script
    # No selection: no product goes to a DSP.
    bare = bitstream.yosys_script(cfg, pll, 25125000, "o.json", "o.stat", coarse, "")
    assert "mul2dsp" not in bare
    inv = bitstream.inventory_script(cfg, pll, 25125000, coarse, "o.il").splitlines()
    assert inv[-1] == "tee -q -o o.il dump t:$mul" and "alumacc" not in inv


def test_timing_verdict_with_the_dsp_timed_figure():
    pnr = {"clocks": {"clk": {"fmax_mhz": 37.6, "constraint_mhz": 25.12, "pass": True}},
           "routed": True, "exit": 0}
    good = {"dsp_timed": {"fmax_mhz": 36.3}, "untimed": []}
    assert bitstream.timing_verdict(25.125, pnr, {"fmax_mhz": 36.3}, good) == []
    slow = {"dsp_timed": {"fmax_mhz": 24.0}, "untimed": ["SB_MAC16_MAS_U_16X16_BYPASS"]}
    problems = bitstream.timing_verdict(25.125, pnr, {"fmax_mhz": 36.3}, slow)
    assert any("DSP-timed Fmax 24.00" in p for p in problems)
    assert any("no timing data" in p for p in problems)
    assert any("no DSP-timed figure" in p for p in bitstream.timing_verdict(25.125, pnr, {"fmax_mhz": 36.3}, {}))
