#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# polardot-video-sim --window under Xvfb: a screenshot of the screen
# (ImageMagick's import) holds the frame's PNG pixel for pixel where SDL
# centred the 640 x 480 window (no window manager, so no frame around it).
#   tb/video/window_screenshot.sh POLARDOT_VIDEO_SIM_EXE WORKDIR
set -euo pipefail
sim="$1"; dir="$2"
mkdir -p "$dir"
fw=640; fh=480; w=800; h=600
x=$(( (w - fw) / 2 )); y=$(( (h - fh) / 2 ))
xvfb-run -a -s "-screen 0 ${w}x${h}x24" bash -c "
  '$sim' --frames 1 --window --window-hold 2 --png '$dir/frame-%d.png' 2> '$dir/sim.log' &
  pid=\$!
  for i in \$(seq 1 100); do grep -q 'window ' '$dir/sim.log' 2>/dev/null && break; sleep 0.1; done
  sleep 0.5
  import -window root '$dir/screen.png'
  wait \$pid"
grep -q "PASS" "$dir/sim.log" || { cat "$dir/sim.log"; echo "window_screenshot: the run failed"; exit 1; }
grep "window " "$dir/sim.log"
convert "$dir/screen.png" -crop "${fw}x${fh}+${x}+${y}" +repage "$dir/crop.png"
differ=$(compare -metric AE "$dir/crop.png" "$dir/frame-0.png" null: 2>&1 || true)
echo "window_screenshot: $differ of $((fw * fh)) pixels differ between the screenshot and the PNG"
[ "$differ" = "0" ]
