# attsim::firmware — the on-board library: fixed-step RK4 attitude propagator, heap-free.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Eigen is header-only; its CMake package is used when visible, else its include directory.
find_package(Eigen3 3.3 CONFIG QUIET)
if(NOT TARGET Eigen3::Eigen)
  find_path(ATTSIM_EIGEN3_INCLUDE_DIR Eigen/Core
            PATHS /usr/include/eigen3 /usr/local/include/eigen3 NO_CMAKE_FIND_ROOT_PATH)
  if(NOT ATTSIM_EIGEN3_INCLUDE_DIR)
    message(FATAL_ERROR "attsim: Eigen 3 not found (Debian: apt-get install libeigen3-dev)")
  endif()
  add_library(Eigen3::Eigen INTERFACE IMPORTED)
  set_target_properties(Eigen3::Eigen PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${ATTSIM_EIGEN3_INCLUDE_DIR}")
endif()

# The warning set and embedded flags applied to every firmware translation unit (library, tests, images).
set(ATTSIM_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion
    -Wdouble-promotion -Wcast-align -Wnull-dereference -Werror)
# clang also refuses names reserved to the implementation (_Upper, __x, a global _x; macros too): the
# asan, fuzz and lint builds check every unit for them.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  list(APPEND ATTSIM_WARNINGS -Wreserved-identifier -Wreserved-macro-identifier)
endif()
set(ATTSIM_WARNINGS "${ATTSIM_WARNINGS}" PARENT_SCOPE)
set(ATTSIM_EMBEDDED_FLAGS -fno-exceptions -fno-rtti)
set(ATTSIM_EMBEDDED_FLAGS "${ATTSIM_EMBEDDED_FLAGS}" PARENT_SCOPE)
set(ATTSIM_FIRMWARE_DEFINITIONS EIGEN_NO_MALLOC EIGEN_NO_IO EIGEN_MPL2_ONLY)
set(ATTSIM_FIRMWARE_DEFINITIONS "${ATTSIM_FIRMWARE_DEFINITIONS}" PARENT_SCOPE)

# The IGRF-14 coefficients (data/igrf14coeffs.txt, data/README.md) become a header of constant tables at
# build time; the generator refuses a file whose SHA-256 is not this one.
set(ATTSIM_IGRF_SHA256 8f8d88403028fc4ee92c4f38d97b46e0a87e2cfc496045b43c9e26c1d6b0903c)
find_program(ATTSIM_FIRMWARE_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ATTSIM_FIRMWARE_PYTHON3)
  find_program(ATTSIM_FIRMWARE_PYTHON3 python3 REQUIRED)
endif()
set(ATTSIM_GENERATED_INCLUDE_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(ATTSIM_IGRF_DATA_FILE ${CMAKE_CURRENT_SOURCE_DIR}/data/igrf14coeffs.txt)
set(ATTSIM_IGRF_DATA_FILE ${ATTSIM_IGRF_DATA_FILE} PARENT_SCOPE)
set(igrf_header ${ATTSIM_GENERATED_INCLUDE_DIR}/attsim/field/igrf14_coefficients.hpp)
add_custom_command(
  OUTPUT ${igrf_header}
  COMMAND ${ATTSIM_FIRMWARE_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/igrf_header.py
          --input ${ATTSIM_IGRF_DATA_FILE} --sha256 ${ATTSIM_IGRF_SHA256} --output ${igrf_header}
  DEPENDS ${ATTSIM_IGRF_DATA_FILE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/igrf_header.py
  COMMENT "IGRF-14 coefficient header from data/igrf14coeffs.txt (SHA-256 checked)"
  VERBATIM)
add_custom_target(attsim_igrf_header DEPENDS ${igrf_header})

# The status names: the one out-of-line part of the C++ headers (a program of this tree that links
# attsim_firmware_headers below compiles them itself).
set(ATTSIM_FIRMWARE_STATUS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/status.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/status_passive.cpp)
set(ATTSIM_FIRMWARE_STATUS_SOURCES "${ATTSIM_FIRMWARE_STATUS_SOURCES}" PARENT_SCOPE)
add_library(attsim_firmware STATIC src/c_api.cpp src/c_api_passive.cpp src/igrf_c_api.cpp src/igrf_sim_c_api.cpp
            ${ATTSIM_FIRMWARE_STATUS_SOURCES} ${igrf_header})
add_library(attsim::firmware ALIAS attsim_firmware)
add_dependencies(attsim_firmware attsim_igrf_header)
set_target_properties(attsim_firmware PROPERTIES EXPORT_NAME firmware OUTPUT_NAME attsim)
target_compile_features(attsim_firmware PUBLIC cxx_std_17)
target_include_directories(attsim_firmware PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${ATTSIM_GENERATED_INCLUDE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(attsim_firmware PUBLIC Eigen3::Eigen m)  # libm: sqrt, sin, cos, atan2
target_compile_definitions(attsim_firmware PRIVATE ${ATTSIM_FIRMWARE_DEFINITIONS})
target_compile_options(attsim_firmware PRIVATE
  $<$<COMPILE_LANGUAGE:CXX>:${ATTSIM_WARNINGS} ${ATTSIM_EMBEDDED_FLAGS}>)
# Contraction of a*b + c into fused multiply-adds, pinned for the library and for every C++ translation
# unit that includes its headers (a PUBLIC flag: the firmware is mostly templates, compiled in the
# caller's files), so that no compiler's or language mode's default decides it (GCC: fast in C++, off in
# ISO C; Clang: on). "fast" by default: the compensated state update has no product to fuse, so it holds
# with contraction (integrators/compensated_sum.hpp; its test runs on every target with CppUTest), and
# on the M4F "off" costs 560 B of text and 120 instructions per step (docs/integration.md). The Linux
# cross presets pin "off", so that the CppUTest suites, tuned on the host, run the host's arithmetic.
set(ATTSIM_FP_CONTRACT fast CACHE STRING "-ffp-contract= for the firmware and its users (fast or off)")
if(ATTSIM_FP_CONTRACT STREQUAL "")  # an empty cache value means the default
  set_property(CACHE ATTSIM_FP_CONTRACT PROPERTY VALUE fast)
endif()
set_property(CACHE ATTSIM_FP_CONTRACT PROPERTY STRINGS fast off)
if(NOT ATTSIM_FP_CONTRACT MATCHES "^(fast|off)$")
  message(FATAL_ERROR "attsim: ATTSIM_FP_CONTRACT must be fast or off, not '${ATTSIM_FP_CONTRACT}'")
endif()
target_compile_options(attsim_firmware PUBLIC $<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=${ATTSIM_FP_CONTRACT}>)

# attsim_firmware_headers (not installed) — attsim::firmware's usage requirements without its archive, for
# programs of this tree that call no C function or only the C API unit they compile themselves (the
# benchmark images, the golden generator): with ATTSIM_FIRMWARE_STATUS_SOURCES they skip the other units.
add_library(attsim_firmware_headers INTERFACE)
add_dependencies(attsim_firmware_headers attsim_igrf_header)
target_link_libraries(attsim_firmware_headers INTERFACE Eigen3::Eigen m)
target_include_directories(attsim_firmware_headers INTERFACE
  $<TARGET_PROPERTY:attsim_firmware,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_options(attsim_firmware_headers INTERFACE $<TARGET_PROPERTY:attsim_firmware,INTERFACE_COMPILE_OPTIONS>)

# attsim::firmware_closed_loop — the same C API over ClosedLoopModels: the standard torques plus the
# command inputs attsim_set_command_dipole_* / _torque_* (docs/integration.md, closing a loop). Link one
# of the two libraries, not both (they define the same standard C functions; this one has no passive or
# IGRF-14 API).
add_library(attsim_firmware_closed_loop STATIC src/c_api.cpp src/status.cpp)
add_library(attsim::firmware_closed_loop ALIAS attsim_firmware_closed_loop)
set_target_properties(attsim_firmware_closed_loop PROPERTIES EXPORT_NAME firmware_closed_loop
                      OUTPUT_NAME attsim_closed_loop)
target_compile_features(attsim_firmware_closed_loop PUBLIC cxx_std_17)
target_include_directories(attsim_firmware_closed_loop PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(attsim_firmware_closed_loop PUBLIC Eigen3::Eigen m)
target_compile_definitions(attsim_firmware_closed_loop PRIVATE ${ATTSIM_FIRMWARE_DEFINITIONS} ATTSIM_C_API_CLOSED_LOOP)
target_compile_options(attsim_firmware_closed_loop PRIVATE
  $<$<COMPILE_LANGUAGE:CXX>:${ATTSIM_WARNINGS} ${ATTSIM_EMBEDDED_FLAGS}>)
target_compile_options(attsim_firmware_closed_loop PUBLIC $<$<COMPILE_LANGUAGE:CXX>:-ffp-contract=${ATTSIM_FP_CONTRACT}>)

install(TARGETS attsim_firmware attsim_firmware_closed_loop EXPORT attsimTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/attsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${igrf_header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/attsim/field)
install(EXPORT attsimTargets NAMESPACE attsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/attsim)
configure_package_config_file(attsimConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/attsimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/attsim)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/attsimConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/attsimConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/attsimConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/attsim)
