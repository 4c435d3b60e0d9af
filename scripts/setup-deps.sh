#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Install what polardot needs from Debian's packages: apt-get when root,
# otherwise print the exact command and stop.
set -euo pipefail
# python3-pytest runs the scripts' tests (CTest scripts.pytest), python3-jinja2
# fills the pages' templates (scripts/templates/, make bench, make report); xvfb and
# imagemagick (its `import`) are what make wave-png needs besides gtkwave
# (scripts/wave-screenshot.sh).  The venv (scripts/setup-venv.sh) is made
# from Debian's python3 and uses its numpy, pybind11 (the Python golden model,
# python/), PyYAML, pyparsing, attrs, six and argcomplete (fusesoc's).
# libsdl2-dev shows polardot-shade's frames live (--window, docs/shader.md).
packages=(g++ make cmake python3 verilator catch2 libcli11-dev libsystemc-dev libpng-dev yosys nextpnr-ice40 gnuplot-nox gtkwave iverilog clang clang-tidy libclang-rt-14-dev python3-pytest python3-jinja2 xvfb imagemagick parallel ccache python3-venv yosys-dev fpga-icestorm fpga-icestorm-chipdb
  libsdl2-dev python3-dev python3-setuptools python3-numpy pybind11-dev python3-pybind11 python3-yaml python3-pyparsing python3-attr python3-six python3-argcomplete)
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0
cmd="apt-get install -y --no-install-recommends ${missing[*]}"
if [ "$(id -u)" = 0 ]; then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  $cmd
else
  echo "setup: missing Debian packages: ${missing[*]}" >&2
  echo "setup: run as root:  sudo apt-get update && sudo $cmd" >&2
  exit 1
fi
