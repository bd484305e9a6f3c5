# host/reference — the independent high-accuracy reference propagator (direction cosines, long double,
# Boost.Odeint RKF7(8)). It reads SimulatorParams as plain data and calls no firmware code.
find_path(ATTSIM_BOOST_ODEINT_INCLUDE_DIR boost/numeric/odeint.hpp)
if(NOT ATTSIM_BOOST_ODEINT_INCLUDE_DIR)
  message(FATAL_ERROR "attsim: Boost.Odeint not found (Debian: apt-get install libboost-dev)")
endif()

add_library(attsim_host_reference STATIC reference_propagator.cpp rod_loop.cpp)
target_include_directories(attsim_host_reference PUBLIC ${PROJECT_SOURCE_DIR}/host
                           SYSTEM PRIVATE ${ATTSIM_BOOST_ODEINT_INCLUDE_DIR})
target_link_libraries(attsim_host_reference PUBLIC attsim::firmware)
target_compile_options(attsim_host_reference PRIVATE ${ATTSIM_WARNINGS})
# Boost.Odeint copies its stage buffers (std::array members) before first writing them, which GCC 12
# reports as (maybe-)uninitialized inside Boost's own code; silenced for these files only.
set_source_files_properties(reference_propagator.cpp rod_loop.cpp PROPERTIES COMPILE_OPTIONS
                            "$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized;-Wno-uninitialized>")  # GCC-only options
