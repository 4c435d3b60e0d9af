# SPDX-License-Identifier: Apache-2.0
# The bit-exact models of docs/formats.md: the cosine table, eq. (7), the
# other formulas of the cost study, the double-precision reference, the
# accuracy sweeps, the cycle models of the blocks' registers, and the shader's
# model (shader.cpp; its hex writers are polardot_common's, common/src/shader_hex.cpp),
# and the video board's (video.cpp: the shader racing the beam; its hex
# writers common/src/video_hex.cpp).
add_library(polardot_golden STATIC
    src/widths.cpp
    src/cos_table.cpp
    src/golden.cpp
    src/reference.cpp
    src/angles.cpp
    src/prom_hex.cpp
    src/fig2_cycle_model.cpp
    src/accuracy.cpp
    src/formulas.cpp
    src/study_cycle_model.cpp
    src/shader.cpp
    src/shader_cycle_model.cpp
    src/video.cpp)
# (BUILD_INTERFACE: the installed include dir is cmake/PolardotInstall.cmake's.)
target_include_directories(polardot_golden PUBLIC
                           $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(polardot_golden PUBLIC Threads::Threads
                      PRIVATE $<BUILD_INTERFACE:polardot_warnings>)

add_subdirectory(tools)
