# tests/host/campaign — Monte Carlo campaigns: the sampler against closed-form CDFs (Kolmogorov–Smirnov),
# drawn values reaching the scenario, and `attsim campaign` end to end (campaign_cli_test.py): byte
# identity across threads, --runs splits, resume and MPI ranks; reruns; invalid runs; bad campaign files.
attsim_add_test(host_campaign_sampler_test sampler_test.cpp LIBS attsim_host_campaign)
attsim_add_test(host_campaign_dispersion_test dispersion_test.cpp LIBS attsim_host_campaign)
foreach(t host_campaign_sampler_test host_campaign_dispersion_test)
  target_compile_definitions(${t} PRIVATE ATTSIM_CAMPAIGN_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endforeach()

if(TARGET attsim)
  set(driver ${CMAKE_CURRENT_SOURCE_DIR}/campaign_cli_test.py)
  set(common --attsim $<TARGET_FILE:attsim> --src ${CMAKE_CURRENT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/work)
  foreach(c threads splits resume_refused resume_different_campaign interrupt plot_interrupt rerun rerun_bad_index
            rerun_conflicts rerun_interrupt rods invalid_runs settle_threshold_180 help)
    add_test(NAME host_campaign_cli_${c} COMMAND /usr/bin/python3 ${driver} ${c} ${common})
  endforeach()
  # Three 100-run campaigns (~30 s under the sanitizers): a parallel ctest starts it among the first.
  set_tests_properties(host_campaign_cli_interrupt PROPERTIES COST 30)
  file(GLOB bad_files ${CMAKE_CURRENT_SOURCE_DIR}/bad/*.toml)
  foreach(f IN LISTS bad_files)
    get_filename_component(stem ${f} NAME_WE)
    add_test(NAME host_campaign_cli_rejects_${stem} COMMAND /usr/bin/python3 ${driver} bad_file ${common} --file ${f})
  endforeach()
  # MPI ranks (when attsim is built with MPI): Open MPI refuses root unless told, and -np 3 on two cores
  # needs --oversubscribe; the driver passes both. Under ASan these runs have no leak check: Open MPI's
  # allocations outlive MPI_Finalize, in plugins whose frames LeakSanitizer cannot name (so no suppression
  # can single them out); the same campaign code runs with the leak check in the threads cases.
  get_property(mpiexec GLOBAL PROPERTY ATTSIM_CAMPAIGN_MPIEXEC)
  if(mpiexec)
    foreach(np 1 2 3)
      add_test(NAME host_campaign_cli_mpi_np${np} COMMAND /usr/bin/python3 ${driver} mpi ${common} --mpiexec ${mpiexec} --np ${np})
      set_tests_properties(host_campaign_cli_mpi_np${np} PROPERTIES
        ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;ASAN_OPTIONS=halt_on_error=1:detect_leaks=0:detect_stack_use_after_return=1"
        PROCESSORS 2)
    endforeach()
  endif()
endif()

# The settled fraction by bin of a drawn value (host/plots/settled_by_bin.py), on a summary written by the test.
add_test(NAME host_campaign_settled_by_bin
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/settled_by_bin_test.py
                 ${PROJECT_SOURCE_DIR}/host/plots/settled_by_bin.py ${CMAKE_CURRENT_BINARY_DIR}/settled_by_bin)
