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

if(NOT CMAKE_CROSSCOMPILING)
  foreach(s f d)
    add_library(attsim_golden_${s} STATIC golden_scenarios.c golden_run.c)
    target_link_libraries(attsim_golden_${s} PUBLIC attsim::firmware)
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

foreach(scalar IN LISTS ATTSIM_CROSS_SCALARS)
  string(TOUPPER ${scalar} SCALAR)
  string(SUBSTRING ${scalar} 0 1 scalar_suffix)
  set(program attsim_golden_${scalar})

  add_executable(${program} golden_check.c golden_scenarios.c golden_run.c ${console})
  set_target_properties(${program} PROPERTIES LINKER_LANGUAGE C C_EXTENSIONS OFF SUFFIX "${program_suffix}")
  target_include_directories(${program} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${golden_dir})
  target_compile_definitions(${program} PRIVATE GOLDEN_SCALAR_${SCALAR} GOLDEN_TARGET_NAME="${ATTSIM_CROSS_TARGET}")
  target_compile_options(${program} PRIVATE ${golden_c_options} -ffunction-sections -fdata-sections)
  target_link_libraries(${program} PRIVATE attsim::firmware ${console_libs})
  target_link_options(${program} PRIVATE -Wl,--gc-sections -Wl,-Map=$<TARGET_FILE:${program}>.map)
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

  # sizeof(Simulator<scalar>) and its parts, read from this object's symbol sizes.
  add_library(attsim_size_probe_${scalar} OBJECT simulator_size_probe.cpp)
  target_link_libraries(attsim_size_probe_${scalar} PRIVATE attsim::firmware)
  target_compile_definitions(attsim_size_probe_${scalar} PRIVATE ATTSIM_PROBE_SCALAR=${scalar}
                             ${ATTSIM_FIRMWARE_DEFINITIONS})
  target_compile_options(attsim_size_probe_${scalar} PRIVATE ${ATTSIM_WARNINGS} ${ATTSIM_EMBEDDED_FLAGS})

  # Forbidden symbols and budgets after every link: fails the build, prints the table.
  set(budget_args "")
  foreach(item IN LISTS ATTSIM_CROSS_BUDGET_${scalar})
    list(APPEND budget_args --budget ${item})
  endforeach()
  foreach(item IN LISTS ATTSIM_CROSS_GOAL_${scalar})
    list(APPEND budget_args --goal ${item})
  endforeach()
  if(ATTSIM_CROSS_FORBID_DOUBLE AND scalar STREQUAL "float")
    list(APPEND budget_args --forbid-double)
  endif()
  if(ATTSIM_CROSS_BAREMETAL)
    list(APPEND budget_args --whole-image)
  else()
    list(APPEND budget_args --archive $<TARGET_FILE:attsim_firmware>)
  endif()
  set(figures ${CMAKE_CURRENT_BINARY_DIR}/budgets_${scalar}.json)
  add_custom_command(
    OUTPUT ${figures}
    COMMAND ${ATTSIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_image.py --target ${ATTSIM_CROSS_TARGET}
            --scalar ${scalar} --elf $<TARGET_FILE:${program}> --map $<TARGET_FILE:${program}>.map
            --nm ${CMAKE_NM} --ci-dir ${firmware_objects_dir} --probe $<TARGET_OBJECTS:attsim_size_probe_${scalar}>
            ${budget_args} --json ${figures}
    DEPENDS ${program} attsim_size_probe_${scalar} $<TARGET_OBJECTS:attsim_size_probe_${scalar}>
            ${CMAKE_CURRENT_SOURCE_DIR}/check_image.py ${CMAKE_CURRENT_SOURCE_DIR}/targets.cmake
    COMMENT "Image check and budgets: ${ATTSIM_CROSS_TARGET} ${scalar}"
    VERBATIM)
  add_custom_target(attsim_image_check_${scalar} ALL DEPENDS ${figures})

  # The passive-magnetic C API (hysteresis rods, eddy currents): a program of its own with its own budget
  # row (config "rods": text, state, the call-graph stack of attsim_passive_step_<s>), run once where the
  # target can run.
  set(passive attsim_passive_${scalar})
  add_executable(${passive} passive_check.c ${console})
  set_target_properties(${passive} PROPERTIES LINKER_LANGUAGE C C_EXTENSIONS OFF SUFFIX "${program_suffix}")
  target_include_directories(${passive} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${passive} PRIVATE GOLDEN_SCALAR_${SCALAR})
  target_compile_options(${passive} PRIVATE ${golden_c_options} -ffunction-sections -fdata-sections)
  target_link_libraries(${passive} PRIVATE attsim::firmware ${console_libs})
  target_link_options(${passive} PRIVATE -Wl,--gc-sections -Wl,-Map=$<TARGET_FILE:${passive}>.map)
  add_library(attsim_passive_size_probe_${scalar} OBJECT passive_size_probe.cpp)
  target_link_libraries(attsim_passive_size_probe_${scalar} PRIVATE attsim::firmware)
  target_compile_definitions(attsim_passive_size_probe_${scalar} PRIVATE ATTSIM_PROBE_SCALAR=${scalar}
                             ${ATTSIM_FIRMWARE_DEFINITIONS})
  target_compile_options(attsim_passive_size_probe_${scalar} PRIVATE ${ATTSIM_WARNINGS} ${ATTSIM_EMBEDDED_FLAGS})
  set(passive_args "")
  foreach(item IN LISTS ATTSIM_CROSS_PASSIVE_BUDGET_${scalar})
    list(APPEND passive_args --budget ${item})
  endforeach()
  if(ATTSIM_CROSS_FORBID_DOUBLE AND scalar STREQUAL "float")
    list(APPEND passive_args --forbid-double)
  endif()
  if(ATTSIM_CROSS_BAREMETAL)
    list(APPEND passive_args --whole-image)
  else()
    list(APPEND passive_args --archive $<TARGET_FILE:attsim_firmware>)
  endif()
  string(SUBSTRING ${scalar} 0 1 s1)
  set(passive_figures ${CMAKE_CURRENT_BINARY_DIR}/budgets_passive_${scalar}.json)
  add_custom_command(
    OUTPUT ${passive_figures}
    COMMAND ${ATTSIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_image.py --target ${ATTSIM_CROSS_TARGET}
            --scalar ${scalar} --config rods --root attsim_passive_step_${s1} --elf $<TARGET_FILE:${passive}>
            --map $<TARGET_FILE:${passive}>.map --nm ${CMAKE_NM} --ci-dir ${firmware_objects_dir}
            --probe $<TARGET_OBJECTS:attsim_passive_size_probe_${scalar}> ${passive_args} --json ${passive_figures}
    DEPENDS ${passive} attsim_passive_size_probe_${scalar} $<TARGET_OBJECTS:attsim_passive_size_probe_${scalar}>
            ${CMAKE_CURRENT_SOURCE_DIR}/check_image.py ${CMAKE_CURRENT_SOURCE_DIR}/targets.cmake
    COMMENT "Image check and budgets: ${ATTSIM_CROSS_TARGET} ${scalar}, passive-magnetic set"
    VERBATIM)
  add_custom_target(attsim_passive_image_check_${scalar} ALL DEPENDS ${passive_figures})
  if(ATTSIM_CROSS_BAREMETAL AND ATTSIM_CROSS_QEMU_MACHINE)
    add_test(NAME cross_passive_${scalar}
             COMMAND ${ATTSIM_QEMU_SYSTEM_ARM} -M ${ATTSIM_CROSS_QEMU_MACHINE} -nographic -monitor none
                     -serial none -semihosting-config enable=on,target=native -kernel $<TARGET_FILE:${passive}>)
  elseif(NOT ATTSIM_CROSS_BAREMETAL)
    add_test(NAME cross_passive_${scalar} COMMAND ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:${passive}>)
  endif()
  if(TEST cross_passive_${scalar})
    set_tests_properties(cross_passive_${scalar} PROPERTIES PASS_REGULAR_EXPRESSION "passive check: ok" TIMEOUT 300)
  endif()
  # The IGRF configuration (docs/field.md): the IGRF-14 C API in a program of its own, its own budget row.
  set(igrf_program attsim_igrf_${scalar})
  add_executable(${igrf_program} igrf_check.c ${console})
  set_target_properties(${igrf_program} PROPERTIES LINKER_LANGUAGE C C_EXTENSIONS OFF SUFFIX "${program_suffix}")
  target_include_directories(${igrf_program} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${igrf_program} PRIVATE GOLDEN_SCALAR_${SCALAR})
  target_compile_options(${igrf_program} PRIVATE ${golden_c_options} -ffunction-sections -fdata-sections)
  target_link_libraries(${igrf_program} PRIVATE attsim::firmware ${console_libs})
  target_link_options(${igrf_program} PRIVATE -Wl,--gc-sections -Wl,-Map=$<TARGET_FILE:${igrf_program}>.map)
  set(igrf_budget_args "")
  foreach(item IN LISTS ATTSIM_CROSS_IGRF_BUDGET_${scalar})
    list(APPEND igrf_budget_args --budget ${item})
  endforeach()
  if(ATTSIM_CROSS_FORBID_DOUBLE AND scalar STREQUAL "float")
    list(APPEND igrf_budget_args --forbid-double)
  endif()
  if(ATTSIM_CROSS_BAREMETAL)
    list(APPEND igrf_budget_args --whole-image)
  else()
    list(APPEND igrf_budget_args --archive $<TARGET_FILE:attsim_firmware>)
  endif()
  set(igrf_figures ${CMAKE_CURRENT_BINARY_DIR}/budgets_igrf13_${scalar}.json)
  add_custom_command(
    OUTPUT ${igrf_figures}
    COMMAND ${ATTSIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_image.py --target ${ATTSIM_CROSS_TARGET}
            --scalar ${scalar} --config igrf13 --root attsim_igrf_field_${scalar_suffix} --state-part igrf13
            --elf $<TARGET_FILE:${igrf_program}> --map $<TARGET_FILE:${igrf_program}>.map
            --nm ${CMAKE_NM} --ci-dir ${firmware_objects_dir} --probe $<TARGET_OBJECTS:attsim_size_probe_${scalar}>
            ${igrf_budget_args} --json ${igrf_figures}
    DEPENDS ${igrf_program} attsim_size_probe_${scalar} $<TARGET_OBJECTS:attsim_size_probe_${scalar}>
            ${CMAKE_CURRENT_SOURCE_DIR}/check_image.py ${CMAKE_CURRENT_SOURCE_DIR}/targets.cmake
    COMMENT "Image check and budgets: ${ATTSIM_CROSS_TARGET} ${scalar} IGRF-14"
    VERBATIM)
  add_custom_target(attsim_image_check_igrf13_${scalar} ALL DEPENDS ${igrf_figures})

  # The golden check, run twice (bit-identical output), where the target can run.
  set(output ${CMAKE_CURRENT_BINARY_DIR}/golden_${scalar}.out)
  if(ATTSIM_CROSS_BAREMETAL AND ATTSIM_CROSS_QEMU_MACHINE)
    find_program(ATTSIM_QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)
    set(run "${ATTSIM_QEMU_SYSTEM_ARM}|-M|${ATTSIM_CROSS_QEMU_MACHINE}|-nographic|-monitor|none|-serial|none"
            "|-semihosting-config|enable=on,target=native|-kernel|$<TARGET_FILE:${program}>")
  elseif(NOT ATTSIM_CROSS_BAREMETAL)
    string(REPLACE ";" "|" run "${CMAKE_CROSSCOMPILING_EMULATOR};$<TARGET_FILE:${program}>")
  else()
    continue()  # build-only target
  endif()
  string(REPLACE ";" "" run "${run}")
  add_test(NAME cross_golden_${scalar}
           COMMAND ${CMAKE_COMMAND} "-DRUN=${run}" -DOUTPUT=${output} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_twice.cmake)
  set_tests_properties(cross_golden_${scalar} PROPERTIES TIMEOUT 600)
  string(REPLACE "$<TARGET_FILE:${program}>" "$<TARGET_FILE:${igrf_program}>" igrf_run "${run}")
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
  add_executable(${program} closed_loop_check.c ${console})
  set_target_properties(${program} PROPERTIES LINKER_LANGUAGE C C_EXTENSIONS OFF SUFFIX "${program_suffix}"
                        RUNTIME_OUTPUT_DIRECTORY ${dir})
  target_include_directories(${program} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${program} PRIVATE ${golden_c_options} -ffunction-sections -fdata-sections)
  target_link_libraries(${program} PRIVATE attsim::firmware_closed_loop ${console_libs})
  target_link_options(${program} PRIVATE -Wl,--gc-sections -Wl,-Map=$<TARGET_FILE:${program}>.map)

  add_library(attsim_size_probe_closed_loop OBJECT simulator_size_probe.cpp)
  target_link_libraries(attsim_size_probe_closed_loop PRIVATE attsim::firmware)
  target_compile_definitions(attsim_size_probe_closed_loop PRIVATE ATTSIM_PROBE_SCALAR=float
                             ATTSIM_PROBE_CLOSED_LOOP ${ATTSIM_FIRMWARE_DEFINITIONS})
  target_compile_options(attsim_size_probe_closed_loop PRIVATE ${ATTSIM_WARNINGS} ${ATTSIM_EMBEDDED_FLAGS})

  set(budget_args "")
  foreach(item IN LISTS ATTSIM_CROSS_CLOSED_LOOP_BUDGET)
    list(APPEND budget_args --budget ${item})
  endforeach()
  set(figures ${dir}/budgets_float.json)
  add_custom_command(
    OUTPUT ${figures}
    COMMAND ${ATTSIM_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_image.py --target ${ATTSIM_CROSS_TARGET}-closed-loop
            --scalar float --elf $<TARGET_FILE:${program}> --map $<TARGET_FILE:${program}>.map
            --nm ${CMAKE_NM} --ci-dir ${PROJECT_BINARY_DIR}/firmware/CMakeFiles/attsim_firmware_closed_loop.dir
            --probe $<TARGET_OBJECTS:attsim_size_probe_closed_loop> ${budget_args} --forbid-double --whole-image
            --json ${figures}
    DEPENDS ${program} attsim_size_probe_closed_loop $<TARGET_OBJECTS:attsim_size_probe_closed_loop>
            ${CMAKE_CURRENT_SOURCE_DIR}/check_image.py ${CMAKE_CURRENT_SOURCE_DIR}/targets.cmake
    COMMENT "Image check and budgets: ${ATTSIM_CROSS_TARGET} float, closed loop"
    VERBATIM)
  add_custom_target(attsim_image_check_closed_loop ALL DEPENDS ${figures})
  if(ATTSIM_CROSS_QEMU_MACHINE)
    add_test(NAME cross_closed_loop_float
             COMMAND ${ATTSIM_QEMU_SYSTEM_ARM} -M ${ATTSIM_CROSS_QEMU_MACHINE} -nographic -monitor none -serial none
                     -semihosting-config enable=on,target=native -kernel $<TARGET_FILE:${program}>)
    set_tests_properties(cross_closed_loop_float PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION "PASS")
  endif()
endif()
