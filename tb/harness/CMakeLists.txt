# SPDX-License-Identifier: Apache-2.0
# The Verilated blocks through the harness: results bit-exact, registers
# against the cycle models every clock, stalls, reset, waveforms.
polardot_catch_test(test_rtl rtl SOURCES test_rtl.cpp LINKS polardot_sim polardot_vmodels
                    TIMEOUT 900)
# polardot_vmodels brings the VCD runtime the harness refers to.
polardot_catch_test(test_formulas study SOURCES test_formulas.cpp
                    LINKS polardot_sim polardot_study_models polardot_vmodels TIMEOUT 600)
polardot_catch_test(test_waveform wave SOURCES test_waveform.cpp LINKS polardot_sim)

# polardot-sim as the README runs it.
add_test(NAME sim.pipe_10e6_random_one_clock_per_result
         COMMAND polardot-sim --design pipe --random 1000000 --seed 1)
set_tests_properties(sim.pipe_10e6_random_one_clock_per_result PROPERTIES
    PASS_REGULAR_EXPRESSION "clocks per result   1.00.*PASS: 1000000 results, 0 mismatches")
add_test(NAME sim.seq_corners_and_10e5_random_three_clocks_per_result
         COMMAND polardot-sim --corners --random 100000 --seed 1)
set_tests_properties(sim.seq_corners_and_10e5_random_three_clocks_per_result PROPERTIES
    PASS_REGULAR_EXPRESSION "clocks per result   3.00.*PASS: 100760 results, 0 mismatches")
# Soak: 10^6 vectors per design under bursty stalls (make soak runs 10^7).
foreach(design IN ITEMS seq pipe)
  add_test(NAME soak.${design}_10e6_under_stalls
           COMMAND polardot-sim --design ${design} --random 1000000 --seed 6
                   --stall-in 0.3 --stall-out 0.4 --burst 4)
  set_tests_properties(soak.${design}_10e6_under_stalls PROPERTIES
                       PASS_REGULAR_EXPRESSION "PASS: 1000000 results, 0 mismatches")
endforeach()
