# toolchains/cortex-m4f.cmake — Arm Cortex-M4 with the single-precision FPU (hard float ABI), bare metal.
# Runs on qemu-system-arm -M mps2-an386. attsim is used in float here.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(ATTSIM_TRIPLE arm-none-eabi)
set(ATTSIM_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/base.cmake)
