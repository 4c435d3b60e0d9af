#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# make wave: a short stream with input gaps and output stalls, traced, then
# opened in GTKWave with the Fig. 2 view when a display is there; otherwise
# the exact command is printed.
#   scripts/wave.sh BUILD_DIR [vcd|fst]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
format="${2:-vcd}"
trace="$build/wave.$format"
save="$root/rtl/polardot_fig2.gtkw"
"$build/polardot-sim" --random 40 --seed 7 --stall-in 0.2 --stall-out 0.3 --burst 2 \
  "--$format" "$trace" --output "$build/wave.csv"
echo "waveform: $trace  (results: $build/wave.csv)"
cmd="gtkwave -a $save $trace"
if [ -n "${DISPLAY:-}" ] && command -v gtkwave >/dev/null && [ "${CI:-}" != true ]; then
  echo "opening: $cmd"
  $cmd >/dev/null 2>&1 &
else
  echo "open it:  $cmd"
fi
