# SPDX-License-Identifier: Apache-2.0
# The video board (docs/formats.md, "The video board: the shader racing the
# beam"): the checks of its pins, which need no simulator (beam_check: the
# timing clock by clock, the pictures, frame_done; frame_compare: a frame
# against VideoModel's), and its core polardot_video_board Verilated as
# Vvideo_board with the tables of rtl/prom/ as parameters, run by
# polardot-video-sim (video_sim.cpp).  The files, the top and the tables
# are rtl/blocks.json's (fileset "video", the section "video"); without
# them, the shader's and the video files by name, the contract's tables.
polardot_sim_library(polardot_video_check SOURCES beam_check.cpp frame_compare.cpp
                     LINKS polardot_golden polardot_scene)

get_property(json GLOBAL PROPERTY POLARDOT_MANIFEST_JSON)
_polardot_json_list(video_files filesets video)
if(NOT video_files)
  _polardot_json_list(video_files filesets shader)
  file(GLOB video_named RELATIVE ${PROJECT_SOURCE_DIR}/rtl CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/rtl/polardot_video_*.v)
  list(APPEND video_files ${video_named} polardot_sphere_src.v polardot_dither4.v
       polardot_crc32.v polardot_video_board.v)
  list(REMOVE_DUPLICATES video_files)
endif()
list(TRANSFORM video_files PREPEND ${PROJECT_SOURCE_DIR}/rtl/)
set(video_missing "")
foreach(file IN LISTS video_files)
  if(NOT EXISTS ${file})
    list(APPEND video_missing ${file})
  endif()
endforeach()
if(video_missing)
  message(STATUS "sim/video: no ${video_missing}: polardot-video-sim is not built")
  return()
endif()

set(video_top polardot_video_board)
string(JSON manifest_top ERROR_VARIABLE no_top GET "${json}" video top)
if(NOT no_top)
  set(video_top ${manifest_top})
endif()
# Each table parameter: the manifest's file, else the contract's name.
set(video_tables "")
set(video_table_defs "")
foreach(pair IN ITEMS PROM_FILE:polardot_cos_a12_c12.hex BUMP_FILE:polardot_shader_bump_b4_p8.hex
                      SPEC_FILE:polardot_shader_spec_s10.hex LINE_FILE:polardot_video_line_r200.hex
                      ASIN_FILE:polardot_video_asin_q9.hex)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 param)
  list(GET pair 1 file)
  string(JSON table ERROR_VARIABLE no_table GET "${json}" video tables ${param})
  if(no_table)
    set(table prom/${file})
  endif()
  list(APPEND video_tables "-G${param}=\"${PROJECT_SOURCE_DIR}/rtl/${table}\"")
  # The model reads the files the design loads (video_sim.cpp).
  list(APPEND video_table_defs "POLARDOT_VIDEO_${param}=\"${PROJECT_SOURCE_DIR}/rtl/${table}\"")
endforeach()
set(trace "")
if(POLARDOT_TRACE)
  set(trace TRACE)  # polardot-video-sim --vcd
endif()
polardot_model_library(polardot_video_models)
# Vvideo_board: the core as rtl/ has it.  Vvideo_hsync_late: a fault
# for the timing check to catch (polardot-video-sim --design hsync-late):
# the front porch a clock longer, the back porch a clock shorter.
foreach(build IN ITEMS board hsync_late)
  set(gargs "")
  if(build STREQUAL "hsync_late")
    set(gargs -GH_FRONT=17 -GH_BACK=47)
  endif()
  verilate(polardot_video_models
    SOURCES ${video_files}
    TOP_MODULE ${video_top}
    PREFIX Vvideo_${build}
    ${trace}
    VERILATOR_ARGS -O3 --x-assign fast ${gargs} ${video_tables})
  if(COMMAND polardot_unity_model)
    polardot_unity_model(polardot_video_models Vvideo_${build})
  endif()
endforeach()

polardot_sim_library(polardot_video_sim SOURCES video_sim.cpp
                     LINKS polardot_video_check polardot_video_models polardot_harness)
target_compile_definitions(polardot_video_sim PRIVATE ${video_table_defs})
polardot_sim_tool(polardot-video-sim polardot_video_sim.cpp polardot_video_sim polardot_window
                  polardot_common)
