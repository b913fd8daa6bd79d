# Header-only, allocation-free controller (C++17).
add_library(pide_firmware INTERFACE)
add_library(pide::firmware ALIAS pide_firmware)
target_include_directories(pide_firmware INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_compile_features(pide_firmware INTERFACE cxx_std_17)
