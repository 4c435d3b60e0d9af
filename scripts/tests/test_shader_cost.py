# SPDX-License-Identifier: Apache-2.0
"""scripts/shader_cost.py without the tools: Yosys's stat (0.23 and 0.70),
nextpnr's Fmax and critical path (0.4 and 0.11), icetime's path, the coarse
script without ice40_dsp, the spreads and goals, the verdict and its words
following the numbers, and the block docs.py checks."""
import copy
import json
import os

import pytest

import docs
import shader_cost as sc

STAT_023 = """
=== $paramod$7ef0\\polardot_shader ===

   Number of wires:               1699
   Number of cells:               5467
     SB_CARRY                      600
     SB_DFFE                       730
     SB_DFFER                      392
     SB_LUT4                      3669
     SB_MAC16                        2
     SB_RAM40_4K                    26

=== shader_harness ===

   Number of wires:                 16
   Number of cells:                178
     $paramod$7ef0\\polardot_shader      1
     SB_DFF                        153
     SB_LUT4                        24

=== design hierarchy ===

   shader_harness                    1
     SB_LUT4                      3693
"""

STAT_070 = """
=== $paramod$7d98\\polardot_shader ===

        +----------Local Count, excluding submodules.
        |
     3117 wires
     5339 cells
       83   $scopeinfo
      588   SB_CARRY
      730   SB_DFFE
       19   SB_DFFESR
     3470   SB_LUT4
       26   SB_RAM40_4K
        1   SB_SPRAM256KA

=== shader_harness ===

       34 wires
      177 cells
      153   SB_DFF
       24   SB_LUT4
        1 submodules
        1   $paramod$7d98\\polardot_shader

=== design hierarchy ===

     5516 shader_harness
"""

# nextpnr-ice40 0.4's critical path report (shortened)
PNR_04 = """Info: Max frequency for clock 'clk_i$SB_IO_IN_$glb_clk': 79.59 MHz (FAIL at 100.00 MHz)

Info: Critical path report for clock 'clk_i$SB_IO_IN_$glb_clk' (posedge -> posedge):
Info: curr total
Info:  0.5  0.5  Source u_shader.lum_q_SB_DFFE_Q_17_D_SB_LUT4_O_I2_SB_LUT4_I2_O_SB_LUT4_I2_LC.O
Info:  2.0  2.6    Net u_shader.col_b_q_SB_DFFE_Q_D_SB_LUT4_O_I0[2] budget 0.082000 ns (1,1) -> (19,1)
Info:                Sink u_shader.col_g_q_SB_DFFE_Q_D_SB_LUT4_O_I2_LC.I0
Info:                Defined in:
Info:                  synth/shader_harness.v:83.5-113.4
Info:                  /work/main/rtl/polardot_shader.v:427.16-427.21
Info:  0.4  3.0  Source u_shader.col_g_q_SB_DFFE_Q_D_SB_LUT4_O_I2_LC.O
Info:  0.6  3.6    Net u_shader.col_g_q_SB_DFFE_Q_D_SB_LUT4_O_I3[2] budget 0.082000 ns (19,1) -> (19,1)
Info:                Sink u_shader.col_g_q_SB_DFFE_Q_D_SB_LUT4_O_LC.I3
Info:                Defined in:
Info:                  /usr/bin/../share/yosys/ice40/cells_map.v:6.21-6.22
Info:  0.3 12.0  Setup u_shader.col_g_q_SB_DFFE_Q_D_SB_LUT4_O_LC.I3
Info: 5.7 ns logic, 6.3 ns routing

Info: Critical path report for cross-domain path '<async>' -> 'posedge clk_i$SB_IO_IN_$glb_clk':
Info: curr total
Info:  0.0  0.0  Source rst_ni$sb_io.D_IN_0

Warning: Max frequency for clock 'clk_i$SB_IO_IN_$glb_clk': 83.39 MHz (FAIL at 100.00 MHz)
"""

