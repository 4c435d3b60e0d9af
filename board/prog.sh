#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Program a board with its bitstream (make prog BOARD=icebreaker|hx8k|icebreaker-dvi):
# iceprog (Debian's fpga-icestorm) writes build/board/BOARD/polardot_BOARD.bin,
# made by board/bitstream.py (make bitstream), into the board's SPI flash
# through its FT2232H (interface A on both boards), or with --sram straight
# into the FPGA's configuration memory (lost at power-off; the HX8K
# breakout's jumpers must then be set for SRAM programming, as Lattice's
# user guide of the board shows).
#
#   board/prog.sh BOARD [--sram] [--bin FILE] [-- iceprog options...]
#
# Refuses a bitstream whose build did not meet timing (its .summary.json).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
board="${1:-}"
case "$board" in
  icebreaker|hx8k|icebreaker-dvi) shift ;;
  *) echo "prog.sh: usage: board/prog.sh icebreaker|hx8k|icebreaker-dvi [--sram] [--bin FILE] [-- iceprog options]" >&2; exit 2 ;;
esac
bin="$root/build/board/$board/polardot_$board.bin"
opts=()
while [ $# -gt 0 ]; do
  case "$1" in
    --sram) opts+=(-S) ;;
    --bin) bin="$2"; shift ;;
    --) shift; opts+=("$@"); break ;;
    *) echo "prog.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
command -v iceprog >/dev/null || { echo "prog.sh: iceprog not found (apt-get install fpga-icestorm)" >&2; exit 2; }
[ -f "$bin" ] || { echo "prog.sh: no $bin (make bitstream BOARD=$board)" >&2; exit 2; }
summary="${bin%.bin}.summary.json"
if [ -f "$summary" ]; then
  python3 -c 'import json, sys
s = json.load(open(sys.argv[1]))
if not s.get("passed"):
    sys.exit("prog.sh: %s did not meet timing: %s" % (sys.argv[1], "; ".join(s.get("problems", []))))
print("prog.sh: %s, PLL %.3f MHz, %s" % (s["board"], s["pll"]["exact_mhz"],
      "UART %d baud" % s["baud"] if s.get("baud") else "no UART"))' "$summary"
fi
echo "prog.sh: iceprog ${opts[*]} $bin" >&2
exec iceprog "${opts[@]}" "$bin"
