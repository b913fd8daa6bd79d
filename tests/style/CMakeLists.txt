# The source layout of the whole repository (.clang-format), checked once, in
# the host build (label compile: the sanitizer run leaves it out).
find_program(PIDE_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(NOT PIDE_COMPILE_CHECKS)
  return()
elseif(PIDE_CLANG_FORMAT)
  add_test(NAME style.clang_format
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${PIDE_CLANG_FORMAT} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                   -P ${PROJECT_SOURCE_DIR}/cmake/PideCheckFormat.cmake)
  set_tests_properties(style.clang_format PROPERTIES LABELS compile)
else()
  message(STATUS "clang-format not found: the layout check (style.clang_format) is not registered")
endif()
