# SPDX-License-Identifier: Apache-2.0
# The exhaustive sweep's logic, shards, restarts and merge (on the 8/8
# space), and the bench loops' result streams.
polardot_catch_test(test_verify verify SOURCES test_verify.cpp LINKS polardot_sim TIMEOUT 600)
