# ctest driver (cmake -P): the target's instruction counts do not depend on the
# data. A PIL run of -DCONFIG with other initial data and NaN faults on ten
# sensors for 50 steps (-DHOST_SIM, -DCOMMAND, -DOUT) must give, step by step,
# the counts of the clean run's trace -DREFERENCE (the instructions column).
foreach(var HOST_SIM CONFIG COMMAND OUT REFERENCE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "pil_counts_test.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${HOST_SIM}" --config "${CONFIG}" --scenario compensated --out "${OUT}" --u0 "x*(1-x)"
                        --faults "nan:sensors=0-9,t=5,steps=50" --pil "${COMMAND}"
                RESULT_VARIABLE result OUTPUT_VARIABLE output)
if(NOT result EQUAL 0 OR NOT output MATCHES "flagged_steps = 50\n")
  message(FATAL_ERROR "FAIL: the faulted PIL run exited with ${result} or did not flag 50 steps:\n${output}")
endif()
include("${CMAKE_CURRENT_LIST_DIR}/pil_counts.cmake")
pil_trace_counts("${REFERENCE}" clean)
pil_trace_counts("${OUT}/trace.csv" faulted)
list(LENGTH clean steps)
if(NOT clean STREQUAL faulted)
  message(FATAL_ERROR "FAIL: the instruction counts differ between the clean and the faulted run")
endif()
list(REMOVE_DUPLICATES clean)
message("pil_counts_identical_steps = ${steps}\npil_distinct_counts = ${clean}")
