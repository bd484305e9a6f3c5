# tests/host — suites of the host harness, one subdirectory per host part.
foreach(part src reference scenario analysis equilibria campaign cli bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
