# pide_generate_gains(<target> CONFIG <file> [HEADER_NAME <name.hpp>] [VERIFY]
#                     [C_API [C_PREFIX <prefix>]] [PIL])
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
# build).
#
# C_API also writes a C interface of one static pide::Controller on these
# gains (gains_gen --c-header/--c-source; <prefix>, a C identifier, defaults
# to <target>) and creates the STATIC library <target>_c (alias
# pide::<target>_c) that compiles its C++ source and carries the C header:
#
#     ${CMAKE_CURRENT_BINARY_DIR}/<target>_gains/include/<prefix>.h    <prefix>_init(), _step(), _reset(), _status()
#     ${CMAKE_CURRENT_BINARY_DIR}/<target>_gains/c_api/<prefix>.cpp
#
# The calling project needs CXX enabled (the source is C++17); a C program
# that links pide::<target>_c is linked by the C++ driver. The C header's
# path is returned in <target>_C_HEADER.
#
# PIL (Cortex-M4F cross builds of this source tree) also builds <target>_pil,
# the processor-in-the-loop image of these gains for host_sim --pil
# (pide_pil_image() in firmware/target/pide_pil.cmake; docs/porting.md).
# The header's namespace (the configuration's `namespace` key, default
# pide_gains) is the target property PIDE_GAINS_NAMESPACE.
#
# Which gains_gen runs, and which host_sim VERIFY runs: the first of
#   1. the gains_gen / host_sim target of this build (host builds of this
#      repository, also as a subproject);
#   2. PIDE_GAINS_GEN_EXECUTABLE / PIDE_HOST_SIM_EXECUTABLE, when set (built
#      elsewhere for the build machine; this also lets a cross build verify);
#   3. pide::gains_gen / pide::host_sim, the installed tools that
#      find_package(pide) imports;
#   4. when this module is in the source tree (cmake/ next to firmware/):
#      the tool built once for the host from that tree with ExternalProject
#      (host compiler, no toolchain file, no tests or benchmarks) in
#      ${CMAKE_BINARY_DIR}/host_gains_gen; host_sim only for a VERIFY.
# With none of them, configuring fails and names the variable to set: VERIFY
# is never skipped.
#
# A project that includes this module from the source tree without this
# repository's top level (no pide::firmware target yet) gets pide::firmware
# from the firmware/ folder next to this cmake/ folder, in
# ${CMAKE_BINARY_DIR}/pide_firmware.
include_guard(GLOBAL)

set(PIDE_GAINS_GEN_EXECUTABLE "" CACHE FILEPATH
    "gains_gen for the build machine, used when this build has no gains_gen target (empty: the installed or a built one)")
set(PIDE_HOST_SIM_EXECUTABLE "" CACHE FILEPATH
    "host_sim for the build machine, used by VERIFY when this build has no host_sim target (empty: the installed or a built one)")

# Sets <out> to the source tree this module is part of, or to "" (an installed module).
function(_pide_source_root out)
  get_filename_component(root "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/.." ABSOLUTE)
  if(EXISTS "${root}/firmware/include/pide/controller.hpp" AND EXISTS "${root}/gains_gen/CMakeLists.txt")
    set(${out} "${root}" PARENT_SCOPE)
  else()
    set(${out} "" PARENT_SCOPE)
  endif()
endfunction()

# The host tools of a build without them, built from <source_root> (once per
# build tree): pide_host_gains_gen configures that tree and builds gains_gen;
# pide_host_sim_build builds host_sim in it.
function(_pide_host_tools source_root tool)
  set(dir "${CMAKE_BINARY_DIR}/host_gains_gen")
  if(NOT TARGET pide_host_gains_gen)
    include(ExternalProject)
    ExternalProject_Add(pide_host_gains_gen
      SOURCE_DIR "${source_root}"
      BINARY_DIR "${dir}"
      CMAKE_ARGS
        -DCMAKE_TOOLCHAIN_FILE=
        -DCMAKE_BUILD_TYPE=Release
        -DPIDE_BUILD_TESTS=OFF
        -DPIDE_BUILD_BENCH=OFF
        -DPIDE_BUILD_HOST_SIM=ON
        -DPIDE_INSTALL=OFF
      BUILD_COMMAND ${CMAKE_COMMAND} --build "${dir}" --target gains_gen
      INSTALL_COMMAND ""
      BUILD_ALWAYS ON
      BUILD_BYPRODUCTS "${dir}/gains_gen/cli/gains_gen")
  endif()
  if(tool STREQUAL "host_sim" AND NOT TARGET pide_host_sim_build)
    # After pide_host_gains_gen: two builds must not run in one tree at once.
    add_custom_target(pide_host_sim_build
      COMMAND ${CMAKE_COMMAND} --build "${dir}" --target host_sim
      BYPRODUCTS "${dir}/host_sim/cli/host_sim"
      COMMENT "Building host_sim for the build machine in ${dir}"
      VERBATIM)
    add_dependencies(pide_host_sim_build pide_host_gains_gen)
  endif()
