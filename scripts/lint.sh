#!/usr/bin/env bash
# verilator --lint-only -Wall on every RTL module, at every parameter set the
# project builds.  Waivers, if any, live in rtl/lint.vlt with their reasons.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rtl="$root/rtl"
common=("$rtl/polardot_rom.v" "$rtl/polardot_cos.v" "$rtl/polardot_combine.v")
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
  lint "polardot_pipe    ANGLE_W=$a COS_W=$c" "${common[@]}" "$rtl/polardot_pipe.v" \
       --top-module polardot_pipe "${params[@]}" -GPROM_FILE="\"$prom\""
  lint "polardot_cos     ANGLE_W=$a COS_W=$c" "${common[@]}" --top-module polardot_cos \
       "${params[@]}" -GPROM_FILE="\"$prom\""
  lint "polardot_combine COS_W=$c" "${common[@]}" --top-module polardot_combine -GCOS_W="$c"
done
lint "polardot_rom" "$rtl/polardot_rom.v" --top-module polardot_rom
exit $status
