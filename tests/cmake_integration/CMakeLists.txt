# pide_generate_gains(... VERIFY) in a project of its own (consumer/), built
# with this build's gains_gen and host_sim: a configuration that verify
# accepts builds and runs, one that it rejects fails the build.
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
