# tests/host/equilibria — the equilibrium finder against the papers' closed forms and the firmware's own
# right-hand side. One executable per source concept; together they run in a few seconds.
set(equilibria_tests
  potential_test
  finder_test
  linearization_test
  axisymmetric_test
  magnetic_regime_test
  verification_test
  maps_test
  report_test
)
foreach(t IN LISTS equilibria_tests)
  attsim_add_test(host_equilibria_${t} ${t}.cpp LIBS attsim_host_equilibria)
endforeach()
# The two longest (under the sanitizers ~1 min and ~30 s): a parallel ctest starts the costliest first.
set_tests_properties(host_equilibria_axisymmetric_test PROPERTIES COST 60)
set_tests_properties(host_equilibria_finder_test PROPERTIES COST 30)

# The verbs end to end: status and output of `attsim equilibria`, `map` and `branches` (about 2 s in all).
if(TARGET attsim)
  set(scn ${CMAKE_CURRENT_SOURCE_DIR}/scenarios)
  function(attsim_cli_check name args rc expect)
    add_test(NAME host_equilibria_cli_${name}
             COMMAND ${CMAKE_COMMAND} -DATTSIM=$<TARGET_FILE:attsim> "-DARGS=${args}" -DEXPECT_RC=${rc}
                     "-DEXPECT=${expect}" ${ARGN} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
  endfunction()
  attsim_cli_check(triaxial_verify "equilibria|${scn}/triaxial_gravity_gradient.toml|--verify" 0
                   "24 isolated relative equilibria" "-DREJECT=contradiction")
  attsim_cli_check(default_json "equilibria|--json" 0 "\"linear_stability\": \"stable\"")
  attsim_cli_check(inclined_magnet "equilibria|${scn}/inclined_with_magnet.toml" 1 "orbit.inclination = 51.6")
  attsim_cli_check(rods_refused "equilibria|${PROJECT_SOURCE_DIR}/host/examples/csswe.toml" 1
                   "torques.hysteresis_rod / torques.eddy_current: relative equilibria are those of the conservative")
  attsim_cli_check(map "map|--resolution|12|--no-plot|-o|${CMAKE_CURRENT_BINARY_DIR}/map_check.png" 0
                   "agree with paper 2's astroid regions: 144 of 144")
  attsim_cli_check(branches "branches|--m|2|--samples|48|--no-plot|-o|${CMAKE_CURRENT_BINARY_DIR}/branches_check.png" 0
                   "energy minima")
  attsim_cli_check(bad_output "map|--resolution|4|-o|${CMAKE_CURRENT_BINARY_DIR}/map.txt" 1 "-o must name a .png")
endif()
