# SPDX-License-Identifier: Apache-2.0
# polardot-bench: results per second of the golden model and the Verilated
# blocks (docs/performance.md), and the pipelined block built with other
# Verilator and compiler options, for `make bench` only (not built by
# default): scripts/bench.py times each with the same loops.
polardot_sim_library(polardot_bench SOURCES bench_figure.cpp LINKS polardot_common)
polardot_sim_tool(polardot-bench polardot_bench.cpp polardot_bench polardot_harness polardot_cli
                  polardot_vmodels)

set(POLARDOT_PGO "" CACHE STRING "Profile-guided build of the 'pgo' bench variant: generate or use")
set(POLARDOT_PGO_DIR "${PROJECT_BINARY_DIR}/pgo-profile" CACHE PATH "Where the PGO profile goes")
set(POLARDOT_BENCH_BLOCK pipe)  # rtl/blocks.json
# polardot_bench_variant(NAME "VERILATOR ARGS" "C++ FLAGS")
function(polardot_bench_variant name vargs cxxflags)
  set(exe polardot-bench-variant-${name})
  string(REPLACE "-" "_" cname ${name})
  add_executable(${exe} EXCLUDE_FROM_ALL polardot_bench_variant.cpp)
  separate_arguments(vlist UNIX_COMMAND "${vargs}")
  separate_arguments(clist UNIX_COMMAND "${cxxflags}")
  polardot_verilate_block(${exe} ${POLARDOT_BENCH_BLOCK} 12:12 Vbench_${cname}
                          VERILATOR_ARGS ${vlist} OPT_ALL ${clist})
  target_compile_definitions(${exe} PRIVATE POLARDOT_TRACE=0
      POLARDOT_VARIANT_HEADER="Vbench_${cname}.h"
      POLARDOT_VARIANT_ROOT="Vbench_${cname}___024root.h" POLARDOT_VARIANT_CLASS=Vbench_${cname}
      POLARDOT_VARIANT_NAME="${name}")
  target_compile_options(${exe} PRIVATE ${clist})
  target_link_options(${exe} PRIVATE ${clist})
  target_include_directories(${exe} SYSTEM PRIVATE
      ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
  # (no polardot_warnings: the target compiles Verilator's runtime too)
  target_link_libraries(${exe} PRIVATE polardot_bench polardot_harness polardot_cli CLI11::CLI11
                        Threads::Threads)
  set_property(GLOBAL APPEND PROPERTY POLARDOT_BENCH_VARIANTS ${exe})
  file(APPEND ${PROJECT_BINARY_DIR}/bench-variants.txt "${name}|${vargs}|${cxxflags}\n")
endfunction()
file(WRITE ${PROJECT_BINARY_DIR}/bench-variants.txt "")
set(POLARDOT_PROJECT_VARGS "-O3 --x-assign fast")
polardot_bench_variant(verilator-defaults "" "")
polardot_bench_variant(project "${POLARDOT_PROJECT_VARGS}" "")
polardot_bench_variant(x-initial-fast "${POLARDOT_PROJECT_VARGS} --x-initial fast" "")
polardot_bench_variant(cxx-O2 "${POLARDOT_PROJECT_VARGS}" "-O2")
polardot_bench_variant(march-native "${POLARDOT_PROJECT_VARGS}" "-march=native")
if(POLARDOT_PGO STREQUAL "generate")
  polardot_bench_variant(pgo "${POLARDOT_PROJECT_VARGS}"
                         "-fprofile-generate -fprofile-dir=${POLARDOT_PGO_DIR}")
elseif(POLARDOT_PGO STREQUAL "use")
  polardot_bench_variant(pgo "${POLARDOT_PROJECT_VARGS}"
                         "-fprofile-use -fprofile-dir=${POLARDOT_PGO_DIR} -Wno-missing-profile")
endif()
get_property(variant_targets GLOBAL PROPERTY POLARDOT_BENCH_VARIANTS)
add_custom_target(bench-variants DEPENDS ${variant_targets})
