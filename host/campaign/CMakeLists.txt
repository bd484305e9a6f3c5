# host/campaign — Monte Carlo campaigns (docs/campaigns.md): the campaign file, the Philox sampler, the
# dispersions applied to a base scenario, one run's metrics (attsim_host_campaign); the shard files,
# the manifest, the thread pool, MPI and the `attsim campaign` verb (attsim_host_campaign_cli).
find_path(ATTSIM_RANDOM123_INCLUDE_DIR Random123/philox.h)
if(NOT ATTSIM_RANDOM123_INCLUDE_DIR)
  message(FATAL_ERROR "attsim: Random123 not found (Debian: apt-get install librandom123-dev)")
endif()
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(Threads REQUIRED)

add_library(attsim_host_campaign STATIC campaign_spec.cpp sampler.cpp dispersion.cpp run.cpp summary_table.cpp)
target_include_directories(attsim_host_campaign PUBLIC ${PROJECT_SOURCE_DIR}/host ${PROJECT_SOURCE_DIR}/host/src)
target_include_directories(attsim_host_campaign SYSTEM PRIVATE ${ATTSIM_RANDOM123_INCLUDE_DIR})
target_link_libraries(attsim_host_campaign PUBLIC attsim_host_scenario attsim_host_analysis attsim::firmware
                      PkgConfig::TOMLPLUSPLUS)
target_compile_options(attsim_host_campaign PRIVATE ${ATTSIM_WARNINGS})

# MPI is optional: without it the verb runs on threads only, and says so in --help.
option(ATTSIM_WITH_MPI "Build attsim campaign with MPI when CMake finds it" ON)
if(ATTSIM_WITH_MPI)
  find_package(MPI COMPONENTS C)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/host/cli/CMakeLists.txt)
  add_library(attsim_host_campaign_cli STATIC campaign_dir.cpp engine.cpp mpi_world.cpp
              cli/campaign_command.cpp)
  target_link_libraries(attsim_host_campaign_cli PUBLIC attsim_host_campaign attsim_host_cli attsim_host_version
                        OpenSSL::Crypto Threads::Threads)
  if(MPI_C_FOUND)
    target_compile_definitions(attsim_host_campaign_cli PRIVATE ATTSIM_HAVE_MPI=1)
    target_link_libraries(attsim_host_campaign_cli PRIVATE MPI::MPI_C)
    message(STATUS "attsim campaign: with MPI (${MPI_C_LIBRARIES})")
    # The launcher the tests run ranks with (tests/host/campaign).
    set_property(GLOBAL PROPERTY ATTSIM_CAMPAIGN_MPIEXEC ${MPIEXEC_EXECUTABLE})
  else()
    message(STATUS "attsim campaign: without MPI (threads only)")
  endif()
  target_compile_options(attsim_host_campaign_cli PRIVATE ${ATTSIM_WARNINGS})
  set_property(GLOBAL APPEND PROPERTY ATTSIM_CLI_VERB_LIBRARIES attsim_host_campaign_cli)
endif()
