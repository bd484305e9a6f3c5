# toolchains/cortex-m7.cmake — Arm Cortex-M7 with the double-precision FPU (FPv5-D16, hard float ABI),
# bare metal. Runs on qemu-system-arm -M mps2-an500. attsim is used in double here.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(ATTSIM_TRIPLE arm-none-eabi)
set(ATTSIM_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
include(${CMAKE_CURRENT_LIST_DIR}/base.cmake)
