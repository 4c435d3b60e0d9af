# SPDX-License-Identifier: Apache-2.0
# polardot-sim: the options shared with polardot-sim-sc (and, the vector options,
# the main's steps and the summary's parts, with polardot-uart), the summary, the main.
polardot_sim_library(polardot_cli SOURCES cli.cpp summary.cpp
                     LINKS polardot_harness polardot_vectors polardot_common)
if(TARGET polardot_vmodels)
  polardot_sim_tool(polardot-sim polardot_sim.cpp polardot_cli polardot_vmodels)
endif()
