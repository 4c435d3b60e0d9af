# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.16)
project(polardot VERSION 0.1.0 LANGUAGES CXX)

# The dot product of two vectors in polar coordinates (Romaniuk, Romaniuk and
# Blagodyr, Fig. 2): RTL in rtl/, golden model in golden/, Verilator harness
# and tools in sim/, Catch2 tests in tb/.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(verilator 5.0 REQUIRED HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator)
find_package(CLI11 REQUIRED)
find_package(Catch2 REQUIRED)
find_package(Threads REQUIRED)

option(POLARDOT_TRACE "Build the Verilated models with VCD tracing (--trace)" ON)
option(POLARDOT_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POLARDOT_FUZZ "Build the libFuzzer targets only (needs clang)" OFF)
if(POLARDOT_SANITIZE OR POLARDOT_FUZZ)
  set(POLARDOT_SAN_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                         -fno-omit-frame-pointer -g)
  if(POLARDOT_FUZZ)
    list(APPEND POLARDOT_SAN_FLAGS -fsanitize=fuzzer-no-link)
  endif()
  add_compile_options(${POLARDOT_SAN_FLAGS})
  add_link_options(-fsanitize=address,undefined)
  # Waivers: GTKWave's FST writer, which Verilator compiles into
  # verilated_fst_c.cpp, stores words at unaligned addresses
  # (fstapi.c:858) and shifts negative values (fstapi.c:1663), both as
  # designed for x86; and Verilator's trace buffer, compiled into
  # verilated_vcd_c.cpp (and the FST file), stores a 64-bit signal's old
  # value at a 4-byte-aligned slot (verilated_trace_imp.h:875,
  # fullQData), which the pipelined block's VCD reaches.  UBSan is off for
  # those two third-party files alone; AddressSanitizer stays on.
  set_source_files_properties(${VERILATOR_ROOT}/include/verilated_fst_c.cpp
                              ${VERILATOR_ROOT}/include/verilated_vcd_c.cpp
                              PROPERTIES COMPILE_OPTIONS -fno-sanitize=undefined)
endif()

set(POLARDOT_RTL_DIR ${CMAKE_SOURCE_DIR}/rtl)
set(POLARDOT_PROM_DIR ${CMAKE_SOURCE_DIR}/rtl/prom)
set(POLARDOT_RTL_COMMON
    ${POLARDOT_RTL_DIR}/polardot_check.v
    ${POLARDOT_RTL_DIR}/polardot_rom.v
    ${POLARDOT_RTL_DIR}/polardot_cos.v
    ${POLARDOT_RTL_DIR}/polardot_pipereg.v
    ${POLARDOT_RTL_DIR}/polardot_mul.v
    ${POLARDOT_RTL_DIR}/polardot_combine.v)
# The shell of polardot_pipe and polardot_polar (polardot_cart uses its
# output side, polardot_outstage).
set(POLARDOT_RTL_SHELL
    ${POLARDOT_RTL_DIR}/polardot_outstage.v
    ${POLARDOT_RTL_DIR}/polardot_shell.v)
# The arithmetic of the cost study's blocks (docs/hardware.md).
set(POLARDOT_RTL_STUDY
    ${POLARDOT_RTL_DIR}/polardot_combine_kim.v
    ${POLARDOT_RTL_DIR}/polardot_combine_ikedo.v
    ${POLARDOT_RTL_DIR}/polardot_combine_pts.v
    ${POLARDOT_RTL_DIR}/polardot_combine_cart.v)

# Warnings for the project's own C++ (not for Verilator's generated code).
add_library(polardot_warnings INTERFACE)
target_compile_options(polardot_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)

# ---------------------------------------------------------------- golden model
add_library(polardot_golden STATIC
    golden/src/widths.cpp
    golden/src/cos_table.cpp
    golden/src/golden.cpp
    golden/src/reference.cpp
    golden/src/angles.cpp
    golden/src/prom_hex.cpp
    golden/src/output_file.cpp
    golden/src/fig2_cycle_model.cpp
    golden/src/accuracy.cpp
    golden/src/formulas.cpp
    golden/src/study_cycle_model.cpp)
target_include_directories(polardot_golden PUBLIC golden/include)
target_link_libraries(polardot_golden PUBLIC Threads::Threads PRIVATE polardot_warnings)

