# tests/fuzz — fuzz targets, their seed corpora, and the replay of those seeds as ordinary tests.
#
# Every build compiles each target with a small replay driver (<name>_replay) and registers
# fuzz_<name>_seeds, which runs the committed seed corpus through it. With ATTSIM_BUILD_FUZZERS
# (the `fuzz` preset: clang, -fsanitize=fuzzer-no-link,address,undefined) each target is also linked
# with libFuzzer (<name>_fuzzer) and fuzz_<name>_short, labelled `fuzz`, fuzzes it for
# ATTSIM_FUZZ_SECONDS from the seeds; new inputs go to the build tree, never into the sources.
option(ATTSIM_BUILD_FUZZERS "Link the libFuzzer targets (clang only; see the fuzz preset)" OFF)
set(ATTSIM_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz_*_short test fuzzes")

if(ATTSIM_BUILD_FUZZERS)
  add_custom_target(attsim_fuzzers)
endif()

# attsim_add_fuzz_target(<name> <source>... [MAX_LEN <bytes>] [DICT <file>] [LIBS <lib>...]
#                        [EXTRA_SEEDS <dir>...])   seeds: corpus/<name>/ plus the EXTRA_SEEDS that exist
function(attsim_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "MAX_LEN;DICT" "LIBS;EXTRA_SEEDS" ${ARGN})
  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  foreach(dir IN LISTS ARG_EXTRA_SEEDS)
    if(IS_DIRECTORY ${dir})
      list(APPEND seeds ${dir})
    endif()
  endforeach()

  add_executable(${name}_replay ${ARG_UNPARSED_ARGUMENTS} replay_main.cpp)
  target_include_directories(${name}_replay PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name}_replay PRIVATE attsim::firmware ${ARG_LIBS})
  target_compile_options(${name}_replay PRIVATE ${ATTSIM_WARNINGS})
  add_test(NAME fuzz_${name}_seeds COMMAND ${name}_replay ${seeds})

  if(ATTSIM_BUILD_FUZZERS)
    add_executable(${name}_fuzzer ${ARG_UNPARSED_ARGUMENTS})
    target_include_directories(${name}_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_link_libraries(${name}_fuzzer PRIVATE attsim::firmware ${ARG_LIBS})
    target_compile_options(${name}_fuzzer PRIVATE ${ATTSIM_WARNINGS})
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
    add_dependencies(attsim_fuzzers ${name}_fuzzer)

    set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
    set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name})
    file(MAKE_DIRECTORY ${work} ${artifacts})
    set(options -max_total_time=${ATTSIM_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
                -artifact_prefix=${artifacts}/)
    if(ARG_MAX_LEN)
      list(APPEND options -max_len=${ARG_MAX_LEN})
    endif()
    if(ARG_DICT)
      list(APPEND options -dict=${CMAKE_CURRENT_SOURCE_DIR}/${ARG_DICT})
    endif()
    add_test(NAME fuzz_${name}_short COMMAND ${name}_fuzzer ${options} ${work} ${seeds})
    math(EXPR timeout "${ATTSIM_FUZZ_SECONDS} + 120")  # start-up and the final merge on top of the budget
    set_tests_properties(fuzz_${name}_short PROPERTIES LABELS fuzz TIMEOUT ${timeout})
  endif()
endfunction()

attsim_add_fuzz_target(c_api c_api_fuzzer.cpp MAX_LEN 512)
if(TARGET attsim_host_scenario)
  attsim_add_fuzz_target(scenario_loader scenario_loader_fuzzer.cpp MAX_LEN 4096 DICT scenario_loader.dict
                         LIBS attsim_host_scenario EXTRA_SEEDS ${PROJECT_SOURCE_DIR}/tests/host/scenario/bad)
endif()
