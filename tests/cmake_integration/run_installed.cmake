# The installed package end to end, run with cmake -P:
#   -DBUILD_DIR=<this build> -DSOURCE_DIR=<this source tree> -DWORK_DIR=<dir> -DCONSUMER_SOURCE_DIR=<dir>
#   -DCONFIG=<plant.conf> -DOUTLET_CONFIG=<outlet.conf>
#   -DVERSION=<x.y.z> -DGENERATOR=<name> -DMAKE_PROGRAM=<path> -DC_COMPILER=<path> -DCXX_COMPILER=<path>
#
# 1. cmake --install BUILD_DIR into WORK_DIR/staged, then the prefix is moved
#    to WORK_DIR/prefix: nothing may depend on where it was installed, and no
#    installed file (`strings` of the binaries) names SOURCE_DIR, BUILD_DIR or
#    WORK_DIR; host_sim finds its data in share/pide/configs or says where it looked;
# 2. the installed gains_gen and host_sim print VERSION; pideConfigVersion.cmake
#    accepts the same major.minor version only (SameMinorVersion while below 1.0), also for a
#    32-bit target;
# 3. pide-firmware.pc (through pkg-config when there is one) gives the flags
#    that compile pide/controller.hpp;
# 4. the consumer (find_package(pide) only) builds with the installed gains_gen,
#    VERIFY runs the installed host_sim, and its C++ and C programs print the
#    same inputs, for state and for outlet feedback;
# 5. COMPONENTS: a firmware-only install serves COMPONENTS firmware and refuses
#    tools naming it; an unknown component is named;
# 6. with arm-none-eabi-gcc: docs/porting.md's board project (BOARD_SOURCE_DIR)
#    cross-builds from the moved prefix and its image passes the image check.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function(run)
  cmake_parse_arguments(PARSE_ARGV 0 ARG "" "WHAT;OUTPUT" "COMMAND")
  execute_process(COMMAND ${ARG_COMMAND} RESULT_VARIABLE exit_code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT exit_code EQUAL 0)
    message(FATAL_ERROR "${ARG_WHAT} failed (${exit_code}): ${ARG_COMMAND}\n${out}\n${err}")
  endif()
  if(ARG_OUTPUT)
    set(${ARG_OUTPUT} "${out}" PARENT_SCOPE)
  endif()
endfunction()

