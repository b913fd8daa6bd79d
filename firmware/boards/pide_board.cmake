# pide_board_image(<target>
#                  FLASH_ORIGIN <address> FLASH_LENGTH <bytes>
#                  RAM_ORIGIN <address> RAM_LENGTH <bytes>
#                  [STACK_BYTES <bytes>] [SEMIHOSTING])
#
# Makes the executable <target> a Cortex-M image built from the board-neutral
# start-up and linker script of this folder (cortex_m_startup.c, cortex_m.ld):
# adds the start-up source and pide_board.h's folder, links with
# -nostartfiles -T cortex_m.ld, gives the memory map to the linker as
# --defsym symbols (PIDE_FLASH_ORIGIN, PIDE_FLASH_LENGTH, PIDE_RAM_ORIGIN,
# PIDE_RAM_LENGTH, PIDE_STACK_BYTES), writes <target>.map beside the image and
# prints its size after the link. Numbers are as ld reads them: 0x08000000,
# 131072, 128K, 1M.
#
# The system-call layer of newlib:
#   default       --specs=nosys.specs: stubs, no debugger or host needed (a board)
#   SEMIHOSTING   --specs=rdimon.specs and semihosting.c (stdio, exit status and
#                 fault report through bkpt 0xab): runs under QEMU or a debugger
#
# The caller's project must have enabled C (the start-up is a C file), and the
# toolchain gives the core flags (cmake/arm-none-eabi-cortex-m4f.cmake).
#
# pide_board_image_test(<test> <target> [VECTOR_ENTRIES <n>])
#
# Registers the ctest <test>, which checks the linked image of <target>
# without running it (check_image.cmake): vector table at the flash origin
# (with <n> entries when given), initial SP at the end of RAM, reset handler
# in flash, and no semihosting (no bkpt instruction, no librdimon symbol).
include_guard(GLOBAL)

set(PIDE_BOARD_DIR "${CMAKE_CURRENT_LIST_DIR}" CACHE INTERNAL "firmware/boards of pide")

# Each image names its own specs; a second --specs=rdimon.specs breaks the link.
if(CMAKE_EXE_LINKER_FLAGS MATCHES "(rdimon|nosys)\\.specs|-nostartfiles")
  message(FATAL_ERROR "CMAKE_EXE_LINKER_FLAGS ('${CMAKE_EXE_LINKER_FLAGS}') name start files or a "
                      "system-call layer (-nostartfiles, rdimon/nosys specs); pide_board_image() adds them per "
                      "image. If this build tree was configured with an older toolchain file, configure it "
                      "again with cmake --fresh.")
endif()

function(pide_board_image target)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "SEMIHOSTING"
                        "FLASH_ORIGIN;FLASH_LENGTH;RAM_ORIGIN;RAM_LENGTH;STACK_BYTES" "")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "pide_board_image(${target}): unexpected arguments '${ARG_UNPARSED_ARGUMENTS}'")
  endif()
  if(NOT TARGET ${target})
    message(FATAL_ERROR "pide_board_image(${target}): no such target (add_executable first)")
  endif()
  if(NOT CMAKE_C_COMPILER_LOADED)
    message(FATAL_ERROR "pide_board_image(${target}): the start-up is C: enable_language(C) or project(... C CXX)")
  endif()
  set(symbols "")
  set(memory "")
  foreach(key IN ITEMS FLASH_ORIGIN FLASH_LENGTH RAM_ORIGIN RAM_LENGTH STACK_BYTES)
    set(value "${ARG_${key}}")
    if(value STREQUAL "")
      if(key STREQUAL "STACK_BYTES")
        continue()
      endif()
      message(FATAL_ERROR "pide_board_image(${target}): ${key} <number> is required")
    endif()
    if(NOT value MATCHES "^(0[xX][0-9a-fA-F]+|[0-9]+[KM]?)$")
      message(FATAL_ERROR "pide_board_image(${target}): ${key} '${value}' is not a number "
                          "(0x hex, decimal, or decimal with K or M)")
    endif()
    list(APPEND symbols "LINKER:--defsym=PIDE_${key}=${value}")
    list(APPEND memory "${key}=${value}")
  endforeach()
  set_target_properties(${target} PROPERTIES PIDE_BOARD_MEMORY "${memory}")

  set(script "${PIDE_BOARD_DIR}/cortex_m.ld")
  target_sources(${target} PRIVATE "${PIDE_BOARD_DIR}/cortex_m_startup.c")
  target_include_directories(${target} PRIVATE "${PIDE_BOARD_DIR}")
  if(ARG_SEMIHOSTING)
    target_sources(${target} PRIVATE "${PIDE_BOARD_DIR}/semihosting.c")
    set(specs --specs=rdimon.specs)
  else()
    set(specs --specs=nosys.specs)
  endif()
  target_link_options(${target} PRIVATE -nostartfiles ${specs} "-T${script}" ${symbols}
                      "LINKER:-Map=$<TARGET_FILE_DIR:${target}>/${target}.map")
  set_property(TARGET ${target} APPEND PROPERTY LINK_DEPENDS "${script}")

  find_program(PIDE_ARM_SIZE NAMES ${PIDE_CROSS_PREFIX}size arm-none-eabi-size)
  if(PIDE_ARM_SIZE)
    add_custom_command(TARGET ${target} POST_BUILD COMMAND ${PIDE_ARM_SIZE} $<TARGET_FILE:${target}> VERBATIM)
  endif()
endfunction()

function(pide_board_image_test test target)
  cmake_parse_arguments(PARSE_ARGV 2 ARG "" "VECTOR_ENTRIES" "")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "pide_board_image_test(${test}): unexpected arguments '${ARG_UNPARSED_ARGUMENTS}'")
  endif()
  get_target_property(memory ${target} PIDE_BOARD_MEMORY)
  if(NOT memory)
    message(FATAL_ERROR "pide_board_image_test(${test}): ${target} is not a pide_board_image()")
  endif()
  list(TRANSFORM memory PREPEND "-D")
  if(ARG_VECTOR_ENTRIES)
    list(APPEND memory "-DVECTOR_ENTRIES=${ARG_VECTOR_ENTRIES}")
  endif()
  find_program(PIDE_ARM_OBJDUMP NAMES ${PIDE_CROSS_PREFIX}objdump arm-none-eabi-objdump REQUIRED)
  find_program(PIDE_ARM_NM NAMES ${PIDE_CROSS_PREFIX}nm arm-none-eabi-nm REQUIRED)
  add_test(NAME ${test}
           COMMAND ${CMAKE_COMMAND} -DELF=$<TARGET_FILE:${target}> -DOBJDUMP=${PIDE_ARM_OBJDUMP} -DNM=${PIDE_ARM_NM}
                   ${memory} -P "${PIDE_BOARD_DIR}/check_image.cmake")
  set_tests_properties(${test} PROPERTIES TIMEOUT 60)
endfunction()
