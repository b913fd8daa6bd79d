# A successful gains_gen run on an outlet-feedback configuration, with cmake -P:
#   -DGAINS_GEN=<exe> -DWORK_DIR=<dir> -DCONFIG=<file> -DTAPS_Y=<L_y> -DTAPS_U=<L_u> -DPERIOD=<T>
# Checks the summary line, the files written (outlet CSV set, no state tables), the
# filter CSV rows (L + 1 lines, lag l T) and the report's feedback and window fields.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
# A stale state-feedback table in the CSV folder is not an output of this run and stays.
file(MAKE_DIRECTORY "${WORK_DIR}/csv")
execute_process(COMMAND "${GAINS_GEN}" --config "${CONFIG}" --out "${WORK_DIR}/gains.hpp" --report "${WORK_DIR}/report.json"
                        --csv "${WORK_DIR}/csv"
                RESULT_VARIABLE exit_code OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "exit ${exit_code}\nstdout: ${out}\nstderr: ${err}")
if(NOT exit_code EQUAL 0)
  message(FATAL_ERROR "expected exit 0, got ${exit_code}")
endif()
math(EXPR taps "${TAPS_Y} + ${TAPS_U} - 1")
# The entries and bytes include the exponential history sums' words beyond the filters, when
# there are any; the small test plant's windows are cheaper as dot products (history_sums = auto).
if(NOT out MATCHES "outlet filters k_y ${TAPS_Y} [+] k_u ${TAPS_U} taps [(][0-9.]+ s [+] [0-9.]+ s[)], [0-9]+ table entries, ${taps} taps per step, [0-9]+ of [0-9]+ table bytes, history sums as dot products [(]no segment kept, see the report[)][)]")
  message(FATAL_ERROR "the summary does not name the filters: ${out}")
endif()
file(GLOB written RELATIVE "${WORK_DIR}/csv" "${WORK_DIR}/csv/*")
list(SORT written)
if(NOT written STREQUAL "J.csv;K.csv;KU.csv;KY.csv;P.csv;P1.csv")
  message(FATAL_ERROR "CSV files: ${written}")
endif()
foreach(pair "KY;${TAPS_Y}" "KU;${TAPS_U}")
  list(GET pair 0 name)
  list(GET pair 1 length)
  file(STRINGS "${WORK_DIR}/csv/${name}.csv" rows)
  list(LENGTH rows count)
  math(EXPR expected "${length} + 1")
  list(GET rows 0 first)
  list(GET rows 2 third)
  if(NOT first STREQUAL "lag,value" OR NOT count EQUAL expected OR NOT third MATCHES "^${PERIOD}0*[0-9]*,")
    message(FATAL_ERROR "${name}.csv: header '${first}', ${count} rows (expected ${expected}), second lag row '${third}'")
  endif()
endforeach()
file(READ "${WORK_DIR}/report.json" report)
if(NOT report MATCHES "\"feedback\": \"outlet\"" OR NOT report MATCHES "\"outlet_filter\": {\"taps\": ${TAPS_Y}," OR
   NOT report MATCHES "\"input_filter\": {\"taps\": ${TAPS_U}," OR NOT report MATCHES "\"taps_per_step\": ${taps}\n")
  message(FATAL_ERROR "report: ${report}")
endif()
file(READ "${WORK_DIR}/gains.hpp" header)
if(NOT header MATCHES "outlet_filter_count = ${TAPS_Y};" OR NOT header MATCHES "input_filter_count = ${TAPS_U};")
  message(FATAL_ERROR "the header does not declare the filters")
endif()
