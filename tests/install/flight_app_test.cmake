# flight_app_test.cmake — builds tests/install/flight_app against attsim the way a user would, and runs it.
# Only the flight app and what it links are built (the closed-loop library is not among them).
#   cmake -DMODE=installed|subdirectory -DSOURCE_DIR=<attsim> -DBUILD_DIR=<attsim build> -DWORK_DIR=<scratch> -P flight_app_test.cmake
file(REMOVE_RECURSE ${WORK_DIR})
if(MODE STREQUAL "installed")
  execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
                  RESULT_VARIABLE rc OUTPUT_QUIET)
  if(rc)
    message(FATAL_ERROR "cmake --install failed (${rc})")
  endif()
  set(configure_args -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix)
else()
  set(configure_args -DATTSIM_SOURCE_DIR=${SOURCE_DIR})
endif()
foreach(step
    "${CMAKE_COMMAND};-S;${SOURCE_DIR}/tests/install/flight_app;-B;${WORK_DIR}/build;${configure_args}"
    "${CMAKE_COMMAND};--build;${WORK_DIR}/build;--target;flight_app;--parallel;2"
    "${WORK_DIR}/build/flight_app")
  execute_process(COMMAND ${step} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc)
    message(FATAL_ERROR "step failed (${rc}): ${step}\n${out}\n${err}")
  endif()
endforeach()
message(STATUS "${out}")
