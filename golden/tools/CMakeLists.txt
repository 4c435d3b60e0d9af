# SPDX-License-Identifier: Apache-2.0
# The golden model's own tools: PROM1's table generator, the shader's tables,
# the video board's tables, and the accuracy sweeps.
add_executable(polardot-prom polardot_prom.cpp)
target_link_libraries(polardot-prom PRIVATE polardot_common CLI11::CLI11 polardot_warnings)

add_executable(polardot-accuracy polardot_accuracy.cpp)
target_link_libraries(polardot-accuracy PRIVATE polardot_common CLI11::CLI11 polardot_warnings)

# The shader's bump and specular tables (docs/formats.md, "The shader").
add_executable(polardot-shader-tables polardot_shader_tables.cpp)
target_link_libraries(polardot-shader-tables PRIVATE polardot_common CLI11::CLI11 polardot_warnings)

# The video board's line and arcsine tables (docs/formats.md, "The video board").
add_executable(polardot-video-tables polardot_video_tables.cpp)
target_link_libraries(polardot-video-tables PRIVATE polardot_common CLI11::CLI11 polardot_warnings)

install(TARGETS polardot-prom polardot-accuracy polardot-shader-tables polardot-video-tables
        RUNTIME DESTINATION bin)