# nextpnr-ice40 0.11's (shortened): a block RAM read into a multiplier
PNR_011 = """Info: Critical path report for clock 'clk_i$SB_IO_IN_$glb_clk' (posedge -> posedge):
Info:       type curr  total name
Info:   clk-to-q  2.15  2.15 Source u_shader.u_spec.mem.0.1_RAM.RDATA_11
Info:    routing  1.90  4.05 Net u_shader.spec[3] (25,23) -> (14,25)
Info:                          Sink u_shader.lit_q_SB_LUT4_I2_LC.I3
Info:                          Defined in:
Info:                               rtl/polardot_shader.v:398.14-398.18
Info:      logic  0.31  4.36 Source u_shader.lit_q_SB_LUT4_I2_LC.O
Info:    routing  0.59  4.95 Net u_shader.lit_q_SB_LUT4_I2_O[3] (14,25) -> (13,24)
Info:                          Sink u_shader.sp_q_SB_DFFE_Q_D_SB_LUT4_O_LC.I3
Info:                          Defined in:
Info:                               /share/ice40/arith_map.v:62.5-70.4
Info:      setup  0.34  12.55 Source u_shader.sp_q_SB_DFFE_Q_D_SB_LUT4_O_LC.I3
Info: 6.08 ns logic, 6.47 ns routing

Warning: Max frequency for clock 'clk_i$SB_IO_IN_$glb_clk': 79.66 MHz (FAIL at 100.00 MHz)
"""

ICETIME = """Report for critical path:
-------------------------

        lc40_4_9_7 (LogicCell40) [clk] -> lcout: 1.491 ns
     1.491 ns net_16092 (u_shader.col_b_q_SB_DFFE_Q_D_SB_LUT4_O_I0[0])
        odrv_4_9_16092_16225 (Odrv4) I -> O: 0.649 ns
     6.881 ns net_37420 (u_shader.col_r_q_SB_DFFE_Q_D_SB_LUT4_O_I2[2])
    22.616 ns t1143
     9.848 ns net_37415 (u_shader.col_r_q_SB_DFFE_Q_D_SB_LUT4_O_I2_SB_LUT4_O_22_I1[3])

Total number of logic levels: 27
Total path delay: 30.54 ns (32.75 MHz)
"""

HELP_070 = """
    begin:
        read_verilog -D ICE40_HX -lib -specify +/ice40/cells_sim.v

    coarse:
        opt_expr
        memory_dff [-no-rw-check]
        alumacc -macc-only                (if -dsp)
        wreduce t:$mul
        techmap -map +/mul2dsp.v -map +/ice40/dsp_map.v -D DSP_A_MAXWIDTH=16 -D DSP_NAME=$__MUL16X16    (if -dsp)
        ice40_dsp                         (if -dsp)
        chtype -set $mul t:$__soft_mul    (if -dsp)
        memory -nomap [-no-rw-check]

    map_ram:
        memory_libmap -lib +/ice40/brams.txt
"""


def test_stat_of_either_yosys():
    s = sc.parse_stat(STAT_023)
    assert sc.resources(s["block"]) == {"lut4": 3669, "carry": 600, "ff": 1122, "ebr": 26, "dsp": 2,
                                         "spram": 0, "other": []}
    assert sc.resources(s["harness"])["ff"] == 153 and s["harness"]["SB_LUT4"] == 24
    s = sc.parse_stat(STAT_070)
    r = sc.resources(s["block"])
    assert (r["lut4"], r["carry"], r["ff"], r["ebr"], r["spram"]) == (3470, 588, 749, 26, 1)
    assert "$scopeinfo" not in s["block"] and "wires" not in s["block"]
    assert sc.resources(s["harness"])["lut4"] == 24


def test_what_does_not_fit():
    r = sc.resources(sc.parse_stat(STAT_023)["block"])
    assert sc.fits(dict(r, dsp=0), "hx8k") == []
    assert sc.fits(dict(r, dsp=14), "up5k") == ["SB_MAC16 14 of 8"]
    assert sc.fits(dict(r, dsp=2), "hx8k") == ["SB_MAC16 2 of 0"]
    assert sc.fits(dict(r, ebr=31, lut4=6000), "up5k") == ["LUT4 6000 of 5280", "SB_RAM40_4K 31 of 30"]


