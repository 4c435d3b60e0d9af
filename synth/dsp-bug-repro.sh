#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Does Yosys's ice40_dsp still miscompile the old partial-product register?
# (docs/hardware.md, "Timing through the DSP" and the notes column.)
#
#   synth/dsp-bug-repro.sh [--out DIR] [--toolchain debian|pypi]...
#
# Copies rtl/ to DIR/<toolchain>/rtl with synth/repro/polardot_mul.v (the
# pre-9558a75 multiplier, whose registered partial products carry sign
# copies) in place of rtl/polardot_mul.v, and runs synth/cost.sh --rtl on
# paper_fast (no place and route) with each toolchain (default: both).
# cost.sh runs `check -assert` right after the DSP mapping; when it fails
# with "is used but has no driver" the notes column says ice40_dsp-bug and
# cost.sh builds the block again with the multipliers' outputs kept.
# Prints one JSON object, {"debian": {"reproduced": true|false, "yosys":
# "..."}, ...}, and exits 1 when a run fails for another reason.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$root/build/dsp-bug-repro"
toolchains=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift ;;
    --toolchain) toolchains+=("$2"); shift ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    *) echo "dsp-bug-repro.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[ ${#toolchains[@]} -gt 0 ] || toolchains=(debian pypi)
mkdir -p "$out"
out="$(cd "$out" && pwd)"
sep=""
printf '{'
for tc in "${toolchains[@]}"; do
  dir="$out/$tc"
  rm -rf "$dir"
  mkdir -p "$dir"
  cp -r "$root/rtl" "$dir/rtl"
  cp "$root/synth/repro/polardot_mul.v" "$dir/rtl/polardot_mul.v"
  if ! bash "$root/synth/cost.sh" --toolchain "$tc" --rtl "$dir/rtl" --only paper_fast --no-pnr \
      --out "$dir/cost" >"$dir/cost.log" 2>&1; then
    echo "dsp-bug-repro.sh: cost.sh ($tc) failed, see $dir/cost.log" >&2
    exit 1
  fi
  notes=$(awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "notes") c = i } NR == 2 { print $c }' \
          "$dir/cost/cost.tsv")
  reproduced=false
  case "$notes" in *ice40_dsp-bug*) reproduced=true ;; esac
  yosys=$(sed -n 's/^yosys: //p' "$dir/cost/versions.txt")
  printf '%s"%s": {"reproduced": %s, "yosys": "%s"}' "$sep" "$tc" "$reproduced" "${yosys//\"/}"
  sep=", "
done
printf '}\n'
