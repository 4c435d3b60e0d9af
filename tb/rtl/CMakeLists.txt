# SPDX-License-Identifier: Apache-2.0
# The RTL files themselves: Icarus Verilog, the second simulator, on every
# block of the manifest; and the blocks' contract at elaboration
# (rtl/polardot_check.v) in Verilator, Icarus and Yosys.
polardot_catch_test(test_icarus icarus SOURCES test_icarus.cpp LINKS polardot_sim TIMEOUT 600)
find_program(POLARDOT_VERILATOR_EXE verilator REQUIRED)
find_program(POLARDOT_YOSYS_EXE yosys REQUIRED)
polardot_catch_test(test_elaboration elab SOURCES test_elaboration.cpp LINKS polardot_golden
                    TIMEOUT 300)
target_compile_definitions(test_elaboration PRIVATE POLARDOT_VERILATOR="${POLARDOT_VERILATOR_EXE}"
                           POLARDOT_YOSYS="${POLARDOT_YOSYS_EXE}")