def test_the_last_fmax_is_the_routed_one():
    assert sc.last_fmax(PNR_04) == 83.39
    assert sc.last_fmax(PNR_011) == 79.66
    assert sc.last_fmax("Info: no timing here\n") is None


def test_critical_path_of_either_nextpnr():
    cp = sc.critical_path(PNR_04, root="/work/main")
    assert cp["from"] == "lum_q" and cp["to"] == "col_g_q"
    assert cp["through"] == ["lum_q", "col_g_q"]
    assert cp["rtl"] == ["rtl/polardot_shader.v:427"]  # not the harness, not the techmap libraries
    assert (cp["logic_ns"], cp["routing_ns"], cp["ns"]) == (5.7, 6.3, 12.0)
    cp = sc.critical_path(PNR_011, root="/work/main")
    assert cp["from"] == "u_spec (SB_RAM40_4K RDATA)" and cp["to"] == "sp_q"
    assert cp["through"] == ["u_spec (SB_RAM40_4K RDATA)", "lit_q", "sp_q"]
    assert cp["rtl"] == ["rtl/polardot_shader.v:398"]
    assert sc.critical_path("Info: Max frequency for clock 'clk_i': 1 MHz\n") is None


def test_signal_names():
    assert sc.signal("u_shader.g_unit7.u_dot.rg5_q_SB_DFFE_Q_3_D_SB_LUT4_O_LC.O") == "g_unit7.u_dot.rg5_q"
    assert sc.signal("u_shader.x_SB_MAC16_O_DSP.O12") == "x (SB_MAC16 O)"
    assert sc.signal("sdo_q_SB_DFF_Q_D_SB_LUT4_O_LC.O") == "sdo_q"


def test_icetime_path():
    assert sc.icetime_path(ICETIME) == ["col_b_q", "col_r_q"]


def test_coarse_script_without_ice40_dsp():
    cmds = sc.coarse_without_dsp_packing(HELP_070)
    assert "ice40_dsp" not in cmds
    assert cmds[:3] == ["opt_expr", "memory_dff", "alumacc -macc-only"]
    assert cmds[-1] == "memory -nomap"
    assert any(c.startswith("techmap -map +/mul2dsp.v") and c.endswith("$__MUL16X16") for c in cmds)
    with pytest.raises(ValueError, match="coarse"):
        sc.coarse_without_dsp_packing("    begin:\n        proc\n")
    with pytest.raises(ValueError, match="condition"):
        sc.coarse_without_dsp_packing(HELP_070.replace("(if -dsp)", "(if -abc9)", 1))


def test_spread_median_and_goal():
    s = sc.spread([150.2, 149.9, 160.0, 155.5], goal=150)
    assert s == {"seeds": 4, "min": 149.9, "median": (150.2 + 155.5) / 2, "max": 160.0, "goal": 150,
                 "at_goal": 3}
    assert sc.spread([None]) is None


# ------------------------------------------------------------ a record
def seed(n, fmax, icetime=None, mac16=0, untimed=()):
    s = {"seed": n, "fmax_mhz": fmax, "seconds": 1.0,
         "critical_path": {"from": "lum_q", "to": "col_g_q" if n % 2 else "sp_q",
                           "through": ["lum_q", "col_g_q"], "rtl": ["rtl/polardot_shader.v:427"],
                           "ns": 1000 / fmax, "logic_ns": 1.0, "routing_ns": 1.0}}
    if icetime is not None:
        s["icetime"] = {"mac16": mac16, "reclassified": mac16, "untimed": list(untimed), "models": [],
                        "as_mapped_mhz": icetime, "dsp_timed_mhz": icetime, "through_mac16": bool(mac16),
                        "path": ["col_b_q", "col_r_q"]}
    return s


