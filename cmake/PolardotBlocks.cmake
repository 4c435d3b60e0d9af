# SPDX-License-Identifier: Apache-2.0
# The manifest of the blocks, rtl/blocks.json, for CMake (string(JSON),
# CMake >= 3.19): which files a block needs, its top, its parameters and the
# width sets it is Verilated at.  Adding a block to the manifest adds its
# models here; nothing below names a block.
#
#   polardot_blocks(OUT)                        every block, by name (CMake sorts JSON members)
#   polardot_block_get(OUT BLOCK KEY)           one field ("" when absent)
#   polardot_block_list(OUT BLOCK KEY)          a list field ("" when absent)
#   polardot_block_sources(OUT BLOCK)           its RTL files, absolute
#   polardot_block_verilator_args(OUT BLOCK A C) -G options: widths, table, params
#   polardot_verilate_block(TARGET BLOCK WIDTHS PREFIX [VERILATE OPTIONS...])
#                                               one Verilated build, class PREFIX

set(POLARDOT_MANIFEST ${PROJECT_SOURCE_DIR}/rtl/blocks.json)
file(READ ${POLARDOT_MANIFEST} _polardot_manifest)
set_property(GLOBAL PROPERTY POLARDOT_MANIFEST_JSON "${_polardot_manifest}")
set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${POLARDOT_MANIFEST})
unset(_polardot_manifest)

# The JSON array at PATH... of the manifest, as a CMake list.
function(_polardot_json_list out)
  get_property(json GLOBAL PROPERTY POLARDOT_MANIFEST_JSON)
  string(JSON n ERROR_VARIABLE missing LENGTH "${json}" ${ARGN})
  set(items "")
  if(NOT missing AND n GREATER 0)
    math(EXPR last "${n} - 1")
    foreach(i RANGE ${last})
      string(JSON item GET "${json}" ${ARGN} ${i})
      list(APPEND items "${item}")
    endforeach()
  endif()
  set(${out} "${items}" PARENT_SCOPE)
endfunction()

function(polardot_blocks out)
  get_property(json GLOBAL PROPERTY POLARDOT_MANIFEST_JSON)
  string(JSON n LENGTH "${json}" blocks)
  math(EXPR last "${n} - 1")
  set(names "")
  foreach(i RANGE ${last})
    string(JSON name MEMBER "${json}" blocks ${i})
    list(APPEND names ${name})
  endforeach()
  set(${out} "${names}" PARENT_SCOPE)
endfunction()

function(polardot_block_get out block key)
  get_property(json GLOBAL PROPERTY POLARDOT_MANIFEST_JSON)
  string(JSON value ERROR_VARIABLE missing GET "${json}" blocks ${block} ${key})
  if(missing)
    set(value "")
  endif()
  set(${out} "${value}" PARENT_SCOPE)
endfunction()

function(polardot_block_list out block key)
  _polardot_json_list(items blocks ${block} ${key})
  set(${out} "${items}" PARENT_SCOPE)
endfunction()

# Shared filesets first, the block's own files last, each once.
function(polardot_block_sources out block)
  get_property(json GLOBAL PROPERTY POLARDOT_MANIFEST_JSON)
  string(JSON top ERROR_VARIABLE missing GET "${json}" blocks ${block} top)
  if(missing)
    message(FATAL_ERROR "rtl/blocks.json: no block '${block}'")
  endif()
  polardot_block_list(filesets ${block} filesets)
  set(files "")
  foreach(fs IN LISTS filesets)
    _polardot_json_list(members filesets ${fs})
    list(APPEND files ${members})
  endforeach()
  polardot_block_list(own ${block} files)
  list(APPEND files ${own})
  list(REMOVE_DUPLICATES files)
  list(TRANSFORM files PREPEND ${PROJECT_SOURCE_DIR}/rtl/)
  set(${out} "${files}" PARENT_SCOPE)
endfunction()

# -GANGLE_W, -GCOS_W, -GPROM_FILE (blocks that read angles) and the block's
# own parameters.  PROM_FILE is the committed table's absolute path, a
# fallback: the tools pass the table they found at run time as
# +polardot_prom= (rtl/polardot_rom.v).
function(polardot_block_verilator_args out block angle_w cos_w)
  get_property(json GLOBAL PROPERTY POLARDOT_MANIFEST_JSON)
  polardot_block_get(angles ${block} angles)
  set(args -GCOS_W=${cos_w})
  if(NOT angles STREQUAL "OFF")
    string(JSON table GET "${json}" prom_table)
    string(REPLACE "{angle_w}" ${angle_w} table ${table})
    string(REPLACE "{cos_w}" ${cos_w} table ${table})
    list(APPEND args -GANGLE_W=${angle_w} "-GPROM_FILE=\"${PROJECT_SOURCE_DIR}/rtl/${table}\"")
  endif()
  string(JSON n LENGTH "${json}" blocks ${block} params)
  if(n GREATER 0)
    math(EXPR last "${n} - 1")
    foreach(i RANGE ${last})
      string(JSON name MEMBER "${json}" blocks ${block} params ${i})
      string(JSON value GET "${json}" blocks ${block} params ${name})
      list(APPEND args -G${name}=${value})
    endforeach()
  endif()
  set(${out} "${args}" PARENT_SCOPE)
