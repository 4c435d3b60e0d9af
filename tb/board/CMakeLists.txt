# SPDX-License-Identifier: Apache-2.0
# The board tests (docs/board.md, "Without a board"): the board tops in
# Verilator bridged to a pty (polardot-board-sim), here, and the bitstream
# flow and its simulation (bitstream/).  Tests labelled "board" are the full
# check, `make board-check`; `make test` runs the others.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(run_pty ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_pty.py)
set(pty_work ${PROJECT_BINARY_DIR}/board-pty)

# polardot_pty_test(NAME MODE BOARD [LABELS ...] [TIMEOUT s] ARGS ...)
function(polardot_pty_test name mode board)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "TIMEOUT" "LABELS;ARGS")
  set(tools --bridge $<TARGET_FILE:polardot-board-sim>)
  if(mode STREQUAL "stream")
    list(APPEND tools --uart $<TARGET_FILE:polardot-uart> --sim $<TARGET_FILE:polardot-sim>)
  endif()
  add_test(NAME board.${name}
           COMMAND ${run_pty} ${mode} ${tools} --board ${board} --work ${pty_work}/${name}
                   ${arg_ARGS})
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 300)
  endif()
  set_tests_properties(board.${name} PROPERTIES LABELS "pty;${arg_LABELS}" TIMEOUT ${arg_TIMEOUT})
endfunction()

foreach(board IN ITEMS icebreaker hx8k)
  # Raw frames: a good vector, a bad check byte, a short frame, a stray
  # byte, a status query, each reply byte for byte.
  polardot_pty_test(pty_frames_${board} frames ${board})
endforeach()
# polardot-uart end to end, the host pausing its reads; on the HX8K the
# host's RTS pauses the board's transmitter too, and CTS holds the host.
polardot_pty_test(pty_stream_icebreaker stream icebreaker
                  ARGS --random 400 --seed 11 --pause-reads 40:30)
polardot_pty_test(pty_stream_hx8k stream hx8k
                  ARGS --random 400 --seed 12 --no-corners --pause-reads 40:30 --rts-pause 0.02)
# docs/board.md's example: examples/vectors_deg.csv through the iCEBreaker
# top, its CSV equal to examples/vectors_deg.expected.csv.
polardot_pty_test(pty_example stream icebreaker
                  ARGS --input ${PROJECT_SOURCE_DIR}/examples/vectors_deg.csv --units deg
                       --expected ${PROJECT_SOURCE_DIR}/examples/vectors_deg.expected.csv)
# What the flow control is for: a window of 32 with CTS ignored while RTS
# pauses the board overflows its vector FIFO; the board drops and reports
# those vectors (notice 4), polardot-uart resends them, and still every
# result comes and matches.
polardot_pty_test(pty_overflow_hx8k stream hx8k
                  ARGS --random 400 --seed 13 --no-corners --window 32 --rts-pause 0.02 --ignore-cts
                       --retries 100
                       --expect-overflow)
# The full check: 10^4 vectors through each board.
polardot_pty_test(pty_stream_full_icebreaker stream icebreaker LABELS board TIMEOUT 1200
                  ARGS --random 10000 --seed 21 --pause-reads 500:200)
polardot_pty_test(pty_stream_full_hx8k stream hx8k LABELS board TIMEOUT 1200
                  ARGS --random 10000 --seed 22 --pause-reads 500:200 --rts-pause 0.01)

add_subdirectory(bitstream)
