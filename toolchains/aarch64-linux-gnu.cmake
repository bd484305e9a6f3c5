# toolchains/aarch64-linux-gnu.cmake — 64-bit Arm Linux (Armv8-A, glibc). Programs run under qemu-aarch64.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(ATTSIM_TRIPLE aarch64-linux-gnu)
set(ATTSIM_CPU_FLAGS "-march=armv8-a")
set(ATTSIM_QEMU_USER qemu-aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/base.cmake)
