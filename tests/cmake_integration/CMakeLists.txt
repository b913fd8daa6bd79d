# pide_generate_gains(... VERIFY) in projects of their own. consumer/ includes
# the module from this source tree and is built with this build's gains_gen
# and host_sim: a configuration that verify accepts builds and runs, one that
# it rejects fails the build. installed/ uses the installed package (below).

# This repository as a subproject of another (subproject/): configure only.
if(PIDE_COMPILE_CHECKS)
add_test(NAME cmake_integration.subproject_defaults
  COMMAND ${CMAKE_COMMAND} --fresh -S ${CMAKE_CURRENT_SOURCE_DIR}/subproject -B ${CMAKE_CURRENT_BINARY_DIR}/subproject
          -G ${CMAKE_GENERATOR} -DCMAKE_MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
          -DPIDE_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DCONSUMER_CONFIG=${CMAKE_CURRENT_SOURCE_DIR}/stable.conf)
set_tests_properties(cmake_integration.subproject_defaults PROPERTIES TIMEOUT 120
  PASS_REGULAR_EXPRESSION "subproject: defaults ok")
set_property(TEST cmake_integration.subproject_defaults APPEND PROPERTY LABELS compile)
endif()

# The synopses in docs/reference.md are the tools' --help.
foreach(tool IN ITEMS gains_gen host_sim)
  if(TARGET ${tool})
    add_test(NAME reference.${tool}_usage
      COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:${tool}> -DNAME=${tool} -DDOC=${PROJECT_SOURCE_DIR}/docs/reference.md
              -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/usage -P ${CMAKE_CURRENT_SOURCE_DIR}/check_usage.cmake)
  endif()
endforeach()

# --version, the CMake project version and the CHANGELOG's top release agree.
if(TARGET gains_gen AND TARGET host_sim)
  add_test(NAME versions_agree
    COMMAND ${CMAKE_COMMAND} -DVERSION=${PROJECT_VERSION} -DCHANGELOG=${PROJECT_SOURCE_DIR}/CHANGELOG.md
            "-DTOOLS=$<TARGET_FILE:gains_gen>;$<TARGET_FILE:host_sim>" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_versions.cmake)
endif()

if(NOT TARGET host_sim)
  return()
endif()

function(pide_consumer_test name config expect)
  add_test(NAME cmake_integration.${name}
    COMMAND ${CMAKE_COMMAND}
            -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${name}
            -DPIDE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DCONFIG=${CMAKE_CURRENT_SOURCE_DIR}/${config}
            -DGAINS_GEN=$<TARGET_FILE:gains_gen>
            -DHOST_SIM=$<TARGET_FILE:host_sim>
            -DGENERATOR=${CMAKE_GENERATOR}
            -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
            -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
            -DEXPECT=${expect}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
  set_tests_properties(cmake_integration.${name} PROPERTIES TIMEOUT 60)
endfunction()

pide_consumer_test(verify_accepts stable.conf accepted)
pide_consumer_test(verify_rejects rejected.conf rejected)

# The installed package (PIDE_INSTALL): this build installed into a scratch
# prefix, which is then moved, and a consumer (installed/) that only calls
# find_package(pide), pide_generate_gains(... VERIFY C_API) and runs.
if(PIDE_INSTALL)
  add_test(NAME cmake_integration.installed_package
    COMMAND ${CMAKE_COMMAND}
            -DBUILD_DIR=${CMAKE_BINARY_DIR}
            -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed_package
            -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/installed
            -DCONFIG=${CMAKE_CURRENT_SOURCE_DIR}/stable.conf
            -DOUTLET_CONFIG=${CMAKE_CURRENT_SOURCE_DIR}/outlet.conf
            -DBOARD_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/board
            -DCOMPONENTS_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/components
            -DVERSION=${PROJECT_VERSION}
            -DGENERATOR=${CMAKE_GENERATOR}
            -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
            -DC_COMPILER=${CMAKE_C_COMPILER}
            -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
            "-DSANITIZERS=${PIDE_SANITIZERS}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/run_installed.cmake)
  set_tests_properties(cmake_integration.installed_package PROPERTIES TIMEOUT 180)
endif()
