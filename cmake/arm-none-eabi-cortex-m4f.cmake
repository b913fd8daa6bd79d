# Cross toolchain for a Cortex-M4F (ARMv7E-M, single-precision FPU, hard-float
# calling convention) with Debian's arm-none-eabi GCC and newlib-nano.
#
#   cmake --preset cortex-m4f          (or -DCMAKE_TOOLCHAIN_FILE=<this file>)
#
# Only the compiler is needed here. What a program links against besides
# newlib-nano (startup code, memory map, the system-call layer: nosys.specs on
# a board, rdimon.specs for runs under a semihosting host such as QEMU) is
# chosen per program: see firmware/boards/pide_board.cmake and docs/porting.md.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR cortex-m4)

set(PIDE_CROSS_PREFIX "arm-none-eabi-" CACHE STRING "Prefix of the cross compiler and binutils")
set(CMAKE_C_COMPILER "${PIDE_CROSS_PREFIX}gcc")
set(CMAKE_CXX_COMPILER "${PIDE_CROSS_PREFIX}g++")

# A linked probe would need a startup file and a memory map, so the compiler
# checks stop at a static library.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Core selection goes into the compile flags, which CMake also hands to the
# link step: that is how the hard-float multilib of newlib is picked.
string(JOIN " " _pide_core_flags
  -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard
  -ffunction-sections -fdata-sections)
set(CMAKE_C_FLAGS_INIT "${_pide_core_flags}")
set(CMAKE_CXX_FLAGS_INIT "${_pide_core_flags} -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-Wl,--gc-sections --specs=nano.specs")
foreach(_pide_lang IN ITEMS C CXX)
  set(CMAKE_EXECUTABLE_SUFFIX_${_pide_lang} .elf)
endforeach()

# Libraries and headers come from the cross sysroot, programs from the host.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
foreach(_pide_kind IN ITEMS LIBRARY INCLUDE PACKAGE)
  set(CMAKE_FIND_ROOT_PATH_MODE_${_pide_kind} ONLY)
endforeach()
