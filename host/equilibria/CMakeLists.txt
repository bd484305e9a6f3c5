# host/equilibria — relative equilibria in the orbital frame, their stability, and paper 2's maps.
# A library (attsim_host_equilibria) taking attsim::SimulatorParams<double>; the CLI verbs live in host/cli/.
add_library(attsim_host_equilibria STATIC
  src/potential.cpp
  src/so3.cpp
  src/linearization.cpp
  src/finder.cpp
  src/verification.cpp
  src/axisymmetric.cpp
  src/maps.cpp
  src/report.cpp
)
add_library(attsim::host_equilibria ALIAS attsim_host_equilibria)
target_include_directories(attsim_host_equilibria PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(attsim_host_equilibria PUBLIC attsim::firmware)
target_compile_options(attsim_host_equilibria PRIVATE ${ATTSIM_WARNINGS})
