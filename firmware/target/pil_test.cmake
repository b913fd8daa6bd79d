# ctest driver of one PIL test (cmake -P): the host run and the PIL run of one
# configuration (host_sim, -DHOST_SIM), then pil_compare (-DCOMPARE) on the two
# traces, then the constant-time check of the PIL trace: every step from
# -DCONSTANT_FROM on takes the same instruction count (pil_counts.cmake).
# -DCONFIG the configuration, -DCOMMAND the --pil command, -DOUT a scratch
# folder, -DT_END the run length.
foreach(var HOST_SIM CONFIG COMMAND COMPARE OUT T_END CONSTANT_FROM)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "pil_test.cmake: -D${var}=... is required")
  endif()
endforeach()
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${HOST_SIM}" --config "${CONFIG}" --scenario compensated --t-end ${T_END} --out "${OUT}/host"
                RESULT_VARIABLE host_result OUTPUT_QUIET)
if(NOT host_result EQUAL 0)
  message(FATAL_ERROR "FAIL: the host run of ${CONFIG} exited with ${host_result}")
endif()
string(TIMESTAMP start "%s")
execute_process(COMMAND "${HOST_SIM}" --config "${CONFIG}" --scenario compensated --t-end ${T_END} --out "${OUT}/pil"
                        --pil "${COMMAND}"
                RESULT_VARIABLE pil_result OUTPUT_VARIABLE pil_output)
string(TIMESTAMP end "%s")
math(EXPR seconds "${end} - ${start}")
message("${pil_output}pil_wall_s = ${seconds} (whole seconds)")
if(NOT pil_result EQUAL 0)
  message(FATAL_ERROR "FAIL: the PIL run of ${CONFIG} exited with ${pil_result}")
endif()
execute_process(COMMAND "${COMPARE}" "${OUT}/host/trace.csv" "${OUT}/pil/trace.csv" RESULT_VARIABLE compare_result)
if(NOT compare_result EQUAL 0)
  message(FATAL_ERROR "FAIL: the PIL run does not match the host run (pil_compare exit ${compare_result})")
endif()
include("${CMAKE_CURRENT_LIST_DIR}/pil_counts.cmake")
pil_require_constant_counts("${OUT}/pil/trace.csv" ${CONSTANT_FROM})
