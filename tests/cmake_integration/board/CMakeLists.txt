# docs/porting.md's project of your own, as written there: an STM32F407 image
# from the installed board template and example (find_package(pide) and
# nothing else), cross-built with the installed Cortex-M4F toolchain file.
#   -DCMAKE_TOOLCHAIN_FILE=<prefix>/lib/cmake/pide/arm-none-eabi-cortex-m4f.cmake
#   -DCMAKE_PREFIX_PATH=<prefix> -DPLANT_CONFIG=<plant.conf> -DPLANT_NAMESPACE=<its namespace>
cmake_minimum_required(VERSION 3.25)
project(my_board LANGUAGES C CXX)
find_package(pide 0.2 REQUIRED COMPONENTS firmware tools)

pide_generate_gains(my_plant_gains CONFIG "${PLANT_CONFIG}" HEADER_NAME pide_example_gains.hpp)
set(example "${PIDE_BOARD_DIR}/stm32f407")
add_executable(controller ${example}/main.cpp ${example}/board_io.cpp ${example}/device_vectors.cpp)
target_include_directories(controller PRIVATE ${example})
target_compile_definitions(controller PRIVATE PIDE_EXAMPLE_NAMESPACE=${PLANT_NAMESPACE})
pide_board_image(controller FLASH_ORIGIN 0x08000000 FLASH_LENGTH 1M
                            RAM_ORIGIN 0x20000000 RAM_LENGTH 128K STACK_BYTES 8K)
target_compile_features(controller PRIVATE cxx_std_17)
target_link_libraries(controller PRIVATE pide::my_plant_gains)
pide_board_image_test(controller_image controller VECTOR_ENTRIES 98)
