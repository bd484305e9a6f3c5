# tests/host/cli — the attsim command line (contract 3), run as a program through ctest, plus the
# convergence computation behind `attsim converge`.
attsim_add_test(host_cli_convergence_test convergence_test.cpp LIBS attsim_host_cli)
target_compile_definitions(host_cli_convergence_test PRIVATE
  ATTSIM_CONVERGE_SCENARIO="${CMAKE_CURRENT_SOURCE_DIR}/converge.toml")
attsim_add_test(host_cli_atomic_file_test atomic_file_test.cpp LIBS attsim_host_cli)
attsim_add_test(host_cli_interrupt_handler_test interrupt_handler_test.cpp LIBS attsim_host_cli)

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
  OPTIONS -DEXPECT_EXIT=nonzero -DONE_LINE_STDERR=ON "-DSTDERR_MATCH=^attsim: unknown verb 'frobnicate'")
# A verb's bad option: the message names the verb and points at its own --help.
attsim_cli_case(rejects_a_verbs_bad_option ARGS simulate --bogus
  OPTIONS -DEXPECT_EXIT=nonzero -DONE_LINE_STDERR=ON
          "-DSTDERR_MATCH=^attsim simulate: .*--bogus.*\\(attsim simulate --help lists its options\\)")

# The printed default loads back and prints identically.
attsim_cli_case(print_default ARGS scenario --print-default
  OPTIONS -DSTDOUT_FILE=${work}/default.toml "-DSTDOUT_MATCH=\\[satellite\\]")
attsim_cli_case(print_default_loads_back ARGS scenario --check ${work}/default.toml
  OPTIONS -DSTDOUT_FILE=${work}/default_again.toml)
set_tests_properties(host_cli_print_default PROPERTIES FIXTURES_SETUP host_cli_print_default_file)
set_tests_properties(host_cli_print_default_loads_back PROPERTIES
  FIXTURES_REQUIRED host_cli_print_default_file FIXTURES_SETUP host_cli_print_default_loads_back_file)
add_test(NAME host_cli_print_default_identical
         COMMAND ${CMAKE_COMMAND} -E compare_files ${work}/default.toml ${work}/default_again.toml)
set_tests_properties(host_cli_print_default_identical PROPERTIES
  FIXTURES_REQUIRED "host_cli_print_default_file;host_cli_print_default_loads_back_file")

# simulate: contract 2's header and one row per report time (600 s / 10 s + 1).
attsim_cli_case(simulate_csv ARGS simulate ${CMAKE_CURRENT_SOURCE_DIR}/short.toml -o ${work}/simulate/run.csv
  OPTIONS -DCSV=${work}/simulate/run.csv "-DCSV_HEADER=t,qw,qx,qy,qz,alpha_deg,beta_deg,gamma_deg,wx,wy,wz,energy"
          -DCSV_ROWS=61 -DCLEAN_DIR=${work}/simulate)

# compare: the documented JSON names, the CSV, and exit status 2 beyond the tolerance.
attsim_cli_case(compare_json ARGS compare ${CMAKE_CURRENT_SOURCE_DIR}/short.toml --json --out-dir ${work}/compare
  OPTIONS "-DJSON_KEYS=double.max_angle_error_rad\\;float.max_angle_error_rad\\;float_floor.max_angle_error_rad\\;reference.self_check_angle_rad\\;double.rms_angle_error_rad\\;double.max_rate_error_rad_s\\;double.max_quaternion_norm_error\\;double.energy_relative_drift\\;double.wall_time_s\\;reference.max_orthonormality_error\\;pass"
          -DCSV=${work}/compare/compare.csv -DCSV_ROWS=61 -DCLEAN_DIR=${work}/compare)
attsim_cli_case(compare_beyond_tolerance ARGS compare ${CMAKE_CURRENT_SOURCE_DIR}/short.toml --tolerance 1e-30
  --no-plot --out-dir ${work}/tolerance
  OPTIONS -DEXPECT_EXIT=2 "-DSTDERR_MATCH=exceeds the tolerance" -DONE_LINE_STDERR=ON)
# Without matplotlib's interpreter the verb still works and says, in one line, that it skipped the plot.
attsim_cli_case(compare_without_python ARGS compare ${CMAKE_CURRENT_SOURCE_DIR}/short.toml --out-dir ${work}/nopython
  OPTIONS -DENV=ATTSIM_PYTHON=/nonexistent/python3 "-DSTDERR_MATCH=plot skipped" -DONE_LINE_STDERR=ON
          -DABSENT=${work}/nopython/compare.png)

