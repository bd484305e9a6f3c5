# host/bench/target — the bare-metal benchmark images counted under qemu (docs/performance.md).
#
# A project of its own, configured with a bare-metal toolchain file (make bench does this):
#   cmake -S host/bench/target -B build/bench-m4f --toolchain toolchains/cortex-m4f.cmake -DATTSIM_BENCH_SCALAR=float
#   cmake -S host/bench/target -B build/bench-m7  --toolchain toolchains/cortex-m7.cmake  -DATTSIM_BENCH_SCALAR=double
# It compiles the firmware's headers as the cross checks do (attsim::firmware's usage requirements, the
# project's warnings and embedded flags) and links the project's bare-metal support (toolchains/baremetal:
# startup, linker script, semihosting); the image is attsim_bench_image.elf.
cmake_minimum_required(VERSION 3.20)
project(attsim_bench_target VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  message(FATAL_ERROR "host/bench/target builds bare-metal images: configure it with toolchains/cortex-m4f.cmake "
                      "or toolchains/cortex-m7.cmake")
endif()
set(ATTSIM_BENCH_SCALAR float CACHE STRING "Scalar of the benchmark image (float or double)")
set_property(CACHE ATTSIM_BENCH_SCALAR PROPERTY STRINGS float double)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)  # the cross checks' build type
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

get_filename_component(attsim_root ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)
add_subdirectory(${attsim_root}/firmware firmware EXCLUDE_FROM_ALL)  # only what the image links is built
add_subdirectory(${attsim_root}/toolchains/baremetal baremetal)

# The image runs the C++ simulators and calls no C function: it links the firmware's usage requirements
# (attsim_firmware_headers) and compiles the status names itself, so the library's C API units (most of
# the firmware's build time) are not built here.
add_executable(attsim_bench_image bench_image.cpp ${ATTSIM_FIRMWARE_STATUS_SOURCES})
set_target_properties(attsim_bench_image PROPERTIES LINKER_LANGUAGE C SUFFIX .elf)
target_include_directories(attsim_bench_image PRIVATE ${attsim_root}/host/bench ${attsim_root}/host/src)
target_compile_definitions(attsim_bench_image PRIVATE ATTSIM_BENCH_SCALAR=${ATTSIM_BENCH_SCALAR}
                           ${ATTSIM_FIRMWARE_DEFINITIONS})
target_compile_options(attsim_bench_image PRIVATE ${ATTSIM_WARNINGS} ${ATTSIM_EMBEDDED_FLAGS}
                       -fno-threadsafe-statics -ffunction-sections -fdata-sections)
target_link_libraries(attsim_bench_image PRIVATE attsim_firmware_headers attsim::baremetal)
# The passive cases' rod capacity (the C API's is 8), e.g. -DATTSIM_BENCH_ROD_CAPACITY=4 for a C++ flight
# build sized to the four rods it flies (docs/performance.md).
set(ATTSIM_BENCH_ROD_CAPACITY 8 CACHE STRING "Rod capacity of the passive cases (4 to 32)")
target_compile_definitions(attsim_bench_image PRIVATE ATTSIM_BENCH_ROD_CAPACITY=${ATTSIM_BENCH_ROD_CAPACITY})
# The IGRF step case (all_inclined_igrf13) in an image of its own (see bench_image.cpp), e.g.
#   cmake -S host/bench/target -B build/bench-m4f-igrf --toolchain toolchains/cortex-m4f.cmake -DATTSIM_BENCH_IGRF_STEP=ON
option(ATTSIM_BENCH_IGRF_STEP "Count an RK4 step in IGRF-14 of degree 13 (only that case's figures are meant)" OFF)
if(ATTSIM_BENCH_IGRF_STEP)
  target_compile_definitions(attsim_bench_image PRIVATE ATTSIM_BENCH_IGRF_STEP)
endif()
target_link_options(attsim_bench_image PRIVATE -Wl,--gc-sections -Wl,-Map=$<TARGET_FILE:attsim_bench_image>.map)
