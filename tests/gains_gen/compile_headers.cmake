# Compiles every sample_*.cpp of HEADERS_DIR (headers kept by the fuzz test,
# each included after <cerrno>, <cstdint>, <climits>, <cstddef> and
# instantiating pide::Controller with it) as C++17 and GNU C++17 with the
# firmware's warnings, run with cmake -P:
#   -DCXX=<host compiler> -DFIRMWARE_INCLUDE=<firmware/include> -DHEADERS_DIR=<dir>
cmake_minimum_required(VERSION 3.25)
file(GLOB sources "${HEADERS_DIR}/sample_*.cpp")
list(LENGTH sources count)
if(count EQUAL 0)
  message(FATAL_ERROR "no headers in ${HEADERS_DIR}: the fuzz test kept none")
endif()
foreach(source IN LISTS sources)
  foreach(mode c++17 gnu++17)
    execute_process(COMMAND "${CXX}" -std=${mode} -fsyntax-only -Wall -Wextra -Werror -Wconversion -Wshadow
                            -Wdouble-promotion -I "${FIRMWARE_INCLUDE}" -I "${HEADERS_DIR}" "${source}"
                    RESULT_VARIABLE status ERROR_VARIABLE errors)
    if(NOT status EQUAL 0)
      string(REGEX REPLACE "\\.cpp$" ".conf" config "${source}")
      file(READ "${config}" text)
      message(FATAL_ERROR "${source} does not compile as ${mode}:\n${errors}\nconfiguration:\n${text}")
    endif()
  endforeach()
endforeach()
message(STATUS "${count} kept headers compile as C++17 and GNU C++17")