# attsim_cli_scenario(<name> <run table>): short.toml with its [run] table replaced by <run table>, as
# ${scenarios}/<name>.toml (written when the tests are configured).
set(scenarios ${CMAKE_CURRENT_BINARY_DIR}/scenarios)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/short.toml)
function(attsim_cli_scenario name run)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/short.toml text)
  string(REGEX REPLACE "\\[run\\].*$" "[run]\n${run}\n" text "${text}")
  file(WRITE ${scenarios}/${name}.toml "${text}")
endfunction()

# The step limit is the firmware's capacity in the run's scalar (host/scenario/run_limits.hpp): with
# step = 0.125 s (exact in binary), 2^32 - 1 steps load in double and 2^32 do not; 2^24 load in float
# and 2^24 + 1 do not, each error naming run.duration and the reason.
attsim_cli_scenario(double_at_limit "step = 0.125\nduration = 536870911.875\noutput_every = 0.125")
attsim_cli_scenario(double_over_limit "step = 0.125\nduration = 536870912.0\noutput_every = 0.125")
attsim_cli_scenario(float_at_limit "step = 0.125\nduration = 2097152.0\noutput_every = 0.125\nscalar = \"float\"")
attsim_cli_scenario(float_over_limit "step = 0.125\nduration = 2097152.125\noutput_every = 0.125\nscalar = \"float\"")
attsim_cli_scenario(double_over_float_limit "step = 0.125\nduration = 2097152.125\noutput_every = 0.125")
attsim_cli_case(loads_double_at_step_limit ARGS scenario --check ${scenarios}/double_at_limit.toml
  OPTIONS "-DSTDOUT_MATCH=\\[run\\]")
attsim_cli_case(rejects_double_over_step_limit ARGS scenario --check ${scenarios}/double_over_limit.toml
  OPTIONS -DEXPECT_EXIT=nonzero -DONE_LINE_STDERR=ON
          "-DSTDERR_MATCH=key 'run\\.duration': duration / step gives 4294967296 steps.*2\\^32 - 1 = 4294967295 steps.*tick counter")
attsim_cli_case(loads_float_at_step_limit ARGS scenario --check ${scenarios}/float_at_limit.toml
  OPTIONS "-DSTDOUT_MATCH=\\[run\\]")
attsim_cli_case(rejects_float_over_step_limit ARGS scenario --check ${scenarios}/float_over_limit.toml
  OPTIONS -DEXPECT_EXIT=nonzero -DONE_LINE_STDERR=ON
          "-DSTDERR_MATCH=key 'run\\.duration': duration / step gives 16777217 steps.*2\\^24 = 16777216 steps.*float time")
# compare runs float as well, so it refuses more than 2^24 steps before any work, naming the key.
attsim_cli_case(compare_rejects_over_float_step_limit ARGS compare ${scenarios}/double_over_float_limit.toml
  --out-dir ${work}/compare_limit
  OPTIONS -DEXPECT_EXIT=nonzero -DONE_LINE_STDERR=ON "-DSTDERR_MATCH=key 'run\\.duration'.*16777217 steps.*float"
          -DABSENT=${work}/compare_limit)
attsim_cli_case(converge_rejects_halvings_past_float_step_limit ARGS converge ${scenarios}/float_at_limit.toml
  --halvings 1 --out-dir ${work}/converge_limit
  OPTIONS -DEXPECT_EXIT=nonzero -DONE_LINE_STDERR=ON "-DSTDERR_MATCH=33554432 steps.*float run"
          -DABSENT=${work}/converge_limit)

# A run that loads and then fails mid-run (unstable_spin.toml): with -o, the reason, the time reached,
# "nothing was written" and no file; on standard output, the rows written are the rows stderr states.
attsim_cli_case(simulate_fails_mid_run_to_file ARGS simulate ${CMAKE_CURRENT_SOURCE_DIR}/unstable_spin.toml
  -o ${work}/mid_run/run.csv
  OPTIONS -DEXPECT_EXIT=1 -DONE_LINE_STDERR=ON -DABSENT=${work}/mid_run/run.csv -DCLEAN_DIR=${work}/mid_run
          "-DSTDERR_MATCH=stopped between the reports at t = [0-9]+ s and t = [0-9]+ s: .*non_finite_state.*nothing was written")
