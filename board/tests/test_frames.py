# SPDX-License-Identifier: Apache-2.0
"""board/bitstream_sim.py: its own implementation of the UART frames of
docs/formats.md (checked against the examples written there), the stream it
plans, its $readmemh words, the .asc mutation and the netlist patch."""
import pytest

import bitstream
import bitstream_sim as bs


def test_crc7_check_value():
    assert bs.crc7(b"123456789") == 0x75  # CRC-7/MMC


def test_vector_frame_of_the_docs():
    # N = (0 deg, 90 deg), L = (45 deg, 180 deg): codes (0, 1024, 512, 2048), sequence 5
    assert bs.vector_frame(5, (0, 1024, 512, 2048)) == [0x85, 0, 0, 0, 0x02, 0x20, 0, 0x20, 0x7F]


def test_result_frame_of_the_docs():
    assert bs.result_frame(5, 0) == [0x85, 0x00, 0x00, 0x5F]


def test_result_frame_sign_extends():
    f = bs.result_frame(1, -4096)  # -1.0: 14 bits 0x3000, sign-extended to 14
    assert f[:3] == [0x81, 0x00, 0x60]
    assert bs.crc7(f[:3]) == f[3]


def test_every_byte_but_the_header_has_its_top_bit_clear():
    for f in (bs.vector_frame(63, (4095, 4095, 4095, 4095)), bs.result_frame(63, 4097),
              bs.notice_frame(63, 0, [16383] * 5), bs.query_frame(63)):
        assert f[0] & 0x80 and all(b < 0x80 for b in f[1:])


def test_status_reply():
    f = bs.notice_frame(2, 0, [0, 1, 0, 0, 200])
    assert len(f) == 13 and f[:2] == [0xC2, 0]
    assert f[2:12] == [0, 0, 1, 0, 0, 0, 0, 0, 200 & 0x7F, 200 >> 7]
    assert len(bs.notice_frame(2, 1)) == 3


def test_corrupt_changes_only_the_check_byte():
    f = bs.vector_frame(3, (1, 2, 3, 4))
    g = bs.corrupt(f)
    assert g[:-1] == f[:-1] and g[-1] != f[-1] and g[-1] < 0x80


def test_plan():
    vecs = [((i, 0, 0, 0), 100 + i) for i in range(4)]
    frames, results, notices = bs.plan(vecs)
    assert len(frames) == 4 + 3 and len(results) == 4 and len(notices) == 3
    assert [f[0] >> 6 for f in frames] == [2, 2, 3, 2, 2, 2, 3]
    assert notices[0] == bs.notice_frame(2, 0, [0] * 5)
    assert notices[1] == bs.notice_frame(3, 1)
    assert notices[2] == bs.notice_frame(6, 0, [0, 1, 0, 0, 0])
    assert results[2] == bs.result_frame(4, 102)  # sequence numbers skip the query and the bad frame


def test_plan_wraps_sequence_numbers():
    frames, results, _ = bs.plan([((0, 0, 0, 0), 0)] * 70, corrupt_after=100)
    assert results[64][0] == 0x80 and results[69][0] == 0x85


def test_hex_words():
    assert bs.hex_word([0x85, 0x00, 0x00, 0x5F], 4, False) == "8500005f"
    assert bs.hex_word([0xC1, 0x11], 10, True) == "02c11100000000000000"
    assert bs.hex_word([0xC1, 0x11], 10, True, barrier=True)[:2] == "82"


ASC = "\n".join([".device 8k", ".ramb_tile 8 1", "0000", ".ram_data 8 3", "0" * 64,
                 ".ram_data 8 11", "f" * 64] + ["0" * 64] * 15) + "\n"


def test_mutate_prom_flips_bit_0_of_word_0():
    text, where = bs.mutate_prom(ASC)
    assert where == ".ram_data 8 11"
    assert text.split("\n")[6] == "f" * 63 + "e"
    assert len(text) == len(ASC)


def test_mutate_prom_needs_the_table():
    with pytest.raises(bitstream.ToolError):
        bs.mutate_prom(ASC.replace("f" * 64, "0" * 64))


PAD = """SB_PLL40_PAD #(
  .DIVR(4'b0000)
) PLL_12_31 (
  .PACKAGEPIN(n171),
  .PLLOUTCORE(n172),
"""


def test_patch_pll_pad_connects_the_pad_to_clk():
    text, prim = bs.patch_pll(PAD)
    assert prim == "SB_PLL40_PAD"
    assert text.startswith('tb_pll_passthru #(\n  .PRIMITIVE("SB_PLL40_PAD"),')
    assert ".PACKAGEPIN(CLK)" in text and "n171" not in text


def test_patch_pll_core_keeps_its_reference():
    core = PAD.replace("PAD #", "CORE #").replace("PACKAGEPIN(n171)", "REFERENCECLK(CLK)")
    text, prim = bs.patch_pll(core)
    assert prim == "SB_PLL40_CORE" and ".REFERENCECLK(CLK)" in text


def test_parse_bench():
    text = ("tb_bitstream: MISMATCH result 0: ...\n"
            "tb_bitstream: FAIL vectors=10 results=10 notices=3 clocks=32955 mismatches=2 "
            "result_mismatches=2 rts_held=-1\n")
    r = bs.parse_bench(text)
    assert not r["passed"] and r["vectors"] == 10 and r["result_mismatches"] == 2
    assert bs.parse_bench("nothing")["passed"] is False