def res(lut4, ff, ebr, dsp=0):
    return {"lut4": lut4, "carry": 0, "ff": ff, "ebr": ebr, "dsp": dsp, "spram": 0, "other": []}


def run(unit, dev, tc, r, seeds, variant=None, extra_synth=None):
    v = variant or ("plain" if dev == "hx8k" else "lutmul")
    synth = {v: {"variant": v, "resources": r, "harness": res(24, 153, 0), "over": [], "notes": [],
                 "seconds": 1.0}}
    synth.update(extra_synth or {})
    return {"unit": unit, "device": dev, "toolchain": tc, "synth": synth, "placed": v, "status": "ok",
            "seeds": seeds}


def record():
    hx = {0: (res(3669, 1172, 26), [160.0, 151.0, 149.0]),
          1: (res(4000, 1300, 25), [140.0, 141.0, 139.0]),
          2: (res(3000, 1100, 20), [170.0, 171.0, 172.0])}
    up = {0: (res(3669, 1172, 26), [33.0, 32.0, 31.0]),
          1: (res(3700, 1200, 27), [30.0, 29.0, 28.0])}
    runs = [run(u, "hx8k", "debian", r, [seed(i + 1, f) for i, f in enumerate(fs)])
            for u, (r, fs) in hx.items()]
    unpacked = {"dsp-unpacked": {"variant": "dsp-unpacked", "resources": res(1152, 1172, 26, 14),
                                 "over": ["SB_MAC16 14 of 8"], "seconds": 1.0,
                                 "notes": ["synthesized again without ice40_dsp"]}}
    runs += [run(u, "up5k", "debian", r, [seed(i + 1, f + 5, icetime=f) for i, f in enumerate(fs)],
                 extra_synth=unpacked) for u, (r, fs) in up.items()]
    runs.append({"unit": 2, "device": "up5k", "toolchain": "debian", "placed": None, "seeds": [],
                 "status": "does not fit: LUT4 6000 of 5280",
                 "synth": {"lutmul": {"variant": "lutmul", "resources": res(6000, 1, 1), "notes": [],
                                      "over": ["LUT4 6000 of 5280"], "seconds": 1.0}}})
    return {"date": "2026-01-01 00:00 UTC", "jobs": 2, "wall_seconds": 600, "tie": sc.TIE,
            "toolchains_run": ["debian"], "seeds": {"debian": 3},
            "versions": {"debian": {"yosys": "Yosys 0.23", "nextpnr-ice40": "nextpnr-ice40 0.4"},
                         "icetime": "fpga-icestorm 0~2023"},
            "runs": runs}


def test_figures_judge_the_hx8k_by_nextpnr_and_the_up5k_by_icetime():
    rec = record()
    f = sc.run_figures(sc.find_run(rec, 0, "hx8k", "debian"))
    assert f["judged_by"] == "nextpnr" and f["judged"]["at_goal"] == 2 and f["judged"]["median"] == 151.0
    f = sc.run_figures(sc.find_run(rec, 0, "up5k", "debian"))
    assert f["judged_by"] == "icetime" and f["judged"]["median"] == 32.0 and f["nextpnr"]["median"] == 37.0
    assert f["judged"]["at_goal"] == 3
    # a seed whose DSP has no icetime model: the UP5K falls back to nextpnr, an upper bound
    r = copy.deepcopy(sc.find_run(rec, 1, "up5k", "debian"))
    r["seeds"][0]["icetime"]["untimed"] = ["SB_MAC16_MAS_U_16X16_BYPASS"]
    f = sc.run_figures(r)
    assert f["judged_by"].startswith("nextpnr, an upper bound") and f["judged"]["median"] == 34.0


