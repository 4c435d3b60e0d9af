# SPDX-License-Identifier: Apache-2.0
# polardot-sim-sc (sc_clock, driver and monitor threads) and the TLM-2.0
# targets of tlm_dot.hpp (tb/systemc/test_tlm.cpp, examples/).
polardot_sim_tool(polardot-sim-sc polardot_sim_sc.cpp polardot_cli polardot_scmodels)
