# SPDX-License-Identifier: Apache-2.0
"""scripts/narrow.py: the narrowest K of the unbroken run within a budget,
budget B left null where the exact arithmetic is above it, the search
stopping at the first K over budget A, and the table made of the record."""
import narrow

# A fake polardot-accuracy: worst error by (formula, width, K); None = exact.
WORST = {
    "kim": {None: (3.0, 2.87), 8: (3.0, 2.87), 7: (3.0, 2.87), 6: (3.2, 3.1), 5: (3.6, 3.3),
            4: (3.4, 3.0)},
    "ikedo": {None: (1.2, 1.3), 8: (1.2, 1.3), 7: (1.6, 1.7), 6: (1.9, 1.95), 5: (2.1, 2.0),
              4: (2.6, 2.7)},
}


def fake_sweep(build, formula, width, keep, random_n):
    w8, w12 = WORST[formula][keep]
    return {"worst": w8 if width == "8/8" else w12, "rms": 0.5, "vectors": 1, "at": "0,0,0,0"}


def test_the_narrowest_k_of_the_unbroken_run():
    rec = narrow.search("build", 100, sweep_fn=fake_sweep)
    kim, ikedo = rec["formulas"]["kim"], rec["formulas"]["ikedo"]
    # kim: 8/8 limit 3.5; K=5 breaks it (3.6), so K=4 (3.4) after it never counts
    assert kim["budget_a"] == 6
    assert [t["keep"] for t in kim["tried"]] == [8, 7, 6, 5]
    assert kim["budget_b"] is None and not kim["budget_b_reachable"]
    # ikedo: budget A is 1.7 / 1.8, K=7 its narrowest; B (2.0) is wider and
    # the search goes on past A's break: K=6 within B, K=5 not (2.1)
    assert ikedo["budget_a"] == 7
    assert ikedo["budget_b_reachable"] and ikedo["budget_b"] == 6
    assert [t["keep"] for t in ikedo["tried"]] == [8, 7, 6, 5]


def test_the_table_follows_the_record():
    rec = narrow.search("build", 100, sweep_fn=fake_sweep)
    text = narrow.doc_text(rec)
    assert "| (2) | 3.0000 / 2.8700 | 3.5000 / 3.3700 | 6 |" in text
    assert "20 x 13 bits (exact: 26 x 13)" in text  # C + K + 2 = 12 + 6 + 2
    assert "unreachable" in text
    assert "| (3) corrected |" in text and "K = 6 |" in text


def test_product_bits():
    assert narrow.product_bits(12, None) == 26
    assert narrow.product_bits(12, 12) == 26
    assert narrow.product_bits(12, -1) == 13
    assert narrow.product_bits(12, 0) == 14
