# tests/host/cli — the attsim command line (contract 3), run as a program through ctest, plus the
# convergence computation behind `attsim converge`.
attsim_add_test(host_cli_convergence_test convergence_test.cpp LIBS attsim_host_cli)
target_compile_definitions(host_cli_convergence_test PRIVATE
  ATTSIM_CONVERGE_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/converge.toml")

set(runner ${CMAKE_CURRENT_SOURCE_DIR}/run_cli_case.cmake)
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
set(bad_dir ${PROJECT_SOURCE_DIR}/tests/host/scenario/bad)

# attsim_cli_case(<name> ARGS <args>... [OPTIONS -D...]): one ctest entry running the binary once.
function(attsim_cli_case name)
  cmake_parse_arguments(C "" "" "ARGS;OPTIONS" ${ARGN})
  string(REPLACE ";" "\\;" args "${C_ARGS}")
  add_test(NAME host_cli_${name}
           COMMAND ${CMAKE_COMMAND} -DATTSIM=$<TARGET_FILE:attsim> "-DARGS=${args}" ${C_OPTIONS} -P ${runner})
endfunction()

# Every bad scenario file: non-zero exit, one line on stderr naming the file and the expected key,
# and no output file (nor a temporary) left behind.
file(GLOB bad_files ${bad_dir}/*.toml)
foreach(f IN LISTS bad_files)
  get_filename_component(stem ${f} NAME_WE)
  file(STRINGS ${f} first LIMIT_COUNT 1)
  string(REGEX REPLACE "^# expect-key: " "" key "${first}")
  if(key STREQUAL "(syntax)")
    set(pattern "${stem}\\.toml:[0-9]+:[0-9]+: TOML syntax error")
  else()
    string(REPLACE "." "\\." key_re "${key}")
    set(pattern "${stem}\\.toml:[0-9]+:[0-9]+: key '${key_re}'")
  endif()
  attsim_cli_case(rejects_${stem} ARGS simulate ${f} -o ${work}/${stem}/out.csv
    OPTIONS -DEXPECT_EXIT=nonzero "-DSTDERR_MATCH=${pattern}" -DONE_LINE_STDERR=ON
            -DABSENT=${work}/${stem}/out.csv -DCLEAN_DIR=${work}/${stem})
endforeach()

attsim_cli_case(rejects_missing_file ARGS simulate /nonexistent/scenario.toml -o ${work}/missing/out.csv
  OPTIONS -DEXPECT_EXIT=nonzero "-DSTDERR_MATCH=/nonexistent/scenario\\.toml" -DONE_LINE_STDERR=ON
          -DABSENT=${work}/missing/out.csv -DCLEAN_DIR=${work}/missing)
attsim_cli_case(rejects_unknown_verb ARGS frobnicate
  OPTIONS -DEXPECT_EXIT=nonzero -DONE_LINE_STDERR=ON)

# The printed default loads back and prints identically.
attsim_cli_case(print_default ARGS scenario --print-default
  OPTIONS -DSTDOUT_FILE=${work}/default.toml "-DSTDOUT_MATCH=\\[satellite\\]")
attsim_cli_case(print_default_loads_back ARGS scenario --check ${work}/default.toml
  OPTIONS -DSTDOUT_FILE=${work}/default_again.toml)
set_tests_properties(host_cli_print_default_loads_back PROPERTIES DEPENDS host_cli_print_default)
add_test(NAME host_cli_print_default_identical
         COMMAND ${CMAKE_COMMAND} -E compare_files ${work}/default.toml ${work}/default_again.toml)
set_tests_properties(host_cli_print_default_identical PROPERTIES DEPENDS host_cli_print_default_loads_back)

# simulate: contract 2's header and one row per report time (600 s / 10 s + 1).
attsim_cli_case(simulate_csv ARGS simulate ${CMAKE_CURRENT_SOURCE_DIR}/short.toml -o ${work}/simulate/run.csv
  OPTIONS -DCSV=${work}/simulate/run.csv "-DCSV_HEADER=t,qw,qx,qy,qz,alpha_deg,beta_deg,gamma_deg,wx,wy,wz,energy"
          -DCSV_ROWS=61 -DCLEAN_DIR=${work}/simulate)

# compare: the JSON names of the issue, the CSV, and exit status 2 beyond the tolerance.
attsim_cli_case(compare_json ARGS compare ${CMAKE_CURRENT_SOURCE_DIR}/short.toml --json --out-dir ${work}/compare
  OPTIONS "-DJSON_KEYS=double.max_angle_error_rad\\;float.max_angle_error_rad\\;reference.self_check_angle_rad\\;double.rms_angle_error_rad\\;double.max_rate_error_rad_s\\;double.max_quaternion_norm_error\\;double.energy_relative_drift\\;double.wall_time_s\\;reference.max_orthonormality_error\\;pass"
          -DCSV=${work}/compare/compare.csv -DCSV_ROWS=61 -DCLEAN_DIR=${work}/compare)
attsim_cli_case(compare_beyond_tolerance ARGS compare ${CMAKE_CURRENT_SOURCE_DIR}/short.toml --tolerance 1e-30
  --no-plot --out-dir ${work}/tolerance
  OPTIONS -DEXPECT_EXIT=2 "-DSTDERR_MATCH=exceeds the tolerance" -DONE_LINE_STDERR=ON)
# Without matplotlib's interpreter the verb still works and says, in one line, that it skipped the plot.
attsim_cli_case(compare_without_python ARGS compare ${CMAKE_CURRENT_SOURCE_DIR}/short.toml --out-dir ${work}/nopython
  OPTIONS -DENV=ATTSIM_PYTHON=/nonexistent/python3 "-DSTDERR_MATCH=plot skipped" -DONE_LINE_STDERR=ON
          -DABSENT=${work}/nopython/compare.png)

# converge: dt, max_angle_error_rad and order lists of the right lengths.
attsim_cli_case(converge_json ARGS converge ${CMAKE_CURRENT_SOURCE_DIR}/converge.toml --halvings 3 --json
  --no-plot --out-dir ${work}/converge
  OPTIONS "-DJSON_LENGTHS=dt=4\\;max_angle_error_rad=4\\;order=3" -DCSV=${work}/converge/converge.csv -DCSV_ROWS=4)

# field: the issue's JSON keys, and degree 1 at the geocentric north pole on the reference sphere in 2025
# is the file's g10, g11, h11 (down = −2 g10 = 58700 nT, north = g11 along φ = 0, east = −h11).
attsim_cli_case(field_json ARGS field --lat 90 --lon 0 --alt 0 --geocentric --degree 1 --date 2025-01-01 --json
  OPTIONS "-DJSON_KEYS=north_nT\\;east_nT\\;down_nT\\;total_nT"
          "-DSTDOUT_MATCH=\"north_nT\": -1410\\.(29999|3)[^,]*,[^\"]*\"east_nT\": -4545\\.(49999|5)[^,]*,[^\"]*\"down_nT\": 58(699\\.9999|700)")
attsim_cli_case(field_rejects_a_date_after_2030 ARGS field --lat 10 --lon 20 --alt 500e3 --date 2030-06-01
  OPTIONS -DEXPECT_EXIT=nonzero "-DSTDERR_MATCH=--date: .*epoch_out_of_range" -DONE_LINE_STDERR=ON)
attsim_cli_case(field_rejects_a_malformed_date ARGS field --lat 10 --lon 20 --alt 500e3 --date 2026-02-30
  OPTIONS -DEXPECT_EXIT=nonzero "-DSTDERR_MATCH=--date: .*day 30" -DONE_LINE_STDERR=ON)
attsim_cli_case(field_rejects_a_latitude_beyond_the_pole ARGS field --lat 91 --lon 20 --alt 500e3 --date 2026-01-01
  OPTIONS -DEXPECT_EXIT=nonzero "-DSTDERR_MATCH=--lat" -DONE_LINE_STDERR=ON)
