# SPDX-License-Identifier: Apache-2.0
# The synthesized netlists against the RTL (netlist.py, tb_netlist.v): each
# block marked "synth" in rtl/blocks.json, and paper_fast, synthesized for
# iCE40 by synth/synth.sh (Yosys synth_ice40, write_verilog) into
# build/netlist/synth, then simulated in Icarus beside its RTL with Yosys'
# cell models, every output port compared on every clock.  Per block:
#   netlist.synth_<block>    the synthesis (fixture netlist_<block>_a12_c12)
#   netlist.<block>          1000 results at 12/12 under random gaps and
#                            back-pressure, a reset mid-run, seed 1
#   netlist.<block>_mutant   the same on a copy with one LUT's output
#                            inverted: passes only if the bench reports the
#                            mismatch (the bench can fail)
# (make test: fig2 and axis_pipe; the other blocks' with the label board)
# and with the label "board" as well (make board-check, not make test):
#   netlist.<block>_long     4000 results at 12/12, seed 2, on the netlist
#                            exactly as write_verilog wrote it (only its top
#                            renamed; the others run the nets split, faster)
#   netlist.synth_<block>_a8_c8, netlist.<block>_a8_c8, netlist.<block>_a8_c8_mutant
#                            8/8: 5000 results, seed 3, and a mutant
# netlist.pytest: netlist.py's own tests.
find_program(POLARDOT_YOSYS_EXE yosys REQUIRED)
find_program(POLARDOT_PYTEST NAMES pytest-3 pytest REQUIRED)
set(netlist_py ${CMAKE_CURRENT_SOURCE_DIR}/netlist.py)
set(netlist_dir ${PROJECT_BINARY_DIR}/netlist)
set(netlist_sim_tools --yosys ${POLARDOT_YOSYS_EXE} --iverilog ${IVERILOG} --vvp ${VVP})

# The mutant picked for each block's mutant tests (netlist.py --mutant K):
# if a change of the RTL or of Yosys makes it one the bench cannot see (the
# test then says "the mutant survived"), pick another K.
set(netlist_mutant 1)

polardot_blocks(all_blocks)
set(netlist_blocks "")
foreach(block IN LISTS all_blocks)
  polardot_block_get(synth ${block} synth)
  if(synth)
    list(APPEND netlist_blocks ${block})
  endif()
endforeach()
list(APPEND netlist_blocks paper_fast)

# netlist_tests(BLOCK WIDTHS SUFFIX RESULTS SEED LABELS): the synthesis
# fixture, the run and the mutant of one block at one width set.
function(netlist_tests block widths suffix results seed labels)
  set(fixture netlist_${block}${suffix})
  add_test(NAME netlist.synth_${block}${suffix}
           COMMAND python3 ${netlist_py} synth --block ${block} --widths ${widths}
                   --yosys ${POLARDOT_YOSYS_EXE} --out ${netlist_dir}/synth)
  set_tests_properties(netlist.synth_${block}${suffix} PROPERTIES
                       LABELS "${labels}" TIMEOUT 300 FIXTURES_SETUP ${fixture})
  add_test(NAME netlist.${block}${suffix}
           COMMAND python3 ${netlist_py} sim --block ${block} --widths ${widths} ${netlist_sim_tools}
                   --dir ${netlist_dir}/synth --work ${netlist_dir}/run/${block}${suffix}
                   --results ${results} --seed ${seed})
  add_test(NAME netlist.${block}${suffix}_mutant
           COMMAND python3 ${netlist_py} sim --block ${block} --widths ${widths} ${netlist_sim_tools}
                   --dir ${netlist_dir}/synth --work ${netlist_dir}/run/${block}${suffix}_mutant
                   --results ${results} --seed ${seed} --mutant ${netlist_mutant})
  set_tests_properties(netlist.${block}${suffix} netlist.${block}${suffix}_mutant PROPERTIES
                       LABELS "${labels}" TIMEOUT 300 FIXTURES_REQUIRED ${fixture})
endfunction()

# make test runs the paper's block (fig2) and the wrapper around the
# pipelined one (axis_pipe, which holds pipe); the others' 12/12 runs are in
# make board-check with the rest (label board), to keep make test in its
# 15 minutes.
set(netlist_quick fig2 axis_pipe)
foreach(block IN LISTS netlist_blocks)
  if(block IN_LIST netlist_quick)
    netlist_tests(${block} 12:12 "" 1000 1 netlist)
  else()
    netlist_tests(${block} 12:12 "" 1000 1 "netlist;board")
  endif()
  # The fuller run, on the file as written, of the 12/12 synthesis above.
  add_test(NAME netlist.${block}_long
           COMMAND python3 ${netlist_py} sim --block ${block} --widths 12:12 ${netlist_sim_tools}
                   --dir ${netlist_dir}/synth --netlist written
                   --work ${netlist_dir}/run/${block}_long --results 4000 --seed 2)
  set_tests_properties(netlist.${block}_long PROPERTIES
                       LABELS "netlist;board" TIMEOUT 1200 FIXTURES_REQUIRED netlist_${block})
  netlist_tests(${block} 8:8 _a8_c8 5000 3 "netlist;board")
endforeach()

add_test(NAME netlist.pytest
         COMMAND ${POLARDOT_PYTEST} -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_netlist.py)
set_tests_properties(netlist.pytest PROPERTIES LABELS netlist ENVIRONMENT PYTHONDONTWRITEBYTECODE=1)
