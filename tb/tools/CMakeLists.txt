# SPDX-License-Identifier: Apache-2.0
# The tools as a user runs them: options, exit statuses, hostile inputs,
# every output on links, devices, FIFOs, full disks and closed pipes
# (docs/reliability.md), and the renderer.
polardot_catch_test(test_cli cli SOURCES test_cli.cpp LINKS polardot_sim polardot_vmodels)
polardot_catch_test(test_hostile hostile SOURCES test_hostile.cpp)
# polardot_vmodels brings Verilator's runtime, whose FST reader the test uses.
polardot_catch_test(test_outputs outputs SOURCES test_outputs.cpp LINKS polardot_sim polardot_vmodels
                    TIMEOUT 900)
polardot_catch_test(test_render render SOURCES test_render.cpp LINKS polardot_render)
