#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Regenerate docs/wave.png: GTKWave showing a real trace of the current RTL
# with the Fig. 2 view (rtl/polardot_fig2.gtkw), under a virtual X server.
#   scripts/wave-screenshot.sh BUILD_DIR
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
for tool in Xvfb gtkwave import; do
  command -v "$tool" >/dev/null || { echo "wave-screenshot: needs $tool (apt-get install xvfb gtkwave imagemagick)" >&2; exit 2; }
done
shot="$build/wave-shot"
mkdir -p "$shot"
trace="$shot/wave.vcd"
"$build/polardot-sim" --random 40 --seed 7 --stall-in 0.2 --stall-out 0.3 --burst 2 \
  --vcd "$trace" 2>/dev/null
display=":$(( 90 + RANDOM % 9 ))"
Xvfb "$display" -screen 0 1600x1560x24 >/dev/null 2>&1 &
xvfb=$!
trap 'kill $gtk $xvfb 2>/dev/null || true' EXIT
sleep 1
# Opened by its bare name, so the title bar shows no path of this machine.
cp "$root/rtl/polardot_fig2.gtkw" "$shot/"
(cd "$shot" && DISPLAY="$display" exec gtkwave -a polardot_fig2.gtkw wave.vcd >/dev/null 2>&1) &
gtk=$!
sleep 4
DISPLAY="$display" import -window root "$root/docs/wave.png"
echo "wrote docs/wave.png from $trace"
