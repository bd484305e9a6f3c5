# toolchains/baremetal — what turns a program into a runnable bare-metal image for qemu's MPS2 boards:
# reset/exception vectors (startup.c), memory layout (mps2.ld), semihosting output and exit.
#
# Link attsim::baremetal into an executable (it is an object library, so the vector table and
# Reset_Handler always end up in the image); the program's main() return value becomes qemu's exit
# status. Run: qemu-system-arm -M mps2-an386 -nographic -monitor none -serial none
#              -semihosting-config enable=on,target=native -kernel image.elf
add_library(attsim_baremetal OBJECT startup.c semihosting.c)
add_library(attsim::baremetal ALIAS attsim_baremetal)
target_include_directories(attsim_baremetal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(attsim_baremetal PRIVATE -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Werror
                       -ffunction-sections -fdata-sections)
# newlib-nano for memcpy/memset and libm; no crt0 (startup.c is the entry), unused sections dropped.
target_link_options(attsim_baremetal INTERFACE
  -T${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld -nostartfiles --specs=nano.specs -Wl,--gc-sections)
target_link_libraries(attsim_baremetal INTERFACE m)
set_property(TARGET attsim_baremetal APPEND PROPERTY INTERFACE_LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld)
