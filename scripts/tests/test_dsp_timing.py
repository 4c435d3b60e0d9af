# SPDX-License-Identifier: Apache-2.0
"""scripts/dsp_timing.py: icetime's choice of DSP model restated from its
rules, the bits cleared in the copy (and only those), and its report read.
The whole tool on a placed design is CTest report.dsp_timing_probe."""
import pytest

import dsp_timing

# A two-tile chip database and .asc: a DSP at (0, 5) whose configuration
# bits sit in tile (0, 5) (output selects) and (0, 6) (adder selects).
CHIPDB = """.dsp0_tile_bits 4 2
IpConfig.CBIT_0 B0[0]
IpConfig.CBIT_1 B0[1]
IpConfig.CBIT_2 B0[2]
IpConfig.CBIT_3 B0[3]
IpConfig.CBIT_4 B1[0]
IpConfig.CBIT_5 B1[1]
IpConfig.CBIT_6 B1[2]
IpConfig.CBIT_7 B1[3]

.extra_cell 0 5 0 MAC16
MODE_8x8 0 5 CBIT_0
A_REG 0 5 CBIT_1
BOTOUTPUT_SELECT_0 0 5 CBIT_2
BOTOUTPUT_SELECT_1 0 5 CBIT_3
TOPOUTPUT_SELECT_0 0 5 CBIT_4
TOPOUTPUT_SELECT_1 0 5 CBIT_5
TOPADDSUB_CARRYSELECT_0 0 5 CBIT_6
TOPADDSUB_CARRYSELECT_1 0 5 CBIT_7
BOTADDSUB_UPPERINPUT 0 6 CBIT_0
BOTADDSUB_LOWERINPUT_0 0 6 CBIT_1
BOTADDSUB_LOWERINPUT_1 0 6 CBIT_2
TOPADDSUB_UPPERINPUT 0 6 CBIT_3
TOPADDSUB_LOWERINPUT_0 0 6 CBIT_4
TOPADDSUB_LOWERINPUT_1 0 6 CBIT_5
"""


def asc(tile5, tile6):
    """tile5, tile6: the two rows of each tile, as '0101' strings."""
    return ".comment test\n.dsp0_tile 0 5\n%s\n%s\n.dsp0_tile 0 6\n%s\n%s\n" % (tile5 + tile6)


# Yosys's plain 16x16 multiply: output selects 3 (bits 2, 3 of row 0 and
# 0, 1 of row 1 in tile 5), upper input 1 and lower input 2 set (tile 6).
PLAIN_MUL = asc(("0011", "1100"), ("1010", "0110"))


def bits_of(text):
    return [ln for ln in text.splitlines() if set(ln) <= {"0", "1"} and ln]


def test_the_plain_multiply_loses_its_adder_selects_and_nothing_else():
    patched, in_use, changed, models = dsp_timing.patch(PLAIN_MUL, CHIPDB)
    assert (in_use, changed) == (1, 1)
    assert models == ["SB_MAC16_MUL_U_16X16_BYPASS"]
    # tile 6, row 1, bit 2 is no adder select (CBIT_6 of that tile): it stays
    assert bits_of(patched) == ["0011", "1100", "0000", "0010"]


def test_a_used_adder_is_left_alone_and_named_untimed():
    # bottom output select 0 (the adder's output): a multiply-add
    text = asc(("0000", "1100"), ("1010", "0110"))
    patched, in_use, changed, models = dsp_timing.patch(text, CHIPDB)
    assert (in_use, changed) == (1, 0)
    assert bits_of(patched) == bits_of(text)
    assert models == ["SB_MAC16_MAS_U_16X16_BYPASS"]
    assert models[0] not in dsp_timing.TIMED_MODELS


def test_an_unused_dsp_is_not_counted():
    _, in_use, changed, models = dsp_timing.patch(asc(("0000", "0000"), ("0000", "0000")), CHIPDB)
    assert (in_use, changed, models) == (0, 0, [])


@pytest.mark.parametrize("bits, model", [
    ({"BOTOUTPUT_SELECT_0": 1, "BOTOUTPUT_SELECT_1": 1}, "SB_MAC16_MUL_U_16X16_BYPASS"),
    ({"BOTOUTPUT_SELECT_0": 1, "BOTOUTPUT_SELECT_1": 1, "A_REG": 1}, "SB_MAC16_MUL_U_16X16_ALL_PIPELINE"),
    ({"MODE_8x8": 1, "BOTOUTPUT_SELECT_1": 1}, "SB_MAC16_MUL_U_8X8_BYPASS"),
    ({"BOTOUTPUT_SELECT_0": 1, "BOTADDSUB_LOWERINPUT_1": 1}, "SB_MAC16_MAC_U_16X16_BYPASS"),
    ({"BOTADDSUB_UPPERINPUT": 1, "BOTADDSUB_LOWERINPUT_1": 1}, "SB_MAC16_MAS_U_16X16_BYPASS"),
    ({"MODE_8x8": 1, "BOTADDSUB_UPPERINPUT": 1, "TOPADDSUB_CARRYSELECT_1": 1},
     "SB_MAC16_ADS_U_32P32_BYPASS"),
])
def test_the_model_is_the_one_icetime_picks(bits, model):
    assert dsp_timing.icetime_model(lambda name: bool(bits.get(name))) == model


def test_the_report_is_read_with_the_dsp_models_on_its_path():
    report = """Report for critical path:
        lc40_24_9_5 (LogicCell40) [clk] -> lcout: 1.491 ns
        MAC16_25_10_0 (SB_MAC16_MUL_U_16X16_BYPASS) B[9] -> O[31]: 8.696 ns
    17.007 ns net_80077 (p[31])

Total number of logic levels: 1
Total path delay: 17.01 ns (58.80 MHz)
"""
    got = dsp_timing.parse_report(report)
    assert got == {"fmax_mhz": 58.8, "path_ns": 17.01, "through_mac16": True,
                   "mac16_models": ["SB_MAC16_MUL_U_16X16_BYPASS"]}
    with pytest.raises(dsp_timing.TimingError):
        dsp_timing.parse_report("no path here")
