# SPDX-License-Identifier: Apache-2.0
# polardot-board-sim: each board top (board/icebreaker/, board/hx8k/) in
# Verilator with the PLL bypassed (SB_PLL40_*.v here), its UART bridged to a
# pty.  Each top is built with the clock and baud rate of its bitstream
# (board/boards.json), so that it has the bitstream's clocks per bit.

set(board_json ${PROJECT_SOURCE_DIR}/board/boards.json)
set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${board_json})
file(READ ${board_json} boards)

# polardot_board_clock(OUT_HZ OUT_BAUD BOARD): the board's PLL clock in Hz
# (clk_mhz, which may have decimals) and its baud rate.
function(polardot_board_clock out_hz out_baud board)
  string(JSON mhz GET "${boards}" ${board} clk_mhz)
  string(JSON baud GET "${boards}" ${board} baud)
  string(REGEX MATCH "^([0-9]+)(\\.([0-9]*))?$" ok "${mhz}")
  if(NOT ok)
    message(FATAL_ERROR "board/boards.json: ${board}.clk_mhz '${mhz}' is not a number")
  endif()
  set(whole "${CMAKE_MATCH_1}")
  set(frac "${CMAKE_MATCH_3}000000")
  string(SUBSTRING "${frac}" 0 6 frac)
  string(REGEX REPLACE "^0+([0-9])" "\\1" frac "${frac}")
  math(EXPR hz "${whole} * 1000000 + ${frac}")
  set(${out_hz} ${hz} PARENT_SCOPE)
  set(${out_baud} ${baud} PARENT_SCOPE)
endfunction()

polardot_block_sources(block_files axis_fig2)
_polardot_json_list(board_files filesets board)
list(TRANSFORM board_files PREPEND ${PROJECT_SOURCE_DIR}/rtl/)
set(sources ${block_files} ${board_files}
    ${PROJECT_SOURCE_DIR}/board/icebreaker/polardot_icebreaker.v
    ${PROJECT_SOURCE_DIR}/board/hx8k/polardot_hx8k.v
    ${CMAKE_CURRENT_SOURCE_DIR}/SB_PLL40_CORE.v ${CMAKE_CURRENT_SOURCE_DIR}/SB_PLL40_PAD.v
    ${CMAKE_CURRENT_SOURCE_DIR}/polardot_board_pins.v)
list(REMOVE_DUPLICATES sources)

polardot_model_library(polardot_board_models)
set(clock_defs "")
set(index 0)
foreach(board IN ITEMS icebreaker hx8k)
  polardot_board_clock(hz baud ${board})
  math(EXPR clocks_per_bit "(${hz} + ${baud} / 2) / ${baud}")
  string(TOUPPER ${board} upper)
  list(APPEND clock_defs POLARDOT_${upper}_CLKS_PER_BIT=${clocks_per_bit})
  set(trace "")
  if(POLARDOT_TRACE)
    set(trace TRACE)
  endif()
  verilate(polardot_board_models
    SOURCES ${sources}
    TOP_MODULE polardot_board_pins
    PREFIX Vboard_${board}
    ${trace}
    VERILATOR_ARGS -O3 --x-assign fast --timescale 1ns/1ns
        -GBOARD=${index} -GCLK_HZ=${hz} -GBAUD=${baud}
        "-GPROM_FILE=\"${PROJECT_SOURCE_DIR}/rtl/prom/polardot_cos_a12_c12.hex\"")
  polardot_unity_model(polardot_board_models Vboard_${board})
  math(EXPR index "${index} + 1")
endforeach()

polardot_sim_library(polardot_board_link SOURCES pty_link.cpp LINKS polardot_common)
polardot_sim_tool(polardot-board-sim polardot_board_sim.cpp polardot_board_link
                  polardot_board_models polardot_harness polardot_common)
target_compile_definitions(polardot-board-sim PRIVATE ${clock_defs})
target_link_libraries(polardot-board-sim PRIVATE util)  # openpty
