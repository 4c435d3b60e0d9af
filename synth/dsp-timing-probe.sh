#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The test of scripts/dsp_timing.py (CTest report.dsp_timing_probe): place
# synth/dsp_timing_probe.v, whose critical path runs through a combinational
# SB_MAC16, on the UP5K and check that
#   * nextpnr-ice40 and icetime on the .asc as placed leave that path out
#     (their critical path passes no DSP), which is why the tool exists;
#   * dsp_timing.py gives the DSP icetime's plain-multiplier model and its
#     critical path then runs through it (SB_MAC16_MUL_U_16X16_BYPASS) and
#     is longer than both.
#   synth/dsp-timing-probe.sh [--out DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$root/build/dsp-timing-probe"
[ "${1:-}" = --out ] && out="$2"
mkdir -p "$out"
yosys -q -l "$out/yosys.log" -p "read_verilog $root/synth/dsp_timing_probe.v
  synth_ice40 -dsp -top dsp_timing_probe; tee -q -o $out/stat.txt stat; write_json $out/probe.json" >/dev/null
grep -q 'SB_MAC16 *1$' "$out/stat.txt" || { echo "dsp-timing-probe: no SB_MAC16 in $out/stat.txt" >&2; exit 1; }
nextpnr-ice40 --up5k --package sg48 --json "$out/probe.json" --asc "$out/probe.asc" \
  --pcf-allow-unconstrained --timing-allow-fail --freq 100 --seed 1 -q -l "$out/pnr.log" >/dev/null 2>&1
python3 "$root/scripts/dsp_timing.py" "$out/probe.asc" >"$out/timing.json"
python3 - "$out/timing.json" "$out/pnr.log" "$root/scripts" <<'PY'
import json, sys
sys.path.insert(0, sys.argv[3])
from report import last_fmax  # scripts/report.py: the Fmax of a nextpnr log
t = json.load(open(sys.argv[1]))
nextpnr = last_fmax(open(sys.argv[2]).read())
placed, timed = t["as_mapped"], t["dsp_timed"]
problems = []
if t["mac16"] != 1 or t["reclassified"] != 1 or t["untimed"]:
    problems.append("expected one DSP given the multiplier model: %s" % t)
if placed["through_mac16"]:
    problems.append("icetime on the placed .asc already times the DSP path: %s" % placed)
if not timed["through_mac16"] or timed["mac16_models"] != ["SB_MAC16_MUL_U_16X16_BYPASS"]:
    problems.append("the DSP-timed critical path does not run through the multiplier: %s" % timed)
if not timed["fmax_mhz"] < min(placed["fmax_mhz"], nextpnr):
    problems.append("DSP-timed Fmax %.2f not below icetime's %.2f and nextpnr's %.2f"
                    % (timed["fmax_mhz"], placed["fmax_mhz"], nextpnr))
for p in problems:
    print("dsp-timing-probe: FAIL " + p, file=sys.stderr)
print("dsp-timing-probe: nextpnr %.2f MHz, icetime as placed %.2f MHz, DSP-timed %.2f MHz (%s)"
      % (nextpnr, placed["fmax_mhz"], timed["fmax_mhz"], ", ".join(timed["mac16_models"])))
sys.exit(1 if problems else 0)
PY
