# SPDX-License-Identifier: Apache-2.0
# Synthesis (Yosys synth_ice40) of the blocks marked "synth" in rtl/blocks.json,
# and the cost study's report on a reduced set: three blocks without place
# and route, 10^6 random vectors; the committed docs/hardware.md must agree
# with it where the results are deterministic.
add_test(NAME synth.ice40_fig2_and_pipe
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/synth.sh --check --out ${PROJECT_BINARY_DIR}/synth)
set_tests_properties(synth.ice40_fig2_and_pipe PROPERTIES TIMEOUT 600 FIXTURES_SETUP synth_out)

set(report_dir ${PROJECT_BINARY_DIR}/report-test)
add_test(NAME report.quick_cost_rows
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cost.sh --no-pnr --only pts_pipe --only paper_fast
                 --only kim_seq --out ${report_dir}/cost)
set_tests_properties(report.quick_cost_rows PROPERTIES TIMEOUT 600 FIXTURES_SETUP quick_cost)
add_test(NAME report.quick_three_blocks
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/report.py --quick --check --seeds 0
                 --build ${PROJECT_BINARY_DIR} --cost ${report_dir}/cost
                 --out ${report_dir}/hardware.md --png ${report_dir}/hardware.png
                 --against ${PROJECT_SOURCE_DIR}/docs/hardware.md)
set_tests_properties(report.quick_three_blocks PROPERTIES TIMEOUT 600 FIXTURES_REQUIRED quick_cost)
