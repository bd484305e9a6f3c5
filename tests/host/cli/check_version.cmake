# check_version.cmake — `attsim --version` exits 0 and prints "attsim <VERSION> (git <revision>)", where the
# revision is "unknown" or names a commit of SOURCE_DIR's repository (with "-dirty" for uncommitted changes).
#   cmake -DATTSIM=<binary> -DVERSION=<x.y.z> -DSOURCE_DIR=<repository> -P check_version.cmake
cmake_minimum_required(VERSION 3.20)

execute_process(COMMAND "${ATTSIM}" --version RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "exit ${rc}, stdout: ${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "attsim --version exited ${rc}: ${err}")
endif()
string(REPLACE "." "\\." version_re "${VERSION}")
if(NOT out MATCHES "^attsim ${version_re} \\(git ([^)]+)\\)\n$")
  message(FATAL_ERROR "'${out}' is not 'attsim ${VERSION} (git <revision>)'")
endif()
set(revision "${CMAKE_MATCH_1}")
find_package(Git QUIET)
execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" rev-parse --git-dir RESULT_VARIABLE not_git
                OUTPUT_QUIET ERROR_QUIET)
if(NOT GIT_FOUND OR NOT not_git EQUAL 0)
  if(NOT revision STREQUAL "unknown")
    message(FATAL_ERROR "not a git checkout, yet the revision is '${revision}'")
  endif()
  return()
endif()
string(REGEX REPLACE "-dirty$" "" commit "${revision}")
execute_process(COMMAND "${GIT_EXECUTABLE}" -C "${SOURCE_DIR}" rev-parse --verify --quiet "${commit}^{commit}"
                RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
if(NOT missing EQUAL 0)
  message(FATAL_ERROR "revision '${revision}' names no commit of ${SOURCE_DIR}")
endif()
