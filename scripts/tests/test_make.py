# SPDX-License-Identifier: Apache-2.0
"""The Makefile and setup-deps.sh: make clean removes every build directory
the targets and scripts create; the README's package list is the script's."""
import os
import re
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def make_n(*args):
    return subprocess.run(["make", "-n"] + list(args), cwd=ROOT, capture_output=True,
                          text=True, check=True).stdout


def build_dirs_created():
    """Every build directory named in the Makefile's cmake -B lines and
    variables, and the defaults of scripts that configure their own build."""
    dirs = set()
    with open(os.path.join(ROOT, "Makefile")) as f:
        mk = f.read()
    variables = dict(re.findall(r"^(\w+)\s*\?=\s*(\S+)\s*$", mk, re.M))
    for d in re.findall(r"-B (\S+)", mk) + re.findall(r"(\$\(BUILD\)-\w+)", mk):
        d = re.sub(r"\$\((\w+)\)", lambda m: variables[m.group(1)], d)
        dirs.add(d)
    with open(os.path.join(ROOT, "scripts", "fuzz.sh")) as f:
        dirs.update(re.findall(r"\$root/(build[\w-]*)", f.read()))
    with open(os.path.join(ROOT, "scripts", "bench.py")) as f:
        dirs.update(re.findall(r'"--pgo-build", default="(build[\w-]*)"', f.read()))
    return dirs


def test_clean_removes_every_build_directory():
    dirs = build_dirs_created()
    assert {"build", "build-pgo", "build-fuzz", "build-sanitize"} <= dirs
    removed = make_n("clean").split()
    assert removed[:2] == ["rm", "-rf"]
    assert dirs <= set(removed[2:]), dirs - set(removed[2:])


def test_clean_follows_build():
    removed = make_n("clean", "BUILD=/tmp/polardot-x").split()
    assert {"/tmp/polardot-x", "/tmp/polardot-x-pgo", "/tmp/polardot-x-fuzz"} <= set(removed)


def test_readme_package_list_is_setup_deps_list():
    with open(os.path.join(ROOT, "scripts", "setup-deps.sh")) as f:
        script = re.search(r"^packages=\(([^)]*)\)", f.read(), re.M).group(1).split()
    with open(os.path.join(ROOT, "README.md")) as f:
        readme = f.read()
    listed = re.search(r"installs what is missing — `([^`]*)`", readme).group(1).split()
    assert listed == script
    assert {"xvfb", "imagemagick", "python3-pytest"} <= set(script)


def test_wave_png_tools_come_from_the_listed_packages():
    with open(os.path.join(ROOT, "scripts", "wave-screenshot.sh")) as f:
        text = f.read()
    tools = re.search(r"for tool in ([^;]*); do", text).group(1).split()
    provider = {"Xvfb": "xvfb", "gtkwave": "gtkwave", "import": "imagemagick"}
    with open(os.path.join(ROOT, "scripts", "setup-deps.sh")) as f:
        script = f.read()
    for t in tools:
        assert provider[t] in script, t


def test_help_names_both_synthesized_blocks_and_no_stale_report_time():
    text = subprocess.run(["make", "-s", "help"], cwd=ROOT, capture_output=True, text=True,
                          check=True).stdout
    assert "on both blocks" in text
    assert "about 8 min" not in text


def test_docs_renders_the_picture_make_render_makes():
    import docs
    with open(os.path.join(ROOT, "Makefile")) as f:
        args = re.search(r"^RENDER_ARGS \?= (.*)$", f.read(), re.M).group(1).split()
    assert args == docs.RENDER_ARGS


def test_citation_and_changelog_carry_the_project_version():
    with open(os.path.join(ROOT, "CMakeLists.txt")) as f:
        version = re.search(r"project\(polardot VERSION (\S+)", f.read()).group(1)
    with open(os.path.join(ROOT, "CITATION.cff")) as f:
        cff = f.read()
    assert re.search(r"^cff-version: 1\.2\.0$", cff, re.M)
    assert re.search(r"^version: %s$" % re.escape(version), cff, re.M)
    for key in ("message", "title", "authors", "license", "references"):
        assert re.search(r"^%s:" % key, cff, re.M), key
    with open(os.path.join(ROOT, "CHANGELOG.md")) as f:
        assert "## [%s]" % version in f.read()
    with open(os.path.join(ROOT, "README.md")) as f:
        assert "version %s" % version in f.read()
    with open(os.path.join(ROOT, "LICENSE")) as f:
        assert "Apache License" in f.read(200)
