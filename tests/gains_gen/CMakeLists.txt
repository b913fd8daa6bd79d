# gains_gen tests: configuration, expressions, tables, digest, number printing,
# output files, the header writer, headers generated at build time, and the CLI.
set(data_dir "${CMAKE_CURRENT_SOURCE_DIR}/data")

pide_add_test(gains_config_test
  SOURCES test_expression.cpp test_config.cpp test_config_keys.cpp test_table.cpp test_digest.cpp
          test_number_format.cpp test_atomic_file.cpp test_table_budget.cpp test_nearest_name.cpp
  LIBS pide::gains_emit)
target_compile_definitions(gains_config_test PRIVATE PIDE_GAINS_TEST_DATA_DIR="${data_dir}"
  PIDE_GAINS_PAPER_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs" PIDE_REFERENCE_DOC="${PROJECT_SOURCE_DIR}/docs/reference.md")

# The exponential-sum fit of history coefficients, on closed forms and on paper case (i), and
# history_sums = auto's choice by the instruction model.
pide_add_test(gains_exponential_fit_test SOURCES test_exponential_fit.cpp test_history_cost.cpp
  LIBS pide::gains_pipeline pide::firmware_host)
target_compile_definitions(gains_exponential_fit_test PRIVATE PIDE_GAINS_PAPER_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")

pide_add_test(gains_header_writer_test SOURCES test_header_writer.cpp test_c_api_writer.cpp
  LIBS pide::gains_emit pide::project_version)
target_compile_definitions(gains_header_writer_test PRIVATE PIDE_GAINS_TEST_DATA_DIR="${data_dir}"
  PIDE_STATUS_HEADER="${PROJECT_SOURCE_DIR}/firmware/include/pide/status.hpp")

# Headers generated at build time through the CMake function users call.
pide_generate_gains(gains_test_small_float CONFIG data/small_float.conf HEADER_NAME small_float_gains.hpp)
pide_generate_gains(gains_test_small_double CONFIG data/small_double.conf HEADER_NAME small_double_gains.hpp C_API)
pide_firmware_options(gains_test_small_double_c)
# A namespace with a nested component named pide must compile too ('std' in any
# component is a configuration error: the header writes std:: unqualified).
pide_generate_gains(gains_test_nested_pide CONFIG data/nested_pide.conf HEADER_NAME nested_pide_gains.hpp)
add_library(gains_header_strict_check OBJECT header_strict_check.cpp)
target_link_libraries(gains_header_strict_check PRIVATE gains_test_small_float gains_test_small_double
  gains_test_nested_pide)
set_target_properties(gains_header_strict_check PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
pide_firmware_options(gains_header_strict_check)
pide_add_test(gains_generated_header_test
  SOURCES test_generated_header.cpp $<TARGET_OBJECTS:gains_header_strict_check>
  LIBS pide::gains_emit pide::project_version gains_test_small_float gains_test_small_double_c)
target_compile_definitions(gains_generated_header_test PRIVATE
  PIDE_GAINS_SMALL_FLOAT_CONFIG="${data_dir}/small_float.conf"
  PIDE_GAINS_SMALL_DOUBLE_CONFIG="${data_dir}/small_double.conf")

# gains_gen_cli(<name> <exit code> <stderr regex> <arguments...>): one run of the
# executable; after a failure no output may remain, except for usage_* cases
# (their outputs are not known when the command line is wrong).
function(gains_gen_cli name exit_code error_regex)
  list(JOIN ARGN "|" arguments)
  set(check_clean ON)
  if(name MATCHES "^usage_")
    set(check_clean OFF)
  endif()
  add_test(NAME gains_gen_cli.${name}
    COMMAND ${CMAKE_COMMAND} -DGAINS_GEN=$<TARGET_FILE:gains_gen>
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/${name} -DEXPECT_EXIT=${exit_code}
            -DEXPECT_ERROR=${error_regex} -DARGS=${arguments} -DCHECK_CLEAN=${check_clean}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_gains_gen.cmake)
endfunction()

# gains_gen_cli_summary(<name> <stdout regex> <arguments...>): a successful run
# whose summary line matches.
function(gains_gen_cli_summary name output_regex)
  list(JOIN ARGN "|" arguments)
  add_test(NAME gains_gen_cli.${name}
    COMMAND ${CMAKE_COMMAND} -DGAINS_GEN=$<TARGET_FILE:gains_gen>
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/${name} -DEXPECT_EXIT=0 -DEXPECT_ERROR=^$
            -DEXPECT_OUTPUT=${output_regex} -DARGS=${arguments} -DCHECK_CLEAN=ON
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_gains_gen.cmake)
endfunction()

# gains_gen_cli_inputs(<name> <exit code> <stderr regex> <inputs> <arguments...>):
# like gains_gen_cli, with the data files <inputs> (a ';' list) copied into the
# work directory first; they must be unchanged after the run.
function(gains_gen_cli_inputs name exit_code error_regex inputs)
  list(JOIN ARGN "|" arguments)
  list(TRANSFORM inputs PREPEND "${data_dir}/")
  list(JOIN inputs "|" input_files)
  add_test(NAME gains_gen_cli.${name}
    COMMAND ${CMAKE_COMMAND} -DGAINS_GEN=$<TARGET_FILE:gains_gen>
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/${name} -DEXPECT_EXIT=${exit_code}
            -DEXPECT_ERROR=${error_regex} -DARGS=${arguments} -DCHECK_CLEAN=ON -DINPUTS=${input_files}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_gains_gen.cmake)
endfunction()

set(outputs --out @W@/gains.hpp --report @W@/report.json --csv @W@/csv)
gains_gen_cli(ok 0 "^$" --config ${data_dir}/cli_ok.conf ${outputs})
# The summary counts the header's table entries (j1 11 + g1 21 + j0 11 and the
# corrections; history_sums = auto finds the dot products cheaper on windows this
# short) and the controller's taps per step (10 spatial + 21 outlet + 10 input lags).
gains_gen_cli_summary(summary
  "^gains_gen: wrote .*gains.hpp [(]grid 40, relative error estimate [0-9.e-]+, [0-9]+ table entries, 41 taps per step, [0-9]+ of 262144 table bytes, history sums as dot products [(]no segment kept, see the report[)][)]"
  --config ${data_dir}/cli_ok.conf ${outputs})
gains_gen_cli(usage_no_arguments 2 "missing --config FILE")
add_test(NAME gains_gen_cli.version COMMAND gains_gen --version)
set_tests_properties(gains_gen_cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^gains_gen ${PROJECT_VERSION}\n$")
# The C interface: both files or none, a usable prefix, distinct outputs; no output left after a refusal.
gains_gen_cli(usage_c_header_alone 2 "--c-header needs --c-source FILE"
  --config ${data_dir}/cli_ok.conf --out @W@/gains.hpp --c-header @W@/plant.h)
gains_gen_cli(c_prefix_trailing_underscore 2 "option '--c-prefix': value 'plant_': it must not end in '_'"
  --config ${data_dir}/cli_ok.conf ${outputs} --c-header @W@/plant.h --c-source @W@/plant.cpp --c-prefix plant_)
gains_gen_cli(c_header_is_out 2 "option '--c-header': output '.*out.hpp' is also the output of option '--out'"
  --config ${data_dir}/cli_ok.conf --out @W@/out.hpp --c-header @W@/out.hpp --c-source @W@/plant.cpp)
gains_gen_cli(usage_missing_out 2 "missing --out HEADER" --config ${data_dir}/cli_ok.conf)
gains_gen_cli(usage_repair_with_config 2 "--repair takes the outputs only, not --config"
  --repair --config ${data_dir}/cli_ok.conf --out @W@/gains.hpp)
add_test(NAME gains_gen_cli.repair_nothing COMMAND gains_gen --repair --out ${CMAKE_CURRENT_BINARY_DIR}/cli/repair/gains.hpp)
set_tests_properties(gains_gen_cli.repair_nothing PROPERTIES PASS_REGULAR_EXPRESSION "^gains_gen: nothing to repair for .*gains.hpp\n$")
gains_gen_cli(usage_unknown_option 2 "unknown option '--grid'" --config ${data_dir}/cli_ok.conf --grid 3 ${outputs})
gains_gen_cli(usage_option_suggestion 2 "unknown option '--confg' \\(did you mean '--config'\\?\\)"
  --confg ${data_dir}/cli_ok.conf ${outputs})
gains_gen_cli(usage_option_without_value 2 "option '--out' needs a value" --config ${data_dir}/cli_ok.conf --out)
gains_gen_cli(missing_config_file 2 "no_such.conf: cannot read" --config ${data_dir}/no_such.conf ${outputs})
gains_gen_cli(missing_key 2 "missing_key.conf: key 'D2': missing"
  --config ${data_dir}/missing_key.conf ${outputs})
gains_gen_cli(syntax_error 2 "syntax_error.conf:2: key 'f': value 'exp\\(x \\+ y\\^2': column 12: expected '\\)'"
  --config ${data_dir}/syntax_error.conf ${outputs})
gains_gen_cli(unreachable_tolerance 3
  "unreachable.conf:8: key 'tolerance': value '1e-13': numerical failure: the automatic grid cannot reach relative error 1e-13 within max_grid = 80 \\(estimate [0-9.e-]+ at grid 80. max_grid on line 9\\)"
  --config ${data_dir}/unreachable.conf ${outputs})
# Kernels that are not finite: the message names the key of c or f (file, line, value).
gains_gen_cli(non_finite_kernel 3
  "non_finite.conf:3: key 'f': value 'exp\\(700 \\* y\\)': numerical failure: table j1\\[0\\] is not finite .*[|]f[|] reaches 1.01[0-9]*e[+]304 at x = 0, y = 1"
  --config ${data_dir}/non_finite.conf ${outputs})
# f not finite at a solver node that the validation's 257 x 257 samples miss: a configuration error.
gains_gen_cli(non_finite_sample 2
  "pole_on_node.conf:3: key 'f': value '1/\\(x - 0.001953125\\)': f is not finite at x = 0.001953125, y = 0.001953125 \\(value inf\\), a sample point of the kernel solver"
  --config ${data_dir}/pole_on_node.conf ${outputs})
gains_gen_cli(pole_between_nodes 3
  "pole_between_nodes.conf:3: key 'f': value '1/\\(x - 0.3\\)': numerical failure: the kernels are not finite .*[|]f[|] reaches 18014398509481984 at x = 0.3"
  --config ${data_dir}/pole_between_nodes.conf ${outputs})
# A delay within 1e-9 periods of 0: the history would have no lag (a header
# that pide::Controller rejects); a configuration error, no output left.
gains_gen_cli(no_input_lag 2
  "no_input_lag.conf:4: key 'D1': value '1e-13': D1 = 1e-12 periods is within pide::layout's whole-number tolerance \\(1e-9\\) of 0: the controller's input history would have no lag"
  --config ${data_dir}/no_input_lag.conf ${outputs})
gains_gen_cli(no_outlet_lag 2
  "no_outlet_lag.conf:5: key 'D2': value '1e-13': D2 = 1e-12 periods .* the controller's outlet history would have no lag"
  --config ${data_dir}/no_outlet_lag.conf ${outputs})
# Table budget: refused before the solve, with no output left; the exact size passes.
gains_gen_cli(over_budget 2
  "over_budget.conf:5: key 'period': value '1e-6': the gain tables would take 28080012 bytes .* more than the default max_table_bytes = 262144. .*sensors = 101 \\(line 8\\), D1 = 1 \\(line 6\\), D2 = 2 \\(line 7\\)"
  --config ${data_dir}/over_budget.conf ${outputs})
gains_gen_cli(budget_one_byte_short 2
  "budget_short.conf:6: key 'period': value '0.1': the gain tables would take 300 bytes .*more than max_table_bytes = 299 \\(line 9\\)"
  --config ${data_dir}/budget_short.conf ${outputs})
gains_gen_cli(budget_exact 0 "^$" --config ${data_dir}/budget_exact.conf ${outputs})
# The header is written first, then the report fails: the header must be removed again.
gains_gen_cli(unwritable_output 2 "cannot write '.*blocker/report.json'"
  --config ${data_dir}/cli_ok.conf --out @W@/gains.hpp --report @W@/blocker/report.json)

# Outputs that are inputs, or each other: refused (exit 2) before anything is
# read or removed, so the inputs survive a configuration error and a success.
gains_gen_cli_inputs(out_is_config_with_error 2
  "option '--out': output '.*missing_key.conf' is the configuration"
  missing_key.conf --config @W@/missing_key.conf --out @W@/missing_key.conf)
gains_gen_cli_inputs(out_is_config 2 "option '--out': output '.*cli_ok.conf' is the configuration"
  cli_ok.conf --config @W@/cli_ok.conf --out @W@/cli_ok.conf)
gains_gen_cli_inputs(out_is_config_other_spelling 2 "option '--out': output '.*/sub/../cli_ok.conf' is the configuration"
  cli_ok.conf --config @W@/cli_ok.conf --out @W@/sub/../cli_ok.conf)
gains_gen_cli_inputs(report_is_table 2
  "option '--report': output '.*c_table.csv' is a table file the configuration names"
  "table_error.conf;c_table.csv;f_table.csv" --config @W@/table_error.conf --out @W@/out.hpp --report @W@/c_table.csv)
gains_gen_cli_inputs(csv_holds_config 2 "option '--csv': output '.*J1.csv' is the configuration"
  J1.csv --config @W@/J1.csv --out @W@/out.hpp --csv @W@)
gains_gen_cli_inputs(report_in_csv 2
  "option '--csv': output '.*csv/J1.csv' is also the output of option '--report' \\('.*csv/J1.csv'\\)"
  cli_ok.conf --config @W@/cli_ok.conf --out @W@/out.hpp --report @W@/csv/J1.csv --csv @W@/csv)
gains_gen_cli_inputs(report_is_out 2 "option '--report': output '.*out.hpp' is also the output of option '--out'"
  cli_ok.conf --config @W@/cli_ok.conf --out @W@/out.hpp --report @W@/./out.hpp)
# A directory given as the configuration: named as such (it used to read as an empty file).
gains_gen_cli(config_is_directory 2 "data: cannot read '.*data': it is a directory, not a file"
  --config ${data_dir} ${outputs})

# Inputs and outputs that are not regular files, namespace names, fixed grids
# from the minimum, settings at the header's scalar, and messages; the command
# runs in-process (pide::gains_cli).
pide_add_test(gains_gen_reliability_test PREFIX "gains_gen: "
  SOURCES test_cli_inputs.cpp test_output_sets.cpp test_namespace_names.cpp test_fixed_grid.cpp test_scalar_range.cpp test_messages.cpp
          test_options.cpp
  LIBS pide::gains_cli)

# Every accepted namespace gives a header that compiles (C++17 and GNU C++17,
# after <cerrno>, <cstdint>, <climits>, <cstddef>), with the host compiler.
if(PIDE_COMPILE_CHECKS)
add_executable(gains_namespace_filter namespace_filter.cpp)
target_link_libraries(gains_namespace_filter PRIVATE pide::gains_config)
pide_host_options(gains_namespace_filter)
add_test(NAME gains_gen_namespace_compile
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DGAINS_GEN=$<TARGET_FILE:gains_gen>
          -DFILTER=$<TARGET_FILE:gains_namespace_filter> -DFIRMWARE_INCLUDE=${PROJECT_SOURCE_DIR}/firmware/include
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/namespace_compile -P ${CMAKE_CURRENT_SOURCE_DIR}/check_namespaces.cmake)
endif()

# A deterministic mutation run of the parsers and of the whole command
# (in-process); it keeps a few accepted headers, which gains_gen_fuzz_compile
# compiles with the host compiler (C++17 and GNU C++17, pide::Controller).
add_executable(gains_gen_fuzz_test test_fuzz.cpp)
target_link_libraries(gains_gen_fuzz_test PRIVATE pide_doctest_main pide::gains_cli)
pide_host_options(gains_gen_fuzz_test)
target_compile_definitions(gains_gen_fuzz_test PRIVATE PIDE_FUZZ_TEST_DATA_DIR="${data_dir}"
  PIDE_FUZZ_PAPER_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs" PIDE_FUZZ_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/fuzz")
add_test(NAME gains_gen_fuzz COMMAND gains_gen_fuzz_test)
set_tests_properties(gains_gen_fuzz PROPERTIES FIXTURES_SETUP gains_gen_fuzz_headers TIMEOUT 300)
if(PIDE_COMPILE_CHECKS)
add_test(NAME gains_gen_fuzz_compile
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DFIRMWARE_INCLUDE=${PROJECT_SOURCE_DIR}/firmware/include
          -DHEADERS_DIR=${CMAKE_CURRENT_BINARY_DIR}/fuzz/headers -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_headers.cmake)
set_tests_properties(gains_gen_fuzz_compile PROPERTIES FIXTURES_REQUIRED gains_gen_fuzz_headers)
set_property(TEST gains_gen_namespace_compile gains_gen_fuzz_compile APPEND PROPERTY LABELS compile)
endif()

# gains_gen killed (SIGKILL) at every step of its output stage, and its repair killed at
# every step, the sets checked file by file; SIGINT and SIGTERM at every step
# (tests/support/kill_points.hpp). gains_gen_kill_compile compiles the sets it kept.
pide_add_test(gains_gen_kill_test PREFIX "gains_gen: " SOURCES test_kill.cpp
  PROPERTIES FIXTURES_SETUP gains_gen_kill_sets TIMEOUT 300)
target_include_directories(gains_gen_kill_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(gains_gen_kill_test PRIVATE PIDE_KILL_GAINS_GEN="$<TARGET_FILE:gains_gen>"
  PIDE_KILL_SETS_DIR="${CMAKE_CURRENT_BINARY_DIR}/kill_sets")
add_dependencies(gains_gen_kill_test gains_gen)
if(PIDE_COMPILE_CHECKS)
add_test(NAME gains_gen_kill_compile
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DFIRMWARE_INCLUDE=${PROJECT_SOURCE_DIR}/firmware/include
          -DKILL_SETS_DIR=${CMAKE_CURRENT_BINARY_DIR}/kill_sets -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_kill_sets.cmake)
set_tests_properties(gains_gen_kill_compile PROPERTIES FIXTURES_REQUIRED gains_gen_kill_sets LABELS compile)
endif()

# Output feedback (feedback = outlet): configuration keys and periods, the generation
# (filters, CSV, report, budget) of the paper's case (i) at T = 0.01, and the command line.
pide_add_test(gains_outlet_test SOURCES test_outlet_config.cpp test_outlet_generation.cpp LIBS pide::gains_emit)
target_compile_definitions(gains_outlet_test PRIVATE
  PIDE_OUTLET_CASE_I_CONFIG="${PROJECT_SOURCE_DIR}/tests/firmware/data/outlet_case_i.conf")
add_test(NAME gains_gen_cli.outlet_ok
  COMMAND ${CMAKE_COMMAND} -DGAINS_GEN=$<TARGET_FILE:gains_gen> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli/outlet_ok
          -DCONFIG=${data_dir}/outlet/small.conf -DTAPS_Y=27 -DTAPS_U=52 -DPERIOD=0.05
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_outlet_cli.cmake)
gains_gen_cli(outlet_sensors 2
  "with_sensors.conf:7: key 'sensors': value '11': feedback = outlet \\(line 6\\) measures the outlet"
  --config ${data_dir}/outlet/with_sensors.conf ${outputs})
gains_gen_cli(outlet_period 2
  "off_grid_period.conf:5: key 'period': value '0.003': .* not whole numbers.*the nearest usable periods are 0.003003003003003003 \\(1/333\\) and 0.0029940119760479044 \\(1/334\\)"
  --config ${data_dir}/outlet/off_grid_period.conf ${outputs})
gains_gen_cli(outlet_budget 2
  "small_budget.conf:6: key 'period': value '0.05': the outlet filters would take at least 316 bytes \\(k_y 27 and k_u 52 taps of float"
  --config ${data_dir}/outlet/small_budget.conf ${outputs})
