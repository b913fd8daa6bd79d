# Cortex-M4F examples (cross build only). Images for QEMU's mps2-an386 board,
# run under QEMU with semihosting:
#
#   example_case_i          pide::Controller<case (i) gains, float> against the
#                           host's double outputs, every step (exit 3 on mismatch)
#   example_case_i_forced_fail  the same with one expected value perturbed (must fail)
#   example_outlet_case_i   pide::OutletController<case (i) outlet gains at T = 0.001, float>
#                           against the host's double outputs, every step, and its RAM bound
#   example_outlet_case_i_forced_fail  the same with one expected value off by 1e-3 of it (must fail)
#   example_case_i_direct, example_outlet_case_i_direct  the same two with
#                           history_sums = direct (the dot products) against the same outputs
#   example_c_api           the same controller through its C interface (pide_case_i.h), from C11
#   c_api_state, c_api_outlet  tests/firmware/c_api_program.c: the C interface of case (i) and of an
#                           outlet plant, two instances, bit for bit against the C++ controllers
#   bench_instructions, bench_instructions_direct  exact instructions of every step with
#                           -icount shift=7 (the examples' gains; the direct ones)
#   bench_exponential       the same for the exponential-sum history sums against the direct FIR
#   exponential_kernels_check  the assembly mode kernels against the portable mode steps, bit for bit
#   jump_copy_check         the sensor row's jump-corrected copy (its assembly pairs) at every ring head
#   *_unoptimized           jump_copy_check, exponential_kernels_check and size_probe at -O0: the
#                           inline assembly's operands fit the registers of an unoptimised build too
#   size_probe, size_probe_direct  the controller alone (no stdio), for the size report
#   uses_new                must not link (global operator new is wrapped away)
#   pide_pil_case_i_pil, pide_pil_case_i_outlet_pil   processor-in-the-loop images (pil_main.cpp,
#                           pide_pil.cmake) of pil_configs/case_i*.conf, T = 0.01, driven by
#                           host_sim --pil in the firmware_target_pil_* tests
#   pide_paper_case_i_pil, pide_paper_case_i_outlet_pil   the same for the paper's T = 0.001
#                           configurations (docs/results.md section 9; tested over 3.1 s)
#
# and the board example of docs/porting.md, linked and checked, never run:
#
#   stm32f407_controller    SysTick at the control period calls step() (../boards/stm32f407)
#
# All are instances of the board-neutral start-up and linker script
# (../boards, pide_board_image()). QEMU is needed only to run the tests:
# PIDE_QEMU_TESTS = ON (qemu-system-arm required; the cortex-m4f preset),
# AUTO (run when found) or OFF (images built, QEMU tests not registered).
#
# Gains: pide_generate_gains() on configs/paper_case_i.conf (gains_gen built for
# the host), with the C interface (C_API: pide_case_i.h, pide_example_case_i_c),
# and on configs/paper_case_i_outlet.conf. The expected outputs:
# pide_example_reference and pide_example_outlet_reference, small host programs
# compiled here with the host C++ compiler (PIDE_HOST_CXX), run the same law in
# double with direct sums (the paper configurations plus history_sums = direct) and
# write expected_outputs.hpp / expected_outlet_outputs.hpp into the build tree.
enable_language(C)
include(${PROJECT_SOURCE_DIR}/firmware/boards/pide_board.cmake)

pide_generate_gains(pide_example_case_i CONFIG ${PROJECT_SOURCE_DIR}/configs/paper_case_i.conf
                    HEADER_NAME pide_example_gains.hpp C_API C_PREFIX pide_case_i)
pide_firmware_options(pide_example_case_i_c)
set(example_namespace pide_case_i)
pide_generate_gains(pide_example_outlet_case_i CONFIG ${PROJECT_SOURCE_DIR}/configs/paper_case_i_outlet.conf
                    HEADER_NAME pide_example_outlet_gains.hpp)
set(example_outlet_namespace pide_case_i_outlet)
# The same two configurations with history_sums = direct (the configuration plus that line):
# the direct examples, benches and size probe, and the double reference outputs of all examples.
pide_generate_gains_variant(pide_example_case_i_direct ${PROJECT_SOURCE_DIR}/configs/paper_case_i.conf
                            paper_case_i_direct HEADER_NAME pide_example_gains.hpp SET "history_sums = direct")
pide_generate_gains_variant(pide_example_outlet_case_i_direct ${PROJECT_SOURCE_DIR}/configs/paper_case_i_outlet.conf
                            paper_case_i_outlet_direct HEADER_NAME pide_example_outlet_gains.hpp
                            SET "history_sums = direct")

