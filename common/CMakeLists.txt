# SPDX-License-Identifier: Apache-2.0
# What every tool shares: the output layer (docs/reliability.md), the command
# line (--version, unknown options, --prom-dir) and the run-time lookup of
# PROM1's table (include/polardot/prom_locate.hpp), and the shader's table
# files written through the output layer (src/shader_hex.cpp: declared in
# golden's shader.hpp, here because polardot_golden does not link this
# library), and the video board's likewise (src/video_hex.cpp, video.hpp).
# The version is compiled into tool_cli.cpp alone, from project(VERSION).
add_library(polardot_common STATIC src/output_file.cpp src/tool_cli.cpp src/prom_locate.cpp
            src/shader_hex.cpp src/video_hex.cpp)
target_include_directories(polardot_common PUBLIC
                           $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(polardot_common PUBLIC polardot_golden CLI11::CLI11
                      PRIVATE $<BUILD_INTERFACE:polardot_warnings>)
set_source_files_properties(src/tool_cli.cpp PROPERTIES
                            COMPILE_DEFINITIONS POLARDOT_VERSION="${PROJECT_VERSION}")

# The tables sit next to the executables (build/prom/), copied at build time
# and again whenever rtl/prom/*.hex changes, so a moved build still finds them.
file(GLOB POLARDOT_PROM_TABLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/rtl/prom/*.hex)
set(copies "")
foreach(table IN LISTS POLARDOT_PROM_TABLES)
  get_filename_component(name ${table} NAME)
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/prom/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${table} ${PROJECT_BINARY_DIR}/prom/${name}
    DEPENDS ${table} COMMENT "Copying ${name} to prom/")
  list(APPEND copies ${PROJECT_BINARY_DIR}/prom/${name})
endforeach()
add_custom_target(polardot_prom_tables ALL DEPENDS ${copies})
add_dependencies(polardot_common polardot_prom_tables)
# cmake --install puts them in share/polardot/prom/ (cmake/PolardotInstall.cmake).
