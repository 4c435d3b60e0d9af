#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# verilator --lint-only -Wall on every block of rtl/blocks.json at every width
# set it supports, and on the shared units (cosine unit, every formula's
# arithmetic at every STAGES x MUL_CHUNKS and (2) and (3) at KEEP across its
# range, ROM, range check, the AXI4-Stream wrapper's sideband and FIFO).  Waivers, if any, live in
# rtl/lint.vlt with their reasons.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rtl="$root/rtl"
blocks() { python3 "$root/scripts/blocks.py" "$@"; }
mapfile -t core < <(blocks fileset core)
mapfile -t study_files < <(blocks fileset study)
study=(polardot_combine_kim polardot_combine_ikedo polardot_combine_pts polardot_combine_cart)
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
# Every block at every width set, with its own parameters.
for block in $(blocks names); do
  mapfile -t files < <(blocks files "$block")
  mapfile -t params < <(blocks params "$block")
  top=$(blocks get "$block" top)
  angles=$(blocks get "$block" angles 2>/dev/null || echo true)
  for set in $(blocks width-sets "$block"); do
    a="${set%%:*}"; c="${set##*:}"
    g=(-GCOS_W="$c")
    [ "$angles" = false ] || g+=(-GANGLE_W="$a" -GPROM_FILE="\"$(blocks prom "$set")\"")
    for p in "${params[@]}"; do g+=(-G"$p"); done
    lint "$block ($top ${params[*]}) ANGLE_W=$a COS_W=$c" "${files[@]}" --top-module "$top" "${g[@]}"
  done
done
# The shared units alone.
for set in $(blocks width-sets); do
  a="${set%%:*}"; c="${set##*:}"
  lint "polardot_cos     ANGLE_W=$a COS_W=$c" "${core[@]}" --top-module polardot_cos \
       -GANGLE_W="$a" -GCOS_W="$c" -GPROM_FILE="\"$(blocks prom "$set")\""
  lint "polardot_combine COS_W=$c" "${core[@]}" --top-module polardot_combine -GCOS_W="$c"
  for stages in 1 2 3; do
    for chunks in 1 2 3 4; do
      for unit in polardot_combine "${study[@]}"; do
        lint "$unit COS_W=$c STAGES=$stages MUL_CHUNKS=$chunks" "${core[@]}" "${study_files[@]}" \
             --top-module "$unit" -GCOS_W="$c" -GSTAGES=$stages -GMUL_CHUNKS=$chunks
      done
    done
  done
  # The rounded products of (2) and (3), at both ends of KEEP's range and
  # around 0, unstaged and staged.
  for unit in polardot_combine_kim polardot_combine_ikedo; do
    for keep in $((2 - c)) -1 0 $((c - 1)); do
      for stages in 0 3; do
        lint "$unit COS_W=$c KEEP=$keep STAGES=$stages" "${core[@]}" "${study_files[@]}" \
             --top-module "$unit" -GCOS_W="$c" -GKEEP="$keep" -GSTAGES=$stages -GMUL_CHUNKS=3
      done
    done
  done
