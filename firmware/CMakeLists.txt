# pide::firmware - the header-only, allocation-free controller (C++17). Every
# header in include/pide builds for the MCU: no exceptions, RTTI, heap or host
# containers (checked by tests/firmware).
add_library(pide_firmware INTERFACE)
add_library(pide::firmware ALIAS pide_firmware)
target_include_directories(pide_firmware INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(pide_firmware INTERFACE cxx_std_17)

# pide::firmware_host - host-only companions of the firmware (tables known at
# run time, std::vector storage, exceptions): host_sim and tools.
add_library(pide_firmware_host INTERFACE)
add_library(pide::firmware_host ALIAS pide_firmware_host)
target_include_directories(pide_firmware_host INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/host/include>)
target_link_libraries(pide_firmware_host INTERFACE pide::firmware)
target_compile_features(pide_firmware_host INTERFACE cxx_std_17)