attsim_cli_case(simulate_fails_mid_run_to_stdout ARGS simulate ${CMAKE_CURRENT_SOURCE_DIR}/unstable_spin.toml
  OPTIONS -DEXPECT_EXIT=1 -DONE_LINE_STDERR=ON -DSTDOUT_CLAIM=ON
          "-DSTDERR_MATCH=stopped between the reports at t = [0-9]+ s and t = [0-9]+ s: .*non_finite_state")

# SIGINT / SIGTERM in the middle of a long simulate (10^8 steps): exit 130 / 143, no file nor temporary
# with -o, and on standard output the rows stderr states (interrupt_test.py).
attsim_cli_scenario(long_run "step = 0.1\nduration = 1e7\noutput_every = 10.0")
set(python /usr/bin/python3)  # the interpreter the plots use (host/cli/plots.hpp)
add_test(NAME host_cli_interrupt
         COMMAND ${python} ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_test.py $<TARGET_FILE:attsim>
                 ${scenarios}/long_run.toml ${work}/interrupt)

# Two compare runs at once, into two directories and then into one: both whole, no temporary left.
add_test(NAME host_cli_concurrent_compare
         COMMAND ${python} ${CMAKE_CURRENT_SOURCE_DIR}/concurrent_compare_test.py $<TARGET_FILE:attsim>
                 ${CMAKE_CURRENT_SOURCE_DIR}/short.toml ${work}/concurrent 61)

# --version: the project version and a git revision the repository has (or "unknown" outside a checkout).
add_test(NAME host_cli_version
         COMMAND ${CMAKE_COMMAND} -DATTSIM=$<TARGET_FILE:attsim> -DVERSION=${PROJECT_VERSION}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_version.cmake)

# converge: dt, max_angle_error_rad and order lists of the right lengths.
attsim_cli_case(converge_json ARGS converge ${CMAKE_CURRENT_SOURCE_DIR}/converge.toml --halvings 3 --json
  --no-plot --out-dir ${work}/converge
  OPTIONS "-DJSON_LENGTHS=dt=4\\;max_angle_error_rad=4\\;order=3" -DCSV=${work}/converge/converge.csv -DCSV_ROWS=4)

# Passive magnetics (docs/passive_magnetic.md). simulate: four rods add rod1_B … rod4_B after energy.
attsim_cli_case(simulate_rods_csv ARGS simulate ${CMAKE_CURRENT_SOURCE_DIR}/passive_short.toml -o ${work}/rods/run.csv
  OPTIONS -DCSV=${work}/rods/run.csv
          "-DCSV_HEADER=t,qw,qx,qy,qz,alpha_deg,beta_deg,gamma_deg,wx,wy,wz,energy,rod1_B,rod2_B,rod3_B,rod4_B"
          -DCSV_ROWS=61 -DCLEAN_DIR=${work}/rods)