def test_the_verdict_follows_the_numbers():
    rec = record()
    hx = next(c for c in sc.verdict(rec) if c["device"] == "hx8k")
    ik, cart = hx["others"][1], hx["others"][2]
    assert ik["measures"]["lut4"]["ratio"] == pytest.approx(4000 / 3669)
    assert ik["measures"]["lut4"]["verdict"] == "(7) uses fewer"
    assert ik["measures"]["ebr"]["verdict"] == "ties"  # 25 / 26 within 5 %
    assert ik["measures"]["dsp"]["verdict"] == "neither uses any"
    assert cart["measures"]["lut4"]["verdict"] == "(7) uses more"
    assert cart["fmax"]["verdict"] == "(7) is slower" and not cart["wins"]
    assert ik["faster"] and ik["fewer"] == ["lut4"] and ik["more"] == [] and ik["wins"]
    # (7) with 10 % more EBR than Ikedo's form does not win
    rec["runs"][1]["synth"]["plain"]["resources"]["ebr"] = 23
    ik = next(c for c in sc.verdict(rec) if c["device"] == "hx8k")["others"][1]
    assert ik["more"] == ["ebr"] and not ik["wins"]
    rec["runs"][1]["synth"]["plain"]["resources"]["ebr"] = 27
    words = " ".join(sc.verdict_words(rec))
    assert "**(7) wins** against Ikedo's patent form on the HX8K, Debian's tools:" in words
    assert "(7) needs fewer LUT4 (Ikedo: 1.09 times (7)'s), fewer flip-flops" in words
    assert "about as many EBR (Ikedo: 0.96 times (7)'s)" not in words  # 27 now: fewer
    assert "fewer EBR (Ikedo: 1.04 times (7)'s)" not in words  # 27 / 26 is within the tie
    assert "no DSP (neither uses any)" in words
    assert "its Fmax is higher: 151.0 against 140.0 MHz" in words
    assert ("**(7) does not win** against the Cartesian (1) on the HX8K, Debian's tools (more LUT4, EBR; "
            "not faster)" in words)
    up = next(c for c in sc.verdict(rec) if c["device"] == "up5k")
    assert up["others"][2] == {"missing": "does not fit: LUT4 6000 of 5280", "wins": None}


def test_goals_and_truga():
    rec = record()
    goals = sc.goal_words(rec)
    assert goals[0].startswith("HX8K ≥ 150 MHz at every seed (nextpnr): **Met by some**")
    assert "(7) Debian: 2 of 3 seeds, at most 160.0 MHz" in goals[0]
    assert "(1) Debian: 3 of 3 seeds" in goals[0]  # met by the Cartesian unit
    rec["runs"] = [r for r in rec["runs"] if r["unit"] != 2]
    assert sc.goal_words(rec)[0].startswith("HX8K ≥ 150 MHz at every seed (nextpnr): **Not met**")
    assert sc.goal_words(rec)[1].startswith("UP5K ≥ 30 MHz DSP-timed at every seed (icetime, scripts/dsp_timing.py): "
                                            "**Met by some**")
    rec = record()
    t = sc.truga(rec)
    hx = next(x for x in t if x["device"] == "hx8k")
    assert hx["mpixel_s"] == 151.0 and hx["ratio"] == pytest.approx(151.0 / 263.0)
    assert hx["copies_fit"] == 1 and hx["copies_needed"] == 2
    assert "0.57 times Truga001's rate" in sc.truga_words(rec)


def test_block_is_made_of_the_record_and_its_time_is_volatile():
    rec = record()
    text = sc.doc_text(rec)
    assert "| (7) | HX8K | Debian | 3669 | 1172 | 26 | 0 | 0 | 3 | 149.0 / 151.0 / 160.0 | (no DSP) |" in text
    assert "| (7) | UP5K (no -dsp: multipliers in LUTs) | Debian |" in text
    assert "| (7) | Debian | 1152 | 1172 | 26 | 14 | no: SB_MAC16 14 of 8 |" in text
    assert "| (1) | UP5K | Debian | — |" in text
    assert "harness adds 24 LUT4 and 153 flip-flops" in text
    assert ("| (7) | HX8K | Debian | 3 | 149.0 | 0 of 3 | lum_q → col_g_q | rtl/polardot_shader.v:427 | 2 of 3 |"
            in text)
    assert sc.in_unit({"from": "g_unit7.u_dot.u_comb_l.sum5_m", "to": "x", "through": []})
    assert not sc.in_unit({"from": "lum_q", "to": "col_g_q", "through": ["lum_q", "col_g_q"]})
    assert "run time 10.0 min" in text
    rec2 = dict(rec, wall_seconds=1200)
    assert docs.mask("shader-cost", sc.doc_text(rec2)) == docs.mask("shader-cost", text)
    rec2["runs"][0]["synth"]["plain"]["resources"]["lut4"] = 3670
    assert docs.mask("shader-cost", sc.doc_text(rec2)) != docs.mask("shader-cost", text)


