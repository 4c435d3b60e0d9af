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
