# tests/ — CppUTest suites mirroring the source tree, each registered with ctest.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPPUTEST REQUIRED IMPORTED_TARGET cpputest)

add_library(attsim_test_main OBJECT support/test_main.cpp)
target_link_libraries(attsim_test_main PUBLIC PkgConfig::CPPUTEST)

# attsim_add_test(<name> <source>... [LIBS <lib>...]): one CppUTest executable, one ctest entry.
function(attsim_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS} $<TARGET_OBJECTS:attsim_test_main>)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/host/src)
  target_link_libraries(${name} PRIVATE attsim::firmware PkgConfig::CPPUTEST ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE ${ATTSIM_FIRMWARE_DEFINITIONS})
  target_compile_options(${name} PRIVATE ${ATTSIM_WARNINGS})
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
