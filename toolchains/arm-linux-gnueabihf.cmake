# toolchains/arm-linux-gnueabihf.cmake — 32-bit Arm Linux (Armv7-A, VFPv3-D16, hard float ABI, glibc),
# Debian's armhf. Programs run under qemu-arm.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(ATTSIM_TRIPLE arm-linux-gnueabihf)
set(ATTSIM_CPU_FLAGS "-march=armv7-a -mfpu=vfpv3-d16 -mfloat-abi=hard -mthumb")
set(ATTSIM_QEMU_USER qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/base.cmake)
