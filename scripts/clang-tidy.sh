#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# clang-tidy on the project's own C++ with the committed .clang-tidy, using
# the build's compile_commands.json.  Fails on any finding.
#   scripts/clang-tidy.sh BUILD_DIR
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
tidy="$(command -v clang-tidy || command -v clang-tidy-14 || true)"
[ -n "$tidy" ] || { echo "clang-tidy.sh: clang-tidy not found (apt-get install clang-tidy)" >&2; exit 2; }
mapfile -t files < <(cd "$root" && git ls-files 'golden/*.cpp' 'common/*.cpp' 'sim/*.cpp' 'render/*.cpp' 'tb/*.cpp' 'examples/*.cpp' 2>/dev/null \
  || find golden common sim render tb examples -name '*.cpp')
# sim/peers/peer_bench.cpp is built by scripts/peers.py against each
# simulator's generated headers (make bench), which no CMake build holds, so
# there is no compile command to check it with; peers.py builds it with
# -Wall -Wextra -Werror instead.
mapfile -t files < <(printf '%s\n' "${files[@]}" | grep -v '^sim/peers/')
jobs="$(nproc 2>/dev/null || echo 2)"
printf '%s\n' "${files[@]}" | (cd "$root" && xargs -P "$jobs" -n 1 "$tidy" -p "$build" --quiet) \
  > "$build/clang-tidy.log" 2>&1 || { grep -E "warning:|error:" "$build/clang-tidy.log" | sort -u; echo "clang-tidy: findings above (full log $build/clang-tidy.log)"; exit 1; }
echo "clang-tidy ok: ${#files[@]} files, no findings"
