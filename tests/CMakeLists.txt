# tests/ — CppUTest suites mirroring the source tree, each registered with ctest.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPPUTEST REQUIRED IMPORTED_TARGET cpputest)

add_library(attsim_test_main OBJECT support/test_main.cpp)
target_link_libraries(attsim_test_main PUBLIC PkgConfig::CPPUTEST)

# The flags of every suite (and of the precompiled header they share).
function(attsim_test_flags target)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/host/src)
  target_link_libraries(${target} PRIVATE attsim::firmware PkgConfig::CPPUTEST)
  target_compile_definitions(${target} PRIVATE ${ATTSIM_FIRMWARE_DEFINITIONS})
  target_compile_options(${target} PRIVATE ${ATTSIM_WARNINGS})
endfunction()

# The standard and Eigen headers that every suite includes, precompiled once per build: parsing them is
# about a sixth of a suite's compile time, and every build that runs the suites (host, asan, the Linux
# cross targets) compiles thirty to sixty of them. A suite reuses it with the same options and
# definitions (a definition of its own that the headers never see, such as a data path, does not matter;
# a suite with C sources, or NO_PCH, compiles without it); the library's own units never use it, so a
# missing include still shows there and in lint.
add_library(attsim_test_pch OBJECT support/pch_anchor.cpp)
attsim_test_flags(attsim_test_pch)
target_precompile_headers(attsim_test_pch PRIVATE <cmath> <cstdint> <cstring> <Eigen/Core> <Eigen/Geometry>)

# attsim_add_test(<name> <source>... [LIBS <lib>...] [NO_PCH]): one CppUTest executable, one ctest entry.
function(attsim_add_test name)
  cmake_parse_arguments(ARG "NO_PCH" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS} $<TARGET_OBJECTS:attsim_test_main>)
  attsim_test_flags(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  set(c_sources ${ARG_UNPARSED_ARGUMENTS})
  list(FILTER c_sources INCLUDE REGEX "\\.c$")
  if(NOT ARG_NO_PCH AND NOT c_sources)  # the header is C++
    target_precompile_headers(${name} REUSE_FROM attsim_test_pch)
  endif()
  add_test(NAME ${name} COMMAND ${name})
endfunction()

add_subdirectory(firmware)
if(NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(install)
endif()
if(ATTSIM_BUILD_HOST AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(host)
endif()
# Reliability (docs/reliability.md): fuzz targets with their seed replays, and the soak run.
if(NOT CMAKE_CROSSCOMPILING)
  foreach(part fuzz soak)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
      add_subdirectory(${part})
    endif()
  endforeach()
endif()
