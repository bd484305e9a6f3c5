# tests/soak — long runs of the default satellite: `make soak` runs attsim_soak for 10^8 steps per
# scalar (not part of `make test`); soak_default_satellite_test is the 10^6-step version in the suite.
add_executable(attsim_soak EXCLUDE_FROM_ALL soak_main.cpp)  # built by `make soak` only
target_include_directories(attsim_soak PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/host/src)
target_link_libraries(attsim_soak PRIVATE attsim::firmware)
target_compile_definitions(attsim_soak PRIVATE ${ATTSIM_FIRMWARE_DEFINITIONS})
target_compile_options(attsim_soak PRIVATE ${ATTSIM_WARNINGS})

attsim_add_test(soak_default_satellite_test soak_test.cpp)
set_tests_properties(soak_default_satellite_test PROPERTIES COST 20)  # ~20 s under the sanitizers: start it early
