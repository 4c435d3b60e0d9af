#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Build the libFuzzer targets with clang (ASan + UBSan) in their own build
# directory and run each for SECONDS, starting from the committed seed
# corpus (fuzz/corpus/<target>); new inputs go to BUILD/corpus/<target>,
# crashes to BUILD/crashes/<target>.  Prints executions per target; exits 1
# on any finding.
#   scripts/fuzz.sh [SECONDS] [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
build="${2:-$root/build-fuzz}"
cxx="$(command -v clang++ || command -v clang++-14 || true)"
cc="$(command -v clang || command -v clang-14 || true)"
[ -n "$cxx" ] || { echo "fuzz.sh: clang++ not found (apt-get install clang libclang-rt-14-dev)" >&2; exit 2; }
if [ ! -f "$build/CMakeCache.txt" ]; then
  # The "fuzz" preset of CMakePresets.json, in BUILD_DIR, with the clang found here.
  (cd "$root" && CC="$cc" cmake --preset fuzz -B "$build" -DCMAKE_CXX_COMPILER="$cxx") \
    >"$build.configure.log" 2>&1 \
    || { cat "$build.configure.log"; exit 2; }
fi
cmake --build "$build" --target fuzz_vectors fuzz_options -j "$(nproc 2>/dev/null || echo 2)" >/dev/null
status=0
for target in vectors options; do
  corpus="$build/corpus/$target"
  crashes="$build/crashes/$target"
  mkdir -p "$corpus" "$crashes"
  log="$build/fuzz_$target.log"
  if "$build/fuzz_$target" -max_total_time="$seconds" -print_final_stats=1 \
       -artifact_prefix="$crashes/" "$corpus" "$root/fuzz/corpus/$target" >"$log" 2>&1; then
    execs=$(awk '/stat::number_of_executed_units/ { print $2 }' "$log")
    cov=$(grep -Eo 'cov: [0-9]+' "$log" | tail -1 | cut -d' ' -f2)
    echo "fuzz_$target: ${seconds} s, ${execs:-?} executions, coverage ${cov:-?} edges, no finding"
  else
    echo "fuzz_$target: FINDING (see $log and $crashes)"
    grep -E "ERROR|runtime error|==[0-9]+==" "$log" | head -5
    status=1
  fi
done
exit $status
