# tests/host/analysis — the analyses of host/analysis against series and geometry with known answers.
attsim_add_test(host_analysis_settling_test settling_test.cpp LIBS attsim_host_analysis)
