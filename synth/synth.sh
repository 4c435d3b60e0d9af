#!/usr/bin/env bash
# Synthesize the Fig. 2 block for iCE40 with Debian's Yosys (synth_ice40) and
# print its resources.  With --check, fail unless PROM1 landed in
# SB_RAM40_4K block RAM with the table loaded, no latch was inferred, and
# Yosys' `check -assert` found no problem (multiple drivers, loops, ...).
#
#   synth/synth.sh [--check] [--out DIR] [--angle-w A --cos-w C]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$root/build/synth"
check=0
angle_w=12
cos_w=12
while [ $# -gt 0 ]; do
  case "$1" in
    --check) check=1 ;;
    --out) out="$2"; shift ;;
    --angle-w) angle_w="$2"; shift ;;
    --cos-w) cos_w="$2"; shift ;;
    *) echo "synth.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
command -v yosys >/dev/null || { echo "synth.sh: yosys not found (apt-get install yosys)" >&2; exit 2; }
mkdir -p "$out"
rtl="$root/rtl"
tag="fig2_a${angle_w}_c${cos_w}_ice40"
prom="$rtl/prom/polardot_cos_a${angle_w}_c${cos_w}.hex"
[ -f "$prom" ] || { echo "synth.sh: no PROM table $prom (make prom)" >&2; exit 2; }
log="$out/$tag.log"
stat="$out/$tag.stat.txt"
netlist="$out/$tag.v"

yosys -q -l "$log" -p "
  read_verilog -defer $rtl/polardot_rom.v $rtl/polardot_cos.v $rtl/polardot_combine.v $rtl/polardot_fig2.v
  chparam -set ANGLE_W $angle_w -set COS_W $cos_w -set PROM_FILE \"$prom\" polardot_fig2
  hierarchy -top polardot_fig2
  synth_ice40 -top polardot_fig2
  check -assert
  tee -q -o $stat stat
  write_verilog -noattr $netlist
" >/dev/null

cell() { awk -v c="$1" '$1 == c { n = $2 } END { print n + 0 }' "$stat"; }
echo "polardot_fig2 ANGLE_W=$angle_w COS_W=$cos_w on iCE40 (yosys synth_ice40, $(yosys -V | cut -d' ' -f2))"
printf '  %-12s %6s\n' SB_LUT4 "$(cell SB_LUT4)" SB_CARRY "$(cell SB_CARRY)" \
  "flip-flops" "$(awk '$1 ~ /^SB_DFF/ { n += $2 } END { print n + 0 }' "$stat")" \
  SB_RAM40_4K "$(cell SB_RAM40_4K)" SB_MAC16 "$(cell SB_MAC16)"
echo "  log: $log"

if [ "$check" = 1 ]; then
  fail=0
  words=$(( 1 << (angle_w - 2) ))
  need=$(( (words * cos_w + 4095) / 4096 ))
  got=$(cell SB_RAM40_4K)
  if [ "$got" -lt "$need" ]; then
    echo "FAIL: PROM1 not in block RAM: $got SB_RAM40_4K, need $need"; fail=1
  fi
  if grep -q 'Latch inferred' "$log"; then
    echo "FAIL: latch inferred:"; grep 'Latch inferred' "$log"; fail=1
  fi
  if [ "$(cell '$dlatch') $(cell '$_DLATCH_P_') $(cell '$_DLATCH_N_')" != "0 0 0" ]; then
    echo "FAIL: latch cells in the netlist"; fail=1
  fi
  # The table is in the RAM: some INIT word is not all zero.
  if ! grep -Eq "\.INIT_[0-9A-F]\(256'h0*[1-9a-f]" "$netlist"; then
    echo "FAIL: SB_RAM40_4K INIT is empty: PROM_FILE was not loaded"; fail=1
  fi
  [ "$fail" = 0 ] && echo "synth check ok: PROM1 in $got SB_RAM40_4K, table loaded, no latches, check -assert clean"
  exit $fail
fi
