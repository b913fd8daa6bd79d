# STM32F407 example of docs/porting.md (FLASH 0x08000000 1 MiB, SRAM1+SRAM2
# 0x20000000 128 KiB), with the paper's case (i) gains of firmware/target.
# Linked in the cortex-m4f build and checked by check_image.cmake; never run.
add_executable(stm32f407_controller main.cpp board_io.cpp device_vectors.cpp)
pide_board_image(stm32f407_controller FLASH_ORIGIN 0x08000000 FLASH_LENGTH 1M
                                      RAM_ORIGIN 0x20000000 RAM_LENGTH 128K STACK_BYTES 8K)
pide_firmware_options(stm32f407_controller)
target_compile_features(stm32f407_controller PRIVATE cxx_std_17)
set_target_properties(stm32f407_controller PROPERTIES CXX_EXTENSIONS OFF)
target_compile_definitions(stm32f407_controller PRIVATE PIDE_EXAMPLE_NAMESPACE=${example_namespace})
target_link_libraries(stm32f407_controller PRIVATE pide::firmware pide::pide_example_case_i)
target_link_options(stm32f407_controller PRIVATE ${no_operator_new})
add_custom_command(TARGET stm32f407_controller POST_BUILD
  COMMAND ${CMAKE_COMMAND} -DELF=$<TARGET_FILE:stm32f407_controller> -DNM=${PIDE_ARM_NM} -DSIZE=${PIDE_ARM_SIZE}
          -P ${PROJECT_SOURCE_DIR}/firmware/target/size_report.cmake
  VERBATIM)

pide_board_image_test(firmware_board_stm32f407_image stm32f407_controller VECTOR_ENTRIES 98)
