# SPDX-License-Identifier: Apache-2.0
"""scripts/fairness.py: the budget-A blocks of each formula from the
manifest, the cost of a point on each device, the Pareto front, the
search's pick, and the comparison at the highest rate every formula
reaches."""
import blocks
import fairness


def row(config, lut, fmax, cpr=1, ram=3, mac=0, up_lut=None, up_fmax=None, icetime=None):
    return {"config": config, "clocks_per_result": str(cpr), "hx8k_lut4": str(lut),
            "hx8k_ram40": str(ram), "fmax_hx8k_mhz": str(fmax),
            "up5k_lut4": str(up_lut if up_lut is not None else lut), "up5k_ram40": str(ram),
            "up5k_mac16": str(mac), "fmax_up5k_mhz": str(up_fmax if up_fmax is not None else fmax),
            "fmax_up5k_icetime_mhz": "-" if icetime is None else str(icetime)}


def test_the_budget_a_blocks_are_the_sweep_blocks_and_their_one_prom_twins():
    g = fairness.budget_a_blocks(blocks.load())
    assert set(g) == {"cart", "kim", "ikedo", "pts", "paper"}
    assert g["kim"] == {"sweep": "kim_pipe_a", "one_prom": ["kim_seq_a"]}
    assert g["ikedo"] == {"sweep": "ikedo_pipe_a", "one_prom": ["ikedo_seq_a"]}
    assert g["paper"]["one_prom"] == ["paper_seq"]
    assert g["cart"]["one_prom"] == []


def test_a_point_counts_ram_and_dsp_by_the_parts_proportions():
    p = fairness.point(row("x", 100, 50.0, cpr=2, ram=4), "hx8k")
    assert p["luteq"] == 100 + 4 * 7680 / 32 and p["rate"] == 25.0
    u = fairness.point(row("x", 100, 50.0, ram=2, mac=1, icetime=30.0), "up5k")
    assert u["luteq"] == 100 + 2 * 5280 / 30 + 5280 / 8
    assert u["fmax"] == 30.0 and u["source"] == "icetime" and not u["upper_bound"]
    b = fairness.point(row("x", 100, 50.0, mac=1), "up5k")
    assert b["fmax"] == 50.0 and b["upper_bound"]  # nextpnr leaves the DSP out
    assert fairness.point(dict(row("x", 1, 1), fmax_hx8k_mhz="-"), "hx8k") is None


def test_the_pareto_front_drops_what_another_point_beats():
    pts = [{"config": c, "rate": r, "lut": l} for c, r, l in
           [("a", 10, 100), ("b", 20, 150), ("c", 15, 200), ("d", 20, 150), ("e", 5, 90)]]
    front = fairness.pareto(pts)
    assert [p["config"] for p in front] == ["e", "a", "b"]  # c beaten by b; d equal to b


def test_the_search_picks_the_fastest_and_fewer_luts_on_a_tie():
    rows = [row("kim_pipe_a_s0m1", 900, 30.0), row("kim_pipe_a_s2m3", 950, 60.0),
            row("kim_pipe_a_s3m2", 940, 60.0), row("paper_pipe_s3m4", 500, 99.0)]
    best = fairness.best_of_search(rows, "kim_pipe_a")
    assert (best["stages"], best["chunks"]) == (3, 2)
    assert fairness.best_of_search(rows, "ikedo_pipe_a") is None


def test_the_comparison_is_at_the_rate_every_formula_reaches():
    by = {
        "paper": [{"config": "p0", "rate": 50, "lut": 400}, {"config": "p2", "rate": 100, "lut": 500},
                  {"config": "pseq", "rate": 20, "lut": 300}],
        "kim": [{"config": "k0", "rate": 30, "lut": 900}, {"config": "k3", "rate": 70, "lut": 1100},
                {"config": "kseq", "rate": 10, "lut": 600}],
    }
    c = fairness.comparison(by)
    assert c["rate"] == 70  # Kim's best
    assert c["paper_at_rate"]["config"] == "p2"  # the cheapest (7) at 70 or faster
    k = c["formulas"]["kim"]
    assert k["at_rate"]["config"] == "k3" and k["ratio_at_rate"] == 1100 / 500
    assert k["cheapest"]["config"] == "kseq" and k["ratio_cheapest"] == 600 / 300
    assert fairness.comparison({"paper": by["paper"], "kim": []}) is None
