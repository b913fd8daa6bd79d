# pide_pil_image(<target> GAINS <gains target> [NAMESPACE <namespace>])
#
# In a Cortex-M4F cross build (cmake/arm-none-eabi-cortex-m4f.cmake), makes the
# executable <target> the processor-in-the-loop image of the gains of
# <gains target> (a pide_generate_gains() target): pil_main.cpp on QEMU's
# mps2-an386 board (flash 4 MiB at 0, RAM 4 MiB at 0x20000000, semihosting),
# with pide::Controller or pide::OutletController as the header's feedback says.
# <namespace> is the header's (`namespace` key); default: the one
# pide_generate_gains() read from the configuration (property PIDE_GAINS_NAMESPACE).
#
# When qemu-system-arm is found (PIDE_QEMU_SYSTEM_ARM), the target property
# PIDE_PIL_COMMAND holds the command for host_sim --pil (a generator
# expression: use it in add_test() or file(GENERATE)):
#
#     qemu-system-arm -machine mps2-an386 -nographic -monitor none -serial null
#         -semihosting-config enable=on,target=native -icount shift=7 -kernel <image>
#
# (-icount shift=7: one instruction is 128 ns of virtual time, 3.2 SysTick ticks,
# so the per-step instruction counts are exact; instruction_counter.hpp.)
include_guard(GLOBAL)
set(PIDE_PIL_DIR "${CMAKE_CURRENT_LIST_DIR}" CACHE INTERNAL "firmware/target of pide (PIL sources)")
include("${CMAKE_CURRENT_LIST_DIR}/../boards/pide_board.cmake")

function(pide_pil_image target)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "GAINS;NAMESPACE" "")
  if(ARG_UNPARSED_ARGUMENTS OR NOT ARG_GAINS)
    message(FATAL_ERROR "pide_pil_image(${target}): usage: pide_pil_image(<target> GAINS <gains target> "
                        "[NAMESPACE <namespace>]) (unexpected or missing: '${ARG_UNPARSED_ARGUMENTS}')")
  endif()
  if(NOT CMAKE_CROSSCOMPILING)
    message(FATAL_ERROR "pide_pil_image(${target}): the PIL image is a Cortex-M4F program: configure with the "
                        "cross toolchain (cmake --preset cortex-m4f, or "
                        "-DCMAKE_TOOLCHAIN_FILE=<pide>/cmake/arm-none-eabi-cortex-m4f.cmake)")
  endif()
  if(NOT TARGET ${ARG_GAINS})
    message(FATAL_ERROR "pide_pil_image(${target}): GAINS '${ARG_GAINS}' is not a target (pide_generate_gains first)")
  endif()
  get_target_property(header ${ARG_GAINS} PIDE_GAINS_HEADER)
  if(NOT header)
    message(FATAL_ERROR "pide_pil_image(${target}): GAINS '${ARG_GAINS}' is not a pide_generate_gains() target")
  endif()
  set(namespace "${ARG_NAMESPACE}")
  if(NOT namespace)
    get_target_property(namespace ${ARG_GAINS} PIDE_GAINS_NAMESPACE)
  endif()
  get_filename_component(header_name "${header}" NAME)

  add_executable(${target} "${PIDE_PIL_DIR}/pil_main.cpp")
  pide_board_image(${target} FLASH_ORIGIN 0x00000000 FLASH_LENGTH 4M RAM_ORIGIN 0x20000000 RAM_LENGTH 4M
                   STACK_BYTES 64K SEMIHOSTING)
  if(COMMAND pide_firmware_options)
    pide_firmware_options(${target})
  endif()
  target_compile_features(${target} PRIVATE cxx_std_17)
  set_target_properties(${target} PROPERTIES CXX_EXTENSIONS OFF)
  target_include_directories(${target} PRIVATE "${PIDE_PIL_DIR}")
  target_compile_definitions(${target} PRIVATE "PIDE_PIL_GAINS_HEADER=\"${header_name}\""
                                               "PIDE_PIL_NAMESPACE=${namespace}")
  target_link_libraries(${target} PRIVATE ${ARG_GAINS})

  find_program(PIDE_QEMU_SYSTEM_ARM qemu-system-arm)
  if(PIDE_QEMU_SYSTEM_ARM)
    set_target_properties(${target} PROPERTIES PIDE_PIL_COMMAND
      "${PIDE_QEMU_SYSTEM_ARM} -machine mps2-an386 -nographic -monitor none -serial null -semihosting-config enable=on,target=native -icount shift=7 -kernel $<TARGET_FILE:${target}>")
  endif()
endfunction()