done
# The AXI4-Stream wrapper around each block with its sideband on and off
# (the manifest's axis_* blocks lint it at its defaults), and its FIFO alone.
mapfile -t axis_files < <(blocks files axis_pipe)
for config in "0 -GID_EN=1 -GID_W=3 -GUSER_EN=1 -GUSER_W=5 -GDEPTH=5" "1 -GLAST_EN=0" \
              "1 -GLAST_EN=0 -GUSER_EN=1 -GUSER_W=1 -GDEPTH=2" "2 -GID_EN=1 -GID_W=1"; do
  design=${config%% *}; side=${config#* }
  # shellcheck disable=SC2086  # $side is several options
  lint "polardot_axis DESIGN=$design $side" "${axis_files[@]}" --top-module polardot_axis \
       -GDESIGN="$design" -GPROM_FILE="\"$(blocks prom 12:12)\"" $side
done
lint "polardot_check_axis" "$rtl/polardot_check_axis.v" --top-module polardot_check_axis
for depth in 2 5 64; do
  lint "polardot_fifo DEPTH=$depth" "$rtl/polardot_check.v" "$rtl/polardot_check_axis.v" "$rtl/polardot_fifo.v" \
       --top-module polardot_fifo -GWIDTH=3 -GDEPTH=$depth
done
# The board (docs/board.md): polardot_board around each block at each width
# set, its units alone, and both board tops through the simulation wrapper
# with the PLL models (sim/board/), as polardot-board-sim builds them.
mapfile -t board_files < <(blocks fileset board)
for set in $(blocks width-sets); do
  a="${set%%:*}"; c="${set##*:}"
  for design in 0 1 2; do
    lint "polardot_board DESIGN=$design ANGLE_W=$a COS_W=$c" "${axis_files[@]}" "${board_files[@]}" \
         --top-module polardot_board -GDESIGN=$design -GANGLE_W="$a" -GCOS_W="$c" \
         -GPROM_FILE="\"$(blocks prom "$set")\""
  done
done
lint "polardot_board CLK_HZ=12000000 BAUD=115200 VEC_DEPTH=4" "${axis_files[@]}" "${board_files[@]}" \
     --top-module polardot_board -GCLK_HZ=12000000 -GBAUD=115200 -GVEC_DEPTH=4 \
     -GPROM_FILE="\"$(blocks prom 12:12)\""
for unit in polardot_uart_rx polardot_uart_tx; do
  for clocks in 4 5 16 1250; do
    lint "$unit CLKS_PER_BIT=$clocks" "$rtl/polardot_check_range.v" "$rtl/$unit.v" \
         --top-module "$unit" -GCLKS_PER_BIT=$clocks
  done
done
lint "polardot_por HOLD=2" "$rtl/polardot_check_range.v" "$rtl/polardot_por.v" --top-module polardot_por -GHOLD=2
for board in 0 1; do
  lint "polardot_board_pins BOARD=$board (board/icebreaker, board/hx8k)" "${axis_files[@]}" "${board_files[@]}" \
       "$root/board/icebreaker/polardot_icebreaker.v" "$root/board/hx8k/polardot_hx8k.v" \
       "$root/sim/board/SB_PLL40_CORE.v" "$root/sim/board/SB_PLL40_PAD.v" \
       "$root/sim/board/polardot_board_pins.v" --top-module polardot_board_pins -GBOARD=$board \
       -GPROM_FILE="\"$(blocks prom 12:12)\""
done
# The shader (docs/shader.md): each unit at the width sets, with its light
# per frame and (UNIT 0, 2) per pixel, at the parameters' edges; its units
# and the RAM alone.
mapfile -t shader_files < <(blocks fileset shader)
tables=(-GBUMP_FILE="\"$rtl/prom/polardot_shader_bump_b5_p8.hex\""
        -GSPEC_FILE="\"$rtl/prom/polardot_shader_spec_s10.hex\"")
for set in $(blocks width-sets); do
  a="${set%%:*}"; c="${set##*:}"
  for unit in 0 1 2; do
    for lh in 0 1; do
      [ "$unit" = 1 ] && [ "$lh" = 1 ] && continue
      lint "polardot_shader UNIT=$unit PIXEL_LH=$lh ANGLE_W=$a COS_W=$c" "${shader_files[@]}" \
           --top-module polardot_shader -GUNIT=$unit -GPIXEL_LH=$lh -GANGLE_W="$a" -GCOS_W="$c" \
           -GPERT_W=8 -GSPEC_A=8 -GPROM_FILE="\"$(blocks prom "$set")\"" "${tables[@]}"
    done
  done
done
for unit in 0 1 2; do
  lint "polardot_shader UNIT=$unit ANGLE_W=16 COS_W=16 BUMP_LOG2=8 PERT_W=16 SPEC_A=10" \
       "${shader_files[@]}" --top-module polardot_shader -GUNIT=$unit -GANGLE_W=16 -GCOS_W=16 \
       -GBUMP_LOG2=8 -GPERT_W=16 -GSPEC_A=10 -GPROM_FILE="\"/polardot/a16_c16.hex\"" "${tables[@]}"
  lint "polardot_shader UNIT=$unit ANGLE_W=4 COS_W=8 BUMP_LOG2=1 PERT_W=2 SPEC_A=4" \
       "${shader_files[@]}" --top-module polardot_shader -GUNIT=$unit -GANGLE_W=4 -GCOS_W=8 \
       -GBUMP_LOG2=1 -GPERT_W=2 -GSPEC_A=4 -GPROM_FILE="\"/polardot/a4_c8.hex\"" "${tables[@]}"
done
for width in 1 8 64; do
  lint "polardot_ram WIDTH=$width" "$rtl/polardot_check_range.v" "$rtl/polardot_ram.v" \
       --top-module polardot_ram -GWIDTH=$width -GADDR_W=4
done
lint "polardot_check_file" "$rtl/polardot_check_file.v" --top-module polardot_check_file -GFILE="\"/x\""
# The video board (docs/formats.md, "The video board"): its core at the
# defaults and at the edges of its own ranges, its units alone, and the
# iCEBreaker DVI top with the simulation models of the PLL and the I/O cell
# (sim/board/).
mapfile -t video_files < <(blocks fileset video)
video_tables=()
while IFS='=' read -r name path; do
  video_tables+=(-G"$name"="\"$path\"")
done < <(python3 -c 'import json, os, sys
m = json.load(open(sys.argv[1]))
for k, v in m["video"]["tables"].items():
    print("%s=%s" % (k, os.path.join(os.path.dirname(sys.argv[1]), v)))' "$rtl/blocks.json")
lint "polardot_video_board" "${video_files[@]}" --top-module polardot_video_board "${video_tables[@]}"
lint "polardot_video_board STEP=-4095 FIFO_LOG2=6 small raster" "${video_files[@]}" \
     --top-module polardot_video_board "${video_tables[@]}" -GALPHA_L=4095 -GBETA_L0=0 -GSTEP=-4095 \
     -GFIFO_LOG2=6 -GH_ACTIVE=8 -GH_FRONT=0 -GH_SYNC=1 -GH_BACK=0 -GV_ACTIVE=4 -GV_FRONT=0 \
     -GV_SYNC=1 -GV_BACK=0 -GCX=0 -GCY=3 -GR=256
lint "polardot_video_board STEP=4095 FIFO_LOG2=8" "${video_files[@]}" \
     --top-module polardot_video_board "${video_tables[@]}" -GSTEP=4095 -GFIFO_LOG2=8
for config in "" "-GH_ACTIVE=1 -GH_FRONT=0 -GH_SYNC=1 -GH_BACK=0 -GV_ACTIVE=1 -GV_FRONT=0 -GV_SYNC=1 -GV_BACK=0" \
              "-GH_ACTIVE=4093 -GH_FRONT=1 -GH_SYNC=1 -GH_BACK=1 -GHSYNC_POL=1 -GVSYNC_POL=1"; do
  # shellcheck disable=SC2086  # $config is several options
  lint "polardot_video_timing $config" "$rtl/polardot_check_range.v" "$rtl/polardot_video_timing.v" \
       --top-module polardot_video_timing $config
done
lint "polardot_sphere_src H_ACTIVE=4095 V_ACTIVE=4095 CX=4095 CY=4095 R=1" "$rtl/polardot_check_range.v" \
     "$rtl/polardot_check_file.v" "$rtl/polardot_ram.v" "$rtl/polardot_sphere_src.v" \
     --top-module polardot_sphere_src -GH_ACTIVE=4095 -GV_ACTIVE=4095 -GCX=4095 -GCY=4095 -GR=1 \
     -GLINE_FILE="\"/x/line.hex\"" -GASIN_FILE="\"/x/asin.hex\""
lint "polardot_dither4" "$rtl/polardot_dither4.v" --top-module polardot_dither4
lint "polardot_crc32" "$rtl/polardot_crc32.v" --top-module polardot_crc32
lint "polardot_icebreaker_dvi (board/icebreaker-dvi)" "${video_files[@]}" "$rtl/polardot_por.v" \
     "$root/board/icebreaker-dvi/polardot_icebreaker_dvi.v" "$root/sim/board/SB_PLL40_PAD.v" \
     "$root/sim/board/SB_IO.v" --top-module polardot_icebreaker_dvi "${video_tables[@]}"
lint "polardot_rom" "$rtl/polardot_check.v" "$rtl/polardot_rom.v" --top-module polardot_rom \
     -GMEM_FILE="\"$(blocks prom 12:12)\""
lint "polardot_check" "$rtl/polardot_check.v" --top-module polardot_check
exit $status
