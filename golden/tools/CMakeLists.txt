# SPDX-License-Identifier: Apache-2.0
# The golden model's own tools: PROM1's table generator and the accuracy sweeps.
add_executable(polardot-prom polardot_prom.cpp)
target_link_libraries(polardot-prom PRIVATE polardot_common CLI11::CLI11 polardot_warnings)

add_executable(polardot-accuracy polardot_accuracy.cpp)
target_link_libraries(polardot-accuracy PRIVATE polardot_common CLI11::CLI11 polardot_warnings)

install(TARGETS polardot-prom polardot-accuracy RUNTIME DESTINATION bin)
