#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# verilator --lint-only -Wall on every RTL module, at every parameter set the
# project builds.  Waivers, if any, live in rtl/lint.vlt with their reasons.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rtl="$root/rtl"
common=("$rtl/polardot_check.v" "$rtl/polardot_rom.v" "$rtl/polardot_cos.v" "$rtl/polardot_pipereg.v" "$rtl/polardot_mul.v"
        "$rtl/polardot_combine.v")
# The shell of polardot_pipe and polardot_polar (its output side is polardot_cart's too).
shell=("$rtl/polardot_outstage.v" "$rtl/polardot_shell.v")
# The cost study's arithmetic (docs/hardware.md).
study=("$rtl/polardot_combine_kim.v" "$rtl/polardot_combine_ikedo.v" "$rtl/polardot_combine_pts.v"
       "$rtl/polardot_combine_cart.v")
status=0
lint() {
  local what="$1"; shift
  if out="$(verilator --lint-only -Wall "$rtl/lint.vlt" "$@" 2>&1)"; then
    printf 'lint ok    %s\n' "$what"
  else
    printf 'lint FAIL  %s\n%s\n' "$what" "$out"
    status=1
  fi
}
for set in 12:12 8:8 10:14; do
  a="${set%%:*}"; c="${set##*:}"
  prom="$rtl/prom/polardot_cos_a${a}_c${c}.hex"
  params=(-GANGLE_W="$a" -GCOS_W="$c")
  lint "polardot_fig2    ANGLE_W=$a COS_W=$c" "${common[@]}" "$rtl/polardot_fig2.v" \
       --top-module polardot_fig2 "${params[@]}" -GPROM_FILE="\"$prom\""
  lint "polardot_pipe    ANGLE_W=$a COS_W=$c" "${common[@]}" "${shell[@]}" "$rtl/polardot_pipe.v" \
       --top-module polardot_pipe "${params[@]}" -GPROM_FILE="\"$prom\""
  lint "polardot_cos     ANGLE_W=$a COS_W=$c" "${common[@]}" --top-module polardot_cos \
       "${params[@]}" -GPROM_FILE="\"$prom\""
  lint "polardot_combine COS_W=$c" "${common[@]}" --top-module polardot_combine -GCOS_W="$c"
  for stages in 1 2 3; do
    for chunks in 1 2 3 4; do
      lint "polardot_combine COS_W=$c STAGES=$stages MUL_CHUNKS=$chunks" "${common[@]}" \
           --top-module polardot_combine -GCOS_W="$c" -GSTAGES=$stages -GMUL_CHUNKS=$chunks
    done
  done
  for formula in 2 3 5 7; do
    for one in 0 1; do
      lint "polardot_polar FORMULA=$formula ONE_PROM=$one ANGLE_W=$a COS_W=$c" "${common[@]}" \
           "${shell[@]}" "${study[@]}" "$rtl/polardot_polar.v" --top-module polardot_polar \
           "${params[@]}" -GFORMULA=$formula -GONE_PROM=$one -GPROM_FILE="\"$prom\""
    done
  done
  lint "polardot_paper_fast ANGLE_W=$a COS_W=$c" "${common[@]}" "${shell[@]}" "${study[@]}" \
       "$rtl/polardot_polar.v" "$rtl/polardot_paper_fast.v" --top-module polardot_paper_fast "${params[@]}" -GPROM_FILE="\"$prom\""
  lint "polardot_cart COS_W=$c" "${common[@]}" "${shell[@]}" "${study[@]}" "$rtl/polardot_cart.v" \
       --top-module polardot_cart -GCOS_W="$c"
done
lint "polardot_rom" "$rtl/polardot_check.v" "$rtl/polardot_rom.v" --top-module polardot_rom \
     -GMEM_FILE="\"$rtl/prom/polardot_cos_a12_c12.hex\""
lint "polardot_check" "$rtl/polardot_check.v" --top-module polardot_check
exit $status
