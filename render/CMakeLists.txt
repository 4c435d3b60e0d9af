# SPDX-License-Identifier: Apache-2.0
# polardot-render (docs/render.md): a bump-mapped scene shaded with every dot
# product through a Verilated block, its reference and error map as PNG.
find_package(PNG REQUIRED)
add_library(polardot_render STATIC src/image.cpp src/render.cpp)
target_include_directories(polardot_render PUBLIC include)
target_link_libraries(polardot_render PUBLIC polardot_harness polardot_vmodels
                      PNG::PNG PRIVATE polardot_warnings)
add_executable(polardot-render polardot_render.cpp)
target_link_libraries(polardot-render PRIVATE polardot_render CLI11::CLI11 polardot_warnings)
install(TARGETS polardot-render RUNTIME DESTINATION bin)
