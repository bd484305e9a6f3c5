# host/ — the harness around the firmware: reference propagator, scenario I/O, the attsim CLI, plots.
# Each part lives in its own subdirectory with its own CMakeLists.txt.
#
# A library of several sources compiles as one unit per 8 of them (CMake's unity build): its sources share
# heavy headers (Eigen, the firmware, toml++) and the code those instantiate, which a unit then parses and
# compiles once. ATTSIM_HOST_UNITY=OFF compiles file by file (run-lint's compilation database does: it
# lints each library as one unit of its own, from the files' own commands).
option(ATTSIM_HOST_UNITY "Compile the host libraries as unity units" ON)
set(CMAKE_UNITY_BUILD ${ATTSIM_HOST_UNITY})
foreach(part reference scenario analysis equilibria campaign cli bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
# host/src holds what several parts share (default_satellite.hpp); `make demo` runs `attsim compare`.
