#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Synthesize the blocks for iCE40 with Debian's Yosys (synth_ice40) and print
# their resources side by side.  With --check, fail unless each block's PROM1
# copies landed in SB_RAM40_4K block RAM with the table loaded, no latch was
# inferred, and Yosys' `check -assert` found no problem (multiple drivers,
# combinational loops, undriven wires).
#
#   synth/synth.sh [--check] [--out DIR] [--top polardot_fig2|polardot_pipe]...
#                  [--angle-w A --cos-w C]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$root/build/synth"
check=0
angle_w=12
cos_w=12
tops=()
while [ $# -gt 0 ]; do
  case "$1" in
    --check) check=1 ;;
    --out) out="$2"; shift ;;
    --top) tops+=("$2"); shift ;;
    --angle-w) angle_w="$2"; shift ;;
    --cos-w) cos_w="$2"; shift ;;
    *) echo "synth.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[ ${#tops[@]} -gt 0 ] || tops=(polardot_fig2 polardot_pipe)
command -v yosys >/dev/null || { echo "synth.sh: yosys not found (apt-get install yosys)" >&2; exit 2; }
mkdir -p "$out"
rtl="$root/rtl"
prom="$rtl/prom/polardot_cos_a${angle_w}_c${cos_w}.hex"
[ -f "$prom" ] || { echo "synth.sh: no PROM table $prom (make prom)" >&2; exit 2; }

# PROM1 copies per block: one cosine unit in the Fig. 2 block, three in the pipe.
copies() { case "$1" in polardot_pipe) echo 3 ;; *) echo 1 ;; esac; }

fail=0
declare -A lut carry ff ram mac
for top in "${tops[@]}"; do
  tag="${top#polardot_}_a${angle_w}_c${cos_w}_ice40"
  log="$out/$tag.log"
  stat="$out/$tag.stat.txt"
  netlist="$out/$tag.v"
  yosys -q -l "$log" -p "
    read_verilog -defer $rtl/polardot_check.v $rtl/polardot_rom.v $rtl/polardot_cos.v $rtl/polardot_pipereg.v $rtl/polardot_mul.v $rtl/polardot_combine.v $rtl/polardot_outstage.v $rtl/polardot_shell.v $rtl/$top.v
    chparam -set ANGLE_W $angle_w -set COS_W $cos_w -set PROM_FILE \"$prom\" $top
    hierarchy -top $top
    synth_ice40 -top $top
    check -assert
    tee -q -o $stat stat
    write_verilog -noattr $netlist
  " >/dev/null
  cell() { awk -v c="$1" '$1 == c { n = $2 } END { print n + 0 }' "$stat"; }
  lut[$top]=$(cell SB_LUT4)
  carry[$top]=$(cell SB_CARRY)
  ff[$top]=$(awk '$1 ~ /^SB_DFF/ { n += $2 } END { print n + 0 }' "$stat")
  ram[$top]=$(cell SB_RAM40_4K)
  mac[$top]=$(cell SB_MAC16)
  if [ "$check" = 1 ]; then
    words=$(( 1 << (angle_w - 2) ))
    need=$(( $(copies "$top") * ((words * cos_w + 4095) / 4096) ))
    if [ "${ram[$top]}" -lt "$need" ]; then
      echo "FAIL $top: PROM1 not in block RAM: ${ram[$top]} SB_RAM40_4K, need $need"; fail=1
    fi
    if grep -q 'Latch inferred' "$log"; then
      echo "FAIL $top: latch inferred:"; grep 'Latch inferred' "$log"; fail=1
    fi
    if [ "$(cell '$dlatch') $(cell '$_DLATCH_P_') $(cell '$_DLATCH_N_')" != "0 0 0" ]; then
      echo "FAIL $top: latch cells in the netlist"; fail=1
    fi
    if ! grep -Eq "\.INIT_[0-9A-F]\(256'h0*[1-9a-f]" "$netlist"; then
      echo "FAIL $top: SB_RAM40_4K INIT is empty: PROM_FILE was not loaded"; fail=1
    fi
    [ "$fail" = 0 ] && echo "synth check ok: $top: PROM1 in ${ram[$top]} SB_RAM40_4K ($need needed), table loaded, no latches, check -assert clean"
  fi
done

echo "iCE40 resources, ANGLE_W=$angle_w COS_W=$cos_w (yosys synth_ice40, $(yosys -V | cut -d' ' -f2)); logs in $out"
printf '  %-12s' ""; for top in "${tops[@]}"; do printf ' %15s' "$top"; done; echo
for row in SB_LUT4 SB_CARRY flip-flops SB_RAM40_4K SB_MAC16; do
  printf '  %-12s' "$row"
  for top in "${tops[@]}"; do
    case "$row" in
      SB_LUT4) v=${lut[$top]} ;; SB_CARRY) v=${carry[$top]} ;; flip-flops) v=${ff[$top]} ;;
      SB_RAM40_4K) v=${ram[$top]} ;; SB_MAC16) v=${mac[$top]} ;;
    esac
    printf ' %15s' "$v"
  done
  echo
done
printf '  %-12s' "clocks/result"; for top in "${tops[@]}"; do case "$top" in polardot_pipe) v=1 ;; *) v=3 ;; esac; printf ' %15s' "$v"; done; echo
exit $fail
