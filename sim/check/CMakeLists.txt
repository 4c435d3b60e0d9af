# SPDX-License-Identifier: Apache-2.0
# The scoreboard: each result against the golden (or formula) model, in order.
polardot_sim_library(polardot_check SOURCES scoreboard.cpp LINKS polardot_vectors polardot_golden)
