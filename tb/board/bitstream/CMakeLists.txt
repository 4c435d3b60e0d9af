# SPDX-License-Identifier: Apache-2.0
# The bitstreams of the boards (board/bitstream.py: Yosys, nextpnr-ice40 with
# the board's .pcf, icepack, icetime; both timing reports must reach the PLL
# clock) and their simulation (board/bitstream_sim.py: icebox_vlog turns the
# routed .asc back into Verilog, tb_bitstream.v drives it through the UART
# pins in Icarus with Yosys's iCE40 cell models, every result against the
# golden model).  Each board's bitstream is built once, by the fixture
# board.bitstream_<board>, into build/board/<board>/ (where make bitstream
# puts it too).
#
#   make test:        board.bitstream_pytest (the scripts' parsers)
#   make tidy:        label "long" (CI, after make test): board.bitstream_hx8k
#                     (the build) and board.bitstream_sim_hx8k (a few
#                     vectors), about 90 s of a 2-core run that make test's
#                     15 minutes have no room for
#   make board-check: label "board": board.bitstream_full_<board>, the corner
#                     vectors and random ones, over 10^3 a board, 2 vvp each;
#                     board.bitstream_icebreaker-dvi (the video board's build)

# The tools, found here and put first on the scripts' PATH.  iceprog is only
# for make prog (board/prog.sh).
set(polardot_board_tools yosys nextpnr-ice40 icepack icetime icebox_vlog icepll iverilog vvp)
set(polardot_board_path "")
set(polardot_board_missing "")
foreach(tool IN LISTS polardot_board_tools)
  string(TOUPPER "POLARDOT_${tool}" var)
  string(REPLACE "-" "_" var "${var}")
  find_program(${var} ${tool})
  if(${var})
    get_filename_component(dir "${${var}}" DIRECTORY)
    list(APPEND polardot_board_path "${dir}")
  else()
    list(APPEND polardot_board_missing ${tool})
  endif()
endforeach()
find_program(POLARDOT_ICEPROG iceprog)
find_program(POLARDOT_PYTEST_BOARD NAMES pytest-3 pytest)
if(POLARDOT_PYTEST_BOARD)
  add_test(NAME board.bitstream_pytest
           COMMAND ${POLARDOT_PYTEST_BOARD} -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/board/tests)
endif()
if(polardot_board_missing)
  message(WARNING "board tests left out: not found: ${polardot_board_missing} "
                  "(apt-get install yosys nextpnr-ice40 fpga-icestorm iverilog)")
  return()
endif()
list(REMOVE_DUPLICATES polardot_board_path)
string(REPLACE ";" ":" polardot_board_path "${polardot_board_path}")
set(board_env "PATH=${polardot_board_path}:$ENV{PATH}")

set(board_py ${PROJECT_SOURCE_DIR}/board/bitstream.py)
set(board_sim_py ${PROJECT_SOURCE_DIR}/board/bitstream_sim.py)
set(board_golden --polardot-sim $<TARGET_FILE:polardot-sim>)

foreach(board IN ITEMS hx8k icebreaker)
  set(dir ${PROJECT_BINARY_DIR}/board/${board})
  add_test(NAME board.bitstream_${board}
           COMMAND python3 ${board_py} ${board} --out ${dir})
  set_tests_properties(board.bitstream_${board} PROPERTIES
                       TIMEOUT 900 COST 90 ENVIRONMENT "${board_env}"
                       FIXTURES_SETUP bitstream_${board})
  # The full run: the 760 corner vectors and 256 random ones, split over two
  # vvp processes, each a power-up of its own.
  add_test(NAME board.bitstream_full_${board}
           COMMAND python3 ${board_sim_py} ${board} --build ${dir} --out ${dir}/full
                   --corners --random 256 --seed 1 --jobs 2 ${board_golden})
  set_tests_properties(board.bitstream_full_${board} PROPERTIES
                       TIMEOUT 5400 LABELS board ENVIRONMENT "${board_env}"
                       FIXTURES_REQUIRED bitstream_${board})
endforeach()

# A few vectors through each bitstream: PROM1's first eight words, the
# first corners, random ones; on the HX8K RTS_N is raised for a while (the
# board must hold TX).  The long tests run the HX8K's (16 vectors; make
# tidy, in CI); the iCEBreaker's bitstream, built and simulated, is in make
# board-check with the full runs (label board).
foreach(board IN ITEMS hx8k icebreaker)
  set(dir ${PROJECT_BINARY_DIR}/board/${board})
  add_test(NAME board.bitstream_sim_${board}
           COMMAND python3 ${board_sim_py} ${board} --build ${dir} --out ${dir}/sim
                   --quick 8 --random 8 --seed 2 ${board_golden})
  set_tests_properties(board.bitstream_sim_${board} PROPERTIES
                       TIMEOUT 600 COST 80 ENVIRONMENT "${board_env}"
                       FIXTURES_REQUIRED bitstream_${board})
endforeach()
set_tests_properties(board.bitstream_icebreaker board.bitstream_sim_icebreaker PROPERTIES
                     LABELS board)
set_tests_properties(board.bitstream_hx8k board.bitstream_sim_hx8k PROPERTIES LABELS long)
set(dir ${PROJECT_BINARY_DIR}/board/hx8k)
# The bench can fail: bit 0 of PROM1's word 0 flipped in the .asc; the
# script's exit status is 0 only when results then differ from the golden model.
add_test(NAME board.bitstream_mutant_hx8k
         COMMAND python3 ${board_sim_py} hx8k --build ${dir} --out ${dir}/mutant
                 --quick 2 --mutate-prom ${board_golden})
set_tests_properties(board.bitstream_mutant_hx8k PROPERTIES
                     TIMEOUT 600 COST 70 ENVIRONMENT "${board_env}" LABELS board
                     FIXTURES_REQUIRED bitstream_hx8k)

# The video board (board/icebreaker-dvi/: rtl/polardot_video_board.v behind
# the DVI PMOD): its bitstream, nextpnr's and icetime's Fmax and the
# DSP-timed one (scripts/dsp_timing.py) against the 25.125 MHz pixel clock.
# Label board (make board-check): a build of about a minute and a half.  Not
# simulated from its .asc: icebox_vlog emits no SB_MAC16.
set(dir ${PROJECT_BINARY_DIR}/board/icebreaker-dvi)
add_test(NAME board.bitstream_icebreaker-dvi
         COMMAND python3 ${board_py} icebreaker-dvi --out ${dir})
set_tests_properties(board.bitstream_icebreaker-dvi PROPERTIES
                     TIMEOUT 900 COST 90 ENVIRONMENT "${board_env}" LABELS board)