endfunction()

# Sets <out_command> to the <tool> (gains_gen or host_sim) to run, "" when
# there is none, and <out_depends> to what running it must depend on.
# <variable> is the cache variable that names a prebuilt one.
function(_pide_tool tool variable out_command out_depends)
  set(command "")
  set(depends "")
  _pide_source_root(source_root)
  if(TARGET ${tool})
    set(command "$<TARGET_FILE:${tool}>")
    set(depends ${tool})
  elseif(${variable})
    if(NOT EXISTS "${${variable}}")
      message(FATAL_ERROR "${variable}='${${variable}}' does not exist")
    endif()
    set(command "${${variable}}")
    set(depends "${${variable}}")
  elseif(TARGET pide::${tool})
    set(command "$<TARGET_FILE:pide::${tool}>")
    set(depends "$<TARGET_FILE:pide::${tool}>")
  elseif(source_root)
    _pide_host_tools("${source_root}" ${tool})
    set(dir "${CMAKE_BINARY_DIR}/host_gains_gen")
    if(tool STREQUAL "gains_gen")
      set(command "${dir}/gains_gen/cli/gains_gen")
      set(depends pide_host_gains_gen "${command}")
    else()
      set(command "${dir}/host_sim/cli/host_sim")
      set(depends pide_host_sim_build "${command}")
    endif()
  endif()
  set(${out_command} "${command}" PARENT_SCOPE)
  set(${out_depends} "${depends}" PARENT_SCOPE)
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
  cmake_parse_arguments(PARSE_ARGV 1 ARG "VERIFY;C_API;PIL" "CONFIG;HEADER_NAME;C_PREFIX" "")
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
  if(ARG_C_PREFIX AND NOT ARG_C_API)
    message(FATAL_ERROR "pide_generate_gains(${target}): C_PREFIX needs C_API")
  endif()

  set(output_dir "${CMAKE_CURRENT_BINARY_DIR}/${target}_gains")
  set(include_dir "${output_dir}/include")
  set(header "${include_dir}/${ARG_HEADER_NAME}")
  set(report "${output_dir}/report.json")
  file(MAKE_DIRECTORY "${include_dir}")

  set(c_api_arguments "")
  set(c_api_outputs "")
  if(ARG_C_API)
    if(NOT ARG_C_PREFIX)
      set(ARG_C_PREFIX "${target}")
    endif()
    if(NOT ARG_C_PREFIX MATCHES "^[A-Za-z]([A-Za-z0-9]|_[A-Za-z0-9])*$")
      message(FATAL_ERROR "pide_generate_gains(${target}): the C prefix '${ARG_C_PREFIX}' is not a C identifier "
                          "that starts with a letter, has no '__' and does not end in '_'; give C_PREFIX <name>")
    endif()
    if(NOT CMAKE_CXX_COMPILER_LOADED)
      message(FATAL_ERROR "pide_generate_gains(${target}): C_API compiles a C++17 source; enable CXX "
                          "(project(... C CXX) or enable_language(CXX))")
    endif()
    set(c_header "${include_dir}/${ARG_C_PREFIX}.h")
    set(c_source "${output_dir}/c_api/${ARG_C_PREFIX}.cpp")
    set(c_api_arguments --c-header "${c_header}" --c-source "${c_source}" --c-prefix "${ARG_C_PREFIX}")
    set(c_api_outputs "${c_header}" "${c_source}")
  endif()

  _pide_gains_table_files("${config}" tables)
  # A new table key must reach the DEPENDS list: re-configure when the config changes.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${config}")
  _pide_tool(gains_gen PIDE_GAINS_GEN_EXECUTABLE generator generator_depends)
  if(NOT generator)
    message(FATAL_ERROR "pide_generate_gains(${target}): no gains_gen: this build has no gains_gen target, "
                        "PIDE_GAINS_GEN_EXECUTABLE is not set and no pide::gains_gen was imported "
                        "(find_package(pide)); set -DPIDE_GAINS_GEN_EXECUTABLE=/path/to/gains_gen")
  endif()
  if(NOT TARGET pide::firmware)
    _pide_source_root(source_root)
    if(NOT source_root)
      message(FATAL_ERROR "pide_generate_gains(${target}): no pide::firmware target; call find_package(pide) first")
    endif()
    add_subdirectory("${source_root}/firmware" "${CMAKE_BINARY_DIR}/pide_firmware")
  endif()

  add_custom_command(
    OUTPUT "${header}" "${report}" ${c_api_outputs}
    COMMAND "${generator}" --config "${config}" --out "${header}" --report "${report}" ${c_api_arguments}
    DEPENDS "${config}" ${tables} ${generator_depends}
    COMMENT "Generating gains header ${ARG_HEADER_NAME} from ${ARG_CONFIG}"
    VERBATIM)
  set(outputs "${header}")

  if(ARG_VERIFY)
    _pide_tool(host_sim PIDE_HOST_SIM_EXECUTABLE verifier verifier_depends)
    if(NOT verifier)
      message(FATAL_ERROR "pide_generate_gains(${target}): VERIFY needs host_sim, and there is none: this build "
                          "has no host_sim target, PIDE_HOST_SIM_EXECUTABLE is not set and no pide::host_sim was "
                          "imported (a pide package installed without host_sim). Set "
                          "-DPIDE_HOST_SIM_EXECUTABLE=/path/to/host_sim (built for the build machine) or drop VERIFY.")
    endif()
    set(stamp "${output_dir}/verified.stamp")
    add_custom_command(
      OUTPUT "${stamp}"
      COMMAND "${verifier}" --verify --config "${config}"
      COMMAND "${CMAKE_COMMAND}" -E touch "${stamp}"
      DEPENDS "${header}" "${config}" ${tables} ${verifier_depends}
      COMMENT "Verifying the closed loop of ${ARG_CONFIG} with host_sim"
      VERBATIM)
    list(APPEND outputs "${stamp}")
  endif()

  add_custom_target(${target}_generate DEPENDS ${outputs})
  add_library(${target} INTERFACE)
  add_library(pide::${target} ALIAS ${target})
  target_include_directories(${target} INTERFACE "${include_dir}")
  target_link_libraries(${target} INTERFACE pide::firmware)
  add_dependencies(${target} ${target}_generate)
  set_target_properties(${target} PROPERTIES PIDE_GAINS_HEADER "${header}")
  set(${target}_HEADER "${header}" PARENT_SCOPE)
  file(STRINGS "${config}" namespace_lines REGEX "^[ \t]*namespace[ \t]*=")
  set(namespace pide_gains)
  foreach(line IN LISTS namespace_lines)
    string(REGEX REPLACE "#.*$" "" line "${line}")
    string(REGEX REPLACE "^[ \t]*namespace[ \t]*=" "" line "${line}")
    string(STRIP "${line}" namespace)
  endforeach()
  set_target_properties(${target} PROPERTIES PIDE_GAINS_NAMESPACE "${namespace}")
  if(ARG_PIL)
    _pide_source_root(source_root)
    if(NOT source_root)
      message(FATAL_ERROR "pide_generate_gains(${target}): PIL needs this module in the pide source tree "
                          "(firmware/target/pide_pil.cmake); include it from there")
    endif()
    include("${source_root}/firmware/target/pide_pil.cmake")
    pide_pil_image(${target}_pil GAINS ${target})
  endif()

  if(ARG_C_API)
    add_library(${target}_c STATIC "${c_source}" "${c_header}")
    add_library(pide::${target}_c ALIAS ${target}_c)
    target_link_libraries(${target}_c PUBLIC ${target})
    set_target_properties(${target}_c PROPERTIES PIDE_C_HEADER "${c_header}")
    set(${target}_C_HEADER "${c_header}" PARENT_SCOPE)
  endif()
endfunction()
