#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# make venv: the one virtual environment of the project, .venv/ (VENV moves
# it), with what requirements.txt pins from PyPI.  Nothing is installed when
# the venv already holds exactly that requirements file.  Needs Python's
# venv module (Debian: python3-venv, which `make deps` installs).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="${VENV:-$root/.venv}"
stamp="$venv/requirements.txt"
if [ -x "$venv/bin/python" ] && cmp -s "$stamp" "$root/requirements.txt"; then
  exit 0
fi
echo "venv: installing requirements.txt into $venv"
python3 -m venv "$venv"
"$venv/bin/pip" install --quiet --disable-pip-version-check -r "$root/requirements.txt"
cp "$root/requirements.txt" "$stamp"
