# Firmware tests (host): the controller against an independent long-double
# evaluation of the law, quadrature orders, faults, heap use, and the
# compile-time checks of a gains header.
pide_add_test(firmware_tests
  SOURCES test_main.cpp test_law_reference.cpp
  LIBS pide::firmware)
pide_firmware_options(firmware_tests)
target_include_directories(firmware_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
