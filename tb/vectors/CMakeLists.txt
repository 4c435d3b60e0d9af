# SPDX-License-Identifier: Apache-2.0
# The CSV reader and writer, units, and the bad inputs they refuse.
polardot_catch_test(test_vector_io vectors SOURCES test_vector_io.cpp LINKS polardot_vectors)
