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
target_include_directories(attsim_host_equilibria PRIVATE ${PROJECT_SOURCE_DIR}/host/src)
target_link_libraries(attsim_host_equilibria PUBLIC attsim::firmware)
target_compile_options(attsim_host_equilibria PRIVATE ${ATTSIM_WARNINGS})

# The CLI verbs equilibria, map and branches, built against the CLI's shared support and registered with it
# (host/cli/CMakeLists.txt links every library in ATTSIM_CLI_VERB_LIBRARIES into `attsim`).
if(EXISTS ${PROJECT_SOURCE_DIR}/host/cli/CMakeLists.txt)
  add_library(attsim_host_equilibria_cli STATIC
    cli/equilibria_command.cpp
    cli/map_command.cpp
    cli/branches_command.cpp
  )
  target_link_libraries(attsim_host_equilibria_cli PUBLIC attsim_host_equilibria attsim_host_cli)
  target_compile_options(attsim_host_equilibria_cli PRIVATE ${ATTSIM_WARNINGS})
  set_property(GLOBAL APPEND PROPERTY ATTSIM_CLI_VERB_LIBRARIES attsim_host_equilibria_cli)
endif()
