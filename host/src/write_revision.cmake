# write_revision.cmake — writes attsim_build_revision.h (ATTSIM_VERSION, ATTSIM_GIT_REVISION) for version.cpp.
#
#   cmake -DSOURCE_DIR=<repository> -DOUTPUT=<header> -DVERSION=<x.y.z> [-DGIT=<git>] -P write_revision.cmake
# Run at every build; the header is rewritten only when its text changes, so an unchanged revision
# recompiles nothing. The revision is "unknown" when SOURCE_DIR is not a git checkout or git is missing.
cmake_minimum_required(VERSION 3.20)

set(revision "unknown")
if(GIT)
  execute_process(COMMAND "${GIT}" -C "${SOURCE_DIR}" describe --always --dirty
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(rc EQUAL 0 AND NOT out STREQUAL "")
    set(revision "${out}")
  endif()
endif()

set(text "// Written by host/src/write_revision.cmake at build time, not a source file.\n"
         "#define ATTSIM_VERSION \"${VERSION}\"\n"
         "#define ATTSIM_GIT_REVISION \"${revision}\"\n")
string(CONCAT text ${text})
set(old "")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