find_program(PIDE_HOST_CXX NAMES g++ c++ clang++ REQUIRED)
find_program(PIDE_ARM_SIZE arm-none-eabi-size REQUIRED)
find_program(PIDE_ARM_NM arm-none-eabi-nm REQUIRED)

set(fw_include ${PROJECT_SOURCE_DIR}/firmware/include)
file(GLOB fw_headers CONFIGURE_DEPENDS ${fw_include}/pide/*.hpp)
set(expected_dir ${CMAKE_CURRENT_BINARY_DIR}/expected)
file(MAKE_DIRECTORY ${expected_dir})
set(reference_werror "")
if(PIDE_WARNINGS_AS_ERRORS)
  set(reference_werror -Werror)
endif()
# pide_example_reference_outputs(<tool> <expected header> <gains header> [flags...]):
# builds the host reference tool <tool> with the flags and runs it into
# ${expected_dir}/<expected header>.
function(pide_example_reference_outputs tool expected gains_header)
  set(tool_path ${CMAKE_CURRENT_BINARY_DIR}/${tool})
  get_filename_component(gains_dir "${gains_header}" DIRECTORY)
  add_custom_command(
    OUTPUT ${tool_path}
    COMMAND ${PIDE_HOST_CXX} -std=c++17 -O2 -Wall -Wextra ${reference_werror}
            -I${fw_include} -I${gains_dir} -I${CMAKE_CURRENT_SOURCE_DIR} ${ARGN}
            ${CMAKE_CURRENT_SOURCE_DIR}/reference_outputs.cpp -o ${tool_path}
    DEPENDS reference_outputs.cpp sample_sequence.hpp ${fw_headers} ${gains_header}
    COMMENT "Building the host reference tool ${tool}"
    VERBATIM)
  add_custom_command(
    OUTPUT ${expected_dir}/${expected}
    COMMAND ${tool_path} ${expected_dir}/${expected}
    DEPENDS ${tool_path}
    COMMENT "Computing the expected outputs of ${tool} on the host"
    VERBATIM)
endfunction()
# The reference is the law with direct sums in double (the exponential sums' poles are fitted
# to the scalar's rounding, and the reference should not carry that).
pide_example_reference_outputs(pide_example_reference expected_outputs.hpp ${pide_example_case_i_direct_HEADER}
                               -DPIDE_EXAMPLE_NAMESPACE=${example_namespace})
pide_example_reference_outputs(pide_example_outlet_reference expected_outlet_outputs.hpp
                               ${pide_example_outlet_case_i_direct_HEADER} -DPIDE_EXAMPLE_OUTLET
                               -DPIDE_EXAMPLE_OUTLET_NAMESPACE=${example_outlet_namespace})
add_custom_target(pide_example_expected
                  DEPENDS ${expected_dir}/expected_outputs.hpp ${expected_dir}/expected_outlet_outputs.hpp)

# QEMU mps2-an386 (Cortex-M4F): ZBT SSRAM1 at 0 serves as flash (VTOR resets
# to 0), ZBT SSRAM2/3 at 0x20000000 as RAM, 4 MiB each; 64 KiB kept for the stack.
set(mps2_an386_memory FLASH_ORIGIN 0x00000000 FLASH_LENGTH 4M RAM_ORIGIN 0x20000000 RAM_LENGTH 4M
                      STACK_BYTES 64K)

# Running the images: QEMU's mps2-an386 board with semihosting, the ELF file as
# -kernel. Each example target carries this command as its
# CROSSCOMPILING_EMULATOR, so add_test(COMMAND <target>) runs it under QEMU.
set(PIDE_QEMU_TESTS AUTO CACHE STRING
    "Run the example images under QEMU: ON (qemu-system-arm required), AUTO (when found), OFF")
set_property(CACHE PIDE_QEMU_TESTS PROPERTY STRINGS ON AUTO OFF)
set(PIDE_QEMU_MACHINE "mps2-an386" CACHE STRING "QEMU board that runs the target tests (Cortex-M4F)")
set(qemu_command "")
if(PIDE_QEMU_TESTS)
  find_program(PIDE_QEMU_SYSTEM_ARM qemu-system-arm)
  if(PIDE_QEMU_SYSTEM_ARM)
    set(qemu_command "${PIDE_QEMU_SYSTEM_ARM}" -machine "${PIDE_QEMU_MACHINE}" -nographic -monitor none
        -serial null -semihosting-config enable=on,target=native -kernel)
  elseif(PIDE_QEMU_TESTS STREQUAL "AUTO")
    message(STATUS "qemu-system-arm not found: the target images are built, the QEMU tests are not "
                   "registered (PIDE_QEMU_TESTS=AUTO)")
  else()
    message(FATAL_ERROR "PIDE_QEMU_TESTS=${PIDE_QEMU_TESTS} needs qemu-system-arm on PATH (apt-get install "
                        "qemu-system-arm); -DPIDE_QEMU_TESTS=OFF builds the images without running them")
  endif()
endif()

# No heap: every global operator new (scalar and array; plain, nothrow,
# aligned, aligned nothrow) is wrapped, so a use links to the undefined
# __wrap_<name>. The size_t parameter mangles as 'j' (unsigned int) on this
# 32-bit target and 'm' (unsigned long) on LP64.
if(CMAKE_SIZEOF_VOID_P EQUAL 8)
  set(size_code m)
else()
  set(size_code j)
endif()
set(no_operator_new "")
foreach(kind w a)
  foreach(extra "" RKSt9nothrow_t St11align_val_t St11align_val_tRKSt9nothrow_t)
    list(APPEND no_operator_new "LINKER:--wrap=_Zn${kind}${size_code}${extra}")
  endforeach()
endforeach()

# pide_add_firmware_example(<name> <sources>... [GAINS <state gains> <outlet gains>]): an image
# linked against the examples' gains (pide_example_case_i, pide_example_outlet_case_i) or others.
function(pide_add_firmware_example name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "GAINS")
  set(gains pide::pide_example_case_i pide::pide_example_outlet_case_i)
  if(ARG_GAINS)
    set(gains ${ARG_GAINS})
  endif()
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  pide_board_image(${name} ${mps2_an386_memory} SEMIHOSTING)
  pide_firmware_options(${name})
  target_compile_features(${name} PRIVATE cxx_std_17)
  set_target_properties(${name} PROPERTIES CXX_EXTENSIONS OFF)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${expected_dir})
  target_compile_definitions(${name} PRIVATE PIDE_EXAMPLE_NAMESPACE=${example_namespace}
                                             PIDE_EXAMPLE_OUTLET_NAMESPACE=${example_outlet_namespace})
  target_link_libraries(${name} PRIVATE pide::firmware ${gains})
  target_link_options(${name} PRIVATE -Wl,-u,_printf_float ${no_operator_new})
  if(qemu_command)
    set_target_properties(${name} PROPERTIES CROSSCOMPILING_EMULATOR "${qemu_command}")
  endif()
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DELF=$<TARGET_FILE:${name}> -DNM=${PIDE_ARM_NM} -DSIZE=${PIDE_ARM_SIZE}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/size_report.cmake
    VERBATIM)
endfunction()

pide_add_firmware_example(example_case_i example_case_i.cpp)
pide_add_firmware_example(example_case_i_forced_fail example_case_i.cpp)
target_compile_definitions(example_case_i_forced_fail PRIVATE PIDE_FORCE_FAIL)
pide_add_firmware_example(example_outlet_case_i example_outlet_case_i.cpp)
pide_add_firmware_example(example_outlet_case_i_forced_fail example_outlet_case_i.cpp)
target_compile_definitions(example_outlet_case_i_forced_fail PRIVATE PIDE_FORCE_FAIL)
pide_add_firmware_example(example_c_api example_c_api.c example_c_api_data.cpp)

# The two examples again with history_sums = direct: the dot products in float on the target
# against the same double outputs.
pide_add_firmware_example(example_case_i_direct example_case_i.cpp
                          GAINS pide::pide_example_case_i_direct pide::pide_example_outlet_case_i)
pide_add_firmware_example(example_outlet_case_i_direct example_outlet_case_i.cpp
                          GAINS pide::pide_example_case_i pide::pide_example_outlet_case_i_direct)
target_link_libraries(example_c_api PRIVATE pide::pide_example_case_i_c)
set_target_properties(example_c_api PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
# The host's C interface test on the target, for both feedback kinds (tests/firmware).
set(c_api_test_dir ${PROJECT_SOURCE_DIR}/tests/firmware)
pide_generate_gains(pide_c_api_state CONFIG ${PROJECT_SOURCE_DIR}/configs/paper_case_i.conf
                    HEADER_NAME pide_c_api_state.hpp C_API C_PREFIX plant)
pide_generate_gains(pide_c_api_outlet CONFIG ${c_api_test_dir}/data/c_api_outlet.conf
                    HEADER_NAME pide_c_api_outlet.hpp C_API C_PREFIX plant)
foreach(kind state outlet)
  pide_firmware_options(pide_c_api_${kind}_c)
  pide_add_firmware_example(c_api_${kind} ${c_api_test_dir}/c_api_program.c ${c_api_test_dir}/c_api_reference.cpp)
  target_link_libraries(c_api_${kind} PRIVATE pide::pide_c_api_${kind}_c)
  target_include_directories(c_api_${kind} PRIVATE ${c_api_test_dir})
  set_target_properties(c_api_${kind} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
endforeach()
target_compile_definitions(c_api_state PRIVATE PIDE_REFERENCE_GAINS_HEADER="pide_c_api_state.hpp"
  PIDE_REFERENCE_NAMESPACE=pide_case_i PIDE_REFERENCE_OUTLET=0
  "PIDE_EXPECTED_FLAGS=PLANT_STATUS_SENSOR_SAMPLE_BAD|PLANT_STATUS_OUTLET_SAMPLE_BAD|PLANT_STATUS_SAFE_OUTPUT")
target_compile_definitions(c_api_outlet PRIVATE PIDE_REFERENCE_GAINS_HEADER="pide_c_api_outlet.hpp"
  PIDE_REFERENCE_NAMESPACE=c_api_outlet PIDE_REFERENCE_OUTLET=1
  "PIDE_EXPECTED_FLAGS=PLANT_STATUS_OUTLET_SAMPLE_BAD|PLANT_STATUS_SAFE_OUTPUT|PLANT_STATUS_COMMAND_OUT_OF_RANGE")

foreach(example example_case_i example_case_i_forced_fail example_outlet_case_i example_outlet_case_i_forced_fail
                example_case_i_direct example_outlet_case_i_direct example_c_api)
  add_dependencies(${example} pide_example_expected)
endforeach()
pide_add_firmware_example(bench_instructions bench_instructions.cpp)
pide_add_firmware_example(bench_instructions_direct bench_instructions.cpp
                          GAINS pide::pide_example_case_i_direct pide::pide_example_outlet_case_i_direct)
pide_add_firmware_example(bench_exponential bench_exponential.cpp)
pide_add_firmware_example(exponential_kernels_check exponential_kernels_check.cpp)
# Without contraction the portable mode steps round as on the host (the kernels' reference).
target_compile_options(exponential_kernels_check PRIVATE -ffp-contract=off)
pide_add_firmware_example(jump_copy_check jump_copy_check.cpp)
foreach(program jump_copy_check exponential_kernels_check size_probe)
  pide_add_firmware_example(${program}_unoptimized ${program}.cpp)
  target_compile_options(${program}_unoptimized PRIVATE -O0)
endforeach()
target_compile_options(exponential_kernels_check_unoptimized PRIVATE -ffp-contract=off)
pide_add_firmware_example(size_probe size_probe.cpp)
pide_add_firmware_example(size_probe_direct size_probe.cpp
                          GAINS pide::pide_example_case_i_direct pide::pide_example_outlet_case_i_direct)
pide_add_firmware_example(uses_new uses_new.cpp)
set_target_properties(uses_new PROPERTIES EXCLUDE_FROM_ALL TRUE)

add_test(NAME firmware_target_no_operator_new
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target uses_new)
set_tests_properties(firmware_target_no_operator_new PROPERTIES TIMEOUT 120
  PASS_REGULAR_EXPRESSION "undefined reference to `__wrap__Zn[wa]${size_code}" RESOURCE_LOCK pide_build_tree)

add_subdirectory(${PROJECT_SOURCE_DIR}/firmware/boards/stm32f407 ${CMAKE_CURRENT_BINARY_DIR}/stm32f407)
# The board image check must reject a semihosting image.
pide_board_image_test(firmware_board_check_rejects_semihosting size_probe)
set_tests_properties(firmware_board_check_rejects_semihosting PROPERTIES
  PASS_REGULAR_EXPRESSION "bkpt instructions in the code")

# Processor-in-the-loop (pide_pil.cmake): the images of the two PIL test
# configurations (paper case (i) at T = 0.01, state and outlet feedback), the
# host's host_sim (built for the build machine, cmake/PideGenerateGains.cmake)
# that drives them with --pil, and pil_compare, a host tool that checks each PIL
# trace against the host run of the same configuration (pil_test.cmake).
pide_generate_gains(pide_pil_case_i CONFIG pil_configs/case_i.conf PIL)
pide_generate_gains(pide_pil_case_i_outlet CONFIG pil_configs/case_i_outlet.conf PIL)
# The paper's T = 0.001 configurations as PIL images too (docs/results.md: 30 s runs; the tests run 3.1 s).
pide_pil_image(pide_paper_case_i_pil GAINS pide_example_case_i)
pide_pil_image(pide_paper_case_i_outlet_pil GAINS pide_example_outlet_case_i)
_pide_tool(host_sim PIDE_HOST_SIM_EXECUTABLE pil_host_sim pil_host_sim_depends)
set(pil_compare ${CMAKE_CURRENT_BINARY_DIR}/pil_compare)
add_custom_command(
  OUTPUT ${pil_compare}
  COMMAND ${PIDE_HOST_CXX} -std=c++17 -O2 -Wall -Wextra ${reference_werror}
          ${CMAKE_CURRENT_SOURCE_DIR}/pil_compare.cpp -o ${pil_compare}
  DEPENDS pil_compare.cpp
  COMMENT "Building the host tool pil_compare"
  VERBATIM)
add_custom_target(pide_pil_host_tools ALL DEPENDS ${pil_compare})
foreach(dependency IN LISTS pil_host_sim_depends)
  if(TARGET ${dependency})
    add_dependencies(pide_pil_host_tools ${dependency})
  endif()
endforeach()
set(pil_tests case_i case_i_outlet)

if(NOT qemu_command)
  foreach(name IN LISTS pil_tests)
    add_test(NAME firmware_target_pil_${name}
             COMMAND ${CMAKE_COMMAND} -E echo
                     "skipped: the PIL test needs qemu-system-arm (PIDE_QEMU_TESTS=${PIDE_QEMU_TESTS}, none found or off)")
    set_tests_properties(firmware_target_pil_${name} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
  endforeach()
  return()
endif()
# A 30 s run at T = 0.01 against the host run of the same configuration, every
# step at the same instruction count; the paper's T = 0.001 images for 3.1 s
# (every head of every ring, the jump ring of (1 + D2)/T + R slots included), every step
# but the state controller's first, which primes the 9 older sensor rows, at
# the same count; the counts of a run with other data and faults against the
# clean run's; the forced failure compares the state-feedback PIL run with the
# outlet host run.
function(pide_pil_test name image config t_end constant_from)
  get_target_property(pil_command ${image} PIDE_PIL_COMMAND)
  add_test(NAME firmware_target_pil_${name}
           COMMAND ${CMAKE_COMMAND} -DHOST_SIM=${pil_host_sim} -DCONFIG=${config} "-DCOMMAND=${pil_command}"
                   -DCOMPARE=${pil_compare} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/pil_runs/${name} -DT_END=${t_end}
                   -DCONSTANT_FROM=${constant_from} -P ${CMAKE_CURRENT_SOURCE_DIR}/pil_test.cmake)
  set_tests_properties(firmware_target_pil_${name} PROPERTIES TIMEOUT 120 FAIL_REGULAR_EXPRESSION "FAIL")
endfunction()
foreach(name IN LISTS pil_tests)
  pide_pil_test(${name} pide_pil_${name}_pil ${CMAKE_CURRENT_SOURCE_DIR}/pil_configs/${name}.conf 30 0)
endforeach()
pide_pil_test(paper_case_i pide_paper_case_i_pil ${PROJECT_SOURCE_DIR}/configs/paper_case_i.conf 3.1 1)
pide_pil_test(paper_case_i_outlet pide_paper_case_i_outlet_pil ${PROJECT_SOURCE_DIR}/configs/paper_case_i_outlet.conf
              3.1 0)
get_target_property(pil_command pide_pil_case_i_pil PIDE_PIL_COMMAND)
add_test(NAME firmware_target_pil_counts_data_independent
         COMMAND ${CMAKE_COMMAND} -DHOST_SIM=${pil_host_sim}
                 -DCONFIG=${CMAKE_CURRENT_SOURCE_DIR}/pil_configs/case_i.conf "-DCOMMAND=${pil_command}"
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/pil_runs/case_i_faulted
                 -DREFERENCE=${CMAKE_CURRENT_BINARY_DIR}/pil_runs/case_i/pil/trace.csv
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/pil_counts_test.cmake)
set_tests_properties(firmware_target_pil_counts_data_independent PROPERTIES TIMEOUT 120
  FAIL_REGULAR_EXPRESSION "FAIL" DEPENDS firmware_target_pil_case_i)
add_test(NAME firmware_target_pil_compare_forced_fail
         COMMAND ${pil_compare} ${CMAKE_CURRENT_BINARY_DIR}/pil_runs/case_i_outlet/host/trace.csv
                 ${CMAKE_CURRENT_BINARY_DIR}/pil_runs/case_i/pil/trace.csv)
set_tests_properties(firmware_target_pil_compare_forced_fail PROPERTIES TIMEOUT 60
  PASS_REGULAR_EXPRESSION "FAIL: max [|]dU[|] above" DEPENDS "firmware_target_pil_case_i;firmware_target_pil_case_i_outlet")
# add_test(COMMAND <target>) runs through the target's CROSSCOMPILING_EMULATOR (QEMU).
add_test(NAME firmware_target_case_i COMMAND example_case_i)
set_tests_properties(firmware_target_case_i PROPERTIES TIMEOUT 60 FAIL_REGULAR_EXPRESSION "FAIL")
add_test(NAME firmware_target_outlet_case_i COMMAND example_outlet_case_i)
set_tests_properties(firmware_target_outlet_case_i PROPERTIES TIMEOUT 60 FAIL_REGULAR_EXPRESSION "FAIL")
foreach(example case_i outlet_case_i)
  add_test(NAME firmware_target_${example}_direct COMMAND example_${example}_direct)
  set_tests_properties(firmware_target_${example}_direct PROPERTIES TIMEOUT 60 FAIL_REGULAR_EXPRESSION "FAIL")
endforeach()
add_test(NAME firmware_target_outlet_forced_fail COMMAND example_outlet_case_i_forced_fail)
set_tests_properties(firmware_target_outlet_forced_fail PROPERTIES TIMEOUT 60 WILL_FAIL TRUE)
add_test(NAME firmware_target_c_api COMMAND example_c_api)
set_tests_properties(firmware_target_c_api PROPERTIES TIMEOUT 60 FAIL_REGULAR_EXPRESSION "FAIL")
foreach(kind state outlet)
  add_test(NAME firmware_target_c_api_${kind} COMMAND c_api_${kind})
  set_tests_properties(firmware_target_c_api_${kind} PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION "PASS"
                       FAIL_REGULAR_EXPRESSION "FAIL")
endforeach()
add_test(NAME firmware_target_forced_fail COMMAND example_case_i_forced_fail)
set_tests_properties(firmware_target_forced_fail PROPERTIES TIMEOUT 60 WILL_FAIL TRUE)
add_test(NAME firmware_target_size_probe COMMAND size_probe)
set_tests_properties(firmware_target_size_probe PROPERTIES TIMEOUT 60)
# Deterministic instruction counts: QEMU with -icount shift=0; exact per-step
# counts (bench_instructions, instruction_counter.hpp): -icount shift=7.
set(qemu_icount ${qemu_command})
list(INSERT qemu_icount 1 -icount shift=0)
set(qemu_exact_counts ${qemu_command})
list(INSERT qemu_exact_counts 1 -icount shift=7)
foreach(bench bench_instructions bench_instructions_direct)
  add_test(NAME firmware_target_${bench} COMMAND ${qemu_exact_counts} $<TARGET_FILE:${bench}>)
  set_tests_properties(firmware_target_${bench} PROPERTIES TIMEOUT 120 FAIL_REGULAR_EXPRESSION "FAIL")
endforeach()
add_test(NAME firmware_target_bench_exponential COMMAND ${qemu_icount} $<TARGET_FILE:bench_exponential>)
set_tests_properties(firmware_target_bench_exponential PROPERTIES TIMEOUT 120
  PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL")
foreach(suffix "" _unoptimized)
  add_test(NAME firmware_target_jump_copy${suffix} COMMAND jump_copy_check${suffix})
  add_test(NAME firmware_target_exponential_kernels${suffix} COMMAND exponential_kernels_check${suffix})
  set_tests_properties(firmware_target_jump_copy${suffix} firmware_target_exponential_kernels${suffix}
    PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION "PASS" FAIL_REGULAR_EXPRESSION "FAIL")
endforeach()
add_custom_target(bench_firmware_target
  COMMAND ${qemu_exact_counts} $<TARGET_FILE:bench_instructions>
  COMMAND ${qemu_exact_counts} $<TARGET_FILE:bench_instructions_direct>
  DEPENDS bench_instructions bench_instructions_direct USES_TERMINAL VERBATIM)
