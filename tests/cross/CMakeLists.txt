# tests/cross — the firmware on other targets (docs/integration.md).
#   Host build (preset cross-host): attsim_golden_gen, the golden-vector generator, exported to
#     attsim-host-tools.cmake for the cross builds; its run is a ctest check of its own.
#   Cross build (presets cross-<target>, ATTSIM_CROSS_TARGET and ATTSIM_HOST_TOOLS set): the firmware
#     compiled with stack analysis, a golden checker per scalar (a bare-metal image or a Linux program)
#     linking the whole public C API, its image/budget check after every link (check_image.py), and
#     ctest entries running it under qemu twice (run_twice.cmake).
set(golden_c_options -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wdouble-promotion
    -Werror)
find_program(ATTSIM_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ATTSIM_PYTHON3)
  find_program(ATTSIM_PYTHON3 python3 REQUIRED)
endif()

# The closed-loop library is built where something links it (the Linux targets' B-dot suite, the targets
# that carry its row below); elsewhere here it would be one more compile of the C API that nothing uses.
set_target_properties(attsim_firmware_closed_loop PROPERTIES EXCLUDE_FROM_ALL TRUE)

if(NOT CMAKE_CROSSCOMPILING)
  # The generator calls the standard C API only: that unit and the status names, compiled with the
  # library's own flags, rather than the whole archive (its other C API units are most of this build).
  set_target_properties(attsim_firmware PROPERTIES EXCLUDE_FROM_ALL TRUE)
  add_library(attsim_golden_firmware STATIC ${PROJECT_SOURCE_DIR}/firmware/src/c_api.cpp
              ${ATTSIM_FIRMWARE_STATUS_SOURCES})
  target_link_libraries(attsim_golden_firmware PUBLIC attsim_firmware_headers)
  target_compile_definitions(attsim_golden_firmware PRIVATE $<TARGET_PROPERTY:attsim_firmware,COMPILE_DEFINITIONS>)
  target_compile_options(attsim_golden_firmware PRIVATE $<TARGET_PROPERTY:attsim_firmware,COMPILE_OPTIONS>)
  foreach(s f d)
    add_library(attsim_golden_${s} STATIC golden_scenarios.c golden_run.c)
    target_link_libraries(attsim_golden_${s} PUBLIC attsim_golden_firmware)
    target_include_directories(attsim_golden_${s} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(attsim_golden_${s} PRIVATE ${golden_c_options})
    set_target_properties(attsim_golden_${s} PROPERTIES C_EXTENSIONS OFF)
  endforeach()
  target_compile_definitions(attsim_golden_f PRIVATE GOLDEN_SCALAR_FLOAT)
  target_compile_definitions(attsim_golden_d PRIVATE GOLDEN_SCALAR_DOUBLE)
  add_executable(attsim_golden_gen golden_gen.cpp)
  target_link_libraries(attsim_golden_gen PRIVATE attsim_golden_f attsim_golden_d m)
  target_compile_options(attsim_golden_gen PRIVATE ${ATTSIM_WARNINGS})
  export(TARGETS attsim_golden_gen NAMESPACE attsim_host:: FILE ${CMAKE_BINARY_DIR}/attsim-host-tools.cmake)
  # The generator fails when a scenario would not notice a missing torque; run it as a test too.
  add_test(NAME cross_golden_generator COMMAND attsim_golden_gen ${CMAKE_CURRENT_BINARY_DIR})
  return()
endif()

if(NOT ATTSIM_CROSS_TARGET)
  message(FATAL_ERROR "attsim: ATTSIM_CROSS_TARGET is not set (use a cross-<target> preset)")
endif()
if(NOT ATTSIM_HOST_TOOLS OR NOT EXISTS "${ATTSIM_HOST_TOOLS}")
  message(FATAL_ERROR "attsim: ATTSIM_HOST_TOOLS='${ATTSIM_HOST_TOOLS}' is not a host build's "
                      "attsim-host-tools.cmake; build the generator first: cmake --preset cross-host && "
                      "cmake --build --preset cross-host")
endif()
include(${ATTSIM_HOST_TOOLS})
include(${CMAKE_CURRENT_SOURCE_DIR}/targets.cmake)

# The firmware as the targets get it, plus what the budgets need: one section per function (so the
# linker keeps only what is used), GCC's stack usage and call graph (.su, .ci next to the objects), and
# a hard bound on every frame.
foreach(lib attsim_firmware attsim_firmware_closed_loop)
  target_compile_options(${lib} PRIVATE -ffunction-sections -fdata-sections -fstack-usage
                         -fcallgraph-info=su -Wstack-usage=${ATTSIM_CROSS_FRAME_LIMIT})
endforeach()
set(firmware_objects_dir ${PROJECT_BINARY_DIR}/firmware/CMakeFiles/attsim_firmware.dir)

# The golden vectors come from the host build of the same sources: the generator is brought up to date
# (firmware or scenarios changed) and run whenever one of them changes.
set(golden_dir ${CMAKE_CURRENT_BINARY_DIR}/golden)
get_filename_component(host_tools_dir ${ATTSIM_HOST_TOOLS} DIRECTORY)
file(GLOB_RECURSE golden_inputs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/firmware/include/*.h
     ${PROJECT_SOURCE_DIR}/firmware/include/*.hpp ${PROJECT_SOURCE_DIR}/firmware/src/*.cpp)
list(APPEND golden_inputs ${CMAKE_CURRENT_SOURCE_DIR}/golden.h ${CMAKE_CURRENT_SOURCE_DIR}/golden_scalar.h
     ${CMAKE_CURRENT_SOURCE_DIR}/golden_scenarios.c ${CMAKE_CURRENT_SOURCE_DIR}/golden_run.c
     ${CMAKE_CURRENT_SOURCE_DIR}/golden_gen.cpp)
add_custom_command(
  OUTPUT ${golden_dir}/golden_vectors_f.h ${golden_dir}/golden_vectors_d.h
  COMMAND ${CMAKE_COMMAND} -E env --unset=MAKEFLAGS --unset=MFLAGS ${CMAKE_COMMAND} --build ${host_tools_dir}
          --target attsim_golden_gen
  COMMAND ${CMAKE_COMMAND} -E make_directory ${golden_dir}
  COMMAND $<TARGET_FILE:attsim_host::attsim_golden_gen> ${golden_dir}
  DEPENDS ${golden_inputs}
  COMMENT "Golden vectors from the host build (${host_tools_dir})")
add_custom_target(attsim_golden_vectors DEPENDS ${golden_dir}/golden_vectors_f.h ${golden_dir}/golden_vectors_d.h)

if(ATTSIM_CROSS_BAREMETAL AND ATTSIM_CROSS_QEMU_MACHINE)
  find_program(ATTSIM_QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)
endif()
if(ATTSIM_CROSS_BAREMETAL)
  set(console console_semihosting.c)
  set(console_libs attsim::baremetal)
  set(program_suffix .elf)
else()
  set(console console_stdio.c)
  set(console_libs m)
  set(program_suffix "")
endif()

# attsim_cross_program(<name> SOURCES <src>... [DEFINES <def>...] [LIB <firmware lib>] [DIR <dir>]): a C check
# program for the target (bare-metal image or Linux program), linked with its map and unused sections dropped.
function(attsim_cross_program name)
  cmake_parse_arguments(ARG "" "LIB;DIR" "SOURCES;DEFINES" ${ARGN})
  if(NOT ARG_LIB)
    set(ARG_LIB attsim::firmware)
  endif()
  add_executable(${name} ${ARG_SOURCES} ${console})
  set_target_properties(${name} PROPERTIES LINKER_LANGUAGE C C_EXTENSIONS OFF SUFFIX "${program_suffix}")
  if(ARG_DIR)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${ARG_DIR})
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINES})
  target_compile_options(${name} PRIVATE ${golden_c_options} -ffunction-sections -fdata-sections)
  target_link_libraries(${name} PRIVATE ${ARG_LIB} ${console_libs})
  target_link_options(${name} PRIVATE -Wl,--gc-sections -Wl,-Map=$<TARGET_FILE:${name}>.map)
endfunction()

# attsim_size_probe(<name> SCALAR <s> [DEFINES <def>...]): the object whose symbol sizes give sizeof of a
# simulator and its parts (simulator_size_probe.cpp, or SOURCE).
function(attsim_size_probe name)
  cmake_parse_arguments(ARG "" "SCALAR;SOURCE" "DEFINES" ${ARGN})
  if(NOT ARG_SOURCE)
    set(ARG_SOURCE simulator_size_probe.cpp)
  endif()
  add_library(${name} OBJECT ${ARG_SOURCE})
  target_link_libraries(${name} PRIVATE attsim::firmware)
  target_compile_definitions(${name} PRIVATE ATTSIM_PROBE_SCALAR=${ARG_SCALAR} ${ARG_DEFINES}
                             ${ATTSIM_FIRMWARE_DEFINITIONS})
  target_compile_options(${name} PRIVATE ${ATTSIM_WARNINGS} ${ATTSIM_EMBEDDED_FLAGS})
endfunction()

# attsim_image_check(<check target> PROGRAM <p> SCALAR <s> PROBE <probe> JSON <file> COMMENT <text>
#                    [BUDGETS <row>...] [GOALS <row>...] [ARGS <check_image.py args>...]
#                    [TARGET_NAME <name>] [CI_DIR <dir>]): check_image.py after every link of p (forbidden
# symbols, budgets: the build fails past one), its figures in JSON. Floats refuse double arithmetic where the
# target asks (ATTSIM_CROSS_FORBID_DOUBLE); bare-metal images are checked whole, Linux programs by the
# firmware archive's share.
function(attsim_image_check check)
  cmake_parse_arguments(ARG "" "PROGRAM;SCALAR;PROBE;JSON;COMMENT;TARGET_NAME;CI_DIR" "BUDGETS;GOALS;ARGS" ${ARGN})
  if(NOT ARG_TARGET_NAME)
    set(ARG_TARGET_NAME ${ATTSIM_CROSS_TARGET})
  endif()
  if(NOT ARG_CI_DIR)
    set(ARG_CI_DIR ${firmware_objects_dir})
  endif()
  set(args ${ARG_ARGS})
  foreach(item IN LISTS ARG_BUDGETS)
    list(APPEND args --budget ${item})
  endforeach()
  foreach(item IN LISTS ARG_GOALS)
    list(APPEND args --goal ${item})
  endforeach()
  if(ATTSIM_CROSS_FORBID_DOUBLE AND ARG_SCALAR STREQUAL "float")
    list(APPEND args --forbid-double)
  endif()
  if(ATTSIM_CROSS_BAREMETAL)
    list(APPEND args --whole-image)
  else()
    list(APPEND args --archive $<TARGET_FILE:attsim_firmware>)
  endif()
  add_custom_command(
    OUTPUT ${ARG_JSON}
    COMMAND ${ATTSIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_image.py --target ${ARG_TARGET_NAME}
            --scalar ${ARG_SCALAR} --elf $<TARGET_FILE:${ARG_PROGRAM}> --map $<TARGET_FILE:${ARG_PROGRAM}>.map
            --nm ${CMAKE_NM} --ci-dir ${ARG_CI_DIR} --probe $<TARGET_OBJECTS:${ARG_PROBE}> ${args} --json ${ARG_JSON}
    DEPENDS ${ARG_PROGRAM} ${ARG_PROBE} $<TARGET_OBJECTS:${ARG_PROBE}>
            ${CMAKE_CURRENT_SOURCE_DIR}/check_image.py ${CMAKE_CURRENT_SOURCE_DIR}/targets.cmake
    COMMENT "Image check and budgets: ${ARG_COMMENT}"
    VERBATIM)
  add_custom_target(${check} ALL DEPENDS ${ARG_JSON})
endfunction()

# The command that runs a program on the target ('|'-separated, for run_twice.cmake), or "" on a
# build-only target.
function(attsim_cross_run out program)
  if(ATTSIM_CROSS_BAREMETAL AND ATTSIM_CROSS_QEMU_MACHINE)
    set(run "${ATTSIM_QEMU_SYSTEM_ARM}|-M|${ATTSIM_CROSS_QEMU_MACHINE}|-nographic|-monitor|none|-serial|none"
            "|-semihosting-config|enable=on,target=native|-kernel|$<TARGET_FILE:${program}>")
    string(REPLACE ";" "" run "${run}")
  elseif(NOT ATTSIM_CROSS_BAREMETAL)
    string(REPLACE ";" "|" run "${CMAKE_CROSSCOMPILING_EMULATOR};$<TARGET_FILE:${program}>")
  else()
    set(run "")
  endif()
  set(${out} "${run}" PARENT_SCOPE)
endfunction()

# The command itself (a list), for add_test.
function(attsim_cross_command out program)
  attsim_cross_run(run ${program})
  string(REPLACE "|" ";" run "${run}")
  set(${out} "${run}" PARENT_SCOPE)
endfunction()

# attsim_cross_test_once(<test> PROGRAM <p> EXPECT <regex> [TIMEOUT <s>]): runs p once where the target can
# run; the test passes on the line p prints when all its checks held.
function(attsim_cross_test_once name)
  cmake_parse_arguments(ARG "" "PROGRAM;EXPECT;TIMEOUT" "" ${ARGN})
  if(NOT ARG_EXPECT)
    message(FATAL_ERROR "attsim_cross_test_once(${name}): EXPECT <regex> is required")
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  attsim_cross_command(run ${ARG_PROGRAM})
  if(run)
    add_test(NAME ${name} COMMAND ${run})
    set_tests_properties(${name} PROPERTIES PASS_REGULAR_EXPRESSION "${ARG_EXPECT}" TIMEOUT ${ARG_TIMEOUT})
  endif()
endfunction()

foreach(scalar IN LISTS ATTSIM_CROSS_SCALARS)
  string(TOUPPER ${scalar} SCALAR)
  string(SUBSTRING ${scalar} 0 1 scalar_suffix)

  # The golden check: the whole public C API against the host's golden vectors.
  set(program attsim_golden_${scalar})
  attsim_cross_program(${program} SOURCES golden_check.c golden_scenarios.c golden_run.c
                       DEFINES GOLDEN_SCALAR_${SCALAR} GOLDEN_TARGET_NAME="${ATTSIM_CROSS_TARGET}")
  target_include_directories(${program} PRIVATE ${golden_dir})
  add_dependencies(${program} attsim_golden_vectors)
  if(ATTSIM_CROSS_BAREMETAL)
    target_compile_definitions(${program} PRIVATE GOLDEN_MEASURE_STACK)
    if(ATTSIM_CROSS_PAINTED_LIMIT)
      target_compile_definitions(${program} PRIVATE GOLDEN_STACK_LIMIT=${ATTSIM_CROSS_PAINTED_LIMIT}u)
    endif()
    if(ATTSIM_CROSS_PAINTED_GOAL)
      target_compile_definitions(${program} PRIVATE GOLDEN_STACK_GOAL=${ATTSIM_CROSS_PAINTED_GOAL}u)
    endif()
  endif()
  attsim_size_probe(attsim_size_probe_${scalar} SCALAR ${scalar})
  attsim_image_check(attsim_image_check_${scalar} PROGRAM ${program} SCALAR ${scalar}
                     PROBE attsim_size_probe_${scalar} JSON ${CMAKE_CURRENT_BINARY_DIR}/budgets_${scalar}.json
                     BUDGETS ${ATTSIM_CROSS_BUDGET_${scalar}} GOALS ${ATTSIM_CROSS_GOAL_${scalar}}
                     COMMENT "${ATTSIM_CROSS_TARGET} ${scalar}")

  # The passive-magnetic C API (hysteresis rods, eddy currents): a program of its own with its own budget
  # row (config "rods": text, state, the call-graph stack of attsim_passive_step_<s>), run once where the
  # target can run.
  set(passive attsim_passive_${scalar})
  attsim_cross_program(${passive} SOURCES passive_check.c DEFINES GOLDEN_SCALAR_${SCALAR})
  attsim_size_probe(attsim_passive_size_probe_${scalar} SCALAR ${scalar} SOURCE passive_size_probe.cpp)
  attsim_image_check(attsim_passive_image_check_${scalar} PROGRAM ${passive} SCALAR ${scalar}
                     PROBE attsim_passive_size_probe_${scalar}
                     JSON ${CMAKE_CURRENT_BINARY_DIR}/budgets_passive_${scalar}.json
                     BUDGETS ${ATTSIM_CROSS_PASSIVE_BUDGET_${scalar}}
                     ARGS --config rods --root attsim_passive_step_${scalar_suffix}
                     COMMENT "${ATTSIM_CROSS_TARGET} ${scalar}, passive-magnetic set")
  attsim_cross_test_once(cross_passive_${scalar} PROGRAM ${passive} EXPECT "passive check: ok")

  # The IGRF configuration (docs/field.md): the IGRF-14 C API in a program of its own, its own budget row.
  set(igrf_program attsim_igrf_${scalar})
  attsim_cross_program(${igrf_program} SOURCES igrf_check.c DEFINES GOLDEN_SCALAR_${SCALAR})
  attsim_image_check(attsim_image_check_igrf13_${scalar} PROGRAM ${igrf_program} SCALAR ${scalar}
                     PROBE attsim_size_probe_${scalar}
                     JSON ${CMAKE_CURRENT_BINARY_DIR}/budgets_igrf13_${scalar}.json
                     BUDGETS ${ATTSIM_CROSS_IGRF_BUDGET_${scalar}}
                     ARGS --config igrf13 --root attsim_igrf_field_${scalar_suffix} --state-part igrf13
                     COMMENT "${ATTSIM_CROSS_TARGET} ${scalar} IGRF-14")

  # The standard simulator in IGRF-14 (attsim_igrf_sim_*): a program of its own, its own budget row
  # (config "igrf13_sim": text with the tables, the simulator's state, the stack of attsim_igrf_sim_step_<s>),
  # run once where the target can run.
  set(igrf_sim attsim_igrf_sim_${scalar})
  attsim_cross_program(${igrf_sim} SOURCES igrf_sim_check.c DEFINES GOLDEN_SCALAR_${SCALAR})
  attsim_image_check(attsim_image_check_igrf13_sim_${scalar} PROGRAM ${igrf_sim} SCALAR ${scalar}
                     PROBE attsim_size_probe_${scalar}
                     JSON ${CMAKE_CURRENT_BINARY_DIR}/budgets_igrf13_sim_${scalar}.json
                     BUDGETS ${ATTSIM_CROSS_IGRF_SIM_BUDGET_${scalar}}
                     ARGS --config igrf13_sim --root attsim_igrf_sim_step_${scalar_suffix} --state-part igrf13_sim
                     COMMENT "${ATTSIM_CROSS_TARGET} ${scalar}, simulator in IGRF-14")
  attsim_cross_test_once(cross_igrf_sim_${scalar} PROGRAM ${igrf_sim} EXPECT "igrf sim check \\([a-z]+\\): ok")

  # The golden and IGRF checks, each run twice (bit-identical output), where the target can run.
  attsim_cross_run(run ${program})
  if(NOT run)
    continue()  # build-only target
  endif()
  add_test(NAME cross_golden_${scalar}
           COMMAND ${CMAKE_COMMAND} "-DRUN=${run}" -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/golden_${scalar}.out
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_twice.cmake)
  set_tests_properties(cross_golden_${scalar} PROPERTIES TIMEOUT 600)
  attsim_cross_run(igrf_run ${igrf_program})
  add_test(NAME cross_igrf_${scalar}
           COMMAND ${CMAKE_COMMAND} "-DRUN=${igrf_run}" -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/igrf_${scalar}.out
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_twice.cmake)
  set_tests_properties(cross_igrf_${scalar} PROPERTIES TIMEOUT 300)
endforeach()

# The closed-loop configuration (attsim::firmware_closed_loop: the standard models plus the command
# inputs) where the target asks for its row: a B-dot check linking every call of that API, its own image
# check and budgets (ATTSIM_CROSS_CLOSED_LOOP_BUDGET), and its run under qemu.
if(ATTSIM_CROSS_CLOSED_LOOP AND ATTSIM_CROSS_BAREMETAL)
  set(program attsim_closed_loop_float)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/closed_loop)
  file(MAKE_DIRECTORY ${dir})
  attsim_cross_program(${program} SOURCES closed_loop_check.c LIB attsim::firmware_closed_loop DIR ${dir})
  attsim_size_probe(attsim_size_probe_closed_loop SCALAR float DEFINES ATTSIM_PROBE_CLOSED_LOOP)
  attsim_image_check(attsim_image_check_closed_loop PROGRAM ${program} SCALAR float
                     PROBE attsim_size_probe_closed_loop JSON ${dir}/budgets_float.json
                     BUDGETS ${ATTSIM_CROSS_CLOSED_LOOP_BUDGET} ARGS --forbid-double
                     TARGET_NAME ${ATTSIM_CROSS_TARGET}-closed-loop
                     CI_DIR ${PROJECT_BINARY_DIR}/firmware/CMakeFiles/attsim_firmware_closed_loop.dir
                     COMMENT "${ATTSIM_CROSS_TARGET} float, closed loop")
  attsim_cross_test_once(cross_closed_loop_float PROGRAM ${program} EXPECT "PASS" TIMEOUT 600)
endif()