def test_docs_knows_the_block():
    assert "shader-cost" in docs.GENERATORS and docs.EXPECTED["shader-cost"] == ["docs/shader.md"]
    with open(os.path.join(sc.ROOT, "docs", "shader.md")) as f:
        assert any(b[0] == "shader-cost" for b in docs.find_blocks(f.read()))


def test_committed_record_renders():
    if not os.path.exists(sc.RECORD):
        pytest.skip("no docs/shader-cost.json yet (make shader-report)")
    with open(sc.RECORD) as f:
        rec = json.load(f)
    text = sc.doc_text(rec)
    assert "| (7) | HX8K |" in text and "Does (7) win" in text


MUL_DUMP = """
  attribute \\src "rtl/polardot_mul.v:76.36-76.47"
  cell $mul $flatten\\g_unit7.u_dot.\\u_comb_h.\\u_mul1.$mul$rtl/polardot_mul.v:76$709
    parameter \\A_SIGNED 1
    parameter \\A_WIDTH 14
    parameter \\B_SIGNED 1
    parameter \\B_WIDTH 6
    parameter \\Y_WIDTH 20
    connect \\A \\q_q [40:27]
  end
  cell $mul $mul$rtl/polardot_shader.v:441$478
    parameter \\A_SIGNED 0
    parameter \\A_WIDTH 8
    parameter \\B_SIGNED 0
    parameter \\B_WIDTH 21
    parameter \\Y_WIDTH 29
  end
"""


def test_multipliers_to_the_dsps():
    muls = sc.parse_mul_dump(MUL_DUMP)
    assert muls == [{"a": 14, "a_signed": 1, "b": 6, "b_signed": 1, "y": 20},
                    {"a": 8, "a_signed": 0, "b": 21, "b_signed": 0, "y": 29}]
    assert sc.dsp_per_mul(8, 21, 29) == 2 and sc.dsp_per_mul(14, 6, 20) == 1
    assert sc.dsp_per_mul(8, 2, 10) == 0 and sc.dsp_per_mul(1, 16, 16) == 0
    assert sc.dsp_per_mul(17, 17, 34) == 4
    # the shader's at UNIT 0: three 8 x 21 (2 DSPs each), 8 x 13, four 14 x 6, 8 x 8, two 14 x 4
    classes = sc.mul_classes([{"a": a, "b": b, "y": y} for a, b, y, n in
                              [(8, 21, 29, 3), (8, 13, 21, 1), (14, 6, 20, 4), (8, 8, 16, 1),
                               (14, 4, 17, 2)] for _ in range(n)])
    assert classes == [(8, 21, 3, 2), (8, 13, 1, 1), (14, 6, 4, 1), (8, 8, 1, 1), (14, 4, 2, 1)]
    chosen = sc.choose_dsp_classes(classes, 8)
    assert chosen == [(8, 21), (8, 13), (8, 8)]  # 6 + 1 + 1; the four 14 x 6 would make 11
    assert sc.choose_dsp_classes(classes, 12) == [(8, 21), (8, 13), (14, 6), (8, 8)]
    assert sc.selection_for(chosen) == ("t:$mul r:A_WIDTH=8 %i r:B_WIDTH=21 %i "
                                        "t:$mul r:A_WIDTH=8 %i r:B_WIDTH=13 %i %u "
                                        "t:$mul r:A_WIDTH=8 %i r:B_WIDTH=8 %i %u")
    # a class is counted at its narrowest product: one below 11 bits maps to no DSP
    assert sc.mul_classes([{"a": 8, "b": 3, "y": 11}, {"a": 8, "b": 3, "y": 10}]) == [(8, 3, 2, 0)]