endfunction()

# Waiver (sanitized builds): Verilator's trace code keeps a 64-bit signal's
# old value in a 4-byte-aligned slot and reads it as a QData (the inline
# chgQData of verilated_trace.h:450, compiled into each model's trace
# files).  UBSan's alignment check alone is off for the libraries of
# Verilated models (polardot_model_library: the generated sources and
# Verilator's runtime, nothing of the project's own); every other UBSan
# check and AddressSanitizer stay on.  A library-wide option, not a per-file
# one, so that each model still builds as one unit (polardot_unity_model).
set(POLARDOT_VERILATED_SAN_WAIVER "")
if(POLARDOT_SANITIZE)
  set(POLARDOT_VERILATED_SAN_WAIVER -fno-sanitize=alignment)
endif()

# polardot_window_test_env(TEST): the environment of a test that opens an
# SDL2 window (under Xvfb).  Waiver (sanitized builds): SDL2's video and
# D-Bus libraries, and the X drivers they load, keep a few allocations to
# the end of the process (libdbus-1's realloc, unnamed modules of a driver
# unloaded at exit: about 1.3 KB), which LeakSanitizer reports as leaks of
# the tool.  Leak detection alone is off for these tests; AddressSanitizer's
# other checks and UBSan stay on, and every other test keeps leak detection.
function(polardot_window_test_env test)
  if(POLARDOT_SANITIZE)
    set_property(TEST ${test} APPEND PROPERTY ENVIRONMENT
                 "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
endfunction()

# polardot_unity_model(TARGET PREFIX): the C++ Verilator wrote for PREFIX
# (its classes, fast and slow, and its trace code) compiled as one
# translation unit: CMake's unity build, one group a model, so that two
# models never share one.  Each generated file includes Verilator's headers
# again; as one unit a model builds about four times faster, and the build
# of make test is mostly Verilated models.  Verilator's runtime
# (verilated.cpp, ...) and the project's own sources stay as they are.  Off
# where verilate() puts per-file flags on the generated sources (the bench
# variants' OPT_ALL: a flag of one file must not be lost in a unit), and
# with -DPOLARDOT_UNITY_MODELS=OFF.
option(POLARDOT_UNITY_MODELS "Compile each Verilated model as one translation unit" ON)
function(polardot_unity_model target prefix)
  if(NOT POLARDOT_UNITY_MODELS)
    return()
  endif()
  get_target_property(sources ${target} SOURCES)
  set(vdir "${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/${target}.dir/${prefix}.dir/")
  set(generated "")
  foreach(source IN LISTS sources)
    string(FIND "${source}" "${vdir}" at)
    if(at EQUAL 0 AND source MATCHES "\\.cpp$")
      get_source_file_property(flags "${source}" COMPILE_FLAGS)
      if(flags)
        return()  # per-file flags: leave this model as Verilator wrote it
      endif()
      list(APPEND generated "${source}")
    endif()
  endforeach()
  if(NOT generated)
    message(FATAL_ERROR "polardot_unity_model: no C++ of ${prefix} under ${vdir}")
  endif()
  set_source_files_properties(${generated} PROPERTIES UNITY_GROUP ${prefix})
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
endfunction()

# polardot_verilate_block(TARGET BLOCK A:C PREFIX [TRACE|TRACE_FST] [SYSTEMC]
#                         [VERILATOR_ARGS ...] [OPT_* ...]): BLOCK at
# ANGLE_W:COS_W as class PREFIX, into TARGET, with the project's options.
function(polardot_verilate_block target block widths prefix)
  cmake_parse_arguments(PARSE_ARGV 4 arg "TRACE;TRACE_FST;SYSTEMC" "" "VERILATOR_ARGS;OPT_ALL")
  string(REPLACE ":" ";" pair ${widths})
  list(GET pair 0 angle_w)
  list(GET pair 1 cos_w)
  polardot_block_sources(sources ${block})
  polardot_block_get(top ${block} top)
  polardot_block_verilator_args(gargs ${block} ${angle_w} ${cos_w})
  set(options "")
  if(POLARDOT_TRACE AND arg_TRACE)
    list(APPEND options TRACE)
  endif()
  if(POLARDOT_TRACE AND arg_TRACE_FST)
    list(APPEND options TRACE_FST)
  endif()
  if(arg_SYSTEMC)
    list(APPEND options SYSTEMC)
  endif()
  # The project's options, unless VERILATOR_ARGS (even an empty one) replaces them.
  set(vargs -O3 --x-assign fast)
  if(DEFINED arg_VERILATOR_ARGS OR "VERILATOR_ARGS" IN_LIST arg_KEYWORDS_MISSING_VALUES)
    set(vargs ${arg_VERILATOR_ARGS})
  endif()
  verilate(${target}
    SOURCES ${sources}
    TOP_MODULE ${top}
    PREFIX ${prefix}
    OPT_FAST ${arg_OPT_ALL}
    OPT_SLOW ${arg_OPT_ALL}
    OPT_GLOBAL ${arg_OPT_ALL}
    ${options}
    # --comp-limit-members: a root class of more than 64 members (the
    # study blocks with the skid buffers) would otherwise be split into
    # anonymous structs, which the tests that read its registers reject
    # under -Wpedantic.  (4096 made Verilator 5.006 crash on polardot_cart.)
    VERILATOR_ARGS ${vargs} --timescale 1ns/1ns --comp-limit-members 256 ${gargs})
  polardot_unity_model(${target} ${prefix})
endfunction()

# A library of Verilated models with Verilator's headers as system headers
# (not ours to warn about) and the trace switch the harness reads.
function(polardot_model_library target)
  add_library(${target} STATIC)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_include_directories(${target} SYSTEM PUBLIC
      ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
  target_compile_definitions(${target} PUBLIC POLARDOT_TRACE=$<BOOL:${POLARDOT_TRACE}>)
  target_compile_options(${target} PRIVATE ${POLARDOT_VERILATED_SAN_WAIVER})
  target_link_libraries(${target} PUBLIC Threads::Threads)
endfunction()

# polardot_manifest_header(PATH): the manifest as a C++ header, for the tests
# that run Icarus, Verilator and Yosys on the RTL files themselves
# (namespace polardot::manifest: kBlocks, kAllFiles, kWidthSets).
function(polardot_manifest_header path)
  polardot_blocks(blocks)
  set(rows "")
  set(all "")
  foreach(block IN LISTS blocks)
    polardot_block_get(top ${block} top)
    polardot_block_get(angles ${block} angles)
    polardot_block_sources(files ${block})
    list(APPEND all ${files})
    list(JOIN files " " files)
    polardot_block_verilator_args(gargs ${block} 12 12)
    list(FILTER gargs EXCLUDE REGEX "^-G(ANGLE_W|COS_W|PROM_FILE)=")
    list(TRANSFORM gargs REPLACE "^-G" "")
    list(JOIN gargs " " params)
    set(has_angles true)
    if(angles STREQUAL "OFF")
      set(has_angles false)
    endif()
    string(APPEND rows "    {\"${block}\", \"${top}\", \"${files}\", \"${params}\", ${has_angles}},\n")
  endforeach()
  list(REMOVE_DUPLICATES all)
  list(JOIN all " " all)
  _polardot_json_list(board filesets board)
  list(TRANSFORM board PREPEND ${PROJECT_SOURCE_DIR}/rtl/)
  list(JOIN board " " board)
  _polardot_json_list(shader filesets shader)
  list(TRANSFORM shader PREPEND ${PROJECT_SOURCE_DIR}/rtl/)
  list(JOIN shader " " shader)
  _polardot_json_list(video filesets video)
  list(TRANSFORM video PREPEND ${PROJECT_SOURCE_DIR}/rtl/)
  list(JOIN video " " video)
  _polardot_json_list(sets width_sets)
  list(TRANSFORM sets PREPEND "\"")
  list(TRANSFORM sets APPEND "\"")
  list(JOIN sets ", " sets)
  file(CONFIGURE OUTPUT ${path} CONTENT [=[
// SPDX-License-Identifier: Apache-2.0
// Generated by cmake/PolardotBlocks.cmake from rtl/blocks.json: do not edit.
#pragma once

namespace polardot::manifest {

struct Block {
    const char* name;    // the manifest's key: "fig2", "kim_seq", ...
    const char* top;     // its top module
    const char* files;   // its RTL files, absolute, space-separated, in reading order
    const char* params;  // its own parameters, "NAME=VALUE ..." (not the widths)
    bool angles;         // takes angle codes (ANGLE_W, PROM_FILE); false: Cartesian
};

inline constexpr Block kBlocks[] = {
@rows@};

// Every RTL file of every block, each once.
inline constexpr const char* kAllFiles = "@all@";

// The board's RTL files (the manifest's fileset "board": the UART, the
// frames, polardot_board), which no block lists.
inline constexpr const char* kBoardFiles = "@board@";

// The shader's RTL files (the manifest's fileset "shader"), in reading order.
inline constexpr const char* kShaderFiles = "@shader@";

// The video board's core's RTL files (the manifest's fileset "video": the
// shader's, then the beam's, the scene's, the dither's and the CRC's).
inline constexpr const char* kVideoFiles = "@video@";

// The ANGLE_W:COS_W sets with a committed PROM1 table.
inline constexpr const char* kWidthSets[] = {@sets@};

}  // namespace polardot::manifest
]=] @ONLY)
endfunction()
