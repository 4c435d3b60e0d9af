# SPDX-License-Identifier: Apache-2.0
"""The extension polardot._core for `pip install .`; the metadata is in
pyproject.toml.  Compiles the binding python/src/polardot_core.cpp with the
golden sources it needs (the contract they implement: docs/formats.md).
Nothing is built in the source tree: setuptools' build and egg-info
directories are a temporary directory, removed when the build ends."""
import atexit
import pathlib
import re
import shutil
import tempfile

import pybind11
from pybind11.setup_helpers import ParallelCompile, Pybind11Extension
from setuptools import setup

ROOT = pathlib.Path(__file__).resolve().parent
# golden/CMakeLists.txt builds these and more; the binding needs only these
# (formulas.cpp and shader.cpp use reference.cpp).
GOLDEN_SOURCES = ["widths", "cos_table", "golden", "fig2_cycle_model", "formulas", "reference",
                  "study_cycle_model", "shader"]


def project_version():
    """The VERSION of project(polardot ...) in CMakeLists.txt."""
    text = (ROOT / "CMakeLists.txt").read_text(encoding="utf-8")
    match = re.search(r"^project\(\s*polardot\s+VERSION\s+([0-9][0-9.]*)", text, re.MULTILINE)
    if not match:
        raise SystemExit("setup.py: no 'project(polardot VERSION x.y.z' in CMakeLists.txt")
    return match.group(1)


def scratch_directory():
    """A temporary directory for the build, removed at exit."""
    path = tempfile.mkdtemp(prefix="polardot-pybuild-")
    atexit.register(shutil.rmtree, path, ignore_errors=True)
    return path


VERSION = project_version()
SCRATCH = scratch_directory()
ParallelCompile("POLARDOT_PY_JOBS", default=2).install()

setup(
    version=VERSION,
    package_dir={"": "python"},
    packages=["polardot"],
    ext_modules=[
        Pybind11Extension(
            "polardot._core",
            ["python/src/polardot_core.cpp"] + ["golden/src/%s.cpp" % n for n in GOLDEN_SOURCES],
            include_dirs=["golden/include"],
            define_macros=[("POLARDOT_VERSION", '"%s"' % VERSION)],
            cxx_std=17,
            # The project's warnings (CMakeLists.txt); pybind11's headers as
            # system headers, whose -Wshadow findings are not ours.
            extra_compile_args=["-O2", "-Wall", "-Wextra", "-Wpedantic", "-Wshadow",
                                "-isystem", pybind11.get_include()],
        )
    ],
    options={
        "build": {"build_base": SCRATCH + "/build"},
        "egg_info": {"egg_base": SCRATCH},
    },
)
