# host/cli — the `attsim` command line (contract 3). One verb per *_command.{hpp,cpp}; main.cpp holds the
# grammar of them all (the one unit that compiles CLI11).
#
# attsim_host_cli holds what verbs share (failure reporting, firmware runs, comparisons, output files);
# a part that adds verbs (e.g. host/equilibria) builds them into its own library linking attsim_host_cli,
# and registers it before this directory is processed with
#   set_property(GLOBAL APPEND PROPERTY ATTSIM_CLI_VERB_LIBRARIES <its library>)
# then adds its verb to main.cpp.
find_path(ATTSIM_CLI11_INCLUDE_DIR CLI/CLI.hpp)
if(NOT ATTSIM_CLI11_INCLUDE_DIR)
  message(FATAL_ERROR "attsim: CLI11 not found (Debian: apt-get install libcli11-dev)")
endif()

# The build's version and git revision (host/src/version.hpp). The header behind it is refreshed at every
# build by write_revision.cmake and rewritten only when the revision changes.
find_package(Git QUIET)
set(attsim_revision_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(attsim_build_revision
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${attsim_revision_dir}/attsim_build_revision.h
          -DVERSION=${PROJECT_VERSION} "-DGIT=${GIT_EXECUTABLE}" -P ${PROJECT_SOURCE_DIR}/host/src/write_revision.cmake
  BYPRODUCTS ${attsim_revision_dir}/attsim_build_revision.h VERBATIM)
add_library(attsim_host_version STATIC ${PROJECT_SOURCE_DIR}/host/src/version.cpp)
add_dependencies(attsim_host_version attsim_build_revision)
target_include_directories(attsim_host_version PUBLIC ${PROJECT_SOURCE_DIR}/host/src PRIVATE ${attsim_revision_dir})
target_compile_options(attsim_host_version PRIVATE ${ATTSIM_WARNINGS})

add_library(attsim_host_cli STATIC cli_support.cpp atomic_file.cpp interrupt.cpp progress_bar.cpp output_files.cpp
            json_writer.cpp plots.cpp comparison.cpp convergence.cpp firmware_run.cpp trajectory_csv.cpp)
target_include_directories(attsim_host_cli PUBLIC ${PROJECT_SOURCE_DIR}/host ${ATTSIM_CLI11_INCLUDE_DIR})
target_link_libraries(attsim_host_cli PUBLIC attsim_host_scenario attsim_host_reference attsim_host_analysis attsim_host_version
                      attsim::firmware)
target_compile_definitions(attsim_host_cli PRIVATE ATTSIM_PLOTS_DIR="${PROJECT_SOURCE_DIR}/host/plots")
target_compile_options(attsim_host_cli PRIVATE ${ATTSIM_WARNINGS})

get_property(attsim_cli_verb_libraries GLOBAL PROPERTY ATTSIM_CLI_VERB_LIBRARIES)
add_executable(attsim main.cpp scenario_command.cpp simulate_command.cpp compare_command.cpp
               converge_command.cpp settle_command.cpp field_command.cpp)
target_link_libraries(attsim PRIVATE attsim_host_cli ${attsim_cli_verb_libraries})
target_compile_options(attsim PRIVATE ${ATTSIM_WARNINGS})
set_target_properties(attsim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