# 1. Install, then move the prefix.
run(WHAT "cmake --install" COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${WORK_DIR}/staged")
file(RENAME "${WORK_DIR}/staged" "${prefix}")
file(GLOB_RECURSE config_file "${prefix}/*/pideConfig.cmake")
file(GLOB_RECURSE pc_file "${prefix}/*/pide-firmware.pc")
foreach(installed IN ITEMS bin/gains_gen bin/host_sim include/pide/controller.hpp include/pide/gains_format.hpp
                           include/pide-host/pide/runtime_controller.hpp share/pide/configs/paper_case_i.conf
                           share/pide/configs/paper_case_ii_outlet.conf share/pide/boards/pide_board.cmake
                           share/pide/boards/cortex_m.ld share/pide/boards/cortex_m_startup.c
                           share/pide/boards/stm32f407/main.cpp)
  if(NOT EXISTS "${prefix}/${installed}")
    message(FATAL_ERROR "not installed: ${installed}")
  endif()
endforeach()
# The MCU include folder holds MCU headers only.
if(EXISTS "${prefix}/include/pide/runtime_controller.hpp")
  message(FATAL_ERROR "the host-only runtime_controller.hpp is installed beside the MCU headers")
endif()
file(GLOB_RECURSE porting_doc "${prefix}/*/porting.md")
file(GLOB_RECURSE reference_doc "${prefix}/*/reference.md")
if(NOT porting_doc OR NOT reference_doc)
  message(FATAL_ERROR "the docs are not installed (porting.md, reference.md)")
endif()

# No path of the build machine in any installed file (binaries read as `strings` reads them).
# A literal may also be built from 16-byte immediates, so the first 16 characters are searched too.
# A sanitizer build's binaries carry their sources' paths for the sanitizers' reports (and are
# no distribution build): there the executables are left out of the check, the rest is checked.
find_program(STRINGS_TOOL strings)
set(build_paths "")
foreach(path IN ITEMS "${SOURCE_DIR}" "${BUILD_DIR}" "${WORK_DIR}")
  string(SUBSTRING "${path}" 0 16 head)
  list(APPEND build_paths "${path}" "${head}")
endforeach()
list(REMOVE_DUPLICATES build_paths)
file(GLOB_RECURSE installed_files "${prefix}/*")
set(leaks "")
set(skipped_binaries 0)
foreach(file IN LISTS installed_files)
  if(SANITIZERS AND file MATCHES "/bin/[^/]+$")
    math(EXPR skipped_binaries "${skipped_binaries} + 1")
    continue()
  endif()
  if(STRINGS_TOOL)
    execute_process(COMMAND "${STRINGS_TOOL}" -a "${file}" OUTPUT_VARIABLE text)
  else()
    file(STRINGS "${file}" text)
  endif()
  foreach(path IN LISTS build_paths)
    string(FIND "${text}" "${path}" at)
    if(NOT at EQUAL -1)
      list(APPEND leaks "${file}: ${path}")
    endif()
  endforeach()
endforeach()
if(leaks)
  list(JOIN leaks "\n  " leaks)
  message(FATAL_ERROR "installed files name paths of the build machine:\n  ${leaks}")
endif()
list(LENGTH installed_files installed_count)
message(STATUS "${installed_count} installed files, none names ${SOURCE_DIR} or ${BUILD_DIR}"
               " (${skipped_binaries} executables of the sanitizer build ${SANITIZERS} not read)")
if(NOT config_file OR NOT pc_file)
  message(FATAL_ERROR "not installed: pideConfig.cmake ('${config_file}') or pide-firmware.pc ('${pc_file}')")
endif()
get_filename_component(config_dir "${config_file}" DIRECTORY)
foreach(installed IN ITEMS pideConfigVersion.cmake PideGenerateGains.cmake arm-none-eabi-cortex-m4f.cmake)
  if(NOT EXISTS "${config_dir}/${installed}")
    message(FATAL_ERROR "not installed beside pideConfig.cmake: ${installed}")
  endif()
endforeach()

# 2. Versions.
foreach(tool IN ITEMS gains_gen host_sim)
  run(WHAT "${tool} --version" COMMAND "${prefix}/bin/${tool}" --version OUTPUT out)
  if(NOT out STREQUAL "${tool} ${VERSION}\n")
    message(FATAL_ERROR "${tool} --version printed '${out}', not '${tool} ${VERSION}'")
  endif()
endforeach()
function(version_accepts requested pointer_bytes out)
  string(REGEX MATCH "^([0-9]+)\\.([0-9]+)" _ "${requested}")
  set(PACKAGE_FIND_VERSION_MAJOR ${CMAKE_MATCH_1})
  set(PACKAGE_FIND_VERSION_MINOR ${CMAKE_MATCH_2})
  set(PACKAGE_FIND_VERSION "${requested}")
  set(CMAKE_SIZEOF_VOID_P ${pointer_bytes})
  include("${config_dir}/pideConfigVersion.cmake")
  if(PACKAGE_VERSION_COMPATIBLE AND NOT PACKAGE_VERSION_UNSUITABLE)
    set(${out} ON PARENT_SCOPE)
  else()
    set(${out} OFF PARENT_SCOPE)
  endif()
endfunction()
string(REGEX MATCH "^([0-9]+)\\.([0-9]+)" _ "${VERSION}")
set(major ${CMAKE_MATCH_1})
set(minor ${CMAKE_MATCH_2})
math(EXPR next_major "${major} + 1")
math(EXPR next_minor "${minor} + 1")
set(cases "${major}.${minor},8,ON" "${VERSION},4,ON" "${major}.${next_minor},8,OFF" "${next_major}.0,8,OFF")
if(minor GREATER 0)
  math(EXPR previous_minor "${minor} - 1")
  list(APPEND cases "${major}.${previous_minor},8,OFF")  # 0.1 must not take a 0.2 package
endif()
foreach(case IN LISTS cases)
  string(REPLACE "," ";" case "${case}")
  list(GET case 0 requested)
  list(GET case 1 pointer_bytes)
  list(GET case 2 expected)
  version_accepts("${requested}" ${pointer_bytes} accepted)
  if(NOT accepted STREQUAL expected)
    message(FATAL_ERROR "pideConfigVersion.cmake ${VERSION}: request ${requested} (pointer size ${pointer_bytes}): "
                        "accepted ${accepted}, expected ${expected}")
  endif()
endforeach()

# 3. pkg-config.
# Sets <out_version> and <out_cflags> from a .pc file: its variables (${pcfiledir}
# included), then the Version and Cflags fields.
function(read_pc_file file out_version out_cflags)
  file(STRINGS "${file}" lines)
  get_filename_component(pcfiledir "${file}" DIRECTORY)
  foreach(line IN LISTS lines)
    if(line MATCHES "^([a-z_]+)=(.*)$")
      string(CONFIGURE "${CMAKE_MATCH_2}" "${CMAKE_MATCH_1}")
    elseif(line MATCHES "^Version: *(.*)$")
      set(${out_version} "${CMAKE_MATCH_1}" PARENT_SCOPE)
    elseif(line MATCHES "^Cflags: *(.*)$")
      string(CONFIGURE "${CMAKE_MATCH_1}" cflags)
      set(${out_cflags} "${cflags}" PARENT_SCOPE)
    endif()
  endforeach()
endfunction()
get_filename_component(pc_dir "${pc_file}" DIRECTORY)
find_program(PKG_CONFIG NAMES pkg-config pkgconf)
if(PKG_CONFIG)
  set(pkg_config "${CMAKE_COMMAND}" -E env "PKG_CONFIG_PATH=${pc_dir}" "${PKG_CONFIG}")
  run(WHAT "pkg-config --modversion" COMMAND ${pkg_config} --modversion pide-firmware OUTPUT modversion)
  run(WHAT "pkg-config --cflags" COMMAND ${pkg_config} --cflags pide-firmware OUTPUT cflags)
  string(STRIP "${modversion}" modversion)
else()
  message(STATUS "no pkg-config: reading ${pc_file} as pkg-config does")
  read_pc_file("${pc_file}" modversion cflags)
endif()
if(NOT modversion STREQUAL VERSION)
  message(FATAL_ERROR "pide-firmware.pc: version '${modversion}', expected ${VERSION}")
endif()
separate_arguments(cflags UNIX_COMMAND "${cflags}")
file(WRITE "${WORK_DIR}/pkg_config_check.cpp" "#include \"pide/controller.hpp\"\nint main() { return 0; }\n")
run(WHAT "compiling with pkg-config's flags (${cflags})"
    COMMAND "${CXX_COMPILER}" -std=c++17 -fsyntax-only ${cflags} "${WORK_DIR}/pkg_config_check.cpp")

# 4. The consumer.
set(consumer "${WORK_DIR}/consumer")
run(WHAT "consumer configure" OUTPUT configure_out
    COMMAND "${CMAKE_COMMAND}" -S "${CONSUMER_SOURCE_DIR}" -B "${consumer}" -G "${GENERATOR}"
            "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}" "-DCMAKE_C_COMPILER=${C_COMPILER}"
            "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" -DCMAKE_BUILD_TYPE=Release
            "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF "-DCONSUMER_CONFIG=${CONFIG}"
            "-DOUTLET_CONFIG=${OUTLET_CONFIG}")
file(STRINGS "${consumer}/CMakeCache.txt" found_dir REGEX "^pide_DIR:")
if(NOT found_dir STREQUAL "pide_DIR:PATH=${config_dir}")
  message(FATAL_ERROR "the consumer found another pide: ${found_dir}")
endif()
run(WHAT "consumer build" OUTPUT build_out COMMAND "${CMAKE_COMMAND}" --build "${consumer}" --verbose)
foreach(command IN ITEMS "${prefix}/bin/gains_gen --config" "${prefix}/bin/host_sim --verify")
  string(FIND "${build_out}" "${command}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the consumer build did not run '${command}':\n${build_out}")
  endif()
endforeach()
if(NOT build_out MATCHES "growth_per_unit_time = [0-9.e-]+" OR EXISTS "${consumer}/host_gains_gen")
  message(FATAL_ERROR "VERIFY did not run, or the consumer built tools of its own:\n${build_out}")
endif()
run(WHAT "consumer_cpp" COMMAND "${consumer}/consumer_cpp" OUTPUT cpp_out)
run(WHAT "consumer_c" COMMAND "${consumer}/consumer_c" OUTPUT c_out)
message(STATUS "consumer_cpp:\n${cpp_out}")
if(NOT cpp_out MATCHES "flags 0 taps [1-9]" OR NOT c_out STREQUAL cpp_out)
  message(FATAL_ERROR "the C interface printed\n${c_out}\nthe C++ controller\n${cpp_out}")
endif()
run(WHAT "consumer_outlet_cpp" COMMAND "${consumer}/consumer_outlet_cpp" OUTPUT outlet_cpp_out)
run(WHAT "consumer_outlet_c" COMMAND "${consumer}/consumer_outlet_c" OUTPUT outlet_c_out)
if(NOT outlet_cpp_out MATCHES "flags 0 taps [1-9]" OR NOT outlet_c_out STREQUAL outlet_cpp_out)
  message(FATAL_ERROR "the outlet C interface printed\n${outlet_c_out}\nthe C++ controller\n${outlet_cpp_out}")
endif()

# host_sim --paper from an empty folder reads the installed configurations; without them it
# says where it looked (and never falls back to the source tree).
set(empty "${WORK_DIR}/empty")
file(MAKE_DIRECTORY "${empty}")
file(RENAME "${prefix}/share/pide/configs" "${WORK_DIR}/configs_aside")
execute_process(COMMAND "${prefix}/bin/host_sim" --paper --out "${empty}/paper" WORKING_DIRECTORY "${empty}"
                RESULT_VARIABLE exit_code OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(RENAME "${WORK_DIR}/configs_aside" "${prefix}/share/pide/configs")
string(FIND "${err}" "'${prefix}/share/pide/configs'" at)
if(NOT exit_code EQUAL 2 OR at EQUAL -1)
  message(FATAL_ERROR "host_sim --paper without configurations: exit ${exit_code}, expected 2 and a message "
                      "naming ${prefix}/share/pide/configs:\n${out}\n${err}")
endif()

# 5. Components.
set(firmware_only "${WORK_DIR}/firmware_only")
run(WHAT "cmake --install --component firmware"
    COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${firmware_only}" --component firmware)
if(EXISTS "${firmware_only}/bin" OR EXISTS "${firmware_only}/include/pide-host")
  message(FATAL_ERROR "the firmware component installed tools or host headers")
endif()
function(components requested prefix_dir expect_exit expect_text)
  string(REPLACE ";" "_" name "${requested}")
  execute_process(COMMAND "${CMAKE_COMMAND}" -S "${COMPONENTS_SOURCE_DIR}" -B "${WORK_DIR}/components_${name}"
                          -G "${GENERATOR}" "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}" "-DCMAKE_PREFIX_PATH=${prefix_dir}"
                          -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF "-DREQUESTED=${requested}"
                  RESULT_VARIABLE exit_code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REPLACE "\n" " " text "${out} ${err}")
  string(REGEX REPLACE " +" " " text "${text}")
  string(FIND "${text}" "${expect_text}" at)
  if((expect_exit EQUAL 0) AND NOT (exit_code EQUAL 0) OR NOT (expect_exit EQUAL 0) AND (exit_code EQUAL 0)
     OR at EQUAL -1)
    message(FATAL_ERROR "find_package(pide COMPONENTS ${requested}) in ${prefix_dir}: exit ${exit_code}, "
                        "expected ${expect_exit} and '${expect_text}':\n${out}\n${err}")
  endif()
endfunction()
components("firmware;host;tools" "${prefix}" 0 "firmware TRUE, host TRUE, tools TRUE")
components("firmware" "${firmware_only}" 0 "firmware TRUE, host FALSE, tools FALSE")
components("firmware;tools" "${firmware_only}" 1
           "Component 'tools' is not installed in ${firmware_only} (no ${firmware_only}/")
components("firmware;tools" "${firmware_only}" 1 "cmake --install <build> --component tools")
components("firmware;simulator" "${prefix}" 1 "'simulator' is not a component of pide (known: firmware, host, tools)")

# 6. The board project of docs/porting.md, cross-built from the moved prefix.
find_program(ARM_GCC arm-none-eabi-gcc)
if(NOT ARM_GCC)
  message(STATUS "no arm-none-eabi-gcc: the board project of docs/porting.md is not built")
else()
  set(board "${WORK_DIR}/board")
  run(WHAT "board configure"
      COMMAND "${CMAKE_COMMAND}" -S "${BOARD_SOURCE_DIR}" -B "${board}" -G "${GENERATOR}"
              "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}" "-DCMAKE_TOOLCHAIN_FILE=${config_dir}/arm-none-eabi-cortex-m4f.cmake"
              -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
              "-DPLANT_CONFIG=${CONFIG}" -DPLANT_NAMESPACE=pide_consumer)
  run(WHAT "board build" COMMAND "${CMAKE_COMMAND}" --build "${board}")
  run(WHAT "board image check" COMMAND "${CMAKE_CTEST_COMMAND}" --test-dir "${board}" --output-on-failure)
  message(STATUS "docs/porting.md's board project: ${board}/controller.elf built from the installed prefix")
endif()
message(STATUS "installed package ${VERSION}: tools, pideConfig.cmake, components, pide-firmware.pc, the consumer "
               "and the board project are usable")
