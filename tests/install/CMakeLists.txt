# tests/install — a flight-software project linking attsim from an install tree and from its sources.
foreach(mode installed subdirectory)
  add_test(NAME install_flight_app_${mode}
           COMMAND ${CMAKE_COMMAND} -DMODE=${mode} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${mode}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/flight_app_test.cmake)
endforeach()
# Building the library from its sources takes ~30 s of CPU, on 2 processes: a parallel ctest starts it first
# and counts it as two.
set_tests_properties(install_flight_app_subdirectory PROPERTIES COST 30 PROCESSORS 2)
