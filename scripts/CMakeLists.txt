# SPDX-License-Identifier: Apache-2.0
# The scripts' checks: the generated blocks of README.md and docs/
# (scripts/docs.py), the README's examples, the scripts' own pytest tests,
# the fuzz smoke run and clang-tidy.

# Each generated block must be what the current RTL and tools give, for the
# deterministic figures (cell counts, accuracies, clocks per result).
# `make docs` rewrites them.  The synth block reads the synth test's output.
foreach(block IN ITEMS synth-table sim-summary accuracy-table cost-summary bench-summary
                       render-summary render-caption shade-summary verify-summary mutation-table
                       narrow-table shader-cost)
  string(REPLACE "-" "_" tname ${block})
  add_test(NAME docs.${tname}
           COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs.py check --fast --only ${block}
                   --build ${PROJECT_BINARY_DIR})
  # 77: bench-summary before any `make bench` (no docs/performance.json),
  # shader-cost before any `make shader-report` (no docs/shader-cost.json)
  set_tests_properties(docs.${tname} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
endforeach()
set_tests_properties(docs.synth_table PROPERTIES FIXTURES_REQUIRED synth_out)

# The README's commands on examples/*.csv give examples/*.expected.csv.
add_test(NAME examples.readme_commands
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs.py examples --build ${PROJECT_BINARY_DIR})

# The scripts' own tests (Debian's python3-pytest, scripts/setup-deps.sh);
# test_exit_statuses.py runs the tools of this build.
find_program(POLARDOT_PYTEST NAMES pytest-3 pytest REQUIRED)
add_test(NAME scripts.pytest
         COMMAND ${POLARDOT_PYTEST} -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set_tests_properties(scripts.pytest PROPERTIES ENVIRONMENT POLARDOT_BUILD=${PROJECT_BINARY_DIR})

add_test(NAME fuzz.smoke_15s_per_target
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz.sh 15 ${PROJECT_BINARY_DIR}/fuzz)
# Label "long" (make tidy, after make test in CI): it builds the fuzz
# preset with clang and runs each target 15 s, about two minutes of a
# 2-core run that make test's 15-minute budget has no room for.
set_tests_properties(fuzz.smoke_15s_per_target PROPERTIES TIMEOUT 600 LABELS long)

# Label "long": the longest test by far (634 s of a 2-core run), run by
# `make tidy` after `make test` (.ci/run), not by `make test`.
add_test(NAME lint.clang_tidy
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/clang-tidy.sh ${PROJECT_BINARY_DIR})
set_tests_properties(lint.clang_tidy PROPERTIES TIMEOUT 1500 LABELS long)

# docs/narrowing.json is what the current models give: the search of the
# narrower products of (2) and (3) run again (about 20 s).
add_test(NAME docs.narrowing_record
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/narrow.py --build ${PROJECT_BINARY_DIR}
                 --check ${PROJECT_SOURCE_DIR}/docs/narrowing.json)
set_tests_properties(docs.narrowing_record PROPERTIES TIMEOUT 300)
