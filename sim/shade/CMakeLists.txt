# SPDX-License-Identifier: Apache-2.0
# The shader (rtl/polardot_shader.v) Verilated, one class per build of
# rtl/blocks.json's "shaders" (V<name>, traced), and its driver
# (shader_dut.hpp).  The tables' committed files are the models' defaults;
# the tools pass the tables they use as +polardot_bump= and +polardot_spec=.
get_property(json GLOBAL PROPERTY POLARDOT_MANIFEST_JSON)
_polardot_json_list(shader_files filesets shader)
list(TRANSFORM shader_files PREPEND ${PROJECT_SOURCE_DIR}/rtl/)
string(JSON bump_table GET "${json}" shaders bump_table)
string(JSON spec_table GET "${json}" shaders spec_table)
string(JSON prom_table GET "${json}" prom_table)
string(REPLACE "{angle_w}" 12 prom_table ${prom_table})
string(REPLACE "{cos_w}" 12 prom_table ${prom_table})
set(POLARDOT_SHADER_BUMP ${PROJECT_SOURCE_DIR}/rtl/${bump_table} CACHE INTERNAL "")
set(POLARDOT_SHADER_SPEC ${PROJECT_SOURCE_DIR}/rtl/${spec_table} CACHE INTERNAL "")

polardot_model_library(polardot_shader_models)
string(JSON n LENGTH "${json}" shaders builds)
math(EXPR last "${n} - 1")
set(POLARDOT_SHADER_BUILDS "" CACHE INTERNAL "")
foreach(i RANGE ${last})
  string(JSON name MEMBER "${json}" shaders builds ${i})
  string(JSON count LENGTH "${json}" shaders builds ${name})
  set(gargs "")
  math(EXPR plast "${count} - 1")
  foreach(j RANGE ${plast})
    string(JSON pname MEMBER "${json}" shaders builds ${name} ${j})
    string(JSON pvalue GET "${json}" shaders builds ${name} ${pname})
    list(APPEND gargs -G${pname}=${pvalue})
  endforeach()
  set(trace "")
  if(POLARDOT_TRACE)
    set(trace TRACE)
  endif()
  verilate(polardot_shader_models
    SOURCES ${shader_files}
    TOP_MODULE polardot_shader
    PREFIX V${name}
    ${trace}
    VERILATOR_ARGS -O3 --x-assign fast ${gargs}
        "-GPROM_FILE=\"${PROJECT_SOURCE_DIR}/rtl/${prom_table}\""
        "-GBUMP_FILE=\"${POLARDOT_SHADER_BUMP}\""
        "-GSPEC_FILE=\"${POLARDOT_SHADER_SPEC}\"")
  polardot_unity_model(polardot_shader_models V${name})
  list(APPEND POLARDOT_SHADER_BUILDS ${name})
  set(POLARDOT_SHADER_BUILDS ${POLARDOT_SHADER_BUILDS} CACHE INTERNAL "")
endforeach()

add_library(polardot_shade_sim INTERFACE)
target_include_directories(polardot_shade_sim INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/sim>)
target_link_libraries(polardot_shade_sim INTERFACE polardot_shader_models polardot_harness
                      polardot_vectors polardot_golden)
target_compile_definitions(polardot_shade_sim INTERFACE
    POLARDOT_SHADER_BUMP="${POLARDOT_SHADER_BUMP}" POLARDOT_SHADER_SPEC="${POLARDOT_SHADER_SPEC}")