# Every example scenario loads (its step resolves its rods, its keys are known).
file(GLOB example_scenarios ${PROJECT_SOURCE_DIR}/host/examples/*.toml)
foreach(f IN LISTS example_scenarios)
  get_filename_component(stem ${f} NAME_WE)
  attsim_cli_case(example_${stem}_loads ARGS scenario --check ${f} OPTIONS -DSTDOUT_FILE=${work}/examples/${stem}.toml)
endforeach()
# Every example campaign (a file of host/examples/campaign with a [campaign] table) runs its first run: its
# base scenario, its dispersions and run 0 to the end of its settle window or its duration. Left out:
# csswe_igrf_campaign.toml, whose run costs up to 26 s (more under the sanitizers); its dispersions are
# csswe_campaign.toml's and its base scenario loads above.
file(GLOB example_campaigns ${PROJECT_SOURCE_DIR}/host/examples/campaign/*.toml)
foreach(f IN LISTS example_campaigns)
  get_filename_component(stem ${f} NAME_WE)
  file(STRINGS ${f} campaign_table REGEX "^\\[campaign\\]")
  if(NOT campaign_table OR stem STREQUAL "csswe_igrf_campaign")
    continue()
  endif()
  attsim_cli_case(example_campaign_${stem}_runs ARGS campaign ${f} --runs 0:1 --threads 1 -q --no-plot
    -o ${work}/campaigns/${stem}/out
    OPTIONS "-DSTDOUT_MATCH=1 of [0-9]+ runs recorded \\(0 not ok\\)" -DCLEAN_DIR=${work}/campaigns/${stem})
endforeach()
# The printed scenario with rods loads back and prints identically.
attsim_cli_case(print_rods ARGS scenario --check ${PROJECT_SOURCE_DIR}/host/examples/csswe.toml
  OPTIONS -DSTDOUT_FILE=${work}/csswe.toml "-DSTDOUT_MATCH=\\[\\[torques\\.hysteresis_rod\\]\\]")
attsim_cli_case(print_rods_loads_back ARGS scenario --check ${work}/csswe.toml
  OPTIONS -DSTDOUT_FILE=${work}/csswe_again.toml)
set_tests_properties(host_cli_print_rods PROPERTIES FIXTURES_SETUP host_cli_print_rods_file)
set_tests_properties(host_cli_print_rods_loads_back PROPERTIES
  FIXTURES_REQUIRED host_cli_print_rods_file FIXTURES_SETUP host_cli_print_rods_loads_back_file)
add_test(NAME host_cli_print_rods_identical
         COMMAND ${CMAKE_COMMAND} -E compare_files ${work}/csswe.toml ${work}/csswe_again.toml)
set_tests_properties(host_cli_print_rods_identical PROPERTIES
  FIXTURES_REQUIRED "host_cli_print_rods_file;host_cli_print_rods_loads_back_file")
# compare: the firmware's rods against the reference's. The rods' torque turns this body by about 1e-3 rad
# in 600 s, so 1e-5 rad catches a wrong sign or factor; the double run measures 1.2e-6 rad at dt = 0.1 s.
attsim_cli_case(compare_rods ARGS compare ${CMAKE_CURRENT_SOURCE_DIR}/passive_short.toml --json --no-plot
  --tolerance 1e-5 --out-dir ${work}/compare_rods
  OPTIONS "-DJSON_KEYS=double.max_angle_error_rad\\;reference.self_check_angle_rad\\;pass" "-DSTDOUT_MATCH=\"pass\": true")
# settle: a slow release settles (and the run stops there); a 600 s tumble does not (its window is 60 s), with
# null times.
attsim_cli_case(settle_json ARGS settle ${CMAKE_CURRENT_SOURCE_DIR}/settle_quick.toml --json --no-plot -q
  -o ${work}/settle/settle.png
  OPTIONS "-DJSON_KEYS=settled\\;settle_time_s\\;final_angle_deg\\;max_angle_after_settle_deg\\;final_rate_rad_s\\;final_rotation_to_field_deg"
          "-DSTDOUT_MATCH=\"settled\": true" -DCSV=${work}/settle/settle.csv)
# What a verb prints must reach standard output: on a full device the verb fails, saying so.
foreach(verb_args IN ITEMS "scenario --print-default" "--version" "field --lat 40 --lon -105 --alt 0 --date 2026-01-01 --json")
  string(MAKE_C_IDENTIFIER "${verb_args}" id)
  add_test(NAME host_cli_stdout_full_fails_${id}
           COMMAND sh -c "\"$0\" ${verb_args} 2>&1 >/dev/full | grep -q 'writing to standard output failed' && ! \"$0\" ${verb_args} >/dev/full 2>/dev/null"
                   $<TARGET_FILE:attsim>)
endforeach()
# settle: -o must name the plot (a CSV name would be overwritten by the PNG), and a series too long to keep
# is refused naming run.output_every, before any run.
attsim_cli_case(settle_refuses_a_csv_name ARGS settle ${CMAKE_CURRENT_SOURCE_DIR}/settle_quick.toml --no-plot -q
  -o ${work}/settle_csv_name/out.csv
  OPTIONS -DEXPECT_EXIT=nonzero "-DSTDERR_MATCH=-o must name a \\.png file" -DONE_LINE_STDERR=ON
          -DABSENT=${work}/settle_csv_name/out.csv -DCLEAN_DIR=${work}/settle_csv_name)
attsim_cli_case(settle_refuses_too_many_reports ARGS settle ${CMAKE_CURRENT_SOURCE_DIR}/settle_too_many_reports.toml
  --no-plot -q -o ${work}/settle_too_many/settle.png
  OPTIONS -DEXPECT_EXIT=nonzero "-DSTDERR_MATCH=run\\.output_every gives 4000000001 reports" -DONE_LINE_STDERR=ON
          -DABSENT=${work}/settle_too_many/settle.csv -DCLEAN_DIR=${work}/settle_too_many)
# A plot not redrawn beside a new CSV is named as an earlier run's (the file is left as it is).
add_test(NAME host_cli_settle_stale_plot_setup
         COMMAND sh -c "mkdir -p '${work}/settle_stale' && : > '${work}/settle_stale/settle.png'")
set_tests_properties(host_cli_settle_stale_plot_setup PROPERTIES FIXTURES_SETUP host_cli_settle_stale_plot)
attsim_cli_case(settle_names_a_stale_plot ARGS settle ${CMAKE_CURRENT_SOURCE_DIR}/passive_short.toml --no-plot -q
  -o ${work}/settle_stale/settle.png
  OPTIONS "-DSTDERR_MATCH=settle\\.png is an earlier run's plot, not redrawn" -DONE_LINE_STDERR=ON)
set_tests_properties(host_cli_settle_names_a_stale_plot PROPERTIES FIXTURES_REQUIRED host_cli_settle_stale_plot)
attsim_cli_case(settle_not_settled ARGS settle ${CMAKE_CURRENT_SOURCE_DIR}/passive_short.toml --json --no-plot -q
  -o ${work}/unsettled/settle.png
  OPTIONS "-DSTDOUT_MATCH=\"settled\": false,[^}]*\"settle_time_s\": null,[^}]*\"max_angle_after_settle_deg\": null")
# host/plots/field_line_rotation.py finds the closed-form rotation about a fixed field line it is started in.
add_test(NAME host_cli_field_line_rotation
         COMMAND ${python} ${CMAKE_CURRENT_SOURCE_DIR}/field_line_rotation_test.py $<TARGET_FILE:attsim>
                 ${PROJECT_SOURCE_DIR}/host/plots/field_line_rotation.py ${work}/field_line)
# field: the documented JSON keys, and degree 1 at the geocentric north pole on the reference sphere in 2025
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

# The IGRF field (docs/field.md): simulate writes contract 2's CSV with the energy column empty, the
# printed scenario loads back and prints identically, compare runs it against the reference's own IGRF,
# and equilibria refuses it in one line naming field.model.
attsim_cli_case(simulate_igrf_csv ARGS simulate ${CMAKE_CURRENT_SOURCE_DIR}/igrf_short.toml
  OPTIONS "-DSTDOUT_MATCH=^t,qw,qx,qy,qz,alpha_deg,beta_deg,gamma_deg,wx,wy,wz,energy\n0,[^\n]*,\n.*\n600,[^\n]*,\n$")
attsim_cli_case(igrf_scenario_prints ARGS scenario --check ${CMAKE_CURRENT_SOURCE_DIR}/igrf_short.toml
  OPTIONS -DSTDOUT_FILE=${work}/igrf.toml "-DSTDOUT_MATCH=model = \"igrf\"[^\n]*\n.*epoch = \"2026-03-20T12:00:00Z\"")
attsim_cli_case(igrf_scenario_loads_back ARGS scenario --check ${work}/igrf.toml
  OPTIONS -DSTDOUT_FILE=${work}/igrf_again.toml)
set_tests_properties(host_cli_igrf_scenario_prints PROPERTIES FIXTURES_SETUP host_cli_igrf_scenario_prints_file)
set_tests_properties(host_cli_igrf_scenario_loads_back PROPERTIES
  FIXTURES_REQUIRED host_cli_igrf_scenario_prints_file FIXTURES_SETUP host_cli_igrf_scenario_loads_back_file)
add_test(NAME host_cli_igrf_scenario_identical
         COMMAND ${CMAKE_COMMAND} -E compare_files ${work}/igrf.toml ${work}/igrf_again.toml)
set_tests_properties(host_cli_igrf_scenario_identical PROPERTIES
  FIXTURES_REQUIRED "host_cli_igrf_scenario_prints_file;host_cli_igrf_scenario_loads_back_file")
attsim_cli_case(compare_igrf ARGS compare ${CMAKE_CURRENT_SOURCE_DIR}/igrf_short.toml --json --no-plot
  --out-dir ${work}/compare_igrf
  OPTIONS "-DSTDOUT_MATCH=\"pass\": true" -DCLEAN_DIR=${work}/compare_igrf)
attsim_cli_case(equilibria_refuses_igrf ARGS equilibria ${CMAKE_CURRENT_SOURCE_DIR}/igrf_short.toml
  OPTIONS -DEXPECT_EXIT=nonzero "-DSTDERR_MATCH=^attsim equilibria: .*field\\.model = \"igrf\"" -DONE_LINE_STDERR=ON)
