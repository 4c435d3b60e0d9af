# SPDX-License-Identifier: Apache-2.0
# The unbounded proofs of polardot_fig2, polardot_pipe, polardot_paper_fast and polardot_axis
# (formal/prove.py: Yosys, then ABC's k-induction), the covers that show each
# property is reached, and the mutants each property must reject
# (docs/verification.md, "Formal proofs").  Three tests so that ctest -j runs
# them side by side; each writes its jobs' JSON beside its logs.
# The AXI4-Stream wrapper around fig2 and pipe (axis_fig2, axis_pipe) has
# its own three, at 8/8 here (make formal adds 12/12 and 10/14): the proofs
# in make test, the covers and mutants with the long tests.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(kind proof cover mutant)
  add_test(NAME formal.${kind}s
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/prove.py --only ${kind}
                   --designs fig2,pipe,paper_fast
                   --jobs 1 --out ${PROJECT_BINARY_DIR}/formal/${kind}s
                   --json ${PROJECT_BINARY_DIR}/formal/${kind}s.json)
  set_tests_properties(formal.${kind}s PROPERTIES TIMEOUT 900 LABELS formal)
  add_test(NAME formal.axis_${kind}s
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/prove.py --only ${kind}
                   --designs axis_fig2,axis_pipe --widths 8:8
                   --jobs 1 --out ${PROJECT_BINARY_DIR}/formal/axis_${kind}s
                   --json ${PROJECT_BINARY_DIR}/formal/axis_${kind}s.json)
  set_tests_properties(formal.${kind}s PROPERTIES COST 60)
  if(kind STREQUAL "mutant")
    # The mutants (about 75 s) run with the long tests too (make tidy, after
    # make test in CI); make test keeps the proofs and the covers.
    set_tests_properties(formal.${kind}s PROPERTIES LABELS "formal;long")
  endif()
  if(kind STREQUAL "proof")
    set_tests_properties(formal.axis_${kind}s PROPERTIES TIMEOUT 900 LABELS formal)
  else()
    # The wrapper's covers and mutants (about 80 s) run with the long tests
    # (make tidy, after make test in CI), to keep make test in its budget.
    set_tests_properties(formal.axis_${kind}s PROPERTIES TIMEOUT 900 LABELS "formal;long")
  endif()
endforeach()

# The reduction and the control paths on Yosys' netlist (formal/structure.py):
# rg2_q and rg4_q reach nothing but SUM3, in_ready_o and out_valid_o depend
# on no angle, in_ready_o comes from registers, polardot_axis' s_axis_tready
# and m_axis_tvalid come from registers; and the mutants that break each
# are caught.
add_test(NAME lint.structure_reduction_control_ready
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/structure.py --with-mutants
                 --json ${PROJECT_BINARY_DIR}/formal/structure.json)
set_tests_properties(lint.structure_reduction_control_ready PROPERTIES TIMEOUT 300 LABELS lint)

# The fixed sample of the mutation score (scripts/mutate.py --sample): each
# must be killed, so the score cannot quietly decay; make mutate runs all.
add_test(NAME mutate.sample
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/mutate.py --sample --jobs 1
                 --out ${PROJECT_BINARY_DIR}/mutate-sample)
set_tests_properties(mutate.sample PROPERTIES TIMEOUT 600 LABELS mutate)

# The board's frame decoder and encoder (formal/prove_frames.py): their
# properties proved at three widths each and every cover reached (about
# 20 s, make test); each mutant of formal/frame_mutants.json rejected (about
# 50 s, with the long tests: make tidy).
add_test(NAME formal.frames
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/prove_frames.py
                 --only proof,cover --out ${PROJECT_BINARY_DIR}/formal/frames
                 --json ${PROJECT_BINARY_DIR}/formal/frames.json)
set_tests_properties(formal.frames PROPERTIES TIMEOUT 600 LABELS formal)
add_test(NAME formal.frames_mutants
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/prove_frames.py
                 --only mutant --out ${PROJECT_BINARY_DIR}/formal/frames_mutants
                 --json ${PROJECT_BINARY_DIR}/formal/frames_mutants.json)
set_tests_properties(formal.frames_mutants PROPERTIES TIMEOUT 600 LABELS "formal;long")

# The shader (formal/prove_shader.py): every property of
# formal/polardot_shader_formal.sv proved for each unit's stand-in, and the
# lemmas the proof takes of the reloading units proved on the real UNIT 1
# and UNIT 2 (make test, about 1 minute on 2 cores); every cover reached
# and each mutant of formal/shader_mutants.json rejected by each property it
# names (label long: make tidy, after make test in CI; about 5 minutes on 2
# cores), and the proofs at a second width set (make formal: both).
add_test(NAME formal.shader
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/prove_shader.py
                 --only proof,unit --jobs 1 --out ${PROJECT_BINARY_DIR}/formal/shader
                 --json ${PROJECT_BINARY_DIR}/formal/shader.json)
set_tests_properties(formal.shader PROPERTIES TIMEOUT 900 LABELS formal COST 60)
add_test(NAME formal.shader_covers_mutants
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/prove_shader.py
                 --only cover,mutant --jobs 1 --out ${PROJECT_BINARY_DIR}/formal/shader_more
                 --json ${PROJECT_BINARY_DIR}/formal/shader_more.json)
set_tests_properties(formal.shader_covers_mutants PROPERTIES TIMEOUT 1800 LABELS "formal;long")
add_test(NAME formal.shader_widths
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/prove_shader.py
                 --only proof,unit --widths 6:10:2:3:5 --jobs 1
                 --out ${PROJECT_BINARY_DIR}/formal/shader_widths
                 --json ${PROJECT_BINARY_DIR}/formal/shader_widths.json)
set_tests_properties(formal.shader_widths PROPERTIES TIMEOUT 900 LABELS "formal;long")
