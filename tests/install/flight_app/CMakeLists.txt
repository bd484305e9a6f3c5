cmake_minimum_required(VERSION 3.20)
project(flight_app C CXX)

# attsim from an installed tree (find_package) or, with -DATTSIM_SOURCE_DIR=..., from its sources.
if(ATTSIM_SOURCE_DIR)
  set(ATTSIM_BUILD_HOST OFF CACHE BOOL "" FORCE)
  set(ATTSIM_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  add_subdirectory(${ATTSIM_SOURCE_DIR} attsim)
else()
  find_package(attsim 0.1 CONFIG REQUIRED)
endif()

add_executable(flight_app main.c)
target_link_libraries(flight_app PRIVATE attsim::firmware)
