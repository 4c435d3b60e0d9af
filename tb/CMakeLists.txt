# SPDX-License-Identifier: Apache-2.0
# The tests, grouped by the rooms they test (docs/architecture.md).  Every
# test is named area.what: a Catch2 test case "what" of a test program in
# area becomes the CTest test area.what, and carries the Catch2 tag [area].
include(Catch)
find_program(IVERILOG iverilog REQUIRED)
find_program(VVP vvp REQUIRED)

add_library(polardot_catch_main STATIC common/catch_main.cpp)
target_link_libraries(polardot_catch_main PUBLIC Catch2::Catch2)
target_include_directories(polardot_catch_main PUBLIC common)

# What a test may need to know: the tools it runs, the source tree, the build,
# and the blocks of the manifest (polardot/manifest.hpp, generated).
polardot_manifest_header(${PROJECT_BINARY_DIR}/generated/polardot/manifest.hpp)
add_library(polardot_test_env INTERFACE)
target_include_directories(polardot_test_env INTERFACE ${PROJECT_BINARY_DIR}/generated)
set(tool_defs "")
foreach(tool IN ITEMS sim sim-sc prom accuracy render bench verify uart shade shader-tables)
  string(TOUPPER ${tool} upper)
  string(REPLACE "-" "_" upper ${upper})
  list(APPEND tool_defs POLARDOT_${upper}_EXE="$<TARGET_FILE:polardot-${tool}>")
endforeach()
target_compile_definitions(polardot_test_env INTERFACE ${tool_defs}
    POLARDOT_BUILD_DIR="${PROJECT_BINARY_DIR}"
    POLARDOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    POLARDOT_RTL_DIR="${PROJECT_SOURCE_DIR}/rtl"
    POLARDOT_PROM_DIR="${PROJECT_SOURCE_DIR}/rtl/prom"
    POLARDOT_PROJECT_VERSION="${PROJECT_VERSION}"
    POLARDOT_RELIABILITY_DOC="${PROJECT_SOURCE_DIR}/docs/reliability.md"
    POLARDOT_GTKW="${PROJECT_SOURCE_DIR}/rtl/polardot_fig2.gtkw"
    POLARDOT_ICARUS_DIR="${PROJECT_SOURCE_DIR}/tb/rtl/icarus"
    POLARDOT_ICARUS_TB="${PROJECT_SOURCE_DIR}/tb/rtl/icarus/tb_polardot.v"
    POLARDOT_IVERILOG="${IVERILOG}" POLARDOT_VVP="${VVP}")
add_custom_target(polardot_tools DEPENDS polardot-sim polardot-sim-sc polardot-prom
                  polardot-accuracy polardot-render polardot-bench polardot-verify polardot-uart
                  polardot-shade polardot-shader-tables)

# polardot_catch_test(NAME AREA SOURCES... [LINKS targets...] [TIMEOUT s]):
# a Catch2 program whose cases become the CTest tests AREA.<case>.
function(polardot_catch_test name area)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "TIMEOUT" "SOURCES;LINKS")
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_LINKS} polardot_test_env polardot_catch_main
                        polardot_warnings)
  add_dependencies(${name} polardot_tools)
  set(props LABELS ${area})
  if(arg_TIMEOUT)
    list(APPEND props TIMEOUT ${arg_TIMEOUT})
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${area}." PROPERTIES ${props})
endfunction()

add_subdirectory(golden)
add_subdirectory(vectors)
add_subdirectory(rtl)
add_subdirectory(harness)
add_subdirectory(tools)
add_subdirectory(verify)
add_subdirectory(systemc)
add_subdirectory(install)
add_subdirectory(fusesoc)
add_subdirectory(cocotb)
add_subdirectory(netlist)
add_subdirectory(uart)
add_subdirectory(board)
add_subdirectory(shade)
add_subdirectory(video)
