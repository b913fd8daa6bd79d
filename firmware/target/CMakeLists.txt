# Cortex-M4F examples (cross build only, run under QEMU mps2-an386).
#
#   example_case_i          pide::Controller<case (i) gains, float> against the
#                           host's double outputs, every step (exit 3 on mismatch)
#   example_case_i_forced_fail  the same with one expected value perturbed (must fail)
#   bench_instructions      instructions per step with -icount shift=0
#   size_probe              the controller alone (no stdio), for the size report
#   uses_new                must not link (global operator new is wrapped away)
#
# Gains: pide_generate_gains() on configs/paper_case_i.conf (gains_gen built for
# the host). The expected outputs: pide_example_reference, a small host program
# compiled here with the host C++ compiler (PIDE_HOST_CXX), runs the same law in
# double and writes expected_outputs.hpp into the build tree.
enable_language(C)

pide_generate_gains(pide_example_case_i CONFIG ${PROJECT_SOURCE_DIR}/configs/paper_case_i.conf
                    HEADER_NAME pide_example_gains.hpp)
set(example_namespace pide_case_i)
get_filename_component(gains_include_dir "${pide_example_case_i_HEADER}" DIRECTORY)

find_program(PIDE_HOST_CXX NAMES g++ c++ clang++ REQUIRED)
find_program(PIDE_ARM_SIZE arm-none-eabi-size REQUIRED)
find_program(PIDE_ARM_NM arm-none-eabi-nm REQUIRED)

set(fw_include ${PROJECT_SOURCE_DIR}/firmware/include)
file(GLOB fw_headers CONFIGURE_DEPENDS ${fw_include}/pide/*.hpp)
set(reference_tool ${CMAKE_CURRENT_BINARY_DIR}/pide_example_reference)
set(expected_dir ${CMAKE_CURRENT_BINARY_DIR}/expected)
set(expected_header ${expected_dir}/expected_outputs.hpp)
file(MAKE_DIRECTORY ${expected_dir})
add_custom_command(
  OUTPUT ${reference_tool}
  COMMAND ${PIDE_HOST_CXX} -std=c++17 -O2 -Wall -Wextra -Werror
          -I${fw_include} -I${gains_include_dir} -I${CMAKE_CURRENT_SOURCE_DIR}
          -DPIDE_EXAMPLE_NAMESPACE=${example_namespace}
          ${CMAKE_CURRENT_SOURCE_DIR}/reference_outputs.cpp -o ${reference_tool}
  DEPENDS reference_outputs.cpp sample_sequence.hpp ${fw_headers} ${pide_example_case_i_HEADER}
  COMMENT "Building the host reference tool pide_example_reference"
  VERBATIM)
add_custom_command(
  OUTPUT ${expected_header}
  COMMAND ${reference_tool} ${expected_header}
  DEPENDS ${reference_tool}
  COMMENT "Computing the expected outputs on the host"
  VERBATIM)
add_custom_target(pide_example_expected DEPENDS ${expected_header})

set(linker_script ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)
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

function(pide_add_firmware_example name)
  add_executable(${name} ${ARGN} startup.c)
  pide_firmware_options(${name})
  target_compile_features(${name} PRIVATE cxx_std_17)
  set_target_properties(${name} PROPERTIES CXX_EXTENSIONS OFF LINK_DEPENDS ${linker_script})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${expected_dir})
  target_compile_definitions(${name} PRIVATE PIDE_EXAMPLE_NAMESPACE=${example_namespace})
  target_link_libraries(${name} PRIVATE pide::firmware pide::pide_example_case_i)
  target_link_options(${name} PRIVATE -T${linker_script} -Wl,-u,_printf_float ${no_operator_new}
                      -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map)
  add_custom_command(TARGET ${name} POST_BUILD
    COMMAND ${PIDE_ARM_SIZE} $<TARGET_FILE:${name}>
    COMMAND ${CMAKE_COMMAND} -DELF=$<TARGET_FILE:${name}> -DNM=${PIDE_ARM_NM} -DSIZE=${PIDE_ARM_SIZE}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/size_report.cmake
    VERBATIM)
endfunction()

pide_add_firmware_example(example_case_i example_case_i.cpp)
pide_add_firmware_example(example_case_i_forced_fail example_case_i.cpp)
target_compile_definitions(example_case_i_forced_fail PRIVATE PIDE_FORCE_FAIL)
foreach(example example_case_i example_case_i_forced_fail)
  add_dependencies(${example} pide_example_expected)
endforeach()
pide_add_firmware_example(bench_instructions bench_instructions.cpp)
pide_add_firmware_example(size_probe size_probe.cpp)
pide_add_firmware_example(uses_new uses_new.cpp)
set_target_properties(uses_new PROPERTIES EXCLUDE_FROM_ALL TRUE)

# add_test(COMMAND <target>) runs through CMAKE_CROSSCOMPILING_EMULATOR (QEMU).
add_test(NAME firmware_target_case_i COMMAND example_case_i)
set_tests_properties(firmware_target_case_i PROPERTIES TIMEOUT 60 FAIL_REGULAR_EXPRESSION "FAIL")
add_test(NAME firmware_target_forced_fail COMMAND example_case_i_forced_fail)
set_tests_properties(firmware_target_forced_fail PROPERTIES TIMEOUT 60 WILL_FAIL TRUE)
add_test(NAME firmware_target_size_probe COMMAND size_probe)
set_tests_properties(firmware_target_size_probe PROPERTIES TIMEOUT 60)
add_test(NAME firmware_target_no_operator_new
         COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target uses_new)
set_tests_properties(firmware_target_no_operator_new PROPERTIES TIMEOUT 120
  PASS_REGULAR_EXPRESSION "undefined reference to `__wrap__Zn[wa]${size_code}" RESOURCE_LOCK pide_build_tree)
# Deterministic instruction counts: QEMU with -icount shift=0.
set(qemu_icount ${CMAKE_CROSSCOMPILING_EMULATOR})
list(INSERT qemu_icount 1 -icount shift=0)
add_test(NAME firmware_target_bench_instructions COMMAND ${qemu_icount} $<TARGET_FILE:bench_instructions>)
set_tests_properties(firmware_target_bench_instructions PROPERTIES TIMEOUT 120
  FAIL_REGULAR_EXPRESSION "FAIL")
add_custom_target(bench_firmware_target
  COMMAND ${qemu_icount} $<TARGET_FILE:bench_instructions>
  DEPENDS bench_instructions USES_TERMINAL VERBATIM)
