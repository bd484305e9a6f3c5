# host/ — the harness around the firmware: reference propagator, scenario I/O, the attsim CLI, plots.
# Each part lives in its own subdirectory with its own CMakeLists.txt.
foreach(part reference scenario equilibria cli bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

add_executable(attsim_demo src/demo_main.cpp)
target_link_libraries(attsim_demo PRIVATE attsim::firmware)
target_compile_options(attsim_demo PRIVATE ${ATTSIM_WARNINGS})
