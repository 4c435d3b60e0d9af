# SPDX-License-Identifier: Apache-2.0
# The libFuzzer targets (scripts/fuzz.sh, preset "fuzz"): clang, ASan and
# UBSan, the CSV reader (and golden.dot() of what it reads, against the
# contract of tb/common/contract.hpp) and the options, no Verilated model.
foreach(target IN ITEMS vectors options)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE polardot_cli)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/tb/common)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
