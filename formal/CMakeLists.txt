# SPDX-License-Identifier: Apache-2.0
# Bounded proofs of the handshakes (formal/prove.sh, Yosys sat); make formal
# runs them deeper.
add_test(NAME formal.handshakes_24_clocks_both_designs
         COMMAND ${CMAKE_COMMAND} -E env POLARDOT_FORMAL_OUT=${PROJECT_BINARY_DIR}/formal
                 bash ${CMAKE_CURRENT_SOURCE_DIR}/prove.sh 24)
set_tests_properties(formal.handshakes_24_clocks_both_designs PROPERTIES TIMEOUT 900)
