# tests/host/scenario — the strict scenario loader and writer.
attsim_add_test(host_scenario_loader_test scenario_loader_test.cpp LIBS attsim_host_scenario)
target_compile_definitions(host_scenario_loader_test PRIVATE
  ATTSIM_BAD_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad")
attsim_add_test(host_scenario_text_file_test text_file_test.cpp LIBS attsim_host_scenario)
attsim_add_test(host_scenario_step_span_test step_span_test.cpp LIBS attsim_host_scenario)