# What every tool's command line shares (--version, unknown options,
# --prom-dir) and the run-time lookup of PROM1's table
# (golden/include/polardot/prom_locate.hpp).  The version is compiled into
# tool_cli.cpp alone, from project(VERSION) above.
add_library(polardot_tool STATIC golden/src/tool_cli.cpp golden/src/prom_locate.cpp)
target_link_libraries(polardot_tool PUBLIC polardot_golden CLI11::CLI11 PRIVATE polardot_warnings)
set_source_files_properties(golden/src/tool_cli.cpp PROPERTIES
                            COMPILE_DEFINITIONS POLARDOT_VERSION="${PROJECT_VERSION}")
# The tables sit next to the executables (build/prom/), copied at build time
# and again whenever rtl/prom/*.hex changes, so a moved build still finds them.
file(GLOB POLARDOT_PROM_TABLES CONFIGURE_DEPENDS ${POLARDOT_PROM_DIR}/*.hex)
set(POLARDOT_PROM_COPIES "")
foreach(table IN LISTS POLARDOT_PROM_TABLES)
  get_filename_component(name ${table} NAME)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/prom/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${table} ${CMAKE_BINARY_DIR}/prom/${name}
    DEPENDS ${table} COMMENT "Copying ${name} to prom/")
  list(APPEND POLARDOT_PROM_COPIES ${CMAKE_BINARY_DIR}/prom/${name})
endforeach()
add_custom_target(polardot_prom_tables ALL DEPENDS ${POLARDOT_PROM_COPIES})
add_dependencies(polardot_tool polardot_prom_tables)
install(FILES ${POLARDOT_PROM_TABLES} DESTINATION share/polardot/prom)

add_executable(polardot-prom golden/tools/polardot_prom.cpp)
target_link_libraries(polardot-prom PRIVATE polardot_tool CLI11::CLI11 polardot_warnings)

add_executable(polardot-accuracy golden/tools/polardot_accuracy.cpp)
target_link_libraries(polardot-accuracy PRIVATE polardot_tool CLI11::CLI11 polardot_warnings)

# ---------------------------------------------------------------- sim library and tools
add_library(polardot_sim STATIC
    sim/src/cli.cpp
    sim/src/stimulus.cpp
    sim/src/scoreboard.cpp
    sim/src/stream.cpp
    sim/src/vector_io.cpp
    sim/src/summary.cpp
    sim/src/bench_figure.cpp
    sim/src/exhaustive.cpp)
target_include_directories(polardot_sim PUBLIC sim/include)
target_link_libraries(polardot_sim PUBLIC polardot_tool polardot_golden CLI11::CLI11 PRIVATE polardot_warnings)

# ---------------------------------------------------------------- fuzzing
# A build of its own (scripts/fuzz.sh): clang, libFuzzer, ASan and UBSan,
# the parser and option code only, no Verilated models.
if(POLARDOT_FUZZ)
  foreach(target IN ITEMS vectors options)
    add_executable(fuzz_${target} fuzz/fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE polardot_sim)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
  return()
endif()

# ---------------------------------------------------------------- Verilated models
# One static library holds every Verilated build; each parameter set is its
# own class (PREFIX), with PROM1 loaded from the committed table by absolute
# path.
add_library(polardot_vmodels STATIC)
set(POLARDOT_WIDTH_SETS "12:12" "8:8" "10:14")
# polardot_verilate(TARGET TOP TAG ANGLE_W COS_W TRACE_OPTION [SYSTEMC]): one
# Verilated build of the block TOP as class V<TAG>.
# Waiver (sanitized builds): Verilator's trace code keeps a 64-bit signal's
# old value in a 4-byte-aligned slot and reads it as a QData (the inline
# chgQData of verilated_trace.h:450, compiled into each model's trace
# files).  UBSan's alignment check alone is off for the generated model
# sources; every other UBSan check and AddressSanitizer stay on.
set(POLARDOT_VERILATED_SAN_WAIVER "")
if(POLARDOT_SANITIZE)
  set(POLARDOT_VERILATED_SAN_WAIVER -fno-sanitize=alignment)
endif()
function(polardot_verilate target top tag angle_w cos_w trace_option)
  if(NOT POLARDOT_TRACE)
    set(trace_option "")
  endif()
  set(shell "")
  if(top STREQUAL "polardot_pipe")
    set(shell ${POLARDOT_RTL_SHELL})
  endif()
  verilate(${target}
    SOURCES ${POLARDOT_RTL_COMMON} ${shell} ${POLARDOT_RTL_DIR}/${top}.v
    TOP_MODULE ${top}
    PREFIX V${tag}
    OPT_FAST ${POLARDOT_VERILATED_SAN_WAIVER} OPT_SLOW ${POLARDOT_VERILATED_SAN_WAIVER}
    ${trace_option} ${ARGN}
    VERILATOR_ARGS -O3 --x-assign fast --timescale 1ns/1ns
                   -GANGLE_W=${angle_w} -GCOS_W=${cos_w}
                   "-GPROM_FILE=\"${POLARDOT_PROM_DIR}/polardot_cos_a${angle_w}_c${cos_w}.hex\"")
endfunction()
foreach(widths IN LISTS POLARDOT_WIDTH_SETS)
  string(REPLACE ":" ";" pair ${widths})
  list(GET pair 0 angle_w)
  list(GET pair 1 cos_w)
  foreach(top IN ITEMS polardot_fig2 polardot_pipe)
    polardot_verilate(polardot_vmodels ${top} ${top}_a${angle_w}_c${cos_w} ${angle_w} ${cos_w} TRACE)
  endforeach()
endforeach()
# The same blocks built for FST waveforms (Verilator builds one format per model).
polardot_verilate(polardot_vmodels polardot_fig2 polardot_fig2_a12_c12_fst 12 12 TRACE_FST)
polardot_verilate(polardot_vmodels polardot_pipe polardot_pipe_a12_c12_fst 12 12 TRACE_FST)
target_compile_features(polardot_vmodels PUBLIC cxx_std_17)
target_compile_definitions(polardot_vmodels PUBLIC POLARDOT_TRACE=$<BOOL:${POLARDOT_TRACE}>)
# Verilator's own headers are not ours to warn about.
target_include_directories(polardot_vmodels SYSTEM PUBLIC
    ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
target_link_libraries(polardot_vmodels PUBLIC Threads::Threads)

# The blocks of the cost study, one formula each (no tracing: they are
# checked result by result, not read in waveforms).
# polardot_verilate_study(TAG TOP ANGLE_W COS_W [-GNAME=VALUE...]): class V<TAG>.
add_library(polardot_study_models STATIC)
function(polardot_verilate_study tag top angle_w cos_w)
  set(extra "")
  if(top STREQUAL "polardot_paper_fast")
    set(extra ${POLARDOT_RTL_DIR}/polardot_polar.v)
  endif()
  if(top STREQUAL "polardot_cart")
    set(widths -GCOS_W=${cos_w})
  else()
    set(widths -GANGLE_W=${angle_w} -GCOS_W=${cos_w}
        "-GPROM_FILE=\"${POLARDOT_PROM_DIR}/polardot_cos_a${angle_w}_c${cos_w}.hex\"")
  endif()
  verilate(polardot_study_models
    SOURCES ${POLARDOT_RTL_COMMON} ${POLARDOT_RTL_SHELL} ${POLARDOT_RTL_STUDY} ${extra}
            ${POLARDOT_RTL_DIR}/${top}.v
    TOP_MODULE ${top}
    PREFIX V${tag}
    VERILATOR_ARGS -O3 --x-assign fast ${widths} ${ARGN})
endfunction()
# polardot_polar's FORMULA: the paper's equation number of each formula.
set(POLARDOT_FORMULA_kim 2)
set(POLARDOT_FORMULA_ikedo 3)
set(POLARDOT_FORMULA_pts 5)
set(POLARDOT_FORMULA_paper 7)
foreach(formula IN ITEMS kim ikedo pts paper)
  set(eq -GFORMULA=${POLARDOT_FORMULA_${formula}})
  polardot_verilate_study(study_${formula}_pipe_a12_c12 polardot_polar 12 12 ${eq} -GONE_PROM=0)
  polardot_verilate_study(study_${formula}_seq_a12_c12 polardot_polar 12 12 ${eq} -GONE_PROM=1)
  polardot_verilate_study(study_${formula}_pipe_a8_c8 polardot_polar 8 8 ${eq} -GONE_PROM=0)
endforeach()
polardot_verilate_study(study_paper_fast_a12_c12 polardot_paper_fast 12 12)
polardot_verilate_study(study_paper_fast_a8_c8 polardot_paper_fast 8 8)
polardot_verilate_study(study_cart_a12_c12 polardot_cart 12 12)
target_compile_features(polardot_study_models PUBLIC cxx_std_17)
target_include_directories(polardot_study_models SYSTEM PUBLIC
    ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
target_link_libraries(polardot_study_models PUBLIC Threads::Threads)

# The SystemC builds (Debian's libsystemc-dev 2.3.4 is built for C++17, the
# standard this project uses throughout: the API version check links only if
# they agree).
add_library(polardot_scmodels STATIC)
polardot_verilate(polardot_scmodels polardot_fig2 polardot_fig2_sc_a12_c12 12 12 TRACE SYSTEMC)
polardot_verilate(polardot_scmodels polardot_fig2 polardot_fig2_sc_a12_c12_fst 12 12 TRACE_FST SYSTEMC)
polardot_verilate(polardot_scmodels polardot_pipe polardot_pipe_sc_a12_c12 12 12 TRACE SYSTEMC)
polardot_verilate(polardot_scmodels polardot_pipe polardot_pipe_sc_a12_c12_fst 12 12 TRACE_FST SYSTEMC)
verilator_link_systemc(polardot_scmodels)
target_compile_features(polardot_scmodels PUBLIC cxx_std_17)
target_include_directories(polardot_scmodels SYSTEM PUBLIC
    ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
target_compile_definitions(polardot_scmodels PUBLIC POLARDOT_TRACE=$<BOOL:${POLARDOT_TRACE}>)
target_link_libraries(polardot_scmodels PUBLIC Threads::Threads)

add_executable(polardot-sim sim/polardot_sim.cpp)
target_link_libraries(polardot-sim PRIVATE polardot_sim polardot_vmodels CLI11::CLI11 polardot_warnings)

add_executable(polardot-bench sim/polardot_bench.cpp)
target_link_libraries(polardot-bench PRIVATE polardot_sim polardot_vmodels CLI11::CLI11 polardot_warnings)

# The pipelined block built with other Verilator and compiler options, for
# `make bench` only (not built by default): scripts/bench.py times each with
# the same loops and keeps the figures in docs/performance.md.
# polardot_bench_variant(NAME "VERILATOR ARGS" "C++ FLAGS")
set(POLARDOT_PGO "" CACHE STRING "Profile-guided build of the 'pgo' bench variant: generate or use")
set(POLARDOT_PGO_DIR "${CMAKE_BINARY_DIR}/pgo-profile" CACHE PATH "Where the PGO profile goes")
function(polardot_bench_variant name vargs cxxflags)
  set(exe polardot-bench-variant-${name})
  string(REPLACE "-" "_" cname ${name})
  add_executable(${exe} EXCLUDE_FROM_ALL sim/polardot_bench_variant.cpp)
  separate_arguments(vlist UNIX_COMMAND "${vargs}")
  separate_arguments(clist UNIX_COMMAND "${cxxflags}")
  verilate(${exe}
    SOURCES ${POLARDOT_RTL_COMMON} ${POLARDOT_RTL_SHELL} ${POLARDOT_RTL_DIR}/polardot_pipe.v
    TOP_MODULE polardot_pipe
    PREFIX Vbench_${cname}
    OPT_FAST ${clist} OPT_SLOW ${clist} OPT_GLOBAL ${clist}
    VERILATOR_ARGS ${vlist} --timescale 1ns/1ns -GANGLE_W=12 -GCOS_W=12
                   "-GPROM_FILE=\"${POLARDOT_PROM_DIR}/polardot_cos_a12_c12.hex\"")
  target_compile_definitions(${exe} PRIVATE POLARDOT_TRACE=0
      POLARDOT_VARIANT_HEADER="Vbench_${cname}.h"
      POLARDOT_VARIANT_ROOT="Vbench_${cname}___024root.h" POLARDOT_VARIANT_CLASS=Vbench_${cname}
      POLARDOT_VARIANT_NAME="${name}")
  target_compile_options(${exe} PRIVATE ${clist})
  target_link_options(${exe} PRIVATE ${clist})
  target_include_directories(${exe} SYSTEM PRIVATE
      ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
  # (no polardot_warnings: the target compiles Verilator's runtime too)
  target_link_libraries(${exe} PRIVATE polardot_sim CLI11::CLI11 Threads::Threads)
  set_property(GLOBAL APPEND PROPERTY POLARDOT_BENCH_VARIANTS ${exe})
  file(APPEND ${CMAKE_BINARY_DIR}/bench-variants.txt "${name}|${vargs}|${cxxflags}\n")
endfunction()
file(WRITE ${CMAKE_BINARY_DIR}/bench-variants.txt "")
set(POLARDOT_PROJECT_VARGS "-O3 --x-assign fast")
polardot_bench_variant(verilator-defaults "" "")
polardot_bench_variant(project "${POLARDOT_PROJECT_VARGS}" "")
polardot_bench_variant(x-initial-fast "${POLARDOT_PROJECT_VARGS} --x-initial fast" "")
polardot_bench_variant(cxx-O2 "${POLARDOT_PROJECT_VARGS}" "-O2")
polardot_bench_variant(march-native "${POLARDOT_PROJECT_VARGS}" "-march=native")
if(POLARDOT_PGO STREQUAL "generate")
  polardot_bench_variant(pgo "${POLARDOT_PROJECT_VARGS}" "-fprofile-generate -fprofile-dir=${POLARDOT_PGO_DIR}")
elseif(POLARDOT_PGO STREQUAL "use")
  polardot_bench_variant(pgo "${POLARDOT_PROJECT_VARGS}" "-fprofile-use -fprofile-dir=${POLARDOT_PGO_DIR} -Wno-missing-profile")
endif()
get_property(POLARDOT_BENCH_VARIANT_TARGETS GLOBAL PROPERTY POLARDOT_BENCH_VARIANTS)
add_custom_target(bench-variants DEPENDS ${POLARDOT_BENCH_VARIANT_TARGETS})

add_executable(polardot-verify sim/polardot_verify.cpp)
target_link_libraries(polardot-verify PRIVATE polardot_sim polardot_vmodels CLI11::CLI11 polardot_warnings)

add_executable(polardot-sim-sc sim/polardot_sim_sc.cpp)
target_link_libraries(polardot-sim-sc PRIVATE polardot_sim polardot_scmodels CLI11::CLI11 polardot_warnings)

# ---------------------------------------------------------------- renderer (docs/render.md)
find_package(PNG REQUIRED)
add_library(polardot_render STATIC render/src/image.cpp render/src/render.cpp)
target_include_directories(polardot_render PUBLIC render/include)
target_link_libraries(polardot_render PUBLIC polardot_sim polardot_vmodels PNG::PNG
                      PRIVATE polardot_warnings)
add_executable(polardot-render render/polardot_render.cpp)
target_link_libraries(polardot-render PRIVATE polardot_render CLI11::CLI11 polardot_warnings)
# cmake --install: bin/ and share/polardot/prom/, where the tools look (bin/../share/...).
install(TARGETS polardot-sim polardot-sim-sc polardot-prom polardot-accuracy polardot-render
                polardot-bench polardot-verify RUNTIME DESTINATION bin)

# ---------------------------------------------------------------- tests
include(CTest)
include(Catch)
if(BUILD_TESTING)
  add_library(polardot_catch_main STATIC tb/catch_main.cpp)
  target_link_libraries(polardot_catch_main PUBLIC Catch2::Catch2)

  add_executable(test_golden tb/test_golden.cpp tb/test_vector_io.cpp)
  target_link_libraries(test_golden PRIVATE polardot_sim polardot_catch_main polardot_warnings)
  catch_discover_tests(test_golden TEST_PREFIX "golden: ")

  add_executable(test_prom_files tb/test_prom_files.cpp)
  target_link_libraries(test_prom_files PRIVATE polardot_golden polardot_catch_main polardot_warnings)
  target_compile_definitions(test_prom_files PRIVATE POLARDOT_PROM_DIR="${POLARDOT_PROM_DIR}")
  catch_discover_tests(test_prom_files TEST_PREFIX "prom: ")

  add_executable(test_rtl tb/test_rtl.cpp)
  target_link_libraries(test_rtl PRIVATE polardot_sim polardot_vmodels polardot_catch_main polardot_warnings)
  catch_discover_tests(test_rtl TEST_PREFIX "rtl: " PROPERTIES TIMEOUT 900)

  add_executable(test_formulas tb/test_formulas.cpp)
  # polardot_vmodels brings the VCD runtime the harness refers to.
  target_link_libraries(test_formulas PRIVATE polardot_sim polardot_study_models polardot_vmodels
                        polardot_catch_main polardot_warnings)
  catch_discover_tests(test_formulas TEST_PREFIX "study: " PROPERTIES TIMEOUT 600)

  add_executable(test_render tb/test_render.cpp)
  target_link_libraries(test_render PRIVATE polardot_render polardot_catch_main polardot_warnings)
  target_compile_definitions(test_render PRIVATE POLARDOT_RENDER_EXE="$<TARGET_FILE:polardot-render>")
  catch_discover_tests(test_render TEST_PREFIX "render: ")

  add_executable(test_cli tb/test_cli.cpp)
  target_link_libraries(test_cli PRIVATE polardot_sim polardot_vmodels polardot_catch_main
                        polardot_warnings)
  target_compile_definitions(test_cli PRIVATE
      POLARDOT_SIM_EXE="$<TARGET_FILE:polardot-sim>"
      POLARDOT_PROM_EXE="$<TARGET_FILE:polardot-prom>"
      POLARDOT_SIM_SC_EXE="$<TARGET_FILE:polardot-sim-sc>"
      POLARDOT_ACCURACY_EXE="$<TARGET_FILE:polardot-accuracy>"
      POLARDOT_RENDER_EXE="$<TARGET_FILE:polardot-render>"
      POLARDOT_BENCH_EXE="$<TARGET_FILE:polardot-bench>"
      POLARDOT_VERIFY_EXE="$<TARGET_FILE:polardot-verify>"
      POLARDOT_BUILD_DIR="${CMAKE_BINARY_DIR}"
      POLARDOT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      POLARDOT_PROJECT_VERSION="${PROJECT_VERSION}"
      POLARDOT_PROM_DIR="${POLARDOT_PROM_DIR}")
  add_dependencies(test_cli polardot-sim polardot-sim-sc polardot-prom polardot-accuracy
                   polardot-render polardot-bench polardot-verify)
  catch_discover_tests(test_cli TEST_PREFIX "cli: ")

  add_test(NAME sim.pipe_10e6_random_one_clock_per_result
           COMMAND polardot-sim --design pipe --random 1000000 --seed 1)
  set_tests_properties(sim.pipe_10e6_random_one_clock_per_result PROPERTIES
                       PASS_REGULAR_EXPRESSION "clocks per result   1.00.*PASS: 1000000 results, 0 mismatches")
  add_test(NAME sim.seq_corners_and_10e5_random_three_clocks_per_result
           COMMAND polardot-sim --corners --random 100000 --seed 1)
  set_tests_properties(sim.seq_corners_and_10e5_random_three_clocks_per_result PROPERTIES
                       PASS_REGULAR_EXPRESSION "clocks per result   3.00.*PASS: 100760 results, 0 mismatches")
  # Soak: 10^6 vectors per design under bursty stalls (make soak runs 10^7).
  foreach(design IN ITEMS seq pipe)
    add_test(NAME soak.${design}_10e6_under_stalls
             COMMAND polardot-sim --design ${design} --random 1000000 --seed 6
                     --stall-in 0.3 --stall-out 0.4 --burst 4)
    set_tests_properties(soak.${design}_10e6_under_stalls PROPERTIES
                         PASS_REGULAR_EXPRESSION "PASS: 1000000 results, 0 mismatches")
  endforeach()
  add_test(NAME sc.pipe_random_under_stalls
           COMMAND polardot-sim-sc --design pipe --corners --random 100000 --seed 13
                   --stall-in 0.3 --stall-out 0.4 --burst 3)
  add_test(NAME sc.random_and_corners_under_stalls
           COMMAND polardot-sim-sc --corners --random 100000 --seed 11
                   --stall-in 0.3 --stall-out 0.4 --burst 3)
  add_test(NAME sc.random_no_stalls_3_clocks_per_result
           COMMAND polardot-sim-sc --random 100000 --seed 12)
  set_tests_properties(sc.random_no_stalls_3_clocks_per_result PROPERTIES
                       PASS_REGULAR_EXPRESSION "clocks per result   3.00.*PASS: 100000 results, 0 mismatches")

  # The exhaustive sweep's logic, shards, restarts and merge (on the 8/8
  # space), and the bench loops' result streams.
  add_executable(test_verify tb/test_verify.cpp)
  target_link_libraries(test_verify PRIVATE polardot_sim polardot_catch_main polardot_warnings)
  target_compile_definitions(test_verify PRIVATE
      POLARDOT_VERIFY_EXE="$<TARGET_FILE:polardot-verify>"
      POLARDOT_BENCH_EXE="$<TARGET_FILE:polardot-bench>")
  add_dependencies(test_verify polardot-verify polardot-bench)
  catch_discover_tests(test_verify TEST_PREFIX "verify: " PROPERTIES TIMEOUT 600)

  add_executable(test_hostile tb/test_hostile.cpp)
  target_link_libraries(test_hostile PRIVATE polardot_catch_main polardot_warnings)
  target_compile_definitions(test_hostile PRIVATE
      POLARDOT_SIM_EXE="$<TARGET_FILE:polardot-sim>"
      POLARDOT_SIM_SC_EXE="$<TARGET_FILE:polardot-sim-sc>"
      POLARDOT_PROM_EXE="$<TARGET_FILE:polardot-prom>"
      POLARDOT_RELIABILITY_DOC="${CMAKE_SOURCE_DIR}/docs/reliability.md")
  add_dependencies(test_hostile polardot-sim polardot-sim-sc polardot-prom)
  catch_discover_tests(test_hostile TEST_PREFIX "hostile: ")

  # The output layer, and every program and output flag on links, devices,
  # FIFOs, full disks and closed pipes (docs/reliability.md).
  add_executable(test_outputs tb/test_outputs.cpp)
  # polardot_vmodels brings Verilator's runtime, whose FST reader the test uses.
  target_link_libraries(test_outputs PRIVATE polardot_sim polardot_vmodels polardot_catch_main
                        polardot_warnings)
  target_compile_definitions(test_outputs PRIVATE
      POLARDOT_BUILD_DIR="$<TARGET_FILE_DIR:polardot-sim>"
      POLARDOT_RELIABILITY_DOC="${CMAKE_SOURCE_DIR}/docs/reliability.md")
  add_dependencies(test_outputs polardot-sim polardot-sim-sc polardot-prom polardot-render
                   polardot-accuracy polardot-bench polardot-verify)
  catch_discover_tests(test_outputs TEST_PREFIX "outputs: " PROPERTIES TIMEOUT 900)

  add_executable(test_waveform tb/test_waveform.cpp)
  target_link_libraries(test_waveform PRIVATE polardot_sim polardot_catch_main polardot_warnings)
  target_compile_definitions(test_waveform PRIVATE
      POLARDOT_SIM_EXE="$<TARGET_FILE:polardot-sim>"
      POLARDOT_SIM_SC_EXE="$<TARGET_FILE:polardot-sim-sc>"
      POLARDOT_GTKW="${POLARDOT_RTL_DIR}/polardot_fig2.gtkw")
  add_dependencies(test_waveform polardot-sim polardot-sim-sc)
  catch_discover_tests(test_waveform TEST_PREFIX "wave: ")

  # Icarus Verilog: the second simulator, on the same RTL files.
  find_program(IVERILOG iverilog REQUIRED)
  find_program(VVP vvp REQUIRED)
  add_executable(test_icarus tb/test_icarus.cpp)
  target_link_libraries(test_icarus PRIVATE polardot_sim polardot_catch_main polardot_warnings)
  target_compile_definitions(test_icarus PRIVATE
      POLARDOT_IVERILOG="${IVERILOG}" POLARDOT_VVP="${VVP}"
      POLARDOT_RTL_DIR="${POLARDOT_RTL_DIR}"
      POLARDOT_ICARUS_TB="${CMAKE_SOURCE_DIR}/tb/icarus/tb_polardot.v")
  catch_discover_tests(test_icarus TEST_PREFIX "icarus: " PROPERTIES TIMEOUT 600)

  # The blocks' contract at elaboration (rtl/polardot_check.v) in Verilator,
  # Icarus and Yosys: every rejected parameter value, an empty or missing
  # table, the supported extremes.
  find_program(POLARDOT_VERILATOR_EXE verilator REQUIRED)
  find_program(POLARDOT_YOSYS_EXE yosys REQUIRED)
  add_executable(test_elaboration tb/test_elaboration.cpp)
  target_link_libraries(test_elaboration PRIVATE polardot_golden polardot_catch_main polardot_warnings)
  target_compile_definitions(test_elaboration PRIVATE
      POLARDOT_VERILATOR="${POLARDOT_VERILATOR_EXE}" POLARDOT_YOSYS="${POLARDOT_YOSYS_EXE}"
      POLARDOT_IVERILOG="${IVERILOG}" POLARDOT_VVP="${VVP}"
      POLARDOT_RTL_DIR="${POLARDOT_RTL_DIR}"
      POLARDOT_ICARUS_DIR="${CMAKE_SOURCE_DIR}/tb/icarus")
  catch_discover_tests(test_elaboration TEST_PREFIX "elab: " PROPERTIES TIMEOUT 300)

  # TLM-2.0 targets; the cycle-accurate one runs the C++ Verilated build.
  add_executable(test_tlm tb/test_tlm.cpp)
  target_link_libraries(test_tlm PRIVATE polardot_sim polardot_vmodels polardot_warnings)
  verilator_link_systemc(test_tlm)
  add_test(NAME tlm.golden_and_rtl_targets COMMAND test_tlm)
  add_executable(example_tlm_initiator examples/tlm_initiator.cpp)
  target_link_libraries(example_tlm_initiator PRIVATE polardot_sim polardot_vmodels)
  verilator_link_systemc(example_tlm_initiator)
  add_test(NAME tlm.readme_example COMMAND example_tlm_initiator)
  set_tests_properties(tlm.readme_example PROPERTIES PASS_REGULAR_EXPRESSION "after 60 ns")

  add_test(NAME lint.verilator_wall
           COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/lint.sh)
  add_test(NAME formal.handshakes_24_clocks_both_designs
           COMMAND ${CMAKE_COMMAND} -E env POLARDOT_FORMAL_OUT=${CMAKE_BINARY_DIR}/formal
                   bash ${CMAKE_SOURCE_DIR}/formal/prove.sh 24)
  set_tests_properties(formal.handshakes_24_clocks_both_designs PROPERTIES TIMEOUT 900)
  add_test(NAME fuzz.smoke_15s_per_target
           COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/fuzz.sh 15 ${CMAKE_BINARY_DIR}/fuzz)
  set_tests_properties(fuzz.smoke_15s_per_target PROPERTIES TIMEOUT 600)
  add_test(NAME lint.clang_tidy COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/clang-tidy.sh ${CMAKE_BINARY_DIR})
  # Label "long": the longest test by far (634 s of a 2-core run),
  # run by `make tidy` after `make test` (.ci/run), not by `make test`.
  set_tests_properties(lint.clang_tidy PROPERTIES TIMEOUT 1500 LABELS long)
  # The cost study's report on a reduced set: three blocks without place and
  # route, 10^6 random vectors; the committed docs/hardware.md must agree
  # with it where the results are deterministic.
  add_test(NAME report.quick_three_blocks
    COMMAND bash -c "bash ${CMAKE_SOURCE_DIR}/synth/cost.sh --no-pnr --only pts_pipe --only paper_fast --only kim_seq --out ${CMAKE_BINARY_DIR}/report-test/cost && python3 ${CMAKE_SOURCE_DIR}/scripts/report.py --quick --check --seeds 0 --build ${CMAKE_BINARY_DIR} --cost ${CMAKE_BINARY_DIR}/report-test/cost --out ${CMAKE_BINARY_DIR}/report-test/hardware.md --png ${CMAKE_BINARY_DIR}/report-test/hardware.png --against ${CMAKE_SOURCE_DIR}/docs/hardware.md")
  set_tests_properties(report.quick_three_blocks PROPERTIES TIMEOUT 600)
  add_test(NAME synth.ice40_fig2_and_pipe
           COMMAND bash ${CMAKE_SOURCE_DIR}/synth/synth.sh --check
                   --out ${CMAKE_BINARY_DIR}/synth)
  set_tests_properties(synth.ice40_fig2_and_pipe
                       PROPERTIES TIMEOUT 600 FIXTURES_SETUP synth_out)

  # Generated blocks of README.md and docs/ (scripts/docs.py): each must be
  # what the current RTL and tools give, for the deterministic figures
  # (cell counts, accuracies, clocks per result).  `make docs` rewrites them.
  # The synth block reads the synth test's output in build/synth.
  foreach(block IN ITEMS synth-table sim-summary accuracy-table cost-summary bench-summary
                         render-summary render-caption verify-summary)
    string(REPLACE "-" "_" tname ${block})
    add_test(NAME docs.${tname}
             COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/docs.py check --fast --only ${block}
                     --build ${CMAKE_BINARY_DIR})
    # 77: bench-summary before any `make bench` (no docs/performance.json)
    set_tests_properties(docs.${tname} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
  endforeach()
  set_tests_properties(docs.synth_table PROPERTIES FIXTURES_REQUIRED synth_out)
  # The README's commands on examples/*.csv give examples/*.expected.csv.
  add_test(NAME examples.readme_commands
           COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/docs.py examples --build ${CMAKE_BINARY_DIR})
  # The scripts' own tests (Debian's python3-pytest, scripts/setup-deps.sh).
  find_program(POLARDOT_PYTEST NAMES pytest-3 pytest)
  if(POLARDOT_PYTEST)
    add_test(NAME scripts.pytest
             COMMAND ${POLARDOT_PYTEST} -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/scripts/tests)
    # test_exit_statuses.py runs the tools of this build.
    set_tests_properties(scripts.pytest PROPERTIES ENVIRONMENT POLARDOT_BUILD=${CMAKE_BINARY_DIR})
  else()
    add_test(NAME scripts.pytest COMMAND sh -c
             "echo 'pytest not found: apt-get install python3-pytest (make deps)' >&2; exit 1")
  endif()
endif()
