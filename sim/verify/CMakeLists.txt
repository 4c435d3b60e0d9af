# SPDX-License-Identifier: Apache-2.0
# polardot-verify: every distinct input of the pipelined block, sharded and
# restartable (docs/performance.md).
polardot_sim_library(polardot_verify SOURCES exhaustive.cpp LINKS polardot_vectors polardot_common)
# The sweep runs the bench's loop (bench/bench_loops.hpp) on each unit.
polardot_sim_tool(polardot-verify polardot_verify.cpp polardot_verify polardot_bench polardot_harness
                  polardot_vmodels)

# The identity of each block's RTL, in every shard log and summary: a run
# resumed or merged from logs of other RTL is refused.  It is the first 16
# hex digits of a SHA-256 over "<sha256>  <path>" lines of the block's files
# (rtl/blocks.json); an edit to one of them reconfigures the build.
foreach(block fig2 pipe)
  polardot_block_sources(files ${block})
  set(lines "")
  foreach(f IN LISTS files)
    file(SHA256 ${f} digest)
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${f})
    string(APPEND lines "${digest}  ${rel}\n")
  endforeach()
  string(SHA256 id "${lines}")
  string(SUBSTRING ${id} 0 16 id)
  string(TOUPPER ${block} BLOCK)
  target_compile_definitions(polardot-verify PRIVATE POLARDOT_RTL_ID_${BLOCK}="${id}")
  set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${files})
endforeach()
