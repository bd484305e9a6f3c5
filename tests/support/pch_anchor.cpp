// pch_anchor.cpp — the one source of attsim_test_pch, the target that owns the firmware suites'
// precompiled header (tests/CMakeLists.txt); it defines nothing.
