# SPDX-License-Identifier: Apache-2.0
# Angle vectors: the CSV reader and writer (docs/formats.md), corners, seeded
# random vectors and stall patterns.
polardot_sim_library(polardot_vectors SOURCES vector_io.cpp stimulus.cpp LINKS polardot_common)