def test_dsp_fit_script_selects_the_multipliers():
    coarse = ["opt_expr", "wreduce t:$mul", "techmap -map +/mul2dsp.v -D DSP_NAME=$__MUL16X16",
              "alumacc"]
    text = sc.yosys_script(0, "dsp-fit", "B", coarse, "t:$mul r:A_WIDTH=8 %i")
    assert "techmap -map +/mul2dsp.v -D DSP_NAME=$__MUL16X16 t:$mul r:A_WIDTH=8 %i\n" in text
    assert "synth_ice40 -dsp -top shader_harness -run map_ram:" in text and "ice40_dsp" not in text
    inv = sc.yosys_script(0, "inventory", "B", coarse)
    assert inv.endswith("wreduce t:$mul\ntee -q -o B.il dump t:$mul\n")
    assert "techmap" not in inv
    assert "synth_ice40 -top shader_harness -run coarse:map_ram" in sc.yosys_script(1, "lutmul", "B")


def test_failures_leave_out_what_does_not_fit():
    rec = record()
    rec["runs"][0]["seeds"].append({"seed": 9, "error": "Failed to expand region (0, 0) |_> (25, 31) of "
                                    "5288 ICESTORM_LCs", "utilisation": {"ICESTORM_LC": [5288, 5280]}})
    assert sc.failures_of(rec) == []
    rec["runs"][0]["seeds"].append({"seed": 10, "error": "exit -9", "utilisation": {}})
    rec["runs"][1]["status"] = "synthesis failed: ERROR: no such module"
    assert sc.failures_of(rec) == ["u0 hx8k debian seed 10: exit -9",
                                   "u1 hx8k debian: synthesis failed: ERROR: no such module"]


def test_summary_is_data():
    s = sc.summary(record())
    json.dumps(s)
    assert {r["device"] for r in s["runs"]} == {"hx8k", "up5k"}
    assert s["truga001"][0]["device"] == "hx8k"


def test_a_unit_nextpnr_cannot_place_does_not_fit():
    rec = record()
    cart = next(r for r in rec["runs"] if r["unit"] == 2 and r["device"] == "up5k")
    cart.update(placed="dsp-fit", status="ok", seeds=[
        {"seed": n, "fmax_mhz": None, "error": "Failed to expand region (0, 0) |_> (25, 31) of 5288 "
         "ICESTORM_LCs", "utilisation": {"ICESTORM_LC": [5288, 5280], "ICESTORM_RAM": [20, 30]}}
        for n in (1, 2)])
    cart["synth"]["dsp-fit"] = {"variant": "dsp-fit", "resources": res(4350, 1486, 20, 8), "over": [],
                                "notes": []}
    assert sc.run_status(cart) == "does not fit at placement: 5288 of 5280 ICESTORM_LC (nextpnr)"
    up = next(c for c in sc.verdict(rec) if c["device"] == "up5k")["others"][2]
    assert up["wins"] is None and up["unplaced"].startswith("does not fit at placement")
    words = " ".join(sc.verdict_words(rec))
    assert ("**(7) fits, the Cartesian (1) does not**, on the UP5K, Debian's tools (does not fit at "
            "placement: 5288 of 5280" in words)
    summ = " ".join(sc.verdict_summary(rec))
    assert "against the Cartesian (1): LUT4 0.82 to 1.19 times (7)'s" in summ
    assert "(7) wins in 0 of 2 (devices and toolchains), and it fits where the other does not in 1" in summ
    assert "(7) runs at 32.0 MHz (median, icetime)" in words
    assert "| (1) | UP5K (-dsp, the widest products to the 8 SB_MAC16) | Debian | 4350 |" in sc.doc_text(rec)
