# cmake -DTRACE=<trace.csv> -P pil_trace_check.cmake: the trace of a 2 s PIL run at
# T = 0.02 is whole: the PIL header and 101 rows, each with the count 1680.
file(STRINGS "${TRACE}" lines)
list(LENGTH lines count)
list(GET lines 0 header)
if(NOT header STREQUAL "t,u_norm,U,u_outlet,status,bad_samples,instructions" OR NOT count EQUAL 102)
  message(FATAL_ERROR "${TRACE}: header '${header}' and ${count} lines (expected the PIL header and 102)")
endif()
foreach(line IN LISTS lines)
  if(NOT line STREQUAL header AND NOT line MATCHES ",1680$")
    message(FATAL_ERROR "${TRACE}: row '${line}' does not end in the count 1680")
  endif()
endforeach()
