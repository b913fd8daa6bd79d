# examples/ctypes/step_controller.py on the shared C interface against the C++
# controller (ctypes_reference.cpp), run with cmake -P:
#   -DPYTHON=<python3 or empty> -DEXAMPLE=<step_controller.py> -DLIBRARY=<lib...so> -DHEADER=<prefix.h>
#   -DREFERENCE=<ctypes_reference>
# Both print the same lines; without python3 the test prints "skipped".
cmake_minimum_required(VERSION 3.25)
if(NOT PYTHON)
  message("ctypes example: no python3, skipped")
  return()
endif()
execute_process(COMMAND "${PYTHON}" "${EXAMPLE}" "${LIBRARY}" "${HEADER}" 200
                RESULT_VARIABLE python_exit OUTPUT_VARIABLE python_out ERROR_VARIABLE python_err)
execute_process(COMMAND "${REFERENCE}" 200 RESULT_VARIABLE reference_exit OUTPUT_VARIABLE reference_out)
if(NOT python_exit EQUAL 0 OR NOT reference_exit EQUAL 0)
  message(FATAL_ERROR "the example exited ${python_exit}, the reference ${reference_exit}:\n${python_err}")
endif()
if(NOT python_out STREQUAL reference_out OR NOT python_out MATCHES "flags 0 taps [1-9]")
  message(FATAL_ERROR "Python through ctypes printed\n${python_out}\nthe C++ controller\n${reference_out}")
endif()
message(STATUS "ctypes example: 200 steps from Python, the same inputs as the C++ controller")
