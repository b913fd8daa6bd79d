# Fails when a header of firmware/include/pide includes, directly or through
# another header, one of the host-only standard headers below, or the math
# library's (<cmath>, <math.h>: the step calls no libm function; the build's
# firmware_header_check also poisons their names, poison_libm.hpp). The
# compiler's -H lists every header a translation unit opens.
#   cmake -DCOMPILER=<c++> -DINCLUDE_DIR=<firmware/include> -P check_mcu_headers.cmake
set(forbidden vector string stdexcept iostream cmath math.h)
file(GLOB headers ${INCLUDE_DIR}/pide/*.hpp)
if(NOT headers)
  message(FATAL_ERROR "no headers found in ${INCLUDE_DIR}/pide")
endif()
set(failures "")
foreach(header IN LISTS headers)
  execute_process(
    COMMAND ${COMPILER} -std=c++17 -fno-exceptions -fno-rtti -fsyntax-only -H -I${INCLUDE_DIR} -x c++ ${header}
    RESULT_VARIABLE status ERROR_VARIABLE opened OUTPUT_QUIET)
  if(NOT status EQUAL 0)
    string(APPEND failures "${header}: does not compile with -fno-exceptions -fno-rtti\n${opened}\n")
    continue()
  endif()
  foreach(name IN LISTS forbidden)
    string(REPLACE "." "\\." name_pattern "${name}")
    if(opened MATCHES "\\.+ [^\n]*/${name_pattern}\n")
      string(APPEND failures "${header}: reaches <${name}>\n")
    endif()
  endforeach()
endforeach()
list(LENGTH headers count)
if(failures)
  message(FATAL_ERROR "${failures}")
endif()
message(STATUS "${count} firmware headers: none reaches <vector>, <string>, <stdexcept>, <iostream>, <cmath> or <math.h>")
