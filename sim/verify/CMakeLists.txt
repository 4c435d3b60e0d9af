# SPDX-License-Identifier: Apache-2.0
# polardot-verify: every distinct input of the pipelined block, sharded and
# restartable (docs/performance.md).
polardot_sim_library(polardot_verify SOURCES exhaustive.cpp LINKS polardot_vectors polardot_common)
# The sweep runs the bench's loop (bench/bench_loops.hpp) on each unit.
polardot_sim_tool(polardot-verify polardot_verify.cpp polardot_verify polardot_bench polardot_harness
                  polardot_vmodels)
