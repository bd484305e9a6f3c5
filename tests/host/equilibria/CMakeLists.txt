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
