# SPDX-License-Identifier: Apache-2.0
# polardot-render (docs/render.md): a bump-mapped scene shaded with every dot
# product through a Verilated block, its reference and error map as PNG.
# polardot-shade (docs/shader.md): the same scene's G-buffer through the
# Verilated shader, every pixel checked against the shader's model, and
# shown live in an SDL2 window (--window) when SDL2 is there.
find_package(PNG REQUIRED)
find_package(SDL2 QUIET)
# The scenes and PNG images, which both tools use; the shader's tool does not
# need the blocks' Verilated models (make shade builds only its own).
add_library(polardot_scene STATIC src/image.cpp src/scene.cpp)
target_include_directories(polardot_scene PUBLIC include)
target_link_libraries(polardot_scene PUBLIC polardot_golden polardot_common PNG::PNG
                      PRIVATE polardot_warnings)
add_library(polardot_render STATIC src/render.cpp)
target_link_libraries(polardot_render PUBLIC polardot_scene polardot_harness polardot_vmodels
                      PRIVATE polardot_warnings)
add_executable(polardot-render polardot_render.cpp)
target_link_libraries(polardot-render PRIVATE polardot_render CLI11::CLI11 polardot_warnings)

# The SDL2 window (polardot-shade --window, polardot-video-sim --window).
add_library(polardot_window STATIC src/window.cpp)
target_include_directories(polardot_window PUBLIC include)
target_link_libraries(polardot_window PUBLIC polardot_scene PRIVATE polardot_warnings)
if(SDL2_FOUND)
  target_compile_definitions(polardot_window PRIVATE POLARDOT_HAVE_SDL2=1)
  target_link_libraries(polardot_window PRIVATE SDL2::SDL2)
else()
  message(STATUS "SDL2 not found: the tools' --window is not built (Debian: libsdl2-dev)")
  target_compile_definitions(polardot_window PRIVATE POLARDOT_HAVE_SDL2=0)
endif()
add_library(polardot_shade STATIC src/shade.cpp)
target_link_libraries(polardot_shade PUBLIC polardot_scene polardot_window polardot_shade_sim
                      PRIVATE polardot_warnings)
add_executable(polardot-shade polardot_shade.cpp)
target_link_libraries(polardot-shade PRIVATE polardot_shade CLI11::CLI11 polardot_warnings)
install(TARGETS polardot-render polardot-shade RUNTIME DESTINATION bin)
