# toolchains/cortex-m0plus.cmake — Arm Cortex-M0+ (Armv6-M, no FPU: software floating point), bare metal.
# Build-only (qemu has no Cortex-M0+ board). attsim is used in float here.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(ATTSIM_TRIPLE arm-none-eabi)
set(ATTSIM_CPU_FLAGS "-mcpu=cortex-m0plus -mthumb -mfloat-abi=soft")
include(${CMAKE_CURRENT_LIST_DIR}/base.cmake)
