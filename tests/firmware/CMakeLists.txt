# tests/firmware — one executable per firmware header under test.
set(firmware_tests
  core/status_test
  math/quaternion_test
  math/angles_test
  math/quarter_wave_test
  orbit/circular_orbit_test
  field/dipole_field_test
  field/igrf_field_test
  torques/gravity_gradient_test
  torques/permanent_dipole_test
  torques/induced_magnetization_test
  torques/aerodynamic_drag_test
  torques/hysteresis_rods_test
  dynamics/jacobi_integral_test
  integrators/rk4_order_test
  integrators/compensated_sum_test
  integrators/compensated_unit_norm_test
  sim/simulator_params_test
  sim/simulator_step_test
  sim/invariants_test
  sim/sign_sensitivity_test
  sim/open_model_test
  sim/passive_magnetic_test
  sim/field_line_rotation_test
  sim/commands_test
)
foreach(t IN LISTS firmware_tests)
  string(REPLACE "/" "_" name "firmware_${t}")
  attsim_add_test(${name} ${t}.cpp)
endforeach()

# IGRF: the suite reads the data file itself (firmware/data/igrf14coeffs.txt).
attsim_add_test(firmware_field_igrf_test field/igrf_test.cpp)
target_compile_definitions(firmware_field_igrf_test PRIVATE ATTSIM_IGRF_DATA_FILE="${ATTSIM_IGRF_DATA_FILE}")
target_include_directories(firmware_field_igrf_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The assertion hook: its unit defines the hook before Eigen is included, which the shared precompiled
# header would have included first.
attsim_add_test(firmware_core_assert_test core/assert_test.cpp NO_PCH)

# The no-heap proof replaces the allocator in its own executable.
attsim_add_test(firmware_sim_no_heap_test sim/no_heap_test.cpp)

# The C API, from C and from C++.
add_executable(firmware_c_api_c_program c_api/c_program.c)
target_link_libraries(firmware_c_api_c_program PRIVATE attsim::firmware m)
target_compile_options(firmware_c_api_c_program PRIVATE -std=c99 -Wall -Wextra -Wpedantic -Werror)
set_target_properties(firmware_c_api_c_program PROPERTIES LINKER_LANGUAGE CXX)
add_test(NAME firmware_c_api_c_program COMMAND firmware_c_api_c_program)
# The parameter struct's layout against the published one, from C.
add_executable(firmware_c_api_layout_check c_api/layout_check.c)
target_link_libraries(firmware_c_api_layout_check PRIVATE attsim::firmware)
target_compile_options(firmware_c_api_layout_check PRIVATE -std=c99 -Wall -Wextra -Wpedantic -Werror)
add_test(NAME firmware_c_api_layout_check COMMAND firmware_c_api_layout_check)
attsim_add_test(firmware_c_api_test c_api/c_api_test.cpp)
attsim_add_test(firmware_c_api_faults_test c_api/faults_test.cpp)
attsim_add_test(firmware_c_api_passive_c_api_test c_api/passive_c_api_test.cpp)

# A closed loop in C99: B-dot detumbling against the plant through attsim::firmware_closed_loop.
add_executable(firmware_c_api_bdot_test c_api/bdot_test.c c_api/bdot_test_wrapper.cpp ../support/bdot.c
               $<TARGET_OBJECTS:attsim_test_main>)
target_include_directories(firmware_c_api_bdot_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(firmware_c_api_bdot_test PRIVATE attsim::firmware_closed_loop PkgConfig::CPPUTEST m)
set_source_files_properties(c_api/bdot_test.c ../support/bdot.c TARGET_DIRECTORY firmware_c_api_bdot_test
                            PROPERTIES COMPILE_OPTIONS "-std=c99;-Wall;-Wextra;-Wpedantic;-Werror")
add_test(NAME firmware_c_api_bdot_test COMMAND firmware_c_api_bdot_test -v)
attsim_add_test(firmware_c_api_storage_test c_api/storage_test.cpp)
attsim_add_test(firmware_c_api_igrf_c_api_test c_api/igrf_c_api_test.cpp)
attsim_add_test(firmware_c_api_igrf_sim_c_api_test c_api/igrf_sim_c_api_test.cpp)

# The firmware headers refuse the flags that delete the finiteness guards and the compensated update
# (core/fp_model.hpp): each test builds an object with the flag and passes only on the header's #error.
foreach(flag fast-math finite-math-only)
  string(REPLACE "-" "_" id ${flag})
  add_library(firmware_refuses_${id} OBJECT EXCLUDE_FROM_ALL core/refuses_fast_math.cpp)
  target_link_libraries(firmware_refuses_${id} PRIVATE attsim::firmware)
  target_compile_options(firmware_refuses_${id} PRIVATE -f${flag})
  add_test(NAME firmware_core_refuses_${id}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target firmware_refuses_${id})
  set_tests_properties(firmware_core_refuses_${id} PROPERTIES
    PASS_REGULAR_EXPRESSION "attsim: the firmware must not be compiled with -f${flag}")
endforeach()
