# SPDX-License-Identifier: Apache-2.0
# The exhaustive sweep's logic, shards, restarts and merge (on the 8/8
# space), and the bench loops' result streams.
polardot_catch_test(test_verify verify SOURCES test_verify.cpp LINKS polardot_sim TIMEOUT 600)
# The GNU parallel recipe of docs/performance.md, run locally: 2 slots, a
# job killed, --resume-failed, --merge (Debian's parallel).
find_program(POLARDOT_PARALLEL parallel REQUIRED)
add_test(NAME verify.gnu_parallel_recipe_kill_resume_merge
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/parallel_recipe.sh $<TARGET_FILE:polardot-verify>
                 ${PROJECT_BINARY_DIR}/verify-parallel-recipe)
set_tests_properties(verify.gnu_parallel_recipe_kill_resume_merge PROPERTIES TIMEOUT 300 LABELS verify)
