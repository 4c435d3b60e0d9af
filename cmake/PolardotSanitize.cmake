# SPDX-License-Identifier: Apache-2.0
# POLARDOT_SANITIZE and POLARDOT_FUZZ: AddressSanitizer and UBSan on
# everything (the fuzz build adds libFuzzer's coverage instrumentation).
if(POLARDOT_SANITIZE OR POLARDOT_FUZZ)
  set(POLARDOT_SAN_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                         -fno-omit-frame-pointer -g)
  if(POLARDOT_FUZZ)
    list(APPEND POLARDOT_SAN_FLAGS -fsanitize=fuzzer-no-link)
  endif()
  add_compile_options(${POLARDOT_SAN_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()
