# tests/host/reference — the reference propagator against closed forms, and the firmware against it.
attsim_add_test(host_reference_torque_free_test torque_free_test.cpp LIBS attsim_host_reference)
attsim_add_test(host_reference_pitch_libration_test pitch_libration_test.cpp LIBS attsim_host_reference)
attsim_add_test(host_reference_jacobi_integral_test jacobi_integral_test.cpp LIBS attsim_host_reference)
attsim_add_test(host_reference_firmware_agreement_test firmware_agreement_test.cpp LIBS attsim_host_cli)
target_compile_definitions(host_reference_firmware_agreement_test PRIVATE
  ATTSIM_AGREEMENT_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
attsim_add_test(host_reference_closed_loop_agreement_test closed_loop_agreement_test.cpp
                ${PROJECT_SOURCE_DIR}/tests/support/bdot.c LIBS attsim_host_reference)
attsim_add_test(host_reference_dissipation_test dissipation_test.cpp LIBS attsim_host_reference)
attsim_add_test(host_reference_igrf_agreement_test igrf_agreement_test.cpp LIBS attsim_host_cli)
set_tests_properties(host_reference_igrf_agreement_test PROPERTIES COST 20)  # ~20 s under the sanitizers
target_compile_definitions(host_reference_igrf_agreement_test PRIVATE
  ATTSIM_AGREEMENT_SCENARIOS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
