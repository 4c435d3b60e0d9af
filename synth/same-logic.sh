#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Whether a block's logic is the same at an older commit as in the checkout:
# Yosys `synth -flatten` of the block at 12/12 from each tree's RTL files
# (rtl/blocks.json), `opt_clean -purge`, `write_verilog -noattr`, and the two
# netlists compared byte for byte.  For a record made on older RTL (a 2^36
# sweep, docs/verify-exhaustive-<design>.json) whose files differ only in
# what makes no logic (rtl/polardot_check.v: range messages), "same": true
# says that the record holds for the RTL as it is.
#
#   synth/same-logic.sh COMMIT [BLOCK...]     (default blocks: fig2 pipe)
#   synth/same-logic.sh --record JSON BLOCK   the commit of a 2^36 record
#                                             (its rtl_commit); exit 77 (a
#                                             skip) if this clone lacks it
#
# Prints one JSON object per block: {"block", "commit", "rtl_files_differ"
# (the block's files that differ), "same"}; exits 1 when a netlist differs,
# 2 on a usage or tool error.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[ $# -ge 1 ] || { echo "usage: synth/same-logic.sh COMMIT [BLOCK...] | --record JSON BLOCK" >&2; exit 2; }
missing=2
if [ "$1" = --record ]; then
  [ $# -eq 3 ] || { echo "usage: synth/same-logic.sh --record JSON BLOCK" >&2; exit 2; }
  commit=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["rtl_commit"])' "$2")
  set -- "$3"
  missing=77
else
  commit="$1"; shift
fi
[ $# -gt 0 ] || set -- fig2 pipe
git -C "$root" rev-parse --verify -q "$commit^{commit}" >/dev/null ||
  { echo "same-logic.sh: no commit $commit in this clone (a shallow clone?)" >&2; exit "$missing"; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/old"
status=0
netlist() { # TREE_DIR BLOCK OUT
  local dir="$1" block="$2" out="$3" top files=()
  top=$(python3 "$root/scripts/blocks.py" get "$block" top)
  for f in $(python3 "$root/scripts/blocks.py" files "$block" --relative); do files+=("$dir/$f"); done
  yosys -q -p "read_verilog -defer ${files[*]}; chparam -set PROM_FILE \"$root/rtl/prom/polardot_cos_a12_c12.hex\" $top; hierarchy -top $top; synth -flatten -top $top; opt_clean -purge; write_verilog -noattr $out" \
    >"$out.log" 2>&1 || { echo "same-logic.sh: yosys failed on $block in $dir (log $out.log)" >&2; exit 2; }
}
for block in "$@"; do
  differ=()
  for f in $(python3 "$root/scripts/blocks.py" files "$block" --relative); do
    git -C "$root" show "$commit:rtl/$f" >"$work/old/$f" 2>/dev/null ||
      { echo "same-logic.sh: rtl/$f is not in $commit" >&2; exit 2; }
    cmp -s "$work/old/$f" "$root/rtl/$f" || differ+=("\"$f\"")
  done
  netlist "$work/old" "$block" "$work/$block.old.v"
  netlist "$root/rtl" "$block" "$work/$block.new.v"
  same=true
  cmp -s "$work/$block.old.v" "$work/$block.new.v" || { same=false; status=1; }
  printf '{"block": "%s", "commit": "%s", "rtl_files_differ": [%s], "same": %s}\n' \
    "$block" "$commit" "$(IFS=,; echo "${differ[*]}" | sed 's/,/, /g')" "$same"
done
exit $status
