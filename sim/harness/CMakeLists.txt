# SPDX-License-Identifier: Apache-2.0
# The Verilated adapters (harness.hpp, block_dut.hpp, study_dut.hpp), checked
# traces, and the stream loop that drives a block's pins.  The model classes
# come from rtl/ (polardot_vmodels, polardot_study_models).
polardot_sim_library(polardot_harness SOURCES stream.cpp LINKS polardot_check polardot_vectors)
