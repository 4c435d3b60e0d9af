# SPDX-License-Identifier: Apache-2.0
# The golden model against its definition (docs/formats.md), its accuracy,
# and the committed PROM1 tables against a fresh generation.
polardot_catch_test(test_golden golden SOURCES test_golden.cpp LINKS polardot_vectors)
polardot_catch_test(test_prom_files prom SOURCES test_prom_files.cpp LINKS polardot_golden)
polardot_catch_test(test_narrow golden SOURCES test_narrow.cpp LINKS polardot_golden)
# The shader's model (golden/include/polardot/shader.hpp) against its contract;
# polardot_common for the hex writers (the output layer).
polardot_catch_test(test_shader_model golden SOURCES test_shader.cpp LINKS polardot_common)
# The video board's model (golden/include/polardot/video.hpp) against its
# contract; zlib's crc32 checks the frames' CRC.
find_package(ZLIB REQUIRED)
polardot_catch_test(test_video_model golden SOURCES test_video.cpp LINKS polardot_golden ZLIB::ZLIB)
