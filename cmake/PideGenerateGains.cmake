# pide_generate_gains(<target> CONFIG <file> [HEADER_NAME <name.hpp>] [VERIFY])
#
# Runs gains_gen at build time on the plant configuration <file> (relative to
# the calling CMakeLists.txt) and creates the INTERFACE library <target>
# (alias pide::<target>) that carries the generated include directory and
# links pide::firmware:
#
#     ${CMAKE_CURRENT_BINARY_DIR}/<target>_gains/include/<name.hpp>   the header (default name <target>.hpp)
#     ${CMAKE_CURRENT_BINARY_DIR}/<target>_gains/report.json          gains_gen's report
#
# The header is regenerated when the configuration, a table file it names
# (c_table / f_table) or the gains_gen executable changes. The path of the
# header is also returned in <target>_HEADER and the target property
# PIDE_GAINS_HEADER.
#
# VERIFY additionally runs `host_sim --verify --config <file>` (closed-loop
# spectral radius check) after the generation and fails the build when it
# exits non-zero (the header stays; the verification runs again on the next
# build). Which host_sim runs:
#   - the host_sim target of this build (host builds of this repository);
#   - otherwise PIDE_HOST_SIM_EXECUTABLE, when set (a host_sim built elsewhere
#     for the build machine; this also lets a cross build verify);
#   - otherwise VERIFY is skipped with a status message.
#
# Which gains_gen runs:
#   - the gains_gen target of this build (host builds);
#   - otherwise PIDE_GAINS_GEN_EXECUTABLE, when set (a gains_gen built elsewhere);
#   - otherwise (cross builds) gains_gen is built once for the host from this
#     source tree with ExternalProject (host compiler, no toolchain file, no
#     tests or benchmarks) in ${CMAKE_BINARY_DIR}/host_gains_gen.
#
# A project that includes this module without this repository's top level
# (no pide::firmware target yet) gets pide::firmware from the firmware/ folder
# next to this cmake/ folder, in ${CMAKE_BINARY_DIR}/pide_firmware.
include_guard(GLOBAL)

set(PIDE_GAINS_GEN_EXECUTABLE "" CACHE FILEPATH
    "gains_gen built for the host, used when this build has no gains_gen target (empty: build it)")
set(PIDE_HOST_SIM_EXECUTABLE "" CACHE FILEPATH
    "host_sim built for the host, used by VERIFY when this build has no host_sim target (empty: VERIFY is skipped)")

# Sets <out_command> to the gains_gen to run and <out_depends> to what the
# generation step must depend on.
function(_pide_gains_generator out_command out_depends)
  if(TARGET gains_gen)
    set(${out_command} "$<TARGET_FILE:gains_gen>" PARENT_SCOPE)
    set(${out_depends} gains_gen PARENT_SCOPE)
    return()
  endif()
  if(PIDE_GAINS_GEN_EXECUTABLE)
    if(NOT EXISTS "${PIDE_GAINS_GEN_EXECUTABLE}")
      message(FATAL_ERROR "PIDE_GAINS_GEN_EXECUTABLE='${PIDE_GAINS_GEN_EXECUTABLE}' does not exist")
    endif()
    set(${out_command} "${PIDE_GAINS_GEN_EXECUTABLE}" PARENT_SCOPE)
    set(${out_depends} "${PIDE_GAINS_GEN_EXECUTABLE}" PARENT_SCOPE)
    return()
  endif()
  set(host_binary_dir "${CMAKE_BINARY_DIR}/host_gains_gen")
  set(host_executable "${host_binary_dir}/gains_gen/cli/gains_gen")
  if(NOT TARGET pide_host_gains_gen)
    include(ExternalProject)
    get_filename_component(source_root "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/.." ABSOLUTE)
    ExternalProject_Add(pide_host_gains_gen
      SOURCE_DIR "${source_root}"
      BINARY_DIR "${host_binary_dir}"
      CMAKE_ARGS
        -DCMAKE_TOOLCHAIN_FILE=
        -DCMAKE_BUILD_TYPE=Release
        -DPIDE_BUILD_TESTS=OFF
        -DPIDE_BUILD_BENCH=OFF
        -DPIDE_BUILD_HOST_SIM=OFF
      BUILD_COMMAND ${CMAKE_COMMAND} --build "${host_binary_dir}" --target gains_gen
      INSTALL_COMMAND ""
      BUILD_ALWAYS ON
      BUILD_BYPRODUCTS "${host_executable}")
  endif()
  set(${out_command} "${host_executable}" PARENT_SCOPE)
  set(${out_depends} pide_host_gains_gen "${host_executable}" PARENT_SCOPE)
endfunction()

