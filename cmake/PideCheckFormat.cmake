# cmake -DCLANG_FORMAT=<exe> -DSOURCE_DIR=<repo> -P PideCheckFormat.cmake
#
# Fails when a C or C++ source of the repository differs from what
# clang-format makes of it with the repository's .clang-format. The layout
# rules are those of clang-format 14 (Debian 12); another major version may
# lay some lines out differently, so it is refused with a message instead of
# reporting those lines. Apply the layout with
#     clang-format -i $(git ls-files '*.hpp' '*.cpp' '*.h' '*.c' 'cmake/*.hpp.in')
cmake_minimum_required(VERSION 3.25)
foreach(var CLANG_FORMAT SOURCE_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "PideCheckFormat.cmake: -D${var}=... is required")
  endif()
endforeach()

execute_process(COMMAND "${CLANG_FORMAT}" --version OUTPUT_VARIABLE version_text RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT version_text MATCHES "version 14\\.")
  message(FATAL_ERROR "${CLANG_FORMAT} is not clang-format 14 (it says: ${version_text}); "
                      "the layout is checked with clang-format 14")
endif()

set(sources)
foreach(part bench firmware gains_gen host_sim tests)
  file(GLOB_RECURSE found LIST_DIRECTORIES false
       "${SOURCE_DIR}/${part}/*.hpp" "${SOURCE_DIR}/${part}/*.cpp" "${SOURCE_DIR}/${part}/*.h"
       "${SOURCE_DIR}/${part}/*.c")
  list(APPEND sources ${found})
endforeach()
file(GLOB templates "${SOURCE_DIR}/cmake/*.hpp.in")
list(APPEND sources ${templates})
list(LENGTH sources count)
if(count EQUAL 0)
  message(FATAL_ERROR "no C or C++ source found below ${SOURCE_DIR}")
endif()

execute_process(COMMAND "${CLANG_FORMAT}" --dry-run -Werror --style=file ${sources}
                WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE rc ERROR_VARIABLE diagnostics)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${diagnostics}\nThe files above are not laid out as .clang-format says (clang-format -i FILE).")
endif()
message(STATUS "${count} sources laid out as .clang-format says")
