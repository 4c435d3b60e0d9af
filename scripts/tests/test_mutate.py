# SPDX-License-Identifier: Apache-2.0
"""scripts/mutate.py without simulating: the mutants are many, of every
operator, each one edit of one line that still parses as a line of its
file; the sample is fixed; the Python contract it checks results against
equals the golden model (through polardot-sim's CSV) and the hand-checked
corner; the verdict of a testbench run is read strictly."""
import os
import subprocess

import pytest

import mutate

MUTANTS = mutate.generate()


def test_at_least_200_mutants_of_every_operator():
    assert len(MUTANTS) >= 200
    ops = {m["op"] for m in MUTANTS}
    assert ops == {"arith", "const", "cond", "enable", "register", "reset"}
    files = {m["file"] for m in MUTANTS}
    assert {"polardot_fig2.v", "polardot_pipe.v", "polardot_shell.v",
            "polardot_combine.v"} <= files


def test_ids_are_unique_and_each_mutant_changes_its_line():
    assert len({m["id"] for m in MUTANTS}) == len(MUTANTS)
    for m in MUTANTS:
        with open(os.path.join(mutate.RTL, m["file"]), encoding="utf-8") as f:
            line = f.read().split("\n")[m["line"] - 1]
        assert line.strip() == m["original"]
        assert m["new_line"].strip() != line.strip()


def test_the_sample_is_fixed_and_spread():
    a, b = mutate.sample(MUTANTS), mutate.sample(mutate.generate())
    assert [m["id"] for m in a] == [m["id"] for m in b]
    assert len(a) == mutate.SAMPLE_SIZE
    assert len({m["op"] for m in a}) >= 4


def test_no_mutant_in_the_unused_one_prom_branch_of_the_shell():
    with open(os.path.join(mutate.RTL, "polardot_shell.v"), encoding="utf-8") as f:
        lines = f.read().split("\n")
    start = next(i for i, l in enumerate(lines) if "begin : g_one" in l)
    depth, end = 1, start
    for end in range(start + 1, len(lines)):
        code = lines[end].split("//")[0]
        depth += code.count("begin") - len([w for w in code.split() if w == "end"])
        if depth <= 0:
            break
    inside = [m for m in MUTANTS if m["file"] == "polardot_shell.v" and start < m["line"] <= end + 1]
    assert end > start + 10 and not inside, inside[:3]


def test_the_contract_equals_the_hand_checked_corner():
    c = mutate.Contract(12, 12)
    assert c.dot(0, 0, 0, 0) == 4094  # three saturated words: 2 LSB short of 1
    assert c.cos(1024) == 0 and c.cos(2048) == -4095 and c.cos(0) == 4095


def test_the_contract_equals_polardot_sims_results():
    build = os.environ.get("POLARDOT_BUILD", os.path.join(mutate.ROOT, "build"))
    sim = os.path.join(build, "polardot-sim")
    if not os.path.exists(sim):
        pytest.skip("polardot-sim not built")
    out = subprocess.run([sim, "--random", "300", "--seed", "4", "--output", "-"],
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                         check=True).stdout.splitlines()
    c = mutate.Contract(12, 12)
    rows = [r.split(",") for r in out[1:]]
    assert len(rows) == 300
    for r in rows:
        assert c.dot(*(int(x) for x in r[:4])) == int(r[4]), r


def test_a_testbench_verdict_is_read_strictly(tmp_path):
    results = tmp_path / "r.txt"
    results.write_text("1\n2\n")
    good = ("tb_polardot: design 0, 2 vectors, 2 results, 9 clocks, 0 x/z, 0 hold errors, "
            "0 of 3 reset clocks ready or valid")
    assert mutate.judge_tb(good, str(results), [1, 2]) == (False, "every result right")
    assert mutate.judge_tb(good, str(results), [1, 3])[0]
    assert mutate.judge_tb(good.replace("0 x/z", "1 x/z"), str(results), [1, 2])[0]
    assert mutate.judge_tb(good.replace("0 hold", "2 hold"), str(results), [1, 2])[0]
    assert mutate.judge_tb(good.replace("0 of 3", "1 of 3"), str(results), [1, 2])[0]
    assert mutate.judge_tb("tb_polardot: TIMEOUT after 9 clocks", str(results), [1, 2])[0]
    assert mutate.judge_tb("", str(results), [1, 2])[0]


def test_a_cover_kills_only_when_every_frame_was_searched(monkeypatch):
    """level_formal: a cover reached goes on; not reached in all of
    prove.SEARCH_FRAMES kills; a search cut short by its time says nothing."""
    monkeypatch.setattr(mutate.prove, "build", lambda job, work: "model.aig")
    frames = mutate.prove.SEARCH_FRAMES
    reached = (0, 'Output 0 of miter "m" was asserted in frame 17. Time = 0.1 sec')
    answers = {}

    def fake_run(cmd, timeout, cwd=None, env=None):
        script = cmd[-1]
        if "-F 20" in script:
            return 0, "No output asserted in 20 frames."
        return answers["cover"]

    monkeypatch.setattr(mutate, "run", fake_run)
    answers["cover"] = reached
    assert mutate.level_formal(None, "paper_fast", "rtl", "work")[0] is False
    answers["cover"] = (0, "No output asserted in %d frames. Resource limit reached." % frames)
    killed, why = mutate.level_formal(None, "paper_fast", "rtl", "work")
    assert killed and "not reached in %d clocks" % frames in why
    answers["cover"] = (0, "No output asserted in 9 frames. Reached timeout (60 seconds).")
    assert mutate.level_formal(None, "paper_fast", "rtl", "work")[0] is False
    answers["cover"] = (None, "")
    assert mutate.level_formal(None, "paper_fast", "rtl", "work")[0] is False
