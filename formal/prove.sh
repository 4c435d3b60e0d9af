#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Bounded proofs of the handshake properties (formal/formal_handshake.sv)
# with Yosys' SAT solver: from reset, for every input sequence of DEPTH
# clocks (any vectors, any input gaps, any output stalls, resets at any
# time), no assertion fails.  The RTL is read with -defer, so each block is
# elaborated once, with the PROM_FILE set here (rtl/polardot_check.v rejects
# an empty one; the free ROM ignores it).  PROM1 is replaced by formal/polardot_rom_free.v
# (any word on every read), so the proof holds for every table.  A witness
# run per design must find a trace where a stalled result is delivered, so
# the assumptions are not vacuous.
#   formal/prove.sh [DEPTH] [seq|pipe]...
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
depth="${1:-20}"; shift || true
designs=("$@"); [ ${#designs[@]} -gt 0 ] || designs=(seq pipe)
out="${POLARDOT_FORMAL_OUT:-$root/build/formal}"
mkdir -p "$out"
rtl="$root/rtl"
# The two blocks' files from rtl/blocks.json, PROM1 replaced by a free one
# (polardot_rom_free.v stands in for polardot_rom.v).
files=$( { python3 "$root/scripts/blocks.py" files fig2; python3 "$root/scripts/blocks.py" files pipe; } |
         sort -u | grep -v '/polardot_rom\.v$' | tr '\n' ' ')
status=0
run() {  # design witness
  local design="$1" witness="$2" d=0
  [ "$design" = pipe ] && d=1
  local log="$out/${design}_witness${witness}.log"
  yosys -q -l "$log" -p "
    read_verilog -formal $root/formal/polardot_rom_free.v
    read_verilog -defer $files
    read_verilog -defer -formal -sv $root/formal/formal_handshake.sv
    chparam -set DESIGN $d -set WITNESS $witness -set PROM_FILE \"(free: polardot_rom_free.v)\" formal_handshake
    hierarchy -top formal_handshake
    proc; flatten; opt -fast; async2sync; opt; setundef -anyseq -undriven
    sat -seq $depth -prove-asserts -set-assumes -show-ports -dump_vcd $out/${design}_witness${witness}.vcd
  " >/dev/null 2>&1 || true
  grep -q "SUCCESS" "$log" && echo pass || echo fail
}
for design in "${designs[@]}"; do
  start=$SECONDS
  result=$(run "$design" 0)
  witness=$(run "$design" 1)
  took=$(( SECONDS - start ))
  if [ "$result" = pass ] && [ "$witness" = fail ]; then
    echo "formal $design: out_hold, no_phantom, bounded, reset, in_reset hold for all inputs over $depth clocks from reset; witness trace found (${took} s)"
  else
    echo "formal $design: FAILED (properties: $result, witness must fail: $witness); logs in $out"
    status=1
  fi
done
exit $status
