# host/ — the harness around the firmware: reference propagator, scenario I/O, the attsim CLI, plots.
# Each part lives in its own subdirectory with its own CMakeLists.txt.
foreach(part reference scenario analysis equilibria campaign cli bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
# host/src holds what several parts share (default_satellite.hpp); `make demo` runs `attsim compare`.
