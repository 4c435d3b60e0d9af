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

# The units the block proofs fold or abstract (formal/polardot_formal.sv),
# simulated on every input: MUL1 (rtl/polardot_mul.v) in the configurations
# the blocks use (A_W = B_W = COS_W + 2; one slice unregistered as in
# polardot_fig2 and polardot_pipe, four registered slices as in
# polardot_paper_fast), and polardot_cos with each committed PROM table.
polardot_model_library(polardot_unit_models)
set(unit_trace "")
if(POLARDOT_TRACE)
  set(unit_trace TRACE)  # the harness's trace switch links the trace runtime
endif()
foreach(config "10;1;0" "10;4;1" "14;1;0" "14;4;1" "16;1;0" "16;4;1")
  list(GET config 0 w)
  list(GET config 1 chunks)
  list(GET config 2 reg)
  verilate(polardot_unit_models
    SOURCES ${PROJECT_SOURCE_DIR}/rtl/polardot_check.v ${PROJECT_SOURCE_DIR}/rtl/polardot_pipereg.v
            ${PROJECT_SOURCE_DIR}/rtl/polardot_mul.v
    TOP_MODULE polardot_mul
    PREFIX Vpolardot_mul_w${w}_c${chunks}_r${reg}
    ${unit_trace}
    VERILATOR_ARGS -O3 --x-assign fast -GA_W=${w} -GB_W=${w} -GCHUNKS=${chunks} -GREG=${reg})
  polardot_unity_model(polardot_unit_models Vpolardot_mul_w${w}_c${chunks}_r${reg})
endforeach()
foreach(widths "12;12" "8;8" "10;14")
  list(GET widths 0 a)
  list(GET widths 1 c)
  verilate(polardot_unit_models
    SOURCES ${PROJECT_SOURCE_DIR}/rtl/polardot_check.v ${PROJECT_SOURCE_DIR}/rtl/polardot_rom.v
            ${PROJECT_SOURCE_DIR}/rtl/polardot_cos.v
    TOP_MODULE polardot_cos
    PREFIX Vpolardot_cos_a${a}_c${c}
    ${unit_trace}
    VERILATOR_ARGS -O3 --x-assign fast --timescale 1ns/1ns -GANGLE_W=${a} -GCOS_W=${c}
                   "-GPROM_FILE=\"${PROJECT_SOURCE_DIR}/rtl/prom/polardot_cos_a${a}_c${c}.hex\"")
  polardot_unity_model(polardot_unit_models Vpolardot_cos_a${a}_c${c})
endforeach()
polardot_catch_test(test_units units SOURCES test_units.cpp LINKS polardot_unit_models polardot_harness
                    TIMEOUT 900)
