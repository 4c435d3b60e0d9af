# SPDX-License-Identifier: Apache-2.0
"""The README's exit-status table: it names every program the build makes,
and the statuses it states are the ones the programs return (the cheap
cases: 0 for --help, 2 for an unknown option or a bad input, 1 where a
mismatch can be made on purpose, 3 for an unfinished polardot-verify).

The programs come from POLARDOT_BUILD (set by the CTest scripts.pytest);
without it, build/ of the checkout, if built."""
import os
import re
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def readme_table():
    with open(os.path.join(ROOT, "README.md")) as f:
        text = f.read()
    section = text.split("## Exit statuses", 1)[1].split("\n## ", 1)[0]
    return {m.group(1): m.group(0) for m in re.finditer(r"^\| `(polardot-[\w-]+)` \|.*$", section, re.M)}


def tools():
    """Every program the build makes: add_executable() or polardot_sim_tool()
    of a polardot-* name, in any folder's CMakeLists.txt."""
    lists = subprocess.run(["git", "ls-files", "CMakeLists.txt", "*/CMakeLists.txt"], cwd=ROOT,
                           capture_output=True, text=True, check=True).stdout.split()
    found = set()
    for name in lists:
        with open(os.path.join(ROOT, name)) as f:
            found |= set(re.findall(r"^\s*(?:add_executable|polardot_sim_tool)\((polardot-[\w-]+) ",
                                    f.read(), re.M))
    return sorted(found)


def build_dir():
    b = os.environ.get("POLARDOT_BUILD")
    if b:
        return b
    b = os.path.join(ROOT, "build")
    if not os.path.exists(os.path.join(b, "polardot-sim")):
        pytest.skip("no build (set POLARDOT_BUILD)")
    return b


def status(*cmd, **kw):
    return subprocess.run(list(cmd), capture_output=True, text=True, timeout=60, **kw).returncode


def test_the_table_names_every_program():
    assert sorted(readme_table()) == tools()


@pytest.mark.parametrize("tool", tools())
def test_help_is_0_and_an_unknown_option_is_2(tool):
    exe = os.path.join(build_dir(), tool)
    assert os.access(exe, os.X_OK), exe + " not built"
    assert status(exe, "--help") == 0
    assert status(exe, "--no-such-option") == 2


def test_one_is_a_mismatch(tmp_path):
    b = build_dir()
    wrong = tmp_path / "wrong.hex"
    wrong.write_text("000\n")
    assert status(os.path.join(b, "polardot-prom"), "--check", str(wrong)) == 1
    assert status(os.path.join(b, "polardot-accuracy"), "--random", "1000", "--assert-bound", "0") == 1


def test_two_is_bad_input(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("1,2,3\n")
    out = tmp_path / "out.csv"
    for tool in ("polardot-sim", "polardot-sim-sc"):
        assert status(os.path.join(build_dir(), tool), "--input", str(bad), "--output", str(out)) == 2
        assert not out.exists()


def test_three_is_an_unfinished_verify(tmp_path):
    assert status(os.path.join(build_dir(), "polardot-verify"), "--widths", "8:8", "--max-units",
                  "1", "--threads", "1", "--out", str(tmp_path / "v")) == 3
