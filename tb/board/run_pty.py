#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The board top in Verilator, end to end through a pty (docs/board.md,
"Without a board").

  stream:   polardot-board-sim --board B, then polardot-uart --device <its pty>
            on random vectors and the corners (or --input FILE); passes when polardot-uart exits 0
            with every result (it checks each against the golden model), its
            CSV equals polardot-sim's for the same vectors (or --expected), the board's counters
            are as expected and the bridge saw no framing error.
  frames:   raw frames written to the pty by this script: a good vector, a bad
            check byte, a short frame, a stray byte and a status query; the
            replies must be exactly the frames of docs/formats.md (built here
            by board/frames.py, not by the C++ tools).

Exit status 0 on a pass, 1 on a failure (printed), 2 on bad use."""

import argparse
import json
import os
import select
import subprocess
import sys
import termios
import time
import tty

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "board"))
import frames  # noqa: E402  (board/frames.py)


def start_bridge(args, summary):
    cmd = [args.bridge, "--board", args.board, "--summary-json", summary, "--seed", str(args.seed)]
    if args.rts_pause:
        cmd += ["--rts-pause", str(args.rts_pause)]
    if args.ignore_cts:
        cmd += ["--ignore-cts"]
    bridge = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    path = bridge.stdout.readline().strip()
    if not path.startswith("/dev/"):
        bridge.kill()
        raise SystemExit("run_pty.py: polardot-board-sim printed no pty: " + bridge.communicate()[1])
    return bridge, path


def stop_bridge(bridge, summary):
    bridge.terminate()
    _, err = bridge.communicate(timeout=30)
    sys.stderr.write(err)
    with open(summary) as f:
        return bridge.returncode, json.load(f)


def fail(msg):
    print("run_pty.py: FAIL: " + msg)
    return 1


def run_stream(args, work):
    bridge, path = start_bridge(args, os.path.join(work, "bridge.json"))
    out_csv = os.path.join(work, "uart.csv")
    uart_json = os.path.join(work, "uart.json")
    if args.input:
        vectors = [args.input, "--units", args.units]
    else:
        vectors = ["--random", str(args.random), "--seed", str(args.seed)]
        if not args.no_corners:
            vectors.append("--corners")
    cmd = [args.uart, "--device", path] + vectors + [
           "--output", out_csv, "--summary-json", uart_json,
           "--window", str(args.window), "--timeout", "10"]
    if args.pause_reads:
        cmd += ["--pause-reads", args.pause_reads]
    if args.retries is not None:
        cmd += ["--retries", str(args.retries)]
    print("run_pty.py: " + " ".join(cmd), flush=True)
    uart = subprocess.run(cmd, timeout=args.time_limit)
    rc_bridge, bridge_summary = stop_bridge(bridge, os.path.join(work, "bridge.json"))
    if uart.returncode != 0:
        return fail(f"polardot-uart exited {uart.returncode}")
    if rc_bridge != 0 or bridge_summary["framing_errors"] != 0:
        return fail(f"polardot-board-sim exited {rc_bridge}: {bridge_summary}")
    with open(uart_json) as f:
        summary = json.load(f)
    ref_csv = args.expected or os.path.join(work, "sim.csv")
    if not args.expected:
        subprocess.run([args.sim] + vectors + ["--output", ref_csv], check=True,
                       stderr=subprocess.DEVNULL)
    with open(out_csv) as a, open(ref_csv) as b:
        if a.read() != b.read():
            return fail(f"{out_csv} differs from polardot-sim's {ref_csv}")
    board = summary["board_counters"]
    if args.expect_overflow:
        if board["overflows"] == 0 or summary["resent"] == 0:
            return fail(f"expected overflows and resends (--ignore-cts), got {board}, "
                        f"resent {summary['resent']}")
    elif any(board.values()) or summary["resent"] != 0:
        return fail(f"the board counted errors or vectors were resent: {board}, "
                    f"resent {summary['resent']}")
    if args.rts_pause and bridge_summary["rts_high_clocks"] == 0:
        return fail("--rts-pause gave no RTS pause")
    print(f"run_pty.py: PASS: {summary['results']} results over {path}, board counters {board}, "
          f"resent {summary['resent']}, RTS high {bridge_summary['rts_high_clocks']} clocks, "
          f"CTS high {bridge_summary['cts_high_clocks']} clocks")
    return 0


def exchange(fd, data, want, seconds=5.0):
    os.write(fd, bytes(data))
    got = b""
    end = time.time() + seconds
    while len(got) < want and time.time() < end:
        ready, _, _ = select.select([fd], [], [], 0.1)
        if ready:
            got += os.read(fd, 256)
    return list(got)


def run_frames(args, work):
    bridge, path = start_bridge(args, os.path.join(work, "bridge.json"))
    fd = os.open(path, os.O_RDWR | os.O_NOCTTY)
    tty.setraw(fd)
    termios.tcflush(fd, termios.TCIOFLUSH)
    good = (0, 1024, 512, 2048)  # docs/formats.md's example: result 0
    cases = [
        ("a good vector", frames.vector_frame(5, good), frames.result_frame(5, 0)),
        ("a bad check byte", frames.corrupt(frames.vector_frame(6, good)), frames.notice_frame(6, 1)),
        ("a short frame", frames.vector_frame(7, good)[:4], []),
        ("the frame after it", frames.vector_frame(8, (1, 2, 3, 4)),
         frames.notice_frame(7, 2) + frames.result_frame(8, 4094)),
        ("a stray byte", [0x11], []),
        ("a status query", frames.query_frame(9), frames.notice_frame(9, 0, [0, 1, 1, 1, 0])),
    ]
    status = 0
    for name, sent, expected in cases:
        got = exchange(fd, sent, len(expected), 2.0 if expected else 0.3)
        line = f"{name}: sent {bytes(sent).hex(' ')}, got {bytes(got).hex(' ')}"
        if got != expected:
            status = fail(line + f", expected {bytes(expected).hex(' ')}")
        else:
            print("run_pty.py: ok   " + line)
    os.close(fd)
    rc_bridge, _ = stop_bridge(bridge, os.path.join(work, "bridge.json"))
    if rc_bridge != 0:
        status = fail(f"polardot-board-sim exited {rc_bridge}")
    return status


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("mode", choices=["stream", "frames"])
    p.add_argument("--bridge", required=True, help="polardot-board-sim")
    p.add_argument("--uart", help="polardot-uart (stream)")
    p.add_argument("--sim", help="polardot-sim (stream: the reference CSV)")
    p.add_argument("--board", required=True, choices=["icebreaker", "hx8k"])
    p.add_argument("--work", required=True, help="a directory for the run's files")
    p.add_argument("--input", help="stream: a CSV of vectors instead of --random and the corners")
    p.add_argument("--units", default="code", help="the --input file's units")
    p.add_argument("--expected", help="stream: the CSV the results must equal (else polardot-sim's)")
    p.add_argument("--random", type=int, default=500)
    p.add_argument("--no-corners", action="store_true", help="stream: random vectors only")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--window", type=int, default=16)
    p.add_argument("--pause-reads", default="")
    p.add_argument("--retries", type=int)
    p.add_argument("--rts-pause", type=float, default=0.0)
    p.add_argument("--ignore-cts", action="store_true")
    p.add_argument("--expect-overflow", action="store_true")
    p.add_argument("--time-limit", type=float, default=600)
    args = p.parse_args(argv)
    os.makedirs(args.work, exist_ok=True)
    if args.mode == "stream":
        if not args.uart or not args.sim:
            p.error("stream needs --uart and --sim")
        return run_stream(args, args.work)
    return run_frames(args, args.work)


if __name__ == "__main__":
    sys.exit(main())
