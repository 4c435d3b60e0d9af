# SPDX-License-Identifier: Apache-2.0
# The README's TLM-2.0 initiator, built and run as a test.
add_executable(example_tlm_initiator tlm_initiator.cpp)
target_link_libraries(example_tlm_initiator PRIVATE polardot_sim polardot_vmodels)
verilator_link_systemc(example_tlm_initiator)
add_test(NAME tlm.readme_example COMMAND example_tlm_initiator)
set_tests_properties(tlm.readme_example PROPERTIES PASS_REGULAR_EXPRESSION "after 60 ns")