# Sets <out_command> to the host_sim that VERIFY runs (empty: none) and
# <out_depends> to what the verification must depend on.
function(_pide_gains_verifier out_command out_depends)
  if(TARGET host_sim)
    set(${out_command} "$<TARGET_FILE:host_sim>" PARENT_SCOPE)
    set(${out_depends} host_sim PARENT_SCOPE)
  elseif(PIDE_HOST_SIM_EXECUTABLE)
    if(NOT EXISTS "${PIDE_HOST_SIM_EXECUTABLE}")
      message(FATAL_ERROR "PIDE_HOST_SIM_EXECUTABLE='${PIDE_HOST_SIM_EXECUTABLE}' does not exist")
    endif()
    set(${out_command} "${PIDE_HOST_SIM_EXECUTABLE}" PARENT_SCOPE)
    set(${out_depends} "${PIDE_HOST_SIM_EXECUTABLE}" PARENT_SCOPE)
  else()
    set(${out_command} "" PARENT_SCOPE)
    set(${out_depends} "" PARENT_SCOPE)
  endif()
endfunction()

# Sets <out_files> to the absolute paths of the c_table / f_table files named in <config>.
function(_pide_gains_table_files config out_files)
  get_filename_component(config_dir "${config}" DIRECTORY)
  file(STRINGS "${config}" lines REGEX "^[ \t]*[cf]_table[ \t]*=")
  set(files "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "#.*$" "" line "${line}")
    string(REGEX REPLACE "^[ \t]*[cf]_table[ \t]*=" "" path "${line}")
    string(STRIP "${path}" path)
    if(path)
      get_filename_component(path "${path}" ABSOLUTE BASE_DIR "${config_dir}")
      list(APPEND files "${path}")
    endif()
  endforeach()
  set(${out_files} "${files}" PARENT_SCOPE)
endfunction()

function(pide_generate_gains target)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "VERIFY" "CONFIG;HEADER_NAME" "")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "pide_generate_gains(${target}): unexpected arguments '${ARG_UNPARSED_ARGUMENTS}'")
  endif()
  if(NOT ARG_CONFIG)
    message(FATAL_ERROR "pide_generate_gains(${target}): CONFIG <file> is required")
  endif()
  get_filename_component(config "${ARG_CONFIG}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT EXISTS "${config}")
    message(FATAL_ERROR "pide_generate_gains(${target}): configuration '${config}' does not exist")
  endif()
  if(NOT ARG_HEADER_NAME)
    set(ARG_HEADER_NAME "${target}.hpp")
  endif()

  set(output_dir "${CMAKE_CURRENT_BINARY_DIR}/${target}_gains")
  set(include_dir "${output_dir}/include")
  set(header "${include_dir}/${ARG_HEADER_NAME}")
  set(report "${output_dir}/report.json")
  file(MAKE_DIRECTORY "${include_dir}")

  _pide_gains_table_files("${config}" tables)
  # A new table key must reach the DEPENDS list: re-configure when the config changes.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${config}")
  _pide_gains_generator(generator generator_depends)
  if(NOT TARGET pide::firmware)
    add_subdirectory("${CMAKE_CURRENT_FUNCTION_LIST_DIR}/../firmware" "${CMAKE_BINARY_DIR}/pide_firmware")
  endif()

  add_custom_command(
    OUTPUT "${header}" "${report}"
    COMMAND "${generator}" --config "${config}" --out "${header}" --report "${report}"
    DEPENDS "${config}" ${tables} ${generator_depends}
    COMMENT "Generating gains header ${ARG_HEADER_NAME} from ${ARG_CONFIG}"
    VERBATIM)
  set(outputs "${header}")

  if(ARG_VERIFY)
    _pide_gains_verifier(verifier verifier_depends)
    if(verifier)
      set(stamp "${output_dir}/verified.stamp")
      add_custom_command(
        OUTPUT "${stamp}"
        COMMAND "${verifier}" --verify --config "${config}"
        COMMAND "${CMAKE_COMMAND}" -E touch "${stamp}"
        DEPENDS "${header}" "${config}" ${tables} ${verifier_depends}
        COMMENT "Verifying the closed loop of ${ARG_CONFIG} with host_sim"
        VERBATIM)
      list(APPEND outputs "${stamp}")
    else()
      message(STATUS "pide_generate_gains(${target}): VERIFY skipped "
                     "(no host_sim target in this build and PIDE_HOST_SIM_EXECUTABLE not set)")
    endif()
  endif()

  add_custom_target(${target}_generate DEPENDS ${outputs})
  add_library(${target} INTERFACE)
  add_library(pide::${target} ALIAS ${target})
  target_include_directories(${target} INTERFACE "${include_dir}")
  target_link_libraries(${target} INTERFACE pide::firmware)
  add_dependencies(${target} ${target}_generate)
  set_target_properties(${target} PROPERTIES PIDE_GAINS_HEADER "${header}")
  set(${target}_HEADER "${header}" PARENT_SCOPE)
endfunction()
