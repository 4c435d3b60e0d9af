# SPDX-License-Identifier: Apache-2.0
# Simulation of the Verilated blocks, in rooms (docs/architecture.md):
#   vectors/  reading, generating and formatting angle vectors   polardot_vectors
#   check/    the scoreboard: results against the models         polardot_check
#   harness/  the Verilated adapters and the pin-driving loop    polardot_harness
#   cli/      polardot-sim: its options, summary and main        polardot_cli
#   bench/    polardot-bench and its variants                    polardot_bench
#   verify/   polardot-verify, the exhaustive sweep              polardot_verify
#   systemc/  polardot-sim-sc and the TLM-2.0 targets
#   shade/    the shader Verilated and its driver                polardot_shade_sim
#   video/    the video board's core Verilated, its beam checks  polardot_video_sim
# Headers are included by room: "harness/stream.hpp".

# polardot_sim_library(NAME SOURCES... LINKS targets...)
function(polardot_sim_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;LINKS")
  add_library(${name} STATIC ${arg_SOURCES})
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/sim>)
  target_link_libraries(${name} PUBLIC ${arg_LINKS} PRIVATE $<BUILD_INTERFACE:polardot_warnings>)
endfunction()

# A tool of a room: its main, the room's library, the models it runs.
function(polardot_sim_tool name main)
  add_executable(${name} ${main})
  target_link_libraries(${name} PRIVATE ${ARGN} CLI11::CLI11 polardot_warnings)
  install(TARGETS ${name} RUNTIME DESTINATION bin)
endfunction()

add_subdirectory(vectors)
add_subdirectory(check)
add_subdirectory(harness)
add_subdirectory(cli)
add_subdirectory(uart)
# The rooms below need Verilated models (rtl/), which the fuzz build has not.
if(TARGET polardot_vmodels)
  add_subdirectory(bench)
  add_subdirectory(verify)
  add_subdirectory(systemc)
  add_subdirectory(board)
  add_subdirectory(shade)
  add_subdirectory(video)
endif()

# Everything of sim/ for the tests (tb/).
add_library(polardot_sim INTERFACE)
target_link_libraries(polardot_sim INTERFACE polardot_cli polardot_harness polardot_check
                      polardot_vectors $<TARGET_NAME_IF_EXISTS:polardot_bench>
                      $<TARGET_NAME_IF_EXISTS:polardot_verify>)
