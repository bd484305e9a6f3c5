# toolchains/base.cmake — shared part of every attsim cross toolchain file.
#
# Finds the cross compiler and binutils from a GNU triplet and sets the try-compile and find-root modes.
# It holds no CPU flags (those are in the per-target files) and no project settings.
# A per-target file sets, then includes this file:
#   CMAKE_SYSTEM_NAME       Generic (bare metal) or Linux
#   CMAKE_SYSTEM_PROCESSOR  arm, aarch64, ...
#   ATTSIM_TRIPLE           compiler prefix: arm-none-eabi, aarch64-linux-gnu, arm-linux-gnueabihf
#   ATTSIM_CPU_FLAGS        CPU, FPU and float-ABI flags, one string
#   ATTSIM_QEMU_USER        Linux targets only: the qemu-user program that runs the target's programs

if(NOT ATTSIM_TRIPLE)
  message(FATAL_ERROR "attsim toolchain: ATTSIM_TRIPLE is not set; use a per-target file from toolchains/")
endif()

# Compilers and binutils: ${ATTSIM_TRIPLE}-gcc etc. on the PATH (Debian's cross packages, .ci/install-deps cross).
find_program(ATTSIM_CROSS_GCC ${ATTSIM_TRIPLE}-gcc)
find_program(ATTSIM_CROSS_GXX ${ATTSIM_TRIPLE}-g++)
if(NOT ATTSIM_CROSS_GCC OR NOT ATTSIM_CROSS_GXX)
  message(FATAL_ERROR "attsim toolchain: ${ATTSIM_TRIPLE}-gcc/-g++ not found; run ./.ci/install-deps cross")
endif()
set(CMAKE_C_COMPILER ${ATTSIM_CROSS_GCC})
set(CMAKE_CXX_COMPILER ${ATTSIM_CROSS_GXX})
set(CMAKE_ASM_COMPILER ${ATTSIM_CROSS_GCC})
foreach(tool objcopy objdump nm size readelf)
  string(TOUPPER ${tool} TOOL)
  find_program(CMAKE_${TOOL} ${ATTSIM_TRIPLE}-${tool})
endforeach()

# CPU flags reach every language and every try-compile.
set(CMAKE_C_FLAGS_INIT "${ATTSIM_CPU_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${ATTSIM_CPU_FLAGS}")
set(CMAKE_ASM_FLAGS_INIT "${ATTSIM_CPU_FLAGS}")

if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  # No operating system to link a test program against: compiler checks build a static library.
  set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
  set(CMAKE_FIND_ROOT_PATH /usr/lib/${ATTSIM_TRIPLE})
else()
  # Cross Linux: the compiler's sysroot plus Debian's multiarch directories of the target architecture.
  set(CMAKE_FIND_ROOT_PATH /usr/${ATTSIM_TRIPLE} /usr/lib/${ATTSIM_TRIPLE})
  set(CMAKE_LIBRARY_ARCHITECTURE ${ATTSIM_TRIPLE})
  # pkg-config sees the target's .pc files only (Debian multiarch: libcpputest-dev:<arch>).
  set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/${ATTSIM_TRIPLE}/pkgconfig:/usr/share/pkgconfig)
  set(ENV{PKG_CONFIG_SYSROOT_DIR} "")
  if(ATTSIM_QEMU_USER)
    find_program(ATTSIM_QEMU_USER_PROGRAM ${ATTSIM_QEMU_USER})
    if(ATTSIM_QEMU_USER_PROGRAM)
      # ctest and add_custom_command run the target's programs through qemu-user with the cross sysroot.
      set(CMAKE_CROSSCOMPILING_EMULATOR ${ATTSIM_QEMU_USER_PROGRAM} -L /usr/${ATTSIM_TRIPLE})
    endif()
  endif()
endif()

# Programs (generators) come from the build machine; libraries, headers and packages from the target.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
