#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# polardot-shade --window under Xvfb: a screenshot of the screen (ImageMagick's
# import) holds the frame's PNG pixel for pixel where SDL centred the window
# (no window manager, so no frame around it).
#   tb/shade/window_screenshot.sh POLARDOT_SHADE_EXE WORKDIR
set -euo pipefail
shade="$1"; dir="$2"
mkdir -p "$dir"
size=64; w=320; h=240
x=$(( (w - size) / 2 )); y=$(( (h - size) / 2 ))
xvfb-run -a -s "-screen 0 ${w}x${h}x24" bash -c "
  '$shade' --size $size --window --window-hold 2 -o '$dir/frame.png' 2> '$dir/shade.log' &
  pid=\$!
  for i in \$(seq 1 60); do grep -q 'window ' '$dir/shade.log' 2>/dev/null && break; sleep 0.1; done
  sleep 0.5
  import -window root '$dir/screen.png'
  wait \$pid"
grep -q "PASS" "$dir/shade.log" || { cat "$dir/shade.log"; echo "window_screenshot: the run failed"; exit 1; }
convert "$dir/screen.png" -crop "${size}x${size}+${x}+${y}" +repage "$dir/crop.png"
differ=$(compare -metric AE "$dir/crop.png" "$dir/frame.png" null: 2>&1 || true)
echo "window_screenshot: $differ of $((size * size)) pixels differ between the screenshot and the PNG"
[ "$differ" = "0" ]
