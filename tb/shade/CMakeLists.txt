# SPDX-License-Identifier: Apache-2.0
# The shader (rtl/polardot_shader.v): the Verilated builds against the
# golden model, polardot-shade as a user runs it, the committed tables.
polardot_catch_test(test_shader_rtl shade SOURCES test_shader_rtl.cpp LINKS polardot_shade_sim)
add_test(NAME shade.tables_committed
         COMMAND $<TARGET_FILE:polardot-shader-tables> --check
                 --bump ${POLARDOT_SHADER_BUMP} --spec ${POLARDOT_SHADER_SPEC})
set_tests_properties(shade.tables_committed PROPERTIES LABELS shade)
polardot_catch_test(test_shade_tool shade SOURCES test_shade_tool.cpp LINKS polardot_shade)
# --window under Xvfb: a screenshot equals the PNG (Debian's xvfb, imagemagick).
add_test(NAME shade.window_screenshot
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window_screenshot.sh $<TARGET_FILE:polardot-shade>
                 ${CMAKE_CURRENT_BINARY_DIR}/window)
set_tests_properties(shade.window_screenshot PROPERTIES LABELS shade TIMEOUT 60)
polardot_window_test_env(shade.window_screenshot)

# Icarus against Verilator on whole frames (test_shader_icarus.cpp, its bench
# icarus/tb_shader_file.v): the manifest's Verilated builds of UNIT 0 and 1,
# and its UNIT 2 build without PIXEL_LH (one is made here, Vshader_agree_cart,
# if the manifest has none).
get_property(shade_json GLOBAL PROPERTY POLARDOT_MANIFEST_JSON)
set(shade_cart_build "")
foreach(build IN LISTS POLARDOT_SHADER_BUILDS)
  string(JSON build_unit ERROR_VARIABLE no_unit GET "${shade_json}" shaders builds ${build} UNIT)
  string(JSON build_lh ERROR_VARIABLE no_lh GET "${shade_json}" shaders builds ${build} PIXEL_LH)
  if(no_lh)
    set(build_lh 0)
  endif()
  if(NOT no_unit AND build_unit EQUAL 2 AND build_lh EQUAL 0 AND NOT shade_cart_build)
    set(shade_cart_build ${build})
  endif()
endforeach()
set(shade_agree_links polardot_shade)
if(NOT shade_cart_build)
  set(shade_cart_build shader_agree_cart)
  _polardot_json_list(shade_agree_files filesets shader)
  list(TRANSFORM shade_agree_files PREPEND ${PROJECT_SOURCE_DIR}/rtl/)
  polardot_model_library(polardot_shade_agree_models)
  verilate(polardot_shade_agree_models
    SOURCES ${shade_agree_files}
    TOP_MODULE polardot_shader
    PREFIX Vshader_agree_cart
    VERILATOR_ARGS -O3 --x-assign fast -GUNIT=2
        "-GPROM_FILE=\"${PROJECT_SOURCE_DIR}/rtl/prom/polardot_cos_a12_c12.hex\""
        "-GBUMP_FILE=\"${POLARDOT_SHADER_BUMP}\""
        "-GSPEC_FILE=\"${POLARDOT_SHADER_SPEC}\"")
  polardot_unity_model(polardot_shade_agree_models Vshader_agree_cart)
  list(APPEND shade_agree_links polardot_shade_agree_models)
endif()
polardot_catch_test(test_shader_icarus shade SOURCES test_shader_icarus.cpp
                    LINKS ${shade_agree_links} TIMEOUT 120)
target_compile_definitions(test_shader_icarus PRIVATE
    POLARDOT_SHADER_CART_HEADER="V${shade_cart_build}.h"
    POLARDOT_SHADER_CART_MODEL=V${shade_cart_build}
    POLARDOT_SHADER_ICARUS_TB="${CMAKE_CURRENT_SOURCE_DIR}/icarus/tb_shader_file.v")
