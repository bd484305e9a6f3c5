cmake_minimum_required(VERSION 3.20)
project(attsim VERSION 0.1.0 LANGUAGES C CXX)

# attsim: the firmware library is always built; the host harness and the tests only for the host.
option(ATTSIM_BUILD_HOST "Build the host harness (attsim CLI, reference propagator)" ON)
option(ATTSIM_BUILD_TESTS "Build the CppUTest suites" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

add_subdirectory(firmware)

if(ATTSIM_BUILD_HOST AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(host)
endif()

if(ATTSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Cross-target checks (docs/integration.md): the golden-vector generator on the host, firmware images,
# budgets and golden runs on a cross target; the bare-metal support for Cortex-M images.
option(ATTSIM_BUILD_CROSS_CHECKS "Build tests/cross (set by the cross-* presets)" OFF)
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  add_subdirectory(toolchains/baremetal)
endif()
if(ATTSIM_BUILD_CROSS_CHECKS)
  enable_testing()
  add_subdirectory(tests/cross)
endif()
