# SPDX-License-Identifier: Apache-2.0
# The SystemC bench (sc_clock, driver and monitor threads) and the TLM-2.0
# targets; the cycle-accurate target runs the C++ Verilated build.
# Its own Catch2 runner: SystemC's main calls sc_main, which runs the session.
add_executable(test_tlm test_tlm.cpp)
target_link_libraries(test_tlm PRIVATE polardot_sim polardot_vmodels Catch2::Catch2
                      polardot_warnings)
verilator_link_systemc(test_tlm)
catch_discover_tests(test_tlm TEST_PREFIX "tlm." PROPERTIES LABELS tlm)
add_test(NAME sc.pipe_random_under_stalls
         COMMAND polardot-sim-sc --design pipe --corners --random 100000 --seed 13
                 --stall-in 0.3 --stall-out 0.4 --burst 3)
add_test(NAME sc.random_and_corners_under_stalls
         COMMAND polardot-sim-sc --corners --random 100000 --seed 11
                 --stall-in 0.3 --stall-out 0.4 --burst 3)
add_test(NAME sc.random_no_stalls_3_clocks_per_result
         COMMAND polardot-sim-sc --random 100000 --seed 12)
set_tests_properties(sc.random_no_stalls_3_clocks_per_result PROPERTIES
    PASS_REGULAR_EXPRESSION "clocks per result   3.00.*PASS: 100000 results, 0 mismatches")
